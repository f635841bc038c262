//! The single integration-test binary: one link step for every suite.

mod cli;
mod genetics;
mod support;
mod tree;
