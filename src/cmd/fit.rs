//! `softgrasp fit`: k_r and k_φ fitted to measured forces (Appendix B).

use super::common::ReportFormat;
use crate::error::CliError;
use crate::fit_data::read_samples_with_lines;
use crate::number::sig;
use clap::Args;
use softgrasp_model::InputError;
use softgrasp_model::fit::fit_stiffness;
use std::path::PathBuf;

/// Arguments of `softgrasp fit`.
#[derive(Debug, Args)]
pub(crate) struct FitArgs {
    /// CSV with the header delta_r,phi_deg,delta_phi_deg,F_r,F_phi (mm, deg, deg, N, N).
    #[arg(long, value_name = "FILE.csv")]
    data: PathBuf,
    /// Fingertip radius r \[mm\] (required unless --scene gives it): (14)
    /// scales with r^3, so a wrong radius biases k_phi without lowering R^2.
    #[arg(long, value_name = "MM", allow_hyphen_values = true)]
    radius: Option<f64>,
    /// A scene file whose fingertip radius the fit takes (every contact's
    /// fingertip must have the same radius); --radius wins when both are given.
    #[arg(long, value_name = "FILE")]
    scene: Option<PathBuf>,
    /// text or json.
    #[arg(long, value_enum, default_value_t = ReportFormat::Text)]
    format: ReportFormat,
}

/// The fitted coefficients, as text for standard output.
pub(crate) fn run(a: &FitArgs) -> Result<String, CliError> {
    let radius = radius(a)?;
    let (samples, lines) = read_samples_with_lines(&a.data)?;
    let fit = fit_stiffness(&samples, radius).map_err(|e| in_command_terms(e, &lines))?;
    crate::warnings::emit(&crate::warnings::fit(&fit));
    Ok(match a.format {
        ReportFormat::Json => format!(
            "{}\n",
            serde_json::to_string_pretty(&fit).unwrap_or_default()
        ),
        ReportFormat::Text => format!(
            "{} samples, fingertip radius {} mm\n\
             k_r   = {} N/mm^2  (13)  residual RMS {} N, R^2 = {}, standard error {} N/mm^2\n\
             k_phi = {} N/mm^2  (14)  residual RMS {} N, R^2 = {}, standard error {} N/mm^2\n",
            fit.samples,
            radius,
            sig(fit.radial.k, 6),
            sig(fit.radial.rms, 4),
            sig(fit.radial.r2, 6),
            sig(fit.radial.std_error, 3),
            sig(fit.shear.k, 6),
            sig(fit.shear.rms, 4),
            sig(fit.shear.r2, 6),
            sig(fit.shear.std_error, 3),
        ),
    })
}

/// The fingertip radius \[mm\]: --radius, else the scene's.
fn radius(a: &FitArgs) -> Result<f64, InputError> {
    if let Some(r) = a.radius {
        return Ok(r);
    }
    let Some(path) = &a.scene else {
        return Err(InputError::new(
            "--radius",
            "",
            "missing: give the fingertip radius r [mm] with --radius MM, or --scene FILE to take it from a scene",
        ));
    };
    let scene = softgrasp_model::Scene::load(path)?;
    let radii: Vec<f64> = scene.contacts.iter().map(|c| c.fingertip.radius).collect();
    match radii.split_first() {
        Some((&r, rest)) if rest.iter().all(|&x| x == r) => Ok(r),
        _ => Err(InputError::new(
            "--scene",
            path.display(),
            "has fingertips of different radii; give the measured one with --radius MM",
        )),
    }
}

/// The model's error in the command's words: its `radius` is `--radius`,
/// and its `data[i]` is told by its line in the `--data` file.
fn in_command_terms(e: InputError, lines: &[usize]) -> InputError {
    if e.field == "radius" {
        InputError {
            field: "--radius".into(),
            ..e
        }
    } else if let Some(line) = sample_line(&e.field, lines) {
        InputError {
            allowed: format!("{} (--data line {line})", e.allowed),
            ..e
        }
    } else {
        e
    }
}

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
