//! The physics hooks the plugin steps Rapier with: the user's hooks, with
//! Rapier's rigid contact turned off for finger–object pairs only.

use super::SoftFingerPipeline;
use crate::rapier::prelude::*;

/// Wraps the user's [`PhysicsHooks`]. For a finger–object pair it returns
/// `None` (no rigid contact, no manifolds, no CCD clamping: the soft contact
/// replaces it). Every other pair gets what it would get without the plugin:
/// the user's own filter where the user asked for one, Rapier's default
/// otherwise.
pub struct SoftFingerHooks<'a> {
    soft: &'a SoftFingerPipeline,
    user: &'a dyn PhysicsHooks,
}

impl<'a> SoftFingerHooks<'a> {
    /// The plugin's hooks around `user` (also [`SoftFingerPipeline::hooks`]).
    #[must_use]
    pub fn new(soft: &'a SoftFingerPipeline, user: &'a dyn PhysicsHooks) -> Self {
        Self { soft, user }
    }
}

impl SoftFingerPipeline {
    /// The plugin's hooks around the user's.
    #[must_use]
    pub fn hooks<'a>(&'a self, user: &'a dyn PhysicsHooks) -> SoftFingerHooks<'a> {
        SoftFingerHooks::new(self, user)
    }
}

impl PhysicsHooks for SoftFingerHooks<'_> {
    fn filter_contact_pair(&self, ctx: &PairFilterContext) -> Option<SolverFlags> {
        let (a, b) = (ctx.collider1, ctx.collider2);
        if self.soft.is_soft_pair(a, b) {
            return None;
        }
        // The plugin only adds FILTER_CONTACT_PAIRS to fingers. The pair is the
        // user's if the user flagged either collider.
        let user_flagged = |h: ColliderHandle| match self.soft.finger_user_filter(h) {
            Some(flag) => flag,
            None => ctx
                .colliders
                .get(h)
                .is_some_and(|c| c.active_hooks().contains(ActiveHooks::FILTER_CONTACT_PAIRS)),
        };
        if user_flagged(a) || user_flagged(b) {
            self.user.filter_contact_pair(ctx)
        } else {
            Some(SolverFlags::default())
        }
    }

    fn filter_intersection_pair(&self, ctx: &PairFilterContext) -> bool {
        self.user.filter_intersection_pair(ctx)
    }

    fn modify_solver_contacts(&self, ctx: &mut ContactModificationContext) {
        self.user.modify_solver_contacts(ctx)
    }
}
