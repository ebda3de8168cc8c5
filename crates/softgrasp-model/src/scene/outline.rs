//! The object's outline, a rectangle or a polygon, and each contact's face
//! on it; also the uniform-density inertia of an outline.

use super::validate::{
    ANGLE_TOL, PRINTED_ANGLE_TOL_DEG, finite_at_most, positive_at_most, printed_length, same_length,
};
use super::{MAX_LENGTH, ObjectSpec};
use crate::contact::ContactSetup;
use crate::error::{InputError, show, show_exact};
use crate::vec2::Vec2;

/// A direction \[rad\] for a message, in degrees in [0, 360), rounded to 1e-9
/// deg so that 30° does not print as 29.999999999999996.
fn show_deg(angle: f64) -> String {
    let d = (angle.to_degrees().rem_euclid(360.0) * 1e9).round() / 1e9;
    show(if d >= 360.0 { 0.0 } else { d + 0.0 })
}

/// What each contact's file says about its face: `face_deg` as typed (or
/// defaulted), `face` and `h`.
pub(super) struct Typed {
    pub(super) deg: Vec<f64>,
    pub(super) face: Vec<Option<usize>>,
    pub(super) h: Vec<Option<f64>>,
}

/// The error for a `face` index that the outline does not have.
fn no_such_face(i: usize, k: usize, n: usize, what: &str) -> InputError {
    InputError::new(
        format!("contacts[{i}].face"),
        k,
        format!("must be an edge index in 0..={} ({what})", n - 1),
    )
}

/// The error for `face` and `face_deg` that name different faces.
fn faces_disagree(i: usize, k: usize, deg: f64, normal: f64) -> InputError {
    InputError::new(
        format!("contacts[{i}].face_deg"),
        show_exact(deg),
        format!(
            "names another face than contacts[{i}].face = {k}, whose outward normal is at {} deg",
            show_deg(normal)
        ),
    )
}

/// The rectangle of a scene without a polygon; sets each contact's face
/// extent and returns the outline and each contact's edge.
pub(super) fn rectangle(
    obj: &ObjectSpec,
    typed: &Typed,
    setups: &mut [ContactSetup],
) -> Result<(Vec<Vec2>, Vec<usize>), InputError> {
    let height = match obj.height {
        Some(h) => positive_at_most("object.height", h, 2.0 * MAX_LENGTH, "mm")?,
        None => {
            return Err(InputError::new(
                "object.height",
                "",
                "missing: required unless object.polygon is given",
            ));
        }
    };
    if let Some(w) = obj.width {
        positive_at_most("object.width", w, 2.0 * MAX_LENGTH, "mm")?;
    }
    let faces = rectangle_faces(typed, setups)?;
    let (h_right, h_left) = rectangle_sides(obj, typed, setups, &faces)?;
    let (x0, x1, y) = (-h_left, h_right, height / 2.0);
    let polygon = vec![
        Vec2::new(x1, -y),
        Vec2::new(x1, y),
        Vec2::new(x0, y),
        Vec2::new(x0, -y),
    ];
    finish_contacts(&polygon, &faces, &typed.h, setups)?;
    Ok((polygon, faces))
}

/// Each contact's face of a rectangle (0 right, 1 top, 2 left, 3 bottom),
/// by `face`, by `face_deg` (a multiple of 90 deg, within the tolerance a
/// printed angle passes), or both when they agree.
fn rectangle_faces(typed: &Typed, setups: &mut [ContactSetup]) -> Result<Vec<usize>, InputError> {
    let typed_deg = &typed.deg;
    // Face index k: outward normal at 90k degrees; 0 right, 1 top, 2 left, 3 bottom.
    let mut faces = Vec::with_capacity(setups.len());
    for (i, s) in setups.iter_mut().enumerate() {
        let by_deg = if s.face_angle.is_nan() {
            None
        } else {
            let deg = s.face_angle.to_degrees();
            let k = (deg / 90.0).round();
            let off = (deg - 90.0 * k).abs();
            if off > PRINTED_ANGLE_TOL_DEG {
                return Err(InputError::new(
                    format!("contacts[{i}].face_deg"),
                    show(typed_deg[i]),
                    "a rectangle object has faces at 0, 90, 180 and 270 deg; give object.polygon for others",
                ));
            }
            if off > 1e-9 {
                s.face_angle = (90.0 * k).to_radians();
            }
            Some((k as usize) % 4)
        };
        let face = match (typed.face[i], by_deg) {
            (Some(k), _) if k >= 4 => {
                return Err(no_such_face(
                    i,
                    k,
                    4,
                    "a rectangle: 0 right, 1 top, 2 left, 3 bottom",
                ));
            }
            (Some(k), Some(d)) if k != d => {
                return Err(faces_disagree(
                    i,
                    k,
                    typed_deg[i],
                    (90.0 * k as f64).to_radians(),
                ));
            }
            (Some(k), None) => {
                s.face_angle = (90.0 * k as f64).to_radians();
                k
            }
            (_, Some(d)) => d,
            (None, None) => {
                return Err(InputError::new(
                    format!("contacts[{i}].face_deg"),
                    "",
                    "missing: give face_deg or face",
                ));
            }
        };
        faces.push(face);
    }
    Ok(faces)
}

/// The distances \[mm\] of a rectangle's right and left faces from the COM:
/// the h of the contacts on them (one h a face), or what `object.width`
/// leaves.
fn rectangle_sides(
    obj: &ObjectSpec,
    typed: &Typed,
    setups: &[ContactSetup],
    faces: &[usize],
) -> Result<(f64, f64), InputError> {
    // A rectangle's faces come from the contacts' h; only a polygon fixes
    // them all by itself.
    if let Some(i) = typed.h.iter().position(Option::is_none) {
        return Err(InputError::new(
            format!("contacts[{i}].h"),
            "",
            "missing: this field is required",
        ));
    }
    let side_h = |face: usize| -> Result<Option<f64>, InputError> {
        let mut found: Option<(usize, f64)> = None;
        for (i, (s, &f)) in setups.iter().zip(faces).enumerate() {
            if f != face {
                continue;
            }
            match found {
                None => found = Some((i, s.h)),
                Some((j, h)) if !same_length(h, s.h) => {
                    return Err(InputError::new(
                        format!("contacts[{i}].h"),
                        show(s.h),
                        format!(
                            "contacts on one face of a rectangle share its h, and contacts[{j}].h = {}",
                            show_exact(h)
                        ),
                    ));
                }
                _ => {}
            }
        }
        Ok(found.map(|f| f.1))
    };
    let (h_right, h_left) = match (side_h(0)?, side_h(2)?, obj.width) {
        (Some(r), Some(l), Some(w)) => {
            if !same_length(w, r + l) {
                return Err(InputError::new(
                    "object.width",
                    show(w),
                    format!(
                        "must equal the sum of the h of the faces at 0 and 180 deg, {} mm",
                        show_exact(r + l)
                    ),
                ));
            }
            (r, l)
        }
        (Some(r), Some(l), None) => (r, l),
        (Some(r), None, Some(w)) | (None, Some(r), Some(w)) if w <= r => {
            return Err(InputError::new(
                "object.width",
                show(w),
                format!(
                    "must exceed the h of the one side face in contact, {} mm",
                    show_exact(r)
                ),
            ));
        }
        (Some(r), None, Some(w)) => (r, w - r),
        (None, Some(l), Some(w)) => (w - l, l),
        (Some(r), None, None) => (r, r),
        (None, Some(l), None) => (l, l),
        (None, None, Some(w)) => (w / 2.0, w / 2.0),
        (None, None, None) => {
            return Err(InputError::new(
                "object.width",
                "",
                "missing: required when no contact lies on the faces at 0 or 180 deg",
            ));
        }
    };
    Ok((h_right, h_left))
}

/// Checks that each contact's h is its edge's distance and `l` lies on the
/// edge; sets the face extents.
fn finish_contacts(
    polygon: &[Vec2],
    edges: &[usize],
    typed_h: &[Option<f64>],
    setups: &mut [ContactSetup],
) -> Result<(), InputError> {
    for (i, (s, &e)) in setups.iter_mut().zip(edges).enumerate() {
        let (a, b) = (polygon[e], polygon[(e + 1) % polygon.len()]);
        let d = b - a;
        let t = d * (1.0 / d.norm());
        let n = Vec2::new(t.y, -t.x);
        let dist = a.dot(n);
        match typed_h[i] {
            None => s.h = dist,
            Some(h) if same_length(dist, h) => {}
            Some(h) if printed_length(dist, h) => s.h = dist,
            Some(h) => {
                return Err(InputError::new(
                    format!("contacts[{i}].h"),
                    show(h),
                    format!(
                        "its face (outward normal at {} deg) lies {} mm from the COM",
                        show_deg(n.angle()),
                        show_exact(dist)
                    ),
                ));
            }
        }
        let (s_a, s_b) = (a.dot(t), b.dot(t));
        if !(s.l > s_a && s.l < s_b) {
            return Err(InputError::new(
                format!("contacts[{i}].l"),
                show(s.l),
                format!(
                    "must lie inside its face, which spans ({}, {}) mm along the face",
                    show_exact(s_a),
                    show_exact(s_b)
                ),
            ));
        }
        s.face_extent = Some((s_a, s_b));
    }
    Ok(())
}

/// The outline of a scene with a polygon: checks it (at least three
/// vertices, finite, convex and counter-clockwise around the COM, matching
/// any width and height given) and finds each contact's edge.
pub(super) fn polygon(
    obj: &ObjectSpec,
    raw: &[[f64; 2]],
    typed: &Typed,
    setups: &mut [ContactSetup],
) -> Result<(Vec<Vec2>, Vec<usize>), InputError> {
    let n = raw.len();
    if n < 3 {
        return Err(InputError::new(
            "object.polygon",
            format!("{n} vertices"),
            "needs at least 3 vertices",
        ));
    }
    let mut v = Vec::with_capacity(n);
    for (i, p) in raw.iter().enumerate() {
        finite_at_most(&format!("object.polygon[{i}][0]"), p[0], MAX_LENGTH, "mm")?;
        finite_at_most(&format!("object.polygon[{i}][1]"), p[1], MAX_LENGTH, "mm")?;
        v.push(Vec2::new(p[0], p[1]));
    }
    check_convex(&v)?;
    check_extent(obj, &v)?;
    let edges = polygon_edges(&v, typed, setups)?;
    finish_contacts(&v, &edges, &typed.h, setups)?;
    Ok((v, edges))
}

/// A polygon's vertices are distinct, turn left at every vertex, wind
/// once, and hold the COM (the origin) strictly inside.
fn check_convex(v: &[Vec2]) -> Result<(), InputError> {
    let n = v.len();
    let scale = v.iter().map(|p| p.norm()).fold(0.0, f64::max).max(1e-300);
    // Repeated vertices first: they would otherwise show as a straight turn.
    for i in 0..n {
        let (a, b) = (v[i], v[(i + 1) % n]);
        if (b - a).norm() <= 1e-12 * scale {
            return Err(InputError::new(
                format!("object.polygon[{}]", (i + 1) % n),
                format!("[{}, {}]", show(b.x), show(b.y)),
                format!("repeats vertex {i}"),
            ));
        }
    }
    let mut turning = 0.0;
    for i in 0..n {
        let (a, b, c) = (v[i], v[(i + 1) % n], v[(i + 2) % n]);
        let (e1, e2) = (b - a, c - b);
        let cross = e1.cross(e2);
        if cross <= 1e-12 * scale * scale {
            let why = if v.windows(2).map(|w| w[0].cross(w[1])).sum::<f64>() + v[n - 1].cross(v[0])
                < 0.0
            {
                "the polygon is clockwise or not convex: list its vertices counter-clockwise, convex, no three in a line"
            } else {
                "the polygon is not strictly convex here: every turn must be to the left, no three vertices in a line"
            };
            return Err(InputError::new(
                format!("object.polygon[{}]", (i + 1) % n),
                format!("[{}, {}]", show(b.x), show(b.y)),
                why,
            ));
        }
        turning += cross.atan2(e1.dot(e2));
    }
    if (turning - std::f64::consts::TAU).abs() > 1e-6 {
        return Err(InputError::new(
            "object.polygon",
            format!("{n} vertices"),
            "winds around more than once: list the vertices of a convex polygon once, counter-clockwise",
        ));
    }
    for i in 0..n {
        let (a, b) = (v[i], v[(i + 1) % n]);
        if a.cross(b) <= 0.0 {
            return Err(InputError::new(
                "object.polygon",
                format!("{n} vertices"),
                "must contain the COM, the origin, strictly inside",
            ));
        }
    }
    Ok(())
}

/// A width or height given beside a polygon must be the polygon's.
fn check_extent(obj: &ObjectSpec, v: &[Vec2]) -> Result<(), InputError> {
    let (xmin, xmax) = v.iter().fold((f64::MAX, f64::MIN), |(lo, hi), p| {
        (lo.min(p.x), hi.max(p.x))
    });
    let (ymin, ymax) = v.iter().fold((f64::MAX, f64::MIN), |(lo, hi), p| {
        (lo.min(p.y), hi.max(p.y))
    });
    if let Some(h) = obj.height {
        positive_at_most("object.height", h, 2.0 * MAX_LENGTH, "mm")?;
        if !same_length(h, ymax - ymin) {
            return Err(InputError::new(
                "object.height",
                show(h),
                format!(
                    "must match the polygon's height, {} mm",
                    show_exact(ymax - ymin)
                ),
            ));
        }
    }
    if let Some(w) = obj.width {
        positive_at_most("object.width", w, 2.0 * MAX_LENGTH, "mm")?;
        if !same_length(w, xmax - xmin) {
            return Err(InputError::new(
                "object.width",
                show(w),
                format!(
                    "must match the polygon's width, {} mm",
                    show_exact(xmax - xmin)
                ),
            ));
        }
    }
    Ok(())
}

/// Each contact's edge of the polygon: by `face`, by the normal nearest to
/// `face_deg` within the tolerance a printed angle passes, or both when they
/// agree; `face_deg` is set to the edge's normal.
fn polygon_edges(
    v: &[Vec2],
    typed: &Typed,
    setups: &mut [ContactSetup],
) -> Result<Vec<usize>, InputError> {
    let typed_deg = &typed.deg;
    let n = v.len();
    let normals: Vec<f64> = (0..n)
        .map(|i| {
            let d = v[(i + 1) % n] - v[i];
            Vec2::new(d.y, -d.x).angle()
        })
        .collect();
    let mut edges = Vec::with_capacity(setups.len());
    for (i, s) in setups.iter_mut().enumerate() {
        // The nearest edge normal to the typed direction, and how far it is.
        let nearest = (!s.face_angle.is_nan()).then(|| {
            (0..n)
                .map(|e| (e, crate::world::wrap_pi(normals[e] - s.face_angle).abs()))
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .expect("at least 3 edges")
        });
        let edge = match (typed.face[i], nearest) {
            (Some(k), _) if k >= n => {
                return Err(no_such_face(i, k, n, "of object.polygon"));
            }
            (Some(k), Some(_))
                if crate::world::wrap_pi(normals[k] - s.face_angle).abs()
                    > PRINTED_ANGLE_TOL_DEG.to_radians() =>
            {
                return Err(faces_disagree(i, k, typed_deg[i], normals[k]));
            }
            (Some(k), Some((_, off))) => {
                if off > ANGLE_TOL {
                    s.face_angle = normals[k];
                }
                k
            }
            (Some(k), None) => {
                s.face_angle = normals[k];
                k
            }
            (None, Some((e, off))) if off <= ANGLE_TOL => e,
            (None, Some((e, off))) if off <= PRINTED_ANGLE_TOL_DEG.to_radians() => {
                s.face_angle = normals[e];
                e
            }
            (None, _) => {
                let list: Vec<String> = normals.iter().map(|&a| show_deg(a)).collect();
                return Err(InputError::new(
                    format!("contacts[{i}].face_deg"),
                    show(typed_deg[i]),
                    format!(
                        "no edge of object.polygon has this outward normal; its edges' normals are at [{}] deg",
                        list.join(", ")
                    ),
                ));
            }
        };
        edges.push(edge);
    }
    Ok(edges)
}

/// Moment of inertia about the origin \[kg·mm²\] of a polygon of uniform
/// density and total mass `mass` \[kg\] (the centroid's inertia plus m d²).
#[must_use]
pub fn uniform_inertia(polygon: &[Vec2], mass: f64) -> f64 {
    let n = polygon.len();
    let (mut area2, mut j) = (0.0, 0.0);
    for i in 0..n {
        let (a, b) = (polygon[i], polygon[(i + 1) % n]);
        let c = a.cross(b);
        area2 += c;
        j += c * (a.dot(a) + a.dot(b) + b.dot(b));
    }
    // J = Σ c (a² + a·b + b²) / 12 is the second moment of area about the
    // origin; the area is Σ c / 2, so the density is m / area.
    mass * (j / 12.0) / (area2 / 2.0)
}
