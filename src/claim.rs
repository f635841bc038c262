//! Claiming an output folder before a build: whether kindred may replace it
//! (ownership) and one build at a time per folder (the lock).
//!
//! A build replaces its output folder whole ([`crate::output`]), so kindred
//! must never take a folder of the user's for its own:
//!
//! - **Ownership.** kindred owns a folder only when it holds the marker
//!   [`MARKER`] (`.kindred-output`, which only kindred writes) and nothing but
//!   kindred's own files: the marker, `manifest.json`, `.kindred-state.json`
//!   and `individuals/*.glb`. An output of an older kindred (no marker, a
//!   `manifest.json` whose format is `kindred.manifest`, only kindred's
//!   files) is taken as kindred's too. Any other non-empty folder is refused
//!   with its path and the first foreign file. A folder that holds the
//!   lineage file or any file the lineage names is refused whatever it holds.
//! - **Where.** The output path is made absolute first (`--out .` is the
//!   current folder, with its real name). A symlinked output stays a symlink:
//!   the folder it points to is the one replaced. A read-only output folder
//!   (or parent) is refused before any work.
//! - **Lock.** An advisory `flock` on `.<name>.kindred-lock` beside the
//!   output, held from before the meshes are read until the new folder is
//!   swapped in. A second build of the same folder (another `run`, or the
//!   `watch` daemon) waits for it, saying so. The lock file stays (removing
//!   it would race with a waiting build); it holds the pid of its holder.
//!   Stale staging folders of killed builds are removed under the lock.

use std::fs;
use std::io::{Read, Seek, Write};
use std::path::{Path, PathBuf};

use crate::error::{Error, Result};
use crate::fingerprint::STATE;
use crate::lineage::Lineage;
use crate::manifest::MANIFEST;
use crate::output::{VIEW_ASSETS, VIEW_PAGE, ZONES};
use crate::paths::absolute;

/// The marker file that makes a folder kindred's output.
pub const MARKER: &str = ".kindred-output";
/// The `format` of the marker.
const MARKER_FORMAT: &str = "kindred.output";
/// The marker's version.
const MARKER_VERSION: u64 = 1;
/// Bytes of `manifest.json` read to recognise an older kindred output.
const MANIFEST_HEAD: u64 = 4096;

/// The marker's contents for a lineage.
pub fn marker(lineage: &str) -> String {
    let value = serde_json::json!({
        "format": MARKER_FORMAT,
        "version": MARKER_VERSION,
        "lineage": lineage,
    });
    format!("{value}\n")
}

/// An output folder claimed for one build: resolved, owned by kindred (or
/// absent or empty), and locked until this is dropped.
#[derive(Debug)]
pub struct Claim {
    target: PathBuf,
    lineage: String,
    _lock: fs::File,
}

impl Claim {
    /// Claims `out` for a build of `lineage`: resolves it, refuses a folder
    /// kindred does not own or that holds the lineage's files, and takes the
    /// lock (calling `waiting` once with a message when another build holds it).
    pub fn take(out: &Path, lineage: &Lineage, waiting: &mut dyn FnMut(&str)) -> Result<Claim> {
        let target = resolve(out)?;
        refuse_lineage_files(out, &target, lineage)?;
        Self::locked(out, target, &lineage.name, waiting)
    }

    /// Claims `out` for `kindred merge` of shard folders of `lineage`: the
    /// same ownership, read-only check and lock as [`Claim::take`], with
    /// the shard folders (the merge's inputs) refused as, or inside, the
    /// output instead of the lineage's files.
    pub fn take_for_merge(
        out: &Path,
        lineage: &str,
        sources: &[PathBuf],
        waiting: &mut dyn FnMut(&str),
    ) -> Result<Claim> {
        let target = resolve(out)?;
        for source in sources {
            let source = fs::canonicalize(source).unwrap_or_else(|_| absolute(source));
            if source.starts_with(&target) || target.starts_with(&source) {
                return Err(Error::Usage(format!(
                    "the output {} is or holds the shard folder {}; merge into a folder of its own",
                    out.display(),
                    source.display()
                )));
            }
        }
        Self::locked(out, target, lineage, waiting)
    }

    /// The claim of `out` (resolved to `target`) once its inputs are known
    /// to be safe: not read-only, locked, and under the lock what is there
    /// now is what this build replaces (restored, owned, stale scratch gone).
    fn locked(
        out: &Path,
        target: PathBuf,
        lineage: &str,
        waiting: &mut dyn FnMut(&str),
    ) -> Result<Claim> {
        refuse_read_only(out, &target)?;
        let lock = lock(&target, waiting)?;
        restore_aside(&target)?;
        check_owned(out, &target)?;
        remove_stale(&target);
        Ok(Claim {
            target,
            lineage: lineage.to_string(),
            _lock: lock,
        })
    }

    /// The folder to replace (absolute; a symlink's target).
    pub fn target(&self) -> &Path {
        &self.target
    }

    /// The lineage being built.
    pub fn lineage(&self) -> &str {
        &self.lineage
    }
}

/// `<parent>/.<name>.<suffix>`: hidden siblings of the target.
pub fn sibling(target: &Path, suffix: &str) -> PathBuf {
    let name = target
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".into());
    target.with_file_name(format!(".{name}.{suffix}"))
}

/// The lock file of an output folder.
pub fn lock_path(target: &Path) -> PathBuf {
    sibling(target, "kindred-lock")
}

/// The absolute output folder: a symlink is followed to the folder it names,
/// and the parent is created and resolved, so that every spelling of one
/// folder shares one lock.
fn resolve(out: &Path) -> Result<PathBuf> {
    let mut target = absolute(out);
    if fs::symlink_metadata(&target).is_ok_and(|m| m.file_type().is_symlink()) {
        target = match fs::canonicalize(&target) {
            Ok(real) if real.is_dir() => real,
            Ok(real) => {
                return Err(Error::Usage(format!(
                    "the output {} is a symlink to {}, which is not a folder; choose another --out",
                    out.display(),
                    real.display()
                )));
            }
            Err(_) => {
                return Err(Error::Usage(format!(
                    "the output {} is a symlink to a folder that does not exist (or a symlink loop); create the folder it names or choose another --out",
                    out.display()
                )));
            }
        };
    }
    let (Some(parent), Some(name)) = (target.parent(), target.file_name()) else {
        return Err(Error::Usage(format!(
            "the output {} is the root folder; choose an --out folder kindred can replace whole",
            out.display()
        )));
    };
    fs::create_dir_all(parent).map_err(|e| Error::io("create", parent, e))?;
    let parent = fs::canonicalize(parent).map_err(|e| Error::io("resolve", parent, e))?;
    Ok(parent.join(name))
}

/// Refuses an output folder that holds the lineage file or a file it names:
/// replacing it would delete them.
fn refuse_lineage_files(out: &Path, target: &Path, lineage: &Lineage) -> Result<()> {
    let files = std::iter::once(lineage.file.clone()).chain(lineage.inputs());
    for file in files {
        let real = fs::canonicalize(&file).unwrap_or_else(|_| absolute(&file));
        if real.starts_with(target) || absolute(&file).starts_with(target) {
            return Err(Error::Usage(format!(
                "the output folder {} holds {}, a file of the lineage; kindred replaces its output folder whole, so choose an --out that holds none of the lineage's files (the default is out/{} beside the lineage file)",
                out.display(),
                file.display(),
                lineage.name
            )));
        }
    }
    Ok(())
}

/// Refuses a read-only output folder (or parent) before any work: the swap
/// would fail, or leave a folder kindred cannot delete.
fn refuse_read_only(out: &Path, target: &Path) -> Result<()> {
    use rustix::fs::{Access, access};
    let parent = target.parent().unwrap_or(Path::new("/"));
    let mut folders = vec![parent.to_path_buf()];
    if target.is_dir() {
        folders.push(target.to_path_buf());
        for folder in ["individuals", "pack"] {
            let dir = target.join(folder);
            if dir.is_dir() {
                folders.push(dir);
            }
        }
    }
    for folder in folders {
        if let Err(e) = access(&folder, Access::WRITE_OK | Access::EXEC_OK) {
            return Err(Error::Io {
                action: "write into",
                path: folder.clone(),
                source: std::io::Error::other(format!(
                    "{} is read-only ({e}), so the output {} cannot be replaced; make it writable or choose another --out",
                    folder.display(),
                    out.display()
                )),
            });
        }
    }
    Ok(())
}

/// Takes the exclusive lock beside `target`, waiting for another holder.
fn lock(target: &Path, waiting: &mut dyn FnMut(&str)) -> Result<fs::File> {
    use rustix::fs::{FlockOperation, flock};
    let path = lock_path(target);
    let mut file = fs::OpenOptions::new()
        .read(true)
        .write(true)
        .create(true)
        .truncate(false)
        .open(&path)
        .map_err(|e| Error::io("create the lock file", &path, e))?;
    let io = |e: rustix::io::Errno| Error::io("lock", &path, e.into());
    match flock(&file, FlockOperation::NonBlockingLockExclusive) {
        Ok(()) => {}
        Err(rustix::io::Errno::WOULDBLOCK) => {
            let mut holder = String::new();
            let _ = file.read_to_string(&mut holder);
            let holder = holder.trim();
            waiting(&format!(
                "waiting for another kindred build of {}{} to finish",
                target.display(),
                if holder.is_empty() {
                    String::new()
                } else {
                    format!(" (process {holder})")
                }
            ));
            loop {
                match flock(&file, FlockOperation::LockExclusive) {
                    Ok(()) => break,
                    Err(rustix::io::Errno::INTR) => continue,
                    Err(e) => return Err(io(e)),
                }
            }
        }
        Err(e) => return Err(io(e)),
    }
    // The holder's pid, for the message of the next one to wait.
    let _ = file.set_len(0);
    let _ = file.rewind();
    let _ = writeln!(file, "{}", std::process::id());
    Ok(file)
}

/// A swap by two renames that was interrupted between them left the previous
/// output aside and no target: put it back.
fn restore_aside(target: &Path) -> Result<()> {
    let aside = sibling(target, "kindred-old");
    if !target.exists() && aside.join(MANIFEST).is_file() {
        fs::rename(&aside, target)
            .map_err(|e| Error::io("restore the previous output", &aside, e))?;
    }
    Ok(())
}

/// Removes staging and swap folders left by killed builds (safe: the lock is held).
fn remove_stale(target: &Path) {
    let (Some(parent), Some(name)) = (target.parent(), target.file_name()) else {
        return;
    };
    let prefixes = [
        format!(".{}.kindred-staging", name.to_string_lossy()),
        format!(".{}.kindred-old", name.to_string_lossy()),
    ];
    let Ok(entries) = fs::read_dir(parent) else {
        return;
    };
    for e in entries.flatten() {
        let n = e.file_name().to_string_lossy().into_owned();
        if prefixes.iter().any(|p| n.starts_with(p.as_str())) {
            let _ = fs::remove_dir_all(e.path());
        }
    }
}

/// Whether kindred owns `target` (absent, empty, or a kindred output).
fn check_owned(out: &Path, target: &Path) -> Result<()> {
    let meta = match fs::metadata(target) {
        Ok(m) => m,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(()),
        Err(e) => return Err(Error::io("read", target, e)),
    };
    if !meta.is_dir() {
        return Err(Error::Usage(format!(
            "the output {} exists and is not a folder; choose another --out",
            out.display()
        )));
    }
    let names = entry_names(target)?;
    if names.is_empty() {
        return Ok(());
    }
    let refuse = |what: String, advice: String| {
        Error::Usage(format!(
            "the output folder {} {what}; kindred replaces its output folder whole, so {advice}",
            out.display()
        ))
    };
    let elsewhere = || "choose another --out (a new or empty folder)".to_string();
    let marked = target.join(MARKER);
    if fs::symlink_metadata(&marked).is_ok_and(|m| m.is_file()) {
        if !marker_is_valid(&marked) {
            return Err(refuse(
                "holds a .kindred-output marker this kindred does not recognise".into(),
                elsewhere(),
            ));
        }
    } else if !older_output(&target.join(MANIFEST)) {
        return Err(refuse(
            "is not empty and is not a kindred output (it has no .kindred-output marker)".into(),
            elsewhere(),
        ));
    }
    if let Some(foreign) = foreign_file(target, &names)? {
        return Err(refuse(
            format!("holds {foreign}, which kindred did not write"),
            format!("move {foreign} out of it, or choose another --out"),
        ));
    }
    Ok(())
}

fn entry_names(dir: &Path) -> Result<Vec<String>> {
    let mut names = Vec::new();
    for e in fs::read_dir(dir).map_err(|e| Error::io("read", dir, e))? {
        let e = e.map_err(|e| Error::io("read", dir, e))?;
        names.push(e.file_name().to_string_lossy().into_owned());
    }
    names.sort();
    Ok(names)
}

fn marker_is_valid(path: &Path) -> bool {
    let Ok(text) = read_head(path, MANIFEST_HEAD) else {
        return false;
    };
    serde_json::from_slice::<serde_json::Value>(&text).is_ok_and(|v| {
        v["format"] == MARKER_FORMAT && v["version"] == MARKER_VERSION && v["lineage"].is_string()
    })
}

/// An output of a kindred from before the marker: its manifest starts with
/// the kindred manifest format.
fn older_output(manifest: &Path) -> bool {
    if !fs::symlink_metadata(manifest).is_ok_and(|m| m.is_file()) {
        return false;
    }
    read_head(manifest, MANIFEST_HEAD).is_ok_and(|head| {
        let head = String::from_utf8_lossy(&head);
        head.trim_start().starts_with('{') && head.contains("\"format\": \"kindred.manifest\"")
    })
}

fn read_head(path: &Path, limit: u64) -> std::io::Result<Vec<u8>> {
    let mut bytes = Vec::new();
    fs::File::open(path)?.take(limit).read_to_end(&mut bytes)?;
    Ok(bytes)
}

/// The first file in `target` kindred would not have written, if any.
fn foreign_file(target: &Path, names: &[String]) -> Result<Option<String>> {
    for name in names {
        let path = target.join(name);
        let meta = fs::symlink_metadata(&path).map_err(|e| Error::io("read", &path, e))?;
        let ours = match name.as_str() {
            MARKER | MANIFEST | STATE | ZONES | VIEW_PAGE | crate::shard::RECORD => meta.is_file(),
            "individuals" | "pack" | VIEW_ASSETS => meta.is_dir(),
            _ => false,
        };
        if !ours {
            return Ok(Some(name.clone()));
        }
    }
    // `individuals/` holds one GLB per individual, `pack/` a crowd pack's.
    for folder in ["individuals", "pack"] {
        let dir = target.join(folder);
        if dir.is_dir() {
            for name in entry_names(&dir)? {
                let path = dir.join(&name);
                let is_file = fs::symlink_metadata(&path).is_ok_and(|m| m.is_file());
                if !(is_file && name.ends_with(".glb")) {
                    return Ok(Some(format!("{folder}/{name}")));
                }
            }
        }
    }
    Ok(None)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lineage(dir: &Path) -> Lineage {
        let text = "[lineage]\nname = \"l\"\nseed = 1\n[[founder]]\nid = \"a\"\nsex = \"male\"\ncolour = { skin_1 = [\"A\", \"a\"], skin_2 = [\"B\", \"b\"], eye_1 = [\"E\", \"e\"], eye_2 = [\"F\", \"f\"] }\n";
        crate::config::load_str(&dir.join("l.toml"), text).expect("lineage")
    }

    #[test]
    fn a_folder_with_a_manifest_of_its_own_is_not_kindreds() {
        let dir = tempfile::tempdir().expect("tempdir");
        let web = dir.path().join("web");
        fs::create_dir_all(&web).expect("mkdir");
        fs::write(web.join(MANIFEST), "{}").expect("write");
        fs::write(web.join("index.html"), "x").expect("write");
        let e = Claim::take(&web, &lineage(dir.path()), &mut |_| {}).expect_err("refused");
        assert!(e.to_string().contains("no .kindred-output marker"), "{e}");
    }

    #[test]
    fn a_marked_folder_with_a_foreign_file_is_refused_naming_it() {
        let dir = tempfile::tempdir().expect("tempdir");
        let out = dir.path().join("out");
        fs::create_dir_all(out.join("individuals")).expect("mkdir");
        fs::write(out.join(MARKER), marker("l")).expect("write");
        fs::write(out.join("individuals/notes.txt"), "mine").expect("write");
        let e = Claim::take(&out, &lineage(dir.path()), &mut |_| {}).expect_err("refused");
        assert!(
            e.to_string()
                .contains("holds individuals/notes.txt, which kindred did not write; kindred replaces its output folder whole, so move individuals/notes.txt out of it"),
            "{e}"
        );
    }
}
