//! A validated scene written as JSON names the unit of every angle
//! (`phi0_rad`, ...) and reads back equal; JSON with the unit-less names of
//! earlier versions still reads.

use softgrasp_model::Scene;

#[test]
fn a_scenes_angles_say_radians_in_their_names_and_read_back() {
    let scene = Scene::preset("ex3").unwrap();
    let v = serde_json::to_value(&scene).unwrap();
    let c = &v["contacts"][0];
    for name in ["phi0_rad", "delta_phi0_rad", "face_angle_rad"] {
        assert!(c.get(name).is_some(), "{name} in {c}");
    }
    for name in ["phi0", "delta_phi0", "face_angle"] {
        assert!(c.get(name).is_none(), "{name} in {c}");
    }
    assert_eq!(c["phi0_rad"].as_f64().unwrap(), 30f64.to_radians());
    let back: Scene = serde_json::from_value(v).unwrap();
    assert_eq!(back, scene);
}

#[test]
fn the_unit_less_names_are_still_read() {
    let scene = Scene::preset("ex1").unwrap();
    let text = serde_json::to_string(&scene)
        .unwrap()
        .replace("\"phi0_rad\"", "\"phi0\"")
        .replace("\"delta_phi0_rad\"", "\"delta_phi0\"")
        .replace("\"face_angle_rad\"", "\"face_angle\"");
    let back: Scene = serde_json::from_str(&text).unwrap();
    assert_eq!(back, scene);
}
