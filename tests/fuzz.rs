//! Fuzzing on the stable toolchain (issue: bad input): the model loader on mutated model
//! files, structural generators (deep XML nesting, long chains, many contacts, huge and tiny magnitudes,
//! non-regular files), and (proptest) random valid models at random states, of which at
//! most [`MAX_NUMERICAL_FRACTION`] may end in a numerical failure. Nothing may panic, abort
//! or answer NaN. The command line on random argument vectors is fuzzed beside its parser,
//! in the binary's `cli` tests (same case count and seed).
//!
//! The number of cases comes from `GRASPC_FUZZ_CASES` (default 2000, a bounded smoke for
//! CI; structural cases are a hundredth of it, random hands a fortieth, at least 25 and
//! 50). Mutations are deterministic per seed (`GRASPC_FUZZ_SEED`).

mod common;

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

use common::Rng;
use common::fuzz::*;
use graspc::api::{self, Inputs};
use proptest::prelude::*;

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
                        let phi = it.system.initial_vars();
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

/// Magnitudes a hostile model might carry: huge, tiny, subnormal, negative.
const MAGNITUDES: &[f64] = &[
    1e300, 1e-300, 5e-324, 1e154, 1e-154, -1e300, 1e20, 1e-20, 0.0,
];

/// One structural case: a model directory built to stress a limit, and what it stresses.
fn structural_case(dir: &Path, rng: &mut Rng) -> (PathBuf, String) {
    let m = dir.join("m");
    let _ = std::fs::remove_dir_all(&m);
    std::fs::create_dir_all(&m).expect("dir");
    let src = common::model_dir("rrr2d");
    let toml = std::fs::read_to_string(src.join("model.toml")).expect("toml");
    let urdf = std::fs::read_to_string(src.join("rrr2d.urdf")).expect("urdf");
    let mut toml_out = toml.clone();
    let mut urdf_out = urdf.clone();
    let what;
    match rng.next_u64() % 5 {
        0 => {
            // deep nesting, around the limit and far beyond it
            let depth = [100, 127, 128, 129, 1000, 30_000, 100_000][(rng.next_u64() % 7) as usize];
            what = format!("XML nesting {depth}");
            let deep = format!("{}{}", "<a>".repeat(depth), "</a>".repeat(depth));
            urdf_out = urdf.replacen("</robot>", &format!("{deep}</robot>"), 1);
        }
        1 => {
            // a long chain on finger 1: n revolute joints after f1_l3, the contact at its end
            let n = [10, 200, 999, 1001, 3000][(rng.next_u64() % 5) as usize];
            let actuated = rng.unit() < 0.5;
            what = format!("chain of {n} joints (actuated: {actuated})");
            let mut extra = String::new();
            let mut names = Vec::new();
            for i in 0..n {
                let parent = if i == 0 {
                    "f1_l3".to_string()
                } else {
                    format!("x{}", i - 1)
                };
                let ty = if actuated { "revolute" } else { "fixed" };
                extra.push_str(&format!(
                    "<link name=\"x{i}\"/><joint name=\"xj{i}\" type=\"{ty}\"><parent link=\"{parent}\"/><child link=\"x{i}\"/><origin xyz=\"0.0001 0 0\"/><axis xyz=\"0 0 1\"/><limit lower=\"-3\" upper=\"3\" effort=\"1\" velocity=\"1\"/></joint>\n"
                ));
                names.push(format!("\"xj{i}\""));
            }
            urdf_out = urdf.replacen("</robot>", &format!("{extra}</robot>"), 1);
            toml_out = toml.replacen("link = \"f1_l3\"", &format!("link = \"x{}\"", n - 1), 1);
            if actuated {
                // every chain joint actuated: joints, q0 and synergy rows grow with it
                let joints = toml_out
                    .lines()
                    .find(|l| l.starts_with("joints = ["))
                    .map(str::to_string)
                    .unwrap_or_default();
                let new = joints.replacen(']', &format!(", {}]", names.join(", ")), 1);
                toml_out = toml_out.replacen(&joints, &new, 1);
                let q0_end = toml_out
                    .find("0.0, 1.5707963267948966, 1.5707963267948966]")
                    .unwrap_or(0);
                if q0_end > 0 {
                    toml_out.insert_str(
                        q0_end + "0.0, 1.5707963267948966, 1.5707963267948966".len(),
                        &", 0.0".repeat(n),
                    );
                }
                let rows_end = toml_out.find("  [0.0, 0.0, -1.0],\n").unwrap_or(0);
                if rows_end > 0 {
                    toml_out.insert_str(
                        rows_end + "  [0.0, 0.0, -1.0],\n".len(),
                        &"  [0.0, 0.0, 0.0],\n".repeat(n),
                    );
                }
            }
        }
        2 => {
            let n = [1, 100, 255, 257, 10_000][(rng.next_u64() % 5) as usize];
            what = format!("{n} extra contacts");
            for i in 0..n {
                toml_out.push_str(&format!(
                    "\n[[contact]]\nname = \"x{i}\"\nlink = \"f1_l3\"\ntype = \"hard\"\nstiffness = 10.0\nxyz = [{}, 0.0, 0.0]\n",
                    40.0 + (i % 10) as f64
                ));
            }
        }
        3 => {
            // huge and tiny magnitudes in the numbers the model carries
            let v = MAGNITUDES[(rng.next_u64() as usize) % MAGNITUDES.len()];
            let field = [
                ("kq = 300.0", "kq = "),
                ("stiffness = 10.0", "stiffness = "),
                ("u0 = [0.0, 50.0, 0.0]", "u0 = [0.0, 50.0, "),
                ("xyz = [50.0, 0.0, 0.0]", "xyz = [50.0, 0.0, "),
                ("u0 = [0.0, 50.0, 0.0]", "u0 = ["),
            ][(rng.next_u64() % 5) as usize];
            what = format!("{} {v:e}", field.1);
            let closing = if field.1.ends_with('[') {
                if field.1 == "u0 = [" {
                    ", 50.0, 0.0]"
                } else {
                    "]"
                }
            } else if field.1.ends_with(", ") {
                "]"
            } else {
                ""
            };
            toml_out = toml.replacen(field.0, &format!("{}{v:?}{closing}", field.1), 1);
            let l = 0.05 * MAGNITUDES[(rng.next_u64() as usize) % MAGNITUDES.len()];
            if rng.unit() < 0.3 {
                urdf_out = urdf.replacen("0.05 0 0", &format!("{l:?} 0 0"), 1);
            }
        }
        _ => {
            // a non-regular file where the URDF or model.toml should be
            let target = ["/dev/zero", "/dev/null", "."][(rng.next_u64() % 3) as usize];
            what = format!("URDF is {target}");
            toml_out = toml.replace("urdf = \"rrr2d.urdf\"", "urdf = \"x.urdf\"");
            #[cfg(unix)]
            {
                let t = if target == "." {
                    m.clone()
                } else {
                    PathBuf::from(target)
                };
                std::os::unix::fs::symlink(t, m.join("x.urdf")).expect("symlink");
            }
        }
    }
    std::fs::write(m.join("model.toml"), toml_out).expect("toml");
    std::fs::write(m.join("rrr2d.urdf"), urdf_out).expect("urdf");
    (m, what)
}

#[test]
fn structural_inputs_end_with_an_answer_or_a_named_error() {
    // each case writes and loads files of up to a few MB: a hundredth of the cases
    let n = (cases() / 100).max(25);
    let mut rng = Rng::new(seed() ^ 0x5eed);
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("fuzz-structural");
    let prev = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    let (mut answered, mut named, mut panics) = (0usize, 0usize, Vec::new());
    let mut slowest = (0.0_f64, String::new());
    for case in 0..n {
        let (m, what) = structural_case(&dir, &mut rng);
        let t = std::time::Instant::now();
        let r = guarded(|| match graspc::InterpretedModel::load(&m) {
            Ok(model) => {
                match api::compliance(&model, api::Evaluation::Interpreted, &Inputs::default()) {
                    Ok(out) => {
                        assert!(out.compliance.iter().all(|x| x.is_finite()), "NaN in C_g");
                        assert!(all_finite(&out.state.u) && all_finite(&out.state.f));
                        true
                    }
                    Err(e) => {
                        assert!(!e.to_string().is_empty());
                        false
                    }
                }
            }
            Err(e) => {
                assert!(!e.to_string().is_empty());
                false
            }
        });
        let el = t.elapsed().as_secs_f64();
        if el > slowest.0 {
            slowest = (el, what.clone());
        }
        match r {
            Ok(true) => answered += 1,
            Ok(false) => named += 1,
            Err(msg) => panics.push(format!("case {case} ({what}): {msg}")),
        }
    }
    std::panic::set_hook(prev);
    eprintln!(
        "structural fuzz: {n} models, {answered} answered, {named} named errors, {} panics; slowest {:.2} s ({})",
        panics.len(),
        slowest.0,
        slowest.1
    );
    assert!(
        panics.is_empty(),
        "{} panics, first: {}",
        panics.len(),
        panics[0]
    );
    // the 60 s bound of the structural cases (issue: 10 000 contacts, 2 000 joints)
    assert!(slowest.0 < 60.0, "{:.1} s for {}", slowest.0, slowest.1);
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

/// Largest fraction of valid random hands whose equilibrium may end in a numerical failure
/// (a singular grasp or no equilibrium). Their start is an unloaded equilibrium (the
/// contacts are unstrained at q0) and σ, w are moderate, so a failure is the solver's, not
/// the hand's, except where the random q0 folds a finger onto a singular configuration.
/// Observed: 1 of 50 at the default seed, 82 of 2 500 (3.3 %) in a 10⁵-case run. The bound
/// is 15 %: at p = 3.3 % more than 7 failures in 50 cases has probability ≈ 3e-4 (binomial),
/// so a different seed does not fail by chance, while a solver that fails one hand in
/// six does.
const MAX_NUMERICAL_FRACTION: f64 = 0.15;

#[test]
fn random_valid_models_at_random_states_give_finite_answers_or_named_errors() {
    use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
    // deterministic per GRASPC_FUZZ_SEED, like the other fuzzers
    let mut key = [0u8; 32];
    key[..8].copy_from_slice(&seed().to_le_bytes());
    let rng = TestRng::from_seed(RngAlgorithm::ChaCha, &key);
    let mut runner = TestRunner::new_with_rng(
        Config {
            cases: u32::try_from((cases() / 40).max(50)).unwrap_or(u32::MAX),
            failure_persistence: None,
            ..Config::default()
        },
        rng,
    );
    let total = AtomicUsize::new(0);
    let numerical = AtomicUsize::new(0);
    let strategy = (
        proptest::array::uniform6(10.0f64..80.0),
        proptest::array::uniform6(-3.0f64..3.0),
        10.0f64..5000.0,
        0.1f64..100.0,
        proptest::array::uniform2(-0.5f64..0.5),
        proptest::array::uniform3(-2.0f64..2.0),
        0u32..1_000_000,
    );
    let r = runner.run(&strategy, |(links, q0, kq, kc, sigma, w, id)| {
        let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
            .join("fuzz-models")
            .join(format!("m{id}"));
        write_random_planar(&dir, &links, &q0, kq, kc);
        let m = graspc::InterpretedModel::load(&dir).expect("valid model loads");
        let inputs = Inputs {
            kq: None,
            sigma: Some(sigma.to_vec()),
            w: Some(w.to_vec()),
        };
        total.fetch_add(1, Ordering::Relaxed);
        match api::compliance(&m, api::Evaluation::Interpreted, &inputs) {
            Ok(out) => {
                prop_assert!(out.compliance.iter().all(|x| x.is_finite()));
                prop_assert!(
                    all_finite(&out.state.u)
                        && all_finite(&out.state.q)
                        && all_finite(&out.state.f)
                );
                prop_assert!(out.stop.converged());
            }
            Err(e) => {
                // a singular grasp or no equilibrium is a named numerical failure
                prop_assert_eq!(
                    graspc::schema::exit_status(&e),
                    graspc::schema::EXIT_NUMERICAL,
                    "{}",
                    e
                );
                numerical.fetch_add(1, Ordering::Relaxed);
            }
        }
        let _ = std::fs::remove_dir_all(&dir);
        Ok(())
    });
    if let Err(e) = r {
        panic!("{e}");
    }
    let (t, f) = (
        total.load(Ordering::Relaxed),
        numerical.load(Ordering::Relaxed),
    );
    let frac = f as f64 / t.max(1) as f64;
    eprintln!("random valid hands: {t} solved, {f} numerical failures ({frac:.3})");
    assert!(
        frac <= MAX_NUMERICAL_FRACTION,
        "{f} of {t} valid random hands ended in a numerical failure (more than {MAX_NUMERICAL_FRACTION})"
    );
}
