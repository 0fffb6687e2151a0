//! graspc's solvers: equilibrium, the Fundamental Grasp Matrix in canonical form, grasp
//! compliance and its regulation (Algorithm 1 of the paper).
//!
//! - [`solve_equilibrium`]: the inner loop, E(φ) = 0 for φ_d with φ_i fixed (eqs. 17,
//!   37–41).
//! - [`tangent()`] / [`compliance`]: Φ_i = Φ_d*⁻¹ Φ_i* (eq. 33), its blocks (eq. 35) and
//!   C_g = Ω_u (eq. 36).
//! - `regulate` (feature `alloc`): the outer loop, moving k_q and/or σ until C_g reaches
//!   a target (eqs. 42, 52); on a preallocated `RegulateWorkspace` it makes no heap
//!   allocation for models with `Const` dimensions.
//!
//! The core (errors, equilibrium, tangent) is `no_std` and allocation-free for models
//! with `Const` dimensions. The feature `alloc` (implied by the default `std`) adds the
//! regulation and the stability test, also without std: their workspace allocates its
//! buffers once (`Vec`), after which a run makes no heap allocation, so firmware with
//! a global allocator (a static arena) can regulate too. `std` adds std's f64 math (libm
//! otherwise, feature `libm`) and is what a host build wants.
#![cfg_attr(not(feature = "std"), no_std)]
#![deny(missing_docs)]

#[cfg(feature = "alloc")]
extern crate alloc;

pub mod chart;
// the heap-free dense kernels: the LU, the SVD, the symmetric eigenvalues
mod dense;
pub mod equilibrium;
pub mod errors;
mod eval;
pub mod layout;
// dense Levenberg-Marquardt least squares (dynamic sizes: feature `alloc`), for `graspc place`
#[cfg(feature = "alloc")]
pub mod least_squares;
pub mod linalg;
pub mod math;
pub mod model;
pub mod point;
#[cfg(feature = "alloc")]
pub mod regulate;
mod shift;
pub mod tangent;
pub mod validity;

// The toy models of the integration tests, for the unit tests.
#[cfg(test)]
extern crate self as graspc_runtime;
#[cfg(test)]
#[path = "../tests/common/mod.rs"]
mod test_models;

pub use chart::Chart;
pub use equilibrium::{
    EquilibriumCheck, InnerOptions, InnerReport, InnerStop, NEAR_SWITCH_FORCE, SWITCH_FORCE,
    UnilateralState, equilibrium_check, solve_equilibrium, unilateral_states,
};
pub use errors::{DominantVariables, RuntimeError};
pub use layout::{ContactFrame, Label, Part, Pose, RowGroup, Side, Style};
pub use linalg::{Factorisation, Lu};
pub use model::{
    ContactKind, ContactSpec, Dims, GraspModel, JacobianPattern, JacobiansMut, ModelAllocator,
    UnilateralSpec,
};
/// The linear-algebra crate of the solvers (generated models name its `Const` sizes
/// through this, so one dependency on `graspc-runtime` is enough to embed them).
pub use nalgebra;
pub use point::{ModelPoint, Point};
#[cfg(feature = "alloc")]
pub use regulate::{
    ConfigEntry, ConfigTarget, OuterStop, RegulateOptions, RegulateReport, RegulateSummary,
    RegulateWorkspace, Vary, regulate,
};
pub use tangent::{
    Dependent, Independent, Stencil, Tangent, TangentOptions, compliance, compliance_derivative,
    tangent, tangent_with,
};
pub use validity::{ContactForce, ContactVerdict, FORCE_TOLERANCE, contact_force, contact_verdict};
#[cfg(feature = "alloc")]
pub use validity::{STABILITY_MARGIN, Stability, Validity, stability, validity};
