use rapier_softfinger::pipeline::ContactTiming;
fn main() {
    for timing in [ContactTiming::Symplectic, ContactTiming::StepStart] {
        let mut w = softgrasp::bench::GraspWorld::new(1000, true, 1e-3);
        w.soft = std::mem::take(&mut w.soft).with_timing(timing);
        for _ in 0..20 {
            w.step();
        }
        let t0 = std::time::Instant::now();
        let mut tb = 0.0;
        for _ in 0..2000 {
            let world = &mut w.world;
            let t1 = std::time::Instant::now();
            w.soft.begin_step(
                &world.integration_parameters,
                &mut world.islands,
                &mut world.bodies,
                &world.colliders,
                &(),
            );
            tb += t1.elapsed().as_secs_f64();
            world.step_with_events(&w.soft.hooks(&()), &());
            w.soft.end_step(&mut world.bodies);
        }
        println!(
            "{timing:?}: {:.3} us/step/grasp, begin_step {:.3}",
            t0.elapsed().as_secs_f64() * 1e6 / 2000.0 / 1000.0,
            tb * 1e6 / 2000.0 / 1000.0
        );
    }
}
