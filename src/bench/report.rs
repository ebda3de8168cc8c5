//! The figures of one or several runs, the performance targets they are
//! held to, and the text and JSON that `softgrasp bench` prints.

use super::game::{GAME_DT, GameFigures};
use super::timing::median;
use serde::Serialize;

/// One world size.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct GraspFigures {
    /// Number of grasps in the world.
    pub n: usize,
    /// Wall time per step with soft fingers, per grasp \[µs\]: the plugin
    /// with [`PairFilter::CollisionGroups`](rapier_softfinger::PairFilter::CollisionGroups), so that Rapier does no work for
    /// finger–box pairs.
    pub soft_us_per_step: f64,
    /// Wall time per step with Rapier's rigid contact, per grasp \[µs\].
    pub rigid_us_per_step: f64,
    /// soft / rigid, median of the per-repetition ratios.
    pub ratio: f64,
    /// The same with the plugin's default [`PairFilter::Hooks`](rapier_softfinger::PairFilter::Hooks) \[µs\].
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
    /// Soft and rigid frame times of the 60 Hz game world.
    pub game: Vec<GameFigures>,
    /// Time step of the worlds \[s\].
    pub dt_s: f64,
    /// CPU model (with its family, model and stepping numbers where
    /// `/proc/cpuinfo` gives them) and hardware thread count.
    pub machine: String,
    /// One dependent f64 multiply \[ns\], measured beside the figures: a
    /// clock gauge ([`f64_mul_ns`](super::f64_mul_ns)) that tells a slow host from slow code.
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

/// One performance target and whether a report meets it.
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

/// The targets: M(θ) ≤ 50 ns, both parallel speed-ups ≥ 1.8×, the
/// soft/rigid step-time ratio ≤ 1.0 at 1 grasp and ≤ 0.6 at 1000, and the
/// game world's soft/rigid frame ratio ≤ 2.0 with no other bodies and ≤ 1.3
/// with 200 (where the report has those sizes).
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
    for (others, bound) in [(0, 2.0), (200, 1.3)] {
        if let Some(g) = rep.game.iter().find(|g| g.others == others) {
            t.push(target(
                format!("60 Hz frame, {others} bodies"),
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
    let game = first
        .game
        .iter()
        .map(|g0| {
            let rows: Vec<&GameFigures> = reports
                .iter()
                .filter_map(|r| r.game.iter().find(|g| g.others == g0.others))
                .collect();
            let m = |f: fn(&GameFigures) -> f64| median(rows.iter().map(|g| f(g)).collect());
            GameFigures {
                others: g0.others,
                soft_us_per_frame: m(|g| g.soft_us_per_frame),
                rigid_us_per_frame: m(|g| g.rigid_us_per_frame),
                ratio: m(|g| g.ratio),
                soft_awake_us_per_frame: m(|g| g.soft_awake_us_per_frame),
                rigid_awake_us_per_frame: m(|g| g.rigid_awake_us_per_frame),
                ratio_awake: m(|g| g.ratio_awake),
            }
        })
        .collect();
    Some(BenchReport {
        moment_ns_per_eval: m(|r| r.moment_ns_per_eval),
        sweep_parallel_speedup: m(|r| r.sweep_parallel_speedup),
        threads: first.threads,
        atlas_parallel_speedup: m(|r| r.atlas_parallel_speedup),
        grasps,
        game,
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
    if !rep.game.is_empty() {
        o.push_str(&format!(
            "\ngame world, 1 held box  soft [us/frame]  rigid  soft/rigid  held awake: soft  rigid  soft/rigid   (dt = 1/{:.0} s)\n",
            1.0 / GAME_DT
        ));
        for g in &rep.game {
            o.push_str(&format!(
                "{:>6} other bodies  {:>15.1}  {:>5.1}  {:>10.3}  {:>16.1}  {:>5.1}  {:>10.3}\n",
                g.others,
                g.soft_us_per_frame,
                g.rigid_us_per_frame,
                g.ratio,
                g.soft_awake_us_per_frame,
                g.rigid_awake_us_per_frame,
                g.ratio_awake
            ));
        }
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
