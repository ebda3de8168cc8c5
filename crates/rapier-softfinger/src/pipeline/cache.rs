//! The frames a walk over a valid neighbour list reads as it goes: each is
//! read when the first of its pairs is evaluated, so that the contact finds
//! it fresh, and kept in a few locals instead of the frame arrays.

use super::driver::{StepClock, WorldRef};
use super::frame::{Frame, Frames};
use super::state::{FingerEntry, ObjectEntry};
use softgrasp_model::Vec2;

/// How many object frames are kept: an object's pairs usually lie close
/// together in the walk.
const RECENT_OBJECTS: usize = 4;

/// The current finger's frame (a finger's pairs are consecutive in the
/// walk) and the last few objects', with what the staleness test found.
pub(super) struct LazyFrames {
    finger_at: usize,
    finger: Frame,
    recent: [(usize, Frame); RECENT_OBJECTS],
    next_recent: usize,
    /// How many frames were read for the first time this step.
    pub(super) seen: usize,
    /// Whether any frame read moved far enough to make the list stale.
    pub(super) moved: bool,
}

/// The positions the neighbour list was built from \[world units\].
pub(super) struct ListReferences<'a> {
    pub(super) fingers: &'a [Vec2],
    pub(super) objects: &'a [Vec2],
}

impl LazyFrames {
    pub(super) fn new() -> Self {
        Self {
            finger_at: usize::MAX,
            finger: Frame::default(),
            recent: [(usize::MAX, Frame::default()); RECENT_OBJECTS],
            next_recent: 0,
            seen: 0,
            moved: false,
        }
    }

    /// The frames of the pair (`fi`, `oi`), read if not at hand; marks the
    /// ones read first in this step as seen in `frames` and tests them
    /// against the list's references.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub(super) fn pair(
        &mut self,
        (fi, oi): (usize, usize),
        (fingers, objects): (&[FingerEntry], &[ObjectEntry]),
        frames: &mut Frames,
        refs: &ListReferences,
        world: &WorldRef,
        clock: &StepClock,
    ) -> (&Frame, &Frame) {
        let (bodies, colliders) = (world.bodies, world.colliders);
        let (dt, alpha, stamp) = (clock.dt, clock.alpha, clock.stamp);
        if self.finger_at != fi {
            let e = &fingers[fi];
            self.finger
                .read(e.handle, Some(e.local), bodies, colliders, dt, alpha);
            self.finger_at = fi;
            if frames.seen_fingers[fi] != stamp {
                frames.seen_fingers[fi] = stamp;
                self.seen += 1;
                self.moved |= self.finger.moved_from(refs.fingers[fi], clock.limit2);
            }
        }
        let k = match self.recent.iter().position(|c| c.0 == oi) {
            Some(k) => k,
            None => {
                let k = self.next_recent;
                self.next_recent = (k + 1) % RECENT_OBJECTS;
                let (e, fr) = (&objects[oi], &mut self.recent[k].1);
                fr.read(e.handle, None, bodies, colliders, dt, alpha);
                self.recent[k].0 = oi;
                if frames.seen_objects[oi] != stamp {
                    frames.seen_objects[oi] = stamp;
                    self.seen += 1;
                    self.moved |= fr.moved_from(refs.objects[oi], clock.limit2);
                }
                k
            }
        };
        (&self.finger, &self.recent[k].1)
    }
}
