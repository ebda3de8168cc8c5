//! `softgrasp plot`: one of the paper's figures, or a release run, as SVG
//! or PNG.

use super::common::{RunArgs, SceneSource, check_figure_path, plot_error, write_figure};
use crate::error::CliError;
use crate::figures::{
    FigureKind, MomentOptions, RangeOptions, ReleaseOptions, figure, release_svg,
};
use clap::Args;
use softgrasp_model::InputError;
use std::path::PathBuf;

/// Arguments of `softgrasp plot`.
#[derive(Debug, Args)]
#[command(
    mut_arg("omega0", |a| a.help(r"release: initial angular velocity \[rad/s\]")),
    mut_arg("duration", |a| a.help(r"release: simulated time \[s\]")),
    mut_arg("dt", |a| a.help(r"moments: time step of the plugin's quasi-static sweep; release: of the run \[s\]"))
)]
pub(crate) struct PlotArgs {
    #[command(flatten)]
    /// The scene.
    source: SceneSource,
    /// Output file: .svg, or .png for the same picture rendered at 2 px per
    /// SVG px with the font built into the program.
    #[arg(long, value_name = "FILE")]
    out: PathBuf,
    /// moments, forces, scene or release.
    #[arg(long, value_enum, default_value_t = FigureKind::Moments)]
    kind: FigureKind,
    /// moments: leave out the plugin's simulated torque.
    #[arg(long)]
    no_sim: bool,
    /// moments: factor on M_phi (default: the paper's, 100 for ex3, else 1).
    #[arg(long, value_name = "FACTOR", allow_hyphen_values = true)]
    scale_m_phi: Option<f64>,
    /// moments: factor on M_h (default: the paper's, 10 for ex1 and ex2, else 1).
    #[arg(long, value_name = "FACTOR", allow_hyphen_values = true)]
    scale_m_h: Option<f64>,
    /// moments and forces: draw theta from A to B \[deg\] (within the valid range).
    #[arg(long, value_name = "A:B", allow_hyphen_values = true)]
    theta_deg: Option<String>,
    /// moments and forces: the y axis reaches at most +-Y \[N*mm or N\]
    /// (default: chosen from the curves, cut where they run off at a fingertip base).
    #[arg(long, value_name = "Y", allow_hyphen_values = true)]
    y_max: Option<f64>,
    #[command(flatten)]
    run: RunArgs,
}

/// `A:B` in degrees.
fn parse_theta(text: &str) -> Result<(f64, f64), InputError> {
    let bad = || InputError::new("--theta-deg", text, "must be A:B in degrees with A < B");
    let (a, b) = text.split_once(':').ok_or_else(bad)?;
    let a: f64 = a.trim().parse().map_err(|_| bad())?;
    let b: f64 = b.trim().parse().map_err(|_| bad())?;
    if a.is_finite() && b.is_finite() && a < b {
        Ok((a, b))
    } else {
        Err(bad())
    }
}

/// Checks that each option is given only with the kinds it is for.
fn check_kind(a: &PlotArgs) -> Result<(), InputError> {
    let kind = format!("{:?}", a.kind).to_lowercase();
    if a.kind != FigureKind::Moments
        && (a.no_sim || a.scale_m_phi.is_some() || a.scale_m_h.is_some())
    {
        return Err(InputError::new(
            "--kind",
            kind,
            "--no-sim, --scale-m-phi and --scale-m-h are for --kind moments",
        ));
    }
    if !matches!(a.kind, FigureKind::Moments | FigureKind::Forces)
        && (a.theta_deg.is_some() || a.y_max.is_some())
    {
        return Err(InputError::new(
            "--kind",
            kind,
            "--theta-deg and --y-max are for --kind moments and forces",
        ));
    }
    Ok(())
}

/// Writes the figure to `--out`; returns the line that says so.
pub(crate) fn run(a: &PlotArgs) -> Result<String, CliError> {
    check_figure_path("--out", &a.out)?;
    check_kind(a)?;
    if !(a.run.dt.is_finite() && a.run.dt > 0.0 && a.run.dt <= 1e-3) {
        return Err(InputError::new(
            "--dt",
            softgrasp_model::error::show(a.run.dt),
            "must be in (0, 1e-3] s",
        )
        .into());
    }
    let range = RangeOptions {
        theta_deg: a.theta_deg.as_deref().map(parse_theta).transpose()?,
        y_max: a.y_max,
    };
    range.validate()?;
    let scene = a.source.load()?;
    let opt = MomentOptions {
        scale_m_phi: a.scale_m_phi,
        scale_m_h: a.scale_m_h,
        simulate: !a.no_sim,
        dt: a.run.dt,
        range,
        release: ReleaseOptions {
            omega0: a.run.omega0,
            duration: a.run.duration,
            dt: a.run.dt,
        },
    };
    let svg = if a.kind == FigureKind::Release {
        // The run drawn, with the warnings `simulate --mode release` gives it.
        let (svg, run) = release_svg(&scene, &opt.release).map_err(|e| plot_error(e, &a.out))?;
        crate::warnings::emit(&crate::warnings::release_run(
            &scene,
            opt.release.dt,
            run.theta_min_deg,
            run.theta_max_deg,
            run.energy_drift_rel,
        ));
        svg
    } else {
        figure(&scene, a.kind, &opt).map_err(|e| plot_error(e, &a.out))?
    };
    write_figure(&a.out, &svg)?;
    Ok(format!("wrote {}\n", a.out.display()))
}
