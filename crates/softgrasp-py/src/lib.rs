//! Python bindings of softgrasp: the closed-form model of
//! [`softgrasp_model`] evaluated over numpy arrays, every verdict of
//! `softgrasp check`, the Appendix B fit, and the Rapier simulations of the
//! root crate, as the extension module `softgrasp._native`.
//!
//! The Python package `softgrasp` (in `python/`) re-exports this module and
//! carries the type stubs. Units are those of the model crate's symbol
//! table: mm, N, N·mm, kg, kg·mm², and radians in the API (degrees only
//! where a name says `_deg`, as in scene files).
//!
//! Bad input raises `ValueError` with the model's one-line message (field,
//! value, what is allowed), the line the `softgrasp` command prints after
//! `error: `. Nothing in this crate panics on input: every fallible step
//! returns an [`InputError`](softgrasp_model::InputError) that becomes the
//! `ValueError`.

mod backend;
mod convert;
mod fit;
mod moments;
mod scene;
mod simulate;
mod timing;

use pyo3::prelude::*;

/// The extension module; `softgrasp/__init__.py` re-exports its names.
#[pymodule]
#[pyo3(name = "_native")]
fn native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<scene::PyScene>()?;
    m.add_function(wrap_pyfunction!(fit::fit, m)?)?;
    m.add_function(wrap_pyfunction!(simulate::simulate_sweep, m)?)?;
    m.add_function(wrap_pyfunction!(simulate::simulate_release, m)?)?;
    m.add_function(wrap_pyfunction!(timing::rust_api_seconds, m)?)?;
    m.add_function(wrap_pyfunction!(timing::moments_by_state, m)?)?;
    let presets: Vec<&str> = softgrasp_model::PRESETS.iter().map(|p| p.0).collect();
    m.add("PRESETS", presets)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
