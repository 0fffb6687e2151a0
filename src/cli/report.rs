//! Readable tables for the CLI's non-JSON output.

use std::fmt::Write as _;

use graspc::api::{EvalOutput, Physics, SolveOutput, State};
use graspc::fk::Fk;
use graspc::runtime::Part;
use nalgebra::DMatrix;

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
    if let Some(z) = &s.sigma_actual {
        vec_line(
            &mut out,
            "z",
            "rad, the actual synergies σ − η/k_σ (`sigma_actual`)",
            z,
        );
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
pub fn matrix_table(title: &str, m: &DMatrix<f64>, labels: &[String]) -> String {
    entries_table(title, &m.map(Some), labels)
}

/// A regulation target as a table: its free entries as `free`.
pub fn target_table(title: &str, t: &graspc::target::Target, labels: &[String]) -> String {
    let n = t.dim();
    let e = DMatrix::from_fn(n, n, |r, c| t.stated[(r, c)].then_some(t.values[(r, c)]));
    entries_table(title, &e, labels)
}

fn entries_table(title: &str, m: &DMatrix<Option<f64>>, labels: &[String]) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "{title}");
    let _ = write!(out, "  {:>4}", "");
    for l in labels {
        let _ = write!(out, " {l:>13}");
    }
    let _ = writeln!(out);
    for (r, row) in m.row_iter().enumerate() {
        let _ = write!(
            out,
            "  {:>4}",
            labels.get(r).map(String::as_str).unwrap_or("")
        );
        for x in row.iter() {
            match x {
                Some(x) => {
                    let _ = write!(out, " {x:>13.6e}");
                }
                None => {
                    let _ = write!(out, " {:>13}", "free");
                }
            }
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
        o.evaluation.name(),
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
    let n = o.compliance.nrows();
    let labels: Vec<String> = (1..=n).map(|i| format!("u{i}")).collect();
    out.push_str(&matrix_table("C_g (at this state)", &o.compliance, &labels));
    let _ = writeln!(out, "(Φ_d*, Φ_i* and the full output: --json)");
    out
}

/// The physical checks' text report: one line per contact and a verdict.
pub fn physics_table(p: &Physics) -> String {
    let mut s = String::from(
        "contacts (f_n > 0 pushes; usage = |f_t| / (μ f_n))\n     name            type       f_n (N)    |f_t| (N)     μ    usage  pushing  in cone\n",
    );
    for c in &p.contacts {
        let opt = |v: Option<f64>, p: usize| v.map_or("—".to_string(), |x| format!("{x:.p$}"));
        s.push_str(&format!(
            "     {:<15} {:<8} {:>10.4} {:>12.4} {:>5} {:>8} {:>8} {:>8}\n",
            c.name,
            c.kind,
            c.normal_force,
            c.tangential_force,
            opt(c.friction_coefficient, 2),
            opt(c.friction_usage, 3),
            if c.pushing { "yes" } else { "NO" },
            if c.in_cone { "yes" } else { "NO" },
        ));
    }
    for c in p.contacts.iter().filter(|c| c.unilateral) {
        s.push_str(&format!(
            "     {:<15} unilateral, {} (gap {:.4} mm, penetration {:.4e} mm){}\n",
            c.name,
            if c.closed == Some(true) {
                "closed"
            } else {
                "open"
            },
            c.gap.unwrap_or(0.0),
            c.penetration.unwrap_or(0.0),
            if c.near_switch == Some(true) {
                ", near its switch: C_g one-sided"
            } else {
                ""
            }
        ));
    }
    s.push_str(&format!(
        "{}{} (smallest scaled stiffness eigenvalue {:.4e} N·mm); {}\n",
        if p.equilibrium {
            ""
        } else {
            "NOT an equilibrium; "
        },
        if p.stable { "stable" } else { "NOT STABLE" },
        p.min_stiffness_eigenvalue,
        if p.valid {
            "a valid grasp"
        } else {
            "NOT a valid grasp"
        }
    ));
    s
}

/// A text table of the forward kinematics.
pub fn fk_table(fk: &Fk) -> String {
    let v3 = |p: &[f64; 3]| format!("({:10.4}, {:10.4}, {:10.4})", p[0], p[1], p[2]);
    let mut s = String::new();
    let _ = writeln!(s, "model {}: frames in {{A}}, mm", fk.model);
    let _ = writeln!(
        s,
        "object {{B}} at {}{}",
        v3(&fk.object.position),
        fk.shape.map(|x| format!(" ({x})")).unwrap_or_default()
    );
    let _ = writeln!(s, "links:");
    for (name, f) in &fk.links {
        let _ = writeln!(s, "  {name:<20} {}", v3(&f.position));
    }
    let _ = writeln!(s, "contacts:");
    for c in &fk.contacts {
        let _ = writeln!(
            s,
            "  {:<10} hand {}  object {}  normal {}  surface distance {}",
            c.name,
            v3(&c.hand_position),
            v3(&c.object_position),
            v3(&c.normal),
            c.surface_distance
                .map_or("-".to_string(), |d| format!("{d:.6} mm"))
        );
    }
    s
}
