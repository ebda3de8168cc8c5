//! `softgrasp check` says first whether θ = 0 is an equilibrium; when
//! M(0) ≠ 0 it gives θ*, where M = 0, with K, the period and the verdicts
//! about it; verdicts decided within rounding say so with their bound; the
//! JSON names every angle with its unit.

mod support;

use support::{scratch_file, softgrasp, success_stdout};

/// Example 1 with the second contact lower (l = −40 mm): M(0) ≠ 0.
const UNEVEN: &str = r#"{"name": "uneven", "finger": {"radius": 10.0, "k_r": 0.377, "k_phi": 0.166},
  "object": {"mass": 0.3, "height": 120.0, "width": 100.0},
  "contacts": [
    {"l": 50.0, "h": 50.0, "phi0_deg": 90.0, "delta_r0": 2.0, "delta_phi0_deg": 10.0},
    {"l": -40.0, "h": 50.0, "phi0_deg": 90.0, "delta_r0": 2.0, "delta_phi0_deg": -10.0}
  ]}"#;

/// `softgrasp check` of `json` written to the scratch file `file`. Each
/// test names files of its own: the tests run in parallel, and a file that
/// another test is rewriting can be read while it is empty.
fn check(file: &str, json: &str, format: &str) -> String {
    let p = scratch_file("cli_check_equilibrium", file, json.as_bytes());
    success_stdout(&softgrasp(&[
        "check",
        "--scene",
        p.to_str().unwrap(),
        "--format",
        format,
    ]))
}

/// M [N·mm] at θ [deg] from `sweep`, an independent path from check's root.
fn moment_at(file: &str, json: &str, theta_deg: f64) -> f64 {
    let p = scratch_file("cli_check_equilibrium", file, json.as_bytes());
    let grid = format!("{theta_deg}:{theta_deg}:1");
    let out = success_stdout(&softgrasp(&[
        "sweep",
        "--scene",
        p.to_str().unwrap(),
        "--theta-deg",
        &grid,
        "--format",
        "json",
    ]));
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    v["rows"][0]["M"].as_f64().unwrap()
}

#[test]
fn check_says_first_that_a_paper_example_is_in_equilibrium() {
    let out = success_stdout(&softgrasp(&["check", "--preset", "ex1"]));
    let first = out.lines().next().unwrap();
    assert!(
        first.starts_with("equilibrium: in moment equilibrium at theta = 0"),
        "{first}"
    );
    // Example 1 leaves (0, -6.15) N before the weight and -9.09 N with it.
    assert!(first.contains("(0, -9.0901) N"), "{first}");
    assert!(!out.contains("theta*"), "{out}");
}

#[test]
fn check_finds_theta_star_of_an_uneven_grasp_and_judges_about_it() {
    let out = check("uneven.json", UNEVEN, "text");
    let first = out.lines().next().unwrap();
    assert!(
        first.starts_with("equilibrium: NOT in equilibrium at theta = 0"),
        "{first}"
    );
    let json = check("uneven.json", UNEVEN, "json");
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(v["in_equilibrium"], false);
    let t = v["equilibrium_theta_deg"].as_f64().expect("theta*");
    assert!(first.contains("theta* = "), "{first}");
    // M changes sign across θ* (0.001 deg either side is far above the
    // root's tolerance and far inside the valid range of about ±2.3 deg).
    let (below, above) = (
        moment_at("uneven.json", UNEVEN, t - 1e-3),
        moment_at("uneven.json", UNEVEN, t + 1e-3),
    );
    assert!(below > 0.0 && above < 0.0, "M {below} .. {above} N*mm");
    // The verdicts about θ*: (5) fails about θ = 0 (M(0) > 0 makes M θ > 0
    // just above 0) and holds about θ*.
    assert!(out.contains("moment stability (5), M(theta)*theta < 0 over the valid range: fails"));
    assert!(
        out.contains("about theta*: moment stability (5) holds"),
        "{out}"
    );
    assert!(out.contains("K = -dM/dtheta = "), "{out}");
    assert!(out.contains("small-oscillation period"), "{out}");
    assert!(out.contains("(theta = 0 is not an equilibrium: see theta* below)"));
}

#[test]
fn a_verdict_within_rounding_says_at_the_boundary_with_its_bound() {
    // r − δ_r + h = 15 − 2 + 50 = 63 and l = 16 give L = 65 exactly, so
    // (r + h)/L = 1 and g of (43) is 0 at the end of (40): Lemma 1 sits on
    // its boundary.
    let scene = r#"{"finger": {"radius": 15, "k_r": 0.377, "k_phi": 0.166},
      "object": {"mass": 0.3, "height": 120.0, "width": 100.0},
      "contacts": [
        {"l": 16.0, "h": 50.0, "phi0_deg": 90, "delta_r0": 2, "delta_phi0_deg": 5},
        {"l": -16.0, "h": 50.0, "phi0_deg": 90, "delta_r0": 2, "delta_phi0_deg": -5}]}"#;
    let out = check("triangle.json", scene, "text");
    let line = out
        .lines()
        .find(|l| l.starts_with("Lemma 1 (41), contact 1"))
        .unwrap();
    assert!(
        line.contains(": at the boundary, within rounding (bound "),
        "{line}"
    );
}

/// Every key of a JSON value, at any depth.
fn keys(v: &serde_json::Value, out: &mut Vec<String>) {
    match v {
        serde_json::Value::Object(m) => {
            for (k, x) in m {
                out.push(k.clone());
                keys(x, out);
            }
        }
        serde_json::Value::Array(a) => a.iter().for_each(|x| keys(x, out)),
        _ => {}
    }
}

#[test]
fn check_json_names_every_angle_with_its_unit() {
    let mut ks = Vec::new();
    let v: serde_json::Value =
        serde_json::from_str(&check("uneven-keys.json", UNEVEN, "json")).unwrap();
    keys(&v, &mut ks);
    let v: serde_json::Value = serde_json::from_str(&success_stdout(&softgrasp(&[
        "check", "--preset", "ex1", "--format", "json",
    ])))
    .unwrap();
    keys(&v, &mut ks);
    for bare in ["theta", "at_theta", "gamma_m", "gamma_f", "phi", "beta"] {
        assert!(!ks.iter().any(|k| k == bare), "key {bare:?} without a unit");
    }
    for named in [
        "theta_rad",
        "at_theta_rad",
        "equilibrium_theta_deg",
        "beta_deg",
    ] {
        assert!(ks.iter().any(|k| k == named), "no key {named:?}");
    }
}

#[test]
fn a_range_end_at_a_left_face_contact_does_not_say_right_side() {
    // Example 1 ends at contact loss on both faces; contact 2 is on the left.
    let out = success_stdout(&softgrasp(&["check", "--preset", "ex1"]));
    let line = out
        .lines()
        .find(|l| l.starts_with("valid range of theta"))
        .unwrap();
    assert!(line.contains("contact 2: contact lost"), "{line}");
    assert!(!line.contains("right side"), "{line}");
}
