//! Replays every input of `tests/fuzz_corpus/` (the bugs the fuzzers found,
//! shrunk, and a selection of libFuzzer's interesting inputs) through the
//! checks of `fuzz_support`: no panic, one-line errors naming a field,
//! finite numbers from every parsed scene.

mod fuzz_support;

use std::path::PathBuf;

fn corpus() -> Vec<PathBuf> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/fuzz_corpus");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .expect("the corpus directory")
        .map(|e| e.expect("a corpus entry").path())
        .filter(|p| p.is_file())
        .collect();
    files.sort();
    files
}

#[test]
fn every_corpus_input_keeps_the_invariants() {
    let files = corpus();
    assert!(files.len() >= 14, "the corpus holds {} files", files.len());
    let mut failures = Vec::new();
    for p in &files {
        let bytes = std::fs::read(p).expect("a corpus file");
        // libFuzzer feeds bytes; the target skips what is not UTF-8, and so
        // does Scene::load (with an error naming --scene).
        let Ok(text) = std::str::from_utf8(&bytes) else {
            continue;
        };
        match std::panic::catch_unwind(|| fuzz_support::check_scene_text(text)) {
            Ok(Ok(_)) => {}
            Ok(Err(broken)) => failures.push(format!("{}: {broken}", p.display())),
            Err(_) => failures.push(format!("{}: panicked", p.display())),
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn the_bugs_found_by_fuzzing_stay_fixed() {
    use softgrasp_model::Scene;
    let read = |name: &str| {
        let p = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("tests/fuzz_corpus")
            .join(name);
        std::fs::read_to_string(p).expect(name)
    };
    // A grasp without any preload has no θ ≠ 0 in its range: (5) is not shown.
    let s = Scene::from_json(&read("bug-01-moment-stability-on-an-empty-range.json")).unwrap();
    let v = softgrasp_model::stability::moment_stability(s.grasp());
    assert!(!v.holds(), "{v:?}");
    // Blank, empty and control-character keys are named, on one line.
    for (file, field) in [
        ("bug-02-blank-unknown-key.json", r#""\t""#),
        ("bug-03-newline-in-unknown-key.json", r"contacts[0].\n"),
        ("bug-04-space-unknown-key.json", r#"" ""#),
        ("bug-05-empty-unknown-key.json", r#""""#),
    ] {
        let e = Scene::from_json(&read(file)).unwrap_err();
        assert_eq!(e.field, field, "{file}: {e}");
        assert!(!e.to_string().contains('\n'), "{file}: {e}");
    }
    // A preload within a few ulps of the radius: r_a(0) = r − δ_r(0) exactly,
    // and the shear state at θ = 0 is the preload.
    for file in [
        "bug-06-phi-nan-preload-near-radius.json",
        "bug-07-phi-inf-preload-near-radius.json",
        "bug-09-phi-inf-polygon-preload-near-radius.json",
        "bug-13-l-not-above-h-by-rounding.json",
    ] {
        let s = Scene::from_json(&read(file)).unwrap_or_else(|e| panic!("{file}: {e}"));
        for (c, setup) in s.grasp().contacts().iter().zip(&s.contacts) {
            let st = c.state(0.0);
            let r = setup.fingertip.radius;
            assert_eq!(st.r_a, r - setup.delta_r0, "{file}");
            let d = st.delta_phi.unwrap() - setup.delta_phi0;
            assert!(d.abs() <= 1e-15, "{file}: delta_phi(0) off by {d}");
        }
    }
    // φ(0) within rounding of 0: the shear force (or its torque) overflows;
    // a scene keeps φ(0) at least 1e-9 deg from the base.
    for (file, field) in [
        (
            "bug-10-world-torque-inf-subnormal-phi0.json",
            "contacts[1].phi0_deg",
        ),
        (
            "bug-11-moment-derivative-inf-phi0-near-0.json",
            "contacts[1].phi0_deg",
        ),
        (
            "bug-14-world-torque-overflow-phi0-near-0.json",
            "contacts[0].phi0_deg",
        ),
    ] {
        let e = Scene::from_json(&read(file)).unwrap_err();
        assert_eq!(e.field, field, "{file}: {e}");
    }
    // A radius that overflows r³ is outside the scene bounds.
    let e = Scene::from_json(&read("bug-12-f-phi-inf-huge-radius.json")).unwrap_err();
    assert_eq!(e.field, "finger.radius");
    // A subnormal mass gave a uniform inertia of 0; masses start at 1e-9 kg.
    let e = Scene::from_json(&read("bug-15-inertia-underflow-subnormal-mass.json")).unwrap_err();
    assert_eq!(e.field, "object.mass");
}
