//! Physical validity of an equilibrium (docs/design.md, "Physical validity"): the contact
//! forces split into normal and tangential parts with the unilateral and friction-cone
//! conditions, and the stability of the equilibrium from the Hessian of the grasp's
//! potential energy.
//!
//! The paper's contacts are bilateral linear springs (eq. 13) and its Algorithm 1 checks
//! none of this; graspc reports it on every answer.

use crate::linalg::sqrt;
use crate::model::{ContactKind, ContactSpec};

/// Slack of the force conditions, N: a contact pushes when f_n ≥ f_min − this, and is in
/// its cone when |f_t| ≤ μ f_n + this. It is two orders of magnitude above the inner
/// solve's tolerance on the force rows of E (1e-11 N, [`crate::InnerOptions`]) and far
/// below any force a fingertip sensor resolves (≈ 1e-3 N), so an unloaded contact
/// (f = 0 up to rounding) counts as pushing with f_min = 0, and a pulling one never does.
pub const FORCE_TOLERANCE: f64 = 1e-9;

/// One contact's force, split along its inward normal n (in {O}).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactForce {
    /// f_n = nᵀ f_lin, N; positive when the hand pushes the object.
    pub normal_force: f64,
    /// |f_t| = |f_lin − f_n n|, N.
    pub tangential_force: f64,
    /// Soft contacts: the moment about the normal m_n, N·mm.
    pub normal_moment: Option<f64>,
    /// |f_t| / (μ f_n) (soft contacts with μ_t: the larger of that and |m_n| / (μ_t f_n));
    /// `None` without a friction coefficient, or when f_n ≤ 0 (the ratio is undefined:
    /// the contact does not push).
    pub friction_usage: Option<f64>,
    /// f_n ≥ f_min (within [`FORCE_TOLERANCE`]). Complete (bonded) contacts: always true.
    pub pushing: bool,
    /// Inside the friction cone (within [`FORCE_TOLERANCE`]) where μ is declared; true
    /// where it is not (nothing to check).
    pub in_cone: bool,
}

/// The linear force and the moment of contact `c` in the contact-force vector `f`.
fn force_parts(c: &ContactSpec<'_>, f: &[f64]) -> ([f64; 3], [f64; 3]) {
    let mut lin = [0.0; 3];
    let mut mom = [0.0; 3];
    for (k, &d) in c.directions.iter().enumerate() {
        let v = f.get(c.offset + k).copied().unwrap_or(0.0);
        let d = d as usize;
        if d < 3 {
            lin[d] = v;
        } else if d < 6 {
            mom[d - 3] = v;
        }
    }
    (lin, mom)
}

/// Splits contact `c`'s force (its components in `f`, the whole contact-force vector)
/// into normal and tangential parts and checks the unilateral and cone conditions.
pub fn contact_force(c: &ContactSpec<'_>, f: &[f64]) -> ContactForce {
    let (lin, mom) = force_parts(c, f);
    let n = c.normal;
    let f_n = n[0] * lin[0] + n[1] * lin[1] + n[2] * lin[2];
    let t = [
        lin[0] - f_n * n[0],
        lin[1] - f_n * n[1],
        lin[2] - f_n * n[2],
    ];
    let f_t = sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
    let m_n = match c.kind {
        ContactKind::Soft => Some(n[0] * mom[0] + n[1] * mom[1] + n[2] * mom[2]),
        _ => None,
    };
    let bonded = c.kind == ContactKind::Complete;
    let pushing = bonded || f_n >= c.min_normal_force - FORCE_TOLERANCE;
    let (friction_usage, in_cone) = match (c.friction, bonded) {
        (Some(mu), false) => {
            let mut ok = f_t <= mu * f_n + FORCE_TOLERANCE;
            let mut usage = if f_n > 0.0 {
                Some(f_t / (mu * f_n))
            } else {
                None
            };
            if let (Some(mt), Some(m)) = (c.torsional_friction, m_n) {
                let m = m.abs();
                ok = ok && m <= mt * f_n + FORCE_TOLERANCE * mt.max(1.0);
                usage = usage.map(|u| u.max(m / (mt * f_n)));
            }
            (usage.filter(|u| u.is_finite()), ok)
        }
        _ => (None, true),
    };
    ContactForce {
        normal_force: f_n,
        tangential_force: f_t,
        normal_moment: m_n,
        friction_usage,
        pushing,
        in_cone,
    }
}

/// One contact's verdict ([`contact_verdict`]): its forces and whether it holds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactVerdict {
    /// The contact's forces and their checks ([`contact_force`]).
    pub force: ContactForce,
    /// Its unilateral state, for a unilateral contact.
    pub unilateral: Option<crate::UnilateralState>,
    /// It holds: pushing with at least its least normal force and inside its cone, or
    /// open (a unilateral contact that does not touch carries nothing and asks nothing).
    pub holds: bool,
}

/// The verdict of contact `i` (`i < m.n_contacts()`) for the contact forces `f` (the f
/// part of φ_d) and the unilateral contacts' states `uni` ([`crate::unilateral_states`]);
/// `None` when the model does not describe contact `i`.
pub fn contact_verdict<M: crate::GraspModel + ?Sized>(
    m: &M,
    i: usize,
    f: &[f64],
    uni: &[crate::UnilateralState],
) -> Option<ContactVerdict> {
    let c = m.contact(i)?;
    let mut force = contact_force(&c, f);
    let unilateral = m.unilateral(i).and_then(|s| uni.get(s.index)).copied();
    if unilateral.is_some_and(|u| !u.closed) {
        // open: no force, no condition to meet
        force.pushing = true;
        force.in_cone = true;
    }
    Some(ContactVerdict {
        force,
        unilateral,
        holds: force.pushing && force.in_cone,
    })
}

#[cfg(feature = "alloc")]
pub use verdict_impl::{Validity, validity};

#[cfg(feature = "alloc")]
mod verdict_impl {
    use alloc::vec;

    use nalgebra::DefaultAllocator;

    use super::{Stability, contact_verdict, stability};
    use crate::equilibrium::{EquilibriumCheck, InnerOptions, equilibrium_check};
    use crate::errors::RuntimeError;
    use crate::layout::Part;
    use crate::model::{GraspModel, ModelAllocator};
    use crate::point::ModelPoint;
    use crate::{UnilateralState, unilateral_states};

    /// Whether a state is a grasp (docs/design.md, "Physical validity"), in one answer:
    /// [`validity`].
    #[derive(Debug, Clone, PartialEq)]
    pub struct Validity {
        /// The equilibrium check with the default inner options: E = 0 within the
        /// equilibrium solve's own acceptance, unilateral contacts consistent.
        pub equilibrium: EquilibriumCheck,
        /// Every contact holds ([`super::ContactVerdict::holds`]).
        pub contacts_hold: bool,
        /// The stability test.
        pub stability: Stability,
        /// The verdict: an equilibrium, every contact holding, stable.
        pub valid: bool,
    }

    /// Is the state at `point` a grasp? An equilibrium (E = 0 within the inner solve's
    /// acceptance), every contact pushing inside its friction cone (or open, for a
    /// unilateral contact) and a strict local minimum of the potential energy: the one
    /// verdict the library's reports and a firmware's "is this a grasp?" share.
    pub fn validity<M: GraspModel>(m: &M, point: &ModelPoint<M>) -> Result<Validity, RuntimeError>
    where
        DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
    {
        let equilibrium = equilibrium_check(m, point, &InnerOptions::default())?;
        let mut uni = vec![UnilateralState::default(); m.n_unilateral()];
        unilateral_states(m, point, &mut uni)?;
        let f = &point.phi_d.as_slice()[Part::F.range(&m.dims())];
        let contacts_hold = (0..m.n_contacts())
            .filter_map(|i| contact_verdict(m, i, f, &uni))
            .all(|v| v.holds);
        let stability = stability(m, point)?;
        let valid = equilibrium.accepted && contacts_hold && stability.stable;
        Ok(Validity {
            equilibrium,
            contacts_hold,
            stability,
            valid,
        })
    }
}

#[cfg(feature = "alloc")]
pub(crate) use constraints_impl::{
    ConstraintKind, Constraints, ROWS_PER_CONTACT, contact_constraints,
};
#[cfg(feature = "alloc")]
pub use stability_impl::{STABILITY_MARGIN, Stability, stability};
#[cfg(feature = "alloc")]
pub(crate) use stability_impl::{StabilityScratch, stability_in};

#[cfg(feature = "alloc")]
mod constraints_impl {
    use super::*;
    use alloc::vec::Vec;

    /// What a contact constraint of the outer problem bounds.
    #[derive(Debug, Clone, Copy, PartialEq, Eq)]
    pub(crate) enum ConstraintKind {
        /// f_n − f_min ≥ 0.
        Pushing,
        /// μ f_n − |f_t| ≥ 0.
        Cone,
        /// f_n − |m_n| / μ_t ≥ 0 (soft contacts).
        Torsion,
        /// A bound of a task's directional compliance (dimensionless, relative to the
        /// bound; the row's `contact` is the term's index in the task).
        Task,
    }

    /// Contact constraints g ≥ 0 (all in N) with their gradients over `n_p` parameters,
    /// in storage reserved once (at most [`ROWS_PER_CONTACT`] per contact: pushing, the
    /// cone's and the torsional limit's faces); rows
    /// appended within the reserved room make no allocation.
    #[derive(Debug, Clone)]
    pub(crate) struct Constraints {
        contact: Vec<usize>,
        kind: Vec<ConstraintKind>,
        value: Vec<f64>,
        /// ∂g/∂p, row k at `k * n_p..(k + 1) * n_p`.
        grad: Vec<f64>,
        n_p: usize,
    }

    impl Constraints {
        /// Room for `rows` constraints with `n_p` gradient entries each.
        pub(crate) fn with_capacity(rows: usize, n_p: usize) -> Self {
            Constraints {
                contact: Vec::with_capacity(rows),
                kind: Vec::with_capacity(rows),
                value: Vec::with_capacity(rows),
                grad: Vec::with_capacity(rows * n_p),
                n_p,
            }
        }

        /// Forgets the rows (keeps the room); gradients of `n_p` entries from now on.
        pub(crate) fn clear(&mut self, n_p: usize) {
            self.contact.clear();
            self.kind.clear();
            self.value.clear();
            self.grad.clear();
            self.n_p = n_p;
        }

        /// Number of constraints.
        pub(crate) fn len(&self) -> usize {
            self.value.len()
        }

        /// Whether there are none.
        pub(crate) fn is_empty(&self) -> bool {
            self.value.is_empty()
        }

        /// The contact of constraint k (index of [`crate::GraspModel::contact`]).
        pub(crate) fn contact(&self, k: usize) -> usize {
            self.contact[k]
        }

        /// What constraint k bounds.
        pub(crate) fn kind(&self, k: usize) -> ConstraintKind {
            self.kind[k]
        }

        /// The values g, N.
        pub(crate) fn values(&self) -> &[f64] {
            &self.value
        }

        /// ∂g_k/∂p.
        pub(crate) fn grad(&self, k: usize) -> &[f64] {
            &self.grad[k * self.n_p..(k + 1) * self.n_p]
        }

        /// Appends one row; returns its gradient to fill (zeros).
        pub(crate) fn push(
            &mut self,
            contact: usize,
            kind: ConstraintKind,
            value: f64,
        ) -> &mut [f64] {
            self.contact.push(contact);
            self.kind.push(kind);
            self.value.push(value);
            let g0 = self.grad.len();
            self.grad.resize(g0 + self.n_p, 0.0);
            &mut self.grad[g0..]
        }
    }

    fn dot(a: &[f64; 3], b: &[f64; 3]) -> f64 {
        a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
    }

    fn cross(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    }

    /// A unit tangent of the unit normal `n`: in the plane for a planar contact (n × z),
    /// otherwise n × the coordinate axis least aligned with n.
    fn tangent_of(n: &[f64; 3], planar: bool) -> [f64; 3] {
        let axis = if planar {
            [0.0, 0.0, 1.0]
        } else {
            let a = [n[0].abs(), n[1].abs(), n[2].abs()];
            let k = if a[0] <= a[1] && a[0] <= a[2] {
                0
            } else if a[1] <= a[2] {
                1
            } else {
                2
            };
            let mut e = [0.0; 3];
            e[k] = 1.0;
            e
        };
        let t = cross(n, &axis);
        let l = sqrt(dot(&t, &t));
        [t[0] / l, t[1] / l, t[2] / l]
    }

    /// Most rows [`contact_constraints`] appends for one contact: pushing, four cone
    /// faces (two for a planar contact) and two torsion faces.
    pub(crate) const ROWS_PER_CONTACT: usize = 7;

    /// Appends to `out` the contact constraints g ≥ 0 (all in N) of contact `ci` (spec
    /// `c`) at the contact forces `f`, and their derivatives along the columns of `df`
    /// (`out`'s n_p columns of `n_f` entries, column p the change of f per unit of
    /// parameter p): pushing, then the faces of the cone and of the torsional limit where
    /// declared (at most [`ROWS_PER_CONTACT`] rows).
    /// Nothing for a complete (bonded) contact. No allocation within `out`'s room.
    pub(crate) fn contact_constraints(
        ci: usize,
        c: &ContactSpec<'_>,
        f: &[f64],
        df: &[f64],
        n_f: usize,
        out: &mut Constraints,
    ) {
        if c.kind == ContactKind::Complete {
            return;
        }
        let n_p = out.n_p;
        let col = |p: usize| force_parts(c, &df[p * n_f..(p + 1) * n_f]);
        let n = c.normal;
        let (lin, mom) = force_parts(c, f);
        let f_n = dot(&n, &lin);
        let t = [
            lin[0] - f_n * n[0],
            lin[1] - f_n * n[1],
            lin[2] - f_n * n[2],
        ];
        let tn = sqrt(dot(&t, &t));
        let m_n = dot(&n, &mom);
        let grad = out.push(ci, ConstraintKind::Pushing, f_n - c.min_normal_force);
        for (p, g) in grad.iter_mut().enumerate().take(n_p) {
            *g = dot(&n, &col(p).0);
        }
        if let Some(mu) = c.friction {
            // The cone |f_t| ≤ μ f_n as its faces μ f_n − e·f ≥ 0 for tangent unit
            // vectors e: each face is linear in f, so its linearisation is exact in f
            // wherever f_t is, the cone's apex (f = 0, not differentiable) included. A
            // planar contact's tangent space is one line, and its two faces (±e) are the
            // cone exactly. A spatial contact gets four: ±t̂ along the current f_t (the
            // +t̂ face is the cone's tangent plane, value μ f_n − |f_t|) and ±b̂ = ±n × t̂
            // (value μ f_n): their intersection, a square pyramid around the cone, is
            // necessary for it, and trial points are checked on the exact cone before
            // they are accepted. A single gradient row would bound only the change of
            // |f_t| along the current f_t: at the apex (f_t = 0, e.g. an unloaded grasp)
            // its subgradient 0 left the tangential force free, steps that slip were
            // predicted valid and every trial was rejected.
            let planar = !c.directions.contains(&2) && n[2] == 0.0;
            let t_hat = if tn > 1e-12 * (1.0 + f_n.abs()) {
                [t[0] / tn, t[1] / tn, t[2] / tn]
            } else {
                tangent_of(&n, planar)
            };
            let b_hat = cross(&n, &t_hat);
            let faces = if planar { 2 } else { 4 };
            for face in 0..faces {
                let e = match face {
                    0 => t_hat,
                    1 => [-t_hat[0], -t_hat[1], -t_hat[2]],
                    2 => b_hat,
                    _ => [-b_hat[0], -b_hat[1], -b_hat[2]],
                };
                let grad = out.push(ci, ConstraintKind::Cone, mu * f_n - dot(&e, &t));
                for (p, g) in grad.iter_mut().enumerate().take(n_p) {
                    let (l, _) = col(p);
                    // e ⊥ n: e·d f_t = e·d lin
                    *g = mu * dot(&n, &l) - dot(&e, &l);
                }
            }
            if let (Some(mt), ContactKind::Soft) = (c.torsional_friction, c.kind)
                && mt > 0.0
            {
                // |m_n| ≤ μ_t f_n as its two faces f_n ∓ m_n / μ_t ≥ 0 (exact, linear in
                // f), the one of m_n's sign first
                let sg = if m_n >= 0.0 { 1.0 } else { -1.0 };
                for side in [sg, -sg] {
                    let grad = out.push(ci, ConstraintKind::Torsion, f_n - side * m_n / mt);
                    for (p, g) in grad.iter_mut().enumerate().take(n_p) {
                        let (l, m) = col(p);
                        *g = dot(&n, &l) - side * dot(&n, &m) / mt;
                    }
                }
            }
        }
    }
}

#[cfg(feature = "alloc")]
mod stability_impl {
    use crate::model::{Dims, ModelAllocator};
    use alloc::vec;
    use alloc::vec::Vec;
    use nalgebra::{DMatrix, DMatrixViewMut, DefaultAllocator, OMatrix};

    use crate::dense::{jacobi_eigenvalues, lu_factor, lu_solve};
    use crate::errors::RuntimeError;
    use crate::eval::{check_model, check_point, jacobians};
    use crate::model::GraspModel;
    use crate::point::ModelPoint;

    /// An equilibrium is stable when the smallest eigenvalue of D H D exceeds this
    /// fraction of the largest magnitude. The rounding error of D H D (entries of Φ_d*
    /// to ≈ 1e-15 relative, combined through a unit-triangular elimination) bounds the
    /// error of its eigenvalues by ≈ 1e-14 ‖D H D‖ (Weyl's inequality); the margin is a
    /// hundred times that, so "stable" is a strict minimum, not rounding noise.
    pub const STABILITY_MARGIN: f64 = 1e-12;

    /// The stability of an equilibrium (docs/design.md, "Physical validity").
    #[derive(Debug, Clone, PartialEq)]
    pub struct Stability {
        /// Smallest eigenvalue of D H_c D, N·mm: H_c the Hessian of the potential energy
        /// V(u, q) at fixed k_q, σ, w, with u's reference point at the grasp centre
        /// ([`GraspModel::grasp_centre`]; H_c = Tᵀ H T is congruent to the Hessian in the
        /// model's u, so the sign pattern is the same, while its spread no longer grows
        /// with the distance to the object's reference point); D the variable scales of u
        /// and q (mm for lengths, 1 for angles), so that every entry is an energy per
        /// unit (N·mm).
        pub min_eigenvalue: f64,
        /// Largest eigenvalue magnitude of D H_c D, N·mm.
        pub max_eigenvalue: f64,
        /// `min_eigenvalue > STABILITY_MARGIN · max_eigenvalue`: a strict local minimum
        /// of V in (u, q).
        pub stable: bool,
        /// D H D in the model's own coordinates, (n_u + n_q)², rows and columns [u, q]
        /// (q of the free joints only when the model locks some, [`GraspModel::locked`]).
        pub scaled_hessian: DMatrix<f64>,
    }

    /// The buffers of the stability test for a model of dimensions `dims`, allocated
    /// once ([`StabilityScratch::new`]), so that [`stability_in`] makes no heap
    /// allocation for a model with `Const` dimensions. With x = (u, q) (n_x = n_u + n_q)
    /// and y = (f, τ, η) (n_y = n_d − n_x), all column-major; a locked joint's q moves
    /// from x to y and its torque-balance row from a to b ([`StabilityScratch::partition`]),
    /// so the buffers are sized for the largest n_y and n_x.
    #[derive(Debug, Clone)]
    pub(crate) struct StabilityScratch {
        dims: Dims,
        /// The columns of x and y in φ_d, and the rows a and b of E.
        x: Vec<usize>,
        y: Vec<usize>,
        ra: Vec<usize>,
        rb: Vec<usize>,
        /// A_by (n_y × n_y), factorised in place, and its pivots.
        a_by: Vec<f64>,
        ipiv: Vec<usize>,
        /// A_bx (n_y × n_x), overwritten by A_by⁻¹ A_bx.
        elim: Vec<f64>,
        /// H_c and H (n_x × n_x).
        h_c: Vec<f64>,
        h: Vec<f64>,
        /// D H_c D, overwritten by the Jacobi rotations (its eigenvalues on the diagonal).
        work: Vec<f64>,
        /// D H D (the reported `scaled_hessian`).
        pub(crate) dhd: Vec<f64>,
    }

    impl StabilityScratch {
        /// Buffers for a model of dimensions `dims`.
        pub(crate) fn new(dims: &Dims) -> Self {
            let (n_u, n_q, n_d) = (dims.n_u, dims.n_q, dims.n_d());
            // the largest sizes: n_x with no joint locked, n_y with every joint locked
            let (nx, ny) = (n_u + n_q, n_d - n_u);
            let mut w = StabilityScratch {
                dims: *dims,
                x: Vec::with_capacity(nx),
                y: Vec::with_capacity(ny),
                ra: Vec::with_capacity(nx),
                rb: Vec::with_capacity(ny),
                a_by: vec![0.0; ny * ny],
                ipiv: vec![0; ny],
                elim: vec![0.0; ny * nx],
                h_c: vec![0.0; nx * nx],
                h: vec![0.0; nx * nx],
                work: vec![0.0; nx * nx],
                dhd: vec![0.0; nx * nx],
            };
            w.partition(&[]);
            w
        }

        /// The variables x and y and the rows a and b for the joints `locked` (n_q
        /// flags, or empty for none): x = (u, q of the free joints), a = (E₁, E₂ of the
        /// free joints); y = (f, τ, η, q of the locked joints), b = (E₃, E₄, E₅, E₂ of
        /// the locked joints). A locked joint's E₄ row is (S z)_k − q_k, without τ, so its
        /// q is a dependent of the others, and its E₂ row τ_k − (Jᵀ f)_k gives τ_k (the
        /// constraint's reaction): H is then the Hessian of V over the free coordinates
        /// (docs/design.md, "Locked joints"). Within the reserved capacity: no allocation.
        fn partition(&mut self, locked: &[bool]) {
            let d = self.dims;
            let [u, f, _t, q, _e] = d.d_offsets();
            let is_locked = |k: usize| locked.get(k).copied().unwrap_or(false);
            self.x.clear();
            self.y.clear();
            self.ra.clear();
            self.rb.clear();
            self.x.extend(u..u + d.n_u);
            self.ra.extend(0..d.n_u);
            for k in 0..d.n_q {
                if !is_locked(k) {
                    self.x.push(q + k);
                    self.ra.push(d.n_u + k);
                }
            }
            // f, τ (contiguous before q), η after q
            self.y.extend(f..q);
            self.y.extend(q + d.n_q..d.n_d());
            self.rb.extend(d.n_u + d.n_q..d.n_d());
            for k in 0..d.n_q {
                if is_locked(k) {
                    self.y.push(q + k);
                    self.rb.push(d.n_u + k);
                }
            }
        }

        /// n_x = n_u + n_q.
        pub(crate) fn n_x(&self) -> usize {
            self.x.len()
        }
    }

    /// The verdict of [`stability_in`]: the fields of [`Stability`] but the matrix
    /// (which stays in the scratch).
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub(crate) struct StabilityValues {
        pub(crate) min_eigenvalue: f64,
        pub(crate) max_eigenvalue: f64,
        pub(crate) stable: bool,
    }

    /// The Hessian H of the grasp's potential energy V(u, q) = ½ Σ pᵀK_c p + ½ (Sσ −
    /// q)ᵀK_q(Sσ − q) − wᵀu at (φ_d, φ_i), and whether the state is a strict local
    /// minimum (stable).
    ///
    /// With the energy-consistent E, rows [E₁; E₂] are −∂V/∂(u, q) once f, τ, η are
    /// eliminated with rows E₃..E₅ (eq. 17); so H = −(A_ax − A_ay A_by⁻¹ A_bx), the
    /// Schur complement of Φ_d* with x = (u, q), y = (f, τ, η), a = (E₁, E₂), b = (E₃,
    /// E₄, E₅). C_g = (H⁻¹)_uu (eq. 36) is positive definite when H is, but not
    /// conversely: a negative joint stiffness can hide inside H_qq.
    ///
    /// The convenience over [`stability_in`] (the same computation on buffers
    /// allocated here, with the matrix returned owned).
    pub fn stability<M: GraspModel>(m: &M, point: &ModelPoint<M>) -> Result<Stability, RuntimeError>
    where
        DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
    {
        let dims = check_model(m)?;
        let mut w = StabilityScratch::new(&dims);
        let v = stability_in(m, point, &mut w)?;
        let nx = w.n_x();
        Ok(Stability {
            min_eigenvalue: v.min_eigenvalue,
            max_eigenvalue: v.max_eigenvalue,
            stable: v.stable,
            scaled_hessian: DMatrix::from_column_slice(nx, nx, &w.dhd[..nx * nx]),
        })
    }

    /// H_c = −(A_ax − A_ay A_by⁻¹ A_bx) (the Schur complement of the grasp-centred Φ_d*
    /// `jd`, see [`stability`]) into `w.h_c`, by the dense LU of A_by.
    fn schur_hessian<D: nalgebra::Dim>(
        jd: &OMatrix<f64, D, D>,
        w: &mut StabilityScratch,
    ) -> Result<(), RuntimeError>
    where
        DefaultAllocator: nalgebra::allocator::Allocator<D, D>,
    {
        let StabilityScratch {
            x,
            y,
            ra,
            rb,
            a_by,
            ipiv,
            elim,
            h_c,
            ..
        } = w;
        let (nx, ny) = (x.len(), y.len());
        // rows a (E₁, E₂), b (E₃, E₄, E₅), a locked joint's E₂ in b ([`StabilityScratch::partition`])
        for (c, &yc) in y.iter().enumerate() {
            for (r, &br) in rb.iter().enumerate() {
                a_by[r + c * ny] = jd[(br, yc)];
            }
        }
        for (c, &xc) in x.iter().enumerate() {
            for (r, &br) in rb.iter().enumerate() {
                elim[r + c * ny] = jd[(br, xc)];
            }
        }
        if lu_factor(a_by, ny, ny, |j| j, ipiv).is_some() {
            return Err(RuntimeError::InvalidModel {
                what: "∂(E₃, E₄, E₅)/∂(f, τ, η) is singular",
                index: 0,
            });
        }
        lu_solve(a_by, ny, ipiv, elim, nx);
        // H_c = −(A_ax − A_ay A_by⁻¹ A_bx)
        for (c, &xc) in x.iter().enumerate() {
            for (r, &ar) in ra.iter().enumerate() {
                let mut s = jd[(ar, xc)];
                for (k, &yk) in y.iter().enumerate() {
                    s -= jd[(ar, yk)] * elim[k + c * ny];
                }
                h_c[r + c * nx] = -s;
            }
        }
        Ok(())
    }

    /// [`stability`] on the buffers `w` (built for `m`'s dimensions): the Schur
    /// complement by an in-place LU with partial pivoting, the eigenvalues of D H_c D by
    /// the cyclic Jacobi method ([`crate::dense`]); D H D is left in `w.dhd`. No heap
    /// allocation for a model with `Const` dimensions.
    pub(crate) fn stability_in<M: GraspModel>(
        m: &M,
        point: &ModelPoint<M>,
        w: &mut StabilityScratch,
    ) -> Result<StabilityValues, RuntimeError>
    where
        DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
    {
        let (chart, phi_d, phi_i) = (&point.chart, &point.phi_d, &point.phi_i);
        let dims = check_model(m)?;
        check_point(m, &dims, point)?;
        if dims != w.dims {
            return Err(RuntimeError::DimensionMismatch {
                what: "n_d (of the stability buffers' model)",
                expected: w.dims.n_d(),
                found: dims.n_d(),
            });
        }
        let (d, i) = (m.dim_d(), m.dim_i());
        let mut jd = OMatrix::<f64, M::D, M::D>::zeros_generic(d, d);
        let mut ji = OMatrix::<f64, M::D, M::I>::zeros_generic(d, i);
        jacobians(m, chart, phi_d, phi_i, &mut jd, &mut ji)?;
        // In grasp-centred coordinates (the `shift` module): H becomes Tᵀ H T, a
        // congruence, so its inertia (the stability verdict) is unchanged, while a far
        // reference point no longer spreads its eigenvalues by the lever arm squared.
        let shift = crate::shift::Shift::new(m, point);
        shift.rows(&mut jd);
        shift.columns(&mut jd);
        w.partition(m.locked());
        schur_hessian(&jd, w)?;
        let StabilityScratch {
            x,
            h_c,
            h,
            work,
            dhd,
            ..
        } = w;
        let nx = x.len();
        // back to the model's own u: H = T⁻ᵀ H_c T⁻¹
        let (h, h_c, work, dhd) = (
            &mut h[..nx * nx],
            &h_c[..nx * nx],
            &mut work[..nx * nx],
            &mut dhd[..nx * nx],
        );
        h.copy_from_slice(h_c);
        let back = shift.inverse();
        {
            let mut hv = DMatrixViewMut::from_slice(h, nx, nx);
            back.rows(&mut hv);
            back.columns(&mut hv);
        }
        let vs = m.variable_scale();
        let scaled = |h: &[f64], out: &mut [f64]| {
            for c in 0..nx {
                for r in 0..nx {
                    out[r + c * nx] = 0.5 * (h[r + c * nx] + h[c + r * nx]) * vs[x[r]] * vs[x[c]];
                }
            }
        };
        scaled(h_c, work);
        scaled(h, dhd);
        if let Some(index) = work.iter().chain(dhd.iter()).position(|v| !v.is_finite()) {
            return Err(RuntimeError::NonFinite {
                what: "jacobian_d",
                index,
            });
        }
        Ok(verdict(work, nx))
    }

    /// The eigenvalues of the symmetric `nx × nx` D H_c D in `work` (overwritten by the
    /// Jacobi rotations) and the verdict: stable when the smallest exceeds
    /// [`STABILITY_MARGIN`] times the largest magnitude.
    fn verdict(work: &mut [f64], nx: usize) -> StabilityValues {
        jacobi_eigenvalues(work, nx);
        let eig = (0..nx).map(|k| work[k + k * nx]);
        let min = eig.clone().fold(f64::INFINITY, |a, v| a.min(v));
        let max = eig.fold(0.0_f64, |a, v| a.max(v.abs()));
        StabilityValues {
            min_eigenvalue: min,
            max_eigenvalue: max,
            stable: min > STABILITY_MARGIN * max,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(kind: ContactKind, dirs: &'static [u8], normal: [f64; 3]) -> ContactSpec<'static> {
        ContactSpec {
            name: "c",
            kind,
            offset: 1,
            directions: dirs,
            normal,
            friction: Some(0.5),
            torsional_friction: None,
            min_normal_force: 0.0,
        }
    }

    /// Hand-checked splits: a force of (3, 4) on a contact whose normal is +x has
    /// f_n = 3, |f_t| = 4, usage 4 / (0.5 · 3) = 8/3, outside the cone.
    #[test]
    fn split_and_cone_by_hand() {
        let c = spec(ContactKind::Hard, &[0, 1], [1.0, 0.0, 0.0]);
        let r = contact_force(&c, &[9.0, 3.0, 4.0]);
        assert_eq!(r.normal_force, 3.0);
        assert_eq!(r.tangential_force, 4.0);
        assert!((r.friction_usage.unwrap() - 8.0 / 3.0).abs() < 1e-15);
        assert!(r.pushing && !r.in_cone);
        // pulling: f_n = −3, no usage, neither pushing nor in the cone
        let r = contact_force(&c, &[9.0, -3.0, 0.0]);
        assert!(!r.pushing && !r.in_cone && r.friction_usage.is_none());
        // min_normal_force raises the bar
        let c2 = ContactSpec {
            min_normal_force: 5.0,
            ..c
        };
        assert!(!contact_force(&c2, &[0.0, 3.0, 0.0]).pushing);
    }

    /// A soft contact (normal −z of {O}) with its torsional moment: f = (0, 1, −2, m)
    /// gives f_n = 2, |f_t| = 1, m_n = −m.
    #[test]
    fn soft_contact_torsion() {
        let c = ContactSpec {
            torsional_friction: Some(3.0),
            offset: 0,
            ..spec(ContactKind::Soft, &[0, 1, 2, 5], [0.0, 0.0, -1.0])
        };
        let r = contact_force(&c, &[0.0, 1.0, -2.0, 5.0]);
        assert_eq!(r.normal_force, 2.0);
        assert_eq!(r.tangential_force, 1.0);
        assert_eq!(r.normal_moment, Some(-5.0));
        // |m_n| = 5 ≤ μ_t f_n = 6, |f_t| = 1 ≤ μ f_n = 1 (on the boundary)
        assert!(r.in_cone);
        let r = contact_force(&c, &[0.0, 1.0, -2.0, 7.0]);
        assert!(!r.in_cone);
    }
}
