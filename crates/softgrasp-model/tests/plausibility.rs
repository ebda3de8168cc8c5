//! Valid scenes that look like mistakes get warnings naming the field, its
//! value and why: a scene in metres, an angle in radians, a mass in grams,
//! a stiffness in Pa, a COM off the shape's centroid, no preload, a contact
//! patch over a vertex. The paper's examples get none.

use softgrasp_model::plausibility::scene_warnings;
use softgrasp_model::{PRESETS, Scene, Warning};

fn ex1_with(from: &str, to: &str) -> Scene {
    let text = PRESETS[0].1;
    assert!(text.contains(from), "{from}");
    Scene::from_json(&text.replace(from, to)).unwrap()
}

fn fields(w: &[Warning]) -> Vec<&str> {
    w.iter().map(|w| w.field.as_str()).collect()
}

#[test]
fn the_papers_examples_raise_no_warning() {
    for (name, _) in PRESETS {
        let w = scene_warnings(&Scene::preset(name).unwrap());
        assert!(w.is_empty(), "{name}: {w:?}");
    }
}

#[test]
fn a_scene_in_metres_is_flagged_in_its_lengths() {
    let s = Scene::from_json(
        r#"{"finger": {"radius": 0.01, "k_r": 0.377, "k_phi": 0.166},
  "object": {"mass": 0.3, "height": 0.12, "width": 0.1},
  "contacts": [
    {"l": 0.05, "h": 0.05, "phi0_deg": 90.0, "delta_r0": 0.002, "delta_phi0_deg": 10.0},
    {"l": -0.05, "h": 0.05, "phi0_deg": 90.0, "delta_r0": 0.002, "delta_phi0_deg": -10.0}
  ]}"#,
    )
    .unwrap();
    let w = scene_warnings(&s);
    let f = fields(&w);
    for want in [
        "object size",
        "contacts[0].finger.radius",
        "contacts[0].h",
        "contacts[1].l",
    ] {
        assert!(f.contains(&want), "{want} in {f:?}");
    }
    assert!(w[0].why.contains("mm"), "{}", w[0]);
}

#[test]
fn an_angle_typed_in_radians_is_flagged() {
    let s = ex1_with(
        r#""phi0_deg": 90.0, "delta_r0": 2.0, "delta_phi0_deg": 10.0"#,
        r#""phi0_deg": 1.5708, "delta_r0": 2.0, "delta_phi0_deg": 10.0"#,
    );
    let w = scene_warnings(&s);
    assert_eq!(fields(&w), vec!["contacts[0].phi0_deg"], "{w:?}");
    // The value typed, π/2 to four decimals, as the warning carries it.
    let typed: f64 = "1.5708".parse().unwrap();
    assert!((w[0].value - typed).abs() < 1e-12);
    assert!(w[0].why.contains("pi/2"), "{}", w[0]);
}

#[test]
fn a_mass_in_grams_and_a_stiffness_in_pascal_are_flagged() {
    let s = ex1_with(r#""mass": 0.3"#, r#""mass": 300"#);
    let w = scene_warnings(&s);
    assert_eq!(fields(&w), vec!["object.mass"], "{w:?}");
    assert!(w[0].why.contains("not g"), "{}", w[0]);
    // Just inside the bounds nothing is said: a 100 kg object, a gram.
    for m in ["100", "0.001"] {
        let w = scene_warnings(&ex1_with(r#""mass": 0.3"#, &format!(r#""mass": {m}"#)));
        assert!(w.is_empty(), "{m}: {w:?}");
    }
    // k_r and k_phi of ex1 typed in Pa (N/m^2): 1e6 times N/mm^2.
    let s = ex1_with(
        r#""k_r": 0.377, "k_phi": 0.166"#,
        r#""k_r": 377000, "k_phi": 166000"#,
    );
    let w = scene_warnings(&s);
    assert_eq!(
        fields(&w),
        vec![
            "contacts[0].finger.k_r",
            "contacts[0].finger.k_phi",
            "contacts[1].finger.k_r",
            "contacts[1].finger.k_phi"
        ],
        "{w:?}"
    );
    assert!(w[0].why.contains("Pa"), "{}", w[0]);
}

#[test]
fn a_gravity_direction_in_radians_is_flagged_and_minus_ninety_degrees_is_not() {
    use softgrasp_model::plausibility::angle_warning;
    // -pi/2 as a user types it, to four decimals.
    let typed: f64 = "-1.5708".parse().unwrap();
    let w = angle_warning("--gravity-deg", typed).expect("-pi/2 in radians");
    assert_eq!(w.field, "--gravity-deg");
    assert!(w.why.contains("pi/2"), "{w}");
    assert!(angle_warning("--gravity-deg", -90.0).is_none());
    assert!(angle_warning("--gravity-deg", 0.0).is_none());
}

#[test]
fn no_preload_is_flagged() {
    let s = ex1_with(
        r#""delta_r0": 2.0, "delta_phi0_deg": -10.0"#,
        r#""delta_r0": 0.0, "delta_phi0_deg": -10.0"#,
    );
    let w = scene_warnings(&s);
    assert_eq!(fields(&w), vec!["contacts[1].delta_r0"], "{w:?}");
}

#[test]
fn a_contact_patch_over_the_end_of_its_face_is_flagged() {
    // Face spans (-60, 60) mm; at l = 58 the patch of half width
    // √(2 r δ_r − δ_r²) = √(2·10·2 − 4) = 6 mm reaches 4 mm past the vertex.
    let s = ex1_with(r#""l": 50.0, "h": 50.0"#, r#""l": 58.0, "h": 50.0"#);
    let w = scene_warnings(&s);
    assert_eq!(fields(&w), vec!["contacts[0].l"], "{w:?}");
    assert!(w[0].why.contains("half width 6 mm"), "{}", w[0]);
    // 6 mm of room is enough.
    let s = ex1_with(r#""l": 50.0, "h": 50.0"#, r#""l": 54.0, "h": 50.0"#);
    assert!(scene_warnings(&s).is_empty());
}

#[test]
fn a_com_off_the_shapes_centroid_is_flagged_unless_the_inertia_is_given() {
    // A 100 x 120 box whose centroid is at (10, 0) mm.
    let text = |inertia: &str| {
        format!(
            r#"{{"finger": {{"radius": 10.0, "k_r": 0.377, "k_phi": 0.166}},
  "object": {{"mass": 0.3, "polygon": [[60, -60], [60, 60], [-40, 60], [-40, -60]]{inertia}}},
  "contacts": [
    {{"l": 50.0, "h": 60.0, "phi0_deg": 90.0, "delta_r0": 2.0, "delta_phi0_deg": 10.0}},
    {{"l": -50.0, "h": 40.0, "phi0_deg": 90.0, "delta_r0": 2.0, "delta_phi0_deg": -10.0}}
  ]}}"#
        )
    };
    let w = scene_warnings(&Scene::from_json(&text("")).unwrap());
    assert_eq!(fields(&w), vec!["object.polygon"], "{w:?}");
    assert!((w[0].value - 10.0).abs() < 1e-12, "{}", w[0]);
    let w = scene_warnings(&Scene::from_json(&text(r#", "inertia": 600"#)).unwrap());
    assert!(w.is_empty(), "{w:?}");
}
