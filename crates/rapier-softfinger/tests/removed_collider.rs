//! Checks a finger collider removed from Rapier's set without being unregistered: its contact
//! ends, and a new finger registered into the arena slot Rapier reuses for it gets exactly the
//! contact a lone finger gets, also when the count of registered fingers stays the same (the
//! plugin gathers colliders in arena order, where the stale finger has no slot of its own).

use rapier_softfinger::prelude::*;
use rapier_softfinger::rapier::prelude::*;
use std::f64::consts::PI;

/// Fingertip radius, world units (m): `Fingertip::PAPER` is r = 10 mm.
const R: Real = 0.010;
/// Object half extents (m).
const HX: Real = 0.05;
const HY: Real = 0.03;
/// How far the finger is pressed into the right face (m): δ_r = 2 mm.
const PRESS: Real = 0.002;

struct Rig {
    world: PhysicsWorld,
    soft: SoftFingerPipeline,
    object: ColliderHandle,
    finger_body: RigidBodyHandle,
    left_body: RigidBodyHandle,
}

impl Rig {
    /// A resting object (dynamic, every axis locked, so that a fixed finger pairs with it) and
    /// a fixed finger body pressed into its right face, with no finger collider yet.
    fn new() -> Self {
        let mut world = PhysicsWorld::new();
        world.gravity = Vector::ZERO;
        world.integration_parameters.dt = 1e-3;
        let body = world
            .bodies
            .insert(RigidBodyBuilder::dynamic().locked_axes(LockedAxes::all()));
        let object = world.colliders.insert_with_parent(
            ColliderBuilder::cuboid(HX, HY).density(50.0),
            body,
            &mut world.bodies,
        );
        let finger_body = world
            .bodies
            .insert(RigidBodyBuilder::fixed().translation(Vector::new(HX + R - PRESS, 0.0)));
        let left_body = world
            .bodies
            .insert(RigidBodyBuilder::fixed().translation(Vector::new(-(HX + R - PRESS), 0.0)));
        let mut soft = SoftFingerPipeline::new();
        soft.insert_object(object, &mut world.colliders).unwrap();
        Self {
            world,
            soft,
            object,
            finger_body,
            left_body,
        }
    }

    /// A finger collider on the right finger body, registered with the plugin.
    fn add_finger(&mut self) -> ColliderHandle {
        self.add_finger_on(self.finger_body, PI)
    }

    fn add_finger_on(&mut self, body: RigidBodyHandle, pointing: f64) -> ColliderHandle {
        let co = self.world.colliders.insert_with_parent(
            ColliderBuilder::ball(R),
            body,
            &mut self.world.bodies,
        );
        let finger = SoftFingerBuilder::stiffness_of(Fingertip::PAPER)
            .pointing(pointing)
            .build();
        self.soft
            .insert_finger(co, finger, &mut self.world.colliders)
            .unwrap();
        co
    }

    fn step(&mut self) {
        self.soft.step_world(&mut self.world, &(), &());
    }

    /// Removes a collider from Rapier's set, leaving the plugin unaware.
    fn remove_from_rapier(&mut self, co: ColliderHandle) {
        self.world.colliders.remove(
            co,
            &mut self.world.islands,
            &mut self.world.bodies,
            &mut self.world.soft_bodies,
            false,
        );
    }
}

/// The reference: one finger on the right, one step.
fn lone_contact() -> ContactReport {
    let mut lone = Rig::new();
    let finger = lone.add_finger();
    lone.step();
    *lone.soft.report(finger, lone.object).expect("contact")
}

#[test]
fn a_finger_in_a_reused_slot_gets_the_contact_of_a_lone_finger() {
    let expected = lone_contact();

    let mut rig = Rig::new();
    let old = rig.add_finger();
    rig.step();
    assert!(rig.soft.report(old, rig.object).is_some());

    // Removed from Rapier only: the plugin finds the collider gone and ends the contact.
    rig.remove_from_rapier(old);
    rig.step();
    assert!(rig.soft.report(old, rig.object).is_none());
    assert!(rig.soft.events().contains(&ContactEvent::Ended {
        finger: old,
        object: rig.object,
    }));

    // Rapier hands the freed slot to the next collider: the premise of this test.
    let new = rig.add_finger();
    assert_eq!(new.0.into_raw_parts().0, old.0.into_raw_parts().0);
    assert_ne!(new, old);
    rig.step();
    assert!(rig.soft.report(old, rig.object).is_none());
    let got = *rig.soft.report(new, rig.object).expect("contact");
    assert_same_contact(&got, &expected);
}

#[test]
fn a_stale_finger_stays_out_when_the_finger_count_is_unchanged() {
    let expected = lone_contact();

    // Two fingers, both touching.
    let mut rig = Rig::new();
    let old = rig.add_finger();
    let left = rig.add_finger_on(rig.left_body, 0.0);
    rig.step();
    assert!(rig.soft.report(old, rig.object).is_some());
    assert!(rig.soft.report(left, rig.object).is_some());

    // In one go: the right finger leaves Rapier (not the plugin), the left one leaves the
    // plugin (not Rapier), and a new finger takes the right one's arena slot. Two fingers are
    // registered as before, the stale one among them.
    rig.remove_from_rapier(old);
    assert!(
        rig.soft
            .remove_finger(left, &mut rig.world.colliders)
            .is_some()
    );
    let new = rig.add_finger();
    assert_eq!(new.0.into_raw_parts().0, old.0.into_raw_parts().0);
    for _ in 0..3 {
        rig.step();
        assert!(rig.soft.report(old, rig.object).is_none());
        assert!(rig.soft.report(left, rig.object).is_none());
    }
    // Three steps of a fixed finger on a locked object: the contact does not change.
    let got = *rig.soft.report(new, rig.object).expect("contact");
    assert_same_contact(&got, &expected);
    assert_eq!(rig.soft.reports().len(), 1);
}

/// Same bodies, same poses, same first evaluation: the same bits.
fn assert_same_contact(got: &ContactReport, expected: &ContactReport) {
    assert_eq!(got.f_r.to_bits(), expected.f_r.to_bits());
    assert_eq!(got.f_phi.to_bits(), expected.f_phi.to_bits());
    assert_eq!(got.delta_r.to_bits(), expected.delta_r.to_bits());
    assert_eq!(got.force, expected.force);
    assert_eq!(got.point, expected.point);
    assert!(got.f_r > 0.0);
}
