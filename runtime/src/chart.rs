//! The local rotation chart of spatial models.
//!
//! A spatial model's object orientation is R = R(ω) R_ref, with ω = u[3..6] and R_ref
//! the chart's reference orientation, an input of the model beside φ (nine numbers, rows
//! of R_ref in {A}). R(ω) = Rz(ω_z/2) Ry(ω_y/2) Rx(ω_x) Ry(ω_y/2) Rz(ω_z/2): a palindromic
//! product that equals exp([ω]×) up to third-order terms, so at ω = 0 its first and
//! second derivatives are those of rotation vectors about the axes of {A}. Its Jacobian
//! is regular for ‖ω‖ < 2.5 rad; [`crate::solve_equilibrium`] keeps every step far
//! inside that ball and re-centres the chart (R_ref ← R(ω) R_ref, ω ← 0) after every
//! accepted step, so no chart singularity is ever reached and every answer has ω = 0:
//! w's moment part is then the moment about {A}'s axes through the object origin, E's
//! first rows are the wrench balance in {A}, and C_g's rotational block is in rotations
//! about {A}'s axes. Planar models (one angle) have no chart ([`Chart::NONE`]).
//!
//! The chart also carries the state a_j ∈ {0, 1} (1 closed) of every unilateral contact
//! (docs/design.md, "Unilateral contacts"): the model reads them after R_ref, and
//! [`crate::solve_equilibrium`] sets them (its active-set loop), so that a state's chart
//! says which branch of E its φ_d solves and which branch its C_g is the tangent of.

use crate::errors::RuntimeError;
use crate::layout::CHART_FACTORS;
use crate::model::GraspModel;

/// Number of chart parameters of a spatial model (R_ref, row-major).
pub const CHART_LEN: usize = 9;

/// Most unilateral contacts a model may have (their states live in the fixed-size
/// [`Chart`]); the model loader refuses more.
pub const MAX_UNILATERAL: usize = 64;

/// Size of a [`Chart`]'s storage, [`Chart::params`]: R_ref's [`CHART_LEN`] entries, then
/// up to [`MAX_UNILATERAL`] unilateral states.
pub const CHART_CAPACITY: usize = CHART_LEN + MAX_UNILATERAL;

/// Deviation from orthonormality (max |RᵀR − I|) above which a reference orientation
/// is rejected as not a rotation.
pub const ORTHONORMAL_TOLERANCE: f64 = 1e-6;

/// The chart's reference orientation R_ref: the rows of a rotation matrix in {A}
/// (row-major, nine numbers) for spatial models, nothing for planar ones.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Chart {
    /// R_ref (the first `len` entries), then the `n_active` unilateral states.
    r_ref: [f64; CHART_CAPACITY],
    len: usize,
    n_active: usize,
}

impl Default for Chart {
    fn default() -> Self {
        Chart::NONE
    }
}

#[inline]
fn sin_cos(x: f64) -> (f64, f64) {
    (
        <f64 as nalgebra::ComplexField>::sin(x),
        <f64 as nalgebra::ComplexField>::cos(x),
    )
}

fn mul(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let mut c = [[0.0; 3]; 3];
    for (i, row) in c.iter_mut().enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            *x = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
        }
    }
    c
}

fn axis_rotation(axis: usize, angle: f64) -> [[f64; 3]; 3] {
    let (s, c) = sin_cos(angle);
    match axis {
        0 => [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]],
        1 => [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]],
        _ => [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]],
    }
}

/// The chart's rotation R(ω) = Rz(ω_z/2) Ry(ω_y/2) Rx(ω_x) Ry(ω_y/2) Rz(ω_z/2)
/// (= exp([ω]×) + O(‖ω‖³)), the product of [`CHART_FACTORS`].
pub fn chart_rotation(omega: [f64; 3]) -> [[f64; 3]; 3] {
    let mut r = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    for &(a, frac) in &CHART_FACTORS {
        r = mul(&r, &axis_rotation(a, frac * omega[a]));
    }
    r
}

/// max |RᵀR − I|.
fn orthonormality_error(r: &[[f64; 3]; 3]) -> f64 {
    let mut e = 0.0_f64;
    for i in 0..3 {
        for j in 0..3 {
            let d: f64 = (0..3).map(|k| r[k][i] * r[k][j]).sum::<f64>();
            e = e.max((d - if i == j { 1.0 } else { 0.0 }).abs());
        }
    }
    e
}

/// The nearest rotation to an almost orthonormal R: Newton steps of the polar
/// decomposition, R ← R (3I − RᵀR) / 2 (quadratic convergence), until rounding.
fn orthonormalise(mut r: [[f64; 3]; 3]) -> [[f64; 3]; 3] {
    for _ in 0..4 {
        if orthonormality_error(&r) <= 4.0 * f64::EPSILON {
            break;
        }
        let mut m = [[0.0; 3]; 3];
        for (i, row) in m.iter_mut().enumerate() {
            for (j, x) in row.iter_mut().enumerate() {
                let d: f64 = (0..3).map(|k| r[k][i] * r[k][j]).sum::<f64>();
                *x = 0.5 * (if i == j { 3.0 } else { 0.0 } - d);
            }
        }
        r = mul(&r, &m);
    }
    r
}

fn det(r: &[[f64; 3]; 3]) -> f64 {
    r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1])
        - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0])
        + r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0])
}

impl Chart {
    /// No chart (planar models).
    pub const NONE: Chart = Chart {
        r_ref: [0.0; CHART_LEN + MAX_UNILATERAL],
        len: 0,
        n_active: 0,
    };

    /// The identity orientation.
    pub const IDENTITY: Chart = {
        let mut r_ref = [0.0; CHART_LEN + MAX_UNILATERAL];
        r_ref[0] = 1.0;
        r_ref[4] = 1.0;
        r_ref[8] = 1.0;
        Chart {
            r_ref,
            len: CHART_LEN,
            n_active: 0,
        }
    };

    /// A chart at the rotation whose rows are `r` (in {A}). Fails with
    /// [`RuntimeError::NonFinite`] for NaN/∞ and [`RuntimeError::InvalidOption`] unless
    /// max |RᵀR − I| ≤ [`ORTHONORMAL_TOLERANCE`] and det R > 0; within that tolerance the
    /// matrix is replaced by the nearest rotation.
    pub fn from_rotation(r: [[f64; 3]; 3]) -> Result<Chart, RuntimeError> {
        let flat = [
            r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2],
        ];
        if let Some(index) = flat.iter().position(|x| !x.is_finite()) {
            return Err(RuntimeError::NonFinite {
                what: "chart",
                index,
            });
        }
        if orthonormality_error(&r) > ORTHONORMAL_TOLERANCE || det(&r) <= 0.0 {
            return Err(RuntimeError::InvalidOption {
                what: "chart: the reference orientation must be a rotation matrix (RᵀR = I within 1e-6, det R = +1)",
            });
        }
        Ok(Chart::from_rotation_unchecked(orthonormalise(r)))
    }

    fn from_rotation_unchecked(r: [[f64; 3]; 3]) -> Chart {
        let mut c = Chart::IDENTITY;
        c.set_rotation_unchecked(r);
        c
    }

    fn set_rotation_unchecked(&mut self, r: [[f64; 3]; 3]) {
        for (dst, row) in self.r_ref[..CHART_LEN].chunks_exact_mut(3).zip(&r) {
            dst.copy_from_slice(row);
        }
    }

    /// The chart of a model's start (its `initial_chart`): R_ref for a model with a
    /// rotation chart, then the start state of every unilateral contact
    /// ([`GraspModel::n_unilateral`]; closed where it touches at the start). [`Chart::NONE`] for a
    /// model with neither. A model claiming more than [`MAX_UNILATERAL`] unilateral
    /// contacts gets a chart of the wrong length, which the solvers refuse.
    pub fn initial<M: GraspModel + ?Sized>(m: &M) -> Chart {
        let n = m.chart_len();
        let n_active = m.n_unilateral();
        let rot = n.saturating_sub(n_active);
        if (rot != 0 && rot != CHART_LEN) || n_active > MAX_UNILATERAL || n == 0 {
            return Chart::NONE;
        }
        let mut c = if rot == CHART_LEN {
            Chart::IDENTITY
        } else {
            Chart::NONE
        };
        c.n_active = n_active;
        m.initial_chart(&mut c.r_ref[..n]);
        c
    }

    /// The parameters passed to the model: R_ref row-major (9 values, or none), then the
    /// unilateral states (1.0 closed, 0.0 open).
    pub fn as_slice(&self) -> &[f64] {
        &self.r_ref[..self.len + self.n_active]
    }

    /// The chart's whole fixed-size storage, what a generated model reads: the
    /// parameters of [`Chart::as_slice`] at the same offsets (R_ref row-major, 9 values
    /// or none, then the unilateral states), then zeros up to [`CHART_CAPACITY`].
    pub fn params(&self) -> &[f64; CHART_CAPACITY] {
        &self.r_ref
    }

    /// Number of unilateral states the chart carries.
    pub fn n_unilateral(&self) -> usize {
        self.n_active
    }

    /// Whether unilateral contact `j` (the model's unilateral numbering,
    /// [`crate::UnilateralSpec::index`]) is closed; `false` beyond `n_unilateral()`.
    pub fn is_closed(&self, j: usize) -> bool {
        j < self.n_active && self.r_ref[self.len + j] != 0.0
    }

    /// Opens (`false`) or closes (`true`) unilateral contact `j`; nothing beyond
    /// `n_unilateral()`.
    pub fn set_closed(&mut self, j: usize, closed: bool) {
        if j < self.n_active {
            self.r_ref[self.len + j] = if closed { 1.0 } else { 0.0 };
        }
    }

    /// This chart's orientation with the unilateral states of `other` (for a chart
    /// built from a rotation alone, [`Chart::from_rotation`], used with a model that
    /// has unilateral contacts).
    pub fn with_unilateral_of(mut self, other: &Chart) -> Chart {
        let n = other.n_active.min(MAX_UNILATERAL);
        for j in 0..n {
            self.r_ref[self.len + j] = other.r_ref[other.len + j];
        }
        for x in &mut self.r_ref[self.len + n..] {
            *x = 0.0;
        }
        self.n_active = n;
        self
    }

    /// The unilateral states as a bit set (bit j set: contact j closed; the first 64).
    pub fn closed_bits(&self) -> u64 {
        (0..self.n_active.min(64)).fold(0, |b, j| if self.is_closed(j) { b | (1 << j) } else { b })
    }

    /// R_ref as rows, or `None` without a chart.
    pub fn rotation(&self) -> Option<[[f64; 3]; 3]> {
        if self.len != CHART_LEN {
            return None;
        }
        let r = &self.r_ref;
        Some([[r[0], r[1], r[2]], [r[3], r[4], r[5]], [r[6], r[7], r[8]]])
    }

    /// The orientation R(ω) R_ref of the state whose rotation coordinates are `omega`.
    pub fn orientation(&self, omega: [f64; 3]) -> Option<[[f64; 3]; 3]> {
        self.rotation().map(|r| mul(&chart_rotation(omega), &r))
    }

    /// Re-centres the chart on the state whose u is `u` (n_u = 6): R_ref ← R(ω) R_ref
    /// (made orthonormal to rounding), ω = u[3..6] ← 0. The physical pose is unchanged.
    /// Nothing happens without a chart.
    pub fn recentre(&mut self, u: &mut [f64]) {
        if self.len != CHART_LEN || u.len() < 6 {
            return;
        }
        let omega = [u[3], u[4], u[5]];
        if let Some(r) = self.orientation(omega) {
            self.set_rotation_unchecked(orthonormalise(r));
            u[3..6].fill(0.0);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Rodrigues' exp([ω]×), the reference the chart must match to second order.
    fn exp_so3(w: [f64; 3]) -> [[f64; 3]; 3] {
        let th = (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt();
        let k = [[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]];
        let k2 = mul(&k, &k);
        let (a, b) = (th.sin() / th, (1.0 - th.cos()) / (th * th));
        let mut r = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                r[i][j] = if i == j { 1.0 } else { 0.0 } + a * k[i][j] + b * k2[i][j];
            }
        }
        r
    }

    #[test]
    fn chart_is_exp_to_second_order() {
        // the difference is O(‖ω‖³): scaling ω by 1/2 must divide it by ≈ 8
        let d = [0.3, -0.2, 0.25];
        let err = |s: f64| {
            let w = d.map(|x| x * s);
            let (a, b) = (chart_rotation(w), exp_so3(w));
            (0..9).fold(0.0_f64, |m, k| {
                m.max((a[k / 3][k % 3] - b[k / 3][k % 3]).abs())
            })
        };
        let ratio = err(1.0) / err(0.5);
        assert!((7.0..9.0).contains(&ratio), "error ratio {ratio}");
    }

    #[test]
    fn recentre_keeps_the_orientation() {
        let mut c = Chart::from_rotation(chart_rotation([0.4, 1.3, -2.0])).unwrap();
        let mut u = [1.0, 2.0, 3.0, 0.2, -0.1, 0.3];
        let before = c.orientation([0.2, -0.1, 0.3]).unwrap();
        c.recentre(&mut u);
        assert_eq!(&u[3..], &[0.0; 3]);
        let after = c.rotation().unwrap();
        for i in 0..3 {
            for j in 0..3 {
                assert!((before[i][j] - after[i][j]).abs() < 1e-15);
            }
        }
        assert!(orthonormality_error(&after) <= 4.0 * f64::EPSILON);
    }

    #[test]
    fn unilateral_states_follow_the_rotation_and_survive_recentring() {
        let mut c = Chart::from_rotation(chart_rotation([0.1, 0.2, 0.3]))
            .unwrap()
            .with_unilateral_of(&Chart {
                n_active: 3,
                ..Chart::NONE
            });
        assert_eq!(c.n_unilateral(), 3);
        assert_eq!(c.as_slice().len(), CHART_LEN + 3);
        c.set_closed(1, true);
        c.set_closed(7, true); // beyond: ignored
        assert_eq!(c.closed_bits(), 0b010);
        assert_eq!(&c.as_slice()[CHART_LEN..], &[0.0, 1.0, 0.0]);
        let mut u = [0.0, 0.0, 0.0, 0.2, -0.1, 0.3];
        c.recentre(&mut u);
        assert!(c.is_closed(1) && !c.is_closed(0) && !c.is_closed(2));
        assert_eq!(c.n_unilateral(), 3);
        // a planar chart: the states alone
        let mut p = Chart::NONE.with_unilateral_of(&c);
        assert_eq!(p.as_slice(), &[0.0, 1.0, 0.0]);
        assert!(p.rotation().is_none());
        p.set_closed(0, true);
        assert_eq!(p.closed_bits(), 0b011);
    }

    #[test]
    fn rejects_non_rotations() {
        let mirror = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]];
        assert!(Chart::from_rotation(mirror).is_err());
        let skew = [[1.0, 0.1, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        assert!(Chart::from_rotation(skew).is_err());
        let nan = [[f64::NAN, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        assert!(Chart::from_rotation(nan).is_err());
    }
}
