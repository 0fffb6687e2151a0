//! Errors of the solvers.

use core::fmt;

/// Up to four indices into φ_d, most involved in a near-null vector of Φ_d*
/// (largest first). See [`RuntimeError::Singular`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct DominantVariables {
    indices: [usize; 4],
    len: usize,
}

impl DominantVariables {
    /// The indices into φ_d, most involved first.
    pub fn as_slice(&self) -> &[usize] {
        &self.indices[..self.len]
    }

    /// The `len` indices of the entries of `v` with the largest magnitude (at most 4).
    pub(crate) fn from_vector(v: &[f64]) -> Self {
        let mut out = DominantVariables {
            indices: [0; 4],
            len: 0,
        };
        let mut mags = [0.0_f64; 4];
        for (j, &x) in v.iter().enumerate() {
            let a = if x.is_finite() { x.abs() } else { f64::MAX };
            // Insertion into the sorted top-4 list.
            let mut pos = out.len;
            while pos > 0 && mags[pos - 1] < a {
                pos -= 1;
            }
            if pos < 4 {
                let last = if out.len < 4 { out.len } else { 3 };
                let mut k = last;
                while k > pos {
                    mags[k] = mags[k - 1];
                    out.indices[k] = out.indices[k - 1];
                    k -= 1;
                }
                mags[pos] = a;
                out.indices[pos] = j;
                if out.len < 4 {
                    out.len += 1;
                }
            }
        }
        out
    }
}

impl fmt::Display for DominantVariables {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (k, i) in self.as_slice().iter().enumerate() {
            if k > 0 {
                f.write_str(", ")?;
            }
            write!(f, "φ_d[{i}]")?;
        }
        Ok(())
    }
}

/// Everything that can go wrong in the solvers.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum RuntimeError {
    /// The model produced (or was given) NaN or ±∞: `what` names the quantity
    /// (`"residual"`, `"jacobian_d"`, `"jacobian_i"`, `"phi_d"`, `"phi_i"`, ...) and `index`
    /// the offending entry (column-major for matrices), at the current point.
    #[error("non-finite value in {what}[{index}]")]
    NonFinite {
        /// The quantity.
        what: &'static str,
        /// The entry (column-major for matrices).
        index: usize,
    },
    /// Φ_d* (eq. 32) is singular or too ill-conditioned to give the canonical form
    /// (eq. 33): `rcond` is the estimated reciprocal 1-norm condition number of the scaled
    /// Φ_d* (rows / residual scale, columns × variable scale); `variables` are the φ_d
    /// entries dominating the near-null vector, i.e. the directions the equilibrium
    /// equations do not determine.
    #[error("Φ_d* is singular (rcond ≈ {rcond:e}); undetermined directions: {variables}")]
    Singular {
        /// Estimated reciprocal condition number of the scaled Φ_d*.
        rcond: f64,
        /// Indices into φ_d most involved in the near-null vector.
        variables: DominantVariables,
    },
    /// A vector, matrix or list has the wrong size.
    #[error("{what}: expected {expected} values, found {found}")]
    DimensionMismatch {
        /// The quantity.
        what: &'static str,
        /// The expected size.
        expected: usize,
        /// The size given.
        found: usize,
    },
    /// The regulation target is unusable (non-finite, zero, an index out of range, a
    /// negative weight...).
    #[error("invalid target: {what} (entry {index})")]
    InvalidTarget {
        /// What is wrong.
        what: &'static str,
        /// The offending entry.
        index: usize,
    },
    /// The model's data is unusable (a non-positive scale, crossed bounds...).
    #[error("invalid model data: {what} (entry {index})")]
    InvalidModel {
        /// What is wrong.
        what: &'static str,
        /// The offending entry.
        index: usize,
    },
    /// A start value of a regulated parameter lies outside its bounds.
    #[error("φ_i[{index}] = {value} is outside its bounds [{lower}, {upper}]")]
    OutOfBounds {
        /// Index into φ_i.
        index: usize,
        /// The value given.
        value: f64,
        /// Lower bound.
        lower: f64,
        /// Upper bound.
        upper: f64,
    },
    /// A solver option is out of its domain.
    #[error("invalid option: {what}")]
    InvalidOption {
        /// The option.
        what: &'static str,
    },
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dominant_variables_sorted() {
        let d = DominantVariables::from_vector(&[0.1, -5.0, 0.0, 3.0, 2.0, -4.0]);
        assert_eq!(d.as_slice(), &[1, 5, 3, 4]);
        let d = DominantVariables::from_vector(&[1.0, 2.0]);
        assert_eq!(d.as_slice(), &[1, 0]);
    }
}
