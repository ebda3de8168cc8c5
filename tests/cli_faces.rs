//! A face named by `face_deg` and `h` that the command rejects is accepted
//! once the numbers its message prints are typed back: every number in a
//! message prints so that it reads back as the value it stands for.

mod support;

use support::{scratch_file, softgrasp};

/// The numbers of `line` after `marker`, as a user would copy them.
fn numbers_after(line: &str, marker: &str) -> Vec<f64> {
    let Some(at) = line.find(marker) else {
        return Vec::new();
    };
    line[at + marker.len()..]
        .split(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-' || c == 'e'))
        .filter_map(|w| w.parse::<f64>().ok())
        .collect()
}

/// The contact index and the key of a `contacts[i].key` field.
fn contact_field(line: &str) -> Option<(usize, String)> {
    let rest = line.strip_prefix("error: contacts[")?;
    let (i, rest) = rest.split_once("].")?;
    let key: String = rest
        .chars()
        .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
        .collect();
    Some((i.parse().ok()?, key))
}

#[test]
fn a_face_typed_back_from_the_error_message_is_accepted() {
    // The triangle of examples/scenes with its faces written out by hand:
    // one normal off by 0.1 deg, one distance off by 1 mm, and the two
    // others as a user types them (30 mm, while the outline's rounded
    // vertices put the faces 1e-7 mm nearer).
    let mut scene: serde_json::Value = serde_json::from_str(
        r#"{
          "name": "triangle-typed",
          "finger": {"radius": 10.0, "k_r": 0.377, "k_phi": 0.166},
          "object": {"mass": 0.2, "polygon": [[0.0, 60.0], [-51.961524, -30.0], [51.961524, -30.0]]},
          "contacts": [
            {"face_deg": 29.9, "h": 31.0, "l": 0.0, "phi0_deg": 90.0, "delta_r0": 1.5, "delta_phi0_deg": 5.0},
            {"face_deg": 150.0, "h": 30.0, "l": 0.0, "phi0_deg": 90.0, "delta_r0": 1.5, "delta_phi0_deg": -5.0},
            {"face_deg": 270.0, "h": 30.0, "l": 0.0, "phi0_deg": 90.0, "delta_r0": 1.5, "delta_phi0_deg": 0.0}
          ]
        }"#,
    )
    .unwrap();
    let mut seen: Vec<String> = Vec::new();
    // Each round mends the one field the message names; six fields at most.
    for _ in 0..=6 {
        let path = scratch_file("cli_faces", "typed.json", scene.to_string().as_bytes());
        let out = softgrasp(&["check", "--scene", path.to_str().unwrap()]);
        if out.status.success() {
            return;
        }
        let err = String::from_utf8_lossy(&out.stderr).trim().to_owned();
        assert!(
            !seen.contains(&err),
            "the value typed back from the message is rejected again: {err}"
        );
        let (i, key) = contact_field(&err).unwrap_or_else(|| panic!("{err}"));
        let contact = &mut scene["contacts"][i];
        let value = match key.as_str() {
            "h" => numbers_after(&err, "lies ")[0],
            "face_deg" => {
                let now = contact["face_deg"].as_f64().unwrap();
                numbers_after(&err, "normals are at [")
                    .into_iter()
                    .min_by(|a, b| (a - now).abs().total_cmp(&(b - now).abs()))
                    .unwrap_or_else(|| panic!("{err}"))
            }
            _ => panic!("{err}"),
        };
        contact[key.as_str()] = value.into();
        seen.push(err);
    }
    panic!("still rejected after mending every face: {seen:?}");
}
