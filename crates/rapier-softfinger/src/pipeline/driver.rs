//! The step: [`SoftFingerPipeline::step`] and
//! [`SoftFingerPipeline::step_world`] in place of Rapier's, and the two
//! halves [`SoftFingerPipeline::begin_step`] and
//! [`SoftFingerPipeline::end_step`] for callers that drive Rapier
//! themselves, each a list of named stages.

use super::SoftFingerPipeline;
use super::config::ContactTiming;
use super::neighbours::{References, gather};
use super::split::RapierStep;
use super::state::Scratch;
use crate::convert::{f, r, vr};
use crate::rapier::prelude::*;

/// What every stage of one step reads.
pub(super) struct StepClock {
    /// The step \[s\].
    pub(super) dt: f64,
    /// The fraction of the step the geometry is evaluated at (see
    /// [`ContactTiming`]).
    pub(super) alpha: f64,
    /// The squared distance \[world units²\] a collider may move before the
    /// neighbour list is stale.
    pub(super) limit2: f64,
    /// This step's stamp, telling this step's marks from older ones.
    pub(super) stamp: u32,
    /// The neighbour list is valid: frames are read as the walk needs them.
    pub(super) lazy: bool,
}

/// Rapier's sets as a step reads them, and the user's hooks.
pub(super) struct WorldRef<'a> {
    pub(super) bodies: &'a RigidBodySet,
    pub(super) colliders: &'a ColliderSet,
    pub(super) user_hooks: &'a dyn PhysicsHooks,
}

/// [`PhysicsWorld::step_with_events`] as one Rapier step of the driver.
struct WorldStep<'a> {
    world: &'a mut PhysicsWorld,
    events: &'a dyn EventHandler,
}

impl RapierStep for WorldStep<'_> {
    fn gravity(&self) -> Vector {
        self.world.gravity
    }

    fn any_joints(&self) -> bool {
        let w = &*self.world;
        !w.impulse_joints.is_empty() || w.multibody_joints.multibodies().next().is_some()
    }

    fn jointed(&self, body: RigidBodyHandle) -> bool {
        let w = &*self.world;
        w.impulse_joints.attached_joints(body).next().is_some()
            || w.multibody_joints.rigid_body_link(body).is_some()
    }

    fn sets(&mut self) -> (&mut IslandManager, &mut RigidBodySet, &ColliderSet) {
        let w = &mut *self.world;
        (&mut w.islands, &mut w.bodies, &w.colliders)
    }

    fn step(&mut self, params: &IntegrationParameters, hooks: &dyn PhysicsHooks) {
        let user_params = self.world.integration_parameters;
        self.world.integration_parameters = *params;
        self.world.step_with_events(hooks, self.events);
        self.world.integration_parameters = user_params;
    }
}

/// [`PhysicsPipeline::step`] and its arguments as one Rapier step of the driver.
struct PipelineStep<'a> {
    pipeline: &'a mut PhysicsPipeline,
    gravity: Vector,
    islands: &'a mut IslandManager,
    broad_phase: &'a mut BroadPhaseBvh,
    narrow_phase: &'a mut NarrowPhase,
    bodies: &'a mut RigidBodySet,
    colliders: &'a mut ColliderSet,
    impulse_joints: &'a mut ImpulseJointSet,
    multibody_joints: &'a mut MultibodyJointSet,
    soft_bodies: &'a mut SoftBodySet,
    ccd_solver: &'a mut CCDSolver,
    events: &'a dyn EventHandler,
}

impl RapierStep for PipelineStep<'_> {
    fn gravity(&self) -> Vector {
        self.gravity
    }

    fn any_joints(&self) -> bool {
        !self.impulse_joints.is_empty() || self.multibody_joints.multibodies().next().is_some()
    }

    fn jointed(&self, body: RigidBodyHandle) -> bool {
        self.impulse_joints.attached_joints(body).next().is_some()
            || self.multibody_joints.rigid_body_link(body).is_some()
    }

    fn sets(&mut self) -> (&mut IslandManager, &mut RigidBodySet, &ColliderSet) {
        (&mut *self.islands, &mut *self.bodies, &*self.colliders)
    }

    fn step(&mut self, params: &IntegrationParameters, hooks: &dyn PhysicsHooks) {
        self.pipeline.step(
            self.gravity,
            params,
            self.islands,
            self.broad_phase,
            self.narrow_phase,
            self.bodies,
            self.colliders,
            self.impulse_joints,
            self.multibody_joints,
            self.soft_bodies,
            self.ccd_solver,
            hooks,
            self.events,
        );
    }
}

impl SoftFingerPipeline {
    /// One step of a [`PhysicsWorld`], in place of
    /// [`PhysicsWorld::step_with_events`]. Split into several Rapier steps
    /// when the contacts are too stiff for `dt` (see
    /// [`Substepping`](super::Substepping)); position-based kinematic bodies
    /// then move to their targets in equal parts.
    pub fn step_world(
        &mut self,
        world: &mut PhysicsWorld,
        hooks: &dyn PhysicsHooks,
        events: &dyn EventHandler,
    ) {
        let params = world.integration_parameters;
        self.drive(&mut WorldStep { world, events }, &params, hooks);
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
        let mut target = PipelineStep {
            pipeline,
            gravity,
            islands,
            broad_phase,
            narrow_phase,
            bodies,
            colliders,
            impulse_joints,
            multibody_joints,
            soft_bodies,
            ccd_solver,
            events,
        };
        self.drive(&mut target, integration_parameters, hooks);
    }

    /// The first half of a step, for callers that drive Rapier themselves:
    /// updates every contact from the step-start configuration and adds the
    /// soft loads to the bodies. Then step Rapier once with [`Self::hooks`]
    /// and call [`Self::end_step`]. `gravity` is the world's (Rapier's
    /// `gravity` argument): a stiff step's implicit load (see [`StiffSteps`](super::StiffSteps))
    /// is solved together with it. That is all a caller that owns the step
    /// has to do, at any dt; only [`StiffSteps::Split`](super::StiffSteps::Split) needs
    /// [`Self::step`] or [`Self::step_world`].
    pub fn begin_step(
        &mut self,
        params: &IntegrationParameters,
        gravity: Vector,
        islands: &mut IslandManager,
        bodies: &mut RigidBodySet,
        colliders: &ColliderSet,
        user_hooks: &dyn PhysicsHooks,
    ) {
        let clock = self.start_step(params);
        self.wake_after_removals(islands, bodies, colliders);
        let mut scratch = std::mem::take(&mut self.scratch);
        let world = WorldRef {
            bodies,
            colliders,
            user_hooks,
        };
        self.prepare_frames(&mut scratch, &world, &clock);
        let walk = self.walk_pairs(&mut scratch, &world, &clock);
        let mut omega_max2 = walk.omega_max2;
        let total = self.fingers.len() + self.objects.len();
        let stale = clock.lazy
            && (walk.moved
                || (walk.seen < total && self.unseen_frames_moved(&scratch, &world, &clock)));
        if stale {
            self.start_gained_pairs(&mut scratch, &world, &clock, &mut omega_max2);
        }
        self.omega_max = omega_max2.sqrt();
        if walk.any_dead {
            self.drop_ended_contacts();
        }
        if !scratch.additions.is_empty() {
            self.merge_started_contacts(&mut scratch);
        }
        if self.implicit_for(clock.dt) {
            self.implicit_loads(&mut scratch, &world, &clock, gravity);
        }
        wake_bodies(&scratch, islands, bodies);
        add_loads(&mut scratch, bodies);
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

    /// Wakes the bodies of the contacts a removal ended since the last step.
    fn wake_after_removals(
        &mut self,
        islands: &mut IslandManager,
        bodies: &mut RigidBodySet,
        colliders: &ColliderSet,
    ) {
        for h in self.pending_wakes.drain(..) {
            let Some(body) = colliders.get(h).and_then(|co| co.parent()) else {
                continue;
            };
            if bodies.get(body).is_some_and(|b| b.is_sleeping()) {
                islands.wake_up(bodies, body, true);
            }
        }
    }

    /// Opens a step: roles up to date, last step's events gone, a new stamp,
    /// and what the stages read.
    fn start_step(&mut self, params: &IntegrationParameters) -> StepClock {
        self.ensure_roles();
        self.events.clear();
        self.stamp = self.stamp.wrapping_add(1).max(1);
        let n = params.num_solver_iterations.max(1) as f64;
        let alpha = match self.timing {
            ContactTiming::Symplectic => (n - 1.0) / (2.0 * n),
            ContactTiming::StepStart => 0.0,
        };
        let skin = self.skin();
        let (nf, no) = (self.fingers.len(), self.objects.len());
        StepClock {
            dt: f(params.dt),
            alpha,
            limit2: 0.25 * skin * skin,
            stamp: self.stamp,
            lazy: self.neighbours_valid
                && self.gather_order.len() == nf + no
                && self.ref_fingers.len() == nf
                && self.ref_objects.len() == no,
        }
    }

    /// With a valid neighbour list, readies the marks of the frames the walk
    /// reads as it goes. Otherwise (after a registration) reads all frames
    /// and rebuilds the list before the walk.
    fn prepare_frames(&mut self, scratch: &mut Scratch, world: &WorldRef, clock: &StepClock) {
        let (nf, no) = (self.fingers.len(), self.objects.len());
        let frames = &mut scratch.frames;
        if clock.lazy {
            frames.seen_fingers.resize(nf, 0);
            frames.seen_objects.resize(no, 0);
        } else {
            let refs = self.neighbours_valid.then_some(References {
                fingers: &self.ref_fingers,
                objects: &self.ref_objects,
                limit2: clock.limit2,
            });
            let sets = (world.bodies, world.colliders);
            let order = &self.gather_order;
            let moved = gather(frames, order, (nf, no), sets, clock.dt, clock.alpha, refs);
            self.update_neighbours(&scratch.frames, &mut scratch.cells, moved);
            let frames = &mut scratch.frames;
            frames.seen_fingers.clear();
            frames.seen_fingers.resize(nf, clock.stamp);
            frames.seen_objects.clear();
            frames.seen_objects.resize(no, clock.stamp);
        }
        scratch.loads.loads.clear();
        scratch.loads.wakes.clear();
        scratch.loads.kicks.clear();
        scratch.additions.clear();
    }
}

/// Wakes the bodies the contacts asked to wake.
fn wake_bodies(scratch: &Scratch, islands: &mut IslandManager, bodies: &mut RigidBodySet) {
    for &(h, strong) in &scratch.loads.wakes {
        if bodies.get(h).is_some_and(|b| b.is_sleeping()) {
            islands.wake_up(bodies, h, strong);
        } else if let Some(b) = bodies.get_mut(h) {
            b.wake_up(strong);
        }
    }
}

/// Adds the soft loads to the bodies' user forces, saving what the user
/// had set for [`SoftFingerPipeline::end_step`], and a stiff step's changes
/// of velocity.
fn add_loads(scratch: &mut Scratch, bodies: &mut RigidBodySet) {
    scratch.saved.clear();
    for l in &scratch.loads.loads {
        let Some(b) = bodies.get_mut(l.body) else {
            continue;
        };
        scratch
            .saved
            .push((l.body, b.user_force(), b.user_torque()));
        b.add_force(vr(l.force), false);
        b.add_torque(r(l.torque), false);
    }
    for &(h, dv, dw) in &scratch.loads.kicks {
        if let Some(b) = bodies.get_mut(h) {
            b.set_linvel(b.linvel() + vr(dv), false);
            b.set_angvel(b.angvel() + r(dw), false);
        }
    }
}
