//! Checks that the torque Rapier applies to an object turned quasi-statically
//! between the soft fingers equals the closed-form M(θ) across each preset's
//! valid range, that the plugin reports the same torque, and that beyond a
//! range end (one contact lost) it equals the model's moment of the remaining
//! finger alone; and that at 60 Hz, where the step is stiff and its load
//! implicit, the torque that holds the object still is M(θ) all the same.

mod support;

use softgrasp::scene_world::{SceneOptions, SceneWorld, build_world};
use softgrasp::simulate::{SWEEP_INCREMENT_DEG, SweepPoint, quasi_static_sweep};
use softgrasp_model::{Grasp, Regime, Scene};
use support::{engine_is_f64, real, real_epsilon};

/// Step of the quasi-static measurement [s]. Each measurement holds the object
/// at rest and steps once, so dt only scales Δω and cancels in I Δω / dt.
const DT: f64 = 1e-4;

/// Points strictly inside the valid range, from 0.999 of the lower end to
/// 0.999 of the upper end.
const INSIDE_POINTS: usize = 41;
const INSIDE_FRACTION: f64 = 0.999;

/// Relative error of the quasi-static torque, max |torque_sim − M| / max |M|.
///
/// f32: the object's rotation is stored as a unit complex number of f32, so
/// θ itself is off by up to ε₃₂ ≈ 6e-8 rad; with |dM/dθ| ≤ ~6e4 N·mm/rad
/// (ex3 at θ = 0; ex1/ex2 ~3.5e4) against max|M| ≈ 1.5e3 N·mm that is
/// ≲ 2.5e-6. The finger centres, ~0.08 m from the origin, are rounded to
/// ε₃₂ · 0.08 m ≈ 5e-6 mm, which moves F_r = k_r π δ_r² by
/// 2 k_r π δ_r · 5e-6 ≈ 2.4e-5 N and M by ≲ 80 mm · 2.4e-5 N ≈ 2e-3 N·mm,
/// ≈ 1.3e-6 of max|M|. The contact coordinate s carries the same 5e-6 mm,
/// which the rolling law turns into φ errors of 5e-6 / r_a ≈ 6e-7 rad,
/// i.e. ≲ 4e-6 of F_φ and ≲ 1e-6 of max|M|. Sum ≈ 5e-6; 1e-4 leaves a
/// margin of 20 (measured: ~1.3e-6) and is ten times tighter than the
/// issue's 1e-3.
///
/// f64: rounding is 1e-16; what remains is the rolling law's midpoint rule
/// (φ -= Δs / r̄_a with r̄_a the mean of the step's end values), whose error
/// per sweep increment Δθ = 0.002° = 3.5e-5 rad is ~Δθ³ |d²(h/r_a)/dθ²| / 12
/// and accumulates over θ ≈ 0.04 rad to ~θ Δθ² · 500 / 12 ≈ 2e-9 rad of φ
/// (h/r_a'' ≈ 2 h r_a'² / r_a³ ≈ 2 · 50 · 50² / 8³ ≈ 500 for ex1). That is
/// 1e-8 of F_φ and ~1e-9 of max|M| (measured ~1.5e-9). 1e-7 leaves a margin
/// of ~50 and is a hundred times tighter than the 1e-5.
fn torque_tolerance() -> f64 {
    if engine_is_f64() { 1e-7 } else { 1e-4 }
}

/// The plugin's own torque report against I Δω / dt, relative to max|M|.
///
/// Both come from the same force: the report is the f64 torque rounded once
/// to `Real`; Rapier's velocity update multiplies it by dt and by the
/// inverse inertia (kept through its square root: ~5 roundings), and
/// I Δω / dt divides back with the f64 dt and inertia, which differ from the
/// engine's `Real` copies by ≤ ε each. So the two agree to ~8 ε of |M|
/// (ε = `Real::EPSILON`: 1e-6 in f32, 2e-15 in f64; measured 9e-8 and
/// 3e-16). The tolerance is 16 ε.
fn report_tolerance() -> f64 {
    16.0 * real_epsilon()
}

fn inside_thetas_deg(grasp: &Grasp) -> Vec<f64> {
    let r = grasp.valid_range();
    let (lo, hi) = (INSIDE_FRACTION * r.lo.theta, INSIDE_FRACTION * r.hi.theta);
    (0..INSIDE_POINTS)
        .map(|k| (lo + (hi - lo) * k as f64 / (INSIDE_POINTS - 1) as f64).to_degrees())
        .collect()
}

/// max |M| over the measured points [N·mm].
fn max_abs_moment(points: &[SweepPoint]) -> f64 {
    points
        .iter()
        .map(|p| p.m_model.expect("M is defined inside the range").abs())
        .fold(0.0, f64::max)
}

fn check_inside(name: &str) {
    let scene = Scene::preset(name).unwrap();
    let grasp = scene.grasp();
    let thetas = inside_thetas_deg(grasp);
    let points = quasi_static_sweep(&scene, &thetas, DT).unwrap();
    assert_eq!(points.len(), INSIDE_POINTS, "{name}: one point per θ");
    let scale = max_abs_moment(&points);
    assert!(scale > 1000.0, "{name}: max|M| = {scale} N·mm");
    let (mut worst, mut worst_report) = (0.0f64, 0.0f64);
    for p in &points {
        assert!(grasp.valid_range().contains(p.theta_deg.to_radians()));
        // Recomputed from the model here rather than trusting the sweep's copy.
        let m = grasp.moment(p.theta_deg.to_radians()).unwrap();
        assert_eq!(p.m_model, Some(m));
        worst = worst.max((p.torque_sim - m).abs() / scale);
        worst_report = worst_report.max((p.torque_reported - p.torque_sim).abs() / scale);
    }
    eprintln!(
        "{name}: quasi-static max error {worst:.3e}, report {worst_report:.3e} of max|M| = {scale:.1} N·mm"
    );
    assert!(
        worst <= torque_tolerance(),
        "{name}: max |torque_sim − M| / max|M| = {worst:e} > {:e}",
        torque_tolerance()
    );
    assert!(
        worst_report <= report_tolerance(),
        "{name}: max |reported − torque_sim| / max|M| = {worst_report:e} > {:e}",
        report_tolerance()
    );
}

#[test]
fn ex1_quasi_static_torque_equals_moment_across_valid_range() {
    check_inside("ex1");
}

#[test]
fn ex2_quasi_static_torque_equals_moment_across_valid_range() {
    check_inside("ex2");
}

#[test]
fn ex3_quasi_static_torque_equals_moment_across_valid_range() {
    check_inside("ex3");
}

/// Beyond each end of ex1's range (1 % past it) the contact named by the end
/// has separated: the model gives that finger no force, and M is the other
/// finger's moment alone. The sweep reaches the point along the path, so the
/// remaining contact's rolling state is the closed form's.
#[test]
fn beyond_range_end_lost_contact_gives_no_force() {
    for name in ["ex1", "ex3"] {
        let scene = Scene::preset(name).unwrap();
        let grasp = scene.grasp();
        let range = grasp.valid_range();
        let ends = [range.hi, range.lo];
        let thetas: Vec<f64> = ends.iter().map(|e| (1.01 * e.theta).to_degrees()).collect();
        let points = quasi_static_sweep(&scene, &thetas, DT).unwrap();
        assert_eq!(points.len(), 2);
        for (end, theta_deg) in ends.iter().zip(&thetas) {
            assert_eq!(end.bound, softgrasp_model::Bound::ContactLoss);
            let theta = theta_deg.to_radians();
            let state = grasp.state(theta);
            let lost = &state.contacts[end.contact];
            assert_eq!(lost.regime, Regime::Separated, "{name} at {theta_deg}°");
            assert_eq!((lost.f_r, lost.f_phi), (0.0, Some(0.0)));
            // The remaining finger's moment, (26) + (27) for it alone.
            let (k, kept) = state
                .contacts
                .iter()
                .enumerate()
                .find(|(k, _)| *k != end.contact)
                .unwrap();
            assert_eq!(kept.regime, Regime::Touching);
            let one_finger = kept.moment_r() - grasp.contacts()[k].setup().h * kept.f_phi.unwrap();
            let m = grasp.moment(theta).unwrap();
            assert!((m - one_finger).abs() <= 1e-12 * m.abs());
            let p = points.iter().find(|p| p.theta_deg == *theta_deg).unwrap();
            // Same budget as inside the range, relative to this |M|, which is
            // about max|M| inside (the remaining finger is near its deepest).
            let err = (p.torque_sim - m).abs() / m.abs();
            eprintln!("{name}: beyond {theta_deg:.4}°: M = {m:.3}, sim error {err:.3e}");
            assert!(err <= torque_tolerance(), "{name} at {theta_deg}°: {err:e}");
            assert!((p.torque_reported - p.torque_sim).abs() <= report_tolerance() * m.abs());
        }
    }
}

/// Sets the object at θ \[rad\] at rest, adds `torque` \[N·m\] of the
/// user's own and steps once; returns Δω \[rad/s\].
fn hold_and_step(sim: &mut SceneWorld, theta: f64, torque: f64) -> f64 {
    use rapier_softfinger::rapier::prelude::*;
    let b = &mut sim.world.bodies[sim.object];
    b.set_position(Pose::new(Vector::ZERO, real(theta)), true);
    b.set_angvel(0.0, true);
    b.reset_torques(true);
    b.add_torque(real(torque), true);
    sim.step();
    sim.omega()
}

/// At 60 Hz the step is stiff (ω dt ≈ 4), so its load is the implicit one,
/// not F dt / m; the object held still at θ still feels M(θ): the torque
/// that holds it, found through Rapier's step, is −M(θ) across ex1's range.
///
/// A step from rest gives Δω linear in the user's torque T (the implicit
/// solve's matrix does not depend on T): two worlds walked in lockstep, one
/// with T = 0 and one with T = T₁ at the measured θ, give the T* at which
/// Δω = 0, and the contacts push with −T*. Each world is held at every θ, so
/// the two keep the same contact state. The path to each θ is the sweep's
/// (0.002° increments, each one step), so the contacts' rolling is as at
/// 1e-4 s, and so is the tolerance ([`torque_tolerance`]); the two Δω, each
/// rounded once to `Real`, add ~1e-7 of the ratio (f32).
#[test]
fn ex1_holding_torque_at_sixty_hertz_equals_moment_across_valid_range() {
    let scene = Scene::preset("ex1").unwrap();
    let grasp = scene.grasp();
    let dt = 1.0 / 60.0;
    let thetas: Vec<f64> = inside_thetas_deg(grasp)
        .into_iter()
        .filter(|t| *t >= 0.0)
        .step_by(4)
        .collect();
    let build = || build_world(&scene, &SceneOptions::default().dt(dt)).unwrap();
    let (mut a, mut b) = (build(), build());
    hold_and_step(&mut a, 0.0, 0.0);
    hold_and_step(&mut b, 0.0, 0.0);
    assert!(
        a.soft.omega_max() * dt > 2.0,
        "stiff: ω = {}",
        a.soft.omega_max()
    );
    let scale = thetas
        .iter()
        .map(|t| grasp.moment(t.to_radians()).unwrap().abs())
        .fold(0.0, f64::max);
    let t1 = 1e-3 * scale;
    let (mut at, mut worst) = (0.0f64, 0.0f64);
    for &target in &thetas {
        let steps = ((target - at) / SWEEP_INCREMENT_DEG).ceil().max(1.0) as usize;
        for k in 1..steps {
            let th = (at + (target - at) * k as f64 / steps as f64).to_radians();
            hold_and_step(&mut a, th, 0.0);
            hold_and_step(&mut b, th, 0.0);
        }
        at = target;
        let th = target.to_radians();
        let (w0, w1) = (
            hold_and_step(&mut a, th, 0.0),
            hold_and_step(&mut b, th, t1),
        );
        let held_nmm = t1 * w0 / (w1 - w0) * 1000.0;
        let m = grasp.moment(th).unwrap();
        worst = worst.max((held_nmm - m).abs() / scale);
    }
    eprintln!("ex1 at 60 Hz: holding torque max error {worst:.3e} of max|M| = {scale:.1} N·mm");
    assert!(
        worst <= torque_tolerance(),
        "max |holding − M| / max|M| = {worst:e} > {:e}",
        torque_tolerance()
    );
}
