//! The hot path on every compiled model allocates nothing: the equilibrium solve, the
//! canonical form, C_g and its derivative dC_g/dφ_i run on fixed-size stack matrices,
//! and a whole regulation (Algorithm 1) runs on its preallocated workspace (counting
//! global allocator, which the test first shows to count).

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
    m.initial_phi_d(&mut phi_d);
    phi_i.as_mut_slice()[k0..s0].copy_from_slice(m.kq0());
    phi_i[s0] = sigma0;
    phi_i[1] = w_y;
    let opts = graspc::runtime::InnerOptions::default();
    let mut chart = graspc::runtime::Chart::initial(m);
    let before = allocations();
    let mut p = graspc::runtime::Point::new(chart, phi_d, phi_i);
    let rep = graspc::runtime::solve_equilibrium(m, &mut p, &opts).expect("solve");
    (chart, phi_d) = (p.chart, p.phi_d);
    let t = graspc::runtime::tangent(m, &graspc::runtime::Point::new(chart, phi_d, phi_i))
        .expect("tangent");
    let c = graspc::runtime::compliance(m, &t);
    // dC_g/dk_q[0] and dC_g/dσ[0] along the manifold
    let dk = graspc::runtime::compliance_derivative(
        m,
        &graspc::runtime::Point::new(chart, phi_d, phi_i),
        &t,
        k0,
        1e-3,
        graspc::runtime::Stencil::Central,
    );
    let ds = graspc::runtime::compliance_derivative(
        m,
        &graspc::runtime::Point::new(chart, phi_d, phi_i),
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

/// The start of a regulation: the model's initial φ_d, chart and φ_i (w = 0, k_q0, σ = 0).
fn start<M: graspc::runtime::GraspModel>(m: &M) -> (graspc::runtime::Chart, Vec<f64>, Vec<f64>)
where
    nalgebra::DefaultAllocator: graspc::runtime::ModelAllocator<M::D, M::I, M::U>,
{
    let d = m.dims();
    let mut phi_d = nalgebra::OVector::<f64, M::D>::zeros_generic(m.dim_d(), nalgebra::U1);
    m.initial_phi_d(&mut phi_d);
    let mut phi_i = vec![0.0; d.n_i()];
    let [_, k0, s0] = d.i_offsets();
    phi_i[k0..s0].copy_from_slice(m.kq0());
    (
        graspc::runtime::Chart::initial(m),
        phi_d.as_slice().to_vec(),
        phi_i,
    )
}

/// Runs one regulation on a workspace built beforehand, counting the allocations of the
/// run alone, and compares its answer with the `regulate` convenience. Returns the
/// convenience's report and the number of allocations the convenience made.
fn regulation<M: graspc::runtime::GraspModel>(
    m: &M,
    target: &nalgebra::DMatrix<f64>,
    vary: graspc::runtime::Vary,
) -> (graspc::runtime::RegulateReport, usize)
where
    nalgebra::DefaultAllocator: graspc::runtime::ModelAllocator<M::D, M::I, M::U>,
{
    let (chart0, phi_d0, phi_i0) = start(m);
    let opts = graspc::runtime::regulate::RegulateOptions::default();
    regulation_from(m, (chart0, phi_d0, phi_i0), target, vary, &opts)
}

/// [`regulation`] from the state `(chart0, phi_d0, phi_i0)` with `opts`.
fn regulation_from<M: graspc::runtime::GraspModel>(
    m: &M,
    (chart0, phi_d0, phi_i0): (graspc::runtime::Chart, Vec<f64>, Vec<f64>),
    target: &nalgebra::DMatrix<f64>,
    vary: graspc::runtime::Vary,
    opts: &graspc::runtime::regulate::RegulateOptions,
) -> (graspc::runtime::RegulateReport, usize)
where
    nalgebra::DefaultAllocator: graspc::runtime::ModelAllocator<M::D, M::I, M::U>,
{
    use graspc::runtime::regulate::{RegulateWorkspace, regulate};
    let opts = opts.clone();
    let on = if opts.contact_constraints {
        " with contact constraints"
    } else {
        ""
    };
    let start = graspc::runtime::Point::from_slices(m, chart0, &phi_d0, &phi_i0).expect("start");
    let before = allocations();
    let rep = regulate(m, &start, target, vary, None, &opts).expect("regulate");
    let convenience = allocations() - before;
    let mut ws = RegulateWorkspace::new(m, vary, 0, &opts).expect("workspace");
    // twice on the same workspace: the second run reuses it as the first left it
    for run in 0..2 {
        let before = allocations();
        let out = ws.run(m, &start, target.as_slice(), &[]).expect("run");
        let during = allocations() - before;
        println!(
            "{} {vary:?}{on}, run {run}: {during} allocations on the workspace",
            m.name()
        );
        assert_eq!(
            during,
            0,
            "{} {vary:?}{on}, run {run}: {during} allocations in the workspace's regulation",
            m.name()
        );
        // The workspace run and the convenience execute the same arithmetic on the same
        // inputs (the convenience builds a workspace and runs it), so the answers agree
        // exactly: tolerance 0.
        assert_eq!(out.stop, rep.stop, "{} {vary:?}", m.name());
        assert_eq!(out.outer_iterations, rep.outer_iterations);
        assert_eq!(out.inner_iterations, rep.inner_iterations);
        assert_eq!(ws.phi_i(), rep.phi_i.as_slice(), "{} {vary:?}", m.name());
        assert_eq!(ws.phi_d(), rep.phi_d.as_slice(), "{} {vary:?}", m.name());
        assert_eq!(ws.compliance().as_slice(), rep.compliance.as_slice());
        assert_eq!(ws.active_bounds(), &rep.active_bounds[..]);
        assert_eq!(ws.history().len(), rep.history.len());
        assert_eq!(out.compliance_residual, rep.compliance_residual);
        assert_eq!(out.constraint_violation, rep.constraint_violation);
        assert_eq!(
            out.unstable,
            rep.binding_constraints.iter().any(|b| b == "stability")
        );
        let binding: Vec<String> = ws
            .binding_constraints()
            .iter()
            .map(|c| graspc::runtime::regulate::constraint_name(m, c))
            .chain(out.unstable.then(|| "stability".to_string()))
            .collect();
        assert_eq!(
            binding,
            rep.binding_constraints,
            "{} {vary:?}{on}",
            m.name()
        );
        for (h, r) in ws.history().zip(&rep.history) {
            assert_eq!(h.objective, r.objective);
            assert_eq!(h.constraint_violation, r.constraint_violation);
            assert_eq!(h.active_constraints.len(), r.active_constraints.len());
        }
    }
    (rep, convenience)
}

/// C_g of a compiled model at its initial state with k_q = `kq` on every joint (a target
/// that k_q reaches exactly).
fn compliance_at_kq<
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
    kq: f64,
) -> nalgebra::DMatrix<f64> {
    let (mut chart, phi_d0, phi_i0) = start(m);
    let mut phi_d = nalgebra::SVector::<f64, ND>::from_column_slice(&phi_d0);
    let mut phi_i = nalgebra::SVector::<f64, NI>::from_column_slice(&phi_i0);
    let [_, k0, s0] = m.dims().i_offsets();
    phi_i.as_mut_slice()[k0..s0].fill(kq);
    let opts = graspc::runtime::InnerOptions::default();
    let mut p = graspc::runtime::Point::new(chart, phi_d, phi_i);
    let rep = graspc::runtime::solve_equilibrium(m, &mut p, &opts).expect("solve");
    (chart, phi_d) = (p.chart, p.phi_d);
    assert!(rep.converged());
    let t = graspc::runtime::tangent(m, &graspc::runtime::Point::new(chart, phi_d, phi_i))
        .expect("tangent");
    let c = graspc::runtime::compliance(m, &t);
    nalgebra::DMatrix::from_column_slice(NU, NU, c.as_slice())
}

#[test]
fn regulation_on_a_workspace_does_not_allocate() {
    use graspc::runtime::{OuterStop, Vary};
    std::thread::Builder::new()
        .stack_size(64 << 20)
        .spawn(|| {
            let rrr = graspc::compiled::Rrr2d;
            // the paper's Fig. 3 compliance (45), [C11, C22, C33, C12, C13, C23]
            let c45 = nalgebra::DMatrix::from_row_slice(
                3,
                3,
                &[56.15, 0.0, 1.07, 0.0, 3.64, 0.0, 1.07, 0.0, 0.03],
            );
            // VI-A: k_q alone cannot reach (45); the loop stops on bounds (Sec. VI-A)
            let (rep, n) = regulation(&rrr, &c45, Vary::Kq);
            println!("rrr2d VI-A (k_q towards (45)): {n} allocations in `regulate`, 0 on the workspace");
            assert_eq!(rep.stop, OuterStop::StationaryOnBounds, "{rep:?}");
            assert!(n > 0, "the convenience allocates its workspace and report");
            // VI-C: k_q and σ reach it (the underdetermined case: box step, corrections)
            let (rep, n) = regulation(&rrr, &c45, Vary::Both);
            println!("rrr2d VI-C (k_q, σ towards (45)): {n} allocations in `regulate`, 0 on the workspace");
            assert!(rep.converged(), "{rep:?}");
            // pinch3d: its compliance at k_q = 1.2 k_q0 from k_q0 (a reachable target)
            let pinch = graspc::compiled::Pinch3d;
            let kq = 1.2 * graspc::runtime::GraspModel::kq0(&pinch)[0];
            let target = compliance_at_kq(&pinch, kq);
            let (rep, n) = regulation(&pinch, &target, Vary::Kq);
            println!("pinch3d (k_q, reachable): {n} allocations in `regulate`, 0 on the workspace");
            assert!(rep.converged(), "{rep:?}");
            let (rep, _) = regulation(&pinch, &target, Vary::Both);
            assert!(rep.converged(), "{rep:?}");
        })
        .expect("thread")
        .join()
        .expect("the checks ran");
}

/// The state of a compiled model at k_q = `kq` on every joint, σ = `sigma` and the load
/// w_y = `w_y` (the model's initial φ_d as the start of the solve): its chart, φ_d, φ_i
/// and C_g.
fn state_at<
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
    kq: f64,
    sigma: &[f64],
    w_y: f64,
) -> (
    (graspc::runtime::Chart, Vec<f64>, Vec<f64>),
    nalgebra::DMatrix<f64>,
) {
    let (mut chart, phi_d0, phi_i0) = start(m);
    let mut phi_d = nalgebra::SVector::<f64, ND>::from_column_slice(&phi_d0);
    let mut phi_i = nalgebra::SVector::<f64, NI>::from_column_slice(&phi_i0);
    let [_, k0, s0] = m.dims().i_offsets();
    phi_i.as_mut_slice()[k0..s0].fill(kq);
    phi_i.as_mut_slice()[s0..s0 + sigma.len()].copy_from_slice(sigma);
    phi_i[1] = w_y;
    let opts = graspc::runtime::InnerOptions::default();
    let mut p = graspc::runtime::Point::new(chart, phi_d, phi_i);
    let rep = graspc::runtime::solve_equilibrium(m, &mut p, &opts).expect("solve");
    (chart, phi_d) = (p.chart, p.phi_d);
    assert!(rep.converged());
    let t = graspc::runtime::tangent(m, &graspc::runtime::Point::new(chart, phi_d, phi_i))
        .expect("tangent");
    let c = graspc::runtime::compliance(m, &t);
    (
        (chart, phi_d.as_slice().to_vec(), phi_i.as_slice().to_vec()),
        nalgebra::DMatrix::from_column_slice(NU, NU, c.as_slice()),
    )
}

/// With contact constraints on (every shipped model declares friction, so the CLI's
/// default): the contact constraints, their derivatives, the stability test (Schur
/// complement and eigenvalues of D H D) and the constrained step all run on the
/// workspace's buffers, and the answer equals the `regulate` convenience's exactly.
#[test]
fn constrained_regulation_on_a_workspace_does_not_allocate() {
    use graspc::runtime::Vary;
    use graspc::runtime::regulate::RegulateOptions;
    std::thread::Builder::new()
        .stack_size(64 << 20)
        .spawn(|| {
            let opts = RegulateOptions {
                contact_constraints: true,
                ..RegulateOptions::default()
            };
            let rrr = graspc::compiled::Rrr2d;
            // from the squeezed state σ = (−0.3, 0.1, 0.2) (fingertips loaded, every
            // constraint has a value and a gradient) towards the compliance at
            // k_q = 350, σ = (−0.2, 0.1, 0.2)
            let (s0, _) = state_at(&rrr, 300.0, &[-0.3, 0.1, 0.2], 0.0);
            let (_, target) = state_at(&rrr, 350.0, &[-0.2, 0.1, 0.2], 0.0);
            for vary in [Vary::Kq, Vary::Sigma, Vary::Both] {
                let (rep, n) = regulation_from(&rrr, s0.clone(), &target, vary, &opts);
                println!(
                    "rrr2d {vary:?} constrained: {:?}, {n} allocations in `regulate`",
                    rep.stop
                );
            }
            // pinch3d: hard and soft contacts (torsion rows)
            let pinch = graspc::compiled::Pinch3d;
            let kq0 = graspc::runtime::GraspModel::kq0(&pinch)[0];
            let (s0, _) = state_at(&pinch, kq0, &[0.1, 0.0], 0.0);
            let (_, target) = state_at(&pinch, 1.2 * kq0, &[0.12, 0.0], 0.0);
            for vary in [Vary::Kq, Vary::Both] {
                let (rep, n) = regulation_from(&pinch, s0.clone(), &target, vary, &opts);
                println!(
                    "pinch3d {vary:?} constrained: {:?}, {n} allocations in `regulate`",
                    rep.stop
                );
            }
            // the unilateral palm: its open pad carries no constraint rows; pressed onto
            // it (w_y = −1.5 N) the closed pad has its own; towards the compliance at
            // σ₁ = −0.7, where the pad is open, the loop stops on the constraints
            let palm = graspc::compiled::Rrr2dPalm;
            let (s0, _) = state_at(&palm, 300.0, &[-0.3, 0.1, 0.2], 0.0);
            let (_, target) = state_at(&palm, 300.0, &[-0.2, 0.1, 0.25], 0.0);
            let (rep, n) = regulation_from(&palm, s0, &target, Vary::Sigma, &opts);
            println!("rrr2d_palm Sigma constrained: {:?}, {n} allocations in `regulate`", rep.stop);
            let (s0, _) = state_at(&palm, 300.0, &[-0.3, 0.0, 0.0], -1.5);
            assert!(s0.0.is_closed(0), "the pressed pad is closed");
            for sigma in [-0.5, -0.7] {
                let (end, target) = state_at(&palm, 300.0, &[sigma, 0.0, 0.0], -1.5);
                assert_eq!(end.0.is_closed(0), sigma > -0.6);
                let (rep, n) = regulation_from(&palm, s0.clone(), &target, Vary::Sigma, &opts);
                println!(
                    "rrr2d_palm pressed, towards σ₁ = {sigma}: {:?}, pad closed {}, {n} allocations in `regulate`",
                    rep.stop,
                    rep.chart.is_closed(0)
                );
            }
            // dlr_hit_ii towards its loaded (invalid) state: constraints bind
            let hit = graspc::compiled::DlrHitIi;
            let (s0, _) = state_at(&hit, graspc::runtime::GraspModel::kq0(&hit)[0], &[0.0], 0.0);
            let (_, target) = state_at(&hit, 250.0, &[0.6], 0.0);
            let (rep, n) = regulation_from(&hit, s0, &target, Vary::Both, &opts);
            println!(
                "dlr_hit_ii Both constrained: {:?} {:?}, {n} allocations in `regulate`",
                rep.stop, rep.binding_constraints
            );
        })
        .expect("thread")
        .join()
        .expect("the checks ran");
}
