//! The compiled CasADi C computes what graspc computes (so the benchmark compares equal
//! work): at the model's initial state with perturbed stiffness, CasADi's fused function
//! (and its three functions) give graspc's E, and Φ_d* and Φ_i* of the same Frobenius
//! norms (independent of the two storage orders); for spatial models also at the chart
//! origin ω = 0, where its fused function specialised there must agree as well. Tolerance:
//! 1e-9 relative, the CasADi cross-check's (both are IEEE double evaluations of the same
//! formulas; only rounding differs). Skipped with a message for a model whose C was not
//! found at build time, except under `GRASPC_REQUIRE_CASADI_C` (set by `scripts/test`,
//! which writes the C first), where that is a failure.

use graspc::runtime::GraspModel;

fn check<M: GraspModel>(m: &M, name: &str)
where
    nalgebra::DefaultAllocator: graspc::runtime::ModelAllocator<M::D, M::I, M::U>,
{
    let Some((mut three, mut fused)) = graspc_bench::model(name) else {
        // scripts/test writes the C first and requires it; elsewhere say so loudly
        assert!(
            std::env::var_os("GRASPC_REQUIRE_CASADI_C").is_none(),
            "CasADi C for `{name}` not found at build time (GRASPC_REQUIRE_CASADI_C is set)"
        );
        eprintln!("!!! CasADi C for `{name}` not found at build time: not checked");
        return;
    };
    let mut pd0 = nalgebra::OVector::<f64, M::D>::zeros_generic(m.dim_d(), nalgebra::U1);
    m.initial_phi_d(&mut pd0);
    let mut pd = pd0.as_slice().to_vec();
    // a state off equilibrium, so that E ≠ 0
    for (k, x) in pd.iter_mut().enumerate() {
        *x += 0.01 * m.variable_scale()[k] * ((k % 7) as f64 - 3.0);
    }
    check_at(m, name, &mut three, &mut fused, &pd);
    // the chart origin ω = 0 of a spatial model, where the kernel is specialised (and
    // where the benchmark evaluates both sides): CasADi's general fused function and its
    // fused function specialised there must both give graspc's values
    if m.chart_len() > 0 {
        pd[3..6].fill(0.0);
    }
    check_at(m, name, &mut three, &mut fused, &pd);
    let mut origin = graspc_bench::fused_at_origin(name).expect("found with the others");
    check_at(m, name, &mut three, &mut origin, &pd);
}

fn check_at<M: GraspModel>(
    m: &M,
    name: &str,
    three: &mut [graspc_bench::Function],
    fused: &mut graspc_bench::Function,
    pd: &[f64],
) where
    nalgebra::DefaultAllocator: graspc::runtime::ModelAllocator<M::D, M::I, M::U>,
{
    let d = m.dims();
    let mut pi = vec![0.0; d.n_i()];
    let [_, k0, s0] = d.i_offsets();
    for (k, kq) in m.kq0().iter().enumerate() {
        pi[k0 + k] = kq * (1.0 + 0.1 * k as f64);
    }
    pi[s0] = 0.1;
    let chart = graspc::runtime::Chart::initial(m);
    let ch = chart.as_slice();
    let (dim_d, dim_i) = (m.dim_d(), m.dim_i());
    let mut e = nalgebra::OVector::<f64, M::D>::zeros_generic(dim_d, nalgebra::U1);
    let mut jd = nalgebra::OMatrix::<f64, M::D, M::D>::zeros_generic(dim_d, dim_d);
    let mut ji = nalgebra::OMatrix::<f64, M::D, M::I>::zeros_generic(dim_d, dim_i);
    let pd_v = nalgebra::OVector::<f64, M::D>::from_column_slice_generic(dim_d, nalgebra::U1, pd);
    let pi_v = nalgebra::OVector::<f64, M::I>::from_column_slice_generic(dim_i, nalgebra::U1, &pi);
    m.evaluate(&chart, &pd_v, &pi_v, &mut e, Some((&mut jd, &mut ji)));
    let (e, jd, ji) = (
        e.as_slice().to_vec(),
        jd.as_slice().to_vec(),
        ji.as_slice().to_vec(),
    );
    fused.call(pd, &pi, ch);
    for f in three.iter_mut() {
        f.call(pd, &pi, ch);
    }
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs().max(1.0);
    let out = fused.outputs();
    for (k, (a, b)) in out[0].iter().zip(&e).enumerate() {
        assert!(
            rel(*a, *b) <= 1e-9,
            "{name}: E[{k}] CasADi {a} vs graspc {b}"
        );
        let c = three[0].outputs()[0][k];
        assert!(
            rel(c, *b) <= 1e-9,
            "{name}: E[{k}] CasADi (3 functions) {c} vs graspc {b}"
        );
    }
    let sq = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>();
    for (what, ours, theirs, sep) in [
        ("Φ_d*", &jd, &out[1], &three[1].outputs()[0]),
        ("Φ_i*", &ji, &out[2], &three[2].outputs()[0]),
    ] {
        let (a, b, c) = (sq(theirs).sqrt(), sq(ours).sqrt(), sq(sep).sqrt());
        assert!(
            rel(a, b) <= 1e-9,
            "{name}: ‖{what}‖ CasADi {a} vs graspc {b}"
        );
        assert!(
            rel(c, b) <= 1e-9,
            "{name}: ‖{what}‖ CasADi (3 functions) {c} vs graspc {b}"
        );
        eprintln!(
            "{name}: {what} non-zeros: graspc {}, CasADi {}",
            ours.iter().filter(|x| **x != 0.0).count(),
            theirs.len()
        );
    }
}

#[test]
fn casadi_c_computes_what_graspc_computes() {
    check(&graspc::compiled::Rrr2d, "rrr2d");
    check(&graspc::compiled::Pinch3d, "pinch3d");
    check(&graspc::compiled::DlrHitIi, "dlr_hit_ii");
}
