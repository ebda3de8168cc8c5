//! The `softgrasp` command-line program and its building blocks: sweeps of
//! the closed-form model, stability checks in words and numbers, the
//! Appendix B fit, and the report that compares the paper's claims with its
//! equations.
//!
//! The model itself is [`softgrasp_model`]; the Rapier plugin is
//! [`rapier_softfinger`].
//!
//! The modules in layers, from the bottom: `error`, `output`, `number`,
//! `units`, [`warnings`] and [`theta`], which import nothing of the command; `chart`, the
//! drawing primitives; what the command computes and draws (`sweep`,
//! [`simulate`], [`describe`], `paper_report`, `figures`, `atlas`, `gripper`,
//! [`bench`](mod@bench), [`fit_data`], [`example_tables`]); `cmd`, one
//! module per subcommand with its arguments; and [`cli`], which parses and
//! dispatches. A module imports only from the layers below it. Public are
//! the modules that the examples, benches and tests call.

mod atlas;
pub mod bench;
mod chart;
pub mod cli;
mod cmd;
pub mod describe;
mod error;
pub mod example_tables;
mod figures;
pub mod fit_data;
mod gripper;
mod number;
mod output;
mod paper_report;
pub mod scene_world;
pub mod simulate;
mod sweep;
pub mod theta;
mod units;
pub mod warnings;

pub use softgrasp_model as model;
