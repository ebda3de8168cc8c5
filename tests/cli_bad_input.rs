//! Checks that every kind of bad input to the `softgrasp` command exits with
//! code 2 and one line on stderr that names the field, and never panics.

use std::path::PathBuf;
use std::process::{Command, Output};

fn softgrasp(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_softgrasp"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn scratch(name: &str, text: &str) -> PathBuf {
    let p = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    std::fs::write(&p, text).expect("scratch file");
    p
}

/// Asserts exit code 2, one stderr line starting `error:` and containing
/// every one of `needles`, and nothing on stdout.
fn assert_rejected(out: &Output, needles: &[&str]) {
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "stderr: {err}");
    assert_eq!(
        err.trim_end().lines().count(),
        1,
        "one line expected, got: {err}"
    );
    assert!(err.starts_with("error: "), "{err}");
    for n in needles {
        assert!(err.contains(n), "{err:?} should mention {n:?}");
    }
    assert!(!err.contains("panicked"), "{err}");
    assert!(
        out.stdout.is_empty(),
        "nothing on stdout: {}",
        String::from_utf8_lossy(&out.stdout)
    );
}

const EX1: &str = include_str!("../crates/softgrasp-model/scenes/ex1.json");

#[test]
fn a_contact_angle_outside_the_half_disc_is_named_with_value_and_range() {
    let bad = EX1.replacen(
        "\"phi0_deg\": 90.0, \"delta_r0\": 2.0, \"delta_phi0_deg\": -10.0",
        "\"phi0_deg\": 190, \"delta_r0\": 2.0, \"delta_phi0_deg\": -10.0",
        1,
    );
    let p = scratch("phi190.json", &bad);
    let out = softgrasp(&[
        "sweep",
        "--scene",
        p.to_str().unwrap(),
        "--theta-deg",
        "0:1:1",
    ]);
    assert_rejected(&out, &[]);
    assert_eq!(
        String::from_utf8_lossy(&out.stderr).trim_end(),
        "error: contacts[1].phi0_deg = 190: must be in (0, 180)"
    );
}

#[test]
fn bad_theta_grids_are_rejected() {
    for grid in [
        "0:1:0",
        "0:1:-0.1",
        "2:-2:0.1",
        "0:100000:0.001",
        "a:b:c",
        "0:1",
        "",
        "0:1e400:1",
    ] {
        let out = softgrasp(&["sweep", "--preset", "ex1", "--theta-deg", grid]);
        assert_rejected(&out, &["--theta-deg"]);
    }
}

#[test]
fn scene_errors_name_their_field() {
    let cases: [(&str, String, &str); 8] = [
        (
            "malformed.json",
            "{\"name\": ".to_string(),
            "not valid JSON",
        ),
        (
            "type.json",
            EX1.replacen("\"mass\": 0.3", "\"mass\": \"heavy\"", 1),
            "object.mass",
        ),
        (
            "unknown.json",
            EX1.replacen("\"mass\": 0.3", "\"mass\": 0.3, \"colour\": 1", 1),
            "colour",
        ),
        (
            "radius.json",
            EX1.replacen("\"radius\": 10.0", "\"radius\": -1", 1),
            "finger.radius",
        ),
        (
            "dr0.json",
            EX1.replacen("\"delta_r0\": 2.0", "\"delta_r0\": 10.0", 1),
            "contacts[0].delta_r0",
        ),
        (
            "width.json",
            EX1.replacen("\"width\": 100.0", "\"width\": 90.0", 1),
            "object.width",
        ),
        (
            "empty.json",
            "{\"object\": {\"mass\": 1, \"height\": 1}, \"contacts\": []}".to_string(),
            "contacts",
        ),
        (
            "huge.json",
            EX1.replacen("\"height\": 120.0", "\"height\": 1e999", 1),
            "object.height",
        ),
    ];
    for (name, text, field) in &cases {
        let p = scratch(name, text);
        let out = softgrasp(&["check", "--scene", p.to_str().unwrap()]);
        assert_rejected(&out, &[field]);
    }
}

#[test]
fn missing_files_unknown_presets_and_flags_are_rejected() {
    assert_rejected(
        &softgrasp(&["check", "--scene", "/nonexistent/scene.json"]),
        &["--scene", "cannot be read"],
    );
    assert_rejected(
        &softgrasp(&["check", "--preset", "ex9"]),
        &["--preset", "ex1, ex2, ex3"],
    );
    assert_rejected(&softgrasp(&["sweep", "--preset", "ex1"]), &["--theta-deg"]);
    assert_rejected(
        &softgrasp(&["sweep", "--theta-deg", "0:1:1"]),
        &["--scene", "--preset"],
    );
    assert_rejected(
        &softgrasp(&["check", "--preset", "ex1", "--scene", "x.json"]),
        &["--scene"],
    );
    assert_rejected(
        &softgrasp(&["check", "--preset", "ex1", "--frobnicate"]),
        &["--frobnicate"],
    );
    assert_rejected(
        &softgrasp(&[
            "sweep",
            "--preset",
            "ex1",
            "--theta-deg",
            "0:1:1",
            "--format",
            "xml",
        ]),
        &["xml"],
    );
}

#[test]
fn bad_fit_data_names_line_and_column() {
    let p = scratch(
        "fit_bad.csv",
        "delta_r,phi_deg,delta_phi_deg,F_r,F_phi\n1,90,5,1.2,0.3\n1,90,abc,1.2,0.3\n",
    );
    assert_rejected(
        &softgrasp(&["fit", "--data", p.to_str().unwrap()]),
        &["line 3", "delta_phi_deg", "abc"],
    );
    let p = scratch("fit_header.csv", "dr,phi\n1,2\n");
    assert_rejected(
        &softgrasp(&["fit", "--data", p.to_str().unwrap()]),
        &["--data", "delta_r"],
    );
    let p = scratch(
        "fit_domain.csv",
        "delta_r,phi_deg,delta_phi_deg,F_r,F_phi\n1,190,5,1.2,0.3\n",
    );
    assert_rejected(
        &softgrasp(&["fit", "--data", p.to_str().unwrap()]),
        &["data[0].phi", "190"],
    );
    let p = scratch(
        "fit_ok.csv",
        "delta_r,phi_deg,delta_phi_deg,F_r,F_phi\n1,90,5,1.2,0.3\n",
    );
    assert_rejected(
        &softgrasp(&["fit", "--data", p.to_str().unwrap(), "--radius", "0"]),
        &["--radius"],
    );
    assert_rejected(
        &softgrasp(&["fit", "--data", p.to_str().unwrap(), "--radius", "ten"]),
        &["--radius"],
    );
}

#[test]
fn simulate_rejects_missing_and_misplaced_options() {
    let sim = |extra: &[&str]| {
        let mut a = vec!["simulate", "--preset", "ex1"];
        a.extend_from_slice(extra);
        softgrasp(&a)
    };
    assert_rejected(&sim(&["--mode", "sweep"]), &["--theta-deg", "missing"]);
    assert_rejected(
        &sim(&["--mode", "release", "--duration", "0.1"]),
        &["--omega0", "missing"],
    );
    assert_rejected(
        &sim(&["--mode", "release", "--omega0", "2"]),
        &["--duration", "missing"],
    );
    assert_rejected(
        &sim(&[
            "--mode",
            "release",
            "--omega0",
            "2",
            "--duration",
            "0.1",
            "--format",
            "csv",
        ]),
        &["--format"],
    );
    assert_rejected(
        &sim(&["--mode", "release", "--omega0", "2", "--duration", "-1"]),
        &["--duration"],
    );
    assert_rejected(
        &sim(&["--mode", "release", "--omega0", "2", "--duration", "1e9"]),
        &["--duration", "steps"],
    );
    assert_rejected(
        &sim(&["--mode", "sweep", "--theta-deg", "0:1:1", "--dt", "0"]),
        &["--dt"],
    );
    assert_rejected(
        &sim(&["--mode", "sweep", "--theta-deg", "0:1:1", "--dt", "nan"]),
        &["--dt"],
    );
    assert_rejected(
        &sim(&["--mode", "sweep", "--theta-deg", "0:1:1", "--omega0", "2"]),
        &["--omega0"],
    );
    assert_rejected(&sim(&["--mode", "spin"]), &["spin"]);
}
