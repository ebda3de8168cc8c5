//! Checks that the plugin allocates nothing per step once a grasp is in its
//! steady state: a counting global allocator around `begin_step` and
//! `end_step` on the test's thread (Rapier's own step is not counted).
//!
//! One allocation is Rapier's, not the plugin's: every step takes Rapier's
//! list of modified bodies and leaves an empty one, which grows again on the
//! first `RigidBodySet::get_mut` of each body after the step (any `add_force`
//! by any caller does this). The test touches every body once after Rapier's
//! step, uncounted, so that what it counts is the plugin's own work.

use rapier_softfinger::prelude::*;
use rapier_softfinger::rapier::prelude::*;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;

thread_local! {
    /// Set on the test's own thread around the plugin's calls: the test
    /// harness's threads allocate at times of their own (its main thread
    /// while it books the test thread it has just started), and those are
    /// not the plugin's.
    static COUNTING: Cell<bool> = const { Cell::new(false) };
}
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

fn counting() -> bool {
    COUNTING.try_with(Cell::get).unwrap_or(false)
}

fn set_counting(on: bool) {
    COUNTING.with(|c| c.set(on));
}

// SAFETY: defers to the system allocator; only counts.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if counting() {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if counting() {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn the_plugin_allocates_nothing_per_step_in_steady_state() {
    // Ten boxes, each swinging between two soft fingers under gravity.
    let mut w = PhysicsWorld::new();
    w.integration_parameters.dt = 1e-3;
    let mut soft = SoftFingerPipeline::new();
    for i in 0..10 {
        let x = i as Real * 0.5;
        let b = w.bodies.insert(
            RigidBodyBuilder::dynamic()
                .translation(Vector::new(x, 0.0))
                .angvel(1.0)
                .can_sleep(false),
        );
        let co = w.colliders.insert_with_parent(
            ColliderBuilder::cuboid(0.05, 0.06).mass(0.3),
            b,
            &mut w.bodies,
        );
        soft.insert_object(co, &mut w.colliders).unwrap();
        for (dx, towards) in [(0.058, std::f64::consts::PI), (-0.058, 0.0)] {
            let f = w
                .bodies
                .insert(RigidBodyBuilder::fixed().translation(Vector::new(x + dx, 0.03)));
            let d = w
                .colliders
                .insert_with_parent(ColliderBuilder::ball(0.010), f, &mut w.bodies);
            let finger = SoftFingerBuilder::stiffness_of(Fingertip::PAPER)
                .pointing(towards)
                .friction(0.8)
                .build();
            soft.insert_finger(d, finger, &mut w.colliders).unwrap();
        }
    }
    let handles: Vec<RigidBodyHandle> = w.bodies.iter().map(|(h, _)| h).collect();
    let step = |w: &mut PhysicsWorld, soft: &mut SoftFingerPipeline, count: bool| {
        set_counting(count);
        soft.begin_step(
            &w.integration_parameters,
            w.gravity,
            &mut w.islands,
            &mut w.bodies,
            &w.colliders,
            &(),
        );
        set_counting(false);
        w.step_with_events(&soft.hooks(&()), &());
        for &h in &handles {
            let _ = w.bodies.get_mut(h);
        }
        set_counting(count);
        soft.end_step(&mut w.bodies);
        set_counting(false);
    };
    // Warm-up: contacts start, buffers grow to their working size.
    for _ in 0..50 {
        step(&mut w, &mut soft, false);
    }
    assert_eq!(soft.reports().len(), 20);
    ALLOCATIONS.store(0, Ordering::Relaxed);
    for _ in 0..500 {
        step(&mut w, &mut soft, true);
    }
    assert_eq!(soft.reports().len(), 20, "the grasps hold");
    assert_eq!(
        ALLOCATIONS.load(Ordering::Relaxed),
        0,
        "allocations in 500 steady steps"
    );
}
