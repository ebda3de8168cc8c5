//! The semicircular soft fingertip and its force law, (13)–(14) of the paper.
//!
//! This is the one place the force law lives; the closed-form model, the
//! world-geometry evaluator and the Rapier plugin all call it.

use crate::error::{InputError, positive};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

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
        let w = phi * (PI - phi);
        Ok(ForceJacobian {
            df_r_ddelta_r: 2.0 * self.k_r * PI * delta_r,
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
    fn validate_names_the_field() {
        let e = Fingertip::new(10.0, 0.0, 0.1).unwrap_err();
        assert_eq!(e.field, "k_r");
    }
}
