//! A full bench run: every measurement in turn, and the median of several
//! runs.

use super::game::game_figures;
use super::machine::machine;
use super::report::{BenchReport, GraspFigures, median_of};
use super::timing::{atlas_speedup, f64_mul_ns, median, moment_ns, sweep_speedup};
use super::world::{GraspWorld, WorldKind};
use softgrasp_model::Scene;
use std::time::Instant;

/// Soft and rigid step times for `n` grasps.
#[must_use]
pub fn grasp_figures(n: usize, dt: f64, quick: bool) -> GraspFigures {
    let mut soft = GraspWorld::with_filter(n, WorldKind::SoftGroups, dt);
    let mut hooks = GraspWorld::with_filter(n, WorldKind::SoftHooks, dt);
    let mut rigid = GraspWorld::with_filter(n, WorldKind::Rigid, dt);
    for _ in 0..20 {
        soft.step();
        hooks.step();
        rigid.step();
    }
    // Enough steps per repetition for ~10 ms (rigid ~0.5 µs per grasp).
    let steps = (40_000 / n.max(1)).clamp(10, 4000);
    let reps = if quick { 7 } else { 11 };
    let time = |w: &mut GraspWorld| {
        let t0 = Instant::now();
        for _ in 0..steps {
            w.step();
        }
        t0.elapsed().as_secs_f64() * 1e6 / (steps * n) as f64
    };
    let (mut ts, mut th, mut tr, mut ratios, mut ratios_h) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for _ in 0..reps {
        let a = time(&mut soft);
        let h = time(&mut hooks);
        let b = time(&mut rigid);
        ts.push(a);
        th.push(h);
        tr.push(b);
        ratios.push(a / b);
        ratios_h.push(h / b);
    }
    GraspFigures {
        n,
        soft_us_per_step: median(ts),
        rigid_us_per_step: median(tr),
        ratio: median(ratios),
        soft_hooks_us_per_step: median(th),
        ratio_hooks: median(ratios_h),
    }
}

/// Runs every measurement. `quick` keeps it under 20 s.
#[must_use]
pub fn run(quick: bool) -> BenchReport {
    run_with_progress(quick, &mut |_| {})
}

/// `runs` full runs (at least one) and the median of each figure over them
/// ([`median_of`]); `progress` hears each run's stages, prefixed with
/// `"run k of n: "` when there are several.
pub fn run_many(quick: bool, runs: usize, progress: &mut dyn FnMut(&str)) -> BenchReport {
    let runs = runs.max(1);
    let reports: Vec<BenchReport> = (1..=runs)
        .map(|k| {
            if runs == 1 {
                run_with_progress(quick, progress)
            } else {
                run_with_progress(quick, &mut |stage| {
                    progress(&format!("run {k} of {runs}: {stage}"));
                })
            }
        })
        .collect();
    median_of(&reports).expect("at least one run")
}

/// [`run`], telling `progress` which measurement starts (one line each, such
/// as `"M(theta), two contacts"` or `"1000 grasps"`), and `"done"` at the end.
pub fn run_with_progress(quick: bool, progress: &mut dyn FnMut(&str)) -> BenchReport {
    let dt = 1e-3;
    let ex1 = Scene::preset("ex1").expect("preset");
    progress("clock gauge");
    let mul = f64_mul_ns(if quick { 2_000_000 } else { 10_000_000 }, 5);
    progress("M(theta), two contacts");
    let moment = moment_ns(
        ex1.grasp(),
        if quick { 2_000_000 } else { 10_000_000 },
        if quick { 5 } else { 9 },
    );
    progress("parallel sweep");
    let (speedup, threads) = sweep_speedup(quick);
    progress("atlas grid");
    let atlas = atlas_speedup(quick, threads);
    let sizes: &[usize] = &[1, 10, 100, 1000];
    let grasps = sizes
        .iter()
        .map(|&n| {
            progress(&format!("{n} grasp{}", if n == 1 { "" } else { "s" }));
            grasp_figures(n, dt, quick)
        })
        .collect();
    let game = [0, 200]
        .iter()
        .map(|&others| {
            progress(&format!("60 Hz game world, {others} other bodies"));
            game_figures(others, if quick { 3 } else { 5 })
        })
        .collect();
    progress("done");
    BenchReport {
        moment_ns_per_eval: moment,
        sweep_parallel_speedup: speedup,
        threads,
        atlas_parallel_speedup: atlas,
        grasps,
        game,
        dt_s: dt,
        machine: machine(),
        f64_mul_ns: mul,
        runs: 1,
    }
}
