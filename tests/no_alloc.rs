//! The hot path on a compiled model allocates nothing: the equilibrium solve, the
//! canonical form and C_g run on fixed-size stack matrices (counting global allocator).

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

thread_local! {
    static COUNT: Cell<usize> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        COUNT.with(|c| c.set(c.get() + 1));
        // SAFETY: forwarded unchanged to the system allocator
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: forwarded unchanged to the system allocator
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static ALLOC: Counting = Counting;

fn allocations() -> usize {
    COUNT.with(|c| c.get())
}

fn check<
    M: graspc::runtime::GraspModel<
            D = nalgebra::Const<ND>,
            I = nalgebra::Const<NI>,
            U = nalgebra::Const<NU>,
        >,
    const ND: usize,
    const NI: usize,
    const NU: usize,
>(
    m: &M,
    sigma0: f64,
) {
    let d = m.dims();
    let mut phi_d = nalgebra::SVector::<f64, ND>::zeros();
    let mut phi_i = nalgebra::SVector::<f64, NI>::zeros();
    let [_, k0, s0] = d.i_offsets();
    m.initial_phi_d(phi_d.as_mut_slice());
    phi_i.as_mut_slice()[k0..s0].copy_from_slice(m.kq0());
    phi_i[s0] = sigma0;
    let opts = graspc::runtime::InnerOptions::default();
    let mut chart = graspc::runtime::Chart::initial(m);
    let before = allocations();
    let rep = graspc::runtime::solve_equilibrium(m, &mut chart, &mut phi_d, &phi_i, &opts)
        .expect("solve");
    let t = graspc::runtime::tangent(m, &chart, &phi_d, &phi_i).expect("tangent");
    let c = graspc::runtime::compliance(m, &t);
    let after = allocations();
    assert!(rep.converged);
    assert!(c[(0, 0)] > 0.0);
    assert_eq!(
        after - before,
        0,
        "{} allocations in solve + tangent + C_g",
        after - before
    );
}

#[test]
fn equilibrium_and_compliance_do_not_allocate() {
    check(&graspc::compiled::Rrr2d, -0.3);
    check(&graspc::compiled::Pinch3d, 0.1);
}
