//! The distances on symmetric positive-definite compliances the outer loop can minimise
//! besides the paper's weighted Frobenius distance (docs/design.md, "Distances on SPD
//! compliances"): the log-Euclidean one, r = vec(log C_g − log C_des), and the
//! affine-invariant one, r = vec(log(C_des^{-1/2} C_g C_des^{-1/2})). Both are
//! r = vec(log(A C_g A) − L) with A = I, L = log C_des or A = C_des^{-1/2}, L = 0, and
//! their Jacobians follow from the Fréchet derivative of the matrix logarithm at
//! M = A C_g A, by the Daleckii–Krein formula in M's eigenbasis M = V Λ Vᵀ:
//! D log(M)[E] = V (F ∘ (Vᵀ E V)) Vᵀ, F_ij = (log λ_i − log λ_j) / (λ_i − λ_j), and
//! F_ii = 1/λ_i (the limit, also taken through log1p for nearly equal eigenvalues).
//! Everything works on fixed arrays of n ≤ [`MAX_N`] (u has at most 6 coordinates):
//! no allocation.

// Index loops over matrix entries read best with their indices.
#![allow(clippy::needless_range_loop)]

use crate::linalg::sqrt;

/// The most coordinates of u (a spatial object pose).
pub const MAX_N: usize = 6;

/// Which distance between C_g and C_des the outer loop minimises.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Metric {
    /// The paper's ‖W_c^{1/2} vec(C_des − C_g)‖ (eq. 42), relative to the target's norm.
    #[default]
    Frobenius,
    /// ‖log C_g − log C_des‖_F: unchanged when both are scaled by one factor (a change
    /// of force unit); not by a change of length unit with angles in u.
    LogEuclidean,
    /// ‖log(C_des^{-1/2} C_g C_des^{-1/2})‖_F: unchanged by any congruence
    /// C ↦ T C Tᵀ of both (units of every coordinate, scale, a change of frame).
    AffineInvariant,
}

impl Metric {
    /// `frobenius`, `log-euclidean` or `affine-invariant`.
    pub fn name(self) -> &'static str {
        match self {
            Metric::Frobenius => "frobenius",
            Metric::LogEuclidean => "log-euclidean",
            Metric::AffineInvariant => "affine-invariant",
        }
    }

    /// The metric named `s` ([`Metric::name`]).
    pub fn from_name(s: &str) -> Option<Metric> {
        Metric::ALL.into_iter().find(|m| m.name() == s)
    }

    /// Every metric, the default first.
    pub const ALL: [Metric; 3] = [
        Metric::Frobenius,
        Metric::LogEuclidean,
        Metric::AffineInvariant,
    ];
}

/// A symmetric n × n matrix (n ≤ [`MAX_N`]) column-major in a fixed array.
pub(crate) type Mat = [f64; MAX_N * MAX_N];

/// The eigen-decomposition of a symmetric matrix: eigenvalues and the orthonormal
/// eigenvectors as the columns of `v` (column-major, n × n).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Eigen {
    pub(crate) n: usize,
    pub(crate) lambda: [f64; MAX_N],
    pub(crate) v: Mat,
}

/// The cyclic Jacobi method with the rotations accumulated (Golub & Van Loan, §8.5): the
/// eigenvalues and eigenvectors of the symmetric part of `a` (n × n column-major).
/// Sweeps stop when off(A) ≤ ε ‖A‖_F (at most 60; quadratic convergence needs a handful).
pub(crate) fn sym_eigen(a: &[f64], n: usize) -> Eigen {
    let mut w: Mat = [0.0; MAX_N * MAX_N];
    let mut v: Mat = [0.0; MAX_N * MAX_N];
    for j in 0..n {
        v[j + j * n] = 1.0;
        for i in 0..n {
            w[i + j * n] = 0.5 * (a[i + j * n] + a[j + i * n]);
        }
    }
    let fro2: f64 = w[..n * n].iter().map(|x| x * x).sum();
    let tol2 = f64::EPSILON * f64::EPSILON * fro2;
    for _sweep in 0..60 {
        let mut off2 = 0.0;
        for q in 0..n {
            for p in 0..n {
                if p != q {
                    off2 += w[p + q * n] * w[p + q * n];
                }
            }
        }
        if off2 <= tol2 || off2.is_nan() {
            break;
        }
        for p in 0..n {
            for q in p + 1..n {
                let apq = w[p + q * n];
                if apq == 0.0 {
                    continue;
                }
                let (app, aqq) = (w[p + p * n], w[q + q * n]);
                let tau = (aqq - app) / (2.0 * apq);
                let t = if tau.abs() > 1e150 {
                    0.5 / tau
                } else {
                    let sg = if tau >= 0.0 { 1.0 } else { -1.0 };
                    sg / (tau.abs() + sqrt(1.0 + tau * tau))
                };
                let c = 1.0 / sqrt(1.0 + t * t);
                let s = t * c;
                // W ← Jᵀ W J with J the rotation in the (p, q) plane; V ← V J
                for k in 0..n {
                    let (akp, akq) = (w[k + p * n], w[k + q * n]);
                    w[k + p * n] = c * akp - s * akq;
                    w[k + q * n] = s * akp + c * akq;
                }
                for k in 0..n {
                    let (apk, aqk) = (w[p + k * n], w[q + k * n]);
                    w[p + k * n] = c * apk - s * aqk;
                    w[q + k * n] = s * apk + c * aqk;
                }
                for k in 0..n {
                    let (vkp, vkq) = (v[k + p * n], v[k + q * n]);
                    v[k + p * n] = c * vkp - s * vkq;
                    v[k + q * n] = s * vkp + c * vkq;
                }
            }
        }
    }
    let mut lambda = [0.0; MAX_N];
    for k in 0..n {
        lambda[k] = w[k + k * n];
    }
    Eigen { n, lambda, v }
}

impl Eigen {
    /// Positive definite: every eigenvalue finite and above `1e-14` times the largest
    /// (below, the logarithm amplifies the eigenvalue's own rounding without bound).
    pub(crate) fn positive_definite(&self) -> bool {
        let l = &self.lambda[..self.n];
        let max = l.iter().fold(0.0_f64, |a, &x| a.max(x));
        l.iter().all(|&x| x.is_finite() && x > 1e-14 * max) && max > 0.0
    }

    /// f(A) = V f(Λ) Vᵀ, column-major n × n.
    pub(crate) fn apply(&self, f: impl Fn(f64) -> f64) -> Mat {
        let n = self.n;
        let mut fl = [0.0; MAX_N];
        for k in 0..n {
            fl[k] = f(self.lambda[k]);
        }
        let mut out: Mat = [0.0; MAX_N * MAX_N];
        for j in 0..n {
            for i in 0..n {
                out[i + j * n] = (0..n)
                    .map(|k| self.v[i + k * n] * fl[k] * self.v[j + k * n])
                    .sum();
            }
        }
        out
    }

    /// The Daleckii–Krein weight F_ij of the logarithm's divided difference.
    fn log_divided(&self, i: usize, j: usize) -> f64 {
        let (a, b) = (self.lambda[i], self.lambda[j]);
        // (log a − log b)/(a − b) = log1p(δ) / (δ b), δ = (a − b)/b; its limit 1/b as
        // δ → 0 (series 1 − δ/2 + δ²/3 …, exact to rounding below |δ| = 1e-8)
        let delta = (a - b) / b;
        if delta.abs() < 1e-8 {
            (1.0 - 0.5 * delta) / b
        } else {
            ln_1p(delta) / (delta * b)
        }
    }

    /// D log(M)[E] (M this matrix, E symmetric n × n column-major), column-major.
    pub(crate) fn log_derivative(&self, e: &[f64]) -> Mat {
        let n = self.n;
        // Vᵀ E V
        let mut t: Mat = [0.0; MAX_N * MAX_N];
        let mut ev: Mat = [0.0; MAX_N * MAX_N];
        for j in 0..n {
            for i in 0..n {
                ev[i + j * n] = (0..n).map(|k| e[i + k * n] * self.v[k + j * n]).sum();
            }
        }
        for j in 0..n {
            for i in 0..n {
                t[i + j * n] = (0..n)
                    .map(|k| self.v[k + i * n] * ev[k + j * n])
                    .sum::<f64>()
                    * self.log_divided(i, j);
            }
        }
        // V T Vᵀ
        let mut vt: Mat = [0.0; MAX_N * MAX_N];
        for j in 0..n {
            for i in 0..n {
                vt[i + j * n] = (0..n).map(|k| self.v[i + k * n] * t[k + j * n]).sum();
            }
        }
        let mut out: Mat = [0.0; MAX_N * MAX_N];
        for j in 0..n {
            for i in 0..n {
                out[i + j * n] = (0..n).map(|k| vt[i + k * n] * self.v[j + k * n]).sum();
            }
        }
        out
    }
}

fn ln(x: f64) -> f64 {
    <f64 as nalgebra::ComplexField>::ln(x)
}

fn ln_1p(x: f64) -> f64 {
    <f64 as nalgebra::ComplexField>::ln_1p(x)
}

/// A B (n × n column-major).
pub(crate) fn mul(a: &[f64], b: &[f64], n: usize) -> Mat {
    let mut out: Mat = [0.0; MAX_N * MAX_N];
    for j in 0..n {
        for i in 0..n {
            out[i + j * n] = (0..n).map(|k| a[i + k * n] * b[k + j * n]).sum();
        }
    }
    out
}

/// What a metric needs of the target: A (C_des^{-1/2}, or I) and L (log C_des, or 0),
/// so that r = vec(log(A C A) − L).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct MetricData {
    pub(crate) a: Mat,
    pub(crate) offset: Mat,
}

impl MetricData {
    /// The data of `metric` (not Frobenius) for the target `c_des` (n × n column-major);
    /// `None` when the target is not symmetric positive definite.
    pub(crate) fn new(metric: Metric, c_des: &[f64], n: usize) -> Option<MetricData> {
        let e = sym_eigen(c_des, n);
        if !e.positive_definite() {
            return None;
        }
        let mut id: Mat = [0.0; MAX_N * MAX_N];
        for k in 0..n {
            id[k + k * n] = 1.0;
        }
        Some(match metric {
            Metric::AffineInvariant => MetricData {
                a: e.apply(|x| 1.0 / sqrt(x)),
                offset: [0.0; MAX_N * MAX_N],
            },
            _ => MetricData {
                a: id,
                offset: e.apply(ln),
            },
        })
    }

    /// M = A sym(C) A and its eigen-decomposition; `None` when M is not positive definite.
    pub(crate) fn at(&self, c: &[f64], n: usize) -> Option<Eigen> {
        let mut s: Mat = [0.0; MAX_N * MAX_N];
        for j in 0..n {
            for i in 0..n {
                s[i + j * n] = 0.5 * (c[i + j * n] + c[j + i * n]);
            }
        }
        let m = mul(&mul(&self.a, &s, n), &self.a, n);
        let e = sym_eigen(&m, n);
        e.positive_definite().then_some(e)
    }

    /// r = vec(log M − L) at M's decomposition `e`, into `out` (n² entries).
    pub(crate) fn residual(&self, e: &Eigen, out: &mut [f64]) {
        let n = e.n;
        let l = e.apply(ln);
        for k in 0..n * n {
            out[k] = l[k] - self.offset[k];
        }
    }

    /// ∂r along dC: vec(D log(M)[A sym(dC) A]), into `out` (n² entries).
    pub(crate) fn derivative(&self, e: &Eigen, dc: &[f64], out: &mut [f64]) {
        let n = e.n;
        let mut s: Mat = [0.0; MAX_N * MAX_N];
        for j in 0..n {
            for i in 0..n {
                s[i + j * n] = 0.5 * (dc[i + j * n] + dc[j + i * n]);
            }
        }
        let dm = mul(&mul(&self.a, &s, n), &self.a, n);
        let d = e.log_derivative(&dm);
        out[..n * n].copy_from_slice(&d[..n * n]);
    }
}

/// The distance between `c` and `c_des` (n × n column-major, n ≤ [`MAX_N`]) in a
/// non-Frobenius `metric`: ‖log C − log C_des‖_F or ‖log(C_des^{-1/2} C C_des^{-1/2})‖_F;
/// `None` when either is not symmetric positive definite (or for
/// [`Metric::Frobenius`], whose distance depends on the weighting).
pub fn spd_distance(metric: Metric, c_des: &[f64], c: &[f64], n: usize) -> Option<f64> {
    if metric == Metric::Frobenius || n > MAX_N || c.len() < n * n || c_des.len() < n * n {
        return None;
    }
    let d = MetricData::new(metric, c_des, n)?;
    let e = d.at(c, n)?;
    let mut r = [0.0; MAX_N * MAX_N];
    d.residual(&e, &mut r);
    Some(sqrt(r[..n * n].iter().map(|x| x * x).sum()))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A symmetric positive-definite 3 × 3 with distinct eigenvalues, and one with a
    /// repeated eigenvalue.
    const C1: [f64; 9] = [4.0, 1.0, 0.5, 1.0, 3.0, 0.2, 0.5, 0.2, 2.0];
    const C2: [f64; 9] = [2.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 5.0];

    /// exp(log C) = C (the eigenvectors orthonormal, the eigenvalues right): two
    /// backward-stable decompositions, each good to a few ε ‖C‖ (‖C‖ ≤ 5 here), so
    /// 1e-13 × 5 bounds the round trip with a margin of about 100.
    #[test]
    fn log_then_exp_is_the_identity() {
        for c in [C1, C2] {
            let e = sym_eigen(&c, 3);
            let l = e.apply(ln);
            let back = sym_eigen(&l, 3).apply(<f64 as nalgebra::ComplexField>::exp);
            for k in 0..9 {
                assert!((back[k] - c[k]).abs() < 1e-13 * 5.0, "{k}: {}", back[k]);
            }
        }
    }

    /// D log(M)[E] against central differences of log(M + hE), h = 1e-5: truncation
    /// error O(h²‖D³log‖) ≈ 1e-10 at these eigenvalues (≥ 1.5), rounding ε/h ≈ 2e-11;
    /// tolerance 1e-8. C2 has a repeated eigenvalue (the limit 1/λ).
    #[test]
    fn the_frechet_derivative_matches_differences() {
        let e_dir: [f64; 9] = [0.3, -0.2, 0.1, -0.2, 0.5, 0.4, 0.1, 0.4, -0.6];
        for c in [C1, C2] {
            let d = sym_eigen(&c, 3).log_derivative(&e_dir);
            let h = 1e-5;
            let at = |s: f64| {
                let mut m = c;
                for k in 0..9 {
                    m[k] += s * e_dir[k];
                }
                sym_eigen(&m, 3).apply(ln)
            };
            let (p, q) = (at(h), at(-h));
            for k in 0..9 {
                let fd = (p[k] - q[k]) / (2.0 * h);
                assert!((d[k] - fd).abs() < 1e-8, "{k}: {} vs {fd}", d[k]);
            }
        }
    }

    /// The affine-invariant distance is unchanged by a congruence T C Tᵀ of both
    /// matrices; the log-Euclidean one by a common scale; both are 0 at C = C_des.
    #[test]
    fn invariances() {
        let t: [f64; 9] = [2.0, 0.1, 0.0, -0.3, 0.5, 0.2, 0.0, 0.4, 3.0];
        let cong = |c: &[f64; 9]| {
            let tc = mul(&t, c, 3);
            let mut tt = [0.0; 9];
            for i in 0..3 {
                for j in 0..3 {
                    tt[i + j * 3] = t[j + i * 3];
                }
            }
            let r = mul(&tc, &tt, 3);
            let mut o = [0.0; 9];
            o.copy_from_slice(&r[..9]);
            o
        };
        let ai =
            |a: &[f64; 9], b: &[f64; 9]| spd_distance(Metric::AffineInvariant, a, b, 3).unwrap();
        let d0 = ai(&C1, &C2);
        let d1 = ai(&cong(&C1), &cong(&C2));
        assert!((d0 - d1).abs() < 1e-12 * d0, "{d0} vs {d1}");
        assert!(ai(&C1, &C1) < 1e-14);
        let le = |a: &[f64; 9], b: &[f64; 9]| spd_distance(Metric::LogEuclidean, a, b, 3).unwrap();
        let s = |c: &[f64; 9]| c.map(|x| 1e3 * x);
        assert!((le(&C1, &C2) - le(&s(&C1), &s(&C2))).abs() < 1e-12 * le(&C1, &C2));
        // a matrix that is not positive definite has no distance
        let mut bad = C1;
        bad[0] = -1.0;
        assert!(spd_distance(Metric::AffineInvariant, &C1, &bad, 3).is_none());
        assert!(spd_distance(Metric::LogEuclidean, &bad, &C1, 3).is_none());
    }
}
