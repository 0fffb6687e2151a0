//! Hand-written toy grasp models for the tests (shared by the integration tests and the
//! crate's unit tests). Both follow the row structure of docs/design.md
//! [w + ᵛG f; τ − Jᵀ f; f − k_c p; τ − k_q (S σ − q); η − Sᵀ τ] with ᵛG = −(∂p/∂u)ᵀ and
//! J = ∂p/∂q, so E = 0 is the stationarity of a potential and C_g is symmetric.
#![allow(dead_code, clippy::needless_range_loop)]

use core::marker::PhantomData;

use graspc_runtime::{Chart, Dims, GraspModel, ModelAllocator};
use nalgebra::{Const, DefaultAllocator, Dim, Dyn, OMatrix, OVector};

/// n_u = n_c = n_q = n_s = 1: p = L (sin(q0 + q) − sin q0) − u − a u².
/// φ_d = [u, f, τ, q, η], φ_i = [w, k, σ].
#[derive(Debug, Clone)]
pub struct Toy1<D = Const<5>, I = Const<3>, U = Const<1>> {
    pub l: f64,
    pub q0: f64,
    pub a: f64,
    pub kc: f64,
    pub rs: [f64; 5],
    pub vs: [f64; 5],
    pub kq0: [f64; 1],
    pub kq_min: [f64; 1],
    pub kq_max: [f64; 1],
    pub s_min: [f64; 1],
    pub s_max: [f64; 1],
    _d: PhantomData<(D, I, U)>,
}

pub type Toy1Dyn = Toy1<Dyn, Dyn, Dyn>;

impl<D, I, U> Toy1<D, I, U> {
    pub fn new() -> Self {
        let l = 50.0;
        Toy1 {
            l,
            q0: 0.4,
            a: 0.01,
            kc: 10.0,
            rs: [1.0, l, 1.0, l, l],
            vs: [l, 1.0, l, 1.0, l],
            kq0: [300.0],
            kq_min: [100.0],
            kq_max: [1000.0],
            s_min: [-1.0],
            s_max: [1.0],
            _d: PhantomData,
        }
    }
}

impl<D, I, U> Default for Toy1<D, I, U> {
    fn default() -> Self {
        Self::new()
    }
}

impl<D: Dim, I: Dim, U: Dim> GraspModel for Toy1<D, I, U> {
    type D = D;
    type I = I;
    type U = U;
    fn name(&self) -> &str {
        "toy1"
    }
    fn dims(&self) -> Dims {
        Dims {
            n_u: 1,
            n_c: 1,
            n_q: 1,
            n_s: 1,
        }
    }
    fn dim_d(&self) -> D {
        D::from_usize(5)
    }
    fn dim_i(&self) -> I {
        I::from_usize(3)
    }
    fn dim_u(&self) -> U {
        U::from_usize(1)
    }
    fn residual(
        &self,
        _chart: &Chart,
        d: &OVector<f64, D>,
        i: &OVector<f64, I>,
        out: &mut OVector<f64, D>,
    ) where
        DefaultAllocator: ModelAllocator<D, I, U>,
    {
        let (d, i, out) = (d.as_slice(), i.as_slice(), out.as_mut_slice());
        let (u, f, t, q, e) = (d[0], d[1], d[2], d[3], d[4]);
        let (w, k, s) = (i[0], i[1], i[2]);
        let p = self.l * ((self.q0 + q).sin() - self.q0.sin()) - u - self.a * u * u;
        let g = 1.0 + 2.0 * self.a * u;
        let j = self.l * (self.q0 + q).cos();
        out[0] = w + g * f;
        out[1] = t - j * f;
        out[2] = f - self.kc * p;
        out[3] = t - k * (s - q);
        out[4] = e - t;
    }
    fn jacobians(
        &self,
        _chart: &Chart,
        d: &OVector<f64, D>,
        i: &OVector<f64, I>,
        jd: &mut OMatrix<f64, D, D>,
        ji: &mut OMatrix<f64, D, I>,
    ) where
        DefaultAllocator: ModelAllocator<D, I, U>,
    {
        let (d, i) = (d.as_slice(), i.as_slice());
        let (jd, ji) = (jd.as_mut_slice(), ji.as_mut_slice());
        let (u, f, _t, q, _e) = (d[0], d[1], d[2], d[3], d[4]);
        let (_w, k, s) = (i[0], i[1], i[2]);
        let g = 1.0 + 2.0 * self.a * u;
        let j = self.l * (self.q0 + q).cos();
        let dj = -self.l * (self.q0 + q).sin();
        jd.iter_mut().for_each(|x| *x = 0.0);
        ji.iter_mut().for_each(|x| *x = 0.0);
        let n = 5;
        let mut set = |r: usize, c: usize, v: f64| jd[r + c * n] = v;
        set(0, 0, 2.0 * self.a * f);
        set(0, 1, g);
        set(1, 1, -j);
        set(1, 2, 1.0);
        set(1, 3, -dj * f);
        set(2, 0, self.kc * g);
        set(2, 1, 1.0);
        set(2, 3, -self.kc * j);
        set(3, 2, 1.0);
        set(3, 3, k);
        set(4, 2, -1.0);
        set(4, 4, 1.0);
        ji[0] = 1.0; // (0, w)
        ji[3 + n] = -(s - q); // (3, k)
        ji[3 + 2 * n] = -k; // (3, σ)
    }
    fn residual_scale(&self) -> &[f64] {
        &self.rs
    }
    fn variable_scale(&self) -> &[f64] {
        &self.vs
    }
    fn initial_phi_d(&self, out: &mut OVector<f64, D>)
    where
        DefaultAllocator: ModelAllocator<D, I, U>,
    {
        out.iter_mut().for_each(|x| *x = 0.0);
    }
    fn kq0(&self) -> &[f64] {
        &self.kq0
    }
    fn kq_min(&self) -> &[f64] {
        &self.kq_min
    }
    fn kq_max(&self) -> &[f64] {
        &self.kq_max
    }
    fn sigma_bounds(&self) -> Option<(&[f64], &[f64])> {
        Some((&self.s_min, &self.s_max))
    }
    fn u_is_angle(&self) -> &[bool] {
        &[false]
    }
}

/// A point object u = (x, y) held by two planar 2-link fingers with hard contacts:
/// n_u = 2, n_c = 4, n_q = 4, n_s = 2 → n_d = 16, n_i = 8. The object's contact points
/// are o_i(u) = u + c_i + β (u_y², u_x²) (a nonlinearity that gives U_g ≠ 0), the hand's
/// are the fingertips; p_i = tip_i(q0 + q) − o_i(u), zero at the start.
#[derive(Debug, Clone)]
pub struct Toy2<D = Const<16>, I = Const<8>, U = Const<2>> {
    pub l1: f64,
    pub l2: f64,
    pub beta: f64,
    pub kc: f64,
    pub base: [[f64; 2]; 2],
    pub q0: [f64; 4],
    pub u0: [f64; 2],
    pub c: [[f64; 2]; 2],
    /// S, 4 × 2, row-major.
    pub s: [[f64; 2]; 4],
    pub rs: [f64; 16],
    pub vs: [f64; 16],
    pub kq0: [f64; 4],
    pub kq_min: [f64; 4],
    pub kq_max: [f64; 4],
    pub s_min: [f64; 2],
    pub s_max: [f64; 2],
    _d: PhantomData<(D, I, U)>,
}

pub type Toy2Dyn = Toy2<Dyn, Dyn, Dyn>;

impl<D, I, U> Default for Toy2<D, I, U> {
    fn default() -> Self {
        Self::new()
    }
}

impl<D, I, U> Toy2<D, I, U> {
    pub fn new() -> Self {
        let l = 50.0;
        let q0 = [1.2, 0.6, core::f64::consts::PI - 1.2, -0.6];
        let base = [[-40.0, 0.0], [40.0, 0.0]];
        let u0 = [0.0, 95.0];
        let mut m = Toy2 {
            l1: l,
            l2: l,
            beta: 1e-3,
            kc: 10.0,
            base,
            q0,
            u0,
            c: [[0.0; 2]; 2],
            s: [[1.0, 0.0], [0.5, 1.0], [-1.0, 0.0], [-0.5, -1.0]],
            rs: [0.0; 16],
            vs: [0.0; 16],
            kq0: [300.0; 4],
            kq_min: [200.0; 4],
            kq_max: [400.0; 4],
            s_min: [-1.0; 2],
            s_max: [1.0; 2],
            _d: PhantomData,
        };
        // Contacts unstrained at (q0, u0).
        for i in 0..2 {
            let tip = m.tip(i, [0.0, 0.0]);
            let b = m.beta_term(u0);
            m.c[i] = [tip[0] - u0[0] - b[0], tip[1] - u0[1] - b[1]];
        }
        // Rows: w (N), τ − Jᵀf (N·mm), f (N), joints (N·mm), η (N·mm).
        for r in 0..16 {
            m.rs[r] = if r < 2 || (6..10).contains(&r) {
                1.0
            } else {
                l
            };
        }
        // Variables: u (mm), f (N), τ (N·mm), q (rad), η (N·mm).
        for v in 0..16 {
            m.vs[v] = match v {
                0..=1 => l,
                2..=5 => 1.0,
                6..=9 => l,
                10..=13 => 1.0,
                _ => l,
            };
        }
        m
    }

    fn beta_term(&self, u: [f64; 2]) -> [f64; 2] {
        [self.beta * u[1] * u[1], self.beta * u[0] * u[0]]
    }

    /// Fingertip of finger i at relative joints qi.
    pub fn tip(&self, i: usize, qi: [f64; 2]) -> [f64; 2] {
        let a1 = self.q0[2 * i] + qi[0];
        let a12 = a1 + self.q0[2 * i + 1] + qi[1];
        [
            self.base[i][0] + self.l1 * a1.cos() + self.l2 * a12.cos(),
            self.base[i][1] + self.l1 * a1.sin() + self.l2 * a12.sin(),
        ]
    }

    /// (J (2×2 row-major), sin/cos helpers) of finger i.
    fn jac(&self, i: usize, qi: [f64; 2]) -> ([[f64; 2]; 2], f64, f64, f64, f64) {
        let a1 = self.q0[2 * i] + qi[0];
        let a12 = a1 + self.q0[2 * i + 1] + qi[1];
        let (s1, c1, s12, c12) = (a1.sin(), a1.cos(), a12.sin(), a12.cos());
        (
            [
                [-self.l1 * s1 - self.l2 * s12, -self.l2 * s12],
                [self.l1 * c1 + self.l2 * c12, self.l2 * c12],
            ],
            s1,
            c1,
            s12,
            c12,
        )
    }
}

impl<D: Dim, I: Dim, U: Dim> GraspModel for Toy2<D, I, U> {
    type D = D;
    type I = I;
    type U = U;
    fn name(&self) -> &str {
        "toy2"
    }
    fn dims(&self) -> Dims {
        Dims {
            n_u: 2,
            n_c: 4,
            n_q: 4,
            n_s: 2,
        }
    }
    fn dim_d(&self) -> D {
        D::from_usize(16)
    }
    fn dim_i(&self) -> I {
        I::from_usize(8)
    }
    fn dim_u(&self) -> U {
        U::from_usize(2)
    }
    fn residual(
        &self,
        _chart: &Chart,
        d: &OVector<f64, D>,
        i: &OVector<f64, I>,
        out: &mut OVector<f64, D>,
    ) where
        DefaultAllocator: ModelAllocator<D, I, U>,
    {
        let (d, i, out) = (d.as_slice(), i.as_slice(), out.as_mut_slice());
        let u = [d[0], d[1]];
        let f = &d[2..6];
        let t = &d[6..10];
        let q = &d[10..14];
        let e = &d[14..16];
        let w = &i[0..2];
        let k = &i[2..6];
        let s = &i[6..8];
        let b = self.beta_term(u);
        // w + Σ G_i f_i, G_i = (∂o_i/∂u)ᵀ, ∂o/∂u = [[1, 2βu_y], [2βu_x, 1]].
        let (fx, fy) = (f[0] + f[2], f[1] + f[3]);
        out[0] = w[0] + fx + 2.0 * self.beta * u[0] * fy;
        out[1] = w[1] + 2.0 * self.beta * u[1] * fx + fy;
        for fi in 0..2 {
            let qi = [q[2 * fi], q[2 * fi + 1]];
            let (j, ..) = self.jac(fi, qi);
            let ff = [f[2 * fi], f[2 * fi + 1]];
            for a in 0..2 {
                out[2 + 2 * fi + a] = t[2 * fi + a] - (j[0][a] * ff[0] + j[1][a] * ff[1]);
            }
            let tip = self.tip(fi, qi);
            for c in 0..2 {
                let p = tip[c] - (u[c] + self.c[fi][c] + b[c]);
                out[6 + 2 * fi + c] = ff[c] - self.kc * p;
            }
        }
        for r in 0..4 {
            let ss = self.s[r][0] * s[0] + self.s[r][1] * s[1];
            out[10 + r] = t[r] - k[r] * (ss - q[r]);
        }
        for c in 0..2 {
            let st: f64 = (0..4).map(|r| self.s[r][c] * t[r]).sum();
            out[14 + c] = e[c] - st;
        }
    }
    fn jacobians(
        &self,
        _chart: &Chart,
        d: &OVector<f64, D>,
        i: &OVector<f64, I>,
        jd: &mut OMatrix<f64, D, D>,
        ji: &mut OMatrix<f64, D, I>,
    ) where
        DefaultAllocator: ModelAllocator<D, I, U>,
    {
        let (d, i) = (d.as_slice(), i.as_slice());
        let (jd, ji) = (jd.as_mut_slice(), ji.as_mut_slice());
        let n = 16;
        jd.iter_mut().for_each(|x| *x = 0.0);
        ji.iter_mut().for_each(|x| *x = 0.0);
        let u = [d[0], d[1]];
        let f = &d[2..6];
        let q = &d[10..14];
        let k = &i[2..6];
        let s = &i[6..8];
        let be = self.beta;
        let (fx, fy) = (f[0] + f[2], f[1] + f[3]);
        {
            let mut set = |r: usize, c: usize, v: f64| jd[r + c * n] = v;
            // Object rows: U_g and G.
            set(0, 0, 2.0 * be * fy);
            set(1, 1, 2.0 * be * fx);
            for fi in 0..2 {
                set(0, 2 + 2 * fi, 1.0);
                set(0, 3 + 2 * fi, 2.0 * be * u[0]);
                set(1, 2 + 2 * fi, 2.0 * be * u[1]);
                set(1, 3 + 2 * fi, 1.0);
            }
            for fi in 0..2 {
                let qi = [q[2 * fi], q[2 * fi + 1]];
                let (j, s1, c1, s12, c12) = self.jac(fi, qi);
                let (l1, l2) = (self.l1, self.l2);
                let ff = [f[2 * fi], f[2 * fi + 1]];
                // Hand rows τ − Jᵀ f: −Jᵀ, I, −Q_j.
                for a in 0..2 {
                    let r = 2 + 2 * fi + a;
                    for c in 0..2 {
                        set(r, 2 + 2 * fi + c, -j[c][a]);
                    }
                    set(r, 6 + 2 * fi + a, 1.0);
                }
                let q00 = (-l1 * c1 - l2 * c12) * ff[0] + (-l1 * s1 - l2 * s12) * ff[1];
                let q01 = -l2 * c12 * ff[0] - l2 * s12 * ff[1];
                let qj = [[q00, q01], [q01, q01]];
                for a in 0..2 {
                    for b in 0..2 {
                        set(2 + 2 * fi + a, 10 + 2 * fi + b, -qj[a][b]);
                    }
                }
                // Contact rows f − k_c p: k_c ∂o/∂u, I, −k_c J.
                let dodu = [[1.0, 2.0 * be * u[1]], [2.0 * be * u[0], 1.0]];
                for c in 0..2 {
                    let r = 6 + 2 * fi + c;
                    for a in 0..2 {
                        set(r, a, self.kc * dodu[c][a]);
                        set(r, 10 + 2 * fi + a, -self.kc * j[c][a]);
                    }
                    set(r, 2 + 2 * fi + c, 1.0);
                }
            }
            for r in 0..4 {
                set(10 + r, 6 + r, 1.0);
                set(10 + r, 10 + r, k[r]);
            }
            for c in 0..2 {
                for r in 0..4 {
                    set(14 + c, 6 + r, -self.s[r][c]);
                }
                set(14 + c, 14 + c, 1.0);
            }
        }
        let mut seti = |r: usize, c: usize, v: f64| ji[r + c * n] = v;
        seti(0, 0, 1.0);
        seti(1, 1, 1.0);
        for r in 0..4 {
            let ss = self.s[r][0] * s[0] + self.s[r][1] * s[1];
            seti(10 + r, 2 + r, -(ss - q[r]));
            for c in 0..2 {
                seti(10 + r, 6 + c, -k[r] * self.s[r][c]);
            }
        }
    }
    fn residual_scale(&self) -> &[f64] {
        &self.rs
    }
    fn variable_scale(&self) -> &[f64] {
        &self.vs
    }
    fn initial_phi_d(&self, out: &mut OVector<f64, D>)
    where
        DefaultAllocator: ModelAllocator<D, I, U>,
    {
        out.iter_mut().for_each(|x| *x = 0.0);
        out[0] = self.u0[0];
        out[1] = self.u0[1];
    }
    fn kq0(&self) -> &[f64] {
        &self.kq0
    }
    fn kq_min(&self) -> &[f64] {
        &self.kq_min
    }
    fn kq_max(&self) -> &[f64] {
        &self.kq_max
    }
    fn sigma_bounds(&self) -> Option<(&[f64], &[f64])> {
        Some((&self.s_min, &self.s_max))
    }
    fn u_is_angle(&self) -> &[bool] {
        &[false, false]
    }
}
