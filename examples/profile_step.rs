//! Steps a world of n grasps, for profilers: `profile_step [soft|rigid|hooks] [n] [steps]`
//! (defaults: soft, 1000, 50) after 20 steps of warm-up.

use softgrasp::bench::{GraspWorld, WorldKind};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let kind = match args.get(1).map_or("soft", String::as_str) {
        "soft" => WorldKind::SoftGroups,
        "rigid" => WorldKind::Rigid,
        "hooks" => WorldKind::SoftHooks,
        other => usage(&format!("world = {other}: must be soft, rigid or hooks")),
    };
    let count = |i: usize, name: &str, default: usize| match args.get(i) {
        None => default,
        Some(s) => match s.parse::<usize>() {
            Ok(v) if v > 0 => v,
            _ => usage(&format!("{name} = {s}: must be a whole number > 0")),
        },
    };
    let n = count(2, "n", 1000);
    let steps = count(3, "steps", 50);
    let mut w = GraspWorld::with_filter(n, kind, 1e-3);
    for _ in 0..20 {
        w.step();
    }
    for _ in 0..steps {
        w.step();
    }
    println!("{}", w.soft.reports().len());
}

fn usage(message: &str) -> ! {
    eprintln!("error: {message}\nusage: profile_step [soft|rigid|hooks] [n] [steps]");
    std::process::exit(2);
}
