//! Runs the `softgrasp` binary for every row of the "Bad input" table of
//! docs/reliability.md and checks exit code 2, exactly one stderr line
//! `error: ...` that names the field and equals the table's message, no
//! panic, nothing on stdout; and that the table in the docs lists every
//! row's message.
//!
//! `SOFTGRASP_PRINT_TABLE=1 cargo test --test cli_bad_input_table -- --nocapture`
//! prints the rows as markdown, with the messages the binary gives.

mod support;

use std::path::PathBuf;
use std::process::Output;
use support::{scratch_dir, scratch_file, softgrasp_in};

/// Example 1 on one line: each scene row edits one thing in it.
const EX1: &str = r#"{"name": "example-1", "finger": {"radius": 10.0, "k_r": 0.377, "k_phi": 0.166}, "object": {"mass": 0.3, "height": 120.0, "width": 100.0}, "contacts": [{"l": 50.0, "h": 50.0, "phi0_deg": 90.0, "delta_r0": 2.0, "delta_phi0_deg": 10.0}, {"l": -50.0, "h": 50.0, "phi0_deg": 90.0, "delta_r0": 2.0, "delta_phi0_deg": -10.0}]}"#;

/// Example 1 as shipped, over several lines: an error's line is counted.
const EX1_FILE: &str = include_str!("../crates/softgrasp-model/scenes/ex1.json");

/// Example 1 with its rectangle as a polygon.
const BOX: &str = r#""polygon": [[50, -60], [50, 60], [-50, 60], [-50, -60]]"#;

/// A 1 µg object on a 20 nm square held by 1 nm fingertips: within every
/// bound but the default inertia's.
const TINY: &str = r#"{"finger": {"radius": 1e-6, "k_r": 0.377, "k_phi": 0.166}, "object": {"mass": 1e-9, "polygon": [[1e-5, -1e-5], [1e-5, 1e-5], [-1e-5, 1e-5], [-1e-5, -1e-5]]}, "contacts": [{"l": 0, "h": 1e-5, "phi0_deg": 90, "delta_r0": 1e-7, "delta_phi0_deg": 0}, {"l": 0, "h": 1e-5, "phi0_deg": 90, "delta_r0": 1e-7, "delta_phi0_deg": 0}]}"#;

/// EX1 with `from` (which must occur once) replaced by `to`.
fn ex1(from: &str, to: &str) -> String {
    assert_eq!(EX1.matches(from).count(), 1, "{from}");
    EX1.replacen(from, to, 1)
}

/// EX1 with the object `{"mass": 0.3, <object>}`.
fn ex1_object(object: &str) -> String {
    ex1(
        r#""object": {"mass": 0.3, "height": 120.0, "width": 100.0}"#,
        &format!(r#""object": {{"mass": 0.3, {object}}}"#),
    )
}

/// One row of the table.
struct Row {
    /// What is wrong, as the docs' first column says it.
    case: &'static str,
    /// The example input, for the docs (a scene edit or a command line).
    example: String,
    /// The command line; `{FILE}` stands for the row's scratch file.
    args: Vec<&'static str>,
    /// The scratch file's contents, if the row needs one.
    file: Option<Vec<u8>>,
    /// The field the message must name.
    field: &'static str,
    /// The exact stderr line; `{FILE}` stands for the scratch file.
    message: &'static str,
}

const CHECK: &[&str] = &["check", "--scene", "{FILE}"];

fn scene(
    case: &'static str,
    example: &str,
    json: String,
    field: &'static str,
    message: &'static str,
) -> Row {
    Row {
        case,
        example: example.to_string(),
        args: CHECK.to_vec(),
        file: Some(json.into_bytes()),
        field,
        message,
    }
}

fn cli(
    case: &'static str,
    args: &[&'static str],
    field: &'static str,
    message: &'static str,
) -> Row {
    Row {
        case,
        example: format!("softgrasp {}", args.join(" ")),
        args: args.to_vec(),
        file: None,
        field,
        message,
    }
}

fn fit_file(
    case: &'static str,
    csv: &'static str,
    field: &'static str,
    message: &'static str,
) -> Row {
    Row {
        case,
        example: format!("fit --radius 10 --data with `{}`", csv.replace('\n', "⏎")),
        args: vec!["fit", "--data", "{FILE}", "--radius", "10"],
        file: Some(csv.as_bytes().to_vec()),
        field,
        message,
    }
}

const FIT_HEADER: &str = "delta_r,phi_deg,delta_phi_deg,F_r,F_phi";

fn rows() -> Vec<Row> {
    let c0 = r#""l": 50.0, "h": 50.0, "phi0_deg": 90.0, "delta_r0": 2.0, "delta_phi0_deg": 10.0"#;
    let c1 = r#""l": -50.0, "h": 50.0, "phi0_deg": 90.0, "delta_r0": 2.0, "delta_phi0_deg": -10.0"#;
    let e0 = |from: &str, to: &str| {
        assert_eq!(c0.matches(from).count(), 1, "{from}");
        ex1(c0, &c0.replacen(from, to, 1))
    };
    let e1 = |from: &str, to: &str| {
        assert_eq!(c1.matches(from).count(), 1, "{from}");
        ex1(c1, &c1.replacen(from, to, 1))
    };
    let poly = |p: &str| ex1_object(&format!(r#""polygon": {p}"#));
    vec![
        // --- Scene files: syntax and schema.
        scene(
            "malformed JSON",
            r#"{"name": "#,
            r#"{"name": "#.into(),
            "scene",
            "error: scene: not valid JSON (line 1, column 9): EOF while parsing a value",
        ),
        scene(
            "text after the document",
            "`{...} x`",
            format!("{EX1} x"),
            "scene",
            "error: scene: not valid JSON (line 1, column 321): trailing characters",
        ),
        scene(
            "an empty file",
            "(empty)",
            String::new(),
            "--scene",
            "error: --scene = {FILE}: is empty; a scene file is a JSON object (softgrasp template prints one to edit)",
        ),
        scene(
            "wrong type: string for a number",
            r#""mass": "heavy""#,
            ex1(r#""mass": 0.3"#, r#""mass": "heavy""#),
            "object.mass",
            r#"error: object.mass: invalid type: string "heavy", expected f64 (line 1, column 106)"#,
        ),
        scene(
            "wrong type: object for the contact list",
            r#""contacts": {}"#,
            r#"{"finger": {"radius": 10, "k_r": 1, "k_phi": 1}, "object": {"mass": 1, "height": 1}, "contacts": {}}"#
                .to_string(),
            "contacts",
            "error: contacts: invalid type: map, expected a sequence (line 1, column 97)",
        ),
        scene(
            "wrong type: a vertex with three coordinates",
            "`[50, -60, 0]`",
            poly("[[50, -60, 0], [50, 60], [-50, 60]]"),
            "object.polygon[0]",
            "error: object.polygon[0]: has more elements than allowed (line 1, column 127)",
        ),
        scene(
            "unknown top-level field",
            r#""gravity": 9.8"#,
            ex1(
                r#""name": "example-1","#,
                r#""name": "example-1", "gravity": 9.8,"#,
            ),
            "gravity",
            "error: gravity: unknown field `gravity`, expected one of `name`, `finger`, `object`, `contacts` (line 1, column 31)",
        ),
        scene(
            "unknown contact field",
            r#""friction": 0.5"#,
            e0(r#""l": 50.0"#, r#""friction": 0.5, "l": 50.0"#),
            "contacts[0].friction",
            "error: contacts[0].friction: unknown field `friction`, expected one of `l`, `h`, `phi0_deg`, `delta_r0`, `delta_phi0_deg`, `face_deg`, `face`, `finger`, `mu` (line 1, column 162)",
        ),
        scene(
            "unknown field whose name holds a newline",
            r#""a\nb": 1"#,
            ex1(r#""mass": 0.3"#, r#""mass": 0.3, "a\nb": 1"#),
            "object.a\\nb",
            r#"error: object.a\nb: unknown field `a\nb`, expected one of `mass`, `height`, `width`, `polygon`, `inertia` (line 1, column 110)"#,
        ),
        scene(
            "missing field",
            "contact 0 without `h`",
            e0(r#""h": 50.0, "#, ""),
            "contacts[0].h",
            "error: contacts[0].h: missing: this field is required",
        ),
        scene(
            "missing object",
            "no `object`",
            ex1(
                r#""object": {"mass": 0.3, "height": 120.0, "width": 100.0}, "#,
                "",
            ),
            "object",
            "error: object: missing: this field is required",
        ),
        scene(
            "missing height of a rectangle",
            "no `height`, no `polygon`",
            ex1(r#""height": 120.0, "#, ""),
            "object.height",
            "error: object.height: missing: required unless object.polygon is given",
        ),
        scene(
            "a contact without any finger",
            "no `finger` anywhere",
            ex1(
                r#""finger": {"radius": 10.0, "k_r": 0.377, "k_phi": 0.166}, "#,
                "",
            ),
            "contacts[0].finger",
            r#"error: contacts[0].finger: missing: give a top-level "finger" or one for this contact"#,
        ),
        // --- Non-finite numbers (JSON has no NaN or infinity; 1e999 overflows).
        scene(
            "non-finite number (overflow)",
            r#""mass": 1e999"#,
            ex1(r#""mass": 0.3"#, r#""mass": 1e999"#),
            "object.mass",
            "error: object.mass: must be a finite number; this one is out of range (line 1, column 104)",
        ),
        scene(
            "non-finite number in a vertex",
            "`[50, 1e999]`",
            poly("[[50, -60], [50, 1e999], [-50, 60]]"),
            "object.polygon[1][1]",
            "error: object.polygon[1][1]: must be a finite number; this one is out of range (line 1, column 137)",
        ),
        scene(
            "NaN literal",
            r#""l": NaN"#,
            e0(r#""l": 50.0"#, r#""l": NaN"#),
            "contacts[0].l",
            "error: contacts[0].l: not a JSON value (line 1, column 158); NaN and Infinity are not JSON numbers",
        ),
        // --- Fingertip.
        scene(
            "zero radius",
            r#""radius": 0"#,
            ex1(r#""radius": 10.0"#, r#""radius": 0"#),
            "finger.radius",
            "error: finger.radius = 0: must be a finite number > 0",
        ),
        scene(
            "negative radius",
            r#""radius": -10"#,
            ex1(r#""radius": 10.0"#, r#""radius": -10"#),
            "finger.radius",
            "error: finger.radius = -10: must be a finite number > 0",
        ),
        scene(
            "radius beyond 1e6 mm",
            r#""radius": 2e6"#,
            ex1(r#""radius": 10.0"#, r#""radius": 2e6"#),
            "finger.radius",
            "error: finger.radius = 2000000: must be in [1e-6, 1e6] mm",
        ),
        scene(
            "radius below 1e-6 mm",
            r#""radius": 1e-9"#,
            ex1(r#""radius": 10.0"#, r#""radius": 1e-9"#),
            "finger.radius",
            "error: finger.radius = 0.000000001: must be in [1e-6, 1e6] mm",
        ),
        scene(
            "zero stiffness",
            r#""k_r": 0"#,
            ex1(r#""k_r": 0.377"#, r#""k_r": 0"#),
            "finger.k_r",
            "error: finger.k_r = 0: must be a finite number > 0",
        ),
        scene(
            "negative stiffness",
            r#""k_phi": -0.166"#,
            ex1(r#""k_phi": 0.166"#, r#""k_phi": -0.166"#),
            "finger.k_phi",
            "error: finger.k_phi = -0.166: must be a finite number > 0",
        ),
        scene(
            "stiffness beyond 1e9 N/mm²",
            r#""k_r": 1e10"#,
            ex1(r#""k_r": 0.377"#, r#""k_r": 1e10"#),
            "finger.k_r",
            "error: finger.k_r = 10000000000: must be in (0, 1e9] N/mm^2",
        ),
        scene(
            "a contact's own finger with zero radius",
            r#"contact 0: "finger": {"radius": 0, ...}"#,
            e0(
                r#""l": 50.0"#,
                r#""finger": {"radius": 0, "k_r": 1, "k_phi": 1}, "l": 50.0"#,
            ),
            "contacts[0].finger.radius",
            "error: contacts[0].finger.radius = 0: must be a finite number > 0",
        ),
        // --- Object.
        scene(
            "zero mass",
            r#""mass": 0"#,
            ex1(r#""mass": 0.3"#, r#""mass": 0"#),
            "object.mass",
            "error: object.mass = 0: must be a finite number > 0",
        ),
        scene(
            "negative mass",
            r#""mass": -0.3"#,
            ex1(r#""mass": 0.3"#, r#""mass": -0.3"#),
            "object.mass",
            "error: object.mass = -0.3: must be a finite number > 0",
        ),
        scene(
            "mass beyond 1e9 kg",
            r#""mass": 1e10"#,
            ex1(r#""mass": 0.3"#, r#""mass": 1e10"#),
            "object.mass",
            "error: object.mass = 10000000000: must be in [1e-9, 1e9] kg",
        ),
        scene(
            "zero height",
            r#""height": 0"#,
            ex1(r#""height": 120.0"#, r#""height": 0"#),
            "object.height",
            "error: object.height = 0: must be a finite number > 0",
        ),
        scene(
            "negative height",
            r#""height": -120"#,
            ex1(r#""height": 120.0"#, r#""height": -120"#),
            "object.height",
            "error: object.height = -120: must be a finite number > 0",
        ),
        scene(
            "`width` inconsistent with h",
            r#""width": 90"#,
            ex1(r#""width": 100.0"#, r#""width": 90"#),
            "object.width",
            "error: object.width = 90: must equal the sum of the h of the faces at 0 and 180 deg, 100 mm",
        ),
        scene(
            "`width` not above the one side's h",
            r#""width": 40, one side contact"#,
            format!(
                r#"{{"finger": {{"radius": 10, "k_r": 1, "k_phi": 1}}, "object": {{"mass": 1, "height": 120, "width": 40}}, "contacts": [{{{c0}}}]}}"#
            ),
            "object.width",
            "error: object.width = 40: must exceed the h of the one side face in contact, 50 mm",
        ),
        scene(
            "zero inertia",
            r#""inertia": 0"#,
            ex1(r#""width": 100.0"#, r#""width": 100.0, "inertia": 0"#),
            "object.inertia",
            "error: object.inertia = 0: must be a finite number > 0",
        ),
        scene(
            "inertia beyond 1e21 kg·mm²",
            r#""inertia": 1e22"#,
            ex1(r#""width": 100.0"#, r#""width": 100.0, "inertia": 1e22"#),
            "object.inertia",
            "error: object.inertia = 1.000000e22: must be in [1e-18, 1e21] kg*mm^2",
        ),
        // --- Contacts.
        scene(
            "an empty contact list",
            r#""contacts": []"#,
            r#"{"finger": {"radius": 10, "k_r": 1, "k_phi": 1}, "object": {"mass": 1, "height": 1}, "contacts": []}"#
                .to_string(),
            "contacts",
            "error: contacts = []: must hold at least one contact",
        ),
        scene(
            "zero h",
            r#""h": 0"#,
            e0(r#""h": 50.0"#, r#""h": 0"#),
            "contacts[0].h",
            "error: contacts[0].h = 0: must be a finite number > 0",
        ),
        scene(
            "negative h",
            r#""h": -50"#,
            e0(r#""h": 50.0"#, r#""h": -50"#),
            "contacts[0].h",
            "error: contacts[0].h = -50: must be a finite number > 0",
        ),
        scene(
            "h beyond 1e6 mm",
            r#""h": 2e6"#,
            e0(r#""h": 50.0"#, r#""h": 2e6"#),
            "contacts[0].h",
            "error: contacts[0].h = 2000000: must be in (0, 1e6] mm",
        ),
        scene(
            "l beyond 1e6 mm",
            r#""l": -1e7"#,
            e0(r#""l": 50.0"#, r#""l": -1e7"#),
            "contacts[0].l",
            "error: contacts[0].l = -10000000: must be in [-1e6, 1e6] mm",
        ),
        scene(
            "delta_r0 = r",
            r#""delta_r0": 10"#,
            e0(r#""delta_r0": 2.0"#, r#""delta_r0": 10"#),
            "contacts[0].delta_r0",
            "error: contacts[0].delta_r0 = 10: must be in [0, 10) mm, the fingertip radius",
        ),
        scene(
            "delta_r0 > r",
            r#""delta_r0": 12.5"#,
            e0(r#""delta_r0": 2.0"#, r#""delta_r0": 12.5"#),
            "contacts[0].delta_r0",
            "error: contacts[0].delta_r0 = 12.5: must be in [0, 10) mm, the fingertip radius",
        ),
        scene(
            "delta_r0 < 0",
            r#""delta_r0": -0.5"#,
            e0(r#""delta_r0": 2.0"#, r#""delta_r0": -0.5"#),
            "contacts[0].delta_r0",
            "error: contacts[0].delta_r0 = -0.5: must be in [0, 10) mm, the fingertip radius",
        ),
        scene(
            "phi0 = 0",
            r#""phi0_deg": 0"#,
            e0(r#""phi0_deg": 90.0"#, r#""phi0_deg": 0"#),
            "contacts[0].phi0_deg",
            "error: contacts[0].phi0_deg = 0: must be in (0, 180)",
        ),
        scene(
            "phi0 = 180",
            r#""phi0_deg": 180"#,
            e0(r#""phi0_deg": 90.0"#, r#""phi0_deg": 180"#),
            "contacts[0].phi0_deg",
            "error: contacts[0].phi0_deg = 180: must be in (0, 180)",
        ),
        scene(
            "phi0 above 180",
            r#""phi0_deg": 190"#,
            e0(r#""phi0_deg": 90.0"#, r#""phi0_deg": 190"#),
            "contacts[0].phi0_deg",
            "error: contacts[0].phi0_deg = 190: must be in (0, 180)",
        ),
        scene(
            "phi0 below 0",
            r#""phi0_deg": -5"#,
            e0(r#""phi0_deg": 90.0"#, r#""phi0_deg": -5"#),
            "contacts[0].phi0_deg",
            "error: contacts[0].phi0_deg = -5: must be in (0, 180)",
        ),
        scene(
            "|delta_phi0| = 180",
            r#""delta_phi0_deg": 180"#,
            e0(r#""delta_phi0_deg": 10.0"#, r#""delta_phi0_deg": 180"#),
            "contacts[0].delta_phi0_deg",
            "error: contacts[0].delta_phi0_deg = 180: must be in (-180, 180)",
        ),
        scene(
            "|delta_phi0| > 180",
            r#""delta_phi0_deg": -200"#,
            e0(r#""delta_phi0_deg": 10.0"#, r#""delta_phi0_deg": -200"#),
            "contacts[0].delta_phi0_deg",
            "error: contacts[0].delta_phi0_deg = -200: must be in (-180, 180)",
        ),
        scene(
            "negative mu",
            r#""mu": -0.1"#,
            e0(r#""l": 50.0"#, r#""mu": -0.1, "l": 50.0"#),
            "contacts[0].mu",
            "error: contacts[0].mu = -0.1: must be a finite number >= 0",
        ),
        scene(
            "l outside its face",
            r#""l": 70"#,
            e0(r#""l": 50.0"#, r#""l": 70"#),
            "contacts[0].l",
            "error: contacts[0].l = 70: must lie inside its face, which spans (-60, 60) mm along the face",
        ),
        scene(
            "two contacts on one face with different h",
            "contact 1 on face 0 with h = 40",
            ex1(
                c1,
                &c1.replacen(r#""h": 50.0"#, r#""h": 40.0, "face_deg": 0"#, 1),
            ),
            "contacts[1].h",
            "error: contacts[1].h = 40: contacts on one face of a rectangle share its h, and contacts[0].h = 50",
        ),
        scene(
            "a third contact without face_deg",
            "three contacts, the third without `face_deg`",
            ex1(
                c1,
                &format!(
                    "{c1}}}, {{{}",
                    c0.replacen(r#""h": 50.0"#, r#""h": 60.0"#, 1)
                ),
            ),
            "contacts[2].face_deg",
            "error: contacts[2].face_deg: missing: required for the third and later contacts",
        ),
        scene(
            "a rectangle face that is not a face",
            r#""face_deg": 45"#,
            e0(r#""l": 50.0"#, r#""face_deg": 45, "l": 50.0"#),
            "contacts[0].face_deg",
            "error: contacts[0].face_deg = 45: a rectangle object has faces at 0, 90, 180 and 270 deg; give object.polygon for others",
        ),
        // --- Polygons.
        scene(
            "a polygon that is not CCW",
            "`[[50, -60], [-50, -60], [-50, 60], [50, 60]]`",
            poly("[[50, -60], [-50, -60], [-50, 60], [50, 60]]"),
            "object.polygon[1]",
            "error: object.polygon[1] = [-50, -60]: the polygon is clockwise or not convex: list its vertices counter-clockwise, convex, no three in a line",
        ),
        scene(
            "a polygon that is not convex",
            "`[[50, -60], [50, 60], [0, 10], [-50, 60], [-50, -60]]`",
            poly("[[50, -60], [50, 60], [0, 10], [-50, 60], [-50, -60]]"),
            "object.polygon[2]",
            "error: object.polygon[2] = [0, 10]: the polygon is not strictly convex here: every turn must be to the left, no three vertices in a line",
        ),
        scene(
            "a polygon that winds twice",
            "a pentagram",
            poly("[[60, 0], [-48.5, 35.3], [18.5, -57.1], [18.5, 57.1], [-48.5, -35.3]]"),
            "object.polygon",
            "error: object.polygon = 5 vertices: winds around more than once: list the vertices of a convex polygon once, counter-clockwise",
        ),
        scene(
            "a polygon of two vertices",
            "`[[50, -60], [50, 60]]`",
            poly("[[50, -60], [50, 60]]"),
            "object.polygon",
            "error: object.polygon = 2 vertices: needs at least 3 vertices",
        ),
        scene(
            "a polygon with a repeated vertex",
            "`[50, 60]` twice",
            poly("[[50, -60], [50, 60], [50, 60], [-50, 60], [-50, -60]]"),
            "object.polygon[2]",
            "error: object.polygon[2] = [50, 60]: repeats vertex 1",
        ),
        scene(
            "a polygon without the COM inside",
            "`[[50, 10], [150, 10], [150, 60], [50, 60]]`",
            poly("[[50, 10], [150, 10], [150, 60], [50, 60]]"),
            "object.polygon",
            "error: object.polygon = 4 vertices: must contain the COM, the origin, strictly inside",
        ),
        scene(
            "a polygon coordinate beyond 1e6 mm",
            "`[2e6, 60]`",
            poly("[[50, -60], [2e6, 60], [-50, 60]]"),
            "object.polygon[1][0]",
            "error: object.polygon[1][0] = 2000000: must be in [-1e6, 1e6] mm",
        ),
        scene(
            "a contact face that is not an edge",
            r#""face_deg": 30 on the box polygon"#,
            ex1_object(BOX).replacen(
                r#""l": 50.0"#,
                r#""face_deg": 30, "l": 50.0"#,
                1,
            ),
            "contacts[0].face_deg",
            "error: contacts[0].face_deg = 30: no edge of object.polygon has this outward normal; its edges' normals are at [0, 90, 180, 270] deg",
        ),
        scene(
            "h that is not its edge's distance",
            r#""h": 45 on the box polygon"#,
            ex1_object(BOX).replacen(r#""l": -50.0, "h": 50.0"#, r#""l": -50.0, "h": 45.0"#, 1),
            "contacts[1].h",
            "error: contacts[1].h = 45: its face (outward normal at 180 deg) lies 50 mm from the COM",
        ),
        scene(
            "`width` inconsistent with the polygon",
            r#""width": 90 with the box polygon"#,
            ex1_object(&format!(r#"{BOX}, "width": 90"#)),
            "object.width",
            "error: object.width = 90: must match the polygon's width, 100 mm",
        ),
        scene(
            "`height` inconsistent with the polygon",
            r#""height": 100 with the box polygon"#,
            ex1_object(&format!(r#"{BOX}, "height": 100"#)),
            "object.height",
            "error: object.height = 100: must match the polygon's height, 120 mm",
        ),
        // --- Files and presets.
        Row {
            case: "a scene file that is not UTF-8",
            example: "bytes `ff fe`".into(),
            args: CHECK.to_vec(),
            file: Some(vec![0xff, 0xfe, b'{']),
            field: "--scene",
            message: "error: --scene = {FILE}: cannot be read: stream did not contain valid UTF-8",
        },
        cli(
            "a scene file that does not exist",
            &["check", "--scene", "/nonexistent/scene.json"],
            "--scene",
            "error: --scene = /nonexistent/scene.json: cannot be read: No such file or directory (os error 2)",
        ),
        cli(
            "an unknown preset",
            &["check", "--preset", "ex9"],
            "--preset",
            "error: --preset = ex9: must be one of ex1, ex2, ex3",
        ),
        cli(
            "both --scene and --preset",
            &["check", "--preset", "ex1", "--scene", "x.json"],
            "--scene",
            "error: the argument '--preset <NAME>' cannot be used with '--scene <FILE>'",
        ),
        cli(
            "neither --scene nor --preset",
            &["sweep", "--theta-deg", "0:1:1"],
            "--scene",
            "error: the following required arguments were not provided: <--scene <FILE>|--preset <NAME>>",
        ),
        cli(
            "an unknown option",
            &["check", "--preset", "ex1", "--frobnicate"],
            "--frobnicate",
            "error: unexpected argument '--frobnicate' (did you mean '--format'?); see 'softgrasp check --help'",
        ),
        cli(
            "an unknown subcommand",
            &["frobnicate"],
            "frobnicate",
            "error: unrecognized subcommand 'frobnicate'; see 'softgrasp --help'",
        ),
        cli(
            "an unknown --format",
            &["check", "--preset", "ex1", "--format", "xml"],
            "--format",
            "error: invalid value 'xml' for '--format <FORMAT>' [possible values: text, json]",
        ),
        // --- sweep --theta-deg.
        cli(
            "a theta range with a zero step",
            &["sweep", "--preset", "ex1", "--theta-deg", "0:1:0"],
            "--theta-deg",
            "error: --theta-deg = 0:1:0: STEP must be > 0",
        ),
        cli(
            "a theta range with a negative step",
            &["sweep", "--preset", "ex1", "--theta-deg", "0:1:-0.1"],
            "--theta-deg",
            "error: --theta-deg = 0:1:-0.1: STEP must be > 0",
        ),
        cli(
            "a theta range with STOP below START",
            &["sweep", "--preset", "ex1", "--theta-deg", "2:-2:0.1"],
            "--theta-deg",
            "error: --theta-deg = 2:-2:0.1: STOP must not be below START",
        ),
        cli(
            "a million-row theta range",
            &["sweep", "--preset", "ex1", "--theta-deg", "0:1e6:1"],
            "--theta-deg",
            "error: --theta-deg = 0:1e6:1: asks for 1000001 rows; at most 100000 are allowed",
        ),
        cli(
            "a theta range whose row count overflows",
            &[
                "sweep",
                "--preset",
                "ex1",
                "--theta-deg",
                "-1e308:1e308:1e300",
            ],
            "--theta-deg",
            "error: --theta-deg = -1e308:1e308:1e300: asks for more than 100000 rows",
        ),
        cli(
            "a theta range that is not numbers",
            &["sweep", "--preset", "ex1", "--theta-deg", "a:b:c"],
            "--theta-deg",
            "error: --theta-deg = a:b:c: 'a' is not a finite number; the form is START:STOP:STEP in degrees",
        ),
        cli(
            "a theta range of two parts",
            &["sweep", "--preset", "ex1", "--theta-deg", "0:1"],
            "--theta-deg",
            "error: --theta-deg = 0:1: must be START:STOP:STEP in degrees, e.g. -2:2:0.1",
        ),
        cli(
            "a non-finite theta",
            &["sweep", "--preset", "ex1", "--theta-deg", "0:1e400:1"],
            "--theta-deg",
            "error: --theta-deg = 0:1e400:1: '1e400' is not a finite number; the form is START:STOP:STEP in degrees",
        ),
        cli(
            "a missing --theta-deg",
            &["sweep", "--preset", "ex1"],
            "--theta-deg",
            "error: the following required arguments were not provided: --theta-deg <START:STOP:STEP>",
        ),
        // --- simulate.
        cli(
            "simulate --dt 0",
            &[
                "simulate",
                "--preset",
                "ex1",
                "--mode",
                "sweep",
                "--theta-deg",
                "0:1:1",
                "--dt",
                "0",
            ],
            "--dt",
            "error: --dt = 0: must be in (0, 0.1] s",
        ),
        cli(
            "simulate --dt negative",
            &[
                "simulate",
                "--preset",
                "ex1",
                "--mode",
                "sweep",
                "--theta-deg",
                "0:1:1",
                "--dt",
                "-1e-4",
            ],
            "--dt",
            "error: --dt = -0.0001: must be in (0, 0.1] s",
        ),
        cli(
            "simulate --dt NaN",
            &[
                "simulate",
                "--preset",
                "ex1",
                "--mode",
                "sweep",
                "--theta-deg",
                "0:1:1",
                "--dt",
                "nan",
            ],
            "--dt",
            "error: --dt = NaN: must be in (0, 0.1] s",
        ),
        cli(
            "simulate --dt too large",
            &[
                "simulate",
                "--preset",
                "ex1",
                "--mode",
                "release",
                "--omega0",
                "2",
                "--duration",
                "1",
                "--dt",
                "0.5",
            ],
            "--dt",
            "error: --dt = 0.5: must be in (0, 0.1] s",
        ),
        cli(
            "simulate --dt not a number",
            &[
                "simulate",
                "--preset",
                "ex1",
                "--mode",
                "sweep",
                "--theta-deg",
                "0:1:1",
                "--dt",
                "fast",
            ],
            "--dt",
            "error: invalid value 'fast' for '--dt <S>': invalid float literal",
        ),
        cli(
            "simulate sweep beyond half a turn",
            &[
                "simulate",
                "--preset",
                "ex1",
                "--mode",
                "sweep",
                "--theta-deg",
                "0:1000:500",
            ],
            "--theta-deg",
            "error: --theta-deg = 500: every theta of a simulated sweep must be in [-180, 180] deg (the object is turned there in 0.002 deg increments)",
        ),
        cli(
            "simulate --duration 0",
            &[
                "simulate",
                "--preset",
                "ex1",
                "--mode",
                "release",
                "--omega0",
                "2",
                "--duration",
                "0",
            ],
            "--duration",
            "error: --duration = 0: must be a finite number > 0 [s]",
        ),
        cli(
            "simulate --duration negative",
            &[
                "simulate",
                "--preset",
                "ex1",
                "--mode",
                "release",
                "--omega0",
                "2",
                "--duration",
                "-1",
            ],
            "--duration",
            "error: --duration = -1: must be a finite number > 0 [s]",
        ),
        cli(
            "simulate --duration infinite",
            &[
                "simulate",
                "--preset",
                "ex1",
                "--mode",
                "release",
                "--omega0",
                "2",
                "--duration",
                "inf",
            ],
            "--duration",
            "error: --duration = inf: must be a finite number > 0 [s]",
        ),
        cli(
            "simulate --duration of too many steps",
            &[
                "simulate",
                "--preset",
                "ex1",
                "--mode",
                "release",
                "--omega0",
                "2",
                "--duration",
                "1e9",
            ],
            "--duration",
            "error: --duration = 1000000000: asks for 10000000000000 steps; at most 10000000 are allowed (raise --dt)",
        ),
        cli(
            "simulate --omega0 NaN",
            &[
                "simulate",
                "--preset",
                "ex1",
                "--mode",
                "release",
                "--omega0",
                "nan",
                "--duration",
                "0.1",
            ],
            "--omega0",
            "error: --omega0 = NaN: must be a finite number in [-100, 100] rad/s",
        ),
        cli(
            "simulate --omega0 beyond 100 rad/s",
            &[
                "simulate",
                "--preset",
                "ex1",
                "--mode",
                "release",
                "--omega0",
                "1e39",
                "--duration",
                "0.1",
            ],
            "--omega0",
            "error: --omega0 = 1.000000e39: must be a finite number in [-100, 100] rad/s",
        ),
        cli(
            "simulate without --mode",
            &["simulate", "--preset", "ex1"],
            "--mode",
            "error: the following required arguments were not provided: --mode <MODE>",
        ),
        cli(
            "simulate --mode unknown",
            &["simulate", "--preset", "ex1", "--mode", "spin"],
            "--mode",
            "error: invalid value 'spin' for '--mode <MODE>' [possible values: sweep, release]",
        ),
        cli(
            "simulate sweep without --theta-deg",
            &["simulate", "--preset", "ex1", "--mode", "sweep"],
            "--theta-deg",
            "error: --theta-deg: missing: --mode sweep needs --theta-deg START:STOP:STEP",
        ),
        cli(
            "simulate release without --omega0",
            &[
                "simulate",
                "--preset",
                "ex1",
                "--mode",
                "release",
                "--duration",
                "0.1",
            ],
            "--omega0",
            "error: --omega0: missing: --mode release needs --omega0 RAD_PER_S",
        ),
        cli(
            "simulate release without --duration",
            &[
                "simulate", "--preset", "ex1", "--mode", "release", "--omega0", "2",
            ],
            "--duration",
            "error: --duration: missing: --mode release needs --duration S",
        ),
        cli(
            "simulate release --format csv",
            &[
                "simulate",
                "--preset",
                "ex1",
                "--mode",
                "release",
                "--omega0",
                "2",
                "--duration",
                "0.1",
                "--format",
                "csv",
            ],
            "--format",
            "error: --format = csv: --mode release prints json; the series goes to --series FILE.csv",
        ),
        cli(
            "simulate sweep with --omega0",
            &[
                "simulate",
                "--preset",
                "ex1",
                "--mode",
                "sweep",
                "--theta-deg",
                "0:1:1",
                "--omega0",
                "2",
            ],
            "--omega0",
            "error: --omega0: is for --mode release",
        ),
        cli(
            "simulate sweep with --series",
            &[
                "simulate",
                "--preset",
                "ex1",
                "--mode",
                "sweep",
                "--theta-deg",
                "0:1:1",
                "--series",
                "s.csv",
            ],
            "--series",
            "error: --series = s.csv: is for --mode release",
        ),
        cli(
            "simulate release with --theta-deg",
            &[
                "simulate",
                "--preset",
                "ex1",
                "--mode",
                "release",
                "--omega0",
                "2",
                "--duration",
                "0.1",
                "--theta-deg",
                "0:1:1",
            ],
            "--theta-deg",
            "error: --theta-deg = 0:1:1: is for --mode sweep",
        ),
        // --- fit.
        Row {
            case: "fit --radius 0",
            example: "softgrasp fit --data ok.csv --radius 0".into(),
            args: vec!["fit", "--data", "{FILE}", "--radius", "0"],
            file: Some(format!("{FIT_HEADER}\n1,90,5,1.2,0.3\n").into_bytes()),
            field: "--radius",
            message: "error: --radius = 0: must be a finite number > 0",
        },
        Row {
            case: "fit --radius negative",
            example: "softgrasp fit --data ok.csv --radius -10".into(),
            args: vec!["fit", "--data", "{FILE}", "--radius", "-10"],
            file: Some(format!("{FIT_HEADER}\n1,90,5,1.2,0.3\n").into_bytes()),
            field: "--radius",
            message: "error: --radius = -10: must be a finite number > 0",
        },
        Row {
            case: "fit --radius NaN",
            example: "softgrasp fit --data ok.csv --radius nan".into(),
            args: vec!["fit", "--data", "{FILE}", "--radius", "nan"],
            file: Some(format!("{FIT_HEADER}\n1,90,5,1.2,0.3\n").into_bytes()),
            field: "--radius",
            message: "error: --radius = NaN: must be a finite number > 0",
        },
        cli(
            "fit --radius not a number",
            &["fit", "--data", "x.csv", "--radius", "ten"],
            "--radius",
            "error: invalid value 'ten' for '--radius <MM>': invalid float literal",
        ),
        cli(
            "fit data file missing",
            &["fit", "--data", "/nonexistent/data.csv", "--radius", "10"],
            "--data",
            "error: --data = /nonexistent/data.csv: cannot be read: No such file or directory (os error 2)",
        ),
        fit_file(
            "fit data file empty",
            "",
            "--data",
            "error: --data = {FILE}: is empty; it needs the header delta_r,phi_deg,delta_phi_deg,F_r,F_phi",
        ),
        fit_file(
            "fit data without a needed column",
            "dr,phi\n1,2\n",
            "--data",
            "error: --data = {FILE}: has no column 'delta_r'; the header must name delta_r,phi_deg,delta_phi_deg,F_r,F_phi",
        ),
        fit_file(
            "fit data cell not a number",
            "delta_r,phi_deg,delta_phi_deg,F_r,F_phi\n1,90,abc,1.2,0.3\n",
            "delta_phi_deg",
            "error: --data line 2, column delta_phi_deg = abc: must be a finite number",
        ),
        fit_file(
            "fit data cell missing",
            "delta_r,phi_deg,delta_phi_deg,F_r,F_phi\n1,90,5,1.2\n",
            "F_phi",
            "error: --data line 2, column F_phi = (empty): must be a finite number",
        ),
        fit_file(
            "fit data cell non-finite",
            "delta_r,phi_deg,delta_phi_deg,F_r,F_phi\n1,90,5,inf,0.3\n",
            "F_r",
            "error: --data line 2, column F_r = inf: must be a finite number",
        ),
        fit_file(
            "fit data delta_r >= r",
            "delta_r,phi_deg,delta_phi_deg,F_r,F_phi\n10,90,5,1.2,0.3\n",
            "data[0].delta_r",
            "error: data[0].delta_r = 10: must be in (0, 10) mm (--data line 2)",
        ),
        fit_file(
            "fit data phi outside (0, 180)",
            "delta_r,phi_deg,delta_phi_deg,F_r,F_phi\n1,90,5,1.2,0.3\n1,190,5,1.2,0.3\n",
            "data[1].phi",
            "error: data[1].phi = 190: must be in (0, 180) deg (--data line 3)",
        ),
        fit_file(
            "fit data |delta_phi| >= 180",
            "delta_r,phi_deg,delta_phi_deg,F_r,F_phi\n1,90,200,1.2,0.3\n",
            "data[0].delta_phi",
            "error: data[0].delta_phi = 200: must be in (-180, 180) deg (--data line 2)",
        ),
        fit_file(
            "fit data without shear",
            "delta_r,phi_deg,delta_phi_deg,F_r,F_phi\n1,90,0,1.2,0\n",
            "k_phi",
            "error: k_phi: the samples carry no information: every regressor is zero",
        ),
        fit_file(
            "fit data whose sums overflow",
            "delta_r,phi_deg,delta_phi_deg,F_r,F_phi\n1,90,5,1e308,0.3\n1,90,5,1e308,0.3\n",
            "k_r",
            "error: k_r: the fit overflows f64: the samples' deformations or forces are too large",
        ),
        // --- plot.
        cli(
            "plot --out neither .svg nor .png",
            &["plot", "--preset", "ex1", "--out", "fig.pdf"],
            "--out",
            "error: --out = fig.pdf: must end in .svg or .png",
        ),
        cli(
            "plot --dt 0",
            &["plot", "--preset", "ex1", "--out", "fig.svg", "--dt", "0"],
            "--dt",
            "error: --dt = 0: must be in (0, 1e-3] s",
        ),
        cli(
            "plot --dt negative",
            &["plot", "--preset", "ex1", "--out", "fig.svg", "--dt", "-1"],
            "--dt",
            "error: --dt = -1: must be in (0, 1e-3] s",
        ),
        cli(
            "plot --scale-m-h 0",
            &[
                "plot",
                "--preset",
                "ex1",
                "--out",
                "fig.svg",
                "--scale-m-h",
                "0",
            ],
            "--scale-m-h",
            "error: --scale-m-h = 0: must be a finite number > 0",
        ),
        cli(
            "plot --scale-m-phi NaN",
            &[
                "plot",
                "--preset",
                "ex1",
                "--out",
                "fig.svg",
                "--scale-m-phi",
                "nan",
            ],
            "--scale-m-phi",
            "error: --scale-m-phi = NaN: must be a finite number > 0",
        ),
        cli(
            "plot --no-sim with --kind scene",
            &[
                "plot", "--preset", "ex1", "--out", "fig.svg", "--kind", "scene", "--no-sim",
            ],
            "--kind",
            "error: --kind = scene: --no-sim, --scale-m-phi and --scale-m-h are for --kind moments",
        ),
        cli(
            "plot without --out",
            &["plot", "--preset", "ex1"],
            "--out",
            "error: the following required arguments were not provided: --out <FILE>",
        ),
        // --- atlas.
        cli(
            "atlas --out neither .svg nor .png",
            &["atlas", "--out", "atlas.pdf"],
            "--out",
            "error: --out = atlas.pdf: must end in .svg or .png",
        ),
        cli(
            "atlas --dt 0",
            &["atlas", "--out", "atlas.svg", "--dt", "0"],
            "--dt",
            "error: --dt = 0: must be in (0, 0.001] s",
        ),
        cli(
            "atlas --dt negative",
            &["atlas", "--out", "atlas.svg", "--dt", "-1"],
            "--dt",
            "error: --dt = -1: must be in (0, 0.001] s",
        ),
        cli(
            "atlas --dt too large",
            &["atlas", "--out", "atlas.svg", "--dt", "0.01"],
            "--dt",
            "error: --dt = 0.01: must be in (0, 0.001] s",
        ),
        cli(
            "atlas --duration negative",
            &["atlas", "--out", "atlas.svg", "--duration", "-1"],
            "--duration",
            "error: --duration = -1: must be in (0, 10] s",
        ),
        cli(
            "atlas --duration too long",
            &["atlas", "--out", "atlas.svg", "--duration", "100"],
            "--duration",
            "error: --duration = 100: must be in (0, 10] s",
        ),
        cli(
            "atlas --duration of too many steps",
            &[
                "atlas",
                "--out",
                "atlas.svg",
                "--duration",
                "10",
                "--dt",
                "1e-6",
            ],
            "--duration",
            "error: --duration = 10: asks for 10000000 steps per cell; at most 1000000 (raise --dt)",
        ),
        cli(
            "atlas --omega0 beyond 100 rad/s",
            &["atlas", "--out", "atlas.svg", "--omega0", "1000"],
            "--omega0",
            "error: --omega0 = 1000: must be in [-100, 100] rad/s",
        ),
        cli(
            "atlas --mu negative",
            &["atlas", "--out", "atlas.svg", "--mu", "-1"],
            "--mu",
            "error: --mu = -1: must be a finite number >= 0",
        ),
        cli(
            "atlas --h-mm with a zero step",
            &["atlas", "--out", "atlas.svg", "--h-mm", "0:10:0"],
            "--h-mm",
            "error: --h-mm = 0:10:0: STEP must be > 0",
        ),
        cli(
            "atlas --h-mm with h <= 0",
            &["atlas", "--out", "atlas.svg", "--h-mm", "-5:10:5"],
            "--h-mm",
            "error: --h-mm = -5:10:5: every h must be > 0 mm; -5 is not",
        ),
        cli(
            "atlas --l-mm beyond the object",
            &["atlas", "--out", "atlas.svg", "--l-mm", "-100:100:5"],
            "--l-mm",
            "error: --l-mm = -100:100:5: every |l| must be below H/2 = 60 mm; -100 is not",
        ),
        cli(
            "atlas grid of too many cells",
            &["atlas", "--out", "atlas.svg", "--h-mm", "1:100000:1"],
            "--h-mm",
            "error: --h-mm = 1:100000:1: with --l-mm asks for more than 20000 cells",
        ),
        Row {
            case: "atlas base scene without radial preload",
            example: r#"softgrasp atlas --scene FILE (contact 0 "delta_r0": 0)"#.into(),
            args: vec!["atlas", "--scene", "{FILE}", "--out", "atlas.svg"],
            file: Some(e0(r#""delta_r0": 2.0"#, r#""delta_r0": 0"#).into_bytes()),
            field: "contacts[0].delta_r0",
            message: "error: contacts[0].delta_r0 = 0: must be > 0 mm for the atlas: without a radial preload there is no grasp",
        },
        // --- demo gripper.
        cli(
            "demo --grip negative",
            &["demo", "gripper", "--grip", "-1"],
            "--grip",
            "error: --grip = -1: must be in (0, 100] N",
        ),
        cli(
            "demo --grip too large",
            &["demo", "gripper", "--grip", "1000"],
            "--grip",
            "error: --grip = 1000: must be in (0, 100] N",
        ),
        cli(
            "demo --dt 0",
            &["demo", "gripper", "--dt", "0"],
            "--dt",
            "error: --dt = 0: must be in (0, 0.001] s",
        ),
        cli(
            "demo --dt negative",
            &["demo", "gripper", "--dt", "-1"],
            "--dt",
            "error: --dt = -1: must be in (0, 0.001] s",
        ),
        cli(
            "demo --mu negative",
            &["demo", "gripper", "--mu", "-1"],
            "--mu",
            "error: --mu = -1: must be in [0, 10]",
        ),
        cli(
            "demo --t-after 0",
            &["demo", "gripper", "--t-after", "0"],
            "--t-after",
            "error: --t-after = 0: must be in (0, 10] s",
        ),
        cli(
            "demo --l-mm off the face",
            &["demo", "gripper", "--l-mm", "100"],
            "--l-mm",
            "error: --l-mm = 100: must be in [-50, 50] mm (the fingertip stays on the face)",
        ),
        cli(
            "demo --impulse too large",
            &["demo", "gripper", "--impulse", "1"],
            "--impulse",
            "error: --impulse = 1: must be in [-0.1, 0.1] N*m*s",
        ),
        cli(
            "demo of an unknown name",
            &["demo", "juggler"],
            "juggler",
            "error: invalid value 'juggler' for '<NAME>' [possible values: gripper]",
        ),
        // --- Added later (appended, so that row numbers stay).
        scene(
            "phi0 within 1e-9 deg of the fingertip's base",
            r#""phi0_deg": 1e-12"#,
            e0(r#""phi0_deg": 90.0"#, r#""phi0_deg": 1e-12"#),
            "contacts[0].phi0_deg",
            "error: contacts[0].phi0_deg = 1.000000e-12: must be at least 1e-9 deg from 0 and 180, where the shear law (14) is singular",
        ),
        scene(
            "a blank unknown key",
            r#"" ": 1"#,
            ex1(r#""name": "example-1","#, r#"" ": 1, "name": "example-1","#),
            "\" \"",
            r#"error: " ": unknown field ` `, expected one of `name`, `finger`, `object`, `contacts` (line 1, column 4)"#,
        ),
        cli(
            "a scene path that holds a newline",
            &["check", "--scene", "no\nsuch.json"],
            "--scene",
            r#"error: --scene = no\nsuch.json: cannot be read: No such file or directory (os error 2)"#,
        ),
        cli(
            "atlas --omega0 NaN",
            &["atlas", "--out", "atlas.svg", "--omega0", "nan"],
            "--omega0",
            "error: --omega0 = NaN: must be in [-100, 100] rad/s",
        ),
        cli(
            "atlas --h-mm of two parts",
            &["atlas", "--out", "atlas.svg", "--h-mm", "10:60"],
            "--h-mm",
            "error: --h-mm = 10:60: must be START:STOP:STEP in mm, e.g. -2:2:0.1",
        ),
        cli(
            "demo --impulse NaN",
            &["demo", "gripper", "--impulse", "nan"],
            "--impulse",
            "error: --impulse = NaN: must be in [-0.1, 0.1] N*m*s",
        ),
        scene(
            "a subnormal mass (its uniform inertia underflows to 0)",
            r#""mass": 5e-324"#,
            ex1(r#""mass": 0.3"#, r#""mass": 5e-324"#),
            "object.mass",
            "error: object.mass = 4.940656e-324: must be in [1e-9, 1e9] kg",
        ),
        scene(
            "inertia below 1e-18 kg·mm²",
            r#""inertia": 1e-20"#,
            ex1(r#""width": 100.0"#, r#""width": 100.0, "inertia": 1e-20"#),
            "object.inertia",
            "error: object.inertia = 1.000000e-20: must be in [1e-18, 1e21] kg*mm^2",
        ),
        scene(
            "a default inertia below 1e-18 kg·mm² (1 µg on a 20 nm square)",
            r#""mass": 1e-9, "polygon": [[1e-5, -1e-5], …], contacts with h = 1e-5 on a 1 nm finger"#,
            TINY.to_string(),
            "object.inertia",
            "error: object.inertia = 6.666667e-20: the uniform-density default for this mass and shape must be in [1e-18, 1e21] kg*mm^2; give object.inertia",
        ),
        cli(
            "bench --runs 0",
            &["bench", "--runs", "0"],
            "--runs",
            "error: --runs = 0: must be a whole number in [1, 100]",
        ),
        cli(
            "bench --runs negative",
            &["bench", "--runs", "-3"],
            "--runs",
            "error: --runs = -3: must be a whole number in [1, 100]",
        ),
        cli(
            "bench --runs beyond 100",
            &["bench", "--runs", "101"],
            "--runs",
            "error: --runs = 101: must be a whole number in [1, 100]",
        ),
        cli(
            "bench --runs not whole",
            &["bench", "--runs", "2.5"],
            "--runs",
            "error: invalid value '2.5' for '--runs <N>': invalid digit found in string",
        ),
        Row {
            case: "phi0 above 180 at the second contact, caught by sweep",
            example: r#""phi0_deg": 190 at contact 2; softgrasp sweep --scene FILE --theta-deg 0:1:1"#
                .to_string(),
            args: vec!["sweep", "--scene", "{FILE}", "--theta-deg", "0:1:1"],
            file: Some(e1(r#""phi0_deg": 90.0"#, r#""phi0_deg": 190"#).into_bytes()),
            field: "contacts[1].phi0_deg",
            message: "error: contacts[1].phi0_deg = 190: must be in (0, 180)",
        },
        cli(
            "a theta step fine enough for 10^8 rows",
            &["sweep", "--preset", "ex1", "--theta-deg", "0:100000:0.001"],
            "--theta-deg",
            "error: --theta-deg = 0:100000:0.001: asks for 100000001 rows; at most 100000 are allowed",
        ),
        cli(
            "an empty --theta-deg",
            &["sweep", "--preset", "ex1", "--theta-deg", ""],
            "--theta-deg",
            "error: --theta-deg: must be START:STOP:STEP in degrees, e.g. -2:2:0.1",
        ),
        scene(
            "wrong type in the shipped, multi-line ex1.json: the line is counted",
            r#""mass": "heavy" in scenes/ex1.json"#,
            EX1_FILE.replacen(r#""mass": 0.3"#, r#""mass": "heavy""#, 1),
            "object.mass",
            r#"error: object.mass: invalid type: string "heavy", expected f64 (line 4, column 28)"#,
        ),
        scene(
            "unknown object field",
            r#""colour": 1"#,
            ex1(r#""mass": 0.3"#, r#""mass": 0.3, "colour": 1"#),
            "object.colour",
            "error: object.colour: unknown field `colour`, expected one of `mass`, `height`, `width`, `polygon`, `inertia` (line 1, column 112)",
        ),
        cli(
            "sweep --format unknown",
            &["sweep", "--preset", "ex1", "--theta-deg", "0:1:1", "--format", "xml"],
            "--format",
            "error: invalid value 'xml' for '--format <FORMAT>' [possible values: csv, json]",
        ),
        fit_file(
            "fit data cell not a number, after a good line",
            "delta_r,phi_deg,delta_phi_deg,F_r,F_phi\n1,90,5,1.2,0.3\n1,90,abc,1.2,0.3\n",
            "--data line 3",
            "error: --data line 3, column delta_phi_deg = abc: must be a finite number",
        ),
        fit_file(
            "fit data phi outside (0, 180)",
            "delta_r,phi_deg,delta_phi_deg,F_r,F_phi\n1,190,5,1.2,0.3\n",
            "data[0].phi",
            "error: data[0].phi = 190: must be in (0, 180) deg (--data line 2)",
        ),
        Row {
            case: "fit without --radius or --scene",
            example: "softgrasp fit --data ok.csv".into(),
            args: vec!["fit", "--data", "{FILE}"],
            file: Some(format!("{FIT_HEADER}\n1,90,5,1.2,0.3\n2,80,-8,4.7,-1\n").into_bytes()),
            field: "--radius",
            message: "error: --radius: missing: give the fingertip radius r [mm] with --radius MM, or --scene FILE to take it from a scene",
        },
        fit_file(
            "fit data with one sample, fewer than the two coefficients",
            "delta_r,phi_deg,delta_phi_deg,F_r,F_phi\n1,90,5,1.2,0.3\n",
            "data",
            "error: data = 1 sample: needs at least 2 samples (k_r and k_phi): one sample fits any coefficient exactly and leaves no residual to judge it by",
        ),
        // --- balance.
        cli(
            "balance: a contact would have to pull",
            &["balance", "--preset", "ex1", "--g", "20", "--gravity-deg", "0", "--out", "b.json"],
            "contacts[1].delta_r0",
            "error: contacts[1].delta_r0: no balanced preload: contact 2 would have to pull, F_r = -1.2624782783865918 N <= 0, so it loses contact (delta_r <= 0)",
        ),
        cli(
            "balance: a shear beyond 180 deg",
            &["balance", "--preset", "ex1", "--g", "1000", "--out", "b.json"],
            "contacts[0].delta_phi0_deg",
            "error: contacts[0].delta_phi0_deg: no balanced preload: contact 1 would need F_phi = -149.99999999999997 N, a shear delta_phi = -487.95180722891564 deg beyond +-180",
        ),
        Row {
            case: "balance: friction exceeded at a contact that gives mu",
            example: r#""mu": 0.1 at contact 1; softgrasp balance --scene FILE --out b.json"#.into(),
            args: vec!["balance", "--scene", "{FILE}", "--out", "b.json"],
            file: Some(e0(r#""delta_r0": 2.0"#, r#""delta_r0": 2.0, "mu": 0.1"#).into_bytes()),
            field: "contacts[0].mu",
            message: "error: contacts[0].mu = 0.1: no balanced preload within friction: contact 1 would need |F_phi| = 1.4709975000000004 N against mu F_r = 0.47375217216134086 N",
        },
        Row {
            case: "balance: one contact",
            example: "a scene with one contact; softgrasp balance --scene FILE --out b.json".into(),
            args: vec!["balance", "--scene", "{FILE}", "--out", "b.json"],
            file: Some(ex1(&format!(", {{{c1}}}"), "").into_bytes()),
            field: "contacts",
            message: "error: contacts = 1 contact: balance needs at least two contacts: one contact's forces have no moment-free way to carry a weight and its own grip",
        },
        cli(
            "balance --g negative",
            &["balance", "--preset", "ex1", "--g", "-1", "--out", "b.json"],
            "--g",
            "error: --g = -1: must be a finite number >= 0 m/s^2",
        ),
        cli(
            "balance --gravity-deg not finite",
            &["balance", "--preset", "ex1", "--gravity-deg", "inf", "--out", "b.json"],
            "--gravity-deg",
            "error: --gravity-deg = inf: must be a finite number of degrees",
        ),
        cli(
            "balance without --out",
            &["balance", "--preset", "ex1"],
            "--out",
            "error: the following required arguments were not provided: --out <FILE>",
        ),
        // --- misspellings keep clap's tip and point to the help.
        cli(
            "a misspelt flag",
            &["check", "--scen", "x.json"],
            "--scen",
            "error: unexpected argument '--scen' (did you mean '--scene'?); see 'softgrasp check --help'",
        ),
        cli(
            "a misspelt subcommand",
            &["chek", "--preset", "ex1"],
            "chek",
            "error: unrecognized subcommand 'chek' (did you mean 'check'?); see 'softgrasp --help'",
        ),
        Row {
            case: "fit --scene with fingertips of different radii",
            example: r#"contact 2 with "finger": {"radius": 12, ...}; softgrasp fit --data d.csv --scene FILE"#.into(),
            args: vec!["fit", "--data", "d.csv", "--scene", "{FILE}"],
            file: Some(
                e1(
                    r#""delta_r0": 2.0"#,
                    r#""delta_r0": 2.0, "finger": {"radius": 12.0, "k_r": 0.377, "k_phi": 0.166}"#,
                )
                .into_bytes(),
            ),
            field: "--scene",
            message: "error: --scene = {FILE}: has fingertips of different radii; give the measured one with --radius MM",
        },
    ]
}

fn scratch(index: usize, bytes: &[u8]) -> PathBuf {
    scratch_file("cli_bad_input_table", &format!("row{index:03}.in"), bytes)
}

fn run(row: &Row, index: usize) -> (Output, String) {
    let file = row
        .file
        .as_ref()
        .map(|b| scratch(index, b).display().to_string())
        .unwrap_or_default();
    let args: Vec<String> = row
        .args
        .iter()
        .map(|a| a.replace("{FILE}", &file))
        .collect();
    let out = softgrasp_in(&scratch_dir(""), &args);
    (out, file)
}

#[test]
fn every_row_of_the_bad_input_table_exits_2_with_its_one_line() {
    let print = std::env::var_os("SOFTGRASP_PRINT_TABLE").is_some();
    let mut failures = Vec::new();
    for (i, row) in rows().iter().enumerate() {
        let (out, file) = run(row, i);
        let err = String::from_utf8_lossy(&out.stderr).into_owned();
        let line = err.trim_end().to_string();
        if print {
            let shown = if file.is_empty() {
                line.clone()
            } else {
                line.replace(&file, "FILE")
            };
            let example = row.example.replace('\n', "\\n");
            println!(
                "| {} | {} | `` {} `` | row {i} |",
                row.case,
                example.replace('|', "\\|"),
                shown.replace('|', "\\|")
            );
            continue;
        }
        let mut bad = |why: String| failures.push(format!("row {i} ({}): {why}", row.case));
        if out.status.code() != Some(2) {
            bad(format!("exit code {:?}, stderr {err:?}", out.status.code()));
        }
        if err.trim_end().lines().count() != 1 || !err.ends_with('\n') {
            bad(format!("not exactly one stderr line: {err:?}"));
        }
        if !err.starts_with("error: ") {
            bad(format!("does not start with 'error: ': {err:?}"));
        }
        if !line.contains(row.field) {
            bad(format!("does not name {:?}: {line:?}", row.field));
        }
        if err.contains("panicked") || err.contains("RUST_BACKTRACE") {
            bad(format!("panic: {err:?}"));
        }
        if !out.stdout.is_empty() {
            bad(format!(
                "stdout not empty: {:?}",
                String::from_utf8_lossy(&out.stdout)
            ));
        }
        let want = row.message.replace("{FILE}", &file);
        if line != want {
            bad(format!("message\n  got  {line:?}\n  want {want:?}"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn the_docs_table_lists_every_message() {
    let doc = include_str!("../docs/reliability.md");
    let mut missing = Vec::new();
    for (i, row) in rows().iter().enumerate() {
        let shown = row.message.replace("{FILE}", "FILE").replace('|', "\\|");
        if !doc.contains(&format!("`` {shown} `` | row {i} |")) {
            missing.push(format!("row {i}: {shown}"));
        }
    }
    assert!(
        missing.is_empty(),
        "docs/reliability.md lacks:\n{}",
        missing.join("\n")
    );
}
