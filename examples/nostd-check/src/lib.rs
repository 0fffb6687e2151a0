//! The committed generated code (`generated/*.rs`) compiled in a `#![no_std]` crate that
//! does not link `alloc`: if a generated function used `std`, `Vec`, `Box`, `String` or
//! any other heap type, this crate would not build. `scripts/test` builds it with
//! `cargo build -p graspc-nostd-check --release`; a test in `tests/generated.rs` checks
//! that every generated file is included here.
//!
//! Deliberately thin: the files are included as they are and their functions are
//! public items of this library (so they are compiled), whatever their signatures. Each
//! file's model type implements `graspc_runtime::GraspModel`, so the runtime (without
//! its `std` feature) is the one dependency.

#![no_std]
#![allow(missing_docs, unused, clippy::all, clippy::pedantic)]

/// `generated/dlr_hit_ii.rs`.
pub mod dlr_hit_ii {
    include!("../../../generated/dlr_hit_ii.rs");
}

/// `generated/pinch3d.rs`.
pub mod pinch3d {
    include!("../../../generated/pinch3d.rs");
}

/// `generated/rrr2d.rs`.
pub mod rrr2d {
    include!("../../../generated/rrr2d.rs");
}

/// `generated/rrr2d_palm.rs`.
pub mod rrr2d_palm {
    include!("../../../generated/rrr2d_palm.rs");
}
