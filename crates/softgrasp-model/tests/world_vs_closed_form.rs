//! Checks that the world-geometry evaluator (fixed finger centres, rolling
//! law integrated numerically, torques as cross products) agrees with the
//! closed form (17)-(37) over whole valid ranges, for the paper's examples
//! and for polygon objects with 3-4 contacts on faces of other directions.

use softgrasp_model::world::WorldGrasp;
use softgrasp_model::{Grasp, Regime, Scene};

/// Relative tolerance. The world evaluator stops its Romberg table at a
/// relative change of 1e-14 and the closed form has a few ulps of rounding in
/// its logarithms; 1e-9 leaves five orders of margin while still catching any
/// sign, frame or factor error.
const REL: f64 = 1e-9;

/// `|a − b| ≤ REL · scale`, with `scale` the natural size of the quantity.
fn assert_close(what: &str, world: f64, closed: f64, scale: f64) {
    assert!(
        (world - closed).abs() <= REL * scale,
        "{what}: world {world} vs closed form {closed} (scale {scale})"
    );
}

/// `n` points strictly inside the grasp's valid range (cell midpoints
/// would include 0; these are k/(n+1) of the way, k = 1..n).
fn interior(grasp: &Grasp, n: usize) -> Vec<f64> {
    let r = grasp.valid_range();
    (1..=n)
        .map(|k| r.lo.theta + r.width() * k as f64 / (n + 1) as f64)
        .collect()
}

/// Compares everything the two evaluators share at each θ.
fn compare(scene: &Scene, thetas: &[f64]) {
    let grasp = scene.grasp();
    let world = WorldGrasp::from_setups(&scene.contacts);
    for &theta in thetas {
        let closed = grasp.state(theta);
        assert!(closed.valid, "{theta} inside the range");
        let m = closed.moments.unwrap();
        let w = world.evaluate(theta).unwrap();
        let at = |q: &str| format!("{} θ = {theta:e}: {q}", scene.name);

        // Moments: compare on the scale of the terms that are summed (M can
        // be ~0 by cancellation, so |M| itself is no scale).
        let torque_scale: f64 = w
            .contacts
            .iter()
            .map(|c| c.torque_r.abs() + c.torque_phi.abs())
            .sum();
        assert_close(&at("M"), w.torque, m.m, torque_scale);
        assert_close(&at("M_r"), w.torque_r, m.m_r, torque_scale);
        assert_close(&at("M_phi"), w.torque_phi, m.m_phi, torque_scale);

        for (i, (wc, cc)) in w.contacts.iter().zip(&closed.contacts).enumerate() {
            let setup = &scene.contacts[i];
            let r = setup.fingertip.radius;
            assert_eq!(cc.regime, Regime::Touching, "{}", at("regime"));
            // Angles on the scale of 1 rad, lengths on the fingertip radius,
            // forces on the larger of the contact's two preload forces.
            let f_scale = cc.f_r.max(cc.f_phi.unwrap().abs()).max(1e-3);
            assert_close(&at(&format!("phi{i}")), wc.phi, cc.phi.unwrap(), 1.0);
            assert_close(
                &at(&format!("delta_phi{i}")),
                wc.delta_phi,
                cc.delta_phi.unwrap(),
                1.0,
            );
            assert_close(&at(&format!("psi{i}")), wc.psi, cc.psi().unwrap(), 1.0);
            assert_close(&at(&format!("delta_r{i}")), wc.delta_r, cc.delta_r, r);
            assert_close(&at(&format!("r_a{i}")), wc.r_a, cc.r_a, r);
            assert_close(&at(&format!("s{i}")), wc.s, cc.lever, setup.l.abs().max(r));
            assert_close(&at(&format!("f_r{i}")), wc.f_r, cc.f_r, f_scale);
            assert_close(
                &at(&format!("f_phi{i}")),
                wc.f_phi,
                cc.f_phi.unwrap(),
                f_scale,
            );
            // The per-contact torques are (26) and (27) exactly.
            assert_close(
                &at(&format!("torque_r{i}")),
                wc.torque_r,
                cc.moment_r(),
                torque_scale,
            );
            assert_close(
                &at(&format!("torque_phi{i}")),
                wc.torque_phi,
                -setup.h * cc.f_phi.unwrap(),
                torque_scale,
            );
        }
    }
}

#[test]
fn world_matches_closed_form_over_each_presets_valid_range() {
    for preset in ["ex1", "ex2", "ex3"] {
        let scene = Scene::preset(preset).unwrap();
        compare(&scene, &interior(scene.grasp(), 41));
    }
}

#[test]
fn closed_form_psi_turns_with_the_object() {
    // (31): ψ = φ − δ_φ advances exactly by θ.
    for preset in ["ex1", "ex2", "ex3"] {
        let scene = Scene::preset(preset).unwrap();
        let grasp = scene.grasp();
        let psi0: Vec<f64> = grasp
            .state(0.0)
            .contacts
            .iter()
            .map(|c| c.psi().unwrap())
            .collect();
        for theta in interior(grasp, 9) {
            for (c, p0) in grasp.state(theta).contacts.iter().zip(&psi0) {
                // φ and δ_φ share the same increment, which cancels; what is
                // left is φ(0) + θ − δ_φ(0) rounded: a few ulps of 2 rad.
                assert!((c.psi().unwrap() - p0 - theta).abs() < 1e-14);
            }
        }
    }
}

/// Formats a number so that JSON reads back the same f64.
fn num(x: f64) -> String {
    format!("{x:?}")
}

/// A regular hexagon of circumradius `big_r` \[mm\], vertices at
/// −30° + 60° k, so that its edge normals lie at 0°, 60°, …, 300°; apothem
/// `big_r cos 30°`, half edge `big_r / 2`.
fn hexagon(big_r: f64) -> Vec<[f64; 2]> {
    (0..6)
        .map(|k| {
            let a = (-30.0 + 60.0 * f64::from(k)).to_radians();
            [big_r * a.cos(), big_r * a.sin()]
        })
        .collect()
}

/// A 2a × 2b rectangle turned by `alpha_deg`, CCW from its lower right corner;
/// edge normals at α, α + 90°, α + 180°, α + 270°, at distances a, b, a, b.
fn rotated_rectangle(a: f64, b: f64, alpha_deg: f64) -> Vec<[f64; 2]> {
    let (s, c) = alpha_deg.to_radians().sin_cos();
    [(a, -b), (a, b), (-a, b), (-a, -b)]
        .iter()
        .map(|&(x, y)| [c * x - s * y, s * x + c * y])
        .collect()
}

struct ContactRow {
    face_deg: f64,
    h: f64,
    l: f64,
    phi0_deg: f64,
    delta_r0: f64,
    delta_phi0_deg: f64,
    radius: f64,
}

fn polygon_scene(name: &str, polygon: &[[f64; 2]], contacts: &[ContactRow]) -> Scene {
    let poly: Vec<String> = polygon
        .iter()
        .map(|p| format!("[{}, {}]", num(p[0]), num(p[1])))
        .collect();
    let cs: Vec<String> = contacts
        .iter()
        .map(|c| {
            format!(
                r#"{{"face_deg": {}, "h": {}, "l": {}, "phi0_deg": {}, "delta_r0": {}, "delta_phi0_deg": {},
                    "finger": {{"radius": {}, "k_r": 0.377, "k_phi": 0.166}}}}"#,
                num(c.face_deg),
                num(c.h),
                num(c.l),
                num(c.phi0_deg),
                num(c.delta_r0),
                num(c.delta_phi0_deg),
                num(c.radius)
            )
        })
        .collect();
    let json = format!(
        r#"{{"name": "{name}", "object": {{"mass": 0.2, "polygon": [{}]}}, "contacts": [{}]}}"#,
        poly.join(", "),
        cs.join(", ")
    );
    Scene::from_json(&json).unwrap_or_else(|e| panic!("{name}: {e}"))
}

#[test]
fn world_matches_closed_form_for_three_fingers_on_a_hexagon() {
    let big_r = 40.0;
    let apothem = big_r * 30f64.to_radians().cos();
    let row = |face_deg, l, phi0_deg, delta_r0, delta_phi0_deg, radius| ContactRow {
        face_deg,
        h: apothem,
        l,
        phi0_deg,
        delta_r0,
        delta_phi0_deg,
        radius,
    };
    // Faces at 0°, 120°, 240°; each l inside the half edge (±20 mm).
    let scene = polygon_scene(
        "hexagon-3",
        &hexagon(big_r),
        &[
            row(0.0, 5.0, 80.0, 1.5, 4.0, 10.0),
            row(120.0, -8.0, 100.0, 2.5, -3.0, 8.0),
            row(240.0, 12.0, 60.0, 1.0, 12.0, 12.0),
        ],
    );
    // The scene put each contact on the edge whose outward normal is its
    // face_deg, at the edge's distance: check the geometry it derived.
    for (i, s) in scene.contacts.iter().enumerate() {
        let e = scene.contact_edges[i];
        let (a, b) = (scene.polygon[e], scene.polygon[(e + 1) % 6]);
        let normal = s.normal();
        assert!(
            (a.dot(normal) - s.h).abs() < 1e-12,
            "h is the edge distance"
        );
        assert!((b.dot(normal) - s.h).abs() < 1e-12);
        let (s_a, s_b) = (a.dot(s.tangent()), b.dot(s.tangent()));
        assert!(s_a < s.l && s.l < s_b, "l lies on the edge");
        assert!((s_a + big_r / 2.0).abs() < 1e-12 && (s_b - big_r / 2.0).abs() < 1e-12);
    }
    compare(&scene, &interior(scene.grasp(), 41));
}

#[test]
fn world_matches_closed_form_for_four_fingers_on_a_turned_rectangle() {
    let (a, b, alpha) = (30.0, 50.0, 30.0);
    let row = |face_deg, h, l, phi0_deg, delta_phi0_deg| ContactRow {
        face_deg,
        h,
        l,
        phi0_deg,
        delta_r0: 2.0,
        delta_phi0_deg,
        radius: 10.0,
    };
    // Two long faces (h = a, |l| < b) and two short ones (h = b, |l| < a).
    let scene = polygon_scene(
        "rectangle-4",
        &rotated_rectangle(a, b, alpha),
        &[
            row(alpha, a, 30.0, 90.0, 10.0),
            row(alpha + 180.0, a, -30.0, 90.0, -10.0),
            row(alpha + 90.0, b, 10.0, 70.0, 5.0),
            row(alpha + 270.0 - 360.0, b, -20.0, 120.0, -15.0),
        ],
    );
    assert_eq!(scene.contact_edges, vec![0, 2, 1, 3]);
    compare(&scene, &interior(scene.grasp(), 41));
}

#[test]
fn closed_form_does_not_depend_on_the_face_direction_but_world_geometry_does() {
    // The same contact on a face turned by 37°: the closed form is unchanged
    // (it only sees h, l, r, …), the world points and forces turn with it,
    // and the world torques and angles agree again.
    let scene = Scene::preset("ex1").unwrap();
    let turned: Vec<_> = scene
        .contacts
        .iter()
        .map(|s| s.with_face_angle(s.face_angle + 37f64.to_radians()))
        .collect();
    let g0 = scene.grasp();
    let g1 = Grasp::new(&turned).unwrap();
    let (w0, w1) = (
        WorldGrasp::from_setups(&scene.contacts),
        WorldGrasp::from_setups(&turned),
    );
    for theta in interior(g0, 7) {
        assert_eq!(g0.state(theta).contacts, g1.state(theta).contacts);
        let (a, b) = (w0.evaluate(theta).unwrap(), w1.evaluate(theta).unwrap());
        // Rotating every vector by 37° changes the rounding only.
        assert!((a.torque - b.torque).abs() < 1e-9 * 500.0);
        for (ca, cb) in a.contacts.iter().zip(&b.contacts) {
            let p = ca.point.rotated(37f64.to_radians());
            assert!((p - cb.point).norm() < 1e-12 * 100.0);
            assert!((ca.phi - cb.phi).abs() < 1e-12);
        }
    }
}
