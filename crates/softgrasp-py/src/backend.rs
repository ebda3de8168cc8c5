//! The one place this crate reaches into the root `softgrasp` crate (the
//! command's library): the stability report of `check`, and the simulated
//! sweep and release. Everything else comes from `softgrasp_model`.

use softgrasp_model::{InputError, Scene};

pub use softgrasp::simulate::{ReleaseRun, SweepPoint};

/// The document `softgrasp check --format json` prints for `scene`, from
/// the command's own function.
#[must_use]
pub fn check_json(scene: &Scene) -> serde_json::Value {
    softgrasp::describe::check_json(scene)
}

/// The quasi-static sweep of `softgrasp simulate --mode sweep` at the angles
/// `thetas_deg` \[deg\], in their order, with time step `dt` \[s\].
pub fn simulated_sweep(
    scene: &Scene,
    thetas_deg: &[f64],
    dt: f64,
) -> Result<Vec<SweepPoint>, InputError> {
    softgrasp::simulate::quasi_static_sweep(scene, thetas_deg, dt)
}

/// The release of `softgrasp simulate --mode release`: ω₀ \[rad/s\] at θ = 0,
/// for `duration` \[s\] in steps of `dt` \[s\].
pub fn simulated_release(
    scene: &Scene,
    omega0: f64,
    duration: f64,
    dt: f64,
) -> Result<ReleaseRun, InputError> {
    softgrasp::simulate::release(scene, omega0, duration, dt)
}

/// The summary `softgrasp simulate --mode release` prints as JSON.
#[must_use]
pub fn release_json(scene: &Scene, omega0: f64, dt: f64, run: &ReleaseRun) -> serde_json::Value {
    softgrasp::simulate::release_json(&scene.name, omega0, dt, run)
}
