//! The paper's stability results evaluated on a grasp: Lemma 1 ((41)–(46)),
//! Lemma 2, Theorem 2 ((51)–(54)) and the moment stability (5) itself, plus
//! the hard-finger Theorem 1 with the same forces.
//!
//! Conditions that must hold "for all θ in the valid range" are evaluated on
//! [`SAMPLES`] interior points of the range (the range itself is solved
//! exactly, see [`SoftContact::valid_range`](crate::SoftContact::valid_range)).

use crate::contact::{ContactState, SoftContact, ValidRange};
use crate::grasp::Grasp;
use crate::hard::{
    self, Condition10Evidence, Condition12Evidence, EquilibriumResidual, FrictionConeEvidence,
    Theorem1Evidence,
};
use crate::verdict::{Margin, UNIT_ROUNDOFF, Verdict};
use serde::{Deserialize, Serialize};

/// Number of interior points on which range-wide conditions are evaluated.
pub const SAMPLES: usize = 2001;

/// The interior sample points of a range: midpoints of `n` equal cells.
#[must_use]
pub fn interior_samples(range: &ValidRange, n: usize) -> Vec<f64> {
    let (lo, w) = (range.lo.theta, range.width());
    (0..n)
        .map(|k| lo + w * (k as f64 + 0.5) / n as f64)
        .collect()
}

/// Evidence for Lemma 1 at one contact.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Lemma1Evidence {
    /// The largest d/dθ of the contact's M_r term over the range \[N·mm/rad\]; ≤ 0 required.
    pub max_dmoment_r: f64,
    /// Where it is attained \[rad\].
    pub at_theta: f64,
    /// g(θ_u) of (44), or of (46) when (r + h)/L > 1.
    pub g_upper: f64,
    /// g(θ_l) of (45).
    pub g_lower: f64,
    /// (r + h)/L, which selects (44) or (46).
    pub q: f64,
}

/// Lemma 1 at one contact: dM_r,i/dθ ≤ 0 on the range, and the boundary
/// values (44)–(46) of g. A number within its rounding bound of 0
/// ([`g_rounding_bound`]) gives [`Verdict::AtBoundary`] instead of a verdict
/// decided by rounding; its bound is that of g when g decides, else that of
/// the largest dM_r/dθ \[N·mm/rad\].
#[must_use]
pub fn lemma1(contact: &SoftContact, range: &ValidRange) -> Verdict<Lemma1Evidence> {
    let st = contact.setup();
    let (r, h, l) = (st.fingertip.radius, st.h, contact.big_l());
    let q = (r + h) / l;
    let g_at_cos = |c: f64| {
        let q6 = q / 6.0;
        (c - q6).powi(2) - q6 * q6 - 2.0 / 3.0
    };
    let g_upper = g_at_cos(q.min(1.0));
    let g_lower = g_at_cos(h / l);
    let (mut worst, mut at) = (f64::NEG_INFINITY, 0.0);
    for t in interior_samples(range, SAMPLES) {
        let d = contact.dmoment_r_dtheta(t);
        if d > worst {
            worst = d;
            at = t;
        }
    }
    // The sampled dM_r/dθ = 3 k_r π L² δ_r g(θ) carries g's rounding times
    // its prefactor (δ_r ≤ r), plus a few roundings of the product; the
    // bound of g is largest at one end of c ∈ [0, 1].
    let prefactor = 3.0 * st.fingertip.k_r * std::f64::consts::PI * l * l * r;
    let worst_bound = prefactor * g_rounding_bound(0.0, q).max(g_rounding_bound(1.0, q))
        + 8.0 * UNIT_ROUNDOFF * worst.abs();
    Verdict::from_margins(
        // g first: at the boundary, the bound reported is g's.
        &[
            Margin {
                margin: -g_upper,
                bound: g_rounding_bound(q.min(1.0), q),
            },
            Margin {
                margin: -g_lower,
                bound: g_rounding_bound(h / l, q),
            },
            Margin {
                margin: -worst,
                bound: worst_bound,
            },
        ],
        Lemma1Evidence {
            max_dmoment_r: worst,
            at_theta: at,
            g_upper,
            g_lower,
            q,
        },
    )
}

/// A bound on the rounding error of g = (c − q/6)² − (q/6)² − 2/3 of (43)
/// as [`lemma1`] evaluates it, for computed c = cos(β − θ) ∈ [0, 1] and
/// q = (r + h)/L.
///
/// Why this bound: q comes from r + h, L = hypot(…) and a division, so it
/// carries |δq| ≤ 3u q (u = [`UNIT_ROUNDOFF`]); c = h/L or min(q, 1) carries
/// ≤ 3u c. Following each operation (q/6, c − q/6, the two squares, their
/// difference, the rounded 2/3 and the last subtraction) and adding the
/// propagated input errors, with d = c − q/6 and p = q/6, gives to first
/// order |fl(g) − g| ≤ u (4|d| c + 8|d| p + 5d² + 11p² + 4/3). The factor
/// 2 covers the second-order terms and one more ulp in L. For an exact
/// 16-63-65 triangle (q = 1, c = 1, g = 0 exactly) it is 2.1e-15, where
/// the computed g is 1.1e-16.
#[must_use]
pub fn g_rounding_bound(c: f64, q: f64) -> f64 {
    let p = q / 6.0;
    let d = (c - p).abs();
    2.0 * UNIT_ROUNDOFF * (4.0 * d * c.abs() + 8.0 * d * p + 5.0 * d * d + 11.0 * p * p + 4.0 / 3.0)
}

/// Evidence for Lemma 2 at one contact.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Lemma2Evidence {
    /// The smallest dδ_φ/dθ = h / r_a over the range; > 0 required.
    pub min_ddelta_phi: f64,
    /// The smallest dφ/dθ = 1 + h / r_a over the range; > 0 required.
    pub min_dphi: f64,
}

/// Lemma 2 at one contact: Δφ and Δδ_φ increase monotonically with θ.
///
/// This verdict has no at-the-boundary state, because rounding cannot
/// decide it: inside the range r_a > 0 and h > 0, so the computed h / r_a
/// is a quotient of two positive numbers and is > 0 (a correctly rounded
/// division keeps the sign, and it would round to 0 only for h / r_a
/// below 5e-324), and 1 + h / r_a ≥ 1. The verdict fails only where r_a ≤ 0
/// at a sample, which is the end of the range, not its rounding.
#[must_use]
pub fn lemma2(contact: &SoftContact, range: &ValidRange) -> Verdict<Lemma2Evidence> {
    let (mut min_dd, mut min_d) = (f64::INFINITY, f64::INFINITY);
    for t in interior_samples(range, SAMPLES) {
        let s = contact.state(t);
        min_dd = min_dd.min(contact.ddelta_phi_dtheta(&s).unwrap_or(f64::NEG_INFINITY));
        min_d = min_d.min(contact.dphi_dtheta(&s).unwrap_or(f64::NEG_INFINITY));
    }
    Verdict::from_bool(
        min_dd > 0.0 && min_d > 0.0,
        Lemma2Evidence {
            min_ddelta_phi: min_dd,
            min_dphi: min_d,
        },
    )
}

/// Evidence for Theorem 2's condition (51) at one contact.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Theorem2Evidence {
    /// The smallest left-hand side of (51) over the range \[rad²·mm\]; > 0 required.
    pub min_lhs: f64,
    /// Where it is attained \[rad\].
    pub at_theta: f64,
    /// The left-hand side of (51) at θ = 0 \[rad²·mm\].
    pub lhs_at_zero: f64,
}

/// (51) at one contact over the range: the smallest braced factor
/// ([`SoftContact::theorem2_lhs`]) over the samples must be > 0. Within its
/// rounding bound of 0 ([`theorem2_lhs_rounding_bound`] at the sample where
/// it is smallest, \[rad²·mm\]) the verdict is [`Verdict::AtBoundary`]: in
/// exact arithmetic the factor may be 0 there, where the strict (51) fails,
/// or just above it.
#[must_use]
pub fn theorem2_condition(contact: &SoftContact, range: &ValidRange) -> Verdict<Theorem2Evidence> {
    let (mut worst, mut at) = (f64::INFINITY, 0.0);
    for t in interior_samples(range, SAMPLES) {
        let v = contact
            .theorem2_lhs(&contact.state(t))
            .unwrap_or(f64::NEG_INFINITY);
        if v < worst {
            worst = v;
            at = t;
        }
    }
    let at_zero = contact
        .theorem2_lhs(&contact.state(0.0))
        .unwrap_or(f64::NEG_INFINITY);
    // An undefined factor (−∞) or an empty range (+∞) has no bound: it fails
    // or holds as before.
    let bound = if worst.is_finite() {
        theorem2_lhs_rounding_bound(contact, &contact.state(at)).unwrap_or(0.0)
    } else {
        0.0
    };
    Verdict::from_margins(
        &[Margin {
            margin: worst,
            bound,
        }],
        Theorem2Evidence {
            min_lhs: worst,
            at_theta: at,
            lhs_at_zero: at_zero,
        },
    )
}

/// Bounds on the absolute rounding errors of the values of a
/// [`ContactState`] as [`SoftContact::state`] computes them, against the
/// same formulas in exact arithmetic on the same inputs (r, h, l, δ_r(0),
/// φ(0) and δ_φ(0) as the scene file gives them, in degrees for the angles;
/// θ as given). To first order in u = [`UNIT_ROUNDOFF`]; the bounds that use
/// them double their sum to cover the second-order terms.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StateRounding {
    /// Of r_a \[mm\].
    pub r_a: f64,
    /// Of the lever arm L sin(β − θ) \[mm\].
    pub lever: f64,
    /// Of φ \[rad\].
    pub phi: f64,
    /// Of δ_φ \[rad\].
    pub delta_phi: f64,
}

/// [`StateRounding`] of `state`, a state of `contact` from
/// [`SoftContact::state`]; `None` where φ or δ_φ is undefined.
///
/// Why these bounds. Each correctly rounded operation adds at most u times
/// its result; sin θ, cos θ, ln and hypot add at most 2u (one ulp); π, 2/3
/// and π/180 are stored to u. Following [`SoftContact::state`]:
///
/// - r_a(0) = r − δ_r(0) carries u r_a(0), d0 = r_a(0) + h carries 2u d0;
/// - r_a = r_a(0) cos θ − h (1 − cos θ) + l sin θ carries
///   u (5 r_a(0) |cos θ| + 2 h |cos θ| + 3 h |1 − cos θ| + 3 |l sin θ| + |r_a|),
///   without the 2 h |cos θ| at θ = 0, where cos θ = 1 exactly;
/// - the lever l cos θ − d0 sin θ carries u (3 |l cos θ| + 5 d0 |sin θ| + |lever|);
/// - of the constants: L = hypot(d0, l) 4u relative, √(L² − h²) 4u,
///   a = √(L² − h²)/(L + h) 10u, κ = h/√(L² − h²) 5u, 2L/(L + h) 10u;
///   D = L + r_a + h carries 6u D + e(r_a);
/// - ρ = −(2L/(L + h)) r_a D / p² (or its reciprocal form), p = lever ± a D
///   with both terms of one sign, so |p| = |lever| + a D without
///   cancellation: relative 56u + e(r_a)/r_a + 3 e(r_a)/D + 2 e(lever)/|p|;
///   1/ρ(0) the same at θ = 0 (61u), and y = ρ/ρ(0) their sum plus u;
/// - the increment κ ln y carries κ e(y) + 8u |κ ln y|, since ln y is
///   well conditioned in absolute terms (d ln y = dy / y);
/// - φ = (φ(0) + θ) + increment carries 2u |φ(0)| (degrees to
///   radians) + u |φ(0) + θ| + u |φ| + the increment's, δ_φ = δ_φ(0) +
///   increment 2u |δ_φ(0)| + u |δ_φ| + the increment's.
#[must_use]
pub fn state_rounding(contact: &SoftContact, state: &ContactState) -> Option<StateRounding> {
    let u = UNIT_ROUNDOFF;
    let st = contact.setup();
    let (phi, delta_phi) = (state.phi?, state.delta_phi?);
    let (h, l) = (st.h, st.l);
    let r_a0 = st.fingertip.radius - st.delta_r0;
    let d0 = r_a0 + h;
    let (sin_t, cos_t) = state.theta.sin_cos();
    let cos_libm = if state.theta == 0.0 {
        0.0
    } else {
        2.0 * h * cos_t.abs()
    };
    let e_ra = u
        * (5.0 * r_a0.abs() * cos_t.abs()
            + cos_libm
            + 3.0 * h * (1.0 - cos_t).abs()
            + 3.0 * (l * sin_t).abs()
            + state.r_a.abs());
    let e_lever = u * (3.0 * (l * cos_t).abs() + 5.0 * d0 * sin_t.abs() + state.lever.abs());
    let big_d = contact.big_l() + state.r_a + h;
    let p = state.lever.abs() + contact.a() * big_d;
    let e_y = 118.0 * u + e_ra / state.r_a.abs() + 3.0 * e_ra / big_d + 2.0 * e_lever / p;
    let increment = delta_phi - st.delta_phi0;
    let e_inc = contact.kappa() * e_y + 8.0 * u * increment.abs();
    Some(StateRounding {
        r_a: e_ra,
        lever: e_lever,
        phi: u * (2.0 * st.phi0.abs() + (st.phi0 + state.theta).abs() + phi.abs()) + e_inc,
        delta_phi: u * (2.0 * st.delta_phi0.abs() + delta_phi.abs()) + e_inc,
    })
}

/// A bound on the rounding error \[rad²·mm\] of (51)'s braced factor
/// B = δ_φ X + w h, X = (2φ − π)(r_a + h) − lever · w, w = φ (π − φ), as
/// [`SoftContact::theorem2_lhs`] computes it at `state`; `None` where φ or
/// δ_φ is undefined.
///
/// Why this bound: with b = r_a + h and c = 2φ − π, following each operation
/// (π stored to u, so that w carries u (2w + φπ) and c carries u (π + |c|))
/// gives the arithmetic's error
/// u [|δ_φ| (b (π + 6|c|) + |lever| (6w + φπ)) + h (4w + φπ)]. The state's
/// own errors ([`state_rounding`]) enter through the partial derivatives
/// ∂B/∂δ_φ = X, ∂B/∂φ = δ_φ (2b − lever (π − 2φ)) + (π − 2φ) h,
/// ∂B/∂r_a = δ_φ c and ∂B/∂lever = −δ_φ w. The sum, doubled
/// for the second-order terms, is the bound. For example 1 it is 3.8e-12
/// at θ = 0, against a factor of 102.
#[must_use]
pub fn theorem2_lhs_rounding_bound(contact: &SoftContact, state: &ContactState) -> Option<f64> {
    let u = UNIT_ROUNDOFF;
    let e = state_rounding(contact, state)?;
    let (phi, dphi) = (state.phi?, state.delta_phi?);
    let h = contact.setup().h;
    let pi = std::f64::consts::PI;
    let w = phi * (pi - phi);
    let (b, c, lever) = (state.r_a + h, 2.0 * phi - pi, state.lever);
    let x = c * b - lever * w;
    let arithmetic = u
        * (dphi.abs()
            * (b.abs() * (pi + 6.0 * c.abs()) + lever.abs() * (6.0 * w.abs() + phi.abs() * pi))
            + h * (4.0 * w.abs() + phi.abs() * pi));
    let d_phi = dphi * (2.0 * b - lever * (pi - 2.0 * phi)) + (pi - 2.0 * phi) * h;
    let propagated = x.abs() * e.delta_phi
        + d_phi.abs() * e.phi
        + (dphi * c).abs() * e.r_a
        + (dphi * w).abs() * e.lever;
    let bound = 2.0 * (arithmetic + propagated);
    bound.is_finite().then_some(bound)
}

/// Bounds on the rounding errors \[N\] of F_r and F_φ at `state` (a state of
/// `contact` from [`SoftContact::state`]) as (13)–(14) compute them, to
/// first order; `None` where F_φ or the state's errors are undefined, and
/// (0, 0) for a lost contact, whose forces are exactly 0.
///
/// Why these bounds: F_r = k_r π δ_r² carries 5u F_r of its own arithmetic
/// (π stored to u) and 2 k_r π δ_r e(δ_r), with e(δ_r) = e(r_a) + u δ_r;
/// F_φ = (2/3) k_φ π r³ δ_φ / (w r_a) carries u (14 + φπ/w) |F_φ| (the
/// constant 7u, w as in [`theorem2_lhs_rounding_bound`], the recomputed
/// r_a = r − δ_r and the products) and, through its partial derivatives,
/// |F_φ (π − 2φ)/w| e(φ) + (2/3) k_φ π r³ / (w r_a) e(δ_φ) +
/// |F_φ/r_a| (e(r_a) + u δ_r), the state's errors of [`state_rounding`].
#[must_use]
pub fn force_rounding(contact: &SoftContact, state: &ContactState) -> Option<(f64, f64)> {
    if state.delta_r <= 0.0 {
        return Some((0.0, 0.0));
    }
    let u = UNIT_ROUNDOFF;
    let pi = std::f64::consts::PI;
    let e = state_rounding(contact, state)?;
    let phi = state.phi?;
    let f_phi = state.f_phi?;
    let ft = &contact.setup().fingertip;
    let w = phi * (pi - phi);
    let e_dr = e.r_a + u * state.delta_r;
    let e_fr = 5.0 * u * state.f_r + 2.0 * ft.k_r * pi * state.delta_r * e_dr;
    // ∂F_φ/∂δ_φ = (2/3) k_φ π r³ / (w r_a), whatever δ_φ.
    let dfphi_ddphi = ft.shear_coefficient() / (w * state.r_a);
    let e_fphi = u * (14.0 + phi.abs() * pi / w) * f_phi.abs()
        + (f_phi * (pi - 2.0 * phi) / w).abs() * e.phi
        + dfphi_ddphi.abs() * e.delta_phi
        + (f_phi / state.r_a).abs() * e_dr;
    (e_fr.is_finite() && e_fphi.is_finite()).then_some((e_fr, e_fphi))
}

/// A bound on the rounding error \[N·mm\] of M(θ) as [`Grasp::moment`]
/// computes it; `None` where M or a state's error is undefined.
///
/// Why this bound: each contact adds T = lever F_r − h F_φ, with the
/// forces' errors of [`force_rounding`] and the lever's of
/// [`state_rounding`]; the two products add u |lever F_r| + u h |F_φ|, and
/// the 2n terms' sums at most 2n u Σ|terms|. The sum, doubled for the
/// second-order terms, is the bound.
#[must_use]
pub fn moment_rounding_bound(grasp: &Grasp, theta: f64) -> Option<f64> {
    let u = UNIT_ROUNDOFF;
    let n = grasp.contacts().len() as f64;
    let (mut err, mut terms) = (0.0, 0.0);
    for c in grasp.contacts() {
        let s = c.state(theta);
        if s.delta_r <= 0.0 {
            // Separated: both terms are exactly 0.
            continue;
        }
        let e = state_rounding(c, &s)?;
        let (e_fr, e_fphi) = force_rounding(c, &s)?;
        let h = c.setup().h;
        let f_phi = s.f_phi?;
        let (t_r, t_phi) = ((s.lever * s.f_r).abs(), (h * f_phi).abs());
        err += s.f_r * e.lever + s.lever.abs() * e_fr + h * e_fphi + u * (t_r + t_phi);
        terms += t_r + t_phi;
    }
    let bound = 2.0 * (err + 2.0 * n * u * terms);
    bound.is_finite().then_some(bound)
}

/// Evidence for the moment stability (5) over the range.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct MomentStabilityEvidence {
    /// The largest M(θ)/θ over the sampled range \[N·mm/rad\]; (5) needs < 0.
    /// +∞ where M is undefined at a sample, −∞ when the range holds no
    /// θ ≠ 0 (a grasp without preload); the verdict fails in both cases.
    pub max_m_over_theta: f64,
    /// Where it is attained \[rad\].
    pub at_theta: f64,
    /// M(0) \[N·mm\]; a grasp with M(0) ≠ 0 is not in equilibrium.
    pub m_at_zero: f64,
}

/// The moment stability (5), M(θ) θ < 0, over the sampled valid range: the
/// largest M(θ)/θ must be < 0. Within its rounding bound of 0
/// ([`moment_rounding_bound`] over |θ| at the sample where it is largest,
/// \[N·mm/rad\]) the verdict is [`Verdict::AtBoundary`]. That needs M to
/// vanish to rounding at a θ ≠ 0 where M θ is largest, a double root of M;
/// no grasp of the paper comes near it: for example 1 the bound is 1.7e-6
/// N·mm/rad against a largest M/θ of −3.3e4.
#[must_use]
pub fn moment_stability(grasp: &Grasp) -> Verdict<MomentStabilityEvidence> {
    let range = grasp.valid_range();
    let (mut worst, mut at) = (f64::NEG_INFINITY, 0.0);
    for t in interior_samples(&range, SAMPLES) {
        // (5) is about θ ≠ 0; at θ = 0 the ratio is 0/0 or rounding/0.
        if t.abs() <= 1e-9 * range.width() {
            continue;
        }
        let v = grasp.moment(t).map_or(f64::INFINITY, |m| m / t);
        if v > worst {
            worst = v;
            at = t;
        }
    }
    let evidence = MomentStabilityEvidence {
        max_m_over_theta: worst,
        at_theta: at,
        m_at_zero: grasp.moments_at_zero().m,
    };
    // A range that holds no θ ≠ 0 (worst still −∞) does not show (5), and
    // an undefined M (+∞) fails it: neither has a rounding bound.
    if !worst.is_finite() {
        return Verdict::Fails(evidence);
    }
    // M/θ carries M's bound over |θ| and one rounding of the quotient.
    let bound = moment_rounding_bound(grasp, at)
        .map_or(0.0, |b| b / at.abs() + UNIT_ROUNDOFF * worst.abs());
    Verdict::from_margins(
        &[Margin {
            margin: -worst,
            bound,
        }],
        evidence,
    )
}

/// Everything `softgrasp check` reports about one grasp.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StabilityReport {
    /// The grasp's valid range.
    pub range: ValidRange,
    /// M(0) \[N·mm\].
    pub m_at_zero: f64,
    /// K = −dM/dθ at 0 \[N·mm/rad\].
    pub stiffness: Option<f64>,
    /// Lemma 1 per contact.
    pub lemma1: Vec<Verdict<Lemma1Evidence>>,
    /// Lemma 2 per contact.
    pub lemma2: Vec<Verdict<Lemma2Evidence>>,
    /// (51) per contact.
    pub theorem2_condition: Vec<Verdict<Theorem2Evidence>>,
    /// Theorem 2's conclusion applies: (51) at every contact, M(0) = 0 and
    /// Lemma 1, each holding (not at the boundary).
    pub theorem2_applies: bool,
    /// Theorem 2 neither applies nor is refuted by rounding: M(0) = 0 and
    /// no hypothesis fails, but one of Lemma 1 and (51) is at the boundary,
    /// within rounding (its verdict carries the bound).
    pub theorem2_at_boundary: bool,
    /// (5) over the sampled range.
    pub moment_stability: Verdict<MomentStabilityEvidence>,
    /// Theorem 1 (9) with the θ = 0 forces held invariant.
    pub theorem1: Verdict<Theorem1Evidence>,
    /// (10) with the same forces.
    pub condition10: Verdict<Condition10Evidence>,
    /// (12) per contact; `None` where the contact has no μ.
    pub condition12: Vec<Option<Verdict<Condition12Evidence>>>,
    /// The smallest μ for (12) per contact, h / |l|.
    pub mu_required: Vec<f64>,
    /// The friction cone (1) at θ = 0 per contact; `None` without μ.
    pub friction_cone: Vec<Option<Verdict<FrictionConeEvidence>>>,
    /// (2)–(3) with the θ = 0 forces and the given mass.
    pub equilibrium: EquilibriumResidual,
    /// (15)–(16): the same balance without the weight, as the paper writes it.
    pub equilibrium_without_weight: EquilibriumResidual,
    /// θ* \[deg\], where M(θ*) = 0 (the moment part of (3)/(16)): 0 when
    /// M(0) = 0 within [`BALANCE_TOLERANCE`], the root in the valid range
    /// nearest 0 otherwise, `None` when M keeps one sign over the range.
    pub equilibrium_theta_deg: Option<f64>,
    /// How θ* was found, with every verdict about it when θ* ≠ 0.
    pub moment_equilibrium: MomentEquilibrium,
}

/// Where the grasp is in moment equilibrium, M(θ*) = 0.
///
/// K, the period and the verdicts of a [`StabilityReport`] are about θ = 0.
/// When M(0) ≠ 0 the grasp is not at rest there: these are the numbers
/// about θ* instead.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum MomentEquilibrium {
    /// M(0) = 0 within [`BALANCE_TOLERANCE`]: θ* = 0 and the report is
    /// about it already.
    AtZero,
    /// M(0) ≠ 0 and M(θ*) = 0 at θ* ≠ 0 in the valid range.
    Found {
        /// θ* \[deg\].
        theta_deg: f64,
        /// K = −dM/dθ at θ* \[N·mm/rad\].
        stiffness: Option<f64>,
        /// Every verdict with θ* as the reference: the report of the grasp
        /// rebased at θ* ([`Grasp::rebased`]). Its range, angles and
        /// evidence are measured from θ*.
        about: Box<StabilityReport>,
    },
    /// M(0) ≠ 0 and M keeps one sign over the sampled valid range: the grasp
    /// has no equilibrium where the model holds.
    NoRootInRange {
        /// The smallest M sampled over the range \[N·mm\].
        m_min_nmm: f64,
        /// The largest M sampled over the range \[N·mm\].
        m_max_nmm: f64,
    },
    /// Not looked for: this report is itself the one about a θ* found by
    /// the caller.
    NotSought,
}

/// Tolerance on |M(0)| \[N·mm\], relative to Σ|terms|, for calling a grasp
/// balanced in Theorem 2: rounding of a few operations per contact.
pub const BALANCE_TOLERANCE: f64 = 1e-9;

/// Every verdict for `grasp`, with the weight of `mass` \[kg\] in (2),
/// and where M = 0 ([`MomentEquilibrium`]).
#[must_use]
pub fn report(grasp: &Grasp, mass: f64) -> StabilityReport {
    report_with(grasp, mass, true)
}

/// θ* and the report about it, for a grasp that is not balanced at 0.
fn search_equilibrium(grasp: &Grasp, mass: f64) -> (Option<f64>, MomentEquilibrium) {
    let found = grasp
        .equilibrium_angle()
        .and_then(|t| grasp.rebased(t).ok().map(|g| (t, g)));
    match found {
        Some((t, g)) => (
            Some(t.to_degrees()),
            MomentEquilibrium::Found {
                theta_deg: t.to_degrees(),
                stiffness: grasp.stiffness_at(t),
                about: Box::new(report_with(&g, mass, false)),
            },
        ),
        None => {
            let range = grasp.valid_range();
            let (lo, hi) = interior_samples(&range, SAMPLES)
                .into_iter()
                .filter_map(|t| grasp.moment(t))
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), m| {
                    (a.min(m), b.max(m))
                });
            (
                None,
                MomentEquilibrium::NoRootInRange {
                    m_min_nmm: lo,
                    m_max_nmm: hi,
                },
            )
        }
    }
}

fn report_with(grasp: &Grasp, mass: f64, search: bool) -> StabilityReport {
    let range = grasp.valid_range();
    let lemma1: Vec<_> = grasp.contacts().iter().map(|c| lemma1(c, &range)).collect();
    let lemma2: Vec<_> = grasp.contacts().iter().map(|c| lemma2(c, &range)).collect();
    let t2: Vec<_> = grasp
        .contacts()
        .iter()
        .map(|c| theorem2_condition(c, &range))
        .collect();
    let m0 = grasp.moments_at_zero().m;
    let scale: f64 = grasp
        .contacts()
        .iter()
        .map(|c| {
            let s = c.state(0.0);
            s.moment_r().abs() + (c.setup().h * s.f_phi.unwrap_or(0.0)).abs()
        })
        .sum();
    let balanced = m0.abs() <= BALANCE_TOLERANCE * scale.max(1.0);
    let (equilibrium_theta_deg, moment_equilibrium) = if balanced {
        (Some(0.0), MomentEquilibrium::AtZero)
    } else if search {
        search_equilibrium(grasp, mass)
    } else {
        (None, MomentEquilibrium::NotSought)
    };
    let hard_contacts = grasp.hard_contacts();
    let condition12 = grasp
        .contacts()
        .iter()
        .map(|c| {
            c.setup()
                .mu
                .map(|mu| hard::condition12(c.setup().l, c.setup().h, mu))
        })
        .collect();
    let mu_required = grasp
        .contacts()
        .iter()
        .map(|c| hard::gamma_m(c.setup().l, c.setup().h).1)
        .collect();
    // The θ = 0 forces carry the rounding of (13)–(14) on the state: a
    // bound on |δf| [N] per contact, doubled for the second-order terms.
    let force_errors: Vec<f64> = grasp
        .contacts()
        .iter()
        .map(|c| force_rounding(c, &c.state(0.0)).map_or(0.0, |(r, p)| 2.0 * (r + p)))
        .collect();
    let friction_cone = hard_contacts
        .iter()
        .zip(&force_errors)
        .map(|(c, &e)| {
            c.mu.map(|mu| hard::friction_cone_with(c.force, c.normal, mu, e))
        })
        .collect();
    // Theorem 2's hypotheses besides M(0) = 0: none may fail, and it
    // applies when none is at the boundary either.
    let no_fail = t2
        .iter()
        .map(Verdict::fails)
        .chain(lemma1.iter().map(Verdict::fails))
        .all(|f| !f);
    let none_at = t2
        .iter()
        .map(Verdict::at_boundary)
        .chain(lemma1.iter().map(Verdict::at_boundary))
        .all(|b| b.is_none());
    StabilityReport {
        range,
        m_at_zero: m0,
        stiffness: grasp.stiffness(),
        theorem2_applies: balanced && no_fail && none_at,
        theorem2_at_boundary: balanced && no_fail && !none_at,
        lemma1,
        lemma2,
        theorem2_condition: t2,
        moment_stability: moment_stability(grasp),
        theorem1: hard::theorem1_with(&hard_contacts, &force_errors),
        condition10: hard::condition10_with(&hard_contacts, &force_errors),
        condition12,
        mu_required,
        friction_cone,
        equilibrium: hard::equilibrium_residual(&hard_contacts, mass),
        equilibrium_without_weight: hard::equilibrium_residual(&hard_contacts, 0.0),
        equilibrium_theta_deg,
        moment_equilibrium,
    }
}
