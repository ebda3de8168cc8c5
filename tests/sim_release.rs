//! Checks releases of the three presets in Rapier (object at θ = 0 given an
//! angular velocity, translation locked): over 20 periods the torque Rapier
//! applies follows M(θ(t)) of the closed form, the period is the model's, and
//! the energy does not drift.

mod support;

use softgrasp::simulate::{ReleaseRun, release};
use softgrasp_model::Scene;
use support::{engine_is_f64, unit_roundoff};

/// Step [s]: ω dt ≈ 234 rad/s · 1e-4 s ≈ 0.025 for ex1 (ex3: 255 rad/s).
const DT: f64 = 1e-4;
/// Release speed [rad/s]: amplitude ω₀ / ω ≈ 2 / 234 rad ≈ 0.49°, a fifth of
/// the ±2.35° (ex1, ex2) and a third of the ±1.44° (ex3) valid ranges.
const OMEGA0: f64 = 2.0;
/// Periods simulated.
const PERIODS: f64 = 20.0;

/// The bounds: period within 0.5 % of the model's, energy drift
/// under 1 %.
const PERIOD_TOLERANCE: f64 = 5e-3;
const ENERGY_TOLERANCE: f64 = 1e-2;

/// What the step does to the period. One substep makes Rapier's step
/// symplectic Euler (kick with the step-start torque, then drift), which runs
/// θ'' = −ω² θ at Ω with 2 sin(Ω dt / 2) = ω dt: period error −(ω dt)² / 24,
/// ≈ −2.3e-5 (ex1) to −2.7e-5 (ex3). The zero crossings are interpolated
/// linearly inside a step where θ'' = M(0) / I = 0, so their error is third
/// order, ~(ω dt)² dt / 6 ≈ 1e-8 s per crossing, 2e-8 of the 20-period span;
/// θ's rounding (ε₃₂ rad against a slope ω A ≈ 2 rad/s) moves a crossing by
/// 3e-8 s. M is not linear: −dM/dθ grows by 1.1 % (ex1, ex2) and 0.2 %
/// (ex3) from θ = 0 to the 0.49° peak, so the step's shift, which scales with
/// the stiffness seen along the swing, differs from −(ω dt)² / 24 at the
/// linear ω by up to ~1 % of it, ≲ 3e-7. So the period error is
/// −(ω dt)² / 24 to within ~4e-7 (measured ≤ 3.8e-7 off, ex1 f32); 2e-6
/// leaves a margin of 5.
const PERIOD_SHIFT_TOLERANCE: f64 = 2e-6;

/// What the step does to the energy. E_k = ½ I ω̄_k² + V(θ_k), with ω̄_k the
/// mean of ω before and after step k, is the central-difference energy of a
/// leapfrog trajectory: for ω² θ the sampled solution is A cos(Ω t) with
/// cos(Ω dt) = 1 − (ω dt)²/2, and ω̄ = −A sin(Ω t) sin(Ω dt)/dt, so E
/// oscillates with relative amplitude 1 − sin²(Ω dt)/(ω dt)² = (ω dt)² / 4
/// (1.4e-4 for ex1, 1.6e-4 for ex3) and does not grow. f32 adds the rounding
/// of θ: δV = M δθ with δθ ≈ u₃₂ against E = ½ K A², i.e. 2 u₃₂ / A ≈ 1.4e-5
/// at A ≈ 0.0085 rad. Allowed: 1.05 (ω dt)² / 4 (5 % for M's
/// nonlinearity; measured within 0.3 % in f64) plus 4 u / A.
fn energy_bound(omega_dt: f64, amplitude: f64) -> f64 {
    1.05 * omega_dt * omega_dt / 4.0 + 4.0 * unit_roundoff() / amplitude
}

/// max |torque_sim − M(θ)| / max|M| over the run.
///
/// Each step's torque is evaluated at the step-start pose θ_k (one substep,
/// α = 0), so it is M(θ_k) up to the rolling law and rounding. The rolling
/// law's midpoint rule with Δθ = ω dt ≤ 2e-4 rad per step errs on φ by
/// ~θ Δθ² · 500 / 12 ≈ 1.4e-8 rad over a 0.0085 rad swing (see
/// sim_quasi_static.rs for the factor 500), ~1e-7 of F_φ and of max|M|
/// (~300 N·mm here), and retraces itself on the way back instead of building
/// up. In f32, θ's rounding u₃₂ against |dM/dθ| ≈ 3.3e4–6.1e4 N·mm/rad gives
/// ≲ 4e-3 N·mm (1.3e-5 of max|M|), and I Δω / dt of an f32 ω ≈ 2 rad/s
/// carries I u₃₂ ω / dt ≈ 7e-4 N·mm (2.5e-6). Tolerance: 1e-4 in f32 (budget
/// ~1.6e-5, measured ~6e-6); 1e-6 in f64 (budget ~1e-7, measured ~2e-8).
fn torque_tolerance() -> f64 {
    if engine_is_f64() { 1e-6 } else { 1e-4 }
}

fn run(name: &str) -> (Scene, ReleaseRun) {
    let scene = Scene::preset(name).unwrap();
    let period = scene
        .grasp()
        .small_oscillation_period(scene.inertia)
        .expect("restoring at θ = 0");
    let started = std::time::Instant::now();
    let out = release(&scene, OMEGA0, PERIODS * period, DT).unwrap();
    eprintln!("{name}: {} steps in {:?}", out.steps, started.elapsed());
    (scene, out)
}

fn check(name: &str) {
    let (scene, out) = run(name);
    let grasp = scene.grasp();
    let predicted = grasp
        .release_prediction(scene.inertia, OMEGA0)
        .expect("the model predicts an oscillation");
    assert!(
        !predicted.leaves_range,
        "{name}: amplitude inside the range"
    );
    assert_eq!(out.predicted_period_s, Some(predicted.period_s));
    // The run stays inside the range, at the model's amplitude.
    let range = grasp.valid_range();
    assert!(range.contains(out.theta_min_deg.to_radians()));
    assert!(range.contains(out.theta_max_deg.to_radians()));
    for (sim, model) in [
        (out.theta_max_deg.to_radians(), predicted.theta_max),
        (out.theta_min_deg.to_radians(), predicted.theta_min),
    ] {
        // The leapfrog solution from θ₀ = 0, ω₀ is B sin(Ω t) with
        // B sin(Ω dt) = ω₀ dt, i.e. B = A (1 + (ω dt)² / 8) ≈ A (1 + 8e-5),
        // and the steps sample its peak within Ω dt / 2 of phase, lower by
        // ≤ (ω dt)² / 8: together ≤ 1e-4 of A (f32 rounding of θ adds 1e-5).
        // 1e-3 leaves a margin of ~10.
        assert!(
            (sim - model).abs() <= 1e-3 * model.abs(),
            "{name}: amplitude {sim} vs {model}"
        );
    }

    // Torque trace: recomputed from the model at each sample's θ.
    let (mut max_err, mut max_m) = (0.0f64, 0.0f64);
    for s in &out.series {
        let m = grasp
            .moment(s.theta_deg.to_radians())
            .expect("defined on the range");
        max_err = max_err.max((s.torque_sim - m).abs());
        max_m = max_m.max(m.abs());
    }
    let rel = max_err / max_m;
    assert!(max_m > 100.0, "{name}: max|M| = {max_m}");
    assert!(
        rel <= torque_tolerance(),
        "{name}: max |torque_sim − M| / max|M| = {rel:e} > {:e}",
        torque_tolerance()
    );

    let period = out.period_s.expect("crossings");
    let period_err = period / predicted.period_s - 1.0;
    // ω of the linearised motion, √(K / I) (10³ for N·mm / kg·mm²).
    let omega_dt = (1e3 * grasp.stiffness().unwrap() / scene.inertia).sqrt() * DT;
    let shift = -omega_dt * omega_dt / 24.0;
    let amplitude = predicted.theta_max.max(-predicted.theta_min);
    eprintln!(
        "{name}: torque error {rel:.3e} of max|M| {max_m:.1}, period {period:.7} s vs {:.7} ({period_err:+.3e}, step shift {shift:+.3e}), energy drift {:.3e} (bound {:.3e})",
        predicted.period_s,
        out.energy_drift_rel,
        energy_bound(omega_dt, amplitude)
    );
    assert!(
        period_err.abs() <= PERIOD_TOLERANCE,
        "{name}: period error {period_err:e}"
    );
    assert!(
        (period_err - shift).abs() <= PERIOD_SHIFT_TOLERANCE,
        "{name}: period error {period_err:e}, step shift −(ω dt)²/24 = {shift:e}"
    );
    assert!(
        out.energy_drift_rel < ENERGY_TOLERANCE,
        "{name}: energy drift {:e}",
        out.energy_drift_rel
    );
    assert!(
        out.energy_drift_rel <= energy_bound(omega_dt, amplitude),
        "{name}: energy drift {:e} > (ω dt)²/4 bound {:e}",
        out.energy_drift_rel,
        energy_bound(omega_dt, amplitude)
    );
    // The drift bound is only meaningful if the run spans the periods.
    let span = out.series.last().unwrap().t;
    assert!(span >= (PERIODS - 0.01) * predicted.period_s - DT);
}

#[test]
fn ex1_release_follows_moment_period_and_energy() {
    check("ex1");
}

#[test]
fn ex2_release_follows_moment_period_and_energy() {
    check("ex2");
}

#[test]
fn ex3_release_follows_moment_period_and_energy() {
    check("ex3");
}
