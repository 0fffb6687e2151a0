//! graspc in firmware: generated models (`generated/rrr2d.rs`, the paper's 2-RRR gripper;
//! with the features `pinch3d` and `dlr_hit_ii` also those two) and the `graspc-runtime`
//! crate without its `std` feature, behind an `extern "C"` API. No std, no libc heap:
//! `scripts/firmware-test` builds this crate as a static library with `panic = "abort"`,
//! checks that it references no allocator or libc heap symbol, and calls it from
//! `c/main.c` through `include/graspc_firmware.h`, which cbindgen generates from this
//! file (`tests/header.rs` keeps the committed header current).
//!
//! The equilibrium, C_g ([`graspc_rrr2d_compliance`], ...) use no heap at all: every
//! matrix is a fixed-size nalgebra array on the stack. The regulation
//! ([`graspc_rrr2d_regulate`], Algorithm 1) runs on a `RegulateWorkspace` whose buffers
//! are allocated once, when it is built, from a static arena ([`arena`], the
//! `#[global_allocator]` of the static library, feature `arena-allocator`); its `run`
//! then allocates nothing, which the C function reports (the arena counts allocations).
//!
//! Stack use is measured, not estimated: `c/main.c` paints the stack below its frame,
//! calls each function once and reports the deepest byte written
//! (docs/generated-code.md, *In firmware*, gives the figures).
#![cfg_attr(not(test), no_std)]
#![deny(missing_docs)]

extern crate alloc;

pub mod arena;

use graspc_runtime::nalgebra::{Const, SVector};
use graspc_runtime::regulate::{OuterStop, RegulateOptions, RegulateWorkspace, Vary};
use graspc_runtime::{Chart, GraspModel, InnerOptions, Part};

/// The static library's global allocator: the arena the regulation's workspace is built
/// in (never malloc; see [`arena`]).
#[cfg(all(not(test), feature = "arena-allocator"))]
#[global_allocator]
pub static ARENA: arena::Arena = arena::Arena::new();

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
    let (k, s) = (Part::Kq.range(&d), Part::Sigma.range(&d));
    if kq.len() != d.n_q
        || sigma.len() != d.n_s
        || out.len() != NU * NU
        || kq.iter().any(|&k| k.is_nan() || k <= 0.0)
        || sigma.iter().any(|s| !s.is_finite())
    {
        return Err(GRASPC_ERROR);
    }
    let mut phi_d = SVector::<f64, ND>::zeros();
    m.initial_phi_d(&mut phi_d);
    let mut phi_i = SVector::<f64, NI>::zeros();
    phi_i.as_mut_slice()[k].copy_from_slice(kq);
    phi_i.as_mut_slice()[s].copy_from_slice(sigma);
    let mut point = graspc_runtime::Point::new(Chart::initial(m), phi_d, phi_i);
    let rep = graspc_runtime::solve_equilibrium(m, &mut point, &InnerOptions::default())
        .map_err(|_| GRASPC_ERROR)?;
    if !rep.converged() {
        return Err(GRASPC_NO_EQUILIBRIUM);
    }
    let t = graspc_runtime::tangent(m, &point).map_err(|_| GRASPC_ERROR)?;
    let c = graspc_runtime::compliance(m, &t);
    for r in 0..NU {
        for k in 0..NU {
            out[r * NU + k] = c[(r, k)];
        }
    }
    Ok(())
}

/// Bit of [`graspc_rrr2d_is_grasp`]'s verdict: the state is an equilibrium (E = 0 within
/// the equilibrium solve's acceptance).
pub const GRASPC_GRASP_EQUILIBRIUM: i32 = 1;
/// Bit of the verdict: every contact pushes, with at least its least normal force,
/// inside its friction cone.
pub const GRASPC_GRASP_CONTACTS_HOLD: i32 = 2;
/// Bit of the verdict: the equilibrium is stable (a strict minimum of the energy).
pub const GRASPC_GRASP_STABLE: i32 = 4;
/// The verdict of a valid grasp: every bit set.
pub const GRASPC_GRASP_VALID: i32 =
    GRASPC_GRASP_EQUILIBRIUM | GRASPC_GRASP_CONTACTS_HOLD | GRASPC_GRASP_STABLE;

/// Is the equilibrium of rrr2d for joint stiffness `kq` (6 values, or NULL: the model's),
/// synergy references `sigma` (3) and the load `w` on the object (3 values: N, N, N·mm) a
/// grasp? Solves it from the initial state and writes the runtime's verdict
/// (`graspc_runtime::validity`) into `verdict_out` as the bits `GRASPC_GRASP_*`
/// ([`GRASPC_GRASP_VALID`]: all of them). Returns [`GRASPC_OK`],
/// [`GRASPC_NO_EQUILIBRIUM`] when the solve does not converge, or [`GRASPC_ERROR`] (bad
/// input); `verdict_out` is written only on success.
///
/// # Safety
/// `kq` must be NULL or point to 6 readable doubles, `sigma` and `w` to 3, and
/// `verdict_out` to a writable `int32_t`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn graspc_rrr2d_is_grasp(
    kq: *const f64,
    sigma: *const f64,
    w: *const f64,
    verdict_out: *mut i32,
) -> i32 {
    if sigma.is_null() || w.is_null() || verdict_out.is_null() {
        return GRASPC_ERROR;
    }
    let m = rrr2d::Rrr2d;
    // SAFETY: the caller guarantees the sizes (the contract above).
    let (kq, sigma, w) = unsafe {
        (
            if kq.is_null() {
                m.kq0()
            } else {
                core::slice::from_raw_parts(kq, GRASPC_RRR2D_NQ)
            },
            core::slice::from_raw_parts(sigma, GRASPC_RRR2D_NS),
            core::slice::from_raw_parts(w, GRASPC_RRR2D_NU),
        )
    };
    match is_grasp(&m, kq, sigma, w) {
        Ok(v) => {
            // SAFETY: `verdict_out` is writable (the contract above).
            unsafe { verdict_out.write(v) };
            GRASPC_OK
        }
        Err(code) => code,
    }
}

/// The verdict bits (`GRASPC_GRASP_*`) of the equilibrium for (k_q, σ, w).
pub fn is_grasp<M, const ND: usize, const NI: usize, const NU: usize>(
    m: &M,
    kq: &[f64],
    sigma: &[f64],
    w: &[f64],
) -> Result<i32, i32>
where
    M: GraspModel<D = Const<ND>, I = Const<NI>, U = Const<NU>>,
{
    let d = m.dims();
    if kq.len() != d.n_q
        || sigma.len() != d.n_s
        || w.len() != d.n_u
        || kq.iter().any(|&k| k.is_nan() || k <= 0.0)
        || sigma.iter().chain(w).any(|x| !x.is_finite())
    {
        return Err(GRASPC_ERROR);
    }
    let mut phi_d = SVector::<f64, ND>::zeros();
    m.initial_phi_d(&mut phi_d);
    let mut phi_i = SVector::<f64, NI>::zeros();
    phi_i.as_mut_slice()[Part::Kq.range(&d)].copy_from_slice(kq);
    phi_i.as_mut_slice()[Part::Sigma.range(&d)].copy_from_slice(sigma);
    phi_i.as_mut_slice()[Part::W.range(&d)].copy_from_slice(w);
    let mut point = graspc_runtime::Point::new(Chart::initial(m), phi_d, phi_i);
    let rep = graspc_runtime::solve_equilibrium(m, &mut point, &InnerOptions::default())
        .map_err(|_| GRASPC_ERROR)?;
    if !rep.converged() {
        return Err(GRASPC_NO_EQUILIBRIUM);
    }
    let v = graspc_runtime::validity(m, &point).map_err(|_| GRASPC_ERROR)?;
    let bit = |on: bool, b: i32| if on { b } else { 0 };
    Ok(bit(v.equilibrium.accepted, GRASPC_GRASP_EQUILIBRIUM)
        | bit(v.contacts_hold, GRASPC_GRASP_CONTACTS_HOLD)
        | bit(v.stability.stable, GRASPC_GRASP_STABLE))
}

/// Stop of [`graspc_rrr2d_regulate`]: the target was reached.
pub const GRASPC_STOP_CONVERGED: i32 = 0;
/// Stop: a local minimum with parameters held on their bounds (the paper's (47)).
pub const GRASPC_STOP_STATIONARY_ON_BOUNDS: i32 = 1;
/// Stop: a local minimum inside the box that does not reach the target.
pub const GRASPC_STOP_STATIONARY: i32 = 2;
/// Stop: the iteration limit.
pub const GRASPC_STOP_ITERATION_LIMIT: i32 = 3;
/// Stop: the equilibrium could not be solved at the start or near the current state.
pub const GRASPC_STOP_INNER_FAILURE: i32 = 4;
/// Stop: the trust radius collapsed (the limit of precision of C_g).
pub const GRASPC_STOP_STALLED: i32 = 5;
/// Stop (contact constraints on): the closest valid grasp, constraints binding.
pub const GRASPC_STOP_STATIONARY_ON_CONSTRAINTS: i32 = 6;
/// Stop (contact constraints on): no valid grasp was found from the start.
pub const GRASPC_STOP_NO_VALID_GRASP: i32 = 7;
// the codes are the stops' positions in `OuterStop::ALL`
const _: () = assert!(
    matches!(
        OuterStop::ALL[GRASPC_STOP_CONVERGED as usize],
        OuterStop::Converged
    ) && matches!(
        OuterStop::ALL[GRASPC_STOP_STATIONARY_ON_BOUNDS as usize],
        OuterStop::StationaryOnBounds
    ) && matches!(
        OuterStop::ALL[GRASPC_STOP_STATIONARY as usize],
        OuterStop::Stationary
    ) && matches!(
        OuterStop::ALL[GRASPC_STOP_ITERATION_LIMIT as usize],
        OuterStop::IterationLimit
    ) && matches!(
        OuterStop::ALL[GRASPC_STOP_INNER_FAILURE as usize],
        OuterStop::InnerFailure
    ) && matches!(
        OuterStop::ALL[GRASPC_STOP_STALLED as usize],
        OuterStop::Stalled
    ) && matches!(
        OuterStop::ALL[GRASPC_STOP_STATIONARY_ON_CONSTRAINTS as usize],
        OuterStop::StationaryOnConstraints
    ) && matches!(
        OuterStop::ALL[GRASPC_STOP_NO_VALID_GRASP as usize],
        OuterStop::NoValidGrasp
    ) && OuterStop::ALL.len() == 8
);

/// The outcome of [`graspc_rrr2d_regulate`].
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GraspcRrr2dRegulation {
    /// The regulated joint stiffness k_q, N·mm/rad.
    pub kq: [f64; GRASPC_RRR2D_NQ],
    /// C_g at the returned state, row-major (mm/N, rad/N, rad/(N·mm)).
    pub c: [f64; 9],
    /// Why the loop stopped (`GRASPC_STOP_*`).
    pub stop: i32,
    /// Outer iterations (trial points evaluated).
    pub outer_iterations: usize,
    /// Inner (equilibrium) iterations, in total.
    pub inner_iterations: usize,
    /// ‖C_des − C_g‖_F / ‖C_des‖_F at the returned state.
    pub compliance_residual: f64,
    /// Heap allocations made by `RegulateWorkspace::run` (0: the workspace's buffers
    /// are all allocated when it is built), counted by the arena; `SIZE_MAX` (not
    /// counted) when the library is built without the feature `arena-allocator`.
    pub run_allocations: usize,
    /// Allocations made in all by the call (building the workspace); `SIZE_MAX` when
    /// not counted.
    pub allocations: usize,
    /// The most bytes of the static arena in use so far (the workspace's buffers); 0
    /// without the arena.
    pub arena_bytes: usize,
    /// The arena's size.
    pub arena_capacity: usize,
}

/// The allocation counter of the global allocator (`None`: not the arena, not counted).
fn allocations() -> Option<usize> {
    #[cfg(all(not(test), feature = "arena-allocator"))]
    return Some(ARENA.allocations());
    #[cfg(not(all(not(test), feature = "arena-allocator")))]
    None
}

/// Allocations between two readings of [`allocations`] (`usize::MAX`: not counted).
fn since(before: Option<usize>) -> usize {
    match (before, allocations()) {
        (Some(b), Some(a)) => a - b,
        _ => usize::MAX,
    }
}

/// Bytes of the arena in use at most so far (0 without the arena).
fn arena_bytes() -> usize {
    #[cfg(all(not(test), feature = "arena-allocator"))]
    return ARENA.peak_bytes();
    #[cfg(not(all(not(test), feature = "arena-allocator")))]
    0
}

/// Algorithm 1 on rrr2d moving k_q only (the paper's Sec. VI-A; towards the Fig. 3
/// compliance (45) it ends on the bounds with C_g = (47)): from the model's initial state
/// with stiffness `kq0` (6 values, N·mm/rad, inside [kq_min, kq_max]; NULL: the model's
/// own, 300) and synergy references `sigma` (3 values, rad, held fixed), towards the
/// compliance `target` (9 values, row-major), with the paper's W_c = I of eq. (42) and
/// otherwise the default options (`RegulateOptions`: 200 iterations, tol 1e-10);
/// `contact_constraints` non-zero keeps to physically valid grasps (every contact
/// pushes, inside its friction cone, stable). The workspace is built in the static
/// arena, then `run` regulates without allocating (`run_allocations` says so). Writes
/// `out` and returns [`GRASPC_OK`] when the loop ran (whatever its stop: see
/// `out.stop`), else [`GRASPC_ERROR`] (bad input, or the workspace could not be built)
/// and leaves `out` alone.
///
/// # Safety
/// `target` must point to 9 readable doubles, `kq0` be NULL or point to 6, `sigma` to
/// 3, and `out` to a writable [`GraspcRrr2dRegulation`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn graspc_rrr2d_regulate(
    target: *const f64,
    kq0: *const f64,
    sigma: *const f64,
    contact_constraints: i32,
    out: *mut GraspcRrr2dRegulation,
) -> i32 {
    if target.is_null() || sigma.is_null() || out.is_null() {
        return GRASPC_ERROR;
    }
    let m = rrr2d::Rrr2d;
    // SAFETY: the caller guarantees the sizes (the contract above).
    let (target, kq0, sigma) = unsafe {
        (
            &*target.cast::<[f64; 9]>(),
            if kq0.is_null() {
                m.kq0()
            } else {
                core::slice::from_raw_parts(kq0, GRASPC_RRR2D_NQ)
            },
            core::slice::from_raw_parts(sigma, GRASPC_RRR2D_NS),
        )
    };
    match regulate_rrr2d(target, kq0, sigma, contact_constraints != 0) {
        Ok(r) => {
            // SAFETY: `out` is writable (the contract above).
            unsafe { out.write(r) };
            GRASPC_OK
        }
        Err(code) => code,
    }
}

/// The regulation behind [`graspc_rrr2d_regulate`] (row-major `target`).
pub fn regulate_rrr2d(
    target: &[f64; 9],
    kq0: &[f64],
    sigma: &[f64],
    contact_constraints: bool,
) -> Result<GraspcRrr2dRegulation, i32> {
    const NU: usize = GRASPC_RRR2D_NU;
    let m = rrr2d::Rrr2d;
    let d = m.dims();
    let (k, s) = (Part::Kq.range(&d), Part::Sigma.range(&d));
    if kq0.len() != d.n_q || sigma.len() != d.n_s {
        return Err(GRASPC_ERROR);
    }
    let mut phi_d = SVector::<f64, { rrr2d::N_D }>::zeros();
    m.initial_phi_d(&mut phi_d);
    let mut phi_i = [0.0; rrr2d::N_I];
    phi_i[k.clone()].copy_from_slice(kq0);
    phi_i[s].copy_from_slice(sigma);
    // the workspace takes vec(C_des) column-major
    let mut target_cm = [0.0; NU * NU];
    for r in 0..NU {
        for c in 0..NU {
            target_cm[r + c * NU] = target[r * NU + c];
        }
    }
    let allocations0 = allocations();
    let opts = RegulateOptions {
        compliance_weights: Some(alloc::vec![1.0; NU * NU]),
        contact_constraints,
        ..RegulateOptions::default()
    };
    let mut ws = RegulateWorkspace::new(&m, Vary::Kq, 0, &opts).map_err(|_| GRASPC_ERROR)?;
    let start = graspc_runtime::Point::new(Chart::initial(&m), phi_d, SVector::from(phi_i));
    let before = allocations();
    let summary = ws.run(&m, &start, &target_cm, &[]);
    let run_allocations = since(before);
    let summary = summary.map_err(|_| GRASPC_ERROR)?;
    let mut out = GraspcRrr2dRegulation {
        kq: [0.0; GRASPC_RRR2D_NQ],
        c: [0.0; 9],
        stop: OuterStop::ALL
            .iter()
            .position(|&s| s == summary.stop)
            .map_or(-1, |p| p as i32),
        outer_iterations: summary.outer_iterations,
        inner_iterations: summary.inner_iterations,
        compliance_residual: summary.compliance_residual_raw,
        run_allocations,
        allocations: since(allocations0),
        arena_bytes: arena_bytes(),
        arena_capacity: arena::GRASPC_ARENA_BYTES,
    };
    out.kq.copy_from_slice(&ws.phi_i()[k]);
    let c = ws.compliance();
    for r in 0..NU {
        for k in 0..NU {
            out.c[r * NU + k] = c[(r, k)];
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

/// The unwinding personality routine that the host's precompiled `alloc` names in its
/// unwind tables (a bare-metal target's `alloc` has none). Built with panic = "abort",
/// nothing unwinds, so nothing ever calls it; it only resolves the reference (feature
/// `panic-handler`, like the handler: std defines the real one).
#[cfg(all(not(test), feature = "panic-handler"))]
#[unsafe(no_mangle)]
pub extern "C" fn rust_eh_personality() {}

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

    /// The paper's Sec. VI-A towards (45) (C_g at k_q = 350, σ = σ(44)) through the
    /// firmware path: k_q ends on the bounds [200, 200, 400, 200, 200, 400] (the
    /// paper's (47), printed as integers; the loop holds a parameter exactly on its
    /// bound, so 0 tolerance) and C_g = (47) [12.55, 6.31, 0.01, 0, 0.25, 0]
    /// within its printing unit, 0.01 (the paper truncates: (47) prints 0.01 for
    /// 0.01508). With contact constraints the answer is the same valid grasp.
    #[test]
    fn the_firmware_regulation_gives_47() {
        let mut t = [0.0; 9];
        super::compliance(
            &super::rrr2d::Rrr2d,
            &[350.0; 6],
            &[-0.76, 0.21, 0.54],
            &mut t,
        )
        .unwrap();
        for constraints in [false, true] {
            let r = super::regulate_rrr2d(&t, &[300.0; 6], &[0.0; 3], constraints).unwrap();
            assert_eq!(r.stop, super::GRASPC_STOP_STATIONARY_ON_BOUNDS, "{r:?}");
            assert_eq!(r.kq, [200.0, 200.0, 400.0, 200.0, 200.0, 400.0], "{r:?}");
            let printed = [12.55, 0.0, 0.25, 0.0, 6.31, 0.0, 0.25, 0.0, 0.01];
            for (g, e) in r.c.iter().zip(printed) {
                assert!((g - e).abs() <= 0.01, "{r:?}");
            }
        }
    }
}
