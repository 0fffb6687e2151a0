//! The regulation's workspace (cache): every buffer the outer loop needs, allocated once
//! from the model's dimensions, the options and the number of configuration terms, so
//! that [`RegulateWorkspace::run`] makes no heap allocation for a model with `Const`
//! dimensions (a compiled model), with or without contact constraints (their values,
//! gradients and the stability test run on buffers reserved here too).

use alloc::vec;
use alloc::vec::Vec;
use nalgebra::{DefaultAllocator, OMatrix, OVector};

use super::driver::{IterationView, RegulateSummary, StoredRecord};
use super::step::Scratch;
use super::{ConfigEntry, RegulateOptions, Vary};
use crate::chart::Chart;
use crate::errors::RuntimeError;
use crate::eval::check_model;
use crate::linalg::{Lu, sqrt};
use crate::model::{Dims, GraspModel, ModelAllocator};
use crate::point::{ModelPoint, Point};
use crate::shift::Shift;
use crate::tangent::{Factored, Tangent};
use crate::validity::{
    ConstraintKind, Constraints, FORCE_TOLERANCE, ROWS_PER_CONTACT, StabilityScratch,
};

/// What a contact constraint of the regulation bounds (see
/// [`RegulateOptions::contact_constraints`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ContactConstraint {
    /// The contact pushes: f_n ≥ f_min.
    Pushing,
    /// Inside the friction cone: |f_t| ≤ μ f_n.
    Cone,
    /// Inside the torsional limit (soft contacts): |m_n| ≤ μ_t f_n.
    Torsion,
    /// A bound of the task ([`RegulateOptions::task`]); [`ConstraintId::contact`] is then
    /// the term's index in the task.
    Task,
}

impl From<ConstraintKind> for ContactConstraint {
    fn from(k: ConstraintKind) -> Self {
        match k {
            ConstraintKind::Pushing => ContactConstraint::Pushing,
            ConstraintKind::Cone => ContactConstraint::Cone,
            ConstraintKind::Torsion => ContactConstraint::Torsion,
            ConstraintKind::Task => ContactConstraint::Task,
        }
    }
}

/// One contact constraint: the contact (index of [`GraspModel::contact`]) and what it
/// bounds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ConstraintId {
    /// Index of the contact.
    pub contact: usize,
    /// The constraint.
    pub kind: ContactConstraint,
}

/// The state at an equilibrium point (one slot of the workspace).
pub(crate) struct State<M: GraspModel>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    /// The state's chart, φ_d and φ_i.
    pub(crate) point: ModelPoint<M>,
    pub(crate) t: Tangent<M::D, M::I>,
    pub(crate) f: Factored<M::D>,
    pub(crate) c: OMatrix<f64, M::U, M::U>,
    /// The regulated matrix: C_g, or K_g = C_g⁻¹ ([`super::TargetForm`]).
    pub(crate) x: OMatrix<f64, M::U, M::U>,
    /// The residual r of eq. (52) (capacity for every configuration term).
    pub(crate) r: Vec<f64>,
    pub(crate) obj: f64,
    /// Contact constraints g ≥ 0 (N) with ∂g/∂p̃ over all parameters (empty without
    /// them).
    pub(crate) cons: Constraints,
    /// Stable equilibrium (true without contact constraints).
    pub(crate) stable: bool,
}

impl<M: GraspModel> State<M>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    /// An empty slot (zeros) with room for `n_res` residual entries and `n_cons`
    /// contact constraints over `n_p` parameters.
    pub(crate) fn empty(m: &M, n_res: usize, n_cons: usize, n_p: usize) -> Self {
        let (d, i, u) = (m.dim_d(), m.dim_i(), m.dim_u());
        State {
            point: Point::new(
                Chart::NONE,
                OVector::zeros_generic(d, nalgebra::U1),
                OVector::zeros_generic(i, nalgebra::U1),
            ),
            t: Tangent {
                phi_i: OMatrix::zeros_generic(d, i),
                rcond: 0.0,
                factorisation: crate::linalg::Factorisation::default(),
            },
            f: Factored {
                lu: Lu::new(OMatrix::zeros_generic(d, d)),
                shift: Shift::IDENTITY,
            },
            c: OMatrix::zeros_generic(u, u),
            x: OMatrix::zeros_generic(u, u),
            r: Vec::with_capacity(n_res),
            obj: f64::NAN,
            cons: Constraints::with_capacity(n_cons, n_p),
            stable: true,
        }
    }

    /// Largest violation of the contact constraints, N; +∞ when unstable.
    pub(crate) fn violation(&self) -> f64 {
        if !self.stable {
            return f64::INFINITY;
        }
        self.cons
            .values()
            .iter()
            .fold(0.0_f64, |a, g| a.max(-g - FORCE_TOLERANCE))
            .max(0.0)
    }
}

/// The problem data of one run: parameters, bounds, scales, weights and targets.
#[derive(Debug, Clone)]
pub(crate) struct ProblemData {
    pub(crate) dims: Dims,
    pub(crate) vary: Vary,
    pub(crate) opts: RegulateOptions,
    /// Regulated entries of φ_i.
    pub(crate) params: Vec<usize>,
    pub(crate) lo: Vec<f64>,
    pub(crate) hi: Vec<f64>,
    pub(crate) scale: Vec<f64>,
    /// vec(C_des), column-major.
    pub(crate) target: Vec<f64>,
    /// √W_c over vec(C), column-major.
    pub(crate) sqrt_wc: Vec<f64>,
    /// R of a general W_c = RᵀR (n_u² × n_u², column-major); empty for a diagonal W_c.
    pub(crate) factor: Vec<f64>,
    /// ‖W_c^{1/2} vec(C_des)‖.
    pub(crate) target_norm: f64,
    /// ‖vec(C_des)‖ (unweighted).
    pub(crate) target_norm_raw: f64,
    /// A and L of a non-Frobenius metric (r = vec(log(A C A) − L)).
    pub(crate) metric: Option<super::metric::MetricData>,
    /// (index, desired, √weight) of the configuration terms.
    pub(crate) cfg: Vec<(usize, f64, f64)>,
    /// Room for configuration terms.
    pub(crate) cfg_capacity: usize,
    /// Equality terms of the task (residual entries after the compliance's).
    pub(crate) n_eq: usize,
    /// Bound terms of the task (constraint rows).
    pub(crate) n_bounds: usize,
}

impl ProblemData {
    /// Residual entries: n_u² compliance entries, the task's equalities and the
    /// configuration terms.
    pub(crate) fn n_res(&self) -> usize {
        self.dims.n_u * self.dims.n_u + self.n_eq + self.cfg.len()
    }

    /// Whether the loop keeps constraints: the contact constraints, or a task's bounds.
    pub(crate) fn constrained(&self) -> bool {
        self.opts.contact_constraints || self.n_bounds > 0
    }

    /// The task's terms checked against n_u: coordinates in range, a direction or
    /// normal finite and non-zero of the block's size (a plane in a 3×3 block), V finite
    /// and > 0, and the compliance form with the Frobenius distance.
    fn check_task(&self, n_u: usize) -> Result<(), RuntimeError> {
        for (index, t) in self.opts.task.iter().enumerate() {
            let bad = |what| Err(RuntimeError::InvalidTarget { what, index });
            let k = t.block_len;
            if !(1..=3).contains(&k) || t.coordinates().iter().any(|&i| i >= n_u) {
                return bad("task term: block coordinates out of range");
            }
            let (v, plane) = match t.axis {
                super::TaskAxis::Direction(d) => (d, false),
                super::TaskAxis::PlaneNormal(n) => (n, true),
            };
            if plane && k != 3 {
                return bad("task term: a plane bound needs a 3×3 block");
            }
            let len2: f64 = v.iter().map(|x| x * x).sum();
            if !(len2.is_finite() && len2 > 0.0) || v[k..].iter().any(|&x| x != 0.0) {
                return bad(
                    "task term: the direction must be finite, non-zero and of the block's size",
                );
            }
            let value = t.kind.value();
            if !(value.is_finite() && value > 0.0) {
                return bad("task term: the compliance value must be finite and > 0");
            }
        }
        if !self.opts.task.is_empty()
            && (self.opts.target_form != super::TargetForm::Compliance
                || self.opts.metric != super::Metric::Frobenius)
        {
            return Err(RuntimeError::InvalidOption {
                what: "a task takes the compliance form and the frobenius metric",
            });
        }
        Ok(())
    }

    /// Validates the inputs of one run and fills the problem data (within the
    /// capacities reserved by [`RegulateWorkspace::new`]: no allocation): the sizes and
    /// options, the parameters with their bounds and scales, the weights and the
    /// configuration terms (in this order of the errors).
    pub(crate) fn set<M: GraspModel>(
        &mut self,
        m: &M,
        phi_d0: &[f64],
        phi_i0: &[f64],
        target: &[f64],
        config: &[ConfigEntry],
    ) -> Result<(), RuntimeError> {
        let dims = check_model(m)?;
        self.check_inputs(m, &dims, phi_i0, target)?;
        self.check_task(dims.n_u)?;
        self.set_parameters(m, &dims, phi_i0)?;
        self.set_weights(m, target)?;
        self.set_config(m, &dims, config)?;
        mismatch("phi_d0", dims.n_d(), phi_d0.len())
    }

    /// The sizes of the model (against the workspace's), of φ_i0 and the target, a
    /// finite target and usable options.
    fn check_inputs<M: GraspModel>(
        &self,
        m: &M,
        dims: &Dims,
        phi_i0: &[f64],
        target: &[f64],
    ) -> Result<(), RuntimeError> {
        let (n_u, n_q, n_s) = (dims.n_u, dims.n_q, dims.n_s);
        mismatch("n_u (of the workspace's model)", self.dims.n_u, n_u)?;
        mismatch("n_c (of the workspace's model)", self.dims.n_c, dims.n_c)?;
        mismatch("n_q (of the workspace's model)", self.dims.n_q, n_q)?;
        mismatch("n_s (of the workspace's model)", self.dims.n_s, n_s)?;
        mismatch("phi_i0", dims.n_i(), phi_i0.len())?;
        mismatch(
            "target entries (n_u², column-major)",
            n_u * n_u,
            target.len(),
        )?;
        mismatch("kq_min", n_q, m.kq_min().len())?;
        mismatch("kq_max", n_q, m.kq_max().len())?;
        mismatch("u_is_angle", n_u, m.u_is_angle().len())?;
        if let Some(index) = target.iter().position(|x| !x.is_finite()) {
            return Err(RuntimeError::InvalidTarget {
                what: "non-finite compliance entry",
                index,
            });
        }
        let opts = &self.opts;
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
        Ok(())
    }

    /// The regulated entries of φ_i ([`Vary`]) with their bounds and scales (k_q by
    /// its bound range, σ by 1 rad), and φ_i0 inside them.
    fn set_parameters<M: GraspModel>(
        &mut self,
        m: &M,
        dims: &Dims,
        phi_i0: &[f64],
    ) -> Result<(), RuntimeError> {
        let (n_q, n_s) = (dims.n_q, dims.n_s);
        let io = dims.i_offsets();
        self.params.clear();
        self.lo.clear();
        self.hi.clear();
        self.scale.clear();
        if matches!(self.vary, Vary::Kq | Vary::Both) {
            for k in 0..n_q {
                let (a, b) = (m.kq_min()[k], m.kq_max()[k]);
                if !(a.is_finite() && b.is_finite() && a > 0.0 && a <= b) {
                    return Err(RuntimeError::InvalidModel {
                        what: "stiffness bounds need 0 < kq_min <= kq_max, finite",
                        index: k,
                    });
                }
                self.params.push(io[1] + k);
                self.lo.push(a);
                self.hi.push(b);
                self.scale.push(if b > a { b - a } else { b.max(1.0) });
            }
        }
        if matches!(self.vary, Vary::Sigma | Vary::Both) {
            let bounds = m.sigma_bounds();
            if let Some((a, b)) = bounds {
                mismatch("sigma_min", n_s, a.len())?;
                mismatch("sigma_max", n_s, b.len())?;
            }
            for k in 0..n_s {
                let (a, b) =
                    bounds.map_or((f64::NEG_INFINITY, f64::INFINITY), |(a, b)| (a[k], b[k]));
                if a.is_nan() || b.is_nan() || a > b {
                    return Err(RuntimeError::InvalidModel {
                        what: "synergy bounds need sigma_min <= sigma_max",
                        index: k,
                    });
                }
                self.params.push(io[2] + k);
                self.lo.push(a);
                self.hi.push(b);
                self.scale.push(1.0);
            }
        }
        for (c, &pk) in self.params.iter().enumerate() {
            let v = phi_i0[pk];
            if !(v >= self.lo[c] && v <= self.hi[c]) {
                return Err(RuntimeError::OutOfBounds {
                    index: pk,
                    value: v,
                    lower: self.lo[c],
                    upper: self.hi[c],
                });
            }
        }

        Ok(())
    }

    /// vec(C_des), √W_c (given, or the default scaling of
    /// [`RegulateOptions::compliance_weights`]) and the target's norms.
    fn set_weights<M: GraspModel>(&mut self, m: &M, target: &[f64]) -> Result<(), RuntimeError> {
        let n_u = m.dims().n_u;
        let opts = &self.opts;
        let n2 = n_u * n_u;
        self.target.clear();
        self.target.extend_from_slice(target);
        self.sqrt_wc.clear();
        match &opts.compliance_weights {
            Some(w) => {
                mismatch("compliance_weights", n2, w.len())?;
                if let Some(index) = w.iter().position(|x| !(x.is_finite() && *x >= 0.0)) {
                    return Err(RuntimeError::InvalidTarget {
                        what: "compliance weights must be finite and >= 0",
                        index,
                    });
                }
                self.sqrt_wc.extend(w.iter().map(|&x| sqrt(x)));
            }
            None => {
                let s = |i: usize| {
                    if m.u_is_angle()[i] {
                        m.residual_scale()[i]
                    } else {
                        1.0
                    }
                };
                let mut nrm = 0.0;
                for j in 0..n_u {
                    for i in 0..n_u {
                        let e = s(i) * s(j) * target[i + j * n_u];
                        nrm += e * e;
                    }
                }
                let nrm = sqrt(nrm);
                self.sqrt_wc
                    .extend((0..n2).map(|k| s(k % n_u) * s(k / n_u) / nrm));
            }
        }
        self.factor.clear();
        if let Some(r) = &opts.compliance_weight_factor {
            mismatch("compliance_weight_factor", n2 * n2, r.len())?;
            if let Some(index) = r.iter().position(|x| !x.is_finite()) {
                return Err(RuntimeError::InvalidTarget {
                    what: "the compliance weight factor must be finite",
                    index,
                });
            }
            self.factor.extend_from_slice(r);
        }
        self.target_norm = sqrt(
            (0..n2)
                .map(|k| {
                    let e = self.weighted(k, |l| target[l]);
                    e * e
                })
                .sum::<f64>(),
        );
        self.target_norm_raw = sqrt(target.iter().map(|x| x * x).sum::<f64>());
        self.metric = None;
        if opts.metric != super::Metric::Frobenius {
            if n_u > super::metric::MAX_N {
                return Err(RuntimeError::InvalidOption {
                    what: "a metric on SPD compliances takes at most 6 coordinates of u",
                });
            }
            if opts.target_form != super::TargetForm::Compliance {
                return Err(RuntimeError::InvalidOption {
                    what: "a metric on SPD compliances takes the target as a compliance (both are unchanged by inverting C_g and C_des)",
                });
            }
            self.metric = Some(
                super::metric::MetricData::new(opts.metric, target, n_u).ok_or(
                    RuntimeError::InvalidTarget {
                        what: "the target is not symmetric positive definite, which a metric on SPD compliances needs",
                        index: 0,
                    },
                )?,
            );
            // the distance is already relative (dimensionless)
            self.target_norm = 1.0;
        }
        if !opts.task.is_empty() && self.target_norm_raw == 0.0 && self.metric.is_none() {
            // a task alone: no compliance term (its entries weigh nothing)
            self.sqrt_wc.fill(0.0);
            self.factor.clear();
            self.target_norm = 0.0;
            return Ok(());
        }
        if !(self.target_norm > 0.0 && self.target_norm.is_finite()) {
            return Err(RuntimeError::InvalidTarget {
                what: "the (weighted) target compliance is zero",
                index: 0,
            });
        }
        Ok(())
    }

    /// Entry `k` of W_c^{1/2} vec(X) for the matrix X whose vec entries `x` gives: √w_k
    /// x_k for a diagonal W_c, (R vec X)_k for a general one.
    #[inline]
    pub(crate) fn weighted(&self, k: usize, x: impl Fn(usize) -> f64) -> f64 {
        if self.factor.is_empty() {
            self.sqrt_wc[k] * x(k)
        } else {
            let n2 = self.target.len();
            (0..n2).map(|l| self.factor[k + l * n2] * x(l)).sum()
        }
    }

    /// The configuration terms (eq. 52): (index, desired, √weight), checked.
    fn set_config<M: GraspModel>(
        &mut self,
        m: &M,
        dims: &Dims,
        config: &[ConfigEntry],
    ) -> Result<(), RuntimeError> {
        let n_u = dims.n_u;
        if config.len() > self.cfg_capacity {
            return Err(RuntimeError::InvalidOption {
                what: "more configuration entries than the regulation workspace was built for",
            });
        }
        self.cfg.clear();
        for (e, en) in config.iter().enumerate() {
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
            self.cfg.push((en.index, en.desired, sqrt(en.weight)));
        }
        Ok(())
    }
}

/// `Ok` when `found == expected`, else the [`RuntimeError::DimensionMismatch`] of `what`.
pub(crate) fn mismatch(
    what: &'static str,
    expected: usize,
    found: usize,
) -> Result<(), RuntimeError> {
    if expected == found {
        Ok(())
    } else {
        Err(RuntimeError::DimensionMismatch {
            what,
            expected,
            found,
        })
    }
}

/// The history: one record per outer iteration, in fixed-stride flat buffers
/// (capacity: `max_iter + 1` records, the most the loop makes; reserved, not filled, so
/// a large `max_iter` costs memory only for the records a run writes).
#[derive(Debug, Clone)]
pub(crate) struct History {
    pub(crate) records: Vec<StoredRecord>,
    /// φ_i indices of the parameters on a bound, stride n_p.
    pub(crate) bounds: Vec<usize>,
    /// Active constraints, stride `n_cons`.
    pub(crate) constraints: Vec<ConstraintId>,
    /// k_q (stride n_q) and σ (stride n_s).
    pub(crate) kq: Vec<f64>,
    pub(crate) sigma: Vec<f64>,
    pub(crate) np: usize,
    pub(crate) n_cons: usize,
    pub(crate) n_q: usize,
    pub(crate) n_s: usize,
    pub(crate) capacity: usize,
}

impl History {
    /// Forgets the records (keeps the room).
    pub(crate) fn clear(&mut self) {
        self.records.clear();
        self.bounds.clear();
        self.constraints.clear();
        self.kq.clear();
        self.sigma.clear();
    }

    /// Appends one record (within the reserved room: no allocation; ignored when full,
    /// which the loop's iteration limit rules out): its scalars (the lengths of its
    /// lists are set here), the φ_i indices of the parameters on a bound (at most n_p),
    /// the active constraints (at most `n_cons`), k_q and σ.
    pub(crate) fn push(
        &mut self,
        record: StoredRecord,
        bounds: impl Iterator<Item = usize>,
        constraints: impl Iterator<Item = ConstraintId>,
        kq: &[f64],
        sigma: &[f64],
    ) {
        if self.records.len() >= self.capacity {
            return;
        }
        let (b0, c0) = (self.bounds.len(), self.constraints.len());
        self.bounds.extend(bounds.take(self.np));
        let n_bounds = self.bounds.len() - b0;
        self.bounds.resize(b0 + self.np, 0);
        self.constraints.extend(constraints.take(self.n_cons));
        let n_constraints = self.constraints.len() - c0;
        let pad = ConstraintId {
            contact: 0,
            kind: ContactConstraint::Pushing,
        };
        self.constraints.resize(c0 + self.n_cons, pad);
        self.kq.extend_from_slice(&kq[..self.n_q]);
        self.sigma.extend_from_slice(&sigma[..self.n_s]);
        self.records.push(StoredRecord {
            active_bounds: n_bounds,
            active_constraints: n_constraints,
            ..record
        });
    }
}

/// The most outer iterations [`max_iter_limit`] ever allows: 500 times the default of
/// 200 and over 100 times the longest regulation seen converging (745 iterations). Each
/// iteration solves at least one equilibrium (≈ 10 µs on the smallest shipped model, ms on
/// the largest), so a run this long takes minutes to hours: a larger limit only delays
/// an answer the loop's own stops (stationary, stalled) give far earlier.
pub const MAX_ITER_LIMIT: usize = 100_000;

/// The most memory the history of one regulation may reserve, bytes (256 MiB): its room
/// for `max_iter + 1` records is reserved up front (no allocation in the loop), so this
/// bounds what a large `max_iter` asks of the allocator, whether or not the run fills it.
pub const HISTORY_BUDGET_BYTES: usize = 256 << 20;

/// Bytes of one history record for `m` regulated by `vary`, with or without the contact
/// constraints (the strides of [`History`]).
fn record_bytes<M: GraspModel>(m: &M, vary: Vary, contact_constraints: bool) -> usize {
    let d = m.dims();
    let np = match vary {
        Vary::Kq => d.n_q,
        Vary::Sigma => d.n_s,
        Vary::Both => d.n_q + d.n_s,
    };
    let n_cons = if contact_constraints {
        3 * m.n_contacts()
    } else {
        0
    };
    core::mem::size_of::<StoredRecord>()
        + np * core::mem::size_of::<usize>()
        + n_cons * core::mem::size_of::<ConstraintId>()
        + (d.n_q + d.n_s) * core::mem::size_of::<f64>()
}

/// The largest `max_iter` the regulation of `m` by `vary` accepts: [`MAX_ITER_LIMIT`],
/// or fewer where `max_iter + 1` history records would exceed [`HISTORY_BUDGET_BYTES`]
/// (a model with many joints or contacts). A front end checks its option against this
/// before regulating (the workspace itself only refuses a history it cannot reserve).
pub fn max_iter_limit<M: GraspModel>(m: &M, vary: Vary, contact_constraints: bool) -> usize {
    let per = record_bytes(m, vary, contact_constraints).max(1);
    (HISTORY_BUDGET_BYTES / per)
        .saturating_sub(1)
        .min(MAX_ITER_LIMIT)
}

/// An empty vector with room for `n` entries, or the options reported as unusable (a
/// `max_iter` too large for its history to fit in memory).
fn reserved<T>(n: usize) -> Result<Vec<T>, RuntimeError> {
    let mut v = Vec::new();
    v.try_reserve_exact(n)
        .map_err(|_| RuntimeError::InvalidOption {
            what: "RegulateOptions: max_iter too large to preallocate the regulation's history",
        })?;
    Ok(v)
}

impl History {
    fn new(
        capacity: usize,
        np: usize,
        n_cons: usize,
        n_q: usize,
        n_s: usize,
    ) -> Result<Self, RuntimeError> {
        let times = |s: usize| {
            capacity.checked_mul(s).ok_or(RuntimeError::InvalidOption {
                what: "RegulateOptions: max_iter too large to preallocate the regulation's history",
            })
        };
        Ok(History {
            records: reserved(capacity)?,
            bounds: reserved(times(np)?)?,
            constraints: reserved(times(n_cons)?)?,
            kq: reserved(times(n_q)?)?,
            sigma: reserved(times(n_s)?)?,
            np,
            n_cons,
            n_q,
            n_s,
            capacity,
        })
    }
}

/// The preallocated workspace of the regulation (OpEn-style cache): the problem data,
/// three state slots (current, trial, second-order correction), the outer Jacobian, the
/// step buffers and the history, all sized once by [`RegulateWorkspace::new`].
/// [`RegulateWorkspace::run`] then runs Algorithm 1 without a heap allocation for a
/// model with `Const` dimensions (contact constraints on or off); the answer stays in the
/// workspace (accessors below) until the next run, and
/// [`RegulateWorkspace::report`] turns it into an owned [`super::RegulateReport`].
///
/// ```no_run
/// # fn demo<M: graspc_runtime::GraspModel>(m: &M, phi_d0: &[f64], phi_i0: &[f64], target: &[f64])
/// # where nalgebra::DefaultAllocator: graspc_runtime::ModelAllocator<M::D, M::I, M::U>,
/// # {
/// use graspc_runtime::regulate::{RegulateOptions, RegulateWorkspace, Vary};
/// use graspc_runtime::{Chart, Point};
/// let start = Point::from_slices(m, Chart::initial(m), phi_d0, phi_i0).unwrap();
/// let mut ws = RegulateWorkspace::new(m, Vary::Kq, 0, &RegulateOptions::default()).unwrap();
/// // no allocation from here on (compiled models)
/// let out = ws.run(m, &start, target, &[]).unwrap();
/// let kq = ws.phi_i(); // the regulated φ_i
/// # let _ = (out, kq);
/// # }
/// ```
pub struct RegulateWorkspace<M: GraspModel>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    pub(crate) data: ProblemData,
    pub(crate) states: [State<M>; 3],
    /// Slot of the returned state after a run.
    pub(crate) best: usize,
    pub(crate) buf: Buffers,
    pub(crate) eval: EvalScratch,
    pub(crate) hist: History,
    /// The returned state's parameters on a bound and binding constraints.
    pub(crate) active_bounds: Vec<usize>,
    pub(crate) binding: Vec<ConstraintId>,
    /// The last run's outcome (`None` before the first run).
    pub(crate) summary: Option<RegulateSummary>,
}

/// The buffers of the evaluation of a trial point's contact constraints and stability.
pub(crate) struct EvalScratch {
    /// δf per scaled parameter (eq. 34), column p at `p * n_c..(p + 1) * n_c`.
    pub(crate) df: Vec<f64>,
    /// The stability test's buffers.
    pub(crate) stab: StabilityScratch,
    /// dC_g/dp per parameter (n_u² each, column-major) for a task's bounds.
    pub(crate) dc: Vec<f64>,
}

/// The outer loop's vectors and matrices (column-major, n_res rows).
pub(crate) struct Buffers {
    /// ∂r/∂p̃ (n_res × n_p).
    pub(crate) jac: Vec<f64>,
    /// Its free columns.
    pub(crate) jf: Vec<f64>,
    /// Gradient Jᵀr, its projection for stationarity, the free-part gradient.
    pub(crate) g: Vec<f64>,
    pub(crate) gp: Vec<f64>,
    pub(crate) gf: Vec<f64>,
    pub(crate) fixed: Vec<bool>,
    pub(crate) free: Vec<usize>,
    pub(crate) free_now: Vec<usize>,
    pub(crate) room: Vec<(f64, f64)>,
    /// Active contact constraints (indices into the state's constraints).
    pub(crate) act: Vec<usize>,
    /// LM step on the free parameters, and steps in full coordinates: LM, Cauchy,
    /// box-aware, the candidate, the best, the correction.
    pub(crate) s_lm: Vec<f64>,
    pub(crate) s_full: Vec<f64>,
    pub(crate) s_c: Vec<f64>,
    pub(crate) s_box: Vec<f64>,
    pub(crate) cand: Vec<f64>,
    pub(crate) best: Vec<f64>,
    pub(crate) s2: Vec<f64>,
    /// n_res vectors: J g, the model's linearisation, the second-order miss.
    pub(crate) jg: Vec<f64>,
    pub(crate) lin: Vec<f64>,
    pub(crate) miss: Vec<f64>,
    /// The predicted second-order term ½ r''[s, s] of the step (n_res; zeros when the
    /// step is not corrected for it), and the residuals at the two points of its
    /// second difference.
    pub(crate) curv: Vec<f64>,
    pub(crate) r_plus: Vec<f64>,
    pub(crate) r_minus: Vec<f64>,
    /// The constraints' values and rows (n_cons × n_free).
    pub(crate) gv: Vec<f64>,
    pub(crate) gm: Vec<f64>,
    pub(crate) scratch: Scratch,
}

impl Buffers {
    /// The buffers for `n_res` residual entries, `np` parameters and `n_cons` contact
    /// constraints.
    fn new(n_res: usize, np: usize, n_cons: usize) -> Self {
        let v = |n: usize| vec![0.0; n];
        Buffers {
            jac: v(n_res * np),
            jf: v(n_res * np),
            g: v(np),
            gp: v(np),
            gf: v(np),
            fixed: vec![false; np],
            free: Vec::with_capacity(np),
            free_now: Vec::with_capacity(np),
            room: vec![(0.0, 0.0); np],
            act: Vec::with_capacity(n_cons),
            s_lm: v(np),
            s_full: v(np),
            s_c: v(np),
            s_box: v(np),
            cand: v(np),
            best: v(np),
            s2: v(np),
            jg: v(n_res),
            lin: v(n_res),
            miss: v(n_res),
            curv: v(n_res),
            r_plus: Vec::with_capacity(n_res),
            r_minus: Vec::with_capacity(n_res),
            gv: v(n_cons),
            gm: v(n_cons * np),
            scratch: Scratch::new(n_res.max(n_cons), np),
        }
    }
}

impl<M: GraspModel> RegulateWorkspace<M>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    /// Allocates the workspace for regulating `m` by `vary` with `opts`, for up to
    /// `config_entries` configuration terms (eq. 52). The history holds
    /// `opts.max_iter + 1` records. Errors: an unusable model
    /// ([`RuntimeError::DimensionMismatch`]) or a `max_iter` whose history does not fit
    /// in memory ([`RuntimeError::InvalidOption`]).
    pub fn new(
        m: &M,
        vary: Vary,
        config_entries: usize,
        opts: &RegulateOptions,
    ) -> Result<Self, RuntimeError> {
        let dims = check_model(m)?;
        let np = match vary {
            Vary::Kq => dims.n_q,
            Vary::Sigma => dims.n_s,
            Vary::Both => dims.n_q + dims.n_s,
        };
        let n2 = dims.n_u * dims.n_u;
        let n_eq = opts.task.iter().filter(|t| !t.is_bound()).count();
        let n_bounds = opts.task.len() - n_eq;
        let n_res = n2 + n_eq + config_entries;
        let n_cons = if opts.contact_constraints {
            ROWS_PER_CONTACT * m.n_contacts()
        } else {
            0
        } + n_bounds;
        let hist = History::new(
            opts.max_iter.saturating_add(1),
            np,
            n_cons,
            dims.n_q,
            dims.n_s,
        )?;
        let data = ProblemData {
            dims,
            vary,
            opts: opts.clone(),
            params: Vec::with_capacity(np),
            lo: Vec::with_capacity(np),
            hi: Vec::with_capacity(np),
            scale: Vec::with_capacity(np),
            target: Vec::with_capacity(n2),
            sqrt_wc: Vec::with_capacity(n2),
            factor: Vec::with_capacity(n2 * n2),
            target_norm: f64::NAN,
            target_norm_raw: f64::NAN,
            metric: None,
            cfg: Vec::with_capacity(config_entries),
            cfg_capacity: config_entries,
            n_eq,
            n_bounds,
        };
        let buf = Buffers::new(n_res, np, n_cons);
        Ok(RegulateWorkspace {
            data,
            states: [
                State::empty(m, n_res, n_cons, np),
                State::empty(m, n_res, n_cons, np),
                State::empty(m, n_res, n_cons, np),
            ],
            best: 0,
            buf,
            eval: EvalScratch {
                df: vec![0.0; np * dims.n_c],
                stab: StabilityScratch::new(&dims),
                dc: vec![0.0; if n_bounds > 0 { np * n2 } else { 0 }],
            },
            hist,
            active_bounds: Vec::with_capacity(np),
            binding: Vec::with_capacity(n_cons),
            summary: None,
        })
    }

    /// The options the workspace was built with.
    pub fn options(&self) -> &RegulateOptions {
        &self.data.opts
    }

    /// The last run's outcome (`None` before the first run).
    pub fn summary(&self) -> Option<&RegulateSummary> {
        self.summary.as_ref()
    }

    /// Dependent variables at the last run's returned (best) state.
    pub fn phi_d(&self) -> &[f64] {
        self.states[self.best].point.phi_d.as_slice()
    }

    /// Independent variables at the returned state (the regulated k_q / σ inside).
    pub fn phi_i(&self) -> &[f64] {
        self.states[self.best].point.phi_i.as_slice()
    }

    /// The chart of the returned state.
    pub fn chart(&self) -> Chart {
        self.states[self.best].point.chart
    }

    /// C_g at the returned state (NaN if even the start could not be equilibrated).
    pub fn compliance(&self) -> &OMatrix<f64, M::U, M::U> {
        &self.states[self.best].c
    }

    /// Indices into φ_i of the parameters held on a bound at the returned state.
    pub fn active_bounds(&self) -> &[usize] {
        &self.active_bounds
    }

    /// With contact constraints: the constraints that bind at the returned state
    /// (see also [`RegulateSummary::unstable`]).
    pub fn binding_constraints(&self) -> &[ConstraintId] {
        &self.binding
    }

    /// The last run's history: one record per outer iteration (see
    /// [`super::RegulateReport::history`]).
    pub fn history(&self) -> impl ExactSizeIterator<Item = IterationView<'_>> + '_ {
        let h = &self.hist;
        h.records.iter().enumerate().map(move |(k, s)| {
            let (b0, c0) = (k * h.np, k * h.n_cons);
            s.map(
                |n| &h.bounds[b0..b0 + n],
                |n| &h.constraints[c0..c0 + n],
                |()| &h.kq[k * h.n_q..(k + 1) * h.n_q],
                |()| &h.sigma[k * h.n_s..(k + 1) * h.n_s],
            )
        })
    }
}
