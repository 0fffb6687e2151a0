//! graspc in firmware: generated models (`generated/rrr2d.rs`, the paper's 2-RRR gripper;
//! with the features `pinch3d` and `dlr_hit_ii` also those two) and the `graspc-runtime`
//! crate without its `std` feature, behind an `extern "C"` API. No heap, no std:
//! `scripts/firmware-test` builds this crate as a static library with `panic = "abort"`,
//! checks that it references no allocator or libc heap symbol, and calls it from
//! `c/main.c` through `include/graspc_firmware.h`, which cbindgen generates from this
//! file (`tests/header.rs` keeps the committed header current).
//!
//! Stack use is measured, not estimated: `c/main.c` paints the stack below its frame,
//! calls each model's function once and reports the deepest byte written (the README's
//! *In firmware* gives the figures). Every matrix is a fixed-size nalgebra array on the
//! stack; no call allocates.
#![cfg_attr(not(test), no_std)]
#![deny(missing_docs)]

use graspc_runtime::nalgebra::{Const, SVector};
use graspc_runtime::{Chart, GraspModel, InnerOptions};

/// The generated model (`generated/rrr2d.rs`, byte-identical to what the build produces).
#[allow(clippy::all, clippy::pedantic, unused, missing_docs)]
pub mod rrr2d {
    include!("../../../generated/rrr2d.rs");
}

/// The generated model (`generated/pinch3d.rs`).
#[cfg(feature = "pinch3d")]
#[allow(clippy::all, clippy::pedantic, unused, missing_docs)]
pub mod pinch3d {
    include!("../../../generated/pinch3d.rs");
}

/// The generated model (`generated/dlr_hit_ii.rs`).
#[cfg(feature = "dlr_hit_ii")]
#[allow(clippy::all, clippy::pedantic, unused, missing_docs)]
pub mod dlr_hit_ii {
    include!("../../../generated/dlr_hit_ii.rs");
}

/// Status codes of the C API.
pub const GRASPC_OK: i32 = 0;
/// The equilibrium solve did not converge (the output is not written).
pub const GRASPC_NO_EQUILIBRIUM: i32 = 3;
/// A solver error (singular grasp, non-finite value, bad input).
pub const GRASPC_ERROR: i32 = 2;

/// rrr2d: joints (length of `kq`).
pub const GRASPC_RRR2D_NQ: usize = 6;
/// rrr2d: synergies (length of `sigma`).
pub const GRASPC_RRR2D_NS: usize = 3;
/// rrr2d: object coordinates (C_g is NU × NU).
pub const GRASPC_RRR2D_NU: usize = 3;
const _: () = assert!(
    GRASPC_RRR2D_NQ == rrr2d::N_Q && GRASPC_RRR2D_NS == rrr2d::N_S && GRASPC_RRR2D_NU == rrr2d::N_U
);

/// pinch3d: joints (length of `kq`).
#[cfg(feature = "pinch3d")]
pub const GRASPC_PINCH3D_NQ: usize = 6;
/// pinch3d: synergies (length of `sigma`).
#[cfg(feature = "pinch3d")]
pub const GRASPC_PINCH3D_NS: usize = 2;
/// pinch3d: object coordinates (C_g is NU × NU).
#[cfg(feature = "pinch3d")]
pub const GRASPC_PINCH3D_NU: usize = 6;
#[cfg(feature = "pinch3d")]
const _: () = assert!(
    GRASPC_PINCH3D_NQ == pinch3d::N_Q
        && GRASPC_PINCH3D_NS == pinch3d::N_S
        && GRASPC_PINCH3D_NU == pinch3d::N_U
);

/// dlr_hit_ii: joints (length of `kq`).
#[cfg(feature = "dlr_hit_ii")]
pub const GRASPC_DLR_HIT_II_NQ: usize = 9;
/// dlr_hit_ii: synergies (length of `sigma`).
#[cfg(feature = "dlr_hit_ii")]
pub const GRASPC_DLR_HIT_II_NS: usize = 1;
/// dlr_hit_ii: object coordinates (C_g is NU × NU).
#[cfg(feature = "dlr_hit_ii")]
pub const GRASPC_DLR_HIT_II_NU: usize = 6;
#[cfg(feature = "dlr_hit_ii")]
const _: () = assert!(
    GRASPC_DLR_HIT_II_NQ == dlr_hit_ii::N_Q
        && GRASPC_DLR_HIT_II_NS == dlr_hit_ii::N_S
        && GRASPC_DLR_HIT_II_NU == dlr_hit_ii::N_U
);

/// Reads the C arguments: `kq` (n_q doubles, or NULL for the model's own stiffness),
/// `sigma` (n_s doubles), `c_out` (n_u² doubles); solves and writes C_g row-major.
///
/// # Safety
/// The non-null pointers must point to that many readable (`kq`, `sigma`) and writable
/// (`c_out`) doubles.
unsafe fn call<M, const ND: usize, const NI: usize, const NU: usize>(
    m: &M,
    kq: *const f64,
    sigma: *const f64,
    c_out: *mut f64,
) -> i32
where
    M: GraspModel<D = Const<ND>, I = Const<NI>, U = Const<NU>>,
{
    if sigma.is_null() || c_out.is_null() {
        return GRASPC_ERROR;
    }
    let d = m.dims();
    // SAFETY: the caller guarantees the sizes (see the exported functions' contracts).
    let (kq, sigma, out) = unsafe {
        (
            if kq.is_null() {
                m.kq0()
            } else {
                core::slice::from_raw_parts(kq, d.n_q)
            },
            core::slice::from_raw_parts(sigma, d.n_s),
            core::slice::from_raw_parts_mut(c_out, NU * NU),
        )
    };
    match compliance::<M, ND, NI, NU>(m, kq, sigma, out) {
        Ok(()) => GRASPC_OK,
        Err(code) => code,
    }
}

/// Solves the rrr2d equilibrium for joint stiffness `kq` (6 values, N·mm/rad; NULL: the
/// model's own) and synergy references `sigma` (3 values, rad, relative to q0), w = 0,
/// from the initial state, and writes the grasp compliance C_g (eq. 36) row-major into
/// `c_out` (9 values: mm/N, rad/N, rad/(N·mm)). Returns [`GRASPC_OK`] or an error status;
/// `c_out` is written only on success.
///
/// # Safety
/// `kq` must be NULL or point to 6 readable doubles, `sigma` to 3, `c_out` to 9 writable
/// ones.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn graspc_rrr2d_compliance(
    kq: *const f64,
    sigma: *const f64,
    c_out: *mut f64,
) -> i32 {
    // SAFETY: forwarded contract.
    unsafe { call(&rrr2d::Rrr2d, kq, sigma, c_out) }
}

/// [`graspc_rrr2d_compliance`] for pinch3d: `kq` 6 values (or NULL), `sigma` 2, `c_out`
/// 36 (rows and columns x, y, z, rotations about x, y, z of {A}).
///
/// # Safety
/// `kq` must be NULL or point to 6 readable doubles, `sigma` to 2, `c_out` to 36
/// writable ones.
#[cfg(feature = "pinch3d")]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn graspc_pinch3d_compliance(
    kq: *const f64,
    sigma: *const f64,
    c_out: *mut f64,
) -> i32 {
    // SAFETY: forwarded contract.
    unsafe { call(&pinch3d::Pinch3d, kq, sigma, c_out) }
}

/// [`graspc_rrr2d_compliance`] for dlr_hit_ii: `kq` 9 values (or NULL), `sigma` 1,
/// `c_out` 36 (rows and columns x, y, z, rotations about x, y, z of {A}).
///
/// # Safety
/// `kq` must be NULL or point to 9 readable doubles, `sigma` to 1, `c_out` to 36
/// writable ones.
#[cfg(feature = "dlr_hit_ii")]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn graspc_dlr_hit_ii_compliance(
    kq: *const f64,
    sigma: *const f64,
    c_out: *mut f64,
) -> i32 {
    // SAFETY: forwarded contract.
    unsafe { call(&dlr_hit_ii::DlrHitIi, kq, sigma, c_out) }
}

/// C_g row-major into `out` (n_u² values) at the equilibrium for (k_q, σ), w = 0.
pub fn compliance<M, const ND: usize, const NI: usize, const NU: usize>(
    m: &M,
    kq: &[f64],
    sigma: &[f64],
    out: &mut [f64],
) -> Result<(), i32>
where
    M: GraspModel<D = Const<ND>, I = Const<NI>, U = Const<NU>>,
{
    let d = m.dims();
    let [_, k0, s0] = d.i_offsets();
    if kq.len() != d.n_q
        || sigma.len() != d.n_s
        || out.len() != NU * NU
        || kq.iter().any(|&k| k.is_nan() || k <= 0.0)
        || sigma.iter().any(|s| !s.is_finite())
    {
        return Err(GRASPC_ERROR);
    }
    let mut phi_d = SVector::<f64, ND>::zeros();
    m.initial_phi_d(phi_d.as_mut_slice());
    let mut phi_i = SVector::<f64, NI>::zeros();
    phi_i.as_mut_slice()[k0..s0].copy_from_slice(kq);
    phi_i.as_mut_slice()[s0..].copy_from_slice(sigma);
    let mut chart = Chart::initial(m);
    let rep = graspc_runtime::solve_equilibrium(
        m,
        &mut chart,
        &mut phi_d,
        &phi_i,
        &InnerOptions::default(),
    )
    .map_err(|_| GRASPC_ERROR)?;
    if !rep.converged() {
        return Err(GRASPC_NO_EQUILIBRIUM);
    }
    let t = graspc_runtime::tangent(m, &chart, &phi_d, &phi_i).map_err(|_| GRASPC_ERROR)?;
    let c = graspc_runtime::compliance(m, &t);
    for r in 0..NU {
        for k in 0..NU {
            out[r * NU + k] = c[(r, k)];
        }
    }
    Ok(())
}

/// The panic handler of the static library (feature `panic-handler`, which
/// `scripts/firmware-test` enables; a workspace build links std through feature
/// unification and must not define one).
#[cfg(all(not(test), feature = "panic-handler"))]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo<'_>) -> ! {
    // built with panic = "abort" for firmware; nothing here allocates or unwinds
    loop {}
}

#[cfg(test)]
mod tests {
    /// The paper's (43): the unloaded compliance at k_q = 300 in closed form (C11 =
    /// 503/60, C22 = 63503/10060, C33 = 503/37500, C13 = 1/6, the rest 0; derived in
    /// tests/compliance.rs), through the firmware path. Tolerance 1e-9 relative: a direct
    /// solve with rcond ≈ 3e-5 keeps ~11 digits.
    #[test]
    fn the_firmware_path_gives_43() {
        let mut c = [0.0; 9];
        super::compliance(&super::rrr2d::Rrr2d, &[300.0; 6], &[0.0; 3], &mut c).unwrap();
        let exact = [
            503.0 / 60.0,
            0.0,
            1.0 / 6.0,
            0.0,
            63503.0 / 10060.0,
            0.0,
            1.0 / 6.0,
            0.0,
            503.0 / 37500.0,
        ];
        for (g, e) in c.iter().zip(exact) {
            assert!((g - e).abs() <= 1e-9 * 8.4, "{c:?}");
        }
    }
}
