//! Speed of the hot path: the generated code against the interpreter evaluating the same
//! graph (the baseline, in the same run), and the solver steps on compiled models.
//!
//! `cargo bench --bench eval`; criterion reports each time, and the ratio
//! interpreted / generated is the speed-up the code generation buys. The solver steps
//! run with the dense LU of Φ_d* and with its block elimination in the same run (the
//! default factorisation is the faster one), and both factorise the same scaled Φ_d*.
//! The group `regulation` times full regulations (Algorithm 1) on a workspace built once.

use criterion::{Criterion, criterion_group, criterion_main};
use graspc::runtime::{Factorisation, GraspModel, InnerOptions, Lu, TangentOptions};
use std::hint::black_box;

fn bench_model<
    M: GraspModel<D = nalgebra::Const<ND>, I = nalgebra::Const<NI>, U = nalgebra::Const<NU>>,
    const ND: usize,
    const NI: usize,
    const NU: usize,
>(
    c: &mut Criterion,
    m: &M,
    name: &str,
    sigma0: f64,
) {
    let interp = graspc::InterpretedModel::load(
        &std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("models")
            .join(name),
    )
    .expect("shipped model");
    let d = m.dims();
    let mut phi_d = nalgebra::SVector::<f64, ND>::zeros();
    let mut phi_i = nalgebra::SVector::<f64, NI>::zeros();
    m.initial_phi_d(&mut phi_d);
    let [_, k0, s0] = d.i_offsets();
    phi_i.as_mut_slice()[k0..s0].copy_from_slice(m.kq0());
    phi_i[s0] = sigma0;
    let start = phi_d;
    let chart0 = graspc::runtime::Chart::initial(m);
    let mut point = graspc::runtime::Point::new(chart0, phi_d, phi_i);
    graspc::runtime::solve_equilibrium(m, &mut point, &InnerOptions::default()).expect("solve");
    let (chart, phi_d) = (point.chart, point.phi_d);
    let mut r = nalgebra::SVector::<f64, ND>::zeros();
    let mut jd = nalgebra::SMatrix::<f64, ND, ND>::zeros();
    let mut ji = nalgebra::SMatrix::<f64, ND, NI>::zeros();
    let mut g = c.benchmark_group(name);
    g.bench_function("E + Φ* generated", |b| {
        b.iter(|| {
            m.residual(&chart, black_box(&phi_d), &phi_i, &mut r);
            m.jacobians(&chart, black_box(&phi_d), &phi_i, &mut jd, &mut ji);
        })
    });
    let (phi_d_dyn, phi_i_dyn) = (
        nalgebra::DVector::from_column_slice(phi_d.as_slice()),
        nalgebra::DVector::from_column_slice(phi_i.as_slice()),
    );
    let mut r_dyn = nalgebra::DVector::zeros(ND);
    let mut jd_dyn = nalgebra::DMatrix::zeros(ND, ND);
    let mut ji_dyn = nalgebra::DMatrix::zeros(ND, NI);
    g.bench_function("E + Φ* interpreted (baseline)", |b| {
        b.iter(|| {
            interp.residual(&chart, black_box(&phi_d_dyn), &phi_i_dyn, &mut r_dyn);
            interp.jacobians(
                &chart,
                black_box(&phi_d_dyn),
                &phi_i_dyn,
                &mut jd_dyn,
                &mut ji_dyn,
            );
        })
    });
    for (how, label) in [
        (Factorisation::Dense, "dense LU"),
        (Factorisation::Block, "block elimination"),
    ] {
        let inner = InnerOptions {
            factorisation: how,
            ..InnerOptions::default()
        };
        g.bench_function(format!("equilibrium solve from the start, {label}"), |b| {
            b.iter(|| {
                let mut p = graspc::runtime::Point::new(chart0, start, *black_box(&phi_i));
                graspc::runtime::solve_equilibrium(m, &mut p, &inner).expect("solve")
            })
        });
        let topts = TangentOptions {
            factorisation: how,
            ..TangentOptions::default()
        };
        let t = graspc::runtime::tangent_with(m, &point, &topts).expect("tangent");
        assert_eq!(
            t.factorisation, how,
            "{name}: the factorisation asked for ran"
        );
        g.bench_function(format!("tangent + C_g, {label}"), |b| {
            b.iter(|| {
                let t =
                    graspc::runtime::tangent_with(m, black_box(&point), &topts).expect("tangent");
                graspc::runtime::compliance(m, &t)
            })
        });
    }
    // the same scaled Φ_d* (W_e^{1/2} Φ_d* S_v at the equilibrium) factorised both ways:
    // the factorisation alone, and with the condition estimate and the n_i solves of the
    // canonical form (eq. 33) as the tangent does them
    let mut a = nalgebra::SMatrix::<f64, ND, ND>::zeros();
    let mut ai = nalgebra::SMatrix::<f64, ND, NI>::zeros();
    m.jacobians(&chart, &phi_d, &phi_i, &mut a, &mut ai);
    let (rs, vs) = (m.residual_scale(), m.variable_scale());
    for c in 0..ND {
        for r in 0..ND {
            a[(r, c)] *= vs[c] / rs[r];
        }
    }
    for (how, label) in [
        (Factorisation::Dense, "dense LU"),
        (Factorisation::Block, "block elimination"),
    ] {
        assert_eq!(Lu::phi_d(a, &d, how).factorisation(), how);
        g.bench_function(format!("Φ_d* factorisation, {label}"), |b| {
            b.iter(|| Lu::phi_d(black_box(a), &d, how))
        });
        g.bench_function(
            format!("Φ_d* factorisation + rcond + n_i solves, {label}"),
            |b| {
                b.iter(|| {
                    let lu = Lu::phi_d(black_box(a), &d, how);
                    let mut z = [0.0; ND];
                    let rcond = lu.rcond(&mut z);
                    let mut x = ai;
                    for col in x.as_mut_slice().chunks_exact_mut(ND) {
                        lu.solve_in_place(col);
                    }
                    (rcond, x)
                })
            },
        );
    }
    g.finish();
}

/// A full regulation (Algorithm 1) on a workspace built once (`RegulateWorkspace::run`,
/// no allocation for a compiled model), from the model's start, towards `target`.
fn bench_regulation<M: GraspModel>(
    c: &mut Criterion,
    m: &M,
    label: &str,
    target: &[f64],
    vary: graspc::runtime::Vary,
    sigma0: f64,
    opts: &graspc::runtime::RegulateOptions,
) where
    nalgebra::DefaultAllocator: graspc::runtime::ModelAllocator<M::D, M::I, M::U>,
{
    let d = m.dims();
    let mut phi_d = nalgebra::OVector::<f64, M::D>::zeros_generic(m.dim_d(), nalgebra::U1);
    m.initial_phi_d(&mut phi_d);
    let mut phi_i = vec![0.0; d.n_i()];
    let [_, k0, s0] = d.i_offsets();
    phi_i[k0..s0].copy_from_slice(m.kq0());
    phi_i[s0] = sigma0;
    let start = graspc::runtime::Point::from_slices(
        m,
        graspc::runtime::Chart::initial(m),
        phi_d.as_slice(),
        &phi_i,
    )
    .expect("start");
    let mut ws = graspc::runtime::RegulateWorkspace::new(m, vary, 0, opts).expect("workspace");
    let s = ws.run(m, &start, target, &[]).expect("regulation");
    assert!(s.stop.converged(), "{label}: {:?}", s.stop);
    let mut g = c.benchmark_group("regulation");
    g.sample_size(10);
    g.bench_function(
        format!("{label} ({} outer iterations)", s.outer_iterations),
        |b| {
            b.iter(|| {
                ws.run(m, black_box(&start), target, &[])
                    .expect("regulation")
                    .outer_iterations
            })
        },
    );
    g.finish();
}

/// C_g (column-major) of a compiled model at its start with every k_q scaled by `scale`.
fn compliance_at<M: GraspModel>(m: &M, scale: f64, sigma0: f64) -> Vec<f64>
where
    nalgebra::DefaultAllocator: graspc::runtime::ModelAllocator<M::D, M::I, M::U>,
{
    let d = m.dims();
    let mut phi_d = nalgebra::OVector::<f64, M::D>::zeros_generic(m.dim_d(), nalgebra::U1);
    m.initial_phi_d(&mut phi_d);
    let mut phi_i = nalgebra::OVector::<f64, M::I>::zeros_generic(m.dim_i(), nalgebra::U1);
    let [_, k0, s0] = d.i_offsets();
    for (x, k) in phi_i.as_mut_slice()[k0..s0].iter_mut().zip(m.kq0()) {
        *x = scale * k;
    }
    phi_i[s0] = sigma0;
    let mut point = graspc::runtime::Point::new(graspc::runtime::Chart::initial(m), phi_d, phi_i);
    graspc::runtime::solve_equilibrium(m, &mut point, &InnerOptions::default()).expect("solve");
    let t = graspc::runtime::tangent(m, &point).expect("tangent");
    graspc::runtime::compliance(m, &t).as_slice().to_vec()
}

fn benches(c: &mut Criterion) {
    use graspc::runtime::Vary;
    // the paper's Sec. VI-C: k_q and σ of the 2-RRR gripper towards Fig. 3's C_g (45)
    // ([C11, C22, C33, C12, C13, C23] = [56.15, 3.64, 0.03, 0, 1.07, 0]), column-major
    let c45 = [56.15, 0.0, 1.07, 0.0, 3.64, 0.0, 1.07, 0.0, 0.03];
    bench_regulation(
        c,
        &graspc::compiled::Rrr2d,
        "rrr2d, VI-C: k_q and σ towards (45)",
        &c45,
        Vary::Both,
        0.0,
        &Default::default(),
    );
    // the same with W_c = I (the paper's weights), with and without the step's curvature
    // predicted before its trial (the previous step: the correction after a missed trial)
    let identity = graspc::runtime::RegulateOptions {
        compliance_weights: Some(vec![1.0; 9]),
        ..Default::default()
    };
    for (label, curvature) in [
        ("rrr2d, VI-C, W_c = I", true),
        (
            "rrr2d, VI-C, W_c = I, correction after the trial only",
            false,
        ),
    ] {
        let opts = graspc::runtime::RegulateOptions {
            curvature,
            ..identity.clone()
        };
        bench_regulation(
            c,
            &graspc::compiled::Rrr2d,
            label,
            &c45,
            Vary::Both,
            0.0,
            &opts,
        );
    }
    // the spatial models: k_q towards the compliance of 1.2 k_q0 (reachable)
    let t = compliance_at(&graspc::compiled::Pinch3d, 1.2, 0.1);
    bench_regulation(
        c,
        &graspc::compiled::Pinch3d,
        "pinch3d: k_q towards C_g at 1.2 k_q0",
        &t,
        Vary::Kq,
        0.1,
        &Default::default(),
    );
    let t = compliance_at(&graspc::compiled::DlrHitIi, 1.2, 0.3);
    bench_regulation(
        c,
        &graspc::compiled::DlrHitIi,
        "dlr_hit_ii: k_q towards C_g at 1.2 k_q0",
        &t,
        Vary::Kq,
        0.3,
        &Default::default(),
    );
    bench_model(c, &graspc::compiled::Rrr2d, "rrr2d", -0.3);
    bench_model(c, &graspc::compiled::Pinch3d, "pinch3d", 0.1);
    bench_model(c, &graspc::compiled::DlrHitIi, "dlr_hit_ii", 0.3);
    bench_model(c, &graspc::compiled::Rrr2dPalm, "rrr2d_palm", 0.0);
}

criterion_group!(eval, benches);
criterion_main!(eval);
