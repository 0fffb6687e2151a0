//! The `regulate` command: Algorithm 1 from the model's initial state.

use std::path::{Path, PathBuf};

use graspc_runtime::regulate::{
    ConfigEntry, ConfigTarget, Metric, OuterStop, RegulateOptions, RegulateReport, TargetForm, Vary,
};
use graspc_runtime::{Chart, Dims, GraspModel, Label, ModelAllocator, Part, Side, Style};
use nalgebra::{DMatrix, DefaultAllocator, OVector, U1};
use serde::Serialize;

use crate::api::{self, Evaluation, Inputs, State};
use crate::errors::Error;
use crate::num::Num;
use crate::stop::Stop;
use crate::target::{
    PrintedHalves, Target, TargetBlock, TaskOutput, Weights, parse_typed_target, printed_tolerance,
    read_task, task_from_value, task_output,
};

/// Result of `regulate`.
#[derive(Debug, Clone, Serialize)]
pub struct RegulateOutput {
    /// Model name.
    pub model: String,
    /// Which implementation ran.
    pub evaluation: Evaluation,
    /// Why the loop stopped, serialized as `converged` (whether the target was reached)
    /// and `stop_reason` (converged, stationary_on_bounds, stationary, iteration_limit,
    /// inner_failure, stalled, stationary_on_constraints, no_valid_grasp).
    #[serde(flatten)]
    pub stop: Stop<OuterStop>,
    /// The final (best) state.
    pub state: State,
    /// C_g at the final state.
    #[serde(serialize_with = "crate::schema::rows")]
    pub compliance: DMatrix<f64>,
    /// K_g = C_g⁻¹ at the final state (N/mm, N/rad, N·mm/rad); `null` where C_g is
    /// singular.
    #[serde(serialize_with = "crate::schema::rows_opt")]
    pub stiffness: Option<DMatrix<f64>>,
    /// What the target states: `compliance` (C_g) or `stiffness` (K_g).
    #[serde(serialize_with = "form_name")]
    pub target_form: TargetForm,
    /// The target, `null` at its free entries.
    pub target: Target,
    /// The distance minimised: `frobenius` (eq. 42, weighted by W_c), `log-euclidean` or
    /// `affine-invariant`.
    #[serde(serialize_with = "metric_name")]
    pub metric: Metric,
    /// The distance between C_g and the target at the answer in that metric: for
    /// `frobenius` the relative weighted residual (`compliance_residual`), for the others
    /// ‖log C_g − log C_des‖_F or ‖log(C_des^{-1/2} C_g C_des^{-1/2})‖_F (then equal to
    /// `compliance_residual` too: those distances are already relative).
    pub metric_distance: f64,
    /// The relative compliance residual ‖W_c^{1/2} vec(C_des − C_g)‖ /
    /// ‖W_c^{1/2} vec C_des‖ over the target's stated entries.
    pub compliance_residual: f64,
    /// Configuration residual of eq. (52) (0 without a configuration target).
    pub config_residual: f64,
    /// ‖E‖_∞ at the final state.
    pub equilibrium_residual: f64,
    /// Outer iterations.
    pub outer_iterations: usize,
    /// Inner iterations, all equilibrium solves together.
    pub inner_iterations: usize,
    /// Regulated variables that ended on a bound (names like `kq[2]`).
    pub active_bounds: Vec<String>,
    /// Whether the regulation kept to valid grasps (contacts pushing, inside their
    /// cones, stable).
    pub contact_constraints: bool,
    /// With contact constraints: the constraints that bind at the answer.
    pub binding_constraints: Vec<String>,
    /// The task's terms at the answer (`--task`), in the task's order; empty without a
    /// task.
    pub task: Vec<TaskOutput>,
    /// The relative compliance residual accepted as reached (`--tol`).
    pub tol: f64,
    /// One entry per outer iteration (iteration 0 is the start), ending with the answer.
    pub history: Vec<IterationOutput>,
    /// Whether the answer is a physical grasp.
    #[serde(flatten)]
    pub physics: api::Physics,
    /// The joints' names, in k_q order (for the plot's legend; not serialized).
    #[serde(skip)]
    pub kq_names: Vec<String>,
    /// The synergies' names, in σ order (for the plot's legend; not serialized).
    #[serde(skip)]
    pub sigma_names: Vec<String>,
}

impl RegulateOutput {
    /// The convergence plot of this regulation ([`crate::convergence`]).
    pub fn convergence(&self, title: String) -> Convergence {
        Convergence {
            title,
            history: self.history.clone(),
            tol: Some(self.tol),
            kq_names: self.kq_names.clone(),
            sigma_names: self.sigma_names.clone(),
            residual_labels: None,
        }
    }
}

/// The names of a model's joints (k_q order) and synergies (σ order), as its model file
/// gives them.
pub fn input_names<M: GraspModel>(m: &M) -> (Vec<String>, Vec<String>) {
    let d = m.dims();
    (
        (0..d.n_q)
            .map(|k| api::input_name(m, Part::Kq, k))
            .collect(),
        (0..d.n_s)
            .map(|k| api::input_name(m, Part::Sigma, k))
            .collect(),
    )
}

/// One outer iteration of Algorithm 1 (an entry of [`RegulateOutput::history`]).
#[derive(Debug, Clone, Serialize)]
pub struct IterationOutput {
    /// Trial points evaluated before this one (0: the start).
    pub iteration: usize,
    /// Relative compliance residual in the W_c metric (as `compliance_residual`).
    pub compliance_residual: f64,
    /// Configuration residual of eq. (52) (0 without a configuration target).
    pub config_residual: f64,
    /// The objective l = ½‖r‖² of eq. (52).
    pub objective: f64,
    /// Trust radius of the next step, in scaled parameters (k_q over its bound range,
    /// σ over 1 rad).
    pub trust_radius: f64,
    /// Largest cosine between the residual and a free parameter's Jacobian column.
    pub stationarity: f64,
    /// Regulated variables held on a bound (names like `kq[2]`).
    pub active_bounds: Vec<String>,
    /// With contact constraints: the constraints that block steepest descent here.
    pub active_constraints: Vec<String>,
    /// With contact constraints: the largest violation of a force constraint, N (absent
    /// without contact constraints or when the state is unstable).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub constraint_violation: Option<f64>,
    /// With contact constraints: whether the state is a valid grasp.
    pub valid: bool,
    /// Joint stiffness k_q of the state, N·mm/rad, one per joint (the k_q path).
    pub kq: Vec<f64>,
    /// Synergy references σ of the state, rad relative to q0, one per synergy (the σ path).
    pub sigma: Vec<f64>,
}

impl IterationOutput {
    /// The `-v` line: iteration, residual, trust radius, active bounds and constraints.
    pub fn line(&self) -> String {
        let list = |v: &[String]| {
            if v.is_empty() {
                "-".to_string()
            } else {
                v.join(",")
            }
        };
        format!(
            "iter {:>3}  residual {:.3e}  radius {:.3e}  stationarity {:.2e}  bounds {}  constraints {}{}",
            self.iteration,
            self.compliance_residual,
            self.trust_radius,
            self.stationarity,
            list(&self.active_bounds),
            list(&self.active_constraints),
            if self.valid { "" } else { "  (not valid)" }
        )
    }
}

/// The name of entry `i` of φ_i = [w, k_q, σ] as the output lists it: `w[0]`, `kq[2]`,
/// `sigma[1]` (indices from 0 within each part; [`Style::Element`]).
pub fn input_index_name(d: &Dims, i: usize) -> String {
    let (part, k) = Part::of_side(d, Side::Independent, i)
        .unwrap_or((Part::Sigma, i.saturating_sub(Part::Sigma.offset(d))));
    part.entry(Label::Index(k), Style::Element).to_string()
}

/// The report's history as the output lists it ([`RegulateOutput::history`]), for a model
/// of dimensions `d`; `contact_constraints` as the regulation ran.
pub fn history_output(
    d: &graspc_runtime::Dims,
    rep: &RegulateReport,
    contact_constraints: bool,
) -> Vec<IterationOutput> {
    rep.history
        .iter()
        .map(|h| IterationOutput {
            iteration: h.iteration,
            compliance_residual: h.compliance_residual,
            config_residual: h.config_residual,
            objective: h.objective,
            trust_radius: h.trust_radius,
            stationarity: h.stationarity,
            active_bounds: h
                .active_bounds
                .iter()
                .map(|&i| input_index_name(d, i))
                .collect(),
            active_constraints: h.active_constraints.clone(),
            constraint_violation: (contact_constraints && h.constraint_violation.is_finite())
                .then_some(h.constraint_violation),
            valid: h.constraint_violation == 0.0,
            kq: h.kq.clone(),
            sigma: h.sigma.clone(),
        })
        .collect()
}

/// Parse `--vary`.
pub fn parse_vary(s: &str) -> Result<Vary, Error> {
    let mut parts: Vec<&str> = s.split(',').map(str::trim).collect();
    parts.sort_unstable();
    if let Some(w) = parts.windows(2).find(|w| w[0] == w[1]) {
        return Err(Error::Usage {
            option: "vary".into(),
            message: format!("`{}` is given twice in `{s}`", w[0]),
        });
    }
    // the inputs by their keys ([`Part::key`]), in key order
    let picked: Option<Vec<Part>> = parts.iter().map(|p| Part::from_key(p)).collect();
    match picked.as_deref() {
        Some([Part::Kq]) => Ok(Vary::Kq),
        Some([Part::Sigma]) => Ok(Vary::Sigma),
        Some([Part::Kq, Part::Sigma]) => Ok(Vary::Both),
        _ => Err(Error::Usage {
            option: "vary".into(),
            message: format!("`{s}` is not one of kq, sigma, kq,sigma"),
        }),
    }
}

/// Smallest and largest ‖C_des‖_F accepted (any unit system's compliance lies far inside;
/// beyond, the squared entries of the distance (42), weighted by the length scale, under-
/// or overflow).
pub const TARGET_NORM_RANGE: (f64, f64) = (1e-100, 1e100);

/// Check that a target is usable at all (not bypassed by `--force`): its Frobenius norm
/// lies in [`TARGET_NORM_RANGE`].
pub fn check_target_magnitude(m: &DMatrix<f64>) -> Result<(), String> {
    let scale = m.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
    if scale == 0.0 {
        return Err("the target is zero".into());
    }
    // ‖C‖_F without overflow: scale · ‖C / scale‖_F
    let fro = scale * m.map(|x| x / scale).norm();
    let (lo, hi) = TARGET_NORM_RANGE;
    if !(fro >= lo && fro <= hi) {
        return Err(format!(
            "the target's magnitude ‖C_des‖_F = {} is outside the usable range [{}, {}]",
            Num(fro),
            Num(lo),
            Num(hi)
        ));
    }
    Ok(())
}

/// Check that a target is symmetric positive definite (a compliance must be).
pub fn check_target(m: &DMatrix<f64>) -> Result<(), String> {
    check_target_magnitude(m)?;
    let scale = m.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
    let asym = (m - m.transpose())
        .iter()
        .fold(0.0_f64, |a, x| a.max(x.abs()));
    if asym > 1e-9 * scale {
        return Err(format!(
            "the target is not symmetric (max |C − Cᵀ| = {}); a compliance always is",
            Num(asym)
        ));
    }
    if nalgebra::Cholesky::new(m.clone()).is_none() {
        return Err(
            "the target is not positive definite; a stable grasp's compliance always is".into(),
        );
    }
    Ok(())
}

/// Read a configuration target (eq. 52): JSON with optional arrays `u, f, tau, q, eta`
/// (desired values; `null` entries are free) and an optional `weight` (default 1),
/// applied to each entry divided by its variable scale squared.
pub fn read_config_target<M: GraspModel>(m: &M, file: &Path) -> Result<ConfigTarget, Error> {
    let v = crate::input::read_json(file)?;
    config_target_from_value(m, &v, file)
}

/// The configuration target of eq. (52) from its JSON object (see
/// [`read_config_target`]); errors name `source`.
pub fn config_target_from_value<M: GraspModel>(
    m: &M,
    v: &serde_json::Value,
    source: &Path,
) -> Result<ConfigTarget, Error> {
    let bad = |message: String| Error::InputFile {
        file: source.to_path_buf(),
        message,
    };
    let obj = v
        .as_object()
        .ok_or_else(|| bad("expected a JSON object".into()))?;
    let d = m.dims();
    let weight = match obj.get("weight") {
        None => 1.0,
        Some(w) => w
            .as_f64()
            .filter(|w| w.is_finite() && *w > 0.0)
            .ok_or_else(|| bad("`weight` must be a positive number".into()))?,
    };
    let mut entries = Vec::new();
    for key in obj.keys() {
        let dependent = Part::from_key(key).is_some_and(|p| p.side() == Side::Dependent);
        if key != "weight" && !dependent {
            return Err(bad(format!(
                "unknown field `{key}` (use u, f, tau, q, eta, weight)"
            )));
        }
    }
    for part in Part::DEPENDENT {
        let key = part.key();
        let Some(arr) = obj.get(key) else { continue };
        let arr = arr
            .as_array()
            .ok_or_else(|| bad(format!("`{key}` must be an array")))?;
        if arr.len() != part.len(&d) {
            return Err(bad(format!(
                "`{key}` has {} values, expected {}",
                arr.len(),
                part.len(&d)
            )));
        }
        for (i, x) in arr.iter().enumerate() {
            if x.is_null() {
                continue;
            }
            let val = x
                .as_f64()
                .filter(|v| v.is_finite())
                .ok_or_else(|| bad(format!("`{key}[{i}]` must be a finite number or null")))?;
            let index = part.offset(&d) + i;
            let s = m.variable_scale()[index];
            entries.push(ConfigEntry {
                index,
                desired: val,
                weight: weight / (s * s),
            });
        }
    }
    if entries.is_empty() {
        return Err(bad("the configuration target names no value".into()));
    }
    Ok(ConfigTarget { entries })
}

/// Regulate from the model's initial state (solved for the start stiffness first).
#[allow(clippy::too_many_arguments)]
pub fn regulate<M: GraspModel>(
    m: &M,
    evaluation: Evaluation,
    target: &Target,
    vary: Vary,
    start: &Inputs,
    config: Option<&ConfigTarget>,
    opts: &RegulateOptions,
) -> Result<(RegulateOutput, RegulateReport), Error>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let d = m.dims();
    let phi_i0 = api::initial_phi_i(m, start)?;
    let mut phi_d0 = OVector::<f64, M::D>::zeros_generic(m.dim_d(), U1);
    m.initial_phi_d(&mut phi_d0);
    let phi_d0 = phi_d0.as_slice();
    let chart0 = Chart::initial(m);
    let named = |e| api::named(m, e, &chart0, phi_d0, &phi_i0);
    let start = graspc_runtime::Point::from_slices(m, chart0, phi_d0, &phi_i0).map_err(named)?;
    let rep = graspc_runtime::regulate::regulate(m, &start, &target.values, vary, config, opts)
        .map_err(named)?;
    let active = rep
        .active_bounds
        .iter()
        .map(|&i| input_index_name(&d, i))
        .collect();
    let history = history_output(&d, &rep, opts.contact_constraints);
    let named = |e| api::named(m, e, &rep.chart, rep.phi_d.as_slice(), rep.phi_i.as_slice());
    let point = graspc_runtime::Point::from_slices(
        m,
        rep.chart,
        rep.phi_d.as_slice(),
        rep.phi_i.as_slice(),
    )
    .map_err(named)?;
    let mut r = OVector::<f64, M::D>::zeros_generic(m.dim_d(), U1);
    m.residual(&point.chart, &point.phi_d, &point.phi_i, &mut r);
    let physics = api::physics(m, &point).map_err(named)?;
    let out = RegulateOutput {
        contact_constraints: opts.contact_constraints,
        binding_constraints: rep.binding_constraints.clone(),
        physics,
        model: m.name().to_string(),
        evaluation,
        stop: Stop(rep.stop),
        state: State::from_phi(&d, &rep.chart, rep.phi_d.as_slice(), rep.phi_i.as_slice())
            .with_actual_synergies(m.synergy_compliance()),
        compliance: rep.compliance.clone(),
        stiffness: rep.compliance.clone().try_inverse(),
        target_form: opts.target_form,
        target: target.clone(),
        metric: opts.metric,
        metric_distance: rep.compliance_residual,
        compliance_residual: rep.compliance_residual,
        config_residual: rep.config_residual,
        equilibrium_residual: r.iter().fold(0.0_f64, |a, x| a.max(x.abs())),
        outer_iterations: rep.outer_iterations,
        inner_iterations: rep.inner_iterations,
        active_bounds: active,
        task: task_output(m, &opts.task, &rep.compliance),
        tol: opts.tol.max(opts.accept_tol),
        history,
        kq_names: input_names(m).0,
        sigma_names: input_names(m).1,
    };
    Ok((out, rep))
}

/// The start values of the regulated parameters must lie inside their bounds (eq. 42's
/// box): `kq_start[f1_j3] = 1000 is above kq_max = 400`.
fn check_start<M: GraspModel>(m: &M, vary: Vary, start: &Inputs) -> Result<(), Error> {
    let phi_i = api::initial_phi_i_as(m, start, "kq_start")?;
    let d = m.dims();
    let (kq, sigma) = (&phi_i[Part::Kq.range(&d)], &phi_i[Part::Sigma.range(&d)]);
    let option = if start.kq.is_some() {
        "kq_start"
    } else {
        "model kq"
    };
    let locked = m.locked();
    if vary == Vary::Kq && !locked.is_empty() && locked.iter().all(|&l| l) {
        return Err(Error::Usage {
            option: "vary".into(),
            message: "every joint is locked, so no k_q has an effect: vary sigma instead".into(),
        });
    }
    if matches!(vary, Vary::Kq | Vary::Both)
        && let Some(message) = api::kq_outside_bounds(m, "kq_start", kq)
    {
        return Err(Error::Usage {
            option: option.into(),
            message,
        });
    }
    if let (Vary::Sigma | Vary::Both, Some((lo, hi))) = (vary, m.sigma_bounds()) {
        for s in 0..d.n_s {
            let v = sigma[s];
            if !(v >= lo[s] && v <= hi[s]) {
                return Err(Error::Usage {
                    option: "model sigma bounds".into(),
                    message: format!(
                        "the start sigma[{}] = {} is outside [sigma_min, sigma_max] = [{}, {}]",
                        api::input_name(m, Part::Sigma, s),
                        Num(v),
                        Num(lo[s]),
                        Num(hi[s])
                    ),
                });
            }
        }
    }
    Ok(())
}

/// The tolerance the CLI accepts when no `--tol` is given for the full-precision case:
/// the runtime's exact-match default, which a reachable target meets to 1e-13..1e-15
/// (`graspc paper`), so it asks for no more than the method delivers.
pub const EXACT_TOL: f64 = 1e-10;

/// Half a unit in the last printed digit of a decimal number (`7.1929` → 5e-5,
/// `1.2e-3` → 5e-5, `350` → 0.5); a printed zero is taken as exact (a structural
/// zero of the compliance, such as C12 of a symmetric grasp).
pub(crate) fn half_unit(token: &str) -> Option<f64> {
    let t = token.trim().trim_start_matches(['+', '-']);
    let v: f64 = t.parse().ok()?;
    if v == 0.0 {
        return Some(0.0);
    }
    let (mant, exp) = match t.find(['e', 'E']) {
        Some(k) => (&t[..k], t[k + 1..].parse::<i32>().ok()?),
        None => (t, 0),
    };
    let decimals = mant.find('.').map_or(0, |k| mant.len() - k - 1) as i32;
    Some(0.5 * 10f64.powi(exp - decimals))
}

/// The regulation target of a [`RegulateRequest`].
#[derive(Debug, Clone)]
pub enum TargetSpec {
    /// As `--target` takes it: a JSON file of nested rows, or the flattening (its
    /// printed digits set the default tolerance).
    Text(String),
    /// The full n_u × n_u matrix (full precision: the default tolerance is
    /// [`EXACT_TOL`]).
    Matrix(DMatrix<f64>),
    /// The n_u × n_u entries, `None` where free (full precision).
    Entries(DMatrix<Option<f64>>),
    /// No compliance target: a task alone ([`RegulateRequest::task`]) states what C_g
    /// must be.
    Free,
}

/// The task of a [`RegulateRequest`] (directions and bounds, [`read_task`]).
#[derive(Debug, Clone)]
pub enum TaskSpec {
    /// A JSON file as `--task` takes it.
    File(PathBuf),
    /// The same list, already parsed.
    Value(serde_json::Value),
}

/// The configuration target of a [`RegulateRequest`] (eq. 52).
#[derive(Debug, Clone)]
pub enum ConfigSpec {
    /// A JSON file as `--config-target` takes it.
    File(PathBuf),
    /// The same object, already parsed.
    Value(serde_json::Value),
}

/// Everything `regulate` takes: the command line's options, usable from the library
/// (run it with [`api::with_model`] or [`crate::loaded::LoadedModel::run`]).
#[derive(Debug, Clone)]
pub struct RegulateRequest {
    /// `--tol`: relative compliance residual accepted as reached.
    pub tol: Option<f64>,
    /// `--max-iter`.
    pub max_iter: Option<usize>,
    /// `--target`.
    pub target: TargetSpec,
    /// `--vary`.
    pub vary: Vary,
    /// The start: `--kq-start`, `--sigma-start` (and w).
    pub start: Inputs,
    /// `--config-target`.
    pub config: Option<ConfigSpec>,
    /// `--force`: accept a target that is not symmetric positive definite.
    pub force: bool,
    /// The weighting W_c of the distance (42) (`weights`, `weights_file`).
    pub weights: Weights,
    /// The block of C_g the target states (`target_block`).
    pub block: TargetBlock,
    /// Whether the target is the stiffness K_g = C_g⁻¹ (`target_stiffness`; with a
    /// block, the block of K_g) rather than C_g.
    pub stiffness: bool,
    /// `--contact-constraints` / `--no-contact-constraints` / neither.
    pub constraints: Option<bool>,
    /// `--metric`: the distance minimised (default the paper's Frobenius distance).
    pub metric: Metric,
    /// `--task`: directional compliances and bounds; its equalities join the target's
    /// residual (or, with [`TargetSpec::Free`], are the residual), its bounds are
    /// constraints.
    pub task: Option<TaskSpec>,
}

impl RegulateRequest {
    /// A request with the command line's defaults.
    pub fn new(target: TargetSpec, vary: Vary) -> Self {
        RegulateRequest {
            tol: None,
            max_iter: None,
            target,
            vary,
            start: Inputs::default(),
            config: None,
            force: false,
            weights: Weights::Scaled,
            block: TargetBlock::Full,
            stiffness: false,
            constraints: None,
            metric: Metric::Frobenius,
            task: None,
        }
    }
}

/// Parse `--metric`: `frobenius`, `log-euclidean` or `affine-invariant`.
pub fn parse_metric(s: &str) -> Result<Metric, Error> {
    Metric::from_name(s).ok_or_else(|| Error::Usage {
        option: "metric".into(),
        message: format!("`{s}` is not one of frobenius, log-euclidean, affine-invariant"),
    })
}

/// The checks of a non-Frobenius metric's request: a full target, stated as a
/// compliance, with the default weighting (the metric takes none).
fn check_metric(
    metric: Metric,
    target: &Target,
    stiffness: bool,
    weights: &Weights,
) -> Result<(), Error> {
    if metric == Metric::Frobenius {
        return Ok(());
    }
    let refuse = |why: &str| {
        Err(Error::Usage {
            option: "metric".into(),
            message: format!("{} {why}", metric.name()),
        })
    };
    if !target.is_full() {
        return refuse(
            "needs a full target: a distance between SPD matrices is not defined on some of their entries (use frobenius for a block or free entries)",
        );
    }
    if stiffness {
        return refuse(
            "takes the target as a compliance: its distance is the same between K_g and K_des as between C_g and C_des, so give C_des = K_des⁻¹",
        );
    }
    if *weights != Weights::Scaled {
        return refuse(
            "takes no weights (they weigh the frobenius distance; this one does not depend on units)",
        );
    }
    Ok(())
}

/// The default tolerance of a typed target in a non-Frobenius metric: the distance from
/// C_des to C_des + H, H the half-units of the stated entries' printed digits (the
/// rounding the digits leave, as a distance); `None` without halves or when C_des + H is
/// not positive definite.
fn printed_metric_tolerance(metric: Metric, target: &Target, h: &PrintedHalves) -> Option<f64> {
    let n = target.dim();
    let mut moved = target.values.clone();
    for k in 0..n * n {
        moved[k] += h[k]?;
    }
    graspc_runtime::regulate::spd_distance(metric, target.values.as_slice(), moved.as_slice(), n)
}

/// The contact-constraint choice of `--contact-constraints` / `--no-contact-constraints`:
/// on, off, or (neither flag) the model's default.
pub fn constraint_choice(on: bool, off: bool) -> Option<bool> {
    if on {
        Some(true)
    } else if off {
        Some(false)
    } else {
        None
    }
}

/// Whether any contact of the model declares a friction coefficient (then `regulate`
/// keeps to valid grasps unless told otherwise).
pub fn declares_friction<M: GraspModel>(m: &M) -> bool {
    (0..m.n_contacts()).any(|i| m.contact(i).is_some_and(|c| c.friction.is_some()))
}

impl api::Job for RegulateRequest {
    type Output = Result<RegulateOutput, Error>;
    fn run<M: GraspModel>(self, m: &M, ev: Evaluation) -> Self::Output
    where
        DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
    {
        self.run_ref(m, ev)
    }
}

impl RegulateRequest {
    /// Run on `m` (the [`api::Job`] without consuming the request: sweeps reuse it).
    pub fn run_ref<M: GraspModel>(&self, m: &M, ev: Evaluation) -> Result<RegulateOutput, Error>
    where
        DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
    {
        let contact_constraints = self.constraints.unwrap_or_else(|| declares_friction(m));
        if let Some(k) = self.max_iter {
            // checked before anything is solved or reserved: the history is preallocated
            // for max_iter + 1 records (README: a value beyond the limit is bad usage)
            let limit = graspc_runtime::regulate::max_iter_limit(m, self.vary, contact_constraints);
            if k > limit {
                return Err(Error::Usage {
                    option: "max_iter".into(),
                    message: format!(
                        "{k} is above the limit {limit} for this model (at most {} outer iterations, and the preallocated iteration history within {} MiB)",
                        graspc_runtime::regulate::MAX_ITER_LIMIT,
                        graspc_runtime::regulate::HISTORY_BUDGET_BYTES >> 20
                    ),
                });
            }
        }
        let task = match &self.task {
            Some(TaskSpec::File(f)) => read_task(m, f)?,
            Some(TaskSpec::Value(v)) => task_from_value(m, v, Path::new("task"))?,
            None => Vec::new(),
        };
        if !task.is_empty() && (self.stiffness || self.metric != Metric::Frobenius) {
            return Err(Error::Usage {
                option: "task".into(),
                message: "a task takes the compliance form (no target_stiffness) and the frobenius metric".into(),
            });
        }
        let alone = matches!(self.target, TargetSpec::Free);
        if alone && task.is_empty() {
            return Err(Error::Usage {
                option: "target".into(),
                message: "no target and no task: nothing to regulate towards".into(),
            });
        }
        let (target, halves) = if alone {
            let n = m.dims().n_u;
            let free =
                Target::from_entries(&DMatrix::from_element(n, n, None)).map_err(|message| {
                    Error::Usage {
                        option: "target".into(),
                        message,
                    }
                })?;
            (free, None)
        } else {
            self.target(m)?
        };
        if !alone && target.n_stated() == 0 {
            return Err(Error::Usage {
                option: "target".into(),
                message: "every entry of the target is free: nothing to regulate towards".into(),
            });
        }
        if !alone && let Err(message) = check_target_magnitude(&target.values) {
            return Err(Error::Usage {
                option: "target".into(),
                message,
            });
        }
        check_start(m, self.vary, &self.start)?;
        let mut forced = None;
        if !alone && let Err(msg) = target.check() {
            if self.force {
                forced = Some(format!("{msg}; regulated towards it anyway (forced)"));
            } else {
                return Err(Error::Usage {
                    option: "target".into(),
                    message: format!("{msg} (set `force` to regulate towards it anyway)"),
                });
            }
        }
        check_metric(self.metric, &target, self.stiffness, &self.weights)?;
        let form = if self.stiffness {
            TargetForm::Stiffness
        } else {
            TargetForm::Compliance
        };
        let usage = |message: String| Error::Usage {
            option: "weights".into(),
            message,
        };
        let (diagonal, factor, printed) = match &self.weights {
            // a task alone: no compliance entry weighs anything
            _ if alone => (Some(vec![0.0; target.dim() * target.dim()]), None, None),
            Weights::Full(w) => {
                let (r, printed) = target.weight_factor(w, halves.as_ref()).map_err(usage)?;
                (None, Some(r), printed)
            }
            other => {
                let w = target.compliance_weights(m, other, form).map_err(usage)?;
                let printed = match self.metric {
                    Metric::Frobenius => halves.and_then(|h| printed_tolerance(&target, &h, &w)),
                    metric => halves.and_then(|h| printed_metric_tolerance(metric, &target, &h)),
                };
                (Some(w), None, printed)
            }
        };
        let config = match &self.config {
            Some(ConfigSpec::File(f)) => Some(read_config_target(m, f)?),
            Some(ConfigSpec::Value(v)) => {
                Some(config_target_from_value(m, v, Path::new("config_target"))?)
            }
            None => None,
        };
        if let Some(t) = self.tol
            && !(t.is_finite() && t >= 0.0)
        {
            return Err(Error::Usage {
                option: "tol".into(),
                message: format!("`{}` must be a finite number ≥ 0", Num(t)),
            });
        }
        let defaults = RegulateOptions::default();
        let tol = self
            .tol
            .unwrap_or_else(|| printed.map_or(EXACT_TOL, |t| t.max(EXACT_TOL)));
        // the default weighting of a full target is the runtime's own (the same numbers)
        let default_weights =
            target.is_full() && self.weights == Weights::Scaled && form == TargetForm::Compliance;
        let opts = RegulateOptions {
            compliance_weights: diagonal.filter(|_| !default_weights),
            compliance_weight_factor: factor,
            contact_constraints,
            target_form: form,
            metric: self.metric,
            tol: tol.min(defaults.tol),
            accept_tol: tol,
            max_iter: self.max_iter.unwrap_or(defaults.max_iter),
            task,
            ..defaults
        };
        let (mut out, _) = regulate(
            m,
            ev,
            &target,
            self.vary,
            &self.start,
            config.as_ref(),
            &opts,
        )?;
        // the forced target's defect is part of the answer (its warnings)
        out.physics.warnings.splice(0..0, forced);
        if matches!(self.vary, Vary::Kq | Vary::Both) {
            let locked: Vec<String> = (0..m.dims().n_q)
                .filter(|&k| m.locked().get(k).copied().unwrap_or(false))
                .map(|k| api::input_name(m, Part::Kq, k))
                .collect();
            if !locked.is_empty() {
                out.physics.warnings.push(format!(
                    "k_q of the locked joints {} has no effect and is not varied",
                    locked.join(", ")
                ));
            }
        }
        Ok(out)
    }
}

impl RegulateRequest {
    /// The target as stated (its block applied), and the half-units of its printed digits
    /// when it was typed.
    fn target<M: GraspModel>(&self, m: &M) -> Result<(Target, Option<PrintedHalves>), Error> {
        let n = m.dims().n_u;
        let inside = self.block.coordinates(m);
        let usage = |message: String| Error::Usage {
            option: "target".into(),
            message,
        };
        let idx: Vec<usize> = (0..n).filter(|&i| inside[i]).collect();
        // an n × n matrix, or (with a block) the block's own k × k, in n × n entries
        let embed = |e: &DMatrix<Option<f64>>| -> Result<DMatrix<Option<f64>>, Error> {
            let (r, c) = e.shape();
            if r == n && c == n {
                Ok(e.clone())
            } else if r == idx.len() && c == idx.len() {
                let mut full = DMatrix::from_element(n, n, None);
                for (a, &i) in idx.iter().enumerate() {
                    for (b, &j) in idx.iter().enumerate() {
                        full[(i, j)] = e[(a, b)];
                    }
                }
                Ok(full)
            } else {
                let block = if idx.len() == n {
                    String::new()
                } else {
                    format!(", or {0}×{0} for the block", idx.len())
                };
                Err(usage(format!(
                    "the target must be {n}×{n} (n_u = {n}){block}, found {r}×{c}"
                )))
            }
        };
        match &self.target {
            TargetSpec::Text(t) => {
                let (target, halves) = parse_typed_target(m, t, self.block)?;
                Ok((target, Some(halves)))
            }
            TargetSpec::Matrix(t) => {
                if t.iter().any(|x| !x.is_finite()) {
                    return Err(usage("the target has non-finite entries".into()));
                }
                let e = embed(&t.map(Some))?;
                let t = Target::from_entries(&e).map_err(usage)?;
                Ok((t.restricted(&inside), None))
            }
            TargetSpec::Entries(e) => {
                let t = Target::from_entries(&embed(e)?).map_err(usage)?;
                Ok((t.restricted(&inside), None))
            }
            TargetSpec::Free => Err(usage("no target".into())),
        }
    }
}

fn metric_name<S: serde::Serializer>(m: &Metric, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_str(m.name())
}

fn form_name<S: serde::Serializer>(f: &TargetForm, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_str(match f {
        TargetForm::Compliance => "compliance",
        TargetForm::Stiffness => "stiffness",
    })
}

/// What one convergence plot shows.
#[derive(Debug, Clone, Default)]
pub struct Convergence {
    /// The title: a line naming the model and the experiment, optionally a second (after
    /// a newline) with the outcome.
    pub title: String,
    /// The regulation's history, one entry per outer iteration from the start
    /// ([`RegulateOutput::history`]).
    pub history: Vec<IterationOutput>,
    /// The relative compliance residual accepted as reached, drawn as a dashed line.
    pub tol: Option<f64>,
    /// Names of the joints (k_q legend), one per entry of each record's `kq`.
    pub kq_names: Vec<String>,
    /// Names of the synergies (σ legend), one per entry of each record's `sigma`.
    pub sigma_names: Vec<String>,
    /// What the first panel's `compliance_residual` series is when it is not the
    /// compliance residual: (legend, panel title, axis) — the preload's largest friction
    /// usage.
    pub residual_labels: Option<[String; 3]>,
}
