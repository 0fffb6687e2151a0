//! Compiles CasADi's generated C for every shipped model (`-O3 -march=native`), when it
//! is there, and writes the Rust bindings of what was found into OUT_DIR.
//!
//! The C is what `tests/casadi/graspc_casadi.py gen-c` writes; the CasADi cross-check
//! (`cargo test --release --test casadi_crosscheck`) leaves it in `target/casadi-gen/`.
//! `GRASPC_CASADI_C_DIR` points elsewhere. A model whose C is absent is listed in
//! `MISSING` (the benchmark says so loudly) and a cargo warning is printed.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The five functions `gen-c` writes per model (the last: the fused one at the chart
/// origin ω = 0).
const FUNCTIONS: [&str; 5] = ["E", "phi_d_star", "phi_i_star", "fused", "fused_origin"];

fn main() {
    let root =
        PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets it")).join("..");
    let out = PathBuf::from(std::env::var("OUT_DIR").expect("cargo sets it"));
    println!("cargo::rerun-if-env-changed=GRASPC_CASADI_C_DIR");
    let dir = std::env::var_os("GRASPC_CASADI_C_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target").join("casadi-gen"));
    println!("cargo::rerun-if-changed={}", dir.display());
    let mut models: Vec<String> = std::fs::read_dir(root.join("models"))
        .map(|rd| {
            rd.filter_map(|e| e.ok())
                .filter(|e| e.path().join("model.toml").is_file())
                .filter_map(|e| e.file_name().to_str().map(str::to_string))
                .collect()
        })
        .unwrap_or_default();
    models.sort();
    let mut code = String::new();
    let mut found = Vec::new();
    let mut missing = Vec::new();
    for m in &models {
        let c = dir.join(format!("{m}.c"));
        println!("cargo::rerun-if-changed={}", c.display());
        if !c.is_file() || !defines_all(&c, m) {
            println!(
                "cargo::warning=CasADi C for model `{m}` not found (or without the fused function) at {}: its CasADi benchmarks are SKIPPED. Write it with `cargo test --release --test casadi_crosscheck` or `tests/casadi/graspc_casadi.py gen-c --model models/{m} --out-dir target/casadi-gen`.",
                c.display()
            );
            missing.push((m.clone(), c));
            continue;
        }
        cc::Build::new()
            .file(&c)
            .opt_level(3)
            .flag("-march=native")
            .warnings(false)
            .compile(&format!("casadi_{m}"));
        let _ = writeln!(code, "unsafe extern \"C\" {{");
        for f in FUNCTIONS {
            let _ = writeln!(
                code,
                "    fn {m}_{f}(arg: *const *const f64, res: *const *mut f64, iw: *mut i64, w: *mut f64, mem: core::ffi::c_int) -> core::ffi::c_int;\n    \
                 fn {m}_{f}_work(sz_arg: *mut i64, sz_res: *mut i64, sz_iw: *mut i64, sz_w: *mut i64) -> core::ffi::c_int;\n    \
                 fn {m}_{f}_sparsity_out(i: i64) -> *const i64;\n    \
                 fn {m}_{f}_n_out() -> i64;"
            );
        }
        let _ = writeln!(code, "}}");
        found.push(m.clone());
    }
    let _ = writeln!(
        code,
        "/// The models whose CasADi C was compiled: name and its functions (E, Φ_d*, Φ_i*, fused, fused at the chart origin)."
    );
    let _ = writeln!(code, "pub static AVAILABLE: &[(&str, [Raw; 5])] = &[");
    for m in &found {
        let _ = write!(code, "    (\"{m}\", [");
        for f in FUNCTIONS {
            let _ = write!(
                code,
                "Raw {{ name: \"{m}_{f}\", eval: {m}_{f}, work: {m}_{f}_work, sparsity_out: {m}_{f}_sparsity_out, n_out: {m}_{f}_n_out }}, "
            );
        }
        let _ = writeln!(code, "]),");
    }
    let _ = writeln!(code, "];");
    let _ = writeln!(
        code,
        "/// The models whose CasADi C was not found, and where it was looked for."
    );
    let _ = writeln!(code, "pub static MISSING: &[(&str, &str)] = &[");
    for (m, c) in &missing {
        let _ = writeln!(code, "    ({m:?}, {:?}),", c.display().to_string());
    }
    let _ = writeln!(code, "];");
    if let Err(e) = std::fs::write(out.join("casadi.rs"), code) {
        panic!("cannot write {}: {e}", out.join("casadi.rs").display());
    }
}

/// Whether the C file defines the four functions of model `m` (an older `gen-c` wrote
/// three).
fn defines_all(c: &Path, m: &str) -> bool {
    std::fs::read_to_string(c)
        .map(|s| {
            FUNCTIONS
                .iter()
                .all(|f| s.contains(&format!("int {m}_{f}(")))
        })
        .unwrap_or(false)
}
