//! Helpers of the fuzz tests (`tests/fuzz.rs` and the binary's command-line fuzz in
//! `src/cli.rs`): the number of cases, the seed, panics caught.

use std::panic::{AssertUnwindSafe, catch_unwind};

pub fn cases() -> usize {
    std::env::var("GRASPC_FUZZ_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(2000)
}

pub fn seed() -> u64 {
    std::env::var("GRASPC_FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(7)
}

/// Run `f` with panics caught and the panic message silenced; Err(message) on a panic.
pub fn guarded<R>(f: impl FnOnce() -> R) -> Result<R, String> {
    catch_unwind(AssertUnwindSafe(f)).map_err(|e| {
        e.downcast_ref::<String>()
            .cloned()
            .or_else(|| e.downcast_ref::<&str>().map(|s| s.to_string()))
            .unwrap_or_default()
    })
}

pub fn all_finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}
