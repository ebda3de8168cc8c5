//! `softgrasp simulate`: the paper's rotation experiments in Rapier with the
//! soft-finger plugin, compared with the closed-form M(θ).
//!
//! Both modes lock the object's translation (the paper turns the object about
//! its fixed COM; the examples' forces do not balance, see the report).

use crate::scene_world::{SceneOptions, SceneWorld, build_world};
use crate::units::real;
use rapier_softfinger::rapier::math::{Pose, Vector};
use softgrasp_model::{Grasp, InputError, Scene};

/// Largest rotation between two quasi-static samples \[deg\]: the rolling law
/// is integrated along the path, and with this increment its midpoint rule
/// errs by ~1e-9 relative over the paper's ranges.
pub const SWEEP_INCREMENT_DEG: f64 = 0.002;

/// The largest |θ| a quasi-static sweep visits \[deg\]: half a turn, 90 000
/// increments from θ = 0.
pub const MAX_SWEEP_DEG: f64 = 180.0;

/// The largest |ω₀| of a release \[rad/s\] (as for `atlas --omega0`).
pub const MAX_OMEGA0: f64 = 100.0;

/// One row of a quasi-static sweep.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SweepPoint {
    /// θ \[deg\].
    pub theta_deg: f64,
    /// Torque Rapier applied to the object, I Δω / dt \[N·mm\].
    pub torque_sim: f64,
    /// M(θ) of the closed form \[N·mm\]; `None` where undefined.
    pub m_model: Option<f64>,
    /// Torque the plugin reported \[N·mm\].
    pub torque_reported: f64,
}

impl SweepPoint {
    /// torque_sim − M(θ) \[N·mm\].
    #[must_use]
    pub fn error(&self) -> Option<f64> {
        self.m_model.map(|m| self.torque_sim - m)
    }
}

fn check_dt(dt: f64) -> Result<(), InputError> {
    if dt.is_finite() && dt > 0.0 && dt <= 0.1 {
        Ok(())
    } else {
        Err(InputError::new(
            "--dt",
            softgrasp_model::error::show(dt),
            "must be in (0, 0.1] s",
        ))
    }
}

/// Holds the object at θ \[rad\] at rest, steps once and returns the torque
/// Rapier applied \[N·mm\] and the plugin's report of it \[N·mm\].
fn hold_and_measure(sim: &mut SceneWorld, theta: f64, dt: f64) -> (f64, f64) {
    let b = &mut sim.world.bodies[sim.object];
    b.set_position(Pose::new(Vector::ZERO, real(theta)), true);
    b.set_angvel(0.0, true);
    sim.step();
    let omega = sim.omega();
    (sim.inertia * omega / dt * 1000.0, sim.soft_torque_nmm())
}

/// Turns the object quasi-statically from θ = 0 through `thetas_deg` and
/// measures the torque at each. Positive angles are visited first, going
/// up from 0; then the world is rebuilt and negative angles are visited going
/// down, so that a contact lost beyond one end of the range does not carry
/// over to the other side.
pub fn quasi_static_sweep(
    scene: &Scene,
    thetas_deg: &[f64],
    dt: f64,
) -> Result<Vec<SweepPoint>, InputError> {
    check_dt(dt)?;
    if let Some(t) = thetas_deg
        .iter()
        .find(|t| !(t.is_finite() && t.abs() <= MAX_SWEEP_DEG))
    {
        return Err(InputError::new(
            "--theta-deg",
            softgrasp_model::error::show(*t),
            format!(
                "every theta of a simulated sweep must be in [-{MAX_SWEEP_DEG}, {MAX_SWEEP_DEG}] deg (the object is turned there in {SWEEP_INCREMENT_DEG} deg increments)"
            ),
        ));
    }
    let grasp = scene.grasp();
    let mut order: Vec<usize> = (0..thetas_deg.len()).collect();
    order.sort_by(|&a, &b| thetas_deg[a].total_cmp(&thetas_deg[b]));
    let mut out = vec![None; thetas_deg.len()];
    let ups: Vec<usize> = order
        .iter()
        .copied()
        .filter(|&i| thetas_deg[i] >= 0.0)
        .collect();
    let downs: Vec<usize> = order
        .iter()
        .rev()
        .copied()
        .filter(|&i| thetas_deg[i] < 0.0)
        .collect();
    for side in [ups, downs] {
        let mut sim = build_world(scene, &SceneOptions::default().dt(dt))
            .map_err(|e| InputError::new("scene", "", e.to_string()))?;
        // The contacts start, with the scene's preload, at θ = 0.
        hold_and_measure(&mut sim, 0.0, dt);
        let mut at = 0.0f64;
        for i in side {
            let target = thetas_deg[i];
            let steps = ((target - at).abs() / SWEEP_INCREMENT_DEG).ceil().max(1.0) as usize;
            let mut last = (0.0, 0.0);
            for k in 1..=steps {
                let th = at + (target - at) * k as f64 / steps as f64;
                last = hold_and_measure(&mut sim, th.to_radians(), dt);
            }
            at = target;
            out[i] = Some(SweepPoint {
                theta_deg: target,
                torque_sim: last.0,
                m_model: grasp.moment(target.to_radians()),
                torque_reported: last.1,
            });
        }
    }
    Ok(out.into_iter().flatten().collect())
}

/// The model's prediction for a release: `softgrasp_model` integrates
/// I θ″ = M(θ) from θ = 0, θ′ = ω₀.
pub fn predicted_release(
    grasp: &Grasp,
    inertia_kg_mm2: f64,
    omega0: f64,
) -> Option<softgrasp_model::grasp::ReleasePrediction> {
    grasp.release_prediction(inertia_kg_mm2, omega0)
}

/// One sample of a release run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReleaseSample {
    /// Time at the start of the step \[s\].
    pub t: f64,
    /// θ at the start of the step \[deg\].
    pub theta_deg: f64,
    /// Angular velocity at the start of the step \[rad/s\].
    pub omega: f64,
    /// Torque Rapier applied over the step, I Δω / dt \[N·mm\].
    pub torque_sim: f64,
    /// M(θ) \[N·mm\]; `None` where undefined.
    pub m_model: Option<f64>,
}

/// The outcome of a release run.
#[derive(Clone, Debug, PartialEq)]
pub struct ReleaseRun {
    /// Mean period between crossings of θ = 0 in the starting direction \[s\].
    pub period_s: Option<f64>,
    /// The model's period for the same release \[s\].
    pub predicted_period_s: Option<f64>,
    /// Smallest θ \[deg\].
    pub theta_min_deg: f64,
    /// Largest θ \[deg\].
    pub theta_max_deg: f64,
    /// max |E − E₀| / E₀ over the run, E = ½ I ω̄² + V(θ) with the model's
    /// potential V and ω̄ the mean of the angular velocities before and after
    /// the step: the velocity a symplectic Euler step associates with θ.
    pub energy_drift_rel: f64,
    /// Largest |torque_sim − M(θ)| \[N·mm\].
    pub max_torque_error: f64,
    /// Largest |M(θ)| on the run \[N·mm\].
    pub max_abs_moment: f64,
    /// Steps taken.
    pub steps: usize,
    /// The series, one sample per step.
    pub series: Vec<ReleaseSample>,
}

/// The steps of a release of `duration` \[s\] at `dt` \[s\], once `dt`,
/// `omega0` \[rad/s\] and `duration` are within their bounds.
fn release_steps(omega0: f64, duration: f64, dt: f64) -> Result<usize, InputError> {
    check_dt(dt)?;
    if !(omega0.is_finite() && omega0.abs() <= MAX_OMEGA0) {
        return Err(InputError::new(
            "--omega0",
            softgrasp_model::error::show(omega0),
            format!("must be a finite number in [-{MAX_OMEGA0}, {MAX_OMEGA0}] rad/s"),
        ));
    }
    if !(duration.is_finite() && duration > 0.0) {
        return Err(InputError::new(
            "--duration",
            softgrasp_model::error::show(duration),
            "must be a finite number > 0 [s]",
        ));
    }
    let steps = (duration / dt).round() as usize;
    if steps == 0 {
        return Err(InputError::new(
            "--duration",
            softgrasp_model::error::show(duration),
            format!(
                "is under half a step of --dt = {} s, so no step would run",
                softgrasp_model::error::show(dt)
            ),
        ));
    }
    if steps > 10_000_000 {
        return Err(InputError::new(
            "--duration",
            softgrasp_model::error::show(duration),
            format!("asks for {steps} steps; at most 10000000 are allowed (raise --dt)"),
        ));
    }
    Ok(steps)
}

/// Releases the object at θ = 0 with angular velocity `omega0` \[rad/s\],
/// translation locked, for `duration` \[s\] in steps of `dt` \[s\].
pub fn release(
    scene: &Scene,
    omega0: f64,
    duration: f64,
    dt: f64,
) -> Result<ReleaseRun, InputError> {
    release_with(scene, omega0, duration, &SceneOptions::default().dt(dt))
}

/// [`release`] in the world built from `options`, whose `dt` is the step.
pub fn release_with(
    scene: &Scene,
    omega0: f64,
    duration: f64,
    options: &SceneOptions,
) -> Result<ReleaseRun, InputError> {
    let dt = options.dt;
    let steps = release_steps(omega0, duration, dt)?;
    let grasp = scene.grasp();
    let mut sim =
        build_world(scene, options).map_err(|e| InputError::new("scene", "", e.to_string()))?;
    sim.world.bodies[sim.object].set_angvel(real(omega0), true);
    let i_si = sim.inertia;
    let mut series = Vec::with_capacity(steps);
    let (mut lo, mut hi) = (0.0f64, 0.0f64);
    let mut crossings = Vec::new();
    if omega0 != 0.0 {
        crossings.push(0.0);
    }
    let dir = omega0.signum();
    let mut theta = sim.theta();
    let mut omega = sim.omega();
    let mut energy0 = None;
    let mut drift = 0.0f64;
    let (mut max_err, mut max_m) = (0.0f64, 0.0f64);
    for k in 0..steps {
        let t = k as f64 * dt;
        sim.step();
        let (theta1, omega1) = (sim.theta(), sim.omega());
        let torque_sim = i_si * (omega1 - omega) / dt * 1000.0;
        let m_model = grasp.moment(theta);
        if let Some(m) = m_model {
            max_err = max_err.max((torque_sim - m).abs());
            max_m = max_m.max(m.abs());
        }
        // Energy at θ_k with the step-centred velocity, in J (V is in N·mm).
        if let Some(v) = grasp.potential(theta) {
            let w = 0.5 * (omega + omega1);
            let e = 0.5 * i_si * w * w + 1e-3 * v;
            match energy0 {
                None => energy0 = Some(e),
                Some(e0) => drift = drift.max(((e - e0) / e0).abs()),
            }
        }
        series.push(ReleaseSample {
            t,
            theta_deg: theta.to_degrees(),
            omega,
            torque_sim,
            m_model,
        });
        if dir != 0.0 && dir * theta < 0.0 && dir * theta1 >= 0.0 {
            crossings.push(t + dt * theta.abs() / (theta1 - theta).abs());
        }
        lo = lo.min(theta1);
        hi = hi.max(theta1);
        theta = theta1;
        omega = omega1;
    }
    let period_s = (crossings.len() >= 2)
        .then(|| (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64);
    Ok(ReleaseRun {
        period_s,
        predicted_period_s: grasp
            .release_prediction(scene.inertia, omega0)
            .map(|p| p.period_s),
        theta_min_deg: lo.to_degrees(),
        theta_max_deg: hi.to_degrees(),
        energy_drift_rel: drift,
        max_torque_error: max_err,
        max_abs_moment: max_m,
        steps,
        series,
    })
}

/// The sweep as CSV: `theta_deg,torque_sim,M_model,error` (deg, N·mm).
#[must_use]
pub fn sweep_csv(points: &[SweepPoint]) -> String {
    use crate::number::cell;
    let mut out = String::from("theta_deg,torque_sim,M_model,error\n");
    for p in points {
        out.push_str(&format!(
            "{},{},{},{}\n",
            cell(Some(p.theta_deg)),
            cell(Some(p.torque_sim)),
            cell(p.m_model),
            cell(p.error())
        ));
    }
    out
}

/// The sweep as JSON.
#[must_use]
pub fn sweep_json(name: &str, dt: f64, points: &[SweepPoint]) -> serde_json::Value {
    use crate::number::json;
    serde_json::json!({
        "scene": name,
        "dt_s": dt,
        "units": {"theta": "deg", "torque": "N*mm"},
        "rows": points.iter().map(|p| serde_json::json!({
            "theta_deg": json(Some(p.theta_deg)),
            "torque_sim": json(Some(p.torque_sim)),
            "M_model": json(p.m_model),
            "error": json(p.error()),
        })).collect::<Vec<_>>(),
    })
}

/// The release summary as JSON.
#[must_use]
pub fn release_json(name: &str, omega0: f64, dt: f64, run: &ReleaseRun) -> serde_json::Value {
    use crate::number::json;
    serde_json::json!({
        "scene": name,
        "omega0_rad_per_s": omega0,
        "dt_s": dt,
        "steps": run.steps,
        "period_s": json(run.period_s),
        "predicted_period_s": json(run.predicted_period_s),
        "period_error_rel": json(run.period_s.zip(run.predicted_period_s).map(|(a, b)| a / b - 1.0)),
        "theta_min_deg": json(Some(run.theta_min_deg)),
        "theta_max_deg": json(Some(run.theta_max_deg)),
        "energy_drift_rel": json(Some(run.energy_drift_rel)),
        "max_torque_error_nmm": json(Some(run.max_torque_error)),
        "max_abs_moment_nmm": json(Some(run.max_abs_moment)),
    })
}

/// The release series as CSV: `t,theta_deg,omega,torque_sim,M_model`
/// (s, deg, rad/s, N·mm, N·mm).
#[must_use]
pub fn series_csv(run: &ReleaseRun) -> String {
    use crate::number::cell;
    let mut out = String::from("t,theta_deg,omega,torque_sim,M_model\n");
    for s in &run.series {
        out.push_str(&format!(
            "{},{},{},{},{}\n",
            cell(Some(s.t)),
            cell(Some(s.theta_deg)),
            cell(Some(s.omega)),
            cell(Some(s.torque_sim)),
            cell(s.m_model)
        ));
    }
    out
}
