//! Fingers and objects follow their entities: despawns, removed and changed
//! components, mid-grasp.

mod support;

use bevy::prelude::*;
use bevy_softfinger::prelude::*;
use support::*;

/// The scene after one second of holding.
fn held_scene() -> Scene {
    let mut s = scene();
    for _ in 0..60 {
        s.app.update();
    }
    assert_eq!(contacts(&s.app).len(), 2);
    drain_events(&mut s.app);
    s
}

fn registered(app: &App) -> usize {
    app.world().resource::<SoftFingerState>().registered()
}

#[test]
fn the_first_frame_starts_both_contacts_with_their_entities() {
    let mut s = scene();
    s.app.update();
    let events = drain_events(&mut s.app);
    for f in s.fingers {
        assert!(
            events.contains(&SoftContactEvent::Started {
                finger: f,
                object: s.object
            }),
            "{events:?}"
        );
    }
    let c = contacts(&s.app);
    assert_eq!(
        c.iter()
            .map(|c| (c.finger, c.object))
            .collect::<Vec<_>>()
            .len(),
        2
    );
    for f in s.fingers {
        assert!(c.iter().any(|c| c.finger == f && c.object == s.object));
    }
    // The plugin's reserved bit is in the finger's component, where
    // bevy_rapier's sync reads it.
    let groups = s
        .app
        .world()
        .get::<bevy_rapier2d::prelude::CollisionGroups>(s.fingers[0]);
    assert_eq!(
        groups.map(|g| g.memberships),
        Some(bevy_rapier2d::prelude::Group::GROUP_32)
    );
}

#[test]
fn despawning_a_finger_mid_grasp_ends_its_contact_and_the_box_falls() {
    let mut s = held_scene();
    let (gone, kept) = (s.fingers[0], s.fingers[1]);
    s.app.world_mut().despawn(gone);
    s.app.update();
    let events = drain_events(&mut s.app);
    assert_eq!(
        events,
        vec![SoftContactEvent::Ended {
            finger: gone,
            object: s.object
        }]
    );
    assert_eq!(registered(&s.app), 2, "one finger and the box");
    let c = contacts(&s.app);
    assert!(c.iter().all(|c| c.finger == kept), "{c:?}");
    // One finger cannot hold it: it drops.
    for _ in 0..60 {
        s.app.update();
    }
    let (_, y, _) = body_pose(&mut s.app, s.object);
    assert!(y < -0.1, "the box fell to {y} m");
}

#[test]
fn despawning_the_object_mid_grasp_ends_both_contacts_and_the_run_goes_on() {
    let mut s = held_scene();
    s.app.world_mut().despawn(s.object);
    s.app.update();
    let mut events = drain_events(&mut s.app);
    events.sort_by_key(|e| format!("{e:?}"));
    let mut want: Vec<_> = s
        .fingers
        .iter()
        .map(|&f| SoftContactEvent::Ended {
            finger: f,
            object: s.object,
        })
        .collect();
    want.sort_by_key(|e| format!("{e:?}"));
    assert_eq!(events, want);
    assert!(contacts(&s.app).is_empty());
    assert_eq!(registered(&s.app), 2, "the two fingers");
    // A new box between the fingers is held again.
    let world = s.app.world_mut();
    let again = world
        .spawn((
            Transform::default(),
            bevy_rapier2d::prelude::RigidBody::Dynamic,
            bevy_rapier2d::prelude::Collider::cuboid(HALF.0, HALF.1),
            bevy_rapier2d::prelude::ColliderMassProperties::Density(DENSITY),
            SoftObject,
        ))
        .id();
    for _ in 0..60 {
        s.app.update();
    }
    let c = contacts(&s.app);
    assert_eq!(c.len(), 2);
    assert!(c.iter().all(|c| c.object == again));
    let (_, y, _) = body_pose(&mut s.app, again);
    assert!(y.abs() < 2e-3, "held at {y} m");
}

#[test]
fn removing_the_soft_finger_component_gives_the_game_its_groups_back() {
    let mut s = held_scene();
    let f = s.fingers[0];
    s.app.world_mut().entity_mut(f).remove::<SoftFinger>();
    s.app.update();
    assert!(contacts(&s.app).iter().all(|c| c.finger != f));
    assert_eq!(registered(&s.app), 2);
    // The game had set no groups: the plugin's component is gone again.
    s.app.update();
    assert!(
        s.app
            .world()
            .get::<bevy_rapier2d::prelude::CollisionGroups>(f)
            .is_none()
    );
    // The ball is a rigid collider again: it pushes the box rigidly (the
    // box, 2 mm into it, is pushed out).
    for _ in 0..30 {
        s.app.update();
    }
    let (x, _, _) = body_pose(&mut s.app, s.object);
    assert!(x < -1e-3, "pushed to x = {x} m");
}

#[test]
fn a_finger_made_slippery_at_run_time_lets_the_box_slide_out() {
    let mut s = held_scene();
    for f in s.fingers {
        let mut finger = s.app.world_mut().get_mut::<SoftFinger>(f).unwrap();
        *finger = finger.friction(0.0);
    }
    s.app.update();
    let c = contacts(&s.app);
    assert_eq!(c.len(), 2, "still touching");
    // μ = 0: no shear force, so nothing holds the box up.
    assert!(c.iter().all(|c| c.report.f_phi.abs() < 1e-9), "{c:?}");
    for _ in 0..60 {
        s.app.update();
    }
    let (_, y, _) = body_pose(&mut s.app, s.object);
    assert!(y < -0.05, "the box slid down to {y} m");
    // Only the friction changed: the fingertip keeps its stiffness.
    let soft = s.app.world().resource::<SoftFingerState>();
    let h = soft.collider(s.fingers[0]).unwrap();
    assert_eq!(
        soft.pipeline().fingertip(h).map(|t| t.k_r),
        Some(Fingertip::PAPER.k_r)
    );
}

#[test]
fn a_finger_stiffened_at_run_time_takes_its_new_stiffness() {
    let mut s = held_scene();
    let f_r = |app: &App| contacts(app).iter().map(|c| c.report.f_r).sum::<f64>();
    let before = f_r(&s.app);
    for f in s.fingers {
        let mut finger = s.app.world_mut().get_mut::<SoftFinger>(f).unwrap();
        finger.k_r *= 2.0;
    }
    s.app.update();
    let soft = s.app.world().resource::<SoftFingerState>();
    for f in s.fingers {
        let h = soft.collider(f).unwrap();
        assert_eq!(
            soft.pipeline().fingertip(h).map(|t| t.k_r),
            Some(2.0 * Fingertip::PAPER.k_r)
        );
    }
    // The same 2 mm press, twice the radial stiffness: about twice the squeeze.
    let after = f_r(&s.app);
    assert!(
        (after / before - 2.0).abs() < 0.1,
        "F_r {before} N then {after} N"
    );
}

#[test]
fn the_games_collision_groups_on_a_finger_keep_the_reserved_bit_and_still_filter() {
    use bevy_rapier2d::prelude::{CollisionGroups, Group, RapierContextColliders};
    let mut s = held_scene();
    let [right, left] = s.fingers;
    let world = s.app.world_mut();
    // The game puts both fingers in group 1; it lets the right one touch
    // all groups and the left one none.
    world
        .entity_mut(right)
        .insert(CollisionGroups::new(Group::GROUP_1, Group::ALL));
    world
        .entity_mut(left)
        .insert(CollisionGroups::new(Group::GROUP_1, Group::NONE));
    s.app.update();
    s.app.update();
    let c = contacts(&s.app);
    assert_eq!(c.len(), 1, "{c:?}");
    assert_eq!(c[0].finger, right);
    // bevy_rapier's collider has the reserved bit, the game's filter, and
    // the component says the same, so that no sync of bevy_rapier undoes it.
    for (f, filter) in [(right, Group::ALL), (left, Group::NONE)] {
        let component = *s.app.world().get::<CollisionGroups>(f).unwrap();
        assert_eq!(component, CollisionGroups::new(Group::GROUP_32, filter));
        let h = s
            .app
            .world()
            .resource::<SoftFingerState>()
            .collider(f)
            .unwrap();
        let mut q = s.app.world_mut().query::<&RapierContextColliders>();
        let co = &q.single(s.app.world()).unwrap().colliders[h];
        assert_eq!(CollisionGroups::from(co.collision_groups()), component);
    }
    // Frames later nothing has changed them back.
    for _ in 0..10 {
        s.app.update();
    }
    assert_eq!(
        *s.app.world().get::<CollisionGroups>(right).unwrap(),
        CollisionGroups::new(Group::GROUP_32, Group::ALL)
    );
}

#[test]
fn a_bigger_box_shape_at_run_time_is_squeezed_harder() {
    use bevy_rapier2d::prelude::Collider;
    let mut s = held_scene();
    let before = contacts(&s.app)[0].report.delta_r;
    // 1 mm wider on each side: 3 mm of press instead of 2.
    *s.app.world_mut().get_mut::<Collider>(s.object).unwrap() =
        Collider::cuboid(HALF.0 + 0.001, HALF.1);
    s.app.update();
    let c = contacts(&s.app);
    assert_eq!(c.len(), 2);
    let after = c[0].report.delta_r;
    assert!(
        (after - before - 1.0).abs() < 0.1,
        "δ_r {before} mm then {after} mm"
    );
}
