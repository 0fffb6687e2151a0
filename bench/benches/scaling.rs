//! How cost grows with the hand: synthetic spatial hands of F fingers (3 to 20) with J
//! revolute joints each (3 or 5), hard frictional contacts at the fingertips, one
//! synergy that closes every joint, loaded from a directory (the interpreter: a hand
//! that is not compiled in; the kernel through the just-in-time path too, with its
//! compile time). Per hand, in one process: the kernel (E + Φ_d* + Φ_i*, one
//! evaluation), one inner solve (from the unstrained start to σ = 0.05 rad), the tangent
//! and C_g with the block elimination and with the dense LU, and one regulation of k_q
//! towards the C_g at 1.2 k_q0 (at most 50 outer iterations; its cost per outer iteration
//! is what is plotted). Each figure is the median of repeated runs (at least 5,
//! and at least 0.3 s of them). Written to `target/scaling/scaling.json` and plotted
//! (time against n_d, log-log, with each series' fitted exponent) to
//! `target/scaling/scaling.svg`.
//!
//! Two fingers are not in the range: two hard contacts leave the object's rotation about
//! the line through them free, so Φ_d* is singular (a real two-finger grasp needs soft
//! contacts or a palm).
//!
//! `cargo bench -p graspc-bench --bench scaling` (outside CI: the largest hands take
//! minutes).

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use graspc::runtime::nalgebra::{DMatrix, DefaultAllocator, OMatrix, OVector, U1};
use graspc::runtime::{
    Chart, Factorisation, GraspModel, InnerOptions, ModelAllocator, Point, RegulateOptions,
    TangentOptions, Vary, compliance, regulate, solve_equilibrium, tangent_with,
};
use plotters::prelude::*;

/// Link length, mm.
const LINK: f64 = 20.0;
/// Radius of the fingers' bases around the object's centre, mm.
const BASE: f64 = 120.0;

/// The URDF and model file of a hand with `f` fingers of `j` joints, into `dir`.
fn write_hand(dir: &Path, f: usize, j: usize) {
    std::fs::create_dir_all(dir).expect("hand directory");
    let mut urdf = String::from(
        "<?xml version=\"1.0\"?>\n<robot name=\"synthetic\">\n<link name=\"palm\"/>\n",
    );
    let mut joints = Vec::new();
    let mut contacts = String::new();
    for i in 0..f {
        let th = 2.0 * std::f64::consts::PI * i as f64 / f as f64;
        for k in 0..j {
            let (name, child) = (format!("f{i}_j{k}"), format!("f{i}_l{k}"));
            let parent = if k == 0 {
                "palm".to_string()
            } else {
                format!("f{i}_l{}", k - 1)
            };
            // the first joint at the base, facing the centre; the others one link on
            let origin = if k == 0 {
                format!(
                    "xyz=\"{} {} 0\" rpy=\"0 0 {}\"",
                    BASE * th.cos(),
                    BASE * th.sin(),
                    th + std::f64::consts::PI
                )
            } else {
                format!("xyz=\"{LINK} 0 0\"")
            };
            urdf += &format!(
                "<link name=\"{child}\"/>\n<joint name=\"{name}\" type=\"revolute\"><parent link=\"{parent}\"/><child link=\"{child}\"/><origin {origin}/><axis xyz=\"0 1 0\"/><limit lower=\"-3\" upper=\"3\" effort=\"100\" velocity=\"1\"/></joint>\n"
            );
            joints.push(name);
        }
        contacts += &format!(
            "[[contact]]\nname = \"f{i}_tip\"\nlink = \"f{i}_l{}\"\ntype = \"hard\"\nnormal = [0.0, 0.0, 1.0]\nfriction = 0.5\nstiffness = [5.0, 5.0, 8.0]\nxyz = [{LINK}, 0.0, 0.0]\nrpy = [0.0, 1.5707963267948966, 0.0]\n\n",
            j - 1
        );
    }
    urdf += "</robot>\n";
    std::fs::write(dir.join("hand.urdf"), urdf).expect("urdf");
    let n = f * j;
    let quoted: Vec<String> = joints.iter().map(|s| format!("\"{s}\"")).collect();
    // a slight curl, so that no finger is straight (a straight chain cannot move its
    // tip along itself)
    let q0: Vec<String> = (0..n).map(|_| "0.15".to_string()).collect();
    // −1: the tips move inwards and push (every contact inside its cone at σ = 0.05)
    let rows: Vec<&str> = (0..n).map(|_| "[-1.0]").collect();
    let model = format!(
        "description = \"synthetic hand: {f} fingers of {j} joints\"\nkind = \"spatial\"\nurdf = \"hand.urdf\"\nurdf_length_unit = \"mm\"\n\n[hand]\njoints = [{}]\nq0 = [{}]\n\n[object]\nu0 = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]\n\n[stiffness]\nkq = 300.0\nkq_min = 100.0\nkq_max = 2000.0\n\n[synergy]\nnames = [\"close\"]\nmatrix = [{}]\n\n{contacts}",
        quoted.join(", "),
        q0.join(", "),
        rows.join(", ")
    );
    std::fs::write(dir.join("model.toml"), model).expect("model file");
}

/// Median seconds of `f` over at least `min_runs` runs and at least 0.3 s.
fn median_secs(min_runs: usize, mut f: impl FnMut()) -> f64 {
    let mut t = Vec::new();
    let start = Instant::now();
    while t.len() < min_runs || start.elapsed() < Duration::from_millis(300) {
        let s = Instant::now();
        f();
        t.push(s.elapsed().as_secs_f64());
        if t.len() >= 1000 {
            break;
        }
    }
    t.sort_by(f64::total_cmp);
    t[t.len() / 2]
}

/// One hand's figures.
#[derive(serde::Serialize)]
struct Row {
    fingers: usize,
    joints_per_finger: usize,
    n_d: usize,
    n_i: usize,
    kernel_s: f64,
    inner_solve_s: f64,
    inner_iterations: usize,
    tangent_cg_block_s: f64,
    tangent_cg_dense_s: f64,
    regulation_s: f64,
    regulation_outer_iterations: usize,
    regulation_stop: String,
    regulation_per_outer_s: f64,
    /// The same hand through the just-in-time path: compiling its tapes, and its kernel.
    jit_compile_s: f64,
    jit_kernel_s: f64,
}

/// The unstrained start `measure` solves from: φ_d at the model's initial values,
/// k_q = k_q0, σ_1 = 0.05 rad (the other σ 0).
fn unstrained_start<M: GraspModel>(m: &M) -> Point<M::D, M::I>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let dims = m.dims();
    let (d, i) = (m.dim_d(), m.dim_i());
    let mut phi_d = OVector::<f64, M::D>::zeros_generic(d, U1);
    m.initial_phi_d(&mut phi_d);
    let mut phi_i = OVector::<f64, M::I>::zeros_generic(i, U1);
    let [_, k0, s0] = dims.i_offsets();
    phi_i.as_mut_slice()[k0..s0].copy_from_slice(m.kq0());
    phi_i[s0] = 0.05;
    Point::new(Chart::initial(m), phi_d, phi_i)
}

/// The kernel alone (E + Φ_d* + Φ_i*, one evaluation) at `at`, median seconds.
fn kernel_at<M: GraspModel>(m: &M, at: &Point<M::D, M::I>) -> f64
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let (d, i) = (m.dim_d(), m.dim_i());
    let mut e = OVector::<f64, M::D>::zeros_generic(d, U1);
    let mut jd = OMatrix::<f64, M::D, M::D>::zeros_generic(d, d);
    let mut ji = OMatrix::<f64, M::D, M::I>::zeros_generic(d, i);
    median_secs(5, || {
        m.evaluate(
            &at.chart,
            std::hint::black_box(&at.phi_d),
            &at.phi_i,
            &mut e,
            Some((&mut jd, &mut ji)),
        )
    })
}

/// The kernel alone at the equilibrium of the inner solve `measure` times (the same
/// start and solve).
fn kernel_secs<M: GraspModel>(m: &M) -> f64
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let mut solved = unstrained_start(m);
    let rep = solve_equilibrium(m, &mut solved, &InnerOptions::default()).expect("inner solve");
    assert!(rep.converged(), "{:?}", rep.stop);
    kernel_at(m, &solved)
}

fn measure<M: GraspModel>(m: &M, fingers: usize, joints: usize) -> Row
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let dims = m.dims();
    let start = unstrained_start(m);
    // one inner solve from the unstrained start
    let mut solved = start.clone();
    let rep = solve_equilibrium(m, &mut solved, &InnerOptions::default()).expect("inner solve");
    assert!(rep.converged(), "{fingers}×{joints}: {:?}", rep.stop);
    let inner_iterations = rep.iterations;
    let inner_solve_s = median_secs(5, || {
        let mut p = start.clone();
        let _ = solve_equilibrium(m, &mut p, &InnerOptions::default());
    });
    // the kernel at the equilibrium
    let kernel_s = kernel_at(m, &solved);
    // the tangent and C_g, block elimination and dense LU
    let tc = |factorisation| {
        let opts = TangentOptions {
            factorisation,
            ..Default::default()
        };
        median_secs(5, || {
            let t = tangent_with(m, &solved, &opts).expect("tangent");
            std::hint::black_box(compliance(m, &t));
        })
    };
    let tangent_cg_block_s = tc(Factorisation::Block);
    let tangent_cg_dense_s = tc(Factorisation::Dense);
    // k_q towards the C_g at 1.2 k_q0 (reachable), from the solved state
    let mut at = solved.clone();
    let [_, k0, s0] = dims.i_offsets();
    for k in k0..s0 {
        at.phi_i[k] *= 1.2;
    }
    solve_equilibrium(m, &mut at, &InnerOptions::default()).expect("solve at 1.2 k_q0");
    let c = compliance(
        m,
        &tangent_with(m, &at, &TangentOptions::default()).expect("tangent"),
    );
    let target = DMatrix::from_column_slice(6, 6, c.as_slice());
    // at most 50 outer iterations: the figure that grows with the hand is the cost of
    // one (reported beside the whole run and its stop)
    let opts = RegulateOptions {
        max_iter: 50,
        ..Default::default()
    };
    let rep = regulate(m, &solved, &target, Vary::Kq, None, &opts).expect("regulation");
    let regulation_s = median_secs(3, || {
        let _ = regulate(m, &solved, &target, Vary::Kq, None, &opts);
    });
    Row {
        fingers,
        joints_per_finger: joints,
        n_d: dims.n_d(),
        n_i: dims.n_i(),
        kernel_s,
        inner_solve_s,
        inner_iterations,
        tangent_cg_block_s,
        tangent_cg_dense_s,
        regulation_s,
        regulation_outer_iterations: rep.outer_iterations,
        regulation_stop: rep.stop.name().to_string(),
        regulation_per_outer_s: regulation_s / rep.outer_iterations.max(1) as f64,
        jit_compile_s: 0.0,
        jit_kernel_s: 0.0,
    }
}

/// The least-squares slope of log y against log x.
fn exponent(x: &[f64], y: &[f64]) -> f64 {
    let lx: Vec<f64> = x.iter().map(|v| v.ln()).collect();
    let ly: Vec<f64> = y.iter().map(|v| v.ln()).collect();
    let n = lx.len() as f64;
    let (mx, my) = (lx.iter().sum::<f64>() / n, ly.iter().sum::<f64>() / n);
    let sxy: f64 = lx.iter().zip(&ly).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = lx.iter().map(|a| (a - mx) * (a - mx)).sum();
    sxy / sxx
}

fn plot(rows: &[Row], path: &Path) -> Vec<(String, f64)> {
    type Pick = fn(&Row) -> f64;
    let series: [(&str, Pick, RGBColor); 6] = [
        ("kernel", |r| r.kernel_s, RGBColor(0x00, 0x72, 0xb2)),
        (
            "kernel (JIT)",
            |r| r.jit_kernel_s,
            RGBColor(0x56, 0xb4, 0xe9),
        ),
        (
            "inner solve",
            |r| r.inner_solve_s,
            RGBColor(0xd5, 0x5e, 0x00),
        ),
        (
            "tangent + C_g (block)",
            |r| r.tangent_cg_block_s,
            RGBColor(0x00, 0x9e, 0x73),
        ),
        (
            "tangent + C_g (dense LU)",
            |r| r.tangent_cg_dense_s,
            RGBColor(0xcc, 0x79, 0xa7),
        ),
        (
            "regulation of k_q, per outer iteration",
            |r| r.regulation_per_outer_s,
            RGBColor(0x00, 0x00, 0x00),
        ),
    ];
    let x: Vec<f64> = rows.iter().map(|r| r.n_d as f64).collect();
    let (xmin, xmax) = (
        x.iter().copied().fold(f64::INFINITY, f64::min),
        x.iter().copied().fold(0.0, f64::max),
    );
    let all: Vec<f64> = series
        .iter()
        .flat_map(|(_, f, _)| rows.iter().map(f))
        .collect();
    let (ymin, ymax) = (
        all.iter().copied().fold(f64::INFINITY, f64::min),
        all.iter().copied().fold(0.0, f64::max),
    );
    let root = SVGBackend::new(path, (900, 600)).into_drawing_area();
    root.fill(&WHITE).expect("plot");
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "graspc: cost against n_d (synthetic hands, 3–20 fingers; thick: 3 joints a finger, thin: 5; interpreted, the kernel also JIT-compiled)",
            ("sans-serif", 17),
        )
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(
            (xmin * 0.9..xmax * 1.1).log_scale(),
            (ymin * 0.5..ymax * 2.0).log_scale(),
        )
        .expect("plot");
    chart
        .configure_mesh()
        .x_desc("n_d (dependent variables)")
        .y_desc("seconds (median)")
        .draw()
        .expect("plot");
    let mut fits = Vec::new();
    for (name, f, colour) in series {
        let y: Vec<f64> = rows.iter().map(f).collect();
        let b = exponent(&x, &y);
        fits.push((name.to_string(), b));
        for j in [3, 5] {
            let pts: Vec<(f64, f64)> = rows
                .iter()
                .filter(|r| r.joints_per_finger == j)
                .map(|r| (r.n_d as f64, f(r)))
                .collect();
            let style = ShapeStyle::from(&colour).stroke_width(if j == 3 { 2 } else { 1 });
            let s = chart
                .draw_series(LineSeries::new(pts, style))
                .expect("plot");
            if j == 3 {
                s.label(format!("{name} (exponent {b:.2})"))
                    .legend(move |(x, y)| {
                        PathElement::new(
                            vec![(x, y), (x + 20, y)],
                            ShapeStyle::from(&colour).stroke_width(2),
                        )
                    });
            }
        }
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .expect("plot");
    root.present().expect("plot");
    fits
}

fn main() {
    // `cargo bench` passes `--bench`; a filter is not supported (every size runs)
    let out = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/scaling");
    let mut rows = Vec::new();
    for j in [3, 5] {
        for f in [3, 4, 6, 8, 12, 16, 20] {
            let dir = out.join(format!("hand_{f}x{j}"));
            write_hand(&dir, f, j);
            let m = graspc::InterpretedModel::load(&dir).expect("synthetic hand loads");
            let mut r = measure(&m, f, j);
            // the JIT: its compile (uncached) and its kernel at the same state
            let started = Instant::now();
            let k = graspc::jit::GraspKernels::new(m.interpreted()).expect("the JIT compiles it");
            r.jit_compile_s = started.elapsed().as_secs_f64();
            let jm = m.with_kernels(std::sync::Arc::new(k));
            r.jit_kernel_s = kernel_secs(&jm);
            println!(
                "{f:2} fingers × {j} joints: JIT compile {:.3e} s, kernel {:.3e} s ({:.1}× the interpreter's)",
                r.jit_compile_s,
                r.jit_kernel_s,
                r.kernel_s / r.jit_kernel_s
            );
            println!(
                "{f:2} fingers × {j} joints: n_d {:4}, kernel {:.3e} s, inner solve {:.3e} s ({} it.), tangent + C_g block {:.3e} s / dense {:.3e} s, regulation {:.3e} s ({} outer, {}; {:.3e} s each)",
                r.n_d,
                r.kernel_s,
                r.inner_solve_s,
                r.inner_iterations,
                r.tangent_cg_block_s,
                r.tangent_cg_dense_s,
                r.regulation_s,
                r.regulation_outer_iterations,
                r.regulation_stop,
                r.regulation_per_outer_s
            );
            rows.push(r);
        }
    }
    let fits = plot(&rows, &out.join("scaling.svg"));
    for (name, b) in &fits {
        println!("fitted exponent of {name}: {b:.2}");
    }
    let json = serde_json::json!({ "rows": rows, "exponents": fits.iter().map(|(n, b)| serde_json::json!({"series": n, "exponent": b})).collect::<Vec<_>>() });
    std::fs::write(
        out.join("scaling.json"),
        serde_json::to_string_pretty(&json).expect("json"),
    )
    .expect("write json");
    println!("wrote {}", out.join("scaling.svg").display());
}
