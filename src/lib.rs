//! kindred breeds families of 3D characters by simulating human diploid
//! reproduction: meiosis and fecundation over a genome of shape, colour and
//! sex genes, expressed on founder meshes that share one topology.
//!
//! The crate is a library with a thin binary over it. See `ARCHITECTURE.md`
//! for the map; in short:
//!
//! - [`genetics`]: the pure core (genome, alleles, meiosis, dominance);
//! - [`config`]: TOML files in, a validated [`lineage::Lineage`] out;
//! - [`mesh`]: founder GLBs, regions, expression, GLB writing;
//! - [`layout`]: the family-tree layout;
//! - [`build`], [`claim`] and [`output`]: the pipeline, the ownership and
//!   lock of its output folder, and its atomic swap;
//! - [`describe`]: how genotypes and phenotypes are named in outputs;
//! - [`pack`]: crowd packs (one shared mesh, morph weights per individual);
//! - [`shard`]: sharded runs and their merge;
//! - [`manifest`], [`chart`], [`viewer`], [`report`]: the manifest format
//!   and what is drawn from an output folder;
//! - [`commands`]: the frontends, one entry point per subcommand, among
//!   them the drop-folder daemon ([`commands::watch`](mod@commands::watch)) and the Blender tree
//!   ([`commands::tree`](mod@commands::tree)).

pub mod build;
pub mod chart;
pub mod claim;
pub mod commands;
pub mod config;
pub mod describe;
pub mod error;
pub mod fingerprint;
pub mod genetics;
pub mod input;
pub mod layout;
pub mod lineage;
pub mod manifest;
pub mod mesh;
pub mod output;
pub mod pack;
pub mod paths;
pub mod populate;
pub mod report;
pub mod seed;
pub mod shard;
pub mod viewer;

pub use error::{Error, Result};
