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
  3  invalid lineage, genome or region file
  4  a founder mesh is missing, broken or does not match the others
  5  reading or writing files failed
  6  Blender is missing or failed";

/// Breeds families of 3D characters by simulated diploid inheritance.
#[derive(Parser)]
#[command(name = "kindred", version, about, after_help = EXIT_CODES)]
struct Cli {
    #[command(subcommand)]
    command: Command,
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
    },
    /// Import a run's output into Blender as a family tree (.blend, optional PNG).
    Tree {
        /// The output folder of `kindred run` (holding manifest.json).
        output: PathBuf,
        /// Where to save the .blend (default: OUTPUT/tree.blend).
        #[arg(long)]
        blend: Option<PathBuf>,
        /// Render a PNG preview here.
        #[arg(long)]
        render: Option<PathBuf>,
        /// The Blender executable (default: $KINDRED_BLENDER, then `blender` on PATH).
        #[arg(long)]
        blender: Option<PathBuf>,
    },
    /// Validate a lineage and its meshes and report every problem.
    Check {
        /// The lineage TOML.
        lineage: PathBuf,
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
    },
    /// Show an individual's genotype, where each allele came from, what is
    /// expressed and what is carried hidden.
    Inspect {
        /// The lineage TOML.
        lineage: PathBuf,
        /// The individual's id.
        id: String,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let stdout = std::io::stdout();
    let mut out = stdout.lock();
    let result = match cli.command {
        Command::Run {
            lineage,
            out,
            jobs,
            quiet,
        } => run(&lineage, out, jobs, quiet),
        Command::Tree { output, blend, render, blender } => {
            kindred::blender::tree(&kindred::blender::TreeOptions { output, blend, render, blender }).map(|blend| {
                eprintln!("saved {}", blend.display());
            })
        }
        Command::Check { lineage } => commands::check(&lineage, &mut out),
        Command::Cross {
            lineage,
            father,
            mother,
            count,
            json,
        } => config::load(&lineage).and_then(|l| {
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
        Command::Inspect { lineage, id } => {
            config::load(&lineage).and_then(|l| commands::inspect(&l, &id, &mut out))
        }
    };
    let _ = out.flush();
    match result {
        Ok(()) => ExitCode::from(exit::OK),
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
) -> kindred::Result<()> {
    if jobs == Some(0) {
        return Err(Error::Usage("--jobs must be at least 1".into()));
    }
    let out = match out {
        Some(out) => out,
        None => {
            let lineage = config::load(path)?;
            path.parent()
                .unwrap_or(std::path::Path::new(""))
                .join("out")
                .join(&lineage.name)
        }
    };
    let options = kindred::build::BuildOptions {
        out: out.clone(),
        jobs,
        progress: !quiet,
    };
    let report = commands::run(path, &options)?;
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
