//! Pins the stiff step at game rates ([`StiffSteps::Implicit`], the
//! default): at 60 Hz a held box costs one Rapier step per frame, comes to
//! rest where the fine explicit step rests it, falls asleep and wakes, and
//! loses the energy a kick gives it instead of gaining any; at small steps
//! nothing changes.

mod support;

use rapier_softfinger::prelude::*;
use rapier_softfinger::rapier::prelude::*;
use support::{TwoFingerBox, real, unit_roundoff, v, wide};

const SIXTY_HZ: f64 = 1.0 / 60.0;

/// The paper's example-1 box (100 × 120 mm, 0.3 kg) under gravity between
/// two kinematic paper fingertips 2 mm into its sides, 30 mm above its
/// centre, at step `dt` \[s\].
fn example_one(dt: f64, stiff: StiffSteps) -> TwoFingerBox {
    example_one_on(dt, stiff, RigidBodyBuilder::kinematic_position_based())
}

/// [`example_one`] with both fingertips on bodies built from `finger_body`.
fn example_one_on(dt: f64, stiff: StiffSteps, finger_body: RigidBodyBuilder) -> TwoFingerBox {
    let mut g = TwoFingerBox::paper()
        .half_extents(0.05, 0.06)
        .density(25.0)
        .press(0.002)
        .finger_y(0.03)
        .gravity(v(0.0, -9.81))
        .dt(real(dt))
        .finger_body(finger_body)
        .build();
    g.soft = g.soft.clone().with_stiff_steps(stiff);
    g
}

/// Translation \[m\] and angle \[rad\] of a body.
fn pose(g: &TwoFingerBox, h: RigidBodyHandle) -> (f64, f64, f64) {
    let b = &g.world.bodies[h];
    (
        wide(b.translation().x),
        wide(b.translation().y),
        wide(b.rotation().angle()),
    )
}

/// Gives the box a kick: Δv \[m/s\] and Δω \[rad/s\].
fn kick(g: &mut TwoFingerBox, dv: (f64, f64), dw: f64) {
    let b = &mut g.world.bodies[g.object];
    b.set_linvel(b.linvel() + v(dv.0, dv.1), true);
    b.set_angvel(b.angvel() + real(dw), true);
}

/// The box's kinetic energy and that of gravity \[J\].
fn body_energy(g: &TwoFingerBox) -> f64 {
    let b = &g.world.bodies[g.object];
    let m = wide(b.mass());
    let inertia = wide(b.mass_properties().local_mprops.principal_inertia());
    let (vel, w) = (b.linvel(), wide(b.angvel()));
    let kinetic = 0.5 * m * wide(vel.length_squared()) + 0.5 * inertia * w * w;
    let com = b.center_of_mass();
    let (gx, gy) = (wide(g.world.gravity.x), wide(g.world.gravity.y));
    kinetic - m * (gx * wide(com.x) + gy * wide(com.y))
}

/// The elastic energy in the contacts of the last step's reports \[J\]:
/// ∫F_r dδ_r = k_r π δ_r³ / 3 of (13), and ½ F_φ r_a δ_φ for the shear,
/// which (14) makes linear in δ_φ at fixed φ and r_a.
fn contact_energy(g: &TwoFingerBox) -> f64 {
    let tip = Fingertip::PAPER;
    g.soft
        .reports()
        .iter()
        .map(|c| {
            let radial = tip.k_r * std::f64::consts::PI * c.delta_r.powi(3) / 3.0;
            // N·mm to J.
            (radial + 0.5 * c.f_phi * c.r_a * c.delta_phi) * 1e-3
        })
        .sum()
}

#[test]
fn a_held_box_at_sixty_hertz_rests_where_the_fine_step_rests_it_and_falls_asleep() {
    let mut game = example_one(SIXTY_HZ, StiffSteps::Implicit);
    // The step is stiff: ω dt well above the explicit bound.
    game.step();
    let omega_dt = game.soft.omega_max() * SIXTY_HZ;
    assert!(omega_dt > 4.0, "ω dt = {omega_dt}");
    let mut asleep_at = None;
    for frame in 2..=600 {
        game.step();
        assert_eq!(game.soft.reports().len(), 2, "frame {frame}: held");
        if asleep_at.is_none() && game.world.bodies[game.object].is_sleeping() {
            asleep_at = Some(frame);
        }
    }
    let asleep_at = asleep_at.expect("the held box falls asleep");
    assert!(game.world.bodies[game.object].is_sleeping());
    // Within two seconds (measured: under one).
    assert!(asleep_at <= 120, "asleep at frame {asleep_at}");
    // The fine explicit step, with body damping so that it comes to rest
    // (damping changes no equilibrium): 1e-4 s, 5 s.
    let mut fine = example_one(1e-4, StiffSteps::Implicit);
    let b = &mut fine.world.bodies[fine.object];
    b.set_linear_damping(30.0);
    b.set_angular_damping(30.0);
    for _ in 0..50_000 {
        fine.step();
        assert!(
            fine.soft.omega_max() * 1e-4 < 0.5,
            "the fine run is explicit"
        );
    }
    let (a, b) = (pose(&game, game.object), pose(&fine, fine.object));
    // The targets: 0.05 mm and 0.01°. The box sags by 0.67 mm.
    let (dx_mm, dy_mm) = ((a.0 - b.0) * 1e3, (a.1 - b.1) * 1e3);
    let dtheta_deg = (a.2 - b.2).to_degrees();
    assert!(
        dx_mm.hypot(dy_mm) < 0.05 && dtheta_deg.abs() < 0.01,
        "60 Hz rest {a:?} against fine {b:?}"
    );
    assert!(b.1 < -0.6e-3, "the box sagged: {b:?}");
}

#[test]
fn kicks_and_turns_of_gravity_lose_energy_and_a_moving_grip_carries_the_box() {
    // One minute at 60 Hz: kicks, gravity turned by 30°, the grip moved up
    // and down and stopped; every frame finite and held. The contacts are
    // evaluated at the step's start (StepStart), so that a frame's reports
    // and the bodies before it describe one configuration: E of a frame is
    // the box's energy before its step plus its reports' contact energy.
    let mut g = example_one(SIXTY_HZ, StiffSteps::Implicit);
    g.soft = g.soft.clone().with_timing(ContactTiming::StepStart);
    let kicks = [
        (300, (0.3, 0.5), -3.0),
        (1500, (-0.2, 0.1), 5.0),
        (2900, (0.0, -0.4), 0.0),
    ];
    let turn = 900;
    let grip = 2000..=2300;
    let grip_x = [0.05 + 0.010 - 0.002, -(0.05 + 0.010 - 0.002)];
    // The measure is exact for the kinetic and gravity energy and for the
    // radial contact; its shear term is the linear one at fixed φ and r_a.
    // Frames where it rises do so by < 3e-6 of it (measured), the rounding of
    // f32 poses; 1e-4 leaves a margin of 30. An undamped step fails it: the
    // split step's swing after the same kick moves the measure by percents.
    let mut last: Option<f64> = None;
    let (mut rises, mut worst) = (0, 0.0f64);
    for frame in 1..=3600 {
        let mut disturbed = frame == 1;
        for &(at, dv, dw) in &kicks {
            if frame == at {
                kick(&mut g, dv, dw);
                disturbed = true;
            }
        }
        if frame == turn {
            let a = 30f64.to_radians();
            g.world.gravity = v(9.81 * a.sin(), -9.81 * a.cos());
            disturbed = true;
        }
        if grip.contains(&frame) {
            let t = (frame - grip.start()) as f64 * SIXTY_HZ;
            let lift = 0.01 * (std::f64::consts::TAU * t).sin();
            for (i, &x) in grip_x.iter().enumerate() {
                let (b, _) = g.fingers[i];
                g.world.bodies[b].set_next_kinematic_translation(v(x, 0.03 + lift));
            }
            disturbed = true;
        }
        // The grip's last move reaches the contacts in the frame after it.
        disturbed |= frame == grip.end() + 1;
        let before = body_energy(&g);
        g.step();
        let e = before + contact_energy(&g);
        if let (Some(l), false) = (last, disturbed) {
            assert!(
                e <= l + 1e-4 * l.abs(),
                "frame {frame}: energy {e} J after {l} J"
            );
            rises += (e > l) as usize;
            worst = worst.max((e - l) / l.abs());
        }
        last = Some(e);
        let b = &g.world.bodies[g.object];
        let (p, vel) = (b.translation(), b.linvel());
        assert!(
            [p.x, p.y, vel.x, vel.y, b.angvel()]
                .iter()
                .all(|x| x.is_finite()),
            "frame {frame}"
        );
        assert!(!g.soft.reports().is_empty(), "frame {frame}: held");
        assert!(
            wide(p.length()) < 0.03,
            "frame {frame}: the box stays in the grip, at {p:?}"
        );
    }
    // The box is at rest again, asleep, in the grip.
    let b = &g.world.bodies[g.object];
    assert!(b.is_sleeping(), "asleep at the end");
    assert_eq!(g.soft.reports().len(), 2);
    eprintln!("frames whose energy measure rose: {rises}, by at most {worst:e} of it");
}

#[test]
fn a_stiff_frame_steps_every_other_body_once_as_a_world_without_soft_fingers_does() {
    // A ball falling far away and a box sliding on a floor step exactly as in
    // the same world without the grasp: one Rapier step per frame.
    let add_others = |world: &mut PhysicsWorld| {
        let ball = world.bodies.insert(
            RigidBodyBuilder::dynamic()
                .translation(v(10.0, 5.0))
                .linvel(v(0.3, 0.0)),
        );
        world
            .colliders
            .insert_with_parent(ColliderBuilder::ball(0.1), ball, &mut world.bodies);
        let floor = world
            .bodies
            .insert(RigidBodyBuilder::fixed().translation(v(-10.0, -1.0)));
        world.colliders.insert_with_parent(
            ColliderBuilder::cuboid(5.0, 0.1),
            floor,
            &mut world.bodies,
        );
        let slider = world.bodies.insert(
            RigidBodyBuilder::dynamic()
                .translation(v(-10.0, -0.8))
                .linvel(v(1.0, 0.0)),
        );
        world.colliders.insert_with_parent(
            ColliderBuilder::cuboid(0.1, 0.1),
            slider,
            &mut world.bodies,
        );
        [ball, slider]
    };
    let mut soft = example_one(SIXTY_HZ, StiffSteps::Implicit);
    let ours = add_others(&mut soft.world);
    let mut plain = PhysicsWorld::new();
    plain.gravity = soft.world.gravity;
    plain.integration_parameters = soft.world.integration_parameters;
    let theirs = add_others(&mut plain);
    for frame in 0..120 {
        soft.step();
        plain.step();
        for (a, b) in ours.iter().zip(&theirs) {
            let (p, q) = (&soft.world.bodies[*a], &plain.bodies[*b]);
            assert_eq!(
                (p.position(), p.linvel(), p.angvel()),
                (q.position(), q.linvel(), q.angvel()),
                "frame {frame}"
            );
        }
    }
    assert!(soft.soft.omega_max() * SIXTY_HZ > 0.5 || soft.world.bodies[soft.object].is_sleeping());
}

#[test]
fn below_the_stiffness_bound_the_default_is_the_explicit_step_bit_for_bit() {
    // At dt = 1 ms the paper's grasp has ω dt ≈ 0.35 < 0.5: the default and
    // the split (which does not split there) step the same bits.
    let mut a = example_one(1e-3, StiffSteps::Implicit);
    let mut b = example_one(1e-3, StiffSteps::Split);
    for step in 0..2000 {
        if step == 500 {
            kick(&mut a, (0.1, 0.2), 1.0);
            kick(&mut b, (0.1, 0.2), 1.0);
        }
        a.step();
        b.step();
        assert!(a.soft.omega_max() * 1e-3 < 0.5, "step {step}: explicit");
        let (p, q) = (&a.world.bodies[a.object], &b.world.bodies[b.object]);
        assert_eq!(
            (p.position(), p.linvel(), p.angvel()),
            (q.position(), q.linvel(), q.angvel()),
            "step {step}"
        );
        assert_eq!(a.soft.reports(), b.soft.reports(), "step {step}");
    }
}

#[test]
fn the_implicit_load_of_an_island_with_dynamic_fingers_changes_no_momentum() {
    // Dynamic fingers (50 g, no gravity) squeezing the kicked box: every
    // stiff step's change of the three bodies' velocities, made before
    // Rapier's step, sums to no momentum, as the contact forces are internal
    // to the island.
    let mut g = TwoFingerBox::paper()
        .half_extents(0.05, 0.06)
        .density(25.0)
        .press(0.002)
        .finger_body(RigidBodyBuilder::dynamic().additional_mass(0.05))
        .dt(real(SIXTY_HZ))
        .build();
    for (h, _) in g.fingers {
        g.world.bodies[h].recompute_mass_properties_from_colliders(&g.world.colliders);
    }
    kick(&mut g, (0.05, 0.1), 2.0);
    let bodies = [g.object, g.fingers[0].0, g.fingers[1].0];
    let momentum = |w: &PhysicsWorld| {
        bodies
            .iter()
            .fold((0.0, 0.0, 0.0f64), |(px, py, scale), h| {
                let b = &w.bodies[*h];
                let m = wide(b.mass());
                let v = b.linvel();
                (
                    px + m * wide(v.x),
                    py + m * wide(v.y),
                    scale + m * wide(v.length()),
                )
            })
    };
    let mut checked = 0;
    for frame in 0..60 {
        let w = &mut g.world;
        let before = momentum(w);
        g.soft.begin_step(
            &w.integration_parameters,
            w.gravity,
            &mut w.islands,
            &mut w.bodies,
            &w.colliders,
            &(),
        );
        let after = momentum(w);
        let stiff = g.soft.omega_max() * SIXTY_HZ > 0.5;
        if stiff && g.soft.reports().len() == 2 {
            // Each body's new velocity is rounded once to `Real`: u Σ m |v|.
            // The f64 elimination of the 9 × 9 system adds its own rounding,
            // a few u₆₄ of the momenta times its pivot growth (measured: 1.2e-15
            // of them in the f64 build); 64 u₆₄ bounds it.
            let bound = (unit_roundoff() + 32.0 * f64::EPSILON) * (before.2 + after.2);
            assert!(
                (after.0 - before.0).abs() <= bound && (after.1 - before.1).abs() <= bound,
                "frame {frame}: momentum {after:?} from {before:?}"
            );
            // The step changed the velocities (the test means something).
            assert!((after.2 - before.2).abs() > 1e3 * bound, "frame {frame}");
            checked += 1;
        }
        let hooks = SoftFingerHooks::new(&g.soft, &());
        w.step_with_events(&hooks, &());
        g.soft.end_step(&mut w.bodies);
    }
    assert!(checked >= 2, "stiff steps with both contacts: {checked}");
}

#[test]
fn a_sleeping_held_box_wakes_when_a_finger_moves_or_a_body_hits_it() {
    let mut g = example_one(SIXTY_HZ, StiffSteps::Implicit);
    let rest_asleep = |g: &mut TwoFingerBox| {
        for _ in 0..180 {
            g.step();
        }
        let b = &g.world.bodies[g.object];
        assert!(
            b.is_sleeping(),
            "asleep: v {:?} w {}",
            b.linvel(),
            b.angvel()
        );
        pose(g, g.object)
    };
    let first = rest_asleep(&mut g);
    // A finger moves 1 mm up: the box wakes and follows it.
    let (right, _) = g.fingers[0];
    let to = g.world.bodies[right].translation() + v(0.0, 0.001);
    g.world.bodies[right].set_next_kinematic_translation(to);
    g.step();
    assert!(
        !g.world.bodies[g.object].is_sleeping(),
        "woken by the finger"
    );
    let moved = rest_asleep(&mut g);
    assert!(
        moved.1 > first.1 + 0.2e-3,
        "followed the finger up: {first:?} to {moved:?}"
    );
    // A 63 g ball dropped on it at 0.5 m/s: woken again, and at rest again,
    // still held (a blow that moves the box by more than its contacts can
    // roll, a few mm in a frame, drives them past the fingertips' base).
    let ball = g.world.bodies.insert(
        RigidBodyBuilder::dynamic()
            .translation(v(0.0, 0.075))
            .linvel(v(0.0, -0.5)),
    );
    g.world.colliders.insert_with_parent(
        ColliderBuilder::ball(0.01).density(200.0),
        ball,
        &mut g.world.bodies,
    );
    let mut woke = false;
    for _ in 0..60 {
        g.step();
        woke |= !g.world.bodies[g.object].is_sleeping();
    }
    assert!(woke, "woken by the ball");
    rest_asleep(&mut g);
    assert_eq!(g.soft.reports().len(), 2, "held");
}

#[test]
fn a_world_whose_finger_is_on_a_joint_splits_its_stiff_steps() {
    // Dynamic jaws on prismatic joints of a fixed palm, pressed by force-
    // capped motors: the implicit load would solve each jaw as a free body,
    // which its joint then holds back, so the default splits such a world's
    // stiff steps: the same bits as StiffSteps::Split.
    let build = |stiff: StiffSteps| {
        let jaw = RigidBodyBuilder::dynamic().additional_mass(0.05);
        let mut g = example_one_on(SIXTY_HZ, stiff, jaw);
        let palm = g.world.bodies.insert(RigidBodyBuilder::fixed());
        for (i, side) in [(0usize, 1.0f64), (1, -1.0)] {
            let (jaw, _) = g.fingers[i];
            let anchor = g.world.bodies[jaw].translation();
            let joint = PrismaticJointBuilder::new(Vector::X)
                .local_anchor1(anchor)
                .motor_model(MotorModel::ForceBased)
                .motor_velocity(real(-side * 0.15), real(200.0))
                .motor_max_force(real(5.0));
            g.world.impulse_joints.insert(palm, jaw, joint, true);
        }
        g
    };
    let (mut a, mut b) = (build(StiffSteps::Implicit), build(StiffSteps::Split));
    let mut stiff = 0;
    for frame in 0..120 {
        a.step();
        b.step();
        stiff += (a.soft.substeps_for(SIXTY_HZ) > 1) as usize;
        let (p, q) = (&a.world.bodies[a.object], &b.world.bodies[b.object]);
        assert_eq!(
            (p.position(), p.linvel(), p.angvel()),
            (q.position(), q.linvel(), q.angvel()),
            "frame {frame}"
        );
        assert_eq!(a.soft.reports(), b.soft.reports(), "frame {frame}");
    }
    assert!(stiff > 100, "the steps were stiff: {stiff}");
    // And the box is held up by the jaws, not dropped.
    let y = wide(a.world.bodies[a.object].translation().y);
    assert!(y > -0.005, "held at y = {y} m");
}
