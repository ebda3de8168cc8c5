//! A grasp with M(0) != 0 is not at rest at theta = 0: the report finds the
//! theta* in the valid range where M = 0 (checked against the world-geometry
//! evaluator), gives K and the verdicts about it, and says so when there is
//! no such angle.

use softgrasp_model::Scene;
use softgrasp_model::stability::{self, MomentEquilibrium};
use softgrasp_model::world::WorldGrasp;

/// Example 1 with both shears along +t: M(0) = -h (F_phi1 + F_phi2) < 0.
fn uneven(dphi_deg: f64) -> Scene {
    let text = softgrasp_model::PRESETS[0].1;
    let t = text.replacen(
        r#""delta_phi0_deg": -10.0"#,
        &format!(r#""delta_phi0_deg": {dphi_deg}"#),
        1,
    );
    Scene::from_json(&t).unwrap()
}

#[test]
fn a_grasp_out_of_balance_has_its_equilibrium_found_in_the_range() {
    let scene = uneven(10.0);
    let g = scene.grasp();
    let m0 = g.moments_at_zero().m;
    assert!(m0 < -100.0, "M(0) = {m0}");
    let rep = stability::report(g, scene.mass);
    let theta_deg = rep.equilibrium_theta_deg.expect("a root in the range");
    let theta = theta_deg.to_radians();
    assert!(g.valid_range().contains(theta));
    // M(0) < 0 and M falls with theta: the root lies below 0.
    assert!(theta < 0.0);
    // The independent evaluator's torque at theta* is zero on the scale of
    // its terms (~300 N*mm): the world evaluator agrees with the closed form
    // to 1e-9 relative (see world_vs_closed_form), and the root is bisected
    // to adjacent f64s, where |M| ~ K * 1e-19 rad.
    let w = WorldGrasp::from_setups(&scene.contacts)
        .evaluate(theta)
        .unwrap();
    let scale: f64 = w
        .contacts
        .iter()
        .map(|c| c.torque_r.abs() + c.torque_phi.abs())
        .sum();
    assert!(w.torque.abs() <= 1e-9 * scale, "M(theta*) = {}", w.torque);

    let MomentEquilibrium::Found {
        theta_deg: t2,
        stiffness,
        about,
    } = &rep.moment_equilibrium
    else {
        panic!("{:?}", rep.moment_equilibrium)
    };
    assert_eq!(*t2, theta_deg);
    // K about theta* against a central difference of M there (step 1e-6
    // rad: truncation ~1e-12 K, rounding ~1e-16 |M terms| / 1e-6 ~ 1e-7).
    let h = 1e-6;
    let fd = -(g.moment(theta + h).unwrap() - g.moment(theta - h).unwrap()) / (2.0 * h);
    let k = stiffness.unwrap();
    assert!((k - fd).abs() <= 1e-6 * k.abs(), "{k} vs {fd}");
    // The report about theta* has theta* as its reference: M = 0 there, the
    // same K, and its range is the original shifted.
    assert!(about.m_at_zero.abs() <= 1e-9 * scale);
    assert!((about.stiffness.unwrap() - k).abs() <= 1e-9 * k.abs());
    assert!((about.range.hi.theta - (g.valid_range().hi.theta - theta)).abs() < 1e-12);
    assert!(about.moment_stability.holds());
    assert_eq!(about.moment_equilibrium, MomentEquilibrium::AtZero);
    // The period about theta* uses K(theta*).
    let p = g.small_oscillation_period_at(scene.inertia, theta).unwrap();
    let expect = std::f64::consts::TAU * (1e-3 * scene.inertia / k).sqrt();
    assert!((p - expect).abs() <= 1e-12 * expect);
}

#[test]
fn the_rebased_grasp_follows_the_original_moment() {
    let scene = uneven(4.0);
    let g = scene.grasp();
    let t0 = 0.01;
    let r = g.rebased(t0).unwrap();
    for k in -5..=5 {
        let t = 0.003 * f64::from(k);
        let (a, b) = (g.moment(t0 + t).unwrap(), r.moment(t).unwrap());
        // Same closed form from two starting states: rounding of a few ulps
        // of the terms (~1e3 N*mm).
        assert!((a - b).abs() <= 1e-9 * 1e3, "theta {t}: {a} vs {b}");
    }
}

#[test]
fn a_balanced_grasp_has_its_equilibrium_at_zero() {
    let scene = Scene::preset("ex1").unwrap();
    let rep = stability::report(scene.grasp(), scene.mass);
    assert_eq!(rep.equilibrium_theta_deg, Some(0.0));
    assert_eq!(rep.moment_equilibrium, MomentEquilibrium::AtZero);
}

#[test]
fn no_root_in_the_range_is_said() {
    // A shear of 170 deg pushes harder than the grasp's stiffness can answer
    // within its +-2.35 deg range.
    let scene = uneven(170.0);
    let g = scene.grasp();
    let rep = stability::report(g, scene.mass);
    assert_eq!(rep.equilibrium_theta_deg, None);
    let MomentEquilibrium::NoRootInRange {
        m_min_nmm,
        m_max_nmm,
    } = rep.moment_equilibrium
    else {
        panic!("{:?}", rep.moment_equilibrium)
    };
    assert!(m_max_nmm < 0.0 && m_min_nmm <= m_max_nmm);
    assert!(g.equilibrium_angle().is_none());
    // Not a vacuous case: M is defined over the range.
    assert!(g.moment(0.0).unwrap() < 0.0);
}
