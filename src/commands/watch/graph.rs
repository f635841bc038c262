//! The dependency graph of the drop folder: which lineages name which
//! files. Pure bookkeeping over paths (no filesystem access), so that what a
//! change affects can be tested without running the daemon.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// Lineage files and the input files each names, in both directions. Paths
/// are taken as given (the daemon passes absolute, lexically normalised
/// ones).
#[derive(Debug, Default)]
pub(super) struct Graph {
    /// Lineage file → its inputs (its own file included).
    deps: BTreeMap<PathBuf, BTreeSet<PathBuf>>,
    /// Input file → lineage files that name it.
    dependents: BTreeMap<PathBuf, BTreeSet<PathBuf>>,
}

impl Graph {
    /// Replaces the inputs of `lineage` with `deps`.
    pub(super) fn set(&mut self, lineage: &Path, deps: BTreeSet<PathBuf>) {
        self.unlink(lineage);
        for dep in &deps {
            self.dependents
                .entry(dep.clone())
                .or_default()
                .insert(lineage.to_path_buf());
        }
        if !deps.is_empty() {
            self.deps.insert(lineage.to_path_buf(), deps);
        }
    }

    /// Forgets `lineage` and what it named.
    pub(super) fn remove(&mut self, lineage: &Path) {
        self.unlink(lineage);
    }

    fn unlink(&mut self, lineage: &Path) {
        let Some(old) = self.deps.remove(lineage) else {
            return;
        };
        for dep in &old {
            if let Some(set) = self.dependents.get_mut(dep) {
                set.remove(lineage);
                if set.is_empty() {
                    self.dependents.remove(dep);
                }
            }
        }
    }

    /// The inputs of `lineage` (empty when unknown).
    pub(super) fn deps(&self, lineage: &Path) -> impl Iterator<Item = &PathBuf> {
        self.deps.get(lineage).into_iter().flatten()
    }

    /// Whether some lineage names `file`.
    pub(super) fn is_input(&self, file: &Path) -> bool {
        self.dependents.contains_key(file)
    }

    /// The lineages that name `path` or a file under it (a removed or
    /// renamed folder touches every file under it).
    pub(super) fn affected_by<'a>(&'a self, path: &'a Path) -> impl Iterator<Item = &'a PathBuf> {
        self.dependents
            .iter()
            .filter(move |(dep, _)| dep.starts_with(path))
            .flat_map(|(_, lineages)| lineages)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn set(paths: &[&str]) -> BTreeSet<PathBuf> {
        paths.iter().map(PathBuf::from).collect()
    }

    fn affected(graph: &Graph, path: &str) -> BTreeSet<PathBuf> {
        graph.affected_by(Path::new(path)).cloned().collect()
    }

    fn two_lineages() -> Graph {
        let mut g = Graph::default();
        g.set(
            Path::new("/d/a.toml"),
            set(&["/d/a.toml", "/d/genome.toml", "/d/founders/f1.glb"]),
        );
        g.set(
            Path::new("/d/b.toml"),
            set(&["/d/b.toml", "/d/genome.toml", "/d/founders/f2.glb"]),
        );
        g
    }

    #[test]
    fn a_file_affects_the_lineages_that_name_it() {
        let g = two_lineages();
        assert_eq!(
            affected(&g, "/d/genome.toml"),
            set(&["/d/a.toml", "/d/b.toml"])
        );
        assert_eq!(affected(&g, "/d/founders/f1.glb"), set(&["/d/a.toml"]));
        assert_eq!(affected(&g, "/d/a.toml"), set(&["/d/a.toml"]));
        assert_eq!(affected(&g, "/d/other.glb"), set(&[]));
    }

    #[test]
    fn a_folder_affects_the_lineages_of_every_file_under_it() {
        let g = two_lineages();
        assert_eq!(
            affected(&g, "/d/founders"),
            set(&["/d/a.toml", "/d/b.toml"])
        );
        // Components, not string prefixes.
        assert_eq!(affected(&g, "/d/found"), set(&[]));
    }

    #[test]
    fn new_inputs_replace_the_old_ones() {
        let mut g = two_lineages();
        g.set(
            Path::new("/d/a.toml"),
            set(&["/d/a.toml", "/d/founders/f3.glb"]),
        );
        assert_eq!(affected(&g, "/d/genome.toml"), set(&["/d/b.toml"]));
        assert_eq!(affected(&g, "/d/founders/f1.glb"), set(&[]));
        assert!(!g.is_input(Path::new("/d/founders/f1.glb")));
        assert_eq!(affected(&g, "/d/founders/f3.glb"), set(&["/d/a.toml"]));
        assert_eq!(
            g.deps(Path::new("/d/a.toml"))
                .cloned()
                .collect::<BTreeSet<_>>(),
            set(&["/d/a.toml", "/d/founders/f3.glb"])
        );
    }

    #[test]
    fn a_removed_lineage_is_forgotten() {
        let mut g = two_lineages();
        g.remove(Path::new("/d/b.toml"));
        assert_eq!(affected(&g, "/d/genome.toml"), set(&["/d/a.toml"]));
        assert!(!g.is_input(Path::new("/d/founders/f2.glb")));
        assert!(g.is_input(Path::new("/d/genome.toml")));
        assert_eq!(g.deps(Path::new("/d/b.toml")).count(), 0);
        g.remove(Path::new("/d/a.toml"));
        assert!(g.deps.is_empty() && g.dependents.is_empty());
        // Removing an unknown lineage is harmless.
        g.remove(Path::new("/d/none.toml"));
    }
}
