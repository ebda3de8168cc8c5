//! The semicircular soft fingertip and its force law, (13)–(14) of the paper.
//!
//! This is the one place the force law lives; the closed-form model, the
//! world-geometry evaluator and the Rapier plugin all call it: the forces,
//! their stiffness, the regularisation near the fingertip's base and the
//! Coulomb cap of the [crate docs](crate#the-rolling-law-in-a-simulator).

use crate::error::{InputError, positive};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Margin \[rad\] (5°) inside (0, π) at which a simulator evaluates the shear
/// law (14) once the material angle φ reaches the fingertip's base, where
/// (14) is singular (see [`regularised_phi`]).
///
/// Within it, 1/(φ (π − φ)) is held at its value 5° from the base (9.3 times
/// its value at the apex): a contact pushed past the base then stays as stiff
/// as the law is 5° before it, instead of growing ~800 times stiffer and
/// launching the body in one step.
pub const BASE_MARGIN: f64 = 5.0 * PI / 180.0;

/// The material angle φ \[rad\] at which a simulator evaluates (14): φ
/// itself in \[[`BASE_MARGIN`], π − [`BASE_MARGIN`]\], the nearer end of that
/// interval beyond it.
#[must_use]
#[inline]
pub fn regularised_phi(phi: f64) -> f64 {
    phi.clamp(BASE_MARGIN, PI - BASE_MARGIN)
}

/// Whether φ \[rad\] lies within [`BASE_MARGIN`] of the fingertip's base
/// (0 or π), where [`regularised_phi`] holds the shear law.
#[must_use]
#[inline]
pub fn at_base(phi: f64) -> bool {
    phi <= BASE_MARGIN || phi >= PI - BASE_MARGIN
}

/// The angular weight w = φ (π − φ) \[rad²\] of (14): F_φ ∝ δ_φ / w.
#[must_use]
#[inline]
pub fn shear_weight(phi: f64) -> f64 {
    phi * (PI - phi)
}

/// The Coulomb cap of a sticking contact's shear, |F_φ| ≤ μ F_r (an
/// extension: the paper leaves slip to future work; see the
/// [crate docs](crate#the-rolling-law-in-a-simulator)).
///
/// Returns `None` while |F_φ| ≤ μ F_r (the contact sticks). Otherwise the
/// contact slips: F_φ becomes μ F_r with the sign of F_φ, and δ_φ is scaled
/// by the same factor, so that the law (14) gives the capped force at the
/// new shear (F_φ is linear in δ_φ).
#[must_use]
#[inline]
pub fn friction_cap(mu: f64, f_r: f64, f_phi: f64) -> Option<Slip> {
    let limit = mu * f_r;
    if f_phi.abs() > limit {
        let shear_scale = if f_phi != 0.0 {
            limit / f_phi.abs()
        } else {
            0.0
        };
        Some(Slip {
            f_phi: limit.copysign(f_phi),
            shear_scale,
        })
    } else {
        None
    }
}

/// A contact that reached its Coulomb cap (see [`friction_cap`]).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Slip {
    /// The capped shear force ±μ F_r \[N\], with the sign of the uncapped F_φ.
    pub f_phi: f64,
    /// The factor in \[0, 1) that takes δ_φ to the shear of the capped force.
    pub shear_scale: f64,
}

/// A semicircular soft fingertip (Fig. 4 of the paper).
///
/// | field | symbol | unit |
/// |---|---|---|
/// | `radius` | r | mm |
/// | `k_r` | k_r | N/mm² |
/// | `k_phi` | k_φ | N/mm² |
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Fingertip {
    /// Fingertip radius r \[mm\].
    pub radius: f64,
    /// Radial stiffness coefficient k_r \[N/mm²\] of (13).
    pub k_r: f64,
    /// Angular (shear) stiffness coefficient k_φ \[N/mm²\] of (14).
    pub k_phi: f64,
}

/// The two force components of one contact, in the contact frame Σ_C
/// (x_C along the contact normal into the object, y_C = x_C turned by +90°).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ContactForces {
    /// Radial force F_r \[N\] along x_C, (13).
    pub f_r: f64,
    /// Shear force F_φ \[N\] along y_C, (14).
    pub f_phi: f64,
}

/// Why the force law cannot be evaluated at a state.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum ForceDomain {
    /// φ ∉ (0, π): the contact has reached the base of the half disc, where
    /// (14) is singular.
    BaseReached,
    /// δ_r ≥ r: the finger centre is at or beyond the object surface, where
    /// (14) is singular.
    CentreInside,
}

/// Partial derivatives of (13)–(14) at one state.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ForceJacobian {
    /// ∂F_r/∂δ_r \[N/mm\].
    pub df_r_ddelta_r: f64,
    /// ∂F_φ/∂δ_r \[N/mm\].
    pub df_phi_ddelta_r: f64,
    /// ∂F_φ/∂φ \[N/rad\].
    pub df_phi_dphi: f64,
    /// ∂F_φ/∂δ_φ \[N/rad\].
    pub df_phi_ddelta_phi: f64,
}

impl Fingertip {
    /// The fingertip of the paper's Appendix B (r = 10 mm, k_r = 0.377,
    /// k_φ = 0.166 N/mm²), used by all three examples.
    pub const PAPER: Fingertip = Fingertip {
        radius: 10.0,
        k_r: 0.377,
        k_phi: 0.166,
    };

    /// A fingertip, checked: every field finite and > 0.
    pub fn new(radius: f64, k_r: f64, k_phi: f64) -> Result<Self, InputError> {
        let f = Fingertip { radius, k_r, k_phi };
        f.validate()?;
        Ok(f)
    }

    /// Checks that every field is finite and > 0; the error names the field.
    pub fn validate(&self) -> Result<(), InputError> {
        positive("radius", self.radius)?;
        positive("k_r", self.k_r)?;
        positive("k_phi", self.k_phi)?;
        Ok(())
    }

    /// The constant (2/3) k_φ π r³ \[N·mm\] of (14).
    #[must_use]
    pub fn shear_coefficient(&self) -> f64 {
        2.0 / 3.0 * self.k_phi * PI * self.radius.powi(3)
    }

    /// Radial force (13): F_r = k_r π δ_r² \[N\] for δ_r > 0, and 0 when the
    /// contact is lost (δ_r ≤ 0).
    #[must_use]
    #[inline]
    pub fn radial_force(&self, delta_r: f64) -> f64 {
        if delta_r > 0.0 {
            self.k_r * PI * delta_r * delta_r
        } else {
            0.0
        }
    }

    /// Shear force (14):
    ///
    /// F_φ = (2/3) k_φ π r³ · δ_φ / (φ (π − φ)) · 1 / (r − δ_r)  \[N\],
    ///
    /// with φ and δ_φ in rad and δ_r in mm. A lost contact (δ_r ≤ 0) gives 0.
    /// Outside its domain (φ ∉ (0, π) or δ_r ≥ r) the law is singular and
    /// the reason is returned instead of a number; so it is where the value
    /// overflows `f64` (φ or r − δ_r within rounding of 0), with the nearer
    /// of the two singularities as the reason.
    #[inline]
    pub fn shear_force(&self, delta_r: f64, phi: f64, delta_phi: f64) -> Result<f64, ForceDomain> {
        self.shear_force_with(self.shear_coefficient(), delta_r, phi, delta_phi)
    }

    /// [`Self::shear_force`] with its constant (2/3) k_φ π r³ \[N·mm\]
    /// precomputed by the caller (`coefficient` must be
    /// [`Self::shear_coefficient`]).
    #[inline]
    pub fn shear_force_with(
        &self,
        coefficient: f64,
        delta_r: f64,
        phi: f64,
        delta_phi: f64,
    ) -> Result<f64, ForceDomain> {
        if delta_r <= 0.0 {
            return Ok(0.0);
        }
        let r_a = self.radius - delta_r;
        if r_a <= 0.0 {
            return Err(ForceDomain::CentreInside);
        }
        if phi <= 0.0 || phi >= PI {
            return Err(ForceDomain::BaseReached);
        }
        let f = coefficient * delta_phi / (phi * (PI - phi) * r_a);
        if f.is_finite() {
            Ok(f)
        } else if phi.min(PI - phi) / PI <= r_a / self.radius {
            Err(ForceDomain::BaseReached)
        } else {
            Err(ForceDomain::CentreInside)
        }
    }

    /// Radial stiffness ∂F_r/∂δ_r = 2 k_r π δ_r \[N/mm\], from (13) (δ_r > 0).
    #[must_use]
    #[inline]
    pub fn radial_stiffness(&self, delta_r: f64) -> f64 {
        2.0 * self.k_r * PI * delta_r
    }

    /// Stiffness of a contact against a small displacement of the finger
    /// centre \[N/mm\], normal plus tangential, for a stability estimate
    /// (the modes of a body on its contacts):
    ///
    /// k = ∂F_r/∂δ_r + ∂F_φ/∂(r_a δ_φ) = 2 k_r π δ_r + c / (w r_a²),
    ///
    /// from (13) and (14), with c = [`Self::shear_coefficient`], w =
    /// [`shear_weight`] and r_a δ_φ the arc the shear displaces the contact
    /// by. `inv_w_r_a2` is 1/(w r_a²) \[1/(rad²·mm²)\], given by the caller
    /// (a simulator may take one r_a from each end of its step); 0 leaves the
    /// radial part alone, for a contact whose shear law is not applied.
    #[must_use]
    #[inline]
    pub fn contact_stiffness(&self, delta_r: f64, coefficient: f64, inv_w_r_a2: f64) -> f64 {
        self.radial_stiffness(delta_r) + coefficient * inv_w_r_a2
    }

    /// Both components of (13)–(14) at the state (δ_r \[mm\], φ \[rad\], δ_φ \[rad\]).
    pub fn forces(
        &self,
        delta_r: f64,
        phi: f64,
        delta_phi: f64,
    ) -> Result<ContactForces, ForceDomain> {
        Ok(ContactForces {
            f_r: self.radial_force(delta_r),
            f_phi: self.shear_force(delta_r, phi, delta_phi)?,
        })
    }

    /// Partial derivatives of (13)–(14) at a state inside the domain
    /// (0 < δ_r < r, 0 < φ < π); zero for a lost contact.
    pub fn jacobian(
        &self,
        delta_r: f64,
        phi: f64,
        delta_phi: f64,
    ) -> Result<ForceJacobian, ForceDomain> {
        let f_phi = self.shear_force(delta_r, phi, delta_phi)?;
        if delta_r <= 0.0 {
            return Ok(ForceJacobian::default());
        }
        let r_a = self.radius - delta_r;
        let w = shear_weight(phi);
        Ok(ForceJacobian {
            df_r_ddelta_r: self.radial_stiffness(delta_r),
            df_phi_ddelta_r: f_phi / r_a,
            df_phi_dphi: -f_phi * (PI - 2.0 * phi) / w,
            df_phi_ddelta_phi: self.shear_coefficient() / (w * r_a),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn radial_force_of_13_at_the_papers_preload() {
        // δ_r = 2 mm: F_r = 0.377 · π · 4 = 4.7375 N.
        let f = Fingertip::PAPER.radial_force(2.0);
        assert!((f - 0.377 * PI * 4.0).abs() < 1e-15);
        assert_eq!(Fingertip::PAPER.radial_force(-0.1), 0.0);
    }

    #[test]
    fn shear_force_of_14_is_singular_at_the_base_and_zero_when_lost() {
        let t = Fingertip::PAPER;
        assert_eq!(t.shear_force(1.0, 0.0, 0.1), Err(ForceDomain::BaseReached));
        assert_eq!(t.shear_force(1.0, PI, 0.1), Err(ForceDomain::BaseReached));
        assert_eq!(
            t.shear_force(10.0, 1.0, 0.1),
            Err(ForceDomain::CentreInside)
        );
        assert_eq!(t.shear_force(0.0, 0.0, 0.1), Ok(0.0));
    }

    #[test]
    fn jacobian_matches_central_differences() {
        let t = Fingertip::PAPER;
        let (dr, phi, dphi) = (1.7, 1.2, 0.3);
        let j = t.jacobian(dr, phi, dphi).unwrap();
        let h = 1e-6;
        let fphi = |a: f64, b: f64, c: f64| t.shear_force(a, b, c).unwrap();
        let fd = |g: &dyn Fn(f64) -> f64, x: f64| (g(x + h) - g(x - h)) / (2.0 * h);
        // Central differences with h = 1e-6 have truncation error ~h² f''' and
        // rounding ~1e-16 |f| / h ~ 1e-10: 1e-7 relative is comfortably above both.
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-7 * b.abs().max(1.0);
        assert!(close(j.df_r_ddelta_r, fd(&|x| t.radial_force(x), dr)));
        assert!(close(j.df_phi_ddelta_r, fd(&|x| fphi(x, phi, dphi), dr)));
        assert!(close(j.df_phi_dphi, fd(&|x| fphi(dr, x, dphi), phi)));
        assert!(close(j.df_phi_ddelta_phi, fd(&|x| fphi(dr, phi, x), dphi)));
    }

    #[test]
    fn contact_stiffness_is_the_jacobian_along_the_arc() {
        // ∂F_φ/∂(r_a δ_φ) = (∂F_φ/∂δ_φ) / r_a at fixed r_a.
        let t = Fingertip::PAPER;
        let (dr, phi) = (1.7, 1.2);
        let r_a = t.radius - dr;
        let j = t.jacobian(dr, phi, 0.3).unwrap();
        let k = t.contact_stiffness(
            dr,
            t.shear_coefficient(),
            1.0 / (shear_weight(phi) * r_a * r_a),
        );
        let expected = j.df_r_ddelta_r + j.df_phi_ddelta_phi / r_a;
        // The two sides differ only in the order of a few roundings.
        assert!((k - expected).abs() <= 1e-14 * expected, "{k} {expected}");
        assert_eq!(
            t.contact_stiffness(dr, t.shear_coefficient(), 0.0),
            j.df_r_ddelta_r
        );
    }

    #[test]
    fn the_regularised_angle_holds_the_law_five_degrees_inside_the_base() {
        assert_eq!(regularised_phi(1.0), 1.0);
        assert_eq!(regularised_phi(0.0), BASE_MARGIN);
        assert_eq!(regularised_phi(PI), PI - BASE_MARGIN);
        assert!(at_base(0.5 * BASE_MARGIN) && at_base(PI - 0.5 * BASE_MARGIN));
        assert!(!at_base(0.5 * PI));
    }

    #[test]
    fn the_friction_cap_keeps_the_sign_and_scales_the_shear() {
        assert_eq!(friction_cap(0.5, 2.0, 0.9), None);
        let slip = friction_cap(0.5, 2.0, -4.0).unwrap();
        assert_eq!(slip.f_phi, -1.0);
        assert_eq!(slip.shear_scale, 0.25);
        // No normal force: no shear either.
        assert_eq!(friction_cap(0.5, 0.0, 3.0).unwrap().f_phi, 0.0);
    }

    #[test]
    fn validate_names_the_field() {
        let e = Fingertip::new(10.0, 0.0, 0.1).unwrap_err();
        assert_eq!(e.field, "k_r");
    }
}
