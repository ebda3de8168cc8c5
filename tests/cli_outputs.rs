//! Checks what the `softgrasp` subcommands print and write on good input:
//! the sweep table's header and units, no non-finite number anywhere, the
//! paper's report, and the Appendix B fit.

mod support;

use std::path::PathBuf;
use support::{softgrasp, success_stdout as stdout};

#[test]
fn sweep_csv_has_the_public_header_and_one_row_per_theta() {
    let text = stdout(&softgrasp(&[
        "sweep",
        "--preset",
        "ex1",
        "--theta-deg",
        "-2:2:0.5",
    ]));
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(
        lines[0],
        "theta_deg,M,M_r,M_phi,M_h,valid,delta_r1,delta_phi1_deg,phi1_deg,F_r1,F_phi1,delta_r2,delta_phi2_deg,phi2_deg,F_r2,F_phi2"
    );
    assert_eq!(lines.len(), 1 + 9);
    // The row at θ = 0.5 deg carries the model crate docs' reference value M = -291.873 N·mm.
    let row: Vec<&str> = lines[6].split(',').collect();
    assert_eq!(row[0], "0.5");
    let m: f64 = row[1].parse().unwrap();
    assert!((m + 291.873).abs() < 5e-4, "{m}");
    assert_eq!(row[5], "true");
}

#[test]
fn no_non_finite_number_reaches_any_output_far_outside_the_valid_range() {
    for preset in ["ex1", "ex2", "ex3"] {
        for format in ["csv", "json"] {
            let text = stdout(&softgrasp(&[
                "sweep",
                "--preset",
                preset,
                "--theta-deg",
                "-179:179:0.5",
                "--format",
                format,
            ]));
            let lower = text.to_lowercase();
            assert!(
                !lower.contains("nan") && !lower.contains("inf"),
                "{preset} {format}"
            );
            assert!(
                text.contains("false"),
                "rows outside the valid range are printed"
            );
        }
        let text = stdout(&softgrasp(&[
            "check", "--preset", preset, "--format", "json",
        ]));
        assert!(!text.to_lowercase().contains("nan"), "{preset}");
    }
}

#[test]
fn check_states_every_verdict_in_words_and_numbers() {
    let text = stdout(&softgrasp(&["check", "--preset", "ex3"]));
    for needle in [
        "valid range of theta",
        "moment stability (5)",
        "Lemma 1 (41), contact 1",
        "Lemma 2, contact 2",
        "Theorem 2 condition (51), contact 1: fails",
        "Theorem 1 (9) fails",
        "L = 82.0000 mm",
    ] {
        assert!(text.contains(needle), "missing {needle:?} in\n{text}");
    }
}

#[test]
fn paper_writes_the_sweeps_and_a_report_of_every_claim() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("paper_out");
    let _ = std::fs::remove_dir_all(&dir);
    let text = stdout(&softgrasp(&["paper", "--out", dir.to_str().unwrap()]));
    assert!(text.contains("scene example-1") && text.contains("scene example-3"));
    for name in [
        "example-1_sweep.csv",
        "example-2_sweep.csv",
        "example-3_sweep.csv",
    ] {
        let csv = std::fs::read_to_string(dir.join(name)).unwrap();
        assert!(csv.lines().count() > 200, "{name}");
    }
    let report = std::fs::read_to_string(dir.join("report.md")).unwrap();
    for needle in [
        "L_1 = L_2 = 81.2 mm",
        "82.000 mm",
        "DISAGREES",
        "M_h does not restore",
        "the wrong way round",
        "(42)",
        "(37)",
    ] {
        assert!(report.contains(needle), "report lacks {needle:?}");
    }
}

#[test]
fn fit_recovers_the_coefficients_of_noise_free_data() {
    // Samples of (13)-(14) with k_r = 0.377 and k_φ = 0.166 N/mm², r = 10 mm.
    let (k_r, k_phi, r) = (0.377f64, 0.166f64, 10.0f64);
    let mut csv = String::from("delta_r,phi_deg,delta_phi_deg,F_r,F_phi\n");
    for (dr, phi_deg, dphi_deg) in [
        (1.0, 90.0, 5.0),
        (2.0, 80.0, -8.0),
        (3.0, 70.0, 12.0),
        (1.5, 60.0, 3.0),
    ] {
        let (phi, dphi): (f64, f64) = (f64::to_radians(phi_deg), f64::to_radians(dphi_deg));
        let f_r = k_r * std::f64::consts::PI * dr * dr;
        let f_phi = 2.0 / 3.0 * k_phi * std::f64::consts::PI * r.powi(3) * dphi
            / (phi * (std::f64::consts::PI - phi) * (r - dr));
        csv.push_str(&format!("{dr},{phi_deg},{dphi_deg},{f_r:e},{f_phi:e}\n"));
    }
    let p = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("fit_exact.csv");
    std::fs::write(&p, csv).unwrap();
    let text = stdout(&softgrasp(&[
        "fit",
        "--data",
        p.to_str().unwrap(),
        "--radius",
        "10",
        "--format",
        "json",
    ]));
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    // Exact data: the only error is the rounding of the printed forces (17 digits).
    assert!((v["radial"]["k"].as_f64().unwrap() - k_r).abs() < 1e-12);
    assert!((v["shear"]["k"].as_f64().unwrap() - k_phi).abs() < 1e-12);
}

#[test]
fn every_subcommand_has_help() {
    for sub in ["paper", "sweep", "check", "fit", "balance", "template"] {
        let out = softgrasp(&[sub, "--help"]);
        assert!(out.status.success());
        assert!(String::from_utf8_lossy(&out.stdout).contains("Usage"));
    }
}
