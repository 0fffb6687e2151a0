//! Cross-check of the generated code against an independent CasADi model (issue: CasADi
//! cross-check).
//!
//! `tests/casadi/graspc_casadi.py` shares no code with the generator: it reads the same
//! model files with Python's own parsers, builds E(φ) in CasADi SX from the definitions
//! of docs/model-format.md and takes Φ* = ∂E/∂φ with `casadi.jacobian`. For every
//! compiled model this test evaluates, at random states (near the initial state, at the
//! size of `random_phi` and far from it) and at equilibria solved by graspc, the residual
//! E, the dense Φ_d* and Φ_i*, the named blocks (G, J, U_g, Q_g, U_j, Q_j, D_kq) and the
//! grasp compliance C_g on both sides and compares them entry by entry, and the
//! directional derivatives DΦ_d*[v], DΦ_i*[v] (the generated `kernel_directional` and
//! the interpreter against CasADi's `jtimes` of its Φ*) along a random direction, or, at
//! the solved equilibria, along the manifold's tangent (−Φ_i e_k, e_k) for the first
//! k_q entry (eq. 34), the direction the outer loop uses. At the solved
//! equilibria CasADi's E must also vanish. It then runs CasADi's C code generation for
//! every model (target/casadi-gen/, an artefact for the benchmarks).
//!
//! The Python side needs a venv with casadi (scripts/casadi-env creates it). The test
//! fails, never skips, when that is not possible.
//!
//! Run: `cargo test --release --test casadi_crosscheck -- --nocapture`.

mod common;
#[path = "common/pinch.rs"]
mod pinch;

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

use common::{Rng, model_dir, random_chart, random_phi, vars};
use graspc::codegen::{GraspSystem, Interpreted};
use graspc_runtime::{Chart, GraspModel, InnerOptions, Part, solve_equilibrium};
use nalgebra::{DefaultAllocator, OMatrix, OVector, U1};
use serde_json::Value;

/// Relative tolerance of every comparison.
///
/// Both sides evaluate the same exact functions: E, its exact derivative Φ* (CasADi's
/// algorithmic differentiation, graspc's symbolic one) and C_g = −[Φ_d*⁻¹ Φ_i*]_uw, in
/// IEEE double precision. Only the rounding differs (operation order, common
/// subexpressions, trigonometric identities used to simplify, the LU pivoting), which is
/// a modest multiple of ε ≈ 2.2e-16 times the magnitudes involved (times the condition
/// number of the scaled Φ_d* for C_g). 1e-9 leaves several orders of magnitude for that
/// and is still far below any modelling error (a wrong sign, a missing term, a wrong
/// frame give differences of the order of the entries themselves).
const RTOL: f64 = 1e-9;

/// At the solved equilibria CasADi's residual must satisfy |E_r| / residual_scale_r ≤
/// this (graspc's solver stops at 1e-11 in the same scaled norm).
const EQ_TOL: f64 = 1e-10;

/// Random states per model (plus the initial state itself).
const N_RANDOM: usize = 220;
/// Solved equilibria per model.
const N_EQUILIBRIA: usize = 25;

/// CasADi's names of the named blocks, in the generator's block names.
const BLOCKS: [(&str, &str); 7] = [
    ("grasp_matrix", "G"),
    ("hand_jacobian", "J"),
    ("u_g", "U_g"),
    ("q_g", "Q_g"),
    ("u_j", "U_j"),
    ("q_j", "Q_j"),
    ("d_kq", "D_kq"),
];

// ----------------------------------------------------------------------------------
// paths and the Python side

fn repo_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// `$CARGO_TARGET_DIR` (relative paths from the repo root, as scripts/casadi-env does) or
/// `<repo>/target`.
fn target_dir() -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(t) if !t.is_empty() => {
            let t = PathBuf::from(t);
            if t.is_absolute() {
                t
            } else {
                repo_root().join(t)
            }
        }
        _ => repo_root().join("target"),
    }
}

/// The venv python of scripts/casadi-env (the last line of its stdout).
fn casadi_python() -> PathBuf {
    let root = repo_root();
    let out = Command::new("bash")
        .arg(root.join("scripts/casadi-env"))
        .current_dir(&root)
        .output()
        .unwrap_or_else(|e| {
            panic!("CasADi cross-check: cannot run `bash scripts/casadi-env`: {e}")
        });
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success(),
        "CasADi cross-check: `bash scripts/casadi-env` failed ({}), so the CasADi side cannot \
         run. This test never skips: install python3 + python3-venv and network access to PyPI \
         (tests/casadi/requirements.txt), or fix the venv.\n--- stderr ---\n{stderr}\n--- stdout ---\n{stdout}",
        out.status
    );
    let py = stdout
        .lines()
        .map(str::trim)
        .rfind(|l| !l.is_empty())
        .unwrap_or_else(|| {
            panic!("CasADi cross-check: scripts/casadi-env printed no python path\n{stderr}")
        });
    let py = PathBuf::from(py);
    assert!(
        py.exists(),
        "CasADi cross-check: scripts/casadi-env printed `{}`, which does not exist",
        py.display()
    );
    py
}

/// Runs `python tests/casadi/graspc_casadi.py <args>` from the repo root; panics with its
/// output if it fails. Returns stdout.
fn run_casadi(py: &Path, args: &[&str]) -> String {
    let root = repo_root();
    let out = Command::new(py)
        .arg(root.join("tests/casadi/graspc_casadi.py"))
        .args(args)
        .current_dir(&root)
        .output()
        .unwrap_or_else(|e| panic!("CasADi cross-check: cannot run {}: {e}", py.display()));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success(),
        "CasADi cross-check: `graspc_casadi.py {}` failed ({}):\n{stderr}",
        args.join(" "),
        out.status
    );
    if !stderr.trim().is_empty() {
        eprintln!("graspc_casadi.py {}: {}", args[0], stderr.trim());
    }
    String::from_utf8_lossy(&out.stdout).into_owned()
}

// ----------------------------------------------------------------------------------
// JSON helpers

fn num(v: &Value, what: &str) -> f64 {
    v.as_f64()
        .unwrap_or_else(|| panic!("CasADi output: {what}: expected a number, got {v}"))
}

fn vector(v: &Value, n: usize, what: &str) -> Vec<f64> {
    let a = v
        .as_array()
        .unwrap_or_else(|| panic!("CasADi output: {what}: expected a list"));
    assert_eq!(a.len(), n, "CasADi output: {what}: length");
    a.iter().map(|x| num(x, what)).collect()
}

/// A row-major nested list `rows × cols` into a row-major vector.
fn matrix(v: &Value, rows: usize, cols: usize, what: &str) -> Vec<f64> {
    let a = v
        .as_array()
        .unwrap_or_else(|| panic!("CasADi output: {what}: expected a list of rows"));
    assert_eq!(a.len(), rows, "CasADi output: {what}: number of rows");
    let mut out = Vec::with_capacity(rows * cols);
    for r in a {
        out.extend(vector(r, cols, what));
    }
    out
}

// ----------------------------------------------------------------------------------
// points

/// A point of the comparison and where it comes from.
struct Point {
    phi: Vec<f64>,
    /// The chart parameters R_ref (row-major; empty for planar models).
    chart: Vec<f64>,
    kind: &'static str,
}

/// φ0 + α (φ − φ0) on φ_d and σ (the state displaced `α` times as far from the initial
/// one), k_q unchanged (it stays within its bounds), w scaled by α too.
fn stretch(sys: &GraspSystem, phi: &[f64], alpha: f64) -> Vec<f64> {
    let sz = sys.sizes;
    let phi0 = sys.initial_phi();
    let mut out = phi.to_vec();
    for i in 0..sz.n_phi() {
        let is_kq = (0..sz.n_q).any(|k| Part::Kq.phi_index(&sz, k) == i);
        if !is_kq {
            out[i] = phi0[i] + alpha * (phi[i] - phi0[i]);
        }
    }
    out
}

/// The initial state, then random states near it (5 % of `random_phi`'s displacements),
/// at `random_phi`'s size and three times as far, each at a random reference orientation
/// R_ref (spatial models).
fn random_points(sys: &GraspSystem, rng: &mut Rng) -> Vec<Point> {
    let mut pts = vec![Point {
        phi: sys.initial_phi(),
        chart: sys.chart0.clone(),
        kind: "initial state",
    }];
    for k in 0..N_RANDOM {
        let phi = random_phi(sys, rng);
        let (alpha, kind) = match k % 3 {
            0 => (0.05, "random, near the initial state"),
            1 => (1.0, "random"),
            _ => (3.0, "random, far from the initial state"),
        };
        pts.push(Point {
            phi: stretch(sys, &phi, alpha),
            chart: random_chart(sys, rng),
            kind,
        });
    }
    pts
}

/// Equilibria solved by graspc's inner loop from the initial φ_d for random φ_i:
/// moderate w (±1 N, ±1 N·length scale), k_q within its bounds, σ ±0.3. Each keeps
/// the chart the solver ended in (re-centred: ω = 0, R_ref the object's orientation).
fn equilibrium_points<M: GraspModel>(m: &M, sys: &GraspSystem, rng: &mut Rng) -> Vec<Point>
where
    DefaultAllocator: graspc::runtime::ModelAllocator<M::D, M::I, M::U>,
{
    let sz = sys.sizes;
    let n_i = sz.n_i();
    let l = sys.length_scale;
    let mut pts = Vec::new();
    let mut failed = Vec::new();
    let mut attempts = 0;
    while pts.len() < N_EQUILIBRIA {
        attempts += 1;
        assert!(
            attempts <= 10 * N_EQUILIBRIA,
            "model {}: only {} of {attempts} equilibrium solves converged (moderate w, σ ±0.3); \
             the last failures: {:?}",
            sys.model.name,
            pts.len(),
            &failed[failed.len().saturating_sub(5)..]
        );
        let mut pi = vec![0.0; n_i];
        for (i, w) in pi[..sz.n_u].iter_mut().enumerate() {
            *w = if sys.model.kind.u_is_angle(i) {
                rng.sym(l)
            } else {
                rng.sym(1.0)
            };
        }
        for k in 0..sz.n_q {
            pi[sz.n_u + k] = rng.range(sys.model.kq_min[k], sys.model.kq_max[k]);
        }
        for s in 0..sz.n_s {
            pi[sz.n_u + sz.n_q + s] = rng.sym(0.3);
        }
        let mut phi_d = OVector::<f64, M::D>::zeros_generic(m.dim_d(), U1);
        m.initial_phi_d(&mut phi_d);
        let phi_i = OVector::<f64, M::I>::from_column_slice_generic(m.dim_i(), U1, &pi);
        let mut chart = Chart::initial(m);
        let res = {
            let mut p = graspc_runtime::Point::new(chart, phi_d.clone(), phi_i.clone());
            let rep = solve_equilibrium(m, &mut p, &InnerOptions::default());
            chart = p.chart;
            phi_d = p.phi_d;
            rep
        };
        match res {
            Ok(rep) if rep.converged() => {
                let mut phi = phi_d.as_slice().to_vec();
                phi.extend_from_slice(&pi);
                pts.push(Point {
                    phi,
                    chart: chart.as_slice().to_vec(),
                    kind: "solved equilibrium",
                });
            }
            Ok(rep) => failed.push(format!(
                "{:?} after {} steps, |E|w = {:.3e}",
                rep.stop, rep.iterations, rep.residual_norm
            )),
            Err(e) => failed.push(e.to_string()),
        }
    }
    if !failed.is_empty() {
        eprintln!(
            "model {}: {} of {attempts} equilibrium solves did not converge (redrawn); the first: {:?}",
            sys.model.name,
            failed.len(),
            &failed[..failed.len().min(3)]
        );
    }
    pts
}

// ----------------------------------------------------------------------------------
// graspc's side

/// graspc's values at one point.
struct Ours {
    residual: Vec<f64>,
    /// Φ_d*, column-major n_d × n_d.
    jd: Vec<f64>,
    /// Φ_i*, column-major n_d × n_i.
    ji: Vec<f64>,
    /// C_g row-major n_u × n_u and the rcond of the scaled Φ_d*, or the tangent's error.
    compliance: Result<(Vec<f64>, f64), String>,
    /// Per contact: (f_n, |f_t|) along its inward normal (docs/design.md, "Physical validity").
    forces: Vec<(f64, f64)>,
    /// Per unilateral contact: the penetration δ = nᵀ p_oh,lin − g, mm.
    penetration: Vec<f64>,
    /// The direction v = (v_d, v_i) of the directional derivative (n_phi).
    dir: Vec<f64>,
    /// DΦ_d*[v], column-major n_d × n_d, from the compiled model.
    djd: Vec<f64>,
    /// DΦ_i*[v], column-major n_d × n_i, from the compiled model.
    dji: Vec<f64>,
}

/// E, Φ*, C_g from a [`GraspModel`] (the compiled model).
fn evaluate<M: GraspModel>(m: &M, points: &[Point], rng: &mut Rng) -> Vec<Ours>
where
    DefaultAllocator: graspc::runtime::ModelAllocator<M::D, M::I, M::U>,
{
    let dims = m.dims();
    let (n_d, n_i, n_u) = (dims.n_d(), dims.n_i(), dims.n_u);
    // a random direction in the variables' typical units (φ_d's scales, w in its row's
    // unit, k_q in its initial value, σ in rad)
    let mut typical: Vec<f64> = m.variable_scale().to_vec();
    typical.extend_from_slice(&m.residual_scale()[..n_u]);
    typical.extend_from_slice(m.kq0());
    typical.extend(std::iter::repeat_n(1.0, dims.n_s));
    points
        .iter()
        .map(|p| {
            let random: Vec<f64> = typical.iter().map(|s| rng.sym(1.0) * s).collect();
            let (pd, pi) = p.phi.split_at(n_d);
            assert_eq!(pi.len(), n_i);
            let phi_d = OVector::<f64, M::D>::from_column_slice_generic(m.dim_d(), U1, pd);
            let phi_i = OVector::<f64, M::I>::from_column_slice_generic(m.dim_i(), U1, pi);
            // R_ref (spatial), then the unilateral contacts' states
            let start = Chart::initial(m);
            let rot = p.chart.len() - m.n_unilateral();
            let mut chart = match rot {
                0 => start,
                _ => {
                    let c = &p.chart;
                    Chart::from_rotation([
                        [c[0], c[1], c[2]],
                        [c[3], c[4], c[5]],
                        [c[6], c[7], c[8]],
                    ])
                    .expect("the points' charts are rotations")
                    .with_unilateral_of(&start)
                }
            };
            for j in 0..m.n_unilateral() {
                chart.set_closed(j, p.chart[rot + j] != 0.0);
            }
            assert_eq!(
                chart.as_slice(),
                &p.chart[..],
                "the chart is already orthonormal"
            );
            let (dim_d, dim_i) = (m.dim_d(), m.dim_i());
            let mut residual = OVector::<f64, M::D>::zeros_generic(dim_d, U1);
            m.residual(&chart, &phi_d, &phi_i, &mut residual);
            let mut jd = OMatrix::<f64, M::D, M::D>::zeros_generic(dim_d, dim_d);
            let mut ji = OMatrix::<f64, M::D, M::I>::zeros_generic(dim_d, dim_i);
            m.jacobians(&chart, &phi_d, &phi_i, &mut jd, &mut ji);
            let residual = residual.as_slice().to_vec();
            let (jd, ji) = (jd.as_slice().to_vec(), ji.as_slice().to_vec());
            let tangent = graspc_runtime::tangent(
                m,
                &graspc_runtime::Point::new(chart, phi_d.clone(), phi_i.clone()),
            );
            // at an equilibrium: the manifold's tangent along k_q[0], (−Φ_i e_k, e_k)
            let dir = match (&tangent, p.kind) {
                (Ok(t), "solved equilibrium") => {
                    let k = dims.i_offsets()[1];
                    let mut v: Vec<f64> = (0..n_d).map(|r| -t.phi_i[(r, k)]).collect();
                    v.extend((0..n_i).map(|c| if c == k { 1.0 } else { 0.0 }));
                    v
                }
                _ => random,
            };
            let mut djd = OMatrix::<f64, M::D, M::D>::zeros_generic(dim_d, dim_d);
            let mut dji = OMatrix::<f64, M::D, M::I>::zeros_generic(dim_d, dim_i);
            let v_d = OVector::<f64, M::D>::from_column_slice_generic(dim_d, U1, &dir[..n_d]);
            let v_i = OVector::<f64, M::I>::from_column_slice_generic(dim_i, U1, &dir[n_d..]);
            assert!(
                m.jacobians_directional(&chart, &phi_d, &phi_i, &v_d, &v_i, &mut djd, &mut dji),
                "a compiled model computes DΦ*[v] itself"
            );
            let (djd, dji) = (djd.as_slice().to_vec(), dji.as_slice().to_vec());
            let compliance = tangent
                .map(|t| {
                    let c = graspc_runtime::compliance(m, &t);
                    let v = (0..n_u * n_u).map(|k| c[(k / n_u, k % n_u)]).collect();
                    (v, t.rcond)
                })
                .map_err(|e| e.to_string());
            let [_, fo, to, _, _] = dims.d_offsets();
            let forces = (0..m.n_contacts())
                .filter_map(|i| m.contact(i))
                .map(|c| {
                    let r = graspc::runtime::contact_force(&c, &pd[fo..to]);
                    (r.normal_force, r.tangential_force)
                })
                .collect();
            let mut pen = [0.0; graspc_runtime::chart::MAX_UNILATERAL];
            m.penetrations(&chart, &phi_d, &phi_i, &mut pen);
            let penetration = pen[..m.n_unilateral()].to_vec();
            Ours {
                residual,
                jd,
                ji,
                compliance,
                forces,
                penetration,
                dir,
                djd,
                dji,
            }
        })
        .collect()
}

/// Calls a generated block function (nested row-major array) and flattens its output.
fn run_block<const N: usize, const K: usize, const R: usize, const C: usize>(
    f: fn(&[f64; N], &[f64; K], &mut [[f64; C]; R]),
    phi: &[f64],
    chart: &[f64],
) -> (usize, usize, Vec<f64>) {
    let phi: &[f64; N] = phi.try_into().expect("φ has N_PHI entries");
    // the chart parameters at the start of a `Chart`'s fixed-size storage
    let mut params = [0.0; K];
    params[..chart.len()].copy_from_slice(chart);
    let mut out = [[f64::NAN; C]; R];
    f(phi, &params, &mut out);
    (R, C, out.iter().flatten().copied().collect())
}

/// The generated block functions of the compiled models whose module names are listed:
/// `Some([(generator block name, rows, cols, row-major values)])`, or `None` for a
/// compiled model not listed here (its blocks are then checked through the interpreter
/// only, and the test says so). Add new models to the list.
macro_rules! compiled_blocks {
    ($($m:ident),* $(,)?) => {
        fn compiled_blocks(name: &str, phi: &[f64], chart: &[f64]) -> Option<Vec<(&'static str, usize, usize, Vec<f64>)>> {
            match name {
                $(stringify!($m) => {
                    use graspc::compiled::$m as g;
                    let b = |n: &'static str, (r, c, v): (usize, usize, Vec<f64>)| (n, r, c, v);
                    Some(vec![
                        b("grasp_matrix", run_block(g::block_grasp_matrix, phi, chart)),
                        b("hand_jacobian", run_block(g::block_hand_jacobian, phi, chart)),
                        b("u_g", run_block(g::block_u_g, phi, chart)),
                        b("q_g", run_block(g::block_q_g, phi, chart)),
                        b("u_j", run_block(g::block_u_j, phi, chart)),
                        b("q_j", run_block(g::block_q_j, phi, chart)),
                        b("d_kq", run_block(g::block_d_kq, phi, chart)),
                    ])
                })*
                _ => None,
            }
        }
    };
}
compiled_blocks!(rrr2d, pinch3d, dlr_hit_ii, rrr2d_palm);

// ----------------------------------------------------------------------------------
// comparison

/// A mismatch.
struct Failure {
    point: usize,
    kind: &'static str,
    quantity: String,
    entry: String,
    ours: f64,
    casadi: f64,
    rel: f64,
}

/// Largest relative differences and the failures of one model.
struct Tally {
    model: String,
    max: BTreeMap<String, (f64, String)>,
    /// The first few failures of every quantity.
    failures: Vec<Failure>,
    /// Number of mismatching entries per quantity.
    counts: BTreeMap<String, usize>,
}

impl Tally {
    fn new(model: &str) -> Self {
        Tally {
            model: model.to_string(),
            max: BTreeMap::new(),
            failures: Vec::new(),
            counts: BTreeMap::new(),
        }
    }

    /// Counts a failure and keeps it if it is among the first three of its quantity.
    fn record(&mut self, f: Failure) {
        let n = self.counts.entry(f.quantity.clone()).or_insert(0);
        *n += 1;
        if *n <= 3 {
            self.failures.push(f);
        }
    }

    fn n_failures(&self) -> usize {
        self.counts.values().sum()
    }

    /// Compares one entry: |a − b| ≤ tol · max(|b|, floor) (non-finite values fail).
    #[allow(clippy::too_many_arguments)]
    fn check(
        &mut self,
        pt: usize,
        kind: &'static str,
        quantity: &str,
        entry: impl FnOnce() -> String,
        a: f64,
        b: f64,
        floor: f64,
        tol: f64,
    ) {
        let denom = b.abs().max(floor);
        let rel = if !(a.is_finite() && b.is_finite()) {
            f64::INFINITY
        } else if a == b {
            0.0
        } else if denom > 0.0 {
            (a - b).abs() / denom
        } else {
            f64::INFINITY
        };
        let bad = rel.is_nan() || rel > tol;
        let cur = self.max.get(quantity).map_or(-1.0, |e| e.0);
        if rel > cur || bad {
            let entry = entry();
            if rel > cur {
                self.max.insert(
                    quantity.to_string(),
                    (rel, format!("point {pt} ({kind}), {entry}")),
                );
            }
            if bad {
                self.record(Failure {
                    point: pt,
                    kind,
                    quantity: quantity.to_string(),
                    entry,
                    ours: a,
                    casadi: b,
                    rel,
                });
            }
        }
    }

    fn fail(&mut self, pt: usize, kind: &'static str, quantity: &str, entry: String) {
        self.check(pt, kind, quantity, || entry, f64::NAN, 0.0, 1.0, RTOL);
    }
}

/// Names a row or a column of a block.
type Namer = fn(&GraspSystem, usize) -> String;

/// Row labels of E and the variable names.
struct Labels {
    names: Vec<String>,
    rows: Vec<String>,
}

impl Labels {
    fn new(sys: &GraspSystem) -> Self {
        let sz = sys.sizes;
        let n = &sys.names;
        let mut rows = Vec::with_capacity(sz.n_d());
        for i in 0..sz.n_u {
            rows.push(format!("E[w + Gf] row {}", n[Part::W.phi_index(&sz, i)]));
        }
        for k in 0..sz.n_q {
            rows.push(format!("E[τ − Jᵀf] row {}", n[Part::Tau.phi_index(&sz, k)]));
        }
        for j in 0..sz.n_c {
            rows.push(format!("E[f − K_c p] row {}", n[Part::F.phi_index(&sz, j)]));
        }
        for k in 0..sz.n_q {
            rows.push(format!(
                "E[τ − K_q(Sσ − q)] row {}",
                n[Part::Tau.phi_index(&sz, k)]
            ));
        }
        for s in 0..sz.n_s {
            rows.push(format!("E[η − Sᵀτ] row {}", n[Part::Eta.phi_index(&sz, s)]));
        }
        Labels {
            names: n.clone(),
            rows,
        }
    }
}

/// Compares a row-major `rows × cols` matrix. The floor of entry (r, c) is the largest
/// entry of row r (or of the whole matrix when `matrix_wide`) after putting the columns
/// (and, matrix-wide, the rows) in comparable units, mapped back to the units of (r, c):
/// entries that vanish by cancellation are compared to the magnitude of their neighbours
/// in the same units, which is what their rounding error is relative to.
#[allow(clippy::too_many_arguments)]
fn compare_matrix(
    t: &mut Tally,
    pt: usize,
    kind: &'static str,
    quantity: &str,
    ours: &[f64],
    casadi: &[f64],
    rows: usize,
    cols: usize,
    row_scale: &[f64],
    col_scale: &[f64],
    matrix_wide: bool,
    row_name: &dyn Fn(usize) -> String,
    col_name: &dyn Fn(usize) -> String,
) {
    assert_eq!(ours.len(), rows * cols);
    assert_eq!(casadi.len(), rows * cols);
    let norm = |r: usize, c: usize| {
        let x = ours[r * cols + c].abs().max(casadi[r * cols + c].abs());
        x * col_scale[c] / row_scale[r]
    };
    let row_max: Vec<f64> = (0..rows)
        .map(|r| (0..cols).map(|c| norm(r, c)).fold(0.0, f64::max))
        .collect();
    let all_max = row_max.iter().copied().fold(0.0, f64::max);
    for r in 0..rows {
        let m = if matrix_wide { all_max } else { row_max[r] };
        for c in 0..cols {
            let floor = m * row_scale[r] / col_scale[c];
            t.check(
                pt,
                kind,
                quantity,
                || format!("entry ({r}, {c}) = ({}, ∂/∂{})", row_name(r), col_name(c)),
                ours[r * cols + c],
                casadi[r * cols + c],
                floor,
                RTOL,
            );
        }
    }
}

/// Everything about one model.
/// Which implementation a cross-check case runs on graspc's side.
#[derive(Clone, Copy)]
enum Target<'a> {
    /// The compiled-in model of this name (its directory is `models/<name>`).
    Compiled(&'a str),
    /// The interpreter on the model directory (a hand the test writes).
    Interpreted(&'a Path),
}

/// `$body` with `$m` bound to the model of `$t` ([`Target`]), as an `Option`.
macro_rules! on_model {
    ($t:expr, |$m:ident| $body:expr) => {
        match $t {
            Target::Compiled(name) => graspc::with_compiled_model!(name, |$m| $body),
            Target::Interpreted(dir) => {
                let $m = graspc::InterpretedModel::load(dir).expect("the test hand loads");
                Some($body)
            }
        }
    };
}

fn check_model(py: &Path, name: &str) -> Tally {
    check_target(py, name, Target::Compiled(name))
}

fn check_target(py: &Path, name: &str, target: Target<'_>) -> Tally {
    let dir = match target {
        Target::Compiled(n) => model_dir(n),
        Target::Interpreted(d) => d.to_path_buf(),
    };
    let sys = graspc::codegen::build_system(&dir).unwrap_or_else(|e| panic!("model {name}: {e}"));
    let interp = Interpreted::new(graspc::codegen::build_system(&dir).expect("loads twice"));
    let sz = sys.sizes;
    let (n_u, n_c, n_q, n_s, n_d, n_i) = (sz.n_u, sz.n_c, sz.n_q, sz.n_s, sz.n_d(), sz.n_i());
    let labels = Labels::new(&sys);

    // every named block of the generator must be covered
    let gen_blocks: Vec<&str> = sys.blocks.iter().map(|b| b.name).collect();
    let known: Vec<&str> = BLOCKS.iter().map(|b| b.0).collect();
    assert_eq!(
        gen_blocks, known,
        "model {name}: the generator's named blocks changed; map the new ones to CasADi's in BLOCKS"
    );

    // points: random states, then equilibria solved with the compiled model
    let seed = name.bytes().fold(0x5eed_u64, |h, b| {
        h.wrapping_mul(131).wrapping_add(u64::from(b))
    });
    let mut rng = Rng::new(seed);
    let mut points = random_points(&sys, &mut rng);
    let n_random = points.len();
    let eq = on_model!(target, |m| equilibrium_points(&m, &sys, &mut rng)).unwrap_or_else(|| {
        panic!("model {name} is in compiled::MODELS but with_compiled_model! does not know it")
    });
    points.extend(eq);
    let ours = on_model!(target, |m| evaluate(&m, &points, &mut rng)).expect("compiled");

    // the CasADi side
    let work = target_dir().join("casadi-check");
    std::fs::create_dir_all(&work)
        .unwrap_or_else(|e| panic!("cannot create {}: {e}", work.display()));
    let pts_file = work.join(format!("{name}-points.json"));
    let out_file = work.join(format!("{name}-casadi.json"));
    // serde_json writes the shortest representation that round-trips, and Python parses
    // it exactly: both sides evaluate the very same φ.
    let json = serde_json::json!({
        "model": name,
        "seed": seed,
        "points": points.iter().zip(&ours).map(|(p, o)| serde_json::json!({
            "kind": p.kind,
            "phi_d": &p.phi[..n_d],
            "phi_i": &p.phi[n_d..],
            "chart": &p.chart,
            "v_d": &o.dir[..n_d],
            "v_i": &o.dir[n_d..],
        })).collect::<Vec<_>>(),
    });
    std::fs::write(&pts_file, serde_json::to_string(&json).expect("serialises"))
        .unwrap_or_else(|e| panic!("cannot write {}: {e}", pts_file.display()));
    let _ = std::fs::remove_file(&out_file);
    run_casadi(
        py,
        &[
            "eval",
            "--model",
            dir.to_str().expect("utf-8 path"),
            "--points",
            pts_file.to_str().expect("utf-8 path"),
            "--out",
            out_file.to_str().expect("utf-8 path"),
        ],
    );
    let text = std::fs::read_to_string(&out_file)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", out_file.display()));
    let out: Value = serde_json::from_str(&text)
        .unwrap_or_else(|e| panic!("{}: not JSON: {e}", out_file.display()));
    for (key, v) in [("n_u", n_u), ("n_c", n_c), ("n_q", n_q), ("n_s", n_s)] {
        assert_eq!(
            out[key].as_u64(),
            Some(v as u64),
            "model {name}: CasADi's {key} differs from graspc's"
        );
    }
    let results = out["results"].as_array().expect("CasADi output: results");
    assert_eq!(
        results.len(),
        points.len(),
        "model {name}: CasADi returned a result per point"
    );

    // scales (see compare_matrix): φ_d in variable_scale, w in the units of its row,
    // k_q in its initial value, σ in rad; rows of E in residual_scale
    let rs = &sys.residual_scale;
    let vs = &sys.variable_scale;
    let mut col_scale: Vec<f64> = vs.clone();
    col_scale.extend_from_slice(&rs[..n_u]);
    col_scale.extend_from_slice(&sys.model.kq0);
    col_scale.extend(std::iter::repeat_n(1.0, n_s));
    let u_vs = &vs[Part::U.phi_index(&sz, 0)..Part::U.phi_index(&sz, 0) + n_u];
    let f_vs = &vs[Part::F.phi_index(&sz, 0)..Part::F.phi_index(&sz, 0) + n_c];
    let q_vs = &vs[Part::Q.phi_index(&sz, 0)..Part::Q.phi_index(&sz, 0) + n_q];
    let w_rs = &rs[..n_u];
    let ones = vec![1.0; n_q.max(n_u).max(n_c)];
    let nm = |i: usize| labels.names[i].clone();

    // the inward normals (given, soft +z, or towards the object origin) and every point's
    // normal and tangential contact forces, computed by CasADi's side on its own: the
    // same arithmetic on independently derived normals, so 1e-12 of the force (relative)
    // bounds rounding and nothing else
    let ours_normals = on_model!(target, |m| (0..m.n_contacts())
        .filter_map(|i| m.contact(i).map(|c| c.normal))
        .collect::<Vec<_>>())
    .expect("compiled");
    let cas_normals = out["normals"].as_array().expect("CasADi output: normals");
    assert_eq!(
        cas_normals.len(),
        ours_normals.len(),
        "model {name}: contacts"
    );
    for (i, (a, b)) in ours_normals.iter().zip(cas_normals).enumerate() {
        let b = vector(b, 3, "normal");
        for k in 0..3 {
            assert!(
                (a[k] - b[k]).abs() <= 1e-12,
                "model {name}: contact {i}'s normal {a:?} vs CasADi's {b:?}"
            );
        }
    }
    for (k, (o, res)) in ours.iter().zip(results).enumerate() {
        let cf = res["contact_forces"]
            .as_array()
            .expect("CasADi output: contact_forces");
        assert_eq!(cf.len(), o.forces.len());
        for (i, (&(fn_o, ft_o), c)) in o.forces.iter().zip(cf).enumerate() {
            let c = vector(c, 2, "contact force");
            let tol = 1e-12 * (1.0 + fn_o.abs() + ft_o.abs());
            assert!(
                (fn_o - c[0]).abs() <= tol && (ft_o - c[1]).abs() <= tol,
                "model {name}, point {k}, contact {i}: (f_n, |f_t|) = ({fn_o}, {ft_o}) vs CasADi's ({}, {})",
                c[0],
                c[1]
            );
        }
    }

    // the active-set parameter: every unilateral contact is open (a = 0) at some points
    // and closed (a = 1) at others, and its penetration agrees (1e-12 of the length
    // scale: the same strain, evaluated in another order)
    let rot = sys.rotation_chart_len();
    for j in 0..sys.unilateral.len() {
        for a in [0.0, 1.0] {
            assert!(
                points.iter().filter(|p| p.chart[rot + j] == a).count() >= 10,
                "model {name}: unilateral contact {j} has fewer than 10 points with a = {a}"
            );
        }
    }
    for (k, (o, res)) in ours.iter().zip(results).enumerate() {
        let pen = vector(&res["penetration"], o.penetration.len(), "penetration");
        for (j, (a, b)) in o.penetration.iter().zip(&pen).enumerate() {
            assert!(
                (a - b).abs() <= 1e-12 * sys.length_scale.max(a.abs()),
                "model {name}, point {k}, unilateral contact {j}: penetration {a} vs CasADi's {b}"
            );
        }
    }

    let mut t = Tally::new(name);
    let mut n_cg = 0;
    let mut no_cg = Vec::new();
    let mut worst_rcond = f64::INFINITY;
    let mut worst_eq = 0.0_f64;
    for (k, ((p, o), res)) in points.iter().zip(&ours).zip(results).enumerate() {
        let kind = p.kind;
        let e = vector(&res["residual"], n_d, "residual");
        let pd_star = matrix(&res["phi_d_star"], n_d, n_d, "phi_d_star");
        let pi_star = matrix(&res["phi_i_star"], n_d, n_i, "phi_i_star");

        // Φ* = [Φ_d* Φ_i*], row-major n_d × n_phi, both sides
        let ours_phi: Vec<f64> = (0..n_d)
            .flat_map(|r| {
                (0..n_d)
                    .map(move |c| o.jd[c * n_d + r])
                    .chain((0..n_i).map(move |c| o.ji[c * n_d + r]))
            })
            .collect();
        let cas_phi: Vec<f64> = (0..n_d)
            .flat_map(|r| {
                pd_star[r * n_d..(r + 1) * n_d]
                    .iter()
                    .chain(&pi_star[r * n_i..(r + 1) * n_i])
                    .copied()
            })
            .collect();
        let n_phi = n_d + n_i;
        // floors of Φ_d* and Φ_i*: one per row of Φ*, as compare_matrix does
        let row_max: Vec<f64> = (0..n_d)
            .map(|r| {
                (0..n_phi)
                    .map(|c| {
                        ours_phi[r * n_phi + c]
                            .abs()
                            .max(cas_phi[r * n_phi + c].abs())
                            * col_scale[c]
                    })
                    .fold(0.0, f64::max)
            })
            .collect();
        for r in 0..n_d {
            for c in 0..n_phi {
                let (q, cn) = if c < n_d {
                    ("Φ_d*", c)
                } else {
                    ("Φ_i*", c - n_d)
                };
                t.check(
                    k,
                    kind,
                    q,
                    || {
                        format!(
                            "entry ({r}, {cn}) = ({}, ∂/∂{})",
                            labels.rows[r], labels.names[c]
                        )
                    },
                    ours_phi[r * n_phi + c],
                    cas_phi[r * n_phi + c],
                    row_max[r] / col_scale[c],
                    RTOL,
                );
            }
        }

        // DΦ*[v] = [DΦ_d*[v] DΦ_i*[v]]: the compiled kernel and the interpreter against
        // CasADi's jtimes, with Φ*'s floors (per row, in comparable column units)
        let cas_dd = matrix(&res["phi_d_star_dir"], n_d, n_d, "phi_d_star_dir");
        let cas_di = matrix(&res["phi_i_star_dir"], n_d, n_i, "phi_i_star_dir");
        let row_major = |cm_d: &[f64], cm_i: &[f64]| -> Vec<f64> {
            (0..n_d)
                .flat_map(|r| {
                    (0..n_d)
                        .map(move |c| cm_d[c * n_d + r])
                        .chain((0..n_i).map(move |c| cm_i[c * n_d + r]))
                })
                .collect()
        };
        let cas_dir: Vec<f64> = (0..n_d)
            .flat_map(|r| {
                cas_dd[r * n_d..(r + 1) * n_d]
                    .iter()
                    .chain(&cas_di[r * n_i..(r + 1) * n_i])
                    .copied()
            })
            .collect();
        let mut idd = vec![f64::NAN; n_d * n_d];
        let mut idi = vec![f64::NAN; n_d * n_i];
        let mut ivars = vars(&p.phi, &p.chart);
        ivars.extend_from_slice(&o.dir);
        interp.directional_dense(&ivars, &mut Vec::new(), &mut idd, &mut idi);
        for (q, ours_dir) in [
            ("DΦ*[v] (compiled)", row_major(&o.djd, &o.dji)),
            ("DΦ*[v] (interpreter)", row_major(&idd, &idi)),
        ] {
            let row_max: Vec<f64> = (0..n_d)
                .map(|r| {
                    (0..n_phi)
                        .map(|c| {
                            ours_dir[r * n_phi + c]
                                .abs()
                                .max(cas_dir[r * n_phi + c].abs())
                                * col_scale[c]
                        })
                        .fold(0.0, f64::max)
                })
                .collect();
            for r in 0..n_d {
                for c in 0..n_phi {
                    t.check(
                        k,
                        kind,
                        q,
                        || {
                            format!(
                                "entry ({r}, {c}) = ({}, ∂/∂{})",
                                labels.rows[r], labels.names[c]
                            )
                        },
                        ours_dir[r * n_phi + c],
                        cas_dir[r * n_phi + c],
                        row_max[r] / col_scale[c],
                        RTOL,
                    );
                }
            }
        }

        // E: the floor of row r is its sensitivity to its inputs at their typical size,
        // Σ_c |Φ*_rc| max(|φ_c|, scale_c): what the rounding of E_r's terms is relative to
        // (E itself vanishes at equilibria by cancellation of such terms).
        for r in 0..n_d {
            let floor: f64 = (0..n_phi)
                .map(|c| {
                    let typ = if c < n_d {
                        p.phi[c].abs().max(vs[c])
                    } else {
                        p.phi[c].abs()
                    };
                    cas_phi[r * n_phi + c].abs() * typ
                })
                .sum();
            t.check(
                k,
                kind,
                "E",
                || labels.rows[r].clone(),
                o.residual[r],
                e[r],
                floor,
                RTOL,
            );
        }
        if kind == "solved equilibrium" {
            for r in 0..n_d {
                let scaled = e[r].abs() / rs[r];
                worst_eq = worst_eq.max(scaled);
                if scaled.is_nan() || scaled > EQ_TOL {
                    t.record(Failure {
                        point: k,
                        kind,
                        quantity: format!(
                            "CasADi's |E_r|/scale_r at graspc's equilibrium (must be ≤ {EQ_TOL:e})"
                        ),
                        entry: labels.rows[r].clone(),
                        ours: o.residual[r],
                        casadi: e[r],
                        rel: scaled,
                    });
                }
            }
        }

        // named blocks: CasADi's vs the compiled functions and vs the interpreter
        let compiled = compiled_blocks(name, &p.phi, &p.chart);
        let blocks = &res["blocks"];
        let mut work = Vec::new();
        for (bi, (gname, cname)) in BLOCKS.iter().enumerate() {
            let blk = &sys.blocks[bi];
            let (rows, cols) = (blk.rows, blk.cols);
            let cas = matrix(&blocks[*cname], rows, cols, cname);
            // row and column names and scales of the block
            let (rn, cn): (Namer, Namer) = match *gname {
                "grasp_matrix" => (
                    |s, r| s.names[Part::W.phi_index(&s.sizes, r)].clone(),
                    |s, c| s.names[Part::F.phi_index(&s.sizes, c)].clone(),
                ),
                "hand_jacobian" => (
                    |s, r| s.names[Part::F.phi_index(&s.sizes, r)].clone(),
                    |s, c| s.names[Part::Q.phi_index(&s.sizes, c)].clone(),
                ),
                "u_g" => (
                    |s, r| format!("(ᵛG f) {}", s.names[Part::W.phi_index(&s.sizes, r)]),
                    |s, c| s.names[Part::U.phi_index(&s.sizes, c)].clone(),
                ),
                "q_g" => (
                    |s, r| format!("(ᵛG f) {}", s.names[Part::W.phi_index(&s.sizes, r)]),
                    |s, c| s.names[Part::Q.phi_index(&s.sizes, c)].clone(),
                ),
                "u_j" => (
                    |s, r| format!("(Jᵀf) {}", s.names[Part::Tau.phi_index(&s.sizes, r)]),
                    |s, c| s.names[Part::U.phi_index(&s.sizes, c)].clone(),
                ),
                "q_j" => (
                    |s, r| format!("(Jᵀf) {}", s.names[Part::Tau.phi_index(&s.sizes, r)]),
                    |s, c| s.names[Part::Q.phi_index(&s.sizes, c)].clone(),
                ),
                "d_kq" => (
                    |s, r| format!("(Sσ − q) {}", s.names[Part::Q.phi_index(&s.sizes, r)]),
                    |s, c| s.names[Part::Kq.phi_index(&s.sizes, c)].clone(),
                ),
                _ => unreachable!(),
            };
            let rn = |r: usize| rn(&sys, r);
            let cn = |c: usize| cn(&sys, c);
            let (rsc, csc): (&[f64], &[f64]) = match *gname {
                "grasp_matrix" => (u_vs, f_vs),
                "hand_jacobian" => (f_vs, q_vs),
                "u_g" => (w_rs, u_vs),
                "q_g" => (w_rs, q_vs),
                "u_j" => (&ones, u_vs),
                "q_j" => (&ones, q_vs),
                "d_kq" => (&ones, &ones),
                _ => unreachable!(),
            };
            let rsc = &rsc[..rows];
            let csc = &csc[..cols];
            if let Some(cb) = &compiled {
                let (bn, r, c, v) = &cb[bi];
                assert!(
                    *bn == *gname && *r == rows && *c == cols,
                    "model {name}: compiled block {bn} is {r}×{c}"
                );
                compare_matrix(
                    &mut t,
                    k,
                    kind,
                    &format!("{cname} (compiled)"),
                    v,
                    &cas,
                    rows,
                    cols,
                    rsc,
                    csc,
                    false,
                    &rn,
                    &cn,
                );
            }
            let mut v = vec![f64::NAN; rows * cols];
            interp.block(bi, &vars(&p.phi, &p.chart), &mut work, &mut v);
            compare_matrix(
                &mut t,
                k,
                kind,
                &format!("{cname} (interpreter)"),
                &v,
                &cas,
                rows,
                cols,
                rsc,
                csc,
                false,
                &rn,
                &cn,
            );
        }

        // C_g = Ω_u = −[Φ_d*⁻¹ Φ_i*]_{u,w}. Both sides solve the same linear system, so the
        // rounding is amplified by its condition number; the floor is matrix-wide (a solve
        // spreads its error over all entries). CasADi gives none when cond(Φ_d*) ≥ 1e14.
        match (&o.compliance, res["compliance"].is_null()) {
            (Ok((c, rcond)), false) => {
                n_cg += 1;
                worst_rcond = worst_rcond.min(*rcond);
                let cas = matrix(&res["compliance"], n_u, n_u, "compliance");
                compare_matrix(
                    &mut t,
                    k,
                    kind,
                    "C_g",
                    c,
                    &cas,
                    n_u,
                    n_u,
                    u_vs,
                    w_rs,
                    true,
                    &|r| format!("δ{}", nm(Part::U.phi_index(&sz, r))),
                    &|c| nm(Part::W.phi_index(&sz, c)),
                );
            }
            (Err(e), true) => no_cg.push(format!("point {k}: {e}")),
            (Err(e), false) => t.fail(
                k,
                kind,
                "C_g",
                format!("graspc's tangent failed ({e}) where CasADi's cond(Φ_d*) < 1e14"),
            ),
            (Ok((_, rcond)), true) => {
                if kind == "solved equilibrium" || *rcond > 1e-10 {
                    t.fail(k, kind, "C_g", format!("CasADi found Φ_d* singular (cond ≥ 1e14) where graspc's rcond = {rcond:.3e}"))
                } else {
                    no_cg.push(format!(
                        "point {k}: CasADi cond ≥ 1e14, graspc rcond {rcond:.1e}"
                    ));
                }
            }
        }
    }

    eprintln!(
        "model {name}: {} points ({n_random} random incl. the initial state, {} solved equilibria), seed {seed:#x}; \
         C_g compared at {n_cg} (smallest rcond of the scaled Φ_d* {worst_rcond:.2e}){}; \
         largest CasADi |E_r|/scale_r at graspc's equilibria {worst_eq:.2e}{}",
        points.len(),
        points.len() - n_random,
        if no_cg.is_empty() {
            String::new()
        } else {
            format!(", singular on both sides at {}: {:?}", no_cg.len(), no_cg)
        },
        if compiled_blocks(name, &points[0].phi, &points[0].chart).is_none() {
            "; NOTE: no compiled block functions listed for this model (compiled_blocks!), blocks checked via the interpreter only"
        } else {
            ""
        }
    );
    t.max.insert(
        "CasADi |E|/scale at equilibria (abs.)".to_string(),
        (worst_eq, String::new()),
    );
    t
}

/// Soft synergies and locked joints, through the interpreter, on hands the test writes:
/// the planar pinch (tests/common/pinch.rs: prismatic fingers) with a soft synergy, with
/// a locked joint and with both, and the shipped 2-RRR gripper's files with soft
/// synergies (one stiffness per synergy) and with two locked joints (revolute fingers
/// under preload, where the rows' geometry is nonlinear). CasADi's side reads
/// `[synergy] stiffness` and `[hand] locked` and builds the rows from the equations on
/// its own; the comparison and its tolerances are the compiled models'.
#[test]
fn soft_synergies_and_locked_joints_agree_with_casadi() {
    let py = casadi_python();
    let root = target_dir().join("casadi-check").join("hands");
    let mut dirs = Vec::new();
    for (name, hand, syn) in [
        ("pinch_soft", "", "stiffness = 5.0"),
        ("pinch_locked", r#"locked = ["right"]"#, ""),
        (
            "pinch_soft_locked",
            r#"locked = ["left"]"#,
            "stiffness = 5.0",
        ),
    ] {
        let d = root.join(name);
        let _ = std::fs::remove_dir_all(&d);
        dirs.push((name, pinch::pinch(&d, hand, syn)));
    }
    let rrr = model_dir("rrr2d");
    let toml = std::fs::read_to_string(rrr.join("model.toml")).expect("rrr2d model.toml");
    for (name, from, to) in [
        (
            "rrr2d_soft",
            "names = [\"s1\", \"s2\", \"s3\"]",
            "names = [\"s1\", \"s2\", \"s3\"]\nstiffness = [400.0, 800.0, 1500.0]",
        ),
        (
            "rrr2d_locked",
            "[hand]",
            "[hand]\nlocked = [\"f1_j2\", \"f2_j3\"]",
        ),
    ] {
        assert!(toml.contains(from), "rrr2d's model.toml has `{from}`");
        let d = root.join(name);
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).expect("dir");
        std::fs::copy(rrr.join("rrr2d.urdf"), d.join("rrr2d.urdf")).expect("urdf");
        std::fs::write(d.join("model.toml"), toml.replacen(from, to, 1)).expect("write");
        dirs.push((name, d));
    }
    let mut total = 0;
    let mut msg = String::new();
    for (name, d) in &dirs {
        let t = check_target(&py, name, Target::Interpreted(d));
        for (q, (rel, at)) in &t.max {
            eprintln!("  {name:<18} {q:<40} {rel:>10.3e}   {at}");
        }
        total += t.n_failures();
        for f in &t.failures {
            let _ = writeln!(
                msg,
                "  model {name} point {} ({}): {} {}: graspc {:.17e}, CasADi {:.17e} (rel. diff {:.3e})",
                f.point, f.kind, f.quantity, f.entry, f.ours, f.casadi, f.rel
            );
        }
    }
    assert_eq!(total, 0, "graspc disagrees with CasADi:\n{msg}");
}

#[test]
fn generated_code_agrees_with_casadi() {
    let start = std::time::Instant::now();
    let py = casadi_python();
    eprintln!("CasADi python: {}", py.display());
    assert!(!graspc::compiled::MODELS.is_empty(), "no compiled models");

    let mut tallies = Vec::new();
    for name in graspc::compiled::MODELS {
        let t0 = std::time::Instant::now();
        let t = check_model(&py, name);
        eprintln!(
            "model {name}: checked in {:.1} s",
            t0.elapsed().as_secs_f64()
        );
        tallies.push(t);
    }

    // CasADi's C code (an artefact for the benchmarks)
    let gen_dir = target_dir().join("casadi-gen");
    for name in graspc::compiled::MODELS {
        let c_file = gen_dir.join(format!("{name}.c"));
        let _ = std::fs::remove_file(&c_file);
        let dir = model_dir(name);
        run_casadi(
            &py,
            &[
                "gen-c",
                "--model",
                dir.to_str().expect("utf-8"),
                "--out-dir",
                gen_dir.to_str().expect("utf-8"),
            ],
        );
        let len = std::fs::metadata(&c_file)
            .unwrap_or_else(|e| {
                panic!(
                    "model {name}: CasADi gen-c did not write {}: {e}",
                    c_file.display()
                )
            })
            .len();
        assert!(len > 0, "model {name}: {} is empty", c_file.display());
        eprintln!(
            "model {name}: CasADi C code {} ({len} bytes)",
            c_file.display()
        );
    }

    let mut report = String::new();
    let _ = writeln!(
        report,
        "largest relative difference graspc vs CasADi (tolerance {RTOL:e}):"
    );
    for t in &tallies {
        for (q, (rel, at)) in &t.max {
            let _ = writeln!(
                report,
                "  {:<10} {:<40} {:>10.3e}   {}",
                t.model, q, rel, at
            );
        }
    }
    eprintln!("{report}");
    eprintln!(
        "CasADi cross-check took {:.1} s",
        start.elapsed().as_secs_f64()
    );

    let total: usize = tallies.iter().map(Tally::n_failures).sum();
    if total > 0 {
        let mut msg = format!("graspc disagrees with CasADi: {total} mismatching entries\n");
        for t in &tallies {
            if t.n_failures() == 0 {
                continue;
            }
            let counts: Vec<String> = t.counts.iter().map(|(q, n)| format!("{q}: {n}")).collect();
            let _ = writeln!(
                msg,
                "model {}: {} mismatches ({}); the first of each quantity:",
                t.model,
                t.n_failures(),
                counts.join(", ")
            );
            for f in &t.failures {
                let _ = writeln!(
                    msg,
                    "  model {} point {} ({}): {} {}: graspc {:.17e}, CasADi {:.17e} (rel. diff {:.3e})",
                    t.model, f.point, f.kind, f.quantity, f.entry, f.ours, f.casadi, f.rel
                );
            }
        }
        msg.push_str(&report);
        panic!("{msg}");
    }
}
