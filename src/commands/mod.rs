//! The subcommands, as library functions over validated options.
//!
//! `main.rs` parses the command line with clap and calls these; they write to
//! the given output and return an [`crate::Error`] on failure.

mod check;
mod cross;
mod init;
mod inspect;
mod pedigree;
mod report;
mod run;
pub mod tree;
mod view;
pub mod watch;

pub use crate::shard::merge;
pub use check::check;
pub use cross::{CrossOptions, MAX_COUNT, cross};
pub use init::{DEFAULT_FILE, InitOptions, init};
pub use inspect::inspect;
pub use pedigree::pedigree;
pub use report::{SUMMARY_JSON, SUMMARY_SVG, report};
pub use run::{default_out, run, run_lineage};
pub use tree::{PortraitOptions, TreeOptions, tree, tree_with_portraits};
pub use view::{ViewOptions, view};
pub use watch::{WatchOptions, watch};
