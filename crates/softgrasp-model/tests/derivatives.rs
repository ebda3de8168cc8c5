//! Checks the paper's derivative formulas against central finite differences
//! of the closed forms: (34), the corrected (42), (52), dM/dθ, Lemma 1's
//! boundary values (44)-(46), and (36) evaluated directly.
//!
//! Finite differences: the central difference (y(θ+ε) − y(θ−ε)) / 2ε has a
//! truncation error ε² |y'''| / 6 and a rounding error ≈ u |y| / ε
//! (u = 2.2e-16). The states vary on the scale of the valid range,
//! θ_r ≈ 0.05-0.08 rad wide, so |y'''| ≲ S / θ_r² with S = |y'| + |y| / θ_r
//! the slope scale; with ε = 1e-5 rad the truncation is ≲ 1e-10 / (6 · 2.5e-3)
//! ≈ 1e-8 of S and the rounding ≈ 2e-16 / 1e-5 ≈ 2e-11 of |y|. Each test
//! compares to 1e-6 of S, or of |y'| itself where y' stays away from zero
//! (measured worst over 41 points per preset: 6e-8, for d(L sin(β−θ) F_r)/dθ),
//! well above both. For F_φ the scale is S, not |y'|, because dF_φ/dθ
//! crosses zero in example 3, where (51) fails.

use softgrasp_model::stability;
use softgrasp_model::{ContactSetup, Fingertip, Grasp, Scene, SoftContact};
use std::f64::consts::PI;

/// FD step \[rad\], see the file header.
const STEP: f64 = 1e-5;
/// Relative FD tolerance, see the file header.
const FD_REL: f64 = 1e-6;

fn central(y: impl Fn(f64) -> f64, theta: f64) -> f64 {
    (y(theta + STEP) - y(theta - STEP)) / (2.0 * STEP)
}

/// The presets' grasps.
fn presets() -> Vec<(&'static str, Grasp)> {
    ["ex1", "ex2", "ex3"]
        .into_iter()
        .map(|p| (p, Scene::preset(p).unwrap().grasp().clone()))
        .collect()
}

/// Points at 5%, 20%, …, 95% of the valid range, kept 2·STEP inside.
fn sample_thetas(grasp: &Grasp) -> Vec<f64> {
    let r = grasp.valid_range();
    [0.05, 0.2, 0.35, 0.5, 0.65, 0.8, 0.95]
        .iter()
        .map(|u| r.lo.theta + r.width() * u)
        .filter(|&t| r.contains(t - 2.0 * STEP) && r.contains(t + 2.0 * STEP))
        .collect()
}

fn assert_fd(what: &str, exact: f64, fd: f64, scale: f64) {
    assert!(
        (exact - fd).abs() <= FD_REL * scale,
        "{what}: formula {exact} vs central difference {fd}"
    );
}

#[test]
fn dphi_dtheta_of_34_and_ddelta_phi_dtheta_match_differences_of_the_state() {
    for (name, grasp) in presets() {
        for theta in sample_thetas(&grasp) {
            for (i, c) in grasp.contacts().iter().enumerate() {
                let st = c.state(theta);
                let dphi = c.dphi_dtheta(&st).unwrap();
                let dshear = c.ddelta_phi_dtheta(&st).unwrap();
                // (34) and (31): the two slopes differ by exactly dθ/dθ = 1.
                assert!((dphi - dshear - 1.0).abs() < 1e-15);
                assert!((dphi - (1.0 + c.setup().h / st.r_a)).abs() < 1e-15);
                let fd_phi = central(|t| c.state(t).phi.unwrap(), theta);
                let fd_dphi = central(|t| c.state(t).delta_phi.unwrap(), theta);
                let at = format!("{name} contact {i} θ = {theta:e}");
                assert_fd(&format!("{at}: dφ/dθ"), dphi, fd_phi, dphi.abs());
                assert_fd(&format!("{at}: dδφ/dθ"), dshear, fd_dphi, dshear.abs());
            }
        }
    }
}

#[test]
fn corrected_42_is_the_derivative_of_the_contacts_share_of_m_r() {
    for (name, grasp) in presets() {
        for theta in sample_thetas(&grasp) {
            for (i, c) in grasp.contacts().iter().enumerate() {
                let exact = c.dmoment_r_dtheta(theta);
                let fd = central(|t| c.state(t).moment_r(), theta);
                // Scale: the derivative itself is never near 0 inside (40)
                // (g < 0 there), but add 1 N·mm/rad for safety.
                assert_fd(
                    &format!("{name} contact {i} θ = {theta:e}: d(L sin(β−θ) F_r)/dθ"),
                    exact,
                    fd,
                    exact.abs().max(1.0),
                );
                // Lemma 1: each share decreases.
                assert!(exact < 0.0);
            }
        }
    }
}

#[test]
fn printed_42_differs_from_the_derivative_by_exactly_one_over_nine_l_squared() {
    for (name, grasp) in presets() {
        for theta in sample_thetas(&grasp) {
            for c in grasp.contacts() {
                let exact = c.dmoment_r_dtheta(theta);
                let printed = c.dmoment_r_dtheta_as_printed(theta);
                // (k_r π δ_r / 3) g against 3 k_r π L² δ_r g: ratio 1/(9 L²).
                let ratio = printed / exact;
                let want = 1.0 / (9.0 * c.big_l() * c.big_l());
                // Both are products of the same few factors: rounding only.
                assert!(
                    (ratio - want).abs() <= 1e-13 * want,
                    "{name}: {ratio} vs {want}"
                );
                // And the printed one is far from the finite difference.
                let fd = central(|t| c.state(t).moment_r(), theta);
                assert!((printed - fd).abs() > 0.5 * fd.abs());
            }
        }
    }
}

#[test]
fn shear_derivative_of_52_matches_differences_of_f_phi() {
    for (name, grasp) in presets() {
        let width = grasp.valid_range().width();
        for theta in sample_thetas(&grasp) {
            for (i, c) in grasp.contacts().iter().enumerate() {
                let st = c.state(theta);
                let exact = c.dshear_dtheta(&st).unwrap();
                let fd = central(|t| c.state(t).f_phi.unwrap(), theta);
                let slope_scale = exact.abs() + st.f_phi.unwrap().abs() / width;
                assert_fd(
                    &format!("{name} contact {i} θ = {theta:e}: dF_φ/dθ"),
                    exact,
                    fd,
                    slope_scale,
                );
            }
        }
    }
}

#[test]
fn theorem2_braced_factor_has_the_sign_of_df_phi_dtheta() {
    // (52) = (2/3) k_φ π r³ / (r_a φ (π − φ))² × (51)'s left side: same sign.
    for (_, grasp) in presets() {
        for theta in sample_thetas(&grasp) {
            for c in grasp.contacts() {
                let st = c.state(theta);
                let lhs = c.theorem2_lhs(&st).unwrap();
                let d = c.dshear_dtheta(&st).unwrap();
                let (phi, r_a) = (st.phi.unwrap(), st.r_a);
                let w = r_a * phi * (PI - phi);
                let coefficient = c.setup().fingertip.shear_coefficient() / (w * w);
                assert!((d - coefficient * lhs).abs() <= 1e-13 * d.abs().max(1e-12));
            }
        }
    }
}

#[test]
fn moment_derivative_matches_differences_of_m() {
    for (name, grasp) in presets() {
        for theta in sample_thetas(&grasp).into_iter().chain([0.0]) {
            let exact = grasp.moment_derivative(theta).unwrap();
            let fd = central(|t| grasp.moment(t).unwrap(), theta);
            assert_fd(
                &format!("{name} θ = {theta:e}: dM/dθ"),
                exact,
                fd,
                exact.abs(),
            );
        }
    }
}

/// θ_u and θ_l of Lemma 1 for a contact with β > 0: cos(β − θ_u) = min(q, 1)
/// and cos(β − θ_l) = h / L, on the branch β − θ ≥ 0.
fn lemma1_ends(c: &SoftContact) -> (f64, f64) {
    let s = c.setup();
    let q = (s.fingertip.radius + s.h) / c.big_l();
    let theta_u = c.beta() - q.min(1.0).acos();
    let theta_l = c.beta() - (s.h / c.big_l()).acos();
    (theta_u, theta_l)
}

#[test]
fn lemma1_boundary_values_44_45_equal_g_at_the_ends_of_40() {
    for (name, grasp) in presets() {
        let range = grasp.valid_range();
        for c in grasp.contacts() {
            // Mirror contacts (β < 0) have the same g; use the β > 0 branch.
            let mirrored;
            let c = if c.beta() >= 0.0 {
                c
            } else {
                let s = *c.setup();
                mirrored = SoftContact::new(ContactSetup { l: -s.l, ..s }).unwrap();
                &mirrored
            };
            let ev = *stability::lemma1(c, &range).evidence();
            let (theta_u, theta_l) = lemma1_ends(c);
            let q = ev.q;
            assert!(q <= 1.0, "{name}: the presets are in the (44) case");
            // g is a quadratic in cos(β − θ), evaluated once through acos and
            // cos: a few ulps of its O(1) terms.
            assert!((c.lemma1_g(theta_u) - ev.g_upper).abs() < 1e-14, "{name}");
            assert!((c.lemma1_g(theta_l) - ev.g_lower).abs() < 1e-14, "{name}");
            // (44): g(θ_u) = (2/3)(q² − 1) ≤ 0.
            let g44 = 2.0 / 3.0 * (q * q - 1.0);
            assert!((ev.g_upper - g44).abs() < 1e-15, "{name}");
            // (45) as printed: (5q/6 − r/L)² − (q/6)² − 2/3, and < (2/3)(q² − 1).
            let s = c.setup();
            let r_over_l = s.fingertip.radius / c.big_l();
            let g45 = (5.0 * q / 6.0 - r_over_l).powi(2) - (q / 6.0).powi(2) - 2.0 / 3.0;
            assert!((ev.g_lower - g45).abs() < 1e-15, "{name}");
            assert!(ev.g_lower < g44, "{name}: (45)'s inequality");
        }
    }
}

#[test]
fn lemma1_boundary_value_46_when_r_plus_h_exceeds_l() {
    // A contact close to the face normal: L² = (r + h − δ_r0)² + l² < (r + h)²
    // needs l² < δ_r0 (2(r + h) − δ_r0); with r = 10, h = 50, δ_r0 = 2, l = 5:
    // 25 < 236, so q = (r + h)/L > 1 and g(θ_u) takes the value (46).
    let setup = ContactSetup::new(Fingertip::PAPER, 5.0, 50.0, PI / 2.0, 2.0, 0.1);
    let c = SoftContact::new(setup).unwrap();
    let range = c.valid_range(0);
    let ev = *stability::lemma1(&c, &range).evidence();
    let big_l = c.big_l();
    let q = (10.0 + 50.0) / big_l;
    assert!(q > 1.0);
    assert!((ev.q - q).abs() < 1e-15);
    // θ_u: cos(β − θ_u) = 1, i.e. θ_u = β.
    let (theta_u, theta_l) = lemma1_ends(&c);
    assert_eq!(theta_u, c.beta());
    let g46 = (big_l - (10.0 + 50.0)) / (3.0 * big_l);
    assert!(g46 < 0.0);
    assert!((c.lemma1_g(theta_u) - g46).abs() < 1e-15);
    assert!((ev.g_upper - g46).abs() < 1e-15);
    assert!((c.lemma1_g(theta_l) - ev.g_lower).abs() < 1e-14);
    assert!(stability::lemma1(&c, &range).holds());
}

#[test]
fn lemma1_inequality_45_holds_for_a_spread_of_geometries() {
    // g(θ_l) − (2/3)(q² − 1) = (c − q)(c + 2q/3) with c = h/L < q: always < 0.
    for h in [5.0, 10.0, 30.0, 80.0] {
        for l in [-100.0, -20.0, 0.0, 3.0, 60.0] {
            for delta_r0 in [0.5, 2.0, 7.0] {
                let s = ContactSetup::new(Fingertip::PAPER, l, h, 1.0, delta_r0, 0.0);
                let c = SoftContact::new(s).unwrap();
                let q = (10.0 + h) / c.big_l();
                let ch = h / c.big_l();
                let g_l = (ch - q / 6.0).powi(2) - (q / 6.0).powi(2) - 2.0 / 3.0;
                let factored = (ch - q) * (ch + 2.0 * q / 3.0);
                assert!((g_l - 2.0 / 3.0 * (q * q - 1.0) - factored).abs() < 1e-14);
                assert!(g_l < 2.0 / 3.0 * (q * q - 1.0));
            }
        }
    }
}

#[test]
fn f_of_36_evaluated_directly_gives_the_states_increment() {
    for (name, grasp) in presets() {
        for theta in sample_thetas(&grasp) {
            for c in grasp.contacts() {
                let s = c.setup();
                // (36) from its printed form, with its own intermediates.
                let a = ((c.big_l() - s.h) / (c.big_l() + s.h)).sqrt();
                let f = |t: f64| {
                    let x = ((c.beta() - t) / 2.0).tan();
                    ((x + a) / (x - a)).abs().ln()
                };
                let kappa = s.h / (c.big_l().powi(2) - s.h * s.h).sqrt();
                let increment = kappa * (f(0.0) - f(theta));
                assert!((a - c.a()).abs() < 1e-15);
                assert!((kappa - c.kappa()).abs() < 1e-15);
                // SoftContact::f is (36) too.
                assert!((c.f(theta).unwrap() - f(theta)).abs() < 1e-14);
                let st = c.state(theta);
                // (30), (35), (37): same logs grouped differently; |f| ≲ 3, so
                // rounding is a few 1e-16 rad.
                let via_dphi = st.delta_phi.unwrap() - s.delta_phi0;
                let via_phi = st.phi.unwrap() - s.phi0 - theta;
                assert!((via_dphi - increment).abs() < 1e-13, "{name}");
                assert!((via_phi - increment).abs() < 1e-13, "{name}");
                // Lemma 2: the increment has the sign of θ.
                assert!(increment * theta >= 0.0);
            }
        }
    }
}
