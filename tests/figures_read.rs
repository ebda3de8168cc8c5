//! The moment, force and scene figures read: every contact in its own
//! colour, the legend off the curves, curves at sub-pixel precision, ticks
//! without needless decimals and never cut off at the left, a y range that
//! shows the curves when the valid range ends at a fingertip base (and says
//! where it was cut), arrows that fit the object, the fingertip base where
//! the finger is, and PNG output that decodes.
//!
//! Each test parses the SVG the command writes and checks coordinates,
//! colours or texts.

mod support;

use std::path::PathBuf;
use support::{scratch_dir, softgrasp, success_stdout as ok};

fn tmp(name: &str) -> PathBuf {
    scratch_dir("figures_read").join(name)
}

fn scene(name: &str) -> String {
    format!("{}/examples/scenes/{name}.json", env!("CARGO_MANIFEST_DIR"))
}

/// The example scene `name` with every contact's face written out as
/// `face_deg` and `h`, computed here from the polygon (the outward normal
/// of edge i, from vertex i to i + 1 counter-clockwise, and its distance
/// from the COM at the origin), in place of a face index or an omitted `h`.
/// The figures of a scene must not depend on how its faces are named; this
/// form is also the one every earlier release of the command reads.
fn explicit_faces(name: &str) -> String {
    let text = std::fs::read_to_string(scene(name)).unwrap();
    let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
    let polygon: Vec<(f64, f64)> = v["object"]["polygon"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| (p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
        .collect();
    let n = polygon.len();
    let normal = |i: usize| {
        let (a, b) = (polygon[i], polygon[(i + 1) % n]);
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let len = dx.hypot(dy);
        ((dy / len, -dx / len), a)
    };
    for c in v["contacts"].as_array_mut().unwrap() {
        let c = c.as_object_mut().unwrap();
        let edge = match c.remove("face") {
            Some(i) => i.as_u64().unwrap() as usize,
            None => {
                let want = c["face_deg"].as_f64().unwrap().to_radians();
                (0..n)
                    .min_by(|&i, &j| {
                        let off = |k: usize| {
                            let (m, _) = normal(k);
                            (m.1.atan2(m.0) - want).sin().abs()
                                + (1.0 - (m.1.atan2(m.0) - want).cos())
                        };
                        off(i).total_cmp(&off(j))
                    })
                    .unwrap()
            }
        };
        let ((nx, ny), a) = normal(edge);
        c.insert("face_deg".into(), ny.atan2(nx).to_degrees().into());
        c.insert("h".into(), (a.0 * nx + a.1 * ny).into());
    }
    let p = tmp(&format!("{name}_explicit.json"));
    std::fs::write(&p, serde_json::to_string_pretty(&v).unwrap()).unwrap();
    p.to_str().unwrap().to_owned()
}

/// Writes a figure with `args` to `file` and returns its SVG text.
fn plot(file: &str, args: &[&str]) -> (PathBuf, String) {
    let p = tmp(file);
    let mut all = vec!["plot"];
    all.extend_from_slice(args);
    all.extend_from_slice(&["--out", p.to_str().unwrap()]);
    ok(&softgrasp(&all));
    let text = String::from_utf8_lossy(&std::fs::read(&p).unwrap()).into_owned();
    (p, text)
}

type Points = Vec<(f64, f64)>;

fn points(attr: &str) -> Points {
    attr.split_whitespace()
        .map(|p| {
            let (x, y) = p.split_once(',').unwrap();
            (x.parse().unwrap(), y.parse().unwrap())
        })
        .collect()
}

/// (stroke, dashed, points) of every polyline with more than 50 points.
fn curves(svg: &str) -> Vec<(String, bool, Points)> {
    let doc = roxmltree::Document::parse(svg).unwrap();
    doc.descendants()
        .filter(|n| n.has_tag_name("polyline"))
        .map(|n| {
            (
                n.attribute("stroke").unwrap_or("").to_string(),
                n.attribute("stroke-dasharray").is_some(),
                points(n.attribute("points").unwrap_or("")),
            )
        })
        .filter(|c| c.2.len() > 50)
        .collect()
}

/// (x, y, text) of every text element.
fn texts(svg: &str) -> Vec<(f64, f64, String, Option<String>)> {
    let doc = roxmltree::Document::parse(svg).unwrap();
    doc.descendants()
        .filter(|n| n.has_tag_name("text"))
        .map(|n| {
            (
                n.attribute("x").unwrap().parse().unwrap(),
                n.attribute("y").unwrap().parse().unwrap(),
                n.text().unwrap_or("").trim().to_string(),
                n.attribute("text-anchor").map(str::to_string),
            )
        })
        .collect()
}

/// The numeric labels right-aligned at the y axis: (x of their right end, text).
fn y_ticks(svg: &str) -> Vec<(f64, String)> {
    texts(svg)
        .into_iter()
        .filter(|t| t.3.as_deref() == Some("end") && t.2.parse::<f64>().is_ok())
        .map(|t| (t.0, t.2))
        .collect()
}

fn numbers(svg: &str) -> Vec<String> {
    texts(svg)
        .into_iter()
        .map(|t| t.2)
        .filter(|t| t.parse::<f64>().is_ok())
        .collect()
}

#[test]
fn three_contacts_each_draw_their_forces_in_their_own_colour() {
    let (_, svg) = plot(
        "triangle_forces.svg",
        &[
            "--scene",
            &explicit_faces("triangle_three_fingers"),
            "--kind",
            "forces",
        ],
    );
    let c = curves(&svg);
    let mut radial: Vec<&str> = c.iter().filter(|c| !c.1).map(|c| c.0.as_str()).collect();
    let mut shear: Vec<&str> = c.iter().filter(|c| c.1).map(|c| c.0.as_str()).collect();
    assert_eq!(radial.len(), 3, "F_r1..3 solid");
    assert_eq!(shear.len(), 3, "F_phi1..3 dashed");
    radial.sort_unstable();
    radial.dedup();
    shear.sort_unstable();
    shear.dedup();
    assert_eq!(radial.len(), 3, "three colours for three contacts");
    assert_eq!(shear.len(), 3, "three colours for three contacts");
}

/// The legend box: the rectangle with a black border (white and
/// translucent, or drawn as a border over a separate white fill).
fn legend_box(svg: &str) -> (f64, f64, f64, f64) {
    let doc = roxmltree::Document::parse(svg).unwrap();
    let r = doc
        .descendants()
        .find(|n| {
            n.has_tag_name("rect")
                && matches!(n.attribute("fill"), Some("#FFFFFF" | "none"))
                && n.attribute("stroke") == Some("#000000")
        })
        .expect("a legend");
    let a = |k: &str| -> f64 { r.attribute(k).unwrap().parse().unwrap() };
    (a("x"), a("y"), a("x") + a("width"), a("y") + a("height"))
}

#[test]
fn the_legend_covers_no_curve_in_example_2s_forces() {
    let (_, svg) = plot("ex2_forces.svg", &["--preset", "ex2", "--kind", "forces"]);
    let (x0, y0, x1, y1) = legend_box(&svg);
    for (colour, _, pts) in curves(&svg) {
        for w in pts.windows(2) {
            // Ten points along each segment: a segment may cross the box
            // between two vertices.
            for k in 0..=10 {
                let t = f64::from(k) / 10.0;
                let (x, y) = (
                    w[0].0 + (w[1].0 - w[0].0) * t,
                    w[0].1 + (w[1].1 - w[0].1) * t,
                );
                assert!(
                    !(x > x0 && x < x1 && y > y0 && y < y1),
                    "{colour} curve at ({x}, {y}) inside the legend {:?}",
                    (x0, y0, x1, y1)
                );
            }
        }
    }
}

#[test]
fn curves_are_drawn_at_sub_pixel_precision() {
    let (_, svg) = plot("ex1_moments_subpx.svg", &["--preset", "ex1", "--no-sim"]);
    let c = curves(&svg);
    assert_eq!(c.len(), 4);
    for (colour, _, pts) in &c {
        let fractional = pts
            .iter()
            .filter(|p| (p.1 - p.1.round()).abs() > 0.01)
            .count();
        // A smooth curve's pixel y values land on whole pixels only by chance.
        assert!(
            fractional > pts.len() / 2,
            "{colour}: {fractional} of {} off whole pixels",
            pts.len()
        );
    }
}

#[test]
fn tick_labels_carry_no_needless_decimals() {
    let (_, moments) = plot("ex1_moments_ticks.svg", &["--preset", "ex1", "--no-sim"]);
    let (_, drawing) = plot(
        "ex1_scene_ticks.svg",
        &["--preset", "ex1", "--kind", "scene"],
    );
    for svg in [&moments, &drawing] {
        let n = numbers(svg);
        assert!(n.len() > 8, "{n:?}");
        for t in &n {
            assert!(
                !(t.contains('.') && t.ends_with('0')),
                "needless trailing zero in {t:?}"
            );
        }
    }
    assert!(
        numbers(&drawing).iter().any(|t| t == "40"),
        "ticks at 40 mm"
    );
}

/// Average glyph width of DejaVu Sans, the font of the PNG output, over
/// digits and the minus sign \[em\]: 0.636 (digits are 0.636 em wide).
const DIGIT_EM: f64 = 0.636;

#[test]
fn y_tick_labels_fit_left_of_the_axis_and_the_y_range_shows_the_curves() {
    let (_, svg) = plot(
        "hexagon_moments.svg",
        &["--scene", &explicit_faces("hexagon_uneven"), "--no-sim"],
    );
    let ticks = y_ticks(&svg);
    assert!(ticks.len() >= 5, "{ticks:?}");
    let doc = roxmltree::Document::parse(&svg).unwrap();
    for (x_end, text) in &ticks {
        let size: f64 = doc
            .descendants()
            .find(|n| n.has_tag_name("text") && n.text().map(str::trim) == Some(text.as_str()))
            .and_then(|n| n.attribute("font-size"))
            .unwrap()
            .parse()
            .unwrap();
        let width = DIGIT_EM * size * text.chars().count() as f64;
        assert!(
            x_end - width > 0.0,
            "{text:?} ends at x = {x_end} and is {width} px wide"
        );
    }
    // The valid range ends at a fingertip base on both sides, where F_phi
    // grows without bound; the axis shows the bulk of the curves (|M| of a
    // few thousand N*mm at theta = +-9 deg), not the 1e8 N*mm near the ends.
    let top = ticks
        .iter()
        .map(|t| t.1.parse::<f64>().unwrap().abs())
        .fold(0.0, f64::max);
    assert!(top < 1e5, "y ticks reach {top}");
    let t = texts(&svg);
    assert!(
        t.iter()
            .any(|t| t.2.starts_with("y cut to") && t.2.contains("fingertip base")),
        "the figure says where it was cut"
    );
    // Each curve still shows over most of the width.
    for (_, _, pts) in curves(&svg) {
        let xs = pts.iter().map(|p| p.0);
        let span = xs.clone().fold(f64::MIN, f64::max) - xs.fold(f64::MAX, f64::min);
        assert!(span > 300.0, "{span}");
    }
    // The scene as the user wrote it (faces by index) draws the same curves.
    let (_, by_index) = plot(
        "hexagon_moments_by_index.svg",
        &["--scene", &scene("hexagon_uneven"), "--no-sim"],
    );
    assert_eq!(curves(&by_index), curves(&svg));
}

#[test]
fn theta_deg_and_y_max_set_the_axes() {
    let (_, svg) = plot(
        "hexagon_forces_window.svg",
        &[
            "--scene",
            &scene("hexagon_uneven"),
            "--kind",
            "forces",
            "--theta-deg=-5:5",
            "--y-max",
            "5",
        ],
    );
    let values: Vec<f64> = numbers(&svg).iter().map(|t| t.parse().unwrap()).collect();
    assert!(values.iter().all(|v| v.abs() <= 5.0), "{values:?}");
    assert!(
        values.contains(&-5.0) && values.contains(&5.0),
        "{values:?}"
    );
    let t = texts(&svg);
    assert!(t.iter().any(|t| t.2.contains("--y-max")), "cut named");
}

fn polygons(svg: &str, fill: &str) -> Vec<Points> {
    let doc = roxmltree::Document::parse(svg).unwrap();
    doc.descendants()
        .filter(|n| n.has_tag_name("polygon") && n.attribute("fill") == Some(fill))
        .map(|n| points(n.attribute("points").unwrap()))
        .collect()
}

#[test]
fn force_arrows_end_inside_the_slender_object_of_example_3() {
    let (_, svg) = plot("ex3_scene.svg", &["--preset", "ex3", "--kind", "scene"]);
    let object = &polygons(&svg, "#C8D7EB")[0];
    let (x0, x1) = object
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), p| (a.min(p.0), b.max(p.0)));
    // Arrow heads are the red triangles; the radial arrows point into the
    // object from its two faces.
    let heads: Vec<Points> = polygons(&svg, "#D71E1E")
        .into_iter()
        .filter(|p| p.len() == 3)
        .collect();
    assert_eq!(heads.len(), 2);
    let mid = 0.5 * (x0 + x1);
    for h in &heads {
        let tip_x = h.iter().map(|p| p.0).sum::<f64>() / 3.0;
        assert!(
            tip_x > x0 && tip_x < x1,
            "head at {tip_x} outside ({x0}, {x1})"
        );
        // A horizontal head's apex is the vertex whose x the other two
        // share; it points along +x for the arrow pressing on the left
        // face, whose head must then stay on the left half (and the other
        // way round), or the two arrows cross.
        let apex = h
            .iter()
            .max_by(|a, b| (a.0 - tip_x).abs().total_cmp(&(b.0 - tip_x).abs()))
            .unwrap();
        let from_left = apex.0 > tip_x;
        assert_eq!(
            tip_x < mid,
            from_left,
            "the head at x = {tip_x} px points {} but lies on the other half (mid {mid})",
            if from_left { "+x" } else { "-x" }
        );
    }
}

#[test]
fn the_fingertip_base_lies_parallel_to_the_face_when_phi0_is_90_deg() {
    // Example 1: faces at x = +-50 mm, phi(0) = 90 deg, delta_phi(0) = +-10 deg.
    // The base (the half disc's diameter, its two farthest points) is
    // parallel to the face; a base turned by delta_phi would lean by
    // 2 r sin(10 deg) = 3.5 mm, about 15 px at this scale.
    let (_, svg) = plot(
        "ex1_scene_base.svg",
        &["--preset", "ex1", "--kind", "scene"],
    );
    let tips = polygons(&svg, "#FAD278");
    assert_eq!(tips.len(), 2);
    for t in &tips {
        let mut best = (0.0, (0.0, 0.0), (0.0, 0.0));
        for a in t {
            for b in t {
                let d = (a.0 - b.0).hypot(a.1 - b.1);
                if d > best.0 {
                    best = (d, *a, *b);
                }
            }
        }
        let (_, a, b) = best;
        // Vertices of a 64-gon: the diameter's ends are vertices, to 0.01 px.
        assert!((a.0 - b.0).abs() < 0.05, "base from {a:?} to {b:?}");
    }
}

#[test]
fn png_output_decodes_to_twice_the_svg_size_with_the_picture_on_it() {
    for (kind, h) in [("moments", 520), ("scene", 640)] {
        let (p, _) = plot(
            &format!("ex1_{kind}.png"),
            &["--preset", "ex1", "--kind", kind, "--no-sim"]
                [..if kind == "moments" { 5 } else { 4 }],
        );
        let bytes = std::fs::read(&p).unwrap();
        let img = resvg::tiny_skia::Pixmap::decode_png(&bytes).expect("a PNG");
        assert_eq!((img.width(), img.height()), (1600, 2 * h));
        let px = img.pixels();
        let coloured = px
            .iter()
            .filter(|c| !(c.red() > 250 && c.green() > 250 && c.blue() > 250))
            .count();
        // Curves, grid, fills and text: well over 1 % of the pixels.
        assert!(coloured > px.len() / 100, "{coloured} of {}", px.len());
        // Text was drawn: dark pixels exist (black glyphs and axes).
        assert!(
            px.iter()
                .any(|c| c.red() < 60 && c.green() < 60 && c.blue() < 60)
        );
    }
}

#[test]
fn release_figure_draws_theta_and_the_torque_against_time() {
    let (_, svg) = plot(
        "ex1_release.svg",
        &[
            "--preset",
            "ex1",
            "--kind",
            "release",
            "--omega0",
            "2",
            "--duration",
            "0.05",
        ],
    );
    let c = curves(&svg);
    assert_eq!(c.len(), 3, "theta; plugin torque and M(theta(t))");
    let t = texts(&svg);
    for label in ["t [s]", "θ [deg]", "torque [N·mm]", "M(θ(t)) (25)"] {
        assert!(t.iter().any(|x| x.2 == label), "missing {label}");
    }
}

#[test]
fn range_options_are_checked() {
    for (args, field) in [
        (vec!["--theta-deg", "5:1"], "--theta-deg"),
        (vec!["--theta-deg", "50:60"], "--theta-deg"),
        (vec!["--y-max", "0"], "--y-max"),
        (vec!["--kind", "scene", "--y-max", "3"], "--kind"),
    ] {
        let p = tmp("bad.svg");
        let mut all = vec!["plot", "--preset", "ex1"];
        all.extend(args.iter().copied());
        all.extend(["--out", p.to_str().unwrap()]);
        let out = softgrasp(&all);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains(field), "{args:?}: {err}");
    }
}

#[test]
fn atlas_refuses_a_scene_it_cannot_map_with_one_line_naming_what() {
    for (name, field) in [
        ("hexagon_uneven", "object.polygon"),
        ("triangle_three_fingers", "contacts"),
        ("trapezoid_two_fingertips", "object.polygon"),
    ] {
        let p = tmp(&format!("atlas_{name}.svg"));
        // A map left by an earlier run must not pass for one drawn now.
        let _ = std::fs::remove_file(&p);
        let out = softgrasp(&[
            "atlas",
            "--scene",
            &explicit_faces(name),
            "--out",
            p.to_str().unwrap(),
        ]);
        assert_eq!(out.status.code(), Some(2), "{name}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(
            err.contains(field) && err.contains("cannot be mapped"),
            "{name}: {err}"
        );
        assert!(!p.exists(), "{name}: no map drawn");
    }
}

#[test]
fn atlas_png_and_a_progress_line_for_a_long_grid() {
    let p = tmp("atlas.png");
    let out = softgrasp(&[
        "atlas",
        "--preset",
        "ex1",
        "--h-mm",
        "20:40:10",
        "--l-mm=-40:40:10",
        "--duration",
        "0.005",
        "--out",
        p.to_str().unwrap(),
    ]);
    let text = ok(&out);
    assert!(text.contains("27 cells"), "{text}");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("atlas: 27/27 cells"), "{err}");
    let img = resvg::tiny_skia::Pixmap::decode_png(&std::fs::read(&p).unwrap()).unwrap();
    assert_eq!((img.width(), img.height()), (1600, 1800));
}

#[test]
fn atlas_reads_a_scene_file_with_comments_as_every_command_does() {
    // The scene `template` prints, with its `//` comments: a rectangle held
    // symmetrically, which the atlas maps.
    let text = ok(&softgrasp(&["template"]));
    assert!(text.contains("//"), "the template carries comments");
    let scene = support::scratch_file("figures_read", "template.json", text.as_bytes());
    let p = tmp("atlas_template.svg");
    let _ = std::fs::remove_file(&p);
    let out = softgrasp(&[
        "atlas",
        "--scene",
        scene.to_str().unwrap(),
        "--no-sim",
        "--out",
        p.to_str().unwrap(),
    ]);
    ok(&out);
    assert!(p.exists());
}

#[test]
fn an_atlas_without_its_dynamic_check_says_it_was_not_run() {
    let p = tmp("atlas_no_sim.svg");
    let text = ok(&softgrasp(&[
        "atlas",
        "--preset",
        "ex1",
        "--no-sim",
        "--out",
        p.to_str().unwrap(),
    ]));
    assert!(
        text.contains("soft, Rapier plugin, kicked: not run (--no-sim)"),
        "{text}"
    );
    let svg = std::fs::read_to_string(&p).unwrap();
    let t: Vec<String> = texts(&svg).into_iter().map(|t| t.2).collect();
    assert!(
        t.iter().any(|s| s == "dynamic check: not run (--no-sim)"),
        "{t:?}"
    );
    assert!(
        t.iter()
            .any(|s| s == "soft, Rapier plugin, kicked: not run"),
        "{t:?}"
    );
    assert!(!t.iter().any(|s| s.contains("kick ω₀")), "{t:?}");
    // Its axes, as every figure's, carry no needless decimals.
    assert!(
        t.iter().any(|s| s == "50") && !t.iter().any(|s| s == "50.0"),
        "{t:?}"
    );
}

#[test]
fn a_small_release_fills_its_theta_axis_and_a_wild_one_warns_and_cuts_the_model() {
    // Example 1 released at 0.05 rad/s swings by about 0.012 deg, 200 times
    // less than its valid range of +-2.35 deg: the axis shows the swing and
    // says where the range is.
    let (_, svg) = plot(
        "ex1_release_small.svg",
        &[
            "--preset",
            "ex1",
            "--kind",
            "release",
            "--omega0",
            "0.05",
            "--duration",
            "0.05",
        ],
    );
    let t = texts(&svg);
    assert!(
        t.iter().any(|x| x
            .2
            .contains("valid range (-2.348 .. 2.348 deg) lies beyond this axis")),
        "{t:?}"
    );
    // The upper chart's ticks step by thousandths of a degree (the lower
    // one's torque of +-7 N*mm by whole N*mm).
    let theta_ticks: Vec<f64> = t
        .iter()
        .filter_map(|x| x.2.parse::<f64>().ok())
        .filter(|v| v.abs() < 0.1 && *v != 0.0)
        .collect();
    assert!(!theta_ticks.is_empty(), "ticks of hundredths of a degree");
    // At 20 rad/s it swings to 4.6 deg: the command says so as `simulate`
    // does, and the ends are drawn.
    let p = tmp("ex1_release_wild.svg");
    let out = softgrasp(&[
        "plot",
        "--preset",
        "ex1",
        "--kind",
        "release",
        "--omega0",
        "20",
        "--duration",
        "0.1",
        "--out",
        p.to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    assert!(err.contains("warning: the release reached theta"), "{err}");
    assert!(err.contains("warning: energy drift"), "{err}");
    let svg = std::fs::read_to_string(&p).unwrap();
    assert!(
        texts(&svg).iter().any(|x| x.2 == "ends of the valid range"),
        "the ends are drawn when the swing reaches them"
    );
}
