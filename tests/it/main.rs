//! The single integration-test binary: one link step for every suite.

mod cli;
mod corpus;
mod genetics;
mod kill;
mod mesh;
mod perf;
mod run;
mod support;
mod surface;
mod tree;
mod watch;
