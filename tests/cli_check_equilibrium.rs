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

/// A symmetric grasp whose (51) factor has its minimum over the range at
/// θ = 0 and that minimum 0: at φ(0) = 90° the factor at 0 is
/// (π²/4)(h − l δ_φ(0)), zero for δ_φ(0) = h/l rad, and its slope at 0
/// vanishes for l² = b (2b + w r_a) / w with b = r_a + h, w = π²/4 (the
/// model's `verdict_rounding` tests derive it). r_a(0) = 10 − 2 = 8 mm,
/// h = 50 mm; `mu` = h/|l| rounded to 17 digits, so that (12) sits on its
/// boundary as well. Returns the scene and its δ_φ(0) of contact 1 [deg].
fn theorem2_boundary_scene() -> (String, f64) {
    let (h, r_a0) = (50.0f64, 8.0f64);
    let (b, w) = (r_a0 + h, std::f64::consts::PI.powi(2) / 4.0);
    let l = (b * (2.0 * b + w * r_a0) / w).sqrt();
    let d = (h / l).to_degrees();
    let mu = h / l;
    let json = format!(
        r#"{{"finger": {{"radius": 10, "k_r": 0.377, "k_phi": 0.166}},
      "object": {{"mass": 0.3, "height": 140.0, "width": 100.0}},
      "contacts": [
        {{"l": {l:?}, "h": 50.0, "phi0_deg": 90, "delta_r0": 2, "delta_phi0_deg": {d:?}, "mu": {mu:?}}},
        {{"l": {:?}, "h": 50.0, "phi0_deg": 90, "delta_r0": 2, "delta_phi0_deg": {:?}, "mu": {mu:?}}}]}}"#,
        -l, -d
    );
    (json, d)
}

#[test]
fn theorem2_within_rounding_says_at_the_boundary_with_its_bound_in_text_and_json() {
    let (scene, _) = theorem2_boundary_scene();
    let out = check("theorem2-boundary.json", &scene, "text");
    let v: serde_json::Value =
        serde_json::from_str(&check("theorem2-boundary.json", &scene, "json")).unwrap();
    let rep = &v["report"];
    // The bound the model gives for (51)'s factor at θ = 0, where its
    // minimum is: the JSON carries it to the last digit, the text to 3.
    let model = softgrasp_model::Scene::from_json(&scene).unwrap();
    for (i, c) in model.grasp().contacts().iter().enumerate() {
        let want =
            softgrasp_model::stability::theorem2_lhs_rounding_bound(c, &c.state(0.0)).unwrap();
        let t2 = &rep["theorem2_condition"][i];
        assert_eq!(t2["verdict"], "at_boundary", "{t2}");
        assert_eq!(t2["evidence"]["at_theta_rad"], 0.0, "{t2}");
        // serde_json's default reader may land one ulp off the 17 digits.
        let got = t2["rounding_bound"].as_f64().unwrap();
        assert!(
            (got - want).abs() <= 2.0 * f64::EPSILON * want,
            "{t2}: {want}"
        );
        let min = t2["evidence"]["min_lhs"].as_f64().unwrap();
        assert!(min.abs() <= want, "{min} beyond {want}");
        let line = out
            .lines()
            .find(|l| l.starts_with(&format!("Theorem 2 condition (51), contact {}", i + 1)))
            .unwrap();
        assert!(
            line.contains(&format!(
                ": at the boundary, within rounding (bound {want:.2e}) over the valid range"
            )),
            "{line}"
        );
        // (12): μ = h/|l| to the last digit.
        let c12 = &rep["condition12"][i];
        assert_eq!(c12["verdict"], "at_boundary", "{c12}");
        assert!(c12["rounding_bound"].as_f64().unwrap() > 0.0, "{c12}");
    }
    assert_eq!(rep["theorem2_applies"], false);
    assert_eq!(rep["theorem2_at_boundary"], true);
    let line = out.lines().find(|l| l.starts_with("Theorem 2: ")).unwrap();
    assert!(
        line.starts_with("Theorem 2: at the boundary, within rounding ("),
        "{line}"
    );
    let line = out
        .lines()
        .find(|l| l.starts_with("hard finger (12), contact 1"))
        .unwrap();
    assert!(
        line.contains("at the boundary, within rounding (bound "),
        "{line}"
    );
}

#[test]
fn theorem2_clearly_off_its_boundary_still_fails_or_holds() {
    // δ_φ(0) 1e-6° (1.7e-8 rad) from h/l rad moves the factor at 0 by
    // (π²/4) l 1.7e-8 = 2.4e-6 rad²·mm, about a million times its bound.
    let (scene, d) = theorem2_boundary_scene();
    for (shift, word, applies) in [
        (1e-6, "fails", "does not apply"),
        (-1e-6, "holds", "applies"),
    ] {
        // Both contacts, the mirror's "-d" becoming "-(d + shift)": the
        // grasp stays symmetric, so M(0) = 0 still.
        let moved = scene.replace(&format!("{d:?}"), &format!("{:?}", d + shift));
        assert_ne!(moved, scene);
        let out = check(&format!("theorem2-off-{word}.json"), &moved, "text");
        let line = out
            .lines()
            .find(|l| l.starts_with("Theorem 2 condition (51), contact 1"))
            .unwrap();
        assert!(
            line.contains(&format!(": {word} over the valid range")),
            "{line}"
        );
        let line = out.lines().find(|l| l.starts_with("Theorem 2: ")).unwrap();
        assert!(line.starts_with(&format!("Theorem 2: {applies}")), "{line}");
    }
}

#[test]
fn hard_finger_verdicts_within_rounding_say_at_the_boundary_with_their_bound() {
    // Example 1's geometry with the shear that makes p_i.f_i = −h F_r − l F_φ
    // vanish at each contact: F_φ = −(h/l) F_r, so by (14)
    // δ_φ(0) = −(h/l) F_r w r_a / ((2/3) k_φ π r³), w = π²/4, r_a = 8 mm.
    let pi = std::f64::consts::PI;
    let f_r = 0.377 * pi * 4.0;
    let d = (-f_r * (pi * pi / 4.0) * 8.0 / (2.0 / 3.0 * 0.166 * pi * 1000.0)).to_degrees();
    let scene = format!(
        r#"{{"finger": {{"radius": 10, "k_r": 0.377, "k_phi": 0.166}},
      "object": {{"mass": 0.3, "height": 120.0, "width": 100.0}},
      "contacts": [
        {{"l": 50.0, "h": 50.0, "phi0_deg": 90, "delta_r0": 2, "delta_phi0_deg": {d:?}}},
        {{"l": -50.0, "h": 50.0, "phi0_deg": 90, "delta_r0": 2, "delta_phi0_deg": {:?}}}]}}"#,
        -d
    );
    let out = check("hard-boundary.json", &scene, "text");
    for start in [
        "hard finger, the theta = 0 forces held invariant: Theorem 1 (9) at the boundary, within rounding (bound ",
        "hard finger (10), p_i.f_i > 0 at every contact: at the boundary, within rounding (bound ",
    ] {
        assert!(out.lines().any(|l| l.starts_with(start)), "{start}\n{out}");
    }
    let v: serde_json::Value =
        serde_json::from_str(&check("hard-boundary.json", &scene, "json")).unwrap();
    for key in ["theorem1", "condition10"] {
        let r = &v["report"][key];
        assert_eq!(r["verdict"], "at_boundary", "{r}");
        // Rounding-sized against terms of ~240 N·mm.
        let b = r["rounding_bound"].as_f64().unwrap();
        assert!(b > 0.0 && b < 1e-9, "{r}");
    }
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
