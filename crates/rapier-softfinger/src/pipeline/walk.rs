//! The walk over the finger–object pairs: the neighbour list and the
//! contacts, both in (finger, object) order, merged into one pass.

use super::SoftFingerPipeline;
use super::cache::{LazyFrames, ListReferences};
use super::driver::{StepClock, WorldRef};
use super::evaluation::{EvalContext, Outcome};
use super::frame::Frame;
use super::neighbours::gather;
use super::state::{ContactDyn, Member, Scratch};
use crate::report::{ContactEvent, ContactReport};

/// The contacts' reports, states and events, apart from what their
/// evaluation reads.
pub(super) struct Contacts<'a> {
    pub(super) reports: &'a mut [ContactReport],
    pub(super) states: &'a mut [ContactDyn],
    pub(super) events: &'a mut Vec<ContactEvent>,
}

/// What the walk found.
pub(super) struct Walk {
    /// The largest ω² of any contact's bodies.
    pub(super) omega_max2: f64,
    /// Some contact ended.
    pub(super) any_dead: bool,
    /// How many frames the walk read (each once).
    pub(super) seen: usize,
    /// Some frame the walk read moved enough to make the list stale.
    pub(super) moved: bool,
}

/// The next pair of the merged walk and its contact's index, if it is one:
/// every contact is a neighbour pair unless the list was just rebuilt
/// without it.
fn next_pair(
    neighbours: &[(u32, u32)],
    states: &[ContactDyn],
    (i, j): &mut (usize, usize),
) -> Option<((u32, u32), Option<usize>)> {
    let nk = neighbours.get(*i).copied();
    let ck = states.get(*j).map(|s| (s.fi, s.oi));
    Some(match (nk, ck) {
        (None, None) => return None,
        (Some(a), Some(b)) if a == b => {
            *i += 1;
            *j += 1;
            (a, Some(*j - 1))
        }
        (Some(a), Some(b)) if a < b => {
            *i += 1;
            (a, None)
        }
        (Some(a), None) => {
            *i += 1;
            (a, None)
        }
        (_, Some(b)) => {
            *j += 1;
            (b, Some(*j - 1))
        }
    })
}

impl SoftFingerPipeline {
    /// The pipeline split into what a contact's evaluation reads, the
    /// contacts it writes, the neighbour list and its references.
    pub(super) fn parts<'a>(
        &'a mut self,
        world: &WorldRef<'a>,
        stamp: u32,
    ) -> (
        EvalContext<'a>,
        Contacts<'a>,
        &'a [(u32, u32)],
        ListReferences<'a>,
    ) {
        let mm = self.mm_per_unit();
        let meters_per_unit = self.meters_per_unit;
        let Self {
            fingers,
            objects,
            presets,
            reports,
            states,
            events,
            neighbours,
            ref_fingers,
            ref_objects,
            ..
        } = self;
        let ctx = EvalContext {
            fingers,
            objects,
            presets,
            mm,
            inv_mm: 1.0 / mm,
            meters_per_unit,
            inv_meters_per_unit: 1.0 / meters_per_unit,
            bodies: world.bodies,
            colliders: world.colliders,
            user_hooks: world.user_hooks,
            stamp,
        };
        let contacts = Contacts {
            reports,
            states,
            events,
        };
        let refs = ListReferences {
            fingers: ref_fingers,
            objects: ref_objects,
        };
        (ctx, contacts, neighbours, refs)
    }

    /// Evaluates every neighbour pair and every contact. With a valid list
    /// (`clock.lazy`) each frame is read when its first pair is evaluated;
    /// otherwise all were read before.
    ///
    /// Out of line: inlined into `begin_step` beside the rarer stages, its
    /// loop kept more of its values on the stack.
    #[inline(never)]
    pub(super) fn walk_pairs(
        &mut self,
        scratch: &mut Scratch,
        world: &WorldRef,
        clock: &StepClock,
    ) -> Walk {
        let (ctx, contacts, neighbours, refs) = self.parts(world, clock.stamp);
        let Scratch {
            frames,
            loads,
            additions,
            ..
        } = scratch;
        let mut cache = LazyFrames::new();
        let (mut omega_max2, mut any_dead) = (0.0f64, false);
        let mut at = (0usize, 0usize);
        while let Some((pair, old)) = next_pair(neighbours, contacts.states, &mut at) {
            let (fi, oi) = (pair.0 as usize, pair.1 as usize);
            let pair_frames = if clock.lazy {
                let entries = (ctx.fingers, ctx.objects);
                cache.pair((fi, oi), entries, frames, &refs, world, clock)
            } else {
                (&frames.fingers[fi], &frames.objects[oi])
            };
            let outcome = match old {
                Some(k) => {
                    let slot = (&mut contacts.reports[k], &mut contacts.states[k]);
                    ctx.evaluate(pair, pair_frames, Some(slot), loads, |_, _| {})
                }
                None => {
                    let (events, additions) = (&mut *contacts.events, &mut *additions);
                    ctx.evaluate(pair, pair_frames, None, loads, |rep, st| {
                        events.push(ContactEvent::Started {
                            finger: rep.finger,
                            object: rep.object,
                        });
                        additions.push((rep, st));
                    })
                }
            };
            match (outcome, old) {
                (Outcome::Touching(w2), _) => omega_max2 = omega_max2.max(w2),
                (Outcome::Asleep, Some(k)) => contacts.reports[k].flags.started = false,
                (Outcome::None, Some(k)) => {
                    contacts.events.push(ContactEvent::Ended {
                        finger: contacts.reports[k].finger,
                        object: contacts.reports[k].object,
                    });
                    contacts.states[k].dead = true;
                    any_dead = true;
                }
                (Outcome::Asleep | Outcome::None, None) => {}
            }
        }
        Walk {
            omega_max2,
            any_dead,
            seen: cache.seen,
            moved: cache.moved,
        }
    }

    /// Reads the frames no pair needed, in arena order, for the staleness
    /// test alone; returns whether any moved enough to make the list stale.
    pub(super) fn unseen_frames_moved(
        &self,
        scratch: &Scratch,
        world: &WorldRef,
        clock: &StepClock,
    ) -> bool {
        let frames = &scratch.frames;
        let mut moved = false;
        for item in &self.gather_order {
            let (local, r0) = match item.member {
                Member::Finger(i) if frames.seen_fingers[i as usize] != clock.stamp => {
                    (Some(item.local), self.ref_fingers[i as usize])
                }
                Member::Object(i) if frames.seen_objects[i as usize] != clock.stamp => {
                    (None, self.ref_objects[i as usize])
                }
                _ => continue,
            };
            let mut frame = Frame::default();
            let (bodies, colliders) = (world.bodies, world.colliders);
            frame.read(item.handle, local, bodies, colliders, clock.dt, clock.alpha);
            moved |= frame.moved_from(r0, clock.limit2);
        }
        moved
    }

    /// The list went stale during the walk: rebuilds it from this step's
    /// frames and evaluates the pairs it gained, those neither in the old
    /// list nor contacts already (the walk evaluated both; a contact is
    /// always a pair of the old list, so the second test only guards
    /// against starting a contact twice).
    pub(super) fn start_gained_pairs(
        &mut self,
        scratch: &mut Scratch,
        world: &WorldRef,
        clock: &StepClock,
        omega_max2: &mut f64,
    ) {
        std::mem::swap(&mut self.neighbours, &mut scratch.old_neighbours);
        let counts = (self.fingers.len(), self.objects.len());
        let sets = (world.bodies, world.colliders);
        let frames = &mut scratch.frames;
        gather(
            frames,
            &self.gather_order,
            counts,
            sets,
            clock.dt,
            clock.alpha,
            None,
        );
        self.update_neighbours(&scratch.frames, &mut scratch.cells, true);
        let old_list = std::mem::take(&mut scratch.old_neighbours);
        let (ctx, contacts, neighbours, _) = self.parts(world, clock.stamp);
        let Scratch {
            frames,
            loads,
            additions,
            ..
        } = scratch;
        let states = &*contacts.states;
        let (mut a, mut b) = (0usize, 0usize);
        for &pair in neighbours {
            while old_list.get(a).is_some_and(|&q| q < pair) {
                a += 1;
            }
            while states.get(b).is_some_and(|s| (s.fi, s.oi) < pair) {
                b += 1;
            }
            if old_list.get(a) == Some(&pair) || states.get(b).is_some_and(|s| (s.fi, s.oi) == pair)
            {
                continue;
            }
            let pair_frames = (
                &frames.fingers[pair.0 as usize],
                &frames.objects[pair.1 as usize],
            );
            let (events, additions) = (&mut *contacts.events, &mut *additions);
            let outcome = ctx.evaluate(pair, pair_frames, None, loads, |rep, st| {
                events.push(ContactEvent::Started {
                    finger: rep.finger,
                    object: rep.object,
                });
                additions.push((rep, st));
            });
            if let Outcome::Touching(w2) = outcome {
                *omega_max2 = omega_max2.max(w2);
            }
        }
        scratch.old_neighbours = old_list;
    }

    /// Drops the contacts that ended in the walk.
    pub(super) fn drop_ended_contacts(&mut self) {
        let mut k = 0;
        for j in 0..self.states.len() {
            if !self.states[j].dead {
                self.states[k] = self.states[j];
                self.reports[k] = self.reports[j];
                k += 1;
            }
        }
        self.states.truncate(k);
        self.reports.truncate(k);
    }

    /// Inserts the contacts that started in this step into the sorted lists.
    pub(super) fn merge_started_contacts(&mut self, scratch: &mut Scratch) {
        let (reports, states) = (&mut self.reports, &mut self.states);
        scratch.additions.sort_by_key(|(_, s)| (s.fi, s.oi));
        scratch.merged_reports.clear();
        scratch.merged_states.clear();
        let (mut a, mut b) = (0, 0);
        while a < states.len() || b < scratch.additions.len() {
            let take_old = b >= scratch.additions.len()
                || (a < states.len()
                    && (states[a].fi, states[a].oi)
                        < (scratch.additions[b].1.fi, scratch.additions[b].1.oi));
            if take_old {
                scratch.merged_reports.push(reports[a]);
                scratch.merged_states.push(states[a]);
                a += 1;
            } else {
                scratch.merged_reports.push(scratch.additions[b].0);
                scratch.merged_states.push(scratch.additions[b].1);
                b += 1;
            }
        }
        std::mem::swap(reports, &mut scratch.merged_reports);
        std::mem::swap(states, &mut scratch.merged_states);
    }
}
