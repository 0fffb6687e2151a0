//! The interface between a grasp model (generated code or the codegen interpreter)
//! and the solvers.

use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, Dim, OMatrix, OVector};

use crate::chart::{Chart, MAX_UNILATERAL};

pub use crate::layout::ContactKind;
use crate::layout::{ContactFrame, Part, RowGroup};

/// Sizes of a grasp model. `n_d` and `n_i` follow from them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Dims {
    /// Virtual-chain coordinates (3 planar, 6 spatial).
    pub n_u: usize,
    /// Contact force components (sum of the contacts' selected directions).
    pub n_c: usize,
    /// Actuated joints, #q.
    pub n_q: usize,
    /// Synergies, #σ.
    pub n_s: usize,
}

impl Dims {
    /// Dependent variables φ_d = [u, f, τ, q, η]; also the number of rows of E.
    pub const fn n_d(&self) -> usize {
        self.n_u + self.n_c + 2 * self.n_q + self.n_s
    }
    /// Independent variables φ_i = [w, k_q, σ].
    pub const fn n_i(&self) -> usize {
        self.n_u + self.n_q + self.n_s
    }
    /// All variables, n_d + n_i: the length of φ = [φ_d, φ_i].
    pub const fn n_phi(&self) -> usize {
        self.n_d() + self.n_i()
    }
    /// Offsets of u, f, τ, q, η inside φ_d ([`Part::offset`] of [`Part::DEPENDENT`]).
    pub const fn d_offsets(&self) -> [usize; 5] {
        [
            Part::U.offset(self),
            Part::F.offset(self),
            Part::Tau.offset(self),
            Part::Q.offset(self),
            Part::Eta.offset(self),
        ]
    }
    /// Offsets of w, k_q, σ inside φ_i ([`Part::offset`] of [`Part::INDEPENDENT`]).
    pub const fn i_offsets(&self) -> [usize; 3] {
        [
            Part::W.offset(self),
            Part::Kq.offset(self),
            Part::Sigma.offset(self),
        ]
    }
    /// Offsets of the five row groups of E ([`RowGroup::offset`] of [`RowGroup::ALL`]):
    /// [w + ᵛG f, τ − Jᵀf, f − K_c p, τ − K_q(Sσ − q), η − Sᵀτ].
    pub const fn row_offsets(&self) -> [usize; 5] {
        [
            RowGroup::Wrench.offset(self),
            RowGroup::Torque.offset(self),
            RowGroup::Contact.offset(self),
            RowGroup::Impedance.offset(self),
            RowGroup::Synergy.offset(self),
        ]
    }
}

/// What the physical checks need to know of one contact (docs/design.md, "Physical
/// validity"): where its components sit in f, its inward normal and its friction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactSpec<'a> {
    /// The contact's name.
    pub name: &'a str,
    /// Its kind.
    pub kind: ContactKind,
    /// Index in f of its first component.
    pub offset: usize,
    /// Direction of each of its components in {O}: 0..=2 forces along x, y, z; 3..=5
    /// moments about x, y, z.
    pub directions: &'a [u8],
    /// Inward unit normal (into the object) in {O}.
    pub normal: [f64; 3],
    /// Friction coefficient μ (|f_t| ≤ μ f_n), when declared.
    pub friction: Option<f64>,
    /// Torsional friction coefficient μ_t of a soft contact, mm (|m_n| ≤ μ_t f_n).
    pub torsional_friction: Option<f64>,
    /// Smallest admissible normal force, N.
    pub min_normal_force: f64,
}

/// What the active-set solve needs to know of a unilateral contact (docs/design.md,
/// "Unilateral contacts"): it carries f = a K_c (p_oh − g n̂), a ∈ {0, 1} its state, the
/// chart parameter [`crate::Chart::is_closed`]`(index)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UnilateralSpec {
    /// Its number among the model's unilateral contacts (file order): the index of its
    /// state in the chart and of its penetration in [`GraspModel::penetrations`].
    pub index: usize,
    /// Initial gap g ≥ 0 along the normal, mm.
    pub gap: f64,
    /// Normal stiffness nᵀ K_c n, N/mm (> 0): converts a penetration into the normal force
    /// the contact would carry closed, to compare the two kinds of violation.
    pub normal_stiffness: f64,
}

/// The structural non-zeros of Φ_d* (n_d × n_d) and Φ_i* (n_d × n_i): entry k of each
/// is at (`rows[k]`, `cols[k]`); every other entry is identically 0.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct JacobianPattern<'a> {
    /// Rows (in E) of the non-zeros of Φ_d*.
    pub d_rows: &'a [u16],
    /// Columns (in φ_d) of the non-zeros of Φ_d*.
    pub d_cols: &'a [u16],
    /// Rows (in E) of the non-zeros of Φ_i*.
    pub i_rows: &'a [u16],
    /// Columns (in φ_i) of the non-zeros of Φ_i*.
    pub i_cols: &'a [u16],
}

/// Φ_d* and Φ_i*, the outputs of [`GraspModel::evaluate`].
pub type JacobiansMut<'a, D, I> = (&'a mut OMatrix<f64, D, D>, &'a mut OMatrix<f64, D, I>);

/// A grasp model: E(φ) (paper eq. 17) and its exact derivative Φ* = [Φ_d* Φ_i*]
/// (eqs. 29, 32), plus the data the solvers need to scale and bound the problem.
///
/// `D`, `I` and `U` are nalgebra dimensions of size `n_d`, `n_i` and `n_u`:
/// `Const<N>` for generated models (no heap allocation anywhere in the solvers),
/// `Dyn` for models evaluated by the interpreter. The evaluations take φ_d, φ_i and
/// their outputs sized by these dimensions (`OVector<f64, Self::D>`, `OMatrix<f64,
/// Self::D, Self::I>`, ...) and the typed [`Chart`], so a generated model reads
/// fixed-size arrays (the vectors' storage) with no length check; each carries the
/// bound `DefaultAllocator: ModelAllocator<Self::D, Self::I, Self::U>` that makes those
/// types exist (always true for `Const` and `Dyn`).
pub trait GraspModel {
    /// Dimension n_d of φ_d and of E.
    type D: Dim;
    /// Dimension n_i of φ_i.
    type I: Dim;
    /// Dimension n_u of u and w.
    type U: Dim;

    /// The model's name.
    fn name(&self) -> &str;
    /// The model's sizes.
    fn dims(&self) -> Dims;
    /// `n_d` as a nalgebra dimension.
    fn dim_d(&self) -> Self::D;
    /// `n_i` as a nalgebra dimension.
    fn dim_i(&self) -> Self::I;
    /// `n_u` as a nalgebra dimension.
    fn dim_u(&self) -> Self::U;

    /// Number of chart parameters the model reads beside φ: 9 for a spatial model with
    /// the local rotation chart of [`crate::chart`] (R = R(ω) R_ref, ω = u[3..6], R_ref
    /// row-major), 0 for a model whose u needs no chart (planar models), plus one state
    /// per unilateral contact ([`GraspModel::n_unilateral`]), after R_ref. The default
    /// is 0.
    fn chart_len(&self) -> usize {
        0
    }

    /// The start orientation R_ref (`chart_len()` values, row-major rows in {A}). The
    /// default writes nothing (no chart).
    fn initial_chart(&self, out: &mut [f64]) {
        let _ = out;
    }

    /// E(φ) in the row order of [`Dims::row_offsets`] at the chart `chart` (R_ref and
    /// the unilateral states, [`Chart::params`]).
    fn residual(
        &self,
        chart: &Chart,
        phi_d: &OVector<f64, Self::D>,
        phi_i: &OVector<f64, Self::I>,
        out: &mut OVector<f64, Self::D>,
    ) where
        DefaultAllocator: ModelAllocator<Self::D, Self::I, Self::U>;

    /// Φ_d* (n_d × n_d) and Φ_i* (n_d × n_i) at φ and `chart`, dense; every entry is
    /// written (structural zeros as 0.0). Derivatives are with respect to φ only (the
    /// chart is a parameter).
    fn jacobians(
        &self,
        chart: &Chart,
        phi_d: &OVector<f64, Self::D>,
        phi_i: &OVector<f64, Self::I>,
        jac_d: &mut OMatrix<f64, Self::D, Self::D>,
        jac_i: &mut OMatrix<f64, Self::D, Self::I>,
    ) where
        DefaultAllocator: ModelAllocator<Self::D, Self::I, Self::U>;

    /// The structural non-zeros of Φ_d* and Φ_i*: the entries [`GraspModel::evaluate`]
    /// writes. `None` (the default): unknown, every entry may be non-zero.
    fn jacobian_pattern(&self) -> Option<JacobianPattern<'_>> {
        None
    }

    /// E (eq. 17) into `e` and, when `jac = Some((jac_d, jac_i))`, Φ_d* and Φ_i*
    /// (eqs. 29, 32) at the same point, in one evaluation: a generated model's fused
    /// kernel, which computes every common subexpression once. Unlike
    /// [`GraspModel::jacobians`], only the entries of [`GraspModel::jacobian_pattern`]
    /// are written: the caller keeps the others at 0 (storage zeroed once stays valid).
    /// The default calls [`GraspModel::residual`] and [`GraspModel::jacobians`] (which
    /// write every entry).
    fn evaluate(
        &self,
        chart: &Chart,
        phi_d: &OVector<f64, Self::D>,
        phi_i: &OVector<f64, Self::I>,
        e: &mut OVector<f64, Self::D>,
        jac: Option<JacobiansMut<'_, Self::D, Self::I>>,
    ) where
        DefaultAllocator: ModelAllocator<Self::D, Self::I, Self::U>,
    {
        self.residual(chart, phi_d, phi_i, e);
        if let Some((jd, ji)) = jac {
            self.jacobians(chart, phi_d, phi_i, jd, ji);
        }
    }

    /// The directional derivatives of Φ* along v = (v_d, v_i), a direction of
    /// φ = (φ_d, φ_i): DΦ_d*[v] = d/dt Φ_d*(φ + t v) and DΦ_i*[v] = d/dt Φ_i*(φ + t v) at
    /// t = 0 (the chart held fixed), exact, into `djac_d` (n_d × n_d) and `djac_i`
    /// (n_d × n_i), with the storage rules of [`GraspModel::evaluate`]: only the entries
    /// of [`GraspModel::jacobian_pattern`] are written (every entry for a model without a
    /// pattern). The outer loop uses them along the tangent t_k = (−Φ_i e_k, e_k)
    /// (eq. 34) to differentiate Φ_i = Φ_d*⁻¹ Φ_i* (eq. 33) and C_g (eq. 36)
    /// ([`crate::compliance_derivative`]).
    ///
    /// Returns whether the model computed them. The default writes nothing and returns
    /// `false`: a model without generated (or interpreted) second derivatives, for which
    /// the solvers fall back to finite differences of [`GraspModel::jacobians`].
    #[allow(clippy::too_many_arguments)]
    fn jacobians_directional(
        &self,
        chart: &Chart,
        phi_d: &OVector<f64, Self::D>,
        phi_i: &OVector<f64, Self::I>,
        v_d: &OVector<f64, Self::D>,
        v_i: &OVector<f64, Self::I>,
        djac_d: &mut OMatrix<f64, Self::D, Self::D>,
        djac_i: &mut OMatrix<f64, Self::D, Self::I>,
    ) -> bool
    where
        DefaultAllocator: ModelAllocator<Self::D, Self::I, Self::U>,
    {
        let _ = (chart, phi_d, phi_i, v_d, v_i, djac_d, djac_i);
        false
    }

    /// Characteristic magnitude of every row of E (n_d values, > 0): 1 N for force rows,
    /// the model's length scale (N·mm per N) for moment and torque rows. The inner loop
    /// weights row r by `1 / residual_scale[r]²` (W_e).
    ///
    /// This and [`GraspModel::variable_scale`] stay slices although they have n_d
    /// entries: a model returns borrowed constants (no `OVector` to borrow from a
    /// generated file's `[f64; N_D]`), and the solvers only zip and index them. The
    /// per-q and per-σ data below (`kq0`, bounds) are slices because n_q and n_s are not
    /// dimensions of the trait.
    fn residual_scale(&self) -> &[f64];

    /// Characteristic magnitude of every entry of φ_d (n_d values, > 0): the length
    /// scale for lengths, 1 for angles and forces, the length scale for torques.
    fn variable_scale(&self) -> &[f64];

    /// The initial state φ_d0 = [u0, 0, 0, 0, 0] (n_d values; with a chart, u0's
    /// rotation coordinates are 0 and the start orientation is `initial_chart`).
    fn initial_phi_d(&self, out: &mut OVector<f64, Self::D>)
    where
        DefaultAllocator: ModelAllocator<Self::D, Self::I, Self::U>;
    /// Initial joint stiffness (n_q values).
    fn kq0(&self) -> &[f64];
    /// The start's synergy references σ (#σ values): empty, the default, for the
    /// unloaded start σ = 0, which generated code keeps; a facade that reaches a model's
    /// operating state by continuation returns it here.
    fn sigma0(&self) -> &[f64] {
        &[]
    }
    /// Lower joint stiffness bounds (n_q values).
    fn kq_min(&self) -> &[f64];
    /// Upper joint stiffness bounds (n_q values).
    fn kq_max(&self) -> &[f64];
    /// Optional σ bounds (n_s values each).
    fn sigma_bounds(&self) -> Option<(&[f64], &[f64])>;
    /// The synergy compliance c_σ = 1/k_σ of every synergy (n_s values, rad/(N·mm)) of
    /// a model with soft synergies, whose actual synergies are z = σ − c_σ ⊙ η; empty
    /// (the default) for rigid synergies, z = σ.
    fn synergy_compliance(&self) -> &[f64] {
        &[]
    }
    /// Whether each joint is locked (n_q values): its row of E's joint group is
    /// (S z)_k − q_k (no τ, no k_q); empty (the default) when no joint is.
    fn locked(&self) -> &[bool] {
        &[]
    }
    /// Name of φ entry `i` (φ = [φ_d, φ_i]), for messages; empty when unknown.
    fn variable_name(&self, i: usize) -> &str {
        let _ = i;
        ""
    }

    /// For each of the n_u virtual-chain coordinates, whether it is an angle (a revolute
    /// joint of the virtual chain): used to make C_g entries comparable (W_c).
    fn u_is_angle(&self) -> &[bool];

    /// Number of contacts the model describes for the physical checks (0: none).
    fn n_contacts(&self) -> usize {
        0
    }

    /// Contact `i` (`i < n_contacts()`), for the physical checks.
    fn contact(&self, i: usize) -> Option<ContactSpec<'_>> {
        let _ = i;
        None
    }

    /// Number of unilateral contacts. Their states a_j ∈ {0, 1} are the last
    /// `n_unilateral()` of the `chart_len()` chart parameters (after the rotation chart);
    /// the default is 0 (every contact bilateral).
    fn n_unilateral(&self) -> usize {
        0
    }

    /// Contact `i`'s unilateral data, `None` for a bilateral contact (the default).
    fn unilateral(&self, i: usize) -> Option<UnilateralSpec> {
        let _ = i;
        None
    }

    /// The penetration δ_j = nᵀ p_oh,lin − g of every unilateral contact at φ, mm, into
    /// the first `n_unilateral()` entries of `out` (> 0 where the contact would overlap
    /// the object, so an open contact with δ > 0 must close; the number of unilateral
    /// contacts is not a dimension of the trait, so `out` has the chart's fixed capacity).
    /// The default writes nothing.
    fn penetrations(
        &self,
        chart: &Chart,
        phi_d: &OVector<f64, Self::D>,
        phi_i: &OVector<f64, Self::I>,
        out: &mut [f64; MAX_UNILATERAL],
    ) where
        DefaultAllocator: ModelAllocator<Self::D, Self::I, Self::U>,
    {
        let _ = (chart, phi_d, phi_i, out);
    }

    /// The grasp's centre in {A} at φ and `chart`, mm: the mean of the contacts'
    /// object-side points {O_i} (z = 0 for a planar model). The solvers' linear algebra
    /// uses it as the reference point of u (an exact change of coordinates), so that their
    /// conditioning does not depend on where the model puts the object's reference
    /// point. `None` (the default) keeps the model's own reference point.
    fn grasp_centre(
        &self,
        chart: &Chart,
        phi_d: &OVector<f64, Self::D>,
        phi_i: &OVector<f64, Self::I>,
    ) -> Option<[f64; 3]>
    where
        DefaultAllocator: ModelAllocator<Self::D, Self::I, Self::U>,
    {
        let _ = (chart, phi_d, phi_i);
        None
    }
}

/// The mean of the contacts' object-side points {O_i}, for
/// [`GraspModel::grasp_centre`]: `frames` yields one flat [`ContactFrame`] record per
/// contact ([`ContactFrame::LEN`] values, the layout of the generated `contact_frames`).
/// `None` without contacts, or when a record is short.
pub fn contact_centre<'a>(frames: impl IntoIterator<Item = &'a [f64]>) -> Option<[f64; 3]> {
    let mut sum = [0.0; 3];
    let mut n = 0_usize;
    for f in frames {
        let o = ContactFrame::from_slice(f)?.object.position;
        for (s, p) in sum.iter_mut().zip(o) {
            *s += p;
        }
        n += 1;
    }
    (n > 0).then(|| sum.map(|s| s / n as f64))
}

/// Every nalgebra allocation the solvers need for a model's dimensions, as one bound:
/// `where DefaultAllocator: ModelAllocator<M::D, M::I, M::U>` (implemented for every
/// allocator that provides them, so it holds for `Const` and `Dyn` sizes alike).
pub trait ModelAllocator<D: Dim, I: Dim, U: Dim>:
    Allocator<D>
    + Allocator<I>
    + Allocator<U>
    + Allocator<D, D>
    + Allocator<D, I>
    + Allocator<D, U>
    + Allocator<U, U>
{
}

impl<T, D: Dim, I: Dim, U: Dim> ModelAllocator<D, I, U> for T where
    T: Allocator<D>
        + Allocator<I>
        + Allocator<U>
        + Allocator<D, D>
        + Allocator<D, I>
        + Allocator<D, U>
        + Allocator<U, U>
{
}
