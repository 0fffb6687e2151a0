//! Speed of the hot path: the generated code against the interpreter evaluating the same
//! graph (the baseline, in the same run), and the solver steps on compiled models.
//!
//! `cargo bench --bench eval`; criterion reports each time, and the ratio
//! interpreted / generated is the speed-up the code generation buys.

use criterion::{Criterion, criterion_group, criterion_main};
use graspc::runtime::{GraspModel, InnerOptions};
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
    m.initial_phi_d(phi_d.as_mut_slice());
    let [_, k0, s0] = d.i_offsets();
    phi_i.as_mut_slice()[k0..s0].copy_from_slice(m.kq0());
    phi_i[s0] = sigma0;
    let start = phi_d;
    let chart0 = graspc::runtime::Chart::initial(m);
    let mut chart = chart0;
    graspc::runtime::solve_equilibrium(m, &mut chart, &mut phi_d, &phi_i, &InnerOptions::default())
        .expect("solve");
    let mut r = vec![0.0; ND];
    let mut jd = vec![0.0; ND * ND];
    let mut ji = vec![0.0; ND * NI];
    let mut g = c.benchmark_group(name);
    g.bench_function("E + Φ* generated", |b| {
        b.iter(|| {
            m.residual(
                chart.as_slice(),
                black_box(phi_d.as_slice()),
                phi_i.as_slice(),
                &mut r,
            );
            m.jacobians(
                chart.as_slice(),
                black_box(phi_d.as_slice()),
                phi_i.as_slice(),
                &mut jd,
                &mut ji,
            );
        })
    });
    g.bench_function("E + Φ* interpreted (baseline)", |b| {
        b.iter(|| {
            interp.residual(
                chart.as_slice(),
                black_box(phi_d.as_slice()),
                phi_i.as_slice(),
                &mut r,
            );
            interp.jacobians(
                chart.as_slice(),
                black_box(phi_d.as_slice()),
                phi_i.as_slice(),
                &mut jd,
                &mut ji,
            );
        })
    });
    g.bench_function("equilibrium solve from the start", |b| {
        b.iter(|| {
            let mut p = start;
            let mut c = chart0;
            graspc::runtime::solve_equilibrium(
                m,
                &mut c,
                &mut p,
                black_box(&phi_i),
                &InnerOptions::default(),
            )
            .expect("solve")
        })
    });
    g.bench_function("tangent + C_g", |b| {
        b.iter(|| {
            let t =
                graspc::runtime::tangent(m, &chart, black_box(&phi_d), &phi_i).expect("tangent");
            graspc::runtime::compliance(m, &t)
        })
    });
    g.finish();
}

fn benches(c: &mut Criterion) {
    bench_model(c, &graspc::compiled::Rrr2d, "rrr2d", -0.3);
    bench_model(c, &graspc::compiled::Pinch3d, "pinch3d", 0.1);
    bench_model(c, &graspc::compiled::DlrHitIi, "dlr_hit_ii", 0.3);
}

criterion_group!(eval, benches);
criterion_main!(eval);
