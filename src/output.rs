//! Atomic output folders.
//!
//! A build writes into a staging folder next to the target and then swaps it
//! in with one `renameat2(RENAME_EXCHANGE)`: readers see the old folder or the
//! new one, never a mix, and a build that fails or is killed leaves the old
//! one as it was (the stale staging folder is removed by the next build).
//! Which folders may be replaced, and the lock that makes builds of one
//! folder take turns, are [`crate::claim`]'s.
//! Files whose inputs did not change are hard-linked from the old folder, so
//! they keep their bytes and modification time.
//!
//! Where the filesystem cannot exchange (not Linux, some network mounts) the
//! swap falls back to two renames, with a short window without the folder;
//! if a build is interrupted in that window, the next one puts the previous
//! output back before it starts.
//!
//! Files are not fsynced one by one (only folders are): an interrupted or
//! killed build never shows a mix, but a power cut right after a build may
//! lose its newest files, as with any unsynced write.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

use crate::claim::{Claim, MARKER, marker, sibling};
use crate::error::{Error, Result};

/// Each shape gene's zone on the mesh (`{gene: [[vertex, weight], ...]}`),
/// for the web viewer's highlight.
pub const ZONES: &str = "zones.json";
/// The web viewer's page, written by `kindred view`.
pub const VIEW_PAGE: &str = "index.html";
/// The web viewer's assets folder, written by `kindred view`.
pub const VIEW_ASSETS: &str = "viewer";

/// A staging folder that becomes the claimed target on [`Staging::commit`].
pub struct Staging {
    dir: PathBuf,
    target: PathBuf,
    committed: bool,
}

/// The staging folder of this process for `target` (unique per process, so
/// that even builds that do not share the lock never write into one folder).
pub fn staging_dir(target: &Path) -> PathBuf {
    sibling(target, &format!("kindred-staging.{}", std::process::id()))
}

/// Whether a path is one of kindred's staging, swap or lock files.
pub fn is_scratch(path: &Path) -> bool {
    path.file_name().and_then(|n| n.to_str()).is_some_and(|n| {
        n.starts_with('.')
            && (n.contains(".kindred-staging")
                || n.ends_with(".kindred-old")
                || n.ends_with(".kindred-lock"))
    })
}

impl Staging {
    /// Prepares a staging folder for a claimed output folder (which holds
    /// the lock and has checked that the folder is kindred's to replace),
    /// with the ownership marker in it.
    pub fn begin(claim: &Claim) -> Result<Self> {
        let target = claim.target();
        let dir = staging_dir(target);
        if dir.exists() {
            fs::remove_dir_all(&dir).map_err(|e| Error::io("remove the stale folder", &dir, e))?;
        }
        fs::create_dir_all(dir.join("individuals")).map_err(|e| Error::io("create", &dir, e))?;
        let staging = Staging {
            dir,
            target: target.to_path_buf(),
            committed: false,
        };
        staging.write(MARKER, marker(claim.lineage()).as_bytes())?;
        Ok(staging)
    }

    /// The staging folder.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// The final folder.
    pub fn target(&self) -> &Path {
        &self.target
    }

    /// Writes a file into the staging folder.
    pub fn write(&self, relative: &str, bytes: &[u8]) -> Result<()> {
        let path = self.dir.join(relative);
        let mut file = fs::File::create(&path).map_err(|e| Error::io("create", &path, e))?;
        file.write_all(bytes)
            .map_err(|e| Error::io("write", &path, e))
    }

    /// Reuses the target's current copy of `relative` (same bytes, same
    /// modification time) if there is one. Returns whether it did.
    pub fn reuse(&self, relative: &str) -> bool {
        let old = self.target.join(relative);
        old.is_file() && fs::hard_link(&old, self.dir.join(relative)).is_ok()
    }

    /// Swaps the staging folder in as the target.
    pub fn commit(mut self) -> Result<()> {
        sync_dir(&self.dir.join("individuals"));
        sync_dir(&self.dir);
        if self.target.exists() {
            match rustix::fs::renameat_with(
                rustix::fs::CWD,
                &self.dir,
                rustix::fs::CWD,
                &self.target,
                rustix::fs::RenameFlags::EXCHANGE,
            ) {
                Ok(()) => {
                    // `dir` now holds the previous output.
                    let _ = fs::remove_dir_all(&self.dir);
                }
                Err(_) => {
                    let old = sibling(&self.target, "kindred-old");
                    fs::rename(&self.target, &old)
                        .map_err(|e| Error::io("move aside", &self.target, e))?;
                    fs::rename(&self.dir, &self.target)
                        .map_err(|e| Error::io("rename", &self.dir, e))?;
                    let _ = fs::remove_dir_all(&old);
                }
            }
        } else {
            fs::rename(&self.dir, &self.target).map_err(|e| Error::io("rename", &self.dir, e))?;
        }
        if let Some(parent) = self.target.parent() {
            sync_dir(parent);
        }
        self.committed = true;
        Ok(())
    }
}

impl Drop for Staging {
    fn drop(&mut self) {
        if !self.committed {
            let _ = fs::remove_dir_all(&self.dir);
        }
    }
}

/// Flushes a folder's entries to disk (best effort: not every platform can).
fn sync_dir(dir: &Path) {
    if let Ok(f) = fs::File::open(dir) {
        let _ = f.sync_all();
    }
}

/// Writes a file atomically: a temporary file in the same folder, renamed
/// over the target.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.kindred-tmp"));
    let result = (|| {
        let mut f = fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        fs::rename(&tmp, path)
    })();
    result.map_err(|e| {
        let _ = fs::remove_file(&tmp);
        Error::io("write", path, e)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::manifest::MANIFEST;

    fn lineage(dir: &Path) -> crate::lineage::Lineage {
        let text = "[lineage]\nname = \"l\"\nseed = 1\n[[founder]]\nid = \"a\"\nsex = \"male\"\ncolour = { skin_1 = [\"A\", \"a\"], skin_2 = [\"B\", \"b\"], eye_1 = [\"E\", \"e\"], eye_2 = [\"F\", \"f\"] }\n";
        crate::config::load_str(&dir.join("l.toml"), text).expect("lineage")
    }

    fn claim(target: &Path, dir: &Path) -> Result<Claim> {
        Claim::take(target, &lineage(dir), &mut |_| {})
    }

    #[test]
    fn refuses_to_replace_a_folder_that_is_not_an_output() {
        let dir = tempfile::tempdir().expect("temp dir");
        let target = dir.path().join("art");
        fs::create_dir_all(&target).expect("mkdir");
        fs::write(target.join("sculpt.blend"), b"precious").expect("write");
        let err = claim(&target, dir.path()).expect_err("refused");
        assert!(err.to_string().contains("not empty"), "{err}");
        assert_eq!(
            fs::read(target.join("sculpt.blend")).expect("kept"),
            b"precious"
        );
    }

    #[test]
    fn commit_swaps_and_an_interrupted_fallback_swap_is_undone() {
        let dir = tempfile::tempdir().expect("temp dir");
        let target = dir.path().join("out");
        let write = |bytes: &[u8]| {
            let c = claim(&target, dir.path()).expect("claim");
            let s = Staging::begin(&c).expect("begin");
            s.write(MANIFEST, bytes).expect("write");
            s.commit().expect("commit");
        };
        write(b"one");
        write(b"two");
        let target = fs::canonicalize(&target).expect("exists");
        assert_eq!(fs::read(target.join(MANIFEST)).expect("read"), b"two");
        assert!(target.join(MARKER).is_file(), "the marker is written");
        assert!(!staging_dir(&target).exists());

        // As if killed between the two renames of the fallback swap.
        fs::rename(&target, sibling(&target, "kindred-old")).expect("move aside");
        let c = claim(&target, dir.path()).expect("claim restores");
        let third = Staging::begin(&c).expect("begin");
        assert_eq!(fs::read(target.join(MANIFEST)).expect("restored"), b"two");
        drop(third);
        assert!(
            !staging_dir(&target).exists(),
            "an abandoned staging folder is removed"
        );
    }
}
