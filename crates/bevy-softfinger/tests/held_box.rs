//! The held box at 60 Hz with bevy_rapier's own step rests where the plain
//! Rapier plugin rests it, in metres and in pixels.

mod support;

use support::*;

/// Two seconds at 60 Hz.
const FRAMES: usize = 120;

/// Distance \[mm\] and angle difference \[deg\] of two poses in metres.
fn apart(a: (f64, f64, f64), b: (f64, f64, f64)) -> (f64, f64) {
    (
        ((a.0 - b.0) * 1e3).hypot((a.1 - b.1) * 1e3),
        (a.2 - b.2).to_degrees(),
    )
}

#[test]
fn the_held_box_rests_where_the_plain_rapier_plugin_rests_it() {
    let mut s = scene();
    let mut plain = Plain::new();
    for frame in 1..=FRAMES {
        s.app.update();
        plain.step();
        assert_eq!(contacts(&s.app).len(), 2, "frame {frame}: held");
    }
    let (ours, theirs) = (body_pose(&mut s.app, s.object), plain.pose());
    let (d_mm, d_deg) = apart(ours, theirs);
    eprintln!("bevy {ours:?}, plain {theirs:?}: {d_mm:e} mm, {d_deg:e} deg");
    assert!(
        d_mm < 0.05 && d_deg.abs() < 0.01,
        "bevy {ours:?} against plain {theirs:?}"
    );
    // The box sagged under its weight (0.67 mm): the comparison is of a
    // loaded grasp, not of a box that never moved.
    assert!(theirs.1 < -0.6e-3, "plain {theirs:?}");
    // The same forces: the reports carry N.
    let ours: f64 = contacts(&s.app).iter().map(|c| c.report.f_r).sum();
    let theirs: f64 = plain.soft.reports().iter().map(|r| r.f_r).sum();
    assert!(
        (ours - theirs).abs() < 1e-3 * theirs,
        "F_r {ours} N, {theirs} N"
    );
}

#[test]
fn a_world_in_pixels_holds_the_box_where_a_world_in_metres_does() {
    const PX: f32 = 100.0;
    let mut app = app_with::<()>(PX);
    let (object, _) = spawn_grasp(&mut app, PX);
    let mut plain = Plain::new();
    for frame in 1..=FRAMES {
        app.update();
        plain.step();
        assert_eq!(contacts(&app).len(), 2, "frame {frame}: held");
    }
    let px = body_pose(&mut app, object);
    let metres = (px.0 / f64::from(PX), px.1 / f64::from(PX), px.2);
    let (d_mm, d_deg) = apart(metres, plain.pose());
    eprintln!(
        "pixels {metres:?} m, metres {:?}: {d_mm:e} mm, {d_deg:e} deg",
        plain.pose()
    );
    assert!(
        d_mm < 0.05 && d_deg.abs() < 0.01,
        "pixels {metres:?} against {:?}",
        plain.pose()
    );
    // The model's quantities stay in mm and N; the world force is in px.
    for (c, r) in contacts(&app).iter().zip(plain.soft.reports()) {
        assert!(
            (c.report.delta_r - r.delta_r).abs() < 1e-3 * r.delta_r,
            "{c:?} {r:?}"
        );
        assert!((c.report.f_r - r.f_r).abs() < 1e-3 * r.f_r, "{c:?} {r:?}");
        let (fx, rx) = (f64::from(c.report.force.x), f64::from(r.force.x));
        assert!(
            (fx - f64::from(PX) * rx).abs() < 1e-3 * f64::from(PX) * rx.abs(),
            "{fx} {rx}"
        );
    }
}

/// The worst distance \[mm\] and angle \[deg\] over two seconds between the
/// box in the scene with bevy_rapier's timestep `mode`, frames of `frame` s,
/// and the plain box stepped once a frame by `frame`.
fn worst_apart(mode: bevy_rapier2d::prelude::TimestepMode, frame: f32) -> (f64, f64) {
    use bevy::time::TimeUpdateStrategy;
    use bevy_rapier2d::prelude::TimestepMode;
    let mut s = scene();
    s.app.insert_resource(mode);
    s.app.insert_resource(TimeUpdateStrategy::ManualDuration(
        std::time::Duration::from_secs_f32(frame),
    ));
    let mut plain = Plain::new();
    plain.world.integration_parameters.dt = frame;
    let (mut mm, mut deg) = (0.0f64, 0.0f64);
    let frames = (2.0 / frame).round() as usize + 1;
    for f in 1..=frames {
        s.app.update();
        // Bevy's first frame lasts no time: only a fixed mode steps in it.
        if f > 1 || matches!(mode, TimestepMode::Fixed { .. }) {
            plain.step();
            assert_eq!(contacts(&s.app).len(), 2, "{mode:?}, frame {f}: held");
        }
        let (d_mm, d_deg) = apart(body_pose(&mut s.app, s.object), plain.pose());
        mm = mm.max(d_mm);
        deg = deg.max(d_deg.abs());
    }
    (mm, deg)
}

#[test]
fn several_rapier_steps_a_frame_move_the_box_as_one_step_of_the_frame() {
    // bevy_rapier's substeps, and an interpolated catch-up of two steps a
    // frame, take the plugin's step of the whole frame: the box follows the
    // plain box stepped once a frame by the frame's time. Measured: under
    // 1e-4 mm all along. A soft load handed over for one substep and
    // held over all of them is off by 0.44 mm at 4 substeps and by metres
    // at 12.
    use bevy_rapier2d::prelude::TimestepMode;
    let modes = [
        (
            TimestepMode::Fixed {
                dt: SIXTY_HZ,
                substeps: 4,
            },
            SIXTY_HZ,
        ),
        (
            TimestepMode::Fixed {
                dt: SIXTY_HZ,
                substeps: 12,
            },
            SIXTY_HZ,
        ),
        (
            TimestepMode::Variable {
                max_dt: SIXTY_HZ,
                time_scale: 1.0,
                substeps: 3,
            },
            SIXTY_HZ,
        ),
        (
            TimestepMode::Interpolated {
                dt: SIXTY_HZ,
                time_scale: 1.0,
                substeps: 1,
            },
            2.0 * SIXTY_HZ,
        ),
    ];
    for (mode, frame) in modes {
        let (mm, deg) = worst_apart(mode, frame);
        eprintln!("{mode:?}: at most {mm:e} mm, {deg:e} deg from the plain box");
        assert!(mm < 0.05 && deg < 0.01, "{mode:?}: {mm} mm, {deg} deg");
    }
}

#[test]
fn a_shaking_grip_carries_the_box_as_in_the_plain_world() {
    // The kinematic fingers shake the box side to side, ±10 mm at 2 Hz, the
    // amplitude ramped up over half a second; bevy_rapier's kinematic sync
    // and the plain world's kinematic targets move them alike. Measured: the
    // two boxes agree bit for bit, and neither loses a contact. (At ±20 mm
    // both lose one for 3 frames: the 60 Hz implicit step lets the box lag
    // its grip by about the grip's speed times dt, here 4 mm against a 2 mm
    // press.)
    use rapier_softfinger::rapier::prelude as rp;
    let mut s = scene();
    let mut plain = Plain::new();
    let jaws: Vec<rp::RigidBodyHandle> = plain
        .world
        .bodies
        .iter()
        .filter(|(_, b)| b.is_kinematic())
        .map(|(h, _)| h)
        .collect();
    let x0 = finger_x();
    let (mut worst_mm, mut worst_deg) = (0.0f64, 0.0f64);
    for frame in 0..FRAMES as u32 {
        let t = frame as f32 * SIXTY_HZ;
        let dx = 0.01 * (t / 0.5).min(1.0) * (std::f32::consts::TAU * 2.0 * t).sin();
        for (e, x) in s.fingers.iter().zip(x0) {
            let world = s.app.world_mut();
            world
                .get_mut::<bevy::prelude::Transform>(*e)
                .unwrap()
                .translation
                .x = x + dx;
        }
        for &h in &jaws {
            let b = &mut plain.world.bodies[h];
            let x = if b.translation().x > 0.0 {
                x0[0]
            } else {
                x0[1]
            };
            b.set_next_kinematic_translation(rp::Vector::new(x + dx, FINGER_Y));
        }
        s.app.update();
        plain.step();
        assert_eq!(contacts(&s.app).len(), 2, "frame {frame}: held");
        let (d_mm, d_deg) = apart(body_pose(&mut s.app, s.object), plain.pose());
        worst_mm = worst_mm.max(d_mm);
        worst_deg = worst_deg.max(d_deg.abs());
    }
    eprintln!("shaken: at most {worst_mm:e} mm, {worst_deg:e} deg from the plain box");
    assert!(
        worst_mm < 0.05 && worst_deg < 0.01,
        "{worst_mm} mm, {worst_deg} deg"
    );
    // It was shaken: the box moved with the grip.
    let (x, _, _) = plain.pose();
    assert!(x.abs() > 1e-3, "the plain box at x = {x} m");
}
