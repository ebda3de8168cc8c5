//! The gripper of `softgrasp demo gripper`: a parallel-jaw gripper in
//! Rapier picks a box off the ground, grasping it below its centre of mass,
//! and takes a torque impulse; once with the plugin's soft fingertips and
//! once with Rapier's rigid discs.
//!
//! The scene (metres, kg, s; gravity 9.81 m/s² along −y):
//!
//! - the ground, a fixed slab whose top is y = 0;
//! - the box of the paper's example 1 (100 mm × 120 mm, 0.3 kg, uniform),
//!   dynamic and free (no locked axes), resting on the ground;
//! - the palm, a kinematic body that rises by `lift_mm` once the jaws have
//!   closed;
//! - two jaws, dynamic bodies on prismatic joints along x of the palm, each
//!   driven by a force-controlled motor: a velocity motor toward the box
//!   whose force is capped at `grip_n`, so that once the jaw stops on the box
//!   it presses with that force. Each jaw carries a fingertip disc of radius
//!   10 mm at the contact height; its drawn finger bar is a sensor and
//!   touches nothing.
//!
//! Soft: the disc is a [`rapier_softfinger`] fingertip (the paper's, r =
//! 10 mm, k_r = 0.377, k_φ = 0.166 N/mm²), half disc pointing at the box,
//! Coulomb limit μ and a little radial damping. Rigid: the disc is an
//! ordinary Rapier ball collider with friction μ.

use crate::chart::{
    Curve, Drawing, HEIGHT, LineChart, PlotError, RADIAL, SHEAR, Shape, WEIGHT, drawing_svg,
    fingertip_shapes, line_chart_svg,
};
use crate::units::{f, real, vec2_mm};
use plotters::style::{Color, RGBColor};
use rapier_softfinger::prelude::*;
use rapier_softfinger::rapier::prelude::*;
use softgrasp_model::error::show;
use softgrasp_model::{InputError, Vec2};
use std::f64::consts::PI;

/// Box half width \[m\] (100 mm wide).
pub const BOX_HX: f64 = 0.05;
/// Box half height \[m\] (120 mm tall).
pub const BOX_HY: f64 = 0.06;
/// Box mass \[kg\].
pub const BOX_MASS: f64 = 0.3;
/// Fingertip radius \[m\].
pub const TIP_R: f64 = 0.010;
/// Jaw mass \[kg\].
pub const JAW_MASS: f64 = 0.05;
/// Palm height above the ground at the start \[m\].
pub const PALM_Y: f64 = 0.2;
/// How far each jaw starts outside contact \[m\].
pub const OPEN_GAP: f64 = 0.012;
/// Largest step \[s\]: 1/60 s (a game's 60 Hz), rounded up to the digits
/// the error message prints, so that 1/60 typed in full or as printed passes.
pub const DT_MAX_S: f64 = 0.016_666_7;
/// The game step the demo compares with its fine step \[s\] (60 Hz).
pub const GAME_DT_S: f64 = 1.0 / 60.0;

/// Checks a step `dt` \[s\] given with `flag`: in (0, [`DT_MAX_S`]].
pub fn check_dt(flag: &str, dt: f64) -> Result<(), InputError> {
    if dt.is_finite() && dt > 0.0 && dt <= DT_MAX_S {
        Ok(())
    } else {
        Err(InputError::new(
            flag,
            show(dt),
            format!(
                "must be in (0, {}] s (at most 1/60 s, 60 Hz)",
                show(DT_MAX_S)
            ),
        ))
    }
}

/// The settings of one run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GripperOptions {
    /// Soft fingertips (the plugin) or Rapier's rigid discs.
    pub soft: bool,
    /// Step \[s\], in (0, [`DT_MAX_S`]].
    pub dt: f64,
    /// Contact height relative to the box's COM \[mm\]; < 0 is below it.
    pub l_mm: f64,
    /// Motor force cap of each jaw \[N\].
    pub grip_n: f64,
    /// Friction coefficient of the fingertips (both kinds).
    pub mu: f64,
    /// Radial damping of the soft fingertips \[N·s/mm\].
    pub radial_damping: f64,
    /// Time the jaws have to close before the lift \[s\].
    pub t_close: f64,
    /// Lift height \[mm\].
    pub lift_mm: f64,
    /// Duration of the lift \[s\].
    pub t_lift: f64,
    /// Hold before the impulse \[s\].
    pub t_hold: f64,
    /// Torque impulse on the box \[N·m·s\] (counter-clockwise > 0).
    pub impulse: f64,
    /// Time observed after the impulse \[s\].
    pub t_after: f64,
}

impl Default for GripperOptions {
    fn default() -> Self {
        Self {
            soft: true,
            dt: 2.5e-4,
            l_mm: -30.0,
            grip_n: 5.0,
            mu: 1.0,
            radial_damping: 0.005,
            t_close: 0.3,
            lift_mm: 50.0,
            t_lift: 0.4,
            t_hold: 0.3,
            impulse: 1.5e-3,
            t_after: 0.6,
        }
    }
}

impl GripperOptions {
    /// When the impulse is applied \[s\].
    #[must_use]
    pub fn t_kick(&self) -> f64 {
        self.t_close + self.t_lift + self.t_hold
    }

    /// The whole run \[s\].
    #[must_use]
    pub fn duration(&self) -> f64 {
        self.t_kick() + self.t_after
    }

    /// Checks every setting; the error names the option.
    pub fn validate(&self) -> Result<(), InputError> {
        let pos = |flag: &str, x: f64, max: f64, unit: &str| -> Result<(), InputError> {
            if x.is_finite() && x > 0.0 && x <= max {
                Ok(())
            } else {
                Err(InputError::new(
                    flag,
                    show(x),
                    format!("must be in (0, {}] {unit}", show(max)),
                ))
            }
        };
        check_dt("--dt", self.dt)?;
        pos("--grip", self.grip_n, 100.0, "N")?;
        pos("--lift-mm", self.lift_mm, 500.0, "mm")?;
        pos("--t-close", self.t_close, 10.0, "s")?;
        pos("--t-lift", self.t_lift, 10.0, "s")?;
        pos("--t-hold", self.t_hold, 10.0, "s")?;
        pos("--t-after", self.t_after, 10.0, "s")?;
        let max_l = BOX_HY * 1000.0 - TIP_R * 1000.0;
        if !(self.l_mm.is_finite() && self.l_mm.abs() <= max_l) {
            return Err(InputError::new(
                "--l-mm",
                show(self.l_mm),
                format!(
                    "must be in [-{}, {}] mm (the fingertip stays on the face)",
                    show(max_l),
                    show(max_l)
                ),
            ));
        }
        if !(self.mu.is_finite() && self.mu >= 0.0 && self.mu <= 10.0) {
            return Err(InputError::new("--mu", show(self.mu), "must be in [0, 10]"));
        }
        if !(self.impulse.is_finite() && self.impulse.abs() <= 0.1) {
            return Err(InputError::new(
                "--impulse",
                show(self.impulse),
                "must be in [-0.1, 0.1] N*m*s",
            ));
        }
        if !(self.radial_damping.is_finite() && self.radial_damping >= 0.0) {
            return Err(InputError::new(
                "radial_damping",
                show(self.radial_damping),
                "must be a finite number >= 0 N*s/mm",
            ));
        }
        Ok(())
    }
}

/// The gripper world and its handles.
pub struct Gripper {
    /// The world.
    pub world: PhysicsWorld,
    /// The soft contacts (empty for rigid discs).
    pub soft: SoftFingerPipeline,
    /// The box.
    pub object: RigidBodyHandle,
    /// The box's collider.
    pub object_collider: ColliderHandle,
    /// The ground's collider.
    pub ground: ColliderHandle,
    /// The palm.
    pub palm: RigidBodyHandle,
    /// The jaws: body, fingertip collider, bar collider; right jaw first.
    pub jaws: Vec<(RigidBodyHandle, ColliderHandle, ColliderHandle)>,
    /// The settings.
    pub options: GripperOptions,
    /// Simulated time \[s\].
    pub t: f64,
    kicked: bool,
}

fn v(x: f64, y: f64) -> Vector {
    Vector::new(real(x), real(y))
}

impl Gripper {
    /// Builds the scene.
    pub fn new(options: GripperOptions) -> Result<Self, InputError> {
        options.validate()?;
        let mut world = PhysicsWorld::new();
        world.gravity = v(0.0, -9.81);
        world.integration_parameters.dt = real(options.dt);
        let gb = world
            .bodies
            .insert(RigidBodyBuilder::fixed().translation(v(0.0, -0.02)));
        let ground = world.colliders.insert_with_parent(
            ColliderBuilder::cuboid(real(0.4), real(0.02)).friction(real(0.5)),
            gb,
            &mut world.bodies,
        );
        let object = world
            .bodies
            .insert(RigidBodyBuilder::dynamic().translation(v(0.0, BOX_HY)));
        let object_collider = world.colliders.insert_with_parent(
            ColliderBuilder::cuboid(real(BOX_HX), real(BOX_HY))
                .mass(real(BOX_MASS))
                .friction(real(options.mu)),
            object,
            &mut world.bodies,
        );
        let palm = world
            .bodies
            .insert(RigidBodyBuilder::kinematic_position_based().translation(v(0.0, PALM_Y)));
        // The jaws are dynamic fingers held by joints and motors, which the
        // implicit stiff step cannot see (it would solve each jaw as a free
        // 0.05 kg body); the plugin's default splits the stiff steps of a
        // world with a jointed finger instead, which keeps the law exact at a
        // game step.
        let mut soft = SoftFingerPipeline::new();
        if options.soft {
            soft.insert_object(object_collider, &mut world.colliders)
                .map_err(|e| InputError::new("gripper", "", e.to_string()))?;
        }
        let tip_y = BOX_HY + options.l_mm * 1e-3;
        let mut jaws = Vec::new();
        for side in [1.0f64, -1.0] {
            jaws.push(insert_jaw(
                &mut world, &mut soft, palm, side, tip_y, &options,
            )?);
        }
        Ok(Self {
            world,
            soft,
            object,
            object_collider,
            ground,
            palm,
            jaws,
            options,
            t: 0.0,
            kicked: false,
        })
    }

    /// Palm height above its start \[m\] at time `t` \[s\]: a smooth
    /// (cosine) rise of `lift_mm` over `t_lift` after `t_close`.
    #[must_use]
    pub fn lift_at(&self, t: f64) -> f64 {
        let o = &self.options;
        let u = ((t - o.t_close) / o.t_lift).clamp(0.0, 1.0);
        o.lift_mm * 1e-3 * 0.5 * (1.0 - (PI * u).cos())
    }

    /// One step: moves the palm, applies the impulse when due, steps the
    /// world (with the soft contacts for soft fingertips).
    pub fn step(&mut self) {
        let dt = self.options.dt;
        let y = PALM_Y + self.lift_at(self.t + dt);
        self.world.bodies[self.palm].set_next_kinematic_translation(v(0.0, y));
        if !self.kicked && self.t + 0.5 * dt >= self.options.t_kick() {
            self.world.bodies[self.object].apply_torque_impulse(real(self.options.impulse), true);
            self.kicked = true;
        }
        if self.options.soft {
            self.soft.step_world(&mut self.world, &(), &());
        } else {
            self.world.step();
        }
        self.t += dt;
    }

    /// The box's rotation θ \[rad\].
    #[must_use]
    pub fn theta(&self) -> f64 {
        f(self.world.bodies[self.object].rotation().angle())
    }

    /// The box's COM height above the ground \[mm\].
    #[must_use]
    pub fn box_y_mm(&self) -> f64 {
        f(self.world.bodies[self.object].translation().y) * 1000.0
    }

    /// The drawing of the scene now.
    #[must_use]
    pub fn drawing(&self, title: &str) -> Drawing {
        let mut d = Drawing {
            title: title.to_string(),
            view: Some(((-110.0, 110.0), (-15.0, 275.0))),
            ..Drawing::default()
        };
        d.shapes.push(Shape::Polygon {
            points: rect(&self.world.colliders[self.ground]),
            fill: RGBColor(150, 130, 110).mix(0.6),
            stroke: RGBColor(90, 70, 50),
        });
        d.shapes.push(Shape::Polygon {
            points: rect(&self.world.colliders[self.object_collider]),
            fill: RGBColor(200, 215, 235).mix(0.9),
            stroke: RGBColor(40, 60, 100),
        });
        d.shapes.push(self.palm_shape());
        for k in 0..self.jaws.len() {
            self.draw_jaw(&mut d, k);
        }
        let com = vec2_mm(self.world.bodies[self.object].translation());
        let w = BOX_MASS * 9.81;
        d.shapes.push(Shape::Arrow {
            from: (com.x, com.y),
            to: (com.x, com.y - w * MM_PER_N),
            color: WEIGHT,
        });
        d.legend = if self.options.soft {
            vec![
                (RADIAL, "F_r [N] (1 N = 4 mm)".into()),
                (SHEAR, "F_φ [N]".into()),
                (WEIGHT, "m g = 2.94 N".into()),
            ]
        } else {
            vec![
                (RADIAL, "normal force [N] (1 N = 4 mm)".into()),
                (WEIGHT, "m g = 2.94 N".into()),
            ]
        };
        d
    }

    /// The palm: a bar over both jaws, 25 mm beyond each.
    fn palm_shape(&self) -> Shape {
        let palm = vec2_mm(self.world.bodies[self.palm].translation());
        let jx: Vec<f64> = self
            .jaws
            .iter()
            .map(|j| vec2_mm(self.world.bodies[j.0].translation()).x)
            .collect();
        let (x0, x1) = (jx[1] - 25.0, jx[0] + 25.0);
        Shape::Polygon {
            points: vec![
                (x0, palm.y),
                (x1, palm.y),
                (x1, palm.y + 12.0),
                (x0, palm.y + 12.0),
            ],
            fill: RGBColor(110, 110, 120).mix(0.9),
            stroke: RGBColor(40, 40, 50),
        }
    }

    /// Jaw `k`: its bar, and its fingertip with the contact force.
    fn draw_jaw(&self, d: &mut Drawing, k: usize) {
        let (body, tip, bar) = self.jaws[k];
        d.shapes.push(Shape::Polygon {
            points: rect(&self.world.colliders[bar]),
            fill: RGBColor(110, 110, 120).mix(0.9),
            stroke: RGBColor(40, 40, 50),
        });
        let centre = vec2_mm(self.world.colliders[tip].position().translation);
        if self.options.soft {
            let frame = f(self.world.bodies[body].rotation().angle())
                + if k == 0 { PI / 2.0 } else { -PI / 2.0 };
            let contact = self
                .soft
                .report(tip, self.object_collider)
                .map(|r| (vec2_mm(r.point), r.f_r, r.f_phi));
            d.shapes
                .extend(fingertip_shapes(centre, 10.0, frame, contact, MM_PER_N));
        } else {
            self.draw_rigid_tip(d, tip, centre);
        }
    }

    /// A rigid disc and the force of Rapier's contact on it, from the
    /// contact pair's impulse over the step.
    fn draw_rigid_tip(&self, d: &mut Drawing, tip: ColliderHandle, centre: Vec2) {
        let circle: Vec<(f64, f64)> = (0..48)
            .map(|i| {
                let p = centre + Vec2::from_angle(PI * i as f64 / 24.0) * 10.0;
                (p.x, p.y)
            })
            .collect();
        d.shapes.push(Shape::Polygon {
            points: circle,
            fill: RGBColor(160, 160, 170).mix(0.9),
            stroke: RGBColor(40, 40, 50),
        });
        if let Some(pair) = self
            .world
            .narrow_phase
            .contact_pair(tip, self.object_collider)
        {
            let imp = pair.total_impulse();
            let sign = if pair.collider1 == tip { 1.0 } else { -1.0 };
            let force = Vec2::new(f(imp.x), f(imp.y)) * (sign / self.options.dt);
            let n = force.norm();
            if n > 1e-6 {
                let u = force * (1.0 / n);
                let p = centre + u * 10.0;
                d.shapes.push(Shape::Arrow {
                    from: (p.x, p.y),
                    to: (p.x + force.x * MM_PER_N, p.y + force.y * MM_PER_N),
                    color: RADIAL,
                });
            }
        }
    }
}

/// Inserts the jaw on `side` (1 right, −1 left of the box): its body on a
/// motorised prismatic joint of the palm, its fingertip disc at `tip_y`
/// \[m\] (a soft finger when the run is soft) and its bar, a sensor.
fn insert_jaw(
    world: &mut PhysicsWorld,
    soft: &mut SoftFingerPipeline,
    palm: RigidBodyHandle,
    side: f64,
    tip_y: f64,
    options: &GripperOptions,
) -> Result<(RigidBodyHandle, ColliderHandle, ColliderHandle), InputError> {
    let x = side * (BOX_HX + TIP_R + OPEN_GAP);
    let body = world.bodies.insert(
        RigidBodyBuilder::dynamic()
            .translation(v(x, tip_y))
            .additional_mass_properties(MassProperties::new(
                Vector::ZERO,
                real(JAW_MASS),
                real(JAW_MASS * 1e-4),
            ))
            .can_sleep(false),
    );
    let tip = world.colliders.insert_with_parent(
        ColliderBuilder::ball(real(TIP_R))
            .density(0.0)
            .friction(real(options.mu)),
        body,
        &mut world.bodies,
    );
    let bar_h = 0.5 * (PALM_Y - tip_y);
    let bar = world.colliders.insert_with_parent(
        ColliderBuilder::cuboid(real(0.004), real(bar_h))
            .translation(v(side * (TIP_R + 0.004), bar_h))
            .density(0.0)
            .sensor(true),
        body,
        &mut world.bodies,
    );
    world.bodies[body].recompute_mass_properties_from_colliders(&world.colliders);
    let joint = PrismaticJointBuilder::new(Vector::X)
        .local_anchor1(v(x, tip_y - PALM_Y))
        .local_anchor2(Vector::ZERO)
        .limits([real(-0.06), real(0.06)])
        .motor_model(MotorModel::ForceBased)
        .motor_velocity(real(-side * 0.15), real(200.0))
        .motor_max_force(real(options.grip_n))
        .contacts_enabled(false);
    world.impulse_joints.insert(palm, body, joint, true);
    if options.soft {
        let finger = SoftFingerBuilder::stiffness_of(softgrasp_model::Fingertip::PAPER)
            .pointing(if side > 0.0 { PI } else { 0.0 })
            .friction(options.mu)
            .radial_damping(options.radial_damping)
            .build();
        soft.insert_finger(tip, finger, &mut world.colliders)
            .map_err(|e| InputError::new("gripper", "", e.to_string()))?;
    }
    Ok((body, tip, bar))
}

/// Arrow scale of the drawings \[mm/N\].
const MM_PER_N: f64 = 4.0;

/// A cuboid collider's outline \[mm\] where it is now; empty for another
/// shape.
fn rect(co: &Collider) -> Vec<(f64, f64)> {
    let c = co.shape().as_cuboid().map(|c| c.half_extents);
    let Some(he) = c else { return vec![] };
    let p = co.position();
    [(1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0), (1.0, -1.0)]
        .iter()
        .map(|&(sx, sy)| {
            let w = p.transform_point(Vector::new(he.x * real(sx), he.y * real(sy)));
            let q = vec2_mm(w);
            (q.x, q.y)
        })
        .collect()
}

/// One sample of a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// Time \[s\].
    pub t: f64,
    /// Box rotation θ \[deg\].
    pub theta_deg: f64,
    /// Box COM height \[mm\].
    pub y_mm: f64,
    /// Palm rise \[mm\].
    pub lift_mm: f64,
}

/// The outcome of one run.
#[derive(Clone, Debug)]
pub struct GripperRun {
    /// The settings.
    pub options: GripperOptions,
    /// One sample every `every` steps.
    pub series: Vec<Sample>,
    /// θ just before the impulse \[deg\].
    pub theta_before_deg: f64,
    /// Box COM rise just before the impulse \[mm\] (the palm rose `lift_mm`).
    pub rise_before_mm: f64,
    /// Largest |θ| after the impulse \[deg\].
    pub max_theta_after_deg: f64,
    /// Mean θ over the last 0.2 s \[deg\].
    pub theta_mean_end_deg: f64,
    /// Half the peak-to-peak θ over the last 0.2 s \[deg\].
    pub amplitude_end_deg: f64,
    /// Mean period of the swing after the impulse, from crossings of the
    /// final mean \[s\]; `None` without two crossings.
    pub period_after_s: Option<f64>,
    /// Box COM rise at the end \[mm\].
    pub rise_end_mm: f64,
    /// The box is still held at the end: it rose with the palm to within
    /// 20 mm and |θ| < 30°.
    pub held: bool,
    /// SVG frames (time \[s\], document).
    pub frames: Vec<(f64, String)>,
    /// Wall-clock time of the run \[s\].
    pub wall_s: f64,
    /// Steps taken.
    pub steps: usize,
}

/// Runs the gripper; draws SVG frames at `frame_times` \[s\].
pub fn run_gripper(options: GripperOptions, frame_times: &[f64]) -> Result<GripperRun, PlotError> {
    let started = std::time::Instant::now();
    let mut g = Gripper::new(options)?;
    let o = g.options;
    let y0 = g.box_y_mm();
    let steps = (o.duration() / o.dt).round() as usize;
    let every = ((1e-3 / o.dt).round() as usize).max(1);
    let mut series = Vec::with_capacity(steps / every + 2);
    let (mut theta_before, mut rise_before, mut max_after) = (0.0, 0.0, 0.0f64);
    let mut frames = Vec::new();
    let mut next_frame = 0;
    let kind = if o.soft {
        "soft fingertips"
    } else {
        "rigid discs"
    };
    for k in 0..=steps {
        let t = g.t;
        let th = g.theta().to_degrees();
        let y = g.box_y_mm();
        if k % every == 0 {
            series.push(Sample {
                t,
                theta_deg: th,
                y_mm: y,
                lift_mm: g.lift_at(t) * 1000.0,
            });
        }
        if t < o.t_kick() {
            theta_before = th;
            rise_before = y - y0;
        } else {
            max_after = max_after.max(th.abs());
        }
        while next_frame < frame_times.len() && t + 0.5 * o.dt >= frame_times[next_frame] {
            let title = format!(
                "gripper, {kind}, contacts {} mm {} the COM: t = {:.3} s, θ = {:.2}°",
                show(o.l_mm.abs()),
                if o.l_mm < 0.0 { "below" } else { "above" },
                t,
                th
            );
            frames.push((t, drawing_svg(&g.drawing(&title), 900)?));
            next_frame += 1;
        }
        if k < steps {
            g.step();
        }
    }
    let theta_end = g.theta().to_degrees();
    let rise_end = g.box_y_mm() - y0;
    let (mean, amplitude, period_after_s) = final_swing(&series, &o);
    Ok(GripperRun {
        theta_mean_end_deg: mean,
        amplitude_end_deg: amplitude,
        period_after_s,
        options: o,
        series,
        theta_before_deg: theta_before,
        rise_before_mm: rise_before,
        max_theta_after_deg: max_after,
        rise_end_mm: rise_end,
        held: (rise_end - o.lift_mm).abs() < 20.0 && theta_end.abs() < 30.0,
        frames,
        wall_s: started.elapsed().as_secs_f64(),
        steps,
    })
}

/// The swing at the end of a run: the mean θ and half its peak-to-peak over
/// the last 0.2 s \[deg\], and the mean period after the impulse from the
/// upward crossings of that mean \[s\] (`None` without two).
fn final_swing(series: &[Sample], o: &GripperOptions) -> (f64, f64, Option<f64>) {
    let tail: Vec<f64> = series
        .iter()
        .filter(|s| s.t >= o.duration() - 0.2)
        .map(|s| s.theta_deg)
        .collect();
    let mean = tail.iter().sum::<f64>() / tail.len().max(1) as f64;
    let (lo, hi) = tail
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
    let after: Vec<&Sample> = series.iter().filter(|s| s.t > o.t_kick()).collect();
    let ups: Vec<f64> = after
        .windows(2)
        .filter(|w| w[0].theta_deg < mean && w[1].theta_deg >= mean)
        .map(|w| w[1].t)
        .collect();
    let period_after_s =
        (ups.len() >= 2).then(|| (ups[ups.len() - 1] - ups[0]) / (ups.len() - 1) as f64);
    let amplitude = if tail.is_empty() {
        0.0
    } else {
        0.5 * (hi - lo)
    };
    (mean, amplitude, period_after_s)
}

/// A step for a legend: "dt = 0.25 ms (4000 Hz)", "dt = 16.7 ms (60 Hz)";
/// the rate is given when it is a whole number of Hz.
#[must_use]
pub fn dt_label(dt_s: f64) -> String {
    let trim = |t: String| {
        if t.contains('.') {
            t.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            t
        }
    };
    let ms = trim(crate::number::sig(dt_s * 1e3, 3));
    let hz = 1.0 / dt_s;
    if (hz - hz.round()).abs() < 1e-6 * hz {
        format!("dt = {ms} ms ({} Hz)", hz.round())
    } else {
        format!("dt = {ms} ms")
    }
}

/// θ(t) of the runs on one chart (and the impulse, for orientation): solid
/// at the runs' finest step, dashed at a coarser one, each labelled with
/// its kind and step.
pub fn theta_chart_svg(runs: &[&GripperRun]) -> Result<String, PlotError> {
    let fine = runs
        .iter()
        .map(|r| r.options.dt)
        .fold(f64::INFINITY, f64::min);
    let mut curves: Vec<Curve> = runs
        .iter()
        .map(|r| {
            let coarse = r.options.dt > fine;
            let color = match (r.options.soft, coarse) {
                (true, false) => RGBColor(20, 150, 40),
                (false, false) => RGBColor(215, 30, 30),
                (true, true) => RGBColor(30, 80, 200),
                (false, true) => RGBColor(235, 135, 0),
            };
            Curve {
                label: format!(
                    "θ [deg], {}, {}",
                    if r.options.soft {
                        "soft fingertips"
                    } else {
                        "rigid discs"
                    },
                    dt_label(r.options.dt)
                ),
                color,
                width: 2,
                dashed: coarse,
                points: r.series.iter().map(|s| (s.t, s.theta_deg)).collect(),
            }
        })
        .collect();
    if let Some(r) = runs.first() {
        let kick = r.options.t_kick();
        let (lo, hi) = runs
            .iter()
            .flat_map(|r| r.series.iter().map(|s| s.theta_deg))
            .fold((0.0f64, 0.0f64), |(a, b), x| (a.min(x), b.max(x)));
        curves.push(Curve {
            label: format!("torque impulse at t = {} s", show(kick)),
            color: RGBColor(120, 120, 120),
            width: 1,
            dashed: true,
            points: vec![(kick, lo), (kick, hi)],
        });
    }
    let l = runs.first().map_or(0.0, |r| r.options.l_mm);
    line_chart_svg(
        &LineChart {
            title: format!(
                "gripper: box rotation, contacts {} mm {} the COM",
                show(l.abs()),
                if l < 0.0 { "below" } else { "above" }
            ),
            x_desc: "t [s]".into(),
            y_desc: "θ [deg]".into(),
            curves,
            zero_line: true,
            ..LineChart::default()
        },
        HEIGHT,
    )
}
