//! The components a game adds, and what the plugin publishes.

use bevy::prelude::*;
use rapier_softfinger::{ContactReport, Fingertip, SoftFingerBuilder};

/// A soft semicircular fingertip on the entity's ball collider: the
/// stiffness of the model's [`Fingertip`] (its radius is the ball's, read
/// through the world's length unit), where it points and the optional slip
/// and damping. Changing it at run time registers the finger again: its
/// contacts end and start afresh from [`Self::initial_shear`].
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct SoftFinger {
    /// Radial stiffness coefficient k_r \[N/mm²\].
    pub k_r: f64,
    /// Shear stiffness coefficient k_φ \[N/mm²\].
    pub k_phi: f64,
    /// Polar angle \[rad\], in the frame of the rigid body the collider is
    /// attached to, that the fingertip's apex points along: π for a finger
    /// pressing on an object to its left.
    pub pointing: f64,
    /// Coulomb limit μ (|F_φ| ≤ μ F_r, slipping beyond it); `None`: the
    /// contact sticks, as in the paper.
    pub friction: Option<f64>,
    /// Viscous damping c \[N·s/mm\] on the radial deformation rate.
    pub radial_damping: f64,
    /// The shear δ_φ \[rad\] a new contact starts with.
    pub initial_shear: f64,
}

impl SoftFinger {
    /// A sticking, undamped finger of the stiffness of `fingertip`,
    /// pointing along +y of its body (`pointing` = π/2).
    #[must_use]
    pub fn new(fingertip: Fingertip) -> Self {
        Self {
            k_r: fingertip.k_r,
            k_phi: fingertip.k_phi,
            pointing: std::f64::consts::FRAC_PI_2,
            friction: None,
            radial_damping: 0.0,
            initial_shear: 0.0,
        }
    }

    /// The paper's fingertip stiffness (Appendix B).
    #[must_use]
    pub fn paper() -> Self {
        Self::new(Fingertip::PAPER)
    }

    /// Points the apex along polar angle `angle` \[rad\] of the body's frame.
    #[must_use]
    pub fn pointing(mut self, angle: f64) -> Self {
        self.pointing = angle;
        self
    }

    /// Lets the contact slip beyond |F_φ| = μ F_r.
    #[must_use]
    pub fn friction(mut self, mu: f64) -> Self {
        self.friction = Some(mu);
        self
    }

    /// Viscous damping c \[N·s/mm\] on the radial deformation rate.
    #[must_use]
    pub fn radial_damping(mut self, c: f64) -> Self {
        self.radial_damping = c;
        self
    }

    /// The shear δ_φ \[rad\] a new contact starts with.
    #[must_use]
    pub fn initial_shear(mut self, delta_phi: f64) -> Self {
        self.initial_shear = delta_phi;
        self
    }

    /// The plugin's finger (checked when it is registered).
    #[must_use]
    pub fn to_finger(&self) -> rapier_softfinger::SoftFinger {
        let mut b = SoftFingerBuilder::new(self.k_r, self.k_phi)
            .pointing(self.pointing)
            .radial_damping(self.radial_damping)
            .initial_shear(self.initial_shear);
        if let Some(mu) = self.friction {
            b = b.friction(mu);
        }
        b.build()
    }
}

/// An object soft fingers can hold, on the entity's cuboid or
/// convex-polygon collider.
#[derive(Component, Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SoftObject;

/// One soft contact after the last physics step, with the entities that
/// carry its colliders.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SoftContact {
    /// The finger's collider entity.
    pub finger: Entity,
    /// The object's collider entity.
    pub object: Entity,
    /// The plugin's report: model quantities in mm, rad and N; `force`,
    /// `point` and `torque` in world units (pixels for a pixel world).
    pub report: ContactReport,
}

/// Every soft contact after the last physics step, in the plugin's order
/// (by finger, then object collider).
#[derive(Resource, Clone, Debug, Default)]
pub struct SoftContacts {
    /// The contacts.
    pub contacts: Vec<SoftContact>,
}

impl SoftContacts {
    /// The contact of `finger` with `object`, if they touch.
    #[must_use]
    pub fn get(&self, finger: Entity, object: Entity) -> Option<&SoftContact> {
        self.contacts
            .iter()
            .find(|c| c.finger == finger && c.object == object)
    }
}

/// A soft contact beginning or ending, with the collider entities (also
/// sent when a finger or an object is despawned or unregistered).
#[derive(Message, Clone, Copy, Debug, PartialEq, Eq)]
pub enum SoftContactEvent {
    /// A contact began.
    Started {
        /// The finger's collider entity.
        finger: Entity,
        /// The object's collider entity.
        object: Entity,
    },
    /// A contact ended.
    Ended {
        /// The finger's collider entity.
        finger: Entity,
        /// The object's collider entity.
        object: Entity,
    },
}
