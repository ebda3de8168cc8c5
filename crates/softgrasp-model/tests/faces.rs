//! Faces named by index, `h` left to the outline, and values copied from a
//! printout or an error message accepted: a face is found the way a user
//! writes it, and the validated scene is the one the exact values give.

use softgrasp_model::{InputError, Scene};

/// A regular hexagon, circumradius 40 mm: edge k runs from the vertex at
/// 60k deg to the next, so its outward normal is at 60k + 30 deg and its
/// distance from the COM is 40 cos 30 deg.
fn hexagon(contacts: &str) -> String {
    let v: Vec<String> = (0..6)
        .map(|k| {
            let a = (60.0 * f64::from(k)).to_radians();
            format!("[{}, {}]", 40.0 * a.cos(), 40.0 * a.sin())
        })
        .collect();
    format!(
        r#"{{"finger": {{"radius": 10.0, "k_r": 0.377, "k_phi": 0.166}},
  "object": {{"mass": 0.3, "polygon": [{}]}},
  "contacts": [{contacts}]}}"#,
        v.join(", ")
    )
}

/// The hexagon held at `l` on the face `face` says and at -12 mm on edge 3.
fn pair(l: f64, face: &str) -> String {
    hexagon(&format!(
        "{}, {}",
        contact(l, face),
        contact(-12.0, r#""face": 3"#)
    ))
}

fn contact(l: f64, face: &str) -> String {
    format!(r#"{{"l": {l}, "phi0_deg": 90, "delta_r0": 2, "delta_phi0_deg": 5, {face}}}"#)
}

fn apothem() -> f64 {
    // The edge from vertex 0 to vertex 1 as the scene computes it.
    let (a, b) = ((40.0, 0.0), (20.0, 40.0 * 60f64.to_radians().sin()));
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len = (dx * dx + dy * dy).sqrt();
    let (tx, ty) = (dx / len, dy / len);
    a.0 * ty - a.1 * tx
}

#[test]
fn a_face_named_by_index_without_h_is_the_edge_itself() {
    let by_index = Scene::from_json(&pair(5.0, r#""face": 0"#)).unwrap();
    assert_eq!(by_index.contact_edges, vec![0, 3]);
    let c = &by_index.contacts;
    assert!((c[0].face_angle - 30f64.to_radians()).abs() < 1e-12);
    assert!((c[1].face_angle.to_degrees().rem_euclid(360.0) - 210.0).abs() < 1e-9);
    // h is the edge's distance as the outline computes it.
    assert!((c[0].h - apothem()).abs() <= 1e-12 * apothem());
    assert!((c[1].h - c[0].h).abs() <= 1e-12 * apothem());
    // The spec keeps what the user wrote.
    assert_eq!(by_index.spec.contacts[0].h, None);
    assert_eq!(by_index.spec.contacts[0].face, Some(0));
}

#[test]
fn values_printed_to_six_digits_are_accepted_and_replaced_by_the_faces_own() {
    let exact = Scene::from_json(&pair(5.0, r#""face": 0"#)).unwrap();
    // `check` prints 34.6410 mm and 210.000 deg.
    let typed = Scene::from_json(&hexagon(&format!(
        "{}, {}",
        contact(5.0, r#""face_deg": 30.0000, "h": 34.6410"#),
        contact(-12.0, r#""face_deg": 210.000, "h": 34.6410"#)
    )))
    .unwrap();
    assert_eq!(typed.contact_edges, exact.contact_edges);
    for (a, b) in typed.contacts.iter().zip(&exact.contacts) {
        assert_eq!(a.h, b.h, "h snaps to the face's distance");
        let d = (a.face_angle - b.face_angle).rem_euclid(std::f64::consts::TAU);
        assert!(
            d.min(std::f64::consts::TAU - d) < 1e-12,
            "{} vs {}",
            a.face_angle,
            b.face_angle
        );
    }
}

/// The numbers of an error message's "allowed" part, as typed back.
fn numbers_after(e: &InputError, marker: &str) -> Vec<f64> {
    let line = e.to_string();
    let tail = &line[line.find(marker).expect("marker") + marker.len()..];
    tail.split(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-' || c == 'e'))
        .filter_map(|w| w.parse::<f64>().ok())
        .collect()
}

#[test]
fn an_h_typed_back_from_the_error_message_is_accepted() {
    // An h far off (a width instead of a half width): the message gives the
    // face's distance with all its digits.
    let e = Scene::from_json(&pair(5.0, r#""face": 0, "h": 69.28"#)).unwrap_err();
    assert_eq!(e.field, "contacts[0].h");
    let dist = numbers_after(&e, "lies ")[0];
    // The test's own apothem differs from the outline's by rounding only.
    assert!((dist - apothem()).abs() <= 1e-12 * dist, "{e}");
    let ok = Scene::from_json(&pair(5.0, &format!(r#""face": 0, "h": {dist}"#))).unwrap();
    // Typed back, it is the face's distance to the last bit.
    assert_eq!(ok.contacts[0].h, dist);
}

#[test]
fn a_face_deg_typed_back_from_the_error_message_is_accepted() {
    let e = Scene::from_json(&pair(5.0, r#""face_deg": 0"#)).unwrap_err();
    assert_eq!(e.field, "contacts[0].face_deg");
    let listed = numbers_after(&e, "normals are at [");
    assert_eq!(listed.len(), 6, "{e}");
    for (k, d) in listed.iter().enumerate() {
        let s = Scene::from_json(&pair(0.0, &format!(r#""face_deg": {d}"#))).unwrap();
        assert_eq!(s.contact_edges[0], k, "{d}");
    }
}

#[test]
fn a_face_index_the_outline_lacks_or_that_contradicts_face_deg_is_an_error() {
    let e = Scene::from_json(&pair(5.0, r#""face": 6"#)).unwrap_err();
    assert_eq!(
        e.to_string(),
        "contacts[0].face = 6: must be an edge index in 0..=5 (of object.polygon)"
    );
    let e = Scene::from_json(&pair(5.0, r#""face": 1, "face_deg": 30"#)).unwrap_err();
    assert_eq!(e.field, "contacts[0].face_deg");
    assert!(e.to_string().contains("at 90 deg"), "{e}");
}

const RECT: &str = r#"{"finger": {"radius": 10.0, "k_r": 0.377, "k_phi": 0.166},
  "object": {"mass": 0.3, "height": 120.0, "width": 100.0},
  "contacts": [
    {"l": 10.0, "h": 60.0, "phi0_deg": 90, "delta_r0": 2, "delta_phi0_deg": 5, "face": 1},
    {"l": 20.0, "h": 40.0, "phi0_deg": 90, "delta_r0": 2, "delta_phi0_deg": 5, "face": FACE},
    {"l": -20.0, "h": 60.0, "phi0_deg": 90, "delta_r0": 2, "delta_phi0_deg": 5, "face": 2}
  ]}"#;

#[test]
fn a_rectangle_takes_faces_by_index_and_still_needs_each_h() {
    let s = Scene::from_json(&RECT.replace("FACE", "0")).unwrap();
    assert_eq!(s.contact_edges, vec![1, 0, 2]);
    assert!((s.contacts[0].face_angle - 90f64.to_radians()).abs() < 1e-15);
    let e = Scene::from_json(&RECT.replace("FACE", "4")).unwrap_err();
    assert_eq!(
        e.to_string(),
        "contacts[1].face = 4: must be an edge index in 0..=3 (a rectangle: 0 right, 1 top, 2 left, 3 bottom)"
    );
    // A rectangle's side faces are placed by the contacts' h: it is required.
    let e =
        Scene::from_json(&RECT.replace("FACE", "0").replacen(r#""h": 40.0, "#, "", 1)).unwrap_err();
    assert_eq!(
        e.to_string(),
        "contacts[1].h: missing: this field is required"
    );
}
