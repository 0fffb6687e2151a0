//! MJCF export (`graspc export mjcf`, `Model.export_mjcf`): a MuJoCo model of the hand,
//! the object and the grasp at a state, for the paper's dynamic check (docs/mujoco.md).
//!
//! The writer is a pure function of the model, a state and typed [`Options`]: it reads
//! the URDF (the same bounded reader as the model's load) and the frames of
//! [`crate::fk::forward`], and returns the XML text. Units are MuJoCo's SI (m, kg, N):
//! graspc's mm, N·mm, N/mm and N·mm/rad are converted here, once.
//!
//! The construction, whose static equilibrium is graspc's (docs/mujoco.md):
//! - every URDF link below the root link whose joint moves is a body with one joint
//!   (fixed joints, and movable joints that are neither actuated nor mimic, are merged
//!   into the parent body: graspc holds the latter at 0); the joint's `ref` is its value at
//!   the state, so MuJoCo's `qpos0` is the exported state;
//! - actuated joints are driven by position actuators, kp = k_q, whose control is the
//!   synergy reference q_r = q0 + S σ (absolute, as qpos is); mimic joints follow their
//!   leader through a joint equality;
//! - `springs`: each contact is a body on the object at {O}, on slide joints along {O}'s
//!   axes whose stiffnesses are the contact's, joined to the hand's {H} by a `connect`
//!   equality between two sites; the rotational strain ρ of soft and complete contacts
//!   is measured by hand points {H} + ℓ e_j followed on free slides, and sprung by fixed
//!   tendons (their energy is graspc's ½ k ρ² exactly; docs/mujoco.md);
//! - `contacts`: MuJoCo contacts between a fingertip sphere at {H} and the object's shape,
//!   with the contact's μ (complete contacts: a weld).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use graspc_codegen::Model;
use graspc_codegen::kinematics::{Pose, Rot3};
use graspc_codegen::model::{ContactType, Kind};
use graspc_codegen::shape::Shape;

use crate::errors::Error;

/// How the contacts are exported.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ContactMode {
    /// Each contact as graspc's spring (slides and hinges with the contact's stiffness,
    /// joined to the hand by an equality constraint); collisions off. MuJoCo's static
    /// equilibrium is graspc's up to the softness of the equality constraints.
    Springs,
    /// Real MuJoCo contacts between fingertip spheres and the object's shape, with the
    /// model's μ (condim 3 hard, 4 soft; a complete contact is a weld), the contact's
    /// normal stiffness through `solref`'s direct (negative) form.
    Contacts,
}

impl ContactMode {
    /// From its name (`springs`, `contacts`).
    pub fn parse(s: &str) -> Result<Self, Error> {
        match s {
            "springs" => Ok(ContactMode::Springs),
            "contacts" => Ok(ContactMode::Contacts),
            other => Err(Error::Usage {
                option: "contacts".into(),
                message: format!("unknown contact mode `{other}` (expected springs or contacts)"),
            }),
        }
    }

    /// Its name.
    pub fn as_str(self) -> &'static str {
        match self {
            ContactMode::Springs => "springs",
            ContactMode::Contacts => "contacts",
        }
    }
}

/// The export's options. Every synthesised value is one of these (docs/mujoco.md).
#[derive(Debug, Clone, PartialEq)]
pub struct Options {
    /// How the contacts are exported.
    pub contacts: ContactMode,
    /// Gravity in {A}, m/s² (default off).
    pub gravity: [f64; 3],
    /// The simulation time step, s.
    pub timestep: f64,
    /// Relaxation time β of the damping, s: every spring of stiffness k (joint k_q,
    /// contact spring) gets a damper c = β k, the object c = β-scaled (I/β), so that every
    /// mode decays within a few β or a few oscillations (docs/mujoco.md, "Damping").
    pub damping_time: f64,
    /// Radius of the synthesised fingertip spheres, mm.
    pub tip_radius: f64,
    /// Density of the object, kg/m³, for its mass and inertia from its shape.
    pub object_density: f64,
    /// Mass of every moving hand link, kg (the shipped URDFs have no inertias).
    pub link_mass: f64,
    /// Mass of every intermediate contact body (`springs`), kg.
    pub contact_body_mass: f64,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            contacts: ContactMode::Springs,
            gravity: [0.0; 3],
            timestep: 1e-4,
            damping_time: 0.01,
            tip_radius: 5.0,
            object_density: 500.0,
            link_mass: 0.02,
            contact_body_mass: 0.005,
        }
    }
}

/// The arm ℓ (mm) of the hand points {H} + ℓ e_j by which the rotational strains of soft
/// and complete contacts are measured (`springs`; docs/mujoco.md).
pub const ROTATION_ARM: f64 = 10.0;

/// Options' `solimp` of every equality constraint (the stiffest MuJoCo allows: impedance
/// d = 0.9999 at every violation). With `solref` = (2 Δt, 1) its steady-state violation
/// under a force f is about (1 − d)/d² (2 Δt)² · f / m_eff (docs/mujoco.md).
pub const EQUALITY_SOLIMP: [f64; 5] = [0.9999, 0.9999, 0.001, 0.5, 2.0];

/// The impedance d of every contact (`contacts` mode; solimp = (d, d, …): constant).
/// Any d gives the calibrated static stiffness (`solref` is set from it); 0.99 leaves the
/// constraint 1 % of regularisation, MuJoCo's default range.
pub const CONTACT_IMPEDANCE: f64 = 0.99;

/// The state to export, in graspc's units (mm, rad, N·mm/rad).
#[derive(Debug, Clone, PartialEq)]
pub struct ExportState {
    /// Object pose u.
    pub u: Vec<f64>,
    /// Its chart (R_ref row-major; empty for planar models).
    pub chart: Vec<f64>,
    /// Joint displacements relative to q0.
    pub q: Vec<f64>,
    /// Joint stiffness.
    pub kq: Vec<f64>,
    /// Synergy references σ (relative to q0).
    pub sigma: Vec<f64>,
    /// External wrench w on the object (graspc's units and convention).
    pub w: Vec<f64>,
    /// Per contact (file order): whether it carries its spring (a unilateral contact only
    /// while closed).
    pub active: Vec<bool>,
}

impl ExportState {
    /// The model's start: u0, q = 0, the model's k_q, σ = 0, w = 0, unilateral contacts
    /// closed where they touch.
    pub fn start(model: &Model) -> ExportState {
        let (u, chart) = crate::fk::start(model);
        let mut st = ExportState {
            q: vec![0.0; model.n_q()],
            kq: model.kq0.clone(),
            sigma: vec![0.0; model.n_s()],
            w: vec![0.0; model.n_u()],
            active: vec![true; model.contacts.len()],
            u,
            chart,
        };
        st.active = start_active(model, &st);
        st
    }

    /// A state file's state (a bare state or an answer with a `state` member), checked
    /// against the model: sizes, finite values, a rotation, positive k_q.
    pub fn read(model: &Model, file: &Path) -> Result<ExportState, Error> {
        let st = crate::api::read_state(file)?;
        Self::of_state(model, &st, file)
    }

    /// [`ExportState::read`] of a state already parsed (`label` names it in messages).
    pub fn of_state(
        model: &Model,
        st: &crate::api::State,
        label: &Path,
    ) -> Result<ExportState, Error> {
        let bad = |message: String| Error::InputFile {
            file: label.to_path_buf(),
            message,
        };
        for (name, v, n) in [("u", &st.u, model.n_u()), ("q", &st.q, model.n_q())] {
            if v.len() != n {
                return Err(bad(format!(
                    "field `{name}` has {} values, expected {n}",
                    v.len()
                )));
            }
            if let Some(i) = v.iter().position(|x| !x.is_finite()) {
                return Err(bad(format!("field `{name}[{i}]` is not finite")));
            }
        }
        // `rotation` checked as every state-taking command checks it (fk::state_uq)
        let (_, start_chart) = crate::fk::start(model);
        let start = match <[f64; 9]>::try_from(start_chart.as_slice()) {
            Ok(r) => graspc_runtime::Chart::from_rotation([
                [r[0], r[1], r[2]],
                [r[3], r[4], r[5]],
                [r[6], r[7], r[8]],
            ])
            .map_err(|e| bad(format!("the model's start orientation: {e}")))?,
            Err(_) => graspc_runtime::Chart::NONE,
        };
        let chart = st.rotation_chart(&start).map_err(bad)?;
        let chart = chart
            .rotation()
            .map_or_else(Vec::new, |r| r.iter().flatten().copied().collect());
        Self::from_state(model, st.u.clone(), chart, st.q.clone(), st, label)
    }

    fn from_state(
        model: &Model,
        u: Vec<f64>,
        chart: Vec<f64>,
        q: Vec<f64>,
        st: &crate::api::State,
        file: &Path,
    ) -> Result<ExportState, Error> {
        let bad = |message: String| Error::InputFile {
            file: file.to_path_buf(),
            message,
        };
        for (name, v, n) in [
            ("kq", &st.kq, model.n_q()),
            ("sigma", &st.sigma, model.n_s()),
            ("w", &st.w, model.n_u()),
        ] {
            if v.len() != n {
                return Err(bad(format!(
                    "field `{name}` has {} values, expected {n}",
                    v.len()
                )));
            }
            if let Some(i) = v.iter().position(|x| !x.is_finite()) {
                return Err(bad(format!("field `{name}[{i}]` is not finite")));
            }
        }
        if let Some(i) = st.kq.iter().position(|&k| k <= 0.0) {
            return Err(bad(format!(
                "field `kq[{i}]` = {}: joint stiffness must be positive",
                st.kq[i]
            )));
        }
        let mut out = ExportState {
            u,
            chart,
            q,
            kq: st.kq.clone(),
            sigma: st.sigma.clone(),
            w: st.w.clone(),
            active: vec![true; model.contacts.len()],
        };
        let uni: Vec<usize> = (0..model.contacts.len())
            .filter(|&i| model.contacts[i].unilateral)
            .collect();
        match &st.closed {
            Some(closed) => {
                if closed.len() != uni.len() {
                    return Err(bad(format!(
                        "field `closed` has {} values, expected {} (one per unilateral contact)",
                        closed.len(),
                        uni.len()
                    )));
                }
                for (&i, &c) in uni.iter().zip(closed) {
                    out.active[i] = c;
                }
            }
            None => out.active = start_active(model, &ExportState::start_uq(model)),
        }
        Ok(out)
    }

    fn start_uq(model: &Model) -> ExportState {
        let (u, chart) = crate::fk::start(model);
        ExportState {
            q: vec![0.0; model.n_q()],
            kq: model.kq0.clone(),
            sigma: vec![0.0; model.n_s()],
            w: vec![0.0; model.n_u()],
            active: vec![true; model.contacts.len()],
            u,
            chart,
        }
    }

    /// The synergy reference q_r = q0 + S σ (absolute), rad (mm).
    pub fn reference(&self, model: &Model) -> Vec<f64> {
        model
            .q0
            .iter()
            .zip(&model.s)
            .map(|(q0, row)| q0 + row.iter().zip(&self.sigma).map(|(s, x)| s * x).sum::<f64>())
            .collect()
    }
}

/// Whether each contact touches at the start (graspc's rule: a unilateral contact is
/// closed where its penetration δ = nᵀ p_oh,lin − g ≥ −1e-9 of the length scale).
fn start_active(model: &Model, st: &ExportState) -> Vec<bool> {
    let fk = crate::fk::forward(model, &st.q, &st.u, &st.chart);
    let frames_b = graspc_codegen::grasp::start_object_frames(model);
    let l = graspc_codegen::grasp::default_length_scale(model, &frames_b);
    model
        .contacts
        .iter()
        .zip(&fk.contacts)
        .map(|(c, f)| {
            if !c.unilateral {
                return true;
            }
            let (p, _) = strain(f);
            let n = normal_in_o(f);
            let delta = dot(n, p) - c.gap.unwrap_or(0.0);
            delta >= -1e-9 * l
        })
        .collect()
}

/// The contact's translational strain R_oᵀ (p_h − p_o) (mm) and relative rotation
/// R_oᵀ R_h at a state.
fn strain(f: &crate::fk::ContactFrames) -> ([f64; 3], Rot3) {
    let ro = Rot3(f.object_rotation);
    let rh = Rot3(f.hand_rotation);
    let d = [0, 1, 2].map(|i| f.hand_position[i] - f.object_position[i]);
    (ro.transpose().apply(d), ro.transpose().mul(&rh))
}

fn normal_in_o(f: &crate::fk::ContactFrames) -> [f64; 3] {
    Rot3(f.object_rotation).transpose().apply(f.normal)
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Export the model at a state as MJCF text.
pub fn export(model: &Model, state: &ExportState, opts: &Options) -> Result<String, Error> {
    check_options(opts)?;
    check_state(model, state)?;
    let mut w = Writer::new(model, state, opts)?;
    w.write()?;
    Ok(w.finish())
}

/// Load the model named by `arg` ([`crate::fk::load_model`]), read the state file when
/// one is given (else the model's start) and export it.
pub fn export_model(arg: &str, state: Option<&Path>, opts: &Options) -> Result<String, Error> {
    let model = crate::fk::load_model(arg)?;
    let st = match state {
        Some(f) => ExportState::read(&model, f)?,
        None => ExportState::start(&model),
    };
    export(&model, &st, opts)
}

fn check_options(o: &Options) -> Result<(), Error> {
    let usage = |option: &str, message: String| Error::Usage {
        option: option.into(),
        message,
    };
    if let Some(i) = o.gravity.iter().position(|g| !g.is_finite()) {
        return Err(usage("gravity", format!("component {i} is not finite")));
    }
    for (name, v) in [
        ("timestep", o.timestep),
        ("damping_time", o.damping_time),
        ("tip_radius", o.tip_radius),
        ("object_density", o.object_density),
        ("link_mass", o.link_mass),
        ("contact_body_mass", o.contact_body_mass),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err(usage(name, format!("{v} must be a positive number")));
        }
    }
    Ok(())
}

fn check_state(model: &Model, s: &ExportState) -> Result<(), Error> {
    let usage = |option: &str, message: String| Error::Usage {
        option: option.into(),
        message,
    };
    for (name, v, n) in [
        ("u", &s.u, model.n_u()),
        ("q", &s.q, model.n_q()),
        ("kq", &s.kq, model.n_q()),
        ("sigma", &s.sigma, model.n_s()),
        ("w", &s.w, model.n_u()),
    ] {
        if v.len() != n {
            return Err(usage(
                name,
                format!("expected {n} values, found {}", v.len()),
            ));
        }
        if let Some(i) = v.iter().position(|x| !x.is_finite()) {
            return Err(usage(name, format!("{name}[{i}] is not finite")));
        }
    }
    if s.active.len() != model.contacts.len() {
        return Err(usage(
            "closed",
            format!(
                "expected {} contact states, found {}",
                model.contacts.len(),
                s.active.len()
            ),
        ));
    }
    if let Some(i) = s.kq.iter().position(|&k| k <= 0.0) {
        return Err(usage(
            "kq",
            format!("kq[{i}] = {} must be positive", s.kq[i]),
        ));
    }
    Ok(())
}

/// A number in MJCF: shortest round-trip form (17 significant digits at most).
fn num(x: f64) -> String {
    if x == 0.0 {
        return "0".into();
    }
    format!("{x:?}")
}

fn nums(v: &[f64]) -> String {
    v.iter().map(|&x| num(x)).collect::<Vec<_>>().join(" ")
}

/// XML attribute escaping.
pub fn escape(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&apos;"),
            c if (c as u32) < 0x20 && c != '\t' => o.push(' '),
            c => o.push(c),
        }
    }
    o
}

/// Text inside an XML comment (no `--`).
fn comment_text(s: &str) -> String {
    let mut t = s.replace("--", "- -");
    if t.ends_with('-') {
        t.push(' ');
    }
    t
}

/// Unit quaternion (w, x, y, z) of a rotation matrix (rows).
pub fn quaternion(r: &Rot3) -> [f64; 4] {
    let m = r.0;
    let tr = m[0][0] + m[1][1] + m[2][2];
    let q = if tr > 0.0 {
        let s = (tr + 1.0).sqrt() * 2.0;
        [
            0.25 * s,
            (m[2][1] - m[1][2]) / s,
            (m[0][2] - m[2][0]) / s,
            (m[1][0] - m[0][1]) / s,
        ]
    } else if m[0][0] > m[1][1] && m[0][0] > m[2][2] {
        let s = (1.0 + m[0][0] - m[1][1] - m[2][2]).sqrt() * 2.0;
        [
            (m[2][1] - m[1][2]) / s,
            0.25 * s,
            (m[0][1] + m[1][0]) / s,
            (m[0][2] + m[2][0]) / s,
        ]
    } else if m[1][1] > m[2][2] {
        let s = (1.0 + m[1][1] - m[0][0] - m[2][2]).sqrt() * 2.0;
        [
            (m[0][2] - m[2][0]) / s,
            (m[0][1] + m[1][0]) / s,
            0.25 * s,
            (m[1][2] + m[2][1]) / s,
        ]
    } else {
        let s = (1.0 + m[2][2] - m[0][0] - m[1][1]).sqrt() * 2.0;
        [
            (m[1][0] - m[0][1]) / s,
            (m[0][2] + m[2][0]) / s,
            (m[1][2] + m[2][1]) / s,
            0.25 * s,
        ]
    };
    let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
    let q = q.map(|x| x / n);
    if q[0] < 0.0 { q.map(|x| -x) } else { q }
}

fn axis_angle(a: [f64; 3], th: f64) -> Rot3 {
    let (s, c) = th.sin_cos();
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

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// x = M⁻¹ b for a symmetric positive semi-definite M (Cholesky; a zero pivot, a dof
/// that carries no inertia, contributes nothing).
fn solve_spd(mm: &[Vec<f64>], b: &[f64]) -> Vec<f64> {
    let n = b.len();
    let mut l = vec![vec![0.0; n]; n];
    for i in 0..n {
        for j in 0..=i {
            let s = mm[i][j] - (0..j).map(|k| l[i][k] * l[j][k]).sum::<f64>();
            if i == j {
                l[i][i] = if s > 0.0 { s.sqrt() } else { 0.0 };
            } else if l[j][j] > 0.0 {
                l[i][j] = s / l[j][j];
            }
        }
    }
    let mut y = vec![0.0; n];
    for i in 0..n {
        let s = b[i] - (0..i).map(|k| l[i][k] * y[k]).sum::<f64>();
        y[i] = if l[i][i] > 0.0 { s / l[i][i] } else { 0.0 };
    }
    let mut x = vec![0.0; n];
    for i in (0..n).rev() {
        let s = y[i] - (i + 1..n).map(|k| l[k][i] * x[k]).sum::<f64>();
        x[i] = if l[i][i] > 0.0 { s / l[i][i] } else { 0.0 };
    }
    x
}

/// A contact's normal stiffness k_n = n̂ᵀ K_c n̂ (N/mm): the translational block of its
/// (diagonal, in {O}) stiffness along the inward normal n̂ (in {O}).
fn contact_normal_stiffness(c: &graspc_codegen::model::Contact, n: [f64; 3]) -> f64 {
    c.selection
        .iter()
        .zip(&c.stiffness)
        .filter(|(s, _)| **s < 3)
        .map(|(&s, &k)| k * n[s] * n[s])
        .sum()
}

const AXES: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// mm → m.
fn m(x: f64) -> f64 {
    x * 1e-3
}

fn pos_m(p: [f64; 3]) -> String {
    nums(&p.map(m))
}

fn unit_norm(a: [f64; 3]) -> [f64; 3] {
    let n = dot(a, a).sqrt();
    if n > 1e-12 {
        a.map(|x| x / n)
    } else {
        [1.0, 0.0, 0.0]
    }
}

/// How a URDF joint is exported.
#[derive(Debug, Clone, Copy)]
enum Role {
    /// q order index.
    Actuated(usize),
    /// Follows its leader (q order index): value = multiplier · leader + offset.
    Mimic(usize, f64, f64),
    /// Merged into its parent (fixed, or movable but neither actuated nor mimic: 0).
    Merged,
}

struct Writer<'a> {
    model: &'a Model,
    state: &'a ExportState,
    opts: &'a Options,
    robot: urdf_rs::Robot,
    fk: crate::fk::Fk,
    out: String,
    depth: usize,
    /// (joint name, qpos values) in MuJoCo's qpos order.
    qpos: Vec<(String, Vec<f64>)>,
    equality: Vec<String>,
    tendons: Vec<String>,
    /// (q index, actuator element): written in q order, the keyframe's ctrl order.
    actuators: Vec<(usize, String)>,
    assets: Vec<String>,
    notes: Vec<String>,
    limits_omitted: Vec<String>,
    meshes: usize,
    /// The MuJoCo bodies written so far (0: the world), for the contacts' effective
    /// inverse masses (`contacts` mode).
    bodies: Vec<BodyRec>,
    /// The body being written.
    cur_body: usize,
    /// (contact index, body of its fingertip geom) of the colliding contacts.
    tips: Vec<(usize, usize)>,
}

/// A MuJoCo body of the hand as written: its parent, its pose in {A} (mm), its mass
/// (kg) and isotropic inertia (kg·m², about its centre of mass at its frame origin), and
/// its joint (prismatic, axis in {A}, anchor = its frame origin).
#[derive(Debug, Clone)]
struct BodyRec {
    parent: usize,
    world: Pose,
    mass: f64,
    inertia: f64,
    joint: Option<(bool, [f64; 3])>,
}

impl<'a> Writer<'a> {
    fn new(model: &'a Model, state: &'a ExportState, opts: &'a Options) -> Result<Self, Error> {
        let robot = graspc_codegen::model::read_urdf(&model.urdf_file)?;
        for l in &robot.links {
            if l.name == "object" || l.name.starts_with("object_") || l.name.starts_with("contact_")
            {
                return Err(Error::Usage {
                    option: "MODEL".into(),
                    message: format!(
                        "URDF link `{}` collides with the export's own body names (`object`, `object_*`, `contact_*`); rename the link",
                        l.name
                    ),
                });
            }
        }
        let fk = crate::fk::forward(model, &state.q, &state.u, &state.chart);
        Ok(Writer {
            model,
            state,
            opts,
            robot,
            fk,
            out: String::new(),
            depth: 0,
            qpos: Vec::new(),
            equality: Vec::new(),
            tendons: Vec::new(),
            actuators: Vec::new(),
            assets: Vec::new(),
            notes: Vec::new(),
            limits_omitted: Vec::new(),
            meshes: 0,
            bodies: vec![BodyRec {
                parent: 0,
                world: Pose::identity_pose(),
                mass: 0.0,
                inertia: 0.0,
                joint: None,
            }],
            cur_body: 0,
            tips: Vec::new(),
        })
    }

    fn line(&mut self, s: &str) {
        for _ in 0..self.depth {
            self.out.push_str("  ");
        }
        self.out.push_str(s);
        self.out.push('\n');
    }

    /// One `<numeric>` of the `<custom>` section (inside it: two spaces of indent).
    fn numeric(&mut self, name: &str, data: &[f64]) {
        self.line(&format!(
            "  <numeric name=\"{name}\" size=\"{}\" data=\"{}\"/>",
            data.len(),
            nums(data)
        ));
    }

    fn role(&self, j: &urdf_rs::Joint) -> Role {
        use urdf_rs::JointType as T;
        if !matches!(j.joint_type, T::Revolute | T::Continuous | T::Prismatic) {
            return Role::Merged;
        }
        if let Some(k) = self.model.joints.iter().position(|n| *n == j.name) {
            return Role::Actuated(k);
        }
        if let Some(mm) = &j.mimic
            && let Some(k) = self.model.joints.iter().position(|n| *n == mm.joint)
        {
            let prismatic = matches!(j.joint_type, T::Prismatic);
            let off = mm.offset.unwrap_or(0.0) * if prismatic { self.model.urdf_unit } else { 1.0 };
            return Role::Mimic(k, mm.multiplier.unwrap_or(1.0), off);
        }
        Role::Merged
    }

    /// The absolute value (rad, mm) of an actuated joint at the state.
    fn q_abs(&self, k: usize) -> f64 {
        self.model.q0[k] + self.state.q[k]
    }

    fn write(&mut self) -> Result<(), Error> {
        let springs = self.opts.contacts == ContactMode::Springs;
        let name = escape(&self.model.name);
        self.out.push_str(&format!("<mujoco model=\"{name}\">\n"));
        self.depth = 1;
        self.line("<compiler angle=\"radian\" autolimits=\"true\"/>");
        let g = nums(&self.opts.gravity);
        if springs {
            self.line(&format!(
                "<option timestep=\"{}\" integrator=\"implicitfast\" gravity=\"{g}\">",
                num(self.opts.timestep)
            ));
            self.line("  <flag contact=\"disable\"/>");
            self.line("</option>");
        } else {
            self.line(&format!(
                "<option timestep=\"{}\" integrator=\"implicitfast\" gravity=\"{g}\" cone=\"elliptic\" impratio=\"10\"/>",
                num(self.opts.timestep)
            ));
        }
        // the body: worldbody (the root link and what is merged into it), the hand, the object
        let body_start = self.out.len();
        self.line("<worldbody>");
        self.depth += 1;
        let root = self.model.root_link.clone();
        self.link_contents(&root, &Pose::identity_pose(), true)?;
        self.object()?;
        self.depth -= 1;
        self.line("</worldbody>");
        let body = self.out.split_off(body_start);
        if !self.assets.is_empty() {
            self.line("<asset>");
            for a in self.assets.clone() {
                self.line(&format!("  {a}"));
            }
            self.line("</asset>");
        }
        self.out.push_str(&body);
        if !self.equality.is_empty() {
            self.line("<equality>");
            for e in self.equality.clone() {
                self.line(&format!("  {e}"));
            }
            self.line("</equality>");
        }
        // (a model without a shape has no object geom to touch: a note says so)
        if !self.tips.is_empty() && self.model.shape.is_some() {
            let pairs = self.contact_pairs();
            self.line("<contact>");
            for p in pairs {
                self.line(&format!("  {p}"));
            }
            self.line("</contact>");
        }
        if !self.tendons.is_empty() {
            self.line("<tendon>");
            for t in self.tendons.clone() {
                self.line(&format!("  {t}"));
            }
            self.line("</tendon>");
        }
        self.line("<actuator>");
        let mut acts = self.actuators.clone();
        acts.sort_by_key(|a| a.0);
        for (_, a) in acts {
            self.line(&format!("  {a}"));
        }
        self.line("</actuator>");
        self.custom();
        let qpos: Vec<f64> = self.qpos.iter().flat_map(|(_, v)| v.clone()).collect();
        let ctrl = self.state.reference(self.model);
        let ctrl: Vec<f64> = ctrl
            .iter()
            .enumerate()
            .map(|(k, &v)| if self.model.prismatic[k] { m(v) } else { v })
            .collect();
        self.line("<keyframe>");
        self.line(&format!(
            "  <key name=\"state\" qpos=\"{}\" ctrl=\"{}\"/>",
            nums(&qpos),
            nums(&ctrl)
        ));
        self.line("</keyframe>");
        self.depth = 0;
        self.line("</mujoco>");
        let header = self.header();
        self.out = format!("{header}{}", self.out);
        Ok(())
    }

    fn custom(&mut self) {
        let s = self.state;
        let model = self.model;
        let si_w: Vec<f64> = match model.kind {
            Kind::Planar => vec![s.w[0], s.w[1], m(s.w[2])],
            Kind::Spatial => vec![s.w[0], s.w[1], s.w[2], m(s.w[3]), m(s.w[4]), m(s.w[5])],
        };
        // the wrench as MuJoCo's xfrc_applied of `object` (force, torque; N, N·m, in {A})
        let xfrc: Vec<f64> = match model.kind {
            Kind::Planar => vec![si_w[0], si_w[1], 0.0, 0.0, 0.0, si_w[2]],
            Kind::Spatial => si_w,
        };
        self.line("<custom>");
        self.numeric("graspc_xfrc_applied", &xfrc);
        self.numeric("graspc_u", &s.u);
        self.numeric("graspc_kq", &s.kq);
        self.numeric("graspc_q0", &model.q0);
        if !s.sigma.is_empty() {
            let flat: Vec<f64> = model.s.iter().flatten().copied().collect();
            self.numeric("graspc_synergy", &flat);
            self.numeric("graspc_sigma", &s.sigma);
        }
        self.line(&format!(
            "  <text name=\"graspc_contact_mode\" data=\"{}\"/>",
            self.opts.contacts.as_str()
        ));
        self.line("</custom>");
    }

    fn header(&self) -> String {
        let model = self.model;
        let o = self.opts;
        let mut h = String::new();
        let springs = o.contacts == ContactMode::Springs;
        let _ = writeln!(h, "<!--");
        let mut t = String::new();
        let _ = writeln!(
            t,
            "  graspc export mjcf: model `{}` ({}), contacts `{}`. docs/mujoco.md explains every value.",
            model.name,
            match model.kind {
                Kind::Planar => "planar",
                Kind::Spatial => "spatial",
            },
            o.contacts.as_str()
        );
        let _ = writeln!(
            t,
            "  Units: MuJoCo's SI (m, kg, s, N, N·m, rad). graspc works in mm, N, N·mm: lengths /1000,\n  joint stiffness N·mm/rad /1000 -> N·m/rad (prismatic N/mm x1000 -> N/m), contact stiffness\n  N/mm x1000 -> N/m, rotational N·mm/rad /1000 -> N·m/rad."
        );
        let _ = writeln!(
            t,
            "  World frame = graspc's {{A}} (the root link `{}`). The object body `object` has its\n  centre of mass at {{B}}, so xfrc_applied on it is graspc's w (force in {{A}}, moment about\n  {{A}}'s axes through {{B}}); the state's w is the custom numeric `graspc_xfrc_applied`.",
            model.root_link
        );
        let _ = writeln!(
            t,
            "  State: every joint's `ref` is its value at the exported state, so qpos0 (mj_resetData)\n  is that state; the keyframe `state` holds the same qpos and ctrl = q_r = q0 + S sigma."
        );
        let _ = writeln!(
            t,
            "  Actuators: one position actuator per actuated joint, kp = k_q (SI), ctrl = q_r (absolute,\n  as qpos). Mimic joints follow their leader by a joint equality (polycoef about qpos0)."
        );
        let _ = writeln!(
            t,
            "  Synthesised (the URDF has no inertias): every moving link {} kg at its frame origin\n  (inertia of a 10 mm solid sphere); fingertip spheres of radius {} mm at {{H}}, touching\n  the surface at {{H}}; the object's mass and inertia from its shape at density {} kg/m^3.",
            num(o.link_mass),
            num(o.tip_radius),
            num(o.object_density)
        );
        let _ = writeln!(
            t,
            "  Damping (so that the simulation settles; no effect on the static equilibrium): every\n  spring of stiffness k (joint k_q, contact springs) has a damper c = beta k, beta = {} s;\n  the object's joints c = I/beta (planar slides m/beta).",
            num(o.damping_time)
        );
        if springs {
            let _ = writeln!(
                t,
                "  Contacts `springs`: each contact is a body ({} kg) on the object at {{O}} on slides along\n  {{O}}'s axes with the contact's translational stiffness, joined to {{H}} on the hand by a\n  connect equality between sites; soft and complete contacts add hand points {{H}} + l e_j\n  (l = {} mm) followed by bodies on free slides (connects), and their rotational strain\n  rho = vee(R - R^T)/2 (graspc's) as fixed tendons of those slides with the contact's\n  rotational stiffness. Equalities: solref = ({}, 1) (2 timesteps), solimp = ({}).\n  Collisions are off. A unilateral contact is a spring while closed (as exported) and\n  absent while open.",
                num(o.contact_body_mass),
                num(ROTATION_ARM),
                num(2.0 * o.timestep),
                nums(&EQUALITY_SOLIMP)
            );
        } else {
            let _ = writeln!(
                t,
                "  Contacts `contacts`: one explicit <pair> per contact between its fingertip sphere and\n  the object's geom (no other collisions), friction = the contact's mu (condim 3 hard, 4\n  soft), elliptic cones. Normal stiffness = the contact's k_n exactly at rest:\n  solref = (-k_n (1-d) A, -beta k_n (1-d) A), solimp d = {d}, A = the two bodies'\n  body_invweight0 summed (a damper c = beta k_n); solreffriction damping 1/(2 timestep)\n  limits friction creep. Complete contacts are welds as in `springs`.",
                d = num(CONTACT_IMPEDANCE)
            );
        }
        let _ = writeln!(
            t,
            "  Gravity: {} m/s^2 in {{A}}. Joint limits: a URDF limit is exported only where the\n  exported state respects it{}.",
            nums(&o.gravity),
            if self.limits_omitted.is_empty() {
                String::new()
            } else {
                format!(" (omitted for: {})", self.limits_omitted.join(", "))
            }
        );
        for n in &self.notes {
            let _ = writeln!(t, "  Note: {n}");
        }
        h.push_str(&comment_text(&t));
        let _ = writeln!(h, "-->");
        h
    }

    /// A link's sites and geoms in the body it belongs to (at `t`, the link's frame in that
    /// body), then its child joints: merged ones inline, moving ones as child bodies.
    fn link_contents(&mut self, link: &str, t: &Pose, world: bool) -> Result<(), Error> {
        // contact sites and fingertip spheres of this link
        for (i, c) in self.model.contacts.iter().enumerate() {
            if c.link != link {
                continue;
            }
            let h = t.compose(&Pose::from_xyz_rpy(c.xyz, c.rpy));
            let nm = escape(&c.name);
            self.line(&format!(
                "<site name=\"contact_{nm}_h\" pos=\"{}\" quat=\"{}\" size=\"0.001\"/>",
                pos_m(h.p),
                nums(&quaternion(&h.r))
            ));
            if self.opts.contacts == ContactMode::Springs && self.state.active[i] {
                for (j, e) in hand_points(c).iter().zip(["x", "y", "z"]) {
                    if *j {
                        let k = ["x", "y", "z"].iter().position(|x| *x == e).unwrap_or(0);
                        let mut off = [0.0; 3];
                        off[k] = ROTATION_ARM;
                        let pj = h.compose(&Pose {
                            r: Rot3::identity(),
                            p: off,
                        });
                        self.line(&format!(
                            "<site name=\"contact_{nm}_p{e}_h\" pos=\"{}\" size=\"0.001\"/>",
                            pos_m(pj.p)
                        ));
                    }
                }
            }
            // the inward normal in the link frame at the state (fixed on the link)
            let f = &self.fk.contacts[i];
            let r_al = Rot3(f.hand_rotation).mul(&Pose::from_xyz_rpy(c.xyz, c.rpy).r.transpose());
            let n_body = t.r.apply(r_al.transpose().apply(f.normal));
            let r = self.opts.tip_radius;
            let centre = [0, 1, 2].map(|k| h.p[k] - r * n_body[k]);
            let collide = self.opts.contacts == ContactMode::Contacts
                && c.ctype != ContactType::Complete
                && !world;
            if collide {
                // it collides through its explicit `pair` with the object (contact_pairs)
                self.tips.push((i, self.cur_body));
                self.line(&format!(
                    "<geom name=\"contact_{nm}_tip\" type=\"sphere\" size=\"{}\" pos=\"{}\" contype=\"0\" conaffinity=\"0\" rgba=\"0.2 0.6 0.2 1\" mass=\"0\"/>",
                    num(m(r)),
                    pos_m(centre),
                ));
            } else if !world {
                self.line(&format!(
                    "<geom name=\"contact_{nm}_tip\" type=\"sphere\" size=\"{}\" pos=\"{}\" contype=\"0\" conaffinity=\"0\" group=\"1\" rgba=\"0.2 0.6 0.2 1\" mass=\"0\"/>",
                    num(m(r)),
                    pos_m(centre)
                ));
            } else if self.opts.contacts == ContactMode::Contacts
                && c.ctype != ContactType::Complete
            {
                // a contact on the root link (a palm pad): a sphere under {H} in the world
                self.tips.push((i, 0));
                let pad = Pose {
                    r: h.r,
                    p: [0, 1, 2].map(|k| h.p[k] - r * n_body[k]),
                };
                self.line(&format!(
                    "<geom name=\"contact_{nm}_tip\" type=\"sphere\" size=\"{}\" pos=\"{}\" quat=\"{}\" contype=\"0\" conaffinity=\"0\" rgba=\"0.2 0.6 0.2 1\"/>",
                    num(m(r)),
                    pos_m(pad.p),
                    nums(&quaternion(&pad.r)),
                ));
            }
        }
        self.visual_geoms(link, t)?;
        // child joints, URDF order
        let children: Vec<urdf_rs::Joint> = self
            .robot
            .joints
            .iter()
            .filter(|j| j.parent.link == link)
            .cloned()
            .collect();
        for j in children {
            let origin = Pose::from_xyz_rpy(
                j.origin.xyz.map(|x| x * self.model.urdf_unit),
                *j.origin.rpy,
            );
            let t_child = t.compose(&origin);
            let role = self.role(&j);
            let value = match role {
                Role::Actuated(k) => self.q_abs(k),
                Role::Mimic(k, mult, off) => mult * self.q_abs(k) + off,
                Role::Merged => {
                    self.link_contents(&j.child.link, &t_child, world)?;
                    continue;
                }
            };
            let axis = unit_norm(*j.axis.xyz);
            let prismatic = matches!(j.joint_type, urdf_rs::JointType::Prismatic);
            let frame = if prismatic {
                t_child.compose(&Pose {
                    r: Rot3::identity(),
                    p: axis.map(|a| a * value),
                })
            } else {
                t_child.compose(&Pose {
                    r: axis_angle(axis, value),
                    p: [0.0; 3],
                })
            };
            let child = escape(&j.child.link);
            let parent_body = self.cur_body;
            let world = self.bodies[parent_body].world.compose(&frame);
            let axis_a = world.r.apply(axis);
            self.bodies.push(BodyRec {
                parent: parent_body,
                world,
                mass: self.opts.link_mass,
                inertia: 0.4 * self.opts.link_mass * 1e-4,
                joint: Some((prismatic, axis_a)),
            });
            self.cur_body = self.bodies.len() - 1;
            self.line(&format!(
                "<body name=\"{child}\" pos=\"{}\" quat=\"{}\">",
                pos_m(frame.p),
                nums(&quaternion(&frame.r))
            ));
            self.depth += 1;
            let jname = escape(&j.name);
            let v_si = if prismatic { m(value) } else { value };
            let kind = if prismatic { "slide" } else { "hinge" };
            let mut attrs = format!(
                "<joint name=\"{jname}\" type=\"{kind}\" axis=\"{}\" ref=\"{}\"",
                nums(&axis),
                num(v_si)
            );
            if let Role::Actuated(k) = role {
                let kq = self.state.kq[k] * if prismatic { 1e3 } else { 1e-3 };
                let _ = write!(attrs, " damping=\"{}\"", num(self.opts.damping_time * kq));
                if let Some((lo, hi)) = self.model.joint_limits[k] {
                    if value >= lo && value <= hi {
                        let (lo, hi) = if prismatic { (m(lo), m(hi)) } else { (lo, hi) };
                        let _ = write!(attrs, " range=\"{} {}\"", num(lo), num(hi));
                    } else {
                        self.limits_omitted.push(j.name.clone());
                    }
                }
                let ctrl = format!(
                    "<position name=\"{jname}\" joint=\"{jname}\" kp=\"{}\"/>",
                    num(kq)
                );
                self.actuators.push((k, ctrl));
            }
            if let Role::Mimic(k, mult, _) = role {
                let leader = escape(&self.model.joints[k]);
                self.equality.push(format!(
                    "<joint name=\"mimic_{jname}\" joint1=\"{jname}\" joint2=\"{leader}\" polycoef=\"0 {} 0 0 0\" solref=\"{} 1\" solimp=\"{}\"/>",
                    num(mult),
                    num(2.0 * self.opts.timestep),
                    nums(&EQUALITY_SOLIMP)
                ));
            }
            attrs.push_str("/>");
            self.line(&attrs);
            self.qpos.push((j.name.clone(), vec![v_si]));
            let lm = self.opts.link_mass;
            let inertia = 0.4 * lm * 1e-4;
            self.line(&format!(
                "<inertial pos=\"0 0 0\" mass=\"{}\" diaginertia=\"{i} {i} {i}\"/>",
                num(lm),
                i = num(inertia)
            ));
            self.link_contents(&j.child.link, &Pose::identity_pose(), false)?;
            self.cur_body = parent_body;
            self.depth -= 1;
            self.line("</body>");
        }
        Ok(())
    }

    /// A capsule from the link frame to every child joint origin (a picture of the
    /// links, no collisions) and the URDF's visuals (primitives; meshes by absolute path).
    fn visual_geoms(&mut self, link: &str, t: &Pose) -> Result<(), Error> {
        let unit = self.model.urdf_unit;
        if link != self.model.root_link {
            let ends: Vec<[f64; 3]> = self
                .robot
                .joints
                .iter()
                .filter(|j| j.parent.link == link)
                .map(|j| j.origin.xyz.map(|x| x * unit))
                .chain(
                    self.model
                        .contacts
                        .iter()
                        .filter(|c| c.link == link)
                        .map(|c| c.xyz),
                )
                .collect();
            for e in ends {
                let a = t.p;
                let b = t.compose(&Pose {
                    r: Rot3::identity(),
                    p: e,
                });
                if dot(e, e).sqrt() > 1e-6 {
                    self.line(&format!(
                        "<geom type=\"capsule\" fromto=\"{} {}\" size=\"0.003\" contype=\"0\" conaffinity=\"0\" group=\"2\" rgba=\"0.6 0.6 0.7 1\" mass=\"0\"/>",
                        pos_m(a),
                        pos_m(b.p)
                    ));
                }
            }
        }
        let visuals: Vec<urdf_rs::Visual> = self
            .robot
            .links
            .iter()
            .find(|l| l.name == link)
            .map(|l| l.visual.clone())
            .unwrap_or_default();
        for v in visuals {
            let o = t.compose(&Pose::from_xyz_rpy(
                v.origin.xyz.map(|x| x * unit),
                *v.origin.rpy,
            ));
            let at = format!(
                "pos=\"{}\" quat=\"{}\" contype=\"0\" conaffinity=\"0\" group=\"2\" mass=\"0\"",
                pos_m(o.p),
                nums(&quaternion(&o.r))
            );
            let s = |x: f64| num(m(x * unit));
            match &v.geometry {
                urdf_rs::Geometry::Box { size } => self.line(&format!(
                    "<geom type=\"box\" size=\"{} {} {}\" {at}/>",
                    s(size[0] / 2.0),
                    s(size[1] / 2.0),
                    s(size[2] / 2.0)
                )),
                urdf_rs::Geometry::Cylinder { radius, length } => self.line(&format!(
                    "<geom type=\"cylinder\" size=\"{} {}\" {at}/>",
                    s(*radius),
                    s(length / 2.0)
                )),
                urdf_rs::Geometry::Sphere { radius } => self.line(&format!(
                    "<geom type=\"sphere\" size=\"{}\" {at}/>",
                    s(*radius)
                )),
                urdf_rs::Geometry::Capsule { radius, length } => self.line(&format!(
                    "<geom type=\"capsule\" size=\"{} {}\" {at}/>",
                    s(*radius),
                    s(length / 2.0)
                )),
                urdf_rs::Geometry::Mesh { filename, scale } => {
                    match resolve_mesh(filename, &self.model.urdf_file) {
                        Some(path) => {
                            let ext = path
                                .extension()
                                .and_then(|e| e.to_str())
                                .unwrap_or_default()
                                .to_ascii_lowercase();
                            if !matches!(ext.as_str(), "stl" | "obj" | "msh") {
                                self.notes.push(format!(
                                    "mesh {} of link `{link}` skipped: MuJoCo reads STL, OBJ and MSH only",
                                    path.display()
                                ));
                                continue;
                            }
                            let name = format!("mesh{}", self.meshes);
                            self.meshes += 1;
                            let sc = scale.map(|v| *v).unwrap_or([1.0; 3]).map(|x| x * unit * 1e-3);
                            self.assets.push(format!(
                                "<mesh name=\"{name}\" file=\"{}\" scale=\"{}\"/>",
                                escape(&path.display().to_string()),
                                nums(&sc)
                            ));
                            self.line(&format!("<geom type=\"mesh\" mesh=\"{name}\" {at}/>"));
                        }
                        None => self.notes.push(format!(
                            "mesh `{filename}` of link `{link}` skipped: not found (MuJoCo does not resolve package://)"
                        )),
                    }
                }
            }
        }
        Ok(())
    }

    /// The `pair` of every colliding contact (`contacts` mode): the fingertip sphere and
    /// the object's geom with the contact's μ (condim 3 hard, 4 soft with μ_t in m, 1
    /// frictionless) and the calibrated normal stiffness (docs/mujoco.md, "`contacts`").
    ///
    /// MuJoCo's contact force at rest is f = K d p / R with the penetration p, the
    /// impedance d (solimp's, constant here), K = −solref[0] / d² (direct form) and the
    /// regulariser R = (1 − d)/d · A, A the row's approximate inverse mass: the sum of the
    /// two bodies' `body_invweight0` (trace of J M⁻¹ Jᵀ / 3 at each body's centre of mass,
    /// at qpos0). So f = −solref[0] p / ((1 − d) A): solref[0] = −k_n (1 − d) A gives the
    /// normal stiffness k_n exactly, at every configuration (A is a constant of the
    /// model). The same algebra makes solref[1] = −β k_n (1 − d) A a damper c = β k_n, as
    /// every other spring has. Friction rows carry no position: their force is −B_f v_t / R_t,
    /// so a tangential force needs a creep velocity v_t = R_t f_t / B_f; `solreffriction`
    /// sets B_f = 1/(2 Δt) (a slip velocity halved every step, the most the step resolves),
    /// 60 (fingertips) to 300 (palm) times the normal rows' on the DLR/HIT Hand II.
    fn contact_pairs(&self) -> Vec<String> {
        let d = CONTACT_IMPEDANCE;
        let beta = self.opts.damping_time;
        let a_obj = self.object_inverse_weight();
        let a_tip = self.inverse_weights(&self.tips.iter().map(|t| t.1).collect::<Vec<_>>());
        self.tips
            .iter()
            .zip(a_tip)
            .map(|(&(i, _), a_b)| {
                let c = &self.model.contacts[i];
                let nm = escape(&c.name);
                let (condim, fr) = match (c.ctype, c.friction) {
                    (ContactType::Soft, Some(mu)) => (
                        4,
                        format!(
                            "{} {} {} 0.0001 0.0001",
                            num(mu),
                            num(mu),
                            num(m(c.torsional_friction.unwrap_or(0.0)))
                        ),
                    ),
                    (_, Some(mu)) => (3, format!("{} {} 0.005 0.0001 0.0001", num(mu), num(mu))),
                    (_, None) => (1, "0 0 0.005 0.0001 0.0001".into()),
                };
                let kn = contact_normal_stiffness(c, normal_in_o(&self.fk.contacts[i])) * 1e3;
                let a = a_b + a_obj;
                let s = kn * (1.0 - d) * a;
                let b_f = 0.5 / self.opts.timestep;
                format!(
                    "<pair name=\"contact_{nm}\" geom1=\"contact_{nm}_tip\" geom2=\"object\" condim=\"{condim}\" friction=\"{fr}\" solref=\"{} {}\" solreffriction=\"{} {}\" solimp=\"{} {} 0.001 0.5 2\"/>",
                    num(-s),
                    num(-beta * s),
                    num(-s),
                    num(-b_f),
                    num(d),
                    num(d)
                )
            })
            .collect()
    }

    /// MuJoCo's `body_invweight0` (translational) of the object: 1/m for the free body;
    /// planar, the two slides carry m and `object_base`'s 1e-3 m and the hinge none of
    /// the centre of mass, so trace(J M⁻¹ Jᵀ)/3 = 2 / (3 · 1.001 m).
    fn object_inverse_weight(&self) -> f64 {
        let mass = self.object_mass_inertia().0;
        match self.model.kind {
            Kind::Spatial => 1.0 / mass,
            Kind::Planar => 2.0 / (3.0 * (1.0 + 1e-3) * mass),
        }
    }

    /// MuJoCo's `body_invweight0` (translational, 1/kg) of the hand's bodies `which`:
    /// trace(J_b M⁻¹ J_bᵀ)/3 with J_b the translational Jacobian at body b's centre of
    /// mass and M the hand's joint-space inertia at the exported state (qpos0), M = Σ_b
    /// m_b J_bᵀ J_b + i_b J_ω,bᵀ J_ω,b (isotropic inertias; no armature). The world is 0.
    fn inverse_weights(&self, which: &[usize]) -> Vec<f64> {
        let bodies = &self.bodies;
        // the dofs: the bodies with a joint, in body order
        let dofs: Vec<usize> = (0..bodies.len())
            .filter(|&b| bodies[b].joint.is_some())
            .collect();
        let n = dofs.len();
        // the dofs that move body b (its own and its ancestors')
        let chain = |mut b: usize| {
            let mut v = Vec::new();
            while b != 0 {
                if let Some(k) = dofs.iter().position(|&d| d == b) {
                    v.push(k);
                }
                b = bodies[b].parent;
            }
            v
        };
        // Jacobian columns (m/unit, rad/unit) of a point x (mm) of body b
        let jac = |b: usize, x: [f64; 3]| -> Vec<([f64; 3], [f64; 3])> {
            let mut cols = vec![([0.0; 3], [0.0; 3]); n];
            for k in chain(b) {
                let body = &bodies[dofs[k]];
                let (prismatic, a) = body.joint.unwrap_or((false, [0.0; 3]));
                cols[k] = if prismatic {
                    (a, [0.0; 3])
                } else {
                    let r = [0, 1, 2].map(|i| m(x[i] - body.world.p[i]));
                    (cross(a, r), a)
                };
            }
            cols
        };
        let mut mm = vec![vec![0.0; n]; n];
        for (b, body) in bodies.iter().enumerate().skip(1) {
            let cols = jac(b, body.world.p);
            for i in 0..n {
                for j in 0..n {
                    mm[i][j] += body.mass * dot(cols[i].0, cols[j].0)
                        + body.inertia * dot(cols[i].1, cols[j].1);
                }
            }
        }
        which
            .iter()
            .map(|&b| {
                if b == 0 || n == 0 {
                    return 0.0;
                }
                let cols = jac(b, bodies[b].world.p);
                let mut tr = 0.0;
                for ax in 0..3 {
                    let rhs: Vec<f64> = cols.iter().map(|c| c.0[ax]).collect();
                    let x = solve_spd(&mm, &rhs);
                    tr += rhs.iter().zip(&x).map(|(a, b)| a * b).sum::<f64>();
                }
                tr / 3.0
            })
            .collect()
    }

    /// The object's mass (kg) and principal inertia (kg·m², about {B}'s axes).
    fn object_mass_inertia(&self) -> (f64, [f64; 3]) {
        let rho = self.opts.object_density;
        let planar = self.model.kind == Kind::Planar;
        match self.model.shape {
            Some(Shape::Sphere { radius }) => {
                let r = m(radius);
                let mass = rho * 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
                let i = 0.4 * mass * r * r;
                (mass, [i; 3])
            }
            Some(Shape::Box { size }) => {
                let s = size.map(m);
                let s = if planar {
                    [s[0], s[1], s[0].min(s[1])]
                } else {
                    s
                };
                let mass = rho * s[0] * s[1] * s[2];
                (
                    mass,
                    [
                        mass * (s[1] * s[1] + s[2] * s[2]) / 12.0,
                        mass * (s[0] * s[0] + s[2] * s[2]) / 12.0,
                        mass * (s[0] * s[0] + s[1] * s[1]) / 12.0,
                    ],
                )
            }
            Some(Shape::Cylinder { radius, length }) => {
                let r = m(radius);
                let h = if planar || length <= 0.0 {
                    2.0 * r
                } else {
                    m(length)
                };
                let mass = rho * std::f64::consts::PI * r * r * h;
                let ix = mass * (3.0 * r * r + h * h) / 12.0;
                (mass, [ix, ix, 0.5 * mass * r * r])
            }
            None => {
                let frames_b = graspc_codegen::grasp::start_object_frames(self.model);
                let r = m(graspc_codegen::grasp::default_length_scale(
                    self.model, &frames_b,
                ));
                let mass = rho * 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
                (mass, [0.4 * mass * r * r; 3])
            }
        }
    }

    fn object_geom(&mut self) {
        let planar = self.model.kind == Kind::Planar;
        // `contacts` mode collides through explicit `pair`s only (contact_pairs)
        let contact = "contype=\"0\" conaffinity=\"0\"";
        let rgba = "rgba=\"0.8 0.5 0.2 0.6\"";
        match self.model.shape {
            Some(Shape::Sphere { radius }) => self.line(&format!(
                "<geom name=\"object\" type=\"sphere\" size=\"{}\" {contact} {rgba} mass=\"0\"/>",
                num(m(radius))
            )),
            Some(Shape::Box { size }) => {
                let s = size.map(m);
                let s = if planar {
                    [s[0], s[1], s[0].min(s[1])]
                } else {
                    s
                };
                self.line(&format!(
                    "<geom name=\"object\" type=\"box\" size=\"{}\" {contact} {rgba} mass=\"0\"/>",
                    nums(&s.map(|x| x / 2.0))
                ))
            }
            Some(Shape::Cylinder { radius, length }) => {
                let r = m(radius);
                let h = if planar || length <= 0.0 {
                    2.0 * r
                } else {
                    m(length)
                };
                self.line(&format!(
                    "<geom name=\"object\" type=\"cylinder\" size=\"{} {}\" {contact} {rgba} mass=\"0\"/>",
                    num(r),
                    num(h / 2.0)
                ))
            }
            None => {
                self.notes.push(
                    "the object declares no shape: it has no geom (a small marker only) and `contacts` mode has nothing to touch"
                        .into(),
                );
                self.line(
                    "<geom name=\"object\" type=\"sphere\" size=\"0.002\" contype=\"0\" conaffinity=\"0\" rgba=\"0.8 0.5 0.2 1\" mass=\"0\"/>",
                );
            }
        }
    }

    fn object(&mut self) -> Result<(), Error> {
        let (mass, inertia) = self.object_mass_inertia();
        let beta = self.opts.damping_time;
        let t_ab = crate::fk::object_pose(self.model, &self.state.u, &self.state.chart);
        let u = &self.state.u;
        match self.model.kind {
            Kind::Planar => {
                self.line(&format!(
                    "<body name=\"object_base\" pos=\"{} {} 0\">",
                    num(m(u[0])),
                    num(m(u[1]))
                ));
                self.depth += 1;
                let c = num(mass / beta);
                self.line(&format!(
                    "<joint name=\"object_x\" type=\"slide\" axis=\"1 0 0\" ref=\"{}\" damping=\"{c}\"/>",
                    num(m(u[0]))
                ));
                self.line(&format!(
                    "<joint name=\"object_y\" type=\"slide\" axis=\"0 1 0\" ref=\"{}\" damping=\"{c}\"/>",
                    num(m(u[1]))
                ));
                // MuJoCo needs mass on a moving body: 1e-3 of the object's (no effect on
                // the statics)
                self.line(&format!(
                    "<inertial pos=\"0 0 0\" mass=\"{}\" diaginertia=\"{i} {i} {i}\"/>",
                    num(1e-3 * mass),
                    i = num(1e-3 * inertia[2])
                ));
                self.qpos.push(("object_x".into(), vec![m(u[0])]));
                self.qpos.push(("object_y".into(), vec![m(u[1])]));
                self.line(&format!(
                    "<body name=\"object\" quat=\"{}\">",
                    nums(&quaternion(&t_ab.r))
                ));
                self.depth += 1;
                self.line(&format!(
                    "<joint name=\"object_rz\" type=\"hinge\" axis=\"0 0 1\" ref=\"{}\" damping=\"{}\"/>",
                    num(u[2]),
                    num(inertia[2] / beta)
                ));
                self.qpos.push(("object_rz".into(), vec![u[2]]));
            }
            Kind::Spatial => {
                let qt = quaternion(&t_ab.r);
                self.line(&format!(
                    "<body name=\"object\" pos=\"{}\" quat=\"{}\">",
                    pos_m(t_ab.p),
                    nums(&qt)
                ));
                self.depth += 1;
                let imin = inertia.iter().copied().fold(f64::INFINITY, f64::min);
                self.line(&format!(
                    "<joint name=\"object\" type=\"free\" damping=\"{}\"/>",
                    num(imin / beta)
                ));
                let mut v = t_ab.p.map(m).to_vec();
                v.extend_from_slice(&qt);
                self.qpos.push(("object".into(), v));
            }
        }
        self.line(&format!(
            "<inertial pos=\"0 0 0\" mass=\"{}\" diaginertia=\"{}\"/>",
            num(mass),
            nums(&inertia)
        ));
        self.object_geom();
        if self.opts.contacts == ContactMode::Springs {
            for i in 0..self.model.contacts.len() {
                if self.state.active[i] {
                    self.contact_chain(i, false);
                }
            }
        } else {
            for i in 0..self.model.contacts.len() {
                if self.model.contacts[i].ctype == ContactType::Complete && self.state.active[i] {
                    self.contact_chain(i, true);
                }
            }
        }
        let n = if self.model.kind == Kind::Planar {
            2
        } else {
            1
        };
        for _ in 0..n {
            self.depth -= 1;
            self.line("</body>");
        }
        Ok(())
    }

    /// A contact's springs on the object (see the module's doc and docs/mujoco.md).
    ///
    /// Translation: a body at {O} on slides along {O}'s axes (qpos = the strain
    /// p = R_oᵀ (p_h − p_o), stiffness the contact's), `connect`ed to {H}. Rotation (soft:
    /// ρ_z; complete: ρ_x, ρ_y, ρ_z, with ρ = ½ vee(R − Rᵀ), R = R_oᵀ R_h, graspc's own
    /// strain): the hand points P_j = {H} + ℓ e_j (j = x, y, as needed z of {H}) are
    /// followed by bodies on free slides along {O}'s axes (`connect`ed to them), so that
    /// their slide coordinates are p + ℓ R e_j; then ρ_z = ((P_x)_y − p_y − (P_y)_x +
    /// p_x) / (2ℓ) is a fixed tendon of those slides, and its spring (stiffness the
    /// contact's rotational one, rest length 0) has the energy ½ k ρ_z² exactly.
    /// `weld_only` (a complete contact in `contacts` mode): a body fixed on the object at
    /// {H}'s pose at the state, welded to {H}.
    fn contact_chain(&mut self, i: usize, weld_only: bool) {
        let c = self.model.contacts[i].clone();
        let f = self.fk.contacts[i].clone();
        let t_ab = crate::fk::object_pose(self.model, &self.state.u, &self.state.chart);
        let t_ao = Pose {
            r: Rot3(f.object_rotation),
            p: f.object_position,
        };
        let t_bo = t_ab.inverse().compose(&t_ao);
        let (p, rel) = strain(&f);
        let nm = escape(&c.name);
        let beta = self.opts.damping_time;
        let mc = self.opts.contact_body_mass;
        let ic = 0.4 * mc * 25e-6;
        let inertial = format!(
            "<inertial pos=\"0 0 0\" mass=\"{}\" diaginertia=\"{i} {i} {i}\"/>",
            num(mc),
            i = num(ic)
        );
        let eq_attrs = format!(
            "solref=\"{} 1\" solimp=\"{}\"",
            num(2.0 * self.opts.timestep),
            nums(&EQUALITY_SOLIMP)
        );
        if weld_only {
            let at = t_bo.compose(&Pose { r: rel, p });
            self.line(&format!(
                "<body name=\"contact_{nm}\" pos=\"{}\" quat=\"{}\">",
                pos_m(at.p),
                nums(&quaternion(&at.r))
            ));
            self.line(&format!("  <site name=\"contact_{nm}_o\" size=\"0.001\"/>"));
            self.line("</body>");
            self.equality.push(format!(
                "<weld name=\"contact_{nm}\" site1=\"contact_{nm}_h\" site2=\"contact_{nm}_o\" {eq_attrs}/>"
            ));
            return;
        }
        let pairs: Vec<(usize, f64)> = c
            .selection
            .iter()
            .copied()
            .zip(c.stiffness.iter().copied())
            .collect();
        let trans: Vec<(usize, f64)> = pairs.iter().copied().filter(|(s, _)| *s < 3).collect();
        let rot: Vec<(usize, f64)> = pairs
            .iter()
            .copied()
            .filter(|(s, _)| *s >= 3)
            .map(|(s, k)| (s - 3, k))
            .collect();
        // a unilateral contact's spring rests at the gap: f = K (p − g n̂)
        let rest: [f64; 3] = if c.unilateral {
            let g = c.gap.unwrap_or(0.0);
            normal_in_o(&f).map(|x| g * x)
        } else {
            [0.0; 3]
        };
        // the slid axes: the selected ones; a planar contact's z is held by the connect
        let kmean = trans.iter().map(|t| t.1).sum::<f64>() / trans.len().max(1) as f64;
        let slid = |p: [f64; 3], axes: &[usize]| {
            let mut q = [0.0; 3];
            for &a in axes {
                q[a] = p[a];
            }
            q
        };
        let t_axes: Vec<usize> = trans.iter().map(|t| t.0).collect();
        let body_p = t_bo.compose(&Pose {
            r: Rot3::identity(),
            p: slid(p, &t_axes),
        });
        self.line(&format!(
            "<body name=\"contact_{nm}\" pos=\"{}\" quat=\"{}\">",
            pos_m(body_p.p),
            nums(&quaternion(&t_bo.r))
        ));
        self.depth += 1;
        for &(a, k) in &trans {
            let ksi = k * 1e3;
            let axis = ["x", "y", "z"][a];
            self.line(&format!(
                "<joint name=\"contact_{nm}_{axis}\" type=\"slide\" axis=\"{}\" ref=\"{}\" springref=\"{}\" stiffness=\"{}\" damping=\"{}\"/>",
                nums(&AXES[a]),
                num(m(p[a])),
                num(m(rest[a])),
                num(ksi),
                num(beta * ksi)
            ));
            self.qpos
                .push((format!("contact_{}_{axis}", c.name), vec![m(p[a])]));
        }
        self.line(&inertial);
        self.line(&format!("<site name=\"contact_{nm}_o\" size=\"0.001\"/>"));
        self.depth -= 1;
        self.line("</body>");
        self.equality.push(format!(
            "<connect name=\"contact_{nm}\" site1=\"contact_{nm}_h\" site2=\"contact_{nm}_o\" {eq_attrs}/>"
        ));
        if rot.is_empty() {
            return;
        }
        // the hand points P_j = {H} + ℓ e_j needed by the rotational strains
        let ell = ROTATION_ARM;
        let planar = self.model.kind == Kind::Planar;
        let p_axes: Vec<usize> = if planar { vec![0, 1] } else { vec![0, 1, 2] };
        let needed = hand_points(&c);
        for j in 0..3 {
            if !needed[j] {
                continue;
            }
            let e = ["x", "y", "z"][j];
            let pj = [0, 1, 2].map(|k| p[k] + ell * rel.0[k][j]);
            let bp = t_bo.compose(&Pose {
                r: Rot3::identity(),
                p: slid(pj, &p_axes),
            });
            self.line(&format!(
                "<body name=\"contact_{nm}_p{e}\" pos=\"{}\" quat=\"{}\">",
                pos_m(bp.p),
                nums(&quaternion(&t_bo.r))
            ));
            self.depth += 1;
            for &a in &p_axes {
                let axis = ["x", "y", "z"][a];
                self.line(&format!(
                    "<joint name=\"contact_{nm}_p{e}_{axis}\" type=\"slide\" axis=\"{}\" ref=\"{}\" damping=\"{}\"/>",
                    nums(&AXES[a]),
                    num(m(pj[a])),
                    num(beta * kmean * 1e3)
                ));
                self.qpos
                    .push((format!("contact_{}_p{e}_{axis}", c.name), vec![m(pj[a])]));
            }
            self.line(&inertial);
            self.line(&format!(
                "<site name=\"contact_{nm}_p{e}_o\" size=\"0.001\"/>"
            ));
            self.depth -= 1;
            self.line("</body>");
            self.equality.push(format!(
                "<connect name=\"contact_{nm}_p{e}\" site1=\"contact_{nm}_p{e}_h\" site2=\"contact_{nm}_p{e}_o\" {eq_attrs}/>"
            ));
        }
        for &(a, k) in &rot {
            let (b, cc) = ((a + 1) % 3, (a + 2) % 3);
            let axis = ["x", "y", "z"][a];
            let (eb, ec) = (["x", "y", "z"][b], ["x", "y", "z"][cc]);
            // ρ_a = ½ (R[cc][b] − R[b][cc]) ; R[i][j] = ((P_j)_i − p_i) / ℓ
            let coef = 1.0 / (2.0 * m(ell));
            let mut terms = vec![
                (format!("contact_{nm}_p{eb}_{ec}"), coef),
                (format!("contact_{nm}_p{ec}_{eb}"), -coef),
            ];
            // minus the translational strain (p_cc from P_b's cc, p_b from P_cc's b)
            for (axis_i, sign) in [(cc, -coef), (b, coef)] {
                if t_axes.contains(&axis_i) {
                    terms.push((format!("contact_{nm}_{}", ["x", "y", "z"][axis_i]), sign));
                }
            }
            let ksi = k * 1e-3;
            let mut t = format!(
                "<fixed name=\"contact_{nm}_r{axis}\" stiffness=\"{}\" damping=\"{}\" springlength=\"0 0\">",
                num(ksi),
                num(beta * ksi)
            );
            for (j, cf) in terms {
                let _ = write!(t, "<joint joint=\"{j}\" coef=\"{}\"/>", num(cf));
            }
            t.push_str("</fixed>");
            self.tendons.push(t);
        }
    }

    fn finish(self) -> String {
        self.out
    }
}

/// Which hand points {H} + ℓ e_j (j = x, y, z) a contact's rotational strains need:
/// ρ_a = ½ (R[c][b] − R[b][c]) with (a, b, c) cyclic reads P_b and P_c.
fn hand_points(c: &graspc_codegen::model::Contact) -> [bool; 3] {
    let mut needed = [false; 3];
    for &s in &c.selection {
        if s >= 3 {
            let a = s - 3;
            needed[(a + 1) % 3] = true;
            needed[(a + 2) % 3] = true;
        }
    }
    needed
}

trait IdentityPose {
    fn identity_pose() -> Pose;
}

impl IdentityPose for Pose {
    fn identity_pose() -> Pose {
        Pose {
            r: Rot3::identity(),
            p: [0.0; 3],
        }
    }
}

/// A URDF mesh file name as an absolute path: `file://` stripped, a relative path taken
/// from the URDF's directory, `package://PKG/rest` looked up as `PKG/rest` in the URDF's
/// directory and its ancestors. `None` when no such file exists.
fn resolve_mesh(filename: &str, urdf: &Path) -> Option<PathBuf> {
    let dir = urdf.parent().unwrap_or(Path::new("."));
    let abs = |p: PathBuf| p.canonicalize().ok().filter(|p| p.is_file());
    if let Some(rest) = filename.strip_prefix("package://") {
        let mut d = Some(dir);
        while let Some(cur) = d {
            if let Some(p) = abs(cur.join(rest)) {
                return Some(p);
            }
            // the package directory itself may be the URDF's ancestor
            let mut parts = rest.splitn(2, '/');
            let (pkg, tail) = (parts.next()?, parts.next().unwrap_or(""));
            if cur.file_name().and_then(|n| n.to_str()) == Some(pkg)
                && let Some(p) = abs(cur.join(tail))
            {
                return Some(p);
            }
            d = cur.parent();
        }
        return None;
    }
    let f = filename.strip_prefix("file://").unwrap_or(filename);
    let p = Path::new(f);
    if p.is_absolute() {
        abs(p.to_path_buf())
    } else {
        abs(dir.join(p))
    }
}
