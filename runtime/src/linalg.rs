//! The factorisation of Φ_d*: LU with partial pivoting, dense or after a block
//! elimination of the statically pivoted rows of E ([`Factorisation`]), with a
//! Hager/Higham 1-norm condition estimator, on nalgebra storage of any dimension (stack
//! only for `Const` sizes).

// Index loops read best in these triangular kernels.
#![allow(clippy::needless_range_loop)]

use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, Dim, OMatrix, OVector, U1};

use crate::dense::{lu_factor, lu_solve};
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

/// Threshold of the static pivots of [`Lu::block`]: a pivot must be at least this
/// fraction of the largest entry of its column among the rows not yet eliminated, the
/// threshold partial pivoting of sparse direct solvers (0.1 is UMFPACK's default), which
/// bounds every multiplier by 1/0.1 = 10.
pub(crate) const STATIC_PIVOT_THRESHOLD: f64 = 0.1;

/// y ← y − α x.
#[inline]
fn axpy(y: &mut [f64], x: &[f64], alpha: f64) {
    for (y, x) in y.iter_mut().zip(x) {
        *y -= x * alpha;
    }
}

/// How Φ_d* is factorised ([`crate::TangentOptions::factorisation`],
/// [`crate::InnerOptions::factorisation`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Factorisation {
    /// Block elimination (the default, chosen by measurement: docs/benchmarks.md): the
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

/// The dense LU: P A = L U of a square matrix, L unit lower triangular and U upper triangular stored
/// together; `ipiv[k]` is the row swapped with row k at step k (LAPACK convention).
#[derive(Debug, Clone)]
struct DenseLu<D: Dim>
where
    DefaultAllocator: Allocator<D, D> + Allocator<D>,
{
    lu: OMatrix<f64, D, D>,
    ipiv: OVector<usize, D>,
    /// First step whose pivot column was exactly zero.
    zero_pivot: Option<usize>,
    /// 1-norm of the factorised matrix.
    norm1: f64,
}

impl<D: Dim> DenseLu<D>
where
    DefaultAllocator: Allocator<D, D> + Allocator<D>,
{
    /// Factorises `a` (consumed). Entries must be finite.
    fn new(mut a: OMatrix<f64, D, D>) -> Self {
        let (d, _) = a.shape_generic();
        let n = d.value();
        let mut norm1 = 0.0_f64;
        for j in 0..n {
            let s: f64 = a.column(j).iter().map(|x| x.abs()).sum();
            norm1 = norm1.max(s);
        }
        let mut ipiv = OVector::<usize, D>::from_element_generic(d, U1, 0);
        let zero_pivot = lu_factor(a.as_mut_slice(), n, n, |j| j, ipiv.as_mut_slice());
        DenseLu {
            lu: a,
            ipiv,
            zero_pivot,
            norm1,
        }
    }

    /// The order n.
    fn n(&self) -> usize {
        self.lu.nrows()
    }

    /// The dimension of the factorised matrix.
    fn dim(&self) -> D {
        self.lu.shape_generic().0
    }

    /// Step of the first exactly zero pivot column, if any (then the solves are invalid).
    fn zero_pivot(&self) -> Option<usize> {
        self.zero_pivot
    }

    /// Solves A x = b in place (`b.len() == n`).
    fn solve_in_place(&self, b: &mut [f64]) {
        lu_solve(self.lu.as_slice(), self.n(), self.ipiv.as_slice(), b, 1);
    }

    /// Solves Aᵀ x = b in place (Aᵀ = Uᵀ Lᵀ P).
    fn solve_transpose_in_place(&self, b: &mut [f64]) {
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
            for k in i + 1..n {
                s -= self.lu[(k, i)] * b[k];
            }
            b[i] = s;
        }
        for k in (0..n).rev() {
            b.swap(k, self.ipiv[k]);
        }
    }

    /// A unit-norm vector z with A z = 0 when a pivot is exactly zero: with k the first
    /// zero pivot, z = [−U₁₁⁻¹ U[0..k, k]; 1; 0].
    fn exact_null_vector(&self, k: usize, z: &mut [f64]) {
        z.iter_mut().for_each(|x| *x = 0.0);
        z[k] = 1.0;
        for i in (0..k).rev() {
            let mut s = -self.lu[(i, k)];
            for j in i + 1..k {
                s -= self.lu[(i, j)] * z[j];
            }
            z[i] = s / self.lu[(i, i)];
        }
    }

    /// ‖|L||U|‖₁ / ‖A‖₁ (see [`Lu::growth`]).
    fn growth(&self) -> f64 {
        let n = self.n();
        let mut s = OVector::<f64, D>::from_element_generic(self.dim(), U1, 1.0);
        for j in 0..n {
            for i in j + 1..n {
                s[j] += self.lu[(i, j)].abs();
            }
        }
        let mut m = 0.0_f64;
        for j in 0..n {
            let c: f64 = (0..=j).map(|k| s[k] * self.lu[(k, j)].abs()).sum();
            m = m.max(c);
        }
        if self.norm1 == 0.0 {
            1.0
        } else {
            m / self.norm1
        }
    }
}

/// The block elimination of [`Factorisation::Block`] on a Φ_d*-shaped matrix, in place
/// (no data is moved): static step k pivots on (`rows[k]`, `cols[k]`); the Schur
/// complement lives in the physical rows 0..ny (E's first two row groups) and the
/// columns `ycols[0..ny]` (u and q), factorised there with partial pivoting (whole-row
/// swaps among rows 0..ny, `ipiv`). With positions ordered [static, Schur], this is
/// P A Q = L U: L's static column k holds its non-zeros in the rows `l_lo[k]..l_hi[k]`
/// (< ny) of column `cols[k]`, U's static row k its Schur-position non-zeros in
/// `u_lo[k]..u_hi[k]`, and non-zeros in later static columns only when `u_static[k]`.
#[derive(Debug, Clone)]
struct BlockLu<D: Dim>
where
    DefaultAllocator: Allocator<D, D> + Allocator<D>,
{
    a: OMatrix<f64, D, D>,
    rows: OVector<usize, D>,
    cols: OVector<usize, D>,
    ycols: OVector<usize, D>,
    ipiv: OVector<usize, D>,
    l_lo: OVector<usize, D>,
    l_hi: OVector<usize, D>,
    u_lo: OVector<usize, D>,
    u_hi: OVector<usize, D>,
    u_static: OVector<bool, D>,
    ns: usize,
    ny: usize,
    /// First Schur-complement step whose pivot column was exactly zero.
    zero_pivot: Option<usize>,
    norm1: f64,
}

/// The elimination order of a [`BlockLu`] (its fields of the same names).
#[derive(Debug, Clone)]
struct Plan<D: Dim>
where
    DefaultAllocator: Allocator<D>,
{
    rows: OVector<usize, D>,
    cols: OVector<usize, D>,
    ycols: OVector<usize, D>,
    l_lo: OVector<usize, D>,
    l_hi: OVector<usize, D>,
    u_static: OVector<bool, D>,
    ns: usize,
    ny: usize,
}

/// `(&mut column dst, &column src)` of a column-major n × n slice (dst ≠ src).
fn two_cols(a: &mut [f64], n: usize, dst: usize, src: usize) -> (&mut [f64], &[f64]) {
    if dst > src {
        let (l, r) = a.split_at_mut(dst * n);
        (&mut r[..n], &l[src * n..src * n + n])
    } else {
        let (l, r) = a.split_at_mut(src * n);
        (&mut l[dst * n..dst * n + n], &r[..n])
    }
}

impl<D: Dim> BlockLu<D>
where
    DefaultAllocator: Allocator<D, D> + Allocator<D>,
{
    /// The elimination order of `a` for `dims`, or `None` when a static pivot fails the
    /// test of [`Factorisation::Block`] (`a` is only read: the fallback factorises it).
    fn plan(a: &OMatrix<f64, D, D>, dims: &Dims) -> Option<Plan<D>> {
        let (d, _) = a.shape_generic();
        let n = d.value();
        let [u, f, t, q, e] = dims.d_offsets();
        let [r1, r2, r3, r4, r5] = dims.row_offsets();
        let (n_u, n_c, n_q, n_s) = (dims.n_u, dims.n_c, dims.n_q, dims.n_s);
        let ns = n_s + n_q + n_c;
        let ny = n_u + n_q;
        if dims.n_d() != n || r1 != 0 || r2 != n_u || ns == 0 {
            return None;
        }
        let z = OVector::<usize, D>::from_element_generic(d, U1, 0);
        let (mut rows, mut cols, mut ycols) = (z.clone(), z.clone(), z.clone());
        let mut k = 0;
        for (r0, c0, len) in [(r5, e, n_s), (r4, t, n_q), (r3, f, n_c)] {
            for j in 0..len {
                rows[k] = r0 + j;
                cols[k] = c0 + j;
                k += 1;
            }
        }
        for j in 0..n_u {
            ycols[j] = u + j;
        }
        for j in 0..n_q {
            ycols[n_u + j] = q + j;
        }
        let (mut l_lo, mut l_hi) = (z.clone(), z.clone());
        let mut u_static = OVector::<bool, D>::from_element_generic(d, U1, false);
        {
            // The static pivots' test, on A: each pivot non-zero and at least
            // STATIC_PIVOT_THRESHOLD × its column's largest entry among the rows not yet
            // eliminated; no non-zero below it in a static row (L's static columns live
            // in the Schur rows); and a step with a non-zero below its pivot has none
            // right of it among the static columns. The last two make every static step
            // update the Schur block only, so the test on A is the test on the
            // partially eliminated matrix.
            let s = a.as_slice();
            for k in 0..ns {
                let (r, c) = (rows[k], cols[k]);
                let col = &s[c * n..c * n + n];
                let piv = col[r].abs();
                let mut colmax = 0.0_f64;
                let (mut lo, mut hi) = (ny, 0);
                for (i, v) in col[..ny].iter().enumerate() {
                    if *v != 0.0 {
                        colmax = colmax.max(v.abs());
                        lo = lo.min(i);
                        hi = i + 1;
                    }
                }
                if piv == 0.0
                    || piv < STATIC_PIVOT_THRESHOLD * colmax
                    || rows.as_slice()[k + 1..ns].iter().any(|&ri| col[ri] != 0.0)
                {
                    return None;
                }
                let right = cols.as_slice()[k + 1..ns]
                    .iter()
                    .any(|&cj| s[cj * n + r] != 0.0);
                if right && lo < hi {
                    return None;
                }
                u_static[k] = right;
                l_lo[k] = lo.min(hi);
                l_hi[k] = hi;
            }
        }
        Some(Plan {
            rows,
            cols,
            ycols,
            l_lo,
            l_hi,
            u_static,
            ns,
            ny,
        })
    }

    /// The block elimination of `a` in the order `p` (from [`BlockLu::plan`] of `a`).
    fn new(a: OMatrix<f64, D, D>, p: Plan<D>) -> Self {
        let z = OVector::<usize, D>::from_element_generic(a.shape_generic().0, U1, 0);
        let mut b = BlockLu {
            a,
            rows: p.rows,
            cols: p.cols,
            ycols: p.ycols,
            ipiv: z.clone(),
            l_lo: p.l_lo,
            l_hi: p.l_hi,
            u_lo: z.clone(),
            u_hi: z,
            u_static: p.u_static,
            ns: p.ns,
            ny: p.ny,
            zero_pivot: None,
            norm1: 0.0,
        };
        b.factor();
        b
    }

    fn factor(&mut self) {
        let n = self.a.nrows();
        let (ns, ny) = (self.ns, self.ny);
        let a = self.a.as_mut_slice();
        self.norm1 = a
            .chunks_exact(n)
            .map(|c| c.iter().map(|x| x.abs()).sum::<f64>())
            .fold(0.0, f64::max);
        for k in 0..ns {
            let (r, c) = (self.rows[k], self.cols[k]);
            let piv = a[c * n + r];
            let (lo, hi) = (self.l_lo[k], self.l_hi[k]);
            for x in &mut a[c * n + lo..c * n + hi] {
                *x /= piv;
            }
            let (mut ulo, mut uhi) = (ny, 0);
            for jp in 0..ny {
                if a[self.ycols[jp] * n + r] != 0.0 {
                    ulo = ulo.min(jp);
                    uhi = jp + 1;
                }
            }
            self.u_lo[k] = ulo.min(uhi);
            self.u_hi[k] = uhi;
            if lo < hi {
                for jp in ulo..uhi {
                    let j = self.ycols[jp];
                    let akj = a[j * n + r];
                    if akj != 0.0 {
                        let (dst, src) = two_cols(a, n, j, c);
                        axpy(&mut dst[lo..hi], &src[lo..hi], akj);
                    }
                }
            }
        }
        // the Schur complement on (u, q): rows 0..ny, columns `ycols`
        let ycols = &self.ycols;
        self.zero_pivot = lu_factor(a, n, ny, |jp| ycols[jp], self.ipiv.as_mut_slice());
        // the row swaps moved L's static entries among the Schur rows
        for k in 0..ns {
            if self.l_lo[k] < self.l_hi[k] {
                let col = &a[self.cols[k] * n..self.cols[k] * n + ny];
                let lo = col.iter().position(|x| *x != 0.0).unwrap_or(ny);
                let hi = col.iter().rposition(|x| *x != 0.0).map_or(lo, |i| i + 1);
                self.l_lo[k] = lo;
                self.l_hi[k] = hi;
            }
        }
    }

    /// U x = t (positions), t in row space (consumed), x in column space. With
    /// `null = Some(kp)`: the null vector of a zero pivot at Schur step kp, x = 1 at
    /// that position and 0 after it (t must be 0).
    fn backward(&self, t: &mut [f64], x: &mut [f64], null: Option<usize>) {
        let n = self.a.nrows();
        let a = self.a.as_slice();
        let top = null.map_or(self.ny, |k| k + 1);
        for kp in top..self.ny {
            x[self.ycols[kp]] = 0.0;
        }
        for kp in (0..top).rev() {
            let c = self.ycols[kp];
            let xv = if null == Some(kp) {
                1.0
            } else {
                t[kp] / a[c * n + kp]
            };
            x[c] = xv;
            if xv != 0.0 {
                axpy(&mut t[..kp], &a[c * n..c * n + kp], xv);
            }
        }
        for k in (0..self.ns).rev() {
            let r = self.rows[k];
            let mut s = t[r];
            for jp in self.u_lo[k]..self.u_hi[k] {
                let j = self.ycols[jp];
                s -= a[j * n + r] * x[j];
            }
            if self.u_static[k] {
                for m in k + 1..self.ns {
                    let j = self.cols[m];
                    s -= a[j * n + r] * x[j];
                }
            }
            let c = self.cols[k];
            x[c] = s / a[c * n + r];
        }
    }

    fn solve_in_place(&self, b: &mut [f64]) {
        let n = self.a.nrows();
        let a = self.a.as_slice();
        let mut t = OVector::<f64, D>::zeros_generic(self.a.shape_generic().0, U1);
        t.copy_from_slice(b);
        let t = t.as_mut_slice();
        for kp in 0..self.ny {
            t.swap(kp, self.ipiv[kp]);
        }
        for k in 0..self.ns {
            let yk = t[self.rows[k]];
            let (lo, hi) = (self.l_lo[k], self.l_hi[k]);
            if yk != 0.0 && lo < hi {
                let c = self.cols[k];
                axpy(&mut t[lo..hi], &a[c * n + lo..c * n + hi], yk);
            }
        }
        for kp in 0..self.ny {
            let v = t[kp];
            if v != 0.0 {
                let c = self.ycols[kp];
                let (_, tail) = t.split_at_mut(kp + 1);
                axpy(
                    &mut tail[..self.ny - kp - 1],
                    &a[c * n + kp + 1..c * n + self.ny],
                    v,
                );
            }
        }
        self.backward(t, b, None);
    }

    fn solve_transpose_in_place(&self, b: &mut [f64]) {
        let n = self.a.nrows();
        let (ns, ny) = (self.ns, self.ny);
        let a = self.a.as_slice();
        let mut zv = OVector::<f64, D>::zeros_generic(self.a.shape_generic().0, U1);
        let z = zv.as_mut_slice();
        // Uᵀ z = b (positions): the static rows are the physical rows ny..n
        for k in 0..ns {
            let c = self.cols[k];
            let col = &a[c * n..c * n + n];
            let s = b[c] - dot(&col[ny..], &z[ny..]);
            z[self.rows[k]] = s / col[self.rows[k]];
        }
        for kp in 0..ny {
            let c = self.ycols[kp];
            let col = &a[c * n..c * n + n];
            let s = b[c] - dot(&col[ny..], &z[ny..]) - dot(&col[..kp], &z[..kp]);
            z[kp] = s / col[kp];
        }
        // Lᵀ w = z (backward)
        for kp in (0..ny).rev() {
            let c = self.ycols[kp];
            z[kp] -= dot(&a[c * n + kp + 1..c * n + ny], &z[kp + 1..ny]);
        }
        for k in (0..ns).rev() {
            let c = self.cols[k];
            let (lo, hi) = (self.l_lo[k], self.l_hi[k]);
            z[self.rows[k]] -= dot(&a[c * n + lo..c * n + hi], &z[lo..hi]);
        }
        for kp in (0..ny).rev() {
            z.swap(kp, self.ipiv[kp]);
        }
        b.copy_from_slice(z);
    }

    fn exact_null_vector(&self, kp: usize, z: &mut [f64]) {
        let mut t = OVector::<f64, D>::zeros_generic(self.a.shape_generic().0, U1);
        self.backward(t.as_mut_slice(), z, Some(kp));
        let _ = &mut t;
    }

    /// ‖|L||U|‖₁ / ‖A‖₁ (see [`Lu::growth`]).
    fn growth(&self) -> f64 {
        let n = self.a.nrows();
        let (ns, ny) = (self.ns, self.ny);
        let a = self.a.as_slice();
        // s_pos: column sums of |L| (unit diagonal), by position
        let mut sv = OVector::<f64, D>::from_element_generic(self.a.shape_generic().0, U1, 1.0);
        let s = sv.as_mut_slice();
        for k in 0..ns {
            let c = self.cols[k];
            s[k] += a[c * n + self.l_lo[k]..c * n + self.l_hi[k]]
                .iter()
                .map(|x| x.abs())
                .sum::<f64>();
        }
        for kp in 0..ny {
            let c = self.ycols[kp];
            s[ns + kp] += a[c * n + kp + 1..c * n + ny]
                .iter()
                .map(|x| x.abs())
                .sum::<f64>();
        }
        // |U| column by column: static rows (position m, physical rows[m]) and Schur
        // rows (position ns + i, physical i)
        let mut m = 0.0_f64;
        for j in 0..ns + ny {
            let (c, top) = if j < ns {
                (self.cols[j], 0)
            } else {
                (self.ycols[j - ns], j - ns + 1)
            };
            let last_static = if j < ns { j + 1 } else { ns };
            let mut v = 0.0;
            for p in 0..last_static {
                v += s[p] * a[c * n + self.rows[p]].abs();
            }
            for i in 0..top {
                v += s[ns + i] * a[c * n + i].abs();
            }
            m = m.max(v);
        }
        if self.norm1 == 0.0 {
            1.0
        } else {
            m / self.norm1
        }
    }
}

#[derive(Debug, Clone)]
enum Inner<D: Dim>
where
    DefaultAllocator: Allocator<D, D> + Allocator<D>,
{
    Dense(DenseLu<D>),
    Block(BlockLu<D>),
}

/// An LU factorisation of a square matrix, P A Q = L U (L unit lower triangular, U
/// upper triangular), with a Hager/Higham condition estimate: the dense LU with partial
/// pivoting ([`Lu::new`]) or, for a Φ_d*, the block elimination of
/// [`Factorisation::Block`] ([`Lu::phi_d`]). Storage is of the matrix's dimension, on
/// the stack for `Const` sizes; the block elimination works in the matrix's own storage.
#[derive(Debug, Clone)]
pub struct Lu<D: Dim>(Inner<D>)
where
    DefaultAllocator: Allocator<D, D> + Allocator<D>;

impl<D: Dim> Lu<D>
where
    DefaultAllocator: Allocator<D, D> + Allocator<D>,
{
    /// Factorises `a` (consumed) by dense LU with partial pivoting. Entries must be
    /// finite.
    pub fn new(a: OMatrix<f64, D, D>) -> Self {
        Lu(Inner::Dense(DenseLu::new(a)))
    }

    /// Factorises the Φ_d*-shaped matrix `a` (consumed; rows in the order of
    /// [`Dims::row_offsets`], columns in that of [`Dims::d_offsets`], any row and
    /// column scaling) by `how` (see [`Factorisation`], whose fallback rule applies).
    /// Entries must be finite.
    pub fn phi_d(a: OMatrix<f64, D, D>, dims: &Dims, how: Factorisation) -> Self {
        match how {
            Factorisation::Dense => Lu::new(a),
            Factorisation::Block => match BlockLu::plan(&a, dims) {
                Some(p) => Lu(Inner::Block(BlockLu::new(a, p))),
                None => Lu::new(a),
            },
        }
    }

    /// The factorisation used: [`Factorisation::Block`] when the static pivots were
    /// taken, [`Factorisation::Dense`] for the dense LU (asked for, or the fallback).
    pub fn factorisation(&self) -> Factorisation {
        match &self.0 {
            Inner::Dense(_) => Factorisation::Dense,
            Inner::Block(_) => Factorisation::Block,
        }
    }

    /// The order n.
    pub fn n(&self) -> usize {
        match &self.0 {
            Inner::Dense(l) => l.n(),
            Inner::Block(b) => b.a.nrows(),
        }
    }

    fn dim(&self) -> D {
        match &self.0 {
            Inner::Dense(l) => l.dim(),
            Inner::Block(b) => b.a.shape_generic().0,
        }
    }

    fn norm1(&self) -> f64 {
        match &self.0 {
            Inner::Dense(l) => l.norm1,
            Inner::Block(b) => b.norm1,
        }
    }

    /// Step of the first exactly zero pivot column, if any (then the solves are invalid).
    pub fn zero_pivot(&self) -> Option<usize> {
        match &self.0 {
            Inner::Dense(l) => l.zero_pivot(),
            Inner::Block(b) => b.zero_pivot.map(|k| b.ns + k),
        }
    }

    /// Solves A x = b in place (`b.len() == n`).
    pub fn solve_in_place(&self, b: &mut [f64]) {
        match &self.0 {
            Inner::Dense(l) => l.solve_in_place(b),
            Inner::Block(l) => l.solve_in_place(b),
        }
    }

    /// Solves Aᵀ x = b in place.
    pub fn solve_transpose_in_place(&self, b: &mut [f64]) {
        match &self.0 {
            Inner::Dense(l) => l.solve_transpose_in_place(b),
            Inner::Block(l) => l.solve_transpose_in_place(b),
        }
    }

    fn exact_null_vector(&self, k: usize, z: &mut [f64]) {
        match &self.0 {
            Inner::Dense(l) => l.exact_null_vector(k, z),
            Inner::Block(b) => b.exact_null_vector(k - b.ns, z),
        }
    }

    /// ‖|L||U|‖₁ / ‖A‖₁, the growth of the factorisation: the computed solutions solve
    /// (A + δA) x = b with ‖δA‖₁ ≤ γ_3n · growth · ‖A‖₁, γ_3n = 3nε / (1 − 3nε)
    /// (Higham, *Accuracy and Stability of Numerical Algorithms*, 2nd ed., Thm. 9.4).
    pub fn growth(&self) -> f64 {
        match &self.0 {
            Inner::Dense(l) => l.growth(),
            Inner::Block(b) => b.growth(),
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
        if let Some(k) = self.zero_pivot() {
            self.exact_null_vector(k, near_null);
            return 0.0;
        }
        if self.norm1() == 0.0 {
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
        let r = 1.0 / (self.norm1() * est);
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
            // both estimate the same condition number: never above the truth (the
            // estimate of ‖A⁻¹‖₁ is ‖A⁻¹x‖₁ for some ‖x‖₁ = 1), and within the factor 10
            // that Higham (1988) reports it practically never exceeds
            let mut z = nalgebra::DVector::zeros(n);
            let exact = 1.0 / kappa;
            for lu in [&block, &dense] {
                let r = lu.rcond(z.as_mut_slice());
                assert!(
                    r >= exact * (1.0 - 1e-12) && r <= 10.0 * exact,
                    "{r} vs {exact}"
                );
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
