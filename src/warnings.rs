//! Warnings on standard error: results that leave the model's validity and
//! scenes that look like a mistake. A warning never changes the exit code;
//! each is one line starting with `warning:`.

use crate::number::sig;
use softgrasp_model::fit::StiffnessFit;
use softgrasp_model::plausibility::{angle_warning, scene_warnings};
use softgrasp_model::{Grasp, Scene};

/// Energy drift of a release run above this fraction is warned about.
pub const ENERGY_DRIFT_LIMIT: f64 = 0.01;

/// The largest ω dt (ω = 2π / T the small-oscillation angular frequency
/// about θ = 0 from the model's stiffness K and the inertia I) without a
/// warning. A symplectic Euler step is stable for ω dt < 2; its period is
/// off by about (ω dt)² / 24, 1 % at ω dt = 0.5, which is where a step
/// stops resolving one oscillation (about 12 steps per period).
pub const OMEGA_DT_LIMIT: f64 = 0.5;

/// Prints each warning line on standard error.
pub fn emit(lines: &[String]) {
    for l in lines {
        eprintln!("{l}");
    }
}

/// The model's warnings for a fit whose stiffness looks implausible.
#[must_use]
pub fn fit(fit: &StiffnessFit) -> Vec<String> {
    fit.warnings()
        .iter()
        .map(|w| format!("warning: {}", w.line()))
        .collect()
}

/// A gravity direction `deg` \[deg\] (given as `field`) that looks typed
/// in radians (−1.5708 for −90 deg).
#[must_use]
pub fn gravity_direction(field: &str, deg: f64) -> Vec<String> {
    angle_warning(field, deg)
        .map(|w| format!("warning: {}", w.line()))
        .into_iter()
        .collect()
}

/// The model's plausibility warnings for a scene.
#[must_use]
pub fn scene(scene: &Scene) -> Vec<String> {
    scene_warnings(scene)
        .iter()
        .map(|w| format!("warning: {}", w.line()))
        .collect()
}

/// A grid of θ \[deg\] that reaches past the valid range, and the friction
/// cone |F_φ| ≤ μ F_r violated at any θ of the grid inside the range for a
/// contact that gives μ (the first θ where it is, per contact).
#[must_use]
pub fn sweep(grasp: &Grasp, thetas_deg: &[f64]) -> Vec<String> {
    let mut out = Vec::new();
    let range = grasp.valid_range();
    let (lo, hi) = (range.lo.theta.to_degrees(), range.hi.theta.to_degrees());
    let outside = thetas_deg
        .iter()
        .filter(|t| !(range.lo.theta < t.to_radians() && t.to_radians() < range.hi.theta))
        .count();
    if outside > 0 {
        out.push(format!(
            "warning: --theta-deg: {outside} of {} angles lie outside the valid range ({} .. {} deg); the model does not hold there (their rows are marked invalid or empty)",
            thetas_deg.len(),
            sig(lo, 6),
            sig(hi, 6)
        ));
    }
    for (i, c) in grasp.contacts().iter().enumerate() {
        let Some(mu) = c.setup().mu else { continue };
        let hit = thetas_deg.iter().find_map(|&t| {
            let th = t.to_radians();
            if !(range.lo.theta < th && th < range.hi.theta) {
                return None;
            }
            let s = c.state(th);
            let f_phi = s.f_phi?;
            (f_phi.abs() > mu * s.f_r).then_some((t, f_phi, s.f_r))
        });
        if let Some((t, f_phi, f_r)) = hit {
            out.push(format!(
                "warning: contacts[{i}].mu = {mu}: the friction cone (1) is violated at theta = {t} deg: |F_phi| = {} N > mu F_r = {} N (contact {} would slip)",
                sig(f_phi.abs(), 5),
                sig(mu * f_r, 5),
                i + 1
            ));
        }
    }
    out
}

/// A step `dt` \[s\] too coarse for the stiffness: ω dt above
/// [`OMEGA_DT_LIMIT`].
#[must_use]
pub fn time_step(scene: &Scene, dt: f64) -> Vec<String> {
    let Some(period) = scene.grasp().small_oscillation_period(scene.inertia) else {
        return Vec::new();
    };
    let omega = std::f64::consts::TAU / period;
    if omega * dt > OMEGA_DT_LIMIT {
        vec![format!(
            "warning: --dt = {dt}: omega dt = {} exceeds {OMEGA_DT_LIMIT} (omega = 2 pi / T = {} rad/s from K and I); the step does not resolve the oscillation, use --dt {} or finer",
            sig(omega * dt, 4),
            sig(omega, 5),
            sig(0.1 / omega, 2)
        )]
    } else {
        Vec::new()
    }
}

/// Every warning of a release run with step `dt` \[s\] that swung over
/// θ_min .. θ_max \[deg\] with the relative energy drift `drift`:
/// [`time_step`], then [`release`].
#[must_use]
pub fn release_run(
    scene: &Scene,
    dt: f64,
    theta_min_deg: f64,
    theta_max_deg: f64,
    drift: f64,
) -> Vec<String> {
    let mut out = time_step(scene, dt);
    out.extend(release(scene.grasp(), theta_min_deg, theta_max_deg, drift));
    out
}

/// A release that leaves the valid range, or whose energy drifts above
/// [`ENERGY_DRIFT_LIMIT`].
#[must_use]
pub fn release(grasp: &Grasp, theta_min_deg: f64, theta_max_deg: f64, drift: f64) -> Vec<String> {
    let mut out = Vec::new();
    let range = grasp.valid_range();
    let (lo, hi) = (range.lo.theta.to_degrees(), range.hi.theta.to_degrees());
    if theta_min_deg <= lo || theta_max_deg >= hi {
        out.push(format!(
            "warning: the release reached theta = {} .. {} deg, outside the valid range ({} .. {} deg); the model does not hold there",
            sig(theta_min_deg, 5),
            sig(theta_max_deg, 5),
            sig(lo, 6),
            sig(hi, 6)
        ));
    }
    if drift > ENERGY_DRIFT_LIMIT {
        out.push(format!(
            "warning: energy drift {} % exceeds {} %; lower --dt or --omega0",
            sig(drift * 100.0, 3),
            ENERGY_DRIFT_LIMIT * 100.0
        ));
    }
    out
}
