//! Checks that a snapshot of the Rapier world and the soft-finger pipeline, taken with serde_json
//! in the middle of a grasp and restored into fresh values, continues bit for bit like the
//! uninterrupted run.
#![cfg(feature = "serde-serialize")]

mod support;

use rapier_softfinger::prelude::*;
use rapier_softfinger::rapier::prelude::*;
use support::{TwoFingerBox, wide};

const R: Real = 0.010;
const HX: Real = 0.03;
/// Snapshot step, release step, steps in all.
const SNAPSHOT: usize = 120;
const RELEASE: usize = 200;
const STEPS: usize = 600;

struct Grasp {
    world: PhysicsWorld,
    soft: SoftFingerPipeline,
    fingers: [RigidBodyHandle; 2],
}

/// A box under gravity held by two kinematic fingers, one sticking and one that may slip
/// (with radial damping), turning at 3 rad/s when the run starts.
fn grasp() -> Grasp {
    let TwoFingerBox {
        world,
        soft,
        fingers: [(right, _), (left, _)],
        ..
    } = TwoFingerBox::paper()
        .gravity(Vector::Y * -9.81)
        .dt(5e-4)
        .object(
            RigidBodyBuilder::dynamic()
                .angvel(3.0)
                .linvel(Vector::new(0.0, 0.05)),
        )
        .press(0.002)
        .finger_y(0.01)
        .finger_options(|side, finger| {
            let finger = finger.initial_shear(side * 0.05);
            if side < 0.0 {
                finger.friction(0.4).radial_damping(2e-3)
            } else {
                finger
            }
        })
        .build();
    let fingers = [right, left];
    Grasp {
        world,
        soft,
        fingers,
    }
}

/// The fingers' script: hold, then open at 5 cm/s each.
fn drive(g: &mut Grasp, step: usize) {
    let open = step.saturating_sub(RELEASE) as Real * 5e-4 * 0.05;
    for (i, side) in [1.0, -1.0].into_iter().enumerate() {
        let x = side * (HX + R - 0.002 + open);
        g.world.bodies[g.fingers[i]].set_next_kinematic_translation(Vector::new(x, 0.01));
    }
    g.soft.step_world(&mut g.world, &(), &());
}

/// Everything that must match: every body's pose and velocity (as bits) and every report and
/// event (Debug prints the shortest representation that reads back to the same bits).
fn state(g: &Grasp) -> String {
    let mut out = String::new();
    for (h, b) in g.world.bodies.iter() {
        let p = b.position();
        let bits = [
            p.translation.x,
            p.translation.y,
            p.rotation.re,
            p.rotation.im,
            b.linvel().x,
            b.linvel().y,
            b.angvel(),
        ]
        .map(|x| wide(x).to_bits());
        out += &format!("{h:?} {bits:?} {}\n", b.is_sleeping());
    }
    out += &format!("{:?}\n{:?}\n", g.soft.reports(), g.soft.events());
    out
}

#[test]
fn restored_snapshot_continues_bit_for_bit() {
    let mut straight = grasp();
    let mut broken = grasp();
    for k in 0..SNAPSHOT {
        drive(&mut straight, k);
        drive(&mut broken, k);
    }
    assert_eq!(
        state(&straight),
        state(&broken),
        "same runs before the snapshot"
    );
    assert_eq!(
        broken.soft.reports().len(),
        2,
        "snapshot with both contacts active"
    );

    let world_json = serde_json::to_string(&broken.world).unwrap();
    let soft_json = serde_json::to_string(&broken.soft).unwrap();
    let fingers = broken.fingers;
    drop(broken);
    let mut restored = Grasp {
        world: serde_json::from_str(&world_json).unwrap(),
        soft: serde_json::from_str(&soft_json).unwrap(),
        fingers,
    };
    assert_eq!(state(&restored), state(&straight), "restored state");
    // A restored pipeline snapshots to the same text.
    assert_eq!(serde_json::to_string(&restored.soft).unwrap(), soft_json);

    let mut contacts_seen = 0;
    let mut ended = 0;
    for k in SNAPSHOT..STEPS {
        drive(&mut straight, k);
        drive(&mut restored, k);
        assert_eq!(state(&restored), state(&straight), "step {k}");
        contacts_seen += straight.soft.reports().len();
        ended += straight
            .soft
            .events()
            .iter()
            .filter(|e| matches!(e, ContactEvent::Ended { .. }))
            .count();
    }
    // The continuation covered held, slipping-capable and released contacts.
    assert!(contacts_seen > 100 && ended == 2, "{contacts_seen} {ended}");
}
