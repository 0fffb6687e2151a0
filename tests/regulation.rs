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

/// `graspc regulate rrr2d --target T --vary kq,sigma --weights W` through the library,
/// with the command's defaults.
fn regulate_both(target: &str, weights: &str) -> graspc::regulation::RegulateOutput {
    graspc_cli::commands::regulate_args(graspc_cli::commands::RegulateArgs {
        weights: weights.into(),
        ..graspc_cli::commands::RegulateArgs::new("rrr2d", target, "kq,sigma")
    })
    .expect("regulation runs")
}

/// The bound on the outer iterations (trial points, corrections included) of the VI-C
/// regulations below.
const MAX_OUTER: usize = 30;

/// [C11, C22, C33, C12, C13, C23] of a flat target, as `--target` orders it.
const FLAT: [(usize, usize); 6] = [(0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)];

/// The paper's VI-C target (45) as printed (Fig. 3's 56.15, 3.64, 0.03, 0, 1.07, 0 and
/// the equation's 56.23, 3.66, 0.03, 0, 1.08, 0), with k_q and σ both free (9
/// parameters for the 4 independent entries of C_g that the symmetric gripper can move:
/// an underdetermined problem), converges with either weighting of eq. (42) within 30
/// outer iterations (trial points), with the command's defaults (`graspc regulate rrr2d
/// --target … --vary kq,sigma [--weights identity]`), and the answer equals the target
/// at the paper's printing precision and is a valid grasp.
#[test]
fn vi_c_printed_target_converges_within_30_outer_iterations_with_either_weighting() {
    for printed in [
        [56.15, 3.64, 0.03, 0.0, 1.07, 0.0],
        [56.23, 3.66, 0.03, 0.0, 1.08, 0.0],
    ] {
        let target = printed.map(|x| x.to_string()).join(",");
        for weights in ["scaled", "identity"] {
            let out = regulate_both(&target, weights);
            assert!(
                out.stop.converged(),
                "{target} {weights}: stopped: {}",
                out.stop
            );
            assert!(
                out.outer_iterations <= MAX_OUTER,
                "{target} {weights}: {} outer iterations (> {MAX_OUTER})",
                out.outer_iterations
            );
            assert!(out.physics.valid, "{target} {weights}: not a valid grasp");
            for (&p, &(i, j)) in printed.iter().zip(&FLAT) {
                let c = out.compliance[(i, j)];
                // the paper prints two decimals: the answer rounds to the printed figure
                // (half a unit in the last digit)
                assert!(
                    (c - p).abs() <= 0.005,
                    "{target} {weights}: C{}{} = {c}, printed {p}",
                    i + 1,
                    j + 1
                );
            }
        }
    }
}

/// The targets of the paper table's spread of (45): C_g at k_q = 350 and σ at the 8
/// corners of σ(44) ± 0.01 (the printing unit), each regulated with k_q and σ free and
/// W_c = I (`--weights identity`) or the default weights, converge within 30 outer
/// iterations to a valid grasp whose C_g is the target to the loop's tolerance.
#[test]
fn vi_c_targets_at_the_corners_of_sigma_44_converge_within_30_outer_iterations() {
    use graspc::runtime::{Chart, InnerOptions, Point, compliance, solve_equilibrium, tangent};
    let m = Rrr2d;
    let d = m.dims();
    let [_, k0, s0] = d.i_offsets();
    let s44 = [-0.76, 0.21, 0.54];
    for corner in 0..8 {
        let mut phi_d = nalgebra::SVector::<f64, 22>::zeros();
        m.initial_phi_d(&mut phi_d);
        let mut phi_i = nalgebra::SVector::<f64, 12>::zeros();
        phi_i.as_mut_slice()[k0..s0].fill(350.0);
        for (k, s) in s44.iter().enumerate() {
            phi_i[s0 + k] = s + if corner >> k & 1 == 1 { 0.01 } else { -0.01 };
        }
        let mut p = Point::new(Chart::NONE, phi_d, phi_i);
        let rep = solve_equilibrium(&m, &mut p, &InnerOptions::default()).expect("solves");
        assert!(rep.converged(), "corner {corner}: {rep:?}");
        let c = compliance(&m, &tangent(&m, &p).expect("tangent"));
        // Rust prints the shortest string that reads back as the same f64
        let target = FLAT.map(|(i, j)| c[(i, j)].to_string()).join(",");
        for weights in ["identity", "scaled"] {
            let out = regulate_both(&target, weights);
            assert!(
                out.stop.converged(),
                "corner {corner} {weights}: {}",
                out.stop
            );
            assert!(
                out.outer_iterations <= MAX_OUTER,
                "corner {corner} {weights}: {} outer iterations (> {MAX_OUTER})",
                out.outer_iterations
            );
            assert!(
                out.physics.valid,
                "corner {corner} {weights}: not a valid grasp"
            );
            // a reachable target: the loop's own tolerance (1e-10, relative), ten times
            let rel = (&out.compliance - c).norm() / c.norm();
            assert!(rel <= 1e-9, "corner {corner} {weights}: {rel:e}");
        }
    }
}
