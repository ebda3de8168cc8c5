//! `softgrasp demo gripper` at a game's 60 Hz: the soft gripper holds the
//! box, lifts it with the palm, keeps it through the torque impulse, and
//! theta.svg draws the runs of both steps, each labelled with its step.

mod support;

use std::path::Path;
use support::{scratch_dir, softgrasp, success_stdout as ok};

/// theta_game.csv's columns by name: (t \[s\], θ soft \[deg\], y soft \[mm\]).
fn soft_series(path: &Path) -> Vec<(f64, f64, f64)> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| head.iter().position(|h| *h == name).unwrap();
    let (t, th, y) = (col("t"), col("theta_soft_deg"), col("y_soft_mm"));
    lines
        .map(|l| {
            let c: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            (c[t], c[th], c[y])
        })
        .collect()
}

#[test]
fn at_sixty_hertz_the_soft_gripper_lifts_the_box_keeps_it_through_the_kick_and_the_chart_shows_both_steps()
 {
    let dir = scratch_dir("gripper_game_rate");
    let text = ok(&softgrasp(&[
        "demo",
        "gripper",
        "--out",
        dir.to_str().unwrap(),
    ]));
    assert!(
        text.contains("at the game step, dt = 16.7 ms (60 Hz)"),
        "{text}"
    );

    // The defaults: the palm rises 50 mm over t in [0.3, 0.7] s, the
    // impulse comes at t = 1 s and the run ends at 1.6 s. Measured at 60 Hz
    // (f64): the box rises 49.6 mm by the impulse (49.3 mm at 0.25 ms),
    // swings by at most 0.955° after it (0.952° at 0.25 ms) and ends 49.5 mm
    // up, its swing over the last 0.2 s -0.07 ± 0.92° (-0.03 ± 0.92° at
    // 0.25 ms): the soft contact rings undamped at either step.
    let s = soft_series(&dir.join("theta_game.csv"));
    assert_eq!(s.len(), 97, "one sample a step, 96 steps of 1/60 s");
    let y0 = s[0].2;
    let at = |t: f64| {
        s.iter()
            .min_by(|a, b| (a.0 - t).abs().total_cmp(&(b.0 - t).abs()))
            .unwrap()
    };
    assert!(
        (at(0.3).2 - y0).abs() < 1.0,
        "still on the ground while closing"
    );
    let mid = at(0.5).2 - y0;
    assert!(
        (20.0..30.0).contains(&mid),
        "half way up mid-lift: {mid} mm"
    );
    for &(t, th, y) in s.iter().filter(|p| p.0 > 0.75) {
        let rise = y - y0;
        assert!(
            (47.0..51.0).contains(&rise),
            "held up at t = {t} s: {rise} mm"
        );
        assert!(th.abs() < 1.5, "kept upright at t = {t} s: {th} deg");
        if t < 1.0 {
            assert!(th.abs() < 0.01, "no swing before the kick: {th} deg");
        }
    }
    let swing = s.iter().map(|p| p.1.abs()).fold(0.0, f64::max);
    assert!(swing > 0.5, "the kick turns the box: {swing} deg");
    let tail: Vec<&(f64, f64, f64)> = s.iter().filter(|p| p.0 >= 1.4 - 1e-9).collect();
    let mean = tail.iter().map(|p| p.1).sum::<f64>() / tail.len() as f64;
    assert!(
        mean.abs() < 0.3,
        "the swing stays about upright: {mean} deg"
    );
    let (lo, hi) = tail
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), p| (a.min(p.2), b.max(p.2)));
    assert!(
        hi - lo < 1.5,
        "the box stays put in the grip: {} mm",
        hi - lo
    );

    // The chart: four curves, the game step's dashed, each step in the legend.
    let svg = std::fs::read_to_string(dir.join("theta.svg")).unwrap();
    let doc = roxmltree::Document::parse(&svg).expect("well-formed SVG");
    let curves: Vec<roxmltree::Node> = doc
        .descendants()
        .filter(|n| n.has_tag_name("polyline"))
        .filter(|n| {
            n.attribute("points")
                .unwrap_or("")
                .split_whitespace()
                .count()
                > 50
        })
        .collect();
    assert_eq!(curves.len(), 4, "soft and rigid at each step");
    let dashed = curves
        .iter()
        .filter(|n| n.attribute("stroke-dasharray").is_some())
        .count();
    assert_eq!(dashed, 2, "the game step's two runs");
    let texts: Vec<String> = doc
        .descendants()
        .filter(|n| n.has_tag_name("text"))
        .map(|n| {
            let t: String = n
                .descendants()
                .filter(|d| d.is_text())
                .filter_map(|d| d.text())
                .collect();
            t.trim().to_string()
        })
        .collect();
    for label in [
        "θ [deg], soft fingertips, dt = 0.25 ms (4000 Hz)",
        "θ [deg], rigid discs, dt = 0.25 ms (4000 Hz)",
        "θ [deg], soft fingertips, dt = 16.7 ms (60 Hz)",
        "θ [deg], rigid discs, dt = 16.7 ms (60 Hz)",
    ] {
        assert!(texts.iter().any(|t| t == label), "{label} in {texts:?}");
    }
    assert!(texts.iter().any(|t| t == "t [s]") && texts.iter().any(|t| t == "θ [deg]"));
}
