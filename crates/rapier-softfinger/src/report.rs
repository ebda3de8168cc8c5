//! What the plugin reports about each contact after every step.

use crate::rapier::geometry::ColliderHandle;
use crate::rapier::math::{Real, Vector};

/// The feature of the object's outline the contact lies on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(
    feature = "serde-serialize",
    derive(serde::Serialize, serde::Deserialize)
)]
pub enum Feature {
    /// The interior of edge k (from vertex k to vertex k + 1).
    Edge(usize),
    /// Vertex k; the contact normal runs from the vertex to the finger centre.
    Vertex(usize),
}

/// Conditions a contact can be in, beyond plain touching.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(
    feature = "serde-serialize",
    derive(serde::Serialize, serde::Deserialize)
)]
pub struct ContactFlags {
    /// The contact began this step.
    pub started: bool,
    /// The material angle φ reached the fingertip's base (0 or π): the shear
    /// law (14) is evaluated at φ clamped to [`BASE_MARGIN`](softgrasp_model::fingertip::BASE_MARGIN)
    /// inside (0, π).
    pub at_base: bool,
    /// The finger centre is inside the object or within 1 % of r of its
    /// surface (r_a ≤ [`DEEP_FRACTION`](crate::DEEP_FRACTION) r): only the radial
    /// force acts, pushing out along the nearest face.
    pub deep_penetration: bool,
    /// |F_φ| reached μ F_r and the contact slipped.
    pub slipping: bool,
}

/// One contact after a step: the model's quantities (mm, rad, N) and the world
/// force (world units).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde-serialize",
    derive(serde::Serialize, serde::Deserialize)
)]
pub struct ContactReport {
    /// The finger collider.
    pub finger: ColliderHandle,
    /// The object collider.
    pub object: ColliderHandle,
    /// δ_r \[mm\].
    pub delta_r: f64,
    /// δ_φ \[rad\].
    pub delta_phi: f64,
    /// Material angle φ \[rad\].
    pub phi: f64,
    /// Polar angle ψ of the contact direction in the finger frame \[rad\].
    pub psi: f64,
    /// r_a = r − δ_r: distance finger centre → contact \[mm\].
    pub r_a: f64,
    /// F_r \[N\], including damping.
    pub f_r: f64,
    /// F_φ \[N\].
    pub f_phi: f64,
    /// Force on the object, world units (its opposite acts on the finger).
    pub force: Vector,
    /// Point of application (the contact point on the object's surface), world.
    pub point: Vector,
    /// Torque of `force` about the object body's centre of mass, world units.
    pub torque: Real,
    /// The outline feature touched.
    pub feature: Feature,
    /// Conditions.
    pub flags: ContactFlags,
}

/// A contact beginning or ending.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(
    feature = "serde-serialize",
    derive(serde::Serialize, serde::Deserialize)
)]
pub enum ContactEvent {
    /// A contact began (δ_r became > 0).
    Started {
        /// Finger collider.
        finger: ColliderHandle,
        /// Object collider.
        object: ColliderHandle,
    },
    /// A contact ended (δ_r ≤ 0, or a collider left the pipeline).
    Ended {
        /// Finger collider.
        finger: ColliderHandle,
        /// Object collider.
        object: ColliderHandle,
    },
}
