//! The daemon's state and its reactions: which lineages a burst of changes
//! affects, and the rebuild of one lineage (skipped when its inputs are
//! those of its last finished build; retried while a file is still being
//! written; its status logged and written).

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Instant, SystemTime};

use super::cache::{MeshCache, Stamp, racy_for, stamp, trusted};
use super::files::{
    ignored, is_lineage_file, is_top_level_toml, raw_inputs, raw_name, safe_name, top_level_tomls,
};
use super::graph::Graph;
use super::status::{Status, log, one_line};
use super::{RETRY_EVERY, WatchOptions};
use crate::build::{BuildOptions, BuildReport, build_claimed};
use crate::claim::Claim;
use crate::config;
use crate::error::{Error, Location, Problem};
use crate::lineage::Lineage;
use crate::mesh::assets::{mesh_error, model};
use crate::paths::absolute;

/// One lineage file of the drop folder.
struct Entry {
    /// As the user named it (drop folder as given, joined with the file name).
    display: PathBuf,
    /// Output name: the lineage's name once it loaded, else a guess.
    name: String,
    /// Inputs as they were at the last finished build (skip if unchanged).
    last: Option<BTreeMap<PathBuf, Stamp>>,
    /// Whether the last finished build succeeded.
    ok: Option<bool>,
    /// Re-check a file still being written at this time.
    retry_at: Option<Instant>,
    /// Builds attempted.
    builds: u64,
    /// A digest of the manifest the tree step last succeeded on (`--tree`).
    tree_of: Option<u64>,
}

pub(super) struct Daemon<'a> {
    options: &'a WatchOptions,
    /// The drop folder, absolute (lexically normalised).
    pub(super) drop_abs: PathBuf,
    /// The output folder as given.
    pub(super) out: PathBuf,
    /// The output folder, absolute.
    out_abs: PathBuf,
    /// Lineages by the absolute path of their TOML.
    entries: BTreeMap<PathBuf, Entry>,
    /// Lineage file ↔ the absolute paths of its inputs.
    graph: Graph,
    /// Meshes read by earlier builds.
    meshes: MeshCache,
}

/// The outcome of one build attempt.
enum Outcome {
    Ok(BuildReport, String),
    Failed(Error, Option<String>),
    /// A file is still being written: try again soon.
    Wait,
}

impl<'a> Daemon<'a> {
    pub(super) fn new(options: &'a WatchOptions, out: PathBuf) -> Self {
        Daemon {
            options,
            drop_abs: absolute(&options.drop_dir),
            out_abs: absolute(&out),
            out,
            entries: BTreeMap::new(),
            graph: Graph::default(),
            meshes: MeshCache::default(),
        }
    }

    /// Finds and builds every lineage.
    pub(super) fn start(&mut self, shutdown: &AtomicBool) {
        let tomls = top_level_tomls(&self.drop_abs);
        if tomls.is_empty() {
            log("no lineage TOML in the drop folder yet");
        }
        let touched: BTreeSet<PathBuf> = tomls.into_iter().collect();
        self.changed(&touched, shutdown);
    }

    /// After lost events: look at everything again.
    pub(super) fn rescan(&mut self, shutdown: &AtomicBool) {
        let mut touched: BTreeSet<PathBuf> = top_level_tomls(&self.drop_abs).into_iter().collect();
        touched.extend(self.entries.keys().cloned());
        self.changed(&touched, shutdown);
    }

    /// Handles a set of changed paths.
    pub(super) fn changed(&mut self, touched: &BTreeSet<PathBuf>, shutdown: &AtomicBool) {
        let mut affected: BTreeSet<PathBuf> = BTreeSet::new();
        for raw in touched {
            let path = absolute(raw);
            if ignored(&self.out_abs, &path) {
                continue;
            }
            // A top-level TOML: a new lineage, a changed one, or a removed one.
            if is_top_level_toml(&self.drop_abs, &path) {
                if self.entries.contains_key(&path) {
                    affected.insert(path.clone());
                } else if path.is_file() && is_lineage_file(&path) {
                    self.add(&path);
                    affected.insert(path.clone());
                }
            }
            // Inputs of lineages, at this path or under it (a folder).
            affected.extend(self.graph.affected_by(&path).cloned());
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

    /// Takes the top-level TOML `path` as a lineage, named after its file
    /// until it loads.
    fn add(&mut self, path: &Path) {
        let file_name = path.file_name().unwrap_or_default();
        let stem = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        self.entries.insert(
            path.to_path_buf(),
            Entry {
                display: self.options.drop_dir.join(file_name),
                name: safe_name(&stem).unwrap_or_else(|| "lineage".into()),
                last: None,
                ok: None,
                retry_at: None,
                builds: 0,
                tree_of: None,
            },
        );
        self.graph.set(path, BTreeSet::from([path.to_path_buf()]));
    }

    /// When the next retry of a file still being written is due.
    pub(super) fn next_retry(&self) -> Option<Instant> {
        self.entries.values().filter_map(|e| e.retry_at).min()
    }

    /// Retries the lineages whose retry is due.
    pub(super) fn retry_due(&mut self, shutdown: &AtomicBool) {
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
        let before: BTreeMap<PathBuf, Stamp> = self
            .graph
            .deps(file)
            .map(|d| (d.clone(), stamp(d)))
            .collect();
        let started = SystemTime::now();
        let clock = Instant::now();

        // Paths stay confined to the drop folder (not just the lineage's own folder).
        let confined = config::LoadOptions {
            root: Some(self.options.drop_dir.clone()),
            allow_outside: false,
            plan_only: false,
        };
        let loaded = config::load_with(&display, &confined);
        let mut deps: BTreeSet<PathBuf> = BTreeSet::from([file.to_path_buf()]);
        match &loaded {
            Ok(lineage) => deps.extend(lineage.inputs()),
            // Read what it names from the raw TOML so that fixing any of
            // them retries; unreadable TOML: keep what it named last time.
            Err(_) => match raw_inputs(&display) {
                Some(raw) => deps.extend(raw),
                None => deps.extend(self.graph.deps(file).cloned()),
            },
        }
        let deps: BTreeSet<PathBuf> = deps.iter().map(|d| absolute(d)).collect();
        let now: BTreeMap<PathBuf, Stamp> = deps.iter().map(|d| (d.clone(), stamp(d))).collect();
        let taken = SystemTime::now();
        let trustworthy = now.values().all(|s| trusted(s, taken));
        let stable_before = before
            .iter()
            .all(|(d, s)| now.get(d).is_none_or(|n| n == s));
        self.graph.set(file, deps.clone());

        let entry = self.entries.get_mut(file).expect("entry exists");
        if entry.retry_at.is_none() && entry.last.as_ref() == Some(&now) {
            return; // nothing changed since the last finished build
        }
        // An input modified a moment ago (an exporter's files land together
        // but their events one by one): build once it has settled, so the
        // build's stamps are trusted and the later events find nothing new.
        if let Some(wait) = now.values().filter_map(|s| racy_for(s, taken)).max() {
            entry.retry_at = Some(Instant::now() + wait);
            return;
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
            Ok(lineage) => match self.name_taken(file, &lineage.name) {
                Some(other) => Outcome::Failed(
                    Error::Lineage(vec![Problem::new(
                        Location::file(&display),
                        "lineage.name",
                        format!(
                            "the lineage name \"{}\" is already built from {}; give this lineage another name",
                            lineage.name,
                            other.display()
                        ),
                    )]),
                    None,
                ),
                None => self.build_lineage(&lineage, &deps),
            },
        };
        let entry = self.entries.get_mut(file).expect("entry exists");
        let after: BTreeMap<PathBuf, Stamp> = deps.iter().map(|d| (d.clone(), stamp(d))).collect();
        let stable = stable_before && trustworthy && after == now;
        let (message, report) = match outcome {
            Outcome::Wait => {
                entry.retry_at = Some(Instant::now() + RETRY_EVERY);
                entry.last = None;
                return;
            }
            Outcome::Ok(report, name) => {
                entry.name = name;
                entry.ok = Some(true);
                let line = format!(
                    "ok, {} individuals ({} written, {} unchanged) in {:.2} s",
                    report.individuals,
                    report.written,
                    report.reused,
                    clock.elapsed().as_secs_f64()
                );
                (line, Some(report))
            }
            Outcome::Failed(error, name) => {
                if let Some(name) = name {
                    entry.name = name;
                }
                entry.ok = Some(false);
                (error.to_string(), None)
            }
        };
        entry.builds += 1;
        entry.last = stable.then_some(now);
        let status = Status::finished(
            &entry.name,
            &display,
            started,
            clock,
            &message,
            report.as_ref(),
            entry.builds,
        );
        let name = entry.name.clone();
        match &report {
            Some(_) => log(&format!("{name}: {message}")),
            None => log(&format!("{name}: error: {}", one_line(&message))),
        }
        status.write(&self.out, &name);
        let tree_of = entry.tree_of;
        if let Some(report) = report.filter(|_| self.options.tree) {
            let done = self.tree_if_changed(&name, &report, tree_of);
            if let Some(entry) = self.entries.get_mut(file) {
                entry.tree_of = done;
            }
        }
    }

    /// Runs the tree step after a build, unless the build changed nothing
    /// since the tree step last succeeded (no GLB rewritten, the same
    /// manifest, the `.blend` still there): Blender takes seconds, and its
    /// scene would be the same. Returns the manifest digest the tree now
    /// shows, if it succeeded.
    fn tree_if_changed(&self, name: &str, report: &BuildReport, last: Option<u64>) -> Option<u64> {
        let manifest = std::fs::read(self.out.join(name).join(crate::manifest::MANIFEST))
            .ok()
            .map(|bytes| {
                use std::hash::Hasher;
                let mut h = crate::seed::StableHasher::default();
                h.write(&bytes);
                h.finish()
            });
        let blend = self.out.join(format!("{name}.blend"));
        if report.written == 0 && manifest.is_some() && manifest == last && blend.is_file() {
            log(&format!(
                "{name}: tree unchanged (the build rewrote nothing), Blender not run"
            ));
            return last;
        }
        self.tree(name).then_some(manifest).flatten()
    }

    /// The lineage file other than `file` whose last build, a success,
    /// took the output name `name`.
    fn name_taken(&self, file: &Path, name: &str) -> Option<PathBuf> {
        self.entries
            .iter()
            .find(|(f, e)| f.as_path() != file && e.name == name && e.ok == Some(true))
            .map(|(_, e)| e.display.clone())
    }

    /// Loads the meshes and builds; waits for files still being written.
    fn build_lineage(&mut self, lineage: &Lineage, deps: &BTreeSet<PathBuf>) -> Outcome {
        let name = lineage.name.clone();
        let options = BuildOptions {
            out: self.out.join(&lineage.name),
            jobs: self.options.jobs,
            progress: false,
            ..Default::default()
        };
        // The same lock as `kindred run`: a manual run of this output waits.
        let claim = match Claim::take(&options.out, lineage, &mut |m| log(&format!("{name}: {m}")))
        {
            Ok(c) => c,
            Err(e) => return Outcome::Failed(e, Some(name)),
        };
        let assets = match self.meshes.load(lineage, &self.graph) {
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

    /// A lineage file was deleted: its output stays; its status says so.
    fn removed(&mut self, file: &Path) {
        self.graph.remove(file);
        let Some(entry) = self.entries.remove(file) else {
            return;
        };
        let message = format!(
            "{} was removed; its last output is left in place",
            entry.display.display()
        );
        log(&format!("{}: {message}", entry.name));
        Status::instant_error(&entry.name, &entry.display, &message, entry.builds + 1)
            .write(&self.out, &entry.name);
    }

    /// Runs the tree step; true when it saved the `.blend`.
    fn tree(&self, name: &str) -> bool {
        let options = crate::commands::tree::TreeOptions {
            output: self.out.join(name),
            blend: Some(self.out.join(format!("{name}.blend"))),
            render: None,
            blender: None,
            scratch: Some(self.out.clone()),
        };
        match crate::commands::tree::tree(&options) {
            Ok(blend) => {
                log(&format!("{name}: tree saved in {}", blend.display()));
                true
            }
            Err(e) => {
                log(&format!(
                    "{name}: tree failed: {}",
                    one_line(&e.to_string())
                ));
                false
            }
        }
    }
}
