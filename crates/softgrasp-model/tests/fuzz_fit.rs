//! Fuzzes the Appendix B fit `fit::fit_stiffness` with random samples and
//! radii over many orders of magnitude, non-finite values included: no
//! panic, an error is one line naming its field, a fit is finite.
//!
//! Cases per test: `SOFTGRASP_FUZZ_CASES` (default 64).

mod fuzz_support;

use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};
use softgrasp_model::fit::Sample;
use std::cell::Cell;

fn cases() -> u32 {
    std::env::var("SOFTGRASP_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(64)
}

/// Any f64 at all (NaN and ±∞ included), a magnitude, or a plausible value.
fn number(plausible: std::ops::Range<f64>) -> impl Strategy<Value = f64> {
    prop_oneof![
        1 => any::<f64>(),
        1 => prop::sample::select(vec![0.0, -0.0, 5e-324, 1e-300, 1e300, f64::MAX, f64::INFINITY, f64::NAN]),
        1 => (-300i32..300, -1.0..1.0f64).prop_map(|(e, m)| m * 10f64.powi(e)),
        4 => plausible,
    ]
}

/// A measurement: mostly plausible, sometimes anything.
fn sample() -> impl Strategy<Value = Sample> {
    prop_oneof![
        20 => plausible_sample(),
        1 => wild_sample(),
    ]
}

fn plausible_sample() -> impl Strategy<Value = Sample> {
    (
        1e-3..10.0f64,
        1e-3..3.1f64,
        -0.5..0.5f64,
        0.0..50.0f64,
        -5.0..5.0f64,
    )
        .prop_map(|(delta_r, phi, delta_phi, f_r, f_phi)| Sample {
            delta_r,
            phi,
            delta_phi,
            f_r,
            f_phi,
        })
}

fn wild_sample() -> impl Strategy<Value = Sample> {
    (
        number(0.0..10.0),
        number(0.0..std::f64::consts::PI),
        number(-0.5..0.5),
        number(0.0..50.0),
        number(-5.0..5.0),
    )
        .prop_map(|(delta_r, phi, delta_phi, f_r, f_phi)| Sample {
            delta_r,
            phi,
            delta_phi,
            f_r,
            f_phi,
        })
}

#[test]
fn random_samples_give_a_finite_fit_or_a_named_error() {
    let mut runner = TestRunner::new(Config {
        cases: cases(),
        failure_persistence: None,
        ..Config::default()
    });
    let (fits, tried) = (Cell::new(0usize), Cell::new(0usize));
    let result = runner.run(
        &(
            proptest::collection::vec(sample(), 0..40),
            prop_oneof![4 => 10.0..15.0f64, 1 => number(5.0..15.0)],
        ),
        |(samples, radius)| {
            tried.set(tried.get() + 1);
            match fuzz_support::check_fit(&samples, radius) {
                Ok(Some(_)) => {
                    fits.set(fits.get() + 1);
                    Ok(())
                }
                Ok(None) => Ok(()),
                Err(broken) => Err(TestCaseError::fail(format!(
                    "{broken}\nradius {radius:?}, samples {samples:?}"
                ))),
            }
        },
    );
    eprintln!("fit: {} inputs, {} fits", tried.get(), fits.get());
    if let Err(e) = result {
        panic!("{e}");
    }
}
