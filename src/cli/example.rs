//! The paper's Sec. VI-D round trip on a spatial hand: from the (unloaded) start, apply
//! δk_q to every joint and δσ to every synergy, solve the loaded equilibrium, take its
//! C_g as the target, and regulate from the start over k_q and σ; the loaded
//! configuration and stiffness must come back. `graspc example dlr-hit` runs it on
//! `models/dlr_hit_ii` (or on any model named with `--model`).

use std::time::Instant;

use graspc_runtime::regulate::{RegulateOptions, Vary};
use graspc_runtime::{Chart, GraspModel, InnerOptions, ModelAllocator, Point, Stencil};
use nalgebra::{DMatrix, DefaultAllocator, OVector};
use serde::Serialize;

use graspc::api::{self, Evaluation, Inputs};
use graspc::errors::Error;
use graspc::num::Num;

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
    /// Bound on the start's contact forces: at zero strain f = K_c p_oh = 0, and an
    /// equilibrium accepted by the inner solver has every contact row of E within its
    /// `floor_tolerance` × that row's residual scale (rows of E: w + Gf, τ − Jᵀf,
    /// f − K_c p, …), N.
    pub start_force_bound: f64,
    /// Bound on the start's residual: the inner solver's loosest acceptance test
    /// (`floor_tolerance`), relative to the row scales.
    pub start_residual_bound: f64,
    /// C_g at the start.
    #[serde(serialize_with = "graspc::schema::rows")]
    pub start_compliance: DMatrix<f64>,
    /// C_g of the loaded equilibrium (the target).
    #[serde(serialize_with = "graspc::schema::rows")]
    pub target_compliance: DMatrix<f64>,
    /// Largest contact force in the loaded equilibrium.
    pub loaded_max_force: f64,
    /// The regulation's stop, serialized as its name under `stop_reason`.
    #[serde(rename = "stop_reason", serialize_with = "graspc::stop::as_name")]
    pub stop: graspc_runtime::regulate::OuterStop,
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
    /// What the remaining compliance error allows, to first order through graspc's tangent
    /// at the loaded state: with p̃ = (k_q / k_q,loaded, σ / 1 rad),
    /// ‖δp̃‖ ≤ ‖C_g − C_target‖_F / s_min(∂vec C/∂p̃), so |δk_q| ≤ k_q ‖δp̃‖ (largest k_q).
    pub kq_bound: f64,
    /// The same bound for σ, rad: |δσ| ≤ ‖δp̃‖.
    pub sigma_bound: f64,
    /// The same bound for q, rad: |δq|∞ ≤ ‖Φ_i[q, p̃]‖₂ ‖δp̃‖ (eq. 34).
    pub q_bound: f64,
    /// graspc / paper per entry of the start's translational C_g, against (53).
    pub start_ratio: [f64; 6],
    /// graspc / paper per entry of the loaded translational C_g, against (54).
    pub loaded_ratio: [f64; 6],
    /// Wall time of the loaded solve, s.
    pub loaded_solve_seconds: f64,
    /// Wall time of the regulation, s.
    pub regulation_seconds: f64,
    /// Whether the start is a physical grasp.
    pub start_physics: api::Physics,
    /// Whether the loaded state (the target) is a physical grasp. The round trip regulates
    /// among valid grasps only (`RegulateOptions::contact_constraints`), so both this and
    /// the start must be valid for it to pass.
    pub loaded_physics: api::Physics,
    /// The regulation's convergence (its history, for the plot of
    /// [`graspc::convergence`]); not serialized.
    #[serde(skip)]
    pub convergence: graspc::regulation::Convergence,
}

/// The round trip's regulation options: the defaults with the contact constraints on (every
/// accepted state pushes on every closed contact, inside its friction cone, and is stable).
fn constrained() -> RegulateOptions {
    RegulateOptions {
        contact_constraints: true,
        ..RegulateOptions::default()
    }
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
    // the loaded stiffness must be one the regulation can reach (inside the bounds)
    for k in 0..d.n_q {
        let (k_0, lo, hi) = (m.kq0()[k], m.kq_min()[k], m.kq_max()[k]);
        let v = k_0 + dkq;
        if !(v >= lo && v <= hi) {
            return Err(Error::Usage {
                option: "--dkq".into(),
                message: format!(
                    "the loaded kq[{}] = {} + {} = {} is outside [kq_min, kq_max] = [{}, {}]",
                    api::input_name(m, graspc::runtime::Part::Kq, k),
                    Num(k_0),
                    Num(dkq),
                    Num(v),
                    Num(lo),
                    Num(hi)
                ),
            });
        }
    }
    if let Some((lo, hi)) = m.sigma_bounds() {
        for s in 0..d.n_s {
            if !(dsigma >= lo[s] && dsigma <= hi[s]) {
                return Err(Error::Usage {
                    option: "--dsigma".into(),
                    message: format!(
                        "the loaded sigma[{}] = {} is outside [sigma_min, sigma_max] = [{}, {}]",
                        api::input_name(m, graspc::runtime::Part::Sigma, s),
                        Num(dsigma),
                        Num(lo[s]),
                        Num(hi[s])
                    ),
                });
            }
        }
    }
    // the start
    let start = api::compliance(m, evaluation, &Inputs::default())?;
    let (pd0, pi0, chart0) = start
        .state
        .to_phi(&d, &Chart::initial(m))
        .map_err(|message| Error::Usage {
            option: "round trip".into(),
            message,
        })?;
    let mut phi_d = OVector::<f64, M::D>::from_column_slice_generic(m.dim_d(), nalgebra::U1, &pd0);
    let mut phi_i = OVector::<f64, M::I>::from_column_slice_generic(m.dim_i(), nalgebra::U1, &pi0);
    let mut r = OVector::<f64, M::D>::zeros_generic(m.dim_d(), nalgebra::U1);
    m.residual(&chart0, &phi_d, &phi_i, &mut r);
    let start_residual = inf_norm(r.iter().zip(m.residual_scale()).map(|(x, s)| x / s));
    // the loaded equilibrium, by continuation in σ
    let t = Instant::now();
    for k in 0..d.n_q {
        phi_i[k0 + k] += dkq;
    }
    let mut chart = chart0;
    let steps = 6;
    for step in 1..=steps {
        for s in 0..d.n_s {
            phi_i[s0 + s] = dsigma * f64::from(step) / f64::from(steps);
        }
        let mut point = Point::new(chart, phi_d, phi_i.clone());
        let rep = graspc_runtime::solve_equilibrium(m, &mut point, &InnerOptions::default());
        (chart, phi_d) = (point.chart, point.phi_d);
        let rep = rep.map_err(|e| api::named(m, e, &chart, phi_d.as_slice(), phi_i.as_slice()))?;
        if !rep.converged() {
            return Err(Error::NoEquilibrium {
                reason: format!(
                    "loaded equilibrium, continuation step {step}: {}",
                    graspc::stop::Stop(rep.stop)
                ),
                detail: graspc::stop::inner_stop_detail(rep.stop),
                groups: api::residual_groups(m, &Point::new(chart, phi_d, phi_i)),
                best: None,
            });
        }
    }
    let point = Point::new(chart, phi_d.clone(), phi_i.clone());
    let (target, _) = api::compliance_at(m, &point)
        .map_err(|e| api::named(m, e, &chart, phi_d.as_slice(), phi_i.as_slice()))?;
    let loaded_solve_seconds = t.elapsed().as_secs_f64();
    let loaded_physics = api::physics(m, &point)
        .map_err(|e| api::named(m, e, &chart, phi_d.as_slice(), phi_i.as_slice()))?;
    // the regulation from the start
    let t = Instant::now();
    let named0 = |e| api::named(m, e, &chart0, &pd0, &pi0);
    let from = Point::from_slices(m, chart0, &pd0, &pi0).map_err(named0)?;
    let rep =
        graspc_runtime::regulate::regulate(m, &from, &target, Vary::Both, None, &constrained())
            .map_err(named0)?;
    let regulation_seconds = t.elapsed().as_secs_f64();
    let diff = &rep.compliance - &target;
    // first-order bounds on the recovered parameters from the remaining C_g error
    let tan = graspc_runtime::tangent(m, &point)
        .map_err(|e| api::named(m, e, &chart, phi_d.as_slice(), phi_i.as_slice()))?;
    let params: Vec<(usize, f64)> = (0..d.n_q)
        .map(|k| (k0 + k, phi_i[k0 + k].abs().max(1.0)))
        .chain((0..d.n_s).map(|s| (s0 + s, 1.0)))
        .collect();
    let n_u = d.n_u;
    let mut jc = DMatrix::zeros(n_u * n_u, params.len());
    let mut jq = DMatrix::zeros(d.n_q, params.len());
    for (col, (k, scale)) in params.iter().enumerate() {
        let h = 6e-6 * phi_i[*k].abs().max(1.0);
        let dc = graspc_runtime::compliance_derivative(m, &point, &tan, *k, h, Stencil::Central)
            .map_err(|e| api::named(m, e, &chart, phi_d.as_slice(), phi_i.as_slice()))?;
        for (r, x) in dc.iter().enumerate() {
            jc[(r, col)] = x * scale;
        }
        for r in 0..d.n_q {
            jq[(r, col)] = tan.phi_i[(q0 + r, *k)] * scale;
        }
    }
    let smin = jc.singular_values().min();
    let dp = diff.norm() / smin;
    let kq_max = (0..d.n_q)
        .map(|k| phi_i[k0 + k].abs())
        .fold(0.0_f64, f64::max);
    let q_gain = jq.singular_values().max();
    let start_t = super::paper::flatten(&start.compliance);
    let loaded_t = super::paper::flatten(&target);
    let ratio = |a: [f64; 6], p: [f64; 6]| -> [f64; 6] {
        let mut r = [0.0; 6];
        for i in 0..6 {
            r[i] = a[i] / p[i];
        }
        r
    };
    let (kq_names, sigma_names) = graspc::regulation::input_names(m);
    let opts = constrained();
    let convergence = graspc::regulation::Convergence {
        title: format!(
            "{}, Sec. VI-D round trip: k_q and σ towards the loaded C_g (δk_q = {dkq:+}, δσ = {dsigma:+})\n{}, {} outer iterations",
            m.name(),
            rep.stop.name(),
            rep.outer_iterations
        ),
        history: graspc::regulation::history_output(&d, &rep, opts.contact_constraints),
        tol: Some(opts.tol.max(opts.accept_tol)),
        kq_names,
        sigma_names,
        residual_labels: None,
    };
    Ok(RoundTrip {
        convergence,
        start_physics: start.physics.clone(),
        loaded_physics,
        model: m.name().to_string(),
        evaluation,
        dkq,
        dsigma,
        start_residual,
        start_max_force: inf_norm(start.state.f.iter().copied()),
        start_force_bound: InnerOptions::default().floor_tolerance
            * inf_norm(
                m.residual_scale()[graspc::runtime::RowGroup::Contact.range(&d)]
                    .iter()
                    .copied(),
            ),
        start_residual_bound: InnerOptions::default().floor_tolerance,
        start_compliance: start.compliance,
        target_compliance: target.clone(),
        loaded_max_force: inf_norm(phi_d.as_slice()[f0..f0 + d.n_c].iter().copied()),
        stop: rep.stop,
        outer_iterations: rep.outer_iterations,
        kq_error: inf_norm((0..d.n_q).map(|k| rep.phi_i[k0 + k] - phi_i[k0 + k])),
        sigma_error: inf_norm((0..d.n_s).map(|s| rep.phi_i[s0 + s] - phi_i[s0 + s])),
        q_error: inf_norm((q0..e0).map(|i| rep.phi_d[i] - phi_d[i])),
        compliance_error: diff.norm() / target.norm(),
        kq_bound: kq_max * dp,
        sigma_bound: dp,
        q_bound: q_gain * dp,
        start_ratio: ratio(start_t, PAPER_53),
        loaded_ratio: ratio(loaded_t, PAPER_54),
        loaded_solve_seconds,
        regulation_seconds,
    })
}

/// The paper's (53): the start's translational C_g, mm/N, [C11, C22, C33, C12, C13, C23].
pub const PAPER_53: [f64; 6] = [13.26, 11.61, 2.71, 1.28, -4.85, -0.75];
/// The paper's (54): the loaded translational C_g, mm/N.
pub const PAPER_54: [f64; 6] = [1.33, 0.05, 0.07, 0.25, 0.29, 0.06];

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
    // the paper's experiment starts unloaded, whatever the model's [operating] state
    graspc::api::with_model_options(
        arg,
        &graspc_cli::models::options().with_from_unloaded(true),
        RoundTripJob(dkq, dsigma),
        &mut |w| note!("graspc: warning: {w}"),
    )?
}

/// The table for docs/paper.md and the CLI.
pub fn table(r: &RoundTrip) -> String {
    let mut s = String::new();
    s.push_str(&format!(
        "Sec. VI-D round trip on `{}` ({} code): δk_q = {:+} N·mm/rad on every joint, δσ = {:+} rad\n\n",
        r.model,
        r.evaluation.name(),
        r.dkq,
        r.dsigma
    ));
    s.push_str(
        "The paper's hand model (ADAMS) is not published; graspc's is built from the published \
         kinematics (docs/design.md), so (53) and (54) are compared, not checked: the ratio graspc / paper \
         per entry says how far apart the two models are.\n\n",
    );
    s.push_str("| C_g entry (mm/N) | (53) start, paper | graspc | ratio | (54) loaded, paper | graspc | ratio |\n|---|---|---|---|---|---|---|\n");
    let st = super::paper::flatten(&r.start_compliance);
    let lt = super::paper::flatten(&r.target_compliance);
    for (i, name) in ["C11", "C22", "C33", "C12", "C13", "C23"]
        .iter()
        .enumerate()
    {
        s.push_str(&format!(
            "| {name} | {} | {:.3} | {:.2} | {} | {:.3} | {:.2} |\n",
            PAPER_53[i], st[i], r.start_ratio[i], PAPER_54[i], lt[i], r.loaded_ratio[i]
        ));
    }
    let (lo, hi) = r
        .start_ratio
        .iter()
        .chain(&r.loaded_ratio)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(*x), b.max(*x))
        });
    let flips: Vec<String> = ["C11", "C22", "C33", "C12", "C13", "C23"]
        .iter()
        .enumerate()
        .flat_map(|(i, n)| {
            let mut v = Vec::new();
            if r.start_ratio[i] < 0.0 {
                v.push(format!("start {n}"));
            }
            if r.loaded_ratio[i] < 0.0 {
                v.push(format!("loaded {n}"));
            }
            v
        })
        .collect();
    s.push_str(&format!(
        "\nRatios range from {lo:.2} to {hi:.2}; opposite signs: {}. Not checked: the models differ.\n",
        if flips.is_empty() { "none".to_string() } else { flips.join(", ") }
    ));
    s.push_str("\n| check | graspc | required (source) |\n|---|---|---|\n");
    s.push_str(&format!(
        "| start: ‖E‖∞ / row scale | {:.2e} | ≤ {:.0e} (the inner solver's loosest acceptance) |\n",
        r.start_residual, r.start_residual_bound
    ));
    s.push_str(&format!(
        "| start: largest contact force (N) | {:.2e} | ≤ {:.0e} (zero strain, within that acceptance) |\n",
        r.start_max_force, r.start_force_bound
    ));
    s.push_str(&format!(
        "| loaded: largest contact force (N) | {:.3} | not checked (the paper prints none) |\n",
        r.loaded_max_force
    ));
    s.push_str(&format!(
        "| regulation stop reason | {} ({} outer iterations) | converged |\n",
        r.stop.name(),
        r.outer_iterations
    ));
    s.push_str(&format!(
        "| ‖C_g − C_target‖_F / ‖C_target‖_F | {:.2e} | implied by \"converged\" (W_c metric ≤ 1e-10); sets the bounds below |\n",
        r.compliance_error
    ));
    s.push_str(&format!(
        "| ‖Δk_q‖∞ (N·mm/rad) | {:.2e} | ≤ {:.2e} (the C_g error through the tangent) |\n",
        r.kq_error, r.kq_bound
    ));
    s.push_str(&format!(
        "| ‖Δσ‖∞ (rad) | {:.2e} | ≤ {:.2e} (the C_g error through the tangent) |\n",
        r.sigma_error, r.sigma_bound
    ));
    s.push_str(&format!(
        "| ‖Δq‖∞ (rad) | {:.2e} | ≤ {:.2e} (the C_g error through the tangent) |\n",
        r.q_error, r.q_bound
    ));
    s.push_str(&format!(
        "| time: loaded solve / regulation (s) | {:.4} / {:.3} | not checked |\n",
        r.loaded_solve_seconds, r.regulation_seconds
    ));
    let verdict = |p: &api::Physics| {
        if p.valid {
            "valid grasp".to_string()
        } else {
            format!("NOT a valid grasp: {}", p.warnings.join("; "))
        }
    };
    s.push_str(&format!(
        "| start: physical validity | {} | valid (every contact pushing and in its cone, stable) |\n",
        verdict(&r.start_physics)
    ));
    s.push_str(&format!(
        "| loaded: physical validity | {} | valid (the regulation runs with the contact constraints on) |\n",
        verdict(&r.loaded_physics)
    ));
    s
}

/// Whether the round trip meets the Sec. VI-D requirements.
pub fn passes(r: &RoundTrip) -> bool {
    r.start_residual <= r.start_residual_bound
        && r.start_max_force <= r.start_force_bound
        && r.stop == graspc_runtime::regulate::OuterStop::Converged
        && r.kq_error <= r.kq_bound
        && r.sigma_error <= r.sigma_bound
        && r.q_error <= r.q_bound
        && r.start_physics.valid
        && r.loaded_physics.valid
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_loaded_configuration_and_stiffness_are_recovered() {
        let r = run("dlr_hit_ii", 100.0, 0.6).expect("round trip runs");
        assert_eq!(r.evaluation, graspc::api::Evaluation::Compiled);
        assert!(
            r.start_residual <= 1e-9,
            "start residual {}",
            r.start_residual
        );
        assert!(
            r.start_max_force <= 1e-6,
            "start force {}",
            r.start_max_force
        );
        assert!(
            r.loaded_max_force > 0.1,
            "the loaded state is preloaded ({} N)",
            r.loaded_max_force
        );
        assert_eq!(r.stop, graspc_runtime::regulate::OuterStop::Converged);
        // the recovered parameters are within what the remaining C_g error allows through
        // the tangent (first order, see `RoundTrip::kq_bound`); the bounds themselves must
        // be tight enough to mean something: k_q to better than 1 N·mm/rad (1 % of δk_q),
        // σ and q to better than 1e-4 rad
        assert!(r.kq_bound < 1.0 && r.sigma_bound < 1e-4 && r.q_bound < 1e-4);
        assert!(r.kq_error <= r.kq_bound, "‖Δk_q‖∞ = {}", r.kq_error);
        assert!(r.sigma_error <= r.sigma_bound, "‖Δσ‖∞ = {}", r.sigma_error);
        assert!(r.q_error <= r.q_bound, "‖Δq‖∞ = {}", r.q_error);
        // the redone experiment is a physical grasp at both ends (models/dlr_hit_ii/NOTES.md)
        assert!(
            r.start_physics.valid,
            "start: {:?}",
            r.start_physics.warnings
        );
        assert!(
            r.loaded_physics.valid,
            "loaded: {:?}",
            r.loaded_physics.warnings
        );
        // the paper's (53)/(54) come from its unpublished ADAMS model: the table shows
        // ratios and says they are not checked
        let t = table(&r);
        assert!(t.contains("ratio") && t.contains("Not checked"));
        for (i, p) in PAPER_53.iter().enumerate() {
            let g = crate::cli::paper::flatten(&r.start_compliance)[i];
            assert!((r.start_ratio[i] - g / p).abs() <= 1e-12 * (g / p).abs());
        }
        assert!(passes(&r));
    }
}
