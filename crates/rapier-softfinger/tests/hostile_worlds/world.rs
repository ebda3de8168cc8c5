//! The world a hostile case builds, the checks every step of it passes, and a case's run.

use super::*;

/// A kinematic finger's body and start pose.
pub(super) type Kinematic = Option<(RigidBodyHandle, Pose)>;

pub(super) struct Run {
    pub(super) world: PhysicsWorld,
    pub(super) soft: SoftFingerPipeline,
    pub(super) objects: Vec<RigidBodyHandle>,
    /// Per finger: its collider, its kinematic body with the start pose, and its case.
    pub(super) fingers: Vec<(ColliderHandle, Kinematic, FingerCase)>,
    /// Bodies that can take a kick.
    pub(super) dynamic: Vec<RigidBodyHandle>,
}

/// The outline the plugin sees, mm, in the collider's frame.
pub(super) fn outline_of(co: &Collider) -> Vec<Vec2> {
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

pub(super) fn build(case: &Case) -> Run {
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
        // (Any direction will do where the query has none; it always has one, which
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
        let mut finger =
            SoftFingerBuilder::stiffness_of(Fingertip::new(f.tip.0, f.tip.1, f.tip.2).unwrap())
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

pub(super) type Pair = ((u32, u32), (u32, u32));

pub(super) fn pair(finger: ColliderHandle, object: ColliderHandle) -> Pair {
    (finger.into_raw_parts(), object.into_raw_parts())
}

pub(super) fn event_pair(e: &ContactEvent) -> (Pair, bool) {
    match *e {
        ContactEvent::Started { finger, object } => (pair(finger, object), true),
        ContactEvent::Ended { finger, object } => (pair(finger, object), false),
    }
}

/// Everything that must hold after every step; `live` is the set of contacts after the
/// previous step and becomes this step's; `elapsed` is the simulated time \[s\]. Returns how
/// many objects are outside the walled box.
pub(super) fn check_step(run: &Run, live: &mut BTreeSet<Pair>, step: usize, elapsed: f64) -> usize {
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
        // The fingertip's radius is the ball's, read back as written: the case's radius to the
        // ball's f32 rounding (2^-24 relative, and one more rounding of the 1e-3 scale), so
        // within 1e-6 of it; exact in f64.
        let radius = run
            .soft
            .fingertip(c.finger)
            .expect("a registered finger")
            .radius;
        assert!(
            (radius - f.tip.0).abs() <= 1e-6 * f.tip.0,
            "{}",
            at(&format!("radius {radius} of a {} mm ball", f.tip.0))
        );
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
pub(super) fn kinematic_target(start: Pose, motion: Motion, step: usize) -> Pose {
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
pub(super) struct Coverage {
    pub(super) contacts: usize,
    pub(super) slipping: usize,
    pub(super) at_base: usize,
    pub(super) deep: usize,
    pub(super) started: usize,
    pub(super) ended: usize,
    pub(super) split_steps: usize,
    /// Object-steps in all, and those with the object outside the walled box: something
    /// launched it through a wall, as a contact driven past its fingertip's base did while
    /// the shear law was held only 1e-3 rad inside the base.
    pub(super) object_steps: usize,
    pub(super) outside: usize,
    /// Cases whose energy was followed (no kinematic or blinking finger puts
    /// energy in), and those whose energy grew past what their start and
    /// kicks gave them (see [`energy`]).
    pub(super) energy_cases: usize,
    pub(super) energy_grew: usize,
    /// Followed cases that ended with more energy than their start and kicks gave.
    pub(super) energy_ended_above: usize,
    /// Followed cases whose largest energy over the second half of the run
    /// exceeds that of the first half plus the second half's kicks: energy
    /// that keeps growing, as an unstable step's does.
    pub(super) energy_kept_growing: usize,
    /// Followed cases whose energy ever exceeded its bound (see
    /// [`EnergyBound`]).
    pub(super) energy_exceeded: usize,
}

/// The kinetic and gravity energy of every dynamic body \[J\] (the contacts'
/// own elastic energy is not counted: it is what the first steps release).
pub(super) fn energy(run: &Run) -> f64 {
    let g = run.world.gravity;
    run.world
        .bodies
        .iter()
        .filter(|(_, b)| b.is_dynamic())
        .map(|(_, b)| {
            let m = wide(b.mass());
            let i = wide(b.mass_properties().local_mprops.principal_inertia());
            let (v, w) = (b.linvel(), wide(b.angvel()));
            let com = b.center_of_mass();
            0.5 * m * wide(v.length_squared()) + 0.5 * i * w * w
                - m * (wide(g.x) * wide(com.x) + wide(g.y) * wide(com.y))
        })
        .sum()
}

/// The elastic energy the soft contacts hold \[J\], from their reports: F_r
/// δ_r / 3 of the radial law (13) (∫ k_r π δ_r² dδ_r) and ½ F_φ r_a δ_φ of the
/// shear (14), linear in the arc r_a δ_φ (the reports' N and mm give mJ).
pub(super) fn contact_energy(run: &Run) -> f64 {
    run.soft
        .reports()
        .iter()
        .map(|c| {
            let shear = 0.5 * c.f_phi * c.delta_phi * c.r_a.max(0.0);
            1e-3 * (c.f_r * c.delta_r.max(0.0) / 3.0 + shear.max(0.0))
        })
        .sum()
}

/// The shear energy \[J\] (½ F_φ r_a δ_φ, as in [`contact_energy`]) of the
/// contacts that started in the last step: a finger's preset shear
/// (`initial_shear`) is put in when its contact starts.
fn started_shear_energy(run: &Run) -> f64 {
    run.soft
        .events()
        .iter()
        .filter_map(|ev| match ev {
            ContactEvent::Started { finger, object } => run
                .soft
                .reports()
                .iter()
                .find(|c| c.finger == *finger && c.object == *object),
            ContactEvent::Ended { .. } => None,
        })
        .map(|c| 1e-3 * (0.5 * c.f_phi * c.delta_phi * c.r_a.max(0.0)).max(0.0))
        .sum()
}

/// What bounds a followed case's energy (kinetic and gravity, [`energy`])
/// after its start: E ≤ E₀ + U₀ + S + K + R + [`ENERGY_TOLERANCE`], with E₀
/// and U₀ the largest energy and contact elastic energy ([`contact_energy`])
/// over the start ([`START_STEPS`]), S the shear energy the contacts that
/// start later bring in ([`started_shear_energy`]: a finger's preset shear,
/// `initial_shear`), K what the kicks gave and R what the steps
/// without any soft contact gained (Rapier's own: its CCD stops a body at a
/// wall's time of impact with its speed kept for the step, which lifts its
/// energy by up to m g v dt, and its rigid contacts between objects).
///
/// The soft contacts are elastic springs that a stiff step damps: all they
/// can give the bodies is what they held at the start, and what a kick or a
/// wall gives in between, or a new contact's preset shear. The law is not
/// exactly conservative (the shear of (14) depends on where the contact has
/// rolled, and a contact deep in an object keeps changing its shear state
/// until it comes out): what this leaves over is small, and counted by
/// [`Coverage::energy_exceeded`].
#[derive(Clone, Copy, Debug)]
pub(super) struct EnergyBound {
    start: f64,
    stored: f64,
    /// The shear energy of the contacts that started after the start, when
    /// they started.
    brought: f64,
    rapier: f64,
    last: f64,
    /// Whether the last step reported a soft contact.
    touched: bool,
}

/// Slack of [`EnergyBound`] \[J\]: twice the largest excess (0.05 J) left by
/// the cases within it, in 6 500 followed cases of 400 steps at 60 Hz; every
/// case beyond it exceeded its bound by 0.3 J or more, in one of the ways
/// named above.
pub(super) const ENERGY_TOLERANCE: f64 = 0.1;

impl EnergyBound {
    pub(super) fn new() -> Self {
        Self {
            start: f64::MIN,
            stored: 0.0,
            brought: 0.0,
            rapier: 0.0,
            last: 0.0,
            touched: true,
        }
    }

    /// Takes the energy `e` after `step` and the kicks' `kick` of it (the
    /// energy they gave just before it); whether the bound still holds.
    pub(super) fn holds(&mut self, run: &Run, step: usize, e: f64, kick: f64, kicked: f64) -> bool {
        let touched = !run.soft.reports().is_empty();
        if step < START_STEPS {
            self.start = self.start.max(e);
            self.stored = self.stored.max(contact_energy(run));
        } else {
            self.brought += started_shear_energy(run);
        }
        if step >= START_STEPS && !touched && !self.touched {
            self.rapier += (e - self.last - kick).max(0.0);
        }
        self.last = e;
        self.touched = touched;
        step < START_STEPS
            || e <= self.start
                + self.stored
                + self.brought
                + kicked
                + self.rapier
                + ENERGY_TOLERANCE
    }
}

/// Steps over which a case's start is taken: its fingers' preload and any
/// finger placed inside an object release their elastic energy then.
pub(super) const START_STEPS: usize = 10;

impl Coverage {
    pub(super) fn add(&mut self, o: Coverage) {
        self.contacts += o.contacts;
        self.slipping += o.slipping;
        self.at_base += o.at_base;
        self.deep += o.deep;
        self.started += o.started;
        self.ended += o.ended;
        self.split_steps += o.split_steps;
        self.object_steps += o.object_steps;
        self.outside += o.outside;
        self.energy_cases += o.energy_cases;
        self.energy_grew += o.energy_grew;
        self.energy_ended_above += o.energy_ended_above;
        self.energy_kept_growing += o.energy_kept_growing;
        self.energy_exceeded += o.energy_exceeded;
    }
}

/// Runs `steps` steps of a case, or fewer when its steps are split a lot: the run stops once
/// the Rapier steps (by the plugin's split estimate) reach `budget` per step on average, which
/// bounds a case's time (with 16, a world split 64-fold throughout runs a quarter of its steps).
pub(super) fn run_case(case: &Case, steps: usize, budget: usize) -> Coverage {
    let mut run = build(case);
    let mut live = BTreeSet::new();
    let mut seen = Coverage::default();
    let mut work = 0;
    // Energy is followed where nothing but kicks puts any in.
    let followed = case
        .fingers
        .iter()
        .all(|f| f.blink.is_none() && !matches!(f.motion, super::Motion::Kinematic { .. }));
    let (mut reference, mut kicked, mut grew, mut last) = (f64::MIN, 0.0f64, false, 0.0f64);
    // Largest energy of each half of the run, and the kicks of the second.
    let (mut early, mut late, mut kicked_late) = (f64::MIN, f64::MIN, 0.0f64);
    let (mut bound, mut exceeded) = (EnergyBound::new(), false);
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
        let kicked_before = kicked;
        for k in case.kicks.iter().filter(|k| k.step % steps == step) {
            let before = energy(&run);
            let h = run.dynamic[k.body % run.dynamic.len()];
            let b = &mut run.world.bodies[h];
            let m = b.mass();
            let inertia = b.mass_properties().local_mprops.principal_inertia();
            b.apply_impulse(v(k.dv.0, k.dv.1) * m, true);
            b.apply_torque_impulse(real(k.dw) * inertia, true);
            let gain = (energy(&run) - before).max(0.0);
            kicked += gain;
            if 2 * step >= steps {
                kicked_late += gain;
            }
        }
        seen.split_steps += (run.soft.substeps_for(case.dt) > 1) as usize;
        run.soft.step_world(&mut run.world, &(), &());
        seen.outside += check_step(&run, &mut live, step, (step + 1) as f64 * case.dt);
        if followed {
            let e = energy(&run);
            if step < START_STEPS {
                reference = reference.max(e);
            } else if e > reference + kicked + 1e-6 * (reference.abs() + kicked) {
                grew = true;
            }
            exceeded |= !bound.holds(&run, step, e, kicked - kicked_before, kicked);
            last = e;
            if 2 * step < steps {
                early = early.max(e);
            } else {
                late = late.max(e);
            }
        }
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
    seen.energy_cases += followed as usize;
    seen.energy_grew += grew as usize;
    seen.energy_exceeded += exceeded as usize;
    let budget = reference + kicked;
    seen.energy_ended_above +=
        (followed && last > budget + 1e-6 * (budget.abs() + kicked)) as usize;
    // Measured over whole halves, so that a run cut short by its budget of
    // Rapier steps (no late half) counts as not growing.
    seen.energy_kept_growing +=
        (followed && late > early + kicked_late + 1e-6 * (early.abs() + kicked_late)) as usize;
    seen
}
