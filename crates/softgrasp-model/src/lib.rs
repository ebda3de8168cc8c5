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
//!
//! `softgrasp paper` writes a report that compares every claim of the
//! paper's section IV with these equations.

#![warn(missing_docs)]

pub mod contact;
pub mod error;
pub mod fingertip;
pub mod fit;
pub mod grasp;
pub mod hard;
pub mod scene;
pub mod stability;
pub mod vec2;
pub mod verdict;
pub mod world;

pub use contact::{Bound, ContactSetup, ContactState, RangeEnd, Regime, SoftContact, ValidRange};
pub use error::InputError;
pub use fingertip::{ContactForces, Fingertip, ForceDomain, ForceJacobian};
pub use grasp::{Grasp, GraspState, Moments};
pub use scene::{PRESETS, Scene, SceneFile};
pub use vec2::Vec2;
pub use verdict::Verdict;
