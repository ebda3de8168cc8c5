//! What a step reads of each registered collider and its body: its
//! [`Frame`], at the configuration the contacts are evaluated at.

use super::math::cos_sin;
use crate::convert::{f, r, v64};
use crate::rapier::prelude::*;
use softgrasp_model::Vec2;

bitflags::bitflags! {
    /// What holds of a frame's collider and body.
    #[derive(Clone, Copy, Debug, PartialEq, Eq)]
    pub(super) struct FrameFlags: u8 {
        /// The collider exists, is enabled and is not a sensor.
        const OK = 1;
        /// The collider has a parent body.
        const HAS_BODY = 2;
        /// The body takes part in this step's motion.
        const MOVING = 4;
        /// The user asked for contact-pair filtering on the collider.
        const FLAGGED = 8;
        /// The body is counting towards sleep (its velocity is below
        /// Rapier's thresholds).
        const SLEEP_CLOCK = 16;
    }
}

/// What a step needs of a finger's or an object's collider and body, read
/// once per step. What Rapier keeps in its `Real` is stored so and widened
/// to `f64` where it is used, which keeps a frame within 64 bytes in the
/// `f32` build.
#[derive(Clone, Copy, Debug)]
pub(super) struct Frame {
    /// cos and sin of the frame: the finger frame (body and local rotation)
    /// or the object collider's rotation (then exactly its pose's rotation).
    pub(super) rot: (f64, f64),
    /// The collider's world position at the evaluation time.
    pub(super) translation: Vector,
    /// The body's centre of mass at the evaluation time \[world units\].
    pub(super) com: Vector,
    /// Effective inverse mass \[1/kg\] and Rapier's effective world inverse
    /// inertia (in world units).
    pub(super) inv_m: Real,
    pub(super) inv_i_world: Real,
    /// The parent body's handle (raw parts), if [`FrameFlags::HAS_BODY`].
    pub(super) body: (u32, u32),
    pub(super) solver_groups: InteractionGroups,
    pub(super) types: ActiveCollisionTypes,
    pub(super) ty: RigidBodyType,
    pub(super) flags: FrameFlags,
}

#[cfg(not(feature = "f64"))]
const _: () = assert!(std::mem::size_of::<Frame>() == 64);

/// Every registered collider's frame, by finger and object index, and the
/// stamp of the step each was last read in.
#[derive(Clone, Debug, Default)]
pub(super) struct Frames {
    pub(super) fingers: Vec<Frame>,
    pub(super) objects: Vec<Frame>,
    pub(super) seen_fingers: Vec<u32>,
    pub(super) seen_objects: Vec<u32>,
}

impl Frame {
    pub(super) fn ok(&self) -> bool {
        self.flags.contains(FrameFlags::OK)
    }

    pub(super) fn moving(&self) -> bool {
        self.flags.contains(FrameFlags::MOVING)
    }

    pub(super) fn flagged(&self) -> bool {
        self.flags.contains(FrameFlags::FLAGGED)
    }

    pub(super) fn sleep_clock(&self) -> bool {
        self.flags.contains(FrameFlags::SLEEP_CLOCK)
    }

    pub(super) fn body(&self) -> Option<RigidBodyHandle> {
        self.flags
            .contains(FrameFlags::HAS_BODY)
            .then(|| RigidBodyHandle::from_raw_parts(self.body.0, self.body.1))
    }

    /// An object collider's world pose at the evaluation time (a finger's
    /// frame keeps the finger rotation instead; only its translation counts).
    pub(super) fn object_pose(&self) -> Pose {
        Pose::from_parts(
            self.translation,
            Rotation {
                re: r(self.rot.0),
                im: r(self.rot.1),
            },
        )
    }

    pub(super) fn com(&self) -> Vec2 {
        v64(self.com)
    }

    /// Effective inverse mass \[1/kg\].
    pub(super) fn inv_m(&self) -> f64 {
        f(self.inv_m)
    }

    /// Effective inverse inertia \[1/(kg·m²)\].
    pub(super) fn inv_i(&self, meters_per_unit: f64) -> f64 {
        f(self.inv_i_world) / (meters_per_unit * meters_per_unit)
    }

    /// The collider's position \[world units\]; NaN when it is missing.
    pub(super) fn centre(&self) -> Vec2 {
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
    pub(super) fn moved_from(&self, r0: Vec2, limit2: f64) -> bool {
        let d = self.centre() - r0;
        // Not within the limit: farther, or NaN.
        !(d.dot(d) <= limit2) && (self.ok() || r0.is_finite())
    }

    /// Reads one collider's frame into `self` (in its slot: a frame is
    /// large, and most are read into the arrays of [`Frames`]). `local` is
    /// a finger's local rotation (cos, sin); `None` for an object.
    #[inline(always)]
    pub(super) fn read(
        &mut self,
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
            *self = Frame::default();
            return;
        };
        let handle = co.parent();
        let body = handle.and_then(|p| bodies.get(p));
        // Rapier keeps rotations unit to the precision of its `Real`.
        let unit = |q: Rotation| (f(q.re), f(q.im));
        let ty = body.map_or(RigidBodyType::Fixed, |b| b.body_type());
        let (translation, rotation, bpose) = evaluation_pose(co, body, ty, local, dt, alpha);
        self.rot = match local {
            Some((lc, ls)) => {
                let (bc, bs) = unit(rotation);
                (bc * lc - bs * ls, bs * lc + bc * ls)
            }
            None => unit(rotation),
        };
        self.translation = translation;
        self.solver_groups = co.solver_groups();
        self.types = co.active_collision_types();
        self.ty = ty;
        let mut flags = FrameFlags::OK;
        if co
            .active_hooks()
            .contains(ActiveHooks::FILTER_CONTACT_PAIRS)
        {
            flags |= FrameFlags::FLAGGED;
        }
        self.body = match handle {
            Some(h) => {
                flags |= FrameFlags::HAS_BODY;
                h.into_raw_parts()
            }
            None => (0, 0),
        };
        self.flags = flags | self.read_body(body, ty, bpose, alpha);
    }

    /// The centre of mass, masses and sleep state of the frame's body: they
    /// matter for moving bodies only (the contacts load and wake dynamic
    /// bodies alone). Returns the flags they set.
    #[inline(always)]
    fn read_body(
        &mut self,
        body: Option<&RigidBody>,
        ty: RigidBodyType,
        bpose: Option<Pose>,
        alpha: f64,
    ) -> FrameFlags {
        let mut flags = FrameFlags::empty();
        match (body, ty == RigidBodyType::Fixed) {
            (Some(b), false) => {
                if moving(b) {
                    flags |= FrameFlags::MOVING;
                }
                if b.activation().time_since_can_sleep > 0.0 {
                    flags |= FrameFlags::SLEEP_CLOCK;
                }
                let mp = b.mass_properties();
                self.com = match (alpha == 0.0, bpose) {
                    (false, Some(bp)) => bp.transform_point(mp.local_mprops.local_com),
                    _ => mp.world_com,
                };
                self.inv_m = mp.effective_inv_mass.x.max(mp.effective_inv_mass.y);
                self.inv_i_world = mp.effective_world_inv_inertia;
            }
            _ => {
                self.com = Vector::ZERO;
                self.inv_m = 0.0;
                self.inv_i_world = 0.0;
            }
        }
        flags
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
            flags: FrameFlags::empty(),
        }
    }
}

/// The collider's translation, the rotation its frame turns with, and its
/// body's pose, at the fraction `alpha` of the step: a finger's frame turns
/// with its body (with the collider where it has none), an object's with the
/// collider. A fixed body needs its pose only; the collider's pose on it is
/// `bp * rel` (`Pose` multiplication), written out so that only the
/// rotation used is computed.
#[inline(always)]
fn evaluation_pose(
    co: &Collider,
    body: Option<&RigidBody>,
    ty: RigidBodyType,
    local: Option<(f64, f64)>,
    dt: f64,
    alpha: f64,
) -> (Vector, Rotation, Option<Pose>) {
    if ty == RigidBodyType::Fixed {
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

/// A body's pose at the fraction `alpha` of a step of `dt` \[s\]. Inlined,
/// as [`collider_pose`]: a call per moving collider cost more than the
/// code.
#[inline(always)]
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
#[inline(always)]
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
