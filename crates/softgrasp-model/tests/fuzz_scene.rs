//! Fuzzes `Scene::from_json` and every model entry point behind it: random
//! bytes, random JSON values, and valid scenes (rectangles and random convex
//! polygons, with parameters over many orders of magnitude) under structured
//! mutations. Nothing may panic, an error is one line that starts with the
//! field it names, and a parsed scene gives finite numbers everywhere (see
//! `fuzz_support`).
//!
//! The case count per test is `SOFTGRASP_FUZZ_CASES` (default 64, a few
//! seconds in a debug build). A long run:
//!
//! ```text
//! SOFTGRASP_FUZZ_CASES=200000 cargo test --release -p softgrasp-model --test fuzz_scene
//! ```

mod fuzz_support;

use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};
use serde_json::{Map, Value, json};
use std::sync::atomic::{AtomicUsize, Ordering};

/// Cases per test: `SOFTGRASP_FUZZ_CASES`, or a small default for CI.
fn cases() -> u32 {
    std::env::var("SOFTGRASP_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(64)
}

/// Runs the checks of `fuzz_support` on `cases()` inputs drawn from
/// `strategy`; a failure is shrunk and reported with the input text. Prints
/// how many inputs were tried and how many parsed (`--nocapture`).
fn fuzz<S: Strategy<Value = String>>(name: &str, strategy: S) {
    let tried = AtomicUsize::new(0);
    let parsed = AtomicUsize::new(0);
    let mut runner = TestRunner::new(Config {
        cases: cases(),
        failure_persistence: None,
        ..Config::default()
    });
    let result = runner.run(&strategy, |text| {
        tried.fetch_add(1, Ordering::Relaxed);
        let outcome = std::panic::catch_unwind(|| fuzz_support::check_scene_text(&text));
        match outcome {
            Ok(Ok(scene)) => {
                if scene.is_some() {
                    parsed.fetch_add(1, Ordering::Relaxed);
                }
                Ok(())
            }
            Ok(Err(broken)) => Err(TestCaseError::fail(format!("{broken}\ninput: {text}"))),
            Err(_) => Err(TestCaseError::fail(format!("panicked\ninput: {text}"))),
        }
    });
    eprintln!(
        "{name}: {} inputs, {} parsed into scenes",
        tried.load(Ordering::Relaxed),
        parsed.load(Ordering::Relaxed)
    );
    if let Err(e) = result {
        panic!("{e}");
    }
}

/// Names of the schema's fields, for keys that are almost right.
const NAMES: &[&str] = &[
    "name",
    "finger",
    "object",
    "contacts",
    "radius",
    "k_r",
    "k_phi",
    "mass",
    "height",
    "width",
    "polygon",
    "inertia",
    "l",
    "h",
    "phi0_deg",
    "delta_r0",
    "delta_phi0_deg",
    "face_deg",
    "mu",
];

/// Numbers that sit on or near an edge of what is allowed, or of f64.
const EDGES: &[f64] = &[
    0.0,
    -0.0,
    1.0,
    -1.0,
    5e-324,
    -5e-324,
    1e-300,
    1e-12,
    1e-9,
    1e12,
    1e20,
    1e150,
    1e300,
    -1e300,
    f64::MAX,
    f64::MIN,
    90.0,
    180.0,
    -180.0,
    179.999_999_999_999_97,
    -179.999_999_999_999_97,
    360.0,
    1e-15,
    9.999_999_999_999_998,
    10.0,
];

/// A number over many orders of magnitude, or an edge value.
fn wild_number() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => any::<f64>().prop_filter("finite", |x| x.is_finite()),
        3 => prop::sample::select(EDGES),
        3 => (-15i32..15, -1.0..1.0f64).prop_map(|(e, m)| m * 10f64.powi(e)),
        3 => -200.0..200.0f64,
    ]
}

/// 10^u for u uniform in `lo..hi`: a positive magnitude.
fn magnitude(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo..hi).prop_map(|u| 10f64.powf(u))
}

/// A fraction in [0, 1), with its ends likely.
fn fraction() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => 0.0..1.0f64,
        1 => Just(0.0),
        1 => Just(1.0 - 1e-15),
        1 => Just(1e-15),
    ]
}

/// An angle in (lo, hi) degrees with the open ends likely.
fn open_angle(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    let w = hi - lo;
    prop_oneof![
        4 => (lo..hi).prop_filter("open", move |x| *x > lo),
        1 => Just(lo + 1e-9 * w),
        1 => Just(hi - 1e-9 * w),
    ]
}

fn finger_value() -> impl Strategy<Value = Value> {
    (
        magnitude(-6.0, 6.0),
        magnitude(-9.0, 9.0),
        magnitude(-9.0, 9.0),
    )
        .prop_map(|(radius, k_r, k_phi)| json!({"radius": radius, "k_r": k_r, "k_phi": k_phi}))
}

/// One contact's state at θ = 0 (fractions of the fingertip's radius).
#[derive(Clone, Debug)]
struct Preload {
    phi0_deg: f64,
    delta_r0_frac: f64,
    delta_phi0_deg: f64,
    mu: Option<f64>,
}

fn preload() -> impl Strategy<Value = Preload> {
    (
        open_angle(0.0, 180.0),
        fraction(),
        open_angle(-180.0, 180.0),
        proptest::option::of(prop_oneof![Just(0.0), magnitude(-6.0, 3.0)]),
    )
        .prop_map(|(phi0_deg, delta_r0_frac, delta_phi0_deg, mu)| Preload {
            phi0_deg,
            delta_r0_frac,
            delta_phi0_deg,
            mu,
        })
}

fn contact_value(l: f64, h: f64, face_deg: Option<f64>, radius: f64, p: &Preload) -> Value {
    let mut c = json!({
        "l": l,
        "h": h,
        "phi0_deg": p.phi0_deg,
        "delta_r0": p.delta_r0_frac * radius,
        "delta_phi0_deg": p.delta_phi0_deg,
    });
    if let Some(f) = face_deg {
        c["face_deg"] = json!(f);
    }
    if let Some(mu) = p.mu {
        c["mu"] = json!(mu);
    }
    c
}

/// A valid rectangle scene: two side contacts, maybe a top one, with every
/// length and stiffness drawn over many orders of magnitude.
fn rectangle_scene() -> impl Strategy<Value = Value> {
    (
        finger_value(),
        magnitude(-6.0, 6.0),
        magnitude(-6.0, 6.0),
        magnitude(-6.0, 6.0),
        magnitude(-9.0, 9.0),
        (-1.0..1.0f64, -1.0..1.0f64),
        (preload(), preload()),
        proptest::option::of((preload(), -1.0..1.0f64)),
        proptest::bool::ANY,
    )
        .prop_map(
            |(finger, h1, h2, half_height, mass, (u1, u2), (p1, p2), top, width)| {
                let radius = finger["radius"].as_f64().unwrap_or(1.0);
                let mut contacts = vec![
                    // Right face: t = +y; left face: t = −y.
                    contact_value(0.999 * u1 * half_height, h1, None, radius, &p1),
                    contact_value(0.999 * u2 * half_height, h2, None, radius, &p2),
                ];
                if let Some((p, u)) = top {
                    // Top face (normal +y): t = −x, spanning (−h1, h2).
                    let l = if u >= 0.0 { u * h2 } else { u * h1 } * 0.999;
                    contacts.push(contact_value(l, half_height, Some(90.0), radius, &p));
                }
                let mut object = json!({"mass": mass, "height": 2.0 * half_height});
                if width {
                    object["width"] = json!(h1 + h2);
                }
                json!({"name": "fuzz", "finger": finger, "object": object, "contacts": contacts})
            },
        )
}

/// A valid scene on a random convex polygon around the COM: vertices on a
/// circle at sorted random angles, contacts on random edges.
fn polygon_scene() -> impl Strategy<Value = Value> {
    (
        finger_value(),
        magnitude(-4.0, 4.0),
        proptest::collection::vec(0.0..1.0f64, 3..12),
        proptest::collection::vec(
            (any::<prop::sample::Index>(), 0.05..0.95f64, preload()),
            1..4,
        ),
        proptest::option::of(magnitude(-6.0, 6.0)),
    )
        .prop_map(|(finger, size, mut angles, picks, inertia)| {
            let radius = finger["radius"].as_f64().unwrap_or(1.0);
            angles.sort_by(f64::total_cmp);
            // Spread the angles so that every gap is below π and the COM is inside.
            let n = angles.len();
            let verts: Vec<(f64, f64)> = angles
                .iter()
                .enumerate()
                .map(|(k, u)| {
                    let a = std::f64::consts::TAU * (k as f64 + 0.8 * u) / n as f64;
                    (size * a.cos(), size * a.sin())
                })
                .collect();
            let contacts: Vec<Value> = picks
                .iter()
                .map(|(idx, s, p)| {
                    let e = idx.index(n);
                    let (a, b) = (verts[e], verts[(e + 1) % n]);
                    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
                    let len = dx.hypot(dy);
                    let (tx, ty) = (dx / len, dy / len);
                    let (nx, ny) = (ty, -tx);
                    let h = a.0 * nx + a.1 * ny;
                    let (sa, sb) = (a.0 * tx + a.1 * ty, b.0 * tx + b.1 * ty);
                    let l = sa + s * (sb - sa);
                    contact_value(l, h, Some(ny.atan2(nx).to_degrees()), radius, p)
                })
                .collect();
            let poly: Vec<Value> = verts.iter().map(|(x, y)| json!([x, y])).collect();
            let mut object = json!({"mass": 0.3, "polygon": poly});
            if let Some(i) = inertia {
                object["inertia"] = json!(i);
            }
            json!({"finger": finger, "object": object, "contacts": contacts})
        })
}

/// A random JSON value, keys mostly from the schema.
fn any_value() -> impl Strategy<Value = Value> {
    let leaf = prop_oneof![
        Just(Value::Null),
        any::<bool>().prop_map(Value::Bool),
        wild_number().prop_map(|x| json!(x)),
        any::<i64>().prop_map(|x| json!(x)),
        any::<u64>().prop_map(|x| json!(x)),
        "[a-z_\\n\"\\\\\u{0}-\u{7f}]{0,12}".prop_map(Value::String),
    ];
    leaf.prop_recursive(4, 48, 6, |inner| {
        prop_oneof![
            proptest::collection::vec(inner.clone(), 0..6).prop_map(Value::Array),
            proptest::collection::vec((key(), inner), 0..6)
                .prop_map(|kv| Value::Object(kv.into_iter().collect::<Map<_, _>>())),
        ]
    })
}

fn key() -> impl Strategy<Value = String> {
    prop_oneof![
        4 => prop::sample::select(NAMES).prop_map(str::to_string),
        1 => "[a-z_A-Z0-9\\n\\t\" ]{0,8}",
    ]
}

/// One structured mutation of a JSON value.
#[derive(Clone, Debug)]
enum Mutation {
    Drop,
    Rename(String),
    Replace(Value),
    Number(f64),
    Empty,
    Repeat(usize),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        2 => Just(Mutation::Drop),
        1 => key().prop_map(Mutation::Rename),
        2 => any_value().prop_map(Mutation::Replace),
        4 => wild_number().prop_map(Mutation::Number),
        1 => Just(Mutation::Empty),
        1 => (2usize..300).prop_map(Mutation::Repeat),
    ]
}

/// Every path into `v`, as a list of keys and indices.
fn paths(v: &Value, here: &mut Vec<Step>, out: &mut Vec<Vec<Step>>) {
    out.push(here.clone());
    match v {
        Value::Object(m) => {
            for (k, c) in m {
                here.push(Step::Key(k.clone()));
                paths(c, here, out);
                here.pop();
            }
        }
        Value::Array(a) => {
            for (i, c) in a.iter().enumerate() {
                here.push(Step::Index(i));
                paths(c, here, out);
                here.pop();
            }
        }
        _ => {}
    }
}

#[derive(Clone, Debug)]
enum Step {
    Key(String),
    Index(usize),
}

fn apply(root: &mut Value, path: &[Step], m: &Mutation) {
    let Some((last, parent_path)) = path.split_last() else {
        if let Mutation::Replace(v) = m {
            *root = v.clone();
        }
        return;
    };
    let mut parent = &mut *root;
    for s in parent_path {
        parent = match (s, parent) {
            (Step::Key(k), Value::Object(o)) => match o.get_mut(k) {
                Some(c) => c,
                None => return,
            },
            (Step::Index(i), Value::Array(a)) => match a.get_mut(*i) {
                Some(c) => c,
                None => return,
            },
            _ => return,
        };
    }
    match (last, parent) {
        (Step::Key(k), Value::Object(o)) => match m {
            Mutation::Drop => {
                o.remove(k);
            }
            Mutation::Rename(new) => {
                if let Some(v) = o.remove(k) {
                    o.insert(new.clone(), v);
                }
            }
            Mutation::Replace(v) => {
                o.insert(k.clone(), v.clone());
            }
            Mutation::Number(x) => {
                o.insert(k.clone(), json!(x));
            }
            Mutation::Empty => {
                let empty = match o.get(k) {
                    Some(Value::Object(_)) => json!({}),
                    Some(Value::String(_)) => json!(""),
                    _ => json!([]),
                };
                o.insert(k.clone(), empty);
            }
            Mutation::Repeat(n) => {
                if let Some(Value::Array(a)) = o.get_mut(k) {
                    if let Some(first) = a.first().cloned() {
                        a.extend(std::iter::repeat_n(first, *n));
                    }
                }
            }
        },
        (Step::Index(i), Value::Array(a)) if *i < a.len() => match m {
            Mutation::Drop => {
                a.remove(*i);
            }
            Mutation::Rename(_) | Mutation::Empty => a.truncate(*i),
            Mutation::Replace(v) => a[*i] = v.clone(),
            Mutation::Number(x) => a[*i] = json!(x),
            Mutation::Repeat(n) => {
                let v = a[*i].clone();
                a.extend(std::iter::repeat_n(v, *n));
            }
        },
        _ => {}
    }
}

/// Mutations of the text itself: duplicated keys, numbers JSON cannot hold,
/// cut-off documents, stray bytes.
#[derive(Clone, Debug)]
enum TextMutation {
    None,
    DuplicateKey(prop::sample::Index),
    Overflow(prop::sample::Index, &'static str),
    Truncate(prop::sample::Index),
    Insert(prop::sample::Index, String),
}

fn text_mutation() -> impl Strategy<Value = TextMutation> {
    prop_oneof![
        6 => Just(TextMutation::None),
        1 => any::<prop::sample::Index>().prop_map(TextMutation::DuplicateKey),
        2 => (
            any::<prop::sample::Index>(),
            prop::sample::select(&["1e999", "-1e999", "NaN", "Infinity", "1e-999", "0x10", "01", "1.", "-"][..])
        )
            .prop_map(|(i, s)| TextMutation::Overflow(i, s)),
        1 => any::<prop::sample::Index>().prop_map(TextMutation::Truncate),
        1 => (any::<prop::sample::Index>(), "[{}\\[\\],:\"0-9a-z\\\\ \\n\u{80}-\u{10ffff}]{1,4}")
            .prop_map(|(i, s)| TextMutation::Insert(i, s)),
    ]
}

fn apply_text(text: String, m: &TextMutation) -> String {
    let boundaries =
        |t: &str| -> Vec<usize> { (0..=t.len()).filter(|&i| t.is_char_boundary(i)).collect() };
    match m {
        TextMutation::None => text,
        TextMutation::DuplicateKey(i) => {
            let keys: Vec<usize> = text.match_indices("\":").map(|(p, _)| p).collect();
            if keys.is_empty() {
                return text;
            }
            let end = keys[i.index(keys.len())];
            let start = text[..end].rfind('"').unwrap_or(end);
            let name = &text[start..=end];
            let mut out = text.clone();
            out.insert_str(start, &format!("{name}: 1, "));
            out
        }
        TextMutation::Overflow(i, s) => {
            // Replace one number literal.
            let nums: Vec<(usize, usize)> = {
                let b = text.as_bytes();
                let mut v = Vec::new();
                let mut k = 0;
                while k < b.len() {
                    if b[k].is_ascii_digit()
                        || (b[k] == b'-' && k + 1 < b.len() && b[k + 1].is_ascii_digit())
                    {
                        let s0 = k;
                        while k < b.len() && (b[k].is_ascii_digit() || b"-+.eE".contains(&b[k])) {
                            k += 1;
                        }
                        v.push((s0, k));
                    } else {
                        k += 1;
                    }
                }
                v
            };
            if nums.is_empty() {
                return text;
            }
            let (a, b) = nums[i.index(nums.len())];
            format!("{}{s}{}", &text[..a], &text[b..])
        }
        TextMutation::Truncate(i) => {
            let b = boundaries(&text);
            text[..b[i.index(b.len())]].to_string()
        }
        TextMutation::Insert(i, s) => {
            let b = boundaries(&text);
            let at = b[i.index(b.len())];
            format!("{}{s}{}", &text[..at], &text[at..])
        }
    }
}

/// A valid scene under up to three structured mutations and one text mutation.
fn mutated_scene(base: impl Strategy<Value = Value>) -> impl Strategy<Value = String> {
    (
        base,
        proptest::collection::vec((any::<prop::sample::Index>(), mutation()), 0..4),
        text_mutation(),
        proptest::bool::weighted(0.5),
    )
        .prop_map(|(mut v, muts, tm, pretty)| {
            for (idx, m) in &muts {
                let mut all = Vec::new();
                paths(&v, &mut Vec::new(), &mut all);
                let p = all[idx.index(all.len())].clone();
                apply(&mut v, &p, m);
            }
            let text = if pretty {
                serde_json::to_string_pretty(&v).unwrap_or_default()
            } else {
                v.to_string()
            };
            apply_text(text, &tm)
        })
}

#[test]
fn random_bytes_never_panic_and_errors_name_a_field() {
    fuzz(
        "random_bytes_never_panic_and_errors_name_a_field",
        proptest::collection::vec(any::<u8>(), 0..256)
            .prop_map(|b| String::from_utf8_lossy(&b).into_owned()),
    );
}

#[test]
fn random_json_text_never_panics() {
    fuzz(
        "random_json_text_never_panics",
        "[{}\\[\\]\":,0-9eE.+\\-a-z_ \\n]{0,160}",
    );
}

#[test]
fn random_json_values_never_panic() {
    fuzz(
        "random_json_values_never_panic",
        any_value().prop_map(|v| v.to_string()),
    );
}

#[test]
fn scenes_of_random_schema_values_never_panic() {
    // The right top-level keys with random contents.
    fuzz(
        "scenes_of_random_schema_values_never_panic",
        (
            any_value(),
            any_value(),
            proptest::collection::vec(any_value(), 0..4),
        )
            .prop_map(|(finger, object, contacts)| {
                json!({"finger": finger, "object": object, "contacts": contacts}).to_string()
            }),
    );
}

#[test]
fn valid_rectangle_scenes_are_finite_everywhere() {
    fuzz(
        "valid_rectangle_scenes_are_finite_everywhere",
        rectangle_scene().prop_map(|v| v.to_string()),
    );
}

#[test]
fn valid_polygon_scenes_are_finite_everywhere() {
    fuzz(
        "valid_polygon_scenes_are_finite_everywhere",
        polygon_scene().prop_map(|v| v.to_string()),
    );
}

#[test]
fn mutated_rectangle_scenes_never_panic_or_produce_nan() {
    fuzz(
        "mutated_rectangle_scenes_never_panic_or_produce_nan",
        mutated_scene(rectangle_scene()),
    );
}

#[test]
fn mutated_polygon_scenes_never_panic_or_produce_nan() {
    fuzz(
        "mutated_polygon_scenes_never_panic_or_produce_nan",
        mutated_scene(polygon_scene()),
    );
}

#[test]
fn mutated_paper_examples_never_panic_or_produce_nan() {
    let presets: Vec<Value> = softgrasp_model::PRESETS
        .iter()
        .map(|(_, t)| serde_json::from_str(t).expect("preset parses"))
        .collect();
    fuzz(
        "mutated_paper_examples_never_panic_or_produce_nan",
        mutated_scene(prop::sample::select(presets)),
    );
}

#[test]
fn random_polygons_are_rejected_or_valid() {
    // Arbitrary vertex lists (clockwise, concave, self-crossing, collinear,
    // repeated) under the paper's contacts.
    let vertex = prop_oneof![
        3 => (-100.0..100.0f64, -100.0..100.0f64),
        1 => (prop::sample::select(EDGES), prop::sample::select(EDGES)),
        1 => (prop::sample::select(&[-50.0, 50.0, 0.0][..]), prop::sample::select(&[-60.0, 60.0, 0.0][..])),
    ];
    // Or the paper's box with a vertex added above its top or below its
    // bottom (convex for |x| < 50, d > 0), maybe one vertex moved.
    let boxed = (
        -49.0..49.0f64,
        prop_oneof![0.001..40.0f64, -40.0..-0.001f64],
        proptest::option::of((0usize..5, -1.0..1.0f64, -1.0..1.0f64)),
    )
        .prop_map(|(x, d, moved)| {
            let mut vs = vec![(50.0, -60.0), (50.0, 60.0), (-50.0, 60.0), (-50.0, -60.0)];
            if d > 0.0 {
                vs.insert(2, (x, 60.0 + d));
            } else {
                vs.push((x, -60.0 + d));
            }
            if let Some((k, dx, dy)) = moved {
                vs[k].0 += dx;
                vs[k].1 += dy;
            }
            vs
        });
    let vertices = prop_oneof![
        1 => proptest::collection::vec(vertex, 0..10),
        1 => boxed,
    ];
    fuzz(
        "random_polygons_are_rejected_or_valid",
        (vertices, proptest::bool::ANY).prop_map(|(vs, face)| {
            let poly: Vec<Value> = vs.iter().map(|(x, y)| json!([x, y])).collect();
            let mut c0 = json!({"l": 50.0, "h": 50.0, "phi0_deg": 90.0, "delta_r0": 2.0, "delta_phi0_deg": 10.0});
            if face {
                c0["face_deg"] = json!(0.0);
            }
            json!({
                "finger": {"radius": 10.0, "k_r": 0.377, "k_phi": 0.166},
                "object": {"mass": 0.3, "polygon": poly},
                "contacts": [c0, {"l": -50.0, "h": 50.0, "phi0_deg": 90.0, "delta_r0": 2.0, "delta_phi0_deg": -10.0}]
            })
            .to_string()
        }),
    );
}
