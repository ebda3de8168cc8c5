//! Steps a world of n grasps, for profilers: `profile_step [soft|rigid|hooks] [n] [steps]`
//! (defaults: soft, 1000, 50) after 20 steps of warm-up.

use softgrasp::bench::{GraspWorld, WorldKind};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let kind = match args.get(1).map_or("soft", String::as_str) {
        "rigid" => WorldKind::Rigid,
        "hooks" => WorldKind::SoftHooks,
        _ => WorldKind::SoftGroups,
    };
    let n = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1000);
    let steps = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(50);
    let mut w = GraspWorld::with_filter(n, kind, 1e-3);
    for _ in 0..20 {
        w.step();
    }
    for _ in 0..steps {
        w.step();
    }
    println!("{}", w.soft.reports().len());
}
