//! Algorithm 1's outer loop on a [`RegulateWorkspace`]: evaluation of trial points
//! (inner loop, tangent, residual), the outer Jacobian, the trust-region iteration, its
//! stops, and the owned report of the `regulate` convenience.

// Index loops over parameters read best beside the bounds and scales they index.
#![allow(clippy::needless_range_loop)]

use alloc::format;
use alloc::string::{String, ToString};
use alloc::vec::Vec;
use nalgebra::{DMatrix, DVector, DefaultAllocator, OVector, U1};

use super::step::{
    box_lm_step, constrained_step, lm_step, mat_t_vec, mat_vec, norm_sq, null_space, predicted,
    qp_step, select_columns,
};
use super::workspace::{
    ConstraintId, ContactConstraint, EvalScratch, ProblemData, RecordScalars, RegulateWorkspace,
    State,
};
use super::{ConfigTarget, RegulateOptions, Vary};
use crate::chart::Chart;
use crate::equilibrium::solve_equilibrium;
use crate::errors::RuntimeError;
use crate::eval::check_model;
use crate::linalg::sqrt;
use crate::model::{GraspModel, ModelAllocator};
use crate::tangent::{Stencil, compliance, compliance_derivative_factored, tangent_factored};
use crate::validity::{FORCE_TOLERANCE, contact_constraints, stability_in};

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

/// The outer loop's state at the top of one iteration (see [`RegulateReport::history`]).
#[derive(Debug, Clone, PartialEq)]
pub struct IterationRecord {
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
    pub active_bounds: Vec<usize>,
    /// With contact constraints: the active constraints that block steepest descent.
    pub active_constraints: Vec<String>,
    /// With contact constraints: the largest violation, N (0 when all hold, +∞ unstable).
    pub constraint_violation: f64,
    /// Joint stiffness k_q of the state, N·mm/rad (the path of the regulated k_q).
    pub kq: Vec<f64>,
    /// Synergy references σ of the state, rad, relative to q_0 (the path of σ).
    pub sigma: Vec<f64>,
}

/// A trial whose actual reduction is below this fraction of the predicted one gets a
/// second-order correction ([`Problem::second_order_correction`]).
const SOC_RATIO: f64 = 0.25;

/// Constraint values at which a contact constraint counts as active, N (a micronewton:
/// far below what a fingertip sensor resolves, far above the equilibrium's accuracy).
const ACTIVE_TOLERANCE: f64 = 1e-6;

/// One run's problem: the model, the problem data and the evaluation's buffers.
struct Problem<'a, M: GraspModel> {
    m: &'a M,
    d: &'a ProblemData,
    ev: &'a mut EvalScratch,
}

impl<M: GraspModel> Problem<'_, M>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    /// Equilibrium, tangent and residual at φ_i from the start `phi_d`, into `out`.
    /// `Ok(false)` when the inner loop does not converge or Φ_d* is singular (at a trial
    /// point, also when the model produces NaN).
    fn evaluate(
        &mut self,
        mut phi_d: OVector<f64, M::D>,
        mut chart: Chart,
        phi_i: OVector<f64, M::I>,
        inner_total: &mut usize,
        strict: bool,
        out: &mut State<M>,
    ) -> Result<bool, RuntimeError> {
        let opts = &self.d.opts;
        let rep = match solve_equilibrium(self.m, &mut chart, &mut phi_d, &phi_i, &opts.inner) {
            Ok(rep) => rep,
            Err(e) if strict => return Err(e),
            Err(_) => return Ok(false),
        };
        *inner_total += rep.iterations;
        if !rep.converged() {
            return Ok(false);
        }
        let (t, f) = match tangent_factored(self.m, &chart, &phi_d, &phi_i, &opts.tangent) {
            Ok(x) => x,
            Err(e) if strict => return Err(e),
            Err(_) => return Ok(false),
        };
        let c = compliance(self.m, &t);
        let np = self.d.params.len();
        out.cons.clear(np);
        out.stable = true;
        if opts.contact_constraints {
            let [_, fo, to, _, _] = self.d.dims.d_offsets();
            let n_f = to - fo;
            let fv = &phi_d.as_slice()[fo..to];
            // δf = −Φ_i δφ_i (eq. 34), per scaled parameter
            let df = &mut self.ev.df[..np * n_f];
            for (p, (&pk, &sc)) in self.d.params.iter().zip(&self.d.scale).enumerate() {
                for (k, row) in (fo..to).enumerate() {
                    df[k + p * n_f] = -t.phi_i[(row, pk)] * sc;
                }
            }
            for ci in 0..self.m.n_contacts() {
                // an open unilateral contact carries no force on its branch: nothing to
                // bound (a trial step that closes it is re-equilibrated with the new
                // active set)
                let open = self
                    .m
                    .unilateral(ci)
                    .is_some_and(|u| !chart.is_closed(u.index));
                if let (Some(spec), false) = (self.m.contact(ci), open) {
                    contact_constraints(ci, &spec, fv, df, n_f, &mut out.cons);
                }
            }
            out.stable = match stability_in(self.m, &chart, &phi_d, &phi_i, &mut self.ev.stab) {
                Ok(s) => s.stable,
                Err(e) if strict => return Err(e),
                Err(_) => return Ok(false),
            };
        }
        self.residual(&phi_d, &c, &mut out.r);
        out.obj = 0.5 * norm_sq(&out.r);
        out.phi_d = phi_d;
        out.chart = chart;
        out.phi_i = phi_i;
        out.t = t;
        out.f = f;
        out.c = c;
        Ok(true)
    }

    /// r = [W_c^{1/2} vec(C_des − C_g); W_φ^{1/2} r_φ] (eqs. 42, 52), into `r` (within
    /// its capacity).
    fn residual(
        &self,
        phi_d: &OVector<f64, M::D>,
        c: &nalgebra::OMatrix<f64, M::U, M::U>,
        r: &mut Vec<f64>,
    ) {
        let n_u = self.d.dims.n_u;
        r.clear();
        for j in 0..n_u {
            for i in 0..n_u {
                let k = i + j * n_u;
                r.push(self.d.sqrt_wc[k] * (self.d.target[k] - c[(i, j)]));
            }
        }
        for &(index, desired, sw) in &self.d.cfg {
            r.push(sw * (phi_d[index] - desired));
        }
    }

    /// ∂r/∂p̃ (scaled parameters), n_res × n_p column-major, into `jac`.
    fn jacobian(&self, st: &State<M>, jac: &mut [f64]) -> Result<(), RuntimeError> {
        let n_u = self.d.dims.n_u;
        let n_res = self.d.n_res();
        jac[..n_res * self.d.params.len()].fill(0.0);
        for (col, &pk) in self.d.params.iter().enumerate() {
            let (lo, hi, sc) = (self.d.lo[col], self.d.hi[col], self.d.scale[col]);
            let p = st.phi_i[pk];
            let mut h = 6e-6 * sc;
            let stencil = if p - h >= lo && p + h <= hi {
                Stencil::Central
            } else if p + 2.0 * h <= hi {
                Stencil::Forward
            } else if p - 2.0 * h >= lo {
                Stencil::Backward
            } else if hi - p >= p - lo {
                h = 0.5 * (hi - p);
                Stencil::Forward
            } else {
                h = 0.5 * (p - lo);
                Stencil::Backward
            };
            let column = &mut jac[col * n_res..(col + 1) * n_res];
            if h > 0.0 {
                let dc = compliance_derivative_factored(
                    self.m, &st.chart, &st.phi_d, &st.phi_i, &st.t, &st.f, pk, h, stencil,
                )?;
                for j in 0..n_u {
                    for i in 0..n_u {
                        let k = i + j * n_u;
                        column[k] = -self.d.sqrt_wc[k] * dc[(i, j)] * sc;
                    }
                }
            }
            for (e, &(index, _, sw)) in self.d.cfg.iter().enumerate() {
                column[n_u * n_u + e] = -sw * st.t.phi_i[(index, pk)] * sc;
            }
        }
        Ok(())
    }

    /// Equilibrium, tangent and residual at φ_i = `pi_t` near the state `base`, into
    /// `out`: the inner loop starts from the tangent predictor δφ_d = −Φ_i δφ_i
    /// (eq. 34), then from `base`'s φ_d. `Ok(false)` when both fail.
    fn evaluate_near(
        &mut self,
        base: &State<M>,
        pi_t: OVector<f64, M::I>,
        inner_total: &mut usize,
        out: &mut State<M>,
    ) -> Result<bool, RuntimeError> {
        let pd_pred = predictor(base, &pi_t);
        if self.evaluate(pd_pred, base.chart, pi_t.clone(), inner_total, false, out)? {
            return Ok(true);
        }
        self.evaluate(
            base.phi_d.clone(),
            base.chart,
            pi_t,
            inner_total,
            false,
            out,
        )
    }

    /// (relative compliance residual, raw relative residual, config residual).
    fn measures(&self, st: &State<M>) -> (f64, f64, f64) {
        let n_u = self.d.dims.n_u;
        let n2 = n_u * n_u;
        let rc = sqrt(norm_sq(&st.r[..n2])) / self.d.target_norm;
        let mut num = 0.0;
        for j in 0..n_u {
            for i in 0..n_u {
                let d = self.d.target[i + j * n_u] - st.c[(i, j)];
                num += d * d;
            }
        }
        let raw = sqrt(num) / self.d.target_norm_raw;
        let cfg = st.r[n2..].iter().fold(0.0_f64, |a, x| a.max(x.abs()));
        (rc, raw, cfg)
    }

    fn converged(&self, st: &State<M>) -> bool {
        let (rc, _, cfg) = self.measures(st);
        let o = &self.d.opts;
        (rc <= o.tol && cfg <= o.config_tol) || st.obj <= o.objective_tol
    }
}

/// The constraints of `ids` without repeats of the one before: a contact's faces of
/// one constraint (the friction cone's, the torsional limit's) are adjacent rows and
/// one constraint to the user.
fn distinct(ids: impl Iterator<Item = ConstraintId>) -> impl Iterator<Item = ConstraintId> {
    let mut last: Option<ConstraintId> = None;
    ids.filter(move |&id| {
        let new = last != Some(id);
        last = Some(id);
        new
    })
}

/// The tangent predictor φ_d − Φ_i (π − φ_i) (eq. 34) from `base` to φ_i = `pi`.
fn predictor<M: GraspModel>(base: &State<M>, pi: &OVector<f64, M::I>) -> OVector<f64, M::D>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let dpi = pi - &base.phi_i;
    &base.phi_d - &base.t.phi_i * &dpi
}

/// Two distinct slots of the state array: `(&states[a], &mut states[b])`.
fn pair<T>(states: &mut [T; 3], a: usize, b: usize) -> (&T, &mut T) {
    debug_assert_ne!(a, b);
    let (lo, hi) = states.split_at_mut(a.max(b));
    if a < b {
        (&lo[a], &mut hi[0])
    } else {
        (&hi[0], &mut lo[b])
    }
}

impl<M: GraspModel> RegulateWorkspace<M>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    /// Regulates the grasp compliance on this workspace: moves the parameters chosen at
    /// [`RegulateWorkspace::new`] from the state (φ_d0, φ_i0) until C_g reaches `target`
    /// (vec(C_des), n_u² entries column-major; eq. 42), optionally steering φ_d towards
    /// the terms of `config` (eq. 52, at most as many as the workspace was built for).
    /// Algorithm 1 with the bounded trust-region method of the module documentation;
    /// makes no heap allocation for a model with `Const` dimensions, with or without
    /// contact constraints. Inputs and errors as for [`regulate`]; the returned state,
    /// its bounds, constraints and the history stay in the workspace.
    pub fn run(
        &mut self,
        m: &M,
        chart0: &Chart,
        phi_d0: &[f64],
        phi_i0: &[f64],
        target: &[f64],
        config: &[super::ConfigEntry],
    ) -> Result<RegulateSummary, RuntimeError> {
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
        let mut pb = Problem {
            m,
            d: &*data,
            ev: eval,
        };
        let opts = &data.opts;
        let np = data.params.len();
        let n_res = data.n_res();
        let (d, i) = (m.dim_d(), m.dim_i());
        let mut inner_total = 0;
        let pd0 = OVector::<f64, M::D>::from_iterator_generic(d, U1, phi_d0.iter().copied());
        let pi0 = OVector::<f64, M::I>::from_iterator_generic(i, U1, phi_i0.iter().copied());
        // slots: the current state, the trial, the correction
        let (mut cur, mut tri, mut soc) = (0usize, 1usize, 2usize);
        if !pb.evaluate(
            pd0.clone(),
            *chart0,
            pi0.clone(),
            &mut inner_total,
            true,
            &mut states[cur],
        )? {
            let st = &mut states[cur];
            st.phi_d = pd0;
            st.chart = *chart0;
            // Best state of the failed start: rerun to get the inner loop's best point.
            let _ = solve_equilibrium(m, &mut st.chart, &mut st.phi_d, &pi0, &opts.inner);
            st.phi_i = pi0;
            st.c.fill(f64::NAN);
            let out = RegulateSummary {
                stop: OuterStop::InnerFailure,
                outer_iterations: 0,
                inner_iterations: inner_total,
                compliance_residual: f64::NAN,
                compliance_residual_raw: f64::NAN,
                config_residual: f64::NAN,
                objective: f64::NAN,
                stationarity: f64::NAN,
                constraint_violation: f64::NAN,
                unstable: false,
            };
            *summary = Some(out);
            return Ok(out);
        }
        let cons_on = opts.contact_constraints;
        let b = buf;
        b.act.clear();
        pb.jacobian(&states[cur], &mut b.jac)?;
        let mut radius = opts.initial_radius;
        let mut outer = 0;
        let mut failures = 0usize;
        b.fixed[..np].fill(false);
        let mut cos_max;
        let [_, k_off, s_off] = data.dims.i_offsets();
        let (n_q, n_s) = (data.dims.n_q, data.dims.n_s);
        let stop = loop {
            let st = &states[cur];
            // Gradient, active set and stationarity measure at the current state.
            mat_t_vec(&b.jac, n_res, np, &st.r, &mut b.g);
            let rnorm = sqrt(norm_sq(&st.r));
            cos_max = 0.0_f64;
            for k in 0..np {
                let p = st.phi_i[data.params[k]];
                let at_lo = p <= data.lo[k];
                let at_hi = p >= data.hi[k];
                let degenerate = data.lo[k] == data.hi[k];
                b.fixed[k] = degenerate || (at_lo && b.g[k] > 0.0) || (at_hi && b.g[k] < 0.0);
            }
            // Contact constraints that are active and that the steepest descent would
            // break: the gradient that counts for stationarity is projected onto their
            // null space.
            b.gp[..np].copy_from_slice(&b.g[..np]);
            b.act.clear();
            if cons_on {
                b.free_now.clear();
                b.free_now.extend((0..np).filter(|&k| !b.fixed[k]));
                for k in 0..st.cons.len() {
                    let gk = st.cons.grad(k);
                    let along: f64 = b.free_now.iter().map(|&p| -gk[p] * b.g[p]).sum();
                    if st.cons.values()[k] <= ACTIVE_TOLERANCE && along < 0.0 {
                        b.act.push(k);
                    }
                }
                if !b.act.is_empty() && !b.free_now.is_empty() {
                    let (na, nf) = (b.act.len(), b.free_now.len());
                    // G_a (na × nf) and its null space N: the projected gradient N Nᵀ g_f
                    for (a, &k) in b.act.iter().enumerate() {
                        for (c, &p) in b.free_now.iter().enumerate() {
                            b.gm[a + c * na] = st.cons.grad(k)[p];
                        }
                    }
                    b.gv[..na].fill(0.0);
                    for (c, &p) in b.free_now.iter().enumerate() {
                        b.gf[c] = b.g[p];
                    }
                    let sc = &mut b.scratch;
                    let nn = null_space(&b.gm, na, nf, &b.gv[..na], sc);
                    for c in 0..nn {
                        b.cand[c] = crate::linalg::dot(&sc.null[c * nf..(c + 1) * nf], &b.gf[..nf]);
                    }
                    for (a, &p) in b.free_now.iter().enumerate() {
                        b.gp[p] = (0..nn).map(|c| sc.null[a + c * nf] * b.cand[c]).sum();
                    }
                }
            }
            for k in 0..np {
                if !b.fixed[k] {
                    let jn = sqrt(norm_sq(&b.jac[k * n_res..(k + 1) * n_res])).max(1.0);
                    if rnorm > 0.0 {
                        cos_max = cos_max.max(b.gp[k].abs() / (jn * rnorm));
                    }
                }
            }
            let violated = cons_on && st.violation() > 0.0;
            {
                let (rc, _, cfg) = pb.measures(st);
                let cons = &st.cons;
                hist.push(
                    RecordScalars {
                        iteration: outer,
                        compliance_residual: rc,
                        config_residual: cfg,
                        objective: st.obj,
                        trust_radius: radius,
                        stationarity: cos_max,
                        constraint_violation: if cons_on { st.violation() } else { 0.0 },
                        n_bounds: 0,
                        n_constraints: 0,
                    },
                    (0..np).filter(|&k| b.fixed[k]).map(|k| data.params[k]),
                    distinct(b.act.iter().filter(|_| cons_on).map(|&k| ConstraintId {
                        contact: cons.contact(k),
                        kind: ContactConstraint::from(cons.kind(k)),
                    })),
                    &st.phi_i.as_slice()[k_off..k_off + n_q],
                    &st.phi_i.as_slice()[s_off..s_off + n_s],
                );
            }
            if pb.converged(st) && !violated {
                break OuterStop::Converged;
            }
            let any_fixed = b.fixed[..np].iter().any(|&x| x);
            if cos_max <= opts.gradient_tol && !violated {
                break if !b.act.is_empty() {
                    OuterStop::StationaryOnConstraints
                } else if any_fixed {
                    OuterStop::StationaryOnBounds
                } else {
                    OuterStop::Stationary
                };
            }
            if outer >= opts.max_iter {
                break OuterStop::IterationLimit;
            }
            let zn = sqrt(
                (0..np)
                    .map(|k| {
                        let z = st.phi_i[data.params[k]] / data.scale[k];
                        z * z
                    })
                    .sum::<f64>(),
            );
            if radius < opts.step_tol * (1.0 + zn) {
                break if violated {
                    OuterStop::NoValidGrasp
                } else if failures > 0 {
                    OuterStop::InnerFailure
                } else if cos_max <= sqrt(opts.gradient_tol) {
                    // no step decreases l any more and the gradient is small to within
                    // the accuracy of the finite-difference derivative of C_g (≈ √tol):
                    // a minimum at the limit of precision, not a failure
                    if !b.act.is_empty() {
                        OuterStop::StationaryOnConstraints
                    } else if any_fixed {
                        OuterStop::StationaryOnBounds
                    } else {
                        OuterStop::Stationary
                    }
                } else if !b.act.is_empty() {
                    // every descent direction is blocked by a contact constraint
                    OuterStop::StationaryOnConstraints
                } else {
                    OuterStop::Stalled
                };
            }

            // Subproblem on the free parameters.
            b.free.clear();
            b.free.extend((0..np).filter(|&k| !b.fixed[k]));
            let nf = b.free.len();
            select_columns(&b.jac, n_res, &b.free, &mut b.jf);
            let rank = lm_step(&b.jf, nf, &st.r, radius, &mut b.scratch, &mut b.s_lm);
            mat_t_vec(&b.jf, n_res, nf, &st.r, &mut b.gf);
            let cur_p = |k: usize| st.phi_i[data.params[k]];
            // Candidates in full scaled coordinates: box-aware, projected LM, truncated
            // LM, truncated Cauchy.
            let to_full = |sf: &[f64], free: &[usize], s: &mut [f64]| {
                s[..np].fill(0.0);
                for (a, &k) in free.iter().enumerate() {
                    s[k] = sf[a];
                }
            };
            let project = |s: &[f64], out: &mut [f64]| {
                for k in 0..np {
                    let p = (cur_p(k) + data.scale[k] * s[k]).clamp(data.lo[k], data.hi[k]);
                    out[k] = (p - cur_p(k)) / data.scale[k];
                }
            };
            let truncate = |s: &[f64], out: &mut [f64]| {
                let mut alpha = 1.0_f64;
                for k in 0..np {
                    let ds = data.scale[k] * s[k];
                    if ds > 0.0 {
                        alpha = alpha.min((data.hi[k] - cur_p(k)) / ds);
                    } else if ds < 0.0 {
                        alpha = alpha.min((data.lo[k] - cur_p(k)) / ds);
                    }
                }
                let alpha = alpha.max(0.0);
                for k in 0..np {
                    let sk = s[k] * alpha;
                    let p = (cur_p(k) + data.scale[k] * sk).clamp(data.lo[k], data.hi[k]);
                    out[k] = (p - cur_p(k)) / data.scale[k];
                }
            };
            to_full(&b.s_lm, &b.free, &mut b.s_full);
            let gn = sqrt(norm_sq(&b.gf[..nf]));
            mat_vec(&b.jf, n_res, nf, &b.gf, &mut b.jg);
            let jg2 = norm_sq(&b.jg[..n_res]);
            let tau = if jg2 > 0.0 {
                (gn * gn / jg2).min(radius / gn)
            } else {
                radius / gn
            };
            for a in 0..nf {
                b.cand[a] = -b.gf[a] * tau;
            }
            to_full(&b.cand, &b.free, &mut b.s_c);
            for k in 0..np {
                b.room[k] = (
                    (data.lo[k] - cur_p(k)) / data.scale[k],
                    (data.hi[k] - cur_p(k)) / data.scale[k],
                );
            }
            box_lm_step(
                &b.jac[..n_res * np],
                &st.r,
                &b.free,
                &b.room,
                radius,
                &mut b.scratch,
                &mut b.s_box,
            );
            let mut best_pred: Option<f64> = None;
            for which in 0..4 {
                match which {
                    0 => project(&b.s_box, &mut b.cand),
                    1 => project(&b.s_full, &mut b.cand),
                    2 => truncate(&b.s_full, &mut b.cand),
                    _ => truncate(&b.s_c, &mut b.cand),
                }
                let pr = predicted(&b.jac[..n_res * np], &st.r, &b.cand[..np], &mut b.lin);
                if pr > 0.0 && best_pred.is_none_or(|bp| pr > bp) {
                    best_pred = Some(pr);
                    b.best[..np].copy_from_slice(&b.cand[..np]);
                }
            }
            outer += 1;
            if cons_on && !st.cons.is_empty() {
                // the step must keep (or, from an invalid state, restore) the linearised
                // contact constraints g + G s ≥ 0
                let lin_ok = |cand: &[f64]| {
                    (0..st.cons.len()).all(|k| {
                        let gk = st.cons.grad(k);
                        let v = st.cons.values()[k] + (0..np).map(|p| gk[p] * cand[p]).sum::<f64>();
                        v >= -FORCE_TOLERANCE
                    })
                };
                if violated || (best_pred.is_some() && !lin_ok(&b.best)) {
                    let nc = st.cons.len();
                    for k in 0..nc {
                        b.gv[k] = st.cons.values()[k];
                        let gk = st.cons.grad(k);
                        for (a, &p) in b.free.iter().enumerate() {
                            b.gm[k + a * nc] = gk[p];
                        }
                    }
                    constrained_step(
                        &b.jf,
                        nf,
                        &st.r,
                        &b.gv[..nc],
                        &b.gm[..nc * nf],
                        radius,
                        &mut b.scratch,
                        &mut b.s_lm,
                    );
                    to_full(&b.s_lm, &b.free, &mut b.s_full);
                    truncate(&b.s_full, &mut b.cand);
                    let pr = predicted(&b.jac[..n_res * np], &st.r, &b.cand[..np], &mut b.lin);
                    best_pred = if violated || pr > 0.0 {
                        b.best[..np].copy_from_slice(&b.cand[..np]);
                        Some(pr)
                    } else {
                        None
                    };
                }
            }
            let Some(pred) = best_pred else {
                radius *= 0.25;
                continue;
            };
            let mut snorm = sqrt(norm_sq(&b.best[..np]));

            // Trial point: exact bounds, predictor δφ_d = −Φ_i δφ_i (eq. 34).
            let mut pi_t = st.phi_i.clone();
            for k in 0..np {
                pi_t[data.params[k]] =
                    (cur_p(k) + data.scale[k] * b.best[k]).clamp(data.lo[k], data.hi[k]);
            }
            let ok = {
                let (base, out) = pair(states, cur, tri);
                pb.evaluate_near(base, pi_t, &mut inner_total, out)?
            };
            if !ok {
                failures += 1;
                radius = 0.25 * snorm.min(radius);
                continue;
            }
            failures = 0;
            if cons_on {
                let (st, new) = (&states[cur], &states[tri]);
                let (vc, vn) = (st.violation(), new.violation());
                if vc > 0.0 {
                    // restoration: accept what reduces the violation
                    if vn < vc {
                        core::mem::swap(&mut cur, &mut tri);
                        pb.jacobian(&states[cur], &mut b.jac)?;
                    } else {
                        radius = 0.25 * snorm.min(radius);
                    }
                    continue;
                }
                if vn > 0.0 {
                    // The linearised constraints held, the trial does not: their
                    // curvature. A step along a constraint's bound (an unloaded contact
                    // at its cone's apex, whose forces stay 0 only to first order) leaves
                    // it to second order, by ≈ ½ g''[s, s], however small the slack
                    // tolerance; shrinking the radius until that falls below the 1e-9 N
                    // tolerance crawls (radius ≈ 1e-4). One correction back onto the
                    // valid side from the trial point (one more trial point), as the
                    // second-order correction of the objective below.
                    let mut restored = false;
                    if outer < opts.max_iter
                        && constraint_correction(
                            &mut pb,
                            states,
                            (cur, tri, soc),
                            b,
                            (n_res, snorm),
                            &mut inner_total,
                        )?
                    {
                        outer += 1;
                        if states[soc].violation() == 0.0 {
                            core::mem::swap(&mut tri, &mut soc);
                            b.best[..np].copy_from_slice(&b.s2[..np]);
                            snorm = sqrt(norm_sq(&b.best[..np]));
                            restored = true;
                        }
                    }
                    if !restored {
                        // never accept an invalid trial state
                        radius = 0.25 * snorm.min(radius);
                        continue;
                    }
                }
            }
            let (st, new) = (&states[cur], &states[tri]);
            let ared = st.obj - new.obj;
            let mut ratio = ared / pred;
            if ratio < SOC_RATIO && outer < opts.max_iter && rank < nf {
                // the Gauss-Newton model missed: one second-order correction from the
                // trial point (one more trial point); only with more free parameters
                // than the rank of their Jacobian (the underdetermined case), where the
                // correction moves along directions that keep the matched entries: a
                // correction of a determined problem would follow its least-determined
                // direction instead
                let corrected = second_order_correction(
                    &mut pb,
                    states,
                    (cur, tri, soc),
                    b,
                    n_res,
                    radius,
                    &mut inner_total,
                )?;
                if corrected {
                    outer += 1;
                    let (st, c) = (&states[cur], &states[soc]);
                    let r2 = (st.obj - c.obj) / pred;
                    if r2 > ratio && !(cons_on && c.violation() > 0.0) {
                        ratio = r2;
                        core::mem::swap(&mut tri, &mut soc);
                        snorm = sqrt(norm_sq(&b.s2[..np]));
                    }
                }
            }
            if ratio < 0.25 {
                radius = 0.25 * snorm.min(radius);
            } else if ratio > 0.75 && snorm >= 0.9 * radius {
                // a good model and a step on the trust region's boundary: the LM step
                // lands anywhere in [0.9, 1] × radius (`lm_step`), so a test at
                // 0.99 × radius would almost never let the radius grow
                radius = (2.0 * radius).min(1e6);
            }
            if ratio > 1e-4 {
                core::mem::swap(&mut cur, &mut tri);
                pb.jacobian(&states[cur], &mut b.jac)?;
            }
        };
        let st = &states[cur];
        let (rc, raw, cfg) = pb.measures(st);
        let stop = match stop {
            OuterStop::Stationary
            | OuterStop::StationaryOnBounds
            | OuterStop::StationaryOnConstraints
            | OuterStop::Stalled
                if rc <= opts.accept_tol
                    && cfg <= opts.config_tol
                    && !(cons_on && st.violation() > 0.0) =>
            {
                OuterStop::Converged
            }
            other => other,
        };
        active_bounds.extend((0..np).filter(|&k| b.fixed[k]).map(|k| data.params[k]));
        if cons_on {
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
                binding.extend(distinct(b.act.iter().map(|&k| id(k))));
            }
        }
        let constraint_violation = st
            .cons
            .values()
            .iter()
            .fold(0.0_f64, |a, g| a.max(-g - FORCE_TOLERANCE))
            .max(0.0);
        *best = cur;
        let out = RegulateSummary {
            stop,
            outer_iterations: outer,
            inner_iterations: inner_total,
            compliance_residual: rc,
            compliance_residual_raw: raw,
            config_residual: cfg,
            objective: st.obj,
            stationarity: cos_max,
            constraint_violation,
            unstable: cons_on && !st.stable,
        };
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
            phi_d: DVector::from_column_slice(st.phi_d.as_slice()),
            chart: st.chart,
            phi_i: DVector::from_column_slice(st.phi_i.as_slice()),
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
                .map(|h| IterationRecord {
                    iteration: h.iteration,
                    compliance_residual: h.compliance_residual,
                    config_residual: h.config_residual,
                    objective: h.objective,
                    trust_radius: h.trust_radius,
                    stationarity: h.stationarity,
                    active_bounds: h.active_bounds.to_vec(),
                    active_constraints: h.active_constraints.iter().map(name).collect(),
                    constraint_violation: h.constraint_violation,
                    kq: h.kq.to_vec(),
                    sigma: h.sigma.to_vec(),
                })
                .collect(),
        })
    }
}

/// The name of a contact constraint, e.g. `index_tip: pushing (f_n >= 0 N)`.
pub fn constraint_name<M: GraspModel>(m: &M, id: &ConstraintId) -> String {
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
    }
}

/// The second-order correction of the trial step `b.best` (scaled, full) from the
/// state in slot `cur` that reached the one in `tri`: the model's miss
/// d = r(p + s) − (r + J s) is, to leading order, the residual's curvature along s
/// (½ r''[s, s]); the corrected step s + c, with c the trust-region least-squares
/// solution of J c ≈ −d on the free parameters (minimum norm: in the underdetermined
/// case it moves along the directions that leave the matched entries unchanged to first
/// order), cancels it, so that the corrected point follows a curved valley of l where
/// the straight step leaves it. Projected onto the box (bounds honoured exactly). The
/// state goes into slot `soc` and the corrected step into `b.s2`; `Ok(false)` when the
/// inner loop fails there or c vanishes.
fn second_order_correction<M: GraspModel>(
    pb: &mut Problem<'_, M>,
    states: &mut [State<M>; 3],
    (cur, tri, soc): (usize, usize, usize),
    b: &mut super::workspace::Buffers,
    n_res: usize,
    radius: f64,
    inner_total: &mut usize,
) -> Result<bool, RuntimeError>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let d = pb.d;
    let np = d.params.len();
    let nf = b.free.len();
    {
        let (st, trial) = (&states[cur], &states[tri]);
        mat_vec(&b.jac, n_res, np, &b.best, &mut b.miss);
        for k in 0..n_res {
            b.miss[k] = trial.r[k] - st.r[k] - b.miss[k];
        }
    }
    lm_step(
        &b.jf,
        nf,
        &b.miss[..n_res],
        radius,
        &mut b.scratch,
        &mut b.cand,
    );
    if b.cand[..nf].iter().all(|&x| x == 0.0) {
        return Ok(false);
    }
    corrected_trial(pb, states, (cur, tri, soc), b, inner_total)
}

/// The correction of a trial step `b.best` (scaled, full) from the state in slot `cur`
/// whose trial state (slot `tri`) violates contact constraints that the linearisation
/// kept: from the trial point, a change c of the free parameters (within the step's
/// length `snorm`: a correction longer than the step is no second-order term) that
/// restores the trial's linearised constraints g + G c ≥ 0, with the trial's own values
/// and gradients (the rows of two states need not correspond: a cone's faces follow its
/// tangential force). It is the constrained step of the Gauss-Newton model of the
/// change, ½‖J c‖², at c = 0, solved as the inequality QP of [`qp_step`]: rows join
/// and leave its active set by the signs of their multipliers, so that of many nearly
/// parallel rows (the contacts of one fingertip) only the binding ones are held, and the
/// correction may move into the interior (squeeze) where the trial pulls or slips.
/// Holding every joined row as an equality ([`constrained_step`]) did not: on rrr2d
/// with 50 fingertip contacts, from σ = 0 the step moves hand and object together
/// (σ₁ = −σ₂ ≈ 0.034, forces 0 to first order), the trial pulls by 1.9e-4 N, and that
/// correction came out as long as the step (0.25) and pulling by 5.5e-4 N, so the
/// radius shrank instead (200 iterations, residual 0.087). c restores the constraints
/// while changing the compliance as little as the remaining freedom allows. Projected
/// onto the box; the state goes
/// into slot `soc` and the corrected step into `b.s2`. `Ok(false)` when there is no
/// correction or the inner loop fails there.
fn constraint_correction<M: GraspModel>(
    pb: &mut Problem<'_, M>,
    states: &mut [State<M>; 3],
    (cur, tri, soc): (usize, usize, usize),
    b: &mut super::workspace::Buffers,
    (n_res, snorm): (usize, f64),
    inner_total: &mut usize,
) -> Result<bool, RuntimeError>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let nf = b.free.len();
    let trial = &states[tri];
    let nc = trial.cons.len();
    if nc == 0 || nf == 0 {
        return Ok(false);
    }
    for k in 0..nc {
        b.gv[k] = trial.cons.values()[k];
        let gk = trial.cons.grad(k);
        for (a, &p) in b.free.iter().enumerate() {
            b.gm[k + a * nc] = gk[p];
        }
    }
    b.miss[..n_res].fill(0.0);
    qp_step(
        &b.jf,
        nf,
        &b.miss[..n_res],
        &b.gv[..nc],
        &b.gm[..nc * nf],
        snorm,
        &mut b.scratch,
        &mut b.cand,
    );
    let cn = sqrt(norm_sq(&b.cand[..nf]));
    if cn == 0.0 || !cn.is_finite() {
        return Ok(false);
    }
    corrected_trial(pb, states, (cur, tri, soc), b, inner_total)
}

/// The corrected trial of [`second_order_correction`] and [`constraint_correction`]: the
/// step `b.best` plus the correction `b.cand` on the free parameters, projected onto the
/// box (into `b.s2`), evaluated from the trial state (slot `tri`) into slot `soc`.
fn corrected_trial<M: GraspModel>(
    pb: &mut Problem<'_, M>,
    states: &mut [State<M>; 3],
    (cur, tri, soc): (usize, usize, usize),
    b: &mut super::workspace::Buffers,
    inner_total: &mut usize,
) -> Result<bool, RuntimeError>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let d = pb.d;
    let np = d.params.len();
    b.s2[..np].copy_from_slice(&b.best[..np]);
    for (a, &k) in b.free.iter().enumerate() {
        b.s2[k] += b.cand[a];
    }
    let st = &states[cur];
    let mut pi_c = st.phi_i.clone();
    for k in 0..np {
        let pk = d.params[k];
        let p = (st.phi_i[pk] + d.scale[k] * b.s2[k]).clamp(d.lo[k], d.hi[k]);
        b.s2[k] = (p - st.phi_i[pk]) / d.scale[k];
        pi_c[pk] = p;
    }
    let (trial, out) = pair(states, tri, soc);
    pb.evaluate_near(trial, pi_c, inner_total, out)
}

/// Regulates the grasp compliance: moves k_q and/or σ (per `vary`) from the state
/// (φ_d0, φ_i0) until C_g reaches `target` (eq. 42), optionally also steering φ_d
/// towards `config` (eq. 52); Algorithm 1 with the bounded trust-region method
/// described in the module documentation. The convenience over
/// [`RegulateWorkspace`]: builds one, runs it and returns the owned report.
///
/// `phi_d0` (with its chart `chart0`, [`Chart::NONE`] for a model without one) is the
/// start of the first equilibrium solve (need not be an equilibrium);
/// `phi_i0` holds w (kept fixed) and the start values of k_q and σ, which must lie
/// inside their bounds. The returned report always holds the best state found and why
/// the loop stopped; `Err` only for unusable inputs ([`RuntimeError::DimensionMismatch`],
/// [`RuntimeError::InvalidTarget`], [`RuntimeError::InvalidModel`],
/// [`RuntimeError::OutOfBounds`], [`RuntimeError::InvalidOption`]) and for a start
/// where the model produces NaN or Φ_d* is singular.
#[allow(clippy::too_many_arguments)]
pub fn regulate<M: GraspModel>(
    m: &M,
    chart0: &Chart,
    phi_d0: &[f64],
    phi_i0: &[f64],
    target: &DMatrix<f64>,
    vary: Vary,
    config: Option<&ConfigTarget>,
    opts: &RegulateOptions,
) -> Result<RegulateReport, RuntimeError>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let dims = check_model(m)?;
    let mismatch = |what, expected: usize, found: usize| {
        if expected == found {
            Ok(())
        } else {
            Err(RuntimeError::DimensionMismatch {
                what,
                expected,
                found,
            })
        }
    };
    mismatch("phi_i0", dims.n_i(), phi_i0.len())?;
    mismatch("target rows", dims.n_u, target.nrows())?;
    mismatch("target columns", dims.n_u, target.ncols())?;
    let entries = config.map_or(&[][..], |c| &c.entries[..]);
    let mut ws = RegulateWorkspace::new(m, vary, entries.len(), opts)?;
    ws.run(m, chart0, phi_d0, phi_i0, target.as_slice(), entries)?;
    // Invariant: a run that returned Ok left its summary.
    ws.report(m).ok_or(RuntimeError::InvalidOption {
        what: "regulation workspace without a run",
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::regulate::ConfigEntry;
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

    /// The outer loop's Jacobian (scaled, weighted, with the configuration term) against
    /// central / one-sided differences of re-solved residuals.
    #[test]
    fn jacobian_matches_resolved_finite_differences() {
        let m = Toy2Dyn::default();
        let mut d0 = vec![0.0; 16];
        m.initial_phi_d(&mut d0);
        let target = [15.0, 0.3, 0.3, 0.2];
        let config = [
            ConfigEntry {
                index: 3,
                desired: 0.5,
                weight: 0.1,
            },
            ConfigEntry {
                index: 11,
                desired: -0.1,
                weight: 2.0,
            },
        ];
        let mut opts = RegulateOptions::default();
        opts.inner.tolerance = 1e-13;
        // Interior point, then a point with k_q[0] on its upper bound and k_q[1] on its
        // lower one (one-sided stencils).
        for kq in [[300.0, 250.0, 350.0, 320.0], [400.0, 200.0, 350.0, 320.0]] {
            let pi0: Vec<f64> = [0.0, 0.0]
                .iter()
                .chain(kq.iter())
                .chain([0.3, -0.2].iter())
                .copied()
                .collect();
            let mut ws = RegulateWorkspace::new(&m, Vary::Both, 2, &opts).unwrap();
            ws.data.set(&m, &d0, &pi0, &target, &config).unwrap();
            let RegulateWorkspace { data, eval, .. } = &mut ws;
            let mut pb = Problem {
                m: &m,
                d: &*data,
                ev: eval,
            };
            let d = pb.d;
            let mut n = 0;
            let pd = DVector::from_column_slice(&d0);
            let pi = DVector::from_column_slice(&pi0);
            let np = d.params.len();
            let mut st = State::<Toy2Dyn>::empty(&m, d.n_res(), 0, np);
            assert!(
                pb.evaluate(pd, Chart::NONE, pi, &mut n, true, &mut st)
                    .unwrap()
            );
            let n_res = d.n_res();
            let mut jac = vec![0.0; n_res * np];
            pb.jacobian(&st, &mut jac).unwrap();
            let mut r_at = |k: usize, delta: f64| {
                let mut pi = st.phi_i.clone();
                pi[k] += delta;
                let mut count = 0;
                let mut out = State::<Toy2Dyn>::empty(&m, n_res, 0, np);
                assert!(
                    pb.evaluate(st.phi_d.clone(), st.chart, pi, &mut count, true, &mut out)
                        .unwrap()
                );
                DVector::from_vec(out.r)
            };
            let r0 = DVector::from_column_slice(&st.r);
            for (col, &pk) in d.params.iter().enumerate() {
                let sc = d.scale[col];
                let dl = 1e-4 * sc;
                let p = st.phi_i[pk];
                let fd = if p + dl > d.hi[col] {
                    (&r0 * 3.0 - r_at(pk, -dl) * 4.0 + r_at(pk, -2.0 * dl)) / (2.0 * dl)
                } else if p - dl < d.lo[col] {
                    (&r0 * -3.0 + r_at(pk, dl) * 4.0 - r_at(pk, 2.0 * dl)) / (2.0 * dl)
                } else {
                    (r_at(pk, dl) - r_at(pk, -dl)) / (2.0 * dl)
                } * sc;
                let an = DVector::from_column_slice(&jac[col * n_res..(col + 1) * n_res]);
                let err = (&an - &fd).norm();
                assert!(
                    err <= 1e-6 * fd.norm() + 1e-12,
                    "φ_i[{pk}] at {kq:?}: {an} vs {fd} ({err})"
                );
            }
        }
    }
}
