//! A user's own Rapier world (ground, a stack of boxes, a ball and the user's
//! own contact filter) gains two soft fingers in a few lines, and they pick
//! up a box.
//!
//! `cargo run --release --example embed_in_world`

use rapier_softfinger::prelude::*;
use rapier_softfinger::rapier::prelude::*;

/// The user's hooks: the "ghost" ball passes through the ground.
struct UserHooks {
    ghost: ColliderHandle,
    ground: ColliderHandle,
}

impl PhysicsHooks for UserHooks {
    fn filter_contact_pair(&self, ctx: &PairFilterContext) -> Option<SolverFlags> {
        let pair = [ctx.collider1, ctx.collider2];
        if pair.contains(&self.ghost) && pair.contains(&self.ground) {
            None
        } else {
            Some(SolverFlags::default())
        }
    }
}

fn main() {
    // The user's world, in metres, as it was before soft fingers.
    let mut world = PhysicsWorld::new();
    world.integration_parameters.dt = 5e-4; // the soft grasp rings at ~40 Hz
    let ground_body = world
        .bodies
        .insert(RigidBodyBuilder::fixed().translation(Vector::new(0.0, -0.01)));
    let ground = world.colliders.insert_with_parent(
        ColliderBuilder::cuboid(1.0, 0.01),
        ground_body,
        &mut world.bodies,
    );
    for k in 0..3 {
        let b = world.bodies.insert(
            RigidBodyBuilder::dynamic().translation(Vector::new(0.3, 0.021 + 0.042 * k as Real)),
        );
        world.colliders.insert_with_parent(
            ColliderBuilder::cuboid(0.02, 0.02),
            b,
            &mut world.bodies,
        );
    }
    let ghost_body = world
        .bodies
        .insert(RigidBodyBuilder::dynamic().translation(Vector::new(-0.3, 0.05)));
    let ghost = world.colliders.insert_with_parent(
        ColliderBuilder::ball(0.02).active_hooks(ActiveHooks::FILTER_CONTACT_PAIRS),
        ghost_body,
        &mut world.bodies,
    );
    let user_hooks = UserHooks { ghost, ground };
    // The box to pick up: 100 mm x 120 mm, 0.3 kg, resting on the ground. The
    // soft contact is undamped, as in the paper; the box's own damping lets its
    // swing in the grasp (about 20 Hz) settle.
    let box_body = world.bodies.insert(
        RigidBodyBuilder::dynamic()
            .translation(Vector::new(0.0, 0.06))
            .linear_damping(3.0)
            .angular_damping(3.0),
    );
    let box_co = world.colliders.insert_with_parent(
        ColliderBuilder::cuboid(0.05, 0.06).mass(0.3),
        box_body,
        &mut world.bodies,
    );

    // Two soft fingers: kinematic discs of the paper's fingertip, 2 mm into the box's sides.
    let mut soft = SoftFingerPipeline::new();
    soft.insert_object(box_co, &mut world.colliders).unwrap();
    let mut fingers = Vec::new();
    for (side, towards) in [(1.0, std::f64::consts::PI), (-1.0, 0.0)] {
        let body = world.bodies.insert(
            RigidBodyBuilder::kinematic_position_based()
                .translation(Vector::new(side * (0.05 + 0.010 - 0.002), 0.06)),
        );
        let disc = world.colliders.insert_with_parent(
            ColliderBuilder::ball(0.010),
            body,
            &mut world.bodies,
        );
        soft.insert_finger(
            disc,
            SoftFingerBuilder::stiffness_of(Fingertip::PAPER)
                .pointing(towards)
                .friction(1.0)
                .build(),
            &mut world.colliders,
        )
        .unwrap();
        fingers.push(body);
    }

    println!(
        "{:>6} {:>17} {:>10} {:>9} {:>9} {:>9}",
        "t [s]", "box y [mm] min-max", "theta[deg]", "F_r1 [N]", "F_phi1[N]", "ghost y"
    );
    let (mut y_min, mut y_max) = (Real::MAX, Real::MIN);
    let lift_start = 0.2;
    for step in 0..=4000 {
        let t = step as Real * 5e-4;
        // Lift the fingers by 50 mm over 0.5 s, then hold.
        let lift = ((t - lift_start) / 0.5).clamp(0.0, 1.0) * 0.05;
        for (k, &f) in fingers.iter().enumerate() {
            let side = if k == 0 { 1.0 } else { -1.0 };
            let target = Vector::new(side * 0.058, 0.06 + lift);
            world.bodies[f].set_next_kinematic_translation(target);
        }
        soft.step_world(&mut world, &user_hooks, &());
        let y = world.bodies[box_body].translation().y * 1000.0;
        (y_min, y_max) = (y_min.min(y), y_max.max(y));
        if step % 400 == 0 {
            let b = &world.bodies[box_body];
            let r = soft.reports().first();
            println!(
                "{:>6.2} {:>8.3}-{:<8.3} {:>10.4} {:>9.4} {:>9.4} {:>9.3}",
                t,
                y_min,
                y_max,
                b.rotation().angle().to_degrees(),
                r.map_or(0.0, |r| r.f_r),
                r.map_or(0.0, |r| r.f_phi),
                world.bodies[ghost_body].translation().y
            );
            (y_min, y_max) = (Real::MAX, Real::MIN);
        }
    }
    let y = world.bodies[box_body].translation().y * 1000.0;
    println!("\nthe box hangs at {y:.2} mm (it started at 60 mm; the fingers rose 50 mm)");
    println!(
        "the ghost ball fell through the ground by the user's own hook: y = {:.2} m",
        world.bodies[ghost_body].translation().y
    );
}
