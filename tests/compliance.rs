//! C_g (eq. 36) against the truth it stands for: apply δw, re-solve the equilibrium,
//! measure δu; and its symmetry at every equilibrium (E is the stationarity of the
//! grasp's potential energy, docs/design.md).

mod common;

use common::Rng;
use graspc::runtime::{Chart, GraspModel, InnerOptions, solve_equilibrium};
use nalgebra::{DMatrix, OVector};

fn solved<
    M: GraspModel<D = nalgebra::Const<ND>, I = nalgebra::Const<NI>, U = nalgebra::Const<NU>>,
    const ND: usize,
    const NI: usize,
    const NU: usize,
>(
    m: &M,
    chart: &Chart,
    start: &OVector<f64, M::D>,
    phi_i: &OVector<f64, M::I>,
) -> (Chart, OVector<f64, M::D>) {
    let mut p = graspc::runtime::Point::new(*chart, *start, *phi_i);
    let rep = solve_equilibrium(m, &mut p, &InnerOptions::default()).expect("solve");
    assert!(rep.converged(), "equilibrium did not converge: {rep:?}");
    (p.chart, p.phi_d)
}

/// C_g by central differences of re-solved equilibria, column j = (u(w + h e_j) − u(w − h e_j)) / 2h,
/// rotations measured as rotation vectors about {A}'s axes (the solver re-centres its chart).
fn fd_compliance<
    M: GraspModel<D = nalgebra::Const<ND>, I = nalgebra::Const<NI>, U = nalgebra::Const<NU>>,
    const ND: usize,
    const NI: usize,
    const NU: usize,
>(
    m: &M,
    chart: &Chart,
    phi_d: &OVector<f64, M::D>,
    phi_i: &OVector<f64, M::I>,
) -> DMatrix<f64> {
    let n = m.dims().n_u;
    let mut c = DMatrix::zeros(n, n);
    for j in 0..n {
        // 1e-4 N or 1e-4·L N·mm: large against the solver tolerance (1e-11 of the row
        // scale: ≤ 1e-7 relative error from the solves), small enough for the O(h²)
        // truncation error (1e-3 gave 1.2e-4 on a small pinch3d entry)
        let h = 1e-4 * m.residual_scale()[j];
        let mut p = *phi_i;
        p[j] += h;
        let (cp, up) = solved(m, chart, phi_d, &p);
        p[j] -= 2.0 * h;
        let (cm, um) = solved(m, chart, phi_d, &p);
        let du = common::pose_difference(&up.as_slice()[..n], &cp, &um.as_slice()[..n], &cm);
        for i in 0..n {
            c[(i, j)] = du[i] / (2.0 * h);
        }
    }
    c
}

fn check_against_fd<
    M: GraspModel<D = nalgebra::Const<ND>, I = nalgebra::Const<NI>, U = nalgebra::Const<NU>>,
    const ND: usize,
    const NI: usize,
    const NU: usize,
>(
    m: &M,
    sigma: &[f64],
    label: &str,
) {
    let d = m.dims();
    let mut phi_d = OVector::<f64, M::D>::zeros();
    m.initial_phi_d(&mut phi_d);
    let mut phi_i = OVector::<f64, M::I>::zeros();
    let [_, k0, s0] = d.i_offsets();
    phi_i.as_mut_slice()[k0..s0].copy_from_slice(m.kq0());
    let mut chart = Chart::initial(m);
    // continuation towards the preload
    for step in 1..=4 {
        for (k, s) in sigma.iter().enumerate() {
            phi_i[s0 + k] = s * f64::from(step) / 4.0;
        }
        (chart, phi_d) = solved(m, &chart, &phi_d, &phi_i);
    }
    let t = graspc::runtime::tangent(m, &graspc::runtime::Point::new(chart, phi_d, phi_i))
        .expect("tangent");
    let c = graspc::runtime::compliance(m, &t);
    let fd = fd_compliance(m, &chart, &phi_d, &phi_i);
    let scale = c.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
    for i in 0..d.n_u {
        for j in 0..d.n_u {
            let e = (c[(i, j)] - fd[(i, j)]).abs() / c[(i, j)].abs().max(1e-3 * scale);
            assert!(
                e <= 1e-4,
                "{label}: C_g[{i}][{j}] = {} but re-solved finite differences give {} (rel {e:.2e})",
                c[(i, j)],
                fd[(i, j)]
            );
        }
    }
}

#[test]
fn rrr2d_compliance_matches_resolved_equilibria_unloaded_and_preloaded() {
    let m = graspc::compiled::Rrr2d;
    check_against_fd(&m, &[0.0; 3], "rrr2d initial");
    check_against_fd(&m, &[-0.76, 0.21, 0.54], "rrr2d Fig. 3 preload");
    check_against_fd(&m, &[-0.3, 0.1, 0.2], "rrr2d mild preload");
}

#[test]
fn pinch3d_compliance_matches_resolved_equilibria_unloaded_and_preloaded() {
    let m = graspc::compiled::Pinch3d;
    check_against_fd(&m, &[0.0; 2], "pinch3d initial");
    check_against_fd(&m, &[0.15, 0.05], "pinch3d preload");
}

fn check_symmetry<
    M: GraspModel<D = nalgebra::Const<ND>, I = nalgebra::Const<NI>, U = nalgebra::Const<NU>>,
    const ND: usize,
    const NI: usize,
    const NU: usize,
>(
    m: &M,
    seed: u64,
) {
    let d = m.dims();
    let mut rng = Rng::new(seed);
    let [w0, k0, s0] = d.i_offsets();
    let mut checked = 0;
    for _ in 0..30 {
        let mut phi_d = OVector::<f64, M::D>::zeros();
        m.initial_phi_d(&mut phi_d);
        let mut phi_i = OVector::<f64, M::I>::zeros();
        for k in 0..d.n_q {
            phi_i[k0 + k] = rng.range(m.kq_min()[k], m.kq_max()[k]);
        }
        for s in 0..d.n_s {
            phi_i[s0 + s] = rng.sym(0.2);
        }
        for i in 0..d.n_u {
            phi_i[w0 + i] = rng.sym(0.5) * m.residual_scale()[i];
        }
        let mut p = graspc::runtime::Point::new(Chart::initial(m), phi_d, phi_i);
        let rep = solve_equilibrium(m, &mut p, &InnerOptions::default()).expect("solve");
        if !rep.converged() {
            continue;
        }
        let t = graspc::runtime::tangent(m, &p).expect("tangent");
        let c = graspc::runtime::compliance(m, &t);
        let scale = c.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
        let asym = (c - c.transpose())
            .iter()
            .fold(0.0_f64, |a, x| a.max(x.abs()));
        assert!(
            asym <= 1e-9 * scale,
            "C_g not symmetric: max |C − Cᵀ| = {asym:e} of {scale:e}"
        );
        checked += 1;
    }
    assert!(
        checked >= 25,
        "only {checked} of 30 random equilibria converged"
    );
}

#[test]
fn compliance_is_symmetric_at_random_equilibria() {
    check_symmetry(&graspc::compiled::Rrr2d, 11);
    check_symmetry(&graspc::compiled::Pinch3d, 12);
}

/// The unloaded 2-RRR gripper in closed form (an oracle independent of graspc's code).
///
/// At the initial configuration no contact carries force, so C_g is the classical
/// compliance C_g = (Σ_i G_i (C_c + J_i C_q J_iᵀ)⁻¹ G_iᵀ)⁻¹ (the geometric terms U_g, Q_j,
/// U_j, Q_g of eq. (29) vanish without force). With L = 50 mm links, ball radius R = 25,
/// bases at (∓25, 0), finger 1 going left, up, right to touch at (−25, 50):
///
/// - J_1 = [[−50, −50, 0], [0, 50, 50]] (columns ẑ × (p_tip − p_joint)), J_2 its mirror
///   [[−50, −50, 0], [0, −50, −50]]; with C_q = I/k (every joint k_q = k),
///   J_i C_q J_iᵀ = (L²/k) [[2, ∓1], [∓1, 2]].
/// - C_i = C_c + J_i C_q J_iᵀ = [[a, ∓b], [∓b, a]], a = 1/k_c + 2L²/k, b = L²/k.
/// - G_i = [[1, 0], [0, 1], [0, ∓R]] (the moment of a force at (∓R, 0) about the centre).
/// - K_g = Σ G_i C_i⁻¹ G_iᵀ = (1/(a² − b²)) [[2a, 0, −2Rb], [0, 2a, 0], [−2Rb, 0, 2R²a]].
/// - Inverting: C11 = a/2, C22 = (a² − b²)/(2a), C33 = a/(2R²), C13 = b/(2R),
///   C12 = C23 = 0.
///
/// For k = 300, k_c = 10: a = 503/30, b = 25/3, so C11 = 503/60, C22 = 63503/10060,
/// C33 = 503/37500, C13 = 1/6 (the paper's (43) prints them truncated: 8.38, 6.31,
/// 0.01, 0.16); for k = 350, C = [1007/140, 764049/140980, 1007/87500, 1/7] ((46)).
#[test]
fn rrr2d_unloaded_compliance_equals_the_closed_form() {
    let m = graspc::compiled::Rrr2d;
    for k in [200.0_f64, 300.0, 350.0, 400.0] {
        let (kc, l, r) = (10.0_f64, 50.0_f64, 25.0_f64);
        let a = 1.0 / kc + 2.0 * l * l / k;
        let b = l * l / k;
        let exact: [[f64; 3]; 3] = [
            [a / 2.0, 0.0, b / (2.0 * r)],
            [0.0, (a * a - b * b) / (2.0 * a), 0.0],
            [b / (2.0 * r), 0.0, a / (2.0 * r * r)],
        ];
        if k == 300.0 {
            // the rationals of the derivation above
            assert!((exact[0][0] - 503.0 / 60.0).abs() <= 4.0 * f64::EPSILON * 8.4);
            assert!((exact[1][1] - 63503.0 / 10060.0).abs() <= 4.0 * f64::EPSILON * 6.4);
            assert!((exact[2][2] - 503.0 / 37500.0).abs() <= 4.0 * f64::EPSILON * 0.014);
            assert!((exact[0][2] - 1.0 / 6.0).abs() <= 4.0 * f64::EPSILON);
        }
        for ev in [
            graspc::api::Evaluation::Compiled,
            graspc::api::Evaluation::Interpreted,
            graspc::api::Evaluation::Jit,
        ] {
            let out = match ev {
                graspc::api::Evaluation::Compiled => graspc::api::compliance(
                    &m,
                    ev,
                    &graspc::api::Inputs {
                        kq: Some(vec![k]),
                        ..Default::default()
                    },
                ),
                graspc::api::Evaluation::Interpreted | graspc::api::Evaluation::Jit => {
                    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("models/rrr2d");
                    let mut sys = graspc::interpreted::InterpretedModel::load(&dir).expect("loads");
                    if ev == graspc::api::Evaluation::Jit {
                        sys = sys.with_jit().expect("the JIT compiles rrr2d");
                    }
                    graspc::api::compliance(
                        &sys,
                        ev,
                        &graspc::api::Inputs {
                            kq: Some(vec![k]),
                            ..Default::default()
                        },
                    )
                }
            }
            .expect("solves");
            // rounding: the solve of Φ_d* loses at most ~1/rcond digits; 100 ε / rcond
            // relative to the largest entry
            let tol = 100.0 * f64::EPSILON / out.rcond * a;
            for (i, row) in exact.iter().enumerate() {
                for (j, e) in row.iter().enumerate() {
                    let g = out.compliance[(i, j)];
                    assert!(
                        (g - e).abs() <= tol,
                        "k = {k} ({ev:?}): C{}{} = {g}, exact {e} (tol {tol:e})",
                        i + 1,
                        j + 1
                    );
                }
            }
        }
    }
}

/// dC_g/dσ_k ([`graspc::runtime::compliance_derivative`], along the manifold) against
/// central differences of C_g at re-solved equilibria σ ± h e_k. The solver re-centres its
/// chart, so the re-solved C_g are in rotations about {A}'s axes at each state: the
/// derivative must include the chart's rotation along the manifold.
#[test]
fn pinch3d_compliance_derivative_matches_resolved_compliances() {
    let m = graspc::compiled::Pinch3d;
    let d = m.dims();
    let mut phi_d = OVector::<f64, <graspc::compiled::Pinch3d as GraspModel>::D>::zeros();
    m.initial_phi_d(&mut phi_d);
    let mut phi_i = OVector::<f64, <graspc::compiled::Pinch3d as GraspModel>::I>::zeros();
    let [_, k0, s0] = d.i_offsets();
    phi_i.as_mut_slice()[k0..s0].copy_from_slice(m.kq0());
    phi_i[s0] = 0.15;
    phi_i[s0 + 1] = 0.05;
    // w = 0: under an external moment the re-solved states follow the moment held fixed
    // in {A}, whose tangent differs from Φ_i's by the load stiffness ½[m]× (docs)
    let mut chart = Chart::initial(&m);
    for _ in 0..2 {
        (chart, phi_d) = solved(&m, &chart, &phi_d, &phi_i);
    }
    let t = graspc::runtime::tangent(&m, &graspc::runtime::Point::new(chart, phi_d, phi_i))
        .expect("tangent");
    let c0 = graspc::runtime::compliance(&m, &t);
    let scale = c0.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
    for k in 0..d.n_s {
        let idx = s0 + k;
        let an = graspc::runtime::compliance_derivative(
            &m,
            &graspc::runtime::Point::new(chart, phi_d, phi_i),
            &t,
            idx,
            6e-6,
            graspc::runtime::Stencil::Central,
        )
        .expect("derivative");
        // h = 1e-4 rad: O(h²) truncation ≈ 1e-8 relative, re-solve noise 1e-11 / h
        let h = 1e-4;
        let c_at = |delta: f64| {
            let mut p = phi_i;
            p[idx] += delta;
            let (cc, dd) = solved(&m, &chart, &phi_d, &p);
            let t = graspc::runtime::tangent(&m, &graspc::runtime::Point::new(cc, dd, p))
                .expect("tangent");
            graspc::runtime::compliance(&m, &t)
        };
        let fd = (c_at(h) - c_at(-h)) / (2.0 * h);
        let dscale = fd.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
        let err = (an - fd).iter().fold(0.0_f64, |a, x| a.max(x.abs()));
        // 1e-5 of the derivative's largest entry: the analytic one is exact (the
        // generated directional derivative of Φ*; the step 6e-6 is unused), the
        // reference is limited by its O(h²) truncation (≈ 1e-8) and the re-solves
        // (1e-11 / 1e-4 ≈ 1e-7 of C_g); without the chart term the two
        // differ by ≈ ½ |dω/dσ| |C_g|, 4e-2 of the largest entry here.
        assert!(
            err <= 1e-5 * dscale.max(1e-3 * scale),
            "dC_g/dσ_{k}: max error {err:e} of {dscale:e}\n{an}\n{fd}"
        );
    }
}
