//! Mesh files the tests write for their own hands: triangles of boxes and spheres, and
//! the STL (binary and ASCII) and OBJ texts of a triangle list (metres or whatever the
//! URDF's unit is; the loaders read f32).

#![allow(dead_code)]

/// A triangle: three vertices.
pub type Triangle = [[f64; 3]; 3];

/// The 12 triangles of the box [lo, hi].
pub fn box_triangles(lo: [f64; 3], hi: [f64; 3]) -> Vec<Triangle> {
    let c = |i: usize| {
        [
            if i & 1 == 1 { hi[0] } else { lo[0] },
            if i & 2 == 2 { hi[1] } else { lo[1] },
            if i & 4 == 4 { hi[2] } else { lo[2] },
        ]
    };
    [
        [0, 1, 3, 2],
        [4, 6, 7, 5],
        [0, 4, 5, 1],
        [2, 3, 7, 6],
        [0, 2, 6, 4],
        [1, 5, 7, 3],
    ]
    .iter()
    .flat_map(|q| [[c(q[0]), c(q[1]), c(q[2])], [c(q[0]), c(q[2]), c(q[3])]])
    .collect()
}

/// A UV sphere of radius `r` about `c` with `n` × 2n quads (4 n² triangles).
pub fn sphere_triangles(c: [f64; 3], r: f64, n: usize) -> Vec<Triangle> {
    let p = |i: usize, j: usize| {
        let th = std::f64::consts::PI * i as f64 / n as f64;
        let ph = std::f64::consts::PI * j as f64 / n as f64;
        [
            c[0] + r * th.sin() * ph.cos(),
            c[1] + r * th.sin() * ph.sin(),
            c[2] + r * th.cos(),
        ]
    };
    let mut out = Vec::new();
    for i in 0..n {
        for j in 0..2 * n {
            out.push([p(i, j), p(i + 1, j), p(i + 1, j + 1)]);
            out.push([p(i, j), p(i + 1, j + 1), p(i, j + 1)]);
        }
    }
    out
}

/// A binary STL of the triangles (zero normals: the loaders do not need them).
pub fn binary_stl(tris: &[Triangle]) -> Vec<u8> {
    let mut b = vec![0u8; 80];
    b.extend_from_slice(&(tris.len() as u32).to_le_bytes());
    for t in tris {
        b.extend_from_slice(&[0u8; 12]);
        for v in t {
            for x in v {
                b.extend_from_slice(&(*x as f32).to_le_bytes());
            }
        }
        b.extend_from_slice(&[0u8; 2]);
    }
    b
}

/// An ASCII STL of the triangles.
pub fn ascii_stl(tris: &[Triangle]) -> String {
    let mut s = String::from("solid mesh\n");
    for t in tris {
        s.push_str("  facet normal 0 0 0\n    outer loop\n");
        for v in t {
            s.push_str(&format!("      vertex {} {} {}\n", v[0], v[1], v[2]));
        }
        s.push_str("    endloop\n  endfacet\n");
    }
    s.push_str("endsolid mesh\n");
    s
}

/// An OBJ of the triangles (three vertices each, faces 1-based).
pub fn obj(tris: &[Triangle]) -> String {
    let mut s = String::new();
    for t in tris {
        for v in t {
            s.push_str(&format!("v {} {} {}\n", v[0], v[1], v[2]));
        }
    }
    for i in 0..tris.len() {
        s.push_str(&format!("f {} {} {}\n", 3 * i + 1, 3 * i + 2, 3 * i + 3));
    }
    s
}

/// Write the coloured four-finger hand of the picture tests under `root`: the package
/// `package` (meshes) in `root/pkgs`, the model in `root/hand`. The hand is the metre
/// test hand tests/data/four_finger (fingers at 50 mm on the x and y axes, links up z,
/// q = 0 straight up, tips at z = 70 mm) with a ball of radius 50 mm at (0, 0, 70) (its
/// surface through the four tips). Finger 0's (at x = 50) and finger 2's (at x = −50)
/// first links carry the box mesh `link.stl`, x, y ∈ [−8, 8], z ∈ [0, 40] mm of the link
/// frame, red and green; the palm carries `palm_mesh` in blue (`back.stl`: the box
/// x ∈ [−10, 10], y ∈ [75, 85], z ∈ `back_z` mm, behind the ball in the x-z view; any
/// other name is whatever `extra` writes, or missing). `extra` writes further meshes
/// into the package's `meshes` folder.
pub fn coloured_four_finger(
    root: &std::path::Path,
    package: &str,
    palm_mesh: &str,
    back_z: [f64; 2],
    extra: &dyn Fn(&std::path::Path),
) -> std::path::PathBuf {
    let pkg = root.join("pkgs").join(package);
    std::fs::create_dir_all(pkg.join("meshes")).unwrap();
    std::fs::write(
        pkg.join("package.xml"),
        format!("<package format=\"3\"><name>{package}</name></package>\n"),
    )
    .unwrap();
    std::fs::write(
        pkg.join("meshes/link.stl"),
        binary_stl(&box_triangles([-0.008, -0.008, 0.0], [0.008, 0.008, 0.04])),
    )
    .unwrap();
    std::fs::write(
        pkg.join("meshes/back.stl"),
        binary_stl(&box_triangles(
            [-0.01, 0.075, 1e-3 * back_z[0]],
            [0.01, 0.085, 1e-3 * back_z[1]],
        )),
    )
    .unwrap();
    extra(&pkg.join("meshes"));
    let hand = root.join("hand");
    std::fs::create_dir_all(&hand).unwrap();
    let src = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/four_finger");
    let mesh = |m: &str, mat: &str, rgba: &str| {
        format!(
            "<visual><geometry><mesh filename=\"package://{package}/meshes/{m}\"/></geometry><material name=\"{mat}\"><color rgba=\"{rgba}\"/></material></visual>"
        )
    };
    let urdf = std::fs::read_to_string(src.join("four_finger.urdf"))
        .expect("read")
        .replace(
            r#"<link name="f0_l1"/>"#,
            &format!(
                r#"<link name="f0_l1">{}</link>"#,
                mesh("link.stl", "m0", "1 0 0 1")
            ),
        )
        .replace(
            r#"<link name="f2_l1"/>"#,
            &format!(
                r#"<link name="f2_l1">{}</link>"#,
                mesh("link.stl", "m2", "0 1 0 1")
            ),
        )
        .replace(
            r#"<link name="palm"/>"#,
            &format!(
                r#"<link name="palm">{}</link>"#,
                mesh(palm_mesh, "back", "0 0 1 1")
            ),
        );
    assert_eq!(urdf.matches("<visual>").count(), 3);
    std::fs::write(hand.join("four_finger.urdf"), urdf).unwrap();
    let toml = std::fs::read_to_string(src.join("model.toml"))
        .expect("read")
        .replace(
            "u0 = [0.0, 0.0, 60.0, 0.0, 0.0, 0.0]",
            "u0 = [0.0, 0.0, 70.0, 0.0, 0.0, 0.0]\nshape = \"sphere\"\nradius = 50.0",
        );
    assert!(toml.contains("shape = "));
    std::fs::write(hand.join("model.toml"), toml).unwrap();
    hand
}
