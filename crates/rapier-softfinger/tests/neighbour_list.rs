//! Checks that the neighbour list never delays a contact: a finger moved into touch from beyond
//! the list's reach starts its contact in the very step it arrives, with the report a pipeline
//! that builds its list afresh in that step gives, bit for bit.

use rapier_softfinger::prelude::*;
use rapier_softfinger::rapier::prelude::*;
use std::f64::consts::FRAC_PI_2;

/// Fingertip radius, world units (m): `Fingertip::PAPER` is r = 10 mm.
const R: Real = 0.010;
/// Object half extents (m).
const HX: Real = 0.05;
const HY: Real = 0.03;

/// Where the finger touches: above the top face, pressed in by 1 mm.
fn touching() -> Pose {
    Pose::translation(0.01, HY + R - 0.001)
}

/// Where the finger starts in the moved scene: 1 m away, far beyond the list's reach (finger
/// radius + the object's bounding radius + a skin of half the finger radius, under 0.08 m).
fn far() -> Pose {
    Pose::translation(1.0, HY + R - 0.001)
}

struct Scene {
    world: PhysicsWorld,
    soft: SoftFingerPipeline,
    finger_body: RigidBodyHandle,
    finger: ColliderHandle,
    object: ColliderHandle,
}

/// A resting object (every axis locked, no gravity: it never moves) and one fixed finger at
/// `finger_pose`, registered with a new pipeline.
fn scene(finger_pose: Pose) -> Scene {
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    world.integration_parameters.dt = 1e-3;
    let object_body = world
        .bodies
        .insert(RigidBodyBuilder::dynamic().locked_axes(LockedAxes::all()));
    let object = world.colliders.insert_with_parent(
        ColliderBuilder::cuboid(HX, HY).density(50.0),
        object_body,
        &mut world.bodies,
    );
    let finger_body = world
        .bodies
        .insert(RigidBodyBuilder::fixed().pose(finger_pose));
    let finger = world.colliders.insert_with_parent(
        ColliderBuilder::ball(R),
        finger_body,
        &mut world.bodies,
    );
    let mut soft = SoftFingerPipeline::new();
    soft.insert_object(object, &mut world.colliders).unwrap();
    let tip = SoftFingerBuilder::stiffness_of(Fingertip::PAPER)
        .local_rotation(-FRAC_PI_2)
        .build();
    soft.insert_finger(finger, tip, &mut world.colliders)
        .unwrap();
    Scene {
        world,
        soft,
        finger_body,
        finger,
        object,
    }
}

impl Scene {
    fn step(&mut self) {
        self.soft.step_world(&mut self.world, &(), &());
    }

    fn report(&self) -> Option<ContactReport> {
        self.soft.report(self.finger, self.object).copied()
    }

    fn started(&self) -> bool {
        self.soft.events().contains(&ContactEvent::Started {
            finger: self.finger,
            object: self.object,
        })
    }
}

#[test]
fn a_finger_moved_into_touch_from_beyond_reach_starts_its_contact_in_that_step() {
    // The moved scene steps with the finger far away until its neighbour list is built and
    // valid (empty), then the finger is put at the touching pose between two steps.
    let mut moved = scene(far());
    for _ in 0..5 {
        moved.step();
        assert!(moved.report().is_none());
    }
    moved.world.bodies[moved.finger_body].set_position(touching(), true);
    moved.step();
    // The reference has the finger there from the start: its first step builds the list
    // before any contact is evaluated.
    let mut fresh = scene(touching());
    fresh.step();
    let expected = fresh.report().expect("the fresh pipeline sees the contact");
    assert!(fresh.started());
    assert!(
        expected.delta_r > 0.9 && expected.delta_r < 1.1,
        "{expected:?}"
    );
    // The same world and the same contact history (none): the same bits.
    assert!(
        moved.started(),
        "the contact must start in the step the finger arrives"
    );
    assert_eq!(moved.report(), Some(expected));
}
