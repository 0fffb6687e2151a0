//! The `preload` command: the synergy references (and joint stiffness) inside their
//! bounds that hold the object best (docs/design.md, "Preload").
//!
//! The problem, in epigraph form: maximise t over the scaled parameters p (σ per rad,
//! k_q over its range, as the regulation scales them) subject to, at the equilibrium of
//! every wrench w_j of the set and at the unloaded one (w = 0, the squeeze before the
//! load arrives):
//!
//! - 1 − usage_i ≥ t for every closed frictional contact (usage = |f_t|/(μ f_n), soft
//!   contacts also |m_n|/(μ_t f_n));
//! - f_n,i ≥ `min_normal_force` for every closed contact;
//! - |τ_k| ≤ the URDF's effort limit, q0_k + q_k inside the URDF's joint limits;
//! - stability (a trial point whose equilibrium is not stable is rejected);
//! - the box of p;
//!
//! and one equality, the grip: the sum of the normal forces at the unloaded equilibrium
//! equals G (`--grip`; without it 2 max_j |F_j| / μ_min, twice the total normal force
//! whose friction could just carry the largest load's force).
//!
//! The method follows Algorithm 1's use of the equilibrium manifold: every trial point is
//! re-equilibrated from the tangent predictor δφ_d = −Φ_i δφ_i (eq. 34), the derivatives
//! of the contact forces (and τ, q) are the exact tangent's, the step is the regulation's
//! inequality-constrained trust-region step ([`graspc_runtime::regulate::inequality_step`])
//! on (δp, δt), with the grip's linearised equality eliminated (a least-norm Newton part
//! along its gradient, the rest in its null space). Usage and f_n are closed-form
//! functions of the force f; their derivatives along δf are central differences of that
//! closed form (no re-solve; f_n is linear, so exact; usage to O(h²) ≈ 1e-12 relative).
//! A trial is accepted by the merit M = t − ρ (|grip − G|/G + Σ violations), ρ = 10.

use graspc_runtime::regulate::{InequalityScratch, Vary, inequality_step};
use graspc_runtime::{
    Chart, GraspModel, InnerOptions, ModelAllocator, ModelPoint, Part, Point, UnilateralState,
    contact_force,
};
use nalgebra::{DefaultAllocator, OVector, U1};
use serde::Serialize;

use crate::api::{self, Evaluation, Inputs, Physics, State};
use crate::errors::Error;

/// Weight of the grip error and of the constraint violations in the merit.
const MERIT_PENALTY: f64 = 10.0;
/// The grip holds when |grip − G| ≤ this × G.
pub const GRIP_TOLERANCE: f64 = 1e-6;
/// The optimiser stops (converged) when the step's predicted gain in the merit is below
/// this (margin units: a millionth of the whole cone).
pub const GAIN_TOLERANCE: f64 = 1e-7;
/// Smallest trust radius (scaled parameters) before the optimiser stops.
const MIN_RADIUS: f64 = 1e-10;
/// Relative step of the central differences of the closed-form usage along δf.
const USAGE_STEP: f64 = 1e-6;
/// Most wrenches of a set: each is an equilibrium solved at every trial point (1000
/// orientations of a weight is a dense sphere of them; more is a mistake, not a study).
pub const MAX_WRENCHES: usize = 1000;
/// Largest load factor searched along a wrench before the first slip.
const MAX_LOAD_FACTOR: f64 = 1e3;

/// The actuator and joint limits the URDF declares, per joint of the model (`None`
/// where it declares none).
#[derive(Debug, Clone, Default)]
pub struct JointLimits {
    /// Absolute joint angles (q0 + q), in the model's units.
    pub position: Vec<Option<(f64, f64)>>,
    /// |τ| bound, in the model's torque unit.
    pub effort: Vec<Option<f64>>,
    /// q0 (the absolute start angles).
    pub q0: Vec<f64>,
}

/// One external wrench of the set.
#[derive(Debug, Clone, Serialize)]
pub struct Wrench {
    /// Its name (`w`, or `wrench_K`, or the file's `name`).
    pub name: String,
    /// n_u values in {A}: forces (N), moments (N·mm).
    pub w: Vec<f64>,
}

/// Options of [`preload`].
#[derive(Debug, Clone)]
pub struct PreloadOptions {
    /// `sigma` or `kq,sigma` (k_q alone does not squeeze).
    pub vary: Vary,
    /// The total grip force G, N (`None`: the default of the module docs).
    pub grip: Option<f64>,
    /// The wrenches held (at least one; the zero wrench when none is given).
    pub wrenches: Vec<Wrench>,
    /// The start's k_q and σ (w is ignored: the wrenches are the loads).
    pub start: Inputs,
    /// Most outer iterations (trial points).
    pub max_iter: usize,
    /// The limits to respect.
    pub limits: JointLimits,
}

/// One contact's margins at one wrench.
#[derive(Debug, Clone, Serialize)]
pub struct ContactMargin {
    /// The contact's name.
    pub name: String,
    /// Closed (or bilateral): it carries force.
    pub closed: bool,
    /// 1 − friction usage; null for a frictionless, bonded or open contact.
    pub friction_margin: Option<f64>,
    /// f_n − min_normal_force, N; null when open.
    pub normal_force_margin: Option<f64>,
}

/// The margins at one wrench.
#[derive(Debug, Clone, Serialize)]
pub struct WrenchMargins {
    /// The wrench's name (`unloaded` for w = 0 when it is not in the set).
    pub name: String,
    /// The wrench.
    pub w: Vec<f64>,
    /// A valid grasp (equilibrium, stable, every contact holding).
    pub valid: bool,
    /// The smallest friction margin over its closed frictional contacts.
    pub min_friction_margin: Option<f64>,
    /// Per contact, model order.
    pub contacts: Vec<ContactMargin>,
    /// The largest multiple of this wrench held before the first slip or loss of a
    /// valid grasp, as the force's magnitude in N (the multiple itself when the wrench
    /// has no force part); null for the zero wrench. Searched up to 1000 × the wrench.
    pub max_load: Option<f64>,
}

/// One iteration of the history.
#[derive(Debug, Clone, Serialize)]
pub struct PreloadIteration {
    /// 1-based.
    pub iteration: usize,
    /// The smallest friction margin at the trial point (null when it failed).
    pub min_friction_margin: Option<f64>,
    /// Its grip, N.
    pub grip: Option<f64>,
    /// The merit's predicted gain.
    pub predicted_gain: f64,
    /// Actual / predicted gain (null when the trial failed).
    pub ratio: Option<f64>,
    /// Trust radius the step was taken in.
    pub radius: f64,
    /// Whether the trial was accepted.
    pub accepted: bool,
    /// Why a trial was rejected, when it failed outright.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub failure: Option<String>,
    /// σ after the iteration.
    pub sigma: Vec<f64>,
}

/// Result of `preload`: the keys of `compliance --json` at the answer (at the first
/// wrench of the set; the unloaded state when none loads), with the optimiser's stop.
#[derive(Debug, Clone, Serialize)]
pub struct PreloadOutput {
    /// Model name.
    pub model: String,
    /// Which implementation ran.
    pub evaluation: Evaluation,
    /// The state at the answer.
    pub state: State,
    /// C_g there (eq. 36), nested rows.
    #[serde(serialize_with = "crate::schema::rows")]
    pub compliance: nalgebra::DMatrix<f64>,
    /// ‖E‖_∞ at the state, in the rows' own units.
    pub equilibrium_residual: f64,
    /// ‖W_e^{1/2} E‖_∞.
    pub scaled_residual: f64,
    /// Estimated reciprocal condition number of the scaled Φ_d*.
    pub rcond: f64,
    /// max |C − Cᵀ| / max |C|.
    pub asymmetry: f64,
    /// Whether the state is a physical grasp.
    #[serde(flatten)]
    pub physics: Physics,
    /// Whether the optimiser converged (`stop_reason` = `converged`).
    pub converged: bool,
    /// `converged`, `small_radius`, `iteration_limit` or `no_valid_grasp` (the best
    /// state holds not every wrench of the set, or misses the grip or a limit: a local
    /// method's verdict, not a proof that no grasp exists).
    pub stop_reason: String,
    /// What the stop means.
    pub stop_detail: String,
    /// The smallest 1 − friction usage over the closed, loaded frictional contacts, over
    /// every wrench and the unloaded state; null (with `margin_note`) when there are none.
    pub min_friction_margin: Option<f64>,
    /// Why `min_friction_margin` is null.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub margin_note: Option<String>,
    /// The wrench whose margin binds (the smallest), by name.
    pub binding_wrench: Option<String>,
    /// The grip at the answer: Σ f_n at the unloaded equilibrium, N.
    pub grip: f64,
    /// The grip asked, N.
    pub grip_target: f64,
    /// How the grip asked was chosen.
    pub grip_source: String,
    /// The inputs varied.
    pub varied: String,
    /// Per wrench (the unloaded state first), the margins at the answer.
    pub margins: Vec<WrenchMargins>,
    /// Iterations.
    pub history: Vec<PreloadIteration>,
    /// The synergies' names (the plot's legend; not serialized).
    #[serde(skip)]
    pub sigma_names: Vec<String>,
}

/// An equilibrium of the problem: its state, tangent and the row values.
struct Equilibrium<M: GraspModel>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    point: ModelPoint<M>,
    /// −Φ_i restricted to the parameters (n_d × np, column-major): dφ_d/dp (scaled).
    dphi: Vec<f64>,
    physics: Physics,
}

/// A point of the outer iteration: p, its equilibria (unloaded first), the rows.
struct Eval<M: GraspModel>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    p: Vec<f64>,
    eqs: Vec<Equilibrium<M>>,
    /// Margin rows: value and gradient (np).
    margins: Vec<(f64, Vec<f64>)>,
    /// Constraint rows c ≥ 0 (normalised): value and gradient.
    cons: Vec<(f64, Vec<f64>)>,
    /// What each constraint row bounds (`f_n of CONTACT at WRENCH`, …).
    labels: Vec<String>,
    grip: f64,
    grip_grad: Vec<f64>,
    /// Whether every equilibrium is stable.
    stable: bool,
}

impl<M: GraspModel> Eval<M>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    fn t(&self) -> Option<f64> {
        self.margins.iter().map(|m| m.0).reduce(f64::min)
    }

    fn violation(&self) -> f64 {
        self.cons.iter().map(|c| (-c.0).max(0.0)).sum()
    }

    fn merit(&self, g: f64) -> f64 {
        self.t().unwrap_or(0.0) - MERIT_PENALTY * ((self.grip - g).abs() / g + self.violation())
    }

    fn feasible(&self, g: f64) -> bool {
        self.stable
            && (self.grip - g).abs() <= GRIP_TOLERANCE * g
            && self.violation() <= 1e-9
            && self.t().is_some_and(|t| t > 0.0)
            && self.eqs.iter().all(|e| e.physics.valid)
    }
}

/// The problem's fixed data.
struct Problem<'a, M: GraspModel> {
    m: &'a M,
    /// φ_i indices of the parameters and their scales (physical = scale × scaled).
    index: Vec<usize>,
    scale: Vec<f64>,
    lo: Vec<f64>,
    hi: Vec<f64>,
    /// φ_i at the start (k_q, σ, w = 0).
    base: Vec<f64>,
    /// The wrenches, the unloaded one first.
    loads: Vec<Wrench>,
    limits: &'a JointLimits,
    /// Normal-force scale of the f_n rows, N.
    force_scale: f64,
}

impl<M: GraspModel> Problem<'_, M>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    fn np(&self) -> usize {
        self.index.len()
    }

    fn phi_i(&self, p: &[f64], w: &[f64]) -> Vec<f64> {
        let d = self.m.dims();
        let mut v = self.base.clone();
        for (k, &i) in self.index.iter().enumerate() {
            v[i] = p[k] * self.scale[k];
        }
        v[Part::W.range(&d)].copy_from_slice(w);
        v
    }

    /// Solve the equilibria at p, from `prev` (tangent predictor) or the model's start.
    fn evaluate(&self, p: &[f64], prev: Option<&Eval<M>>) -> Result<Eval<M>, String> {
        let m = self.m;
        let d = m.dims();
        let nd = d.n_d();
        let np = self.np();
        let mut eqs = Vec::with_capacity(self.loads.len());
        for (j, load) in self.loads.iter().enumerate() {
            let phi_i_v = self.phi_i(p, &load.w);
            let phi_i = OVector::<f64, M::I>::from_column_slice_generic(m.dim_i(), U1, &phi_i_v);
            let mut starts: Vec<(Vec<f64>, Chart)> = Vec::new();
            if let Some(e) = prev.and_then(|e| e.eqs.get(j).map(|q| (e, q))) {
                let (ev, q) = e;
                let mut guess = q.point.phi_d.as_slice().to_vec();
                for (k, (pk, ek)) in p.iter().zip(&ev.p).enumerate() {
                    let dp = pk - ek;
                    for (r, g) in guess.iter_mut().enumerate() {
                        *g += q.dphi[r + k * nd] * dp;
                    }
                }
                starts.push((guess, q.point.chart));
                starts.push((q.point.phi_d.as_slice().to_vec(), q.point.chart));
            }
            let mut init = OVector::<f64, M::D>::zeros_generic(m.dim_d(), U1);
            m.initial_phi_d(&mut init);
            starts.push((init.as_slice().to_vec(), Chart::initial(m)));
            let mut solved = None;
            for (s, chart) in starts {
                let phi_d = OVector::<f64, M::D>::from_column_slice_generic(m.dim_d(), U1, &s);
                let mut point = Point::new(chart, phi_d, phi_i.clone());
                match graspc_runtime::solve_equilibrium(m, &mut point, &InnerOptions::default()) {
                    Ok(rep) if rep.converged() => {
                        solved = Some(point);
                        break;
                    }
                    _ => continue,
                }
            }
            let Some(point) = solved else {
                return Err(format!("no equilibrium at wrench `{}`", load.name));
            };
            let t = graspc_runtime::tangent(m, &point)
                .map_err(|e| format!("the tangent at wrench `{}`: {e}", load.name))?;
            let mut dphi = vec![0.0; nd * np];
            for (k, (&i, &sc)) in self.index.iter().zip(&self.scale).enumerate() {
                for r in 0..nd {
                    dphi[r + k * nd] = -t.phi_i[(r, i)] * sc;
                }
            }
            let physics = api::physics(m, &point).map_err(|e| e.to_string())?;
            eqs.push(Equilibrium {
                point,
                dphi,
                physics,
            });
        }
        Ok(self.rows(p.to_vec(), eqs))
    }

    /// The margin and constraint rows of the equilibria.
    fn rows(&self, p: Vec<f64>, eqs: Vec<Equilibrium<M>>) -> Eval<M> {
        let m = self.m;
        let d = m.dims();
        let nd = d.n_d();
        let np = self.np();
        let fr = Part::F.range(&d);
        let (qr, tr) = (Part::Q.range(&d), Part::Tau.range(&d));
        let mut margins = Vec::new();
        let mut cons = Vec::new();
        let mut labels = Vec::new();
        let mut grip = 0.0;
        let mut grip_grad = vec![0.0; np];
        let mut stable = true;
        for (j, e) in eqs.iter().enumerate() {
            stable &= e.physics.stable;
            let phi = e.point.phi_d.as_slice();
            let f = &phi[fr.clone()];
            let mut uni = vec![UnilateralState::default(); m.n_unilateral()];
            if graspc_runtime::unilateral_states(m, &e.point, &mut uni).is_err() {
                stable = false;
            }
            let df = |k: usize| -> Vec<f64> { fr.clone().map(|r| e.dphi[r + k * nd]).collect() };
            for ci in 0..m.n_contacts() {
                let Some(spec) = m.contact(ci) else {
                    continue;
                };
                let open = m
                    .unilateral(ci)
                    .and_then(|u| uni.get(u.index))
                    .is_some_and(|u| !u.closed);
                if open || spec.kind == graspc_runtime::ContactKind::Complete {
                    continue;
                }
                let at = contact_force(&spec, f);
                let fscale = at.normal_force.abs().max(self.force_scale);
                let h = USAGE_STEP * fscale;
                let mut g_fn = vec![0.0; np];
                let mut g_u = vec![0.0; np];
                for (k, (gf, gu)) in g_fn.iter_mut().zip(g_u.iter_mut()).enumerate() {
                    let dfk = df(k);
                    let norm = dfk.iter().map(|x| x * x).sum::<f64>().sqrt();
                    if norm == 0.0 {
                        continue;
                    }
                    let eps = h / norm;
                    let shifted = |sgn: f64| {
                        let v: Vec<f64> =
                            f.iter().zip(&dfk).map(|(a, b)| a + sgn * eps * b).collect();
                        contact_force(&spec, &v)
                    };
                    let (a, b) = (shifted(1.0), shifted(-1.0));
                    *gf = (a.normal_force - b.normal_force) / (2.0 * eps);
                    if let (Some(ua), Some(ub)) = (a.friction_usage, b.friction_usage) {
                        *gu = (ua - ub) / (2.0 * eps);
                    }
                }
                if j == 0 {
                    grip += at.normal_force;
                    for (g, x) in grip_grad.iter_mut().zip(&g_fn) {
                        *g += x;
                    }
                }
                labels.push(format!(
                    "f_n of `{}` ≥ {} N under `{}`",
                    spec.name, spec.min_normal_force, self.loads[j].name
                ));
                cons.push((
                    (at.normal_force - spec.min_normal_force) / self.force_scale,
                    g_fn.iter().map(|x| x / self.force_scale).collect(),
                ));
                if spec.friction.is_some() {
                    match at.friction_usage {
                        Some(u) => margins.push((1.0 - u, g_u.iter().map(|x| -x).collect())),
                        // a frictional contact that does not push: the f_n row holds it
                        None => margins.push((0.0, vec![0.0; np])),
                    }
                }
            }
            for k in 0..d.n_q {
                let (q, tau) = (phi[qr.start + k], phi[tr.start + k]);
                let dq: Vec<f64> = (0..np).map(|c| e.dphi[qr.start + k + c * nd]).collect();
                let dt: Vec<f64> = (0..np).map(|c| e.dphi[tr.start + k + c * nd]).collect();
                if let Some(Some((lo, hi))) = self.limits.position.get(k) {
                    let range = (hi - lo).max(1e-12);
                    let a = self.limits.q0.get(k).copied().unwrap_or(0.0) + q;
                    let name = api::input_name(m, Part::Q, k);
                    labels.push(format!(
                        "joint `{name}` ≥ its lower limit {lo} under `{}`",
                        self.loads[j].name
                    ));
                    labels.push(format!(
                        "joint `{name}` ≤ its upper limit {hi} under `{}`",
                        self.loads[j].name
                    ));
                    cons.push(((a - lo) / range, dq.iter().map(|x| x / range).collect()));
                    cons.push(((hi - a) / range, dq.iter().map(|x| -x / range).collect()));
                }
                if let Some(Some(eff)) = self.limits.effort.get(k) {
                    let name = api::input_name(m, Part::Tau, k);
                    labels.push(format!(
                        "|τ| of `{name}` ≤ its effort limit {eff} under `{}`",
                        self.loads[j].name
                    ));
                    labels.push(format!(
                        "|τ| of `{name}` ≤ its effort limit {eff} under `{}`",
                        self.loads[j].name
                    ));
                    cons.push(((eff - tau) / eff, dt.iter().map(|x| -x / eff).collect()));
                    cons.push(((eff + tau) / eff, dt.iter().map(|x| x / eff).collect()));
                }
            }
        }
        Eval {
            p,
            eqs,
            margins,
            cons,
            labels,
            grip,
            grip_grad,
            stable,
        }
    }

    /// One step from `e`: (s, predicted merit gain, whether the radius limited it).
    fn step(
        &self,
        e: &Eval<M>,
        g: f64,
        radius: f64,
        qp: &mut InequalityScratch,
    ) -> (Vec<f64>, f64, bool) {
        let np = self.np();
        let t0 = e.t().unwrap_or(0.0);
        // the grip equality: a least-norm Newton part and the null space of its gradient
        let b: Vec<f64> = e.grip_grad.iter().map(|x| x / g).collect();
        let err = (e.grip - g) / g;
        let bn = b.iter().map(|x| x * x).sum::<f64>();
        let mut s_n = vec![0.0; np];
        let z = if bn > 1e-24 {
            for (s, bb) in s_n.iter_mut().zip(&b) {
                *s = -err * bb / bn;
            }
            let len = s_n.iter().map(|x| x * x).sum::<f64>().sqrt();
            if len > radius {
                for s in &mut s_n {
                    *s *= radius / len;
                }
            }
            null_basis(&b)
        } else {
            (0..np)
                .map(|k| (0..np).map(|c| if c == k { 1.0 } else { 0.0 }).collect())
                .collect()
        };
        let nz = z.len();
        let n = nz + 1;
        // rows: margins (m − t0) + a·s − δt ≥ 0, constraints c + a·s ≥ 0, the box
        let mut g_rows = Vec::new();
        let mut a_rows: Vec<Vec<f64>> = Vec::new();
        let mut push = |val: f64, grad: &[f64], dt: f64| {
            let base = val + dot(grad, &s_n);
            let mut row: Vec<f64> = z.iter().map(|zc| dot(grad, zc)).collect();
            row.push(dt);
            g_rows.push(base);
            a_rows.push(row);
        };
        for (v, a) in &e.margins {
            push(v - t0, a, -1.0);
        }
        for (v, a) in &e.cons {
            push(*v, a, 0.0);
        }
        for k in 0..np {
            let mut unit = vec![0.0; np];
            unit[k] = 1.0;
            push(e.p[k] - self.lo[k], &unit, 0.0);
            unit[k] = -1.0;
            push(self.hi[k] - e.p[k], &unit, 0.0);
        }
        let nc = g_rows.len();
        let mut gm = vec![0.0; nc * n];
        for (r, row) in a_rows.iter().enumerate() {
            for (c, v) in row.iter().enumerate() {
                gm[r + c * nc] = *v;
            }
        }
        // objective ½ (t0 + δt − 1)²: t ≤ 1 always, so this maximises t
        let mut j = vec![0.0; n];
        j[nz] = 1.0;
        let r = [t0 - 1.0];
        let mut x = vec![0.0; n];
        if !inequality_step(&j, n, &r, &g_rows, &gm, radius, qp, &mut x) {
            return (vec![0.0; np], 0.0, false);
        }
        let mut s = s_n.clone();
        for (c, zc) in z.iter().enumerate() {
            for (sk, zk) in s.iter_mut().zip(zc) {
                *sk += x[c] * zk;
            }
        }
        // the merit's model at s
        let lin_t = e
            .margins
            .iter()
            .map(|(v, a)| v + dot(a, &s))
            .reduce(f64::min)
            .unwrap_or(0.0);
        let lin_grip = (err + dot(&b, &s)).abs();
        let lin_viol: f64 = e
            .cons
            .iter()
            .map(|(v, a)| (-(v + dot(a, &s))).max(0.0))
            .sum();
        let pred =
            (lin_t - t0) - MERIT_PENALTY * ((lin_grip - err.abs()) + (lin_viol - e.violation()));
        let xn = dot(&x, &x).sqrt();
        (s, pred, xn >= 0.8 * radius)
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// An orthonormal basis of the complement of the non-zero vector `b` (Gram–Schmidt of
/// the unit vectors against b, dropping the most parallel one).
fn null_basis(b: &[f64]) -> Vec<Vec<f64>> {
    let n = b.len();
    let bn = dot(b, b).sqrt();
    let u: Vec<f64> = b.iter().map(|x| x / bn).collect();
    let drop = (0..n)
        .max_by(|&i, &k| u[i].abs().total_cmp(&u[k].abs()))
        .unwrap_or(0);
    let mut basis: Vec<Vec<f64>> = Vec::new();
    for k in (0..n).filter(|&k| k != drop) {
        let mut v: Vec<f64> = (0..n).map(|c| if c == k { 1.0 } else { 0.0 }).collect();
        for q in std::iter::once(&u).chain(basis.iter()) {
            let c = dot(&v, q);
            for (vi, qi) in v.iter_mut().zip(q) {
                *vi -= c * qi;
            }
        }
        let l = dot(&v, &v).sqrt();
        if l > 1e-8 {
            basis.push(v.iter().map(|x| x / l).collect());
        }
    }
    basis
}

/// μ_min over the frictional contacts, when any.
fn min_friction<M: GraspModel>(m: &M) -> Option<f64> {
    (0..m.n_contacts())
        .filter_map(|i| m.contact(i).and_then(|c| c.friction))
        .reduce(f64::min)
}

/// The force part's magnitude of a wrench (its first 2 entries planar, 3 spatial).
fn force_norm(n_u: usize, w: &[f64]) -> f64 {
    let nf = if n_u == 3 { 2 } else { 3 };
    w[..nf].iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// Run the preload optimisation.
pub fn preload<M: GraspModel>(
    m: &M,
    evaluation: Evaluation,
    opts: &PreloadOptions,
) -> Result<PreloadOutput, Error>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let d = m.dims();
    let usage = |message: String| Error::Usage {
        option: "preload".into(),
        message,
    };
    if d.n_s == 0 {
        return Err(usage(format!(
            "model `{}` has no synergy: a preload moves the synergy references",
            m.name()
        )));
    }
    if opts.vary == Vary::Kq {
        return Err(Error::Usage {
            option: "vary".into(),
            message: "k_q alone does not squeeze: vary sigma or kq,sigma".into(),
        });
    }
    let Some(mu_min) = min_friction(m) else {
        return Err(usage(format!(
            "model `{}` declares no friction coefficient: there is no friction margin to maximise",
            m.name()
        )));
    };
    let mut start = opts.start.clone();
    start.w = None;
    let base = api::initial_phi_i(m, &start)?;
    let mut index = Vec::new();
    let (mut scale, mut lo, mut hi) = (Vec::new(), Vec::new(), Vec::new());
    if opts.vary == Vary::Both {
        for k in 0..d.n_q {
            let (a, b) = (m.kq_min()[k], m.kq_max()[k]);
            let sc = (b - a).max(f64::MIN_POSITIVE);
            index.push(Part::Kq.range(&d).start + k);
            scale.push(sc);
            lo.push(a / sc);
            hi.push(b / sc);
        }
    }
    let (slo, shi) = m.sigma_bounds().map_or_else(
        || (vec![-1.0; d.n_s], vec![1.0; d.n_s]),
        |(a, b)| (a.to_vec(), b.to_vec()),
    );
    for k in 0..d.n_s {
        index.push(Part::Sigma.range(&d).start + k);
        scale.push(1.0);
        lo.push(slo[k]);
        hi.push(shi[k]);
    }
    let zero = vec![0.0; d.n_u];
    let mut loads = vec![Wrench {
        name: "unloaded".into(),
        w: zero.clone(),
    }];
    if opts.wrenches.len() > MAX_WRENCHES {
        return Err(usage(format!(
            "{} wrenches, more than the {MAX_WRENCHES} accepted",
            opts.wrenches.len()
        )));
    }
    for w in &opts.wrenches {
        if w.w.len() != d.n_u {
            return Err(usage(format!(
                "wrench `{}` has {} values, the model's object has n_u = {}",
                w.name,
                w.w.len(),
                d.n_u
            )));
        }
        if let Some(x) = w.w.iter().find(|x| !x.is_finite()) {
            return Err(usage(format!("wrench `{}` has the value {x}", w.name)));
        }
        if w.w.iter().any(|&x| x != 0.0) {
            loads.push(w.clone());
        }
    }
    let largest = opts
        .wrenches
        .iter()
        .map(|w| force_norm(d.n_u, &w.w))
        .fold(0.0_f64, f64::max);
    let p0: Vec<f64> = index
        .iter()
        .zip(&scale)
        .map(|(&i, &sc)| base[i] / sc)
        .collect();
    let fmin = (0..m.n_contacts())
        .filter_map(|i| m.contact(i).map(|c| c.min_normal_force))
        .fold(0.0_f64, f64::max);
    let mut prob = Problem {
        m,
        index,
        scale,
        lo,
        hi,
        base,
        loads,
        limits: &opts.limits,
        force_scale: 1.0,
    };
    let first = prob
        .evaluate(&p0, None)
        .map_err(|e| usage(format!(
            "the start state cannot be solved: {e} (a start must hold every wrench: give one that squeezes with --sigma)"
        )))?;
    let (g, grip_source) = match opts.grip {
        Some(g) if g.is_finite() && g > 0.0 => (g, "--grip".to_string()),
        Some(g) => {
            return Err(Error::Usage {
                option: "grip".into(),
                message: format!("--grip {g} must be a positive force, N"),
            });
        }
        None if largest > 0.0 => (
            2.0 * largest / mu_min,
            format!(
                "default: 2 × the largest load {} N / μ_min {}",
                crate::num::Num(largest),
                crate::num::Num(mu_min)
            ),
        ),
        None if first.grip > fmin.max(1e-9) => (
            first.grip,
            "default: the start's grip (no load is given)".to_string(),
        ),
        None => {
            return Err(Error::Usage {
                option: "grip".into(),
                message: "no load is given and the start squeezes nothing: give the total grip force with --grip N".into(),
            });
        }
    };
    let n_closed = first.cons.len().max(1) as f64;
    prob.force_scale = (g / n_closed).max(fmin).max(1e-9);
    let mut cur = prob.rows(first.p.clone(), first.eqs);
    let np = prob.np();
    let rows_max = cur.margins.len() + cur.cons.len() + 2 * np + 8;
    let mut qp = InequalityScratch::new(rows_max * 2, np + 1);
    let mut radius = 0.1;
    let mut history = Vec::new();
    let mut stop = (
        "iteration_limit",
        "the iteration limit was reached".to_string(),
    );
    for it in 1..=opts.max_iter.max(1) {
        let (s, pred, at_radius) = prob.step(&cur, g, radius, &mut qp);
        if pred <= GAIN_TOLERANCE && cur.feasible(g) {
            stop = (
                "converged",
                format!(
                    "the trust-region step predicts a gain below {GAIN_TOLERANCE:.0e} in the smallest margin"
                ),
            );
            break;
        }
        let trial_p: Vec<f64> = cur
            .p
            .iter()
            .zip(&s)
            .enumerate()
            .map(|(k, (p, s))| (p + s).clamp(prob.lo[k], prob.hi[k]))
            .collect();
        let sigma_of = |p: &[f64]| -> Vec<f64> { p[p.len() - d.n_s..].to_vec() };
        let mut rec = PreloadIteration {
            iteration: it,
            min_friction_margin: None,
            grip: None,
            predicted_gain: pred,
            ratio: None,
            radius,
            accepted: false,
            failure: None,
            sigma: sigma_of(&cur.p),
        };
        match prob.evaluate(&trial_p, Some(&cur)) {
            Ok(trial) if trial.stable => {
                let actual = trial.merit(g) - cur.merit(g);
                let ratio = if pred > 0.0 { actual / pred } else { -1.0 };
                rec.min_friction_margin = trial.t();
                rec.grip = Some(trial.grip);
                rec.ratio = Some(ratio);
                let snorm = s.iter().map(|x| x * x).sum::<f64>().sqrt();
                if ratio > 0.1 && actual > 0.0 {
                    rec.accepted = true;
                    rec.sigma = sigma_of(&trial.p);
                    cur = trial;
                    if ratio > 0.5 && at_radius {
                        radius = (2.0 * radius).min(1.0);
                    }
                } else {
                    radius = 0.25 * snorm.min(radius);
                }
            }
            Ok(_) => {
                rec.failure = Some("the trial equilibrium is not stable".into());
                radius *= 0.25;
            }
            Err(e) => {
                rec.failure = Some(e);
                radius *= 0.25;
            }
        }
        history.push(rec);
        if radius < MIN_RADIUS {
            stop = (
                "small_radius",
                format!("the trust radius fell below {MIN_RADIUS:.0e}: no better point nearby"),
            );
            break;
        }
    }
    let physical = cur.stable
        && cur.violation() <= 1e-9
        && cur.t().is_some_and(|t| t > 0.0)
        && cur.eqs.iter().all(|e| e.physics.valid);
    if !physical {
        stop = ("no_valid_grasp", no_valid_reason(&cur, g));
    }
    finish(
        &prob,
        evaluation,
        cur,
        g,
        grip_source,
        stop,
        history,
        opts.vary,
    )
}

fn no_valid_reason<M: GraspModel>(e: &Eval<M>, g: f64) -> String
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let mut why = Vec::new();
    if (e.grip - g).abs() > GRIP_TOLERANCE * g {
        why.push(format!(
            "the grip {} N does not reach {} N inside the bounds",
            crate::num::Num(e.grip),
            crate::num::Num(g)
        ));
    }
    if let Some(t) = e.t().filter(|t| *t <= 0.0) {
        why.push(format!(
            "a contact slips (smallest friction margin {})",
            crate::num::Num(t)
        ));
    }
    for (c, l) in e.cons.iter().zip(&e.labels) {
        if c.0 < -1e-9 {
            why.push(format!("{l} is not met"));
        }
    }
    if !e.stable {
        why.push("an equilibrium is not stable".into());
    }
    for (k, q) in e.eqs.iter().enumerate() {
        if !q.physics.valid && why.is_empty() {
            why.push(format!("the grasp under load {k} is not valid"));
        }
    }
    format!(
        "no valid grasp found from this start (a local method: this is not a proof that none exists): {}",
        why.join("; ")
    )
}

#[allow(clippy::too_many_arguments)]
fn finish<M: GraspModel>(
    prob: &Problem<'_, M>,
    evaluation: Evaluation,
    cur: Eval<M>,
    g: f64,
    grip_source: String,
    stop: (&str, String),
    history: Vec<PreloadIteration>,
    vary: Vary,
) -> Result<PreloadOutput, Error>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let m = prob.m;
    let mut margins = Vec::new();
    let mut overall: Option<(f64, String)> = None;
    for (j, e) in cur.eqs.iter().enumerate() {
        let load = &prob.loads[j];
        let mut contacts = Vec::new();
        let mut worst: Option<f64> = None;
        for c in &e.physics.contacts {
            let closed = c.closed.unwrap_or(true);
            let fm = if closed && c.kind != "complete" && c.friction_coefficient.is_some() {
                c.friction_usage.map(|u| 1.0 - u)
            } else {
                None
            };
            if let Some(v) = fm {
                worst = Some(worst.map_or(v, |w: f64| w.min(v)));
            }
            contacts.push(ContactMargin {
                name: c.name.clone(),
                closed,
                friction_margin: fm,
                normal_force_margin: closed.then_some(c.normal_force - c.min_normal_force),
            });
        }
        if let Some(v) = worst
            && overall.as_ref().is_none_or(|(o, _)| v < *o)
        {
            overall = Some((v, load.name.clone()));
        }
        let max_load = if j == 0 {
            None
        } else {
            max_load(prob, &cur, j)
        };
        margins.push(WrenchMargins {
            name: load.name.clone(),
            w: load.w.clone(),
            valid: e.physics.valid,
            min_friction_margin: worst,
            contacts,
            max_load,
        });
    }
    // the answer at the first wrench of the set (the unloaded state when none loads)
    let at = if cur.eqs.len() > 1 { 1 } else { 0 };
    let point = &cur.eqs[at].point;
    let (c, rcond) = api::compliance_at(m, point).map_err(|e| Error::Usage {
        option: "preload".into(),
        message: format!("C_g at the answer: {e}"),
    })?;
    let check =
        graspc_runtime::equilibrium_check(m, point, &InnerOptions::default()).map_err(|e| {
            Error::Usage {
                option: "preload".into(),
                message: format!("the answer's equilibrium check: {e}"),
            }
        })?;
    let (min_friction_margin, binding, note) = match overall {
        Some((v, n)) => (Some(v), Some(n), None),
        None => (
            None,
            None,
            Some("no closed frictional contact carries a load at the answer".to_string()),
        ),
    };
    Ok(PreloadOutput {
        model: m.name().to_string(),
        evaluation,
        state: State::of_model_point(m, point),
        asymmetry: api::asymmetry(&c),
        compliance: c,
        equilibrium_residual: check.raw_residual_inf,
        scaled_residual: check.residual_norm,
        rcond,
        physics: cur.eqs[at].physics.clone(),
        converged: stop.0 == "converged",
        stop_reason: stop.0.to_string(),
        stop_detail: stop.1,
        min_friction_margin,
        margin_note: note,
        binding_wrench: binding,
        grip: cur.grip,
        grip_target: g,
        grip_source,
        varied: match vary {
            Vary::Both => "kq,sigma",
            _ => "sigma",
        }
        .into(),
        margins,
        history,
        sigma_names: crate::regulation::input_names(m).1,
    })
}

/// The largest multiple λ of wrench `j` (up to [`MAX_LOAD_FACTOR`]) at which the grasp
/// at the answer stays valid, by doubling then bisection (20 halvings, continuation from
/// the last valid state), as the force magnitude in N (λ itself for a pure moment).
fn max_load<M: GraspModel>(prob: &Problem<'_, M>, cur: &Eval<M>, j: usize) -> Option<f64>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let m = prob.m;
    let d = m.dims();
    let w = &prob.loads[j].w;
    let valid_at = |lam: f64, from: &ModelPoint<M>| -> Option<ModelPoint<M>> {
        let scaled: Vec<f64> = w.iter().map(|x| x * lam).collect();
        let phi_i_v = prob.phi_i(&cur.p, &scaled);
        let phi_i = OVector::<f64, M::I>::from_column_slice_generic(m.dim_i(), U1, &phi_i_v);
        let mut point = Point::new(from.chart, from.phi_d.clone(), phi_i);
        let rep =
            graspc_runtime::solve_equilibrium(m, &mut point, &InnerOptions::default()).ok()?;
        if !rep.converged() {
            return None;
        }
        let v = graspc_runtime::validity(m, &point).ok()?;
        v.valid.then_some(point)
    };
    // from the wrench itself when it holds, else between the unloaded state and it
    let (mut last, mut lo, mut hi) = if cur.eqs[j].physics.valid {
        (cur.eqs[j].point.clone(), 1.0, None)
    } else if cur.eqs[0].physics.valid {
        (cur.eqs[0].point.clone(), 0.0, Some(1.0))
    } else {
        return Some(0.0);
    };
    while hi.is_none() && lo < MAX_LOAD_FACTOR {
        let next = (2.0 * lo).min(MAX_LOAD_FACTOR);
        match valid_at(next, &last) {
            Some(p) => {
                last = p;
                lo = next;
            }
            None => {
                hi = Some(next);
                break;
            }
        }
    }
    if let Some(mut h) = hi {
        for _ in 0..20 {
            let mid = 0.5 * (lo + h);
            match valid_at(mid, &last) {
                Some(p) => {
                    last = p;
                    lo = mid;
                }
                None => h = mid,
            }
        }
    }
    let f = force_norm(d.n_u, w);
    Some(if f > 0.0 { lo * f } else { lo })
}

/// `preload` as a [`api::Job`].
pub struct PreloadJob(pub PreloadOptions);
impl api::Job for PreloadJob {
    type Output = Result<PreloadOutput, Error>;
    fn run<M: GraspModel>(self, m: &M, ev: Evaluation) -> Self::Output
    where
        DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
    {
        preload(m, ev, &self.0)
    }
}

/// The model `model` with the answer as its operating state: `[operating] sigma` set to
/// the answer's σ and, when k_q was varied, `[stiffness] kq` to its k_q (the start
/// stiffness), as the files of a model directory ([`crate::place::model_copy`]).
pub fn operating_model(
    model: &graspc_codegen::Model,
    out: &PreloadOutput,
    roots: &crate::geometry::PackageRoots,
) -> Result<crate::place::PlacedModel, Error> {
    let header = format!(
        "{} preload` from {}: [operating] sigma holds with smallest friction margin {} at a grip of {} N.\n",
        crate::place::WRITTEN_HEADER,
        model.name,
        out.min_friction_margin
            .map_or("—".to_string(), |t| format!("{t:.4}")),
        crate::num::Num(out.grip)
    );
    let arr = |v: &[f64]| toml_edit::Value::Array(v.iter().copied().collect());
    let vary_kq = out.varied == "kq,sigma";
    crate::place::model_copy(
        model,
        roots,
        crate::place::WRITTEN_HEADER,
        &header,
        &mut |doc| {
            let root = doc.as_table_mut();
            if !root.contains_key("operating") {
                root.insert("operating", toml_edit::Item::Table(toml_edit::Table::new()));
            }
            if let Some(op) = root
                .get_mut("operating")
                .and_then(|o| o.as_table_like_mut())
            {
                crate::place::set_like(op, "sigma", arr(&out.state.sigma));
            }
            if vary_kq
                && let Some(st) = root
                    .get_mut("stiffness")
                    .and_then(|o| o.as_table_like_mut())
            {
                crate::place::set_like(st, "kq", arr(&out.state.kq));
            }
            Ok(())
        },
    )
}

/// The joint and effort limits of a loaded model file ([`PreloadOptions::limits`]).
pub fn limits_of(model: &graspc_codegen::Model) -> JointLimits {
    JointLimits {
        position: model.joint_limits.clone(),
        effort: model.joint_efforts.clone(),
        q0: model.q0.clone(),
    }
}

/// Read `--wrench-set FILE`: a JSON list of wrenches in {A}, each a list of n_u numbers
/// or an object `{"name": …, "w": [...]}`; named `wrench_K` (1-based) without a name.
pub fn read_wrench_set(file: &std::path::Path) -> Result<Vec<Wrench>, Error> {
    let v = crate::input::read_json(file)?;
    let bad = |message: String| Error::InputFile {
        file: file.to_path_buf(),
        message,
    };
    let serde_json::Value::Array(items) = v else {
        return Err(bad("expected a JSON list of wrenches".into()));
    };
    if items.is_empty() {
        return Err(bad("the list of wrenches is empty".into()));
    }
    if items.len() > MAX_WRENCHES {
        return Err(bad(format!(
            "{} wrenches, more than the {MAX_WRENCHES} accepted (each is an equilibrium at every step)",
            items.len()
        )));
    }
    let numbers = |k: usize, v: &serde_json::Value| -> Result<Vec<f64>, Error> {
        let serde_json::Value::Array(xs) = v else {
            return Err(bad(format!("wrench {}: expected a list of numbers", k + 1)));
        };
        xs.iter()
            .map(|x| {
                x.as_f64()
                    .filter(|x| x.is_finite())
                    .ok_or_else(|| bad(format!("wrench {}: `{x}` is not a finite number", k + 1)))
            })
            .collect()
    };
    items
        .iter()
        .enumerate()
        .map(|(k, item)| match item {
            serde_json::Value::Object(o) => {
                if let Some(key) = o.keys().find(|k| *k != "name" && *k != "w") {
                    return Err(bad(format!(
                        "wrench {}: unknown key `{key}` (expected `name` and `w`)",
                        k + 1
                    )));
                }
                let name = match o.get("name") {
                    None => format!("wrench_{}", k + 1),
                    Some(serde_json::Value::String(s)) => s.clone(),
                    Some(_) => {
                        return Err(bad(format!("wrench {}: `name` is not a string", k + 1)));
                    }
                };
                let w = o
                    .get("w")
                    .ok_or_else(|| bad(format!("wrench {}: no `w`", k + 1)))?;
                Ok(Wrench {
                    name,
                    w: numbers(k, w)?,
                })
            }
            other => Ok(Wrench {
                name: format!("wrench_{}", k + 1),
                w: numbers(k, other)?,
            }),
        })
        .collect()
}
