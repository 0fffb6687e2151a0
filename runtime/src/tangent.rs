//! The tangent space of the equilibrium manifold: the canonical form of the Fundamental
//! Grasp Matrix (eq. 33), its blocks Ω_x, X_x, Ψ_x (eq. 35) and the grasp compliance
//! C_g = Ω_u (eq. 36).

use nalgebra::allocator::Allocator;
use nalgebra::base::storage::RawStorage;
use nalgebra::{DefaultAllocator, Dim, Dyn, MatrixView, OMatrix, OVector, Owned, U1};

use crate::errors::{DominantVariables, RuntimeError};
use crate::eval::{check_model, check_point, jacobians, scale_jd, scale_jd_dense};
use crate::linalg::{Factorisation, Lu};
use crate::model::{Dims, GraspModel, ModelAllocator};
use crate::point::ModelPoint;
use crate::shift::Shift;

/// Options of [`tangent_with`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TangentOptions {
    /// [`RuntimeError::Singular`] when the estimated reciprocal condition number of the
    /// scaled Φ_d* is below this.
    pub rcond_min: f64,
    /// How the scaled Φ_d* is factorised (block elimination by default, with its
    /// fallback to the dense LU; see [`Factorisation`]).
    pub factorisation: Factorisation,
}

impl Default for TangentOptions {
    fn default() -> Self {
        TangentOptions {
            rcond_min: 1e-13,
            factorisation: Factorisation::default(),
        }
    }
}

/// A group of dependent variables, φ_d = [u, f, τ, q, η].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dependent {
    /// Object pose u (n_u).
    U,
    /// Contact forces f (n_c).
    F,
    /// Joint torques τ (#q).
    Tau,
    /// Joint displacements q (#q).
    Q,
    /// Synergy forces η (#σ).
    Eta,
}

/// A group of independent variables, φ_i = [w, k_q, σ].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Independent {
    /// External generalized force w (n_u).
    W,
    /// Joint stiffness k_q (#q).
    Kq,
    /// Synergy references σ (#σ).
    Sigma,
}

/// (offset, length) of a dependent group inside φ_d.
pub fn dependent_range(dims: &Dims, x: Dependent) -> (usize, usize) {
    let o = dims.d_offsets();
    match x {
        Dependent::U => (o[0], dims.n_u),
        Dependent::F => (o[1], dims.n_c),
        Dependent::Tau => (o[2], dims.n_q),
        Dependent::Q => (o[3], dims.n_q),
        Dependent::Eta => (o[4], dims.n_s),
    }
}

/// (offset, length) of an independent group inside φ_i.
pub fn independent_range(dims: &Dims, y: Independent) -> (usize, usize) {
    let o = dims.i_offsets();
    match y {
        Independent::W => (o[0], dims.n_u),
        Independent::Kq => (o[1], dims.n_q),
        Independent::Sigma => (o[2], dims.n_s),
    }
}

/// A view of a block of Φ_i (see [`Tangent::phi_i_block`]).
pub type PhiIView<'a, D, I> = MatrixView<
    'a,
    f64,
    Dyn,
    Dyn,
    <Owned<f64, D, I> as RawStorage<f64, D, I>>::RStride,
    <Owned<f64, D, I> as RawStorage<f64, D, I>>::CStride,
>;

/// The canonical form of the Fundamental Grasp Matrix at an equilibrium (eq. 33):
/// Φ = [I Φ_i] with Φ_i = Φ_d*⁻¹ Φ_i*, so that δφ_d = −Φ_i δφ_i (eq. 34).
#[derive(Debug, Clone, PartialEq)]
pub struct Tangent<D: Dim, I: Dim>
where
    DefaultAllocator: Allocator<D, I>,
{
    /// Φ_i = Φ_d*⁻¹ Φ_i* (n_d × n_i), eq. 33.
    pub phi_i: OMatrix<f64, D, I>,
    /// Estimated reciprocal 1-norm condition number of the scaled Φ_d*
    /// (W_e^{1/2} Φ_d* S_v).
    pub rcond: f64,
    /// The factorisation that was used ([`TangentOptions::factorisation`], or
    /// [`Factorisation::Dense`] where the block elimination fell back to it).
    pub factorisation: Factorisation,
}

impl<D: Dim, I: Dim> Tangent<D, I>
where
    DefaultAllocator: Allocator<D, I>,
{
    /// The block of Φ_i with the rows of `x` and the columns of `y` (a view, no copy).
    /// Note the sign: the paper's blocks (eq. 35) are those of **−Φ_i**; see
    /// [`Tangent::block`] / [`Tangent::copy_block`].
    pub fn phi_i_block(&self, dims: &Dims, x: Dependent, y: Independent) -> PhiIView<'_, D, I> {
        let (r0, nr) = dependent_range(dims, x);
        let (c0, nc) = independent_range(dims, y);
        self.phi_i.view((r0, c0), (nr, nc))
    }

    /// Writes the block of −Φ_i with the rows of `x` and the columns of `y` into `out`
    /// (column-major, `#x · #y` values): Ω_x for `y = W`, X_x for `Kq`, Ψ_x for `Sigma`
    /// (eq. 35).
    pub fn copy_block(
        &self,
        dims: &Dims,
        x: Dependent,
        y: Independent,
        out: &mut [f64],
    ) -> Result<(), RuntimeError> {
        let v = self.phi_i_block(dims, x, y);
        let (nr, nc) = v.shape();
        if out.len() != nr * nc {
            return Err(RuntimeError::DimensionMismatch {
                what: "block output",
                expected: nr * nc,
                found: out.len(),
            });
        }
        for c in 0..nc {
            for r in 0..nr {
                out[r + c * nr] = -v[(r, c)];
            }
        }
        Ok(())
    }

    /// The block of −Φ_i with the rows of `x` and the columns of `y` (eq. 35).
    #[cfg(feature = "alloc")]
    pub fn block(&self, dims: &Dims, x: Dependent, y: Independent) -> nalgebra::DMatrix<f64> {
        let v = self.phi_i_block(dims, x, y);
        nalgebra::DMatrix::from_fn(v.nrows(), v.ncols(), |r, c| -v[(r, c)])
    }

    /// Ω_x = ∂x/∂w (eq. 35); Ω_u is the grasp compliance C_g (eq. 36).
    #[cfg(feature = "alloc")]
    pub fn omega(&self, dims: &Dims, x: Dependent) -> nalgebra::DMatrix<f64> {
        self.block(dims, x, Independent::W)
    }

    /// X_x = ∂x/∂k_q (eq. 35).
    #[cfg(feature = "alloc")]
    pub fn chi(&self, dims: &Dims, x: Dependent) -> nalgebra::DMatrix<f64> {
        self.block(dims, x, Independent::Kq)
    }

    /// Ψ_x = ∂x/∂σ (eq. 35).
    #[cfg(feature = "alloc")]
    pub fn psi(&self, dims: &Dims, x: Dependent) -> nalgebra::DMatrix<f64> {
        self.block(dims, x, Independent::Sigma)
    }
}

/// The factorisation behind a [`Tangent`]: LU ([`Lu::phi_d`]) of the scaled,
/// grasp-centred Φ_d* (W_e^{1/2} L Φ_d* T S_v, the `shift` module).
pub(crate) struct Factored<D: Dim>
where
    DefaultAllocator: Allocator<D, D> + Allocator<D>,
{
    pub(crate) lu: Lu<D>,
    pub(crate) shift: Shift,
}

impl<D: Dim> Factored<D>
where
    DefaultAllocator: Allocator<D, D> + Allocator<D>,
{
    /// Overwrites the column-major `b` (n_d rows) with Φ_d*⁻¹ b
    /// = T S_v (W_e^{1/2} L Φ_d* T S_v)⁻¹ W_e^{1/2} L b.
    pub(crate) fn solve_columns<M: GraspModel>(&self, m: &M, b: &mut [f64]) {
        let rs = m.residual_scale();
        let vs = m.variable_scale();
        let n = rs.len();
        if n == 0 {
            return;
        }
        for col in b.chunks_exact_mut(n) {
            self.shift.rhs(col);
            for (x, s) in col.iter_mut().zip(rs) {
                *x /= s;
            }
            self.lu.solve_in_place(col);
            for (x, s) in col.iter_mut().zip(vs) {
                *x *= s;
            }
            self.shift.solution(col);
        }
    }
}

/// A tangent and the factorisation it came from.
pub(crate) type TangentAndFactors<M> = (
    Tangent<<M as GraspModel>::D, <M as GraspModel>::I>,
    Factored<<M as GraspModel>::D>,
);

/// [`tangent_with`] that also returns the factorisation.
pub(crate) fn tangent_factored<M: GraspModel>(
    m: &M,
    point: &ModelPoint<M>,
    opts: &TangentOptions,
) -> Result<TangentAndFactors<M>, RuntimeError>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let (chart, phi_d, phi_i) = (&point.chart, &point.phi_d, &point.phi_i);
    let dims = check_model(m)?;
    check_point(m, &dims, point)?;
    let d = phi_d.shape_generic().0;
    let i = phi_i.shape_generic().0;
    let mut jd = OMatrix::<f64, M::D, M::D>::zeros_generic(d, d);
    let mut ji = OMatrix::<f64, M::D, M::I>::zeros_generic(d, i);
    jacobians(m, chart, phi_d, phi_i, &mut jd, &mut ji)?;
    let shift = Shift::new(m, point);
    if shift == Shift::IDENTITY {
        scale_jd(m, &mut jd);
    } else {
        // the shift fills entries outside the model's pattern: scale them all
        shift.rows(&mut jd);
        shift.columns(&mut jd);
        scale_jd_dense(m, &mut jd);
    }
    let lu = Lu::phi_d(jd, &dims, opts.factorisation);
    let mut z = OVector::<f64, M::D>::zeros_generic(d, U1);
    let rcond = lu.rcond(z.as_mut_slice());
    if rcond.is_nan() || rcond < opts.rcond_min || lu.zero_pivot().is_some() {
        return Err(RuntimeError::Singular {
            rcond,
            variables: DominantVariables::from_vector(z.as_slice()),
        });
    }
    let f = Factored { lu, shift };
    f.solve_columns(m, ji.as_mut_slice());
    if let Some(index) = crate::linalg::first_non_finite(ji.as_slice()) {
        return Err(RuntimeError::NonFinite {
            what: "phi_i (canonical form)",
            index,
        });
    }
    let factorisation = f.lu.factorisation();
    Ok((
        Tangent {
            phi_i: ji,
            rcond,
            factorisation,
        },
        f,
    ))
}

/// The canonical form Φ_i = Φ_d*⁻¹ Φ_i* (eq. 33) at φ, with default [`TangentOptions`].
/// φ should be an equilibrium (see [`crate::solve_equilibrium`]).
pub fn tangent<M: GraspModel>(
    m: &M,
    point: &ModelPoint<M>,
) -> Result<Tangent<M::D, M::I>, RuntimeError>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    tangent_with(m, point, &TangentOptions::default())
}

/// The canonical form Φ_i = Φ_d*⁻¹ Φ_i* (eq. 33) at φ and `chart` (the model's chart
/// parameters, [`Chart::NONE`] for a planar model). At a state with ω = 0 (every answer
/// of [`crate::solve_equilibrium`]) the rotational rows and columns are rotations about,
/// and moments about, the axes of {A} (see [`crate::chart`]).
///
/// Evaluates Φ* (eq. 32), factorises the scaled Φ_d* = W_e^{1/2} L Φ_d* T S_v by LU
/// (`opts.factorisation`: a block elimination of the rows of f, τ and η, then partial
/// pivoting on the Schur complement in (u, q); see [`Factorisation`]) (T, L: u's reference point moved to the grasp centre, an exact
/// change of coordinates that keeps the conditioning independent of where the object's
/// reference point lies; see [`GraspModel::grasp_centre`]), estimates its reciprocal
/// 1-norm condition number (Hager/Higham)
/// and fails with [`RuntimeError::Singular`] below `opts.rcond_min`, naming the φ_d
/// entries that dominate the estimator's near-null vector. No heap allocation for
/// `Const` dimensions.
pub fn tangent_with<M: GraspModel>(
    m: &M,
    point: &ModelPoint<M>,
    opts: &TangentOptions,
) -> Result<Tangent<M::D, M::I>, RuntimeError>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    tangent_factored(m, point, opts).map(|(t, _)| t)
}

/// The grasp compliance C_g = Ω_u = −Φ_i[u rows, w columns] (eqs. 35–36), as computed
/// (not symmetrised: its asymmetry measures the solution's accuracy).
pub fn compliance<M: GraspModel>(m: &M, t: &Tangent<M::D, M::I>) -> OMatrix<f64, M::U, M::U>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let u = m.dim_u();
    // u and w are the first n_u entries of φ_d and φ_i.
    OMatrix::from_fn_generic(u, u, |r, c| -t.phi_i[(r, c)])
}

/// Finite-difference stencil of [`compliance_derivative`]; all are second-order accurate.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stencil {
    /// (f(x + h) − f(x − h)) / 2h.
    Central,
    /// (−3 f(x) + 4 f(x + h) − f(x + 2h)) / 2h: never evaluates below x.
    Forward,
    /// (3 f(x) − 4 f(x − h) + f(x − 2h)) / 2h: never evaluates above x.
    Backward,
}

/// DΦ*[t] along t = (−Φ_i e_k, e_k) by a finite-difference stencil of the model's
/// exact Jacobians (offsets in units of h, weights in units of 1/h), accumulated into
/// `dd`, `di` (zero on entry): the fallback of [`compliance_derivative_factored`] for a
/// model without [`GraspModel::jacobians_directional`].
#[allow(clippy::too_many_arguments)]
fn directional_fd<M: GraspModel>(
    m: &M,
    point: &ModelPoint<M>,
    t: &Tangent<M::D, M::I>,
    k: usize,
    h: f64,
    stencil: Stencil,
    dd: &mut OMatrix<f64, M::D, M::D>,
    di: &mut OMatrix<f64, M::D, M::I>,
) -> Result<(), RuntimeError>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let (chart, phi_d, phi_i) = (&point.chart, &point.phi_d, &point.phi_i);
    let d = phi_d.shape_generic().0;
    let i = phi_i.shape_generic().0;
    let (pts, nps): ([(f64, f64); 3], usize) = match stencil {
        Stencil::Central => ([(1.0, 0.5), (-1.0, -0.5), (0.0, 0.0)], 2),
        Stencil::Forward => ([(0.0, -1.5), (1.0, 2.0), (2.0, -0.5)], 3),
        Stencil::Backward => ([(0.0, 1.5), (-1.0, -2.0), (-2.0, 0.5)], 3),
    };
    let mut pd = phi_d.clone();
    let mut pi = phi_i.clone();
    let mut jd = OMatrix::<f64, M::D, M::D>::zeros_generic(d, d);
    let mut ji = OMatrix::<f64, M::D, M::I>::zeros_generic(d, i);
    for &(off, wt) in &pts[..nps] {
        for r in 0..d.value() {
            pd[r] = phi_d[r] - off * h * t.phi_i[(r, k)];
        }
        pi[k] = phi_i[k] + off * h;
        jacobians(m, chart, &pd, &pi, &mut jd, &mut ji)?;
        let c = wt / h;
        for (a, b) in dd.as_mut_slice().iter_mut().zip(jd.as_slice()) {
            *a += c * b;
        }
        for (a, b) in di.as_mut_slice().iter_mut().zip(ji.as_slice()) {
            *a += c * b;
        }
    }
    Ok(())
}

/// (DΦ_d*[t], DΦ_i*[t]) of a model ([`directional`]).
type Directional<M> = (
    OMatrix<f64, <M as GraspModel>::D, <M as GraspModel>::D>,
    OMatrix<f64, <M as GraspModel>::D, <M as GraspModel>::I>,
);

/// DΦ_d*[t] and DΦ_i*[t] along the tangent t_k = (−Φ_i e_k, e_k) (eq. 34) at
/// (φ_d, φ_i) with the tangent `t`: exactly from the model when it has the generated
/// directional derivative, else by the finite-difference stencil (`h`, `stencil`) of its
/// exact Jacobians ([`directional_fd`]).
fn directional<M: GraspModel>(
    m: &M,
    point: &ModelPoint<M>,
    t: &Tangent<M::D, M::I>,
    k: usize,
    (h, stencil): (f64, Stencil),
) -> Result<Directional<M>, RuntimeError>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let (chart, phi_d, phi_i) = (&point.chart, &point.phi_d, &point.phi_i);
    let d = phi_d.shape_generic().0;
    let i = phi_i.shape_generic().0;
    let mut dd = OMatrix::<f64, M::D, M::D>::zeros_generic(d, d);
    let mut di = OMatrix::<f64, M::D, M::I>::zeros_generic(d, i);
    let mut vd = OVector::<f64, M::D>::zeros_generic(d, U1);
    for r in 0..d.value() {
        vd[r] = -t.phi_i[(r, k)];
    }
    let mut vi = OVector::<f64, M::I>::zeros_generic(i, U1);
    vi[k] = 1.0;
    let exact = m.jacobians_directional(chart, phi_d, phi_i, &vd, &vi, &mut dd, &mut di);
    if exact {
        if let Some(index) = crate::linalg::first_non_finite(dd.as_slice())
            .or_else(|| crate::linalg::first_non_finite(di.as_slice()))
        {
            return Err(RuntimeError::NonFinite {
                what: "directional derivative of phi*",
                index,
            });
        }
    } else {
        directional_fd(m, point, t, k, h, stencil, &mut dd, &mut di)?;
    }
    Ok((dd, di))
}

/// The re-centred chart's part of dC_g/dp_k (spatial models), added to `dc`.
fn recentred_derivative<D: Dim, I: Dim, U: Dim>(
    t: &Tangent<D, I>,
    k: usize,
    n_u: usize,
    dc: &mut OMatrix<f64, U, U>,
) where
    DefaultAllocator: Allocator<D, I> + Allocator<U, U>,
{
    // The chart is re-centred at every answer, so the C_g that is reported along the
    // manifold is J C Jᵀ, with J = diag(I, J_l(ω)) the chart's Jacobian (spatial
    // rotation per δω) at the state's ω in this chart: J = I at ω = 0 and
    // dJ/dp_k = diag(0, ½[v]×), v = dω/dp_k (the chart equals exp([ω]×) to second
    // order, so its Jacobian is I + ½[ω]× + O(‖ω‖²)). Hence
    // d(J C Jᵀ)/dp_k = dC/dp_k + K C + C Kᵀ with K = diag(0, ½[v]×).
    let v = [-t.phi_i[(3, k)], -t.phi_i[(4, k)], -t.phi_i[(5, k)]];
    let kx = [
        [0.0, -0.5 * v[2], 0.5 * v[1]],
        [0.5 * v[2], 0.0, -0.5 * v[0]],
        [-0.5 * v[1], 0.5 * v[0], 0.0],
    ];
    let kk = |r: usize, c: usize| -> f64 {
        if (3..6).contains(&r) && (3..6).contains(&c) {
            kx[r - 3][c - 3]
        } else {
            0.0
        }
    };
    let cg = |r: usize, c: usize| -t.phi_i[(r, c)];
    for r in 0..n_u {
        for c in 0..n_u {
            let mut x = 0.0;
            for j in 3..6 {
                x += kk(r, j) * cg(j, c) + cg(r, j) * kk(c, j);
            }
            dc[(r, c)] += x;
        }
    }
}

/// dΦ_i/dp · [w columns] rows of u, i.e. −dC_g/dφ_i\[k\], along the equilibrium manifold
/// (helper of [`compliance_derivative`]).
pub(crate) fn compliance_derivative_factored<M: GraspModel>(
    m: &M,
    point: &ModelPoint<M>,
    t: &Tangent<M::D, M::I>,
    f: &Factored<M::D>,
    k: usize,
    h: f64,
    stencil: Stencil,
) -> Result<OMatrix<f64, M::U, M::U>, RuntimeError>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let d = point.phi_d.shape_generic().0;
    let i = point.phi_i.shape_generic().0;
    let u = m.dim_u();
    let n_u = u.value();
    if k >= i.value() {
        return Err(RuntimeError::DimensionMismatch {
            what: "parameter index (< n_i)",
            expected: i.value(),
            found: k,
        });
    }
    if !(h > 0.0 && h.is_finite()) {
        return Err(RuntimeError::InvalidOption {
            what: "finite-difference step must be finite and > 0",
        });
    }
    let (dd, di) = directional(m, point, t, k, (h, stencil))?;
    // M = DΦ_i*[t] − DΦ_d*[t] Φ_i on the w columns.
    let mut rhs = OMatrix::<f64, M::D, M::U>::zeros_generic(d, u);
    for c in 0..n_u {
        for r in 0..d.value() {
            let mut v = di[(r, c)];
            for j in 0..d.value() {
                v -= dd[(r, j)] * t.phi_i[(j, c)];
            }
            rhs[(r, c)] = v;
        }
    }
    // dΦ_i/dp_k = Φ_d*⁻¹ M; dC_g/dp_k = −(dΦ_i/dp_k)[u rows, w cols].
    f.solve_columns(m, rhs.as_mut_slice());
    let mut dc = OMatrix::from_fn_generic(u, u, |r, c| -rhs[(r, c)]);
    if m.chart_len() > 0 && n_u >= 6 {
        recentred_derivative(t, k, n_u, &mut dc);
    }
    Ok(dc)
}

/// dC_g/dφ_i\[k\]: the derivative of the grasp compliance along the equilibrium manifold
/// when the independent variable φ_i\[k\] (a k_q or σ entry, or w) moves and φ_d follows
/// (δφ_d = −Φ_i e_k, eq. 34). With Φ_i = Φ_d*⁻¹ Φ_i* (eq. 33),
/// differentiating Φ_d* Φ_i = Φ_i* along the manifold's tangent t = (−Φ_i e_k, e_k):
/// dΦ_i/dp_k = Φ_d*⁻¹ (DΦ_i*\[t\] − DΦ_d*\[t\] Φ_i), and dC_g/dp_k = −(dΦ_i/dp_k) on the
/// rows of u and the columns of w (eq. 36). No re-solve is needed. `t` must be the
/// tangent at (φ_d, φ_i).
///
/// The directional derivatives DΦ*\[t\] are exact when the model provides them
/// ([`GraspModel::jacobians_directional`]: every generated model and the interpreter);
/// `h` and `stencil` are then unused. Otherwise (the trait's default) they are finite
/// differences of the model's exact Jacobians with step `h` (in φ_i\[k\]'s unit; ≈ 6·10⁻⁶
/// × its typical magnitude is a good choice): central (points φ ± h t) or one-sided
/// second-order ones (φ, φ ± h t, φ ± 2h t), e.g. to stay inside the stiffness bounds.
///
/// For a model with a rotation chart the derivative is that of the chart-free C_g
/// (rotations about {A}'s axes at every state, as reported after the chart is
/// re-centred), not of the compliance in the fixed chart of `chart`.
pub fn compliance_derivative<M: GraspModel>(
    m: &M,
    point: &ModelPoint<M>,
    t: &Tangent<M::D, M::I>,
    k: usize,
    h: f64,
    stencil: Stencil,
) -> Result<OMatrix<f64, M::U, M::U>, RuntimeError>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let opts = TangentOptions {
        rcond_min: 0.0,
        ..TangentOptions::default()
    };
    let (_, f) = tangent_factored(m, point, &opts)?;
    compliance_derivative_factored(m, point, t, &f, k, h, stencil)
}
