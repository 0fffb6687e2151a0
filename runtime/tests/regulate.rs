//! Outer loop (compliance regulation) tests on the toy models.

mod common;

use std::cell::Cell;

use common::{Toy1, Toy2, Toy2Dyn};
use graspc_runtime::{Chart, ModelAllocator, ModelPoint};
use graspc_runtime::{
    ConfigEntry, ConfigTarget, Dims, GraspModel, InnerOptions, OuterStop, Point, RegulateOptions,
    RuntimeError, Vary, compliance, regulate, solve_equilibrium, tangent,
};
use nalgebra::{DMatrix, DVector, DefaultAllocator, Dyn, OMatrix, OVector};

type Toy1C = Toy1;

/// Equilibrium and compliance of a Dyn model at φ_i.
fn equilibrium<M: GraspModel<D = Dyn, I = Dyn, U = Dyn>>(
    m: &M,
    phi_i: &[f64],
) -> (DVector<f64>, DMatrix<f64>) {
    let mut d = DVector::zeros(m.dims().n_d());
    m.initial_phi_d(&mut d);
    let mut p = Point::new(Chart::default(), d, DVector::from_column_slice(phi_i));
    let rep = solve_equilibrium(m, &mut p, &InnerOptions::default()).unwrap();
    assert!(rep.converged(), "{rep:?}");
    let c = compliance(m, &tangent(m, &p).unwrap());
    (p.phi_d, c)
}

fn toy2_phi_i(kq: [f64; 4], sigma: [f64; 2]) -> Vec<f64> {
    let mut v = vec![0.0; 8];
    v[2..6].copy_from_slice(&kq);
    v[6..8].copy_from_slice(&sigma);
    v
}

fn start_phi_d<M: GraspModel>(m: &M) -> Vec<f64>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let mut d = OVector::<f64, M::D>::zeros_generic(m.dim_d(), nalgebra::U1);
    m.initial_phi_d(&mut d);
    d.as_slice().to_vec()
}

/// Records the range of every φ_i entry the solvers ever evaluate the model at.
struct Spy<'a, M> {
    inner: &'a M,
    lo: [Cell<f64>; 8],
    hi: [Cell<f64>; 8],
}

impl<'a, M> Spy<'a, M> {
    fn new(inner: &'a M) -> Self {
        Spy {
            inner,
            lo: std::array::from_fn(|_| Cell::new(f64::INFINITY)),
            hi: std::array::from_fn(|_| Cell::new(f64::NEG_INFINITY)),
        }
    }
    fn see(&self, i: &[f64]) {
        for (k, &v) in i.iter().enumerate().take(8) {
            self.lo[k].set(self.lo[k].get().min(v));
            self.hi[k].set(self.hi[k].get().max(v));
        }
    }
}

impl<M: GraspModel> GraspModel for Spy<'_, M> {
    type D = M::D;
    type I = M::I;
    type U = M::U;
    fn name(&self) -> &str {
        self.inner.name()
    }
    fn dims(&self) -> Dims {
        self.inner.dims()
    }
    fn dim_d(&self) -> M::D {
        self.inner.dim_d()
    }
    fn dim_i(&self) -> M::I {
        self.inner.dim_i()
    }
    fn dim_u(&self) -> M::U {
        self.inner.dim_u()
    }
    fn residual(
        &self,
        chart: &Chart,
        d: &OVector<f64, M::D>,
        i: &OVector<f64, M::I>,
        out: &mut OVector<f64, M::D>,
    ) where
        DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
    {
        self.see(i.as_slice());
        self.inner.residual(chart, d, i, out)
    }
    fn jacobians(
        &self,
        chart: &Chart,
        d: &OVector<f64, M::D>,
        i: &OVector<f64, M::I>,
        jd: &mut OMatrix<f64, M::D, M::D>,
        ji: &mut OMatrix<f64, M::D, M::I>,
    ) where
        DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
    {
        self.see(i.as_slice());
        self.inner.jacobians(chart, d, i, jd, ji)
    }
    fn residual_scale(&self) -> &[f64] {
        self.inner.residual_scale()
    }
    fn variable_scale(&self) -> &[f64] {
        self.inner.variable_scale()
    }
    fn initial_phi_d(&self, out: &mut OVector<f64, M::D>)
    where
        DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
    {
        self.inner.initial_phi_d(out)
    }
    fn kq0(&self) -> &[f64] {
        self.inner.kq0()
    }
    fn kq_min(&self) -> &[f64] {
        self.inner.kq_min()
    }
    fn kq_max(&self) -> &[f64] {
        self.inner.kq_max()
    }
    fn sigma_bounds(&self) -> Option<(&[f64], &[f64])> {
        self.inner.sigma_bounds()
    }
    fn u_is_angle(&self) -> &[bool] {
        self.inner.u_is_angle()
    }
}

/// The point (φ_d0, φ_i0) of `m` a regulation starts from (no chart).
fn start<M: GraspModel>(m: &M, phi_d0: &[f64], phi_i0: &[f64]) -> ModelPoint<M>
where
    nalgebra::DefaultAllocator: graspc_runtime::ModelAllocator<M::D, M::I, M::U>,
{
    Point::from_slices(m, Chart::NONE, phi_d0, phi_i0).expect("the start's sizes")
}

#[test]
fn recovers_a_known_stiffness_toy1() {
    let m = common::Toy1Dyn::new();
    let (_, target) = equilibrium(&m, &[0.0, 450.0, 0.2]);
    let mc = Toy1C::new();
    let rep = regulate(
        &mc,
        &start(&mc, &[0.0; 5], &[0.0, 300.0, 0.2]),
        &target,
        Vary::Kq,
        None,
        &RegulateOptions::default(),
    )
    .unwrap();
    eprintln!(
        "{:?}: {} outer, {} inner, residual {:e}",
        rep.stop, rep.outer_iterations, rep.inner_iterations, rep.compliance_residual
    );
    assert!(rep.converged(), "{rep:?}");
    assert!((rep.phi_i[1] - 450.0).abs() < 1e-6, "{}", rep.phi_i[1]);
    assert!(rep.compliance_residual <= 1e-10);
    assert!(rep.outer_iterations < 30, "{rep:?}");
    // The same with Dyn dimensions.
    let rep_dyn = regulate(
        &m,
        &start(&m, &[0.0; 5], &[0.0, 300.0, 0.2]),
        &target,
        Vary::Kq,
        None,
        &RegulateOptions::default(),
    )
    .unwrap();
    assert!(rep_dyn.converged());
    assert_eq!(rep_dyn.outer_iterations, rep.outer_iterations);
    assert!((rep_dyn.phi_i[1] - rep.phi_i[1]).abs() < 1e-9);
}

#[test]
fn reaches_reachable_targets_toy2() {
    let md = Toy2Dyn::default();
    let m: Toy2 = Toy2::default();
    let d0 = start_phi_d(&m);
    let kstar = [350.0, 250.0, 320.0, 280.0];
    let sstar = [0.25, -0.1];
    let (dstar, target) = equilibrium(&md, &toy2_phi_i(kstar, sstar));

    // k_q only (4 parameters, 3 independent entries of C_g: any exact solution).
    let pi0 = toy2_phi_i([300.0; 4], sstar);
    let rep = regulate(
        &m,
        &start(&m, &d0, &pi0),
        &target,
        Vary::Kq,
        None,
        &RegulateOptions::default(),
    )
    .unwrap();
    eprintln!(
        "{:?}: {} outer, {} inner, residual {:e}",
        rep.stop, rep.outer_iterations, rep.inner_iterations, rep.compliance_residual
    );
    assert!(rep.converged(), "{rep:?}");
    assert!((&rep.compliance - &target).norm() <= 1e-9 * target.norm());
    assert_eq!(rep.phi_i[6], sstar[0]);
    // The returned state is an equilibrium with that compliance.
    let (_, c) = equilibrium(&md, rep.phi_i.as_slice());
    assert!((&c - &rep.compliance).norm() <= 1e-9 * c.norm());

    // σ only: 2 parameters, recovered.
    let pi0 = toy2_phi_i(kstar, [0.3, -0.2]);
    let rep = regulate(
        &m,
        &start(&m, &d0, &pi0),
        &target,
        Vary::Sigma,
        None,
        &RegulateOptions::default(),
    )
    .unwrap();
    eprintln!(
        "{:?}: {} outer, {} inner, residual {:e}",
        rep.stop, rep.outer_iterations, rep.inner_iterations, rep.compliance_residual
    );
    assert!(rep.converged(), "{rep:?}");
    assert!((rep.phi_i[6] - sstar[0]).abs() < 1e-6 && (rep.phi_i[7] - sstar[1]).abs() < 1e-6);

    // Both, with the configuration term (eq. 52) on q and f: recovers the generating state.
    let mut config = ConfigTarget::default();
    for idx in (2..6).chain(10..14) {
        let weight = if idx < 6 { 1e-2 } else { 1.0 };
        config.entries.push(ConfigEntry {
            index: idx,
            desired: dstar[idx],
            weight,
        });
    }
    let pi0 = toy2_phi_i([300.0; 4], [0.3, -0.2]);
    let rep = regulate(
        &m,
        &start(&m, &d0, &pi0),
        &target,
        Vary::Both,
        Some(&config),
        &RegulateOptions::default(),
    )
    .unwrap();
    eprintln!(
        "{:?}: {} outer, {} inner, residual {:e}",
        rep.stop, rep.outer_iterations, rep.inner_iterations, rep.compliance_residual
    );
    assert!(rep.converged(), "{rep:?}");
    for (k, ks) in kstar.iter().enumerate() {
        assert!((rep.phi_i[2 + k] - ks).abs() < 1e-4, "{}", rep.phi_i);
    }
    assert!((rep.phi_d.clone() - dstar).norm() < 1e-6);
    assert!(rep.config_residual <= 1e-8);
}

#[test]
fn unreachable_target_stops_on_bounds_never_leaving_them() {
    let md = Toy2Dyn::default();
    let m: Toy2 = Toy2::default();
    let sigma = [0.3, -0.2];
    let (_, c_stiff) = equilibrium(&md, &toy2_phi_i([400.0; 4], sigma));
    // Stiffer than the stiffest joints can give.
    let target = c_stiff * 0.6;
    let spy = Spy::new(&m);
    let rep = regulate(
        &spy,
        &start(&spy, &start_phi_d(&m), &toy2_phi_i([300.0; 4], sigma)),
        &target,
        Vary::Kq,
        None,
        &RegulateOptions::default(),
    )
    .unwrap();
    eprintln!(
        "{:?}: {} outer, {} inner, residual {:e}",
        rep.stop, rep.outer_iterations, rep.inner_iterations, rep.compliance_residual
    );
    assert_eq!(rep.stop, OuterStop::StationaryOnBounds, "{rep:?}");
    assert!(!rep.converged());
    assert_eq!(rep.active_bounds, vec![2, 3, 4, 5]);
    for k in 2..6 {
        assert_eq!(rep.phi_i[k], 400.0);
        assert!(
            spy.lo[k].get() >= 200.0 && spy.hi[k].get() <= 400.0,
            "k_q[{k}] left the box"
        );
    }
    assert!(rep.compliance_residual > 0.1);

    // Softer than the softest: every k_q on its lower bound.
    let (_, c_soft) = equilibrium(&md, &toy2_phi_i([200.0; 4], sigma));
    let target = c_soft * 1.5;
    let spy = Spy::new(&m);
    let rep = regulate(
        &spy,
        &start(&spy, &start_phi_d(&m), &toy2_phi_i([300.0; 4], sigma)),
        &target,
        Vary::Kq,
        None,
        &RegulateOptions::default(),
    )
    .unwrap();
    eprintln!(
        "{:?}: {} outer, {} inner, residual {:e}",
        rep.stop, rep.outer_iterations, rep.inner_iterations, rep.compliance_residual
    );
    assert_eq!(rep.stop, OuterStop::StationaryOnBounds, "{rep:?}");
    for k in 2..6 {
        assert_eq!(rep.phi_i[k], 200.0);
        assert!(spy.lo[k].get() >= 200.0 && spy.hi[k].get() <= 400.0);
    }
    // σ never moved.
    assert_eq!(spy.lo[6].get(), sigma[0]);
    assert_eq!(spy.hi[6].get(), sigma[0]);
}

#[test]
fn unreachable_target_inside_the_box_is_stationary() {
    // Toy1 without load and with a = 0: q = σ and C_g(σ) = 1/k_c + J(σ)²/k, J =
    // L cos(q0 + σ), has its maximum inside the box at σ = −q0; a target above it is
    // unreachable and the best σ is that maximum.
    let mut md = common::Toy1Dyn::new();
    md.a = 0.0;
    let mut mc = Toy1C::new();
    mc.a = 0.0;
    let c_of = |s: f64| equilibrium(&md, &[0.0, 300.0, s]).1[(0, 0)];
    let (mut s_best, mut c_best) = (0.0, f64::MIN);
    for k in -100..=100 {
        let s = k as f64 / 100.0;
        let c = c_of(s);
        if c > c_best {
            (s_best, c_best) = (s, c);
        }
    }
    assert!(
        s_best.abs() < 0.9,
        "the maximum must be inside the box: {s_best}"
    );
    let target = DMatrix::from_element(1, 1, 1.05 * c_best);
    let rep = regulate(
        &mc,
        &start(&mc, &[0.0; 5], &[0.0, 300.0, 0.2]),
        &target,
        Vary::Sigma,
        None,
        &RegulateOptions::default(),
    )
    .unwrap();
    eprintln!(
        "{:?}: {} outer, {} inner, residual {:e}",
        rep.stop, rep.outer_iterations, rep.inner_iterations, rep.compliance_residual
    );
    assert_eq!(rep.stop, OuterStop::Stationary, "{rep:?}");
    assert!(rep.active_bounds.is_empty());
    assert!(
        (rep.phi_i[2] - s_best).abs() < 0.01,
        "{} vs {s_best}",
        rep.phi_i[2]
    );
    assert!((rep.phi_i[2] + mc.q0).abs() < 1e-6, "{}", rep.phi_i[2]);
    assert!(rep.compliance[(0, 0)] >= c_best * (1.0 - 1e-9));
    assert!(rep.stationarity <= 1e-8);
}

#[test]
fn inner_failure_at_the_start_is_reported() {
    let m: Toy2 = Toy2::default();
    let (_, target) = equilibrium(&Toy2Dyn::default(), &toy2_phi_i([300.0; 4], [0.0, 0.0]));
    let opts = RegulateOptions {
        inner: InnerOptions {
            max_iter: 1,
            ..Default::default()
        },
        ..Default::default()
    };
    let rep = regulate(
        &m,
        &start(&m, &start_phi_d(&m), &toy2_phi_i([300.0; 4], [0.8, 0.6])),
        &target,
        Vary::Kq,
        None,
        &opts,
    )
    .unwrap();
    eprintln!(
        "{:?}: {} outer, {} inner, residual {:e}",
        rep.stop, rep.outer_iterations, rep.inner_iterations, rep.compliance_residual
    );
    assert_eq!(rep.stop, OuterStop::InnerFailure);
    assert_eq!(rep.outer_iterations, 0);
    assert!(!rep.converged());
}

#[test]
fn invalid_inputs_are_errors() {
    let m: Toy2 = Toy2::default();
    let d0 = start_phi_d(&m);
    let (_, target) = equilibrium(&Toy2Dyn::default(), &toy2_phi_i([300.0; 4], [0.0, 0.0]));
    let o = RegulateOptions::default();
    let e = regulate(
        &m,
        &start(&m, &d0, &toy2_phi_i([450.0; 4], [0.0; 2])),
        &target,
        Vary::Kq,
        None,
        &o,
    );
    assert!(
        matches!(e, Err(RuntimeError::OutOfBounds { index: 2, .. })),
        "{e:?}"
    );
    let e = regulate(
        &m,
        &start(&m, &d0, &toy2_phi_i([300.0; 4], [0.0; 2])),
        &DMatrix::zeros(2, 2),
        Vary::Kq,
        None,
        &o,
    );
    assert!(
        matches!(e, Err(RuntimeError::InvalidTarget { .. })),
        "{e:?}"
    );
    let e = regulate(
        &m,
        &start(&m, &d0, &toy2_phi_i([300.0; 4], [0.0; 2])),
        &DMatrix::zeros(3, 3),
        Vary::Kq,
        None,
        &o,
    );
    assert!(
        matches!(e, Err(RuntimeError::DimensionMismatch { .. })),
        "{e:?}"
    );
    let bad = ConfigTarget {
        entries: vec![ConfigEntry {
            index: 16,
            desired: 0.0,
            weight: 1.0,
        }],
    };
    let e = regulate(
        &m,
        &start(&m, &d0, &toy2_phi_i([300.0; 4], [0.0; 2])),
        &target,
        Vary::Kq,
        Some(&bad),
        &o,
    );
    assert!(
        matches!(e, Err(RuntimeError::InvalidTarget { .. })),
        "{e:?}"
    );
}
