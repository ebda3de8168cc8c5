//! Checks how the soft force reaches Rapier: over one step of n substeps the
//! body's velocity changes by exactly (F/m + g) dt and its position by
//! v dt + (F/m + g) dt² (n + 1)/(2n), the same weighting Rapier gives gravity,
//! so the plugin's force is not biased against gravity as an impulse applied
//! before the step would be.

mod support;

use rapier_softfinger::prelude::*;
use rapier_softfinger::rapier::prelude::*;
use rapier_softfinger::{ContactTiming, Substepping};
use support::wide;

#[test]
fn the_soft_force_changes_velocity_by_f_dt_over_m_and_position_like_gravity() {
    for n in [1usize, 2, 4, 8] {
        let mut w = PhysicsWorld::new();
        w.integration_parameters.dt = 1e-3;
        w.integration_parameters.num_solver_iterations = n;
        // A box pressed from the right by one fixed finger, 2 mm deep, rotation locked.
        let body = w
            .bodies
            .insert(RigidBodyBuilder::dynamic().lock_rotations());
        let co = w.colliders.insert_with_parent(
            ColliderBuilder::cuboid(0.05, 0.06).mass(0.3),
            body,
            &mut w.bodies,
        );
        let f = w
            .bodies
            .insert(RigidBodyBuilder::fixed().translation(Vector::new(0.058, 0.0)));
        let d = w
            .colliders
            .insert_with_parent(ColliderBuilder::ball(0.010), f, &mut w.bodies);
        let mut soft = SoftFingerPipeline::new()
            .with_timing(ContactTiming::StepStart)
            .with_substepping(Substepping::OFF);
        soft.insert_object(co, &mut w.colliders).unwrap();
        soft.insert_finger(
            d,
            SoftFingerBuilder::stiffness_of(Fingertip::PAPER)
                .pointing(std::f64::consts::PI)
                .build(),
            &mut w.colliders,
        )
        .unwrap();
        w.bodies[body].recompute_mass_properties_from_colliders(&w.colliders);
        let (dt, g, m) = (1e-3, wide(w.gravity.y), 0.3);
        // Eight steps: the box, pushed at ~16 m/s², moves ~0.5 mm of its 2 mm preload.
        for step in 0..8 {
            let (x0, v0) = (w.bodies[body].translation(), w.bodies[body].linvel());
            soft.step_world(&mut w, &(), &());
            let force = soft.reports()[0].force;
            let (x1, v1) = (w.bodies[body].translation(), w.bodies[body].linvel());
            let a = (wide(force.x) / m, wide(force.y) / m + g);
            let c = (n as f64 + 1.0) / (2.0 * n as f64);
            // The n substep additions and the final subtraction each round at the
            // velocity's magnitude: 4 (n + 2) ε (|v0| + |v1|) bounds them, ε the
            // machine epsilon of the build (f32: 1.2e-7, f64: 2.2e-16).
            let eps = f64::from(f32::EPSILON).min(wide(Real::EPSILON));
            for (k, (dv, want_dv, v)) in [
                (wide(v1.x - v0.x), a.0 * dt, wide(v0.x.abs() + v1.x.abs())),
                (wide(v1.y - v0.y), a.1 * dt, wide(v0.y.abs() + v1.y.abs())),
            ]
            .into_iter()
            .enumerate()
            {
                let tol = 4.0 * (n as f64 + 2.0) * eps * (v + want_dv.abs());
                assert!(
                    (dv - want_dv).abs() <= tol,
                    "n {n} step {step} axis {k}: dv {dv} vs {want_dv}"
                );
            }
            let want_dx = wide(v0.x) * dt + a.0 * dt * dt * c;
            let dx = wide(x1.x - x0.x);
            assert!(
                (dx - want_dx).abs() <= 1e-3 * (a.0 * dt * dt).abs() + 1e-9,
                "n {n} step {step}: dx {dx} vs {want_dx}"
            );
        }
    }
}

#[test]
fn an_impulse_before_the_step_would_be_biased_against_gravity() {
    // What the plugin does not do, measured: hold a body against gravity with
    // F = −m g, (a) as a force as the plugin hands its forces, (b) as the
    // impulse F dt before each step. (a) keeps it exactly still; (b) lifts it
    // by g dt² (n − 1)/(2n) each step with n = 4 substeps, because the impulse
    // acts in every substep while gravity enters one n-th per substep.
    let run = |as_impulse: bool| {
        let mut w = PhysicsWorld::new();
        w.integration_parameters.dt = 1e-3;
        w.integration_parameters.num_solver_iterations = 4;
        let b = w
            .bodies
            .insert(RigidBodyBuilder::dynamic().additional_mass(0.3));
        w.bodies[b].recompute_mass_properties_from_colliders(&w.colliders);
        let up = Vector::new(0.0, 0.3 * 9.81);
        for _ in 0..100 {
            if as_impulse {
                w.bodies[b].apply_impulse(up * 1e-3, true);
            } else {
                w.bodies[b].add_force(up, true);
            }
            w.step();
            if !as_impulse {
                w.bodies[b].reset_forces(true);
            }
        }
        wide(w.bodies[b].translation().y)
    };
    let (force, impulse) = (run(false), run(true));
    let creep = 100.0 * 9.81 * 1e-6 * 3.0 / 8.0;
    assert!(force.abs() < 1e-9, "force-held body moved {force} m");
    assert!(
        (impulse - creep).abs() < 1e-3 * creep,
        "impulse-held body rose {impulse} m, expected {creep}"
    );
}
