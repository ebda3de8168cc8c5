//! The paper's examples in the simulator, printed as tables: a quasi-static
//! sweep and a release of each (the `paper_example_N` examples print them).

use crate::number::sig;
use crate::simulate::{quasi_static_sweep, release};
use softgrasp_model::{InputError, Scene};
use std::fmt::Write as _;

/// Sweep and release tables for one of the paper's examples.
pub fn paper_example(preset: &str) -> Result<String, InputError> {
    let scene = Scene::preset(preset)?;
    let grasp = scene.grasp();
    let range = grasp.valid_range();
    let mut o = String::new();
    let _ = writeln!(
        o,
        "{}: {} contacts, valid range {:.4} .. {:.4} deg",
        scene.name,
        scene.contacts.len(),
        range.lo.theta.to_degrees(),
        range.hi.theta.to_degrees()
    );
    let _ = writeln!(
        o,
        "\nquasi-static sweep (object turned about its COM, translation locked, dt = 1e-4 s)"
    );
    let _ = writeln!(
        o,
        "{:>10} {:>14} {:>14} {:>12}",
        "theta_deg", "torque_sim", "M_model", "error"
    );
    let lo = range.lo.theta.to_degrees() * 0.99;
    let hi = range.hi.theta.to_degrees() * 0.99;
    let thetas: Vec<f64> = (0..=10)
        .map(|k| lo + (hi - lo) * f64::from(k) / 10.0)
        .collect();
    let points = quasi_static_sweep(&scene, &thetas, 1e-4)?;
    for p in &points {
        let _ = writeln!(
            o,
            "{:>10.4} {:>14.6} {:>14.6} {:>12.3e}",
            p.theta_deg,
            p.torque_sim,
            p.m_model.unwrap_or(0.0),
            p.error().unwrap_or(0.0)
        );
    }
    release_table(&mut o, &scene)?;
    Ok(o)
}

/// A release from θ = 0 for 20 small-oscillation periods: the simulated
/// period beside the model's, the range, the torque error and the energy.
fn release_table(o: &mut String, scene: &Scene) -> Result<(), InputError> {
    let grasp = scene.grasp();
    let omega0 = 2.0;
    let period = grasp
        .small_oscillation_period(scene.inertia)
        .unwrap_or(0.03);
    let run = release(scene, omega0, 20.0 * period, 1e-4)?;
    let _ = writeln!(
        o,
        "\nrelease from theta = 0 with omega0 = {omega0} rad/s for 20 small-oscillation periods (dt = 1e-4 s)"
    );
    let rows = [
        (
            "period, simulated [ms]",
            run.period_s.map_or("-".into(), |t| sig(t * 1e3, 7)),
        ),
        (
            "period, model I theta'' = M(theta) [ms]",
            run.predicted_period_s
                .map_or("-".into(), |t| sig(t * 1e3, 7)),
        ),
        (
            "period, small oscillation 2 pi sqrt(I/K) [ms]",
            sig(period * 1e3, 7),
        ),
        (
            "theta range [deg]",
            format!(
                "{} .. {}",
                sig(run.theta_min_deg, 5),
                sig(run.theta_max_deg, 5)
            ),
        ),
        (
            "max |torque_sim - M(theta)| [N*mm]",
            sig(run.max_torque_error, 3),
        ),
        ("max |M(theta)| [N*mm]", sig(run.max_abs_moment, 5)),
        ("energy drift (relative)", sig(run.energy_drift_rel, 3)),
        ("steps", run.steps.to_string()),
    ];
    for (k, v) in rows {
        let _ = writeln!(o, "{k:<48} {v}");
    }
    Ok(())
}
