//! `graspc preload` and `graspc design-synergy` (issue "From a placed grasp to a held
//! object"): on the shipped `dlr_hit_ii` and on a three-finger hand this test writes and
//! places itself. Every comparison is against single equilibrium solves made here (the
//! library's `compliance`), independent of the optimiser:
//!
//! - the preload's smallest friction margin is at least that of the best point of a grid
//!   over the synergy bounds, at that point's grip (which makes the grid point feasible
//!   for the preload's problem), and re-solving at the answer reproduces its margins;
//! - a naive "close" synergy slips everywhere; the designed synergy then holds;
//! - the answer for six weight orientations holds in all six, checked by six solves;
//! - a pinch with μ = 0.05 whose squeeze bounds cap f_n below W / (2μ) ends with the
//!   named stop `no_valid_grasp` and its best state.

#[path = "common/cli.rs"]
mod cli;

use std::path::{Path, PathBuf};

use cli::{graspc, json, stderr, tmp};
use graspc::api::{ComplianceJob, Inputs, SolveOutput};
use graspc::loaded::LoadedModel;

/// Accuracy of the preload's answer against a feasible point of its own problem: its
/// stop (a predicted gain in the margin below `GAIN_TOLERANCE` = 1e-7) and its grip
/// equality (|Σ f_n − G| ≤ 1e-6 G, where the margin changes by less than its slope
/// × 1e-6 G ≈ 1e-6 here) bound its shortfall at a local optimum by about 1e-6; the
/// grid point is feasible, so the answer may only fall short of it by that.
const OPTIMISER_TOL: f64 = 1e-5;

/// The three-finger hand of this test, written in `dir/hand`: a thumb on the −x side of
/// a 50 mm circle on the palm (two flexion joints) and two fingers at ±35° on the +x side
/// (an abduction joint about z, then two flexion joints), every flexion plane parallel to
/// x–z. The "close" synergy flexes every flexion joint by +1 and leaves the abduction
/// joints: the fingers then push along −x, 35° off their contact normals on a ball
/// between them, and slip for μ = 0.5 (tan 35° / 0.5 = 1.4 before geometry).
fn tri_hand(dir: &Path) -> PathBuf {
    let src = dir.join("hand");
    std::fs::create_dir_all(&src).expect("dir");
    let phi = 35f64.to_radians();
    let fingers = [
        ("th", -0.05, 0.0, std::f64::consts::PI, false),
        ("f0", 0.05 * phi.cos(), 0.05 * phi.sin(), 0.0, true),
        ("f1", 0.05 * phi.cos(), -0.05 * phi.sin(), 0.0, true),
    ];
    let mut links = vec![r#"  <link name="palm"/>"#.to_string()];
    let mut joints = Vec::new();
    let mut names = Vec::new();
    for (n, x, y, yaw, abd) in fingers {
        links.push(format!(r#"  <link name="{n}_base"/>"#));
        joints.push(format!(
            r#"  <joint name="{n}_mount" type="fixed">
    <parent link="palm"/><child link="{n}_base"/>
    <origin xyz="{x:.9} {y:.9} 0" rpy="0 0 {yaw:.15}"/>
  </joint>"#
        ));
        let mut prev = format!("{n}_base");
        if abd {
            links.push(format!(r#"  <link name="{n}_ab"/>"#));
            joints.push(format!(
                r#"  <joint name="{n}_abd" type="revolute">
    <parent link="{prev}"/><child link="{n}_ab"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.0" upper="1.0" effort="1" velocity="1"/>
  </joint>"#
            ));
            prev = format!("{n}_ab");
            names.push(format!("{n}_abd"));
        }
        for l in ["l1", "l2", "tip"] {
            links.push(format!(r#"  <link name="{n}_{l}"/>"#));
        }
        joints.push(format!(
            r#"  <joint name="{n}_j1" type="revolute">
    <parent link="{prev}"/><child link="{n}_l1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-0.3" upper="1.6" effort="1" velocity="1"/>
  </joint>
  <joint name="{n}_j2" type="revolute">
    <parent link="{n}_l1"/><child link="{n}_l2"/>
    <origin xyz="0 0 0.04" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-0.5" upper="2.0" effort="1" velocity="1"/>
  </joint>
  <joint name="{n}_tip_mount" type="fixed">
    <parent link="{n}_l2"/><child link="{n}_tip"/>
    <origin xyz="0 0 0.03" rpy="0 0 0"/>
  </joint>"#
        ));
        names.push(format!("{n}_j1"));
        names.push(format!("{n}_j2"));
    }
    let urdf = format!(
        "<?xml version=\"1.0\"?>\n<robot name=\"tri\">\n{}\n{}\n</robot>\n",
        links.join("\n"),
        joints.join("\n")
    );
    std::fs::write(src.join("tri.urdf"), urdf).expect("urdf");
    let quoted: Vec<String> = names.iter().map(|n| format!("\"{n}\"")).collect();
    let close: Vec<&str> = names
        .iter()
        .map(|n| if n.ends_with("abd") { "[0.0]" } else { "[1.0]" })
        .collect();
    let contacts: String = fingers
        .iter()
        .map(|(n, ..)| {
            format!(
                "\n[[contact]]\nname = \"{n}_pad\"\nlink = \"{n}_tip\"\ntype = \"hard\"\nnormal = [-1.0, 0.0, 0.0]\nfriction = 0.5\nstiffness = 5.0\n"
            )
        })
        .collect();
    let toml = format!(
        r#"description = "three-finger test hand: a thumb and two fingers with parallel flexion planes"
kind = "spatial"
urdf = "tri.urdf"
urdf_length_unit = "m"

[hand]
joints = [{}]
q0 = [{}]

[object]
u0 = [0.0, 0.0, 60.0, 0.0, 0.0, 0.0]

[stiffness]
kq = 300.0
kq_min = 100.0
kq_max = 1000.0

[synergy]
names = ["close"]
matrix = [{}]
sigma_min = [-0.05]
sigma_max = [0.3]
{contacts}"#,
        quoted.join(", "),
        vec!["0.0"; names.len()].join(", "),
        close.join(", ")
    );
    std::fs::write(src.join("model.toml"), toml).expect("model.toml");
    let placed = dir.join("placed");
    let o = graspc(&[
        "place",
        src.to_str().expect("utf-8"),
        "--object",
        "sphere",
        "--radius",
        "30",
        "--center",
        "0,0,60",
        "-o",
        placed.to_str().expect("utf-8"),
    ]);
    assert_eq!(o.status.code(), Some(0), "place: {}", stderr(&o));
    placed
}

/// The placed hand with the designed synergy `squeeze`, in `dir/designed`.
fn designed(dir: &Path, placed: &Path) -> PathBuf {
    let out = dir.join("designed");
    let o = graspc(&[
        "design-synergy",
        placed.to_str().expect("utf-8"),
        "--json",
        "-o",
        out.to_str().expect("utf-8"),
    ]);
    assert_eq!(o.status.code(), Some(0), "design-synergy: {}", stderr(&o));
    let d = json(&o);
    assert_eq!(d["name"], "squeeze");
    // the object stays in place to first order (rounding of a unit-norm column)
    assert!(d["object_motion"].as_f64().expect("motion") < 1e-9, "{d}");
    out
}

/// One solve; `None` when it has no equilibrium.
fn solve(m: &LoadedModel, sigma: &[f64], w: &[f64]) -> Option<SolveOutput> {
    m.run(ComplianceJob(Inputs {
        kq: None,
        sigma: Some(sigma.to_vec()),
        w: Some(w.to_vec()),
    }))
    .expect("the job runs")
    .ok()
    .map(|(o, _)| o)
}

/// The URDF's limits of a model: absolute joint positions and efforts, per joint.
struct Limits {
    q0: Vec<f64>,
    position: Vec<Option<(f64, f64)>>,
    effort: Vec<Option<f64>>,
}

fn limits(dir: &Path) -> Limits {
    let m = graspc::codegen::model::load(dir).expect("the model loads");
    Limits {
        q0: m.q0.clone(),
        position: m.joint_limits.clone(),
        effort: m.joint_efforts.clone(),
    }
}

/// Whether a state keeps every joint inside its URDF position and effort limits.
fn inside(o: &SolveOutput, l: &Limits) -> bool {
    let st = &o.state;
    (0..l.q0.len()).all(|k| {
        let a = l.q0[k] + st.q[k];
        l.position[k].is_none_or(|(lo, hi)| a >= lo && a <= hi)
            && l.effort[k].is_none_or(|e| st.tau[k].abs() <= e)
    })
}

/// The smallest 1 − usage over the closed frictional contacts of a valid grasp; `None`
/// when the grasp is not valid or has no such contact.
fn margin(o: &SolveOutput) -> Option<f64> {
    if !o.physics.valid {
        return None;
    }
    o.physics
        .contacts
        .iter()
        .filter(|c| c.closed.unwrap_or(true) && c.friction_coefficient.is_some())
        .filter_map(|c| c.friction_usage.map(|u| 1.0 - u))
        .reduce(f64::min)
}

/// Σ f_n of the closed contacts.
fn grip(o: &SolveOutput) -> f64 {
    o.physics
        .contacts
        .iter()
        .filter(|c| c.closed.unwrap_or(true))
        .map(|c| c.normal_force)
        .sum()
}

/// The best grid point inside the joint and effort limits: (σ, margin over the unloaded
/// and loaded states, unloaded grip).
fn grid_best(m: &LoadedModel, lim: &Limits, axes: &[Vec<f64>], w: &[f64]) -> (Vec<f64>, f64, f64) {
    let zero = vec![0.0; w.len()];
    let mut points: Vec<Vec<f64>> = vec![Vec::new()];
    for axis in axes {
        points = points
            .iter()
            .flat_map(|p| {
                axis.iter().map(move |&x| {
                    let mut q = p.clone();
                    q.push(x);
                    q
                })
            })
            .collect();
    }
    let mut best: Option<(Vec<f64>, f64, f64)> = None;
    for s in points {
        let (Some(u), Some(l)) = (solve(m, &s, &zero), solve(m, &s, w)) else {
            continue;
        };
        let (Some(a), Some(b)) = (margin(&u), margin(&l)) else {
            continue;
        };
        if !inside(&u, lim) || !inside(&l, lim) {
            continue;
        }
        let t = a.min(b);
        if best.as_ref().is_none_or(|(_, bt, _)| t > *bt) {
            best = Some((s, t, grip(&u)));
        }
    }
    best.expect("some grid point holds")
}

fn linspace(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|k| lo + (hi - lo) * k as f64 / (n - 1) as f64)
        .collect()
}

fn csv(v: &[f64]) -> String {
    v.iter()
        .map(|x| format!("{x:e}"))
        .collect::<Vec<_>>()
        .join(",")
}

fn numbers(v: &serde_json::Value) -> Vec<f64> {
    v.as_array()
        .expect("array")
        .iter()
        .map(|x| x.as_f64().expect("number"))
        .collect()
}

/// The answer's margins re-solved: every wrench's equilibrium at the answer's inputs
/// reproduces the reported per-contact margins (to 1e-9: the same equilibrium, solved
/// again from the model's start).
fn check_resolved(m: &LoadedModel, out: &serde_json::Value) {
    let sigma = numbers(&out["state"]["sigma"]);
    let kq = numbers(&out["state"]["kq"]);
    for wm in out["margins"].as_array().expect("margins") {
        let w = numbers(&wm["w"]);
        let o = m
            .run(ComplianceJob(Inputs {
                kq: Some(kq.clone()),
                sigma: Some(sigma.clone()),
                w: Some(w),
            }))
            .expect("job")
            .expect("solves")
            .0;
        assert_eq!(o.physics.valid, wm["valid"].as_bool().expect("valid"));
        for (c, r) in o
            .physics
            .contacts
            .iter()
            .zip(wm["contacts"].as_array().expect("c"))
        {
            if let Some(fm) = r["friction_margin"].as_f64() {
                let again = 1.0 - c.friction_usage.expect("usage");
                assert!((again - fm).abs() < 1e-9, "{}: {again} vs {fm}", c.name);
            }
        }
    }
}

/// `preload MODEL --w W --sigma START --grip G --json` at the grid's best point's grip
/// G: it converges to a valid grasp whose smallest margin is at least the grid point's
/// (feasible for the preload's problem) less [`OPTIMISER_TOL`]; the JSON answer.
fn preload_at_grid_grip(
    model: &str,
    w: &[f64],
    start: &str,
    (s, t, g): (&[f64], f64, f64),
) -> serde_json::Value {
    let o = graspc(&[
        "preload",
        model,
        "--w",
        &csv(w),
        "--sigma",
        start,
        "--grip",
        &format!("{g:e}"),
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let out = json(&o);
    assert_eq!(out["stop_reason"], "converged");
    assert_eq!(out["valid"], true);
    let got = out["min_friction_margin"].as_f64().expect("margin");
    assert!(
        got >= t - OPTIMISER_TOL,
        "preload {got} below the grid's best {t} at σ = {s:?}, grip {g} N"
    );
    out
}

#[test]
fn dlr_preload_beats_the_grid_at_its_grip_and_reproduces() {
    let m = LoadedModel::load("dlr_hit_ii").expect("dlr_hit_ii");
    let w = [0.0, 0.0, -0.1, 0.0, 0.0, 0.0];
    // σ bounds [-0.12, 1.6]; grid points past a URDF joint or effort limit are left out
    let lim = limits(&Path::new(env!("CARGO_MANIFEST_DIR")).join("models/dlr_hit_ii"));
    let (s, t, g) = grid_best(&m, &lim, &[linspace(-0.12, 1.6, 87)], &w);
    assert!(t > 0.0, "the grid holds somewhere: {t}");
    let out = preload_at_grid_grip("dlr_hit_ii", &w, "0.1", (&s, t, g));
    assert!((out["grip"].as_f64().expect("grip") - g).abs() <= 1e-6 * g);
    assert!(!out["history"].as_array().expect("history").is_empty());
    check_resolved(&m, &out);
}

#[test]
fn naive_close_slips_then_the_designed_synergy_holds() {
    let dir = tmp("preload", "tri");
    let placed = tri_hand(&dir);
    let w = [0.0, 0.0, -0.3, 0.0, 0.0, 0.0];
    // the close synergy slips everywhere in its bounds (checked by solves, not by the
    // optimiser): no grid point is a valid grasp under the weight
    let naive = LoadedModel::load(placed.to_str().expect("utf-8")).expect("placed");
    for s in linspace(-0.05, 0.3, 36) {
        if let Some(o) = solve(&naive, &[s], &w) {
            assert!(margin(&o).is_none(), "close holds at σ = {s}");
        }
    }
    // … and preload says so with its named stop (exit 4), the best state shown
    let o = graspc(&[
        "preload",
        placed.to_str().expect("utf-8"),
        "--w",
        &csv(&w),
        "--sigma",
        "0.1",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(4), "{}", stderr(&o));
    let out = json(&o);
    assert_eq!(out["stop_reason"], "no_valid_grasp");
    assert_eq!(out["error"]["kind"], "no_valid_grasp");
    assert!(out["state"]["sigma"].is_array());

    let designed = designed(&dir, &placed);
    let m = LoadedModel::load(designed.to_str().expect("utf-8")).expect("designed");
    let lim = limits(&designed);
    let (s, t, g) = grid_best(
        &m,
        &lim,
        &[linspace(-0.05, 0.3, 15), linspace(0.0, 0.2, 21)],
        &w,
    );
    let out = preload_at_grid_grip(designed.to_str().expect("utf-8"), &w, "0,0.05", (&s, t, g));
    assert!(out["min_friction_margin"].as_f64().expect("margin") > 0.0);
    check_resolved(&m, &out);
}

#[test]
fn the_answer_for_six_weight_orientations_holds_in_all_six() {
    let dir = tmp("preload", "six");
    let placed = tri_hand(&dir);
    let designed = designed(&dir, &placed);
    // a 0.1 N weight along ±x, ±y, ±z of {A}
    let weight = 0.1;
    let mut set = Vec::new();
    for axis in 0..3 {
        for sign in [1.0, -1.0] {
            let mut w = vec![0.0; 6];
            w[axis] = sign * weight;
            set.push(w);
        }
    }
    let file = dir.join("wrenches.json");
    std::fs::write(&file, serde_json::to_string(&set).expect("json")).expect("write");
    let o = graspc(&[
        "preload",
        designed.to_str().expect("utf-8"),
        "--wrench-set",
        file.to_str().expect("utf-8"),
        "--sigma",
        "0,0.05",
        // the default grip, 2 × 0.1 N / μ, does not hold a sideways weight on this hand
        "--grip",
        "2",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let out = json(&o);
    assert_eq!(out["stop_reason"], "converged");
    let binding = out["binding_wrench"].as_str().expect("binding wrench");
    assert!(
        binding.starts_with("wrench_") || binding == "unloaded",
        "{binding}"
    );
    let sigma = numbers(&out["state"]["sigma"]);
    let m = LoadedModel::load(designed.to_str().expect("utf-8")).expect("designed");
    let mut worst = f64::INFINITY;
    for w in &set {
        let o = solve(&m, &sigma, w).expect("an equilibrium under every orientation");
        let t = margin(&o).unwrap_or_else(|| panic!("slips under {w:?}"));
        worst = worst.min(t);
    }
    let reported = out["min_friction_margin"].as_f64().expect("margin");
    // the reported margin is the worst over the six and the unloaded state
    assert!(worst >= reported - 1e-9, "{worst} vs {reported}");
    check_resolved(&m, &out);
}

#[test]
fn a_slippery_pinch_under_gravity_ends_with_the_named_stop() {
    // planar two-finger pinch: prismatic fingers at x = ∓20 mm closing along ±x, hard
    // bilateral contacts of 10 N/mm, joints of 2 N/mm, μ = 0.05; squeeze σ ∈ [0, 1] mm
    // gives f_n ≤ (1/(1/10 + 1/2)) × 1 mm ≈ 1.7 N, far below W / (2μ) = 10 N for the
    // W = 1 N weight along −y: it cannot hold
    let dir = tmp("preload", "pinch");
    let urdf = r#"<robot name="pinch">
  <link name="palm"/><link name="lf"/><link name="rf"/>
  <joint name="left" type="prismatic">
    <parent link="palm"/><child link="lf"/>
    <origin xyz="-20 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-10" upper="10" effort="100" velocity="1"/>
  </joint>
  <joint name="right" type="prismatic">
    <parent link="palm"/><child link="rf"/>
    <origin xyz="20 0 0" rpy="0 0 0"/><axis xyz="-1 0 0"/>
    <limit lower="-10" upper="10" effort="100" velocity="1"/>
  </joint>
</robot>
"#;
    std::fs::write(dir.join("pinch.urdf"), urdf).expect("urdf");
    let toml = r#"kind = "planar"
urdf = "pinch.urdf"
urdf_length_unit = "mm"

[hand]
joints = ["left", "right"]
q0 = [0.0, 0.0]

[object]
u0 = [0.0, 0.0, 0.0]

[stiffness]
kq = 2.0
kq_min = 0.5
kq_max = 50.0

[synergy]
names = ["squeeze"]
matrix = [[1.0], [1.0]]
sigma_min = [0.0]
sigma_max = [1.0]

[[contact]]
name = "tip_l"
link = "lf"
type = "hard"
normal = [1.0, 0.0]
friction = 0.05
stiffness = 10.0

[[contact]]
name = "tip_r"
link = "rf"
type = "hard"
normal = [-1.0, 0.0]
friction = 0.05
stiffness = 10.0
"#;
    std::fs::write(dir.join("model.toml"), toml).expect("model");
    let o = graspc(&[
        "preload",
        dir.to_str().expect("utf-8"),
        "--w",
        "0,-1,0",
        "--sigma",
        "0.5",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(4), "{}", stderr(&o));
    let out = json(&o);
    assert_eq!(out["stop_reason"], "no_valid_grasp");
    assert_eq!(out["converged"], false);
    assert_eq!(out["valid"], false);
    // the best state: the squeeze at its bound (the most normal force there is)
    let s = numbers(&out["state"]["sigma"])[0];
    assert!(s > 0.9, "{s}");
    assert!(out["min_friction_margin"].as_f64().expect("margin") < 0.0);
}

#[test]
fn bad_preload_input_is_named() {
    let dir = tmp("preload", "bad");
    let file = dir.join("w.json");
    std::fs::write(&file, "[[0, 0, 1]]").expect("write");
    let o = graspc(&[
        "preload",
        "dlr_hit_ii",
        "--wrench-set",
        file.to_str().expect("utf-8"),
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        json(&o)["error"]["message"]
            .as_str()
            .expect("message")
            .contains("n_u = 6")
    );
    std::fs::write(&file, "{\"w\": [1]}").expect("write");
    let o = graspc(&[
        "preload",
        "dlr_hit_ii",
        "--wrench-set",
        file.to_str().expect("utf-8"),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("a JSON list of wrenches"),
        "{}",
        stderr(&o)
    );
    // more wrenches than the bound: refused before any solve
    let many = vec![vec![0.0; 6]; graspc::preload::MAX_WRENCHES + 1];
    std::fs::write(&file, serde_json::to_string(&many).expect("json")).expect("write");
    let o = graspc(&[
        "preload",
        "dlr_hit_ii",
        "--wrench-set",
        file.to_str().expect("utf-8"),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("more than the 1000"), "{}", stderr(&o));
    let o = graspc(&["preload", "dlr_hit_ii", "--vary", "kq"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("does not squeeze"), "{}", stderr(&o));
    let o = graspc(&["preload", "dlr_hit_ii", "--grip", "-1", "--sigma", "0.1"]);
    assert_eq!(o.status.code(), Some(2));
    let o = graspc(&["design-synergy", "dlr_hit_ii", "--name", "close"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("already has a synergy"),
        "{}",
        stderr(&o)
    );
}

/// README's and docs/cli.md's preload example prints what graspc prints.
#[test]
fn the_documented_example_is_what_graspc_prints() {
    let o = graspc(&[
        "preload",
        "dlr_hit_ii",
        "--w",
        "0,0,-0.1,0,0,0",
        "--sigma",
        "0.1",
        "--grip",
        "2",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let out = String::from_utf8_lossy(&o.stdout);
    let head: Vec<&str> = out.lines().take(4).collect();
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    for doc in ["README.md", "docs/cli.md"] {
        let text = std::fs::read_to_string(root.join(doc)).expect("doc");
        let block = text
            .split(
                "$ graspc preload dlr_hit_ii --w 0,0,-0.1,0,0,0 --sigma 0.1 --grip 2 | head -4\n",
            )
            .nth(1)
            .unwrap_or_else(|| panic!("{doc} shows the example"));
        let shown: Vec<&str> = block.lines().take(4).collect();
        assert_eq!(shown, head, "{doc}");
    }
}

/// `preload -o` writes `[operating] sigma`; every command then starts there, reached by
/// continuation from the unloaded start: `compliance` answers the equilibrium a direct
/// solve at that σ finds (to 1e-9), `analyze` and a regulation's first state start there,
/// and `--from-unloaded` starts at σ = 0.
#[test]
fn the_operating_state_written_by_preload_is_where_commands_start() {
    let dir = tmp("preload", "operating");
    let placed = tri_hand(&dir);
    let designed = designed(&dir, &placed);
    let op = dir.join("operating");
    let o = graspc(&[
        "preload",
        designed.to_str().expect("utf-8"),
        "--w",
        "0,0,-0.3,0,0,0",
        "--sigma",
        "0,0.05",
        "-o",
        op.to_str().expect("utf-8"),
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let answer = numbers(&json(&o)["state"]["sigma"]);
    let text = std::fs::read_to_string(op.join("model.toml")).expect("model.toml");
    assert!(text.contains("[operating]"), "{text}");
    let p = op.to_str().expect("utf-8");
    let c = json(&graspc(&["compliance", p, "--json"]));
    let sigma = numbers(&c["state"]["sigma"]);
    for (a, b) in sigma.iter().zip(&answer) {
        assert!((a - b).abs() < 1e-15, "{sigma:?} vs {answer:?}");
    }
    let direct = json(&graspc(&[
        "compliance",
        p,
        "--from-unloaded",
        "--sigma",
        &csv(&answer),
        "--json",
    ]));
    for key in ["u", "q", "f"] {
        let (a, b) = (numbers(&c["state"][key]), numbers(&direct["state"][key]));
        for (x, y) in a.iter().zip(&b) {
            assert!((x - y).abs() < 1e-9, "{key}: {a:?} vs {b:?}");
        }
    }
    let unloaded = json(&graspc(&["compliance", p, "--from-unloaded", "--json"]));
    assert!(
        numbers(&unloaded["state"]["sigma"])
            .iter()
            .all(|&x| x == 0.0)
    );
    let a = json(&graspc(&["analyze", p, "--json"]));
    assert_eq!(numbers(&a["state"]["sigma"]), sigma);
    // a sweep's base is the operating state too (a case that gives only w)
    let cases = dir.join("cases.jsonl");
    std::fs::write(&cases, "{\"w\": [0, 0, 0, 0, 0, 0]}\n").expect("cases");
    for (flag, expected) in [
        (None, sigma.clone()),
        (Some("--from-unloaded"), vec![0.0; 2]),
    ] {
        let mut args = vec!["sweep", p, "--cases", cases.to_str().expect("utf-8")];
        args.extend(flag);
        let o = graspc(&args);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        let line: serde_json::Value =
            serde_json::from_slice(o.stdout.split(|&b| b == b'\n').next().expect("a line"))
                .expect("JSON line");
        assert_eq!(numbers(&line["state"]["sigma"]), expected, "{flag:?}");
    }
    // a regulation towards the operating state's own C_g starts (and stays) there
    let target = dir.join("target.json");
    std::fs::write(&target, c["compliance"].to_string()).expect("target");
    let r = graspc(&[
        "regulate",
        p,
        "--vary",
        "sigma",
        "--target",
        target.to_str().expect("utf-8"),
        "--json",
    ]);
    let r = json(&r);
    assert_eq!(
        numbers(&r["history"][0]["sigma"]),
        sigma,
        "{}",
        r["history"][0]
    );
    // an operating σ outside the bounds is named
    let bad = dir.join("bad");
    std::fs::create_dir_all(&bad).expect("dir");
    for f in std::fs::read_dir(&op).expect("dir") {
        let f = f.expect("entry").path();
        if f.is_file() {
            std::fs::copy(&f, bad.join(f.file_name().expect("name"))).expect("copy");
        }
    }
    let t = text.replace(
        &format!(
            "sigma = [{}]",
            answer
                .iter()
                .map(|x| format!("{x:?}"))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        "sigma = [0.0, 5.0]",
    );
    assert_ne!(t, text, "the test rewrites [operating] sigma");
    std::fs::write(bad.join("model.toml"), t).expect("write");
    let o = graspc(&["compliance", bad.to_str().expect("utf-8")]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("operating.sigma[1]"), "{}", stderr(&o));
}
