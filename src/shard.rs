//! Shards: `kindred run --shard K/N` writes only the K-th of N disjoint
//! parts of a lineage's output, and `kindred merge` joins the N shard
//! folders into the folder an unsharded run writes, byte for byte.
//!
//! A shard's *units* are individuals (`individuals/<id>.glb`) or, for a
//! crowd pack, pack parts (`pack/part-NNNNN.glb`); unit `u` belongs to shard
//! `u mod N`. Genotypes are cheap, so every shard breeds the whole pedigree
//! and writes the whole manifest, fingerprint state and zones (identical in
//! every shard), plus [`RECORD`], which lists the files it wrote. A shard folder
//! is swapped in whole like any output ([`crate::output`]), so a shard killed
//! mid-way leaves no record (or the previous one): it is simply re-run. A
//! merge checks that it has shards 0..N of one run, each complete, before it
//! writes anything, and writes its output with the same ownership rules and
//! atomic swap as `run` ([`crate::claim`]).

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::claim::Claim;
use crate::error::{Error, Result};
use crate::fingerprint::STATE;
use crate::manifest::MANIFEST;
use crate::output::{Staging, ZONES};

/// The record a shard writes last: which shard of which run, and its files.
pub const RECORD: &str = ".kindred-shard.json";

/// The files every shard of one run writes whole and identically; the merge
/// checks they agree and keeps one copy.
const SHARED: [&str; 3] = [MANIFEST, STATE, ZONES];
/// The record's `format` field.
const FORMAT: &str = "kindred.shard";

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
    /// Parses `K/N` with `0 <= K < N`.
    pub fn parse(text: &str) -> Result<Shard> {
        let bad = || {
            Error::Usage(format!(
                "--shard {text:?} is not K/N with 0 <= K < N (for example --shard 0/4 … --shard 3/4)"
            ))
        };
        let (k, n) = text.split_once('/').ok_or_else(bad)?;
        let index: usize = k.trim().parse().map_err(|_| bad())?;
        let count: usize = n.trim().parse().map_err(|_| bad())?;
        if count == 0 || index >= count {
            return Err(bad());
        }
        Ok(Shard { index, count })
    }

    /// Whether unit `u` (an individual, or a pack part) is this shard's.
    pub fn owns(&self, unit: usize) -> bool {
        unit % self.count == self.index
    }
}

/// What [`RECORD`] holds.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
struct Record {
    format: String,
    version: u32,
    lineage: String,
    seed: u64,
    shard: usize,
    of: usize,
    /// The files this shard wrote, relative to its folder, with their sizes.
    files: Vec<(String, u64)>,
}

/// Writes a shard's record into its staging folder (after its files).
pub fn write_record(
    staging: &Staging,
    lineage: &str,
    seed: u64,
    shard: Shard,
    files: &[String],
) -> Result<()> {
    let mut listed = Vec::with_capacity(files.len());
    for f in files {
        let path = staging.dir().join(f);
        let len = std::fs::metadata(&path)
            .map_err(|e| Error::io("read", &path, e))?
            .len();
        listed.push((f.clone(), len));
    }
    let record = Record {
        format: FORMAT.into(),
        version: 1,
        lineage: lineage.into(),
        seed,
        shard: shard.index,
        of: shard.count,
        files: listed,
    };
    let text = serde_json::to_string(&record).unwrap_or_default();
    staging.write(RECORD, text.as_bytes())
}

/// A hard link where the file system allows it, else a copy.
fn link_or_copy(from: &Path, to: &Path) -> Result<()> {
    if std::fs::hard_link(from, to).is_err() {
        std::fs::copy(from, to).map_err(|e| Error::io("copy", from, e))?;
    }
    Ok(())
}

/// Whether two files hold the same bytes, read a chunk at a time.
fn same_file(a: &Path, b: &Path) -> Result<bool> {
    use std::io::Read;
    let open = |p: &Path| std::fs::File::open(p).map_err(|e| Error::io("read", p, e));
    let (mut fa, mut fb) = (open(a)?, open(b)?);
    let len = |f: &std::fs::File, p: &Path| {
        f.metadata()
            .map(|m| m.len())
            .map_err(|e| Error::io("read", p, e))
    };
    if len(&fa, a)? != len(&fb, b)? {
        return Ok(false);
    }
    let (mut ba, mut bb) = (vec![0u8; 1 << 20], vec![0u8; 1 << 20]);
    loop {
        let n = fa.read(&mut ba).map_err(|e| Error::io("read", a, e))?;
        if n == 0 {
            return Ok(true);
        }
        fb.read_exact(&mut bb[..n])
            .map_err(|e| Error::io("read", b, e))?;
        if ba[..n] != bb[..n] {
            return Ok(false);
        }
    }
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

fn read_record(dir: &Path) -> Result<Record> {
    let path = dir.join(RECORD);
    let incomplete = |why: String| {
        Error::Usage(format!(
            "{} is not a complete shard ({why}); re-run its `kindred run --shard K/N --out {}` and merge again",
            dir.display(),
            dir.display()
        ))
    };
    let text =
        std::fs::read_to_string(&path).map_err(|e| incomplete(format!("no {RECORD}: {e}")))?;
    let record: Record = serde_json::from_str(&text)
        .map_err(|e| incomplete(format!("{RECORD} is not a shard record: {e}")))?;
    if record.format != FORMAT || record.version != 1 {
        return Err(incomplete(format!(
            "{RECORD} is not a version-1 shard record"
        )));
    }
    for (f, len) in &record.files {
        let file = dir.join(f);
        let actual = std::fs::metadata(&file).map(|m| m.len()).ok();
        if actual != Some(*len) {
            return Err(incomplete(format!("{f} is missing or has changed")));
        }
    }
    Ok(record)
}

/// Joins shard folders into `out`: refuses (before writing anything) a set
/// that is not shards 0..N of one run, or holds an incomplete shard.
pub fn merge(dirs: &[PathBuf], out: &Path) -> Result<MergeReport> {
    if dirs.is_empty() {
        return Err(Error::Usage("kindred merge needs the shard folders".into()));
    }
    let records: Vec<Record> = dirs.iter().map(|d| read_record(d)).collect::<Result<_>>()?;
    let first = &records[0];
    let n = first.of;
    let mut seen: Vec<Option<&Path>> = vec![None; n];
    for (dir, r) in dirs.iter().zip(&records) {
        if (r.lineage.as_str(), r.seed, r.of) != (first.lineage.as_str(), first.seed, n) {
            return Err(Error::Usage(format!(
                "{} is shard {}/{} of lineage {:?} (seed {}), but {} is of {:?} (seed {}) in {} shards; merge the shards of one run",
                dir.display(),
                r.shard,
                r.of,
                r.lineage,
                r.seed,
                dirs[0].display(),
                first.lineage,
                first.seed,
                n
            )));
        }
        if let Some(other) = seen[r.shard].replace(dir) {
            return Err(Error::Usage(format!(
                "{} and {} are both shard {}/{n}; give each shard once",
                other.display(),
                dir.display(),
                r.shard
            )));
        }
    }
    let missing: Vec<String> = (0..n)
        .filter(|&k| seen[k].is_none())
        .map(|k| format!("{k}/{n}"))
        .collect();
    if !missing.is_empty() {
        return Err(Error::Usage(format!(
            "shard {} missing: run `kindred run --shard K/{n}` for it and merge all {n} shard folders",
            missing.join(", ")
        )));
    }
    // The shared files are the same in every shard of one run (compared in
    // chunks: a million individuals' manifest is 2 GB).
    for dir in &dirs[1..] {
        for name in SHARED {
            if !same_file(&dirs[0].join(name), &dir.join(name))? {
                return Err(Error::Usage(format!(
                    "{} and {} hold different {name}: they are shards of different runs (inputs changed between them); re-run every shard",
                    dirs[0].display(),
                    dir.display()
                )));
            }
        }
    }

    let claim = Claim::take_for_merge(out, &first.lineage, dirs, &mut |m| eprintln!("{m}"))?;
    let staging = Staging::begin(&claim)?;
    let pack = records
        .iter()
        .flat_map(|r| &r.files)
        .any(|(f, _)| f.starts_with("pack/"));
    if pack {
        let folder = staging.dir().join("pack");
        std::fs::create_dir(&folder).map_err(|e| Error::io("create", &folder, e))?;
        let individuals = staging.dir().join("individuals");
        std::fs::remove_dir(&individuals).map_err(|e| Error::io("remove", &individuals, e))?;
    }
    let mut files = 0;
    for (dir, r) in dirs.iter().zip(&records) {
        for (f, _) in &r.files {
            link_or_copy(&dir.join(f), &staging.dir().join(f))?;
            files += 1;
        }
    }
    for name in SHARED {
        link_or_copy(&dirs[0].join(name), &staging.dir().join(name))?;
    }
    staging.commit()?;
    Ok(MergeReport {
        lineage: first.lineage.clone(),
        shards: n,
        files,
    })
}
