//! `graspc view` in a real browser: the system's Chromium (headless, WebGL on
//! SwiftShader) renders the page of a hand this file writes (the four-finger metre test
//! hand with a ball and two STL box meshes, as tests/draw_meshes.rs writes it) to a
//! screenshot (`--screenshot`, the view's options in the URL fragment) and its DOM
//! (`--dump-dom`). The test fails on any console error or script error the page records,
//! checks that the canvas is not blank, that the object's pixels are where the scene's
//! own camera (read from the page's JSON, projected here with a pinhole model) puts them,
//! that hiding a layer changes those pixels, that a history gives a slider and
//! `#frame=K` moves the object, and that a model whose meshes are missing still views,
//! names them and exits 0. Never skipped: without Chromium it fails, saying that
//! `.ci/run` installs it.

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

use resvg::tiny_skia::Pixmap;

#[path = "common/cli.rs"]
mod cli;
#[path = "common/mesh.rs"]
mod mesh;

use cli::{graspc, stderr, tmp};

/// The window (CSS px; device scale factor 1, so canvas px too).
const W: u32 = 1000;
const H: u32 = 760;

/// The object's colour (#9ec9f0, graspc::scene::colour::OBJECT).
const OBJECT: [u8; 3] = [0x9e, 0xc9, 0xf0];

const CHROMIUM: &str = "/usr/bin/chromium";

fn s(p: &Path) -> &str {
    p.to_str().expect("utf-8 path")
}

/// The coloured four-finger hand ([`mesh::coloured_four_finger`], package `vw_hand`), the
/// box behind the ball at z ∈ [0, 20] mm; a `palm_mesh` other than `back.stl` is missing.
fn write_hand(root: &Path, palm_mesh: &str) -> PathBuf {
    mesh::coloured_four_finger(root, "vw_hand", palm_mesh, [0.0, 20.0], &|_| {})
}

/// `graspc view hand --package-path root/pkgs -o OUT [extra]`; the output and the page.
fn view(root: &Path, hand: &Path, out: &Path, extra: &[&str]) -> (Output, String) {
    let pkgs = root.join("pkgs");
    let mut args = vec!["view", s(hand), "--package-path", s(&pkgs), "-o", s(out)];
    args.extend_from_slice(extra);
    let o = graspc(&args);
    let html = std::fs::read_to_string(out).unwrap_or_default();
    (o, html)
}

/// The scene JSON inlined in a page.
fn scene_of(html: &str) -> serde_json::Value {
    let open = "<script type=\"application/json\" id=\"graspc-scene\">";
    let a = html.find(open).expect("the scene's script element") + open.len();
    let b = a + html[a..].find("</script>").expect("its end");
    serde_json::from_str(&html[a..b]).expect("the scene is JSON")
}

/// Chromium, headless, on `page#fragment`, with `mode` (`--screenshot=FILE` or
/// `--dump-dom`): its output, killed after 120 s.
fn chromium(page: &Path, fragment: &str, mode: &str, profile: &Path) -> Output {
    assert!(
        Path::new(CHROMIUM).exists(),
        "Chromium is missing ({CHROMIUM}): the browser test needs it; `.ci/run` installs it (apt-get install -y chromium)"
    );
    let _ = std::fs::remove_dir_all(profile);
    std::fs::create_dir_all(profile).unwrap();
    let url = format!("file://{}#{fragment}", s(page));
    let mut child = Command::new(CHROMIUM)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--use-angle=swiftshader",
            "--enable-unsafe-swiftshader",
            "--enable-logging=stderr",
            "--v=0",
            "--hide-scrollbars",
            "--force-device-scale-factor=1",
            &format!("--window-size={W},{H}"),
            // time for the page to load and draw (it draws once, synchronously, then
            // on events only)
            "--virtual-time-budget=10000",
            &format!("--user-data-dir={}", s(profile)),
            mode,
            &url,
        ])
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("chromium starts");
    let start = Instant::now();
    let mut out_r = child.stdout.take().unwrap();
    let mut err_r = child.stderr.take().unwrap();
    let t_out = std::thread::spawn(move || {
        let mut b = Vec::new();
        std::io::Read::read_to_end(&mut out_r, &mut b).ok();
        b
    });
    let t_err = std::thread::spawn(move || {
        let mut b = Vec::new();
        std::io::Read::read_to_end(&mut err_r, &mut b).ok();
        b
    });
    let status = loop {
        if let Some(st) = child.try_wait().expect("wait") {
            break st;
        }
        if start.elapsed() > Duration::from_secs(120) {
            let _ = child.kill();
            panic!("chromium did not finish in 120 s on {url}");
        }
        std::thread::sleep(Duration::from_millis(50));
    };
    Output {
        status,
        stdout: t_out.join().unwrap(),
        stderr: t_err.join().unwrap(),
    }
}

/// The console errors Chromium logged (`CONSOLE` lines at level ERROR, or whose message
/// is an error).
fn console_errors(log: &str) -> Vec<String> {
    log.lines()
        .filter(|l| l.contains("CONSOLE"))
        .filter(|l| {
            l.contains(":ERROR:")
                || l.contains("Uncaught")
                || l.contains("error")
                || l.contains("Error")
        })
        .map(str::to_string)
        .collect()
}

/// A screenshot of `page#fragment` and its DOM; fails on any console or page error.
fn render(page: &Path, fragment: &str, dir: &Path, name: &str) -> (Pixmap, String) {
    let png = dir.join(format!("{name}.png"));
    let _ = std::fs::remove_file(&png);
    let o = chromium(
        page,
        fragment,
        &format!("--screenshot={}", s(&png)),
        &dir.join("profile"),
    );
    let log = String::from_utf8_lossy(&o.stderr).to_string();
    assert!(o.status.success(), "chromium failed on {name}: {log}");
    let errors = console_errors(&log);
    assert!(errors.is_empty(), "console errors on {name}: {errors:#?}");
    let d = chromium(page, fragment, "--dump-dom", &dir.join("profile"));
    let dlog = String::from_utf8_lossy(&d.stderr).to_string();
    let errors = console_errors(&dlog);
    assert!(errors.is_empty(), "console errors on {name}: {errors:#?}");
    let dom = without_scripts(&String::from_utf8_lossy(&d.stdout));
    assert!(
        dom.contains("data-status=\"ready\""),
        "{name}: the page did not report ready: {}",
        &dom[..dom.len().min(2000)]
    );
    assert!(
        dom.contains("<pre id=\"graspc-errors\"></pre>"),
        "{name}: the page recorded errors: {}",
        dom.split("<pre id=\"graspc-errors\">")
            .nth(1)
            .unwrap_or("")
            .split("</pre>")
            .next()
            .unwrap_or("")
    );
    let bytes = std::fs::read(&png).unwrap_or_else(|e| panic!("{name}: no screenshot: {e}\n{log}"));
    let pix = Pixmap::decode_png(&bytes).expect("a PNG");
    assert_eq!(
        (pix.width(), pix.height()),
        (W, H),
        "{name}: screenshot size"
    );
    (pix, dom)
}

/// The DOM without the text of its script elements (the bundle names the ids it sets).
fn without_scripts(dom: &str) -> String {
    let mut out = String::new();
    let mut rest = dom;
    while let Some(a) = rest.find("<script") {
        out.push_str(&rest[..a]);
        match rest[a..].find("</script>") {
            Some(b) => rest = &rest[a + b + "</script>".len()..],
            None => {
                rest = "";
            }
        }
    }
    out.push_str(rest);
    out
}

fn rgb(p: &Pixmap, at: (f64, f64)) -> [u8; 3] {
    let c = p
        .pixel(at.0.round() as u32, at.1.round() as u32)
        .unwrap_or_else(|| panic!("{at:?} is outside the screenshot"))
        .demultiply();
    [c.red(), c.green(), c.blue()]
}

fn v3(v: &serde_json::Value) -> [f64; 3] {
    [0, 1, 2].map(|k| v[k].as_f64().expect("a number"))
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn unit(a: [f64; 3]) -> [f64; 3] {
    let l = dot(a, a).sqrt();
    a.map(|x| x / l)
}
fn add_scaled(a: [f64; 3], k: f64, b: [f64; 3]) -> [f64; 3] {
    [a[0] + k * b[0], a[1] + k * b[1], a[2] + k * b[2]]
}

/// The scene's default camera as a pinhole camera: eye, right, up and forward axes, and
/// the focal length 1 / tan(fov / 2) (the page's aspect here, W / H ≥ 1, leaves the eye
/// where the JSON puts it).
struct Pinhole {
    eye: [f64; 3],
    right: [f64; 3],
    up: [f64; 3],
    forward: [f64; 3],
    f: f64,
}

impl Pinhole {
    fn of(scene: &serde_json::Value) -> Pinhole {
        let c = &scene["camera"];
        let eye = v3(&c["position"]);
        let forward = unit(sub(v3(&c["target"]), eye));
        let right = unit(cross(forward, v3(&c["up"])));
        let up = cross(right, forward);
        let fov = c["fov_deg"].as_f64().expect("fov").to_radians();
        Pinhole {
            eye,
            right,
            up,
            forward,
            f: 1.0 / (0.5 * fov).tan(),
        }
    }
    /// The pixel of a point of {A} (mm): NDC x = f / aspect · x_c / z_c, y = f · y_c /
    /// z_c, then to the W × H canvas (y down).
    fn px(&self, p: [f64; 3]) -> (f64, f64) {
        let d = sub(p, self.eye);
        let (x, y, z) = (dot(d, self.right), dot(d, self.up), dot(d, self.forward));
        assert!(z > 0.0, "the point is behind the camera");
        let aspect = f64::from(W) / f64::from(H);
        let nx = self.f / aspect * x / z;
        let ny = self.f * y / z;
        (
            (nx + 1.0) * 0.5 * f64::from(W),
            (1.0 - ny) * 0.5 * f64::from(H),
        )
    }
}

/// Hue (degrees) and saturation (HSV) of a colour.
fn hue_sat(c: [u8; 3]) -> (f64, f64) {
    let [r, g, b] = c.map(|x| f64::from(x) / 255.0);
    let max = r.max(g).max(b);
    let min = r.min(g).min(b);
    let d = max - min;
    let sat = if max > 0.0 { d / max } else { 0.0 };
    if d == 0.0 {
        return (0.0, sat);
    }
    let h = if max == r {
        60.0 * ((g - b) / d).rem_euclid(6.0)
    } else if max == g {
        60.0 * ((b - r) / d + 2.0)
    } else {
        60.0 * ((r - g) / d + 4.0)
    };
    (h, sat)
}

/// The object's colour under the view's shading: its hue (208°) within 10° and its
/// saturation (0.34) within 0.12. Lambert shading with a white headlight and white
/// ambient light scales the linear RGB channels alike; the sRGB encoding moves the hue
/// of #9ec9f0 by at most ≈ 3° and its saturation by at most ≈ 0.08 over the shading
/// factors 0.35–1, so 10° and 0.12 leave room for antialiasing without admitting the
/// red and green links, the white background or the grey palm.
fn is_object(c: [u8; 3]) -> bool {
    let (h0, s0) = hue_sat(OBJECT);
    let (h, s) = hue_sat(c);
    (h - h0).abs() < 10.0 && (s - s0).abs() < 0.12
}

/// The layers drawn through or over the object (the ellipsoid ignores depth, the
/// contact frames, forces, cones and labels sit on its surface), hidden for the pixel
/// checks at the object.
const OVERLAYS: &str = "ellipsoid,frames,forces,cones,labels";

#[test]
fn the_view_renders_the_hand_and_puts_the_object_where_its_camera_projects_it() {
    let root = tmp("view", "main");
    let hand = write_hand(&root, "back.stl");
    let page = root.join("hand.html");
    let (o, html) = view(&root, &hand, &page, &[]);
    assert!(o.status.success(), "view failed: {}", stderr(&o));
    assert!(
        !stderr(&o).contains("warning"),
        "no visual is missing: {}",
        stderr(&o)
    );
    // self-contained: no network request can leave the page (its CSP allows none, and it
    // names no external resource)
    assert!(html.contains("default-src 'none'"));
    for external in ["src=\"http", "href=\"http", "<link "] {
        assert!(!html.contains(external), "the page loads {external}");
    }
    // the size budget: about 1 MB a page (the bundle ≈ 0.6 MB, this hand's meshes tiny)
    assert!(html.len() < 1_200_000, "page of {} bytes", html.len());
    let scene = scene_of(&html);
    assert_eq!(scene["frames"].as_array().map(Vec::len), Some(1));
    assert_eq!(scene["meshes"].as_array().map(Vec::len), Some(3));
    assert_eq!(scene["object"]["shape"], "sphere");
    let cam = Pinhole::of(&scene);
    let centre = v3(&scene["frames"][0]["object"]["p"]);
    // the solved start keeps the ball near (0, 0, 70)
    assert!(
        dot(sub(centre, [0.0, 0.0, 70.0]), sub(centre, [0.0, 0.0, 70.0])).sqrt() < 5.0,
        "{centre:?}"
    );
    let r = scene["object"]["radius"].as_f64().expect("radius");

    // the default page: every layer, no console error, not blank
    let (full, dom) = render(&page, "", &root, "full");
    assert!(dom.contains("id=\"layer-object\""), "a checkbox per layer");
    for l in graspc::view::LAYERS {
        assert!(
            dom.contains(&format!("id=\"layer-{l}\"")),
            "no checkbox {l}"
        );
    }
    assert!(
        !dom.contains("id=\"graspc-slider\""),
        "one frame: no slider"
    );
    let mut colours = std::collections::HashSet::new();
    let mut ink = 0usize;
    for p in full.pixels() {
        let c = p.demultiply();
        colours.insert((c.red(), c.green(), c.blue()));
        if (c.red(), c.green(), c.blue()) != (255, 255, 255) {
            ink += 1;
        }
    }
    // shaded surfaces give hundreds of distinct colours; a blank canvas one (plus the
    // panels' few)
    assert!(colours.len() > 200, "{} distinct colours", colours.len());
    assert!(
        ink > (W * H / 20) as usize,
        "{ink} of {} pixels are not background",
        W * H
    );

    // the object's pixels where the pinhole projection of the scene's camera puts them
    let (pix, _) = render(&page, &format!("hide={OVERLAYS}"), &root, "object");
    let c = cam.px(centre);
    assert!(
        c.0 > 320.0 && c.0 < f64::from(W) - 300.0 && c.1 > 100.0 && c.1 < f64::from(H) - 60.0,
        "the object's centre {c:?} is under a panel"
    );
    let at_centre = rgb(&pix, c);
    eprintln!(
        "object centre {c:?}: {at_centre:?} (hue, saturation {:?})",
        hue_sat(at_centre)
    );
    assert!(is_object(at_centre), "centre pixel {at_centre:?} at {c:?}");
    // facing the eye, lit by the headlight: the colour itself, each channel within 12
    // (the ray through the centre meets the surface head on; the light is along the
    // camera's axis, at most ≈ 10° from that ray here: shading ≥ 0.35 + 0.65 cos 10°
    // = 0.99 in linear RGB, ≤ 3 levels of sRGB, and 8-bit rounding)
    for k in 0..3 {
        assert!(
            at_centre[k].abs_diff(OBJECT[k]) <= 12,
            "centre pixel {at_centre:?}, the object's colour {OBJECT:?}"
        );
    }
    // a point of the ball 0.85 r above its centre (across the view) projects inside its
    // silhouette; one 1.6 r above lies outside it, on the background
    let inside = cam.px(add_scaled(centre, 0.85 * r, cam.up));
    let outside = cam.px(add_scaled(centre, 1.6 * r, cam.up));
    let c_in = rgb(&pix, inside);
    let c_out = rgb(&pix, outside);
    eprintln!(
        "inside {inside:?}: {c_in:?} {:?}; outside {outside:?}: {c_out:?}",
        hue_sat(c_in)
    );
    assert!(
        is_object(c_in),
        "inside the silhouette {c_in:?} at {inside:?}"
    );
    assert!(
        !is_object(c_out),
        "outside the silhouette {c_out:?} at {outside:?}"
    );
    // and sideways, 0.85 r and 1.6 r to the left (the side of the screen away from
    // finger 0's link)
    let left_in = rgb(&pix, cam.px(add_scaled(centre, -0.85 * r, cam.right)));
    assert!(is_object(left_in), "left, inside: {left_in:?}");

    // hiding the object changes the picture there: the centre is no longer the object
    let (hidden, _) = render(&page, &format!("hide=object,{OVERLAYS}"), &root, "hidden");
    let h_centre = rgb(&hidden, c);
    assert!(!is_object(h_centre), "hidden object, centre {h_centre:?}");
    let changed = pix
        .pixels()
        .iter()
        .zip(hidden.pixels())
        .filter(|(a, b)| a != b)
        .count();
    // the ball's disc covers π (r f / z)² px ≈ thousands; the rest of the page is the same
    assert!(changed > 2000, "{changed} pixels changed");
}

#[test]
fn a_history_gives_a_slider_and_the_frame_moves_the_object() {
    let root = tmp("view", "history");
    let hand = write_hand(&root, "back.stl");
    // the solved start, and the same state with the ball moved by 2.4 r along x (not an
    // equilibrium: the view evaluates a history's states, it does not solve them)
    let o = graspc(&[
        "compliance",
        s(&hand),
        "--package-path",
        s(&root.join("pkgs")),
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let answer = cli::json(&o);
    let mut moved = answer["state"].clone();
    moved["u"][0] = serde_json::json!(moved["u"][0].as_f64().unwrap() + 120.0);
    let states = serde_json::json!([answer["state"].clone(), answer["state"].clone(), moved]);
    let hist = root.join("history.json");
    std::fs::write(&hist, serde_json::to_string(&states).unwrap()).unwrap();
    let page = root.join("history.html");
    let (o, html) = view(&root, &hand, &page, &["--history", s(&hist)]);
    assert!(o.status.success(), "view --history failed: {}", stderr(&o));
    let scene = scene_of(&html);
    let frames = scene["frames"].as_array().expect("frames");
    assert_eq!(frames.len(), 3);
    assert_eq!(
        frames[2]["equilibrium"], false,
        "the moved state is flagged"
    );
    let cam = Pinhole::of(&scene);
    let c0 = cam.px(v3(&frames[0]["object"]["p"]));
    let c2 = cam.px(v3(&frames[2]["object"]["p"]));
    // the two centres are far apart on the screen (the ball moved 2.4 r)
    assert!((c0.0 - c2.0).hypot(c0.1 - c2.1) > 100.0, "{c0:?} {c2:?}");
    let (first, dom) = render(&page, &format!("hide={OVERLAYS}"), &root, "frame0");
    assert!(
        dom.contains("id=\"graspc-slider\""),
        "several frames: a slider"
    );
    assert!(dom.contains("max=\"2\""), "the slider has the 3 frames");
    assert!(dom.contains("data-frame=\"0\""));
    let (last, dom) = render(&page, &format!("hide={OVERLAYS}&frame=2"), &root, "frame2");
    assert!(dom.contains("data-frame=\"2\""), "#frame=2 shows frame 2");
    assert!(
        is_object(rgb(&first, c0)),
        "frame 0: the ball at its centre"
    );
    assert!(
        !is_object(rgb(&first, c2)),
        "frame 0: not yet where it moves"
    );
    assert!(
        is_object(rgb(&last, c2)),
        "frame 2: the ball where it moved"
    );
    assert!(
        !is_object(rgb(&last, c0)),
        "frame 2: gone from where it was"
    );

    // a sweep's JSON lines: one frame per answer, labelled by case
    let o = graspc(&[
        "sweep",
        s(&hand),
        "--package-path",
        s(&root.join("pkgs")),
        "--grid",
        "kq=200:400:3",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let lines = root.join("sweep.jsonl");
    std::fs::write(&lines, &o.stdout).unwrap();
    let page = root.join("sweep.html");
    let (o, html) = view(&root, &hand, &page, &["--history", s(&lines)]);
    assert!(o.status.success(), "view of a sweep failed: {}", stderr(&o));
    let scene = scene_of(&html);
    let labels: Vec<&str> = scene["frames"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["label"].as_str().unwrap())
        .collect();
    assert_eq!(labels.len(), 3, "{labels:?}");
    assert!(labels[0].starts_with("case "), "{labels:?}");
}

#[test]
fn a_regulation_history_is_re_solved_per_iteration() {
    let root = tmp("view", "regulate");
    let hand = write_hand(&root, "back.stl");
    // a regulation's JSON: only its `history` records matter (k_q and σ per iteration)
    let o = graspc(&[
        "compliance",
        s(&hand),
        "--package-path",
        s(&root.join("pkgs")),
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let answer = cli::json(&o);
    let n_q = answer["state"]["kq"].as_array().unwrap().len();
    let sigma = answer["state"]["sigma"].clone();
    let reg = serde_json::json!({
        "state": answer["state"].clone(),
        "history": [
            {"iteration": 0, "kq": vec![300.0; n_q], "sigma": sigma.clone()},
            {"iteration": 1, "kq": vec![600.0; n_q], "sigma": sigma.clone()},
        ]
    });
    let file = root.join("regulate.json");
    std::fs::write(&file, serde_json::to_string(&reg).unwrap()).unwrap();
    let page = root.join("regulate.html");
    let (o, html) = view(&root, &hand, &page, &["--history", s(&file)]);
    assert!(o.status.success(), "{}", stderr(&o));
    let scene = scene_of(&html);
    let frames = scene["frames"].as_array().unwrap();
    assert_eq!(frames.len(), 2);
    assert_eq!(frames[1]["label"], "iteration 1");
    // re-solved: both are equilibria
    assert!(frames.iter().all(|f| f["equilibrium"] == true));
    // a file with no state is an input error (exit 2), not a panic
    std::fs::write(root.join("empty.json"), "[]").unwrap();
    let (o, _) = view(
        &root,
        &hand,
        &root.join("empty.html"),
        &["--history", s(&root.join("empty.json"))],
    );
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("no state"), "{}", stderr(&o));
}

#[test]
fn a_model_whose_meshes_are_missing_still_views_and_names_them() {
    let root = tmp("view", "missing");
    let hand = write_hand(&root, "gone.stl");
    let page = root.join("missing.html");
    let (o, html) = view(&root, &hand, &page, &[]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("warning") && stderr(&o).contains("gone.stl"),
        "the missing mesh is named: {}",
        stderr(&o)
    );
    let scene = scene_of(&html);
    let warnings = scene["warnings"].as_array().expect("warnings");
    assert!(
        warnings
            .iter()
            .any(|w| w.as_str().unwrap().contains("gone.stl")),
        "{warnings:?}"
    );
    // the two finger meshes are still drawn
    assert_eq!(scene["meshes"].as_array().map(Vec::len), Some(2));
    let (pix, dom) = render(&page, "", &root, "missing");
    assert!(dom.contains("gone.stl"), "the page names the missing mesh");
    let ink = pix
        .pixels()
        .iter()
        .filter(|p| (p.red(), p.green(), p.blue()) != (255, 255, 255))
        .count();
    assert!(ink > (W * H / 20) as usize, "{ink}");
}

/// The pixels of a hue (within 8°) at saturation above 0.85: the force arrows' colours
/// are fully saturated (#0072b2 hue 202°, #d55e00 hue 24°, saturation 1; Lambert
/// shading scales the channels alike, keeping the saturation above 0.9 down to the
/// ambient 0.35), the rest of this hand's page is not (the object 0.34, finger 1's
/// #56b4e9 0.63) or of another hue (the red and green meshes 0° and 120°, finger 3's
/// #f0e442 56°).
fn count_hue(p: &Pixmap, hue: f64) -> usize {
    p.pixels()
        .iter()
        .filter(|c| {
            let c = c.demultiply();
            let (h, s) = hue_sat([c.red(), c.green(), c.blue()]);
            (h - hue).abs() < 8.0 && s > 0.85
        })
        .count()
}

#[test]
fn forces_are_drawn_in_their_validity_colour_and_their_layer_toggles() {
    let root = tmp("view", "forces");
    let hand = write_hand(&root, "back.stl");
    let pkgs = root.join("pkgs");
    // σ = +0.1 closes the fingers on the ball (every contact pushes, 0.51 N: valid);
    // σ = −0.1 opens them (every contact pulls: invalid)
    for (sigma, name, hue, other) in [
        ("0.1", "valid", 202.0, 24.0),
        ("-0.1", "invalid", 24.0, 202.0),
    ] {
        let o = graspc(&[
            "compliance",
            s(&hand),
            "--package-path",
            s(&pkgs),
            "--sigma",
            sigma,
            "--json",
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        let st = root.join(format!("{name}.json"));
        std::fs::write(&st, &o.stdout).unwrap();
        let page = root.join(format!("{name}.html"));
        let (o, html) = view(&root, &hand, &page, &["--state", s(&st)]);
        assert!(o.status.success(), "{}", stderr(&o));
        let scene = scene_of(&html);
        let contacts = scene["frames"][0]["contacts"].as_array().unwrap();
        assert!(
            contacts.iter().all(|c| c["valid"] == (name == "valid")),
            "{name}: {contacts:?}"
        );
        if name == "valid" {
            // every layer (the README's picture, docs/figures/view-test-hand.png)
            let (all, dom) = render(&page, "", &root, "valid-all");
            assert!(
                dom.contains("state valid.json"),
                "the page names its state file"
            );
            assert!(count_hue(&all, hue) > 300);
        }
        // the contact frames' blue axis (#377eb8, saturation 0.70) stays out of the count
        let (with, _) = render(&page, "hide=frames", &root, &format!("{name}-forces"));
        let (without, _) = render(&page, "hide=frames,forces", &root, &format!("{name}-none"));
        // the legend's two swatches (14 × 8 px each) have both colours on every page:
        // counted as the difference of the two pictures
        let (n, n_other) = (count_hue(&with, hue), count_hue(&with, other));
        let (n_off, n_other_off) = (count_hue(&without, hue), count_hue(&without, other));
        eprintln!(
            "{name}: {n} px of hue {hue} ({n_off} with the forces hidden), {n_other} of {other} ({n_other_off})"
        );
        // four arrows 0.8 L long and 0.05 L thick, most in view: hundreds of pixels
        assert!(
            n > n_off + 300,
            "{name}: {n} px of the force colour, {n_off} without the forces"
        );
        // none of the other validity colour (30 px for antialiased edges of other hues)
        assert!(
            n_other.abs_diff(n_other_off) < 30,
            "{name}: {n_other} px of the other validity colour, {n_other_off} without the forces"
        );
    }
}
