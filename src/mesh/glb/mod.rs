//! GLB files: reading founders ([`read()`]) and writing individuals
//! ([`write()`]), with the binary layout every written GLB shares
//! ([`builder`]).

pub mod builder;
mod read;
mod write;

pub use read::{GlbError, MAX_GLB_BYTES, MAX_PRIMITIVES, MAX_VERTICES, read, read_file};
pub use write::{GlbContent, bounds, untextured, write};
