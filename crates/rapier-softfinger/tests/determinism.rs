//! Checks that a lively grasp (slipping fixed finger, moving kinematic finger, dynamic finger,
//! rigid walls and a rigid ball, gravity) runs bit for bit the same: twice in one process, at
//! 1/60 s with split steps, across a snapshot and restore (with `serde-serialize`), and inside
//! Rayon pools of 1 and 2 threads (with `parallel`, where Rapier's pipeline uses them; the
//! plugin itself runs on the calling thread).

mod support;

use rapier_softfinger::prelude::*;
use rapier_softfinger::rapier::prelude::*;
use std::f64::consts::PI;
use support::{real, v, wide};

struct Lively {
    world: PhysicsWorld,
    soft: SoftFingerPipeline,
    object: ColliderHandle,
    /// The dynamic finger.
    top: ColliderHandle,
    /// The kinematic finger's body and its start position.
    kinematic: (RigidBodyHandle, Vector),
    steps: usize,
}

/// A pentagon (0.25 kg) under gravity in a walled box, held from the left by a fixed finger
/// that slips (μ = 0.1), squeezed from the right by a kinematic finger that moves in and out
/// and up and down, pressed from above by a dynamic finger (μ = 0.6, radial damping); a rigid
/// ball bounces on the floor beside them. Rapier's default 4 substeps.
/// [`lively`] with the given way of a stiff step.
fn lively_with(dt: f64, stiff: StiffSteps) -> Lively {
    let mut g = lively(dt);
    g.soft = g.soft.with_stiff_steps(stiff);
    g
}

fn lively(dt: f64) -> Lively {
    let mut world = PhysicsWorld::new();
    world.integration_parameters.dt = real(dt);
    for (x, y, hx, hy) in [
        (0.0, -0.15, 0.4, 0.05),
        (-0.35, 0.1, 0.05, 0.3),
        (0.35, 0.1, 0.05, 0.3),
    ] {
        world.insert(
            RigidBodyBuilder::fixed().translation(v(x, y)),
            ColliderBuilder::cuboid(real(hx), real(hy)),
        );
    }
    let ball = world.bodies.insert(
        RigidBodyBuilder::dynamic()
            .translation(v(0.2, 0.1))
            .linvel(v(-0.5, 0.0)),
    );
    world.colliders.insert_with_parent(
        ColliderBuilder::ball(0.02).restitution(0.8).density(500.0),
        ball,
        &mut world.bodies,
    );
    let points: Vec<Vector> = [
        (0.05, -0.04),
        (0.055, 0.03),
        (0.0, 0.06),
        (-0.05, 0.03),
        (-0.045, -0.045),
    ]
    .iter()
    .map(|p| v(p.0, p.1))
    .collect();
    let body = world.bodies.insert(
        RigidBodyBuilder::dynamic()
            .rotation(0.05)
            .angvel(1.0)
            .can_sleep(false),
    );
    let object = world.colliders.insert_with_parent(
        ColliderBuilder::convex_hull(&points)
            .expect("a pentagon")
            .mass(0.25),
        body,
        &mut world.bodies,
    );
    world.bodies[body].recompute_mass_properties_from_colliders(&world.colliders);
    let mut soft = SoftFingerPipeline::new();
    soft.insert_object(object, &mut world.colliders).unwrap();
    let ball_finger = ColliderBuilder::ball(0.010).density(800.0);
    // Left: fixed, pressing 1.5 mm into the left face, slipping.
    let left = world
        .bodies
        .insert(RigidBodyBuilder::fixed().translation(v(-0.0475 - 0.0085, 0.0)));
    let left_co = world
        .colliders
        .insert_with_parent(ball_finger.clone(), left, &mut world.bodies);
    let tip = SoftFingerBuilder::stiffness_of(Fingertip::PAPER);
    soft.insert_finger(
        left_co,
        tip.pointing(0.0).friction(0.1).initial_shear(0.2).build(),
        &mut world.colliders,
    )
    .unwrap();
    // Right: kinematic, moved by `drive`.
    let start = v(0.0525 + 0.0085, 0.0);
    let right = world
        .bodies
        .insert(RigidBodyBuilder::kinematic_position_based().translation(start));
    let right_co =
        world
            .colliders
            .insert_with_parent(ball_finger.clone(), right, &mut world.bodies);
    soft.insert_finger(
        right_co,
        tip.pointing(PI).initial_shear(-0.1).build(),
        &mut world.colliders,
    )
    .unwrap();
    // Top: dynamic, dropped on the object.
    let top = world.bodies.insert(
        RigidBodyBuilder::dynamic()
            .translation(v(0.005, 0.075))
            .can_sleep(false),
    );
    let top_co = world
        .colliders
        .insert_with_parent(ball_finger, top, &mut world.bodies);
    world.bodies[top].recompute_mass_properties_from_colliders(&world.colliders);
    soft.insert_finger(
        top_co,
        tip.pointing(-PI / 2.0)
            .friction(0.6)
            .radial_damping(1e-3)
            .build(),
        &mut world.colliders,
    )
    .unwrap();
    Lively {
        world,
        soft,
        object,
        top: top_co,
        kinematic: (right, start),
        steps: 0,
    }
}

impl Lively {
    /// One step: the kinematic finger goes in and out by 3 mm (period 0.4 s) and up and down by
    /// 8 mm (period 0.7 s).
    fn step(&mut self) {
        self.steps += 1;
        let t = self.steps as f64 * wide(self.world.integration_parameters.dt);
        let (b, start) = self.kinematic;
        let target = start
            + v(
                -0.003 * (1.0 - (2.0 * PI * t / 0.4).cos()),
                0.008 * (2.0 * PI * t / 0.7).sin(),
            );
        self.world.bodies[b].set_next_kinematic_translation(target);
        self.soft.step_world(&mut self.world, &(), &());
    }

    /// Every body's pose and velocity and every report and event of the last step, as bits.
    fn bits(&self) -> Vec<u64> {
        let mut out = Vec::new();
        for (h, b) in self.world.bodies.iter() {
            let p = b.position();
            out.push(u64::from(h.into_raw_parts().0));
            out.extend(
                [
                    p.translation.x,
                    p.translation.y,
                    p.rotation.re,
                    p.rotation.im,
                    b.linvel().x,
                    b.linvel().y,
                    b.angvel(),
                ]
                .map(|x| wide(x).to_bits()),
            );
            out.push(b.is_sleeping() as u64);
        }
        for c in self.soft.reports() {
            out.push(u64::from(c.finger.into_raw_parts().0));
            out.extend(
                [c.delta_r, c.delta_phi, c.phi, c.psi, c.r_a, c.f_r, c.f_phi].map(f64::to_bits),
            );
            out.extend(
                [c.force.x, c.force.y, c.point.x, c.point.y, c.torque].map(|x| wide(x).to_bits()),
            );
            let f = c.flags;
            out.push(match c.feature {
                Feature::Edge(k) => k as u64,
                Feature::Vertex(k) => 1000 + k as u64,
            });
            out.push(
                f.started as u64
                    | (f.at_base as u64) << 1
                    | (f.deep_penetration as u64) << 2
                    | (f.slipping as u64) << 3,
            );
        }
        for e in self.soft.events() {
            out.push(match e {
                ContactEvent::Started { finger, .. } => u64::from(finger.into_raw_parts().0),
                ContactEvent::Ended { finger, .. } => 1000 + u64::from(finger.into_raw_parts().0),
            });
        }
        out
    }
}

/// What the run went through: contact-steps (all, and of the dynamic finger), slipping
/// reports, events, split steps.
#[derive(Debug, Default)]
struct Seen {
    contacts: usize,
    dynamic_finger: usize,
    slipping: usize,
    events: usize,
    /// Steps too stiff for the explicit force (ω dt above the bound).
    stiff: usize,
}

impl Seen {
    fn add(&mut self, g: &Lively) {
        self.contacts += g.soft.reports().len();
        self.dynamic_finger += g
            .soft
            .reports()
            .iter()
            .filter(|c| c.finger == g.top)
            .count();
        self.slipping += g.soft.reports().iter().filter(|c| c.flags.slipping).count();
        self.events += g.soft.events().len();
        self.stiff += (g.soft.substeps_for(wide(g.world.integration_parameters.dt)) > 1) as usize;
        assert!(g.soft.reports().iter().all(|c| c.object == g.object));
    }
}

/// Runs two copies in lockstep for `steps` and compares them bit for bit after every step.
fn lockstep(mut a: Lively, mut b: Lively, steps: usize, step: impl Fn(&mut Lively, usize)) -> Seen {
    let mut seen = Seen::default();
    assert_eq!(a.bits(), b.bits(), "initial state");
    for k in 0..steps {
        step(&mut a, 0);
        step(&mut b, 1);
        let (x, y) = (a.bits(), b.bits());
        if x != y {
            let i = x.iter().zip(&y).position(|(p, q)| p != q);
            panic!("step {k}: the runs differ (at word {i:?} of {})", x.len());
        }
        seen.add(&a);
    }
    eprintln!("{steps} steps in lockstep: {seen:?}");
    seen
}

#[test]
fn the_same_scene_runs_bit_for_bit_the_same_twice() {
    let seen = lockstep(lively(1e-3), lively(1e-3), 2000, |g, _| g.step());
    // The run is lively: all three fingers touch for much of it, the left one slips, contacts
    // begin and end.
    assert!(
        seen.contacts > 3000
            && seen.dynamic_finger > 100
            && seen.slipping > 100
            && seen.events >= 4,
        "{seen:?}"
    );
}

#[test]
fn stiff_steps_at_sixty_hertz_run_bit_for_bit_the_same_twice() {
    // Both ways of a stiff step: the implicit load (the default) and the split.
    for stiff in [StiffSteps::Implicit, StiffSteps::Split] {
        let seen = lockstep(
            lively_with(1.0 / 60.0, stiff),
            lively_with(1.0 / 60.0, stiff),
            240,
            |g, _| g.step(),
        );
        assert!(
            seen.stiff > 200 && seen.dynamic_finger > 0 && seen.slipping > 10,
            "{stiff:?}: {seen:?}"
        );
    }
}

/// A snapshot (serde_json) of the world and the plugin in the middle of a stiff, slipping run
/// at 1/60 s (implicit and split), restored into fresh values, continues bit for bit like the uninterrupted run.
#[cfg(feature = "serde-serialize")]
#[test]
fn a_restored_snapshot_of_a_stiff_slipping_run_continues_bit_for_bit() {
    for stiff in [StiffSteps::Implicit, StiffSteps::Split] {
        restored_snapshot_continues(stiff);
    }
}

#[cfg(feature = "serde-serialize")]
fn restored_snapshot_continues(stiff: StiffSteps) {
    let mut straight = lively_with(1.0 / 60.0, stiff);
    for _ in 0..60 {
        straight.step();
    }
    assert!(straight.soft.substeps_for(1.0 / 60.0) > 1, "stiff");
    assert!(straight.soft.reports().len() >= 2);
    let world_json = serde_json::to_string(&straight.world).unwrap();
    let soft_json = serde_json::to_string(&straight.soft).unwrap();
    let restored = Lively {
        world: serde_json::from_str(&world_json).unwrap(),
        soft: serde_json::from_str(&soft_json).unwrap(),
        object: straight.object,
        top: straight.top,
        kinematic: straight.kinematic,
        steps: straight.steps,
    };
    let seen = lockstep(straight, restored, 180, |g, _| g.step());
    assert!(seen.stiff > 150 && seen.slipping > 10, "{seen:?}");
}

/// Rapier's `parallel` pipeline runs on the Rayon pool the calling thread is in (or on one set
/// with `configure_thread_pool`): the same scene in pools of 1 and 2 threads, and in a pool
/// Rapier owns, gives the same bits.
#[cfg(feature = "parallel")]
#[test]
fn rayon_pools_of_one_and_two_threads_give_the_same_bits() {
    use rapier_softfinger::rapier::rayon::ThreadPoolBuilder;
    let pools = [1, 2].map(|n| ThreadPoolBuilder::new().num_threads(n).build().unwrap());
    let seen = lockstep(lively(1e-3), lively(1e-3), 2000, |g, i| {
        pools[i].install(|| g.step())
    });
    assert!(seen.contacts > 3000 && seen.slipping > 100, "{seen:?}");
    // Split steps too, and a pool configured on the world.
    let mut owned = lively(1.0 / 60.0);
    owned.world.configure_thread_pool(2).unwrap();
    let seen = lockstep(lively(1.0 / 60.0), owned, 240, |g, i| {
        if i == 0 {
            pools[0].install(|| g.step())
        } else {
            g.step()
        }
    });
    assert!(seen.stiff > 200, "{seen:?}");
}
