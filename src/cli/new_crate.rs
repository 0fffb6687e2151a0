//! `graspc new-crate`: a user's hand as its own crate. It writes a crate whose `build.rs`
//! runs `graspc_codegen::Builder` on a copy of the model (so the crate is self-contained),
//! whose `#![no_std]` library re-exports the generated model type, and whose test solves
//! the model's start state with `graspc-runtime`.

use std::path::{Path, PathBuf};

use graspc::errors::Error;

/// `graspc new-crate`'s arguments.
#[derive(Debug, clap::Args)]
pub struct NewCrateCommand {
    /// The model directory (its model.toml, the URDF it names and the meshes that names,
    /// found as `--package-path` says; copied into the crate's models/NAME/).
    #[arg(long, value_name = "DIR")]
    model: PathBuf,
    /// The crate's directory: created, or an empty one filled; a non-empty one is refused.
    #[arg(long, short, value_name = "CRATE")]
    out: PathBuf,
    /// The package name (default: the crate directory's name): lower-case ASCII letters,
    /// digits, `-` and `_`, starting with a letter.
    #[arg(long)]
    name: Option<String>,
    /// Also depend on the typed library `graspc` (std), optional behind the crate's
    /// feature `facade`, re-exported as `CRATE::graspc` when it is on.
    #[arg(long)]
    facade: bool,
    /// Depend on the graspc crates of this repository checkout by path (beside the
    /// version), for crates that are not taken from a registry.
    #[arg(long, value_name = "REPO_ROOT")]
    path_deps: Option<PathBuf>,
    /// Print JSON (keys crate, package, model, module, type, files).
    #[arg(long)]
    pub json: bool,
}

/// The version of the graspc crates the new crate depends on: this workspace's.
const VERSION: &str = env!("CARGO_PKG_VERSION");

impl NewCrateCommand {
    /// Run it, with the meshes resolved in the `--package-path` folders `package_path`
    /// (and GRASPC_PACKAGE_PATH's); the exit status.
    pub fn run(self, package_path: &[PathBuf]) -> Result<i32, Error> {
        let usage = |option: &str, message: String| Error::Usage {
            option: option.into(),
            message,
        };
        if !self.model.join("model.toml").is_file() {
            return Err(usage(
                "--model",
                format!(
                    "`{}` is not a model directory (it has no model.toml)",
                    self.model.display()
                ),
            ));
        }
        // the loader's checks now, so that a model the crate's build.rs would refuse is
        // refused here (with the build's default options: no --allow-units, no --lock)
        let model = graspc::codegen::model::load(&self.model)?;
        for w in &model.warnings {
            note!("graspc: warning: {w}");
        }
        let package = match &self.name {
            Some(n) => n.clone(),
            None => self
                .out
                .canonicalize()
                .ok()
                .as_deref()
                .unwrap_or(&self.out)
                .file_name()
                .and_then(|n| n.to_str())
                .map(str::to_string)
                .unwrap_or_default(),
        };
        check_package_name(&package)?;
        let repo = match &self.path_deps {
            Some(r) => Some(repo_root(r, self.facade)?),
            None => None,
        };
        check_empty(&self.out)?;
        let roots = graspc::geometry::PackageRoots::new(&model.urdf_file, package_path);
        // the model copied unchanged: no header, no edit, and no first line replaced (a
        // NUL cannot begin a TOML file that parsed)
        let files = graspc::place::model_copy(&model, &roots, "\u{0}", "", &mut |_| Ok(()))?;
        let module = graspc::codegen::names::rust_identifier(&model.name);
        let ty = graspc::codegen::emit::type_name(&model.name);
        if ["graspc_runtime", "graspc"].contains(&module.as_str()) {
            return Err(usage(
                "--model",
                format!(
                    "the model's module `{module}` would clash with the crate's re-export of that crate: rename the model's directory"
                ),
            ));
        }
        let lib_ident = package.replace('-', "_");
        let model_dir = format!("models/{}", model.name);
        let mut out: Vec<(String, Vec<u8>)> = vec![
            (
                "Cargo.toml".into(),
                cargo_toml(&package, &model.name, self.facade, repo.as_deref()).into_bytes(),
            ),
            ("build.rs".into(), build_rs(&model_dir).into_bytes()),
            (
                "src/lib.rs".into(),
                lib_rs(&model.name, &module, &ty, self.facade).into_bytes(),
            ),
            (
                "tests/start.rs".into(),
                start_rs(&lib_ident, &module, &ty).into_bytes(),
            ),
            (".gitignore".into(), b"/target\n".to_vec()),
            (
                format!("{model_dir}/model.toml"),
                files.model_toml.into_bytes(),
            ),
            (
                format!("{model_dir}/{}", files.urdf_name),
                files.urdf.into_bytes(),
            ),
        ];
        for (name, from) in &files.copies {
            out.push((format!("{model_dir}/{name}"), read_copy(from)?));
        }
        let w = graspc_cli::output::write_error;
        let dir = graspc_cli::output::AtomicDir::create(&self.out).map_err(w)?;
        for (name, bytes) in &out {
            dir.write_file(name, bytes).map_err(w)?;
        }
        dir.commit().map_err(w)?;
        let names: Vec<&str> = out.iter().map(|(n, _)| n.as_str()).collect();
        if self.json {
            super::print_json(&serde_json::json!({
                "crate": self.out.display().to_string(),
                "package": package,
                "model": model.name,
                "module": module,
                "type": ty,
                "files": names,
            }))?;
        } else {
            for n in &names {
                note!("graspc: wrote {}", self.out.join(n).display());
            }
            note!(
                "graspc: crate `{package}` exports `{lib_ident}::{ty}`; `cargo test` in {} solves its start state",
                graspc_cli::output::shown(&self.out)
            );
        }
        Ok(0)
    }
}

/// Refuse a package name cargo or the generated code would not take.
fn check_package_name(name: &str) -> Result<(), Error> {
    let ident = name.replace('-', "_");
    let why = if name.is_empty() {
        Some("is empty".to_string())
    } else if !name.starts_with(|c: char| c.is_ascii_lowercase()) {
        Some("does not start with a lower-case ASCII letter".into())
    } else if !name
        .chars()
        .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-' || c == '_')
    {
        Some("has a character other than a-z, 0-9, `-` and `_`".into())
    } else if graspc::codegen::names::rust_identifier(&ident) != ident {
        Some("is a Rust keyword".into())
    } else if [
        "std",
        "core",
        "alloc",
        "test",
        "proc_macro",
        "graspc",
        "graspc_runtime",
        "graspc_codegen",
    ]
    .contains(&ident.as_str())
    {
        Some("is the name of a crate it depends on or of a standard crate".into())
    } else {
        None
    };
    match why {
        Some(why) => Err(Error::Usage {
            option: "--name".into(),
            message: format!("the package name `{name}` {why} (give another with --name)"),
        }),
        None => Ok(()),
    }
}

/// The repository root of `--path-deps`, absolute, with the crates the new one uses.
fn repo_root(root: &Path, facade: bool) -> Result<String, Error> {
    let usage = |message: String| Error::Usage {
        option: "--path-deps".into(),
        message,
    };
    let abs = root
        .canonicalize()
        .map_err(|e| usage(format!("`{}`: {e}", root.display())))?;
    let mut crates = vec!["runtime", "codegen"];
    if facade {
        crates.push("core");
    }
    for c in crates {
        if !abs.join(c).join("Cargo.toml").is_file() {
            return Err(usage(format!(
                "`{}` is not a graspc repository (no {c}/Cargo.toml)",
                root.display()
            )));
        }
    }
    abs.to_str().map(str::to_string).ok_or_else(|| {
        usage(format!(
            "`{}` is not valid UTF-8, which Cargo.toml needs",
            root.display()
        ))
    })
}

/// Refuse `-o` when it is anything but a new or empty directory (an `output` error,
/// exit status 2), before anything is written.
fn check_empty(out: &Path) -> Result<(), Error> {
    let refuse = |source: std::io::Error| {
        graspc_cli::output::write_error(graspc_cli::output::WriteError {
            file: out.to_path_buf(),
            source,
        })
    };
    if graspc_cli::output::is_stdout(out) {
        return Err(Error::Usage {
            option: "-o".into(),
            message:
                "`-` (standard output) cannot take a crate, a directory: give a directory path"
                    .into(),
        });
    }
    let (dir, exists) =
        graspc_cli::output::directory_target(out).map_err(graspc_cli::output::write_error)?;
    if !exists {
        return Ok(());
    }
    let mut entries = std::fs::read_dir(&dir).map_err(refuse)?;
    if entries.next().is_none() {
        Ok(())
    } else {
        Err(refuse(std::io::Error::new(
            std::io::ErrorKind::AlreadyExists,
            "the directory exists and is not empty; new-crate writes a new crate and replaces nothing: give a new or empty directory",
        )))
    }
}

/// The bytes of a file to copy into the crate (a mesh, the SRDF), bounded as `place -o`
/// bounds them.
fn read_copy(from: &Path) -> Result<Vec<u8>, Error> {
    use std::io::Read;
    let limit = graspc::geometry::mesh::MAX_MESH_BYTES;
    let mut bytes = Vec::new();
    std::fs::File::open(from)
        .and_then(|f| f.take(limit + 1).read_to_end(&mut bytes))
        .map_err(|e| Error::InputFile {
            file: from.to_path_buf(),
            message: format!("cannot read the file to copy: {e}"),
        })?;
    if bytes.len() as u64 > limit {
        return Err(Error::InputFile {
            file: from.to_path_buf(),
            message: format!("the file to copy is larger than {} MiB", limit >> 20),
        });
    }
    Ok(bytes)
}

/// A TOML basic string of `s` (JSON's escapes are TOML's).
fn toml_str(s: &str) -> String {
    serde_json::Value::from(s).to_string()
}

/// A dependency on the graspc crate `krate` (directory `dir` in the repository).
fn dep(krate: &str, dir: &str, repo: Option<&str>, extra: &str) -> String {
    let path = repo
        .map(|r| format!(", path = {}", toml_str(&format!("{r}/{dir}"))))
        .unwrap_or_default();
    format!("{krate} = {{ version = \"{VERSION}\"{path}{extra} }}\n")
}

/// The crate's Cargo.toml.
fn cargo_toml(package: &str, model: &str, facade: bool, repo: Option<&str>) -> String {
    let mut s = format!(
        "[package]\n\
         name = \"{package}\"\n\
         version = \"0.1.0\"\n\
         edition = \"2024\"\n\
         rust-version = \"{}\"\n\
         description = {}\n\
         \n\
         [dependencies]\n\
         # the generated code's math and the solvers it runs on (no_std, no heap)\n",
        env!("CARGO_PKG_RUST_VERSION"),
        toml_str(&format!(
            "The hand model `{model}` compiled by graspc (written by `graspc new-crate`)"
        )),
    );
    s += &dep(
        "graspc-runtime",
        "runtime",
        repo,
        ", default-features = false",
    );
    if facade {
        s += "# the typed library (std): models, solve, regulate, analyze, the JSON schema\n";
        s += &dep("graspc", "core", repo, ", optional = true");
    }
    s += "\n[build-dependencies]\n# build.rs compiles models/ into OUT_DIR\n";
    s += &dep("graspc-codegen", "codegen", repo, "");
    if facade {
        s += "\n[features]\n# re-export the typed library graspc (needs std)\nfacade = [\"dep:graspc\"]\n";
    }
    s
}

/// The crate's build.rs.
fn build_rs(model_dir: &str) -> String {
    format!(
        r#"//! Compiles the hand model in `{model_dir}` into Rust at build time (graspc-codegen):
//! `OUT_DIR/graspc_models.rs`, which src/lib.rs includes. A change to the model's files
//! regenerates it.

fn main() {{
    if let Err(e) = graspc_codegen::Builder::new()
        .model("{model_dir}")
        .generate()
    {{
        eprintln!("graspc-codegen: {{e}}");
        std::process::exit(1);
    }}
}}
"#
    )
}

/// The crate's src/lib.rs.
fn lib_rs(model: &str, module: &str, ty: &str, facade: bool) -> String {
    let mut s = format!(
        r#"//! The hand model `{model}` compiled by graspc: [`{ty}`] implements
//! [`graspc_runtime::GraspModel`] with fixed sizes and no heap allocation, so the
//! runtime's solvers (equilibrium, tangent, compliance) run on it, in firmware too.
//! The generated module [`{module}`] holds its constants and straight-line functions.
//! Regenerated by build.rs from `models/{model}/`.
#![no_std]

include!(concat!(env!("OUT_DIR"), "/graspc_models.rs"));

/// The solvers the model runs on (the crate's one dependency).
pub use graspc_runtime;
"#
    );
    if facade {
        s += r#"
/// The typed library (std), with the crate's feature `facade`.
#[cfg(feature = "facade")]
pub use graspc;
"#;
    }
    s
}

/// The crate's tests/start.rs.
fn start_rs(krate: &str, module: &str, ty: &str) -> String {
    format!(
        r#"//! The model's start state (its k_q0, σ = 0, w = 0, from its initial configuration)
//! solved by graspc-runtime: an equilibrium, to which a disturbed start returns, with a
//! regular tangent. The lines beginning `graspc-start` give the answer, to compare with
//! `graspc compliance MODEL_DIR --json` (run `cargo test -- --nocapture` to see them).

use graspc_runtime::nalgebra::SVector;
use graspc_runtime::{{Chart, GraspModel, InnerOptions, Part, Point}};
use {krate}::{module} as model;
use {krate}::{ty};

#[test]
fn the_start_state_solves() {{
    let m = {ty};
    let d = m.dims();
    let mut phi_d = SVector::<f64, {{ model::N_D }}>::zeros();
    m.initial_phi_d(&mut phi_d);
    let mut phi_i = SVector::<f64, {{ model::N_I }}>::zeros();
    phi_i.as_mut_slice()[Part::Kq.range(&d)].copy_from_slice(m.kq0());
    let mut point = Point::new(Chart::initial(&m), phi_d, phi_i);
    let rep = graspc_runtime::solve_equilibrium(&m, &mut point, &InnerOptions::default())
        .expect("the start state solves");
    assert!(rep.converged(), "no equilibrium at the start state: {{rep:?}}");
    assert!(rep.raw_residual_inf.is_finite());

    // a start disturbed by 1/1000 of each variable's scale returns to the same state
    let scale = m.variable_scale();
    let mut moved = point.phi_d;
    for (k, v) in moved.iter_mut().enumerate() {{
        *v += 1e-3 * scale[k];
    }}
    let mut again = Point::new(Chart::initial(&m), moved, phi_i);
    let rep2 = graspc_runtime::solve_equilibrium(&m, &mut again, &InnerOptions::default())
        .expect("the disturbed start solves");
    assert!(rep2.converged(), "no equilibrium from the disturbed start: {{rep2:?}}");
    assert!(rep2.iterations > 0, "the disturbed start took no step");
    for (k, (a, b)) in again.phi_d.iter().zip(point.phi_d.iter()).enumerate() {{
        let diff = (a - b).abs();
        assert!(diff <= 1e-6 * scale[k], "phi_d[{{k}}] moved by {{diff:e}}");
    }}

    let t = graspc_runtime::tangent(&m, &point).expect("a regular tangent at the start");
    let c = graspc_runtime::compliance(&m, &t);
    let n = model::N_U;
    let rows: Vec<f64> = (0..n).flat_map(|r| (0..n).map(move |k| (r, k))).map(|rk| c[rk]).collect();
    assert!(rows.iter().all(|x| x.is_finite()));
    println!("graspc-start residual_inf {{:e}}", rep.raw_residual_inf);
    println!("graspc-start iterations {{}} {{}}", rep.iterations, rep2.iterations);
    println!("graspc-start phi_d {{:?}}", point.phi_d.as_slice());
    println!("graspc-start C_g {{rows:?}}");
}}
"#
    )
}
