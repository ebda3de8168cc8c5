//! The neighbour list: the finger–object pairs whose bounding circles come
//! within a skin of each other, found on a uniform grid.

use super::SoftFingerPipeline;
use super::frame::{Frame, Frames};
use super::state::{GatherItem, Member, ObjectEntry};
use crate::rapier::prelude::*;
use softgrasp_model::Vec2;

impl SoftFingerPipeline {
    /// Rebuilds the neighbour list if it is stale: after a registration, or
    /// when a finger or object has moved by more than half the skin
    /// (`moved`), from the frames just read into `frames`.
    pub(super) fn update_neighbours(
        &mut self,
        frames: &Frames,
        cells: &mut Vec<(i64, i64, u32)>,
        moved: bool,
    ) {
        if self.neighbours_valid && !moved {
            return;
        }
        let mm = self.mm_per_unit();
        let max_r = self.max_finger_radius / mm;
        let skin = self.skin();
        // Rebuild on a grid of cells as wide as the largest reach.
        self.ref_fingers.clear();
        self.ref_fingers
            .extend(frames.fingers.iter().map(Frame::centre));
        self.ref_objects.clear();
        self.ref_objects
            .extend(frames.objects.iter().map(Frame::centre));
        let bound = |e: &ObjectEntry| e.outline.bounding_radius() / mm;
        let max_bound = self.objects.iter().map(bound).fold(0.0, f64::max);
        let cell = (max_bound + max_r + skin).max(1e-12);
        let cell_of = |p: Vec2| ((p.x / cell).floor() as i64, (p.y / cell).floor() as i64);
        cells.clear();
        for (oi, p) in self.ref_objects.iter().enumerate() {
            if p.is_finite() {
                let (cx, cy) = cell_of(*p);
                cells.push((cx, cy, oi as u32));
            }
        }
        cells.sort_unstable();
        self.neighbours.clear();
        for (fi, fe) in self.fingers.iter().enumerate() {
            let p = self.ref_fingers[fi];
            if !p.is_finite() {
                continue;
            }
            let reach_f = fe.fingertip.radius / mm + skin;
            let (cx, cy) = cell_of(p);
            let start = self.neighbours.len();
            for x in cx - 1..=cx + 1 {
                let lo = cells.partition_point(|c| (c.0, c.1) < (x, cy - 1));
                let hi = cells.partition_point(|c| (c.0, c.1) <= (x, cy + 1));
                for c in &cells[lo..hi] {
                    let oi = c.2 as usize;
                    let d = p - self.ref_objects[oi];
                    let oe = &self.objects[oi];
                    let reach = reach_f + bound(oe);
                    // A pair the user's collision groups exclude never
                    // touches (the groups are kept from registration).
                    if d.dot(d) < reach * reach && fe.user_groups.test(oe.user_groups) {
                        self.neighbours.push((fi as u32, oi as u32));
                    }
                }
            }
            self.neighbours[start..].sort_unstable();
        }
        self.neighbours_valid = true;
    }
}

/// The positions the neighbour list was built from \[world units\], and the
/// squared distance that makes it stale.
#[derive(Clone, Copy)]
pub(super) struct References<'a> {
    pub(super) fingers: &'a [Vec2],
    pub(super) objects: &'a [Vec2],
    pub(super) limit2: f64,
}

/// Reads every registered collider's frame into `frames`, for a rebuild of
/// the neighbour list, visiting the colliders in `order` (arena order: one
/// forward pass over Rapier's sets). With `refs`, returns whether any
/// collider moved by more than the limit or the number of colliders changed;
/// without, returns true.
pub(super) fn gather(
    frames: &mut Frames,
    order: &[GatherItem],
    (fingers, objects): (usize, usize),
    (bodies, colliders): (&RigidBodySet, &ColliderSet),
    dt: f64,
    alpha: f64,
    refs: Option<References>,
) -> bool {
    // `order` lists each collider once unless a stale registration shares an
    // arena slot with a newer one; then the stale one has no slot in `order`
    // and must read as missing, not keep last step's frame.
    let complete = order.len() == fingers + objects;
    let (out_f, out_o) = (&mut frames.fingers, &mut frames.objects);
    if !complete || out_f.len() != fingers {
        out_f.clear();
        out_f.resize(fingers, Frame::default());
    }
    if !complete || out_o.len() != objects {
        out_o.clear();
        out_o.resize(objects, Frame::default());
    }
    let check = refs.is_some();
    let (ref_f, ref_o, limit2) = refs.map_or((&[][..], &[][..], 0.0), |r| {
        (r.fingers, r.objects, r.limit2)
    });
    let mut moved = !check;
    for item in order {
        let (fr, r0) = match item.member {
            Member::Finger(i) => {
                let i = i as usize;
                let out = &mut out_f[i];
                out.read(item.handle, Some(item.local), bodies, colliders, dt, alpha);
                (&out_f[i], ref_f.get(i))
            }
            Member::Object(i) => {
                let i = i as usize;
                out_o[i].read(item.handle, None, bodies, colliders, dt, alpha);
                (&out_o[i], ref_o.get(i))
            }
        };
        if check && !moved {
            moved = r0.is_none_or(|&r0| fr.moved_from(r0, limit2));
        }
    }
    if let Some(r) = refs {
        moved = moved || r.fingers.len() != fingers || r.objects.len() != objects;
    }
    moved
}
