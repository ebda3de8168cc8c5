//! Geometry drawings: polygons, polylines and arrows in mm on equal axes,
//! with a legend.

use super::canvas::{PlotError, WIDTH, close_with_overlay, draw_err, finite_points};
use super::line::{Curve, LegendBox, PixelMap, hex, tick_formatter};
use plotters::coord::Shift;
use plotters::prelude::*;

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
            Shape::Polygon { points, .. } => points.clone(),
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
    let overlay;
    {
        let root = SVGBackend::with_string(&mut buf, (WIDTH, height)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_err)?;
        overlay = draw_drawing(&root, d)?;
        root.present().map_err(draw_err)?;
    }
    Ok(close_with_overlay(buf, &overlay))
}

/// Draws the frame with plotters and returns the shapes and the legend as
/// SVG elements with sub-pixel coordinates (see [`super::line`]).
fn draw_drawing<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    d: &Drawing,
) -> Result<String, PlotError> {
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
    let (xr, yr) = ((cx - hx, cx + hx), (cy - hy, cy + hy));
    let mut c = ChartBuilder::on(area)
        .caption(&d.title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(44)
        .y_label_area_size(60)
        .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
        .map_err(draw_err)?;
    let (fx, fy) = (tick_formatter(xr.0, xr.1), tick_formatter(yr.0, yr.1));
    c.configure_mesh()
        .x_desc("x [mm]")
        .y_desc("y [mm]")
        .x_label_formatter(&fx)
        .y_label_formatter(&fy)
        .label_style(("sans-serif", 16))
        .axis_desc_style(("sans-serif", 18))
        .light_line_style(RGBColor(240, 240, 240))
        .draw()
        .map_err(draw_err)?;
    let map = PixelMap::of(&c, xr, yr);
    let (l, t, r, b) = map.frame();
    let mut o = format!(
        r#"<defs><clipPath id="drawing-area"><rect x="{l:.2}" y="{t:.2}" width="{:.2}" height="{:.2}"/></clipPath></defs><g clip-path="url(#drawing-area)">"#,
        r - l,
        b - t
    );
    let head_len = 14.0 * per_px;
    for s in &d.shapes {
        o.push_str(&shape_svg(&map, s, head_len));
    }
    o.push_str("</g>");
    o.push_str(&legend_svg(d, &map, (xr, yr), (pw, ph)));
    Ok(o)
}

/// The legend in the first corner that no shape crosses.
fn legend_svg(
    d: &Drawing,
    map: &PixelMap,
    (xr, yr): ((f64, f64), (f64, f64)),
    plot_px: (f64, f64),
) -> String {
    if d.legend.is_empty() {
        return String::new();
    }
    let entries: Vec<Curve> = d
        .legend
        .iter()
        .map(|(color, text)| Curve {
            label: text.clone(),
            color: *color,
            width: 3,
            dashed: false,
            points: vec![],
        })
        .collect();
    let outlines: Vec<Curve> = d
        .shapes
        .iter()
        .map(|s| Curve {
            label: String::new(),
            color: BLACK,
            width: 1,
            dashed: false,
            points: match s {
                Shape::Polygon { points, .. } => {
                    let mut p = finite_points(points);
                    if let Some(&first) = p.first() {
                        p.push(first);
                    }
                    p
                }
                Shape::Arrow { from, to, .. } => vec![*from, *to],
            },
        })
        .collect();
    let legend = LegendBox::new(&entries, &[]);
    let (corner, _) = legend.place(&outlines, &[], xr, yr, plot_px);
    legend.svg(&entries, &[], corner, map.frame())
}

fn points_attr(map: &PixelMap, pts: &[(f64, f64)]) -> String {
    pts.iter()
        .map(|&p| {
            let (x, y) = map.px(p);
            format!("{x:.2},{y:.2}")
        })
        .collect::<Vec<_>>()
        .join(" ")
}

/// One shape as SVG; an arrow's head is `head_len` \[mm\] long at most.
/// Shapes that cannot be drawn (fewer than three finite vertices, an arrow
/// of no length) are left out.
fn shape_svg(map: &PixelMap, s: &Shape, head_len: f64) -> String {
    match s {
        Shape::Polygon {
            points,
            fill,
            stroke,
        } => {
            let pts = finite_points(points);
            if pts.len() < 3 {
                return String::new();
            }
            let (r, g, b) = fill.rgb();
            format!(
                r#"<polygon points="{}" fill="{}" fill-opacity="{}" stroke="{}" stroke-width="1" stroke-linejoin="round"/>"#,
                points_attr(map, &pts),
                hex(RGBColor(r, g, b)),
                fill.alpha(),
                hex(*stroke)
            )
        }
        Shape::Arrow { from, to, color } => {
            let (dx, dy) = (to.0 - from.0, to.1 - from.1);
            let len = dx.hypot(dy);
            if !(len.is_finite() && len > 0.0) {
                return String::new();
            }
            let (ux, uy) = (dx / len, dy / len);
            let hl = head_len.min(0.5 * len);
            let back = (to.0 - ux * hl, to.1 - uy * hl);
            let side = (-uy * hl * 0.45, ux * hl * 0.45);
            let (a, b) = (map.px(*from), map.px(back));
            format!(
                r#"<line x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}" stroke="{c}" stroke-width="3"/><polygon points="{}" fill="{c}"/>"#,
                a.0,
                a.1,
                b.0,
                b.1,
                points_attr(
                    map,
                    &[
                        *to,
                        (back.0 + side.0, back.1 + side.1),
                        (back.0 - side.0, back.1 - side.1),
                    ]
                ),
                c = hex(*color),
            )
        }
    }
}
