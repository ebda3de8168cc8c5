//! M(θ) and every contact's state over an array of θ, in parallel chunks
//! with the interpreter released.
//!
//! Each value is what [`Grasp::state`] and [`hard::moment`](softgrasp_model::hard::moment) give at that θ,
//! the calls `softgrasp sweep` makes, so the arrays equal the command's
//! table (which prints angles in degrees).

use rayon::prelude::*;
use softgrasp_model::hard::{self, HardContact};
use softgrasp_model::{Grasp, GraspState, Regime};
use std::mem::MaybeUninit;

/// Angles per chunk of work: large enough that a chunk's bookkeeping is
/// negligible, small enough that two threads share the work evenly.
const CHUNK: usize = 4096;

/// Below this many angles the work stays on the calling thread, where
/// spawning costs more than it saves.
const PARALLEL_FROM: usize = 4 * CHUNK;

/// The per-contact quantities, in the order of [`Columns::per_contact`].
pub const CONTACT_KEYS: [&str; 5] = ["delta_r", "delta_phi", "phi", "F_r", "F_phi"];

/// The grasp-wide quantities, in the order of [`Columns::grasp`].
pub const GRASP_KEYS: [&str; 4] = ["M", "M_r", "M_phi", "M_h"];

/// The results for n angles and k contacts. Undefined values are NaN, as
/// the command leaves their cells empty.
pub struct Columns {
    /// M, M_r, M_φ \[N·mm\] of (25)–(27) and M_h \[N·mm\] of (6), n each.
    pub grasp: [Vec<f64>; 4],
    /// Whether θ lies inside the valid range, n values.
    pub valid: Vec<bool>,
    /// δ_r \[mm\], δ_φ \[rad\], φ \[rad\], F_r \[N\], F_φ \[N\]: k × n values
    /// each, contact-major.
    pub per_contact: [Vec<f64>; 5],
}

/// One chunk's share of every output column, not yet written.
struct Chunk<'a> {
    theta: &'a [f64],
    grasp: Vec<&'a mut [MaybeUninit<f64>]>,
    valid: &'a mut [MaybeUninit<bool>],
    /// Index `q * k + i`: quantity q of contact i.
    per_contact: Vec<&'a mut [MaybeUninit<f64>]>,
}

/// Evaluates `grasp` at every θ of `theta` \[rad\], on all of rayon's
/// threads once there are [`PARALLEL_FROM`] angles.
#[must_use]
pub fn evaluate(grasp: &Grasp, theta: &[f64]) -> Columns {
    let n = theta.len();
    let k = grasp.contacts().len();
    // Uninitialised buffers: zeroing them first would be a serial pass over
    // every output before the parallel one that overwrites it.
    let mut out = Columns {
        grasp: std::array::from_fn(|_| Vec::with_capacity(n)),
        valid: Vec::with_capacity(n),
        per_contact: std::array::from_fn(|_| Vec::with_capacity(n * k)),
    };
    if n == 0 {
        return out;
    }
    let hard_contacts = grasp.hard_contacts();
    let chunks = split(&mut out, theta, k);
    let run = |c: Chunk<'_>| fill(grasp, &hard_contacts, c);
    if n >= PARALLEL_FROM {
        chunks.into_par_iter().for_each(run);
    } else {
        chunks.into_iter().for_each(run);
    }
    // SAFETY: the chunks tile the first n (n·k per-contact) slots of every
    // buffer, and `fill` writes each slot of its chunk at every angle.
    unsafe {
        for v in &mut out.grasp {
            v.set_len(n);
        }
        out.valid.set_len(n);
        for v in &mut out.per_contact {
            v.set_len(n * k);
        }
    }
    out
}

/// The first `len` slots of `v`'s spare capacity (which holds at least
/// that many).
fn slots<T>(v: &mut Vec<T>, len: usize) -> &mut [MaybeUninit<T>] {
    let spare = v.spare_capacity_mut();
    let len = len.min(spare.len());
    &mut spare[..len]
}

/// The output buffers cut into chunks of [`CHUNK`] angles.
fn split<'a>(out: &'a mut Columns, theta: &'a [f64], k: usize) -> Vec<Chunk<'a>> {
    let n = theta.len();
    let mut grasp: Vec<_> = out
        .grasp
        .iter_mut()
        .map(|v| slots(v, n).chunks_mut(CHUNK))
        .collect();
    let mut per_contact: Vec<_> = out
        .per_contact
        .iter_mut()
        .flat_map(|v| slots(v, n * k).chunks_mut(n))
        .map(|column| column.chunks_mut(CHUNK))
        .collect();
    debug_assert_eq!(per_contact.len(), CONTACT_KEYS.len() * k);
    slots(&mut out.valid, n)
        .chunks_mut(CHUNK)
        .zip(theta.chunks(CHUNK))
        .map(|(valid, theta)| Chunk {
            theta,
            grasp: grasp.iter_mut().filter_map(Iterator::next).collect(),
            valid,
            per_contact: per_contact.iter_mut().filter_map(Iterator::next).collect(),
        })
        .collect()
}

/// Fills one chunk: [`Grasp::state_in_sc`] and [`hard::moment_sc`] at each θ,
/// the model's own evaluation (the one `softgrasp sweep` prints), with one
/// state reused over the chunk so that no angle allocates.
fn fill(grasp: &Grasp, hard_contacts: &[HardContact], c: Chunk<'_>) {
    let Chunk {
        theta,
        grasp: mut g,
        valid,
        per_contact: mut pc,
    } = c;
    let k = grasp.contacts().len();
    let mut st = GraspState::default();
    for (j, &th) in theta.iter().enumerate() {
        let (sin_t, cos_t) = th.sin_cos();
        grasp.state_in_sc(th, sin_t, cos_t, &mut st);
        for (i, s) in st.contacts.iter().enumerate() {
            // With the finger centre inside the object (28)–(37) do not
            // apply and the command prints no F_r either.
            let f_r = if s.regime == Regime::CentreInside {
                f64::NAN
            } else {
                s.f_r
            };
            pc[i][j].write(s.delta_r);
            pc[k + i][j].write(s.delta_phi.unwrap_or(f64::NAN));
            pc[2 * k + i][j].write(s.phi.unwrap_or(f64::NAN));
            pc[3 * k + i][j].write(f_r);
            pc[4 * k + i][j].write(s.f_phi.unwrap_or(f64::NAN));
        }
        let moments = st.moments.map_or([f64::NAN; 3], |m| [m.m, m.m_r, m.m_phi]);
        for (column, value) in g.iter_mut().zip(moments) {
            column[j].write(value);
        }
        g[3][j].write(hard::moment_sc(hard_contacts, sin_t, cos_t));
        valid[j].write(st.valid);
    }
}
