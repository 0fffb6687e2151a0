//! The generator's output (issue: generator): committed files up to date, no heap or
//! std in the generated code (built as `examples/nostd-check`), generated == interpreted, Φ* == finite differences of E,
//! named blocks == sub-blocks of Φ*, E = 0 at the initial configuration.

mod common;

use common::{Rng, model_dir, random_chart, random_phi, vars};
use graspc::codegen::GraspSystem;
use graspc::runtime::Part;

#[test]
fn committed_generated_files_are_up_to_date() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("generated");
    assert!(!graspc::compiled::SOURCES.is_empty());
    for (name, src) in graspc::compiled::SOURCES {
        let file = dir.join(format!("{name}.rs"));
        let committed = std::fs::read_to_string(&file).unwrap_or_else(|e| {
            panic!("{}: {e}; run `cargo run -- codegen --all`", file.display())
        });
        assert!(
            committed == *src,
            "{} differs from what build.rs generates; run `cargo run -- codegen --all`",
            file.display()
        );
    }
}

#[test]
fn generation_is_deterministic() {
    for (name, src) in graspc::compiled::SOURCES {
        let again = graspc::codegen::generate(&model_dir(name)).expect("shipped model generates");
        assert!(
            again == *src,
            "model {name}: a second generation gave different bytes"
        );
    }
}

/// No heap, no std: proven by a build, not a text search. `examples/nostd-check` is a
/// `#![no_std]` crate without `alloc` that includes every committed generated file;
/// `scripts/test` (and any `cargo build --workspace`) compiles it, and it fails to build
/// if generated code names `std`, `Vec`, `Box`, `String` or any other heap type. This
/// test keeps that crate honest: it must stay `no_std`, must not link `alloc`, and must
/// include every generated file.
#[test]
fn the_no_std_check_crate_includes_every_generated_file() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let lib = std::fs::read_to_string(root.join("examples/nostd-check/src/lib.rs"))
        .expect("examples/nostd-check/src/lib.rs");
    assert!(lib.contains("#![no_std]"));
    assert!(!lib.contains("extern crate alloc") && !lib.contains("extern crate std"));
    let mut n = 0;
    for e in std::fs::read_dir(root.join("generated")).expect("generated/") {
        let name = e.expect("entry").file_name().to_string_lossy().into_owned();
        if name.ends_with(".rs") {
            n += 1;
            let inc = format!("include!(\"../../../generated/{name}\");");
            assert!(
                lib.contains(&inc),
                "nostd-check does not include generated/{name}"
            );
        }
    }
    assert_eq!(n, graspc::compiled::SOURCES.len());
    let members = std::fs::read_to_string(root.join("Cargo.toml")).expect("Cargo.toml");
    assert!(
        members.contains("\"examples/nostd-check\""),
        "not a workspace member"
    );
}

/// Relative difference with a floor: |a − b| / max(|b|, floor).
fn rel(a: f64, b: f64, floor: f64) -> f64 {
    (a - b).abs() / b.abs().max(floor)
}

macro_rules! model_tests {
    ($m:ident) => {
        mod $m {
            use super::*;
            use graspc::compiled::$m as g;

            fn system() -> GraspSystem {
                graspc::codegen::build_system(&model_dir(stringify!($m)))
                    .expect("shipped model loads")
            }

            fn arr(v: &[f64]) -> [f64; g::N_PHI] {
                v.try_into().expect("φ has N_PHI entries")
            }

            /// The chart parameters `v` (N_CHART of them) as the generated functions take
            /// them: at the start of a `Chart`'s fixed-size storage, zeros after.
            fn chart(v: &[f64]) -> g::ChartParams {
                assert_eq!(v.len(), g::N_CHART, "N_CHART chart parameters");
                let mut c = [0.0; graspc::runtime::chart::CHART_CAPACITY];
                c[..v.len()].copy_from_slice(v);
                c
            }

            #[test]
            fn sizes_agree_with_the_model() {
                let s = system();
                assert_eq!(s.sizes.n_d(), g::N_D);
                assert_eq!(s.sizes.n_i(), g::N_I);
                assert_eq!(g::PHI_NAMES.len(), s.names.len());
            }

            #[test]
            fn initial_configuration_is_an_equilibrium_for_any_kq() {
                let s = system();
                let mut rng = Rng::new(1);
                for trial in 0..10 {
                    let mut phi = s.initial_phi();
                    let ch = chart(&s.chart0);
                    if trial > 0 {
                        for k in 0..s.sizes.n_q {
                            phi[Part::Kq.phi_index(&s.sizes, k)] =
                                rng.range(s.model.kq_min[k], s.model.kq_max[k]);
                        }
                    }
                    let mut r = [0.0; g::N_D];
                    g::residual(&arr(&phi), &ch, &mut r);
                    for (i, v) in r.iter().enumerate() {
                        // rounding of the frame constants only: 1e-12 of the row scale
                        assert!(v.abs() <= 1e-12 * g::RESIDUAL_SCALE[i], "row {i}: E = {v}");
                    }
                }
            }

            #[test]
            fn generated_equals_interpreted_at_random_points() {
                let s = system();
                let it = graspc::codegen::Interpreted::new(s.clone());
                let mut rng = Rng::new(2);
                let mut work = Vec::new();
                for _ in 0..60 {
                    let phi = random_phi(&s, &mut rng);
                    let ch = chart(&random_chart(&s, &mut rng));
                    let mut a = [0.0; g::N_D];
                    g::residual(&arr(&phi), &ch, &mut a);
                    let mut b = vec![0.0; g::N_D];
                    it.residual(&vars(&phi, &ch[..g::N_CHART]), &mut work, &mut b);
                    for i in 0..g::N_D {
                        assert!(
                            rel(a[i], b[i], 1.0) <= 1e-12,
                            "residual row {i}: {} vs {}",
                            a[i],
                            b[i]
                        );
                    }
                    let mut a = [0.0; g::PHI_D_STAR_NNZ];
                    g::phi_d_star(&arr(&phi), &ch, &mut a);
                    let mut b = vec![0.0; g::PHI_D_STAR_NNZ];
                    it.phi_d_star_nz(&vars(&phi, &ch[..g::N_CHART]), &mut work, &mut b);
                    for k in 0..a.len() {
                        assert!(
                            rel(a[k], b[k], 1.0) <= 1e-12,
                            "Φ_d* nz {k}: {} vs {}",
                            a[k],
                            b[k]
                        );
                    }
                    let mut a = [0.0; g::PHI_I_STAR_NNZ];
                    g::phi_i_star(&arr(&phi), &ch, &mut a);
                    let mut b = vec![0.0; g::PHI_I_STAR_NNZ];
                    it.phi_i_star_nz(&vars(&phi, &ch[..g::N_CHART]), &mut work, &mut b);
                    for k in 0..a.len() {
                        assert!(
                            rel(a[k], b[k], 1.0) <= 1e-12,
                            "Φ_i* nz {k}: {} vs {}",
                            a[k],
                            b[k]
                        );
                    }
                }
            }

            /// Away from the chart origin the portable fused kernel computes the same
            /// graph nodes with the same operations as the three separate functions
            /// (planar models: its own body; spatial models: `kernel_general`, which
            /// calls them), so its outputs are bit-identical to theirs (and so within
            /// 1e-12 of the interpreter, checked above); it writes exactly the pattern's
            /// entries of the dense column-major Jacobians and nothing else.
            #[test]
            fn fused_kernel_equals_the_separate_functions_and_writes_only_the_pattern() {
                let s = system();
                let mut rng = Rng::new(5);
                for _ in 0..20 {
                    let phi = random_phi(&s, &mut rng);
                    let ch = chart(&random_chart(&s, &mut rng));
                    let pd: [f64; g::N_D] = phi[..g::N_D].try_into().expect("φ_d");
                    let pi: [f64; g::N_I] = phi[g::N_D..].try_into().expect("φ_i");
                    let mut e = [0.0; g::N_D];
                    // sentinels: NaN where nothing may be written
                    let mut jd = [[f64::NAN; g::N_D]; g::N_D];
                    let mut ji = [[f64::NAN; g::N_D]; g::N_I];
                    g::kernel_portable(&pd, &pi, &ch, &mut e, Some(&mut jd), Some(&mut ji));
                    // column-major, entry (r, c) at c · N_D + r
                    let (jd, ji) = (jd.as_flattened(), ji.as_flattened());
                    let mut r = [0.0; g::N_D];
                    g::residual(&arr(&phi), &ch, &mut r);
                    assert_eq!(e.map(f64::to_bits), r.map(f64::to_bits), "E");
                    let mut e_only = [f64::NAN; g::N_D];
                    g::kernel_portable(&pd, &pi, &ch, &mut e_only, None, None);
                    assert_eq!(e_only.map(f64::to_bits), r.map(f64::to_bits), "E alone");
                    let mut nz = [0.0; g::PHI_D_STAR_NNZ];
                    g::phi_d_star(&arr(&phi), &ch, &mut nz);
                    let mut written = vec![false; jd.len()];
                    for k in 0..nz.len() {
                        let at = g::PHI_D_STAR_COLS[k] as usize * g::N_D
                            + g::PHI_D_STAR_ROWS[k] as usize;
                        assert_eq!(jd[at].to_bits(), nz[k].to_bits(), "Φ_d* nz {k}");
                        written[at] = true;
                    }
                    assert!(jd.iter().zip(&written).all(|(v, &w)| w || v.is_nan()));
                    let mut nz = [0.0; g::PHI_I_STAR_NNZ];
                    g::phi_i_star(&arr(&phi), &ch, &mut nz);
                    let mut written = vec![false; ji.len()];
                    for k in 0..nz.len() {
                        let at = g::PHI_I_STAR_COLS[k] as usize * g::N_D
                            + g::PHI_I_STAR_ROWS[k] as usize;
                        assert_eq!(ji[at].to_bits(), nz[k].to_bits(), "Φ_i* nz {k}");
                        written[at] = true;
                    }
                    assert!(ji.iter().zip(&written).all(|(v, &w)| w || v.is_nan()));
                }
            }

            /// The kernel as called (on a CPU with AVX2 + FMA the copy compiled for them,
            /// whose fused multiply-adds round once instead of twice) and its portable
            /// copy equal the interpreter to the same 1e-12 as the separate functions
            /// and write exactly the pattern's entries: at random points and, for
            /// spatial models, at the chart origin ω = 0 (the rotation coordinates
            /// u[3..6] zero), where the kernel is E and Φ* with ω substituted after the
            /// differentiation (other arithmetic, the same values to rounding).
            #[test]
            fn dispatched_kernel_equals_the_interpreter() {
                type Kernel = fn(
                    &[f64; g::N_D],
                    &[f64; g::N_I],
                    &g::ChartParams,
                    &mut [f64; g::N_D],
                    Option<&mut [[f64; g::N_D]; g::N_D]>,
                    Option<&mut [[f64; g::N_D]; g::N_I]>,
                );
                let s = system();
                let it = graspc::codegen::Interpreted::new(s.clone());
                let mut rng = Rng::new(6);
                let mut work = Vec::new();
                for _ in 0..60 {
                    let mut phi = random_phi(&s, &mut rng);
                    let ch = chart(&random_chart(&s, &mut rng));
                    for at_origin in [false, true] {
                        if at_origin {
                            if g::PLANAR {
                                continue;
                            }
                            phi[3..6].fill(0.0);
                        }
                        let pd: [f64; g::N_D] = phi[..g::N_D].try_into().expect("φ_d");
                        let pi: [f64; g::N_I] = phi[g::N_D..].try_into().expect("φ_i");
                        let mut re = vec![0.0; g::N_D];
                        it.residual(&vars(&phi, &ch[..g::N_CHART]), &mut work, &mut re);
                        let mut rd = vec![0.0; g::PHI_D_STAR_NNZ];
                        it.phi_d_star_nz(&vars(&phi, &ch[..g::N_CHART]), &mut work, &mut rd);
                        let mut ri = vec![0.0; g::PHI_I_STAR_NNZ];
                        it.phi_i_star_nz(&vars(&phi, &ch[..g::N_CHART]), &mut work, &mut ri);
                        let kernels: [(&str, Kernel); 2] = [
                            ("kernel", g::kernel),
                            ("kernel_portable", g::kernel_portable),
                        ];
                        for (name, kernel) in kernels {
                            let mut e = [0.0; g::N_D];
                            // sentinels: NaN where nothing may be written
                            let mut jd = [[f64::NAN; g::N_D]; g::N_D];
                            let mut ji = [[f64::NAN; g::N_D]; g::N_I];
                            kernel(&pd, &pi, &ch, &mut e, Some(&mut jd), Some(&mut ji));
                            let (jd, ji) = (jd.as_flattened(), ji.as_flattened());
                            for i in 0..g::N_D {
                                assert!(
                                    rel(e[i], re[i], 1.0) <= 1e-12,
                                    "{name} (origin {at_origin}) E row {i}: {} vs {}",
                                    e[i],
                                    re[i]
                                );
                            }
                            let mut e_only = [f64::NAN; g::N_D];
                            kernel(&pd, &pi, &ch, &mut e_only, None, None);
                            assert_eq!(
                                e_only.map(f64::to_bits),
                                e.map(f64::to_bits),
                                "{name} (origin {at_origin}): E alone"
                            );
                            for (store, n, rows, cols, reference, what) in [
                                (
                                    &jd,
                                    g::N_D,
                                    &g::PHI_D_STAR_ROWS[..],
                                    &g::PHI_D_STAR_COLS[..],
                                    &rd,
                                    "Φ_d*",
                                ),
                                (
                                    &ji,
                                    g::N_D,
                                    &g::PHI_I_STAR_ROWS[..],
                                    &g::PHI_I_STAR_COLS[..],
                                    &ri,
                                    "Φ_i*",
                                ),
                            ] {
                                let mut written = vec![false; store.len()];
                                for k in 0..reference.len() {
                                    let at = cols[k] as usize * n + rows[k] as usize;
                                    assert!(
                                        rel(store[at], reference[k], 1.0) <= 1e-12,
                                        "{name} (origin {at_origin}) {what} nz {k}: {} vs {}",
                                        store[at],
                                        reference[k]
                                    );
                                    written[at] = true;
                                }
                                assert!(
                                    store.iter().zip(&written).all(|(v, &w)| w || v.is_nan()),
                                    "{name} (origin {at_origin}) wrote {what} outside its pattern"
                                );
                            }
                        }
                    }
                }
            }

            /// Dense Φ* (n_d × n_phi, row-major) from the generated non-zeros.
            fn dense_phi_star(phi: &[f64], ch: &g::ChartParams) -> Vec<Vec<f64>> {
                let mut m = vec![vec![0.0; g::N_PHI]; g::N_D];
                let mut nz = [0.0; g::PHI_D_STAR_NNZ];
                g::phi_d_star(&arr(phi), &ch, &mut nz);
                for k in 0..nz.len() {
                    m[g::PHI_D_STAR_ROWS[k] as usize][g::PHI_D_STAR_COLS[k] as usize] = nz[k];
                }
                let mut nz = [0.0; g::PHI_I_STAR_NNZ];
                g::phi_i_star(&arr(phi), &ch, &mut nz);
                for k in 0..nz.len() {
                    m[g::PHI_I_STAR_ROWS[k] as usize][g::N_D + g::PHI_I_STAR_COLS[k] as usize] =
                        nz[k];
                }
                m
            }

            #[test]
            fn phi_star_matches_central_differences_of_the_residual() {
                let s = system();
                let mut rng = Rng::new(3);
                for _ in 0..60 {
                    let phi = random_phi(&s, &mut rng);
                    let ch = chart(&random_chart(&s, &mut rng));
                    let exact = dense_phi_star(&phi, &ch);
                    for j in 0..g::N_PHI {
                        let h = 1e-6 * phi[j].abs().max(1.0);
                        let (mut p, mut m) = (phi.clone(), phi.clone());
                        p[j] += h;
                        m[j] -= h;
                        let (mut rp, mut rm) = ([0.0; g::N_D], [0.0; g::N_D]);
                        g::residual(&arr(&p), &ch, &mut rp);
                        g::residual(&arr(&m), &ch, &mut rm);
                        for i in 0..g::N_D {
                            let fd = (rp[i] - rm[i]) / (2.0 * h);
                            // rounding in the difference scales with the row's largest
                            // entry, so that is the floor of the relative error
                            let row_max = exact[i].iter().fold(0.0_f64, |a, x| a.max(x.abs()));
                            let e = rel(fd, exact[i][j], row_max.max(1.0));
                            assert!(
                                e <= 1e-6,
                                "∂E[{i}]/∂{}: exact {} vs central difference {fd} (rel {e:.2e})",
                                g::PHI_NAMES[j],
                                exact[i][j]
                            );
                        }
                    }
                }
            }

            #[test]
            fn named_blocks_are_the_sub_blocks_of_phi_star() {
                let s = system();
                let sz = s.sizes;
                let mut rng = Rng::new(4);
                let r_wg = 0; // rows w + G f
                let r_tj = sz.n_u; // rows τ − Jᵀ f
                let r_kq = sz.n_u + sz.n_q + sz.n_c; // rows τ − K_q (S σ − q)
                for _ in 0..20 {
                    let phi = random_phi(&s, &mut rng);
                    let ch = chart(&random_chart(&s, &mut rng));
                    let d = dense_phi_star(&phi, &ch);
                    let p = arr(&phi);
                    let close = |a: f64, b: f64, what: &str| {
                        assert!(rel(a, b, 1.0) <= 1e-12, "{what}: block {a} vs Φ* {b}");
                    };
                    let mut gm = [[0.0; g::N_C]; g::N_U];
                    g::block_grasp_matrix(&p, &ch, &mut gm);
                    let mut jm = [[0.0; g::N_Q]; g::N_C];
                    g::block_hand_jacobian(&p, &ch, &mut jm);
                    let mut ug = [[0.0; g::N_U]; g::N_U];
                    g::block_u_g(&p, &ch, &mut ug);
                    let mut qg = [[0.0; g::N_Q]; g::N_U];
                    g::block_q_g(&p, &ch, &mut qg);
                    let mut uj = [[0.0; g::N_U]; g::N_Q];
                    g::block_u_j(&p, &ch, &mut uj);
                    let mut qj = [[0.0; g::N_Q]; g::N_Q];
                    g::block_q_j(&p, &ch, &mut qj);
                    let mut dk = [[0.0; g::N_Q]; g::N_Q];
                    g::block_d_kq(&p, &ch, &mut dk);
                    for i in 0..g::N_U {
                        for j in 0..g::N_C {
                            close(
                                gm[i][j],
                                d[r_wg + i][Part::F.phi_index(&sz, j)],
                                "G = ∂E_1/∂f",
                            );
                        }
                        for j in 0..g::N_U {
                            close(
                                ug[i][j],
                                d[r_wg + i][Part::U.phi_index(&sz, j)],
                                "U_g = ∂E_1/∂u",
                            );
                        }
                        for k in 0..g::N_Q {
                            close(
                                qg[i][k],
                                d[r_wg + i][Part::Q.phi_index(&sz, k)],
                                "Q_g = ∂E_1/∂q",
                            );
                        }
                    }
                    for k in 0..g::N_Q {
                        for j in 0..g::N_C {
                            close(
                                jm[j][k],
                                -d[r_tj + k][Part::F.phi_index(&sz, j)],
                                "Jᵀ = −∂E_2/∂f",
                            );
                        }
                        for j in 0..g::N_U {
                            close(
                                uj[k][j],
                                -d[r_tj + k][Part::U.phi_index(&sz, j)],
                                "U_j = −∂E_2/∂u",
                            );
                        }
                        for l in 0..g::N_Q {
                            close(
                                qj[k][l],
                                -d[r_tj + k][Part::Q.phi_index(&sz, l)],
                                "Q_j = −∂E_2/∂q",
                            );
                            close(
                                dk[k][l],
                                -d[r_kq + k][Part::Kq.phi_index(&sz, l)],
                                "D_kq = −∂E_4/∂k_q",
                            );
                        }
                    }
                }
            }
        }
    };
}

model_tests!(rrr2d);
model_tests!(pinch3d);
model_tests!(dlr_hit_ii);
model_tests!(rrr2d_palm);

/// A model directory whose inputs are byte-identical to a compiled-in model's runs the
/// compiled code (found by the content hash embedded at build time, without generating
/// again); one changed byte in its URDF and it runs in the interpreter.
#[test]
fn a_directory_runs_compiled_exactly_when_its_inputs_are_unchanged() {
    let src = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("models/rrr2d");
    let base = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("hash-check");
    let dir = base.join("rrr2d");
    let _ = std::fs::remove_dir_all(&base);
    std::fs::create_dir_all(&dir).unwrap();
    for f in ["model.toml", "rrr2d.urdf"] {
        std::fs::copy(src.join(f), dir.join(f)).unwrap();
    }
    let evaluation = |d: &std::path::Path| {
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_graspc"))
            .args(["compliance", d.to_str().unwrap(), "--json"])
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(0));
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        v["evaluation"].as_str().unwrap().to_string()
    };
    assert_eq!(
        graspc::codegen::input_hash(&dir),
        graspc::codegen::input_hash(&src)
    );
    assert_eq!(evaluation(&dir), "compiled");
    let urdf = std::fs::read_to_string(dir.join("rrr2d.urdf")).unwrap();
    std::fs::write(dir.join("rrr2d.urdf"), urdf + "\n<!-- changed -->\n").unwrap();
    assert_ne!(
        graspc::codegen::input_hash(&dir),
        graspc::codegen::input_hash(&src)
    );
    assert_eq!(evaluation(&dir), "jit");
}
