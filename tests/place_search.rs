//! `graspc place --top K` as a grasp search, on a four-finger test hand this file writes
//! with STL meshes in a ROS package found only through `--package-path`: the best
//! solution is collision-free, its pads face the ball and its fingers oppose; a ball too
//! small for the hand's wide pads gives only solutions whose pads interpenetrate, each
//! listed with its collisions and none accepted.

use std::path::{Path, PathBuf};

#[path = "common/cli.rs"]
mod cli;
#[path = "common/mesh.rs"]
mod mesh;
use mesh::{binary_stl, box_triangles};

/// Write the hand: the package `ff_hand` (meshes only) under `root/pkgs/ff_hand`, the
/// model directory `root/hand` (URDF and model.toml). Four fingers on a 50 mm circle
/// (the layout of tests/data/four_finger), each a 40 mm and a 30 mm link; every link
/// a box `pad_width` wide that lies behind the finger's pad plane (local x ∈ [0, 10] mm,
/// the pad facing −x), so a pad touching the ball is tangent to it.
fn write_hand(root: &Path, pad_width: f64) -> PathBuf {
    let pkg = root.join("pkgs/ff_hand");
    std::fs::create_dir_all(pkg.join("meshes")).unwrap();
    std::fs::write(
        pkg.join("package.xml"),
        "<package format=\"3\"><name>ff_hand</name></package>\n",
    )
    .unwrap();
    let w = 0.5e-3 * pad_width;
    std::fs::write(
        pkg.join("meshes/l1.stl"),
        binary_stl(&box_triangles([0.0, -w, 0.0], [0.01, w, 0.04])),
    )
    .unwrap();
    std::fs::write(
        pkg.join("meshes/l2.stl"),
        binary_stl(&box_triangles([0.0, -w, 0.0], [0.01, w, 0.03])),
    )
    .unwrap();
    let hand = root.join("hand");
    std::fs::create_dir_all(&hand).unwrap();
    let mut urdf = String::from(
        "<?xml version=\"1.0\"?>\n<robot name=\"ff\">\n  <link name=\"palm\"><collision><origin xyz=\"0 0 -0.005\"/><geometry><box size=\"0.12 0.12 0.01\"/></geometry></collision></link>\n",
    );
    for f in 0..4 {
        let a = f as f64 * std::f64::consts::FRAC_PI_2;
        let (s, c) = a.sin_cos();
        let mesh = |m: &str| {
            format!(
                "<collision><geometry><mesh filename=\"package://ff_hand/meshes/{m}.stl\"/></geometry></collision>"
            )
        };
        urdf.push_str(&format!(
            r#"  <link name="f{f}_base"/>
  <link name="f{f}_l1">{}</link>
  <link name="f{f}_l2">{}</link>
  <link name="f{f}_tip"/>
  <joint name="f{f}_mount" type="fixed"><parent link="palm"/><child link="f{f}_base"/><origin xyz="{} {} 0" rpy="0 0 {a}"/></joint>
  <joint name="f{f}_j1" type="revolute"><parent link="f{f}_base"/><child link="f{f}_l1"/><axis xyz="0 -1 0"/><limit lower="-0.3" upper="1.6" effort="1" velocity="1"/></joint>
  <joint name="f{f}_j2" type="revolute"><parent link="f{f}_l1"/><child link="f{f}_l2"/><origin xyz="0 0 0.04"/><axis xyz="0 -1 0"/><limit lower="-0.3" upper="1.8" effort="1" velocity="1"/></joint>
  <joint name="f{f}_tip_mount" type="fixed"><parent link="f{f}_l2"/><child link="f{f}_tip"/><origin xyz="0 0 0.03"/></joint>
"#,
            mesh("l1"),
            mesh("l2"),
            0.05 * c,
            0.05 * s
        ));
    }
    urdf.push_str("</robot>\n");
    std::fs::write(hand.join("ff.urdf"), urdf).unwrap();
    let joints: Vec<String> = (0..4)
        .flat_map(|f| [format!("\"f{f}_j1\""), format!("\"f{f}_j2\"")])
        .collect();
    let mut toml = format!(
        r#"kind = "spatial"
urdf = "ff.urdf"
urdf_length_unit = "m"

[hand]
joints = [{}]
q0 = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]

[object]
u0 = [0.0, 0.0, 60.0, 0.0, 0.0, 0.0]

[stiffness]
kq = 300.0
kq_min = 100.0
kq_max = 1000.0

[synergy]
names = ["close"]
matrix = [[1.0], [1.0], [1.0], [1.0], [1.0], [1.0], [1.0], [1.0]]
"#,
        joints.join(", ")
    );
    for f in 0..4 {
        // the pad faces the palm's axis (−x of the tip link): two fingers say so by their
        // contact normal, two by `pad_axis` (their normal is then the ball's surface normal)
        let facing = if f < 2 { "normal" } else { "pad_axis" };
        toml.push_str(&format!(
            "\n[[contact]]\nname = \"f{f}_pad\"\nlink = \"f{f}_tip\"\ntype = \"hard\"\n# the pad faces the palm's axis (−x of the tip link)\n{facing} = [-1.0, 0.0, 0.0]\nfriction = 0.5\nstiffness = 5.0\n"
        ));
    }
    std::fs::write(hand.join("model.toml"), toml).unwrap();
    hand
}

fn s(p: &Path) -> &str {
    p.to_str().expect("utf-8 path")
}

#[test]
fn the_best_solution_is_collision_free_with_pads_on_the_ball_and_opposing_fingers() {
    let root = cli::tmp("place_search", "grasp");
    let hand = write_hand(&root, 10.0);
    let pkgs = root.join("pkgs");
    let args = |extra: &[&str]| -> Vec<String> {
        let mut v: Vec<String> = [
            "place",
            s(&hand),
            "--object",
            "sphere",
            "--radius",
            "30",
            "--center",
            "0,0,70",
            "--free-object",
            "--top",
            "5",
            "--json",
        ]
        .iter()
        .map(|x| x.to_string())
        .collect();
        v.extend(extra.iter().map(|x| x.to_string()));
        v
    };
    // without the package path the meshes' package is unknown: a named error
    let a = args(&[]);
    let o = cli::graspc(&a.iter().map(String::as_str).collect::<Vec<_>>());
    assert_eq!(o.status.code(), Some(2), "{}", cli::stderr(&o));
    let e = cli::json(&o);
    assert_eq!(e["error"]["kind"], "mesh", "{e}");
    assert!(
        e["error"]["message"]
            .as_str()
            .unwrap()
            .contains("no package `ff_hand`"),
        "{e}"
    );

    let out = root.join("placed");
    let a = args(&["--package-path", s(&pkgs), "-o", s(&out)]);
    let o = cli::graspc(&a.iter().map(String::as_str).collect::<Vec<_>>());
    assert_eq!(o.status.code(), Some(0), "{}", cli::stderr(&o));
    let v = cli::json(&o);
    let sols = v["solutions"].as_array().expect("solutions");
    assert!(!sols.is_empty() && sols.len() <= 5, "{v}");
    assert!(v["checked_link_pairs"].as_u64().unwrap() > 0, "{v}");
    let best = &sols[0];
    assert_eq!(best["rank"], 1);
    assert_eq!(best["accepted"], true, "{best}");
    assert_eq!(best["collisions"].as_array().unwrap().len(), 0, "{best}");
    // the hard checks' tolerances: on the surface within 1e-4 of L = 30 mm, pads along the
    // inward normal within 1e-4 rad (what the written model's load check needs, a tenth)
    assert!(
        best["max_surface_distance"].as_f64().unwrap() <= 3e-3,
        "{best}"
    );
    assert!(best["max_normal_error"].as_f64().unwrap() <= 1e-4, "{best}");
    assert!(best["min_clearance"].as_f64().unwrap() >= 0.0, "{best}");
    // ranked: accepted first, scores not increasing among the accepted
    let scores: Vec<f64> = sols
        .iter()
        .filter(|x| x["accepted"] == true)
        .map(|x| x["score"].as_f64().unwrap())
        .collect();
    assert!(scores.windows(2).all(|w| w[0] >= w[1]), "{scores:?}");
    // the fingers oppose: ε > 0 is force closure (with μ = 0.5 four pads around a ball
    // resist every wrench); checked apart from graspc's ε: each contact has another whose
    // direction from the ball's centre makes more than 90° with its own (an opposing
    // finger), from the written model's contact frames (`graspc fk`)
    assert!(
        best["score_terms"]["epsilon"].as_f64().unwrap() > 0.0,
        "{best}"
    );
    let fk = cli::graspc(&["fk", s(&out), "--json"]);
    assert_eq!(fk.status.code(), Some(0), "{}", cli::stderr(&fk));
    let fk = cli::json(&fk);
    let centre: Vec<f64> = best["object_center"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let dirs: Vec<[f64; 3]> = fk["contacts"]
        .as_array()
        .expect("contacts")
        .iter()
        .map(|c| {
            let p: Vec<f64> = c["hand_position"]
                .as_array()
                .expect("position")
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect();
            let d = [p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]];
            let n = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
            // on the surface: 30 mm from the centre
            assert!((n - 30.0).abs() < 3e-3, "{n}");
            d.map(|x| x / n)
        })
        .collect();
    assert_eq!(dirs.len(), 4);
    for (i, a) in dirs.iter().enumerate() {
        let opposed = dirs
            .iter()
            .enumerate()
            .any(|(j, b)| j != i && a[0] * b[0] + a[1] * b[1] + a[2] * b[2] < 0.0);
        assert!(opposed, "contact {i} has no opposing contact: {dirs:?}");
    }
    // the written model loads and solves
    assert_eq!(v["solves"], true, "{v}");
    // and carries its meshes: copies under meshes/, the URDF naming them, so that it reads
    // every mesh without --package-path (no warning of a missing or unresolved mesh)
    let urdf = std::fs::read_to_string(out.join("ff.urdf")).expect("urdf copy");
    assert!(!urdf.contains("package://"), "{urdf}");
    for m in ["l1", "l2"] {
        let copies: Vec<_> = std::fs::read_dir(out.join("meshes"))
            .expect("meshes/")
            .filter_map(|e| e.ok())
            .filter(|e| {
                e.file_name()
                    .to_string_lossy()
                    .ends_with(&format!("_{m}.stl"))
            })
            .collect();
        assert_eq!(copies.len(), 1, "{m}");
        let name = format!("meshes/{}", copies[0].file_name().to_string_lossy());
        assert!(
            urdf.contains(&format!("filename=\"{name}\"")),
            "{name}: {urdf}"
        );
        assert_eq!(
            std::fs::read(copies[0].path()).unwrap(),
            std::fs::read(pkgs.join(format!("ff_hand/meshes/{m}.stl"))).unwrap()
        );
    }
    let svg = root.join("placed.svg");
    let o = cli::graspc(&["draw", s(&out), "-o", s(&svg)]);
    assert_eq!(o.status.code(), Some(0), "{}", cli::stderr(&o));
    assert!(!cli::stderr(&o).contains("warning"), "{}", cli::stderr(&o));
}

/// `pad_axis` is for a hard or complete contact without a normal: beside `normal`, or on
/// a soft contact, it is refused naming the field and its line.
#[test]
fn a_pad_axis_beside_a_normal_or_on_a_soft_contact_is_refused() {
    let root = cli::tmp("place_search", "pad_axis");
    let hand = write_hand(&root, 8.0);
    let toml = std::fs::read_to_string(hand.join("model.toml")).unwrap();
    for (name, edit, says) in [
        (
            "both",
            toml.replacen(
                "normal = [-1.0, 0.0, 0.0]",
                "normal = [-1.0, 0.0, 0.0]\npad_axis = [-1.0, 0.0, 0.0]",
                1,
            ),
            "is for a hard or complete contact without one",
        ),
        (
            "soft",
            toml.replacen(
                "type = \"hard\"\n# the pad faces the palm's axis (−x of the tip link)\nnormal = [-1.0, 0.0, 0.0]",
                "type = \"soft\"\nrotational_stiffness = 1.0\npad_axis = [-1.0, 0.0, 0.0]",
                1,
            ),
            "a soft contact's pad faces the z axis",
        ),
        (
            "zero",
            toml.replacen("pad_axis = [-1.0, 0.0, 0.0]", "pad_axis = [0.0, 0.0, 0.0]", 1),
            "must not be the zero vector",
        ),
    ] {
        assert_ne!(edit, toml, "{name}: the edit applies");
        std::fs::write(hand.join("model.toml"), &edit).unwrap();
        let o = cli::graspc(&["fk", s(&hand)]);
        let e = cli::stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{name}: {e}");
        assert!(e.contains("pad_axis") && e.contains(says) && e.contains("line"), "{name}: {e}");
    }
}

/// `place HAND` on the crowded pads' 12 mm ball at (0, 0, 70), free, with `--top K`, the
/// hand's package folder and `extra`.
fn place_crowded(hand: &Path, pkgs: &Path, top: usize, extra: &[&str]) -> std::process::Output {
    let top = top.to_string();
    let mut a = vec![
        "place",
        s(hand),
        "--object",
        "sphere",
        "--radius",
        "12",
        "--center",
        "0,0,70",
        "--free-object",
        "--top",
        &top,
        "--package-path",
        s(pkgs),
    ];
    a.extend_from_slice(extra);
    cli::graspc(&a)
}

#[test]
fn pads_too_wide_for_the_ball_are_listed_with_their_collisions_and_not_accepted() {
    let root = cli::tmp("place_search", "crowded");
    // 40 mm wide pads on a 12 mm ball: two neighbouring pads, 90° apart around it, each
    // reach 20 mm to the side of its finger's plane, past the other's pad plane at 12 mm
    let hand = write_hand(&root, 40.0);
    let pkgs = root.join("pkgs");
    let o = place_crowded(&hand, &pkgs, 32, &["--json"]);
    // listed, none accepted: exit 3 (as a placement not found), the list printed
    assert_eq!(o.status.code(), Some(3), "{}", cli::stderr(&o));
    let v = cli::json(&o);
    let sols = v["solutions"].as_array().expect("solutions");
    assert!(!sols.is_empty(), "{v}");
    let mut with_link_collisions = 0;
    for x in sols {
        assert_eq!(x["accepted"], false, "{x}");
        let cols = x["collisions"].as_array().unwrap();
        let reasons = x["rejected_because"].as_array().unwrap();
        assert!(!reasons.is_empty(), "{x}");
        if cols.iter().any(|c| c["b"] != "object") {
            with_link_collisions += 1;
            assert!(x["min_clearance"].as_f64().unwrap() < 0.0, "{x}");
            for c in cols {
                assert!(c["depth"].as_f64().unwrap() > 0.0, "{c}");
            }
        }
    }
    // the solutions that put the pads on the ball are the pad–pad collisions
    let placed = sols
        .iter()
        .filter(|x| x["max_surface_distance"].as_f64().unwrap() <= 1.2e-3)
        .count();
    assert!(placed > 0 && with_link_collisions >= placed, "{v}");
    // and -o refuses to write any of them
    let out = root.join("placed");
    let o = place_crowded(&hand, &pkgs, 3, &["-o", s(&out)]);
    assert_eq!(o.status.code(), Some(3), "{}", cli::stderr(&o));
    assert!(
        cli::stderr(&o).contains("no accepted placement"),
        "{}",
        cli::stderr(&o)
    );
    assert!(!out.join("model.toml").exists());
}

/// The statement `key = …` of `text` (to its closing bracket for an array) removed.
fn without_statement(text: &str, key: &str) -> String {
    let start = text.find(&format!("\n{key} = ")).expect("the statement") + 1;
    let rest = &text[start..];
    let end = if rest[key.len() + 3..].starts_with('[') {
        rest.find(']').expect("closing bracket") + 1
    } else {
        rest.find('\n').expect("end of line")
    };
    format!("{}{}", &text[..start], &rest[end..])
}

#[test]
fn place_o_on_the_shipped_dlr_hit_ii_changes_only_the_placed_values() {
    let root = cli::tmp("place_search", "keeps_the_file");
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("models/dlr_hit_ii");
    let out = root.join("dlr_placed");
    let o = cli::graspc(&[
        "place",
        s(&src),
        "--object",
        "sphere",
        "--radius",
        "44",
        "-o",
        s(&out),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", cli::stderr(&o));
    let before = std::fs::read_to_string(src.join("model.toml")).unwrap();
    let after = std::fs::read_to_string(out.join("model.toml")).unwrap();
    // one header line added
    let (header, body) = after.split_once('\n').unwrap();
    assert!(header.starts_with("# Placed by `graspc place`"), "{header}");
    // the placed values are q0 (the fingers moved to the ball's surface) and u0 (given
    // the model's own centre, written back); every other byte is the source's, comments
    // and the multi-line layout of untouched values included
    let strip = |t: &str| without_statement(&without_statement(t, "q0"), "u0");
    assert_eq!(strip(body), strip(&before));
    // and the values read back: the same TOML but for q0 (and u0, equal here)
    let a: toml::Table = toml::from_str(&before).unwrap();
    let b: toml::Table = toml::from_str(body).unwrap();
    for k in a.keys() {
        if k != "hand" {
            assert_eq!(a[k], b[k], "{k}");
        }
    }
    assert_eq!(a["hand"]["joints"], b["hand"]["joints"]);
    assert_eq!(a["object"]["u0"], b["object"]["u0"]);
}

/// An SRDF's `<disable_collisions>` pairs (model.toml's `srdf`) are not checked: with
/// every pair of links of different fingers disabled, the crowded pads of the test above
/// report no link–link collision, fewer pairs are checked, a pair naming a link the URDF
/// lacks is a warning, and a missing SRDF file is refused naming `srdf`.
#[test]
fn an_srdf_disables_the_link_pairs_it_lists() {
    let root = cli::tmp("place_search", "srdf");
    let hand = write_hand(&root, 40.0);
    let pkgs = root.join("pkgs");
    let run = |hand: &Path| place_crowded(hand, &pkgs, 32, &["--json"]);
    let before = cli::json(&run(&hand));
    let pairs_before = before["checked_link_pairs"].as_u64().unwrap();
    let mut srdf = String::from("<?xml version=\"1.0\"?>\n<robot name=\"ff\">\n");
    for f in 0..4 {
        for g in f + 1..4 {
            for a in ["l1", "l2"] {
                for b in ["l1", "l2"] {
                    srdf.push_str(&format!(
                        "  <disable_collisions link1=\"f{f}_{a}\" link2=\"f{g}_{b}\" reason=\"Never\"/>\n"
                    ));
                }
            }
        }
    }
    srdf.push_str("  <disable_collisions link1=\"f0_l1\" link2=\"no_such_link\" reason=\"Never\"/>\n</robot>\n");
    std::fs::write(hand.join("ff.srdf"), srdf).unwrap();
    let toml = std::fs::read_to_string(hand.join("model.toml")).unwrap();
    std::fs::write(
        hand.join("model.toml"),
        toml.replacen(
            "urdf = \"ff.urdf\"\n",
            "urdf = \"ff.urdf\"\nsrdf = \"ff.srdf\"\n",
            1,
        ),
    )
    .unwrap();
    let o = run(&hand);
    let e = cli::stderr(&o);
    assert!(e.contains("no_such_link"), "{e}");
    let v = cli::json(&o);
    let pairs_after = v["checked_link_pairs"].as_u64().unwrap();
    // 6 finger pairs × 4 link pairs disabled
    assert!(
        pairs_after + 24 <= pairs_before,
        "{pairs_before} -> {pairs_after}"
    );
    let finger = |l: &serde_json::Value| {
        l.as_str()
            .and_then(|l| l.strip_prefix('f'))
            .and_then(|l| l.split('_').next())
            .and_then(|n| n.parse::<u32>().ok())
    };
    let mut without = 0;
    for x in before["solutions"].as_array().expect("solutions") {
        for c in x["collisions"].as_array().unwrap() {
            if let (Some(a), Some(b)) = (finger(&c["a"]), finger(&c["b"])) {
                without += usize::from(a != b);
            }
        }
    }
    // without the SRDF the crowded pads collide across fingers
    assert!(without > 0, "{before}");
    for x in v["solutions"].as_array().expect("solutions") {
        for c in x["collisions"].as_array().unwrap() {
            if let (Some(a), Some(b)) = (finger(&c["a"]), finger(&c["b"])) {
                assert_eq!(a, b, "a disabled pair was checked: {c}");
            }
        }
    }
    // a missing SRDF is refused at load, naming the field
    std::fs::remove_file(hand.join("ff.srdf")).unwrap();
    let o = cli::graspc(&["fk", s(&hand)]);
    assert_eq!(o.status.code(), Some(2), "{}", cli::stderr(&o));
    assert!(cli::stderr(&o).contains("srdf"), "{}", cli::stderr(&o));
}

/// The README's worked example runs as printed: its command line (read from README.md)
/// places the example hand on the ball with an accepted, collision-free, force-closure
/// best solution, and the ranking lines it quotes are the ones `place` prints.
#[test]
fn the_readme_place_example_is_what_place_prints() {
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md"))
        .expect("README.md");
    let line = readme
        .lines()
        .find(|l| l.starts_with("$ graspc place docs/examples/ff_hand"))
        .expect("the README's place example");
    let cmd = line
        .trim_start_matches("$ graspc ")
        .split(" | ")
        .next()
        .unwrap();
    let out = cli::tmp("place_search", "readme").join("ff_placed");
    let mut args: Vec<String> = cmd
        .split_whitespace()
        .map(str::to_string)
        .take_while(|a| a != "-o")
        .collect();
    let printed = cli::graspc(&args.iter().map(String::as_str).collect::<Vec<_>>());
    assert_eq!(printed.status.code(), Some(0), "{}", cli::stderr(&printed));
    let text = String::from_utf8_lossy(&printed.stdout).to_string();
    // the quoted lines (between the command and the draw command) are printed as quoted
    let quoted: Vec<&str> = readme
        .lines()
        .skip_while(|l| *l != line)
        .skip(1)
        .take_while(|l| !l.starts_with('$'))
        .collect();
    assert!(quoted.len() >= 3, "{quoted:?}");
    for q in &quoted {
        assert!(
            text.lines().any(|l| l == *q),
            "README line not printed: {q:?}\n{text}"
        );
    }
    args.extend(["--json".to_string(), "-o".to_string(), s(&out).to_string()]);
    let o = cli::graspc(&args.iter().map(String::as_str).collect::<Vec<_>>());
    assert_eq!(o.status.code(), Some(0), "{}", cli::stderr(&o));
    let v = cli::json(&o);
    let best = &v["solutions"][0];
    assert_eq!(best["accepted"], true, "{best}");
    assert!(best["collisions"].as_array().unwrap().is_empty(), "{best}");
    assert!(
        best["score_terms"]["epsilon"].as_f64().unwrap() > 0.0,
        "{best}"
    );
    assert_eq!(v["solves"], true, "{v}");
}

/// `--normal-tolerance` bounds the angle of a `pad_axis` from the surface normal: a pad
/// turned 0.4636 rad (atan 0.5) out of its finger's bending plane cannot face the ball,
/// so no solution is accepted at the default 1e-4 rad, and every accepted one at 0.6 rad
/// has its normal error within 0.6; values that are no angle in (0, π/2) are refused.
#[test]
fn normal_tolerance_bounds_the_pad_axis_error() {
    let root = cli::tmp("place_search", "normal_tolerance");
    let hand = write_hand(&root, 10.0);
    let pkgs = root.join("pkgs");
    let toml = std::fs::read_to_string(hand.join("model.toml")).unwrap();
    let tilted = toml.replacen(
        "pad_axis = [-1.0, 0.0, 0.0]",
        "pad_axis = [-1.0, 0.5, 0.0]",
        1,
    );
    assert_ne!(tilted, toml);
    std::fs::write(hand.join("model.toml"), tilted).unwrap();
    let run = |extra: &[&str]| {
        let mut a = vec![
            "place",
            s(&hand),
            "--object",
            "sphere",
            "--radius",
            "30",
            "--center",
            "0,0,70",
            "--free-object",
            "--top",
            "5",
            "--package-path",
            s(&pkgs),
            "--json",
        ];
        a.extend_from_slice(extra);
        cli::graspc(&a)
    };
    let o = run(&[]);
    assert_eq!(o.status.code(), Some(3), "{}", cli::stderr(&o));
    let v = cli::json(&o);
    for x in v["solutions"].as_array().unwrap() {
        assert_eq!(x["accepted"], false, "{x}");
    }
    let o = run(&["--normal-tolerance", "0.6"]);
    assert_eq!(o.status.code(), Some(0), "{}", cli::stderr(&o));
    let v = cli::json(&o);
    let sols = v["solutions"].as_array().unwrap();
    assert_eq!(sols[0]["accepted"], true, "{v}");
    for x in sols.iter().filter(|x| x["accepted"] == true) {
        let e = x["max_normal_error"].as_f64().unwrap();
        assert!(e > 1e-4 && e <= 0.6, "{x}");
    }
    for bad in ["0", "-0.1", "2", "nan"] {
        let o = run(&["--normal-tolerance", bad]);
        assert_eq!(o.status.code(), Some(2), "{bad}: {}", cli::stderr(&o));
        let said = format!("{}{}", String::from_utf8_lossy(&o.stdout), cli::stderr(&o));
        assert!(said.contains("normal-tolerance"), "{bad}: {said}");
    }
}
