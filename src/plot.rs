//! `softgrasp plot`: the paper's figures as SVG.
//!
//! - [`moments_svg`]: M_r, M_φ, M and M_h against θ over the valid range
//!   (Figs. 8b, 10b, 12b), with the paper's scale factors stated in the
//!   legend, and the torque the Rapier plugin applies in a quasi-static
//!   sweep as markers on M(θ).
//! - [`forces_svg`]: F_r,i and F_φ,i against θ (Figs. 9 and 11).
//! - [`scene_svg`]: the object, the half-disc fingertips with their
//!   deformation and the force arrows to scale (Figs. 8a, 10a, 12a), read
//!   from the Rapier world the simulator builds for the scene.
//!
//! Text is written as SVG `<text>` elements, so no font is needed to make a
//! figure. Units: θ \[deg\], moments \[N·mm\], forces \[N\], lengths \[mm\].

use crate::simulate::quasi_static_sweep;
use plotters::coord::Shift;
use plotters::prelude::*;
use rapier_softfinger::rapier::prelude::*;
use rapier_softfinger::scene::{SceneOptions, build_world};
use softgrasp_model::{InputError, Scene, Vec2, hard};
use std::f64::consts::PI;

/// Width of every figure \[px\].
pub const WIDTH: u32 = 800;
/// Height of a line chart \[px\].
pub const HEIGHT: u32 = 520;
/// Points per curve.
pub const CURVE_POINTS: usize = 401;
/// Quasi-static sweep points drawn as markers on M(θ).
pub const MARKERS: usize = 11;

/// A plotting failure (the SVG backend writes to memory, so this is rare).
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    /// Bad input.
    #[error("{0}")]
    Input(#[from] InputError),
    /// The drawing backend failed.
    #[error("drawing failed: {0}")]
    Draw(String),
}

/// Wraps a drawing backend error.
pub fn draw_err<E: std::fmt::Debug>(e: E) -> PlotError {
    PlotError::Draw(format!("{e:?}"))
}

/// One curve of a line chart.
#[derive(Clone, Debug)]
pub struct Curve {
    /// Legend text (with its unit or scale factor).
    pub label: String,
    /// Colour.
    pub color: RGBColor,
    /// Stroke width \[px\].
    pub width: u32,
    /// The points (x, y); non-finite points are left out.
    pub points: Vec<(f64, f64)>,
}

/// Markers (circles) on a line chart.
#[derive(Clone, Debug)]
pub struct Markers {
    /// Legend text.
    pub label: String,
    /// Colour.
    pub color: RGBColor,
    /// The points (x, y); non-finite points are left out.
    pub points: Vec<(f64, f64)>,
}

/// A line chart: title, axis descriptions (with units), curves, markers.
#[derive(Clone, Debug)]
pub struct LineChart {
    /// Caption.
    pub title: String,
    /// x axis description with its unit.
    pub x_desc: String,
    /// y axis description with its unit.
    pub y_desc: String,
    /// Curves.
    pub curves: Vec<Curve>,
    /// Marker sets.
    pub markers: Vec<Markers>,
    /// A horizontal reference line at y = 0.
    pub zero_line: bool,
}

fn finite_points(p: &[(f64, f64)]) -> Vec<(f64, f64)> {
    p.iter()
        .copied()
        .filter(|(x, y)| x.is_finite() && y.is_finite())
        .collect()
}

/// The range spanned by `values`, widened by 5 % (and to a unit span when
/// empty or flat).
fn padded(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !(lo.is_finite() && hi.is_finite()) {
        return (-1.0, 1.0);
    }
    let span = hi - lo;
    if span <= 1e-12 * lo.abs().max(hi.abs()).max(1e-300) {
        let d = lo.abs().max(1.0) * 0.05;
        return (lo - d, hi + d);
    }
    (lo - 0.05 * span, hi + 0.05 * span)
}

/// Renders a line chart to an SVG document of [`WIDTH`] × `height` px.
pub fn line_chart_svg(chart: &LineChart, height: u32) -> Result<String, PlotError> {
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (WIDTH, height)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_err)?;
        draw_line_chart(&root, chart)?;
        root.present().map_err(draw_err)?;
    }
    Ok(buf)
}

/// Draws a line chart into a drawing area.
pub fn draw_line_chart<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &LineChart,
) -> Result<(), PlotError> {
    let curves: Vec<Curve> = chart
        .curves
        .iter()
        .map(|c| Curve {
            points: finite_points(&c.points),
            ..c.clone()
        })
        .collect();
    let markers: Vec<Markers> = chart
        .markers
        .iter()
        .map(|m| Markers {
            points: finite_points(&m.points),
            ..m.clone()
        })
        .collect();
    let all = || {
        curves
            .iter()
            .flat_map(|c| c.points.iter())
            .chain(markers.iter().flat_map(|m| m.points.iter()))
    };
    let (x0, x1) = {
        let (lo, hi) = padded(all().map(|p| p.0));
        // Curves span their x range exactly; only markers may need room.
        let (clo, chi) = padded(curves.iter().flat_map(|c| c.points.iter()).map(|p| p.0));
        let pad = 0.05 / 1.1 * (chi - clo);
        (lo.max(clo + pad), hi.min(chi - pad))
    };
    let (x0, x1) = if x1 > x0 { (x0, x1) } else { (-1.0, 1.0) };
    let (y0, y1) = padded(all().map(|p| p.1).chain(chart.zero_line.then_some(0.0)));
    let mut c = ChartBuilder::on(area)
        .caption(&chart.title, ("sans-serif", 24))
        .margin(12)
        .x_label_area_size(54)
        .y_label_area_size(80)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(draw_err)?;
    c.configure_mesh()
        .x_desc(&chart.x_desc)
        .y_desc(&chart.y_desc)
        .label_style(("sans-serif", 17))
        .axis_desc_style(("sans-serif", 19))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(draw_err)?;
    if chart.zero_line {
        c.draw_series(std::iter::once(PathElement::new(
            vec![(x0, 0.0), (x1, 0.0)],
            RGBColor(150, 150, 150).stroke_width(1),
        )))
        .map_err(draw_err)?;
    }
    for cv in &curves {
        let color = cv.color;
        let w = cv.width;
        c.draw_series(LineSeries::new(cv.points.clone(), color.stroke_width(w)))
            .map_err(draw_err)?
            .label(cv.label.clone())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 24, y)], color.stroke_width(w))
            });
    }
    for m in &markers {
        let color = m.color;
        c.draw_series(
            m.points
                .iter()
                .map(|&p| Circle::new(p, 5, color.stroke_width(2))),
        )
        .map_err(draw_err)?
        .label(m.label.clone())
        .legend(move |(x, y)| Circle::new((x + 12, y), 5, color.stroke_width(2)));
    }
    c.configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 17))
        .draw()
        .map_err(draw_err)?;
    Ok(())
}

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

/// θ \[rad\] sampled over the interior of the valid range.
fn theta_grid(scene: &Scene, n: usize) -> Vec<f64> {
    let r = scene.grasp().valid_range();
    let (lo, hi) = (r.lo.theta, r.hi.theta);
    let eps = 1e-6 * (hi - lo);
    (0..n)
        .map(|k| lo + eps + (hi - lo - 2.0 * eps) * k as f64 / (n - 1) as f64)
        .collect()
}

fn scale_label(name: &str, s: f64) -> String {
    if s == 1.0 {
        name.to_string()
    } else {
        format!("{name} × {}", softgrasp_model::error::show(s))
    }
}

/// Options of the moment plot.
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
}

impl Default for MomentOptions {
    fn default() -> Self {
        Self {
            scale_m_phi: None,
            scale_m_h: None,
            simulate: true,
            dt: 1e-4,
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
    let g = scene.grasp();
    let hc = g.hard_contacts();
    let (mut mr, mut mphi, mut m, mut mh) = (vec![], vec![], vec![], vec![]);
    for t in theta_grid(scene, CURVE_POINTS) {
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
        let ts: Vec<f64> = theta_grid(scene, MARKERS)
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
    Ok(LineChart {
        title: format!("{}: moments about the COM", scene.name),
        x_desc: "θ [deg]".into(),
        y_desc: "moment [N·mm]".into(),
        curves: vec![
            Curve {
                label: "M_r (26)".into(),
                color: RGBColor(30, 90, 220),
                width: 2,
                points: mr,
            },
            Curve {
                label: format!("{} (27)", scale_label("M_φ", s_phi)),
                color: RGBColor(215, 30, 30),
                width: 2,
                points: mphi,
            },
            Curve {
                label: "M = M_r + M_φ (25)".into(),
                color: RGBColor(20, 150, 40),
                width: 3,
                points: m,
            },
            Curve {
                label: format!("{} (6), hard finger", scale_label("M_h", s_h)),
                color: BLACK,
                width: 2,
                points: mh,
            },
        ],
        markers,
        zero_line: true,
    })
}

/// Figs. 8b, 10b, 12b for a scene: M_r, M_φ, M and M_h \[N·mm\] against θ
/// \[deg\], and the plugin's torque as markers.
pub fn moments_svg(scene: &Scene, opt: &MomentOptions) -> Result<String, PlotError> {
    line_chart_svg(&moments_chart(scene, opt)?, HEIGHT)
}

/// The force chart of a scene (data only; see [`forces_svg`]).
#[must_use]
pub fn forces_chart(scene: &Scene) -> LineChart {
    let g = scene.grasp();
    let n = g.contacts().len();
    let mut fr = vec![vec![]; n];
    let mut fphi = vec![vec![]; n];
    for t in theta_grid(scene, CURVE_POINTS) {
        let st = g.state(t);
        for (i, c) in st.contacts.iter().enumerate() {
            fr[i].push((t.to_degrees(), c.f_r));
            if let Some(f) = c.f_phi {
                fphi[i].push((t.to_degrees(), f));
            }
        }
    }
    let reds = [RGBColor(215, 30, 30), RGBColor(240, 140, 140)];
    let blues = [RGBColor(30, 90, 220), RGBColor(120, 170, 245)];
    let mut curves = vec![];
    for (i, p) in fr.into_iter().enumerate() {
        curves.push(Curve {
            label: format!("F_r{} (13)", i + 1),
            color: reds[i % 2],
            width: if i == 0 { 3 } else { 2 },
            points: p,
        });
    }
    for (i, p) in fphi.into_iter().enumerate() {
        curves.push(Curve {
            label: format!("F_φ{} (14)", i + 1),
            color: blues[i % 2],
            width: if i == 0 { 3 } else { 2 },
            points: p,
        });
    }
    LineChart {
        title: format!("{}: contact forces", scene.name),
        x_desc: "θ [deg]".into(),
        y_desc: "force [N]".into(),
        curves,
        markers: vec![],
        zero_line: true,
    }
}

/// Figs. 9 and 11 for a scene: F_r,i and F_φ,i \[N\] against θ \[deg\].
pub fn forces_svg(scene: &Scene) -> Result<String, PlotError> {
    line_chart_svg(&forces_chart(scene), HEIGHT)
}

// ---------------------------------------------------------------------------
// Geometry drawings (mm, equal aspect).

/// One shape of a geometry drawing, in mm.
#[derive(Clone, Debug)]
pub enum Shape {
    /// A filled polygon with an outline.
    Polygon {
        /// Vertices \[mm\].
        points: Vec<(f64, f64)>,
        /// Fill colour and opacity.
        fill: RGBAColor,
        /// Outline colour.
        stroke: RGBColor,
    },
    /// An open polyline.
    Line {
        /// Vertices \[mm\].
        points: Vec<(f64, f64)>,
        /// Colour.
        color: RGBColor,
        /// Width \[px\].
        width: u32,
    },
    /// An arrow from `from` to `to`, with a head.
    Arrow {
        /// Tail \[mm\].
        from: (f64, f64),
        /// Tip \[mm\].
        to: (f64, f64),
        /// Colour.
        color: RGBColor,
    },
}

/// A drawing of shapes in mm with a legend of (colour, text).
#[derive(Clone, Debug, Default)]
pub struct Drawing {
    /// Caption.
    pub title: String,
    /// Shapes, drawn in order.
    pub shapes: Vec<Shape>,
    /// Legend entries.
    pub legend: Vec<(RGBColor, String)>,
    /// Fixed view (x range, y range) \[mm\]; `None`: fit the shapes.
    pub view: Option<((f64, f64), (f64, f64))>,
}

impl Drawing {
    fn bounds(&self) -> ((f64, f64), (f64, f64)) {
        if let Some(v) = self.view {
            return v;
        }
        let pts = self.shapes.iter().flat_map(|s| match s {
            Shape::Polygon { points, .. } | Shape::Line { points, .. } => points.clone(),
            Shape::Arrow { from, to, .. } => vec![*from, *to],
        });
        let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
        for (x, y) in pts.filter(|p| p.0.is_finite() && p.1.is_finite()) {
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
        if x0 > x1 {
            return ((-1.0, 1.0), (-1.0, 1.0));
        }
        let (dx, dy) = ((x1 - x0).max(1.0) * 0.06, (y1 - y0).max(1.0) * 0.06);
        ((x0 - dx, x1 + dx), (y0 - dy, y1 + dy))
    }
}

/// Renders a drawing with equal scales on both axes, [`WIDTH`] × `height` px.
pub fn drawing_svg(d: &Drawing, height: u32) -> Result<String, PlotError> {
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (WIDTH, height)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_err)?;
        draw_drawing(&root, d)?;
        root.present().map_err(draw_err)?;
    }
    Ok(buf)
}

fn draw_drawing<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    d: &Drawing,
) -> Result<(), PlotError> {
    let ((x0, x1), (y0, y1)) = d.bounds();
    // The plotting area's size in pixels, from the same layout as below.
    let (w, h) = area.dim_in_pixel();
    let (pw, ph) = (
        f64::from(w.saturating_sub(12 * 2 + 60)).max(10.0),
        f64::from(h.saturating_sub(12 * 2 + 44 + 30)).max(10.0),
    );
    let per_px = ((x1 - x0) / pw).max((y1 - y0) / ph);
    let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
    let (hx, hy) = (0.5 * per_px * pw, 0.5 * per_px * ph);
    let mut c = ChartBuilder::on(area)
        .caption(&d.title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(44)
        .y_label_area_size(60)
        .build_cartesian_2d(cx - hx..cx + hx, cy - hy..cy + hy)
        .map_err(draw_err)?;
    c.configure_mesh()
        .x_desc("x [mm]")
        .y_desc("y [mm]")
        .label_style(("sans-serif", 16))
        .axis_desc_style(("sans-serif", 18))
        .light_line_style(RGBColor(240, 240, 240))
        .draw()
        .map_err(draw_err)?;
    let head_len = 14.0 * per_px;
    for s in &d.shapes {
        match s {
            Shape::Polygon {
                points,
                fill,
                stroke,
            } => {
                let pts = finite_points(points);
                if pts.len() < 3 {
                    continue;
                }
                c.draw_series(std::iter::once(Polygon::new(pts.clone(), fill.filled())))
                    .map_err(draw_err)?;
                let mut closed = pts;
                closed.push(closed[0]);
                c.draw_series(std::iter::once(PathElement::new(
                    closed,
                    stroke.stroke_width(1),
                )))
                .map_err(draw_err)?;
            }
            Shape::Line {
                points,
                color,
                width,
            } => {
                c.draw_series(std::iter::once(PathElement::new(
                    finite_points(points),
                    color.stroke_width(*width),
                )))
                .map_err(draw_err)?;
            }
            Shape::Arrow { from, to, color } => {
                let (dx, dy) = (to.0 - from.0, to.1 - from.1);
                let len = dx.hypot(dy);
                if !(len.is_finite() && len > 0.0) {
                    continue;
                }
                let (ux, uy) = (dx / len, dy / len);
                let hl = head_len.min(0.5 * len);
                let back = (to.0 - ux * hl, to.1 - uy * hl);
                let side = (-uy * hl * 0.45, ux * hl * 0.45);
                c.draw_series(std::iter::once(PathElement::new(
                    vec![*from, back],
                    color.stroke_width(3),
                )))
                .map_err(draw_err)?;
                c.draw_series(std::iter::once(Polygon::new(
                    vec![
                        *to,
                        (back.0 + side.0, back.1 + side.1),
                        (back.0 - side.0, back.1 - side.1),
                    ],
                    color.filled(),
                )))
                .map_err(draw_err)?;
            }
        }
    }
    for (color, text) in &d.legend {
        let color = *color;
        c.draw_series(std::iter::empty::<PathElement<(f64, f64)>>())
            .map_err(draw_err)?
            .label(text.clone())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 24, y)], color.stroke_width(3))
            });
    }
    if !d.legend.is_empty() {
        c.configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 16))
            .draw()
            .map_err(draw_err)?;
    }
    Ok(())
}

/// Colour of the radial force F_r (red, as in the paper).
pub const RADIAL: RGBColor = RGBColor(215, 30, 30);
/// Colour of the shear force F_φ (blue, as in the paper).
pub const SHEAR: RGBColor = RGBColor(30, 90, 220);
/// Colour of the weight m g (black, as in the paper).
pub const WEIGHT: RGBColor = RGBColor(0, 0, 0);

/// A world scalar as `f64`.
#[allow(clippy::unnecessary_cast, clippy::useless_conversion)]
#[must_use]
pub fn f(x: Real) -> f64 {
    x as f64
}

/// An `f64` as a world scalar.
#[allow(clippy::unnecessary_cast)]
#[must_use]
pub fn real(x: f64) -> Real {
    x as Real
}

/// A world point \[m\] in mm.
#[must_use]
pub fn vec2_mm(v: Vector) -> Vec2 {
    Vec2::new(f(v.x) * 1000.0, f(v.y) * 1000.0)
}

fn pt(v: Vec2) -> (f64, f64) {
    (v.x, v.y)
}

/// A closed polygon approximating the half disc of a fingertip: centre `c`
/// \[mm\], radius `r` \[mm\], spanning the polar angles (frame, frame + π).
#[must_use]
pub fn half_disc(c: Vec2, r: f64, frame: f64) -> Vec<Vec2> {
    let n = 64;
    (0..=n)
        .map(|k| c + Vec2::from_angle(frame + PI * k as f64 / n as f64) * r)
        .collect()
}

/// Clips a polygon to the half-plane (p − a)·u ≤ 0 (Sutherland–Hodgman).
#[must_use]
pub fn clip_half_plane(poly: &[Vec2], a: Vec2, u: Vec2) -> Vec<Vec2> {
    let side = |p: Vec2| (p - a).dot(u);
    let mut out = Vec::with_capacity(poly.len() + 2);
    for k in 0..poly.len() {
        let (p, q) = (poly[k], poly[(k + 1) % poly.len()]);
        let (sp, sq) = (side(p), side(q));
        if sp <= 0.0 {
            out.push(p);
        }
        if (sp < 0.0 && sq > 0.0) || (sp > 0.0 && sq < 0.0) {
            let t = sp / (sp - sq);
            out.push(p + (q - p) * t);
        }
    }
    out
}

/// The shapes of one soft fingertip in contact: the deformed half disc
/// (flattened on the object's face), the overlapped region that stands for
/// the deformation, and the two force arrows at the contact point.
///
/// `centre`, `point` \[mm\]; `frame` \[rad\]; forces \[N\]; `mm_per_n` the
/// arrow scale.
#[allow(clippy::too_many_arguments)]
#[must_use]
pub fn fingertip_shapes(
    centre: Vec2,
    radius: f64,
    frame: f64,
    contact: Option<(Vec2, f64, f64)>,
    mm_per_n: f64,
) -> Vec<Shape> {
    let disc = half_disc(centre, radius, frame);
    let mut out = vec![];
    match contact {
        Some((point, f_r, f_phi)) => {
            let d = point - centre;
            let u = d * (1.0 / d.norm().max(1e-12));
            let kept = clip_half_plane(&disc, point, u);
            let lost = clip_half_plane(&disc, point, -u);
            out.push(Shape::Polygon {
                points: kept.into_iter().map(pt).collect(),
                fill: RGBColor(250, 210, 120).mix(0.9),
                stroke: RGBColor(120, 80, 0),
            });
            if lost.len() >= 3 {
                out.push(Shape::Polygon {
                    points: lost.into_iter().map(pt).collect(),
                    fill: RADIAL.mix(0.35),
                    stroke: RGBColor(180, 120, 120),
                });
            }
            out.push(Shape::Arrow {
                from: pt(point),
                to: pt(point + u * (f_r * mm_per_n)),
                color: RADIAL,
            });
            out.push(Shape::Arrow {
                from: pt(point),
                to: pt(point + u.perp() * (f_phi * mm_per_n)),
                color: SHEAR,
            });
        }
        None => out.push(Shape::Polygon {
            points: disc.into_iter().map(pt).collect(),
            fill: RGBColor(250, 210, 120).mix(0.9),
            stroke: RGBColor(120, 80, 0),
        }),
    }
    out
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
    let mm_per_n = nice_scale(0.45 * size / fmax.max(1e-9));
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
    for (fb, fc) in &sim.fingers {
        let body = &sim.world.bodies[*fb];
        let c = body.translation();
        let centre = vec2_mm(c);
        let frame = f(body.rotation().angle());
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
        (WEIGHT, format!("m g = {} N", crate::output::sig(weight, 3))),
    ];
    Ok(d)
}

/// Figs. 8a, 10a, 12a: the scene at θ = 0 with force arrows to scale.
pub fn scene_svg(scene: &Scene) -> Result<String, PlotError> {
    let d = scene_drawing(scene)?;
    drawing_svg(&d, 640)
}

/// The largest of 1, 2, 5 × 10^k not above `x`.
#[must_use]
pub fn nice_scale(x: f64) -> f64 {
    if !(x.is_finite() && x > 0.0) {
        return 1.0;
    }
    let k = x.log10().floor();
    let base = 10f64.powf(k);
    let m = x / base;
    let n = if m >= 5.0 {
        5.0
    } else if m >= 2.0 {
        2.0
    } else {
        1.0
    };
    n * base
}

// ---------------------------------------------------------------------------
// The command.

/// What `softgrasp plot` draws.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum FigureKind {
    /// M_r, M_φ, M, M_h \[N·mm\] against θ \[deg\], with the plugin's torque as markers.
    Moments,
    /// F_r,i and F_φ,i \[N\] against θ \[deg\].
    Forces,
    /// The object, the fingertips and the force arrows at θ = 0 \[mm\].
    Scene,
}

/// Arguments of `softgrasp plot`.
#[derive(Debug, clap::Args)]
pub struct PlotArgs {
    #[command(flatten)]
    /// The scene.
    pub source: crate::cli::SceneSource,
    /// Output file; it must end in .svg.
    #[arg(long, value_name = "FILE.svg")]
    pub out: std::path::PathBuf,
    /// moments, forces or scene.
    #[arg(long, value_enum, default_value_t = FigureKind::Moments)]
    pub kind: FigureKind,
    /// moments: leave out the plugin's simulated torque.
    #[arg(long)]
    pub no_sim: bool,
    /// moments: factor on M_phi (default: the paper's, 100 for ex3, else 1).
    #[arg(long, value_name = "FACTOR", allow_hyphen_values = true)]
    pub scale_m_phi: Option<f64>,
    /// moments: factor on M_h (default: the paper's, 10 for ex1 and ex2, else 1).
    #[arg(long, value_name = "FACTOR", allow_hyphen_values = true)]
    pub scale_m_h: Option<f64>,
    /// moments: time step of the plugin's quasi-static sweep \[s\].
    #[arg(
        long,
        value_name = "S",
        default_value_t = 1e-4,
        allow_hyphen_values = true
    )]
    pub dt: f64,
}

/// Checks that `path` names an SVG file.
pub fn check_svg_path(flag: &str, path: &std::path::Path) -> Result<(), InputError> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    if ext.as_deref() == Some("svg") {
        Ok(())
    } else {
        Err(InputError::new(
            flag,
            path.display(),
            "must end in .svg (figures are SVG only: PNG would need a font rasteriser)",
        ))
    }
}

/// One figure of a scene as SVG text.
pub fn figure(scene: &Scene, kind: FigureKind, opt: &MomentOptions) -> Result<String, PlotError> {
    match kind {
        FigureKind::Moments => moments_svg(scene, opt),
        FigureKind::Forces => forces_svg(scene),
        FigureKind::Scene => scene_svg(scene),
    }
}

/// `softgrasp paper`'s figures: for each scene, `<name>_moments.svg`,
/// `<name>_forces.svg` and `<name>_scene.svg` in `dir`. Returns the report's
/// "Figures" section, which links them.
pub fn write_paper_figures(
    scenes: &[Scene],
    dir: &std::path::Path,
) -> Result<String, crate::cli::CliError> {
    use std::fmt::Write as _;
    let figs = [
        (
            FigureKind::Scene,
            "scene",
            "the grasp at θ = 0 with the forces to scale",
        ),
        (
            FigureKind::Moments,
            "moments",
            "M_r, M_φ, M, M_h against θ, and the plugin's torque",
        ),
        (FigureKind::Forces, "forces", "F_r,i and F_φ,i against θ"),
    ];
    let paper_fig = |name: &str| match name {
        "example-1" => ("8", "9"),
        "example-2" => ("10", "11"),
        _ => ("12", "-"),
    };
    let mut md = String::from("\n## Figures\n\n");
    for s in scenes {
        let (fm, ff) = paper_fig(&s.name);
        let _ = writeln!(md, "### {}\n", s.name);
        for (kind, tag, what) in figs {
            let file = format!("{}_{tag}.svg", s.name);
            let path = dir.join(&file);
            let svg =
                figure(s, kind, &MomentOptions::default()).map_err(|e| cli_error(e, &path))?;
            crate::cli::write_file(&path, &svg)?;
            let paper = match kind {
                FigureKind::Scene => format!("Fig. {fm}(a)"),
                FigureKind::Moments => format!("Fig. {fm}(b)"),
                FigureKind::Forces if ff != "-" => format!("Fig. {ff}"),
                FigureKind::Forces => "no figure in the paper".to_string(),
            };
            let _ = writeln!(md, "- [{file}]({file}): {what} ({paper})");
        }
        let _ = writeln!(md, "\n![{} moments]({}_moments.svg)\n", s.name, s.name);
    }
    Ok(md)
}

/// Maps a plotting error to the command's error.
pub fn cli_error(e: PlotError, path: &std::path::Path) -> crate::cli::CliError {
    match e {
        PlotError::Input(i) => i.into(),
        PlotError::Draw(msg) => crate::cli::CliError::Io {
            path: path.display().to_string(),
            source: std::io::Error::other(msg),
        },
    }
}

/// `softgrasp plot`.
pub fn run(a: &PlotArgs, out: &mut dyn std::io::Write) -> Result<(), crate::cli::CliError> {
    check_svg_path("--out", &a.out)?;
    if a.kind != FigureKind::Moments
        && (a.no_sim || a.scale_m_phi.is_some() || a.scale_m_h.is_some())
    {
        return Err(InputError::new(
            "--kind",
            format!("{:?}", a.kind).to_lowercase(),
            "--no-sim, --scale-m-phi and --scale-m-h are for --kind moments",
        )
        .into());
    }
    if !(a.dt.is_finite() && a.dt > 0.0 && a.dt <= 1e-3) {
        return Err(InputError::new(
            "--dt",
            softgrasp_model::error::show(a.dt),
            "must be in (0, 1e-3] s",
        )
        .into());
    }
    let scene = a.source.load()?;
    let opt = MomentOptions {
        scale_m_phi: a.scale_m_phi,
        scale_m_h: a.scale_m_h,
        simulate: !a.no_sim,
        dt: a.dt,
    };
    let svg = figure(&scene, a.kind, &opt).map_err(|e| cli_error(e, &a.out))?;
    crate::cli::write_file(&a.out, &svg)?;
    writeln!(out, "wrote {}", a.out.display()).map_err(|source| crate::cli::CliError::Io {
        path: "stdout".into(),
        source,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clipping_a_square_keeps_the_inner_half() {
        let sq = [
            Vec2::new(0.0, 0.0),
            Vec2::new(2.0, 0.0),
            Vec2::new(2.0, 2.0),
            Vec2::new(0.0, 2.0),
        ];
        let half = clip_half_plane(&sq, Vec2::new(1.0, 0.0), Vec2::new(1.0, 0.0));
        let area: f64 = (0..half.len())
            .map(|k| half[k].cross(half[(k + 1) % half.len()]))
            .sum::<f64>()
            / 2.0;
        assert!((area - 2.0).abs() < 1e-12);
    }

    #[test]
    fn nice_scales() {
        assert_eq!(nice_scale(7.3), 5.0);
        assert_eq!(nice_scale(0.23), 0.2);
        assert_eq!(nice_scale(1.0), 1.0);
    }
}
