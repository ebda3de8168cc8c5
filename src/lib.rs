//! The `softgrasp` command-line program and its building blocks: sweeps of
//! the closed-form model, stability checks in words and numbers, the
//! Appendix B fit, and the report that compares the paper's claims with its
//! equations.
//!
//! The model itself is [`softgrasp_model`]; the Rapier plugin is
//! [`rapier_softfinger`].

pub mod atlas;
pub mod bench;
pub mod cli;
pub mod demo;
pub mod describe;
pub mod gripper;
pub mod output;
pub mod plot;
pub mod report;
pub mod simulate;
pub mod sweep;
pub mod theta;

pub use softgrasp_model as model;
