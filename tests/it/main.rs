//! The single integration-test binary: one link step for every suite.

mod architecture;
mod cli;
mod corpus;
mod daemon;
mod genetics;
mod hostile;
mod kill;
mod mesh;
mod ownership;
mod pedigree;
mod perf;
mod run;
mod support;
mod surface;
mod tree;
mod watch;
