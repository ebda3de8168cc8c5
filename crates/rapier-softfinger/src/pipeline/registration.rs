//! Registering fingers and objects, and finding them again: by handle,
//! through each collider's role, and each contact by its pair.

use super::SoftFingerPipeline;
use super::config::PairFilter;
use super::math::sin_cos;
use super::state::{ContactDyn, FingerEntry, GatherItem, Member, ObjectEntry, Preset, Role, key};
use crate::convert::written;
use crate::error::SoftFingerError;
use crate::finger::SoftFinger;
use crate::geometry::Outline;
use crate::rapier::prelude::*;
use crate::report::{ContactEvent, ContactReport};
use softgrasp_model::error::show;
use softgrasp_model::{Fingertip, InputError};
use std::f64::consts::PI;

impl SoftFingerPipeline {
    /// A collider's index among the fingers (`pick` takes a finger's) or
    /// the objects, from its role; by a search of `entries` while the roles
    /// are out of date.
    #[inline]
    fn index_of<E>(
        &self,
        h: ColliderHandle,
        entries: &[E],
        handle: impl Fn(&E) -> ColliderHandle,
        pick: impl Fn(Member) -> Option<u32>,
    ) -> Option<usize> {
        if self.roles_dirty || (self.roles.is_empty() && !entries.is_empty()) {
            return entries
                .binary_search_by_key(&key(h), |e| key(handle(e)))
                .ok();
        }
        let (i, g) = key(h);
        let role = self.roles.get(i as usize).copied().flatten()?;
        (role.generation == g)
            .then_some(role.member)
            .and_then(pick)
            .map(|i| i as usize)
    }

    fn finger_index(&self, h: ColliderHandle) -> Option<usize> {
        self.index_of(
            h,
            &self.fingers,
            |e| e.handle,
            |m| match m {
                Member::Finger(i) => Some(i),
                Member::Object(_) => None,
            },
        )
    }

    fn object_index(&self, h: ColliderHandle) -> Option<usize> {
        self.index_of(
            h,
            &self.objects,
            |e| e.handle,
            |m| match m {
                Member::Object(i) => Some(i),
                Member::Finger(_) => None,
            },
        )
    }

    pub(super) fn contact_index(
        &self,
        finger: ColliderHandle,
        object: ColliderHandle,
    ) -> Option<usize> {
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
        let fingers = self.fingers.iter().map(|e| e.handle);
        let objects = self.objects.iter().map(|e| e.handle);
        let members = (fingers
            .enumerate()
            .map(|(i, h)| (h, Member::Finger(i as u32))))
        .chain(
            objects
                .enumerate()
                .map(|(i, h)| (h, Member::Object(i as u32))),
        );
        for (h, member) in members {
            let (i, generation) = key(h);
            if self.roles.len() <= i as usize {
                self.roles.resize(i as usize + 1, None);
            }
            self.roles[i as usize] = Some(Role { generation, member });
        }
        self.gather_order.clear();
        let (fingers, objects) = (&self.fingers, &self.objects);
        self.gather_order
            .extend(self.roles.iter().flatten().map(|r| match r.member {
                Member::Finger(i) => GatherItem {
                    handle: fingers[i as usize].handle,
                    local: fingers[i as usize].local,
                    member: r.member,
                },
                Member::Object(i) => GatherItem {
                    handle: objects[i as usize].handle,
                    local: (1.0, 0.0),
                    member: r.member,
                },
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
            .map(|e| e.fingertip.radius)
            .fold(0.0, f64::max);
        self.neighbours_valid = false;
        self.roles_dirty = false;
    }

    /// Whether `a`–`b` is a finger–object pair of this pipeline.
    pub(super) fn is_soft_pair(&self, a: ColliderHandle, b: ColliderHandle) -> bool {
        (self.finger_index(a).is_some() && self.object_index(b).is_some())
            || (self.finger_index(b).is_some() && self.object_index(a).is_some())
    }

    /// For a registered finger: whether the user had asked for contact-pair
    /// filtering on it. `None` for other colliders.
    pub(super) fn finger_user_filter(&self, h: ColliderHandle) -> Option<bool> {
        self.finger_index(h).map(|i| self.fingers[i].user_filter)
    }

    /// The collider to register: the world unit valid, the collider not yet
    /// registered, and present.
    fn unregistered<'c>(
        &self,
        collider: ColliderHandle,
        colliders: &'c mut ColliderSet,
    ) -> Result<&'c mut Collider, SoftFingerError> {
        self.check_unit()?;
        if self.object_index(collider).is_some() || self.finger_index(collider).is_some() {
            return Err(SoftFingerError::AlreadyRegistered(collider));
        }
        colliders
            .get_mut(collider)
            .ok_or(SoftFingerError::UnknownCollider(collider))
    }

    /// Registers a ball collider as a soft finger. The fingertip's radius is
    /// the ball's (see [`SoftFinger`]).
    pub fn insert_finger(
        &mut self,
        collider: ColliderHandle,
        finger: SoftFinger,
        colliders: &mut ColliderSet,
    ) -> Result<(), SoftFingerError> {
        finger.validate()?;
        let co = self.unregistered(collider, colliders)?;
        let mm = self.mm_per_unit();
        let ball = co
            .shape()
            .as_ball()
            .ok_or(SoftFingerError::FingerNotABall(collider))?;
        let fingertip = Fingertip::new(written(ball.radius) * mm, finger.k_r, finger.k_phi)
            .map_err(|e| e.within("fingertip"))?;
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
                fingertip,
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
        let co = self.unregistered(collider, colliders)?;
        let mm = self.mm_per_unit();
        let outline = Outline::from_shape(co.shape(), mm)
            .ok_or(SoftFingerError::ObjectNotConvexPolygon(collider))?;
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

    pub(super) fn ensure_roles(&mut self) {
        let expected = !(self.fingers.is_empty() && self.objects.is_empty());
        if self.roles_dirty || (expected && self.roles.is_empty()) {
            self.reindex();
        }
    }

    /// Unregisters a finger, ending its contacts and giving the collider back
    /// the hooks flags and collision groups the user had set. Returns the
    /// finger, or `None` if `collider` was not a registered finger.
    ///
    /// The contacts' `Ended` events join [`Self::events`] at once (after the
    /// last step's, until the next step clears them), and the bodies of the
    /// contacts are woken at the next step: a body asleep on soft contacts
    /// alone would otherwise stay where they held it.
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
    /// its collision groups. Returns the outline the contacts used, or `None`
    /// if `collider` was not a registered object. Events and wakes as for
    /// [`Self::remove_finger`].
    pub fn remove_object(
        &mut self,
        collider: ColliderHandle,
        colliders: &mut ColliderSet,
    ) -> Option<Outline> {
        self.ensure_roles();
        let i = self.object_index(collider)?;
        self.end_contacts(|st| st.oi as usize == i);
        let e = self.objects.remove(i);
        if let (PairFilter::CollisionGroups(_), Some(co)) =
            (self.filter, colliders.get_mut(collider))
        {
            co.set_collision_groups(e.user_groups);
        }
        self.reindex();
        Some(e.outline)
    }

    fn end_contacts(&mut self, pred: impl Fn(&ContactDyn) -> bool) {
        let mut k = 0;
        for j in 0..self.states.len() {
            if pred(&self.states[j]) {
                let (finger, object) = (self.reports[j].finger, self.reports[j].object);
                self.events.push(ContactEvent::Ended { finger, object });
                // Rapier never saw the pair: without this, a sleeping body
                // held by the contact alone would stay where it hung.
                self.pending_wakes.extend([finger, object]);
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

    /// The fingertip of a registered finger: its radius \[mm\] read from the
    /// ball, its stiffness from the [`SoftFinger`].
    #[must_use]
    pub fn fingertip(&self, finger: ColliderHandle) -> Option<Fingertip> {
        self.finger_index(finger).map(|i| self.fingers[i].fingertip)
    }

    /// Contacts that began or ended in the last step.
    #[must_use]
    pub fn events(&self) -> &[ContactEvent] {
        &self.events
    }
}
