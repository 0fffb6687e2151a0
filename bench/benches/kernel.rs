//! The kernel benchmark: per shipped model, in the same run, E + Φ_d* + Φ_i* per
//! evaluation by
//!
//! - graspc's fused kernel through `GraspModel::evaluate` (what the solvers call), at
//!   the states of `graspc::kernel_inputs` by `graspc::kernel_inputs::evaluate_at`: the
//!   code path and inputs `graspc bench` times ("graspc fused kernel"),
//! - the same model loaded from its directory through the just-in-time compiler
//!   (`InterpretedModel::with_jit`), the same call at the same states ("JIT kernel"),
//! - the directional kernel `kernel_directional` along one direction (the outer loop's
//!   DΦ*[t_k]) and, for spatial models, its general body `kernel_directional_general`
//!   at the same states (what ran there before the specialisation at ω = 0),
//! - the generated `kernel` function called directly (in std builds for x86-64 it runs
//!   its AVX2 + FMA copy when the CPU has both),
//! - the portable copy `kernel_portable` (no run-time choice, no FMA unless the build
//!   enables it),
//! - graspc's three separate functions (`residual`, `phi_d_star`, `phi_i_star`) as the
//!   previous trait path used them: φ copied into one array, dense Jacobians zero-filled
//!   and the non-zeros scattered,
//! - the three functions alone (sparse outputs, no copy or scatter),
//! - the interpreter (the graph evaluated as a tape),
//! - CasADi's generated C (SX with cse; three functions, one fused function, and one
//!   fused function at the chart origin ω = 0, the same specialisation as graspc's),
//!   compiled by this crate's build script with `-O3 -march=native`,
//!
//! and the tangent + C_g (kernel, dense LU, condition estimate, solves) for scale.
//! Inputs cycle through the 16 states of `graspc::kernel_inputs` (near the start's
//! equilibrium), so no call sees the previous one's arguments. For spatial models the
//! states are at the chart origin ω = 0, where the runtime evaluates Jacobians (it re-centres the chart first) and
//! where the generated kernel is specialised; one more row times the kernel away from
//! it (`kernel_general`, the separate functions), at states with ω perturbed as well.
//!
//! `cargo bench -p graspc-bench --bench kernel -- kernel`

use criterion::{Criterion, criterion_group, criterion_main};
use graspc::runtime::GraspModel;
use std::hint::black_box;

/// Number of input states the benchmarks cycle through.
const N_POINTS: usize = 16;

/// The row "directional kernel, general body at ω = 0" of a spatial model (a planar one
/// has no `kernel_directional_general`).
macro_rules! directional_general {
    (planar, $($t:tt)*) => {};
    (spatial, $g:ident, $grp:ident, $next:ident, $ch:ident, $v_d:ident, $v_i:ident, $djd:ident, $dji:ident) => {
        $grp.bench_function(
            "directional kernel, general body (kernel_directional_general)",
            |b| {
                b.iter(|| {
                    let (pd, pi) = $next();
                    $g::kernel_directional_general(
                        black_box(pd),
                        pi,
                        $ch,
                        &$v_d,
                        &$v_i,
                        &mut $djd,
                        &mut $dji,
                    );
                })
            },
        );
    };
}

macro_rules! bench_model {
    ($c:expr, $m:ident, $ty:ident, $kind:ident) => {{
        use graspc::compiled::$m as g;
        let name = stringify!($m);
        let m = graspc::compiled::$ty;
        let interp = graspc::InterpretedModel::load(
            &std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("..")
                .join("models")
                .join(name),
        )
        .expect("shipped model");
        // the states `graspc bench` times (graspc::kernel_inputs): around the start's
        // equilibrium, at the chart origin ω = 0 of a spatial model
        let inputs = graspc::kernel_inputs::kernel_inputs(&m).expect("start equilibrium");
        let (chart, point) = (inputs.chart, inputs.equilibrium.clone());
        let ch: &g::ChartParams = chart.params();
        // the chart parameters alone, for the CasADi functions
        let ch_c = chart.as_slice();
        let points: Vec<([f64; g::N_D], [f64; g::N_I])> = inputs
            .states
            .iter()
            .map(|(pd, pi)| {
                let mut a = ([0.0; g::N_D], [0.0; g::N_I]);
                a.0.copy_from_slice(pd.as_slice());
                a.1.copy_from_slice(pi.as_slice());
                a
            })
            .collect();
        // away from the chart origin (`kernel_general`): the same states with ω moved too
        let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
        let mut rnd = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let general: Vec<([f64; g::N_D], [f64; g::N_I])> = points
            .iter()
            .map(|(pd, pi)| {
                let mut pd = *pd;
                if !g::PLANAR {
                    for k in 3..6 {
                        pd[k] = 1e-3 * g::VARIABLE_SCALE[k] * rnd();
                    }
                }
                (pd, *pi)
            })
            .collect();
        let mut e = [0.0; g::N_D];
        let mut jd = [[0.0; g::N_D]; g::N_D];
        let mut ji = [[0.0; g::N_D]; g::N_I];
        // the same states as dynamic vectors (the interpreter)
        let dyn_points: Vec<_> = points
            .iter()
            .map(|(pd, pi)| {
                (
                    nalgebra::DVector::from_column_slice(pd),
                    nalgebra::DVector::from_column_slice(pi),
                )
            })
            .collect();
        let mut grp = $c.benchmark_group(format!("kernel/{name}"));
        let mut at = 0usize;
        let mut next = || {
            at = (at + 1) % N_POINTS;
            &points[at]
        };
        let mut at_m = 0usize;
        let mut out = graspc::kernel_inputs::kernel_outputs(&m);
        grp.bench_function("graspc fused kernel", |b| {
            b.iter(|| {
                at_m = (at_m + 1) % N_POINTS;
                graspc::kernel_inputs::evaluate_at(&m, &inputs, at_m, &mut out);
            })
        });
        // the same model loaded from its directory, compiled bypassed: the JIT's kernel
        // through the same call at its own start's states (the same states: one graph)
        let jit = graspc::InterpretedModel::load(
            &std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("..")
                .join("models")
                .join(name),
        )
        .expect("shipped model")
        .with_jit()
        .expect("the JIT compiles the shipped model");
        let jit_inputs = graspc::kernel_inputs::kernel_inputs(&jit).expect("start equilibrium");
        let mut jit_out = graspc::kernel_inputs::kernel_outputs(&jit);
        let mut at_j = 0usize;
        grp.bench_function("JIT kernel (loaded by directory)", |b| {
            b.iter(|| {
                at_j = (at_j + 1) % N_POINTS;
                graspc::kernel_inputs::evaluate_at(&jit, &jit_inputs, at_j, &mut jit_out);
            })
        });
        grp.bench_function("generated kernel, called directly", |b| {
            b.iter(|| {
                let (pd, pi) = next();
                g::kernel(black_box(pd), pi, ch, &mut e, Some(&mut jd), Some(&mut ji));
            })
        });
        if !g::PLANAR {
            let mut at_g = 0usize;
            grp.bench_function("graspc fused kernel away from the chart origin (kernel_general)", |b| {
                b.iter(|| {
                    at_g = (at_g + 1) % N_POINTS;
                    let (pd, pi) = &general[at_g];
                    g::kernel(black_box(pd), pi, ch, &mut e, Some(&mut jd), Some(&mut ji));
                })
            });
        }
        // the directional kernel along one direction v (the outer loop's DΦ*[t_k]), at the
        // same states; for spatial models also its general body at them (what every
        // call ran before the specialisation at ω = 0)
        let v_d: [f64; g::N_D] = core::array::from_fn(|_| rnd());
        let v_i: [f64; g::N_I] = core::array::from_fn(|_| rnd());
        let mut djd = [[0.0; g::N_D]; g::N_D];
        let mut dji = [[0.0; g::N_D]; g::N_I];
        grp.bench_function("directional kernel (kernel_directional)", |b| {
            b.iter(|| {
                let (pd, pi) = next();
                g::kernel_directional(black_box(pd), pi, ch, &v_d, &v_i, &mut djd, &mut dji);
            })
        });
        directional_general!($kind, g, grp, next, ch, v_d, v_i, djd, dji);
        grp.bench_function("graspc fused kernel, portable copy", |b| {
            b.iter(|| {
                let (pd, pi) = next();
                g::kernel_portable(black_box(pd), pi, ch, &mut e, Some(&mut jd), Some(&mut ji));
            })
        });
        grp.bench_function("graspc previous path (3 functions, zero-fill, scatter)", |b| {
            b.iter(|| {
                let (pd, pi) = next();
                let pd = black_box(pd);
                let mut phi = [0.0; g::N_PHI];
                phi[..g::N_D].copy_from_slice(pd);
                phi[g::N_D..].copy_from_slice(pi);
                g::residual(&phi, ch, &mut e);
                let mut nz = [0.0; g::PHI_D_STAR_NNZ];
                g::phi_d_star(&phi, ch, &mut nz);
                jd = [[0.0; g::N_D]; g::N_D];
                for k in 0..g::PHI_D_STAR_NNZ {
                    let (r, c) = (g::PHI_D_STAR_ROWS[k] as usize, g::PHI_D_STAR_COLS[k] as usize);
                    jd[c][r] = nz[k];
                }
                let mut nz = [0.0; g::PHI_I_STAR_NNZ];
                g::phi_i_star(&phi, ch, &mut nz);
                ji = [[0.0; g::N_D]; g::N_I];
                for k in 0..g::PHI_I_STAR_NNZ {
                    let (r, c) = (g::PHI_I_STAR_ROWS[k] as usize, g::PHI_I_STAR_COLS[k] as usize);
                    ji[c][r] = nz[k];
                }
            })
        });
        grp.bench_function("graspc 3 functions (sparse outputs)", |b| {
            let mut nd = [0.0; g::PHI_D_STAR_NNZ];
            let mut ni = [0.0; g::PHI_I_STAR_NNZ];
            let mut phi = [0.0; g::N_PHI];
            b.iter(|| {
                let (pd, pi) = next();
                phi[..g::N_D].copy_from_slice(black_box(pd));
                phi[g::N_D..].copy_from_slice(pi);
                g::residual(&phi, ch, &mut e);
                g::phi_d_star(&phi, ch, &mut nd);
                g::phi_i_star(&phi, ch, &mut ni);
            })
        });
        let mut at_i = 0usize;
        let mut e_i = nalgebra::DVector::zeros(g::N_D);
        let mut jd_i = nalgebra::DMatrix::zeros(g::N_D, g::N_D);
        let mut ji_i = nalgebra::DMatrix::zeros(g::N_D, g::N_I);
        grp.bench_function("interpreter", |b| {
            b.iter(|| {
                at_i = (at_i + 1) % N_POINTS;
                let (pd, pi) = &dyn_points[at_i];
                interp.residual(&chart, black_box(pd), pi, &mut e_i);
                interp.jacobians(&chart, pd, pi, &mut jd_i, &mut ji_i);
            })
        });
        match graspc_bench::model(name) {
            Some((mut three, mut fused)) => {
                grp.bench_function("CasADi C, 3 functions", |b| {
                    b.iter(|| {
                        let (pd, pi) = next();
                        for f in three.iter_mut() {
                            f.call(black_box(pd), pi, ch_c);
                        }
                    })
                });
                grp.bench_function("CasADi C, fused", |b| {
                    b.iter(|| {
                        let (pd, pi) = next();
                        fused.call(black_box(pd), pi, ch_c);
                    })
                });
                if let Some(mut origin) = graspc_bench::fused_at_origin(name) {
                    grp.bench_function("CasADi C, fused at the chart origin", |b| {
                        b.iter(|| {
                            let (pd, pi) = next();
                            origin.call(black_box(pd), pi, ch_c);
                        })
                    });
                }
            }
            None => {
                let at = graspc_bench::MISSING
                    .iter()
                    .find(|(n, _)| *n == name)
                    .map_or("?", |(_, p)| p);
                eprintln!(
                    "\n!!!!!!!!!! CasADi C for `{name}` was not found at build time ({at}): its CasADi benchmarks are SKIPPED.\n!!!!!!!!!! Write it with `cargo test --release --test casadi_crosscheck` (or tests/casadi/graspc_casadi.py gen-c) and re-run.\n"
                );
            }
        }
        grp.bench_function("tangent + C_g (for scale)", |b| {
            b.iter(|| {
                let t = graspc::runtime::tangent(&m, black_box(&point)).expect("tangent");
                graspc::runtime::compliance(&m, &t)
            })
        });
        grp.finish();
    }};
}

fn benches(c: &mut Criterion) {
    bench_model!(c, rrr2d, Rrr2d, planar);
    bench_model!(c, rrr2d_palm, Rrr2dPalm, planar);
    bench_model!(c, pinch3d, Pinch3d, spatial);
    bench_model!(c, dlr_hit_ii, DlrHitIi, spatial);
}

criterion_group!(kernel, benches);
criterion_main!(kernel);
