//! Line charts: curves and markers against two labelled axes, with a
//! legend placed where no curve runs.
//!
//! plotters draws the frame, the grid, the ticks and the axis texts; the
//! curves, markers, legend and note are written here as SVG elements with
//! sub-pixel coordinates (plotters' backend rounds every point to a whole
//! pixel, which shows as stair steps on a smooth curve), clipped to the
//! plotting area so that a curve leaving a cut y range stops at the frame.

use super::canvas::{PlotError, WIDTH, close_with_overlay, draw_err, finite_points};
use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use std::fmt::Write as _;

/// Colours for series that must tell apart (one per contact): Tableau's
/// ten, which stay distinct in print and for most colour-blind readers.
pub const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// One curve of a line chart.
#[derive(Clone, Debug)]
pub struct Curve {
    /// Legend text (with its unit or scale factor); empty: not in the legend.
    pub label: String,
    /// Colour.
    pub color: RGBColor,
    /// Stroke width \[px\].
    pub width: u32,
    /// Dashed instead of solid.
    pub dashed: bool,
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
#[derive(Clone, Debug, Default)]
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
    /// The y range to show (`None`: fit every point); points outside it are
    /// cut at the frame.
    pub y_range: Option<(f64, f64)>,
    /// A line under the title (say here where and why the y range was cut).
    pub note: Option<String>,
}

/// The range spanned by `values`, widened by 5 % (and to a unit span when
/// empty or flat).
pub fn padded(values: impl Iterator<Item = f64>) -> (f64, f64) {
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
    stacked_charts_svg(std::slice::from_ref(chart), height)
}

/// Renders charts one above the other, each [`WIDTH`] × `height` px, into
/// one SVG document.
pub fn stacked_charts_svg(charts: &[LineChart], height: u32) -> Result<String, PlotError> {
    let mut buf = String::new();
    let mut overlay = String::new();
    {
        let n = u32::try_from(charts.len().max(1)).unwrap_or(1);
        let root = SVGBackend::with_string(&mut buf, (WIDTH, height * n)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_err)?;
        let areas = root.split_evenly((charts.len().max(1), 1));
        for (k, (area, chart)) in areas.iter().zip(charts).enumerate() {
            overlay.push_str(&draw_line_chart(area, chart, k)?);
        }
        root.present().map_err(draw_err)?;
    }
    Ok(close_with_overlay(buf, &overlay))
}

/// Font size of tick labels \[px\].
const TICK_FONT: u32 = 17;
/// Font size of the legend \[px\].
const LEGEND_FONT: f64 = 16.0;
/// Height of one legend row \[px\].
const LEGEND_ROW: f64 = 22.0;

/// Estimated width of `text` at `size` px: DejaVu Sans, the font of the
/// PNG output, averages about 0.6 em per character.
fn text_width(text: &str, size: f64) -> f64 {
    0.6 * size * text.chars().count() as f64
}

/// Tick labels with the decimals their value needs and no more (2, 2.5,
/// 1500), down to a hundredth of the span; spans beyond 1e6 in
/// exponent form (4e8).
pub fn tick_formatter(lo: f64, hi: f64) -> impl Fn(&f64) -> String {
    let span = (hi - lo).abs();
    let most = if span > 0.0 && span.is_finite() {
        (2.0 - span.log10().floor()).clamp(0.0, 12.0) as usize
    } else {
        0
    };
    let big = lo.abs().max(hi.abs()) >= 1e6;
    move |v: &f64| {
        if big {
            let s = format!("{v:.1e}");
            return s.replace(".0e", "e");
        }
        let d = (0..=most)
            .find(|&d| {
                let s = format!("{v:.d$}");
                s.parse::<f64>()
                    .is_ok_and(|r| (r - v).abs() <= 1e-6 * span.max(f64::MIN_POSITIVE))
            })
            .unwrap_or(most);
        let s = format!("{v:.d$}");
        if s.trim_start_matches('-')
            .chars()
            .all(|c| c == '0' || c == '.')
        {
            "0".to_string()
        } else {
            s
        }
    }
}

/// The widest y tick label \[px\] of a range.
fn y_label_width(lo: f64, hi: f64) -> f64 {
    let fmt = tick_formatter(lo, hi);
    (0..=20)
        .map(|k| fmt(&(lo + (hi - lo) * f64::from(k) / 20.0)))
        .map(|s| text_width(&s, f64::from(TICK_FONT)))
        .fold(0.0, f64::max)
}

/// Draws a line chart's frame into a drawing area and returns the SVG
/// elements of its curves, markers, legend and note.
/// `k` numbers the chart's clip path within its document.
pub fn draw_line_chart<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &LineChart,
    k: usize,
) -> Result<String, PlotError> {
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
    let ((x0, x1), (y0, y1)) = axis_ranges(&curves, &markers, chart);
    let (w, h) = area.dim_in_pixel();
    let legend = LegendBox::new(&curves, &markers);
    let y_area = (y_label_width(y0, y1) + 44.0).ceil() as u32;
    // Room above the plot: the title, and the note under it.
    let top = 44 + if chart.note.is_some() { 22 } else { 0 };
    let plot_px = (
        f64::from(w.saturating_sub(24 + y_area)).max(10.0),
        f64::from(h.saturating_sub(top + 12 + 54)).max(10.0),
    );
    let (corner, y1) = legend.place(&curves, &markers, (x0, x1), (y0, y1), plot_px);
    let mut c = ChartBuilder::on(area)
        .margin(12)
        .margin_top(top)
        .x_label_area_size(54)
        .y_label_area_size(y_area)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(draw_err)?;
    let (fx, fy) = (tick_formatter(x0, x1), tick_formatter(y0, y1));
    c.configure_mesh()
        .x_desc(&chart.x_desc)
        .y_desc(&chart.y_desc)
        .x_label_formatter(&fx)
        .y_label_formatter(&fy)
        .label_style(("sans-serif", TICK_FONT))
        .axis_desc_style(("sans-serif", 19))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(draw_err)?;
    let map = PixelMap::of(&c, (x0, x1), (y0, y1));
    let mut o = String::new();
    let (px0, py0, px1, py1) = map.frame();
    let _ = (px0, py0);
    let _ = write!(
        o,
        r#"<defs><clipPath id="plot-area-{k}"><rect x="{px0:.2}" y="{py0:.2}" width="{:.2}" height="{:.2}"/></clipPath></defs><g clip-path="url(#plot-area-{k})">"#,
        px1 - px0,
        py1 - py0
    );
    if chart.zero_line {
        let (a, yz) = map.px((x0, 0.0));
        let (b, _) = map.px((x1, 0.0));
        let _ = write!(
            o,
            r##"<line x1="{a:.2}" y1="{yz:.2}" x2="{b:.2}" y2="{yz:.2}" stroke="#969696" stroke-width="1"/>"##
        );
    }
    let band = (y0 - 0.5 * (y1 - y0), y1 + 0.5 * (y1 - y0));
    for cv in &curves {
        for piece in within_band(&cv.points, band) {
            o.push_str(&polyline(
                piece.into_iter().map(|p| map.px(p)),
                cv.color,
                cv.width,
                cv.dashed,
            ));
        }
    }
    for m in &markers {
        for &p in &m.points {
            let (x, y) = map.px(p);
            o.push_str(&circle(x, y, m.color));
        }
    }
    o.push_str("</g>");
    o.push_str(&legend.svg(&curves, &markers, corner, map.frame()));
    let (ax, ay) = area.get_base_pixel();
    let mid = f64::from(ax) + 0.5 * f64::from(w);
    let _ = write!(
        o,
        r##"<text x="{mid:.2}" y="{:.2}" text-anchor="middle" font-family="sans-serif" font-size="22" fill="#000000">{}</text>"##,
        f64::from(ay) + 32.0,
        escape(&chart.title)
    );
    if let Some(note) = &chart.note {
        let _ = write!(
            o,
            r##"<text x="{mid:.2}" y="{:.2}" text-anchor="middle" font-family="sans-serif" font-size="12" fill="#8C1C13">{}</text>"##,
            f64::from(ay) + 56.0,
            escape(note)
        );
    }
    Ok(o)
}

/// The runs of a curve inside the band lo ≤ y ≤ hi, each ending where the
/// curve crosses the band's edge. The band reaches past the visible y
/// range, so what shows is exact, and a curve running off to 1e9 never
/// becomes a pixel coordinate that a renderer cannot draw.
fn within_band(points: &[(f64, f64)], (lo, hi): (f64, f64)) -> Vec<Vec<(f64, f64)>> {
    let inside = |p: (f64, f64)| p.1 >= lo && p.1 <= hi;
    let cross = |a: (f64, f64), b: (f64, f64)| {
        let edge = if a.1 > hi || b.1 > hi { hi } else { lo };
        let t = (edge - a.1) / (b.1 - a.1);
        (a.0 + (b.0 - a.0) * t, edge)
    };
    let mut pieces = vec![];
    let mut run: Vec<(f64, f64)> = vec![];
    for (k, &p) in points.iter().enumerate() {
        let prev = k.checked_sub(1).map(|j| points[j]);
        match (prev, inside(p)) {
            (Some(q), true) if !inside(q) => run.push(cross(q, p)),
            (Some(q), false) if inside(q) => {
                run.push(cross(q, p));
                pieces.push(std::mem::take(&mut run));
            }
            _ => {}
        }
        if inside(p) {
            run.push(p);
        }
    }
    pieces.push(run);
    pieces.retain(|r| r.len() >= 2);
    pieces
}

/// Text escaped for SVG.
pub(crate) fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// `#RRGGBB`, as plotters writes colours.
pub(crate) fn hex(c: RGBColor) -> String {
    format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2)
}

/// An SVG polyline through pixel points, two decimals each.
fn polyline(
    points: impl Iterator<Item = (f64, f64)>,
    color: RGBColor,
    width: u32,
    dashed: bool,
) -> String {
    let pts: Vec<String> = points.map(|(x, y)| format!("{x:.2},{y:.2}")).collect();
    let dash = if dashed {
        format!(r#" stroke-dasharray="{},{}""#, 4 * width, 3 * width)
    } else {
        String::new()
    };
    format!(
        r#"<polyline fill="none" stroke="{}" stroke-width="{width}" stroke-linejoin="round"{dash} points="{}"/>"#,
        hex(color),
        pts.join(" ")
    )
}

fn circle(x: f64, y: f64, color: RGBColor) -> String {
    format!(
        r#"<circle cx="{x:.2}" cy="{y:.2}" r="5" fill="none" stroke="{}" stroke-width="2"/>"#,
        hex(color)
    )
}

/// Data to pixel coordinates as plotters maps them, without its rounding.
pub(super) struct PixelMap {
    x: (f64, f64, f64, f64),
    y: (f64, f64, f64, f64),
}

impl PixelMap {
    pub(super) fn of<DB: DrawingBackend>(
        c: &XyChart<'_, DB>,
        (x0, x1): (f64, f64),
        (y0, y1): (f64, f64),
    ) -> Self {
        let a = c.backend_coord(&(x0, y0));
        let b = c.backend_coord(&(x1, y1));
        Self {
            x: (x0, x1, f64::from(a.0), f64::from(b.0)),
            y: (y0, y1, f64::from(a.1), f64::from(b.1)),
        }
    }

    pub(super) fn px(&self, (x, y): (f64, f64)) -> (f64, f64) {
        let lerp =
            |(v0, v1, p0, p1): (f64, f64, f64, f64), v: f64| p0 + (p1 - p0) * (v - v0) / (v1 - v0);
        (lerp(self.x, x), lerp(self.y, y))
    }

    /// (left, top, right, bottom) \[px\].
    pub(super) fn frame(&self) -> (f64, f64, f64, f64) {
        (self.x.2, self.y.3, self.x.3, self.y.2)
    }
}

/// Where the legend sits inside the plotting area.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Corner {
    UpperRight,
    UpperLeft,
    LowerRight,
    LowerLeft,
}

/// The legend's size \[px\].
pub(super) struct LegendBox {
    w: f64,
    h: f64,
}

/// Inset of the legend from the frame \[px\].
const INSET: f64 = 10.0;

impl LegendBox {
    pub(super) fn new(curves: &[Curve], markers: &[Markers]) -> Self {
        let labels = curves
            .iter()
            .filter(|c| !c.label.is_empty())
            .map(|c| c.label.as_str())
            .chain(markers.iter().map(|m| m.label.as_str()));
        let (mut n, mut wmax) = (0, 0.0f64);
        for l in labels {
            n += 1;
            wmax = wmax.max(text_width(l, LEGEND_FONT));
        }
        Self {
            w: wmax + 52.0,
            h: LEGEND_ROW * f64::from(n) + 10.0,
        }
    }

    /// The box's (left, top) in a frame.
    fn origin(&self, corner: Corner, (l, t, r, b): (f64, f64, f64, f64)) -> (f64, f64) {
        match corner {
            Corner::UpperRight => (r - INSET - self.w, t + INSET),
            Corner::UpperLeft => (l + INSET, t + INSET),
            Corner::LowerRight => (r - INSET - self.w, b - INSET - self.h),
            Corner::LowerLeft => (l + INSET, b - INSET - self.h),
        }
    }

    /// The corner whose box no curve or marker crosses; when every corner
    /// is crossed, the upper right one with the y range raised until the
    /// curves pass below the box. Returns the corner and the top of the y
    /// range.
    pub(super) fn place(
        &self,
        curves: &[Curve],
        markers: &[Markers],
        (x0, x1): (f64, f64),
        (y0, y1): (f64, f64),
        (pw, ph): (f64, f64),
    ) -> (Corner, f64) {
        // Normalised pixel frame: (0, 0) top left, (pw, ph) bottom right.
        let to_px = |(x, y): (f64, f64)| ((x - x0) / (x1 - x0) * pw, (y1 - y) / (y1 - y0) * ph);
        let frame = (0.0, 0.0, pw, ph);
        let margin = 6.0;
        let crossings = |corner: Corner| {
            let (bx, by) = self.origin(corner, frame);
            let inside = |(x, y): (f64, f64)| {
                x >= bx - margin
                    && x <= bx + self.w + margin
                    && y >= by - margin
                    && y <= by + self.h + margin
            };
            let on_curves = curves.iter().map(|c| {
                c.points
                    .windows(2)
                    .filter(|w| {
                        let (a, b) = (to_px(w[0]), to_px(w[1]));
                        (0..=4).any(|k| {
                            let t = f64::from(k) / 4.0;
                            inside((a.0 + (b.0 - a.0) * t, a.1 + (b.1 - a.1) * t))
                        })
                    })
                    .count()
            });
            let on_markers = markers
                .iter()
                .map(|m| m.points.iter().filter(|&&p| inside(to_px(p))).count());
            on_curves.chain(on_markers).sum::<usize>()
        };
        for corner in [
            Corner::UpperRight,
            Corner::UpperLeft,
            Corner::LowerRight,
            Corner::LowerLeft,
        ] {
            if crossings(corner) == 0 {
                return (corner, y1);
            }
        }
        // Headroom: the curves keep the lower (ph − room) px.
        let room = self.h + INSET + 2.0 * margin;
        let keep = (ph - room).max(0.3 * ph);
        (Corner::UpperRight, y0 + (y1 - y0) * ph / keep)
    }

    pub(super) fn svg(
        &self,
        curves: &[Curve],
        markers: &[Markers],
        corner: Corner,
        frame: (f64, f64, f64, f64),
    ) -> String {
        if curves.is_empty() && markers.is_empty() {
            return String::new();
        }
        let (bx, by) = self.origin(corner, frame);
        let mut o = format!(
            r##"<rect x="{bx:.2}" y="{by:.2}" width="{:.2}" height="{:.2}" fill="#FFFFFF" fill-opacity="0.85" stroke="#000000" stroke-width="1"/>"##,
            self.w, self.h
        );
        let row = |k: usize| by + 5.0 + LEGEND_ROW * (k as f64 + 0.5);
        let labelled: Vec<&Curve> = curves.iter().filter(|c| !c.label.is_empty()).collect();
        for (k, cv) in labelled.iter().enumerate() {
            let y = row(k);
            let dash = if cv.dashed {
                format!(r#" stroke-dasharray="{},{}""#, 4 * cv.width, 3 * cv.width)
            } else {
                String::new()
            };
            let _ = write!(
                o,
                r#"<line x1="{:.2}" y1="{y:.2}" x2="{:.2}" y2="{y:.2}" stroke="{}" stroke-width="{}"{dash}/>"#,
                bx + 8.0,
                bx + 40.0,
                hex(cv.color),
                cv.width
            );
            o.push_str(&legend_text(bx + 46.0, y, &cv.label));
        }
        for (k, m) in markers.iter().enumerate() {
            let y = row(labelled.len() + k);
            o.push_str(&circle(bx + 24.0, y, m.color));
            o.push_str(&legend_text(bx + 46.0, y, &m.label));
        }
        o
    }
}

fn legend_text(x: f64, y: f64, text: &str) -> String {
    format!(
        r##"<text x="{x:.2}" y="{:.2}" font-family="sans-serif" font-size="{LEGEND_FONT}" fill="#000000">{}</text>"##,
        y + 0.35 * LEGEND_FONT,
        escape(text)
    )
}

/// The axes' ranges: every finite point with 5 % room (and y = 0 with the
/// zero line), but no wider in x than the curves need; y as the chart
/// fixes it when it does.
fn axis_ranges(
    curves: &[Curve],
    markers: &[Markers],
    chart: &LineChart,
) -> ((f64, f64), (f64, f64)) {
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
    let (y0, y1) = match chart.y_range {
        Some((a, b)) if a.is_finite() && b.is_finite() && b > a => (a, b),
        _ => padded(all().map(|p| p.1).chain(chart.zero_line.then_some(0.0))),
    };
    ((x0, x1), (y0, y1))
}

/// The chart of a line chart: f64 on both axes.
pub(super) type XyChart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_carry_the_decimals_of_their_step_only() {
        let f = tick_formatter(-2.5, 2.5);
        assert_eq!(f(&2.0), "2");
        assert_eq!(f(&2.5), "2.5");
        let f = tick_formatter(-3000.0, 3000.0);
        assert_eq!(f(&-1500.0), "-1500");
        assert_eq!(f(&-0.0), "0");
        let f = tick_formatter(0.0, 0.05);
        assert_eq!(f(&0.025), "0.025");
    }
}
