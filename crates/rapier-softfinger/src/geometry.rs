//! The object's outline in the model's units (mm, in the object collider's
//! frame) and the contact of a finger centre with it.

use crate::report::Feature;
use softgrasp_model::Vec2;

/// A convex outline, counter-clockwise, with the perimeter coordinate s of
/// each vertex: s increases along each edge's tangent t = k × n.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde-serialize",
    derive(serde::Serialize, serde::Deserialize)
)]
pub struct Outline {
    shape: Shape,
    /// Total perimeter \[mm\].
    perimeter: f64,
    /// Largest distance of a vertex from the origin \[mm\].
    bound: f64,
}

/// The two kinds of outline: a cuboid's needs its half extents alone (an
/// exact contact query without a memory access per contact), any other
/// convex polygon its edge arrays.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde-serialize",
    derive(serde::Serialize, serde::Deserialize)
)]
enum Shape {
    /// Half extents (hx, hy) \[mm\]; vertices in the order of
    /// [`cuboid_corners`].
    Cuboid {
        hx: f64,
        hy: f64,
    },
    Polygon(Polygon),
}

#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde-serialize",
    derive(serde::Serialize, serde::Deserialize)
)]
struct Polygon {
    vertices: Vec<Vec2>,
    /// Unit tangent of edge k (from vertex k to vertex k + 1).
    tangents: Vec<Vec2>,
    /// Length of edge k \[mm\].
    lengths: Vec<f64>,
    /// s at vertex k \[mm\].
    starts: Vec<f64>,
}

/// Where a finger centre meets the outline.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Touch {
    /// The feature touched.
    pub feature: Feature,
    /// The contact point on the outline \[mm\].
    pub point: Vec2,
    /// Unit contact direction from the finger centre into the object: −n on
    /// an edge, (vertex − centre)/|…| on a vertex.
    pub direction: Vec2,
    /// Signed distance centre → outline \[mm\]; ≤ 0 when the centre is inside.
    pub r_a: f64,
    /// Perimeter coordinate of the contact point \[mm\].
    pub s: f64,
}

impl Outline {
    /// An outline from CCW vertices \[mm\]. `None` unless it has at least three
    /// vertices with non-zero edges. Four vertices in the order of a cuboid's
    /// ([`Self::cuboid`]) make a cuboid outline: the same numbers, bit for
    /// bit, from a faster query.
    #[must_use]
    pub fn new(vertices: Vec<Vec2>) -> Option<Self> {
        let polygon = Polygon::new(vertices)?;
        let v = &polygon.vertices;
        if v.len() == 4 && v[0].x > 0.0 && v[0].y < 0.0 {
            let (hx, hy) = (v[0].x, -v[0].y);
            if v[..] == cuboid_corners(hx, hy).0 {
                return Self::cuboid(hx, hy);
            }
        }
        let bound = polygon
            .vertices
            .iter()
            .map(|p| p.dot(*p).sqrt())
            .fold(0.0, f64::max);
        let perimeter = polygon.lengths.iter().fold(0.0, |s, &l| s + l);
        Some(Self {
            shape: Shape::Polygon(polygon),
            perimeter,
            bound,
        })
    }

    /// The outline of a cuboid of half extents `hx`, `hy` \[mm\], centred on
    /// the origin. `None` unless both are finite and > 0.
    #[must_use]
    pub fn cuboid(hx: f64, hy: f64) -> Option<Self> {
        let ok = |h: f64| h > 0.0 && h.is_finite();
        if !(ok(hx) && ok(hy)) {
            return None;
        }
        let (lx, ly) = (hx + hx, hy + hy);
        if !(lx.is_finite() && ly.is_finite()) {
            return None;
        }
        let (vertices, starts) = cuboid_corners(hx, hy);
        // What a polygon of these vertices gives, in the same order.
        let perimeter = starts[3] + lx;
        let bound = vertices
            .iter()
            .map(|p| p.dot(*p).sqrt())
            .fold(0.0, f64::max);
        Some(Self {
            shape: Shape::Cuboid { hx, hy },
            perimeter,
            bound,
        })
    }

    /// The outline of a Rapier cuboid or convex polygon, in mm (`mm` per
    /// world unit); `None` for any other shape.
    pub(crate) fn from_shape(shape: &dyn crate::rapier::geometry::Shape, mm: f64) -> Option<Self> {
        use crate::convert::{f, v64};
        if let Some(c) = shape.as_cuboid() {
            Self::cuboid(f(c.half_extents.x) * mm, f(c.half_extents.y) * mm)
        } else if let Some(p) = shape.as_convex_polygon() {
            Self::new(p.points().iter().map(|&q| v64(q) * mm).collect())
        } else {
            None
        }
    }

    /// The vertices \[mm\], counter-clockwise.
    #[must_use]
    pub fn vertices(&self) -> Vec<Vec2> {
        match &self.shape {
            Shape::Cuboid { hx, hy } => cuboid_corners(*hx, *hy).0.to_vec(),
            Shape::Polygon(p) => p.vertices.clone(),
        }
    }

    /// Largest distance of a vertex from the origin \[mm\].
    #[must_use]
    pub fn bounding_radius(&self) -> f64 {
        self.bound
    }

    /// Total perimeter \[mm\].
    #[must_use]
    pub fn perimeter(&self) -> f64 {
        self.perimeter
    }

    /// The signed change of perimeter coordinate from `from` to `to`, the
    /// short way round \[mm\].
    #[must_use]
    pub fn ds(&self, from: f64, to: f64) -> f64 {
        let mut d = to - from;
        let half = 0.5 * self.perimeter;
        if d > half {
            d -= self.perimeter;
        } else if d < -half {
            d += self.perimeter;
        }
        d
    }

    /// The contact of a finger centre `c` \[mm\] with the outline: the closest
    /// point when `c` is outside, the foot on the nearest edge when inside.
    #[must_use]
    #[inline(always)]
    pub fn touch(&self, c: Vec2) -> Touch {
        match &self.shape {
            Shape::Cuboid { hx, hy } => touch_cuboid(c, *hx, *hy),
            Shape::Polygon(p) => p.touch(c),
        }
    }
}

impl Polygon {
    fn new(vertices: Vec<Vec2>) -> Option<Self> {
        let n = vertices.len();
        if n < 3 {
            return None;
        }
        let mut tangents = Vec::with_capacity(n);
        let mut lengths = Vec::with_capacity(n);
        let mut starts = Vec::with_capacity(n);
        let mut s = 0.0;
        for k in 0..n {
            let d = vertices[(k + 1) % n] - vertices[k];
            let len = d.norm();
            if !(len > 0.0 && len.is_finite()) {
                return None;
            }
            tangents.push(d * (1.0 / len));
            lengths.push(len);
            starts.push(s);
            s += len;
        }
        Some(Self {
            vertices,
            tangents,
            lengths,
            starts,
        })
    }

    /// [`Outline::touch`] for any convex outline.
    fn touch(&self, c: Vec2) -> Touch {
        let n = self.vertices.len();
        // Largest signed edge distance: > 0 outside; the nearest edge when inside.
        let mut best_edge = 0;
        let mut best_d = f64::NEG_INFINITY;
        for k in 0..n {
            let t = self.tangents[k];
            let normal = Vec2::new(t.y, -t.x);
            let d = (c - self.vertices[k]).dot(normal);
            if d > best_d {
                best_d = d;
                best_edge = k;
            }
        }
        if best_d <= 0.0 {
            let k = best_edge;
            let t = self.tangents[k];
            let normal = Vec2::new(t.y, -t.x);
            let along = (c - self.vertices[k]).dot(t).clamp(0.0, self.lengths[k]);
            return Touch {
                feature: Feature::Edge(k),
                point: self.vertices[k] + t * along,
                direction: -normal,
                r_a: best_d,
                s: self.starts[k] + along,
            };
        }
        // Outside: the closest point over all edges (segments).
        let mut best = (f64::INFINITY, Feature::Edge(0), Vec2::ZERO, 0.0);
        for k in 0..n {
            let t = self.tangents[k];
            let rel = c - self.vertices[k];
            let along = rel.dot(t);
            let (feature, point, s) = if along < 0.0 {
                (Feature::Vertex(k), self.vertices[k], self.starts[k])
            } else if along > self.lengths[k] {
                let j = (k + 1) % n;
                (Feature::Vertex(j), self.vertices[j], self.starts[j])
            } else {
                (
                    Feature::Edge(k),
                    self.vertices[k] + t * along,
                    self.starts[k] + along,
                )
            };
            let dist = (c - point).norm();
            if dist < best.0 {
                best = (dist, feature, point, s);
            }
        }
        let (dist, feature, point, s) = best;
        let direction = match feature {
            Feature::Edge(k) => {
                let t = self.tangents[k];
                Vec2::new(-t.y, t.x)
            }
            Feature::Vertex(_) if dist > 0.0 => (point - c) * (1.0 / dist),
            // The centre is the vertex itself, outside the polygon only by the
            // rounding of an edge distance: push out along that edge's normal.
            Feature::Vertex(_) => {
                let t = self.tangents[best_edge];
                Vec2::new(-t.y, t.x)
            }
        };
        Touch {
            feature,
            point,
            direction,
            r_a: dist,
            s,
        }
    }
}

/// [`Outline::touch`] for a cuboid of half extents (hx, hy) \[mm\]: bit for
/// bit what the polygon of its vertices gives (see [`cuboid_corners`]).
fn touch_cuboid(c: Vec2, hx: f64, hy: f64) -> Touch {
    let (vertices, starts) = cuboid_corners(hx, hy);
    let (dx, dy) = (c.x.abs() - hx, c.y.abs() - hy);
    // Edge k and the foot of c on it; s grows along t = k × n.
    let edge = |k: usize| -> (Feature, Vec2, Vec2, f64) {
        match k {
            0 => (
                Feature::Edge(0),
                Vec2::new(hx, c.y.clamp(-hy, hy)),
                Vec2::new(-1.0, 0.0),
                starts[0] + c.y.clamp(-hy, hy) + hy,
            ),
            1 => (
                Feature::Edge(1),
                Vec2::new(c.x.clamp(-hx, hx), hy),
                Vec2::new(0.0, -1.0),
                starts[1] + hx - c.x.clamp(-hx, hx),
            ),
            2 => (
                Feature::Edge(2),
                Vec2::new(-hx, c.y.clamp(-hy, hy)),
                Vec2::new(1.0, 0.0),
                starts[2] + hy - c.y.clamp(-hy, hy),
            ),
            _ => (
                Feature::Edge(3),
                Vec2::new(c.x.clamp(-hx, hx), -hy),
                Vec2::new(0.0, 1.0),
                starts[3] + c.x.clamp(-hx, hx) + hx,
            ),
        }
    };
    let x_face = if c.x >= 0.0 { 0 } else { 2 };
    let y_face = if c.y >= 0.0 { 1 } else { 3 };
    let (k, r_a) = if dx > 0.0 && dy > 0.0 {
        let k = match (c.x >= 0.0, c.y >= 0.0) {
            (true, false) => 0,
            (true, true) => 1,
            (false, true) => 2,
            (false, false) => 3,
        };
        let point = vertices[k];
        let dist = (dx * dx + dy * dy).sqrt();
        return Touch {
            feature: Feature::Vertex(k),
            point,
            direction: (point - c) * (1.0 / dist),
            r_a: dist,
            s: starts[k],
        };
    } else if dx > 0.0 || (dy <= 0.0 && dx >= dy) {
        (x_face, dx)
    } else {
        (y_face, dy)
    };
    let (feature, point, direction, s) = edge(k);
    Touch {
        feature,
        point,
        direction,
        r_a,
        s,
    }
}

/// A cuboid outline's vertices and the perimeter coordinates where its edges
/// start \[mm\], from its half extents: what [`Outline::new`] computes from
/// the vertices (hx, −hy), (hx, hy), (−hx, hy), (−hx, −hy), to the bit. Each
/// edge vector has one zero component and the other is ±2h exactly (h + h),
/// its length √((2h)²) is 2h exactly (the square root of a rounded square
/// returns the number), and the starts are the same sums in the same order.
#[inline]
fn cuboid_corners(hx: f64, hy: f64) -> ([Vec2; 4], [f64; 4]) {
    let (lx, ly) = (hx + hx, hy + hy);
    let s2 = ly + lx;
    (
        [
            Vec2::new(hx, -hy),
            Vec2::new(hx, hy),
            Vec2::new(-hx, hy),
            Vec2::new(-hx, -hy),
        ],
        [0.0, ly, s2, s2 + ly],
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> Outline {
        let v = |x, y| Vec2::new(x, y);
        Outline::new(vec![v(1.0, -1.0), v(1.0, 1.0), v(-1.0, 1.0), v(-1.0, -1.0)]).unwrap()
    }

    #[test]
    fn cuboid_corners_equal_the_outline_arrays_bit_for_bit() {
        // Half extents over many magnitudes and mantissas (a fixed LCG, so
        // the test is the same every run).
        let mut x = 0x2545_f491_4f6c_dd1du64;
        let mut next = || {
            x = x.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1);
            let m = 1.0 + (x >> 11) as f64 / (1u64 << 53) as f64;
            let e = ((x >> 3) % 40) as i32 - 20;
            m * 2f64.powi(e)
        };
        for _ in 0..10_000 {
            let (hx, hy) = (next(), next());
            let v = |x, y| Vec2::new(x, y);
            let o = Polygon::new(vec![v(hx, -hy), v(hx, hy), v(-hx, hy), v(-hx, -hy)]).unwrap();
            let (vertices, starts) = cuboid_corners(hx, hy);
            assert_eq!(&vertices[..], &o.vertices[..]);
            for (k, (a, b)) in starts.iter().zip(&o.starts).enumerate() {
                assert_eq!(a.to_bits(), b.to_bits(), "hx {hx} hy {hy} k {k}");
            }
            // The perimeter and the bound too.
            let cuboid = Outline::cuboid(hx, hy).unwrap();
            let polygon_perimeter = o.lengths.iter().fold(0.0, |s, &l| s + l);
            assert_eq!(cuboid.perimeter().to_bits(), polygon_perimeter.to_bits());
            assert_eq!(Outline::new(vertices.to_vec()), Some(cuboid));
        }
    }

    #[test]
    fn edge_contact_points_along_minus_n() {
        let t = square().touch(Vec2::new(3.0, 0.5));
        assert_eq!(t.feature, Feature::Edge(0));
        assert_eq!(t.point, Vec2::new(1.0, 0.5));
        assert_eq!(t.direction, Vec2::new(-1.0, 0.0));
        assert_eq!(t.r_a, 2.0);
        assert_eq!(t.s, 1.5);
    }

    #[test]
    fn vertex_contact_normal_runs_from_vertex_to_centre() {
        let t = square().touch(Vec2::new(2.0, 2.0));
        assert_eq!(t.feature, Feature::Vertex(1));
        assert!((t.direction.x + std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-15);
        assert!((t.r_a - 2f64.sqrt()).abs() < 1e-15);
    }

    #[test]
    fn centre_inside_takes_the_nearest_face_with_negative_distance() {
        let t = square().touch(Vec2::new(0.8, 0.0));
        assert_eq!(t.feature, Feature::Edge(0));
        assert!((t.r_a + 0.2).abs() < 1e-15);
    }

    #[test]
    fn the_cuboid_query_equals_the_polygon_query() {
        let o = Outline::new(vec![
            Vec2::new(2.0, -1.0),
            Vec2::new(2.0, 1.0),
            Vec2::new(-2.0, 1.0),
            Vec2::new(-2.0, -1.0),
        ])
        .unwrap();
        assert_eq!(o, Outline::cuboid(2.0, 1.0).unwrap());
        let p = Polygon::new(o.vertices()).unwrap();
        let mut seed = 12345u64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 8.0 - 4.0
        };
        for _ in 0..10_000 {
            let c = Vec2::new(next(), next());
            let (a, b) = (o.touch(c), p.touch(c));
            assert_eq!(a.feature, b.feature, "{c:?}");
            for (x, y) in [(a.point, b.point), (a.direction, b.direction)] {
                assert!((x - y).norm() < 1e-12, "{c:?}: {a:?} {b:?}");
            }
            assert!(
                (a.r_a - b.r_a).abs() < 1e-12 && (a.s - b.s).abs() < 1e-12,
                "{c:?}: {a:?} {b:?}"
            );
        }
    }

    #[test]
    fn perimeter_steps_wrap_the_short_way() {
        let o = square();
        assert_eq!(o.ds(7.5, 0.5), 1.0);
        assert_eq!(o.ds(0.5, 7.5), -1.0);
    }
}
