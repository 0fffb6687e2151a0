//! graspc in firmware: `generated/rrr2d.rs` (the paper's 2-RRR gripper) and the
//! `graspc-runtime` crate without its `std` feature, behind an `extern "C"` API. No heap,
//! no std: `scripts/firmware-test` builds this crate as a static library with
//! `panic = "abort"`, checks that it references no allocator or libc heap symbol, and
//! calls it from `c/main.c` through `include/graspc_rrr2d.h`.
//!
//! Stack use (an estimate from the sizes, not a measurement): every matrix is a
//! fixed-size nalgebra array on the stack; the largest live set is the tangent's Φ_d*
//! (n_d² doubles), Φ_i* (n_d · n_i) and the LU factors of Φ_d*, a few copies of
//! n_d · (n_d + n_i) · 8 bytes: for rrr2d (n_d = 22, n_i = 12) 5.8 KiB per copy, for pinch3d
//! (n_d = 27, n_i = 14) 8.6 KiB, for dlr_hit_ii (n_d = 52, n_i = 22) 30.1 KiB. Budget a few
//! times that.
#![cfg_attr(not(test), no_std)]
#![deny(missing_docs)]

use graspc_runtime::nalgebra::SVector;
use graspc_runtime::{Chart, GraspModel, InnerOptions};

/// The generated model (`generated/rrr2d.rs`, byte-identical to what the build produces).
#[allow(clippy::all, clippy::pedantic, unused, missing_docs)]
pub mod rrr2d {
    include!("../../../generated/rrr2d.rs");
}

use rrr2d::Rrr2d;

/// Status codes of the C API.
pub const GRASPC_OK: i32 = 0;
/// The equilibrium solve did not converge (the output is not written).
pub const GRASPC_NO_EQUILIBRIUM: i32 = 3;
/// A solver error (singular grasp, non-finite value, bad input).
pub const GRASPC_ERROR: i32 = 2;

/// Solves the rrr2d equilibrium for joint stiffness `kq` (6 values, N·mm/rad) and synergy
/// references `sigma` (3 values, rad, relative to q0), w = 0, from the initial state, and
/// writes the grasp compliance C_g (eq. 36) row-major into `c_out` (9 values: mm/N,
/// rad/N, rad/(N·mm)). Returns [`GRASPC_OK`] or an error status; `c_out` is written only
/// on success.
///
/// # Safety
/// `kq` must point to 6 readable doubles, `sigma` to 3, `c_out` to 9 writable ones.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn graspc_rrr2d_compliance(
    kq: *const f64,
    sigma: *const f64,
    c_out: *mut f64,
) -> i32 {
    if kq.is_null() || sigma.is_null() || c_out.is_null() {
        return GRASPC_ERROR;
    }
    // SAFETY: the caller guarantees the sizes (see the function's contract).
    let (kq, sigma, out) = unsafe {
        (
            core::slice::from_raw_parts(kq, rrr2d::N_Q),
            core::slice::from_raw_parts(sigma, rrr2d::N_S),
            core::slice::from_raw_parts_mut(c_out, rrr2d::N_U * rrr2d::N_U),
        )
    };
    match compliance(kq, sigma) {
        Ok(c) => {
            out.copy_from_slice(&c);
            GRASPC_OK
        }
        Err(code) => code,
    }
}

/// C_g row-major at the equilibrium for (k_q, σ), w = 0.
pub fn compliance(kq: &[f64], sigma: &[f64]) -> Result<[f64; rrr2d::N_U * rrr2d::N_U], i32> {
    let m = Rrr2d;
    let d = m.dims();
    let [_, k0, s0] = d.i_offsets();
    if kq.len() != d.n_q || sigma.len() != d.n_s || kq.iter().any(|&k| k.is_nan() || k <= 0.0) {
        return Err(GRASPC_ERROR);
    }
    let mut phi_d = SVector::<f64, { rrr2d::N_D }>::zeros();
    m.initial_phi_d(phi_d.as_mut_slice());
    let mut phi_i = SVector::<f64, { rrr2d::N_I }>::zeros();
    phi_i.as_mut_slice()[k0..s0].copy_from_slice(kq);
    phi_i.as_mut_slice()[s0..].copy_from_slice(sigma);
    let mut chart = Chart::initial(&m);
    let rep = graspc_runtime::solve_equilibrium(
        &m,
        &mut chart,
        &mut phi_d,
        &phi_i,
        &InnerOptions::default(),
    )
    .map_err(|_| GRASPC_ERROR)?;
    if !rep.converged {
        return Err(GRASPC_NO_EQUILIBRIUM);
    }
    let t = graspc_runtime::tangent(&m, &chart, &phi_d, &phi_i).map_err(|_| GRASPC_ERROR)?;
    let c = graspc_runtime::compliance(&m, &t);
    let n = d.n_u;
    let mut out = [0.0; rrr2d::N_U * rrr2d::N_U];
    for r in 0..n {
        for k in 0..n {
            out[r * n + k] = c[(r, k)];
        }
    }
    Ok(out)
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
        let c = super::compliance(&[300.0; 6], &[0.0; 3]).unwrap();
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
