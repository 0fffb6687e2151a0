//! Algorithm 1 on the paper's planar gripper (Sec. VI) and the guarantees around it:
//! every `graspc paper` row within its tolerance, bounds never violated, and a run that
//! cannot converge says so.

use graspc::compiled::Rrr2d;
use graspc::runtime::GraspModel;
use graspc::runtime::regulate::{OuterStop, RegulateOptions, Vary};
use nalgebra::DMatrix;

#[test]
fn every_paper_row_is_within_its_derived_tolerance() {
    use graspc::paper::{DiffKind, PRINT, Status};
    let r = graspc::paper::run().expect("paper experiments run");
    assert!(r.rows.len() >= 90, "paper table has {} rows", r.rows.len());
    let failed: Vec<String> = r
        .rows
        .iter()
        .filter(|x| x.status == Status::Fail)
        .map(|x| {
            format!(
                "{} {}: paper {:?}, graspc {:?}, tolerance {:?} ({})",
                x.experiment, x.quantity, x.paper, x.graspc, x.tolerance, x.tolerance_source
            )
        })
        .collect();
    assert!(
        failed.is_empty(),
        "rows outside tolerance:\n{}",
        failed.join("\n")
    );
    assert!(r.pass);
    for x in &r.rows {
        // a row comparing with a printed figure allows at least the printing unit, and
        // its difference is absolute (never divided by a printed 0)
        if x.paper.is_some() {
            assert_eq!(x.difference_kind, DiffKind::Absolute, "{}", x.quantity);
            assert!(x.tolerance.expect("derived") >= PRINT);
        }
        if x.paper == Some(0.0) {
            assert!(x.relative_difference.is_none());
            assert!(x.difference.expect("a number") < 1.0);
        }
        assert!(!x.tolerance_source.is_empty());
    }
    // the one documented discrepancy: σ alone reaches (45) in this model, the paper's
    // (48) stops 0.06 short in C22 (printed 3.70 against 3.64, ±0.02)
    let differ: Vec<(&str, &str)> = r
        .rows
        .iter()
        .filter(|x| x.status == Status::ExpectedToDiffer)
        .map(|x| (x.experiment.as_str(), x.quantity.as_str()))
        .collect();
    assert_eq!(differ, vec![("(48) − (45): what σ alone misses", "C22")]);
    // VI-B: the σ-only descent from the paper's σ (49) ends at graspc's optimum
    assert!(r.vi_b.same_optimum_distance < 1e-6);
    assert!(r.vi_b.residual_at_paper_sigma > 10.0 * r.vi_b.residual);
    // VI-C: (50) agrees with the nearest solution found (eq. (52) towards it) within
    // the derived tolerances, and the multi-start finds a family, not one point
    let n = r.vi_c_nearest_to_50.expect("solutions found");
    assert!(r.vi_c_solutions[n].distance_to_50 <= 1.0);
    assert!(r.vi_c_solutions.len() >= 3);
}

fn run(
    target: &DMatrix<f64>,
    vary: Vary,
    opts: &RegulateOptions,
) -> graspc::runtime::regulate::RegulateReport {
    let (_, rep) = graspc::regulation::regulate(
        &Rrr2d,
        graspc::api::Evaluation::Compiled,
        target,
        vary,
        &graspc::api::Inputs::default(),
        None,
        opts,
    )
    .expect("regulation runs");
    rep
}

#[test]
fn stiffness_bounds_are_never_violated() {
    let m = Rrr2d;
    let d = m.dims();
    let [_, k0, s0] = d.i_offsets();
    // very soft and very stiff targets, far outside what [200, 400] can reach
    for scale in [0.05, 0.5, 2.0, 20.0] {
        let (_, _, c) = graspc::paper::fig3_state().expect("Fig. 3 state");
        let target = c * scale;
        for vary in [Vary::Kq, Vary::Both] {
            let rep = run(&target, vary, &graspc::paper::paper_options());
            for k in 0..d.n_q {
                let v = rep.phi_i[k0 + k];
                assert!(
                    v >= m.kq_min()[k] && v <= m.kq_max()[k],
                    "k_q[{k}] = {v} outside [{}, {}] (target scale {scale}, {vary:?})",
                    m.kq_min()[k],
                    m.kq_max()[k]
                );
            }
            assert_eq!(rep.phi_i.len(), s0 + d.n_s);
        }
    }
}

#[test]
fn a_run_that_cannot_converge_says_so() {
    let (_, _, c) = graspc::paper::fig3_state().expect("Fig. 3 state");
    let opts = RegulateOptions {
        max_iter: 1,
        ..graspc::paper::paper_options()
    };
    let rep = run(&c, Vary::Both, &opts);
    assert!(!rep.converged());
    assert_eq!(rep.stop, OuterStop::IterationLimit);
    assert!(rep.compliance_residual > 1e-6);
    // the best state found is still reported, and it is an equilibrium
    let mut r = vec![0.0; Rrr2d.dims().n_d()];
    Rrr2d.residual(&[], rep.phi_d.as_slice(), rep.phi_i.as_slice(), &mut r);
    assert!(
        r.iter().all(|x| x.abs() < 1e-8),
        "best state is not an equilibrium: {r:?}"
    );
}

#[test]
fn inner_solve_that_cannot_converge_says_so() {
    let m = Rrr2d;
    let d = m.dims();
    let mut phi_d = nalgebra::SVector::<f64, 22>::zeros();
    m.initial_phi_d(phi_d.as_mut_slice());
    let mut phi_i = nalgebra::SVector::<f64, 12>::zeros();
    let [_, k0, s0] = d.i_offsets();
    phi_i.as_mut_slice()[k0..s0].copy_from_slice(m.kq0());
    phi_i[s0] = -1.2;
    let opts = graspc::runtime::InnerOptions {
        max_iter: 1,
        ..Default::default()
    };
    let mut chart = graspc::runtime::Chart::NONE;
    let rep = graspc::runtime::solve_equilibrium(&m, &mut chart, &mut phi_d, &phi_i, &opts)
        .expect("runs");
    assert!(!rep.converged());
    assert_eq!(rep.stop, graspc::runtime::InnerStop::IterationLimit);
}

/// The paper's VI-C target (45) as printed, with k_q and σ both free (9 parameters for
/// the 4 independent entries of C_g that the symmetric gripper can move: an
/// underdetermined problem), converges with either weighting of eq. (42) within 30
/// outer iterations (trial points), with the command's defaults (`graspc regulate rrr2d
/// --target 56.23,3.66,0.03,0,1.08,0 --vary kq,sigma [--weights identity]`), and the
/// answer equals the target at the paper's printing precision.
#[test]
fn vi_c_printed_target_converges_within_30_outer_iterations_with_either_weighting() {
    // the bound on the outer iterations
    const MAX_OUTER: usize = 30;
    // (45) as printed: [C11, C22, C33, C12, C13, C23], two decimals
    let printed = [56.23, 3.66, 0.03, 0.0, 1.08, 0.0];
    let at = [(0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)];
    for weights in ["scaled", "identity"] {
        let out = graspc::regulation::regulate_args(graspc::regulation::RegulateArgs {
            model: "rrr2d".into(),
            target: "56.23,3.66,0.03,0,1.08,0".into(),
            vary: "kq,sigma".into(),
            kq_start: None,
            sigma_start: None,
            tol: None,
            max_iter: None,
            verbose: false,
            config: None,
            force: false,
            weights: weights.into(),
            constraints: None,
            strict: false,
            json: false,
            plot: None,
        })
        .expect("regulation runs");
        assert!(out.converged, "{weights}: stopped: {}", out.stop_reason);
        assert!(
            out.outer_iterations <= MAX_OUTER,
            "{weights}: {} outer iterations (> {MAX_OUTER})",
            out.outer_iterations
        );
        for (&p, &(i, j)) in printed.iter().zip(&at) {
            let c = out.compliance[i][j];
            // the paper prints two decimals: the answer rounds to the printed figure
            // (half a unit in the last digit)
            assert!(
                (c - p).abs() <= 0.005,
                "{weights}: C{}{} = {c}, printed {p}",
                i + 1,
                j + 1
            );
        }
    }
}
