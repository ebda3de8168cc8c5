//! `softgrasp simulate`: the object turned in Rapier with the soft-finger
//! plugin, quasi-statically or released, beside M(θ).

use super::common::{SceneSource, TableFormat};
use crate::error::CliError;
use crate::output::write_file;
use crate::simulate;
use crate::theta::ThetaRange;
use clap::{Args, ValueEnum};
use softgrasp_model::InputError;
use std::path::PathBuf;

/// What `simulate` does.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub(crate) enum SimMode {
    /// Quasi-static rotation through a grid of theta.
    Sweep,
    /// Free rotation from theta = 0 with an initial angular velocity.
    Release,
}

/// Arguments of `softgrasp simulate`.
#[derive(Debug, Args)]
pub(crate) struct SimulateArgs {
    #[command(flatten)]
    source: SceneSource,
    /// sweep: turn the object quasi-statically through --theta-deg;
    /// release: let it swing from theta = 0 with --omega0.
    #[arg(long, value_enum)]
    mode: SimMode,
    /// sweep: the grid START:STOP:STEP in degrees.
    #[arg(
        long = "theta-deg",
        value_name = "START:STOP:STEP",
        allow_hyphen_values = true
    )]
    theta_deg: Option<String>,
    /// Time step \[s\]. The contact is stiff (example 1 rings at 37 Hz); 1e-4 s keeps torque and period errors below 1e-4. A step with omega dt > 0.5 (omega from the model's K and I) is warned about.
    #[arg(
        long,
        value_name = "S",
        default_value_t = 1e-4,
        allow_hyphen_values = true
    )]
    dt: f64,
    /// release: initial angular velocity \[rad/s\].
    #[arg(long, value_name = "RAD_PER_S", allow_hyphen_values = true)]
    omega0: Option<f64>,
    /// release: simulated time \[s\].
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    duration: Option<f64>,
    /// release: also write the series t,theta_deg,omega,torque_sim,M_model to this CSV.
    #[arg(long, value_name = "FILE.csv")]
    series: Option<PathBuf>,
    /// sweep: csv (theta_deg,torque_sim,M_model,error; N*mm) or json. release: json.
    #[arg(long, value_enum)]
    format: Option<TableFormat>,
}

/// The run's table (sweep) or summary (release), as text for standard
/// output; a release also writes `--series`. Results outside the model's
/// validity (the range left, energy drift, a coarse step) are warned about
/// on standard error.
pub(crate) fn run(a: &SimulateArgs) -> Result<String, CliError> {
    match a.mode {
        SimMode::Sweep => sweep(a),
        SimMode::Release => release(a),
    }
}

fn sweep(a: &SimulateArgs) -> Result<String, CliError> {
    let grid = a.theta_deg.as_deref().ok_or_else(|| {
        InputError::new(
            "--theta-deg",
            "",
            "missing: --mode sweep needs --theta-deg START:STOP:STEP",
        )
    })?;
    let range = ThetaRange::parse("--theta-deg", grid)?;
    if let Some(p) = &a.series {
        return Err(InputError::new("--series", p.display(), "is for --mode release").into());
    }
    if a.omega0.is_some() || a.duration.is_some() {
        return Err(InputError::new(
            if a.omega0.is_some() {
                "--omega0"
            } else {
                "--duration"
            },
            "",
            "is for --mode release",
        )
        .into());
    }
    let scene = a.source.load()?;
    let thetas = range.values();
    let points = simulate::quasi_static_sweep(&scene, &thetas, a.dt)?;
    crate::warnings::emit(&crate::warnings::sweep(scene.grasp(), &thetas));
    crate::warnings::emit(&crate::warnings::time_step(&scene, a.dt));
    Ok(match a.format.unwrap_or(TableFormat::Csv) {
        TableFormat::Csv => simulate::sweep_csv(&points),
        TableFormat::Json => format!("{}\n", simulate::sweep_json(&scene.name, a.dt, &points)),
    })
}

fn release(a: &SimulateArgs) -> Result<String, CliError> {
    let omega0 = a.omega0.ok_or_else(|| {
        InputError::new(
            "--omega0",
            "",
            "missing: --mode release needs --omega0 RAD_PER_S",
        )
    })?;
    let duration = a.duration.ok_or_else(|| {
        InputError::new(
            "--duration",
            "",
            "missing: --mode release needs --duration S",
        )
    })?;
    if a.format == Some(TableFormat::Csv) {
        return Err(InputError::new(
            "--format",
            "csv",
            "--mode release prints json; the series goes to --series FILE.csv",
        )
        .into());
    }
    if let Some(t) = &a.theta_deg {
        return Err(InputError::new("--theta-deg", t, "is for --mode sweep").into());
    }
    let scene = a.source.load()?;
    let run = simulate::release(&scene, omega0, duration, a.dt)?;
    crate::warnings::emit(&crate::warnings::release_run(
        &scene,
        a.dt,
        run.theta_min_deg,
        run.theta_max_deg,
        run.energy_drift_rel,
    ));
    if let Some(p) = &a.series {
        write_file(p, &simulate::series_csv(&run))?;
    }
    let json = simulate::release_json(&scene.name, omega0, a.dt, &run);
    Ok(format!(
        "{}\n",
        serde_json::to_string_pretty(&json).unwrap_or_default()
    ))
}
