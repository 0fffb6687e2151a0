//! Physical validity of an equilibrium (DESIGN.md, "Physical validity"): the contact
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

/// Splits contact `c`'s force (its components in `f`, the whole contact-force vector)
/// into normal and tangential parts and checks the unilateral and cone conditions.
pub fn contact_force(c: &ContactSpec<'_>, f: &[f64]) -> ContactForce {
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

#[cfg(feature = "std")]
pub(crate) use constraints_impl::{ConstraintKind, contact_constraints};
#[cfg(feature = "std")]
pub use stability_impl::{STABILITY_MARGIN, Stability, stability};

#[cfg(feature = "std")]
mod constraints_impl {
    use super::*;

    /// What a contact constraint of the outer problem bounds.
    #[derive(Debug, Clone, Copy, PartialEq, Eq)]
    pub(crate) enum ConstraintKind {
        /// f_n − f_min ≥ 0.
        Pushing,
        /// μ f_n − |f_t| ≥ 0.
        Cone,
        /// f_n − |m_n| / μ_t ≥ 0 (soft contacts).
        Torsion,
    }

    /// The contact constraints g ≥ 0 (all in N) at contact forces `f`, and their
    /// derivatives along `df` (one column per parameter, each the change of f): rows
    /// (contact index, kind, value, gradient).
    pub(crate) fn contact_constraints(
        specs: &[ContactSpec<'_>],
        f: &[f64],
        df: &[Vec<f64>],
    ) -> Vec<(usize, ConstraintKind, f64, Vec<f64>)> {
        let parts = |c: &ContactSpec<'_>, f: &[f64]| {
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
        };
        let dot = |a: &[f64; 3], b: &[f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        let mut out = Vec::new();
        for (ci, c) in specs.iter().enumerate() {
            if c.kind == ContactKind::Complete {
                continue;
            }
            let n = c.normal;
            let (lin, mom) = parts(c, f);
            let f_n = dot(&n, &lin);
            let t = [
                lin[0] - f_n * n[0],
                lin[1] - f_n * n[1],
                lin[2] - f_n * n[2],
            ];
            let tn = dot(&t, &t).sqrt();
            let m_n = dot(&n, &mom);
            let dparts: Vec<([f64; 3], [f64; 3])> = df.iter().map(|d| parts(c, d)).collect();
            let d_fn: Vec<f64> = dparts.iter().map(|(l, _)| dot(&n, l)).collect();
            out.push((
                ci,
                ConstraintKind::Pushing,
                f_n - c.min_normal_force,
                d_fn.clone(),
            ));
            if let Some(mu) = c.friction {
                // d|f_t| = (t/|t|)ᵀ (d lin − d f_n n); at f_t = 0 the cone's edge is not
                // differentiable and 0 is the subgradient taken (trial points are checked
                // exactly before they are accepted)
                let grad = dparts
                    .iter()
                    .zip(&d_fn)
                    .map(|((l, _), &dn)| {
                        let dt = if tn > 1e-12 * (1.0 + f_n.abs()) {
                            let dl = [l[0] - dn * n[0], l[1] - dn * n[1], l[2] - dn * n[2]];
                            dot(&t, &dl) / tn
                        } else {
                            0.0
                        };
                        mu * dn - dt
                    })
                    .collect();
                out.push((ci, ConstraintKind::Cone, mu * f_n - tn, grad));
                if let (Some(mt), ContactKind::Soft) = (c.torsional_friction, c.kind)
                    && mt > 0.0
                {
                    {
                        let sg = if m_n >= 0.0 { 1.0 } else { -1.0 };
                        let grad = dparts
                            .iter()
                            .zip(&d_fn)
                            .map(|((_, m), &dn)| dn - sg * dot(&n, m) / mt)
                            .collect();
                        out.push((ci, ConstraintKind::Torsion, f_n - m_n.abs() / mt, grad));
                    }
                }
            }
        }
        out
    }
}

#[cfg(feature = "std")]
mod stability_impl {
    use crate::model::ModelAllocator;
    use nalgebra::{DMatrix, DefaultAllocator, OMatrix, OVector};

    use crate::chart::Chart;
    use crate::errors::RuntimeError;
    use crate::eval::{check_model, check_point, jacobians};
    use crate::model::GraspModel;

    /// An equilibrium is stable when the smallest eigenvalue of D H D exceeds this
    /// fraction of the largest magnitude. The rounding error of D H D (entries of Φ_d*
    /// to ≈ 1e-15 relative, combined through a unit-triangular elimination) bounds the
    /// error of its eigenvalues by ≈ 1e-14 ‖D H D‖ (Weyl's inequality); the margin is a
    /// hundred times that, so "stable" is a strict minimum, not rounding noise.
    pub const STABILITY_MARGIN: f64 = 1e-12;

    /// The stability of an equilibrium (DESIGN.md, "Physical validity").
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
        /// D H D in the model's own coordinates, (n_u + n_q)², rows and columns [u, q].
        pub scaled_hessian: DMatrix<f64>,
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
    pub fn stability<M: GraspModel>(
        m: &M,
        chart: &Chart,
        phi_d: &OVector<f64, M::D>,
        phi_i: &OVector<f64, M::I>,
    ) -> Result<Stability, RuntimeError>
    where
        DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
    {
        let dims = check_model(m)?;
        check_point(m, &dims, chart, phi_d, phi_i)?;
        let (d, i) = (m.dim_d(), m.dim_i());
        let mut jd = OMatrix::<f64, M::D, M::D>::zeros_generic(d, d);
        let mut ji = OMatrix::<f64, M::D, M::I>::zeros_generic(d, i);
        jacobians(
            m,
            chart,
            phi_d.as_slice(),
            phi_i.as_slice(),
            &mut jd,
            &mut ji,
        )?;
        // In grasp-centred coordinates (the `shift` module): H becomes Tᵀ H T, a
        // congruence, so its inertia (the stability verdict) is unchanged, while a far
        // reference point no longer spreads its eigenvalues by the lever arm squared.
        let shift =
            crate::shift::Shift::new(m, chart.as_slice(), phi_d.as_slice(), phi_i.as_slice());
        shift.rows(&mut jd);
        shift.columns(&mut jd);
        let [u, _f, _t, q, _e] = dims.d_offsets();
        let (n_u, n_q, n_d) = (dims.n_u, dims.n_q, dims.n_d());
        let x: Vec<usize> = (u..u + n_u).chain(q..q + n_q).collect();
        let y: Vec<usize> = (0..n_d).filter(|c| !x.contains(c)).collect();
        let a: Vec<usize> = (0..n_u + n_q).collect();
        let b: Vec<usize> = (n_u + n_q..n_d).collect();
        let sub = |rows: &[usize], cols: &[usize]| {
            DMatrix::from_fn(rows.len(), cols.len(), |r, c| jd[(rows[r], cols[c])])
        };
        let (a_ax, a_ay, a_by, a_bx) = (sub(&a, &x), sub(&a, &y), sub(&b, &y), sub(&b, &x));
        let Some(elim) = a_by.lu().solve(&a_bx) else {
            return Err(RuntimeError::InvalidModel {
                what: "∂(E₃, E₄, E₅)/∂(f, τ, η) is singular",
                index: 0,
            });
        };
        let h_centred = -(a_ax - a_ay * elim);
        // back to the model's own u: H = T⁻ᵀ H_c T⁻¹
        let mut h = h_centred.clone();
        let back = shift.inverse();
        back.rows(&mut h);
        back.columns(&mut h);
        let vs = m.variable_scale();
        let nx = x.len();
        let scaled = |h: &DMatrix<f64>| {
            DMatrix::from_fn(nx, nx, |r, c| {
                0.5 * (h[(r, c)] + h[(c, r)]) * vs[x[r]] * vs[x[c]]
            })
        };
        let (dhd_centred, dhd) = (scaled(&h_centred), scaled(&h));
        if let Some(index) = dhd_centred
            .iter()
            .chain(dhd.iter())
            .position(|v| !v.is_finite())
        {
            return Err(RuntimeError::NonFinite {
                what: "jacobian_d",
                index,
            });
        }
        let eig = dhd_centred.symmetric_eigenvalues();
        let min = eig.iter().fold(f64::INFINITY, |a, &v| a.min(v));
        let max = eig.iter().fold(0.0_f64, |a, &v| a.max(v.abs()));
        Ok(Stability {
            min_eigenvalue: min,
            max_eigenvalue: max,
            stable: min > STABILITY_MARGIN * max,
            scaled_hessian: dhd,
        })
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
