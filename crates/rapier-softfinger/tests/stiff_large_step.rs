//! Checks that a soft grasp stays bounded and keeps holding its object for
//! 60 s at Rapier's default step (dt = 1/60 s, 4 substeps), with energy that
//! does not grow, thanks to step splitting; and that without splitting the
//! same grasp flies apart.

mod support;

use rapier_softfinger::Substepping;
use rapier_softfinger::prelude::*;
use rapier_softfinger::rapier::prelude::*;
use support::wide;

/// The paper's example-1 box (0.3 kg, 100 × 120 mm) between two fixed soft
/// fingers 2 mm into its sides, under gravity, the object free.
fn grasp(substepping: Substepping) -> (PhysicsWorld, SoftFingerPipeline, RigidBodyHandle) {
    let mut world = PhysicsWorld::new();
    assert_eq!(world.integration_parameters.num_solver_iterations, 4);
    let object = world.bodies.insert(RigidBodyBuilder::dynamic());
    let co = world.colliders.insert_with_parent(
        ColliderBuilder::cuboid(0.05, 0.06).mass(0.3),
        object,
        &mut world.bodies,
    );
    let mut soft = SoftFingerPipeline::new()
        .with_substepping(substepping)
        .with_stiff_steps(StiffSteps::Split);
    soft.insert_object(co, &mut world.colliders).unwrap();
    for (x, towards) in [(0.058, std::f64::consts::PI), (-0.058, 0.0)] {
        let b = world
            .bodies
            .insert(RigidBodyBuilder::fixed().translation(Vector::new(x, 0.03)));
        let d =
            world
                .colliders
                .insert_with_parent(ColliderBuilder::ball(0.010), b, &mut world.bodies);
        let finger = SoftFingerBuilder::stiffness_of(Fingertip::PAPER)
            .pointing(towards)
            .build();
        soft.insert_finger(d, finger, &mut world.colliders).unwrap();
    }
    (world, soft, object)
}

#[test]
fn a_grasp_at_sixty_hertz_holds_for_a_minute_with_bounded_energy() {
    let (mut world, mut soft, object) = grasp(Substepping::default());
    assert!((wide(world.integration_parameters.dt) - 1.0 / 60.0).abs() < 1e-7);
    // Released from rest, the box sags onto the shear of the two contacts and
    // swings about the sagged pose. Shear stiffness per finger at φ = 90°,
    // δ_r = 2 mm: k_y = (2/3) k_φ π r³ / (φ (π − φ) r_a²) = 347.7 / (2.467 · 64)
    // = 2.20 N/mm; two fingers: 4.40 N/mm, so the sag is m g / k = 2.94 / 4.40
    // = 0.67 mm and the swing spans [−1.34, 0] mm at ω = √(4400/0.3) = 121 rad/s,
    // peak speed 0.081 m/s.
    let (sag, k_y) = (0.3 * 9.81 / 4.40, 4.40e3);
    let omega = (k_y / 0.3f64).sqrt();
    let mut window_peaks = Vec::new();
    let (mut peak, mut lowest, mut highest) = (0.0f64, f64::MAX, f64::MIN);
    for step in 1..=3600 {
        soft.step_world(&mut world, &(), &());
        let b = &world.bodies[object];
        let (y, v, w) = (
            wide(b.translation().y),
            wide(b.linvel().length()),
            wide(b.angvel()),
        );
        assert!(
            y.is_finite() && v.is_finite() && w.is_finite(),
            "step {step}"
        );
        assert_eq!(soft.reports().len(), 2, "both contacts hold at step {step}");
        (lowest, highest, peak) = (lowest.min(y), highest.max(y), peak.max(v));
        if step % 600 == 0 {
            window_peaks.push(peak);
            peak = 0.0;
        }
    }
    // Held: the box never leaves the swing of ±sag about −sag, with 10 %
    // for the split step's dispersion (ω h ≤ 0.5 per split step).
    assert!(
        lowest > -2.0 * sag * 1e-3 * 1.1 && highest < 0.1 * sag * 1e-3,
        "y in [{lowest}, {highest}] m"
    );
    // Energy does not grow: every 10 s window's peak speed stays within 1 % of
    // the first's, which is the swing's ω · sag (to 10 %).
    let first = window_peaks[0];
    assert!(
        (first - omega * sag * 1e-3).abs() < 0.1 * first,
        "peak speed {first} m/s"
    );
    for (i, p) in window_peaks.iter().enumerate() {
        assert!(
            *p <= first * 1.01,
            "window {i}: peak speed {p} m/s against {first}"
        );
    }
    // The step was split (the contacts' ω dt is well above 1 at 60 Hz).
    assert!(soft.substeps_for(1.0 / 60.0) > 4);
}

#[test]
fn without_splitting_the_same_grasp_flies_apart_at_sixty_hertz() {
    // The explicit contact at ω dt ≈ 2–4 is unstable: within one second the box
    // has left the fingers (no contact) or gained speed far beyond the swing's.
    let (mut world, mut soft, object) = grasp(Substepping::OFF);
    let mut flew = false;
    for _ in 0..60 {
        soft.step_world(&mut world, &(), &());
        let b = &world.bodies[object];
        if soft.reports().is_empty() || wide(b.linvel().length()) > 1.0 {
            flew = true;
            break;
        }
    }
    assert!(flew);
}
