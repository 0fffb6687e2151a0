//! A grasp as a 3D scene for the interactive view ([`crate::view::html`]): the URDF's
//! visuals (meshes decimated to [`TRIANGLE_BUDGET`], boxes, cylinders and spheres as
//! three.js primitives) in their link frames, and per frame (one state, or the states of
//! a regulation's or a sweep's history) the visuals' poses, the link segments and
//! fingertips, the object's pose, the contact frames {O}, the contact forces coloured by
//! validity, the friction cones and the compliance ellipsoid (the translational block of
//! C_g, as `graspc draw` draws it). Lengths are mm in {A}; a pose is a position and the
//! rows of a rotation. The default camera is written into the scene
//! ([`Camera`]) so that anyone can project a point as the view does.
//!
//! Its JSON form (`serde`) is what the page reads; its keys are documented on the
//! structs below.

use std::collections::BTreeMap;

use graspc_codegen::Model;
use graspc_codegen::kinematics::Pose;
use graspc_codegen::model::{ContactType, Kind};
use graspc_codegen::shape::Shape;
use nalgebra::DMatrix;
use serde::Serialize;

use crate::api::{Physics, State};
use crate::visuals::{Visual, VisualShape, Visuals};

/// Most mesh triangles a scene carries, summed over the URDF's meshes: a larger mesh set
/// is decimated ([`crate::visuals::decimate`], vertex clustering), each mesh to its
/// share in proportion to its triangles. A triangle takes about 30 bytes of the page's
/// JSON (half a vertex of three numbers rounded to 0.001 mm, three indices), so the
/// meshes take at most ≈ 0.6 MB, beside the viewer's ≈ 0.6 MB (three.js, minified).
pub const TRIANGLE_BUDGET: usize = 20_000;

/// The vertical field of view of the default camera, degrees.
pub const FOV_DEG: f64 = 35.0;

/// The default camera's direction from the target toward the eye (before
/// normalisation): in front (−y), to the right (+x) and above (+z), so that the x-z view
/// of `graspc draw` is seen obliquely from above.
pub const CAMERA_DIRECTION: [f64; 3] = [0.55, -1.0, 0.6];

/// The colours of the scene (CSS `#rrggbb`).
pub mod colour {
    /// The object.
    pub const OBJECT: &str = "#9ec9f0";
    /// A valid contact force (pushing, inside its cone): Okabe–Ito blue.
    pub const FORCE_VALID: &str = "#0072b2";
    /// An invalid contact force (pulling or outside its cone): Okabe–Ito vermilion.
    pub const FORCE_INVALID: &str = "#d55e00";
    /// The compliance ellipsoid.
    pub const ELLIPSOID: &str = "#7b3294";
    /// A friction cone.
    pub const CONE: &str = "#808080";
    /// The page's background.
    pub const BACKGROUND: &str = "#ffffff";
}

/// The default camera: a perspective (pinhole) camera at `position` looking at `target`
/// with `up` as the screen's up, vertical field of view `fov_deg`; the aspect ratio is
/// the canvas's width / height (the whole window). When the aspect ratio is below 1 the
/// view moves the eye back along (position − target) by the factor 1 / aspect, so that
/// the scene still fits across.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Camera {
    /// The eye, mm in {A}.
    pub position: [f64; 3],
    /// The point looked at (the orbit's centre), mm in {A}.
    pub target: [f64; 3],
    /// The screen's up direction in {A}.
    pub up: [f64; 3],
    /// The vertical field of view, degrees.
    pub fov_deg: f64,
    /// Near clipping distance, mm.
    pub near: f64,
    /// Far clipping distance, mm.
    pub far: f64,
}

/// A pose in {A}: position (mm) and the rotation's rows.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ScenePose {
    /// Position, mm.
    pub p: [f64; 3],
    /// Rotation, rows.
    pub r: [[f64; 3]; 3],
}

impl From<&Pose> for ScenePose {
    fn from(t: &Pose) -> Self {
        ScenePose { p: t.p, r: t.r.0 }
    }
}

/// A visual's geometry in its visual frame.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "type", rename_all = "lowercase")]
pub enum SceneGeometry {
    /// A box centred on the origin.
    Box {
        /// Edge lengths along x, y, z, mm.
        size: [f64; 3],
    },
    /// A cylinder along z centred on the origin.
    Cylinder {
        /// Radius, mm.
        radius: f64,
        /// Length, mm.
        length: f64,
    },
    /// A sphere about the origin.
    Sphere {
        /// Radius, mm.
        radius: f64,
    },
    /// A triangle mesh: the index of [`Scene::meshes`].
    Mesh {
        /// Index into [`Scene::meshes`].
        mesh: usize,
    },
}

/// A (decimated) triangle mesh, in its visual frame.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SceneMesh {
    /// x, y, z of every vertex, mm (rounded to 0.001 mm).
    pub vertices: Vec<f64>,
    /// Three vertex indices per triangle.
    pub triangles: Vec<u32>,
    /// The mesh's triangles before decimation.
    pub source_triangles: usize,
}

/// One of the URDF's visuals.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SceneVisual {
    /// The URDF link.
    pub link: String,
    /// The finger (index into [`Scene::fingers`]) whose chain carries the link; none
    /// for the palm.
    pub finger: Option<usize>,
    /// Its colour: the URDF material's, else its finger's, else the palm's.
    pub colour: String,
    /// Opacity (the material's alpha), 0–1.
    pub opacity: f64,
    /// The geometry.
    pub geometry: SceneGeometry,
}

/// A finger: the chain of one contact.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Finger {
    /// The label (the contact's name).
    pub name: String,
    /// The finger as the visuals and segments name it: the first contact whose chain
    /// starts with the same joint (this contact's own index, or an earlier one's).
    pub finger: usize,
    /// The finger's colour (its meshes without a material, its segments, its label).
    pub colour: String,
}

/// The object's shape (its frame {B}).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SceneObject {
    /// The shape: `sphere`, `box` or `cylinder` (along z of {B}); an infinite length is
    /// drawn as 4 L.
    pub shape: String,
    /// Sphere and cylinder radius, mm.
    pub radius: Option<f64>,
    /// Cylinder length, mm.
    pub length: Option<f64>,
    /// Box edge lengths, mm.
    pub size: Option<[f64; 3]>,
    /// The colour.
    pub colour: String,
}

/// One contact at one frame.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SceneContact {
    /// The contact's name.
    pub name: String,
    /// {O}: origin and axes (the rotation's columns are x, y, z of {O}).
    pub frame: ScenePose,
    /// The hand point {H}'s origin (the fingertip), mm.
    pub tip: [f64; 3],
    /// The inward unit normal (into the object).
    pub normal: [f64; 3],
    /// The force on the object, N, in {A} (moments are not drawn).
    pub force: [f64; 3],
    /// Pushing and inside its cone.
    pub valid: bool,
}

/// A friction cone at one frame: apex at the contact point, opening outward (along the
/// outward normal), half-angle atan μ. A force on the object arrives along the inward
/// normal, so its arrow (drawn ending at the contact point) lies inside the drawn cone
/// exactly when the force is inside its friction cone.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SceneCone {
    /// The contact's name.
    pub contact: String,
    /// The apex (the contact point), mm.
    pub apex: [f64; 3],
    /// The outward unit normal.
    pub axis: [f64; 3],
    /// The friction coefficient μ.
    pub mu: f64,
    /// The drawn height along the axis, mm (0.8 L).
    pub height: f64,
}

/// The compliance ellipsoid at one frame: {C f : |f| = 1 N} of the translational block
/// C of C_g, drawn as the image of the unit sphere under `matrix` = k C about `centre`
/// (k = [`Scene::ellipsoid_mm_per_mm_per_n`]). Planar models: the 2×2 block, padded with
/// zeros (an ellipse in the plane).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SceneEllipsoid {
    /// The object's origin, mm.
    pub centre: [f64; 3],
    /// The translational block of C_g, mm/N, rows (3×3).
    pub compliance: [[f64; 3]; 3],
    /// k C, rows: the drawn map of the unit sphere, mm.
    pub matrix: [[f64; 3]; 3],
}

/// One frame: a state of the grasp.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SceneFrame {
    /// What the state is (`start equilibrium`, `iteration 3`, …).
    pub label: String,
    /// An equilibrium (a state given by hand may not be one).
    pub equilibrium: bool,
    /// A valid grasp.
    pub valid: bool,
    /// The physical checks' sentences.
    pub warnings: Vec<String>,
    /// The pose of every visual (order of [`Scene::visuals`]): its visual frame.
    pub visuals: Vec<ScenePose>,
    /// The link segments (joint to joint, the last to each fingertip), mm: pairs of
    /// points, and the finger of each (index into [`Scene::fingers`]).
    pub segments: Vec<([f64; 3], [f64; 3], usize)>,
    /// {B}.
    pub object: ScenePose,
    /// Every contact, model order.
    pub contacts: Vec<SceneContact>,
    /// The friction cones (closed frictional contacts that are not complete).
    pub cones: Vec<SceneCone>,
    /// The compliance ellipsoid.
    pub ellipsoid: Option<SceneEllipsoid>,
}

/// A grasp as a 3D scene.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Scene {
    /// The format's version (1).
    pub version: u32,
    /// The model's name.
    pub model: String,
    /// The page's title.
    pub title: String,
    /// `planar` or `spatial`.
    pub kind: String,
    /// The lengths' unit: `mm`.
    pub units: String,
    /// The model's length scale L, mm.
    pub length_scale: f64,
    /// The default camera.
    pub camera: Camera,
    /// The camera presets of `graspc draw`'s views (`x-y` seen from +z, `x-z` from −y,
    /// `y-z` from +x) and `3d` (the default), at the default camera's distance.
    pub presets: BTreeMap<String, Camera>,
    /// The background colour.
    pub background: String,
    /// The fingers (one per contact).
    pub fingers: Vec<Finger>,
    /// The meshes.
    pub meshes: Vec<SceneMesh>,
    /// The URDF's drawable visuals.
    pub visuals: Vec<SceneVisual>,
    /// The object's shape, when the model declares one.
    pub object: Option<SceneObject>,
    /// Mesh triangles in the scene (after decimation) and the budget.
    pub triangles: usize,
    /// [`TRIANGLE_BUDGET`].
    pub triangle_budget: usize,
    /// How a force is drawn: mm per N (the largest force over the frames is 0.8 L).
    pub force_mm_per_n: f64,
    /// The ellipsoid's scale k, mm per (mm/N): the largest semi-axis bound over the
    /// frames is 0.3 × the scene's size.
    pub ellipsoid_mm_per_mm_per_n: f64,
    /// Visuals not drawn (missing meshes, capsules, …), one sentence each.
    pub warnings: Vec<String>,
    /// The frames (at least one).
    pub frames: Vec<SceneFrame>,
}

/// A state to put in a scene, with its physical checks and C_g (an `eval` or a solve of
/// it).
#[derive(Debug, Clone)]
pub struct FrameInput {
    /// What the state is.
    pub label: String,
    /// The state.
    pub state: State,
    /// Its physical checks.
    pub physics: Physics,
    /// C_g at the state.
    pub compliance: DMatrix<f64>,
}

/// The Okabe–Ito palette (colour-blind safe) of the fingers, in the model's contact
/// order: the colours of `graspc draw`'s meshes.
pub const FINGER_COLOURS: [&str; 7] = [
    "#e69f00", "#56b4e9", "#009e73", "#f0e442", "#0072b2", "#d55e00", "#cc79a7",
];

/// The colour of a visual without a material on a link of no finger (the palm).
pub const PALM_COLOUR: &str = "#a0a0a0";

fn hex(c: &[f64]) -> String {
    let b = |x: f64| (x.clamp(0.0, 1.0) * 255.0).round() as u8;
    format!("#{:02x}{:02x}{:02x}", b(c[0]), b(c[1]), b(c[2]))
}

fn norm(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

/// The finger of a chain: the contact whose chain starts with the same joint (the first
/// such contact), none for an empty chain (the palm).
fn finger_of(model: &Model, chain: &[graspc_codegen::model::ChainJoint]) -> Option<usize> {
    let first = chain.first()?;
    model
        .contacts
        .iter()
        .position(|c| c.chain.first().is_some_and(|j| j.name == first.name))
}

/// Per contact (model order), the force part of a contact-force vector `f` as a force on
/// the object in {A}, N.
fn forces_in_a(model: &Model, fk: &crate::fk::Fk, f: &[f64]) -> Vec<[f64; 3]> {
    let mut out = Vec::new();
    let mut off = 0;
    for (c, cf) in model.contacts.iter().zip(&fk.contacts) {
        let mut v = [0.0; 3];
        for (k, &s) in c.selection.iter().enumerate() {
            if s < 3 {
                v[s] = f.get(off + k).copied().unwrap_or(0.0);
            }
        }
        off += c.selection.len();
        let r = cf.object_rotation;
        out.push([0, 1, 2].map(|i| (0..3).map(|j| r[i][j] * v[j]).sum::<f64>()));
    }
    out
}

fn round3(x: f64) -> f64 {
    (x * 1000.0).round() / 1000.0
}

/// The length scale L of the model (its declared one, else the start's default).
fn length_scale(model: &Model) -> f64 {
    let frames = graspc_codegen::grasp::start_object_frames(model);
    graspc_codegen::grasp::default_length_scale(model, &frames)
}

/// The scene of `model` at `frames` (at least one), with the URDF's `visuals` (read by
/// [`crate::visuals::read_in`]; their warnings are carried into [`Scene::warnings`]).
/// An empty `frames` is a usage error.
pub fn build(
    model: &Model,
    visuals: &Visuals,
    frames: &[FrameInput],
    title: &str,
) -> Result<Scene, crate::errors::Error> {
    if frames.is_empty() {
        return Err(crate::errors::Error::Usage {
            option: "history".into(),
            message: "no state to view".into(),
        });
    }
    let lscale = length_scale(model);
    let planar = model.kind == Kind::Planar;
    let fingers: Vec<Finger> = model
        .contacts
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let finger = finger_of(model, &c.chain).unwrap_or(i);
            Finger {
                name: c.name.clone(),
                finger,
                colour: FINGER_COLOURS[finger % FINGER_COLOURS.len()].to_string(),
            }
        })
        .collect();
    // meshes, decimated to their shares of the budget
    let source: usize = visuals
        .items
        .iter()
        .map(|v| match &v.shape {
            VisualShape::Mesh(m) => m.triangles.len(),
            _ => 0,
        })
        .sum();
    let mut meshes = Vec::new();
    let mut scene_visuals = Vec::new();
    let mut triangles = 0;
    for v in &visuals.items {
        let geometry = match &v.shape {
            VisualShape::Box(e) => SceneGeometry::Box { size: *e },
            &VisualShape::Cylinder { radius, length } => SceneGeometry::Cylinder { radius, length },
            &VisualShape::Sphere(radius) => SceneGeometry::Sphere { radius },
            VisualShape::Mesh(m) => {
                let target = if source > TRIANGLE_BUDGET {
                    (TRIANGLE_BUDGET as f64 * m.triangles.len() as f64 / source as f64) as usize
                } else {
                    m.triangles.len()
                };
                let d = crate::visuals::decimate(m, target);
                triangles += d.triangles.len();
                meshes.push(SceneMesh {
                    vertices: d.vertices.iter().flatten().map(|x| round3(*x)).collect(),
                    triangles: d.triangles.iter().flatten().copied().collect(),
                    source_triangles: m.triangles.len(),
                });
                SceneGeometry::Mesh {
                    mesh: meshes.len() - 1,
                }
            }
        };
        let finger = finger_of(model, &v.chain);
        let (colour, opacity) = match v.rgba {
            Some(c) => (hex(&c), c[3].clamp(0.0, 1.0)),
            None => (
                finger.map_or(PALM_COLOUR.to_string(), |k| fingers[k].colour.clone()),
                1.0,
            ),
        };
        scene_visuals.push(SceneVisual {
            link: v.link.clone(),
            finger,
            colour,
            opacity,
            geometry,
        });
    }
    let object = model.shape.map(|s| {
        let finite = |x: f64| if x.is_finite() { x } else { 4.0 * lscale };
        let (shape, radius, length, size) = match s {
            Shape::Sphere { radius } => ("sphere", Some(radius), None, None),
            Shape::Cylinder { radius, length } => {
                ("cylinder", Some(radius), Some(finite(length)), None)
            }
            Shape::Box { size } => (
                "box",
                None,
                None,
                Some(size.map(|x| {
                    if planar && !x.is_finite() {
                        4.0 * lscale
                    } else {
                        finite(x)
                    }
                })),
            ),
        };
        SceneObject {
            shape: shape.into(),
            radius,
            length,
            size,
            colour: colour::OBJECT.into(),
        }
    });
    let mut out_frames = Vec::new();
    let mut fmax: f64 = 0.0;
    let mut cmax: f64 = 0.0;
    for fi in frames {
        let (u, chart) = crate::fk::state_pose(model, &fi.state);
        let fk = crate::fk::forward(model, &fi.state.q, &u, &chart);
        let q = &fi.state.q;
        let t_ab = crate::fk::object_pose(model, &u, &chart);
        let forces = forces_in_a(model, &fk, &fi.state.f);
        let contacts: Vec<SceneContact> = fk
            .contacts
            .iter()
            .zip(&forces)
            .enumerate()
            .map(|(i, (c, f))| {
                let valid = fi
                    .physics
                    .contacts
                    .get(i)
                    .is_none_or(|r| r.pushing && r.in_cone);
                fmax = fmax.max(norm(*f));
                SceneContact {
                    name: c.name.clone(),
                    frame: ScenePose {
                        p: c.object_position,
                        r: c.object_rotation,
                    },
                    tip: c.hand_position,
                    normal: c.normal,
                    force: *f,
                    valid,
                }
            })
            .collect();
        let mut cones = Vec::new();
        for (i, (c, cf)) in model.contacts.iter().zip(&fk.contacts).enumerate() {
            let open = fi.physics.contacts.get(i).and_then(|r| r.closed) == Some(false);
            if let (false, false, Some(mu)) = (c.ctype == ContactType::Complete, open, c.friction) {
                cones.push(SceneCone {
                    contact: c.name.clone(),
                    apex: cf.object_position,
                    axis: cf.normal.map(|x| -x),
                    mu,
                    height: 0.8 * lscale,
                });
            }
        }
        let mut segments = Vec::new();
        for (k, c) in model.contacts.iter().enumerate() {
            let finger = finger_of(model, &c.chain).unwrap_or(k);
            let mut prev = [0.0; 3];
            for n in 1..=c.chain.len() {
                let p = crate::fk::link_pose(model, &c.chain[..n], q).p;
                if !segments
                    .iter()
                    .any(|s: &([f64; 3], [f64; 3], usize)| s.0 == prev && s.1 == p)
                {
                    segments.push((prev, p, finger));
                }
                prev = p;
            }
            segments.push((prev, fk.contacts[k].hand_position, finger));
        }
        let nt = if planar { 2 } else { 3 };
        let cm = &fi.compliance;
        let ellipsoid = (cm.nrows() >= nt && cm.ncols() >= nt).then(|| {
            let mut c = [[0.0; 3]; 3];
            for (i, row) in c.iter_mut().enumerate().take(nt) {
                for (j, x) in row.iter_mut().enumerate().take(nt) {
                    *x = cm[(i, j)];
                }
            }
            let largest =
                c.iter().flatten().fold(0.0_f64, |m, x| m.max(x.abs())) * (nt as f64).sqrt();
            if largest.is_finite() {
                cmax = cmax.max(largest);
            }
            SceneEllipsoid {
                centre: t_ab.p,
                compliance: c,
                matrix: [[0.0; 3]; 3],
            }
        });
        out_frames.push(SceneFrame {
            label: fi.label.clone(),
            equilibrium: fi.physics.equilibrium,
            valid: fi.physics.valid,
            warnings: fi.physics.warnings.clone(),
            visuals: visuals
                .items
                .iter()
                .map(|v: &Visual| ScenePose::from(&v.pose(model, q)))
                .collect(),
            segments,
            object: ScenePose::from(&t_ab),
            contacts,
            cones,
            ellipsoid,
        });
    }
    // the bounding box of everything but the ellipsoid and the arrows
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    let mut add = |p: [f64; 3]| {
        if p.iter().all(|x| x.is_finite()) {
            for k in 0..3 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
    };
    for (fi, fr) in frames.iter().zip(&out_frames) {
        for s in &fr.segments {
            add(s.0);
            add(s.1);
        }
        for c in &fr.contacts {
            add(c.frame.p);
        }
        let r = object.as_ref().map_or(0.0, |o| match o.shape.as_str() {
            "box" => norm(o.size.unwrap_or([0.0; 3])) * 0.5,
            "cylinder" => o.radius.unwrap_or(0.0).hypot(0.5 * o.length.unwrap_or(0.0)),
            _ => o.radius.unwrap_or(0.0),
        });
        for k in 0..3 {
            let mut p = fr.object.p;
            p[k] += r;
            add(p);
            p[k] -= 2.0 * r;
            add(p);
        }
        for v in &visuals.items {
            for p in v.outline_points(model, &fi.state.q) {
                add(p);
            }
        }
    }
    if !lo[0].is_finite() {
        lo = [-lscale; 3];
        hi = [lscale; 3];
    }
    let target = [0, 1, 2].map(|k| 0.5 * (lo[k] + hi[k]));
    let radius = (0.5 * norm([0, 1, 2].map(|k| hi[k] - lo[k]))).max(1e-3 * lscale.max(1e-9));
    let size = 2.0 * radius;
    let force_mm_per_n = if fmax > 0.0 { 0.8 * lscale / fmax } else { 0.0 };
    let k_ell = if cmax > 0.0 { 0.3 * size / cmax } else { 0.0 };
    for fr in &mut out_frames {
        if let Some(e) = &mut fr.ellipsoid {
            e.matrix = e.compliance.map(|row| row.map(|x| k_ell * x));
        }
    }
    // the eye at the distance that fits the bounding sphere into the vertical field of
    // view, 10 % beyond
    let half = (0.5 * FOV_DEG).to_radians();
    let dist = 1.1 * radius / half.sin();
    let cam = |dir: [f64; 3], up: [f64; 3]| {
        let l = norm(dir);
        Camera {
            position: [0, 1, 2].map(|k| target[k] + dist * dir[k] / l),
            target,
            up,
            fov_deg: FOV_DEG,
            near: 0.01 * dist,
            far: 10.0 * dist,
        }
    };
    let mut presets = BTreeMap::new();
    presets.insert("x-y".to_string(), cam([0.0, 0.0, 1.0], [0.0, 1.0, 0.0]));
    presets.insert("x-z".to_string(), cam([0.0, -1.0, 0.0], [0.0, 0.0, 1.0]));
    presets.insert("y-z".to_string(), cam([1.0, 0.0, 0.0], [0.0, 0.0, 1.0]));
    let camera = if planar {
        presets["x-y"].clone()
    } else {
        cam(CAMERA_DIRECTION, [0.0, 0.0, 1.0])
    };
    presets.insert("3d".to_string(), camera.clone());
    Ok(Scene {
        version: 1,
        model: model.name.clone(),
        title: title.to_string(),
        kind: if planar { "planar" } else { "spatial" }.into(),
        units: "mm".into(),
        length_scale: lscale,
        camera,
        presets,
        background: colour::BACKGROUND.into(),
        fingers,
        meshes,
        visuals: scene_visuals,
        object,
        triangles,
        triangle_budget: TRIANGLE_BUDGET,
        force_mm_per_n,
        ellipsoid_mm_per_mm_per_n: k_ell,
        warnings: {
            let mut w = visuals.warnings.clone();
            if visuals.over_budget > 0 {
                w.push(format!(
                    "{} of the URDF's visuals are not drawn: a scene draws at most {} (the first in the URDF)",
                    visuals.over_budget,
                    crate::visuals::MAX_DRAWN_VISUALS
                ));
            }
            w
        },
        frames: out_frames,
    })
}

/// One entry of a history file ([`read_history`]): a state to evaluate, or the inputs of
/// a regulation's iteration to solve.
#[derive(Debug, Clone)]
pub enum HistoryEntry {
    /// A state (a sweep's answer, a state file's): evaluated as it is.
    State {
        /// The frame's label (`case 3`, `state 2`).
        label: String,
        /// The state.
        state: State,
    },
    /// A regulation's iteration: its k_q and σ, solved from the model's start at the
    /// regulation's w (the iteration record carries k_q and σ, not the state).
    Solve {
        /// The frame's label (`iteration 3`).
        label: String,
        /// k_q, σ and w.
        inputs: crate::api::Inputs,
    },
}

/// Most frames a view holds (a longer history is an input error: the page would carry
/// every frame's poses).
pub const MAX_FRAMES: usize = 2_000;

/// The frames of a history `text` read from `file` (its name in messages): the JSON of
/// `graspc regulate --json` (its `history`, one frame per iteration), the JSON lines of
/// `graspc sweep` (one frame per answer with a `state`; failed cases are left out and
/// named in the returned warnings), a JSON array of states (or of answers with a
/// `state`, such as the Python package's sweep; failed ones left out and named), or one
/// state. An input error when it holds no state or more than
/// [`MAX_FRAMES`].
pub fn read_history(
    text: &str,
    file: &std::path::Path,
) -> Result<(Vec<HistoryEntry>, Vec<String>), crate::errors::Error> {
    use serde_json::Value;
    let bad = |message: String| crate::errors::Error::InputFile {
        file: file.to_path_buf(),
        message,
    };
    let state_of = |v: &Value, what: &str| -> Result<State, crate::errors::Error> {
        crate::api::state_from_value(v.clone(), file).map_err(|e| bad(format!("{what}: {e}")))
    };
    let mut out = Vec::new();
    let mut warnings = Vec::new();
    match crate::input::parse_json_text(text) {
        Ok(Value::Object(o)) if o.get("history").is_some_and(Value::is_array) => {
            let w = o
                .get("state")
                .and_then(|s| s.get("w"))
                .and_then(|w| serde_json::from_value::<Vec<f64>>(w.clone()).ok());
            for (k, h) in o["history"].as_array().into_iter().flatten().enumerate() {
                let nums = |key: &str| -> Result<Vec<f64>, crate::errors::Error> {
                    h.get(key)
                        .and_then(|v| serde_json::from_value::<Vec<f64>>(v.clone()).ok())
                        .ok_or_else(|| {
                            bad(format!(
                                "history entry {k} has no `{key}` (a list of numbers)"
                            ))
                        })
                };
                let it = h
                    .get("iteration")
                    .and_then(Value::as_u64)
                    .unwrap_or(k as u64);
                let sigma = nums("sigma")?;
                out.push(HistoryEntry::Solve {
                    label: format!("iteration {it}"),
                    inputs: crate::api::Inputs {
                        kq: Some(nums("kq")?),
                        sigma: (!sigma.is_empty()).then_some(sigma),
                        w: w.clone(),
                    },
                });
                if out.len() > MAX_FRAMES {
                    break;
                }
            }
        }
        Ok(Value::Array(a)) => {
            for (k, v) in a.iter().enumerate() {
                let label = v
                    .get("case")
                    .and_then(Value::as_u64)
                    .map_or(format!("state {k}"), |c| format!("case {c}"));
                if v.get("state").is_none() && v.get("error").is_some() {
                    warnings.push(format!("element {k}: {label} failed, not viewed"));
                    continue;
                }
                out.push(HistoryEntry::State {
                    label,
                    state: state_of(v, &format!("element {k}"))?,
                });
                if out.len() > MAX_FRAMES {
                    break;
                }
            }
        }
        Ok(v) => out.push(HistoryEntry::State {
            label: "state".into(),
            state: state_of(&v, "the state")?,
        }),
        Err(_) => {
            // JSON lines (a sweep's answers)
            for (n, line) in text.lines().enumerate() {
                if line.trim().is_empty() {
                    continue;
                }
                let v = crate::input::parse_json_text(line).map_err(|e| {
                    bad(format!(
                        "line {}: invalid JSON at column {}: {e}",
                        n + 1,
                        e.column()
                    ))
                })?;
                let case = v.get("case").and_then(Value::as_u64);
                let label = case.map_or(format!("line {}", n + 1), |c| format!("case {c}"));
                if v.get("state").is_none() && v.get("error").is_some() {
                    warnings.push(format!("line {}: {label} failed, not viewed", n + 1));
                    continue;
                }
                out.push(HistoryEntry::State {
                    label,
                    state: state_of(&v, &format!("line {}", n + 1))?,
                });
                if out.len() > MAX_FRAMES {
                    break;
                }
            }
        }
    }
    if out.is_empty() {
        return Err(bad("holds no state to view".into()));
    }
    if out.len() > MAX_FRAMES {
        return Err(bad(format!(
            "holds more than {MAX_FRAMES} states, the most a view holds"
        )));
    }
    Ok((out, warnings))
}
