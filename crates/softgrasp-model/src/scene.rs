//! Scene files: the public JSON schema, its validation, and the paper's
//! examples as presets.
//!
//! Units in a scene file: mm, N, kg, N/mm², degrees; inertia in kg·mm².
//!
//! ```json
//! {
//!   "name": "example-1",
//!   "finger": {"radius": 10.0, "k_r": 0.377, "k_phi": 0.166},
//!   "object": {"mass": 0.3, "height": 120.0, "width": 100.0},
//!   "contacts": [
//!     {"l": 50.0, "h": 50.0, "phi0_deg": 90.0, "delta_r0": 2.0, "delta_phi0_deg": 10.0},
//!     {"l": -50.0, "h": 50.0, "phi0_deg": 90.0, "delta_r0": 2.0, "delta_phi0_deg": -10.0}
//!   ]
//! }
//! ```
//!
//! | field | meaning | allowed |
//! |---|---|---|
//! | `name` | label for reports | optional string |
//! | `finger` | fingertip `{radius, k_r, k_phi}` \[mm, N/mm², N/mm²\] | radius in [1e-6, 1e6], k_r and k_phi in (0, 1e9]; optional if every contact has its own |
//! | `object.mass` | m \[kg\] | in [1e-9, 1e9] |
//! | `object.height` | extent along y \[mm\]; top and bottom faces at ±height/2 | in (0, 2e6]; required without `polygon` |
//! | `object.width` | extent along x \[mm\] | in (0, 2e6]; must equal the sum of the h of the faces at 0° and 180° |
//! | `object.polygon` | CCW vertices `[\[x, y\], …]` \[mm\] relative to the COM, replacing the rectangle | strictly convex, COM inside, each coordinate in [−1e6, 1e6] |
//! | `object.inertia` | about the COM \[kg·mm²\] | in [1e-18, 1e21]; default: uniform density over the shape, which must lie in the same range |
//! | `contacts[i].l` | offset along the face tangent t = k × n \[mm\] | inside the face, in [−1e6, 1e6] |
//! | `contacts[i].h` | distance of the face from the COM \[mm\] | in (0, 1e6], and the face's actual distance to 1e-5 relative (a value printed to six digits passes; the face's own is used); optional with `object.polygon`, which fixes it (a rectangle's faces are placed by the contacts' h) |
//! | `contacts[i].phi0_deg` | φ(0) \[deg\] | in (0, 180), at least 1e-9 from either end |
//! | `contacts[i].delta_r0` | δ_r(0) \[mm\] | in [0, r) |
//! | `contacts[i].delta_phi0_deg` | δ_φ(0) \[deg\] | in (−180, 180) |
//! | `contacts[i].face_deg` | direction of the face's outward normal at θ = 0 \[deg\] | an edge's normal to 1e-3 deg (a value printed to six digits passes; the edge's own is used); default 0 for the first contact, 180 for the second; required for more unless `face` is given |
//! | `contacts[i].face` | the face by index: edge k runs from vertex k to k + 1; a rectangle's faces are 0 right, 1 top, 2 left, 3 bottom | an edge of the outline; with `face_deg` too, the two must agree |
//! | `contacts[i].finger` | this contact's own fingertip | as `finger` |
//! | `contacts[i].mu` | friction coefficient μ | ≥ 0 |
//!
//! Without a polygon the object is a rectangle: its faces at 0° and 180° lie
//! at the h of the contacts on them (if only one of them carries contacts
//! and `width` is absent, the rectangle is symmetric about the COM), its top
//! and bottom at ±height/2. Unknown fields are errors.
//!
//! The bounds ([`MIN_RADIUS`], [`MAX_LENGTH`], [`MAX_STIFFNESS`],
//! [`MIN_MASS`], [`MAX_MASS`], [`MIN_INERTIA`], [`MAX_INERTIA`]) keep every
//! product the model forms (r³ k_φ, L² F_r, m × area, …) inside `f64`: a
//! scene within them gives finite numbers everywhere, and its mass and
//! inertia stay normal numbers in the simulator's `f32` SI units.

use crate::contact::ContactSetup;
use crate::error::{InputError, finite, positive, show, show_exact};
use crate::fingertip::Fingertip;
use crate::grasp::Grasp;
use crate::vec2::Vec2;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// A scene file as written: the public schema.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneFile {
    /// A label for reports.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// The fingertip shared by the contacts that do not name their own.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub finger: Option<Fingertip>,
    /// The grasped object.
    pub object: ObjectSpec,
    /// The contacts, at least one.
    pub contacts: Vec<ContactSpec>,
}

/// The object of a scene file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectSpec {
    /// m \[kg\].
    pub mass: f64,
    /// Extent along y \[mm\].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub height: Option<f64>,
    /// Extent along x \[mm\].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub width: Option<f64>,
    /// CCW vertices relative to the COM \[mm\].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub polygon: Option<Vec<[f64; 2]>>,
    /// Moment of inertia about the COM \[kg·mm²\].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inertia: Option<f64>,
}

/// One contact of a scene file (degrees and mm).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactSpec {
    /// l \[mm\].
    pub l: f64,
    /// h \[mm\]; may be left out where the outline fixes it (see the
    /// [module docs](self)).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub h: Option<f64>,
    /// φ(0) \[deg\].
    pub phi0_deg: f64,
    /// δ_r(0) \[mm\].
    pub delta_r0: f64,
    /// δ_φ(0) \[deg\].
    pub delta_phi0_deg: f64,
    /// Direction of the face's outward normal \[deg\].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub face_deg: Option<f64>,
    /// The face by index instead: edge k of the outline, from vertex k to
    /// vertex k + 1 (a rectangle: 0 right, 1 top, 2 left, 3 bottom).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub face: Option<usize>,
    /// This contact's own fingertip.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub finger: Option<Fingertip>,
    /// Friction coefficient μ.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mu: Option<f64>,
}

/// A validated scene: the object as a polygon and the contacts in model units.
///
/// As JSON the contacts' angles carry their unit in their names
/// (`phi0_rad`, `delta_phi0_rad`, `face_angle_rad`; the names without it
/// are read too), and the closed-form grasp, which follows from the
/// contacts, is rebuilt on reading instead of written.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(into = "SceneRepr", try_from = "SceneRepr")]
pub struct Scene {
    /// Label.
    pub name: String,
    /// Object mass m \[kg\].
    pub mass: f64,
    /// Moment of inertia about the COM \[kg·mm²\].
    pub inertia: f64,
    /// Object outline, CCW, COM at the origin \[mm\].
    pub polygon: Vec<Vec2>,
    /// Contacts in model units (rad, mm).
    pub contacts: Vec<ContactSetup>,
    /// For each contact, the polygon edge it lies on (edge k runs from
    /// vertex k to vertex k + 1).
    pub contact_edges: Vec<usize>,
    /// The file the scene came from.
    pub spec: SceneFile,
    grasp: Grasp,
}

/// A contact as a [`Scene`] writes it: a [`ContactSetup`] whose angles say
/// their unit (serde's mirror of the type, so its fields are listed once).
#[derive(Serialize, Deserialize)]
#[serde(remote = "ContactSetup", deny_unknown_fields)]
struct ContactJson {
    fingertip: Fingertip,
    l: f64,
    h: f64,
    #[serde(rename = "phi0_rad", alias = "phi0")]
    phi0: f64,
    delta_r0: f64,
    #[serde(rename = "delta_phi0_rad", alias = "delta_phi0")]
    delta_phi0: f64,
    #[serde(rename = "face_angle_rad", alias = "face_angle")]
    face_angle: f64,
    face_extent: Option<(f64, f64)>,
    mu: Option<f64>,
}

/// One contact in a [`SceneRepr`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct ContactRepr(#[serde(with = "ContactJson")] ContactSetup);

/// A [`Scene`] as JSON (unknown fields, such as the `grasp` that earlier
/// versions wrote, are ignored).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct SceneRepr {
    name: String,
    mass: f64,
    inertia: f64,
    polygon: Vec<Vec2>,
    contacts: Vec<ContactRepr>,
    contact_edges: Vec<usize>,
    spec: SceneFile,
}

impl From<Scene> for SceneRepr {
    fn from(s: Scene) -> Self {
        SceneRepr {
            name: s.name,
            mass: s.mass,
            inertia: s.inertia,
            polygon: s.polygon,
            contacts: s.contacts.into_iter().map(ContactRepr).collect(),
            contact_edges: s.contact_edges,
            spec: s.spec,
        }
    }
}

impl TryFrom<SceneRepr> for Scene {
    type Error = InputError;

    fn try_from(r: SceneRepr) -> Result<Self, InputError> {
        let contacts: Vec<ContactSetup> = r.contacts.into_iter().map(|c| c.0).collect();
        if r.contact_edges.len() != contacts.len()
            || r.contact_edges.iter().any(|&e| e >= r.polygon.len())
        {
            return Err(InputError::new(
                "contact_edges",
                "",
                "must name one edge of the polygon per contact",
            ));
        }
        let grasp = Grasp::new(&contacts)?;
        Ok(Scene {
            name: r.name,
            mass: r.mass,
            inertia: r.inertia,
            polygon: r.polygon,
            contacts,
            contact_edges: r.contact_edges,
            spec: r.spec,
            grasp,
        })
    }
}

/// The paper's examples 1–3 (section IV), as scene files.
///
/// Example 3's mass is not printed in the paper; it takes example 1's 0.3 kg.
pub const PRESETS: [(&str, &str); 3] = [
    ("ex1", include_str!("../scenes/ex1.json")),
    ("ex2", include_str!("../scenes/ex2.json")),
    ("ex3", include_str!("../scenes/ex3.json")),
];

/// The largest length a scene may give \[mm\] (1 km): radius, h, |l|, a
/// polygon coordinate; height and width may reach twice this.
pub const MAX_LENGTH: f64 = 1e6;
/// The smallest fingertip radius \[mm\] (1 nm). With it, L² − h² ≥
/// (r − δ_r(0))² stays a normal `f64`, so L > h holds in `f64` for every
/// scene as it does for real numbers.
pub const MIN_RADIUS: f64 = 1e-6;
/// How close φ(0) may come to 0 or 180° \[deg\]: within the other bounds
/// the preload's shear force (14) stays below ~1e50 N.
pub const MIN_PHI0_DEG: f64 = 1e-9;
/// The largest k_r or k_φ \[N/mm²\].
pub const MAX_STIFFNESS: f64 = 1e9;
/// The smallest mass \[kg\] (1 µg). Below it, a uniform inertia m J/A
/// can underflow to 0 (m = 5e-324 kg did), and an `f32` simulator sees no
/// mass at all.
pub const MIN_MASS: f64 = 1e-9;
/// The largest mass \[kg\].
pub const MAX_MASS: f64 = 1e9;
/// The smallest moment of inertia about the COM \[kg·mm²\]: 1e-24 kg·m²,
/// a normal `f32`.
pub const MIN_INERTIA: f64 = 1e-18;
/// The largest moment of inertia \[kg·mm²\].
pub const MAX_INERTIA: f64 = 1e21;

/// `Ok(x)` if `x` is finite and in (0, max].
fn positive_at_most(field: &str, x: f64, max: f64, unit: &str) -> Result<f64, InputError> {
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
fn positive_within(field: &str, x: f64, min: f64, max: f64, unit: &str) -> Result<f64, InputError> {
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
fn finite_at_most(field: &str, x: f64, max: f64, unit: &str) -> Result<f64, InputError> {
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
fn check_fingertip(f: &Fingertip) -> Result<(), InputError> {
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
const ANGLE_TOL: f64 = 1e-7;
/// Relative tolerance within which a contact's h still names its face's
/// distance, which is then used instead: `softgrasp check` prints lengths
/// to six significant digits, at most 5e-6 relative from the value, and a
/// user copies what is printed.
const PRINTED_LENGTH_TOL: f64 = 1e-5;
/// Tolerance \[deg\] within which `face_deg` still names an edge's normal,
/// which is then used instead: six significant digits of an angle below
/// 360° are at most 5e-4° from it.
const PRINTED_ANGLE_TOL_DEG: f64 = 1e-3;

impl Scene {
    /// Parses and validates scene JSON. The error names the field.
    pub fn from_json(text: &str) -> Result<Self, InputError> {
        let mut de = serde_json::Deserializer::from_str(text);
        let spec: SceneFile = serde_path_to_error::deserialize(&mut de).map_err(json_error)?;
        // Anything but whitespace after the document is an error too.
        de.end().map_err(|e| {
            let msg = e.to_string();
            let msg = msg.split(" at line ").next().unwrap_or(&msg).to_string();
            InputError::new(
                "scene",
                "",
                format!(
                    "not valid JSON (line {}, column {}): {msg}",
                    e.line(),
                    e.column()
                ),
            )
        })?;
        Self::from_spec(spec)
    }

    /// Reads, parses and validates a scene file.
    pub fn load(path: &Path) -> Result<Self, InputError> {
        let text = std::fs::read_to_string(path).map_err(|e| {
            InputError::new("--scene", path.display(), format!("cannot be read: {e}"))
        })?;
        Self::from_json(&text)
    }

    /// One of the [`PRESETS`] by name (`ex1`, `ex2`, `ex3`).
    pub fn preset(name: &str) -> Result<Self, InputError> {
        let names: Vec<&str> = PRESETS.iter().map(|p| p.0).collect();
        let text = PRESETS
            .iter()
            .find(|p| p.0 == name)
            .map(|p| p.1)
            .ok_or_else(|| {
                InputError::new(
                    "--preset",
                    name,
                    format!("must be one of {}", names.join(", ")),
                )
            })?;
        Self::from_json(text)
    }

    /// The closed-form grasp of this scene.
    #[must_use]
    pub fn grasp(&self) -> &Grasp {
        &self.grasp
    }

    /// Validates a parsed scene file.
    pub fn from_spec(spec: SceneFile) -> Result<Self, InputError> {
        if let Some(f) = &spec.finger {
            check_fingertip(f).map_err(|e| e.within("finger"))?;
        }
        let obj = &spec.object;
        positive_within("object.mass", obj.mass, MIN_MASS, MAX_MASS, "kg")?;
        if spec.contacts.is_empty() {
            return Err(InputError::new(
                "contacts",
                "[]",
                "must hold at least one contact",
            ));
        }
        let mut setups = Vec::with_capacity(spec.contacts.len());
        for (i, c) in spec.contacts.iter().enumerate() {
            let at = format!("contacts[{i}]");
            setups.push(contact_setup(&spec, i, c).map_err(|e| e.within(&at))?);
        }
        // face_deg as typed (or defaulted), for error messages.
        let typed_deg: Vec<f64> = spec
            .contacts
            .iter()
            .zip(&setups)
            .map(|(c, s)| c.face_deg.unwrap_or_else(|| s.face_angle.to_degrees()))
            .collect();
        let typed = Typed {
            deg: typed_deg,
            face: spec.contacts.iter().map(|c| c.face).collect(),
            h: spec.contacts.iter().map(|c| c.h).collect(),
        };
        let (polygon, edges) = match &obj.polygon {
            None => rectangle(obj, &typed, &mut setups)?,
            Some(v) => polygon(obj, v, &typed, &mut setups)?,
        };
        let inertia = match obj.inertia {
            Some(i) => positive_within("object.inertia", i, MIN_INERTIA, MAX_INERTIA, "kg*mm^2")?,
            None => {
                let i = uniform_inertia(&polygon, obj.mass);
                if !(MIN_INERTIA..=MAX_INERTIA).contains(&i) {
                    return Err(InputError::new(
                        "object.inertia",
                        show(i),
                        format!(
                            "the uniform-density default for this mass and shape must be in \
                             [{MIN_INERTIA:e}, {MAX_INERTIA:e}] kg*mm^2; give object.inertia"
                        ),
                    ));
                }
                i
            }
        };
        let grasp = Grasp::new(&setups)?;
        Ok(Scene {
            name: spec.name.clone().unwrap_or_else(|| "scene".to_string()),
            mass: obj.mass,
            inertia,
            polygon,
            contacts: setups,
            contact_edges: edges,
            spec,
            grasp,
        })
    }
}

fn json_error(e: serde_path_to_error::Error<serde_json::Error>) -> InputError {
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

fn contact_setup(spec: &SceneFile, i: usize, c: &ContactSpec) -> Result<ContactSetup, InputError> {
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

/// A direction \[rad\] for a message, in degrees in [0, 360), rounded to 1e-9
/// deg so that 30° does not print as 29.999999999999996.
fn show_deg(angle: f64) -> String {
    let d = (angle.to_degrees().rem_euclid(360.0) * 1e9).round() / 1e9;
    show(if d >= 360.0 { 0.0 } else { d + 0.0 })
}

fn same_length(a: f64, b: f64) -> bool {
    (a - b).abs() <= LENGTH_TOL * a.abs().max(b.abs()).max(1.0)
}

fn printed_length(a: f64, b: f64) -> bool {
    (a - b).abs() <= PRINTED_LENGTH_TOL * a.abs().max(b.abs())
}

/// The rectangle of a scene without a polygon; sets each contact's face
/// extent and returns the outline and each contact's edge.
/// What each contact's file says about its face: `face_deg` as typed (or
/// defaulted), `face` and `h`.
struct Typed {
    deg: Vec<f64>,
    face: Vec<Option<usize>>,
    h: Vec<Option<f64>>,
}

/// The error for a `face` index that the outline does not have.
fn no_such_face(i: usize, k: usize, n: usize, what: &str) -> InputError {
    InputError::new(
        format!("contacts[{i}].face"),
        k,
        format!("must be an edge index in 0..={} ({what})", n - 1),
    )
}

/// The error for `face` and `face_deg` that name different faces.
fn faces_disagree(i: usize, k: usize, deg: f64, normal: f64) -> InputError {
    InputError::new(
        format!("contacts[{i}].face_deg"),
        show_exact(deg),
        format!(
            "names another face than contacts[{i}].face = {k}, whose outward normal is at {} deg",
            show_deg(normal)
        ),
    )
}

fn rectangle(
    obj: &ObjectSpec,
    typed: &Typed,
    setups: &mut [ContactSetup],
) -> Result<(Vec<Vec2>, Vec<usize>), InputError> {
    let typed_deg = &typed.deg;
    let height = match obj.height {
        Some(h) => positive_at_most("object.height", h, 2.0 * MAX_LENGTH, "mm")?,
        None => {
            return Err(InputError::new(
                "object.height",
                "",
                "missing: required unless object.polygon is given",
            ));
        }
    };
    if let Some(w) = obj.width {
        positive_at_most("object.width", w, 2.0 * MAX_LENGTH, "mm")?;
    }
    // Face index k: outward normal at 90k degrees; 0 right, 1 top, 2 left, 3 bottom.
    let mut faces = Vec::with_capacity(setups.len());
    for (i, s) in setups.iter_mut().enumerate() {
        let by_deg = if s.face_angle.is_nan() {
            None
        } else {
            let deg = s.face_angle.to_degrees();
            let k = (deg / 90.0).round();
            let off = (deg - 90.0 * k).abs();
            if off > PRINTED_ANGLE_TOL_DEG {
                return Err(InputError::new(
                    format!("contacts[{i}].face_deg"),
                    show(typed_deg[i]),
                    "a rectangle object has faces at 0, 90, 180 and 270 deg; give object.polygon for others",
                ));
            }
            if off > 1e-9 {
                s.face_angle = (90.0 * k).to_radians();
            }
            Some((k as usize) % 4)
        };
        let face = match (typed.face[i], by_deg) {
            (Some(k), _) if k >= 4 => {
                return Err(no_such_face(
                    i,
                    k,
                    4,
                    "a rectangle: 0 right, 1 top, 2 left, 3 bottom",
                ));
            }
            (Some(k), Some(d)) if k != d => {
                return Err(faces_disagree(
                    i,
                    k,
                    typed_deg[i],
                    (90.0 * k as f64).to_radians(),
                ));
            }
            (Some(k), None) => {
                s.face_angle = (90.0 * k as f64).to_radians();
                k
            }
            (_, Some(d)) => d,
            (None, None) => {
                return Err(InputError::new(
                    format!("contacts[{i}].face_deg"),
                    "",
                    "missing: give face_deg or face",
                ));
            }
        };
        faces.push(face);
    }
    // A rectangle's faces come from the contacts' h; only a polygon fixes
    // them all by itself.
    if let Some(i) = typed.h.iter().position(Option::is_none) {
        return Err(InputError::new(
            format!("contacts[{i}].h"),
            "",
            "missing: this field is required",
        ));
    }
    let side_h = |face: usize| -> Result<Option<f64>, InputError> {
        let mut found: Option<(usize, f64)> = None;
        for (i, (s, &f)) in setups.iter().zip(&faces).enumerate() {
            if f != face {
                continue;
            }
            match found {
                None => found = Some((i, s.h)),
                Some((j, h)) if !same_length(h, s.h) => {
                    return Err(InputError::new(
                        format!("contacts[{i}].h"),
                        show(s.h),
                        format!(
                            "contacts on one face of a rectangle share its h, and contacts[{j}].h = {}",
                            show_exact(h)
                        ),
                    ));
                }
                _ => {}
            }
        }
        Ok(found.map(|f| f.1))
    };
    let (h_right, h_left) = match (side_h(0)?, side_h(2)?, obj.width) {
        (Some(r), Some(l), Some(w)) => {
            if !same_length(w, r + l) {
                return Err(InputError::new(
                    "object.width",
                    show(w),
                    format!(
                        "must equal the sum of the h of the faces at 0 and 180 deg, {} mm",
                        show_exact(r + l)
                    ),
                ));
            }
            (r, l)
        }
        (Some(r), Some(l), None) => (r, l),
        (Some(r), None, Some(w)) | (None, Some(r), Some(w)) if w <= r => {
            return Err(InputError::new(
                "object.width",
                show(w),
                format!(
                    "must exceed the h of the one side face in contact, {} mm",
                    show_exact(r)
                ),
            ));
        }
        (Some(r), None, Some(w)) => (r, w - r),
        (None, Some(l), Some(w)) => (w - l, l),
        (Some(r), None, None) => (r, r),
        (None, Some(l), None) => (l, l),
        (None, None, Some(w)) => (w / 2.0, w / 2.0),
        (None, None, None) => {
            return Err(InputError::new(
                "object.width",
                "",
                "missing: required when no contact lies on the faces at 0 or 180 deg",
            ));
        }
    };
    let (x0, x1, y) = (-h_left, h_right, height / 2.0);
    let polygon = vec![
        Vec2::new(x1, -y),
        Vec2::new(x1, y),
        Vec2::new(x0, y),
        Vec2::new(x0, -y),
    ];
    finish_contacts(&polygon, &faces, &typed.h, setups)?;
    Ok((polygon, faces))
}

/// Checks that each contact's h is its edge's distance and `l` lies on the
/// edge; sets the face extents.
fn finish_contacts(
    polygon: &[Vec2],
    edges: &[usize],
    typed_h: &[Option<f64>],
    setups: &mut [ContactSetup],
) -> Result<(), InputError> {
    for (i, (s, &e)) in setups.iter_mut().zip(edges).enumerate() {
        let (a, b) = (polygon[e], polygon[(e + 1) % polygon.len()]);
        let d = b - a;
        let t = d * (1.0 / d.norm());
        let n = Vec2::new(t.y, -t.x);
        let dist = a.dot(n);
        match typed_h[i] {
            None => s.h = dist,
            Some(h) if same_length(dist, h) => {}
            Some(h) if printed_length(dist, h) => s.h = dist,
            Some(h) => {
                return Err(InputError::new(
                    format!("contacts[{i}].h"),
                    show(h),
                    format!(
                        "its face (outward normal at {} deg) lies {} mm from the COM",
                        show_deg(n.angle()),
                        show_exact(dist)
                    ),
                ));
            }
        }
        let (s_a, s_b) = (a.dot(t), b.dot(t));
        if !(s.l > s_a && s.l < s_b) {
            return Err(InputError::new(
                format!("contacts[{i}].l"),
                show(s.l),
                format!(
                    "must lie inside its face, which spans ({}, {}) mm along the face",
                    show_exact(s_a),
                    show_exact(s_b)
                ),
            ));
        }
        s.face_extent = Some((s_a, s_b));
    }
    Ok(())
}

fn polygon(
    obj: &ObjectSpec,
    raw: &[[f64; 2]],
    typed: &Typed,
    setups: &mut [ContactSetup],
) -> Result<(Vec<Vec2>, Vec<usize>), InputError> {
    let typed_deg = &typed.deg;
    let n = raw.len();
    if n < 3 {
        return Err(InputError::new(
            "object.polygon",
            format!("{n} vertices"),
            "needs at least 3 vertices",
        ));
    }
    let mut v = Vec::with_capacity(n);
    for (i, p) in raw.iter().enumerate() {
        finite_at_most(&format!("object.polygon[{i}][0]"), p[0], MAX_LENGTH, "mm")?;
        finite_at_most(&format!("object.polygon[{i}][1]"), p[1], MAX_LENGTH, "mm")?;
        v.push(Vec2::new(p[0], p[1]));
    }
    let scale = v.iter().map(|p| p.norm()).fold(0.0, f64::max).max(1e-300);
    // Repeated vertices first: they would otherwise show as a straight turn.
    for i in 0..n {
        let (a, b) = (v[i], v[(i + 1) % n]);
        if (b - a).norm() <= 1e-12 * scale {
            return Err(InputError::new(
                format!("object.polygon[{}]", (i + 1) % n),
                format!("[{}, {}]", show(b.x), show(b.y)),
                format!("repeats vertex {i}"),
            ));
        }
    }
    let mut turning = 0.0;
    for i in 0..n {
        let (a, b, c) = (v[i], v[(i + 1) % n], v[(i + 2) % n]);
        let (e1, e2) = (b - a, c - b);
        let cross = e1.cross(e2);
        if cross <= 1e-12 * scale * scale {
            let why = if v.windows(2).map(|w| w[0].cross(w[1])).sum::<f64>() + v[n - 1].cross(v[0])
                < 0.0
            {
                "the polygon is clockwise or not convex: list its vertices counter-clockwise, convex, no three in a line"
            } else {
                "the polygon is not strictly convex here: every turn must be to the left, no three vertices in a line"
            };
            return Err(InputError::new(
                format!("object.polygon[{}]", (i + 1) % n),
                format!("[{}, {}]", show(b.x), show(b.y)),
                why,
            ));
        }
        turning += cross.atan2(e1.dot(e2));
    }
    if (turning - std::f64::consts::TAU).abs() > 1e-6 {
        return Err(InputError::new(
            "object.polygon",
            format!("{n} vertices"),
            "winds around more than once: list the vertices of a convex polygon once, counter-clockwise",
        ));
    }
    for i in 0..n {
        let (a, b) = (v[i], v[(i + 1) % n]);
        if a.cross(b) <= 0.0 {
            return Err(InputError::new(
                "object.polygon",
                format!("{n} vertices"),
                "must contain the COM, the origin, strictly inside",
            ));
        }
    }
    let (xmin, xmax) = v.iter().fold((f64::MAX, f64::MIN), |(lo, hi), p| {
        (lo.min(p.x), hi.max(p.x))
    });
    let (ymin, ymax) = v.iter().fold((f64::MAX, f64::MIN), |(lo, hi), p| {
        (lo.min(p.y), hi.max(p.y))
    });
    if let Some(h) = obj.height {
        positive_at_most("object.height", h, 2.0 * MAX_LENGTH, "mm")?;
        if !same_length(h, ymax - ymin) {
            return Err(InputError::new(
                "object.height",
                show(h),
                format!(
                    "must match the polygon's height, {} mm",
                    show_exact(ymax - ymin)
                ),
            ));
        }
    }
    if let Some(w) = obj.width {
        positive_at_most("object.width", w, 2.0 * MAX_LENGTH, "mm")?;
        if !same_length(w, xmax - xmin) {
            return Err(InputError::new(
                "object.width",
                show(w),
                format!(
                    "must match the polygon's width, {} mm",
                    show_exact(xmax - xmin)
                ),
            ));
        }
    }
    let normals: Vec<f64> = (0..n)
        .map(|i| {
            let d = v[(i + 1) % n] - v[i];
            Vec2::new(d.y, -d.x).angle()
        })
        .collect();
    let mut edges = Vec::with_capacity(setups.len());
    for (i, s) in setups.iter_mut().enumerate() {
        // The nearest edge normal to the typed direction, and how far it is.
        let nearest = (!s.face_angle.is_nan()).then(|| {
            (0..n)
                .map(|e| (e, crate::world::wrap_pi(normals[e] - s.face_angle).abs()))
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .expect("at least 3 edges")
        });
        let edge = match (typed.face[i], nearest) {
            (Some(k), _) if k >= n => {
                return Err(no_such_face(i, k, n, "of object.polygon"));
            }
            (Some(k), Some(_))
                if crate::world::wrap_pi(normals[k] - s.face_angle).abs()
                    > PRINTED_ANGLE_TOL_DEG.to_radians() =>
            {
                return Err(faces_disagree(i, k, typed_deg[i], normals[k]));
            }
            (Some(k), Some((_, off))) => {
                if off > ANGLE_TOL {
                    s.face_angle = normals[k];
                }
                k
            }
            (Some(k), None) => {
                s.face_angle = normals[k];
                k
            }
            (None, Some((e, off))) if off <= ANGLE_TOL => e,
            (None, Some((e, off))) if off <= PRINTED_ANGLE_TOL_DEG.to_radians() => {
                s.face_angle = normals[e];
                e
            }
            (None, _) => {
                let list: Vec<String> = normals.iter().map(|&a| show_deg(a)).collect();
                return Err(InputError::new(
                    format!("contacts[{i}].face_deg"),
                    show(typed_deg[i]),
                    format!(
                        "no edge of object.polygon has this outward normal; its edges' normals are at [{}] deg",
                        list.join(", ")
                    ),
                ));
            }
        };
        edges.push(edge);
    }
    finish_contacts(&v, &edges, &typed.h, setups)?;
    Ok((v, edges))
}

/// Moment of inertia about the origin \[kg·mm²\] of a polygon of uniform
/// density and total mass `mass` \[kg\] (the centroid's inertia plus m d²).
#[must_use]
pub fn uniform_inertia(polygon: &[Vec2], mass: f64) -> f64 {
    let n = polygon.len();
    let (mut area2, mut j) = (0.0, 0.0);
    for i in 0..n {
        let (a, b) = (polygon[i], polygon[(i + 1) % n]);
        let c = a.cross(b);
        area2 += c;
        j += c * (a.dot(a) + a.dot(b) + b.dot(b));
    }
    // J = Σ c (a² + a·b + b²) / 12 is the second moment of area about the
    // origin; the area is Σ c / 2, so the density is m / area.
    mass * (j / 12.0) / (area2 / 2.0)
}
