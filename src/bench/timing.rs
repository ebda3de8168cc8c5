//! The closed-form timings: one M(θ), the parallel sweep and the atlas
//! grid against one thread, and the clock gauge beside them.

use crate::atlas::{AtlasBase, DynamicOptions, grid};
use rayon::prelude::*;
use softgrasp_model::{Grasp, Scene};
use std::hint::black_box;
use std::time::Instant;

/// The median of `v` (the mean of the middle two for an even count); 0 for
/// none, so that a count of zero still gives a number.
pub(crate) fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n == 0 {
        return 0.0;
    }
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// Median nanoseconds of one f64 multiply whose input is the previous
/// product: the latency of the multiplier, a clock gauge (4 cycles on Intel
/// cores since Skylake, so 4 / this is the clock in GHz there). At least
/// one link and one repetition are run.
#[must_use]
pub fn f64_mul_ns(links: u32, reps: usize) -> f64 {
    let (links, reps) = (links.max(1), reps.max(1));
    let mut times = Vec::with_capacity(reps);
    for _ in 0..reps {
        let a = black_box(1.000_000_1_f64);
        let t0 = Instant::now();
        let mut x = black_box(1.0_f64);
        for _ in 0..links {
            x *= a;
        }
        black_box(x);
        times.push(t0.elapsed().as_secs_f64() * 1e9 / f64::from(links));
    }
    median(times)
}

/// The 1024 rotations θ \[rad\] that [`moment_ns`] cycles through: evenly
/// spaced over 99 % of the grasp's valid range.
#[must_use]
pub fn moment_thetas(grasp: &Grasp) -> Vec<f64> {
    let r = grasp.valid_range();
    (0..1024)
        .map(|k| r.lo.theta * 0.99 + (r.hi.theta - r.lo.theta) * 0.99 * f64::from(k) / 1023.0)
        .collect()
}

/// Median nanoseconds of one `grasp.moment(θ)` over [`moment_thetas`].
/// At least one evaluation and one repetition are run.
#[must_use]
pub fn moment_ns(grasp: &Grasp, evals: usize, reps: usize) -> f64 {
    let (evals, reps) = (evals.max(1), reps.max(1));
    let thetas = moment_thetas(grasp);
    let mut times = Vec::with_capacity(reps);
    for _ in 0..reps {
        let t0 = Instant::now();
        let mut acc = 0.0;
        for k in 0..evals {
            acc += grasp.moment(black_box(thetas[k & 1023])).unwrap_or(0.0);
        }
        black_box(acc);
        times.push(t0.elapsed().as_secs_f64() * 1e9 / evals as f64);
    }
    median(times)
}

/// The grasps of a parameter sweep: example 1 with the contacts moved along
/// the faces.
fn sweep_grasps(count: usize) -> Vec<Grasp> {
    let base = Scene::preset("ex1").expect("preset");
    (0..count)
        .map(|i| {
            let mut setups = base.contacts.clone();
            let l = -55.0 + 110.0 * i as f64 / count as f64;
            setups[0].l = l;
            setups[1].l = -l;
            setups[0].face_extent = None;
            setups[1].face_extent = None;
            Grasp::new(&setups).expect("valid sweep grasp")
        })
        .collect()
}

fn sweep_work(grasps: &[Grasp], thetas: usize) -> f64 {
    grasps
        .par_iter()
        .map(|g| {
            let r = g.valid_range();
            (0..thetas)
                .map(|k| {
                    g.moment(r.lo.theta + r.width() * (k as f64 + 0.5) / thetas as f64)
                        .unwrap_or(0.0)
                })
                .sum::<f64>()
        })
        .sum()
}

/// Speed-up of the sweep on `threads` threads over one, and `threads`.
#[must_use]
pub fn sweep_speedup(quick: bool) -> (f64, usize) {
    let threads = std::thread::available_parallelism().map_or(1, usize::from);
    let grasps = sweep_grasps(if quick { 128 } else { 256 });
    let thetas = if quick { 20_000 } else { 40_000 };
    (speedup(threads, || sweep_work(&grasps, thetas)), threads)
}

/// Speed-up of an atlas grid (example 1's object, dynamic runs included) on
/// `threads` threads over one.
#[must_use]
pub fn atlas_speedup(quick: bool, threads: usize) -> f64 {
    let base = AtlasBase::from_scene(&Scene::preset("ex1").expect("preset"), 0.5);
    let ls: Vec<f64> = (0..if quick { 8 } else { 12 })
        .map(|k| -55.0 + 10.0 * f64::from(k))
        .collect();
    let hs: Vec<f64> = (0..6).map(|k| 20.0 + 8.0 * f64::from(k)).collect();
    let dynamic = DynamicOptions {
        omega0: 1.0,
        duration: 0.05,
        dt: 1e-4,
        lock_translation: true,
    };
    speedup(threads, || grid(&base, &ls, &hs, Some(&dynamic)))
}

/// The median over five runs of `work`'s time on one thread over its time
/// on `threads`: each run times both, one right after the other, so that a
/// change in the machine's load between runs falls on both alike.
fn speedup<R: Send>(threads: usize, work: impl Fn() -> R + Sync) -> f64 {
    let pool = |n| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .expect("thread pool")
    };
    let (one, all) = (pool(1), pool(threads));
    let mut ratios = Vec::new();
    for _ in 0..5 {
        let t0 = Instant::now();
        black_box(one.install(&work));
        let t1 = t0.elapsed().as_secs_f64();
        let t0 = Instant::now();
        black_box(all.install(&work));
        ratios.push(t1 / t0.elapsed().as_secs_f64());
    }
    median(ratios)
}
