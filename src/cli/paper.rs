//! `graspc paper`: the paper's Sec. VI planar experiments on the bundled 2-RRR gripper
//! (`models/rrr2d`), each figure beside the value the paper prints (docs/design.md).
//!
//! # Tolerances
//!
//! Every tolerance is derived, and each row states its source:
//!
//! - **Printing.** The paper prints two decimals (trailing zeros dropped: "3.7", "−100",
//!   "0") and truncates: (43) prints 0.16 for C13 = 1/6 and (47) prints 0.01 for
//!   C33 = 0.01508. A printed figure p therefore stands for a value within one unit of
//!   its last digit, [`PRINT`] = 0.01, of p (on the side away from zero when truncated;
//!   we do not rely on the side, so a rounded figure is covered too).
//! - **Propagation.** The only printed input that is not a stated design value is the
//!   Fig. 3 σ of (44) (k_q = 300 and 350, the bounds, L and k_c are stated exactly). It
//!   is perturbed within its printing interval, σ(44) ± [`PRINT`], and every experiment
//!   that depends on it (the Fig. 3 state, the target (45), and the regulations towards
//!   it) is re-solved at the 8 corners of that box; the spread of an output is
//!   max over corners |y(corner) − y(printed σ)|. The VI-B cross-check at the paper's
//!   σ of (49) perturbs that σ the same way.
//! - A row comparing with a printed figure passes when |graspc − paper| ≤ spread +
//!   [`PRINT`]. The difference is always absolute (the column says so) and the relative
//!   difference is shown beside it wherever the paper's figure is not 0, so no absolute
//!   allowance hides a large relative error.
//! - **Recoveries** (k_q = 350 recovered in VI-A and with eq. (52)): the paper states
//!   them as exact ("the correct joint stiffness values"), so they are checked at its
//!   printing unit. A bound from the outer loop's stopping test through ∂C/∂k_q does not
//!   exist here: on this symmetric gripper ∂vec C/∂k_q is rank-deficient at the unloaded
//!   state (six k_q, at most four independent entries of C), so C alone does not pin k_q.
//!   Bounds without a paper figure are the outer loop's own tests (`tol`, `config_tol`).
//! - **What σ alone misses**: (48) − (45), printed difference against graspc's, within
//!   two printing units plus the spread; this is the row that tells whether the
//!   regulation reached the target or a compromise, which (48) alone cannot (it differs
//!   from (45) by less than its tolerance).
//!
//! Rows that differ beyond their tolerance for a reason this module establishes
//! numerically (VI-B: the paper's (48)/(49) is not an optimum of this model) are marked
//! [`Status::ExpectedToDiffer`] with that reason; every other failure is a
//! [`Status::Fail`] and makes `graspc paper` exit non-zero.

use graspc_runtime::regulate::{ConfigEntry, ConfigTarget, OuterStop, RegulateOptions, Vary};
use graspc_runtime::{Chart, GraspModel, InnerOptions, Point};
use nalgebra::{DMatrix, OVector};
use serde::Serialize;

use graspc::api::{self, Inputs};
use graspc::compiled::Rrr2d;
use graspc::errors::Error;
use graspc::schema::EXIT_NUMERICAL;

type M = Rrr2d;
type VecD = OVector<f64, <M as GraspModel>::D>;
type VecI = OVector<f64, <M as GraspModel>::I>;

/// One unit of the last digit the paper prints (it prints two decimals and truncates).
pub const PRINT: f64 = 0.01;

/// The paper's σ of the Fig. 3 target, (44).
pub const SIGMA_44: [f64; 3] = [-0.76, 0.21, 0.54];
/// The paper's σ of the VI-B result, (49).
pub const SIGMA_49: [f64; 3] = [-0.42, -0.19, 0.78];
/// The paper's VI-C result (50), finger 1: f_c (f3 with the sign corrected, see the
/// footnote of the table), τ, q, σ.
pub const F_50: [f64; 4] = [0.98, 0.0, -0.98, 0.0];
/// τ of (50).
pub const TAU_50: [f64; 3] = [-87.02, -75.82, -26.85];
/// q of (50).
pub const Q_50: [f64; 3] = [-0.23, 0.09, 0.71];
/// σ of (50).
pub const S_50: [f64; 3] = [-0.56, -0.11, 0.64];

/// How a row came out.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Status {
    /// Within its tolerance.
    Pass,
    /// Outside its tolerance, for no reason established here: a failure.
    Fail,
    /// Outside its tolerance for the reason given in the row's note (a documented
    /// discrepancy with the paper, established by the analysis printed with the table).
    ExpectedToDiffer,
}

/// What the difference column holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum DiffKind {
    /// |graspc − paper|.
    Absolute,
    /// No paper figure: graspc's value itself, checked against a bound.
    Value,
}

/// One row of the table (in JSON, a field that is `None` — no paper figure, or a value
/// that is not a number, which the text table shows as NaN — is left out).
#[derive(Debug, Clone, Serialize)]
pub struct Row {
    /// Experiment (paper section / equation).
    pub experiment: String,
    /// Quantity.
    pub quantity: String,
    /// The paper's value (None where the row checks a bound, not a printed figure).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub paper: Option<f64>,
    /// graspc's value (None if it is not a number).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub graspc: Option<f64>,
    /// The difference (see `difference_kind`); None if not a number.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub difference: Option<f64>,
    /// What `difference` is.
    pub difference_kind: DiffKind,
    /// |graspc − paper| / |paper| where the paper's figure is not 0.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub relative_difference: Option<f64>,
    /// The allowed |difference| (or the bound on the value); None if it could not be
    /// derived (the row then fails).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tolerance: Option<f64>,
    /// Whether the value must be at most (`true`) or, for `Value` rows, at least the bound.
    pub at_most: bool,
    /// Where the tolerance comes from.
    pub tolerance_source: String,
    /// The outcome.
    pub status: Status,
    /// `status != Fail`.
    pub pass: bool,
    /// Why the row is expected to differ (for `ExpectedToDiffer`, or a row that was
    /// expected to differ and agrees).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
}

/// One exact solution of VI-C (C_g = (45) with k_q and σ free), finger 1 values.
#[derive(Debug, Clone, Serialize)]
pub struct Solution {
    /// How it was found.
    pub found_by: String,
    /// Relative compliance residual ‖C_des − C_g‖_F / ‖C_des‖_F.
    pub residual: f64,
    /// q of finger 1, rad, relative to q0.
    pub q: [f64; 3],
    /// σ, rad.
    pub sigma: [f64; 3],
    /// Contact forces [f1x, f1y, f2x, f2y], N.
    pub f: [f64; 4],
    /// τ of finger 1, N·mm.
    pub tau: [f64; 3],
    /// k_q, N·mm/rad.
    pub kq: [f64; 6],
    /// max over (f, τ, q, σ) of |x − x(50)| / tolerance, with the derived tolerance of
    /// that entry's row "(50) vs (52) towards (50)": ≤ 1 means this solution agrees with
    /// (50) within the paper's precision.
    pub distance_to_50: f64,
}

/// What VI-B did, in graspc and (as far as it can be tested) in the paper.
#[derive(Debug, Clone, Serialize)]
pub struct ViB {
    /// graspc's σ-only result from σ = 0: stop reason.
    #[serde(serialize_with = "graspc::stop::as_name")]
    pub stop_reason: OuterStop,
    /// Its relative compliance residual.
    pub residual: f64,
    /// Its σ.
    pub sigma: [f64; 3],
    /// Relative compliance residual at the paper's σ of (49) (k_q = 300).
    pub residual_at_paper_sigma: f64,
    /// The σ-only regulation started from the paper's σ of (49): stop reason.
    #[serde(serialize_with = "graspc::stop::as_name")]
    pub from_paper_sigma_stop: OuterStop,
    /// Its outer iterations.
    pub from_paper_sigma_iterations: usize,
    /// Its σ.
    pub from_paper_sigma_sigma: [f64; 3],
    /// Its residual.
    pub from_paper_sigma_residual: f64,
    /// |σ(from (49)) − σ(from 0)|∞: 0 when both starts end at the same optimum.
    pub same_optimum_distance: f64,
    /// The conclusion in words.
    pub verdict: String,
}

/// All rows and the overall verdict.
#[derive(Debug, Clone, Serialize)]
pub struct Report {
    /// Rows.
    pub rows: Vec<Row>,
    /// VI-B: which optimum the paper's (48)/(49) is.
    pub vi_b: ViB,
    /// VI-C: the distinct exact solutions found (multi-start and eq. (52) towards (50)).
    pub vi_c_solutions: Vec<Solution>,
    /// Index into `vi_c_solutions` of the one nearest to (50).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub vi_c_nearest_to_50: Option<usize>,
    /// Footnotes of the table.
    pub footnotes: Vec<String>,
    /// Whether no row failed (rows expected to differ do not count as failures).
    pub pass: bool,
}

/// C_g flattened as [(1,1), (2,2), (3,3), (1,2), (1,3), (2,3)].
pub fn flatten(c: &DMatrix<f64>) -> [f64; 6] {
    [
        c[(0, 0)],
        c[(1, 1)],
        c[(2, 2)],
        c[(0, 1)],
        c[(0, 2)],
        c[(1, 2)],
    ]
}

const FLAT: [&str; 6] = ["C11", "C22", "C33", "C12", "C13", "C23"];

struct Eq {
    phi_d: VecD,
    phi_i: VecI,
    c: DMatrix<f64>,
}

fn phi_i_with(kq: &[f64], sigma: &[f64]) -> VecI {
    let m = Rrr2d;
    let d = m.dims();
    let [_, k0, s0] = d.i_offsets();
    let mut p = VecI::zeros();
    p.as_mut_slice()[k0..s0].copy_from_slice(kq);
    p.as_mut_slice()[s0..].copy_from_slice(sigma);
    p
}

fn solve(phi_d: &mut VecD, phi_i: &VecI) -> Result<Eq, Error> {
    let m = Rrr2d;
    let mut point = Point::new(Chart::default(), *phi_d, *phi_i);
    let rep = graspc_runtime::solve_equilibrium(&m, &mut point, &InnerOptions::default())?;
    *phi_d = point.phi_d;
    if !rep.converged() {
        return Err(Error::NoEquilibrium {
            reason: graspc::stop::Stop(rep.stop).to_string(),
            detail: graspc::stop::inner_stop_detail(rep.stop),
            groups: api::residual_groups(&m, &point),
            best: None,
        });
    }
    let (c, _) = api::compliance_at(&m, &point)?;
    Ok(Eq {
        phi_d: *phi_d,
        phi_i: *phi_i,
        c,
    })
}

/// The equilibrium for k_q and σ, by continuation in σ from the initial state.
fn equilibrium(kq: &[f64], sigma: &[f64; 3]) -> Result<Eq, Error> {
    let m = Rrr2d;
    let mut phi_d = VecD::zeros();
    m.initial_phi_d(&mut phi_d);
    let mut last = solve(&mut phi_d, &phi_i_with(kq, &[0.0; 3]))?;
    for step in 1..=4 {
        let s: Vec<f64> = sigma.iter().map(|x| x * f64::from(step) / 4.0).collect();
        last = solve(&mut phi_d, &phi_i_with(kq, &s))?;
    }
    Ok(last)
}

/// The Fig. 3 target: the equilibrium for the paper's printed independent variables,
/// k_q = 350, w = 0 and σ = [−0.76, 0.21, 0.54] (the σ the paper gives for it; u and f
/// are outputs, which the paper prints rounded: u ≈ [0, 100, 0], f ≈ [1, 0, −1, 0]).
/// Reached by continuation in σ from the initial state.
pub fn fig3_state() -> Result<(VecD, VecI, DMatrix<f64>), Error> {
    let e = equilibrium(&[350.0; 6], &SIGMA_44)?;
    Ok((e.phi_d, e.phi_i, e.c))
}

/// The regulated state of Sec. VI-B (`Vary::Sigma`, the paper's Fig. 4) or VI-C
/// (`Vary::Both`, Fig. 5): Algorithm 1 from the start towards the Fig. 3 compliance (45),
/// with the paper's W_c; φ_d and φ_i of the answer.
#[cfg(test)]
pub fn regulated_state(vary: Vary) -> Result<(Vec<f64>, Vec<f64>), Error> {
    let (_, _, target) = fig3_state()?;
    let r = regulate(&target, vary, None)?;
    Ok((r.phi_d.as_slice().to_vec(), r.phi_i.as_slice().to_vec()))
}

/// The paper's W_c: the identity over vec(C) (eq. 42 gives no other weighting, and it is
/// the one that reproduces (47)–(49); the CLI's default scales the rotational entries by
/// the model's length instead, which changes the compromise for unreachable targets).
pub fn paper_options() -> RegulateOptions {
    RegulateOptions {
        compliance_weights: Some(vec![1.0; 9]),
        ..RegulateOptions::default()
    }
}

type Rep = graspc_runtime::regulate::RegulateReport;

/// Algorithm 1 from the initial state (σ = 0, k_q = 300).
fn regulate(
    target: &DMatrix<f64>,
    vary: Vary,
    config: Option<&ConfigTarget>,
) -> Result<Rep, Error> {
    let m = Rrr2d;
    let (_, rep) = graspc::regulation::regulate(
        &m,
        api::Evaluation::Compiled,
        &graspc::target::Target::full(target.clone()),
        vary,
        &Inputs::default(),
        config,
        &paper_options(),
    )?;
    Ok(rep)
}

/// The regulations of Sec. VI that `graspc paper` runs from the start (σ = 0,
/// k_q = 300, the paper's W_c), each with its whole output (history included): a file
/// stem for its convergence plot, a title, the output. VI-A towards (46) and towards
/// (45) (k_q only), VI-B (σ only), VI-C (k_q and σ), and VI-C with eq. (52) steering
/// towards the Fig. 3 configuration.
pub fn regulations()
-> Result<Vec<(&'static str, String, graspc::regulation::RegulateOutput)>, Error> {
    let d = Rrr2d.dims();
    let [_, f0, _, q0, _] = d.d_offsets();
    let e46 = equilibrium(&[350.0; 6], &[0.0; 3])?;
    let fig3 = equilibrium(&[350.0; 6], &SIGMA_44)?;
    let ct = config_target(
        &fig3.phi_d.as_slice()[q0..q0 + d.n_q],
        &fig3.phi_d.as_slice()[f0..f0 + d.n_c],
    );
    type Run<'a> = (
        &'static str,
        &'static str,
        &'a DMatrix<f64>,
        Vary,
        Option<&'a ConfigTarget>,
    );
    let runs: [Run<'_>; 5] = [
        (
            "convergence_vi_a_kq_to_46",
            "Sec. VI-A: k_q towards (46)",
            &e46.c,
            Vary::Kq,
            None,
        ),
        (
            "convergence_vi_a_kq_to_45",
            "Sec. VI-A: k_q towards (45)",
            &fig3.c,
            Vary::Kq,
            None,
        ),
        (
            "convergence_vi_b_sigma_to_45",
            "Sec. VI-B: σ towards (45)",
            &fig3.c,
            Vary::Sigma,
            None,
        ),
        (
            "convergence_vi_c_kq_sigma_to_45",
            "Sec. VI-C: k_q and σ towards (45)",
            &fig3.c,
            Vary::Both,
            None,
        ),
        (
            "convergence_vi_c_eq52_to_fig3",
            "Sec. VI-C, eq. (52): k_q and σ towards (45) and the Fig. 3 q, f",
            &fig3.c,
            Vary::Both,
            Some(&ct),
        ),
    ];
    let mut out = Vec::new();
    for (stem, what, target, vary, config) in runs {
        let (o, _) = graspc::regulation::regulate(
            &Rrr2d,
            api::Evaluation::Compiled,
            &graspc::target::Target::full(target.clone()),
            vary,
            &Inputs::default(),
            config,
            &paper_options(),
        )?;
        let title = format!(
            "rrr2d, {what}\n{}, {} outer iterations (the paper's W_c = I)",
            o.stop, o.outer_iterations
        );
        out.push((stem, title, o));
    }
    Ok(out)
}

/// Algorithm 1 from the equilibrium at (k_q, σ).
fn regulate_from(
    kq: &[f64],
    sigma: &[f64; 3],
    target: &DMatrix<f64>,
    vary: Vary,
) -> Result<Rep, Error> {
    let m = Rrr2d;
    let e = equilibrium(kq, sigma)?;
    Ok(graspc_runtime::regulate::regulate(
        &m,
        &Point::new(Chart::NONE, e.phi_d, e.phi_i),
        target,
        vary,
        None,
        &paper_options(),
    )?)
}

/// φ_des = [q_des, f_des] of eq. (52), all weights 1.
fn config_target(q: &[f64], f: &[f64]) -> ConfigTarget {
    let d = Rrr2d.dims();
    let [_, f0, _, q0, _] = d.d_offsets();
    let mut entries = Vec::new();
    for (i, x) in q.iter().enumerate() {
        entries.push(ConfigEntry {
            index: q0 + i,
            desired: *x,
            weight: 1.0,
        });
    }
    for (i, x) in f.iter().enumerate() {
        entries.push(ConfigEntry {
            index: f0 + i,
            desired: *x,
            weight: 1.0,
        });
    }
    ConfigTarget { entries }
}

/// All six q of a symmetric state from finger 1's: finger 2 mirrors finger 1 (S pairs
/// joint j with joint 3 + j with opposite signs).
fn mirrored(q1: &[f64; 3]) -> [f64; 6] {
    [q1[0], q1[1], q1[2], -q1[0], -q1[1], -q1[2]]
}

/// The outputs of every experiment that depends on the printed σ of (44), in a fixed
/// order, so that runs at the corners of its printing box line up.
#[derive(Default)]
struct Outputs {
    keys: Vec<String>,
    vals: Vec<f64>,
}

impl Outputs {
    fn push(&mut self, key: String, v: f64) {
        self.keys.push(key);
        self.vals.push(v);
    }
    fn get(&self, key: &str) -> f64 {
        self.keys
            .iter()
            .position(|k| k == key)
            .map_or(f64::NAN, |i| self.vals[i])
    }
}

fn push_state(o: &mut Outputs, tag: &str, pd: &[f64], pi: &[f64]) {
    let d = Rrr2d.dims();
    let [_, f0, t0, q0, _] = d.d_offsets();
    let [_, _, s0] = d.i_offsets();
    for i in 0..4 {
        o.push(format!("{tag}.f{}", i + 1), pd[f0 + i]);
    }
    for i in 0..3 {
        o.push(format!("{tag}.tau{}", i + 1), pd[t0 + i]);
    }
    for i in 0..3 {
        o.push(format!("{tag}.q{}", i + 1), pd[q0 + i]);
    }
    for i in 0..3 {
        o.push(format!("{tag}.sigma{}", i + 1), pi[s0 + i]);
    }
}

fn push_c(o: &mut Outputs, tag: &str, c: &DMatrix<f64>) {
    for (i, x) in flatten(c).iter().enumerate() {
        o.push(format!("{tag}.{}", FLAT[i]), *x);
    }
}

/// 1 when the rrr2d state is a valid grasp (docs/design.md, "Physical validity": both
/// contacts push, inside μ = 0.5, stable equilibrium), 0 otherwise or when it cannot be
/// checked.
fn valid01(pd: &[f64], pi: &[f64]) -> f64 {
    let m = Rrr2d;
    let pd = VecD::from_column_slice(pd);
    let pi = VecI::from_column_slice(pi);
    let point = Point::new(Chart::NONE, pd, pi);
    api::physics(&m, &point).map_or(0.0, |p| f64::from(u8::from(p.valid)))
}

/// Source of the validity rows.
const VALID_SRC: &str =
    "physical validity (docs/design.md): both contacts push, inside μ = 0.5, stable";

/// Every σ(44)-dependent experiment, run for the Fig. 3 σ `s44`.
fn dependent(s44: &[f64; 3]) -> Result<Outputs, Error> {
    let d = Rrr2d.dims();
    let [_, k0, _] = d.i_offsets();
    let mut o = Outputs::default();
    let fig3 = equilibrium(&[350.0; 6], s44)?;
    push_c(&mut o, "45", &fig3.c);
    push_state(&mut o, "fig3", fig3.phi_d.as_slice(), fig3.phi_i.as_slice());
    o.push("fig3.u_y".into(), fig3.phi_d[1]);
    o.push(
        "fig3.valid".into(),
        valid01(fig3.phi_d.as_slice(), fig3.phi_i.as_slice()),
    );
    // VI-A unreachable: (47)
    let r = regulate(&fig3.c, Vary::Kq, None)?;
    o.push(
        "47.valid".into(),
        valid01(r.phi_d.as_slice(), r.phi_i.as_slice()),
    );
    push_c(&mut o, "47", &r.compliance);
    for k in 0..6 {
        o.push(format!("47.kq{}", k + 1), r.phi_i[k0 + k]);
    }
    // VI-B: (48), (49)
    let r = regulate(&fig3.c, Vary::Sigma, None)?;
    push_c(&mut o, "48", &r.compliance);
    push_c(&mut o, "48gap", &(&r.compliance - &fig3.c));
    push_state(&mut o, "49", r.phi_d.as_slice(), r.phi_i.as_slice());
    o.push(
        "49.valid".into(),
        valid01(r.phi_d.as_slice(), r.phi_i.as_slice()),
    );
    // VI-C with eq. (52) towards the configuration of (50)
    let ct = config_target(&mirrored(&Q_50), &F_50);
    let r = regulate(&fig3.c, Vary::Both, Some(&ct))?;
    o.push(
        "52to50.valid".into(),
        valid01(r.phi_d.as_slice(), r.phi_i.as_slice()),
    );
    push_state(&mut o, "52to50", r.phi_d.as_slice(), r.phi_i.as_slice());
    o.push("52to50.residual".into(), r.compliance_residual_raw);
    Ok(o)
}

/// The 8 corners of the box `p` ± [`PRINT`].
fn corners(p: &[f64; 3]) -> Vec<[f64; 3]> {
    (0..8)
        .map(|k| {
            let mut c = *p;
            for (i, x) in c.iter_mut().enumerate() {
                *x += if k >> i & 1 == 1 { PRINT } else { -PRINT };
            }
            c
        })
        .collect()
}

/// max over the corners of |y(corner) − y(nominal)| per output (NaN where a corner run
/// failed: the tolerance is then not derivable).
fn spreads(
    nominal: &Outputs,
    at: impl Fn(&[f64; 3]) -> Result<Outputs, Error>,
    p: &[f64; 3],
) -> Vec<f64> {
    let mut s = vec![0.0_f64; nominal.vals.len()];
    for c in corners(p) {
        match at(&c) {
            Ok(o) if o.vals.len() == s.len() => {
                for (i, v) in o.vals.iter().enumerate() {
                    let d = (v - nominal.vals[i]).abs();
                    s[i] = if d.is_nan() { f64::NAN } else { s[i].max(d) };
                }
            }
            _ => s.iter_mut().for_each(|x| *x = f64::NAN),
        }
    }
    s
}

struct Table(Vec<Row>);

impl Table {
    /// A row comparing graspc with a printed figure, |graspc − paper| ≤ tol.
    fn cmp(&mut self, exp: &str, q: &str, paper: f64, ours: f64, tol: f64, src: String) {
        let d = (ours - paper).abs();
        let ok = d <= tol && tol.is_finite();
        self.push(Row {
            experiment: exp.into(),
            quantity: q.into(),
            paper: Some(paper),
            graspc: finite(ours),
            difference: finite(d),
            difference_kind: DiffKind::Absolute,
            relative_difference: if paper != 0.0 {
                finite(d / paper.abs())
            } else {
                None
            },
            tolerance: finite(tol),
            at_most: true,
            tolerance_source: src,
            status: if ok { Status::Pass } else { Status::Fail },
            pass: ok,
            note: None,
        });
    }
    /// A row checking graspc's value against a bound (no paper figure).
    fn bound(&mut self, exp: &str, q: &str, ours: f64, bound: f64, at_most: bool, src: &str) {
        let ok = if at_most {
            ours <= bound
        } else {
            ours >= bound
        };
        self.push(Row {
            experiment: exp.into(),
            quantity: q.into(),
            paper: None,
            graspc: finite(ours),
            difference: finite(ours),
            difference_kind: DiffKind::Value,
            relative_difference: None,
            tolerance: Some(bound),
            at_most,
            tolerance_source: src.into(),
            status: if ok { Status::Pass } else { Status::Fail },
            pass: ok,
            note: None,
        });
    }
    fn push(&mut self, mut r: Row) {
        if r.graspc.is_none() {
            r.status = Status::Fail;
            r.pass = false;
        }
        self.0.push(r);
    }
    /// Marks the rows of experiment `exp` as expected to differ for `why`: a row that
    /// fails with a number and a derived tolerance becomes `ExpectedToDiffer`; a passing
    /// one keeps `Pass` and the note; a NaN or an underivable tolerance stays `Fail`.
    fn expect_differ(&mut self, exp: &str, why: &str) {
        for r in self.0.iter_mut().filter(|r| r.experiment == exp) {
            r.note = Some(why.to_string());
            if r.status == Status::Fail && r.graspc.is_some() && r.tolerance.is_some() {
                r.status = Status::ExpectedToDiffer;
                r.pass = true;
            }
        }
    }
}

fn finite(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}

fn arr3(v: &[f64]) -> [f64; 3] {
    [v[0], v[1], v[2]]
}

fn solution(found_by: String, r: &Rep, tol: &[f64]) -> Solution {
    let d = Rrr2d.dims();
    let [_, f0, t0, q0, _] = d.d_offsets();
    let [_, k0, s0] = d.i_offsets();
    let pd = r.phi_d.as_slice();
    let pi = r.phi_i.as_slice();
    let f = [pd[f0], pd[f0 + 1], pd[f0 + 2], pd[f0 + 3]];
    let tau = arr3(&pd[t0..]);
    let q = arr3(&pd[q0..]);
    let sigma = arr3(&pi[s0..]);
    let mut kq = [0.0; 6];
    kq.copy_from_slice(&pi[k0..k0 + 6]);
    let dist = f
        .iter()
        .zip(&F_50)
        .chain(tau.iter().zip(&TAU_50))
        .chain(q.iter().zip(&Q_50))
        .chain(sigma.iter().zip(&S_50))
        .zip(tol)
        .map(|((a, b), t)| (a - b).abs() / t)
        .fold(0.0_f64, f64::max);
    Solution {
        found_by,
        residual: r.compliance_residual_raw,
        q,
        sigma,
        f,
        tau,
        kq,
        distance_to_50: dist,
    }
}

/// The VI-C multi-start: regulate over k_q and σ from every start of a grid in σ and
/// k_q; the converged, distinct end states (|Δq|∞ or |Δσ|∞ > 1e-3 rad) are the
/// solutions found.
fn enumerate_vi_c(target: &DMatrix<f64>, tol: &[f64]) -> Vec<Solution> {
    let mut out: Vec<Solution> = Vec::new();
    let mut add = |s: Solution| {
        let distinct = out.iter().all(|o| {
            let dq = o.q.iter().zip(&s.q).map(|(a, b)| (a - b).abs());
            let ds = o.sigma.iter().zip(&s.sigma).map(|(a, b)| (a - b).abs());
            dq.chain(ds).fold(0.0_f64, f64::max) > 1e-3
        });
        if distinct {
            out.push(s);
        }
    };
    if let Ok(r) = regulate(target, Vary::Both, None)
        && r.converged()
    {
        add(solution(
            "start σ = 0, k_q = 300 (the table's run)".into(),
            &r,
            tol,
        ));
    }
    for kq in [250.0, 350.0] {
        for s1 in [-0.6, -0.3, 0.0] {
            for s2 in [-0.2, 0.0, 0.2] {
                for s3 in [0.0, 0.3, 0.6] {
                    let s = [s1, s2, s3];
                    if let Ok(r) = regulate_from(&[kq; 6], &s, target, Vary::Both)
                        && r.converged()
                    {
                        add(solution(
                            format!("start σ = [{s1}, {s2}, {s3}], k_q = {kq}"),
                            &r,
                            tol,
                        ));
                    }
                }
            }
        }
    }
    out
}

fn fmt_src_printed(spread: Option<f64>, what: &str) -> String {
    match spread {
        None => format!("printing ±{PRINT}; inputs exact"),
        Some(x) if x.is_nan() => {
            format!("printing ±{PRINT} + {what}: a corner run failed, not derivable")
        }
        Some(x) => format!("printing ±{PRINT} + {x:.2e} from {what}"),
    }
}

/// Run every experiment.
pub fn run() -> Result<Report, Error> {
    let m = Rrr2d;
    let d = m.dims();
    let [_, k0, s0] = d.i_offsets();
    let opts = paper_options();
    let mut t = Table(Vec::new());

    // (43) and (46): exact inputs, so the tolerance is the printing interval alone
    let e0 = equilibrium(&[300.0; 6], &[0.0; 3])?;
    for (i, p) in [8.38, 6.31, 0.01, 0.0, 0.16, 0.0].iter().enumerate() {
        let src = fmt_src_printed(None, "");
        t.cmp(
            "(43) initial, k_q = 300",
            FLAT[i],
            *p,
            flatten(&e0.c)[i],
            PRINT,
            src,
        );
    }
    t.bound(
        "(43) initial, k_q = 300",
        "valid grasp (1 = yes)",
        valid01(e0.phi_d.as_slice(), e0.phi_i.as_slice()),
        1.0,
        false,
        VALID_SRC,
    );
    let e46 = equilibrium(&[350.0; 6], &[0.0; 3])?;
    for (i, p) in [7.19, 5.42, 0.01, 0.0, 0.14, 0.0].iter().enumerate() {
        let src = fmt_src_printed(None, "");
        t.cmp(
            "(46) VI-A target, k_q = 350",
            FLAT[i],
            *p,
            flatten(&e46.c)[i],
            PRINT,
            src,
        );
    }

    // VI-A reachable: k_q recovered within the outer loop's stopping test
    let r = regulate(&e46.c, Vary::Kq, None)?;
    t.bound(
        "VI-A reachable",
        "‖C_des − C_g‖/‖C_des‖",
        r.compliance_residual_raw,
        opts.tol,
        true,
        "the outer loop's convergence test (tol)",
    );
    let src = "the paper's \"correct joint stiffness\" at its printing unit".to_string();
    for k in 0..6 {
        t.cmp(
            "VI-A reachable",
            &format!("kq{} recovered", k + 1),
            350.0,
            r.phi_i[k0 + k],
            PRINT,
            src.clone(),
        );
    }

    // everything that depends on the printed σ of (44), with its spread over the corners
    let nom = dependent(&SIGMA_44)?;
    let sp = spreads(&nom, dependent, &SIGMA_44);
    let spread = |k: &str| {
        nom.keys
            .iter()
            .position(|x| x == k)
            .map_or(f64::NAN, |i| sp[i])
    };
    for (key, exp) in [
        ("fig3.valid", "(44) Fig. 3 state"),
        ("47.valid", "(47) VI-A reached"),
        ("49.valid", "(49) VI-B state"),
        ("52to50.valid", "VI-C, eq. (52) towards (50)"),
    ] {
        let v = nom.get(key);
        t.bound(exp, "valid grasp (1 = yes)", v, 1.0, false, VALID_SRC);
    }
    let corner = "σ(44) ± 0.01 (8 corners re-solved)";
    let mut cmp = |t: &mut Table, exp: &str, q: &str, key: &str, p: f64| {
        let s = spread(key);
        t.cmp(
            exp,
            q,
            p,
            nom.get(key),
            PRINT + s,
            fmt_src_printed(Some(s), corner),
        );
    };
    for (i, p) in [56.15, 3.64, 0.03, 0.0, 1.07, 0.0].iter().enumerate() {
        cmp(
            &mut t,
            "(45) Fig. 3 target",
            FLAT[i],
            &format!("45.{}", FLAT[i]),
            *p,
        );
    }
    cmp(&mut t, "(44) Fig. 3 state", "u_y", "fig3.u_y", 100.0);
    for (i, p) in [1.0, 0.0, -1.0, 0.0].iter().enumerate() {
        cmp(
            &mut t,
            "(44) Fig. 3 state",
            &format!("f{}", i + 1),
            &format!("fig3.f{}", i + 1),
            *p,
        );
    }
    for (i, p) in [-100.0, -77.03, -27.09].iter().enumerate() {
        cmp(
            &mut t,
            "(44) Fig. 3 state",
            &format!("tau{}", i + 1),
            &format!("fig3.tau{}", i + 1),
            *p,
        );
    }
    for (i, p) in [-0.48, 0.43, 0.62].iter().enumerate() {
        cmp(
            &mut t,
            "(44) Fig. 3 state",
            &format!("q{}", i + 1),
            &format!("fig3.q{}", i + 1),
            *p,
        );
    }
    for (k, b) in [200.0, 200.0, 400.0, 200.0, 200.0, 400.0]
        .iter()
        .enumerate()
    {
        cmp(
            &mut t,
            "VI-A unreachable",
            &format!("kq{}", k + 1),
            &format!("47.kq{}", k + 1),
            *b,
        );
    }
    for (i, p) in [12.55, 6.31, 0.01, 0.0, 0.25, 0.0].iter().enumerate() {
        cmp(
            &mut t,
            "(47) VI-A reached",
            FLAT[i],
            &format!("47.{}", FLAT[i]),
            *p,
        );
    }
    for (i, p) in [56.16, 3.7, 0.03, 0.0, 1.09, 0.0].iter().enumerate() {
        cmp(
            &mut t,
            "(48) VI-B reached",
            FLAT[i],
            &format!("48.{}", FLAT[i]),
            *p,
        );
    }
    // what σ alone leaves of (45): the paper's (48) − (45) against graspc's; the
    // difference of two printed figures is known to ±2 units
    let (p48, p45) = (
        [56.16, 3.7, 0.03, 0.0, 1.09, 0.0],
        [56.15, 3.64, 0.03, 0.0, 1.07, 0.0],
    );
    for i in 0..6 {
        let key = format!("48gap.{}", FLAT[i]);
        let s = spread(&key);
        t.cmp(
            "(48) − (45): what σ alone misses",
            FLAT[i],
            ((p48[i] - p45[i]) / PRINT).round() * PRINT,
            nom.get(&key),
            2.0 * PRINT + s,
            format!(
                "printing of two figures ±{} + {s:.2e} from {corner}",
                2.0 * PRINT
            ),
        );
    }
    let state_rows = |t: &mut Table,
                      cmp: &mut dyn FnMut(&mut Table, &str, &str, &str, f64),
                      exp: &str,
                      tag: &str,
                      f: &[f64; 4],
                      tau: &[f64; 3],
                      q: &[f64; 3],
                      s: &[f64; 3]| {
        for (i, p) in f.iter().enumerate() {
            cmp(
                t,
                exp,
                &format!("f{}", i + 1),
                &format!("{tag}.f{}", i + 1),
                *p,
            );
        }
        for (i, p) in tau.iter().enumerate() {
            cmp(
                t,
                exp,
                &format!("tau{}", i + 1),
                &format!("{tag}.tau{}", i + 1),
                *p,
            );
        }
        for (i, p) in q.iter().enumerate() {
            cmp(
                t,
                exp,
                &format!("q{}", i + 1),
                &format!("{tag}.q{}", i + 1),
                *p,
            );
        }
        for (i, p) in s.iter().enumerate() {
            cmp(
                t,
                exp,
                &format!("sigma{}", i + 1),
                &format!("{tag}.sigma{}", i + 1),
                *p,
            );
        }
    };
    state_rows(
        &mut t,
        &mut cmp,
        "(49) VI-B state",
        "49",
        &[0.75, 0.0, -0.75, 0.0],
        &[-68.0, -60.41, -23.36],
        &[-0.20, 0.01, 0.86],
        &SIGMA_49,
    );

    // VI-B: is the paper's (48)/(49) graspc's optimum? Evaluate at, and regulate from,
    // the paper's printed σ of (49).
    let fig3 = equilibrium(&[350.0; 6], &SIGMA_44)?;
    let target = fig3.c.clone();
    let rb = regulate(&target, Vary::Sigma, None)?;
    let at49 = equilibrium(&[300.0; 6], &SIGMA_49)?;
    let res49 = (&target - &at49.c).norm() / target.norm();
    let from49 = regulate_from(&[300.0; 6], &SIGMA_49, &target, Vary::Sigma)?;
    let sig_b = arr3(&rb.phi_i.as_slice()[s0..]);
    let sig_f = arr3(&from49.phi_i.as_slice()[s0..]);
    let same = sig_b
        .iter()
        .zip(&sig_f)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0_f64, f64::max);
    let verdict = if same <= 1e-6 && res49 > 10.0 * rb.compliance_residual_raw {
        format!(
            "(48)/(49) is not an optimum of this model. At the paper's σ (49) the residual is {res49:.2e}, \
             {:.0}× that of graspc's optimum ({:.2e}), and the σ-only descent started there returns to \
             graspc's optimum (|Δσ|∞ = {same:.1e}): this model has no other optimum there. graspc's optimum \
             reaches (45) at every corner of σ(44)'s printing box (the (48) − (45) rows), whereas the paper \
             reports a compromise 0.06 off in C22; so the paper's run stopped before the optimum, or its \
             model (ADAMS, the literal eq. (29)) has the optimum elsewhere — the printed figures cannot tell \
             which.",
            res49 / rb.compliance_residual_raw,
            rb.compliance_residual_raw
        )
    } else if same > 1e-6 {
        format!(
            "from the paper's σ the σ-only descent ends at another optimum (|Δσ|∞ = {same:.2e} from graspc's, \
             residual {:.2e} vs {:.2e})",
            from49.compliance_residual_raw, rb.compliance_residual_raw
        )
    } else {
        format!(
            "the paper's σ is near graspc's optimum (residual {res49:.2e} vs {:.2e})",
            rb.compliance_residual_raw
        )
    };
    let vi_b = ViB {
        stop_reason: rb.stop,
        residual: rb.compliance_residual_raw,
        sigma: sig_b,
        residual_at_paper_sigma: res49,
        from_paper_sigma_stop: from49.stop,
        from_paper_sigma_iterations: from49.outer_iterations,
        from_paper_sigma_sigma: sig_f,
        from_paper_sigma_residual: from49.compliance_residual_raw,
        same_optimum_distance: same,
        verdict,
    };
    // (48) against C_g at the paper's own σ of (49): consistency of the paper's two
    // printed results in this model
    let n49 = {
        let mut o = Outputs::default();
        push_c(&mut o, "c", &at49.c);
        o
    };
    let at = |s: &[f64; 3]| -> Result<Outputs, Error> {
        let e = equilibrium(&[300.0; 6], s)?;
        let mut o = Outputs::default();
        push_c(&mut o, "c", &e.c);
        Ok(o)
    };
    let sp49 = spreads(&n49, at, &SIGMA_49);
    for (i, p) in [56.16, 3.7, 0.03, 0.0, 1.09, 0.0].iter().enumerate() {
        t.cmp(
            "(48) vs C_g at the paper's σ (49)",
            FLAT[i],
            *p,
            n49.vals[i],
            PRINT + sp49[i],
            fmt_src_printed(Some(sp49[i]), "σ(49) ± 0.01 (8 corners re-solved)"),
        );
    }
    if vi_b.residual_at_paper_sigma > 10.0 * vi_b.residual {
        let why = format!(
            "graspc's σ-only optimum reaches (45) to {:.1e}; the paper's (48)/(49) is not an optimum \
             of this model (VI-B note)",
            vi_b.residual
        );
        t.expect_differ("(48) − (45): what σ alone misses", &why);
    }

    // VI-C: both, (45) reached exactly; the solution family and (50)
    let r = regulate(&target, Vary::Both, None)?;
    t.bound(
        "VI-C both",
        "valid grasp (1 = yes)",
        valid01(r.phi_d.as_slice(), r.phi_i.as_slice()),
        1.0,
        false,
        VALID_SRC,
    );
    t.bound(
        "VI-C both",
        "‖C_des − C_g‖/‖C_des‖",
        r.compliance_residual_raw,
        opts.tol,
        true,
        "the outer loop's convergence test (tol)",
    );
    let tol50: Vec<f64> = [
        "f1", "f2", "f3", "f4", "tau1", "tau2", "tau3", "q1", "q2", "q3",
    ]
    .iter()
    .map(|k| k.to_string())
    .chain((1..=3).map(|i| format!("sigma{i}")))
    .map(|k| PRINT + spread(&format!("52to50.{k}")))
    .collect();
    let mut sols = enumerate_vi_c(&target, &tol50);
    let ct = config_target(&mirrored(&Q_50), &F_50);
    let r50 = regulate(&target, Vary::Both, Some(&ct))?;
    sols.push(solution(
        "eq. (52) with φ_des = [q, f] of (50)".into(),
        &r50,
        &tol50,
    ));
    let worst = (&r50.compliance - &target)
        .iter()
        .fold(0.0_f64, |a, x| a.max(x.abs()));
    t.bound(
        "(52) towards (50)",
        "max |C_g − C_des| entry",
        worst,
        PRINT,
        true,
        "(50) claims (45) reached: every entry within its printing unit",
    );
    state_rows(
        &mut t,
        &mut cmp,
        "(50) vs (52) towards (50)",
        "52to50",
        &F_50,
        &TAU_50,
        &Q_50,
        &S_50,
    );
    let nearest = sols
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.distance_to_50.total_cmp(&b.1.distance_to_50))
        .map(|(i, _)| i);

    // (52) with the Fig. 3 configuration: back to Fig. 3 and k_q = 350
    let ct = config_target(
        &fig3.phi_d.as_slice()[d.d_offsets()[3]..d.d_offsets()[3] + 6],
        &fig3.phi_d.as_slice()[d.d_offsets()[1]..d.d_offsets()[1] + 4],
    );
    let r = regulate(&target, Vary::Both, Some(&ct))?;
    t.bound(
        "(52) VI-C + configuration",
        "valid grasp (1 = yes)",
        valid01(r.phi_d.as_slice(), r.phi_i.as_slice()),
        1.0,
        false,
        VALID_SRC,
    );
    t.bound(
        "(52) VI-C + Fig. 3 configuration",
        "converged (config residual)",
        r.config_residual,
        opts.config_tol,
        true,
        "the outer loop's convergence test (config_tol)",
    );
    let q0 = d.d_offsets()[3];
    let dq = (0..6)
        .map(|k| (r.phi_d[q0 + k] - fig3.phi_d[q0 + k]).abs())
        .fold(0.0_f64, f64::max);
    t.bound(
        "(52) VI-C + Fig. 3 configuration",
        "‖q − q_Fig.3‖∞ (rad)",
        dq,
        opts.config_tol,
        true,
        "config_tol: each q term converges to it (weight 1)",
    );
    let src = "the paper's \"true configuration\" recovered, at its printing unit".to_string();
    for k in 0..6 {
        t.cmp(
            "(52) VI-C + Fig. 3 configuration",
            &format!("kq{}", k + 1),
            350.0,
            r.phi_i[k0 + k],
            PRINT,
            src.clone(),
        );
    }

    let footnotes = vec![
        "(49) and (50) print f_c = [0.75, 0, 0.75, 0] and [0.98, 0, 0.98, 0]: the third entry's sign is a \
         slip (the fingers push the ball from opposite sides, f3 = −f1, as in (44)'s [1, 0, −1, 0]); the \
         paper column shows the corrected −0.75 and −0.98."
            .to_string(),
        "Finger 2 mirrors finger 1 (q4..6 = −q1..3), so (52) towards (50) uses q_des = [q(50), −q(50)] and \
         f_des = [0.98, 0, −0.98, 0]."
            .to_string(),
        "k_q of (50) is not printed, so the VI-C solutions are compared on f, τ, q and σ only.".to_string(),
    ];
    let pass = t.0.iter().all(|r| r.status != Status::Fail);
    Ok(Report {
        rows: t.0,
        vi_b,
        vi_c_solutions: sols,
        vi_c_nearest_to_50: nearest,
        footnotes,
        pass,
    })
}

fn num(x: Option<f64>) -> String {
    match x {
        None => "NaN".into(),
        Some(0.0) => "0".into(),
        Some(v) if v.abs() < 1e-3 || v.abs() >= 1e5 => format!("{v:.2e}"),
        Some(v) => format!("{v:.6}"),
    }
}

/// The table as text (also quoted in docs/paper.md).
pub fn table(r: &Report) -> String {
    let mut s = String::from(
        "| experiment | quantity | paper | graspc | difference | tolerance (source) | status |\n|---|---|---|---|---|---|---|\n",
    );
    for row in &r.rows {
        let diff = match (row.difference_kind, row.difference) {
            (_, None) => "NaN".to_string(),
            (DiffKind::Value, Some(_)) => "(value)".to_string(),
            (DiffKind::Absolute, Some(d)) => match row.relative_difference {
                Some(rel) => format!("{d:.2e} abs ({:.2} %)", 100.0 * rel),
                None => format!("{d:.2e} abs"),
            },
        };
        let tol = match (row.difference_kind, row.tolerance) {
            (_, None) => "not derivable".to_string(),
            (DiffKind::Value, Some(b)) => {
                format!("{} {b:.1e}", if row.at_most { "≤" } else { "≥" })
            }
            (DiffKind::Absolute, Some(b)) => format!("≤ {b:.2e}"),
        };
        s.push_str(&format!(
            "| {} | {} | {} | {} | {} | {} ({}) | {} |\n",
            row.experiment,
            row.quantity,
            row.paper.map_or("—".to_string(), |p| format!("{p}")),
            num(row.graspc),
            diff,
            tol,
            row.tolerance_source,
            match row.status {
                Status::Pass => "pass",
                Status::Fail => "**FAIL**",
                Status::ExpectedToDiffer => "expected to differ¹",
            }
        ));
    }
    s
}

/// The VI-B and VI-C analysis and the footnotes, as text.
pub fn notes(r: &Report) -> String {
    let mut s = String::new();
    let b = &r.vi_b;
    let v3 = |v: &[f64; 3]| format!("[{:.4}, {:.4}, {:.4}]", v[0], v[1], v[2]);
    s.push_str(&format!(
        "VI-B (σ only, target (45)): graspc from σ = 0 stops {} at σ = {} with relative residual {:.2e}.\n\
         At the paper's σ (49) = {} the residual is {:.2e}; the σ-only regulation started there stops {} after \
         {} iterations at σ = {} (residual {:.2e}).\nVerdict: {}\n\n",
        b.stop_reason.name(),
        v3(&b.sigma),
        b.residual,
        v3(&SIGMA_49),
        b.residual_at_paper_sigma,
        b.from_paper_sigma_stop.name(),
        b.from_paper_sigma_iterations,
        v3(&b.from_paper_sigma_sigma),
        b.from_paper_sigma_residual,
        b.verdict
    ));
    s.push_str("VI-C (k_q and σ, target (45)): distinct solutions found from 55 starts and eq. (52) (finger 1; distance to (50) = max over f, τ, q, σ of |x − x(50)| / that entry's derived tolerance, ≤ 1 = agrees)\n\n");
    s.push_str("| # | found by | residual | q | σ | f1 | τ | k_q | distance to (50) |\n|---|---|---|---|---|---|---|---|---|\n");
    for (i, x) in r.vi_c_solutions.iter().enumerate() {
        s.push_str(&format!(
            "| {}{} | {} | {:.1e} | {} | {} | {:.3} | [{:.2}, {:.2}, {:.2}] | [{}] | {:.1} |\n",
            i + 1,
            if Some(i) == r.vi_c_nearest_to_50 {
                " (nearest)"
            } else {
                ""
            },
            x.found_by,
            x.residual,
            v3(&x.q),
            v3(&x.sigma),
            x.f[0],
            x.tau[0],
            x.tau[1],
            x.tau[2],
            x.kq.iter()
                .map(|k| format!("{k:.1}"))
                .collect::<Vec<_>>()
                .join(", "),
            x.distance_to_50
        ));
    }
    s.push_str(&format!(
        "| (50) | the paper | 0 | {} | {} | {:.2} | [{:.2}, {:.2}, {:.2}] | not printed | 0 |\n\n",
        v3(&Q_50),
        v3(&S_50),
        F_50[0],
        TAU_50[0],
        TAU_50[1],
        TAU_50[2]
    ));
    s.push_str("¹ expected to differ: ");
    let why: Vec<&str> = r
        .rows
        .iter()
        .filter(|x| x.status == Status::ExpectedToDiffer)
        .filter_map(|x| x.note.as_deref())
        .collect();
    let mut why = why;
    why.dedup();
    s.push_str(if why.is_empty() { "no row." } else { why[0] });
    s.push('\n');
    for f in &r.footnotes {
        s.push_str(&format!("Note: {f}\n"));
    }
    s
}

/// The `paper` command: the planar table, then the Sec. VI-D round trip on the DLR/HIT
/// Hand II model.
pub fn run_cli(json: bool) -> Result<i32, Error> {
    let r = run()?;
    let dlr = super::example::run("dlr_hit_ii", 100.0, 0.6)?;
    let pass = r.pass && super::example::passes(&dlr);
    if json {
        #[derive(Serialize)]
        struct Both<'a> {
            planar: &'a Report,
            dlr_hit_ii: &'a super::example::RoundTrip,
            pass: bool,
        }
        let s = serde_json::to_string_pretty(&Both {
            planar: &r,
            dlr_hit_ii: &dlr,
            pass,
        })
        .map_err(|e| Error::Usage {
            option: "--json".into(),
            message: e.to_string(),
        })?;
        sayln!("{s}");
    } else {
        sayln!("Sec. VI-A/B/C: the 2-RRR gripper (models/rrr2d)\n");
        say!("{}", table(&r));
        let failed = r.rows.iter().filter(|x| x.status == Status::Fail).count();
        let differ = r
            .rows
            .iter()
            .filter(|x| x.status == Status::ExpectedToDiffer)
            .count();
        sayln!(
            "\n{} rows: {} pass, {} expected to differ, {} fail\n",
            r.rows.len(),
            r.rows.len() - failed - differ,
            differ,
            failed
        );
        say!("{}", notes(&r));
        sayln!();
        say!("{}", super::example::table(&dlr));
        sayln!(
            "\nSec. VI-D round trip: {}",
            if super::example::passes(&dlr) {
                "recovered — pass"
            } else {
                "NOT recovered"
            }
        );
    }
    Ok(if pass { 0 } else { EXIT_NUMERICAL })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn differences_are_absolute_and_nan_fails_and_shows_as_nan() {
        let mut t = Table(Vec::new());
        // a printed 0: the absolute difference, no relative one (never 0.01 / 1e-300)
        t.cmp("x", "zero", 0.0, 0.004, PRINT, "printing".into());
        t.cmp("x", "far", 2.0, 2.5, PRINT, "printing".into());
        t.cmp("x", "nan", 1.0, f64::NAN, PRINT, "printing".into());
        t.cmp(
            "x",
            "underivable",
            1.0,
            1.0,
            f64::NAN,
            "corner failed".into(),
        );
        let r = &t.0;
        assert_eq!(r[0].status, Status::Pass);
        assert_eq!(r[0].difference, Some(0.004));
        assert_eq!(r[0].relative_difference, None);
        assert_eq!(r[1].status, Status::Fail);
        assert_eq!(r[1].relative_difference, Some(0.25));
        assert_eq!(r[2].status, Status::Fail);
        assert_eq!((r[2].graspc, r[2].difference), (None, None));
        assert_eq!(r[3].status, Status::Fail);
        assert_eq!(r[3].tolerance, None);
        // a failing row marked as expected to differ keeps its note; a NaN never does
        t.expect_differ("x", "because");
        assert_eq!(t.0[1].status, Status::ExpectedToDiffer);
        assert_eq!(t.0[2].status, Status::Fail);
        assert_eq!(t.0[3].status, Status::Fail);
        let rep = Report {
            rows: t.0,
            vi_b: ViB {
                stop_reason: OuterStop::Converged,
                residual: 0.0,
                sigma: [0.0; 3],
                residual_at_paper_sigma: 0.0,
                from_paper_sigma_stop: OuterStop::Converged,
                from_paper_sigma_iterations: 0,
                from_paper_sigma_sigma: [0.0; 3],
                from_paper_sigma_residual: 0.0,
                same_optimum_distance: 0.0,
                verdict: String::new(),
            },
            vi_c_solutions: Vec::new(),
            vi_c_nearest_to_50: None,
            footnotes: Vec::new(),
            pass: false,
        };
        let text = table(&rep);
        let nan_line = text.lines().find(|l| l.contains("| nan |")).expect("row");
        assert!(
            nan_line.contains("NaN") && nan_line.contains("**FAIL**"),
            "{nan_line}"
        );
        let json = serde_json::to_string(&rep).expect("serialises");
        assert!(!json.contains("NaN") && !json.contains("null"));
    }

    #[test]
    fn every_paper_row_is_within_its_derived_tolerance() {
        let r = run().expect("paper experiments run");
        assert!(r.rows.len() >= 90, "paper table has {} rows", r.rows.len());
        let failed: Vec<String> = r
            .rows
            .iter()
            .filter(|x| x.status == Status::Fail)
            .map(|x| {
                format!(
                    "{} {}: paper {:?}, graspc {:?}, tolerance {:?} ({})",
                    x.experiment, x.quantity, x.paper, x.graspc, x.tolerance, x.tolerance_source
                )
            })
            .collect();
        assert!(
            failed.is_empty(),
            "rows outside tolerance:\n{}",
            failed.join("\n")
        );
        assert!(r.pass);
        for x in &r.rows {
            // a row comparing with a printed figure allows at least the printing unit, and
            // its difference is absolute (never divided by a printed 0)
            if x.paper.is_some() {
                assert_eq!(x.difference_kind, DiffKind::Absolute, "{}", x.quantity);
                assert!(x.tolerance.expect("derived") >= PRINT);
            }
            if x.paper == Some(0.0) {
                assert!(x.relative_difference.is_none());
                assert!(x.difference.expect("a number") < 1.0);
            }
            assert!(!x.tolerance_source.is_empty());
        }
        // the one documented discrepancy: σ alone reaches (45) in this model, the paper's
        // (48) stops 0.06 short in C22 (printed 3.70 against 3.64, ±0.02)
        let differ: Vec<(&str, &str)> = r
            .rows
            .iter()
            .filter(|x| x.status == Status::ExpectedToDiffer)
            .map(|x| (x.experiment.as_str(), x.quantity.as_str()))
            .collect();
        assert_eq!(differ, vec![("(48) − (45): what σ alone misses", "C22")]);
        // VI-B: the σ-only descent from the paper's σ (49) ends at graspc's optimum
        assert!(r.vi_b.same_optimum_distance < 1e-6);
        assert!(r.vi_b.residual_at_paper_sigma > 10.0 * r.vi_b.residual);
        // VI-C: (50) agrees with the nearest solution found (eq. (52) towards it) within
        // the derived tolerances, and the multi-start finds a family, not one point
        let n = r.vi_c_nearest_to_50.expect("solutions found");
        assert!(r.vi_c_solutions[n].distance_to_50 <= 1.0);
        assert!(r.vi_c_solutions.len() >= 3);
    }

    #[test]
    fn stiffness_bounds_are_never_violated() {
        let m = Rrr2d;
        let d = m.dims();
        let [_, k0, s0] = d.i_offsets();
        // very soft and very stiff targets, far outside what [200, 400] can reach
        for scale in [0.05, 0.5, 2.0, 20.0] {
            let (_, _, c) = fig3_state().expect("Fig. 3 state");
            let target = c * scale;
            for vary in [Vary::Kq, Vary::Both] {
                let rep = regulate_rrr2d(&target, vary, &paper_options());
                for k in 0..d.n_q {
                    let v = rep.phi_i[k0 + k];
                    assert!(
                        v >= m.kq_min()[k] && v <= m.kq_max()[k],
                        "k_q[{k}] = {v} outside [{}, {}] (target scale {scale}, {vary:?})",
                        m.kq_min()[k],
                        m.kq_max()[k]
                    );
                }
                assert_eq!(rep.phi_i.len(), s0 + d.n_s);
            }
        }
    }

    #[test]
    fn a_run_that_cannot_converge_says_so() {
        let (_, _, c) = fig3_state().expect("Fig. 3 state");
        let opts = RegulateOptions {
            max_iter: 1,
            ..paper_options()
        };
        let rep = regulate_rrr2d(&c, Vary::Both, &opts);
        assert!(!rep.converged());
        assert_eq!(
            rep.stop,
            graspc_runtime::regulate::OuterStop::IterationLimit
        );
        assert!(rep.compliance_residual > 1e-6);
        // the best state found is still reported, and it is an equilibrium
        let mut r = nalgebra::SVector::<f64, { graspc::compiled::rrr2d::N_D }>::zeros();
        let pd = nalgebra::SVector::from_column_slice(rep.phi_d.as_slice());
        let pi = nalgebra::SVector::from_column_slice(rep.phi_i.as_slice());
        Rrr2d.residual(&Chart::NONE, &pd, &pi, &mut r);
        assert!(
            r.iter().all(|x| x.abs() < 1e-8),
            "best state is not an equilibrium: {r:?}"
        );
    }

    fn regulate_rrr2d(
        target: &DMatrix<f64>,
        vary: Vary,
        opts: &RegulateOptions,
    ) -> graspc::runtime::regulate::RegulateReport {
        let (_, rep) = graspc::regulation::regulate(
            &Rrr2d,
            graspc::api::Evaluation::Compiled,
            &graspc::target::Target::full(target.clone()),
            vary,
            &graspc::api::Inputs::default(),
            None,
            opts,
        )
        .expect("regulation runs");
        rep
    }
}
