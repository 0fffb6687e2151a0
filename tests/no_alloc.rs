//! The hot path on every compiled model allocates nothing: the equilibrium solve, the
//! canonical form, C_g and its derivative dC_g/dφ_i run on fixed-size stack matrices
//! (counting global allocator, which the test first shows to count).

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
    w_y: f64,
) {
    let d = m.dims();
    let mut phi_d = nalgebra::SVector::<f64, ND>::zeros();
    let mut phi_i = nalgebra::SVector::<f64, NI>::zeros();
    let [_, k0, s0] = d.i_offsets();
    m.initial_phi_d(phi_d.as_mut_slice());
    phi_i.as_mut_slice()[k0..s0].copy_from_slice(m.kq0());
    phi_i[s0] = sigma0;
    phi_i[1] = w_y;
    let opts = graspc::runtime::InnerOptions::default();
    let mut chart = graspc::runtime::Chart::initial(m);
    let before = allocations();
    let rep = graspc::runtime::solve_equilibrium(m, &mut chart, &mut phi_d, &phi_i, &opts)
        .expect("solve");
    let t = graspc::runtime::tangent(m, &chart, &phi_d, &phi_i).expect("tangent");
    let c = graspc::runtime::compliance(m, &t);
    // dC_g/dk_q[0] and dC_g/dσ[0] along the manifold
    let dk = graspc::runtime::compliance_derivative(
        m,
        &chart,
        &phi_d,
        &phi_i,
        &t,
        k0,
        1e-3,
        graspc::runtime::Stencil::Central,
    );
    let ds = graspc::runtime::compliance_derivative(
        m,
        &chart,
        &phi_d,
        &phi_i,
        &t,
        s0,
        1e-6,
        graspc::runtime::Stencil::Forward,
    );
    let after = allocations();
    assert!(rep.converged(), "{}: {rep:?}", m.name());
    // the unilateral model's load closes its palm pad: the active-set loop ran too
    assert_eq!(
        rep.active_set_changes > 0,
        w_y != 0.0,
        "{}: {rep:?}",
        m.name()
    );
    assert!(c[(0, 0)] > 0.0);
    assert!(dk.is_ok() && ds.is_ok());
    assert_eq!(
        after - before,
        0,
        "{}: {} allocations in solve + tangent + C_g + dC_g",
        m.name(),
        after - before
    );
}

/// The counter sees allocations (otherwise the checks above prove nothing).
#[test]
fn the_counter_counts() {
    let before = allocations();
    let v = std::hint::black_box(vec![1u8; 16]);
    assert!(allocations() > before);
    drop(v);
}

#[test]
fn equilibrium_and_compliance_do_not_allocate() {
    // every model under models/ is compiled in: a new model must be added here
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("models");
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .expect("models/")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names, ["dlr_hit_ii", "pinch3d", "rrr2d", "rrr2d_palm"]);
    // the large model's fixed-size matrices need more than a test thread's default stack
    std::thread::Builder::new()
        .stack_size(64 << 20)
        .spawn(|| {
            check(&graspc::compiled::Rrr2d, -0.3, 0.0);
            check(&graspc::compiled::Pinch3d, 0.1, 0.0);
            check(&graspc::compiled::DlrHitIi, 0.05, 0.0);
            check(&graspc::compiled::Rrr2dPalm, 0.0, -0.2);
        })
        .expect("thread")
        .join()
        .expect("the checks ran");
}
