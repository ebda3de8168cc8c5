//! `softgrasp bench`: the speed figures measured on this machine, beside
//! the performance targets.

use crate::bench;
use crate::error::CliError;
use clap::Args;
use softgrasp_model::InputError;

/// Arguments of `softgrasp bench`.
#[derive(Debug, Args)]
pub(crate) struct BenchArgs {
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
}

/// The figures, as text for standard output; progress goes to standard
/// error as it happens, since a full run takes about a minute.
pub(crate) fn run(a: &BenchArgs) -> Result<String, CliError> {
    if !(1..=bench::MAX_RUNS).contains(&a.runs) {
        return Err(InputError::new(
            "--runs",
            a.runs,
            format!("must be a whole number in [1, {}]", bench::MAX_RUNS),
        )
        .into());
    }
    let t0 = std::time::Instant::now();
    let rep = bench::run_many(a.quick, a.runs as usize, &mut |stage| {
        eprintln!("bench [{:.0} s]: {stage}", t0.elapsed().as_secs_f64());
    });
    Ok(if a.json {
        format!("{}\n", bench::json(&rep))
    } else {
        bench::text(&rep)
    })
}
