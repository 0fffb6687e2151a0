//! `graspc analyze`: the grasp analysis of [`graspc::analysis`] at a solved or given
//! state, as a text report with units or as JSON (docs/analysis.md).

use std::fmt::Write as _;
use std::path::PathBuf;

use graspc::analysis::{Analysis, AnalyzeJob, AnalyzeOptions, Source};
use graspc::api::{self, Inputs};
use graspc::errors::Error;

use super::report;

/// `graspc analyze`'s arguments.
#[derive(Debug, clap::Args)]
pub struct AnalyzeCommand {
    /// A models/NAME directory or the name of a compiled-in model.
    pub model: String,
    /// JSON state file to analyse (evaluated, not solved; a `compliance --json` answer
    /// will do); default: the equilibrium solved for --kq, --sigma, --w.
    #[arg(long, conflicts_with_all = ["kq", "sigma", "w"])]
    pub state: Option<PathBuf>,
    /// Joint stiffness, N·mm/rad: one value for every joint or one per joint.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub kq: Option<Vec<f64>>,
    /// Synergy references σ (relative to q0), rad, one per synergy.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub sigma: Option<Vec<f64>>,
    /// External generalized force w on the object (N, N·mm), n_u values.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub w: Option<Vec<f64>>,
    /// The inputs whose sensitivity spans the controllable internal forces: kq, sigma
    /// or kq,sigma.
    #[arg(long, default_value = "kq,sigma")]
    pub vary: String,
    /// Edges of each spatial contact's linearised friction cone for ε (3 to 64).
    #[arg(long, default_value_t = 8)]
    pub cone_edges: usize,
    /// Relative rank tolerance (singular values above it times the largest count).
    #[arg(long, default_value_t = 1e-9)]
    pub rank_tol: f64,
    /// ε_L∞ is refused (null, with a note) above this many points in the Minkowski sum
    /// of the contacts' primitive sets, ∏ (edges + 1): its hull grows fast in 6-D.
    #[arg(long, default_value_t = 1000)]
    pub linf_max_points: usize,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

/// Run the command; the result is the exit status.
pub fn run(c: AnalyzeCommand, strict: bool) -> Result<i32, Error> {
    let opts = AnalyzeOptions::new(&c.vary, c.cone_edges, c.rank_tol, c.linf_max_points)?;
    let source = match &c.state {
        Some(file) => Source::State(api::read_state(file)?, file.clone()),
        None => Source::Solve(Inputs {
            kq: c.kq,
            sigma: c.sigma,
            w: c.w,
        }),
    };
    let out = graspc_cli::models::with_model(&c.model, AnalyzeJob(source, opts))??;
    if c.json {
        super::print_json_checked(&out, &out.physics, strict)?;
    } else {
        say!("{}{}", table(&out), report::physics_table(&out.physics));
    }
    Ok(super::physics_status(&out.physics, strict))
}

/// `s` padded to `width` columns, combining marks (the tilde of G̃) taking none.
fn pad(s: &str, width: usize) -> String {
    let cols = s
        .chars()
        .filter(|c| !('\u{300}'..='\u{36f}').contains(c))
        .count();
    format!("{s}{}", " ".repeat(width.saturating_sub(cols)))
}

fn num(x: f64) -> String {
    format!("{x:.6e}")
}

fn opt(x: Option<f64>) -> String {
    x.map_or_else(|| "—".to_string(), num)
}

fn vector(v: &[f64]) -> String {
    let s: Vec<String> = v.iter().map(|x| format!("{x:.4}")).collect();
    format!("[{}]", s.join(", "))
}

/// The text report: matrices' ranks, the measures in a table with units, the subspaces
/// and the compliance axes.
pub fn table(a: &Analysis) -> String {
    let mut s = String::new();
    let q = &a.quality;
    let f = &a.internal_forces;
    let _ = writeln!(
        s,
        "model {} ({} code): grasp analysis (docs/analysis.md); length scale L = {} mm, rank tolerance {:.0e} (relative)",
        a.model,
        a.evaluation.name(),
        graspc::num::Num(a.length_scale),
        a.rank_tolerance
    );
    s.push_str(&report::state_table(&a.state));
    let _ = writeln!(
        s,
        "grasp matrix G̃ (scaled, {}×{}): rank {}, singular values {}",
        a.grasp_matrix.nrows(),
        a.grasp_matrix.ncols(),
        a.grasp_matrix_rank,
        vector(&a.grasp_matrix_singular_values)
    );
    let _ = writeln!(
        s,
        "hand Jacobian J̃ (scaled, {}×{}): rank {}, singular values {}",
        a.hand_jacobian.nrows(),
        a.hand_jacobian.ncols(),
        a.hand_jacobian_rank,
        vector(&a.hand_jacobian_singular_values)
    );
    let _ = writeln!(
        s,
        "through the synergies J̃ S̃: singular values {}",
        vector(&a.synergy_jacobian_singular_values)
    );
    let rows: Vec<(&str, String, &str)> = vec![
        (
            "min singular value of G̃",
            num(q.min_singular_value_g),
            "N/N",
        ),
        ("isotropy index σmin/σmax(G̃)", num(q.isotropy_index), "1"),
        (
            "wrench ellipsoid volume",
            num(q.wrench_ellipsoid_volume),
            "N^n_u (scaled wrench)",
        ),
        (
            "min singular value of J̃ S̃",
            num(q.hand_min_singular_value),
            "mm/mm",
        ),
        (
            "distance to singularity σmin(H̃)",
            num(q.singularity_distance),
            "mm/mm",
        ),
        ("uniformity σmax/σmin(H̃)", opt(q.uniformity), "1"),
        ("ε L1 (Σ f_n ≤ 1 N)", num(q.epsilon_l1), "N"),
        ("ε L∞ (each f_n ≤ 1 N)", opt(q.epsilon_linf), "N"),
        (
            "force closure",
            if q.force_closure { "yes" } else { "NO" }.to_string(),
            "",
        ),
    ];
    let _ = writeln!(
        s,
        "quality (torques /L = {} mm; cones with {} edges spatial, exact planar)",
        graspc::num::Num(q.torque_scale),
        q.cone_edges
    );
    let _ = writeln!(s, "     {} {:>14}  unit", pad("measure", 36), "value");
    for (name, v, unit) in rows {
        let line = format!("     {} {v:>14}  {unit}", pad(name, 36));
        let _ = writeln!(s, "{}", line.trim_end());
    }
    let _ = writeln!(
        s,
        "  ε over: {}{}",
        if q.epsilon_contacts.is_empty() {
            "no contact".to_string()
        } else {
            q.epsilon_contacts.join(", ")
        },
        if q.epsilon_excluded.is_empty() {
            String::new()
        } else {
            format!(
                "; excluded: {}",
                q.epsilon_excluded
                    .iter()
                    .map(|e| format!("{} ({})", e.name, e.reason))
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        }
    );
    for n in &q.notes {
        let _ = writeln!(s, "  note: {n}");
    }
    for (name, e) in [
        ("velocity", &q.velocity_ellipsoid),
        ("force", &q.force_ellipsoid),
    ] {
        let _ = writeln!(
            s,
            "manipulability ellipsoid in {name} (rigid form through H̃ = G̃⁺ᵀ J̃ S̃; {}):",
            e.unit
        );
        for (axis, len) in e.axes.iter().zip(&e.lengths) {
            let _ = writeln!(s, "     length {:>14}  axis {}", opt(*len), vector(axis));
        }
    }
    let r = &a.rigid_body_motions;
    let _ = writeln!(
        s,
        "rigid-body motions (null of [−Gᵀ J S] over u, σ): dimension {}  ({})",
        r.dimension,
        r.coordinates.join(", ")
    );
    for b in &r.basis {
        let _ = writeln!(s, "     {}", vector(b));
    }
    let _ = writeln!(
        s,
        "internal forces (null of G): dimension {}  ({})",
        f.dimension,
        f.coordinates.join(", ")
    );
    for b in &f.basis {
        let _ = writeln!(s, "     {}", vector(b));
    }
    let _ = writeln!(
        s,
        "controllable internal forces (range of ∂f/∂({}) at δw = 0): dimension {}, largest angle to null(G) {:.3e} rad",
        f.varied, f.controllable_dimension, f.max_angle_to_null_space
    );
    for (b, c) in f.controllable_basis.iter().zip(&f.controllable_commands) {
        let _ = writeln!(
            s,
            "     δf {}  by δkq {} N·mm/rad, δσ {} rad",
            vector(b),
            vector(&c.kq),
            vector(&c.sigma)
        );
    }
    let c = &a.compliance_axes;
    let _ = writeln!(
        s,
        "principal compliances: translational {} mm/N, rotational {} rad/(N·mm)",
        vector(&c.translational),
        c.rotational
            .iter()
            .map(|x| format!("{x:.4e}"))
            .collect::<Vec<_>>()
            .join(", ")
    );
    for (v, ax) in c.translational.iter().zip(&c.translational_axes) {
        let _ = writeln!(s, "     {v:>12.6e} mm/N along {}", vector(ax));
    }
    for (v, ax) in c.rotational.iter().zip(&c.rotational_axes) {
        let _ = writeln!(s, "     {v:>12.6e} rad/(N·mm) about {}", vector(ax));
    }
    s
}
