//! The game-world figure: one soft grasp in a 60 Hz world of other bodies,
//! against the same world with Rapier's rigid discs, frame by frame.

use super::timing::median;
use super::world::add_fingers;
use crate::units::real;
use rapier_softfinger::SoftFingerPipeline;
use rapier_softfinger::rapier::prelude::*;
use serde::Serialize;
use std::time::Instant;

/// The game's frame \[s\].
pub const GAME_DT: f64 = 1.0 / 60.0;

/// Frames in one timed run, from a freshly built world.
pub const GAME_FRAMES: usize = 120;

/// One game world, soft and rigid.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct GameFigures {
    /// Other bodies in the world (resting boxes, kept awake).
    pub others: usize,
    /// Wall time per frame with the soft grasp \[µs\].
    pub soft_us_per_frame: f64,
    /// Wall time per frame with Rapier's rigid discs \[µs\].
    pub rigid_us_per_frame: f64,
    /// soft / rigid, median of the per-run ratios.
    pub ratio: f64,
    /// Wall time per frame with the soft grasp whose box is kept awake (as
    /// while the grasp moves) \[µs\].
    pub soft_awake_us_per_frame: f64,
    /// The same with the rigid discs \[µs\].
    pub rigid_awake_us_per_frame: f64,
    /// soft / rigid with the held box kept awake.
    pub ratio_awake: f64,
}

/// A world at 60 Hz with Rapier's default solver settings: a ground, a
/// row of `others` boxes (50 mm, 0.1 kg) resting on it and kept awake, and
/// the paper's example-1 box (100 × 120 mm, 0.3 kg) held above them by two
/// fixed discs of r = 10 mm, 2 mm into its sides, 30 mm above its centre:
/// soft fingertips of the paper's stiffness with `soft`, rigid discs
/// without. With `held_awake` the held box never sleeps.
pub struct GameWorld {
    /// The world.
    pub world: PhysicsWorld,
    /// The plugin (empty for the rigid world).
    pub soft: SoftFingerPipeline,
    /// Whether the discs are soft.
    pub soft_on: bool,
    /// The held box.
    pub held: RigidBodyHandle,
}

impl GameWorld {
    /// Builds the world.
    #[must_use]
    pub fn new(others: usize, soft_on: bool, held_awake: bool) -> Self {
        let mut world = PhysicsWorld::new();
        world.integration_parameters.dt = real(GAME_DT);
        let width = 0.06 * others as f64 + 1.0;
        let ground = world
            .bodies
            .insert(RigidBodyBuilder::fixed().translation(Vector::new(0.0, -0.1)));
        world.colliders.insert_with_parent(
            ColliderBuilder::cuboid(real(0.5 * width), 0.1),
            ground,
            &mut world.bodies,
        );
        for i in 0..others {
            let x = -0.5 * width + 0.5 + 0.06 * i as f64;
            let b = world.bodies.insert(
                RigidBodyBuilder::dynamic()
                    .translation(Vector::new(real(x), 0.025))
                    .can_sleep(false),
            );
            world.colliders.insert_with_parent(
                ColliderBuilder::cuboid(0.025, 0.025).mass(0.1),
                b,
                &mut world.bodies,
            );
        }
        let mut soft = SoftFingerPipeline::new();
        let held = world.bodies.insert(
            RigidBodyBuilder::dynamic()
                .translation(Vector::new(0.0, 0.5))
                .can_sleep(!held_awake),
        );
        let co = world.colliders.insert_with_parent(
            ColliderBuilder::cuboid(0.05, 0.06).mass(0.3),
            held,
            &mut world.bodies,
        );
        if soft_on {
            soft.insert_object(co, &mut world.colliders)
                .expect("cuboid");
        }
        add_fingers(&mut world, soft_on.then_some(&mut soft), (0.0, 0.5));
        Self {
            world,
            soft,
            soft_on,
            held,
        }
    }

    /// One frame.
    pub fn step(&mut self) {
        if self.soft_on {
            self.soft.step_world(&mut self.world, &(), &());
        } else {
            self.world.step();
        }
    }
}

/// Soft and rigid frame times with `others` bodies, with the held box free
/// to sleep and kept awake: `runs` runs each of [`GAME_FRAMES`] frames from
/// a fresh world, soft and rigid in turns (building is not timed); medians.
#[must_use]
pub fn game_figures(others: usize, runs: usize) -> GameFigures {
    let time = |soft_on: bool, held_awake: bool| {
        let mut w = GameWorld::new(others, soft_on, held_awake);
        let t0 = Instant::now();
        for _ in 0..GAME_FRAMES {
            w.step();
        }
        t0.elapsed().as_secs_f64() * 1e6 / GAME_FRAMES as f64
    };
    let mut t: [Vec<f64>; 6] = Default::default();
    for _ in 0..runs.max(1) {
        for (k, awake) in [(0, false), (3, true)] {
            let (a, b) = (time(true, awake), time(false, awake));
            t[k].push(a);
            t[k + 1].push(b);
            t[k + 2].push(a / b);
        }
    }
    let [s, r, q, sa, ra, qa] = t.map(median);
    GameFigures {
        others,
        soft_us_per_frame: s,
        rigid_us_per_frame: r,
        ratio: q,
        soft_awake_us_per_frame: sa,
        rigid_awake_us_per_frame: ra,
        ratio_awake: qa,
    }
}
