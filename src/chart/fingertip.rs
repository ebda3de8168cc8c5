//! A soft fingertip drawn in contact: the half disc flattened on the face,
//! the overlap that stands for its deformation, and the force arrows, in
//! the paper's colours.

use super::drawing::Shape;
use plotters::prelude::*;
use softgrasp_model::Vec2;
use std::f64::consts::PI;

/// Colour of the radial force F_r (red, as in the paper).
pub const RADIAL: RGBColor = RGBColor(215, 30, 30);
/// Colour of the shear force F_φ (blue, as in the paper).
pub const SHEAR: RGBColor = RGBColor(30, 90, 220);
/// Colour of the weight m g (black, as in the paper).
pub const WEIGHT: RGBColor = RGBColor(0, 0, 0);

/// A model vector \[mm\] as a drawing point \[mm\].
#[must_use]
pub fn pt(v: Vec2) -> (f64, f64) {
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
