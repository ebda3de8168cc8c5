//! `softgrasp check`: every condition and verdict of a scene.

use super::common::{ReportFormat, SceneSource};
use crate::describe;
use crate::error::CliError;
use clap::Args;

/// Arguments of `softgrasp check`.
#[derive(Debug, Args)]
pub(crate) struct CheckArgs {
    #[command(flatten)]
    source: SceneSource,
    /// text or json.
    #[arg(long, value_enum, default_value_t = ReportFormat::Text)]
    format: ReportFormat,
}

/// The verdicts, as text for standard output. The text and the JSON say
/// first whether θ = 0 is an equilibrium (`in_equilibrium`, and
/// `equilibrium_theta_deg`, θ* where M = 0).
pub(crate) fn run(a: &CheckArgs) -> Result<String, CliError> {
    let scene = a.source.load()?;
    Ok(match a.format {
        ReportFormat::Text => describe::check_text(&scene),
        ReportFormat::Json => format!(
            "{}\n",
            serde_json::to_string_pretty(&describe::check_json(&scene)).unwrap_or_default()
        ),
    })
}
