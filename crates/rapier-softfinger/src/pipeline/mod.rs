//! [`SoftFingerPipeline`]: the soft contacts, stepped beside Rapier's own
//! pipeline.
//!
//! One file per concern: the settings ([`config`]), the state kept between
//! steps ([`state`]), registering colliders ([`registration`]), the step and
//! its stages ([`driver`]), splitting stiff steps ([`split`]), the walk over
//! the finger–object pairs ([`walk`]), the neighbour list ([`neighbours`]),
//! what a step reads of each collider ([`frame`]), one contact's evaluation
//! ([`evaluation`]) and the physics hooks ([`hooks`]).

mod cache;
mod config;
mod driver;
mod evaluation;
mod frame;
mod hooks;
mod implicit;
mod math;
mod neighbours;
mod registration;
mod split;
mod state;
mod walk;

pub use config::{
    ContactTiming, DEEP_FRACTION, KEEP_AWAKE_FRACTION, PairFilter, StiffSteps, Substepping,
};
pub use hooks::SoftFingerHooks;

use crate::rapier::prelude::ColliderHandle;
use crate::report::{ContactEvent, ContactReport};
use softgrasp_model::Vec2;
use state::{ContactDyn, FingerEntry, GatherItem, ObjectEntry, Preset, Role, Scratch};

/// The soft-finger contacts of a Rapier world.
///
/// Register finger colliders (balls) with [`Self::insert_finger`] and object
/// colliders (cuboids, convex polygons) with [`Self::insert_object`], then
/// step with [`Self::step`] or [`Self::step_world`] instead of Rapier's own
/// step. Contact state is kept per finger–object pair and iterated in handle
/// order, so runs are deterministic.
///
/// Pairs in reach are found with a neighbour list: every finger–object pair
/// whose bounding circles come within a skin of half the largest finger
/// radius, rebuilt (on a uniform grid) whenever a finger or object has moved
/// by more than half the skin.
#[derive(Clone, Debug)]
#[cfg_attr(
    feature = "serde-serialize",
    derive(serde::Serialize, serde::Deserialize)
)]
pub struct SoftFingerPipeline {
    meters_per_unit: f64,
    timing: ContactTiming,
    filter: PairFilter,
    substepping: Substepping,
    stiff_steps: StiffSteps,
    /// Set while [`Self::step`] splits a step: no load is implicit then.
    #[cfg_attr(feature = "serde-serialize", serde(skip))]
    explicit_only: bool,
    fingers: Vec<FingerEntry>,
    objects: Vec<ObjectEntry>,
    /// Reports and states of the contacts, in lockstep, sorted by (finger, object) index.
    reports: Vec<ContactReport>,
    states: Vec<ContactDyn>,
    presets: Vec<Preset>,
    events: Vec<ContactEvent>,
    /// Colliders whose contacts a removal ended: their bodies are woken at
    /// the next step.
    pending_wakes: Vec<ColliderHandle>,
    /// Neighbour list: (finger, object) index pairs in order.
    neighbours: Vec<(u32, u32)>,
    /// Centres \[world units\] of fingers and objects when the list was built.
    ref_fingers: Vec<Vec2>,
    ref_objects: Vec<Vec2>,
    neighbours_valid: bool,
    /// Upper estimate of the stiffest contact mode in the last step \[rad/s\].
    omega_max: f64,
    /// Each collider's role, by its arena index.
    #[cfg_attr(feature = "serde-serialize", serde(skip))]
    roles: Vec<Option<Role>>,
    /// Every registered collider once, in arena-index order (the order Rapier
    /// stores colliders, and usually their bodies, in memory), so that a
    /// full read of the frames is one forward pass over Rapier's sets.
    /// Rebuilt with the roles.
    #[cfg_attr(feature = "serde-serialize", serde(skip))]
    gather_order: Vec<GatherItem>,
    /// The roles (and contact indices) must be rebuilt before use.
    #[cfg_attr(feature = "serde-serialize", serde(skip))]
    roles_dirty: bool,
    #[cfg_attr(feature = "serde-serialize", serde(skip))]
    stamp: u32,
    /// Largest finger radius \[mm\], set with the roles.
    #[cfg_attr(feature = "serde-serialize", serde(skip))]
    max_finger_radius: f64,
    #[cfg_attr(feature = "serde-serialize", serde(skip))]
    scratch: Scratch,
}

impl Default for SoftFingerPipeline {
    fn default() -> Self {
        Self::new()
    }
}
