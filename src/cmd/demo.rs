//! `softgrasp demo`: the demonstration scenes; `demo gripper` runs the
//! gripper with soft fingertips and with rigid discs, at a fine step and at
//! a game step, and compares them.

use super::common::plot_error;
use crate::chart::PlotError;
use crate::error::CliError;
use crate::gripper::{
    GAME_DT_S, GripperOptions, GripperRun, check_dt, dt_label, run_gripper, theta_chart_svg,
};
use crate::number::{cell, sig};
use crate::output::write_file;
use clap::{Args, ValueEnum};
use softgrasp_model::error::show;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Which demonstration.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub(crate) enum DemoName {
    /// The parallel-jaw gripper, soft fingertips against rigid discs.
    Gripper,
}

/// Arguments of `softgrasp demo`.
#[derive(Debug, Args)]
pub(crate) struct DemoArgs {
    /// The demonstration to run.
    #[arg(value_enum)]
    name: DemoName,
    /// Directory for theta.svg, theta.csv, theta_game.csv and the frames
    /// (created if missing).
    #[arg(long, value_name = "DIR", default_value = "out/gripper")]
    out: PathBuf,
    /// Contact height relative to the box's COM \[mm\]; negative is below.
    #[arg(long = "l-mm", value_name = "MM", default_value_t = -30.0, allow_hyphen_values = true)]
    l_mm: f64,
    /// Grip force of each jaw's motor \[N\].
    #[arg(
        long,
        value_name = "N",
        default_value_t = 5.0,
        allow_hyphen_values = true
    )]
    grip: f64,
    /// Friction coefficient of the fingertips.
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    mu: f64,
    /// Torque impulse on the box after the lift \[N*m*s\].
    #[arg(
        long,
        value_name = "NMS",
        default_value_t = 1.5e-3,
        allow_hyphen_values = true
    )]
    impulse: f64,
    /// Fine time step \[s\], in (0, 0.0166667] (up to 1/60 s); the soft
    /// contact rings at ~40 Hz, which 0.25 ms resolves. theta.csv, the frames
    /// and the table are of this step.
    #[arg(
        long,
        value_name = "S",
        default_value_t = 2.5e-4,
        allow_hyphen_values = true
    )]
    dt: f64,
    /// Game-rate time step \[s\], in (0, 0.0166667], by default 1/60 s (60
    /// Hz): both fingertips are run at it too, drawn dashed in theta.svg
    /// beside the fine step's runs, and written to theta_game.csv.
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    game_dt: Option<f64>,
    /// Time observed after the impulse \[s\].
    #[arg(
        long,
        value_name = "S",
        default_value_t = 0.6,
        allow_hyphen_values = true
    )]
    t_after: f64,
}

/// Runs the demonstration and writes its chart, series and frames to
/// `--out`; returns the comparison in words and the θ(t) table.
pub(crate) fn run(a: &DemoArgs) -> Result<String, CliError> {
    let DemoName::Gripper = a.name;
    let base = GripperOptions {
        l_mm: a.l_mm,
        grip_n: a.grip,
        mu: a.mu,
        impulse: a.impulse,
        dt: a.dt,
        t_after: a.t_after,
        ..GripperOptions::default()
    };
    base.validate()?;
    let game_dt = a.game_dt.unwrap_or(GAME_DT_S);
    check_dt("--game-dt", game_dt)?;
    let kick = base.t_kick();
    let frames = [0.0, base.t_close, kick - 0.01, kick + 0.05, base.duration()];
    let io = |e: PlotError| plot_error(e, &a.out);
    let soft = run_gripper(GripperOptions { soft: true, ..base }, &frames).map_err(io)?;
    let rigid = run_gripper(
        GripperOptions {
            soft: false,
            ..base
        },
        &frames,
    )
    .map_err(io)?;
    let game = GripperOptions {
        dt: game_dt,
        ..base
    };
    let soft_game = run_gripper(game, &[]).map_err(io)?;
    let rigid_game = run_gripper(
        GripperOptions {
            soft: false,
            ..game
        },
        &[],
    )
    .map_err(io)?;
    write_outputs(&a.out, [&soft, &rigid], [&soft_game, &rigid_game])?;
    let mut text = comparison(a, &base, &soft, &rigid);
    let _ = writeln!(
        text,
        "wrote {}/theta.svg, theta.csv and frame_soft_*.svg, frame_rigid_*.svg at t = {} s",
        a.out.display(),
        frames
            .iter()
            .map(|t| format!("{t:.2}"))
            .collect::<Vec<_>>()
            .join(", ")
    );
    text.push_str(&game_comparison(&soft, &soft_game, &rigid_game));
    let _ = writeln!(
        text,
        "wrote {}/theta_game.csv (the runs at {}); theta.svg has both steps",
        a.out.display(),
        dt_label(game_dt)
    );
    Ok(text)
}

/// theta.svg (all four runs), theta.csv (soft and rigid at the fine step),
/// theta_game.csv (at the game step) and the fine runs' frames in `dir`.
fn write_outputs(
    dir: &Path,
    [soft, rigid]: [&GripperRun; 2],
    [soft_game, rigid_game]: [&GripperRun; 2],
) -> Result<(), CliError> {
    write_file(
        &dir.join("theta.svg"),
        &theta_chart_svg(&[soft, rigid, soft_game, rigid_game]).map_err(|e| plot_error(e, dir))?,
    )?;
    write_file(&dir.join("theta.csv"), &series_csv(soft, rigid))?;
    write_file(
        &dir.join("theta_game.csv"),
        &series_csv(soft_game, rigid_game),
    )?;
    for (run, kind) in [(soft, "soft"), (rigid, "rigid")] {
        for (i, (_, svg)) in run.frames.iter().enumerate() {
            write_file(&dir.join(format!("frame_{kind}_{i}.svg")), svg)?;
        }
    }
    Ok(())
}

/// The settings, each run's summary and θ(t) at the moments that matter:
/// the closing, the lift, and every 4 ms after the impulse.
fn comparison(
    a: &DemoArgs,
    base: &GripperOptions,
    soft: &GripperRun,
    rigid: &GripperRun,
) -> String {
    let kick = base.t_kick();
    let mut text = String::new();
    let _ = writeln!(
        text,
        "parallel-jaw gripper, box 100 x 120 mm, 0.3 kg; contacts {} mm {} its COM; grip {} N per jaw, mu = {}, dt = {} s; torque impulse {} N*m*s at t = {} s",
        show(a.l_mm.abs()),
        if a.l_mm < 0.0 { "below" } else { "above" },
        show(a.grip),
        show(a.mu),
        show(a.dt),
        show(a.impulse),
        show(kick)
    );
    let _ = writeln!(text, "{}", summary(soft));
    let _ = writeln!(text, "{}", summary(rigid));
    let mut at: Vec<f64> = vec![
        0.0,
        0.5 * base.t_close,
        base.t_close,
        base.t_close + 0.5 * base.t_lift,
        kick - 0.001,
    ];
    at.extend((1..=10).map(|k| kick + 0.004 * f64::from(k)));
    at.extend([kick + 0.1, kick + 0.2, base.duration()]);
    let _ = writeln!(text, "\n{}", theta_table(&[soft, rigid], &at));
    text
}

/// The runs at the game step: their summaries, and the soft run's numbers
/// beside those of the soft run at the fine step.
fn game_comparison(soft: &GripperRun, soft_game: &GripperRun, rigid_game: &GripperRun) -> String {
    let mut text = String::new();
    let _ = writeln!(
        text,
        "\nat the game step, {} (fine step {}):",
        dt_label(soft_game.options.dt),
        dt_label(soft.options.dt)
    );
    let _ = writeln!(text, "{}", summary(soft_game));
    let _ = writeln!(text, "{}", summary(rigid_game));
    let _ = writeln!(
        text,
        "soft fingertips, game step against fine step: theta before the impulse {} vs {} deg, box raised {} vs {} mm; max |theta| after it {} vs {} deg; over the last 0.2 s theta = {} +/- {} vs {} +/- {} deg; raised {} vs {} mm at the end",
        sig(soft_game.theta_before_deg, 3),
        sig(soft.theta_before_deg, 3),
        sig(soft_game.rise_before_mm, 4),
        sig(soft.rise_before_mm, 4),
        sig(soft_game.max_theta_after_deg, 3),
        sig(soft.max_theta_after_deg, 3),
        sig(soft_game.theta_mean_end_deg, 3),
        sig(soft_game.amplitude_end_deg, 3),
        sig(soft.theta_mean_end_deg, 3),
        sig(soft.amplitude_end_deg, 3),
        sig(soft_game.rise_end_mm, 4),
        sig(soft.rise_end_mm, 4),
    );
    text
}

/// The θ(t) table of the runs at the times `at` \[s\] (the nearest samples).
#[must_use]
fn theta_table(runs: &[&GripperRun], at: &[f64]) -> String {
    let mut o = String::from("t [s]");
    for r in runs {
        let _ = write!(
            o,
            "  {:>14}",
            if r.options.soft {
                "soft θ [deg]"
            } else {
                "rigid θ [deg]"
            }
        );
    }
    o.push('\n');
    for &t in at {
        let _ = write!(o, "{t:>6.3}");
        for r in runs {
            let s = r
                .series
                .iter()
                .min_by(|a, b| (a.t - t).abs().total_cmp(&(b.t - t).abs()));
            let th = s.map_or(f64::NAN, |s| s.theta_deg);
            let _ = write!(o, "  {:>14}", sig(th, 4));
        }
        o.push('\n');
    }
    o
}

/// The series as CSV: `t,theta_soft_deg,y_soft_mm,theta_rigid_deg,y_rigid_mm,lift_mm`.
#[must_use]
fn series_csv(soft: &GripperRun, rigid: &GripperRun) -> String {
    let mut o = String::from("t,theta_soft_deg,y_soft_mm,theta_rigid_deg,y_rigid_mm,lift_mm\n");
    for (a, b) in soft.series.iter().zip(&rigid.series) {
        let _ = writeln!(
            o,
            "{},{},{},{},{},{}",
            cell(Some(a.t)),
            cell(Some(a.theta_deg)),
            cell(Some(a.y_mm)),
            cell(Some(b.theta_deg)),
            cell(Some(b.y_mm)),
            cell(Some(a.lift_mm))
        );
    }
    o
}

/// A summary of one run in words and numbers.
#[must_use]
fn summary(r: &GripperRun) -> String {
    format!(
        "{}: before the impulse theta = {} deg, box raised {} mm (palm {} mm); after it max |theta| = {} deg; over the last 0.2 s theta = {} +/- {} deg{}; raised {} mm at the end: {} ({} steps, {:.2} s wall)",
        if r.options.soft {
            "soft fingertips"
        } else {
            "rigid discs    "
        },
        sig(r.theta_before_deg, 3),
        sig(r.rise_before_mm, 4),
        show(r.options.lift_mm),
        sig(r.max_theta_after_deg, 3),
        sig(r.theta_mean_end_deg, 3),
        sig(r.amplitude_end_deg, 3),
        r.period_after_s.map_or(String::new(), |p| format!(
            ", swinging with period {} ms",
            sig(p * 1e3, 3)
        )),
        sig(r.rise_end_mm, 4),
        if r.held { "held" } else { "NOT held" },
        r.steps,
        r.wall_s
    )
}
