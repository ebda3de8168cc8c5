//! The `Scene` class: a validated scene, its moments over numpy arrays, its
//! valid range, stiffness and verdicts.

use crate::backend;
use crate::convert::{array_like, finite_values, json_to_py, py_to_json, value_error, warn_lines};
use crate::moments::{self, CONTACT_KEYS, GRASP_KEYS};
use numpy::{Element, IxDyn, PyArray, PyArray1, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use softgrasp_model::hard::STANDARD_GRAVITY;
use softgrasp_model::{Gravity, InputError, Scene};
use std::mem::MaybeUninit;
use std::path::PathBuf;
use std::sync::Arc;

/// A validated scene: the object, its fingertips and contacts.
///
/// Fields and units are those of a scene file (mm, N, kg, N/mm², degrees;
/// inertia in kg·mm²); the methods take and give radians.
#[pyclass(name = "Scene", module = "softgrasp", frozen)]
pub struct PyScene {
    pub(crate) scene: Arc<Scene>,
}

impl PyScene {
    /// The validated scene, or the `ValueError`; a scene that looks like a
    /// mistake (sizes in metres, an angle in radians, …) gives the
    /// `UserWarning`s the command prints for it.
    fn wrap(py: Python<'_>, scene: Result<Scene, InputError>) -> PyResult<Self> {
        let scene = scene.map_err(value_error)?;
        warn_lines(py, &backend::scene_warnings(&scene))?;
        Ok(Self {
            scene: Arc::new(scene),
        })
    }
}

/// Strips the ` (line L, column C)` that a JSON error names, which for
/// values passed from Python points into text the caller never wrote.
fn without_position(mut e: InputError) -> InputError {
    if let Some(at) = e.allowed.find(" (line ") {
        if let Some(end) = e.allowed[at..].find(')') {
            e.allowed.replace_range(at..at + end + 1, "");
        }
    }
    e
}

#[pymethods]
impl PyScene {
    /// A scene from plain Python values with the fields of a scene file.
    #[new]
    #[pyo3(signature = (object, contacts, finger = None, name = None))]
    fn new(
        py: Python<'_>,
        object: &Bound<'_, PyAny>,
        contacts: &Bound<'_, PyAny>,
        finger: Option<&Bound<'_, PyAny>>,
        name: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let mut doc = serde_json::Map::new();
        let mut put = |key: &str, v: Option<&Bound<'_, PyAny>>| -> PyResult<()> {
            if let Some(v) = v.filter(|v| !v.is_none()) {
                doc.insert(key.to_string(), py_to_json(v, key).map_err(value_error)?);
            }
            Ok(())
        };
        put("name", name)?;
        put("finger", finger)?;
        put("object", Some(object))?;
        put("contacts", Some(contacts))?;
        let text = serde_json::Value::Object(doc).to_string();
        Self::wrap(py, Scene::from_json(&text).map_err(without_position))
    }

    /// A scene from JSON text, or from the path of a scene file.
    #[staticmethod]
    fn from_json(py: Python<'_>, path_or_text: &Bound<'_, PyAny>) -> PyResult<Self> {
        if let Ok(text) = path_or_text.extract::<String>() {
            if text.trim_start().starts_with('{') {
                return Self::wrap(py, Scene::from_json(&text));
            }
        }
        let path: PathBuf = path_or_text.extract().map_err(|_| {
            value_error(InputError::new(
                "path_or_text",
                path_or_text
                    .get_type()
                    .name()
                    .map(|n| n.to_string())
                    .unwrap_or_default(),
                "must be JSON text or the path of a scene file",
            ))
        })?;
        Self::wrap(py, Scene::load(&path))
    }

    /// One of the paper's examples: "ex1", "ex2" or "ex3".
    #[staticmethod]
    fn preset(py: Python<'_>, name: &str) -> PyResult<Self> {
        Self::wrap(py, Scene::preset(name))
    }

    /// Pickles the scene as its scene file: unpickling reads it back with
    /// `Scene.from_json`, so a scene can go to multiprocessing workers.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (String,))> {
        let from_json = slf.get_type().getattr("from_json")?;
        Ok((from_json, (slf.get().to_json()?,)))
    }

    /// Two scenes are equal when their scene files are.
    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<PyScene>()
            .is_ok_and(|o| o.get().scene.spec == self.scene.spec)
    }

    /// A hash of the scene file, so that equal scenes hash alike (a Scene
    /// is immutable).
    fn __hash__(&self) -> u64 {
        use std::hash::{Hash, Hasher};
        let mut h = std::collections::hash_map::DefaultHasher::new();
        serde_json::to_string(&self.scene.spec)
            .unwrap_or_default()
            .hash(&mut h);
        h.finish()
    }

    /// The scene as a scene file (JSON text), as it was given.
    fn to_json(&self) -> PyResult<String> {
        serde_json::to_string_pretty(&self.scene.spec)
            .map_err(|e| value_error(InputError::new("scene", "", e.to_string())))
    }

    /// The scene's label.
    #[getter]
    fn name(&self) -> &str {
        &self.scene.name
    }

    /// Object mass m [kg].
    #[getter]
    fn mass(&self) -> f64 {
        self.scene.mass
    }

    /// Moment of inertia about the COM I [kg·mm²].
    #[getter]
    fn inertia(&self) -> f64 {
        self.scene.inertia
    }

    /// Number of contacts.
    #[getter]
    fn n_contacts(&self) -> usize {
        self.scene.contacts.len()
    }

    /// The object's outline, counter-clockwise, COM at the origin [mm],
    /// shape (vertices, 2).
    #[getter]
    fn polygon<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let flat: Vec<f64> = self.scene.polygon.iter().flat_map(|p| [p.x, p.y]).collect();
        let n = self.scene.polygon.len();
        Ok(PyArray1::from_vec(py, flat).reshape([n, 2])?.into_any())
    }

    /// Moments and contact states at each object rotation θ [rad]
    /// (counter-clockwise > 0) of `theta_rad`, an array of any shape S.
    ///
    /// Keys of shape S: `M` = M_r + M_φ [N·mm] (25), `M_r` [N·mm] (26),
    /// `M_phi` [N·mm] (27), `M_h` [N·mm] (6, the hard finger with the θ = 0
    /// forces held), `valid` (bool: θ inside the valid range). Keys of
    /// shape (k, *S), contact i at index i: `delta_r` [mm] (negative is a
    /// gap), `delta_phi` [rad], `phi` [rad], `F_r` [N] (13), `F_phi` [N]
    /// (14). NaN where a quantity is undefined; a non-finite θ raises
    /// `ValueError`.
    fn moments<'py>(
        &self,
        py: Python<'py>,
        theta_rad: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let array = array_like(theta_rad, "theta_rad", "rad")?;
        let theta = finite_values(&array, "theta_rad", "rad").map_err(value_error)?;
        let values: &[f64] = &theta.values;
        let k = self.scene.contacts.len();
        let shape = theta.shape;
        let mut per_contact_shape = vec![k];
        per_contact_shape.extend_from_slice(&shape);
        // Uninitialised numpy arrays, written once by `evaluate`.
        let grasp_arrays: [_; 4] =
            std::array::from_fn(|_| unsafe { PyArray::<f64, _>::new(py, shape.as_slice(), false) });
        let valid_array = unsafe { PyArray::<bool, _>::new(py, shape.as_slice(), false) };
        let contact_arrays: [_; 5] = std::array::from_fn(|_| unsafe {
            PyArray::<f64, _>::new(py, per_contact_shape.as_slice(), false)
        });
        // SAFETY: each array was just made, C-contiguous, and no other
        // reference to it exists until this function returns it; the
        // slices end before that, and `evaluate` writes every slot (or
        // panics, when the arrays are dropped unread).
        let columns = unsafe {
            moments::Columns {
                grasp: grasp_arrays.each_ref().map(|a| uninit_slice(a)),
                valid: uninit_slice(&valid_array),
                per_contact: contact_arrays.each_ref().map(|a| uninit_slice(a)),
            }
        };
        let scene = Arc::clone(&self.scene);
        py.detach(|| moments::evaluate(scene.grasp(), values, columns));
        let out = PyDict::new(py);
        for (key, a) in GRASP_KEYS.iter().zip(grasp_arrays) {
            out.set_item(key, a)?;
        }
        out.set_item("valid", valid_array)?;
        for (key, a) in CONTACT_KEYS.iter().zip(contact_arrays) {
            out.set_item(key, a)?;
        }
        Ok(out)
    }

    /// The valid range of θ: {"lo": end, "hi": end}, each end
    /// {"theta_rad": rad, "bound": name, "contact": index from 0}.
    fn valid_range<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let mut v = serde_json::to_value(self.scene.grasp().valid_range())
            .map_err(|e| value_error(InputError::new("valid_range", "", e.to_string())))?;
        // The ends' angles are in radians, named so as in check's JSON.
        softgrasp::describe::with_radian_units(&mut v);
        json_to_py(py, &v)
    }

    /// K = −dM/dθ at θ = 0 [N·mm/rad], or None where undefined. For a grasp
    /// out of equilibrium at θ = 0, `check()["report"]["moment_equilibrium"]`
    /// gives θ* and K about it.
    fn stiffness(&self) -> Option<f64> {
        self.scene.grasp().stiffness()
    }

    /// Every condition and verdict, as `softgrasp check --format json`.
    fn check<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let scene = Arc::clone(&self.scene);
        let v = py.detach(|| backend::check_json(&scene));
        json_to_py(py, &v)
    }

    /// Balanced preloads: the scene whose δ_r(0) (second and later
    /// contacts) and δ_φ(0) (every contact) make (15)–(16) hold with the
    /// weight m g at θ = 0, gravity `g` [m/s²] pointing at `gravity_deg`
    /// [deg] counter-clockwise from +x in the object frame (−90: along −y).
    /// Returns {"scene": Scene, "residual": {"force": {"x", "y"} [N],
    /// "moment" [N·mm]}, "least_change": bool}.
    #[pyo3(signature = (g = STANDARD_GRAVITY, gravity_deg = -90.0))]
    fn balance<'py>(
        &self,
        py: Python<'py>,
        g: f64,
        gravity_deg: f64,
    ) -> PyResult<Bound<'py, PyDict>> {
        let gravity = Gravity {
            g_m_per_s2: g,
            direction_deg: gravity_deg,
        };
        let scene = Arc::clone(&self.scene);
        let balanced = py
            .detach(|| softgrasp_model::balance(&scene, gravity))
            .map_err(value_error)?;
        warn_lines(py, &backend::gravity_warnings(gravity_deg))?;
        let residual = serde_json::to_value(balanced.residual)
            .map_err(|e| value_error(InputError::new("residual", "", e.to_string())))?;
        let out = PyDict::new(py);
        out.set_item(
            "scene",
            Self {
                scene: Arc::new(balanced.scene),
            },
        )?;
        out.set_item("residual", json_to_py(py, &residual)?)?;
        out.set_item("least_change", balanced.least_change)?;
        Ok(out)
    }

    fn __repr__(&self) -> String {
        format!(
            "Scene(name={:?}, contacts={}, mass={} kg)",
            self.scene.name,
            self.scene.contacts.len(),
            self.scene.mass
        )
    }
}

/// The elements of a fresh array as unwritten slots.
///
/// # Safety
/// `a` must be C-contiguous and nothing else may read or write its data
/// while the slice lives.
// The data is numpy's, behind the handle, as for numpy's own unsafe
// `as_slice_mut(&self)`.
#[allow(clippy::mut_from_ref)]
unsafe fn uninit_slice<'a, T: Element>(
    a: &'a Bound<'_, PyArray<T, IxDyn>>,
) -> &'a mut [MaybeUninit<T>] {
    unsafe { std::slice::from_raw_parts_mut(a.data().cast::<MaybeUninit<T>>(), a.len()) }
}
