//! The `softgrasp` command line.
//!
//! Bad input (a scene, an argument, a data file) prints one line,
//! `error: <field> = <value>: <what is allowed>`, on stderr and exits with
//! code 2. Failing to write an output exits with code 1.

use crate::describe;
use crate::report;
use crate::sweep;
use crate::theta::ThetaRange;
use clap::{Args, Parser, Subcommand, ValueEnum};
use softgrasp_model::fit::{Sample, fit_stiffness};
use softgrasp_model::{InputError, Scene};
use std::ffi::OsString;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Moment stability of objects grasped by soft fingertips.
#[derive(Debug, Parser)]
#[command(name = "softgrasp", version, about, long_about = None)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// Where a scene comes from.
#[derive(Debug, Args)]
#[group(required = true, multiple = false)]
pub struct SceneSource {
    /// A scene file (JSON; mm, N, kg, N/mm^2, degrees).
    #[arg(long, value_name = "FILE")]
    pub scene: Option<PathBuf>,
    /// A built-in scene: ex1, ex2 or ex3 (the paper's examples 1-3).
    #[arg(long, value_name = "NAME")]
    pub preset: Option<String>,
}

impl SceneSource {
    /// Loads and validates the scene.
    pub fn load(&self) -> Result<Scene, InputError> {
        match (&self.scene, &self.preset) {
            (Some(p), _) => Scene::load(p),
            (None, Some(n)) => Scene::preset(n),
            (None, None) => Err(InputError::new(
                "--scene",
                "",
                "give --scene FILE or --preset NAME",
            )),
        }
    }
}

/// Output format of tables.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum TableFormat {
    /// Comma-separated values with a header line.
    Csv,
    /// A JSON document.
    Json,
}

/// What `simulate` does.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum SimMode {
    /// Quasi-static rotation through a grid of theta.
    Sweep,
    /// Free rotation from theta = 0 with an initial angular velocity.
    Release,
}

/// Output format of verdicts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ReportFormat {
    /// Sentences with numbers.
    Text,
    /// The full report as JSON.
    Json,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Reproduce the paper's three examples: derived quantities and verdicts on
    /// stdout; sweep tables (CSV) and report.md, which compares each claim of
    /// section IV with the equations, in --out.
    Paper {
        /// Directory for the sweep tables and report.md (created if missing).
        #[arg(long, value_name = "DIR", default_value = "out/paper")]
        out: PathBuf,
    },
    /// Tabulate M, M_r, M_phi, M_h and each contact's state over a grid of theta.
    Sweep {
        #[command(flatten)]
        source: SceneSource,
        /// The grid START:STOP:STEP in degrees, e.g. -2:2:0.1 (inclusive).
        #[arg(
            long = "theta-deg",
            value_name = "START:STOP:STEP",
            allow_hyphen_values = true
        )]
        theta_deg: String,
        /// csv (header theta_deg,M,M_r,M_phi,M_h,valid,delta_r1,...) or json.
        #[arg(long, value_enum, default_value_t = TableFormat::Csv)]
        format: TableFormat,
    },
    /// Every condition and verdict of a scene, in words and numbers.
    Check {
        #[command(flatten)]
        source: SceneSource,
        /// text or json.
        #[arg(long, value_enum, default_value_t = ReportFormat::Text)]
        format: ReportFormat,
    },
    /// Rotate the object in Rapier with the soft-finger plugin and compare the
    /// torque it gets with M(theta). The object's translation is locked.
    Simulate {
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
        /// Time step \[s\]. The contact is stiff (example 1 rings at 37 Hz); 1e-4 s keeps torque and period errors below 1e-4.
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
    },
    /// Measure the speed figures: M(theta) per evaluation, the parallel sweep
    /// and atlas, and soft against rigid grasps in Rapier for 1 to 1000
    /// grasps, beside the CPU and a clock gauge, and say which performance
    /// targets they meet (progress on standard error).
    Bench {
        /// Print the figures as JSON.
        #[arg(long)]
        json: bool,
        /// Fewer repetitions: done in under 20 s.
        #[arg(long)]
        quick: bool,
        /// Full runs, 1 to 100: each figure is then the median of N runs
        /// (the targets are for medians).
        #[arg(
            long,
            value_name = "N",
            default_value_t = 1,
            allow_hyphen_values = true
        )]
        runs: i64,
    },
    /// Draw a figure of the paper as SVG: moments, forces or the scene.
    Plot(crate::plot::PlotArgs),
    /// Map which stability criteria hold for a symmetric two-finger grasp
    /// over contact height l and half width h (SVG, optional CSV).
    Atlas(crate::atlas::AtlasArgs),
    /// Run a demonstration scene (`gripper`).
    Demo(crate::gripper::DemoArgs),
    /// Fit k_r and k_phi to measured forces (Appendix B).
    Fit {
        /// CSV with the header delta_r,phi_deg,delta_phi_deg,F_r,F_phi (mm, deg, deg, N, N).
        #[arg(long, value_name = "FILE.csv")]
        data: PathBuf,
        /// Fingertip radius r \[mm\].
        #[arg(
            long,
            value_name = "MM",
            default_value_t = 10.0,
            allow_hyphen_values = true
        )]
        radius: f64,
        /// text or json.
        #[arg(long, value_enum, default_value_t = ReportFormat::Text)]
        format: ReportFormat,
    },
}

/// What can go wrong in a command.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// Bad input: exit code 2.
    #[error("{0}")]
    Input(#[from] InputError),
    /// An output could not be written: exit code 1.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// Why.
        source: std::io::Error,
    },
}

impl CliError {
    /// The exit code: 2 for bad input, 1 otherwise.
    #[must_use]
    pub fn code(&self) -> u8 {
        match self {
            CliError::Input(_) => 2,
            CliError::Io { .. } => 1,
        }
    }
}

/// Writes `text` to `path`, creating parent directories.
pub fn write_file(path: &Path, text: &str) -> Result<(), CliError> {
    let io = |source| CliError::Io {
        path: path.display().to_string(),
        source,
    };
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(io)?;
    }
    std::fs::write(path, text).map_err(io)
}

/// Runs the command line `args` (program name first); returns the exit code.
pub fn run<I, T>(args: I) -> ExitCode
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    let cli = match Cli::try_parse_from(args) {
        Ok(c) => c,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(
                e.kind(),
                ErrorKind::DisplayHelp
                    | ErrorKind::DisplayVersion
                    | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
            ) {
                let _ = e.print();
                return if e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand {
                    ExitCode::from(2)
                } else {
                    ExitCode::SUCCESS
                };
            }
            eprintln!("{}", one_line(&e.render().to_string()));
            return ExitCode::from(2);
        }
    };
    let mut stdout = std::io::stdout().lock();
    match execute(&cli.command, &mut stdout) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            let _ = stdout.flush();
            eprintln!("error: {e}");
            ExitCode::from(e.code())
        }
    }
}

/// clap's message up to its first blank line, joined into one line.
fn one_line(msg: &str) -> String {
    msg.lines()
        .take_while(|l| !l.trim().is_empty())
        .map(str::trim)
        .collect::<Vec<_>>()
        .join(" ")
}

fn emit(out: &mut dyn Write, text: &str) -> Result<(), CliError> {
    out.write_all(text.as_bytes())
        .map_err(|source| CliError::Io {
            path: "stdout".to_string(),
            source,
        })
}

/// Runs one subcommand, writing its main output to `out`.
pub fn execute(command: &Command, out: &mut dyn Write) -> Result<(), CliError> {
    match command {
        Command::Paper { out: dir } => report::run_paper(dir, out),
        Command::Sweep {
            source,
            theta_deg,
            format,
        } => {
            let range = ThetaRange::parse("--theta-deg", theta_deg)?;
            let scene = source.load()?;
            let rows = sweep::rows(scene.grasp(), &range.values());
            let text = match format {
                TableFormat::Csv => sweep::to_csv(&rows, scene.contacts.len()),
                TableFormat::Json => format!("{}\n", sweep::to_json(&scene.name, &rows)),
            };
            emit(out, &text)
        }
        Command::Check { source, format } => {
            let scene = source.load()?;
            let text = match format {
                ReportFormat::Text => describe::check_text(&scene),
                ReportFormat::Json => {
                    let rep = describe::report_of(&scene);
                    let v = serde_json::json!({
                        "scene": scene.name,
                        "beta_deg": scene.grasp().contacts().iter().map(|c| c.beta().to_degrees()).collect::<Vec<_>>(),
                        "L_mm": scene.grasp().contacts().iter().map(|c| c.big_l()).collect::<Vec<_>>(),
                        "report": rep,
                    });
                    format!("{}\n", serde_json::to_string_pretty(&v).unwrap_or_default())
                }
            };
            emit(out, &text)
        }
        Command::Simulate {
            source,
            mode,
            theta_deg,
            dt,
            omega0,
            duration,
            series,
            format,
        } => match mode {
            SimMode::Sweep => {
                let grid = theta_deg.as_deref().ok_or_else(|| {
                    InputError::new(
                        "--theta-deg",
                        "",
                        "missing: --mode sweep needs --theta-deg START:STOP:STEP",
                    )
                })?;
                let range = ThetaRange::parse("--theta-deg", grid)?;
                if let Some(p) = series {
                    return Err(
                        InputError::new("--series", p.display(), "is for --mode release").into(),
                    );
                }
                if omega0.is_some() || duration.is_some() {
                    return Err(InputError::new(
                        if omega0.is_some() {
                            "--omega0"
                        } else {
                            "--duration"
                        },
                        "",
                        "is for --mode release",
                    )
                    .into());
                }
                let scene = source.load()?;
                let points = crate::simulate::quasi_static_sweep(&scene, &range.values(), *dt)?;
                let text = match format.unwrap_or(TableFormat::Csv) {
                    TableFormat::Csv => crate::simulate::sweep_csv(&points),
                    TableFormat::Json => format!(
                        "{}\n",
                        crate::simulate::sweep_json(&scene.name, *dt, &points)
                    ),
                };
                emit(out, &text)
            }
            SimMode::Release => {
                let omega0 = omega0.ok_or_else(|| {
                    InputError::new(
                        "--omega0",
                        "",
                        "missing: --mode release needs --omega0 RAD_PER_S",
                    )
                })?;
                let duration = duration.ok_or_else(|| {
                    InputError::new(
                        "--duration",
                        "",
                        "missing: --mode release needs --duration S",
                    )
                })?;
                if *format == Some(TableFormat::Csv) {
                    return Err(InputError::new(
                        "--format",
                        "csv",
                        "--mode release prints json; the series goes to --series FILE.csv",
                    )
                    .into());
                }
                if let Some(t) = theta_deg {
                    return Err(InputError::new("--theta-deg", t, "is for --mode sweep").into());
                }
                let scene = source.load()?;
                let run = crate::simulate::release(&scene, omega0, duration, *dt)?;
                if let Some(p) = series {
                    write_file(p, &crate::simulate::series_csv(&run))?;
                }
                emit(
                    out,
                    &format!(
                        "{}\n",
                        serde_json::to_string_pretty(&crate::simulate::release_json(
                            &scene.name,
                            omega0,
                            *dt,
                            &run
                        ))
                        .unwrap_or_default()
                    ),
                )
            }
        },
        Command::Bench { json, quick, runs } => {
            if !(1..=crate::bench::MAX_RUNS).contains(runs) {
                return Err(InputError::new(
                    "--runs",
                    runs,
                    format!("must be a whole number in [1, {}]", crate::bench::MAX_RUNS),
                )
                .into());
            }
            // Progress on standard error (a full run takes about a minute),
            // the figures on standard output.
            let t0 = std::time::Instant::now();
            let rep = crate::bench::run_many(*quick, *runs as usize, &mut |stage| {
                eprintln!("bench [{:.0} s]: {stage}", t0.elapsed().as_secs_f64());
            });
            let text = if *json {
                format!("{}\n", crate::bench::json(&rep))
            } else {
                crate::bench::text(&rep)
            };
            emit(out, &text)
        }
        Command::Plot(a) => crate::plot::run(a, out),
        Command::Atlas(a) => crate::atlas::run(a, out),
        Command::Demo(a) => crate::gripper::run(a, out),
        Command::Fit {
            data,
            radius,
            format,
        } => {
            let (samples, lines) = read_samples_with_lines(data)?;
            let fit = fit_stiffness(&samples, *radius).map_err(|e| {
                if e.field == "radius" {
                    InputError {
                        field: "--radius".into(),
                        ..e
                    }
                } else if let Some(line) = sample_line(&e.field, &lines) {
                    // data[i] is the i-th sample; say where it is in the file.
                    InputError {
                        allowed: format!("{} (--data line {line})", e.allowed),
                        ..e
                    }
                } else {
                    e
                }
            })?;
            let text = match format {
                ReportFormat::Json => format!(
                    "{}\n",
                    serde_json::to_string_pretty(&fit).unwrap_or_default()
                ),
                ReportFormat::Text => format!(
                    "{} samples, fingertip radius {} mm\n\
                     k_r   = {} N/mm^2  (13)  residual RMS {} N, R^2 = {}\n\
                     k_phi = {} N/mm^2  (14)  residual RMS {} N, R^2 = {}\n",
                    fit.samples,
                    radius,
                    crate::output::sig(fit.radial.k, 6),
                    crate::output::sig(fit.radial.rms, 4),
                    crate::output::sig(fit.radial.r2, 6),
                    crate::output::sig(fit.shear.k, 6),
                    crate::output::sig(fit.shear.rms, 4),
                    crate::output::sig(fit.shear.r2, 6),
                ),
            };
            emit(out, &text)
        }
    }
}

/// The columns of a fit data file.
pub const FIT_COLUMNS: [&str; 5] = ["delta_r", "phi_deg", "delta_phi_deg", "F_r", "F_phi"];

/// The file line of the sample that a fit error's field `data[i]...` names.
fn sample_line(field: &str, lines: &[usize]) -> Option<usize> {
    let i: usize = field
        .strip_prefix("data[")?
        .split(']')
        .next()?
        .parse()
        .ok()?;
    lines.get(i).copied()
}

/// Reads the samples of `softgrasp fit --data`.
pub fn read_samples(path: &Path) -> Result<Vec<Sample>, InputError> {
    read_samples_with_lines(path).map(|(s, _)| s)
}

/// [`read_samples`], with the file line (from 1) of each sample.
pub fn read_samples_with_lines(path: &Path) -> Result<(Vec<Sample>, Vec<usize>), InputError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| InputError::new("--data", path.display(), format!("cannot be read: {e}")))?;
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
    let (_, header) = lines.next().ok_or_else(|| {
        InputError::new(
            "--data",
            path.display(),
            format!("is empty; it needs the header {}", FIT_COLUMNS.join(",")),
        )
    })?;
    let names: Vec<&str> = header.split(',').map(str::trim).collect();
    let mut index = [0usize; 5];
    for (k, want) in FIT_COLUMNS.iter().enumerate() {
        index[k] = names.iter().position(|n| n == want).ok_or_else(|| {
            InputError::new(
                "--data",
                path.display(),
                format!(
                    "has no column '{want}'; the header must name {}",
                    FIT_COLUMNS.join(",")
                ),
            )
        })?;
    }
    let mut samples = Vec::new();
    let mut at = Vec::new();
    for (lineno, line) in lines {
        let cells: Vec<&str> = line.split(',').map(str::trim).collect();
        let mut v = [0.0; 5];
        for (k, &col) in index.iter().enumerate() {
            let raw = cells.get(col).copied().unwrap_or("");
            v[k] = raw
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| {
                    InputError::new(
                        format!("--data line {}, column {}", lineno + 1, FIT_COLUMNS[k]),
                        if raw.is_empty() { "(empty)" } else { raw },
                        "must be a finite number",
                    )
                })?;
        }
        samples.push(Sample {
            delta_r: v[0],
            phi: v[1].to_radians(),
            delta_phi: v[2].to_radians(),
            f_r: v[3],
            f_phi: v[4],
        });
        at.push(lineno + 1);
    }
    Ok((samples, at))
}
