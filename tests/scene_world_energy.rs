//! A released sticking grasp of the paper, in the world the scene builder makes (fixed
//! fingers, no damping, translation locked), keeps its energy within the symplectic-Euler bound
//! over 10^5 steps.

use rapier_softfinger::rapier::prelude::*;
use softgrasp::scene_world::{SceneOptions, build_world};
use softgrasp_model::{Grasp, Scene};
use std::f64::consts::PI;

#[allow(clippy::useless_conversion)]
fn wide(x: Real) -> f64 {
    x.into()
}

#[allow(clippy::unnecessary_cast)]
fn real(x: f64) -> Real {
    x as Real
}

/// Unit roundoff of the engine's `Real`.
fn unit_roundoff() -> f64 {
    wide(Real::EPSILON) / 2.0
}

/// The model's potential V(θ) \[N·mm\] from a table of `Grasp::potential` and −M at nodes
/// `h` apart, interpolated by cubic Hermite: the error is at most h⁴/384 · max|V''''|, and
/// `new` measures it against `Grasp::potential` between the nodes.
struct PotentialTable {
    start: f64,
    h: f64,
    values: Vec<(f64, f64)>,
}

impl PotentialTable {
    fn new(grasp: &Grasp, half_width: f64, h: f64) -> Self {
        let n = (2.0 * half_width / h).ceil() as usize + 1;
        let start = -half_width;
        let values = (0..n)
            .map(|j| {
                let t = start + j as f64 * h;
                (grasp.potential(t).unwrap(), -grasp.moment(t).unwrap())
            })
            .collect();
        let table = Self { start, h, values };
        // Between the nodes the table is the model's potential to far below what the energy
        // checks resolve (1e-9 of the ~1 N·mm energy).
        for j in [1, n / 3, n / 2, n - 2] {
            let t = start + (j as f64 + 0.37) * h;
            let err = (table.at(t) - grasp.potential(t).unwrap()).abs();
            assert!(err < 1e-12, "table error {err} N·mm at {t}");
        }
        table
    }

    fn at(&self, theta: f64) -> f64 {
        let x = (theta - self.start) / self.h;
        let j = (x.floor() as usize).min(self.values.len() - 2);
        let s = x - j as f64;
        let ((v0, d0), (v1, d1)) = (self.values[j], self.values[j + 1]);
        let h = self.h;
        let (s2, s3) = (s * s, s * s * s);
        v0 * (2.0 * s3 - 3.0 * s2 + 1.0)
            + d0 * h * (s3 - 2.0 * s2 + s)
            + v1 * (3.0 * s2 - 2.0 * s3)
            + d1 * h * (s3 - s2)
    }
}

/// Steps of the released-grasp run: 10^5 (10 s, 370 periods; ~4 s in a debug build).
const RELEASE_STEPS: usize = 100_000;

#[test]
fn a_released_sticking_grasp_keeps_its_energy_within_the_symplectic_bound() {
    // Example 1 of the paper as `softgrasp simulate` builds it: fixed fingers, stick, no
    // damping, translation locked, one substep, dt = 1e-4 s.
    let scene = Scene::preset("ex1").unwrap();
    let options = SceneOptions::default();
    let mut sim = build_world(&scene, &options).unwrap();
    let grasp = scene.grasp();
    let omega0 = 2.0;
    sim.world.bodies[sim.object].set_angvel(real(omega0), true);
    let inertia = sim.inertia;
    // Linear frequency ω = √(K / I), K = −M'(0) [N·mm/rad → N·m/rad]: 234 rad/s, so ω dt =
    // 0.0234; amplitude A = ω0 / ω = 0.0086 rad (0.49°), a fifth of the valid range.
    let omega = (grasp.stiffness().unwrap() * 1e-3 / inertia).sqrt();
    let omega_dt = omega * options.dt;
    let amplitude = omega0 / omega;
    let table = PotentialTable::new(grasp, 1.3 * amplitude, 1e-5);
    // The bound. One substep and α = 0 make each step a kick with the torque of θ_k followed by
    // a drift: symplectic Euler. For θ'' = −ω² θ its samples are A cos(Ω t) with cos(Ω dt) =
    // 1 − (ω dt)²/2, and with ω̄_k the mean of ω before and after step k, E_k = ½ I ω̄_k² +
    // V(θ_k) oscillates with relative amplitude 1 − sin²(Ω dt)/(ω dt)² = (ω dt)²/4 (1.4e-4)
    // and has no secular term. M is not linear (−M' grows by ~1 % over the swing): 5 % on top.
    // Rounding: θ is read from the engine's rotation, off by ~u rad, which moves V by M δθ,
    // 2u/A of E (1.4e-5 in f32). And Rapier's own pose update drifts in f32: measured
    // 2.0e-9 of E per step (0.034 u), the same 2.0e-4 over 10^5 steps whether the torque is the
    // plugin's or the model's M(θ) applied directly with `add_torque`, and 7e-6 when θ is
    // integrated in f64 from Rapier's ω instead of read from its rotation; in f64 the drift is
    // 1.4e-9 over the run. Allowed for it: n u / 10 (6e-4 over 10^5 steps in f32, 1e-12 in f64).
    let n = RELEASE_STEPS;
    let u = unit_roundoff();
    let drift_allowed = n as f64 * u / 10.0;
    let bound = 1.05 * omega_dt * omega_dt / 4.0 + 4.0 * u / amplitude + drift_allowed;
    let mut theta = sim.theta();
    let mut w = sim.omega();
    let mut e0 = None;
    let mut worst = 0.0f64;
    let period = (2.0 * PI / omega / options.dt).round() as usize;
    let (mut first_period, mut last_period) = (0.0, 0.0);
    for k in 0..n {
        sim.step();
        let (theta1, w1) = (sim.theta(), sim.omega());
        let wbar = 0.5 * (w + w1);
        let e = 0.5 * inertia * wbar * wbar + 1e-3 * table.at(theta);
        let e0 = *e0.get_or_insert(e);
        worst = worst.max(((e - e0) / e0).abs());
        if k < period {
            first_period += e / period as f64;
        } else if k >= n - period {
            last_period += e / period as f64;
        }
        assert!(theta.abs() < 1.2 * amplitude, "step {k}: theta {theta}");
        assert_eq!(sim.soft.reports().len(), 2, "step {k}");
        (theta, w) = (theta1, w1);
    }
    // Averaged over a period the oscillation cancels: what is left is drift.
    let drift = ((last_period - first_period) / e0.unwrap()).abs();
    eprintln!(
        "{n} steps: max |E - E0| / E0 = {worst:.3e} (bound {bound:.3e}, (omega dt)^2/4 = {:.3e}); \
         drift of the period mean {drift:.3e}",
        omega_dt * omega_dt / 4.0
    );
    assert!(
        worst < bound,
        "energy moved by {worst:e} of E0, bound {bound:e}"
    );
    // The oscillation cancels in the period means (to ~1e-9 in f64, measured): what is left is
    // the drift, within its allowance (1e-7 covers the sampling of the means).
    assert!(drift < drift_allowed + 1e-7, "drift {drift:e}");
}
