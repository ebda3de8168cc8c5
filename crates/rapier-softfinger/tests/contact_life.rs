//! Checks the life of one soft contact: how it starts (shear), ends and starts again, vertex
//! contacts and rolling over a corner, the rolling law of the model crate docs (section "The rolling law in a simulator"), the fingertip base,
//! deep penetration, and that no state ever turns NaN.

mod support;

use rapier_softfinger::prelude::*;
use rapier_softfinger::rapier::prelude::*;
use std::f64::consts::{FRAC_PI_2, PI};
use support::{real, wide};

/// Fingertip radius, world units (m): `Fingertip::PAPER` is r = 10 mm.
const R: Real = 0.010;
/// Object half extents (m).
const HX: Real = 0.05;
const HY: Real = 0.03;

/// Relative rounding of the engine's `Real`.
fn eps() -> f64 {
    wide(Real::EPSILON)
}

/// One object collider (a `2 HX x 2 HY` cuboid on a body at the origin) and one kinematic
/// finger, in a world without gravity stepped with one substep, so that the plugin evaluates
/// every contact at the pose the bodies start the step from (alpha = 0).
struct Rig {
    world: PhysicsWorld,
    soft: SoftFingerPipeline,
    object_body: RigidBodyHandle,
    object: ColliderHandle,
    finger_body: RigidBodyHandle,
    finger: ColliderHandle,
}

impl Rig {
    fn new(object_body: RigidBodyBuilder, finger_pose: Pose, finger: SoftFinger) -> Self {
        let mut world = PhysicsWorld::new();
        world.gravity = Vector::ZERO;
        world.integration_parameters.dt = 1e-3;
        world.integration_parameters.num_solver_iterations = 1;
        let object_body = world.bodies.insert(object_body);
        let object = world.colliders.insert_with_parent(
            ColliderBuilder::cuboid(HX, HY).density(50.0),
            object_body,
            &mut world.bodies,
        );
        let finger_body = world
            .bodies
            .insert(RigidBodyBuilder::kinematic_position_based().pose(finger_pose));
        let finger_co = world.colliders.insert_with_parent(
            ColliderBuilder::ball(R),
            finger_body,
            &mut world.bodies,
        );
        let mut soft = SoftFingerPipeline::new();
        soft.insert_object(object, &mut world.colliders).unwrap();
        soft.insert_finger(finger_co, finger, &mut world.colliders)
            .unwrap();
        Self {
            world,
            soft,
            object_body,
            object,
            finger_body,
            finger: finger_co,
        }
    }

    fn step(&mut self) {
        self.soft.step_world(&mut self.world, &(), &());
    }

    /// Sends the finger to `pose` during the next step and steps. The plugin evaluates the
    /// contact at the pose the finger starts that step from, so the report of this step is
    /// that of the previous target.
    fn drive(&mut self, pose: Pose) -> Option<ContactReport> {
        self.world.bodies[self.finger_body].set_next_kinematic_position(pose);
        self.step();
        self.report()
    }

    fn report(&self) -> Option<ContactReport> {
        self.soft.report(self.finger, self.object).copied()
    }

    fn started(&self) -> bool {
        self.soft.events().contains(&ContactEvent::Started {
            finger: self.finger,
            object: self.object,
        })
    }

    fn ended(&self) -> bool {
        self.soft.events().contains(&ContactEvent::Ended {
            finger: self.finger,
            object: self.object,
        })
    }
}

/// An object at rest for good: dynamic (so that Rapier pairs it with a kinematic finger; a
/// fixed body would not be, by Rapier's default `ActiveCollisionTypes`) with every axis locked.
fn resting() -> RigidBodyBuilder {
    RigidBodyBuilder::dynamic().locked_axes(LockedAxes::all())
}

/// A finger centre above the top face at `x`, with the finger pressed in by `delta_r_mm`.
fn above_top(x: Real, delta_r_mm: f64, angle: Real) -> Pose {
    Pose::new(Vector::new(x, HY + R - real(delta_r_mm * 1e-3)), angle)
}

/// A finger whose frame puts the contact direction -y of a top-face contact (world polar
/// angle -pi/2) at polar angle `psi` when the finger body is not turned.
fn facing_down(psi: f64) -> SoftFingerBuilder {
    SoftFingerBuilder::stiffness_of(Fingertip::PAPER).local_rotation(-FRAC_PI_2 - psi)
}

fn assert_report_finite(c: &ContactReport) {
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
    assert!(numbers.iter().all(|x| x.is_finite()), "{c:?}");
}

fn assert_bodies_finite(world: &PhysicsWorld) {
    for (h, b) in world.bodies.iter() {
        assert!(
            b.position().is_finite()
                && b.linvel().is_finite()
                && b.angvel().is_finite()
                && b.user_force().is_finite()
                && b.user_torque().is_finite(),
            "body {h:?}: {:?} {:?} {}",
            b.position(),
            b.linvel(),
            b.angvel()
        );
    }
    assert!(world.quarantine().is_empty());
}

#[test]
fn new_contact_starts_with_the_fingers_initial_shear_or_the_preset() {
    for (initial, preset) in [
        (0.0, None),
        (0.1, None),
        (0.1, Some(-0.05)),
        (0.0, Some(0.2)),
    ] {
        let finger = facing_down(FRAC_PI_2).initial_shear(initial).build();
        let mut rig = Rig::new(resting(), above_top(0.0, 1.0, 0.0), finger);
        if let Some(p) = preset {
            rig.soft
                .set_initial_shear(rig.finger, rig.object, p)
                .unwrap();
        }
        rig.step();
        let c = rig.report().expect("in contact");
        assert!(rig.started() && c.flags.started);
        let want = preset.unwrap_or(initial);
        // delta_phi = (psi + want) - psi: one rounding of a number near pi/2 (f64).
        assert!((c.delta_phi - want).abs() <= 4.0 * f64::EPSILON, "{c:?}");
        assert!((c.phi - c.psi - c.delta_phi).abs() <= 4.0 * f64::EPSILON);
        // psi is the contact direction -y seen from the finger frame: pi/2 up to the f32
        // rounding of the collider poses (r_a ~ 9 mm, position error ~ 1e-8 m).
        assert!((c.psi - FRAC_PI_2).abs() < 1e3 * eps(), "{c:?}");
        if want == 0.0 {
            assert_eq!(c.delta_phi, 0.0);
            assert_eq!(c.f_phi, 0.0);
        }
        // A second step at rest keeps it: not started again.
        rig.step();
        let again = rig.report().unwrap();
        assert!(!again.flags.started && !rig.started());
        assert_eq!(again.delta_phi, c.delta_phi);
    }
}

#[test]
fn presetting_the_shear_of_a_live_contact_takes_effect_without_restarting_it() {
    let finger = facing_down(FRAC_PI_2).build();
    let mut rig = Rig::new(resting(), above_top(0.0, 1.0, 0.0), finger);
    rig.step();
    assert!(rig.started());
    for k in 1..=10 {
        rig.drive(above_top(real(1e-4 * k as f64), 1.0, 0.0));
    }
    let before = rig.report().unwrap();
    assert!(before.delta_phi > 0.05);
    rig.soft
        .set_initial_shear(rig.finger, rig.object, -0.07)
        .unwrap();
    // Until the next step the contact and its last report are still there.
    assert_eq!(rig.report(), Some(before));
    rig.drive(above_top(0.001, 1.0, 0.0));
    let c = rig.report().unwrap();
    assert!((c.delta_phi + 0.07).abs() <= 4.0 * f64::EPSILON, "{c:?}");
    // The same contact went on: no Ended, no second Started.
    assert!(!c.flags.started && !rig.started() && !rig.ended());
    // And it then rolls on from the new shear: sliding 1 mm more adds 1 / 9 rad.
    for k in 11..=20 {
        rig.drive(above_top(real(1e-4 * k as f64), 1.0, 0.0));
    }
    let c = rig.drive(above_top(0.002, 1.0, 0.0)).unwrap();
    assert!(
        (c.delta_phi - (-0.07 + 0.001 / 0.009)).abs() < 1e4 * eps(),
        "{c:?}"
    );
}

#[test]
fn new_contact_angle_does_not_depend_on_how_the_finger_frame_is_wound() {
    // The same physical finger (half disc pointing down, contact at its middle, psi = pi/2),
    // with its frame angle reached three ways: turned body, turned collider frame, and a
    // frame angle written one turn off.
    let cases = [(real(PI), 0.0), (0.0, PI), (0.0, -PI), (0.0, -3.0 * PI)];
    for (body_angle, local) in cases {
        let finger = SoftFingerBuilder::stiffness_of(Fingertip::PAPER)
            .local_rotation(local)
            .build();
        let mut rig = Rig::new(resting(), above_top(0.0, 1.0, body_angle), finger);
        rig.step();
        let c = rig.report().expect("in contact");
        // The body angle pi is rounded to Real: up to ~1e-7 rad off in f32.
        assert!(
            (c.phi - FRAC_PI_2).abs() < 1e-6 && c.delta_phi == 0.0 && !c.flags.at_base,
            "body angle {body_angle}, local rotation {local}: {c:?}"
        );
    }
}

#[test]
fn losing_contact_ends_it_and_recontact_starts_afresh() {
    for preset in [None, Some(0.15)] {
        let finger = facing_down(FRAC_PI_2).initial_shear(-0.1).build();
        let mut rig = Rig::new(resting(), above_top(0.0, 1.0, 0.0), finger);
        if let Some(p) = preset {
            rig.soft
                .set_initial_shear(rig.finger, rig.object, p)
                .unwrap();
        }
        let initial = preset.unwrap_or(-0.1);
        rig.step();
        assert!(rig.started());
        // Slide 2 mm without turning: the shear changes by 2 mm / r_a = 0.22 rad.
        for k in 1..=20 {
            rig.drive(above_top(real(1e-4 * k as f64), 1.0, 0.0));
        }
        let sheared = rig.drive(above_top(0.002, 1.0, 0.0)).unwrap();
        assert!((sheared.delta_phi - initial).abs() > 0.1, "{sheared:?}");
        // Lift the finger by 1.5 mm: delta_r = -0.5 mm.
        rig.drive(above_top(0.002, -0.5, 0.0));
        let mut ended = 0;
        for _ in 0..3 {
            rig.step();
            ended += rig.ended() as usize;
            assert!(!rig.started());
        }
        assert_eq!(ended, 1, "exactly one Ended event");
        assert!(rig.report().is_none() && rig.soft.reports().is_empty());
        // Back down where it was sheared.
        rig.drive(above_top(0.002, 1.0, 0.0));
        let mut started = 0;
        for _ in 0..3 {
            rig.step();
            started += rig.started() as usize;
            assert!(!rig.ended());
        }
        assert_eq!(started, 1, "exactly one Started event");
        let c = rig.report().expect("in contact again");
        assert!((c.delta_phi - initial).abs() <= 4.0 * f64::EPSILON, "{c:?}");
    }
}

#[test]
fn vertex_contact_pushes_along_the_line_from_vertex_to_centre() {
    // Finger centre beyond the top-right corner (vertex 1 of the cuboid), on the diagonal,
    // 8 mm from it: delta_r = 2 mm. The object is dynamic (translation locked) so the load
    // is applied too.
    let vertex = Vector::new(HX, HY);
    for (dir_angle, shear) in [(PI / 4.0, 0.0), (PI / 3.0, 0.05), (PI / 6.0, -0.05)] {
        let d = Vector::new(real(dir_angle.cos()), real(dir_angle.sin()));
        let centre = vertex + d * 0.008;
        // Contact direction (vertex - centre) has polar angle dir_angle + pi: psi = pi/2.
        let finger = SoftFingerBuilder::stiffness_of(Fingertip::PAPER)
            .local_rotation(dir_angle + PI - FRAC_PI_2)
            .initial_shear(shear)
            .build();
        let mut rig = Rig::new(
            RigidBodyBuilder::dynamic().locked_axes(LockedAxes::TRANSLATION_LOCKED),
            Pose::new(centre, 0.0),
            finger,
        );
        rig.step();
        let c = rig.report().expect("in contact");
        assert_eq!(c.feature, Feature::Vertex(1));
        assert_report_finite(&c);
        assert_bodies_finite(&rig.world);
        // 8 mm from f32 positions of ~0.06 m: ~1e-5 mm in f32.
        assert!((c.r_a - 8.0).abs() < 1e5 * eps(), "{c:?}");
        assert!((c.psi - FRAC_PI_2).abs() < 1e3 * eps(), "{c:?}");
        // The force on the object: F_r along (vertex - centre), F_phi along it turned +90 deg.
        let u = -d;
        let (fx, fy) = (wide(c.force.x), wide(c.force.y));
        let (ux, uy) = (wide(u.x), wide(u.y));
        let along = fx * ux + fy * uy;
        let across = -fx * uy + fy * ux;
        let scale = c.f_r.abs() + c.f_phi.abs();
        assert!((along - c.f_r).abs() < 10.0 * eps() * scale, "{c:?}");
        assert!((across - c.f_phi).abs() < 10.0 * eps() * scale, "{c:?}");
        assert!(c.f_r > 0.0 && (shear == 0.0) == (c.f_phi == 0.0));
        // Applied at the vertex.
        assert!((c.point - vertex).length() < 10.0 * Real::EPSILON);
        // Torque about the COM (the origin) of a force at the vertex.
        let torque = wide(vertex.x) * fy - wide(vertex.y) * fx;
        assert!((wide(c.torque) - torque).abs() < 10.0 * eps() * scale * 0.06);
        // The object turns with the torque it got.
        rig.step();
        let w = wide(rig.world.bodies[rig.object_body].angvel());
        assert!(w * torque > 0.0, "angvel {w}, torque {torque}");
        assert_bodies_finite(&rig.world);
    }
}

/// The centre path of a finger rolling around the top-right corner at distance `r_a` [m]:
/// along the top face towards +x, around the vertex, down the right face; `a` [m] of face on
/// each side. Returns (centre, arc length travelled) at `sigma` along it.
fn around_corner(sigma: f64, a: f64, r_a: f64) -> Vector {
    let (hx, hy) = (wide(HX), wide(HY));
    let arc = FRAC_PI_2 * r_a;
    let (x, y) = if sigma <= a {
        (hx - a + sigma, hy + r_a)
    } else if sigma <= a + arc {
        let angle = FRAC_PI_2 - (sigma - a) / r_a;
        (hx + r_a * angle.cos(), hy + r_a * angle.sin())
    } else {
        (hx + r_a, hy - (sigma - a - arc))
    };
    Vector::new(real(x), real(y))
}

#[test]
fn rolling_over_a_corner_goes_edge_vertex_edge_with_continuous_phi() {
    // Rolling without slip at r_a = 8 mm: the finger turns clockwise by the centre's path
    // length / r_a (on the faces that is rolling; around the vertex the finger pivots on the
    // contact point and turns with the contact direction). delta_phi then stays constant, and
    // phi changes only on the faces, by |ds| / r_a.
    let (a, r_a) = (0.004, 0.008);
    let total = 2.0 * a + FRAC_PI_2 * r_a;
    let n = 300;
    let psi0 = FRAC_PI_2 - a / r_a;
    let finger = facing_down(psi0).initial_shear(0.02).build();
    let pose = |sigma: f64| Pose::new(around_corner(sigma, a, r_a), real(-sigma / r_a));
    let mut rig = Rig::new(resting(), pose(0.0), finger);
    rig.step();
    let first = rig.report().unwrap();
    let mut prev = first;
    let mut features = vec![first.feature];
    let step = total / n as f64;
    for k in 1..=n + 1 {
        let c = rig
            .drive(pose(step * k.min(n) as f64))
            .expect("stays in contact");
        assert_report_finite(&c);
        if features.last() != Some(&c.feature) {
            features.push(c.feature);
        }
        // Rolling keeps the shear (f32: s and psi from positions rounded to ~4e-9 m, i.e.
        // ~5e-7 rad per evaluation; the s differences telescope, so errors do not add up).
        assert!((c.delta_phi - 0.02).abs() < 1e3 * eps(), "step {k}: {c:?}");
        // phi moves by at most one step of path / r_a: no jump at the transitions.
        let dphi = (c.phi - prev.phi).abs();
        assert!(
            dphi <= step / r_a * (1.0 + 1e-3) + 1e3 * eps(),
            "step {k}: {dphi}"
        );
        assert!((c.r_a - 8.0).abs() < 1e5 * eps());
        prev = c;
    }
    assert_eq!(
        features,
        [Feature::Edge(1), Feature::Vertex(1), Feature::Edge(0)]
    );
    // Over the whole path phi grew by the two face lengths / r_a (nothing on the vertex).
    assert!((prev.phi - first.phi - 2.0 * a / r_a).abs() < 1e4 * eps());
}

#[test]
fn rolling_without_slip_along_a_face_keeps_the_shear() {
    // The rolling law in a simulator (model crate docs): a finger rolling without slip on a resting object. Here r_a = 9 mm
    // (delta_r = 1 mm): moving +x by dx, the finger turns by -dx / r_a.
    let finger = facing_down(FRAC_PI_2).initial_shear(0.05).build();
    let mut rig = Rig::new(resting(), above_top(0.0, 1.0, 0.0), finger);
    rig.step();
    let first = rig.report().unwrap();
    let mut last = first;
    for k in 1..=200 {
        let x = 5e-5 * k as f64; // 10 mm in all
        last = rig
            .drive(above_top(real(x), 1.0, real(-x / 0.009)))
            .unwrap();
        assert!((last.delta_phi - 0.05).abs() < 1e3 * eps(), "{last:?}");
    }
    // The material angle did move: by 10 mm / 9 mm (less the step still in flight).
    let rolled = 5e-5 * 199.0 / 0.009;
    assert!(
        (last.phi - first.phi - rolled).abs() < 1e4 * eps(),
        "{last:?}"
    );
    assert!((last.psi - first.psi - rolled).abs() < 1e4 * eps());
}

#[test]
fn sliding_without_turning_shears_by_distance_over_r_a() {
    // The rolling law in a simulator (model crate docs): a finger sliding (translating, stick) along the face shears the
    // contact: delta_phi grows by dx / r_a, psi stays.
    let finger = facing_down(FRAC_PI_2).build();
    let mut rig = Rig::new(resting(), above_top(0.0, 1.0, 0.0), finger);
    rig.step();
    let first = rig.report().unwrap();
    let mut last = first;
    for k in 1..=100 {
        last = rig
            .drive(above_top(real(2e-5 * k as f64), 1.0, 0.0))
            .unwrap();
        assert!(last.delta_phi >= 0.0 && !last.flags.slipping);
    }
    let slid = 2e-5 * 99.0 / 0.009;
    assert!((last.delta_phi - slid).abs() < 1e4 * eps(), "{last:?}");
    assert!((last.psi - first.psi).abs() < 1e3 * eps());
    // The shear force pushes the object along the finger's motion (+x): F_phi along
    // y_C = (-n) turned +90 deg = +x for the top face.
    assert!(last.f_phi > 0.0 && last.force.x > 0.0);
}

#[test]
fn fixed_finger_on_a_turning_object_advances_phi_by_one_plus_h_over_r_a() {
    // The rolling law in a simulator (model crate docs), third check: the object turns about its COM under a fixed finger;
    // d phi / d theta = 1 + h / r_a with h = HY = 30 mm. The object is a kinematic body here,
    // turned by 1e-4 rad per step; the finger is the kinematic one of the rig, held still.
    let finger = facing_down(FRAC_PI_2).build();
    let mut rig = Rig::new(
        RigidBodyBuilder::kinematic_position_based(),
        above_top(0.0, 1.0, 0.0),
        finger,
    );
    // Kinematic against kinematic: not a pair for Rapier's default collision types.
    rig.world.colliders[rig.finger].set_active_collision_types(ActiveCollisionTypes::all());
    rig.step();
    let mut prev = rig.report().unwrap();
    let dtheta = 1e-4;
    for k in 1..=20 {
        rig.world.bodies[rig.object_body]
            .set_next_kinematic_position(Pose::new(Vector::ZERO, real(dtheta * k as f64)));
        rig.step();
        let c = rig.report().unwrap();
        if k >= 2 {
            // The ratio of finite steps differs from the derivative by O(dtheta); the f32
            // positions make phi good to ~1e-6 rad, i.e. 1e-2 of a 1e-4 rad step.
            let ratio = (c.phi - prev.phi) / dtheta;
            let want = 1.0 + 30.0 / (0.5 * (c.r_a + prev.r_a));
            let tol = if eps() > 1e-10 { 5e-2 } else { 1e-4 };
            assert!(
                (ratio - want).abs() < tol * want,
                "step {k}: {ratio} vs {want}"
            );
            assert!((c.psi - prev.psi - dtheta).abs() < tol * dtheta);
        }
        prev = c;
    }
}

#[test]
fn reaching_the_fingertip_base_is_flagged_and_finite() {
    // Slide a finger (no turning) along the face until phi passes pi: phi grows by dx / r_a
    // from pi/2, so 14.1 mm at r_a = 9 mm take it to pi. Within BASE_MARGIN of the base
    // the shear law is evaluated at the margin; every number stays finite.
    for sign in [1.0, -1.0] {
        let finger = facing_down(FRAC_PI_2).build();
        let mut rig = Rig::new(resting(), above_top(0.0, 1.0, 0.0), finger);
        rig.step();
        let mut flagged = 0;
        for k in 1..=400 {
            let c = rig
                .drive(above_top(real(sign * 4e-5 * k as f64), 1.0, 0.0))
                .unwrap();
            assert_report_finite(&c);
            let margin = softgrasp_model::fingertip::BASE_MARGIN;
            let past = c.phi <= margin || c.phi >= PI - margin;
            assert_eq!(c.flags.at_base, past, "{c:?}");
            flagged += past as usize;
        }
        // 400 * 0.04 mm = 16 mm: phi = pi/2 + sign * 1.77 rad, past the base for the last
        // ~45 steps.
        assert!(flagged > 20, "{flagged}");
    }
}

#[test]
fn deep_penetration_is_flagged_and_finite() {
    // Finger centres inside the object, on its surface, and just outside it (r_a < 1 % r).
    for (x, y) in [
        (0.0, HY - 0.004),
        (0.0, 0.0),
        (HX - 0.001, HY - 0.002),
        (0.0, HY),
        (HX, HY),
        (0.0, HY + 0.00005),
    ] {
        let finger = facing_down(FRAC_PI_2).initial_shear(0.1).build();
        let mut rig = Rig::new(
            RigidBodyBuilder::dynamic().locked_axes(LockedAxes::TRANSLATION_LOCKED),
            Pose::new(Vector::new(x, y), 0.0),
            finger,
        );
        rig.step();
        let c = rig.report().expect("in contact");
        assert!(c.flags.deep_penetration, "({x}, {y}): {c:?}");
        assert_eq!(c.f_phi, 0.0, "only the radial force acts");
        assert!(c.f_r > 0.0 && c.r_a <= 0.1);
        assert_report_finite(&c);
        for _ in 0..20 {
            rig.step();
            for c in rig.soft.reports() {
                assert_report_finite(c);
            }
            assert_bodies_finite(&rig.world);
        }
    }
}

#[test]
fn kinematic_finger_through_the_object_and_back_never_makes_nan() {
    // A sheared finger pushed right through a free object along a line through its COM and
    // off-centre, then back: the contact runs through edges, vertices, deep penetration, the
    // centre itself, and loss of contact. Nothing may turn NaN.
    for (y, body) in [
        (
            0.0,
            RigidBodyBuilder::dynamic().locked_axes(LockedAxes::TRANSLATION_LOCKED),
        ),
        (0.0, RigidBodyBuilder::dynamic()),
        (
            HY,
            RigidBodyBuilder::dynamic().locked_axes(LockedAxes::TRANSLATION_LOCKED),
        ),
        (0.012, resting()),
    ] {
        let finger = SoftFingerBuilder::stiffness_of(Fingertip::PAPER)
            .initial_shear(0.2)
            .friction(0.8)
            .radial_damping(1e-3)
            .build();
        let start = -HX - 0.02;
        let mut rig = Rig::new(body, Pose::new(Vector::new(start, y), 0.0), finger);
        let n = 400;
        let mut touched = 0;
        for k in 0..=2 * n {
            // Out to +0.07 m and back, 0.35 mm per step.
            let t = if k <= n { k } else { 2 * n - k } as f64 / n as f64;
            let x = wide(start) + t * 2.0 * (wide(HX) + 0.02);
            rig.drive(Pose::new(Vector::new(real(x), y), real(t)));
            touched += !rig.soft.reports().is_empty() as usize;
            for c in rig.soft.reports() {
                assert_report_finite(c);
            }
            assert_bodies_finite(&rig.world);
        }
        assert!(touched > 10);
    }
}
