//! Directional compliance terms of a task (docs/design.md, "Directions and bounds"): the
//! compliance dᵀ B d of a 3×3 (or smaller) block B of C_g along a unit direction d, and
//! the largest compliance in a plane, λ_max(Eᵀ B E) with E an orthonormal basis of the
//! plane ⊥ a unit normal n. Each term is an equality (a weighted least-squares term of
//! the residual, relative: (value − V)/V), or a bound (value ≤ V or value ≥ V) written
//! as a constraint g ≥ 0, g = (V − value)/V or (value − V)/V (dimensionless, so one
//! tolerance holds for every unit).
//!
//! Both values are differentiable in C_g along the exact outer derivative dC_g/dp the
//! loop already has: d(dᵀ B d) = dᵀ dB d, and for a separated largest eigenvalue λ₁ of
//! P = Eᵀ B E with unit eigenvector v, dλ₁ = vᵀ (Eᵀ dB E) v. At a repeated eigenvalue
//! (λ₁ − λ₂ ≤ [`REPEATED_GAP`] λ₁, P a multiple of the identity to that accuracy) λ_max
//! is not differentiable; the one-sided derivative along dB, lim_{t→0+} (λ_max(P + t dP)
//! − λ_max(P))/t, is the largest eigenvalue of dP = Eᵀ dB E, and that is what
//! [`TaskTerm::derivative`] returns there (exact for the direction asked, not linear
//! in it). Fixed arrays only: no allocation.

// Index loops over matrix entries read best with their indices.
#![allow(clippy::needless_range_loop)]

use crate::linalg::sqrt;

/// Relative gap λ₁ − λ₂ ≤ this × |λ₁| at which the plane's two eigenvalues count as
/// repeated ([`TaskTerm::derivative`]): far above the rounding of a 2×2 eigenvalue
/// (≈ ε), far below any gap a compliance designer would distinguish.
pub const REPEATED_GAP: f64 = 1e-9;

/// What a term measures.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TaskAxis {
    /// dᵀ B d along the unit direction d (in the block's coordinates; at most 3).
    Direction([f64; 3]),
    /// λ_max of B projected onto the plane ⊥ the unit normal n (a 3×3 block only).
    PlaneNormal([f64; 3]),
}

/// What a term asks of its value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TaskKind {
    /// value = V (a least-squares term).
    Equal(f64),
    /// value ≤ V (a constraint).
    Max(f64),
    /// value ≥ V (a constraint).
    Min(f64),
}

impl TaskKind {
    /// `compliance`, `max` or `min`.
    pub fn name(self) -> &'static str {
        match self {
            TaskKind::Equal(_) => "compliance",
            TaskKind::Max(_) => "max",
            TaskKind::Min(_) => "min",
        }
    }

    /// V.
    pub fn value(self) -> f64 {
        match self {
            TaskKind::Equal(v) | TaskKind::Max(v) | TaskKind::Min(v) => v,
        }
    }
}

/// One term of a task: the block (the indices of its coordinates in u, 1 to 3 of them),
/// the axis and the kind.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TaskTerm {
    /// Indices into u of the block's coordinates (the first `block_len`).
    pub block: [usize; 3],
    /// How many coordinates the block has (1 to 3).
    pub block_len: usize,
    /// Direction or plane.
    pub axis: TaskAxis,
    /// Equality or bound.
    pub kind: TaskKind,
}

/// The symmetric part of the block B (k × k, row-major in a 3×3 array) of the n × n
/// column-major `c`.
fn block_of(c: &[f64], n: usize, idx: &[usize]) -> [[f64; 3]; 3] {
    let mut b = [[0.0; 3]; 3];
    for (i, &ri) in idx.iter().enumerate() {
        for (j, &cj) in idx.iter().enumerate() {
            b[i][j] = 0.5 * (c[ri + cj * n] + c[cj + ri * n]);
        }
    }
    b
}

fn quad(b: &[[f64; 3]; 3], x: &[f64; 3], y: &[f64; 3]) -> f64 {
    let mut s = 0.0;
    for i in 0..3 {
        for j in 0..3 {
            s += x[i] * b[i][j] * y[j];
        }
    }
    s
}

fn cross(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn unit(a: [f64; 3]) -> [f64; 3] {
    let l = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    [a[0] / l, a[1] / l, a[2] / l]
}

/// An orthonormal basis (e₁, e₂) of the plane ⊥ the unit `n`: e₁ = n × the coordinate
/// axis least aligned with n, normalised; e₂ = n × e₁.
pub fn plane_basis(n: &[f64; 3]) -> ([f64; 3], [f64; 3]) {
    let a = [n[0].abs(), n[1].abs(), n[2].abs()];
    let k = if a[0] <= a[1] && a[0] <= a[2] {
        0
    } else if a[1] <= a[2] {
        1
    } else {
        2
    };
    let mut axis = [0.0; 3];
    axis[k] = 1.0;
    let e1 = unit(cross(n, &axis));
    let e2 = cross(n, &e1);
    (e1, e2)
}

/// The eigenvalues (λ₁ ≥ λ₂) of the symmetric 2×2 [[a, b], [b, c]] and a unit eigenvector
/// of λ₁.
pub fn eig2(a: f64, b: f64, c: f64) -> (f64, f64, [f64; 2]) {
    let m = 0.5 * (a + c);
    let h = 0.5 * (a - c);
    let r = sqrt(h * h + b * b);
    let (l1, l2) = (m + r, m - r);
    // (b, λ₁ − a) or (λ₁ − c, b), whichever is longer (the other may vanish)
    let v1 = [b, l1 - a];
    let v2 = [l1 - c, b];
    let n1 = v1[0] * v1[0] + v1[1] * v1[1];
    let n2 = v2[0] * v2[0] + v2[1] * v2[1];
    let (v, nv) = if n1 >= n2 { (v1, n1) } else { (v2, n2) };
    let v = if nv > 0.0 {
        let l = sqrt(nv);
        [v[0] / l, v[1] / l]
    } else {
        [1.0, 0.0]
    };
    (l1, l2, v)
}

impl TaskTerm {
    /// The block's coordinates.
    pub fn coordinates(&self) -> &[usize] {
        &self.block[..self.block_len]
    }

    /// The plane's projected block P = Eᵀ B E of `b` as (a, b, c).
    fn projected(&self, b: &[[f64; 3]; 3], n: &[f64; 3]) -> (f64, f64, f64) {
        let (e1, e2) = plane_basis(&unit(*n));
        (quad(b, &e1, &e1), quad(b, &e1, &e2), quad(b, &e2, &e2))
    }

    /// The term's value at C_g (`c`, n × n column-major): dᵀ B d, or λ_max(Eᵀ B E).
    pub fn value(&self, c: &[f64], n: usize) -> f64 {
        let b = block_of(c, n, self.coordinates());
        match self.axis {
            TaskAxis::Direction(d) => {
                let d = unit(d);
                quad(&b, &d, &d)
            }
            TaskAxis::PlaneNormal(nv) => {
                let (pa, pb, pc) = self.projected(&b, &nv);
                eig2(pa, pb, pc).0
            }
        }
    }

    /// The derivative of [`TaskTerm::value`] at `c` along `dc` (both n × n column-major):
    /// dᵀ dB d; vᵀ (Eᵀ dB E) v at a separated largest eigenvalue; at a repeated one
    /// (gap ≤ [`REPEATED_GAP`] λ₁) the one-sided derivative λ_max(Eᵀ dB E).
    pub fn derivative(&self, c: &[f64], dc: &[f64], n: usize) -> f64 {
        let db = block_of(dc, n, self.coordinates());
        match self.axis {
            TaskAxis::Direction(d) => {
                let d = unit(d);
                quad(&db, &d, &d)
            }
            TaskAxis::PlaneNormal(nv) => {
                let b = block_of(c, n, self.coordinates());
                let (pa, pb, pc) = self.projected(&b, &nv);
                let (l1, l2, v) = eig2(pa, pb, pc);
                let (da, dbb, dcc) = self.projected(&db, &nv);
                if l1 - l2 <= REPEATED_GAP * l1.abs() {
                    eig2(da, dbb, dcc).0
                } else {
                    v[0] * v[0] * da + 2.0 * v[0] * v[1] * dbb + v[1] * v[1] * dcc
                }
            }
        }
    }

    /// The equality's residual (value − V)/V (relative: weight 1/V² in the objective),
    /// or the bound's constraint g ≥ 0: (V − value)/|V| for `max`, (value − V)/|V| for
    /// `min`.
    pub fn scaled(&self, value: f64) -> f64 {
        match self.kind {
            TaskKind::Equal(v) => (value - v) / v.abs(),
            TaskKind::Max(v) => (v - value) / v.abs(),
            TaskKind::Min(v) => (value - v) / v.abs(),
        }
    }

    /// The derivative of [`TaskTerm::scaled`] for a derivative `dvalue` of the value.
    pub fn scaled_derivative(&self, dvalue: f64) -> f64 {
        match self.kind {
            TaskKind::Equal(v) | TaskKind::Min(v) => dvalue / v.abs(),
            TaskKind::Max(v) => -dvalue / v.abs(),
        }
    }

    /// Whether the term is a bound (a constraint rather than a residual entry).
    pub fn is_bound(&self) -> bool {
        !matches!(self.kind, TaskKind::Equal(_))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 6×6 column-major SPD compliance whose translational block (0..3) has distinct
    /// eigenvalues, and one whose translational block is diag(2, 1, 1) (the plane ⊥ x
    /// has a repeated eigenvalue 1).
    fn c_general() -> [f64; 36] {
        let mut c = [0.0; 36];
        let b = [[4.0, 1.0, 0.5], [1.0, 3.0, 0.2], [0.5, 0.2, 2.0]];
        for i in 0..3 {
            for j in 0..3 {
                c[i + j * 6] = b[i][j];
            }
        }
        for k in 3..6 {
            c[k + k * 6] = 0.01;
        }
        c[1 + 4 * 6] = 0.03;
        c[4 + 6] = 0.03;
        c
    }

    fn term(axis: TaskAxis) -> TaskTerm {
        TaskTerm {
            block: [0, 1, 2],
            block_len: 3,
            axis,
            kind: TaskKind::Max(1.0),
        }
    }

    /// dᵀ B d by hand: along x it is B₁₁; along (1, 1, 0)/√2 it is (B₁₁ + 2B₁₂ + B₂₂)/2;
    /// the direction is normalised first. Exact sums of a few products: 1e-14.
    #[test]
    fn directional_values_by_hand() {
        let c = c_general();
        let x = term(TaskAxis::Direction([1.0, 0.0, 0.0]));
        assert!((x.value(&c, 6) - 4.0).abs() < 1e-14);
        let xy = term(TaskAxis::Direction([3.0, 3.0, 0.0]));
        assert!((xy.value(&c, 6) - 4.5).abs() < 1e-14);
    }

    /// λ_max of the projection onto the plane ⊥ z is that of [[4, 1], [1, 3]],
    /// (7 + √5)/2, whatever basis E the plane gets; ⊥ x of diag(2, 1, 1) it is 1.
    #[test]
    fn plane_values_by_hand() {
        let c = c_general();
        let z = term(TaskAxis::PlaneNormal([0.0, 0.0, 2.0]));
        let want = 0.5 * (7.0 + 5f64.sqrt());
        assert!((z.value(&c, 6) - want).abs() < 1e-14, "{}", z.value(&c, 6));
        let mut d = [0.0; 36];
        d[0] = 2.0;
        d[7] = 1.0;
        d[14] = 1.0;
        let x = term(TaskAxis::PlaneNormal([1.0, 0.0, 0.0]));
        assert!((x.value(&d, 6) - 1.0).abs() < 1e-15);
    }

    /// The derivatives against central differences of the values, h = 1e-6: the values
    /// are quadratic (directions: exact differences) or smooth with second derivative
    /// ≲ ‖dB‖²/gap ≈ 1 here (plane, gap √5), so the truncation error is ≈ h² and rounding
    /// ≈ ε‖C‖/h ≈ 1e-9; tolerance 1e-8. At the repeated eigenvalue the one-sided
    /// difference (λ_max(P + h dP) − λ_max(P))/h equals λ_max(dP) exactly for P = I.
    #[test]
    fn derivatives_match_differences() {
        let c = c_general();
        let mut dc = [0.0; 36];
        for j in 0..6 {
            for i in 0..6 {
                let v = 0.1 * ((i * 7 + j * 3) % 5) as f64 - 0.2 + 0.05 * (i + j) as f64;
                dc[i + j * 6] += v;
                dc[j + i * 6] += v;
            }
        }
        let h = 1e-6;
        let at = |t: &TaskTerm, s: f64, base: &[f64; 36]| {
            let mut m = *base;
            for k in 0..36 {
                m[k] += s * dc[k];
            }
            t.value(&m, 6)
        };
        for axis in [
            TaskAxis::Direction([1.0, -2.0, 0.5]),
            TaskAxis::PlaneNormal([0.3, 0.1, 1.0]),
            TaskAxis::PlaneNormal([0.0, 0.0, 1.0]),
        ] {
            let t = term(axis);
            let fd = (at(&t, h, &c) - at(&t, -h, &c)) / (2.0 * h);
            let an = t.derivative(&c, &dc, 6);
            assert!((an - fd).abs() < 1e-8, "{axis:?}: {an} vs {fd}");
        }
        let mut d = [0.0; 36];
        d[0] = 2.0;
        d[7] = 1.0;
        d[14] = 1.0;
        let t = term(TaskAxis::PlaneNormal([1.0, 0.0, 0.0]));
        let one_sided = (at(&t, h, &d) - t.value(&d, 6)) / h;
        let an = t.derivative(&d, &dc, 6);
        assert!((an - one_sided).abs() < 1e-8, "{an} vs {one_sided}");
        // the plane's projected dB has distinct eigenvalues, so λ_max(dP) differs from
        // either diagonal entry: the repeated case is not a separated eigenvector's
        let (a, b, cc) = t.projected(&block_of(&dc, 6, &[0, 1, 2]), &[1.0, 0.0, 0.0]);
        assert!(b.abs() > 1e-3 && (an - a).abs() > 1e-3 && (an - cc).abs() > 1e-3);
    }

    /// The scaled forms: relative residual of an equality, and g ≥ 0 exactly when the
    /// bound holds, with the derivative of the scaled form.
    #[test]
    fn scaled_forms() {
        let mut t = term(TaskAxis::Direction([1.0, 0.0, 0.0]));
        t.kind = TaskKind::Equal(2.0);
        assert_eq!(t.scaled(3.0), 0.5);
        assert_eq!(t.scaled_derivative(1.0), 0.5);
        t.kind = TaskKind::Max(2.0);
        assert!(t.scaled(1.5) > 0.0 && t.scaled(2.5) < 0.0);
        assert_eq!(t.scaled_derivative(1.0), -0.5);
        t.kind = TaskKind::Min(2.0);
        assert!(t.scaled(2.5) > 0.0 && t.scaled(1.5) < 0.0);
        assert!(t.is_bound());
    }
}
