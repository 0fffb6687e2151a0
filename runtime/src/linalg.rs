//! Dense LU with partial pivoting and a Hager/Higham 1-norm condition estimator, on
//! nalgebra storage of any dimension (stack only for `Const` sizes).

// Index loops read best in these triangular kernels.
#![allow(clippy::needless_range_loop)]

use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, Dim, OMatrix, OVector, U1};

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

/// P A = L U of a square matrix, L unit lower triangular and U upper triangular stored
/// together; `ipiv[k]` is the row swapped with row k at step k (LAPACK convention).
#[derive(Debug, Clone)]
pub(crate) struct Lu<D: Dim>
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

impl<D: Dim> Lu<D>
where
    DefaultAllocator: Allocator<D, D> + Allocator<D>,
{
    /// Factorises `a` (consumed). Entries must be finite.
    pub(crate) fn new(mut a: OMatrix<f64, D, D>) -> Self {
        let (d, _) = a.shape_generic();
        let n = d.value();
        let mut norm1 = 0.0_f64;
        for j in 0..n {
            let s: f64 = a.column(j).iter().map(|x| x.abs()).sum();
            norm1 = norm1.max(s);
        }
        let mut ipiv = OVector::<usize, D>::from_element_generic(d, U1, 0);
        let mut zero_pivot = None;
        for k in 0..n {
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
            ipiv[k] = p;
            if best == 0.0 {
                if zero_pivot.is_none() {
                    zero_pivot = Some(k);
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
        Lu {
            lu: a,
            ipiv,
            zero_pivot,
            norm1,
        }
    }

    /// The order n.
    pub(crate) fn n(&self) -> usize {
        self.lu.nrows()
    }

    /// The dimension of the factorised matrix.
    pub(crate) fn dim(&self) -> D {
        self.lu.shape_generic().0
    }

    /// Step of the first exactly zero pivot column, if any (then the solves are invalid).
    pub(crate) fn zero_pivot(&self) -> Option<usize> {
        self.zero_pivot
    }

    /// Solves A x = b in place (`b.len() == n`).
    pub(crate) fn solve_in_place(&self, b: &mut [f64]) {
        let n = self.n();
        for k in 0..n {
            b.swap(k, self.ipiv[k]);
        }
        // L y = P b (unit diagonal).
        for j in 0..n {
            let bj = b[j];
            if bj != 0.0 {
                for i in j + 1..n {
                    b[i] -= self.lu[(i, j)] * bj;
                }
            }
        }
        // U x = y.
        for j in (0..n).rev() {
            b[j] /= self.lu[(j, j)];
            let bj = b[j];
            if bj != 0.0 {
                for i in 0..j {
                    b[i] -= self.lu[(i, j)] * bj;
                }
            }
        }
    }

    /// Solves Aᵀ x = b in place (Aᵀ = Uᵀ Lᵀ P).
    pub(crate) fn solve_transpose_in_place(&self, b: &mut [f64]) {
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

    /// Estimated reciprocal 1-norm condition number 1 / (‖A‖₁ ‖A⁻¹‖₁), with ‖A⁻¹‖₁ from
    /// Hager's method as refined by Higham (1988, Alg. 4.1, with the alternative
    /// estimate on x_i = (−1)^i (1 + i/(n−1))). `near_null` receives y = A⁻¹ x for the
    /// x realising the estimate: a vector with ‖A y‖ / ‖y‖ ≈ rcond·‖A‖, i.e. a near-null
    /// vector of A. With a zero pivot, rcond = 0 and `near_null` is an exact null vector.
    pub(crate) fn rcond(&self, near_null: &mut [f64]) -> f64 {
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
}
