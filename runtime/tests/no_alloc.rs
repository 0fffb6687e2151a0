//! The hot path (equilibrium, tangent, compliance, compliance derivative) performs no heap
//! allocation for a model with `Const` dimensions.

mod common;

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use common::{Toy1, Toy2};
use graspc_runtime::Chart;
use graspc_runtime::{
    GraspModel, InnerOptions, Point, Stencil, compliance, compliance_derivative, solve_equilibrium,
    tangent,
};
use nalgebra::SVector;

struct Counting;

thread_local! {
    static ALLOCS: Cell<usize> = const { Cell::new(0) };
}

// SAFETY: forwards to the system allocator; only counts (per thread, no allocation).
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCS.with(|c| c.set(c.get() + 1));
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCS.with(|c| c.set(c.get() + 1));
        // SAFETY: same contract as the caller's.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations() -> usize {
    ALLOCS.with(|c| c.get())
}

#[test]
fn hot_path_does_not_allocate() {
    let m: Toy2 = Toy2::default();
    let mut d = SVector::<f64, 16>::zeros();
    m.initial_phi_d(&mut d);
    let mut i = SVector::<f64, 8>::zeros();
    for k in 0..4 {
        i[2 + k] = m.kq0()[k];
    }
    i[6] = 0.3;
    i[7] = -0.2;
    let opts = InnerOptions::default();

    let mut p = Point::new(Chart::default(), d, i);
    let before = allocations();
    let rep = solve_equilibrium(&m, &mut p, &opts);
    let t = tangent(&m, &p);
    let after = allocations();
    assert_eq!(after, before, "solve_equilibrium/tangent allocated");
    let rep = rep.unwrap();
    assert!(rep.converged());
    let t = t.unwrap();

    let before = allocations();
    let c = compliance(&m, &t);
    let dc = compliance_derivative(&m, &p, &t, 2, 1e-3, Stencil::Forward);
    // A singular point (error path) must not allocate either.
    let mut m1 = Toy1::<nalgebra::Const<5>, nalgebra::Const<3>, nalgebra::Const<1>>::new();
    m1.kc = 0.0;
    let p1 = Point::new(
        Chart::NONE,
        SVector::<f64, 5>::zeros(),
        SVector::<f64, 3>::new(0.0, 300.0, 0.0),
    );
    let e = tangent(&m1, &p1);
    let after = allocations();
    assert_eq!(
        after, before,
        "compliance/derivative/singular tangent allocated"
    );
    assert!(c[(0, 0)] > 0.0);
    assert!(dc.is_ok());
    assert!(e.is_err());

    // The counter works.
    let before = allocations();
    let v = std::hint::black_box(vec![1u8; 10]);
    assert!(allocations() > before);
    drop(v);
}
