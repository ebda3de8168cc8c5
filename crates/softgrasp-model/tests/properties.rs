//! Checks properties that hold for every valid scene, on random
//! mirror-symmetric two-finger grasps (M(0) = 0, M odd, and odd within the
//! rounding bounds of M and of (51), valid range, Lemma 1,
//! Theorem 2 ⇒ (5), finiteness) and on random asymmetric scenes (no panics,
//! no NaN or infinity anywhere in a state).

use proptest::prelude::*;
use softgrasp_model::{Grasp, Regime, Scene, stability};

/// Parameters of one contact in scene-file units (mm, deg, N/mm²).
#[derive(Clone, Copy, Debug)]
struct Contact {
    l: f64,
    h: f64,
    phi0_deg: f64,
    delta_r0_frac: f64,
    delta_phi0_deg: f64,
}

/// A fingertip and a height margin, shared by the scene.
#[derive(Clone, Copy, Debug)]
struct Common {
    radius: f64,
    k_r: f64,
    k_phi: f64,
    /// height = 2 max |l| + margin, so every |l| < height / 2.
    margin: f64,
}

fn common() -> impl Strategy<Value = Common> {
    (5.0..20.0, 0.05..1.0, 0.05..1.0, 1.0..50.0).prop_map(|(radius, k_r, k_phi, margin)| Common {
        radius,
        k_r,
        k_phi,
        margin,
    })
}

fn contact() -> impl Strategy<Value = Contact> {
    (-100.0..100.0, 5.0..80.0, 10.0..170.0, 0.2..0.8, -30.0..30.0).prop_map(
        |(l, h, phi0_deg, delta_r0_frac, delta_phi0_deg)| Contact {
            l,
            h,
            phi0_deg,
            delta_r0_frac,
            delta_phi0_deg,
        },
    )
}

fn contact_json(c: &Contact, radius: f64, extra: &str) -> String {
    format!(
        r#"{{"l": {:?}, "h": {:?}, "phi0_deg": {:?}, "delta_r0": {:?}, "delta_phi0_deg": {:?}{extra}}}"#,
        c.l,
        c.h,
        c.phi0_deg,
        c.delta_r0_frac * radius,
        c.delta_phi0_deg
    )
}

fn scene_json(common: &Common, contacts: &[String], max_abs_l: f64) -> String {
    format!(
        r#"{{"finger": {{"radius": {:?}, "k_r": {:?}, "k_phi": {:?}}},
            "object": {{"mass": 0.3, "height": {:?}}},
            "contacts": [{}]}}"#,
        common.radius,
        common.k_r,
        common.k_phi,
        2.0 * max_abs_l + common.margin,
        contacts.join(", ")
    )
}

/// The mirror image of contact 1 on the left face: l₂ = −l₁ (the same
/// height, since t₂ = −y), φ₂ = 180° − φ₁, δφ₂ = −δφ₁.
fn mirror_scene(common: &Common, c: &Contact) -> Scene {
    let mirrored = Contact {
        l: -c.l,
        phi0_deg: 180.0 - c.phi0_deg,
        delta_phi0_deg: -c.delta_phi0_deg,
        ..*c
    };
    let json = scene_json(
        common,
        &[
            contact_json(c, common.radius, ""),
            contact_json(&mirrored, common.radius, ""),
        ],
        c.l.abs(),
    );
    Scene::from_json(&json).unwrap_or_else(|e| panic!("{e}\n{json}"))
}

/// The size of the terms summed into M at θ: Σ |L sin(β−θ) F_r| + |h F_φ|,
/// plus the sensitivity of h F_φ to an absolute rounding error of δφ and of φ
/// (both angles carry a few ulps of π): h (2/3) k_φ π r³ / (φ(π−φ) r_a) per
/// radian of δφ, which gives a scale even when δφ ≈ 0, and h |F_φ| / min(φ, π−φ)
/// per radian of φ, which grows near the fingertip base.
fn moment_scale(grasp: &Grasp, theta: f64) -> f64 {
    let state = grasp.state(theta);
    grasp
        .contacts()
        .iter()
        .zip(&state.contacts)
        .map(|(c, s)| {
            let h = c.setup().h;
            let phi = s.phi.unwrap();
            let per_rad = c.setup().fingertip.shear_coefficient()
                / (phi * (std::f64::consts::PI - phi) * s.r_a);
            let f_phi = s.f_phi.unwrap().abs();
            let near_base = phi.min(std::f64::consts::PI - phi);
            s.moment_r().abs() + h * f_phi + h * per_rad + h * f_phi / near_base
        })
        .sum()
}

/// Relative tolerance on moment sums. The mirror contact is computed through
/// different roundings (φ₂(0) = (180 − φ₁)° converted, 1/g₀ instead of g₀ in
/// (36)), each a few ulps of the terms: 1e-12 of the scale leaves a margin of
/// ~1000 (measured worst: ~1e-15).
const SUM_REL: f64 = 1e-12;

/// θ a fraction `u` ∈ \[0, 1\] of the way across the valid range.
fn across(grasp: &Grasp, u: f64) -> f64 {
    let r = grasp.valid_range();
    r.lo.theta + r.width() * u
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn mirror_grasps_are_balanced_at_zero(common in common(), c in contact()) {
        let scene = mirror_scene(&common, &c);
        let m0 = scene.grasp().moments_at_zero();
        let scale = moment_scale(scene.grasp(), 0.0);
        prop_assert!(m0.m.abs() <= SUM_REL * scale, "M(0) = {} (scale {scale})", m0.m);
        prop_assert_eq!(scene.grasp().moment(0.0).unwrap(), m0.m);
    }

    #[test]
    fn mirror_grasps_have_an_odd_moment(
        common in common(),
        c in contact(),
        u in 0.0..0.999f64,
    ) {
        let scene = mirror_scene(&common, &c);
        let grasp = scene.grasp();
        let r = grasp.valid_range();
        // The range is symmetric up to rounding; stay inside both halves.
        let theta = u * r.hi.theta.min(-r.lo.theta);
        prop_assert!(r.contains(theta) && r.contains(-theta));
        let (plus, minus) = (grasp.moment(theta).unwrap(), grasp.moment(-theta).unwrap());
        let scale = moment_scale(grasp, theta);
        prop_assert!(
            (plus + minus).abs() <= SUM_REL * scale,
            "M({theta}) = {plus}, M(−θ) = {minus} (scale {scale})"
        );
        // The range itself is mirror-symmetric: the two ends are solved
        // separately (bisection to the last bit where φ or δφ cut), so to a
        // few ulps of θ.
        prop_assert!((r.hi.theta + r.lo.theta).abs() <= 1e-12 * r.width());
    }

    #[test]
    fn mirror_grasps_are_odd_within_the_rounding_bounds(
        common in common(),
        c in contact(),
        u in 0.0..0.999f64,
    ) {
        // With φ₁(0) ≥ 90°, 180° − φ₁(0) is exact (Sterbenz), so the mirror
        // contact's inputs are the exact mirror of contact 1's: in exact
        // arithmetic M(−θ) = −M(θ) and (51)'s factor of contact 2 at θ is
        // contact 1's at −θ. The computed values differ by rounding only,
        // which the bounds of each must cover.
        let c = Contact { phi0_deg: c.phi0_deg.max(180.0 - c.phi0_deg), ..c };
        let scene = mirror_scene(&common, &c);
        let grasp = scene.grasp();
        let r = grasp.valid_range();
        let theta = u * r.hi.theta.min(-r.lo.theta);
        prop_assume!(r.contains(theta) && r.contains(-theta));
        let (plus, minus) = (grasp.moment(theta).unwrap(), grasp.moment(-theta).unwrap());
        let bound = stability::moment_rounding_bound(grasp, theta).unwrap()
            + stability::moment_rounding_bound(grasp, -theta).unwrap();
        prop_assert!((plus + minus).abs() <= bound, "M({theta}) = {plus}, M(−θ) = {minus}, bound {bound}");
        let m0 = grasp.moment(0.0).unwrap();
        prop_assert!(m0.abs() <= stability::moment_rounding_bound(grasp, 0.0).unwrap());
        let (k1, k2) = (&grasp.contacts()[0], &grasp.contacts()[1]);
        let (s1, s2) = (k1.state(-theta), k2.state(theta));
        let (b1, b2) = (k1.theorem2_lhs(&s1).unwrap(), k2.theorem2_lhs(&s2).unwrap());
        let bound = stability::theorem2_lhs_rounding_bound(k1, &s1).unwrap()
            + stability::theorem2_lhs_rounding_bound(k2, &s2).unwrap();
        prop_assert!((b1 - b2).abs() <= bound, "(51): {b1} vs {b2}, bound {bound}");
    }

    #[test]
    fn the_valid_range_contains_zero_and_every_contact_touches_inside_it(
        common in common(),
        c in contact(),
        u in 0.0..=1.0f64,
    ) {
        let scene = mirror_scene(&common, &c);
        let grasp = scene.grasp();
        let r = grasp.valid_range();
        prop_assert!(r.contains(0.0));
        // A random point, and points a hair inside each end (1e-9 of the
        // width: far above the ulp-level at which the ends were solved).
        let hair = 1e-9 * r.width();
        for theta in [across(grasp, u), r.lo.theta + hair, r.hi.theta - hair] {
            if !r.contains(theta) {
                continue; // u = 0 or 1 is an end itself, outside the open range
            }
            let state = grasp.state(theta);
            prop_assert!(state.valid);
            for (i, s) in state.contacts.iter().enumerate() {
                prop_assert_eq!(s.regime, Regime::Touching, "contact {} at θ = {}", i, theta);
            }
        }
    }

    #[test]
    fn the_radial_moment_never_increases_inside_the_range(
        common in common(),
        c in contact(),
        u in 0.001..0.999f64,
    ) {
        // Lemma 1, (41): dM_r/dθ ≤ 0 on (40).
        let scene = mirror_scene(&common, &c);
        let grasp = scene.grasp();
        let theta = across(grasp, u);
        let d: f64 = grasp.contacts().iter().map(|k| k.dmoment_r_dtheta(theta)).sum();
        prop_assert!(d <= 0.0, "dM_r/dθ = {d} at θ = {theta}");
    }

    #[test]
    fn states_and_moments_are_finite_inside_the_range(
        common in common(),
        c in contact(),
        u in 0.001..0.999f64,
    ) {
        let scene = mirror_scene(&common, &c);
        let grasp = scene.grasp();
        let theta = across(grasp, u);
        let state = grasp.state(theta);
        for s in &state.contacts {
            for v in [s.r_a, s.delta_r, s.lever, s.f_r, s.phi.unwrap(), s.delta_phi.unwrap(), s.f_phi.unwrap()] {
                prop_assert!(v.is_finite(), "{s:?}");
            }
        }
        let m = state.moments.unwrap();
        prop_assert!(m.m.is_finite() && m.m_r.is_finite() && m.m_phi.is_finite());
        prop_assert!(grasp.moment_derivative(theta).unwrap().is_finite());
    }
}

proptest! {
    // stability::report samples the range 2001 times per condition: fewer cases.
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn theorem2_implies_moment_stability(common in common(), c in contact()) {
        let scene = mirror_scene(&common, &c);
        let report = stability::report(scene.grasp(), scene.mass);
        if report.theorem2_applies {
            prop_assert!(
                report.moment_stability.holds(),
                "Theorem 2 applies but (5) fails: {:?}",
                report.moment_stability
            );
        }
        // Lemma 1 holds for every geometry on (40).
        prop_assert!(report.lemma1.iter().all(|v| v.holds()), "{:?}", report.lemma1);
    }

    #[test]
    fn asymmetric_scenes_never_panic_and_never_produce_nan(
        common in common(),
        c1 in contact(),
        c2 in contact(),
        top in proptest::option::of((-0.9..0.9f64, 10.0..170.0f64, 0.2..0.8f64, -30.0..30.0f64)),
        thetas in proptest::collection::vec(-std::f64::consts::FRAC_PI_2..=std::f64::consts::FRAC_PI_2, 8),
    ) {
        let max_l = c1.l.abs().max(c2.l.abs());
        let height = 2.0 * max_l + common.margin;
        let mut contacts = vec![
            contact_json(&c1, common.radius, ""),
            contact_json(&c2, common.radius, ""),
        ];
        if let Some((x, phi0_deg, frac, delta_phi0_deg)) = top {
            // On the top face (outward normal +y): h = height/2 and l runs
            // along t = −x over (−h₁, h₂).
            let l = if x >= 0.0 { x * c2.h } else { x * c1.h };
            let third = Contact { l, h: height / 2.0, phi0_deg, delta_r0_frac: frac, delta_phi0_deg };
            contacts.push(contact_json(&third, common.radius, r#", "face_deg": 90"#));
        }
        let json = scene_json(&common, &contacts, max_l);
        let scene = Scene::from_json(&json).unwrap_or_else(|e| panic!("{e}\n{json}"));
        let grasp = scene.grasp();
        let some_finite = |v: Option<f64>| v.is_none_or(f64::is_finite);
        for &theta in &thetas {
            let state = grasp.state(theta);
            for s in &state.contacts {
                prop_assert!(s.theta.is_finite() && s.r_a.is_finite() && s.delta_r.is_finite());
                prop_assert!(s.lever.is_finite() && s.f_r.is_finite());
                prop_assert!(some_finite(s.phi) && some_finite(s.delta_phi) && some_finite(s.f_phi), "{s:?}");
                prop_assert!(some_finite(s.psi()));
                // A defined shear force means the contact is touching or lost.
                if s.f_phi.is_some() {
                    prop_assert!(matches!(s.regime, Regime::Touching | Regime::Separated));
                }
            }
            if let Some(m) = state.moments {
                prop_assert!(m.m.is_finite() && m.m_r.is_finite() && m.m_phi.is_finite());
            }
            prop_assert!(some_finite(grasp.moment_derivative(theta)));
        }
        let r = grasp.valid_range();
        prop_assert!(r.lo.theta.is_finite() && r.hi.theta.is_finite() && r.lo.theta <= r.hi.theta);
        prop_assert!(some_finite(grasp.stiffness()));
        let report = stability::report(grasp, scene.mass);
        prop_assert!(report.m_at_zero.is_finite());
    }
}
