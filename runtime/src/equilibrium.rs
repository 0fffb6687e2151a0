//! The inner loop of Algorithm 1: with φ_i fixed, find φ_d with E(φ_d, φ_i) = 0
//! (eq. 17) by a trust-region method on l = ½ r_eᵀ W_e r_e (eqs. 37–41).
//!
//! Variables are scaled by [`GraspModel::variable_scale`] (x = S_v⁻¹ φ_d) and rows by
//! [`GraspModel::residual_scale`] (W_e = diag(1 / residual_scale²)), so the problem
//! solved is min ½ ‖r̃(x)‖² with r̃ = W_e^{1/2} E and Jacobian J̃ = W_e^{1/2} Φ_d* S_v.
//! Φ_d* is square, so the Gauss-Newton step of the quadratic model (38)–(41) is the
//! Newton step −J̃⁻¹ r̃; the trust region is handled by Powell's dogleg between it and
//! the Cauchy point along −∇l_Q = −J̃ᵀ r̃ (eq. 40). Near a regular solution the full
//! Newton step is taken and convergence is quadratic.

use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, OMatrix, OVector, U1};

use crate::chart::{Chart, MAX_UNILATERAL};
use crate::errors::RuntimeError;
use crate::eval::{check_model, check_point, evaluate_scaled, scale_jd, scaled_residual};
use crate::linalg::{Factorisation, Lu, dot, norm_inf, norm2, sqrt};
use crate::model::{Dims, GraspModel, ModelAllocator};
use crate::point::{ModelPoint, Point};
use crate::validity::contact_force;

/// Options of [`solve_equilibrium`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InnerOptions {
    /// Maximum number of trust-region steps (trial points evaluated).
    pub max_iter: usize,
    /// Convergence: ‖W_e^{1/2} E‖_∞ ≤ `tolerance` (every row of E within `tolerance`
    /// times its residual scale).
    pub tolerance: f64,
    /// Also converged when the Newton correction is at the rounding level,
    /// ‖S_v⁻¹ δφ_d‖_∞ ≤ `step_tolerance · (1 + ‖S_v⁻¹ φ_d‖_∞)`, and
    /// ‖W_e^{1/2} E‖_∞ ≤ `floor_tolerance`: E cannot be evaluated more accurately than
    /// its cancellation error (≈ ε · k_c · the hand's size), which can exceed
    /// `tolerance` for large or stiff hands.
    pub step_tolerance: f64,
    /// See `step_tolerance`.
    pub floor_tolerance: f64,
    /// Initial trust radius, in scaled variables (2-norm of S_v⁻¹ δφ_d).
    pub initial_radius: f64,
    /// Largest trust radius, in scaled variables.
    pub max_radius: f64,
    /// The solve stalls when the radius falls below `min_radius · (1 + ‖S_v⁻¹ φ_d‖)`.
    pub min_radius: f64,
    /// Models with a rotation chart ([`crate::chart`]): the largest change of the
    /// rotation coordinates ω in one step, rad (2-norm; a longer step is shortened along
    /// its direction). Far inside the ball ‖ω‖ < 2.5 rad where the chart is regular.
    pub max_rotation_step: f64,
    /// Also converged when ‖W_e^{1/2} E‖_∞ ≤ `floor_tolerance` and every scaled row is
    /// within `residual_floor_factor · ε · Σ_j |J̃_rj| (|x_j| + 1)`, the rounding error of
    /// E at this point (a grasp described from a far reference point); 0 disables it.
    pub residual_floor_factor: f64,
    /// How the Newton steps factorise the scaled Φ_d* (block elimination by default,
    /// with its fallback to the dense LU; see [`Factorisation`]).
    pub factorisation: Factorisation,
}

impl Default for InnerOptions {
    fn default() -> Self {
        InnerOptions {
            max_iter: 100,
            tolerance: 1e-11,
            step_tolerance: 1e-14,
            floor_tolerance: 1e-8,
            initial_radius: 10.0,
            max_radius: 1e4,
            min_radius: 1e-15,
            max_rotation_step: 0.5,
            residual_floor_factor: 4.0,
            factorisation: Factorisation::default(),
        }
    }
}

/// Why [`solve_equilibrium`] stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InnerStop {
    /// ‖W_e^{1/2} E‖_∞ ≤ tolerance, or the Newton correction is at the rounding level
    /// (see [`InnerOptions::step_tolerance`]).
    Converged,
    /// `max_iter` steps were taken without converging.
    IterationLimit,
    /// The trust radius collapsed (or the model could not predict any decrease): a
    /// local minimum of l with E ≠ 0, a singular Φ_d*, or the limit of precision.
    Stalled,
    /// Models with unilateral contacts: the active-set loop revisited an active set even
    /// when switching one contact at a time, or took more than 2 c + 8 rounds (c
    /// unilateral contacts), without finding a set whose equilibrium satisfies
    /// f_n ≥ 0 (closed) and δ ≤ 0 (open). The returned φ_d solves the last set's branch.
    ActiveSetCycle,
    /// Models whose contacts are all unilateral: the active-set loop would open every
    /// one of them (each closed contact pulls, no open one touches), so nothing holds the
    /// object and the grasp has no equilibrium at this load and these references: the
    /// hand lets the object go. The returned φ_d solves the last set's branch, where the
    /// contacts pull ([`unilateral_states`] gives their forces).
    Released,
}

/// The outcome of [`solve_equilibrium`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InnerReport {
    /// Why the solve stopped ([`InnerReport::converged`]: whether the tolerance was met).
    pub stop: InnerStop,
    /// Trust-region steps taken (trial points evaluated).
    pub iterations: usize,
    /// ‖W_e^{1/2} E‖_∞ at the returned φ_d.
    pub residual_norm: f64,
    /// ‖E‖_∞ at the returned φ_d, in the rows' own units.
    pub raw_residual_inf: f64,
    /// Models with unilateral contacts: how many times the active-set loop changed the
    /// set (0 without unilateral contacts).
    pub active_set_changes: usize,
}

impl InnerReport {
    /// Whether the tolerance was met (`stop == InnerStop::Converged`).
    pub fn converged(&self) -> bool {
        self.stop == InnerStop::Converged
    }
}

/// Whether every scaled residual row is within the rounding error that storing φ_d in
/// f64 causes: |r̃_r| ≤ c ε Σ_j |J̃_rj| (|x_j| + 1) with x = S_v⁻¹ φ_d and c =
/// [`InnerOptions::residual_floor_factor`] (default 4). Each x_j carries
/// an error ε (|x_j| + 1) (relative, or absolute at the variable's own scale near zero),
/// which moves row r by |J̃_rj| times that; the factor 4 covers the few roundings of the
/// evaluation itself (c = 4). This is what bounds the accuracy of a grasp
/// described from a far reference point: E's rows are differences of large, nearly equal
/// positions, so no φ_d makes them smaller, and the Newton corrections are noise. The
/// test is invariant to the choice of scales (J̃_rj x_j = ∂E_r/∂φ_j · φ_j / s_r) and is
/// vacuous where the positions are of the hand's size (the floor is then ~1e-14, below
/// [`InnerOptions::tolerance`]).
fn at_rounding_floor<D: nalgebra::Dim>(
    jd: &OMatrix<f64, D, D>,
    phi_d: &[f64],
    vs: &[f64],
    r: &[f64],
    factor: f64,
) -> bool
where
    DefaultAllocator: Allocator<D, D>,
{
    if factor.is_nan() || factor <= 0.0 {
        return false;
    }
    (0..r.len()).all(|row| {
        let noise = (0..phi_d.len()).fold(0.0, |a, j| {
            a + jd[(row, j)].abs() * ((phi_d[j] / vs[j]).abs() + 1.0)
        });
        r[row].abs() <= factor * f64::EPSILON * noise
    })
}

/// Solves E(φ_d, φ_i) = 0 for φ_d (eq. 17) with φ_i fixed: the inner loop of Algorithm 1
/// (eqs. 37–41), a dogleg trust-region method in scaled variables (see the module
/// documentation).
///
/// For a model with a rotation chart, `chart` is the reference orientation of the start
/// `phi_d` and receives the one of the returned `phi_d`: the chart is re-centred
/// (R_ref ← R(ω) R_ref, ω ← 0) at the start and after every accepted step, and no step
/// changes ω by more than [`InnerOptions::max_rotation_step`], so the returned state has
/// ω = 0 and its E is the wrench balance in {A} (see [`crate::chart`]).
///
/// `phi_d` is the start and receives the best point found (the last accepted one; the
/// objective decreases monotonically). A solve that does not converge returns
/// `Ok(report)` with `converged == false`. Errors: sizes that disagree with
/// [`GraspModel::dims`] ([`RuntimeError::DimensionMismatch`]), bad scales
/// ([`RuntimeError::InvalidModel`]), NaN/∞ in the inputs or produced by the model at an
/// accepted point ([`RuntimeError::NonFinite`]; a trial point where the residual is not
/// finite is merely rejected and the radius shrunk).
///
/// With unilateral contacts ([`GraspModel::n_unilateral`] > 0) the solve is a
/// primal-dual active-set loop (docs/design.md, "Unilateral contacts"): the branch of E with
/// the chart's states a (f = a K_c (p_oh − g n̂)) is solved as above; then every closed
/// contact pulling (f_n < −[`SWITCH_FORCE`]) is opened and every open one overlapping the
/// object (k_n δ > [`SWITCH_FORCE`], δ = nᵀ p_oh,lin − g, k_n its normal stiffness) is
/// closed, and the branch of the new set is solved from the current φ_d, until no contact
/// violates f_n ≥ 0, δ ≤ 0, f_n δ = 0 (the complementarity conditions). A set met twice
/// makes the loop switch only the worst violator per round; a set met twice again, or
/// more than 2 c + 8 rounds, stops it with [`InnerStop::ActiveSetCycle`]; a set with
/// every contact open, when all of them are unilateral, stops it with
/// [`InnerStop::Released`] (nothing would hold the object). `chart`
/// receives the active set found (its states), and `iterations` counts the steps of
/// every branch solved.
///
/// No heap allocation when `M::D` and `M::I` are `Const`.
pub fn solve_equilibrium<M: GraspModel>(
    m: &M,
    point: &mut ModelPoint<M>,
    opts: &InnerOptions,
) -> Result<InnerReport, RuntimeError>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let n_a = m.n_unilateral();
    if n_a == 0 {
        return solve_branch(m, point, opts);
    }
    if n_a > MAX_UNILATERAL {
        return Err(RuntimeError::InvalidModel {
            what: "more unilateral contacts than graspc_runtime::chart::MAX_UNILATERAL",
            index: n_a,
        });
    }
    let limit = 2 * n_a + 8;
    let mut seen = [0_u64; 2 * MAX_UNILATERAL + 8];
    let mut n_seen = 0;
    let mut single = false;
    let mut iterations = 0;
    let mut changes = 0;
    loop {
        let mut rep = solve_branch(m, point, opts)?;
        iterations += rep.iterations;
        rep.iterations = iterations;
        rep.active_set_changes = changes;
        if !rep.converged() {
            return Ok(rep);
        }
        let Some((all, j)) = switches(m, point)? else {
            return Ok(rep);
        };
        let one = |c: &Chart| {
            let mut c = *c;
            c.set_closed(j, !c.is_closed(j));
            c
        };
        let chart = &mut point.chart;
        seen[n_seen] = chart.closed_bits();
        n_seen += 1;
        let mut next = if single { one(chart) } else { all };
        if seen[..n_seen].contains(&next.closed_bits()) {
            if single {
                rep.stop = InnerStop::ActiveSetCycle;
                return Ok(rep);
            }
            single = true;
            next = one(chart);
            if seen[..n_seen].contains(&next.closed_bits()) {
                rep.stop = InnerStop::ActiveSetCycle;
                return Ok(rep);
            }
        }
        if n_seen >= limit {
            rep.stop = InnerStop::ActiveSetCycle;
            return Ok(rep);
        }
        // every contact open and none bilateral: no contact force, so the object's rows
        // w + ᵛG f = 0 have no solution for w ≠ 0 (and an undetermined pose for w = 0)
        if n_a == m.n_contacts() && (0..n_a).all(|j| !next.is_closed(j)) {
            rep.stop = InnerStop::Released;
            return Ok(rep);
        }
        *chart = next;
        changes += 1;
    }
}

/// The active-set switches at a solved branch (docs/design.md, "Unilateral contacts"):
/// the chart with every violating unilateral contact switched (a closed one pulling by
/// more than [`SWITCH_FORCE`] opened, an open one overlapping the object closed) and the
/// index of the worst violator; `None` when none violates its branch.
fn switches<M: GraspModel>(
    m: &M,
    point: &ModelPoint<M>,
) -> Result<Option<(Chart, usize)>, RuntimeError>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let mut all = point.chart;
    let mut worst: Option<(f64, usize)> = None;
    let mut states = [UnilateralState::default(); MAX_UNILATERAL];
    unilateral_states(m, point, &mut states)?;
    for st in &states[..m.n_unilateral()] {
        let v = st.violation();
        if v > SWITCH_FORCE {
            all.set_closed(st.index, !st.closed);
            if worst.is_none_or(|(w, _)| v > w) {
                worst = Some((v, st.index));
            }
        }
    }
    Ok(worst.map(|(_, j)| (all, j)))
}

/// Whether a given state is an equilibrium ([`equilibrium_check`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EquilibriumCheck {
    /// The state passes [`solve_equilibrium`]'s own acceptance test (with the options
    /// given) without a step, and no unilateral contact violates its branch by more than
    /// [`SWITCH_FORCE`] (a closed one pulling, an open one overlapping the object).
    pub accepted: bool,
    /// ‖W_e^{1/2} E‖_∞ at the state.
    pub residual_norm: f64,
    /// ‖E‖_∞ at the state, in the rows' own units.
    pub raw_residual_inf: f64,
    /// The largest unilateral violation, N (0 without unilateral contacts; ≤ 0 when
    /// every one meets its branch's condition).
    pub unilateral_violation: f64,
}

/// Whether φ (with the chart's orientation and active set) is an equilibrium by the
/// test [`solve_equilibrium`] stops at: ‖W_e^{1/2} E‖_∞ ≤ `opts.tolerance`, or the
/// rounding-level criterion of [`InnerOptions::step_tolerance`] /
/// [`InnerOptions::residual_floor_factor`] below `opts.floor_tolerance`; and, with
/// unilateral contacts, the complementarity the active-set loop ends on (no violation
/// above [`SWITCH_FORCE`]). A state this accepts is one the solver would return
/// unchanged (so every solved answer passes, with the same options); a state given by
/// hand that fails is not a grasp at rest, whatever its forces and stability say.
/// Evaluates E and Φ* once; the inputs are not changed. Errors as [`solve_equilibrium`]
/// (sizes, scales, NaN/∞).
pub fn equilibrium_check<M: GraspModel>(
    m: &M,
    point: &ModelPoint<M>,
    opts: &InnerOptions,
) -> Result<EquilibriumCheck, RuntimeError>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let mut p = point.clone();
    // no step: the solve's first convergence test is the whole answer
    let o = InnerOptions {
        max_iter: 0,
        ..*opts
    };
    let rep = solve_branch(m, &mut p, &o)?;
    let n_a = m.n_unilateral();
    let mut violation = 0.0_f64;
    if n_a > 0 {
        let mut st = [UnilateralState::default(); MAX_UNILATERAL];
        unilateral_states(m, point, &mut st)?;
        violation = st[..n_a]
            .iter()
            .fold(f64::NEG_INFINITY, |a, s| a.max(s.violation()));
    }
    Ok(EquilibriumCheck {
        accepted: rep.converged() && violation <= SWITCH_FORCE,
        residual_norm: rep.residual_norm,
        raw_residual_inf: rep.raw_residual_inf,
        unilateral_violation: violation,
    })
}

/// Slack of the active-set switch, N: a closed unilateral contact opens when its normal
/// force f_n < −`SWITCH_FORCE`, an open one closes when k_n δ > `SWITCH_FORCE` (the
/// normal force it would carry). Equal to [`crate::FORCE_TOLERANCE`], two orders of
/// magnitude above the inner solve's 1e-11 N on the force rows: rounding never switches a
/// contact, a physical violation always does.
pub const SWITCH_FORCE: f64 = 1e-9;

/// A unilateral contact is reported near its switch, where C_g is one-sided, when it is
/// closed with f_n ≤ `NEAR_SWITCH_FORCE` or open with k_n δ ≥ −`NEAR_SWITCH_FORCE`, N:
/// three orders of magnitude above [`SWITCH_FORCE`] and three below what a fingertip
/// sensor resolves (≈ 1e-3 N). Within it, a load change of that size can switch the
/// contact, so the tangent of the found branch holds on one side only.
pub const NEAR_SWITCH_FORCE: f64 = 1e-6;

/// The state of one unilateral contact at a solved state ([`unilateral_states`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct UnilateralState {
    /// Index of the contact among all contacts (model order).
    pub contact: usize,
    /// Its number among the unilateral contacts ([`crate::UnilateralSpec::index`]).
    pub index: usize,
    /// Closed (the chart's state a = 1): it carries f = K_c (p_oh − g n̂).
    pub closed: bool,
    /// Initial gap g along the normal, mm.
    pub gap: f64,
    /// Penetration δ = nᵀ p_oh,lin − g, mm (≤ 0 at a valid open state).
    pub penetration: f64,
    /// Normal force f_n = nᵀ f, N (0 when open; ≥ 0 at a valid closed state).
    pub normal_force: f64,
    /// Normal stiffness k_n = nᵀ K_c n, N/mm.
    pub normal_stiffness: f64,
    /// Within [`NEAR_SWITCH_FORCE`] of switching: C_g (the tangent of this branch) is
    /// one-sided here.
    pub near_switch: bool,
}

impl UnilateralState {
    /// How far, in N, the state violates its branch's condition: −f_n when closed, k_n δ
    /// when open (≤ 0: satisfied).
    pub fn violation(&self) -> f64 {
        if self.closed {
            -self.normal_force
        } else {
            self.normal_stiffness * self.penetration
        }
    }
}

/// The state of every unilateral contact at φ with the chart's active set, into
/// `out[..m.n_unilateral()]` (in their [`crate::UnilateralSpec::index`] order); returns
/// how many were written. Errors: more unilateral contacts than `out` holds
/// ([`RuntimeError::DimensionMismatch`]), a non-finite penetration
/// ([`RuntimeError::NonFinite`]).
pub fn unilateral_states<M: GraspModel + ?Sized>(
    m: &M,
    point: &Point<M::D, M::I>,
    out: &mut [UnilateralState],
) -> Result<usize, RuntimeError>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let chart = &point.chart;
    let (phi_d, phi_i) = (&point.phi_d, &point.phi_i);
    let n_a = m.n_unilateral();
    if n_a > out.len() || n_a > MAX_UNILATERAL {
        return Err(RuntimeError::DimensionMismatch {
            what: "unilateral states",
            expected: n_a,
            found: out.len().min(MAX_UNILATERAL),
        });
    }
    if n_a == 0 {
        return Ok(0);
    }
    let mut pen = [0.0; MAX_UNILATERAL];
    m.penetrations(chart, phi_d, phi_i, &mut pen);
    if let Some(index) = pen[..n_a].iter().position(|x| !x.is_finite()) {
        return Err(RuntimeError::NonFinite {
            what: "penetration",
            index,
        });
    }
    let [_, fo, to, _, _] = m.dims().d_offsets();
    let f = phi_d.as_slice().get(fo..to).unwrap_or(&[]);
    for i in 0..m.n_contacts() {
        let (Some(u), Some(c)) = (m.unilateral(i), m.contact(i)) else {
            continue;
        };
        let Some(slot) = out.get_mut(u.index) else {
            continue;
        };
        let closed = chart.is_closed(u.index);
        let f_n = contact_force(&c, f).normal_force;
        let mut st = UnilateralState {
            contact: i,
            index: u.index,
            closed,
            gap: u.gap,
            penetration: pen[u.index],
            normal_force: f_n,
            normal_stiffness: u.normal_stiffness,
            near_switch: false,
        };
        st.near_switch = if closed {
            f_n <= NEAR_SWITCH_FORCE
        } else {
            u.normal_stiffness * st.penetration >= -NEAR_SWITCH_FORCE
        };
        *slot = st;
    }
    Ok(n_a)
}

/// The options' checks of [`solve_equilibrium`].
fn check_inner_options(opts: &InnerOptions) -> Result<(), RuntimeError> {
    if opts.tolerance.is_nan() || opts.tolerance < 0.0 {
        return Err(RuntimeError::InvalidOption {
            what: "InnerOptions::tolerance must be >= 0",
        });
    }
    if opts.initial_radius.is_nan()
        || opts.initial_radius <= 0.0
        || opts.max_radius.is_nan()
        || opts.max_radius < opts.initial_radius
    {
        return Err(RuntimeError::InvalidOption {
            what: "InnerOptions: need 0 < initial_radius <= max_radius",
        });
    }
    if opts.max_rotation_step.is_nan() || opts.max_rotation_step <= 0.0 {
        return Err(RuntimeError::InvalidOption {
            what: "InnerOptions::max_rotation_step must be > 0",
        });
    }
    Ok(())
}

/// The inner loop's radius after a trial with reduction ratio `ratio` by a step of
/// length `snorm`: a quarter of the shorter of step and radius after a poor prediction
/// (ratio < 1/4), doubled (to at most `max_radius`) after a good one (ratio > 3/4) by a
/// step on the boundary, else unchanged.
fn inner_radius(radius: f64, ratio: f64, snorm: f64, max_radius: f64) -> f64 {
    if ratio < 0.25 {
        0.25 * snorm.min(radius)
    } else if ratio > 0.75 && snorm >= 0.99 * radius {
        (2.0 * radius).min(max_radius)
    } else {
        radius
    }
}

/// The report of a stop after `iterations` steps at the scaled residual `r` (row
/// scales `rs`).
fn inner_report(stop: InnerStop, iterations: usize, r: &[f64], rs: &[f64]) -> InnerReport {
    let raw = r
        .iter()
        .zip(rs)
        .fold(0.0_f64, |a, (x, s)| a.max((x * s).abs()));
    InnerReport {
        stop,
        iterations,
        residual_norm: norm_inf(r),
        raw_residual_inf: raw,
        active_set_changes: 0,
    }
}

/// max_j |x_j| of the scaled variables x = S_v⁻¹ φ_d.
fn scaled_inf(phi_d: &[f64], vs: &[f64]) -> f64 {
    phi_d
        .iter()
        .zip(vs)
        .fold(0.0_f64, |a, (x, s)| a.max((x / s).abs()))
}

/// One branch solve (the engine of the inner loop): the model, the fixed φ_i, the
/// scales and options, and the cache — the scaled residual r̃ at the current and the
/// trial point, the scaled Φ_d* (with the re-centred chart's correction) and Φ_i*, the
/// factorisation of Φ_d*, the Newton step, the step and the trial point.
struct Branch<'a, M: GraspModel>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    m: &'a M,
    opts: &'a InnerOptions,
    dims: Dims,
    pi: &'a OVector<f64, M::I>,
    vs: &'a [f64],
    rs: &'a [f64],
    charted: bool,
    r: OVector<f64, M::D>,
    r_t: OVector<f64, M::D>,
    jd: OMatrix<f64, M::D, M::D>,
    ji: OMatrix<f64, M::D, M::I>,
    lu: Lu<M::D>,
    s_n: OVector<f64, M::D>,
    s: OVector<f64, M::D>,
    trial: OVector<f64, M::D>,
}

impl<'a, M: GraspModel> Branch<'a, M>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    /// The cache at (φ_d, φ_i) with the scaled residual `r` there, linearised.
    fn new(
        m: &'a M,
        opts: &'a InnerOptions,
        dims: Dims,
        chart: &Chart,
        phi_d: &OVector<f64, M::D>,
        pi: &'a OVector<f64, M::I>,
        r: OVector<f64, M::D>,
    ) -> Result<Self, RuntimeError> {
        let (d, i) = (m.dim_d(), m.dim_i());
        let z = OVector::<f64, M::D>::zeros_generic(d, U1);
        // Zeroed once: a model with a Jacobian pattern writes only its structural
        // non-zeros (see `eval::jacobians`); the chart's correction is undone before
        // every evaluation.
        let jd = OMatrix::<f64, M::D, M::D>::zeros_generic(d, d);
        let mut b = Branch {
            m,
            opts,
            dims,
            pi,
            vs: m.variable_scale(),
            rs: m.residual_scale(),
            charted: m.chart_len() > 0 && dims.n_u >= 6,
            r,
            r_t: z.clone(),
            // replaced by the factorisation of the first linearisation below
            lu: Lu::new(OMatrix::<f64, M::D, M::D>::zeros_generic(d, d)),
            jd,
            ji: OMatrix::<f64, M::D, M::I>::zeros_generic(d, i),
            s_n: z.clone(),
            s: z.clone(),
            trial: z,
        };
        b.linearise(chart, phi_d)?;
        Ok(b)
    }

    /// The report of a stop after `iterations` steps at the current residual.
    fn report(&self, stop: InnerStop, iterations: usize) -> InnerReport {
        inner_report(stop, iterations, self.r.as_slice(), self.rs)
    }

    /// The scaled Φ_d* (and Φ_i*) at φ_d, with the re-centred chart's correction
    /// ([`recentred_jacobian`]), and its factorisation. (E is evaluated again with Φ*,
    /// one fused evaluation of the model, and discarded.)
    fn linearise(&mut self, chart: &Chart, phi_d: &OVector<f64, M::D>) -> Result<(), RuntimeError> {
        if self.charted {
            undo_recentred_jacobian(&mut self.jd);
        }
        let rt = &mut self.r_t;
        evaluate_scaled(
            self.m,
            chart,
            phi_d,
            self.pi,
            rt,
            &mut self.jd,
            &mut self.ji,
        )?;
        scale_jd(self.m, &mut self.jd);
        if self.charted {
            recentred_jacobian(
                &mut self.jd,
                self.r.as_slice(),
                self.rs,
                self.vs,
                self.pi.as_slice(),
            );
        }
        self.lu = Lu::phi_d(self.jd.clone(), &self.dims, self.opts.factorisation);
        Ok(())
    }

    /// The Gauss-Newton (= Newton) step −J̃⁻¹ r̃ of the quadratic model (38), into
    /// `s_n`; whether it exists (no zero pivot, finite).
    fn newton_step(&mut self) -> bool {
        self.s_n.copy_from(&self.r);
        self.s_n.neg_mut();
        self.lu.zero_pivot().is_none() && {
            self.lu.solve_in_place(self.s_n.as_mut_slice());
            self.s_n.iter().all(|x| x.is_finite())
        }
    }

    /// Converged at the rounding level (with the Newton step of [`Branch::newton_step`]):
    /// the residual within `floor_tolerance` and the Newton correction at the rounding
    /// level of φ_d, or every row at its rounding floor ([`at_rounding_floor`]).
    fn at_rounding_level(&self, phi_d: &OVector<f64, M::D>) -> bool {
        if norm_inf(self.r.as_slice()) > self.opts.floor_tolerance {
            return false;
        }
        let xinf = scaled_inf(phi_d.as_slice(), self.vs);
        norm_inf(self.s_n.as_slice()) <= self.opts.step_tolerance * (1.0 + xinf)
            || at_rounding_floor(
                &self.jd,
                phi_d.as_slice(),
                self.vs,
                self.r.as_slice(),
                self.opts.residual_floor_factor,
            )
    }

    /// Powell's dogleg step within `radius` (eqs. 38–41) between the Newton step (if
    /// `newton_ok`) and the Cauchy point along −∇l_Q = −J̃ᵀ r̃ (eq. 40), into `s`; false
    /// when there is neither (a stall).
    fn dogleg(&mut self, radius: f64, newton_ok: bool) -> bool {
        let g = self.jd.tr_mul(&self.r);
        let gnorm = norm2(g.as_slice());
        let n_norm = if newton_ok {
            norm2(self.s_n.as_slice())
        } else {
            f64::INFINITY
        };
        let s = &mut self.s;
        if newton_ok && n_norm <= radius {
            s.copy_from(&self.s_n);
            return true;
        }
        if gnorm == 0.0 || !gnorm.is_finite() {
            if newton_ok {
                s.copy_from(&self.s_n);
                *s *= radius / n_norm;
            }
            return newton_ok;
        }
        let jg = &self.jd * &g;
        let jgn = norm2(jg.as_slice());
        let alpha = if jgn > 0.0 {
            (gnorm / jgn) * (gnorm / jgn)
        } else {
            f64::INFINITY
        };
        let c_norm = alpha * gnorm;
        s.copy_from(&g);
        if c_norm >= radius || (!newton_ok && !c_norm.is_finite()) {
            *s *= -radius / gnorm;
        } else if !newton_ok {
            *s *= -alpha;
        } else {
            // Dogleg: s = s_c + t (s_n − s_c) with ‖s‖ = radius, t ∈ [0, 1].
            *s *= -alpha;
            let dlt = &self.s_n - &*s;
            let a = dot(dlt.as_slice(), dlt.as_slice());
            let b = 2.0 * dot(s.as_slice(), dlt.as_slice());
            let c = c_norm * c_norm - radius * radius;
            let disc = sqrt((b * b - 4.0 * a * c).max(0.0));
            let t = if b > 0.0 {
                -2.0 * c / (b + disc)
            } else {
                (disc - b) / (2.0 * a)
            };
            s.axpy(t.clamp(0.0, 1.0), &dlt, 1.0);
        }
        true
    }

    /// Models with a rotation chart: the step shortened along its direction so that ω
    /// changes by at most [`InnerOptions::max_rotation_step`] (the model still decreases
    /// on the segment from 0 to s, so the predicted reduction stays positive).
    fn limit_rotation(&mut self) {
        if !self.charted {
            return;
        }
        let (vs, s) = (self.vs, &mut self.s);
        let dw = sqrt((3..6).map(|k| (vs[k] * s[k]) * (vs[k] * s[k])).sum::<f64>());
        if dw > self.opts.max_rotation_step {
            *s *= self.opts.max_rotation_step / dw;
        }
    }

    /// The predicted reduction ½‖r̃‖² − ½‖r̃ + J̃ s‖² of the quadratic model (39), and
    /// ‖r̃‖².
    fn predicted(&self) -> (f64, f64) {
        let mut lin = &self.jd * &self.s;
        lin += &self.r;
        let r2 = dot(self.r.as_slice(), self.r.as_slice());
        (0.5 * (r2 - dot(lin.as_slice(), lin.as_slice())), r2)
    }

    /// The trial point φ_d + S_v s and its scaled residual (into `trial`, `r_t`): the
    /// actual reduction from ‖r̃‖² = `r2` and ‖r̃_t‖_∞, or (−∞, ∞) where E is not finite
    /// there (rejected, never accepted).
    fn trial_point(&mut self, chart: &Chart, phi_d: &OVector<f64, M::D>, r2: f64) -> (f64, f64) {
        for k in 0..self.dims.n_d() {
            self.trial[k] = phi_d[k] + self.vs[k] * self.s[k];
        }
        if scaled_residual(self.m, chart, &self.trial, self.pi, &mut self.r_t).is_err() {
            return (f64::NEG_INFINITY, f64::INFINITY);
        }
        let r_t = self.r_t.as_slice();
        (0.5 * (r2 - dot(r_t, r_t)), norm_inf(r_t))
    }

    /// The trial accepted: φ_d and r̃ move there, the chart is re-centred (E evaluated
    /// again in the new chart, whose first rows change meaning) and, unless the
    /// residual is within the tolerance (`Ok(true)`: converged), linearised there.
    fn accept(
        &mut self,
        chart: &mut Chart,
        phi_d: &mut OVector<f64, M::D>,
        mut t_inf: f64,
    ) -> Result<bool, RuntimeError> {
        phi_d.copy_from(&self.trial);
        self.r.copy_from(&self.r_t);
        if self.charted && phi_d.as_slice()[3..6].iter().any(|&w| w != 0.0) {
            chart.recentre(&mut phi_d.as_mut_slice()[..6]);
            scaled_residual(self.m, chart, phi_d, self.pi, &mut self.r)?;
            t_inf = norm_inf(self.r.as_slice());
        }
        if t_inf <= self.opts.tolerance {
            return Ok(true);
        }
        self.linearise(chart, phi_d)?;
        Ok(false)
    }
}

/// One branch of E (the chart's active set fixed): the trust-region solve documented at
/// [`solve_equilibrium`] — the loop (stops: converged, iteration limit, stalled) over the
/// steps of [`Branch`].
fn solve_branch<M: GraspModel>(
    m: &M,
    point: &mut ModelPoint<M>,
    opts: &InnerOptions,
) -> Result<InnerReport, RuntimeError>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let dims = check_model(m)?;
    check_point(m, &dims, point)?;
    check_inner_options(opts)?;
    let Point {
        chart,
        phi_d,
        phi_i,
    } = point;
    if m.chart_len() > 0 && dims.n_u >= 6 {
        chart.recentre(&mut phi_d.as_mut_slice()[..6]);
    }
    let pi = &*phi_i;
    let mut r = OVector::<f64, M::D>::zeros_generic(m.dim_d(), U1);
    scaled_residual(m, chart, phi_d, pi, &mut r)?;
    if norm_inf(r.as_slice()) <= opts.tolerance {
        let rep = inner_report(InnerStop::Converged, 0, r.as_slice(), m.residual_scale());
        return Ok(rep);
    }
    let mut b = Branch::new(m, opts, dims, chart, phi_d, pi, r)?;
    let mut radius = opts.initial_radius;
    let mut iterations = 0;
    loop {
        let newton_ok = b.newton_step();
        // Newton correction at the rounding level: as converged as f64 allows.
        if newton_ok && b.at_rounding_level(phi_d) {
            return Ok(b.report(InnerStop::Converged, iterations));
        }
        if iterations >= opts.max_iter {
            return Ok(b.report(InnerStop::IterationLimit, iterations));
        }
        if !b.dogleg(radius, newton_ok) {
            return Ok(b.report(InnerStop::Stalled, iterations));
        }
        b.limit_rotation();
        let snorm = norm2(b.s.as_slice());
        let (pred, r2) = b.predicted();
        iterations += 1;
        let (ared, t_inf) = b.trial_point(chart, phi_d, r2);
        let ratio = if pred > 0.0 { ared / pred } else { -1.0 };
        radius = inner_radius(radius, ratio, snorm, opts.max_radius);
        if ared > 0.0 && (ratio > 1e-4 || t_inf <= opts.tolerance) {
            if b.accept(chart, phi_d, t_inf)? {
                return Ok(b.report(InnerStop::Converged, iterations));
            }
        } else {
            let xnorm = scaled_inf(phi_d.as_slice(), b.vs);
            if radius < opts.min_radius * (1.0 + xnorm) || pred <= 0.0 {
                return Ok(b.report(InnerStop::Stalled, iterations));
            }
        }
    }
}

/// The Jacobian of the iteration that re-centres the chart after every step, at ω = 0.
///
/// After a step δω the moment rows are evaluated in the re-centred chart, where they
/// are w + J_l(δω)⁻ᵀ g(δω) with g = ᵛG f the chart's generalized contact moment and
/// J_l = I + ½[δω]× + O(‖δω‖²) the chart's Jacobian (see [`crate::chart`]); their
/// derivative at δω = 0 is ∂g/∂ω − ½[g]×. The unscaled Φ_d* gets that correction on the
/// moment rows (3..6) and ω columns (3..6), with g = E − w from the unscaled residual
/// (`r` scaled by `rs`). This makes Newton's method quadratically convergent on the
/// equilibrium whose w is fixed in {A} (what re-centring solves); the tangent and C_g
/// use Φ_d* itself (the chart's generalized forces, a symmetric C_g).
///
/// `jd` is the scaled W_e^{1/2} Φ_d* S_v, so the correction is scaled the same way
/// (row r / `rs[r]`, column c × `vs[c]`).
fn recentred_jacobian<D: nalgebra::Dim>(
    jd: &mut OMatrix<f64, D, D>,
    r: &[f64],
    rs: &[f64],
    vs: &[f64],
    phi_i: &[f64],
) where
    nalgebra::DefaultAllocator: Allocator<D, D>,
{
    let g = [3, 4, 5].map(|k| r[k] * rs[k] - phi_i[k]);
    let gx = [[0.0, -g[2], g[1]], [g[2], 0.0, -g[0]], [-g[1], g[0], 0.0]];
    for (a, row) in gx.iter().enumerate() {
        for (b, x) in row.iter().enumerate() {
            jd[(3 + a, 3 + b)] -= 0.5 * x * vs[3 + b] / rs[3 + a];
        }
    }
}

/// Zeroes the block [`recentred_jacobian`] corrects, so that the next evaluation (which
/// writes only the model's structural non-zeros) starts from zeros there.
fn undo_recentred_jacobian<D: nalgebra::Dim>(jd: &mut OMatrix<f64, D, D>)
where
    nalgebra::DefaultAllocator: Allocator<D, D>,
{
    for a in 3..6 {
        for b in 3..6 {
            jd[(a, b)] = 0.0;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_models::Toy2;

    /// The inner radius rule: a quarter of the shorter of step and radius after a poor
    /// ratio, doubled (capped) after a good one on the boundary, else kept.
    #[test]
    fn inner_radius_by_hand() {
        assert_eq!(inner_radius(1.0, 0.1, 0.5, 1e4), 0.125);
        assert_eq!(inner_radius(1.0, 0.9, 0.995, 1e4), 2.0);
        assert_eq!(inner_radius(1.0, 0.9, 0.9, 1e4), 1.0);
        assert_eq!(inner_radius(1.0, 0.5, 1.0, 1e4), 1.0);
        assert_eq!(inner_radius(8e3, 0.9, 8e3, 1e4), 1e4);
    }

    /// The dogleg step: the Newton step inside a large radius, a step on the boundary
    /// of a smaller one, along −g (the Cauchy direction) for a radius below the Cauchy
    /// point, and the predicted reduction of each positive.
    #[test]
    fn dogleg_steps_by_radius() {
        let m: Toy2 = Toy2::default();
        let opts = InnerOptions::default();
        let mut phi_d = OVector::<f64, nalgebra::Const<16>>::zeros();
        m.initial_phi_d(&mut phi_d);
        let mut phi_i = OVector::<f64, nalgebra::Const<8>>::zeros();
        phi_i.as_mut_slice()[..6].copy_from_slice(&[1.0, -2.0, 300.0, 250.0, 350.0, 320.0]);
        let chart = Chart::NONE;
        let dims = m.dims();
        let mut r = OVector::<f64, nalgebra::Const<16>>::zeros();
        let pi = &phi_i;
        scaled_residual(&m, &chart, &phi_d, pi, &mut r).unwrap();
        let mut b = Branch::new(&m, &opts, dims, &chart, &phi_d, pi, r).unwrap();
        assert!(b.newton_step());
        let n_norm = norm2(b.s_n.as_slice());
        assert!(n_norm > 0.0);
        assert!(b.dogleg(2.0 * n_norm, true));
        assert_eq!(b.s, b.s_n);
        for radius in [0.5 * n_norm, 1e-6 * n_norm] {
            assert!(b.dogleg(radius, true));
            let sn = norm2(b.s.as_slice());
            assert!((sn - radius).abs() <= 1e-12 * radius, "{sn} vs {radius}");
            assert!(b.predicted().0 > 0.0);
        }
        // the shortest: −g scaled to the radius
        let g = b.jd.tr_mul(&b.r);
        let cos =
            -dot(b.s.as_slice(), g.as_slice()) / (norm2(b.s.as_slice()) * norm2(g.as_slice()));
        assert!((cos - 1.0).abs() < 1e-12, "{cos}");
    }
}
