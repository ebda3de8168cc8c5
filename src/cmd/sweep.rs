//! `softgrasp sweep`: the closed-form model tabulated over a grid of θ.

use super::common::{SceneSource, TableFormat};
use crate::error::CliError;
use crate::sweep;
use crate::theta::ThetaRange;
use clap::Args;

/// Arguments of `softgrasp sweep`.
#[derive(Debug, Args)]
pub(crate) struct SweepArgs {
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
}

/// The table, as text for standard output; a grid past the valid range or a
/// friction cone violated on it is warned about on standard error.
pub(crate) fn run(a: &SweepArgs) -> Result<String, CliError> {
    let range = ThetaRange::parse("--theta-deg", &a.theta_deg)?;
    let scene = a.source.load()?;
    let thetas = range.values();
    crate::warnings::emit(&crate::warnings::sweep(scene.grasp(), &thetas));
    let rows = sweep::rows(scene.grasp(), &thetas);
    Ok(match a.format {
        TableFormat::Csv => sweep::to_csv(&rows, scene.contacts.len()),
        TableFormat::Json => format!("{}\n", sweep::to_json(&scene.name, &rows)),
    })
}
