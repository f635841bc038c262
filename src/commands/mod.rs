//! The subcommands, as library functions over validated options.
//!
//! `main.rs` parses the command line with clap and calls these; they write to
//! the given output and return an [`crate::Error`] on failure.

mod check;
mod cross;
mod inspect;
mod pedigree;
mod run;
mod view;

pub use check::{check, check_with};
pub use cross::{CrossOptions, MAX_COUNT, cross};
pub use inspect::inspect;
pub use pedigree::pedigree;
pub use run::{default_out, run, run_lineage, run_with};
pub use view::{ViewOptions, view};
