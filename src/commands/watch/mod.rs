//! `kindred watch`: the drop-folder daemon (SPEC section 7).
//!
//! The daemon builds every lineage of a drop folder at start, then rebuilds
//! what each burst of file events affects:
//!
//! - **Which files are lineages.** A top-level `*.toml` of the drop folder is
//!   a lineage when it has a `[lineage]` table (a line `[lineage]`, or a
//!   top-level `lineage` table once parsed). Genome and regions TOMLs have
//!   none and are ignored quietly (they are watched as inputs of the lineages
//!   that name them). Once a file is taken as a lineage it stays one until it
//!   is deleted, so a half-saved or broken lineage file is reported, not
//!   forgotten. TOMLs in sub-folders are never lineages.
//! - **What a change affects.** Each lineage depends on its own TOML and on
//!   every file it names: founder meshes, given averages, the genome, the
//!   regions file and the weight maps. The daemon keeps a map from file to
//!   lineages; a burst rebuilds the lineages of the files it touches (a
//!   removed or renamed folder touches every file under it). When a lineage
//!   file does not load, the files it names are read from its raw TOML (and,
//!   failing that, the last known set is kept), so fixing any of them
//!   triggers the retry. A lineage whose inputs (size, modification time,
//!   inode of each) are exactly those of its last finished build is skipped.
//! - **Within a lineage** only the individuals whose inputs changed are
//!   rewritten: [`crate::build::build`] fingerprints each individual and
//!   hard-links unchanged GLBs from the previous output (same bytes, same
//!   modification time). Note that a computed sex average (no
//!   `female_average` / `male_average` in `[mesh]`) is the mean of that sex's
//!   founders, so editing one founder then changes every individual of its
//!   sex; that is correct, not a missed optimisation.
//! - **Where output goes.** Lineage `L` (its `[lineage] name`) is built into
//!   `OUT/L/` (locked by `OUT/.L.kindred-lock`, as `run` does), and
//!   its status into `OUT/L.status.json` (written atomically): `lineage`,
//!   `file`, `state` (`ok` or `error`), `message`, `started`, `finished` (RFC
//!   3339, UTC), `seconds`, `individuals`, `written`, `reused` (null on
//!   error) and `build` (the daemon's count of attempts of that lineage).
//!   `--tree` saves `OUT/L.blend`, unless the build rewrote nothing and
//!   the manifest is the one of the last tree (Blender is not run again). Nothing is written outside `OUT`. Events
//!   under `OUT` (even when it sits inside the drop folder), editor temporary
//!   files and kindred's scratch names are ignored.
//! - **Files still being written.** Blender writes GLBs in place. A founder
//!   that reads as incomplete (its GLB length header does not match its size
//!   yet) is re-checked every 100 ms and reported only if it is still
//!   incomplete [`WatchOptions::settle`] (3 s) after the last modification of
//!   the lineage's inputs.
//! - **Whole exports.** While an export is in progress (the exporter's
//!   `.kindred-export-*` folder in the drop folder, active within
//!   [`WatchOptions::settle`]), changes are held and built once the export
//!   ends (the folder removed, or `founders.json` written), so an export of
//!   N founders is one build, never a mix of old and new founders
//!   (`settle.rs`).
//! - **Failures.** A bad input is logged on one line (`[watch] L: error:
//!   ...`) and written to the status file; the last good output of `L`
//!   stays as it was (builds are atomic) and the daemon keeps running. Only
//!   a drop folder that cannot be watched stops it; one deleted and recreated
//!   is watched again. An `--out` that is or holds the drop folder is refused.
//! - **Shutdown.** When `shutdown` becomes true (the binary sets it on
//!   SIGINT / SIGTERM) the daemon finishes the build in progress, if any,
//!   starts no other and returns `Ok`: no staging folder is left.
//!
//! Known limits: files named by a lineage outside the drop folder are read
//! but not watched; symbolic links are not resolved when matching events to
//! inputs; `--tree` runs Blender in the daemon's thread (builds wait for it).
//!
//! The module: `graph` (file → lineages that name it, pure), `files` (which
//! event paths matter; what a lineage file names, read raw), `settle`
//! (changes held while an export is in progress), `cache` (file
//! stamps, the mesh cache), `status` (the log line and the status file),
//! `daemon` (the state and the rebuild of one lineage) and `events` (the
//! watcher and the loop over an enum of events); this file is the entry
//! point, [`watch`].

mod cache;
mod daemon;
mod events;
mod files;
mod graph;
mod settle;
mod status;

use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;
use std::sync::mpsc;
use std::time::Duration;

use notify_debouncer_full::DebounceEventResult;

use crate::error::{Error, Result};
use crate::paths::absolute;
use daemon::Daemon;
use events::Watcher;
use status::log;

/// Default debounce delay: a burst of events ends after this much quiet.
pub const DEFAULT_DEBOUNCE: Duration = Duration::from_millis(50);
/// Default wait for a file still being written, after its last modification.
pub const DEFAULT_SETTLE: Duration = Duration::from_secs(3);
/// How often an incomplete file is re-checked.
pub const RETRY_EVERY: Duration = Duration::from_millis(100);

/// How to watch.
#[derive(Clone, Debug)]
pub struct WatchOptions {
    /// The drop folder.
    pub drop_dir: PathBuf,
    /// The output folder (default: `DROP_DIR/out`).
    pub out: Option<PathBuf>,
    /// Poll every this often instead of using the OS's notifications
    /// (network drives, WSL).
    pub poll: Option<Duration>,
    /// Run the Blender tree script after each successful build.
    pub tree: bool,
    /// Debounce delay.
    pub debounce: Duration,
    /// How long a file that reads as incomplete is waited for after the last
    /// modification of the lineage's inputs before it is reported; and how
    /// long an export in progress may stay quiet before its changes are
    /// built anyway (an exporter that crashed).
    pub settle: Duration,
    /// Worker threads per build (`None`: one per core).
    pub jobs: Option<usize>,
}

impl WatchOptions {
    /// Options with the defaults for `drop_dir`.
    pub fn new(drop_dir: impl Into<PathBuf>) -> Self {
        WatchOptions {
            drop_dir: drop_dir.into(),
            out: None,
            poll: None,
            tree: false,
            debounce: DEFAULT_DEBOUNCE,
            settle: DEFAULT_SETTLE,
            jobs: None,
        }
    }

    /// The output folder.
    pub fn out_dir(&self) -> PathBuf {
        self.out
            .clone()
            .unwrap_or_else(|| self.drop_dir.join("out"))
    }
}

/// Refuses an output folder that is the drop folder or holds it: events
/// under the output are ignored, so such a daemon would never build.
fn refuse_output_around_drop(options: &WatchOptions, out: &Path) -> Result<()> {
    let real = |p: &Path| std::fs::canonicalize(p).unwrap_or_else(|_| absolute(p));
    if real(&options.drop_dir).starts_with(real(out)) {
        return Err(Error::Usage(format!(
            "the output {} is the drop folder {} or holds it; the daemon ignores events under its output, so it would never build: choose an --out outside the drop folder (or leave it out for DROP_DIR/out)",
            out.display(),
            options.drop_dir.display()
        )));
    }
    Ok(())
}

/// Watches the drop folder until `shutdown` is set. Returns an error only
/// when the folder cannot be watched at all; bad inputs are reported and
/// waited out.
pub fn watch(options: &WatchOptions, shutdown: &AtomicBool) -> Result<()> {
    if !options.drop_dir.is_dir() {
        return Err(Error::Usage(format!(
            "the drop folder {} does not exist or is not a folder; create it or pass another DROP_DIR",
            options.drop_dir.display()
        )));
    }
    crate::build::worker_threads(options.jobs)?;
    let out = options.out_dir();
    refuse_output_around_drop(options, &out)?;
    std::fs::create_dir_all(&out).map_err(|e| Error::io("create", &out, e))?;
    if !out.is_dir() {
        return Err(Error::Usage(format!(
            "the output {} is not a folder; choose another --out",
            out.display()
        )));
    }

    let (tx, rx) = mpsc::channel::<DebounceEventResult>();
    let cannot = |e: notify::Error| {
        Error::System(format!(
            "cannot watch {}: {e}; try --poll",
            options.drop_dir.display()
        ))
    };
    let mut watcher = Watcher::new(options, tx).map_err(cannot)?;
    let mut daemon = Daemon::new(options, out);
    watcher.watch(&daemon.drop_abs).map_err(cannot)?;
    log(&format!(
        "watching {} ({}), output in {}",
        options.drop_dir.display(),
        match options.poll {
            None => "file notifications".to_string(),
            Some(i) => format!("polling every {} ms", i.as_millis()),
        },
        daemon.out.display()
    ));
    events::run(&mut daemon, &mut watcher, &rx, options, shutdown)?;
    drop(watcher);
    log("stopped");
    Ok(())
}
