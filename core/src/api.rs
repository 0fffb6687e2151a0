//! The operations behind the CLI, generic over any [`GraspModel`], with serde-ready
//! results: solve an equilibrium and its compliance, evaluate a state, regulate.

use std::path::{Path, PathBuf};

use graspc_runtime::{
    Chart, Dims, GraspModel, InnerOptions, InnerStop, Label, ModelAllocator, ModelPoint, Part,
    Point, RowGroup, RuntimeError, Side,
};
use nalgebra::{DMatrix, DefaultAllocator, OMatrix, OVector};
use serde::{Deserialize, Serialize};

use crate::errors::Error;
use crate::num::{Num, Nums};
use crate::stop::{Stop, StopReason};

/// Which implementation evaluated the model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Evaluation {
    /// The generated code compiled into this binary.
    Compiled,
    /// The codegen interpreter (the model directory was not compiled in, or changed
    /// since it was).
    Interpreted,
    /// The interpreter's tapes compiled to machine code at load time (`jit` feature:
    /// [`crate::InterpretedModel::with_jit`]), for a model that was not compiled in.
    Jit,
}

impl Evaluation {
    /// `"compiled"`, `"interpreted"` or `"jit"` (the JSON value).
    pub fn name(self) -> &'static str {
        match self {
            Evaluation::Compiled => "compiled",
            Evaluation::Interpreted => "interpreted",
            Evaluation::Jit => "jit",
        }
    }
}

/// A grasp state, in the units of `docs/model-format.md`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct State {
    /// Object pose: planar (x, y, θ); spatial (x, y, z, ω_x, ω_y, ω_z), the rotation
    /// coordinates ω about the axes of {A} relative to `rotation` (0 at every answer).
    pub u: Vec<f64>,
    /// Contact forces.
    pub f: Vec<f64>,
    /// Joint torques.
    pub tau: Vec<f64>,
    /// Joint displacements relative to q0.
    pub q: Vec<f64>,
    /// Synergy forces.
    pub eta: Vec<f64>,
    /// External generalized force on the object.
    pub w: Vec<f64>,
    /// Joint stiffness.
    pub kq: Vec<f64>,
    /// Synergy references relative to q0.
    pub sigma: Vec<f64>,
    /// Spatial models: the reference orientation R_ref of the object frame {B} in {A}
    /// (3 rows of 3); the object's orientation is R(ω) R_ref, which is `rotation` itself
    /// at every answer (ω = 0). Absent for planar models; in a state file read by
    /// `eval`, optional (default: the model's start orientation).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rotation: Option<Vec<Vec<f64>>>,
    /// Models with unilateral contacts: the active set, whether each unilateral contact
    /// (file order) is closed. Absent for models without; in a state file read by
    /// `eval`, optional (default: the model's start, closed where a contact touches).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub closed: Option<Vec<bool>>,
    /// Models with soft synergies (`[synergy] stiffness`): the actual synergies
    /// z = σ − c_σ ⊙ η, rad, which the joint references follow (σ is then the commanded
    /// reference). Absent for rigid synergies (z = σ); ignored in a state file. (Boxed:
    /// one pointer, so a `State` stays small beside the inputs in enums.)
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sigma_actual: Option<Box<Vec<f64>>>,
}

impl State {
    /// [`State::from_phi`] of a point.
    pub fn of_point<D: nalgebra::Dim, I: nalgebra::Dim>(d: &Dims, p: &Point<D, I>) -> State
    where
        DefaultAllocator: nalgebra::allocator::Allocator<D> + nalgebra::allocator::Allocator<I>,
    {
        State::from_phi(d, &p.chart, p.phi_d.as_slice(), p.phi_i.as_slice())
    }

    /// Split φ_d and φ_i into named parts ([`Part`]'s layout), with the chart's
    /// orientation.
    pub fn from_phi(d: &Dims, chart: &Chart, phi_d: &[f64], phi_i: &[f64]) -> State {
        let part = |p: Part| match p.side() {
            Side::Dependent => phi_d[p.range(d)].to_vec(),
            Side::Independent => phi_i[p.range(d)].to_vec(),
        };
        State {
            u: part(Part::U),
            f: part(Part::F),
            tau: part(Part::Tau),
            q: part(Part::Q),
            eta: part(Part::Eta),
            w: part(Part::W),
            kq: part(Part::Kq),
            sigma: part(Part::Sigma),
            rotation: chart
                .rotation()
                .map(|r| r.iter().map(|row| row.to_vec()).collect()),
            closed: (chart.n_unilateral() > 0).then(|| {
                (0..chart.n_unilateral())
                    .map(|j| chart.is_closed(j))
                    .collect()
            }),
            sigma_actual: None,
        }
    }

    /// The state with [`State::sigma_actual`] set for the synergy compliance `c`
    /// ([`GraspModel::synergy_compliance`], n_s values; empty for rigid synergies, which
    /// leave it absent).
    pub fn with_actual_synergies(mut self, c: &[f64]) -> State {
        self.sigma_actual = (!c.is_empty() && c.len() == self.sigma.len()).then(|| {
            Box::new(
                self.sigma
                    .iter()
                    .zip(&self.eta)
                    .zip(c)
                    .map(|((s, e), c)| s - c * e)
                    .collect(),
            )
        });
        self
    }

    /// [`State::of_point`] with the actual synergies of model `m`
    /// ([`State::with_actual_synergies`]).
    pub fn of_model_point<M: GraspModel>(m: &M, p: &ModelPoint<M>) -> State
    where
        DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
    {
        State::of_point(&m.dims(), p).with_actual_synergies(m.synergy_compliance())
    }

    /// The values of part `p` (its field, whose key is [`Part::key`]).
    pub fn part(&self, p: Part) -> &[f64] {
        match p {
            Part::U => &self.u,
            Part::F => &self.f,
            Part::Tau => &self.tau,
            Part::Q => &self.q,
            Part::Eta => &self.eta,
            Part::W => &self.w,
            Part::Kq => &self.kq,
            Part::Sigma => &self.sigma,
        }
    }

    /// The chart of the state's `rotation` (the start's without one), checked: for
    /// spatial models only, 3 rows of 3 finite numbers, a rotation matrix
    /// ([`Chart::from_rotation`]: RᵀR = I within 1e-6 and det = +1). `start` is the
    /// model's start chart ([`Chart::NONE`] for a model without a rotation chart). Every
    /// command that takes a state checks its rotation here (`eval`, `draw`, `fk`).
    pub fn rotation_chart(&self, start: &Chart) -> Result<Chart, String> {
        Ok(match (&self.rotation, start.rotation()) {
            (None, _) => *start,
            (Some(_), None) => {
                return Err("field `rotation` is for spatial models only".into());
            }
            (Some(rows), Some(_)) => {
                if rows.len() != 3 || rows.iter().any(|r| r.len() != 3) {
                    return Err("field `rotation` must be 3 rows of 3 numbers".into());
                }
                let mut r = [[0.0; 3]; 3];
                for (i, row) in rows.iter().enumerate() {
                    r[i].copy_from_slice(row);
                }
                Chart::from_rotation(r).map_err(|e| match e {
                    RuntimeError::NonFinite { index, .. } => {
                        format!("field `rotation[{}][{}]` is not finite", index / 3, index % 3)
                    }
                    _ => "field `rotation` is not a rotation matrix (need RᵀR = I within 1e-6 and det = +1)".into(),
                })?
                .with_unilateral_of(start)
            }
        })
    }

    /// Join into φ_d, φ_i and the chart, checking every size, that every value is
    /// finite and that `rotation` is a rotation matrix. `start` is the model's start
    /// chart: the default orientation, and [`Chart::NONE`] for a model without a chart
    /// (which then rejects `rotation`).
    pub fn to_phi(&self, d: &Dims, start: &Chart) -> Result<(Vec<f64>, Vec<f64>, Chart), String> {
        let chart = self.rotation_chart(start)?;
        let mut chart = chart;
        if let Some(closed) = &self.closed {
            let n = start.n_unilateral();
            if n == 0 {
                return Err("field `closed` is for models with unilateral contacts only".into());
            }
            if closed.len() != n {
                return Err(format!(
                    "field `closed` has {} values, expected {n} (one per unilateral contact)",
                    closed.len()
                ));
            }
            for (j, &c) in closed.iter().enumerate() {
                chart.set_closed(j, c);
            }
        }
        let mut phi_d = Vec::with_capacity(d.n_d());
        let mut phi_i = Vec::with_capacity(d.n_i());
        for p in Part::ALL {
            let (name, v, n) = (p.key(), self.part(p), p.len(d));
            if v.len() != n {
                return Err(format!(
                    "field `{name}` has {} values, expected {n}",
                    v.len()
                ));
            }
            if let Some(i) = v.iter().position(|x| !x.is_finite()) {
                return Err(format!("field `{name}[{i}]` is not finite"));
            }
            if p == Part::Kq
                && let Some(i) = v.iter().position(|&x| x <= 0.0)
            {
                return Err(format!(
                    "field `{name}[{i}]` = {}: joint stiffness must be positive (a non-positive stiffness is no spring)",
                    Num(v[i])
                ));
            }
            match p.side() {
                Side::Dependent => phi_d.extend_from_slice(v),
                Side::Independent => phi_i.extend_from_slice(v),
            }
        }
        Ok((phi_d, phi_i, chart))
    }
}

/// Nested rows of a matrix.
pub fn rows(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows())
        .map(|r| m.row(r).iter().copied().collect())
        .collect()
}

/// One contact's force and its physical conditions (docs/design.md, "Physical validity").
#[derive(Debug, Clone, Serialize)]
pub struct ContactReport {
    /// The contact's name.
    pub name: String,
    /// `hard`, `soft` or `complete`.
    #[serde(rename = "type")]
    pub kind: &'static str,
    /// f_n = nᵀ f, N, along the inward normal n: positive when the hand pushes.
    pub normal_force: f64,
    /// |f_t|, N.
    pub tangential_force: f64,
    /// Soft contacts: the moment about the normal, N·mm.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub normal_moment: Option<f64>,
    /// μ, when the model declares it.
    pub friction_coefficient: Option<f64>,
    /// |f_t| / (μ f_n) (soft contacts with μ_t: also |m_n| / (μ_t f_n)); null without μ
    /// or when the contact does not push (f_n ≤ 0).
    pub friction_usage: Option<f64>,
    /// The smallest admissible normal force, N.
    pub min_normal_force: f64,
    /// f_n ≥ min_normal_force (within 1e-9 N); bonded (complete) contacts: true.
    pub pushing: bool,
    /// Inside the friction cone (within 1e-9 N); true when no μ is declared.
    pub in_cone: bool,
    /// Declared `unilateral = true`: it carries force only while closed. An open one
    /// carries none, so it is neither pulling nor slipping (`pushing` and `in_cone`
    /// true).
    pub unilateral: bool,
    /// Unilateral contacts: closed (carrying f = K_c (p_oh − g n̂)) or open.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub closed: Option<bool>,
    /// Unilateral contacts: the initial gap g along the normal, mm.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gap: Option<f64>,
    /// Unilateral contacts: the penetration δ = nᵀ p_oh,lin − g, mm (≤ 0 open, the
    /// spring's compression when closed).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub penetration: Option<f64>,
    /// Unilateral contacts: within 1e-6 N of switching (closed with f_n ≤ 1e-6 N, or
    /// open with k_n δ ≥ −1e-6 N): C_g, the tangent of this branch, is one-sided here.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub near_switch: Option<bool>,
}

/// Whether a state is a physical grasp: per-contact forces, stability, validity. The
/// default is the empty report of an unchecked state (not valid).
#[derive(Debug, Clone, Default, Serialize)]
pub struct Physics {
    /// Every contact, in model order.
    pub contacts: Vec<ContactReport>,
    /// A strict local minimum of the potential energy in (u, q) at fixed k_q, σ, w.
    pub stable: bool,
    /// Smallest eigenvalue of D H D, N·mm (H the energy Hessian, D the variable scales).
    pub min_stiffness_eigenvalue: f64,
    /// The state is an equilibrium: E = 0 within the equilibrium solve's own acceptance
    /// (`graspc_runtime::equilibrium_check` with the default inner options, ‖W_e^{1/2}
    /// E‖_∞ ≤ 1e-11 or its rounding-level criterion, unilateral contacts consistent with
    /// their branch). Always true for a solved answer; a state given by hand (`eval`,
    /// `draw --state`) that is not one is reported so and is not a valid grasp.
    pub equilibrium: bool,
    /// An equilibrium, stable, every contact pushing with f_n ≥ min_normal_force, and
    /// inside its cone where μ is given.
    pub valid: bool,
    /// One sentence per violated condition, naming the contact.
    pub warnings: Vec<String>,
    /// Some unilateral contact is near its switch (`near_switch`): C_g is one-sided, the
    /// tangent of the active set found, valid on its side of the switch only.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub compliance_one_sided: bool,
    /// One sentence per unilateral contact near its switch.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub notes: Vec<String>,
}

/// The physical checks at a state: the runtime's verdict ([`graspc_runtime::validity`]:
/// an equilibrium, every contact holding, stable) with a report per contact and one
/// sentence per violated condition. A state given by hand that is not an equilibrium is
/// reported so (the first warning names the residual) and is not a valid grasp.
pub fn physics<M: GraspModel>(m: &M, point: &ModelPoint<M>) -> Result<Physics, RuntimeError>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let d = m.dims();
    let f = &point.phi_d.as_slice()[Part::F.range(&d)];
    let mut contacts = Vec::new();
    let mut warnings = Vec::new();
    let mut notes = Vec::new();
    let mut uni = vec![graspc_runtime::UnilateralState::default(); m.n_unilateral()];
    graspc_runtime::unilateral_states(m, point, &mut uni)?;
    // the verdict is the runtime's; this adds the reports and the sentences
    let verdict = graspc_runtime::validity(m, point)?;
    for i in 0..m.n_contacts() {
        let (Some(c), Some(v)) = (m.contact(i), graspc_runtime::contact_verdict(m, i, f, &uni))
        else {
            continue;
        };
        let (r, u) = (v.force, v.unilateral);
        if let Some(u) = &u
            && u.near_switch
        {
            notes.push(if u.closed {
                format!(
                    "unilateral contact `{}` is closed with f_n = {:.3e} N, within {:.0e} N of opening: C_g one-sided (the closed branch's tangent)",
                    c.name,
                    u.normal_force,
                    graspc_runtime::NEAR_SWITCH_FORCE
                )
            } else {
                format!(
                    "unilateral contact `{}` is open {:.3e} mm from touching, within {:.0e} N (k_n |δ|) of closing: C_g one-sided (the open branch's tangent)",
                    c.name,
                    -u.penetration,
                    graspc_runtime::NEAR_SWITCH_FORCE
                )
            });
        }
        if !r.pushing {
            warnings.push(if c.min_normal_force > 0.0 {
                format!(
                    "contact `{}` pushes with only {} N, below its min_normal_force {} N",
                    c.name,
                    Num(r.normal_force),
                    Num(c.min_normal_force)
                )
            } else {
                format!(
                    "contact `{}` pulls on the object (normal force {} N)",
                    c.name,
                    Num(r.normal_force)
                )
            });
        }
        if !r.in_cone {
            warnings.push(match r.friction_usage {
                Some(u) => format!(
                    "contact `{}` slips: its force is outside the friction cone (usage {} > 1, μ = {})",
                    c.name,
                    Num(u),
                    Num(c.friction.unwrap_or(0.0))
                ),
                None => format!(
                    "contact `{}` is outside its friction cone (it does not push)",
                    c.name
                ),
            });
        }
        contacts.push(ContactReport {
            name: c.name.to_string(),
            kind: c.kind.name(),
            normal_force: r.normal_force,
            tangential_force: r.tangential_force,
            normal_moment: r.normal_moment,
            friction_coefficient: c.friction,
            friction_usage: r.friction_usage,
            min_normal_force: c.min_normal_force,
            pushing: r.pushing,
            in_cone: r.in_cone,
            unilateral: u.is_some(),
            closed: u.map(|u| u.closed),
            gap: u.map(|u| u.gap),
            penetration: u.map(|u| u.penetration),
            near_switch: u.map(|u| u.near_switch),
        });
    }
    let st = verdict.stability;
    if !st.stable {
        warnings.push(format!(
            "the equilibrium is not stable: the energy Hessian's smallest scaled eigenvalue is {:.4e} N·mm (needs > {:.1e} of its largest, {:.4e})",
            st.min_eigenvalue,
            graspc_runtime::STABILITY_MARGIN,
            st.max_eigenvalue
        ));
    }
    let eq = verdict.equilibrium;
    if !eq.accepted {
        let opts = InnerOptions::default();
        let scaled = if eq.residual_norm > opts.tolerance {
            format!(
                "‖E‖_∞ = {} in the rows' units, ‖W_e^½ E‖_∞ = {} above the equilibrium solve's acceptance {} (per row group: {})",
                Num(eq.raw_residual_inf),
                Num(eq.residual_norm),
                Num(opts.tolerance),
                residual_groups(m, point)
            )
        } else {
            format!(
                "a unilateral contact contradicts its declared state by {} N (a closed one pulls or an open one overlaps the object; `closed` in the state)",
                Num(eq.unilateral_violation)
            )
        };
        warnings.insert(
            0,
            format!("the state is not an equilibrium: {scaled}; it is no grasp at rest"),
        );
    }
    Ok(Physics {
        contacts,
        equilibrium: eq.accepted,
        stable: st.stable,
        min_stiffness_eigenvalue: st.min_eigenvalue,
        valid: verdict.valid,
        warnings,
        compliance_one_sided: !notes.is_empty(),
        notes,
    })
}

/// Result of `compliance`: the equilibrium reached and its compliance.
#[derive(Debug, Clone, Serialize)]
pub struct SolveOutput {
    /// Model name.
    pub model: String,
    /// Which implementation ran.
    pub evaluation: Evaluation,
    /// Why the solve stopped, serialized as `converged` (whether the equilibrium solve
    /// converged) and `stop_reason` (converged, iteration_limit, stalled,
    /// active_set_cycle).
    #[serde(flatten)]
    pub stop: Stop<InnerStop>,
    /// The state.
    pub state: State,
    /// C_g (eq. 36), n_u × n_u (serialized as nested rows).
    #[serde(serialize_with = "crate::schema::rows")]
    pub compliance: DMatrix<f64>,
    /// ‖E‖_∞ at the state, in the rows' own units.
    pub equilibrium_residual: f64,
    /// ‖W_e^{1/2} E‖_∞ (rows divided by their scale).
    pub scaled_residual: f64,
    /// Inner trust-region iterations.
    pub inner_iterations: usize,
    /// Estimated reciprocal condition number of the scaled Φ_d*.
    pub rcond: f64,
    /// max |C − Cᵀ| / max |C|: symmetric at every equilibrium.
    pub asymmetry: f64,
    /// Whether the equilibrium is a physical grasp.
    #[serde(flatten)]
    pub physics: Physics,
}

/// Independent variables for `compliance`; `None` keeps the model's initial value.
#[derive(Debug, Clone, Default)]
pub struct Inputs {
    /// k_q: one value for every joint, or one per joint.
    pub kq: Option<Vec<f64>>,
    /// σ, one per synergy.
    pub sigma: Option<Vec<f64>>,
    /// w, n_u values.
    pub w: Option<Vec<f64>>,
}

/// The first joint stiffness of `kq` outside the model's box [kq_min, kq_max], as the
/// sentence that names it (`kq_start[f1_j3] = 1000 is above kq_max = 400`, `var` the name
/// the user knows the values by), or `None` when every one lies inside.
pub fn kq_outside_bounds<M: GraspModel>(m: &M, var: &str, kq: &[f64]) -> Option<String> {
    kq.iter().enumerate().find_map(|(k, &v)| {
        let (lo, hi) = (m.kq_min()[k], m.kq_max()[k]);
        let which = || format!("{var}[{}] = {}", input_name(m, Part::Kq, k), Num(v));
        if v < lo {
            Some(format!("{} is below kq_min = {}", which(), Num(lo)))
        } else if v > hi {
            Some(format!("{} is above kq_max = {}", which(), Num(hi)))
        } else {
            None
        }
    })
}

/// The user's name of φ_i entry `k` of group `group` (0 w, 1 k_q, 2 σ): the joint, synergy
/// or coordinate name (`f1_j3`), or the index when the model has no names.
pub fn input_name<M: GraspModel>(m: &M, part: Part, k: usize) -> String {
    let n = m.variable_name(part.phi_index(&m.dims(), k));
    part.variable_label(n)
        .map_or_else(|| Label::Index(k).to_string(), str::to_string)
}

fn check_values(
    option: &str,
    v: &[f64],
    n: usize,
    allow_one: bool,
    name: &dyn Fn(usize) -> String,
) -> Result<Vec<f64>, Error> {
    let var = option;
    if let Some(i) = v.iter().position(|x| !x.is_finite()) {
        let which = if allow_one && v.len() == 1 {
            var.to_string()
        } else {
            format!("{var}[{}]", name(i))
        };
        return Err(Error::Usage {
            option: option.into(),
            message: format!("{which} = {} is not finite", Num(v[i])),
        });
    }
    if allow_one && v.len() == 1 {
        return Ok(vec![v[0]; n]);
    }
    if v.len() != n {
        return Err(Error::Usage {
            option: option.into(),
            message: format!(
                "expected {n} values{}, found {}",
                if allow_one { " (or one for all)" } else { "" },
                v.len()
            ),
        });
    }
    Ok(v.to_vec())
}

/// The model's initial φ_i with the given overrides (validated: sizes, finiteness,
/// k_q > 0).
pub fn initial_phi_i<M: GraspModel>(m: &M, inputs: &Inputs) -> Result<Vec<f64>, Error> {
    initial_phi_i_as(m, inputs, "kq")
}

/// [`initial_phi_i`] with k_q given as the input `kq_option` (`kq`, `kq_start`), the
/// name messages use.
pub fn initial_phi_i_as<M: GraspModel>(
    m: &M,
    inputs: &Inputs,
    kq_option: &str,
) -> Result<Vec<f64>, Error> {
    let d = m.dims();
    let mut phi_i = vec![0.0; d.n_i()];
    phi_i[Part::Kq.range(&d)].copy_from_slice(m.kq0());
    if m.sigma0().len() == d.n_s {
        phi_i[Part::Sigma.range(&d)].copy_from_slice(m.sigma0());
    }
    if let Some(kq) = &inputs.kq {
        let kq = check_values(kq_option, kq, d.n_q, true, &|k| input_name(m, Part::Kq, k))?;
        if let Some(i) = kq.iter().position(|&k| k <= 0.0) {
            let var = kq_option;
            let which = if inputs.kq.as_ref().is_some_and(|v| v.len() == 1) {
                format!("{var} = {} (every joint)", Num(kq[i]))
            } else {
                format!("{var}[{}] = {}", input_name(m, Part::Kq, i), Num(kq[i]))
            };
            return Err(Error::Usage {
                option: kq_option.into(),
                message: format!("{which} must be positive (a joint stiffness)"),
            });
        }
        // the model's box [kq_min, kq_max] (README: a given k_q outside it is bad input,
        // exit 2, for every command, not only for the regulation that moves inside it)
        if let Some(message) = kq_outside_bounds(m, kq_option, &kq) {
            return Err(Error::Usage {
                option: kq_option.into(),
                message,
            });
        }
        phi_i[Part::Kq.range(&d)].copy_from_slice(&kq);
    }
    if let Some(s) = &inputs.sigma {
        let s = check_values("sigma", s, d.n_s, false, &|k| input_name(m, Part::Sigma, k))?;
        // the model's synergy bounds, where it declares them (the same rule as k_q)
        if let Some((lo, hi)) = m.sigma_bounds() {
            let var = if kq_option == "kq_start" {
                "sigma_start"
            } else {
                Part::Sigma.key()
            };
            for (k, &v) in s.iter().enumerate() {
                if !(v >= lo[k] && v <= hi[k]) {
                    return Err(Error::Usage {
                        option: var.into(),
                        message: format!(
                            "{var}[{}] = {} is outside [sigma_min, sigma_max] = [{}, {}]",
                            input_name(m, Part::Sigma, k),
                            Num(v),
                            Num(lo[k]),
                            Num(hi[k])
                        ),
                    });
                }
            }
        }
        phi_i[Part::Sigma.range(&d)].copy_from_slice(&s);
    }
    if let Some(w) = &inputs.w {
        let w = check_values("w", w, d.n_u, false, &|k| input_name(m, Part::W, k))?;
        phi_i[Part::W.range(&d)].copy_from_slice(&w);
    }
    Ok(phi_i)
}

/// Turn a solver error into the facade's error, naming variables and the point.
pub fn named<M: GraspModel>(
    m: &M,
    e: RuntimeError,
    chart: &Chart,
    phi_d: &[f64],
    phi_i: &[f64],
) -> Error {
    let d = m.dims();
    let name = |i: usize| -> String {
        let n = m.variable_name(i);
        if n.is_empty() {
            format!("φ[{i}]")
        } else {
            n.to_string()
        }
    };
    let row = |r: usize| -> String {
        let (g, k) = RowGroup::of_row(&d, r).unwrap_or((RowGroup::Wrench, r));
        format!("row {r} ({} [{k}])", g.name())
    };
    match e {
        RuntimeError::Singular { rcond, variables } => Error::Singular {
            rcond,
            variables: variables.as_slice().iter().map(|&i| name(i)).collect(),
        },
        RuntimeError::NonFinite { what, index } => {
            let n_d = d.n_d();
            let entry = match what {
                "residual" => row(index),
                "jacobian_d" => format!("{}, ∂/∂{}", row(index % n_d), name(index / n_d)),
                "jacobian_i" => format!("{}, ∂/∂{}", row(index % n_d), name(n_d + index / n_d)),
                "phi_d" => name(index),
                "phi_i" => name(n_d + index),
                _ => format!("{index}"),
            };
            let st = State::from_phi(&d, chart, phi_d, phi_i);
            Error::NonFinite {
                what: what.to_string(),
                entry,
                state: format!(
                    "u = {}, q = {}, kq = {}, sigma = {}",
                    Nums(&st.u),
                    Nums(&st.q),
                    Nums(&st.kq),
                    Nums(&st.sigma)
                ),
            }
        }
        RuntimeError::OutOfBounds {
            index,
            value,
            lower,
            upper,
        } => Error::Usage {
            option: "start".into(),
            message: format!(
                "{} = {} is outside its bounds [{}, {}]",
                name(d.n_d() + index),
                Num(value),
                Num(lower),
                Num(upper)
            ),
        },
        RuntimeError::InvalidTarget { what, index } => Error::Usage {
            option: "target".into(),
            message: format!("{what} (entry {index})"),
        },
        other => Error::Numerical(other),
    }
}

/// ‖E‖_∞ per row group at `point`, for messages.
pub fn residual_groups<M: GraspModel>(m: &M, point: &ModelPoint<M>) -> String
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let d = m.dims();
    let mut r = OVector::<f64, M::D>::zeros_generic(m.dim_d(), nalgebra::U1);
    m.residual(&point.chart, &point.phi_d, &point.phi_i, &mut r);
    RowGroup::ALL
        .into_iter()
        .map(|g| {
            let v = r.as_slice()[g.range(&d)]
                .iter()
                .fold(0.0_f64, |a, x| a.max(x.abs()));
            format!("{} {:.3e}", g.name(), v)
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// C_g at a solved state, with the condition estimate.
pub fn compliance_at<M: GraspModel>(
    m: &M,
    point: &ModelPoint<M>,
) -> Result<(DMatrix<f64>, f64), RuntimeError>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let t = graspc_runtime::tangent(m, point)?;
    let c = graspc_runtime::compliance(m, &t);
    let n = m.dims().n_u;
    Ok((DMatrix::from_fn(n, n, |r, k| c[(r, k)]), t.rcond))
}

/// max |C − Cᵀ| / max |C|.
pub fn asymmetry(c: &DMatrix<f64>) -> f64 {
    let scale = c.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
    let d = (c - c.transpose())
        .iter()
        .fold(0.0_f64, |a, x| a.max(x.abs()));
    if scale > 0.0 { d / scale } else { 0.0 }
}

/// Solve the equilibrium from the model's initial state for the given independent
/// variables and compute C_g (the `compliance` command).
pub fn compliance<M: GraspModel>(
    m: &M,
    evaluation: Evaluation,
    inputs: &Inputs,
) -> Result<SolveOutput, Error>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    compliance_from(m, evaluation, inputs, None)
}

/// [`compliance`] with the equilibrium solve started from `start` (φ_d of a
/// neighbouring solution, for continuation along a branch) instead of the model's
/// initial state.
pub fn compliance_from<M: GraspModel>(
    m: &M,
    evaluation: Evaluation,
    inputs: &Inputs,
    start: Option<(&[f64], Chart)>,
) -> Result<SolveOutput, Error>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let d = m.dims();
    let phi_i_v = initial_phi_i(m, inputs)?;
    let mut phi_d = OVector::<f64, M::D>::zeros_generic(m.dim_d(), nalgebra::U1);
    let mut chart = Chart::initial(m);
    match start {
        Some((s, c)) if s.len() == d.n_d() => {
            phi_d.as_mut_slice().copy_from_slice(s);
            chart = c;
        }
        _ => m.initial_phi_d(&mut phi_d),
    }
    let phi_i = OVector::<f64, M::I>::from_column_slice_generic(m.dim_i(), nalgebra::U1, &phi_i_v);
    let mut point = Point::new(chart, phi_d, phi_i);
    let rep = graspc_runtime::solve_equilibrium(m, &mut point, &InnerOptions::default());
    let at = |e| {
        named(
            m,
            e,
            &point.chart,
            point.phi_d.as_slice(),
            point.phi_i.as_slice(),
        )
    };
    let rep = rep.map_err(at)?;
    if !rep.converged() {
        return Err(Error::NoEquilibrium {
            reason: rep.stop.name().to_string(),
            detail: crate::stop::inner_stop_detail(rep.stop),
            groups: residual_groups(m, &point),
            best: Some(Box::new(State::of_model_point(m, &point))),
        });
    }
    let (c, rcond) = compliance_at(m, &point).map_err(at)?;
    let physics = physics(m, &point).map_err(at)?;
    Ok(SolveOutput {
        physics,
        model: m.name().to_string(),
        evaluation,
        stop: Stop(rep.stop),
        state: State::of_model_point(m, &point),
        asymmetry: asymmetry(&c),
        compliance: c,
        equilibrium_residual: rep.raw_residual_inf,
        scaled_residual: rep.residual_norm,
        inner_iterations: rep.iterations,
        rcond,
    })
}

/// Result of `eval`.
#[derive(Debug, Clone, Serialize)]
pub struct EvalOutput {
    /// Model name.
    pub model: String,
    /// Which implementation ran.
    pub evaluation: Evaluation,
    /// E(φ), rows in docs/design.md's order.
    pub residual: Vec<f64>,
    /// Φ_d* (serialized as dense rows).
    #[serde(serialize_with = "crate::schema::rows")]
    pub phi_d: DMatrix<f64>,
    /// Φ_i* (serialized as dense rows).
    #[serde(serialize_with = "crate::schema::rows")]
    pub phi_i: DMatrix<f64>,
    /// The named blocks (eq. 29 and docs/design.md): `grasp_matrix` ᵛG,
    /// `hand_jacobian` J, `u_g`, `q_g`, `u_j`, `q_j`, `d_kq` (serialized as nested rows).
    #[serde(serialize_with = "crate::schema::rows_map")]
    pub blocks: std::collections::BTreeMap<String, DMatrix<f64>>,
    /// C_g = −(Φ_d*⁻¹ Φ_i*)[u, w] at this state (meaningful at an equilibrium).
    #[serde(serialize_with = "crate::schema::rows")]
    pub compliance: DMatrix<f64>,
    /// Estimated reciprocal condition number of the scaled Φ_d*.
    pub rcond: f64,
    /// ‖E‖_∞.
    pub equilibrium_residual: f64,
    /// Whether the state is an equilibrium and a physical grasp ([`physics`]).
    #[serde(flatten)]
    pub physics: Physics,
}

/// The named blocks as the sub-blocks of Φ* they are (signs from E's rows, eq. 17):
/// ᵛG = ∂E₁/∂f, J = −(∂E₂/∂f)ᵀ, U_g = ∂E₁/∂u, Q_g = ∂E₁/∂q, U_j = −∂E₂/∂u,
/// Q_j = −∂E₂/∂q, D_kq = −∂E₄/∂k_q.
pub fn named_blocks(
    d: &Dims,
    jd: &DMatrix<f64>,
    ji: &DMatrix<f64>,
) -> std::collections::BTreeMap<String, DMatrix<f64>> {
    let (u, f, q) = (Part::U.offset(d), Part::F.offset(d), Part::Q.offset(d));
    let (r1, r2) = (RowGroup::Wrench.offset(d), RowGroup::Torque.offset(d));
    let (r4, k) = (RowGroup::Impedance.offset(d), Part::Kq.offset(d));
    let sub =
        |m: &DMatrix<f64>, r: usize, nr: usize, c: usize, nc: usize, sign: f64| -> DMatrix<f64> {
            m.view((r, c), (nr, nc)).map(|x| sign * x)
        };
    let mut b = std::collections::BTreeMap::new();
    b.insert("grasp_matrix".into(), sub(jd, r1, d.n_u, f, d.n_c, 1.0));
    b.insert(
        "hand_jacobian".into(),
        sub(jd, r2, d.n_q, f, d.n_c, -1.0).transpose(),
    );
    b.insert("u_g".into(), sub(jd, r1, d.n_u, u, d.n_u, 1.0));
    b.insert("q_g".into(), sub(jd, r1, d.n_u, q, d.n_q, 1.0));
    b.insert("u_j".into(), sub(jd, r2, d.n_q, u, d.n_u, -1.0));
    b.insert("q_j".into(), sub(jd, r2, d.n_q, q, d.n_q, -1.0));
    b.insert("d_kq".into(), sub(ji, r4, d.n_q, k, d.n_q, -1.0));
    b
}

/// Read a state file (JSON with the fields of [`State`]).
pub fn read_state(file: &Path) -> Result<State, Error> {
    // bounded, regular files only, no duplicate keys
    state_from_value(crate::input::read_json(file)?, file)
}

/// Parse a state given as JSON text (`label` names it in messages) by the rules of
/// [`read_state`]: no duplicate keys, a bare state or an answer with a `state` member
/// (`compliance`, `regulate`), unknown fields named.
pub fn parse_state(text: &str, label: &Path) -> Result<State, Error> {
    state_from_value(crate::input::parse_json(text, label)?, label)
}

/// A state for the commands that use only its pose (`fk`): [`state_from_value`], with the
/// fields a pose does not need (`f`, `tau`, `eta`, `w`, `kq`, `sigma`) optional — a state
/// of `u` and `q` alone (and `rotation`) is one. Unknown fields are still named.
pub fn pose_state_from_value(v: serde_json::Value, file: &Path) -> Result<State, Error> {
    let mut v = match v.get("state") {
        Some(s) => s.clone(),
        None => v,
    };
    if let Some(o) = v.as_object_mut() {
        for k in ["f", "tau", "eta", "w", "kq", "sigma"] {
            o.entry(k)
                .or_insert_with(|| serde_json::Value::Array(Vec::new()));
        }
    }
    state_from_value(v, file)
}

/// A state from a JSON value (`label` names it in messages) by the rules of
/// [`read_state`]: a bare state or an answer with a `state` member, unknown fields
/// named. The Python `Model.eval` and `Model.fk` use it on the dict they are given.
pub fn state_from_value(v: serde_json::Value, file: &Path) -> Result<State, Error> {
    // accept a bare state or a solve output with a `state` field
    let v = match v.get("state") {
        Some(s) => s.clone(),
        None => v,
    };
    serde_json::from_value(v).map_err(|e| Error::InputFile {
        file: file.to_path_buf(),
        message: format!("not a state: {e}"),
    })
}

/// Evaluate E, Φ* and C_g at a state (the `eval` command), no solve.
pub fn eval<M: GraspModel>(
    m: &M,
    evaluation: Evaluation,
    state: &State,
    file: &Path,
) -> Result<EvalOutput, Error>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let d = m.dims();
    let (pd, pi, chart) =
        state
            .to_phi(&d, &Chart::initial(m))
            .map_err(|message| Error::InputFile {
                file: file.to_path_buf(),
                message,
            })?;
    let point =
        Point::from_slices(m, chart, &pd, &pi).map_err(|e| named(m, e, &chart, &pd, &pi))?;
    let (dim_d, dim_i) = (m.dim_d(), m.dim_i());
    let mut r = OVector::<f64, M::D>::zeros_generic(dim_d, nalgebra::U1);
    m.residual(&point.chart, &point.phi_d, &point.phi_i, &mut r);
    let mut jd = OMatrix::<f64, M::D, M::D>::zeros_generic(dim_d, dim_d);
    let mut ji = OMatrix::<f64, M::D, M::I>::zeros_generic(dim_d, dim_i);
    m.jacobians(&point.chart, &point.phi_d, &point.phi_i, &mut jd, &mut ji);
    for (what, v) in [
        ("residual", r.as_slice()),
        ("phi_d", jd.as_slice()),
        ("phi_i", ji.as_slice()),
    ] {
        if let Some(index) = v.iter().position(|x| !x.is_finite()) {
            return Err(named(
                m,
                RuntimeError::NonFinite { what, index },
                &chart,
                &pd,
                &pi,
            ));
        }
    }
    let (c, rcond) = compliance_at(m, &point).map_err(|e| named(m, e, &chart, &pd, &pi))?;
    let physics = physics(m, &point).map_err(|e| named(m, e, &chart, &pd, &pi))?;
    let r = r.as_slice().to_vec();
    let jd = DMatrix::from_column_slice(d.n_d(), d.n_d(), jd.as_slice());
    let ji = DMatrix::from_column_slice(d.n_d(), d.n_i(), ji.as_slice());
    let blocks = named_blocks(&d, &jd, &ji);
    Ok(EvalOutput {
        physics,
        blocks,
        model: m.name().to_string(),
        evaluation,
        equilibrium_residual: r.iter().fold(0.0_f64, |a, x| a.max(x.abs())),
        residual: r,
        phi_d: jd,
        phi_i: ji,
        compliance: c,
        rcond,
    })
}

/// A model given on the command line: a directory or a compiled-in name.
#[derive(Debug, Clone)]
pub struct ModelSpec {
    /// The model's name.
    pub name: String,
    /// Its directory, when one exists.
    pub dir: Option<PathBuf>,
}

impl ModelSpec {
    /// Resolve `arg`, the one model resolver of the library: a directory containing
    /// `model.toml`; else a compiled-in model's name (its code is trusted, `dir` is
    /// `None`); else the name of a shipped model directory `models/<arg>` that is not
    /// compiled in (interpreted).
    pub fn resolve(arg: &str) -> Result<ModelSpec, Error> {
        let p = Path::new(arg);
        if p.join("model.toml").is_file() {
            let name = p
                .canonicalize()
                .ok()
                .and_then(|c| c.file_name().and_then(|n| n.to_str()).map(str::to_string))
                .unwrap_or_else(|| arg.to_string());
            return Ok(ModelSpec {
                name,
                dir: Some(p.to_path_buf()),
            });
        }
        if crate::compiled::MODELS.contains(&arg) {
            return Ok(ModelSpec {
                name: arg.to_string(),
                dir: None,
            });
        }
        let shipped = Path::new("models").join(arg);
        if !arg.is_empty() && shipped.join("model.toml").is_file() {
            return Ok(ModelSpec {
                name: arg.to_string(),
                dir: Some(shipped),
            });
        }
        Err(Error::unknown_model(arg))
    }

    /// The directory holding the model's files (for the commands that read the URDF or
    /// `model.toml` themselves): its own; for a compiled-in model the shipped
    /// `models/<name>` under the working directory, else the one it was built from.
    pub fn files(&self) -> Option<PathBuf> {
        if let Some(d) = &self.dir {
            return Some(d.clone());
        }
        let shipped = Path::new("models").join(&self.name);
        if shipped.join("model.toml").is_file() {
            return Some(shipped);
        }
        // a compiled-in model's own directory, where this library was built from
        let built = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("..")
            .join("models")
            .join(&self.name);
        built.join("model.toml").is_file().then_some(built)
    }

    /// Whether the compiled-in code is the code this model would generate now (a
    /// directory whose files changed since the build runs in the interpreter). Compares
    /// the content hash of the directory's inputs with the one embedded at build time,
    /// so a directory answers as fast as the compiled-in name.
    pub fn compiled_is_current(&self) -> Result<bool, Error> {
        let Some(built) = crate::compiled::INPUT_HASHES
            .iter()
            .find(|(n, _)| *n == self.name)
            .map(|(_, h)| *h)
        else {
            return Ok(false);
        };
        match &self.dir {
            None => Ok(true),
            Some(dir) => Ok(graspc_codegen::input_hash(dir) == built),
        }
    }
}

/// Something to run on a model, whatever its implementation.
pub trait Job {
    /// The result.
    type Output;
    /// Run on model `m`.
    fn run<M: GraspModel>(self, m: &M, evaluation: Evaluation) -> Self::Output
    where
        DefaultAllocator: ModelAllocator<M::D, M::I, M::U>;
}

/// Run `job` on the model named by `arg`: the compiled code when it is current, the
/// interpreter otherwise. The model's load warnings are dropped: see
/// [`with_model_warned`].
pub fn with_model<J: Job>(arg: &str, job: J) -> Result<J::Output, Error> {
    with_model_warned(arg, job, &mut |_| {})
}

/// [`with_model`], calling `warn` with each of the model's load warnings (a model read
/// from its directory; a compiled-in model's were the build's) before the job runs.
pub fn with_model_warned<J: Job>(
    arg: &str,
    job: J,
    warn: &mut dyn FnMut(&str),
) -> Result<J::Output, Error> {
    with_model_started(arg, false, job, warn)
}

/// [`with_model_warned`], started at the model's operating state (`[operating] sigma`,
/// reached by continuation: [`crate::operating`]) unless `from_unloaded`.
fn with_model_started<J: Job>(
    arg: &str,
    from_unloaded: bool,
    job: J,
    warn: &mut dyn FnMut(&str),
) -> Result<J::Output, Error> {
    let spec = ModelSpec::resolve(arg)?;
    if spec.compiled_is_current()? {
        // the compiled code keeps the unloaded start; the operating state is the files'
        let operating = match (from_unloaded, spec.files()) {
            (false, Some(dir)) => graspc_codegen::model::load(&dir)?.operating_sigma,
            _ => None,
        };
        let name = spec.name.as_str();
        let out: Option<Result<J::Output, Error>> = with_compiled_model!(name, |m| {
            crate::operating::run_at(&m, operating.as_deref(), Evaluation::Compiled, job)
        });
        if let Some(o) = out {
            return o;
        }
        return Err(Error::unknown_model(spec.name.clone()));
    }
    let Some(dir) = spec.dir else {
        return Err(Error::unknown_model(spec.name));
    };
    let m = crate::InterpretedModel::load(&dir)?;
    for w in &m.interpreted().system.model.warnings {
        warn(w);
    }
    let m = m.fastest(warn);
    let operating = (!from_unloaded)
        .then(|| m.interpreted().system.model.operating_sigma.clone())
        .flatten();
    crate::operating::run_at(&m, operating.as_deref(), m.evaluation(), job)
}

/// [`with_model_warned`] with the joints `lock` locked (infinite stiffness, q equal to
/// its reference; the CLI's `--lock`) in addition to those the model file locks: see
/// [`with_model_options`]. An unknown joint name is an error listing the model's joints.
pub fn with_model_locked<J: Job>(
    arg: &str,
    lock: &[String],
    job: J,
    warn: &mut dyn FnMut(&str),
) -> Result<J::Output, Error> {
    with_model_options(
        arg,
        &graspc_codegen::LoadOptions::new().with_lock(lock),
        job,
        warn,
    )
}

/// [`with_model_warned`] with the load options `opts` (joints to lock, a unit mismatch
/// accepted). With the default options it is [`with_model_warned`]; otherwise the
/// model's files ([`ModelSpec::files`]) are read with them and the job runs in the
/// interpreter, unless the compiled-in code is current and answers the same (it locks
/// exactly these joints; a compiled-in model passed the unit check when it was built).
pub fn with_model_options<J: Job>(
    arg: &str,
    opts: &graspc_codegen::LoadOptions,
    job: J,
    warn: &mut dyn FnMut(&str),
) -> Result<J::Output, Error> {
    let plain = opts.clone().with_from_unloaded(false);
    if plain.is_default() {
        return with_model_started(arg, opts.from_unloaded, job, warn);
    }
    let spec = ModelSpec::resolve(arg)?;
    let dir = files_for_options(&spec, opts)?;
    if compiled_answers(&spec, &dir, opts)? {
        return with_model_started(arg, opts.from_unloaded, job, warn);
    }
    let sys = graspc_codegen::build_system_with(&dir, opts)?;
    for w in &sys.model.warnings {
        warn(w);
    }
    let operating = (!opts.from_unloaded)
        .then(|| sys.model.operating_sigma.clone())
        .flatten();
    let m = crate::InterpretedModel::from_interpreted(graspc_codegen::Interpreted::new(sys))
        .fastest(warn);
    crate::operating::run_at(&m, operating.as_deref(), m.evaluation(), job)
}

/// The directory of `spec`'s files, needed to load it with the options `opts` (a usage
/// error naming the option when a compiled-in model's files are not found).
pub(crate) fn files_for_options(
    spec: &ModelSpec,
    opts: &graspc_codegen::LoadOptions,
) -> Result<PathBuf, Error> {
    spec.files().ok_or_else(|| Error::Usage {
        option: if opts.lock.is_empty() {
            "allow-units".into()
        } else {
            "lock".into()
        },
        message: format!(
            "the files of the compiled-in model `{}` are not found (run from the repository, or give the model's directory)",
            spec.name
        ),
    })
}

/// Whether the compiled-in code of `spec` answers as its files in `dir` read with
/// `opts` would: it is current, and the options lock no joint the file does not.
pub(crate) fn compiled_answers(
    spec: &ModelSpec,
    dir: &Path,
    opts: &graspc_codegen::LoadOptions,
) -> Result<bool, Error> {
    if !spec.compiled_is_current()? {
        return Ok(false);
    }
    // current compiled code was built from these files with the default options, so
    // they passed the unit check; only a lock can change the answer
    if opts.lock.is_empty() {
        return Ok(true);
    }
    let plain = graspc_codegen::model::load(dir)?;
    let mut locked = plain.clone();
    locked.lock(&opts.lock)?;
    Ok(locked.locked == plain.locked)
}

/// `compliance` as a [`Job`].
pub struct ComplianceJob(pub Inputs);
impl Job for ComplianceJob {
    type Output = Result<(SolveOutput, Vec<String>), Error>;
    fn run<M: GraspModel>(self, m: &M, ev: Evaluation) -> Self::Output
    where
        nalgebra::DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
    {
        Ok((compliance(m, ev, &self.0)?, u_labels(m)))
    }
}

/// `eval` as a [`Job`].
pub struct EvalJob(pub State, pub PathBuf);
impl Job for EvalJob {
    type Output = Result<EvalOutput, Error>;
    fn run<M: GraspModel>(self, m: &M, ev: Evaluation) -> Self::Output
    where
        nalgebra::DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
    {
        eval(m, ev, &self.0, &self.1)
    }
}

/// Labels of the object coordinates (planar or spatial).
pub fn u_labels<M: GraspModel>(m: &M) -> Vec<String> {
    let n = m.dims().n_u;
    let names: &[&str] = if n == 3 {
        &graspc_runtime::layout::U_SYMBOLS_PLANAR
    } else {
        // rotations about the axes of {A} (the chart is re-centred at every answer)
        &graspc_runtime::layout::U_LABELS_SPATIAL
    };
    names.iter().map(|s| s.to_string()).collect()
}
