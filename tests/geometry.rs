//! The hand's collision geometry (graspc::geometry) on a test hand this file writes: a ROS
//! package `mini_hand` (package.xml, urdf/, meshes/) whose links are binary STL, ASCII
//! STL and OBJ boxes and URDF primitives, lengths in metres. Checked against closed forms
//! written here: the meshes' vertices in mm, the box–ball distance, the crossing fingers'
//! penetration, the pair rule, and the package-root containment.

#[path = "common/mesh.rs"]
mod mesh;
use mesh::{ascii_stl, binary_stl, box_triangles, obj};

use std::path::{Path, PathBuf};

use graspc::codegen::kinematics::Pose;
use graspc::codegen::shape::Shape;
use graspc::geometry::collide::Colliders;
use graspc::geometry::{self, Elements, Geometry, PackageRoots};

/// A fresh directory under the test target's temporary directory.
fn tmp(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("geometry")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("tmp dir");
    d
}

/// Finger `f` of the test hand: base at (x, y, 10 mm) on the palm, two links along z
/// (the second 40 mm above the first), flexing about y; `prox` and `dist` are the
/// links' `<collision>` contents.
fn finger(f: &str, x: f64, y: f64, prox: &str, dist: &str) -> String {
    format!(
        r#"
  <link name="{f}_prox"><collision>{prox}</collision></link>
  <link name="{f}_dist"><collision>{dist}</collision></link>
  <joint name="{f}_j1" type="revolute"><parent link="palm"/><child link="{f}_prox"/>
    <origin xyz="{x} {y} 0.01"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="{f}_j2" type="revolute"><parent link="{f}_prox"/><child link="{f}_dist"/>
    <origin xyz="0 0 0.04"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>"#
    )
}

/// Write the package under `ws/src/mini_hand` (the URDF's `urdf` text given) with the
/// model directory `model/` beside the package; the model directory.
fn write_hand(ws: &Path, urdf: &str) -> PathBuf {
    let pkg = ws.join("src/mini_hand");
    std::fs::create_dir_all(pkg.join("urdf")).unwrap();
    std::fs::create_dir_all(pkg.join("meshes")).unwrap();
    std::fs::write(
        pkg.join("package.xml"),
        "<package format=\"3\"><name>mini_hand</name></package>\n",
    )
    .unwrap();
    // a 10 × 10 × 40 mm box from the joint up, in metres
    let link_box = box_triangles([-0.005, -0.005, 0.0], [0.005, 0.005, 0.04]);
    std::fs::write(pkg.join("meshes/prox.stl"), binary_stl(&link_box)).unwrap();
    std::fs::write(pkg.join("meshes/dist.stl"), ascii_stl(&link_box)).unwrap();
    std::fs::write(pkg.join("meshes/dist.obj"), obj(&link_box)).unwrap();
    std::fs::write(pkg.join("urdf/mini.urdf"), urdf).unwrap();
    let model = ws.join("model");
    std::fs::create_dir_all(&model).unwrap();
    // f2's joints are not actuated: they stand at 0
    let joints: Vec<String> = ["f0", "f1"]
        .iter()
        .flat_map(|f| [format!("\"{f}_j1\""), format!("\"{f}_j2\"")])
        .collect();
    let contact = |f: &str, n: f64| {
        format!(
            "[[contact]]\nname = \"{f}_pad\"\nlink = \"{f}_dist\"\ntype = \"hard\"\nxyz = [0.0, 0.0, 0.03]\nnormal = [{n}, 0.0, 0.0]\nfriction = 0.5\nstiffness = 5.0\n"
        )
    };
    std::fs::write(
        model.join("model.toml"),
        format!(
            r#"kind = "spatial"
urdf = "../src/mini_hand/urdf/mini.urdf"
urdf_length_unit = "m"

[hand]
joints = [{}]
q0 = [0.0, 0.0, 0.0, 0.0]

[object]
u0 = [0.0, 0.0, 60.0, 0.0, 0.0, 0.0]

[stiffness]
kq = 300.0
kq_min = 100.0
kq_max = 1000.0

[synergy]
names = ["close"]
matrix = [[1.0], [1.0], [-1.0], [-1.0]]

{}
{}"#,
            joints.join(", "),
            contact("f0", 1.0),
            contact("f1", -1.0)
        ),
    )
    .unwrap();
    model
}

/// The test hand's URDF: palm box; f0 at x = −20 mm (a binary STL proximal, `dist0` the
/// distal's geometry), f1 at x = +20 mm (the STL and a URDF box), f2 at (−15, 8) mm (an
/// OBJ proximal by a relative path, overlapping f0's at the zero posture: boxes 10 mm
/// wide, 5 mm apart in x and 8 mm in y).
fn urdf(dist0: &str) -> String {
    let mesh = |f: &str| format!("<geometry><mesh filename=\"{f}\"/></geometry>");
    format!(
        r#"<?xml version="1.0"?>
<robot name="mini">
  <link name="palm"><collision><origin xyz="0 0 0.005"/><geometry><box size="0.08 0.04 0.01"/></geometry></collision></link>
  {}
  {}
  {}
</robot>
"#,
        finger(
            "f0",
            -0.02,
            0.0,
            &mesh("package://mini_hand/meshes/prox.stl"),
            &format!("<geometry>{dist0}</geometry>")
        ),
        finger(
            "f1",
            0.02,
            0.0,
            &mesh("package://mini_hand/meshes/prox.stl"),
            r#"<origin xyz="0 0 0.02"/><geometry><box size="0.01 0.01 0.04"/></geometry>"#,
        ),
        finger(
            "f2",
            -0.015,
            0.008,
            &mesh("../meshes/dist.obj"),
            r#"<geometry><sphere radius="0.005"/></geometry>"#
        ),
    )
}

fn load(dir: &Path) -> graspc::codegen::Model {
    graspc::codegen::model::load(dir).expect("the test hand loads")
}

fn roots(model: &graspc::codegen::Model) -> PackageRoots {
    PackageRoots::with_env(&model.urdf_file, &[], None)
}

/// The distance from `p` to the axis-aligned box [lo, hi] (0 inside).
fn point_box(p: [f64; 3], lo: [f64; 3], hi: [f64; 3]) -> f64 {
    (0..3)
        .map(|i| (lo[i] - p[i]).max(0.0).max(p[i] - hi[i]))
        .map(|d| d * d)
        .sum::<f64>()
        .sqrt()
}

#[test]
fn meshes_load_in_mm_with_their_scale_and_resolve_through_the_package() {
    let ws = tmp("load");
    let dist0 = r#"<mesh filename="package://mini_hand/meshes/dist.stl" scale="2 1 1"/>"#;
    let dir = write_hand(&ws, &urdf(dist0));
    let model = load(&dir);
    let g = geometry::read(&model, &roots(&model), Elements::Collision).expect("geometry");
    assert!(g.warnings.is_empty(), "{:?}", g.warnings);
    let bounds = |link: &str| {
        let s = g
            .shapes
            .iter()
            .find(|s| s.link == link)
            .expect("link has a shape");
        let Geometry::Mesh { mesh, .. } = &s.geometry else {
            panic!("{link} is not a mesh");
        };
        assert_eq!(mesh.triangles.len(), 12, "{link}: a box is 12 triangles");
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for v in &mesh.vertices {
            for i in 0..3 {
                lo[i] = lo[i].min(v[i]);
                hi[i] = hi[i].max(v[i]);
            }
        }
        (lo, hi)
    };
    // the files hold f32 metres: 0.005 m is 5 mm to f32's 6e-8 relative, 3e-7 mm
    let close = |a: [f64; 3], b: [f64; 3]| a.iter().zip(&b).all(|(x, y)| (x - y).abs() < 1e-5);
    let (lo, hi) = bounds("f0_prox");
    assert!(
        close(lo, [-5.0, -5.0, 0.0]) && close(hi, [5.0, 5.0, 40.0]),
        "{lo:?} {hi:?}"
    );
    // scale="2 1 1" doubles x
    let (lo, hi) = bounds("f0_dist");
    assert!(
        close(lo, [-10.0, -5.0, 0.0]) && close(hi, [10.0, 5.0, 40.0]),
        "{lo:?} {hi:?}"
    );
    // the OBJ, by a path relative to the URDF's folder
    let (lo, hi) = bounds("f2_prox");
    assert!(
        close(lo, [-5.0, -5.0, 0.0]) && close(hi, [5.0, 5.0, 40.0]),
        "{lo:?} {hi:?}"
    );
    let Geometry::Box(e) = g.shapes.iter().find(|s| s.link == "palm").unwrap().geometry else {
        panic!("palm is a box");
    };
    assert!(close(e, [80.0, 40.0, 10.0]));
}

#[test]
fn ball_distances_and_crossing_fingers_match_closed_forms() {
    let ws = tmp("distances");
    let dir = write_hand(
        &ws,
        &urdf(r#"<mesh filename="package://mini_hand/meshes/dist.stl"/>"#),
    );
    let model = load(&dir);
    let g = geometry::read(&model, &roots(&model), Elements::Collision).expect("geometry");
    let c = Colliders::new(&model, &g);
    assert!(c.warnings.is_empty(), "{:?}", c.warnings);

    // the pair rule: adjacent links and f0/f2's proximals (overlapping at zero) are not
    // checked; the two distal links are
    let pairs = c.checked_pairs();
    let has = |a: &str, b: &str| {
        pairs
            .iter()
            .any(|(x, y)| (x == a && y == b) || (x == b && y == a))
    };
    assert!(has("f0_dist", "f1_dist"), "{pairs:?}");
    assert!(
        !has("palm", "f0_prox") && !has("f0_prox", "f0_dist"),
        "{pairs:?}"
    );
    assert!(
        !has("f0_prox", "f2_prox"),
        "touching at the zero posture: {pairs:?}"
    );

    // a 10 mm ball at (x, 0, 70) mm beside f0's distal box (x ∈ [−25, −15], z ∈ [50, 90]
    // at q = 0): distance x − (−15) − 10; inside by 3 mm it penetrates 3 mm
    let q0 = vec![0.0; 4];
    let ball = Shape::Sphere { radius: 10.0 };
    let t_ab = |p: [f64; 3]| Pose::from_xyz_rpy(p, [0.0; 3]);
    for (x, expect) in [(0.0, 5.0), (-2.0, 3.0), (-8.0, -3.0)] {
        let d = c.object(&g, &model, &q0, &ball, &t_ab([x, 0.0, 70.0]));
        let dist = d
            .iter()
            .find(|k| k.a == "f0_dist")
            .expect("f0_dist")
            .distance;
        // parry's queries on a polyhedron and a ball are exact up to rounding (the mesh's
        // f32 vertices: 3e-7 mm) and its GJK/EPA termination, 1e-6 of the scale here
        assert!((dist - expect).abs() < 1e-5, "x = {x}: {dist} vs {expect}");
    }
    // f1's distal is a URDF box at its origin (0, 0, 20) mm in the link: the ball at
    // (12, 0, 110) is over its top face corner region; the closed form by point–box
    let p = [12.0, 0.0, 110.0];
    let d = c.object(&g, &model, &q0, &ball, &t_ab(p));
    let dist = d
        .iter()
        .find(|k| k.a == "f1_dist")
        .expect("f1_dist")
        .distance;
    let expect = point_box(p, [15.0, -5.0, 50.0], [25.0, 5.0, 90.0]) - 10.0;
    assert!((dist - expect).abs() < 1e-6, "{dist} vs {expect}");
    // at a flexion of f0_j1 by θ about y the distal box is rotated about (−20, 0, 10):
    // the ball centre mapped into the box's frame gives the distance (point–box minus
    // the radius, as the centre is outside the box)
    let th: f64 = 0.4;
    let mut q = q0.clone();
    q[0] = th;
    let p = [10.0, 0.0, 90.0];
    let d = c.object(&g, &model, &q, &ball, &t_ab(p));
    let dist = d
        .iter()
        .find(|k| k.a == "f0_dist")
        .expect("f0_dist")
        .distance;
    // R_y(θ)ᵀ (p − base) − (0, 0, 40)
    let (s, co) = th.sin_cos();
    let v = [p[0] + 20.0, p[1], p[2] - 10.0];
    let local = [co * v[0] - s * v[2], v[1], s * v[0] + co * v[2] - 40.0];
    let outside = point_box(local, [-5.0, -5.0, 0.0], [5.0, 5.0, 40.0]);
    assert!(
        outside > 0.0 && outside < 10.0,
        "the ball's centre is outside, the ball penetrates"
    );
    let expect = outside - 10.0;
    assert!((dist - expect).abs() < 1e-5, "{dist} vs {expect}");

    // crossing: f0 flexes towards +x and f1 towards −x by θ = 0.6 at the first joint;
    // the distal boxes' inner edges cross at z where they meet; separated at θ = 0.1
    let clear = |t0: f64, t1: f64| {
        let mut q = q0.clone();
        q[0] = t0;
        q[2] = t1;
        c.links(&g, &model, &q)
            .into_iter()
            .find(|k| {
                (k.a == "f0_dist" && k.b == "f1_dist") || (k.a == "f1_dist" && k.b == "f0_dist")
            })
            .expect("the distal pair is checked")
            .distance
    };
    // straight, the boxes 10 mm wide at x = ∓20 mm: their inner faces 30 mm apart
    assert!((clear(0.0, 0.0) - 30.0).abs() < 1e-5, "{}", clear(0.0, 0.0));
    // bent towards each other by θ (a rotation about +y moves f0's top to +x): a distal
    // box's inner top corner is at x = ∓(20 − 5 cos θ − 80 sin θ), past the middle from
    // 80 sin θ + 5 cos θ > 20 (θ ≈ 0.19); at θ = 0.6 it is 29 mm past: they overlap
    assert!(clear(0.6, -0.6) < -1.0, "{}", clear(0.6, -0.6));
    assert!(clear(0.1, -0.1) > 0.0, "{}", clear(0.1, -0.1));
}

#[test]
fn mesh_names_that_leave_the_package_or_do_not_parse_are_named_errors() {
    let ws = tmp("errors");
    let outside = ws.join("outside.stl");
    std::fs::write(&outside, ascii_stl(&box_triangles([0.0; 3], [1.0; 3]))).unwrap();
    for (mesh, needle) in [
        (
            "package://mini_hand/../../../../../../../etc/passwd",
            "outside the package roots",
        ),
        ("/etc/passwd", "outside the package roots"),
        ("file:///etc/passwd", "outside the package roots"),
        (outside.to_str().unwrap(), "outside the package roots"),
        (
            "package://other_hand/meshes/a.stl",
            "no package `other_hand`",
        ),
        ("http://example.com/a.stl", "only package:// and file://"),
        (
            "package://mini_hand/urdf/mini.urdf",
            "unsupported mesh format `.urdf`",
        ),
    ] {
        let dist0 = format!("<mesh filename=\"{mesh}\"/>");
        let dir = write_hand(&ws, &urdf(&dist0));
        let model = load(&dir);
        let e = geometry::read(&model, &roots(&model), Elements::Collision).expect_err("refused");
        let msg = e.to_string();
        assert_eq!(e.kind(), "mesh", "{msg}");
        assert!(
            msg.contains(needle) && msg.contains("f0_dist"),
            "{mesh}: {msg}"
        );
    }
    // a symbolic link inside the package to a file outside it
    #[cfg(unix)]
    {
        let link = ws.join("src/mini_hand/meshes/link.stl");
        let _ = std::fs::remove_file(&link);
        std::os::unix::fs::symlink(&outside, &link).unwrap();
        let dir = write_hand(
            &ws,
            &urdf(r#"<mesh filename="package://mini_hand/meshes/link.stl"/>"#),
        );
        let model = load(&dir);
        let e = geometry::read(&model, &roots(&model), Elements::Collision).expect_err("refused");
        assert!(e.to_string().contains("outside the package roots"), "{e}");
    }
    // a truncated binary STL does not parse
    let dir = write_hand(
        &ws,
        &urdf(r#"<mesh filename="package://mini_hand/meshes/bad.stl"/>"#),
    );
    let mut bad = binary_stl(&box_triangles([0.0; 3], [1.0; 3]));
    bad.truncate(150);
    std::fs::write(ws.join("src/mini_hand/meshes/bad.stl"), bad).unwrap();
    let model = load(&dir);
    let e = geometry::read(&model, &roots(&model), Elements::Collision).expect_err("refused");
    assert_eq!(e.kind(), "mesh", "{e}");
    // a missing mesh is a warning naming it and what is not checked
    let dir = write_hand(
        &ws,
        &urdf(r#"<mesh filename="package://mini_hand/meshes/none.stl"/>"#),
    );
    let model = load(&dir);
    let g = geometry::read(&model, &roots(&model), Elements::Collision).expect("a warning only");
    assert!(
        g.warnings
            .iter()
            .any(|w| w.contains("none.stl") && w.contains("not checked for collisions")),
        "{:?}",
        g.warnings
    );
}
