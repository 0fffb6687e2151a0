//! The engine of the outer loop (after OpEn's cache / engine / optimizer): Algorithm 1's
//! bounded trust-region iteration one step at a time, on the workspace's buffers. The
//! [`Problem`] evaluates a point (inner loop, tangent, residual, contact constraints,
//! stability) and the outer Jacobian; the [`Engine`] holds the state slots and runs the
//! steps of one iteration (docs/design.md, "Algorithm 1"): [`Engine::stationarity`]
//! (gradient, active set, stationarity measure), [`Engine::model_step`] (the
//! trust-region subproblem and its candidates), [`Engine::trial_point`] (the trial,
//! re-equilibrated from the tangent predictor), the contact constraints kept, the
//! reduction ratio with its second-order correction and [`Engine::accept_or_shrink`];
//! [`Engine::step`] composes them. The optimizer (`driver`) holds the loop, its stops and
//! the history.

// Index loops over parameters read best beside the bounds and scales they index.
#![allow(clippy::needless_range_loop)]

use alloc::vec::Vec;
use nalgebra::{DefaultAllocator, OMatrix, OVector, U1};

use super::TargetForm;
use super::metric::MAX_N;
use super::step::{
    box_lm_step, constrained_step, lm_step, mat_t_vec, mat_vec, norm_sq, null_space, predicted,
    qp_step, select_columns,
};
use super::workspace::{Buffers, ConstraintId, EvalScratch, ProblemData, State};
use crate::chart::Chart;
use crate::equilibrium::solve_equilibrium;
use crate::errors::RuntimeError;
use crate::linalg::sqrt;
use crate::model::{GraspModel, ModelAllocator};
use crate::point::{ModelPoint, Point};
use crate::tangent::{
    Factored, Stencil, Tangent, compliance, compliance_derivative_factored, tangent_factored,
};
use crate::validity::{
    ConstraintKind, Constraints, FORCE_TOLERANCE, contact_constraints, stability_in,
};

/// A trial whose actual reduction is below this fraction of the predicted one gets a
/// second-order correction ([`second_order_correction`]).
pub(crate) const SOC_RATIO: f64 = 0.25;

/// Constraint values at which a contact constraint counts as active, N (a micronewton:
/// far below what a fingertip sensor resolves, far above the equilibrium's accuracy).
const ACTIVE_TOLERANCE: f64 = 1e-6;

/// An n_u × n_u matrix of the model (C_g, dC_g/dp).
type UMatrix<M> = OMatrix<f64, <M as GraspModel>::U, <M as GraspModel>::U>;

/// What an equilibrium gives the constraints: its tangent, its factorisation and C_g.
type AtPoint<'x, M> = (
    &'x Tangent<<M as GraspModel>::D, <M as GraspModel>::I>,
    &'x Factored<<M as GraspModel>::D>,
    &'x UMatrix<M>,
);

/// One run's problem: the model, the problem data and the evaluation's buffers.
pub(crate) struct Problem<'a, M: GraspModel> {
    pub(crate) m: &'a M,
    pub(crate) d: &'a ProblemData,
    pub(crate) ev: &'a mut EvalScratch,
}

impl<M: GraspModel> Problem<'_, M>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    /// Equilibrium, tangent and residual at φ_i from the start `phi_d`, into `out`.
    /// `Ok(false)` when the inner loop does not converge or Φ_d* is singular (at a trial
    /// point, also when the model produces NaN).
    pub(crate) fn evaluate(
        &mut self,
        mut point: ModelPoint<M>,
        inner_total: &mut usize,
        strict: bool,
        out: &mut State<M>,
    ) -> Result<bool, RuntimeError> {
        let opts = &self.d.opts;
        let rep = match solve_equilibrium(self.m, &mut point, &opts.inner) {
            Ok(rep) => rep,
            Err(e) if strict => return Err(e),
            Err(_) => return Ok(false),
        };
        *inner_total += rep.iterations;
        if !rep.converged() {
            return Ok(false);
        }
        let (t, f) = match tangent_factored(self.m, &point, &opts.tangent) {
            Ok(x) => x,
            Err(e) if strict => return Err(e),
            Err(_) => return Ok(false),
        };
        let c = compliance(self.m, &t);
        // the regulated matrix; a C_g that cannot be inverted has no stiffness to compare
        let x = match opts.target_form {
            TargetForm::Compliance => c.clone(),
            TargetForm::Stiffness => match c.clone().try_inverse() {
                Some(k) if k.iter().all(|v| v.is_finite()) => k,
                _ => return Ok(false),
            },
        };
        if !self.constraints_at(&point, (&t, &f, &c), strict, out)? {
            return Ok(false);
        }
        if !self.residual(&point.phi_d, &x, &mut out.r) {
            // a metric on SPD compliances at a C_g that is not positive definite
            if strict {
                return Err(RuntimeError::InvalidOption {
                    what: "the start's C_g is not symmetric positive definite (an unstable or singular grasp), which a metric on SPD compliances needs: start elsewhere or use the frobenius metric",
                });
            }
            return Ok(false);
        }
        out.obj = 0.5 * norm_sq(&out.r);
        out.point = point;
        out.t = t;
        out.f = f;
        out.c = c;
        out.x = x;
        Ok(true)
    }

    /// The contact constraints g ≥ 0 at an equilibrium (φ_d, φ_i) with its tangent `t`
    /// and their gradients per scaled parameter, δf = −Φ_i δφ_i (eq. 34), and its
    /// stability, into `out` (nothing without contact constraints). `Ok(false)` when the
    /// stability test fails (not `strict`).
    fn constraints_at(
        &mut self,
        point: &ModelPoint<M>,
        (t, f, c): AtPoint<'_, M>,
        strict: bool,
        out: &mut State<M>,
    ) -> Result<bool, RuntimeError> {
        let np = self.d.params.len();
        out.cons.clear(np);
        out.stable = true;
        if self.d.n_bounds > 0 && !self.task_bounds(point, (t, f, c), strict, out)? {
            return Ok(false);
        }
        if !self.d.opts.contact_constraints {
            return Ok(true);
        }
        let [_, fo, to, _, _] = self.d.dims.d_offsets();
        let n_f = to - fo;
        let fv = &point.phi_d.as_slice()[fo..to];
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
                .is_some_and(|u| !point.chart.is_closed(u.index));
            if let (Some(spec), false) = (self.m.contact(ci), open) {
                contact_constraints(ci, &spec, fv, df, n_f, &mut out.cons);
            }
        }
        out.stable = match stability_in(self.m, point, &mut self.ev.stab) {
            Ok(s) => s.stable,
            Err(e) if strict => return Err(e),
            Err(_) => return Ok(false),
        };
        Ok(true)
    }

    /// The task's bounds as constraint rows g ≥ 0 ([`super::TaskTerm::scaled`]) with
    /// their gradients per scaled parameter from the exact dC_g/dp
    /// ([`Problem::dc_column`]), appended to `out.cons`. `Ok(false)` when a derivative
    /// fails (not `strict`).
    fn task_bounds(
        &mut self,
        point: &ModelPoint<M>,
        (t, f, c): AtPoint<'_, M>,
        strict: bool,
        out: &mut State<M>,
    ) -> Result<bool, RuntimeError> {
        let n_u = self.d.dims.n_u;
        let n2 = n_u * n_u;
        let np = self.d.params.len();
        for col in 0..np {
            let dc = match self.dc_column(point, t, f, col) {
                Ok(dc) => dc,
                Err(e) if strict => return Err(e),
                Err(_) => return Ok(false),
            };
            let dst = &mut self.ev.dc[col * n2..(col + 1) * n2];
            match dc {
                Some(dc) => dst.copy_from_slice(dc.as_slice()),
                None => dst.fill(0.0),
            }
        }
        for (index, term) in self.d.opts.task.iter().enumerate() {
            if !term.is_bound() {
                continue;
            }
            let g = term.scaled(term.value(c.as_slice(), n_u));
            let grad = out.cons.push(index, ConstraintKind::Task, g);
            for col in 0..np {
                let dc = &self.ev.dc[col * n2..(col + 1) * n2];
                let dv = term.derivative(c.as_slice(), dc, n_u);
                grad[col] = term.scaled_derivative(dv) * self.d.scale[col];
            }
        }
        Ok(true)
    }

    /// dC_g/dp for the regulated parameter `col` at an equilibrium (exact along the
    /// tangent, [`compliance_derivative_factored`]), with the stencil of a model without
    /// directional derivatives kept inside the box; `None` for a degenerate box
    /// (lo = hi, no direction to move).
    fn dc_column(
        &self,
        point: &ModelPoint<M>,
        t: &Tangent<M::D, M::I>,
        f: &Factored<M::D>,
        col: usize,
    ) -> Result<Option<UMatrix<M>>, RuntimeError> {
        let pk = self.d.params[col];
        let (lo, hi, sc) = (self.d.lo[col], self.d.hi[col], self.d.scale[col]);
        let p = point.phi_i[pk];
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
            compliance_derivative_factored(self.m, point, t, f, pk, h, stencil).map(Some)
        } else {
            Ok(None)
        }
    }

    /// r = [W_c^{1/2} vec(X_des − X); W_φ^{1/2} r_φ] (eqs. 42, 52), X = C_g or K_g
    /// ([`TargetForm`]), into `r` (within its capacity); with a metric on SPD
    /// compliances the first n_u² entries are vec(log(A C_g A) − L) instead. `false`
    /// when that C_g is not positive definite.
    fn residual(
        &self,
        phi_d: &OVector<f64, M::D>,
        c: &nalgebra::OMatrix<f64, M::U, M::U>,
        r: &mut Vec<f64>,
    ) -> bool {
        let n_u = self.d.dims.n_u;
        r.clear();
        if let Some(md) = &self.d.metric {
            let Some(e) = md.at(c.as_slice(), n_u) else {
                return false;
            };
            let mut v = [0.0; MAX_N * MAX_N];
            md.residual(&e, &mut v);
            r.extend_from_slice(&v[..n_u * n_u]);
        } else {
            for k in 0..n_u * n_u {
                r.push(
                    self.d
                        .weighted(k, |l| self.d.target[l] - c[(l % n_u, l / n_u)]),
                );
            }
        }
        for term in self.d.opts.task.iter().filter(|t| !t.is_bound()) {
            r.push(term.scaled(term.value(c.as_slice(), n_u)));
        }
        for &(index, desired, sw) in &self.d.cfg {
            r.push(sw * (phi_d[index] - desired));
        }
        true
    }

    /// ∂r/∂p̃ (scaled parameters), n_res × n_p column-major, into `jac`.
    pub(crate) fn jacobian(&self, st: &State<M>, jac: &mut [f64]) -> Result<(), RuntimeError> {
        let n_u = self.d.dims.n_u;
        let n_res = self.d.n_res();
        jac[..n_res * self.d.params.len()].fill(0.0);
        // a metric on SPD compliances: M = A C_g A's decomposition, for D log(M)
        let spd = match &self.d.metric {
            Some(md) => Some((
                md,
                md.at(st.c.as_slice(), n_u)
                    .ok_or(RuntimeError::InvalidOption {
                        what: "C_g is not positive definite at an accepted state",
                    })?,
            )),
            None => None,
        };
        let n2 = n_u * n_u;
        for (col, &pk) in self.d.params.iter().enumerate() {
            let sc = self.d.scale[col];
            let column = &mut jac[col * n_res..(col + 1) * n_res];
            if let Some(mut dc) = self.dc_column(&st.point, &st.t, &st.f, col)? {
                let eqs = self.d.opts.task.iter().filter(|t| !t.is_bound());
                for (e, term) in eqs.enumerate() {
                    let dv = term.derivative(st.c.as_slice(), dc.as_slice(), n_u);
                    column[n2 + e] = term.scaled_derivative(dv) * sc;
                }
                if self.d.opts.target_form == TargetForm::Stiffness {
                    // ∂K = −K ∂C K
                    dc = -(&st.x * &dc * &st.x);
                }
                if let Some((md, e)) = &spd {
                    let mut v = [0.0; MAX_N * MAX_N];
                    md.derivative(e, dc.as_slice(), &mut v);
                    for (out, x) in column[..n_u * n_u].iter_mut().zip(&v) {
                        *out = x * sc;
                    }
                } else {
                    for (k, out) in column[..n_u * n_u].iter_mut().enumerate() {
                        *out = -self.d.weighted(k, |l| dc[(l % n_u, l / n_u)]) * sc;
                    }
                }
            }
            for (e, &(index, _, sw)) in self.d.cfg.iter().enumerate() {
                column[n2 + self.d.n_eq + e] = -sw * st.t.phi_i[(index, pk)] * sc;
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
        let chart = base.point.chart;
        let predicted = Point::new(chart, predictor(base, &pi_t), pi_t.clone());
        if self.evaluate(predicted, inner_total, false, out)? {
            return Ok(true);
        }
        let from_base = Point::new(chart, base.point.phi_d.clone(), pi_t);
        self.evaluate(from_base, inner_total, false, out)
    }

    /// (relative compliance residual, raw relative residual, config residual).
    pub(crate) fn measures(&self, st: &State<M>) -> (f64, f64, f64) {
        let n_u = self.d.dims.n_u;
        let n2 = n_u * n_u;
        // the compliance entries relative to the target's norm (none for a task alone)
        // and the task's equalities, already relative
        let tn = self.d.target_norm;
        let n_eq = self.d.n_eq;
        let rc = if tn == 0.0 && n_eq == 0 {
            // a task of bounds alone: nothing to match
            0.0
        } else if n_eq == 0 {
            sqrt(norm_sq(&st.r[..n2])) / tn
        } else {
            let rel = if tn > 0.0 {
                norm_sq(&st.r[..n2]) / (tn * tn)
            } else {
                0.0
            };
            sqrt(rel + norm_sq(&st.r[n2..n2 + n_eq]))
        };
        let mut num = 0.0;
        for j in 0..n_u {
            for i in 0..n_u {
                let d = self.d.target[i + j * n_u] - st.x[(i, j)];
                num += d * d;
            }
        }
        let tr = self.d.target_norm_raw;
        let raw = if tr == 0.0 && n_eq == 0 {
            0.0
        } else if n_eq == 0 {
            sqrt(num) / tr
        } else {
            let raw_rel = if tr > 0.0 { num / (tr * tr) } else { 0.0 };
            sqrt(raw_rel + norm_sq(&st.r[n2..n2 + n_eq]))
        };
        let cfg = st.r[n2 + n_eq..]
            .iter()
            .fold(0.0_f64, |a, x| a.max(x.abs()));
        (rc, raw, cfg)
    }

    pub(crate) fn converged(&self, st: &State<M>) -> bool {
        let (rc, _, cfg) = self.measures(st);
        let o = &self.d.opts;
        (rc <= o.tol && cfg <= o.config_tol) || st.obj <= o.objective_tol
    }
}

/// The constraints of `ids` without repeats of the one before: a contact's faces of
/// one constraint (the friction cone's, the torsional limit's) are adjacent rows and
/// one constraint to the user.
pub(crate) fn distinct(
    ids: impl Iterator<Item = ConstraintId>,
) -> impl Iterator<Item = ConstraintId> {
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
    let dpi = pi - &base.point.phi_i;
    &base.point.phi_d - &base.t.phi_i * &dpi
}

/// Step of the second difference of [`step_curvature`], in scaled parameters along
/// the step's unit direction. C_g comes out of an LU solve with a relative accuracy
/// δ ≈ 1e-12 (the condition estimates of the shipped models times ε); a second
/// difference loses δ/h² to rounding and gains O(h²) of truncation, balanced at
/// h ≈ δ^{1/4} = 1e-3.
const CURVATURE_STEP: f64 = 1e-3;

/// The longest curvature correction c of a step s kept ([`Engine::curved_step`]),
/// ‖c‖ ≤ 0.1875 ‖s‖: Transtrum & Sethna's acceptance rule for geodesic acceleration,
/// 2‖a‖/‖v‖ ≤ α with α = 0.75, for the velocity v = s and the acceleration a = 2c
/// (the step is v + ½ a). Beyond it the second-order term is no longer small against
/// the step and the plain step is tried.
const ACCELERATION_RATIO: f64 = 0.1875;

/// The second-order term ½ r''[s, s] of the residual along the scaled step `s` from the
/// state `st`, into `out` (n_res), without a re-solve: the equilibrium curve through
/// `st` in the direction v = s/‖s‖ is φ(t) = (φ_d + t φ_d' + ½ t² φ_d'', φ_i + t v)
/// to third order, with φ_d' = −Φ_i v (eq. 34) and φ_d'' = −Φ_d*⁻¹ E'' from the second
/// difference E'' of E along the tangent line (E = 0 on the curve); the residual at
/// three points φ(t) (C_g of eq. 36 at each, a spatial model's chart re-centred there)
/// gives r'' by their second difference. The points are t = −h, 0, h where both ends
/// stay inside the box (error O(h²): the curve's O(t³) miss is odd in t and cancels),
/// else 0, h, 2h or −2h, −h, 0 (error O(h)), so that no point outside the box is
/// evaluated; `false` when none fits, when a point has no tangent (Φ_d* singular) or
/// the residual is not finite.
fn step_curvature<M: GraspModel>(
    pb: &Problem<'_, M>,
    st: &State<M>,
    s: &[f64],
    (rp, rm): (&mut Vec<f64>, &mut Vec<f64>),
    out: &mut [f64],
) -> bool
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let (m, d) = (pb.m, pb.d);
    let np = d.params.len();
    let sn = sqrt(norm_sq(&s[..np]));
    if sn == 0.0 || !sn.is_finite() {
        return false;
    }
    let h = CURVATURE_STEP;
    let mut vi = st.point.phi_i.clone();
    vi.fill(0.0);
    for k in 0..np {
        vi[d.params[k]] += d.scale[k] * s[k] / sn;
    }
    let inside = |t: f64| {
        (0..np).all(|k| {
            let p = st.point.phi_i[d.params[k]] + t * vi[d.params[k]];
            d.lo[k] <= p && p <= d.hi[k]
        })
    };
    let a = if inside(-h) && inside(h) {
        -h
    } else if inside(2.0 * h) {
        0.0
    } else if inside(-2.0 * h) {
        -2.0 * h
    } else {
        return false;
    };
    let ts = [a, a + h, a + 2.0 * h];
    let vd = -(&st.t.phi_i * &vi);
    let chart = st.point.chart;
    // E'' along the tangent line (E at the state itself, ≈ 0, included)
    let mut e = vd.clone();
    let mut acc = vd.clone();
    acc.fill(0.0);
    for (t, w) in ts.iter().zip([1.0, -2.0, 1.0]) {
        let pd = &st.point.phi_d + &vd * *t;
        let pi = &st.point.phi_i + &vi * *t;
        m.residual(&chart, &pd, &pi, &mut e);
        acc += &e * w;
    }
    // φ_d'' = −Φ_d*⁻¹ E''
    let mut dd = acc * (-1.0 / (h * h));
    st.f.solve_columns(m, dd.as_mut_slice());
    let bufs = [rp, rm];
    let mut at = [usize::MAX; 3];
    let mut used = 0;
    for (j, &t) in ts.iter().enumerate() {
        if t == 0.0 {
            continue;
        }
        let pd = &st.point.phi_d + &vd * t + &dd * (0.5 * t * t);
        let mut point = Point::new(chart, pd, &st.point.phi_i + &vi * t);
        if m.chart_len() > 0 {
            point.chart.recentre(&mut point.phi_d.as_mut_slice()[..6]);
        }
        let Ok((tg, _)) = tangent_factored(m, &point, &d.opts.tangent) else {
            return false;
        };
        let c = compliance(m, &tg);
        let x = match d.opts.target_form {
            TargetForm::Compliance => c,
            TargetForm::Stiffness => match c.try_inverse() {
                Some(k) => k,
                None => return false,
            },
        };
        if !pb.residual(&point.phi_d, &x, bufs[used]) {
            return false;
        }
        at[j] = used;
        used += 1;
    }
    let n_res = d.n_res();
    let r = |j: usize, k: usize| match at[j] {
        usize::MAX => st.r[k],
        b => bufs[b][k],
    };
    let f = 0.5 * sn * sn / (h * h);
    for k in 0..n_res {
        out[k] = f * (r(0, k) - 2.0 * r(1, k) + r(2, k));
    }
    out[..n_res].iter().all(|x| x.is_finite())
}

/// Whether the scaled step `s` (n_p) keeps the linearised contact constraints
/// g + G s ≥ 0 (to [`FORCE_TOLERANCE`]).
fn keeps_linearised(cons: &Constraints, s: &[f64]) -> bool {
    (0..cons.len()).all(|k| {
        let gk = cons.grad(k);
        let v = cons.values()[k] + s.iter().zip(gk).map(|(x, g)| x * g).sum::<f64>();
        v >= -FORCE_TOLERANCE
    })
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
    b: &mut Buffers,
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
        // a step already corrected for its predicted curvature (`b.curv`, [`curved_step`])
        // misses by what that prediction left out
        for k in 0..n_res {
            b.miss[k] = trial.r[k] - st.r[k] - b.miss[k] - b.curv[k];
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
    b: &mut Buffers,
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
    b: &mut Buffers,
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
    let mut pi_c = st.point.phi_i.clone();
    for k in 0..np {
        let pk = d.params[k];
        let p = (st.point.phi_i[pk] + d.scale[k] * b.s2[k]).clamp(d.lo[k], d.hi[k]);
        b.s2[k] = (p - st.point.phi_i[pk]) / d.scale[k];
        pi_c[pk] = p;
    }
    let (trial, out) = pair(states, tri, soc);
    pb.evaluate_near(trial, pi_c, inner_total, out)
}

/// The outer loop's counters, read by the optimizer's stops and moved by the engine's
/// steps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Progress {
    /// Trust radius in scaled parameters.
    pub(crate) radius: f64,
    /// Outer iterations (trial points evaluated).
    pub(crate) outer: usize,
    /// Trial points in a row whose inner solve failed.
    pub(crate) failures: usize,
    /// Inner iterations, in total.
    pub(crate) inner: usize,
}

/// The radius after a trial with reduction ratio `ratio` by a step of length `snorm`
/// (docs/design.md, "Algorithm 1", step 4): a quarter of the shorter of the step and
/// the radius after a poor prediction (ratio < 1/4), doubled (to at most 1e6) after a
/// good one (ratio > 3/4) by a step on the trust region's boundary, else unchanged. The
/// LM step lands anywhere in [0.9, 1] × radius ([`lm_step`]), so a boundary test at
/// 0.99 × radius would almost never let the radius grow.
pub(crate) fn next_radius(radius: f64, ratio: f64, snorm: f64) -> f64 {
    if ratio < 0.25 {
        shrunk(radius, snorm)
    } else if ratio > 0.75 && snorm >= 0.9 * radius {
        (2.0 * radius).min(1e6)
    } else {
        radius
    }
}

/// The radius after a rejected trial by a step of length `snorm`.
pub(crate) fn shrunk(radius: f64, snorm: f64) -> f64 {
    0.25 * snorm.min(radius)
}

/// The scaled step `s` (n_p) from the parameters of `phi_i` projected onto the box,
/// into `out`.
fn project(d: &ProblemData, phi_i: &[f64], s: &[f64], out: &mut [f64]) {
    for k in 0..d.params.len() {
        let c = phi_i[d.params[k]];
        let p = (c + d.scale[k] * s[k]).clamp(d.lo[k], d.hi[k]);
        out[k] = (p - c) / d.scale[k];
    }
}

/// The scaled step `s` (n_p) from the parameters of `phi_i` truncated at the first
/// bound it crosses (then projected, for the rounding), into `out`.
fn truncate(d: &ProblemData, phi_i: &[f64], s: &[f64], out: &mut [f64]) {
    let np = d.params.len();
    let mut alpha = 1.0_f64;
    for k in 0..np {
        let (c, ds) = (phi_i[d.params[k]], d.scale[k] * s[k]);
        if ds > 0.0 {
            alpha = alpha.min((d.hi[k] - c) / ds);
        } else if ds < 0.0 {
            alpha = alpha.min((d.lo[k] - c) / ds);
        }
    }
    let alpha = alpha.max(0.0);
    for k in 0..np {
        let c = phi_i[d.params[k]];
        let sk = s[k] * alpha;
        let p = (c + d.scale[k] * sk).clamp(d.lo[k], d.hi[k]);
        out[k] = (p - c) / d.scale[k];
    }
}

/// The step `sf` on the free parameters `free` in full (n_p) coordinates, into `s`.
fn to_full(sf: &[f64], free: &[usize], np: usize, s: &mut [f64]) {
    s[..np].fill(0.0);
    for (a, &k) in free.iter().enumerate() {
        s[k] = sf[a];
    }
}

/// The active contact constraints of `st` that the steepest descent −g would break
/// (value within [`ACTIVE_TOLERANCE`], moving outward along −g on the parameters not
/// held), into `b.act`, and the gradient that counts for stationarity, projected onto
/// their null space (N Nᵀ g on the free parameters), into `b.gp`.
fn blocking_constraints<M: GraspModel>(st: &State<M>, b: &mut Buffers, np: usize)
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    b.free_now.clear();
    b.free_now.extend((0..np).filter(|&k| !b.fixed[k]));
    for k in 0..st.cons.len() {
        let gk = st.cons.grad(k);
        let along: f64 = b.free_now.iter().map(|&p| -gk[p] * b.g[p]).sum();
        if st.cons.values()[k] <= ACTIVE_TOLERANCE && along < 0.0 {
            b.act.push(k);
        }
    }
    if b.act.is_empty() || b.free_now.is_empty() {
        return;
    }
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

/// The engine of the outer loop (OpEn's engine): the problem, the three state slots
/// (current, trial, correction) and the step buffers of the workspace, with one method
/// per step of Algorithm 1's iteration ([`Engine::step`] runs one iteration).
pub(crate) struct Engine<'a, M: GraspModel>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    pub(crate) pb: Problem<'a, M>,
    pub(crate) states: &'a mut [State<M>; 3],
    pub(crate) b: &'a mut Buffers,
    /// Slots of the current state, the trial and the correction.
    pub(crate) cur: usize,
    pub(crate) tri: usize,
    pub(crate) soc: usize,
}

impl<'a, M: GraspModel> Engine<'a, M>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    /// The engine on a workspace's parts (the problem data filled for this run).
    pub(crate) fn new(
        m: &'a M,
        d: &'a ProblemData,
        ev: &'a mut EvalScratch,
        states: &'a mut [State<M>; 3],
        b: &'a mut Buffers,
    ) -> Self {
        Engine {
            pb: Problem { m, d, ev },
            states,
            b,
            cur: 0,
            tri: 1,
            soc: 2,
        }
    }

    /// The current state.
    pub(crate) fn current(&self) -> &State<M> {
        &self.states[self.cur]
    }

    /// Evaluates the start (φ_d0 with `chart0`, φ_i0) into the current slot and the
    /// outer Jacobian there. `Ok(false)` when the inner loop does not converge: the slot
    /// then holds the inner loop's best point with C_g = NaN. Errors: the model produces
    /// NaN there or Φ_d* is singular.
    pub(crate) fn start(
        &mut self,
        chart0: &Chart,
        phi_d0: &[f64],
        phi_i0: &[f64],
        inner: &mut usize,
    ) -> Result<bool, RuntimeError> {
        let m = self.pb.m;
        let np = self.pb.d.params.len();
        let (d, i) = (m.dim_d(), m.dim_i());
        let pd0 = OVector::<f64, M::D>::from_iterator_generic(d, U1, phi_d0.iter().copied());
        let pi0 = OVector::<f64, M::I>::from_iterator_generic(i, U1, phi_i0.iter().copied());
        let p0 = Point::new(*chart0, pd0, pi0);
        let st = &mut self.states[self.cur];
        if self.pb.evaluate(p0.clone(), inner, true, st)? {
            self.b.act.clear();
            self.pb.jacobian(&self.states[self.cur], &mut self.b.jac)?;
            self.b.fixed[..np].fill(false);
            return Ok(true);
        }
        // Best state of the failed start: rerun to get the inner loop's best point.
        st.point = p0;
        let _ = solve_equilibrium(m, &mut st.point, &self.pb.d.opts.inner);
        st.c.fill(f64::NAN);
        st.x.fill(f64::NAN);
        Ok(false)
    }

    /// The gradient g = Jᵀ r at the current state, the active set (docs/design.md,
    /// "Algorithm 1", step 1: parameters on a bound whose gradient points outward are
    /// held, into `b.fixed`; with contact constraints, those that block the steepest
    /// descent, into `b.act`) and the stationarity measure
    /// max_k |∇_k l| / (max(‖J_k‖, 1) ‖r‖) over the free parameters (the gradient
    /// projected onto the blocking constraints' null space).
    pub(crate) fn stationarity(&mut self) -> f64 {
        let d = self.pb.d;
        let (np, n_res) = (d.params.len(), d.n_res());
        let st = &self.states[self.cur];
        let b = &mut *self.b;
        mat_t_vec(&b.jac, n_res, np, &st.r, &mut b.g);
        let rnorm = sqrt(norm_sq(&st.r));
        for k in 0..np {
            let p = st.point.phi_i[d.params[k]];
            let at_lo = p <= d.lo[k];
            let at_hi = p >= d.hi[k];
            let degenerate = d.lo[k] == d.hi[k];
            b.fixed[k] = degenerate || (at_lo && b.g[k] > 0.0) || (at_hi && b.g[k] < 0.0);
        }
        b.gp[..np].copy_from_slice(&b.g[..np]);
        b.act.clear();
        if d.constrained() {
            blocking_constraints(st, b, np);
        }
        let mut cos_max = 0.0_f64;
        for k in 0..np {
            if !b.fixed[k] {
                let jn = sqrt(norm_sq(&b.jac[k * n_res..(k + 1) * n_res])).max(1.0);
                if rnorm > 0.0 {
                    cos_max = cos_max.max(b.gp[k].abs() / (jn * rnorm));
                }
            }
        }
        cos_max
    }

    /// The trust-region subproblem on the free parameters (step 2): their Jacobian
    /// (`b.jf`), the LM step (`b.s_lm`, in full coordinates `b.s_full`), the Cauchy step
    /// (`b.s_c`) and the box-aware step (`b.s_box`). Returns the numerical rank of the
    /// free Jacobian.
    fn subproblem(&mut self, radius: f64) -> usize {
        let d = self.pb.d;
        let (np, n_res) = (d.params.len(), d.n_res());
        let st = &self.states[self.cur];
        let b = &mut *self.b;
        b.free.clear();
        b.free.extend((0..np).filter(|&k| !b.fixed[k]));
        let nf = b.free.len();
        select_columns(&b.jac, n_res, &b.free, &mut b.jf);
        let rank = lm_step(&b.jf, nf, &st.r, radius, &mut b.scratch, &mut b.s_lm);
        mat_t_vec(&b.jf, n_res, nf, &st.r, &mut b.gf);
        to_full(&b.s_lm, &b.free, np, &mut b.s_full);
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
        to_full(&b.cand, &b.free, np, &mut b.s_c);
        let at = st.point.phi_i.as_slice();
        for k in 0..np {
            let c = at[d.params[k]];
            b.room[k] = ((d.lo[k] - c) / d.scale[k], (d.hi[k] - c) / d.scale[k]);
        }
        let jac = &b.jac[..n_res * np];
        box_lm_step(
            jac,
            &st.r,
            &b.free,
            &b.room,
            radius,
            &mut b.scratch,
            &mut b.s_box,
        );
        rank
    }

    /// Of the candidates (the box-aware step, the LM step projected onto and truncated
    /// at the box, the truncated Cauchy step), the one the Gauss-Newton model predicts
    /// best, into `b.best`; its predicted reduction, `None` when none predicts one.
    fn best_candidate(&mut self) -> Option<f64> {
        let d = self.pb.d;
        let (np, n_res) = (d.params.len(), d.n_res());
        let st = &self.states[self.cur];
        let at = st.point.phi_i.as_slice();
        let b = &mut *self.b;
        let mut best_pred: Option<f64> = None;
        for which in 0..4 {
            match which {
                0 => project(d, at, &b.s_box, &mut b.cand),
                1 => project(d, at, &b.s_full, &mut b.cand),
                2 => truncate(d, at, &b.s_full, &mut b.cand),
                _ => truncate(d, at, &b.s_c, &mut b.cand),
            }
            let pr = predicted(&b.jac[..n_res * np], &st.r, &b.cand[..np], &mut b.lin);
            if pr > 0.0 && best_pred.is_none_or(|bp| pr > bp) {
                best_pred = Some(pr);
                b.best[..np].copy_from_slice(&b.cand[..np]);
            }
        }
        best_pred
    }

    /// With contact constraints: the step must keep (or, from an invalid state,
    /// restore) the linearised constraints g + G s ≥ 0 (docs/design.md, "Regulation
    /// among valid grasps"). When the best candidate `best_pred` breaks them, or the
    /// state is `violated`, the constrained step replaces it in `b.best`; returns the
    /// prediction of the step in `b.best` (`None`: no step).
    fn constrained_candidate(
        &mut self,
        radius: f64,
        violated: bool,
        best_pred: Option<f64>,
    ) -> Option<f64> {
        let d = self.pb.d;
        let (np, n_res) = (d.params.len(), d.n_res());
        let st = &self.states[self.cur];
        let b = &mut *self.b;
        if !(violated || (best_pred.is_some() && !keeps_linearised(&st.cons, &b.best[..np]))) {
            return best_pred;
        }
        let (nc, nf) = (st.cons.len(), b.free.len());
        for k in 0..nc {
            b.gv[k] = st.cons.values()[k];
            let gk = st.cons.grad(k);
            for (a, &p) in b.free.iter().enumerate() {
                b.gm[k + a * nc] = gk[p];
            }
        }
        let (gv, gm) = (&b.gv[..nc], &b.gm[..nc * nf]);
        constrained_step(
            &b.jf,
            nf,
            &st.r,
            gv,
            gm,
            radius,
            &mut b.scratch,
            &mut b.s_lm,
        );
        to_full(&b.s_lm, &b.free, np, &mut b.s_full);
        truncate(d, st.point.phi_i.as_slice(), &b.s_full, &mut b.cand);
        let pr = predicted(&b.jac[..n_res * np], &st.r, &b.cand[..np], &mut b.lin);
        if violated || pr > 0.0 {
            b.best[..np].copy_from_slice(&b.cand[..np]);
            Some(pr)
        } else {
            None
        }
    }

    /// The model step (step 2): the subproblem, its best candidate and, with contact
    /// constraints, the constrained step, into `b.best`. Returns its predicted
    /// reduction (`None`: no candidate predicts one) and the rank of the free Jacobian.
    pub(crate) fn model_step(&mut self, radius: f64, violated: bool) -> (Option<f64>, usize) {
        self.b.curv.fill(0.0);
        let rank = self.subproblem(radius);
        let mut pred = self.best_candidate();
        let st = &self.states[self.cur];
        if self.pb.d.constrained() && !st.cons.is_empty() {
            pred = self.constrained_candidate(radius, violated, pred);
        }
        (pred, rank)
    }

    /// In the underdetermined case, the model step `b.best` corrected
    /// for the residual's curvature before its trial (geodesic acceleration, Transtrum &
    /// Sethna 2012; docs/design.md, "Algorithm 1"): with d = ½ r''[s, s]
    /// ([`step_curvature`], no re-solve), the correction c is the trust-region
    /// least-squares solution of J c ≈ −d on the free parameters, the same as the
    /// second-order correction computes from a trial's miss, and the trial goes to
    /// s + c (projected onto the box). A correction longer than [`ACCELERATION_RATIO`]
    /// ‖s‖, or one that breaks the linearised contact constraints the step keeps, is
    /// dropped (the plain step is tried, as before). d stays in `b.curv` for the
    /// second-order correction of the corrected trial. From an invalid state (the step
    /// restores the constraints) and in the determined case (the second-order
    /// correction's reason, [`Engine::reduction_ratio`]) the step is not corrected.
    /// Returns whether the step was corrected.
    fn curved_step(&mut self, rank: usize, radius: f64, violated: bool) -> bool {
        let d = self.pb.d;
        let (np, n_res) = (d.params.len(), d.n_res());
        let b = &mut *self.b;
        let nf = b.free.len();
        if !d.opts.curvature || violated || rank >= nf {
            return false;
        }
        let st = &self.states[self.cur];
        let ok = step_curvature(
            &self.pb,
            st,
            &b.best[..np],
            (&mut b.r_plus, &mut b.r_minus),
            &mut b.curv[..n_res],
        );
        if ok {
            lm_step(
                &b.jf,
                nf,
                &b.curv[..n_res],
                radius,
                &mut b.scratch,
                &mut b.cand,
            );
            let cn = sqrt(norm_sq(&b.cand[..nf]));
            if cn > 0.0 && cn <= ACCELERATION_RATIO * sqrt(norm_sq(&b.best[..np])) {
                b.s2[..np].copy_from_slice(&b.best[..np]);
                for (a, &k) in b.free.iter().enumerate() {
                    b.s2[k] += b.cand[a];
                }
                project(d, st.point.phi_i.as_slice(), &b.s2, &mut b.cand);
                // with contact constraints, only a correction that keeps the linearised
                // constraints the step kept
                if keeps_linearised(&st.cons, &b.cand[..np]) {
                    b.best[..np].copy_from_slice(&b.cand[..np]);
                    return true;
                }
            }
        }
        b.curv.fill(0.0);
        false
    }

    /// The trial point of the step `b.best` (step 3), with the bounds honoured exactly,
    /// re-equilibrated from the tangent predictor δφ_d = −Φ_i δφ_i (eq. 34), into the
    /// trial slot. `Ok(false)` when its inner solve fails or Φ_d* is singular there.
    pub(crate) fn trial_point(&mut self, inner: &mut usize) -> Result<bool, RuntimeError> {
        let d = self.pb.d;
        let st = &self.states[self.cur];
        let mut pi_t = st.point.phi_i.clone();
        for k in 0..d.params.len() {
            let pk = d.params[k];
            pi_t[pk] = (st.point.phi_i[pk] + d.scale[k] * self.b.best[k]).clamp(d.lo[k], d.hi[k]);
        }
        let (base, out) = pair(self.states, self.cur, self.tri);
        self.pb.evaluate_near(base, pi_t, inner, out)
    }

    /// With contact constraints, after a trial (step of length `snorm`): from an
    /// invalid current state, the trial is accepted when it reduces the violation
    /// (restoration); a trial that violates the constraints the linearisation kept gets
    /// one constraint correction ([`constraint_correction`], one more trial point), and
    /// is rejected when that does not restore them. Returns the length of the step to
    /// judge by the reduction ratio, `None` when the iteration is over (accepted by
    /// restoration, or rejected: the radius shrunk).
    fn keep_valid(&mut self, it: &mut Progress, snorm: f64) -> Result<Option<f64>, RuntimeError> {
        let np = self.pb.d.params.len();
        let (vc, vn) = (
            self.current().violation(),
            self.states[self.tri].violation(),
        );
        if vc > 0.0 {
            if vn < vc {
                self.accept()?;
            } else {
                it.radius = shrunk(it.radius, snorm);
            }
            return Ok(None);
        }
        if vn <= 0.0 {
            return Ok(Some(snorm));
        }
        // The linearised constraints held, the trial does not: their curvature. A step
        // along a constraint's bound (an unloaded contact at its cone's apex, whose
        // forces stay 0 only to first order) leaves it to second order, by ≈ ½ g''[s, s],
        // however small the slack tolerance; shrinking the radius until that falls below
        // the 1e-9 N tolerance crawls (radius ≈ 1e-4). One correction back onto the
        // valid side from the trial point, as the second-order correction of the
        // objective.
        let slots = (self.cur, self.tri, self.soc);
        let n_res = self.pb.d.n_res();
        if it.outer < self.pb.d.opts.max_iter
            && constraint_correction(
                &mut self.pb,
                self.states,
                slots,
                self.b,
                (n_res, snorm),
                &mut it.inner,
            )?
        {
            it.outer += 1;
            if self.states[self.soc].violation() == 0.0 {
                core::mem::swap(&mut self.tri, &mut self.soc);
                self.b.best[..np].copy_from_slice(&self.b.s2[..np]);
                return Ok(Some(sqrt(norm_sq(&self.b.best[..np]))));
            }
        }
        // never accept an invalid trial state
        it.radius = shrunk(it.radius, snorm);
        Ok(None)
    }

    /// The ratio of the actual to the predicted reduction `pred` of the trial (step 4),
    /// with the step's length `snorm`. In the underdetermined case (`rank` below the
    /// number of free parameters) a ratio below [`SOC_RATIO`] earns one second-order
    /// correction ([`second_order_correction`], one more trial point), which replaces
    /// the trial when it does better (and, with contact constraints, stays valid).
    /// Returns the ratio and the length of the step taken.
    fn reduction_ratio(
        &mut self,
        pred: f64,
        rank: usize,
        snorm: f64,
        it: &mut Progress,
    ) -> Result<(f64, f64), RuntimeError> {
        let d = self.pb.d;
        let ratio = (self.current().obj - self.states[self.tri].obj) / pred;
        // only in the underdetermined case, where the correction moves along directions
        // that keep the matched entries: a correction of a determined problem would
        // follow its least-determined direction instead
        if !(ratio < SOC_RATIO && it.outer < d.opts.max_iter && rank < self.b.free.len()) {
            return Ok((ratio, snorm));
        }
        let slots = (self.cur, self.tri, self.soc);
        let n_res = d.n_res();
        let b = &mut *self.b;
        if !second_order_correction(
            &mut self.pb,
            self.states,
            slots,
            b,
            n_res,
            it.radius,
            &mut it.inner,
        )? {
            return Ok((ratio, snorm));
        }
        it.outer += 1;
        let c = &self.states[self.soc];
        let r2 = (self.current().obj - c.obj) / pred;
        if r2 > ratio && !(d.constrained() && c.violation() > 0.0) {
            core::mem::swap(&mut self.tri, &mut self.soc);
            return Ok((r2, sqrt(norm_sq(&self.b.s2[..d.params.len()]))));
        }
        Ok((ratio, snorm))
    }

    /// The trial becomes the current state, with its outer Jacobian.
    fn accept(&mut self) -> Result<(), RuntimeError> {
        core::mem::swap(&mut self.cur, &mut self.tri);
        self.pb.jacobian(&self.states[self.cur], &mut self.b.jac)
    }

    /// The radius update of a trial with reduction ratio `ratio` by a step of length
    /// `snorm` ([`next_radius`]), and the trial accepted when ratio > 1e-4.
    pub(crate) fn accept_or_shrink(
        &mut self,
        ratio: f64,
        snorm: f64,
        it: &mut Progress,
    ) -> Result<(), RuntimeError> {
        it.radius = next_radius(it.radius, ratio, snorm);
        if ratio > 1e-4 {
            self.accept()?;
        }
        Ok(())
    }

    /// One iteration of the bounded trust-region method from the current state (after
    /// [`Engine::stationarity`], whose active set it uses): the model step, its trial
    /// point, the contact constraints kept, the reduction ratio and the acceptance or
    /// the shrunk radius (docs/design.md, "Algorithm 1", steps 2–4).
    pub(crate) fn step(&mut self, it: &mut Progress) -> Result<(), RuntimeError> {
        let cons_on = self.pb.d.constrained();
        let violated = cons_on && self.current().violation() > 0.0;
        let (pred, rank) = self.model_step(it.radius, violated);
        it.outer += 1;
        let Some(pred) = pred else {
            it.radius *= 0.25;
            return Ok(());
        };
        let mut snorm = sqrt(norm_sq(&self.b.best[..self.pb.d.params.len()]));
        self.curved_step(rank, it.radius, violated);
        if !self.trial_point(&mut it.inner)? {
            it.failures += 1;
            it.radius = shrunk(it.radius, snorm);
            return Ok(());
        }
        it.failures = 0;
        if cons_on {
            let Some(s) = self.keep_valid(it, snorm)? else {
                return Ok(());
            };
            snorm = s;
        }
        let (ratio, snorm) = self.reduction_ratio(pred, rank, snorm, it)?;
        self.accept_or_shrink(ratio, snorm, it)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::regulate::{ConfigEntry, RegulateOptions, RegulateWorkspace, Vary};
    use crate::test_models::Toy2Dyn;
    use nalgebra::DVector;

    /// The configuration terms of the tests (two entries of φ_d, eq. 51).
    const CONFIG: [ConfigEntry; 2] = [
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

    /// vec(C_des) of the tests (a target away from every start below).
    const TARGET: [f64; 4] = [15.0, 0.3, 0.3, 0.2];

    /// φ_d0 (the model's initial guess) and φ_i0 = (w = 0, k_q = `kq`, σ = (0.3, −0.2))
    /// of the two-finger toy (k_q bounds [200, 400]).
    fn start(m: &Toy2Dyn, kq: [f64; 4]) -> (Vec<f64>, Vec<f64>) {
        let mut d0 = nalgebra::DVector::zeros(16);
        m.initial_phi_d(&mut d0);
        let pi0 = [0.0, 0.0].iter().chain(&kq).chain(&[0.3, -0.2]);
        (d0.as_slice().to_vec(), pi0.copied().collect())
    }

    /// Runs `f` on an engine of a workspace regulating k_q and σ of `m` towards
    /// [`TARGET`] with [`CONFIG`], its start (k_q = `kq`) evaluated.
    fn with_engine<R>(
        m: &Toy2Dyn,
        kq: [f64; 4],
        opts: &RegulateOptions,
        f: impl FnOnce(&mut Engine<'_, Toy2Dyn>, &mut Progress) -> R,
    ) -> R {
        let (d0, pi0) = start(m, kq);
        let mut ws = RegulateWorkspace::new(m, Vary::Both, 2, opts).unwrap();
        ws.data.set(m, &d0, &pi0, &TARGET, &CONFIG).unwrap();
        let RegulateWorkspace {
            data,
            states,
            buf,
            eval,
            ..
        } = &mut ws;
        let mut eng = Engine::new(m, &*data, eval, states, buf);
        let mut it = Progress {
            radius: opts.initial_radius,
            outer: 0,
            failures: 0,
            inner: 0,
        };
        assert!(eng.start(&Chart::NONE, &d0, &pi0, &mut it.inner).unwrap());
        f(&mut eng, &mut it)
    }

    /// The residual r re-solved at φ_i = that of `st` with φ_i\[k\] moved by `delta`.
    fn r_at(
        pb: &mut Problem<'_, Toy2Dyn>,
        st: &State<Toy2Dyn>,
        k: usize,
        delta: f64,
    ) -> DVector<f64> {
        let (n_res, np) = (pb.d.n_res(), pb.d.params.len());
        let mut pi = st.point.phi_i.clone();
        pi[k] += delta;
        let mut out = State::<Toy2Dyn>::empty(pb.m, n_res, 0, np);
        let p = Point::new(st.point.chart, st.point.phi_d.clone(), pi);
        assert!(pb.evaluate(p, &mut 0, true, &mut out).unwrap());
        DVector::from_vec(out.r)
    }

    /// The outer loop's Jacobian (scaled, weighted, with the configuration term) against
    /// central / one-sided differences of re-solved residuals, in every metric (the
    /// SPD ones through the Fréchet derivative of the matrix logarithm).
    #[test]
    fn jacobian_matches_resolved_finite_differences() {
        let m = Toy2Dyn::default();
        for metric in crate::regulate::Metric::ALL {
            let mut opts = RegulateOptions::default();
            opts.inner.tolerance = 1e-13;
            opts.metric = metric;
            // Interior point, then a point with k_q[0] on its upper bound and k_q[1] on its
            // lower one (one-sided stencils).
            for kq in [[300.0, 250.0, 350.0, 320.0], [400.0, 200.0, 350.0, 320.0]] {
                with_engine(&m, kq, &opts, |eng, _| {
                    let (st, pb) = (&eng.states[eng.cur], &mut eng.pb);
                    let (d, n_res) = (pb.d, pb.d.n_res());
                    let r0 = DVector::from_column_slice(&st.r);
                    for (col, &pk) in d.params.iter().enumerate() {
                        let (sc, p) = (d.scale[col], st.point.phi_i[pk]);
                        let dl = 1e-4 * sc;
                        let fd = if p + dl > d.hi[col] {
                            (&r0 * 3.0 - r_at(pb, st, pk, -dl) * 4.0 + r_at(pb, st, pk, -2.0 * dl))
                                / (2.0 * dl)
                        } else if p - dl < d.lo[col] {
                            (&r0 * -3.0 + r_at(pb, st, pk, dl) * 4.0 - r_at(pb, st, pk, 2.0 * dl))
                                / (2.0 * dl)
                        } else {
                            (r_at(pb, st, pk, dl) - r_at(pb, st, pk, -dl)) / (2.0 * dl)
                        } * sc;
                        let an =
                            DVector::from_column_slice(&eng.b.jac[col * n_res..(col + 1) * n_res]);
                        let err = (&an - &fd).norm();
                        assert!(
                            err <= 1e-6 * fd.norm() + 1e-12,
                            "{metric:?}, φ_i[{pk}] at {kq:?}: {an} vs {fd} ({err})"
                        );
                    }
                });
            }
        }
    }

    /// The predicted second-order term ½ r''[s, s] (no re-solve: the equilibrium curve
    /// to second order through the tangent) against the second difference of residuals
    /// re-solved at φ_i moved by ±δ s, in every metric. Both are central second
    /// differences (steps ≈ 1e-3 in scaled parameters), whose truncation is O(step²)
    /// ≈ 1e-6 relative; the inner loop's 1e-13 tolerance costs ≈ 1e-13/step² = 1e-7 of
    /// the re-solved one, absolute: 1e-5 relative and 1e-6 absolute leave both ten times.
    #[test]
    fn curvature_matches_resolved_second_differences() {
        let m = Toy2Dyn::default();
        for metric in crate::regulate::Metric::ALL {
            let mut opts = RegulateOptions::default();
            opts.inner.tolerance = 1e-13;
            opts.metric = metric;
            with_engine(&m, [300.0, 250.0, 350.0, 320.0], &opts, |eng, _| {
                let (st, pb) = (&eng.states[eng.cur], &mut eng.pb);
                let (d, n_res) = (pb.d, pb.d.n_res());
                let s = [0.05, -0.03, 0.02, 0.04, 0.1, -0.08];
                assert_eq!(s.len(), d.params.len());
                let (mut rp, mut rm) = (Vec::new(), Vec::new());
                let mut out = vec![0.0; n_res];
                assert!(step_curvature(pb, st, &s, (&mut rp, &mut rm), &mut out));
                // re-solved residuals along the step
                let delta = 1e-2;
                let r_at = |pb: &mut Problem<'_, Toy2Dyn>, t: f64| {
                    let mut pi = st.point.phi_i.clone();
                    for (k, &pk) in d.params.iter().enumerate() {
                        pi[pk] += t * d.scale[k] * s[k];
                    }
                    let mut o = State::<Toy2Dyn>::empty(pb.m, n_res, 0, d.params.len());
                    let p = Point::new(st.point.chart, st.point.phi_d.clone(), pi);
                    assert!(pb.evaluate(p, &mut 0, true, &mut o).unwrap());
                    DVector::from_vec(o.r)
                };
                let r0 = DVector::from_column_slice(&st.r);
                let fd = (r_at(pb, delta) - &r0 * 2.0 + r_at(pb, -delta)) * (0.5 / (delta * delta));
                let an = DVector::from_vec(out);
                let err = (&an - &fd).norm();
                assert!(
                    fd.norm() > 1e-3,
                    "{metric:?}: no curvature to compare ({fd})"
                );
                assert!(
                    err <= 1e-5 * fd.norm() + 1e-6,
                    "{metric:?}: {an} vs {fd} ({err})"
                );
            });
        }
    }

    /// The radius rule: a poor ratio shrinks to a quarter of the shorter of step and
    /// radius, a good one doubles it only for a step in the LM band [0.9, 1] × radius
    /// (capped at 1e6), anything between keeps it.
    #[test]
    fn next_radius_by_hand() {
        assert_eq!(next_radius(1.0, 0.1, 0.5), 0.125);
        assert_eq!(next_radius(1.0, -3.0, 2.0), 0.25);
        assert_eq!(next_radius(1.0, 0.9, 0.95), 2.0);
        assert_eq!(next_radius(1.0, 0.9, 0.5), 1.0);
        assert_eq!(next_radius(1.0, 0.5, 1.0), 1.0);
        assert_eq!(next_radius(8e5, 0.9, 8e5), 1e6);
        assert_eq!(shrunk(0.2, 1.0), 0.05);
    }

    /// The stationarity step: g = Jᵀ r, the parameters held are exactly those on a bound
    /// whose gradient points outward (none at an interior start), and the measure is
    /// max |g_k| / (max(‖J_k‖, 1) ‖r‖) over the others (no contact constraints here).
    #[test]
    fn stationarity_holds_outward_bounds_only() {
        let m = Toy2Dyn::default();
        let opts = RegulateOptions::default();
        for kq in [[300.0, 250.0, 350.0, 320.0], [400.0, 200.0, 350.0, 320.0]] {
            with_engine(&m, kq, &opts, |eng, _| {
                let cos_max = eng.stationarity();
                let (st, b, d) = (&eng.states[eng.cur], &*eng.b, eng.pb.d);
                let n_res = d.n_res();
                let rnorm = DVector::from_column_slice(&st.r).norm();
                let mut want = 0.0_f64;
                for (k, &pk) in d.params.iter().enumerate() {
                    let jk = &b.jac[k * n_res..(k + 1) * n_res];
                    let g: f64 = jk.iter().zip(&st.r).map(|(j, r)| j * r).sum();
                    assert!((g - b.g[k]).abs() <= 1e-12 * g.abs().max(1e-300));
                    let p = st.point.phi_i[pk];
                    let out = (p <= d.lo[k] && g > 0.0) || (p >= d.hi[k] && g < 0.0);
                    assert_eq!(b.fixed[k], out, "{kq:?}, parameter {k}");
                    if !out {
                        let jn = DVector::from_column_slice(jk).norm().max(1.0);
                        want = want.max(g.abs() / (jn * rnorm));
                    }
                }
                assert!(b.act.is_empty());
                assert!(
                    (cos_max - want).abs() <= 1e-12 * want,
                    "{cos_max} vs {want}"
                );
                assert!(cos_max > opts.gradient_tol, "the start is not stationary");
            });
        }
    }

    /// The model step: a predicted decrease, by a step within the radius that keeps the
    /// box and moves no held parameter, whose prediction is the Gauss-Newton model's.
    #[test]
    fn model_step_keeps_the_box_and_the_radius() {
        let m = Toy2Dyn::default();
        let opts = RegulateOptions::default();
        for (kq, radius) in [
            ([300.0, 250.0, 350.0, 320.0], 0.05),
            ([400.0, 200.0, 350.0, 320.0], 2.0),
        ] {
            with_engine(&m, kq, &opts, |eng, _| {
                eng.stationarity();
                let (pred, rank) = eng.model_step(radius, false);
                let pred = pred.expect("a descent step");
                let (st, b, d) = (&eng.states[eng.cur], &mut *eng.b, eng.pb.d);
                let np = d.params.len();
                assert!(pred > 0.0 && rank >= 1 && rank <= b.free.len());
                let s = &b.best[..np];
                assert!(sqrt(norm_sq(s)) <= radius * (1.0 + 1e-12), "{s:?}");
                for k in 0..np {
                    let p = st.point.phi_i[d.params[k]] + d.scale[k] * s[k];
                    assert!(p >= d.lo[k] && p <= d.hi[k], "parameter {k}: {p}");
                    assert!(!b.fixed[k] || s[k] == 0.0, "held parameter {k} moved");
                }
                let again = predicted(&b.jac[..d.n_res() * np], &st.r, s, &mut b.lin);
                assert_eq!(again, pred);
            });
        }
    }

    /// The trial point is the equilibrium at the stepped parameters, and a short step
    /// is predicted well (ratio near 1); accepting it moves the current slot there with
    /// its Jacobian, rejecting it keeps the state and shrinks the radius.
    #[test]
    fn trial_point_then_accept_or_shrink() {
        let m = Toy2Dyn::default();
        let opts = RegulateOptions::default();
        with_engine(&m, [300.0, 250.0, 350.0, 320.0], &opts, |eng, it| {
            eng.stationarity();
            let pred = eng.model_step(1e-3, false).0.unwrap();
            assert!(eng.trial_point(&mut it.inner).unwrap());
            let (cur, tri, d) = (&eng.states[eng.cur], &eng.states[eng.tri], eng.pb.d);
            for (k, &pk) in d.params.iter().enumerate() {
                assert_eq!(
                    tri.point.phi_i[pk],
                    cur.point.phi_i[pk] + d.scale[k] * eng.b.best[k]
                );
            }
            let check = crate::equilibrium_check(&m, &tri.point, &opts.inner);
            assert!(check.unwrap().accepted);
            let ratio = (cur.obj - tri.obj) / pred;
            assert!((ratio - 1.0).abs() < 0.05, "ratio {ratio}");
            // rejected: same slots, radius a quarter of the step
            let (c0, snorm) = (eng.cur, sqrt(norm_sq(&eng.b.best[..d.params.len()])));
            eng.accept_or_shrink(1e-5, snorm, it).unwrap();
            assert_eq!(
                (eng.cur, it.radius),
                (c0, 0.25 * snorm.min(opts.initial_radius))
            );
            // accepted: the trial is current, with its own Jacobian
            let t0 = eng.tri;
            eng.accept_or_shrink(ratio, snorm, it).unwrap();
            assert_eq!(eng.cur, t0);
            let n = d.n_res() * d.params.len();
            let mut jac = alloc::vec![0.0; n];
            eng.pb.jacobian(&eng.states[eng.cur], &mut jac).unwrap();
            assert_eq!(&eng.b.jac[..n], &jac[..]);
        });
    }

    /// Engine steps never increase the objective (a trial is accepted only for a
    /// positive ratio of a positive prediction) and, from a start away from the target,
    /// decrease it.
    #[test]
    fn steps_decrease_the_objective() {
        let m = Toy2Dyn::default();
        let opts = RegulateOptions::default();
        with_engine(&m, [300.0, 250.0, 350.0, 320.0], &opts, |eng, it| {
            let first = eng.current().obj;
            for _ in 0..8 {
                eng.stationarity();
                let before = eng.current().obj;
                eng.step(it).unwrap();
                assert!(eng.current().obj <= before);
            }
            assert!(
                eng.current().obj < 0.5 * first,
                "{} vs {first}",
                eng.current().obj
            );
            assert!(it.outer >= 8 && it.failures == 0);
        });
    }
}
