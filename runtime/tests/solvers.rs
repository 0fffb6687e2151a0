//! Equilibrium (inner loop) and tangent-space tests on the toy models.

mod common;

use common::{Toy1, Toy1Dyn, Toy2, Toy2Dyn};
use graspc_runtime::ModelAllocator;
use graspc_runtime::tangent::{Dependent, Independent};
use graspc_runtime::{Chart, Point};
use graspc_runtime::{
    GraspModel, InnerOptions, InnerStop, RuntimeError, Stencil, compliance, compliance_derivative,
    solve_equilibrium, tangent,
};
use nalgebra::{DMatrix, DVector, DefaultAllocator, OMatrix, OVector, SVector, U1};

type V16 = SVector<f64, 16>;
type V8 = SVector<f64, 8>;

fn toy2_start(m: &Toy2, sigma: [f64; 2]) -> Point<nalgebra::Const<16>, nalgebra::Const<8>> {
    let mut d = V16::zeros();
    m.initial_phi_d(&mut d);
    let mut i = V8::zeros();
    i.fixed_rows_mut::<4>(2).copy_from_slice(m.kq0());
    i[6] = sigma[0];
    i[7] = sigma[1];
    Point::new(Chart::default(), d, i)
}

/// Central finite differences of the residual vs. the model's Jacobians.
fn check_jacobians<M: GraspModel>(m: &M, d: &[f64], i: &[f64])
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let nd = d.len();
    let ni = i.len();
    let (dim_d, dim_i) = (m.dim_d(), m.dim_i());
    let d = OVector::<f64, M::D>::from_column_slice_generic(dim_d, U1, d);
    let i = OVector::<f64, M::I>::from_column_slice_generic(dim_i, U1, i);
    let mut jd = OMatrix::<f64, M::D, M::D>::zeros_generic(dim_d, dim_d);
    let mut ji = OMatrix::<f64, M::D, M::I>::zeros_generic(dim_d, dim_i);
    m.jacobians(&Chart::NONE, &d, &i, &mut jd, &mut ji);
    let mut rp = OVector::<f64, M::D>::zeros_generic(dim_d, U1);
    let mut rm = rp.clone();
    for (which, n) in [(0, nd), (1, ni)] {
        for c in 0..n {
            let (mut dp, mut ip) = (d.clone(), i.clone());
            let (mut dm, mut im) = (d.clone(), i.clone());
            let h = 1e-6;
            if which == 0 {
                dp[c] += h;
                dm[c] -= h;
            } else {
                ip[c] += h;
                im[c] -= h;
            }
            m.residual(&Chart::NONE, &dp, &ip, &mut rp);
            m.residual(&Chart::NONE, &dm, &im, &mut rm);
            for r in 0..nd {
                let fd = (rp[r] - rm[r]) / (2.0 * h);
                let an = if which == 0 { jd[(r, c)] } else { ji[(r, c)] };
                assert!(
                    (fd - an).abs() <= 1e-5 * (1.0 + an.abs()),
                    "{} jac{} ({r},{c}): analytic {an} vs fd {fd}",
                    m.name(),
                    if which == 0 { "_d" } else { "_i" }
                );
            }
        }
    }
}

#[test]
fn toy_jacobians_match_finite_differences() {
    let m1 = Toy1::<nalgebra::Const<5>, nalgebra::Const<3>, nalgebra::Const<1>>::new();
    check_jacobians(&m1, &[0.3, 1.5, -20.0, 0.2, 3.0], &[0.7, 250.0, 0.3]);
    let m2 = Toy2::<nalgebra::Const<16>, nalgebra::Const<8>, nalgebra::Const<2>>::new();
    let d: Vec<f64> = (0..16).map(|k| 0.1 * k as f64 - 0.5).collect();
    let mut d = d;
    d[0] = 2.0;
    d[1] = 96.0;
    check_jacobians(&m2, &d, &[0.5, -0.2, 310.0, 290.0, 250.0, 330.0, 0.2, -0.1]);
}

#[test]
fn inner_converges_const_and_dyn_agree() {
    let m = Toy2::default();
    let mut p = toy2_start(&m, [0.3, -0.2]);
    let rep = solve_equilibrium(&m, &mut p, &InnerOptions::default()).unwrap();
    let d = p.phi_d;
    assert!(rep.converged(), "{rep:?}");
    assert_eq!(rep.stop, InnerStop::Converged);
    assert!(rep.iterations <= 15, "{rep:?}");
    assert!(rep.residual_norm <= 1e-11);
    // Preloaded: contact forces are not zero.
    assert!(d.rows(2, 4).norm() > 0.1, "{d}");

    let md = Toy2Dyn::default();
    let mut dd = DVector::zeros(16);
    md.initial_phi_d(&mut dd);
    let id = DVector::from_column_slice(p.phi_i.as_slice());
    let mut pd = Point::new(Chart::default(), dd, id);
    let rep2 = solve_equilibrium(&md, &mut pd, &InnerOptions::default()).unwrap();
    assert!(rep2.converged());
    assert_eq!(rep2.iterations, rep.iterations);
    assert!((pd.phi_d - DVector::from_column_slice(d.as_slice())).norm() < 1e-12);
}

#[test]
fn inner_converges_quadratically() {
    let m = Toy2::default();
    let p0 = toy2_start(&m, [0.3, -0.2]);
    let full = solve_equilibrium(&m, &mut p0.clone(), &InnerOptions::default()).unwrap();
    assert!(full.converged());
    // The iterates are deterministic: the state after k steps is the report of a solve
    // capped at k steps.
    let mut norms = Vec::new();
    for k in 0..=full.iterations {
        let opts = InnerOptions {
            max_iter: k,
            ..Default::default()
        };
        let rep = solve_equilibrium(&m, &mut p0.clone(), &opts).unwrap();
        norms.push(rep.residual_norm);
    }
    // The last steps: r_{k+1} ≤ C r_k² with a moderate C.
    let n = norms.len();
    assert!(n >= 3, "{norms:?}");
    let (a, b) = (norms[n - 3], norms[n - 2]);
    assert!(b <= 10.0 * a * a.max(1e-3), "not quadratic: {norms:?}");
    assert!(norms.windows(2).all(|w| w[1] <= w[0]), "{norms:?}");
}

#[test]
fn inner_reports_non_convergence() {
    let m = Toy2::default();
    let mut p = toy2_start(&m, [0.8, 0.6]);
    let before = p.phi_d;
    let opts = InnerOptions {
        max_iter: 1,
        ..Default::default()
    };
    let rep = solve_equilibrium(&m, &mut p, &opts).unwrap();
    let (d, i) = (p.phi_d, p.phi_i);
    assert!(!rep.converged());
    assert_eq!(rep.stop, InnerStop::IterationLimit);
    assert_eq!(rep.iterations, 1);
    assert!(rep.raw_residual_inf > 0.0 && rep.residual_norm > 1e-11);
    // φ_d holds the best point found: the objective ½‖W_e^{1/2} E‖² did not increase.
    let l = |d: &V16| {
        let mut r = V16::zeros();
        m.residual(&Chart::NONE, d, &i, &mut r);
        r.iter()
            .zip(m.residual_scale())
            .map(|(x, s)| (x / s) * (x / s))
            .sum::<f64>()
    };
    assert!(l(&d) < l(&before));
    assert_ne!(d, before);
}

#[test]
fn inner_converges_at_the_rounding_floor() {
    // A zero tolerance cannot be met in floating point: the solve still converges once
    // the Newton correction is at the rounding level, instead of stalling.
    let m = Toy2::default();
    let opts = InnerOptions {
        tolerance: 0.0,
        ..Default::default()
    };
    let rep = solve_equilibrium(&m, &mut toy2_start(&m, [0.3, -0.2]), &opts).unwrap();
    assert!(
        rep.converged() && rep.stop == InnerStop::Converged,
        "{rep:?}"
    );
    assert!(rep.residual_norm < 1e-12, "{rep:?}");
    // Without the floor criteria (Newton step and residual at the rounding level) it is
    // reported as not converged.
    let opts = InnerOptions {
        tolerance: 0.0,
        step_tolerance: 0.0,
        residual_floor_factor: 0.0,
        ..Default::default()
    };
    let rep = solve_equilibrium(&m, &mut toy2_start(&m, [0.3, -0.2]), &opts).unwrap();
    assert!(!rep.converged(), "{rep:?}");
    assert!(rep.residual_norm < 1e-12, "{rep:?}");
}

#[test]
fn inner_errors() {
    // NaN produced by the model.
    let mut m = Toy1::<nalgebra::Const<5>, nalgebra::Const<3>, nalgebra::Const<1>>::new();
    m.l = f64::NAN;
    let i = SVector::<f64, 3>::new(0.0, 300.0, 0.1);
    let mut p = Point::new(Chart::default(), SVector::<f64, 5>::zeros(), i);
    let e = solve_equilibrium(&m, &mut p, &InnerOptions::default()).unwrap_err();
    assert!(
        matches!(
            e,
            RuntimeError::NonFinite {
                what: "residual",
                ..
            }
        ),
        "{e}"
    );
    // NaN in the input.
    let m = Toy1Dyn::new();
    let i = DVector::from_vec(vec![f64::NAN, 300.0, 0.0]);
    let mut p = Point::new(Chart::default(), DVector::zeros(5), i);
    let e = solve_equilibrium(&m, &mut p, &InnerOptions::default()).unwrap_err();
    assert_eq!(
        e,
        RuntimeError::NonFinite {
            what: "phi_i",
            index: 0
        }
    );
    // Wrong length.
    let i = DVector::from_vec(vec![0.0, 300.0, 0.0]);
    let mut p = Point::new(Chart::default(), DVector::zeros(4), i);
    let e = solve_equilibrium(&m, &mut p, &InnerOptions::default()).unwrap_err();
    assert_eq!(
        e,
        RuntimeError::DimensionMismatch {
            what: "phi_d",
            expected: 5,
            found: 4
        }
    );
}

#[test]
fn toy1_unloaded_compliance_is_series_springs() {
    let m = Toy1::<nalgebra::Const<5>, nalgebra::Const<3>, nalgebra::Const<1>>::new();
    let i = SVector::<f64, 3>::new(0.0, 300.0, 0.0);
    let t = tangent(&m, &Point::new(Chart::NONE, SVector::zeros(), i)).unwrap();
    let c = compliance(&m, &t);
    let j = m.l * m.q0.cos();
    let expect = 1.0 / m.kc + j * j / 300.0;
    assert!(
        (c[(0, 0)] - expect).abs() < 1e-12 * expect,
        "{} vs {expect}",
        c[(0, 0)]
    );
    assert!(t.rcond > 1e-6);
}

/// Re-solved equilibrium at φ_i (warm start from `d`).
fn resolve<M: GraspModel<D = nalgebra::Dyn, I = nalgebra::Dyn, U = nalgebra::Dyn>>(
    m: &M,
    d: &DVector<f64>,
    i: &DVector<f64>,
) -> DVector<f64> {
    let mut p = Point::new(Chart::default(), d.clone(), i.clone());
    let opts = InnerOptions {
        tolerance: 1e-14,
        ..Default::default()
    };
    let rep = solve_equilibrium(m, &mut p, &opts).unwrap();
    assert!(rep.converged() || rep.stop == InnerStop::Stalled && rep.residual_norm < 1e-12);
    p.phi_d
}

fn toy2_dyn_equilibrium(sigma: [f64; 2], kq: [f64; 4]) -> (Toy2Dyn, DVector<f64>, DVector<f64>) {
    let m = Toy2Dyn::default();
    let mut d = DVector::zeros(16);
    m.initial_phi_d(&mut d);
    let mut i = DVector::zeros(8);
    i.rows_mut(2, 4).copy_from_slice(&kq);
    i[6] = sigma[0];
    i[7] = sigma[1];
    let d = resolve(&m, &d, &i);
    (m, d, i)
}

/// −Φ_i's column k against central differences of re-solved equilibria in φ_i[k].
fn fd_column(m: &Toy2Dyn, d: &DVector<f64>, i: &DVector<f64>, k: usize, h: f64) -> DVector<f64> {
    let mut ip = i.clone();
    ip[k] += h;
    let mut im = i.clone();
    im[k] -= h;
    (resolve(m, d, &ip) - resolve(m, d, &im)) / (2.0 * h)
}

#[test]
fn compliance_and_blocks_match_resolved_equilibria() {
    let (m, d, i) = toy2_dyn_equilibrium([0.3, -0.2], [300.0, 250.0, 350.0, 320.0]);
    let t = tangent(&m, &Point::new(Chart::NONE, d.clone(), i.clone())).unwrap();
    let c = compliance(&m, &t);
    let dims = m.dims();
    // C_g: apply δw, re-solve, measure δu.
    for k in 0..2 {
        let col = fd_column(&m, &d, &i, k, 1e-3);
        for r in 0..2 {
            let rel = (c[(r, k)] - col[r]).abs() / c.norm();
            assert!(rel < 1e-6, "C_g({r},{k}) = {} vs fd {}", c[(r, k)], col[r]);
        }
        // The whole column of −Φ_i (Ω_x for every x).
        let full = -t.phi_i.column(k);
        assert!((&full - &col).norm() <= 1e-6 * full.norm());
    }
    // X_x (k_q columns) and Ψ_x (σ columns).
    for (k, h) in [(2, 1e-2), (5, 1e-2), (6, 1e-5), (7, 1e-5)] {
        let col = fd_column(&m, &d, &i, k, h);
        let full = -t.phi_i.column(k);
        assert!(
            (&full - &col).norm() <= 1e-6 * full.norm(),
            "column {k}: {full} vs {col}"
        );
    }
    // Block accessors.
    assert_eq!(
        t.omega(&dims, Dependent::U),
        DMatrix::from_fn(2, 2, |r, cc| c[(r, cc)])
    );
    let psi_q = t.psi(&dims, Dependent::Q);
    assert_eq!(psi_q.shape(), (4, 2));
    assert_eq!(psi_q[(1, 0)], -t.phi_i[(11, 6)]);
    let chi_f = t.chi(&dims, Dependent::F);
    assert_eq!(chi_f.shape(), (4, 4));
    assert_eq!(chi_f[(3, 2)], -t.phi_i[(5, 4)]);
    let mut buf = [0.0; 8];
    t.copy_block(&dims, Dependent::Eta, Independent::Kq, &mut buf)
        .unwrap();
    assert_eq!(buf[1 + 2 * 3], -t.phi_i[(15, 5)]);
}

#[test]
fn compliance_symmetric_at_preloaded_equilibria() {
    for (sigma, kq) in [
        ([0.0, 0.0], [300.0; 4]),
        ([0.3, -0.2], [300.0, 250.0, 350.0, 320.0]),
        ([-0.4, 0.5], [210.0, 390.0, 250.0, 300.0]),
    ] {
        let (m, d, i) = toy2_dyn_equilibrium(sigma, kq);
        let c = compliance(&m, &tangent(&m, &Point::new(Chart::NONE, d, i)).unwrap());
        let asym = (&c - c.transpose()).norm() / c.norm();
        assert!(asym < 1e-12, "asymmetry {asym}: {c}");
        assert!(c.symmetric_eigenvalues().min() > 0.0, "{c}");
    }
}

#[test]
fn singular_model_names_the_undetermined_variable() {
    let mut m = Toy1::<nalgebra::Const<5>, nalgebra::Const<3>, nalgebra::Const<1>>::new();
    m.kc = 0.0; // no contact stiffness: the object pose u is undetermined
    let p = Point::new(
        Chart::NONE,
        SVector::<f64, 5>::zeros(),
        SVector::<f64, 3>::new(0.0, 300.0, 0.0),
    );
    match tangent(&m, &p) {
        Err(RuntimeError::Singular { rcond, variables }) => {
            assert!(rcond < 1e-13);
            assert_eq!(variables.as_slice()[0], 0, "{variables}");
        }
        other => panic!("expected Singular, got {other:?}"),
    }
    // Nearly singular (tiny but non-zero k_c) is also caught by the estimator.
    m.kc = 1e-16;
    let e = tangent(&m, &p).unwrap_err();
    assert!(matches!(e, RuntimeError::Singular { .. }), "{e}");
}

#[test]
fn compliance_derivative_matches_resolved_compliance() {
    let (m, d, i) = toy2_dyn_equilibrium([0.3, -0.2], [300.0, 250.0, 350.0, 320.0]);
    let p = Point::new(Chart::NONE, d.clone(), i.clone());
    let t = tangent(&m, &p).unwrap();
    let cg = |ii: &DVector<f64>| {
        let dd = resolve(&m, &d, ii);
        compliance(
            &m,
            &tangent(&m, &Point::new(Chart::NONE, dd, ii.clone())).unwrap(),
        )
    };
    for (k, h_fd, h) in [
        (2, 1e-1, 2e-3),
        (4, 1e-1, 2e-3),
        (6, 1e-4, 6e-6),
        (7, 1e-4, 6e-6),
    ] {
        let an = compliance_derivative(&m, &p, &t, k, h, Stencil::Central).unwrap();
        let mut ip = i.clone();
        ip[k] += h_fd;
        let mut im = i.clone();
        im[k] -= h_fd;
        let fd = (cg(&ip) - cg(&im)) / (2.0 * h_fd);
        let rel = (&an - &fd).norm() / fd.norm();
        assert!(rel < 1e-6, "k = {k}: {an} vs {fd} ({rel})");
        for st in [Stencil::Forward, Stencil::Backward] {
            let one = compliance_derivative(&m, &p, &t, k, h, st).unwrap();
            let rel = (&one - &fd).norm() / fd.norm();
            assert!(rel < 1e-6, "k = {k}, {st:?}: {one} vs {fd} ({rel})");
        }
        assert!(fd.norm() > 0.0);
    }
}
