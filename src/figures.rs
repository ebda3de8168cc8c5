//! The paper's figures as SVG, as `softgrasp plot` and `softgrasp paper`
//! draw them.
//!
//! - [`moments_svg`]: M_r, M_φ, M and M_h against θ over the valid range
//!   (Figs. 8b, 10b, 12b), with the paper's scale factors stated in the
//!   legend, and the torque the Rapier plugin applies in a quasi-static
//!   sweep as markers on M(θ).
//! - [`forces_svg`]: F_r,i and F_φ,i against θ (Figs. 9 and 11).
//! - [`scene_svg`]: the object, the half-disc fingertips with their
//!   deformation and the force arrows to scale (Figs. 8a, 10a, 12a), read
//!   from the Rapier world the simulator builds for the scene.
//! - [`release_svg`]: θ and the torque against t after the object is
//!   released with an angular velocity, from the simulator's release run.
//!
//! Where the valid range ends at a fingertip base (φ → 0 or 180°), F_φ and
//! M_φ grow without bound; the moment and force charts then show the y
//! range of the curves' middle half of θ widened by its span on each side,
//! and say on the figure where the curves leave it ([`RangeOptions`] sets
//! θ and y by hand).
//!
//! Units: θ \[deg\], moments \[N·mm\], forces \[N\], lengths \[mm\].

use crate::chart::{
    Curve, Drawing, HEIGHT, LineChart, Markers, PALETTE, PlotError, RADIAL, SHEAR, Shape, WEIGHT,
    drawing_svg, fingertip_shapes, line_chart_svg, nice_scale, padded, pt, stacked_charts_svg,
};
use crate::number::sig;
use crate::scene_world::{SceneOptions, build_world};
use crate::simulate::{ReleaseRun, quasi_static_sweep, release};
use crate::units::{f, real, vec2_mm};
use plotters::prelude::*;
use rapier_softfinger::rapier::prelude::*;
use softgrasp_model::contact::Bound;
use softgrasp_model::{InputError, Scene, Vec2, hard};
use std::f64::consts::PI;

/// Points per curve.
pub const CURVE_POINTS: usize = 401;
/// Quasi-static sweep points drawn as markers on M(θ).
pub const MARKERS: usize = 11;

/// The scale factors the paper applies in its moment plots, (M_φ, M_h):
/// M_h × 10 in Figs. 8 and 10 (examples 1 and 2), M_φ × 100 in Fig. 12
/// (example 3); none for other scenes.
#[must_use]
pub fn paper_scales(scene: &Scene) -> (f64, f64) {
    match scene.name.as_str() {
        "example-1" | "example-2" => (1.0, 10.0),
        "example-3" => (100.0, 1.0),
        _ => (1.0, 1.0),
    }
}

/// What part of θ and of y the moment and force charts show.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RangeOptions {
    /// θ from A to B \[deg\], within the valid range (`None`: all of it).
    pub theta_deg: Option<(f64, f64)>,
    /// The y axis reaches at most ±this (`None`: chosen from the curves).
    pub y_max: Option<f64>,
}

impl RangeOptions {
    /// Checks `--y-max`.
    pub fn validate(&self) -> Result<(), InputError> {
        if let Some(y) = self.y_max {
            if !(y.is_finite() && y > 0.0) {
                return Err(InputError::new(
                    "--y-max",
                    softgrasp_model::error::show(y),
                    "must be a finite number > 0",
                ));
            }
        }
        if let Some((a, b)) = self.theta_deg {
            if !(a.is_finite() && b.is_finite() && a < b) {
                return Err(InputError::new(
                    "--theta-deg",
                    format!(
                        "{}:{}",
                        softgrasp_model::error::show(a),
                        softgrasp_model::error::show(b)
                    ),
                    "must be A:B in degrees with A < B",
                ));
            }
        }
        Ok(())
    }
}

/// The θ interval \[rad\] drawn: the valid range, cut to `--theta-deg`.
fn theta_window(scene: &Scene, range: &RangeOptions) -> Result<(f64, f64), InputError> {
    range.validate()?;
    let r = scene.grasp().valid_range();
    let (lo, hi) = (r.lo.theta, r.hi.theta);
    let Some((a, b)) = range.theta_deg else {
        return Ok((lo, hi));
    };
    let (a, b) = (a.to_radians().max(lo), b.to_radians().min(hi));
    if a >= b {
        return Err(InputError::new(
            "--theta-deg",
            format!(
                "{}:{}",
                softgrasp_model::error::show(range.theta_deg.unwrap_or_default().0),
                softgrasp_model::error::show(range.theta_deg.unwrap_or_default().1)
            ),
            format!(
                "must overlap the valid range ({}, {}) deg",
                crate::number::sig(lo.to_degrees(), 6),
                crate::number::sig(hi.to_degrees(), 6)
            ),
        ));
    }
    Ok((a, b))
}

/// θ \[rad\] sampled over the interior of the window.
fn theta_grid((lo, hi): (f64, f64), n: usize) -> Vec<f64> {
    let eps = 1e-6 * (hi - lo);
    (0..n)
        .map(|k| lo + eps + (hi - lo - 2.0 * eps) * k as f64 / (n - 1) as f64)
        .collect()
}

/// Sets the chart's y range: ±`--y-max` when given; otherwise, when the
/// curves run off (a fingertip base), the range of their middle half of θ
/// widened by its span on each side. The note says where it was cut.
fn choose_y_range(
    chart: &mut LineChart,
    scene: &Scene,
    (lo, hi): (f64, f64),
    range: &RangeOptions,
    unit: &str,
) {
    let ys = |keep: &dyn Fn(f64) -> bool| {
        chart
            .curves
            .iter()
            .flat_map(|c| c.points.iter())
            .chain(chart.markers.iter().flat_map(|m| m.points.iter()))
            .filter(|p| keep(p.0))
            .map(|p| p.1)
            .chain(std::iter::once(0.0))
            .collect::<Vec<f64>>()
    };
    let full = padded(ys(&|_| true).into_iter());
    let show = |v: f64| crate::number::sig(v, 3);
    if let Some(y) = range.y_max {
        let cut = (full.0.max(-y), full.1.min(y));
        if cut != full {
            chart.y_range = Some(cut);
            chart.note = Some(format!(
                "y axis cut at ±{} {unit} (--y-max); the curves run on beyond it",
                show(y)
            ));
        }
        return;
    }
    let (dlo, dhi) = (lo.to_degrees(), hi.to_degrees());
    let (m0, m1) = (dlo + 0.25 * (dhi - dlo), dhi - 0.25 * (dhi - dlo));
    let (c0, c1) = padded(ys(&|x| x >= m0 && x <= m1).into_iter());
    let span = c1 - c0;
    let (a, b) = (c0 - span, c1 + span);
    if full.0 >= a && full.1 <= b {
        return;
    }
    chart.y_range = Some((full.0.max(a), full.1.min(b)));
    let r = scene.grasp().valid_range();
    let base: Vec<_> = [r.lo, r.hi]
        .into_iter()
        .filter(|e| e.bound == Bound::FingertipBase && e.theta >= lo && e.theta <= hi)
        .collect();
    let at = |es: &[softgrasp_model::contact::RangeEnd]| {
        es.iter()
            .map(|e| format!("{}°", show(e.theta.to_degrees())))
            .collect::<Vec<_>>()
            .join(" and ")
    };
    let why = match base.as_slice() {
        [] => "the curves run on beyond it near the ends of θ".to_string(),
        [a, b] if a.contact != b.contact => format!(
            "F_φ → ∞ as contacts {} and {} reach their fingertip base (θ → {})",
            a.contact + 1,
            b.contact + 1,
            at(&base)
        ),
        es => format!(
            "F_φ → ∞ as contact {} reaches its fingertip base (θ → {})",
            es[0].contact + 1,
            at(es)
        ),
    };
    chart.note = Some(format!(
        "y cut to [{}, {}] {unit}: {why}",
        show(full.0.max(a)),
        show(full.1.min(b))
    ));
}

fn scale_label(name: &str, s: f64) -> String {
    if s == 1.0 {
        name.to_string()
    } else {
        format!("{name} × {}", softgrasp_model::error::show(s))
    }
}

/// Options of the figures (named for the moment plot, which has the most).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MomentOptions {
    /// Scale factor on M_φ (`None`: [`paper_scales`]).
    pub scale_m_phi: Option<f64>,
    /// Scale factor on M_h (`None`: [`paper_scales`]).
    pub scale_m_h: Option<f64>,
    /// Run the plugin's quasi-static sweep and mark its torque.
    pub simulate: bool,
    /// Step of that sweep \[s\].
    pub dt: f64,
    /// The θ and y ranges shown (moments and forces).
    pub range: RangeOptions,
    /// The run of the release figure.
    pub release: ReleaseOptions,
}

impl Default for MomentOptions {
    fn default() -> Self {
        Self {
            scale_m_phi: None,
            scale_m_h: None,
            simulate: true,
            dt: 1e-4,
            range: RangeOptions::default(),
            release: ReleaseOptions {
                omega0: 1.0,
                duration: 0.2,
                dt: 1e-4,
            },
        }
    }
}

fn check_scale(field: &str, s: f64) -> Result<f64, InputError> {
    if s.is_finite() && s > 0.0 {
        Ok(s)
    } else {
        Err(InputError::new(
            field,
            softgrasp_model::error::show(s),
            "must be a finite number > 0",
        ))
    }
}

/// The moment chart of a scene (data only; see [`moments_svg`]).
pub fn moments_chart(scene: &Scene, opt: &MomentOptions) -> Result<LineChart, InputError> {
    let (pp, ph) = paper_scales(scene);
    let s_phi = check_scale("--scale-m-phi", opt.scale_m_phi.unwrap_or(pp))?;
    let s_h = check_scale("--scale-m-h", opt.scale_m_h.unwrap_or(ph))?;
    let window = theta_window(scene, &opt.range)?;
    let g = scene.grasp();
    let hc = g.hard_contacts();
    let (mut mr, mut mphi, mut m, mut mh) = (vec![], vec![], vec![], vec![]);
    for t in theta_grid(window, CURVE_POINTS) {
        let d = t.to_degrees();
        if let Some(x) = g.moments(t) {
            mr.push((d, x.m_r));
            mphi.push((d, s_phi * x.m_phi));
            m.push((d, x.m));
        }
        mh.push((d, s_h * hard::moment(&hc, t)));
    }
    let mut markers = vec![];
    if opt.simulate {
        let ts: Vec<f64> = theta_grid(window, MARKERS)
            .iter()
            .map(|t| 0.97 * t.to_degrees())
            .collect();
        let pts = quasi_static_sweep(scene, &ts, opt.dt)?;
        markers.push(Markers {
            label: "Rapier plugin torque [N·mm]".into(),
            color: RGBColor(230, 120, 0),
            points: pts.iter().map(|p| (p.theta_deg, p.torque_sim)).collect(),
        });
    }
    let mut chart = LineChart {
        title: format!("{}: moments about the COM", scene.name),
        x_desc: "θ [deg]".into(),
        y_desc: "moment [N·mm]".into(),
        curves: vec![
            Curve {
                label: "M_r (26)".into(),
                dashed: false,
                color: RGBColor(30, 90, 220),
                width: 2,
                points: mr,
            },
            Curve {
                label: format!("{} (27)", scale_label("M_φ", s_phi)),
                dashed: false,
                color: RGBColor(215, 30, 30),
                width: 2,
                points: mphi,
            },
            Curve {
                label: "M = M_r + M_φ (25)".into(),
                dashed: false,
                color: RGBColor(20, 150, 40),
                width: 3,
                points: m,
            },
            Curve {
                label: format!("{} (6), hard finger", scale_label("M_h", s_h)),
                dashed: false,
                color: BLACK,
                width: 2,
                points: mh,
            },
        ],
        markers,
        zero_line: true,
        ..LineChart::default()
    };
    choose_y_range(&mut chart, scene, window, &opt.range, "N·mm");
    Ok(chart)
}

/// Figs. 8b, 10b, 12b for a scene: M_r, M_φ, M and M_h \[N·mm\] against θ
/// \[deg\], and the plugin's torque as markers.
pub fn moments_svg(scene: &Scene, opt: &MomentOptions) -> Result<String, PlotError> {
    line_chart_svg(&moments_chart(scene, opt)?, HEIGHT)
}

/// The force chart of a scene (data only; see [`forces_svg`]): each
/// contact in its own colour, F_r solid and F_φ dashed.
pub fn forces_chart(scene: &Scene, range: &RangeOptions) -> Result<LineChart, InputError> {
    let window = theta_window(scene, range)?;
    let g = scene.grasp();
    let n = g.contacts().len();
    let mut fr = vec![vec![]; n];
    let mut fphi = vec![vec![]; n];
    for t in theta_grid(window, CURVE_POINTS) {
        let st = g.state(t);
        for (i, c) in st.contacts.iter().enumerate() {
            fr[i].push((t.to_degrees(), c.f_r));
            if let Some(f) = c.f_phi {
                fphi[i].push((t.to_degrees(), f));
            }
        }
    }
    let mut curves = vec![];
    for (i, p) in fr.into_iter().enumerate() {
        curves.push(Curve {
            label: format!("F_r{} (13)", i + 1),
            color: PALETTE[i % PALETTE.len()],
            width: 2,
            dashed: false,
            points: p,
        });
    }
    for (i, p) in fphi.into_iter().enumerate() {
        curves.push(Curve {
            label: format!("F_φ{} (14)", i + 1),
            color: PALETTE[i % PALETTE.len()],
            width: 2,
            dashed: true,
            points: p,
        });
    }
    let mut chart = LineChart {
        title: format!("{}: contact forces", scene.name),
        x_desc: "θ [deg]".into(),
        y_desc: "force [N]".into(),
        curves,
        zero_line: true,
        ..LineChart::default()
    };
    choose_y_range(&mut chart, scene, window, range, "N");
    Ok(chart)
}

/// Figs. 9 and 11 for a scene: F_r,i and F_φ,i \[N\] against θ \[deg\].
pub fn forces_svg(scene: &Scene, range: &RangeOptions) -> Result<String, PlotError> {
    line_chart_svg(&forces_chart(scene, range)?, HEIGHT)
}

/// The release run a figure draws.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReleaseOptions {
    /// Initial angular velocity ω₀ \[rad/s\].
    pub omega0: f64,
    /// Simulated time \[s\].
    pub duration: f64,
    /// Step \[s\].
    pub dt: f64,
}

/// θ \[deg\] and the torque \[N·mm\] against t \[s\] after the object is
/// released at θ = 0 with ω₀ (translation locked): the plugin's torque and
/// M(θ(t)) of the model, with the valid range's ends as dashed lines; and
/// the run they were drawn from.
pub fn release_charts(
    scene: &Scene,
    opt: &ReleaseOptions,
) -> Result<([LineChart; 2], ReleaseRun), InputError> {
    let run = release(scene, opt.omega0, opt.duration, opt.dt)?;
    let t = |f: &dyn Fn(&crate::simulate::ReleaseSample) -> Option<f64>| {
        run.series
            .iter()
            .filter_map(|s| f(s).map(|v| (s.t, v)))
            .collect::<Vec<_>>()
    };
    let r = scene.grasp().valid_range();
    let (t0, t1) = (0.0, run.series.last().map_or(opt.duration, |s| s.t));
    let bound = |theta: f64, label: &str| Curve {
        label: label.into(),
        color: RGBColor(150, 150, 150),
        width: 1,
        dashed: true,
        points: vec![(t0, theta.to_degrees()), (t1, theta.to_degrees())],
    };
    // The swing fills the θ axis; the range's ends are drawn while they lie
    // within three times its amplitude, and said otherwise, so that a swing
    // of a tenth of a degree is not a flat line beside ends at ±6 deg.
    let swing = padded(run.series.iter().map(|s| s.theta_deg));
    let amplitude = swing.0.abs().max(swing.1.abs());
    let (lo_deg, hi_deg) = (r.lo.theta.to_degrees(), r.hi.theta.to_degrees());
    let ends_shown = lo_deg.abs().min(hi_deg.abs()) <= 3.0 * amplitude;
    let (theta_range, theta_note) = if ends_shown {
        (None, None)
    } else {
        (
            Some(swing),
            Some(format!(
                "the valid range ({} .. {} deg) lies beyond this axis",
                sig(lo_deg, 4),
                sig(hi_deg, 4)
            )),
        )
    };
    // The torque axis shows the plugin's torque; the model's M(θ(t)) past
    // the valid range (unbounded near a fingertip's base) is cut at it.
    let measured = padded(run.series.iter().map(|s| s.torque_sim));
    let model_beyond = run.series.iter().filter_map(|s| s.m_model).any(|m| {
        m < measured.0 - (measured.1 - measured.0) || m > measured.1 + (measured.1 - measured.0)
    });
    let (torque_range, torque_note) = if model_beyond {
        (
            Some(measured),
            Some(
                "y cut to the plugin's torque: M(θ(t)) leaves it past the valid range".to_string(),
            ),
        )
    } else {
        (None, None)
    };
    let mut theta_curves = vec![Curve {
        label: "θ, Rapier plugin".into(),
        color: PALETTE[0],
        width: 2,
        dashed: false,
        points: t(&|s| Some(s.theta_deg)),
    }];
    if ends_shown {
        theta_curves.push(bound(r.lo.theta, "ends of the valid range"));
        theta_curves.push(bound(r.hi.theta, ""));
    }
    let theta = LineChart {
        title: format!(
            "{}: released with ω₀ = {} rad/s",
            scene.name,
            softgrasp_model::error::show(opt.omega0)
        ),
        x_desc: "t [s]".into(),
        y_desc: "θ [deg]".into(),
        curves: theta_curves,
        zero_line: true,
        y_range: theta_range,
        note: theta_note,
        ..LineChart::default()
    };
    let torque = LineChart {
        title: format!("{}: torque on the object", scene.name),
        x_desc: "t [s]".into(),
        y_desc: "torque [N·mm]".into(),
        curves: vec![
            Curve {
                label: "Rapier plugin torque".into(),
                color: PALETTE[3],
                width: 3,
                dashed: false,
                points: t(&|s| Some(s.torque_sim)),
            },
            Curve {
                label: "M(θ(t)) (25)".into(),
                color: PALETTE[2],
                width: 2,
                dashed: true,
                points: t(&|s| s.m_model),
            },
        ],
        zero_line: true,
        y_range: torque_range,
        note: torque_note,
        ..LineChart::default()
    };
    Ok(([theta, torque], run))
}

/// [`release_charts`] as one SVG, θ above the torque, with the run.
pub fn release_svg(scene: &Scene, opt: &ReleaseOptions) -> Result<(String, ReleaseRun), PlotError> {
    let (charts, run) = release_charts(scene, opt)?;
    Ok((stacked_charts_svg(&charts, HEIGHT)?, run))
}

/// The drawing of a scene at θ = 0 (data only; see [`scene_svg`]).
///
/// It is read from the world [`build_world`] makes for the simulator, after
/// one step from rest: the object collider's outline, each finger body's
/// pose (its frame is the fingertip frame, with the half disc spanning polar
/// angles (0, π)) and the plugin's contact reports.
pub fn scene_drawing(scene: &Scene) -> Result<Drawing, InputError> {
    let mut sim = build_world(scene, &SceneOptions::default())
        .map_err(|e| InputError::new("scene", "", e.to_string()))?;
    sim.step();
    let mm = 1000.0;
    let obj = &sim.world.colliders[sim.object_collider];
    let pose = *obj.position();
    let outline: Vec<Vec2> = scene
        .polygon
        .iter()
        .map(|&p| {
            let w = pose.transform_point(Vector::new(real(p.x / mm), real(p.y / mm)));
            vec2_mm(w)
        })
        .collect();
    let reports = sim.soft.reports().to_vec();
    let weight = scene.mass * hard::STANDARD_GRAVITY;
    let fmax = reports
        .iter()
        .map(|r| r.f_r.abs().max(r.f_phi.abs()))
        .fold(weight, f64::max);
    let size = outline
        .iter()
        .map(|p| p.norm())
        .fold(0.0f64, f64::max)
        .max(1.0);
    // The longest arrow reaches 0.8 of the way from a face to the COM, so
    // that arrows from opposite faces never meet and the weight's arrow
    // stays inside the object.
    let mm_per_n = nice_scale(0.8 * inner_distance(&outline) / fmax.max(1e-9));
    let mut d = Drawing {
        title: format!(
            "{} at θ = 0: F_r red, F_φ blue, m g black (arrows: 1 N = {} mm)",
            scene.name,
            softgrasp_model::error::show(mm_per_n)
        ),
        ..Drawing::default()
    };
    d.shapes.push(Shape::Polygon {
        points: outline.iter().copied().map(pt).collect(),
        fill: RGBColor(200, 215, 235).mix(0.8),
        stroke: RGBColor(40, 60, 100),
    });
    for ((fb, fc), spec) in sim.fingers.iter().zip(&scene.contacts) {
        let body = &sim.world.bodies[*fb];
        let c = body.translation();
        let centre = vec2_mm(c);
        // The body's frame is turned by the shear preload δ_φ(0), the
        // material's turn; the fingertip's base stays where the finger is
        // mounted, with the contact direction −n at φ(0) from it.
        let frame = (-spec.normal()).angle() - spec.phi0;
        let radius = sim.world.colliders[*fc]
            .shape()
            .as_ball()
            .map_or(10.0, |b| f(b.radius) * mm);
        let contact = reports
            .iter()
            .find(|r| r.finger == *fc)
            .map(|r| (vec2_mm(r.point), r.f_r, r.f_phi));
        d.shapes
            .extend(fingertip_shapes(centre, radius, frame, contact, mm_per_n));
    }
    d.shapes.push(Shape::Arrow {
        from: (0.0, 0.0),
        to: (0.0, -weight * mm_per_n),
        color: WEIGHT,
    });
    d.shapes.push(Shape::Polygon {
        points: (0..16)
            .map(|k| pt(Vec2::from_angle(PI * k as f64 / 8.0) * (0.02 * size)))
            .collect(),
        fill: BLACK.mix(1.0),
        stroke: BLACK,
    });
    d.legend = vec![
        (RADIAL, "F_r [N], radial (13)".into()),
        (SHEAR, "F_φ [N], shear (14)".into()),
        (WEIGHT, format!("m g = {} N", crate::number::sig(weight, 3))),
    ];
    Ok(d)
}

/// The distance \[mm\] from the COM (the origin) to the nearest line of an
/// edge of the outline (1 mm at least).
fn inner_distance(outline: &[Vec2]) -> f64 {
    (0..outline.len())
        .filter_map(|k| {
            let (a, b) = (outline[k], outline[(k + 1) % outline.len()]);
            let e = b - a;
            (e.norm() > 0.0).then(|| a.cross(e).abs() / e.norm())
        })
        .fold(f64::INFINITY, f64::min)
        .clamp(1.0, 1e9)
}

/// Figs. 8a, 10a, 12a: the scene at θ = 0 with force arrows to scale.
pub fn scene_svg(scene: &Scene) -> Result<String, PlotError> {
    let d = scene_drawing(scene)?;
    drawing_svg(&d, 640)
}

/// What `softgrasp plot` draws.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum FigureKind {
    /// M_r, M_φ, M, M_h \[N·mm\] against θ \[deg\], with the plugin's torque as markers.
    Moments,
    /// F_r,i and F_φ,i \[N\] against θ \[deg\].
    Forces,
    /// The object, the fingertips and the force arrows at θ = 0 \[mm\].
    Scene,
    /// θ \[deg\] and the torque \[N·mm\] against t \[s\] after a release with ω₀.
    Release,
}

/// One figure of a scene as SVG text.
pub fn figure(scene: &Scene, kind: FigureKind, opt: &MomentOptions) -> Result<String, PlotError> {
    match kind {
        FigureKind::Moments => moments_svg(scene, opt),
        FigureKind::Forces => forces_svg(scene, &opt.range),
        FigureKind::Scene => scene_svg(scene),
        FigureKind::Release => release_svg(scene, &opt.release).map(|(svg, _)| svg),
    }
}
