//! The paper's Sec. VI-D round trip on a spatial hand: from the (unloaded) start, apply
//! δk_q to every joint and δσ to every synergy, solve the loaded equilibrium, take its
//! C_g as the target, and regulate from the start over k_q and σ; the loaded
//! configuration and stiffness must come back. `graspc example dlr-hit` runs it on
//! `models/dlr_hit_ii` (or on any model named with `--model`).

use std::time::Instant;

use graspc_runtime::regulate::{RegulateOptions, Vary};
use graspc_runtime::{Chart, GraspModel, InnerOptions, ModelAllocator};
use nalgebra::{DMatrix, DefaultAllocator, OVector};
use serde::Serialize;

use crate::api::{self, Evaluation, Inputs};
use crate::errors::Error;

/// Everything the round trip measured.
#[derive(Debug, Clone, Serialize)]
pub struct RoundTrip {
    /// Model name.
    pub model: String,
    /// Which implementation ran.
    pub evaluation: Evaluation,
    /// δk_q applied to every joint, N·mm/rad.
    pub dkq: f64,
    /// δσ applied to every synergy, rad.
    pub dsigma: f64,
    /// ‖E‖_∞ / row scale at the start.
    pub start_residual: f64,
    /// Largest contact force at the start, N (N·mm).
    pub start_max_force: f64,
    /// C_g at the start.
    pub start_compliance: Vec<Vec<f64>>,
    /// C_g of the loaded equilibrium (the target).
    pub target_compliance: Vec<Vec<f64>>,
    /// Largest contact force in the loaded equilibrium.
    pub loaded_max_force: f64,
    /// Stop reason of the regulation.
    pub stop_reason: String,
    /// Outer iterations.
    pub outer_iterations: usize,
    /// ‖k_q − k_q,loaded‖_∞, N·mm/rad.
    pub kq_error: f64,
    /// |σ − σ_loaded|_∞, rad.
    pub sigma_error: f64,
    /// ‖q − q_loaded‖_∞, rad.
    pub q_error: f64,
    /// ‖C_g − C_target‖_F / ‖C_target‖_F.
    pub compliance_error: f64,
    /// Wall time of the loaded solve, s.
    pub loaded_solve_seconds: f64,
    /// Wall time of the regulation, s.
    pub regulation_seconds: f64,
}

fn inf_norm(v: impl Iterator<Item = f64>) -> f64 {
    v.fold(0.0_f64, |a, x| a.max(x.abs()))
}

/// Run the round trip with δk_q = `dkq` on every joint and δσ = `dsigma` on every synergy.
pub fn round_trip<M: GraspModel>(
    m: &M,
    evaluation: Evaluation,
    dkq: f64,
    dsigma: f64,
) -> Result<RoundTrip, Error>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let d = m.dims();
    let [_, f0, _, q0, e0] = d.d_offsets();
    let [_, k0, s0] = d.i_offsets();
    // the start
    let start = api::compliance(m, evaluation, &Inputs::default())?;
    let mut r = vec![0.0; d.n_d()];
    let (pd0, pi0, chart0) = start
        .state
        .to_phi(&d, &Chart::initial(m))
        .map_err(|message| Error::Usage {
            option: "round trip".into(),
            message,
        })?;
    m.residual(chart0.as_slice(), &pd0, &pi0, &mut r);
    let start_residual = inf_norm(r.iter().zip(m.residual_scale()).map(|(x, s)| x / s));
    // the loaded equilibrium, by continuation in σ
    let t = Instant::now();
    let mut phi_d = OVector::<f64, M::D>::from_column_slice_generic(m.dim_d(), nalgebra::U1, &pd0);
    let mut phi_i = OVector::<f64, M::I>::from_column_slice_generic(m.dim_i(), nalgebra::U1, &pi0);
    for k in 0..d.n_q {
        phi_i[k0 + k] += dkq;
    }
    let mut chart = chart0;
    let steps = 6;
    for step in 1..=steps {
        for s in 0..d.n_s {
            phi_i[s0 + s] = dsigma * f64::from(step) / f64::from(steps);
        }
        let rep = graspc_runtime::solve_equilibrium(
            m,
            &mut chart,
            &mut phi_d,
            &phi_i,
            &InnerOptions::default(),
        )
        .map_err(|e| api::named(m, e, &chart, phi_d.as_slice(), phi_i.as_slice()))?;
        if !rep.converged {
            return Err(Error::NoEquilibrium {
                reason: format!(
                    "loaded equilibrium, continuation step {step}: {:?}",
                    rep.stop
                ),
                groups: api::residual_groups(m, &chart, phi_d.as_slice(), phi_i.as_slice()),
                best: None,
            });
        }
    }
    let (target, _) = api::compliance_at(m, &chart, &phi_d, &phi_i)
        .map_err(|e| api::named(m, e, &chart, phi_d.as_slice(), phi_i.as_slice()))?;
    let loaded_solve_seconds = t.elapsed().as_secs_f64();
    // the regulation from the start
    let t = Instant::now();
    let rep = graspc_runtime::regulate::regulate(
        m,
        &chart0,
        &pd0,
        &pi0,
        &target,
        Vary::Both,
        None,
        &RegulateOptions::default(),
    )
    .map_err(|e| api::named(m, e, &chart0, &pd0, &pi0))?;
    let regulation_seconds = t.elapsed().as_secs_f64();
    let diff = &rep.compliance - &target;
    Ok(RoundTrip {
        model: m.name().to_string(),
        evaluation,
        dkq,
        dsigma,
        start_residual,
        start_max_force: inf_norm(start.state.f.iter().copied()),
        start_compliance: start.compliance,
        target_compliance: api::rows(&target),
        loaded_max_force: inf_norm(phi_d.as_slice()[f0..f0 + d.n_c].iter().copied()),
        stop_reason: crate::regulation::stop_name(rep.stop),
        outer_iterations: rep.outer_iterations,
        kq_error: inf_norm((0..d.n_q).map(|k| rep.phi_i[k0 + k] - phi_i[k0 + k])),
        sigma_error: inf_norm((0..d.n_s).map(|s| rep.phi_i[s0 + s] - phi_i[s0 + s])),
        q_error: inf_norm((q0..e0).map(|i| rep.phi_d[i] - phi_d[i])),
        compliance_error: diff.norm() / target.norm(),
        loaded_solve_seconds,
        regulation_seconds,
    })
}

struct RoundTripJob(f64, f64);

impl api::Job for RoundTripJob {
    type Output = Result<RoundTrip, Error>;
    fn run<M: GraspModel>(self, m: &M, ev: Evaluation) -> Self::Output
    where
        DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
    {
        round_trip(m, ev, self.0, self.1)
    }
}

/// Run the round trip on the model named by `arg`.
pub fn run(arg: &str, dkq: f64, dsigma: f64) -> Result<RoundTrip, Error> {
    api::with_model(arg, RoundTripJob(dkq, dsigma))?
}

/// Translational block of C flattened as [C11, C22, C33, C12, C13, C23].
pub fn translational(c: &[Vec<f64>]) -> [f64; 6] {
    [c[0][0], c[1][1], c[2][2], c[0][1], c[0][2], c[1][2]]
}

/// The table for the README and the CLI.
pub fn table(r: &RoundTrip) -> String {
    let mut s = String::new();
    s.push_str(&format!(
        "Sec. VI-D round trip on `{}` ({} code): δk_q = {:+} N·mm/rad on every joint, δσ = {:+} rad\n\n",
        r.model,
        match r.evaluation {
            Evaluation::Compiled => "compiled",
            Evaluation::Interpreted => "interpreted",
        },
        r.dkq,
        r.dsigma
    ));
    s.push_str("| quantity | paper (different hand model, order of magnitude only) | graspc |\n|---|---|---|\n");
    let fmt = |v: [f64; 6]| {
        v.iter()
            .map(|x| format!("{x:.3}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    s.push_str(&format!(
        "| start C_g, translational [C11, C22, C33, C12, C13, C23] (mm/N) | (53) [13.26, 11.61, 2.71, 1.28, −4.85, −0.75] | [{}] |\n",
        fmt(translational(&r.start_compliance))
    ));
    s.push_str(&format!(
        "| loaded C_g, translational (mm/N) | (54) [1.33, 0.05, 0.07, 0.25, 0.29, 0.06] | [{}] |\n",
        fmt(translational(&r.target_compliance))
    ));
    s.push_str("\n| check | graspc | required |\n|---|---|---|\n");
    s.push_str(&format!(
        "| start: ‖E‖∞ / row scale | {:.2e} | ≤ 1e-9 |\n",
        r.start_residual
    ));
    s.push_str(&format!(
        "| start: largest contact force (N) | {:.2e} | ≤ 1e-6 |\n",
        r.start_max_force
    ));
    s.push_str(&format!(
        "| loaded: largest contact force (N) | {:.3} | — |\n",
        r.loaded_max_force
    ));
    s.push_str(&format!(
        "| regulation stop reason | {} ({} outer iterations) | converged |\n",
        r.stop_reason, r.outer_iterations
    ));
    s.push_str(&format!(
        "| ‖Δk_q‖∞ (N·mm/rad) | {:.2e} | ≤ 1 |\n",
        r.kq_error
    ));
    s.push_str(&format!("| ‖Δσ‖∞ (rad) | {:.2e} | — |\n", r.sigma_error));
    s.push_str(&format!("| ‖Δq‖∞ (rad) | {:.2e} | ≤ 1e-4 |\n", r.q_error));
    s.push_str(&format!(
        "| ‖C_g − C_target‖_F / ‖C_target‖_F | {:.2e} | ≤ 1e-6 |\n",
        r.compliance_error
    ));
    s.push_str(&format!(
        "| time: loaded solve / regulation (s) | {:.4} / {:.3} | — |\n",
        r.loaded_solve_seconds, r.regulation_seconds
    ));
    s
}

/// Whether the round trip meets the Sec. VI-D requirements.
pub fn passes(r: &RoundTrip) -> bool {
    r.start_residual <= 1e-9
        && r.start_max_force <= 1e-6
        && r.stop_reason == "converged"
        && r.kq_error <= 1.0
        && r.q_error <= 1e-4
        && r.compliance_error <= 1e-6
}

/// Full compliance matrices as a [`DMatrix`] (for tests).
pub fn matrix(rows: &[Vec<f64>]) -> DMatrix<f64> {
    DMatrix::from_fn(rows.len(), rows.len(), |r, c| rows[r][c])
}
