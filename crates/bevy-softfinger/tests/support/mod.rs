//! The scene the tests share: the paper's example-1 box (100 × 120 mm,
//! 0.3 kg) under gravity between two kinematic paper fingertips (r = 10 mm)
//! pressed 2 mm into its sides, 30 mm above its centre, at 60 Hz; in a Bevy
//! app on bevy_rapier2d, and the same in a plain Rapier world.

// Each test file uses its own part of this module.
#![allow(dead_code)]

use bevy::ecs::system::SystemParamItem;
use bevy::prelude::*;
use bevy_rapier2d::prelude::*;
use bevy_softfinger::prelude::*;
use rapier_softfinger::SoftFingerPipeline;
use rapier_softfinger::rapier::prelude as rp;
use std::f64::consts::PI;

pub const SIXTY_HZ: f32 = 1.0 / 60.0;
/// Half extents of the box \[m\].
pub const HALF: (f32, f32) = (0.05, 0.06);
/// Density of the box \[kg/m²\].
pub const DENSITY: f32 = 25.0;
/// Fingertip radius \[m\].
pub const RADIUS: f32 = 0.010;
/// How far each finger is pressed into its face \[m\].
pub const PRESS: f32 = 0.002;
/// Height of the fingers' centres \[m\].
pub const FINGER_Y: f32 = 0.03;

/// The finger centres' x \[m\]: right, then left.
pub fn finger_x() -> [f32; 2] {
    let x = HALF.0 + RADIUS - PRESS;
    [x, -x]
}

/// The entities of the Bevy scene.
pub struct Scene {
    pub app: App,
    pub object: Entity,
    /// Right finger, then left.
    pub fingers: [Entity; 2],
}

/// A headless app with bevy_rapier (hooks `H`) and the soft fingers, one
/// Rapier step of 1/60 s per update, in a world of `px` length units a metre.
pub fn app_with<H>(px: f32) -> App
where
    H: 'static + BevyPhysicsHooks,
    for<'w, 's> SystemParamItem<'w, 's, H>: BevyPhysicsHooks,
{
    let mut app = App::new();
    app.add_plugins((
        MinimalPlugins,
        TransformPlugin,
        RapierPhysicsPlugin::<H>::pixels_per_meter(px),
        SoftFingerPlugin::<H>::default(),
    ));
    app.insert_resource(TimestepMode::Fixed {
        dt: SIXTY_HZ,
        substeps: 1,
    });
    app
}

/// The grasp in `app`, lengths scaled by `px` units a metre.
pub fn spawn_grasp(app: &mut App, px: f32) -> (Entity, [Entity; 2]) {
    let world = app.world_mut();
    let object = world
        .spawn((
            Transform::default(),
            RigidBody::Dynamic,
            Collider::cuboid(HALF.0 * px, HALF.1 * px),
            ColliderMassProperties::Density(DENSITY / (px * px)),
            SoftObject,
        ))
        .id();
    let [xr, xl] = finger_x();
    let mut finger = |x: f32, pointing: f64| {
        world
            .spawn((
                Transform::from_xyz(x * px, FINGER_Y * px, 0.0),
                RigidBody::KinematicPositionBased,
                Collider::ball(RADIUS * px),
                SoftFinger::paper().pointing(pointing),
            ))
            .id()
    };
    let right = finger(xr, PI);
    let left = finger(xl, 0.0);
    (object, [right, left])
}

/// The scene in metres, game hooks `H`.
pub fn scene_with<H>() -> Scene
where
    H: 'static + BevyPhysicsHooks,
    for<'w, 's> SystemParamItem<'w, 's, H>: BevyPhysicsHooks,
{
    let mut app = app_with::<H>(1.0);
    let (object, fingers) = spawn_grasp(&mut app, 1.0);
    Scene {
        app,
        object,
        fingers,
    }
}

/// The scene in metres, no game hooks.
pub fn scene() -> Scene {
    scene_with::<()>()
}

/// A body's translation \[world units\] and angle \[rad\], read from
/// bevy_rapier's Rapier set.
pub fn body_pose(app: &mut App, entity: Entity) -> (f64, f64, f64) {
    let handle = app
        .world()
        .get::<RapierRigidBodyHandle>(entity)
        .expect("a rigid body")
        .0;
    let mut q = app
        .world_mut()
        .query_filtered::<&RapierRigidBodySet, With<DefaultRapierContext>>();
    let set = q.single(app.world()).unwrap();
    let b = &set.bodies[handle];
    (
        f64::from(b.translation().x),
        f64::from(b.translation().y),
        f64::from(b.rotation().angle()),
    )
}

/// The contacts the plugin published after the last update.
pub fn contacts(app: &App) -> Vec<SoftContact> {
    app.world().resource::<SoftContacts>().contacts.clone()
}

/// The contact events sent since the last call.
pub fn drain_events(app: &mut App) -> Vec<SoftContactEvent> {
    app.world_mut()
        .resource_mut::<Messages<SoftContactEvent>>()
        .drain()
        .collect()
}

/// The same grasp in a plain Rapier world, stepped by the plugin's
/// `step_world`: the box's body, then the pipeline.
pub struct Plain {
    pub world: rp::PhysicsWorld,
    pub soft: SoftFingerPipeline,
    pub object: rp::RigidBodyHandle,
}

impl Plain {
    pub fn new() -> Self {
        let mut world = rp::PhysicsWorld::new();
        world.gravity = rp::Vector::new(0.0, -9.81);
        world.integration_parameters.dt = SIXTY_HZ;
        let object = world.bodies.insert(rp::RigidBodyBuilder::dynamic());
        let co = world.colliders.insert_with_parent(
            rp::ColliderBuilder::cuboid(HALF.0, HALF.1).density(DENSITY),
            object,
            &mut world.bodies,
        );
        let mut soft = SoftFingerPipeline::new();
        soft.insert_object(co, &mut world.colliders).unwrap();
        for (x, pointing) in finger_x().into_iter().zip([PI, 0.0]) {
            let b = world.bodies.insert(
                rp::RigidBodyBuilder::kinematic_position_based()
                    .translation(rp::Vector::new(x, FINGER_Y)),
            );
            let c = world.colliders.insert_with_parent(
                rp::ColliderBuilder::ball(RADIUS),
                b,
                &mut world.bodies,
            );
            let finger = SoftFinger::paper().pointing(pointing).to_finger();
            soft.insert_finger(c, finger, &mut world.colliders).unwrap();
        }
        Self {
            world,
            soft,
            object,
        }
    }

    pub fn step(&mut self) {
        self.soft.step_world(&mut self.world, &(), &());
    }

    pub fn pose(&self) -> (f64, f64, f64) {
        let b = &self.world.bodies[self.object];
        (
            f64::from(b.translation().x),
            f64::from(b.translation().y),
            f64::from(b.rotation().angle()),
        )
    }
}
