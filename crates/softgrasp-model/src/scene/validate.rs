//! The number checks of a scene file, its JSON errors, one contact's setup
//! from its spec, and the tolerances within which typed lengths and angles
//! name the outline's own.

use super::{ContactSpec, MAX_LENGTH, MAX_STIFFNESS, MIN_PHI0_DEG, MIN_RADIUS, SceneFile};
use crate::contact::ContactSetup;
use crate::error::{InputError, finite, positive, show};
use crate::fingertip::Fingertip;

/// `Ok(x)` if `x` is finite and in (0, max].
pub(super) fn positive_at_most(
    field: &str,
    x: f64,
    max: f64,
    unit: &str,
) -> Result<f64, InputError> {
    positive(field, x)?;
    if x <= max {
        Ok(x)
    } else {
        Err(InputError::new(
            field,
            show(x),
            format!("must be in (0, {max:e}] {unit}"),
        ))
    }
}

/// `Ok(x)` if `x` is finite and in [min, max].
pub(super) fn positive_within(
    field: &str,
    x: f64,
    min: f64,
    max: f64,
    unit: &str,
) -> Result<f64, InputError> {
    positive(field, x)?;
    if (min..=max).contains(&x) {
        Ok(x)
    } else {
        Err(InputError::new(
            field,
            show(x),
            format!("must be in [{min:e}, {max:e}] {unit}"),
        ))
    }
}

/// `Ok(x)` if `x` is finite and |x| <= max.
pub(super) fn finite_at_most(field: &str, x: f64, max: f64, unit: &str) -> Result<f64, InputError> {
    finite(field, x)?;
    if x.abs() <= max {
        Ok(x)
    } else {
        Err(InputError::new(
            field,
            show(x),
            format!("must be in [-{max:e}, {max:e}] {unit}"),
        ))
    }
}

/// A scene's fingertip: valid, and within the bounds.
pub(super) fn check_fingertip(f: &Fingertip) -> Result<(), InputError> {
    f.validate()?;
    if !(MIN_RADIUS..=MAX_LENGTH).contains(&f.radius) {
        return Err(InputError::new(
            "radius",
            show(f.radius),
            format!("must be in [{MIN_RADIUS:e}, {MAX_LENGTH:e}] mm"),
        ));
    }
    positive_at_most("k_r", f.k_r, MAX_STIFFNESS, "N/mm^2")?;
    positive_at_most("k_phi", f.k_phi, MAX_STIFFNESS, "N/mm^2")?;
    Ok(())
}

/// Relative tolerance for "equal" lengths typed in a file (a width against
/// two h, a contact's h against its edge) that are used as typed.
const LENGTH_TOL: f64 = 1e-9;
/// Tolerance for a polygon edge's normal against `face_deg` \[rad\] within
/// which the typed angle is used as it is: vertices typed to ~9 digits give
/// normals good to ~1e-9 rad.
pub(super) const ANGLE_TOL: f64 = 1e-7;
/// Relative tolerance within which a contact's h still names its face's
/// distance, which is then used instead: `softgrasp check` prints lengths
/// to six significant digits, at most 5e-6 relative from the value, and a
/// user copies what is printed.
const PRINTED_LENGTH_TOL: f64 = 1e-5;
/// Tolerance \[deg\] within which `face_deg` still names an edge's normal,
/// which is then used instead: six significant digits of an angle below
/// 360° are at most 5e-4° from it.
pub(super) const PRINTED_ANGLE_TOL_DEG: f64 = 1e-3;

pub(super) fn json_error(e: serde_path_to_error::Error<serde_json::Error>) -> InputError {
    let path = e.path().to_string();
    let inner = e.inner();
    let msg = inner.to_string();
    let line = format!("line {}, column {}", inner.line(), inner.column());
    let msg = msg.split(" at line ").next().unwrap_or(&msg).to_string();
    match inner.classify() {
        serde_json::error::Category::Syntax
        | serde_json::error::Category::Eof
        | serde_json::error::Category::Io => {
            // A few syntax errors are about one value at a known path: a
            // number too large for f64 (`1e999`), or an array with more
            // elements than its fixed length (a vertex `[x, y, z]`).
            let at_field = !(path.is_empty() || path == "." || path.contains('?'));
            if at_field && msg == "number out of range" {
                InputError::new(
                    path,
                    "",
                    format!("must be a finite number; this one is out of range ({line})"),
                )
            } else if at_field && msg == "expected value" {
                InputError::new(
                    path,
                    "",
                    format!("not a JSON value ({line}); NaN and Infinity are not JSON numbers"),
                )
            } else if at_field && msg == "trailing characters" {
                InputError::new(path, "", format!("has more elements than allowed ({line})"))
            } else {
                InputError::new("scene", "", format!("not valid JSON ({line}): {msg}"))
            }
        }
        serde_json::error::Category::Data => {
            if let Some(rest) = msg.strip_prefix("missing field `") {
                let name = rest.split('`').next().unwrap_or("");
                let field = if path == "." || path.is_empty() {
                    name.to_string()
                } else {
                    format!("{path}.{name}")
                };
                InputError::new(field, "", "missing: this field is required")
            } else if msg.starts_with("unknown field") {
                // An empty or blank key leaves the path without its last name.
                let field = if path.trim().is_empty() || path == "." {
                    format!("{:?}", path.trim_start_matches('.'))
                } else if path.ends_with('.') {
                    format!("{path}\"\"")
                } else {
                    path
                };
                InputError::new(field, "", format!("{msg} ({line})"))
            } else {
                let field = if path == "." {
                    "scene".to_string()
                } else {
                    path
                };
                InputError::new(field, "", format!("{msg} ({line})"))
            }
        }
    }
}

pub(super) fn contact_setup(
    spec: &SceneFile,
    i: usize,
    c: &ContactSpec,
) -> Result<ContactSetup, InputError> {
    let fingertip = match (&c.finger, &spec.finger) {
        (Some(f), _) => {
            check_fingertip(f).map_err(|e| e.within("finger"))?;
            *f
        }
        (None, Some(f)) => *f,
        (None, None) => {
            return Err(InputError::new(
                "finger",
                "",
                "missing: give a top-level \"finger\" or one for this contact",
            ));
        }
    };
    finite_at_most("l", c.l, MAX_LENGTH, "mm")?;
    // A missing h is NaN only until the outline fills it in (rectangle(),
    // polygon()); nothing reads it before.
    let h = match c.h {
        Some(h) => positive_at_most("h", h, MAX_LENGTH, "mm")?,
        None => f64::NAN,
    };
    finite("phi0_deg", c.phi0_deg)?;
    if !(c.phi0_deg > 0.0 && c.phi0_deg < 180.0) {
        return Err(InputError::new(
            "phi0_deg",
            show(c.phi0_deg),
            "must be in (0, 180)",
        ));
    }
    if c.phi0_deg.min(180.0 - c.phi0_deg) < MIN_PHI0_DEG {
        return Err(InputError::new(
            "phi0_deg",
            show(c.phi0_deg),
            "must be at least 1e-9 deg from 0 and 180, where the shear law (14) is singular",
        ));
    }
    finite("delta_r0", c.delta_r0)?;
    let r = fingertip.radius;
    if !(c.delta_r0 >= 0.0 && c.delta_r0 < r) {
        return Err(InputError::new(
            "delta_r0",
            show(c.delta_r0),
            format!("must be in [0, {}) mm, the fingertip radius", show(r)),
        ));
    }
    finite("delta_phi0_deg", c.delta_phi0_deg)?;
    if c.delta_phi0_deg.abs() >= 180.0 {
        return Err(InputError::new(
            "delta_phi0_deg",
            show(c.delta_phi0_deg),
            "must be in (-180, 180)",
        ));
    }
    // A face given by index alone gets its angle from the outline.
    let face_deg = match (c.face_deg, c.face, i) {
        (Some(d), _, _) => finite("face_deg", d)?,
        (None, Some(_), _) => f64::NAN,
        (None, None, 0) => 0.0,
        (None, None, 1) => 180.0,
        (None, None, _) => {
            return Err(InputError::new(
                "face_deg",
                "",
                "missing: required for the third and later contacts",
            ));
        }
    };
    if let Some(mu) = c.mu {
        if !(mu.is_finite() && mu >= 0.0) {
            return Err(InputError::new(
                "mu",
                show(mu),
                "must be a finite number >= 0",
            ));
        }
    }
    Ok(ContactSetup {
        fingertip,
        l: c.l,
        h,
        phi0: c.phi0_deg.to_radians(),
        delta_r0: c.delta_r0,
        delta_phi0: c.delta_phi0_deg.to_radians(),
        face_angle: face_deg.rem_euclid(360.0).to_radians(),
        face_extent: None,
        mu: c.mu,
    })
}

pub(super) fn same_length(a: f64, b: f64) -> bool {
    (a - b).abs() <= LENGTH_TOL * a.abs().max(b.abs()).max(1.0)
}

pub(super) fn printed_length(a: f64, b: f64) -> bool {
    (a - b).abs() <= PRINTED_LENGTH_TOL * a.abs().max(b.abs())
}
