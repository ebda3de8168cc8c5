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
/// [`Verdict::AtBoundary`]; the bound is [`p_dot_f_rounding_bound`] of all
/// contacts \[N·mm\].
#[must_use]
pub fn theorem1(contacts: &[HardContact]) -> Verdict<Theorem1Evidence> {
    theorem1_with(contacts, &[])
}

/// [`theorem1`] for forces that carry rounding of their own: `force_errors`
/// \[N\] bounds |δf_i| for each contact (missing ones are 0), as for the
/// θ = 0 forces of a soft grasp
/// ([`stability::force_rounding`](crate::stability::force_rounding)); the
/// bound is [`p_dot_f_rounding_bound_with`].
#[must_use]
pub fn theorem1_with(contacts: &[HardContact], force_errors: &[f64]) -> Verdict<Theorem1Evidence> {
    let s = sum_p_dot_f(contacts);
    let bound = p_dot_f_rounding_bound_with(contacts, force_errors);
    Verdict::from_margins(
        &[Margin { margin: s, bound }],
        Theorem1Evidence { sum_p_dot_f: s },
    )
}

/// [`p_dot_f_rounding_bound`] plus Σ |p_i| e_i for forces known to within
/// e_i = `force_errors[i]` \[N\] (missing ones are 0).
#[must_use]
pub fn p_dot_f_rounding_bound_with(contacts: &[HardContact], force_errors: &[f64]) -> f64 {
    let propagated: f64 = contacts
        .iter()
        .zip(force_errors)
        .map(|(c, e)| c.point.norm() * e)
        .sum();
    p_dot_f_rounding_bound(contacts) + propagated
}

/// A bound on the rounding error \[N·mm\] of Σ p_iᵀ f_i over `contacts` (one
/// contact: of its p_iᵀ f_i).
///
/// Why this bound: a sum of 2n products has rounding at most
/// 2n u Σ(|p_x f_x| + |p_y f_y|) to first order (u = [`UNIT_ROUNDOFF`]); the
/// points p_i = h n_i + l t_i and the forces' components along n_i and t_i
/// carry a few u each from the face's normal (the cosine and sine of its
/// angle) and the products, hence (2n + 8) u Σ(|p_x f_x| + |p_y f_y|). This
/// takes the forces' magnitudes as exact; forces computed with rounding of
/// their own, as the θ = 0 forces of a soft grasp, add Σ |p_i| e_i
/// ([`p_dot_f_rounding_bound_with`]).
#[must_use]
pub fn p_dot_f_rounding_bound(contacts: &[HardContact]) -> f64 {
    let terms: f64 = contacts
        .iter()
        .map(|c| (c.point.x * c.force.x).abs() + (c.point.y * c.force.y).abs())
        .sum();
    (2.0 * contacts.len() as f64 + 8.0) * UNIT_ROUNDOFF * terms
}

/// Evidence for the per-contact condition (10).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Condition10Evidence {
    /// p_iᵀ f_i \[N·mm\] for each contact; (10) asks each to be > 0.
    pub p_dot_f: Vec<f64>,
}

/// The sufficient condition (10): p_iᵀ f_i > 0 for every contact. A
/// contact whose p_iᵀ f_i lies within its rounding bound of 0
/// ([`p_dot_f_rounding_bound`] of that contact, 10u (|p_x f_x| + |p_y f_y|)
/// \[N·mm\], plus |p_i| e_i in [`condition10_with`]) makes the verdict
/// [`Verdict::AtBoundary`] unless another contact fails; the bound given is
/// that of the first such contact.
#[must_use]
pub fn condition10(contacts: &[HardContact]) -> Verdict<Condition10Evidence> {
    condition10_with(contacts, &[])
}

/// [`condition10`] for forces known to within `force_errors` \[N\] each (see
/// [`theorem1_with`]).
#[must_use]
pub fn condition10_with(
    contacts: &[HardContact],
    force_errors: &[f64],
) -> Verdict<Condition10Evidence> {
    let p_dot_f: Vec<f64> = contacts.iter().map(|c| c.point.dot(c.force)).collect();
    let margins: Vec<Margin> = contacts
        .iter()
        .enumerate()
        .map(|(i, c)| Margin {
            margin: p_dot_f[i],
            bound: p_dot_f_rounding_bound_with(
                std::slice::from_ref(c),
                force_errors.get(i..=i).unwrap_or(&[]),
            ),
        })
        .collect();
    Verdict::from_margins(&margins, Condition10Evidence { p_dot_f })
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
///
/// Both inequalities are judged against rounding: f·e_n and μ f·e_n − |f·t|
/// \[N\] each carry at most 10u times the sum of the absolute values of
/// their products (u = [`UNIT_ROUNDOFF`]: two products and a sum per dot
/// product, one more product and a difference, and a few u in the force and
/// the normal, as for [`p_dot_f_rounding_bound`]); within that bound of 0 the
/// verdict is [`Verdict::AtBoundary`] (a force exactly on the cone's edge,
/// or a lost contact's zero force), with the bound of the first such
/// inequality \[N\].
#[must_use]
pub fn friction_cone(force: Vec2, normal: Vec2, mu: f64) -> Verdict<FrictionConeEvidence> {
    friction_cone_with(force, normal, mu, 0.0)
}

/// [`friction_cone`] for a force known to within `force_error` \[N\]
/// (|δf| ≤ it, see [`theorem1_with`]): it moves f·e_n and f·t by as much,
/// so the bounds grow by `force_error` and (μ + 1) `force_error`.
#[must_use]
pub fn friction_cone_with(
    force: Vec2,
    normal: Vec2,
    mu: f64,
    force_error: f64,
) -> Verdict<FrictionConeEvidence> {
    let e_n = -normal;
    let f_n = force.dot(e_n);
    let f_t = force.dot(normal.perp());
    let t = normal.perp();
    let n_terms = (force.x * e_n.x).abs() + (force.y * e_n.y).abs();
    let t_terms = (force.x * t.x).abs() + (force.y * t.y).abs();
    let u10 = 10.0 * UNIT_ROUNDOFF;
    Verdict::from_margins(
        &[
            Margin {
                margin: f_n,
                bound: u10 * n_terms + force_error,
            },
            Margin {
                margin: mu * f_n - f_t.abs(),
                bound: u10 * (mu * n_terms + t_terms) + (mu + 1.0) * force_error,
            },
        ],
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
///
/// μ − h/|l| within 2u h/|l| of 0 (u = [`UNIT_ROUNDOFF`]: the one rounding
/// of the quotient, and one of h or l from the face geometry) is
/// [`Verdict::AtBoundary`], e.g. μ = 0.5 for h = 50, l = 100 mm.
#[must_use]
pub fn condition12(l: f64, h: f64, mu: f64) -> Verdict<Condition12Evidence> {
    let (gm, mu_required) = gamma_m(l, h);
    let gamma_f = mu.atan();
    // l = 0 needs μ = ∞: no bound, it fails.
    let bound = if mu_required.is_finite() {
        2.0 * UNIT_ROUNDOFF * mu_required
    } else {
        0.0
    };
    Verdict::from_margins(
        &[Margin {
            margin: mu - mu_required,
            bound,
        }],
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
        // |f·t| = μ f·e_n exactly (1 = 0.5 · 2): on the cone's edge.
        let v = friction_cone(Vec2::new(-2.0, 1.0), n, 0.5);
        assert_eq!(
            v.at_boundary(),
            Some(10.0 * UNIT_ROUNDOFF * (0.5 * 2.0 + 1.0))
        );
        // A lost contact's zero force is at the boundary of f·e_n ≥ 0.
        assert_eq!(
            friction_cone(Vec2::new(0.0, 0.0), n, 0.5).at_boundary(),
            Some(0.0)
        );
    }

    #[test]
    fn condition12_needs_mu_at_least_h_over_l() {
        assert!(condition12(100.0, 50.0, 0.51).holds());
        assert!(condition12(100.0, 50.0, 0.49).fails());
        assert!(condition12(0.0, 50.0, 10.0).fails());
        // h/|l| = 0.5 = μ exactly: on the boundary, with the quotient's bound.
        let v = condition12(100.0, 50.0, 0.5);
        assert_eq!(v.at_boundary(), Some(2.0 * UNIT_ROUNDOFF * 0.5));
        // One ulp of 0.5 above μ is within it: rounding cannot tell.
        assert!(
            condition12(100.0, 50.0, 0.5 - f64::EPSILON / 4.0)
                .at_boundary()
                .is_some()
        );
    }

    #[test]
    fn condition10_and_theorem1_at_an_exactly_cancelling_force_are_at_the_boundary() {
        // p = (50, 50), f = (−4, 4): pᵀf = −200 + 200 = 0 exactly, and the
        // mirror contact the same, so (9)'s sum is 0 too.
        let f = |x: f64, y: f64| Vec2::new(x, y);
        let c = vec![
            HardContact {
                point: f(50.0, 50.0),
                force: f(-4.0, 4.0),
                normal: f(1.0, 0.0),
                mu: None,
            },
            HardContact {
                point: f(-50.0, 50.0),
                force: f(4.0, 4.0),
                normal: f(-1.0, 0.0),
                mu: None,
            },
        ];
        // Each contact's terms are 200 + 200 N·mm: 10u · 400 = 4.4e-13.
        let v10 = condition10(&c);
        assert_eq!(v10.evidence().p_dot_f, vec![0.0, 0.0]);
        assert_eq!(v10.at_boundary(), Some(10.0 * UNIT_ROUNDOFF * 400.0));
        // The sum's 2n + 8 = 12 u over 800 N·mm.
        assert_eq!(
            theorem1(&c).at_boundary(),
            Some(12.0 * UNIT_ROUNDOFF * 800.0)
        );
        // The first contact's force tilted by 1e-6 N either way decides.
        let mut tilted = c.clone();
        tilted[0].force = f(-4.0, 4.0 + 1e-6);
        assert!(
            condition10(&tilted).at_boundary().is_some(),
            "contact 2 still on it"
        );
        tilted[1].force = f(4.0, 4.0 + 1e-6);
        assert!(condition10(&tilted).holds());
        tilted[0].force = f(-4.0, 4.0 - 1e-6);
        assert!(condition10(&tilted).fails());
    }
}
