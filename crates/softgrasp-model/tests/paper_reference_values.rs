//! Checks the model against the reference values of the paper's section IV
//! (as tabulated in the reading notes): moments, forces, β, L, valid ranges,
//! the stiffness −dM/dθ(0) and the small-oscillation period of example 1.

use softgrasp_model::world::WorldGrasp;
use softgrasp_model::{Bound, Regime, Scene, hard};
use std::f64::consts::PI;

/// One row of the reference table: scene, θ \[deg\], M, M_r, M_φ, M_h \[N·mm\],
/// F_r1, F_φ1 \[N\].
struct Row {
    preset: &'static str,
    theta_deg: f64,
    m: f64,
    m_r: f64,
    m_phi: f64,
    m_h: f64,
    f_r1: f64,
    f_phi1: f64,
}

const TABLE: [Row; 6] = [
    Row {
        preset: "ex1",
        theta_deg: -1.0,
        m: 590.239,
        m_r: 426.670,
        m_phi: 163.569,
        m_h: -13.633,
        f_r1: 9.8336,
        f_phi1: 1.1759,
    },
    Row {
        preset: "ex1",
        theta_deg: 0.5,
        m: -291.873,
        m_r: -211.966,
        m_phi: -79.908,
        m_h: 6.817,
        f_r1: 2.9041,
        f_phi1: 3.8090,
    },
    Row {
        preset: "ex1",
        theta_deg: 2.0,
        m: -1235.606,
        m_r: -875.240,
        m_phi: -360.366,
        m_h: 27.262,
        f_r1: 0.0999,
        f_phi1: 5.5211,
    },
    Row {
        preset: "ex2",
        theta_deg: 1.0,
        m: -659.099,
        m_r: -426.670,
        m_phi: -232.429,
        m_h: 2.903,
        f_r1: 9.8336,
        f_phi1: 5.7834,
    },
    Row {
        preset: "ex3",
        theta_deg: 0.5,
        m: -530.199,
        m_r: -531.011,
        m_phi: 0.812,
        m_h: 5.462,
        f_r1: 2.0095,
        f_phi1: 3.2640,
    },
    Row {
        preset: "ex3",
        theta_deg: -1.0,
        m: 1062.786,
        m_r: 1064.043,
        m_phi: -1.257,
        m_h: -10.924,
        f_r1: 13.6829,
        f_phi1: 3.3164,
    },
];

/// The table prints moments to 3 decimals and forces to 4: a correct model
/// rounds to the printed value, i.e. lies within half a unit of the last
/// printed digit. For the moments (|M| ≥ 100 N·mm in most rows) that is
/// ≲ 1e-6 relative; below, the model is also held to the independent world
/// evaluator, which agrees far tighter (1e-9 relative).
const HALF_UNIT_MOMENT: f64 = 0.5e-3;
const HALF_UNIT_FORCE: f64 = 0.5e-4;

fn assert_rounds_to(what: &str, got: f64, printed: f64, half_unit: f64) {
    assert!(
        (got - printed).abs() <= half_unit,
        "{what}: model {got} does not round to the printed {printed} (±{half_unit})"
    );
}

#[test]
fn moments_and_forces_round_to_the_reference_table() {
    for row in &TABLE {
        let scene = Scene::preset(row.preset).unwrap();
        let grasp = scene.grasp();
        let theta = row.theta_deg.to_radians();
        let at = format!("{} at {} deg", row.preset, row.theta_deg);
        assert!(grasp.valid_range().contains(theta), "{at} outside range");

        let m = grasp.moments(theta).unwrap();
        let state = grasp.state(theta);
        let c1 = &state.contacts[0];
        let m_h = hard::moment(&grasp.hard_contacts(), theta);

        assert_rounds_to(&format!("{at}: M"), m.m, row.m, HALF_UNIT_MOMENT);
        assert_rounds_to(&format!("{at}: M_r"), m.m_r, row.m_r, HALF_UNIT_MOMENT);
        assert_rounds_to(
            &format!("{at}: M_phi"),
            m.m_phi,
            row.m_phi,
            HALF_UNIT_MOMENT,
        );
        assert_rounds_to(&format!("{at}: M_h"), m_h, row.m_h, HALF_UNIT_MOMENT);
        assert_rounds_to(&format!("{at}: F_r1"), c1.f_r, row.f_r1, HALF_UNIT_FORCE);
        assert_rounds_to(
            &format!("{at}: F_phi1"),
            c1.f_phi.unwrap(),
            row.f_phi1,
            HALF_UNIT_FORCE,
        );
        // Grasp::state and Grasp::moments are two paths to the same sums.
        assert_eq!(state.moments.unwrap(), m, "{at}");
    }
}

#[test]
fn reference_rows_agree_with_the_world_evaluator_far_below_the_printed_digits() {
    for row in &TABLE {
        let scene = Scene::preset(row.preset).unwrap();
        let theta = row.theta_deg.to_radians();
        let m = scene.grasp().moments(theta).unwrap();
        let world = WorldGrasp::from_setups(&scene.contacts)
            .evaluate(theta)
            .unwrap();
        // The world evaluator integrates the rolling law by Romberg to ~1e-14
        // and builds the torque as cross products; 1e-9 relative is 1000×
        // tighter than the table's half unit and well above both roundings.
        for (what, a, b) in [
            ("M", world.torque, m.m),
            ("M_r", world.torque_r, m.m_r),
            ("M_phi", world.torque_phi, m.m_phi),
        ] {
            assert!(
                (a - b).abs() <= 1e-9 * b.abs().max(1.0),
                "{} {} deg {what}: world {a} vs closed form {b}",
                row.preset,
                row.theta_deg
            );
        }
    }
}

#[test]
fn radial_force_and_hard_moment_follow_from_13_29_and_8_by_hand() {
    for row in &TABLE {
        let scene = Scene::preset(row.preset).unwrap();
        let grasp = scene.grasp();
        let theta = row.theta_deg.to_radians();
        let s1 = &scene.contacts[0];
        let (r, h, l) = (s1.fingertip.radius, s1.h, s1.l);
        // (17)-(18) written as atan and a division by cos β, not atan2/hypot.
        let d0 = r - s1.delta_r0 + h;
        let beta = (l / d0).atan();
        let big_l = d0 / beta.cos();
        // (29) and (13).
        let delta_r = r + h - big_l * (beta - theta).cos();
        let f_r1 = s1.fingertip.k_r * PI * delta_r * delta_r;
        let model = grasp.state(theta).contacts[0].f_r;
        // Same formula, different rounding order: a few ulps of 10 N.
        assert!(
            (model - f_r1).abs() <= 1e-12 * f_r1.max(1.0),
            "{model} vs {f_r1}"
        );

        // (8): M_h = −(Σ p_iᵀ f_i) sin θ, with p = h n + l t and
        // f = −F_r n − F_φ t, so pᵀf = −(h F_r(0) + l F_φ(0)).
        let sum_p_dot_f: f64 = grasp
            .contacts()
            .iter()
            .map(|c| {
                let s0 = c.state(0.0);
                -(c.setup().h * s0.f_r + c.setup().l * s0.f_phi.unwrap())
            })
            .sum();
        let m_h_by_8 = -sum_p_dot_f * theta.sin();
        let m_h_by_6 = hard::moment(&grasp.hard_contacts(), theta);
        // (6) = (8) needs the moment balance (3), which M(0) = 0 supplies; the
        // difference is the rounding of M(0) ≈ 1e-13 N·mm and of the sums.
        assert!(
            (m_h_by_6 - m_h_by_8).abs() <= 1e-10 * sum_p_dot_f.abs(),
            "{} {}: {m_h_by_6} vs {m_h_by_8}",
            row.preset,
            row.theta_deg
        );
    }
}

#[test]
fn hard_finger_sum_p_dot_f_is_negative_in_example_1_and_2() {
    // Crate docs, departures from the paper: Σ pᵀf = −781 N·mm (ex1) and −166 N·mm (ex2): (9) fails in both,
    // so M_h(θ) θ > 0 — destabilising, whatever the text says of example 1.
    for (preset, printed) in [("ex1", -781.0), ("ex2", -166.0)] {
        let grasp = Scene::preset(preset).unwrap().grasp().clone();
        let s = hard::sum_p_dot_f(&grasp.hard_contacts());
        // Printed to the unit: within half a unit.
        assert!((s - printed).abs() <= 0.5, "{preset}: {s}");
        assert!(!hard::theorem1(&grasp.hard_contacts()).holds());
    }
}

#[test]
fn beta_and_big_l_match_the_printed_values_to_their_rounding() {
    for (preset, beta_deg) in [("ex1", [41.0, -41.0]), ("ex2", [-41.0, 41.0])] {
        let grasp = Scene::preset(preset).unwrap().grasp().clone();
        for (c, want) in grasp.contacts().iter().zip(beta_deg) {
            // Printed to whole degrees: within half a degree.
            assert!((c.beta().to_degrees() - want).abs() < 0.5, "{preset}");
            // Exact (18): √(58² + 50²) = 76.577 mm; the paper prints 76.5,
            // truncated, so allow 0.1 mm.
            let exact = (58.0f64 * 58.0 + 50.0 * 50.0).sqrt();
            assert!((c.big_l() - exact).abs() < 1e-12);
            assert!((c.big_l() - 76.5).abs() < 0.1);
        }
    }
    let ex3 = Scene::preset("ex3").unwrap().grasp().clone();
    for (c, want) in ex3.contacts().iter().zip([77.0, -77.0]) {
        assert!((c.beta().to_degrees() - want).abs() < 0.5);
        // (18) gives √(80² + 18²) = 82.0 mm; the paper prints 81.2, which (18)
        // does not give. 0.05 mm is the rounding of the one printed decimal.
        let exact = (80.0f64 * 80.0 + 18.0 * 18.0).sqrt();
        assert!((c.big_l() - exact).abs() < 1e-12);
        assert!((c.big_l() - 82.0).abs() < 0.05);
    }
}

#[test]
fn valid_ranges_end_where_one_finger_loses_contact() {
    for (preset, about_deg) in [("ex1", 2.35), ("ex2", 2.35), ("ex3", 1.44)] {
        let scene = Scene::preset(preset).unwrap();
        let grasp = scene.grasp();
        let range = grasp.valid_range();
        // "About" to the printed two decimals.
        assert!(
            (range.hi.theta.to_degrees() - about_deg).abs() < 0.01,
            "{preset}"
        );
        assert!(
            (range.lo.theta.to_degrees() + about_deg).abs() < 0.01,
            "{preset}"
        );

        // Independently: the contact with β > 0 loses touch where δ_r = 0,
        // i.e. cos(β − θ) = (r + h)/L, so θ_hi = β − acos((r + h)/L); the
        // mirror contact gives θ_lo = −θ_hi.
        let (up, down) = if grasp.contacts()[0].beta() > 0.0 {
            (0, 1)
        } else {
            (1, 0)
        };
        let s = &scene.contacts[up];
        let (r, h) = (s.fingertip.radius, s.h);
        let d0 = r - s.delta_r0 + h;
        let beta = (s.l / d0).atan();
        let big_l = d0 / beta.cos();
        let theta_hi = beta - ((r + h) / big_l).acos();
        // Different roundings of the same closed form: ~1e-16 rad each, and
        // acos near 1 − q amplifies by 1/sin ≈ 1.6 at most here.
        assert!((range.hi.theta - theta_hi).abs() < 1e-14, "{preset}");
        assert!((range.lo.theta + theta_hi).abs() < 1e-14, "{preset}");
        assert_eq!(range.hi.bound, Bound::ContactLoss);
        assert_eq!(range.lo.bound, Bound::ContactLoss);
        assert_eq!(range.hi.contact, up);
        assert_eq!(range.lo.contact, down);

        // Just inside: both touch; just beyond: the binding finger separated.
        // 1e-9 rad moves δ_r by ~L sin(u) · 1e-9 ≈ 5e-8 mm, far above rounding.
        let eps = 1e-9;
        let inside = grasp.state(range.hi.theta - eps);
        assert!(inside.contacts.iter().all(|c| c.regime == Regime::Touching));
        let beyond = grasp.state(range.hi.theta + eps);
        assert_eq!(beyond.contacts[up].regime, Regime::Separated);
        assert!(!beyond.valid);
        let beyond = grasp.state(range.lo.theta - eps);
        assert_eq!(beyond.contacts[down].regime, Regime::Separated);
    }
}

/// Central difference of M at 0 with step `step` \[rad\].
fn fd_moment_slope(scene: &Scene, step: f64) -> f64 {
    let g = scene.grasp();
    (g.moment(step).unwrap() - g.moment(-step).unwrap()) / (2.0 * step)
}

#[test]
fn stiffness_is_minus_the_central_difference_of_m_at_zero() {
    for preset in ["ex1", "ex2", "ex3"] {
        let scene = Scene::preset(preset).unwrap();
        let k = scene.grasp().stiffness().unwrap();
        // Step 1e-5 rad. Truncation h²|M'''|/6: M varies over the range
        // θ_r ≈ 0.025–0.04 rad, so |M'''| ≲ |M'| / θ_r² and the relative error
        // is ≲ h² / (6 θ_r²) ≈ 3e-8. Rounding: the terms of M are ~250 N·mm,
        // so ~1e-13 N·mm / 1e-5 rad = 1e-8 N·mm/rad, 1e-12 relative. 1e-6 is
        // a comfortable bound on both.
        let fd = fd_moment_slope(&scene, 1e-5);
        assert!(
            (k + fd).abs() <= 1e-6 * k.abs(),
            "{preset}: K = {k}, -FD = {}",
            -fd
        );
        assert!(k > 0.0, "{preset}: the grasp restores");
    }
}

#[test]
fn example_1_oscillates_with_a_period_of_about_26_9_ms() {
    let scene = Scene::preset("ex1").unwrap();
    // I = m (w² + H²)/12 = 0.3 (100² + 120²)/12 = 610 kg·mm² (uniform density).
    let (m, w, height): (f64, f64, f64) = (0.3, 100.0, 120.0);
    let inertia = m * (w * w + height * height) / 12.0;
    assert!((inertia - 610.0).abs() < 1e-12);
    assert!((scene.inertia - inertia).abs() < 1e-9);

    // ω = √(K / I) in SI: K [N·mm/rad] · 1e-3 = N·m/rad, I [kg·mm²] · 1e-6.
    let k = scene.grasp().stiffness().unwrap();
    let k_si = k * 1e-3;
    let i_si = inertia * 1e-6;
    let period = 2.0 * PI / (k_si / i_si).sqrt();
    let model = scene.grasp().small_oscillation_period(inertia).unwrap();
    assert!((model - period).abs() <= 1e-12 * period);
    // The crate docs' reference values give 26.9 ms: to that 0.1 ms.
    assert!((period - 26.9e-3).abs() < 0.05e-3, "period {period} s");
    // The model's K is 33.32 N·m/rad; a quoted "M'(0) = −33.8" would give
    // 26.7 ms, not 26.9 (crate docs, reference values): the period is the consistent one.
    assert!((k_si - 33.324).abs() < 1e-3, "K = {k_si} N·m/rad");
}
