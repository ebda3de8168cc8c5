//! The bench's worlds, report, targets and machine line.

use super::*;
use crate::units::real;
use rapier_softfinger::rapier::prelude::*;
use softgrasp_model::Scene;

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
fn the_game_worlds_hold_their_box_with_the_same_bodies() {
    // Like with like at 60 Hz: the same bodies and colliders soft and
    // rigid; the soft world holds its box with both fingertips (and lets
    // it sleep), the others rest on the ground.
    let mut soft = GameWorld::new(20, true, false);
    let mut rigid = GameWorld::new(20, false, false);
    for _ in 0..GAME_FRAMES {
        soft.step();
        rigid.step();
    }
    for w in [&soft, &rigid] {
        assert_eq!(w.world.bodies.len(), 20 + 4);
        assert_eq!(w.world.colliders.len(), 20 + 4);
        assert_eq!(w.world.integration_parameters.dt, real(GAME_DT));
    }
    assert_eq!(soft.soft.reports().len(), 2);
    let held = soft.world.bodies[soft.held].translation();
    assert!(
        (held - Vector::new(0.0, 0.5)).length() < real(2e-3),
        "{held:?}"
    );
    assert!(soft.world.bodies[soft.held].is_sleeping());
    let awake = soft
        .world
        .bodies
        .iter()
        .filter(|(_, b)| b.is_dynamic() && !b.is_sleeping())
        .count();
    assert_eq!(awake, 20, "the others are kept awake");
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
        game: vec![GameFigures {
            others: 200,
            soft_us_per_frame: 70.0,
            rigid_us_per_frame: 60.0,
            ratio: 1.2,
            soft_awake_us_per_frame: 80.0,
            rigid_awake_us_per_frame: 60.0,
            ratio_awake: 1.3,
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
    // The atlas, the hooks figures and the gauge too.
    for key in ["atlas_parallel_speedup", "f64_mul_ns"] {
        assert!(v.get(key).is_some(), "{key} missing");
    }
    assert!(g.get("ratio_hooks").is_some());
    let game = &v["game"][0];
    for key in [
        "others",
        "soft_us_per_frame",
        "rigid_us_per_frame",
        "ratio",
        "ratio_awake",
    ] {
        assert!(game.get(key).is_some(), "game[0].{key} missing");
    }
    // The printed JSON: the same fields beside the runs and the targets.
    let printed: serde_json::Value = serde_json::from_str(&json(&rep)).expect("bench JSON parses");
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
    // M(θ), the two speed-ups, one grasp size and the game world at 200.
    assert_eq!(printed["targets"].as_array().map(Vec::len), Some(5));
    assert_eq!(printed["targets"][4]["figure"], "60 Hz frame, 200 bodies");
    assert_eq!(printed["targets"][4]["met"], true);
}

/// A report whose every figure is `x` (the ratios too), with grasp
/// sizes `ns` and the game world with 0 and 200 other bodies.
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
        game: [0, 200]
            .iter()
            .map(|&others| GameFigures {
                others,
                soft_us_per_frame: x,
                rigid_us_per_frame: x,
                ratio: x,
                soft_awake_us_per_frame: x,
                rigid_awake_us_per_frame: x,
                ratio_awake: x,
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
    rep.game[0].ratio = 2.0; // no other bodies, at its bound: met
    rep.game[1].ratio = 1.31; // 200 others, above 1.3: not met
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
            ("60 Hz frame, 0 bodies", 2.0, true),
            ("60 Hz frame, 200 bodies", 1.3, false),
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
    one.game.clear();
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
    assert!(line("60 Hz frame, 200 bodies").ends_with("1.310  <= 1.3     not met"));
    assert!(shown.contains("game world, 1 held box"), "{shown}");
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
