//! The shard record (`.kindred-shard.json`): which shard of how many a
//! folder is, and the files it wrote with their sizes and BLAKE3 hashes;
//! [`parse_record`] checks one record on its own, as a pure function (the
//! merge and the fuzz target share it).

use std::collections::HashSet;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

use crate::fingerprint::STATE;
use crate::lineage::{MAX_INDIVIDUALS, is_valid_id};
use crate::manifest::MANIFEST;
use crate::output::ZONES;
use crate::paths::shown;

/// The record a shard writes last: which shard of which run, and its files.
pub const RECORD: &str = ".kindred-shard.json";

/// The record's `format` field.
pub const FORMAT: &str = "kindred.shard";

/// The record's version. Version 2 added the BLAKE3 hashes and the shared
/// files; a version-1 record (sizes only) is refused: re-run the shard.
pub const VERSION: u32 = 2;

/// The most shards of one run (`N` of `--shard K/N`, a record's `of`): the
/// individuals limit ([`MAX_INDIVIDUALS`]), since a shard owns at least one
/// individual or pack part to be of use.
pub const MAX_SHARDS: usize = MAX_INDIVIDUALS;

/// The largest record a merge reads: a shard of a 2,000,000-individual run
/// lists at most that many files, about 200 bytes each.
pub const MAX_RECORD_BYTES: u64 = 512 << 20;

/// The files every shard of one run writes whole and identically; the merge
/// checks they agree and keeps one copy.
pub(super) const SHARED: [&str; 3] = [MANIFEST, STATE, ZONES];

/// The folders a shard's units are written into: one GLB per individual, or
/// a crowd pack's parts.
pub(super) const UNIT_FOLDERS: [&str; 2] = ["individuals", "pack"];

/// Shard `index` of `count` (0-based: `--shard 0/4` … `--shard 3/4`, as a
/// Kubernetes `JOB_COMPLETION_INDEX` counts).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    /// 0-based index.
    pub index: usize,
    /// Number of shards.
    pub count: usize,
}

impl Shard {
    /// Parses `K/N` with `0 <= K < N <=` [`MAX_SHARDS`].
    pub fn parse(text: &str) -> Result<Shard> {
        let bad = || {
            Error::Usage(format!(
                "--shard {:?} is not K/N with 0 <= K < N <= {MAX_SHARDS} (for example --shard 0/4 … --shard 3/4)",
                shown(text)
            ))
        };
        let (k, n) = text.split_once('/').ok_or_else(bad)?;
        let index: usize = k.trim().parse().map_err(|_| bad())?;
        let count: usize = n.trim().parse().map_err(|_| bad())?;
        if count == 0 || index >= count || count > MAX_SHARDS {
            return Err(bad());
        }
        Ok(Shard { index, count })
    }

    /// Whether unit `u` (an individual, or a pack part) is this shard's.
    pub fn owns(&self, unit: usize) -> bool {
        unit % self.count == self.index
    }
}

/// One file a shard record lists.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(deny_unknown_fields)]
pub struct Entry {
    /// The file, relative to the shard folder (`individuals/ava.glb`).
    pub path: String,
    /// Its size in bytes.
    pub bytes: u64,
    /// The BLAKE3 hash of its bytes, 64 lowercase hexadecimal digits.
    pub blake3: String,
}

/// What [`RECORD`] holds (format [`FORMAT`], version [`VERSION`]).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[serde(deny_unknown_fields)]
pub struct Record {
    /// Always [`FORMAT`].
    pub format: String,
    /// Always [`VERSION`].
    pub version: u32,
    /// The lineage's name.
    pub lineage: String,
    /// The lineage's seed.
    pub seed: u64,
    /// This shard's 0-based index, below `of`.
    pub shard: u64,
    /// The number of shards of the run, 1 to [`MAX_SHARDS`].
    pub of: u64,
    /// The units this shard wrote (`individuals/<id>.glb` or
    /// `pack/part-NNNNN.glb`), each once.
    pub files: Vec<Entry>,
    /// The files every shard writes identically (`manifest.json`,
    /// `.kindred-state.json`, `zones.json`), each once.
    pub shared: Vec<Entry>,
}

/// A BLAKE3 hash as the record writes it.
pub(super) fn hex(hash: &blake3::Hash) -> String {
    hash.to_hex().to_string()
}

/// Why a listed path is not a unit a shard may write, or `None` if it is
/// one: relative, directly inside `individuals/` or `pack/`, a GLB named by
/// an id.
pub(super) fn bad_unit_path(path: &str) -> Option<&'static str> {
    if path.starts_with('/') {
        return Some("is an absolute path (a record names files relative to its shard folder)");
    }
    if path.split('/').any(|c| c == "..") {
        return Some("climbs out of its folder with `..`");
    }
    if SHARED.contains(&path) || path == RECORD {
        return Some(
            "is a shared file, not one of the shard's own (a record lists those under \"shared\")",
        );
    }
    let Some((folder, name)) = path.split_once('/') else {
        return Some("is not inside individuals/ or pack/");
    };
    if !UNIT_FOLDERS.contains(&folder) {
        return Some("is not inside individuals/ or pack/");
    }
    if name.contains('/') {
        return Some("is not directly inside individuals/ or pack/");
    }
    match name.strip_suffix(".glb") {
        Some(stem) if is_valid_id(stem) => None,
        _ => Some("is not a GLB named by an id (individuals/<id>.glb or pack/part-NNNNN.glb)"),
    }
}

/// Whether `text` is a BLAKE3 hash as the record writes it.
pub(super) fn is_hash(text: &str) -> bool {
    text.len() == 64
        && text
            .bytes()
            .all(|b| b.is_ascii_digit() || (b'a'..=b'f').contains(&b))
}

/// An entry quoted for a message (cut, control characters escaped).
pub(super) fn quoted(path: &str) -> String {
    format!("{:?}", shown(path))
}

/// Parses and checks a shard record on its own, without the file system:
/// the format and version, `1 <= of <=` [`MAX_SHARDS`], `shard < of`, a
/// valid lineage name, every file relative to the shard, directly inside
/// `individuals/` or `pack/` (one of them for the whole record), a GLB named
/// by an id, listed once with a well-formed hash, and each shared file once.
/// The error is the sentence saying what is wrong (naming the entry), to
/// follow the shard folder's name.
pub fn parse_record(text: &str) -> std::result::Result<Record, String> {
    let record: Record = serde_json::from_str(text)
        .map_err(|e| format!("its {RECORD} is not a shard record ({e})"))?;
    if record.format != FORMAT {
        return Err(format!(
            "its {RECORD} has format {}, not {FORMAT:?}",
            quoted(&record.format)
        ));
    }
    if record.version != VERSION {
        return Err(format!(
            "its {RECORD} is a version-{} record, not version {VERSION} (a record with hashes)",
            record.version
        ));
    }
    if record.of == 0 || record.of > MAX_SHARDS as u64 {
        return Err(format!(
            "its {RECORD} says it is one of {} shards; a run has 1 to {MAX_SHARDS}",
            record.of
        ));
    }
    if record.shard >= record.of {
        return Err(format!(
            "its {RECORD} says it is shard {} of {}, but shards count from 0 to {}",
            record.shard,
            record.of,
            record.of - 1
        ));
    }
    if !is_valid_id(&record.lineage) {
        return Err(format!(
            "its {RECORD} names the lineage {}, which is not a valid lineage name",
            quoted(&record.lineage)
        ));
    }
    if record.files.len() > MAX_INDIVIDUALS {
        return Err(format!(
            "its {RECORD} lists {} files, more than the {MAX_INDIVIDUALS} individuals a lineage may hold",
            record.files.len()
        ));
    }
    let mut listed = HashSet::with_capacity(record.files.len());
    let mut folder: Option<&str> = None;
    for e in &record.files {
        if let Some(why) = bad_unit_path(&e.path) {
            return Err(format!(
                "its {RECORD} lists {}, which {why}",
                quoted(&e.path)
            ));
        }
        if !listed.insert(e.path.as_str()) {
            return Err(format!(
                "its {RECORD} lists {} twice; a shard writes each file once",
                quoted(&e.path)
            ));
        }
        let here = e.path.split('/').next().unwrap_or_default();
        match folder {
            Some(f) if f != here => {
                return Err(format!(
                    "its {RECORD} lists {} beside files in {f}/; a shard writes GLBs or a pack, not both",
                    quoted(&e.path)
                ));
            }
            _ => folder = Some(here),
        }
        if !is_hash(&e.blake3) {
            return Err(format!(
                "its {RECORD} gives {} the hash {}, which is not 64 lowercase hexadecimal digits",
                quoted(&e.path),
                quoted(&e.blake3)
            ));
        }
    }
    let mut shared = HashSet::new();
    for e in &record.shared {
        if !SHARED.contains(&e.path.as_str()) {
            return Err(format!(
                "its {RECORD} lists {} as a shared file; the shared files are {}",
                quoted(&e.path),
                SHARED.join(", ")
            ));
        }
        if !shared.insert(e.path.as_str()) {
            return Err(format!(
                "its {RECORD} lists the shared file {} twice",
                quoted(&e.path)
            ));
        }
        if !is_hash(&e.blake3) {
            return Err(format!(
                "its {RECORD} gives {} the hash {}, which is not 64 lowercase hexadecimal digits",
                quoted(&e.path),
                quoted(&e.blake3)
            ));
        }
    }
    if let Some(missing) = SHARED.iter().find(|s| !shared.contains(**s)) {
        return Err(format!(
            "its {RECORD} does not list the shared file {missing}"
        ));
    }
    Ok(record)
}
