//! The `softgrasp` command line: parses the arguments and hands them to the
//! subcommand.
//!
//! Bad input (a scene, an argument, a data file) prints one line,
//! `error: <field> = <value>: <what is allowed>`, on stderr and exits with
//! code 2; an unknown option or subcommand keeps clap's "did you mean" tip
//! and names the help to read. Failing to write an output exits with code 1.
//! Results outside the model's validity and implausible input print
//! `warning: ...` lines on stderr and leave the exit code alone.

use crate::cmd::atlas::AtlasArgs;
use crate::cmd::balance::BalanceArgs;
use crate::cmd::bench::BenchArgs;
use crate::cmd::check::CheckArgs;
use crate::cmd::demo::DemoArgs;
use crate::cmd::fit::FitArgs;
use crate::cmd::paper::PaperArgs;
use crate::cmd::plot::PlotArgs;
use crate::cmd::simulate::SimulateArgs;
use crate::cmd::sweep::SweepArgs;
use crate::cmd::template::TemplateArgs;
use crate::cmd::{atlas, balance, bench, check, demo, fit, paper, plot, simulate, sweep, template};
use crate::error::CliError;
use crate::output::write_stdout;
use clap::{Parser, Subcommand};
use std::ffi::OsString;
use std::io::Write;
use std::process::ExitCode;

/// Moment stability of objects grasped by soft fingertips.
#[derive(Debug, Parser)]
#[command(name = "softgrasp", version, about, long_about = None)]
struct Cli {
    /// What to do.
    #[command(subcommand)]
    command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
enum Command {
    /// Reproduce the paper's three examples: derived quantities and verdicts on
    /// stdout; sweep tables (CSV) and report.md, which compares each claim of
    /// section IV with the equations, in --out.
    Paper(PaperArgs),
    /// Tabulate M, M_r, M_phi, M_h and each contact's state over a grid of theta.
    Sweep(SweepArgs),
    /// Every condition and verdict of a scene, in words and numbers. Says first
    /// whether theta = 0 is an equilibrium; when M(0) != 0, gives theta* where
    /// M = 0, with K, the period and the verdicts about it.
    Check(CheckArgs),
    /// Rotate the object in Rapier with the soft-finger plugin and compare the
    /// torque it gets with M(theta). The object's translation is locked.
    Simulate(SimulateArgs),
    /// Measure the speed figures: M(theta) per evaluation, the parallel sweep
    /// and atlas, soft against rigid grasps in Rapier for 1 to 1000 grasps,
    /// and a soft against a rigid grasp in a 60 Hz game world with 0 and 200
    /// other bodies, beside the CPU and a clock gauge, and say which
    /// performance targets they meet (progress on standard error).
    Bench(BenchArgs),
    /// Draw a figure as SVG or PNG: moments, forces, the scene or a release run.
    Plot(PlotArgs),
    /// Map which stability criteria hold for a symmetric two-finger grasp
    /// over contact height l and half width h (SVG, optional CSV).
    Atlas(AtlasArgs),
    /// Run a demonstration scene (`gripper`).
    Demo(DemoArgs),
    /// Fit k_r and k_phi to measured forces (Appendix B), with their standard
    /// errors; needs the fingertip radius (--radius or --scene).
    Fit(FitArgs),
    /// Solve the preloads that make (15)-(16) hold with the object's weight at
    /// theta = 0 and write the balanced scene: the first contact's delta_r0
    /// (the grip) stays; the other delta_r0 and every delta_phi0_deg are
    /// solved (three or more contacts: the least change from the given ones).
    /// Prints the residual force [N] and moment [N*mm]; exits 2 naming the
    /// contact when no balanced preload exists.
    Balance(BalanceArgs),
    /// Print a scene file to edit, every field commented with its unit
    /// (`softgrasp template > my.json`).
    Template(TemplateArgs),
}

/// Runs the command line `args` (program name first); returns the exit code.
pub fn run<I, T>(args: I) -> ExitCode
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    let cli = match Cli::try_parse_from(args) {
        Ok(c) => c,
        Err(e) => return parse_failure(&e),
    };
    let mut stdout = std::io::stdout().lock();
    match execute(&cli.command).and_then(|text| write_stdout(&mut stdout, &text)) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            let _ = stdout.flush();
            eprintln!("error: {e}");
            ExitCode::from(e.code())
        }
    }
}

/// Help and version go to stdout as clap writes them; every other parse
/// error becomes one line on stderr with exit code 2.
fn parse_failure(e: &clap::Error) -> ExitCode {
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
    eprintln!("{}", one_line_with_tip(e));
    ExitCode::from(2)
}

/// [`one_line`] of clap's message; for an unknown argument or subcommand
/// also clap's "did you mean" tip and where the help is, so that cutting the
/// message to one line keeps what helps the user most.
fn one_line_with_tip(e: &clap::Error) -> String {
    use clap::error::{ContextKind, ContextValue, ErrorKind};
    let rendered = e.render().to_string();
    let first = one_line(&rendered);
    if !matches!(
        e.kind(),
        ErrorKind::UnknownArgument | ErrorKind::InvalidSubcommand
    ) {
        return first;
    }
    let first = first.strip_suffix(" found").unwrap_or(&first).to_string();
    let suggested = [ContextKind::SuggestedArg, ContextKind::SuggestedSubcommand]
        .into_iter()
        .find_map(|k| match e.get(k) {
            Some(ContextValue::String(s)) => Some(s.clone()),
            Some(ContextValue::Strings(v)) if !v.is_empty() => Some(v.join("' or '")),
            _ => None,
        });
    let tip = suggested
        .map(|s| format!(" (did you mean '{s}'?)"))
        .unwrap_or_default();
    format!("{first}{tip}; see '{} --help'", usage_command(&rendered))
}

/// The command path of clap's usage line (`softgrasp check`), or
/// `softgrasp`.
fn usage_command(rendered: &str) -> String {
    rendered
        .lines()
        .find_map(|l| l.trim().strip_prefix("Usage: "))
        .map(|u| {
            u.split_whitespace()
                .take_while(|w| !w.starts_with(['<', '[', '-']))
                .collect::<Vec<_>>()
                .join(" ")
        })
        .filter(|c| !c.is_empty())
        .unwrap_or_else(|| "softgrasp".to_string())
}

/// clap's message up to its first blank line, joined into one line.
fn one_line(msg: &str) -> String {
    msg.lines()
        .take_while(|l| !l.trim().is_empty())
        .map(str::trim)
        .collect::<Vec<_>>()
        .join(" ")
}

/// Runs one subcommand; returns its text for standard output.
fn execute(command: &Command) -> Result<String, CliError> {
    match command {
        Command::Paper(a) => paper::run(a),
        Command::Sweep(a) => sweep::run(a),
        Command::Check(a) => check::run(a),
        Command::Simulate(a) => simulate::run(a),
        Command::Bench(a) => bench::run(a),
        Command::Plot(a) => plot::run(a),
        Command::Atlas(a) => atlas::run(a),
        Command::Demo(a) => demo::run(a),
        Command::Fit(a) => fit::run(a),
        Command::Balance(a) => balance::run(a),
        Command::Template(a) => template::run(a),
    }
}
