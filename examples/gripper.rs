//! A parallel-jaw gripper picks a box off the ground by its sides, 30 mm
//! below its centre of mass, lifts it under gravity and takes a torque
//! impulse; once with the soft fingertips of the plugin and once with
//! Rapier's rigid discs. Prints θ(t) of both and writes theta.svg and SVG
//! frames to out/gripper.
//!
//! `cargo run --release --example gripper`

fn main() -> std::process::ExitCode {
    softgrasp::cli::run(["softgrasp", "demo", "gripper", "--out", "out/gripper"])
}
