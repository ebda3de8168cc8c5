//! The subcommands: each module owns its arguments (a `clap::Args` struct)
//! and turns them into the text for standard output, writing any files it
//! was asked for on the way. `crate::cli` only parses and dispatches.

pub(crate) mod atlas;
pub(crate) mod balance;
pub(crate) mod bench;
pub(crate) mod check;
mod common;
pub(crate) mod demo;
pub(crate) mod fit;
pub(crate) mod paper;
pub(crate) mod plot;
pub(crate) mod simulate;
pub(crate) mod sweep;
pub(crate) mod template;
