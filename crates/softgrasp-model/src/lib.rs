//! The analytic moment-stability model of an object grasped by semicircular
//! soft fingertips in 2D, after "Stability Analysis of Grasped Object by
//! Soft-Fingers based on Moment Stability". Equation numbers (n) are the
//! paper's. Everything is `f64` and free of any physics engine.
//!
//! # Symbols
//!
//! Each symbol is defined here once; the rest of the crate links back.
//!
//! | symbol | code | meaning | unit | sign |
//! |---|---|---|---|---|
//! | θ | `theta` | rotation of the object about its COM | rad | counter-clockwise > 0 |
//! | n_i | [`ContactSetup::normal`] | outward unit normal of the face of contact i (object frame) | – | – |
//! | t_i | [`ContactSetup::tangent`] | face tangent, t = k × n (n turned by +90°) | – | – |
//! | h_i | `h` | distance of the face from the COM along n | mm | > 0 |
//! | l_i | `l` | offset of the contact from the COM along t | mm | + along t |
//! | r_i | `radius` | fingertip radius | mm | > 0 |
//! | k_r, k_φ | `k_r`, `k_phi` | stiffness coefficients of (13), (14) | N/mm² | > 0 |
//! | φ_i | `phi` | material contact angle in the finger frame Σ_F | rad | 0 < φ < π |
//! | δ_r,i | `delta_r` | radial deformation; r − δ_r is the distance centre → contact | mm | > 0 in contact |
//! | δ_φ,i | `delta_phi` | shear deformation; the contact direction is at ψ = φ − δ_φ in Σ_F | rad | – |
//! | ψ_i | `psi` | polar angle of the contact direction in Σ_F | rad | – |
//! | β_i | [`SoftContact::beta`] | angle of the COM → finger-centre line from n, (17) | rad | sign of l |
//! | L_i | [`SoftContact::big_l`] | distance COM → finger centre, (18) | mm | > 0 |
//! | r_a,i | `r_a` | distance finger centre → contact, (28) | mm | > 0 |
//! | F_r,i | `f_r` | radial force, (13), along x_C | N | ≥ 0 pushes |
//! | F_φ,i | `f_phi` | shear force, (14), along y_C | N | sign of δ_φ |
//! | M, M_r, M_φ | [`Moments`] | moment on the object about the COM, (25)–(27) | N·mm | counter-clockwise > 0 |
//! | M_h | [`hard::moment`] | hard-finger moment with invariant forces, (6)/(8) | N·mm | counter-clockwise > 0 |
//! | K | [`Grasp::stiffness`] | −dM/dθ at θ = 0 | N·mm/rad | > 0 restores |
//! | I | `inertia` | moment of inertia about the COM | kg·mm² | > 0 |
//! | μ_i | `mu` | friction coefficient | – | ≥ 0 |
//!
//! Scene files use degrees for angles (`phi0_deg`, …); the API uses radians.
//!
//! # Conventions
//!
//! These make (26)–(37) exact vector identities.
//!
//! - The COM is fixed at the origin; the object turns by θ about it.
//! - Contact i lies on a face with outward unit normal n_i and tangent
//!   t_i = k × n_i; l_i is measured along t_i. The paper's finger 1 is on the
//!   right face (n = +x), finger 2 on the left face (n = −x), so two contacts
//!   50 mm above the COM have l = (+50, −50) and β = (+41°, −41°).
//! - The finger centre is fixed in the world at
//!   C_i = (h_i + r_i − δ_r,i(0)) n_i + l_i t_i, whence
//!   β_i = atan2(l_i, r_i − δ_r,i(0) + h_i) (17) and L_i = |C_i| (18).
//! - After a rotation θ the contact point is the foot of the perpendicular
//!   from C_i to the turned face: r_a = L cos(β − θ) − h (28) and
//!   δ_r = r − r_a (29).
//! - The contact frame Σ_C has x_C = −n_i (from the finger centre into the
//!   object) and y_C = −t_i. The force ON THE OBJECT is F_r x_C + F_φ y_C.
//!   Its torque about the COM is L sin(β − θ) F_r for the normal part (26)
//!   and −h F_φ for the shear part (27), exactly.
//! - The finger frame is turned so that the contact direction −n_i has polar
//!   angle ψ = φ − δ_φ in it; ψ turns with the object (dψ = dθ, (31)).
//!
//! # The rolling law
//!
//! (24)/(32): the contact advances the same arc length on both surfaces. With
//! s the contact's coordinate along the face tangent in the OBJECT's frame,
//! each step changes the material angle by Δφ = −Δs / (r − δ_r), and the
//! shear is δ_φ = φ − ψ. For fixed fingers and the object turning about its
//! COM this gives dφ/dθ = 1 + h / r_a, (34)–(37). [`world`] integrates the law
//! numerically; [`SoftContact`] uses its closed form.
//!
//! # The rolling law in a simulator
//!
//! Where both bodies move, a simulator steps the law of the previous section
//! contact by contact:
//!
//! - s is the contact point's coordinate along the object's boundary,
//!   measured in the OBJECT's frame; Δs its change over the step (across a
//!   vertex, the arc length along the boundary);
//! - the material angle changes by Δφ = −Δs / (r − δ_r), (24)/(32)
//!   ([`rolling::rolling_step`]);
//! - ψ is the polar angle of the contact direction in the FINGER's frame,
//!   and the shear is δ_φ = φ − ψ.
//!
//! Checks: a finger rolling without slip on a resting object leaves δ_φ
//! unchanged; a finger sliding (and sticking) along it shears it; fixed
//! fingers and the object turning about its COM give dφ/dθ = 1 + h / r_a,
//! which is (34)–(37) exactly. Contact loss (δ_r ≤ 0) ends the contact; a
//! new contact starts with δ_φ = 0 unless a scene sets it.
//!
//! Two extensions of the paper make the law usable in a simulation:
//!
//! - near the fingertip's base (φ → 0 or π) the shear law (14) is evaluated
//!   at φ held [`fingertip::BASE_MARGIN`] inside (0, π)
//!   ([`fingertip::regularised_phi`]);
//! - a Coulomb limit |F_φ| ≤ μ F_r lets the contact slip
//!   ([`fingertip::friction_cap`]); the paper leaves slip to future work.
//!
//! A simulator's step size follows from the contact's stiffness,
//! [`Fingertip::contact_stiffness`].
//!
//! # Where this crate departs from the printed paper
//!
//! - (37) prints the increment only. The state is
//!   δ_φ(θ) = δ_φ(0) + h/√(L² − h²) (f(0) − f(θ)) and
//!   φ(θ) = φ(0) + θ + h/√(L² − h²) (f(0) − f(θ)), from (30)–(31) and (35).
//! - (42) prints the prefactor k_r π δ_r / 3; differentiating (26) gives
//!   3 k_r π L² δ_r (see [`SoftContact::dmoment_r_dtheta`]). The sign, and so
//!   Lemma 1, is unaffected.
//! - (1) is implemented as the cone |f·t| ≤ μ f·e_n, f·e_n ≥ 0 (see
//!   [`hard::friction_cone`]).
//! - (12) is stated for l > 0; [`hard::condition12`] uses |l| and says which
//!   way the force must tilt.
//! - Section II's sentence swaps h and l; (12), (17) and the examples need the
//!   reading above.
//! - Example 3: (18) gives L = √(80² + 18²) = 82.0 mm; the paper prints 81.2.
//!   The crate uses (18).
//! - The examples' initial states give M(0) = 0 but do not balance forces:
//!   in all three, both shear forces push the object along −y, and (15) has
//!   no gravity term. A faithful simulation locks the object's translation,
//!   the paper's own assumption ("the object is only rotated around the
//!   center of mass").
//! - Hard finger, example 1: with the example's own forces at θ = 0,
//!   Σ pᵀf = −781 N·mm < 0, so (9) fails and M_h restores nothing, while the
//!   text says "all moments are the restoring forces". Example 2 (−166 N·mm,
//!   M_h destabilising) agrees with the text. The crate reports what the
//!   equations give.
//! - The prose of Fig. 9/11 names which of F_r1, F_r2 grows for θ > 0; the
//!   equations give the other one. Again the equations rule.
//!
//! # Reference values
//!
//! The closed form and the world-geometry evaluator ([`world`]) agree on
//! these to 1e-9 N·mm. Scenes: r = 10 mm, k_r = 0.377, k_φ = 0.166 N/mm²,
//! δ_r(0) = 2 mm. Example 1: l = (50, −50), h = 50, φ(0) = 90°,
//! δ_φ(0) = (+10°, −10°). Example 2: l = (−50, 50), otherwise as example 1.
//! Example 3: l = (80, −80), h = 10, φ(0) = (30°, 150°), δ_φ(0) = (+6°, −6°).
//! M_h takes the θ = 0 soft-finger forces as the invariant hard-finger
//! forces, (6).
//!
//! | scene | θ \[deg\] | M \[N·mm\] | M_r | M_φ | M_h | F_r1 \[N\] | F_φ1 \[N\] |
//! |---|---|---|---|---|---|---|---|
//! | ex1 | −1 | 590.239 | 426.670 | 163.569 | −13.633 | 9.8336 | 1.1759 |
//! | ex1 | 0.5 | −291.873 | −211.966 | −79.908 | 6.817 | 2.9041 | 3.8090 |
//! | ex1 | 2 | −1235.606 | −875.240 | −360.366 | 27.262 | 0.0999 | 5.5211 |
//! | ex2 | 1 | −659.099 | −426.670 | −232.429 | 2.903 | 9.8336 | 5.7834 |
//! | ex3 | 0.5 | −530.199 | −531.011 | 0.812 | 5.462 | 2.0095 | 3.2640 |
//! | ex3 | −1 | 1062.786 | 1064.043 | −1.257 | −10.924 | 13.6829 | 3.3164 |
//!
//! The valid ranges from (40) and 0 < φ < π are about ±2.3° for examples 1
//! and 2 and ±1.44° for example 3; beyond them one finger loses contact.
//!
//! Rotation alone: I = m (w² + H²) / 12 (example 1: 6.1e-4 kg·m²), and small
//! oscillations have ω = √(−M′(0) / I). For example 1 the period is about
//! 26.9 ms (a value of M′(0) = −33.8 N·m/rad, sometimes quoted, would give
//! 26.7 ms; the model's 33.32 gives 26.9). An explicit force step therefore
//! needs dt well under 1 ms.
//!
//! `softgrasp paper` writes a report that compares every claim of the
//! paper's section IV with these equations.
//!
//! # Beyond the paper: balance, equilibrium, rounding, plausibility
//!
//! - [`balance()`] solves the preloads δ_r(0) (all but the first contact,
//!   whose δ_r(0) is the grip) and δ_φ(0) (every contact) that make
//!   (15)–(16) hold with the object's weight m g at θ = 0; three or more
//!   contacts change least in the norm of
//!   [`balance::LEAST_CHANGE_NORM`].
//! - When M(0) ≠ 0 the grasp is not at rest at θ = 0:
//!   [`Grasp::equilibrium_angle`] finds θ* with M(θ*) = 0 in the valid range,
//!   and [`Grasp::rebased`] turns θ* into the reference, so that
//!   [`stability::report`] gives K, the period and every verdict about θ*
//!   ([`stability::MomentEquilibrium`]).
//! - A verdict whose deciding number lies within its rounding bound of the
//!   threshold is [`Verdict::AtBoundary`], with the bound (see
//!   [Verdicts at the boundary](#verdicts-at-the-boundary-within-rounding)).
//! - [`plausibility::scene_warnings`] and [`fit::StiffnessFit::warnings`]
//!   list input that is valid but looks like a mistake (mm typed as m,
//!   degrees as radians, …) as [`Warning`]s.

//!
//! # Verdicts at the boundary, within rounding
//!
//! A verdict is decided by the sign of a computed number (a margin). Where
//! that number lies within a bound on its rounding error of the threshold,
//! the computation cannot tell whether the condition holds, and the verdict
//! is [`Verdict::AtBoundary`] with that bound (`at the boundary, within
//! rounding (bound 2.10e-15)` in `softgrasp check`; `"verdict":
//! "at_boundary"` with `"rounding_bound"` in its JSON, in the unit of the
//! deciding number below) instead of failing or holding by a sign that
//! rounding chose. Each bound is a forward error bound of the number as the
//! crate computes it, against the same formula in exact arithmetic on the
//! same inputs, derived operation by operation in its doc comment.
//!
//! | verdict | deciding number, > 0 (or ≥ 0) to hold | bound | unit |
//! |---|---|---|---|
//! | Lemma 1 ([`stability::lemma1`]) | −g at the ends of (40), then −max dM_r/dθ | [`stability::g_rounding_bound`]; 3 k_r π L² r times it plus 8u \|dM_r/dθ\| | – ; N·mm/rad |
//! | (51) of Theorem 2 ([`stability::theorem2_condition`]) | the smallest braced factor over the samples | [`stability::theorem2_lhs_rounding_bound`] at that sample | rad²·mm |
//! | Theorem 2 itself ([`stability::StabilityReport::theorem2_at_boundary`]) | M(0) = 0, Lemma 1 and (51) | at the boundary when none fails and one of Lemma 1, (51) is | – |
//! | (5) ([`stability::moment_stability`]) | −max M(θ)/θ over the samples | [`stability::moment_rounding_bound`] / \|θ\| at that sample | N·mm/rad |
//! | Theorem 1, (9) ([`hard::theorem1_with`]) | Σ p_iᵀ f_i | [`hard::p_dot_f_rounding_bound_with`], (2n + 8) u Σ(\|p_x f_x\| + \|p_y f_y\|) + Σ \|p_i\| e_i | N·mm |
//! | (10) ([`hard::condition10_with`]) | each p_iᵀ f_i | the same bound of one contact | N·mm |
//! | (12) ([`hard::condition12`]) | μ − h/\|l\| | 2u h/\|l\| | – |
//! | friction cone (1) ([`hard::friction_cone_with`]) | f·e_n and μ f·e_n − \|f·t\| | 10u times the sum of the absolute values of their products, + e_i and (μ + 1) e_i | N |
//!
//! e_i \[N\] bounds the rounding of contact i's θ = 0 force, twice
//! [`stability::force_rounding`] (F_r's and F_φ's errors) at the preload:
//! the hard-finger verdicts of a soft grasp judge forces that (13)–(14)
//! computed. Given forces ([`hard::theorem1`] and the other functions
//! without `_with`) are taken as exact. u = [`verdict::UNIT_ROUNDOFF`].
//!
//! Lemma 2 has no such state: h / r_a of
//! two positive numbers is positive in `f64` as it is in exact arithmetic,
//! so rounding cannot decide it ([`stability::lemma2`]). M(0) = 0 in
//! Theorem 2 is judged with [`stability::BALANCE_TOLERANCE`], far above
//! rounding, so rounding cannot make it fail. The examples of the paper are
//! far from every bound: (51)'s is 3.8e-12 against a factor of 102 for
//! example 1. A grasp built on an exact 16-63-65 right triangle puts
//! Lemma 1 on its boundary, and one with φ(0) = 90° and δ_φ(0) = h/l rad at
//! the l where (51)'s factor is stationary at θ = 0 puts (51) on its
//! boundary (tests `verdict_rounding.rs`).

#![warn(missing_docs)]

pub mod balance;
pub mod contact;
pub mod error;
pub mod fingertip;
pub mod fit;
pub mod grasp;
pub mod hard;
pub mod plausibility;
pub mod rolling;
pub mod scene;
pub mod stability;
pub mod vec2;
pub mod verdict;
pub mod world;

pub use balance::{Balanced, Gravity, balance};
pub use contact::{Bound, ContactSetup, ContactState, RangeEnd, Regime, SoftContact, ValidRange};
pub use error::InputError;
pub use fingertip::{ContactForces, Fingertip, ForceDomain, ForceJacobian, Slip};
pub use grasp::{Grasp, GraspState, Moments};
pub use plausibility::{Warning, scene_warnings};
pub use scene::{PRESETS, Scene, SceneFile};
pub use vec2::Vec2;
pub use verdict::Verdict;
