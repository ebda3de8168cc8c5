//! Checks that random hostile worlds never break the plugin: random convex objects, 1-5 soft
//! fingers placed anywhere (inside the object, on its vertices, aimed at the fingertip base),
//! fixed, parentless, kinematic (moving away and back) and dynamic fingers, random velocities
//! and impulses, gravity, slip and damping on and off, steps from 1e-4 s to 1/60 s and beyond.
//! Every step, every body state and every report is finite, slip obeys its limit, and the
//! contact events account for every contact that appears or disappears.
//!
//! Case count and steps per case come from `SOFTFINGER_HOSTILE_CASES` (default 24) and
//! `SOFTFINGER_HOSTILE_STEPS` (default 400; a case whose steps are split many times over stops
//! at 16 times as many Rapier steps). A long run, e.g.
//! `SOFTFINGER_HOSTILE_CASES=2000 SOFTFINGER_HOSTILE_STEPS=5000 cargo test --release -p
//! rapier-softfinger --test hostile_worlds` (add `--features f64` for the f64 engine).

#[path = "../support/mod.rs"]
mod support;
mod world;

use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;
use rapier_softfinger::Outline;
use rapier_softfinger::prelude::*;
use rapier_softfinger::rapier::prelude::*;
use softgrasp_model::Vec2;
use std::collections::BTreeSet;
use std::f64::consts::{FRAC_PI_2, PI, TAU};
use support::{real, v, wide};

fn env_usize(name: &str, default: usize) -> usize {
    std::env::var(name)
        .ok()
        .and_then(|s| s.trim().parse().ok())
        .unwrap_or(default)
}

fn steps() -> usize {
    env_usize("SOFTFINGER_HOSTILE_STEPS", 400)
}

/// Inner half width of the walled box the world lives in \[m\]. The walls are rigid Rapier
/// colliders and the dynamic bodies have CCD, so an object or a dynamic finger shot off at
/// Rapier's 400 m/s speed cap comes back instead of leaving the test's reach.
const BOX: f64 = 0.2;

/// The object's outline, mm.
#[derive(Clone, Debug)]
enum ShapeCase {
    Cuboid {
        hx: f64,
        hy: f64,
    },
    /// The convex hull of these points (a cuboid of their bounding box if they are degenerate).
    Hull(Vec<(f64, f64)>),
}

#[derive(Clone, Copy, Debug)]
enum Lock {
    Free,
    Translation,
    Rotation,
    All,
}

#[derive(Clone, Debug)]
struct ObjectCase {
    shape: ShapeCase,
    /// Position \[m\], angle \[rad\], velocity \[m/s\], angular velocity \[rad/s\].
    at: (f64, f64, f64),
    v: (f64, f64),
    w: f64,
    /// kg/m².
    density: f64,
    lock: Lock,
}

/// Where a finger centre starts, relative to its object's outline.
#[derive(Clone, Copy, Debug)]
enum Place {
    /// Vertex k (mod n), offset by `dist` fingertip radii at polar angle `angle`; 0 is the vertex.
    Vertex { k: usize, angle: f64, dist: f64 },
    /// Edge k at fraction t, `gap` radii out along the normal (negative: inside).
    Edge { k: usize, t: f64, gap: f64 },
    /// From the vertices' mean towards vertex k by t ∈ [0, 1]: inside the object.
    Inside { k: usize, t: f64 },
    /// Anywhere in the box \[m\].
    Anywhere { x: f64, y: f64 },
}

/// The polar angle ψ the initial contact direction gets in the finger frame.
#[derive(Clone, Copy, Debug)]
enum Aim {
    /// ψ itself, in (0, π).
    Psi(f64),
    /// 0 + offset: at (or just past) the base of the half disc.
    Base0(f64),
    /// π + offset.
    BasePi(f64),
}

#[derive(Clone, Copy, Debug)]
enum Motion {
    Fixed,
    /// A ball collider without a body.
    Parentless,
    /// Out along `away` \[mm\] and back, once per `period` steps, turning by up to `spin` rad.
    Kinematic {
        away: (f64, f64),
        period: usize,
        spin: f64,
    },
    Dynamic {
        density: f64,
        v: (f64, f64),
    },
}

#[derive(Clone, Copy, Debug)]
struct FingerCase {
    object: usize,
    place: Place,
    aim: Aim,
    motion: Motion,
    /// Radius \[mm\], k_r, k_φ \[N/mm²\].
    tip: (f64, f64, f64),
    body_angle: f64,
    friction: Option<f64>,
    damping: f64,
    initial_shear: f64,
    /// Disabled from step a for b steps.
    blink: Option<(usize, usize)>,
}

/// A velocity kick (as an impulse) on one of the dynamic bodies.
#[derive(Clone, Copy, Debug)]
struct Kick {
    step: usize,
    body: usize,
    dv: (f64, f64),
    dw: f64,
}

#[derive(Clone, Debug)]
struct Case {
    objects: Vec<ObjectCase>,
    fingers: Vec<FingerCase>,
    gravity: bool,
    dt: f64,
    substeps: usize,
    timing: ContactTiming,
    collision_groups: bool,
    can_sleep: bool,
    kicks: Vec<Kick>,
}

fn shape() -> impl Strategy<Value = ShapeCase> {
    prop_oneof![
        (5.0..80.0f64, 5.0..80.0f64).prop_map(|(hx, hy)| ShapeCase::Cuboid { hx, hy }),
        prop::collection::vec((-60.0..60.0f64, -60.0..60.0f64), 3..12).prop_map(ShapeCase::Hull),
    ]
}

fn object() -> impl Strategy<Value = ObjectCase> {
    (
        shape(),
        (-0.08..0.08f64, -0.08..0.08f64, -PI..PI),
        (-1.0..1.0f64, -1.0..1.0f64),
        -20.0..20.0f64,
        1.0..100.0f64,
        prop_oneof![
            4 => Just(Lock::Free),
            2 => Just(Lock::Translation),
            1 => Just(Lock::Rotation),
            1 => Just(Lock::All),
        ],
    )
        .prop_map(|(shape, at, v, w, density, lock)| ObjectCase {
            shape,
            at,
            v,
            w,
            density,
            lock,
        })
}

fn place() -> impl Strategy<Value = Place> {
    prop_oneof![
        (0..12usize, -PI..PI, prop_oneof![Just(0.0), 0.0..1.3f64])
            .prop_map(|(k, angle, dist)| Place::Vertex { k, angle, dist }),
        (0..12usize, 0.0..1.0f64, -1.5..1.2f64).prop_map(|(k, t, gap)| Place::Edge { k, t, gap }),
        (0..12usize, prop_oneof![Just(0.0), 0.0..1.0f64]).prop_map(|(k, t)| Place::Inside { k, t }),
        (-BOX..BOX, -BOX..BOX).prop_map(|(x, y)| Place::Anywhere { x, y }),
    ]
}

fn aim() -> impl Strategy<Value = Aim> {
    let offset = prop_oneof![Just(0.0), Just(1e-4), Just(-1e-4), -0.1..0.1f64];
    prop_oneof![
        2 => (0.01..PI - 0.01).prop_map(Aim::Psi),
        1 => offset.clone().prop_map(Aim::Base0),
        1 => offset.prop_map(Aim::BasePi),
    ]
}

fn motion() -> impl Strategy<Value = Motion> {
    prop_oneof![
        2 => Just(Motion::Fixed),
        1 => Just(Motion::Parentless),
        3 => ((-40.0..40.0f64, -40.0..40.0f64), 20..400usize, -2.0..2.0f64)
            .prop_map(|(away, period, spin)| Motion::Kinematic { away, period, spin }),
        3 => (100.0..5000.0f64, (-1.0..1.0f64, -1.0..1.0f64))
            .prop_map(|(density, v)| Motion::Dynamic { density, v }),
    ]
}

fn finger() -> impl Strategy<Value = FingerCase> {
    (
        0..2usize,
        place(),
        aim(),
        motion(),
        prop_oneof![
            Just((10.0, 0.377, 0.166)),
            (4.0..20.0f64, 0.05..2.0f64, 0.02..1.0f64),
        ],
        -PI..PI,
        prop::option::of(prop_oneof![Just(0.0), 0.0..2.0f64]),
        prop_oneof![Just(0.0), 0.0..5e-3f64],
        prop_oneof![Just(0.0), -1.5..1.5f64],
        prop::option::of((0..2000usize, 1..100usize)),
    )
        .prop_map(
            |(object, place, aim, motion, tip, body_angle, friction, damping, shear, blink)| {
                FingerCase {
                    object,
                    place,
                    aim,
                    motion,
                    tip,
                    body_angle,
                    friction,
                    damping,
                    initial_shear: shear,
                    blink,
                }
            },
        )
}

fn case() -> impl Strategy<Value = Case> {
    let kick = (
        0..2000usize,
        0..8usize,
        (-2.0..2.0f64, -2.0..2.0f64),
        -30.0..30.0f64,
    )
        .prop_map(|(step, body, dv, dw)| Kick { step, body, dv, dw });
    (
        prop::collection::vec(object(), 1..=2),
        prop::collection::vec(finger(), 1..=5),
        any::<bool>(),
        prop_oneof![
            Just(1.0 / 60.0),
            Just(1.0 / 120.0),
            Just(1e-3),
            Just(1e-4),
            1e-4..0.02f64,
        ],
        1..=4usize,
        prop_oneof![
            Just(ContactTiming::Symplectic),
            Just(ContactTiming::StepStart)
        ],
        prop::bool::weighted(0.25),
        any::<bool>(),
        prop::collection::vec(kick, 0..5),
    )
        .prop_map(
            |(objects, fingers, gravity, dt, substeps, timing, groups, can_sleep, kicks)| Case {
                objects,
                fingers,
                gravity,
                dt,
                substeps,
                timing,
                collision_groups: groups,
                can_sleep,
                kicks,
            },
        )
}
use world::*;

/// The random tests' proptest settings for `cases` worlds.
fn random_config(cases: usize) -> ProptestConfig {
    ProptestConfig {
        cases: cases as u32,
        // A shrink step reruns a whole world: keep shrinking to minutes, not hours.
        max_shrink_iters: 256,
        // Failing cases are kept here and tried first on the next run.
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct(
            "tests/hostile_worlds.proptest-regressions",
        ))),
        ..ProptestConfig::default()
    }
}

#[test]
fn random_worlds_stay_finite_and_account_for_every_contact() {
    let cases = env_usize("SOFTFINGER_HOSTILE_CASES", 24);
    let steps = steps();
    let config = random_config(cases);
    let total = std::cell::Cell::new(Coverage::default());
    let mut runner = proptest::test_runner::TestRunner::new(config);
    let result = runner.run(&case(), |c| {
        let mut t = total.get();
        t.add(run_case(&c, steps, 16));
        total.set(t);
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    let t = total.get();
    eprintln!("{cases} hostile worlds of {steps} steps: {t:?}");
    // With a couple of dozen cases every condition comes up many times over (the shares in the
    // strategies are a half to a third each); fewer cases are a quick look, not checked.
    if cases >= 16 {
        assert!(
            t.contacts > 0
                && t.slipping > 0
                && t.at_base > 0
                && t.deep > 0
                && t.started > 0
                && t.ended > 0
                && t.split_steps > 0,
            "{t:?}"
        );
        // Since the shear law is held 5° inside the fingertip's base (`BASE_MARGIN`), no
        // object has left the box in 4.3 M object-steps of long runs; with the old 1e-3 rad
        // margin 0.05-0.14 % of object-steps were outside. One in 10 000 tells the two apart.
        assert!(t.outside * 10_000 <= t.object_steps, "{t:?}");
    }
}

/// The random worlds at a game's 60 Hz, where most steps are stiff and the
/// soft load is implicit: every step finite, objects inside the walls as at
/// any dt, and the energy bounded. The energy of the cases where nothing but
/// kicks puts any in (no kinematic or blinking finger; half the cases are
/// made so) is followed and held to [`world::EnergyBound`]: never above its
/// start, the contacts' elastic energy at the start, the preset shear of
/// contacts that start later, the kicks and Rapier's own gains, by more than
/// a tenth of a joule.
///
/// In runs of 2000 cases (seeds 1 to 9, about 1100 followed each), 0 to 2
/// followed cases leave that bound (where the law is not conservative, see
/// [`world::EnergyBound`]), 6 in all, and 1 to 6 keep growing into the
/// second half of the run, by less. A stiff step that does
/// not hold spins to Rapier's cap and its kinetic energy to the soft load's
/// budget lets 17 to 23 leave it, by up to 60 kJ (a fingertip disc spun
/// past the cap, contacts out of deep penetration or past their base); one
/// in 100, and one for a short run, tells the two apart. The split step (the
/// undamped law at dt/k) on the same worlds (three seeds): 58 to 63 of 1100
/// leave the bound, 27 to 38 keep growing, and up to 397 object-steps are
/// outside.
#[test]
fn random_worlds_at_sixty_hertz_stay_finite_and_inside() {
    let cases = env_usize("SOFTFINGER_HOSTILE_CASES", 24);
    let steps = steps();
    let config = random_config(cases);
    let total = std::cell::Cell::new(Coverage::default());
    let mut runner = proptest::test_runner::TestRunner::new(config);
    let sixty = (case(), any::<bool>()).prop_map(|(c, quiet)| {
        let mut c = Case {
            dt: 1.0 / 60.0,
            ..c
        };
        if quiet {
            for f in &mut c.fingers {
                f.blink = None;
                if matches!(f.motion, Motion::Kinematic { .. }) {
                    f.motion = Motion::Fixed;
                }
            }
        }
        c
    });
    let result = runner.run(&sixty, |c| {
        let seen = run_case(&c, steps, 16);
        let mut t = total.get();
        t.add(seen);
        total.set(t);
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    let t = total.get();
    eprintln!("{cases} hostile worlds of {steps} steps at 60 Hz: {t:?}");
    if cases >= 16 {
        assert!(
            t.contacts > 0 && t.split_steps > 0 && t.energy_cases > 0,
            "{t:?}"
        );
        // As at any dt (see the random worlds above): one object-step in
        // 10 000 outside tells a launched object from the walls' soft give.
        assert!(t.outside * 10_000 <= t.object_steps, "{t:?}");
        assert!(t.energy_exceeded <= 1 + t.energy_cases / 100, "{t:?}");
    }
}

/// A fixed mix the random cases may miss, at 60 Hz: five fingers on one spinning hull, one
/// inside it, one on a vertex, two aimed at their bases, one dynamic; slip and damping on.
#[test]
fn a_crowded_grasp_at_sixty_hertz_stays_finite() {
    let finger = |place, aim, motion, friction| FingerCase {
        object: 0,
        place,
        aim,
        motion,
        tip: (10.0, 0.377, 0.166),
        body_angle: 0.3,
        friction,
        damping: 1e-3,
        initial_shear: 0.2,
        blink: None,
    };
    let case = Case {
        objects: vec![ObjectCase {
            shape: ShapeCase::Hull(vec![
                (40.0, -30.0),
                (50.0, 20.0),
                (0.0, 45.0),
                (-45.0, 10.0),
                (-30.0, -40.0),
            ]),
            at: (0.0, 0.0, 0.2),
            v: (0.0, 0.0),
            w: 5.0,
            density: 30.0,
            // Spinning in place, so that the fingers keep meeting it.
            lock: Lock::Translation,
        }],
        fingers: vec![
            finger(
                Place::Inside { k: 0, t: 0.3 },
                Aim::Psi(1.0),
                Motion::Fixed,
                Some(0.5),
            ),
            finger(
                Place::Vertex {
                    k: 1,
                    angle: 0.0,
                    dist: 0.0,
                },
                Aim::Psi(2.0),
                Motion::Kinematic {
                    away: (30.0, 10.0),
                    period: 90,
                    spin: 1.0,
                },
                None,
            ),
            finger(
                Place::Edge {
                    k: 2,
                    t: 0.5,
                    gap: 0.8,
                },
                Aim::Base0(0.0),
                Motion::Fixed,
                Some(0.3),
            ),
            finger(
                Place::Edge {
                    k: 3,
                    t: 0.4,
                    gap: 0.85,
                },
                Aim::BasePi(0.0),
                Motion::Parentless,
                Some(1.0),
            ),
            finger(
                Place::Edge {
                    k: 4,
                    t: 0.6,
                    gap: 0.9,
                },
                Aim::Psi(FRAC_PI_2),
                Motion::Dynamic {
                    density: 1000.0,
                    v: (0.0, 0.5),
                },
                Some(0.8),
            ),
        ],
        gravity: true,
        dt: 1.0 / 60.0,
        substeps: 4,
        timing: ContactTiming::Symplectic,
        collision_groups: false,
        can_sleep: true,
        kicks: vec![Kick {
            step: 100,
            body: 0,
            dv: (1.0, 1.5),
            dw: -20.0,
        }],
    };
    let seen = run_case(&case, 100, 64);
    assert!(seen.contacts > 200 && seen.ended > 0, "{seen:?}");
}

/// Found by the random worlds: a finger centre exactly on a polygon vertex, outside the polygon
/// only by the rounding of an edge distance, had a contact direction of 0/0.
#[test]
fn a_finger_centred_exactly_on_a_vertex_gets_a_finite_push() {
    let hull = vec![
        (0.0, 0.0),
        (-51.19881567573744, -29.48508548245449),
        (-1.0309824423933065, -51.324457885440204),
    ];
    for k in 0..3 {
        let vertex = |k| Place::Vertex {
            k,
            angle: 0.0,
            dist: 0.0,
        };
        let case = Case {
            objects: vec![ObjectCase {
                shape: ShapeCase::Hull(hull.clone()),
                at: (0.0, 0.0, 0.0),
                v: (0.0, 0.0),
                w: 0.0,
                density: 1.0,
                lock: Lock::All,
            }],
            fingers: vec![FingerCase {
                object: 0,
                place: vertex(k),
                aim: Aim::Psi(1.0),
                motion: Motion::Fixed,
                tip: (10.0, 0.377, 0.166),
                body_angle: 0.0,
                friction: None,
                damping: 0.0,
                initial_shear: 0.0,
                blink: None,
            }],
            gravity: false,
            dt: 1e-3,
            substeps: 1,
            timing: ContactTiming::StepStart,
            collision_groups: false,
            can_sleep: false,
            kicks: vec![],
        };
        let mut run = build(&case);
        run.soft.step_world(&mut run.world, &(), &());
        let c = run.soft.reports()[0];
        // On the vertex to the rounding of the mm coordinates.
        assert!(c.flags.deep_penetration && c.r_a.abs() < 1e-9, "{c:?}");
        check_step(&run, &mut BTreeSet::new(), 0, case.dt);
    }
}

/// Found by the random worlds: a step split from its start (the contacts already known to be
/// too stiff for dt) reported the last step's events again, and a contact that began in an
/// early part of a split step was not flagged `started`.
#[test]
fn split_steps_report_their_own_events_once_and_flag_new_contacts() {
    // The paper's box between two fixed fingers 2 mm into its sides, at 60 Hz.
    let mut world = PhysicsWorld::new();
    let object = world.bodies.insert(RigidBodyBuilder::dynamic());
    let co = world.colliders.insert_with_parent(
        ColliderBuilder::cuboid(0.05, 0.06).mass(0.3),
        object,
        &mut world.bodies,
    );
    let mut soft = SoftFingerPipeline::new();
    soft.insert_object(co, &mut world.colliders).unwrap();
    for (x, towards) in [(0.058, PI), (-0.058, 0.0)] {
        let b = world
            .bodies
            .insert(RigidBodyBuilder::fixed().translation(v(x, 0.03)));
        let d =
            world
                .colliders
                .insert_with_parent(ColliderBuilder::ball(0.010), b, &mut world.bodies);
        let finger = SoftFingerBuilder::stiffness_of(Fingertip::PAPER)
            .pointing(towards)
            .build();
        soft.insert_finger(d, finger, &mut world.colliders).unwrap();
    }
    soft.step_world(&mut world, &(), &());
    assert!(soft.substeps_for(1.0 / 60.0) > 1, "the step was split");
    assert_eq!(soft.events().len(), 2);
    assert!(soft.reports().iter().all(|c| c.flags.started));
    for step in 1..20 {
        soft.step_world(&mut world, &(), &());
        assert!(soft.events().is_empty(), "step {step}: {:?}", soft.events());
        assert!(soft.reports().iter().all(|c| !c.flags.started));
    }
}
