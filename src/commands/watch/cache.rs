//! File stamps and the mesh cache: founder meshes read by earlier builds are
//! kept, by path, while their stamp (size, modification time, inode) is
//! unchanged and some lineage still names them.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::time::{Duration, SystemTime};

use super::graph::Graph;
use crate::lineage::Lineage;
use crate::mesh::MeshFile;
use crate::mesh::assets::{Assets, MeshProblem, load_assets_with};
use crate::mesh::glb;
use crate::paths::absolute;

/// Size, modification time and inode of a file (`None`: missing).
pub(super) type Stamp = Option<(u64, SystemTime, u64)>;

/// The stamp of `path` now.
pub(super) fn stamp(path: &Path) -> Stamp {
    use std::os::unix::fs::MetadataExt;
    let m = std::fs::metadata(path).ok()?;
    Some((m.len(), m.modified().ok()?, m.ino()))
}

/// How long after its modification time a file's stamp is trusted: within
/// this window a second write could leave the same size and time (file
/// times have a coarse clock), so the file is read again (as git does with
/// "racily clean" entries).
const RACY: Duration = Duration::from_millis(30);

/// Whether a stamp taken at `at` identifies the file's content.
pub(super) fn trusted(stamp: &Stamp, at: SystemTime) -> bool {
    stamp.is_none_or(|(_, mtime, _)| mtime + RACY < at)
}

/// How long until a stamp taken at `at` can be trusted, if the file was
/// modified within [`RACY`] before `at`: a build waits that long rather
/// than build from a file that may still be changing and then build again
/// at its next event. A modification time in the future (a clock skew, an
/// unpacked archive) is never waited for.
pub(super) fn racy_for(stamp: &Stamp, at: SystemTime) -> Option<Duration> {
    let (_, mtime, _) = stamp.as_ref()?;
    let age = at.duration_since(*mtime).ok()?;
    RACY.checked_sub(age)
        .map(|left| left + Duration::from_millis(1))
}

/// Meshes read by earlier builds, by absolute path, with their stamps.
#[derive(Default)]
pub(super) struct MeshCache {
    meshes: BTreeMap<PathBuf, (Stamp, MeshFile)>,
}

impl MeshCache {
    /// Reads the lineage's meshes, reusing those read before whose stamps
    /// have not changed; then forgets the meshes that neither this lineage
    /// nor any input of `graph` uses any more.
    pub(super) fn load(
        &mut self,
        lineage: &Lineage,
        graph: &Graph,
    ) -> std::result::Result<Assets, Vec<MeshProblem>> {
        let cache = &mut self.meshes;
        let mut used: BTreeSet<PathBuf> = BTreeSet::new();
        let assets = load_assets_with(lineage, &mut |path| {
            let key = absolute(path);
            used.insert(key.clone());
            let before = stamp(path);
            let at = SystemTime::now();
            if let Some((s, mesh)) = cache.get(&key)
                && before.is_some()
                && *s == before
            {
                return Ok(mesh.clone());
            }
            cache.remove(&key);
            let mesh = glb::read_file(path)?;
            if before.is_some() && trusted(&before, at) {
                cache.insert(key, (before, mesh.clone()));
            }
            Ok(mesh)
        });
        cache.retain(|p, _| used.contains(p) || graph.is_input(p));
        assets
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_fresh_stamp_is_waited_for_and_a_future_one_is_not() {
        let at = SystemTime::now();
        let fresh: Stamp = Some((1, at - Duration::from_millis(10), 7));
        let left = racy_for(&fresh, at).expect("fresh: wait");
        assert!(left > Duration::from_millis(10) && left <= RACY, "{left:?}");
        assert!(!trusted(&fresh, at));
        let old: Stamp = Some((1, at - RACY * 2, 7));
        assert_eq!(racy_for(&old, at), None);
        assert!(trusted(&old, at));
        let future: Stamp = Some((1, at + Duration::from_secs(60), 7));
        assert_eq!(
            racy_for(&future, at),
            None,
            "a skewed clock is not waited for"
        );
        assert_eq!(racy_for(&None, at), None);
    }

    #[test]
    fn recent_stamps_are_not_trusted() {
        let t = SystemTime::UNIX_EPOCH + Duration::from_secs(1_000);
        let s: Stamp = Some((10, t, 1));
        assert!(!trusted(&s, t));
        assert!(!trusted(&s, t + RACY));
        assert!(trusted(&s, t + RACY + Duration::from_millis(1)));
        // A missing file is what it is.
        assert!(trusted(&None, t));
    }

    #[test]
    fn stamps_follow_the_file() {
        let dir = std::env::temp_dir().join(format!("kindred-stamp-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("a.bin");
        assert_eq!(stamp(&file), None);
        std::fs::write(&file, b"abc").unwrap();
        let first = stamp(&file).expect("a stamp");
        assert_eq!(first.0, 3);
        std::fs::write(&file, b"abcdef").unwrap();
        assert_ne!(stamp(&file), Some(first));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
