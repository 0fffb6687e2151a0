//! The outer loop's exact derivative dC_g/dp_k (p = k_q and σ entries) against the truth
//! it stands for: central differences of C_g at re-solved equilibria p ± h e_k, with a
//! tolerance derived from the difference's truncation and rounding errors; and the
//! generated directional derivative of Φ* against the interpreter's.
//!
//! The exact derivative (eqs. 33, 34, 36): with t_k = (−Φ_i e_k, e_k) the tangent of the
//! equilibrium manifold along p_k, dΦ_i/dp_k = Φ_d*⁻¹ (DΦ_i*[t_k] − DΦ_d*[t_k] Φ_i) and
//! dC_g/dp_k = −(dΦ_i/dp_k) on the rows of u and the columns of w; DΦ*[t_k] is the
//! generated `kernel_directional` (`GraspModel::jacobians_directional`).

use graspc::runtime::{Chart, GraspModel, InnerOptions, ModelAllocator, solve_equilibrium};
use nalgebra::{DMatrix, DefaultAllocator, OVector, U1};

/// Re-solved equilibrium from `start` at `phi_i` (the solver re-centres its chart).
fn solved<M: GraspModel>(
    m: &M,
    chart: &Chart,
    start: &OVector<f64, M::D>,
    phi_i: &OVector<f64, M::I>,
) -> (Chart, OVector<f64, M::D>)
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let mut p = graspc::runtime::Point::new(*chart, start.clone(), phi_i.clone());
    let rep = solve_equilibrium(m, &mut p, &InnerOptions::default()).expect("solve");
    assert!(rep.converged(), "{}: equilibrium: {rep:?}", m.name());
    (p.chart, p.phi_d)
}

/// C_g at the equilibrium re-solved at `phi_i` from (chart, phi_d).
fn compliance_at<M: GraspModel>(
    m: &M,
    chart: &Chart,
    phi_d: &OVector<f64, M::D>,
    phi_i: &OVector<f64, M::I>,
) -> DMatrix<f64>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let (c, d) = solved(m, chart, phi_d, phi_i);
    let t = graspc::runtime::tangent(m, &graspc::runtime::Point::new(c, d.clone(), phi_i.clone()))
        .expect("tangent");
    let cg = graspc::runtime::compliance(m, &t);
    DMatrix::from_fn(cg.nrows(), cg.ncols(), |r, k| cg[(r, k)])
}

fn max_abs(a: &DMatrix<f64>) -> f64 {
    a.iter().fold(0.0_f64, |s, x| s.max(x.abs()))
}

/// For every k_q and σ entry of the loaded state (k_q0, `sigma`): the exact dC_g/dp_k
/// against (C(p + h e_k) − C(p − h e_k)) / 2h at re-solved equilibria. Returns the largest
/// error relative to the largest entry of the derivative over all k.
fn check_model<M: GraspModel>(m: &M, sigma: &[f64]) -> f64
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let d = m.dims();
    let mut phi_d = OVector::<f64, M::D>::zeros_generic(m.dim_d(), U1);
    m.initial_phi_d(&mut phi_d);
    let mut phi_i = OVector::<f64, M::I>::zeros_generic(m.dim_i(), U1);
    let [_, k0, s0] = d.i_offsets();
    phi_i.as_mut_slice()[k0..s0].copy_from_slice(m.kq0());
    phi_i.as_mut_slice()[s0..].copy_from_slice(sigma);
    let mut chart = Chart::initial(m);
    // twice: the second solve starts at the equilibrium, so the state is re-centred
    for _ in 0..2 {
        (chart, phi_d) = solved(m, &chart, &phi_d, &phi_i);
    }
    let t = graspc::runtime::tangent(
        m,
        &graspc::runtime::Point::new(chart, phi_d.clone(), phi_i.clone()),
    )
    .expect("tangent");
    let c0 = compliance_at(m, &chart, &phi_d, &phi_i);
    // rounding noise of a re-solved C_g: the same point solved from a start displaced
    // along the tangent (a different path to the same equilibrium), at least 64 ε of C_g
    let eps_c = {
        let mut start = phi_d.clone();
        for r in 0..d.n_d() {
            start[r] -= 1e-3 * t.phi_i[(r, s0)];
        }
        let other = compliance_at(m, &chart, &start, &phi_i);
        max_abs(&(&other - &c0)).max(64.0 * f64::EPSILON * max_abs(&c0))
    };
    let mut worst = 0.0_f64;
    for idx in k0..d.n_i() {
        let an = graspc::runtime::compliance_derivative(
            m,
            &graspc::runtime::Point::new(chart, phi_d.clone(), phi_i.clone()),
            &t,
            idx, // unused: the compiled model's derivative is exact
            1.0,
            graspc::runtime::Stencil::Central,
        )
        .expect("derivative");
        let an = DMatrix::from_fn(an.nrows(), an.ncols(), |r, k| an[(r, k)]);
        // h: 1e-3 of the parameter's scale (k_q: its initial value, σ: 1 rad)
        let h = 1e-3 * if idx < s0 { phi_i[idx] } else { 1.0 };
        let fd = |h: f64| {
            let mut p = phi_i.clone();
            p[idx] += h;
            let up = compliance_at(m, &chart, &phi_d, &p);
            p[idx] -= 2.0 * h;
            let down = compliance_at(m, &chart, &phi_d, &p);
            (up - down) / (2.0 * h)
        };
        let (f1, f2) = (fd(h), fd(2.0 * h));
        // central differences: error = T h² + rounding ≤ ε_C / h. T h² is estimated from
        // the two steps (f2 − f1 = 3 T h² + rounding), so the error of f1 is at most
        // |f2 − f1| / 3 + (the rounding of f2 − f1, ≤ 1.5 ε_C / h) / 3 + ε_C / h; twice
        // that allows for the estimate's own error.
        let tol = 2.0 * (max_abs(&(&f2 - &f1)) / 3.0 + 1.5 * eps_c / h);
        let err = max_abs(&(&an - &f1));
        let name = m.variable_name(d.n_d() + idx).to_string();
        assert!(
            err <= tol,
            "{}: dC_g/d{name}: error {err:e} > tolerance {tol:e} (ε_C {eps_c:e}, h {h:e})\nexact {an}\nfd {f1}",
            m.name()
        );
        worst = worst.max(err / max_abs(&f1).max(f64::MIN_POSITIVE));
    }
    worst
}

#[test]
fn exact_compliance_derivative_matches_resolved_central_differences() {
    // loaded states: the paper's Fig. 3 σ on the gripper, moderate synergies elsewhere
    let rrr = check_model(&graspc::compiled::Rrr2d, &[-0.76, 0.21, 0.54]);
    let pinch = check_model(&graspc::compiled::Pinch3d, &[0.15, 0.05]);
    let dlr = check_model(&graspc::compiled::DlrHitIi, &[0.3]);
    eprintln!(
        "largest |exact − central difference| / max|dC_g/dp|: rrr2d {rrr:.2e}, pinch3d {pinch:.2e}, dlr_hit_ii {dlr:.2e}"
    );
}

/// The generated directional derivative equals the interpreter's (the same graph,
/// evaluated by tapes): a few ulps of the entries' magnitudes, 1e-12 relative to each
/// row's largest entry leaves room for the different operation order of the emitted
/// code (and, at the chart origin, for the generated body's like terms collected
/// after ω is replaced by 0, and its fused multiply-adds). Each model at a state with
/// the rotation coordinates ω ≠ 0 (`kernel_directional_general` for a spatial model)
/// and at the same state with ω = 0 (the body at the chart origin, where the outer loop
/// evaluates it).
#[test]
fn generated_directional_derivative_equals_the_interpreter() {
    for name in graspc::compiled::MODELS {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("models")
            .join(name);
        let im = graspc::interpreted::InterpretedModel::load(&dir).expect("loads");
        let checked = graspc::with_compiled_model!(*name, |m| {
            let d = m.dims();
            let (n_d, n_i) = (d.n_d(), d.n_i());
            let mut pd = nalgebra::OVector::<f64, _>::zeros_generic(m.dim_d(), nalgebra::U1);
            m.initial_phi_d(&mut pd);
            let mut pi = nalgebra::OVector::<f64, _>::zeros_generic(m.dim_i(), nalgebra::U1);
            let [_, k0, s0] = d.i_offsets();
            pi.as_mut_slice()[k0..s0].copy_from_slice(m.kq0());
            let chart = graspc::runtime::Chart::initial(&m);
            // a state away from the start and a direction with every entry non-zero
            for (k, x) in pd.iter_mut().enumerate() {
                *x += 0.01 * ((k as f64) * 0.7).sin();
            }
            for (k, x) in pi.iter_mut().enumerate().skip(s0) {
                *x += 0.1 * ((k as f64) * 1.3).cos();
            }
            let vd = pd.map_with_location(|k, _, _| ((k as f64) * 0.37).cos());
            let vi = pi.map_with_location(|k, _, _| ((k as f64) * 0.53).sin());
            let mut at_origin = pd;
            if d.n_u == 6 {
                assert!(pd.as_slice()[3..6].iter().all(|&w| w != 0.0), "ω ≠ 0 first");
                at_origin.as_mut_slice()[3..6].fill(0.0);
            }
            for pd in [pd, at_origin] {
                let mut a_d = nalgebra::OMatrix::<f64, _, _>::zeros_generic(m.dim_d(), m.dim_d());
                let mut a_i = nalgebra::OMatrix::<f64, _, _>::zeros_generic(m.dim_d(), m.dim_i());
                assert!(m.jacobians_directional(&chart, &pd, &pi, &vd, &vi, &mut a_d, &mut a_i));
                let dynamic = |v: &[f64]| nalgebra::DVector::from_column_slice(v);
                let (pd_x, pi_x) = (dynamic(pd.as_slice()), dynamic(pi.as_slice()));
                let (vd_x, vi_x) = (dynamic(vd.as_slice()), dynamic(vi.as_slice()));
                let mut b_d = nalgebra::DMatrix::zeros(n_d, n_d);
                let mut b_i = nalgebra::DMatrix::zeros(n_d, n_i);
                assert!(
                    im.jacobians_directional(
                        &chart, &pd_x, &pi_x, &vd_x, &vi_x, &mut b_d, &mut b_i
                    )
                );
                let (a_d, a_i) = (a_d.as_slice().to_vec(), a_i.as_slice().to_vec());
                let (b_d, b_i) = (b_d.as_slice().to_vec(), b_i.as_slice().to_vec());
                for (a, b, cols) in [(&a_d, &b_d, n_d), (&a_i, &b_i, n_i)] {
                    for r in 0..n_d {
                        let row = (0..cols).fold(0.0_f64, |s, c| s.max(b[c * n_d + r].abs()));
                        for c in 0..cols {
                            let (x, y) = (a[c * n_d + r], b[c * n_d + r]);
                            assert!(
                                (x - y).abs() <= 1e-12 * row,
                                "{name}: ({r}, {c}) at ω = {:?}: generated {x}, interpreter {y}",
                                &pd.as_slice()[3.min(n_d)..6.min(n_d)]
                            );
                        }
                    }
                }
            }
        });
        assert!(checked.is_some(), "{name} is compiled in");
    }
}
