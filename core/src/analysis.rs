//! Grasp analysis at an equilibrium (`graspc analyze`, docs/analysis.md): the grasp
//! matrix and hand Jacobian with their ranks and singular values, the rigid-body motions,
//! the internal forces and those the synergies and stiffnesses control, the standard
//! quality measures (Roa and Suárez 2015) including the Ferrari–Canny ε from a convex
//! hull of primitive wrenches (Qhull), and the compliance ellipsoid.
//!
//! Everything here is computed from what the facade already has: `eval`'s named blocks
//! (ᵛG, J) and Φ*, the runtime's tangent (Φ_i, eq. 33) and the physical report. Every
//! quality measure is taken on the *scaled* matrices (docs/analysis.md, "Units"): torques
//! and moments divided by the model's length scale L, angles multiplied by it, so that
//! no measure depends on mm against m.

use std::path::{Path, PathBuf};

use graspc_runtime::regulate::Vary;
use graspc_runtime::tangent::Dependent;
use graspc_runtime::{ContactKind, GraspModel, ModelAllocator, Part, Point, RowGroup};
use nalgebra::{DMatrix, DVector, DefaultAllocator};
use serde::Serialize;

use crate::api::{self, Evaluation, Inputs, Job, Physics, State};
use crate::errors::Error;

/// Options of [`analyze`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AnalyzeOptions {
    /// Relative rank tolerance: a singular value counts when it exceeds this times the
    /// largest singular value of its matrix (null spaces are the rest).
    pub rank_tolerance: f64,
    /// Edges of the linearised friction cone of a spatial contact (planar cones are
    /// exact with their 2 edges).
    pub cone_edges: usize,
    /// The inputs whose sensitivity spans the controllable internal forces.
    pub vary: Vary,
    /// ε_L∞ is refused (null, with a note) when the Minkowski sum of the contacts'
    /// primitive sets would need more points than this before pruning.
    pub linf_max_points: usize,
}

impl Default for AnalyzeOptions {
    fn default() -> Self {
        AnalyzeOptions {
            rank_tolerance: 1e-9,
            cone_edges: 8,
            vary: Vary::Both,
            linf_max_points: 1000,
        }
    }
}

impl AnalyzeOptions {
    /// The options from their API values, checked (errors name the argument as the API
    /// does: `vary`, `cone_edges`, `rank_tol`, `linf_max_points`): `vary` one of kq,
    /// sigma, kq,sigma; 3 to 64 cone edges; a rank tolerance in (0, 1).
    pub fn new(
        vary: &str,
        cone_edges: usize,
        rank_tol: f64,
        linf_max_points: usize,
    ) -> Result<Self, Error> {
        let vary = crate::regulation::parse_vary(vary)?;
        if !(3..=64).contains(&cone_edges) {
            return Err(Error::Usage {
                option: "cone_edges".into(),
                message: format!("{cone_edges} is outside 3 to 64"),
            });
        }
        if !(rank_tol.is_finite() && rank_tol > 0.0 && rank_tol < 1.0) {
            return Err(Error::Usage {
                option: "rank_tol".into(),
                message: format!(
                    "{} must be a number between 0 and 1 (exclusive)",
                    crate::num::Num(rank_tol)
                ),
            });
        }
        Ok(AnalyzeOptions {
            rank_tolerance: rank_tol,
            cone_edges,
            vary,
            linf_max_points,
        })
    }
}

/// A subspace: its dimension and an orthonormal basis (see the field docs for the metric).
#[derive(Debug, Clone, Serialize)]
pub struct Subspace {
    /// Dimension of the subspace.
    pub dimension: usize,
    /// Basis vectors, one list per vector, in the physical units of the coordinates
    /// named by `coordinates`; orthonormal in the scaled coordinates (docs/analysis.md).
    pub basis: Vec<Vec<f64>>,
    /// The coordinate of every entry of a basis vector.
    pub coordinates: Vec<String>,
}

/// Internal forces: null(ᵛG) and the part of it the inputs control.
#[derive(Debug, Clone, Serialize)]
pub struct InternalForces {
    /// Dimension of null(ᵛG).
    pub dimension: usize,
    /// A basis of null(ᵛG): contact forces (N; N·mm for moment components), orthonormal
    /// in the scaled forces (moments divided by L).
    pub basis: Vec<Vec<f64>>,
    /// The contact-force components of a basis vector (contact name and direction).
    pub coordinates: Vec<String>,
    /// Dimension of the range of ∂f/∂(k_q, σ) at δw = 0.
    pub controllable_dimension: usize,
    /// A basis of that range (the same units and metric as `basis`).
    pub controllable_basis: Vec<Vec<f64>>,
    /// For each controllable basis vector b_j, the least-norm change of the inputs (in
    /// the outer loop's scaled parameters: k_q over its range, σ per rad) that produces
    /// δf = b_j to first order, in physical units.
    pub controllable_commands: Vec<Command>,
    /// The inputs varied: `kq`, `sigma` or `kq,sigma`.
    pub varied: String,
    /// The largest angle, rad, between the controllable subspace and null(ᵛG) (0 when it
    /// lies inside, as it does without preload; under preload U_g, Q_g tilt it).
    pub max_angle_to_null_space: f64,
}

/// A change of the inputs.
#[derive(Debug, Clone, Serialize)]
pub struct Command {
    /// δk_q, N·mm/rad (zeros when k_q is not varied).
    pub kq: Vec<f64>,
    /// δσ, rad (zeros when σ is not varied).
    pub sigma: Vec<f64>,
}

/// An ellipsoid's principal axes (unit vectors, scaled coordinates) and semi-axis lengths.
#[derive(Debug, Clone, Serialize)]
pub struct Ellipsoid {
    /// Unit principal axes, one list per axis.
    pub axes: Vec<Vec<f64>>,
    /// Semi-axis lengths, in the order of `axes` (null where infinite).
    pub lengths: Vec<Option<f64>>,
    /// The unit of `lengths`.
    pub unit: &'static str,
}

/// A contact left out of ε.
#[derive(Debug, Clone, Serialize)]
pub struct Excluded {
    /// The contact's name.
    pub name: String,
    /// Why.
    pub reason: String,
}

/// The quality measures (docs/analysis.md; Roa and Suárez 2015).
#[derive(Debug, Clone, Serialize)]
pub struct Quality {
    /// σ_min of the scaled grasp matrix G̃ (dimensionless: N of wrench per N of contact
    /// force).
    pub min_singular_value_g: f64,
    /// σ_min / σ_max of G̃ (1 is isotropic).
    pub isotropy_index: f64,
    /// Volume of {G̃ f̃ : ‖f̃‖ ≤ 1}, V_n ∏ σ_i(G̃), in scaled wrench units (N^n_u).
    pub wrench_ellipsoid_volume: f64,
    /// σ_min of the scaled hand Jacobian through the synergies J̃ S̃ (dimensionless).
    pub hand_min_singular_value: f64,
    /// σ_min of the hand-object Jacobian H̃ = G̃⁺ᵀ J̃ S̃ (SynGrasp's distance to a singular
    /// configuration; dimensionless).
    pub singularity_distance: f64,
    /// σ_max / σ_min of H̃ (uniformity of transformation; 1 is best; null if σ_min = 0).
    pub uniformity: Option<f64>,
    /// Ferrari–Canny ε, L1 (sum of normal forces ≤ 1 N): radius of the largest
    /// origin-centred ball in the hull of the primitive wrenches, scaled wrench units (N).
    pub epsilon_l1: f64,
    /// Ferrari–Canny ε, L∞ (every normal force ≤ 1 N), N; null when refused.
    pub epsilon_linf: Option<f64>,
    /// The origin is strictly inside the L1 hull: the included contacts resist every
    /// wrench.
    pub force_closure: bool,
    /// Edges of each spatial contact's linearised cone (planar: 2, exact).
    pub cone_edges: usize,
    /// The length that divides torques in the wrench space, mm (the model's length scale).
    pub torque_scale: f64,
    /// The contacts whose cones enter ε.
    pub epsilon_contacts: Vec<String>,
    /// The contacts left out of ε, with the reason.
    pub epsilon_excluded: Vec<Excluded>,
    /// Manipulability ellipsoid in velocity: {ν̃ = H̃ ζ̃ : ‖ζ̃‖ ≤ 1} (rigid form).
    pub velocity_ellipsoid: Ellipsoid,
    /// Manipulability ellipsoid in force: the wrenches balanced by ‖η̃‖ ≤ 1 (its dual:
    /// the same axes, reciprocal lengths).
    pub force_ellipsoid: Ellipsoid,
    /// One sentence per caveat (a refused ε_L∞, a degenerate hull, a soft contact
    /// without torsional friction).
    pub notes: Vec<String>,
}

/// Principal compliances of C_g's translational and rotational blocks.
#[derive(Debug, Clone, Serialize)]
pub struct ComplianceAxes {
    /// Eigenvalues of the translational block (symmetric part), mm/N, ascending.
    pub translational: Vec<f64>,
    /// Its unit eigenvectors, in {A}'s translational coordinates.
    pub translational_axes: Vec<Vec<f64>>,
    /// Eigenvalues of the rotational block, rad/(N·mm), ascending.
    pub rotational: Vec<f64>,
    /// Its unit eigenvectors, in {A}'s rotational coordinates.
    pub rotational_axes: Vec<Vec<f64>>,
}

/// The result of [`analyze`] (the keys of `graspc analyze --json`).
#[derive(Debug, Clone, Serialize)]
pub struct Analysis {
    /// Model name.
    pub model: String,
    /// Which implementation ran.
    pub evaluation: Evaluation,
    /// The state analysed.
    pub state: State,
    /// The model's length scale L, mm.
    pub length_scale: f64,
    /// The relative rank tolerance used.
    pub rank_tolerance: f64,
    /// ᵛG as `eval` prints it (n_u × n_c; N, N·mm).
    #[serde(serialize_with = "crate::schema::rows")]
    pub grasp_matrix: DMatrix<f64>,
    /// G̃ = D_w⁻¹ ᵛG D_f: moment rows divided by L, moment columns multiplied by L.
    #[serde(serialize_with = "crate::schema::rows")]
    pub grasp_matrix_scaled: DMatrix<f64>,
    /// Rank of G̃.
    pub grasp_matrix_rank: usize,
    /// Singular values of G̃, descending.
    pub grasp_matrix_singular_values: Vec<f64>,
    /// J as `eval` prints it (n_c × n_q; mm/rad, rad/rad).
    #[serde(serialize_with = "crate::schema::rows")]
    pub hand_jacobian: DMatrix<f64>,
    /// J̃ = D_f J D_q⁻¹: rotational rows multiplied by L, joint (angle) columns divided by L.
    #[serde(serialize_with = "crate::schema::rows")]
    pub hand_jacobian_scaled: DMatrix<f64>,
    /// Rank of J̃.
    pub hand_jacobian_rank: usize,
    /// Singular values of J̃, descending.
    pub hand_jacobian_singular_values: Vec<f64>,
    /// The synergy matrix S (#q × #σ), read off Φ_d* (row 5 of E: η − Sᵀτ).
    #[serde(serialize_with = "crate::schema::rows")]
    pub synergy_matrix: DMatrix<f64>,
    /// Singular values of J̃ S̃, descending.
    pub synergy_jacobian_singular_values: Vec<f64>,
    /// The object and synergy motions that strain no contact: null([−ᵛGᵀ  J S]) over
    /// (u, σ).
    pub rigid_body_motions: Subspace,
    /// Internal forces.
    pub internal_forces: InternalForces,
    /// The quality measures.
    pub quality: Quality,
    /// The compliance ellipsoid.
    pub compliance_axes: ComplianceAxes,
    /// C_g at the state (mm/N, rad/N, rad/(N·mm)).
    #[serde(serialize_with = "crate::schema::rows")]
    pub compliance: DMatrix<f64>,
    /// Whether the state is an equilibrium and a physical grasp.
    #[serde(flatten)]
    pub physics: Physics,
}

/// Singular values (descending) with left and right singular vectors, of any shape; V is
/// complete (n × n), so that the null space can be read off it.
struct Svd {
    s: Vec<f64>,
    u: DMatrix<f64>,
    v: DMatrix<f64>,
}

fn svd_full(a: &DMatrix<f64>) -> Svd {
    let (m, n) = a.shape();
    // pad to at least square so that V is complete
    let rows = m.max(n);
    let mut p = DMatrix::zeros(rows, n);
    p.view_mut((0, 0), (m, n)).copy_from(a);
    let svd = p.svd(true, true);
    let (u, vt) = (svd.u.expect("u"), svd.v_t.expect("v_t"));
    let mut idx: Vec<usize> = (0..svd.singular_values.len()).collect();
    idx.sort_by(|&i, &j| svd.singular_values[j].total_cmp(&svd.singular_values[i]));
    let s: Vec<f64> = idx.iter().map(|&i| svd.singular_values[i]).collect();
    let v = DMatrix::from_fn(n, idx.len(), |r, c| vt[(idx[c], r)]);
    let u = DMatrix::from_fn(m, idx.len(), |r, c| u[(r, idx[c])]);
    let k = m.min(n);
    Svd {
        s: s[..k].to_vec(),
        u: u.columns(0, k).into_owned(),
        v,
    }
}

fn rank(s: &[f64], tol: f64) -> usize {
    let max = s.first().copied().unwrap_or(0.0);
    s.iter().filter(|&&x| x > tol * max && x > 0.0).count()
}

fn columns(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    m.column_iter()
        .map(|c| c.iter().copied().collect())
        .collect()
}

/// Unit-ball volume in n dimensions.
fn unit_ball_volume(n: usize) -> f64 {
    // V_0 = 1, V_1 = 2, V_n = 2π/n V_{n−2}
    let mut v = [1.0, 2.0];
    for k in 2..=n {
        v[k % 2] *= 2.0 * std::f64::consts::PI / k as f64;
    }
    v[n % 2]
}

/// The scales of the analysis: L, the wrench rows' (1 or L), the contact-force
/// components' (1 or L), the joints' column divisor L / variable scale.
struct Scales {
    length: f64,
    wrench: Vec<f64>,
    force: Vec<f64>,
    joint: Vec<f64>,
}

fn scales<M: GraspModel>(m: &M) -> Scales {
    let d = m.dims();
    let rs = m.residual_scale();
    let vs = m.variable_scale();
    let length = rs[RowGroup::Torque.offset(&d)];
    let wrench = (0..d.n_u)
        .map(|r| rs[RowGroup::Wrench.offset(&d) + r])
        .collect();
    let force = (0..d.n_c)
        .map(|k| rs[RowGroup::Contact.offset(&d) + k])
        .collect();
    let joint = (0..d.n_q)
        .map(|j| length / vs[Part::Q.offset(&d) + j])
        .collect();
    Scales {
        length,
        wrench,
        force,
        joint,
    }
}

/// The contact-force coordinates' names: `tip1.fx`, …, `b_tip.mz`.
fn force_coordinates<M: GraspModel>(m: &M) -> Vec<String> {
    let n_c = m.dims().n_c;
    let mut names = vec![String::new(); n_c];
    for i in 0..m.n_contacts() {
        if let Some(c) = m.contact(i) {
            for (k, &dir) in c.directions.iter().enumerate() {
                let axis = ["fx", "fy", "fz", "mx", "my", "mz"][dir as usize % 6];
                if let Some(n) = names.get_mut(c.offset + k) {
                    *n = format!("{}.{axis}", c.name);
                }
            }
        }
    }
    for (k, n) in names.iter_mut().enumerate() {
        if n.is_empty() {
            *n = format!("f[{k}]");
        }
    }
    names
}

/// Analyse the grasp at `state` (an equilibrium, solved or given; `file` names the state
/// in messages). docs/analysis.md defines every quantity.
pub fn analyze<M: GraspModel>(
    m: &M,
    evaluation: Evaluation,
    state: &State,
    file: &Path,
    opts: &AnalyzeOptions,
) -> Result<Analysis, Error>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    require_hull("`analyze` (its ε quality measure)")?;
    let d = m.dims();
    let e = api::eval(m, evaluation, state, file)?;
    let (pd, pi, chart) = state
        .to_phi(&d, &graspc_runtime::Chart::initial(m))
        .map_err(|message| Error::InputFile {
            file: file.to_path_buf(),
            message,
        })?;
    let point = Point::from_slices(m, chart, &pd, &pi)
        .map_err(|err| api::named(m, err, &chart, &pd, &pi))?;
    let t =
        graspc_runtime::tangent(m, &point).map_err(|err| api::named(m, err, &chart, &pd, &pi))?;
    let tol = opts.rank_tolerance;
    let sc = scales(m);
    let l = sc.length;
    let g = e.blocks["grasp_matrix"].clone();
    let j = e.blocks["hand_jacobian"].clone();
    // S from row 5 of E (η − Sᵀτ): ∂/∂τ = −Sᵀ
    let s = -e
        .phi_d
        .view(
            (RowGroup::Synergy.offset(&d), Part::Tau.offset(&d)),
            (d.n_s, d.n_q),
        )
        .transpose();
    let dw = DVector::from_vec(sc.wrench.clone());
    let df = DVector::from_vec(sc.force.clone());
    let dq = DVector::from_vec(sc.joint.clone());
    let gs = DMatrix::from_fn(d.n_u, d.n_c, |r, c| g[(r, c)] / dw[r] * df[c]);
    let js = DMatrix::from_fn(d.n_c, d.n_q, |r, c| j[(r, c)] * df[r] / dq[c]);
    // σ̃ = L σ (the synergies move angles)
    let jss = DMatrix::from_fn(d.n_c, d.n_s, |r, c| (&j * &s)[(r, c)] * df[r] / l);
    let g_svd = svd_full(&gs);
    let j_svd = svd_full(&js);
    let js_svd = svd_full(&jss);
    let u_names = api::u_labels(m);
    let f_names = force_coordinates(m);
    let s_names: Vec<String> = (0..d.n_s)
        .map(|k| format!("sigma.{}", api::input_name(m, Part::Sigma, k)))
        .collect();

    // rigid-body motions: null([−G̃ᵀ  J̃S̃]) over (ũ, σ̃), back to (u, σ)
    let a = {
        let mut a = DMatrix::zeros(d.n_c, d.n_u + d.n_s);
        a.view_mut((0, 0), (d.n_c, d.n_u))
            .copy_from(&(-gs.transpose()));
        a.view_mut((0, d.n_u), (d.n_c, d.n_s)).copy_from(&jss);
        a
    };
    let a_svd = svd_full(&a);
    let a_rank = rank(&a_svd.s, tol);
    let rbm = a_svd.v.columns(a_rank, d.n_u + d.n_s - a_rank).into_owned();
    let rbm = DMatrix::from_fn(rbm.nrows(), rbm.ncols(), |r, c| {
        let unscale = if r < d.n_u { dw[r] } else { l };
        rbm[(r, c)] / unscale
    });
    let mut rbm_names: Vec<String> = u_names.iter().map(|n| format!("u.{n}")).collect();
    rbm_names.extend(s_names.iter().cloned());

    // internal forces: null(G̃), back to f = D_f f̃
    let g_rank = rank(&g_svd.s, tol);
    let nullg = g_svd.v.columns(g_rank, d.n_c - g_rank).into_owned();
    let nullg_phys = DMatrix::from_fn(nullg.nrows(), nullg.ncols(), |r, c| nullg[(r, c)] * df[r]);

    // controllable: range of D_f⁻¹ [X_f D_k, Ψ_f] (scaled parameters)
    let kq_range: Vec<f64> = (0..d.n_q)
        .map(|k| m.kq_max()[k] - m.kq_min()[k])
        .map(|r| if r > 0.0 { r } else { 1.0 })
        .collect();
    let (use_kq, use_s) = match opts.vary {
        Vary::Kq => (true, false),
        Vary::Sigma => (false, true),
        Vary::Both => (true, true),
    };
    let xf = t.chi(&d, Dependent::F);
    let psf = t.psi(&d, Dependent::F);
    let mut cols: Vec<(bool, usize, DVector<f64>)> = Vec::new();
    if use_kq {
        for (k, r) in kq_range.iter().enumerate() {
            cols.push((true, k, xf.column(k) * *r));
        }
    }
    if use_s {
        for k in 0..d.n_s {
            cols.push((false, k, psf.column(k).into_owned()));
        }
    }
    let sens = DMatrix::from_fn(d.n_c, cols.len(), |r, c| cols[c].2[r] / df[r]);
    let sens_svd = svd_full(&sens);
    let c_rank = rank(&sens_svd.s, tol);
    let mut controllable = Vec::new();
    let mut commands = Vec::new();
    let mut ctrl_scaled = DMatrix::zeros(d.n_c, c_rank);
    for jx in 0..c_rank {
        let u = sens_svd.u.column(jx);
        ctrl_scaled.set_column(jx, &u);
        controllable.push((0..d.n_c).map(|r| u[r] * df[r]).collect::<Vec<_>>());
        let x = sens_svd.v.column(jx) / sens_svd.s[jx];
        let mut cmd = Command {
            kq: vec![0.0; d.n_q],
            sigma: vec![0.0; d.n_s],
        };
        for (c, (is_kq, k, _)) in cols.iter().enumerate() {
            if *is_kq {
                cmd.kq[*k] = x[c] * kq_range[*k];
            } else {
                cmd.sigma[*k] = x[c];
            }
        }
        commands.push(cmd);
    }
    // the largest principal angle between the controllable range and null(G̃)
    let max_angle = if c_rank == 0 {
        0.0
    } else {
        // residual of projecting the controllable basis onto null(G̃)
        let proj = &nullg * (nullg.transpose() * &ctrl_scaled);
        let resid = &ctrl_scaled - proj;
        let s = svd_full(&resid).s;
        s.first().copied().unwrap_or(0.0).clamp(0.0, 1.0).asin()
    };

    // quality
    let gmin = g_svd.s.last().copied().unwrap_or(0.0);
    let gmax = g_svd.s.first().copied().unwrap_or(0.0);
    let volume = unit_ball_volume(d.n_u) * g_svd.s.iter().product::<f64>();
    let hmin = js_svd.s.last().copied().unwrap_or(0.0);
    // H̃ = G̃⁺ᵀ J̃S̃ (n_u × n_s)
    let gpinv_t = pinv(&gs, tol).transpose();
    let h = &gpinv_t * &jss;
    let h_svd = svd_full(&h);
    let h_min = h_svd.s.last().copied().unwrap_or(0.0);
    let h_max = h_svd.s.first().copied().unwrap_or(0.0);
    let uniformity = (h_min > tol * h_max && h_min > 0.0).then(|| h_max / h_min);
    let axes = |u: &DMatrix<f64>| columns(u);
    let velocity_ellipsoid = Ellipsoid {
        axes: axes(&h_svd.u),
        // a singular value below the rank tolerance is a zero length (no motion)
        lengths: h_svd
            .s
            .iter()
            .map(|&x| Some(if x > tol * h_max { x } else { 0.0 }))
            .collect(),
        unit: "scaled object velocity (mm/s, L·rad/s) per scaled synergy velocity (L·rad/s): dimensionless",
    };
    let force_ellipsoid = Ellipsoid {
        axes: axes(&h_svd.u),
        lengths: h_svd
            .s
            .iter()
            .map(|&x| (x > tol * h_max && x > 0.0).then(|| 1.0 / x))
            .collect(),
        unit: "scaled wrench (N, N·mm/L) per scaled synergy force (N·mm/L): dimensionless",
    };
    let hull = epsilon(m, &e.physics, &gs, &df, l, opts);

    // compliance axes
    let c = &e.compliance;
    let rot: Vec<usize> = (0..d.n_u).filter(|&i| m.u_is_angle()[i]).collect();
    let tr: Vec<usize> = (0..d.n_u).filter(|&i| !m.u_is_angle()[i]).collect();
    let (tv, ta) = sym_eigen(c, &tr);
    let (rv, ra) = sym_eigen(c, &rot);

    Ok(Analysis {
        model: e.model.clone(),
        evaluation,
        state: state.clone(),
        length_scale: l,
        rank_tolerance: tol,
        grasp_matrix_rank: g_rank,
        grasp_matrix_singular_values: g_svd.s.clone(),
        grasp_matrix: g,
        grasp_matrix_scaled: gs,
        hand_jacobian_rank: rank(&j_svd.s, tol),
        hand_jacobian_singular_values: j_svd.s,
        hand_jacobian: j,
        hand_jacobian_scaled: js,
        synergy_jacobian_singular_values: js_svd.s.clone(),
        synergy_matrix: s,
        rigid_body_motions: Subspace {
            dimension: rbm.ncols(),
            basis: columns(&rbm),
            coordinates: rbm_names,
        },
        internal_forces: InternalForces {
            dimension: nullg_phys.ncols(),
            basis: columns(&nullg_phys),
            coordinates: f_names,
            controllable_dimension: c_rank,
            controllable_basis: controllable,
            controllable_commands: commands,
            varied: match opts.vary {
                Vary::Kq => "kq",
                Vary::Sigma => "sigma",
                Vary::Both => "kq,sigma",
            }
            .into(),
            max_angle_to_null_space: max_angle,
        },
        quality: Quality {
            min_singular_value_g: gmin,
            isotropy_index: if gmax > 0.0 { gmin / gmax } else { 0.0 },
            wrench_ellipsoid_volume: volume,
            hand_min_singular_value: hmin,
            singularity_distance: h_min,
            uniformity,
            epsilon_l1: hull.l1,
            epsilon_linf: hull.linf,
            force_closure: hull.force_closure,
            cone_edges: opts.cone_edges,
            torque_scale: l,
            epsilon_contacts: hull.included,
            epsilon_excluded: hull.excluded,
            velocity_ellipsoid,
            force_ellipsoid,
            notes: hull.notes,
        },
        compliance_axes: ComplianceAxes {
            translational: tv,
            translational_axes: ta,
            rotational: rv,
            rotational_axes: ra,
        },
        compliance: e.compliance.clone(),
        physics: e.physics,
    })
}

/// Moore–Penrose pseudo-inverse with the relative tolerance `tol`.
fn pinv(a: &DMatrix<f64>, tol: f64) -> DMatrix<f64> {
    let svd = a.clone().svd(true, true);
    let max = svd.singular_values.iter().fold(0.0_f64, |x, &y| x.max(y));
    svd.pseudo_inverse(tol * max)
        .unwrap_or_else(|_| a.transpose() * 0.0)
}

/// Eigenvalues (ascending) and unit eigenvectors of the symmetric part of `c`'s block on
/// the indices `idx`.
fn sym_eigen(c: &DMatrix<f64>, idx: &[usize]) -> (Vec<f64>, Vec<Vec<f64>>) {
    let n = idx.len();
    if n == 0 {
        return (vec![], vec![]);
    }
    let b = DMatrix::from_fn(n, n, |r, k| {
        0.5 * (c[(idx[r], idx[k])] + c[(idx[k], idx[r])])
    });
    let eig = b.symmetric_eigen();
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
    (
        order.iter().map(|&i| eig.eigenvalues[i]).collect(),
        order
            .iter()
            .map(|&i| eig.eigenvectors.column(i).iter().copied().collect())
            .collect(),
    )
}

struct Hull {
    l1: f64,
    linf: Option<f64>,
    force_closure: bool,
    included: Vec<String>,
    excluded: Vec<Excluded>,
    notes: Vec<String>,
}

/// The edges of the friction cone of unit normal force along `n` with coefficient `mu`,
/// linearised: planar, n ± μ t (t the in-plane perpendicular); spatial, n + μ (t₁ cos a
/// + t₂ sin a) at `edges` angles a = 2πk/edges ({t₁, t₂} an orthonormal pair ⊥ n).
pub(crate) fn cone_edges(n: [f64; 3], mu: f64, planar: bool, edges: usize) -> Vec<[f64; 3]> {
    if planar {
        let t = [-n[1], n[0], 0.0];
        return [1.0, -1.0]
            .iter()
            .map(|s| [n[0] + s * mu * t[0], n[1] + s * mu * t[1], 0.0])
            .collect();
    }
    let nn = nalgebra::Vector3::from(n).normalize();
    let helper = if nn.x.abs() < 0.9 {
        nalgebra::Vector3::x()
    } else {
        nalgebra::Vector3::y()
    };
    let t1 = nn.cross(&helper).normalize();
    let t2 = nn.cross(&t1);
    (0..edges)
        .map(|k| {
            let a = 2.0 * std::f64::consts::PI * k as f64 / edges as f64;
            let v = nn + (t1 * a.cos() + t2 * a.sin()) * mu;
            [v.x, v.y, v.z]
        })
        .collect()
}

/// The primitive contact forces of one contact with unit normal force, in the scaled
/// components of its block of f (moments divided by L): the linearised cone's edges.
fn primitive_forces(
    c: &graspc_runtime::ContactSpec<'_>,
    planar: bool,
    edges: usize,
    l: f64,
    notes: &mut Vec<String>,
) -> Vec<Vec<f64>> {
    let n = c.normal;
    let lin = cone_edges(n, c.friction.unwrap_or(0.0), planar, edges);
    let has_moment = c.directions.iter().any(|&d| d >= 3);
    let torsion: Vec<f64> = match (c.kind, has_moment, c.torsional_friction) {
        (ContactKind::Soft, true, Some(mt)) => vec![mt / l, -mt / l],
        (ContactKind::Soft, true, None) => {
            notes.push(format!(
                "soft contact `{}` declares no torsional_friction: its moment about the normal is left out of ε (as a hard contact; conservative)",
                c.name
            ));
            vec![0.0]
        }
        _ => vec![0.0],
    };
    let mut out = Vec::new();
    for f in &lin {
        for &mz in &torsion {
            out.push(
                c.directions
                    .iter()
                    .map(|&dir| match dir {
                        0..=2 => f[dir as usize],
                        // the normal of a soft contact is z of {O}: the torsional moment
                        // is its moment component (scaled by 1/L)
                        _ => mz * n[(dir as usize - 3).min(2)].signum(),
                    })
                    .collect(),
            );
        }
    }
    out
}

/// ε_L1, ε_L∞ and force closure from the convex hull of the primitive wrenches.
fn epsilon<M: GraspModel>(
    m: &M,
    physics: &Physics,
    gs: &DMatrix<f64>,
    df: &DVector<f64>,
    l: f64,
    opts: &AnalyzeOptions,
) -> Hull {
    let d = m.dims();
    let planar = d.n_u == 3;
    let mut notes = Vec::new();
    let mut included = Vec::new();
    let mut excluded = Vec::new();
    // per contact, its primitive wrenches (scaled)
    let mut sets: Vec<Vec<DVector<f64>>> = Vec::new();
    for i in 0..m.n_contacts() {
        let Some(c) = m.contact(i) else { continue };
        let report = physics.contacts.get(i);
        let reason = if c.kind == ContactKind::Complete {
            Some("a complete (bonded) contact has no friction cone".to_string())
        } else if c.friction.is_none() {
            Some("no friction coefficient μ declared".to_string())
        } else if report.and_then(|r| r.closed) == Some(false) {
            Some("an open unilateral contact carries no force".to_string())
        } else {
            None
        };
        if let Some(reason) = reason {
            excluded.push(Excluded {
                name: c.name.to_string(),
                reason,
            });
            continue;
        }
        included.push(c.name.to_string());
        let prims = primitive_forces(&c, planar, opts.cone_edges.max(3), l, &mut notes);
        let block = gs.columns(c.offset, c.directions.len());
        // the primitive is in scaled components already (f̃ = f / D_f, the moment /L)
        let _ = df;
        sets.push(
            prims
                .iter()
                .map(|p| block * DVector::from_column_slice(p))
                .collect(),
        );
    }
    let all: Vec<DVector<f64>> = sets.iter().flatten().cloned().collect();
    let l1 = hull_radius(&all, d.n_u);
    let (l1v, fc) = match l1 {
        Ok(r) => r,
        Err(msg) => {
            notes.push(format!("ε_L1: {msg}"));
            (0.0, false)
        }
    };
    // L∞: the Minkowski sum of conv({0} ∪ W_i), pruned to the hull's vertices as it grows
    let mut linf = None;
    let points: usize = sets.iter().map(|s| s.len() + 1).product();
    if sets.is_empty() {
        linf = Some(0.0);
    } else if points > opts.linf_max_points {
        notes.push(format!(
            "ε_L∞ refused: the Minkowski sum of {} contacts' primitive sets has {} points, above {} (fewer cone edges, e.g. 4, make it smaller)",
            sets.len(),
            points,
            opts.linf_max_points
        ));
    } else {
        let mut acc: Vec<DVector<f64>> = vec![DVector::zeros(d.n_u)];
        for s in &sets {
            let mut next = Vec::with_capacity(acc.len() * (s.len() + 1));
            for a in &acc {
                next.push(a.clone());
                for w in s {
                    next.push(a + w);
                }
            }
            acc = hull_vertices(next, d.n_u);
        }
        match hull_radius(&acc, d.n_u) {
            Ok((r, _)) => linf = Some(r),
            Err(msg) => notes.push(format!("ε_L∞: {msg}")),
        }
    }
    Hull {
        l1: l1v,
        linf,
        force_closure: fc,
        included,
        excluded,
        notes,
    }
}

/// Whether the points span n dimensions affinely (their scatter matrix has full rank).
#[cfg(feature = "hull")]
fn full_dimensional(points: &[DVector<f64>], n: usize) -> bool {
    if points.len() < n + 1 {
        return false;
    }
    let mean = points.iter().fold(DVector::zeros(n), |a, p| a + p) / points.len() as f64;
    let mut c = DMatrix::zeros(n, n);
    for p in points {
        let x = p - &mean;
        c += &x * x.transpose();
    }
    let ev = c.symmetric_eigen().eigenvalues;
    let max = ev.iter().fold(0.0_f64, |a, &x| a.max(x));
    let min = ev.iter().fold(f64::INFINITY, |a, &x| a.min(x));
    max > 0.0 && min > 1e-20 * max
}

/// Ok in a build with Qhull (the `hull` feature), else the error naming `what` needs it.
pub(crate) fn require_hull(what: &'static str) -> Result<(), Error> {
    if cfg!(feature = "hull") {
        Ok(())
    } else {
        Err(Error::FeatureDisabled {
            feature: "hull",
            what,
        })
    }
}

/// Without Qhull no hull is taken: [`require_hull`] refused the caller first.
#[cfg(not(feature = "hull"))]
fn hull_vertices(points: Vec<DVector<f64>>, _n: usize) -> Vec<DVector<f64>> {
    points
}

/// Without Qhull no hull is taken: [`require_hull`] refused the caller first.
#[cfg(not(feature = "hull"))]
pub(crate) fn hull_radius(_points: &[DVector<f64>], _n: usize) -> Result<(f64, bool), String> {
    Err("the convex hull needs graspc's `hull` feature".into())
}

/// The vertices of the points' hull (all the points when the hull is degenerate).
#[cfg(feature = "hull")]
fn hull_vertices(points: Vec<DVector<f64>>, n: usize) -> Vec<DVector<f64>> {
    if !full_dimensional(&points, n) {
        return points;
    }
    let qh = match qhull::Qh::builder()
        .capture_stdout(true)
        .capture_stderr(true)
        .compute(true)
        .build_from_iter(points.iter().map(|p| p.iter().copied().collect::<Vec<_>>()))
    {
        Ok(q) => q,
        Err(_) => return points,
    };
    let mut keep: Vec<usize> = qh.vertices().filter_map(|v| v.index(&qh)).collect();
    keep.sort_unstable();
    keep.dedup();
    if keep.is_empty() {
        return points;
    }
    keep.into_iter().map(|i| points[i].clone()).collect()
}

/// The radius of the largest origin-centred ball inside the points' hull (0 when the
/// origin is outside or on it) and whether the origin is strictly inside.
#[cfg(feature = "hull")]
pub(crate) fn hull_radius(points: &[DVector<f64>], n: usize) -> Result<(f64, bool), String> {
    if points.is_empty() {
        return Ok((0.0, false));
    }
    if !full_dimensional(points, n) {
        // a hull with no interior holds no ball: not force closure
        return Ok((0.0, false));
    }
    let qh = qhull::Qh::builder()
        .capture_stdout(true)
        .capture_stderr(true)
        .compute(true)
        .build_from_iter(points.iter().map(|p| p.iter().copied().collect::<Vec<_>>()))
        .map_err(|e| format!("the convex hull failed ({e})"))?;
    let scale = points.iter().fold(0.0_f64, |a, p| a.max(p.norm()));
    let mut r = f64::INFINITY;
    let mut facets = 0;
    for f in qh.facets() {
        let (Some(normal), offset) = (f.normal(), f.offset()) else {
            continue;
        };
        let norm = normal.iter().map(|x| x * x).sum::<f64>().sqrt();
        if norm == 0.0 {
            continue;
        }
        facets += 1;
        // facet: normal·x + offset = 0, inside where ≤ 0; the origin's distance is −offset
        r = r.min(-offset / norm);
    }
    if facets == 0 {
        return Err("the convex hull has no facets".into());
    }
    let inside = r > 1e-12 * scale;
    Ok((r.max(0.0), inside))
}

/// Where the analysed state comes from.
#[derive(Debug, Clone)]
pub enum Source {
    /// Solve the equilibrium for these inputs (as `compliance` does).
    Solve(Inputs),
    /// A state given (a file, or a dict from Python), with the name messages use.
    State(State, PathBuf),
}

/// `analyze` as a [`Job`]: the state solved (or given), then [`analyze`].
pub struct AnalyzeJob(pub Source, pub AnalyzeOptions);
impl Job for AnalyzeJob {
    type Output = Result<Analysis, Error>;
    fn run<M: GraspModel>(self, m: &M, ev: Evaluation) -> Self::Output
    where
        DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
    {
        let (state, file) = match self.0 {
            Source::Solve(inputs) => {
                let out = api::compliance(m, ev, &inputs)?;
                (out.state, PathBuf::from("the solved state"))
            }
            Source::State(s, f) => (s, f),
        };
        analyze(m, ev, &state, &file, &self.1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A build without Qhull answers `analyze` with the feature's error, not with ε = 0
    /// and "no force closure" (which would be a claim about the grasp).
    #[cfg(not(feature = "hull"))]
    #[test]
    fn without_the_hull_feature_analyze_is_the_named_error() {
        let job = AnalyzeJob(
            Source::Solve(api::Inputs::default()),
            AnalyzeOptions::default(),
        );
        let e = job
            .run(&crate::compiled::Rrr2d, Evaluation::Compiled)
            .expect_err("analyze without Qhull");
        assert_eq!(e.kind(), "feature_disabled", "{e}");
        let msg = e.to_string();
        assert!(
            msg.contains("`hull` feature") && msg.contains("analyze"),
            "{msg}"
        );
    }

    #[cfg(feature = "hull")]
    fn v(x: &[f64]) -> DVector<f64> {
        DVector::from_column_slice(x)
    }

    #[test]
    fn unit_ball_volumes_are_the_closed_forms() {
        let pi = std::f64::consts::PI;
        for (n, want) in [
            (1, 2.0),
            (2, pi),
            (3, 4.0 * pi / 3.0),
            (6, pi.powi(3) / 6.0),
        ] {
            assert!((unit_ball_volume(n) - want).abs() < 1e-14 * want, "n = {n}");
        }
    }

    /// The cube [−1, 1]³ about the origin holds the unit ball (ε = 1); shifted by 0.25
    /// along x, a ball of 0.75; shifted by 2, none; a flat set none either.
    #[test]
    #[cfg(feature = "hull")]
    fn hull_radius_of_a_cube_and_of_degenerate_sets() {
        let cube = |dx: f64| -> Vec<DVector<f64>> {
            let mut p = Vec::new();
            for x in [-1.0, 1.0] {
                for y in [-1.0, 1.0] {
                    for z in [-1.0, 1.0] {
                        p.push(v(&[x + dx, y, z]));
                    }
                }
            }
            p
        };
        let (r, inside) = hull_radius(&cube(0.0), 3).unwrap();
        assert!((r - 1.0).abs() < 1e-12 && inside);
        let (r, inside) = hull_radius(&cube(0.25), 3).unwrap();
        assert!((r - 0.75).abs() < 1e-12 && inside);
        let (r, inside) = hull_radius(&cube(2.0), 3).unwrap();
        assert!(r == 0.0 && !inside);
        let flat: Vec<_> = cube(0.0)
            .into_iter()
            .map(|p| v(&[p[0], p[1], 0.0]))
            .collect();
        assert_eq!(hull_radius(&flat, 3).unwrap(), (0.0, false));
        // the pruning keeps the 8 corners of a cube with its centre and face points added
        let mut more = cube(0.0);
        more.push(v(&[0.0, 0.0, 0.0]));
        more.push(v(&[1.0, 0.0, 0.0]));
        assert_eq!(hull_vertices(more, 3).len(), 8);
    }

    #[test]
    fn the_options_are_checked_with_their_api_names() {
        assert!(AnalyzeOptions::new("kq,sigma", 8, 1e-9, 1000).is_ok());
        for (vary, edges, tol, name) in [
            ("w", 8, 1e-9, "vary"),
            ("sigma", 2, 1e-9, "cone_edges"),
            ("sigma", 8, 0.0, "rank_tol"),
            ("sigma", 8, f64::NAN, "rank_tol"),
        ] {
            match AnalyzeOptions::new(vary, edges, tol, 10) {
                Err(Error::Usage { option, .. }) => assert_eq!(option, name),
                other => panic!("{vary} {edges} {tol}: {other:?}"),
            }
        }
    }
}
