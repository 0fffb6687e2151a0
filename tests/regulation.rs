//! Algorithm 1 on the paper's planar gripper (Sec. VI) and the guarantees around it (the
//! `graspc paper` rows, the stiffness bounds and a run that cannot converge are checked
//! beside the paper runner, in the binary's `cli::paper` tests).

use graspc::compiled::Rrr2d;
use graspc::runtime::GraspModel;

#[test]
fn inner_solve_that_cannot_converge_says_so() {
    let m = Rrr2d;
    let d = m.dims();
    let mut phi_d = nalgebra::SVector::<f64, 22>::zeros();
    m.initial_phi_d(&mut phi_d);
    let mut phi_i = nalgebra::SVector::<f64, 12>::zeros();
    let [_, k0, s0] = d.i_offsets();
    phi_i.as_mut_slice()[k0..s0].copy_from_slice(m.kq0());
    phi_i[s0] = -1.2;
    let opts = graspc::runtime::InnerOptions {
        max_iter: 1,
        ..Default::default()
    };
    let mut p = graspc::runtime::Point::new(graspc::runtime::Chart::NONE, phi_d, phi_i);
    let rep = graspc::runtime::solve_equilibrium(&m, &mut p, &opts).expect("runs");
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
        let out = graspc_cli::commands::regulate_args(graspc_cli::commands::RegulateArgs {
            model: "rrr2d".into(),
            target: Some("56.23,3.66,0.03,0,1.08,0".into()),
            task: None,
            vary: "kq,sigma".into(),
            kq_start: None,
            sigma_start: None,
            tol: None,
            max_iter: None,
            verbose: false,
            config: None,
            force: false,
            weights: weights.into(),
            weights_file: None,
            target_block: "full".into(),
            target_stiffness: false,
            constraints: None,
            strict: false,
            json: false,
            plot: None,
            metric: "frobenius".into(),
        })
        .expect("regulation runs");
        assert!(out.stop.converged(), "{weights}: stopped: {}", out.stop);
        assert!(
            out.outer_iterations <= MAX_OUTER,
            "{weights}: {} outer iterations (> {MAX_OUTER})",
            out.outer_iterations
        );
        for (&p, &(i, j)) in printed.iter().zip(&at) {
            let c = out.compliance[(i, j)];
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
