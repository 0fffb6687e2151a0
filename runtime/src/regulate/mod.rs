//! The outer loop of Algorithm 1: move the joint stiffness k_q and/or the synergy
//! references σ until the grasp compliance C_g reaches a target (eq. 42), optionally
//! steering the configuration too (eq. 52). Requires the `alloc` feature (implied by
//! `std`); `no_std` firmware needs a global allocator for [`RegulateWorkspace::new`], not
//! for [`RegulateWorkspace::run`].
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
//! Every trial point is re-equilibrated (inner loop, [`crate::solve_equilibrium`]) from the
//! tangent predictor δφ_d = −Φ_i δφ_i (eq. 34), then from the current φ_d; a trial
//! whose inner solve fails (or whose Φ_d* is singular) is rejected and shrinks the
//! radius.
//!
//! The Jacobian of C_g with respect to p_k is exact ([`crate::compliance_derivative`]:
//! dΦ_i/dp_k = Φ_d*⁻¹ (DΦ_i*[t_k] − DΦ_d*[t_k] Φ_i) along the tangent
//! t_k = (−Φ_i e_k, e_k), eqs. 33, 34, 36, with DΦ*[t_k] from
//! [`crate::GraspModel::jacobians_directional`]; finite differences of Φ* only for a model
//! without it); that of the configuration term is dφ_d/dp_k = −Φ_i e_k (eq. 34).

//!
//! The module is split by role (after OpEn's cache / engine / optimizer): the
//! [`RegulateWorkspace`] (`workspace`, the cache) holds every buffer, allocated once, so
//! that [`RegulateWorkspace::run`] makes no heap allocation for a compiled model;
//! `engine` runs one step of the iteration at a time (evaluation of a point, the
//! stationarity and active set, the model step, the trial point, the constraints kept,
//! the reduction ratio, the acceptance), on `step`'s linear algebra (the LM, box-aware and
//! constrained steps on the workspace's buffers, with the SVD of `crate::dense`);
//! `driver` is the optimizer: the loop, its stops, its history ([`IterationRecord`]) and
//! the owned report of the [`regulate`] convenience.

mod driver;
mod engine;
mod metric;
mod step;
mod task;
mod workspace;

pub use metric::{Metric, spd_distance};
pub use step::{InequalityScratch, inequality_step};
pub use task::{REPEATED_GAP, TaskAxis, TaskKind, TaskTerm, eig2, plane_basis};

pub use driver::{
    IterationRecord, IterationView, OuterStop, RegulateReport, RegulateSummary, constraint_name,
    regulate,
};
pub use workspace::{
    ConstraintId, ContactConstraint, HISTORY_BUDGET_BYTES, MAX_ITER_LIMIT, RegulateWorkspace,
    max_iter_limit,
};

use alloc::vec::Vec;

use crate::equilibrium::InnerOptions;
use crate::tangent::TangentOptions;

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

/// What the target of [`regulate`] states (docs/design.md, "Targets a task states").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TargetForm {
    /// The grasp compliance C_g (eq. 36): r = W_c^{1/2} vec(C_des − C_g), eq. (42).
    #[default]
    Compliance,
    /// The grasp stiffness K_g = C_g⁻¹: r = W_c^{1/2} vec(K_des − K_g), with
    /// ∂K_g/∂p = −K_g (∂C_g/∂p) K_g.
    Stiffness,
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
    /// when the loop stops at a stationary point (or stalls) whose relative compliance
    /// residual is ≤ `accept_tol` (configuration within `config_tol`, contact
    /// constraints holding), the stop counts as [`OuterStop::Converged`]. Unlike `tol`
    /// it does not stop the loop early, so the answer is the closest state, not the
    /// first one within the tolerance; for the same reason a stop at `max_iter` stays
    /// [`OuterStop::IterationLimit`] (the loop was still moving towards a closer state,
    /// so its last state is not the answer `accept_tol` describes). 0 (the default):
    /// only `tol` counts.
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
    /// ([`crate::GraspModel::u_is_angle`]) and 1 for lengths: C entries in comparable units
    /// (mm/N) and a relative objective.
    ///
    /// The paper's Sec. VI results correspond to W_c = I on the raw entries
    /// (`Some(vec![1.0; n_u * n_u])`): on the 2-RRR gripper that reproduces (47) (k_q on
    /// the bounds [200, 200, 400, 200, 200, 400]) and (48), whereas the default weights,
    /// which count C_θθ in mm/N (×L²), give a different — in that metric better —
    /// compromise for unreachable targets. Reachable targets give the same answer.
    pub compliance_weights: Option<Vec<f64>>,
    /// A general W_c = RᵀR through its factor R (n_u² × n_u², column-major, over vec(C)):
    /// the compliance residual is R vec(X_des − X). Takes the place of
    /// `compliance_weights` when given (a diagonal W_c is R = diag(√w)).
    pub compliance_weight_factor: Option<Vec<f64>>,
    /// In the underdetermined case, correct each step for the residual's curvature
    /// before its trial (geodesic acceleration; docs/design.md, "Algorithm 1"): the
    /// default. `false`: the plain step is tried, and a trial the model misses gets its
    /// second-order correction afterwards (one more trial point), as before the
    /// prediction.
    pub curvature: bool,
    /// Options of the inner loop at every trial point.
    pub inner: InnerOptions,
    /// Options of the canonical form (singularity threshold).
    pub tangent: TangentOptions,
    /// Whether the target (and the residual) is C_g or K_g; the default is the paper's
    /// C_g.
    pub target_form: TargetForm,
    /// The distance minimised (docs/design.md, "Distances on SPD compliances"): the
    /// paper's weighted Frobenius distance (the default; `compliance_weights` and
    /// `compliance_weight_factor` weigh it), or a distance on SPD matrices, which takes
    /// no weights, needs a full symmetric positive-definite target in the compliance
    /// form, and treats a trial point whose C_g is not positive definite as a failed one
    /// (the start's is an error). `tol` is then on the distance itself.
    pub metric: Metric,
    /// Regulate among physically valid grasps only (docs/design.md, "Regulation among valid
    /// grasps"): every contact of [`crate::GraspModel::contact`] pushes with f_n ≥ f_min, stays
    /// inside its exact friction cone where μ is declared (and its torsional limit), and
    /// the equilibrium is stable. `false` (the default) is the paper's unconstrained
    /// Algorithm 1.
    pub contact_constraints: bool,
    /// Directional terms of a task (docs/design.md, "Directions and bounds"), in C_g's
    /// coordinates: each equality adds its relative residual (value − V)/V to r (after
    /// the compliance entries, before the configuration terms; weight 1/V², so a 1 %
    /// miss costs as much as a 1 % compliance error with the default W_c), each bound
    /// is a constraint g ≥ 0 held by the same active-set machinery as the contact
    /// constraints (the contact constraints themselves only with
    /// `contact_constraints`). Compliance form only.
    pub task: Vec<TaskTerm>,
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
            curvature: true,
            compliance_weights: None,
            compliance_weight_factor: None,
            inner: InnerOptions::default(),
            tangent: TangentOptions::default(),
            target_form: TargetForm::Compliance,
            metric: Metric::Frobenius,
            contact_constraints: false,
            task: Vec::new(),
        }
    }
}
