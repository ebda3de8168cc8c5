//! The accuracy of the soft contact against the time step, for the README's
//! table: example 1 released at omega0 = 2 rad/s for 20 periods, explicit
//! (one force per step), with the plugin's step splitting, and with its
//! default for a stiff step, the implicit load (explicit where ω dt ≤ 0.5).
//!
//! A split step of dt is k Rapier steps of dt/k, so its errors are measured on
//! a run at dt/k (a run at dt itself samples the motion too coarsely to time
//! a 27 ms swing once dt nears 1/60 s).
//!
//! `cargo run --release --example dt_accuracy`

use rapier_softfinger::{StiffSteps, Substepping};
use softgrasp::scene_world::{SceneOptions, build_world};
use softgrasp::simulate::release_with;
use softgrasp_model::Scene;

fn errors(scene: &Scene, dt: f64, period: f64) -> String {
    errors_with(
        scene,
        period,
        &SceneOptions::default().dt(dt).substepping(Substepping::OFF),
    )
}

fn errors_with(scene: &Scene, period: f64, opts: &SceneOptions) -> String {
    match release_with(scene, 2.0, 20.0 * period, opts) {
        Ok(run) if run.theta_max_deg.abs() < 10.0 && run.energy_drift_rel < 10.0 => {
            let period_err = run
                .period_s
                .zip(run.predicted_period_s)
                .map(|(a, b)| a / b - 1.0);
            format!(
                "{:>10.2e} {:>10} {:>10.2e}",
                run.max_torque_error / run.max_abs_moment,
                period_err.map_or("-".to_string(), |e| format!("{e:.2e}")),
                run.energy_drift_rel
            )
        }
        Ok(_) => format!("{:>10} {:>10} {:>10}", "unstable", "-", "-"),
        Err(e) => format!("{e}"),
    }
}

/// The default step's damping: the fraction of the swing's energy
/// (½ I ω² + V(θ), V = 0 at rest) left after one and after five periods,
/// from the run's samples.
fn energy_left(scene: &Scene, dt: f64, period: f64) -> String {
    let opts = SceneOptions::default().dt(dt);
    let Ok(run) = release_with(scene, 2.0, 5.5 * period, &opts) else {
        return format!("{:>10} {:>10}", "-", "-");
    };
    let grasp = scene.grasp();
    let i_si = scene.inertia * 1e-6;
    // At θ_k with the step-centred velocity, as the release run's own drift.
    let energies: Vec<(f64, f64)> = run
        .series
        .windows(2)
        .map(|w| {
            let v = grasp
                .potential(w[0].theta_deg.to_radians())
                .unwrap_or(f64::NAN);
            let omega = 0.5 * (w[0].omega + w[1].omega);
            (w[0].t, 0.5 * i_si * omega * omega + 1e-3 * v)
        })
        .collect();
    let e0 = energies[0].1;
    let at = |t: f64| {
        energies
            .iter()
            .filter(|(s, _)| (s - t).abs() <= 0.25 * period)
            .map(|(_, e)| *e)
            .fold(0.0f64, f64::max)
            / e0
    };
    format!("{:>10.2e} {:>10.2e}", at(period), at(5.0 * period))
}

fn main() {
    let scene = Scene::preset("ex1").expect("preset");
    let period = scene
        .grasp()
        .small_oscillation_period(scene.inertia)
        .expect("restoring");
    let omega = std::f64::consts::TAU / period;
    println!(
        "example 1 (omega = {omega:.0} rad/s), released at 2 rad/s for 20 periods, 1 Rapier substep"
    );
    println!(
        "errors: torque = max|torque - M(theta)| / max|M|, period against I theta'' = M(theta), energy = max|E - E0|/E0\n"
    );
    println!(
        "| dt [s] | omega dt | explicit: torque | period | energy | split: k | torque | period | energy | default: energy left after 1 period | 5 periods |\n|---|---|---|---|---|---|---|---|---|---|---|"
    );
    for dt in [1e-5, 3e-5, 1e-4, 3e-4, 1e-3, 3e-3, 1.0 / 60.0] {
        // The plugin's own choice of k for this dt, from its stiffness estimate.
        let mut sim = build_world(&scene, &SceneOptions::default().dt(dt)).expect("world");
        sim.step();
        let k = sim.soft.substeps_for(dt);
        let cells = |s: String| {
            s.split_whitespace()
                .map(str::to_string)
                .collect::<Vec<_>>()
                .join(" | ")
        };
        assert_eq!(SceneOptions::default().stiff_steps, StiffSteps::Implicit);
        println!(
            "| {dt:.2e} | {:.3} | {} | {k} | {} | {} |",
            omega * dt,
            cells(errors(&scene, dt, period)),
            cells(errors(&scene, dt / k as f64, period)),
            cells(energy_left(&scene, dt, period))
        );
    }
}
