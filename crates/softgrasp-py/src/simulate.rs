//! `simulate_sweep` and `simulate_release`: the paper's rotation
//! experiments in Rapier with the soft-finger plugin, as numpy series.

use crate::backend;
use crate::convert::{array_like, finite_values, json_to_py, value_error, warn_lines};
use crate::scene::PyScene;
use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::sync::Arc;

/// Turns the object quasi-statically through each θ [deg] of `theta_deg`
/// (any shape) in Rapier and measures the torque on it, with time step
/// `dt` [s]. Arrays of the shape of `theta_deg`: `theta_deg`,
/// `torque_sim` [N·mm] (I Δω / dt), `torque_reported` [N·mm] (the
/// plugin's sum), `M_model` [N·mm] (the closed form; NaN where undefined)
/// and `error` = torque_sim − M_model [N·mm].
#[pyfunction]
#[pyo3(signature = (scene, theta_deg, dt = 1e-4))]
pub fn simulate_sweep<'py>(
    py: Python<'py>,
    scene: &PyScene,
    theta_deg: &Bound<'py, PyAny>,
    dt: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let array = array_like(theta_deg, "theta_deg", "deg")?;
    let theta = finite_values(&array, "theta_deg", "deg").map_err(value_error)?;
    let s = Arc::clone(&scene.scene);
    let values: &[f64] = &theta.values;
    let points = py
        .detach(|| backend::simulated_sweep(&s, values, dt))
        .map_err(value_error)?;
    warn_lines(py, &backend::sweep_warnings(&s, values, dt))?;
    let out = PyDict::new(py);
    let shape = theta.shape.as_slice();
    let column =
        |f: &dyn Fn(&backend::SweepPoint) -> f64| -> Vec<f64> { points.iter().map(f).collect() };
    let nan = f64::NAN;
    let cols: [(&str, Vec<f64>); 5] = [
        ("theta_deg", column(&|p| p.theta_deg)),
        ("torque_sim", column(&|p| p.torque_sim)),
        ("torque_reported", column(&|p| p.torque_reported)),
        ("M_model", column(&|p| p.m_model.unwrap_or(nan))),
        ("error", column(&|p| p.error().unwrap_or(nan))),
    ];
    for (key, v) in cols {
        out.set_item(key, PyArray1::from_vec(py, v).reshape(shape)?)?;
    }
    Ok(out)
}

/// Releases the object at θ = 0 with angular velocity `omega0` [rad/s],
/// translation locked, for `duration` [s] in steps of `dt` [s]. One value
/// per step: `t` [s], `theta_deg` [deg], `omega` [rad/s] (each at the
/// step's start), `torque_sim` [N·mm] and `M_model` [N·mm] (NaN where
/// undefined); `summary` is the document `softgrasp simulate --mode
/// release` prints (period, predicted period, θ range, energy drift, …).
#[pyfunction]
#[pyo3(signature = (scene, omega0, duration, dt = 1e-4))]
pub fn simulate_release<'py>(
    py: Python<'py>,
    scene: &PyScene,
    omega0: f64,
    duration: f64,
    dt: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let s = Arc::clone(&scene.scene);
    let run = py
        .detach(|| backend::simulated_release(&s, omega0, duration, dt))
        .map_err(value_error)?;
    warn_lines(py, &backend::release_warnings(&s, &run, dt))?;
    let out = PyDict::new(py);
    let series = &run.series;
    let cols: [(&str, Vec<f64>); 5] = [
        ("t", series.iter().map(|x| x.t).collect()),
        ("theta_deg", series.iter().map(|x| x.theta_deg).collect()),
        ("omega", series.iter().map(|x| x.omega).collect()),
        ("torque_sim", series.iter().map(|x| x.torque_sim).collect()),
        (
            "M_model",
            series
                .iter()
                .map(|x| x.m_model.unwrap_or(f64::NAN))
                .collect(),
        ),
    ];
    for (key, v) in cols {
        out.set_item(key, PyArray1::from_vec(py, v))?;
    }
    let summary = backend::release_json(&scene.scene, omega0, dt, &run);
    out.set_item("summary", json_to_py(py, &summary)?)?;
    Ok(out)
}
