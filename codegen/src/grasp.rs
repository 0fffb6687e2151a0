//! The grasp system: E(φ) (paper eq. 17) and its exact derivative Φ* = [Φ_d* Φ_i*]
//! (eqs. 29, 32) built symbolically from a validated [`Model`], with the named blocks
//! and the contact frames. Conventions are docs/design.md's (see `docs/model-format.md`).

use crate::expr::{Graph, Id};
use crate::kinematics::{Pose, Rot3, SymPose, chain_pose};
use crate::model::{ChainJoint, JointMotion, JointValue, Kind, Model};
use graspc_runtime::Dims;
use graspc_runtime::layout::{self, DIRECTION_LABELS, Label, Part, Style};

/// A sparse matrix of expressions: (row, column, expression) in row-major order, only
/// structural non-zeros.
pub type SparseExprs = Vec<(usize, usize, Id)>;

/// A named sub-matrix the users inspect (dense, row-major).
#[derive(Debug, Clone)]
pub struct Block {
    /// Name as emitted (`u_g`, `q_j`, ...).
    pub name: &'static str,
    /// One-line definition for the docs.
    pub doc: &'static str,
    /// Rows.
    pub rows: usize,
    /// Columns.
    pub cols: usize,
    /// Entries, row-major.
    pub entries: Vec<Id>,
}

/// Where a contact's inward normal comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NormalSource {
    /// The model's `normal` field.
    Given,
    /// A soft contact's normal: the z axis of {O}.
    SoftZ,
    /// Not given: the unit vector from the contact point towards the object origin {B}
    /// (inward for a convex object around its origin, e.g. a ball about its centre).
    TowardsObjectOrigin,
    /// Not given, and the object declares a shape: the inward surface normal at the
    /// contact point.
    Surface,
}

impl NormalSource {
    /// Short name for reports.
    pub fn as_str(self) -> &'static str {
        match self {
            NormalSource::Given => "given",
            NormalSource::SoftZ => "soft_z",
            NormalSource::TowardsObjectOrigin => "towards_object_origin",
            NormalSource::Surface => "surface",
        }
    }
}

/// The inward normal of every contact in its {O} (see [`NormalSource`]). A contact at
/// the object origin without a given normal gets +z of {O} (spatial) or +x (planar),
/// flagged as derived.
pub fn contact_normals(model: &Model, object_frames: &[Pose]) -> Vec<([f64; 3], NormalSource)> {
    model
        .contacts
        .iter()
        .zip(object_frames)
        .map(|(c, t_bo)| {
            if let Some(n) = c.normal {
                return (n, NormalSource::Given);
            }
            if c.ctype == crate::model::ContactType::Soft {
                return ([0.0, 0.0, 1.0], NormalSource::SoftZ);
            }
            if let Some(shape) = &model.shape {
                let (_, n_out) = shape.distance_and_normal(model.kind, t_bo.p);
                let mut v = t_bo.r.transpose().apply(n_out.map(|x| -x));
                if model.kind == Kind::Planar {
                    v[2] = 0.0;
                }
                let len = v.iter().map(|x| x * x).sum::<f64>().sqrt();
                if len > 1e-9 {
                    return (v.map(|x| x / len), NormalSource::Surface);
                }
            }
            // −p_bo in {O}: R_boᵀ (0 − p_bo)
            let mut v = t_bo.r.transpose().apply(t_bo.p.map(|x| -x));
            if model.kind == Kind::Planar {
                v[2] = 0.0;
            }
            let len = v.iter().map(|x| x * x).sum::<f64>().sqrt();
            if len > 1e-9 {
                (v.map(|x| x / len), NormalSource::TowardsObjectOrigin)
            } else if model.kind == Kind::Planar {
                ([1.0, 0.0, 0.0], NormalSource::TowardsObjectOrigin)
            } else {
                ([0.0, 0.0, 1.0], NormalSource::TowardsObjectOrigin)
            }
        })
        .collect()
}

/// The directional derivative DΦ*[v] of [`GraspSystem::directional`]: a graph over
/// φ, the chart parameters and then the direction v (n_phi more variables, φ's layout),
/// and the derivative of every structural non-zero of Φ_d* and Φ_i*, in their order.
#[derive(Debug, Clone)]
pub struct Directional {
    /// The graph: [`GraspSystem::graph`] extended by the direction's variables.
    pub graph: Graph,
    /// DΦ_d*[v], on Φ_d*'s pattern.
    pub phi_d_star: SparseExprs,
    /// DΦ_i*[v], on Φ_i*'s pattern (column index relative to φ_i).
    pub phi_i_star: SparseExprs,
    /// Spatial models, when asked for ([`GraspSystem::directional_at_origin`]): DΦ_d*[v]
    /// and DΦ_i*[v] at the chart origin ω = 0 (ω replaced by 0 after the
    /// differentiation, like [`AtOrigin`]), in the same order: (DΦ_d*, DΦ_i*).
    pub at_origin: Option<(Vec<Id>, Vec<Id>)>,
}

/// E(φ), Φ* and everything emitted for one model.
#[derive(Debug, Clone)]
pub struct GraspSystem {
    /// The model.
    pub model: Model,
    /// The expression graph over φ.
    pub graph: Graph,
    /// Sizes (φ's layout is [`graspc_runtime::layout`]'s).
    pub sizes: Dims,
    /// E(φ), n_d rows.
    pub residual: Vec<Id>,
    /// Φ_d* non-zeros.
    pub phi_d_star: SparseExprs,
    /// Φ_i* non-zeros (column index relative to φ_i).
    pub phi_i_star: SparseExprs,
    /// Named blocks.
    pub blocks: Vec<Block>,
    /// Per contact: {H_i} then {O_i} in {A}, the flat record of
    /// [`graspc_runtime::ContactFrame`] ([`graspc_runtime::ContactFrame::LEN`] entries).
    pub frames: Vec<Id>,
    /// {O_i} in {B}, per contact.
    pub object_frames: Vec<Pose>,
    /// Per contact: the inward unit normal in {O_i} (into the object) and where it comes
    /// from (see [`NormalSource`]).
    pub normals: Vec<([f64; 3], NormalSource)>,
    /// Characteristic length, mm.
    pub length_scale: f64,
    /// Variable names, φ order.
    pub names: Vec<String>,
    /// φ's u at the start: the model file's `u0` with the rotation coordinates ω = 0
    /// (spatial; the start orientation is `chart0`).
    pub u0: Vec<f64>,
    /// The start orientation R_ref (row-major, 9 values; empty for planar models). The
    /// graph's variables after φ are the chart parameters, in this layout.
    pub chart0: Vec<f64>,
    /// Variable units, φ order.
    pub units: Vec<&'static str>,
    /// Scale of each row of E.
    pub residual_scale: Vec<f64>,
    /// Scale of each entry of φ_d.
    pub variable_scale: Vec<f64>,
    /// The unilateral contacts, file order; their states a_j ∈ {0, 1} are the graph's
    /// variables after the chart (`n_phi + rotation chart + j`), and [`GraspSystem::chart0`]
    /// ends with their start values.
    pub unilateral: Vec<Unilateral>,
    /// E, Φ_d* and Φ_i* at the chart origin ω = 0 of a spatial model (`None` for planar
    /// ones), the outputs of the fused kernel there.
    pub at_origin: Option<AtOrigin>,
    /// Per unilateral contact: its penetration δ = nᵀ p_oh,lin − g, mm (> 0: the contact
    /// would overlap the object; it is closed at an equilibrium iff it pushes).
    pub penetration: Vec<Id>,
}

/// E and Φ* of a spatial [`GraspSystem`] at the chart origin: ω = (u_4, u_5, u_6)
/// replaced by 0 after the differentiation ([`Graph::substitute`]), so R(ω) = I and
/// its derivatives are constants. Same order and pattern as the general outputs (an
/// entry that folds to the constant 0 there is still an entry).
#[derive(Debug, Clone)]
pub struct AtOrigin {
    /// φ's indices of ω.
    pub omega: [usize; 3],
    /// E at ω = 0, n_d rows.
    pub residual: Vec<Id>,
    /// Φ_d*'s non-zeros at ω = 0, in [`GraspSystem::phi_d_star`]'s order.
    pub phi_d_star: Vec<Id>,
    /// Φ_i*'s non-zeros at ω = 0, in [`GraspSystem::phi_i_star`]'s order.
    pub phi_i_star: Vec<Id>,
}

/// A unilateral contact of a [`GraspSystem`] (docs/design.md, "Unilateral contacts").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unilateral {
    /// Index of the contact (file order).
    pub contact: usize,
    /// Initial gap g ≥ 0 along the normal, mm.
    pub gap: f64,
    /// nᵀ K_c n over the translational components, N/mm: the normal stiffness.
    pub normal_stiffness: f64,
}

/// {O_i} in {B} for every contact: given (`object_xyz`/`object_rpy`), or {H_i} at the
/// start (q0, u0), where the contact is unstrained.
pub fn start_object_frames(model: &Model) -> Vec<Pose> {
    let (u0, chart0) = start_pose(model.kind, &model.u0);
    let t_ab0 = object_pose_numeric(model.kind, &u0, &chart0);
    model
        .contacts
        .iter()
        .map(|c| match c.object_pose {
            Some((xyz, rpy)) => Pose::from_xyz_rpy(xyz, rpy),
            None => {
                let t_al = chain_pose_numeric(&c.chain, &model.q0);
                let t_ah = t_al.compose(&Pose::from_xyz_rpy(c.xyz, c.rpy));
                t_ab0.inverse().compose(&t_ah)
            }
        })
        .collect()
}

/// The model's length scale: given, or [`geometric_length_scale`].
pub fn default_length_scale(model: &Model, object_frames: &[Pose]) -> f64 {
    model
        .length_scale
        .unwrap_or_else(|| geometric_length_scale(object_frames))
}

/// The grasp's own length, mm: the mean distance of the contact points {O_i} from the
/// object origin, but no more than the grasp's extent (the largest distance between two
/// contacts), so that a reference point far from the grasp does not set the scale (1 mm
/// when every contact is at the origin).
pub fn geometric_length_scale(object_frames: &[Pose]) -> f64 {
    let dist = |a: &[f64; 3], b: &[f64; 3]| {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y) * (x - y))
            .sum::<f64>()
            .sqrt()
    };
    let mean = object_frames
        .iter()
        .map(|p| dist(&p.p, &[0.0; 3]))
        .sum::<f64>()
        / object_frames.len().max(1) as f64;
    let extent = object_frames
        .iter()
        .enumerate()
        .flat_map(|(i, a)| object_frames[i + 1..].iter().map(move |b| dist(&a.p, &b.p)))
        .fold(0.0_f64, f64::max);
    let l = if extent > 1e-9 {
        mean.min(extent)
    } else {
        mean
    };
    if l > 1e-9 { l } else { 1.0 }
}

/// Numeric forward kinematics of a chain at absolute joint values from q0 (q = 0).
pub fn chain_pose_numeric(chain: &[ChainJoint], q_abs: &[f64]) -> Pose {
    let mut t = Pose {
        r: Rot3::identity(),
        p: [0.0; 3],
    };
    for j in chain {
        t = t.compose(&Pose::from_xyz_rpy(j.xyz, j.rpy));
        let v = match j.value {
            JointValue::Actuated(k) => q_abs[k],
            JointValue::Mimic {
                leader,
                multiplier,
                offset,
            } => multiplier * q_abs[leader] + offset,
            JointValue::None => 0.0,
        };
        let m = match j.motion {
            JointMotion::Revolute(a) => Pose {
                r: axis_angle(a, v),
                p: [0.0; 3],
            },
            JointMotion::Prismatic(a) => Pose {
                r: Rot3::identity(),
                p: a.map(|x| x * v),
            },
            JointMotion::Fixed => continue,
        };
        t = t.compose(&m);
    }
    t
}

fn axis_angle(a: [f64; 3], th: f64) -> Rot3 {
    let (s, c) = crate::expr::exact_sin_cos(th);
    let k = [[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]];
    let mut r = [[0.0; 3]; 3];
    for (i, row) in r.iter_mut().enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            let d = if i == j { 1.0 } else { 0.0 };
            *x = a[i] * a[j] + (d - a[i] * a[j]) * c + k[i][j] * s;
        }
    }
    Rot3(r)
}

/// The local rotation chart of spatial models: R(ω) = Rz(ω_z/2) Ry(ω_y/2) Rx(ω_x)
/// Ry(ω_y/2) Rz(ω_z/2), applied on the left of the reference orientation R_ref; its
/// factors are the runtime's [`layout::CHART_FACTORS`], which the solvers' chart uses too.
///
/// The palindromic product equals exp([ω]×) up to third-order terms (symmetric
/// Baker–Campbell–Hausdorff), so at ω = 0 its first and second derivatives are those of
/// the exponential map: E, Φ* and C_g evaluated at ω = 0 are the same as with rotation
/// vectors, while the chart needs only sin and cos.
pub use graspc_runtime::layout::CHART_FACTORS;

/// Number of chart parameters (entries of R_ref, row-major) of a model kind: 9 for
/// spatial models, 0 for planar ones (one angle needs no chart).
pub fn chart_len(kind: Kind) -> usize {
    match kind {
        Kind::Planar => 0,
        Kind::Spatial => graspc_runtime::chart::CHART_LEN,
    }
}

const AXES: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// The chart's rotation R(ω) (see [`CHART_FACTORS`]).
pub fn chart_rotation(omega: [f64; 3]) -> Rot3 {
    CHART_FACTORS
        .iter()
        .fold(Rot3::identity(), |r, &(a, frac)| {
            r.mul(&axis_angle(AXES[a], frac * omega[a]))
        })
}

/// The start pose of the model file (`u0`: x, y, z and the angles α, β, γ of
/// R = Rx(α)·Ry(β)·Rz(γ) for spatial models) split into φ's u (rotation coordinates 0) and the chart R_ref
/// (row-major, [`chart_len`] values).
pub fn start_pose(kind: Kind, u0: &[f64]) -> (Vec<f64>, Vec<f64>) {
    match kind {
        Kind::Planar => (u0.to_vec(), Vec::new()),
        Kind::Spatial => {
            let r = (0..3).fold(Rot3::identity(), |r, a| {
                r.mul(&axis_angle(AXES[a], u0[3 + a]))
            });
            (
                vec![u0[0], u0[1], u0[2], 0.0, 0.0, 0.0],
                r.0.iter().flatten().copied().collect(),
            )
        }
    }
}

/// The object pose T_AB for numeric u and chart (R_ref row-major, [`chart_len`] values):
/// planar (x, y, θ); spatial p = (x, y, z), R = R(ω) R_ref.
pub fn object_pose_numeric(kind: Kind, u: &[f64], chart: &[f64]) -> Pose {
    match kind {
        Kind::Planar => Pose {
            r: axis_angle([0.0, 0.0, 1.0], u[2]),
            p: [u[0], u[1], 0.0],
        },
        Kind::Spatial => {
            let mut r_ref = [[0.0; 3]; 3];
            for (i, row) in r_ref.iter_mut().enumerate() {
                row.copy_from_slice(&chart[3 * i..3 * i + 3]);
            }
            Pose {
                r: chart_rotation([u[3], u[4], u[5]]).mul(&Rot3(r_ref)),
                p: [u[0], u[1], u[2]],
            }
        }
    }
}

fn object_pose_symbolic(g: &mut Graph, kind: Kind, sz: &Dims) -> SymPose {
    let x = g.var(Part::U.phi_index(sz, 0));
    let y = g.var(Part::U.phi_index(sz, 1));
    match kind {
        Kind::Planar => {
            let z = g.zero();
            let t = SymPose::translation_xyz(g, [x, y, z]);
            let th = g.var(Part::U.phi_index(sz, 2));
            let r = SymPose::rotation(g, [0.0, 0.0, 1.0], th);
            t.compose(g, &r)
        }
        Kind::Spatial => {
            let z = g.var(Part::U.phi_index(sz, 2));
            let mut t = SymPose::translation_xyz(g, [x, y, z]);
            for &(a, frac) in &CHART_FACTORS {
                let w = g.var(Part::U.phi_index(sz, 3 + a));
                let angle = if frac == 1.0 {
                    w
                } else {
                    let c = g.constant(frac);
                    g.mul(c, w)
                };
                let r = SymPose::rotation(g, AXES[a], angle);
                t = t.compose(g, &r);
            }
            // R_ref: the chart parameters, graph variables after φ
            let mut r_ref = SymPose::identity(g);
            for (i, row) in r_ref.r.iter_mut().enumerate() {
                for (j, e) in row.iter_mut().enumerate() {
                    *e = g.var(sz.n_phi() + 3 * i + j);
                }
            }
            t.compose(g, &r_ref)
        }
    }
}

impl GraspSystem {
    /// Build E and Φ* for a model.
    pub fn build(model: Model) -> GraspSystem {
        let kind = model.kind;
        let sz = Dims {
            n_u: model.n_u(),
            n_c: model.n_c(),
            n_q: model.n_q(),
            n_s: model.n_s(),
        };
        let n_chart = chart_len(kind);
        let n_uni = model.contacts.iter().filter(|c| c.unilateral).count();
        let mut g = Graph::new(sz.n_phi() + n_chart + n_uni);

        let (u0, chart0) = start_pose(kind, &model.u0);
        let object_frames = start_object_frames(&model);
        let normals = contact_normals(&model, &object_frames);
        let length_scale = default_length_scale(&model, &object_frames);

        // strains p (eq. 13 with docs/design.md's p_oh)
        let t_ab = object_pose_symbolic(&mut g, kind, &sz);
        let qv = |k: usize| Part::Q.phi_index(&sz, k);
        let mut p: Vec<Id> = Vec::with_capacity(sz.n_c);
        let mut kc: Vec<f64> = Vec::with_capacity(sz.n_c);
        let mut frames = Vec::new();
        // per force component: the unilateral state a_j it is multiplied by (a graph
        // variable after the chart) and g n̂ (the gap along the normal's component)
        let mut active_of: Vec<Option<(Id, f64)>> = Vec::with_capacity(sz.n_c);
        let mut penetration = Vec::with_capacity(n_uni);
        let mut unilateral = Vec::with_capacity(n_uni);
        for (ci, (c, t_bo)) in model.contacts.iter().zip(&object_frames).enumerate() {
            let t_al = chain_pose(&mut g, &c.chain, &model.q0, &qv);
            let t_lh = SymPose::constant(&mut g, &Pose::from_xyz_rpy(c.xyz, c.rpy));
            let h = t_al.compose(&mut g, &t_lh);
            let t_bo_s = SymPose::constant(&mut g, t_bo);
            let o = t_ab.compose(&mut g, &t_bo_s);
            // the record of graspc_runtime::ContactFrame: {H_i} then {O_i}, each
            // position then rotation row-major
            for fr in [&h, &o] {
                frames.extend_from_slice(&fr.p);
                frames.extend(fr.r.iter().flatten().copied());
            }
            debug_assert_eq!(frames.len(), (ci + 1) * graspc_runtime::ContactFrame::LEN);
            // d = R_oᵀ (p_h − p_o)
            let mut full = [g.zero(); 6];
            match kind {
                // with R_o = R_ab R_bo and p_o = p_ab + R_ab p_bo, as R_boᵀ (R_abᵀ (p_h −
                // p_ab) − p_bo): the same function of φ (R_abᵀ R_ab = I for every angle),
                // without the terms R_abᵀ R_ab p_bo whose derivatives all vanish but would
                // be computed (c² + s² and its partials); rrr2d's kernel 335 → 291
                // operations, rrr2d_palm's 398 → 334
                Kind::Planar => {
                    let diff: Vec<Id> = (0..3).map(|i| g.sub(h.p[i], t_ab.p[i])).collect();
                    let mut local = [g.zero(); 3];
                    for (i, slot) in local.iter_mut().enumerate() {
                        let terms: Vec<Id> = (0..3).map(|k| g.mul(t_ab.r[k][i], diff[k])).collect();
                        let w = g.sum(terms);
                        let p_bo = g.constant(t_bo.p[i]);
                        *slot = g.sub(w, p_bo);
                    }
                    for (i, slot) in full.iter_mut().enumerate().take(3) {
                        let terms: Vec<Id> = (0..3)
                            .map(|k| {
                                let r = g.constant(t_bo.r.0[k][i]);
                                g.mul(r, local[k])
                            })
                            .collect();
                        *slot = g.sum(terms);
                    }
                }
                // spatial: at the chart origin R_o is R_ref R_bo, nine values linear in the
                // chart; the factored form costs more there (pinch3d's kernel 2426 → 2813
                // operations, dlr_hit_ii's 3533 → 3872)
                Kind::Spatial => {
                    let diff: Vec<Id> = (0..3).map(|i| g.sub(h.p[i], o.p[i])).collect();
                    for (i, slot) in full.iter_mut().enumerate().take(3) {
                        let terms: Vec<Id> = (0..3).map(|k| g.mul(o.r[k][i], diff[k])).collect();
                        *slot = g.sum(terms);
                    }
                }
            }
            // R_rel = R_oᵀ R_h, only the off-diagonal entries ρ needs
            let needs_rot = c.selection.iter().any(|&s| s >= 3);
            if needs_rot {
                let rel = |i: usize, j: usize, g: &mut Graph| -> Id {
                    let terms: Vec<Id> = (0..3).map(|k| g.mul(o.r[k][i], h.r[k][j])).collect();
                    g.sum(terms)
                };
                let half = g.constant(0.5);
                for (slot, (i, j)) in [(3, (2, 1)), (4, (0, 2)), (5, (1, 0))] {
                    let a = rel(i, j, &mut g);
                    let b = rel(j, i, &mut g);
                    let d = g.sub(a, b);
                    full[slot] = g.mul(half, d);
                }
            }
            let normal = normals[ci].0;
            let gap = c.gap.unwrap_or(0.0);
            let a = c.unilateral.then(|| {
                let j = unilateral.len();
                // δ = nᵀ p_oh,lin − g (docs/design.md, "Unilateral contacts")
                let terms: Vec<Id> = (0..3)
                    .filter(|&i| normal[i] != 0.0)
                    .map(|i| {
                        let n = g.constant(normal[i]);
                        g.mul(n, full[i])
                    })
                    .collect();
                let np = g.sum(terms);
                let gc = g.constant(gap);
                penetration.push(g.sub(np, gc));
                let k_n = c
                    .selection
                    .iter()
                    .zip(&c.stiffness)
                    .filter(|(s, _)| **s < 3)
                    .map(|(&s, &k)| k * normal[s] * normal[s])
                    .sum::<f64>();
                unilateral.push(Unilateral {
                    contact: ci,
                    gap,
                    normal_stiffness: k_n,
                });
                g.var(sz.n_phi() + n_chart + j)
            });
            for (&s, &k) in c.selection.iter().zip(&c.stiffness) {
                p.push(full[s]);
                kc.push(k);
                active_of.push(a.map(|a| (a, if s < 3 { gap * normal[s] } else { 0.0 })));
            }
        }

        // energy-consistent J = ∂p/∂q and ᵛG = −(∂p/∂u)ᵀ
        let mut jac = vec![vec![g.zero(); sz.n_q]; sz.n_c];
        let mut gmat = vec![vec![g.zero(); sz.n_c]; sz.n_u];
        for (j, &pj) in p.iter().enumerate() {
            for (k, entry) in jac[j].iter_mut().enumerate() {
                *entry = g.diff(pj, Part::Q.phi_index(&sz, k));
            }
            for (i, row) in gmat.iter_mut().enumerate() {
                let d = g.diff(pj, Part::U.phi_index(&sz, i));
                row[j] = g.neg(d);
            }
        }
        let fv: Vec<Id> = (0..sz.n_c)
            .map(|i| g.var(Part::F.phi_index(&sz, i)))
            .collect();
        let gf: Vec<Id> = (0..sz.n_u)
            .map(|i| {
                let t: Vec<Id> = (0..sz.n_c).map(|j| g.mul(gmat[i][j], fv[j])).collect();
                g.sum(t)
            })
            .collect();
        let jtf: Vec<Id> = (0..sz.n_q)
            .map(|k| {
                let t: Vec<Id> = (0..sz.n_c).map(|j| g.mul(jac[j][k], fv[j])).collect();
                g.sum(t)
            })
            .collect();

        // E (eq. 17)
        let mut residual = Vec::with_capacity(sz.n_d());
        for (i, &gfi) in gf.iter().enumerate() {
            let w = g.var(Part::W.phi_index(&sz, i));
            residual.push(g.add(w, gfi));
        }
        for (k, &jtfk) in jtf.iter().enumerate() {
            let t = g.var(Part::Tau.phi_index(&sz, k));
            residual.push(g.sub(t, jtfk));
        }
        for (j, &pj) in p.iter().enumerate() {
            let k = g.constant(kc[j]);
            let kp = match active_of[j] {
                None => g.mul(k, pj),
                // f − a K_c (p_oh − g n̂): a unilateral contact's spring, on while closed
                Some((a, gn)) => {
                    let shifted = if gn != 0.0 {
                        let c = g.constant(gn);
                        g.sub(pj, c)
                    } else {
                        pj
                    };
                    let kp = g.mul(k, shifted);
                    g.mul(a, kp)
                }
            };
            residual.push(g.sub(fv[j], kp));
        }
        // the synergies the joint references follow: σ (rigid synergies), or the actual
        // synergies z = σ − c_σ ⊙ η of soft ones (docs/design.md, "Soft synergies"),
        // where σ is the commanded reference and K_σ (σ − z) = η
        let z: Vec<Id> = (0..sz.n_s)
            .map(|s| {
                let v = g.var(Part::Sigma.phi_index(&sz, s));
                match model.synergy_compliance.get(s) {
                    Some(&c) => {
                        let c = g.constant(c);
                        let e = g.var(Part::Eta.phi_index(&sz, s));
                        let ce = g.mul(c, e);
                        g.sub(v, ce)
                    }
                    None => v,
                }
            })
            .collect();
        let mut ref_minus_q = Vec::with_capacity(sz.n_q);
        for k in 0..sz.n_q {
            let terms: Vec<Id> = (0..sz.n_s)
                .map(|s| {
                    let c = g.constant(model.s[k][s]);
                    g.mul(c, z[s])
                })
                .collect();
            let ss = g.sum(terms);
            let q = g.var(Part::Q.phi_index(&sz, k));
            let d = g.sub(ss, q);
            if model.locked[k] {
                // a locked joint: infinite stiffness, q equal to its reference; τ_k
                // follows from the torque balance, and k_q has no effect (D_kq's entry 0)
                ref_minus_q.push(g.zero());
                residual.push(d);
                continue;
            }
            ref_minus_q.push(d);
            let kq = g.var(Part::Kq.phi_index(&sz, k));
            let t = g.var(Part::Tau.phi_index(&sz, k));
            let spring = g.mul(kq, d);
            residual.push(g.sub(t, spring));
        }
        for s in 0..sz.n_s {
            let terms: Vec<Id> = (0..sz.n_q)
                .map(|k| {
                    let c = g.constant(model.s[k][s]);
                    let t = g.var(Part::Tau.phi_index(&sz, k));
                    g.mul(c, t)
                })
                .collect();
            let st = g.sum(terms);
            let e = g.var(Part::Eta.phi_index(&sz, s));
            residual.push(g.sub(e, st));
        }

        // Φ* (exact). The first n_u + n_q rows of E are w + ᵛG f and τ − Jᵀf, that is
        // −∂V/∂x_r (plus a variable) for the contact potential V = fᵀ p_oh(u, q) and
        // x = (u, q), because ᵛG = −(∂p_oh/∂u)ᵀ and J = ∂p_oh/∂q exactly (above). Their
        // (u, q) columns are therefore the Hessian −∂²V/∂x_r∂x_c, symmetric as a function
        // of φ: an entry below the diagonal is the one above it, computed once.
        let n_h = sz.n_u + sz.n_q;
        let hess_index = |v: usize| -> Option<usize> {
            if v < sz.n_u {
                Some(v)
            } else if Part::Q.range(&sz).contains(&v) {
                Some(sz.n_u + v - Part::Q.offset(&sz))
            } else {
                None
            }
        };
        let mut hess: Vec<Vec<Option<Id>>> = vec![vec![None; n_h]; n_h];
        let mut phi_d_star = Vec::new();
        let mut phi_i_star = Vec::new();
        for (r, &e) in residual.iter().enumerate() {
            for v in 0..sz.n_phi() {
                let h = hess_index(v).filter(|_| r < n_h);
                let d = match h {
                    // the mirrored entry (c, x_r); none: it was a structural zero
                    Some(c) if c < r => match hess[c][r] {
                        Some(m) => m,
                        None => continue,
                    },
                    _ => g.diff(e, v),
                };
                if let Some(c) = h {
                    hess[r][c] = (!g.is_zero(d)).then_some(d);
                }
                if g.is_zero(d) {
                    continue;
                }
                if v < sz.n_d() {
                    phi_d_star.push((r, v, d));
                } else {
                    phi_i_star.push((r, v - sz.n_d(), d));
                }
            }
        }

        // the fused kernel's outputs at the chart origin ω = 0 (spatial models): the
        // runtime re-centres the chart before it asks for Jacobians, so E and Φ* are
        // needed there with ω substituted after the differentiation (R(ω) = I, its
        // derivatives constants) and everything that decides folded away
        let at_origin = match kind {
            Kind::Planar => None,
            Kind::Spatial => {
                let omega = [
                    Part::U.phi_index(&sz, 3),
                    Part::U.phi_index(&sz, 4),
                    Part::U.phi_index(&sz, 5),
                ];
                let vals: Vec<(usize, f64)> = omega.iter().map(|&v| (v, 0.0)).collect();
                let ids: Vec<Id> = residual
                    .iter()
                    .copied()
                    .chain(phi_d_star.iter().map(|e| e.2))
                    .chain(phi_i_star.iter().map(|e| e.2))
                    .collect();
                let at = g.substitute(&ids, &vals);
                let mut at = g.collect_like_terms(&at).into_iter();
                Some(AtOrigin {
                    omega,
                    residual: at.by_ref().take(residual.len()).collect(),
                    phi_d_star: at.by_ref().take(phi_d_star.len()).collect(),
                    phi_i_star: at.collect(),
                })
            }
        };

        // named blocks (eq. 29 and docs/design.md's Q_g)
        let dense = |g: &mut Graph, outs: &[Id], vars: &[usize]| -> Vec<Id> {
            let mut e = Vec::new();
            for &o in outs {
                for &v in vars {
                    e.push(g.diff(o, v));
                }
            }
            e
        };
        let uvars: Vec<usize> = (0..sz.n_u).map(|i| Part::U.phi_index(&sz, i)).collect();
        let qvars: Vec<usize> = (0..sz.n_q).map(|i| Part::Q.phi_index(&sz, i)).collect();
        let blocks = vec![
            Block {
                name: "grasp_matrix",
                doc: "ᵛG = −(∂p_oh/∂u)ᵀ, n_u × n_c (energy-consistent grasp matrix)",
                rows: sz.n_u,
                cols: sz.n_c,
                entries: gmat.iter().flatten().copied().collect(),
            },
            Block {
                name: "hand_jacobian",
                doc: "J = ∂p_oh/∂q, n_c × n_q (energy-consistent hand Jacobian)",
                rows: sz.n_c,
                cols: sz.n_q,
                entries: jac.iter().flatten().copied().collect(),
            },
            Block {
                name: "u_g",
                doc: "U_g = ∂(ᵛG f)/∂u, n_u × n_u (eq. 29)",
                rows: sz.n_u,
                cols: sz.n_u,
                entries: dense(&mut g, &gf, &uvars),
            },
            Block {
                name: "q_g",
                doc: "Q_g = ∂(ᵛG f)/∂q, n_u × n_q (docs/design.md; absent from eq. 29)",
                rows: sz.n_u,
                cols: sz.n_q,
                entries: dense(&mut g, &gf, &qvars),
            },
            Block {
                name: "u_j",
                doc: "U_j = ∂(Jᵀ f)/∂u, n_q × n_u (eq. 29)",
                rows: sz.n_q,
                cols: sz.n_u,
                entries: dense(&mut g, &jtf, &uvars),
            },
            Block {
                name: "q_j",
                doc: "Q_j = ∂(Jᵀ f)/∂q, n_q × n_q (eq. 29)",
                rows: sz.n_q,
                cols: sz.n_q,
                entries: dense(&mut g, &jtf, &qvars),
            },
            Block {
                name: "d_kq",
                // the rigid, unlocked model keeps its doc (the shipped files are unchanged)
                doc: if model.synergy_compliance.is_empty() && !model.any_locked() {
                    "D_kq = diag(S σ − q), n_q × n_q (eq. 29; Φ_i*'s k_q block is −D_kq)"
                } else {
                    "D_kq = diag(S z − q), n_q × n_q (eq. 29; z = σ − c_σ ⊙ η the actual synergies, 0 for a locked joint; Φ_i*'s k_q block is −D_kq)"
                },
                rows: sz.n_q,
                cols: sz.n_q,
                entries: (0..sz.n_q * sz.n_q)
                    .map(|i| {
                        if i / sz.n_q == i % sz.n_q {
                            ref_minus_q[i / sz.n_q]
                        } else {
                            g.zero()
                        }
                    })
                    .collect(),
            },
        ];

        // names, units and scales
        let l = length_scale;
        let mut names = Vec::with_capacity(sz.n_phi());
        let mut units = Vec::with_capacity(sz.n_phi());
        let u_names: &[&str] = match kind {
            Kind::Planar => &layout::U_LABELS_PLANAR,
            Kind::Spatial => &layout::U_LABELS_SPATIAL,
        };
        let mut push = |part: Part, label: &str, rotational: bool| {
            names.push(part.entry(Label::Name(label), Style::Variable).to_string());
            units.push(part.entry_unit(rotational));
        };
        for (i, n) in u_names.iter().enumerate() {
            push(Part::U, n, kind.u_is_angle(i));
        }
        let mut f_is_moment = Vec::new();
        for c in &model.contacts {
            for &s in &c.selection {
                push(
                    Part::F,
                    &format!("{}_{}", c.name, DIRECTION_LABELS[s]),
                    s >= 3,
                );
                f_is_moment.push(s >= 3);
            }
        }
        for part in [Part::Tau, Part::Q] {
            for (k, j) in model.joints.iter().enumerate() {
                push(part, j, !model.prismatic[k]);
            }
        }
        for s in &model.synergies {
            push(Part::Eta, s, true);
        }
        for (i, n) in u_names.iter().enumerate() {
            push(Part::W, n, kind.u_is_angle(i));
        }
        for (k, j) in model.joints.iter().enumerate() {
            push(Part::Kq, j, !model.prismatic[k]);
        }
        for s in &model.synergies {
            push(Part::Sigma, s, true);
        }
        let torque_scale = |k: usize| if model.prismatic[k] { 1.0 } else { l };
        let mut residual_scale = Vec::with_capacity(sz.n_d());
        residual_scale.extend((0..sz.n_u).map(|i| if kind.u_is_angle(i) { l } else { 1.0 }));
        residual_scale.extend((0..sz.n_q).map(torque_scale));
        residual_scale.extend(f_is_moment.iter().map(|&m| if m { l } else { 1.0 }));
        // row 4: a torque, or for a locked joint a displacement in q's own unit
        residual_scale.extend(
            (0..sz.n_q).map(|k| match (model.locked[k], model.prismatic[k]) {
                (false, _) => torque_scale(k),
                (true, true) => l,
                (true, false) => 1.0,
            }),
        );
        residual_scale.extend((0..sz.n_s).map(|_| l));
        let mut variable_scale = Vec::with_capacity(sz.n_d());
        variable_scale.extend((0..sz.n_u).map(|i| if kind.u_is_angle(i) { 1.0 } else { l }));
        variable_scale.extend(f_is_moment.iter().map(|&m| if m { l } else { 1.0 }));
        variable_scale.extend((0..sz.n_q).map(torque_scale));
        variable_scale.extend((0..sz.n_q).map(|k| if model.prismatic[k] { l } else { 1.0 }));
        variable_scale.extend((0..sz.n_s).map(|_| l));

        let mut chart0 = chart0;
        // unilateral states after R_ref: closed (1) where the contact touches at the start
        // (its penetration δ0 ≥ −1e-9 of the length scale, the rounding of the frame
        // constants), open (0) across a gap (`gap`, or {O} placed apart by `object_xyz`)
        if !unilateral.is_empty() {
            let mut vars0 = vec![0.0; sz.n_phi()];
            vars0[..sz.n_u].copy_from_slice(&u0);
            for (k, &kq) in model.kq0.iter().enumerate() {
                vars0[Part::Kq.phi_index(&sz, k)] = kq;
            }
            vars0.extend_from_slice(&chart0);
            vars0.extend(unilateral.iter().map(|_| 0.0));
            let mut delta0 = vec![0.0; unilateral.len()];
            g.tape(&penetration)
                .eval(&vars0, &mut Vec::new(), &mut delta0);
            let tol = 1e-9 * length_scale;
            chart0.extend(delta0.iter().map(|&d| if d >= -tol { 1.0 } else { 0.0 }));
        }
        GraspSystem {
            at_origin,
            penetration,
            unilateral,
            model,
            graph: g,
            sizes: sz,
            residual,
            phi_d_star,
            phi_i_star,
            blocks,
            frames,
            object_frames,
            normals,
            length_scale,
            names,
            u0,
            chart0,
            units,
            residual_scale,
            variable_scale,
        }
    }

    /// The interpreter's input at the initial state: [`GraspSystem::initial_phi`]
    /// followed by the start chart [`GraspSystem::chart0`].
    pub fn initial_vars(&self) -> Vec<f64> {
        let mut v = self.initial_phi();
        v.extend_from_slice(&self.chart0);
        v
    }

    /// The directional derivative of Φ* along a direction v = (v_d, v_i) of φ = (φ_d, φ_i):
    /// DΦ*[v] = d/dt Φ*(φ + t v) at t = 0, entry by entry on Φ*'s structural non-zeros
    /// (the derivative of a structural zero is 0), built exactly by forward-mode
    /// differentiation of the entries of Φ_d* and Φ_i* ([`Graph::jvp`]). The outer loop
    /// needs it along the manifold's tangent t_k = (−Φ_i e_k, e_k) (eq. 34) to
    /// differentiate the canonical form Φ_i = Φ_d*⁻¹ Φ_i* (eq. 33) and C_g (eq. 36).
    pub fn directional(&self) -> Directional {
        let n_phi = self.sizes.n_phi();
        let base = n_phi + self.chart_len();
        let mut graph = self.graph.with_extra_vars(n_phi);
        let dir: Vec<Id> = (0..base + n_phi)
            .map(|j| {
                if j < n_phi {
                    graph.var(base + j)
                } else {
                    graph.zero()
                }
            })
            .collect();
        let d_ids: Vec<Id> = self.phi_d_star.iter().map(|x| x.2).collect();
        let i_ids: Vec<Id> = self.phi_i_star.iter().map(|x| x.2).collect();
        let dd = graph.jvp(&d_ids, &dir);
        let di = graph.jvp(&i_ids, &dir);
        let zip = |s: &SparseExprs, v: Vec<Id>| -> SparseExprs {
            s.iter().zip(v).map(|(&(r, c, _), e)| (r, c, e)).collect()
        };
        Directional {
            phi_d_star: zip(&self.phi_d_star, dd),
            phi_i_star: zip(&self.phi_i_star, di),
            graph,
            at_origin: None,
        }
    }

    /// [`GraspSystem::directional`] with, for a spatial model, its copy at the chart
    /// origin ω = 0 ([`Directional::at_origin`]: ω replaced by 0 after the
    /// differentiation, like terms collected), where the outer loop evaluates it (its
    /// equilibria are re-centred). The generated `kernel_directional` is that copy.
    pub fn directional_at_origin(&self) -> Directional {
        let mut dir = self.directional();
        if let Some(o) = &self.at_origin {
            let vals: Vec<(usize, f64)> = o.omega.iter().map(|&v| (v, 0.0)).collect();
            let ids: Vec<Id> = dir
                .phi_d_star
                .iter()
                .chain(&dir.phi_i_star)
                .map(|&(_, _, e)| e)
                .collect();
            let at = dir.graph.substitute(&ids, &vals);
            let mut at = dir.graph.collect_like_terms(&at);
            let ai = at.split_off(dir.phi_d_star.len());
            dir.at_origin = Some((at, ai));
        }
        dir
    }

    /// Number of chart parameters, the graph's inputs after φ: the rotation chart R_ref
    /// (9 spatial, 0 planar), then one state a_j ∈ {0, 1} per unilateral contact.
    pub fn chart_len(&self) -> usize {
        self.chart0.len()
    }

    /// Number of rotation-chart parameters (9 spatial, 0 planar), before the unilateral
    /// states.
    pub fn rotation_chart_len(&self) -> usize {
        self.chart0.len() - self.unilateral.len()
    }

    /// The initial state: φ_d0 = [u0, 0, 0, 0, 0], φ_i0 = [0, k_q0, 0] (u0 with ω = 0;
    /// the start orientation is [`GraspSystem::chart0`]).
    pub fn initial_phi(&self) -> Vec<f64> {
        let sz = &self.sizes;
        let mut phi = vec![0.0; sz.n_phi()];
        phi[..sz.n_u].copy_from_slice(&self.u0);
        for (k, &kq) in self.model.kq0.iter().enumerate() {
            phi[Part::Kq.phi_index(sz, k)] = kq;
        }
        phi
    }
}
