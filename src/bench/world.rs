//! The worlds of n grasps that the soft and rigid step times are measured
//! on: the same bodies, colliders and dt in each.

use crate::units::real;
use rapier_softfinger::PairFilter;
use rapier_softfinger::rapier::prelude::*;
use rapier_softfinger::{Fingertip, SoftFingerBuilder, SoftFingerPipeline};

/// A world of `n` grasps; with `soft`, the discs are soft fingers.
pub struct GraspWorld {
    /// The world.
    pub world: PhysicsWorld,
    /// The plugin (empty for the rigid world).
    pub soft: SoftFingerPipeline,
    /// Whether the plugin steps the world.
    pub soft_on: bool,
}

/// Which world [`GraspWorld::with_filter`] builds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WorldKind {
    /// Rapier's rigid contact between the discs and the boxes.
    Rigid,
    /// Soft fingers, rigid contact turned off by the plugin's hook.
    SoftHooks,
    /// Soft fingers, rigid contact turned off by collision groups.
    SoftGroups,
}

impl GraspWorld {
    /// Builds the world.
    #[must_use]
    pub fn new(n: usize, soft_on: bool, dt: f64) -> Self {
        Self::with_filter(
            n,
            if soft_on {
                WorldKind::SoftGroups
            } else {
                WorldKind::Rigid
            },
            dt,
        )
    }

    /// Builds the world of the given kind.
    #[must_use]
    pub fn with_filter(n: usize, kind: WorldKind, dt: f64) -> Self {
        let soft_on = kind != WorldKind::Rigid;
        let mut world = PhysicsWorld::new();
        world.integration_parameters.dt = real(dt);
        let mut soft = SoftFingerPipeline::new();
        if kind == WorldKind::SoftGroups {
            soft = soft.with_pair_filter(PairFilter::CollisionGroups(Group::GROUP_32));
        }
        let side = (n as f64).sqrt().ceil() as usize;
        for i in 0..n {
            let (cx, cy) = ((i % side) as Real * 0.5, (i / side) as Real * 0.5);
            let body = world.bodies.insert(
                RigidBodyBuilder::dynamic()
                    .translation(Vector::new(cx, cy))
                    .can_sleep(false),
            );
            let co = world.colliders.insert_with_parent(
                ColliderBuilder::cuboid(0.05, 0.06).mass(0.3),
                body,
                &mut world.bodies,
            );
            if soft_on {
                soft.insert_object(co, &mut world.colliders)
                    .expect("cuboid");
            }
            add_fingers(&mut world, soft_on.then_some(&mut soft), (cx, cy));
        }
        Self {
            world,
            soft,
            soft_on,
        }
    }

    /// One step.
    pub fn step(&mut self) {
        if self.soft_on {
            self.soft.step_world(&mut self.world, &(), &());
        } else {
            self.world.step();
        }
    }
}

/// The two fixed discs of r = 10 mm of a grasp of the box centred at
/// `centre` \[m\]: 2 mm into its sides, 30 mm above its centre, pointing at
/// it; registered as the paper's soft fingertips with `soft`.
pub(super) fn add_fingers(
    world: &mut PhysicsWorld,
    mut soft: Option<&mut SoftFingerPipeline>,
    (cx, cy): (Real, Real),
) {
    for (dx, towards) in [(0.058, std::f64::consts::PI), (-0.058, 0.0)] {
        let fb = world
            .bodies
            .insert(RigidBodyBuilder::fixed().translation(Vector::new(cx + dx, cy + 0.03)));
        let fc =
            world
                .colliders
                .insert_with_parent(ColliderBuilder::ball(0.010), fb, &mut world.bodies);
        if let Some(soft) = soft.as_deref_mut() {
            let finger = SoftFingerBuilder::stiffness_of(Fingertip::PAPER)
                .pointing(towards)
                .build();
            soft.insert_finger(fc, finger, &mut world.colliders)
                .expect("ball");
        }
    }
}
