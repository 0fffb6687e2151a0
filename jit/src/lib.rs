//! graspc's just-in-time compiler. A model loaded at run time (a directory that was not
//! compiled into the binary) is compiled to machine code by Cranelift from the same
//! straight-line program the generator emits as Rust ([`graspc_codegen::expr::Tape`],
//! the interpreter's form of the graph), so it runs at compiled speed without a rebuild.
//!
//! - [`Program`]: one tape as one native function, inputs and outputs in segments
//!   (φ_d, φ_i, the chart, …), each output written to its own place in a segment.
//! - [`GraspKernels`]: a model's E, fused kernel (E and Φ*), its copy at the chart
//!   origin (spatial models) and the directional derivative of Φ*, cached per process
//!   by the hash of the tapes they were compiled from ([`GraspKernels::for_model`]).
//!
//! The code generated here follows the emitter's (docs/design.md, "The just-in-time
//! path"): sines and cosines are the runtime's [`graspc_runtime::math::sin_cos_n`],
//! emitted inline (bit for bit the generated code's values, two lanes per vector); a
//! call with an argument outside |x| < 10⁵ is evaluated by the tape instead. Where the
//! CPU has FMA every sum of a single-use product is one fused multiply-add, as in the
//! generated code's `kernel_fma`.

#![deny(missing_docs)]

mod grasp;
mod program;

pub use grasp::GraspKernels;
pub use program::{Function, Program, Segments};

/// Why a model could not be compiled (the caller falls back to the interpreter).
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum JitError {
    /// This host is not one Cranelift generates code for.
    #[error("no just-in-time code generator for this host: {reason}")]
    UnsupportedHost {
        /// Cranelift's reason.
        reason: String,
    },
    /// Cranelift refused the function (a bug in this crate, reported, not hidden).
    #[error("the just-in-time compiler refused `{function}`: {reason}")]
    Compile {
        /// Which function.
        function: String,
        /// Cranelift's message.
        reason: String,
    },
    /// The program's inputs or outputs do not fit its segments (a caller bug).
    #[error("`{function}`: {reason}")]
    Layout {
        /// Which function.
        function: String,
        /// What does not fit.
        reason: String,
    },
}
