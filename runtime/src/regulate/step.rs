//! The outer loop's steps, pure linear algebra on preallocated buffers (no heap): an
//! in-place one-sided Jacobi SVD, the trust-region Levenberg-Marquardt step with
//! singular-value truncation, its box-aware variant, the null space of the active
//! contact constraints and the constrained step.
//!
//! Matrices are column-major slices `a[i + j * rows]`; every routine takes the sizes it
//! works on and writes into the caller's buffers (the [`Scratch`] of the workspace).

// Index loops over rows and columns read best in these dense kernels.
#![allow(clippy::needless_range_loop)]

use alloc::vec;
use alloc::vec::Vec;

pub(crate) use crate::dense::{jacobi_svd, norm_sq};
use crate::linalg::sqrt;
use crate::validity::FORCE_TOLERANCE;

/// Singular values below this fraction of the largest are dropped by the trust-region
/// steps (minimum-norm steps for rank-deficient Jacobians).
pub(crate) const RANK_TOL: f64 = 1e-12;

/// Singular values below this fraction of the largest span the null space of the
/// active contact constraints.
const NULL_TOL: f64 = 1e-10;

/// `y = a x` for the `rows × cols` column-major `a`.
pub(crate) fn mat_vec(a: &[f64], rows: usize, cols: usize, x: &[f64], y: &mut [f64]) {
    y[..rows].fill(0.0);
    for j in 0..cols {
        let xj = x[j];
        if xj != 0.0 {
            for i in 0..rows {
                y[i] += a[i + j * rows] * xj;
            }
        }
    }
}

/// `y = aᵀ x` for the `rows × cols` column-major `a`.
pub(crate) fn mat_t_vec(a: &[f64], rows: usize, cols: usize, x: &[f64], y: &mut [f64]) {
    for j in 0..cols {
        y[j] = (0..rows).map(|i| a[i + j * rows] * x[i]).sum();
    }
}

/// Copies the columns `cols` of the `rows`-row column-major `a` into `out`
/// (`rows × cols.len()`).
pub(crate) fn select_columns(a: &[f64], rows: usize, cols: &[usize], out: &mut [f64]) {
    for (b, &c) in cols.iter().enumerate() {
        out[b * rows..(b + 1) * rows].copy_from_slice(&a[c * rows..(c + 1) * rows]);
    }
}

/// Predicted reduction ½‖r‖² − ½‖r + J s‖² of the Gauss-Newton model (`j` is
/// `r.len() × s.len()`); `lin` is scratch of `r.len()`.
pub(crate) fn predicted(j: &[f64], r: &[f64], s: &[f64], lin: &mut [f64]) -> f64 {
    let m = r.len();
    mat_vec(j, m, s.len(), s, lin);
    for (l, x) in lin[..m].iter_mut().zip(r) {
        *l += x;
    }
    0.5 * (norm_sq(r) - norm_sq(&lin[..m]))
}

/// The buffers of the steps, sized once for `rows × cols` Jacobians (rows: residual
/// entries or contact constraints, whichever is more; cols: parameters).
#[derive(Debug, Clone)]
pub(crate) struct Scratch {
    /// The SVD's working matrix: A, overwritten by A V = U Σ (rows × cols).
    svd_a: Vec<f64>,
    /// V (cols × cols).
    svd_v: Vec<f64>,
    /// Singular values (cols).
    svd_s: Vec<f64>,
    /// Projections (A V)ᵢ · r = σᵢ uᵢ · r (cols).
    beta: Vec<f64>,
    /// Step coefficients in the V basis (cols).
    coef: Vec<f64>,
    /// The box step's held part, its open parameters and the residual it leaves.
    held: Vec<f64>,
    open: Vec<usize>,
    r0: Vec<f64>,
    /// A selection of columns or rows (rows × cols), and its step.
    sub: Vec<f64>,
    z: Vec<f64>,
    /// The constrained step: the active set, the constraint rows' right-hand side, the
    /// minimum-norm point and the null-space basis (cols × cols), J times it.
    active: Vec<usize>,
    rhs: Vec<f64>,
    pub(crate) s0: Vec<f64>,
    pub(crate) null: Vec<f64>,
    j_null: Vec<f64>,
    /// The constrained step's QP ([`qp_solve`]): JᵀJ, its Cholesky factor, L⁻ᵀ rotated
    /// (cols × cols each), R of the active rows (cols × cols), Jᵀr, the iterate, scratch
    /// vectors (cols), the multipliers (cols + 1) and the active rows.
    qp_h: Vec<f64>,
    qp_l: Vec<f64>,
    qp_jm: Vec<f64>,
    qp_r: Vec<f64>,
    qp_c: Vec<f64>,
    qp_x: Vec<f64>,
    qp_d: Vec<f64>,
    qp_z: Vec<f64>,
    qp_np: Vec<f64>,
    qp_rv: Vec<f64>,
    qp_u: Vec<f64>,
    qp_act: Vec<usize>,
}

impl Scratch {
    /// Buffers for `rows × cols` matrices and vectors of `rows` residual entries.
    pub(crate) fn new(rows: usize, cols: usize) -> Scratch {
        Scratch {
            svd_a: vec![0.0; rows * cols],
            svd_v: vec![0.0; cols * cols],
            svd_s: vec![0.0; cols],
            beta: vec![0.0; cols],
            coef: vec![0.0; cols],
            held: vec![0.0; cols],
            open: Vec::with_capacity(cols),
            r0: vec![0.0; rows],
            sub: vec![0.0; rows * cols],
            z: vec![0.0; cols],
            active: Vec::with_capacity(rows),
            rhs: vec![0.0; rows],
            s0: vec![0.0; cols],
            null: vec![0.0; cols * cols],
            j_null: vec![0.0; rows * cols],
            qp_h: vec![0.0; cols * cols],
            qp_l: vec![0.0; cols * cols],
            qp_jm: vec![0.0; cols * cols],
            qp_r: vec![0.0; cols * cols],
            qp_c: vec![0.0; cols],
            qp_x: vec![0.0; cols],
            qp_d: vec![0.0; cols],
            qp_z: vec![0.0; cols],
            qp_np: vec![0.0; cols],
            qp_rv: vec![0.0; cols],
            qp_u: vec![0.0; cols + 1],
            qp_act: Vec::with_capacity(cols + 1),
        }
    }
}

/// Largest of the first `n` singular values.
fn s_max(s: &[f64]) -> f64 {
    s.iter().fold(0.0_f64, |a, &x| a.max(x))
}

/// Minimiser of ½‖r + J s‖² subject to ‖s‖ ≤ radius for the `r.len() × n`
/// column-major `j` (Levenberg-Marquardt: s(λ) = −(JᵀJ + λI)⁻¹ Jᵀ r, λ ≥ 0 found by
/// bisection on ‖s(λ)‖ until ‖s‖ ∈ [0.9, 1] × radius), through the SVD of J; singular
/// values below [`RANK_TOL`] σ_max are dropped (minimum-norm steps). Writes s into
/// `out[..n]` and returns the numerical rank of J (the singular values kept).
pub(crate) fn lm_step(
    j: &[f64],
    n: usize,
    r: &[f64],
    radius: f64,
    w: &mut Scratch,
    out: &mut [f64],
) -> usize {
    let m = r.len();
    w.svd_a[..m * n].copy_from_slice(&j[..m * n]);
    jacobi_svd(&mut w.svd_a, m, n, &mut w.svd_v, &mut w.svd_s);
    let sv = &w.svd_s[..n];
    let smax = s_max(sv);
    let keep = |i: usize| sv[i] > RANK_TOL * smax && sv[i] > 0.0;
    // (A V)ᵢ · r = σᵢ βᵢ with βᵢ = uᵢ · r
    for i in 0..n {
        w.beta[i] = crate::linalg::dot(&w.svd_a[i * m..(i + 1) * m], r);
    }
    let beta = &w.beta[..n];
    let coef = |lambda: f64, c: &mut [f64]| {
        for i in 0..n {
            c[i] = if keep(i) {
                -beta[i] / (sv[i] * sv[i] + lambda)
            } else {
                0.0
            };
        }
    };
    let c = &mut w.coef[..n];
    coef(0.0, c);
    if sqrt(norm_sq(c)) > radius {
        let g = sqrt((0..n).filter(|&i| keep(i)).map(|i| beta[i] * beta[i]).sum());
        let mut hi = g / radius;
        let mut lo = hi * 1e-20;
        for _ in 0..200 {
            let mid = sqrt(lo * hi);
            coef(mid, c);
            let nm = sqrt(norm_sq(c));
            if nm > radius {
                lo = mid;
            } else {
                hi = mid;
                if nm >= 0.9 * radius {
                    break;
                }
            }
        }
        coef(hi, c);
    }
    let s = &mut out[..n];
    s.fill(0.0);
    for i in 0..n {
        let ci = c[i];
        if ci != 0.0 {
            for k in 0..n {
                s[k] += ci * w.svd_v[k + i * n];
            }
        }
    }
    (0..n).filter(|&i| keep(i)).count()
}

/// The trust-region step of [`lm_step`] inside the box: the free parameters (`free`,
/// columns of the `r.len() × np` `j`) whose step leaves their room `room[k] = (lower,
/// upper)` (scaled, relative to the current point) are held on the bound they cross,
/// and the step is recomputed for the others on the residual the held ones leave,
/// r + J s_held, within what remains of the radius; repeated until no free step leaves
/// the box. In the underdetermined case the other parameters take over the blocked
/// one's share, where truncating the whole step at the first bound would stall against
/// it. Writes the full (n_p) scaled step into `out`.
pub(crate) fn box_lm_step(
    j: &[f64],
    r: &[f64],
    free: &[usize],
    room: &[(f64, f64)],
    radius: f64,
    w: &mut Scratch,
    out: &mut [f64],
) {
    let (m, np) = (r.len(), out.len());
    w.held[..np].fill(0.0);
    w.open.clear();
    w.open.extend_from_slice(free);
    while !w.open.is_empty() {
        let rest = radius * radius - norm_sq(&w.held[..np]);
        if rest <= 0.0 {
            break;
        }
        mat_vec(j, m, np, &w.held, &mut w.r0);
        for (x, y) in w.r0[..m].iter_mut().zip(r) {
            *x += y;
        }
        let no = w.open.len();
        select_columns(j, m, &w.open, &mut w.sub);
        let (sub, r0, mut z) = (
            core::mem::take(&mut w.sub),
            core::mem::take(&mut w.r0),
            core::mem::take(&mut w.z),
        );
        lm_step(&sub, no, &r0[..m], sqrt(rest), w, &mut z);
        (w.sub, w.r0) = (sub, r0);
        out.copy_from_slice(&w.held[..np]);
        for (a, &k) in w.open.iter().enumerate() {
            out[k] = z[a];
        }
        w.z = z;
        let mut any_out = false;
        let mut a = 0;
        while a < w.open.len() {
            let k = w.open[a];
            if out[k] < room[k].0 || out[k] > room[k].1 {
                w.held[k] = out[k].clamp(room[k].0, room[k].1);
                w.open.remove(a);
                any_out = true;
            } else {
                a += 1;
            }
        }
        if !any_out {
            return;
        }
    }
    out.copy_from_slice(&w.held[..np]);
}

/// Orthonormal basis of the null space of the `rows × n` column-major `a` and the
/// minimum-norm solution of `a s = c`, through the SVD (singular values below
/// 1e-10 σ_max count as zero). Writes the solution into `w.s0[..n]` and the basis into
/// the columns of `w.null` (`n × k`); returns k.
pub(crate) fn null_space(a: &[f64], rows: usize, n: usize, c: &[f64], w: &mut Scratch) -> usize {
    w.svd_a[..rows * n].copy_from_slice(&a[..rows * n]);
    jacobi_svd(&mut w.svd_a, rows, n, &mut w.svd_v, &mut w.svd_s);
    let smax = s_max(&w.svd_s[..n]);
    w.s0[..n].fill(0.0);
    let mut k = 0;
    for i in 0..n {
        let si = w.svd_s[i];
        let vi = &w.svd_v[i * n..(i + 1) * n];
        if si > NULL_TOL * smax && si > 0.0 {
            // (uᵢ · c) / σᵢ = ((A V)ᵢ · c) / σᵢ²
            let coef =
                crate::linalg::dot(&w.svd_a[i * rows..(i + 1) * rows], &c[..rows]) / (si * si);
            for (x, y) in w.s0[..n].iter_mut().zip(vi) {
                *x += coef * y;
            }
        } else {
            w.null[k * n..(k + 1) * n].copy_from_slice(vi);
            k += 1;
        }
    }
    k
}

/// A row of the constrained step's QP counts as violated below this, N: a thousandth of
/// [`FORCE_TOLERANCE`], so that the step keeps the linearised constraints to well within
/// the tolerance the trial state is checked with.
const QP_FEASIBLE: f64 = 1e-3 * FORCE_TOLERANCE;

/// A constraint row whose part outside the span of the active rows (in the metric of
/// the QP's Hessian) is below this fraction of its length counts as linearly dependent
/// on them: the same relative level, 1e-10, at which [`null_space`] drops a singular
/// value (`NULL_TOL`), here squared since the test compares squared lengths.
const QP_DEPENDENT: f64 = NULL_TOL * NULL_TOL;

/// The right-hand side b_k of the QP's row G_k s ≥ b_k for a constraint of value g_k:
/// the step keeps a tenth of the slack of a satisfied constraint (the linearisation's
/// curvature error has that room, as in [`constrained_step`]) and restores a violated
/// one to [`FORCE_TOLERANCE`] inside its bound.
fn qp_bound(g: f64) -> f64 {
    if g > 0.0 {
        -0.9 * g
    } else {
        -g + FORCE_TOLERANCE
    }
}

/// G_k x for the row k of the `nc`-row column-major `gm` (n columns).
fn qp_row(gm: &[f64], nc: usize, n: usize, k: usize, x: &[f64]) -> f64 {
    (0..n).map(|b| gm[k + b * nc] * x[b]).sum::<f64>()
}

/// The Cholesky factor H + μI = L Lᵀ (L lower, into `w.qp_l`) of `w.qp_h`; false when
/// H + μI is not positive definite.
fn qp_cholesky(n: usize, mu: f64, w: &mut Scratch) -> bool {
    for k in 0..n {
        for i in k..n {
            let mut v = w.qp_h[i + k * n] + if i == k { mu } else { 0.0 };
            for p in 0..k {
                v -= w.qp_l[i + p * n] * w.qp_l[k + p * n];
            }
            if i == k {
                if v.is_nan() || v <= 0.0 {
                    return false;
                }
                w.qp_l[k + k * n] = sqrt(v);
            } else {
                w.qp_l[i + k * n] = v / w.qp_l[k + k * n];
            }
        }
    }
    true
}

/// Jm = L⁻ᵀ (into `w.qp_jm`): column k of L⁻¹ solves L y = e_k; Jm[i][k] = (L⁻¹)[k][i].
/// Then the unconstrained minimiser x = −Jm Jmᵀ c (into `w.qp_x`).
fn qp_start(n: usize, w: &mut Scratch) {
    w.qp_jm[..n * n].fill(0.0);
    for k in 0..n {
        // y = L⁻¹ e_k, into qp_d
        for i in 0..n {
            let mut v = if i == k { 1.0 } else { 0.0 };
            for p in k..i {
                v -= w.qp_l[i + p * n] * w.qp_d[p];
            }
            w.qp_d[i] = if i < k { 0.0 } else { v / w.qp_l[i + i * n] };
        }
        for i in 0..n {
            w.qp_jm[k + i * n] = w.qp_d[i];
        }
    }
    for i in 0..n {
        w.qp_z[i] = (0..n).map(|k| w.qp_jm[k + i * n] * w.qp_c[k]).sum();
    }
    for k in 0..n {
        w.qp_x[k] = -(0..n).map(|i| w.qp_jm[k + i * n] * w.qp_z[i]).sum::<f64>();
    }
}

/// The most violated row (by more than [`QP_FEASIBLE`]) not in the active set.
fn qp_most_violated(n: usize, g: &[f64], gm: &[f64], w: &Scratch) -> Option<usize> {
    let nc = g.len();
    let mut worst: Option<(usize, f64)> = None;
    for k in 0..nc {
        if w.qp_act.contains(&k) {
            continue;
        }
        let v = qp_row(gm, nc, n, k, &w.qp_x[..n]) - qp_bound(g[k]);
        if v < -QP_FEASIBLE && worst.is_none_or(|(_, b)| v < b) {
            worst = Some((k, v));
        }
    }
    worst.map(|(k, _)| k)
}

/// With `q` active rows and the joining row's normal in `w.qp_np`: d = Jmᵀ n, the
/// primal direction z = J₂ d₂ and the dual direction r = R⁻¹ d₁ (into `qp_d`, `qp_z`,
/// `qp_rv`).
fn qp_directions(n: usize, q: usize, w: &mut Scratch) {
    for i in 0..n {
        w.qp_d[i] = (0..n).map(|k| w.qp_jm[k + i * n] * w.qp_np[k]).sum();
    }
    for k in 0..n {
        w.qp_z[k] = (q..n).map(|i| w.qp_jm[k + i * n] * w.qp_d[i]).sum();
    }
    for a in (0..q).rev() {
        let mut v = w.qp_d[a];
        for c in a + 1..q {
            v -= w.qp_r[a + c * n] * w.qp_rv[c];
        }
        w.qp_rv[a] = v / w.qp_r[a + a * n];
    }
}

/// The partial step t1 (a multiplier reaching 0, of the active row `l`) and the full
/// step t2 (the row `p` satisfied; ∞ when it depends on the active rows) along the
/// directions of [`qp_directions`].
fn qp_step_lengths(
    n: usize,
    q: usize,
    p: usize,
    g: &[f64],
    gm: &[f64],
    w: &Scratch,
) -> (f64, usize, f64) {
    let mut t1 = f64::INFINITY;
    let mut l = usize::MAX;
    for a in 0..q {
        if w.qp_rv[a] > 0.0 {
            let t = w.qp_u[a] / w.qp_rv[a];
            if t < t1 {
                t1 = t;
                l = a;
            }
        }
    }
    let d2: f64 = w.qp_d[q..n].iter().map(|x| x * x).sum();
    let dd = norm_sq(&w.qp_d[..n]);
    let zn: f64 = (0..n).map(|k| w.qp_z[k] * w.qp_np[k]).sum();
    let sp = qp_row(gm, g.len(), n, p, &w.qp_x[..n]) - qp_bound(g[p]);
    let t2 = if d2 > QP_DEPENDENT * dd && zn > 0.0 {
        -sp / zn
    } else {
        f64::INFINITY
    };
    (t1, l, t2)
}

/// Row `p` joins as the active row `q` with multiplier `u_plus`: d₂ rotated onto its
/// first entry (Givens, the same on Jm's columns), R gains the column d[..=q].
fn qp_join(n: usize, q: usize, p: usize, u_plus: f64, w: &mut Scratch) {
    for i in (q + 1..n).rev() {
        let (a, b) = (w.qp_d[i - 1], w.qp_d[i]);
        if b == 0.0 {
            continue;
        }
        let h = sqrt(a * a + b * b);
        let (c, s) = (a / h, b / h);
        w.qp_d[i - 1] = h;
        w.qp_d[i] = 0.0;
        for k in 0..n {
            let (x, y) = (w.qp_jm[k + (i - 1) * n], w.qp_jm[k + i * n]);
            w.qp_jm[k + (i - 1) * n] = c * x + s * y;
            w.qp_jm[k + i * n] = -s * x + c * y;
        }
    }
    for a in 0..=q {
        w.qp_r[a + q * n] = w.qp_d[a];
    }
    w.qp_act.push(p);
    w.qp_u[q] = u_plus;
}

/// The active row `l` of `q` leaves: its column out of R, R back to triangular by
/// Givens on its rows (the same on Jm's columns).
fn qp_drop(n: usize, q: usize, l: usize, w: &mut Scratch) {
    w.qp_act.remove(l);
    for a in l..q - 1 {
        w.qp_u[a] = w.qp_u[a + 1];
        for i in 0..n {
            w.qp_r[i + a * n] = w.qp_r[i + (a + 1) * n];
        }
    }
    for k in l..q - 1 {
        let (a, b) = (w.qp_r[k + k * n], w.qp_r[k + 1 + k * n]);
        if b == 0.0 {
            continue;
        }
        let h = sqrt(a * a + b * b);
        let (c, s) = (a / h, b / h);
        for cc in k..q - 1 {
            let (x, y) = (w.qp_r[k + cc * n], w.qp_r[k + 1 + cc * n]);
            w.qp_r[k + cc * n] = c * x + s * y;
            w.qp_r[k + 1 + cc * n] = -s * x + c * y;
        }
        w.qp_r[k + 1 + k * n] = 0.0;
        for i in 0..n {
            let (x, y) = (w.qp_jm[i + k * n], w.qp_jm[i + (k + 1) * n]);
            w.qp_jm[i + k * n] = c * x + s * y;
            w.qp_jm[i + (k + 1) * n] = -s * x + c * y;
        }
    }
}

/// The convex QP min ½ xᵀ(H + μI)x + cᵀx subject to G_k x ≥ [`qp_bound`](g_k) for the
/// `g.len()` rows of the column-major `gm`, by the dual active-set method of Goldfarb
/// and Idnani (1983): from the unconstrained minimiser, the most violated row joins the
/// active set, and a row whose multiplier would turn negative (the objective gains by
/// moving off it, into the interior) leaves it, so that the active rows stay linearly
/// independent (at most n of them, however many rows are nearly parallel: the contacts
/// of one fingertip) and the multipliers non-negative. `H` is `w.qp_h` (n × n), `c` is
/// `w.qp_c`; writes x into `w.qp_x`. Returns false when the rows are infeasible or
/// H + μI is not positive definite (x is then the last iterate).
fn qp_solve(n: usize, mu: f64, g: &[f64], gm: &[f64], w: &mut Scratch) -> bool {
    let nc = g.len();
    if !qp_cholesky(n, mu, w) {
        return false;
    }
    qp_start(n, w);
    w.qp_act.clear();
    // every pass adds or drops a row; a bound far above what a well-posed problem takes
    // (each row joins about once) that stops a cycle of degenerate rows
    for _ in 0..4 * (nc + n) + 10 {
        let Some(p) = qp_most_violated(n, g, gm, w) else {
            return true;
        };
        for b in 0..n {
            w.qp_np[b] = gm[p + b * nc];
        }
        let mut u_plus = 0.0;
        loop {
            let q = w.qp_act.len();
            qp_directions(n, q, w);
            let (t1, l, t2) = qp_step_lengths(n, q, p, g, gm, w);
            let t = t1.min(t2);
            if !t.is_finite() {
                return false;
            }
            if t2.is_finite() {
                for k in 0..n {
                    w.qp_x[k] += t * w.qp_z[k];
                }
            }
            for a in 0..q {
                w.qp_u[a] -= t * w.qp_rv[a];
            }
            u_plus += t;
            if t2 <= t1 {
                qp_join(n, q, p, u_plus, w);
                break;
            }
            qp_drop(n, q, l, w);
        }
    }
    false
}

/// The Levenberg-Marquardt step of [`lm_step`] (on the `r.len() × n` `j`) subject to the
/// linearised contact constraints g + G s ≥ 0 (`g.len() × n` column-major `gm`), each
/// row with the margin of [`qp_bound`] (a tenth of a satisfied constraint's slack
/// kept, a violated one restored): the inequality QP min ½‖r + J s‖² + ½μ‖s‖² over
/// those rows ([`qp_solve`]: rows enter and leave the active set by the signs of their
/// multipliers, so a step may move off a bound into the interior, for example by
/// squeezing), with the Levenberg-Marquardt parameter μ ≥ 0 raised until ‖s‖ ≤ radius.
/// Writes the step into `out[..n]`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn qp_step(
    j: &[f64],
    n: usize,
    r: &[f64],
    g: &[f64],
    gm: &[f64],
    radius: f64,
    w: &mut Scratch,
    out: &mut [f64],
) {
    let m = r.len();
    for a in 0..n {
        for b in 0..=a {
            let h: f64 = (0..m).map(|i| j[i + a * m] * j[i + b * m]).sum();
            w.qp_h[a + b * n] = h;
            w.qp_h[b + a * n] = h;
        }
    }
    mat_t_vec(j, m, n, r, &mut w.qp_c);
    let trace: f64 = (0..n).map(|a| w.qp_h[a + a * n]).sum::<f64>() / n.max(1) as f64;
    // μ from 1e-10 of the mean curvature (a regularisation of a rank-deficient JᵀJ far
    // below its kept singular values², the minimum-norm step's limit) up by factors of
    // 4 until the step fits the radius, then bisected (in log μ) towards ‖s‖ = radius
    let scale = if trace > 0.0 { trace } else { 1.0 };
    let mut mu = 1e-10 * scale;
    let mut lo = 0.0;
    out[..n].fill(0.0);
    let mut found = false;
    for _ in 0..60 {
        let ok = qp_solve(n, mu, g, gm, w);
        out[..n].copy_from_slice(&w.qp_x[..n]);
        if ok && sqrt(norm_sq(&out[..n])) <= radius {
            found = true;
            break;
        }
        lo = mu;
        mu *= 4.0;
    }
    if !found || lo == 0.0 {
        return;
    }
    let mut hi = mu;
    for _ in 0..8 {
        let mid = sqrt(lo * hi);
        let ok = qp_solve(n, mid, g, gm, w);
        let nm = sqrt(norm_sq(&w.qp_x[..n]));
        if ok && nm <= radius {
            hi = mid;
            out[..n].copy_from_slice(&w.qp_x[..n]);
            if nm >= 0.9 * radius {
                break;
            }
        } else {
            lo = mid;
        }
    }
}

/// The part of the constrained step inside the active rows' null space: from the
/// minimum-norm point s0 (`w.s0`), the LM step of r + J s0 over the `nn` null-space
/// directions (`w.null`) within what remains of the radius, added to `out`.
fn null_space_step(
    j: &[f64],
    (n, nn): (usize, usize),
    r: &[f64],
    radius: f64,
    w: &mut Scratch,
    out: &mut [f64],
) {
    let m = r.len();
    let rest = sqrt((radius * radius - norm_sq(&w.s0[..n])).max(0.0));
    if rest.is_nan() || rest <= 0.0 {
        return;
    }
    // r0 = r + J s0, J N, and the step z in N's coordinates
    mat_vec(j, m, n, &w.s0, &mut w.r0);
    for (x, y) in w.r0[..m].iter_mut().zip(r) {
        *x += y;
    }
    for c in 0..nn {
        let (null, jn) = (
            &w.null[c * n..(c + 1) * n],
            &mut w.j_null[c * m..(c + 1) * m],
        );
        mat_vec(j, m, n, null, jn);
    }
    let (jn, r0, mut z) = (
        core::mem::take(&mut w.j_null),
        core::mem::take(&mut w.r0),
        core::mem::take(&mut w.z),
    );
    lm_step(&jn, nn, &r0[..m], rest, w, &mut z);
    (w.j_null, w.r0) = (jn, r0);
    for c in 0..nn {
        for b in 0..n {
            out[b] += w.null[b + c * n] * z[c];
        }
    }
    w.z = z;
}

/// The buffers of [`inequality_step`], sized once (no allocation per step).
#[derive(Debug, Clone)]
pub struct InequalityScratch(Scratch);

impl InequalityScratch {
    /// Buffers for at most `rows` residual entries or constraint rows and `cols` step
    /// variables.
    pub fn new(rows: usize, cols: usize) -> InequalityScratch {
        InequalityScratch(Scratch::new(rows.max(1), cols.max(1)))
    }
}

/// The regulation's inequality-constrained trust-region step, for other optimisers over
/// the equilibrium manifold (the facade's preload): min ½‖r + J s‖² + ½μ‖s‖² subject to
/// the linearised constraints g + G s ≥ 0 (each row keeping a tenth of a satisfied
/// constraint's slack, a violated one restored to [`crate::FORCE_TOLERANCE`]), μ ≥ 0
/// raised until ‖s‖ ≤ `radius`. `j` is `r.len() × n` and `gm` `g.len() × n`, both
/// column-major; the step is written into `out[..n]`. Sizes outside the scratch's are
/// refused (`false`, `out` untouched).
#[allow(clippy::too_many_arguments)]
pub fn inequality_step(
    j: &[f64],
    n: usize,
    r: &[f64],
    g: &[f64],
    gm: &[f64],
    radius: f64,
    w: &mut InequalityScratch,
    out: &mut [f64],
) -> bool {
    let (m, nc) = (r.len(), g.len());
    let fits = j.len() == m * n
        && gm.len() == nc * n
        && out.len() >= n
        && w.0.svd_v.len() >= n * n
        && w.0.r0.len() >= m.max(nc);
    if !fits {
        return false;
    }
    qp_step(j, n, r, g, gm, radius, &mut w.0, out);
    true
}

/// The Levenberg-Marquardt step of [`lm_step`] (on the `r.len() × n` `j`) subject to the
/// linearised contact constraints g + G s ≥ 0 (`g.len() × n` column-major `gm`; an
/// active-set method: the most violated constraint joins the active set, held as an
/// equality with a tenth of its slack kept, until the step violates none). Writes the
/// step into `out[..n]`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn constrained_step(
    j: &[f64],
    n: usize,
    r: &[f64],
    g: &[f64],
    gm: &[f64],
    radius: f64,
    w: &mut Scratch,
    out: &mut [f64],
) {
    let nc = g.len();
    w.active.clear();
    lm_step(j, n, r, radius, w, out);
    let row_dot = |k: usize, s: &[f64]| (0..n).map(|b| gm[k + b * nc] * s[b]).sum::<f64>();
    for _ in 0..=nc {
        let mut worst: Option<(usize, f64)> = None;
        for k in 0..nc {
            if w.active.contains(&k) {
                continue;
            }
            let v = g[k] + row_dot(k, &out[..n]);
            if v < -FORCE_TOLERANCE && worst.is_none_or(|(_, b)| v < b) {
                worst = Some((k, v));
            }
        }
        let Some((k, _)) = worst else {
            return;
        };
        w.active.push(k);
        let na = w.active.len();
        // the active rows of G, and the right-hand side: keep a tenth of the slack of
        // satisfied constraints; restore violated ones
        for (a, &kk) in w.active.iter().enumerate() {
            for b in 0..n {
                w.sub[a + b * na] = gm[kk + b * nc];
            }
            w.rhs[a] = if g[kk] > 0.0 {
                -0.9 * g[kk]
            } else {
                -g[kk] + FORCE_TOLERANCE
            };
        }
        let (sub, rhs) = (core::mem::take(&mut w.sub), core::mem::take(&mut w.rhs));
        let nn = null_space(&sub, na, n, &rhs, w);
        (w.sub, w.rhs) = (sub, rhs);
        let n0 = sqrt(norm_sq(&w.s0[..n]));
        if n0 > radius {
            for x in &mut w.s0[..n] {
                *x *= radius / n0;
            }
        }
        out[..n].copy_from_slice(&w.s0[..n]);
        if nn == 0 {
            continue;
        }
        null_space_step(j, (n, nn), r, radius, w, out);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The inequality QP step: min ½‖s − (1, 1)‖² subject to s₀ ≤ −1e-9 held by 40 nearly
    /// parallel rows (one binds, the others stay inactive instead of contradicting it as
    /// equalities) and s₁ ≥ 1e-9, which the minimiser keeps with slack (its multiplier
    /// would be negative): s = (−1e-9, 1) to the μ regularisation (1e-10 relative).
    #[test]
    fn qp_step_holds_only_binding_rows() {
        let j = [1.0, 0.0, 0.0, 1.0];
        let r = [-1.0, -1.0];
        let nc = 41;
        let g = vec![0.0; nc];
        let mut gm = vec![0.0; nc * 2];
        for k in 0..40 {
            gm[k] = -1.0;
            gm[k + nc] = 1e-3 * k as f64;
        }
        gm[40 + nc] = 1.0;
        let mut w = Scratch::new(nc, 2);
        let mut s = [0.0; 2];
        qp_step(&j, 2, &r, &g, &gm, 10.0, &mut w, &mut s);
        assert!(s[0].abs() <= 1e-8 && (s[1] - 1.0).abs() <= 1e-8, "{s:?}");
        for k in 0..nc {
            let v = gm[k] * s[0] + gm[k + nc] * s[1];
            assert!(v >= 1e-9 - QP_FEASIBLE, "row {k}: {v}");
        }
        // a radius of 0.5: the step shortens onto it (within [0.9, 1] of it)
        qp_step(&j, 2, &r, &g, &gm, 0.5, &mut w, &mut s);
        let n = sqrt(norm_sq(&s));
        assert!((0.45..=0.5).contains(&n), "{n}");
    }

    /// The unconstrained LM step inside a large radius is the least-squares solution
    /// (here of a square non-singular system: J s = −r exactly).
    #[test]
    fn lm_step_solves_least_squares() {
        let j = [2.0, 0.0, 1.0, 3.0];
        let r = [1.0, -2.0];
        let mut w = Scratch::new(2, 2);
        let mut s = [0.0; 2];
        let rank = lm_step(&j, 2, &r, 1e3, &mut w, &mut s);
        assert_eq!(rank, 2);
        // J = [[2, 1], [0, 3]]: s = −J⁻¹ r = (−5/6, 2/3)
        assert!((s[0] + 5.0 / 6.0).abs() < 1e-14 && (s[1] - 2.0 / 3.0).abs() < 1e-14);
        // a small radius: the step lies within [0.9, 1] of it
        lm_step(&j, 2, &r, 0.1, &mut w, &mut s);
        let n = sqrt(norm_sq(&s));
        assert!((0.09..=0.1 + 1e-15).contains(&n), "{n}");
    }
}
