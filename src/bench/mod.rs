//! The speed figures of `softgrasp bench` (see docs/performance.md), measured on this
//! machine.
//!
//! - `moment_ns_per_eval`: one two-contact M(θ) of the closed form (the
//!   paper's example 1), median over repetitions.
//! - `sweep_parallel_speedup`: a parameter sweep of M(θ) over many scenes on
//!   all threads against one thread (rayon pools of each size).
//! - `grasps`: worlds of n grasps (two fixed discs of r = 10 mm and a 0.3 kg
//!   box of 100 × 120 mm each, under gravity, sleeping off), stepped with the
//!   soft-finger plugin and with Rapier's own rigid contact between the same
//!   discs and boxes; same dt and solver settings. The two are timed in turns
//!   and each figure is the median of several repetitions.
//! - `game`: the 60 Hz game world ([`GameWorld`]): a ground, resting boxes
//!   kept awake, and one held box, with soft fingertips and with Rapier's
//!   rigid discs; wall time per frame, medians of several fresh runs of
//!   [`GAME_FRAMES`] frames.
//! - `machine` and `f64_mul_ns`: the CPU (its name and, on x86, its family,
//!   model and stepping numbers) and the latency of one dependent f64
//!   multiply, measured in the same run: a shared machine's speed varies
//!   from day to day, and the gauge tells a slow host from slow code.
//! - `runs` and `targets`: how many full runs each figure is the median of
//!   (`--runs N`, [`run_many`]), and the performance targets with
//!   whether the figures meet them ([`targets`]). The targets are for
//!   medians: one run on a shared machine scatters around them.

mod game;
mod machine;
mod report;
mod run;
mod timing;
mod world;

pub use game::{GAME_DT, GAME_FRAMES, GameFigures, GameWorld, game_figures};
pub use machine::{machine, machine_from_cpuinfo};
pub use report::{
    BenchReport, GraspFigures, MAX_RUNS, Relation, Target, json, median_of, targets, text,
};
pub use run::{grasp_figures, run, run_many, run_with_progress};
pub use timing::{atlas_speedup, f64_mul_ns, moment_ns, moment_thetas, sweep_speedup};
pub use world::{GraspWorld, WorldKind};

#[cfg(test)]
mod tests;
