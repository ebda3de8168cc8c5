//! Fuzzes the command's own parsers: `ThetaRange::parse` (START:STOP:STEP)
//! and the fit data reader `read_samples` followed by the fit. No panic; an
//! error is one line that starts with the option or field it names; a range
//! gives at most `MAX_ROWS` finite values; a fit is finite.
//!
//! Cases per test: `SOFTGRASP_FUZZ_CASES` (default 64).

#[path = "../crates/softgrasp-model/tests/fuzz_support/mod.rs"]
mod fuzz_support;

use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};
use softgrasp::fit_data::read_samples_with_lines;
use softgrasp::theta::{MAX_ROWS, ThetaRange};

fn cases() -> u32 {
    std::env::var("SOFTGRASP_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(64)
}

fn runner() -> TestRunner {
    TestRunner::new(Config {
        cases: cases(),
        failure_persistence: None,
        ..Config::default()
    })
}

/// A number as someone might type it, or not quite.
fn token() -> impl Strategy<Value = String> {
    prop_oneof![
        4 => (-1e3..1e3f64).prop_map(|x| format!("{x}")),
        2 => (-400i32..400, -9.0..9.0f64).prop_map(|(e, m)| format!("{m}e{e}")),
        2 => prop::sample::select(&[
            "0", "-0", "1", "-1", "0.1", "1e-300", "5e-324", "1e308", "-1e308", "1e400", "inf", "-inf",
            "NaN", "nan", "infinity", "+1", " 1 ", "1_000", "0x10", "", "1e", ".", "-", "1.5.2",
        ][..])
            .prop_map(str::to_string),
        1 => "[0-9a-z:.,+\\- ]{0,6}",
    ]
}

fn check_range(text: &str) -> Result<(), String> {
    match ThetaRange::parse("--theta-deg", text) {
        Err(e) => {
            fuzz_support::check_error(&e)?;
            if e.field != "--theta-deg" {
                return Err(format!("names {:?}, not the option: {e}", e.field));
            }
            Ok(())
        }
        Ok(r) => {
            if !(r.start.is_finite() && r.stop.is_finite() && r.step.is_finite()) {
                return Err(format!("{r:?} not finite"));
            }
            if !(r.step > 0.0 && r.stop >= r.start) {
                return Err(format!("{r:?} is not an increasing grid"));
            }
            let v = r.values();
            if v.is_empty() || v.len() > MAX_ROWS {
                return Err(format!("{r:?} gives {} values", v.len()));
            }
            if v[0] != r.start || v.iter().any(|x| !x.is_finite()) {
                return Err(format!("{r:?}: values {:?}…", &v[..v.len().min(3)]));
            }
            Ok(())
        }
    }
}

#[test]
fn theta_ranges_parse_into_bounded_finite_grids_or_name_the_option() {
    let strategy = prop_oneof![
        4 => (token(), token(), token()).prop_map(|(a, b, c)| format!("{a}:{b}:{c}")),
        1 => proptest::collection::vec(token(), 0..5).prop_map(|t| t.join(":")),
        1 => any::<String>(),
    ];
    let result = runner().run(&strategy, |text| {
        check_range(&text).map_err(|b| TestCaseError::fail(format!("{b}\ninput: {text:?}")))
    });
    if let Err(e) = result {
        panic!("{e}");
    }
}

#[test]
fn fit_data_files_give_a_finite_fit_or_name_line_and_column() {
    let header = prop_oneof![
        6 => Just("delta_r,phi_deg,delta_phi_deg,F_r,F_phi".to_string()),
        1 => Just("F_phi,F_r,delta_phi_deg,phi_deg,delta_r".to_string()),
        1 => "[a-z_,]{0,30}",
    ];
    let cell = prop_oneof![
        6 => (0.01..9.99f64).prop_map(|x| format!("{x}")),
        2 => (1.0..179.0f64).prop_map(|x| format!("{x}")),
        2 => token(),
    ];
    let line = proptest::collection::vec(cell, 0..7).prop_map(|c| c.join(","));
    let strategy = (
        header,
        proptest::collection::vec(line, 0..12),
        prop_oneof![Just("\n"), Just("\r\n")],
    );
    let path = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("fuzz_fit_data.csv");
    let result = runner().run(&strategy, |(header, lines, eol)| {
        let text = format!("{header}{eol}{}", lines.join(eol));
        std::fs::write(&path, &text).expect("scratch file");
        let outcome = match read_samples_with_lines(&path) {
            Err(e) => fuzz_support::check_error(&e),
            Ok((samples, at)) => {
                if samples.len() != at.len() {
                    return Err(TestCaseError::fail("one line number per sample"));
                }
                fuzz_support::check_fit(&samples, 10.0).map(|_| ())
            }
        };
        outcome.map_err(|b| TestCaseError::fail(format!("{b}\ninput: {text:?}")))
    });
    if let Err(e) = result {
        panic!("{e}");
    }
}
