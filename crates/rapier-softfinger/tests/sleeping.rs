//! Checks sleeping: a balanced grasp at rest falls asleep and keeps its reports while it
//! sleeps; moving a kinematic finger or the user waking the object wakes it, and the soft
//! contact acts again from that very step.

mod support;

use rapier_softfinger::prelude::*;
use rapier_softfinger::rapier::prelude::*;
use support::{TwoFingerBox, wide};

const R: Real = 0.010;
const HX: Real = 0.03;
/// Rapier's default time_until_sleep is 0.5 s: 500 steps of 1 ms.
const SLEEP_WITHIN: usize = 700;

struct Grasp {
    world: PhysicsWorld,
    soft: SoftFingerPipeline,
    object: RigidBodyHandle,
    fingers: [(RigidBodyHandle, ColliderHandle); 2],
}

impl Grasp {
    /// A free box between two kinematic fingers pressed 1 mm into its sides, no gravity, no
    /// shear: the two radial forces cancel exactly (mirror-image geometry), so the box is at
    /// rest.
    fn new() -> Self {
        let g = TwoFingerBox::paper()
            .object(RigidBodyBuilder::dynamic().can_sleep(true))
            .build();
        Self {
            world: g.world,
            soft: g.soft,
            object: g.object,
            fingers: g.fingers,
        }
    }

    fn step(&mut self) {
        self.soft.step_world(&mut self.world, &(), &());
    }

    fn asleep(&self) -> bool {
        self.world.bodies[self.object].is_sleeping()
    }

    /// Steps until the object sleeps; returns the reports of the last step before.
    fn fall_asleep(&mut self) -> Vec<ContactReport> {
        let mut before = Vec::new();
        for _ in 0..SLEEP_WITHIN {
            if self.asleep() {
                return before;
            }
            before = self.soft.reports().to_vec();
            self.step();
        }
        panic!("the grasp did not fall asleep in {SLEEP_WITHIN} steps");
    }
}

#[test]
fn balanced_grasp_falls_asleep_and_keeps_its_reports() {
    let mut g = Grasp::new();
    g.step();
    assert_eq!(g.soft.reports().len(), 2);
    let awake_reports = g.fall_asleep();
    assert_eq!(awake_reports.len(), 2);
    let pose = *g.world.bodies[g.object].position();
    for _ in 0..300 {
        g.step();
        assert!(g.asleep());
        // The reports of a sleeping grasp are those of its last awake step (less the
        // `started` flag, which was long gone).
        assert_eq!(g.soft.reports(), &awake_reports[..]);
        assert!(g.soft.events().is_empty());
        assert_eq!(*g.world.bodies[g.object].position(), pose);
    }
    for c in g.soft.reports() {
        assert!(c.f_r > 1.0 && c.delta_r > 0.99, "{c:?}");
    }
}

#[test]
fn moving_a_kinematic_finger_wakes_the_grasp() {
    let mut g = Grasp::new();
    g.fall_asleep();
    let (right, right_co) = g.fingers[0];
    let object_co = g.soft.reports()[0].object;
    let before = *g.soft.report(right_co, object_co).unwrap();
    // Press the right finger 0.2 mm further in during the next step.
    g.world.bodies[right].set_next_kinematic_translation(Vector::new(HX + R - 0.0012, 0.0));
    g.step();
    assert!(!g.asleep());
    let after = *g.soft.report(right_co, object_co).unwrap();
    // Evaluated during the move (at 3/8 of it with four substeps): deeper, pushing harder.
    assert!(
        after.delta_r > before.delta_r + 0.05,
        "{before:?} -> {after:?}"
    );
    assert!(after.f_r > before.f_r);
    // And the object got the unbalanced push (towards -x) in that same step.
    assert!(g.world.bodies[g.object].linvel().x < 0.0);
}

#[test]
fn user_waking_the_object_wakes_the_grasp() {
    let mut g = Grasp::new();
    let asleep_reports = {
        g.fall_asleep();
        g.soft.reports().to_vec()
    };
    // Plain wake-up: the grasp is evaluated again and, at rest, reports the same contacts.
    g.world.bodies[g.object].wake_up(true);
    g.step();
    assert!(!g.asleep());
    assert_eq!(g.soft.reports(), &asleep_reports[..]);
    assert!(
        g.soft.events().is_empty(),
        "the contacts went on, not restarted"
    );

    // Woken by a kick: the soft contacts catch the object from the first step. Free, it
    // would travel 20 mm/s * 0.2 s = 4 mm; held by two fingers of 2 k_r pi delta_r =
    // 2.37 N/mm each on 0.096 kg (omega = 222 rad/s), it swings by v / omega = 0.09 mm.
    let mut g = Grasp::new();
    g.fall_asleep();
    g.world.bodies[g.object].set_linvel(Vector::new(0.02, 0.0), true);
    let mut widest: f64 = 0.0;
    for _ in 0..200 {
        g.step();
        assert_eq!(g.soft.reports().len(), 2);
        widest = widest.max(wide(g.world.bodies[g.object].translation().x).abs());
    }
    assert!((widest - 0.02 / 222.0).abs() < 0.2 * widest, "{widest}");
}

#[test]
fn unregistering_a_finger_wakes_the_box_it_held() {
    // The example-1 box asleep in a 60 Hz grip: Rapier never saw the soft
    // pairs, so nothing of its own wakes the box when a finger goes; the
    // plugin does, at the next step, and the box falls out of the grip.
    let mut g = support::TwoFingerBox::paper()
        .half_extents(0.05, 0.06)
        .density(25.0)
        .press(0.002)
        .finger_y(0.03)
        .gravity(support::v(0.0, -9.81))
        .dt(support::real(1.0 / 60.0))
        .build();
    for _ in 0..180 {
        g.step();
    }
    assert!(g.world.bodies[g.object].is_sleeping(), "asleep in the grip");
    let y0 = g.world.bodies[g.object].translation().y;
    let (_, right) = g.fingers[0];
    assert!(
        g.soft
            .remove_finger(right, &mut g.world.colliders)
            .is_some()
    );
    g.step();
    assert!(!g.world.bodies[g.object].is_sleeping(), "woken");
    for _ in 0..30 {
        g.step();
    }
    let y = g.world.bodies[g.object].translation().y;
    assert!(y < y0 - 0.01, "fell: y from {y0} to {y} m");
}
