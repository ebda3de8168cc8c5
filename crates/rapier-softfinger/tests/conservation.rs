//! Checks the conservation laws the soft contact must keep in Rapier: a swinging sticking grasp
//! keeps its energy; a slipping swinging grasp never gains energy; and
//! every contact with a dynamic finger hands the finger exactly the opposite of the object's
//! force, at the same point (Newton's third law).

mod support;

use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;
use rapier_softfinger::prelude::*;
use rapier_softfinger::rapier::prelude::*;
use std::f64::consts::{FRAC_PI_2, PI};
use support::{TwoFingerBox, real, unit_roundoff, wide};

/// Potential of the shear law along a path where ψ stays fixed \[N·mm\]: U(δ_φ) = ∫ F_φ r_a
/// dδ_φ = C ∫₀^δφ x / w(ψ + x) dx, w(φ) = φ (π − φ), C = (2/3) k_φ π r³, by partial fractions.
/// F_φ r_a = C δ_φ / w does not depend on δ_r, so U is exact while δ_r changes too.
fn shear_potential(tip: &Fingertip, psi: f64, delta_phi: f64) -> f64 {
    let a = psi;
    tip.shear_coefficient()
        * (-(a / PI) * ((a + delta_phi) / a).ln()
            - ((PI - a) / PI) * ((PI - a - delta_phi) / (PI - a)).ln())
}

/// Potential of the radial law (13): ∫₀^δr k_r π x² dx = k_r π δ_r³ / 3 \[N·mm\].
fn radial_potential(tip: &Fingertip, delta_r: f64) -> f64 {
    tip.k_r * PI * delta_r.powi(3) / 3.0
}

const R: Real = 0.010;

/// A box (0.096 kg, rotation locked, free in x and y) under gravity between two fixed fingers
/// pressed 1.5 mm into its sides, thrown at (0.15, 0.4) m/s: it swings sideways at ~270 rad/s
/// (amplitude 0.55 mm, inside the 1.5 mm preload, so both contacts hold) and up and down on the
/// shear at ~200 rad/s. One substep: each step is kick-drift symplectic Euler with the forces
/// of the step-start pose, for which ½ m v_k·v_{k+1} + V(x_k) is exactly conserved when the
/// forces are linear. The contact directions stay ±x in the fingers' frames (the box does not
/// turn), so ψ = π/2 throughout and the elastic energy of each contact is exactly
/// k_r π δ_r³/3 + U_φ(ψ, δ_φ). Returns, for every step, the energy \[J\] and the sum of the
/// two radial forces \[N\]; and the number of slipping reports.
fn swinging_box(mu: Option<f64>, steps: usize) -> (Vec<(f64, f64)>, usize) {
    let TwoFingerBox {
        world: mut w,
        mut soft,
        object: ob,
        ..
    } = TwoFingerBox::paper()
        .gravity(Vector::new(0.0, -9.81))
        .dt(1e-4)
        .solver_iterations(1)
        .object(
            RigidBodyBuilder::dynamic()
                .locked_axes(LockedAxes::ROTATION_LOCKED)
                .linvel(Vector::new(0.15, 0.4))
                .can_sleep(false),
        )
        .finger_body(RigidBodyBuilder::fixed())
        .press(0.0015)
        .finger_options(move |_, b| match mu {
            Some(mu) => b.friction(mu),
            None => b,
        })
        .build();
    w.bodies[ob].recompute_mass_properties_from_colliders(&w.colliders);
    let mass = wide(w.bodies[ob].mass());
    let g = 9.81f64;
    let tip = Fingertip::PAPER;
    let mut energy = Vec::with_capacity(steps);
    let mut slips = 0;
    for k in 0..steps {
        let (v0, y0) = (w.bodies[ob].linvel(), wide(w.bodies[ob].translation().y));
        soft.step_world(&mut w, &(), &());
        let v1 = w.bodies[ob].linvel();
        let kinetic = 0.5 * mass * (wide(v0.x) * wide(v1.x) + wide(v0.y) * wide(v1.y));
        let (mut elastic, mut f_r) = (0.0, 0.0);
        assert_eq!(soft.reports().len(), 2, "step {k}: both contacts hold");
        for c in soft.reports() {
            f_r += c.f_r;
            assert!((c.psi - FRAC_PI_2).abs() < 1e-5, "psi stays: {c:?}");
            elastic +=
                radial_potential(&tip, c.delta_r) + shear_potential(&tip, c.psi, c.delta_phi);
            slips += c.flags.slipping as usize;
        }
        energy.push((kinetic + mass * g * y0 + 1e-3 * elastic, f_r));
    }
    (energy, slips)
}

#[test]
fn the_swinging_box_energy_is_conserved_while_it_sticks() {
    // Validates the energy of `swinging_box`: without slip it stays constant up to the
    // integrator's residual on the non-linear laws, (ω dt)² ≈ 7e-4 times their non-linearity
    // (measured spread 3.2e-6 of E0 in f64, 6.4e-6 in f32).
    let (energy, slips) = swinging_box(None, 4000);
    assert_eq!(slips, 0);
    let e0 = energy[0].0;
    let spread = energy.iter().map(|e| (e.0 - e0).abs()).fold(0.0, f64::max) / e0;
    eprintln!("sticking swing: spread {spread:.3e} of E0 = {e0:.4e} J");
    assert!(spread < 5e-5, "spread {spread:e}");
}

#[test]
fn a_slipping_swinging_box_never_gains_energy() {
    let (energy, slips) = swinging_box(Some(0.5), 4000);
    assert!(slips > 100, "{slips}");
    let e0 = energy[0].0;
    let u = unit_roundoff();
    // Step to step the energy may rise by no more than two things that are not slip:
    // - the sticking residual (< 5e-5 of E0, the test above) oscillates with the swing, so it
    //   changes by at most ~ω dt = 0.027 of itself per step: 1.4e-6 of E0;
    // - the rounding of the positions the contacts are evaluated from (|x| ≤ 0.04 m): r_a is
    //   off by up to 2u · 0.04 m (the body's position, then the transform), which moves each
    //   contact's k_r π δ_r³/3 by F_r times that, independently each step; from one step to
    //   the next, by at most 4 u · 0.04 m · ΣF_r (5e-6 of E0 in f32, 1e-14 in f64).
    // Measured largest rise: 1.1e-6 of E0 in f32, 1.3e-9 in f64. Slip takes 1.5e-3 of E0 per
    // slipping report on average, so the check still tells a gain from a loss.
    let mut rise = 0.0f64;
    for (k, pair) in energy.windows(2).enumerate() {
        let ((e_a, f_a), (e_b, f_b)) = (pair[0], pair[1]);
        rise = rise.max((e_b - e_a) / e0);
        let rounding = 4.0 * u * 0.04 * f_a.max(f_b);
        assert!(e_b <= e_a + 1.4e-6 * e0 + rounding, "step {k}: {pair:?}");
    }
    let lost = 1.0 - energy.last().unwrap().0 / e0;
    eprintln!(
        "slipping swing: largest step-to-step rise {rise:.3e} of E0; {lost:.3} of E0 lost in {slips} slipping reports"
    );
    // And slip took a good part of it (the rest swings on inside the slip limit).
    assert!(lost > 0.2, "lost {lost}");
}

/// A dynamic finger of the third-law check.
#[derive(Clone, Copy, Debug)]
struct DynamicFinger {
    /// Polar angle of its centre about the object \[rad\].
    angle: f64,
    /// Distance beyond the object's bounding circle \[mm\] (negative: overlapping).
    gap: f64,
    /// Velocity \[m/s\] (besides 0.3 m/s towards the object).
    v: (f64, f64),
    /// Fingertip radius \[mm\].
    radius: f64,
    friction: Option<f64>,
    damping: f64,
}

/// A random world for the third-law check: one object, 1-4 dynamic fingers around it (random
/// fingertips, velocities, slip and damping), maybe a fixed finger too, in a walled box small
/// enough (22 cm) to send the fingers back at the object again and again.
#[derive(Clone, Debug)]
struct ThirdLawCase {
    hull: Vec<(f64, f64)>,
    object_v: (f64, f64, f64),
    lock_translation: bool,
    fingers: Vec<DynamicFinger>,
    fixed_finger: Option<f64>,
    gravity: bool,
    substeps: usize,
}

fn third_law_case() -> impl Strategy<Value = ThirdLawCase> {
    (
        prop::collection::vec((-50.0..50.0f64, -50.0..50.0f64), 5..9),
        (-0.5..0.5f64, -0.5..0.5f64, -10.0..10.0f64),
        any::<bool>(),
        prop::collection::vec(
            (
                -PI..PI,
                -25.0..5.0f64,
                (-0.5..0.5f64, -0.5..0.5f64),
                5.0..15.0f64,
                prop::option::of(0.0..1.0f64),
                prop_oneof![Just(0.0), 0.0..3e-3f64],
            )
                .prop_map(|(angle, gap, v, radius, friction, damping)| DynamicFinger {
                    angle,
                    gap,
                    v,
                    radius,
                    friction,
                    damping,
                }),
            1..=4,
        ),
        prop::option::of(-PI..PI),
        any::<bool>(),
        1..=4usize,
    )
        .prop_map(
            |(hull, object_v, lock_translation, fingers, fixed_finger, gravity, substeps)| {
                ThirdLawCase {
                    hull,
                    object_v,
                    lock_translation,
                    fingers,
                    fixed_finger,
                    gravity,
                    substeps,
                }
            },
        )
}

/// Runs a case with `begin_step` / Rapier / `end_step` and checks, between `begin_step` and
/// Rapier's step (where the bodies' user forces are exactly the plugin's loads), that every
/// contact with a dynamic finger loads the finger with exactly −F and the matching torque.
/// Returns the number of dynamic-finger contacts checked.
fn check_third_law(case: &ThirdLawCase, steps: usize) -> usize {
    let mut w = PhysicsWorld::new();
    w.gravity = if case.gravity {
        Vector::new(0.0, -9.81)
    } else {
        Vector::ZERO
    };
    w.integration_parameters.dt = 1e-3;
    w.integration_parameters.num_solver_iterations = case.substeps;
    for (x, y, hx, hy) in [
        (0.16, 0.0, 0.05, 0.2),
        (-0.16, 0.0, 0.05, 0.2),
        (0.0, 0.16, 0.2, 0.05),
        (0.0, -0.16, 0.2, 0.05),
    ] {
        w.insert(
            RigidBodyBuilder::fixed().translation(Vector::new(real(x), real(y))),
            ColliderBuilder::cuboid(real(hx), real(hy)),
        );
    }
    let points: Vec<Vector> = case
        .hull
        .iter()
        .map(|p| Vector::new(real(p.0 * 1e-3), real(p.1 * 1e-3)))
        .collect();
    // parry's hull asserts on coincident points: a cloud without a triangle of 1 mm² is a box.
    let p = &case.hull;
    let spans = p.iter().any(|a| {
        p.iter().any(|b| {
            p.iter()
                .any(|c| ((b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0)).abs() > 2.0)
        })
    });
    let shape = spans
        .then(|| ColliderBuilder::convex_hull(&points))
        .flatten()
        .unwrap_or(ColliderBuilder::cuboid(0.03, 0.02));
    let mut body = RigidBodyBuilder::dynamic().can_sleep(false);
    if case.lock_translation {
        body = body.locked_axes(LockedAxes::TRANSLATION_LOCKED);
    } else {
        body = body.linvel(Vector::new(real(case.object_v.0), real(case.object_v.1)));
    }
    let ob = w.bodies.insert(body.angvel(real(case.object_v.2)));
    let object = w
        .colliders
        .insert_with_parent(shape.density(50.0), ob, &mut w.bodies);
    w.bodies[ob].recompute_mass_properties_from_colliders(&w.colliders);
    // StepStart: the plugin takes lever arms about each body's centre of mass at the step's
    // start, which is what `world_com` reads between the steps. The explicit load is
    // the one pinned here (light fingers can make a step stiff; the implicit load's
    // balance is pinned in implicit_game_step.rs).
    let mut soft = SoftFingerPipeline::new()
        .with_timing(ContactTiming::StepStart)
        .with_stiff_steps(StiffSteps::Split);
    soft.insert_object(object, &mut w.colliders).unwrap();
    let bound = case
        .hull
        .iter()
        .map(|p| p.0.hypot(p.1))
        .fold(30.0f64, f64::max)
        * 1e-3;
    let mut fingers = Vec::new();
    for &DynamicFinger {
        angle,
        gap,
        v: vel,
        radius,
        friction,
        damping,
    } in &case.fingers
    {
        let d = Vector::new(real(angle.cos()), real(angle.sin()));
        let centre = d * real(bound + (radius + gap) * 1e-3);
        let fb = w.bodies.insert(
            RigidBodyBuilder::dynamic()
                .translation(centre)
                .linvel(Vector::new(real(vel.0), real(vel.1)) - d * 0.3)
                .can_sleep(false),
        );
        let fc = w.colliders.insert_with_parent(
            ColliderBuilder::ball(real(radius * 1e-3)).density(500.0),
            fb,
            &mut w.bodies,
        );
        w.bodies[fb].recompute_mass_properties_from_colliders(&w.colliders);
        let mut finger =
            SoftFingerBuilder::stiffness_of(Fingertip::new(radius, 0.377, 0.166).unwrap())
                .pointing(angle + PI)
                .radial_damping(damping);
        if let Some(mu) = friction {
            finger = finger.friction(mu);
        }
        soft.insert_finger(fc, finger.build(), &mut w.colliders)
            .unwrap();
        fingers.push((fb, fc));
    }
    if let Some(angle) = case.fixed_finger {
        let d = Vector::new(real(angle.cos()), real(angle.sin()));
        let fb = w
            .bodies
            .insert(RigidBodyBuilder::fixed().translation(d * real(bound + 0.008)));
        let fc = w
            .colliders
            .insert_with_parent(ColliderBuilder::ball(R), fb, &mut w.bodies);
        let finger = SoftFingerBuilder::stiffness_of(Fingertip::PAPER).pointing(angle + PI);
        soft.insert_finger(fc, finger.build(), &mut w.colliders)
            .unwrap();
    }
    let u = unit_roundoff();
    let mut checked = 0;
    for step in 0..steps {
        soft.begin_step(
            &w.integration_parameters,
            w.gravity,
            &mut w.islands,
            &mut w.bodies,
            &w.colliders,
            &(),
        );
        let load = |h: RigidBodyHandle| (w.bodies[h].user_force(), w.bodies[h].user_torque());
        let (mut sum_f, mut sum_t, mut scale) = ((0.0f64, 0.0f64), 0.0f64, 0.0f64);
        let com_o = w.bodies[ob].center_of_mass();
        for &(fb, fc) in &fingers {
            let (force, torque) = load(fb);
            let Some(c) = soft.report(fc, object).copied() else {
                assert_eq!(
                    (force, torque),
                    (Vector::ZERO, 0.0),
                    "step {step}: no contact, no load"
                );
                continue;
            };
            // The finger's only contact: exactly the opposite of the force on the object.
            // (`==`: equal to the last bit, and +0 = −0 where the plugin's +0 + (−0) leaves +0.)
            assert_eq!(force, -c.force, "step {step}: {c:?}");
            // Its torque: of −F at the same point, about the finger's centre of mass. The plugin
            // forms it in f64 from the unrounded force and rounds once: a few u of |ρ| |F|.
            let com_f = w.bodies[fb].center_of_mass();
            let rho_f = c.point - com_f;
            let want = wide(rho_f.x) * -wide(c.force.y) - wide(rho_f.y) * -wide(c.force.x);
            let lever = wide(rho_f.length()) * wide(c.force.length());
            assert!(
                (wide(torque) - want).abs() <= 8.0 * u * lever + f64::MIN_POSITIVE,
                "step {step}: finger torque {torque} vs {want}: {c:?}"
            );
            // The object's torque in the report: of F at the same point about its COM.
            let rho_o = c.point - com_o;
            let want_o = wide(rho_o.x) * wide(c.force.y) - wide(rho_o.y) * wide(c.force.x);
            let lever_o = wide(rho_o.length()) * wide(c.force.length());
            assert!(
                (wide(c.torque) - want_o).abs() <= 8.0 * u * lever_o + f64::MIN_POSITIVE,
                "step {step}: reported torque {} vs {want_o}: {c:?}",
                c.torque
            );
            checked += 1;
        }
        // The object carries the sum of its contacts' loads (one rounding of an f64 sum).
        for c in soft.reports() {
            sum_f.0 += wide(c.force.x);
            sum_f.1 += wide(c.force.y);
            sum_t += wide(c.torque);
            scale += wide(c.force.length()) * (1.0 + bound);
        }
        let (force, torque) = load(ob);
        let n = soft.reports().len() as f64;
        let tol = (n + 2.0) * 2.0 * u * scale + f64::MIN_POSITIVE;
        assert!(
            (wide(force.x) - sum_f.0).abs() <= tol && (wide(force.y) - sum_f.1).abs() <= tol,
            "step {step}: object force {force:?} vs {sum_f:?}"
        );
        assert!(
            (wide(torque) - sum_t).abs() <= tol,
            "step {step}: object torque {torque} vs {sum_t}"
        );
        if soft.reports().len() == 1 {
            assert_eq!(force, soft.reports()[0].force, "step {step}");
        }
        w.step_with_events(&soft.hooks(&()), &());
        soft.end_step(&mut w.bodies);
    }
    checked
}

#[test]
fn every_contact_with_a_dynamic_finger_obeys_the_third_law() {
    let mut runner = proptest::test_runner::TestRunner::new(ProptestConfig {
        cases: 32,
        max_shrink_iters: 128,
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct(
            "tests/conservation.proptest-regressions",
        ))),
        ..ProptestConfig::default()
    });
    let checked = std::cell::Cell::new(0);
    let result = runner.run(&third_law_case(), |case| {
        checked.set(checked.get() + check_third_law(&case, 500));
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    eprintln!(
        "third law: {} dynamic-finger contacts checked",
        checked.get()
    );
    // (Measured: 1100 to 1300 over the 32 cases.)
    assert!(checked.get() > 500, "{}", checked.get());
}
