//! GLB files: reading founders ([`read()`]) and writing individuals
//! ([`write()`], with their rig: `rigged.rs`), with the binary layout every
//! written GLB shares (`builder.rs`: `Bin`, the one layout of views,
//! accessors and the container).

mod builder;
mod read;
mod rigged;
mod write;

pub use read::{
    GlbError, MAX_GLB_BYTES, MAX_PRIMITIVES, MAX_VERTICES, node_extra, read, read_file,
};
pub use rigged::{RigContent, SkinContent};
pub use write::{GlbContent, write};

// For the crowd-pack writer (`crate::pack::writer`), which lays out its GLB
// with the same builder.
pub(crate) use builder::{ARRAY, Bin, ViewData, accessor, json_bounds, sparse_delta};
pub(crate) use write::{bounds, untextured};
