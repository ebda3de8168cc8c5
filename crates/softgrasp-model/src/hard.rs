//! Hard-finger grasp: the friction cone (1), equilibrium (2)–(3), the moment
//! (6)/(8), Theorem 1 (9), the per-contact condition (10) and the friction
//! angles (11)–(12).
//!
//! Vectors are in the object frame Σ_O at θ = 0: p_i \[mm\] from the COM to the
//! contact, f_i \[N\] the force on the object, n_i the outward face normal.

use crate::vec2::Vec2;
use crate::verdict::{Margin, UNIT_ROUNDOFF, Verdict};
use serde::{Deserialize, Serialize};

/// Standard gravity g \[m/s²\], used for the weight m g in (2).
pub const STANDARD_GRAVITY: f64 = 9.806_65;

/// One hard-finger contact: where it is, what it pushes, on which face.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct HardContact {
    /// p_i: contact point relative to the COM \[mm\].
    pub point: Vec2,
    /// f_i: contact force on the object \[N\].
    pub force: Vec2,
    /// Outward unit normal of the face at the contact.
    pub normal: Vec2,
    /// Static friction coefficient μ_i, if known.
    pub mu: Option<f64>,
}

/// The residuals of the equilibrium equations (2)–(3).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct EquilibriumResidual {
    /// f_1 + f_2 + … + (0, −m g) \[N\], (2). Zero in equilibrium.
    pub force: Vec2,
    /// Σ \[p_i ×\] f_i \[N·mm\], (3). Zero in equilibrium.
    pub moment: f64,
}

/// (2)–(3): net force with the weight of `mass` \[kg\], and net moment.
#[must_use]
pub fn equilibrium_residual(contacts: &[HardContact], mass: f64) -> EquilibriumResidual {
    equilibrium_residual_with(contacts, Vec2::new(0.0, -mass * STANDARD_GRAVITY))
}

/// (2)–(3) with any weight \[N\] (object frame at θ = 0): Σ f_i + weight and
/// Σ \[p_i ×\] f_i. The weight acts at the COM and adds no moment.
#[must_use]
pub fn equilibrium_residual_with(contacts: &[HardContact], weight: Vec2) -> EquilibriumResidual {
    let mut force = weight;
    let mut moment = 0.0;
    for c in contacts {
        force = force + c.force;
        moment += c.point.cross(c.force);
    }
    EquilibriumResidual { force, moment }
}

/// The hard-finger moment (6), M_h(θ) = Σ \[(R(θ) p_i) ×\] f_i \[N·mm\], with
/// the forces f_i held invariant while the object turns by θ \[rad\].
#[must_use]
pub fn moment(contacts: &[HardContact], theta: f64) -> f64 {
    let (sin_t, cos_t) = theta.sin_cos();
    moment_sc(contacts, sin_t, cos_t)
}

/// [`moment`] with sin θ and cos θ given, for a caller that has them already
/// (the same operations, so the same value bit for bit).
#[must_use]
pub fn moment_sc(contacts: &[HardContact], sin_t: f64, cos_t: f64) -> f64 {
    contacts
        .iter()
        .map(|c| c.point.rotated_sc(sin_t, cos_t).cross(c.force))
        .sum()
}

/// The hard-finger moment in the form (8), −(Σ p_iᵀ f_i) sin θ \[N·mm\], which
/// equals (6) when the moment balance (3) holds.
#[must_use]
pub fn moment_in_equilibrium(contacts: &[HardContact], theta: f64) -> f64 {
    -sum_p_dot_f(contacts) * theta.sin()
}

/// Σ p_iᵀ f_i \[N·mm\], the quantity of (8) and (9).
#[must_use]
pub fn sum_p_dot_f(contacts: &[HardContact]) -> f64 {
    contacts.iter().map(|c| c.point.dot(c.force)).sum()
}

/// Evidence for Theorem 1.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Theorem1Evidence {
    /// Σ p_iᵀ f_i \[N·mm\]; (9) asks for > 0.
    pub sum_p_dot_f: f64,
}

/// Theorem 1, (9): the hard-finger grasp is moment stable iff Σ p_iᵀ f_i > 0
/// (given (3), so that (8) holds). A sum within its rounding bound of 0 (a
/// grasp without preload, or one whose terms cancel exactly) is
/// [`Verdict::AtBoundary`].
#[must_use]
pub fn theorem1(contacts: &[HardContact]) -> Verdict<Theorem1Evidence> {
    let s = sum_p_dot_f(contacts);
    // A sum of 2n products has rounding at most 2n u Σ|p_x f_x| + |p_y f_y|
    // (to first order); the forces and points themselves carry a few u
    // each from (13)-(14) and the face geometry, hence 2n + 8.
    let terms: f64 = contacts
        .iter()
        .map(|c| (c.point.x * c.force.x).abs() + (c.point.y * c.force.y).abs())
        .sum();
    let bound = (2.0 * contacts.len() as f64 + 8.0) * UNIT_ROUNDOFF * terms;
    Verdict::from_margins(
        &[Margin { margin: s, bound }],
        Theorem1Evidence { sum_p_dot_f: s },
    )
}

/// Evidence for the per-contact condition (10).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Condition10Evidence {
    /// p_iᵀ f_i \[N·mm\] for each contact; (10) asks each to be > 0.
    pub p_dot_f: Vec<f64>,
}

/// The sufficient condition (10): p_iᵀ f_i > 0 for every contact.
#[must_use]
pub fn condition10(contacts: &[HardContact]) -> Verdict<Condition10Evidence> {
    let p_dot_f: Vec<f64> = contacts.iter().map(|c| c.point.dot(c.force)).collect();
    let holds = p_dot_f.iter().all(|&v| v > 0.0);
    Verdict::from_bool(holds, Condition10Evidence { p_dot_f })
}

/// Evidence for the friction cone at one contact.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct FrictionConeEvidence {
    /// Normal component f·e_n \[N\], e_n the inward normal (−n); > 0 pushes.
    pub normal: f64,
    /// Tangential component f·t \[N\].
    pub tangential: f64,
    /// μ.
    pub mu: f64,
}

/// The friction cone (1) in the form |f·t| ≤ μ f·e_n with f·e_n ≥ 0, where
/// e_n = −n points into the object.
///
/// (1) as printed, fᵀe_t ≤ μ |fᵀe_n|, bounds the tangential force on one side
/// only and admits pulling forces; the form here is the cone the text and
/// Fig. 3 (c) describe.
#[must_use]
pub fn friction_cone(force: Vec2, normal: Vec2, mu: f64) -> Verdict<FrictionConeEvidence> {
    let e_n = -normal;
    let f_n = force.dot(e_n);
    let f_t = force.dot(normal.perp());
    let holds = f_n >= 0.0 && f_t.abs() <= mu * f_n;
    Verdict::from_bool(
        holds,
        FrictionConeEvidence {
            normal: f_n,
            tangential: f_t,
            mu,
        },
    )
}

/// Evidence for (11)–(12) at one contact.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Condition12Evidence {
    /// γ_f = atan μ \[rad\], (11).
    pub gamma_f: f64,
    /// γ_m = atan(h / |l|) \[rad\], (11): the tilt from the contact normal, toward
    /// sign(l)·t, beyond which (10) holds.
    pub gamma_m: f64,
    /// h / |l|: the smallest μ for which (12) holds.
    pub mu_required: f64,
    /// μ.
    pub mu: f64,
}

/// γ_m = atan(h / |l|) \[rad\] and the μ it requires, h / |l|, for a contact at
/// offsets (l, h) \[mm\]. With l = 0 no friction suffices (γ_m = π/2, μ = ∞).
#[must_use]
pub fn gamma_m(l: f64, h: f64) -> (f64, f64) {
    let mu_required = if l == 0.0 { f64::INFINITY } else { h / l.abs() };
    (h.atan2(l.abs()), mu_required)
}

/// (12): a force satisfying both (1) and (10) exists at the contact iff
/// γ_m ≤ γ_f, i.e. h / |l| ≤ μ. The paper writes h/l with l > 0 (contacts
/// above the COM); for l < 0 the needed tilt points along −t, which a
/// weight-carrying force does not have when the contact is below the COM.
#[must_use]
pub fn condition12(l: f64, h: f64, mu: f64) -> Verdict<Condition12Evidence> {
    let (gm, mu_required) = gamma_m(l, h);
    let gamma_f = mu.atan();
    Verdict::from_bool(
        mu_required <= mu,
        Condition12Evidence {
            gamma_f,
            gamma_m: gm,
            mu_required,
            mu,
        },
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pair() -> Vec<HardContact> {
        // A symmetric grasp above the COM with forces that balance (3).
        let f = |x: f64, y: f64| Vec2::new(x, y);
        vec![
            HardContact {
                point: f(50.0, 50.0),
                force: f(-4.0, 1.5),
                normal: f(1.0, 0.0),
                mu: Some(0.5),
            },
            HardContact {
                point: f(-50.0, 50.0),
                force: f(4.0, 1.5),
                normal: f(-1.0, 0.0),
                mu: Some(0.5),
            },
        ]
    }

    #[test]
    fn moment_8_equals_moment_6_when_3_holds() {
        let c = pair();
        assert!(equilibrium_residual(&c, 0.0).moment.abs() < 1e-12);
        for k in -10..=10 {
            let theta = 0.05 * f64::from(k);
            let d = moment(&c, theta) - moment_in_equilibrium(&c, theta);
            assert!(d.abs() < 1e-12, "theta {theta}: {d}");
        }
    }

    #[test]
    fn theorem1_sign_decides_restoring() {
        let c = pair();
        // Σ pᵀf = 2 (−200 + 75) = −250 < 0: M_h = 250 sin θ pushes away.
        let v = theorem1(&c);
        assert!(!v.holds());
        assert!((v.evidence().sum_p_dot_f + 250.0).abs() < 1e-12);
        assert!(moment(&c, 0.1) > 0.0);
    }

    #[test]
    fn friction_cone_rejects_pulling_and_excess_shear() {
        let n = Vec2::new(1.0, 0.0);
        assert!(friction_cone(Vec2::new(-2.0, 0.9), n, 0.5).holds());
        assert!(!friction_cone(Vec2::new(-2.0, 1.1), n, 0.5).holds());
        assert!(!friction_cone(Vec2::new(2.0, 0.0), n, 0.5).holds());
    }

    #[test]
    fn condition12_needs_mu_at_least_h_over_l() {
        assert!(condition12(100.0, 50.0, 0.5).holds());
        assert!(!condition12(100.0, 50.0, 0.49).holds());
        assert!(!condition12(0.0, 50.0, 10.0).holds());
    }
}
