//! Hostile model files and searches: the size limits are enforced while the URDF and
//! `model.toml` are read (before their tree-building readers run), `draw` is bounded in
//! the visuals it draws and the size it writes, `place` stops at its budget, model names
//! that are no Rust identifiers (keywords included) generate code that parses, an
//! implausible `length_scale` is refused at load, and `fk` checks a state's rotation as
//! `eval` does. Every file is generated in a temporary directory; memory is measured with
//! `wait4` (tests/common/limits.rs), time with a timeout.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

use common::limits::{Measured, run_measured};

const MB: u64 = 1_000_000;

fn graspc() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_graspc"));
    c.current_dir(env!("CARGO_MANIFEST_DIR"));
    c
}

/// Run graspc with `args` under `timeout`, measured.
fn run(args: &[&str], timeout: Duration) -> Measured {
    run_measured(graspc().args(args), timeout)
}

/// A copy of the shipped model `model` as `dir/name`, its model.toml edited by `edit`
/// and its URDF by `edit_urdf`.
fn model_copy(
    dir: &Path,
    model: &str,
    name: &str,
    edit: impl Fn(String) -> String,
    edit_urdf: impl Fn(String) -> String,
) -> PathBuf {
    let src = common::model_dir(model);
    let m = dir.join(name);
    std::fs::create_dir_all(&m).expect("model dir");
    let urdf = format!("{model}.urdf");
    let toml = std::fs::read_to_string(src.join("model.toml")).expect("model.toml");
    std::fs::write(m.join("model.toml"), edit(toml)).expect("write model.toml");
    let u = std::fs::read_to_string(src.join(&urdf)).expect("urdf");
    std::fs::write(m.join(&urdf), edit_urdf(u)).expect("write urdf");
    m
}

fn same(t: String) -> String {
    t
}

/// Write `head`, `unit` `n` times, then `tail` to `file`, streaming: the test process
/// never holds the large text (a child forked from a large process would count its
/// pages in the peak memory measured).
fn write_filled(file: &Path, head: &str, unit: &str, n: usize, tail: &str) {
    use std::io::Write as _;
    let mut w = std::io::BufWriter::new(std::fs::File::create(file).expect("create"));
    w.write_all(head.as_bytes()).expect("write");
    for _ in 0..n {
        w.write_all(unit.as_bytes()).expect("write");
    }
    w.write_all(tail.as_bytes()).expect("write");
    w.flush().expect("flush");
}

/// A copy of rrr2d as `dir/name` whose URDF has `unit` `n` times (after `prefix`, before
/// `suffix`) before `</robot>`.
fn rrr2d_filled(
    dir: &Path,
    name: &str,
    prefix: &str,
    unit: &str,
    n: usize,
    suffix: &str,
) -> PathBuf {
    let m = model_copy(dir, "rrr2d", name, same, same);
    let f = m.join("rrr2d.urdf");
    let u = std::fs::read_to_string(&f).expect("urdf");
    let at = u.find("</robot>").expect("</robot>");
    write_filled(
        &f,
        &format!("{}{prefix}", &u[..at]),
        unit,
        n,
        &format!("{suffix}{}", &u[at..]),
    );
    m
}

/// rrr2d's URDF with `extra` inserted before `</robot>`.
fn with_markup(extra: &str) -> impl Fn(String) -> String + '_ {
    move |u: String| u.replacen("</robot>", &format!("{extra}</robot>"), 1)
}

fn json_error(m: &Measured) -> serde_json::Value {
    let v: serde_json::Value = serde_json::from_slice(&m.stdout)
        .unwrap_or_else(|e| panic!("JSON on stdout ({e}): {}", m.stdout_text()));
    v["error"].clone()
}

/// A limit error (exit 2, kind `limit`) naming `file` and the `limit`.
fn assert_limit(m: &Measured, file: &str, limit: &str) {
    assert!(!m.timed_out, "timed out: {}", m.stderr_text());
    assert_eq!(m.code, Some(2), "{}", m.stderr_text());
    let e = json_error(m);
    assert_eq!(e["kind"], "limit", "{e}");
    let msg = e["message"].as_str().expect("message");
    assert!(msg.contains(file), "names {file}: {msg}");
    assert!(msg.contains(limit), "names {limit}: {msg}");
}

// ------------------------------------------------------------------- bounded loading

/// The done-when case: a 16 MB URDF of empty elements (4 M of them; the tree reader
/// took 2.46 GB for it) is refused by the streaming pass at the element limit, at the
/// line where it went over, within 10 × its size of memory (it needs about the file
/// once, as the text it checks).
#[test]
fn a_16_mb_urdf_of_empty_elements_is_refused_within_ten_times_its_size() {
    let d = tempfile::tempdir().expect("tmp");
    let m = rrr2d_filled(d.path(), "empty16", "\n", "<a/>", 4_000_000, "");
    let size = std::fs::metadata(m.join("rrr2d.urdf")).expect("urdf").len();
    assert!(size >= 16 * MB);
    let r = run(
        &["fk", m.to_str().expect("utf-8"), "--json"],
        Duration::from_secs(30),
    );
    assert_limit(&r, "rrr2d.urdf", "number of XML elements: 100001 > 100000");
    // the elements start on the URDF's line 44 (after rrr2d's 43 lines and a newline)
    assert!(r.stderr_text().contains("line 44"), "{}", r.stderr_text());
    assert!(
        r.peak_rss < 10 * size,
        "peak {} MB for a {} MB file",
        r.peak_rss / MB,
        size / MB
    );
}

/// A 61 MiB URDF of empty elements (aborted after 25 s and 5.3 GB before): refused by
/// its size (the URDF limit is 16 MiB) before it is read, within a second.
#[test]
fn a_61_mib_urdf_of_empty_elements_is_a_named_limit_quickly() {
    let d = tempfile::tempdir().expect("tmp");
    let m = rrr2d_filled(d.path(), "empty61", "", "<a/>", (61 << 20) / 4, "");
    let size = std::fs::metadata(m.join("rrr2d.urdf")).expect("urdf").len();
    assert!(size > 61 << 20 && size <= 64 << 20);
    let r = run(
        &["compliance", m.to_str().expect("utf-8"), "--json"],
        Duration::from_secs(30),
    );
    assert_limit(
        &r,
        "rrr2d.urdf",
        &format!("file size in bytes: {size} > 16777216"),
    );
    assert!(r.elapsed < Duration::from_secs(5), "{:?}", r.elapsed);
    assert!(r.peak_rss < 50 * MB, "peak {} MB", r.peak_rss / MB);
}

/// The largest URDF text the limits accept: rrr2d with a 16 MB comment (one markup node,
/// so only the text counts) loads, and its peak memory stays within the stated bound of
/// the tree reader: 7 copies of the text (docs/model-format.md, "Limits"; measured 7.1).
#[test]
fn a_16_mb_urdf_inside_the_limits_loads_within_a_small_multiple_of_its_size() {
    let d = tempfile::tempdir().expect("tmp");
    let m = rrr2d_filled(d.path(), "comment16", "<!--", "x", 16_000_000, "-->");
    let size = std::fs::metadata(m.join("rrr2d.urdf")).expect("urdf").len();
    let r = run(
        &["fk", m.to_str().expect("utf-8"), "--json"],
        Duration::from_secs(30),
    );
    assert_eq!(r.code, Some(0), "{}", r.stderr_text());
    // 7.5 × the file, and 10 MB for the program itself
    assert!(
        r.peak_rss < 15 * size / 2 + 10 * MB,
        "peak {} MB for a {} MB file",
        r.peak_rss / MB,
        size / MB
    );
}

/// Links, joints and visuals are counted by the streaming pass too, naming the line.
#[test]
fn urdf_element_counts_are_limits_with_their_line() {
    let d = tempfile::tempdir().expect("tmp");
    let links: String = (0..1100)
        .map(|i| format!("<link name=\"x{i}\"/>\n"))
        .collect();
    let m = model_copy(d.path(), "rrr2d", "links", same, with_markup(&links));
    let r = run(
        &["fk", m.to_str().expect("utf-8"), "--json"],
        Duration::from_secs(30),
    );
    assert_limit(&r, "rrr2d.urdf", "number of <link> elements: 1002 > 1001");
    // rrr2d has 7 links: the 995th extra one, on the URDF's line 43 + 994
    assert!(r.stderr_text().contains("line 1037"), "{}", r.stderr_text());
}

/// A model.toml of 62 MB (31 M q0 entries; the TOML reader took 4.7 GB before "expected
/// 6") is refused by its size before it is read; one of 3.6 MB (1.8 M entries, inside
/// the file-size limit) by the value count of the TOML lexer, before the reader builds
/// anything, naming the line.
#[test]
fn a_huge_q0_array_is_a_named_limit_in_bounded_memory() {
    let d = tempfile::tempdir().expect("tmp");
    // rrr2d's model.toml with q0 = [0,0,…,0] of n + 1 entries, written streaming
    let q0 = |name: &str, n: usize| {
        let m = model_copy(d.path(), "rrr2d", name, same, same);
        let f = m.join("model.toml");
        let t = std::fs::read_to_string(&f).expect("toml");
        let start = t.find("q0 = [").expect("q0");
        let end = start + t[start..].find(']').expect("]");
        write_filled(&f, &t[..start + 6], "0,", n, &format!("0{}", &t[end..]));
        m
    };
    let m = q0("q0_62mb", 31_000_000);
    let r = run(
        &["compliance", m.to_str().expect("utf-8"), "--json"],
        Duration::from_secs(30),
    );
    assert_limit(&r, "model.toml", "file size in bytes");
    assert!(r.peak_rss < 50 * MB, "peak {} MB", r.peak_rss / MB);

    let m = q0("q0_4mb", 1_800_000);
    let size = std::fs::metadata(m.join("model.toml")).expect("toml").len();
    assert!(size < 4 << 20);
    let r = run(
        &["compliance", m.to_str().expect("utf-8"), "--json"],
        Duration::from_secs(30),
    );
    assert_limit(&r, "model.toml", "number of TOML values: 250001 > 250000");
    // q0 is on line 11 of rrr2d's model.toml
    assert!(r.stderr_text().contains("line 11"), "{}", r.stderr_text());
    assert!(r.peak_rss < 50 * MB, "peak {} MB", r.peak_rss / MB);
}

/// A copy of rrr2d with `n` box visuals on a link fixed to finger 1's last link, 1 mm
/// cubes.
fn with_boxes(dir: &Path, name: &str, n: usize) -> PathBuf {
    rrr2d_filled(
        dir,
        name,
        "<link name=\"boxes\">",
        "<visual><origin xyz=\"0.02 0 0\"/><geometry><box size=\"0.001 0.001 0.001\"/></geometry></visual>",
        n,
        "</link><joint name=\"boxes_j\" type=\"fixed\"><parent link=\"f1_l3\"/><child link=\"boxes\"/></joint>",
    )
}

/// 300 000 `<visual>` boxes (draw ran 46 s and wrote 45 MB before): refused at load, for
/// every command, quickly: as boxes (28 MB) by the URDF's size, as 300 000 bare
/// `<visual/>` elements (2.7 MB) by the visual count at the streaming pass.
#[test]
fn three_hundred_thousand_visuals_are_a_named_limit() {
    let d = tempfile::tempdir().expect("tmp");
    let boxes = with_boxes(d.path(), "vis300k", 300_000);
    let bare = rrr2d_filled(
        d.path(),
        "bare300k",
        "<link name=\"v\">",
        "<visual/>",
        300_000,
        "</link>",
    );
    for (m, limit) in [
        (
            &boxes,
            // the size of the file this test wrote (the shipped URDF's text plus the boxes)
            format!(
                "file size in bytes: {} > 16777216",
                std::fs::metadata(boxes.join("rrr2d.urdf"))
                    .expect("the written URDF")
                    .len()
            ),
        ),
        (
            &bare,
            "number of <visual> and <collision> elements: 10001 > 10000".to_string(),
        ),
    ] {
        let out = d.path().join("vis.svg");
        let r = run(
            &[
                "draw",
                m.to_str().expect("utf-8"),
                "-o",
                out.to_str().expect("utf-8"),
            ],
            Duration::from_secs(30),
        );
        assert_eq!(r.code, Some(2), "{}", r.stderr_text());
        assert!(r.stderr_text().contains(&limit), "{}", r.stderr_text());
        assert!(r.elapsed < Duration::from_secs(10), "{:?}", r.elapsed);
        assert!(!out.exists());
        // the kind, from a command with --json
        let r = run(
            &["fk", m.to_str().expect("utf-8"), "--json"],
            Duration::from_secs(30),
        );
        assert_limit(&r, "rrr2d.urdf", &limit);
    }
}

/// 5 000 visual boxes, inside the URDF limit: `draw` draws its budget of 1 000, says on
/// stderr and in the legend that the rest are not drawn, and its SVG stays within the
/// stated bound (≈ 2.5 kB a visual and view: one view here).
#[test]
fn draw_draws_at_most_its_budget_of_visuals() {
    let d = tempfile::tempdir().expect("tmp");
    let m = with_boxes(d.path(), "vis5k", 5_000);
    let out = d.path().join("vis.svg");
    let r = run(
        &[
            "draw",
            m.to_str().expect("utf-8"),
            "-o",
            out.to_str().expect("utf-8"),
        ],
        Duration::from_secs(30),
    );
    assert_eq!(r.code, Some(0), "{}", r.stderr_text());
    let err = r.stderr_text();
    assert!(
        err.contains(
            "4000 of the URDF's visuals are not drawn: a picture draws at most 1000 (the first in the URDF)"
        ),
        "{err}"
    );
    let svg = std::fs::read_to_string(&out).expect("svg");
    assert!(
        svg.contains("URDF visuals: 1000 box/cylinder/sphere and 0 mesh drawn, 4000 not drawn"),
        "legend"
    );
    // one polygon per drawn visual (a planar model: one view), none for the others
    let polygons = svg.matches("fill=\"").count();
    assert!((1000..1100).contains(&polygons), "{polygons} fills");
    assert!(svg.len() < 2_500_000, "{} bytes", svg.len());
}

// ------------------------------------------------------------------------- place

/// A planar chain of `n` revolute joints (links of 5 mm along x, limits ±3 rad) with one
/// hard contact at its tip (normal derived), and a ball of 10 mm radius at `centre`.
fn chain(dir: &Path, n: usize) -> PathBuf {
    let m = dir.join(format!("chain{n}"));
    std::fs::create_dir_all(&m).expect("dir");
    let mut u =
        String::from("<?xml version=\"1.0\"?>\n<robot name=\"chain\">\n<link name=\"l0\"/>\n");
    for i in 1..=n {
        u.push_str(&format!(
            "<link name=\"l{i}\"/>\n<joint name=\"j{i}\" type=\"revolute\"><parent link=\"l{}\"/><child link=\"l{i}\"/><origin xyz=\"{}\"/><axis xyz=\"0 0 1\"/><limit lower=\"-3\" upper=\"3\" effort=\"1\" velocity=\"1\"/></joint>\n",
            i - 1,
            if i == 1 { "0 0 0" } else { "5 0 0" }
        ));
    }
    u.push_str("</robot>\n");
    std::fs::write(m.join("chain.urdf"), u).expect("write");
    let joints: Vec<String> = (1..=n).map(|i| format!("\"j{i}\"")).collect();
    // a gentle curl (0.02 rad a joint): the tip about 500 mm out
    let toml = format!(
        "kind = \"planar\"\nurdf = \"chain.urdf\"\nurdf_length_unit = \"mm\"\n[hand]\njoints = [{}]\nq0 = [{}]\n[object]\nu0 = [400.0, 300.0, 0.0]\n[stiffness]\nkq = 300.0\nkq_min = 200.0\nkq_max = 400.0\n[synergy]\nnames = [\"s1\"]\nmatrix = [{}]\n[[contact]]\nname = \"tip\"\nlink = \"l{n}\"\ntype = \"hard\"\nstiffness = 10.0\nxyz = [5.0, 0.0, 0.0]\nrpy = [0.0, 0.0, 0.0]\n",
        joints.join(", "),
        vec!["0.02"; n].join(", "),
        vec!["[1.0]"; n].join(", ")
    );
    std::fs::write(m.join("model.toml"), toml).expect("write");
    m
}

fn place_json(args: &[&str], timeout: Duration) -> (Measured, serde_json::Value) {
    let mut a = vec!["place"];
    a.extend_from_slice(args);
    a.push("--json");
    let r = run(&a, timeout);
    let v = serde_json::from_slice(&r.stdout).unwrap_or(serde_json::Value::Null);
    (r, v)
}

/// A 200-joint chain (inside the 256-joint limit; no answer in 120 s before): `place`
/// finishes within its default budget, deterministic in its evaluation count, for a
/// reachable ball and for a ball out of reach (which ends with the budget named).
#[test]
fn place_on_a_200_joint_chain_finishes_within_its_budget() {
    let d = tempfile::tempdir().expect("tmp");
    let m = chain(d.path(), 200);
    let ms = m.to_str().expect("utf-8");
    let common = ["--object", "sphere", "--radius", "10"];
    // within reach (the chain is 1 m long)
    let mut a = vec![ms];
    a.extend(common);
    a.extend(["--center", "300,300"]);
    let (r, v) = place_json(&a, Duration::from_secs(60));
    assert!(!r.timed_out, "{}", r.stderr_text());
    let evaluations = |v: &serde_json::Value| {
        v["evaluations"]
            .as_u64()
            .or_else(|| {
                // a failure names its count in the message
                let msg = v["error"]["message"].as_str()?;
                let at = msg.find(" evaluations")?;
                msg[..at].rsplit(' ').next()?.parse().ok()
            })
            .expect("an evaluation count")
    };
    match r.code {
        Some(0) => {
            assert_eq!(v["stop"], "finished", "{v}");
            // the default for 200 joints: 10⁷ joint steps over 200
            assert_eq!(v["max_evaluations"], 50_000);
        }
        Some(3) => assert_eq!(v["error"]["kind"], "placement", "{v}"),
        other => panic!("exit {other:?}: {}", r.stderr_text()),
    }
    assert!(evaluations(&v) <= 50_000 + 1000, "{v}");
    assert!(r.elapsed < Duration::from_secs(30), "{:?}", r.elapsed);

    // out of reach: 5 m away
    let mut a = vec![ms];
    a.extend(common);
    a.extend(["--center", "5000,0"]);
    let (r, v) = place_json(&a, Duration::from_secs(60));
    assert!(!r.timed_out, "{}", r.stderr_text());
    assert_eq!(r.code, Some(3), "{}", r.stderr_text());
    assert_eq!(v["error"]["kind"], "placement", "{v}");
    let stop = v["stop_reason"].as_str().expect("stop_reason");
    assert!(["finished", "evaluation_budget"].contains(&stop), "{v}");
    assert!(evaluations(&v) <= 50_000 + 1000, "{v}");
    assert!(r.elapsed < Duration::from_secs(30), "{:?}", r.elapsed);

    // a small budget is the same stop, the same count: deterministic
    let mut a = vec![ms];
    a.extend(common);
    a.extend(["--center", "5000,0", "--max-evaluations", "5000"]);
    let (r1, v1) = place_json(&a, Duration::from_secs(30));
    let (_, v2) = place_json(&a, Duration::from_secs(30));
    assert_eq!(r1.code, Some(3), "{}", r1.stderr_text());
    assert_eq!(v1["stop_reason"], "evaluation_budget", "{v1}");
    assert!(
        v1["error"]["message"]
            .as_str()
            .expect("message")
            .contains("evaluation budget (5000 evaluations; --max-evaluations)"),
        "{v1}"
    );
    assert_eq!(v1["error"]["message"], v2["error"]["message"]);
}

/// `--time-limit` caps the wall-clock time and is reported when hit (text and JSON).
#[test]
fn place_time_limit_is_reported_when_hit() {
    let d = tempfile::tempdir().expect("tmp");
    let m = chain(d.path(), 200);
    let ms = m.to_str().expect("utf-8");
    let args = [
        ms,
        "--object",
        "sphere",
        "--radius",
        "10",
        "--center",
        "5000,0",
        "--max-evaluations",
        "100000000",
        "--time-limit",
        "1",
    ];
    let (r, v) = place_json(&args, Duration::from_secs(30));
    assert_eq!(r.code, Some(3), "{}", r.stderr_text());
    assert_eq!(v["stop_reason"], "time_limit", "{v}");
    assert!(r.elapsed < Duration::from_secs(6), "{:?}", r.elapsed);
    let r = run(&[&["place"], &args[..]].concat(), Duration::from_secs(30));
    assert_eq!(r.code, Some(3));
    assert!(
        r.stderr_text()
            .contains("the search stopped at its time limit (1 s; --time-limit)"),
        "{}",
        r.stderr_text()
    );
    // and a time limit that is none is a usage error
    for bad in ["0", "-1", "nan", "1e9"] {
        let r = run(
            &[
                "place",
                ms,
                "--object",
                "sphere",
                "--radius",
                "10",
                "--time-limit",
                bad,
            ],
            Duration::from_secs(30),
        );
        assert_eq!(r.code, Some(2), "{bad}: {}", r.stderr_text());
        assert!(
            r.stderr_text().contains("--time-limit"),
            "{}",
            r.stderr_text()
        );
    }
}

// ----------------------------------------------------------- names → identifiers

/// Copies of rrr2d named `self`, `fn`, `my-hand.v2` and `3finger` (a keyword broke the
/// generated code, `fn` the cargo build, the others were refused): each generates code
/// that parses, as a file and as the module build.rs wraps it in, with the mangled
/// identifiers, and keeps its name in `NAME`; `graspc codegen` names the file by the
/// identifier.
#[test]
fn model_names_that_are_no_identifiers_generate_code_that_parses() {
    let d = tempfile::tempdir().expect("tmp");
    for (name, id, ty) in [
        ("self", "self_", "Self_"),
        ("fn", "fn_", "Fn_"),
        ("my-hand.v2", "my_hand_v2", "MyHandV2"),
        ("3finger", "m_3finger", "M3finger"),
    ] {
        assert_eq!(graspc::codegen::names::rust_identifier(name), id);
        let m = model_copy(d.path(), "rrr2d", name, same, same);
        let code = graspc::codegen::generate(&m).unwrap_or_else(|e| panic!("{name}: {e}"));
        let file: syn::File = syn::parse_str(&code).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(
            file.items
                .iter()
                .any(|i| matches!(i, syn::Item::Struct(s) if s.ident == ty)),
            "{name}: no struct {ty}"
        );
        assert!(
            code.contains(&format!("pub const NAME: &str = {name:?};")),
            "{name}"
        );
        // the module and re-export build.rs writes for it
        let wrapped = format!("pub mod {id} {{ {code} }}\npub use {id}::{ty};");
        syn::parse_file(&wrapped).unwrap_or_else(|e| panic!("{name} as a module: {e}"));
        // the identifier is the one a compiler accepts: not a keyword
        syn::parse_str::<syn::Ident>(id).unwrap_or_else(|e| panic!("{id}: {e}"));

        let out = d.path().join("gen");
        let r = run(
            &[
                "codegen",
                m.to_str().expect("utf-8"),
                "-o",
                out.to_str().expect("utf-8"),
            ],
            Duration::from_secs(60),
        );
        assert_eq!(r.code, Some(0), "{name}: {}", r.stderr_text());
        assert!(out.join(format!("{id}.rs")).is_file(), "{name}");
        // and the name is usable as a model argument
        let r = run(
            &["fk", m.to_str().expect("utf-8"), "--json"],
            Duration::from_secs(30),
        );
        assert_eq!(r.code, Some(0), "{name}: {}", r.stderr_text());
    }
}

// ------------------------------------------------------------------- length_scale

/// `length_scale` 1e8 or 1e-8 (accepted, then "singular", exit 3, for an unchanged grasp)
/// is refused at load, naming the field, the file and its line; at the ends of the stated
/// range (10³ either way of rrr2d's own 25 mm) the same grasp solves.
#[test]
fn an_implausible_length_scale_is_refused_at_load() {
    let d = tempfile::tempdir().expect("tmp");
    let with = |l: &'static str| {
        move |t: String| {
            t.replacen(
                "urdf_length_unit = \"m\"",
                &format!("urdf_length_unit = \"m\"\nlength_scale = {l}"),
                1,
            )
        }
    };
    for l in ["1e8", "1e-8", "25001.0", "0.0249"] {
        let m = model_copy(d.path(), "rrr2d", &format!("ls{l}"), with(l), same);
        let r = run(
            &["compliance", m.to_str().expect("utf-8"), "--json"],
            Duration::from_secs(30),
        );
        assert_eq!(r.code, Some(2), "{l}: {}", r.stderr_text());
        let e = json_error(&r);
        assert_eq!(e["kind"], "model", "{e}");
        let msg = e["message"].as_str().expect("message");
        for part in [
            "model.toml",
            "length_scale",
            "line 7",
            "[2.500e-2, 2.500e4] mm",
        ] {
            assert!(msg.contains(part), "{l}: {part} in {msg}");
        }
    }
    for l in ["25000.0", "0.025", "1.0", "500.0"] {
        let m = model_copy(d.path(), "rrr2d", &format!("ok{l}"), with(l), same);
        let r = run(
            &["compliance", m.to_str().expect("utf-8"), "--json"],
            Duration::from_secs(30),
        );
        assert_eq!(r.code, Some(0), "{l}: {}", r.stderr_text());
    }
}

// --------------------------------------------------------------------- fk rotation

/// `fk` checks a state's `rotation` exactly as `eval` does: the zero matrix (which gave
/// a contact normal [0, 0, 0]) and a mirror are refused with eval's message, exit 2; the
/// state's own rotation is accepted.
#[test]
fn fk_checks_the_rotation_like_eval() {
    let d = tempfile::tempdir().expect("tmp");
    let r = run(
        &["compliance", "pinch3d", "--json"],
        Duration::from_secs(60),
    );
    assert_eq!(r.code, Some(0), "{}", r.stderr_text());
    let out: serde_json::Value = serde_json::from_slice(&r.stdout).expect("json");
    let state = out["state"].clone();
    assert!(state["rotation"].is_array(), "{state}");
    let file = d.path().join("state.json");
    let write = |st: &serde_json::Value| std::fs::write(&file, st.to_string()).expect("write");
    let fs = file.to_str().expect("utf-8");

    write(&state);
    let ok = run(
        &["fk", "pinch3d", "--state", fs, "--json"],
        Duration::from_secs(30),
    );
    assert_eq!(ok.code, Some(0), "{}", ok.stderr_text());
    let fk: serde_json::Value = serde_json::from_slice(&ok.stdout).expect("json");
    for c in fk["contacts"].as_array().expect("contacts") {
        let n: f64 = c["normal"]
            .as_array()
            .expect("normal")
            .iter()
            .map(|x| x.as_f64().expect("number").powi(2))
            .sum();
        assert!((n - 1.0).abs() < 1e-9, "a unit normal: {c}");
    }

    for (what, rot) in [
        ("zero", serde_json::json!([[0, 0, 0], [0, 0, 0], [0, 0, 0]])),
        (
            "mirror",
            serde_json::json!([[1, 0, 0], [0, 1, 0], [0, 0, -1]]),
        ),
        ("rows", serde_json::json!([[1, 0, 0], [0, 1, 0]])),
    ] {
        let mut st = state.clone();
        st["rotation"] = rot;
        write(&st);
        let fk = run(
            &["fk", "pinch3d", "--state", fs, "--json"],
            Duration::from_secs(30),
        );
        let ev = run(
            &["eval", "pinch3d", "--state", fs, "--json"],
            Duration::from_secs(30),
        );
        assert_eq!(fk.code, Some(2), "{what}: {}", fk.stderr_text());
        assert_eq!(ev.code, Some(2), "{what}: {}", ev.stderr_text());
        let (fe, ee) = (json_error(&fk), json_error(&ev));
        assert_eq!(fe["kind"], ee["kind"], "{what}");
        let rule = if what == "rows" {
            "field `rotation` must be 3 rows of 3 numbers"
        } else {
            "field `rotation` is not a rotation matrix (need RᵀR = I within 1e-6 and det = +1)"
        };
        for e in [&fe, &ee] {
            assert!(
                e["message"].as_str().expect("message").contains(rule),
                "{what}: {e}"
            );
        }
    }
}
