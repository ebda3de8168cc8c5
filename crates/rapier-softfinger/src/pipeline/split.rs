//! Splitting a step that is too stiff for its `dt` into k Rapier steps of
//! dt/k (see [`Substepping`](super::Substepping)), shared by
//! [`SoftFingerPipeline::step`] and [`SoftFingerPipeline::step_world`].

use super::SoftFingerPipeline;
use super::config::StiffSteps;
use super::hooks::SoftFingerHooks;
use crate::convert::{f, r};
use crate::rapier::prelude::*;
use crate::report::ContactEvent;

/// One Rapier step, however the caller runs it.
pub(super) trait RapierStep {
    /// The world's gravity.
    fn gravity(&self) -> Vector;
    /// Whether the world has any joint of Rapier's.
    fn any_joints(&self) -> bool;
    /// Whether the body has a joint of Rapier's (impulse or multibody).
    fn jointed(&self, body: RigidBodyHandle) -> bool;
    /// The sets the soft contacts read and load.
    fn sets(&mut self) -> (&mut IslandManager, &mut RigidBodySet, &ColliderSet);
    /// Steps Rapier with `params` and `hooks`.
    fn step(&mut self, params: &IntegrationParameters, hooks: &dyn PhysicsHooks);
}

/// Integration parameters for one of `k` equal parts of a step.
fn split_params(params: &IntegrationParameters, k: usize) -> IntegrationParameters {
    let mut p = *params;
    p.dt = r(f(params.dt) / k as f64);
    // Keep the solver's own substep length: the user's n substeps spread over k steps.
    p.num_solver_iterations = params.num_solver_iterations.div_ceil(k).max(1);
    p
}

impl SoftFingerPipeline {
    /// One step of `rapier`, split into k parts when the contacts are too
    /// stiff for `params.dt`: k from the last step's stiffness, or from this
    /// step's, found when its first half has run (the forces are then taken
    /// back and the step split after all).
    pub(super) fn drive(
        &mut self,
        rapier: &mut impl RapierStep,
        params: &IntegrationParameters,
        hooks: &dyn PhysicsHooks,
    ) {
        let gravity = rapier.gravity();
        if self.stiff_steps == StiffSteps::Implicit && !self.jointed_finger(rapier) {
            let (islands, bodies, colliders) = rapier.sets();
            self.begin_step(params, gravity, islands, bodies, colliders, hooks);
            rapier.step(params, &SoftFingerHooks::new(self, hooks));
            self.end_step(rapier.sets().1);
            return;
        }
        // The split path's loads are explicit, its first try at the full
        // step too (that try's loads are taken back; an implicit one's change
        // of velocity would not be).
        self.explicit_only = true;
        self.drive_split(rapier, params, hooks, gravity);
        self.explicit_only = false;
    }

    /// [`Self::drive`]'s split: k from the last step's stiffness, or from
    /// this step's once its first half has run.
    fn drive_split(
        &mut self,
        rapier: &mut impl RapierStep,
        params: &IntegrationParameters,
        hooks: &dyn PhysicsHooks,
        gravity: Vector,
    ) {
        let dt = f(params.dt);
        let mut k = self.substeps_for(dt);
        if k == 1 {
            let (islands, bodies, colliders) = rapier.sets();
            self.begin_step(params, gravity, islands, bodies, colliders, hooks);
            k = self.substeps_for(dt);
            if k == 1 {
                rapier.step(params, &SoftFingerHooks::new(self, hooks));
                self.end_step(rapier.sets().1);
                return;
            }
            self.end_step(rapier.sets().1);
        } else {
            // No part of this step has run: the events held are the last step's.
            self.events.clear();
        }
        let part = split_params(params, k);
        self.collect_kinematic(rapier.sets().1);
        let mut all_events = std::mem::take(&mut self.events);
        for j in 1..=k {
            self.move_kinematic(rapier.sets().1, j, k);
            let (islands, bodies, colliders) = rapier.sets();
            self.begin_step(&part, gravity, islands, bodies, colliders, hooks);
            rapier.step(&part, &SoftFingerHooks::new(self, hooks));
            self.end_step(rapier.sets().1);
            all_events.append(&mut self.events);
        }
        self.events = all_events;
        self.flag_started();
    }

    /// Whether a registered finger is on a dynamic body with a joint: the
    /// implicit load treats the bodies it solves for as free, which a joint's
    /// own solve then undoes (see the [crate docs](crate#stiff-steps)), so a
    /// stiff step of such a world is split instead.
    fn jointed_finger(&self, rapier: &mut impl RapierStep) -> bool {
        // A world without joints, as most, pays nothing per step.
        if !rapier.any_joints() {
            return false;
        }
        self.fingers.iter().any(|finger| {
            let (_, bodies, colliders) = rapier.sets();
            let body = colliders
                .get(finger.handle)
                .and_then(|co| co.parent())
                .filter(|&h| bodies.get(h).is_some_and(|b| b.is_dynamic()));
            body.is_some_and(|h| rapier.jointed(h))
        })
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

    /// The position-based kinematic bodies that move in this step, with
    /// where they start and their targets.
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

    /// Sets each kinematic body's target to part `j` of `k` of its way.
    fn move_kinematic(&self, bodies: &mut RigidBodySet, j: usize, k: usize) {
        for &(h, from, to) in &self.scratch.kinematic {
            if let Some(b) = bodies.get_mut(h) {
                b.set_next_kinematic_position(from.lerp(&to, r(j as f64 / k as f64)));
            }
        }
    }
}
