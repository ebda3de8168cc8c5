//! One finger–object pair at one step: the contact's geometry, its rolling,
//! the force law of the model crate, and the loads it puts on the bodies.
//!
//! Names carry their frame, as in Drake: W the world, O the object
//! collider's frame, F the finger frame Σ_F; `p_WP` is the contact point P
//! in W, `u_O` the contact direction in O. Lengths without a unit in their
//! name are in world units; those of the model end in `_mm` or are the
//! model's own symbols (r_a, δ_r, s in mm).

// Frame-carrying names keep the frame letters upper case.
#![allow(non_snake_case)]

use super::config::{DEEP_FRACTION, KEEP_AWAKE_FRACTION};
use super::frame::Frame;
use super::math::{atan2, rotate, rotate_back, turn_angle};
use super::state::{ContactDyn, FingerEntry, Load, Loads, ObjectEntry, Preset};
use crate::convert::{r, v64, vr};
use crate::geometry::Touch;
use crate::rapier::prelude::*;
use crate::report::{ContactFlags, ContactReport};
use softgrasp_model::Vec2;
use softgrasp_model::fingertip::{at_base, friction_cap, regularised_phi, shear_weight};
use softgrasp_model::rolling::rolling_step;
use softgrasp_model::world::wrap_pi;
use std::f64::consts::PI;

/// What became of a pair at this step.
pub(super) enum Outcome {
    /// In contact (the new report and state were written): the largest ω²
    /// of its bodies.
    Touching(f64),
    /// Nothing moved: the contact is kept as it was.
    Asleep,
    /// Not in contact.
    None,
}

/// What a pair's evaluation reads besides its two frames.
pub(super) struct EvalContext<'a> {
    pub(super) fingers: &'a [FingerEntry],
    pub(super) objects: &'a [ObjectEntry],
    pub(super) presets: &'a [Preset],
    /// mm per world unit, and its reciprocal.
    pub(super) mm: f64,
    pub(super) inv_mm: f64,
    pub(super) meters_per_unit: f64,
    pub(super) inv_meters_per_unit: f64,
    pub(super) bodies: &'a RigidBodySet,
    pub(super) colliders: &'a ColliderSet,
    pub(super) user_hooks: &'a dyn PhysicsHooks,
    pub(super) stamp: u32,
}

/// Adds a load to a body's entry of this step, creating it on first touch;
/// returns the body's accumulated ω² (an entry per body keeps it).
#[inline(always)]
fn add_load(
    loads: &mut Loads,
    stamp: u32,
    body: RigidBodyHandle,
    force: Vec2,
    torque: f64,
    omega2: f64,
) -> f64 {
    let i = body.0.into_raw_parts().0 as usize;
    if loads.body_stamp.len() <= i {
        loads.body_stamp.resize(i + 1, (0, 0));
    }
    let slot = &mut loads.body_stamp[i];
    if slot.0 == stamp {
        let l = &mut loads.loads[slot.1 as usize];
        l.force = l.force + force;
        l.torque += torque;
        l.omega2 += omega2;
        l.omega2
    } else {
        *slot = (stamp, loads.loads.len() as u32);
        // As accumulated from 0 (which turns −0 into +0).
        let omega2 = 0.0 + omega2;
        loads.loads.push(Load {
            body,
            force,
            torque,
            omega2,
        });
        omega2
    }
}

/// Whether a frame's body is one the contact loads: present and not fixed.
fn loaded(frame: &Frame) -> bool {
    frame.body().is_some() && frame.ty != RigidBodyType::Fixed
}

impl EvalContext<'_> {
    /// Whether Rapier would let this pair touch: both colliders present,
    /// solver groups, collision types and the user's contact-pair filter.
    #[inline(always)]
    fn admits(
        &self,
        finger: &FingerEntry,
        object: &ObjectEntry,
        frame_F: &Frame,
        frame_O: &Frame,
    ) -> bool {
        // The user's collision groups of the pair need no test: they are
        // fixed at registration, and a pair they exclude is never in the
        // neighbour list, so it never starts a contact.
        if !frame_F.ok() || !frame_O.ok() {
            return false;
        }
        // Solver groups say whether Rapier computes contact forces for a pair;
        // the soft contact is one.
        if !frame_F.solver_groups.test(frame_O.solver_groups) {
            return false;
        }
        // Rapier's narrow phase asks `test` of either collider's types; the
        // test is one bit lookup per order of the pair, so asking it of the
        // union of the two is the same question, asked once.
        if !(frame_F.types | frame_O.types).test(frame_F.ty, frame_O.ty) {
            return false;
        }
        if finger.user_filter || frame_O.flagged() {
            let ctx = PairFilterContext {
                bodies: self.bodies,
                colliders: self.colliders,
                collider1: finger.handle,
                collider2: object.handle,
                rigid_body1: frame_F.body(),
                rigid_body2: frame_O.body(),
            };
            if self.user_hooks.filter_contact_pair(&ctx).is_none() {
                return false;
            }
        }
        true
    }

    /// One pair, from its two frames (F the finger's, O the object's). `slot`
    /// holds its last report and state if it was in contact; when it
    /// touches, the new report and state are written there, or go to `emit`
    /// for a new contact.
    pub(super) fn evaluate(
        &self,
        (fi, oi): (u32, u32),
        (frame_F, frame_O): (&Frame, &Frame),
        slot: Option<(&mut ContactReport, &mut ContactDyn)>,
        loads: &mut Loads,
        emit: impl FnOnce(ContactReport, ContactDyn),
    ) -> Outcome {
        // The last state is read where it lies (a copy of it cost a few
        // instructions a contact); the slot is written only at the end.
        let old = slot.as_ref().map(|(rep, st)| (rep.force, &**st));
        let pair = Pair {
            finger: &self.fingers[fi as usize],
            object: &self.objects[oi as usize],
            frame_F,
            frame_O,
        };
        if !self.admits(pair.finger, pair.object, frame_F, frame_O) {
            return Outcome::None;
        }
        // Sleep: nothing to do while neither side moves.
        let reshear = old.is_some_and(|(_, s)| s.reshear);
        if !frame_F.moving() && !frame_O.moving() && old.is_some() && !reshear {
            return Outcome::Asleep;
        }
        wake_the_still_side(&pair, loads);
        let Some(geometry) = self.geometry(&pair) else {
            return Outcome::None;
        };
        let continuing = old.filter(|_| !reshear).map(|(_, st)| st);
        let angles = self.roll(&pair, &geometry, continuing, old.is_none());
        let forces = self.forces(&pair, &geometry, angles);
        let (f_P_W, torque, omega2) = self.load_bodies(&pair, &geometry, &forces, loads);
        if let Some((old_force, _)) = old {
            keep_changing_pairs_awake(&pair, old_force, f_P_W, loads);
        }
        let (report, state) = write_out((fi, oi), &pair, &geometry, &forces, (f_P_W, torque));
        match slot {
            Some((rep, st)) => {
                *rep = report;
                *st = state;
            }
            None => emit(report, state),
        }
        Outcome::Touching(omega2)
    }

    /// Where the finger meets the object, if it presses into it.
    #[inline(always)]
    fn geometry(&self, pair: &Pair) -> Option<Geometry> {
        let (frame_F, frame_O) = (pair.frame_F, pair.frame_O);
        // The finger centre (the finger frame's origin) in W, then in O [mm].
        let p_WF = frame_F.translation;
        let X_WO = frame_O.object_pose();
        let p_OF_mm = v64(X_WO.inverse_transform_point(p_WF)) * self.mm;
        let touch = pair.object.outline.touch(p_OF_mm);
        let radius = pair.finger.fingertip.radius;
        let delta_r = radius - touch.r_a;
        if delta_r <= 0.0 {
            return None;
        }
        // The contact direction (finger centre into the object) in O, W, F.
        let u_O = touch.direction;
        let u_W = rotate(frame_O.rot, u_O);
        let u_F = rotate_back(frame_F.rot, u_W);
        let p_WP = X_WO.transform_point(vr(touch.point * self.inv_mm));
        Some(Geometry {
            p_WF,
            p_WP,
            touch,
            delta_r,
            deep: touch.r_a <= DEEP_FRACTION * radius,
            u_W,
            u_F,
        })
    }

    /// The contact's angles after this step: ψ followed from the last
    /// direction, φ rolled by the rolling law (a new contact starts at
    /// φ = ψ + δ_φ of its preset or its finger), δ_φ = φ − ψ wrapped.
    #[inline(always)]
    fn roll(
        &self,
        pair: &Pair,
        g: &Geometry,
        continuing: Option<&ContactDyn>,
        new: bool,
    ) -> Angles {
        let (r_a, u_F) = (g.touch.r_a, g.u_F);
        // r − δ_r at the step's middle, for the rolling step.
        let r_a_mid = match continuing {
            Some(st) if st.r_a > 0.0 => 0.5 * (st.r_a + r_a),
            _ => r_a,
        };
        let (mut phi, psi, started) = match continuing {
            Some(st) => (
                st.phi,
                st.psi + turn_angle(st.dir.cross(u_F), st.dir.dot(u_F)),
                false,
            ),
            None => {
                let (finger, object) = (pair.finger.handle, pair.object.handle);
                let init = self
                    .presets
                    .iter()
                    .find(|q| q.finger == finger && q.object == object)
                    .map_or(pair.finger.finger.initial_shear, |q| q.delta_phi);
                // In (−π, π], so that a new contact's φ = ψ + δ_φ lands in
                // (0, π) whatever turn the frame angle is written with.
                let psi = atan2(u_F.y, u_F.x);
                (psi + init, psi, new)
            }
        };
        // One division, 1/(w r_a r̄_a), serves the rolling step (1/r̄_a) and
        // the stiffness estimate (1/(w r_a²) with r̄_a ≈ r_a). w is taken at
        // the φ before the step's roll, which the rolling step needs first;
        // the change is O(Δθ), absorbed in the next step's value.
        let w_pre = shear_weight(regularised_phi(phi));
        let inv_w_r_a_r_mid = 1.0 / (w_pre * r_a * r_a_mid);
        if let (Some(st), false) = (continuing, g.deep) {
            let delta_s = pair.object.outline.ds(st.s, g.touch.s);
            phi += rolling_step(delta_s, inv_w_r_a_r_mid * w_pre * r_a);
        }
        let mut delta_phi = phi - psi;
        let mut psi = psi;
        if delta_phi.abs() > PI {
            delta_phi = wrap_pi(delta_phi);
            psi = phi - delta_phi;
        }
        Angles {
            phi,
            psi,
            delta_phi,
            started,
            inv_w_r_a_r_mid,
        }
    }

    /// F_r (13) with the finger's damping and F_φ (14) at the regularised φ,
    /// capped by the finger's friction.
    #[inline(always)]
    fn forces(&self, pair: &Pair, g: &Geometry, angles: Angles) -> Forces {
        let Angles {
            mut phi,
            psi,
            mut delta_phi,
            ..
        } = angles;
        let (finger, tip, delta_r) = (&pair.finger.finger, pair.finger.fingertip, g.delta_r);
        let at_base = at_base(phi);
        let shear_c = tip.shear_coefficient();
        let mut f_r = tip.radial_force(delta_r);
        let mut f_phi = if g.deep {
            0.0
        } else {
            tip.shear_force_with(shear_c, delta_r, regularised_phi(phi), delta_phi)
                .unwrap_or(0.0)
        };
        if finger.radial_damping > 0.0 {
            let velocity = |h: Option<RigidBodyHandle>, at: Vector| {
                h.and_then(|h| self.bodies.get(h))
                    .map_or(Vector::ZERO, |b| b.velocity_at_point(at))
            };
            let v_WF = velocity(pair.frame_F.body(), g.p_WF);
            let v_WP = velocity(pair.frame_O.body(), g.p_WP);
            // r_a = (p − c)·u, so dr_a/dt = (v_p − v_c)·u and dδ_r/dt = −dr_a/dt \[mm/s\].
            let rate = -v64(v_WP - v_WF).dot(g.u_W) * self.mm;
            f_r = (f_r + finger.radial_damping * rate).max(0.0);
        }
        let mut slipping = false;
        if let Some(slip) = finger.friction.and_then(|mu| friction_cap(mu, f_r, f_phi)) {
            slipping = true;
            delta_phi *= slip.shear_scale;
            phi = psi + delta_phi;
            f_phi = slip.f_phi;
        }
        Forces {
            angles: Angles {
                phi,
                delta_phi,
                ..angles
            },
            f_r,
            f_phi,
            shear_c,
            at_base,
            slipping,
        }
    }

    /// Loads the dynamic bodies of the pair with the force on the object at
    /// P and its opposite; returns that force \[world units\], its torque
    /// about the object's centre of mass, and the largest ω² of the bodies.
    #[inline(always)]
    fn load_bodies(
        &self,
        pair: &Pair,
        g: &Geometry,
        forces: &Forces,
        loads: &mut Loads,
    ) -> (Vec2, f64, f64) {
        let (frame_F, frame_O) = (pair.frame_F, pair.frame_O);
        // Force on the object at P [N] in W, then in world units (kg·unit/s²).
        let f_P_W_newton = g.u_W * forces.f_r + g.u_W.perp() * forces.f_phi;
        let f_P_W = f_P_W_newton * self.inv_meters_per_unit;
        let p_WP = v64(g.p_WP);
        let torque = if loaded(frame_O) {
            (p_WP - frame_O.com()).cross(f_P_W)
        } else {
            0.0
        };
        // Stiffness of this contact [N/m], and each dynamic body's ω² share:
        // K (1/m + ρ²/I) with ρ the lever about its centre of mass [m].
        let inv_w_r_a2 = if g.deep {
            0.0
        } else {
            forces.angles.inv_w_r_a_r_mid
        };
        let tip = pair.finger.fingertip;
        let k_si = 1000.0 * tip.contact_stiffness(g.delta_r, forces.shear_c, inv_w_r_a2);
        let mpu = self.meters_per_unit;
        let share = |frame: &Frame| {
            let rho = p_WP - frame.com();
            k_si * (frame.inv_m() + rho.dot(rho) * mpu * mpu * frame.inv_i(mpu))
        };
        let mut omega2 = 0.0f64;
        if frame_O.ty == RigidBodyType::Dynamic {
            if let Some(h) = frame_O.body() {
                let w2 = add_load(loads, self.stamp, h, f_P_W, torque, share(frame_O));
                omega2 = omega2.max(w2);
            }
        }
        if frame_F.ty == RigidBodyType::Dynamic {
            if let Some(h) = frame_F.body() {
                let t = (p_WP - frame_F.com()).cross(-f_P_W);
                let w2 = add_load(loads, self.stamp, h, -f_P_W, t, share(frame_F));
                omega2 = omega2.max(w2);
            }
        }
        (f_P_W, torque, omega2)
    }
}

/// A collider's pose in `f64`, for the implicit step's differences: the
/// position \[world units\] and the (cos, sin) of its frame's rotation.
#[derive(Clone, Copy, Debug)]
pub(super) struct Pose64 {
    pub(super) p: Vec2,
    pub(super) rot: (f64, f64),
}

impl Pose64 {
    /// A frame's evaluation pose.
    pub(super) fn of(frame: &Frame) -> Self {
        Self {
            p: v64(frame.translation),
            rot: frame.rot,
        }
    }
}

impl EvalContext<'_> {
    /// The force on the object \[world units\] and its point P in W of a
    /// contact going on from `state`, with the finger frame at `finger` and
    /// the object collider at `object`: the law of [`Self::evaluate`] at a
    /// configuration near this step's, in `f64` throughout, without touching
    /// the contact. Zero where the finger no longer presses in.
    pub(super) fn force_at(
        &self,
        (fi, oi): (u32, u32),
        (frame_F, frame_O): (&Frame, &Frame),
        state: ContactDyn,
        (finger, object): (Pose64, Pose64),
    ) -> (Vec2, Vec2) {
        let pair = Pair {
            finger: &self.fingers[fi as usize],
            object: &self.objects[oi as usize],
            frame_F,
            frame_O,
        };
        let p_OF_mm = rotate_back(object.rot, finger.p - object.p) * self.mm;
        let touch = pair.object.outline.touch(p_OF_mm);
        let radius = pair.finger.fingertip.radius;
        let delta_r = radius - touch.r_a;
        let p_WP = object.p + rotate(object.rot, touch.point * self.inv_mm);
        if delta_r <= 0.0 {
            return (Vec2::ZERO, p_WP);
        }
        let u_W = rotate(object.rot, touch.direction);
        let u_F = rotate_back(finger.rot, u_W);
        let g = Geometry {
            p_WF: vr(finger.p),
            p_WP: vr(p_WP),
            touch,
            delta_r,
            deep: touch.r_a <= DEEP_FRACTION * radius,
            u_W,
            u_F,
        };
        let angles = self.roll(&pair, &g, Some(&state), false);
        let forces = self.forces(&pair, &g, angles);
        let f_P_W = (u_W * forces.f_r + u_W.perp() * forces.f_phi) * self.inv_meters_per_unit;
        (f_P_W, p_WP)
    }
}

/// A pair's entries and frames.
struct Pair<'a> {
    finger: &'a FingerEntry,
    object: &'a ObjectEntry,
    frame_F: &'a Frame,
    frame_O: &'a Frame,
}

/// Where a finger presses into an object.
struct Geometry {
    /// The finger centre in W \[world units\].
    p_WF: Vector,
    /// The contact point P on the object's surface in W \[world units\].
    p_WP: Vector,
    touch: Touch,
    /// δ_r \[mm\].
    delta_r: f64,
    /// r_a ≤ [`DEEP_FRACTION`] r: the shear law is not applied.
    deep: bool,
    /// The contact direction in W and in F (unit).
    u_W: Vec2,
    u_F: Vec2,
}

/// The contact's angles after the step \[rad\].
#[derive(Clone, Copy)]
struct Angles {
    phi: f64,
    psi: f64,
    delta_phi: f64,
    started: bool,
    /// 1/(w r_a r̄_a) \[1/(rad²·mm²)\], shared with the stiffness estimate.
    inv_w_r_a_r_mid: f64,
}

/// The contact's forces \[N\] and the angles they leave it at.
struct Forces {
    angles: Angles,
    f_r: f64,
    f_phi: f64,
    /// (2/3) k_φ π r³ \[N·mm\].
    shear_c: f64,
    at_base: bool,
    slipping: bool,
}

/// Wakes a sleeping dynamic body that a moving one presses on.
#[inline(always)]
fn wake_the_still_side(pair: &Pair, loads: &mut Loads) {
    let (frame_F, frame_O) = (pair.frame_F, pair.frame_O);
    let object_dynamic = frame_O.ty == RigidBodyType::Dynamic;
    let finger_dynamic = frame_F.ty == RigidBodyType::Dynamic;
    if frame_F.moving() && object_dynamic && !frame_O.moving() {
        if let Some(h) = frame_O.body() {
            loads.wakes.push((h, true));
        }
    }
    if frame_O.moving() && finger_dynamic && !frame_F.moving() {
        if let Some(h) = frame_F.body() {
            loads.wakes.push((h, false));
        }
    }
}

/// Keeps the pair awake while its force is still changing. Only bodies whose
/// sleep clock runs need it reset: without one, nothing to test.
#[inline(always)]
fn keep_changing_pairs_awake(pair: &Pair, old_force: Vector, f_P_W: Vec2, loads: &mut Loads) {
    let (frame_F, frame_O) = (pair.frame_F, pair.frame_O);
    let clock_o = frame_O.ty == RigidBodyType::Dynamic && frame_O.sleep_clock();
    let clock_f = frame_F.ty == RigidBodyType::Dynamic && frame_F.sleep_clock();
    if !(clock_o || clock_f) {
        return;
    }
    let change = v64(old_force) - f_P_W;
    if change.dot(change) > KEEP_AWAKE_FRACTION * KEEP_AWAKE_FRACTION * f_P_W.dot(f_P_W) {
        for h in [
            frame_O.body().filter(|_| clock_o),
            frame_F.body().filter(|_| clock_f),
        ]
        .into_iter()
        .flatten()
        {
            loads.wakes.push((h, true));
        }
    }
}

/// The contact's report and the state it carries to the next step.
#[inline(always)]
fn write_out(
    (fi, oi): (u32, u32),
    pair: &Pair,
    g: &Geometry,
    forces: &Forces,
    (f_P_W, torque): (Vec2, f64),
) -> (ContactReport, ContactDyn) {
    let a = forces.angles;
    let report = ContactReport {
        finger: pair.finger.handle,
        object: pair.object.handle,
        delta_r: g.delta_r,
        delta_phi: a.delta_phi,
        phi: a.phi,
        psi: a.psi,
        r_a: g.touch.r_a,
        f_r: forces.f_r,
        f_phi: forces.f_phi,
        force: vr(f_P_W),
        point: g.p_WP,
        torque: r(torque),
        feature: g.touch.feature,
        flags: ContactFlags {
            started: a.started,
            at_base: forces.at_base,
            deep_penetration: g.deep,
            slipping: forces.slipping,
        },
    };
    let state = ContactDyn {
        fi,
        oi,
        phi: a.phi,
        psi: a.psi,
        dir: g.u_F,
        s: g.touch.s,
        r_a: g.touch.r_a,
        reshear: false,
        dead: false,
    };
    (report, state)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn collision_types_of_the_union_answer_as_either_collider_does() {
        // The contact asks `test` once, of the union of the two colliders'
        // types, where Rapier's narrow phase asks it of each: the same answer
        // for every combination of the six flags on either side and every
        // pair of body types (the soft frame included).
        let flags = [
            ActiveCollisionTypes::DYNAMIC_DYNAMIC,
            ActiveCollisionTypes::DYNAMIC_KINEMATIC,
            ActiveCollisionTypes::DYNAMIC_FIXED,
            ActiveCollisionTypes::KINEMATIC_KINEMATIC,
            ActiveCollisionTypes::KINEMATIC_FIXED,
            ActiveCollisionTypes::FIXED_FIXED,
        ];
        let set = |mask: usize| {
            (0..flags.len())
                .filter(|k| mask >> k & 1 == 1)
                .fold(ActiveCollisionTypes::empty(), |acc, k| acc | flags[k])
        };
        let types = [
            RigidBodyType::Dynamic,
            RigidBodyType::Fixed,
            RigidBodyType::KinematicPositionBased,
            RigidBodyType::KinematicVelocityBased,
            RigidBodyType::SoftFrame,
        ];
        let (mut allowed, mut refused) = (0, 0);
        for a in 0..1 << flags.len() {
            for b in 0..1 << flags.len() {
                let (ta, tb) = (set(a), set(b));
                for &t1 in &types {
                    for &t2 in &types {
                        let either = ta.test(t1, t2) || tb.test(t1, t2);
                        assert_eq!(
                            (ta | tb).test(t1, t2),
                            either,
                            "{ta:?} {tb:?} {t1:?} {t2:?}"
                        );
                        if either {
                            allowed += 1;
                        } else {
                            refused += 1;
                        }
                    }
                }
            }
        }
        // Both answers occur, so the comparison means something.
        assert!(allowed > 0 && refused > 0);
    }
}
