//! What a [`SoftFingerPipeline`](super::SoftFingerPipeline) keeps: the
//! registered fingers and objects, the contacts' state between steps, and
//! the buffers a step reuses.

use super::frame::Frames;
use crate::finger::SoftFinger;
use crate::geometry::Outline;
use crate::rapier::prelude::*;
use crate::report::ContactReport;
use softgrasp_model::{Fingertip, Vec2};

/// A collider handle's arena index and generation: the order fingers,
/// objects and contacts are kept in.
pub(super) type Key = (u32, u32);

pub(super) fn key(h: ColliderHandle) -> Key {
    h.0.into_raw_parts()
}

#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde-serialize",
    derive(serde::Serialize, serde::Deserialize)
)]
pub(super) struct FingerEntry {
    pub(super) handle: ColliderHandle,
    pub(super) finger: SoftFinger,
    /// The fingertip: radius \[mm\] read from the ball, stiffness from `finger`.
    pub(super) fingertip: Fingertip,
    /// Whether the user had set FILTER_CONTACT_PAIRS on this collider.
    pub(super) user_filter: bool,
    /// The collision groups the user gave the collider.
    pub(super) user_groups: InteractionGroups,
    /// cos and sin of the finger's local rotation.
    pub(super) local: (f64, f64),
}

#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde-serialize",
    derive(serde::Serialize, serde::Deserialize)
)]
pub(super) struct ObjectEntry {
    pub(super) handle: ColliderHandle,
    pub(super) outline: Outline,
    pub(super) user_groups: InteractionGroups,
}

/// The evolving state of one contact (its report is kept alongside).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde-serialize",
    derive(serde::Serialize, serde::Deserialize)
)]
pub(super) struct ContactDyn {
    /// The finger's and the object's index.
    pub(super) fi: u32,
    pub(super) oi: u32,
    /// Material angle φ \[rad\].
    pub(super) phi: f64,
    /// ψ \[rad\], followed continuously.
    pub(super) psi: f64,
    /// The contact direction in the finger frame (unit), at the last evaluation.
    pub(super) dir: Vec2,
    /// Perimeter coordinate of the contact at the last evaluation \[mm\].
    pub(super) s: f64,
    /// r_a at the last evaluation \[mm\].
    pub(super) r_a: f64,
    /// Set by `set_initial_shear`: the next evaluation sets φ from the
    /// preset shear, and the contact goes on.
    pub(super) reshear: bool,
    /// Ends at this step.
    pub(super) dead: bool,
}

#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde-serialize",
    derive(serde::Serialize, serde::Deserialize)
)]
pub(super) struct Preset {
    pub(super) finger: ColliderHandle,
    pub(super) object: ColliderHandle,
    pub(super) delta_phi: f64,
}

/// A registered collider's part: a finger or an object, by its index.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Member {
    Finger(u32),
    Object(u32),
}

/// The role of a collider, looked up by its arena index; `generation` tells
/// a reused slot from the collider registered in it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct Role {
    pub(super) generation: u32,
    pub(super) member: Member,
}

/// A registered collider in the gather order, with the little the gather
/// needs of its entry copied in, so that a full read of the frames touches
/// no finger or object entry.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct GatherItem {
    pub(super) handle: ColliderHandle,
    /// cos and sin of a finger's local rotation; (1, 0) for an object.
    pub(super) local: (f64, f64),
    pub(super) member: Member,
}

/// The soft force and torque on one body, world units, summed over its contacts.
#[derive(Clone, Copy, Debug)]
pub(super) struct Load {
    pub(super) body: RigidBodyHandle,
    pub(super) force: Vec2,
    pub(super) torque: f64,
    /// ω² accumulated over the body's contacts.
    pub(super) omega2: f64,
}

/// The loads and wake-ups a step's contacts produce.
#[derive(Clone, Debug, Default)]
pub(super) struct Loads {
    pub(super) loads: Vec<Load>,
    /// Per body arena index: the stamp of the step that last loaded it, and
    /// its entry in `loads`.
    pub(super) body_stamp: Vec<(u32, u32)>,
    /// Bodies to wake, and whether strongly.
    pub(super) wakes: Vec<(RigidBodyHandle, bool)>,
    /// A stiff step's changes of velocity before Rapier's step: linear
    /// \[world units/s\] and angular \[rad/s\].
    pub(super) kicks: Vec<(RigidBodyHandle, Vec2, f64)>,
}

/// Reused buffers: no allocation per step once they have grown.
#[derive(Clone, Debug, Default)]
pub(super) struct Scratch {
    pub(super) frames: Frames,
    pub(super) loads: Loads,
    /// The neighbour list before a rebuild during the walk.
    pub(super) old_neighbours: Vec<(u32, u32)>,
    /// Contacts that started this step, before they are merged in.
    pub(super) additions: Vec<(ContactReport, ContactDyn)>,
    pub(super) merged_reports: Vec<ContactReport>,
    pub(super) merged_states: Vec<ContactDyn>,
    /// Bodies whose user force and torque were saved before the step.
    pub(super) saved: Vec<(RigidBodyHandle, Vector, Real)>,
    /// The neighbour grid's cells: (x, y, object index).
    pub(super) cells: Vec<(i64, i64, u32)>,
    /// Position-based kinematic bodies of a split step: start and target.
    pub(super) kinematic: Vec<(RigidBodyHandle, Pose, Pose)>,
    /// The implicit load's buffers.
    pub(super) implicit: ImplicitScratch,
}

/// Coordinates per body in the implicit stage: x, y \[world units\], θ \[rad\].
pub(super) const DOF: usize = 3;

/// One loaded body's W, v, a_ext and cancelling load, each (x, y, θ) in
/// world units.
pub(super) type BodyRows = [[f64; DOF]; 4];

/// The implicit stage's buffers, reused from step to step.
#[derive(Clone, Debug, Default)]
pub(super) struct ImplicitScratch {
    /// Union–find parents over the step's loads (the loaded bodies).
    pub(super) parent: Vec<u32>,
    /// ∂G_row/∂q_col blocks, row-major, by (row load, column load).
    pub(super) blocks: Vec<(u32, u32, [f64; DOF * DOF])>,
    /// Loads sorted by island and body, as (island's first body, body, load),
    /// bodies by arena index: the order the loads were made in (which a
    /// restored snapshot need not repeat) does not reach the solve's rounding.
    pub(super) order: Vec<(u32, u32, u32)>,
    /// Per island root: its first body's arena index.
    pub(super) first: Vec<u32>,
    /// Per load: its island's first body's arena index.
    pub(super) island_of: Vec<u32>,
    /// The blocks by (island, position): each island's together.
    pub(super) block_order: Vec<(u32, u32)>,
    /// Each load's place in its island.
    pub(super) place: Vec<u32>,
    /// The island's matrix and right-hand side.
    pub(super) a: Vec<f64>,
    pub(super) b: Vec<f64>,
    /// The island's explicit velocity change dt (W G + a_ext), and the
    /// diagonal stiffness terms of the matrix with their right-hand side's,
    /// for the guard.
    pub(super) explicit: Vec<f64>,
    pub(super) diagonal: Vec<(f64, f64)>,
    /// Per load: W, v, a_ext and the load that cancels gravity and the
    /// user's force (world units), each (x, y, θ).
    pub(super) bodies: Vec<BodyRows>,
    /// Per load: the elastic energy (world units) of the contacts counted
    /// with it, for its island's energy budget.
    pub(super) stored: Vec<f64>,
    /// Per load: whether Rapier caps the body's spin (it does unless the
    /// body allows fast rotation).
    pub(super) spin_capped: Vec<bool>,
    /// The island's matrix and right-hand side before the elimination.
    pub(super) a0: Vec<f64>,
    pub(super) b0: Vec<f64>,
}
