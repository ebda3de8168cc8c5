//! Scene files: the public JSON schema, its validation, and the paper's
//! examples as presets.
//!
//! Units in a scene file: mm, N, kg, N/mm², degrees; inertia in kg·mm².
//! A file read with [`Scene::load`] may carry `//` comments to the end of a
//! line, as `softgrasp template` writes them; [`Scene::from_json`] takes
//! plain JSON.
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

mod file;
mod outline;
mod validate;

pub use file::strip_line_comments;
pub use outline::uniform_inertia;

use crate::contact::ContactSetup;
use crate::error::{InputError, show};
use crate::fingertip::Fingertip;
use crate::grasp::Grasp;
use crate::vec2::Vec2;
use outline::{Typed, polygon, rectangle};
use serde::{Deserialize, Serialize};
use std::path::Path;
use validate::{check_fingertip, contact_setup, json_error, positive_within};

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
    ("ex1", include_str!("../../scenes/ex1.json")),
    ("ex2", include_str!("../../scenes/ex2.json")),
    ("ex3", include_str!("../../scenes/ex3.json")),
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

    /// Reads, parses and validates a scene file: JSON with `//` line
    /// comments (see [`strip_line_comments`]), as the command reads it.
    pub fn load(path: &Path) -> Result<Self, InputError> {
        file::load(path)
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
