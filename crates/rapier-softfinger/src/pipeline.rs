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

/// Margin \[rad\] inside (0, π) at which the shear law is evaluated once the
/// material angle φ reaches the fingertip's base.
pub const BASE_MARGIN: f64 = 1e-3;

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

type Key = (u32, u32);

fn key(h: ColliderHandle) -> Key {
    h.0.into_raw_parts()
}

fn body_key(h: RigidBodyHandle) -> Key {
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
}

#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde-serialize",
    derive(serde::Serialize, serde::Deserialize)
)]
struct ObjectEntry {
    handle: ColliderHandle,
    outline: Outline,
}

#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde-serialize",
    derive(serde::Serialize, serde::Deserialize)
)]
struct ContactState {
    /// Material angle φ \[rad\].
    phi: f64,
    /// Perimeter coordinate of the contact at the last evaluation \[mm\].
    s: f64,
    /// r_a at the last evaluation \[mm\].
    r_a: f64,
    /// The last report (its handles are the pair).
    report: ContactReport,
    /// Set by [`SoftFingerPipeline::set_initial_shear`]: the next evaluation sets φ from the
    /// preset shear, and the contact goes on (no new `Started`).
    #[cfg_attr(feature = "serde-serialize", serde(default))]
    reshear: bool,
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

/// A force and torque for one body, world units.
#[derive(Clone, Copy, Debug)]
struct Load {
    body: RigidBodyHandle,
    force: Vector,
    torque: Real,
}

/// Reused buffers: no allocation per step once they have grown.
#[derive(Clone, Debug, Default)]
struct Scratch {
    candidates: Vec<(usize, usize)>,
    next: Vec<ContactState>,
    loads: Vec<Load>,
    /// Bodies whose user force and torque were saved before the step.
    saved: Vec<(RigidBodyHandle, Vector, Real)>,
}

/// The soft-finger contacts of a Rapier world.
///
/// Register finger colliders (balls) with [`Self::insert_finger`] and object
/// colliders (cuboids, convex polygons) with [`Self::insert_object`], then
/// step with [`Self::step`] or [`Self::step_world`] instead of Rapier's own
/// step. Contact state is kept per finger–object pair and iterated in handle
/// order, so runs are deterministic.
#[derive(Clone, Debug)]
#[cfg_attr(
    feature = "serde-serialize",
    derive(serde::Serialize, serde::Deserialize)
)]
pub struct SoftFingerPipeline {
    meters_per_unit: f64,
    timing: ContactTiming,
    fingers: Vec<FingerEntry>,
    objects: Vec<ObjectEntry>,
    contacts: Vec<ContactState>,
    presets: Vec<Preset>,
    reports: Vec<ContactReport>,
    events: Vec<ContactEvent>,
    /// Whether every registered pair has been examined once (new pairs are
    /// otherwise found through the narrow phase).
    seeded: bool,
    #[cfg_attr(feature = "serde-serialize", serde(skip))]
    scratch: Scratch,
}

impl Default for SoftFingerPipeline {
    fn default() -> Self {
        Self::new()
    }
}

impl SoftFingerPipeline {
    /// An empty pipeline for a world measured in metres.
    #[must_use]
    pub fn new() -> Self {
        Self {
            meters_per_unit: 1.0,
            timing: ContactTiming::default(),
            fingers: Vec::new(),
            objects: Vec::new(),
            contacts: Vec::new(),
            presets: Vec::new(),
            reports: Vec::new(),
            events: Vec::new(),
            seeded: false,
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

    fn mm_per_unit(&self) -> f64 {
        1000.0 * self.meters_per_unit
    }

    fn finger_index(&self, h: ColliderHandle) -> Option<usize> {
        self.fingers
            .binary_search_by_key(&key(h), |e| key(e.handle))
            .ok()
    }

    fn object_index(&self, h: ColliderHandle) -> Option<usize> {
        self.objects
            .binary_search_by_key(&key(h), |e| key(e.handle))
            .ok()
    }

    fn contact_index(
        &self,
        finger: ColliderHandle,
        object: ColliderHandle,
    ) -> Result<usize, usize> {
        self.contacts
            .binary_search_by_key(&(key(finger), key(object)), |c| {
                (key(c.report.finger), key(c.report.object))
            })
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
        co.set_active_hooks(co.active_hooks() | ActiveHooks::FILTER_CONTACT_PAIRS);
        let at = self
            .fingers
            .partition_point(|e| key(e.handle) < key(collider));
        self.fingers.insert(
            at,
            FingerEntry {
                handle: collider,
                finger,
                user_filter,
            },
        );
        self.seeded = false;
        Ok(())
    }

    /// Registers a cuboid or convex-polygon collider as an object fingers can
    /// hold.
    pub fn insert_object(
        &mut self,
        collider: ColliderHandle,
        colliders: &ColliderSet,
    ) -> Result<(), SoftFingerError> {
        self.check_unit()?;
        if self.object_index(collider).is_some() || self.finger_index(collider).is_some() {
            return Err(SoftFingerError::AlreadyRegistered(collider));
        }
        let co = colliders
            .get(collider)
            .ok_or(SoftFingerError::UnknownCollider(collider))?;
        let mm = self.mm_per_unit();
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
        let at = self
            .objects
            .partition_point(|e| key(e.handle) < key(collider));
        self.objects.insert(
            at,
            ObjectEntry {
                handle: collider,
                outline,
            },
        );
        self.seeded = false;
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

    /// Unregisters a finger, ending its contacts and giving the collider back
    /// the hooks flags the user had set.
    pub fn remove_finger(
        &mut self,
        collider: ColliderHandle,
        colliders: &mut ColliderSet,
    ) -> Option<SoftFinger> {
        let i = self.finger_index(collider)?;
        let e = self.fingers.remove(i);
        if let Some(co) = colliders.get_mut(collider) {
            if !e.user_filter {
                co.set_active_hooks(co.active_hooks() - ActiveHooks::FILTER_CONTACT_PAIRS);
            }
        }
        self.drop_contacts(|c| c.report.finger == collider);
        Some(e.finger)
    }

    /// Unregisters an object, ending its contacts.
    pub fn remove_object(&mut self, collider: ColliderHandle) -> bool {
        let Some(i) = self.object_index(collider) else {
            return false;
        };
        self.objects.remove(i);
        self.drop_contacts(|c| c.report.object == collider);
        true
    }

    fn drop_contacts(&mut self, pred: impl Fn(&ContactState) -> bool) {
        let events = &mut self.events;
        self.contacts.retain(|c| {
            if pred(c) {
                events.push(ContactEvent::Ended {
                    finger: c.report.finger,
                    object: c.report.object,
                });
                false
            } else {
                true
            }
        });
        self.reports.retain(|r| {
            !pred(&ContactState {
                phi: 0.0,
                s: 0.0,
                r_a: 0.0,
                report: *r,
                reshear: false,
            })
        });
    }

    /// Presets the shear δ_φ \[rad\] a contact between `finger` and `object`
    /// starts with (instead of the finger's `initial_shear`). An existing
    /// contact of the pair has its material angle reset so that δ_φ takes
    /// this value at the next step.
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
        if let Ok(i) = self.contact_index(finger, object) {
            self.contacts[i].reshear = true;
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
        self.contact_index(finger, object)
            .ok()
            .map(|i| &self.contacts[i].report)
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
    /// [`PhysicsWorld::step_with_events`].
    pub fn step_world(
        &mut self,
        world: &mut PhysicsWorld,
        hooks: &dyn PhysicsHooks,
        events: &dyn EventHandler,
    ) {
        self.begin_step(
            &world.integration_parameters,
            &mut world.islands,
            &world.narrow_phase,
            &mut world.bodies,
            &world.colliders,
            hooks,
        );
        world.step_with_events(&SoftFingerHooks::new(self, hooks), events);
        self.end_step(&mut world.bodies);
    }

    /// One step, in place of [`PhysicsPipeline::step`] (same arguments, the
    /// pipeline first).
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
        self.begin_step(
            integration_parameters,
            islands,
            narrow_phase,
            bodies,
            colliders,
            hooks,
        );
        pipeline.step(
            gravity,
            integration_parameters,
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
    }

    /// The first half of a step, for callers that drive Rapier themselves:
    /// updates every contact from the step-start configuration and adds the
    /// soft forces to the bodies. Then step Rapier with [`Self::hooks`] and
    /// call [`Self::end_step`].
    pub fn begin_step(
        &mut self,
        params: &IntegrationParameters,
        islands: &mut IslandManager,
        narrow_phase: &NarrowPhase,
        bodies: &mut RigidBodySet,
        colliders: &ColliderSet,
        user_hooks: &dyn PhysicsHooks,
    ) {
        self.events.clear();
        let dt = f(params.dt);
        let n = params.num_solver_iterations.max(1) as f64;
        let alpha = match self.timing {
            ContactTiming::Symplectic => (n - 1.0) / (2.0 * n),
            ContactTiming::StepStart => 0.0,
        };
        let mut scratch = std::mem::take(&mut self.scratch);
        self.collect_candidates(narrow_phase, &mut scratch.candidates);
        scratch.next.clear();
        scratch.loads.clear();
        let mut cursor = 0;
        for &(fi, oi) in &scratch.candidates {
            let (fh, oh) = (self.fingers[fi].handle, self.objects[oi].handle);
            // Candidates and contacts are both in (finger, object) key order.
            while cursor < self.contacts.len()
                && (
                    key(self.contacts[cursor].report.finger),
                    key(self.contacts[cursor].report.object),
                ) < (key(fh), key(oh))
            {
                cursor += 1;
            }
            let old = self
                .contacts
                .get(cursor)
                .filter(|c| c.report.finger == fh && c.report.object == oh);
            let ctx = PairContext {
                pipeline: self,
                fi,
                oi,
                old,
                dt,
                alpha,
            };
            match ctx.evaluate(islands, bodies, colliders, user_hooks) {
                Outcome::Touching(state, loads) => {
                    if state.report.flags.started {
                        self.events.push(ContactEvent::Started {
                            finger: fh,
                            object: oh,
                        });
                    }
                    scratch.loads.extend(loads.into_iter().flatten());
                    scratch.next.push(state);
                }
                Outcome::Asleep(state) => scratch.next.push(state),
                Outcome::None => {
                    if old.is_some() {
                        self.events.push(ContactEvent::Ended {
                            finger: fh,
                            object: oh,
                        });
                    }
                }
            }
        }
        std::mem::swap(&mut self.contacts, &mut scratch.next);
        self.reports.clear();
        self.reports.extend(self.contacts.iter().map(|c| c.report));
        apply_loads(&mut scratch, bodies);
        self.scratch = scratch;
    }

    /// The second half of a step: gives every body back exactly the user
    /// force and torque it had before [`Self::begin_step`].
    pub fn end_step(&mut self, bodies: &mut RigidBodySet) {
        for &(h, force, torque) in &self.scratch.saved {
            if let Some(b) = bodies.get_mut(h) {
                b.reset_forces(false);
                b.reset_torques(false);
                b.add_force(force, false);
                b.add_torque(torque, false);
            }
        }
        self.scratch.saved.clear();
    }

    /// Every pair to look at this step, in key order: the pairs in contact,
    /// the narrow phase's finger pairs, and (once after each registration)
    /// every finger–object pair.
    fn collect_candidates(&mut self, narrow_phase: &NarrowPhase, out: &mut Vec<(usize, usize)>) {
        out.clear();
        for c in &self.contacts {
            if let (Some(fi), Some(oi)) = (
                self.finger_index(c.report.finger),
                self.object_index(c.report.object),
            ) {
                out.push((fi, oi));
            }
        }
        for (fi, fe) in self.fingers.iter().enumerate() {
            for pair in narrow_phase.contact_pairs_with(fe.handle) {
                let other = if pair.collider1 == fe.handle {
                    pair.collider2
                } else {
                    pair.collider1
                };
                if let Some(oi) = self.object_index(other) {
                    out.push((fi, oi));
                }
            }
        }
        if !self.seeded {
            for fi in 0..self.fingers.len() {
                for oi in 0..self.objects.len() {
                    out.push((fi, oi));
                }
            }
            self.seeded = true;
        }
        out.sort_unstable();
        out.dedup();
    }
}

/// Adds the loads to their bodies, saving each body's user force and torque
/// first.
fn apply_loads(scratch: &mut Scratch, bodies: &mut RigidBodySet) {
    scratch.loads.sort_by_key(|l| body_key(l.body));
    scratch.saved.clear();
    for l in &scratch.loads {
        let Some(b) = bodies.get_mut(l.body) else {
            continue;
        };
        if scratch.saved.last().is_none_or(|s| s.0 != l.body) {
            scratch
                .saved
                .push((l.body, b.user_force(), b.user_torque()));
        }
        b.add_force(l.force, false);
        b.add_torque(l.torque, false);
    }
}

enum Outcome {
    /// In contact: the new state and the loads on the object and the finger.
    Touching(ContactState, [Option<Load>; 2]),
    /// Nothing moved: the state is kept as it was.
    Asleep(ContactState),
    /// Not in contact.
    None,
}

struct PairContext<'a> {
    pipeline: &'a SoftFingerPipeline,
    fi: usize,
    oi: usize,
    old: Option<&'a ContactState>,
    dt: f64,
    alpha: f64,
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
            let tau = r(alpha * dt);
            let turn = Rotation::new(b.angvel() * tau);
            let com = b.center_of_mass();
            let origin = b.position().translation;
            let moved = com + b.linvel() * tau + turn * (origin - com);
            Pose::from_parts(moved, turn * b.position().rotation)
        }
    }
}

impl PairContext<'_> {
    fn evaluate(
        &self,
        islands: &mut IslandManager,
        bodies: &mut RigidBodySet,
        colliders: &ColliderSet,
        user_hooks: &dyn PhysicsHooks,
    ) -> Outcome {
        let p = self.pipeline;
        let fe = &p.fingers[self.fi];
        let oe = &p.objects[self.oi];
        let (Some(fco), Some(oco)) = (colliders.get(fe.handle), colliders.get(oe.handle)) else {
            return Outcome::None;
        };
        if !fco.is_enabled() || !oco.is_enabled() || fco.is_sensor() || oco.is_sensor() {
            return Outcome::None;
        }
        if !fco.collision_groups().test(oco.collision_groups()) {
            return Outcome::None;
        }
        // Solver groups say whether Rapier computes contact forces for a pair; the soft
        // contact is one.
        if !fco.solver_groups().test(oco.solver_groups()) {
            return Outcome::None;
        }
        let (fb, ob) = (fco.parent(), oco.parent());
        let ty = |h: Option<RigidBodyHandle>| {
            h.and_then(|h| bodies.get(h))
                .map_or(RigidBodyType::Fixed, |b| b.body_type())
        };
        let (t1, t2) = (ty(fb), ty(ob));
        if !(fco.active_collision_types().test(t1, t2) || oco.active_collision_types().test(t1, t2))
        {
            return Outcome::None;
        }
        let object_flagged = oco
            .active_hooks()
            .contains(ActiveHooks::FILTER_CONTACT_PAIRS);
        if fe.user_filter || object_flagged {
            let ctx = PairFilterContext {
                bodies,
                colliders,
                collider1: fe.handle,
                collider2: oe.handle,
                rigid_body1: fb,
                rigid_body2: ob,
            };
            if user_hooks.filter_contact_pair(&ctx).is_none() {
                return Outcome::None;
            }
        }
        // Sleep: nothing to do while neither side moves.
        let finger_moving = fb.and_then(|h| bodies.get(h)).is_some_and(moving);
        let object_moving = ob.and_then(|h| bodies.get(h)).is_some_and(moving);
        if !finger_moving && !object_moving {
            if let Some(old) = self.old.filter(|o| !o.reshear) {
                let mut kept = old.clone();
                kept.report.flags.started = false;
                return Outcome::Asleep(kept);
            }
        }
        let object_dynamic = t2 == RigidBodyType::Dynamic;
        let finger_dynamic = t1 == RigidBodyType::Dynamic;
        if finger_moving && object_dynamic && !object_moving {
            if let Some(h) = ob {
                islands.wake_up(bodies, h, true);
            }
        }
        if object_moving && finger_dynamic && !finger_moving {
            if let Some(h) = fb {
                islands.wake_up(bodies, h, false);
            }
        }

        let mm = p.mm_per_unit();
        let (dt, alpha) = (self.dt, self.alpha);
        let fbody = fb.and_then(|h| bodies.get(h));
        let obody = ob.and_then(|h| bodies.get(h));
        let collider_pose = |body: Option<&RigidBody>, co: &Collider| -> (Pose, Option<Pose>) {
            match (body, co.position_wrt_parent()) {
                (Some(b), Some(rel)) => {
                    let bp = eval_body_pose(b, dt, alpha);
                    (bp * *rel, Some(bp))
                }
                _ => (*co.position(), None),
            }
        };
        let (fpose, fbpose) = collider_pose(fbody, fco);
        let (opose, obpose) = collider_pose(obody, oco);
        let centre = fpose.translation;
        let c_local = v64(opose.inverse_transform_point(centre)) * mm;
        let touch = oe.outline.touch(c_local);
        let finger = &fe.finger;
        let tip = finger.fingertip;
        let radius = tip.radius;
        let delta_r = radius - touch.r_a;
        if delta_r <= 0.0 {
            return Outcome::None;
        }
        let deep = touch.r_a <= DEEP_FRACTION * radius;
        let u = v64(opose.rotation * vr(touch.direction));
        let u = u * (1.0 / u.norm());
        let frame = f(fbpose.unwrap_or(fpose).rotation.angle()) + finger.local_rotation;
        // Wrapped, so that a new contact's φ = ψ + δ_φ lands in (0, π) whatever turn the
        // frame angle is written with (a finger pointing down has frame ±π).
        let psi_raw = wrap_pi(u.angle() - frame);
        let (mut phi, started) = match self.old.filter(|o| !o.reshear) {
            Some(old) => {
                let mut phi = old.phi;
                if !deep {
                    let ds = oe.outline.ds(old.s, touch.s);
                    let r_mid = if old.r_a > 0.0 {
                        0.5 * (old.r_a + touch.r_a)
                    } else {
                        touch.r_a
                    };
                    phi -= ds / r_mid;
                }
                (phi, false)
            }
            None => {
                let init = p
                    .presets
                    .iter()
                    .find(|q| q.finger == fe.handle && q.object == oe.handle)
                    .map_or(finger.initial_shear, |q| q.delta_phi);
                (psi_raw + init, self.old.is_none())
            }
        };
        let mut delta_phi = wrap_pi(phi - psi_raw);
        let psi = phi - delta_phi;
        let at_base = phi <= BASE_MARGIN || phi >= PI - BASE_MARGIN;
        let phi_eval = phi.clamp(BASE_MARGIN, PI - BASE_MARGIN);
        let mut f_r = tip.radial_force(delta_r);
        let mut f_phi = if deep {
            0.0
        } else {
            tip.shear_force(delta_r, phi_eval, delta_phi).unwrap_or(0.0)
        };
        let point_w = opose.transform_point(vr(touch.point * (1.0 / mm)));
        if finger.radial_damping > 0.0 {
            let v_c = fbody.map_or(Vector::ZERO, |b| b.velocity_at_point(centre));
            let v_p = obody.map_or(Vector::ZERO, |b| b.velocity_at_point(point_w));
            // r_a = (p − c)·u, so dr_a/dt = (v_p − v_c)·u and dδ_r/dt = −dr_a/dt [mm/s].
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
        let force_w = force_n * (1.0 / p.meters_per_unit);
        let point = v64(point_w);
        let com_of = |body: Option<&RigidBody>, pose: Option<Pose>| -> Option<Vec2> {
            let (b, pose) = (body?, pose?);
            Some(v64(
                pose.transform_point(b.mass_properties().local_mprops.local_com)
            ))
        };
        let o_com = com_of(obody, obpose);
        let torque = o_com.map_or(0.0, |c| (point - c).cross(force_w));
        let mut loads = [None, None];
        if object_dynamic {
            if let Some(h) = ob {
                loads[0] = Some(Load {
                    body: h,
                    force: vr(force_w),
                    torque: r(torque),
                });
            }
        }
        if finger_dynamic {
            if let (Some(h), Some(c)) = (fb, com_of(fbody, fbpose)) {
                loads[1] = Some(Load {
                    body: h,
                    force: vr(-force_w),
                    torque: r((point - c).cross(-force_w)),
                });
            }
        }
        // Keep the pair awake while its force is still changing.
        if let Some(old) = self.old {
            let change = v64(old.report.force) - force_w;
            if change.norm() > KEEP_AWAKE_FRACTION * force_w.norm() {
                for h in [ob.filter(|_| object_dynamic), fb.filter(|_| finger_dynamic)]
                    .into_iter()
                    .flatten()
                {
                    if let Some(b) = bodies.get_mut(h) {
                        b.wake_up(true);
                    }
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
        Outcome::Touching(
            ContactState {
                phi,
                s: touch.s,
                r_a: touch.r_a,
                report,
                reshear: false,
            },
            loads,
        )
    }
}
