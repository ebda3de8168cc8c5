//! Checks that the paper's verdicts (Theorem 2 and the moment stability (5)
//! for soft fingers, Theorem 1 for hard fingers) agree with what a Rapier
//! simulation of the grasp does: restoring grasps oscillate and stay bounded,
//! grasps that fail (5) or (9) run away from θ = 0.

mod support;

use rapier_softfinger::rapier::math::Vector;
use rapier_softfinger::rapier::prelude::*;
use softgrasp::simulate::{ReleaseRun, release};
use softgrasp_model::hard::{self, HardContact};
use softgrasp_model::{Grasp, Scene, Vec2, stability};
use support::{real, real_epsilon, to_f64};

/// Step [s]: ω dt ≤ 0.026 for the soft presets, ≤ 3.6e-3 for the hard grasps
/// (the unstable soft grasp has its own, [`DT_UNSTABLE`]).
const DT: f64 = 1e-4;

/// Energy of a run, E_k = ½ I ω̄_k² + V(θ_k) [J], with ω̄_k the mean of the
/// angular velocities before and after step k (the velocity symplectic Euler
/// associates with θ_k) and V [N·mm] the model's potential. Returns the
/// largest |E_k − E_0| relative to the largest kinetic energy of the run.
///
/// For this splitting E oscillates by (ω dt)² / 4 of the energy and does not
/// drift (exactly so for θ'' = −ω² θ; ω → λ for a run-away): ≤ 2.3e-5 for
/// the unstable soft run (λ dt ≈ 0.01), ≤ 3.2e-6 for the hard ones
/// (λ dt ≤ 3.6e-3).
fn energy_error(
    samples: &[(f64, f64)],
    omega_after_last: f64,
    inertia_si: f64,
    v_nmm: impl Fn(f64) -> f64,
) -> f64 {
    let mut e0 = None;
    let (mut worst, mut ke_max) = (0.0f64, 0.0f64);
    for (k, &(theta, omega)) in samples.iter().enumerate() {
        let next = samples.get(k + 1).map_or(omega_after_last, |s| s.1);
        let w = 0.5 * (omega + next);
        let ke = 0.5 * inertia_si * w * w;
        let e = ke + 1e-3 * v_nmm(theta);
        let e0 = *e0.get_or_insert(e);
        worst = worst.max((e - e0).abs());
        ke_max = ke_max.max(ke);
    }
    worst / ke_max
}

// ---------------------------------------------------------------- soft fingers

/// Release speed [rad/s] for the restoring grasps: amplitude ≈ 0.5°, inside
/// the valid ranges (±2.35°, ±1.44°).
const OMEGA0: f64 = 2.0;
/// Periods simulated for the restoring grasps.
const PERIODS: f64 = 5.0;

fn soft_release(scene: &Scene) -> ReleaseRun {
    let period = scene
        .grasp()
        .small_oscillation_period(scene.inertia)
        .unwrap();
    release(scene, OMEGA0, PERIODS * period, DT).unwrap()
}

/// Bounded: every θ inside the valid range and within the model's amplitude
/// A (the leapfrog solution's amplitude exceeds A by (ω dt)² / 8 ≈ 8e-5 of
/// it, and the sampled peaks lie at most as much below that: 1e-3 covers
/// both, ten times over). Oscillating: θ changes sign twice per period.
fn assert_bounded_oscillation(name: &str, scene: &Scene, run: &ReleaseRun) {
    let grasp = scene.grasp();
    let predicted = grasp.release_prediction(scene.inertia, OMEGA0).unwrap();
    let amplitude = predicted.theta_max.max(-predicted.theta_min);
    let range = grasp.valid_range();
    let mut sign_changes = 0;
    for w in run.series.windows(2) {
        let (a, b) = (w[0].theta_deg.to_radians(), w[1].theta_deg.to_radians());
        assert!(range.contains(b), "{name}: θ = {b} left the range");
        assert!(
            b.abs() <= (1.0 + 1e-3) * amplitude,
            "{name}: |θ| = {b} > {amplitude}"
        );
        if a * b < 0.0 {
            sign_changes += 1;
        }
    }
    let expected = (2.0 * PERIODS) as usize;
    assert!(
        (expected - 1..=expected).contains(&sign_changes),
        "{name}: {sign_changes} sign changes in {PERIODS} periods"
    );
    // Both ways out to about the model's amplitude, not a creep in one direction.
    assert!(run.theta_max_deg.to_radians() >= (1.0 - 1e-3) * predicted.theta_max);
    assert!(run.theta_min_deg.to_radians() <= (1.0 - 1e-3) * predicted.theta_min);
}

#[test]
fn theorem2_grasps_ex1_ex2_are_moment_stable_and_oscillate_bounded() {
    for name in ["ex1", "ex2"] {
        let scene = Scene::preset(name).unwrap();
        let report = stability::report(scene.grasp(), scene.mass);
        assert!(report.theorem2_applies, "{name}: (51) holds on the range");
        assert!(report.moment_stability.holds(), "{name}: (5) holds");
        let run = soft_release(&scene);
        assert_bounded_oscillation(name, &scene, &run);
    }
}

#[test]
fn ex3_fails_theorem2_yet_is_moment_stable_and_oscillates_bounded() {
    let scene = Scene::preset("ex3").unwrap();
    let report = stability::report(scene.grasp(), scene.mass);
    assert!(!report.theorem2_applies, "ex3: (51) fails somewhere");
    assert!(report.theorem2_condition.iter().any(|v| !v.holds()));
    assert!(report.moment_stability.holds(), "ex3: (5) holds");
    let run = soft_release(&scene);
    assert_bounded_oscillation("ex3", &scene, &run);
}

/// Example 3's geometry with k_φ two thousand times larger. M_φ, which
/// destabilises ex3 (M_φ θ > 0, with about 1/650 of M_r's slope at θ = 0),
/// then outweighs M_r everywhere on the range: at ×1000 (5) already fails at
/// θ = 0, but M turns restoring again beyond ±1.15°, where the shear of the
/// contact being lost (which (14) does not fade out with δ_r) no longer
/// dominates. Shear forces of ~6600 N against F_r ≈ 5 N are no physical
/// fingertip; the point is a grasp that fails (5). The symmetric preload
/// keeps M(0) = 0.
fn unstable_soft_scene() -> Scene {
    let mut spec = Scene::preset("ex3").unwrap().spec;
    let finger = spec.finger.as_mut().unwrap();
    finger.k_phi *= 2000.0;
    Scene::from_spec(spec).unwrap()
}

/// Step of the unstable soft run [s]: its growth rate λ ≈ 386 /s would make
/// λ dt ≈ 0.04 at 1e-4 s; at 2.5e-5 s λ dt ≈ 0.01 and the leapfrog energy
/// error (λ dt)² / 4 is 2.3e-5.
const DT_UNSTABLE: f64 = 2.5e-5;

#[test]
fn soft_grasp_failing_moment_stability_runs_away_from_zero() {
    let scene = unstable_soft_scene();
    let grasp = scene.grasp();
    let report = stability::report(grasp, scene.mass);
    assert!(!report.moment_stability.holds(), "(5) must fail");
    assert!(!report.theorem2_applies);
    // M(0) = 0 up to rounding of its terms (~1.3e5 N·mm of shear moments).
    let terms: f64 = grasp
        .contacts()
        .iter()
        .zip(&grasp.state(0.0).contacts)
        .map(|(c, st)| st.moment_r().abs() + (c.setup().h * st.f_phi.unwrap()).abs())
        .sum();
    assert!(
        report.m_at_zero.abs() <= stability::BALANCE_TOLERANCE * terms,
        "M(0) = {}",
        report.m_at_zero
    );
    let k = grasp.stiffness().unwrap();
    assert!(k < 0.0, "K = {k}");
    // Not just near 0: M θ > 0 on the whole sampled range, so the model's
    // motion from θ = 0 accelerates away until the range ends.
    let range = grasp.valid_range();
    for t in stability::interior_samples(&range, stability::SAMPLES) {
        if t != 0.0 {
            assert!(grasp.moment(t).unwrap() * t > 0.0, "θ = {t}");
        }
    }

    // From ω₀ = 0.05 rad/s the linearised motion θ = (ω₀/λ) sinh λt reaches
    // the range end (0.0251 rad) after asinh(0.0251 λ / ω₀) / λ ≈ 15 ms;
    // three times that is ample (M θ > 0 throughout, so it only gets there
    // sooner or later, never not).
    let omega0 = 0.05;
    let lambda = (1e3 * -k / scene.inertia).sqrt();
    let t_exit = (range.hi.theta * lambda / omega0).asinh() / lambda;
    let run = release(&scene, omega0, 3.0 * t_exit, DT_UNSTABLE).unwrap();
    assert_eq!(run.predicted_period_s, None, "no oscillation predicted");
    let exit = run
        .series
        .iter()
        .position(|s| !range.contains(s.theta_deg.to_radians()))
        .expect("θ leaves the valid range");
    let before = &run.series[..exit];
    // Monotone away from 0, and faster and faster (ω at the exit is more than
    // ten times ω₀; the linear estimate gives ~190 ω₀).
    for w in before.windows(2) {
        assert!(
            w[1].theta_deg > w[0].theta_deg,
            "θ turned back at t = {}",
            w[1].t
        );
    }
    assert!(run.series[exit].omega > 10.0 * omega0);
    let t_sim = run.series[exit].t;
    eprintln!(
        "unstable soft: left the range at {t_sim:.4} s with ω = {:.3} rad/s (linear estimate {t_exit:.4} s)",
        run.series[exit].omega
    );
    // It is the model's M that drives it: the energy with the model's V stays
    // constant to (λ dt)² / 4 ≈ 2.3e-5 of the kinetic energy reached (f32:
    // δV = M u₃₂ against ½ I ω² ≈ −V adds ~2 u₃₂ / θ ≈ 5e-6 at the end).
    // 1e-3 leaves a margin of ~30.
    let samples: Vec<(f64, f64)> = before
        .iter()
        .map(|s| (s.theta_deg.to_radians(), s.omega))
        .collect();
    let err = energy_error(
        &samples,
        run.series[exit].omega,
        scene.inertia * 1e-6,
        |t| grasp.potential(t).unwrap(),
    );
    eprintln!("unstable soft: energy error {err:.3e}");
    assert!(err < 1e-3, "energy error {err:e}");
}

// ---------------------------------------------------------------- hard fingers

/// The hard-finger grasp of (6) in Rapier: an object turning about its fixed
/// COM, with each contact force f_i held invariant in the world and applied
/// every step at the material point R(θ) p_i.
struct HardGrasp {
    world: PhysicsWorld,
    body: RigidBodyHandle,
    contacts: Vec<HardContact>,
    /// I [kg·m²].
    inertia_si: f64,
}

impl HardGrasp {
    /// `inertia` [kg·mm²], `mass` [kg].
    fn new(contacts: Vec<HardContact>, mass: f64, inertia: f64, dt: f64) -> Self {
        let mut world = PhysicsWorld::new();
        world.gravity = Vector::ZERO;
        world.integration_parameters.dt = real(dt);
        // One substep: Rapier's step is then symplectic Euler (kick with the
        // torque of the step-start pose, then drift). With its default four
        // substeps a force held over the step advances θ by
        // ω dt + (n + 1)/(2n) θ'' dt², which pumps energy.
        world.integration_parameters.num_solver_iterations = 1;
        let inertia_si = inertia * 1e-6;
        let body = world.bodies.insert(
            RigidBodyBuilder::dynamic()
                .additional_mass_properties(MassProperties::new(
                    Vector::ZERO,
                    real(mass),
                    real(inertia_si),
                ))
                .locked_axes(LockedAxes::TRANSLATION_LOCKED)
                .can_sleep(false),
        );
        Self {
            world,
            body,
            contacts,
            inertia_si,
        }
    }

    fn theta(&self) -> f64 {
        to_f64(self.world.bodies[self.body].rotation().angle())
    }

    fn omega(&self) -> f64 {
        to_f64(self.world.bodies[self.body].angvel())
    }

    fn set_omega(&mut self, omega: f64) {
        self.world.bodies[self.body].set_angvel(real(omega), true);
    }

    /// One step: the invariant forces (N) at the turned points (mm → m).
    fn step(&mut self) {
        let theta = self.theta();
        let b = &mut self.world.bodies[self.body];
        b.reset_forces(false);
        b.reset_torques(false);
        for c in &self.contacts {
            let p = c.point.rotated(theta) * 1e-3;
            b.add_force_at_point(
                Vector::new(real(c.force.x), real(c.force.y)),
                Vector::new(real(p.x), real(p.y)),
                true,
            );
        }
        self.world.step();
    }
}

/// A hard run's samples: (θ_k, ω_k) at each step start, the torque applied
/// over each step I Δω / dt [N·mm], and ω after the last step.
struct HardRun {
    samples: Vec<(f64, f64)>,
    torques: Vec<f64>,
    omega_end: f64,
}

fn run_hard(grasp: &mut HardGrasp, omega0: f64, steps: usize, stop_at: f64) -> HardRun {
    grasp.set_omega(omega0);
    let mut samples = Vec::with_capacity(steps);
    let mut torques = Vec::with_capacity(steps);
    for _ in 0..steps {
        let (theta, omega) = (grasp.theta(), grasp.omega());
        if theta.abs() >= stop_at {
            break;
        }
        grasp.step();
        samples.push((theta, omega));
        torques.push(grasp.inertia_si * (grasp.omega() - omega) / DT * 1e3);
    }
    HardRun {
        samples,
        torques,
        omega_end: grasp.omega(),
    }
}

/// The torque Rapier applied equals M_h(θ_k) of (6) at every step, relative
/// to the run's max|M_h|. I Δω / dt differences two `Real` values of ω:
/// each is rounded to an ulp, ε ω (ε = `Real::EPSILON`), while
/// Δω = M_h dt / I reaches only ~ω · rate · dt at the run's largest torque
/// (rate = ω for an oscillation, λ for a run-away: ω ≈ λ θ, M_h / I ≈ λ² θ).
/// So the noise is ~2 ε / (rate · dt) of max|M_h|: 1.4e-4 for ex2's
/// λ dt = 1.65e-3 in f32, 3e-13 in f64; the force, point and θ add a few ε.
/// Tolerance 8 ε / (rate · dt) + 8 ε.
fn assert_torque_is_hard_moment(name: &str, contacts: &[HardContact], run: &HardRun, rate: f64) {
    let eps = real_epsilon();
    let tol = 8.0 * eps / (rate * DT) + 8.0 * eps;
    let max_m = run
        .samples
        .iter()
        .map(|s| hard::moment(contacts, s.0).abs())
        .fold(0.0, f64::max);
    let worst = run
        .samples
        .iter()
        .zip(&run.torques)
        .map(|(s, t)| (t - hard::moment(contacts, s.0)).abs())
        .fold(0.0, f64::max)
        / max_m;
    eprintln!("{name}: hard torque error {worst:.3e} of max|M_h| {max_m:.3} (tolerance {tol:.1e})");
    assert!(worst <= tol, "{name}: torque error {worst:e} > {tol:e}");
}

/// V_h(θ) = −∫₀^θ M_h = Σ pᵀf (1 − cos θ) − (Σ p × f) sin θ [N·mm], from (8).
fn hard_potential(contacts: &[HardContact], theta: f64) -> f64 {
    let s = hard::sum_p_dot_f(contacts);
    let c = hard::equilibrium_residual(contacts, 0.0).moment;
    s * (1.0 - theta.cos()) - c * theta.sin()
}

#[test]
fn hard_finger_grasps_of_the_examples_fail_theorem1_and_run_away() {
    for name in ["ex1", "ex2", "ex3"] {
        let scene = Scene::preset(name).unwrap();
        let grasp: &Grasp = scene.grasp();
        let contacts = grasp.hard_contacts();
        let report = stability::report(grasp, scene.mass);
        let s = report.theorem1.evidence().sum_p_dot_f;
        assert!(!report.theorem1.holds() && s < 0.0, "{name}: Σ pᵀf = {s}");
        // (3) holds for the preload, so M_h = −Σ pᵀf sin θ, (8).
        let c = hard::equilibrium_residual(&contacts, 0.0).moment;
        assert!(c.abs() <= 1e-12 * s.abs(), "{name}: Σ p × f = {c}");

        // Growth rate λ = √(−Σ pᵀf / I) (1e3 for N·mm / kg·mm²): 36 /s (ex1),
        // 16.5 /s (ex2), 26 /s (ex3). From ω₀ = 0.01 rad/s, θ ≈ (ω₀/λ) sinh λt
        // reaches 0.1 rad after asinh(0.1 λ / ω₀) / λ ≤ 0.36 s.
        let lambda = (1e3 * -s / scene.inertia).sqrt();
        let (omega0, stop_at) = (0.01, 0.1);
        let t_reach = (stop_at * lambda / omega0).asinh() / lambda;
        let steps = (1.5 * t_reach / DT) as usize;
        let mut hg = HardGrasp::new(contacts.clone(), scene.mass, scene.inertia, DT);
        let run = run_hard(&mut hg, omega0, steps, stop_at);
        assert!(
            hg.theta() >= stop_at,
            "{name}: θ = {} after {steps} steps",
            hg.theta()
        );
        // Monotone away from 0.
        for w in run.samples.windows(2) {
            assert!(w[1].0 > w[0].0, "{name}: turned back");
        }
        // At the linear estimate's pace: sin θ ≈ θ to 0.2 % at 0.1 rad, and
        // the steps' growth factor e^{Λ dt} has Λ = λ (1 − (λ dt)²/24), so the
        // reach time matches to ~1 %.
        let t_sim = run.samples.len() as f64 * DT;
        assert!(
            (t_sim / t_reach - 1.0).abs() < 0.01,
            "{name}: reached {stop_at} rad at {t_sim} s, linear estimate {t_reach} s"
        );
        assert_torque_is_hard_moment(name, &contacts, &run, lambda);
        let err = energy_error(&run.samples, run.omega_end, hg.inertia_si, |t| {
            hard_potential(&contacts, t)
        });
        // (λ dt)² / 4 ≤ 3.2e-6 (ex1), f32 rounding of θ ~2 u₃₂ / θ ≈ 1e-6 at
        // the end: 1e-4 leaves a margin of ~25.
        eprintln!("{name}: hard run-away energy error {err:.3e}");
        assert!(err < 1e-4, "{name}: energy error {err:e}");
    }
}

/// Hand-made hard contacts on example 1's object, at its contact points
/// (±50, 50) mm, pressing in with F = 5 N and lifted by 2F: pᵀf = 50 · (2F −
/// F) = 250 N·mm each (10) (a friction coefficient of at least 2 would be
/// needed, which Theorem 1 does not ask about), and the moments
/// ±(50 · 2F + 50 F) cancel, (3).
fn restoring_hard_contacts() -> Vec<HardContact> {
    let f = 5.0;
    [1.0, -1.0]
        .into_iter()
        .map(|side: f64| HardContact {
            point: Vec2::new(50.0 * side, 50.0),
            force: Vec2::new(-f * side, 2.0 * f),
            normal: Vec2::new(side, 0.0),
            mu: None,
        })
        .collect()
}

#[test]
fn hard_finger_grasp_satisfying_theorem1_oscillates_with_its_period() {
    let scene = Scene::preset("ex1").unwrap();
    let contacts = restoring_hard_contacts();
    let t1 = hard::theorem1(&contacts);
    let s = t1.evidence().sum_p_dot_f;
    assert!(t1.holds() && s > 0.0);
    assert!(hard::condition10(&contacts).holds());
    assert_eq!(hard::equilibrium_residual(&contacts, 0.0).moment, 0.0);

    // T = 2π √(I / Σ pᵀf) with I/Σpᵀf in kg·mm²/(N·mm) = 1e-3 s²: ≈ 0.22 s.
    let period = std::f64::consts::TAU * (1e-3 * scene.inertia / s).sqrt();
    let omega = std::f64::consts::TAU / period;
    // Amplitude A = ω₀ / ω ≈ 3.5e-3 rad: the pendulum's period grows by
    // A² / 16 ≈ 8e-7, negligible.
    let omega0 = 0.1;
    let periods = 4.0;
    let steps = (periods * period / DT).round() as usize;
    let mut hg = HardGrasp::new(contacts.clone(), scene.mass, scene.inertia, DT);
    let run = run_hard(&mut hg, omega0, steps, f64::INFINITY);
    assert_torque_is_hard_moment("restoring", &contacts, &run, omega);

    // Upward crossings of θ = 0, interpolated linearly inside the step
    // (θ'' = 0 at the crossing, so the interpolation error is third order).
    let mut crossings = vec![0.0];
    for (k, w) in run.samples.windows(2).enumerate() {
        let (a, b) = (w[0].0, w[1].0);
        if a < 0.0 && b >= 0.0 {
            crossings.push((k as f64 + a.abs() / (b - a)) * DT);
        }
    }
    assert_eq!(
        crossings.len() as f64,
        periods,
        "upward crossings (the last falls at the end)"
    );
    let measured = (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
    let err = measured / period - 1.0;
    // Symplectic Euler: period error −(ω dt)² / 24 ≈ −3.4e-7 for ω dt = 2.9e-3;
    // with the pendulum's +A²/16 ≈ +7.6e-7 that is +4.2e-7 (measured so in
    // f64). In f32 the crossing times carry θ's rounding, u₃₂ |θ| against a
    // slope ω A, i.e. ≲ 1e-6 of a period's worth after averaging (measured
    // +2.4e-6 total). 2e-5 leaves a margin of ~8.
    eprintln!(
        "restoring hard grasp: period {measured:.6} s vs 2π√(I/Σpᵀf) = {period:.6} s ({err:+.2e}), ω dt = {:.1e}",
        omega * DT
    );
    assert!(err.abs() < 2e-5, "period error {err:e}");
    // Bounded at the amplitude ω₀/ω.
    let amplitude = omega0 / omega;
    let peak = run.samples.iter().map(|s| s.0.abs()).fold(0.0, f64::max);
    assert!(
        (peak / amplitude - 1.0).abs() < 1e-3,
        "peak {peak} vs {amplitude}"
    );
}
