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
//!   `--tree` saves `OUT/L.blend`. Nothing is written outside `OUT`. Events
//!   under `OUT` (even when it sits inside the drop folder), editor temporary
//!   files and kindred's scratch names are ignored.
//! - **Files still being written.** Blender writes GLBs in place. A founder
//!   that reads as incomplete (its GLB length header does not match its size
//!   yet) is re-checked every 100 ms and reported only if it is still
//!   incomplete [`WatchOptions::settle`] (3 s) after the last modification of
//!   the lineage's inputs.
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

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc;
use std::time::{Duration, Instant, SystemTime};

use notify::{EventKindMask, PollWatcher, RecommendedWatcher, RecursiveMode};
use notify_debouncer_full::{
    DebounceEventResult, Debouncer, NoCache, RecommendedCache, new_debouncer_opt,
};
use serde_json::{Value, json};

use crate::build::{
    Assets, BuildOptions, BuildReport, MeshProblem, build_claimed, load_assets_with, mesh_error,
    model,
};
use crate::claim::Claim;
use crate::config;
use crate::error::{Error, Result};
use crate::lineage::Lineage;
use crate::mesh::MeshFile;
use crate::mesh::glb;
use crate::output::{is_scratch, write_atomic};
use crate::paths::absolute;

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
    /// modification of the lineage's inputs before it is reported.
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

/// The watcher behind the debouncer: the OS's or polling.
enum Watcher {
    Native(Debouncer<RecommendedWatcher, RecommendedCache>),
    Poll(Debouncer<PollWatcher, NoCache>),
}

impl Watcher {
    fn watch(&mut self, path: &Path) -> notify::Result<()> {
        match self {
            Watcher::Native(d) => d.watch(path, RecursiveMode::Recursive),
            Watcher::Poll(d) => d.watch(path, RecursiveMode::Recursive),
        }
    }

    /// Watches `path` again after it was deleted and recreated: the OS
    /// dropped its watch with the folder.
    fn rearm(&mut self, path: &Path) -> notify::Result<()> {
        let _ = match self {
            Watcher::Native(d) => d.unwatch(path),
            Watcher::Poll(d) => d.unwatch(path),
        };
        self.watch(path)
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
    let config = notify_debouncer_full::Config::default().with_timeout(options.debounce);
    let cannot = |e: notify::Error| {
        Error::System(format!(
            "cannot watch {}: {e}; try --poll",
            options.drop_dir.display()
        ))
    };
    let mut watcher = match options.poll {
        None => Watcher::Native(
            new_debouncer_opt::<_, RecommendedWatcher, _>(config, tx, RecommendedCache::new())
                .map_err(cannot)?,
        ),
        Some(interval) => {
            let notify_config = notify::Config::default()
                .with_poll_interval(interval.max(Duration::from_millis(1)))
                .with_event_kinds(EventKindMask::CORE);
            let config = config.with_notify_config(notify_config);
            Watcher::Poll(
                new_debouncer_opt::<_, PollWatcher, _>(config, tx, NoCache).map_err(cannot)?,
            )
        }
    };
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

    daemon.start(shutdown);
    let mut armed = true;
    while !shutdown.load(Ordering::SeqCst) {
        // A deleted drop folder takes its watch with it: watch it again
        // once it is back, and look at everything in it.
        if !daemon.drop_abs.is_dir() {
            armed = false;
        } else if !armed && watcher.rearm(&daemon.drop_abs).is_ok() {
            armed = true;
            log("the drop folder is back; watching it again");
            daemon.rescan(shutdown);
        }
        let now = Instant::now();
        let wait = daemon
            .next_retry()
            .map_or(Duration::from_millis(50), |t| {
                t.saturating_duration_since(now)
            })
            .min(Duration::from_millis(50));
        let mut touched: BTreeSet<PathBuf> = BTreeSet::new();
        let mut rescan = false;
        let mut take = |result: DebounceEventResult| match result {
            Ok(events) => {
                for e in events {
                    rescan |= e.need_rescan();
                    touched.extend(e.event.paths.iter().cloned());
                }
            }
            Err(errors) => {
                for e in errors {
                    log(&format!("watcher error: {e}"));
                }
            }
        };
        match rx.recv_timeout(wait) {
            Ok(result) => {
                take(result);
                while let Ok(more) = rx.try_recv() {
                    take(more);
                }
            }
            Err(mpsc::RecvTimeoutError::Timeout) => {}
            Err(mpsc::RecvTimeoutError::Disconnected) => {
                return Err(Error::System(format!(
                    "the watcher of {} stopped; restart kindred watch",
                    options.drop_dir.display()
                )));
            }
        }
        if rescan {
            daemon.rescan(shutdown);
        } else if !touched.is_empty() {
            daemon.changed(&touched, shutdown);
        }
        daemon.retry_due(shutdown);
    }
    drop(watcher);
    log("stopped");
    Ok(())
}

/// Size, modification time and inode of a file (`None`: missing).
type Stamp = Option<(u64, SystemTime, u64)>;

fn stamp(path: &Path) -> Stamp {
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
fn trusted(stamp: &Stamp, at: SystemTime) -> bool {
    stamp.is_none_or(|(_, mtime, _)| mtime + RACY < at)
}

/// One lineage file of the drop folder.
struct Entry {
    /// As the user named it (drop folder as given, joined with the file name).
    display: PathBuf,
    /// Output name: the lineage's name once it loaded, else a guess.
    name: String,
    /// Absolute paths of its inputs, its own file included.
    deps: BTreeSet<PathBuf>,
    /// Inputs as they were at the last finished build (skip if unchanged).
    last: Option<BTreeMap<PathBuf, Stamp>>,
    /// Whether the last finished build succeeded.
    ok: Option<bool>,
    /// Re-check a file still being written at this time.
    retry_at: Option<Instant>,
    /// Builds attempted.
    builds: u64,
}

struct Daemon<'a> {
    options: &'a WatchOptions,
    /// The drop folder, absolute (lexically normalised).
    drop_abs: PathBuf,
    /// The output folder as given.
    out: PathBuf,
    /// The output folder, absolute.
    out_abs: PathBuf,
    /// Lineages by the absolute path of their TOML.
    entries: BTreeMap<PathBuf, Entry>,
    /// Input file → lineage files that name it.
    dependents: BTreeMap<PathBuf, BTreeSet<PathBuf>>,
    /// Meshes read by earlier builds, by path, with their stamps.
    meshes: std::cell::RefCell<BTreeMap<PathBuf, (Stamp, MeshFile)>>,
}

/// The outcome of one build attempt.
enum Outcome {
    Ok(BuildReport, String),
    Failed(Error, Option<String>),
    /// A file is still being written: try again soon.
    Wait,
}

impl<'a> Daemon<'a> {
    fn new(options: &'a WatchOptions, out: PathBuf) -> Self {
        Daemon {
            options,
            drop_abs: absolute(&options.drop_dir),
            out_abs: absolute(&out),
            out,
            entries: BTreeMap::new(),
            dependents: BTreeMap::new(),
            meshes: std::cell::RefCell::new(BTreeMap::new()),
        }
    }

    /// Finds and builds every lineage.
    fn start(&mut self, shutdown: &AtomicBool) {
        let tomls = self.top_level_tomls();
        if tomls.is_empty() {
            log("no lineage TOML in the drop folder yet");
        }
        let touched: BTreeSet<PathBuf> = tomls.into_iter().collect();
        self.changed(&touched, shutdown);
    }

    /// After lost events: look at everything again.
    fn rescan(&mut self, shutdown: &AtomicBool) {
        let mut touched: BTreeSet<PathBuf> = self.top_level_tomls().into_iter().collect();
        touched.extend(self.entries.keys().cloned());
        self.changed(&touched, shutdown);
    }

    fn top_level_tomls(&self) -> Vec<PathBuf> {
        let Ok(dir) = std::fs::read_dir(&self.drop_abs) else {
            return Vec::new();
        };
        let mut out: Vec<PathBuf> = dir
            .filter_map(|e| e.ok())
            .map(|e| e.path())
            .filter(|p| p.extension().is_some_and(|x| x == "toml") && p.is_file())
            .collect();
        out.sort();
        out
    }

    /// Whether an event path is to be ignored: our output, temporary files.
    fn ignored(&self, path: &Path) -> bool {
        if path.starts_with(&self.out_abs) {
            return true;
        }
        let Some(name) = path.file_name().and_then(|n| n.to_str()) else {
            return true;
        };
        is_scratch(path)
            || name.starts_with(".#")
            || name.starts_with('#')
            || name.ends_with('~')
            || name == "4913"
            || [
                ".swp",
                ".swo",
                ".swx",
                ".tmp",
                ".part",
                ".crdownload",
                ".kindred-tmp",
            ]
            .iter()
            .any(|s| name.ends_with(s))
    }

    /// Handles a set of changed paths.
    fn changed(&mut self, touched: &BTreeSet<PathBuf>, shutdown: &AtomicBool) {
        let mut affected: BTreeSet<PathBuf> = BTreeSet::new();
        for raw in touched {
            let path = absolute(raw);
            if self.ignored(&path) {
                continue;
            }
            // A top-level TOML: a new lineage, a changed one, or a removed one.
            let top = path.parent() == Some(self.drop_abs.as_path())
                && path.extension().is_some_and(|x| x == "toml")
                && !path
                    .file_name()
                    .is_some_and(|n| n.to_string_lossy().starts_with('.'));
            if top {
                if self.entries.contains_key(&path) {
                    affected.insert(path.clone());
                } else if path.is_file() && is_lineage_file(&path) {
                    let file_name = path.file_name().unwrap_or_default();
                    let stem = path
                        .file_stem()
                        .map(|s| s.to_string_lossy().into_owned())
                        .unwrap_or_default();
                    self.entries.insert(
                        path.clone(),
                        Entry {
                            display: self.options.drop_dir.join(file_name),
                            name: safe_name(&stem).unwrap_or_else(|| "lineage".into()),
                            deps: BTreeSet::new(),
                            last: None,
                            ok: None,
                            retry_at: None,
                            builds: 0,
                        },
                    );
                    self.set_deps(&path, BTreeSet::from([path.clone()]));
                    affected.insert(path.clone());
                }
            }
            // Inputs of lineages, at this path or under it (a folder).
            for (dep, lineages) in &self.dependents {
                if dep.starts_with(&path) {
                    affected.extend(lineages.iter().cloned());
                }
            }
        }
        // Removed lineage files first: a file renamed to a name that sorts
        // earlier then builds after its old name's entry is gone.
        let (gone, present): (Vec<PathBuf>, Vec<PathBuf>) =
            affected.into_iter().partition(|f| !f.exists());
        for file in gone.into_iter().chain(present) {
            if shutdown.load(Ordering::SeqCst) {
                return;
            }
            self.rebuild(&file);
        }
    }

    fn next_retry(&self) -> Option<Instant> {
        self.entries.values().filter_map(|e| e.retry_at).min()
    }

    fn retry_due(&mut self, shutdown: &AtomicBool) {
        let now = Instant::now();
        let due: Vec<PathBuf> = self
            .entries
            .iter()
            .filter(|(_, e)| e.retry_at.is_some_and(|t| t <= now))
            .map(|(f, _)| f.clone())
            .collect();
        for file in due {
            if shutdown.load(Ordering::SeqCst) {
                return;
            }
            self.rebuild(&file);
        }
    }

    fn set_deps(&mut self, file: &Path, deps: BTreeSet<PathBuf>) {
        let Some(entry) = self.entries.get_mut(file) else {
            return;
        };
        for old in &entry.deps {
            if let Some(set) = self.dependents.get_mut(old) {
                set.remove(file);
                if set.is_empty() {
                    self.dependents.remove(old);
                }
            }
        }
        for new in &deps {
            self.dependents
                .entry(new.clone())
                .or_default()
                .insert(file.to_path_buf());
        }
        entry.deps = deps;
    }

    /// Rebuilds one lineage (if its inputs changed since its last build).
    fn rebuild(&mut self, file: &Path) {
        let Some(entry) = self.entries.get(file) else {
            return;
        };
        let display = entry.display.clone();
        if !file.exists() {
            self.removed(file);
            return;
        }
        // Stamps of the known inputs before anything is read, so that a file
        // changed while it is read is not taken as built.
        let before: BTreeMap<PathBuf, Stamp> =
            entry.deps.iter().map(|d| (d.clone(), stamp(d))).collect();
        let started = SystemTime::now();
        let clock = Instant::now();

        // Paths stay confined to the drop folder (not just the lineage's own folder).
        let confined = config::LoadOptions {
            root: Some(self.options.drop_dir.clone()),
            allow_outside: false,
        };
        let loaded = config::load_with(&display, &confined);
        let mut deps: BTreeSet<PathBuf> = BTreeSet::from([file.to_path_buf()]);
        match &loaded {
            Ok(lineage) => deps.extend(lineage.inputs()),
            // Read what it names from the raw TOML so that fixing any of
            // them retries; unreadable TOML: keep what it named last time.
            Err(_) => match raw_inputs(&display) {
                Some(raw) => deps.extend(raw),
                None => deps.extend(entry.deps.iter().cloned()),
            },
        }
        let deps: BTreeSet<PathBuf> = deps.iter().map(|d| absolute(d)).collect();
        let now: BTreeMap<PathBuf, Stamp> = deps.iter().map(|d| (d.clone(), stamp(d))).collect();
        let taken = SystemTime::now();
        let trustworthy = now.values().all(|s| trusted(s, taken));
        let stable_before = before
            .iter()
            .all(|(d, s)| now.get(d).is_none_or(|n| n == s));
        self.set_deps(file, deps.clone());

        let entry = self.entries.get_mut(file).expect("entry exists");
        if entry.retry_at.is_none() && entry.last.as_ref() == Some(&now) {
            return; // nothing changed since the last finished build
        }
        entry.retry_at = None;

        let name_of_raw = raw_name(&display);
        let outcome = match loaded {
            Err(e) => {
                if let Some(n) = name_of_raw.as_deref().and_then(safe_name)
                    && entry.ok.is_none()
                {
                    entry.name = n;
                }
                Outcome::Failed(e, None)
            }
            Ok(lineage) => {
                let name = lineage.name.clone();
                let taken = self
                    .entries
                    .iter()
                    .find(|(f, e)| f.as_path() != file && e.name == name && e.ok == Some(true))
                    .map(|(_, e)| e.display.clone());
                match taken {
                    Some(other) => Outcome::Failed(
                        Error::Lineage(vec![crate::error::Problem::new(
                            crate::error::Location::file(&display),
                            "lineage.name",
                            format!(
                                "the lineage name \"{name}\" is already built from {}; give this lineage another name",
                                other.display()
                            ),
                        )]),
                        None,
                    ),
                    None => self.build_lineage(&lineage, &deps),
                }
            }
        };
        let entry = self.entries.get_mut(file).expect("entry exists");
        let after: BTreeMap<PathBuf, Stamp> = deps.iter().map(|d| (d.clone(), stamp(d))).collect();
        let stable = stable_before && trustworthy && after == now;
        match outcome {
            Outcome::Wait => {
                entry.retry_at = Some(Instant::now() + RETRY_EVERY);
                entry.last = None;
            }
            Outcome::Ok(report, name) => {
                entry.builds += 1;
                entry.name = name;
                entry.ok = Some(true);
                entry.last = stable.then_some(now);
                let line = format!(
                    "ok, {} individuals ({} written, {} unchanged) in {:.2} s",
                    report.individuals,
                    report.written,
                    report.reused,
                    clock.elapsed().as_secs_f64()
                );
                let status = status_json(entry, &display, started, clock, &line, Some(&report));
                let name = entry.name.clone();
                log(&format!("{name}: {line}"));
                self.write_status(&name, &status);
                if self.options.tree {
                    self.tree(&name);
                }
            }
            Outcome::Failed(error, name) => {
                entry.builds += 1;
                if let Some(name) = name {
                    entry.name = name;
                }
                entry.ok = Some(false);
                entry.last = stable.then_some(now);
                let message = error.to_string();
                let status = status_json(entry, &display, started, clock, &message, None);
                let name = entry.name.clone();
                log(&format!(
                    "{name}: error: {}",
                    message.lines().collect::<Vec<_>>().join("; ")
                ));
                self.write_status(&name, &status);
            }
        }
    }

    /// Loads the meshes and builds; waits for files still being written.
    fn build_lineage(&self, lineage: &Lineage, deps: &BTreeSet<PathBuf>) -> Outcome {
        let name = lineage.name.clone();
        let options = BuildOptions {
            out: self.out.join(&lineage.name),
            jobs: self.options.jobs,
            progress: false,
        };
        // The same lock as `kindred run`: a manual run of this output waits.
        let claim = match Claim::take(&options.out, lineage, &mut |m| log(&format!("{name}: {m}")))
        {
            Ok(c) => c,
            Err(e) => return Outcome::Failed(e, Some(name)),
        };
        let assets = match self.load_assets(lineage) {
            Ok(a) => a,
            Err(problems) => {
                if problems.iter().any(|p| p.incomplete) {
                    let newest = deps
                        .iter()
                        .filter_map(|d| std::fs::metadata(d).ok()?.modified().ok())
                        .max();
                    let recent = newest.is_some_and(|t| {
                        SystemTime::now()
                            .duration_since(t)
                            .map_or(true, |age| age < self.options.settle)
                    });
                    if recent {
                        return Outcome::Wait;
                    }
                }
                return Outcome::Failed(mesh_error(problems), Some(name));
            }
        };
        let built = model(lineage, &assets)
            .and_then(|model| build_claimed(lineage, &model, &claim, &options));
        match built {
            Ok(report) => Outcome::Ok(report, name),
            Err(e) => Outcome::Failed(e, Some(name)),
        }
    }

    /// Reads the lineage's meshes, reusing those read before whose stamps
    /// have not changed.
    fn load_assets(&self, lineage: &Lineage) -> std::result::Result<Assets, Vec<MeshProblem>> {
        let mut cache = self.meshes.borrow_mut();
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
        // Forget meshes no lineage uses any more.
        let dependents = &self.dependents;
        cache.retain(|p, _| used.contains(p) || dependents.contains_key(p));
        assets
    }

    /// A lineage file was deleted: its output stays; its status says so.
    fn removed(&mut self, file: &Path) {
        self.set_deps(file, BTreeSet::new());
        let Some(entry) = self.entries.remove(file) else {
            return;
        };
        let message = format!(
            "{} was removed; its last output is left in place",
            entry.display.display()
        );
        log(&format!("{}: {message}", entry.name));
        let now = rfc3339(SystemTime::now());
        let status = json!({
            "lineage": entry.name,
            "file": entry.display.display().to_string(),
            "state": "error",
            "message": message,
            "started": now,
            "finished": now,
            "seconds": 0.0,
            "individuals": Value::Null,
            "written": Value::Null,
            "reused": Value::Null,
            "build": entry.builds + 1,
        });
        self.write_status(&entry.name, &status);
    }

    fn write_status(&self, name: &str, status: &Value) {
        let path = self.out.join(format!("{name}.status.json"));
        let mut text = serde_json::to_string_pretty(status).unwrap_or_default();
        text.push('\n');
        if let Err(e) = write_atomic(&path, text.as_bytes()) {
            log(&format!("{name}: cannot write the status file: {e}"));
        }
    }

    fn tree(&self, name: &str) {
        let options = crate::blender::TreeOptions {
            output: self.out.join(name),
            blend: Some(self.out.join(format!("{name}.blend"))),
            render: None,
            blender: None,
            scratch: Some(self.out.clone()),
        };
        match crate::blender::tree(&options) {
            Ok(blend) => log(&format!("{name}: tree saved in {}", blend.display())),
            Err(e) => log(&format!(
                "{name}: tree failed: {}",
                e.to_string().lines().collect::<Vec<_>>().join("; ")
            )),
        }
    }
}

/// The status file of one build: `ok` with the report's counts, or `error`
/// with nulls.
fn status_json(
    entry: &Entry,
    file: &Path,
    started: SystemTime,
    clock: Instant,
    message: &str,
    report: Option<&BuildReport>,
) -> Value {
    json!({
        "lineage": report.map_or(entry.name.as_str(), |r| r.lineage.as_str()),
        "file": file.display().to_string(),
        "state": if report.is_some() { "ok" } else { "error" },
        "message": message,
        "started": rfc3339(started),
        "finished": rfc3339(SystemTime::now()),
        "seconds": clock.elapsed().as_secs_f64(),
        "individuals": report.map(|r| r.individuals),
        "written": report.map(|r| r.written),
        "reused": report.map(|r| r.reused),
        "build": entry.builds,
    })
}

/// One log line on stderr.
fn log(line: &str) {
    eprintln!("[watch] {line}");
}

/// Whether a TOML file is a lineage: it has a `[lineage]` table.
fn is_lineage_file(path: &Path) -> bool {
    let Some(text) = raw_text(path) else {
        return false;
    };
    let header = text.lines().any(|l| {
        let l = l.trim();
        l.strip_prefix("[lineage]")
            .is_some_and(|rest| rest.trim().is_empty() || rest.trim_start().starts_with('#'))
    });
    header
        || text
            .parse::<toml::Table>()
            .is_ok_and(|t| t.get("lineage").is_some_and(toml::Value::is_table))
}

/// A TOML file's text, read as the loader reads it (a regular file within
/// the size limit: a FIFO here must not hang the daemon).
fn raw_text(path: &Path) -> Option<String> {
    crate::input::read_text_limited(path, config::MAX_TOML_BYTES)
        .ok()
        .flatten()
}

/// The `[lineage] name` of a lineage file, read raw.
fn raw_name(path: &Path) -> Option<String> {
    let table = raw_text(path)?.parse::<toml::Table>().ok()?;
    Some(table.get("lineage")?.get("name")?.as_str()?.to_string())
}

/// A name usable as a file name in the output folder.
fn safe_name(name: &str) -> Option<String> {
    let ok = !name.is_empty()
        && name.len() <= crate::lineage::MAX_ID_LEN
        && !name.starts_with('.')
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.'));
    ok.then(|| name.to_string())
}

/// The files a lineage TOML names, read from its raw TOML (so they are known
/// even when it does not validate). `None` when it does not parse.
fn raw_inputs(path: &Path) -> Option<Vec<PathBuf>> {
    let table = raw_text(path)?.parse::<toml::Table>().ok()?;
    let base = path.parent().unwrap_or(Path::new("")).to_path_buf();
    let mut out = Vec::new();
    let string = |v: Option<&toml::Value>| v.and_then(toml::Value::as_str).map(str::to_string);
    let lineage = table.get("lineage");
    if let Some(g) = string(lineage.and_then(|l| l.get("genome")))
        && g != "default"
    {
        out.push(base.join(g));
    }
    let mesh = table.get("mesh");
    for key in ["female_average", "male_average"] {
        if let Some(f) = string(mesh.and_then(|m| m.get(key))) {
            out.push(base.join(f));
        }
    }
    region_weights(&table, &base, &mut out);
    if let Some(r) = string(mesh.and_then(|m| m.get("regions"))) {
        let regions = base.join(r);
        if let Some(t) = raw_text(&regions).and_then(|s| s.parse::<toml::Table>().ok()) {
            let rbase = regions.parent().unwrap_or(Path::new("")).to_path_buf();
            region_weights(&t, &rbase, &mut out);
        }
        out.push(regions);
    }
    for f in table
        .get("founder")
        .and_then(toml::Value::as_array)
        .into_iter()
        .flatten()
    {
        if let Some(m) = string(f.get("mesh")) {
            out.push(base.join(m));
        }
    }
    Some(out)
}

fn region_weights(table: &toml::Table, base: &Path, out: &mut Vec<PathBuf>) {
    let regions = table.get("region").and_then(toml::Value::as_table);
    for r in regions.into_iter().flat_map(|t| t.values()) {
        if let Some(w) = r.get("weights").and_then(toml::Value::as_str) {
            out.push(base.join(w));
        }
    }
}

/// `YYYY-MM-DDTHH:MM:SS.mmmZ`.
fn rfc3339(t: SystemTime) -> String {
    let d = t.duration_since(SystemTime::UNIX_EPOCH).unwrap_or_default();
    let secs = d.as_secs();
    let days = (secs / 86_400) as i64;
    let rem = secs % 86_400;
    // Howard Hinnant's civil_from_days.
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!(
        "{year:04}-{month:02}-{day:02}T{:02}:{:02}:{:02}.{:03}Z",
        rem / 3600,
        rem / 60 % 60,
        rem % 60,
        d.subsec_millis()
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn timestamps_are_rfc3339() {
        let t = SystemTime::UNIX_EPOCH + Duration::from_millis(1_700_000_000_123);
        assert_eq!(rfc3339(t), "2023-11-14T22:13:20.123Z");
        assert_eq!(rfc3339(SystemTime::UNIX_EPOCH), "1970-01-01T00:00:00.000Z");
    }

    #[test]
    fn names_are_checked() {
        assert_eq!(safe_name("case2").as_deref(), Some("case2"));
        assert_eq!(safe_name("../x"), None);
        assert_eq!(safe_name(".hidden"), None);
    }
}
