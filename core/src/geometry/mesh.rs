//! Mesh files (STL binary and ASCII, OBJ, Collada) read through the `mesh-loader` crate,
//! bounded like every other input: a file larger than [`MAX_MESH_BYTES`] or with more
//! than [`MAX_MESH_TRIANGLES`] triangles is refused, every file the parser asks for (an
//! OBJ's material library) must lie inside the package roots, and a parser panic is an
//! error, not a crash. Collada's `<unit>` is applied by the loader; its `up_axis` is not.

use std::io::Read;
use std::path::Path;

use super::resolve::{PackageRoots, Resolved};

/// Largest mesh file read, bytes (a 10⁶-triangle binary STL is 50 MB).
pub const MAX_MESH_BYTES: u64 = 256 << 20;

/// Most triangles one mesh may have.
pub const MAX_MESH_TRIANGLES: usize = 4_000_000;

/// A triangle mesh in its geometry frame, mm (the URDF's `scale` and length unit applied).
#[derive(Debug, Clone, PartialEq)]
pub struct TriMesh {
    /// Vertices, mm.
    pub vertices: Vec<[f64; 3]>,
    /// Triangles, as indices into `vertices`.
    pub triangles: Vec<[u32; 3]>,
}

/// Read the mesh at `path` (already resolved inside `roots`), scaling each vertex by
/// `scale` (the URDF's per-axis `scale`) and `unit` (mm per URDF length unit).
pub fn load(
    path: &Path,
    roots: &PackageRoots,
    scale: [f64; 3],
    unit: f64,
) -> Result<TriMesh, String> {
    let reader = |p: &Path| -> std::io::Result<Vec<u8>> {
        let inside = roots
            .contain(&p.display().to_string(), p)
            .map_err(|e| std::io::Error::other(e.to_string()))?;
        let Resolved::Found(p) = inside else {
            return Err(std::io::Error::new(
                std::io::ErrorKind::NotFound,
                format!("{} does not exist", p.display()),
            ));
        };
        let f = std::fs::File::open(&p)?;
        let mut bytes = Vec::new();
        f.take(MAX_MESH_BYTES + 1).read_to_end(&mut bytes)?;
        if bytes.len() as u64 > MAX_MESH_BYTES {
            return Err(std::io::Error::other(format!(
                "{} is larger than {} MB",
                p.display(),
                MAX_MESH_BYTES >> 20
            )));
        }
        Ok(bytes)
    };
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .unwrap_or_default();
    if !matches!(ext.as_str(), "stl" | "obj" | "dae") {
        return Err(format!(
            "unsupported mesh format `.{ext}` (STL, OBJ and Collada .dae are read)"
        ));
    }
    let loader = mesh_loader::Loader::default().merge_meshes(true);
    let scene = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        loader.load_with_reader(path, reader)
    }))
    .map_err(|_| "the mesh parser failed on this file".to_string())?
    .map_err(|e| e.to_string())?;
    let mut vertices = Vec::new();
    let mut triangles = Vec::new();
    for m in &scene.meshes {
        let base = vertices.len();
        if m.faces.len() + triangles.len() > MAX_MESH_TRIANGLES {
            return Err(format!("more than {MAX_MESH_TRIANGLES} triangles"));
        }
        for v in &m.vertices {
            let p = [0, 1, 2].map(|i| f64::from(v[i]) * scale[i] * unit);
            if p.iter().any(|x| !x.is_finite()) {
                return Err("a vertex is not finite".into());
            }
            vertices.push(p);
        }
        for f in &m.faces {
            let n = m.vertices.len();
            if f.iter().any(|&i| i as usize >= n) {
                return Err("a face refers to a vertex the mesh does not have".into());
            }
            let off = |i: u32| u32::try_from(base + i as usize).unwrap_or(u32::MAX);
            triangles.push(f.map(off));
        }
    }
    if triangles.is_empty() {
        return Err("the mesh has no triangles".into());
    }
    Ok(TriMesh {
        vertices,
        triangles,
    })
}
