//! `graspc draw` of a hand whose visuals are STL meshes this file writes (a package found
//! through `--package-path`): two fingers, each a box mesh of its own material colour,
//! and a box behind the ball; rendered with resvg. Pixels inside a box's projection
//! (from the URDF origins: the solved start stays at q = 0) are its colour, pixels just
//! outside are not; the ball is drawn over the box behind it; a missing mesh is named
//! and the picture still drawn; a 200 000-triangle sphere is decimated to the budget.

use std::path::{Path, PathBuf};

#[path = "common/cli.rs"]
mod cli;
#[path = "common/mesh.rs"]
mod mesh;
use mesh::{binary_stl, sphere_triangles};
#[path = "common/pixels.rs"]
mod pixels;

use cli::{graspc, stderr};

/// The materials: finger 0 red, finger 2 green, the box behind the ball blue.
const RED: (u8, u8, u8) = (255, 0, 0);
const GREEN: (u8, u8, u8) = (0, 255, 0);
const BLUE: (u8, u8, u8) = (0, 0, 255);

/// The coloured four-finger hand ([`mesh::coloured_four_finger`], package `md_hand`), the
/// box behind the ball at z ∈ [60, 80] mm, and `fine.stl`: a sphere of 4 · 224² = 200 704
/// triangles.
fn write_hand(root: &Path, back_mesh: &str) -> PathBuf {
    mesh::coloured_four_finger(root, "md_hand", back_mesh, [60.0, 80.0], &|meshes| {
        std::fs::write(
            meshes.join("fine.stl"),
            binary_stl(&sphere_triangles([0.0, 0.08, 0.07], 0.01, 224)),
        )
        .unwrap();
    })
}

fn s(p: &Path) -> &str {
    p.to_str().expect("utf-8 path")
}

/// Draw `hand` with `--package-path root/pkgs`; the output, the SVG text.
fn draw(root: &Path, hand: &Path) -> (std::process::Output, String) {
    let out = root.join("hand.svg");
    let o = graspc(&[
        "draw",
        s(hand),
        "--package-path",
        s(&root.join("pkgs")),
        "-o",
        s(&out),
    ]);
    let svg = std::fs::read_to_string(&out).unwrap_or_default();
    (o, svg)
}

/// The picture's x-z view (as the drawing fits it: the same link and visual points).
fn xz_view(root: &Path, hand: &Path) -> graspc_cli::draw::View {
    let m = graspc::fk::load_model(s(hand)).expect("model");
    let roots = graspc::geometry::PackageRoots::with_env(&m.urdf_file, &[root.join("pkgs")], None);
    let vis = graspc::visuals::read_in(&m, &roots).expect("visuals");
    let q = vec![0.0; m.n_q()];
    let (u0, chart0) = graspc::fk::start(&m);
    let fk = graspc::fk::forward(&m, &q, &u0, &chart0);
    let extra = graspc_cli::draw::visual_points(&m, &q, &vis);
    let views = graspc_cli::draw::views_with(&m, &fk, &q, &extra);
    *views.iter().find(|v| v.axes == (0, 2)).expect("x-z view")
}

#[test]
fn meshes_are_drawn_in_their_colours_where_the_links_are_and_behind_the_ball() {
    let root = cli::tmp("draw_meshes", "colours");
    let hand = write_hand(&root, "back.stl");
    let (o, svg) = draw(&root, &hand);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    // the solved start stays at q = 0 (no preload): the poses are the URDF origins
    let c = graspc(&[
        "compliance",
        s(&hand),
        "--package-path",
        s(&root.join("pkgs")),
        "--json",
    ]);
    let st = cli::json(&c);
    for q in st["state"]["q"].as_array().expect("q") {
        assert!(q.as_f64().expect("number").abs() < 1e-9, "{st}");
    }
    let pix = pixels::render_str(&svg, Some(&root.join("hand.png")));
    let view = xz_view(&root, &hand);
    // the boxes' faces toward the x-z view's viewer have |n·v| = 1: drawn in their
    // material's colour exactly; a sample 3 mm (≥ 5 px at this view's scale, beyond the
    // anti-aliased edge pixel) inside or outside an edge is of one shape alone
    assert!(view.scale * 3.0 >= 5.0, "scale {}", view.scale);
    let at = |p: [f64; 3]| pixels::rgb(&pix, view.px(p));
    for z in [8.0, 20.0] {
        // f0's box spans x 42..58 (its segment, 5 px wide, runs up x = 50); f2's −58..−42
        assert_eq!(at([55.0, 0.0, z]), RED, "f0 at z = {z}");
        assert_ne!(at([61.0, 0.0, z]), RED, "beside f0 at z = {z}");
        assert_eq!(at([-55.0, 0.0, z]), GREEN, "f2 at z = {z}");
        assert_ne!(at([-61.0, 0.0, z]), GREEN, "beside f2 at z = {z}");
    }
    // above the box's top (z = 40; 3 mm up) not red
    assert_ne!(at([55.0, 0.0, 43.0]), RED);
    // the box behind the ball (x −10..10, z 60..80, all inside the ball's disc): at
    // (5, 65) (off the segments of fingers 1 and 3 at x = 0) the ball, its fill
    // #9ec9f0 at opacity 0.6, is drawn over the blue: (95, 121, 246), ±2 a channel
    // for rounding
    let c = at([5.0, 0.0, 65.0]);
    assert_ne!(c, BLUE, "the ball is in front of the box behind it");
    let blend = |o: u8, b: u8| (0.6 * f64::from(o) + 0.4 * f64::from(b)).round() as i32;
    let want = (blend(0x9e, 0), blend(0xc9, 0), blend(0xf0, 255));
    assert!(
        (i32::from(c.0) - want.0).abs() <= 2
            && (i32::from(c.1) - want.1).abs() <= 2
            && (i32::from(c.2) - want.2).abs() <= 2,
        "{c:?} vs {want:?}"
    );
    // the fingers are labelled
    for c in ["f0_pad", "f1_pad", "f2_pad", "f3_pad"] {
        let label = format!("class=\"finger-label\" data-contact=\"{c}\"");
        assert_eq!(svg.matches(&label).count(), 3, "{c} labelled in each view");
    }
}

#[test]
fn a_missing_mesh_is_named_and_the_rest_drawn() {
    let root = cli::tmp("draw_meshes", "missing");
    let hand = write_hand(&root, "nothere.stl");
    let (o, svg) = draw(&root, &hand);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let err = stderr(&o);
    assert!(
        err.contains("meshes/nothere.stl") && err.contains("not found"),
        "{err}"
    );
    assert!(
        svg.contains("0 box/cylinder/sphere and 2 mesh drawn, 1 not drawn"),
        "legend"
    );
    let pix = pixels::render_str(&svg, None);
    let view = xz_view(&root, &hand);
    assert_eq!(pixels::rgb(&pix, view.px([55.0, 0.0, 20.0])), RED);
}

#[test]
fn a_fine_mesh_is_decimated_to_the_budget() {
    let root = cli::tmp("draw_meshes", "fine");
    let hand = write_hand(&root, "fine.stl");
    let (o, svg) = draw(&root, &hand);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    // one triangle is a `<polygon fill="#rrggbb" points="…"/>` of three 1-decimal page
    // points: at most 40 + 3 × 14 = 82 bytes; three views of at most the budget's
    // 15 000 triangles: 3.7 MB, and the rest of the picture is under 0.1 MB
    let budget = graspc_cli::draw::MESH_TRIANGLE_BUDGET;
    assert_eq!(budget, 15_000);
    assert!(svg.len() < 3_800_000, "{} bytes", svg.len());
    let polygons = svg.matches("<polygon").count();
    assert!(polygons <= 3 * budget + 200, "{polygons}");
    // the sphere is drawn: many triangles, not a handful (a 20 mm sphere at this view's
    // scale, 3 views)
    assert!(polygons > 3000, "{polygons}");
    assert!(svg.contains("of 200728 triangles"), "legend");
}
