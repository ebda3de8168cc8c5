//! The one place this crate reaches into the root `softgrasp` crate (the
//! command's library): the stability report of `check`, the simulated
//! sweep and release, and the command's warnings. Everything else comes
//! from `softgrasp_model`.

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

/// The warnings `softgrasp` prints for reading `scene` (a scene that looks
/// like a mistake), one line each, starting `warning: `.
#[must_use]
pub fn scene_warnings(scene: &Scene) -> Vec<String> {
    softgrasp::warnings::scene(scene)
}

/// The warnings of `softgrasp simulate --mode sweep` at `thetas_deg` \[deg\]
/// with time step `dt` \[s\]: angles past the valid range, a friction cone
/// violated, a step too coarse for the stiffness.
#[must_use]
pub fn sweep_warnings(scene: &Scene, thetas_deg: &[f64], dt: f64) -> Vec<String> {
    let mut out = softgrasp::warnings::sweep(scene.grasp(), thetas_deg);
    out.extend(softgrasp::warnings::time_step(scene, dt));
    out
}

/// The warnings of `softgrasp simulate --mode release` for `run` with time
/// step `dt` \[s\]: a step too coarse, a swing past the valid range, an
/// energy drift above 1 %.
#[must_use]
pub fn release_warnings(scene: &Scene, run: &ReleaseRun, dt: f64) -> Vec<String> {
    softgrasp::warnings::release_run(
        scene,
        dt,
        run.theta_min_deg,
        run.theta_max_deg,
        run.energy_drift_rel,
    )
}

/// The warnings `softgrasp fit` prints for `fit`: a stiffness that looks
/// like data in other units.
#[must_use]
pub fn fit_warnings(fit: &softgrasp_model::fit::StiffnessFit) -> Vec<String> {
    softgrasp::warnings::fit(fit)
}

/// The warning `softgrasp balance` prints for a gravity direction
/// `gravity_deg` \[deg\] that looks typed in radians.
#[must_use]
pub fn gravity_warnings(gravity_deg: f64) -> Vec<String> {
    softgrasp::warnings::gravity_direction("gravity_deg", gravity_deg)
}

/// The summary `softgrasp simulate --mode release` prints as JSON.
#[must_use]
pub fn release_json(scene: &Scene, omega0: f64, dt: f64, run: &ReleaseRun) -> serde_json::Value {
    softgrasp::simulate::release_json(&scene.name, omega0, dt, run)
}
