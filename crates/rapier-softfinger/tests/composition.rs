//! Checks that the plugin composes with the rest of a Rapier world: rigid contact is off for
//! finger–object pairs only, the user's hooks, collision groups and collision types keep
//! their meaning, users' own forces survive every step bit for bit, an idle plugin changes
//! nothing, and the soft contact obeys Newton's third law.

mod support;

use rapier_softfinger::prelude::*;
use rapier_softfinger::rapier::prelude::*;
use std::sync::Mutex;
use support::wide;

/// Fingertip radius, world units (m): `Fingertip::PAPER` is r = 10 mm.
const R: Real = 0.010;
/// Object half extents (m).
const HX: Real = 0.05;
const HY: Real = 0.03;

fn world(gravity: bool) -> PhysicsWorld {
    let mut w = PhysicsWorld::new();
    w.gravity = if gravity {
        Vector::new(0.0, -9.81)
    } else {
        Vector::ZERO
    };
    // The soft contact rings at ~100 rad/s here; 1 ms keeps omega dt ~ 0.1.
    w.integration_parameters.dt = 1e-3;
    w
}

fn paper_finger() -> SoftFinger {
    SoftFingerBuilder::stiffness_of(Fingertip::PAPER).build()
}

/// A fixed ground slab with its top face at y = 0.
fn ground(w: &mut PhysicsWorld) -> ColliderHandle {
    let b = w
        .bodies
        .insert(RigidBodyBuilder::fixed().translation(Vector::new(0.0, -0.05)));
    w.colliders
        .insert_with_parent(ColliderBuilder::cuboid(1.0, 0.05), b, &mut w.bodies)
}

fn body_with(
    w: &mut PhysicsWorld,
    body: RigidBodyBuilder,
    collider: ColliderBuilder,
) -> (RigidBodyHandle, ColliderHandle) {
    let b = w.bodies.insert(body);
    let c = w.colliders.insert_with_parent(collider, b, &mut w.bodies);
    (b, c)
}

/// The object: a 0.3 kg cuboid.
fn object_collider() -> ColliderBuilder {
    ColliderBuilder::cuboid(HX, HY).density(50.0)
}

fn bodies_bits(w: &PhysicsWorld) -> Vec<[u64; 6]> {
    let bits = |x: Real| wide(x).to_bits();
    w.bodies
        .iter()
        .map(|(_, b)| {
            let p = b.position();
            [
                bits(p.translation.x),
                bits(p.translation.y),
                bits(p.rotation.angle()),
                bits(b.linvel().x),
                bits(b.linvel().y),
                bits(b.angvel()),
            ]
        })
        .collect()
}

fn touching(w: &PhysicsWorld, a: ColliderHandle, b: ColliderHandle) -> bool {
    w.narrow_phase
        .contact_pair(a, b)
        .is_some_and(|p| p.has_any_active_contact())
}

/// Whether Rapier computed any contact point at all for the pair.
fn has_points(w: &PhysicsWorld, a: ColliderHandle, b: ColliderHandle) -> bool {
    w.narrow_phase
        .contact_pair(a, b)
        .is_some_and(|p| p.manifolds().iter().any(|m| !m.points.is_empty()))
}

#[test]
fn rigid_contact_is_off_for_finger_object_pairs_only() {
    let mut w = world(true);
    let ground = ground(&mut w);
    let (object_body, object) = body_with(
        &mut w,
        RigidBodyBuilder::dynamic().translation(Vector::new(0.0, HY + 0.001)),
        object_collider(),
    );
    // A fixed finger pressing 0.5 mm into the object's left face (the rigid contact would
    // shove the 0.3 kg object away; the soft one pushes with 0.3 N, well inside the ground
    // friction of 0.5 * 6 N).
    let (_, finger) = body_with(
        &mut w,
        RigidBodyBuilder::fixed().translation(Vector::new(-HX - R + 0.0005, HY)),
        ColliderBuilder::ball(R),
    );
    // A rigid ball, not registered, dropped on the object.
    let (ball_body, ball) = body_with(
        &mut w,
        RigidBodyBuilder::dynamic().translation(Vector::new(0.02, 2.0 * HY + 0.05)),
        ColliderBuilder::ball(0.01).density(1000.0),
    );
    let mut soft = SoftFingerPipeline::new();
    soft.insert_object(object, &mut w.colliders).unwrap();
    soft.insert_finger(
        finger,
        SoftFingerBuilder::stiffness_of(Fingertip::PAPER)
            .friction(0.5)
            .build(),
        &mut w.colliders,
    )
    .unwrap();
    for _ in 0..1000 {
        soft.step_world(&mut w, &(), &());
        assert!(
            !has_points(&w, finger, object),
            "no rigid finger-object contact"
        );
    }
    // The object rests on the ground and the ball on the object, within Rapier's allowed
    // penetration (5 mm by default; resting contacts settle well inside 1 mm).
    let y_object = wide(w.bodies[object_body].translation().y);
    let y_ball = wide(w.bodies[ball_body].translation().y);
    assert!((y_object - wide(HY)).abs() < 1e-3, "object at {y_object}");
    assert!(
        (y_ball - 2.0 * wide(HY) - 0.01).abs() < 1e-3,
        "ball at {y_ball}"
    );
    assert!(touching(&w, object, ground) && touching(&w, ball, object));
    let c = soft.report(finger, object).expect("soft contact");
    assert!(c.f_r > 0.0 && c.delta_r > 0.0);
}

#[test]
fn finger_still_collides_rigidly_with_colliders_that_are_not_objects() {
    // Two registered fixed fingers side by side carry a dynamic plank that is not an object.
    let mut w = world(true);
    let mut soft = SoftFingerPipeline::new();
    let mut fingers = Vec::new();
    for x in [-0.015, 0.015] {
        let (_, f) = body_with(
            &mut w,
            RigidBodyBuilder::fixed().translation(Vector::new(x, 0.0)),
            ColliderBuilder::ball(R),
        );
        soft.insert_finger(f, paper_finger(), &mut w.colliders)
            .unwrap();
        fingers.push(f);
    }
    // An object somewhere else, so that the pipeline has a pair to think about.
    let (_, object) = body_with(
        &mut w,
        RigidBodyBuilder::fixed().translation(Vector::new(1.0, 0.0)),
        object_collider(),
    );
    soft.insert_object(object, &mut w.colliders).unwrap();
    let (plank_body, plank) = body_with(
        &mut w,
        RigidBodyBuilder::dynamic().translation(Vector::new(0.0, R + 0.03)),
        ColliderBuilder::cuboid(0.04, 0.005),
    );
    for _ in 0..500 {
        soft.step_world(&mut w, &(), &());
    }
    let y = wide(w.bodies[plank_body].translation().y);
    // Resting on both ball tops (y = R), within 1 mm of Rapier's resting penetration.
    assert!((y - wide(R) - 0.005).abs() < 1e-3, "plank at {y}");
    assert!(fingers.iter().all(|&f| touching(&w, f, plank)));
    assert!(soft.reports().is_empty());
}

#[test]
fn soft_contact_follows_rapiers_active_collision_types() {
    // Rapier pairs a kinematic body with a fixed one only if a collider asks for it; so does
    // the plugin.
    for ask in [false, true] {
        let mut w = world(false);
        let (_, object) = body_with(&mut w, RigidBodyBuilder::fixed(), object_collider());
        let mut finger_co = ColliderBuilder::ball(R);
        if ask {
            finger_co = finger_co.active_collision_types(ActiveCollisionTypes::all());
        }
        let (_, finger) = body_with(
            &mut w,
            RigidBodyBuilder::kinematic_position_based()
                .translation(Vector::new(HX + R - 0.001, 0.0)),
            finger_co,
        );
        let mut soft = SoftFingerPipeline::new();
        soft.insert_object(object, &mut w.colliders).unwrap();
        soft.insert_finger(finger, paper_finger(), &mut w.colliders)
            .unwrap();
        soft.step_world(&mut w, &(), &());
        assert_eq!(soft.report(finger, object).is_some(), ask);
    }
}

/// A user's contact-pair filter: records every pair it is asked about and rejects the listed
/// ones.
#[derive(Default)]
struct UserFilter {
    seen: Mutex<Vec<(ColliderHandle, ColliderHandle)>>,
    reject: Vec<(ColliderHandle, ColliderHandle)>,
}

impl UserFilter {
    fn rejecting(pairs: &[(ColliderHandle, ColliderHandle)]) -> Self {
        Self {
            seen: Mutex::new(Vec::new()),
            reject: pairs.to_vec(),
        }
    }

    fn saw(&self, a: ColliderHandle, b: ColliderHandle) -> bool {
        self.seen
            .lock()
            .unwrap()
            .iter()
            .any(|&p| p == (a, b) || p == (b, a))
    }
}

impl PhysicsHooks for UserFilter {
    fn filter_contact_pair(&self, c: &PairFilterContext) -> Option<SolverFlags> {
        let pair = (c.collider1, c.collider2);
        self.seen.lock().unwrap().push(pair);
        let rejected = self
            .reject
            .iter()
            .any(|&(a, b)| (a, b) == pair || (b, a) == pair);
        (!rejected).then_some(SolverFlags::COMPUTE_RIGID_IMPULSES)
    }
}

#[test]
fn user_filter_sees_its_own_pairs_only_and_its_decisions_apply() {
    let mut w = world(true);
    let ground = ground(&mut w);
    // The user asks for pair filtering on the object and rejects object-ground.
    let (object_body, object) = body_with(
        &mut w,
        RigidBodyBuilder::dynamic().translation(Vector::new(0.0, HY + 0.001)),
        object_collider().active_hooks(ActiveHooks::FILTER_CONTACT_PAIRS),
    );
    // Registered fingers carrying a plank: their pairs are none of the user's business.
    let mut soft = SoftFingerPipeline::new();
    soft.insert_object(object, &mut w.colliders).unwrap();
    let mut fingers = Vec::new();
    for x in [0.3, 0.33] {
        let (_, f) = body_with(
            &mut w,
            RigidBodyBuilder::fixed().translation(Vector::new(x, 0.1)),
            ColliderBuilder::ball(R),
        );
        soft.insert_finger(f, paper_finger(), &mut w.colliders)
            .unwrap();
        fingers.push(f);
    }
    let (plank_body, plank) = body_with(
        &mut w,
        RigidBodyBuilder::dynamic().translation(Vector::new(0.315, 0.1 + R + 0.01)),
        ColliderBuilder::cuboid(0.04, 0.005),
    );
    let user = UserFilter::rejecting(&[(object, ground)]);
    for _ in 0..300 {
        soft.step_world(&mut w, &user, &());
    }
    // The object fell through the ground (0.3 s of free fall: 0.44 m), the plank did not
    // fall through the fingers.
    assert!(wide(w.bodies[object_body].translation().y) < -0.3);
    assert!(wide(w.bodies[plank_body].translation().y) > 0.1 + wide(R));
    assert!(user.saw(object, ground));
    // The fingers are 0.3 m from the object, never within reach: neither Rapier nor the
    // plugin asks about those pairs (the next test covers pairs in reach).
    assert!(fingers.iter().all(|&f| !user.saw(f, object)));
    for &(a, b) in user.seen.lock().unwrap().iter() {
        assert!(a == object || b == object, "asked about {a:?}-{b:?}");
    }
    assert!(!user.saw(fingers[0], plank) && !user.saw(fingers[1], plank));
}

#[test]
fn user_filter_rejecting_a_finger_object_pair_prevents_the_soft_contact() {
    // Where the user's flag is: on the finger (set before registering it) or on the object.
    for (flag_finger, flag_object, reject) in [
        (true, false, true),
        (false, true, true),
        (true, false, false),
        (false, true, false),
    ] {
        let mut w = world(false);
        let hooks = |on| {
            if on {
                ActiveHooks::FILTER_CONTACT_PAIRS
            } else {
                ActiveHooks::empty()
            }
        };
        let (object_body, object) = body_with(
            &mut w,
            RigidBodyBuilder::dynamic(),
            object_collider().active_hooks(hooks(flag_object)),
        );
        let (_, finger) = body_with(
            &mut w,
            RigidBodyBuilder::fixed().translation(Vector::new(HX + R - 0.001, 0.0)),
            ColliderBuilder::ball(R).active_hooks(hooks(flag_finger)),
        );
        let mut soft = SoftFingerPipeline::new();
        soft.insert_object(object, &mut w.colliders).unwrap();
        soft.insert_finger(finger, paper_finger(), &mut w.colliders)
            .unwrap();
        let user = if reject {
            UserFilter::rejecting(&[(finger, object)])
        } else {
            UserFilter::default()
        };
        for _ in 0..20 {
            soft.step_world(&mut w, &user, &());
        }
        assert!(user.saw(finger, object));
        let v = w.bodies[object_body].linvel();
        assert_eq!(soft.report(finger, object).is_some(), !reject);
        if reject {
            // Neither soft nor rigid: the object never moves.
            assert!(soft.reports().is_empty() && soft.events().is_empty());
            assert_eq!(v, Vector::ZERO);
        } else {
            assert!(v.x < 0.0, "pushed away from the finger: {v:?}");
        }
        assert!(!has_points(&w, finger, object));
    }
}

#[test]
fn groups_that_exclude_a_finger_object_pair_mean_no_soft_contact() {
    let excluded = InteractionGroups::new(
        Group::GROUP_1,
        Group::ALL.difference(Group::GROUP_2),
        InteractionTestMode::And,
    );
    let in_group_2 = InteractionGroups::new(Group::GROUP_2, Group::ALL, InteractionTestMode::And);
    for (collision, solver) in [(true, false), (false, true), (false, false)] {
        let mut w = world(true);
        let ground = ground(&mut w);
        let (object_body, object) = body_with(
            &mut w,
            RigidBodyBuilder::dynamic().translation(Vector::new(0.0, HY + 0.001)),
            object_collider()
                .collision_groups(in_group_2)
                .solver_groups(in_group_2),
        );
        let mut finger_co = ColliderBuilder::ball(R);
        if collision {
            finger_co = finger_co.collision_groups(excluded);
        }
        if solver {
            finger_co = finger_co.solver_groups(excluded);
        }
        let (_, finger) = body_with(
            &mut w,
            RigidBodyBuilder::fixed().translation(Vector::new(-HX - R + 0.001, HY)),
            finger_co,
        );
        let mut soft = SoftFingerPipeline::new();
        soft.insert_object(object, &mut w.colliders).unwrap();
        soft.insert_finger(finger, paper_finger(), &mut w.colliders)
            .unwrap();
        for _ in 0..300 {
            soft.step_world(&mut w, &(), &());
            assert_eq!(
                soft.report(finger, object).is_some(),
                !(collision || solver),
                "collision groups excluded: {collision}, solver groups excluded: {solver}"
            );
        }
        // The object still rests on the ground.
        assert!(touching(&w, object, ground));
        let x = wide(w.bodies[object_body].translation().x);
        if collision || solver {
            // Rapier's resting contact jitters by ~1e-11 m; a 1 mm deep soft contact would
            // have pushed the object by millimetres.
            assert!(x.abs() < 1e-6, "nothing pushed the object sideways: {x}");
        }
    }
}

#[test]
fn users_forces_and_torques_survive_every_step_bit_for_bit() {
    let mut w = world(false);
    let (object_body, object) = body_with(&mut w, RigidBodyBuilder::dynamic(), object_collider());
    let (finger_body, finger) = body_with(
        &mut w,
        RigidBodyBuilder::dynamic().translation(Vector::new(HX + R - 0.001, 0.01)),
        ColliderBuilder::ball(R).density(1000.0),
    );
    let mut soft = SoftFingerPipeline::new();
    soft.insert_object(object, &mut w.colliders).unwrap();
    soft.insert_finger(
        finger,
        // Contact direction -x (polar angle pi) at psi = pi/2 in the finger frame.
        SoftFingerBuilder::stiffness_of(Fingertip::PAPER)
            .local_rotation(std::f64::consts::FRAC_PI_2)
            .initial_shear(0.1)
            .build(),
        &mut w.colliders,
    )
    .unwrap();
    // Values that do not survive an add-then-subtract in f32 (0.1 + 12.345 - 12.345 != 0.1).
    let user = [
        // The finger is pressed against the object (its -0.7 N beats the 1.2 N the soft
        // contact starts with once it is 0.8 mm deep), so the contact lasts.
        (object_body, Vector::new(0.1, -0.37), 0.013),
        (finger_body, Vector::new(-0.7, 0.37), -0.0123),
    ];
    for &(b, f, t) in &user {
        w.bodies[b].add_force(f, true);
        w.bodies[b].add_torque(t, true);
    }
    let mut in_contact = 0;
    for _ in 0..300 {
        soft.step_world(&mut w, &(), &());
        in_contact += !soft.reports().is_empty() as usize;
        for &(b, f, t) in &user {
            assert_eq!(w.bodies[b].user_force(), f);
            assert_eq!(wide(w.bodies[b].user_torque()).to_bits(), wide(t).to_bits());
        }
    }
    // The finger bounces on the object again and again (elastic contact, pressed back by
    // its user force): the plugin's save-add-restore ran on many of these steps.
    assert!(in_contact > 20, "{in_contact}");
}

/// The world of `plugin_is_idle_without_contacts` with the plugin's colliders in it: an object
/// dropping on the ground with a rigid ball after it, and two fingers (one kinematic, moving)
/// out of reach.
fn idle_world() -> (
    PhysicsWorld,
    ColliderHandle,
    [ColliderHandle; 2],
    RigidBodyHandle,
) {
    let mut w = world(true);
    ground(&mut w);
    let (_, object) = body_with(
        &mut w,
        RigidBodyBuilder::dynamic()
            .translation(Vector::new(0.0, HY + 0.02))
            .rotation(0.1),
        object_collider(),
    );
    body_with(
        &mut w,
        RigidBodyBuilder::dynamic().translation(Vector::new(0.02, 2.0 * HY + 0.08)),
        ColliderBuilder::ball(0.01).density(1000.0),
    );
    let (_, f1) = body_with(
        &mut w,
        RigidBodyBuilder::fixed().translation(Vector::new(0.5, 0.3)),
        ColliderBuilder::ball(R),
    );
    let (kinematic, f2) = body_with(
        &mut w,
        RigidBodyBuilder::kinematic_position_based().translation(Vector::new(-0.5, 0.3)),
        ColliderBuilder::ball(R),
    );
    (w, object, [f1, f2], kinematic)
}

#[test]
fn plugin_is_idle_without_contacts() {
    let (mut with, object, fingers, kinematic) = idle_world();
    let (mut without, _, _, _) = idle_world();
    let mut soft = SoftFingerPipeline::new();
    soft.insert_object(object, &mut with.colliders).unwrap();
    for f in fingers {
        soft.insert_finger(f, paper_finger(), &mut with.colliders)
            .unwrap();
    }
    for k in 0..600 {
        let target = Pose::new(Vector::new(-0.5 + 1e-4 * k as Real, 0.3), 0.01 * k as Real);
        for w in [&mut with, &mut without] {
            w.bodies[kinematic].set_next_kinematic_position(target);
        }
        soft.step_world(&mut with, &(), &());
        without.step();
        assert_eq!(bodies_bits(&with), bodies_bits(&without), "step {k}");
        assert!(soft.reports().is_empty());
    }
}

#[test]
fn soft_load_on_a_dynamic_finger_is_the_opposite_of_the_objects() {
    // One substep: the plugin evaluates at the step-start poses and Rapier integrates
    // v' = v + F dt / m exactly as notes section 3 describes.
    let mut w = world(false);
    w.integration_parameters.num_solver_iterations = 1;
    let (object_body, object) = body_with(
        &mut w,
        RigidBodyBuilder::dynamic().rotation(0.05),
        object_collider(),
    );
    let (finger_body, finger) = body_with(
        &mut w,
        RigidBodyBuilder::dynamic().translation(Vector::new(HX + R - 0.0015, 0.012)),
        ColliderBuilder::ball(R).density(1000.0),
    );
    let mut soft = SoftFingerPipeline::new();
    soft.insert_object(object, &mut w.colliders).unwrap();
    soft.insert_finger(
        finger,
        // Contact direction -x (polar angle pi) at psi = pi/2 in the finger frame.
        SoftFingerBuilder::stiffness_of(Fingertip::PAPER)
            .local_rotation(std::f64::consts::FRAC_PI_2)
            .initial_shear(0.15)
            .build(),
        &mut w.colliders,
    )
    .unwrap();
    for b in [object_body, finger_body] {
        w.bodies[b].recompute_mass_properties_from_colliders(&w.colliders);
    }
    let dt = wide(w.integration_parameters.dt);
    let mut checked = 0;
    for step in 0..200 {
        let before: Vec<_> = [object_body, finger_body]
            .iter()
            .map(|&b| {
                let rb = &w.bodies[b];
                (rb.linvel(), rb.angvel(), rb.center_of_mass())
            })
            .collect();
        soft.begin_step(
            &w.integration_parameters,
            w.gravity,
            &mut w.islands,
            &mut w.bodies,
            &w.colliders,
            &(),
        );
        let load_o = (
            w.bodies[object_body].user_force(),
            w.bodies[object_body].user_torque(),
        );
        let load_f = (
            w.bodies[finger_body].user_force(),
            w.bodies[finger_body].user_torque(),
        );
        w.step_with_events(&soft.hooks(&()), &());
        soft.end_step(&mut w.bodies);
        let Some(c) = soft.report(finger, object).copied() else {
            assert_eq!(load_o.0, Vector::ZERO);
            assert_eq!(load_f.0, Vector::ZERO);
            continue;
        };
        // Exactly opposite forces; the object's is the reported one.
        assert_eq!(load_o.0, c.force, "step {step}");
        assert_eq!(load_f.0, -c.force, "step {step}");
        assert_eq!(load_o.1, c.torque);
        // Torques of the same force at the same point about each COM.
        let arm = |com: Vector| c.point - com;
        let torque_f = wide(arm(before[1].2).perp_dot(-c.force));
        let torque_o = wide(arm(before[0].2).perp_dot(c.force));
        // Lever arms are below 0.1 m; the torques are rounded once in the engine's Real.
        let scale = wide(c.force.length()) * 0.1;
        let tol = 1e2 * wide(Real::EPSILON) * scale;
        assert!((wide(load_f.1) - torque_f).abs() < tol, "step {step}");
        assert!((wide(load_o.1) - torque_o).abs() < tol, "step {step}");
        // Velocity changes: m dv = F dt and I dw = tau dt for both, so the momentum the
        // object gained is the momentum the finger lost.
        let mut momentum = Vector::ZERO;
        for (i, &b) in [object_body, finger_body].iter().enumerate() {
            let rb = &w.bodies[b];
            let (f, t) = if i == 0 { load_o } else { load_f };
            let m = rb.mass();
            let inertia = rb.mass_properties().local_mprops.principal_inertia();
            let dv = rb.linvel() - before[i].0;
            let dw = wide(rb.angvel() - before[i].1);
            // Rounding of v + F dt / m (|v| up to ~0.1 m/s) in the engine's precision.
            let v_tol = 1e2 * wide(Real::EPSILON) * (wide(rb.linvel().length()) + 1e-3);
            assert!(
                wide((dv - f * w.integration_parameters.dt / m).length()) < v_tol,
                "step {step} body {i}: dv {dv:?}"
            );
            let w_tol = 1e2 * wide(Real::EPSILON) * (wide(rb.angvel()).abs() + 1e-3);
            assert!(
                (dw - wide(t) * dt / wide(inertia)).abs() < w_tol,
                "step {step} body {i}: dw {dw}"
            );
            momentum += dv * m;
        }
        let p_tol = 1e2 * wide(Real::EPSILON) * (wide(c.force.length()) * dt + 1e-6);
        assert!(wide(momentum.length()) < p_tol, "step {step}: {momentum:?}");
        checked += 1;
    }
    // The finger bounces off after half a contact oscillation (~20 steps).
    assert!(checked > 15, "{checked}");
}
