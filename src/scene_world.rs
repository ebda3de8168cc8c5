//! A Rapier world with soft fingers built from a `softgrasp` scene (metres,
//! kg, s).
//!
//! The object's COM is at the origin, with the scene's mass and inertia about
//! it; each finger is a fixed body at the finger centre of the model's
//! conventions, C_i = (h_i + r_i − δ_r,i(0)) n_i + l_i t_i, turned so that the
//! contact direction −n_i has polar angle ψ_i(0) = φ_i(0) − δ_φ,i(0) in its
//! frame; each contact starts with the scene's δ_φ,i(0), so φ_i(0) is the
//! scene's too.

use crate::units::{f, real};
use rapier_softfinger::rapier::prelude::*;
use rapier_softfinger::{
    ContactTiming, SoftFingerBuilder, SoftFingerError, SoftFingerPipeline, StiffSteps, Substepping,
};
use softgrasp_model::hard::STANDARD_GRAVITY;
use softgrasp_model::{Scene, Vec2};

/// A model vector \[m\] as an engine vector.
fn vr(v: Vec2) -> Vector {
    Vector::new(real(v.x), real(v.y))
}

/// How to build the world of a scene.
#[derive(Clone, Copy, Debug, PartialEq)]
#[must_use = "options do nothing until a world is built with them"]
pub struct SceneOptions {
    /// Lock the object's translation, as the paper's analysis does (default true).
    pub lock_translation: bool,
    /// Standard gravity along −y (default off: the paper's (15) has none).
    pub gravity: bool,
    /// Step \[s\] (default 1e-4).
    pub dt: f64,
    /// Rapier substeps per step (default 1).
    pub substeps: usize,
    /// Contact timing (default [`ContactTiming::Symplectic`]).
    pub timing: ContactTiming,
    /// Use each contact's `mu` as a Coulomb slip limit (default off: stick).
    pub slip: bool,
    /// Let the object fall asleep when at rest (default off).
    pub can_sleep: bool,
    /// The bound above which a step is stiff (default [`Substepping::default`]).
    pub substepping: Substepping,
    /// What a stiff step does (default [`StiffSteps::Implicit`]).
    pub stiff_steps: StiffSteps,
}

impl Default for SceneOptions {
    fn default() -> Self {
        Self {
            lock_translation: true,
            gravity: false,
            dt: 1e-4,
            substeps: 1,
            timing: ContactTiming::default(),
            slip: false,
            can_sleep: false,
            substepping: Substepping::default(),
            stiff_steps: StiffSteps::default(),
        }
    }
}

impl SceneOptions {
    /// Sets the step \[s\].
    pub fn dt(mut self, dt: f64) -> Self {
        self.dt = dt;
        self
    }

    /// Sets the number of Rapier substeps.
    pub fn substeps(mut self, n: usize) -> Self {
        self.substeps = n;
        self
    }

    /// Locks or frees the object's translation.
    pub fn lock_translation(mut self, lock: bool) -> Self {
        self.lock_translation = lock;
        self
    }

    /// Turns gravity on or off.
    pub fn gravity(mut self, on: bool) -> Self {
        self.gravity = on;
        self
    }

    /// Sets the contact timing.
    pub fn timing(mut self, timing: ContactTiming) -> Self {
        self.timing = timing;
        self
    }

    /// Sets the step splitting.
    pub fn substepping(mut self, substepping: Substepping) -> Self {
        self.substepping = substepping;
        self
    }

    /// What a stiff step does.
    pub fn stiff_steps(mut self, stiff_steps: StiffSteps) -> Self {
        self.stiff_steps = stiff_steps;
        self
    }

    /// Turns the Coulomb slip limit on or off.
    pub fn slip(mut self, on: bool) -> Self {
        self.slip = on;
        self
    }
}

/// A scene's world, its soft contacts and the handles that matter.
pub struct SceneWorld {
    /// The Rapier world (metres).
    pub world: PhysicsWorld,
    /// The soft contacts.
    pub soft: SoftFingerPipeline,
    /// The object's body.
    pub object: RigidBodyHandle,
    /// The object's collider.
    pub object_collider: ColliderHandle,
    /// Each contact's finger body and ball collider.
    pub fingers: Vec<(RigidBodyHandle, ColliderHandle)>,
    /// The object's inertia about its COM \[kg·m²\].
    pub inertia: f64,
}

impl SceneWorld {
    /// One step of the world with its soft contacts.
    pub fn step(&mut self) {
        self.soft.step_world(&mut self.world, &(), &());
    }

    /// The object's rotation θ \[rad\] (in (−π, π]).
    #[must_use]
    pub fn theta(&self) -> f64 {
        f(self.world.bodies[self.object].rotation().angle())
    }

    /// The object's angular velocity \[rad/s\].
    #[must_use]
    pub fn omega(&self) -> f64 {
        f(self.world.bodies[self.object].angvel())
    }

    /// Sum of the soft-contact torques on the object in the last step, about
    /// its COM \[N·mm\].
    #[must_use]
    pub fn soft_torque_nmm(&self) -> f64 {
        let t: f64 = self
            .soft
            .reports()
            .iter()
            .filter(|c| c.object == self.object_collider)
            .map(|c| f(c.torque))
            .sum();
        t * 1000.0
    }
}

/// Builds the world of `scene`. Each ball's radius is the contact's
/// fingertip radius, which the plugin reads back as the fingertip's.
pub fn build_world(scene: &Scene, options: &SceneOptions) -> Result<SceneWorld, SoftFingerError> {
    let mut world = PhysicsWorld::new();
    world.gravity = if options.gravity {
        Vector::new(0.0, real(-STANDARD_GRAVITY))
    } else {
        Vector::ZERO
    };
    world.integration_parameters.dt = real(options.dt);
    world.integration_parameters.num_solver_iterations = options.substeps.max(1);
    let inertia = scene.inertia * 1e-6;
    let mut body = RigidBodyBuilder::dynamic()
        .additional_mass_properties(MassProperties::new(
            Vector::ZERO,
            real(scene.mass),
            real(inertia),
        ))
        .can_sleep(options.can_sleep);
    if options.lock_translation {
        body = body.locked_axes(LockedAxes::TRANSLATION_LOCKED);
    }
    let object = world.bodies.insert(body);
    let outline: Vec<Vector> = scene.polygon.iter().map(|&p| vr(p * 1e-3)).collect();
    let collider = ColliderBuilder::convex_polyline(outline)
        .ok_or(SoftFingerError::ObjectNotConvexPolygon(
            ColliderHandle::invalid(),
        ))?
        .density(0.0);
    let object_collider = world
        .colliders
        .insert_with_parent(collider, object, &mut world.bodies);
    world.bodies[object].recompute_mass_properties_from_colliders(&world.colliders);
    let mut soft = SoftFingerPipeline::new()
        .with_timing(options.timing)
        .with_substepping(options.substepping)
        .with_stiff_steps(options.stiff_steps);
    soft.insert_object(object_collider, &mut world.colliders)?;
    let mut fingers = Vec::with_capacity(scene.contacts.len());
    for c in &scene.contacts {
        let n = c.normal();
        let psi0 = c.phi0 - c.delta_phi0;
        let frame = (-n).angle() - psi0;
        let centre = c.finger_centre() * 1e-3;
        let fb = world
            .bodies
            .insert(RigidBodyBuilder::fixed().pose(Pose::new(vr(centre), real(frame))));
        let fc = world.colliders.insert_with_parent(
            ColliderBuilder::ball(real(c.fingertip.radius * 1e-3)),
            fb,
            &mut world.bodies,
        );
        let mut builder = SoftFingerBuilder::stiffness_of(c.fingertip);
        if let (true, Some(mu)) = (options.slip, c.mu) {
            builder = builder.friction(mu);
        }
        soft.insert_finger(fc, builder.build(), &mut world.colliders)?;
        soft.set_initial_shear(fc, object_collider, c.delta_phi0)?;
        fingers.push((fb, fc));
    }
    Ok(SceneWorld {
        world,
        soft,
        object,
        object_collider,
        fingers,
        inertia,
    })
}
