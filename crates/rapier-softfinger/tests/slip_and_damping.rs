//! Checks the two extensions beyond the paper: the Coulomb slip limit |F_phi| <= mu F_r (and
//! that without it the contact sticks; with it a released grasp only loses energy), and radial
//! damping (amplitude decays, F_r never pulls).

mod support;

use rapier_softfinger::prelude::*;
use rapier_softfinger::rapier::prelude::*;
use std::f64::consts::{FRAC_PI_2, PI};
use support::{TwoFingerBox, real, wide};

const R: Real = 0.010;
const HX: Real = 0.03;
const HY: Real = 0.04;

/// A kinematic finger above the top face of an object that never moves (dynamic, every axis
/// locked), pressed 1 mm in, sliding along +x without turning, 0.02 mm per step for 12 mm
/// (600 steps). Returns every report.
fn slide(finger: SoftFinger) -> Vec<ContactReport> {
    let mut w = PhysicsWorld::new();
    w.gravity = Vector::ZERO;
    w.integration_parameters.dt = 1e-3;
    let ob = w
        .bodies
        .insert(RigidBodyBuilder::dynamic().locked_axes(LockedAxes::all()));
    let object =
        w.colliders
            .insert_with_parent(ColliderBuilder::cuboid(HX * 2.0, HY), ob, &mut w.bodies);
    let y = HY + R - 0.001;
    let fb = w
        .bodies
        .insert(RigidBodyBuilder::kinematic_position_based().translation(Vector::new(-0.006, y)));
    let fc = w
        .colliders
        .insert_with_parent(ColliderBuilder::ball(R), fb, &mut w.bodies);
    let mut soft = SoftFingerPipeline::new();
    soft.insert_object(object, &mut w.colliders).unwrap();
    soft.insert_finger(fc, finger, &mut w.colliders).unwrap();
    let mut out = Vec::new();
    for k in 0..600 {
        let x = -0.006 + 2e-5 * k as f64;
        w.bodies[fb].set_next_kinematic_translation(Vector::new(real(x), y));
        soft.step_world(&mut w, &(), &());
        out.push(*soft.report(fc, object).expect("stays in contact"));
    }
    out
}

/// Contact direction -y (polar angle -pi/2) at psi = pi/2 in the finger frame.
fn facing_down() -> SoftFingerBuilder {
    SoftFingerBuilder::stiffness_of(Fingertip::PAPER).local_rotation(-PI)
}

#[test]
fn friction_caps_the_shear_force_and_flags_slip() {
    for mu in [0.05, 0.3, 1.0] {
        let reports = slide(facing_down().friction(mu).build());
        let mut slipping = 0;
        for c in &reports {
            let limit = mu * c.f_r;
            if c.flags.slipping {
                // The force is set to the limit itself.
                assert_eq!(c.f_phi.abs(), limit, "{c:?}");
                slipping += 1;
            } else {
                // One rounding of mu * F_r.
                assert!(c.f_phi.abs() <= limit * (1.0 + 2.0 * f64::EPSILON), "{c:?}");
            }
            assert!(c.f_phi >= 0.0, "shear follows the finger's motion (+x)");
        }
        // 1 mm deep: F_r = 1.18 N. Sticking, F_phi grows ~1.8 N per mm slid, so it takes
        // mu * 1.18 / 1.8 mm (0.03 to 0.65 mm, 2 to 33 steps) to reach the limit; the rest
        // of the 12 mm slides.
        assert!(slipping > 500, "mu {mu}: {slipping} slipping steps");
        // Slip keeps the shear bounded where sticking would have taken it to the base.
        let last = reports.last().unwrap();
        assert!(last.delta_phi < 0.5 && !last.flags.at_base, "{last:?}");
    }
}

#[test]
fn without_friction_the_contact_sticks() {
    let reports = slide(facing_down().build());
    assert!(reports.iter().all(|c| !c.flags.slipping));
    // delta_phi grows by the distance slid over r_a = 9 mm; after 10 mm it is 1.1 rad and the
    // shear force is many times F_r: any mu would have let it slip.
    let c = reports[500];
    let slid = 2e-5 * 499.0 / 0.009;
    assert!((c.delta_phi - slid).abs() < 1e-3, "{c:?}");
    assert!(c.f_phi > 5.0 * c.f_r, "{c:?}");
}

/// Contact potential of the shear law along a path where psi stays fixed:
/// U(dphi) = integral of F_phi r_a d(delta_phi) = C * integral_0^dphi x / (w(psi + x)) dx,
/// w(phi) = phi (pi - phi), C = (2/3) k_phi pi r^3 [N mm]. Partial fractions give the closed
/// form below.
fn shear_potential(tip: &Fingertip, psi: f64, delta_phi: f64) -> f64 {
    let a = psi;
    tip.shear_coefficient()
        * (-(a / PI) * ((a + delta_phi) / a).ln()
            - ((PI - a) / PI) * ((PI - a - delta_phi) / (PI - a)).ln())
}

/// A box free to move along y only, between two fixed fingers pressed 1.5 mm into its sides,
/// released at 0.5 m/s along +y with both shears pushing it along -y (as in the paper's
/// examples): ~12 mJ of kinetic energy against ~0.4 mJ per contact at the slip limit of
/// mu = 0.5, so a slipping grasp slides, stops and slides back several times. One substep,
/// so each step is kick-drift symplectic Euler, and the plugin evaluates at the step start.
/// Returns the energy [N mm] at every step and the number of slipping reports.
fn released_box(mu: Option<f64>, steps: usize) -> (Vec<f64>, usize) {
    let TwoFingerBox {
        world: mut w,
        mut soft,
        object: ob,
        ..
    } = TwoFingerBox::paper()
        .dt(1e-4)
        .solver_iterations(1)
        .object(
            RigidBodyBuilder::dynamic()
                .locked_axes(LockedAxes::ROTATION_LOCKED | LockedAxes::TRANSLATION_LOCKED_X)
                .linvel(Vector::new(0.0, 0.5)),
        )
        .finger_body(RigidBodyBuilder::fixed())
        .press(0.0015)
        .finger_options(move |side, b| {
            let b = b.initial_shear(0.3 * side);
            match mu {
                Some(mu) => b.friction(mu),
                None => b,
            }
        })
        .build();
    w.bodies[ob].recompute_mass_properties_from_colliders(&w.colliders);
    let mass = wide(w.bodies[ob].mass());
    let tip = Fingertip::PAPER;
    let mut energy = Vec::with_capacity(steps);
    let mut slips = 0;
    for _ in 0..steps {
        let v_before = wide(w.bodies[ob].linvel().y);
        soft.step_world(&mut w, &(), &());
        let v_after = wide(w.bodies[ob].linvel().y);
        // The reports are of the step's start, where the velocity was v_before. The product
        // of the velocities before and after the kick is what makes kick-drift exactly
        // energy-conserving for a linear spring; the law here is mildly non-linear.
        let mut e = 0.5 * mass * v_before * v_after * 1e3;
        for c in soft.reports() {
            assert!((c.psi - FRAC_PI_2).abs() < 1e-5, "psi stays: {c:?}");
            e += shear_potential(&tip, c.psi, c.delta_phi);
            slips += c.flags.slipping as usize;
        }
        assert_eq!(soft.reports().len(), 2);
        energy.push(e);
    }
    (energy, slips)
}

#[test]
fn sticking_release_keeps_its_energy() {
    // Validates the energy of `released_box`: without slip nothing dissipates, and the
    // energy is constant up to the integrator's residual on a non-linear law (omega dt =
    // 0.02; measured spread 1e-5 in f32, 6e-6 in f64).
    let (energy, slips) = released_box(None, 3000);
    assert_eq!(slips, 0);
    let e0 = energy[0];
    for (k, e) in energy.iter().enumerate() {
        assert!((e - e0).abs() < 1e-4 * e0, "step {k}: {e} vs {e0}");
    }
}

#[test]
fn slipping_release_never_gains_energy() {
    let (energy, slips) = released_box(Some(0.5), 3000);
    assert!(slips > 10, "{slips}");
    let e0 = energy[0];
    // Step to step: never up by more than the sticking residual can move in one step. That
    // residual (<= 1e-5 of E, see `sticking_release_keeps_its_energy`) oscillates with the
    // motion, so it changes by at most ~omega dt = 0.02 of itself per step: 2e-7. (Measured
    // largest step-to-step increase: 5e-8 in f32, 5e-10 in f64.)
    for (k, pair) in energy.windows(2).enumerate() {
        assert!(pair[1] <= pair[0] + 1e-6 * e0, "step {k}: {pair:?}");
    }
    // And slip took most of it away (what is left is an oscillation inside the slip limit).
    assert!(
        *energy.last().unwrap() < 0.2 * e0,
        "{} of {e0}",
        energy.last().unwrap()
    );
}

/// A box free along x only between two fixed fingers pressed 1 mm into its sides, thrown
/// sideways at 0.3 m/s. Returns the x positions and reports of every step.
fn thrown_box(damping: f64) -> (Vec<f64>, Vec<ContactReport>) {
    let TwoFingerBox {
        world: mut w,
        mut soft,
        object: ob,
        ..
    } = TwoFingerBox::paper()
        .dt(1e-4)
        .object(
            RigidBodyBuilder::dynamic()
                .locked_axes(LockedAxes::ROTATION_LOCKED | LockedAxes::TRANSLATION_LOCKED_Y)
                .linvel(Vector::new(0.3, 0.0)),
        )
        .finger_body(RigidBodyBuilder::fixed())
        .finger_options(move |_, b| b.radial_damping(damping))
        .build();
    let mut xs = Vec::new();
    let mut reports = Vec::new();
    for _ in 0..3000 {
        soft.step_world(&mut w, &(), &());
        xs.push(wide(w.bodies[ob].translation().x));
        reports.extend_from_slice(soft.reports());
    }
    (xs, reports)
}

fn peak(xs: &[f64]) -> f64 {
    xs.iter().fold(0.0, |m: f64, x| m.max(x.abs()))
}

#[test]
fn radial_damping_reduces_the_amplitude_and_never_pulls() {
    // 0.3 m/s against ~4.7 N/mm of two fingers and 0.096 kg: amplitude ~1.4 mm, so the far
    // finger loses contact every swing; period ~25 ms, 0.3 s is ~12 swings.
    let (free, free_reports) = thrown_box(0.0);
    // c = 2e-3 N s/mm per finger: damping ratio ~0.1 while both touch.
    let (damped, damped_reports) = thrown_box(2e-3);
    let (first, last) = (0..500, 2500..3000);
    // Undamped, the amplitude stays (a few per cent of integrator drift at most).
    assert!(peak(&free[last.clone()]) > 0.95 * peak(&free[first.clone()]));
    // Damped, it decays by e^(-zeta omega t): far below half over 0.25 s.
    assert!(
        peak(&damped[last.clone()]) < 0.3 * peak(&damped[first.clone()]),
        "{} vs {}",
        peak(&damped[last]),
        peak(&damped[first])
    );
    // Damping adds c * d(delta_r)/dt: more while pressing in, less while coming out, never
    // below zero. Coming out fast with little delta_r left, the clamp at zero takes over.
    let mut clamped = 0;
    for c in &damped_reports {
        assert!(c.f_r >= 0.0 && c.f_r.is_finite(), "{c:?}");
        clamped += (c.f_r == 0.0 && c.delta_r > 0.0) as usize;
    }
    assert!(clamped > 0, "the clamp was exercised");
    for c in &free_reports {
        assert_eq!(c.f_r, Fingertip::PAPER.radial_force(c.delta_r));
    }
}
