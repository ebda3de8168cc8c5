//! A verdict that turns on rounding says so: a grasp built on an exact
//! 16-63-65 right triangle puts Lemma 1's g(1) of (46) exactly on 0, and the
//! computed 1.1e-16 must read "at the boundary, within rounding", not fail.

use softgrasp_model::stability::{g_rounding_bound, lemma1};
use softgrasp_model::{Scene, Verdict};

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
