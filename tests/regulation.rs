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
