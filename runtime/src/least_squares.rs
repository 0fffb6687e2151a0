//! Dense nonlinear least squares: min ½‖f(x)‖² by Levenberg–Marquardt, after MINPACK's
//! `lmder` (Moré 1978, "The Levenberg-Marquardt algorithm: implementation and theory").
//!
//! Every outer iteration takes the Jacobian J at the accepted iterate x and factors it as
//! J P = Q R (Householder QR with column pivoting, [`Qr`]). The step p solves the trust-region
//! subproblem min ‖J p + f‖ subject to ‖D p‖ ≤ Δ, as p(λ) = −(JᵀJ + λ D²)⁻¹ Jᵀ f with λ ≥ 0
//! found by Moré's safeguarded Newton iteration on ‖D p(λ)‖ = Δ ([`lm_parameter`]); each
//! p(λ) reuses R, eliminating √λ D by Givens rotations ([`solve_damped`]). The scaling D
//! holds the Jacobian's column norms, the largest seen so far (MINPACK's `mode = 1`), so the
//! method is invariant to a scaling of the variables. The ratio ρ of the actual to the
//! predicted reduction of ‖f‖² accepts the trial (ρ ≥ 10⁻⁴) and updates Δ: shrunk by a
//! factor in [0.1, 0.5] when ρ ≤ ¼, doubled to 2‖D p‖ when ρ ≥ ¾ or λ = 0.
//!
//! The stops ([`LeastSquaresStop`]) are MINPACK's: `ftol` on the actual and predicted
//! relative reductions, `xtol` on Δ relative to ‖D x‖, `gtol` on the cosine between f and
//! the columns of J, the evaluation count, and the three tolerances at machine precision;
//! besides, exactly zero residuals, a problem that declines an evaluation (returns `None`,
//! e.g. an outer budget), or a non-finite Jacobian. The answer is always the last accepted
//! iterate. A trial point whose residuals are not finite is a rejected step (Δ shrinks).
//!
//! Sizes are dynamic (`DMatrix`, `DVector`): the module needs the feature `alloc`.
//! `graspc place` (docs/design.md, "The crates") is its user.

// Index loops read best in these triangular kernels (as in MINPACK).
#![allow(clippy::needless_range_loop)]

use alloc::vec;
use alloc::vec::Vec;
use nalgebra::{DMatrix, DVector};

/// `sqrt` with and without std (libm through simba).
#[inline]
fn sqrt(x: f64) -> f64 {
    <f64 as nalgebra::ComplexField>::sqrt(x)
}

/// Euclidean norm, scaled so that no square overflows or underflows (MINPACK's `enorm`,
/// one pass as LAPACK's `dnrm2`); NaN when an entry is NaN.
pub fn enorm(v: &[f64]) -> f64 {
    let (mut scale, mut ssq) = (0.0_f64, 1.0_f64);
    for &x in v {
        if x.is_nan() {
            return f64::NAN;
        }
        let a = x.abs();
        if a == 0.0 {
            continue;
        }
        if scale < a {
            ssq = 1.0 + ssq * (scale / a) * (scale / a);
            scale = a;
        } else {
            ssq += (a / scale) * (a / scale);
        }
    }
    scale * sqrt(ssq)
}

/// A least-squares problem: residuals f(x) ∈ ℝᵐ and their Jacobian ∂f/∂x ∈ ℝᵐˣⁿ at
/// parameters x ∈ ℝⁿ (n fixed by the start, m by the first evaluation).
pub trait LeastSquaresProblem {
    /// The residuals at `x`, or `None` to stop the solver ([`LeastSquaresStop::Declined`]).
    /// Non-finite entries are allowed: the trial point is then rejected.
    fn residuals(&mut self, x: &DVector<f64>) -> Option<DVector<f64>>;
    /// The Jacobian at `x` (m × n), or `None` to stop the solver. The solver asks for it
    /// only at accepted iterates, right after their residuals.
    fn jacobian(&mut self, x: &DVector<f64>) -> Option<DMatrix<f64>>;
}

/// The solver's settings (MINPACK's names and meanings).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LeastSquaresOptions {
    /// Stop when both the actual and the predicted relative reduction of ‖f‖² are at
    /// most `ftol` (and ρ ≤ 2).
    pub ftol: f64,
    /// Stop when the trust radius is at most `xtol` ‖D x‖.
    pub xtol: f64,
    /// Stop when the largest |cos| between f and a column of J is at most `gtol`.
    pub gtol: f64,
    /// Most residual evaluations (the start's and the trial points'; Jacobians, however
    /// the problem computes them, are not counted here).
    pub max_evaluations: usize,
    /// The first trust radius: `step_bound` ‖D x₀‖, or `step_bound` when that is zero.
    pub step_bound: f64,
}

impl Default for LeastSquaresOptions {
    /// MINPACK's `lmder1` defaults: `ftol = xtol = 1.49012e-8`, `gtol = 0`, factor 100,
    /// and 100 (n + 1) evaluations for n = 1 (set `max_evaluations` for larger n).
    fn default() -> Self {
        LeastSquaresOptions {
            ftol: 1.490_12e-8,
            xtol: 1.490_12e-8,
            gtol: 0.0,
            max_evaluations: 200,
            step_bound: 100.0,
        }
    }
}

/// Which tolerance a machine-precision stop is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Tolerance {
    /// The relative reduction of ‖f‖².
    Ftol,
    /// The relative step.
    Xtol,
    /// The orthogonality of f and J's columns.
    Gtol,
}

/// Why the solver stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LeastSquaresStop {
    /// ‖f‖ is exactly zero.
    ResidualsZero,
    /// The `ftol` and/or the `xtol` test passed.
    Converged {
        /// The relative reduction of ‖f‖² is at most `ftol`.
        ftol: bool,
        /// The relative step is at most `xtol`.
        xtol: bool,
    },
    /// f is orthogonal to J's columns within `gtol` (a stationary point).
    Orthogonal,
    /// `max_evaluations` residual evaluations were made.
    EvaluationLimit,
    /// A tolerance is below what machine precision can reach; the iterate is as good as
    /// it can be made.
    ToleranceTooSmall(Tolerance),
    /// The problem returned `None` for residuals or Jacobian.
    Declined,
    /// The start's residuals or a Jacobian are not finite.
    NotFinite,
    /// There are no parameters or no residuals, or the sizes changed.
    BadDimensions,
}

impl LeastSquaresStop {
    /// A stable snake_case name (`converged_xtol`, `evaluation_limit`, …).
    pub fn as_str(self) -> &'static str {
        use LeastSquaresStop as S;
        match self {
            S::ResidualsZero => "residuals_zero",
            S::Converged {
                ftol: true,
                xtol: true,
            } => "converged_ftol_xtol",
            S::Converged { ftol: true, .. } => "converged_ftol",
            S::Converged { .. } => "converged_xtol",
            S::Orthogonal => "orthogonal_gtol",
            S::EvaluationLimit => "evaluation_limit",
            S::ToleranceTooSmall(Tolerance::Ftol) => "ftol_too_small",
            S::ToleranceTooSmall(Tolerance::Xtol) => "xtol_too_small",
            S::ToleranceTooSmall(Tolerance::Gtol) => "gtol_too_small",
            S::Declined => "declined",
            S::NotFinite => "not_finite",
            S::BadDimensions => "bad_dimensions",
        }
    }

    /// Whether the stop is a convergence test (zero residuals, `ftol`, `xtol`, `gtol`).
    pub fn converged(self) -> bool {
        matches!(
            self,
            LeastSquaresStop::ResidualsZero
                | LeastSquaresStop::Converged { .. }
                | LeastSquaresStop::Orthogonal
        )
    }
}

/// What a minimisation returns.
#[derive(Debug, Clone, PartialEq)]
pub struct LeastSquaresReport {
    /// The last accepted iterate.
    pub x: DVector<f64>,
    /// ‖f(x)‖ there.
    pub residual_norm: f64,
    /// Residual evaluations made (as counted against `max_evaluations`).
    pub evaluations: usize,
    /// Jacobians taken.
    pub jacobians: usize,
    /// Accepted steps.
    pub iterations: usize,
    /// Why it stopped.
    pub stop: LeastSquaresStop,
}

/// The pivoted QR factorisation J P = Q R of an m × n Jacobian (m < n padded with zero
/// rows), with Qᵀ f, as MINPACK's `qrfac` and the start of `lmder` compute them.
#[derive(Debug, Clone)]
pub struct Qr {
    /// R (n × n): upper triangle R, strictly lower part free for [`solve_damped`].
    pub r: DMatrix<f64>,
    /// Column permutation: column j of J P is column `perm[j]` of J.
    pub perm: Vec<usize>,
    /// Euclidean norms of J's columns (unpermuted).
    pub column_norms: Vec<f64>,
    /// The first n entries of Qᵀ f.
    pub qtf: DVector<f64>,
}

impl Qr {
    /// Factor `j` (m × n) and apply Qᵀ to `f` (m).
    pub fn new(j: &DMatrix<f64>, f: &DVector<f64>) -> Qr {
        let n = j.ncols();
        let rows = j.nrows().max(n);
        let mut a = DMatrix::zeros(rows, n);
        a.view_mut((0, 0), j.shape()).copy_from(j);
        let mut w = DVector::zeros(rows);
        w.rows_mut(0, f.len()).copy_from(f);
        let column_norms: Vec<f64> = (0..n).map(|k| enorm(a.column(k).as_slice())).collect();
        let (perm, rdiag) = householder_pivoted(&mut a, &column_norms);
        let mut qtf = DVector::zeros(n);
        for k in 0..n {
            if a[(k, k)] != 0.0 {
                let s: f64 = (k..rows).map(|i| a[(i, k)] * w[i]).sum();
                let t = -s / a[(k, k)];
                for i in k..rows {
                    w[i] += a[(i, k)] * t;
                }
            }
            qtf[k] = w[k];
        }
        let mut r = DMatrix::zeros(n, n);
        for c in 0..n {
            for i in 0..c {
                r[(i, c)] = a[(i, c)];
            }
            r[(c, c)] = rdiag[c];
        }
        Qr {
            r,
            perm,
            column_norms,
            qtf,
        }
    }

    /// ‖R Pᵀ p‖ = ‖J p‖.
    fn j_norm(&self, p: &DVector<f64>) -> f64 {
        let n = self.perm.len();
        let mut w = vec![0.0; n];
        for c in 0..n {
            let t = p[self.perm[c]];
            for i in 0..=c {
                w[i] += self.r[(i, c)] * t;
            }
        }
        enorm(&w)
    }

    /// The largest |cos| between f and a column of J: max_j |(Jᵀ f)_j| / (‖J e_j‖ ‖f‖)
    /// (MINPACK's `gnorm`); NaN when a term is.
    fn gradient_cosine(&self, f_norm: f64) -> f64 {
        let mut g = 0.0_f64;
        for c in 0..self.perm.len() {
            let norm = self.column_norms[self.perm[c]];
            if norm == 0.0 {
                continue;
            }
            let s: f64 = (0..=c)
                .map(|i| self.r[(i, c)] * (self.qtf[i] / f_norm))
                .sum();
            let t = (s / norm).abs();
            if t.is_nan() {
                return f64::NAN;
            }
            g = g.max(t);
        }
        g
    }
}

/// Householder QR with column pivoting in place (MINPACK's `qrfac`, `pivot = true`): on
/// return `a`'s lower trapezoid holds the reflectors, its strict upper triangle R's; the
/// permutation and R's diagonal are returned. Column norms are downdated (LAPACK Working
/// Note 176's safeguard: recomputed when cancellation leaves too few digits).
fn householder_pivoted(a: &mut DMatrix<f64>, norms: &[f64]) -> (Vec<usize>, Vec<f64>) {
    let (m, n) = a.shape();
    let mut perm: Vec<usize> = (0..n).collect();
    let mut rdiag = norms.to_vec();
    let mut wa = norms.to_vec();
    for j in 0..m.min(n) {
        let kmax = (j..n).fold(j, |b, k| if rdiag[k] > rdiag[b] { k } else { b });
        if kmax != j {
            a.swap_columns(j, kmax);
            perm.swap(j, kmax);
            rdiag[kmax] = rdiag[j];
            wa[kmax] = wa[j];
        }
        let mut ajnorm = enorm(&a.column(j).as_slice()[j..]);
        if ajnorm != 0.0 {
            if a[(j, j)] < 0.0 {
                ajnorm = -ajnorm;
            }
            for i in j..m {
                a[(i, j)] /= ajnorm;
            }
            a[(j, j)] += 1.0;
            for k in j + 1..n {
                let s: f64 = (j..m).map(|i| a[(i, j)] * a[(i, k)]).sum();
                let t = s / a[(j, j)];
                for i in j..m {
                    a[(i, k)] -= t * a[(i, j)];
                }
                if rdiag[k] != 0.0 {
                    let t = a[(j, k)] / rdiag[k];
                    rdiag[k] *= sqrt((1.0 - t * t).max(0.0));
                    let q = rdiag[k] / wa[k];
                    if 0.05 * q * q <= f64::EPSILON {
                        rdiag[k] = enorm(&a.column(k).as_slice()[j + 1..]);
                        wa[k] = rdiag[k];
                    }
                }
            }
        }
        rdiag[j] = -ajnorm;
    }
    (perm, rdiag)
}

/// The solution x of min ‖[R; D̃] z − [qtb; 0]‖ with D̃ = Pᵀ diag P, z = Pᵀ x (MINPACK's
/// `qrsolv`): the diagonal is eliminated from R by Givens rotations into the lower
/// triangular S (strictly lower part written into `qr.r`'s, R's upper triangle kept), with
/// Pᵀ (JᵀJ + D²) P = S Sᵀ; S's diagonal is returned with x. A singular S gives the
/// least-squares solution of its leading nonsingular block.
pub fn solve_damped(qr: &mut Qr, diag: &DVector<f64>) -> (DVector<f64>, Vec<f64>) {
    let n = qr.perm.len();
    let r = &mut qr.r;
    let mut rkeep = vec![0.0; n];
    let mut wa: Vec<f64> = qr.qtf.iter().copied().collect();
    for j in 0..n {
        for i in j..n {
            r[(i, j)] = r[(j, i)];
        }
        rkeep[j] = r[(j, j)];
    }
    let mut sdiag = vec![0.0; n];
    for j in 0..n {
        let d = diag[qr.perm[j]];
        if d != 0.0 {
            sdiag[j..].fill(0.0);
            sdiag[j] = d;
            let mut qtbpj = 0.0;
            for k in j..n {
                if sdiag[k] == 0.0 {
                    continue;
                }
                let (sin, cos) = givens(r[(k, k)], sdiag[k]);
                r[(k, k)] = cos * r[(k, k)] + sin * sdiag[k];
                let t = cos * wa[k] + sin * qtbpj;
                qtbpj = -sin * wa[k] + cos * qtbpj;
                wa[k] = t;
                for i in k + 1..n {
                    let t = cos * r[(i, k)] + sin * sdiag[i];
                    sdiag[i] = -sin * r[(i, k)] + cos * sdiag[i];
                    r[(i, k)] = t;
                }
            }
        }
        sdiag[j] = r[(j, j)];
        r[(j, j)] = rkeep[j];
    }
    // back substitution with Sᵀ (S lower: r[(i, j)], i > j), singular tail zeroed
    let nsing = sdiag.iter().position(|&s| s == 0.0).unwrap_or(n);
    wa[nsing..].fill(0.0);
    for j in (0..nsing).rev() {
        let s: f64 = (j + 1..nsing).map(|i| r[(i, j)] * wa[i]).sum();
        wa[j] = (wa[j] - s) / sdiag[j];
    }
    let mut x = DVector::zeros(n);
    for j in 0..n {
        x[qr.perm[j]] = wa[j];
    }
    (x, sdiag)
}

/// (sin, cos) of the Givens rotation that zeroes `b` against `a` (MINPACK's form).
fn givens(a: f64, b: f64) -> (f64, f64) {
    if a.abs() < b.abs() {
        let cot = a / b;
        let sin = 0.5 / sqrt(0.25 + 0.25 * cot * cot);
        (sin, sin * cot)
    } else {
        let tan = b / a;
        let cos = 0.5 / sqrt(0.25 + 0.25 * tan * tan);
        (cos * tan, cos)
    }
}

/// The Gauss–Newton solution x of R Pᵀ x = qtf (R's singular tail zeroed), as `lmpar`
/// starts; and whether R is nonsingular.
fn gauss_newton(qr: &Qr) -> (DVector<f64>, bool) {
    let n = qr.perm.len();
    let r = &qr.r;
    let nsing = (0..n).position(|j| r[(j, j)] == 0.0).unwrap_or(n);
    let mut w: Vec<f64> = qr.qtf.iter().copied().collect();
    w[nsing..].fill(0.0);
    for j in (0..nsing).rev() {
        w[j] /= r[(j, j)];
        let t = w[j];
        for i in 0..j {
            w[i] -= r[(i, j)] * t;
        }
    }
    let mut x = DVector::zeros(n);
    for j in 0..n {
        x[qr.perm[j]] = w[j];
    }
    (x, nsing == n)
}

/// Moré's Newton correction of λ: φ(λ)/φ'(λ)-based step, with φ = ‖D x‖ − Δ and the
/// triangular factor `tri` (S after [`solve_damped`], lower; or R, upper, at λ = 0).
fn newton_correction(
    qr: &Qr,
    diag: &DVector<f64>,
    dx: &DVector<f64>,
    fp: f64,
    delta: f64,
    tri: Option<&[f64]>,
) -> f64 {
    let n = qr.perm.len();
    let dxnorm = enorm(dx.as_slice());
    let mut w: Vec<f64> = (0..n)
        .map(|j| {
            let l = qr.perm[j];
            diag[l] * (dx[l] / dxnorm)
        })
        .collect();
    match tri {
        // S w' = w, S lower triangular (diagonal `sdiag`)
        Some(sdiag) => {
            for j in 0..n {
                w[j] /= sdiag[j];
                let t = w[j];
                for i in j + 1..n {
                    w[i] -= qr.r[(i, j)] * t;
                }
            }
        }
        // Rᵀ w' = w, R upper triangular
        None => {
            for j in 0..n {
                let s: f64 = (0..j).map(|i| qr.r[(i, j)] * w[i]).sum();
                w[j] = (w[j] - s) / qr.r[(j, j)];
            }
        }
    }
    let t = enorm(&w);
    ((fp / delta) / t) / t
}

/// The Levenberg–Marquardt parameter λ and step x (MINPACK's `lmpar`): λ = 0 when the
/// Gauss–Newton step is inside the radius (‖D x‖ ≤ 1.1 Δ), else λ with |‖D x‖ − Δ| ≤ 0.1 Δ
/// by a safeguarded Newton iteration in [λ_low, λ_up] (at most 10 steps), from `par`.
/// Returns (λ, x, ‖D x‖); the step taken is −x.
pub fn lm_parameter(
    qr: &mut Qr,
    diag: &DVector<f64>,
    delta: f64,
    par: f64,
) -> (f64, DVector<f64>, f64) {
    let n = qr.perm.len();
    let (mut x, nonsingular) = gauss_newton(qr);
    let mut dx = x.component_mul(diag);
    let mut dxnorm = enorm(dx.as_slice());
    let mut fp = dxnorm - delta;
    if fp <= 0.1 * delta {
        return (0.0, x, dxnorm);
    }
    let mut parl = if nonsingular {
        newton_correction(qr, diag, &dx, fp, delta, None)
    } else {
        0.0
    };
    let grad: Vec<f64> = (0..n)
        .map(|j| {
            let s: f64 = (0..=j).map(|i| qr.r[(i, j)] * qr.qtf[i]).sum();
            s / diag[qr.perm[j]]
        })
        .collect();
    let gnorm = enorm(&grad);
    let mut paru = gnorm / delta;
    if paru == 0.0 {
        paru = f64::MIN_POSITIVE / delta.min(0.1);
    }
    let mut par = par.max(parl).min(paru);
    if par == 0.0 {
        par = gnorm / dxnorm;
    }
    for iter in 1..=10 {
        if par == 0.0 {
            par = f64::MIN_POSITIVE.max(0.001 * paru);
        }
        let (xs, sdiag) = solve_damped(qr, &(diag * sqrt(par)));
        x = xs;
        dx = x.component_mul(diag);
        dxnorm = enorm(dx.as_slice());
        let fp_old = fp;
        fp = dxnorm - delta;
        if fp.abs() <= 0.1 * delta || (parl == 0.0 && fp <= fp_old && fp_old < 0.0) || iter == 10 {
            break;
        }
        let parc = newton_correction(qr, diag, &dx, fp, delta, Some(&sdiag));
        if fp > 0.0 {
            parl = parl.max(par);
        } else if fp < 0.0 {
            paru = paru.min(par);
        }
        par = parl.max(par + parc);
    }
    (par, x, dxnorm)
}

/// The state of a minimisation between its steps.
struct State {
    x: DVector<f64>,
    f: DVector<f64>,
    fnorm: f64,
    diag: DVector<f64>,
    xnorm: f64,
    delta: f64,
    par: f64,
    evaluations: usize,
    jacobians: usize,
    iterations: usize,
}

/// The outcome of one trial step.
struct Trial {
    /// Actual and predicted relative reductions of ‖f‖², and their ratio.
    actual: f64,
    predicted: f64,
    ratio: f64,
}

/// The radius update after a trial with reduction ratio `ratio` (MINPACK's `lmder`): when
/// ρ ≤ ¼ the radius shrinks by the factor the quadratic through the directional
/// derivative `dirder` suggests, within [0.1, 0.5] (0.1 when ‖f‖ grew tenfold or is not
/// finite, `closer` false), and λ grows by its inverse; when ρ ≥ ¾ or λ = 0 the radius
/// becomes 2 ‖D p‖ and λ halves.
fn update_radius(s: &mut State, ratio: f64, actual: f64, dirder: f64, pnorm: f64, closer: bool) {
    if ratio <= 0.25 {
        let mut t = if actual >= 0.0 {
            0.5
        } else {
            0.5 * dirder / (dirder + 0.5 * actual)
        };
        if !closer || t < 0.1 {
            t = 0.1;
        }
        s.delta = t * s.delta.min(pnorm / 0.1);
        s.par /= t;
    } else if s.par == 0.0 || ratio >= 0.75 {
        s.delta = pnorm / 0.5;
        s.par *= 0.5;
    }
}

/// Levenberg–Marquardt (see the module documentation) with its options.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LevenbergMarquardt {
    /// The settings.
    pub options: LeastSquaresOptions,
}

impl LevenbergMarquardt {
    /// A solver with `options`.
    pub fn new(options: LeastSquaresOptions) -> Self {
        LevenbergMarquardt { options }
    }

    /// Minimise ½‖f(x)‖² from `x0`.
    pub fn minimize<P: LeastSquaresProblem>(
        &self,
        p: &mut P,
        x0: DVector<f64>,
    ) -> LeastSquaresReport {
        let f = p.residuals(&x0);
        let n = x0.len();
        let mut s = State {
            fnorm: f.as_ref().map_or(f64::NAN, |f| enorm(f.as_slice())),
            f: f.clone().unwrap_or_else(|| DVector::zeros(0)),
            diag: DVector::from_element(n, 1.0),
            x: x0,
            xnorm: 0.0,
            delta: 0.0,
            par: 0.0,
            evaluations: 1,
            jacobians: 0,
            iterations: 0,
        };
        let stop = match f {
            None => LeastSquaresStop::Declined,
            Some(_) if n == 0 || s.f.is_empty() => LeastSquaresStop::BadDimensions,
            Some(_) if !s.fnorm.is_finite() => LeastSquaresStop::NotFinite,
            Some(_) if s.fnorm == 0.0 => LeastSquaresStop::ResidualsZero,
            Some(_) => self.iterate(p, &mut s),
        };
        LeastSquaresReport {
            x: s.x,
            residual_norm: s.fnorm,
            evaluations: s.evaluations,
            jacobians: s.jacobians,
            iterations: s.iterations,
            stop,
        }
    }

    /// The outer iterations: a Jacobian and its factorisation at each accepted iterate,
    /// then trial steps until one is accepted or a stop test passes.
    fn iterate<P: LeastSquaresProblem>(&self, p: &mut P, s: &mut State) -> LeastSquaresStop {
        let o = &self.options;
        loop {
            let Some(j) = p.jacobian(&s.x) else {
                return LeastSquaresStop::Declined;
            };
            s.jacobians += 1;
            if j.shape() != (s.f.len(), s.x.len()) {
                return LeastSquaresStop::BadDimensions;
            }
            if j.iter().any(|v| !v.is_finite()) {
                return LeastSquaresStop::NotFinite;
            }
            let mut qr = Qr::new(&j, &s.f);
            self.scale(s, &qr);
            let gnorm = qr.gradient_cosine(s.fnorm);
            if gnorm <= o.gtol {
                return LeastSquaresStop::Orthogonal;
            }
            loop {
                let (trial, accepted) = match self.trial_step(p, s, &mut qr) {
                    Ok(t) => t,
                    Err(stop) => return stop,
                };
                if let Some(stop) = self.stop_test(s, &trial, gnorm) {
                    return stop;
                }
                if accepted {
                    break;
                }
            }
        }
    }

    /// The scaling D (the Jacobian's column norms, 1 for a zero column, then never
    /// decreasing) and, at the first iteration, ‖D x‖ and the first radius.
    fn scale(&self, s: &mut State, qr: &Qr) {
        if s.jacobians == 1 {
            for (d, &c) in s.diag.iter_mut().zip(&qr.column_norms) {
                *d = if c == 0.0 { 1.0 } else { c };
            }
            s.xnorm = enorm(s.x.component_mul(&s.diag).as_slice());
            let b = self.options.step_bound;
            s.delta = if s.xnorm == 0.0 { b } else { b * s.xnorm };
        } else {
            for (d, &c) in s.diag.iter_mut().zip(&qr.column_norms) {
                *d = d.max(c);
            }
        }
    }

    /// One trial step: λ and p from [`lm_parameter`], f at x − p, the reduction ratio and
    /// the radius update; the step is taken when ρ ≥ 10⁻⁴. Returns the trial and whether it
    /// was accepted.
    fn trial_step<P: LeastSquaresProblem>(
        &self,
        p: &mut P,
        s: &mut State,
        qr: &mut Qr,
    ) -> Result<(Trial, bool), LeastSquaresStop> {
        let (par, step, pnorm) = lm_parameter(qr, &s.diag, s.delta, s.par);
        s.par = par;
        if s.iterations == 0 {
            s.delta = s.delta.min(pnorm);
        }
        let x_new = &s.x - &step;
        let f_new = p.residuals(&x_new).ok_or(LeastSquaresStop::Declined)?;
        s.evaluations += 1;
        if f_new.len() != s.f.len() {
            return Err(LeastSquaresStop::BadDimensions);
        }
        let fnorm1 = enorm(f_new.as_slice());
        let closer = fnorm1.is_finite() && 0.1 * fnorm1 < s.fnorm;
        let actual = if closer {
            1.0 - (fnorm1 / s.fnorm) * (fnorm1 / s.fnorm)
        } else {
            -1.0
        };
        let t1 = qr.j_norm(&step) / s.fnorm;
        let t2 = sqrt(par) * pnorm / s.fnorm;
        let predicted = t1 * t1 + 2.0 * t2 * t2;
        let dirder = -(t1 * t1 + t2 * t2);
        let ratio = if predicted == 0.0 {
            0.0
        } else {
            actual / predicted
        };
        update_radius(s, ratio, actual, dirder, pnorm, closer);
        let accepted = ratio >= 1e-4;
        if accepted {
            s.x = x_new;
            s.xnorm = enorm(s.x.component_mul(&s.diag).as_slice());
            s.f = f_new;
            s.fnorm = fnorm1;
            s.iterations += 1;
        }
        let trial = Trial {
            actual,
            predicted,
            ratio,
        };
        Ok((trial, accepted))
    }

    /// MINPACK's tests after a trial, in its order: zero residuals, `ftol`/`xtol`, the
    /// evaluation count, then the tolerances at machine precision.
    fn stop_test(&self, s: &State, t: &Trial, gnorm: f64) -> Option<LeastSquaresStop> {
        let o = &self.options;
        let eps = f64::EPSILON;
        if s.fnorm == 0.0 {
            return Some(LeastSquaresStop::ResidualsZero);
        }
        let small = |tol: f64| t.actual.abs() <= tol && t.predicted <= tol && 0.5 * t.ratio <= 1.0;
        let ftol = small(o.ftol);
        let xtol = s.delta <= o.xtol * s.xnorm;
        if ftol || xtol {
            return Some(LeastSquaresStop::Converged { ftol, xtol });
        }
        if s.evaluations >= o.max_evaluations {
            return Some(LeastSquaresStop::EvaluationLimit);
        }
        if small(eps) {
            return Some(LeastSquaresStop::ToleranceTooSmall(Tolerance::Ftol));
        }
        if s.delta <= eps * s.xnorm {
            return Some(LeastSquaresStop::ToleranceTooSmall(Tolerance::Xtol));
        }
        if gnorm <= eps {
            return Some(LeastSquaresStop::ToleranceTooSmall(Tolerance::Gtol));
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A problem from closures, counting its evaluations.
    struct Closure<F, J> {
        f: F,
        j: J,
        calls: usize,
        /// Decline the residuals after this many calls.
        decline_after: usize,
    }

    impl<F, J> LeastSquaresProblem for Closure<F, J>
    where
        F: Fn(&DVector<f64>) -> DVector<f64>,
        J: Fn(&DVector<f64>) -> DMatrix<f64>,
    {
        fn residuals(&mut self, x: &DVector<f64>) -> Option<DVector<f64>> {
            self.calls += 1;
            (self.calls <= self.decline_after).then(|| (self.f)(x))
        }
        fn jacobian(&mut self, x: &DVector<f64>) -> Option<DMatrix<f64>> {
            Some((self.j)(x))
        }
    }

    fn problem<F, J>(f: F, j: J) -> Closure<F, J> {
        Closure {
            f,
            j,
            calls: 0,
            decline_after: usize::MAX,
        }
    }

    fn tight(max_evaluations: usize) -> LevenbergMarquardt {
        LevenbergMarquardt::new(LeastSquaresOptions {
            ftol: 1e-15,
            xtol: 1e-15,
            max_evaluations,
            ..LeastSquaresOptions::default()
        })
    }

    type Residuals = fn(&DVector<f64>) -> DVector<f64>;
    type Jacobian = fn(&DVector<f64>) -> DMatrix<f64>;

    fn rosenbrock() -> Closure<Residuals, Jacobian> {
        problem(
            |x| DVector::from_vec(vec![10.0 * (x[1] - x[0] * x[0]), 1.0 - x[0]]),
            |x| DMatrix::from_row_slice(2, 2, &[-20.0 * x[0], 10.0, -1.0, 0.0]),
        )
    }

    /// Rosenbrock's valley from (−1.2, 1) (Moré, Garbow, Hillstrom's problem 1): the
    /// minimum is (1, 1) with f = 0; the solver reaches it to 1e-12 and says so.
    #[test]
    fn rosenbrock_reaches_its_minimum() {
        let mut p = rosenbrock();
        let r = tight(300).minimize(&mut p, DVector::from_vec(vec![-1.2, 1.0]));
        assert!(r.stop.converged(), "{:?}", r.stop);
        assert!(
            (r.x[0] - 1.0).abs() < 1e-12 && (r.x[1] - 1.0).abs() < 1e-12,
            "{}",
            r.x
        );
        assert!(r.residual_norm < 1e-12);
        // every residual evaluation counted: the problem's count is the report's
        assert_eq!(r.evaluations, p.calls);
        assert!(r.jacobians <= r.evaluations && r.iterations >= 5);
    }

    /// A straight line fitted to (0, 1), (1, 3), (2, 2), (3, 5): the closed form (normal
    /// equations by hand) is a = b = 1.1 with ‖r‖² = 2.7; the solver agrees to 1e-12.
    #[test]
    fn linear_fit_matches_the_closed_form() {
        let t = [0.0, 1.0, 2.0, 3.0];
        let y = [1.0, 3.0, 2.0, 5.0];
        let mut p = problem(
            |x: &DVector<f64>| DVector::from_iterator(4, (0..4).map(|i| x[0] + x[1] * t[i] - y[i])),
            |_: &DVector<f64>| DMatrix::from_fn(4, 2, |i, k| if k == 0 { 1.0 } else { t[i] }),
        );
        let r = tight(100).minimize(&mut p, DVector::from_vec(vec![0.0, 0.0]));
        assert!(r.stop.converged(), "{:?}", r.stop);
        assert!(
            (r.x[0] - 1.1).abs() < 1e-12 && (r.x[1] - 1.1).abs() < 1e-12,
            "{}",
            r.x
        );
        assert!((r.residual_norm * r.residual_norm - 2.7).abs() < 1e-12);
    }

    /// Exact data y = 2 e^{t/2}: the fit from (1, 0) ends at the zero-residual solution
    /// (2, 0.5) to 1e-10; a start at the solution stops at once, with one evaluation and
    /// no Jacobian.
    #[test]
    fn zero_residual_solution() {
        let t: Vec<f64> = (0..6).map(|i| 0.5 * f64::from(i)).collect();
        let y: Vec<f64> = t.iter().map(|&t| 2.0 * (0.5 * t).exp()).collect();
        let f = |x: &DVector<f64>| {
            DVector::from_iterator(6, (0..6).map(|i| x[0] * (x[1] * t[i]).exp() - y[i]))
        };
        let j = |x: &DVector<f64>| {
            DMatrix::from_fn(6, 2, |i, k| {
                let e = (x[1] * t[i]).exp();
                if k == 0 { e } else { x[0] * t[i] * e }
            })
        };
        let mut p = problem(f, j);
        let r = tight(200).minimize(&mut p, DVector::from_vec(vec![1.0, 0.0]));
        assert!(r.stop.converged(), "{:?}", r.stop);
        assert!(
            (r.x[0] - 2.0).abs() < 1e-10 && (r.x[1] - 0.5).abs() < 1e-10,
            "{}",
            r.x
        );
        let mut p = problem(
            |x: &DVector<f64>| DVector::from_vec(vec![x[0] - 3.0, 2.0 * (x[1] + 1.0)]),
            |_: &DVector<f64>| DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 0.0, 2.0]),
        );
        let r = tight(200).minimize(&mut p, DVector::from_vec(vec![3.0, -1.0]));
        assert_eq!(r.stop, LeastSquaresStop::ResidualsZero);
        assert_eq!((r.evaluations, r.jacobians), (1, 0));
    }

    /// The evaluation limit stops Rosenbrock early, at exactly its count, at an accepted
    /// iterate (no worse than the start, ‖f(x₀)‖ = √(4.4² + 2.2²)).
    #[test]
    fn evaluation_limit_stops_at_its_count() {
        let start = sqrt(4.4 * 4.4 + 2.2 * 2.2);
        for limit in [2, 3, 5] {
            let mut p = rosenbrock();
            let r = tight(limit).minimize(&mut p, DVector::from_vec(vec![-1.2, 1.0]));
            assert_eq!(r.stop, LeastSquaresStop::EvaluationLimit, "{limit}");
            assert_eq!(r.evaluations, limit);
            assert_eq!(p.calls, limit);
            assert!(r.residual_norm <= start);
            let f = (p.f)(&r.x);
            assert!((enorm(f.as_slice()) - r.residual_norm).abs() <= 1e-15 * start);
        }
    }

    /// A problem that declines an evaluation stops the solver at its last accepted
    /// iterate (whose residuals the report carries).
    #[test]
    fn declined_evaluation_returns_the_last_accepted_iterate() {
        let mut p = rosenbrock();
        p.decline_after = 4;
        let r = tight(300).minimize(&mut p, DVector::from_vec(vec![-1.2, 1.0]));
        assert_eq!(r.stop, LeastSquaresStop::Declined);
        assert_eq!(r.evaluations, 4);
        let f = (p.f)(&r.x);
        assert_eq!(enorm(f.as_slice()), r.residual_norm);
    }

    /// Fewer residuals than parameters (x₁ + 2 x₂ = 2, rank 1): the steps are minimum
    /// norm in the scaled variables and the residual goes to zero.
    #[test]
    fn underdetermined_problem_reaches_zero_residual() {
        let mut p = problem(
            |x: &DVector<f64>| DVector::from_vec(vec![x[0] + 2.0 * x[1] - 2.0]),
            |_: &DVector<f64>| DMatrix::from_row_slice(1, 2, &[1.0, 2.0]),
        );
        let r = tight(100).minimize(&mut p, DVector::from_vec(vec![0.0, 0.0]));
        assert!(r.stop.converged(), "{:?}", r.stop);
        assert!(r.residual_norm < 1e-14, "{}", r.residual_norm);
    }

    /// A trial point with non-finite residuals is a rejected step: f = (√x − 2) from
    /// x = 1 (NaN for x < 0) still converges to 4.
    #[test]
    fn non_finite_trial_is_rejected() {
        let mut p = problem(
            |x: &DVector<f64>| {
                DVector::from_vec(vec![if x[0] < 0.0 {
                    f64::NAN
                } else {
                    sqrt(x[0]) - 2.0
                }])
            },
            |x: &DVector<f64>| DMatrix::from_element(1, 1, 0.5 / sqrt(x[0])),
        );
        let r = tight(200).minimize(&mut p, DVector::from_vec(vec![1e-4]));
        assert!(r.stop.converged(), "{:?}", r.stop);
        assert!((r.x[0] - 4.0).abs() < 1e-12, "{}", r.x);
    }

    /// `enorm` is the Euclidean norm, also where squares would overflow or underflow.
    #[test]
    fn enorm_is_scaled() {
        assert_eq!(enorm(&[3.0, -4.0]), 5.0);
        assert!((enorm(&[3e200, 4e200]) / 5e200 - 1.0).abs() < 1e-15);
        assert!((enorm(&[3e-200, 4e-200]) / 5e-200 - 1.0).abs() < 1e-15);
        assert_eq!(enorm(&[]), 0.0);
        assert!(enorm(&[1.0, f64::NAN]).is_nan());
    }

    /// The pivoted QR reproduces J P = Q R: Rᵀ R = Pᵀ JᵀJ P, and ‖Qᵀ f‖ ≤ ‖f‖.
    #[test]
    fn pivoted_qr_factors_the_jacobian() {
        let j = DMatrix::from_row_slice(
            4,
            3,
            &[1.0, 2.0, 0.5, -1.0, 0.0, 3.0, 2.0, 1.0, 1.0, 0.0, -2.0, 4.0],
        );
        let f = DVector::from_vec(vec![1.0, -2.0, 0.5, 3.0]);
        let qr = Qr::new(&j, &f);
        let jp = DMatrix::from_fn(4, 3, |i, k| j[(i, qr.perm[k])]);
        let r = qr.r.upper_triangle();
        let d = r.transpose() * &r - jp.transpose() * &jp;
        assert!(d.amax() < 1e-13, "{d}");
        // pivoting puts the largest remaining column first: |R₀₀| ≥ |R₁₁| ≥ |R₂₂|
        assert!(r[(0, 0)].abs() >= r[(1, 1)].abs() && r[(1, 1)].abs() >= r[(2, 2)].abs());
        // Qᵀ f's first n entries: R z = Qᵀ f solves the least squares, so Jᵀ(J x − f) = 0
        let (x, _) = gauss_newton(&qr);
        let g = j.transpose() * (&j * &x - &f);
        assert!(g.amax() < 1e-13, "{g}");
    }

    /// `lm_parameter` against MINPACK's `lmpar` on four 4 × 3 cases (Δ = 0.5, λ₀ = 0.2;
    /// the reference values are those of the Fortran routine, as the `levenberg-marquardt`
    /// crate's tests record them): λ to 1e-12 relative (absolute for λ = 0), the step to
    /// 1e-14 (its image J x to 1e-12 where J is rank deficient).
    #[test]
    fn lm_parameter_matches_minpack_lmpar() {
        type Case = ([f64; 12], [f64; 4], [f64; 3], f64, [f64; 3]);
        let cases: [Case; 4] = [
            (
                [
                    33., -40., 44., -43., -37., -1., -40., 48., 43., -11., -40., 43.,
                ],
                [7., -1., 0., -1.],
                [18.2, 18.2, 3.2],
                34.628_643_558_156_34,
                [0.017591648698939, -0.020395135814051, 0.059285196018896],
            ),
            (
                [
                    -7., 28., -40., 29., 7., -49., -39., 43., -25., -47., -11., 34.,
                ],
                [-7., -8., -8., -10.],
                [10.2, 13.2, 1.2],
                0.0,
                [-0.048474221517806, -0.007207732068190, 0.083138659283539],
            ),
            (
                [
                    8., -42., -34., -31., -30., -15., -36., -1., 27., 22., 44., 6.,
                ],
                [1., -5., 2., 7.],
                [4.2, 8.2, 11.2],
                0.017646940861467262,
                [-0.008462374169585, 0.033658082419054, 0.037230479167632],
            ),
            (
                [
                    14., -12., 20., -11., 19., 38., -4., -11., -14., 12., -20., 11.,
                ],
                [-5., 3., -2., 7.],
                [6.2, 1.2, 0.2],
                0.0,
                [-0.000277548738904, -0.046232379576219, 0.266724338086713],
            ),
        ];
        for (j, f, d, lambda, step) in cases {
            let mut qr = Qr::new(
                &DMatrix::from_column_slice(4, 3, &j),
                &DVector::from_column_slice(&f),
            );
            let (par, x, _) = lm_parameter(&mut qr, &DVector::from_column_slice(&d), 0.5, 0.2);
            // λ = 0 to 1e-12 absolute: case 4's J is rank deficient (column 3 is −column 1),
            // and R₂₂ is zero only up to rounding, whose order differs from Fortran's
            assert!(
                (par - lambda).abs() <= 1e-12 * lambda.max(1.0),
                "{par} vs {lambda}"
            );
            // the step; for the rank-deficient case 4 only its image J x is determined (its
            // null-space part follows the rounding of R₂₂), and ‖D x‖ is within 1.1 Δ
            let jm = DMatrix::from_column_slice(4, 3, &j);
            let want = DVector::from_column_slice(&step);
            let (have, want, tol) = if lambda == 0.0 && qr.r[(2, 2)].abs() < 1e-12 {
                assert!(enorm(x.component_mul(&DVector::from_column_slice(&d)).as_slice()) <= 0.55);
                (&jm * &x, &jm * want, 1e-12)
            } else {
                (x, want, 1e-14)
            };
            assert!((&have - &want).amax() < tol, "{have} vs {want}");
        }
    }
}
