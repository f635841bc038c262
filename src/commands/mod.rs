//! The subcommands, as library functions over validated options.
//!
//! `main.rs` parses the command line with clap and calls these; they write to
//! the given output and return an [`crate::Error`] on failure.

mod check;
mod cross;
mod inspect;
mod run;

pub use check::check;
pub use cross::{CrossOptions, MAX_COUNT, cross};
pub use inspect::inspect;
pub use run::{default_out, run, run_lineage};
