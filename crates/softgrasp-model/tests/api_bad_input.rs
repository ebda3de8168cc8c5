//! Checks the bad input that only the API can give: a contact geometry with
//! L ≤ h (unreachable from a scene file, whose bounds keep L² − h² a normal
//! f64), and numbers beyond the scene bounds, which give an error or `None`
//! but never NaN or infinity.

use softgrasp_model::{ContactSetup, Fingertip, Grasp, SoftContact};
use std::f64::consts::PI;

#[test]
fn soft_contact_new_rejects_a_geometry_with_l_not_above_h() {
    // r = 1e-320 mm passes Fingertip::validate (finite, > 0) but is below
    // the scene bound MIN_RADIUS: L² − h² = r (2h + r) underflows to 0.
    let tip = Fingertip {
        radius: 1e-320,
        k_r: 1.0,
        k_phi: 1.0,
    };
    let setup = ContactSetup::new(tip, 0.0, 1e-10, PI / 2.0, 0.0, 0.0);
    let e = SoftContact::new(setup).unwrap_err();
    assert_eq!(e.field, "h");
    assert!(e.to_string().contains("needs L > h"), "{e}");
    let e = Grasp::new(&[setup]).unwrap_err();
    assert_eq!(e.field, "contacts[0].h");
    assert_eq!(
        e.to_string(),
        "contacts[0].h = 0.0000000001: the geometry needs L > h, but L = 0.0000000001 mm (L² − h² = 0 mm² in f64)"
    );
}

#[test]
fn a_preload_within_rounding_of_h_still_gives_l_above_h() {
    // r − δ_r(0) = 2⁻⁵² mm is half an ulp of h = 2 mm: the finger centre's
    // offset r − δ_r(0) + h rounds to h, and L = h in f64, yet L² − h² > 0.
    let tip = Fingertip {
        radius: 1.0,
        k_r: 1.0,
        k_phi: 1.0,
    };
    let delta_r0 = 1.0 - f64::EPSILON;
    assert_eq!(1.0 - delta_r0 + 2.0, 2.0);
    let setup = ContactSetup::new(tip, 0.0, 2.0, PI / 2.0, delta_r0, 0.1);
    let c = SoftContact::new(setup).unwrap();
    assert_eq!(c.big_l(), 2.0);
    let s = c.state(0.0);
    assert_eq!(s.r_a, f64::EPSILON);
    assert_eq!(s.delta_phi, Some(0.1));
    assert!(s.f_phi.is_some_and(f64::is_finite));
}

#[test]
fn beyond_the_scene_bounds_the_api_gives_an_error_or_none_not_infinity() {
    // r³ k_φ overflows: the fingertip is named.
    let tip = Fingertip {
        radius: 1e122,
        k_r: 1.0,
        k_phi: 1.0,
    };
    let setup = ContactSetup::new(tip, 0.0, 1.0, PI / 3.0, 1e121, 0.1);
    let e = Grasp::new(&[setup]).unwrap_err();
    assert_eq!(e.field, "contacts[0].fingertip.radius", "{e}");
    // φ(0) a subnormal: F_φ overflows at θ = 0, so there is no preload.
    let setup = ContactSetup::new(Fingertip::PAPER, 50.0, 50.0, 5e-324, 2.0, 0.1);
    let e = Grasp::new(&[setup]).unwrap_err();
    assert_eq!(e.field, "contacts[0].phi0");
    assert!(e.to_string().contains("overflows"), "{e}");
    // The force law itself: an overflow is its singularity, not infinity.
    let t = Fingertip::PAPER;
    assert_eq!(
        t.shear_force(1.0, 1e-320, 1.0),
        Err(softgrasp_model::ForceDomain::BaseReached)
    );
    assert_eq!(
        t.shear_force(1.0, PI - 1e-16, 1e300),
        Err(softgrasp_model::ForceDomain::BaseReached)
    );
}
