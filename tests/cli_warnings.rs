//! Results outside the model's validity and implausible input are warned
//! about on standard error, one `warning:` line each, without changing the
//! exit code or standard output; `fit` needs the fingertip radius and
//! reports standard errors; `template` prints a scene that reads back.

mod support;

use std::process::Output;
use support::{scratch_file, softgrasp, success_stdout};

/// Example 1 as a scene file, with `from` replaced by `to`.
fn ex1(from: &str, to: &str) -> String {
    let base = r#"{"finger": {"radius": 10.0, "k_r": 0.377, "k_phi": 0.166}, "object": {"mass": 0.3, "height": 120.0, "width": 100.0}, "contacts": [{"l": 50.0, "h": 50.0, "phi0_deg": 90.0, "delta_r0": 2.0, "delta_phi0_deg": 10.0}, {"l": -50.0, "h": 50.0, "phi0_deg": 90.0, "delta_r0": 2.0, "delta_phi0_deg": -10.0}]}"#;
    assert_eq!(base.matches(from).count(), 1, "{from}");
    base.replacen(from, to, 1)
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// The warning lines of a run that must have succeeded; every stderr line
/// must be a warning.
fn warnings(out: &Output) -> Vec<String> {
    success_stdout(out);
    let err = stderr(out);
    for l in err.lines() {
        assert!(l.starts_with("warning: "), "not a warning line: {l:?}");
    }
    err.lines().map(str::to_string).collect()
}

/// Whether a warning line contains `needle`.
fn has(w: &[String], needle: &str) -> bool {
    w.iter().any(|l| l.contains(needle))
}

fn scene_file(name: &str, json: &str) -> String {
    scratch_file("cli_warnings", name, json.as_bytes())
        .to_str()
        .unwrap()
        .to_string()
}

#[test]
fn the_paper_examples_raise_no_warning() {
    for p in ["ex1", "ex2", "ex3"] {
        let w = warnings(&softgrasp(&["check", "--preset", p]));
        assert!(w.is_empty(), "{p}: {w:?}");
    }
}

#[test]
fn a_release_beyond_the_valid_range_warns_of_the_range_and_the_energy_drift() {
    // Example 1 released at 20 rad/s swings to about 4.6 deg, past its valid
    // range of ±2.35 deg, with an energy drift of about 27 %.
    let out = softgrasp(&[
        "simulate",
        "--preset",
        "ex1",
        "--mode",
        "release",
        "--omega0",
        "20",
        "--duration",
        "0.1",
    ]);
    let w = warnings(&out);
    assert!(has(&w, "outside the valid range"), "{w:?}");
    assert!(has(&w, "energy drift"), "{w:?}");
    // A gentle release stays within both.
    let calm = softgrasp(&[
        "simulate",
        "--preset",
        "ex1",
        "--mode",
        "release",
        "--omega0",
        "0.5",
        "--duration",
        "0.05",
    ]);
    assert!(warnings(&calm).is_empty(), "{}", stderr(&calm));
}

#[test]
fn a_step_too_coarse_for_the_stiffness_warns() {
    // A 10 g object: I = m (w² + h²)/12 = 20.3 kg mm², K ≈ 3.3e4 N mm/rad,
    // ω = √(K 1000 / I) ≈ 1.3e3 rad/s, so ω dt ≈ 1.3 at dt = 1 ms (> 0.5)
    // and ≈ 0.013 at dt = 10 µs.
    let light = scene_file("light.json", &ex1(r#""mass": 0.3"#, r#""mass": 0.01"#));
    let run = |dt: &str| {
        softgrasp(&[
            "simulate",
            "--scene",
            &light,
            "--mode",
            "release",
            "--omega0",
            "0.1",
            "--duration",
            "0.005",
            "--dt",
            dt,
        ])
    };
    let coarse = warnings(&run("1e-3"));
    assert!(
        coarse
            .iter()
            .any(|l| l.starts_with("warning: --dt = 0.001: omega dt")),
        "{coarse:?}"
    );
    let fine = warnings(&run("1e-5"));
    assert!(!fine.iter().any(|l| l.contains("omega dt")), "{fine:?}");
}

#[test]
fn a_sweep_past_the_valid_range_warns_and_keeps_its_table() {
    let out = softgrasp(&["sweep", "--preset", "ex1", "--theta-deg", "-10:10:1"]);
    let w = warnings(&out);
    assert!(has(&w, "outside the valid range"), "{w:?}");
    let inside = softgrasp(&["sweep", "--preset", "ex1", "--theta-deg", "-2:2:1"]);
    assert!(warnings(&inside).is_empty());
    // The table is the same with or without the warning.
    assert_eq!(
        success_stdout(&out).lines().count(),
        22,
        "header and 21 rows"
    );
}

#[test]
fn a_simulated_sweep_past_the_valid_range_warns() {
    let out = softgrasp(&[
        "simulate",
        "--preset",
        "ex1",
        "--mode",
        "sweep",
        "--theta-deg",
        "0:4:2",
    ]);
    let w = warnings(&out);
    assert!(has(&w, "outside the valid range"), "{w:?}");
}

#[test]
fn a_friction_cone_violated_within_a_sweep_warns_for_the_contact_with_mu() {
    // With mu = 1 at contact 2, (1) holds at θ = 0 (|F_φ| = 3.07 N <
    // F_r = 4.74 N) but F_r falls toward contact loss at the range's end
    // while F_φ grows, so the cone fails inside the range.
    let s = scene_file(
        "mu.json",
        &ex1(
            r#""delta_phi0_deg": -10.0"#,
            r#""delta_phi0_deg": -10.0, "mu": 1.0"#,
        ),
    );
    let at_zero = softgrasp(&["sweep", "--scene", &s, "--theta-deg", "0:0:1"]);
    assert!(warnings(&at_zero).is_empty(), "{}", stderr(&at_zero));
    let out = softgrasp(&["sweep", "--scene", &s, "--theta-deg", "-2.3:2.3:0.1"]);
    let w = warnings(&out);
    assert!(
        w.iter().any(
            |l| l.starts_with("warning: contacts[1].mu = 1: the friction cone (1) is violated")
        ),
        "{w:?}"
    );
}

#[test]
fn a_scene_in_metres_warns_for_every_command_that_reads_it() {
    let m = scene_file(
        "metres.json",
        r#"{"finger": {"radius": 0.01, "k_r": 0.377, "k_phi": 0.166}, "object": {"mass": 0.3, "height": 0.12, "width": 0.1}, "contacts": [{"l": 0.05, "h": 0.05, "phi0_deg": 90.0, "delta_r0": 0.002, "delta_phi0_deg": 10.0}, {"l": -0.05, "h": 0.05, "phi0_deg": 90.0, "delta_r0": 0.002, "delta_phi0_deg": -10.0}]}"#,
    );
    for args in [
        vec!["check", "--scene", &m],
        vec!["sweep", "--scene", &m, "--theta-deg", "0:0:1"],
    ] {
        let w = warnings(&softgrasp(&args));
        assert!(
            w.iter().any(|l| l.contains("contacts[0].h = 0.05")),
            "{args:?}: {w:?}"
        );
    }
}

/// Noise-free samples of (13)–(14) with k_r = 0.377, k_φ = 0.166 N/mm² and
/// r = 10 mm, lengths scaled by `scale` (1 for mm, 1e-3 for data in metres).
fn fit_csv(scale: f64) -> String {
    let (k_r, k_phi, r) = (0.377f64, 0.166f64, 10.0f64);
    let pi = std::f64::consts::PI;
    let mut csv = String::from("delta_r,phi_deg,delta_phi_deg,F_r,F_phi\n");
    for (dr, phi_deg, dphi_deg, noise) in [
        (1.0, 90.0, 5.0, 1.01),
        (2.0, 80.0, -8.0, 0.99),
        (3.0, 70.0, 12.0, 1.005),
        (1.5, 60.0, 3.0, 0.995),
    ] {
        let (phi, dphi): (f64, f64) = (f64::to_radians(phi_deg), f64::to_radians(dphi_deg));
        let f_r = noise * k_r * pi * dr * dr;
        let f_phi =
            noise * 2.0 / 3.0 * k_phi * pi * r.powi(3) * dphi / (phi * (pi - phi) * (r - dr));
        csv.push_str(&format!(
            "{},{phi_deg},{dphi_deg},{f_r:e},{f_phi:e}\n",
            dr * scale
        ));
    }
    csv
}

#[test]
fn fit_prints_standard_errors_and_takes_the_radius_from_a_scene() {
    let data = scratch_file("cli_warnings", "fit.csv", fit_csv(1.0).as_bytes());
    let data = data.to_str().unwrap();
    let text = success_stdout(&softgrasp(&["fit", "--data", data, "--radius", "10"]));
    assert_eq!(text.matches("standard error").count(), 2, "{text}");
    let json = success_stdout(&softgrasp(&[
        "fit", "--data", data, "--radius", "10", "--format", "json",
    ]));
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    // ±1 % noise on the forces: a standard error that is positive and
    // small against the coefficient.
    for part in ["radial", "shear"] {
        let (k, se) = (
            v[part]["k"].as_f64().unwrap(),
            v[part]["std_error"].as_f64().unwrap(),
        );
        assert!(se > 0.0 && se < 0.05 * k, "{part}: {k} ± {se}");
    }
    // The radius from a scene (example 1's fingertips are 10 mm) gives the
    // same fit.
    let ex1 = scene_file("ex1.json", &ex1(r#""mass": 0.3"#, r#""mass": 0.3"#));
    let from_scene = success_stdout(&softgrasp(&[
        "fit", "--data", data, "--scene", &ex1, "--format", "json",
    ]));
    assert_eq!(from_scene, json);
}

#[test]
fn fit_of_data_in_metres_warns_of_an_implausible_stiffness() {
    let data = scratch_file("cli_warnings", "fit_m.csv", fit_csv(1e-3).as_bytes());
    let out = softgrasp(&["fit", "--data", data.to_str().unwrap(), "--radius", "0.01"]);
    let w = warnings(&out);
    assert!(w.iter().any(|l| l.starts_with("warning: k_r = ")), "{w:?}");
}

#[test]
fn the_template_reads_back_and_checks_and_explains_every_field() {
    let t = success_stdout(&softgrasp(&["template"]));
    for field in [
        "\"name\"",
        "\"finger\"",
        "\"radius\"",
        "\"k_r\"",
        "\"k_phi\"",
        "\"mass\"",
        "\"height\"",
        "\"width\"",
        "\"polygon\"",
        "\"inertia\"",
        "\"face_deg\"",
        "\"face\"",
        "\"l\"",
        "\"h\"",
        "\"phi0_deg\"",
        "\"delta_r0\"",
        "\"delta_phi0_deg\"",
        "\"mu\"",
    ] {
        assert!(t.contains(field), "template lacks {field}");
    }
    for unit in ["[mm]", "[kg]", "[N/mm^2]", "[deg]", "[kg*mm^2]"] {
        assert!(t.contains(unit), "template lacks the unit {unit}");
    }
    let p = scene_file("template.json", &t);
    let check = softgrasp(&["check", "--scene", &p]);
    assert!(warnings(&check).is_empty(), "{}", stderr(&check));
    assert!(success_stdout(&check).contains("scene my-grasp: 2 contact(s)"));
}

#[test]
fn each_plausibility_warning_of_the_model_reaches_standard_error() {
    let com_off = r#"{"finger": {"radius": 10.0, "k_r": 0.377, "k_phi": 0.166}, "object": {"mass": 0.3, "polygon": [[60, -60], [60, 60], [-50, 60], [-50, -60]]}, "contacts": [{"l": 50.0, "phi0_deg": 90.0, "delta_r0": 2.0, "delta_phi0_deg": 10.0}, {"l": -50.0, "phi0_deg": 90.0, "delta_r0": 2.0, "delta_phi0_deg": -10.0}]}"#;
    for (file, json, field) in [
        // φ(0) typed in radians: π/2 to four decimals.
        (
            "radians.json",
            ex1(
                r#""phi0_deg": 90.0, "delta_r0": 2.0, "delta_phi0_deg": 10.0"#,
                r#""phi0_deg": 1.5708, "delta_r0": 2.0, "delta_phi0_deg": 10.0"#,
            ),
            "warning: contacts[0].phi0_deg = ",
        ),
        // No radial preload at contact 2.
        (
            "no_preload.json",
            ex1(
                r#""delta_r0": 2.0, "delta_phi0_deg": -10.0"#,
                r#""delta_r0": 0, "delta_phi0_deg": -10.0"#,
            ),
            "warning: contacts[1].delta_r0 = 0",
        ),
        // l = 59.5 mm on a face that ends at 60 mm: the patch of half width
        // √(2 r δ_r − δ_r²) = 6 mm hangs over the vertex.
        (
            "over_vertex.json",
            ex1(r#""l": 50.0"#, r#""l": 59.5"#),
            "warning: contacts[0].l = 59.5",
        ),
        // A polygon whose centroid is 5 mm right of the COM.
        (
            "com_off.json",
            com_off.to_string(),
            "warning: object.polygon = ",
        ),
    ] {
        let p = scene_file(file, &json);
        let w = warnings(&softgrasp(&["check", "--scene", &p]));
        assert!(w.iter().any(|l| l.starts_with(field)), "{file}: {w:?}");
    }
}
