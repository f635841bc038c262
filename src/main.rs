//! The `kindred` command line: parses arguments with clap, turns them into
//! the library's options and prints errors with their causes.

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use kindred::error::exit;
use kindred::{Error, commands, config};

const EXIT_CODES: &str = "\
Exit codes:
  0  success
  1  internal error (a bug: please report it)
  2  bad command-line usage
  3  invalid, missing or unreadable lineage, genome or region file
  4  a founder mesh is missing, broken or does not match the others
  5  writing the output failed (folder, permissions, disk)
  6  Blender is missing or failed
  7  the system refused a resource (threads, signal handlers, file watching)
  8  a shard folder given to merge is invalid, incomplete or of another run";

/// Breeds families of 3D characters by simulated diploid inheritance.
#[derive(Parser)]
#[command(name = "kindred", version, about, after_help = EXIT_CODES)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

/// Where the files a lineage names may be, for every command that reads a lineage.
#[derive(clap::Args, Clone, Copy, Debug)]
struct Confinement {
    /// Allow paths that lead outside the lineage's folder (absolute, `..`, symlinks).
    #[arg(long)]
    allow_outside: bool,
}

impl Confinement {
    /// The library's load options: the lineage's own folder, unless allowed out.
    fn load_options(self) -> config::LoadOptions {
        config::LoadOptions {
            root: None,
            allow_outside: self.allow_outside,
            plan_only: false,
        }
    }
}

#[derive(Subcommand)]
enum Command {
    /// Breed a lineage and write one GLB per individual and a manifest.
    Run {
        /// The lineage TOML.
        lineage: PathBuf,
        /// The output folder (default: `out/<lineage name>` beside the lineage file).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Worker threads (default: one per core). Output is the same for any number.
        #[arg(long)]
        jobs: Option<usize>,
        /// No progress bar or summary line.
        #[arg(long, short)]
        quiet: bool,
        #[command(flatten)]
        confinement: Confinement,
        /// Write a crowd pack (pack/part-NNNNN.glb: one shared mesh with morph targets,
        /// one node per individual with its weights) instead of one GLB per individual.
        #[arg(long)]
        pack: bool,
        /// The most individuals per pack part (1 to 50000; implies --pack; default: the
        /// lineage's `[output] part_size`, else 50000). Smaller parts give shards more to share.
        #[arg(long, value_name = "N", value_parser = clap::builder::RangedU64ValueParser::<usize>::new().range(1..=kindred::pack::PART_SIZE as u64))]
        part_size: Option<usize>,
        /// Write only shard K of N (0-based, e.g. 0/4 … 3/4): every N-th individual
        /// (or pack part), the whole manifest, and a shard record; join shards with `merge`.
        #[arg(long, value_name = "K/N")]
        shard: Option<String>,
    },
    /// Join the folders of `run --shard K/N` (all N of one run) into the output of the unsharded run.
    Merge {
        /// The shard folders, in any order.
        #[arg(required = true)]
        shards: Vec<PathBuf>,
        /// The merged output folder.
        #[arg(long)]
        out: PathBuf,
        /// No summary line.
        #[arg(long, short)]
        quiet: bool,
    },
    /// Import a run's output into Blender as a family tree (.blend, optional PNG preview and head portraits).
    Tree {
        /// The output folder of `kindred run` (holding manifest.json).
        output: PathBuf,
        /// Where to save the .blend (default: OUTPUT.blend, beside the output folder,
        /// which the next run replaces whole).
        #[arg(long)]
        blend: Option<PathBuf>,
        /// Render a PNG preview here.
        #[arg(long)]
        render: Option<PathBuf>,
        /// Render every individual's head (front and three-quarter view), laid out as
        /// the tree, into this PNG.
        #[arg(long, value_name = "PNG")]
        portraits: Option<PathBuf>,
        /// Render one couple and their children (front and three-quarter view) into this PNG.
        #[arg(long, value_name = "PNG")]
        contact_sheet: Option<PathBuf>,
        /// The couple of --contact-sheet (default: the couple of the last generation
        /// with the most children).
        #[arg(long, value_name = "FATHER,MOTHER", requires = "contact_sheet", value_parser = parse_couple)]
        couple: Option<(String, String)>,
        /// Size of one head tile in pixels, 32 to 2048 (default: 256).
        #[arg(long, value_name = "PX", value_parser = clap::value_parser!(u32).range(32..=2048))]
        tile: Option<u32>,
        /// Pose every rigged individual with this clip at this time (default: the
        /// clip's middle) before the renders, e.g. `wave` or `wave@0.5`.
        #[arg(long, value_name = "CLIP[@SECONDS]")]
        pose: Option<String>,
        /// Set these shape keys (face units) on every individual before the renders,
        /// e.g. `jawOpen=0.6,eyeBlinkLeft=1`.
        #[arg(long, value_name = "NAME=WEIGHT[,...]")]
        expression: Option<String>,
        /// The Blender executable (default: $KINDRED_BLENDER, then `blender` on PATH).
        #[arg(long)]
        blender: Option<PathBuf>,
    },
    /// Write a starter lineage for the founders of a drop folder (founders.json or its
    /// GLBs): LINEAGE.toml, LINEAGE.genome.toml and LINEAGE.zones.toml, then check it.
    Init {
        /// The drop folder holding the founder GLBs (and the exporter's founders.json).
        drop_dir: PathBuf,
        /// The lineage file to write, NAME.toml, in DROP_DIR or a folder above it
        /// (default: DROP_DIR/lineage.toml); the genome and zones files go beside it.
        #[arg(long, value_name = "FILE")]
        out: Option<PathBuf>,
        /// Replace the three files if they exist (otherwise kindred init refuses).
        #[arg(long)]
        force: bool,
    },
    /// Validate a lineage and its meshes and report every problem.
    Check {
        /// The lineage TOML.
        lineage: PathBuf,
        #[command(flatten)]
        confinement: Confinement,
    },
    /// Simulate a lineage's populations and write their summary (allele
    /// frequencies, ancestry, colour classes per generation) as JSON and SVG.
    Report {
        /// The lineage TOML (with [[population]] tables).
        lineage: PathBuf,
        /// The folder to write population-summary.json and .svg into.
        #[arg(long)]
        out: PathBuf,
        #[command(flatten)]
        confinement: Confinement,
    },
    /// Simulate children of any two individuals and print the distribution of
    /// genotypes and phenotypes.
    Cross {
        /// The lineage TOML.
        lineage: PathBuf,
        /// The father's id.
        #[arg(long)]
        father: String,
        /// The mother's id.
        #[arg(long)]
        mother: String,
        /// How many children.
        #[arg(long, default_value_t = 1000)]
        count: u64,
        /// One JSON object per child and line instead of the table.
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        confinement: Confinement,
    },
    /// Watch a drop folder: build every lineage TOML in it, then rebuild what
    /// each change affects (see SPEC section 7). Stops on Ctrl-C / SIGTERM.
    Watch {
        /// The drop folder (lineage TOMLs at its top, founders anywhere in it).
        drop_dir: PathBuf,
        /// The output folder (default: DROP_DIR/out): lineage L goes to OUT/L
        /// with its status in OUT/L.status.json.
        #[arg(long)]
        out: Option<PathBuf>,
        /// Poll for changes every MS milliseconds instead of using file
        /// notifications (network drives, WSL).
        #[arg(long, value_name = "MS", num_args = 0..=1, default_missing_value = "500")]
        poll: Option<u64>,
        /// Run the Blender tree script after each successful build that changed
        /// something (saves OUT/L.blend).
        #[arg(long)]
        tree: bool,
        /// Debounce delay: a burst of events ends after this many quiet milliseconds.
        #[arg(long, value_name = "MS", default_value_t = 50)]
        debounce: u64,
        /// How long writing still in progress is waited for: a GLB shorter than its
        /// length header (then reported), or an export (its `.kindred-export-*`
        /// folder: builds wait for the whole export, until it ends or the drop
        /// folder is quiet for MS).
        #[arg(long, value_name = "MS", default_value_t = 3000)]
        settle: u64,
        /// Worker threads per build (default: one per core).
        #[arg(long)]
        jobs: Option<usize>,
    },
    /// Draw the pedigree chart of an output folder for one allele: print
    /// each individual's status (expresses, carrier, clear, unknown) and
    /// write the SVG chart with --svg.
    Pedigree {
        /// The output folder of `kindred run` (holding manifest.json).
        output: PathBuf,
        /// GENE or GENE=ALLELE; without an allele, the gene's allele that
        /// someone carries hidden.
        #[arg(long = "trait", value_name = "GENE[=ALLELE]")]
        followed: String,
        /// Write the SVG chart here.
        #[arg(long, value_name = "FILE")]
        svg: Option<PathBuf>,
    },
    /// Write the web viewer of an output folder (OUTPUT/index.html and
    /// OUTPUT/viewer/): the pedigree chart, the 3D meshes, genotypes.
    View {
        /// The output folder of `kindred run` (holding manifest.json).
        output: PathBuf,
        /// The allele the chart follows at first (default: the first gene,
        /// by name, with an allele someone carries hidden).
        #[arg(long = "trait", value_name = "GENE[=ALLELE]")]
        followed: Option<String>,
        /// Also write viewer/meshes/N.js wrappers of the GLBs so that meshes
        /// load from file:// too (browsers refuse file:// fetches); takes
        /// 1.33 times the GLBs' size on disk.
        #[arg(long)]
        file_meshes: bool,
        /// Then serve the folder on http://127.0.0.1:PORT until interrupted.
        #[arg(long)]
        serve: bool,
        /// The port for --serve (0: any free port).
        #[arg(long, default_value_t = 8765)]
        port: u16,
        /// How long --serve waits for a request head, and for a client to
        /// read, in milliseconds (default 10000; the tests shorten it).
        #[arg(long, hide = true, requires = "serve", value_name = "MS",
              value_parser = clap::value_parser!(u64).range(1..=3_600_000))]
        serve_timeout_ms: Option<u64>,
    },
    /// Show an individual's genotype, where each allele came from, what is
    /// expressed and what is carried hidden.
    Inspect {
        /// The lineage TOML.
        lineage: PathBuf,
        /// The individual's id.
        id: String,
        #[command(flatten)]
        confinement: Confinement,
    },
}

/// What a panic prints: a bug in kindred, never the user's fault.
const PANIC_ADVICE: &str = "this is a bug in kindred, not a problem with your files: please report it with the command and the inputs that caused it";

fn main() -> ExitCode {
    // A panic is reported as an internal error and exits 1, as documented
    // (not Rust's 101); unwinding first lets staging folders clean up.
    std::panic::set_hook(Box::new(|info| {
        eprintln!("error: internal error: {info}\n  {PANIC_ADVICE}");
    }));
    std::panic::catch_unwind(run_cli).unwrap_or(ExitCode::from(exit::INTERNAL))
}

fn run_cli() -> ExitCode {
    let cli = Cli::parse();
    // Lets the tests prove the panic path (hook, exit code) end to end.
    if std::env::var_os("KINDRED_TEST_PANIC").is_some() {
        panic!("KINDRED_TEST_PANIC is set");
    }
    let stdout = std::io::stdout();
    let mut out = stdout.lock();
    let result = match cli.command {
        Command::Run {
            lineage,
            out,
            jobs,
            quiet,
            confinement,
            pack,
            part_size,
            shard,
        } => run(
            &lineage,
            out,
            jobs,
            quiet,
            (pack, part_size, shard),
            &confinement.load_options(),
        ),
        Command::Merge { shards, out, quiet } => commands::merge(&shards, &out).map(|r| {
            if !quiet {
                eprintln!(
                    "{}: {} shards, {} files merged into {}",
                    r.lineage,
                    r.shards,
                    r.files,
                    out.display()
                );
            }
        }),
        Command::Tree {
            output,
            blend,
            render,
            portraits,
            contact_sheet,
            couple,
            tile,
            pose,
            expression,
            blender,
        } => commands::tree_with_portraits(
            &commands::TreeOptions {
                output,
                blend,
                render,
                blender,
                scratch: None,
            },
            &commands::PortraitOptions {
                portraits,
                contact_sheet,
                couple,
                tile,
                pose,
                expression,
            },
        )
        .map(|blend| {
            eprintln!("saved {}", blend.display());
        }),
        Command::Init {
            drop_dir,
            out: file,
            force,
        } => commands::init(
            &commands::InitOptions {
                drop_dir,
                out: file,
                force,
            },
            &mut out,
        ),
        Command::Check {
            lineage,
            confinement,
        } => commands::check(&lineage, &confinement.load_options(), &mut out),
        Command::Report {
            lineage,
            out: folder,
            confinement,
        } => commands::report(&lineage, &confinement.load_options(), &folder, &mut out),
        Command::Cross {
            lineage,
            father,
            mother,
            count,
            json,
            confinement,
        } => config::load_with(&lineage, &confinement.load_options()).and_then(|l| {
            commands::cross(
                &l,
                &commands::CrossOptions {
                    father,
                    mother,
                    count,
                    json,
                },
                &mut out,
            )
        }),
        Command::Watch {
            drop_dir,
            out,
            poll,
            tree,
            debounce,
            settle,
            jobs,
        } => watch(commands::WatchOptions {
            drop_dir,
            out,
            poll: poll.map(std::time::Duration::from_millis),
            tree,
            debounce: std::time::Duration::from_millis(debounce.max(1)),
            settle: std::time::Duration::from_millis(settle),
            jobs,
        }),
        Command::Pedigree {
            output,
            followed,
            svg,
        } => commands::pedigree(&output, &followed, svg.as_deref(), &mut out),
        Command::View {
            output,
            followed,
            file_meshes,
            serve,
            port,
            serve_timeout_ms,
        } => commands::view(
            &commands::ViewOptions {
                output,
                followed,
                file_meshes,
                serve: serve.then_some(port),
                serve_timeout: serve_timeout_ms.map(std::time::Duration::from_millis),
            },
            &mut out,
        ),
        Command::Inspect {
            lineage,
            id,
            confinement,
        } => config::load_with(&lineage, &confinement.load_options())
            .and_then(|l| commands::inspect(&l, &id, &mut out)),
    };
    let _ = out.flush();
    match result {
        Ok(()) => ExitCode::from(exit::OK),
        // `kindred cross --json | head`: the reader closed the pipe.
        Err(e) if e.is_broken_pipe() => ExitCode::from(exit::OK),
        Err(e) => {
            report(&e);
            ExitCode::from(e.exit_code())
        }
    }
}

fn run(
    path: &std::path::Path,
    out: Option<PathBuf>,
    jobs: Option<usize>,
    quiet: bool,
    (pack, part_size, shard): (bool, Option<usize>, Option<String>),
    load: &config::LoadOptions,
) -> kindred::Result<()> {
    kindred::build::worker_threads(jobs)?;
    let shard = shard
        .as_deref()
        .map(kindred::shard::Shard::parse)
        .transpose()?;
    let lineage = config::load_with(path, load)?;
    let out = out.unwrap_or_else(|| commands::default_out(&lineage));
    let options = kindred::build::BuildOptions {
        out: out.clone(),
        jobs,
        progress: !quiet,
        format: if pack || part_size.is_some() {
            kindred::build::OutputFormat::Pack
        } else {
            kindred::build::OutputFormat::Glb
        },
        part_size,
        shard,
    };
    let report = commands::run_lineage(&lineage, &options)?;
    for w in &report.warnings {
        eprintln!("warning: {w}");
    }
    if !quiet {
        eprintln!(
            "{}: {} individuals in {} ({} written, {} unchanged) in {:.2} s",
            report.lineage,
            report.individuals,
            out.display(),
            report.written,
            report.reused,
            report.seconds
        );
    }
    Ok(())
}

/// Runs the daemon until SIGINT or SIGTERM. The first signal lets the build
/// in progress finish and exits 0; a second one exits at once (code 1).
fn watch(options: commands::WatchOptions) -> kindred::Result<()> {
    use std::sync::Arc;
    use std::sync::atomic::AtomicBool;
    let shutdown = Arc::new(AtomicBool::new(false));
    for signal in [signal_hook::consts::SIGINT, signal_hook::consts::SIGTERM] {
        let registered =
            signal_hook::flag::register_conditional_shutdown(signal, 1, Arc::clone(&shutdown))
                .and_then(|_| signal_hook::flag::register(signal, Arc::clone(&shutdown)));
        if let Err(e) = registered {
            return Err(Error::System(format!("cannot handle signal {signal}: {e}")));
        }
    }
    commands::watch(&options, &shutdown)
}

/// Prints an error and its chain of causes to stderr.
fn report(error: &Error) {
    let mut stderr = std::io::stderr().lock();
    let _ = writeln!(stderr, "error: {error}");
    let mut source = std::error::Error::source(error);
    while let Some(cause) = source {
        let _ = writeln!(stderr, "  caused by: {cause}");
        source = cause.source();
    }
}

/// `FATHER,MOTHER` for `kindred tree --couple`.
fn parse_couple(value: &str) -> Result<(String, String), String> {
    match value.split(',').map(str::trim).collect::<Vec<_>>()[..] {
        [father, mother] if !father.is_empty() && !mother.is_empty() => {
            Ok((father.to_string(), mother.to_string()))
        }
        _ => Err("expected FATHER,MOTHER (two ids separated by a comma)".into()),
    }
}
