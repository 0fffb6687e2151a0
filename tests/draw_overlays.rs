//! `graspc draw --cones --internal-forces` on a hand this file writes (the four-finger
//! test hand placed on a ball, with its own friction coefficients and two synergies):
//! the SVG is parsed and every cone and arrow checked against the kinematics `graspc fk`
//! prints and the internal forces `graspc analyze` reports, never against the drawing
//! code; the picture is rendered (resvg) too.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

#[path = "common/cli.rs"]
mod cli;
#[path = "common/pixels.rs"]
mod pixels;

use cli::{graspc, json, placed_four_finger, stderr};

/// The friction coefficients of the hand's four pads (f3_pad declares none: no cone).
const MU: [Option<f64>; 4] = [Some(0.5), Some(0.3), Some(0.8), None];

/// The hand: the placed four-finger hand with the pads' μ of [`MU`] and a second synergy
/// `pair` (fingers 0 and 2 close their first joint while 1 and 3 open theirs), solved at
/// σ = (0.1, 0.05) rad; the model directory and the state file.
fn hand(name: &str) -> (PathBuf, PathBuf) {
    let dir = cli::tmp("draw_overlays", name);
    let m = placed_four_finger(&dir);
    let toml = std::fs::read_to_string(m.join("model.toml")).expect("read");
    let mut parts = toml.split("friction = 0.5\n");
    let mut out = parts.next().expect("head").to_string();
    for (k, rest) in parts.enumerate() {
        if let Some(mu) = MU[k] {
            out.push_str(&format!("friction = {mu}\n"));
        }
        out.push_str(rest);
    }
    // two synergies: the placed file keeps the source's lines (names, then matrix)
    let (names, matrix) = (
        "names = [\"close\"]",
        "matrix = [[1.0], [1.0], [1.0], [1.0], [1.0], [1.0], [1.0], [1.0]]",
    );
    assert!(out.contains(names) && out.contains(matrix), "{out}");
    let out = out.replace(names, "names = [\"close\", \"pair\"]").replace(
        matrix,
        "matrix = [[1.0, 1.0], [1.0, 0.0], [1.0, -1.0], [1.0, 0.0], [1.0, 1.0], [1.0, 0.0], [1.0, -1.0], [1.0, 0.0]]",
    );
    assert_eq!(out.matches("friction = ").count(), 3);
    std::fs::write(m.join("model.toml"), out).expect("write");
    let o = graspc(&[
        "compliance",
        m.to_str().expect("utf-8"),
        "--sigma",
        "0.1,0.05",
        "--json",
    ]);
    let st = dir.join("state.json");
    std::fs::write(&st, &o.stdout).expect("state");
    (m, st)
}

/// An element of the SVG with its attributes.
#[derive(Debug, Clone)]
struct El {
    name: String,
    attrs: BTreeMap<String, String>,
    /// The attributes of the enclosing `<g>`, when it has a class.
    group: Option<BTreeMap<String, String>>,
}

fn elements(svg: &str) -> Vec<El> {
    use quick_xml::events::Event;
    let mut r = quick_xml::Reader::from_str(svg);
    let mut out = Vec::new();
    let mut groups: Vec<Option<BTreeMap<String, String>>> = Vec::new();
    let attrs = |e: &quick_xml::events::BytesStart| -> BTreeMap<String, String> {
        e.attributes()
            .map(|a| {
                let a = a.expect("attribute");
                (
                    String::from_utf8_lossy(a.key.as_ref()).to_string(),
                    String::from_utf8_lossy(&a.value).to_string(),
                )
            })
            .collect()
    };
    loop {
        match r.read_event().expect("well-formed SVG") {
            Event::Start(e) => {
                let a = attrs(&e);
                if e.name().as_ref() == b"g" {
                    groups.push(a.contains_key("class").then_some(a));
                } else {
                    groups.push(None);
                }
            }
            Event::End(_) => {
                groups.pop();
            }
            Event::Empty(e) => out.push(El {
                name: String::from_utf8_lossy(e.name().as_ref()).to_string(),
                attrs: attrs(&e),
                group: groups.iter().rev().flatten().next().cloned(),
            }),
            Event::Eof => break,
            _ => {}
        }
    }
    out
}

fn points(s: &str) -> Vec<(f64, f64)> {
    s.split_whitespace()
        .map(|p| {
            let (x, y) = p.split_once(',').expect("x,y");
            (x.parse().expect("x"), y.parse().expect("y"))
        })
        .collect()
}

fn num(e: &El, k: &str) -> f64 {
    e.attrs[k].parse().expect("number")
}

fn vec3(v: &serde_json::Value) -> [f64; 3] {
    let x: Vec<f64> = serde_json::from_value(v.clone()).expect("3 numbers");
    [x[0], x[1], x[2]]
}

fn angle(a: (f64, f64), b: (f64, f64)) -> f64 {
    (a.0 * b.1 - a.1 * b.0).atan2(a.0 * b.0 + a.1 * b.1).abs()
}

/// The page direction of a vector of {A} in a view: its horizontal component and minus
/// its vertical one (the page's y grows downwards; the views are orthographic with one
/// scale for both axes).
fn page_dir(v: [f64; 3], axes: (usize, usize)) -> (f64, f64) {
    (v[axes.0], -v[axes.1])
}

fn run_draw(m: &Path, st: &Path, out: &Path, flags: &[&str]) {
    let mut args = vec![
        "draw",
        m.to_str().expect("utf-8"),
        "--state",
        st.to_str().expect("utf-8"),
        "-o",
        out.to_str().expect("utf-8"),
    ];
    args.extend_from_slice(flags);
    let o = graspc(&args);
    // the state has f1_pad outside its narrow cone (μ = 0.3): not a valid grasp, exit 0
    // without --strict, the picture written
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
}

#[test]
fn cones_and_internal_forces_are_drawn_where_the_kinematics_and_the_analysis_put_them() {
    let (m, st) = hand("overlays");
    let dir = st.parent().expect("dir").to_path_buf();
    let (with, without) = (dir.join("with.svg"), dir.join("without.svg"));
    run_draw(&m, &st, &with, &["--cones", "--internal-forces"]);
    run_draw(&m, &st, &without, &[]);
    let arg = m.to_str().expect("utf-8");
    let fk = json(&graspc(&[
        "fk",
        arg,
        "--state",
        st.to_str().expect("utf-8"),
        "--json",
    ]));
    let an = json(&graspc(&[
        "analyze",
        arg,
        "--state",
        st.to_str().expect("utf-8"),
        "--json",
    ]));
    let l = an["length_scale"].as_f64().expect("L");
    // the views' page mapping (the drawing's frame, not its overlays)
    let model = graspc::fk::load_model(arg).expect("model");
    let state = graspc::api::read_state(&st).expect("state");
    let (u, chart) = graspc::fk::state_pose(&model, &state);
    let f = graspc::fk::forward(&model, &state.q, &u, &chart);
    let views = graspc_cli::draw::views(&model, &f, &state.q);
    assert_eq!(views.len(), 3);
    let view = |name: &str| {
        *views
            .iter()
            .find(|v| {
                let n = ["x", "y", "z"];
                format!("{}-{}", n[v.axes.0], n[v.axes.1]) == name
            })
            .expect("a view of that name")
    };
    let contacts = fk["contacts"].as_array().expect("contacts");
    let contact = |name: &str| {
        contacts
            .iter()
            .find(|c| c["name"] == name)
            .expect("a contact")
    };

    let text = std::fs::read_to_string(&with).expect("svg");
    let els = elements(&text);

    // ---- cones: one per view at each pad that declares μ, none at f3_pad
    let cones: Vec<&El> = els
        .iter()
        .filter(|e| e.attrs.get("class").map(String::as_str) == Some("friction-cone"))
        .collect();
    assert_eq!(cones.len(), 3 * 3, "3 pads with μ × 3 views");
    assert!(cones.iter().all(|e| e.attrs["data-contact"] != "f3_pad"));
    let h = 0.8 * l;
    let mut checked_in_plane = 0;
    for e in &cones {
        let name = &e.attrs["data-contact"];
        let k: usize = name[1..2].parse().expect("f<k>_pad");
        let mu = MU[k].expect("μ");
        let v = view(&e.attrs["data-view"]);
        let c = contact(name);
        let (p, n) = (vec3(&c["object_position"]), vec3(&c["normal"]));
        let poly = points(&e.attrs["points"]);
        // the points are printed to 0.001 px: each coordinate within 5e-4 px
        let round = 5e-4 * 2f64.sqrt();
        let apex = v.px(p);
        let ia = (0..poly.len())
            .min_by(|&i, &j| {
                let d = |q: (f64, f64)| (q.0 - apex.0).hypot(q.1 - apex.1);
                d(poly[i]).total_cmp(&d(poly[j]))
            })
            .expect("points");
        // the apex is a vertex, unless the normal is so near the view's depth that the
        // apex projects inside the base's ellipse (then it is inside the polygon)
        let d_apex = (poly[ia].0 - apex.0).hypot(poly[ia].1 - apex.1);
        let apex_vertex = d_apex < round;
        if !apex_vertex {
            let inside = (0..poly.len()).all(|i| {
                let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
                // inside a convex polygon: on the same side of every edge (either
                // orientation)
                (b.0 - a.0) * (apex.1 - a.1) - (b.1 - a.1) * (apex.0 - a.0) >= -1e-9
            }) || (0..poly.len()).all(|i| {
                let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
                (b.0 - a.0) * (apex.1 - a.1) - (b.1 - a.1) * (apex.0 - a.0) <= 1e-9
            });
            assert!(
                inside,
                "{name} {:?}: the apex is neither a vertex nor inside",
                v.axes
            );
        }
        // every other vertex is the projection of a point of the base circle (centre
        // p + h n, radius μ h, in the plane ⊥ n): along the view's depth axis e the
        // vertex's preimage meets that plane where (X − B)·n = 0; its distance from B is
        // μ h, to the rounding of the vertex (≤ `round` px, i.e. round / scale mm, grown
        // by 1/|n·e| through the plane's slope)
        let depth = 3 - v.axes.0 - v.axes.1;
        let b = [0, 1, 2].map(|i| p[i] + h * n[i]);
        if n[depth].abs() > 0.2 {
            for (i, q) in poly.iter().enumerate() {
                if apex_vertex && i == ia {
                    continue;
                }
                // page → {A} in the view's two axes
                let mut x = [0.0; 3];
                x[v.axes.0] = v.bounds.0 + (q.0 - v.origin.0) / v.scale;
                x[v.axes.1] = v.bounds.3 - (q.1 - v.origin.1) / v.scale;
                let s: f64 = (0..3)
                    .filter(|&i| i != depth)
                    .map(|i| (x[i] - b[i]) * n[i])
                    .sum();
                x[depth] = b[depth] - s / n[depth];
                let r = (0..3).map(|i| (x[i] - b[i]).powi(2)).sum::<f64>().sqrt();
                let tol = 2.0 * round / v.scale / n[depth].abs();
                assert!(
                    (r - mu * h).abs() < tol,
                    "{name} {:?}: vertex {i} at {r} mm from the base's centre, not μh = {}",
                    v.axes,
                    mu * h
                );
            }
        }
        // where the normal lies in the view plane (f0 and f2 in x-z, f1 in y-z: the
        // hand's mirror symmetry y → −y and σ's symmetry f0 ↔ f2 keep the object
        // unrotated, so the out-of-plane component is rounding), the cone is a triangle
        // whose sides from the apex make the angle atan μ with the projected normal and
        // are h √(1 + μ²) long
        if n[depth].abs() < 1e-9 {
            assert!(
                apex_vertex,
                "{name}: the apex of an in-plane cone is a vertex"
            );
            checked_in_plane += 1;
            let nd = page_dir(n, v.axes);
            let len = h * (1.0 + mu * mu).sqrt() * v.scale;
            for nb in [
                poly[(ia + 1) % poly.len()],
                poly[(ia + poly.len() - 1) % poly.len()],
            ] {
                let side = (nb.0 - poly[ia].0, nb.1 - poly[ia].1);
                // the side's two ends each within `round`: its direction within
                // 2 round / len rad, its length within 2 round (n's out-of-plane
                // component adds below 1e-9 rad)
                let err = angle(side, nd) - mu.atan();
                assert!(
                    err.abs() < 2.0 * round / len + 1e-9,
                    "{name} {:?}: silhouette at {} rad, atan μ = {}",
                    v.axes,
                    angle(side, nd),
                    mu.atan()
                );
                let got = side.0.hypot(side.1);
                assert!(
                    (got - len).abs() < 2.0 * round,
                    "{name}: side {got} px, {len}"
                );
            }
        }
    }
    assert_eq!(checked_in_plane, 3, "f0, f2 in x-z and f1 in y-z");

    // ---- internal-force arrows: parallel to R b_j (b_j from `analyze`, R of {O} from
    // `fk`) in every view where the arrow is a pixel or longer, 0.8 L per N long
    let int = &an["internal_forces"];
    let basis: Vec<Vec<f64>> =
        serde_json::from_value(int["controllable_basis"].clone()).expect("basis");
    let coords: Vec<String> =
        serde_json::from_value(int["coordinates"].clone()).expect("coordinates");
    assert!(basis.len() >= 2, "two synergies and k_q: {}", basis.len());
    let lines: Vec<&El> = els
        .iter()
        .filter(|e| {
            e.name == "line"
                && e.group
                    .as_ref()
                    .and_then(|g| g.get("class"))
                    .map(String::as_str)
                    == Some("internal-force")
        })
        .collect();
    let heads: Vec<&El> = els
        .iter()
        .filter(|e| {
            e.name == "polygon"
                && e.group
                    .as_ref()
                    .and_then(|g| g.get("class"))
                    .map(String::as_str)
                    == Some("internal-force")
        })
        .collect();
    assert_eq!(lines.len(), heads.len());
    let mut expected = 0;
    let mut colours = std::collections::BTreeSet::new();
    for (j, b) in basis.iter().enumerate() {
        for c in contacts {
            let name = c["name"].as_str().expect("name");
            // b_j's force at this contact, in {O}, then R v in {A}
            let mut v = [0.0; 3];
            for (x, coord) in b.iter().zip(&coords) {
                for (a, axis) in ["fx", "fy", "fz"].iter().enumerate() {
                    if *coord == format!("{name}.{axis}") {
                        v[a] = *x;
                    }
                }
            }
            let r: Vec<Vec<f64>> = serde_json::from_value(c["object_rotation"].clone()).expect("R");
            let va = [0, 1, 2].map(|i| (0..3).map(|k| r[i][k] * v[k]).sum::<f64>());
            let p = vec3(&c["object_position"]);
            for v in &views {
                let vn = {
                    let n = ["x", "y", "z"];
                    format!("{}-{}", n[v.axes.0], n[v.axes.1])
                };
                let want = page_dir(va, v.axes);
                let want_len = 0.8 * l * v.scale * want.0.hypot(want.1);
                let found: Vec<usize> = (0..lines.len())
                    .filter(|&i| {
                        let g = lines[i].group.as_ref().expect("group");
                        g["data-direction"] == format!("b{}", j + 1)
                            && g["data-contact"] == name
                            && g["data-view"] == vn
                    })
                    .collect();
                if want_len < 1.0 {
                    assert!(found.is_empty(), "b{} {name} {vn}: below a pixel", j + 1);
                    continue;
                }
                expected += 1;
                assert_eq!(found.len(), 1, "b{} {name} {vn}", j + 1);
                let line = lines[found[0]];
                let a = (num(line, "x1"), num(line, "y1"));
                // the head's first point is the arrow's tip
                let head = heads
                    .iter()
                    .find(|h| h.group == line.group)
                    .expect("a head");
                let tip = points(&head.attrs["points"])[0];
                // printed with every digit: equal to rounding of the page mapping
                // (1e-9 px on a page of 10³ px)
                let at = v.px(p);
                assert!((a.0 - at.0).abs() < 1e-9 && (a.1 - at.1).abs() < 1e-9);
                let got = (tip.0 - a.0, tip.1 - a.1);
                assert!(
                    angle(got, want) < 1e-9 * want_len.max(1.0),
                    "b{} {name} {vn}: {got:?} against {want:?}",
                    j + 1
                );
                assert!((got.0.hypot(got.1) - want_len).abs() < 1e-9 * want_len);
                colours.insert((j, line.attrs["stroke"].clone()));
            }
        }
    }
    assert_eq!(lines.len(), expected, "no arrow beyond those of the basis");
    // one colour per direction, each its own
    let per: std::collections::BTreeSet<&String> = colours.iter().map(|(_, c)| c).collect();
    assert_eq!(per.len(), basis.len());
    for j in 0..basis.len() {
        assert_eq!(colours.iter().filter(|(k, _)| *k == j).count(), 1);
    }
    // the legend states the rules and names the pad without a cone
    assert!(text.contains("half-angle atan μ"), "legend");
    assert!(text.contains("none at f3_pad"), "legend");
    assert!(text.contains(&format!("b{}: its force at each contact", basis.len())));

    // ---- without the flags nothing is added: no overlay element, and every line of
    // that SVG but the page size (the legend grows) is in the one with the overlays
    let plain = std::fs::read_to_string(&without).expect("svg");
    assert!(!plain.contains("friction-cone") && !plain.contains("internal-force"));
    assert!(!plain.contains("atan μ"));
    let with_lines: std::collections::BTreeSet<&str> = text.lines().collect();
    let missing: Vec<&str> = plain
        .lines()
        .filter(|l| !with_lines.contains(l))
        .filter(|l| !l.starts_with("<svg ") && !l.starts_with("<rect fill=\"#ffffff\""))
        .collect();
    assert!(missing.is_empty(), "{missing:?}");
    // and the library's default picture is the plain one
    let doc = graspc_cli::draw::draw_model(arg, Some(&st)).expect("draw");
    assert_eq!(doc.to_string().trim_end(), plain.trim_end());

    // ---- rendered: inside f0_pad's cone in the x-z view, off its axis (where the
    // force and internal-force arrows run) by half the cone's radius at 0.6 h, the
    // cone's grey darkens the picture against the plain one
    let pix = pixels::render_str(&text, Some(&pixels::out_dir().join("overlays.png")));
    let plain_pix = pixels::render_str(&plain, None);
    let c = contact("f0_pad");
    let (p, n) = (vec3(&c["object_position"]), vec3(&c["normal"]));
    let v = view("x-z");
    // the in-plane perpendicular of n in x-z
    let t = [-n[2], 0.0, n[0]];
    let q = [0, 1, 2].map(|i| p[i] + 0.6 * h * n[i] + 0.5 * 0.5 * 0.6 * h * t[i]);
    let (r1, g1, b1) = pixels::rgb(&pix, v.px(q));
    let (r0, g0, b0) = pixels::rgb(&plain_pix, v.px(q));
    let sum = |r: u8, g: u8, b: u8| u32::from(r) + u32::from(g) + u32::from(b);
    // grey #808080 at opacity 0.25 over any colour c gives 0.75 c + 32 per channel: a
    // white or light-blue pixel (sum ≥ 600) drops by at least 40 in the sum
    assert!(
        sum(r0, g0, b0) >= 600 && sum(r1, g1, b1) + 40 <= sum(r0, g0, b0),
        "({r0}, {g0}, {b0}) → ({r1}, {g1}, {b1})"
    );
}
