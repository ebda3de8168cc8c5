//! Balanced preloads: the solved scene holds (2)-(3) with its weight, as an
//! independent evaluator (world geometry: forces from the contact law as
//! vectors, torques as cross products) recomputes it; the grip stays; the
//! least-change solution of three contacts is the least change; and a grasp
//! that cannot balance says which contact fails.

use softgrasp_model::balance::{Gravity, LEAST_CHANGE_NORM, balance};
use softgrasp_model::hard::STANDARD_GRAVITY;
use softgrasp_model::world::WorldGrasp;
use softgrasp_model::{Scene, Vec2};

/// Residual bounds of the issue: 1e-9 N and 1e-9 N·mm. The forces are ~10 N
/// and the lever arms ~100 mm, so rounding leaves ~1e-13; the preloads are
/// stored in degrees and mm, and the solver corrects the rounding of that
/// trip, so the bound has four orders of margin and still catches any sign,
/// frame or factor error (which would leave newtons).
const FORCE_TOL: f64 = 1e-9;
const MOMENT_TOL: f64 = 1e-9;

/// An asymmetric two-contact grasp: faces at 40 and 60 mm, contacts 30 mm
/// above and 45 mm above the COM, different fingertips and preloads.
const TWO: &str = r#"{
  "name": "uneven",
  "object": {"mass": 0.4, "height": 140.0, "width": 100.0},
  "contacts": [
    {"l": 30.0, "h": 40.0, "phi0_deg": 95.0, "delta_r0": 2.5, "delta_phi0_deg": 4.0,
     "finger": {"radius": 12.0, "k_r": 0.3, "k_phi": 0.2}},
    {"l": -45.0, "h": 60.0, "phi0_deg": 80.0, "delta_r0": 1.0, "delta_phi0_deg": -2.0,
     "finger": {"radius": 10.0, "k_r": 0.377, "k_phi": 0.166}}
  ]
}"#;

/// An equilateral triangle (inradius 30 mm) held on all three faces.
fn three() -> String {
    let s = 30.0 * 3f64.sqrt();
    format!(
        r#"{{
  "name": "triangle",
  "finger": {{"radius": 10.0, "k_r": 0.377, "k_phi": 0.166}},
  "object": {{"mass": 0.2, "polygon": [[{s}, -30.0], [0.0, 60.0], [-{s}, -30.0]]}},
  "contacts": [
    {{"l": 5.0, "h": 30.0, "phi0_deg": 90.0, "delta_r0": 1.5, "delta_phi0_deg": 1.0, "face_deg": 30}},
    {{"l": -10.0, "h": 30.0, "phi0_deg": 85.0, "delta_r0": 1.2, "delta_phi0_deg": 0.0, "face_deg": 150}},
    {{"l": 8.0, "h": 30.0, "phi0_deg": 100.0, "delta_r0": 1.0, "delta_phi0_deg": -1.0, "face_deg": 270}}
  ]
}}"#
    )
}

/// Net force \[N\] (with the weight) and moment \[N·mm\] at θ = 0 from the
/// world-geometry evaluator, which uses neither the closed form nor the
/// balance code.
fn world_residual(scene: &Scene, weight: Vec2) -> (Vec2, f64) {
    let w = WorldGrasp::from_setups(&scene.contacts)
        .evaluate(0.0)
        .unwrap();
    let force = w.contacts.iter().fold(weight, |a, c| a + c.force);
    (force, w.torque)
}

fn weight(scene: &Scene, g: f64, deg: f64) -> Vec2 {
    let d = deg.to_radians();
    Vec2::new(d.cos(), d.sin()) * (scene.mass * g)
}

fn assert_balanced(scene: &Scene, g: f64, deg: f64) {
    let (f, m) = world_residual(scene, weight(scene, g, deg));
    assert!(
        f.norm() < FORCE_TOL && m.abs() < MOMENT_TOL,
        "{}: residual ({}, {}) N, {m} N*mm",
        scene.name,
        f.x,
        f.y
    );
}

#[test]
fn two_uneven_contacts_balance_their_weight_exactly() {
    let scene = Scene::from_json(TWO).unwrap();
    // Unbalanced as given: the check is not vacuous.
    let (f, _) = world_residual(&scene, weight(&scene, STANDARD_GRAVITY, -90.0));
    assert!(f.norm() > 1.0, "{f:?}");
    let b = balance(&scene, Gravity::default()).unwrap();
    assert!(!b.least_change);
    assert_balanced(&b.scene, STANDARD_GRAVITY, -90.0);
    assert!(b.residual.force.norm() < FORCE_TOL && b.residual.moment.abs() < MOMENT_TOL);
    // The grip stays; φ(0), l and h stay.
    assert_eq!(b.scene.contacts[0].delta_r0, scene.contacts[0].delta_r0);
    for (a, c) in scene.contacts.iter().zip(&b.scene.contacts) {
        assert_eq!((a.phi0, a.l, a.h), (c.phi0, c.l, c.h));
    }
    // The solved scene's M(0) is zero on the scale of its terms too.
    assert!(b.scene.grasp().moments_at_zero().m.abs() < MOMENT_TOL);
}

#[test]
fn gravity_along_another_direction_and_strength_balances_too() {
    let scene = Scene::from_json(TWO).unwrap();
    let g = Gravity {
        g_m_per_s2: 3.7,
        direction_deg: -120.0,
    };
    let b = balance(&scene, g).unwrap();
    assert_balanced(&b.scene, 3.7, -120.0);
}

#[test]
fn three_contacts_balance_with_the_least_change_of_force() {
    let scene = Scene::from_json(&three()).unwrap();
    let b = balance(&scene, Gravity::default()).unwrap();
    assert!(b.least_change);
    assert!(LEAST_CHANGE_NORM.contains("Euclidean"));
    assert_balanced(&b.scene, STANDARD_GRAVITY, -90.0);
    assert_eq!(b.scene.contacts[0].delta_r0, scene.contacts[0].delta_r0);

    // Least change: moving the solution along any direction that keeps the
    // three equations (a null vector of A) makes the change larger. The
    // unknowns are F_r of contacts 2-3 and F_phi of contacts 1-3.
    let forces = |s: &Scene| -> Vec<f64> {
        let f: Vec<_> = s
            .grasp()
            .contacts()
            .iter()
            .map(|c| c.preload_forces())
            .collect();
        vec![f[1].f_r, f[2].f_r, f[0].f_phi, f[1].f_phi, f[2].f_phi]
    };
    let (x0, x) = (forces(&scene), forces(&b.scene));
    let cols: Vec<[f64; 3]> = {
        let c = &scene.contacts;
        let nn = |i: usize| c[i].normal();
        let tt = |i: usize| c[i].tangent();
        vec![
            [nn(1).x, nn(1).y, c[1].l],
            [nn(2).x, nn(2).y, c[2].l],
            [tt(0).x, tt(0).y, -c[0].h],
            [tt(1).x, tt(1).y, -c[1].h],
            [tt(2).x, tt(2).y, -c[2].h],
        ]
    };
    // The change x − x₀ is orthogonal to the null space of A, i.e. it lies
    // in A's row space: its projection off that space is rounding only.
    let d: Vec<f64> = x.iter().zip(&x0).map(|(a, b)| a - b).collect();
    let mut gram = [[0.0; 3]; 3];
    let mut rhs = [0.0; 3];
    for (c, di) in cols.iter().zip(&d) {
        for r in 0..3 {
            rhs[r] += c[r] * di;
            for q in 0..3 {
                gram[r][q] += c[r] * c[q];
            }
        }
    }
    let y = solve3_test(gram, rhs);
    let off: f64 = cols
        .iter()
        .zip(&d)
        .map(|(c, di)| (di - (c[0] * y[0] + c[1] * y[1] + c[2] * y[2])).powi(2))
        .sum::<f64>()
        .sqrt();
    let size = d.iter().map(|v| v * v).sum::<f64>().sqrt();
    assert!(size > 1e-3, "the scene was not already balanced: {size}");
    // The solved forces carry ~1e-15 relative rounding from the preloads'
    // trip through degrees; 1e-9 of the change is far above that and far
    // below any other solution of the equations.
    assert!(
        off <= 1e-9 * size,
        "change {size} N has {off} N off the row space"
    );
}

/// Cramer's rule for the test's own 3 × 3 solve.
fn solve3_test(m: [[f64; 3]; 3], b: [f64; 3]) -> [f64; 3] {
    let det = |a: [[f64; 3]; 3]| {
        a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
            - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
            + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0])
    };
    let d = det(m);
    let mut out = [0.0; 3];
    for (k, o) in out.iter_mut().enumerate() {
        let mut a = m;
        for r in 0..3 {
            a[r][k] = b[r];
        }
        *o = det(a) / d;
    }
    out
}

#[test]
fn a_contact_that_would_have_to_pull_is_named() {
    // Gravity along +x pulls the object away from the left finger: it would
    // need F_r = F_r,1 − m g < 0.
    let scene = Scene::from_json(TWO).unwrap();
    let e = balance(
        &scene,
        Gravity {
            g_m_per_s2: 100.0,
            direction_deg: 0.0,
        },
    )
    .unwrap_err();
    assert_eq!(e.field, "contacts[1].delta_r0");
    assert!(e.to_string().contains("contact 2"), "{e}");
    assert!(e.to_string().contains("loses contact"), "{e}");
    assert!(!e.to_string().contains('\n'));
}

#[test]
fn a_contact_pushed_to_its_centre_is_named() {
    let scene = Scene::from_json(TWO).unwrap();
    let e = balance(
        &scene,
        Gravity {
            g_m_per_s2: 2000.0,
            direction_deg: 180.0,
        },
    )
    .unwrap_err();
    assert_eq!(e.field, "contacts[1].delta_r0");
    assert!(e.to_string().contains("fingertip radius"), "{e}");
}

#[test]
fn friction_exceeded_is_an_error_only_when_mu_is_given() {
    let with_mu = TWO.replacen(
        r#""delta_phi0_deg": 4.0,"#,
        r#""delta_phi0_deg": 4.0, "mu": 0.05,"#,
        1,
    );
    let scene = Scene::from_json(&with_mu).unwrap();
    let e = balance(&scene, Gravity::default()).unwrap_err();
    assert_eq!(e.field, "contacts[0].mu");
    assert!(e.to_string().contains("contact 1"), "{e}");
    assert!(balance(&Scene::from_json(TWO).unwrap(), Gravity::default()).is_ok());
}

#[test]
fn bad_gravity_is_an_error() {
    let scene = Scene::from_json(TWO).unwrap();
    for (g, d, field) in [
        (-1.0, -90.0, "g"),
        (f64::NAN, -90.0, "g"),
        (9.8, f64::INFINITY, "gravity_deg"),
    ] {
        let e = balance(
            &scene,
            Gravity {
                g_m_per_s2: g,
                direction_deg: d,
            },
        )
        .unwrap_err();
        assert_eq!(e.field, field);
    }
}

#[test]
fn the_papers_example_1_balances_with_its_shear_reversed() {
    // Example 1 leaves (0, -6.15) N before the weight: both shears push the
    // object down. Balanced, they must carry m g = 2.94 N up, half each by
    // symmetry, so δ_φ(0) flips sign at both contacts.
    let scene = Scene::preset("ex1").unwrap();
    let b = balance(&scene, Gravity::default()).unwrap();
    assert_balanced(&b.scene, STANDARD_GRAVITY, -90.0);
    let d: Vec<f64> = b.scene.contacts.iter().map(|c| c.delta_phi0).collect();
    assert!(d[0] < 0.0 && d[1] > 0.0, "{d:?}");
    assert!((d[0] + d[1]).abs() < 1e-12, "symmetric: {d:?}");
}
