//! The committed C header `include/graspc_firmware.h` is what cbindgen generates from
//! `src/lib.rs` with `cbindgen.toml` (a generated file kept current, like `generated/`).
//! `GRASPC_WRITE_HEADER=1 cargo test -p graspc-firmware --test header` rewrites it.

use std::path::Path;

#[test]
fn the_committed_header_is_the_generated_one() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let config = cbindgen::Config::from_file(dir.join("cbindgen.toml")).expect("cbindgen.toml");
    let bindings = cbindgen::Builder::new()
        .with_config(config)
        .with_src(dir.join("src/lib.rs"))
        .generate()
        .expect("cbindgen parses src/lib.rs");
    let mut generated = Vec::new();
    bindings.write(&mut generated);
    let path = dir.join("include/graspc_firmware.h");
    if std::env::var_os("GRASPC_WRITE_HEADER").is_some() {
        std::fs::write(&path, &generated).expect("write the header");
    }
    let committed = std::fs::read(&path).unwrap_or_default();
    assert!(
        committed == generated,
        "{} is not what cbindgen generates from src/lib.rs; rerun with GRASPC_WRITE_HEADER=1\n{}",
        path.display(),
        String::from_utf8_lossy(&generated)
    );
    // the exported API is in it
    let text = String::from_utf8_lossy(&generated);
    for name in [
        "graspc_rrr2d_compliance",
        "graspc_pinch3d_compliance",
        "graspc_dlr_hit_ii_compliance",
        "GRASPC_OK",
        "GRASPC_RRR2D_NQ",
        "graspc_rrr2d_regulate",
        "GraspcRrr2dRegulation",
        "GRASPC_STOP_STATIONARY_ON_BOUNDS",
        "GRASPC_ARENA_BYTES",
    ] {
        assert!(text.contains(name), "{name} missing from the header");
    }
    // the static library's unwinding stub is not part of the API
    assert!(!text.contains("rust_eh_personality"));
}
