//! The linearly implicit soft load of a step too stiff for the explicit one
//! ([`StiffSteps::Implicit`](super::StiffSteps::Implicit)): backward Euler
//! over each island of bodies that share soft contacts.
//!
//! With q = (x, y, θ) of each dynamic body (its centre of mass and its
//! rotation about it), G(q) the soft load the contacts put on it and
//! J = ∂G/∂q over the island, the step solves
//!
//! (1 + dt D W − dt² W J) Δv = dt (W G + a_ext) + (1 − α) dt² W J v,
//!
//! W the effective inverse mass matrix, v the velocities at the step's
//! start, a_ext the acceleration of gravity and of the user's own force, α
//! the fraction of the step the contacts were evaluated at (see
//! [`ContactTiming`](super::ContactTiming)) and D = 0 (the finger's radial
//! damping stays explicit). It hands Rapier Δv as a change of the bodies'
//! velocities before its step, and a force that cancels gravity and the
//! user's force over the step: Rapier's position update then reads
//! x′ = x + dt (v + Δv), backward Euler's, whatever its substeps. (As a
//! force, Δv would reach the positions by (n + 1)/(2n) only, n the solver's
//! substeps, and a kick could then store more energy in the contacts than it
//! brought.)
//!
//! J is found by central differences of the law itself
//! (`EvalContext::force_at`), each contact continuing from the state this
//! step left it in: no stiffness is derived a second time, and whatever the
//! law does (rolling, the base, the friction cap, a vertex) is in it. At
//! rest (v = 0, G balancing a_ext) Δv = 0: the law's equilibria are the
//! step's. Where a contact is driven far past its linearisation within the
//! step and the solve would amplify (see `guarded`), the diagonal of each
//! coordinate's positive stiffness is solved instead.
//!
//! Two things the linear solve cannot see are then put in. Rapier cuts every
//! body's spin to π/4 a step: a spin the solution takes past that is held
//! there and the island solved again (`hold_spins`), so that the linear
//! velocities are those of the turn Rapier makes. And the island's kinetic
//! energy may gain no more than the smaller of its contacts' elastic energy
//! and the linearised load's work over the step (`within_budget`): backward
//! Euler never gains more where its linearisation holds, and where a contact
//! leaves it within the step (out of deep penetration, past the fingertip's
//! base) the soft part of the velocity change is scaled down to the budget.

// Frame-carrying names keep the frame letters upper case, as in the evaluation.
#![allow(non_snake_case)]

use super::SoftFingerPipeline;
use super::driver::{StepClock, WorldRef};
use super::evaluation::Pose64;
use super::frame::Frame;
use super::state::{BodyRows, DOF, ImplicitScratch, Loads, Scratch};
use crate::convert::{f, v64};
use crate::rapier::prelude::*;
use crate::report::ContactReport;
use softgrasp_model::Vec2;

/// Step of the central differences, as a fraction of the fingertip radius
/// (and of the lever, for rotations): small against δ_r and the contact's
/// curvature, large against the rounding of the poses.
const DIFFERENCE_FRACTION: f64 = 1e-4;

/// A block of J: ∂G_row/∂q_col by (row load, column load), row-major.
type Block = (u32, u32, [f64; DOF * DOF]);

/// The load index of a frame's body if this step loads it and it is dynamic.
fn dynamic_load(frame: &Frame, loads: &Loads, stamp: u32) -> Option<u32> {
    if frame.ty != RigidBodyType::Dynamic {
        return None;
    }
    let h = frame.body()?;
    let i = h.0.into_raw_parts().0 as usize;
    let &(s, at) = loads.body_stamp.get(i)?;
    (s == stamp).then_some(at)
}

/// A collider pose turned by `angle` \[rad\] about `centre` and moved by `shift`.
fn moved(pose: Pose64, centre: Vec2, shift: Vec2, angle: f64) -> Pose64 {
    let (s, c) = angle.sin_cos();
    let d = pose.p - centre;
    let (rc, rs) = pose.rot;
    Pose64 {
        p: centre + shift + Vec2::new(c * d.x - s * d.y, s * d.x + c * d.y),
        rot: (c * rc - s * rs, s * rc + c * rs),
    }
}

/// The union–find root of `i`, halving the path on the way.
fn find(parent: &mut [u32], mut i: u32) -> u32 {
    while parent[i as usize] != i {
        let up = parent[parent[i as usize] as usize];
        parent[i as usize] = up;
        i = up;
    }
    i
}

impl SoftFingerPipeline {
    /// Replaces this step's explicit loads by the implicit ones.
    pub(super) fn implicit_loads(
        &mut self,
        scratch: &mut Scratch,
        world: &WorldRef,
        clock: &StepClock,
        gravity: Vector,
    ) {
        let n = scratch.loads.loads.len();
        if n == 0 {
            return;
        }
        let mut work = std::mem::take(&mut scratch.implicit);
        work.parent.clear();
        work.parent.extend(0..n as u32);
        work.blocks.clear();
        work.stored.clear();
        work.stored.resize(n, 0.0);
        self.differentiate(scratch, world, clock, &mut work);
        read_bodies(&scratch.loads, world.bodies, gravity, &mut work.bodies);
        work.spin_capped.clear();
        work.spin_capped.extend(scratch.loads.loads.iter().map(|l| {
            world
                .bodies
                .get(l.body)
                .is_some_and(|b| !b.is_fast_rotation_allowed())
        }));

        solve_islands(&mut work, &mut scratch.loads, clock);
        scratch.implicit = work;
    }

    /// The blocks of J, by central differences of every contact evaluated
    /// this step, and the islands they join.
    fn differentiate(
        &mut self,
        scratch: &Scratch,
        world: &WorldRef,
        clock: &StepClock,
        work: &mut ImplicitScratch,
    ) {
        let (ctx, contacts, _, _) = self.parts(world, clock.stamp);
        let loads = &scratch.loads;
        let (mut frame_F, mut frame_O) = (Frame::default(), Frame::default());
        for (st, rep) in contacts.states.iter().zip(contacts.reports.iter()) {
            if st.dead {
                continue;
            }
            // Read again: a walk over a valid neighbour list keeps its frames in locals.
            let (finger, object) = (&ctx.fingers[st.fi as usize], &ctx.objects[st.oi as usize]);
            let (bodies, colliders) = (world.bodies, world.colliders);
            let (dt, alpha) = (clock.dt, clock.alpha);
            frame_F.read(
                finger.handle,
                Some(finger.local),
                bodies,
                colliders,
                dt,
                alpha,
            );
            frame_O.read(object.handle, None, bodies, colliders, dt, alpha);
            let (frame_F, frame_O) = (&frame_F, &frame_O);
            if !frame_F.moving() && !frame_O.moving() {
                continue;
            }
            let load_O = dynamic_load(frame_O, loads, clock.stamp);
            let load_F = dynamic_load(frame_F, loads, clock.stamp);
            if load_O.is_none() && load_F.is_none() {
                continue;
            }
            let energy = stored_energy(rep) * 1e-3 / (ctx.meters_per_unit * ctx.meters_per_unit);
            work.stored[load_O.or(load_F).unwrap_or(0) as usize] += energy;
            let h = DIFFERENCE_FRACTION * ctx.fingers[st.fi as usize].fingertip.radius * ctx.inv_mm;
            let p_WP = v64(rep.point);
            let sides = [(load_O, frame_O, true), (load_F, frame_F, false)];
            for (column, frame, is_object) in sides {
                let Some(column) = column else { continue };
                let com = frame.com();
                let lever = (p_WP - com).norm().max(h / DIFFERENCE_FRACTION);
                let mut d_O = [0.0; DOF * DOF];
                let mut d_F = [0.0; DOF * DOF];
                for k in 0..DOF {
                    let step = if k < 2 { h } else { h / lever };
                    let mut sum_O = [0.0; DOF];
                    let mut sum_F = [0.0; DOF];
                    for sign in [1.0, -1.0] {
                        let e = sign * step;
                        let (shift, angle) = match k {
                            0 => (Vec2::new(e, 0.0), 0.0),
                            1 => (Vec2::new(0.0, e), 0.0),
                            _ => (Vec2::ZERO, e),
                        };
                        let (mut pose_F, mut pose_O) = (Pose64::of(frame_F), Pose64::of(frame_O));
                        let (mut com_F, mut com_O) = (frame_F.com(), frame_O.com());
                        if is_object {
                            pose_O = moved(pose_O, com, shift, angle);
                            com_O = com_O + shift;
                        } else {
                            pose_F = moved(pose_F, com, shift, angle);
                            com_F = com_F + shift;
                        }
                        let pair = (st.fi, st.oi);
                        let (f_W, p) =
                            ctx.force_at(pair, (frame_F, frame_O), *st, (pose_F, pose_O));
                        let g_O = [f_W.x, f_W.y, (p - com_O).cross(f_W)];
                        let g_F = [-f_W.x, -f_W.y, -(p - com_F).cross(f_W)];
                        for row in 0..DOF {
                            sum_O[row] += sign * g_O[row];
                            sum_F[row] += sign * g_F[row];
                        }
                    }
                    for row in 0..DOF {
                        d_O[row * DOF + k] = sum_O[row] / (2.0 * step);
                        d_F[row * DOF + k] = sum_F[row] / (2.0 * step);
                    }
                }
                if let Some(row) = load_O {
                    work.blocks.push((row, column, d_O));
                }
                if let Some(row) = load_F {
                    work.blocks.push((row, column, d_F));
                }
            }
            if let (Some(a), Some(b)) = (load_O, load_F) {
                let (ra, rb) = (find(&mut work.parent, a), find(&mut work.parent, b));
                work.parent[ra.max(rb) as usize] = ra.min(rb);
            }
        }
    }
}

/// W, v, a_ext and the cancelling load of every loaded body, in world units.
fn read_bodies(loads: &Loads, bodies: &RigidBodySet, gravity: Vector, out: &mut Vec<BodyRows>) {
    out.clear();
    for l in &loads.loads {
        let Some(b) = bodies.get(l.body) else {
            out.push([[0.0; DOF]; 4]);
            continue;
        };
        let mp = b.mass_properties();
        let w = [
            f(mp.effective_inv_mass.x),
            f(mp.effective_inv_mass.y),
            f(mp.effective_world_inv_inertia),
        ];
        let v = [f(b.linvel().x), f(b.linvel().y), f(b.angvel())];
        let g = v64(gravity) * f(b.gravity_scale());
        let user = v64(b.user_force());
        let a_ext = [
            if w[0] > 0.0 { g.x + w[0] * user.x } else { 0.0 },
            if w[1] > 0.0 { g.y + w[1] * user.y } else { 0.0 },
            w[2] * f(b.user_torque()),
        ];
        // Rapier's force on the body is user_force + gravity · mass · scale.
        let weight = v64(gravity) * (f(b.mass()) * f(b.gravity_scale()));
        let cancel = [
            -(user.x + weight.x),
            -(user.y + weight.y),
            -f(b.user_torque()),
        ];
        out.push([w, v, a_ext, cancel]);
    }
}

/// Solves every island's system and writes its loads: the islands in
/// order, each assembled, solved and handed over on its own.
fn solve_islands(work: &mut ImplicitScratch, loads: &mut Loads, clock: &StepClock) {
    order_islands(work, loads);
    let n = loads.loads.len();
    let (mut start, mut next_block) = (0, 0);
    while start < n {
        let island = work.order[start].0;
        let end = start
            + work.order[start..]
                .iter()
                .take_while(|o| o.0 == island)
                .count();
        let blocks_end = next_block
            + work.block_order[next_block..]
                .iter()
                .take_while(|&&(key, _)| key == island)
                .count();
        let span = Span {
            members: start..end,
            blocks: next_block..blocks_end,
        };
        assemble_island(work, loads, clock, &span);
        if solve_island(work, loads, clock, &span) {
            hand_over(work, loads, &span);
        }
        start = end;
        next_block = blocks_end;
    }
}

/// One island's share of [`ImplicitScratch::order`] and of
/// [`ImplicitScratch::block_order`].
struct Span {
    members: std::ops::Range<usize>,
    blocks: std::ops::Range<usize>,
}

/// Sorts the loads by island (each named by its first body's arena index)
/// and body, and the Jacobian's blocks by island and contact order, so that
/// each island's are together and every matrix entry sums its blocks in
/// the same order whatever order the loads were made in.
fn order_islands(work: &mut ImplicitScratch, loads: &Loads) {
    let n = loads.loads.len();
    let ImplicitScratch {
        parent,
        blocks,
        order,
        first,
        island_of,
        block_order,
        place,
        ..
    } = work;
    let body_index = |i: usize| loads.loads[i].body.0.into_raw_parts().0;
    first.clear();
    first.resize(n, u32::MAX);
    for i in 0..n {
        let root = find(parent, i as u32) as usize;
        first[root] = first[root].min(body_index(i));
    }
    order.clear();
    island_of.clear();
    for i in 0..n {
        let root = find(parent, i as u32) as usize;
        order.push((first[root], body_index(i), i as u32));
        island_of.push(first[root]);
    }
    order.sort_unstable();
    block_order.clear();
    block_order
        .extend((0..blocks.len() as u32).map(|k| (island_of[blocks[k as usize].0 as usize], k)));
    block_order.sort_unstable();
    place.clear();
    place.resize(n, 0);
}

/// The island's matrix 1 − dt² W J and right-hand side dt (W G + a_ext) +
/// (1 − α) dt² W J v, the diagonal of its stiffness terms and the explicit
/// velocity change, for the guard.
fn assemble_island(work: &mut ImplicitScratch, loads: &Loads, clock: &StepClock, span: &Span) {
    let ImplicitScratch {
        blocks,
        order,
        block_order,
        place,
        a,
        b,
        explicit,
        diagonal,
        bodies,
        ..
    } = work;
    let members = &order[span.members.clone()];
    let dt = clock.dt;
    let lag = 1.0 - clock.alpha;
    for (j, &(_, _, i)) in members.iter().enumerate() {
        place[i as usize] = j as u32;
    }
    // The explicit step's velocity change dt (W G + a_ext) is where the
    // right-hand side starts.
    explicit.clear();
    for &(_, _, i) in members {
        let [w, _, a_ext, _] = bodies[i as usize];
        let l = &loads.loads[i as usize];
        let g = [l.force.x, l.force.y, l.torque];
        explicit.extend((0..DOF).map(|k| dt * (w[k] * g[k] + a_ext[k])));
    }
    let m = DOF * members.len();
    a.clear();
    a.resize(m * m, 0.0);
    for j in 0..m {
        a[j * m + j] = 1.0;
    }
    b.clear();
    b.extend_from_slice(explicit);
    diagonal.clear();
    diagonal.resize(m, (1.0, 0.0));
    for &(_, k) in &block_order[span.blocks.clone()] {
        let (row, col, ref d) = blocks[k as usize];
        let (jr, jc) = (place[row as usize] as usize, place[col as usize] as usize);
        let w = bodies[row as usize][0];
        let v = bodies[col as usize][1];
        for k in 0..DOF {
            for c in 0..DOF {
                let wj = w[k] * d[k * DOF + c];
                a[(DOF * jr + k) * m + DOF * jc + c] -= dt * dt * wj;
                b[DOF * jr + k] += lag * dt * dt * wj * v[c];
                if jr == jc && k == c {
                    let e = &mut diagonal[DOF * jr + k];
                    e.0 -= dt * dt * wj;
                    e.1 += lag * dt * dt * wj * v[c];
                }
            }
        }
    }
}

/// Solves the assembled island for Δv (left in `work.b`), under the guard,
/// with spins held at Rapier's cap and the kinetic energy within the soft
/// load's budget; whether a Δv was found.
fn solve_island(work: &mut ImplicitScratch, loads: &Loads, clock: &StepClock, span: &Span) -> bool {
    let ImplicitScratch {
        blocks,
        order,
        block_order,
        place,
        a,
        b,
        explicit,
        diagonal,
        bodies,
        stored,
        spin_capped,
        a0,
        b0,
        ..
    } = work;
    let members = &order[span.members.clone()];
    let island_blocks = &block_order[span.blocks.clone()];
    let m = b.len();
    let dt = clock.dt;
    a0.clear();
    a0.extend_from_slice(a);
    b0.clear();
    b0.extend_from_slice(b);
    let mut ok = solve(a, b, m) && guarded(b, explicit, diagonal, members, bodies);
    if ok && hold_spins(b, a0, b0, members, bodies, spin_capped, dt) {
        a.copy_from_slice(a0);
        b.copy_from_slice(b0);
        ok = solve(a, b, m) && guarded(b, explicit, diagonal, members, bodies);
    }
    if !ok {
        return false;
    }
    let stored: f64 = members.iter().map(|&(_, _, i)| stored[i as usize]).sum();
    let step = Island {
        members,
        bodies,
        place,
        loads,
        dt,
        lag: 1.0 - clock.alpha,
    };
    let work = step.linear_work(b, island_blocks, blocks);
    within_budget(b, &step, stored.min(work.max(0.0)))
}

/// Hands the island's Δv to Rapier as velocity changes, with the force that
/// cancels gravity and the user's force over the step.
fn hand_over(work: &ImplicitScratch, loads: &mut Loads, span: &Span) {
    for (j, &(_, _, i)) in work.order[span.members.clone()].iter().enumerate() {
        let cancel = work.bodies[i as usize][3];
        let l = &mut loads.loads[i as usize];
        l.force = Vec2::new(cancel[0], cancel[1]);
        l.torque = cancel[2];
        let dv = &work.b[DOF * j..DOF * j + DOF];
        loads.kicks.push((l.body, Vec2::new(dv[0], dv[1]), dv[2]));
    }
}

/// Rapier's cap on a body's turn per step, π/4 (its solver's `MAX_ROTATION`,
/// for bodies that do not allow fast rotation), held a little inside so that
/// a spin held at it passes Rapier's own rounding of it uncut.
const SPIN_CAP: f64 = std::f64::consts::FRAC_PI_4 * (1.0 - 1e-6);

/// The elastic energy \[N·mm\] a contact holds: F_r δ_r / 3 of the radial
/// law (13) (F_r = k_r π δ_r², integrated over δ_r), and ½ F_φ r_a δ_φ of
/// the shear (14), linear in the arc r_a δ_φ at the contact's φ and r_a.
fn stored_energy(rep: &ContactReport) -> f64 {
    let radial = rep.f_r * rep.delta_r.max(0.0) / 3.0;
    let shear = 0.5 * rep.f_phi * rep.delta_phi * rep.r_a.max(0.0);
    radial + shear.max(0.0)
}

/// Sets up the solve again with every spin that the solution `dv` takes past
/// Rapier's cap held at the cap, and returns whether there was one.
///
/// Rapier cuts each body's angular velocity to π/4 per step (unless the body
/// allows fast rotation) within its step. A fingertip disc on a dynamic body
/// has a small moment of inertia: its shear can ask for a turn of radians in
/// one step, which Rapier then cuts, while the linear change of velocity was
/// solved for the turn that relieved the shear. The bodies then leave with
/// the linear velocity of a shear released, and the shear is still there the
/// next step: the hostile worlds at 60 Hz gained energy step after step so.
/// With the spin held at the cap (its row of the system replaced by Δω =
/// ±cap − ω), the rest of the island is solved for the turn Rapier makes.
fn hold_spins(
    dv: &[f64],
    a: &mut [f64],
    b: &mut [f64],
    members: &[(u32, u32, u32)],
    bodies: &[BodyRows],
    spin_capped: &[bool],
    dt: f64,
) -> bool {
    let m = b.len();
    let cap = SPIN_CAP / dt;
    let mut held = false;
    for (j, &(_, _, i)) in members.iter().enumerate() {
        let [w, v, _, _] = bodies[i as usize];
        let r = DOF * j + 2;
        let spin = v[2] + dv[r];
        if w[2] > 0.0 && spin_capped[i as usize] && spin.abs() > cap {
            a[r * m..r * m + m].fill(0.0);
            a[r * m + r] = 1.0;
            b[r] = cap.copysign(spin) - v[2];
            held = true;
        }
    }
    held
}

/// One island's bodies as the energy budget reads them.
struct Island<'a> {
    members: &'a [(u32, u32, u32)],
    bodies: &'a [BodyRows],
    place: &'a [u32],
    loads: &'a Loads,
    dt: f64,
    lag: f64,
}

impl Island<'_> {
    /// The work \[world units\] of the linearised soft load G + J Δq over the
    /// step's displacement from where the contacts were evaluated, Δq =
    /// dt ((1 − α) v + dv): G·Δq + ½ Δqᵀ J Δq.
    fn linear_work(&self, dv: &[f64], island_blocks: &[(u32, u32)], blocks: &[Block]) -> f64 {
        let dq = |i: u32, k: usize| {
            let [w, v, _, _] = self.bodies[i as usize];
            let at = DOF * self.place[i as usize] as usize + k;
            if w[k] > 0.0 {
                self.dt * (self.lag * v[k] + dv[at])
            } else {
                0.0
            }
        };
        let mut work = 0.0;
        for &(_, _, i) in self.members {
            let l = &self.loads.loads[i as usize];
            let g = [l.force.x, l.force.y, l.torque];
            work += (0..DOF).map(|k| g[k] * dq(i, k)).sum::<f64>();
        }
        for &(_, k) in island_blocks {
            let (row, col, ref d) = blocks[k as usize];
            for r in 0..DOF {
                for c in 0..DOF {
                    work += 0.5 * dq(row, r) * d[r * DOF + c] * dq(col, c);
                }
            }
        }
        work
    }
}

/// Holds the island's kinetic energy after the step to what its start, its
/// external load and the soft load can give, ½ ‖v + dv‖²_M ≤ ½ ‖v + dt
/// a_ext‖²_M + `budget`, the budget being the smaller of the contacts'
/// elastic energy (all a spring can give back) and the linearised load's work
/// over the step (what backward Euler, dissipative where the stiffness is
/// positive, gives at most). Where the solve gives more, its soft part d =
/// dv − dt a_ext is scaled by the largest s ∈ [0, 1) that keeps the bound (s
/// = 0 always does: the bodies then move with the external load alone).
///
/// Backward Euler gives more only where its linearisation fails within the
/// step: a contact that comes out of deep penetration with its shear law
/// switched on, a shear swept past the fingertip's base, a stiffness so
/// large (r_a → 0) that the solve's answer is an artefact of rounding. The
/// hostile worlds at 60 Hz found each of these launching bodies with tens to
/// thousands of joules from a contact that held a joule. Returns false only
/// where nothing is finite.
fn within_budget(dv: &mut [f64], island: &Island, budget: f64) -> bool {
    let dt = island.dt;
    // |d|² and u0·d with u0 = v + dt a_ext, in the mass norm.
    let (mut dd, mut ud) = (0.0, 0.0);
    for (j, &(_, _, i)) in island.members.iter().enumerate() {
        let [w, v, a_ext, _] = island.bodies[i as usize];
        for k in 0..DOF {
            if w[k] > 0.0 {
                let d = dv[DOF * j + k] - dt * a_ext[k];
                dd += d * d / w[k];
                ud += (v[k] + dt * a_ext[k]) * d / w[k];
            }
        }
    }
    if 0.5 * dd + ud <= budget {
        return true;
    }
    // The larger root of ½ s² |d|² + s u0·d = budget (≥ 0, as budget ≥ 0).
    let s = (-ud + (ud * ud + 2.0 * budget * dd).sqrt()) / dd;
    let s = if s.is_finite() {
        s.clamp(0.0, 1.0)
    } else {
        0.0
    };
    for (j, &(_, _, i)) in island.members.iter().enumerate() {
        let a_ext = island.bodies[i as usize][2];
        for k in 0..DOF {
            let x = &mut dv[DOF * j + k];
            *x = dt * a_ext[k] + s * (*x - dt * a_ext[k]);
        }
    }
    dv.iter().all(|x| x.is_finite())
}

/// Keeps the island's velocity change `dv` if it gives no more kinetic
/// energy than four times the explicit one would (‖v + dv‖²_M against
/// ‖v + dt (W G + a_ext)‖²_M): for a grasp whose linearised stiffness is
/// positive, backward Euler's never does. A contact driven far past its
/// linearisation within the step (a finger centre crossing into the object,
/// a contact swept past its fingertip's base) can make the solve nearly
/// singular and its dv huge; `dv` then becomes the diagonal solve of each
/// coordinate's own positive stiffness alone, which is always dissipative.
/// Returns false only where nothing is finite.
fn guarded(
    dv: &mut [f64],
    explicit: &[f64],
    diagonal: &[(f64, f64)],
    members: &[(u32, u32, u32)],
    bodies: &[BodyRows],
) -> bool {
    let (mut implicit_e, mut explicit_e) = (0.0, 0.0);
    for (j, &(_, _, i)) in members.iter().enumerate() {
        let [w, v, _, _] = bodies[i as usize];
        for k in 0..DOF {
            if w[k] > 0.0 {
                let (a, b) = (v[k] + dv[DOF * j + k], v[k] + explicit[DOF * j + k]);
                implicit_e += a * a / w[k];
                explicit_e += b * b / w[k];
            }
        }
    }
    if implicit_e <= 4.0 * explicit_e {
        return true;
    }
    for (x, (&e, &(a, b))) in dv.iter_mut().zip(explicit.iter().zip(diagonal)) {
        // a = 1 + dt² W K and b = −(1 − α) dt² W K v on the diagonal: kept
        // where the stiffness K is positive (a > 1), dropped where not.
        *x = if a > 1.0 { (e + b) / a } else { e };
    }
    dv.iter().all(|x| x.is_finite())
}

/// Solves a x = b in place (b becomes x) by Gaussian elimination with
/// partial pivoting; false, leaving the explicit loads, if a is singular or
/// the solution is not finite.
fn solve(a: &mut [f64], b: &mut [f64], m: usize) -> bool {
    for col in 0..m {
        let pivot = (col..m)
            .max_by(|&i, &j| a[i * m + col].abs().total_cmp(&a[j * m + col].abs()))
            .unwrap_or(col);
        if a[pivot * m + col] == 0.0 || !a[pivot * m + col].is_finite() {
            return false;
        }
        if pivot != col {
            for c in 0..m {
                a.swap(pivot * m + c, col * m + c);
            }
            b.swap(pivot, col);
        }
        let inv = 1.0 / a[col * m + col];
        for row in col + 1..m {
            let factor = a[row * m + col] * inv;
            if factor != 0.0 {
                for c in col..m {
                    a[row * m + c] -= factor * a[col * m + c];
                }
                b[row] -= factor * b[col];
            }
        }
    }
    for col in (0..m).rev() {
        let mut x = b[col];
        for c in col + 1..m {
            x -= a[col * m + c] * b[c];
        }
        b[col] = x / a[col * m + col];
    }
    b.iter().all(|x| x.is_finite())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One body of mass 2 kg and inertia 0.5 kg·m² at rest.
    fn one_body() -> ([(u32, u32, u32); 1], [BodyRows; 1]) {
        (
            [(0, 0, 0)],
            [[[0.5, 0.5, 2.0], [0.0; DOF], [0.0; DOF], [0.0; DOF]]],
        )
    }

    #[test]
    fn a_velocity_change_beyond_the_budget_keeps_its_external_part_and_the_budget() {
        let (members, mut bodies) = one_body();
        // Moving at 1 m/s in x, falling under gravity.
        bodies[0][1] = [1.0, 0.0, 0.0];
        bodies[0][2] = [0.0, -9.81, 0.0];
        let dt = 0.01;
        let island = Island {
            members: &members,
            bodies: &bodies,
            place: &[0],
            loads: &Loads::default(),
            dt,
            lag: 1.0,
        };
        // Within: the soft part d = (0.1, 0, 0) gains ½ (0.01 + 2 · 0.1) · 2 = 0.21 J.
        let mut dv = [0.1, -9.81 * dt, 0.0];
        assert!(within_budget(&mut dv, &island, 0.25));
        assert_eq!(dv, [0.1, -9.81 * dt, 0.0]);
        // Beyond a budget of 0.1025 J: ½ s² |d|² + s u0·d = 0.1025 with |d|²
        // = 0.02 kg·m²/s² and u0·d = 0.2 gives s = 0.5.
        let mut dv = [0.1, -9.81 * dt, 0.0];
        assert!(within_budget(&mut dv, &island, 0.1025));
        let s = (-0.2 + (0.04 + 2.0 * 0.1025 * 0.02f64).sqrt()) / 0.02;
        assert!((s - 0.5).abs() < 1e-12, "{s}");
        assert!((dv[0] - 0.1 * s).abs() < 1e-15 && dv[1] == -9.81 * dt && dv[2] == 0.0);
        // No budget: only the external part is left.
        let mut dv = [0.1, -9.81 * dt, 0.0];
        assert!(within_budget(&mut dv, &island, 0.0));
        assert_eq!(dv, [0.0, -9.81 * dt, 0.0]);
    }

    #[test]
    fn a_spin_past_rapiers_cap_is_held_at_the_cap() {
        let (members, mut bodies) = one_body();
        bodies[0][1] = [0.0, 0.0, 10.0];
        let dt = 1.0 / 60.0;
        let cap = SPIN_CAP / dt;
        let (mut a, mut b) = ([2.0; DOF * DOF], [1.0; DOF]);
        // Within the cap: nothing held.
        assert!(!hold_spins(
            &[0.0, 0.0, 30.0],
            &mut a,
            &mut b,
            &members,
            &bodies,
            &[true],
            dt
        ));
        assert_eq!((a, b), ([2.0; DOF * DOF], [1.0; DOF]));
        // Past it, unless the body may spin fast: its row pins Δω = −cap − ω.
        assert!(!hold_spins(
            &[0.0, 0.0, -100.0],
            &mut a,
            &mut b,
            &members,
            &bodies,
            &[false],
            dt
        ));
        assert!(hold_spins(
            &[0.0, 0.0, -100.0],
            &mut a,
            &mut b,
            &members,
            &bodies,
            &[true],
            dt
        ));
        assert_eq!(a[2 * DOF..], [0.0, 0.0, 1.0]);
        assert_eq!(a[..2 * DOF], [2.0; 2 * DOF]);
        assert_eq!(b, [1.0, 1.0, -cap - 10.0]);
        // Rapier's cap, π/4 a step, is 47.1 rad/s at 60 Hz.
        assert!((cap - 15.0 * std::f64::consts::PI).abs() < 1e-4, "{cap}");
    }

    #[test]
    fn a_velocity_change_within_the_explicit_energy_is_kept() {
        let (members, bodies) = one_body();
        let explicit = [0.3, -0.2, 0.1];
        let diagonal = [(5.0, 0.0); DOF];
        // Backward Euler's, smaller than the explicit one: kept as it is.
        let mut dv = [0.1, -0.05, 0.02];
        assert!(guarded(&mut dv, &explicit, &diagonal, &members, &bodies));
        assert_eq!(dv, [0.1, -0.05, 0.02]);
    }

    #[test]
    fn a_velocity_change_beyond_four_times_the_explicit_energy_falls_back_to_the_diagonal() {
        let (members, bodies) = one_body();
        let explicit = [0.3, -0.2, 0.1];
        // Positive stiffness on x and θ (a > 1), negative on y (a < 1).
        let diagonal = [(4.0, -0.2), (0.5, 0.1), (2.0, 0.0)];
        // A nearly singular solve's answer: far more energy than explicit.
        let mut dv = [30.0, 0.0, 0.0];
        assert!(guarded(&mut dv, &explicit, &diagonal, &members, &bodies));
        // (e + b) / a where the stiffness is positive, e where it is not.
        assert_eq!(dv, [(0.3 - 0.2) / 4.0, -0.2, 0.1 / 2.0]);
    }
}
