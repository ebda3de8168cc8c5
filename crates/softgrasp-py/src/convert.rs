//! Conversions at the boundary: model errors to `ValueError`, the command's
//! warnings to `UserWarning`, JSON values to and from Python objects, and
//! array-like arguments to `f64` slices with their shape.

use numpy::ndarray::IxDyn;
use numpy::{AllowTypeChange, PyArrayLike, PyUntypedArrayMethods};
use pyo3::exceptions::{PyUserWarning, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use softgrasp_model::InputError;
use softgrasp_model::error::show;
use std::borrow::Cow;

/// The `ValueError` for bad input: the model's one-line message.
pub fn value_error(e: InputError) -> PyErr {
    PyValueError::new_err(e.line())
}

/// A JSON value as the Python object `json.loads` would give: dicts, lists,
/// floats, ints, strings, booleans and `None`.
pub fn json_to_py<'py>(py: Python<'py>, v: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
    use serde_json::Value;
    Ok(match v {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => PyBool::new(py, *b).to_owned().into_any(),
        Value::Number(n) => {
            if let Some(i) = n.as_i64() {
                i.into_pyobject(py)?.into_any()
            } else if let Some(u) = n.as_u64() {
                u.into_pyobject(py)?.into_any()
            } else {
                PyFloat::new(py, n.as_f64().unwrap_or(f64::NAN)).into_any()
            }
        }
        Value::String(s) => PyString::new(py, s).into_any(),
        Value::Array(a) => {
            let items = a
                .iter()
                .map(|x| json_to_py(py, x))
                .collect::<PyResult<Vec<_>>>()?;
            PyList::new(py, items)?.into_any()
        }
        Value::Object(o) => {
            let d = PyDict::new(py);
            for (k, x) in o {
                d.set_item(k, json_to_py(py, x)?)?;
            }
            d.into_any()
        }
    })
}

/// A Python value (dicts, lists, tuples, numbers, strings, `None`, numpy
/// arrays and scalars) as JSON, for the scene constructor. `path` names the
/// value in errors as a scene file's field would be named
/// (`contacts[1].phi0_deg`).
pub fn py_to_json(obj: &Bound<'_, PyAny>, path: &str) -> Result<serde_json::Value, InputError> {
    use serde_json::Value;
    if obj.is_none() {
        return Ok(Value::Null);
    }
    if let Ok(b) = obj.cast::<PyBool>() {
        return Ok(Value::Bool(b.is_true()));
    }
    if let Ok(s) = obj.cast::<PyString>() {
        return Ok(Value::String(s.to_string_lossy().into_owned()));
    }
    if let Ok(d) = obj.cast::<PyDict>() {
        let mut map = serde_json::Map::new();
        for (k, v) in d.iter() {
            let key = match k.cast::<PyString>() {
                Ok(s) => s.to_string_lossy().into_owned(),
                Err(_) => {
                    return Err(InputError::new(
                        path,
                        type_name(&k),
                        "dict keys must be strings, the field names of a scene file",
                    ));
                }
            };
            let at = if path.is_empty() {
                key.clone()
            } else {
                format!("{path}.{key}")
            };
            map.insert(key, py_to_json(&v, &at)?);
        }
        return Ok(Value::Object(map));
    }
    if obj.is_instance_of::<PyList>() || obj.is_instance_of::<PyTuple>() {
        let mut items = Vec::new();
        for (i, v) in obj.try_iter().map_err(|_| not_json(obj, path))?.enumerate() {
            let v = v.map_err(|_| not_json(obj, path))?;
            items.push(py_to_json(&v, &format!("{path}[{i}]"))?);
        }
        return Ok(Value::Array(items));
    }
    if let Ok(i) = obj.cast::<PyInt>() {
        if let Ok(v) = i.extract::<i64>() {
            return Ok(Value::from(v));
        }
    }
    // numpy arrays and scalars: their plain Python form.
    if !obj.is_instance_of::<PyFloat>() && obj.hasattr("tolist").unwrap_or(false) {
        if let Ok(plain) = obj.call_method0("tolist") {
            if !plain.hasattr("tolist").unwrap_or(false) {
                return py_to_json(&plain, path);
            }
        }
    }
    match obj.extract::<f64>() {
        Ok(x) => serde_json::Number::from_f64(x)
            .map(Value::Number)
            .ok_or_else(|| InputError::new(path, show(x), "must be a finite number")),
        Err(_) => Err(not_json(obj, path)),
    }
}

fn type_name(obj: &Bound<'_, PyAny>) -> String {
    obj.get_type()
        .name()
        .map(|n| n.to_string())
        .unwrap_or_else(|_| "object".to_string())
}

fn not_json(obj: &Bound<'_, PyAny>, path: &str) -> InputError {
    InputError::new(
        path,
        type_name(obj),
        "must be a number, a string, a list or a dict, as in a scene file",
    )
}

/// An array-like argument as `f64` values in C order, with its shape.
pub struct Values<'a> {
    /// The values, borrowed from a C-contiguous `float64` array when the
    /// argument is one.
    pub values: Cow<'a, [f64]>,
    /// The argument's shape (empty for a scalar).
    pub shape: Vec<usize>,
}

/// Issues each of the command's warning lines (`warning: …`) as a Python
/// `UserWarning` with the text after `warning: `, where the command prints
/// them on standard error. A filter that turns warnings into errors raises.
pub fn warn_lines(py: Python<'_>, lines: &[String]) -> PyResult<()> {
    for line in lines {
        let text = line.strip_prefix("warning: ").unwrap_or(line);
        // The lines are the command's own text, which holds no NUL.
        let message = std::ffi::CString::new(text.replace('\0', " ")).unwrap_or_default();
        PyErr::warn(py, &py.get_type::<PyUserWarning>(), &message, 1)?;
    }
    Ok(())
}

/// Reads an array-like argument named `name` whose values are in `unit`.
/// Every value must be finite: the error names the first that is not by
/// its index.
pub fn finite_values<'a>(
    array: &'a PyArrayLike<'_, f64, IxDyn, AllowTypeChange>,
    name: &str,
    unit: &str,
) -> Result<Values<'a>, InputError> {
    let shape = array.shape().to_vec();
    // `as_slice` also accepts Fortran order, whose memory is not C order.
    let c_order = if array.is_c_contiguous() {
        array.as_slice().ok()
    } else {
        None
    };
    let values = match c_order {
        Some(s) => Cow::Borrowed(s),
        None => Cow::Owned(array.as_array().iter().copied().collect()),
    };
    if let Some(i) = values.iter().position(|x| !x.is_finite()) {
        return Err(InputError::new(
            format!("{name}{}", index_text(i, &shape)),
            show(values[i]),
            format!("must be a finite number [{unit}]"),
        ));
    }
    Ok(Values { values, shape })
}

/// Extracts an array-like argument, or says what `name` must be.
pub fn array_like<'py>(
    obj: &Bound<'py, PyAny>,
    name: &str,
    unit: &str,
) -> PyResult<PyArrayLike<'py, f64, IxDyn, AllowTypeChange>> {
    obj.extract().map_err(|_| {
        value_error(InputError::new(
            name,
            type_name(obj),
            format!("must be a number or an array of numbers [{unit}]"),
        ))
    })
}

/// numpy's index of the element at C-order position `flat` of an array of
/// `shape`: `[3]`, `[1, 2]`, or nothing for a scalar.
fn index_text(flat: usize, shape: &[usize]) -> String {
    if shape.is_empty() {
        return String::new();
    }
    let mut rest = flat;
    let mut idx = vec![0usize; shape.len()];
    for (d, &n) in shape.iter().enumerate().rev() {
        let n = n.max(1);
        idx[d] = rest % n;
        rest /= n;
    }
    let parts: Vec<String> = idx.iter().map(ToString::to_string).collect();
    format!("[{}]", parts.join(", "))
}
