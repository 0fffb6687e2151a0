//! The optimizer of Algorithm 1's outer loop (after OpEn's cache / engine / optimizer):
//! the loop on a [`RegulateWorkspace`] that runs the engine's steps (`engine`), holds its
//! stops ([`OuterStop`]) and its history ([`IterationRecord`]), and the owned report of
//! the `regulate` convenience.

// Index loops over parameters read best beside the bounds and scales they index.
#![allow(clippy::needless_range_loop)]

use alloc::format;
use alloc::string::{String, ToString};
use alloc::vec::Vec;
use nalgebra::{DMatrix, DVector, DefaultAllocator};

use super::engine::{Engine, Progress, distinct};
use super::workspace::{
    ConstraintId, ContactConstraint, History, RegulateWorkspace, State, mismatch,
};
use super::{ConfigTarget, RegulateOptions, Vary};
use crate::chart::Chart;
use crate::errors::RuntimeError;
use crate::eval::check_model;
use crate::linalg::sqrt;
use crate::model::{GraspModel, ModelAllocator};
use crate::point::ModelPoint;
use crate::validity::FORCE_TOLERANCE;

/// Why [`regulate`] stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum OuterStop {
    /// The target was reached (see [`RegulateOptions::tol`]).
    Converged,
    /// A local minimum that does not reach the target, with parameters held on their
    /// bounds ([`RegulateReport::active_bounds`]).
    StationaryOnBounds,
    /// A local minimum inside the box that does not reach the target.
    Stationary,
    /// `max_iter` iterations without converging.
    IterationLimit,
    /// The equilibrium could not be solved at the start, or at any trial point near the
    /// current one: the report holds the best state.
    InnerFailure,
    /// The trust radius collapsed without meeting a stationarity test (typically the
    /// limit of precision of C_g).
    Stalled,
    /// With contact constraints: the closest valid grasp, a local minimum with contact
    /// constraints binding ([`RegulateReport::binding_constraints`]).
    StationaryOnConstraints,
    /// With contact constraints: no valid grasp was found from the start (the start
    /// violates the constraints and no step restored them); the report holds the least
    /// violating state.
    NoValidGrasp,
}

impl OuterStop {
    /// Whether the target was reached.
    pub fn converged(self) -> bool {
        self == OuterStop::Converged
    }

    /// The stop as one snake-case word (`converged`, `stationary_on_bounds`,
    /// `stationary`, `iteration_limit`, `inner_failure`, `stalled`,
    /// `stationary_on_constraints`, `no_valid_grasp`): the `stop_reason` of the CLI's
    /// JSON.
    pub fn name(self) -> &'static str {
        match self {
            OuterStop::Converged => "converged",
            OuterStop::StationaryOnBounds => "stationary_on_bounds",
            OuterStop::Stationary => "stationary",
            OuterStop::IterationLimit => "iteration_limit",
            OuterStop::InnerFailure => "inner_failure",
            OuterStop::Stalled => "stalled",
            OuterStop::StationaryOnConstraints => "stationary_on_constraints",
            OuterStop::NoValidGrasp => "no_valid_grasp",
        }
    }

    /// Every stop, in declaration order.
    pub const ALL: [OuterStop; 8] = [
        OuterStop::Converged,
        OuterStop::StationaryOnBounds,
        OuterStop::Stationary,
        OuterStop::IterationLimit,
        OuterStop::InnerFailure,
        OuterStop::Stalled,
        OuterStop::StationaryOnConstraints,
        OuterStop::NoValidGrasp,
    ];
}

/// The outcome of [`RegulateWorkspace::run`] (the returned state itself stays in the
/// workspace: [`RegulateWorkspace::phi_d`], [`RegulateWorkspace::phi_i`], ...).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RegulateSummary {
    /// Why it stopped.
    pub stop: OuterStop,
    /// Outer iterations (trial points evaluated).
    pub outer_iterations: usize,
    /// Inner iterations, in total.
    pub inner_iterations: usize,
    /// Relative compliance residual in the W_c metric (see [`RegulateOptions::tol`]).
    pub compliance_residual: f64,
    /// ‖C_des − C_g‖_F / ‖C_des‖_F, unweighted.
    pub compliance_residual_raw: f64,
    /// max √w |φ_m − φ_des| over the configuration terms (0 without them).
    pub config_residual: f64,
    /// The objective l = ½ ‖r‖² (eq. 52).
    pub objective: f64,
    /// Largest |∇_k l| / (max(‖J_k‖, 1) ‖r‖) over the free parameters.
    pub stationarity: f64,
    /// With contact constraints: the largest violation at the returned state, N.
    pub constraint_violation: f64,
    /// With contact constraints: the returned state is unstable (binds "stability").
    pub unstable: bool,
}

/// The outcome of [`regulate`].
#[derive(Debug, Clone, PartialEq)]
pub struct RegulateReport {
    /// Why it stopped ([`RegulateReport::converged`]: whether the target was reached).
    pub stop: OuterStop,
    /// Outer iterations (trial points evaluated).
    pub outer_iterations: usize,
    /// Inner iterations, in total.
    pub inner_iterations: usize,
    /// Dependent variables at the returned (best) state (rotation coordinates 0 for a
    /// model with a rotation chart).
    pub phi_d: DVector<f64>,
    /// The chart of the returned state: its orientation ([`Chart::NONE`] without one).
    pub chart: Chart,
    /// Independent variables at the returned state (the regulated k_q / σ inside).
    pub phi_i: DVector<f64>,
    /// C_g at the returned state (NaN if even the start could not be equilibrated).
    pub compliance: DMatrix<f64>,
    /// Relative compliance residual in the W_c metric (see [`RegulateOptions::tol`]).
    pub compliance_residual: f64,
    /// ‖C_des − C_g‖_F / ‖C_des‖_F, unweighted (mixes units when u has angles).
    pub compliance_residual_raw: f64,
    /// max √w |φ_m − φ_des| over the configuration terms (0 without them).
    pub config_residual: f64,
    /// The objective l = ½ ‖r‖² (eq. 52).
    pub objective: f64,
    /// Largest |∇_k l| / (max(‖J_k‖, 1) ‖r‖) over the free parameters at the returned
    /// state (see [`RegulateOptions::gradient_tol`]).
    pub stationarity: f64,
    /// Indices into φ_i of the parameters held on a bound (gradient pointing outward).
    pub active_bounds: Vec<usize>,
    /// With contact constraints: the constraints that bind at the returned state, e.g.
    /// `index_tip: pushing (f_n >= 0 N)` or `stability`.
    pub binding_constraints: Vec<String>,
    /// With contact constraints: the largest violation at the returned state, N (0 when
    /// every contact constraint holds; +∞ when it is unstable).
    pub constraint_violation: f64,
    /// One record per outer iteration, in order: the state the loop stands at when it
    /// decides on the next trial point (iteration 0 is the start), ending with the
    /// returned state.
    pub history: Vec<IterationRecord>,
}

impl RegulateReport {
    /// Whether the target was reached (`stop == OuterStop::Converged`).
    pub fn converged(&self) -> bool {
        self.stop.converged()
    }
}

/// The outer loop's state at the top of one iteration (see [`RegulateReport::history`]):
/// the one record type of the history, generic over how its lists are held. Owned in a
/// [`RegulateReport`] (the defaults: φ_i indices, constraint names, values), borrowed from
/// the workspace as an [`IterationView`] (slices, constraints as [`ConstraintId`]s), and
/// stored in the workspace's flat buffers with the lengths of its lists in their place
/// (the lists, k_q and σ at the record's fixed stride).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IterationRecord<B = Vec<usize>, C = Vec<String>, V = Vec<f64>> {
    /// Trial points evaluated before this record (0: the start).
    pub iteration: usize,
    /// Relative compliance residual in the W_c metric (see [`RegulateOptions::tol`]).
    pub compliance_residual: f64,
    /// max √w |φ_m − φ_des| over the configuration terms (0 without them).
    pub config_residual: f64,
    /// Objective l = ½ ‖r‖² (eq. 52).
    pub objective: f64,
    /// Trust radius for the next step, in scaled parameters.
    pub trust_radius: f64,
    /// Stationarity measure (see [`RegulateOptions::gradient_tol`]).
    pub stationarity: f64,
    /// Indices into φ_i of the parameters held on a bound.
    pub active_bounds: B,
    /// With contact constraints: the active constraints that block steepest descent.
    pub active_constraints: C,
    /// With contact constraints: the largest violation, N (0 when all hold, +∞ unstable).
    pub constraint_violation: f64,
    /// Joint stiffness k_q of the state, N·mm/rad (the path of the regulated k_q).
    pub kq: V,
    /// Synergy references σ of the state, rad, relative to q_0 (the path of σ).
    pub sigma: V,
}

/// One record of the history borrowed from the workspace
/// ([`RegulateWorkspace::history`]).
pub type IterationView<'a> = IterationRecord<&'a [usize], &'a [ConstraintId], &'a [f64]>;

/// One record as the workspace stores it: the number of parameters on a bound and of
/// active constraints (the lists themselves, k_q and σ, live in the history's
/// fixed-stride buffers).
pub(crate) type StoredRecord = IterationRecord<usize, usize, ()>;

impl<B, C, V> IterationRecord<B, C, V> {
    /// The same record with its lists mapped (the scalars copied): the bounds, the
    /// constraints, k_q and σ.
    pub fn map<B2, C2, V2>(
        self,
        bounds: impl FnOnce(B) -> B2,
        constraints: impl FnOnce(C) -> C2,
        kq: impl FnOnce(V) -> V2,
        sigma: impl FnOnce(V) -> V2,
    ) -> IterationRecord<B2, C2, V2> {
        IterationRecord {
            iteration: self.iteration,
            compliance_residual: self.compliance_residual,
            config_residual: self.config_residual,
            objective: self.objective,
            trust_radius: self.trust_radius,
            stationarity: self.stationarity,
            active_bounds: bounds(self.active_bounds),
            active_constraints: constraints(self.active_constraints),
            constraint_violation: self.constraint_violation,
            kq: kq(self.kq),
            sigma: sigma(self.sigma),
        }
    }
}

/// What the stop tests read at the top of an iteration ([`stop_test`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Standing {
    /// The target is reached ([`RegulateOptions::tol`], `config_tol`, `objective_tol`).
    pub(crate) converged: bool,
    /// With contact constraints: the state violates them.
    pub(crate) violated: bool,
    /// The stationarity measure ([`RegulateOptions::gradient_tol`]).
    pub(crate) stationarity: f64,
    /// Active contact constraints block the steepest descent.
    pub(crate) blocked: bool,
    /// Parameters are held on their bounds.
    pub(crate) on_bounds: bool,
    /// The trust radius fell below `step_tol · (1 + ‖p̃‖)`.
    pub(crate) collapsed: bool,
}

/// The stop of the loop at the current state after `outer` trial points, `failures` of
/// them in a row with a failed inner solve, if any (docs/design.md, "Algorithm 1": the
/// loop always says why it stopped). In order: the target reached at a valid state;
/// a stationary valid state (on the constraints, on the bounds or inside); the
/// iteration limit; a collapsed radius, which names what stopped it.
pub(crate) fn stop_test(
    s: &Standing,
    opts: &RegulateOptions,
    outer: usize,
    failures: usize,
) -> Option<OuterStop> {
    if s.converged && !s.violated {
        return Some(OuterStop::Converged);
    }
    let stationary = if s.blocked {
        OuterStop::StationaryOnConstraints
    } else if s.on_bounds {
        OuterStop::StationaryOnBounds
    } else {
        OuterStop::Stationary
    };
    if s.stationarity <= opts.gradient_tol && !s.violated {
        return Some(stationary);
    }
    if outer >= opts.max_iter {
        return Some(OuterStop::IterationLimit);
    }
    if !s.collapsed {
        return None;
    }
    Some(if s.violated {
        OuterStop::NoValidGrasp
    } else if failures > 0 {
        OuterStop::InnerFailure
    } else if s.stationarity <= sqrt(opts.gradient_tol) {
        // no step decreases l any more and the gradient is small to within the accuracy
        // of the finite-difference derivative of C_g (≈ √tol): a minimum at the limit
        // of precision, not a failure
        stationary
    } else if s.blocked {
        // every descent direction is blocked by a contact constraint
        OuterStop::StationaryOnConstraints
    } else {
        OuterStop::Stalled
    })
}

/// A stationary or stalled stop whose answer is within [`RegulateOptions::accept_tol`]
/// (relative compliance residual `rc`, configuration residual `cfg`, a `valid` state)
/// counts as converged; every other stop stays.
pub(crate) fn accepted_stop(
    stop: OuterStop,
    rc: f64,
    cfg: f64,
    valid: bool,
    opts: &RegulateOptions,
) -> OuterStop {
    match stop {
        OuterStop::Stationary
        | OuterStop::StationaryOnBounds
        | OuterStop::StationaryOnConstraints
        | OuterStop::Stalled
            if rc <= opts.accept_tol && cfg <= opts.config_tol && valid =>
        {
            OuterStop::Converged
        }
        other => other,
    }
}

/// The summary of a start the inner loop could not equilibrate.
fn failed_start(inner_iterations: usize) -> RegulateSummary {
    RegulateSummary {
        stop: OuterStop::InnerFailure,
        outer_iterations: 0,
        inner_iterations,
        compliance_residual: f64::NAN,
        compliance_residual_raw: f64::NAN,
        config_residual: f64::NAN,
        objective: f64::NAN,
        stationarity: f64::NAN,
        constraint_violation: f64::NAN,
        unstable: false,
    }
}

/// What the stop tests read at the engine's current state, with the stationarity
/// measure `cos_max` and the radius of `it`.
fn standing<M: GraspModel>(eng: &Engine<'_, M>, it: &Progress, cos_max: f64) -> Standing
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let d = eng.pb.d;
    let st = eng.current();
    let np = d.params.len();
    let zn = sqrt(
        (0..np)
            .map(|k| {
                let z = st.point.phi_i[d.params[k]] / d.scale[k];
                z * z
            })
            .sum::<f64>(),
    );
    Standing {
        converged: eng.pb.converged(st),
        violated: d.constrained() && st.violation() > 0.0,
        stationarity: cos_max,
        blocked: !eng.b.act.is_empty(),
        on_bounds: eng.b.fixed[..np].iter().any(|&x| x),
        collapsed: it.radius < d.opts.step_tol * (1.0 + zn),
    }
}

/// The history record of the engine's current state (the top of an iteration).
fn record<M: GraspModel>(hist: &mut History, eng: &Engine<'_, M>, it: &Progress, cos_max: f64)
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let d = eng.pb.d;
    let (st, b) = (eng.current(), &*eng.b);
    let cons_on = d.constrained();
    let (rc, _, cfg) = eng.pb.measures(st);
    let [_, k_off, s_off] = d.dims.i_offsets();
    let (n_q, n_s) = (d.dims.n_q, d.dims.n_s);
    let cons = &st.cons;
    hist.push(
        IterationRecord {
            iteration: it.outer,
            compliance_residual: rc,
            config_residual: cfg,
            objective: st.obj,
            trust_radius: it.radius,
            stationarity: cos_max,
            active_bounds: 0,
            active_constraints: 0,
            constraint_violation: if cons_on { st.violation() } else { 0.0 },
            kq: (),
            sigma: (),
        },
        (0..d.params.len())
            .filter(|&k| b.fixed[k])
            .map(|k| d.params[k]),
        distinct(b.act.iter().filter(|_| cons_on).map(|&k| ConstraintId {
            contact: cons.contact(k),
            kind: ContactConstraint::from(cons.kind(k)),
        })),
        &st.point.phi_i.as_slice()[k_off..k_off + n_q],
        &st.point.phi_i.as_slice()[s_off..s_off + n_s],
    );
}

/// The constraints that bind at the returned state, into `binding`: the violated ones
/// when no valid grasp was found, else the active ones.
fn binding_constraints<M: GraspModel>(
    st: &State<M>,
    act: &[usize],
    stop: OuterStop,
    binding: &mut Vec<ConstraintId>,
) where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let id = |k: usize| ConstraintId {
        contact: st.cons.contact(k),
        kind: ContactConstraint::from(st.cons.kind(k)),
    };
    if stop == OuterStop::NoValidGrasp {
        binding.extend(distinct(
            (0..st.cons.len())
                .filter(|&k| st.cons.values()[k] < -FORCE_TOLERANCE)
                .map(id),
        ));
    } else {
        binding.extend(distinct(act.iter().map(|&k| id(k))));
    }
}

/// The summary of the loop's `stop` at the engine's current state (the returned one),
/// with its parameters on a bound and binding constraints into the workspace's lists.
fn finish<M: GraspModel>(
    eng: &Engine<'_, M>,
    (stop, cos_max): (OuterStop, f64),
    it: &Progress,
    active_bounds: &mut Vec<usize>,
    binding: &mut Vec<ConstraintId>,
) -> RegulateSummary
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let d = eng.pb.d;
    let (st, b) = (eng.current(), &*eng.b);
    let cons_on = d.constrained();
    let (rc, raw, cfg) = eng.pb.measures(st);
    let valid = !(cons_on && st.violation() > 0.0);
    let stop = accepted_stop(stop, rc, cfg, valid, &d.opts);
    let np = d.params.len();
    active_bounds.extend((0..np).filter(|&k| b.fixed[k]).map(|k| d.params[k]));
    if cons_on {
        binding_constraints(st, &b.act, stop, binding);
    }
    let constraint_violation = st
        .cons
        .values()
        .iter()
        .fold(0.0_f64, |a, g| a.max(-g - FORCE_TOLERANCE))
        .max(0.0);
    RegulateSummary {
        stop,
        outer_iterations: it.outer,
        inner_iterations: it.inner,
        compliance_residual: rc,
        compliance_residual_raw: raw,
        config_residual: cfg,
        objective: st.obj,
        stationarity: cos_max,
        constraint_violation,
        unstable: cons_on && !st.stable,
    }
}

impl<M: GraspModel> RegulateWorkspace<M>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    /// Regulates the grasp compliance on this workspace: moves the parameters chosen at
    /// [`RegulateWorkspace::new`] from the state `start` until C_g reaches `target`
    /// (vec(C_des), n_u² entries column-major; eq. 42), optionally steering φ_d towards
    /// the terms of `config` (eq. 52, at most as many as the workspace was built for).
    /// Algorithm 1 with the bounded trust-region method of the module documentation;
    /// makes no heap allocation for a model with `Const` dimensions, with or without
    /// contact constraints. Inputs and errors as for [`regulate`]; the returned state,
    /// its bounds, constraints and the history stay in the workspace.
    ///
    /// The optimizer loop (OpEn's optimizer): at the top of every iteration the engine's
    /// stationarity step, the history record and the stops ([`stop_test`]), then one
    /// engine step ([`Engine::step`]).
    pub fn run(
        &mut self,
        m: &M,
        start: &ModelPoint<M>,
        target: &[f64],
        config: &[super::ConfigEntry],
    ) -> Result<RegulateSummary, RuntimeError> {
        let (chart0, phi_d0, phi_i0) =
            (&start.chart, start.phi_d.as_slice(), start.phi_i.as_slice());
        self.summary = None;
        self.hist.clear();
        self.active_bounds.clear();
        self.binding.clear();
        self.best = 0;
        self.data.set(m, phi_d0, phi_i0, target, config)?;
        let RegulateWorkspace {
            data,
            states,
            best,
            buf,
            hist,
            active_bounds,
            binding,
            summary,
            eval,
        } = self;
        let mut eng = Engine::new(m, &*data, eval, states, buf);
        let mut it = Progress {
            radius: data.opts.initial_radius,
            outer: 0,
            failures: 0,
            inner: 0,
        };
        if !eng.start(chart0, phi_d0, phi_i0, &mut it.inner)? {
            let out = failed_start(it.inner);
            *summary = Some(out);
            return Ok(out);
        }
        let stop = loop {
            let cos_max = eng.stationarity();
            record(hist, &eng, &it, cos_max);
            let s = standing(&eng, &it, cos_max);
            if let Some(stop) = stop_test(&s, &data.opts, it.outer, it.failures) {
                break (stop, cos_max);
            }
            eng.step(&mut it)?;
        };
        let out = finish(&eng, stop, &it, active_bounds, binding);
        *best = eng.cur;
        *summary = Some(out);
        Ok(out)
    }

    /// The last run's answer as an owned report, with the constraints named from the
    /// model's contacts (allocates: the convenience of [`regulate`]). `None` before the
    /// first run.
    pub fn report(&self, m: &M) -> Option<RegulateReport> {
        let s = self.summary?;
        let st = &self.states[self.best];
        let name = |c: &ConstraintId| constraint_name(m, c);
        let mut binding_constraints: Vec<String> = self.binding.iter().map(name).collect();
        if s.unstable {
            binding_constraints.push("stability".to_string());
        }
        let n_u = self.data.dims.n_u;
        Some(RegulateReport {
            stop: s.stop,
            outer_iterations: s.outer_iterations,
            inner_iterations: s.inner_iterations,
            phi_d: DVector::from_column_slice(st.point.phi_d.as_slice()),
            chart: st.point.chart,
            phi_i: DVector::from_column_slice(st.point.phi_i.as_slice()),
            compliance: DMatrix::from_fn(n_u, n_u, |r, c| st.c[(r, c)]),
            compliance_residual: s.compliance_residual,
            compliance_residual_raw: s.compliance_residual_raw,
            config_residual: s.config_residual,
            objective: s.objective,
            stationarity: s.stationarity,
            active_bounds: self.active_bounds.clone(),
            binding_constraints,
            constraint_violation: s.constraint_violation,
            history: self
                .history()
                .map(|h| {
                    h.map(
                        <[usize]>::to_vec,
                        |c| c.iter().map(name).collect(),
                        <[f64]>::to_vec,
                        <[f64]>::to_vec,
                    )
                })
                .collect(),
        })
    }
}

/// The name of a contact constraint, e.g. `index_tip: pushing (f_n >= 0 N)`.
pub fn constraint_name<M: GraspModel>(m: &M, id: &ConstraintId) -> String {
    if id.kind == ContactConstraint::Task {
        return format!("task term {}: bound", id.contact);
    }
    let Some(c) = m.contact(id.contact) else {
        return format!("contact {}", id.contact);
    };
    match id.kind {
        ContactConstraint::Pushing => {
            format!("{}: pushing (f_n >= {} N)", c.name, c.min_normal_force)
        }
        ContactConstraint::Cone => format!(
            "{}: friction cone (|f_t| <= {} f_n)",
            c.name,
            c.friction.unwrap_or(0.0)
        ),
        ContactConstraint::Torsion => format!(
            "{}: torsional friction (|m_n| <= {} mm f_n)",
            c.name,
            c.torsional_friction.unwrap_or(0.0)
        ),
        ContactConstraint::Task => format!("task term {}: bound", id.contact),
    }
}

/// Regulates the grasp compliance: moves k_q and/or σ (per `vary`) from the state
/// `start` until C_g reaches `target` (eq. 42), optionally also steering φ_d
/// towards `config` (eq. 52); Algorithm 1 with the bounded trust-region method
/// described in the module documentation. The convenience over
/// [`RegulateWorkspace`]: builds one, runs it and returns the owned report.
///
/// `start`'s φ_d (with its chart, [`Chart::NONE`] for a model without one) is the
/// start of the first equilibrium solve (need not be an equilibrium); its φ_i holds w
/// (kept fixed) and the start values of k_q and σ, which must lie inside their bounds. The returned report always holds the best state found and why
/// the loop stopped; `Err` only for unusable inputs ([`RuntimeError::DimensionMismatch`],
/// [`RuntimeError::InvalidTarget`], [`RuntimeError::InvalidModel`],
/// [`RuntimeError::OutOfBounds`], [`RuntimeError::InvalidOption`]) and for a start
/// where the model produces NaN or Φ_d* is singular.
pub fn regulate<M: GraspModel>(
    m: &M,
    start: &ModelPoint<M>,
    target: &DMatrix<f64>,
    vary: Vary,
    config: Option<&ConfigTarget>,
    opts: &RegulateOptions,
) -> Result<RegulateReport, RuntimeError>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let dims = check_model(m)?;
    mismatch("phi_i0", dims.n_i(), start.phi_i.len())?;
    mismatch("target rows", dims.n_u, target.nrows())?;
    mismatch("target columns", dims.n_u, target.ncols())?;
    let entries = config.map_or(&[][..], |c| &c.entries[..]);
    let mut ws = RegulateWorkspace::new(m, vary, entries.len(), opts)?;
    ws.run(m, start, target.as_slice(), entries)?;
    // Invariant: a run that returned Ok left its summary.
    ws.report(m).ok_or(RuntimeError::InvalidOption {
        what: "regulation workspace without a run",
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_models::Toy2Dyn;

    /// An iteration limit whose history cannot be reserved is a named error, not an
    /// abort.
    #[test]
    fn an_unreservable_history_is_an_error() {
        let m = Toy2Dyn::default();
        let opts = RegulateOptions {
            max_iter: usize::MAX,
            ..RegulateOptions::default()
        };
        assert!(matches!(
            RegulateWorkspace::new(&m, Vary::Kq, 0, &opts),
            Err(RuntimeError::InvalidOption { .. })
        ));
    }

    /// The stops in their order of precedence, on hand-set standings.
    #[test]
    fn stop_test_by_hand() {
        let opts = RegulateOptions::default();
        let base = Standing {
            converged: false,
            violated: false,
            stationarity: 1.0,
            blocked: false,
            on_bounds: false,
            collapsed: false,
        };
        let at = |s: Standing, outer, failures| stop_test(&s, &opts, outer, failures);
        assert_eq!(at(base, 3, 0), None);
        let conv = Standing {
            converged: true,
            ..base
        };
        assert_eq!(at(conv, 3, 0), Some(OuterStop::Converged));
        // an invalid state is never converged nor stationary
        let bad = Standing {
            violated: true,
            ..conv
        };
        assert_eq!(at(bad, 3, 0), None);
        let flat = Standing {
            stationarity: 1e-9,
            ..base
        };
        assert_eq!(at(flat, 3, 0), Some(OuterStop::Stationary));
        let flat_b = Standing {
            on_bounds: true,
            ..flat
        };
        assert_eq!(at(flat_b, 3, 0), Some(OuterStop::StationaryOnBounds));
        let flat_c = Standing {
            blocked: true,
            ..flat_b
        };
        assert_eq!(at(flat_c, 3, 0), Some(OuterStop::StationaryOnConstraints));
        assert_eq!(at(base, opts.max_iter, 0), Some(OuterStop::IterationLimit));
        let col = Standing {
            collapsed: true,
            ..base
        };
        assert_eq!(at(col, 3, 0), Some(OuterStop::Stalled));
        assert_eq!(at(col, 3, 2), Some(OuterStop::InnerFailure));
        let col_v = Standing {
            violated: true,
            ..col
        };
        assert_eq!(at(col_v, 3, 2), Some(OuterStop::NoValidGrasp));
        let col_c = Standing {
            blocked: true,
            ..col
        };
        assert_eq!(at(col_c, 3, 0), Some(OuterStop::StationaryOnConstraints));
        // within √gradient_tol: a minimum at the limit of precision
        let col_f = Standing {
            stationarity: 1e-5,
            on_bounds: true,
            ..col
        };
        assert_eq!(at(col_f, 3, 0), Some(OuterStop::StationaryOnBounds));
    }

    /// `accept_tol` turns a stationary or stalled answer within it into `converged`,
    /// never an iteration limit or an invalid state.
    #[test]
    fn accepted_stop_by_hand() {
        let opts = RegulateOptions {
            accept_tol: 1e-3,
            ..RegulateOptions::default()
        };
        let acc = |stop, rc, valid| accepted_stop(stop, rc, 0.0, valid, &opts);
        assert_eq!(acc(OuterStop::Stalled, 1e-4, true), OuterStop::Converged);
        assert_eq!(
            acc(OuterStop::StationaryOnBounds, 1e-4, true),
            OuterStop::Converged
        );
        assert_eq!(acc(OuterStop::Stalled, 1e-2, true), OuterStop::Stalled);
        assert_eq!(
            acc(OuterStop::Stationary, 1e-4, false),
            OuterStop::Stationary
        );
        assert_eq!(
            acc(OuterStop::IterationLimit, 0.0, true),
            OuterStop::IterationLimit
        );
        let cfg = accepted_stop(OuterStop::Stalled, 0.0, 1.0, true, &opts);
        assert_eq!(cfg, OuterStop::Stalled);
    }
}
