//! Fuzzing on the stable toolchain (issue: bad input): the model loader on mutated model
//! files, the CLI on random argument vectors, and (proptest) random valid models at
//! random states. Nothing may panic and no answer may carry a NaN.
//!
//! The number of cases comes from `GRASPC_FUZZ_CASES` (default 2000, a bounded smoke for
//! CI; the full run used 10⁶). Mutations are deterministic per seed (`GRASPC_FUZZ_SEED`).

mod common;

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::Path;

use clap::Parser;
use common::Rng;
use graspc::api::{self, Inputs, Job};
use graspc::cli::{Cli, Command};
use proptest::prelude::*;

fn cases() -> usize {
    std::env::var("GRASPC_FUZZ_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(2000)
}

fn seed() -> u64 {
    std::env::var("GRASPC_FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(7)
}

const TOKENS: &[&str] = &[
    "=",
    "[",
    "]",
    "[[",
    "]]",
    "\"",
    ",",
    "\n",
    "#",
    "nan",
    "-nan",
    "inf",
    "-inf",
    "1e400",
    "-1",
    "0",
    "0.0",
    "1e-320",
    "300",
    "3.5",
    "true",
    "\"hard\"",
    "\"soft\"",
    "\"complete\"",
    "\"planar\"",
    "\"spatial\"",
    "[[contact]]",
    "[hand]",
    "[synergy]",
    "[stiffness]",
    "[object]",
    "link = \"palm\"",
    "type = \"soft\"",
    "kq = 0",
    "xyz = [1,2]",
    "joints = []",
    "matrix = [[]]",
    "q0 = [1]",
    "u0 = []",
    "stiffness = []",
    "rotational_stiffness = -1",
    "object_rpy = [nan, 0, 0]",
    "root_link = \"f1_l3\"",
    "urdf = \"\"",
    "urdf_length_unit = \"km\"",
    "é",
    "\u{0}",
];

fn mutate(src: &str, rng: &mut Rng) -> String {
    let mut s: Vec<char> = src.chars().collect();
    let n_ops = 1 + (rng.next_u64() % 4) as usize;
    for _ in 0..n_ops {
        let len = s.len().max(1);
        let at = (rng.next_u64() as usize) % len;
        match rng.next_u64() % 5 {
            0 => {
                let end = (at + 1 + (rng.next_u64() % 40) as usize).min(s.len());
                s.drain(at.min(s.len())..end);
            }
            1 => {
                let t = TOKENS[(rng.next_u64() as usize) % TOKENS.len()];
                let at = at.min(s.len());
                s.splice(at..at, t.chars());
            }
            2 => {
                let end = (at + 1 + (rng.next_u64() % 60) as usize).min(s.len());
                let piece: Vec<char> = s[at.min(s.len())..end].to_vec();
                let to = (rng.next_u64() as usize) % (s.len() + 1);
                s.splice(to..to, piece);
            }
            3 => {
                // change a digit
                if let Some(i) = (at..s.len()).find(|&i| s[i].is_ascii_digit()) {
                    s[i] = char::from(b'0' + (rng.next_u64() % 10) as u8);
                }
            }
            _ => {
                if at < s.len() {
                    s[at] = char::from((rng.next_u64() % 95) as u8 + 32);
                }
            }
        }
    }
    s.into_iter().collect()
}

/// Run `f` with panics caught and the panic message silenced; Err(message) on a panic.
fn guarded<R>(f: impl FnOnce() -> R) -> Result<R, String> {
    catch_unwind(AssertUnwindSafe(f)).map_err(|e| {
        e.downcast_ref::<String>()
            .cloned()
            .or_else(|| e.downcast_ref::<&str>().map(|s| s.to_string()))
            .unwrap_or_default()
    })
}

fn all_finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

#[test]
fn model_loader_never_panics_on_mutated_files() {
    let n = cases();
    let mut rng = Rng::new(seed());
    let mut panics = Vec::new();
    let mut loaded = 0usize;
    let prev = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    for model in ["rrr2d", "pinch3d"] {
        let dir = common::model_dir(model);
        let file = dir.join("model.toml");
        let src = std::fs::read_to_string(&file).expect("model file");
        for case in 0..n / 2 {
            let text = mutate(&src, &mut rng);
            let r = guarded(
                || match graspc::codegen::model::parse(model, &dir, &file, &text) {
                    Ok(m) => {
                        // a model that loads must evaluate to finite numbers at its start
                        let sys = graspc::codegen::GraspSystem::build(m);
                        let it = graspc::codegen::Interpreted::new(sys);
                        let phi = it.system.initial_phi();
                        let mut out = vec![0.0; it.system.sizes.n_d()];
                        it.residual(&phi, &mut Vec::new(), &mut out);
                        assert!(all_finite(&out), "non-finite residual at the start");
                        true
                    }
                    Err(e) => {
                        assert!(!e.to_string().is_empty());
                        false
                    }
                },
            );
            match r {
                Ok(true) => loaded += 1,
                Ok(false) => {}
                Err(msg) => panics.push(format!("{model} case {case}: {msg}\n{text}")),
            }
        }
    }
    std::panic::set_hook(prev);
    eprintln!(
        "loader fuzz: {n} inputs, {loaded} loaded, {} panics",
        panics.len()
    );
    assert!(
        panics.is_empty(),
        "{} panics, first:\n{}",
        panics.len(),
        panics[0]
    );
}

const ARGS: &[&str] = &[
    "compliance",
    "regulate",
    "eval",
    "paper",
    "codegen",
    "rrr2d",
    "pinch3d",
    "models/rrr2d",
    "nope",
    "--kq",
    "--sigma",
    "--w",
    "--json",
    "--target",
    "--vary",
    "kq",
    "sigma",
    "kq,sigma",
    "--kq-start",
    "--sigma-start",
    "--tol",
    "--max-iter",
    "-v",
    "--state",
    "--force",
    "300",
    "350,350",
    "-0.3,0.1,0.2",
    "nan",
    "inf",
    "-1",
    "1e308",
    "0",
    "1,2,3,4,5,6",
    "8,6,0.01,0,0.16,0",
    "--config-target",
    "x",
    "",
    "--",
    "-h",
];

struct Check;
impl Job for Check {
    type Output = Result<bool, graspc::errors::Error>;
    fn run<M: graspc::runtime::GraspModel>(self, _: &M, _: api::Evaluation) -> Self::Output
    where
        nalgebra::DefaultAllocator: graspc::runtime::ModelAllocator<M::D, M::I, M::U>,
    {
        Ok(true)
    }
}

#[test]
fn cli_parsing_and_inputs_never_panic_nor_answer_nan() {
    let n = cases();
    let mut rng = Rng::new(seed() ^ 0xA5A5);
    let mut panics = Vec::new();
    let mut solved = 0usize;
    let prev = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    std::env::set_current_dir(env!("CARGO_MANIFEST_DIR")).expect("repo root");
    for case in 0..n {
        let k = (rng.next_u64() % 6) as usize;
        let mut argv = vec!["graspc".to_string()];
        if rng.unit() < 0.8 {
            // mostly well-formed heads, so that the value checks and solves are reached
            argv.push(
                ["compliance", "compliance", "regulate", "eval"][(rng.next_u64() % 4) as usize]
                    .to_string(),
            );
            argv.push(
                ["rrr2d", "pinch3d", "models/rrr2d", "nope"][(rng.next_u64() % 4) as usize]
                    .to_string(),
            );
        }
        for _ in 0..k {
            argv.push(ARGS[(rng.next_u64() as usize) % ARGS.len()].to_string());
        }
        let r = guarded(|| {
            let Ok(cli) = Cli::try_parse_from(&argv) else {
                return Ok(false);
            };
            match cli.command {
                Command::Compliance {
                    model,
                    kq,
                    sigma,
                    w,
                    ..
                } => {
                    match api::with_model(
                        &model,
                        graspc::cli::ComplianceJob(Inputs { kq, sigma, w }),
                    ) {
                        Ok(Ok((out, _))) => {
                            assert!(out.compliance.iter().all(|r| all_finite(r)), "NaN in C_g");
                            assert!(all_finite(&out.state.u) && all_finite(&out.state.f));
                            Ok(true)
                        }
                        Ok(Err(e)) | Err(e) => {
                            assert!(!e.to_string().is_empty());
                            Ok(false)
                        }
                    }
                }
                Command::Regulate {
                    model,
                    target,
                    vary,
                    ..
                } => {
                    let _ = graspc::regulation::parse_vary(&vary);
                    for n_u in [3, 6] {
                        if let Ok(t) = graspc::regulation::parse_target(&target, n_u) {
                            let _ = graspc::regulation::check_target(&t);
                        }
                    }
                    api::with_model(&model, Check).map(|_| false)
                }
                Command::Eval { state, .. } => api::read_state(Path::new(&state)).map(|_| false),
                _ => Ok(false),
            }
        });
        match r {
            Ok(Ok(true)) => solved += 1,
            Ok(_) => {}
            Err(msg) => panics.push(format!("case {case}: {argv:?}: {msg}")),
        }
    }
    std::panic::set_hook(prev);
    eprintln!(
        "cli fuzz: {n} argument vectors, {solved} solved, {} panics",
        panics.len()
    );
    assert!(
        panics.is_empty(),
        "{} panics, first: {}",
        panics.len(),
        panics[0]
    );
}

/// A random planar two-finger hand (link lengths, joint offsets, stiffnesses) as files.
fn write_random_planar(dir: &Path, links: &[f64; 6], q0: &[f64; 6], kq: f64, kc: f64) {
    std::fs::create_dir_all(dir).expect("dir");
    let mut urdf = String::from("<robot name=\"r\"><link name=\"palm\"/>");
    for f in 0..2 {
        let base = if f == 0 { -0.02 } else { 0.02 };
        let mut parent = "palm".to_string();
        for j in 0..3 {
            let child = format!("f{f}_l{j}");
            let x = if j == 0 {
                base
            } else {
                links[3 * f + j - 1] / 1000.0
            };
            urdf.push_str(&format!(
                "<link name=\"{child}\"/><joint name=\"f{f}_j{j}\" type=\"revolute\"><parent link=\"{parent}\"/><child link=\"{child}\"/><origin xyz=\"{x} 0 0\"/><axis xyz=\"0 0 1\"/><limit lower=\"-9\" upper=\"9\" effort=\"1\" velocity=\"1\"/></joint>"
            ));
            parent = child;
        }
    }
    urdf.push_str("</robot>");
    std::fs::write(dir.join("hand.urdf"), urdf).expect("urdf");
    let q0s: Vec<String> = q0.iter().map(|x| format!("{x:?}")).collect();
    let toml = format!(
        "kind = \"planar\"\nurdf = \"hand.urdf\"\n[hand]\njoints = [\"f0_j0\",\"f0_j1\",\"f0_j2\",\"f1_j0\",\"f1_j1\",\"f1_j2\"]\nq0 = [{}]\n[object]\nu0 = [0.0, 40.0, 0.0]\n[stiffness]\nkq = {kq:?}\nkq_min = {:?}\nkq_max = {:?}\n[synergy]\nnames = [\"a\", \"b\"]\nmatrix = [[1.0,0.0],[1.0,0.0],[0.0,1.0],[-1.0,0.0],[-1.0,0.0],[0.0,-1.0]]\n[[contact]]\nname = \"c0\"\nlink = \"f0_l2\"\ntype = \"hard\"\nstiffness = {kc:?}\nxyz = [{:?}, 0.0, 0.0]\n[[contact]]\nname = \"c1\"\nlink = \"f1_l2\"\ntype = \"complete\"\nstiffness = {kc:?}\nrotational_stiffness = {:?}\nxyz = [{:?}, 0.0, 0.0]\n",
        q0s.join(", "),
        kq / 2.0,
        kq * 2.0,
        links[2],
        kc * 100.0,
        links[5]
    );
    std::fs::write(dir.join("model.toml"), toml).expect("toml");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, failure_persistence: None, .. ProptestConfig::default() })]

    #[test]
    fn random_valid_models_at_random_states_give_finite_answers_or_named_errors(
        links in proptest::array::uniform6(10.0f64..80.0),
        q0 in proptest::array::uniform6(-3.0f64..3.0),
        kq in 10.0f64..5000.0,
        kc in 0.1f64..100.0,
        sigma in proptest::array::uniform2(-0.5f64..0.5),
        w in proptest::array::uniform3(-2.0f64..2.0),
        id in 0u32..1_000_000,
    ) {
        let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("fuzz-models").join(format!("m{id}"));
        write_random_planar(&dir, &links, &q0, kq, kc);
        let m = graspc::InterpretedModel::load(&dir).expect("valid model loads");
        let inputs = Inputs { kq: None, sigma: Some(sigma.to_vec()), w: Some(w.to_vec()) };
        match api::compliance(&m, api::Evaluation::Interpreted, &inputs) {
            Ok(out) => {
                prop_assert!(out.compliance.iter().all(|r| all_finite(r)));
                prop_assert!(all_finite(&out.state.u) && all_finite(&out.state.q) && all_finite(&out.state.f));
                prop_assert!(out.converged);
            }
            Err(e) => {
                // a singular grasp or no equilibrium is a named numerical failure
                prop_assert_eq!(e.exit_code(), graspc::errors::EXIT_NUMERICAL, "{}", e);
            }
        }
        let _ = std::fs::remove_dir_all(&dir);
    }
}
