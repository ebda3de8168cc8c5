//! Criterion benchmarks of one world step with n grasps: soft fingers
//! against Rapier's rigid contact between the same discs and boxes.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use softgrasp::bench::GraspWorld;

fn plugin(c: &mut Criterion) {
    let mut group = c.benchmark_group("world_step");
    for n in [1usize, 100, 1000] {
        for (name, soft) in [("soft", true), ("rigid", false)] {
            let mut w = GraspWorld::new(n, soft, 1e-3);
            for _ in 0..20 {
                w.step();
            }
            group.bench_with_input(BenchmarkId::new(name, n), &n, |b, _| b.iter(|| w.step()));
        }
    }
    group.finish();
}

criterion_group!(benches, plugin);
criterion_main!(benches);
