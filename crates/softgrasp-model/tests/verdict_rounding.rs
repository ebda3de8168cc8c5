//! A verdict that turns on rounding says so: a grasp built on an exact
//! 16-63-65 right triangle puts Lemma 1's g(1) of (46) exactly on 0, and the
//! computed 1.1e-16 must read "at the boundary, within rounding", not fail.
//! So must (51) of Theorem 2 on a grasp whose braced factor has its
//! minimum 0 at θ = 0, where the computed −1.4e-14 used to fail it.

use softgrasp_model::stability::{
    self, g_rounding_bound, lemma1, moment_rounding_bound, theorem2_lhs_rounding_bound,
};
use softgrasp_model::{Scene, Verdict, hard};

/// r = 15, h = 50, delta_r0 = 2: r - delta_r0 + h = 63 and l = 16 give
/// L = 65 exactly, so (r + h)/L = 1 and g(1) = (1 - q)/3 = 0.
fn triangle_grasp(radius: f64) -> Scene {
    Scene::from_json(&format!(
        r#"{{"finger": {{"radius": {radius}, "k_r": 0.377, "k_phi": 0.166}},
  "object": {{"mass": 0.3, "height": 120.0, "width": 100.0}},
  "contacts": [
    {{"l": 16.0, "h": 50.0, "phi0_deg": 90, "delta_r0": 2, "delta_phi0_deg": 5}},
    {{"l": -16.0, "h": 50.0, "phi0_deg": 90, "delta_r0": 2, "delta_phi0_deg": -5}}
  ]}}"#
    ))
    .unwrap()
}

#[test]
fn lemma1_on_an_exact_right_triangle_is_at_the_boundary_within_rounding() {
    let scene = triangle_grasp(15.0);
    let g = scene.grasp();
    let c = &g.contacts()[0];
    assert_eq!(c.big_l(), 65.0);
    let v = lemma1(c, &g.valid_range());
    let e = *v.evidence();
    assert_eq!(e.q, 1.0);
    // The computed g(1) is rounding: (5/6)^2 - (1/6)^2 - 2/3 in f64.
    assert_eq!(
        e.g_upper,
        (5.0f64 / 6.0).powi(2) - (1.0f64 / 6.0).powi(2) - 2.0 / 3.0
    );
    assert!(
        e.g_upper > 0.0,
        "the case only matters where rounding says > 0"
    );
    let bound = v.at_boundary().expect("at the boundary");
    assert!(e.g_upper <= bound);
    // The bound is rounding-sized: a few ulps of the O(1) terms of g.
    assert!(bound < 1e-14, "{bound}");
    assert_eq!(bound, g_rounding_bound(1.0, 1.0), "the bound is g's");
    assert_eq!(v.word(), "at the boundary, within rounding");
    assert!(v.describe().contains("bound"), "{}", v.describe());
}

#[test]
fn lemma1_away_from_the_boundary_still_decides() {
    // A larger fingertip, q = 66/65 > 1: g(1) = (1 - q)/3 = -5e-3, far
    // beyond rounding.
    let scene = triangle_grasp(16.0);
    let g = scene.grasp();
    for c in g.contacts() {
        let v = lemma1(c, &g.valid_range());
        assert!(matches!(v, Verdict::Holds(_)), "{v:?}");
    }
    let ex1 = Scene::preset("ex1").unwrap();
    for c in ex1.grasp().contacts() {
        assert!(lemma1(c, &ex1.grasp().valid_range()).holds());
    }
}

/// A symmetric grasp (example 1's fingertip, h = 50 mm, δ_r(0) = 2 mm, so
/// r_a(0) = 8 mm, φ(0) = 90°) on which (51)'s braced factor
/// B = δ_φ {(2φ − π)(r_a + h) − L sin(β − θ) φ (π − φ)} + φ (π − φ) h
/// has its minimum over the range at θ = 0, and that minimum is 0.
///
/// At φ = π/2, B(0) = (π²/4)(h − l δ_φ(0)), zero for δ_φ(0) = h/l rad. With
/// dφ/dθ = 1 + h/r_a, dδ_φ/dθ = h/r_a (34), dr_a/dθ = L sin(β − θ) and
/// d(L sin(β − θ))/dθ = −(r_a + h), B'(0) = (h/l) b (2 (1 + h/r_a) + w)
/// − (h/r_a) l w with b = r_a + h, w = π²/4, which vanishes for
/// l² = b (2b + w r_a) / w. So l = 56.4868 mm and δ_φ(0) = 50.7161°. The
/// mirror contact has B₂(θ) = B₁(−θ), the range is symmetric, and its middle
/// sample is θ = 0.
fn t2_scene_params(delta_phi0_shift_deg: f64) -> (f64, f64, Scene) {
    let (h, r_a0) = (50.0f64, 8.0f64);
    let (b, w) = (r_a0 + h, std::f64::consts::PI.powi(2) / 4.0);
    let l = (b * (2.0 * b + w * r_a0) / w).sqrt();
    let d = (h / l).to_degrees() + delta_phi0_shift_deg;
    let scene = Scene::from_json(&format!(
        r#"{{"finger": {{"radius": 10, "k_r": 0.377, "k_phi": 0.166}},
  "object": {{"mass": 0.3, "height": 140.0, "width": 100.0}},
  "contacts": [
    {{"l": {l:?}, "h": 50.0, "phi0_deg": 90, "delta_r0": 2, "delta_phi0_deg": {d:?}}},
    {{"l": {:?}, "h": 50.0, "phi0_deg": 90, "delta_r0": 2, "delta_phi0_deg": {:?}}}]}}"#,
        -l, -d
    ))
    .unwrap();
    (l, d, scene)
}

#[test]
fn theorem2_condition_with_its_minimum_on_zero_is_at_the_boundary_within_rounding() {
    let (l, d, scene) = t2_scene_params(0.0);
    let g = scene.grasp();
    let rep = stability::report(g, scene.mass);
    // B(0) from the formula in f64: φ = π/2 makes 2φ − π = 0 exactly.
    let w = std::f64::consts::FRAC_PI_2 * (std::f64::consts::PI - std::f64::consts::FRAC_PI_2);
    let b0 = w * (50.0 - l * d.to_radians());
    for (i, v) in rep.theorem2_condition.iter().enumerate() {
        let e = *v.evidence();
        let c = &g.contacts()[i];
        // The minimum is the sample at θ = 0 itself.
        assert_eq!(e.at_theta, 0.0, "contact {i}");
        assert_eq!(e.min_lhs, e.lhs_at_zero);
        let bound = v.at_boundary().expect("at the boundary");
        assert_eq!(Some(bound), theorem2_lhs_rounding_bound(c, &c.state(0.0)));
        // The model's B(0) and the test's are two roundings of the same
        // exact value (which is −3.9e-15 for these 17-digit inputs, from a
        // 50-digit evaluation of (π²/4)(h − l δ_φ(0))); each lies within
        // the bound of it, so they differ by less than twice the bound.
        assert!(e.min_lhs.abs() <= bound, "{} > {bound}", e.min_lhs);
        assert!(b0.abs() <= bound, "{b0}");
        assert!((e.min_lhs - b0).abs() <= 2.0 * bound);
        // Rounding-sized: a few thousand u against terms of ~100 rad²·mm.
        assert!(bound < 1e-10, "{bound}");
        assert_eq!(v.word(), "at the boundary, within rounding");
    }
    // Lemma 1 holds and M(0) = 0 by symmetry: Theorem 2 is at the boundary.
    assert!(rep.lemma1.iter().all(Verdict::holds));
    assert!(!rep.theorem2_applies);
    assert!(rep.theorem2_at_boundary);
}

#[test]
fn theorem2_condition_clearly_off_zero_still_decides() {
    // δ_φ(0) moved by 1e-6° = 1.75e-8 rad moves B(0) = (π²/4)(h − l δ_φ(0))
    // by ∓(π²/4) l 1.75e-8 = ∓2.4e-6 rad²·mm, a million times the bound;
    // B'(0) moves by ~1e-5, which shifts B at the next sample (θ = 3.6e-5
    // rad) by ~1e-9 against its B''θ²/2 ~ 1e-5: the minimum stays at θ = 0.
    let shift = 1e-6f64;
    let moved = std::f64::consts::PI.powi(2) / 4.0 * shift.to_radians();
    for (sign, holds) in [(-1.0, true), (1.0, false)] {
        let (l, _, scene) = t2_scene_params(sign * shift);
        let rep = stability::report(scene.grasp(), scene.mass);
        for v in &rep.theorem2_condition {
            let e = v.evidence();
            assert_eq!(e.at_theta, 0.0);
            // B(0) is linear in δ_φ(0) at φ = π/2, so only rounding (~1e-14,
            // below 1e-8 of the change) and the shift's own rounding to 17
            // digits of degrees (~1e-8 of it) separate the two: 1e-3
            // relative is far above both and far below the change itself.
            let want = -sign * moved * l;
            assert!(
                (e.min_lhs - want).abs() <= 1e-3 * want.abs(),
                "{} vs {want}",
                e.min_lhs
            );
            assert_eq!(v.holds(), holds, "{v:?}");
            assert_eq!(v.fails(), !holds, "{v:?}");
        }
        assert_eq!(rep.theorem2_applies, holds);
        assert!(!rep.theorem2_at_boundary);
    }
}

#[test]
fn the_papers_examples_are_far_from_every_rounding_bound() {
    for name in ["ex1", "ex2", "ex3"] {
        let s = Scene::preset(name).unwrap();
        let rep = stability::report(s.grasp(), s.mass);
        let all = [
            rep.moment_stability.at_boundary(),
            rep.theorem1.at_boundary(),
            rep.condition10.at_boundary(),
        ];
        assert!(all.iter().all(Option::is_none), "{name}: {all:?}");
        for v in &rep.theorem2_condition {
            assert!(v.at_boundary().is_none(), "{name}");
        }
        for v in rep.friction_cone.iter().flatten() {
            assert!(v.at_boundary().is_none(), "{name}");
        }
        for v in rep.condition12.iter().flatten() {
            assert!(v.at_boundary().is_none(), "{name}");
        }
        // The bounds are rounding-sized: (51)'s below 1e-11 of factors
        // ~1..100 rad²·mm, M's below 1e-9 of moments ~1e3 N·mm.
        for c in s.grasp().contacts() {
            let b = theorem2_lhs_rounding_bound(c, &c.state(0.0)).unwrap();
            assert!(b > 0.0 && b < 1e-11, "{name}: {b}");
        }
        let b = moment_rounding_bound(s.grasp(), 0.01).unwrap();
        assert!(b > 0.0 && b < 1e-9, "{name}: {b}");
    }
}

/// Example 1's geometry (l = ±50, h = 50 mm, r_a(0) = 8 mm, φ(0) = 90°)
/// with the shear that makes the hard-finger p_iᵀ f_i vanish at each
/// contact: on the right face p = (h, l) and f = (−F_r, −F_φ), so
/// pᵀf = −h F_r − l F_φ = 0 for F_φ = −h F_r / l, that is
/// δ_φ(0) = −(h/l) F_r w r_a / ((2/3) k_φ π r³) by (14), w = π²/4. The
/// mirror contact has the same pᵀf, so (10) and (9)'s sum sit on 0.
fn hard_boundary_scene(shift_deg: f64) -> Scene {
    let (h, l, r_a) = (50.0f64, 50.0f64, 8.0f64);
    let pi = std::f64::consts::PI;
    let f_r = 0.377 * pi * 2.0 * 2.0;
    let c = 2.0 / 3.0 * 0.166 * pi * 1000.0;
    let d = (-(h / l) * f_r * (pi * pi / 4.0) * r_a / c).to_degrees() + shift_deg;
    Scene::from_json(&format!(
        r#"{{"finger": {{"radius": 10, "k_r": 0.377, "k_phi": 0.166}},
  "object": {{"mass": 0.3, "height": 120.0, "width": 100.0}},
  "contacts": [
    {{"l": 50.0, "h": 50.0, "phi0_deg": 90, "delta_r0": 2, "delta_phi0_deg": {d:?}}},
    {{"l": -50.0, "h": 50.0, "phi0_deg": 90, "delta_r0": 2, "delta_phi0_deg": {:?}}}]}}"#,
        -d
    ))
    .unwrap()
}

#[test]
fn hard_finger_verdicts_on_soft_forces_that_cancel_are_at_the_boundary_within_rounding() {
    let scene = hard_boundary_scene(0.0);
    let g = scene.grasp();
    let rep = stability::report(g, scene.mass);
    // The bound of each contact: the products' (2 + 8) u and |p| times
    // twice the forces' rounding at θ = 0.
    let hard = g.hard_contacts();
    let errors: Vec<f64> = g
        .contacts()
        .iter()
        .map(|c| {
            let (r, p) = stability::force_rounding(c, &c.state(0.0)).unwrap();
            2.0 * (r + p)
        })
        .collect();
    let one = hard::p_dot_f_rounding_bound_with(&hard[..1], &errors[..1]);
    let e10 = rep.condition10.evidence();
    for v in &e10.p_dot_f {
        // pᵀf = −h F_r − l F_φ of ~240 N·mm each, cancelling to rounding.
        assert!(v.abs() <= one, "{v} beyond {one}");
    }
    assert_eq!(rep.condition10.at_boundary(), Some(one));
    assert_eq!(
        rep.theorem1.at_boundary(),
        Some(hard::p_dot_f_rounding_bound_with(&hard, &errors))
    );
    // Rounding-sized: below 1e-11 of terms of ~240 N·mm.
    assert!(one < 240.0 * 1e-11, "{one}");
    // 1e-6° (1.7e-8 rad) more or less shear moves each pᵀf by
    // l (2/3) k_φ π r³ / (w r_a) 1.7e-8 ≈ 1.5e-5 N·mm, a million times the
    // bound: a larger δ_φ(0) (less negative F_φ at contact 1) makes pᵀf < 0.
    assert!(rep_of(&hard_boundary_scene(1e-6)).condition10.fails());
    assert!(rep_of(&hard_boundary_scene(-1e-6)).condition10.holds());
    assert!(rep_of(&hard_boundary_scene(-1e-6)).theorem1.holds());
}

fn rep_of(scene: &Scene) -> stability::StabilityReport {
    stability::report(scene.grasp(), scene.mass)
}
