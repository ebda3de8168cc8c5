//! Soft semicircular fingertips of [`rapier_softfinger`] as Bevy components,
//! on [bevy_rapier2d](https://docs.rs/bevy_rapier2d) and stepped by
//! bevy_rapier's own step.
//!
//! Add [`SoftFinger`] to an entity that carries a ball [`Collider`] and
//! [`SoftObject`] to one that carries a cuboid or convex-polygon collider,
//! and add [`SoftFingerPlugin`] next to bevy_rapier's `RapierPhysicsPlugin`
//! (same hooks type, same schedule). The plugin then:
//!
//! - registers the colliders with a [`SoftFingerPipeline`] once bevy_rapier
//!   has made them, keeps the entity–collider mapping, and registers them
//!   again when their [`SoftFinger`], [`Collider`] shape, [`CollisionGroups`]
//!   or [`ActiveHooks`] change; it unregisters them when the component is
//!   removed or the entity despawned;
//! - runs [`SoftFingerPipeline::begin_step`] after bevy_rapier's
//!   [`PhysicsSet::SyncBackend`] and [`SoftFingerPipeline::end_step`] after
//!   its [`PhysicsSet::StepSimulation`]: bevy_rapier steps Rapier itself,
//!   with its events, removals, quarantine and timestep modes;
//! - reads the length unit from bevy_rapier's integration parameters (a
//!   world in pixels works as it is: the fingertip stiffness stays in N/mm²);
//! - publishes each frame's contacts with entities in the [`SoftContacts`]
//!   resource, and their beginnings and ends as [`SoftContactEvent`]
//!   messages.
//!
//! # In a game
//!
//! ```no_run
//! use bevy::prelude::*;
//! use bevy_rapier2d::prelude::*;
//! use bevy_softfinger::prelude::*;
//!
//! fn setup(mut commands: Commands) {
//!     // 100 px a metre: a 10 × 12 cm box of 0.3 kg, fingertips of r = 1 cm.
//!     commands.spawn((
//!         RigidBody::Dynamic,
//!         Collider::cuboid(5.0, 6.0),
//!         ColliderMassProperties::Mass(0.3),
//!         SoftObject,
//!     ));
//!     for (x, pointing) in [(5.8, std::f64::consts::PI), (-5.8, 0.0)] {
//!         commands.spawn((
//!             Transform::from_xyz(x, 3.0, 0.0),
//!             RigidBody::KinematicPositionBased,
//!             Collider::ball(1.0),
//!             SoftFinger::paper().pointing(pointing).friction(0.8),
//!         ));
//!     }
//! }
//!
//! fn grip(contacts: Res<SoftContacts>) {
//!     for c in &contacts.contacts {
//!         println!("{:?} on {:?}: {} N", c.finger, c.object, c.report.f_r);
//!     }
//! }
//!
//! App::new()
//!     .add_plugins((
//!         MinimalPlugins,
//!         TransformPlugin,
//!         RapierPhysicsPlugin::<NoUserData>::pixels_per_meter(100.0),
//!         SoftFingerPlugin::<NoUserData>::default(),
//!     ))
//!     .add_systems(Startup, setup)
//!     .add_systems(PostUpdate, grip.after(PhysicsSet::Writeback))
//!     .run();
//! ```
//!
//! # How rigid contact is turned off
//!
//! The soft contact replaces Rapier's rigid contact between a finger and an
//! object. bevy_rapier builds the physics hooks of its step from the game's
//! [`BevyPhysicsHooks`] alone, and its adapter is private, so the plugin's
//! own filter ([`PairFilter::Hooks`]) could only be had by making the game
//! name a wrapper of ours as its hooks type. This plugin uses
//! [`PairFilter::CollisionGroups`] instead: a finger's collision memberships
//! become one reserved group bit ([`SoftFingerPlugin::with_reserved_group`],
//! [`Group::GROUP_32`] by default) and every object's filter loses that bit,
//! so Rapier never meets those pairs. The groups are written to bevy_rapier's
//! [`CollisionGroups`] component, so that bevy_rapier's own sync writes the
//! same groups whenever it runs. A game that sets a [`CollisionGroups`] on a
//! finger or an object later has it taken as its own groups, and the plugin
//! writes the reserved bit into it again. This is exact when no other
//! collider uses the reserved bit, and every collider that should touch a
//! finger keeps the bit in its filter (as the default groups, all bits, do).
//!
//! A game's own hooks run as before for every other pair. For a finger–object
//! pair where the game flagged either collider with
//! [`ActiveHooks::FILTER_CONTACT_PAIRS`], the soft contact asks the game's
//! [`BevyPhysicsHooks::filter_contact_pair`] whether the pair may touch: give
//! [`SoftFingerPlugin`] the game's hooks type.
//!
//! # Time steps
//!
//! bevy_rapier may run several Rapier steps per frame (`substeps` of its
//! [`TimestepMode`], or an `Interpolated` catch-up). The plugin predicts
//! them as bevy_rapier counts them and hands [`SoftFingerPipeline::begin_step`]
//! the frame as one step of their total duration, with all their solver
//! iterations: the soft load is held over the frame, and a stiff frame
//! (60 Hz) takes the plugin's implicit step ([`StiffSteps::Implicit`]).
//!
//! Only bevy_rapier's default context ([`DefaultRapierContext`]) is served;
//! fingers and objects linked to another context are left alone.

#![warn(missing_docs)]

mod components;
mod plugin;
mod registry;

pub use components::{SoftContact, SoftContactEvent, SoftContacts, SoftFinger, SoftObject};
pub use plugin::{SoftFingerPlugin, SoftFingerSet, SoftFingerState, SoftRegistrationError};
pub use rapier_softfinger;
pub use rapier_softfinger::{ContactReport, Fingertip, PairFilter, SoftFingerPipeline, StiffSteps};

#[cfg(doc)]
use bevy_rapier2d::prelude::{
    ActiveHooks, BevyPhysicsHooks, Collider, CollisionGroups, DefaultRapierContext, Group,
    PhysicsSet, TimestepMode,
};

/// What a game needs: the components, the plugin and its outputs.
pub mod prelude {
    pub use crate::{
        Fingertip, SoftContact, SoftContactEvent, SoftContacts, SoftFinger, SoftFingerPlugin,
        SoftFingerSet, SoftFingerState, SoftObject, SoftRegistrationError,
    };
}
