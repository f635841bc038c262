//! Atomic output folders.
//!
//! A build writes into a staging folder next to the target and then swaps it
//! in with one `renameat2(RENAME_EXCHANGE)`: readers see the old folder or the
//! new one, never a mix, and a build that fails or is killed leaves the old
//! one as it was (the stale staging folder is removed by the next build).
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

use crate::error::{Error, Result};

/// Name of the manifest, the mark of a kindred output folder.
pub const MANIFEST: &str = "manifest.json";
/// Name of the build-state file (fingerprints for incremental builds).
pub const STATE: &str = ".kindred-state.json";

/// A staging folder that becomes `target` on [`Staging::commit`].
pub struct Staging {
    dir: PathBuf,
    target: PathBuf,
    committed: bool,
}

/// `<parent>/.<name>.<suffix>`: hidden siblings of the target.
fn sibling(target: &Path, suffix: &str) -> PathBuf {
    let name = target
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".into());
    target.with_file_name(format!(".{name}.{suffix}"))
}

/// The staging folder used for `target` (exposed so tools can ignore it).
pub fn staging_dir(target: &Path) -> PathBuf {
    sibling(target, "kindred-staging")
}

/// Whether a path is one of kindred's staging or swap folders.
pub fn is_scratch(path: &Path) -> bool {
    path.file_name().and_then(|n| n.to_str()).is_some_and(|n| {
        n.starts_with('.') && (n.ends_with(".kindred-staging") || n.ends_with(".kindred-old"))
    })
}

impl Staging {
    /// Prepares a staging folder for `target`. Refuses a `target` that exists
    /// and is neither empty nor a kindred output, so nothing of the user's is
    /// ever replaced.
    pub fn begin(target: &Path) -> Result<Self> {
        // A swap by two renames that was interrupted between them left the
        // previous output aside and no target: put it back first.
        let aside = sibling(target, "kindred-old");
        if !target.exists() && aside.join(MANIFEST).is_file() {
            fs::rename(&aside, target)
                .map_err(|e| Error::io("restore the previous output", &aside, e))?;
        }
        if target.exists() {
            if !target.is_dir() {
                return Err(Error::Usage(format!(
                    "the output {} exists and is not a folder; choose another --out",
                    target.display()
                )));
            }
            let empty = fs::read_dir(target)
                .map_err(|e| Error::io("read", target, e))?
                .next()
                .is_none();
            if !empty && !target.join(MANIFEST).is_file() {
                return Err(Error::Usage(format!(
                    "the output folder {} is not empty and holds no kindred manifest.json; kindred will not replace it (choose another --out)",
                    target.display()
                )));
            }
        }
        if let Some(parent) = target.parent().filter(|p| !p.as_os_str().is_empty()) {
            fs::create_dir_all(parent).map_err(|e| Error::io("create", parent, e))?;
        }
        let dir = staging_dir(target);
        for stale in [&dir, &aside] {
            if stale.exists() {
                fs::remove_dir_all(stale)
                    .map_err(|e| Error::io("remove the stale folder", stale, e))?;
            }
        }
        fs::create_dir_all(dir.join("individuals")).map_err(|e| Error::io("create", &dir, e))?;
        Ok(Staging {
            dir,
            target: target.to_path_buf(),
            committed: false,
        })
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

    #[test]
    fn refuses_to_replace_a_folder_that_is_not_an_output() {
        let dir = tempfile::tempdir().expect("temp dir");
        let target = dir.path().join("art");
        fs::create_dir_all(&target).expect("mkdir");
        fs::write(target.join("sculpt.blend"), b"precious").expect("write");
        let err = Staging::begin(&target).err().expect("refused");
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
        let first = Staging::begin(&target).expect("begin");
        first.write(MANIFEST, b"one").expect("write");
        first.commit().expect("commit");
        let second = Staging::begin(&target).expect("begin");
        second.write(MANIFEST, b"two").expect("write");
        second.commit().expect("commit");
        assert_eq!(fs::read(target.join(MANIFEST)).expect("read"), b"two");
        assert!(!staging_dir(&target).exists());

        // As if killed between the two renames of the fallback swap.
        fs::rename(&target, sibling(&target, "kindred-old")).expect("move aside");
        let third = Staging::begin(&target).expect("begin restores");
        assert_eq!(fs::read(target.join(MANIFEST)).expect("restored"), b"two");
        drop(third);
        assert!(
            !staging_dir(&target).exists(),
            "an abandoned staging folder is removed"
        );
    }
}
