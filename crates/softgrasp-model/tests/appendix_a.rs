//! Checks the force law (13)-(14) against numerical quadrature of the
//! Appendix A double integrals (59) and (60), and (61) against
//! `Fingertip::shear_force`.

use softgrasp_model::Fingertip;
use std::f64::consts::PI;

/// Gauss-Legendre nodes and weights on \[−1, 1\], by Newton's method on the
/// Legendre polynomial P_n from the Chebyshev-like first guesses.
fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    let nf = n as f64;
    (0..n)
        .map(|i| {
            let mut x = (PI * (i as f64 + 0.75) / (nf + 0.5)).cos();
            let mut dp = 0.0;
            for _ in 0..100 {
                // P_n(x) and P_n'(x) by the three-term recurrence.
                let (mut p0, mut p1) = (1.0, x);
                for k in 2..=n {
                    let kf = k as f64;
                    let p2 = ((2.0 * kf - 1.0) * x * p1 - (kf - 1.0) * p0) / kf;
                    p0 = p1;
                    p1 = p2;
                }
                dp = nf * (x * p1 - p0) / (x * x - 1.0);
                let dx = p1 / dp;
                x -= dx;
                if dx.abs() < 1e-16 {
                    break;
                }
            }
            (x, 2.0 / ((1.0 - x * x) * dp * dp))
        })
        .collect()
}

/// ∫_a^b f by `rule`.
fn integrate(rule: &[(f64, f64)], a: f64, b: f64, f: impl Fn(f64) -> f64) -> f64 {
    let (mid, half) = ((a + b) / 2.0, (b - a) / 2.0);
    rule.iter()
        .map(|&(x, w)| w * f(mid + half * x))
        .sum::<f64>()
        * half
}

#[test]
fn the_quadrature_rule_is_exact_for_polynomials_of_degree_2n_minus_1() {
    let n = 8;
    let rule = gauss_legendre(n);
    let weights: f64 = rule.iter().map(|p| p.1).sum();
    assert!((weights - 2.0).abs() < 1e-14);
    for degree in 0..2 * n {
        let d = degree as i32;
        let exact = (1.0 - (-1f64).powi(d + 1)) / f64::from(d + 1);
        let got = integrate(&rule, -1.0, 1.0, |x| x.powi(d));
        assert!((got - exact).abs() < 1e-14, "degree {degree}");
    }
}

/// Quadrature points used for the appendix integrals: 64 per dimension. The
/// (59) integrand has 1/cos θ, singular at θ = π/2, just beyond the upper
/// limit α = acos((r − δ_r)/r) when δ_r → r; for δ_r = 0.9 r, α = 1.47 rad,
/// and the Bernstein-ellipse bound of a 64-point rule is below 1e-20 there
/// (16 points already reach rounding, ~1e-14, for δ_r ≤ 0.95 r).
const NODES: usize = 64;

/// (59): ∫₀^α ∫₀^π 2 k_r (1 − (r − δ_r)/(r cos θ)) r² sin θ cos θ dψ dθ.
fn radial_integral_59(rule: &[(f64, f64)], r: f64, delta_r: f64, k_r: f64) -> f64 {
    let alpha = ((r - delta_r) / r).acos();
    integrate(rule, 0.0, alpha, |theta| {
        let ratio = 1.0 - (r - delta_r) / (r * theta.cos());
        let element = 2.0 * k_r * ratio * r * r * theta.sin() * theta.cos();
        // The integrand does not depend on ψ; integrate it anyway.
        integrate(rule, 0.0, PI, |_psi| element)
    })
}

/// (60): ∫_{−r}^{r} ∫₀^{√(r² − z²)} l k_φ (δφ/(π − φ) + δφ/φ) dl dz.
fn shear_moment_integral_60(
    rule: &[(f64, f64)],
    r: f64,
    phi: f64,
    delta_phi: f64,
    k_phi: f64,
) -> f64 {
    let strain = delta_phi / (PI - phi) + delta_phi / phi;
    integrate(rule, -r, r, |z| {
        integrate(rule, 0.0, (r * r - z * z).sqrt(), |l| l * k_phi * strain)
    })
}

const CASES: [(f64, f64); 12] = [
    // (r [mm], δ_r / r)
    (5.0, 0.05),
    (5.0, 0.4),
    (5.0, 0.9),
    (10.0, 0.02),
    (10.0, 0.2),
    (10.0, 0.5),
    (10.0, 0.8),
    (20.0, 0.1),
    (20.0, 0.3),
    (20.0, 0.6),
    (20.0, 0.9),
    (15.0, 0.7),
];

#[test]
fn integral_59_equals_pi_k_r_delta_r_squared() {
    let rule = gauss_legendre(NODES);
    for (r, frac) in CASES {
        for k_r in [0.05, 0.377, 1.0] {
            let delta_r = frac * r;
            let numeric = radial_integral_59(&rule, r, delta_r, k_r);
            let closed = PI * k_r * delta_r * delta_r;
            // The quadrature error is below 1e-20 (see NODES); what is left is
            // rounding, amplified by the cancellation in 1 − (r − δ_r)/(r cos θ),
            // ~ r / δ_r ≤ 50 here: ~50 · 64 ulps ≈ 1e-12 at worst (measured:
            // 8e-15).
            assert!(
                (numeric - closed).abs() <= 1e-12 * closed,
                "r {r}, δ_r {delta_r}, k_r {k_r}: {numeric} vs {closed}"
            );
            // And (13) is this closed form.
            let tip = Fingertip::new(r, k_r, 0.1).unwrap();
            assert!((tip.radial_force(delta_r) - closed).abs() <= 1e-15 * closed);
        }
    }
}

#[test]
fn integral_60_equals_two_thirds_k_phi_r_cubed_times_the_strain_sum() {
    let rule = gauss_legendre(NODES);
    for (r, _) in CASES {
        for k_phi in [0.05, 0.166, 1.0] {
            for (phi_deg, delta_phi_deg) in
                [(90.0, 10.0), (30.0, 6.0), (150.0, -6.0), (60.0, -20.0)]
            {
                let (phi, delta_phi) = (f64::to_radians(phi_deg), f64::to_radians(delta_phi_deg));
                let numeric = shear_moment_integral_60(&rule, r, phi, delta_phi, k_phi);
                let closed =
                    2.0 / 3.0 * k_phi * r.powi(3) * (1.0 / (PI - phi) + 1.0 / phi) * delta_phi;
                // The outer integrand (r² − z²)/2 · k_φ · strain is a
                // polynomial, integrated exactly; the rounding of 64² terms
                // of one sign is ~1e-14 relative.
                assert!(
                    (numeric - closed).abs() <= 1e-13 * closed.abs(),
                    "r {r}: {numeric} vs {closed}"
                );
            }
        }
    }
}

#[test]
fn moment_60_over_the_contact_distance_61_is_the_shear_force_14() {
    let rule = gauss_legendre(NODES);
    for (r, frac) in CASES {
        let delta_r = frac * r;
        for k_phi in [0.05, 0.166, 1.0] {
            let tip = Fingertip::new(r, 0.377, k_phi).unwrap();
            for (phi_deg, delta_phi_deg) in [(90.0, 10.0), (30.0, 6.0), (150.0, -6.0), (100.0, 0.0)]
            {
                let (phi, delta_phi) = (f64::to_radians(phi_deg), f64::to_radians(delta_phi_deg));
                let m_phi = shear_moment_integral_60(&rule, r, phi, delta_phi, k_phi);
                let by_61 = m_phi / (r - delta_r);
                let by_14 = tip.shear_force(delta_r, phi, delta_phi).unwrap();
                // Same tolerance as for (60); the division adds one rounding.
                // δφ = 0 gives exactly zero both ways.
                assert!(
                    (by_61 - by_14).abs() <= 1e-13 * by_14.abs(),
                    "r {r}, δ_r {delta_r}: {by_61} vs {by_14}"
                );
                // The identity behind (14): 1/(π − φ) + 1/φ = π / (φ (π − φ)).
                let lhs = 1.0 / (PI - phi) + 1.0 / phi;
                let rhs = PI / (phi * (PI - phi));
                assert!((lhs - rhs).abs() <= 1e-15 * rhs);
            }
        }
    }
}
