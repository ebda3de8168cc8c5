//! `softgrasp bench`: the speed figures of the README, measured on this
//! machine.
//!
//! - `moment_ns_per_eval`: one two-contact M(θ) of the closed form (the
//!   paper's example 1), median over repetitions.
//! - `sweep_parallel_speedup`: a parameter sweep of M(θ) over many scenes on
//!   all threads against one thread (rayon pools of each size).
//! - `grasps`: worlds of n grasps (two fixed discs of r = 10 mm and a 0.3 kg
//!   box of 100 × 120 mm each, under gravity, sleeping off), stepped with the
//!   soft-finger plugin and with Rapier's own rigid contact between the same
//!   discs and boxes; same dt and solver settings. The two are timed in turns
//!   and each figure is the median of several repetitions.
//! - `machine` and `f64_mul_ns`: the CPU (its name and, on x86, its family,
//!   model and stepping numbers) and the latency of one dependent f64
//!   multiply, measured in the same run: a shared machine's speed varies
//!   from day to day, and the gauge tells a slow host from slow code.
//! - `runs` and `targets`: how many full runs each figure is the median of
//!   (`--runs N`, [`run_many`]), and the README's performance targets with
//!   whether the figures meet them ([`targets`]). The targets are for
//!   medians: one run on a shared machine scatters around them.

use rapier_softfinger::pipeline::PairFilter;
use rapier_softfinger::rapier::prelude::*;
use rapier_softfinger::{Fingertip, SoftFingerBuilder, SoftFingerPipeline};
use rayon::prelude::*;
use serde::Serialize;
use softgrasp_model::{Grasp, Scene};
use std::hint::black_box;
use std::time::Instant;

/// One world size.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct GraspFigures {
    /// Number of grasps in the world.
    pub n: usize,
    /// Wall time per step with soft fingers, per grasp \[µs\]: the plugin
    /// with [`PairFilter::CollisionGroups`], so that Rapier does no work for
    /// finger–box pairs.
    pub soft_us_per_step: f64,
    /// Wall time per step with Rapier's rigid contact, per grasp \[µs\].
    pub rigid_us_per_step: f64,
    /// soft / rigid, median of the per-repetition ratios.
    pub ratio: f64,
    /// The same with the plugin's default [`PairFilter::Hooks`] \[µs\].
    pub soft_hooks_us_per_step: f64,
    /// soft (hooks) / rigid.
    pub ratio_hooks: f64,
}

/// The JSON of `softgrasp bench --json` (its field names are public).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct BenchReport {
    /// One two-contact M(θ) \[ns\].
    pub moment_ns_per_eval: f64,
    /// Parallel sweep on all threads over one thread.
    pub sweep_parallel_speedup: f64,
    /// Threads used for the parallel sweep.
    pub threads: usize,
    /// An atlas grid with its dynamic runs on all threads over one thread.
    pub atlas_parallel_speedup: f64,
    /// Soft and rigid step times.
    pub grasps: Vec<GraspFigures>,
    /// Time step of the worlds \[s\].
    pub dt_s: f64,
    /// CPU model (with its family, model and stepping numbers where
    /// `/proc/cpuinfo` gives them) and hardware thread count.
    pub machine: String,
    /// One dependent f64 multiply \[ns\], measured beside the figures: a
    /// clock gauge ([`f64_mul_ns`]) that tells a slow host from slow code.
    pub f64_mul_ns: f64,
    /// How many full runs each figure is the median of ([`median_of`]); 1
    /// for one run.
    pub runs: usize,
}

/// Most full runs `softgrasp bench --runs` takes.
pub const MAX_RUNS: i64 = 100;

/// Whether a figure must stay at most or at least at its bound.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum Relation {
    /// measured ≤ bound.
    #[serde(rename = "<=")]
    AtMost,
    /// measured ≥ bound.
    #[serde(rename = ">=")]
    AtLeast,
}

impl Relation {
    /// `"<="` or `">="`, as the JSON writes it.
    #[must_use]
    pub fn symbol(self) -> &'static str {
        match self {
            Self::AtMost => "<=",
            Self::AtLeast => ">=",
        }
    }
}

/// One performance target of the README and whether a report meets it.
/// The targets are for medians over runs: one run of a shared machine
/// scatters around them (see `--runs`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Target {
    /// The figure, as the text output names it.
    pub figure: String,
    /// Its value in the report, in `unit`.
    pub measured: f64,
    /// How `measured` must compare with `bound`.
    pub relation: Relation,
    /// The target, in `unit`.
    pub bound: f64,
    /// `"ns"`, `"x"` (a speed-up) or `""` (a ratio of times).
    pub unit: &'static str,
    /// Whether `measured` meets `bound` (never for a NaN).
    pub met: bool,
}

/// The targets: M(θ) ≤ 50 ns, both parallel speed-ups ≥ 1.8×, and the
/// soft/rigid step-time ratio ≤ 1.0 at 1 grasp and ≤ 0.6 at 1000 (where the
/// report has those sizes).
#[must_use]
pub fn targets(rep: &BenchReport) -> Vec<Target> {
    let target = |figure: String, measured: f64, relation, bound, unit| Target {
        met: match relation {
            Relation::AtMost => measured <= bound,
            Relation::AtLeast => measured >= bound,
        },
        figure,
        measured,
        relation,
        bound,
        unit,
    };
    let threads = match rep.threads {
        1 => "1 thread".to_string(),
        n => format!("{n} threads"),
    };
    let mut t = vec![
        target(
            "M(theta), two contacts".into(),
            rep.moment_ns_per_eval,
            Relation::AtMost,
            50.0,
            "ns",
        ),
        target(
            format!("parallel sweep, {threads}"),
            rep.sweep_parallel_speedup,
            Relation::AtLeast,
            1.8,
            "x",
        ),
        target(
            format!("atlas grid, {threads}"),
            rep.atlas_parallel_speedup,
            Relation::AtLeast,
            1.8,
            "x",
        ),
    ];
    for (n, bound) in [(1, 1.0), (1000, 0.6)] {
        if let Some(g) = rep.grasps.iter().find(|g| g.n == n) {
            let plural = if n == 1 { "" } else { "s" };
            t.push(target(
                format!("soft/rigid, {n} grasp{plural}"),
                g.ratio,
                Relation::AtMost,
                bound,
                "",
            ));
        }
    }
    t
}

/// The report of several runs: each figure the median of the runs' figures
/// (a grasp size's over the runs that have it), `runs` their total; the
/// machine, threads and dt of the first. `None` without a report.
#[must_use]
pub fn median_of(reports: &[BenchReport]) -> Option<BenchReport> {
    let first = reports.first()?;
    let m = |f: fn(&BenchReport) -> f64| median(reports.iter().map(f).collect());
    let grasps = first
        .grasps
        .iter()
        .map(|g0| {
            let rows: Vec<&GraspFigures> = reports
                .iter()
                .filter_map(|r| r.grasps.iter().find(|g| g.n == g0.n))
                .collect();
            let m = |f: fn(&GraspFigures) -> f64| median(rows.iter().map(|g| f(g)).collect());
            GraspFigures {
                n: g0.n,
                soft_us_per_step: m(|g| g.soft_us_per_step),
                rigid_us_per_step: m(|g| g.rigid_us_per_step),
                ratio: m(|g| g.ratio),
                soft_hooks_us_per_step: m(|g| g.soft_hooks_us_per_step),
                ratio_hooks: m(|g| g.ratio_hooks),
            }
        })
        .collect();
    Some(BenchReport {
        moment_ns_per_eval: m(|r| r.moment_ns_per_eval),
        sweep_parallel_speedup: m(|r| r.sweep_parallel_speedup),
        threads: first.threads,
        atlas_parallel_speedup: m(|r| r.atlas_parallel_speedup),
        grasps,
        dt_s: first.dt_s,
        machine: first.machine.clone(),
        f64_mul_ns: m(|r| r.f64_mul_ns),
        runs: reports.iter().map(|r| r.runs).sum(),
    })
}

/// The JSON of `softgrasp bench --json`: the report's fields and its
/// [`targets`].
#[derive(Serialize)]
struct BenchJson<'a> {
    #[serde(flatten)]
    report: &'a BenchReport,
    targets: Vec<Target>,
}

/// The report as the JSON `softgrasp bench --json` prints.
#[must_use]
pub fn json(rep: &BenchReport) -> String {
    let doc = BenchJson {
        report: rep,
        targets: targets(rep),
    };
    serde_json::to_string_pretty(&doc).unwrap_or_default()
}

#[allow(clippy::unnecessary_cast)]
fn real(x: f64) -> Real {
    x as Real
}

fn median(mut v: Vec<f64>) -> f64 {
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

/// The CPU model and the number of hardware threads.
#[must_use]
pub fn machine() -> String {
    let threads = std::thread::available_parallelism().map_or(1, usize::from);
    machine_from_cpuinfo(
        &std::fs::read_to_string("/proc/cpuinfo").unwrap_or_default(),
        threads,
    )
}

/// The machine line from the text of `/proc/cpuinfo`: the model name, then
/// the family, model and stepping numbers where given (a virtual machine may
/// name only "Xeon Processor"; the numbers tell its hosts apart, such as
/// family 6, model 85 for a Skylake or Cascade Lake server core), then the
/// thread count. Without a model name, the architecture.
#[must_use]
pub fn machine_from_cpuinfo(cpuinfo: &str, threads: usize) -> String {
    let field = |key: &str| {
        cpuinfo
            .lines()
            .find(|l| l.split(':').next().is_some_and(|k| k.trim() == key))
            .and_then(|l| l.split_once(':'))
            .map(|(_, v)| v.trim().to_string())
            .filter(|v| !v.is_empty())
    };
    let name = field("model name").unwrap_or_else(|| std::env::consts::ARCH.to_string());
    let ids = match (field("cpu family"), field("model"), field("stepping")) {
        (Some(f), Some(m), Some(s)) => format!(" (family {f}, model {m}, stepping {s})"),
        _ => String::new(),
    };
    let plural = if threads == 1 { "" } else { "s" };
    format!("{name}{ids}, {threads} hardware thread{plural}")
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
        black_box(one.install(|| sweep_work(&grasps, thetas)));
        let t1 = t0.elapsed().as_secs_f64();
        let t0 = Instant::now();
        black_box(all.install(|| sweep_work(&grasps, thetas)));
        let tn = t0.elapsed().as_secs_f64();
        ratios.push(t1 / tn);
    }
    (median(ratios), threads)
}

/// Speed-up of an atlas grid (example 1's object, dynamic runs included) on
/// `threads` threads over one.
#[must_use]
pub fn atlas_speedup(quick: bool, threads: usize) -> f64 {
    use crate::atlas::{AtlasBase, DynamicOptions, grid};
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
        black_box(one.install(|| grid(&base, &ls, &hs, Some(&dynamic))));
        let t1 = t0.elapsed().as_secs_f64();
        let t0 = Instant::now();
        black_box(all.install(|| grid(&base, &ls, &hs, Some(&dynamic))));
        ratios.push(t1 / t0.elapsed().as_secs_f64());
    }
    median(ratios)
}

/// A world of `n` grasps; with `soft`, the discs are soft fingers.
pub struct GraspWorld {
    /// The world.
    pub world: PhysicsWorld,
    /// The plugin (empty for the rigid world).
    pub soft: SoftFingerPipeline,
    /// Whether the plugin steps the world.
    pub soft_on: bool,
}

/// Which world [`GraspWorld::with_filter`] builds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WorldKind {
    /// Rapier's rigid contact between the discs and the boxes.
    Rigid,
    /// Soft fingers, rigid contact turned off by the plugin's hook.
    SoftHooks,
    /// Soft fingers, rigid contact turned off by collision groups.
    SoftGroups,
}

impl GraspWorld {
    /// Builds the world.
    #[must_use]
    pub fn new(n: usize, soft_on: bool, dt: f64) -> Self {
        Self::with_filter(
            n,
            if soft_on {
                WorldKind::SoftGroups
            } else {
                WorldKind::Rigid
            },
            dt,
        )
    }

    /// Builds the world of the given kind.
    #[must_use]
    pub fn with_filter(n: usize, kind: WorldKind, dt: f64) -> Self {
        let soft_on = kind != WorldKind::Rigid;
        let mut world = PhysicsWorld::new();
        world.integration_parameters.dt = real(dt);
        let mut soft = SoftFingerPipeline::new();
        if kind == WorldKind::SoftGroups {
            soft = soft.with_pair_filter(PairFilter::CollisionGroups(Group::GROUP_32));
        }
        let side = (n as f64).sqrt().ceil() as usize;
        for i in 0..n {
            let (cx, cy) = ((i % side) as Real * 0.5, (i / side) as Real * 0.5);
            let body = world.bodies.insert(
                RigidBodyBuilder::dynamic()
                    .translation(Vector::new(cx, cy))
                    .can_sleep(false),
            );
            let co = world.colliders.insert_with_parent(
                ColliderBuilder::cuboid(0.05, 0.06).mass(0.3),
                body,
                &mut world.bodies,
            );
            if soft_on {
                soft.insert_object(co, &mut world.colliders)
                    .expect("cuboid");
            }
            for (dx, towards) in [(0.058, std::f64::consts::PI), (-0.058, 0.0)] {
                let fb = world
                    .bodies
                    .insert(RigidBodyBuilder::fixed().translation(Vector::new(cx + dx, cy + 0.03)));
                let fc = world.colliders.insert_with_parent(
                    ColliderBuilder::ball(0.010),
                    fb,
                    &mut world.bodies,
                );
                if soft_on {
                    let finger = SoftFingerBuilder::new(Fingertip::PAPER)
                        .pointing(towards)
                        .build();
                    soft.insert_finger(fc, finger, &mut world.colliders)
                        .expect("ball");
                }
            }
        }
        Self {
            world,
            soft,
            soft_on,
        }
    }

    /// One step.
    pub fn step(&mut self) {
        if self.soft_on {
            self.soft.step_world(&mut self.world, &(), &());
        } else {
            self.world.step();
        }
    }
}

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
    progress("done");
    BenchReport {
        moment_ns_per_eval: moment,
        sweep_parallel_speedup: speedup,
        threads,
        atlas_parallel_speedup: atlas,
        grasps,
        dt_s: dt,
        machine: machine(),
        f64_mul_ns: mul,
        runs: 1,
    }
}

/// The figures as a table.
#[must_use]
pub fn text(rep: &BenchReport) -> String {
    let mut o = format!(
        "machine: {}\nf64 multiply, dependent: {:.3} ns (clock {:.2} GHz if it takes 4 cycles)\nM(theta), two contacts: {:.1} ns per evaluation\nparallel sweep: {:.2}x on {} thread{}; atlas grid {:.2}x\n\ngrasps  soft, groups [us/step/grasp]  soft, hooks  rigid  groups/rigid  hooks/rigid   (dt = {} s)\n",
        rep.machine,
        rep.f64_mul_ns,
        4.0 / rep.f64_mul_ns,
        rep.moment_ns_per_eval,
        rep.sweep_parallel_speedup,
        rep.threads,
        if rep.threads == 1 { "" } else { "s" },
        rep.atlas_parallel_speedup,
        rep.dt_s
    );
    for g in &rep.grasps {
        o.push_str(&format!(
            "{:>6}  {:>27.3}  {:>11.3}  {:>5.3}  {:>12.3}  {:>11.3}\n",
            g.n,
            g.soft_us_per_step,
            g.soft_hooks_us_per_step,
            g.rigid_us_per_step,
            g.ratio,
            g.ratio_hooks
        ));
    }
    if rep.runs > 1 {
        o.push_str(&format!(
            "\ntargets (each figure the median of {} runs):\n",
            rep.runs
        ));
    } else {
        o.push_str("\ntargets (for medians; one run scatters around them, --runs N gives the median of N):\n");
    }
    for t in targets(rep) {
        let rel = t.relation.symbol();
        let (unit, digits) = match t.unit {
            "" => (String::new(), 3),
            "x" => ("x".to_string(), 2),
            u => (format!(" {u}"), 1),
        };
        let measured = format!("{:.digits$}{unit}", t.measured);
        let bound = format!("{rel} {}{unit}", t.bound);
        let verdict = if t.met { "met" } else { "not met" };
        o.push_str(&format!(
            "  {:<28} {measured:>12}  {bound:<10} {verdict}\n",
            t.figure
        ));
    }
    o
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Rapier's finger–box contact pairs with at least one active contact.
    fn rigid_touching(w: &GraspWorld) -> usize {
        w.world
            .narrow_phase
            .contact_pairs()
            .filter(|p| p.has_any_active_contact())
            .count()
    }

    #[test]
    fn the_soft_and_rigid_bench_worlds_hold_the_same_grasps() {
        // The ratios compare like with like: the same bodies, colliders and
        // dt; in the soft world every finger touches its box through the
        // plugin alone, in the rigid world through Rapier alone; and both
        // hold their boxes (a world whose boxes fell away would time nothing).
        let n = 4;
        let dt = 1e-3;
        let mut soft = GraspWorld::with_filter(n, WorldKind::SoftGroups, dt);
        let mut hooks = GraspWorld::with_filter(n, WorldKind::SoftHooks, dt);
        let mut rigid = GraspWorld::with_filter(n, WorldKind::Rigid, dt);
        let start: Vec<Vector> = soft
            .world
            .bodies
            .iter()
            .map(|(_, b)| b.translation())
            .collect();
        for _ in 0..200 {
            soft.step();
            hooks.step();
            rigid.step();
        }
        for w in [&soft, &hooks, &rigid] {
            assert_eq!(w.world.bodies.len(), 3 * n);
            assert_eq!(w.world.colliders.len(), 3 * n);
            assert_eq!(w.world.integration_parameters.dt, real(dt));
            // 200 ms of gravity unopposed would carry a box 196 mm down;
            // held, it moves by well under a millimetre.
            for ((_, b), p0) in w.world.bodies.iter().zip(&start) {
                let moved = (b.translation() - *p0).length();
                assert!(moved < real(1e-3), "a body moved by {moved} m");
            }
        }
        assert_eq!(soft.soft.reports().len(), 2 * n);
        assert_eq!(hooks.soft.reports().len(), 2 * n);
        assert_eq!(rigid.soft.reports().len(), 0);
        assert_eq!(rigid_touching(&soft), 0);
        assert_eq!(rigid_touching(&hooks), 0);
        assert_eq!(rigid_touching(&rigid), 2 * n);
    }

    #[test]
    fn bench_json_names_the_public_fields() {
        let rep = BenchReport {
            moment_ns_per_eval: 40.0,
            sweep_parallel_speedup: 1.9,
            threads: 2,
            atlas_parallel_speedup: 1.9,
            grasps: vec![GraspFigures {
                n: 1,
                soft_us_per_step: 1.0,
                rigid_us_per_step: 2.0,
                ratio: 0.5,
                soft_hooks_us_per_step: 1.5,
                ratio_hooks: 0.75,
            }],
            dt_s: 1e-3,
            machine: "m".into(),
            f64_mul_ns: 1.7,
            runs: 1,
        };
        let v = serde_json::to_value(&rep).expect("serialises");
        for key in [
            "moment_ns_per_eval",
            "sweep_parallel_speedup",
            "threads",
            "grasps",
            "dt_s",
            "machine",
        ] {
            assert!(v.get(key).is_some(), "{key} missing");
        }
        let g = &v["grasps"][0];
        for key in ["n", "soft_us_per_step", "rigid_us_per_step", "ratio"] {
            assert!(g.get(key).is_some(), "grasps[0].{key} missing");
        }
        assert_eq!(g["ratio"], 0.5);
        assert_eq!(v["threads"], 2);
        // Beyond the list: the atlas, the hooks figures and the gauge.
        for key in ["atlas_parallel_speedup", "f64_mul_ns"] {
            assert!(v.get(key).is_some(), "{key} missing");
        }
        assert!(g.get("ratio_hooks").is_some());
        // The printed JSON: the same fields beside the runs and the targets.
        let printed: serde_json::Value =
            serde_json::from_str(&json(&rep)).expect("bench JSON parses");
        for key in ["moment_ns_per_eval", "grasps", "machine", "runs"] {
            assert_eq!(printed.get(key), v.get(key), "{key}");
        }
        let t = &printed["targets"][0];
        assert_eq!(t["figure"], "M(theta), two contacts");
        assert_eq!(t["measured"], 40.0);
        assert_eq!(t["relation"], "<=");
        assert_eq!(t["bound"], 50.0);
        assert_eq!(t["unit"], "ns");
        assert_eq!(t["met"], true);
        assert_eq!(printed["targets"].as_array().map(Vec::len), Some(4));
    }

    /// A report whose every figure is `x` (the ratios too), with grasp
    /// sizes `ns`.
    fn report_of(x: f64, ns: &[usize]) -> BenchReport {
        BenchReport {
            moment_ns_per_eval: x,
            sweep_parallel_speedup: x,
            threads: 2,
            atlas_parallel_speedup: x,
            grasps: ns
                .iter()
                .map(|&n| GraspFigures {
                    n,
                    soft_us_per_step: x,
                    rigid_us_per_step: x,
                    ratio: x,
                    soft_hooks_us_per_step: x,
                    ratio_hooks: x,
                })
                .collect(),
            dt_s: 1e-3,
            machine: "m".into(),
            f64_mul_ns: x,
            runs: 1,
        }
    }

    #[test]
    fn several_runs_give_the_median_of_each_figure() {
        // Four runs of 4, 1, 9 and 2: the median is 3 for every figure,
        // not the mean (4), the first or the last run's, nor the middle
        // two unsorted (5).
        let mut runs: Vec<BenchReport> = [4.0, 1.0, 9.0, 2.0]
            .iter()
            .map(|&x| report_of(x, &[1, 1000]))
            .collect();
        runs[1].machine = "another".into();
        let m = median_of(&runs).expect("four reports");
        assert_eq!(m, {
            let mut want = report_of(3.0, &[1, 1000]);
            want.runs = 4;
            want
        });
        // A size some run lacks: the median of the runs that have it
        // (4, 1 and 9).
        runs[3].grasps.truncate(1);
        let m = median_of(&runs).expect("four reports");
        assert_eq!(m.grasps[1].n, 1000);
        assert_eq!(m.grasps[1].ratio, 4.0);
        assert_eq!(m.grasps[0].ratio, 3.0);
        // Medians of medians add up their runs.
        let again = median_of(&[m.clone(), m]).expect("two reports");
        assert_eq!(again.runs, 8);
        assert_eq!(median_of(&[]), None);
    }

    #[test]
    fn the_targets_say_which_figures_meet_them() {
        let mut rep = report_of(0.0, &[1, 10, 1000]);
        rep.moment_ns_per_eval = 50.0; // at the bound: met
        rep.sweep_parallel_speedup = 1.79; // below 1.8: not met
        rep.atlas_parallel_speedup = f64::NAN; // never met
        rep.grasps[0].ratio = 1.0; // n = 1, at its bound: met
        rep.grasps[1].ratio = 5.0; // n = 10 has no target
        rep.grasps[2].ratio = 0.61; // n = 1000, above 0.6: not met
        let t = targets(&rep);
        let got: Vec<(&str, f64, bool)> = t
            .iter()
            .map(|t| (t.figure.as_str(), t.bound, t.met))
            .collect();
        assert_eq!(
            got,
            [
                ("M(theta), two contacts", 50.0, true),
                ("parallel sweep, 2 threads", 1.8, false),
                ("atlas grid, 2 threads", 1.8, false),
                ("soft/rigid, 1 grasp", 1.0, true),
                ("soft/rigid, 1000 grasps", 0.6, false),
            ]
        );
        assert_eq!(t[0].relation, Relation::AtMost);
        assert_eq!(t[1].relation, Relation::AtLeast);
        // The text and the JSON write a relation alike.
        for r in [Relation::AtMost, Relation::AtLeast] {
            assert_eq!(serde_json::to_value(r).ok(), Some(r.symbol().into()));
        }
        // Without the sizes, without their targets.
        let mut one = report_of(0.0, &[10]);
        one.threads = 1;
        let t = targets(&one);
        assert_eq!(t.len(), 3);
        assert_eq!(t[1].figure, "parallel sweep, 1 thread");
        assert!(text(&one).contains("x on 1 thread; atlas grid"));
        // The text names each target and its verdict.
        let shown = text(&rep);
        assert!(shown.contains("targets (for medians;"), "{shown}");
        let line = |name: &str| {
            shown
                .lines()
                .skip_while(|l| !l.starts_with("targets"))
                .find(|l| l.trim_start().starts_with(name))
                .unwrap_or_else(|| panic!("no line for {name}: {shown}"))
                .to_string()
        };
        assert!(line("M(theta), two contacts").ends_with("50.0 ns  <= 50 ns   met"));
        assert!(line("parallel sweep").ends_with("1.79x  >= 1.8x    not met"));
        assert!(line("soft/rigid, 1000 grasps").ends_with("0.610  <= 0.6     not met"));
        rep.runs = 9;
        assert!(text(&rep).contains("targets (each figure the median of 9 runs):"));
    }

    #[test]
    fn zero_counts_still_give_a_number() {
        // Without the guard, 0 evaluations or links would divide the time
        // by 0 (NaN, or ∞ when the clock ticked), and 0 repetitions would
        // leave no time to take the median of.
        let ex1 = Scene::preset("ex1").expect("preset");
        for reps in [0, 1] {
            assert!(moment_ns(ex1.grasp(), 0, reps).is_finite());
            assert!(f64_mul_ns(0, reps).is_finite());
        }
    }

    #[test]
    fn the_machine_line_names_the_cpu_by_its_numbers_too() {
        let cpuinfo = "processor\t: 0\nvendor_id\t: GenuineIntel\ncpu family\t: 6\nmodel\t\t: 85\nmodel name\t: Intel(R) Xeon(R) Processor @ 2.00GHz\nstepping\t: 4\n\nprocessor\t: 1\nmodel\t\t: 85\n";
        assert_eq!(
            machine_from_cpuinfo(cpuinfo, 2),
            "Intel(R) Xeon(R) Processor @ 2.00GHz (family 6, model 85, stepping 4), 2 hardware threads"
        );
        // Without the numbers (other architectures), the name alone.
        assert_eq!(
            machine_from_cpuinfo("model name : Some CPU\n", 4),
            "Some CPU, 4 hardware threads"
        );
        // Without a model name, the architecture.
        assert_eq!(
            machine_from_cpuinfo("", 1),
            format!("{}, 1 hardware thread", std::env::consts::ARCH)
        );
    }
}
