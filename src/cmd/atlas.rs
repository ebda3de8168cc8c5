//! `softgrasp atlas`: the map of which stability criteria hold for a
//! symmetric two-finger grasp over the contact height l and half width h.

use super::common::{RunArgs, check_figure_path, plot_error, write_figure};
use crate::atlas::{AtlasBase, DynamicOptions, criterion_tallies, grid, to_csv, to_svg};
use crate::error::CliError;
use crate::number::sig;
use crate::output::write_file;
use crate::theta::ThetaRange;
use clap::Args;
use softgrasp_model::error::show;
use softgrasp_model::hard::STANDARD_GRAVITY;
use softgrasp_model::{InputError, Scene};
use std::fmt::Write as _;
use std::path::PathBuf;

/// Most cells an atlas may ask for.
const MAX_CELLS: usize = 20_000;

/// Arguments of `softgrasp atlas`.
#[derive(Debug, Args)]
#[command(
    mut_arg("omega0", |a| a.help(r"Perturbation: initial angular velocity of the object \[rad/s\]")),
    mut_arg("duration", |a| a.help(r"Simulated time of each dynamic check \[s\]")),
    mut_arg("dt", |a| a.help(r"Time step of the dynamic checks \[s\]"))
)]
pub(crate) struct AtlasArgs {
    /// A scene file giving the object, fingertip, φ(0) and δ_r(0) (default: --preset ex1).
    #[arg(long, value_name = "FILE", conflicts_with = "preset")]
    scene: Option<PathBuf>,
    /// A built-in scene: ex1, ex2 or ex3.
    #[arg(long, value_name = "NAME")]
    preset: Option<String>,
    /// The map: .svg, or .png for the same picture rendered.
    #[arg(long, value_name = "FILE.svg")]
    out: PathBuf,
    /// Also write every cell's numbers to this CSV.
    #[arg(long, value_name = "FILE.csv")]
    csv: Option<PathBuf>,
    /// Half widths h START:STOP:STEP \[mm\].
    #[arg(
        long = "h-mm",
        value_name = "START:STOP:STEP",
        default_value = "10:60:5",
        allow_hyphen_values = true
    )]
    h_mm: String,
    /// Contact heights l START:STOP:STEP \[mm\] (default: 21 heights from r above the bottom to r below the top).
    #[arg(
        long = "l-mm",
        value_name = "START:STOP:STEP",
        allow_hyphen_values = true
    )]
    l_mm: Option<String>,
    /// Friction coefficient of the hard-finger criterion (12).
    #[arg(long, default_value_t = 0.5, allow_hyphen_values = true)]
    mu: f64,
    #[command(flatten)]
    run: RunArgs,
    /// Lock the object's translation in the dynamic check (the paper's
    /// rotation-only setting); by default it is free under gravity.
    #[arg(long)]
    lock_translation: bool,
    /// Skip the dynamic check.
    #[arg(long)]
    no_sim: bool,
}

/// Writes the map to `--out` (and the cells to `--csv`); returns the
/// tallies and the names of the files written.
pub(crate) fn run(a: &AtlasArgs) -> Result<String, CliError> {
    check_figure_path("--out", &a.out)?;
    let scene = base_scene(a)?;
    check_dynamic(a)?;
    let base = atlas_base(&scene, a.mu)?;
    let hs = half_widths(a)?;
    let ls = heights(a, &base)?;
    if hs.len() * ls.len() > MAX_CELLS {
        return Err(InputError::new(
            "--h-mm",
            &a.h_mm,
            "with --l-mm asks for more than 20000 cells",
        )
        .into());
    }
    // Once every argument is accepted: a refusal stays one line.
    crate::warnings::emit(&crate::warnings::scene(&scene));
    let dynamic = DynamicOptions {
        omega0: a.run.omega0,
        duration: a.run.duration,
        dt: a.run.dt,
        lock_translation: a.lock_translation,
    };
    let started = std::time::Instant::now();
    let cells = grid(&base, &ls, &hs, (!a.no_sim).then_some(&dynamic));
    let elapsed = started.elapsed().as_secs_f64();
    let svg =
        to_svg(&cells, &ls, &hs, &base, &title(a, &scene)).map_err(|e| plot_error(e, &a.out))?;
    write_figure(&a.out, &svg)?;
    if let Some(p) = &a.csv {
        write_file(p, &to_csv(&cells))?;
    }
    let mut text = String::new();
    let _ = writeln!(
        text,
        "{} cells ({} l x {} h) in {:.2} s on {} threads; shear preload delta_phi0 = -/+{} deg carries m g = {} N",
        cells.len(),
        ls.len(),
        hs.len(),
        elapsed,
        rayon::current_num_threads(),
        sig(base.weight_shear().to_degrees(), 4),
        sig(base.mass * STANDARD_GRAVITY, 4)
    );
    for (name, t) in criterion_tallies(&cells, base.mu) {
        if t[0].1 + t[1].1 == 0 {
            let _ = writeln!(text, "{name}: not run (--no-sim)");
            continue;
        }
        let _ = writeln!(
            text,
            "{name}: holds above the COM in {}/{} cells, below it in {}/{}",
            t[1].0, t[1].1, t[0].0, t[0].1
        );
    }
    let _ = writeln!(text, "wrote {}", a.out.display());
    if let Some(p) = &a.csv {
        let _ = writeln!(text, "wrote {}", p.display());
    }
    Ok(text)
}

/// The scene that gives the object and fingertip (example 1 by default).
fn base_scene(a: &AtlasArgs) -> Result<Scene, InputError> {
    match (&a.scene, &a.preset) {
        (Some(p), _) => Scene::load(p),
        (None, Some(n)) => Scene::preset(n),
        (None, None) => Scene::preset("ex1"),
    }
}

fn positive_in(flag: &str, x: f64, max: f64, unit: &str) -> Result<f64, InputError> {
    if x.is_finite() && x > 0.0 && x <= max {
        Ok(x)
    } else {
        Err(InputError::new(
            flag,
            show(x),
            format!("must be in (0, {}] {unit}", show(max)),
        ))
    }
}

/// Checks μ and the dynamic run's settings, and that one cell's run stays
/// within a million steps.
fn check_dynamic(a: &AtlasArgs) -> Result<(), InputError> {
    if !(a.mu.is_finite() && a.mu >= 0.0) {
        return Err(InputError::new(
            "--mu",
            show(a.mu),
            "must be a finite number >= 0",
        ));
    }
    if !a.run.omega0.is_finite() || a.run.omega0.abs() > 100.0 {
        return Err(InputError::new(
            "--omega0",
            show(a.run.omega0),
            "must be in [-100, 100] rad/s",
        ));
    }
    positive_in("--duration", a.run.duration, 10.0, "s")?;
    positive_in("--dt", a.run.dt, 1e-3, "s")?;
    let steps = a.run.duration / a.run.dt;
    if steps > 1e6 {
        return Err(InputError::new(
            "--duration",
            show(a.run.duration),
            format!(
                "asks for {} steps per cell; at most 1000000 (raise --dt)",
                show(steps.round())
            ),
        ));
    }
    Ok(())
}

/// The atlas' fixed parts from the scene; without a radial preload there
/// is nothing to map.
fn atlas_base(scene: &Scene, mu: f64) -> Result<AtlasBase, InputError> {
    let base = AtlasBase::from_scene(scene, mu);
    if base.delta_r0 <= 0.0 {
        return Err(InputError::new(
            "contacts[0].delta_r0",
            show(base.delta_r0),
            "must be > 0 mm for the atlas: without a radial preload there is no grasp",
        ));
    }
    AtlasBase::check_mappable(scene)?;
    Ok(base)
}

/// The half widths h \[mm\] of `--h-mm`, every one > 0.
fn half_widths(a: &AtlasArgs) -> Result<Vec<f64>, InputError> {
    let hs = ThetaRange::parse("--h-mm", &a.h_mm)?.values();
    if let Some(h) = hs.iter().find(|h| **h <= 0.0) {
        return Err(InputError::new(
            "--h-mm",
            &a.h_mm,
            format!("every h must be > 0 mm; {} is not", show(*h)),
        ));
    }
    Ok(hs)
}

/// The contact heights l \[mm\] of `--l-mm`, by default 21 from r above the
/// bottom to r below the top; every |l| below H/2.
fn heights(a: &AtlasArgs, base: &AtlasBase) -> Result<Vec<f64>, InputError> {
    let ls = match &a.l_mm {
        Some(t) => ThetaRange::parse("--l-mm", t)?.values(),
        None => {
            let top = 0.5 * base.height - base.finger.radius;
            if top <= 0.0 {
                return Err(InputError::new(
                    "object.height",
                    show(base.height),
                    "must exceed the fingertip's diameter for the default --l-mm",
                ));
            }
            (0..21)
                .map(|k| -top + 2.0 * top * f64::from(k) / 20.0)
                .collect()
        }
    };
    if let Some(l) = ls.iter().find(|l| l.abs() >= 0.5 * base.height) {
        return Err(InputError::new(
            "--l-mm",
            a.l_mm.clone().unwrap_or_default(),
            format!(
                "every |l| must be below H/2 = {} mm; {} is not",
                show(0.5 * base.height),
                show(*l)
            ),
        ));
    }
    Ok(ls)
}

/// The map's title: the scene (whose grasp it maps, with the half width
/// and the contact height varied) and the dynamic run's settings.
fn title(a: &AtlasArgs, scene: &Scene) -> String {
    let dynamic = if a.no_sim {
        "not run (--no-sim)".to_string()
    } else {
        format!(
            "kick ω₀ = {} rad/s, {} s, dt = {} s, {}",
            show(a.run.omega0),
            show(a.run.duration),
            show(a.run.dt),
            if a.lock_translation {
                "translation locked"
            } else {
                "object free under gravity"
            }
        )
    };
    format!(
        "{}, its width and contact height varied: where the grasp carrying its weight is stable\ndynamic check: {dynamic}",
        scene.name
    )
}
