//! [`SoftFingerPipeline`]: the soft contacts, stepped beside Rapier's own
//! pipeline.

use crate::convert::{f, r, v64, vr};
use crate::error::SoftFingerError;
use crate::finger::SoftFinger;
use crate::geometry::Outline;
use crate::hooks::SoftFingerHooks;
use crate::rapier::prelude::*;
use crate::report::{ContactEvent, ContactFlags, ContactReport};
use softgrasp_model::error::show;
use softgrasp_model::world::wrap_pi;
use softgrasp_model::{InputError, Vec2};
use std::f64::consts::PI;

/// Margin \[rad\] (5°) inside (0, π) at which the shear law is evaluated once
/// the material angle φ reaches the fingertip's base, where (14) is singular.
/// Within it, 1/(φ (π − φ)) is held at its value 5° from the base (9.3 times
/// its value at the apex): a contact pushed past the base then stays as stiff
/// as the law is 5° before it, instead of growing ~800 times stiffer and
/// launching the body in one step.
pub const BASE_MARGIN: f64 = 5.0 * PI / 180.0;

/// Fraction of the radius below which r_a counts as deep penetration: the
/// shear law (14), singular at r_a = 0, is then not applied.
pub const DEEP_FRACTION: f64 = 0.01;

/// A contact whose force changes over a step by more than this fraction keeps
/// its bodies awake: Rapier's sleep test looks at velocities only, and would
/// otherwise freeze an elastic grasp in the middle of a slow swing.
pub const KEEP_AWAKE_FRACTION: f64 = 1e-4;

/// At which configuration the contact geometry of a step is evaluated.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(
    feature = "serde-serialize",
    derive(serde::Serialize, serde::Deserialize)
)]
pub enum ContactTiming {
    /// The step-start poses advanced along the bodies' velocities by α dt,
    /// α = (n − 1)/(2n) for n substeps; symplectic with Rapier's substepping
    /// (see the [crate docs](crate#how-the-force-reaches-rapier)). Equal to
    /// [`Self::StepStart`] when n = 1 or the bodies are at rest.
    #[default]
    Symplectic,
    /// The poses the step starts from.
    StepStart,
}

/// How Rapier's rigid contact between fingers and objects is turned off.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(
    feature = "serde-serialize",
    derive(serde::Serialize, serde::Deserialize)
)]
pub enum PairFilter {
    /// A physics hook returns `None` for finger–object pairs (see
    /// [`SoftFingerHooks`]). Composes with any hooks and collision groups of
    /// the user; Rapier still meets every finger–object pair in its narrow
    /// phase and cannot recycle their contacts.
    #[default]
    Hooks,
    /// Collision groups keep finger–object pairs out of Rapier altogether:
    /// a finger's memberships become `bit` alone and every object's filter
    /// loses `bit`. No hook is needed and Rapier does no work for these
    /// pairs. Exact only when `bit` is used by no other collider and every
    /// collider that should touch a finger has `bit` in its filter (true of
    /// Rapier's default filter, all groups). Set groups before registering.
    CollisionGroups(Group),
}

/// When a step is split into several Rapier steps, for stiff contacts at
/// large time steps.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde-serialize",
    derive(serde::Serialize, serde::Deserialize)
)]
pub struct Substepping {
    /// Largest ω dt allowed per Rapier step, ω being the stiffest contact
    /// mode (an upper estimate from the contacts of the last step). Default 0.5.
    pub max_omega_dt: f64,
    /// Most Rapier steps per step. Default 64; 1 turns splitting off.
    pub max_substeps: usize,
}

impl Default for Substepping {
    fn default() -> Self {
        Self {
            max_omega_dt: 0.5,
            max_substeps: 64,
        }
    }
}

impl Substepping {
    /// Never split a step.
    pub const OFF: Substepping = Substepping {
        max_omega_dt: f64::INFINITY,
        max_substeps: 1,
    };
}

type Key = (u32, u32);

fn key(h: ColliderHandle) -> Key {
    h.0.into_raw_parts()
}

#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde-serialize",
    derive(serde::Serialize, serde::Deserialize)
)]
struct FingerEntry {
    handle: ColliderHandle,
    finger: SoftFinger,
    /// Whether the user had set FILTER_CONTACT_PAIRS on this collider.
    user_filter: bool,
    /// The collision groups the user gave the collider.
    user_groups: InteractionGroups,
    /// cos and sin of the finger's local rotation.
    local: (f64, f64),
}

#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde-serialize",
    derive(serde::Serialize, serde::Deserialize)
)]
struct ObjectEntry {
    handle: ColliderHandle,
    outline: Outline,
    user_groups: InteractionGroups,
}

/// The evolving state of one contact (its report is kept alongside).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde-serialize",
    derive(serde::Serialize, serde::Deserialize)
)]
struct ContactDyn {
    fi: u32,
    oi: u32,
    /// Material angle φ \[rad\].
    phi: f64,
    /// ψ \[rad\], followed continuously.
    psi: f64,
    /// The contact direction in the finger frame (unit), at the last evaluation.
    dir: Vec2,
    /// Perimeter coordinate of the contact at the last evaluation \[mm\].
    s: f64,
    /// r_a at the last evaluation \[mm\].
    r_a: f64,
    /// Set by [`SoftFingerPipeline::set_initial_shear`]: the next evaluation
    /// sets φ from the preset shear, and the contact goes on.
    reshear: bool,
    /// Ends at this step (internal).
    dead: bool,
}

#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde-serialize",
    derive(serde::Serialize, serde::Deserialize)
)]
struct Preset {
    finger: ColliderHandle,
    object: ColliderHandle,
    delta_phi: f64,
}

/// The soft force and torque on one body, world units, summed over its contacts.
#[derive(Clone, Copy, Debug)]
struct Load {
    body: RigidBodyHandle,
    force: Vec2,
    torque: f64,
    /// ω² accumulated over the body's contacts.
    omega2: f64,
}

/// Role of a collider, looked up by its arena index.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
struct Role {
    generation: u32,
    /// 0 none, 1 finger, 2 object.
    kind: u8,
    index: u32,
}

/// A finger or an object, by its index.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Slot {
    Finger(u32),
    Object(u32),
}

/// A registered collider in [`SoftFingerPipeline::gather_order`], with the
/// little the gather needs of its entry copied in (32 bytes), so that the
/// gather reads no finger or object entry: those are read once per step, by
/// the contacts.
#[derive(Clone, Copy, Debug, PartialEq)]
struct GatherItem {
    handle: ColliderHandle,
    /// cos and sin of a finger's local rotation; (1, 0) for an object.
    local: (f64, f64),
    slot: Slot,
}

/// What a step needs of a finger's or an object's collider and body, gathered
/// once per step. Packed into one cache line (64 bytes with `f32`): what
/// Rapier keeps in its `Real` is stored so and widened to `f64` where it is
/// used.
#[derive(Clone, Copy, Debug)]
struct Frame {
    /// cos and sin of the frame: the finger frame (body and local rotation)
    /// or the object collider's rotation (then exactly its pose's rotation).
    rot: (f64, f64),
    /// The collider's world position at the evaluation time.
    translation: Vector,
    /// The body's centre of mass at the evaluation time \[world units\].
    com: Vector,
    /// Effective inverse mass \[1/kg\] and Rapier's effective world inverse
    /// inertia (in world units).
    inv_m: Real,
    inv_i_world: Real,
    /// The parent body's handle (raw parts), if [`Self::HAS_BODY`].
    body: (u32, u32),
    solver_groups: InteractionGroups,
    types: ActiveCollisionTypes,
    ty: RigidBodyType,
    /// [`Self::OK`], [`Self::HAS_BODY`], [`Self::MOVING`], [`Self::FLAGGED`],
    /// [`Self::SLEEP_CLOCK`].
    bits: u8,
}

#[cfg(not(feature = "f64"))]
const _: () = assert!(std::mem::size_of::<Frame>() == 64);

impl Frame {
    /// The collider exists, is enabled and is not a sensor.
    const OK: u8 = 1;
    /// The collider has a parent body.
    const HAS_BODY: u8 = 2;
    /// The body takes part in this step's motion.
    const MOVING: u8 = 4;
    /// The user asked for contact-pair filtering on the collider.
    const FLAGGED: u8 = 8;
    /// The body is counting towards sleep (its velocity is below Rapier's
    /// thresholds).
    const SLEEP_CLOCK: u8 = 16;

    fn ok(&self) -> bool {
        self.bits & Self::OK != 0
    }

    fn moving(&self) -> bool {
        self.bits & Self::MOVING != 0
    }

    fn flagged(&self) -> bool {
        self.bits & Self::FLAGGED != 0
    }

    fn sleep_clock(&self) -> bool {
        self.bits & Self::SLEEP_CLOCK != 0
    }

    fn body(&self) -> Option<RigidBodyHandle> {
        (self.bits & Self::HAS_BODY != 0)
            .then(|| RigidBodyHandle::from_raw_parts(self.body.0, self.body.1))
    }

    /// An object collider's world pose at the evaluation time (a finger's
    /// frame keeps the finger rotation instead; only its translation counts).
    fn object_pose(&self) -> Pose {
        Pose::from_parts(
            self.translation,
            Rotation {
                re: r(self.rot.0),
                im: r(self.rot.1),
            },
        )
    }

    fn com(&self) -> Vec2 {
        v64(self.com)
    }

    /// Effective inverse mass \[1/kg\].
    fn inv_m(&self) -> f64 {
        f(self.inv_m)
    }

    /// Effective inverse inertia \[1/(kg·m²)\].
    fn inv_i(&self, meters_per_unit: f64) -> f64 {
        f(self.inv_i_world) / (meters_per_unit * meters_per_unit)
    }

    /// The collider's position \[world units\]; NaN when it is missing.
    fn centre(&self) -> Vec2 {
        if self.ok() {
            v64(self.translation)
        } else {
            Vec2::new(f64::NAN, f64::NAN)
        }
    }

    /// Whether the collider has moved by more than √`limit2` from `r0`, its
    /// position when the neighbour list was built. A collider that appears or
    /// disappears (NaN on one side) also counts as moved.
    #[allow(clippy::neg_cmp_op_on_partial_ord)] // NaN must count as moved: one comparison
    fn moved_from(&self, r0: Vec2, limit2: f64) -> bool {
        let d = self.centre() - r0;
        // Not within the limit: farther, or NaN.
        !(d.dot(d) <= limit2) && (self.ok() || r0.is_finite())
    }
}

impl Default for Frame {
    fn default() -> Self {
        Self {
            rot: (1.0, 0.0),
            translation: Vector::ZERO,
            com: Vector::ZERO,
            inv_m: 0.0,
            inv_i_world: 0.0,
            body: (0, 0),
            solver_groups: InteractionGroups::all(),
            types: ActiveCollisionTypes::default(),
            ty: RigidBodyType::Fixed,
            bits: 0,
        }
    }
}

/// Reused buffers: no allocation per step once they have grown.
#[derive(Clone, Debug, Default)]
struct Scratch {
    fingers: Vec<Frame>,
    objects: Vec<Frame>,
    /// The stamp of the step each frame was last computed in.
    seen_fingers: Vec<u32>,
    seen_objects: Vec<u32>,
    /// The neighbour list before a rebuild in the walk (see `begin_step`).
    old_neighbours: Vec<(u32, u32)>,
    loads: Vec<Load>,
    wakes: Vec<(RigidBodyHandle, bool)>,
    additions: Vec<(ContactReport, ContactDyn)>,
    merged_reports: Vec<ContactReport>,
    merged_states: Vec<ContactDyn>,
    /// Bodies whose user force and torque were saved before the step.
    saved: Vec<(RigidBodyHandle, Vector, Real)>,
    /// Per body arena index: the stamp of the step that last loaded it, and
    /// its entry in `loads`.
    body_stamp: Vec<(u32, u32)>,
    cells: Vec<(i64, i64, u32)>,
    kinematic: Vec<(RigidBodyHandle, Pose, Pose)>,
}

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
    fingers: Vec<FingerEntry>,
    objects: Vec<ObjectEntry>,
    /// Reports and states of the contacts, in lockstep, sorted by (finger, object) index.
    reports: Vec<ContactReport>,
    states: Vec<ContactDyn>,
    presets: Vec<Preset>,
    events: Vec<ContactEvent>,
    /// Neighbour list: (finger, object) index pairs in order.
    neighbours: Vec<(u32, u32)>,
    /// Centres \[world units\] of fingers and objects when the list was built.
    ref_fingers: Vec<Vec2>,
    ref_objects: Vec<Vec2>,
    neighbours_valid: bool,
    /// Upper estimate of the stiffest contact mode in the last step \[rad/s\].
    omega_max: f64,
    #[cfg_attr(feature = "serde-serialize", serde(skip))]
    roles: Vec<Role>,
    /// Every registered collider once, in arena-index order (the order Rapier
    /// stores colliders, and usually their bodies, in memory): the order
    /// frames are gathered in. Rebuilt with the roles.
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

/// `atan2` of the plugin's own math: `libm`'s with `enhanced-determinism` (the
/// same bits on every platform, as Rapier's math then is), the platform's
/// otherwise.
fn atan2(y: f64, x: f64) -> f64 {
    #[cfg(feature = "enhanced-determinism")]
    return libm::atan2(y, x);
    #[cfg(not(feature = "enhanced-determinism"))]
    return y.atan2(x);
}

/// (sin x, cos x), from `libm` with `enhanced-determinism` (see [`atan2`]).
fn sin_cos(x: f64) -> (f64, f64) {
    #[cfg(feature = "enhanced-determinism")]
    return libm::sincos(x);
    #[cfg(not(feature = "enhanced-determinism"))]
    return x.sin_cos();
}

/// The angle between two unit vectors with cross product `s` and dot product
/// `c`: asin s by its series when the turn is small (|s| < 1e-2, c > 0: error
/// below 1e-19, no division), else `atan2`.
fn turn_angle(s: f64, c: f64) -> f64 {
    if c > 0.0 && s.abs() < 1e-2 {
        let s2 = s * s;
        s * (1.0 + s2 * (1.0 / 6.0 + s2 * (3.0 / 40.0 + s2 * (5.0 / 112.0))))
    } else {
        atan2(s, c)
    }
}

/// (cos x, sin x), by the series for small x (|x| < 1e-2: error below 1e-20).
fn cos_sin(x: f64) -> (f64, f64) {
    if x.abs() < 1e-2 {
        let x2 = x * x;
        (
            1.0 - x2 * (0.5 - x2 * (1.0 / 24.0 - x2 / 720.0)),
            x * (1.0 - x2 * (1.0 / 6.0 - x2 * (1.0 / 120.0 - x2 / 5040.0))),
        )
    } else {
        let (s, c) = sin_cos(x);
        (c, s)
    }
}

impl SoftFingerPipeline {
    /// An empty pipeline for a world measured in metres.
    #[must_use]
    pub fn new() -> Self {
        Self {
            meters_per_unit: 1.0,
            timing: ContactTiming::default(),
            filter: PairFilter::default(),
            substepping: Substepping::default(),
            fingers: Vec::new(),
            objects: Vec::new(),
            reports: Vec::new(),
            states: Vec::new(),
            presets: Vec::new(),
            events: Vec::new(),
            neighbours: Vec::new(),
            ref_fingers: Vec::new(),
            ref_objects: Vec::new(),
            neighbours_valid: false,
            omega_max: 0.0,
            roles: Vec::new(),
            gather_order: Vec::new(),
            roles_dirty: false,
            stamp: 0,
            max_finger_radius: 0.0,
            scratch: Scratch::default(),
        }
    }

    /// The same pipeline for a world whose length unit is `meters` metres
    /// (1.0 for metres, 0.001 for millimetres). Set it before registering.
    #[must_use]
    pub fn with_meters_per_unit(mut self, meters: f64) -> Self {
        self.meters_per_unit = meters;
        self
    }

    /// The same pipeline with another [`ContactTiming`].
    #[must_use]
    pub fn with_timing(mut self, timing: ContactTiming) -> Self {
        self.timing = timing;
        self
    }

    /// The same pipeline with another [`PairFilter`]. Set it before registering.
    #[must_use]
    pub fn with_pair_filter(mut self, filter: PairFilter) -> Self {
        self.filter = filter;
        self
    }

    /// The same pipeline with another [`Substepping`].
    #[must_use]
    pub fn with_substepping(mut self, substepping: Substepping) -> Self {
        self.substepping = substepping;
        self
    }

    /// Metres per world length unit.
    #[must_use]
    pub fn meters_per_unit(&self) -> f64 {
        self.meters_per_unit
    }

    /// The contact timing.
    #[must_use]
    pub fn timing(&self) -> ContactTiming {
        self.timing
    }

    /// How rigid finger–object contact is turned off.
    #[must_use]
    pub fn pair_filter(&self) -> PairFilter {
        self.filter
    }

    /// When steps are split.
    #[must_use]
    pub fn substepping(&self) -> Substepping {
        self.substepping
    }

    /// Upper estimate of the stiffest contact mode in the last step \[rad/s\]:
    /// Σ over a body's contacts of (∂F_r/∂δ_r + ∂F_φ/∂(r_a δ_φ)) (1/m + ρ²/I),
    /// ρ the lever of the contact about the body's centre of mass; the largest
    /// body's square root.
    #[must_use]
    pub fn omega_max(&self) -> f64 {
        self.omega_max
    }

    /// How many Rapier steps a step of `dt` \[s\] is split into.
    #[must_use]
    pub fn substeps_for(&self, dt: f64) -> usize {
        let want = (self.omega_max * dt / self.substepping.max_omega_dt).ceil();
        if want.is_finite() && want > 1.0 {
            (want as usize).min(self.substepping.max_substeps.max(1))
        } else {
            1
        }
    }

    fn mm_per_unit(&self) -> f64 {
        1000.0 * self.meters_per_unit
    }

    fn role(&self, h: ColliderHandle) -> Option<Role> {
        let (i, g) = key(h);
        self.roles
            .get(i as usize)
            .copied()
            .filter(|r| r.kind != 0 && r.generation == g)
    }

    fn finger_index(&self, h: ColliderHandle) -> Option<usize> {
        if self.roles_dirty || (self.roles.is_empty() && !self.fingers.is_empty()) {
            return self
                .fingers
                .binary_search_by_key(&key(h), |e| key(e.handle))
                .ok();
        }
        self.role(h)
            .filter(|r| r.kind == 1)
            .map(|r| r.index as usize)
    }

    fn object_index(&self, h: ColliderHandle) -> Option<usize> {
        if self.roles_dirty || (self.roles.is_empty() && !self.objects.is_empty()) {
            return self
                .objects
                .binary_search_by_key(&key(h), |e| key(e.handle))
                .ok();
        }
        self.role(h)
            .filter(|r| r.kind == 2)
            .map(|r| r.index as usize)
    }

    fn contact_index(&self, finger: ColliderHandle, object: ColliderHandle) -> Option<usize> {
        if self.roles_dirty {
            // Indices are renumbered at the next step; search by handles meanwhile.
            return self
                .reports
                .iter()
                .position(|r| r.finger == finger && r.object == object);
        }
        let (fi, oi) = (
            self.finger_index(finger)? as u32,
            self.object_index(object)? as u32,
        );
        self.states
            .binary_search_by_key(&(fi, oi), |c| (c.fi, c.oi))
            .ok()
    }

    /// After any change of the registered colliders: roles, contact indices
    /// and the neighbour list.
    fn reindex(&mut self) {
        self.roles.clear();
        for (kind, handles) in [
            (
                1u8,
                self.fingers.iter().map(|e| e.handle).collect::<Vec<_>>(),
            ),
            (
                2u8,
                self.objects.iter().map(|e| e.handle).collect::<Vec<_>>(),
            ),
        ] {
            for (index, h) in handles.into_iter().enumerate() {
                let (i, g) = key(h);
                if self.roles.len() <= i as usize {
                    self.roles.resize(i as usize + 1, Role::default());
                }
                self.roles[i as usize] = Role {
                    generation: g,
                    kind,
                    index: index as u32,
                };
            }
        }
        self.gather_order.clear();
        let (fingers, objects) = (&self.fingers, &self.objects);
        self.gather_order
            .extend(self.roles.iter().filter_map(|r| match r.kind {
                1 => Some(GatherItem {
                    handle: fingers[r.index as usize].handle,
                    local: fingers[r.index as usize].local,
                    slot: Slot::Finger(r.index),
                }),
                2 => Some(GatherItem {
                    handle: objects[r.index as usize].handle,
                    local: (1.0, 0.0),
                    slot: Slot::Object(r.index),
                }),
                _ => None,
            }));
        // Contacts refer to fingers and objects by index: renumber, drop the
        // ones whose collider is gone, and restore the order.
        let mut pairs: Vec<(ContactReport, ContactDyn)> = Vec::with_capacity(self.states.len());
        for (rep, st) in self.reports.iter().zip(&self.states) {
            if let (Some(fi), Some(oi)) =
                (self.finger_index(rep.finger), self.object_index(rep.object))
            {
                let mut st = *st;
                st.fi = fi as u32;
                st.oi = oi as u32;
                pairs.push((*rep, st));
            }
        }
        pairs.sort_by_key(|(_, s)| (s.fi, s.oi));
        self.reports = pairs.iter().map(|p| p.0).collect();
        self.states = pairs.iter().map(|p| p.1).collect();
        self.max_finger_radius = self
            .fingers
            .iter()
            .map(|e| e.finger.fingertip.radius)
            .fold(0.0, f64::max);
        self.neighbours_valid = false;
        self.roles_dirty = false;
    }

    /// Whether `a`–`b` is a finger–object pair of this pipeline.
    #[must_use]
    pub fn is_soft_pair(&self, a: ColliderHandle, b: ColliderHandle) -> bool {
        (self.finger_index(a).is_some() && self.object_index(b).is_some())
            || (self.finger_index(b).is_some() && self.object_index(a).is_some())
    }

    /// For a registered finger: whether the user had asked for contact-pair
    /// filtering on it. `None` for other colliders.
    #[must_use]
    pub fn finger_user_filter(&self, h: ColliderHandle) -> Option<bool> {
        self.finger_index(h).map(|i| self.fingers[i].user_filter)
    }

    /// Registers a ball collider as a soft finger. The ball's radius (in
    /// world units) must be the fingertip's radius (mm).
    pub fn insert_finger(
        &mut self,
        collider: ColliderHandle,
        finger: SoftFinger,
        colliders: &mut ColliderSet,
    ) -> Result<(), SoftFingerError> {
        finger.validate()?;
        self.check_unit()?;
        if self.object_index(collider).is_some() || self.finger_index(collider).is_some() {
            return Err(SoftFingerError::AlreadyRegistered(collider));
        }
        let mm = self.mm_per_unit();
        let co = colliders
            .get_mut(collider)
            .ok_or(SoftFingerError::UnknownCollider(collider))?;
        let ball = co
            .shape()
            .as_ball()
            .ok_or(SoftFingerError::FingerNotABall(collider))?;
        let ball_mm = f(ball.radius) * mm;
        let tip_mm = finger.fingertip.radius;
        // The f32 build holds the radius to ~6e-8 relative.
        if (ball_mm - tip_mm).abs() > 1e-5 * tip_mm {
            return Err(SoftFingerError::RadiusMismatch {
                collider,
                ball_mm,
                fingertip_mm: tip_mm,
            });
        }
        let user_filter = co
            .active_hooks()
            .contains(ActiveHooks::FILTER_CONTACT_PAIRS);
        let user_groups = co.collision_groups();
        match self.filter {
            PairFilter::Hooks => {
                co.set_active_hooks(co.active_hooks() | ActiveHooks::FILTER_CONTACT_PAIRS)
            }
            PairFilter::CollisionGroups(bit) => {
                co.set_collision_groups(user_groups.with_memberships(bit))
            }
        }
        let (s, c) = sin_cos(finger.local_rotation);
        let at = self
            .fingers
            .partition_point(|e| key(e.handle) < key(collider));
        self.fingers.insert(
            at,
            FingerEntry {
                handle: collider,
                finger,
                user_filter,
                user_groups,
                local: (c, s),
            },
        );
        self.roles_dirty = true;
        Ok(())
    }

    /// Registers a cuboid or convex-polygon collider as an object fingers can
    /// hold.
    pub fn insert_object(
        &mut self,
        collider: ColliderHandle,
        colliders: &mut ColliderSet,
    ) -> Result<(), SoftFingerError> {
        self.check_unit()?;
        if self.object_index(collider).is_some() || self.finger_index(collider).is_some() {
            return Err(SoftFingerError::AlreadyRegistered(collider));
        }
        let mm = self.mm_per_unit();
        let co = colliders
            .get_mut(collider)
            .ok_or(SoftFingerError::UnknownCollider(collider))?;
        let shape = co.shape();
        let vertices: Vec<Vec2> = if let Some(c) = shape.as_cuboid() {
            let (hx, hy) = (f(c.half_extents.x) * mm, f(c.half_extents.y) * mm);
            vec![
                Vec2::new(hx, -hy),
                Vec2::new(hx, hy),
                Vec2::new(-hx, hy),
                Vec2::new(-hx, -hy),
            ]
        } else if let Some(p) = shape.as_convex_polygon() {
            p.points().iter().map(|&q| v64(q) * mm).collect()
        } else {
            return Err(SoftFingerError::ObjectNotConvexPolygon(collider));
        };
        let outline =
            Outline::new(vertices).ok_or(SoftFingerError::ObjectNotConvexPolygon(collider))?;
        let user_groups = co.collision_groups();
        if let PairFilter::CollisionGroups(bit) = self.filter {
            co.set_collision_groups(user_groups.with_filter(user_groups.filter - bit));
        }
        let at = self
            .objects
            .partition_point(|e| key(e.handle) < key(collider));
        self.objects.insert(
            at,
            ObjectEntry {
                handle: collider,
                outline,
                user_groups,
            },
        );
        self.roles_dirty = true;
        Ok(())
    }

    fn check_unit(&self) -> Result<(), SoftFingerError> {
        if self.meters_per_unit.is_finite() && self.meters_per_unit > 0.0 {
            Ok(())
        } else {
            Err(InputError::new(
                "meters_per_unit",
                show(self.meters_per_unit),
                "must be a finite number > 0",
            )
            .into())
        }
    }

    fn ensure_roles(&mut self) {
        let expected = !(self.fingers.is_empty() && self.objects.is_empty());
        if self.roles_dirty || (expected && self.roles.is_empty()) {
            self.reindex();
        }
    }

    /// Unregisters a finger, ending its contacts and giving the collider back
    /// the hooks flags and collision groups the user had set.
    pub fn remove_finger(
        &mut self,
        collider: ColliderHandle,
        colliders: &mut ColliderSet,
    ) -> Option<SoftFinger> {
        self.ensure_roles();
        let i = self.finger_index(collider)?;
        self.end_contacts(|st| st.fi as usize == i);
        let e = self.fingers.remove(i);
        if let Some(co) = colliders.get_mut(collider) {
            match self.filter {
                PairFilter::Hooks if !e.user_filter => {
                    co.set_active_hooks(co.active_hooks() - ActiveHooks::FILTER_CONTACT_PAIRS);
                }
                PairFilter::CollisionGroups(_) => co.set_collision_groups(e.user_groups),
                PairFilter::Hooks => {}
            }
        }
        self.reindex();
        Some(e.finger)
    }

    /// Unregisters an object, ending its contacts and giving the collider back
    /// its collision groups.
    pub fn remove_object(&mut self, collider: ColliderHandle, colliders: &mut ColliderSet) -> bool {
        self.ensure_roles();
        let Some(i) = self.object_index(collider) else {
            return false;
        };
        self.end_contacts(|st| st.oi as usize == i);
        let e = self.objects.remove(i);
        if let (PairFilter::CollisionGroups(_), Some(co)) =
            (self.filter, colliders.get_mut(collider))
        {
            co.set_collision_groups(e.user_groups);
        }
        self.reindex();
        true
    }

    fn end_contacts(&mut self, pred: impl Fn(&ContactDyn) -> bool) {
        let mut k = 0;
        for j in 0..self.states.len() {
            if pred(&self.states[j]) {
                self.events.push(ContactEvent::Ended {
                    finger: self.reports[j].finger,
                    object: self.reports[j].object,
                });
            } else {
                self.states[k] = self.states[j];
                self.reports[k] = self.reports[j];
                k += 1;
            }
        }
        self.states.truncate(k);
        self.reports.truncate(k);
    }

    /// Presets the shear δ_φ \[rad\] a contact between `finger` and `object`
    /// starts with (instead of the finger's `initial_shear`). An existing
    /// contact of the pair has its material angle reset so that δ_φ takes
    /// this value at the next step; it carries on as the same contact.
    pub fn set_initial_shear(
        &mut self,
        finger: ColliderHandle,
        object: ColliderHandle,
        delta_phi: f64,
    ) -> Result<(), SoftFingerError> {
        if !(delta_phi.is_finite() && delta_phi.abs() < PI) {
            return Err(
                InputError::new("delta_phi", show(delta_phi), "must be in (-pi, pi) rad").into(),
            );
        }
        if let Some(p) = self
            .presets
            .iter_mut()
            .find(|p| p.finger == finger && p.object == object)
        {
            p.delta_phi = delta_phi;
        } else {
            self.presets.push(Preset {
                finger,
                object,
                delta_phi,
            });
        }
        self.ensure_roles();
        if let Some(i) = self.contact_index(finger, object) {
            self.states[i].reshear = true;
        }
        Ok(())
    }

    /// Reports of every contact after the last step, in (finger, object)
    /// handle order.
    #[must_use]
    pub fn reports(&self) -> &[ContactReport] {
        &self.reports
    }

    /// The report of one pair after the last step, if they are in contact.
    #[must_use]
    pub fn report(&self, finger: ColliderHandle, object: ColliderHandle) -> Option<&ContactReport> {
        self.contact_index(finger, object).map(|i| &self.reports[i])
    }

    /// Contacts that began or ended in the last step.
    #[must_use]
    pub fn events(&self) -> &[ContactEvent] {
        &self.events
    }

    /// The plugin's hooks around the user's.
    #[must_use]
    pub fn hooks<'a>(&'a self, user: &'a dyn PhysicsHooks) -> SoftFingerHooks<'a> {
        SoftFingerHooks::new(self, user)
    }

    /// One step of a [`PhysicsWorld`], in place of
    /// [`PhysicsWorld::step_with_events`]. Split into several Rapier steps
    /// when the contacts are too stiff for `dt` (see [`Substepping`]);
    /// position-based kinematic bodies then move to their targets in equal
    /// parts.
    pub fn step_world(
        &mut self,
        world: &mut PhysicsWorld,
        hooks: &dyn PhysicsHooks,
        events: &dyn EventHandler,
    ) {
        let params = world.integration_parameters;
        let dt = f(params.dt);
        let mut k = self.substeps_for(dt);
        if k == 1 {
            self.begin_step(
                &params,
                &mut world.islands,
                &mut world.bodies,
                &world.colliders,
                hooks,
            );
            k = self.substeps_for(dt);
            if k == 1 {
                world.step_with_events(&SoftFingerHooks::new(self, hooks), events);
                self.end_step(&mut world.bodies);
                return;
            }
            // The contacts turned out too stiff for dt (new, or stiffer than
            // last step): undo the forces and split the step after all.
            self.end_step(&mut world.bodies);
        } else {
            // No part of this step has run: the events held are the last step's.
            self.events.clear();
        }
        world.integration_parameters = split_params(&params, k);
        self.collect_kinematic(&world.bodies);
        let mut all_events = std::mem::take(&mut self.events);
        for j in 1..=k {
            self.move_kinematic(&mut world.bodies, j, k);
            self.begin_step(
                &world.integration_parameters,
                &mut world.islands,
                &mut world.bodies,
                &world.colliders,
                hooks,
            );
            world.step_with_events(&SoftFingerHooks::new(self, hooks), events);
            self.end_step(&mut world.bodies);
            all_events.append(&mut self.events);
        }
        self.events = all_events;
        self.flag_started();
        world.integration_parameters = params;
    }

    /// After a split step: a contact that began in any part of it is flagged
    /// `started` (the parts after its first see it as going on).
    fn flag_started(&mut self) {
        for j in 0..self.events.len() {
            if let ContactEvent::Started { finger, object } = self.events[j] {
                if let Some(i) = self.contact_index(finger, object) {
                    self.reports[i].flags.started = true;
                }
            }
        }
    }

    /// One step, in place of [`PhysicsPipeline::step`] (same arguments, the
    /// pipeline first), split like [`Self::step_world`].
    #[allow(clippy::too_many_arguments)]
    pub fn step(
        &mut self,
        pipeline: &mut PhysicsPipeline,
        gravity: Vector,
        integration_parameters: &IntegrationParameters,
        islands: &mut IslandManager,
        broad_phase: &mut BroadPhaseBvh,
        narrow_phase: &mut NarrowPhase,
        bodies: &mut RigidBodySet,
        colliders: &mut ColliderSet,
        impulse_joints: &mut ImpulseJointSet,
        multibody_joints: &mut MultibodyJointSet,
        soft_bodies: &mut SoftBodySet,
        ccd_solver: &mut CCDSolver,
        hooks: &dyn PhysicsHooks,
        events: &dyn EventHandler,
    ) {
        let dt = f(integration_parameters.dt);
        let mut k = self.substeps_for(dt);
        let mut params = *integration_parameters;
        if k == 1 {
            self.begin_step(integration_parameters, islands, bodies, colliders, hooks);
            k = self.substeps_for(dt);
            if k > 1 {
                // Too stiff for dt after all: undo the forces and split the step.
                self.end_step(bodies);
            }
        } else {
            // No part of this step has run: the events held are the last step's.
            self.events.clear();
        }
        let split = k > 1;
        if split {
            params = split_params(integration_parameters, k);
            self.collect_kinematic(bodies);
        }
        let mut all_events = if split {
            std::mem::take(&mut self.events)
        } else {
            Vec::new()
        };
        for j in 1..=k {
            if split {
                self.move_kinematic(bodies, j, k);
                self.begin_step(&params, islands, bodies, colliders, hooks);
            }
            pipeline.step(
                gravity,
                &params,
                islands,
                broad_phase,
                narrow_phase,
                bodies,
                colliders,
                impulse_joints,
                multibody_joints,
                soft_bodies,
                ccd_solver,
                &SoftFingerHooks::new(self, hooks),
                events,
            );
            self.end_step(bodies);
            if split {
                all_events.append(&mut self.events);
            }
        }
        if split {
            self.events = all_events;
            self.flag_started();
        }
    }

    fn collect_kinematic(&mut self, bodies: &RigidBodySet) {
        self.scratch.kinematic.clear();
        for (h, b) in bodies.iter() {
            if b.body_type() == RigidBodyType::KinematicPositionBased
                && b.next_position() != b.position()
            {
                self.scratch
                    .kinematic
                    .push((h, *b.position(), *b.next_position()));
            }
        }
    }

    fn move_kinematic(&self, bodies: &mut RigidBodySet, j: usize, k: usize) {
        for &(h, from, to) in &self.scratch.kinematic {
            if let Some(b) = bodies.get_mut(h) {
                b.set_next_kinematic_position(from.lerp(&to, r(j as f64 / k as f64)));
            }
        }
    }

    /// The first half of a step, for callers that drive Rapier themselves:
    /// updates every contact from the step-start configuration and adds the
    /// soft forces to the bodies. Then step Rapier with [`Self::hooks`] and
    /// call [`Self::end_step`]. (This does not split stiff steps.)
    pub fn begin_step(
        &mut self,
        params: &IntegrationParameters,
        islands: &mut IslandManager,
        bodies: &mut RigidBodySet,
        colliders: &ColliderSet,
        user_hooks: &dyn PhysicsHooks,
    ) {
        self.ensure_roles();
        self.events.clear();
        self.stamp = self.stamp.wrapping_add(1).max(1);
        let dt = f(params.dt);
        let n = params.num_solver_iterations.max(1) as f64;
        let alpha = match self.timing {
            ContactTiming::Symplectic => (n - 1.0) / (2.0 * n),
            ContactTiming::StepStart => 0.0,
        };
        let mut scratch = std::mem::take(&mut self.scratch);
        let mpu = self.meters_per_unit;
        // The neighbour list's staleness test runs as the frames are gathered.
        let skin = self.skin();
        let limit2 = 0.25 * skin * skin;
        let (nf, no) = (self.fingers.len(), self.objects.len());
        let stamp = self.stamp;
        // With a valid neighbour list, each frame is computed when a contact
        // needs it, while the contacts are walked (then it is still in the
        // cache when the contact reads it; an object's again if its pairs lie
        // far apart in the walk), and the frames no contact needed are
        // computed after the walk, for the staleness test alone. Only then is
        // it known whether the list went stale; if so it is rebuilt and the
        // pairs it gained are evaluated (after the walk, below). Otherwise
        // (after a registration) all frames are gathered first and the list
        // is rebuilt before the walk.
        let lazy = self.neighbours_valid
            && self.gather_order.len() == nf + no
            && self.ref_fingers.len() == nf
            && self.ref_objects.len() == no;
        if lazy {
            scratch.seen_fingers.resize(nf, 0);
            scratch.seen_objects.resize(no, 0);
        } else {
            let refs = self.neighbours_valid.then_some(References {
                fingers: &self.ref_fingers,
                objects: &self.ref_objects,
                limit2,
            });
            let moved = gather(
                &mut scratch,
                &self.gather_order,
                (nf, no),
                (bodies, colliders),
                dt,
                alpha,
                refs,
            );
            self.update_neighbours(&mut scratch, moved);
            scratch.seen_fingers.clear();
            scratch.seen_fingers.resize(nf, stamp);
            scratch.seen_objects.clear();
            scratch.seen_objects.resize(no, stamp);
        }
        let mut moved = false;
        scratch.loads.clear();
        scratch.wakes.clear();
        scratch.additions.clear();
        let mut finger_frames = std::mem::take(&mut scratch.fingers);
        let mut object_frames = std::mem::take(&mut scratch.objects);
        let mut seen_fingers = std::mem::take(&mut scratch.seen_fingers);
        let mut seen_objects = std::mem::take(&mut scratch.seen_objects);
        // Borrows the entries field by field, beside the mutable contacts.
        macro_rules! eval_context {
            () => {
                EvalContext {
                    fingers: &self.fingers,
                    objects: &self.objects,
                    presets: &self.presets,
                    mm: self.mm_per_unit(),
                    inv_mm: 1.0 / self.mm_per_unit(),
                    meters_per_unit: mpu,
                    inv_meters_per_unit: 1.0 / mpu,
                    bodies,
                    colliders,
                    user_hooks,
                    stamp,
                }
            };
        }
        let ctx = eval_context!();
        let mut omega_max2 = 0.0f64;
        // How many frames the walk computed (each once).
        let mut seen = 0usize;
        // Lazy frames live in locals, not in the frames' arrays (which are
        // then left as they are, to be refilled by a rebuild): the current
        // finger's, as a finger's pairs are consecutive in the walk, and the
        // last few objects', as an object's pairs are usually close.
        let mut finger_at = usize::MAX;
        let mut finger_fr = Frame::default();
        let mut recent = [(usize::MAX, Frame::default()); 4];
        let mut next_recent = 0;
        // Walk the neighbour list and the contacts together: both are in
        // (finger, object) order, and every contact is a neighbour pair unless
        // the list was just rebuilt without it.
        let (mut i, mut j) = (0usize, 0usize);
        let mut any_dead = false;
        let mut additions = std::mem::take(&mut scratch.additions);
        loop {
            let nk = self.neighbours.get(i).copied();
            let ck = self.states.get(j).map(|s| (s.fi, s.oi));
            let (pair, old) = match (nk, ck) {
                (None, None) => break,
                (Some(a), Some(b)) if a == b => {
                    i += 1;
                    j += 1;
                    (a, Some(j - 1))
                }
                (Some(a), Some(b)) if a < b => {
                    i += 1;
                    (a, None)
                }
                (Some(a), None) => {
                    i += 1;
                    (a, None)
                }
                (_, Some(b)) => {
                    j += 1;
                    (b, Some(j - 1))
                }
            };
            let (fi, oi) = (pair.0 as usize, pair.1 as usize);
            let frames = if lazy {
                if finger_at != fi {
                    let e = &self.fingers[fi];
                    frame(
                        &mut finger_fr,
                        e.handle,
                        Some(e.local),
                        bodies,
                        colliders,
                        dt,
                        alpha,
                    );
                    finger_at = fi;
                    if seen_fingers[fi] != stamp {
                        seen_fingers[fi] = stamp;
                        seen += 1;
                        moved |= finger_fr.moved_from(self.ref_fingers[fi], limit2);
                    }
                }
                let k = match recent.iter().position(|c| c.0 == oi) {
                    Some(k) => k,
                    None => {
                        let k = next_recent;
                        next_recent = (k + 1) % recent.len();
                        let (e, fr) = (&self.objects[oi], &mut recent[k].1);
                        frame(fr, e.handle, None, bodies, colliders, dt, alpha);
                        recent[k].0 = oi;
                        if seen_objects[oi] != stamp {
                            seen_objects[oi] = stamp;
                            seen += 1;
                            moved |= fr.moved_from(self.ref_objects[oi], limit2);
                        }
                        k
                    }
                };
                (&finger_fr, &recent[k].1)
            } else {
                (&finger_frames[fi], &object_frames[oi])
            };
            // The report and state are written where they go, not returned.
            let outcome = match old {
                Some(k) => {
                    let slot = (&mut self.reports[k], &mut self.states[k]);
                    ctx.evaluate(pair, frames, Some(slot), &mut scratch, |_, _| {})
                }
                None => {
                    let (events, additions) = (&mut self.events, &mut additions);
                    ctx.evaluate(pair, frames, None, &mut scratch, |rep, st| {
                        events.push(ContactEvent::Started {
                            finger: rep.finger,
                            object: rep.object,
                        });
                        additions.push((rep, st));
                    })
                }
            };
            match outcome {
                Outcome::Touching(w2) => {
                    omega_max2 = omega_max2.max(w2);
                }
                Outcome::Asleep => {
                    if let Some(k) = old {
                        self.reports[k].flags.started = false;
                    }
                }
                Outcome::None => {
                    if let Some(k) = old {
                        self.events.push(ContactEvent::Ended {
                            finger: self.reports[k].finger,
                            object: self.reports[k].object,
                        });
                        self.states[k].dead = true;
                        any_dead = true;
                    }
                }
            }
        }
        // The frames no contact needed, in arena order: none if the walk
        // computed every frame, and no need once the list is known stale.
        if lazy && !moved && seen < nf + no {
            for item in &self.gather_order {
                let (local, r0) = match item.slot {
                    Slot::Finger(i) if seen_fingers[i as usize] != stamp => {
                        (Some(item.local), self.ref_fingers[i as usize])
                    }
                    Slot::Object(i) if seen_objects[i as usize] != stamp => {
                        (None, self.ref_objects[i as usize])
                    }
                    _ => continue,
                };
                let mut fr = Frame::default();
                frame(&mut fr, item.handle, local, bodies, colliders, dt, alpha);
                moved |= fr.moved_from(r0, limit2);
            }
        }
        if lazy && moved {
            // The list went stale during this step: rebuild it from this
            // step's frames and evaluate the pairs it gained, those neither in
            // the old list nor contacts already (the walk evaluated both; a
            // contact is always a pair of the old list, so the second test
            // only guards against starting a contact twice).
            std::mem::swap(&mut self.neighbours, &mut scratch.old_neighbours);
            scratch.fingers = finger_frames;
            scratch.objects = object_frames;
            // All frames, for the rebuild and the gained pairs.
            gather(
                &mut scratch,
                &self.gather_order,
                (nf, no),
                (bodies, colliders),
                dt,
                alpha,
                None,
            );
            self.update_neighbours(&mut scratch, true);
            finger_frames = std::mem::take(&mut scratch.fingers);
            object_frames = std::mem::take(&mut scratch.objects);
            let old_list = std::mem::take(&mut scratch.old_neighbours);
            let ctx = eval_context!();
            let states = &self.states;
            let (mut a, mut b) = (0usize, 0usize);
            for &pair in &self.neighbours {
                while old_list.get(a).is_some_and(|&q| q < pair) {
                    a += 1;
                }
                while states.get(b).is_some_and(|s| (s.fi, s.oi) < pair) {
                    b += 1;
                }
                if old_list.get(a) == Some(&pair)
                    || states.get(b).is_some_and(|s| (s.fi, s.oi) == pair)
                {
                    continue;
                }
                let frames = (
                    &finger_frames[pair.0 as usize],
                    &object_frames[pair.1 as usize],
                );
                let (events, additions) = (&mut self.events, &mut additions);
                let outcome = ctx.evaluate(pair, frames, None, &mut scratch, |rep, st| {
                    events.push(ContactEvent::Started {
                        finger: rep.finger,
                        object: rep.object,
                    });
                    additions.push((rep, st));
                });
                if let Outcome::Touching(w2) = outcome {
                    omega_max2 = omega_max2.max(w2);
                }
            }
            scratch.old_neighbours = old_list;
        }
        scratch.fingers = finger_frames;
        scratch.objects = object_frames;
        self.omega_max = omega_max2.sqrt();
        scratch.additions = additions;
        scratch.seen_fingers = seen_fingers;
        scratch.seen_objects = seen_objects;
        if any_dead {
            let mut k = 0;
            for j in 0..self.states.len() {
                if !self.states[j].dead {
                    self.states[k] = self.states[j];
                    self.reports[k] = self.reports[j];
                    k += 1;
                }
            }
            self.states.truncate(k);
            self.reports.truncate(k);
        }
        if !scratch.additions.is_empty() {
            merge_additions(&mut self.reports, &mut self.states, &mut scratch);
        }
        for &(h, strong) in &scratch.wakes {
            if bodies.get(h).is_some_and(|b| b.is_sleeping()) {
                islands.wake_up(bodies, h, strong);
            } else if let Some(b) = bodies.get_mut(h) {
                b.wake_up(strong);
            }
        }
        scratch.saved.clear();
        for l in &scratch.loads {
            let Some(b) = bodies.get_mut(l.body) else {
                continue;
            };
            scratch
                .saved
                .push((l.body, b.user_force(), b.user_torque()));
            b.add_force(vr(l.force), false);
            b.add_torque(r(l.torque), false);
        }
        self.scratch = scratch;
    }

    /// The second half of a step: gives every body back exactly the user
    /// force and torque it had before [`Self::begin_step`].
    pub fn end_step(&mut self, bodies: &mut RigidBodySet) {
        for &(h, force, torque) in &self.scratch.saved {
            if let Some(b) = bodies.get_mut(h) {
                b.reset_forces(false);
                b.reset_torques(false);
                if force != Vector::ZERO {
                    b.add_force(force, false);
                }
                if torque != 0.0 {
                    b.add_torque(torque, false);
                }
            }
        }
        self.scratch.saved.clear();
    }

    /// Skin of the neighbour list \[world units\]: half the largest finger radius.
    fn skin(&self) -> f64 {
        0.5 * (self.max_finger_radius / self.mm_per_unit())
    }

    /// Rebuilds the neighbour list if it is stale: after a registration, or
    /// when a finger or object has moved by more than half the skin (`moved`,
    /// from [`gather`] or from the walk over the pairs in
    /// [`Self::begin_step`]), from the frames [`gather`] left in `scratch`.
    fn update_neighbours(&mut self, scratch: &mut Scratch, moved: bool) {
        if self.neighbours_valid && !moved {
            return;
        }
        let mm = self.mm_per_unit();
        let max_r = self.max_finger_radius / mm;
        let skin = self.skin();
        // Rebuild on a grid of cells as wide as the largest reach.
        self.ref_fingers.clear();
        self.ref_fingers
            .extend(scratch.fingers.iter().map(Frame::centre));
        self.ref_objects.clear();
        self.ref_objects
            .extend(scratch.objects.iter().map(Frame::centre));
        let bound = |e: &ObjectEntry| e.outline.bounding_radius() / mm;
        let max_bound = self.objects.iter().map(bound).fold(0.0, f64::max);
        let cell = (max_bound + max_r + skin).max(1e-12);
        let cell_of = |p: Vec2| ((p.x / cell).floor() as i64, (p.y / cell).floor() as i64);
        let cells = &mut scratch.cells;
        cells.clear();
        for (oi, p) in self.ref_objects.iter().enumerate() {
            if p.is_finite() {
                let (cx, cy) = cell_of(*p);
                cells.push((cx, cy, oi as u32));
            }
        }
        cells.sort_unstable();
        self.neighbours.clear();
        for (fi, fe) in self.fingers.iter().enumerate() {
            let p = self.ref_fingers[fi];
            if !p.is_finite() {
                continue;
            }
            let reach_f = fe.finger.fingertip.radius / mm + skin;
            let (cx, cy) = cell_of(p);
            let start = self.neighbours.len();
            for x in cx - 1..=cx + 1 {
                let lo = cells.partition_point(|c| (c.0, c.1) < (x, cy - 1));
                let hi = cells.partition_point(|c| (c.0, c.1) <= (x, cy + 1));
                for c in &cells[lo..hi] {
                    let oi = c.2 as usize;
                    let d = p - self.ref_objects[oi];
                    let oe = &self.objects[oi];
                    let reach = reach_f + bound(oe);
                    // A pair the user's collision groups exclude never
                    // touches (the groups are kept from registration).
                    if d.dot(d) < reach * reach && fe.user_groups.test(oe.user_groups) {
                        self.neighbours.push((fi as u32, oi as u32));
                    }
                }
            }
            self.neighbours[start..].sort_unstable();
        }
        self.neighbours_valid = true;
    }
}

/// The positions the neighbour list was built from \[world units\], and the
/// squared distance that makes it stale.
#[derive(Clone, Copy)]
struct References<'a> {
    fingers: &'a [Vec2],
    objects: &'a [Vec2],
    limit2: f64,
}

/// Gathers all at once, when the neighbour list is rebuilt (after a
/// registration, before the contacts; or after the walk over the pairs, when
/// the list went stale in it: see [`SoftFingerPipeline::begin_step`]), what
/// the contacts need of each registered collider and its body into
/// `scratch.fingers` and `scratch.objects`, visiting the colliders in
/// `order`: arena order, so that Rapier's colliders and bodies are read in
/// one forward pass, the way they lie in memory. With `refs`, returns
/// whether any collider moved by more than the limit or the number of
/// colliders changed; without, returns true.
fn gather(
    scratch: &mut Scratch,
    order: &[GatherItem],
    (fingers, objects): (usize, usize),
    (bodies, colliders): (&RigidBodySet, &ColliderSet),
    dt: f64,
    alpha: f64,
    refs: Option<References>,
) -> bool {
    // `order` lists each collider once unless a stale registration shares an
    // arena slot with a newer one; then the stale one has no slot in `order`
    // and must read as missing, not keep last step's frame.
    let complete = order.len() == fingers + objects;
    let (out_f, out_o) = (&mut scratch.fingers, &mut scratch.objects);
    if !complete || out_f.len() != fingers {
        out_f.clear();
        out_f.resize(fingers, Frame::default());
    }
    if !complete || out_o.len() != objects {
        out_o.clear();
        out_o.resize(objects, Frame::default());
    }
    let check = refs.is_some();
    let (ref_f, ref_o, limit2) = refs.map_or((&[][..], &[][..], 0.0), |r| {
        (r.fingers, r.objects, r.limit2)
    });
    let mut moved = !check;
    for item in order {
        let (fr, r0) = match item.slot {
            Slot::Finger(i) => {
                let i = i as usize;
                let out = &mut out_f[i];
                frame(
                    out,
                    item.handle,
                    Some(item.local),
                    bodies,
                    colliders,
                    dt,
                    alpha,
                );
                (&out_f[i], ref_f.get(i))
            }
            Slot::Object(i) => {
                let i = i as usize;
                frame(
                    &mut out_o[i],
                    item.handle,
                    None,
                    bodies,
                    colliders,
                    dt,
                    alpha,
                );
                (&out_o[i], ref_o.get(i))
            }
        };
        if check && !moved {
            moved = r0.is_none_or(|&r0| fr.moved_from(r0, limit2));
        }
    }
    if let Some(r) = refs {
        moved = moved || r.fingers.len() != fingers || r.objects.len() != objects;
    }
    moved
}

/// One collider's [`Frame`] (see [`gather`]), written in place: the frame
/// is built in its slot, not returned and copied.
#[inline(always)]
fn frame(
    out: &mut Frame,
    h: ColliderHandle,
    local: Option<(f64, f64)>,
    bodies: &RigidBodySet,
    colliders: &ColliderSet,
    dt: f64,
    alpha: f64,
) {
    let Some(co) = colliders
        .get(h)
        .filter(|c| c.is_enabled() && !c.is_sensor())
    else {
        *out = Frame::default();
        return;
    };
    let handle = co.parent();
    let body = handle.and_then(|p| bodies.get(p));
    // Rapier keeps rotations unit to the precision of its `Real`.
    let unit = |q: Rotation| (f(q.re), f(q.im));
    let ty = body.map_or(RigidBodyType::Fixed, |b| b.body_type());
    // The collider's translation, and the rotation its frame turns with: a
    // finger's body's (the collider's without a body), an object collider's
    // own. A fixed body needs its pose only; the collider's pose on it is
    // `bp * rel` (`Pose` multiplication), written out so that only the
    // rotation used is computed.
    let (translation, rotation, bpose) = if ty == RigidBodyType::Fixed {
        match (body, co.position_wrt_parent()) {
            (Some(b), Some(rel)) => {
                let bp = *b.position();
                let translation = bp.translation + bp.rotation.transform_vector(rel.translation);
                let rotation = match local {
                    Some(_) => bp.rotation,
                    None => bp.rotation * rel.rotation,
                };
                (translation, rotation, Some(bp))
            }
            _ => (co.position().translation, co.position().rotation, None),
        }
    } else {
        let (pose, bpose) = collider_pose(co, body, dt, alpha);
        let rotation = match (local, bpose) {
            (Some(_), Some(bp)) => bp.rotation,
            _ => pose.rotation,
        };
        (pose.translation, rotation, bpose)
    };
    out.rot = match local {
        Some((lc, ls)) => {
            let (bc, bs) = unit(rotation);
            (bc * lc - bs * ls, bs * lc + bc * ls)
        }
        None => unit(rotation),
    };
    out.translation = translation;
    out.solver_groups = co.solver_groups();
    out.types = co.active_collision_types();
    out.ty = ty;
    let mut bits = Frame::OK;
    if co
        .active_hooks()
        .contains(ActiveHooks::FILTER_CONTACT_PAIRS)
    {
        bits |= Frame::FLAGGED;
    }
    out.body = match handle {
        Some(h) => {
            bits |= Frame::HAS_BODY;
            h.into_raw_parts()
        }
        None => (0, 0),
    };
    // The centre of mass, masses and sleep state matter for moving bodies
    // only (the contacts load and wake dynamic bodies alone).
    match (body, ty == RigidBodyType::Fixed) {
        (Some(b), false) => {
            if moving(b) {
                bits |= Frame::MOVING;
            }
            if b.activation().time_since_can_sleep > 0.0 {
                bits |= Frame::SLEEP_CLOCK;
            }
            let mp = b.mass_properties();
            out.com = match (alpha == 0.0, bpose) {
                (false, Some(bp)) => bp.transform_point(mp.local_mprops.local_com),
                _ => mp.world_com,
            };
            out.inv_m = mp.effective_inv_mass.x.max(mp.effective_inv_mass.y);
            out.inv_i_world = mp.effective_world_inv_inertia;
        }
        _ => {
            out.com = Vector::ZERO;
            out.inv_m = 0.0;
            out.inv_i_world = 0.0;
        }
    }
    out.bits = bits;
}

/// Integration parameters for one of `k` equal parts of a step.
fn split_params(params: &IntegrationParameters, k: usize) -> IntegrationParameters {
    let mut p = *params;
    p.dt = r(f(params.dt) / k as f64);
    // Keep the solver's own substep length: the user's n substeps spread over k steps.
    p.num_solver_iterations = params.num_solver_iterations.div_ceil(k).max(1);
    p
}

/// Inserts the new contacts into the sorted contact lists.
fn merge_additions(
    reports: &mut Vec<ContactReport>,
    states: &mut Vec<ContactDyn>,
    scratch: &mut Scratch,
) {
    scratch.additions.sort_by_key(|(_, s)| (s.fi, s.oi));
    scratch.merged_reports.clear();
    scratch.merged_states.clear();
    let (mut a, mut b) = (0, 0);
    while a < states.len() || b < scratch.additions.len() {
        let take_old = b >= scratch.additions.len()
            || (a < states.len()
                && (states[a].fi, states[a].oi)
                    < (scratch.additions[b].1.fi, scratch.additions[b].1.oi));
        if take_old {
            scratch.merged_reports.push(reports[a]);
            scratch.merged_states.push(states[a]);
            a += 1;
        } else {
            scratch.merged_reports.push(scratch.additions[b].0);
            scratch.merged_states.push(scratch.additions[b].1);
            b += 1;
        }
    }
    std::mem::swap(reports, &mut scratch.merged_reports);
    std::mem::swap(states, &mut scratch.merged_states);
}

enum Outcome {
    /// In contact (the new report and state went to the caller's sink): the
    /// largest ω² of its bodies.
    Touching(f64),
    /// Nothing moved: the contact is kept as it was.
    Asleep,
    /// Not in contact.
    None,
}

struct EvalContext<'a> {
    fingers: &'a [FingerEntry],
    objects: &'a [ObjectEntry],
    presets: &'a [Preset],
    mm: f64,
    inv_mm: f64,
    meters_per_unit: f64,
    inv_meters_per_unit: f64,
    bodies: &'a RigidBodySet,
    colliders: &'a ColliderSet,
    user_hooks: &'a dyn PhysicsHooks,
    stamp: u32,
}

/// Adds a load to a body's entry of this step, creating it on first touch;
/// returns the body's accumulated ω² (an entry per body keeps it).
#[inline(always)]
fn add_load(
    scratch: &mut Scratch,
    stamp: u32,
    body: RigidBodyHandle,
    force: Vec2,
    torque: f64,
    omega2: f64,
) -> f64 {
    let i = body.0.into_raw_parts().0 as usize;
    if scratch.body_stamp.len() <= i {
        scratch.body_stamp.resize(i + 1, (0, 0));
    }
    let slot = &mut scratch.body_stamp[i];
    if slot.0 == stamp {
        let l = &mut scratch.loads[slot.1 as usize];
        l.force = l.force + force;
        l.torque += torque;
        l.omega2 += omega2;
        l.omega2
    } else {
        *slot = (stamp, scratch.loads.len() as u32);
        // As accumulated from 0 (which turns −0 into +0).
        let omega2 = 0.0 + omega2;
        scratch.loads.push(Load {
            body,
            force,
            torque,
            omega2,
        });
        omega2
    }
}

/// Whether a body takes part in this step's motion.
fn moving(b: &RigidBody) -> bool {
    match b.body_type() {
        RigidBodyType::Fixed => false,
        RigidBodyType::Dynamic => !b.is_sleeping(),
        _ => b.is_moving() || b.next_position() != b.position(),
    }
}

/// A body's pose at the fraction `alpha` of a step of `dt` \[s\].
fn eval_body_pose(b: &RigidBody, dt: f64, alpha: f64) -> Pose {
    if alpha == 0.0 {
        return *b.position();
    }
    match b.body_type() {
        RigidBodyType::Fixed => *b.position(),
        RigidBodyType::KinematicPositionBased => b.position().lerp(b.next_position(), r(alpha)),
        _ => {
            let tau = alpha * dt;
            let w = f(b.angvel());
            if w == 0.0 && b.linvel() == Vector::ZERO {
                return *b.position();
            }
            let (c, s) = cos_sin(w * tau);
            let turn = Rotation { re: r(c), im: r(s) };
            let com = b.center_of_mass();
            let origin = b.position().translation;
            let moved = com + b.linvel() * r(tau) + turn * (origin - com);
            Pose::from_parts(moved, turn * b.position().rotation)
        }
    }
}

/// A collider's world pose at the fraction `alpha` of the step, and its
/// body's pose.
fn collider_pose(
    co: &Collider,
    body: Option<&RigidBody>,
    dt: f64,
    alpha: f64,
) -> (Pose, Option<Pose>) {
    match (body, co.position_wrt_parent()) {
        (Some(b), Some(rel)) => {
            let bp = eval_body_pose(b, dt, alpha);
            (bp * *rel, Some(bp))
        }
        _ => (*co.position(), None),
    }
}

impl EvalContext<'_> {
    /// One pair: `old` is its last report and its state, if it was in
    /// contact; when it touches, the new report and state are written there
    /// (in place), or go to `emit` for a new contact.
    fn evaluate(
        &self,
        (fi, oi): (u32, u32),
        (ff, of): (&Frame, &Frame),
        slot: Option<(&mut ContactReport, &mut ContactDyn)>,
        scratch: &mut Scratch,
        emit: impl FnOnce(ContactReport, ContactDyn),
    ) -> Outcome {
        let old = slot.as_ref().map(|(rep, st)| (rep.force, **st));
        let fe = &self.fingers[fi as usize];
        let oe = &self.objects[oi as usize];
        // The user's collision groups of the pair need no test: they are
        // fixed at registration, and a pair they exclude is never in the
        // neighbour list, so it never starts a contact.
        if !ff.ok() || !of.ok() {
            return Outcome::None;
        }
        // Solver groups say whether Rapier computes contact forces for a pair;
        // the soft contact is one.
        if !ff.solver_groups.test(of.solver_groups) {
            return Outcome::None;
        }
        let (t1, t2) = (ff.ty, of.ty);
        // Rapier's narrow phase asks `test` of either collider's types; the
        // test is one bit lookup per order of the pair, so asking it of the
        // union of the two is the same question, asked once.
        if !(ff.types | of.types).test(t1, t2) {
            return Outcome::None;
        }
        if fe.user_filter || of.flagged() {
            let ctx = PairFilterContext {
                bodies: self.bodies,
                colliders: self.colliders,
                collider1: fe.handle,
                collider2: oe.handle,
                rigid_body1: ff.body(),
                rigid_body2: of.body(),
            };
            if self.user_hooks.filter_contact_pair(&ctx).is_none() {
                return Outcome::None;
            }
        }
        // Sleep: nothing to do while neither side moves.
        let reshear = old.is_some_and(|(_, s)| s.reshear);
        if !ff.moving() && !of.moving() && old.is_some() && !reshear {
            return Outcome::Asleep;
        }
        let object_dynamic = t2 == RigidBodyType::Dynamic;
        let finger_dynamic = t1 == RigidBodyType::Dynamic;
        if ff.moving() && object_dynamic && !of.moving() {
            if let Some(h) = of.body() {
                scratch.wakes.push((h, true));
            }
        }
        if of.moving() && finger_dynamic && !ff.moving() {
            if let Some(h) = ff.body() {
                scratch.wakes.push((h, false));
            }
        }

        let mm = self.mm;
        let centre = ff.translation;
        let of_pose = of.object_pose();
        let c_local = v64(of_pose.inverse_transform_point(centre)) * mm;
        let touch = oe.outline.touch(c_local);
        let finger = &fe.finger;
        let tip = finger.fingertip;
        let radius = tip.radius;
        let delta_r = radius - touch.r_a;
        if delta_r <= 0.0 {
            return Outcome::None;
        }
        let deep = touch.r_a <= DEEP_FRACTION * radius;
        // Contact direction in the world, then in the finger frame.
        let (oc, os) = of.rot;
        let d = touch.direction;
        let u = Vec2::new(oc * d.x - os * d.y, os * d.x + oc * d.y);
        let (fc, fs) = ff.rot;
        let dir = Vec2::new(fc * u.x + fs * u.y, -fs * u.x + fc * u.y);
        let continuing = old.filter(|_| !reshear);
        // One division serves the rolling step (1/r_mid), the shear law
        // (1/(w r_a)) and the stiffness estimate (1/r_a): see `inv` below.
        let r_mid = match continuing {
            Some((_, st)) if st.r_a > 0.0 => 0.5 * (st.r_a + touch.r_a),
            _ => touch.r_a,
        };
        let (mut phi, psi, started) = match continuing {
            Some((_, st)) => (
                st.phi,
                st.psi + turn_angle(st.dir.cross(dir), st.dir.dot(dir)),
                false,
            ),
            None => {
                let init = self
                    .presets
                    .iter()
                    .find(|q| q.finger == fe.handle && q.object == oe.handle)
                    .map_or(finger.initial_shear, |q| q.delta_phi);
                // In (−π, π], so that a new contact's φ = ψ + δ_φ lands in
                // (0, π) whatever turn the frame angle is written with.
                let psi = atan2(dir.y, dir.x);
                (psi + init, psi, old.is_none())
            }
        };
        // The material angle rolls by −Δs / (r − δ_r) (NOTES section 4), with
        // r − δ_r at the step's middle. w is evaluated at the φ before the
        // step's roll: the product below needs it first, and the change is
        // O(Δθ), absorbed in the next step's value.
        let w_pre = {
            let p = phi.clamp(BASE_MARGIN, PI - BASE_MARGIN);
            p * (PI - p)
        };
        let inv = 1.0 / (w_pre * touch.r_a * r_mid);
        if let (Some((_, st)), false) = (continuing, deep) {
            phi -= oe.outline.ds(st.s, touch.s) * (inv * w_pre * touch.r_a);
        }
        let mut delta_phi = phi - psi;
        let mut psi = psi;
        if delta_phi.abs() > PI {
            delta_phi = wrap_pi(delta_phi);
            psi = phi - delta_phi;
        }
        let at_base = phi <= BASE_MARGIN || phi >= PI - BASE_MARGIN;
        let phi_eval = phi.clamp(BASE_MARGIN, PI - BASE_MARGIN);
        let shear_c = tip.shear_coefficient();
        let mut f_r = tip.radial_force(delta_r);
        let mut f_phi = if deep {
            0.0
        } else {
            tip.shear_force_with(shear_c, delta_r, phi_eval, delta_phi)
                .unwrap_or(0.0)
        };
        let point_w = of_pose.transform_point(vr(touch.point * self.inv_mm));
        if finger.radial_damping > 0.0 {
            let velocity = |h: Option<RigidBodyHandle>, at: Vector| {
                h.and_then(|h| self.bodies.get(h))
                    .map_or(Vector::ZERO, |b| b.velocity_at_point(at))
            };
            let (v_c, v_p) = (velocity(ff.body(), centre), velocity(of.body(), point_w));
            // r_a = (p − c)·u, so dr_a/dt = (v_p − v_c)·u and dδ_r/dt = −dr_a/dt \[mm/s\].
            let rate = -v64(v_p - v_c).dot(u) * mm;
            f_r = (f_r + finger.radial_damping * rate).max(0.0);
        }
        let mut slipping = false;
        if let Some(mu) = finger.friction {
            let limit = mu * f_r;
            if f_phi.abs() > limit {
                slipping = true;
                let scale = if f_phi != 0.0 {
                    limit / f_phi.abs()
                } else {
                    0.0
                };
                delta_phi *= scale;
                phi = psi + delta_phi;
                f_phi = limit.copysign(f_phi);
            }
        }
        // Force on the object [N], then in world units (kg·unit/s²).
        let force_n = u * f_r + u.perp() * f_phi;
        let force_w = force_n * self.inv_meters_per_unit;
        let point = v64(point_w);
        let has_body = |fr: &Frame| fr.body().is_some() && fr.ty != RigidBodyType::Fixed;
        let torque = if has_body(of) {
            (point - of.com()).cross(force_w)
        } else {
            0.0
        };
        // Stiffness of this contact [N/m], and each dynamic body's ω² share:
        // K (1/m + ρ²/I) with ρ the lever about its centre of mass [m].
        // ∂F_φ/∂(r_a δ_φ) = c / (w r_a²) ≈ c · inv, r_mid ≈ r_a (an estimate).
        let k_si = 1000.0 * (2.0 * tip.k_r * PI * delta_r + if deep { 0.0 } else { shear_c * inv });
        let mpu = self.meters_per_unit;
        let share = |fr: &Frame| {
            let rho = point - fr.com();
            k_si * (fr.inv_m() + rho.dot(rho) * mpu * mpu * fr.inv_i(mpu))
        };
        let mut omega2 = 0.0f64;
        if object_dynamic {
            if let Some(h) = of.body() {
                omega2 = omega2.max(add_load(scratch, self.stamp, h, force_w, torque, share(of)));
            }
        }
        if finger_dynamic {
            if let Some(h) = ff.body() {
                let t = (point - ff.com()).cross(-force_w);
                omega2 = omega2.max(add_load(scratch, self.stamp, h, -force_w, t, share(ff)));
            }
        }
        // Keep the pair awake while its force is still changing. Only bodies
        // whose sleep clock runs need it reset: without one, nothing to test.
        let clock_o = object_dynamic && of.sleep_clock();
        let clock_f = finger_dynamic && ff.sleep_clock();
        if let (Some((old_force, _)), true) = (old, clock_o || clock_f) {
            let change = v64(old_force) - force_w;
            if change.dot(change) > KEEP_AWAKE_FRACTION * KEEP_AWAKE_FRACTION * force_w.dot(force_w)
            {
                for h in [of.body().filter(|_| clock_o), ff.body().filter(|_| clock_f)]
                    .into_iter()
                    .flatten()
                {
                    scratch.wakes.push((h, true));
                }
            }
        }
        let report = ContactReport {
            finger: fe.handle,
            object: oe.handle,
            delta_r,
            delta_phi,
            phi,
            psi,
            r_a: touch.r_a,
            f_r,
            f_phi,
            force: vr(force_w),
            point: point_w,
            torque: r(torque),
            feature: touch.feature,
            flags: ContactFlags {
                started,
                at_base,
                deep_penetration: deep,
                slipping,
            },
        };
        let state = ContactDyn {
            fi,
            oi,
            phi,
            psi,
            dir,
            s: touch.s,
            r_a: touch.r_a,
            reshear: false,
            dead: false,
        };
        match slot {
            Some((rep, st)) => {
                *rep = report;
                *st = state;
            }
            None => emit(report, state),
        }
        Outcome::Touching(omega2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn collision_types_of_the_union_answer_as_either_collider_does() {
        // The contact asks `test` once, of the union of the two colliders'
        // types, where Rapier's narrow phase asks it of each: the same answer
        // for every combination of the six flags on either side and every
        // pair of body types (the soft frame included).
        let flags = [
            ActiveCollisionTypes::DYNAMIC_DYNAMIC,
            ActiveCollisionTypes::DYNAMIC_KINEMATIC,
            ActiveCollisionTypes::DYNAMIC_FIXED,
            ActiveCollisionTypes::KINEMATIC_KINEMATIC,
            ActiveCollisionTypes::KINEMATIC_FIXED,
            ActiveCollisionTypes::FIXED_FIXED,
        ];
        let set = |mask: usize| {
            (0..flags.len())
                .filter(|k| mask >> k & 1 == 1)
                .fold(ActiveCollisionTypes::empty(), |acc, k| acc | flags[k])
        };
        let types = [
            RigidBodyType::Dynamic,
            RigidBodyType::Fixed,
            RigidBodyType::KinematicPositionBased,
            RigidBodyType::KinematicVelocityBased,
            RigidBodyType::SoftFrame,
        ];
        let (mut allowed, mut refused) = (0, 0);
        for a in 0..1 << flags.len() {
            for b in 0..1 << flags.len() {
                let (ta, tb) = (set(a), set(b));
                for &t1 in &types {
                    for &t2 in &types {
                        let either = ta.test(t1, t2) || tb.test(t1, t2);
                        assert_eq!(
                            (ta | tb).test(t1, t2),
                            either,
                            "{ta:?} {tb:?} {t1:?} {t2:?}"
                        );
                        if either {
                            allowed += 1;
                        } else {
                            refused += 1;
                        }
                    }
                }
            }
        }
        // Both answers occur, so the comparison means something.
        assert!(allowed > 0 && refused > 0);
    }
}
