//! Calling Blender for the family-tree step.
//!
//! The tree script (`blender_scripts/kindred_tree.py`) and the helper modules
//! it imports (`kindred_common.py`, `kindred_rig.py`, `kindred_rig_bpy.py`)
//! are built into the binary, so `kindred tree` works wherever kindred is
//! installed: all are written to a temporary folder and the script is run with
//! `blender --background --factory-startup --python-exit-code 1 --python SCRIPT -- ARGS`.
//!
//! Blender runs with a clean Python environment ([`clean_python_env`]): a
//! Blender built against the system's Python (Debian's) takes its Python
//! home from the first `python3.x` on `PATH` and honours `PYTHONPATH` and
//! `PYTHONHOME`, so a user's pyenv, virtualenv or conda would hide the
//! system's modules (numpy, which its glTF importer needs). When Blender
//! fails, the last lines of the Python traceback it printed are shown.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::error::{Error, Result};

/// The tree script, as shipped in `blender_scripts/`.
pub const TREE_SCRIPT: &str = include_str!("../../blender_scripts/kindred_tree.py");

/// The bpy-free helper module the tree script imports, written beside it.
pub const COMMON_SCRIPT: &str = include_str!("../../blender_scripts/kindred_common.py");

/// The modules of rigged individuals the tree script imports (bpy-free, and
/// the Blender side), written beside it under these names.
pub const RIG_SCRIPTS: [(&str, &str); 2] = [
    (
        "kindred_rig.py",
        include_str!("../../blender_scripts/kindred_rig.py"),
    ),
    (
        "kindred_rig_bpy.py",
        include_str!("../../blender_scripts/kindred_rig_bpy.py"),
    ),
];

/// Environment variable naming the Blender executable.
pub const BLENDER_ENV: &str = "KINDRED_BLENDER";

/// What the tree step makes.
#[derive(Clone, Debug, Default)]
pub struct TreeOptions {
    /// The output folder of a run (holding `manifest.json`).
    pub output: PathBuf,
    /// Where to save the `.blend` (default: `<output>.blend` beside the
    /// output folder, which the next run replaces whole).
    pub blend: Option<PathBuf>,
    /// Where to render a PNG preview, if wanted.
    pub render: Option<PathBuf>,
    /// The Blender executable (default: `$KINDRED_BLENDER`, then `blender` on `PATH`).
    pub blender: Option<PathBuf>,
    /// Folder for the temporary copy of the script (default: the system's
    /// temporary folder; the daemon passes its output folder so that it
    /// writes nowhere else).
    pub scratch: Option<PathBuf>,
}

/// Head close-ups the tree step renders as well (all optional): see
/// `docs/blender.md`, "Portraits".
#[derive(Clone, Debug, Default)]
pub struct PortraitOptions {
    /// Every individual's head, front and three-quarter, laid out as the tree.
    pub portraits: Option<PathBuf>,
    /// One couple and their children, front and three-quarter.
    pub contact_sheet: Option<PathBuf>,
    /// The couple of the contact sheet, `(father, mother)` (default: the
    /// couple of the last generation with the most children).
    pub couple: Option<(String, String)>,
    /// Size of one head tile in pixels (default: the script's, 256).
    pub tile: Option<u32>,
    /// `--pose CLIP[@SECONDS]`: every rigged individual posed with that clip
    /// before the renders (checked by the script).
    pub pose: Option<String>,
    /// `--expression NAME=WEIGHT[,...]`: shape keys set on every individual
    /// before the renders (checked by the script).
    pub expression: Option<String>,
}

/// Finds Blender: the explicit path, `$KINDRED_BLENDER`, or `blender` on `PATH`.
pub fn find_blender(explicit: Option<&Path>) -> Result<PathBuf> {
    let candidate = explicit
        .map(Path::to_path_buf)
        .or_else(|| std::env::var_os(BLENDER_ENV).map(PathBuf::from))
        .unwrap_or_else(|| PathBuf::from("blender"));
    if candidate.components().count() > 1 {
        return if candidate.is_file() {
            Ok(candidate)
        } else {
            Err(Error::Tool(format!(
                "Blender was not found at {}; install Blender or fix --blender",
                candidate.display()
            )))
        };
    }
    let path = std::env::var_os("PATH").unwrap_or_default();
    std::env::split_paths(&path)
        .map(|dir| dir.join(&candidate))
        .find(|p| p.is_file())
        .ok_or_else(|| {
            Error::Tool(format!(
                "Blender is not installed (no `{}` on PATH); install it (e.g. `apt-get install blender`) or pass --blender PATH or set {BLENDER_ENV}",
                candidate.display()
            ))
        })
}

/// Runs the tree script on a run's output folder.
pub fn tree(options: &TreeOptions) -> Result<PathBuf> {
    tree_with_portraits(options, &PortraitOptions::default())
}

/// Runs the tree script on a run's output folder and renders the portraits
/// asked for.
pub fn tree_with_portraits(options: &TreeOptions, portraits: &PortraitOptions) -> Result<PathBuf> {
    let blender = find_blender(options.blender.as_deref())?;
    let manifest = options.output.join(crate::manifest::MANIFEST);
    if !manifest.is_file() {
        return Err(Error::Usage(format!(
            "{} does not exist; run `kindred run` first",
            manifest.display()
        )));
    }
    let blend = options
        .blend
        .clone()
        .unwrap_or_else(|| beside(&options.output, "blend"));
    let script_dir = tempfile_dir(options.scratch.as_deref())?;
    let script = script_dir.join("kindred_tree.py");
    std::fs::write(&script, TREE_SCRIPT).map_err(|e| Error::io("write", &script, e))?;
    let common = script_dir.join("kindred_common.py");
    std::fs::write(&common, COMMON_SCRIPT).map_err(|e| Error::io("write", &common, e))?;
    for (name, text) in RIG_SCRIPTS {
        let path = script_dir.join(name);
        std::fs::write(&path, text).map_err(|e| Error::io("write", &path, e))?;
    }
    let mut command = Command::new(&blender);
    clean_python_env(&mut command, &blender);
    command
        .args([
            "--background",
            "--factory-startup",
            "--python-exit-code",
            "1",
            "--python",
        ])
        .arg(&script)
        .arg("--")
        .arg(&manifest)
        .arg("--blend")
        .arg(&blend);
    if let Some(png) = &options.render {
        command.arg("--render").arg(png);
    }
    if let Some(png) = &portraits.portraits {
        command.arg("--portraits").arg(png);
    }
    if let Some(png) = &portraits.contact_sheet {
        command.arg("--contact-sheet").arg(png);
    }
    if let Some((father, mother)) = &portraits.couple {
        command.arg("--couple").arg(format!("{father},{mother}"));
    }
    if let Some(tile) = portraits.tile {
        command.arg("--tile").arg(tile.to_string());
    }
    if let Some(pose) = &portraits.pose {
        command.arg("--pose").arg(pose);
    }
    if let Some(expression) = &portraits.expression {
        command.arg("--expression").arg(expression);
    }
    let modified = |p: &Path| std::fs::metadata(p).and_then(|m| m.modified()).ok();
    let before = modified(&blend);
    let output = command.output();
    let _ = std::fs::remove_dir_all(&script_dir);
    let output =
        output.map_err(|e| Error::Tool(format!("cannot start {}: {e}", blender.display())))?;
    if !output.status.success() {
        let stderr = String::from_utf8_lossy(&output.stderr);
        let reason = stderr
            .lines()
            .rev()
            .find(|l| l.contains("kindred_tree: error"))
            // Python could not even start (a wrong Python home).
            .or_else(|| stderr.lines().find(|l| l.starts_with("Fatal Python error")))
            .or_else(|| stderr.lines().rev().find(|l| !l.trim().is_empty()))
            .unwrap_or("no message");
        let traceback = traceback_tail(&stderr, TRACEBACK_LINES)
            .map(|lines| {
                format!(
                    "\n  Blender's Python traceback ended with:\n    {}",
                    lines.join("\n    ")
                )
            })
            .unwrap_or_default();
        return Err(Error::Tool(format!(
            "Blender failed on {} ({}): {reason}{traceback}",
            manifest.display(),
            output.status
        )));
    }
    // Blender can exit 0 without saving (a script that never reached the
    // save): trust the file, not the exit code.
    let after = modified(&blend);
    if after.is_none() || after == before {
        return Err(Error::Tool(format!(
            "Blender exited without saving {}; run the tree script by hand to see why",
            blend.display()
        )));
    }
    Ok(blend)
}

/// Environment variables that point Python elsewhere than Blender's own
/// (besides every `PYTHON*` variable, which are all removed).
const PYTHON_ENV: [&str; 8] = [
    "VIRTUAL_ENV",
    "VIRTUAL_ENV_PROMPT",
    "CONDA_PREFIX",
    "CONDA_DEFAULT_ENV",
    "CONDA_PYTHON_EXE",
    "CONDA_SHLVL",
    "PYENV_VERSION",
    "__PYVENV_LAUNCHER__",
];

/// The system folders searched first for `python3.x`.
const SYSTEM_BIN: [&str; 2] = ["/usr/bin", "/bin"];

/// Starts Blender with a clean Python environment: no `PYTHON*`, virtualenv,
/// conda or pyenv variables, and a `PATH` that looks in Blender's own folder
/// and the system's (`/usr/bin`, `/bin`) before the user's, so that the
/// `python3.x` a system-Python Blender takes its home from is the system's
/// (a pyenv or virtualenv `python3.11` first on `PATH` makes Debian's
/// Blender use that Python's library, without numpy). A Blender that
/// bundles its Python does not look at either.
pub fn clean_python_env(command: &mut Command, blender: &Path) {
    for (name, _) in std::env::vars_os() {
        let text = name.to_string_lossy();
        if text.starts_with("PYTHON") || PYTHON_ENV.contains(&text.as_ref()) {
            command.env_remove(&name);
        }
    }
    let own = std::fs::canonicalize(blender)
        .ok()
        .and_then(|p| p.parent().map(Path::to_path_buf));
    let user = std::env::var_os("PATH").unwrap_or_default();
    let mut dirs: Vec<PathBuf> = own.into_iter().collect();
    dirs.extend(SYSTEM_BIN.iter().map(PathBuf::from));
    dirs.extend(std::env::split_paths(&user));
    let mut seen = Vec::new();
    dirs.retain(|d| {
        let new = !seen.contains(d);
        seen.push(d.clone());
        new
    });
    if let Ok(path) = std::env::join_paths(dirs) {
        command.env("PATH", path);
    }
}

/// The most lines of a Python traceback shown when Blender fails.
pub const TRACEBACK_LINES: usize = 8;

/// The last `max` lines of the last Python traceback in Blender's stderr,
/// ending with the exception (`ModuleNotFoundError: No module named
/// 'numpy'`), or `None` when there is none.
pub fn traceback_tail(stderr: &str, max: usize) -> Option<Vec<&str>> {
    let lines: Vec<&str> = stderr.lines().collect();
    let start = lines
        .iter()
        .rposition(|l| l.starts_with("Traceback (most recent call last):"))?;
    // Frames are indented; the exception is the first line that is not.
    let body = &lines[start + 1..];
    let end = body
        .iter()
        .position(|l| !l.starts_with(' ') && !l.trim().is_empty())
        .map_or(body.len(), |e| e + 1);
    let block: Vec<&str> = body[..end]
        .iter()
        .copied()
        .filter(|l| !l.trim().is_empty() && !l.trim().chars().all(|c| matches!(c, '^' | '~')))
        .collect();
    (!block.is_empty()).then(|| block[block.len().saturating_sub(max)..].to_vec())
}

/// `<folder>.<extension>` next to a folder (`out/case2` → `out/case2.blend`).
fn beside(folder: &Path, extension: &str) -> PathBuf {
    let name = folder
        .file_name()
        .map_or_else(|| "tree".into(), |n| n.to_string_lossy().into_owned());
    folder.with_file_name(format!("{name}.{extension}"))
}

/// A fresh private folder for the script, inside `parent` if given.
fn tempfile_dir(parent: Option<&Path>) -> Result<PathBuf> {
    let parent = parent.map_or_else(std::env::temp_dir, Path::to_path_buf);
    let dir = parent.join(format!(
        ".kindred-tree-{}-{:x}",
        std::process::id(),
        rand::random::<u64>()
    ));
    std::fs::create_dir_all(&dir).map_err(|e| Error::io("create", &dir, e))?;
    Ok(dir)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_traceback_tail_ends_with_the_exception() {
        let stderr = "Blender 3.4.1\nTraceback (most recent call last):\n  File \"a.py\", line 1, in <module>\n    import b\n           ^^^^\n  File \"b.py\", line 6, in <module>\n    import numpy as np\nModuleNotFoundError: No module named 'numpy'\nkindred_tree: error: x.glb: glTF import failed: Location: ops.py:113\n";
        let tail = traceback_tail(stderr, 3).expect("a traceback");
        assert_eq!(
            tail,
            [
                "  File \"b.py\", line 6, in <module>",
                "    import numpy as np",
                "ModuleNotFoundError: No module named 'numpy'"
            ]
        );
        assert_eq!(traceback_tail("no traceback here\n", 3), None);
    }
}
