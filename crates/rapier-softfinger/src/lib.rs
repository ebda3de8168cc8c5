//! Soft semicircular fingertips for [Rapier 2D](https://rapier.rs): the force
//! law of `softgrasp-model` as a custom contact between finger discs and
//! convex polygons, with per-contact deformation state.
//!
//! A finger is a ball collider on any body (fixed, kinematic or dynamic); an
//! object is a cuboid or convex-polygon collider. For every finger–object
//! pair in reach, [`SoftFingerPipeline`] turns Rapier's rigid contact off (for
//! that pair only), follows the contact's material angle φ and shear δ_φ
//! with the rolling law, evaluates F_r (13) and F_φ (14) with
//! [`softgrasp_model::Fingertip`] (the one place the law lives) and hands the
//! forces to Rapier. Symbols and sign conventions are those of
//! [`softgrasp_model`]'s crate docs.
//!
//! # Adding soft fingers to an existing world
//!
//! ```
//! use rapier_softfinger::prelude::*;
//! use rapier_softfinger::rapier::prelude::*;
//!
//! let mut world = PhysicsWorld::new();
//! let object = world.bodies.insert(RigidBodyBuilder::dynamic());
//! let box_co = world.colliders.insert_with_parent(ColliderBuilder::cuboid(0.05, 0.06), object, &mut world.bodies);
//! let mut soft = SoftFingerPipeline::new(); // world lengths in metres
//! soft.insert_object(box_co, &mut world.colliders).unwrap();
//! for (x, towards) in [(-0.058, 0.0), (0.058, std::f64::consts::PI)] {
//!     let body = world.bodies.insert(RigidBodyBuilder::fixed().translation(Vector::new(x, 0.0)));
//!     let disc = world.colliders.insert_with_parent(ColliderBuilder::ball(0.010), body, &mut world.bodies);
//!     let finger = SoftFingerBuilder::stiffness_of(Fingertip::PAPER).pointing(towards).build();
//!     soft.insert_finger(disc, finger, &mut world.colliders).unwrap();
//! }
//! soft.step_world(&mut world, &(), &()); // instead of world.step()
//! assert_eq!(soft.reports().len(), 2);
//! ```
//!
//! A fingertip is a half disc: its soft side spans the polar angles (0, π)
//! of the finger frame, with the apex at π/2. Point it at the object with
//! [`SoftFingerBuilder::pointing`]; a contact near 0 or π is at the base of
//! the half disc, where the shear law (14) is singular (reported as
//! [`ContactFlags::at_base`]).
//!
//! # Units
//!
//! The fingertip's stiffness is given in the model's units (N/mm²), its
//! radius once, as the ball collider's (read in mm through the world's
//! unit). The world's length unit is metres unless
//! [`SoftFingerPipeline::with_meters_per_unit`] says otherwise; masses are kg and times s, so world forces are
//! kg·unit/s² (N for metres). Reports carry the model quantities in mm, rad
//! and N, and the world force, point and torque in world units.
//!
//! # How the force reaches Rapier
//!
//! Before [`PhysicsPipeline::step`](rapier::pipeline::PhysicsPipeline::step)
//! the plugin adds its force and its torque about the body's centre of mass
//! with `add_force` and `add_torque` (the finger body gets
//! the opposite force when it is dynamic; a stiff step hands its load over
//! as described under [Stiff steps](#stiff-steps)); after the step it restores each
//! body's user force and torque to what the user had set, bit for bit. A
//! force added this way changes the velocity by exactly F dt / m over the
//! step, and Rapier integrates it consistently with gravity in its substeps.
//! An impulse applied before the step would not be: its whole Δv acts during
//! every substep while gravity enters 1/n per substep, which biases the
//! position against gravity by (n − 1)/(2n) · (F/m) dt² per step.
//!
//! With n substeps, Rapier's update for a force held constant over the step is
//! x′ = x + v dt + (n + 1)/(2n) · a dt². The plugin therefore evaluates its
//! geometry (by default, [`ContactTiming::Symplectic`]) at the pose the
//! bodies start the step from, advanced along their current velocities by
//! α dt with α = (n − 1)/(2n). The step is then a drift–kick–drift splitting,
//! which is symplectic: the energy of an undamped grasp stays bounded instead
//! of growing by ≈ (n − 1)/(2n) ω² dt² per step. With one substep α = 0 and
//! the geometry is exactly that of the step's start;
//! [`ContactTiming::StepStart`] forces that for any n.
//!
//! # Step size
//!
//! The soft contact is stiff: the paper's example 1 rings at about 37 Hz
//! (ω ≈ 234 rad/s), and an explicit force step diverges once ω dt nears 2.
//! While the contacts' stiffness estimate
//! ([`SoftFingerPipeline::omega_max`]) gives ω dt at most
//! [`Substepping::max_omega_dt`] (0.5 by default), a step is the explicit one
//! above, and the paper's undamped law is followed as it is: a robot at
//! dt = 1 ms needs nothing else. The `softgrasp` workspace's
//! docs/performance.md has the accuracy table against dt.
//!
//! # Stiff steps
//!
//! Above that bound, what a step does is [`StiffSteps`]:
//!
//! - [`StiffSteps::Implicit`] (the default), for game rates such as
//!   dt = 1/60 s: still one Rapier step, with the soft load made linearly
//!   implicit. The plugin takes J, the derivative of every contact's force
//!   and torque with respect to the poses of the dynamic bodies it touches,
//!   by central differences of the law itself, and solves backward Euler,
//!   (1 − dt² W J) Δv = dt (W G + a_ext) + (1 − α) dt² W J v, over each
//!   island of bodies that share soft contacts (W the inverse masses, G the
//!   soft load, a_ext gravity and the user's force, v the velocities, α of
//!   [`ContactTiming`]). Δv is given to the bodies as a change of velocity
//!   before Rapier's step, with a force that cancels gravity and the user's
//!   force over the step, so that Rapier moves them by dt (v + Δv), as
//!   backward Euler does. This is stable at any dt and dissipates what it
//!   cannot resolve: the modes with ω dt ≫ 1 are damped within a few steps,
//!   a held object comes to rest at the law's equilibrium (where it would
//!   rest at a fine step) and falls asleep with Rapier's sleep settings, and
//!   a kick's energy is lost rather than gained. It changes the paper's
//!   undamped dynamics into damped ones at those modes, in the way MuJoCo's
//!   implicit soft constraints and XPBD's compliance do; the equilibria, the
//!   static torque M(θ) and the contact reports are the law's. Other bodies
//!   of the world are stepped once, as without the plugin.
//!
//!   Two limits are put on the solve where the linearisation cannot hold
//!   within a step (a contact coming out of deep penetration or swept past
//!   its fingertip's base). A spin the solve would give a body past Rapier's
//!   cap of π/4 a step is held at the cap and the rest solved for it (a
//!   fingertip disc on a dynamic body, of small inertia, asks for such
//!   spins). And the kinetic energy the soft load gives an island in a step
//!   is at most the smaller of its contacts' elastic energy and the
//!   linearised load's work over the step; beyond, the soft part of the
//!   velocity change is scaled down to it. A grasp within its contacts'
//!   linear range spins far below the cap and gains about that work or
//!   less, and its steps are left all but untouched.
//!
//!   The solve treats every dynamic body in soft contact as free: it knows
//!   nothing of Rapier's joints. A dynamic finger on a joint (a gripper's jaw
//!   on a prismatic joint with a motor, say) would be given a velocity that
//!   the joint takes back within the same step, and the object it presses on
//!   would feel the contact as if held by a free jaw of the jaw's mass (at
//!   60 Hz a 0.05 kg jaw gives an effective stiffness of m/dt² ≈ 180 N/m,
//!   and the grasp slips). [`SoftFingerPipeline::step`] and
//!   [`SoftFingerPipeline::step_world`], which see the joints, therefore
//!   split the stiff steps of a world where a finger is on a dynamic body
//!   with a joint, as [`StiffSteps::Split`] does. A caller of
//!   [`SoftFingerPipeline::begin_step`] should drive such fingers as
//!   kinematic bodies (set each jaw's next pose) at a game's step.
//! - [`StiffSteps::Split`]: the paper's undamped law kept exact, for a
//!   research run at a large dt. [`SoftFingerPipeline::step`] and
//!   [`SoftFingerPipeline::step_world`] split the step into k Rapier steps
//!   of dt/k with k from [`Substepping`]; the user's solver substeps are
//!   spread over the parts, position-based kinematic bodies reach their
//!   targets in equal parts, and events of all parts are reported. Every body
//!   of the world is then stepped k times.
//!
//! A caller that runs the Rapier step itself (bevy_rapier's, say) calls
//! [`SoftFingerPipeline::begin_step`] with the world's gravity, steps Rapier
//! once with [`SoftFingerPipeline::hooks`], and calls
//! [`SoftFingerPipeline::end_step`]: with [`StiffSteps::Implicit`] that is
//! enough at any dt.
//!
//! # Pairs in reach, and how rigid contact is turned off
//!
//! Finger–object pairs are found with a neighbour list. It holds the pairs whose
//! bounding circles come within a skin of half the largest fingertip radius.
//! The list is rebuilt on a uniform grid whenever a finger or an object has
//! moved by more than half the skin. Each step, every listed pair is
//! evaluated at the poses the step starts from.
//!
//! Rapier's own rigid contact is turned off for those pairs by
//! [`PairFilter::Hooks`] (the default). The plugin's [`SoftFingerHooks`]
//! returns `None` for finger–object pairs and passes every other pair to
//! the user's hooks, or to Rapier's default. [`PairFilter::CollisionGroups`]
//! keeps the pairs out of Rapier altogether, with a collision-group bit: it is
//! faster, but exact only under the conditions its docs state.
//!
//! # Speed
//!
//! A step evaluates each finger–object pair in reach once, and reads each
//! registered collider and its body about once; a contact tests only what can
//! change between steps (the user's collision groups of a pair are fixed at
//! registration and tested when the pair enters the neighbour list). The
//! reads go through Rapier's getters, which inline into the plugin only with
//! link-time optimisation: build the application's release profile with
//! `lto = "fat"` and `codegen-units = 1` for the plugin's full speed.
//!
//! # Features
//!
//! - `f32` (default): on `rapier2d`; `f64`: on `rapier2d-f64` (wins when both
//!   are on). [`rapier`] is the engine in use, so user code can be written
//!   against `rapier_softfinger::rapier` for both.
//! - `serde-serialize`: [`SoftFingerPipeline`] implements `Serialize` and
//!   `Deserialize`; snapshot it together with Rapier's sets and a restored run
//!   continues bit for bit. (The state is `f64`; a JSON snapshot keeps it
//!   exact only with `serde_json`'s `float_roundtrip` feature.)
//! - `enhanced-determinism`, `parallel`: passed through to Rapier.

#![warn(missing_docs)]

#[cfg(all(feature = "f32", not(feature = "f64")))]
pub use rapier2d as rapier;
#[cfg(feature = "f64")]
pub use rapier2d_f64 as rapier;
#[cfg(not(any(feature = "f32", feature = "f64")))]
compile_error!("rapier-softfinger needs the feature `f32` (default) or `f64`");

mod convert;
mod error;
mod finger;
mod geometry;
mod pipeline;
mod report;

pub use error::SoftFingerError;
pub use finger::{SoftFinger, SoftFingerBuilder};
pub use geometry::{Outline, Touch};
pub use pipeline::{
    ContactTiming, DEEP_FRACTION, KEEP_AWAKE_FRACTION, PairFilter, SoftFingerHooks,
    SoftFingerPipeline, StiffSteps, Substepping,
};
pub use report::{ContactEvent, ContactFlags, ContactReport, Feature};
pub use softgrasp_model::Fingertip;

/// The types a user of the plugin needs.
pub mod prelude {
    pub use crate::{
        ContactEvent, ContactFlags, ContactReport, ContactTiming, Feature, Fingertip, PairFilter,
        SoftFinger, SoftFingerBuilder, SoftFingerError, SoftFingerHooks, SoftFingerPipeline,
        StiffSteps, Substepping,
    };
}
