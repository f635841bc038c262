//! The single integration-test binary: one link step for every suite.

mod architecture;
mod cli;
mod corpus;
mod daemon;
mod genetics;
mod hostile;
mod init;
mod kill;
mod mesh;
mod mutation;
mod ownership;
mod pack;
mod pedigree;
mod perf;
mod population;
mod population_lineage;
mod posed;
mod run;
mod serve;
mod shard;
mod support;
mod surface;
mod tree;
mod watch;
mod watch_export;
