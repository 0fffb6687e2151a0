//! The models compiled in by `build.rs`: one module of generated code per model under
//! `models/`, and a zero-sized type per model implementing
//! [`GraspModel`](graspc_runtime::GraspModel) with fixed sizes (no heap allocation).

/// Implements `GraspModel` for the generated module `$m` as the unit struct `$ty`.
macro_rules! compiled_model {
    ($m:ident, $ty:ident) => {
        /// The compiled-in model of the same name (fixed sizes, no heap allocation).
        #[derive(Debug, Clone, Copy, Default)]
        pub struct $ty;

        impl $ty {
            #[inline]
            fn phi(phi_d: &[f64], phi_i: &[f64]) -> [f64; $m::N_PHI] {
                let mut phi = [0.0; $m::N_PHI];
                phi[..$m::N_D].copy_from_slice(phi_d);
                phi[$m::N_D..].copy_from_slice(phi_i);
                phi
            }

            #[inline]
            fn chart(chart: &[f64]) -> [f64; $m::N_CHART] {
                let mut c = [0.0; $m::N_CHART];
                c.copy_from_slice(chart);
                c
            }
        }

        impl graspc_runtime::GraspModel for $ty {
            type D = nalgebra::Const<{ $m::N_D }>;
            type I = nalgebra::Const<{ $m::N_I }>;
            type U = nalgebra::Const<{ $m::N_U }>;

            fn name(&self) -> &str {
                $m::NAME
            }
            fn dims(&self) -> graspc_runtime::Dims {
                graspc_runtime::Dims {
                    n_u: $m::N_U,
                    n_c: $m::N_C,
                    n_q: $m::N_Q,
                    n_s: $m::N_S,
                }
            }
            fn dim_d(&self) -> Self::D {
                nalgebra::Const
            }
            fn dim_i(&self) -> Self::I {
                nalgebra::Const
            }
            fn dim_u(&self) -> Self::U {
                nalgebra::Const
            }
            fn chart_len(&self) -> usize {
                $m::N_CHART
            }
            fn initial_chart(&self, out: &mut [f64]) {
                out.copy_from_slice(&$m::CHART0);
            }
            fn residual(&self, chart: &[f64], phi_d: &[f64], phi_i: &[f64], out: &mut [f64]) {
                let phi = Self::phi(phi_d, phi_i);
                let chart = Self::chart(chart);
                let mut r = [0.0; $m::N_D];
                $m::residual(&phi, &chart, &mut r);
                out.copy_from_slice(&r);
            }
            fn jacobians(
                &self,
                chart: &[f64],
                phi_d: &[f64],
                phi_i: &[f64],
                jac_d: &mut [f64],
                jac_i: &mut [f64],
            ) {
                let phi = Self::phi(phi_d, phi_i);
                let chart = Self::chart(chart);
                let mut nz = [0.0; $m::PHI_D_STAR_NNZ];
                $m::phi_d_star(&phi, &chart, &mut nz);
                jac_d.fill(0.0);
                for k in 0..$m::PHI_D_STAR_NNZ {
                    let (r, c) = (
                        $m::PHI_D_STAR_ROWS[k] as usize,
                        $m::PHI_D_STAR_COLS[k] as usize,
                    );
                    jac_d[c * $m::N_D + r] = nz[k];
                }
                let mut nz = [0.0; $m::PHI_I_STAR_NNZ];
                $m::phi_i_star(&phi, &chart, &mut nz);
                jac_i.fill(0.0);
                for k in 0..$m::PHI_I_STAR_NNZ {
                    let (r, c) = (
                        $m::PHI_I_STAR_ROWS[k] as usize,
                        $m::PHI_I_STAR_COLS[k] as usize,
                    );
                    jac_i[c * $m::N_D + r] = nz[k];
                }
            }
            fn residual_scale(&self) -> &[f64] {
                &$m::RESIDUAL_SCALE
            }
            fn variable_scale(&self) -> &[f64] {
                &$m::VARIABLE_SCALE
            }
            fn initial_phi_d(&self, out: &mut [f64]) {
                out.fill(0.0);
                out[..$m::N_U].copy_from_slice(&$m::U0);
            }
            fn kq0(&self) -> &[f64] {
                &$m::KQ0
            }
            fn kq_min(&self) -> &[f64] {
                &$m::KQ_MIN
            }
            fn kq_max(&self) -> &[f64] {
                &$m::KQ_MAX
            }
            fn sigma_bounds(&self) -> Option<(&[f64], &[f64])> {
                match &$m::SIGMA_BOUNDS {
                    Some((lo, hi)) => Some((&lo[..], &hi[..])),
                    None => None,
                }
            }
            fn u_is_angle(&self) -> &[bool] {
                &$m::U_IS_ANGLE
            }
            fn variable_name(&self, i: usize) -> &str {
                $m::PHI_NAMES.get(i).copied().unwrap_or("")
            }
            fn n_contacts(&self) -> usize {
                $m::N_CONTACTS
            }
            fn contact(&self, i: usize) -> Option<graspc_runtime::ContactSpec<'_>> {
                if i >= $m::N_CONTACTS {
                    return None;
                }
                let offset = $m::CONTACT_OFFSETS[i];
                let end = $m::CONTACT_OFFSETS.get(i + 1).copied().unwrap_or($m::N_C);
                Some(graspc_runtime::ContactSpec {
                    name: $m::CONTACT_NAMES[i],
                    kind: match $m::CONTACT_TYPES[i] {
                        0 => graspc_runtime::ContactKind::Hard,
                        1 => graspc_runtime::ContactKind::Soft,
                        _ => graspc_runtime::ContactKind::Complete,
                    },
                    offset,
                    directions: &$m::CONTACT_DIRECTIONS[offset..end],
                    normal: $m::CONTACT_NORMALS[i],
                    friction: $m::CONTACT_FRICTION[i],
                    torsional_friction: $m::CONTACT_TORSIONAL_FRICTION[i],
                    min_normal_force: $m::CONTACT_MIN_NORMAL_FORCE[i],
                })
            }
        }
    };
}

include!(concat!(env!("OUT_DIR"), "/models.rs"));
