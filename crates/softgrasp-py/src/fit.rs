//! `fit`: the Appendix B least-squares fit of k_r and k_φ on arrays.

use crate::convert::{array_like, finite_values, json_to_py, value_error, warn_lines};
use pyo3::prelude::*;
use softgrasp_model::InputError;
use softgrasp_model::fit::{Sample, fit_stiffness};

/// Fits k_r and k_φ of (13)–(14) to measured forces, one sample per
/// element: δ_r [mm], φ [deg], δ_φ [deg], F_r [N], F_φ [N], for a fingertip
/// of radius `radius` [mm]. Returns the same document as
/// `softgrasp fit --format json`.
#[pyfunction]
#[pyo3(name = "fit", signature = (delta_r, phi_deg, delta_phi_deg, F_r, F_phi, radius))]
#[allow(non_snake_case)]
pub fn fit<'py>(
    py: Python<'py>,
    delta_r: &Bound<'py, PyAny>,
    phi_deg: &Bound<'py, PyAny>,
    delta_phi_deg: &Bound<'py, PyAny>,
    F_r: &Bound<'py, PyAny>,
    F_phi: &Bound<'py, PyAny>,
    radius: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let args = [
        ("delta_r", delta_r, "mm"),
        ("phi_deg", phi_deg, "deg"),
        ("delta_phi_deg", delta_phi_deg, "deg"),
        ("F_r", F_r, "N"),
        ("F_phi", F_phi, "N"),
    ];
    let arrays = args
        .iter()
        .map(|(name, obj, unit)| array_like(obj, name, unit))
        .collect::<PyResult<Vec<_>>>()?;
    let mut columns = Vec::with_capacity(args.len());
    for ((name, _, unit), a) in args.iter().zip(&arrays) {
        columns.push(finite_values(a, name, unit).map_err(value_error)?.values);
    }
    let n = columns[0].len();
    for ((name, _, _), c) in args.iter().zip(&columns).skip(1) {
        if c.len() != n {
            return Err(value_error(InputError::new(
                *name,
                format!("{} values", c.len()),
                format!("must hold one value per sample, as delta_r does ({n})"),
            )));
        }
    }
    let samples: Vec<Sample> = (0..n)
        .map(|i| Sample {
            delta_r: columns[0][i],
            phi: columns[1][i].to_radians(),
            delta_phi: columns[2][i].to_radians(),
            f_r: columns[3][i],
            f_phi: columns[4][i],
        })
        .collect();
    let result = fit_stiffness(&samples, radius).map_err(value_error)?;
    warn_lines(py, &crate::backend::fit_warnings(&result))?;
    let v = serde_json::to_value(result)
        .map_err(|e| value_error(InputError::new("fit", "", e.to_string())))?;
    json_to_py(py, &v)
}
