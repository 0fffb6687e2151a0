//! The factorisation of Φ_d*: LU with partial pivoting, dense or after a block
//! elimination of the statically pivoted rows of E ([`Factorisation`]), with a
//! Hager/Higham 1-norm condition estimator, on nalgebra storage of any dimension (stack
//! only for `Const` sizes).

// Index loops read best in these triangular kernels.
#![allow(clippy::needless_range_loop)]

use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, Dim, OMatrix, OVector, U1};

use crate::model::Dims;

/// `sqrt` that works with and without std (libm through simba).
#[inline]
pub(crate) fn sqrt(x: f64) -> f64 {
    <f64 as nalgebra::ComplexField>::sqrt(x)
}

/// Index of the first non-finite entry.
pub(crate) fn first_non_finite(v: &[f64]) -> Option<usize> {
    v.iter().position(|x| !x.is_finite())
}

/// Euclidean norm of a slice.
pub(crate) fn norm2(v: &[f64]) -> f64 {
    // Scaled to avoid overflow for large entries.
    let m = norm_inf(v);
    if m == 0.0 || !m.is_finite() {
        return m;
    }
    let s: f64 = v.iter().map(|x| (x / m) * (x / m)).sum();
    m * sqrt(s)
}

/// Max-norm of a slice.
pub(crate) fn norm_inf(v: &[f64]) -> f64 {
    v.iter().fold(0.0_f64, |a, x| {
        if x.abs() > a || x.is_nan() {
            x.abs()
        } else {
            a
        }
    })
}

/// Dot product of two slices.
pub(crate) fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// The elimination order of a structured factorisation ([`Lu::block`]): the row and
/// column permutations P, Q of P A Q and how many leading steps use a static pivot.
#[derive(Debug, Clone)]
pub(crate) struct StaticOrder<D: Dim>
where
    DefaultAllocator: Allocator<D>,
{
    /// Original row at permuted position k.
    rows: OVector<usize, D>,
    /// Original column at permuted position k.
    cols: OVector<usize, D>,
    /// Steps 0..n_static pivot on the diagonal of P A Q without a search.
    n_static: usize,
}

impl<D: Dim> StaticOrder<D>
where
    DefaultAllocator: Allocator<D>,
{
    /// The block order of Φ_d* (eq. 29 with the rows of eq. 17, DESIGN.md): the rows
    /// η − Sᵀτ pivot on η, τ − K_q(Sσ − q) on τ and f − K_c p_oh on f, each with an
    /// identity in its own columns. Eliminating them in the order η, τ, f leaves the
    /// Schur complement on (u, q) in the rows w + ᵛG f and τ − Jᵀ f (n_u + #q: the
    /// Hessian of the grasp's potential energy up to scaling, DESIGN.md), which is
    /// factorised with partial pivoting. `d` must have `dims.n_d()` entries.
    pub(crate) fn phi_d(d: D, dims: &Dims) -> Self {
        let [u, f, t, q, e] = dims.d_offsets();
        let [r1, r2, r3, r4, r5] = dims.row_offsets();
        let (n_u, n_c, n_q, n_s) = (dims.n_u, dims.n_c, dims.n_q, dims.n_s);
        let mut rows = OVector::<usize, D>::from_element_generic(d, U1, 0);
        let mut cols = OVector::<usize, D>::from_element_generic(d, U1, 0);
        let mut k = 0;
        for (r0, c0, len) in [
            (r5, e, n_s),
            (r4, t, n_q),
            (r3, f, n_c),
            (r1, u, n_u),
            (r2, q, n_q),
        ] {
            for j in 0..len {
                rows[k] = r0 + j;
                cols[k] = c0 + j;
                k += 1;
            }
        }
        StaticOrder {
            rows,
            cols,
            n_static: n_s + n_q + n_c,
        }
    }
}

/// Threshold of the static pivots of [`Lu::block`]: a pivot must be at least this
/// fraction of the largest entry of its column among the rows not yet eliminated, the
/// threshold partial pivoting of sparse direct solvers (0.1 is UMFPACK's default), which
/// bounds every multiplier by 1/0.1 = 10.
pub(crate) const STATIC_PIVOT_THRESHOLD: f64 = 0.1;

/// Permutes in place so that position k holds what was at `perm[k]`, by swaps.
fn permute_by_swaps(
    perm: &[usize],
    at: &mut [usize],
    wh: &mut [usize],
    mut swap: impl FnMut(usize, usize),
) {
    for k in 0..perm.len() {
        at[k] = k;
        wh[k] = k;
    }
    for k in 0..perm.len() {
        let want = perm[k];
        let src = wh[want];
        if src != k {
            swap(k, src);
            let o = at[k];
            at[k] = want;
            at[src] = o;
            wh[want] = k;
            wh[o] = src;
        }
    }
}

/// Whether the static pivots 0..ns of P A Q (`a`, not yet eliminated) can be taken: each
/// is non-zero and at least [`STATIC_PIVOT_THRESHOLD`] × the largest entry of its column
/// in rows k..n, and no static step changes a later static pivot column (a step with a
/// non-zero below its pivot has none right of it among the static columns, so it updates
/// only the Schur complement's columns). The second condition makes the first, tested on
/// A, the test on the partially eliminated matrix.
fn static_pivots_ok<D: Dim>(a: &OMatrix<f64, D, D>, ns: usize) -> bool
where
    DefaultAllocator: Allocator<D, D>,
{
    let n = a.nrows();
    for k in 0..ns {
        let piv = a[(k, k)].abs();
        let mut colmax = 0.0_f64;
        let mut below = false;
        for i in k + 1..n {
            let v = a[(i, k)].abs();
            colmax = colmax.max(v);
            below |= v != 0.0;
        }
        if piv == 0.0 || piv < STATIC_PIVOT_THRESHOLD * colmax {
            return false;
        }
        if below && (k + 1..ns).any(|j| a[(k, j)] != 0.0) {
            return false;
        }
    }
    true
}

/// How Φ_d* is factorised ([`crate::TangentOptions::factorisation`],
/// [`crate::InnerOptions::factorisation`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Factorisation {
    /// Block elimination (the default, chosen by measurement: README, "Benchmarks"): the
    /// rows η − Sᵀτ, τ − K_q(Sσ − q) and f − K_c p_oh are eliminated first with their
    /// identity blocks as static pivots (no search), leaving the (n_u + #q)-square Schur
    /// complement on (u, q), which is factorised with partial pivoting; the zeros of Φ_d*
    /// are skipped in the elimination and in the solves. **Fallback rule**: when a static
    /// pivot is zero or smaller than 0.1 × the largest entry of its column among the rows
    /// not yet eliminated (threshold partial pivoting), or the matrix does not have the
    /// block form (an eliminated step would change a later static pivot column), the
    /// dense LU of [`Factorisation::Dense`] is used instead, exactly.
    #[default]
    Block,
    /// Dense LU with partial pivoting of the whole n_d × n_d matrix.
    Dense,
}

/// P A Q = L U of a square matrix, L unit lower triangular and U upper triangular stored
/// together (LAPACK's layout), with a Hager/Higham condition estimate.
///
/// [`Lu::new`] is the dense LU with partial pivoting (Q = I; `ipiv[k]` is the row swapped
/// with row k at step k, LAPACK's convention). [`Lu::phi_d`] factorises a Φ_d* by the
/// block elimination of [`Factorisation::Block`]: P and Q put the statically pivoted
/// rows and columns first, then the Schur complement is factorised with partial
/// pivoting. The non-zeros of L's column k lie in rows `l_lo[k]..l_hi[k]` and those of
/// U's row k (right of the diagonal) in columns `u_lo[k]..u_hi[k]`, which the solves use
/// to skip the structural zeros of the statically eliminated part. Storage is of the
/// matrix's dimension (on the stack for `Const` sizes).
#[derive(Debug, Clone)]
pub struct Lu<D: Dim>
where
    DefaultAllocator: Allocator<D, D> + Allocator<D>,
{
    lu: OMatrix<f64, D, D>,
    ipiv: OVector<usize, D>,
    /// (P, Q) as "original row / column at position k"; `None` for the identity.
    perm: Option<(OVector<usize, D>, OVector<usize, D>)>,
    /// Number of statically pivoted leading steps (0: dense).
    n_static: usize,
    l_lo: OVector<usize, D>,
    l_hi: OVector<usize, D>,
    u_lo: OVector<usize, D>,
    u_hi: OVector<usize, D>,
    /// First step whose pivot column was exactly zero.
    zero_pivot: Option<usize>,
    /// 1-norm of the factorised matrix.
    norm1: f64,
}

impl<D: Dim> Lu<D>
where
    DefaultAllocator: Allocator<D, D> + Allocator<D>,
{
    /// Factorises `a` (consumed) by dense LU with partial pivoting. Entries must be
    /// finite.
    pub fn new(a: OMatrix<f64, D, D>) -> Self {
        let (d, _) = a.shape_generic();
        let z = OVector::<usize, D>::from_element_generic(d, U1, 0);
        let mut lu = Lu {
            lu: a,
            ipiv: z.clone(),
            perm: None,
            n_static: 0,
            l_lo: z.clone(),
            l_hi: z.clone(),
            u_lo: z.clone(),
            u_hi: z,
            zero_pivot: None,
            norm1: 0.0,
        };
        lu.factor();
        lu
    }

    /// Factorises the Φ_d*-shaped matrix `a` (consumed; rows in the order of
    /// [`Dims::row_offsets`], columns in that of [`Dims::d_offsets`], any row and
    /// column scaling) by `how` (see [`Factorisation`], whose fallback rule applies).
    /// `dims` must describe `a` (`dims.n_d()` rows); entries must be finite.
    pub fn phi_d(a: OMatrix<f64, D, D>, dims: &Dims, how: Factorisation) -> Self {
        let n = a.nrows();
        if how == Factorisation::Dense || dims.n_d() != n {
            return Lu::new(a);
        }
        let order = StaticOrder::phi_d(a.shape_generic().0, dims);
        Lu::with_order(a, order)
    }

    /// Factorises P A Q with the static pivots of `order`, or falls back to
    /// [`Lu::new`] of A (see [`Factorisation::Block`]).
    pub(crate) fn with_order(mut a: OMatrix<f64, D, D>, order: StaticOrder<D>) -> Self {
        let (d, _) = a.shape_generic();
        let n = d.value();
        let mut at = OVector::<usize, D>::from_element_generic(d, U1, 0);
        let mut wh = at.clone();
        permute_by_swaps(order.rows.as_slice(), at.as_mut_slice(), wh.as_mut_slice(), |i, j| {
            a.swap_rows(i, j)
        });
        permute_by_swaps(order.cols.as_slice(), at.as_mut_slice(), wh.as_mut_slice(), |i, j| {
            a.swap_columns(i, j)
        });
        let ns = order.n_static.min(n);
        if !static_pivots_ok(&a, ns) {
            // back to A and the dense LU
            let (rows, cols) = (order.rows, order.cols);
            let mut inv = OVector::<usize, D>::from_element_generic(d, U1, 0);
            for k in 0..n {
                inv[rows[k]] = k;
            }
            permute_by_swaps(inv.as_slice(), at.as_mut_slice(), wh.as_mut_slice(), |i, j| {
                a.swap_rows(i, j)
            });
            for k in 0..n {
                inv[cols[k]] = k;
            }
            permute_by_swaps(inv.as_slice(), at.as_mut_slice(), wh.as_mut_slice(), |i, j| {
                a.swap_columns(i, j)
            });
            return Lu::new(a);
        }
        let z = OVector::<usize, D>::from_element_generic(d, U1, 0);
        let mut lu = Lu {
            lu: a,
            ipiv: z.clone(),
            perm: Some((order.rows, order.cols)),
            n_static: ns,
            l_lo: z.clone(),
            l_hi: z.clone(),
            u_lo: at,
            u_hi: wh,
            zero_pivot: None,
            norm1: 0.0,
        };
        lu.factor();
        lu
    }

    /// The elimination: static steps 0..n_static, then partial pivoting.
    fn factor(&mut self) {
        let a = &mut self.lu;
        let n = a.nrows();
        let mut norm1 = 0.0_f64;
        for j in 0..n {
            let s: f64 = a.column(j).iter().map(|x| x.abs()).sum();
            norm1 = norm1.max(s);
        }
        self.norm1 = norm1;
        let ns = self.n_static;
        for k in 0..ns {
            // Static pivot (checked by `static_pivots_ok`): eliminate only the non-zero
            // rows of column k against the non-zero columns of row k.
            self.ipiv[k] = k;
            let piv = a[(k, k)];
            let (mut lo, mut hi) = (n, k + 1);
            for i in k + 1..n {
                if a[(i, k)] != 0.0 {
                    lo = lo.min(i);
                    hi = i + 1;
                }
            }
            let lo = lo.min(hi);
            for i in lo..hi {
                a[(i, k)] /= piv;
            }
            let (mut clo, mut chi) = (n, k + 1);
            for j in k + 1..n {
                if a[(k, j)] != 0.0 {
                    clo = clo.min(j);
                    chi = j + 1;
                }
            }
            let clo = clo.min(chi);
            if lo < hi {
                for j in clo..chi {
                    let akj = a[(k, j)];
                    if akj != 0.0 {
                        for i in lo..hi {
                            let l = a[(i, k)];
                            a[(i, j)] -= l * akj;
                        }
                    }
                }
            }
            self.l_lo[k] = lo;
            self.l_hi[k] = hi;
            self.u_lo[k] = clo;
            self.u_hi[k] = chi;
        }
        for k in 0..ns {
            // the row swaps of the partial-pivoting steps move rows ns..n
            if self.l_hi[k] > ns {
                self.l_lo[k] = self.l_lo[k].min(ns);
                self.l_hi[k] = n;
            }
        }
        for k in ns..n {
            self.l_lo[k] = k + 1;
            self.l_hi[k] = n;
            self.u_lo[k] = k + 1;
            self.u_hi[k] = n;
            // Pivot search in column k.
            let mut p = k;
            let mut best = a[(k, k)].abs();
            for i in k + 1..n {
                let v = a[(i, k)].abs();
                if v > best {
                    best = v;
                    p = i;
                }
            }
            self.ipiv[k] = p;
            if best == 0.0 {
                if self.zero_pivot.is_none() {
                    self.zero_pivot = Some(k);
                }
                continue;
            }
            if p != k {
                a.swap_rows(p, k);
            }
            let piv = a[(k, k)];
            for i in k + 1..n {
                a[(i, k)] /= piv;
            }
            for j in k + 1..n {
                let akj = a[(k, j)];
                if akj != 0.0 {
                    for i in k + 1..n {
                        let l = a[(i, k)];
                        a[(i, j)] -= l * akj;
                    }
                }
            }
        }
    }

    /// The order n.
    pub fn n(&self) -> usize {
        self.lu.nrows()
    }

    /// The dimension of the factorised matrix.
    fn dim(&self) -> D {
        self.lu.shape_generic().0
    }

    /// The factorisation used: [`Factorisation::Block`] when the static pivots were
    /// taken, [`Factorisation::Dense`] for the dense LU (asked for, or the fallback).
    pub fn factorisation(&self) -> Factorisation {
        if self.n_static > 0 {
            Factorisation::Block
        } else {
            Factorisation::Dense
        }
    }

    /// Step of the first exactly zero pivot column, if any (then the solves are invalid).
    pub fn zero_pivot(&self) -> Option<usize> {
        self.zero_pivot
    }

    /// ‖|L||U|‖₁ / ‖A‖₁: the computed solutions solve (A + δA) x = b with
    /// ‖δA‖₁ ≤ γ_3n · this · ‖A‖₁, γ_3n = 3nε / (1 − 3nε) (Higham, *Accuracy and
    /// Stability of Numerical Algorithms*, Thm. 9.4): the growth of the factorisation.
    pub fn growth(&self) -> f64 {
        let n = self.n();
        if self.norm1 == 0.0 {
            return 1.0;
        }
        let d = self.dim();
        // s = eᵀ |L| (column sums of |L|, unit diagonal)
        let mut s = OVector::<f64, D>::from_element_generic(d, U1, 1.0);
        for j in 0..n {
            for i in self.l_lo[j]..self.l_hi[j] {
                s[j] += self.lu[(i, j)].abs();
            }
        }
        // the 1-norm of |L||U| is max_j Σ_k s_k |U_kj| (|L||U| ≥ 0)
        let mut m = 0.0_f64;
        for j in 0..n {
            let c: f64 = (0..=j).map(|k| s[k] * self.lu[(k, j)].abs()).sum();
            m = m.max(c);
        }
        m / self.norm1
    }

    /// Solves A x = b in place (`b.len() == n`).
    pub fn solve_in_place(&self, b: &mut [f64]) {
        match &self.perm {
            None => self.solve_permuted(b),
            Some((rows, cols)) => {
                let mut t = OVector::<f64, D>::zeros_generic(self.dim(), U1);
                for (k, x) in t.iter_mut().enumerate() {
                    *x = b[rows[k]];
                }
                self.solve_permuted(t.as_mut_slice());
                for (k, x) in t.iter().enumerate() {
                    b[cols[k]] = *x;
                }
            }
        }
    }

    /// Solves (P A Q) x = b in place.
    fn solve_permuted(&self, b: &mut [f64]) {
        let n = self.n();
        let ns = self.n_static;
        for k in ns..n {
            b.swap(k, self.ipiv[k]);
        }
        // L y = P b (unit diagonal).
        for j in 0..n {
            let bj = b[j];
            if bj != 0.0 {
                for i in self.l_lo[j]..self.l_hi[j] {
                    b[i] -= self.lu[(i, j)] * bj;
                }
            }
        }
        // U x = y: the Schur complement's columns, then the static rows.
        for j in (ns..n).rev() {
            b[j] /= self.lu[(j, j)];
            let bj = b[j];
            if bj != 0.0 {
                for i in ns..j {
                    b[i] -= self.lu[(i, j)] * bj;
                }
            }
        }
        for k in (0..ns).rev() {
            let mut s = b[k];
            for j in self.u_lo[k]..self.u_hi[k] {
                s -= self.lu[(k, j)] * b[j];
            }
            b[k] = s / self.lu[(k, k)];
        }
    }

    /// Solves Aᵀ x = b in place.
    pub fn solve_transpose_in_place(&self, b: &mut [f64]) {
        match &self.perm {
            None => self.solve_transpose_permuted(b),
            Some((rows, cols)) => {
                let mut t = OVector::<f64, D>::zeros_generic(self.dim(), U1);
                for (k, x) in t.iter_mut().enumerate() {
                    *x = b[cols[k]];
                }
                self.solve_transpose_permuted(t.as_mut_slice());
                for (k, x) in t.iter().enumerate() {
                    b[rows[k]] = *x;
                }
            }
        }
    }

    /// Solves (P A Q)ᵀ x = b in place ((P A Q)ᵀ = Uᵀ Lᵀ P_dyn).
    fn solve_transpose_permuted(&self, b: &mut [f64]) {
        let n = self.n();
        // Uᵀ y = b (forward).
        for i in 0..n {
            let mut s = b[i];
            for k in 0..i {
                s -= self.lu[(k, i)] * b[k];
            }
            b[i] = s / self.lu[(i, i)];
        }
        // Lᵀ z = y (backward, unit diagonal).
        for i in (0..n).rev() {
            let mut s = b[i];
            for k in self.l_lo[i]..self.l_hi[i] {
                s -= self.lu[(k, i)] * b[k];
            }
            b[i] = s;
        }
        for k in (self.n_static..n).rev() {
            b.swap(k, self.ipiv[k]);
        }
    }

    /// A unit-norm vector z with A z = 0 when a pivot is exactly zero: with k the first
    /// zero pivot, z = Q [−U₁₁⁻¹ U[0..k, k]; 1; 0].
    fn exact_null_vector(&self, k: usize, z: &mut [f64]) {
        let mut t = OVector::<f64, D>::zeros_generic(self.dim(), U1);
        t[k] = 1.0;
        for i in (0..k).rev() {
            let mut s = -self.lu[(i, k)];
            for j in i + 1..k {
                s -= self.lu[(i, j)] * t[j];
            }
            t[i] = s / self.lu[(i, i)];
        }
        match &self.perm {
            None => z.copy_from_slice(t.as_slice()),
            Some((_, cols)) => {
                for (i, x) in t.iter().enumerate() {
                    z[cols[i]] = *x;
                }
            }
        }
    }

    /// Estimated reciprocal 1-norm condition number 1 / (‖A‖₁ ‖A⁻¹‖₁), with ‖A⁻¹‖₁ from
    /// Hager's method as refined by Higham (1988, Alg. 4.1, with the alternative
    /// estimate on x_i = (−1)^i (1 + i/(n−1))). `near_null` receives y = A⁻¹ x for the
    /// x realising the estimate: a vector with ‖A y‖ / ‖y‖ ≈ rcond·‖A‖, i.e. a near-null
    /// vector of A. With a zero pivot, rcond = 0 and `near_null` is an exact null vector.
    pub fn rcond(&self, near_null: &mut [f64]) -> f64 {
        let n = self.n();
        if n == 0 {
            return 1.0;
        }
        if let Some(k) = self.zero_pivot {
            self.exact_null_vector(k, near_null);
            return 0.0;
        }
        if self.norm1 == 0.0 {
            return 0.0;
        }
        let d = self.dim();
        let mut x = OVector::<f64, D>::from_element_generic(d, U1, 1.0 / n as f64);
        let mut y = OVector::<f64, D>::zeros_generic(d, U1);
        let mut xi = OVector::<f64, D>::zeros_generic(d, U1);
        let mut est = 0.0_f64;
        let mut have_sign = false;
        for iter in 0..5 {
            y.copy_from(&x);
            self.solve_in_place(y.as_mut_slice());
            let e = y.iter().map(|v| v.abs()).sum::<f64>();
            if !e.is_finite() {
                near_null.copy_from_slice(y.as_slice());
                return 0.0;
            }
            if iter > 0 && e <= est {
                break;
            }
            est = e;
            near_null.copy_from_slice(y.as_slice());
            // ξ = sign(y); stop if it repeats.
            let mut same = have_sign;
            for i in 0..n {
                let s = if y[i] >= 0.0 { 1.0 } else { -1.0 };
                if s != xi[i] {
                    same = false;
                }
                xi[i] = s;
            }
            have_sign = true;
            if same && iter > 0 {
                break;
            }
            // z = A⁻ᵀ ξ, kept in `y`'s place (y is saved in `near_null`).
            y.copy_from(&xi);
            self.solve_transpose_in_place(y.as_mut_slice());
            let mut j = 0;
            let mut zmax = -1.0;
            for i in 0..n {
                if y[i].abs() > zmax {
                    zmax = y[i].abs();
                    j = i;
                }
            }
            let ztx = dot(y.as_slice(), x.as_slice());
            if iter > 0 && zmax <= ztx {
                break;
            }
            x.fill(0.0);
            x[j] = 1.0;
        }
        // Higham's alternative estimate, guarding against the cases that fool Hager's.
        for i in 0..n {
            let t = if n > 1 {
                1.0 + i as f64 / (n - 1) as f64
            } else {
                1.0
            };
            x[i] = if i % 2 == 0 { t } else { -t };
        }
        self.solve_in_place(x.as_mut_slice());
        let alt = 2.0 * x.iter().map(|v| v.abs()).sum::<f64>() / (3.0 * n as f64);
        if alt > est || !alt.is_finite() {
            est = alt;
            near_null.copy_from_slice(x.as_slice());
        }
        let r = 1.0 / (self.norm1 * est);
        if r.is_finite() { r } else { 0.0 }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix3, Matrix4, Vector3};

    #[test]
    fn lu_solves_and_transposed() {
        let a = Matrix3::new(0.0, 2.0, 1.0, 1.0, -1.0, 3.0, 4.0, 0.5, -2.0);
        let lu = Lu::new(a);
        let b = Vector3::new(1.0, 2.0, 3.0);
        let mut x = b;
        lu.solve_in_place(x.as_mut_slice());
        assert!((a * x - b).norm() < 1e-14);
        let mut x = b;
        lu.solve_transpose_in_place(x.as_mut_slice());
        assert!((a.transpose() * x - b).norm() < 1e-14);
    }

    fn norm1<const N: usize>(m: &nalgebra::SMatrix<f64, N, N>) -> f64 {
        (0..N)
            .map(|j| m.column(j).iter().map(|x| x.abs()).sum::<f64>())
            .fold(0.0, f64::max)
    }

    #[test]
    fn rcond_estimate_close_to_exact() {
        let a = Matrix4::new(
            4.0, 1.0, 0.0, 2.0, 1.0, 3.0, 1e-3, 0.0, 0.0, 2.0, 1.0, 5.0, 1.0, 0.0, 0.0, 1.0,
        );
        let inv = a.try_inverse().expect("invertible test matrix");
        let exact = 1.0 / (norm1(&a) * norm1(&inv));
        let mut z = [0.0; 4];
        let est = Lu::new(a).rcond(&mut z);
        // The estimate never exceeds the truth's inverse norm: rcond_est >= rcond, and it
        // is within a small factor in practice.
        assert!(
            est >= exact * (1.0 - 1e-12) && est <= 3.0 * exact,
            "{est} vs {exact}"
        );
    }

    #[test]
    fn rcond_singular_and_near_null() {
        // Column 2 = column 0 + column 1: exactly singular in exact arithmetic.
        let a = Matrix3::new(1.0, 2.0, 3.0, 4.0, 5.0, 9.0, 7.0, 8.0, 15.0);
        let mut z = [0.0; 3];
        let est = Lu::new(a).rcond(&mut z);
        assert!(est < 1e-14, "{est}");
        let zv = Vector3::from_column_slice(&z);
        assert!((a * zv).norm() <= 1e-12 * zv.norm());
        // A zero column gives an exact null vector.
        let a = Matrix3::new(1.0, 0.0, 3.0, 4.0, 0.0, 9.0, 7.0, 0.0, 15.0);
        let lu = Lu::new(a);
        assert_eq!(lu.zero_pivot(), Some(1));
        let est = lu.rcond(&mut z);
        assert_eq!(est, 0.0);
        let zv = Vector3::from_column_slice(&z);
        assert!((a * zv).norm() <= 1e-14 && zv[1] == 1.0);
    }

    /// A random matrix with Φ_d*'s block form (eq. 29 with E's rows, eq. 17) for `dims`:
    /// identities in the f columns of f − K_c p, the τ columns of τ − Jᵀf and
    /// τ − K_q(Sσ − q) and the η columns of η − Sᵀτ, K_q in the q columns of the latter,
    /// −Sᵀ in the τ columns of η − Sᵀτ, entries of size ~1 in the (u, f, q) blocks of
    /// the first three row groups.
    fn phi_d_like(dims: &Dims, seed: u64) -> nalgebra::DMatrix<f64> {
        let mut s = seed;
        let mut rnd = move || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let n = dims.n_d();
        let [u, f, t, q, e] = dims.d_offsets();
        let [r1, r2, r3, r4, r5] = dims.row_offsets();
        let (n_u, n_c, n_q, n_s) = (dims.n_u, dims.n_c, dims.n_q, dims.n_s);
        let mut a = nalgebra::DMatrix::<f64>::zeros(n, n);
        for (r0, nr) in [(r1, n_u), (r2, n_q), (r3, n_c)] {
            for r in r0..r0 + nr {
                for (c0, nc) in [(u, n_u), (q, n_q)] {
                    for c in c0..c0 + nc {
                        a[(r, c)] = rnd();
                    }
                }
            }
        }
        for r in (r1..r1 + n_u).chain(r2..r2 + n_q) {
            for c in f..f + n_c {
                a[(r, c)] = rnd();
            }
        }
        for j in 0..n_c {
            a[(r3 + j, f + j)] = 1.0;
        }
        for j in 0..n_q {
            a[(r2 + j, t + j)] = 1.0;
            a[(r4 + j, t + j)] = 1.0;
            a[(r4 + j, q + j)] = 1.0 + rnd().abs();
        }
        for j in 0..n_s {
            a[(r5 + j, e + j)] = 1.0;
            for k in 0..n_q {
                a[(r5 + j, t + k)] = -rnd();
            }
        }
        a
    }

    fn norm1_dyn(m: &nalgebra::DMatrix<f64>) -> f64 {
        (0..m.ncols())
            .map(|j| m.column(j).iter().map(|x| x.abs()).sum::<f64>())
            .fold(0.0, f64::max)
    }

    const RRR2D: Dims = Dims {
        n_u: 3,
        n_c: 4,
        n_q: 6,
        n_s: 3,
    };

    /// The block elimination solves A x = b and Aᵀ x = b like the dense LU: both are
    /// backward stable, (A + δA) x̂ = b with ‖δA‖₁ ≤ γ_3n g ‖A‖₁ (g = [`Lu::growth`]),
    /// so each is within κ₁ γ_3n g of the solution and they differ by at most
    /// κ₁ γ_3n (g_block + g_dense) ‖x‖₁, κ₁ from the exact inverse.
    #[test]
    fn block_solves_equal_dense() {
        for (dims, seed) in [
            (RRR2D, 1),
            (
                Dims {
                    n_u: 6,
                    n_c: 15,
                    n_q: 15,
                    n_s: 1,
                },
                2,
            ),
        ] {
            let a = phi_d_like(&dims, seed);
            let n = dims.n_d();
            let block = Lu::phi_d(a.clone(), &dims, Factorisation::Block);
            let dense = Lu::phi_d(a.clone(), &dims, Factorisation::Dense);
            assert_eq!(block.factorisation(), Factorisation::Block);
            assert_eq!(dense.factorisation(), Factorisation::Dense);
            let inv = a.clone().try_inverse().expect("invertible");
            let kappa = norm1_dyn(&a) * norm1_dyn(&inv);
            let nf = 3.0 * n as f64 * f64::EPSILON;
            let gamma = nf / (1.0 - nf);
            let tol = kappa * gamma * (block.growth() + dense.growth());
            for k in 0..3 {
                let b = nalgebra::DVector::from_fn(n, |i, _| ((i * 7 + k * 3) % 11) as f64 - 5.0);
                let (mut xb, mut xd) = (b.clone(), b.clone());
                block.solve_in_place(xb.as_mut_slice());
                dense.solve_in_place(xd.as_mut_slice());
                let scale: f64 = xd.iter().map(|x| x.abs()).sum();
                let diff: f64 = (&xb - &xd).iter().map(|x| x.abs()).sum();
                assert!(diff <= tol * scale, "{diff:e} > {tol:e} · {scale:e}");
                let (mut yb, mut yd) = (b.clone(), b.clone());
                block.solve_transpose_in_place(yb.as_mut_slice());
                dense.solve_transpose_in_place(yd.as_mut_slice());
                let scale: f64 = yd.iter().map(|x| x.abs()).sum();
                let diff: f64 = (&yb - &yd).iter().map(|x| x.abs()).sum();
                // κ₁(Aᵀ) = κ_∞(A) ≤ n κ₁(A)
                assert!(diff <= n as f64 * tol * scale, "transposed: {diff:e}");
            }
            // both estimate the same condition number: never above the truth, and
            // within Higham's factor 3 of it here
            let mut z = nalgebra::DVector::zeros(n);
            let exact = 1.0 / kappa;
            for lu in [&block, &dense] {
                let r = lu.rcond(z.as_mut_slice());
                assert!(r >= exact * (1.0 - 1e-12) && r <= 3.0 * exact, "{r} vs {exact}");
            }
        }
    }

    /// A static pivot below the threshold (0.1 × its column) makes the block elimination
    /// fall back to the dense LU, which then solves the same system.
    #[test]
    fn small_static_pivot_falls_back_to_dense() {
        let dims = RRR2D;
        let mut a = phi_d_like(&dims, 3);
        let [_, f, _, _, _] = dims.d_offsets();
        let [r1, _, r3, _, _] = dims.row_offsets();
        a[(r3, f)] = 1e-3;
        a[(r1, f)] = 0.5; // the pivot is 0.002 × its column's largest entry
        let lu = Lu::phi_d(a.clone(), &dims, Factorisation::Block);
        assert_eq!(lu.factorisation(), Factorisation::Dense);
        let b = nalgebra::DVector::from_element(dims.n_d(), 1.0);
        let mut x = b.clone();
        lu.solve_in_place(x.as_mut_slice());
        assert!((&a * &x - &b).amax() < 1e-10, "{}", (&a * &x - &b).amax());
        // an exact zero static pivot falls back too
        a[(r3, f)] = 0.0;
        assert_eq!(
            Lu::phi_d(a, &dims, Factorisation::Block).factorisation(),
            Factorisation::Dense
        );
    }

    /// A singular Schur complement is reported by the block elimination: a q column equal
    /// to a u column gives rcond at the rounding level and a near-null vector; a zero u
    /// column an exact zero pivot and an exact null vector in φ_d's order.
    #[test]
    fn block_detects_singular() {
        let dims = RRR2D;
        let n = dims.n_d();
        let [u, _, _, q, _] = dims.d_offsets();
        let mut a = phi_d_like(&dims, 4);
        let col = a.column(u).clone_owned();
        a.set_column(q + 2, &col);
        let lu = Lu::phi_d(a.clone(), &dims, Factorisation::Block);
        assert_eq!(lu.factorisation(), Factorisation::Block);
        let mut z = nalgebra::DVector::zeros(n);
        let r = lu.rcond(z.as_mut_slice());
        assert!(r < 1e-14, "{r}");
        assert!((&a * &z).norm() <= 1e-12 * norm1_dyn(&a) * z.norm());
        let mut a = phi_d_like(&dims, 5);
        a.column_mut(u + 1).fill(0.0);
        let lu = Lu::phi_d(a.clone(), &dims, Factorisation::Block);
        assert_eq!(lu.factorisation(), Factorisation::Block);
        assert!(lu.zero_pivot().is_some());
        assert_eq!(lu.rcond(z.as_mut_slice()), 0.0);
        assert_eq!(z[u + 1], 1.0);
        assert!((&a * &z).norm() <= 1e-14);
    }
}
