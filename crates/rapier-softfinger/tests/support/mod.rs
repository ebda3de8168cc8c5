//! What the plugin's integration tests share: conversions between the
//! engine's `Real` and `f64`, and the box held between two fingers that many
//! of them start from.

// Each test file uses its own part of this module.
#![allow(dead_code)]

use rapier_softfinger::prelude::*;
use rapier_softfinger::rapier::prelude::*;

/// `Real` as `f64` (exact in both builds).
#[allow(clippy::useless_conversion)]
pub fn wide(x: Real) -> f64 {
    x.into()
}

/// `f64` as `Real` (rounds in the `f32` build).
#[allow(clippy::unnecessary_cast)]
pub fn real(x: f64) -> Real {
    x as Real
}

/// An engine vector from `f64` components.
pub fn v(x: f64, y: f64) -> Vector {
    Vector::new(real(x), real(y))
}

/// Unit roundoff of the engine's `Real`.
pub fn unit_roundoff() -> f64 {
    wide(Real::EPSILON) / 2.0
}

/// A box on a body with a finger on each side pressed into its faces,
/// pointing at it: the right finger (x > 0) comes first. The fingers are the
/// paper's fingertip (Appendix B) on balls; built by [`TwoFingerBoxBuilder`].
pub struct TwoFingerBox {
    pub world: PhysicsWorld,
    pub soft: SoftFingerPipeline,
    pub object: RigidBodyHandle,
    pub object_collider: ColliderHandle,
    pub fingers: [(RigidBodyHandle, ColliderHandle); 2],
}

/// Which finger a [`TwoFingerBoxBuilder::finger_options`] closure is given:
/// +1 for the right finger, −1 for the left.
pub type Side = f64;

/// The world of a [`TwoFingerBox`], one setting at a time.
#[must_use = "Builder functions return the updated builder"]
pub struct TwoFingerBoxBuilder {
    object: RigidBodyBuilder,
    half_extents: (Real, Real),
    density: Real,
    finger_body: RigidBodyBuilder,
    radius: Real,
    press: Real,
    finger_y: Real,
    dt: Real,
    gravity: Vector,
    solver_iterations: Option<usize>,
    finger_options: Box<dyn Fn(Side, SoftFingerBuilder) -> SoftFingerBuilder>,
}

impl TwoFingerBox {
    /// The paper's scene: a free dynamic box of half extents 30 × 40 mm and
    /// density 20 kg/m² between two kinematic fingers of r = 10 mm pressed
    /// 1 mm into its sides at y = 0, no gravity, dt = 1 ms.
    pub fn paper() -> TwoFingerBoxBuilder {
        TwoFingerBoxBuilder {
            object: RigidBodyBuilder::dynamic(),
            half_extents: (0.03, 0.04),
            density: 20.0,
            finger_body: RigidBodyBuilder::kinematic_position_based(),
            radius: 0.010,
            press: 0.001,
            finger_y: 0.0,
            dt: 1e-3,
            gravity: Vector::ZERO,
            solver_iterations: None,
            finger_options: Box::new(|_, finger| finger),
        }
    }

    /// One step of the world with its soft contacts.
    pub fn step(&mut self) {
        self.soft.step_world(&mut self.world, &(), &());
    }
}

impl TwoFingerBoxBuilder {
    /// The box's body (its pose, velocities, locked axes, sleeping).
    pub fn object(mut self, body: RigidBodyBuilder) -> Self {
        self.object = body;
        self
    }

    /// The box's half extents \[m\].
    pub fn half_extents(mut self, hx: Real, hy: Real) -> Self {
        self.half_extents = (hx, hy);
        self
    }

    /// The box's density \[kg/m²\].
    pub fn density(mut self, density: Real) -> Self {
        self.density = density;
        self
    }

    /// The body both fingers are on; each is placed at its side.
    pub fn finger_body(mut self, body: RigidBodyBuilder) -> Self {
        self.finger_body = body;
        self
    }

    /// The fingertips' ball radius \[m\].
    pub fn radius(mut self, radius: Real) -> Self {
        self.radius = radius;
        self
    }

    /// How far each finger is pressed into its face \[m\]: the fingers sit
    /// at x = ±(hx + radius − press).
    pub fn press(mut self, press: Real) -> Self {
        self.press = press;
        self
    }

    /// The height of both fingers' centres \[m\].
    pub fn finger_y(mut self, y: Real) -> Self {
        self.finger_y = y;
        self
    }

    /// The step \[s\].
    pub fn dt(mut self, dt: Real) -> Self {
        self.dt = dt;
        self
    }

    /// Gravity \[m/s²\].
    pub fn gravity(mut self, gravity: Vector) -> Self {
        self.gravity = gravity;
        self
    }

    /// The solver's iterations per step (Rapier's default when not set).
    pub fn solver_iterations(mut self, n: usize) -> Self {
        self.solver_iterations = Some(n);
        self
    }

    /// Options of each finger beyond its stiffness and pointing, given its
    /// [`Side`] and its builder already pointing at the box.
    pub fn finger_options(
        mut self,
        options: impl Fn(Side, SoftFingerBuilder) -> SoftFingerBuilder + 'static,
    ) -> Self {
        self.finger_options = Box::new(options);
        self
    }

    /// The world: the box's body and collider, the box registered as an
    /// object, then for each side the finger's body, collider and
    /// registration, in that order (the order fixes the arena handles).
    pub fn build(self) -> TwoFingerBox {
        let mut world = PhysicsWorld::new();
        world.gravity = self.gravity;
        world.integration_parameters.dt = self.dt;
        if let Some(n) = self.solver_iterations {
            world.integration_parameters.num_solver_iterations = n;
        }
        let object = world.bodies.insert(self.object);
        let (hx, hy) = self.half_extents;
        let object_collider = world.colliders.insert_with_parent(
            ColliderBuilder::cuboid(hx, hy).density(self.density),
            object,
            &mut world.bodies,
        );
        let mut soft = SoftFingerPipeline::new();
        soft.insert_object(object_collider, &mut world.colliders)
            .unwrap();
        let mut fingers = Vec::new();
        for side in [1.0, -1.0] {
            let x = side * (hx + self.radius - self.press);
            let b = world.bodies.insert(
                self.finger_body
                    .clone()
                    .translation(Vector::new(x, self.finger_y)),
            );
            let c = world.colliders.insert_with_parent(
                ColliderBuilder::ball(self.radius),
                b,
                &mut world.bodies,
            );
            // Contact direction −side x at ψ = π/2.
            let builder = SoftFingerBuilder::stiffness_of(Fingertip::PAPER)
                .local_rotation(std::f64::consts::FRAC_PI_2 * wide(side));
            let finger = (self.finger_options)(wide(side), builder).build();
            soft.insert_finger(c, finger, &mut world.colliders).unwrap();
            fingers.push((b, c));
        }
        TwoFingerBox {
            world,
            soft,
            object,
            object_collider,
            fingers: [fingers[0], fingers[1]],
        }
    }
}
