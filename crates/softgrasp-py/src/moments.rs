//! M(θ) and every contact's state over an array of θ, in parallel chunks
//! with the interpreter released.
//!
//! Each value is what [`Grasp::state`] and [`hard::moment`](softgrasp_model::hard::moment) give at that θ,
//! the calls `softgrasp sweep` makes, so the arrays equal the command's
//! table (which prints angles in degrees).

use rayon::prelude::*;
use softgrasp_model::hard::{self, HardContact};
use softgrasp_model::{Grasp, Regime};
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

/// The output buffers for n angles and k contacts, not yet written: every
/// slot is written by [`evaluate`]. Undefined values are NaN, as the command
/// leaves their cells empty.
pub struct Columns<'a> {
    /// M, M_r, M_φ \[N·mm\] of (25)–(27) and M_h \[N·mm\] of (6), n each.
    pub grasp: [&'a mut [MaybeUninit<f64>]; 4],
    /// Whether θ lies inside the valid range, n values.
    pub valid: &'a mut [MaybeUninit<bool>],
    /// δ_r \[mm\], δ_φ \[rad\], φ \[rad\], F_r \[N\], F_φ \[N\]: k × n values
    /// each, contact-major.
    pub per_contact: [&'a mut [MaybeUninit<f64>]; 5],
}

/// One chunk's share of every output column, not yet written.
struct Chunk<'a> {
    theta: &'a [f64],
    grasp: Vec<&'a mut [MaybeUninit<f64>]>,
    valid: &'a mut [MaybeUninit<bool>],
    /// Index `q * k + i`: quantity q of contact i.
    per_contact: Vec<&'a mut [MaybeUninit<f64>]>,
}

/// Evaluates `grasp` at every θ of `theta` \[rad\] into `out`, on all of
/// rayon's threads once there are [`PARALLEL_FROM`] angles. After it returns
/// every slot of `out` is written.
///
/// The caller allocates the buffers (the bindings take them from numpy,
/// whose allocator asks the kernel for huge pages on large arrays, so that
/// the first write to a fresh 10⁶-angle output is not one page fault per
/// 4 KiB) and leaves them unwritten: zeroing them first would be a serial
/// pass over every output before the parallel one that overwrites it.
///
/// # Panics
/// If a buffer's length is not n (grasp, valid) or k·n (per contact).
pub fn evaluate(grasp: &Grasp, theta: &[f64], out: Columns<'_>) {
    let n = theta.len();
    let k = grasp.contacts().len();
    assert!(
        out.grasp.iter().all(|v| v.len() == n)
            && out.valid.len() == n
            && out.per_contact.iter().all(|v| v.len() == n * k),
        "output buffers must hold n = {n} (grasp-wide) and k n = {} (per contact) values",
        n * k
    );
    if n == 0 {
        return;
    }
    let hard_contacts = grasp.hard_contacts();
    let chunks = split(out, theta, k);
    let run = |c: Chunk<'_>| fill(grasp, &hard_contacts, c);
    if n >= PARALLEL_FROM {
        chunks.into_par_iter().for_each(run);
    } else {
        chunks.into_iter().for_each(run);
    }
}

/// The output buffers cut into chunks of [`CHUNK`] angles.
fn split<'a>(out: Columns<'a>, theta: &'a [f64], k: usize) -> Vec<Chunk<'a>> {
    let n = theta.len();
    let mut grasp: Vec<_> = out.grasp.into_iter().map(|v| v.chunks_mut(CHUNK)).collect();
    let mut per_contact: Vec<_> = out
        .per_contact
        .into_iter()
        .flat_map(|v| v.chunks_mut(n))
        .map(|column| column.chunks_mut(CHUNK))
        .collect();
    debug_assert_eq!(per_contact.len(), CONTACT_KEYS.len() * k);
    out.valid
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

/// Fills one chunk with the model's own evaluation, the one `softgrasp
/// sweep` prints: [`SoftContact::state_sc`](softgrasp_model::SoftContact::state_sc) of every contact at each θ,
/// their moments summed as [`Grasp::state`] sums them (M_r and M_φ over the
/// contacts in order, undefined when a contact's F_φ is), and
/// [`hard::moment_sc`].
///
/// The loop runs contact by contact over the chunk's angles rather than
/// angle by angle over the contacts: each output column is then written in
/// one sequential stream, and no per-angle [`GraspState`](softgrasp_model::GraspState)
/// is built. The sums see the contacts in the same order, so the values
/// are those of [`Grasp::state`] bit for bit.
fn fill(grasp: &Grasp, hard_contacts: &[HardContact], c: Chunk<'_>) {
    let Chunk {
        theta,
        grasp: mut g,
        valid,
        per_contact: mut pc,
    } = c;
    let k = grasp.contacts().len();
    let sc: Vec<(f64, f64)> = theta.iter().map(|t| t.sin_cos()).collect();
    let mut m_r = vec![0.0; theta.len()];
    let mut m_phi = vec![0.0; theta.len()];
    let mut defined = vec![true; theta.len()];
    for (i, contact) in grasp.contacts().iter().enumerate() {
        let h = contact.setup().h;
        let [delta_r, delta_phi, phi, f_r, f_phi] =
            [0, 1, 2, 3, 4].map(|q| std::mem::take(&mut pc[q * k + i]));
        for (j, (&th, &(sin_t, cos_t))) in theta.iter().zip(&sc).enumerate() {
            let s = contact.state_sc(th, sin_t, cos_t);
            delta_r[j].write(s.delta_r);
            delta_phi[j].write(s.delta_phi.unwrap_or(f64::NAN));
            phi[j].write(s.phi.unwrap_or(f64::NAN));
            // With the finger centre inside the object (28)–(37) do not
            // apply and the command prints no F_r either.
            f_r[j].write(if s.regime == Regime::CentreInside {
                f64::NAN
            } else {
                s.f_r
            });
            f_phi[j].write(s.f_phi.unwrap_or(f64::NAN));
            m_r[j] += s.moment_r();
            match s.f_phi {
                Some(f) => m_phi[j] -= h * f,
                None => defined[j] = false,
            }
        }
    }
    let range = grasp.valid_range();
    for (j, (&th, &(sin_t, cos_t))) in theta.iter().zip(&sc).enumerate() {
        let m = m_r[j] + m_phi[j];
        let [m_out, m_r_out, m_phi_out] =
            if defined[j] && m.is_finite() && m_r[j].is_finite() && m_phi[j].is_finite() {
                [m, m_r[j], m_phi[j]]
            } else {
                [f64::NAN; 3]
            };
        g[0][j].write(m_out);
        g[1][j].write(m_r_out);
        g[2][j].write(m_phi_out);
        g[3][j].write(hard::moment_sc(hard_contacts, sin_t, cos_t));
        valid[j].write(range.contains(th));
    }
}
