//! A two-finger gripper picks a box (100 × 120 mm, 0.3 kg) up from the floor
//! and shakes it, at 60 Hz in a headless Bevy app on bevy_rapier2d's own
//! step; prints the box's pose and the contact forces.
//!
//! Run with `cargo run -p bevy-softfinger --example pick_up`.

use bevy::prelude::*;
use bevy_rapier2d::prelude::*;
use bevy_softfinger::prelude::*;
use std::f32::consts::TAU;

/// Half extents of the box \[m\].
const HALF: Vec2 = Vec2::new(0.05, 0.06);
/// Fingertip radius \[m\].
const RADIUS: f32 = 0.010;
/// How far each fingertip ends up pressed into the box \[m\].
const PRESS: f32 = 0.002;
/// The gap \[m\] between each fingertip and the box before the grip closes.
const GAP: f32 = 0.005;
/// 60 Hz frames: closing, lifting, shaking, holding still.
const CLOSE: u32 = 30;
const LIFT: u32 = 90;
const SHAKE: u32 = 210;
const END: u32 = 240;
/// Lift height \[m\], shake amplitude \[m\] and frequency \[Hz\].
const LIFT_M: f32 = 0.10;
const SHAKE_M: f32 = 0.01;
const SHAKE_HZ: f32 = 2.0;

#[derive(Component)]
struct Jaw {
    /// +1 for the right jaw, −1 for the left.
    side: f32,
}

#[derive(Resource)]
struct BoxEntity(Entity);

fn main() {
    let mut app = App::new();
    app.add_plugins((
        MinimalPlugins,
        TransformPlugin,
        RapierPhysicsPlugin::<NoUserData>::default(),
        SoftFingerPlugin::<NoUserData>::default(),
    ))
    // One Rapier step of 1/60 s a frame, whatever the wall clock does.
    .insert_resource(TimestepMode::Fixed {
        dt: 1.0 / 60.0,
        substeps: 1,
    })
    .add_systems(Startup, setup)
    .add_systems(Update, drive_gripper)
    .add_systems(PostUpdate, report.after(PhysicsSet::Writeback));
    for _ in 0..=END {
        app.update();
    }
}

fn setup(mut commands: Commands) {
    // The floor's top is the box's bottom.
    commands.spawn((
        Transform::from_xyz(0.0, -HALF.y - 0.05, 0.0),
        RigidBody::Fixed,
        Collider::cuboid(1.0, 0.05),
    ));
    let object = commands
        .spawn((
            Transform::default(),
            RigidBody::Dynamic,
            Collider::cuboid(HALF.x, HALF.y),
            // 25 kg/m² over 0.012 m²: 0.3 kg.
            ColliderMassProperties::Density(25.0),
            SoftObject,
        ))
        .id();
    commands.insert_resource(BoxEntity(object));
    for side in [1.0f32, -1.0] {
        commands.spawn((
            Transform::from_xyz(side * jaw_x(0), 0.0, 0.0),
            RigidBody::KinematicPositionBased,
            Collider::ball(RADIUS),
            // Each fingertip points at the box: the right one along −x (π).
            SoftFinger::paper().pointing(if side > 0.0 {
                std::f64::consts::PI
            } else {
                0.0
            }),
            Jaw { side },
        ));
    }
}

/// The distance \[m\] of a jaw's centre from the gripper's axis at `frame`.
fn jaw_x(frame: u32) -> f32 {
    let open = HALF.x + RADIUS + GAP;
    let closed = HALF.x + RADIUS - PRESS;
    let t = (frame.min(CLOSE) as f32) / CLOSE as f32;
    open + (closed - open) * t
}

/// The gripper's offset \[m\] at `frame`: up during the lift, side to side
/// during the shake.
fn gripper_offset(frame: u32) -> Vec2 {
    let lift = LIFT_M * ((frame.saturating_sub(CLOSE)) as f32 / (LIFT - CLOSE) as f32).min(1.0);
    let shake = if (LIFT..SHAKE).contains(&frame) {
        // The amplitude ramps up over the first and down over the last
        // half second: a jaw that jumped to full speed would leave its 2 mm
        // press within a frame.
        let (t, left) = ((frame - LIFT) as f32 / 60.0, (SHAKE - frame) as f32 / 60.0);
        let ramp = (t / 0.5).min(left / 0.5).min(1.0);
        SHAKE_M * ramp * (TAU * SHAKE_HZ * t).sin()
    } else {
        0.0
    };
    Vec2::new(shake, lift)
}

/// Moves the kinematic jaws: bevy_rapier turns their transforms into the
/// bodies' next kinematic positions.
fn drive_gripper(
    frames: Res<bevy::diagnostic::FrameCount>,
    mut jaws: Query<(&Jaw, &mut Transform)>,
) {
    let frame = frames.0;
    let offset = gripper_offset(frame);
    for (jaw, mut t) in &mut jaws {
        t.translation.x = offset.x + jaw.side * jaw_x(frame);
        t.translation.y = offset.y;
    }
}

fn report(
    frames: Res<bevy::diagnostic::FrameCount>,
    object: Res<BoxEntity>,
    poses: Query<&Transform>,
    contacts: Res<SoftContacts>,
    mut events: MessageReader<SoftContactEvent>,
) {
    for e in events.read() {
        println!("frame {:3}: {e:?}", frames.0);
    }
    if !frames.0.is_multiple_of(15) {
        return;
    }
    let Ok(t) = poses.get(object.0) else {
        return;
    };
    let angle = t.rotation.to_euler(EulerRot::ZYX).0;
    let forces: Vec<String> = contacts
        .contacts
        .iter()
        .map(|c| {
            format!(
                "F_r {:.2} N, F_phi {:+.2} N, delta_r {:.3} mm",
                c.report.f_r, c.report.f_phi, c.report.delta_r
            )
        })
        .collect();
    println!(
        "frame {:3}  t {:.2} s  box x {:+7.2} mm  y {:+7.2} mm  angle {:+.3} deg  [{}]",
        frames.0,
        frames.0 as f32 / 60.0,
        t.translation.x * 1e3,
        t.translation.y * 1e3,
        angle.to_degrees(),
        forces.join("; ")
    );
}
