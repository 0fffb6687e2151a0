//! In-place dense kernels on column-major slices (`a[i + j * n]`), for matrices whose
//! size is known only at run time but whose storage is allocated once by the caller:
//! LU with partial pivoting and its solve, and the eigenvalues of a symmetric matrix by
//! the cyclic Jacobi method. No heap, no std.

// Index loops read best in these dense kernels.
#![allow(clippy::needless_range_loop)]

use crate::linalg::sqrt;

/// P A = L U in place for the `n × n` column-major `a` (L unit lower triangular below
/// the diagonal, U on and above it; `ipiv[k]` the row swapped with row k at step k, the
/// LAPACK convention; whole rows are swapped). `Err(k)` at the first step whose pivot
/// column is exactly zero (the matrix is singular; `a` is left part-factorised).
pub(crate) fn lu_in_place(a: &mut [f64], n: usize, ipiv: &mut [usize]) -> Result<(), usize> {
    for k in 0..n {
        let mut p = k;
        let mut best = a[k + k * n].abs();
        for i in k + 1..n {
            let v = a[i + k * n].abs();
            if v > best {
                best = v;
                p = i;
            }
        }
        ipiv[k] = p;
        if best == 0.0 {
            return Err(k);
        }
        if p != k {
            for j in 0..n {
                a.swap(k + j * n, p + j * n);
            }
        }
        let piv = a[k + k * n];
        for i in k + 1..n {
            a[i + k * n] /= piv;
        }
        for j in k + 1..n {
            let akj = a[k + j * n];
            if akj != 0.0 {
                for i in k + 1..n {
                    let l = a[i + k * n];
                    a[i + j * n] -= l * akj;
                }
            }
        }
    }
    Ok(())
}

/// Solves A X = B in place for the `n × m` column-major `b`, with `lu` and `ipiv` from
/// [`lu_in_place`] (which returned `Ok`).
pub(crate) fn lu_solve_in_place(lu: &[f64], n: usize, ipiv: &[usize], b: &mut [f64], m: usize) {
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

/// The most sweeps [`jacobi_eigenvalues`] makes (convergence is quadratic: a handful
/// suffice at any size met here; the cap only bounds the work for non-finite input).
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
        lu_in_place(&mut lu, n, &mut ipiv).unwrap();
        let mut got = b.as_slice().to_vec();
        lu_solve_in_place(&lu, n, &ipiv, &mut got, 3);
        for (g, e) in got.iter().zip(x.as_slice()) {
            assert!((g - e).abs() <= 1e-13 * x.amax(), "{g} vs {e}");
        }
        let mut s = a.clone();
        s.column_mut(3).fill(0.0);
        let mut lu = s.as_slice().to_vec();
        assert!(lu_in_place(&mut lu, n, &mut ipiv).is_err());
    }
}
