//! Checks that every kind of bad scene file is rejected with an error that
//! names the offending field (and, where useful, shows the value and what is
//! allowed), on a single line.

use softgrasp_model::Scene;

/// Example 1 with a marker per field, so each row edits one thing.
const BASE: &str = r#"{
  "name": "base",
  "finger": {"radius": 10.0, "k_r": 0.377, "k_phi": 0.166},
  "object": {"mass": 0.3, "height": 120.0, "width": 100.0},
  "contacts": [
    {"l": 50.0, "h": 50.0, "phi0_deg": 90.0, "delta_r0": 2.0, "delta_phi0_deg": 10.0},
    {"l": -50.0, "h": 50.0, "phi0_deg": 90.0, "delta_r0": 2.0, "delta_phi0_deg": -10.0}
  ]
}"#;

const C0: &str =
    r#"{"l": 50.0, "h": 50.0, "phi0_deg": 90.0, "delta_r0": 2.0, "delta_phi0_deg": 10.0}"#;
const C1: &str =
    r#"{"l": -50.0, "h": 50.0, "phi0_deg": 90.0, "delta_r0": 2.0, "delta_phi0_deg": -10.0}"#;
const FINGER: &str = r#""finger": {"radius": 10.0, "k_r": 0.377, "k_phi": 0.166}"#;
const OBJECT: &str = r#""object": {"mass": 0.3, "height": 120.0, "width": 100.0}"#;

/// BASE with `from` replaced by `to` (which must occur exactly once).
fn edit(from: &str, to: &str) -> String {
    assert_eq!(BASE.matches(from).count(), 1, "{from}");
    BASE.replacen(from, to, 1)
}

/// Contact 0 with `from` replaced by `to`.
fn edit_c0(from: &str, to: &str) -> String {
    assert_eq!(C0.matches(from).count(), 1, "{from}");
    edit(C0, &C0.replacen(from, to, 1))
}

/// The object replaced by `object` (its inner fields).
fn with_object(object: &str) -> String {
    edit(OBJECT, &format!(r#""object": {{{object}}}"#))
}

/// A scene with the given object fields and contact list.
fn scene(object: &str, contacts: &[&str]) -> String {
    format!(
        r#"{{{FINGER}, "object": {{{object}}}, "contacts": [{}]}}"#,
        contacts.join(", ")
    )
}

/// A 100 × 120 square-cornered polygon with the COM at its centre.
const BOX: &str = r#""mass": 0.3, "polygon": [[50, -60], [50, 60], [-50, 60], [-50, -60]]"#;

struct Case {
    what: &'static str,
    json: String,
    field: &'static str,
    /// Texts the one-line message must contain (the value, the rule).
    says: &'static [&'static str],
}

fn case(
    what: &'static str,
    json: String,
    field: &'static str,
    says: &'static [&'static str],
) -> Case {
    Case {
        what,
        json,
        field,
        says,
    }
}

fn cases() -> Vec<Case> {
    vec![
        // Syntax and schema.
        case(
            "malformed JSON",
            "{\"object\": ".into(),
            "scene",
            &["not valid JSON"],
        ),
        case(
            "trailing garbage",
            format!("{BASE} x"),
            "scene",
            &["not valid JSON"],
        ),
        case("empty file", String::new(), "scene", &["not valid JSON"]),
        case(
            "string for a number",
            edit_c0(r#""h": 50.0"#, r#""h": "50""#),
            "contacts[0].h",
            &["invalid type", "expected f64"],
        ),
        case(
            "object for a number",
            edit(r#""mass": 0.3"#, r#""mass": {}"#),
            "object.mass",
            &["invalid type"],
        ),
        case(
            "unknown top-level field",
            edit(r#""name": "base","#, r#""name": "base", "gravity": 9.8,"#),
            "gravity",
            &["unknown field", "contacts"],
        ),
        case(
            "unknown object field",
            edit(r#""mass": 0.3"#, r#""mass": 0.3, "colour": "red""#),
            "object.colour",
            &["unknown field", "polygon"],
        ),
        case(
            "unknown contact field",
            edit(C1, &C1.replacen(r#""l""#, r#""friction": 0.5, "l""#, 1)),
            "contacts[1].friction",
            &["unknown field", "mu"],
        ),
        case(
            "unknown finger field",
            edit(r#""k_phi": 0.166"#, r#""k_phi": 0.166, "k_z": 1"#),
            "finger.k_z",
            &["unknown field"],
        ),
        case(
            "missing contacts[0].h",
            edit_c0(r#""h": 50.0, "#, ""),
            "contacts[0].h",
            &["missing"],
        ),
        case(
            "missing object.mass",
            edit(r#""mass": 0.3, "#, ""),
            "object.mass",
            &["missing"],
        ),
        case(
            "missing object",
            edit(&format!("{OBJECT},"), ""),
            "object",
            &["missing"],
        ),
        case(
            "missing height",
            edit(r#""height": 120.0, "#, ""),
            "object.height",
            &["missing"],
        ),
        // Non-finite numbers: JSON has none, but 1e999 overflows f64.
        case(
            "1e999 for the mass",
            edit(r#""mass": 0.3"#, r#""mass": 1e999"#),
            "object.mass",
            &["finite"],
        ),
        case(
            "-1e999 for l",
            edit_c0(r#""l": 50.0"#, r#""l": -1e999"#),
            "contacts[0].l",
            &["finite"],
        ),
        case(
            "1e999 for the radius",
            edit(r#""radius": 10.0"#, r#""radius": 1e999"#),
            "finger.radius",
            &["finite"],
        ),
        case(
            "1e999 in a vertex",
            with_object(r#""mass": 0.3, "polygon": [[50, -60], [50, 1e999], [-50, 60]]"#),
            "object.polygon[1][1]",
            &["finite"],
        ),
        case(
            "a vertex with three coordinates",
            with_object(r#""mass": 0.3, "polygon": [[50, -60, 0], [50, 60], [-50, 60]]"#),
            "object.polygon[0]",
            &["more elements"],
        ),
        case(
            "a vertex with one coordinate",
            with_object(r#""mass": 0.3, "polygon": [[50], [50, 60], [-50, 60]]"#),
            "object.polygon[0]",
            &["length 2"],
        ),
        // Fingertip.
        case(
            "zero radius",
            edit(r#""radius": 10.0"#, r#""radius": 0.0"#),
            "finger.radius",
            &["= 0", "> 0"],
        ),
        case(
            "negative radius",
            edit(r#""radius": 10.0"#, r#""radius": -10.0"#),
            "finger.radius",
            &["= -10", "> 0"],
        ),
        case(
            "zero k_r",
            edit(r#""k_r": 0.377"#, r#""k_r": 0"#),
            "finger.k_r",
            &["> 0"],
        ),
        case(
            "negative k_phi",
            edit(r#""k_phi": 0.166"#, r#""k_phi": -0.166"#),
            "finger.k_phi",
            &["= -0.166", "> 0"],
        ),
        case(
            "a contact's own finger with zero radius",
            edit_c0(
                r#""l": 50.0"#,
                r#""finger": {"radius": 0, "k_r": 0.377, "k_phi": 0.166}, "l": 50.0"#,
            ),
            "contacts[0].finger.radius",
            &["> 0"],
        ),
        case(
            "a contact without any finger",
            scene(r#""mass": 0.3, "height": 120.0, "width": 100.0"#, &[C0, C1]).replacen(
                &format!("{FINGER}, "),
                "",
                1,
            ),
            "contacts[0].finger",
            &["missing"],
        ),
        // Object.
        case(
            "zero mass",
            edit(r#""mass": 0.3"#, r#""mass": 0"#),
            "object.mass",
            &["= 0", "> 0"],
        ),
        case(
            "negative mass",
            edit(r#""mass": 0.3"#, r#""mass": -0.3"#),
            "object.mass",
            &["= -0.3", "> 0"],
        ),
        case(
            "zero height",
            edit(r#""height": 120.0"#, r#""height": 0"#),
            "object.height",
            &["> 0"],
        ),
        case(
            "negative height",
            edit(r#""height": 120.0"#, r#""height": -120"#),
            "object.height",
            &["= -120", "> 0"],
        ),
        case(
            "width inconsistent with the two h",
            edit(r#""width": 100.0"#, r#""width": 90.0"#),
            "object.width",
            &["= 90", "100"],
        ),
        case(
            "zero inertia",
            edit(r#""width": 100.0"#, r#""width": 100.0, "inertia": 0"#),
            "object.inertia",
            &["> 0"],
        ),
        // Contacts.
        case(
            "empty contacts",
            edit(&format!("{C0},\n    {C1}"), ""),
            "contacts",
            &["at least one"],
        ),
        case(
            "zero h",
            edit_c0(r#""h": 50.0"#, r#""h": 0"#),
            "contacts[0].h",
            &["> 0"],
        ),
        case(
            "negative h",
            edit_c0(r#""h": 50.0"#, r#""h": -50"#),
            "contacts[0].h",
            &["= -50", "> 0"],
        ),
        case(
            "delta_r0 equal to r",
            edit_c0(r#""delta_r0": 2.0"#, r#""delta_r0": 10"#),
            "contacts[0].delta_r0",
            &["= 10", "[0, 10)"],
        ),
        case(
            "delta_r0 beyond r",
            edit_c0(r#""delta_r0": 2.0"#, r#""delta_r0": 12.5"#),
            "contacts[0].delta_r0",
            &["= 12.5", "[0, 10)"],
        ),
        case(
            "negative delta_r0",
            edit_c0(r#""delta_r0": 2.0"#, r#""delta_r0": -0.5"#),
            "contacts[0].delta_r0",
            &["= -0.5", "[0, 10)"],
        ),
        case(
            "phi0_deg of 0",
            edit_c0(r#""phi0_deg": 90.0"#, r#""phi0_deg": 0"#),
            "contacts[0].phi0_deg",
            &["= 0", "(0, 180)"],
        ),
        case(
            "phi0_deg of 180",
            edit_c0(r#""phi0_deg": 90.0"#, r#""phi0_deg": 180"#),
            "contacts[0].phi0_deg",
            &["= 180", "(0, 180)"],
        ),
        case(
            "phi0_deg of 190",
            edit(
                C1,
                &C1.replacen(r#""phi0_deg": 90.0"#, r#""phi0_deg": 190"#, 1),
            ),
            "contacts[1].phi0_deg",
            &["= 190", "(0, 180)"],
        ),
        case(
            "phi0_deg of -5",
            edit_c0(r#""phi0_deg": 90.0"#, r#""phi0_deg": -5"#),
            "contacts[0].phi0_deg",
            &["= -5", "(0, 180)"],
        ),
        case(
            "delta_phi0_deg of 180",
            edit_c0(r#""delta_phi0_deg": 10.0"#, r#""delta_phi0_deg": 180"#),
            "contacts[0].delta_phi0_deg",
            &["= 180", "(-180, 180)"],
        ),
        case(
            "delta_phi0_deg of -200",
            edit_c0(r#""delta_phi0_deg": 10.0"#, r#""delta_phi0_deg": -200"#),
            "contacts[0].delta_phi0_deg",
            &["= -200", "(-180, 180)"],
        ),
        case(
            "negative mu",
            edit_c0(r#""l": 50.0"#, r#""mu": -0.1, "l": 50.0"#),
            "contacts[0].mu",
            &["= -0.1", ">= 0"],
        ),
        case(
            "l outside its face",
            edit_c0(r#""l": 50.0"#, r#""l": 70.0"#),
            "contacts[0].l",
            &["= 70", "(-60, 60)"],
        ),
        case(
            "l on the face's end",
            edit_c0(r#""l": 50.0"#, r#""l": 60.0"#),
            "contacts[0].l",
            &["= 60"],
        ),
        case(
            "a rectangle face direction that is no face",
            edit_c0(r#""l": 50.0"#, r#""face_deg": 45, "l": 50.0"#),
            "contacts[0].face_deg",
            &["= 45", "0, 90, 180 and 270"],
        ),
        case(
            "two contacts on one face with different h",
            scene(
                r#""mass": 0.3, "height": 120.0"#,
                &[
                    C0,
                    &C1.replacen(r#""h": 50.0"#, r#""h": 40.0, "face_deg": 0"#, 1),
                ],
            ),
            "contacts[1].h",
            &["= 40", "contacts[0].h = 50"],
        ),
        case(
            "third contact without face_deg",
            scene(
                r#""mass": 0.3, "height": 120.0, "width": 100.0"#,
                &[C0, C1, &C0.replacen(r#""h": 50.0"#, r#""h": 60.0"#, 1)],
            ),
            "contacts[2].face_deg",
            &["missing", "third"],
        ),
        // Polygons.
        case(
            "a clockwise polygon",
            with_object(r#""mass": 0.3, "polygon": [[50, -60], [-50, -60], [-50, 60], [50, 60]]"#),
            "object.polygon[1]",
            &["clockwise"],
        ),
        case(
            "a polygon that is not convex",
            with_object(
                r#""mass": 0.3, "polygon": [[50, -60], [50, 60], [0, 10], [-50, 60], [-50, -60]]"#,
            ),
            "object.polygon[2]",
            &["[0, 10]", "convex"],
        ),
        case(
            "a polygon with two vertices",
            with_object(r#""mass": 0.3, "polygon": [[50, -60], [50, 60]]"#),
            "object.polygon",
            &["2 vertices", "at least 3"],
        ),
        case(
            "a polygon that does not contain the COM",
            with_object(r#""mass": 0.3, "polygon": [[50, 10], [150, 10], [150, 60], [50, 60]]"#),
            "object.polygon",
            &["COM"],
        ),
        case(
            "a polygon with a repeated vertex",
            with_object(
                r#""mass": 0.3, "polygon": [[50, -60], [50, 60], [50, 60], [-50, 60], [-50, -60]]"#,
            ),
            "object.polygon[2]",
            &["repeats"],
        ),
        case(
            "a face_deg that matches no polygon edge",
            scene(
                BOX,
                &[&C0.replacen(r#""l""#, r#""face_deg": 30, "l""#, 1), C1],
            ),
            "contacts[0].face_deg",
            &["= 30", "no edge", "90"],
        ),
        case(
            "h that is not the edge's distance",
            scene(BOX, &[C0, &C1.replacen(r#""h": 50.0"#, r#""h": 45.0"#, 1)]),
            "contacts[1].h",
            &["= 45", "50 mm"],
        ),
        case(
            "l off the polygon's edge",
            scene(BOX, &[&C0.replacen(r#""l": 50.0"#, r#""l": 61.0"#, 1), C1]),
            "contacts[0].l",
            &["= 61", "(-60, 60)"],
        ),
        case(
            "a height that does not match the polygon",
            scene(&format!(r#"{BOX}, "height": 100"#), &[C0, C1]),
            "object.height",
            &["= 100", "120"],
        ),
        case(
            "a width that does not match the polygon",
            scene(&format!(r#"{BOX}, "width": 90"#), &[C0, C1]),
            "object.width",
            &["= 90", "100"],
        ),
    ]
}

#[test]
fn the_base_scene_and_its_polygon_twin_are_valid() {
    // Every row differs from a valid scene by the one edit it names.
    Scene::from_json(BASE).unwrap();
    Scene::from_json(&scene(BOX, &[C0, C1])).unwrap();
    let three = scene(
        r#""mass": 0.3, "height": 120.0, "width": 100.0"#,
        &[
            C0,
            C1,
            &C0.replacen(r#""h": 50.0"#, r#""h": 60.0, "face_deg": 90"#, 1)
                .replacen("50.0", "20.0", 1),
        ],
    );
    Scene::from_json(&three).unwrap();
}

#[test]
fn each_bad_input_names_its_field_on_one_line() {
    let mut failures = Vec::new();
    for c in cases() {
        match Scene::from_json(&c.json) {
            Ok(_) => failures.push(format!("{}: accepted", c.what)),
            Err(e) => {
                let line = e.to_string();
                if e.field != c.field {
                    failures.push(format!(
                        "{}: field {:?}, want {:?} ({line})",
                        c.what, e.field, c.field
                    ));
                }
                for s in c.says {
                    if !line.contains(s) {
                        failures.push(format!("{}: message lacks {s:?}: {line}", c.what));
                    }
                }
                if line.contains('\n') || line.contains('\r') {
                    failures.push(format!("{}: more than one line: {line:?}", c.what));
                }
                if !line.starts_with(c.field) {
                    failures.push(format!(
                        "{}: message does not start with the field: {line}",
                        c.what
                    ));
                }
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn an_unknown_preset_lists_the_known_ones() {
    let e = Scene::preset("ex4").unwrap_err();
    assert_eq!(e.field, "--preset");
    assert!(e.to_string().contains("ex1, ex2, ex3"), "{e}");
}
