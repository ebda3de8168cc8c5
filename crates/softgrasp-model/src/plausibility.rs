//! Warnings for input that is valid but looks like a mistake: a scene in
//! metres, an angle in radians, a mass in grams, a stiffness in Pa, a COM
//! that is not the shape's centroid, a contact without preload or with a
//! patch that hangs over its face's end, a fitted stiffness out of any soft
//! material's range.
//!
//! A warning never stops the model; it says which field, its value and why
//! it looks wrong, so that a caller can print it (on standard error) and go on.

use crate::scene::Scene;
use crate::vec2::Vec2;
use serde::{Deserialize, Serialize};

/// One warning: the field, the value it has and why it looks implausible.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Warning {
    /// Path of the field, as in an [`InputError`](crate::InputError):
    /// `contacts[1].phi0_deg`.
    pub field: String,
    /// Its value, in the field's unit.
    pub value: f64,
    /// Why it looks wrong, and what would be usual.
    pub why: String,
}

impl Warning {
    /// One line: `field = value: why`.
    #[must_use]
    pub fn line(&self) -> String {
        format!(
            "{} = {}: {}",
            self.field,
            crate::error::show_exact(self.value),
            self.why
        )
    }
}

impl std::fmt::Display for Warning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.line())
    }
}

/// The smallest length \[mm\] that looks like a grasp's: below 1 mm a scene
/// is more likely typed in metres (0.05 for 50 mm).
pub const PLAUSIBLE_MIN_LENGTH_MM: f64 = 1.0;
/// The largest length \[mm\] that looks like a grasp's (10 m): above it a
/// scene is more likely typed in µm.
pub const PLAUSIBLE_MAX_LENGTH_MM: f64 = 1e4;
/// How far an angle may lie from a radian-looking value (π/2, π/3, π/4,
/// π/6, 2π/3, 3π/4, 5π/6, π) before it stops looking like one.
/// Radians typed to four decimals (1.5708) are within 1e-4 rad of π/2.
pub const RADIAN_LOOKALIKE_TOL: f64 = 1e-3;
/// How far the polygon's centroid may lie from the COM, relative to the
/// polygon's size (its largest vertex distance), before the inertia about
/// the COM looks taken about the wrong point.
pub const COM_OFFSET_TOL: f64 = 1e-3;
/// The range \[N/mm²\] of k_r and k_φ that a soft fingertip's material
/// gives: from gels (~1e-3) to hard rubber (~10), with a decade of margin on
/// each side. Data in metres instead of mm gives ~1e5 and more.
pub const PLAUSIBLE_STIFFNESS: (f64, f64) = (1e-4, 1e2);
/// The range \[kg\] of a grasped object's mass: a gram to a hundred
/// kilograms. A mass typed in grams (300 for 0.3 kg) lies above it.
pub const PLAUSIBLE_MASS_KG: (f64, f64) = (1e-3, 1e2);

/// The warning for an angle `deg` \[deg\] in the field `field` that looks
/// typed in radians (within [`RADIAN_LOOKALIKE_TOL`] of π/2, π/3, …, π).
#[must_use]
pub fn angle_warning(field: &str, deg: f64) -> Option<Warning> {
    looks_like_radians(deg).map(|like| Warning {
        field: field.to_string(),
        value: deg,
        why: format!("looks like an angle in radians ({like}); this field is in degrees"),
    })
}

/// Whether `x` \[deg\] looks like an angle typed in radians: a small value
/// within [`RADIAN_LOOKALIKE_TOL`] of a common radian angle.
fn looks_like_radians(x: f64) -> Option<&'static str> {
    use std::f64::consts::PI;
    // Not 1 and 2 rad: 1 and 2 deg are ordinary values in degrees.
    const CANDIDATES: [(f64, &str); 8] = [
        (PI / 2.0, "pi/2"),
        (PI / 3.0, "pi/3"),
        (PI / 4.0, "pi/4"),
        (PI / 6.0, "pi/6"),
        (2.0 * PI / 3.0, "2 pi/3"),
        (3.0 * PI / 4.0, "3 pi/4"),
        (5.0 * PI / 6.0, "5 pi/6"),
        (PI, "pi"),
    ];
    CANDIDATES
        .iter()
        .find(|(c, _)| (x.abs() - c).abs() <= RADIAN_LOOKALIKE_TOL && x != 0.0)
        .map(|(_, name)| *name)
}

/// The warnings for a validated scene (empty when nothing looks wrong).
///
/// Checked: every length (fingertip radius, h, |l| where ≠ 0, the object's
/// extent) in [[`PLAUSIBLE_MIN_LENGTH_MM`], [`PLAUSIBLE_MAX_LENGTH_MM`]];
/// `phi0_deg` and `delta_phi0_deg` near a radian value; k_r and k_φ in
/// [`PLAUSIBLE_STIFFNESS`]; the mass in [`PLAUSIBLE_MASS_KG`]; the polygon's
/// centroid against the COM; δ_r(0) = 0 (no preload: the contact touches
/// without force and the valid range ends at θ = 0); and each contact's
/// patch, the flattened chord of half width a = √(2 r δ_r − δ_r²) about the
/// contact point, against the ends of its face.
#[must_use]
pub fn scene_warnings(scene: &Scene) -> Vec<Warning> {
    let mut out = Vec::new();
    let mut length = |field: String, x: f64| {
        if x != 0.0 && !(PLAUSIBLE_MIN_LENGTH_MM..=PLAUSIBLE_MAX_LENGTH_MM).contains(&x.abs()) {
            out.push(Warning {
                field,
                value: x,
                why: format!(
                    "a length of a grasp is usually between {PLAUSIBLE_MIN_LENGTH_MM} mm and \
                     {PLAUSIBLE_MAX_LENGTH_MM} mm (10 m); scene lengths are in mm, not m or um"
                ),
            });
        }
    };
    let extent = scene
        .polygon
        .iter()
        .fold(0.0f64, |a, p| a.max(p.x.abs()).max(p.y.abs()));
    // The outline's size about the COM: twice its farthest coordinate.
    length("object size".to_string(), 2.0 * extent);
    for (i, c) in scene.contacts.iter().enumerate() {
        let at = |f: &str| format!("contacts[{i}].{f}");
        length(at("finger.radius"), c.fingertip.radius);
        length(at("h"), c.h);
        length(at("l"), c.l);
    }
    for (i, c) in scene.contacts.iter().enumerate() {
        let at = |f: &str| format!("contacts[{i}].{f}");
        for (name, deg) in [
            ("phi0_deg", c.phi0.to_degrees()),
            ("delta_phi0_deg", c.delta_phi0.to_degrees()),
        ] {
            out.extend(angle_warning(&at(name), deg));
        }
        let (lo, hi) = PLAUSIBLE_STIFFNESS;
        for (name, k) in [
            ("finger.k_r", c.fingertip.k_r),
            ("finger.k_phi", c.fingertip.k_phi),
        ] {
            if !(lo..=hi).contains(&k) {
                out.push(Warning {
                    field: at(name),
                    value: k,
                    why: format!(
                        "soft fingertips have {lo:e} to {hi:e} N/mm^2; a stiffness in Pa \
                         (N/m^2) is 1e6 times its value in N/mm^2"
                    ),
                });
            }
        }
        if c.delta_r0 == 0.0 {
            out.push(Warning {
                field: at("delta_r0"),
                value: 0.0,
                why: "no preload: the fingertip touches without force, and the valid range \
                      ends at theta = 0 on the side where the contact opens"
                    .to_string(),
            });
        }
        out.extend(patch_warning(i, scene, c));
    }
    if let Some(w) = centroid_warning(scene, extent) {
        out.push(w);
    }
    let (lo, hi) = PLAUSIBLE_MASS_KG;
    let mass = scene.spec.object.mass;
    if !(lo..=hi).contains(&mass) {
        out.push(Warning {
            field: "object.mass".to_string(),
            value: mass,
            why: format!(
                "a grasped object is usually between {lo} kg and {hi} kg; the mass is in kg, \
                 not g"
            ),
        });
    }
    out
}

/// The contact patch of contact `i` against its face's ends.
fn patch_warning(i: usize, scene: &Scene, c: &crate::ContactSetup) -> Option<Warning> {
    let (lo, hi) = c.face_extent?;
    let (r, d) = (c.fingertip.radius, c.delta_r0);
    if d <= 0.0 {
        return None;
    }
    // The fingertip disc of radius r cut by a line δ_r inside its rim: the
    // chord's half width.
    let a = (d * (2.0 * r - d)).sqrt();
    let room = (c.l - lo).min(hi - c.l);
    (a > room).then(|| Warning {
        field: format!("contacts[{i}].l"),
        value: c.l,
        why: format!(
            "the contact patch (half width {} mm, from delta_r0 and the radius) reaches past \
             the end of its face, {} mm away; the model's flat face ends there (edge {} of \
             the outline)",
            crate::error::show(a),
            crate::error::show(room),
            scene.contact_edges[i]
        ),
    })
}

/// The polygon's area centroid against the COM (the origin).
fn centroid_warning(scene: &Scene, extent: f64) -> Option<Warning> {
    let p = &scene.polygon;
    let n = p.len();
    let (mut a2, mut cx, mut cy) = (0.0, 0.0, 0.0);
    for k in 0..n {
        let (u, v) = (p[k], p[(k + 1) % n]);
        let c = u.cross(v);
        a2 += c;
        cx += (u.x + v.x) * c;
        cy += (u.y + v.y) * c;
    }
    let centroid = Vec2::new(cx / (3.0 * a2), cy / (3.0 * a2));
    let off = centroid.norm();
    (off > COM_OFFSET_TOL * extent && scene.spec.object.inertia.is_none()).then(|| Warning {
        field: "object.polygon".to_string(),
        value: off,
        why: format!(
            "the shape's centroid lies at ({}, {}) mm, not at the COM (the origin); the default \
             inertia assumes uniform density about the COM: move the vertices so the COM is \
             the origin, or give object.inertia",
            crate::error::show(centroid.x),
            crate::error::show(centroid.y)
        ),
    })
}

/// The warnings for a fitted stiffness \[N/mm²\] named `field` (`k_r`,
/// `k_phi`): outside [`PLAUSIBLE_STIFFNESS`], or not positive.
#[must_use]
pub fn stiffness_warning(field: &str, k: f64) -> Option<Warning> {
    let (lo, hi) = PLAUSIBLE_STIFFNESS;
    if k <= 0.0 {
        Some(Warning {
            field: field.to_string(),
            value: k,
            why: "a stiffness must be > 0; the data do not follow the law (13)-(14) with a \
                  positive coefficient (check the signs of the forces)"
                .to_string(),
        })
    } else if !(lo..=hi).contains(&k) {
        Some(Warning {
            field: field.to_string(),
            value: k,
            why: format!(
                "soft fingertips have {lo:e} to {hi:e} N/mm^2; deformations in m instead of mm \
                 give ~1e6 times more, forces in mN ~1e3 times more"
            ),
        })
    } else {
        None
    }
}
