//! Grasp-centred coordinates for the linear algebra.
//!
//! φ_d starts with u, the pose of the object's reference point {B}. Where {B} is far
//! from the contacts (a reference point 10⁶ mm away describes the same grasp), a small
//! rotation of the object moves every contact by the lever arm times the angle, and the
//! rotation columns of Φ_d* become, up to a small remainder, combinations of the
//! translation columns: the matrix is badly conditioned by the coordinates alone, and
//! no row or column scaling removes it (it is a shear, not a scale).
//!
//! The solvers therefore factorise Φ_d* in coordinates whose reference point is the
//! grasp's centre c ([`GraspModel::grasp_centre`]). With r = c − p_B (p_B the translation
//! part of u) and a rigid motion (δc, δω) of the object,
//!
//! δu = T δu_c,  T = [[I, [r]×], [0, I]]
//!
//! (δp_B = δc − δω × r), and the generalised forces of the first row group of E
//! transform with Tᵀ (a moment about c is the moment about {B} plus r × the force).
//! With L = diag(Tᵀ, I) acting on E's rows, Φ_d*⁻¹ = T (L Φ_d* T)⁻¹ L exactly, for any
//! r: the shift changes the conditioning of what is factorised, never the answer.
//! Rotations are about the axes of {A} (planar: z), the chart's convention at ω = 0.

use nalgebra::{DefaultAllocator, Dim, Matrix, StorageMut};

use crate::model::{GraspModel, ModelAllocator};
use crate::point::ModelPoint;

/// The shift of u's reference point to the grasp centre (identity where the model
/// gives no centre or its u is not translations followed by rotations).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Shift {
    /// r = c − p_B, mm.
    r: [f64; 3],
    /// Number of translations in u (2 planar, 3 spatial); 0 for the identity.
    n_t: usize,
}

/// v × e_k.
fn cross_e(v: &[f64; 3], k: usize) -> [f64; 3] {
    match k {
        0 => [0.0, v[2], -v[1]],
        1 => [-v[2], 0.0, v[0]],
        _ => [v[1], -v[0], 0.0],
    }
}

impl Shift {
    /// No shift.
    pub(crate) const IDENTITY: Shift = Shift {
        r: [0.0; 3],
        n_t: 0,
    };

    /// The shift at φ and `chart` for `m`.
    pub(crate) fn new<M: GraspModel>(m: &M, point: &ModelPoint<M>) -> Shift
    where
        DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
    {
        let (chart, phi_d, phi_i) = (&point.chart, &point.phi_d, &point.phi_i);
        let n_t = match m.u_is_angle() {
            [false, false, true] => 2,
            [false, false, false, true, true, true] => 3,
            _ => return Shift::IDENTITY,
        };
        let Some(c) = m.grasp_centre(chart, phi_d, phi_i) else {
            return Shift::IDENTITY;
        };
        let mut r = [0.0; 3];
        for k in 0..n_t {
            r[k] = c[k] - phi_d[k];
        }
        if r.iter().any(|v| !v.is_finite()) || r == [0.0; 3] {
            return Shift::IDENTITY;
        }
        Shift { r, n_t }
    }

    /// The inverse change of coordinates: T(r)⁻¹ = T(−r).
    #[cfg(feature = "alloc")]
    pub(crate) fn inverse(&self) -> Shift {
        Shift {
            r: [-self.r[0], -self.r[1], -self.r[2]],
            n_t: self.n_t,
        }
    }

    /// The rotation coordinates of u: (index in u, axis of {A}).
    fn rotations(&self) -> impl Iterator<Item = (usize, usize)> {
        let n_t = self.n_t;
        let axes = if n_t == 2 { 2..3 } else { 0..n_t };
        axes.enumerate().map(move |(i, k)| (n_t + i, k))
    }

    /// T_jk for translation j and rotation axis k: ([r]× e_k)_j = (r × e_k)_j.
    fn t(&self, j: usize, k: usize) -> f64 {
        cross_e(&self.r, k)[j]
    }

    /// A ← A T on the u columns (the columns of φ_d's u), for a matrix with φ_d columns.
    pub(crate) fn columns<R: Dim, C: Dim, S: StorageMut<f64, R, C>>(
        &self,
        a: &mut Matrix<f64, R, C, S>,
    ) {
        for (col, k) in self.rotations() {
            for j in 0..self.n_t {
                let t = self.t(j, k);
                if t != 0.0 {
                    for row in 0..a.nrows() {
                        let v = a[(row, j)];
                        a[(row, col)] += t * v;
                    }
                }
            }
        }
    }

    /// A ← L A: Tᵀ on the rows of E's first row group (the generalised forces on u).
    pub(crate) fn rows<R: Dim, C: Dim, S: StorageMut<f64, R, C>>(
        &self,
        a: &mut Matrix<f64, R, C, S>,
    ) {
        for c in 0..a.ncols() {
            for (row, k) in self.rotations() {
                let mut x = 0.0;
                for j in 0..self.n_t {
                    x += self.t(j, k) * a[(j, c)];
                }
                a[(row, c)] += x;
            }
        }
    }

    /// b ← L b for one right-hand side (E's row order).
    pub(crate) fn rhs(&self, b: &mut [f64]) {
        for (row, k) in self.rotations() {
            let x: f64 = (0..self.n_t).map(|j| self.t(j, k) * b[j]).sum();
            b[row] += x;
        }
    }

    /// x ← T x for one solution (φ_d order): back to the model's own u.
    pub(crate) fn solution(&self, x: &mut [f64]) {
        for j in 0..self.n_t {
            let v: f64 = self.rotations().map(|(row, k)| self.t(j, k) * x[row]).sum();
            x[j] += v;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{DMatrix, DVector};

    fn shift(r: [f64; 3], n_t: usize) -> Shift {
        Shift { r, n_t }
    }

    /// T's definition: a rotation δω about the centre moves {B} by −δω × r.
    #[test]
    fn t_moves_the_reference_point_rigidly() {
        let s = shift([3.0, -2.0, 5.0], 3);
        // δu_c = (0, δω): δp_B = T_tω δω should equal −δω × r = r × δω
        let w = [0.1, -0.2, 0.3];
        let mut x = [0.0, 0.0, 0.0, w[0], w[1], w[2]];
        s.solution(&mut x);
        let r = s.r;
        let rxw = [
            r[1] * w[2] - r[2] * w[1],
            r[2] * w[0] - r[0] * w[2],
            r[0] * w[1] - r[1] * w[0],
        ];
        for k in 0..3 {
            assert!((x[k] - rxw[k]).abs() < 1e-15, "{x:?} vs {rxw:?}");
        }
    }

    /// Φ_d*⁻¹ = T (L Φ_d* T)⁻¹ L, planar and spatial, for a random invertible matrix
    /// with a few rows and columns beyond u (identity up to rounding, 1e-12 for
    /// matrices of condition ~10²).
    #[test]
    fn the_shift_leaves_the_solution_unchanged() {
        for (n_t, n_u) in [(2, 3), (3, 6)] {
            let n = n_u + 3;
            let mut seed = 7_u64;
            let mut rnd = || {
                seed = seed
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
            };
            let a = DMatrix::from_fn(n, n, |r, c| rnd() + if r == c { 3.0 } else { 0.0 });
            let b = DVector::from_fn(n, |_, _| rnd());
            let s = shift([4.0, -7.0, if n_t == 3 { 2.0 } else { 0.0 }], n_t);
            let direct = a.clone().lu().solve(&b).expect("invertible");
            let mut la = a.clone();
            s.rows(&mut la);
            s.columns(&mut la);
            let mut lb = b.clone();
            s.rhs(lb.as_mut_slice());
            let mut x = la.lu().solve(&lb).expect("invertible");
            s.solution(x.as_mut_slice());
            assert!((x - &direct).amax() < 1e-12 * direct.amax(), "n_u = {n_u}");
        }
    }
}
