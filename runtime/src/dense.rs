//! The dense kernels of the solvers, in place on column-major slices (`a[i + j * n]`),
//! for matrices whose size is known only at run time but whose storage is allocated
//! once by the caller (no heap, no std): the one LU with partial pivoting of the runtime
//! ([`lu_factor`], [`lu_solve`]; the dense Φ_d* factorisation, the Schur complement of
//! the block elimination and the stability test's elimination all run on it, and
//! [`crate::Lu::rcond`] estimates its condition), the one-sided Jacobi SVD of the outer
//! loop's steps ([`jacobi_svd`]) and the eigenvalues of a symmetric matrix by the cyclic
//! Jacobi method ([`jacobi_eigenvalues`], the stability test).

// The SVD and the eigenvalues serve the regulation and the stability test, which need
// the feature `alloc` (the kernels themselves allocate nothing).
//
// Index loops read best in these dense kernels.
#![allow(clippy::needless_range_loop)]

#[cfg(feature = "alloc")]
use crate::linalg::sqrt;

/// Sum of squares (the squared Euclidean norm).
#[cfg(feature = "alloc")]
pub(crate) fn norm_sq(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum()
}

/// Columns shorter than this fraction of ‖A‖_F count as zero in the Jacobi SVD.
#[cfg(feature = "alloc")]
const NEGLIGIBLE: f64 = 1e-14;

/// P A = L U in place, with partial pivoting, for the `ny × ny` matrix whose column k is
/// the column `col(k)` of the column-major `a` (leading dimension `n`, rows 0..ny): L
/// unit lower triangular below the diagonal, U on and above it; `ipiv[k]` the row
/// swapped with row k at step k (the LAPACK convention), whole rows (all `n` columns of
/// `a`) being swapped. The dense LU is `ny = n`, `col(k) = k`; the Schur complement of
/// the block elimination ([`crate::Factorisation::Block`]) is its rows 0..ny in the
/// (u, q) columns. A step whose pivot column is exactly zero is skipped (the matrix is
/// singular; the solves are then invalid) and the first such step is returned.
pub(crate) fn lu_factor(
    a: &mut [f64],
    n: usize,
    ny: usize,
    col: impl Fn(usize) -> usize,
    ipiv: &mut [usize],
) -> Option<usize> {
    let mut zero = None;
    for k in 0..ny {
        let c = col(k);
        let mut p = k;
        let mut best = a[k + c * n].abs();
        for i in k + 1..ny {
            let v = a[i + c * n].abs();
            if v > best {
                best = v;
                p = i;
            }
        }
        ipiv[k] = p;
        if best == 0.0 {
            zero = zero.or(Some(k));
            continue;
        }
        if p != k {
            for j in 0..n {
                a.swap(k + j * n, p + j * n);
            }
        }
        let piv = a[k + c * n];
        for i in k + 1..ny {
            a[i + c * n] /= piv;
        }
        for jp in k + 1..ny {
            let j = col(jp);
            let akj = a[k + j * n];
            if akj != 0.0 {
                for i in k + 1..ny {
                    let l = a[i + c * n];
                    a[i + j * n] -= l * akj;
                }
            }
        }
    }
    zero
}

/// Solves A X = B in place for the `n × m` column-major `b`, with `lu` and `ipiv` from
/// the dense [`lu_factor`] (`ny = n`, `col(k) = k`) without a zero pivot.
pub(crate) fn lu_solve(lu: &[f64], n: usize, ipiv: &[usize], b: &mut [f64], m: usize) {
    for c in 0..m {
        let x = &mut b[c * n..(c + 1) * n];
        for k in 0..n {
            x.swap(k, ipiv[k]);
        }
        // L y = P b (unit diagonal)
        for j in 0..n {
            let xj = x[j];
            if xj != 0.0 {
                for i in j + 1..n {
                    x[i] -= lu[i + j * n] * xj;
                }
            }
        }
        // U x = y
        for j in (0..n).rev() {
            x[j] /= lu[j + j * n];
            let xj = x[j];
            if xj != 0.0 {
                for i in 0..j {
                    x[i] -= lu[i + j * n] * xj;
                }
            }
        }
    }
}

/// One-sided (Hestenes) Jacobi SVD in place: on return the columns of the `m × n`
/// column-major `a` are uᵢ σᵢ (A V = U Σ), `v` (`n × n`) is orthogonal and `s[i]` =
/// ‖aᵢ‖ = σᵢ (unsorted; n − rank of them are zero to rounding). Plane rotations
/// orthogonalise every pair of columns until none is off by more than the unit roundoff
/// relative to their norms (at most 60 sweeps; a few suffice at these sizes). A column
/// whose norm falls below [`NEGLIGIBLE`] ‖A‖_F is left alone: it is rounding noise in a
/// null direction (rank-deficient or wide A), whose rotations against another such
/// column would never settle, and leaving it is a perturbation of A below
/// 1e-14 ‖A‖_F ≤ 1e-14 √n σ_max, far below the truncation of the outer loop's steps (`RANK_TOL` σ_max).
#[cfg(feature = "alloc")]
pub(crate) fn jacobi_svd(a: &mut [f64], m: usize, n: usize, v: &mut [f64], s: &mut [f64]) {
    v[..n * n].fill(0.0);
    for k in 0..n {
        v[k + k * n] = 1.0;
    }
    let zero = NEGLIGIBLE * NEGLIGIBLE * norm_sq(&a[..m * n]);
    for _sweep in 0..60 {
        let mut rotated = false;
        for p in 0..n {
            for q in p + 1..n {
                let (mut alpha, mut beta, mut gamma) = (0.0, 0.0, 0.0);
                for i in 0..m {
                    let (x, y) = (a[i + p * m], a[i + q * m]);
                    alpha += x * x;
                    beta += y * y;
                    gamma += x * y;
                }
                if gamma == 0.0 || alpha <= zero || beta <= zero {
                    continue;
                }
                if gamma.abs() <= f64::EPSILON * sqrt(alpha) * sqrt(beta) {
                    continue;
                }
                rotated = true;
                // the rotation that zeroes the (p, q) entry of AᵀA
                let zeta = (beta - alpha) / (2.0 * gamma);
                let t = if zeta.abs() > 1e150 {
                    0.5 / zeta
                } else {
                    zeta.signum() / (zeta.abs() + sqrt(1.0 + zeta * zeta))
                };
                let c = 1.0 / sqrt(1.0 + t * t);
                let sn = c * t;
                for i in 0..m {
                    let (x, y) = (a[i + p * m], a[i + q * m]);
                    a[i + p * m] = c * x - sn * y;
                    a[i + q * m] = sn * x + c * y;
                }
                for i in 0..n {
                    let (x, y) = (v[i + p * n], v[i + q * n]);
                    v[i + p * n] = c * x - sn * y;
                    v[i + q * n] = sn * x + c * y;
                }
            }
        }
        if !rotated {
            break;
        }
    }
    for k in 0..n {
        s[k] = sqrt(norm_sq(&a[k * m..(k + 1) * m]));
    }
}

/// The most sweeps [`jacobi_eigenvalues`] makes (convergence is quadratic: a handful
/// suffice at any size met here; the cap only bounds the work for non-finite input).
#[cfg(feature = "alloc")]
const JACOBI_SWEEPS: usize = 60;

/// The eigenvalues of the symmetric `n × n` column-major `a` by the cyclic Jacobi
/// method (Golub & Van Loan, *Matrix Computations*, §8.5), in place: on
/// return the diagonal of `a` holds them (unsorted) and its off-diagonal part is below
/// ε ‖A‖_F in Frobenius norm. `a` must be symmetric: both triangles are read, and the
/// rotations keep them equal. Every sweep applies one plane rotation per off-diagonal
/// pair (p, q) with a_pq ≠ 0, the one that zeroes it; the sweeps stop when
/// off(A) = (Σ_{p≠q} a_pq²)^{1/2} ≤ ε ‖A‖_F (‖A‖_F is invariant under the rotations).
///
/// Accuracy: the computed diagonal holds the exact eigenvalues of A + E, E the sum of
/// the rotations' rounding errors (each O(ε ‖A‖) in the two rows and columns it
/// touches) and the neglected off-diagonal part (≤ ε ‖A‖_F): a backward-stable
/// method, so |λ̂_i − λ_i| ≤ ‖E‖₂ by Weyl's inequality (tested against nalgebra's
/// symmetric QR in this module's tests).
#[cfg(feature = "alloc")]
pub(crate) fn jacobi_eigenvalues(a: &mut [f64], n: usize) {
    let fro2: f64 = a[..n * n].iter().map(|x| x * x).sum();
    let tol2 = f64::EPSILON * f64::EPSILON * fro2;
    for _sweep in 0..JACOBI_SWEEPS {
        let mut off2 = 0.0;
        for q in 0..n {
            for p in 0..n {
                if p != q {
                    off2 += a[p + q * n] * a[p + q * n];
                }
            }
        }
        // (NaN: nothing to converge to)
        if off2 <= tol2 || off2.is_nan() {
            break;
        }
        for p in 0..n {
            for q in p + 1..n {
                let apq = a[p + q * n];
                if apq == 0.0 {
                    continue;
                }
                let (app, aqq) = (a[p + p * n], a[q + q * n]);
                // J = [[c, s], [−s, c]] in the (p, q) plane with (Jᵀ A J)_pq = 0:
                // τ = (a_qq − a_pp) / (2 a_pq), t = tan θ the smaller root of
                // t² + 2τt − 1 = 0
                let tau = (aqq - app) / (2.0 * apq);
                let t = if tau.abs() > 1e150 {
                    0.5 / tau
                } else {
                    let sg = if tau >= 0.0 { 1.0 } else { -1.0 };
                    sg / (tau.abs() + sqrt(1.0 + tau * tau))
                };
                let c = 1.0 / sqrt(1.0 + t * t);
                let s = t * c;
                for k in 0..n {
                    if k != p && k != q {
                        let (akp, akq) = (a[k + p * n], a[k + q * n]);
                        let (bp, bq) = (c * akp - s * akq, s * akp + c * akq);
                        a[k + p * n] = bp;
                        a[p + k * n] = bp;
                        a[k + q * n] = bq;
                        a[q + k * n] = bq;
                    }
                }
                a[p + p * n] = app - t * apq;
                a[q + q * n] = aqq + t * apq;
                a[p + q * n] = 0.0;
                a[q + p * n] = 0.0;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DMatrix;

    /// A reproducible pseudo-random symmetric matrix (entries in [−1, 1]) with the
    /// diagonal scaled by `grade^i` (graded matrices, as D H D is when lengths and
    /// angles are mixed).
    fn symmetric(n: usize, seed: u64, grade: f64) -> DMatrix<f64> {
        let mut s = seed;
        let mut next = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        };
        let mut a = DMatrix::from_fn(n, n, |_, _| next());
        a = &a + a.transpose();
        let d = DMatrix::from_fn(n, n, |i, j| if i == j { grade.powi(i as i32) } else { 0.0 });
        &d * a * &d
    }

    /// The Jacobi eigenvalues against nalgebra's (Householder tridiagonalisation and
    /// implicit symmetric QR). Both are backward stable: each computed spectrum is the
    /// exact spectrum of A + E with ‖E‖₂ ≈ ε ‖A‖₂ in Golub & Van Loan's error analyses
    /// of the two methods (*Matrix Computations*, §8.3 and §8.5); bounded here as
    /// ‖E‖₂ ≤ 4 n ε ‖A‖₂, the factor n for the O(n) rotations or reflections that touch
    /// each entry. By Weyl's inequality the sorted spectra then differ by at most
    /// c n ε ‖A‖₂ with c = 2 · 4 = 8. Cases: random (indefinite), the same under a
    /// diagonal scaling spanning six orders of magnitude (graded, as D H D is when
    /// lengths and angles mix), a triple eigenvalue, diagonal, 1 × 1 and rank one.
    #[test]
    fn jacobi_matches_symmetric_qr() {
        let mut cases: Vec<DMatrix<f64>> = Vec::new();
        for (k, n) in [2usize, 3, 5, 9, 12, 21, 30].into_iter().enumerate() {
            cases.push(symmetric(n, 17 + k as u64, 1.0));
            cases.push(symmetric(n, 91 + k as u64, 10f64.powf(6.0 / n as f64)));
        }
        // repeated eigenvalue: Q diag(1, 1, 1, −2, 5) Qᵀ with an orthogonal Q
        let q = symmetric(5, 3, 1.0).qr().q();
        let d =
            DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![1.0, 1.0, 1.0, -2.0, 5.0]));
        cases.push(&q * d * q.transpose());
        cases.push(DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![
            3.0, -1.0, 0.0, 2.0,
        ])));
        cases.push(DMatrix::from_element(1, 1, -4.5));
        let v = nalgebra::DVector::from_fn(6, |i, _| i as f64 - 2.5);
        cases.push(&v * v.transpose());
        let mut worst = 0.0_f64;
        for a in cases {
            let n = a.nrows();
            let mut w = a.as_slice().to_vec();
            jacobi_eigenvalues(&mut w, n);
            let mut got: Vec<f64> = (0..n).map(|i| w[i + i * n]).collect();
            got.sort_by(f64::total_cmp);
            let mut want: Vec<f64> = a.clone().symmetric_eigenvalues().iter().copied().collect();
            want.sort_by(f64::total_cmp);
            let norm2 = want.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
            let tol = 8.0 * n as f64 * f64::EPSILON * norm2;
            for (g, e) in got.iter().zip(&want) {
                assert!((g - e).abs() <= tol, "n = {n}: {got:?} vs {want:?}");
                worst = worst.max((g - e).abs() / (n as f64 * f64::EPSILON * norm2.max(1e-300)));
            }
            // the off-diagonal part left is below ε ‖A‖_F
            let off: f64 = (0..n)
                .flat_map(|j| (0..n).map(move |i| (i, j)))
                .filter(|(i, j)| i != j)
                .map(|(i, j)| w[i + j * n] * w[i + j * n])
                .sum();
            assert!(off.sqrt() <= f64::EPSILON * a.norm());
        }
        println!("largest |λ̂ − λ| / (n ε ‖A‖₂): {worst:.3}");
    }

    /// The LU solve reproduces X with A X = B to rounding (κ(A) ε relative, κ ≈ 10 for
    /// this diagonally weighted matrix: 1e-13 is a wide bound), and a singular matrix
    /// is reported at its zero pivot.
    #[test]
    fn lu_solves_and_detects_singular() {
        let n = 7;
        let a = symmetric(n, 5, 1.0) + DMatrix::identity(n, n) * 8.0;
        let x = DMatrix::from_fn(n, 3, |i, j| (i as f64) - 2.0 * j as f64 + 0.5);
        let b = &a * &x;
        let mut lu = a.as_slice().to_vec();
        let mut ipiv = vec![0; n];
        assert_eq!(lu_factor(&mut lu, n, n, |j| j, &mut ipiv), None);
        let mut got = b.as_slice().to_vec();
        lu_solve(&lu, n, &ipiv, &mut got, 3);
        for (g, e) in got.iter().zip(x.as_slice()) {
            assert!((g - e).abs() <= 1e-13 * x.amax(), "{g} vs {e}");
        }
        let mut s = a.clone();
        s.column_mut(3).fill(0.0);
        let mut lu = s.as_slice().to_vec();
        assert_eq!(lu_factor(&mut lu, n, n, |j| j, &mut ipiv), Some(3));
    }

    /// The Jacobi SVD reproduces A = U Σ Vᵀ with orthogonal V, for tall, wide and
    /// rank-deficient matrices, to rounding (1e-13 relative: a few ulps per rotation
    /// over a handful of sweeps).
    #[test]
    fn jacobi_svd_factorises() {
        let cases: [(usize, usize, Vec<f64>); 3] = [
            (
                4,
                3,
                vec![1.0, 2.0, 0.5, -1.0, 0.3, 4.0, 2.0, 1.0, -2.0, 0.1, 0.7, 3.0],
            ),
            (2, 4, vec![1.0, 2.0, 0.5, -1.0, 0.3, 4.0, 2.0, 1.0]),
            // third column = first + second: rank 2
            (3, 3, vec![1.0, 2.0, 3.0, -1.0, 0.5, 2.0, 0.0, 2.5, 5.0]),
        ];
        for (m, n, a0) in cases {
            let mut a = a0.clone();
            let (mut v, mut s) = (vec![0.0; n * n], vec![0.0; n]);
            jacobi_svd(&mut a, m, n, &mut v, &mut s);
            let scale = a0.iter().fold(0.0_f64, |x, y| x.max(y.abs()));
            // (A V) Vᵀ = A
            for i in 0..m {
                for j in 0..n {
                    let x: f64 = (0..n).map(|k| a[i + k * m] * v[j + k * n]).sum();
                    assert!((x - a0[i + j * m]).abs() <= 1e-13 * scale, "{m}x{n}");
                }
            }
            // VᵀV = I and the columns of A V orthogonal
            for p in 0..n {
                for q in 0..n {
                    let vv: f64 = (0..n).map(|k| v[k + p * n] * v[k + q * n]).sum();
                    assert!((vv - f64::from(u8::from(p == q))).abs() <= 1e-13);
                    if p != q {
                        let aa: f64 = (0..m).map(|k| a[k + p * m] * a[k + q * m]).sum();
                        assert!(aa.abs() <= 1e-13 * scale * scale, "{m}x{n}: {aa}");
                    }
                }
            }
            let smax = s.iter().fold(0.0_f64, |a, &x| a.max(x));
            let rank = s.iter().filter(|&&x| x > 1e-12 * smax).count();
            assert_eq!(rank, m.min(n).min(if m == 3 && n == 3 { 2 } else { 3 }));
        }
    }
}
