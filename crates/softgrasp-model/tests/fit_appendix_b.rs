//! Checks the Appendix B least-squares fit of k_r and k_φ on synthetic
//! measurements made from known coefficients, with and without
//! deterministic pseudo-random noise, and its errors for bad samples.

use softgrasp_model::fit::{Sample, StiffnessFit, fit_stiffness};
use std::f64::consts::PI;

const K_R: f64 = 0.377;
const K_PHI: f64 = 0.166;
const RADIUS: f64 = 10.0;

/// xorshift64* with Box-Muller: a deterministic standard normal stream.
struct Normal(u64);

impl Normal {
    fn uniform(&mut self) -> f64 {
        let mut x = self.0;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.0 = x;
        // 53 random bits in (0, 1).
        ((x.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }

    fn next(&mut self) -> f64 {
        let (u1, u2) = (self.uniform(), self.uniform());
        (-2.0 * u1.ln()).sqrt() * (2.0 * PI * u2).cos()
    }
}

/// The regressors of (13) and (14) written out: F_r = k_r x_r, F_φ = k_φ x_φ.
fn regressors(delta_r: f64, phi: f64, delta_phi: f64) -> (f64, f64) {
    let x_r = PI * delta_r * delta_r;
    let contact_distance = RADIUS - delta_r;
    let x_phi = 2.0 / 3.0 * PI * RADIUS.powi(3) * delta_phi / (phi * (PI - phi)) / contact_distance;
    (x_r, x_phi)
}

/// Appendix B's grid: φ = 60, 70, 80, 90 deg; δ_r = 0.5 … 4 mm; δφ = ±20 deg.
fn grid() -> Vec<(f64, f64, f64)> {
    let mut g = Vec::new();
    for phi_deg in [60.0, 70.0, 80.0, 90.0] {
        for k in 0..8 {
            let delta_r = 0.5 + 0.5 * f64::from(k);
            for delta_phi_deg in [-20.0, -12.0, -4.0, 4.0, 12.0, 20.0] {
                g.push((
                    delta_r,
                    f64::to_radians(phi_deg),
                    f64::to_radians(delta_phi_deg),
                ));
            }
        }
    }
    g
}

/// Samples of the model with additive Gaussian noise σ_r, σ_φ \[N\].
fn samples(sigma_r: f64, sigma_phi: f64, seed: u64) -> Vec<Sample> {
    let mut noise = Normal(seed);
    grid()
        .into_iter()
        .map(|(delta_r, phi, delta_phi)| {
            let (x_r, x_phi) = regressors(delta_r, phi, delta_phi);
            Sample {
                delta_r,
                phi,
                delta_phi,
                f_r: K_R * x_r + sigma_r * noise.next(),
                f_phi: K_PHI * x_phi + sigma_phi * noise.next(),
            }
        })
        .collect()
}

/// Σ x² of the two regressors over the grid.
fn sum_sq_regressors() -> (f64, f64) {
    grid().into_iter().fold((0.0, 0.0), |(a, b), (dr, p, dp)| {
        let (x_r, x_phi) = regressors(dr, p, dp);
        (a + x_r * x_r, b + x_phi * x_phi)
    })
}

/// Σ (F − mean F)² of the noise-free forces.
fn total_sum_of_squares(data: &[Sample]) -> (f64, f64) {
    let n = data.len() as f64;
    let (mr, mp) = data
        .iter()
        .fold((0.0, 0.0), |(a, b), s| (a + s.f_r / n, b + s.f_phi / n));
    data.iter().fold((0.0, 0.0), |(a, b), s| {
        (a + (s.f_r - mr).powi(2), b + (s.f_phi - mp).powi(2))
    })
}

#[test]
fn noise_free_samples_give_the_coefficients_back_exactly() {
    let data = samples(0.0, 0.0, 1);
    let fit = fit_stiffness(&data, RADIUS).unwrap();
    assert_eq!(fit.samples, 192);
    // k = Σ x F / Σ x² with F = k x rounded: a few ulps.
    assert!((fit.radial.k - K_R).abs() <= 1e-14 * K_R);
    assert!((fit.shear.k - K_PHI).abs() <= 1e-14 * K_PHI);
    // Residuals are rounding, ~1e-16 of forces ≤ 20 N.
    assert!(fit.radial.rms < 1e-13 && fit.shear.rms < 1e-13);
    assert!((fit.radial.r2 - 1.0).abs() < 1e-15 && (fit.shear.r2 - 1.0).abs() < 1e-15);
    let tip = fit.fingertip(RADIUS);
    assert_eq!(
        (tip.radius, tip.k_r, tip.k_phi),
        (RADIUS, fit.radial.k, fit.shear.k)
    );
}

/// Checks one fitted line against the noise level σ it was made with.
fn assert_within_noise(what: &str, k_fit: f64, k_true: f64, sum_x2: f64, sigma: f64) {
    // Least squares through the origin: the standard error of k is
    // σ / √(Σ x²) (i.e. (σ/√n) / x_rms). 4 standard errors: the seed is fixed
    // so the test is deterministic, and a different seed would fail only
    // with probability 6e-5.
    let standard_error = sigma / sum_x2.sqrt();
    assert!(
        (k_fit - k_true).abs() <= 4.0 * standard_error,
        "{what}: fitted {k_fit}, true {k_true}, SE {standard_error}"
    );
}

fn check_noisy(fit: &StiffnessFit, data: &[Sample], sigma_r: f64, sigma_phi: f64) {
    let n = data.len() as f64;
    let (sxx_r, sxx_phi) = sum_sq_regressors();
    assert_within_noise("k_r", fit.radial.k, K_R, sxx_r, sigma_r);
    assert_within_noise("k_phi", fit.shear.k, K_PHI, sxx_phi, sigma_phi);
    // RMS residual ≈ σ √((n − 1)/n); its relative spread is 1/√(2n) ≈ 0.05,
    // so 4 of those.
    let spread = 4.0 / (2.0 * n).sqrt();
    for (what, rms, sigma) in [
        ("radial", fit.radial.rms, sigma_r),
        ("shear", fit.shear.rms, sigma_phi),
    ] {
        assert!(
            (rms / sigma - 1.0).abs() < spread,
            "{what}: rms {rms}, σ {sigma}"
        );
    }
    // R² ≈ 1 − n σ² / SS_tot; SS_res has relative spread √(2/n) ≈ 0.1, so
    // allow twice the expected deficit.
    let (ss_r, ss_phi) = total_sum_of_squares(data);
    for (what, r2, sigma, ss) in [
        ("radial", fit.radial.r2, sigma_r, ss_r),
        ("shear", fit.shear.r2, sigma_phi, ss_phi),
    ] {
        let deficit = n * sigma * sigma / ss;
        assert!(r2 < 1.0 && r2 > 1.0 - 2.0 * deficit, "{what}: R² {r2}");
        assert!(r2 > 0.99, "{what}: R² {r2}");
    }
}

#[test]
fn noisy_samples_recover_the_coefficients_within_the_noise_level() {
    // σ = 0.05 N on F_r (0.3-19 N) and 0.03 N on |F_φ| (1-9 N).
    let (sigma_r, sigma_phi) = (0.05, 0.03);
    for seed in [1, 2, 0x5eed] {
        let data = samples(sigma_r, sigma_phi, seed);
        let fit = fit_stiffness(&data, RADIUS).unwrap();
        check_noisy(&fit, &data, sigma_r, sigma_phi);
    }
}

#[test]
fn larger_noise_widens_the_error_in_proportion() {
    // Ten times the noise: the same checks, with ten times the tolerance.
    let (sigma_r, sigma_phi) = (0.5, 0.3);
    let data = samples(sigma_r, sigma_phi, 7);
    let fit = fit_stiffness(&data, RADIUS).unwrap();
    check_noisy(&fit, &data, sigma_r, sigma_phi);
}

#[test]
fn an_empty_data_set_is_an_error_naming_data() {
    let e = fit_stiffness(&[], RADIUS).unwrap_err();
    assert_eq!(e.field, "data");
    assert!(e.to_string().contains("no samples"), "{e}");
}

#[test]
fn a_non_positive_radius_is_an_error_naming_radius() {
    let data = samples(0.0, 0.0, 1);
    for r in [0.0, -10.0, f64::NAN] {
        assert_eq!(fit_stiffness(&data, r).unwrap_err().field, "radius");
    }
}

#[test]
fn an_out_of_domain_sample_is_named_by_index_and_field() {
    let good = samples(0.01, 0.01, 3);
    // (mutation of sample 3, field, text the message must contain)
    type Edit = fn(&mut Sample);
    let rows: [(Edit, &str, &str); 9] = [
        (|s| s.phi = 0.0, "data[3].phi", "(0, 180) deg"),
        (|s| s.phi = PI, "data[3].phi", "= 180"),
        (|s| s.phi = -0.1, "data[3].phi", "(0, 180) deg"),
        (|s| s.delta_r = 0.0, "data[3].delta_r", "(0, 10) mm"),
        (|s| s.delta_r = 10.0, "data[3].delta_r", "= 10"),
        (|s| s.delta_r = -1.0, "data[3].delta_r", "= -1"),
        (
            |s| s.delta_phi = f64::INFINITY,
            "data[3].delta_phi",
            "finite",
        ),
        (|s| s.f_r = f64::NAN, "data[3].F_r", "finite"),
        (|s| s.f_phi = f64::NEG_INFINITY, "data[3].F_phi", "finite"),
    ];
    for (edit, field, text) in rows {
        let mut data = good.clone();
        edit(&mut data[3]);
        // A later bad sample must not mask the first.
        edit(&mut data[10]);
        let e = fit_stiffness(&data, RADIUS).unwrap_err();
        assert_eq!(e.field, field, "{e}");
        let line = e.to_string();
        assert!(line.contains(text), "{line}");
        assert!(!line.contains('\n'));
    }
}

#[test]
fn samples_without_shear_carry_no_information_on_k_phi() {
    let mut data = samples(0.0, 0.0, 1);
    for s in &mut data {
        s.delta_phi = 0.0;
    }
    let e = fit_stiffness(&data, RADIUS).unwrap_err();
    assert_eq!(e.field, "k_phi");
}

#[test]
fn one_sample_is_fewer_than_the_two_coefficients_and_an_error() {
    let data = samples(0.01, 0.01, 5);
    let e = fit_stiffness(&data[..1], RADIUS).unwrap_err();
    assert_eq!(e.field, "data");
    assert!(e.to_string().contains("at least 2 samples"), "{e}");
    assert!(fit_stiffness(&data[..2], RADIUS).is_ok());
}

#[test]
fn standard_errors_are_those_of_the_residual_variance_and_sum_of_squares() {
    let (sigma_r, sigma_phi) = (0.05, 0.02);
    let data = samples(sigma_r, sigma_phi, 9);
    let fit = fit_stiffness(&data, RADIUS).unwrap();
    // Recomputed here: s² = Σ (F − k x)² / (n − 1), se = √(s² / Σ x²).
    let n = data.len() as f64;
    let (sxx_r, sxx_phi) = sum_sq_regressors();
    let (mut ss_r, mut ss_phi) = (0.0, 0.0);
    for s in &data {
        let (x_r, x_phi) = regressors(s.delta_r, s.phi, s.delta_phi);
        ss_r += (s.f_r - fit.radial.k * x_r).powi(2);
        ss_phi += (s.f_phi - fit.shear.k * x_phi).powi(2);
    }
    let se_r = (ss_r / (n - 1.0) / sxx_r).sqrt();
    let se_phi = (ss_phi / (n - 1.0) / sxx_phi).sqrt();
    // Two evaluations of the same sums, in other orders: rounding only.
    assert!((fit.radial.std_error - se_r).abs() <= 1e-9 * se_r);
    assert!((fit.shear.std_error - se_phi).abs() <= 1e-9 * se_phi);
    // And they describe the error: the true coefficients lie within four
    // standard errors (a fixed seed, so this is not a flaky statistic: the
    // chance of a 4-sigma miss for a fresh seed is 6e-5).
    assert!((fit.radial.k - K_R).abs() <= 4.0 * se_r, "{fit:?}");
    assert!((fit.shear.k - K_PHI).abs() <= 4.0 * se_phi, "{fit:?}");
    // Expected size: sigma / √(Σ x²), within a factor 1.5 for 192 samples.
    let ratio = se_r / (sigma_r / sxx_r.sqrt());
    assert!((1.0 / 1.5..1.5).contains(&ratio), "{ratio}");
    assert!(fit.warnings().is_empty(), "{:?}", fit.warnings());
}

#[test]
fn data_in_metres_gives_an_implausible_stiffness_warning() {
    // The same forces with deformations in m: x_r is 1e6 times smaller.
    let data: Vec<Sample> = samples(0.0, 0.0, 1)
        .into_iter()
        .map(|s| Sample {
            delta_r: s.delta_r * 1e-3,
            ..s
        })
        .collect();
    let fit = fit_stiffness(&data, RADIUS * 1e-3).unwrap();
    assert!(fit.radial.k > 1e5, "{}", fit.radial.k);
    let w = fit.warnings();
    assert!(
        w.iter()
            .any(|w| w.field == "k_r" && w.value == fit.radial.k),
        "{w:?}"
    );
    assert!(w[0].line().contains("mm"), "{}", w[0]);
}
