//! graspc as a Rust library: the paper's (43) and a VI-A regulation on the compiled-in
//! 2-RRR gripper, then a small σ sweep.
//!
//! ```sh
//! cargo run --release --example library
//! ```

use graspc::api::ComplianceJob;
use graspc::api::Inputs;
use graspc::errors::Error;
use graspc::loaded::LoadedModel;
use graspc::regulation::{RegulateRequest, TargetSpec};
use graspc::runtime::regulate::Vary;
use graspc::sweep::{Axis, grid_cases, run_cases};

fn main() -> Result<(), Error> {
    let model = LoadedModel::load("rrr2d")?;
    // (43): C_g at the initial state
    let (c0, _) = model.run(ComplianceJob(Inputs::default()))??;
    println!("C_g0 = {}", c0.compliance);
    // VI-A: the compliance of k_q = 350 as the target, regulate k_q from 300
    let (target, _) = model.run(ComplianceJob(Inputs {
        kq: Some(vec![350.0]),
        ..Inputs::default()
    }))??;
    let mut req = RegulateRequest::new(TargetSpec::Matrix(target.compliance), Vary::Kq);
    req.max_iter = Some(50);
    let r = model.run(req)??;
    println!(
        "regulate: {} after {} iterations, k_q = {:?}",
        r.stop, r.outer_iterations, r.state.kq
    );
    for h in &r.history {
        println!("  {}", h.line());
    }
    // a sweep of σ1 over [-0.3, 0.3] on two threads, answers in order
    let (dims, phi_i0) = (model.dims()?, model.initial_phi_i()?);
    let axis = Axis {
        name: "sigma1".into(),
        part: graspc::runtime::Part::Sigma,
        index: Some(0),
        start: -0.3,
        stop: 0.3,
        n: 7,
    };
    let cases = grid_cases(&[axis], &dims, &phi_i0)?;
    run_cases(&model, &cases, 2, true, |res| {
        println!(
            "  sigma1 = {:+.1}: C11 = {:?}",
            cases[res.case].coords[0],
            res.flat.map(|f| f[0])
        );
        Ok(())
    })?;
    Ok(())
}
