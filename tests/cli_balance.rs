//! `softgrasp balance` writes a scene whose preloads make (15)–(16) hold
//! with the weight, and `softgrasp paper` reports the balanced examples.
//! The residuals are recomputed here from (13)–(14) and the balance of
//! forces and moments at θ = 0 (crates/softgrasp-model/src/balance.rs, "The
//! equations"), not read from the command's own output.

mod support;

use std::f64::consts::PI;
use support::{scratch_dir, scratch_file, softgrasp, success_stdout};

/// g the command uses by default [m/s²] (the model's standard gravity).
const G: f64 = 9.806_65;

/// An asymmetric two-contact grasp: the contacts at different heights, the
/// second with its own fingertip.
const UNEVEN: &str = r#"{"name": "uneven", "finger": {"radius": 10.0, "k_r": 0.377, "k_phi": 0.166},
  "object": {"mass": 0.3, "height": 120.0, "width": 100.0},
  "contacts": [
    {"face_deg": 0, "l": 30.0, "h": 50.0, "phi0_deg": 90.0, "delta_r0": 2.0, "delta_phi0_deg": 10.0},
    {"face_deg": 180, "l": -10.0, "h": 50.0, "phi0_deg": 80.0, "delta_r0": 1.5, "delta_phi0_deg": -4.0,
     "finger": {"radius": 12.0, "k_r": 0.3, "k_phi": 0.2}}
  ]}"#;

/// Three fingers: left, right and one from below.
const THREE: &str = r#"{"name": "three", "finger": {"radius": 10.0, "k_r": 0.377, "k_phi": 0.166},
  "object": {"mass": 0.3, "height": 120.0, "width": 100.0},
  "contacts": [
    {"face_deg": 0, "l": 50.0, "h": 50.0, "phi0_deg": 90.0, "delta_r0": 2.0, "delta_phi0_deg": 10.0},
    {"face_deg": 180, "l": -50.0, "h": 50.0, "phi0_deg": 90.0, "delta_r0": 2.0, "delta_phi0_deg": -10.0},
    {"face_deg": 270, "l": 0.0, "h": 60.0, "phi0_deg": 90.0, "delta_r0": 1.0, "delta_phi0_deg": 0.0}
  ]}"#;

/// Net force [N] (with the weight along −y) and moment [N·mm] of a scene
/// file at θ = 0, from (13), (14) and p_i × f_i = l F_r − h F_φ.
fn residual(scene: &serde_json::Value) -> (f64, f64, f64) {
    let shared = &scene["finger"];
    let (mut fx, mut fy, mut m) = (0.0, -scene["object"]["mass"].as_f64().unwrap() * G, 0.0);
    for c in scene["contacts"].as_array().unwrap() {
        let tip = if c["finger"].is_object() {
            &c["finger"]
        } else {
            shared
        };
        let f = |v: &serde_json::Value, k: &str| v[k].as_f64().unwrap();
        let (r, k_r, k_phi) = (f(tip, "radius"), f(tip, "k_r"), f(tip, "k_phi"));
        let (l, h, dr) = (f(c, "l"), f(c, "h"), f(c, "delta_r0"));
        let (phi, dphi) = (
            f(c, "phi0_deg").to_radians(),
            f(c, "delta_phi0_deg").to_radians(),
        );
        let a = f(c, "face_deg").to_radians();
        let f_r = k_r * PI * dr * dr;
        let f_phi = 2.0 / 3.0 * k_phi * PI * r.powi(3) * dphi / (phi * (PI - phi) * (r - dr));
        let (n, t) = ((a.cos(), a.sin()), (-a.sin(), a.cos()));
        fx += -f_r * n.0 - f_phi * t.0;
        fy += -f_r * n.1 - f_phi * t.1;
        m += l * f_r - h * f_phi;
    }
    (fx, fy, m)
}

/// Balances `scene`, checks the written file reads back and balances to
/// 1e-9 N and 1e-9 N·mm, and returns the command's stdout.
fn balance_and_recheck(name: &str, scene: &str) -> String {
    let input = scratch_file("cli_balance", &format!("{name}.json"), scene.as_bytes());
    let out_path = scratch_dir("cli_balance").join(format!("{name}_balanced.json"));
    let text = success_stdout(&softgrasp(&[
        "balance",
        "--scene",
        input.to_str().unwrap(),
        "--out",
        out_path.to_str().unwrap(),
    ]));
    let written: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out_path).unwrap()).unwrap();
    let given: serde_json::Value = serde_json::from_str(scene).unwrap();
    let (fx, fy, m) = residual(&written);
    // The given preloads leave a residual far above the bound, so the test
    // can fail; the balanced ones carry only rounding: forces of a few N
    // summed with a few ulps each, moments of arm ~50 mm times that.
    let (gx, gy, gm) = residual(&given);
    assert!(
        gx.hypot(gy) > 1.0 || gm.abs() > 1.0,
        "the input balances already"
    );
    assert!(fx.hypot(fy) < 1e-9, "force ({fx}, {fy}) N");
    assert!(m.abs() < 1e-9, "moment {m} N*mm");
    // The grip stays as given.
    assert_eq!(
        written["contacts"][0]["delta_r0"],
        given["contacts"][0]["delta_r0"]
    );
    // check reads the file back and finds it in equilibrium at θ = 0.
    let check = success_stdout(&softgrasp(&[
        "check",
        "--scene",
        out_path.to_str().unwrap(),
    ]));
    assert!(
        check.starts_with("equilibrium: in moment equilibrium at theta = 0"),
        "{check}"
    );
    assert!(
        check.contains("the contact forces balance the weight"),
        "{check}"
    );
    text
}

#[test]
fn balance_solves_an_asymmetric_two_contact_grasp_exactly() {
    let text = balance_and_recheck("uneven", UNEVEN);
    assert!(text.contains("residual: force ("), "{text}");
    assert!(text.contains("N*mm"), "{text}");
    assert!(text.contains("the one exact solution"), "{text}");
}

#[test]
fn balance_of_three_contacts_is_the_least_change_and_says_in_which_norm() {
    let text = balance_and_recheck("three", THREE);
    assert!(text.contains("least change"), "{text}");
    assert!(text.contains("Euclidean norm"), "{text}");
}

#[test]
fn balance_reads_a_preset_and_the_gravity_direction() {
    // Gravity along +x (0 deg) at 1 m/s^2 pulls the object toward contact 1
    // (right face), which then pushes harder by m g = 0.3 N than contact 2;
    // contact 1's grip is kept, so contact 2's preload drops.
    let out_path = scratch_dir("cli_balance").join("ex1_gx.json");
    success_stdout(&softgrasp(&[
        "balance",
        "--preset",
        "ex1",
        "--g",
        "1",
        "--gravity-deg",
        "0",
        "--out",
        out_path.to_str().unwrap(),
    ]));
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out_path).unwrap()).unwrap();
    let dr = |i: usize| v["contacts"][i]["delta_r0"].as_f64().unwrap();
    let k_r = 0.377;
    let (f1, f2) = (k_r * PI * dr(0).powi(2), k_r * PI * dr(1).powi(2));
    // F_r,1 − F_r,2 = m g to the rounding of a square root and a square of
    // numbers near 5 N (a few ulps, ~1e-15 N), well inside 1e-12 N.
    assert!((f1 - f2 - 0.3).abs() < 1e-12, "{f1} {f2}");
}

#[test]
fn paper_reports_the_balanced_examples_and_how_their_verdicts_change() {
    let dir = scratch_dir("cli_balance_paper");
    success_stdout(&softgrasp(&["paper", "--out", dir.to_str().unwrap()]));
    let report = std::fs::read_to_string(dir.join("report.md")).unwrap();
    let at = report
        .find("## The examples with balanced preloads")
        .expect("the section");
    let section = &report[at..];
    for name in ["example-1", "example-2", "example-3"] {
        assert!(section.contains(&format!("### {name}")), "{name}");
    }
    assert!(section.contains("| quantity | printed | balanced | changes |"));
    // Example 3's printed forces fail Theorem 1 (9); balanced, its shear
    // preloads turn sign and (9) holds: the table must say it changes.
    assert!(
        section.contains("| Theorem 1 (9), hard finger | fails | holds | yes |"),
        "{section}"
    );
}
