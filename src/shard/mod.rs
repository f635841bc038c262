//! Shards: `kindred run --shard K/N` writes only the K-th of N disjoint
//! parts of a lineage's output, and `kindred merge` joins the N shard
//! folders into the folder an unsharded run writes, byte for byte.
//!
//! A shard's *units* are individuals (`individuals/<id>.glb`) or, for a
//! crowd pack, pack parts (`pack/part-NNNNN.glb`); unit `u` belongs to shard
//! `u mod N`. Genotypes are cheap, so every shard breeds the whole pedigree
//! and writes the whole manifest, fingerprint state and zones (identical in
//! every shard), plus [`RECORD`], which lists the files it wrote with their
//! sizes and BLAKE3 hashes. A shard folder is swapped in whole like any
//! output ([`crate::output`]), so a shard killed mid-way leaves no record (or
//! the previous one): it is simply re-run.
//!
//! A merge trusts nothing in a shard folder. It checks, before it writes
//! anything (not even the output's lock file):
//!
//! 1. each record on its own ([`parse_record`], a pure function): its
//!    format, `shard < of`, `1 <= of <=` [`MAX_SHARDS`], every listed file
//!    relative to the shard, directly inside `individuals/` or `pack/`, a
//!    GLB named by an id, listed once;
//! 2. the records together: shards 0..N of one run (lineage, seed, N), each
//!    once, no file listed by two shards, the same shared files;
//! 3. each shard's files: regular files (not symlinks, not folders, in a
//!    real `individuals/` or `pack/` folder), of the listed size and hash.
//!
//! Only then does it claim the output with the same ownership rules and
//! atomic swap as `run` ([`crate::claim`]), and hard-link (or copy) the
//! files it checked into a fresh staging folder, never over an existing file;
//! a file that changed between the check and the link is refused. Every
//! refusal is [`Error::Shard`] (exit code 8) and names the shard folder and
//! the entry.

use std::collections::{BTreeMap, HashMap};
use std::fmt;
use std::fs::{self, File};
use std::io::{Read, Write};
use std::os::unix::fs::{MetadataExt, OpenOptionsExt};
use std::path::{Path, PathBuf};

use rayon::prelude::*;

mod record;

pub use record::*;
use record::{SHARED, hex, quoted};

use crate::claim::Claim;
use crate::error::{Error, Result};
use crate::input::{ReadError, read_limited};
use crate::output::Staging;

/// Which file a checked entry was: its inode, size, modification time and
/// hash, so that the link made later is known to be that file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Identity {
    dev: u64,
    ino: u64,
    bytes: u64,
    mtime: (i64, i64),
    hash: blake3::Hash,
}

/// Why a shard's file cannot be taken.
enum FileError {
    /// Missing, a symlink, a folder, a FIFO...: the sentence after its name.
    Kind(String),
    /// The system refused to read it.
    Io(std::io::Error),
}

impl fmt::Display for FileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FileError::Kind(why) => f.write_str(why),
            FileError::Io(e) => write!(f, "cannot be read ({e})"),
        }
    }
}

/// Opens a regular file without following a symlink in its last component
/// and without blocking on a FIFO.
fn open_regular(path: &Path) -> std::result::Result<(File, fs::Metadata), FileError> {
    let flags = rustix::fs::OFlags::NOFOLLOW | rustix::fs::OFlags::NONBLOCK;
    let file = fs::OpenOptions::new()
        .read(true)
        .custom_flags(flags.bits() as i32)
        .open(path)
        .map_err(|e| {
            if e.kind() == std::io::ErrorKind::NotFound {
                FileError::Kind("is missing".into())
            } else if e.raw_os_error() == Some(rustix::io::Errno::LOOP.raw_os_error()) {
                FileError::Kind("is a symlink, not a regular file".into())
            } else {
                FileError::Io(e)
            }
        })?;
    let meta = file.metadata().map_err(FileError::Io)?;
    if meta.is_dir() {
        return Err(FileError::Kind("is a folder, not a regular file".into()));
    }
    if !meta.is_file() {
        return Err(FileError::Kind("is not a regular file".into()));
    }
    Ok((file, meta))
}

/// A regular file's identity, its bytes hashed.
fn identify(path: &Path) -> std::result::Result<Identity, FileError> {
    let (mut file, meta) = open_regular(path)?;
    let mut hasher = blake3::Hasher::new();
    hasher.update_reader(&mut file).map_err(FileError::Io)?;
    Ok(Identity {
        dev: meta.dev(),
        ino: meta.ino(),
        bytes: hasher.count(),
        mtime: (meta.mtime(), meta.mtime_nsec()),
        hash: hasher.finalize(),
    })
}

/// Writes a shard's record into its staging folder (after its files): each
/// file's size and hash, read back from the staging folder.
pub fn write_record(
    staging: &Staging,
    lineage: &str,
    seed: u64,
    shard: Shard,
    files: &[String],
) -> Result<()> {
    let entry = |f: &str| -> Result<Entry> {
        let path = staging.dir().join(f);
        let id = identify(&path).map_err(|e| match e {
            FileError::Io(e) => Error::io("read", &path, e),
            FileError::Kind(why) => Error::io(
                "read",
                &path,
                std::io::Error::new(std::io::ErrorKind::InvalidData, why),
            ),
        })?;
        Ok(Entry {
            path: f.to_string(),
            bytes: id.bytes,
            blake3: hex(&id.hash),
        })
    };
    let listed: Vec<Entry> = files.par_iter().map(|f| entry(f)).collect::<Result<_>>()?;
    let shared: Vec<Entry> = SHARED.iter().map(|f| entry(f)).collect::<Result<_>>()?;
    let record = Record {
        format: FORMAT.into(),
        version: VERSION,
        lineage: lineage.into(),
        seed,
        shard: shard.index as u64,
        of: shard.count as u64,
        files: listed,
        shared,
    };
    let text = serde_json::to_string(&record).unwrap_or_default();
    staging.write(RECORD, text.as_bytes())
}

/// What a merge did.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MergeReport {
    /// Lineage name.
    pub lineage: String,
    /// Shards merged.
    pub shards: usize,
    /// Files joined (GLBs or pack parts).
    pub files: usize,
}

/// A refusal naming the shard folder: `what` follows its name.
fn bad_shard(dir: &Path, what: impl fmt::Display) -> Error {
    Error::Shard(format!(
        "the shard folder {} cannot be merged: {what}; re-run its `kindred run --shard K/N --out {}` and merge again",
        dir.display(),
        dir.display()
    ))
}

/// Reads and checks a shard folder's record ([`parse_record`]).
fn read_record(dir: &Path) -> Result<Record> {
    match fs::metadata(dir) {
        Ok(m) if m.is_dir() => {}
        Ok(_) => return Err(bad_shard(dir, "it is not a folder")),
        Err(_) => {
            return Err(bad_shard(
                dir,
                "it does not exist, so it is not a complete shard (its run did not finish, or did not start)",
            ));
        }
    }
    let path = dir.join(RECORD);
    let bytes = read_limited(&path, MAX_RECORD_BYTES).map_err(|e| match e {
        ReadError::NotFound => bad_shard(
            dir,
            format!("it holds no {RECORD}, so it is not a complete shard (its run did not finish)"),
        ),
        e => bad_shard(dir, format!("its {RECORD} {}", e.message())),
    })?;
    let text = String::from_utf8(bytes)
        .map_err(|_| bad_shard(dir, format!("its {RECORD} is not UTF-8 text")))?;
    parse_record(&text).map_err(|why| bad_shard(dir, why))
}

/// Checks a shard's files against its record (regular files in a real unit
/// folder, the listed size and hash): their identities in record order, then
/// the shared files' in [`SHARED`] order.
fn check_files(dir: &Path, record: &Record) -> Result<(Vec<Identity>, Vec<Identity>)> {
    if let Some(first) = record.files.first() {
        let folder = first.path.split('/').next().unwrap_or_default();
        let at = dir.join(folder);
        match fs::symlink_metadata(&at) {
            Ok(m) if m.is_dir() => {}
            Ok(m) if m.file_type().is_symlink() => {
                return Err(bad_shard(
                    dir,
                    format!("its {folder}/ is a symlink, not a folder of its own"),
                ));
            }
            _ => return Err(bad_shard(dir, format!("it has no {folder}/ folder"))),
        }
    }
    let check = |e: &Entry| -> std::result::Result<Identity, String> {
        let id = identify(&dir.join(&e.path))
            .map_err(|why| format!("{} (listed in its {RECORD}) {why}", quoted(&e.path)))?;
        if id.bytes != e.bytes {
            return Err(format!(
                "{} is {} bytes, but its {RECORD} lists {} bytes: it changed after the shard's run",
                quoted(&e.path),
                id.bytes,
                e.bytes
            ));
        }
        if hex(&id.hash) != e.blake3 {
            return Err(format!(
                "{} does not hold the bytes its {RECORD} lists (its BLAKE3 hash differs): it changed after the shard's run",
                quoted(&e.path)
            ));
        }
        Ok(id)
    };
    // In parallel, but the first problem in record order is the one reported.
    let results: Vec<_> = record.files.par_iter().map(check).collect();
    let mut files = Vec::with_capacity(results.len());
    for r in results {
        files.push(r.map_err(|why| bad_shard(dir, why))?);
    }
    let mut shared = Vec::with_capacity(SHARED.len());
    for name in SHARED {
        let e = record
            .shared
            .iter()
            .find(|e| e.path == name)
            .ok_or_else(|| bad_shard(dir, format!("its {RECORD} does not list {name}")))?;
        shared.push(check(e).map_err(|why| bad_shard(dir, why))?);
    }
    Ok((files, shared))
}

/// Checks that the records are shards 0..N of one run, each once, with the
/// same shared files, no unit listed by two of them, and all GLBs or all a
/// pack.
fn check_together<'a>(dirs: &'a [PathBuf], records: &'a [Record]) -> Result<()> {
    let (first_dir, first) = (&dirs[0], &records[0]);
    let n = first.of;
    let mut seen: BTreeMap<u64, &Path> = BTreeMap::new();
    for (dir, r) in dirs.iter().zip(records) {
        if (r.lineage.as_str(), r.seed, r.of) != (first.lineage.as_str(), first.seed, n) {
            return Err(Error::Shard(format!(
                "{} is shard {}/{} of lineage {:?} (seed {}), but {} is of {:?} (seed {}) in {} shards; merge the shards of one run",
                dir.display(),
                r.shard,
                r.of,
                r.lineage,
                r.seed,
                first_dir.display(),
                first.lineage,
                first.seed,
                n
            )));
        }
        if let Some(other) = seen.insert(r.shard, dir) {
            return Err(Error::Shard(format!(
                "{} and {} are both shard {}/{n}; give each shard once",
                other.display(),
                dir.display(),
                r.shard
            )));
        }
    }
    if seen.len() as u64 != n {
        const SHOWN: usize = 10;
        let missing: Vec<u64> = (0..n)
            .filter(|k| !seen.contains_key(k))
            .take(SHOWN + 1)
            .collect();
        let mut list: Vec<String> = missing
            .iter()
            .take(SHOWN)
            .map(|k| format!("{k}/{n}"))
            .collect();
        if missing.len() > SHOWN {
            list.push(format!("… ({} in all)", n - seen.len() as u64));
        }
        return Err(Error::Shard(format!(
            "shard {} missing: run `kindred run --shard K/{n}` for it and merge all {n} shard folders",
            list.join(", ")
        )));
    }
    for (dir, r) in dirs.iter().zip(records).skip(1) {
        for name in SHARED {
            let of = |r: &'a Record| r.shared.iter().find(|e| e.path == name);
            if of(r) != of(first) {
                return Err(Error::Shard(format!(
                    "{} and {} hold different {name}: they are shards of different runs (inputs changed between them); re-run every shard",
                    first_dir.display(),
                    dir.display()
                )));
            }
        }
    }
    let mut owner: HashMap<&str, &Path> = HashMap::new();
    let mut folders: Option<(&str, &Path)> = None;
    for (dir, r) in dirs.iter().zip(records) {
        for e in &r.files {
            if let Some(other) = owner.insert(e.path.as_str(), dir) {
                return Err(Error::Shard(format!(
                    "{} and {} both list {} in their {RECORD}; a file belongs to one shard, so re-run both",
                    other.display(),
                    dir.display(),
                    quoted(&e.path)
                )));
            }
        }
        if let Some(e) = r.files.first() {
            let folder = e.path.split('/').next().unwrap_or_default();
            match folders {
                Some((f, other)) if f != folder => {
                    return Err(Error::Shard(format!(
                        "{} holds {f}/ files but {} holds {folder}/ files: merge the shards of one run",
                        other.display(),
                        dir.display()
                    )));
                }
                _ => folders = Some((folder, dir)),
            }
        }
    }
    Ok(())
}

/// Puts a checked file into the staging folder: a hard link where the file
/// system allows it (then checked to be the very file that was hashed),
/// else a copy hashed as it is made. Never writes over an existing file.
fn place(shard: &Path, from: &Path, to: &Path, id: &Identity) -> Result<()> {
    let changed = || {
        bad_shard(
            shard,
            format!("{} changed while the merge read it", from.display()),
        )
    };
    match fs::hard_link(from, to) {
        Ok(()) => {
            let m = fs::symlink_metadata(to).map_err(|e| Error::io("read", to, e))?;
            if (m.dev(), m.ino(), m.len(), (m.mtime(), m.mtime_nsec()))
                != (id.dev, id.ino, id.bytes, id.mtime)
            {
                return Err(changed());
            }
            Ok(())
        }
        Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => Err(Error::io("create", to, e)),
        Err(_) => {
            let (mut src, _) = open_regular(from)
                .map_err(|why| bad_shard(shard, format!("{} {why}", from.display())))?;
            let mut dst = fs::OpenOptions::new()
                .write(true)
                .create_new(true)
                .open(to)
                .map_err(|e| Error::io("create", to, e))?;
            let mut hasher = blake3::Hasher::new();
            let mut buffer = vec![0u8; 1 << 20];
            loop {
                let n = src
                    .read(&mut buffer)
                    .map_err(|e| Error::io("read", from, e))?;
                if n == 0 {
                    break;
                }
                hasher.update(&buffer[..n]);
                dst.write_all(&buffer[..n])
                    .map_err(|e| Error::io("write", to, e))?;
            }
            if hasher.finalize() != id.hash {
                return Err(changed());
            }
            Ok(())
        }
    }
}

/// Joins shard folders into `out`: refuses (before writing anything) a set
/// that is not shards 0..N of one run, or holds an invalid or incomplete
/// shard (see the module documentation for every check).
pub fn merge(dirs: &[PathBuf], out: &Path) -> Result<MergeReport> {
    if dirs.is_empty() {
        return Err(Error::Usage("kindred merge needs the shard folders".into()));
    }
    // 1. Each record on its own, 2. together (both cheap), 3. each shard's
    // files (every byte read once). Nothing is written before the claim.
    let records: Vec<Record> = dirs.iter().map(|d| read_record(d)).collect::<Result<_>>()?;
    check_together(dirs, &records)?;
    let checked: Vec<(Vec<Identity>, Vec<Identity>)> = dirs
        .iter()
        .zip(&records)
        .map(|(d, r)| check_files(d, r))
        .collect::<Result<_>>()?;

    let first = &records[0];
    let claim = Claim::take_for_merge(out, &first.lineage, dirs, &mut |m| eprintln!("{m}"))?;
    let staging = Staging::begin(&claim)?;
    let pack = records
        .iter()
        .flat_map(|r| &r.files)
        .any(|e| e.path.starts_with("pack/"));
    if pack {
        let folder = staging.dir().join("pack");
        fs::create_dir(&folder).map_err(|e| Error::io("create", &folder, e))?;
        let individuals = staging.dir().join("individuals");
        fs::remove_dir(&individuals).map_err(|e| Error::io("remove", &individuals, e))?;
    }
    let mut files = 0;
    for ((dir, r), (ids, _)) in dirs.iter().zip(&records).zip(&checked) {
        for (e, id) in r.files.iter().zip(ids) {
            place(dir, &dir.join(&e.path), &staging.dir().join(&e.path), id)?;
            files += 1;
        }
    }
    for (name, id) in SHARED.iter().zip(&checked[0].1) {
        place(&dirs[0], &dirs[0].join(name), &staging.dir().join(name), id)?;
    }
    staging.commit()?;
    Ok(MergeReport {
        lineage: first.lineage.clone(),
        shards: records.len(),
        files,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const HASH: &str = "af1349b9f5f9a1a6a0404dea36dcc9499bcb25c9adc112b7cc9a93cae41f3262";

    fn record(files: &[&str]) -> String {
        let entry = |p: &str| serde_json::json!({ "path": p, "bytes": 0, "blake3": HASH });
        serde_json::json!({
            "format": FORMAT,
            "version": VERSION,
            "lineage": "case1",
            "seed": 1,
            "shard": 0,
            "of": 2,
            "files": files.iter().map(|p| entry(p)).collect::<Vec<_>>(),
            "shared": SHARED.iter().map(|p| entry(p)).collect::<Vec<_>>(),
        })
        .to_string()
    }

    #[test]
    fn a_record_names_units_inside_its_folders_once() {
        let ok = parse_record(&record(&["individuals/ava.glb", "individuals/eli.glb"]));
        assert!(ok.is_ok(), "{ok:?}");
        assert!(parse_record(&record(&["pack/part-00000.glb"])).is_ok());
        for (files, says) in [
            (&["/home/me/notes.txt"][..], "absolute"),
            (&["../x.glb"][..], "`..`"),
            (&["individuals/../../x.glb"][..], "`..`"),
            (&["individuals/a.glb", "individuals/a.glb"][..], "twice"),
            (&["manifest.json"][..], "shared file"),
            (&[".kindred-shard.json"][..], "shared file"),
            (&["notes.txt"][..], "not inside"),
            (&["viewer/x.glb"][..], "not inside"),
            (&["individuals/sub/x.glb"][..], "not directly inside"),
            (&["individuals/"][..], "not a GLB"),
            (&["individuals/.x.glb"][..], "not a GLB"),
            (&["individuals/a.txt"][..], "not a GLB"),
            (
                &["individuals/a.glb", "pack/part-00000.glb"][..],
                "not both",
            ),
        ] {
            let e = parse_record(&record(files)).expect_err(files[0]);
            assert!(e.contains(says), "{files:?}: {e}");
        }
    }

    #[test]
    fn a_record_bounds_its_shard_and_count() {
        let with = |shard: &str, of: &str| {
            record(&[])
                .replace("\"shard\":0", &format!("\"shard\":{shard}"))
                .replace("\"of\":2", &format!("\"of\":{of}"))
        };
        assert!(parse_record(&with("1", "2")).is_ok());
        assert!(parse_record(&with("2", "2")).is_err());
        assert!(parse_record(&with("0", "0")).is_err());
        assert!(parse_record(&with("0", "1000000000000")).is_err());
        assert!(parse_record(&with("0", "18446744073709551615")).is_err());
        assert!(parse_record(&with("0", "18446744073709551616")).is_err());
        assert!(parse_record(&with("-1", "2")).is_err());
        assert!(Shard::parse("0/1000000000000").is_err());
        assert!(Shard::parse(&format!("0/{MAX_SHARDS}")).is_ok());
        assert!(Shard::parse(&format!("0/{}", MAX_SHARDS + 1)).is_err());
    }

    #[test]
    fn a_record_lists_well_formed_hashes_and_every_shared_file() {
        let bad = record(&["individuals/a.glb"]).replacen(HASH, "xyz", 1);
        assert!(
            parse_record(&bad)
                .expect_err("hash")
                .contains("hexadecimal")
        );
        let v1 = record(&[]).replace("\"version\":2", "\"version\":1");
        assert!(parse_record(&v1).expect_err("v1").contains("version-1"));
        let text = record(&[]);
        let mut value: serde_json::Value = serde_json::from_str(&text).expect("json");
        value["shared"].as_array_mut().expect("array").pop();
        let e = parse_record(&value.to_string()).expect_err("shared");
        assert!(e.contains("does not list the shared file"), "{e}");
    }
}
