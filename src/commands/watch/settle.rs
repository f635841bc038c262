//! Settling on whole exports: changes are held while an export into the
//! drop folder is in progress, so that an export of N founders is one build
//! (not one per GLB, with the founders half old and half new in between).
//!
//! `blender_scripts/export_founders.py` (and the add-on, which shares its
//! logic) writes each GLB into a temporary folder `.kindred-export-*`
//! inside the folder it exports to, moves it into place when it is
//! complete, writes `founders.json` after the last one (through a
//! temporary file and a rename) and then removes the temporary folder. So an
//! export is in progress while such a folder exists and something in it
//! changed within the settle window. Held changes are released when no
//! export is in progress, when `founders.json` lands (the exporter's last
//! write), or when the drop folder has been quiet for the settle window (an
//! exporter that crashed and left its folder behind).

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant, SystemTime};

/// The exporter's temporary folders start with this.
pub const EXPORT_PREFIX: &str = ".kindred-export-";
/// The exporter's list of founders, written last.
pub const FOUNDERS_JSON: &str = "founders.json";

/// Changes held until the export in progress, if any, is over.
#[derive(Debug, Default)]
pub(super) struct Settle {
    /// Paths changed since the last release.
    touched: BTreeSet<PathBuf>,
    /// When the last change arrived.
    last: Option<Instant>,
    /// Exporters' temporary folders seen in events.
    exports: BTreeSet<PathBuf>,
    /// `founders.json` landed since the last release.
    exported: bool,
}

impl Settle {
    /// Takes a burst of changed paths.
    pub(super) fn add(&mut self, touched: BTreeSet<PathBuf>, now: Instant) {
        for path in &touched {
            if let Some(dir) = export_dir(path) {
                self.exports.insert(dir);
            } else if path.file_name().is_some_and(|n| n == FOUNDERS_JSON) {
                self.exported = true;
            }
        }
        self.touched.extend(touched);
        self.last = Some(now);
    }

    /// Whether changes are held.
    #[cfg(test)]
    pub(super) fn holding(&self) -> bool {
        !self.touched.is_empty()
    }

    /// The changes to handle now, if the export in progress (if any) is
    /// over: no temporary folder of an exporter active within `settle`,
    /// `founders.json` written, or nothing changed for `settle`.
    pub(super) fn take(&mut self, now: Instant, settle: Duration) -> Option<BTreeSet<PathBuf>> {
        if self.touched.is_empty() {
            return None;
        }
        let quiet = self.last.is_none_or(|t| now.duration_since(t) >= settle);
        self.exports.retain(|d| d.is_dir());
        let exporting = self.exports.iter().any(|d| active(d, settle));
        if exporting && !self.exported && !quiet {
            return None;
        }
        self.exported = false;
        Some(std::mem::take(&mut self.touched))
    }
}

/// The exporter's temporary folder `path` is in or is, if any.
fn export_dir(path: &Path) -> Option<PathBuf> {
    let mut dir = PathBuf::new();
    for c in path.components() {
        dir.push(c);
        if c.as_os_str().to_string_lossy().starts_with(EXPORT_PREFIX) {
            return Some(dir);
        }
    }
    None
}

/// Whether an exporter's folder, or anything in it, changed within `settle`
/// (a folder left by a crashed export does not hold builds back).
fn active(dir: &Path, settle: Duration) -> bool {
    let recent = |p: &Path| {
        std::fs::symlink_metadata(p)
            .and_then(|m| m.modified())
            .ok()
            .and_then(|t| SystemTime::now().duration_since(t).ok())
            .is_some_and(|age| age < settle)
    };
    recent(dir)
        || std::fs::read_dir(dir).is_ok_and(|entries| entries.flatten().any(|e| recent(&e.path())))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn changes_wait_for_the_export_to_end() {
        let tmp = tempfile::tempdir().expect("tmp");
        let export = tmp.path().join(".kindred-export-abc");
        std::fs::create_dir(&export).expect("mkdir");
        let settle = Duration::from_secs(60);
        let mut s = Settle::default();
        let t0 = Instant::now();
        s.add(BTreeSet::from([export.join("a.glb")]), t0);
        s.add(BTreeSet::from([tmp.path().join("a.glb")]), t0);
        assert_eq!(s.take(t0, settle), None, "held while the export runs");
        // The exporter removes its folder: released.
        std::fs::remove_dir(&export).expect("rmdir");
        let taken = s.take(t0, settle).expect("released");
        assert!(taken.contains(&tmp.path().join("a.glb")));
        assert!(!s.holding());
    }

    #[test]
    fn founders_json_or_a_quiet_settle_window_ends_an_export() {
        let tmp = tempfile::tempdir().expect("tmp");
        let export = tmp.path().join("sub/.kindred-export-x");
        std::fs::create_dir_all(&export).expect("mkdir");
        let settle = Duration::from_secs(60);
        let mut s = Settle::default();
        let t0 = Instant::now();
        s.add(BTreeSet::from([export.join("b.glb.part")]), t0);
        assert_eq!(s.take(t0, settle), None);
        s.add(BTreeSet::from([tmp.path().join("sub/founders.json")]), t0);
        assert!(s.take(t0, settle).is_some(), "founders.json ends it");
        // A folder left behind: released once the folder was quiet for `settle`.
        s.add(BTreeSet::from([export.join("c.glb")]), t0);
        assert_eq!(s.take(t0, settle), None);
        assert!(s.take(t0 + settle, settle).is_some());
        // No export at all: released at once.
        std::fs::remove_dir(&export).expect("rmdir");
        s.add(BTreeSet::from([tmp.path().join("d.glb")]), t0);
        assert!(s.take(t0, settle).is_some());
    }
}
