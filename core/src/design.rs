//! The `design-synergy` command: a new synergy column, a joint-reference direction whose
//! first-order internal force holds best (docs/design.md, "Synergy design").
//!
//! At the start equilibrium (the model's, w = 0), with every joint reference free (the
//! model rebuilt with S = I, so σ are the joint references q_ref − q0), the tangent gives
//! the first-order changes of the contact forces and of the object pose per joint
//! reference, δf = F δq_ref and δu = U δq_ref (eq. 34: the columns of −Φ_i). Per contact
//! i, δf splits into its normal part N_i δq_ref and its tangential part T_i δq_ref. The
//! direction chosen is
//!
//! > the joint-reference direction that leaves the object in place (U δq_ref = 0) and,
//! > per unit total normal force (Σ_i N_i δq_ref = 1), has the least μ-weighted squared
//! > tangential force Σ_i ‖T_i δq_ref‖² / μ_i², the least-norm one among equals (a
//! > regularisation of 1e-9 of the mean curvature),
//!
//! a quadratic programme with linear equalities, solved in the null space of U. Its
//! first-order usage |δf_t,i| / (μ_i δf_n,i) is what every contact's usage tends to as σ
//! grows from a zero-force start. It must push every closed frictional contact (δf_n,i >
//! 0), and it must lie outside the range of the model's S (else the model's synergies
//! already produce it, and S would lose full column rank). The column is scaled to a
//! largest entry of 1 (rad per rad of σ; mm for a prismatic joint).

use graspc_runtime::{GraspModel, ModelAllocator, Part, contact_force};
use nalgebra::{DMatrix, DVector, DefaultAllocator};
use serde::Serialize;

use crate::api::{self, Evaluation, Inputs};
use crate::errors::Error;

/// Relative regularisation of the quadratic programme (least-norm among equals).
const REGULARISATION: f64 = 1e-9;
/// Relative singular-value threshold of the rank tests (U's null space, the range of S).
const RANK_TOL: f64 = 1e-9;

/// A contact's predicted force under the new synergy.
#[derive(Debug, Clone, Serialize)]
pub struct PredictedContact {
    /// The contact's name.
    pub name: String,
    /// f_n at σ_new = `at_sigma`, N.
    pub normal_force: f64,
    /// |f_t| there, N.
    pub tangential_force: f64,
    /// Friction usage there (null without μ or when it does not push).
    pub friction_usage: Option<f64>,
    /// The first-order usage |δf_t| / (μ δf_n) of the direction (σ-independent).
    pub first_order_usage: Option<f64>,
}

/// The designed synergy.
#[derive(Debug, Clone, Serialize)]
pub struct DesignedSynergy {
    /// Model name.
    pub model: String,
    /// The new synergy's name.
    pub name: String,
    /// The joints, q order.
    pub joints: Vec<String>,
    /// The new column of S (largest |entry| 1).
    pub column: Vec<f64>,
    /// Its bounds [sigma_min, sigma_max], rad.
    pub sigma_bounds: [f64; 2],
    /// The σ of the prediction, rad.
    pub at_sigma: f64,
    /// The largest first-order usage over the contacts.
    pub max_first_order_usage: Option<f64>,
    /// Per contact, at `at_sigma` (first order from the start).
    pub predicted: Vec<PredictedContact>,
    /// ‖U column‖: the object's first-order motion per rad of σ_new (0 to rounding).
    pub object_motion: f64,
    /// The criterion, in words.
    pub criterion: String,
}

/// Options of [`design`].
#[derive(Debug, Clone)]
pub struct DesignOptions {
    /// The new synergy's name.
    pub name: String,
    /// Its upper bound, rad (its lower bound is 0: a negative σ pulls).
    pub sigma_max: f64,
    /// The σ at which the forces are predicted, rad.
    pub at_sigma: f64,
    /// The model's S (q rows of its synergy columns), for the range test.
    pub s: Vec<Vec<f64>>,
    /// The joint names.
    pub joints: Vec<String>,
    /// The start's joint references (S σ_start; zeros at the model's start) and k_q.
    pub start: Inputs,
}

/// Design the synergy on `m`, the model rebuilt with S = I (σ = the joint references).
pub fn design<M: GraspModel>(
    m: &M,
    _ev: Evaluation,
    opts: &DesignOptions,
) -> Result<DesignedSynergy, Error>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let d = m.dims();
    let nq = d.n_q;
    let fail = |message: String| Error::Usage {
        option: "design-synergy".into(),
        message,
    };
    if d.n_s != nq {
        return Err(fail(format!(
            "internal: the design needs the model with S = I ({nq} joint references), found {} synergies",
            d.n_s
        )));
    }
    let solved = api::compliance(m, Evaluation::Interpreted, &opts.start)?;
    let (phi_d, phi_i, chart) = solved
        .state
        .to_phi(&d, &graspc_runtime::Chart::initial(m))
        .map_err(fail)?;
    let point = graspc_runtime::Point::new(
        chart,
        nalgebra::OVector::<f64, M::D>::from_column_slice_generic(m.dim_d(), nalgebra::U1, &phi_d),
        nalgebra::OVector::<f64, M::I>::from_column_slice_generic(m.dim_i(), nalgebra::U1, &phi_i),
    );
    let t = graspc_runtime::tangent(m, &point).map_err(|e| fail(format!("the tangent: {e}")))?;
    let (fr, ur, sr) = (Part::F.range(&d), Part::U.range(&d), Part::Sigma.range(&d));
    let col = |r: usize, k: usize| -t.phi_i[(r, sr.start + k)];
    let f_mat = DMatrix::from_fn(fr.len(), nq, |r, k| col(fr.start + r, k));
    let u_mat = DMatrix::from_fn(ur.len(), nq, |r, k| col(ur.start + r, k));
    let f0: Vec<f64> = phi_d[fr.clone()].to_vec();
    let mut uni = vec![graspc_runtime::UnilateralState::default(); m.n_unilateral()];
    graspc_runtime::unilateral_states(m, &point, &mut uni).map_err(|e| fail(e.to_string()))?;
    // per closed frictional contact: its normal row and its tangential rows
    let mut normal_rows: Vec<(usize, DVector<f64>)> = Vec::new();
    let mut tangential = DMatrix::<f64>::zeros(nq, nq);
    for ci in 0..m.n_contacts() {
        let Some(spec) = m.contact(ci) else { continue };
        let open = m
            .unilateral(ci)
            .and_then(|u| uni.get(u.index))
            .is_some_and(|u| !u.closed);
        let Some(mu) = spec.friction.filter(|_| !open) else {
            continue;
        };
        if spec.kind == graspc_runtime::ContactKind::Complete {
            continue;
        }
        // the contact's force components in {O} per joint reference
        let mut lin = DMatrix::<f64>::zeros(3, nq);
        for (k, &dir) in spec.directions.iter().enumerate() {
            if (dir as usize) < 3 {
                for c in 0..nq {
                    lin[(dir as usize, c)] = f_mat[(spec.offset + k, c)];
                }
            }
        }
        let n = nalgebra::Vector3::from(spec.normal);
        let nrow = lin.transpose() * n;
        let proj = nalgebra::Matrix3::identity() - n * n.transpose();
        let tpart = DMatrix::from_fn(3, 3, |r, c| proj[(r, c)]) * &lin;
        tangential += tpart.transpose() * tpart / (mu * mu);
        normal_rows.push((ci, nrow));
    }
    if normal_rows.is_empty() {
        return Err(fail(
            "no closed frictional contact at the start: no friction margin to design for".into(),
        ));
    }
    // the null space of U (object motion) through its SVD
    let z = null_space(&u_mat);
    if z.ncols() == 0 {
        return Err(fail(
            "every joint-reference direction moves the object at the start: none squeezes in place"
                .into(),
        ));
    }
    let mut c = DVector::<f64>::zeros(nq);
    for (_, r) in &normal_rows {
        c += r;
    }
    let a = z.transpose() * &tangential * &z;
    let cz = z.transpose() * &c;
    let mean = (a.trace() / a.nrows() as f64).abs().max(f64::MIN_POSITIVE);
    let a = a + DMatrix::<f64>::identity(z.ncols(), z.ncols()) * (REGULARISATION * mean);
    let Some(chol) = a.cholesky() else {
        return Err(fail("the design's quadratic programme is singular".into()));
    };
    let y = chol.solve(&cz);
    let denom = cz.dot(&y);
    if denom.abs() <= f64::MIN_POSITIVE || !denom.is_finite() {
        return Err(fail(
            "no joint-reference direction that leaves the object in place changes the total normal force".into(),
        ));
    }
    let mut dq = &z * (y / denom);
    // scale to a largest entry of 1
    let big = dq.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
    dq /= big;
    for (ci, r) in &normal_rows {
        if r.dot(&dq) <= 0.0 {
            let name = m.contact(*ci).map_or("?", |s| s.name);
            return Err(fail(format!(
                "the least-tangential direction does not push contact `{name}` (δf_n = {:.3e} N per rad): no squeeze holds every contact from this start",
                r.dot(&dq)
            )));
        }
    }
    // outside the range of the model's S
    let ns = opts.s.first().map_or(0, Vec::len);
    if ns > 0 {
        let s_mat = DMatrix::from_fn(nq, ns, |r, k| opts.s[r][k]);
        let mut aug = DMatrix::<f64>::zeros(nq, ns + 1);
        aug.view_mut((0, 0), (nq, ns)).copy_from(&s_mat);
        aug.set_column(ns, &dq);
        if rank(&aug) <= rank(&s_mat) {
            return Err(fail(
                "the direction found lies in the range of the model's synergies: they already produce it (vary the existing σ instead)".into(),
            ));
        }
    }
    let df = &f_mat * &dq;
    let object_motion = (&u_mat * &dq).norm();
    let mut predicted = Vec::new();
    let mut worst: Option<f64> = None;
    for ci in 0..m.n_contacts() {
        let Some(spec) = m.contact(ci) else { continue };
        let at: Vec<f64> = f0
            .iter()
            .zip(df.iter())
            .map(|(a, b)| a + opts.at_sigma * b)
            .collect();
        let dir: Vec<f64> = df.iter().copied().collect();
        let now = contact_force(&spec, &at);
        let first = contact_force(&spec, &dir).friction_usage;
        if let Some(u) = first
            && normal_rows.iter().any(|(i, _)| *i == ci)
        {
            worst = Some(worst.map_or(u, |w: f64| w.max(u)));
        }
        predicted.push(PredictedContact {
            name: spec.name.to_string(),
            normal_force: now.normal_force,
            tangential_force: now.tangential_force,
            friction_usage: now.friction_usage,
            first_order_usage: first,
        });
    }
    Ok(DesignedSynergy {
        model: m.name().to_string(),
        name: opts.name.clone(),
        joints: opts.joints.clone(),
        column: dq.iter().copied().collect(),
        sigma_bounds: [0.0, opts.sigma_max],
        at_sigma: opts.at_sigma,
        max_first_order_usage: worst,
        predicted,
        object_motion,
        criterion: "least Σ_i ‖δf_t,i‖²/μ_i² per unit Σ_i δf_n,i among the joint-reference directions that leave the object in place (first order, at the start; least-norm among equals); every closed frictional contact pushed; outside the range of S".into(),
    })
}

/// An orthonormal basis of the null space of `a` (columns), from its SVD (`a` padded
/// with zero rows to square when it is wide, so that the SVD keeps every right singular
/// vector).
fn null_space(a: &DMatrix<f64>) -> DMatrix<f64> {
    let n = a.ncols();
    if a.nrows() == 0 {
        return DMatrix::identity(n, n);
    }
    let rows = a.nrows().max(n);
    let mut sq = DMatrix::<f64>::zeros(rows, n);
    sq.view_mut((0, 0), (a.nrows(), n)).copy_from(a);
    let svd = sq.svd(false, true);
    let Some(vt) = svd.v_t else {
        return DMatrix::zeros(n, 0);
    };
    let sv = &svd.singular_values;
    let top = sv.iter().fold(0.0_f64, |m, x| m.max(*x));
    let cols: Vec<usize> = (0..sv.len()).filter(|&k| sv[k] <= RANK_TOL * top).collect();
    DMatrix::from_fn(n, cols.len(), |r, c| vt[(cols[c], r)])
}

/// The numerical rank of `a` (singular values above [`RANK_TOL`] × the largest).
fn rank(a: &DMatrix<f64>) -> usize {
    let sv = a.clone().svd(false, false).singular_values;
    let top = sv.iter().fold(0.0_f64, |m, x| m.max(*x));
    sv.iter().filter(|&&x| x > RANK_TOL * top).count()
}

/// `design-synergy` as a [`api::Job`] (run on the model rebuilt with S = I).
pub struct DesignJob(pub DesignOptions);
impl api::Job for DesignJob {
    type Output = Result<DesignedSynergy, Error>;
    fn run<M: GraspModel>(self, m: &M, ev: Evaluation) -> Self::Output
    where
        DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
    {
        design(m, ev, &self.0)
    }
}

/// The model `model` with S = I (one synergy per joint, `ref_<joint>`, no bounds, rigid):
/// the model [`design`] runs on.
pub fn identity_synergies(model: &graspc_codegen::Model) -> graspc_codegen::Model {
    let mut m = model.clone();
    let nq = m.joints.len();
    m.s = (0..nq)
        .map(|r| (0..nq).map(|c| if r == c { 1.0 } else { 0.0 }).collect())
        .collect();
    m.synergies = m.joints.iter().map(|j| format!("ref_{j}")).collect();
    m.sigma_bounds = None;
    m.synergy_compliance = Vec::new();
    m
}

/// Run the design on the model file `model` (read with the caller's options): the model
/// rebuilt with S = I in the interpreter, from the model's start with `kq` and the start
/// σ (mapped to joint references S σ).
pub fn design_model(
    model: &graspc_codegen::Model,
    name: &str,
    sigma_max: f64,
    at_sigma: f64,
    kq: Option<Vec<f64>>,
    sigma: Option<Vec<f64>>,
) -> Result<DesignedSynergy, Error> {
    let usage = |option: &str, message: String| Error::Usage {
        option: option.into(),
        message,
    };
    if !(sigma_max.is_finite() && sigma_max > 0.0) {
        return Err(usage(
            "sigma-max",
            format!("{sigma_max} must be a positive angle, rad"),
        ));
    }
    if !(at_sigma.is_finite() && at_sigma > 0.0 && at_sigma <= sigma_max) {
        return Err(usage(
            "at",
            format!("{at_sigma} must lie in (0, sigma_max = {sigma_max}]"),
        ));
    }
    if model.synergies.iter().any(|s| s == name) {
        return Err(usage(
            "name",
            format!("the model already has a synergy `{name}`"),
        ));
    }
    if !crate::design::valid_name(name) {
        return Err(usage(
            "name",
            format!(
                "`{name}` is not a synergy name (letters, digits and `_`, starting with a letter)"
            ),
        ));
    }
    let refs = sigma.map(|s| {
        model
            .s
            .iter()
            .map(|row| row.iter().zip(&s).map(|(a, b)| a * b).sum())
            .collect::<Vec<f64>>()
    });
    if let Some(s) = &refs
        && s.len() != model.joints.len()
    {
        return Err(usage("sigma", "one value per synergy expected".into()));
    }
    let ident = identity_synergies(model);
    let sys = graspc_codegen::GraspSystem::build(ident);
    // a compiler failure leaves the interpreter, which answers the same
    let m = crate::InterpretedModel::from_interpreted(graspc_codegen::Interpreted::new(sys))
        .fastest(&mut |_| {});
    let opts = DesignOptions {
        name: name.to_string(),
        sigma_max,
        at_sigma,
        s: model.s.clone(),
        joints: model.joints.clone(),
        start: Inputs {
            kq,
            sigma: refs,
            w: None,
        },
    };
    let mut out = api::Job::run(DesignJob(opts), &m, m.evaluation())?;
    out.model = model.name.clone();
    Ok(out)
}

/// A synergy name: ASCII letters, digits and `_`, starting with a letter.
pub fn valid_name(name: &str) -> bool {
    let mut c = name.chars();
    c.next().is_some_and(|x| x.is_ascii_alphabetic())
        && c.all(|x| x.is_ascii_alphanumeric() || x == '_')
}

/// The model's `model.toml` with the designed column appended to `[synergy]` (names,
/// matrix, bounds: a model without bounds gets [−1, 1] rad for its own synergies), as the
/// files of a model directory to write ([`crate::place::model_copy`]).
pub fn designed_model(
    model: &graspc_codegen::Model,
    d: &DesignedSynergy,
    roots: &crate::geometry::PackageRoots,
) -> Result<crate::place::PlacedModel, Error> {
    let header = format!(
        "{} design-synergy` from {}: synergy `{}` added (largest first-order friction usage {}).\n",
        crate::place::WRITTEN_HEADER,
        model.name,
        d.name,
        d.max_first_order_usage
            .map_or("—".to_string(), |u| format!("{u:.4}"))
    );
    let file = model.dir.join("model.toml");
    crate::place::model_copy(
        model,
        roots,
        crate::place::WRITTEN_HEADER,
        &header,
        &mut |doc| {
            let bad = |message: String| Error::InputFile {
                file: file.clone(),
                message,
            };
            let syn = doc
                .get_mut("synergy")
                .and_then(|s| s.as_table_like_mut())
                .ok_or_else(|| bad("no [synergy] table to add the synergy to".into()))?;
            let arr = |v: &[f64]| toml_edit::Value::Array(v.iter().copied().collect());
            let mut names: Vec<String> = model.synergies.clone();
            names.push(d.name.clone());
            let names_v = toml_edit::Value::Array(names.iter().map(|n| n.as_str()).collect());
            crate::place::set_like(syn, "names", names_v);
            let mut rows = toml_edit::Array::new();
            for (r, row) in model.s.iter().enumerate() {
                let mut v = row.clone();
                v.push(d.column[r]);
                let mut a = arr(&v);
                a.decor_mut().set_prefix("\n  ");
                rows.push_formatted(a);
            }
            rows.set_trailing("\n");
            rows.set_trailing_comma(true);
            crate::place::set_like(syn, "matrix", toml_edit::Value::Array(rows));
            let (mut lo, mut hi) = model.sigma_bounds.clone().unwrap_or_else(|| {
                (
                    vec![-1.0; model.synergies.len()],
                    vec![1.0; model.synergies.len()],
                )
            });
            lo.push(d.sigma_bounds[0]);
            hi.push(d.sigma_bounds[1]);
            crate::place::set_like(syn, "sigma_min", arr(&lo));
            crate::place::set_like(syn, "sigma_max", arr(&hi));
            if !model.synergy_compliance.is_empty() {
                return Err(bad(
                "the model's synergies are soft ([synergy] stiffness): a designed rigid column cannot be added to them".into(),
            ));
            }
            Ok(())
        },
    )
}
