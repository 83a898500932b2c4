//! The hot path allocates nothing after set-up: evaluating a spraying-like set of maps (with
//! 469 AvoidLookAtSphere rows), goals and kinematics included, under a counting global allocator.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use oxotica::commands::bench::{SPRAY_NOMINAL, SprayFixture};

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn evaluating_the_spraying_set_allocates_nothing() {
    let mut fixture = SprayFixture::new(469).unwrap();
    assert_eq!(fixture.rows[6], 469, "one AvoidLookAtSphere row per history point");
    fixture.evaluate(&SPRAY_NOMINAL).unwrap();
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    for step in 0..10 {
        let mut x = SPRAY_NOMINAL;
        x[0] += 0.01 * step as f64;
        fixture.evaluate(&x).unwrap();
    }
    let allocations = ALLOCATIONS.load(Ordering::Relaxed) - before;
    assert_eq!(allocations, 0, "the hot path allocated {allocations} times");
    assert!(fixture.phi.iter().all(|v| v.is_finite()) && fixture.jacobian.iter().any(|&v| v != 0.0));
}

#[test]
fn the_counter_sees_allocations() {
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    let v = std::hint::black_box(vec![1u8; 64]);
    assert!(ALLOCATIONS.load(Ordering::Relaxed) > before && v.len() == 64);
}
