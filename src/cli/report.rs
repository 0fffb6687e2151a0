//! Readable tables for the CLI's non-JSON output.

use std::fmt::Write as _;

use graspc::api::{EvalOutput, SolveOutput, State};
use graspc::runtime::Part;

fn vec_line(out: &mut String, name: &str, unit: &str, v: &[f64]) {
    let vals: Vec<String> = v.iter().map(|x| format!("{x:.6}")).collect();
    let _ = writeln!(out, "  {name:<6} [{}]  {unit}", vals.join(", "));
}

/// The state, part by part ([`Part`]'s keys and units).
pub fn state_table(s: &State) -> String {
    let mut out = String::new();
    for p in Part::ALL {
        let unit = match (p, &s.rotation) {
            (Part::U, Some(_)) => "mm; rad about {A}'s axes, relative to `R`",
            _ => p.unit(),
        };
        vec_line(&mut out, p.key(), unit, s.part(p));
    }
    if let Some(r) = &s.rotation {
        for (i, row) in r.iter().enumerate() {
            let name = if i == 0 { "R" } else { "" };
            let unit = if i == 0 {
                "object orientation in {A}, rows"
            } else {
                ""
            };
            vec_line(&mut out, name, unit, row);
        }
    }
    out
}

/// A matrix with a title and labels.
pub fn matrix_table(title: &str, m: &[Vec<f64>], labels: &[String]) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "{title}");
    let _ = write!(out, "  {:>4}", "");
    for l in labels {
        let _ = write!(out, " {l:>13}");
    }
    let _ = writeln!(out);
    for (r, row) in m.iter().enumerate() {
        let _ = write!(
            out,
            "  {:>4}",
            labels.get(r).map(String::as_str).unwrap_or("")
        );
        for x in row {
            let _ = write!(out, " {x:>13.6e}");
        }
        let _ = writeln!(out);
    }
    out
}

/// Output of `compliance`.
pub fn solve_table(o: &SolveOutput, labels: &[String]) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "model {} ({} code): equilibrium {} after {} iterations, ‖E‖∞ = {:.3e}, rcond(Φ_d*) = {:.2e}",
        o.model,
        match o.evaluation {
            graspc::api::Evaluation::Compiled => "compiled",
            graspc::api::Evaluation::Interpreted => "interpreted",
        },
        o.stop,
        o.inner_iterations,
        o.equilibrium_residual,
        o.rcond
    );
    out.push_str(&state_table(&o.state));
    out.push_str(&matrix_table(
        "grasp compliance C_g (mm/N, rad/N, rad/(N·mm))",
        &o.compliance,
        labels,
    ));
    out
}

/// Output of `eval`.
pub fn eval_table(o: &EvalOutput) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "model {}: ‖E‖∞ = {:.3e}, rcond(Φ_d*) = {:.2e}",
        o.model, o.equilibrium_residual, o.rcond
    );
    vec_line(
        &mut out,
        "E",
        "rows: w+Gf, τ−Jᵀf, f−K_c p, τ−K_q(Sσ−q), η−Sᵀτ",
        &o.residual,
    );
    let n = o.compliance.len();
    let labels: Vec<String> = (1..=n).map(|i| format!("u{i}")).collect();
    out.push_str(&matrix_table("C_g (at this state)", &o.compliance, &labels));
    let _ = writeln!(out, "(Φ_d*, Φ_i* and the full output: --json)");
    out
}
