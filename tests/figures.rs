//! Checks that every figure the `softgrasp` command draws (plot, paper, atlas,
//! demo gripper) is well-formed SVG that holds its curves: the number of
//! series, their legend texts and the axis ranges, not merely that a file exists.

mod support;

use std::path::{Path, PathBuf};
use support::{scratch_dir, softgrasp, success_stdout as ok};

fn tmp(name: &str) -> PathBuf {
    scratch_dir("figures").join(name)
}

/// What a chart holds: its long polylines (the curves) by stroke colour,
/// marker circles by colour, and every text.
struct Svg {
    curves: Vec<(String, Vec<(f64, f64)>)>,
    circles: Vec<String>,
    rects_by_fill: Vec<String>,
    polygons_by_fill: Vec<String>,
    texts: Vec<String>,
    width: f64,
}

fn parse(path: &Path) -> Svg {
    let text = std::fs::read_to_string(path).unwrap();
    assert!(!text.to_lowercase().contains("nan"), "{}", path.display());
    let doc = roxmltree::Document::parse(&text).expect("well-formed SVG");
    let root = doc.root_element();
    assert_eq!(root.tag_name().name(), "svg");
    let width: f64 = root.attribute("width").unwrap().parse().unwrap();
    let mut s = Svg {
        curves: vec![],
        circles: vec![],
        rects_by_fill: vec![],
        polygons_by_fill: vec![],
        texts: vec![],
        width,
    };
    for n in doc.descendants().filter(|n| n.is_element()) {
        match n.tag_name().name() {
            "polyline" => {
                let pts: Vec<(f64, f64)> = n
                    .attribute("points")
                    .unwrap_or("")
                    .split_whitespace()
                    .map(|p| {
                        let (x, y) = p.split_once(',').unwrap();
                        (x.parse().unwrap(), y.parse().unwrap())
                    })
                    .collect();
                if pts.len() > 50 {
                    s.curves
                        .push((n.attribute("stroke").unwrap_or("").to_string(), pts));
                }
            }
            "circle" => s
                .circles
                .push(n.attribute("stroke").unwrap_or("").to_string()),
            "rect" => s
                .rects_by_fill
                .push(n.attribute("fill").unwrap_or("").to_string()),
            "polygon" => s
                .polygons_by_fill
                .push(n.attribute("fill").unwrap_or("").to_string()),
            "text" => s.texts.push(n.text().unwrap_or("").trim().to_string()),
            _ => {}
        }
    }
    s
}

impl Svg {
    fn has_text(&self, needle: &str) -> bool {
        self.texts.iter().any(|t| t.contains(needle))
    }

    /// The numeric tick labels.
    fn numbers(&self) -> Vec<f64> {
        self.texts.iter().filter_map(|t| t.parse().ok()).collect()
    }

    fn distinct_curve_colours(&self) -> usize {
        let mut c: Vec<&str> = self.curves.iter().map(|c| c.0.as_str()).collect();
        c.sort_unstable();
        c.dedup();
        c.len()
    }
}

#[test]
fn moments_of_example_1_hold_four_curves_the_scale_and_the_plugin_markers() {
    let p = tmp("ex1_moments.svg");
    ok(&softgrasp(&[
        "plot",
        "--preset",
        "ex1",
        "--kind",
        "moments",
        "--out",
        p.to_str().unwrap(),
    ]));
    let s = parse(&p);
    assert_eq!(s.width, 800.0);
    assert_eq!(s.curves.len(), 4, "M_r, M_phi, M, M_h");
    assert_eq!(s.distinct_curve_colours(), 4);
    for label in [
        "M_r (26)",
        "M_φ (27)",
        "M = M_r + M_φ (25)",
        "M_h × 10",
        "θ [deg]",
        "moment [N·mm]",
    ] {
        assert!(s.has_text(label), "missing {label:?}: {:?}", s.texts);
    }
    // 11 markers of the plugin's torque and one in the legend.
    let orange = s.circles.iter().filter(|c| *c == "#E67800").count();
    assert_eq!(orange, 12);
    // The θ axis spans the valid range (±2.3 deg) and the moment axis M's ±1500 N·mm.
    let n = s.numbers();
    let (lo, hi) = n
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
    assert!(n.contains(&-2.0) && n.contains(&2.0), "{n:?}");
    assert!(lo <= -1500.0 && hi >= 1500.0, "{lo} {hi}");
    // Every curve spans most of the plot's width.
    for (_, pts) in &s.curves {
        let xs = pts.iter().map(|p| p.0);
        let span = xs.clone().fold(f64::MIN, f64::max) - xs.fold(f64::MAX, f64::min);
        assert!(span > 0.6 * s.width, "{span}");
    }
}

#[test]
fn moments_of_example_3_scale_m_phi_by_100_and_forces_hold_four_curves() {
    let p = tmp("ex3_moments.svg");
    ok(&softgrasp(&[
        "plot",
        "--preset",
        "ex3",
        "--no-sim",
        "--out",
        p.to_str().unwrap(),
    ]));
    let s = parse(&p);
    assert_eq!(s.curves.len(), 4);
    assert!(s.has_text("M_φ × 100") && s.has_text("M_h (6)"));
    assert!(s.circles.is_empty(), "--no-sim draws no markers");
    let f = tmp("ex2_forces.svg");
    ok(&softgrasp(&[
        "plot",
        "--preset",
        "ex2",
        "--kind",
        "forces",
        "--out",
        f.to_str().unwrap(),
    ]));
    let s = parse(&f);
    assert_eq!(s.curves.len(), 4, "F_r1, F_r2, F_phi1, F_phi2");
    // One colour per contact; F_r solid and F_phi dashed.
    assert_eq!(s.distinct_curve_colours(), 2);
    for label in [
        "F_r1 (13)",
        "F_r2 (13)",
        "F_φ1 (14)",
        "F_φ2 (14)",
        "force [N]",
    ] {
        assert!(s.has_text(label), "missing {label:?}");
    }
    let n = s.numbers();
    assert!(n.iter().any(|&x| x >= 15.0), "F_r reaches ~20 N: {n:?}");
}

#[test]
fn scene_drawing_has_the_object_both_fingertips_and_five_arrows() {
    let p = tmp("ex1_scene.svg");
    ok(&softgrasp(&[
        "plot",
        "--preset",
        "ex1",
        "--kind",
        "scene",
        "--out",
        p.to_str().unwrap(),
    ]));
    let s = parse(&p);
    let count = |fill: &str| s.polygons_by_fill.iter().filter(|f| *f == fill).count();
    // Arrow heads: two radial (red), two shear (blue), the weight (black, with the COM dot).
    assert_eq!(count("#D71E1E"), 2 + 2, "2 heads + 2 deformation regions");
    assert_eq!(count("#1E5ADC"), 2);
    assert_eq!(count("#FAD278"), 2, "two deformed half discs");
    assert_eq!(count("#C8D7EB"), 1, "the object");
    assert!(s.has_text("x [mm]") && s.has_text("y [mm]") && s.has_text("1 N = 5 mm"));
    // The object and the fingertips span ±60 mm: the axes reach past them.
    let n = s.numbers();
    let (lo, hi) = n
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
    assert!(lo <= -60.0 && hi >= 60.0, "{n:?}");
}

#[test]
fn paper_links_nine_figures_from_the_report_and_each_parses() {
    let dir = tmp("paper");
    ok(&softgrasp(&["paper", "--out", dir.to_str().unwrap()]));
    let report = std::fs::read_to_string(dir.join("report.md")).unwrap();
    for ex in ["example-1", "example-2", "example-3"] {
        for kind in ["moments", "forces", "scene"] {
            let file = format!("{ex}_{kind}.svg");
            assert!(
                report.contains(&format!("]({file})")),
                "report links {file}"
            );
            let s = parse(&dir.join(&file));
            if kind != "scene" {
                assert_eq!(s.curves.len(), 4, "{file}");
            }
        }
    }
    assert!(report.contains("Fig. 8(b)") && report.contains("Fig. 11"));
}

#[test]
fn atlas_has_one_cell_per_grid_point_in_each_of_four_maps() {
    let svg = tmp("atlas.svg");
    let csv = tmp("atlas.csv");
    let text = ok(&softgrasp(&[
        "atlas",
        "--preset",
        "ex1",
        "--h-mm",
        "20:40:20",
        "--l-mm=-40:40:40",
        "--duration",
        "0.02",
        "--out",
        svg.to_str().unwrap(),
        "--csv",
        csv.to_str().unwrap(),
    ]));
    assert!(text.contains("6 cells (3 l x 2 h)"), "{text}");
    let s = parse(&svg);
    let cells = s
        .rects_by_fill
        .iter()
        .filter(|f| *f == "#2CA02C" || *f == "#C8C8C8")
        .count();
    assert_eq!(cells, 4 * 6);
    assert!(s.has_text("contact height l [mm]") && s.has_text("half width h [mm]"));
    let rows: Vec<Vec<String>> = std::fs::read_to_string(&csv)
        .unwrap()
        .lines()
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect();
    assert_eq!(rows.len(), 1 + 6);
    let col = |name: &str| rows[0].iter().position(|c| c == name).unwrap();
    let (l, hard, soft) = (col("l_mm"), col("hard_12"), col("moment_stable"));
    for r in &rows[1..] {
        let l: f64 = r[l].parse().unwrap();
        // The hard finger cannot hold below the COM; the soft finger holds everywhere here.
        if l <= 0.0 {
            assert_eq!(r[hard], "false");
        }
        assert_eq!(r[soft], "true");
    }
}

#[test]
fn gripper_demo_plots_theta_of_both_fingertips_and_writes_frames() {
    let dir = tmp("gripper");
    let text = ok(&softgrasp(&[
        "demo",
        "gripper",
        "--out",
        dir.to_str().unwrap(),
        "--dt",
        "5e-4",
        "--t-after",
        "0.1",
    ]));
    assert!(text.contains("soft fingertips:") && text.contains("rigid discs"));
    let s = parse(&dir.join("theta.svg"));
    assert_eq!(
        s.curves.len(),
        4,
        "theta of the soft and of the rigid run, at --dt and at the game step"
    );
    assert!(s.has_text("t [s]") && s.has_text("θ [deg]"));
    for kind in ["soft", "rigid"] {
        for i in 0..5 {
            let f = parse(&dir.join(format!("frame_{kind}_{i}.svg")));
            assert!(f.polygons_by_fill.len() >= 5, "{kind} {i}");
        }
    }
    let csv = std::fs::read_to_string(dir.join("theta.csv")).unwrap();
    assert!(csv.starts_with("t,theta_soft_deg,y_soft_mm,theta_rigid_deg"));
}

#[test]
fn bad_figure_arguments_exit_2_with_one_line_naming_the_field() {
    for (args, field) in [
        (vec!["plot", "--preset", "ex1", "--out", "x.pdf"], "--out"),
        (
            vec!["plot", "--preset", "ex9", "--out", "x.svg"],
            "--preset",
        ),
        (
            vec![
                "plot", "--preset", "ex1", "--kind", "forces", "--no-sim", "--out", "x.svg",
            ],
            "--kind",
        ),
        (
            vec![
                "plot",
                "--preset",
                "ex1",
                "--scale-m-h",
                "-1",
                "--out",
                "x.svg",
            ],
            "--scale-m-h",
        ),
        (vec!["atlas", "--mu", "-1", "--out", "x.svg"], "--mu"),
        (
            vec!["atlas", "--h-mm", "0:10:5", "--out", "x.svg"],
            "--h-mm",
        ),
        (vec!["atlas", "--l-mm=-70:0:10", "--out", "x.svg"], "--l-mm"),
        (
            vec!["atlas", "--scene", "does-not-exist.json", "--out", "x.svg"],
            "--scene",
        ),
        (vec!["demo", "gripper", "--l-mm=-80"], "--l-mm"),
        (vec!["demo", "gripper", "--dt", "0.02"], "--dt"),
        (vec!["demo", "gripper", "--grip", "nan"], "--grip"),
    ] {
        let out = softgrasp(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(field), "{args:?}: {err}");
        assert!(!err.contains("panicked"));
    }
    for sub in ["plot", "atlas", "demo"] {
        let out = softgrasp(&[sub, "--help"]);
        assert!(out.status.success());
        assert!(String::from_utf8_lossy(&out.stdout).contains("Usage"));
    }
}
