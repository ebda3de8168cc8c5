//! Criterion benchmarks of the closed-form model: one two-contact M(θ), the
//! full state, and a 2001-point stability report.

use criterion::{Criterion, black_box, criterion_group, criterion_main};
use softgrasp_model::{Scene, stability};

fn model(c: &mut Criterion) {
    let scene = Scene::preset("ex1").expect("preset");
    let g = scene.grasp();
    let r = g.valid_range();
    let thetas: Vec<f64> = (0..256)
        .map(|k| r.lo.theta * 0.99 + r.width() * 0.99 * f64::from(k) / 255.0)
        .collect();
    let mut k = 0usize;
    c.bench_function("moment_two_contacts", |b| {
        b.iter(|| {
            k = (k + 1) & 255;
            g.moment(black_box(thetas[k]))
        })
    });
    c.bench_function("state_two_contacts", |b| {
        b.iter(|| {
            k = (k + 1) & 255;
            g.state(black_box(thetas[k]))
        })
    });
    c.bench_function("stability_report", |b| {
        b.iter(|| stability::report(black_box(g), scene.mass))
    });
}

criterion_group!(benches, model);
criterion_main!(benches);
