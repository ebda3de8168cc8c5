//! A game's own `BevyPhysicsHooks` keep filtering its pairs beside the soft
//! fingers, and filter the finger–object pairs it flags.

mod support;

use bevy::ecs::system::SystemParam;
use bevy::platform::collections::HashSet;
use bevy::prelude::*;
use bevy_rapier2d::prelude::*;
use support::*;

/// The entities whose pairs the game's hooks turn off.
#[derive(Resource, Default)]
struct Ghosts(HashSet<Entity>);

#[derive(SystemParam)]
struct GhostHooks<'w> {
    ghosts: Res<'w, Ghosts>,
}

impl BevyPhysicsHooks for GhostHooks<'_> {
    fn filter_contact_pair(&self, context: PairFilterContextView) -> Option<SolverFlags> {
        let ghost = |e: Entity| self.ghosts.0.contains(&e);
        if ghost(context.collider1()) || ghost(context.collider2()) {
            None
        } else {
            Some(SolverFlags::COMPUTE_RIGID_IMPULSES)
        }
    }
}

#[test]
fn the_games_hooks_filter_its_pairs_and_the_finger_object_pairs_it_flags() {
    let mut s = scene_with::<GhostHooks>();
    let world = s.app.world_mut();
    // A floor far from the grasp, and two balls dropped on it, both flagged
    // for the game's filter; the game makes one a ghost.
    world.spawn((
        Transform::from_xyz(5.0, -1.0, 0.0),
        RigidBody::Fixed,
        Collider::cuboid(1.0, 0.1),
    ));
    let mut ball = |x: f32| {
        world
            .spawn((
                Transform::from_xyz(x, -0.5, 0.0),
                RigidBody::Dynamic,
                Collider::ball(0.1),
                ActiveHooks::FILTER_CONTACT_PAIRS,
            ))
            .id()
    };
    let (solid, ghost) = (ball(4.8), ball(5.2));
    // The game also flags the right finger and makes it a ghost: the soft
    // contact asks the game's filter, which turns that pair off too.
    let [right, left] = s.fingers;
    world
        .entity_mut(right)
        .insert(ActiveHooks::FILTER_CONTACT_PAIRS);
    world.insert_resource(Ghosts(HashSet::from_iter([ghost, right])));
    s.app.update();
    let c = contacts(&s.app);
    assert_eq!(c.len(), 1, "{c:?}");
    assert_eq!((c[0].finger, c[0].object), (left, s.object));
    // The game's filter is asked every step: without the ghost finger, both
    // fingers hold the box again.
    s.app.world_mut().resource_mut::<Ghosts>().0.remove(&right);
    for _ in 0..59 {
        s.app.update();
        assert_eq!(contacts(&s.app).len(), 2);
    }
    let (_, y_box, _) = body_pose(&mut s.app, s.object);
    // The frame with one finger let it drop by about 3 mm (measured) before
    // the grip closed again; a box that fell would be far below.
    assert!(y_box.abs() < 0.01, "the box is held, at {y_box} m");
    let (_, y_solid, _) = body_pose(&mut s.app, solid);
    let (_, y_ghost, _) = body_pose(&mut s.app, ghost);
    // The solid ball rests on the floor's top (y = -0.9) at its centre −0.8.
    assert!((y_solid + 0.8).abs() < 0.01, "solid ball at {y_solid} m");
    assert!(y_ghost < -1.5, "the ghost fell through, to {y_ghost} m");
}
