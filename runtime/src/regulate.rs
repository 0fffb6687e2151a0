//! The outer loop of Algorithm 1: move the joint stiffness k_q and/or the synergy
//! references σ until the grasp compliance C_g reaches a target (eq. 42), optionally
//! steering the configuration too (eq. 52). Requires the `std` feature.
//!
//! The parameters p ⊂ φ_i are scaled (k_q by its bound range, σ by 1 rad) and box
//! bounded (k_q by `kq_min`/`kq_max`, σ by the optional `sigma_bounds`). The objective
//! l = ½ ‖r‖², r = [W_c^{1/2} vec(C_des − C_g); W_φ^{1/2} (φ_m − φ_des)] (eqs. 42, 51,
//! 52), is minimised by a bounded trust-region Levenberg-Marquardt method: at every
//! iteration the variables on a bound whose gradient points outward are fixed (active
//! set), the trust-region subproblem is solved on the others through an SVD of their
//! Jacobian (rank-deficient problems, e.g. more parameters than independent entries of
//! C_g, get minimum-norm steps). Candidates: the box-aware step (parameters whose step
//! would leave the box are held on the bound they cross and the step is recomputed for
//! the others, which in the underdetermined case take over their share), the step
//! projected onto / truncated at the box, and the box-truncated Cauchy step; the one the
//! model predicts best is tried. In the underdetermined case (more free parameters than
//! the rank of their Jacobian), a trial whose reduction falls short of a quarter of the
//! prediction gets one second-order correction (the Gauss-Newton model's miss,
//! ≈ ½ r''[s, s], cancelled by a least-squares step from the trial point: a curved
//! valley of l is followed where the straight step leaves it); it counts as a trial
//! point. The radius doubles after a good prediction (ratio > 3/4) by a step on the
//! trust region's boundary (within the LM step's band, [0.9, 1] × radius). The bounds
//! are honoured exactly: no point outside the box is ever evaluated (also not by the
//! finite differences of a model without exact directional derivatives, which go
//! one-sided at a bound).
//!
//! Every trial point is re-equilibrated (inner loop, [`solve_equilibrium`]) from the
//! tangent predictor δφ_d = −Φ_i δφ_i (eq. 34), then from the current φ_d; a trial
//! whose inner solve fails (or whose Φ_d* is singular) is rejected and shrinks the
//! radius.
//!
//! The Jacobian of C_g with respect to p_k is exact ([`crate::compliance_derivative`]:
//! dΦ_i/dp_k = Φ_d*⁻¹ (DΦ_i*[t_k] − DΦ_d*[t_k] Φ_i) along the tangent
//! t_k = (−Φ_i e_k, e_k), eqs. 33, 34, 36, with DΦ*[t_k] from
//! [`GraspModel::jacobians_directional`]; finite differences of Φ* only for a model
//! without it); that of the configuration term is dφ_d/dp_k = −Φ_i e_k (eq. 34).

use nalgebra::{DMatrix, DVector, DefaultAllocator, OMatrix, OVector, U1};

use crate::chart::Chart;
use crate::equilibrium::{InnerOptions, solve_equilibrium};
use crate::errors::RuntimeError;
use crate::eval::check_model;
use crate::model::ContactSpec;
use crate::model::{Dims, GraspModel, ModelAllocator};
use crate::tangent::{
    Factored, Stencil, Tangent, TangentOptions, compliance, compliance_derivative_factored,
    tangent_factored,
};
use crate::validity::{ConstraintKind, FORCE_TOLERANCE, contact_constraints, stability};

/// Which inputs the regulation moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Vary {
    /// Joint stiffness k_q only (paper Sec. VI-A).
    Kq,
    /// Synergy references σ only (Sec. VI-B).
    Sigma,
    /// Both (Sec. VI-C).
    Both,
}

/// One term of the configuration residual r_φ = φ_m − φ_des (eq. 51).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConfigEntry {
    /// Index into φ_d = [u, f, τ, q, η].
    pub index: usize,
    /// Desired value φ_des (in φ_d\[index\]'s unit).
    pub desired: f64,
    /// Diagonal entry of W_φ (eq. 52), ≥ 0, in 1/unit². The compliance term is
    /// normalised (≈ ½ relative error² with the default W_c), so a weight w makes an
    /// error of 1/√w in φ_d\[index\] cost as much as a 100 % compliance error.
    pub weight: f64,
}

/// The configuration target of eq. (52).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ConfigTarget {
    /// The terms of r_φ.
    pub entries: Vec<ConfigEntry>,
}

/// Options of [`regulate`].
#[derive(Debug, Clone, PartialEq)]
pub struct RegulateOptions {
    /// Maximum number of outer trust-region iterations (trial points).
    pub max_iter: usize,
    /// Converged when the relative compliance residual
    /// ‖W_c^{1/2} vec(C_des − C_g)‖ / ‖W_c^{1/2} vec(C_des)‖ ≤ `tol` (with the default
    /// W_c: ‖S(C_des − C_g)S‖_F / ‖S C_des S‖_F, see [`RegulateOptions::compliance_weights`])
    /// and every configuration term satisfies √w |φ_m − φ_des| ≤ `config_tol`.
    pub tol: f64,
    /// See `tol`.
    pub config_tol: f64,
    /// A target that is reached only approximately (a target typed with few digits):
    /// when the loop stops at a stationary point (or stalls, or hits `max_iter`) whose
    /// relative compliance residual is ≤ `accept_tol` (configuration within
    /// `config_tol`, contact constraints holding), the stop counts as
    /// [`OuterStop::Converged`]. Unlike `tol` it does not stop the loop early, so the
    /// answer is the closest state, not the first one within the tolerance. 0 (the
    /// default): only `tol` counts.
    pub accept_tol: f64,
    /// Also converged when the objective l ≤ `objective_tol`.
    pub objective_tol: f64,
    /// Stationary when, for every free parameter k, |∇_k l| / (max(‖J_k‖, 1) ‖r‖) ≤
    /// `gradient_tol`, with J_k = ∂r/∂p̃_k in scaled parameters: the cosine between the
    /// residual and the Jacobian's column, or, for a column shorter than 1 (a relative
    /// change of C_g smaller than 100 % over the scaled unit), its component along r.
    pub gradient_tol: f64,
    /// The loop stalls when the trust radius falls below `step_tol · (1 + ‖p̃‖)`
    /// (p̃ the scaled parameters).
    pub step_tol: f64,
    /// Initial trust radius in scaled parameters (k_q / its bound range, σ / 1 rad).
    pub initial_radius: f64,
    /// Diagonal of W_c over vec(C) (n_u² entries, column-major, ≥ 0). Default: entry
    /// (i, j) weighs (s_i s_j)² / ‖S C_des S‖_F², S = diag(s), with s_i the moment-row
    /// scale (`residual_scale()\[i\]`, the model's length scale) for angle coordinates
    /// ([`GraspModel::u_is_angle`]) and 1 for lengths: C entries in comparable units
    /// (mm/N) and a relative objective.
    ///
    /// The paper's Sec. VI results correspond to W_c = I on the raw entries
    /// (`Some(vec![1.0; n_u * n_u])`): on the 2-RRR gripper that reproduces (47) (k_q on
    /// the bounds [200, 200, 400, 200, 200, 400]) and (48), whereas the default weights,
    /// which count C_θθ in mm/N (×L²), give a different — in that metric better —
    /// compromise for unreachable targets. Reachable targets give the same answer.
    pub compliance_weights: Option<Vec<f64>>,
    /// Options of the inner loop at every trial point.
    pub inner: InnerOptions,
    /// Options of the canonical form (singularity threshold).
    pub tangent: TangentOptions,
    /// Regulate among physically valid grasps only (DESIGN.md, "Regulation among valid
    /// grasps"): every contact of [`GraspModel::contact`] pushes with f_n ≥ f_min, stays
    /// inside its exact friction cone where μ is declared (and its torsional limit), and
    /// the equilibrium is stable. `false` (the default) is the paper's unconstrained
    /// Algorithm 1.
    pub contact_constraints: bool,
}

impl Default for RegulateOptions {
    fn default() -> Self {
        RegulateOptions {
            max_iter: 200,
            tol: 1e-10,
            config_tol: 1e-8,
            accept_tol: 0.0,
            objective_tol: 1e-24,
            gradient_tol: 1e-8,
            step_tol: 1e-13,
            initial_radius: 0.5,
            compliance_weights: None,
            inner: InnerOptions::default(),
            tangent: TangentOptions::default(),
            contact_constraints: false,
        }
    }
}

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
        self.stop == OuterStop::Converged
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

/// The state at an equilibrium point.
struct State<M: GraspModel>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    phi_d: OVector<f64, M::D>,
    chart: Chart,
    phi_i: OVector<f64, M::I>,
    t: Tangent<M::D, M::I>,
    f: Factored<M::D>,
    c: OMatrix<f64, M::U, M::U>,
    r: DVector<f64>,
    obj: f64,
    /// Contact constraints: (contact, kind, value g ≥ 0 in N, ∂g/∂p̃ over all params).
    cons: Vec<(usize, ConstraintKind, f64, Vec<f64>)>,
    /// Stable equilibrium (true without contact constraints).
    stable: bool,
}

impl<M: GraspModel> State<M>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    /// Largest violation of the contact constraints, N; +∞ when unstable.
    fn violation(&self) -> f64 {
        if !self.stable {
            return f64::INFINITY;
        }
        self.cons
            .iter()
            .fold(0.0_f64, |a, c| a.max(-c.2 - FORCE_TOLERANCE))
            .max(0.0)
    }
}

/// A trial whose actual reduction is below this fraction of the predicted one gets a
/// second-order correction ([`Problem::second_order_correction`]).
const SOC_RATIO: f64 = 0.25;

/// Constraint values at which a contact constraint counts as active, N (a micronewton:
/// far below what a fingertip sensor resolves, far above the equilibrium's accuracy).
const ACTIVE_TOLERANCE: f64 = 1e-6;

/// A corrected trial: the state there and the (scaled, full) step that reached it.
type Corrected<M> = (State<M>, DVector<f64>);

/// The problem data.
struct Problem<'a, M: GraspModel> {
    m: &'a M,
    dims: Dims,
    /// Regulated entries of φ_i.
    params: Vec<usize>,
    lo: Vec<f64>,
    hi: Vec<f64>,
    scale: Vec<f64>,
    target: &'a DMatrix<f64>,
    /// √W_c over vec(C), column-major.
    sqrt_wc: Vec<f64>,
    /// ‖W_c^{1/2} vec(C_des)‖.
    target_norm: f64,
    /// (index, desired, √weight).
    cfg: Vec<(usize, f64, f64)>,
    opts: &'a RegulateOptions,
    /// The contacts, when constraints are on.
    specs: Vec<ContactSpec<'a>>,
}

impl<M: GraspModel> Problem<'_, M>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    fn n_res(&self) -> usize {
        self.dims.n_u * self.dims.n_u + self.cfg.len()
    }

    /// Equilibrium, tangent and residual at φ_i from the start `phi_d`. `Ok(None)` when
    /// the inner loop does not converge or Φ_d* is singular (at a trial point, also
    /// when the model produces NaN).
    fn evaluate(
        &self,
        mut phi_d: OVector<f64, M::D>,
        mut chart: Chart,
        phi_i: OVector<f64, M::I>,
        inner_total: &mut usize,
        strict: bool,
    ) -> Result<Option<State<M>>, RuntimeError> {
        let rep = match solve_equilibrium(self.m, &mut chart, &mut phi_d, &phi_i, &self.opts.inner)
        {
            Ok(rep) => rep,
            Err(e) if strict => return Err(e),
            Err(_) => return Ok(None),
        };
        *inner_total += rep.iterations;
        if !rep.converged() {
            return Ok(None);
        }
        let (t, f) = match tangent_factored(self.m, &chart, &phi_d, &phi_i, &self.opts.tangent) {
            Ok(x) => x,
            Err(e) if strict => return Err(e),
            Err(_) => return Ok(None),
        };
        let c = compliance(self.m, &t);
        let r = self.residual(&phi_d, &c);
        let obj = 0.5 * r.norm_squared();
        let (cons, stable) = if self.opts.contact_constraints {
            let [_, fo, to, _, _] = self.dims.d_offsets();
            let fv = &phi_d.as_slice()[fo..to];
            // δf = −Φ_i δφ_i (eq. 34), per scaled parameter
            let df: Vec<Vec<f64>> = self
                .params
                .iter()
                .zip(&self.scale)
                .map(|(&pk, &sc)| (fo..to).map(|row| -t.phi_i[(row, pk)] * sc).collect())
                .collect();
            let mut cons = contact_constraints(&self.specs, fv, &df);
            // an open unilateral contact carries no force on its branch: nothing to bound
            // (a trial step that closes it is re-equilibrated with the new active set)
            cons.retain(|(ci, ..)| {
                self.m
                    .unilateral(*ci)
                    .is_none_or(|u| chart.is_closed(u.index))
            });
            let stable = match stability(self.m, &chart, &phi_d, &phi_i) {
                Ok(s) => s.stable,
                Err(e) if strict => return Err(e),
                Err(_) => return Ok(None),
            };
            (cons, stable)
        } else {
            (Vec::new(), true)
        };
        Ok(Some(State {
            phi_d,
            chart,
            phi_i,
            t,
            f,
            c,
            r,
            obj,
            cons,
            stable,
        }))
    }

    /// Names of the constraints in `idx` of state `st`.
    fn constraint_names(&self, st: &State<M>, idx: &[usize]) -> Vec<String> {
        idx.iter()
            .map(|&k| {
                let (ci, kind, _, _) = &st.cons[k];
                let c = &self.specs[*ci];
                match kind {
                    ConstraintKind::Pushing => {
                        format!("{}: pushing (f_n >= {} N)", c.name, c.min_normal_force)
                    }
                    ConstraintKind::Cone => format!(
                        "{}: friction cone (|f_t| <= {} f_n)",
                        c.name,
                        c.friction.unwrap_or(0.0)
                    ),
                    ConstraintKind::Torsion => format!(
                        "{}: torsional friction (|m_n| <= {} mm f_n)",
                        c.name,
                        c.torsional_friction.unwrap_or(0.0)
                    ),
                }
            })
            .collect()
    }

    /// r = [W_c^{1/2} vec(C_des − C_g); W_φ^{1/2} r_φ] (eqs. 42, 52).
    fn residual(&self, phi_d: &OVector<f64, M::D>, c: &OMatrix<f64, M::U, M::U>) -> DVector<f64> {
        let n_u = self.dims.n_u;
        let mut r = DVector::zeros(self.n_res());
        for j in 0..n_u {
            for i in 0..n_u {
                let k = i + j * n_u;
                r[k] = self.sqrt_wc[k] * (self.target[(i, j)] - c[(i, j)]);
            }
        }
        for (e, &(index, desired, sw)) in self.cfg.iter().enumerate() {
            r[n_u * n_u + e] = sw * (phi_d[index] - desired);
        }
        r
    }

    /// ∂r/∂p̃ (scaled parameters), n_res × n_p.
    fn jacobian(&self, st: &State<M>) -> Result<DMatrix<f64>, RuntimeError> {
        let n_u = self.dims.n_u;
        let mut jac = DMatrix::zeros(self.n_res(), self.params.len());
        for (col, &pk) in self.params.iter().enumerate() {
            let (lo, hi, sc) = (self.lo[col], self.hi[col], self.scale[col]);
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
            if h > 0.0 {
                let dc = compliance_derivative_factored(
                    self.m, &st.chart, &st.phi_d, &st.phi_i, &st.t, &st.f, pk, h, stencil,
                )?;
                for j in 0..n_u {
                    for i in 0..n_u {
                        let k = i + j * n_u;
                        jac[(k, col)] = -self.sqrt_wc[k] * dc[(i, j)] * sc;
                    }
                }
            }
            for (e, &(index, _, sw)) in self.cfg.iter().enumerate() {
                jac[(n_u * n_u + e, col)] = -sw * st.t.phi_i[(index, pk)] * sc;
            }
        }
        Ok(jac)
    }

    /// Equilibrium, tangent and residual at φ_i = `pi_t` near the state `base`: the inner
    /// loop starts from the tangent predictor δφ_d = −Φ_i δφ_i (eq. 34), then from
    /// `base`'s φ_d. `Ok(None)` when both fail.
    fn evaluate_near(
        &self,
        base: &State<M>,
        pi_t: OVector<f64, M::I>,
        inner_total: &mut usize,
    ) -> Result<Option<State<M>>, RuntimeError> {
        let dpi = &pi_t - &base.phi_i;
        let pd_pred = &base.phi_d - &base.t.phi_i * &dpi;
        let trial = self.evaluate(pd_pred, base.chart, pi_t.clone(), inner_total, false)?;
        if trial.is_some() {
            return Ok(trial);
        }
        self.evaluate(base.phi_d.clone(), base.chart, pi_t, inner_total, false)
    }

    /// The second-order correction of a trial step `step` (scaled, full) from `st` that
    /// reached `trial`: the model's miss d = r(p + s) − (r + J s) is, to leading order,
    /// the residual's curvature along s (½ r''[s, s]); the corrected step s + c, with
    /// c the trust-region least-squares solution of J c ≈ −d on the free parameters
    /// (minimum norm: in the underdetermined case it moves along the directions that
    /// leave the matched entries unchanged to first order), cancels it, so that the
    /// corrected point follows a curved valley of l where the straight step leaves it.
    /// Projected onto the box (bounds honoured exactly). Returns the state there and the
    /// corrected step, `Ok(None)` when the inner loop fails there or c vanishes.
    #[allow(clippy::too_many_arguments)]
    fn second_order_correction(
        &self,
        st: &State<M>,
        trial: &State<M>,
        jac: &DMatrix<f64>,
        free: &[usize],
        step: &DVector<f64>,
        radius: f64,
        inner_total: &mut usize,
    ) -> Result<Option<Corrected<M>>, RuntimeError> {
        let np = self.params.len();
        let miss = &trial.r - &st.r - jac * step;
        let jf = jac.select_columns(free.iter());
        let cf = lm_step(&jf, &miss, radius);
        if cf.iter().all(|&x| x == 0.0) {
            return Ok(None);
        }
        let mut s2 = step.clone();
        for (a, &k) in free.iter().enumerate() {
            s2[k] += cf[a];
        }
        let mut pi_c = st.phi_i.clone();
        for k in 0..np {
            let pk = self.params[k];
            let p = (st.phi_i[pk] + self.scale[k] * s2[k]).clamp(self.lo[k], self.hi[k]);
            s2[k] = (p - st.phi_i[pk]) / self.scale[k];
            pi_c[pk] = p;
        }
        Ok(self
            .evaluate_near(trial, pi_c, inner_total)?
            .map(|soc| (soc, s2)))
    }

    /// (relative compliance residual, raw relative residual, config residual).
    fn measures(&self, st: &State<M>) -> (f64, f64, f64) {
        let n2 = self.dims.n_u * self.dims.n_u;
        let rc = st.r.rows(0, n2).norm() / self.target_norm;
        let mut num = 0.0;
        for j in 0..self.dims.n_u {
            for i in 0..self.dims.n_u {
                let d = self.target[(i, j)] - st.c[(i, j)];
                num += d * d;
            }
        }
        let raw = num.sqrt() / self.target.norm();
        let cfg =
            st.r.rows(n2, self.cfg.len())
                .iter()
                .fold(0.0_f64, |a, x| a.max(x.abs()));
        (rc, raw, cfg)
    }

    fn converged(&self, st: &State<M>) -> bool {
        let (rc, _, cfg) = self.measures(st);
        (rc <= self.opts.tol && cfg <= self.opts.config_tol) || st.obj <= self.opts.objective_tol
    }
}

/// Minimiser of ½‖r + J s‖² subject to ‖s‖ ≤ radius (Levenberg-Marquardt: s(λ) =
/// −(JᵀJ + λI)⁻¹ Jᵀ r, λ ≥ 0 found by bisection on ‖s(λ)‖), through the SVD of J;
/// singular values below 1e-12 σ_max are dropped (minimum-norm steps).
fn lm_step(j: &DMatrix<f64>, r: &DVector<f64>, radius: f64) -> DVector<f64> {
    let n = j.ncols();
    let svd = j.clone().svd(true, true);
    let (Some(u), Some(v_t)) = (svd.u.as_ref(), svd.v_t.as_ref()) else {
        // Invariant: both factors were requested.
        return DVector::zeros(n);
    };
    let sv = &svd.singular_values;
    let smax = sv.iter().fold(0.0_f64, |a, &x| a.max(x));
    let beta = u.tr_mul(r);
    let keep: Vec<bool> = sv.iter().map(|&s| s > 1e-12 * smax && s > 0.0).collect();
    let coef = |lambda: f64| -> Vec<f64> {
        (0..sv.len())
            .map(|i| {
                if keep[i] {
                    -sv[i] * beta[i] / (sv[i] * sv[i] + lambda)
                } else {
                    0.0
                }
            })
            .collect()
    };
    let norm = |c: &[f64]| c.iter().map(|x| x * x).sum::<f64>().sqrt();
    let mut c = coef(0.0);
    if norm(&c) > radius {
        let g = (0..sv.len())
            .filter(|&i| keep[i])
            .map(|i| (sv[i] * beta[i]).powi(2))
            .sum::<f64>()
            .sqrt();
        let mut hi = g / radius;
        let mut lo = hi * 1e-20;
        for _ in 0..200 {
            let mid = (lo * hi).sqrt();
            let nm = norm(&coef(mid));
            if nm > radius {
                lo = mid;
            } else {
                hi = mid;
                if nm >= 0.9 * radius {
                    break;
                }
            }
        }
        c = coef(hi);
    }
    let mut s = DVector::zeros(n);
    for (i, ci) in c.iter().enumerate() {
        if *ci != 0.0 {
            s.axpy(*ci, &v_t.row(i).transpose(), 1.0);
        }
    }
    s
}

/// The trust-region step of [`lm_step`] inside the box: the free parameters (`free`,
/// columns of `j`) whose step leaves their room `room[k] = (lower, upper)` (scaled,
/// relative to the current point) are held on the bound they cross, and the step is
/// recomputed for the others on the residual the held ones leave, r + J s_held, within
/// what remains of the radius; repeated until no free step leaves the box. In the
/// underdetermined case the other parameters take over the blocked one's share, where
/// truncating the whole step at the first bound would stall against it. Full (n_p)
/// scaled step.
fn box_lm_step(
    j: &DMatrix<f64>,
    r: &DVector<f64>,
    free: &[usize],
    room: &[(f64, f64)],
    radius: f64,
) -> DVector<f64> {
    let np = j.ncols();
    let mut held = DVector::zeros(np);
    let mut open: Vec<usize> = free.to_vec();
    let mut s = DVector::zeros(np);
    while !open.is_empty() {
        let rest = radius * radius - held.norm_squared();
        if rest <= 0.0 {
            break;
        }
        let r0 = r + j * &held;
        let z = lm_step(&j.select_columns(open.iter()), &r0, rest.sqrt());
        s.copy_from(&held);
        for (a, &k) in open.iter().enumerate() {
            s[k] = z[a];
        }
        let out: Vec<usize> = open
            .iter()
            .copied()
            .filter(|&k| s[k] < room[k].0 || s[k] > room[k].1)
            .collect();
        if out.is_empty() {
            return s;
        }
        for k in out {
            held[k] = s[k].clamp(room[k].0, room[k].1);
            open.retain(|&x| x != k);
        }
    }
    held
}

/// Whether `j` has fewer independent columns than columns (its numerical rank, with
/// [`lm_step`]'s threshold 1e-12 σ_max, below its column count): more free parameters
/// than the residual can pin down.
fn rank_deficient(j: &DMatrix<f64>) -> bool {
    let n = j.ncols();
    if j.nrows() < n {
        return true;
    }
    let sv = j.clone().svd(false, false).singular_values;
    let smax = sv.iter().fold(0.0_f64, |a, &x| a.max(x));
    sv.iter().filter(|&&s| s > 1e-12 * smax && s > 0.0).count() < n
}

/// Predicted reduction ½‖r‖² − ½‖r + J s‖² of the Gauss-Newton model.
fn predicted(j: &DMatrix<f64>, r: &DVector<f64>, s: &DVector<f64>) -> f64 {
    let lin = j * s + r;
    0.5 * (r.norm_squared() - lin.norm_squared())
}

/// The contact constraints' rows restricted to the free parameters: (values, gradients).
fn constraint_rows<M: GraspModel>(st: &State<M>, free: &[usize]) -> (Vec<f64>, DMatrix<f64>)
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let g: Vec<f64> = st.cons.iter().map(|c| c.2).collect();
    let gm = DMatrix::from_fn(st.cons.len(), free.len(), |k, a| st.cons[k].3[free[a]]);
    (g, gm)
}

/// Orthonormal basis of the null space of `a` (columns) and the minimum-norm solution
/// of `a s = c`, through the SVD.
fn null_space(a: &DMatrix<f64>, c: &DVector<f64>) -> (DVector<f64>, DMatrix<f64>) {
    let n = a.ncols();
    // pad to a square-or-tall matrix so that the SVD's V is complete
    let mut tall = DMatrix::zeros(a.nrows().max(n), n);
    tall.view_mut((0, 0), (a.nrows(), n)).copy_from(a);
    let mut cc = DVector::zeros(tall.nrows());
    cc.rows_mut(0, c.len()).copy_from(c);
    let svd = tall.svd(true, true);
    let (Some(u), Some(v_t)) = (svd.u.as_ref(), svd.v_t.as_ref()) else {
        return (DVector::zeros(n), DMatrix::identity(n, n));
    };
    let sv = &svd.singular_values;
    let smax = sv.iter().fold(0.0_f64, |a, &x| a.max(x));
    let mut s0 = DVector::zeros(n);
    let mut null = Vec::new();
    for i in 0..n {
        let vi = v_t.row(i).transpose();
        if sv[i] > 1e-10 * smax && sv[i] > 0.0 {
            let beta = u.column(i).dot(&cc);
            s0.axpy(beta / sv[i], &vi, 1.0);
        } else {
            null.push(vi);
        }
    }
    let nm = if null.is_empty() {
        DMatrix::zeros(n, 0)
    } else {
        DMatrix::from_columns(&null)
    };
    (s0, nm)
}

/// The Levenberg-Marquardt step of [`lm_step`] subject to the linearised contact
/// constraints g + G s ≥ 0 (an active-set method: the most violated constraint joins
/// the active set, held as an equality with a tenth of its slack kept, until the step
/// violates none).
fn constrained_step(
    j: &DMatrix<f64>,
    r: &DVector<f64>,
    g: &[f64],
    gm: &DMatrix<f64>,
    radius: f64,
) -> DVector<f64> {
    let m = g.len();
    let mut active: Vec<usize> = Vec::new();
    let mut s = lm_step(j, r, radius);
    for _ in 0..=m {
        let worst = (0..m)
            .filter(|k| !active.contains(k))
            .map(|k| (k, g[k] + gm.row(k).transpose().dot(&s)))
            .filter(|&(_, v)| v < -FORCE_TOLERANCE)
            .min_by(|a, b| a.1.total_cmp(&b.1));
        let Some((k, _)) = worst else {
            return s;
        };
        active.push(k);
        let ga = gm.select_rows(active.iter());
        // keep a tenth of the slack of satisfied constraints; restore violated ones
        let c = DVector::from_iterator(
            active.len(),
            active.iter().map(|&k| {
                if g[k] > 0.0 {
                    -0.9 * g[k]
                } else {
                    -g[k] + FORCE_TOLERANCE
                }
            }),
        );
        let (mut s0, nm) = null_space(&ga, &c);
        let n0 = s0.norm();
        if n0 > radius {
            s0 *= radius / n0;
        }
        if nm.ncols() == 0 {
            s = s0;
            continue;
        }
        let rest = (radius * radius - s0.norm_squared()).max(0.0).sqrt();
        let r0 = r + j * &s0;
        let z = if rest > 0.0 {
            lm_step(&(j * &nm), &r0, rest)
        } else {
            DVector::zeros(nm.ncols())
        };
        s = s0 + nm * z;
    }
    s
}

/// Regulates the grasp compliance: moves k_q and/or σ (per `vary`) from the state
/// (φ_d0, φ_i0) until C_g reaches `target` (eq. 42), optionally also steering φ_d
/// towards `config` (eq. 52); Algorithm 1 with the bounded trust-region method
/// described in the module documentation.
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
    let pb = setup(m, phi_i0, target, vary, config, opts)?;
    if phi_d0.len() != pb.dims.n_d() {
        return Err(RuntimeError::DimensionMismatch {
            what: "phi_d0",
            expected: pb.dims.n_d(),
            found: phi_d0.len(),
        });
    }
    run(&pb, chart0, phi_d0, phi_i0)
}

/// Validates the inputs and builds the problem.
fn setup<'a, M: GraspModel>(
    m: &'a M,
    phi_i0: &[f64],
    target: &'a DMatrix<f64>,
    vary: Vary,
    config: Option<&ConfigTarget>,
    opts: &'a RegulateOptions,
) -> Result<Problem<'a, M>, RuntimeError> {
    let dims = check_model(m)?;
    let (n_u, n_q, n_s) = (dims.n_u, dims.n_q, dims.n_s);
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
    mismatch("target rows", n_u, target.nrows())?;
    mismatch("target columns", n_u, target.ncols())?;
    mismatch("kq_min", n_q, m.kq_min().len())?;
    mismatch("kq_max", n_q, m.kq_max().len())?;
    mismatch("u_is_angle", n_u, m.u_is_angle().len())?;
    if let Some(index) = target.iter().position(|x| !x.is_finite()) {
        return Err(RuntimeError::InvalidTarget {
            what: "non-finite compliance entry",
            index,
        });
    }
    if opts.tol.is_nan()
        || opts.tol < 0.0
        || opts.accept_tol.is_nan()
        || opts.accept_tol < 0.0
        || opts.initial_radius.is_nan()
        || opts.initial_radius <= 0.0
    {
        return Err(RuntimeError::InvalidOption {
            what: "RegulateOptions: need tol >= 0, accept_tol >= 0 and initial_radius > 0",
        });
    }

    // Parameters, bounds, scales.
    let io = dims.i_offsets();
    let mut params = Vec::new();
    let mut lo = Vec::new();
    let mut hi = Vec::new();
    let mut scale = Vec::new();
    if matches!(vary, Vary::Kq | Vary::Both) {
        for k in 0..n_q {
            let (a, b) = (m.kq_min()[k], m.kq_max()[k]);
            if !(a.is_finite() && b.is_finite() && a > 0.0 && a <= b) {
                return Err(RuntimeError::InvalidModel {
                    what: "stiffness bounds need 0 < kq_min <= kq_max, finite",
                    index: k,
                });
            }
            params.push(io[1] + k);
            lo.push(a);
            hi.push(b);
            scale.push(if b > a { b - a } else { b.max(1.0) });
        }
    }
    if matches!(vary, Vary::Sigma | Vary::Both) {
        let bounds = m.sigma_bounds();
        if let Some((a, b)) = bounds {
            mismatch("sigma_min", n_s, a.len())?;
            mismatch("sigma_max", n_s, b.len())?;
        }
        for k in 0..n_s {
            let (a, b) = bounds.map_or((f64::NEG_INFINITY, f64::INFINITY), |(a, b)| (a[k], b[k]));
            if a.is_nan() || b.is_nan() || a > b {
                return Err(RuntimeError::InvalidModel {
                    what: "synergy bounds need sigma_min <= sigma_max",
                    index: k,
                });
            }
            params.push(io[2] + k);
            lo.push(a);
            hi.push(b);
            scale.push(1.0);
        }
    }
    for (c, &pk) in params.iter().enumerate() {
        let v = phi_i0[pk];
        if !(v >= lo[c] && v <= hi[c]) {
            return Err(RuntimeError::OutOfBounds {
                index: pk,
                value: v,
                lower: lo[c],
                upper: hi[c],
            });
        }
    }

    // Weights.
    let n2 = n_u * n_u;
    let sqrt_wc: Vec<f64> = match &opts.compliance_weights {
        Some(w) => {
            mismatch("compliance_weights", n2, w.len())?;
            if let Some(index) = w.iter().position(|x| !(x.is_finite() && *x >= 0.0)) {
                return Err(RuntimeError::InvalidTarget {
                    what: "compliance weights must be finite and >= 0",
                    index,
                });
            }
            w.iter().map(|x| x.sqrt()).collect()
        }
        None => {
            let s: Vec<f64> = (0..n_u)
                .map(|i| {
                    if m.u_is_angle()[i] {
                        m.residual_scale()[i]
                    } else {
                        1.0
                    }
                })
                .collect();
            let mut nrm = 0.0;
            for j in 0..n_u {
                for i in 0..n_u {
                    nrm += (s[i] * s[j] * target[(i, j)]).powi(2);
                }
            }
            let nrm = nrm.sqrt();
            (0..n2).map(|k| s[k % n_u] * s[k / n_u] / nrm).collect()
        }
    };
    let target_norm = (0..n2)
        .map(|k| (sqrt_wc[k] * target[(k % n_u, k / n_u)]).powi(2))
        .sum::<f64>()
        .sqrt();
    if !(target_norm > 0.0 && target_norm.is_finite()) {
        return Err(RuntimeError::InvalidTarget {
            what: "the (weighted) target compliance is zero",
            index: 0,
        });
    }
    let mut cfg = Vec::new();
    if let Some(ct) = config {
        for (e, en) in ct.entries.iter().enumerate() {
            if m.chart_len() > 0 && (3..6).contains(&en.index) && n_u >= 6 {
                return Err(RuntimeError::InvalidTarget {
                    what: "configuration entry on a rotation coordinate: with a rotation chart they are local and 0 at every answer",
                    index: e,
                });
            }
            if en.index >= dims.n_d() {
                return Err(RuntimeError::InvalidTarget {
                    what: "configuration index out of range (>= n_d)",
                    index: e,
                });
            }
            if !(en.desired.is_finite() && en.weight.is_finite() && en.weight >= 0.0) {
                return Err(RuntimeError::InvalidTarget {
                    what: "configuration entry needs a finite value and a weight >= 0",
                    index: e,
                });
            }
            cfg.push((en.index, en.desired, en.weight.sqrt()));
        }
    }
    let specs = if opts.contact_constraints {
        (0..m.n_contacts()).filter_map(|i| m.contact(i)).collect()
    } else {
        Vec::new()
    };
    Ok(Problem {
        m,
        dims,
        params,
        lo,
        hi,
        scale,
        target,
        sqrt_wc,
        target_norm,
        cfg,
        opts,
        specs,
    })
}

/// The trust-region loop.
fn run<M: GraspModel>(
    pb: &Problem<'_, M>,
    chart0: &Chart,
    phi_d0: &[f64],
    phi_i0: &[f64],
) -> Result<RegulateReport, RuntimeError>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let m = pb.m;
    let opts = pb.opts;
    let (d, i) = (m.dim_d(), m.dim_i());
    let np = pb.params.len();
    let mut inner_total = 0;
    let pd0 = OVector::<f64, M::D>::from_iterator_generic(d, U1, phi_d0.iter().copied());
    let pi0 = OVector::<f64, M::I>::from_iterator_generic(i, U1, phi_i0.iter().copied());
    let Some(mut st) = pb.evaluate(pd0.clone(), *chart0, pi0.clone(), &mut inner_total, true)?
    else {
        let mut pd = pd0;
        let mut chart = *chart0;
        // Best state of the failed start: rerun to get the inner loop's best point.
        let _ = solve_equilibrium(m, &mut chart, &mut pd, &pi0, &opts.inner);
        let n_u = pb.dims.n_u;
        return Ok(RegulateReport {
            stop: OuterStop::InnerFailure,
            outer_iterations: 0,
            inner_iterations: inner_total,
            phi_d: DVector::from_column_slice(pd.as_slice()),
            chart,
            phi_i: DVector::from_column_slice(pi0.as_slice()),
            compliance: DMatrix::from_element(n_u, n_u, f64::NAN),
            compliance_residual: f64::NAN,
            compliance_residual_raw: f64::NAN,
            config_residual: f64::NAN,
            objective: f64::NAN,
            stationarity: f64::NAN,
            active_bounds: Vec::new(),
            binding_constraints: Vec::new(),
            constraint_violation: f64::NAN,
            history: Vec::new(),
        });
    };
    let cons_on = opts.contact_constraints;
    let mut act: Vec<usize> = Vec::new();
    let mut jac = pb.jacobian(&st)?;
    let mut radius = opts.initial_radius;
    let mut outer = 0;
    let mut failures = 0usize;
    let mut fixed = vec![false; np];
    let mut cos_max;
    let mut history: Vec<IterationRecord> = Vec::new();
    let [_, k_off, s_off] = pb.dims.i_offsets();
    let stop = loop {
        // Gradient, active set and stationarity measure at the current state.
        let g = jac.tr_mul(&st.r);
        let rnorm = st.r.norm();
        cos_max = 0.0_f64;
        for k in 0..np {
            let p = st.phi_i[pb.params[k]];
            let at_lo = p <= pb.lo[k];
            let at_hi = p >= pb.hi[k];
            let degenerate = pb.lo[k] == pb.hi[k];
            fixed[k] = degenerate || (at_lo && g[k] > 0.0) || (at_hi && g[k] < 0.0);
        }
        // Contact constraints that are active and that the steepest descent would break:
        // the gradient that counts for stationarity is projected onto their null space.
        let mut gp = g.clone();
        act.clear();
        if cons_on {
            let free_now: Vec<usize> = (0..np).filter(|&k| !fixed[k]).collect();
            for (k, c) in st.cons.iter().enumerate() {
                let along: f64 = free_now.iter().map(|&p| -c.3[p] * g[p]).sum();
                if c.2 <= ACTIVE_TOLERANCE && along < 0.0 {
                    act.push(k);
                }
            }
            if !act.is_empty() && !free_now.is_empty() {
                let ga = DMatrix::from_fn(act.len(), free_now.len(), |a, b| {
                    st.cons[act[a]].3[free_now[b]]
                });
                let (_, nm) = null_space(&ga, &DVector::zeros(act.len()));
                let gf = DVector::from_iterator(free_now.len(), free_now.iter().map(|&p| g[p]));
                let pg = &nm * nm.tr_mul(&gf);
                for (a, &p) in free_now.iter().enumerate() {
                    gp[p] = pg[a];
                }
            }
        }
        for k in 0..np {
            if !fixed[k] {
                let jn = jac.column(k).norm().max(1.0);
                if rnorm > 0.0 {
                    cos_max = cos_max.max(gp[k].abs() / (jn * rnorm));
                }
            }
        }
        let violated = cons_on && st.violation() > 0.0;
        {
            let (rc, _, cfg) = pb.measures(&st);
            history.push(IterationRecord {
                iteration: outer,
                compliance_residual: rc,
                config_residual: cfg,
                objective: st.obj,
                trust_radius: radius,
                stationarity: cos_max,
                active_bounds: (0..np)
                    .filter(|&k| fixed[k])
                    .map(|k| pb.params[k])
                    .collect(),
                active_constraints: if cons_on {
                    pb.constraint_names(&st, &act)
                } else {
                    Vec::new()
                },
                constraint_violation: if cons_on { st.violation() } else { 0.0 },
                kq: st.phi_i.as_slice()[k_off..k_off + pb.dims.n_q].to_vec(),
                sigma: st.phi_i.as_slice()[s_off..s_off + pb.dims.n_s].to_vec(),
            });
        }
        if pb.converged(&st) && !violated {
            break OuterStop::Converged;
        }
        let any_fixed = fixed.iter().any(|&x| x);
        if cos_max <= opts.gradient_tol && !violated {
            break if !act.is_empty() {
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
        let zn = (0..np)
            .map(|k| (st.phi_i[pb.params[k]] / pb.scale[k]).powi(2))
            .sum::<f64>()
            .sqrt();
        if radius < opts.step_tol * (1.0 + zn) {
            break if violated {
                OuterStop::NoValidGrasp
            } else if failures > 0 {
                OuterStop::InnerFailure
            } else if cos_max <= opts.gradient_tol.sqrt() {
                // no step decreases l any more and the gradient is small to within the
                // accuracy of the finite-difference derivative of C_g (≈ √tol): a
                // minimum at the limit of precision, not a failure
                if !act.is_empty() {
                    OuterStop::StationaryOnConstraints
                } else if any_fixed {
                    OuterStop::StationaryOnBounds
                } else {
                    OuterStop::Stationary
                }
            } else if !act.is_empty() {
                // every descent direction is blocked by a contact constraint
                OuterStop::StationaryOnConstraints
            } else {
                OuterStop::Stalled
            };
        }

        // Subproblem on the free parameters.
        let free: Vec<usize> = (0..np).filter(|&k| !fixed[k]).collect();
        let jf = jac.select_columns(free.iter());
        let s_lm = lm_step(&jf, &st.r, radius);
        let gf = jf.tr_mul(&st.r);
        // Candidates in full scaled coordinates: projected LM, truncated LM, truncated
        // Cauchy.
        let to_full = |sf: &DVector<f64>| {
            let mut s = DVector::zeros(np);
            for (a, &k) in free.iter().enumerate() {
                s[k] = sf[a];
            }
            s
        };
        let cur = |k: usize| st.phi_i[pb.params[k]];
        let project = |s: &DVector<f64>| -> DVector<f64> {
            DVector::from_fn(np, |k, _| {
                let p = (cur(k) + pb.scale[k] * s[k]).clamp(pb.lo[k], pb.hi[k]);
                (p - cur(k)) / pb.scale[k]
            })
        };
        let truncate = |s: &DVector<f64>| -> DVector<f64> {
            let mut alpha = 1.0_f64;
            for k in 0..np {
                let ds = pb.scale[k] * s[k];
                if ds > 0.0 {
                    alpha = alpha.min((pb.hi[k] - cur(k)) / ds);
                } else if ds < 0.0 {
                    alpha = alpha.min((pb.lo[k] - cur(k)) / ds);
                }
            }
            project(&(s * alpha.max(0.0)))
        };
        let s_full = to_full(&s_lm);
        let gn = gf.norm();
        let jg = &jf * &gf;
        let tau = if jg.norm_squared() > 0.0 {
            (gn * gn / jg.norm_squared()).min(radius / gn)
        } else {
            radius / gn
        };
        let s_c = to_full(&(-&gf * tau));
        let s_box = {
            let room = |k: usize| {
                (
                    (pb.lo[k] - cur(k)) / pb.scale[k],
                    (pb.hi[k] - cur(k)) / pb.scale[k],
                )
            };
            let room: Vec<(f64, f64)> = (0..np).map(room).collect();
            box_lm_step(&jac, &st.r, &free, &room, radius)
        };
        let mut best: Option<(DVector<f64>, f64)> = None;
        for cand in [
            project(&s_box),
            project(&s_full),
            truncate(&s_full),
            truncate(&s_c),
        ] {
            let pr = predicted(&jac, &st.r, &cand);
            if pr > 0.0 && best.as_ref().is_none_or(|(_, b)| pr > *b) {
                best = Some((cand, pr));
            }
        }
        outer += 1;
        if cons_on && !st.cons.is_empty() {
            // the step must keep (or, from an invalid state, restore) the linearised
            // contact constraints g + G s ≥ 0
            let lin_ok = |cand: &DVector<f64>| {
                st.cons.iter().all(|c| {
                    let v = c.2 + (0..np).map(|p| c.3[p] * cand[p]).sum::<f64>();
                    v >= -FORCE_TOLERANCE
                })
            };
            if violated || best.as_ref().is_some_and(|(c, _)| !lin_ok(c)) {
                let (gv, gm) = constraint_rows(&st, &free);
                let cand = truncate(&to_full(&constrained_step(&jf, &st.r, &gv, &gm, radius)));
                let pr = predicted(&jac, &st.r, &cand);
                best = if violated || pr > 0.0 {
                    Some((cand, pr))
                } else {
                    None
                };
            }
        }
        let Some((step, pred)) = best else {
            radius *= 0.25;
            continue;
        };
        let snorm = step.norm();

        // Trial point: exact bounds, predictor δφ_d = −Φ_i δφ_i (eq. 34).
        let mut pi_t = st.phi_i.clone();
        for k in 0..np {
            pi_t[pb.params[k]] = (cur(k) + pb.scale[k] * step[k]).clamp(pb.lo[k], pb.hi[k]);
        }
        let dpi = &pi_t - &st.phi_i;
        let pd_pred = &st.phi_d - &st.t.phi_i * &dpi;
        let mut trial = pb.evaluate(pd_pred, st.chart, pi_t.clone(), &mut inner_total, false)?;
        if trial.is_none() {
            trial = pb.evaluate(st.phi_d.clone(), st.chart, pi_t, &mut inner_total, false)?;
        }
        let Some(new) = trial else {
            failures += 1;
            radius = 0.25 * snorm.min(radius);
            continue;
        };
        failures = 0;
        if cons_on {
            let (vc, vn) = (st.violation(), new.violation());
            if vc > 0.0 {
                // restoration: accept what reduces the violation
                if vn < vc {
                    st = new;
                    jac = pb.jacobian(&st)?;
                } else {
                    radius = 0.25 * snorm.min(radius);
                }
                continue;
            }
            if vn > 0.0 {
                // never accept an invalid trial state
                radius = 0.25 * snorm.min(radius);
                continue;
            }
        }
        let ared = st.obj - new.obj;
        let mut ratio = ared / pred;
        let (mut new, mut snorm) = (new, snorm);
        if ratio < SOC_RATIO && outer < opts.max_iter && rank_deficient(&jf) {
            // the Gauss-Newton model missed: one second-order correction from the trial
            // point (one more trial point); only with more free parameters than the rank
            // of their Jacobian (the underdetermined case), where the correction moves
            // along directions that keep the matched entries: a correction of a
            // determined problem would follow its least-determined direction instead
            let soc = pb.second_order_correction(
                &st,
                &new,
                &jac,
                &free,
                &step,
                radius,
                &mut inner_total,
            )?;
            if let Some((soc, s2)) = soc {
                outer += 1;
                let r2 = (st.obj - soc.obj) / pred;
                if r2 > ratio && !(cons_on && soc.violation() > 0.0) {
                    ratio = r2;
                    new = soc;
                    snorm = s2.norm();
                }
            }
        }
        if ratio < 0.25 {
            radius = 0.25 * snorm.min(radius);
        } else if ratio > 0.75 && snorm >= 0.9 * radius {
            // a good model and a step on the trust region's boundary: the LM step lands
            // anywhere in [0.9, 1] × radius (`lm_step`), so a test at 0.99 × radius
            // would almost never let the radius grow
            radius = (2.0 * radius).min(1e6);
        }
        if ratio > 1e-4 {
            st = new;
            jac = pb.jacobian(&st)?;
        }
    };
    let (rc, raw, cfg) = pb.measures(&st);
    let stop = match stop {
        OuterStop::Stationary
        | OuterStop::StationaryOnBounds
        | OuterStop::StationaryOnConstraints
        | OuterStop::Stalled
        | OuterStop::IterationLimit
            if rc <= opts.accept_tol
                && cfg <= opts.config_tol
                && !(cons_on && st.violation() > 0.0) =>
        {
            OuterStop::Converged
        }
        other => other,
    };
    let active_bounds = (0..np)
        .filter(|&k| fixed[k])
        .map(|k| pb.params[k])
        .collect();
    let mut binding_constraints = if cons_on {
        let idx: Vec<usize> = if stop == OuterStop::NoValidGrasp {
            (0..st.cons.len())
                .filter(|&k| st.cons[k].2 < -FORCE_TOLERANCE)
                .collect()
        } else {
            act.clone()
        };
        pb.constraint_names(&st, &idx)
    } else {
        Vec::new()
    };
    if cons_on && !st.stable {
        binding_constraints.push("stability".to_string());
    }
    let constraint_violation = st
        .cons
        .iter()
        .fold(0.0_f64, |a, c| a.max(-c.2 - FORCE_TOLERANCE))
        .max(0.0);
    Ok(RegulateReport {
        stop,
        outer_iterations: outer,
        inner_iterations: inner_total,
        phi_d: DVector::from_column_slice(st.phi_d.as_slice()),
        chart: st.chart,
        phi_i: DVector::from_column_slice(st.phi_i.as_slice()),
        compliance: DMatrix::from_fn(pb.dims.n_u, pb.dims.n_u, |r, c| st.c[(r, c)]),
        compliance_residual: rc,
        compliance_residual_raw: raw,
        config_residual: cfg,
        objective: st.obj,
        stationarity: cos_max,
        active_bounds,
        binding_constraints,
        constraint_violation,
        history,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_models::Toy2Dyn;

    /// The outer loop's Jacobian (scaled, weighted, with the configuration term) against
    /// central / one-sided differences of re-solved residuals.
    #[test]
    fn jacobian_matches_resolved_finite_differences() {
        let m = Toy2Dyn::default();
        let mut d0 = vec![0.0; 16];
        m.initial_phi_d(&mut d0);
        let target = DMatrix::from_row_slice(2, 2, &[15.0, 0.3, 0.3, 0.2]);
        let config = ConfigTarget {
            entries: vec![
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
            ],
        };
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
            let pb = setup(&m, &pi0, &target, Vary::Both, Some(&config), &opts).unwrap();
            let mut n = 0;
            let pd = DVector::from_column_slice(&d0);
            let pi = DVector::from_column_slice(&pi0);
            let st = pb
                .evaluate(pd, Chart::NONE, pi, &mut n, true)
                .unwrap()
                .unwrap();
            let jac = pb.jacobian(&st).unwrap();
            let r_at = |k: usize, delta: f64| {
                let mut pi = st.phi_i.clone();
                pi[k] += delta;
                let mut count = 0;
                pb.evaluate(st.phi_d.clone(), st.chart, pi, &mut count, true)
                    .unwrap()
                    .unwrap()
                    .r
            };
            for (col, &pk) in pb.params.iter().enumerate() {
                let sc = pb.scale[col];
                let dl = 1e-4 * sc;
                let p = st.phi_i[pk];
                let fd = if p + dl > pb.hi[col] {
                    (&st.r * 3.0 - r_at(pk, -dl) * 4.0 + r_at(pk, -2.0 * dl)) / (2.0 * dl)
                } else if p - dl < pb.lo[col] {
                    (&st.r * -3.0 + r_at(pk, dl) * 4.0 - r_at(pk, 2.0 * dl)) / (2.0 * dl)
                } else {
                    (r_at(pk, dl) - r_at(pk, -dl)) / (2.0 * dl)
                } * sc;
                let an = jac.column(col);
                let err = (an - &fd).norm();
                assert!(
                    err <= 1e-6 * fd.norm() + 1e-12,
                    "φ_i[{pk}] at {kq:?}: {an} vs {fd} ({err})"
                );
            }
        }
    }
}
