//! What several subcommands share: where a scene comes from, the output
//! formats, the figure files (SVG or PNG), and how a drawing failure
//! reaches the exit code.

use crate::chart::{PlotError, svg_to_png};
use crate::error::CliError;
use crate::output::{write_bytes, write_file};
use clap::{Args, ValueEnum};
use softgrasp_model::{InputError, Scene};
use std::path::{Path, PathBuf};

/// Where a scene comes from.
#[derive(Debug, Args)]
#[group(required = true, multiple = false)]
pub(crate) struct SceneSource {
    /// A scene file (JSON; mm, N, kg, N/mm^2, degrees).
    #[arg(long, value_name = "FILE")]
    pub scene: Option<PathBuf>,
    /// A built-in scene: ex1, ex2 or ex3 (the paper's examples 1-3).
    #[arg(long, value_name = "NAME")]
    pub preset: Option<String>,
}

impl SceneSource {
    /// Loads and validates the scene, and prints the model's plausibility
    /// warnings for it on standard error.
    pub fn load(&self) -> Result<Scene, InputError> {
        let scene = match (&self.scene, &self.preset) {
            (Some(p), _) => Scene::load(p),
            (None, Some(n)) => Scene::preset(n),
            (None, None) => Err(InputError::new(
                "--scene",
                "",
                "give --scene FILE or --preset NAME",
            )),
        }?;
        crate::warnings::emit(&crate::warnings::scene(&scene));
        Ok(scene)
    }
}

/// A released run's settings, shared by the commands that run one (`atlas`,
/// `plot`): the same flags with the same defaults and limits of syntax.
/// Their help texts stay with each command, set there by `mut_arg`, because
/// what the run is for differs between them.
#[derive(Debug, Args)]
pub(crate) struct RunArgs {
    // Initial angular velocity [rad/s].
    #[arg(
        long,
        value_name = "RAD_PER_S",
        default_value_t = 1.0,
        allow_hyphen_values = true
    )]
    pub omega0: f64,
    // Simulated time [s].
    #[arg(
        long,
        value_name = "S",
        default_value_t = 0.2,
        allow_hyphen_values = true
    )]
    pub duration: f64,
    // Time step [s].
    #[arg(
        long,
        value_name = "S",
        default_value_t = 1e-4,
        allow_hyphen_values = true
    )]
    pub dt: f64,
}

/// Output format of tables.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub(crate) enum TableFormat {
    /// Comma-separated values with a header line.
    Csv,
    /// A JSON document.
    Json,
}

/// Output format of verdicts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub(crate) enum ReportFormat {
    /// Sentences with numbers.
    Text,
    /// The full report as JSON.
    Json,
}

/// Checks that `path` names a figure file: `.svg`, or `.png` for the same
/// picture rendered (see [`write_figure`]).
pub(crate) fn check_figure_path(flag: &str, path: &Path) -> Result<(), InputError> {
    match extension(path).as_deref() {
        Some("svg" | "png") => Ok(()),
        _ => Err(InputError::new(
            flag,
            path.display(),
            "must end in .svg or .png",
        )),
    }
}

fn extension(path: &Path) -> Option<String> {
    path.extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
}

/// Writes a figure to `path`: the SVG text as it is, or, when `path` ends
/// in `.png`, that SVG rendered at 2 pixels per SVG pixel.
pub(crate) fn write_figure(path: &Path, svg: &str) -> Result<(), CliError> {
    if extension(path).as_deref() == Some("png") {
        let png = svg_to_png(svg).map_err(|e| plot_error(e, path))?;
        write_bytes(path, &png)
    } else {
        write_file(path, svg)
    }
}

/// A drawing failure as the command's error: bad input stays bad input
/// (exit 2); a backend failure counts as failing to write `path` (exit 1).
pub(crate) fn plot_error(e: PlotError, path: &Path) -> CliError {
    match e {
        PlotError::Input(i) => i.into(),
        PlotError::Draw(msg) => CliError::Io {
            path: path.display().to_string(),
            source: std::io::Error::other(msg),
        },
    }
}
