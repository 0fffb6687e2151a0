//! `graspc paper`: the paper's Sec. VI planar experiments on the bundled 2-RRR gripper
//! (`models/rrr2d`), each figure beside the value the paper prints (DESIGN.md).
//!
//! Tolerances: the paper prints two decimals and truncates (its (43) shows 0.16 for
//! 1/6), so an unloaded value passes within one unit of the last printed digit
//! (0.01 absolute). Preloaded values (the Fig. 3 target and what the regulation
//! reaches from it) pass within 2 % or 0.01 absolute, whichever is larger: the paper's
//! ADAMS model and its literal eq. (29) differ slightly from the exact tangent under
//! preload (DESIGN.md). Quantities graspc must get exactly (bounds, recovered k_q,
//! target residuals) have their own tolerances, stated per row.

use graspc_runtime::regulate::{ConfigEntry, ConfigTarget, OuterStop, RegulateOptions, Vary};
use graspc_runtime::{Chart, GraspModel, InnerOptions};
use nalgebra::{DMatrix, OVector};
use serde::Serialize;

use crate::api::{self, Inputs};
use crate::compiled::Rrr2d;
use crate::errors::{EXIT_NUMERICAL, Error};

type M = Rrr2d;
type VecD = OVector<f64, <M as GraspModel>::D>;
type VecI = OVector<f64, <M as GraspModel>::I>;

/// One row of the table.
#[derive(Debug, Clone, Serialize)]
pub struct Row {
    /// Experiment (paper section / equation).
    pub experiment: String,
    /// Quantity.
    pub quantity: String,
    /// The paper's value (None where the paper states a property, not a number).
    pub paper: Option<f64>,
    /// graspc's value.
    pub graspc: f64,
    /// |graspc − paper| / |paper| (or the absolute difference when the paper prints 0).
    pub difference: f64,
    /// The tolerance, in words.
    pub tolerance: String,
    /// Whether the row is within its tolerance.
    pub pass: bool,
}

/// All rows and the overall verdict.
#[derive(Debug, Clone, Serialize)]
pub struct Report {
    /// Rows.
    pub rows: Vec<Row>,
    /// Whether every row passed.
    pub pass: bool,
}

#[derive(Clone, Copy)]
enum Tol {
    /// Unloaded printed values: 0.01 absolute.
    Printed,
    /// Preloaded values: 2 % or 0.01 absolute.
    Preloaded,
    /// Relative.
    Rel(f64),
    /// Absolute.
    Abs(f64),
    /// At most this value (no paper figure).
    AtMost(f64),
    /// At least this value (no paper figure).
    AtLeast(f64),
}

struct Table(Vec<Row>);

impl Table {
    fn add(&mut self, exp: &str, q: &str, paper: Option<f64>, ours: f64, tol: Tol) {
        let (diff, ok, text) = match (tol, paper) {
            (Tol::Printed, Some(p)) => (
                (ours - p).abs(),
                (ours - p).abs() <= 0.01,
                "0.01 abs (printed digits)".to_string(),
            ),
            (Tol::Preloaded, Some(p)) => {
                let d = (ours - p).abs();
                (
                    d / p.abs().max(1e-300),
                    d <= (0.02 * p.abs()).max(0.01),
                    "2 % or 0.01 abs".to_string(),
                )
            }
            (Tol::Rel(r), Some(p)) => {
                let d = (ours - p).abs() / p.abs().max(1e-300);
                (d, d <= r, format!("{r:e} rel"))
            }
            (Tol::Abs(a), Some(p)) => (
                (ours - p).abs(),
                (ours - p).abs() <= a,
                format!("{a:e} abs"),
            ),
            (Tol::AtMost(a), _) => (ours, ours <= a, format!("≤ {a:e}")),
            (Tol::AtLeast(a), _) => (ours, ours >= a, format!("≥ {a:e}")),
            (_, None) => (f64::NAN, false, "n/a".to_string()),
        };
        self.0.push(Row {
            experiment: exp.into(),
            quantity: q.into(),
            paper,
            graspc: ours,
            difference: if diff.is_finite() { diff } else { 0.0 },
            tolerance: text,
            pass: ok && ours.is_finite(),
        });
    }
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
    let rep = graspc_runtime::solve_equilibrium(
        &m,
        &mut Chart::default(),
        phi_d,
        phi_i,
        &InnerOptions::default(),
    )?;
    if !rep.converged {
        return Err(Error::NoEquilibrium {
            reason: format!("{:?}", rep.stop),
            groups: api::residual_groups(&m, &Chart::NONE, phi_d.as_slice(), phi_i.as_slice()),
            best: None,
        });
    }
    let (c, _) = api::compliance_at(&m, &Chart::NONE, phi_d, phi_i)?;
    Ok(Eq {
        phi_d: *phi_d,
        phi_i: *phi_i,
        c,
    })
}

/// The Fig. 3 target: the equilibrium for the paper's printed independent variables,
/// k_q = 350, w = 0 and σ = [−0.76, 0.21, 0.54] (the σ the paper gives for it; u and f
/// are outputs, which the paper prints rounded: u ≈ [0, 100, 0], f ≈ [1, 0, −1, 0]).
/// Reached by continuation in σ from the initial state.
pub fn fig3_state() -> Result<(VecD, VecI, DMatrix<f64>), Error> {
    let m = Rrr2d;
    let mut phi_d = VecD::zeros();
    m.initial_phi_d(phi_d.as_mut_slice());
    let sigma_paper = [-0.76, 0.21, 0.54];
    let kq = [350.0; 6];
    let mut last = None;
    for step in 1..=4 {
        let s: Vec<f64> = sigma_paper
            .iter()
            .map(|x| x * f64::from(step) / 4.0)
            .collect();
        last = Some(solve(&mut phi_d, &phi_i_with(&kq, &s))?);
    }
    let eq = last.ok_or(Error::Numerical(
        graspc_runtime::RuntimeError::InvalidOption {
            what: "Fig. 3 continuation",
        },
    ))?;
    Ok((eq.phi_d, eq.phi_i, eq.c))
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

fn regulate(
    target: &DMatrix<f64>,
    vary: Vary,
    config: Option<&ConfigTarget>,
) -> Result<graspc_runtime::regulate::RegulateReport, Error> {
    let m = Rrr2d;
    let (_, rep) = crate::regulation::regulate(
        &m,
        api::Evaluation::Compiled,
        target,
        vary,
        &Inputs::default(),
        config,
        &paper_options(),
    )?;
    Ok(rep)
}

/// Run every experiment.
pub fn run() -> Result<Report, Error> {
    let m = Rrr2d;
    let d = m.dims();
    let [_, f0, t0, q0, _] = d.d_offsets();
    let [_, k0, s0] = d.i_offsets();
    let mut t = Table(Vec::new());

    // (43): the initial compliance
    let mut pd = VecD::zeros();
    m.initial_phi_d(pd.as_mut_slice());
    let e0 = solve(&mut pd, &phi_i_with(&[300.0; 6], &[0.0; 3]))?;
    let c43 = flatten(&e0.c);
    for (i, p) in [8.38, 6.31, 0.01, 0.0, 0.16, 0.0].iter().enumerate() {
        t.add(
            "(43) initial, k_q = 300",
            FLAT[i],
            Some(*p),
            c43[i],
            Tol::Printed,
        );
    }

    // (45): the Fig. 3 target
    let (fd, _, c45m) = fig3_state()?;
    let c45 = flatten(&c45m);
    for (i, p) in [56.15, 3.64, 0.03, 0.0, 1.07, 0.0].iter().enumerate() {
        t.add(
            "(45) Fig. 3 target",
            FLAT[i],
            Some(*p),
            c45[i],
            Tol::Preloaded,
        );
    }
    for (i, p) in [-0.48, 0.43, 0.62].iter().enumerate() {
        t.add(
            "Fig. 3 state",
            &format!("q{}", i + 1),
            Some(*p),
            fd[q0 + i],
            Tol::Preloaded,
        );
    }
    for (i, p) in [-100.0, -77.03, -27.09].iter().enumerate() {
        t.add(
            "Fig. 3 state",
            &format!("tau{}", i + 1),
            Some(*p),
            fd[t0 + i],
            Tol::Preloaded,
        );
    }
    t.add("Fig. 3 state", "u_y", Some(100.0), fd[1], Tol::Preloaded);
    for (i, p) in [1.0, 0.0, -1.0, 0.0].iter().enumerate() {
        t.add(
            "Fig. 3 state",
            &format!("f{}", i + 1),
            Some(*p),
            fd[f0 + i],
            Tol::Preloaded,
        );
    }

    // VI-A reachable: the initial configuration with k_q = 350
    let mut pd = VecD::zeros();
    m.initial_phi_d(pd.as_mut_slice());
    let e46 = solve(&mut pd, &phi_i_with(&[350.0; 6], &[0.0; 3]))?;
    let c46 = flatten(&e46.c);
    for (i, p) in [7.19, 5.42, 0.01, 0.0, 0.14, 0.0].iter().enumerate() {
        t.add(
            "(46) VI-A target, k_q = 350",
            FLAT[i],
            Some(*p),
            c46[i],
            Tol::Printed,
        );
    }
    let r = regulate(&e46.c, Vary::Kq, None)?;
    t.add(
        "VI-A reachable",
        "converged (1 = yes)",
        Some(1.0),
        f64::from(u8::from(r.stop == OuterStop::Converged)),
        Tol::Abs(0.0),
    );
    for k in 0..6 {
        t.add(
            "VI-A reachable",
            &format!("kq{} recovered", k + 1),
            Some(350.0),
            r.phi_i[k0 + k],
            Tol::Rel(1e-6),
        );
    }

    // VI-A unreachable: target (45) with k_q only stops on the bounds
    let r = regulate(&c45m, Vary::Kq, None)?;
    t.add(
        "VI-A unreachable",
        "stopped on bounds (1 = yes)",
        Some(1.0),
        f64::from(u8::from(r.stop == OuterStop::StationaryOnBounds)),
        Tol::Abs(0.0),
    );
    for (k, b) in [200.0, 200.0, 400.0, 200.0, 200.0, 400.0]
        .iter()
        .enumerate()
    {
        t.add(
            "VI-A unreachable",
            &format!("kq{}", k + 1),
            Some(*b),
            r.phi_i[k0 + k],
            Tol::Abs(1e-9),
        );
    }
    let c47 = flatten(&r.compliance);
    for (i, p) in [12.55, 6.31, 0.01, 0.0, 0.25, 0.0].iter().enumerate() {
        t.add("(47) VI-A reached", FLAT[i], Some(*p), c47[i], Tol::Printed);
    }

    // VI-B: σ only
    let r = regulate(&c45m, Vary::Sigma, None)?;
    let c48 = flatten(&r.compliance);
    for (i, p) in [56.16, 3.7, 0.03, 0.0, 1.09, 0.0].iter().enumerate() {
        t.add(
            "(48) VI-B reached",
            FLAT[i],
            Some(*p),
            c48[i],
            Tol::Preloaded,
        );
    }
    for (i, p) in [0.75, 0.0, -0.75, 0.0].iter().enumerate() {
        t.add(
            "(49) VI-B state",
            &format!("f{}", i + 1),
            Some(*p),
            r.phi_d[f0 + i],
            Tol::Preloaded,
        );
    }
    for (i, p) in [-68.0, -60.41, -23.36].iter().enumerate() {
        t.add(
            "(49) VI-B state",
            &format!("tau{}", i + 1),
            Some(*p),
            r.phi_d[t0 + i],
            Tol::Preloaded,
        );
    }
    for (i, p) in [-0.20, 0.01, 0.86].iter().enumerate() {
        t.add(
            "(49) VI-B state",
            &format!("q{}", i + 1),
            Some(*p),
            r.phi_d[q0 + i],
            Tol::Preloaded,
        );
    }
    // σ of an unreachable target's compromise is printed with less precision than C
    // needs: the paper's own σ = [−0.42, −0.19, 0.78] gives C11 = 54.34 in this model,
    // 3.2 % off its (48); so σ passes within 0.02 rad, C (above) within 2 %.
    for (i, p) in [-0.42, -0.19, 0.78].iter().enumerate() {
        t.add(
            "(49) VI-B state",
            &format!("sigma{}", i + 1),
            Some(*p),
            r.phi_i[s0 + i],
            Tol::Abs(0.02),
        );
    }

    // VI-C: both, target reached exactly at another configuration
    let r = regulate(&c45m, Vary::Both, None)?;
    t.add(
        "VI-C both",
        "‖C_des − C_g‖/‖C_des‖",
        None,
        r.compliance_residual,
        Tol::AtMost(1e-8),
    );
    let dq = (0..6)
        .map(|k| (r.phi_d[q0 + k] - fd[q0 + k]).abs())
        .fold(0.0_f64, f64::max);
    t.add(
        "VI-C both",
        "‖q − q_Fig.3‖∞ (another solution)",
        None,
        dq,
        Tol::AtLeast(1e-3),
    );
    let kq_ok = (0..6).all(|k| r.phi_i[k0 + k] >= 200.0 && r.phi_i[k0 + k] <= 400.0);
    t.add(
        "VI-C both",
        "k_q within [200, 400] (1 = yes)",
        Some(1.0),
        f64::from(u8::from(kq_ok)),
        Tol::Abs(0.0),
    );

    // (52): configuration term φ_des = [q_des, f_des] from Fig. 3
    let mut entries = Vec::new();
    for i in 0..d.n_q {
        entries.push(ConfigEntry {
            index: q0 + i,
            desired: fd[q0 + i],
            weight: 1.0,
        });
    }
    for i in 0..d.n_c {
        entries.push(ConfigEntry {
            index: f0 + i,
            desired: fd[f0 + i],
            weight: 1.0,
        });
    }
    let r = regulate(&c45m, Vary::Both, Some(&ConfigTarget { entries }))?;
    t.add(
        "(52) VI-C + configuration",
        "‖C_des − C_g‖/‖C_des‖",
        None,
        r.compliance_residual,
        Tol::AtMost(1e-8),
    );
    let dq = (0..6)
        .map(|k| (r.phi_d[q0 + k] - fd[q0 + k]).abs())
        .fold(0.0_f64, f64::max);
    t.add(
        "(52) VI-C + configuration",
        "‖q − q_Fig.3‖∞ (rad)",
        None,
        dq,
        Tol::AtMost(1e-6),
    );
    for k in 0..6 {
        t.add(
            "(52) VI-C + configuration",
            &format!("kq{}", k + 1),
            Some(350.0),
            r.phi_i[k0 + k],
            Tol::Rel(1e-6),
        );
    }

    let pass = t.0.iter().all(|r| r.pass);
    Ok(Report { rows: t.0, pass })
}

/// The table as text (also used in the README).
pub fn table(r: &Report) -> String {
    let mut s = String::from(
        "| experiment | quantity | paper | graspc | difference | tolerance | ok |\n|---|---|---|---|---|---|---|\n",
    );
    for row in &r.rows {
        s.push_str(&format!(
            "| {} | {} | {} | {:.6} | {:.2e} | {} | {} |\n",
            row.experiment,
            row.quantity,
            row.paper.map_or("—".to_string(), |p| format!("{p}")),
            row.graspc,
            row.difference,
            row.tolerance,
            if row.pass { "yes" } else { "**NO**" }
        ));
    }
    s
}

/// The `paper` command: the planar table, then the Sec. VI-D round trip on the DLR/HIT
/// Hand II model.
pub fn run_cli(json: bool) -> Result<i32, Error> {
    let r = run()?;
    let dlr = crate::example::run("dlr_hit_ii", 100.0, 0.6)?;
    let pass = r.pass && crate::example::passes(&dlr);
    if json {
        #[derive(Serialize)]
        struct Both<'a> {
            planar: &'a Report,
            dlr_hit_ii: &'a crate::example::RoundTrip,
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
        let failed = r.rows.iter().filter(|x| !x.pass).count();
        sayln!(
            "\n{} of {} rows within tolerance{}\n",
            r.rows.len() - failed,
            r.rows.len(),
            if failed > 0 { "" } else { " — all pass" }
        );
        say!("{}", crate::example::table(&dlr));
        sayln!(
            "\nSec. VI-D round trip: {}",
            if crate::example::passes(&dlr) {
                "recovered — pass"
            } else {
                "NOT recovered"
            }
        );
    }
    Ok(if pass { 0 } else { EXIT_NUMERICAL })
}
