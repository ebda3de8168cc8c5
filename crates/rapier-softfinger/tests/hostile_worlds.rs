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

use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;
use rapier_softfinger::geometry::Outline;
use rapier_softfinger::prelude::*;
use rapier_softfinger::rapier::prelude::*;
use softgrasp_model::Vec2;
use std::collections::BTreeSet;
use std::f64::consts::{FRAC_PI_2, PI, TAU};

#[allow(clippy::useless_conversion)]
fn wide(x: Real) -> f64 {
    x.into()
}

#[allow(clippy::unnecessary_cast)]
fn real(x: f64) -> Real {
    x as Real
}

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

/// A kinematic finger's body and start pose.
type Kinematic = Option<(RigidBodyHandle, Pose)>;

struct Run {
    world: PhysicsWorld,
    soft: SoftFingerPipeline,
    objects: Vec<RigidBodyHandle>,
    /// Per finger: its collider, its kinematic body with the start pose, and its case.
    fingers: Vec<(ColliderHandle, Kinematic, FingerCase)>,
    /// Bodies that can take a kick.
    dynamic: Vec<RigidBodyHandle>,
}

fn v(x: f64, y: f64) -> Vector {
    Vector::new(real(x), real(y))
}

/// The outline the plugin sees, mm, in the collider's frame.
fn outline_of(co: &Collider) -> Vec<Vec2> {
    let shape = co.shape();
    if let Some(c) = shape.as_cuboid() {
        let (hx, hy) = (wide(c.half_extents.x) * 1e3, wide(c.half_extents.y) * 1e3);
        vec![
            Vec2::new(hx, -hy),
            Vec2::new(hx, hy),
            Vec2::new(-hx, hy),
            Vec2::new(-hx, -hy),
        ]
    } else {
        let p = shape.as_convex_polygon().expect("a convex polygon");
        p.points()
            .iter()
            .map(|q| Vec2::new(wide(q.x) * 1e3, wide(q.y) * 1e3))
            .collect()
    }
}

fn build(case: &Case) -> Run {
    let mut world = PhysicsWorld::new();
    world.gravity = if case.gravity {
        v(0.0, -9.81)
    } else {
        Vector::ZERO
    };
    world.integration_parameters.dt = real(case.dt);
    world.integration_parameters.num_solver_iterations = case.substeps;
    // The walls: 5 cm thick, rigid.
    for (x, y, hx, hy) in [
        (BOX + 0.05, 0.0, 0.05, BOX + 0.1),
        (-BOX - 0.05, 0.0, 0.05, BOX + 0.1),
        (0.0, BOX + 0.05, BOX + 0.1, 0.05),
        (0.0, -BOX - 0.05, BOX + 0.1, 0.05),
    ] {
        world.insert(
            RigidBodyBuilder::fixed().translation(v(x, y)),
            ColliderBuilder::cuboid(real(hx), real(hy)),
        );
    }
    let mut soft = SoftFingerPipeline::new().with_timing(case.timing);
    if case.collision_groups {
        soft = soft.with_pair_filter(PairFilter::CollisionGroups(Group::GROUP_32));
    }
    let mut objects = Vec::new();
    let mut outlines = Vec::new();
    let mut dynamic = Vec::new();
    for o in &case.objects {
        let locked = match o.lock {
            Lock::Free => LockedAxes::empty(),
            Lock::Translation => LockedAxes::TRANSLATION_LOCKED,
            Lock::Rotation => LockedAxes::ROTATION_LOCKED,
            Lock::All => LockedAxes::all(),
        };
        // Rapier keeps a locked axis's initial velocity (it only ignores forces on it): a
        // translation-locked body given a velocity would sail through the walls.
        let (vel, w) = match o.lock {
            Lock::Free => (o.v, o.w),
            Lock::Translation => ((0.0, 0.0), o.w),
            Lock::Rotation => (o.v, 0.0),
            Lock::All => ((0.0, 0.0), 0.0),
        };
        let body = world.bodies.insert(
            RigidBodyBuilder::dynamic()
                .pose(Pose::new(v(o.at.0, o.at.1), real(o.at.2)))
                .linvel(v(vel.0, vel.1))
                .angvel(real(w))
                .locked_axes(locked)
                .can_sleep(case.can_sleep)
                // Against the dynamic fingers too, not only the walls.
                .ccd_enabled(true),
        );
        let cuboid = |hx: f64, hy: f64| ColliderBuilder::cuboid(real(hx * 1e-3), real(hy * 1e-3));
        let builder = match &o.shape {
            ShapeCase::Cuboid { hx, hy } => cuboid(*hx, *hy),
            ShapeCase::Hull(points) => {
                let pts: Vec<Vector> = points.iter().map(|p| v(p.0 * 1e-3, p.1 * 1e-3)).collect();
                // parry's hull asserts on coincident points: only a cloud that spans an area
                // (some triangle of at least 1 mm²) goes to it.
                let spans = points.iter().any(|a| {
                    points.iter().any(|b| {
                        points.iter().any(|c| {
                            ((b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0)).abs() > 2.0
                        })
                    })
                });
                spans
                    .then(|| ColliderBuilder::convex_hull(&pts))
                    .flatten()
                    .unwrap_or_else(|| {
                        let hx = points.iter().fold(1.0f64, |m, p| m.max(p.0.abs()));
                        let hy = points.iter().fold(1.0f64, |m, p| m.max(p.1.abs()));
                        cuboid(hx, hy)
                    })
            }
        };
        let co = world.colliders.insert_with_parent(
            builder.density(real(o.density)),
            body,
            &mut world.bodies,
        );
        world.bodies[body].recompute_mass_properties_from_colliders(&world.colliders);
        soft.insert_object(co, &mut world.colliders)
            .expect("a convex object registers");
        outlines.push(outline_of(&world.colliders[co]));
        objects.push(body);
        dynamic.push(body);
    }
    let mut fingers = Vec::new();
    for f in &case.fingers {
        let oi = f.object % objects.len();
        let pose = *world.bodies[objects[oi]].position();
        let verts = &outlines[oi];
        let n = verts.len();
        let r_mm = f.tip.0;
        let outline = Outline::new(verts.clone()).expect("outline");
        // The finger centre in the object frame [mm].
        let local = match f.place {
            Place::Vertex { k, angle, dist } => {
                verts[k % n] + Vec2::new(angle.cos(), angle.sin()) * (dist * r_mm)
            }
            Place::Edge { k, t, gap } => {
                let (a, b) = (verts[k % n], verts[(k + 1) % n]);
                let d = b - a;
                let normal = Vec2::new(d.y, -d.x) * (1.0 / d.norm());
                a + d * t + normal * (gap * r_mm)
            }
            Place::Inside { k, t } => {
                let mean = verts.iter().fold(Vec2::ZERO, |s, &p| s + p) * (1.0 / n as f64);
                mean + (verts[k % n] - mean) * t
            }
            Place::Anywhere { x, y } => {
                let p = pose.inverse_transform_point(v(x, y));
                Vec2::new(wide(p.x) * 1e3, wide(p.y) * 1e3)
            }
        };
        let centre = pose.transform_point(v(local.x * 1e-3, local.y * 1e-3));
        // Contact direction in the world, then the finger frame that gives it the aimed ψ.
        let d = outline.touch(local).direction;
        // (Any direction will do where the query has none; it always has one since the fix that
        // `a_finger_centred_exactly_on_a_vertex_gets_a_finite_push` pins.)
        let d = if d.x.is_finite() && d.y.is_finite() {
            d
        } else {
            Vec2::new(1.0, 0.0)
        };
        let (c, s) = (wide(pose.rotation.cos()), wide(pose.rotation.sin()));
        let u = (c * d.x - s * d.y, s * d.x + c * d.y);
        let psi = match f.aim {
            Aim::Psi(p) => p,
            Aim::Base0(o) => o,
            Aim::BasePi(o) => PI + o,
        };
        let frame = u.1.atan2(u.0) - psi;
        let mut finger = SoftFingerBuilder::new(Fingertip::new(f.tip.0, f.tip.1, f.tip.2).unwrap())
            .local_rotation(frame - f.body_angle)
            .radial_damping(f.damping)
            .initial_shear(f.initial_shear);
        if let Some(mu) = f.friction {
            finger = finger.friction(mu);
        }
        let ball = ColliderBuilder::ball(real(r_mm * 1e-3)).density(1000.0);
        let start = Pose::new(centre, real(f.body_angle));
        let (co, kinematic) = match f.motion {
            Motion::Parentless => (world.colliders.insert(ball.position(start)), None),
            Motion::Fixed => {
                let b = world.bodies.insert(RigidBodyBuilder::fixed().pose(start));
                (
                    world
                        .colliders
                        .insert_with_parent(ball, b, &mut world.bodies),
                    None,
                )
            }
            Motion::Kinematic { .. } => {
                let b = world
                    .bodies
                    .insert(RigidBodyBuilder::kinematic_position_based().pose(start));
                (
                    world
                        .colliders
                        .insert_with_parent(ball, b, &mut world.bodies),
                    Some((b, start)),
                )
            }
            Motion::Dynamic { density, v: vel } => {
                let b = world.bodies.insert(
                    RigidBodyBuilder::dynamic()
                        .pose(start)
                        .linvel(v(vel.0, vel.1))
                        .can_sleep(case.can_sleep)
                        .ccd_enabled(true),
                );
                let co = world.colliders.insert_with_parent(
                    ball.density(real(density)),
                    b,
                    &mut world.bodies,
                );
                world.bodies[b].recompute_mass_properties_from_colliders(&world.colliders);
                dynamic.push(b);
                (co, None)
            }
        };
        soft.insert_finger(co, finger.build(), &mut world.colliders)
            .expect("a valid finger registers");
        fingers.push((co, kinematic, *f));
    }
    Run {
        world,
        soft,
        objects,
        fingers,
        dynamic,
    }
}

type Pair = ((u32, u32), (u32, u32));

fn pair(finger: ColliderHandle, object: ColliderHandle) -> Pair {
    (finger.into_raw_parts(), object.into_raw_parts())
}

fn event_pair(e: &ContactEvent) -> (Pair, bool) {
    match *e {
        ContactEvent::Started { finger, object } => (pair(finger, object), true),
        ContactEvent::Ended { finger, object } => (pair(finger, object), false),
    }
}

/// Everything that must hold after every step; `live` is the set of contacts after the
/// previous step and becomes this step's; `elapsed` is the simulated time \[s\]. Returns how
/// many objects are outside the walled box.
fn check_step(run: &Run, live: &mut BTreeSet<Pair>, step: usize, elapsed: f64) -> usize {
    let at = |what: &str| format!("step {step}: {what}");
    for (h, b) in run.world.bodies.iter() {
        let p = b.position();
        assert!(
            p.is_finite()
                && b.linvel().is_finite()
                && b.angvel().is_finite()
                && b.user_force().is_finite()
                && b.user_torque().is_finite(),
            "{}",
            at(&format!("body {h:?} {p:?} {:?} {}", b.linvel(), b.angvel()))
        );
        // Rapier disables (quarantines) a body whose state went non-finite.
        assert!(b.is_enabled(), "{}", at(&format!("body {h:?} disabled")));
        // Rapier caps speeds at 400 m/s: nothing gets farther than that from the box.
        let t = b.translation();
        let reach = 2.0 * BOX + 400.0 * elapsed;
        assert!(
            wide(t.x).abs() < reach && wide(t.y).abs() < reach,
            "{}",
            at(&format!("body {h:?} ran away: {t:?}"))
        );
    }
    assert!(run.world.quarantine().is_empty(), "{}", at("quarantine"));
    // The objects stay in the walled box (a little beyond it: the walls' contacts are soft),
    // unless something shot them through a wall (see `Coverage::outside`).
    let outside = run
        .objects
        .iter()
        .filter(|&&o| {
            let t = run.world.bodies[o].translation();
            wide(t.x).abs() > BOX + 0.1 || wide(t.y).abs() > BOX + 0.1
        })
        .count();
    assert!(!run.soft.omega_max().is_nan(), "{}", at("omega_max"));

    let finger_case = |h: ColliderHandle| {
        run.fingers
            .iter()
            .find(|f| f.0 == h)
            .map(|f| f.2)
            .expect("a registered finger")
    };
    let mut now = BTreeSet::new();
    for c in run.soft.reports() {
        let numbers = [
            c.delta_r,
            c.delta_phi,
            c.phi,
            c.psi,
            c.r_a,
            c.f_r,
            c.f_phi,
            wide(c.force.x),
            wide(c.force.y),
            wide(c.point.x),
            wide(c.point.y),
            wide(c.torque),
        ];
        assert!(
            numbers.iter().all(|x| x.is_finite()),
            "{}",
            at(&format!("{c:?}"))
        );
        let f = finger_case(c.finger);
        let radius = f.tip.0;
        assert!(c.delta_r > 0.0 && c.f_r >= 0.0, "{}", at(&format!("{c:?}")));
        // r_a = r − δ_r: one f64 rounding of numbers up to ~r.
        assert!(
            (c.r_a + c.delta_r - radius).abs() <= 4.0 * f64::EPSILON * radius.max(c.r_a.abs()),
            "{}",
            at(&format!("{c:?}"))
        );
        // |δ_φ| ≤ π: the shear is wrapped.
        assert!(c.delta_phi.abs() <= PI, "{}", at(&format!("{c:?}")));
        if let Some(mu) = f.friction {
            // F_φ is set to ±μ F_r when it slips (exact), and below it otherwise.
            assert!(
                c.f_phi.abs() <= mu * c.f_r,
                "{}",
                at(&format!("mu {mu}: {c:?}"))
            );
        } else {
            assert!(!c.flags.slipping, "{}", at(&format!("{c:?}")));
        }
        if c.flags.deep_penetration {
            assert_eq!(c.f_phi, 0.0, "{}", at(&format!("{c:?}")));
        }
        // The world force is (F_r, F_φ) turned into the world, in N (metres): its length is
        // their hypotenuse, to the rounding of the engine's Real.
        let len = wide(c.force.length());
        let want = c.f_r.hypot(c.f_phi);
        assert!(
            (len - want).abs() <= 8.0 * wide(Real::EPSILON) * want + f64::MIN_POSITIVE,
            "{}",
            at(&format!("|F| {len} vs {want}: {c:?}"))
        );
        assert!(
            now.insert(pair(c.finger, c.object)),
            "{}",
            at(&format!("two contacts of one pair: {c:?}"))
        );
    }
    // Replay the events on the previous contacts: a Started only for a pair not in contact, an
    // Ended only for one in contact, and the result is the contacts reported now.
    let mut last_event = std::collections::BTreeMap::new();
    for e in run.soft.events() {
        let (p, started) = event_pair(e);
        if started {
            assert!(live.insert(p), "{}", at(&format!("Started twice: {e:?}")));
        } else {
            assert!(
                live.remove(&p),
                "{}",
                at(&format!("Ended without contact: {e:?}"))
            );
        }
        last_event.insert(p, started);
    }
    assert_eq!(*live, now, "{}", at("events against reports"));
    // A report's `started` flag says that the contact began this step.
    for c in run.soft.reports() {
        let began = last_event.get(&pair(c.finger, c.object)) == Some(&true);
        assert_eq!(c.flags.started, began, "{}", at(&format!("{c:?}")));
    }
    outside
}

/// The finger's target pose after `step` steps along its path.
fn kinematic_target(start: Pose, motion: Motion, step: usize) -> Pose {
    let Motion::Kinematic { away, period, spin } = motion else {
        return start;
    };
    let phase = TAU * (step % period) as f64 / period as f64;
    let out = 0.5 * (1.0 - phase.cos());
    let t = start.translation + v(away.0 * 1e-3 * out, away.1 * 1e-3 * out);
    Pose::new(t, start.rotation.angle() + real(spin * phase.sin()))
}

/// What a run went through, to show the cases reach the conditions they are meant to.
#[derive(Clone, Copy, Debug, Default)]
struct Coverage {
    contacts: usize,
    slipping: usize,
    at_base: usize,
    deep: usize,
    started: usize,
    ended: usize,
    split_steps: usize,
    /// Object-steps in all, and those with the object outside the walled box: something
    /// launched it through a wall, as a contact driven past its fingertip's base did while
    /// the shear law was held only 1e-3 rad inside the base.
    object_steps: usize,
    outside: usize,
}

impl Coverage {
    fn add(&mut self, o: Coverage) {
        self.contacts += o.contacts;
        self.slipping += o.slipping;
        self.at_base += o.at_base;
        self.deep += o.deep;
        self.started += o.started;
        self.ended += o.ended;
        self.split_steps += o.split_steps;
        self.object_steps += o.object_steps;
        self.outside += o.outside;
    }
}

/// Runs `steps` steps of a case, or fewer when its steps are split a lot: the run stops once
/// the Rapier steps (by the plugin's split estimate) reach `budget` per step on average, which
/// bounds a case's time (with 16, a world split 64-fold throughout runs a quarter of its steps).
fn run_case(case: &Case, steps: usize, budget: usize) -> Coverage {
    let mut run = build(case);
    let mut live = BTreeSet::new();
    let mut seen = Coverage::default();
    let mut work = 0;
    for step in 0..steps {
        work += run.soft.substeps_for(case.dt);
        if work > budget * steps {
            break;
        }
        for (co, kinematic, f) in &run.fingers {
            if let Some((b, start)) = kinematic {
                let target = kinematic_target(*start, f.motion, step + 1);
                run.world.bodies[*b].set_next_kinematic_position(target);
            }
            if let Some((from, len)) = f.blink {
                let from = from % steps;
                let on = !(from..from + len).contains(&step);
                if run.world.colliders[*co].is_enabled() != on {
                    run.world.colliders[*co].set_enabled(on);
                }
            }
        }
        for k in case.kicks.iter().filter(|k| k.step % steps == step) {
            let h = run.dynamic[k.body % run.dynamic.len()];
            let b = &mut run.world.bodies[h];
            let m = b.mass();
            let inertia = b.mass_properties().local_mprops.principal_inertia();
            b.apply_impulse(v(k.dv.0, k.dv.1) * m, true);
            b.apply_torque_impulse(real(k.dw) * inertia, true);
        }
        seen.split_steps += (run.soft.substeps_for(case.dt) > 1) as usize;
        run.soft.step_world(&mut run.world, &(), &());
        seen.outside += check_step(&run, &mut live, step, (step + 1) as f64 * case.dt);
        seen.object_steps += run.objects.len();
        for c in run.soft.reports() {
            seen.contacts += 1;
            seen.slipping += c.flags.slipping as usize;
            seen.at_base += c.flags.at_base as usize;
            seen.deep += c.flags.deep_penetration as usize;
        }
        for e in run.soft.events() {
            match e {
                ContactEvent::Started { .. } => seen.started += 1,
                ContactEvent::Ended { .. } => seen.ended += 1,
            }
        }
    }
    seen
}

#[test]
fn random_worlds_stay_finite_and_account_for_every_contact() {
    let cases = env_usize("SOFTFINGER_HOSTILE_CASES", 24);
    let steps = steps();
    let config = ProptestConfig {
        cases: cases as u32,
        // A shrink step reruns a whole world: keep shrinking to minutes, not hours.
        max_shrink_iters: 256,
        // Failing cases are kept here and tried first on the next run.
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct(
            "tests/hostile_worlds.proptest-regressions",
        ))),
        ..ProptestConfig::default()
    };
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
        let finger = SoftFingerBuilder::new(Fingertip::PAPER)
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
