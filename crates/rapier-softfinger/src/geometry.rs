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
    vertices: Vec<Vec2>,
    /// Unit tangent of edge k (from vertex k to vertex k + 1).
    tangents: Vec<Vec2>,
    /// Length of edge k \[mm\].
    lengths: Vec<f64>,
    /// s at vertex k \[mm\].
    starts: Vec<f64>,
    perimeter: f64,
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
    /// vertices with non-zero edges.
    #[must_use]
    pub fn new(vertices: Vec<Vec2>) -> Option<Self> {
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
            perimeter: s,
        })
    }

    /// The vertices \[mm\].
    #[must_use]
    pub fn vertices(&self) -> &[Vec2] {
        &self.vertices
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
    pub fn touch(&self, c: Vec2) -> Touch {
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
            Feature::Vertex(_) => (point - c) * (1.0 / dist),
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

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> Outline {
        let v = |x, y| Vec2::new(x, y);
        Outline::new(vec![v(1.0, -1.0), v(1.0, 1.0), v(-1.0, 1.0), v(-1.0, -1.0)]).unwrap()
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
    fn perimeter_steps_wrap_the_short_way() {
        let o = square();
        assert_eq!(o.ds(7.5, 0.5), 1.0);
        assert_eq!(o.ds(0.5, 7.5), -1.0);
    }
}
