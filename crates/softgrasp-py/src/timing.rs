//! The Rust API's own time for the values of `Scene.moments`, so that the
//! bindings' overhead can be measured against it in one process.

use crate::convert::{array_like, finite_values, value_error};
use crate::moments::{CONTACT_KEYS, GRASP_KEYS};
use crate::scene::PyScene;
use numpy::{PyArray1, PyArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use softgrasp_model::{Regime, hard};
use std::hint::black_box;
use std::sync::Arc;
use std::time::Instant;

/// Seconds the Rust API takes on one thread for every θ [rad] of
/// `theta_rad`, the interpreter released. `what = "state"`: `Grasp::state`
/// and `hard::moment` per angle, the values `Scene.moments` returns, kept
/// in preallocated columns; `what = "moment"`: `Grasp::moment` alone, the
/// call `softgrasp bench` times for its M(θ) figure.
#[pyfunction]
#[pyo3(name = "_rust_api_seconds", signature = (scene, theta_rad, what = "state"))]
pub fn rust_api_seconds(
    py: Python<'_>,
    scene: &PyScene,
    theta_rad: &Bound<'_, PyAny>,
    what: &str,
) -> PyResult<f64> {
    let array = array_like(theta_rad, "theta_rad", "rad")?;
    let theta = finite_values(&array, "theta_rad", "rad").map_err(value_error)?;
    let values: &[f64] = &theta.values;
    let s = Arc::clone(&scene.scene);
    match what {
        "state" => Ok(py.detach(|| state_seconds(&s, values))),
        "moment" => Ok(py.detach(|| moment_seconds(&s, values))),
        _ => Err(PyValueError::new_err(format!(
            "what = {what}: must be \"state\" or \"moment\""
        ))),
    }
}

/// The values of `Scene.moments` by the plain route, [`Grasp::state`]
/// (which allocates its contacts) and [`hard::moment`] at each angle:
/// M, M_r, M_φ, M_h (4 n), valid (n), δ_r, δ_φ, φ, F_r, F_φ (5 k n,
/// contact-major), as `Scene.moments` orders them.
///
/// [`Grasp::state`]: softgrasp_model::Grasp::state
fn reference_columns(
    scene: &softgrasp_model::Scene,
    theta: &[f64],
) -> (Vec<f64>, Vec<bool>, Vec<f64>) {
    let grasp = scene.grasp();
    let n = theta.len();
    let k = grasp.contacts().len();
    let hard_contacts = grasp.hard_contacts();
    let mut m = vec![0.0; 4 * n];
    let mut valid = vec![false; n];
    let mut contact = vec![0.0; 5 * k * n];
    for (j, &th) in theta.iter().enumerate() {
        let st = grasp.state(black_box(th));
        let mm = st.moments;
        m[j] = mm.map_or(f64::NAN, |x| x.m);
        m[n + j] = mm.map_or(f64::NAN, |x| x.m_r);
        m[2 * n + j] = mm.map_or(f64::NAN, |x| x.m_phi);
        m[3 * n + j] = hard::moment(&hard_contacts, th);
        valid[j] = st.valid;
        for (i, c) in st.contacts.iter().enumerate() {
            let at = i * n + j;
            contact[at] = c.delta_r;
            contact[k * n + at] = c.delta_phi.unwrap_or(f64::NAN);
            contact[2 * k * n + at] = c.phi.unwrap_or(f64::NAN);
            contact[3 * k * n + at] = if c.regime == Regime::CentreInside {
                f64::NAN
            } else {
                c.f_r
            };
            contact[4 * k * n + at] = c.f_phi.unwrap_or(f64::NAN);
        }
    }
    (m, valid, contact)
}

fn state_seconds(scene: &softgrasp_model::Scene, theta: &[f64]) -> f64 {
    let t0 = Instant::now();
    black_box(reference_columns(scene, theta));
    t0.elapsed().as_secs_f64()
}

/// `Scene.moments`'s values by the plain route of [`reference_columns`],
/// for the test that the chunked evaluation equals it bit for bit:
/// {"M", "M_r", "M_phi", "M_h", "valid"} of shape (n,) and the per-contact
/// keys of shape (k, n), for a one-dimensional `theta_rad` [rad].
#[pyfunction]
#[pyo3(name = "_moments_by_state")]
pub fn moments_by_state<'py>(
    py: Python<'py>,
    scene: &PyScene,
    theta_rad: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyDict>> {
    let array = array_like(theta_rad, "theta_rad", "rad")?;
    let theta = finite_values(&array, "theta_rad", "rad").map_err(value_error)?;
    let n = theta.values.len();
    let k = scene.scene.contacts.len();
    let (m, valid, contact) = reference_columns(&scene.scene, &theta.values);
    let out = PyDict::new(py);
    for (q, key) in GRASP_KEYS.iter().enumerate() {
        out.set_item(key, PyArray1::from_slice(py, &m[q * n..(q + 1) * n]))?;
    }
    out.set_item("valid", PyArray1::from_vec(py, valid))?;
    for (q, key) in CONTACT_KEYS.iter().enumerate() {
        let column = &contact[q * k * n..(q + 1) * k * n];
        out.set_item(key, PyArray1::from_slice(py, column).reshape([k, n])?)?;
    }
    Ok(out)
}

fn moment_seconds(scene: &softgrasp_model::Scene, theta: &[f64]) -> f64 {
    let grasp = scene.grasp();
    let t0 = Instant::now();
    let out: Vec<f64> = theta
        .iter()
        .map(|&th| grasp.moment(black_box(th)).unwrap_or(f64::NAN))
        .collect();
    black_box(&out);
    t0.elapsed().as_secs_f64()
}
