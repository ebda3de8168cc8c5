//! How a [`SoftFingerPipeline`] is set up: world unit, contact timing, how
//! rigid contact is turned off, what a stiff step does.

use super::SoftFingerPipeline;
use super::state::Scratch;
use crate::error::SoftFingerError;
use crate::rapier::prelude::*;
use softgrasp_model::InputError;
use softgrasp_model::error::show;

/// Fraction of the radius below which r_a counts as deep penetration: the
/// shear law (14), singular at r_a = 0, is then not applied.
pub const DEEP_FRACTION: f64 = 0.01;

/// A contact whose force changes over a step by more than this fraction keeps
/// its bodies awake: Rapier's sleep test looks at velocities only, and would
/// otherwise freeze an elastic grasp in the middle of a slow swing.
pub const KEEP_AWAKE_FRACTION: f64 = 1e-4;

/// At which configuration the contact geometry of a step is evaluated.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(
    feature = "serde-serialize",
    derive(serde::Serialize, serde::Deserialize)
)]
pub enum ContactTiming {
    /// The step-start poses advanced along the bodies' velocities by α dt,
    /// α = (n − 1)/(2n) for n substeps; symplectic with Rapier's substepping
    /// (see the [crate docs](crate#how-the-force-reaches-rapier)). Equal to
    /// [`Self::StepStart`] when n = 1 or the bodies are at rest.
    #[default]
    Symplectic,
    /// The poses the step starts from.
    StepStart,
}

/// How Rapier's rigid contact between fingers and objects is turned off.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(
    feature = "serde-serialize",
    derive(serde::Serialize, serde::Deserialize)
)]
pub enum PairFilter {
    /// A physics hook returns `None` for finger–object pairs (see
    /// [`SoftFingerHooks`](super::SoftFingerHooks)). Composes with any hooks and collision groups of
    /// the user; Rapier still meets every finger–object pair in its narrow
    /// phase and cannot recycle their contacts.
    #[default]
    Hooks,
    /// Collision groups keep finger–object pairs out of Rapier altogether:
    /// a finger's memberships become `bit` alone and every object's filter
    /// loses `bit`. No hook is needed and Rapier does no work for these
    /// pairs. Exact only when `bit` is used by no other collider and every
    /// collider that should touch a finger has `bit` in its filter (true of
    /// Rapier's default filter, all groups). Set groups before registering.
    CollisionGroups(Group),
}

/// When a step is split into several Rapier steps, for stiff contacts at
/// large time steps.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde-serialize",
    derive(serde::Serialize, serde::Deserialize)
)]
pub struct Substepping {
    /// Largest ω dt allowed per Rapier step, ω being the stiffest contact
    /// mode (an upper estimate from the contacts of the last step). Default 0.5.
    pub max_omega_dt: f64,
    /// Most Rapier steps per step. Default 64; 1 turns splitting off.
    pub max_substeps: usize,
}

impl Default for Substepping {
    fn default() -> Self {
        Self {
            max_omega_dt: 0.5,
            max_substeps: 64,
        }
    }
}

impl Substepping {
    /// Never split a step.
    pub const OFF: Substepping = Substepping {
        max_omega_dt: f64::INFINITY,
        max_substeps: 1,
    };
}

/// What a step does when its contacts are too stiff for its `dt` (ω dt
/// above [`Substepping::max_omega_dt`]); below that bound every step is the
/// explicit one, whichever is chosen.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(
    feature = "serde-serialize",
    derive(serde::Serialize, serde::Deserialize)
)]
pub enum StiffSteps {
    /// One Rapier step, with the soft load made linearly implicit (backward
    /// Euler) over the bodies in soft contact: stable at any `dt`, and
    /// dissipative there, so a held object comes to rest (see the
    /// [crate docs](crate#stiff-steps)). Works with
    /// [`SoftFingerPipeline::begin_step`] around a Rapier step the caller runs.
    #[default]
    Implicit,
    /// The paper's undamped law kept exact: the step is split into k Rapier
    /// steps of dt/k, with k from [`Substepping`]. Every body of the world is
    /// stepped k times; only [`SoftFingerPipeline::step`] and
    /// [`SoftFingerPipeline::step_world`] split.
    Split,
}

impl SoftFingerPipeline {
    /// An empty pipeline for a world measured in metres.
    #[must_use]
    pub fn new() -> Self {
        Self {
            meters_per_unit: 1.0,
            timing: ContactTiming::default(),
            filter: PairFilter::default(),
            substepping: Substepping::default(),
            stiff_steps: StiffSteps::default(),
            explicit_only: false,
            fingers: Vec::new(),
            objects: Vec::new(),
            reports: Vec::new(),
            states: Vec::new(),
            presets: Vec::new(),
            events: Vec::new(),
            pending_wakes: Vec::new(),
            neighbours: Vec::new(),
            ref_fingers: Vec::new(),
            ref_objects: Vec::new(),
            neighbours_valid: false,
            omega_max: 0.0,
            roles: Vec::new(),
            gather_order: Vec::new(),
            roles_dirty: false,
            stamp: 0,
            max_finger_radius: 0.0,
            scratch: Scratch::default(),
        }
    }

    /// The same pipeline for a world whose length unit is `meters` metres
    /// (1.0 for metres, 0.001 for millimetres). Set it before registering.
    #[must_use]
    pub fn with_meters_per_unit(mut self, meters: f64) -> Self {
        self.meters_per_unit = meters;
        self
    }

    /// The same pipeline with another [`ContactTiming`].
    #[must_use]
    pub fn with_timing(mut self, timing: ContactTiming) -> Self {
        self.timing = timing;
        self
    }

    /// The same pipeline with another [`PairFilter`]. Set it before registering.
    #[must_use]
    pub fn with_pair_filter(mut self, filter: PairFilter) -> Self {
        self.filter = filter;
        self
    }

    /// The same pipeline with another [`Substepping`].
    #[must_use]
    pub fn with_substepping(mut self, substepping: Substepping) -> Self {
        self.substepping = substepping;
        self
    }

    /// The same pipeline with another [`StiffSteps`].
    #[must_use]
    pub fn with_stiff_steps(mut self, stiff_steps: StiffSteps) -> Self {
        self.stiff_steps = stiff_steps;
        self
    }

    /// What a step too stiff for its `dt` does.
    #[must_use]
    pub fn stiff_steps(&self) -> StiffSteps {
        self.stiff_steps
    }

    /// Whether a step of `dt` \[s\] with this step's ω runs the implicit load.
    pub(super) fn implicit_for(&self, dt: f64) -> bool {
        self.stiff_steps == StiffSteps::Implicit
            && !self.explicit_only
            && self.omega_max * dt > self.substepping.max_omega_dt
    }

    /// Metres per world length unit.
    #[must_use]
    pub fn meters_per_unit(&self) -> f64 {
        self.meters_per_unit
    }

    /// The contact timing.
    #[must_use]
    pub fn timing(&self) -> ContactTiming {
        self.timing
    }

    /// How rigid finger–object contact is turned off.
    #[must_use]
    pub fn pair_filter(&self) -> PairFilter {
        self.filter
    }

    /// When steps are split.
    #[must_use]
    pub fn substepping(&self) -> Substepping {
        self.substepping
    }

    /// Upper estimate of the stiffest contact mode in the last step \[rad/s\]:
    /// Σ over a body's contacts of (∂F_r/∂δ_r + ∂F_φ/∂(r_a δ_φ)) (1/m + ρ²/I),
    /// ρ the lever of the contact about the body's centre of mass; the largest
    /// body's square root.
    #[must_use]
    pub fn omega_max(&self) -> f64 {
        self.omega_max
    }

    /// How many Rapier steps a step of `dt` \[s\] is split into.
    #[must_use]
    pub fn substeps_for(&self, dt: f64) -> usize {
        let want = (self.omega_max * dt / self.substepping.max_omega_dt).ceil();
        if want.is_finite() && want > 1.0 {
            (want as usize).min(self.substepping.max_substeps.max(1))
        } else {
            1
        }
    }

    pub(super) fn mm_per_unit(&self) -> f64 {
        1000.0 * self.meters_per_unit
    }

    /// Skin of the neighbour list \[world units\]: half the largest finger radius.
    pub(super) fn skin(&self) -> f64 {
        0.5 * (self.max_finger_radius / self.mm_per_unit())
    }

    pub(super) fn check_unit(&self) -> Result<(), SoftFingerError> {
        if self.meters_per_unit.is_finite() && self.meters_per_unit > 0.0 {
            Ok(())
        } else {
            Err(InputError::new(
                "meters_per_unit",
                show(self.meters_per_unit),
                "must be a finite number > 0",
            )
            .into())
        }
    }
}
