//! Where the time of one M(θ) goes: the latency of its dependent chain
//! against the throughput `softgrasp bench` measures.
//!
//! `cargo run --release --example moment_latency`
//!
//! One two-contact M(θ) of example 1 is a chain: sin θ and cos θ, then for
//! each contact (the two side by side) r_a (28), the division of ρ (36), its
//! logarithm, φ and δ_φ (30), (35), and the division of the shear force (14),
//! then the sums (25)–(27). The example times each costly stage in a chain of
//! its own (every input depends on the previous output, so nothing overlaps)
//! and M(θ) twice: over independent θ (as the bench does) and with each θ
//! depending on the previous M. When the two agree, M(θ) is bound by its
//! chain, and the sum of the stages is a floor no rearrangement of the rest
//! of the arithmetic goes below (sin_cos is timed with the add of its two
//! results). Every figure is the median of 7 runs, in ns;
//! cycles assume a 4-cycle f64 multiply (Intel cores since Skylake).

use softgrasp::bench::{f64_mul_ns, moment_ns, moment_thetas};
use softgrasp_model::Scene;
use std::hint::black_box;
use std::time::Instant;

/// Median of seven runs of `f`, each returning ns per step.
fn median7(mut f: impl FnMut() -> f64) -> f64 {
    let mut t: Vec<f64> = (0..7).map(|_| f()).collect();
    t.sort_by(f64::total_cmp);
    t[3]
}

/// ns per link of the chain y ← 0.3 + 10⁻³⁰⁰ · g(y): the link itself is one
/// multiply and one add on top of g.
fn chain(links: u32, g: impl Fn(f64) -> f64) -> f64 {
    median7(|| {
        let t0 = Instant::now();
        let mut y = black_box(0.3);
        for _ in 0..links {
            y = 0.3 + 1e-300 * g(y);
        }
        black_box(y);
        t0.elapsed().as_secs_f64() * 1e9 / f64::from(links)
    })
}

fn main() {
    let links = 2_000_000;
    // The clock, from a chain of dependent multiplies (the bench's gauge).
    let mul_ns = f64_mul_ns(links, 7);
    let cycle_ns = mul_ns / 4.0;
    let link = chain(links, |y| y);
    let div = chain(links, |y| 1.0 / y) - link;
    let sin_cos = chain(links, |y| {
        let (s, c) = y.sin_cos();
        s + c
    }) - link;
    let ln = chain(links, f64::ln) - link;
    let floor = sin_cos + div + ln + div;

    let scene = Scene::preset("ex1").expect("preset ex1");
    let grasp = scene.grasp();
    let thetas = moment_thetas(grasp);
    let evals = 1_000_000;
    // The bench's own figure.
    let independent = moment_ns(grasp, evals, 7);
    let dependent = median7(|| {
        let t0 = Instant::now();
        let mut acc = 0.0;
        for k in 0..evals {
            // θ moves by far less than its rounding, yet waits for acc.
            acc += grasp.moment(thetas[k & 1023] + 1e-300 * acc).unwrap_or(0.0);
        }
        black_box(acc);
        t0.elapsed().as_secs_f64() * 1e9 / evals as f64
    });

    let row = |name: &str, ns: f64| println!("{name:<44} {ns:>8.1} {:>8.0}", ns / cycle_ns);
    println!("{:<44} {:>8} {:>8}", "", "ns", "cycles");
    println!(
        "{:<44} {:>8.3} {:>8}   (clock {:.2} GHz)",
        "f64 multiply, dependent",
        mul_ns,
        4,
        1.0 / cycle_ns
    );
    row("f64 division, dependent", div);
    row("sin_cos, dependent", sin_cos);
    row("ln, dependent", ln);
    row("floor: sin_cos + division + ln + division", floor);
    row("M(θ), independent θ (as in the bench)", independent);
    row("M(θ), each θ waiting for the previous M", dependent);
    println!(
        "independent / dependent = {:.2} (1: consecutive calls do not overlap at all; 0.5: two run at once)",
        independent / dependent
    );
}
