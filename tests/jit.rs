//! The just-in-time path (docs/design.md, "The just-in-time path"): a model loaded from
//! its directory, compiled to machine code, evaluates what the compiled-in code and the
//! interpreter evaluate.
//!
//! Tolerance: 1e-12 of the largest entry of each output. The three implementations
//! evaluate one graph with the same operations and the same sine and cosine
//! ([`graspc::runtime::math::sin_cos_n`]) except where the interpreter uses std's (≤ 1 ulp
//! apart) and where a product and a sum are fused into one multiply-add (one rounding of
//! a product, 2⁻⁵³ relative, less). Such differences of a few ulps of the largest terms
//! accumulate over chains of at most a few hundred operations in these kernels, so
//! they stay below 1e-13 of the output's scale; 1e-12 leaves an order of magnitude and
//! still catches any wrong term (a wrong operation, operand or destination moves an
//! entry by its own size).

#[path = "common/cli.rs"]
mod cli;
mod common;

use cli::{placed_four_finger, tmp};
use common::{Rng, model_dir, random_chart, random_phi};
use graspc::InterpretedModel;
use graspc::runtime::{Chart, GraspModel};
use nalgebra::{DMatrix, DVector};

const TOL: f64 = 1e-12;

fn close(what: &str, a: &[f64], b: &[f64]) {
    assert_eq!(a.len(), b.len(), "{what}: lengths");
    let scale = b
        .iter()
        .fold(0.0f64, |m, x| m.max(x.abs()))
        .max(f64::MIN_POSITIVE);
    let (k, d) = a
        .iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .enumerate()
        .fold(
            (0, 0.0f64),
            |best, (k, d)| if d > best.1 { (k, d) } else { best },
        );
    assert!(
        a.iter().all(|x| x.is_finite()) && d <= TOL * scale,
        "{what}: entry {k} differs by {d:e} (scale {scale:e}): {} vs {}",
        a[k],
        b[k]
    );
}

/// E, Φ_d*, Φ_i* (through `evaluate`, storage zeroed first) and DΦ*[v] of `m` at a
/// state; for a comparison between models of one graph.
type Eval = (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>);

fn eval_dyn(m: &InterpretedModel, chart: &Chart, pd: &[f64], pi: &[f64], v: &[f64]) -> Eval {
    let (nd, ni) = (pd.len(), pi.len());
    let (pd, pi) = (
        DVector::from_column_slice(pd),
        DVector::from_column_slice(pi),
    );
    let mut e = DVector::zeros(nd);
    let (mut jd, mut ji) = (DMatrix::zeros(nd, nd), DMatrix::zeros(nd, ni));
    m.evaluate(chart, &pd, &pi, &mut e, Some((&mut jd, &mut ji)));
    let (vd, vi) = (
        DVector::from_column_slice(&v[..nd]),
        DVector::from_column_slice(&v[nd..]),
    );
    let (mut dd, mut di) = (DMatrix::zeros(nd, nd), DMatrix::zeros(nd, ni));
    assert!(m.jacobians_directional(chart, &pd, &pi, &vd, &vi, &mut dd, &mut di));
    (
        e.as_slice().to_vec(),
        jd.as_slice().to_vec(),
        ji.as_slice().to_vec(),
        dd.as_slice().to_vec(),
        di.as_slice().to_vec(),
    )
}

fn eval_compiled<M: GraspModel>(m: &M, chart: &Chart, pd: &[f64], pi: &[f64], v: &[f64]) -> Eval
where
    nalgebra::DefaultAllocator: graspc::runtime::ModelAllocator<M::D, M::I, M::U>,
{
    use nalgebra::{OMatrix, OVector, U1};
    let (d, i) = (m.dim_d(), m.dim_i());
    let pd = OVector::<f64, M::D>::from_column_slice_generic(d, U1, pd);
    let pi = OVector::<f64, M::I>::from_column_slice_generic(i, U1, pi);
    let mut e = OVector::<f64, M::D>::zeros_generic(d, U1);
    let mut jd = OMatrix::<f64, M::D, M::D>::zeros_generic(d, d);
    let mut ji = OMatrix::<f64, M::D, M::I>::zeros_generic(d, i);
    m.evaluate(chart, &pd, &pi, &mut e, Some((&mut jd, &mut ji)));
    let nd = nalgebra::Dim::value(&d);
    let vd = OVector::<f64, M::D>::from_column_slice_generic(d, U1, &v[..nd]);
    let vi = OVector::<f64, M::I>::from_column_slice_generic(i, U1, &v[nd..]);
    let mut dd = OMatrix::<f64, M::D, M::D>::zeros_generic(d, d);
    let mut di = OMatrix::<f64, M::D, M::I>::zeros_generic(d, i);
    assert!(m.jacobians_directional(chart, &pd, &pi, &vd, &vi, &mut dd, &mut di));
    (
        e.as_slice().to_vec(),
        jd.as_slice().to_vec(),
        ji.as_slice().to_vec(),
        dd.as_slice().to_vec(),
        di.as_slice().to_vec(),
    )
}

fn compare(what: &str, a: &Eval, b: &Eval) {
    close(&format!("{what}: E"), &a.0, &b.0);
    close(&format!("{what}: Φ_d*"), &a.1, &b.1);
    close(&format!("{what}: Φ_i*"), &a.2, &b.2);
    close(&format!("{what}: DΦ_d*[v]"), &a.3, &b.3);
    close(&format!("{what}: DΦ_i*[v]"), &a.4, &b.4);
}

/// Random states (away from the chart origin) and, for spatial models, the same with
/// ω = 0 (the origin copies of the kernels); a direction v of φ for the derivative.
fn states(sys: &graspc::codegen::GraspSystem, seed: u64) -> Vec<(Vec<f64>, Vec<f64>, Vec<f64>)> {
    let mut rng = Rng::new(seed);
    let mut out = Vec::new();
    for _ in 0..6 {
        let phi = random_phi(sys, &mut rng);
        let chart = random_chart(sys, &mut rng);
        let v: Vec<f64> = (0..phi.len()).map(|_| rng.sym(1.0)).collect();
        let mut at_origin = phi.clone();
        if let Some(o) = &sys.at_origin {
            for &k in &o.omega {
                at_origin[k] = 0.0;
            }
            out.push((at_origin, chart.clone(), v.clone()));
        }
        out.push((phi, chart, v));
    }
    out
}

/// The chart of the parameters `params` ([`random_chart`]: R_ref row-major for spatial
/// models, then the unilateral states).
fn chart_of(m: &InterpretedModel, params: &[f64]) -> Chart {
    let sys = &m.interpreted().system;
    let rot = sys.rotation_chart_len();
    let start = Chart::initial(m);
    let mut c = if rot > 0 {
        let p = &params[..9];
        Chart::from_rotation([[p[0], p[1], p[2]], [p[3], p[4], p[5]], [p[6], p[7], p[8]]])
            .expect("a rotation")
            .with_unilateral_of(&start)
    } else {
        start
    };
    for j in 0..sys.unilateral.len() {
        c.set_closed(j, params[rot + j] != 0.0);
    }
    assert_eq!(c.as_slice(), params, "the chart carries the parameters");
    c
}

/// Every shipped model, loaded by directory (the compiled-in code bypassed) and
/// compiled by the JIT, equals the compiled-in kernel, fused kernel at the chart origin
/// and directional derivative included.
#[test]
fn every_shipped_model_by_directory_equals_its_compiled_kernel() {
    macro_rules! check {
        ($name:literal, $ty:ident) => {{
            let dir = model_dir($name);
            let jit = InterpretedModel::load(&dir)
                .expect("loads")
                .with_jit()
                .expect("the JIT compiles it");
            assert_eq!(jit.evaluation(), graspc::api::Evaluation::Jit);
            let compiled = graspc::compiled::$ty;
            let sys = &jit.interpreted().system;
            let nd = sys.sizes.n_d();
            for (k, (phi, params, v)) in states(sys, 31).into_iter().enumerate() {
                let chart = chart_of(&jit, &params);
                let (pd, pi) = phi.split_at(nd);
                let a = eval_dyn(&jit, &chart, pd, pi, &v);
                let b = eval_compiled(&compiled, &chart, pd, pi, &v);
                compare(&format!("{} state {k}", $name), &a, &b);
            }
        }};
    }
    check!("rrr2d", Rrr2d);
    check!("rrr2d_palm", Rrr2dPalm);
    check!("pinch3d", Pinch3d);
    check!("dlr_hit_ii", DlrHitIi);
}

/// A hand the project does not ship (the four-finger test hand, placed on a ball):
/// the JIT against the interpreter, the reference it replaces, at random states; and
/// an argument of a sine outside the inline range (|x| ≥ 10⁵: the copy that calls the
/// runtime's) still agrees.
#[test]
fn a_users_hand_through_the_jit_equals_the_interpreter() {
    let dir = placed_four_finger(&tmp("jit", "four"));
    let interp = InterpretedModel::load(&dir).expect("the placed hand loads");
    let jit = InterpretedModel::load(&dir)
        .expect("the placed hand loads")
        .with_jit()
        .expect("the JIT compiles it");
    let sys = &interp.interpreted().system;
    let nd = sys.sizes.n_d();
    let mut all = states(sys, 7);
    // far arguments: a joint angle of 2·10⁵ rad (σ too, through the synergy)
    let (mut far, params, v) = all[0].clone();
    let q = graspc::runtime::Part::Q.phi_index(&sys.sizes, 0);
    far[q] = 2.0e5;
    all.push((far, params, v));
    for (k, (phi, params, v)) in all.into_iter().enumerate() {
        let chart = chart_of(&interp, &params);
        let (pd, pi) = phi.split_at(nd);
        let a = eval_dyn(&jit, &chart, pd, pi, &v);
        let b = eval_dyn(&interp, &chart, pd, pi, &v);
        compare(&format!("four-finger state {k}"), &a, &b);
    }
}

/// The compiled kernels are cached by the tapes' hash: the same model again is a cache
/// hit (the same code), another model is not.
#[test]
fn compiled_kernels_are_cached_by_their_tapes_hash() {
    use graspc::jit::GraspKernels;
    let a = InterpretedModel::load(&model_dir("rrr2d")).expect("loads");
    let b = InterpretedModel::load(&model_dir("rrr2d")).expect("loads");
    let c = InterpretedModel::load(&model_dir("rrr2d_palm")).expect("loads");
    let (ka, _) = GraspKernels::for_model(a.interpreted()).expect("compiles");
    let (kb, hit) = GraspKernels::for_model(b.interpreted()).expect("compiles");
    assert!(hit, "the same tapes again come from the cache");
    assert!(std::sync::Arc::ptr_eq(&ka, &kb));
    let (kc, _) = GraspKernels::for_model(c.interpreted()).expect("compiles");
    assert_ne!(ka.hash(), kc.hash());
    assert!(!std::sync::Arc::ptr_eq(&ka, &kc));
}

/// A directory model through the facade runs the JIT and answers what the interpreter
/// answers.
#[test]
fn the_facade_runs_a_directory_model_through_the_jit() {
    let dir = placed_four_finger(&tmp("jit", "facade"));
    let interp = InterpretedModel::load(&dir).expect("loads");
    let jit = InterpretedModel::load(&dir)
        .expect("loads")
        .fastest(&mut |w| panic!("the JIT failed: {w}"));
    assert_eq!(jit.evaluation(), graspc::api::Evaluation::Jit);
    let inputs = graspc::api::Inputs::default();
    let a = graspc::api::compliance(&jit, jit.evaluation(), &inputs).expect("solves");
    let b = graspc::api::compliance(&interp, interp.evaluation(), &inputs).expect("solves");
    assert_eq!(a.evaluation, graspc::api::Evaluation::Jit);
    close("C_g", a.compliance.as_slice(), b.compliance.as_slice());
}
