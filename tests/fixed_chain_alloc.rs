//! `FixedChain<N>` and the youBot `ArmChain` allocate nothing per call: a counting
//! allocator (per thread, so parallel tests do not interfere) sees no allocation
//! during τ, `g`, `C·q̇`, `M` and FD (the fixed chain), while the runtime engine's call does allocate.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::path::Path;

use semdyn::dynamics::{DynamicsEngine, FixedChain, TypedEngine};
use semdyn::youbot::chain::ArmChain;

struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

#[allow(unsafe_code)]
// SAFETY: forwards to the system allocator; only counts.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.with(|n| n.set(n.get() + 1));
        // SAFETY: the caller's contract, passed on.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: the caller's contract, passed on.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations<T>(f: impl FnOnce() -> T) -> (usize, T) {
    let before = ALLOCATIONS.with(Cell::get);
    let out = f();
    (ALLOCATIONS.with(Cell::get) - before, out)
}

#[test]
fn no_allocation_per_call() {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("models/youbot/store_gripper.urdf");
    let m = semdyn::formats::read(&file, None).expect("model");
    let fixed = FixedChain::<5>::new(&m).expect("chain");
    let arm = ArmChain::new(&m).expect("arm");
    let (q, qd, qdd) = ([0.3, 0.6, -0.9, 0.5, 1.0], [0.2; 5], [-0.4; 5]);
    let (n, tau) = allocations(|| fixed.inverse_dynamics(&q, &qd, &qdd));
    assert_eq!(n, 0);
    assert!(tau.is_ok());
    assert_eq!(allocations(|| fixed.gravity(&q)).0, 0);
    assert_eq!(allocations(|| fixed.coriolis(&q, &qd)).0, 0);
    assert_eq!(allocations(|| fixed.mass_matrix(&q)).0, 0);
    assert_eq!(allocations(|| fixed.forward_dynamics(&q, &qd, &qdd)).0, 0);
    let (bq, bqd, bqdd) = (vec![q; 20], vec![qd; 20], vec![qdd; 20]);
    let mut btau = vec![[0.0; 5]; 20];
    let (n, r) = allocations(|| fixed.inverse_dynamics_batch(&bq, &bqd, &bqdd, &mut btau));
    assert_eq!(n, 0);
    assert!(r.is_ok());
    assert_eq!(allocations(|| arm.inverse_dynamics(&q, &qd, &qdd)).0, 0);
    assert_eq!(allocations(|| arm.gravity(&q)).0, 0);
    assert_eq!(allocations(|| arm.coriolis(&q, &qd)).0, 0);
    // The counter works: the runtime engine keeps its per-body values in Vecs.
    let engine = TypedEngine::new(&m);
    assert!(allocations(|| engine.inverse_dynamics(&q, &qd, &qdd)).0 > 0);
}
