//! A soft fingertip attached to a ball collider.

use crate::error::SoftFingerError;
use softgrasp_model::error::show;
use softgrasp_model::{Fingertip, InputError};

/// A soft semicircular fingertip: the stiffness of the model's
/// [`Fingertip`], how it sits on its body and the optional extensions (slip,
/// damping).
///
/// Its radius is the ball collider's, given once: the pipeline reads it at
/// registration (in mm, through the world's unit) and makes the model's
/// fingertip of it ([`SoftFingerPipeline::fingertip`]).
///
/// The finger frame Σ_F is the finger body's frame turned by
/// `local_rotation`; its half disc spans the polar angles (0, π) in Σ_F.
///
/// [`SoftFingerPipeline::fingertip`]: crate::SoftFingerPipeline::fingertip
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde-serialize",
    derive(serde::Serialize, serde::Deserialize)
)]
pub struct SoftFinger {
    /// Radial stiffness coefficient k_r \[N/mm²\] of (13).
    pub k_r: f64,
    /// Shear stiffness coefficient k_φ \[N/mm²\] of (14).
    pub k_phi: f64,
    /// Rotation of Σ_F relative to the body's frame \[rad\].
    pub local_rotation: f64,
    /// Coulomb limit |F_φ| ≤ μ F_r, with slip beyond it. `None` (default):
    /// the contact sticks, as in the paper.
    pub friction: Option<f64>,
    /// Viscous damping on the radial deformation rate \[N·s/mm\]: adds
    /// c · dδ_r/dt to F_r (never making it pull). Default 0.
    pub radial_damping: f64,
    /// δ_φ \[rad\] that a new contact of this finger starts with. Default 0.
    pub initial_shear: f64,
}

/// Builds a [`SoftFinger`], in the style of Rapier's builders.
#[derive(Clone, Copy, Debug, PartialEq)]
#[must_use = "a builder does nothing until `build` is called"]
pub struct SoftFingerBuilder {
    finger: SoftFinger,
}

impl SoftFingerBuilder {
    /// A finger of stiffness k_r, k_φ \[N/mm²\], sticking, undamped, frame =
    /// body frame.
    pub fn new(k_r: f64, k_phi: f64) -> Self {
        Self {
            finger: SoftFinger {
                k_r,
                k_phi,
                local_rotation: 0.0,
                friction: None,
                radial_damping: 0.0,
                initial_shear: 0.0,
            },
        }
    }

    /// A finger of the stiffness of `fingertip` (its radius is the ball's).
    pub fn stiffness_of(fingertip: Fingertip) -> Self {
        Self::new(fingertip.k_r, fingertip.k_phi)
    }

    /// Turns the finger frame by `angle` \[rad\] relative to the body's frame.
    pub fn local_rotation(mut self, angle: f64) -> Self {
        self.finger.local_rotation = angle;
        self
    }

    /// Points the fingertip's apex (φ = π/2, the middle of the half disc)
    /// along the direction at polar angle `angle` \[rad\] in the body's frame:
    /// `local_rotation = angle − π/2`. A finger pressing on an object to its
    /// left (contact direction −x) points at π.
    pub fn pointing(mut self, angle: f64) -> Self {
        self.finger.local_rotation = angle - std::f64::consts::FRAC_PI_2;
        self
    }

    /// Limits the shear force to μ F_r and lets the contact slip beyond it.
    pub fn friction(mut self, mu: f64) -> Self {
        self.finger.friction = Some(mu);
        self
    }

    /// Viscous damping c \[N·s/mm\] on the radial deformation rate.
    pub fn radial_damping(mut self, c: f64) -> Self {
        self.finger.radial_damping = c;
        self
    }

    /// The shear δ_φ \[rad\] a new contact starts with.
    pub fn initial_shear(mut self, delta_phi: f64) -> Self {
        self.finger.initial_shear = delta_phi;
        self
    }

    /// The finger (checked when it is inserted into a pipeline).
    pub fn build(self) -> SoftFinger {
        self.finger
    }
}

impl SoftFinger {
    /// Checks every parameter; the error names it.
    pub fn validate(&self) -> Result<(), SoftFingerError> {
        for (field, x) in [("k_r", self.k_r), ("k_phi", self.k_phi)] {
            if !(x.is_finite() && x > 0.0) {
                return Err(InputError::new(field, show(x), "must be a finite number > 0").into());
            }
        }
        if !self.local_rotation.is_finite() {
            return Err(InputError::new(
                "local_rotation",
                show(self.local_rotation),
                "must be finite",
            )
            .into());
        }
        if let Some(mu) = self.friction {
            if !(mu.is_finite() && mu >= 0.0) {
                return Err(
                    InputError::new("friction", show(mu), "must be a finite number >= 0").into(),
                );
            }
        }
        if !(self.radial_damping.is_finite() && self.radial_damping >= 0.0) {
            return Err(InputError::new(
                "radial_damping",
                show(self.radial_damping),
                "must be a finite number >= 0",
            )
            .into());
        }
        if !(self.initial_shear.is_finite() && self.initial_shear.abs() < std::f64::consts::PI) {
            return Err(InputError::new(
                "initial_shear",
                show(self.initial_shear),
                "must be in (-pi, pi) rad",
            )
            .into());
        }
        Ok(())
    }
}
