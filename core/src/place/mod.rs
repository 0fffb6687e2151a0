//! `graspc place`: find a start posture q0 inside the URDF joint limits so that every
//! contact's fingertip point lies on a given object shape, with the contact normal along
//! the inward surface normal and no link segment inside the object; write the placed
//! model directory.
//!
//! The solver is the runtime's Levenberg-Marquardt ([`graspc_runtime::least_squares`],
//! after MINPACK's `lmder`), a bounded least squares through the change of variables
//! q = m + h sin z (m, h the middle and half-width of the joint's limits less a margin), so
//! every iterate is inside the limits. Residuals, per contact, scaled to be dimensionless:
//! - the fingertip's signed distance to the surface / L (or, when the contact gives
//!   `object_xyz`, its offset from that object point / L, so the contact location is
//!   prescribed), L the object's extent;
//! - when the contact's normal is known in {H} (given `normal`, or z of a soft contact):
//!   R_h n_H − n_surface (inward), in {A};
//! - the penetration max(0, −d)/L of points along every link segment of its chain (link
//!   origins joint to joint, the last to the fingertip); the URDF's collision and visual
//!   geometry is not read (meshes cannot be, and segments are what the kinematics knows).
//!
//! The start: the model's q0 (or zeros, or `--start`). When that leads to no placement,
//! every group of contacts that share joints (a finger, mostly; its residuals depend on
//! its joints alone) that is not placed is solved alone from [`EXTRA_STARTS`] further
//! deterministic starts — the middle of the joint limits, then the points of a Halton
//! sequence spread over them — and takes the accepted placement closest to the given
//! start (Euclidean in q). A placement is accepted when every contact of it is within a
//! tenth of the load check's tolerances, no link segment is inside the object and every
//! joint keeps its clearance.
//!
//! With `--free-object` the object's centre is an unknown too (its offset from the given
//! centre over L, appended to z); then every contact moves with it and the further
//! starts solve the whole problem.
//!
//! The Jacobian is by central differences of the numeric forward kinematics (step 1e-6 in
//! z: truncation O(1e-12), rounding O(1e-10), far below the solver's tolerances).
//!
//! The search is bounded ([`Budget`]): by a number of residual evaluations (every one,
//! the finite differences' included; [`default_evaluations`] unless `--max-evaluations`),
//! deterministic, and optionally by wall-clock time (`--time-limit`). The default count
//! is scaled by the model's size ([`default_evaluations`]). The budget is
//! checked at every evaluation; the solver then stops at its last accepted iterate (the
//! problem declines the next evaluation), the further starts are not tried, and the
//! placement reports why it stopped ([`PlaceStop`]).

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use graspc_codegen::Model;
use graspc_codegen::grasp::chain_pose_numeric;
use graspc_codegen::kinematics::Pose;
use graspc_codegen::model::{ContactType, Kind, SURFACE_TOLERANCE};
use graspc_codegen::shape::Shape;
use graspc_runtime::least_squares::{
    LeastSquaresOptions, LeastSquaresProblem, LeastSquaresStop, LevenbergMarquardt,
};
use nalgebra::{DMatrix, DVector};
use serde::Serialize;

use crate::errors::Error;

pub mod search;

/// Clearance every link origin (joint) keeps from the object, as a fraction of its
/// extent L.
pub const CLEARANCE: f64 = 0.01;

/// Margin kept from every URDF joint limit: this fraction of the joint's range.
pub const LIMIT_MARGIN: f64 = 0.01;

/// The default evaluation budget of a search, in joint steps: an evaluation costs one
/// joint transform (and four surface distances) per joint on a contact's chain, so the
/// default count is `DEFAULT_JOINT_STEPS` over the number of those joints
/// ([`default_evaluations`]), which keeps a search's time about the same whatever the
/// model's size. The placements of the shipped and test models take 115 to 8 300
/// evaluations (≤ 0.2 M joint steps, 50 times less); the DLR/HIT fingertips'
/// unreachable ball, which tried every further start in 530 000 evaluations, stops at
/// its 500 000 (7 s on a loaded 2-core machine); a 200-joint chain gets 50 000 (12 s
/// there, an evaluation also carrying the 200-parameter solver's linear algebra). A
/// count, not a time, so that the same command gives the same answer on every machine.
pub const DEFAULT_JOINT_STEPS: usize = 10_000_000;

/// The fewest evaluations a default budget gives (a model of few joints).
pub const MIN_DEFAULT_EVALUATIONS: usize = 10_000;

/// The default evaluation budget for `model`: [`DEFAULT_JOINT_STEPS`] over the joints on
/// its contacts' chains, at least [`MIN_DEFAULT_EVALUATIONS`].
pub fn default_evaluations(model: &Model) -> usize {
    let steps: usize = model.contacts.iter().map(|c| c.chain.len().max(1)).sum();
    (DEFAULT_JOINT_STEPS / steps.max(1)).max(MIN_DEFAULT_EVALUATIONS)
}

/// Most evaluations `--max-evaluations` accepts (about an hour of a 200-joint chain).
pub const MAX_EVALUATIONS: usize = 100_000_000;

/// What bounds a search.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Budget {
    /// Most residual evaluations.
    pub evaluations: usize,
    /// Wall-clock cap, when given.
    pub time_limit: Option<Duration>,
}

impl Budget {
    /// The default budget of `model`'s searches: [`default_evaluations`], no time limit.
    pub fn default_for(model: &Model) -> Self {
        Budget {
            evaluations: default_evaluations(model),
            time_limit: None,
        }
    }
}

/// Why a search ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum PlaceStop {
    /// It ran to its end: the solver stopped by itself from every start it tried.
    Finished,
    /// The evaluation budget was used up.
    EvaluationBudget,
    /// The wall-clock limit was reached.
    TimeLimit,
}

impl PlaceStop {
    /// The JSON name (`finished`, `evaluation_budget`, `time_limit`).
    pub fn as_str(self) -> &'static str {
        match self {
            PlaceStop::Finished => "finished",
            PlaceStop::EvaluationBudget => "evaluation_budget",
            PlaceStop::TimeLimit => "time_limit",
        }
    }

    /// What the stop means, in a sentence, for the budget `b` the search had.
    pub fn describe(self, b: &Budget) -> String {
        match self {
            PlaceStop::Finished => "the search ran to its end".into(),
            PlaceStop::EvaluationBudget => format!(
                "the search stopped at its evaluation budget ({} evaluations; `max_evaluations`)",
                b.evaluations
            ),
            PlaceStop::TimeLimit => format!(
                "the search stopped at its time limit ({} s; `time_limit`)",
                b.time_limit.map_or(0.0, |t| t.as_secs_f64())
            ),
        }
    }
}

/// One contact's placement.
#[derive(Debug, Clone, Serialize)]
pub struct PlacedContact {
    /// Name.
    pub name: String,
    /// Signed distance of the fingertip point from the surface, mm.
    pub surface_distance: f64,
    /// Angle between the contact's normal and the inward surface normal, rad (null when
    /// the contact's normal is derived from the surface).
    pub normal_error: Option<f64>,
    /// Deepest penetration of a sampled point of its chain's link segments, mm (0: none).
    pub penetration: f64,
    /// How far a joint of its chain (a link origin but the root's and the contact link's)
    /// is inside the clearance [`CLEARANCE`] × L it must keep from the object, mm (0:
    /// none).
    pub clearance_violation: f64,
}

/// The result of `place`.
#[derive(Debug, Clone, Serialize)]
pub struct Placement {
    /// The placed q0 (absolute), joint order.
    pub q0: Vec<f64>,
    /// The object pose u0.
    pub u0: Vec<f64>,
    /// Per contact.
    pub contacts: Vec<PlacedContact>,
    /// Largest |surface distance|, mm.
    pub max_surface_distance: f64,
    /// Largest normal error, rad.
    pub max_normal_error: f64,
    /// Residual evaluations of the solver.
    pub evaluations: usize,
    /// The solver's stop reason: the runtime's
    /// [`LeastSquaresStop::as_str`] (`converged_xtol`, `residuals_zero`, `declined` when
    /// the budget stopped it, …), for the last stage from the given start, followed by a
    /// sentence when the further starts ran.
    pub termination: String,
    /// Why the search ended: `finished`, or the budget that stopped it
    /// (`evaluation_budget`, `time_limit`).
    pub stop: PlaceStop,
    /// The evaluation budget the search had.
    pub max_evaluations: usize,
    /// The wall-clock limit the search had, seconds, when given.
    pub time_limit: Option<f64>,
    /// The model directory written, when `-o` was given.
    pub out_dir: Option<String>,
    /// Whether the written model's equilibrium was solved (it loads and solves).
    pub solves: Option<bool>,
}

/// What every contact asks of the placement.
struct Target {
    /// The prescribed object point in {B}, when the contact gives `object_xyz`.
    point: Option<[f64; 3]>,
    /// The contact normal in {H}, when known.
    normal_h: Option<[f64; 3]>,
    /// Whether that normal is the contact's `pad_axis` (a pad that may be turned within
    /// [`Problem::pad_dead_zone`]).
    pad: bool,
}

struct Problem<'a> {
    model: &'a Model,
    shape: Shape,
    t_ab: Pose,
    targets: Vec<Target>,
    scale: f64,
    mid: Vec<f64>,
    half: Vec<f64>,
    /// The joints the solver moves (z holds their coordinates), q order.
    free: Vec<usize>,
    /// The contacts whose residuals count.
    active: Vec<usize>,
    /// Absolute joint values of the joints it does not move.
    base: Vec<f64>,
    /// The solver's patience: its evaluation limit is `patience` (n + 1) for n unknowns
    /// (MINPACK's `maxfev` of `lmder1`; the finite differences not counted there).
    patience: usize,
    /// Whether the object's centre is an unknown: then z ends with its offset from
    /// `t_ab`'s origin over the object's extent (planar 2, spatial 3 entries).
    free_object: bool,
    evals: std::cell::Cell<usize>,
    /// The search's bounds, with the wall-clock deadline they give.
    budget: Budget,
    deadline: Option<Instant>,
    /// Set once the budget stops the search.
    stopped: std::cell::Cell<Option<PlaceStop>>,
    /// Continuation stage: 1 positions and normals, 2 + penetration and clearance.
    stage: u8,
    /// The angle, rad, within which a pad axis's residual is zero (0: the pad must face
    /// along the surface normal, as a given normal does).
    pad_dead_zone: f64,
}

/// The point `p` (mm, in {A}) in the frame whose inverse is `inv`: the same arithmetic as
/// composing with a pure translation, without building its rotation.
fn point_in(inv: &Pose, p: [f64; 3]) -> [f64; 3] {
    let rp = inv.r.apply(p);
    [0, 1, 2].map(|i| inv.p[i] + rp[i])
}

/// The number of position coordinates of an object centre: 2 planar, 3 spatial.
pub fn planar_dims(kind: Kind) -> usize {
    if kind == Kind::Planar { 2 } else { 3 }
}

impl Problem<'_> {
    fn q_of(&self, z: &DVector<f64>) -> Vec<f64> {
        let mut q = self.base.clone();
        for (i, &k) in self.free.iter().enumerate() {
            q[k] = if self.half[k].is_finite() {
                self.mid[k] + self.half[k] * z[i].sin()
            } else {
                z[i]
            };
        }
        q
    }

    /// The object frame at the unknowns z: `t_ab` moved by z's object offset.
    fn t_of(&self, z: &DVector<f64>) -> Pose {
        let mut t = self.t_ab;
        if self.free_object {
            let nf = self.free.len();
            for k in 0..planar_dims(self.model.kind) {
                t.p[k] += self.scale * z[nf + k];
            }
        }
        t
    }

    fn z_of(&self, q: &[f64]) -> DVector<f64> {
        let extra = if self.free_object {
            planar_dims(self.model.kind)
        } else {
            0
        };
        DVector::from_iterator(
            self.free.len() + extra,
            self.free
                .iter()
                .map(|&k| {
                    let x = q[k];
                    if self.half[k].is_finite() {
                        // dq/dz = h cos z vanishes on the bounds: a start on a bound (a zero
                        // posture at a joint's lower limit) is moved 5 % of the range inside
                        ((x - self.mid[k]) / self.half[k]).clamp(-0.9, 0.9).asin()
                    } else {
                        x
                    }
                })
                // the object starts at the given centre
                .chain(std::iter::repeat_n(0.0, extra)),
        )
    }

    /// (fingertip pose, points of the chain with the clearance each must keep from the
    /// object, mm) of contact `i` at absolute q: points along every link segment (no
    /// clearance) and the link origins (joints) but the root's and the contact link's
    /// ([`CLEARANCE`] × L, so that no joint rests on the object beside the fingertip).
    fn contact_geometry(&self, i: usize, q_abs: &[f64]) -> (Pose, Vec<([f64; 3], f64)>) {
        let c = &self.model.contacts[i];
        let mut pts = Vec::new();
        let mut prev = [0.0; 3];
        let add_segment = |a: [f64; 3], b: [f64; 3], pts: &mut Vec<([f64; 3], f64)>| {
            for t in [0.25, 0.5, 0.75] {
                pts.push(([0, 1, 2].map(|k| a[k] + t * (b[k] - a[k])), 0.0));
            }
        };
        // the link frames joint by joint, each from the one before (linear in the chain's
        // length: a 200-joint chain is 200 compositions an evaluation, not 20 000)
        let mut t_al = Pose {
            r: graspc_codegen::kinematics::Rot3::identity(),
            p: [0.0; 3],
        };
        for k in 1..=c.chain.len() {
            t_al = t_al.compose(&chain_pose_numeric(&c.chain[k - 1..k], q_abs));
            let p = t_al.p;
            add_segment(prev, p, &mut pts);
            if k < c.chain.len() {
                pts.push((p, CLEARANCE * self.scale));
            }
            prev = p;
        }
        let h = t_al.compose(&Pose::from_xyz_rpy(c.xyz, c.rpy));
        add_segment(prev, h.p, &mut pts);
        (h, pts)
    }

    /// Per contact: (distance or point-offset residuals, normal residuals, penetration),
    /// at absolute q and the object frame t_ab.
    fn eval(&self, q_abs: &[f64], t_ab: &Pose) -> Vec<f64> {
        self.evals.set(self.evals.get() + 1);
        if self.stopped.get().is_none() {
            if self.evals.get() >= self.budget.evaluations {
                self.stopped.set(Some(PlaceStop::EvaluationBudget));
            } else if self.deadline.is_some_and(|d| Instant::now() >= d) {
                self.stopped.set(Some(PlaceStop::TimeLimit));
            }
        }
        let kind = self.model.kind;
        let nd = planar_dims(kind);
        let inv = t_ab.inverse();
        let mut r = Vec::new();
        for &i in &self.active {
            let t = &self.targets[i];
            let (h, pts) = self.contact_geometry(i, q_abs);
            let p_b = inv.compose(&h).p;
            match t.point {
                Some(target) => r.extend((0..nd).map(|k| (p_b[k] - target[k]) / self.scale)),
                None => r.push(self.shape.distance_and_normal(kind, p_b).0 / self.scale),
            }
            if let Some(n_h) = t.normal_h {
                let at = t.point.unwrap_or(p_b);
                let (_, n_out) = self.shape.distance_and_normal(kind, at);
                let want = t_ab.r.apply(n_out.map(|x| -x));
                let have = h.r.apply(n_h);
                // a pad within its dead zone is free; beyond it the residual is the part
                // of the difference beyond the zone (continuous at its edge)
                let scale = if t.pad && self.pad_dead_zone > 0.0 {
                    let dot: f64 = (0..3).map(|k| want[k] * have[k]).sum();
                    let angle = dot.clamp(-1.0, 1.0).acos();
                    if angle <= self.pad_dead_zone {
                        0.0
                    } else {
                        (angle - self.pad_dead_zone) / angle
                    }
                } else {
                    1.0
                };
                r.extend((0..nd).map(|k| scale * (have[k] - want[k])));
            }
            for (p, clearance) in pts.iter().filter(|_| self.stage >= 2) {
                let d = self.shape.distance_and_normal(kind, point_in(&inv, *p)).0;
                r.push((clearance - d).max(0.0) / self.scale);
            }
        }
        r
    }
}

impl LeastSquaresProblem for Problem<'_> {
    fn residuals(&mut self, z: &DVector<f64>) -> Option<DVector<f64>> {
        // a stopped search ends the solver at its last accepted iterate
        if self.stopped.get().is_some() {
            return None;
        }
        let r = self.eval(&self.q_of(z), &self.t_of(z));
        r.iter()
            .all(|x| x.is_finite())
            .then(|| DVector::from_vec(r))
    }
    fn jacobian(&mut self, z: &DVector<f64>) -> Option<DMatrix<f64>> {
        const H: f64 = 1e-6;
        if self.stopped.get().is_some() {
            return None;
        }
        let n = z.len();
        let m = self.eval(&self.q_of(z), &self.t_of(z)).len();
        let mut j = DMatrix::zeros(m, n);
        for k in 0..n {
            let mut zp = z.clone();
            zp[k] += H;
            let mut zm = z.clone();
            zm[k] -= H;
            let rp = self.eval(&self.q_of(&zp), &self.t_of(&zp));
            let rm = self.eval(&self.q_of(&zm), &self.t_of(&zm));
            for i in 0..m {
                j[(i, k)] = (rp[i] - rm[i]) / (2.0 * H);
            }
        }
        j.iter().all(|x| x.is_finite()).then_some(j)
    }
}

/// The placement problem of [`place`] and [`search::search`], and the model's u0 with
/// the given centre.
fn problem<'a>(
    model: &'a Model,
    shape: Shape,
    center: &[f64],
    start: &[f64],
    free_object: bool,
    budget: Budget,
) -> (Problem<'a>, Vec<f64>) {
    let kind = model.kind;
    let mut u0 = model.u0.clone();
    u0[..center.len()].copy_from_slice(center);
    let (mut u_start, chart) = crate::fk::start(model);
    u_start[..center.len()].copy_from_slice(center);
    let t_ab = crate::fk::object_pose(model, &u_start, &chart);
    let scale = shape.extent(kind);
    let targets: Vec<Target> = model
        .contacts
        .iter()
        .map(|c| Target {
            point: c.object_pose.map(|(x, _)| x),
            // the written model has {O} = {H} at the placed start, so the normal given
            // in {O} is the normal in {H}
            normal_h: match (c.normal, c.ctype) {
                (Some(n), _) => Some(n),
                (None, ContactType::Soft) => Some([0.0, 0.0, 1.0]),
                // the pad's direction, turned along the inward normal like a given one
                _ => c.pad_axis,
            },
            pad: c.normal.is_none() && c.ctype != ContactType::Soft && c.pad_axis.is_some(),
        })
        .collect();
    let mut mid = Vec::new();
    let mut half = Vec::new();
    for lim in &model.joint_limits {
        match lim {
            Some((lo, hi)) => {
                let m = LIMIT_MARGIN * (hi - lo);
                mid.push(0.5 * (lo + hi));
                half.push(0.5 * (hi - lo) - m);
            }
            None => {
                mid.push(0.0);
                half.push(f64::INFINITY);
            }
        }
    }
    let prob = Problem {
        model,
        shape,
        t_ab,
        targets,
        scale,
        mid,
        half,
        free: (0..model.n_q()).collect(),
        active: (0..model.contacts.len()).collect(),
        base: start.to_vec(),
        patience: 400,
        free_object,
        evals: std::cell::Cell::new(0),
        budget,
        deadline: budget
            .time_limit
            .and_then(|t| Instant::now().checked_add(t)),
        stopped: std::cell::Cell::new(None),
        stage: 0,
        pad_dead_zone: 0.0,
    };
    (prob, u0)
}

/// Place `model`'s contacts on `shape` centred at `center` (object orientation: the
/// model's), starting from `start` (absolute joint values); with `free_object` the
/// centre is an unknown too, starting at `center`.
pub fn place(
    model: &Model,
    shape: Shape,
    center: &[f64],
    start: &[f64],
    free_object: bool,
    budget: Budget,
) -> Result<Placement, Error> {
    let kind = model.kind;
    let (prob, mut u0) = problem(model, shape, center, start, free_object, budget);
    let scale = prob.scale;
    // the given start first: a placement near it is the answer
    let (p, first) = solve_from(prob, start);
    let mut prob = p;
    let mut contacts = assess(&prob, &first.q, &first.t_ab);
    let mut t_placed = first.t_ab;
    let mut q0 = first.q.clone();
    let mut evaluations = prob.evals.get();
    let mut termination = first.termination.as_str().to_string();
    if contacts.iter().any(|c| !accepted(scale, c)) && prob.stopped.get().is_none() {
        // from further deterministic starts, each group of contacts that share joints (a
        // finger, mostly) takes the accepted placement closest to the given start
        // with a free object every contact moves with it: one group
        let groups = if free_object {
            vec![(
                (0..model.contacts.len()).collect(),
                (0..model.n_q()).collect(),
            )]
        } else {
            contact_groups(model)
        };
        type Choice = Option<(f64, Vec<f64>, Pose)>;
        let mut chosen: Vec<Choice> = vec![None; groups.len()];
        let take = |chosen: &mut Vec<Choice>, r: &Solved, cs: &[PlacedContact]| {
            let q = &r.q;
            for (g, (cts, joints)) in groups.iter().enumerate() {
                if !cts.iter().all(|&i| accepted(scale, &cs[i])) {
                    continue;
                }
                let d: f64 = joints.iter().map(|&k| (q[k] - start[k]).powi(2)).sum();
                if chosen[g].as_ref().is_none_or(|(best, _, _)| d < *best) {
                    chosen[g] = Some((d, joints.iter().map(|&k| q[k]).collect(), r.t_ab));
                }
            }
        };
        take(&mut chosen, &first, &contacts);
        // each group not placed from the given start is solved alone (its joints, its
        // contacts) from every further start
        let starts = further_starts(&prob, start, EXTRA_STARTS);
        prob.patience = 100;
        for (g, (cts, joints)) in groups.iter().enumerate() {
            if chosen[g].is_some() {
                continue;
            }
            prob.free = joints.clone();
            prob.active = cts.clone();
            for s in &starts {
                if prob.stopped.get().is_some() {
                    break;
                }
                let (p, r) = solve_from(prob, s);
                prob = p;
                let cs = assess(&prob, &r.q, &r.t_ab);
                take(&mut chosen, &r, &cs);
            }
        }
        evaluations = prob.evals.get();
        // the groups placed from some start, the others as the given start left them
        let mut q = first.q.clone();
        for ((_, joints), c) in groups.iter().zip(&chosen) {
            if let Some((_, v, t)) = c {
                for (&k, x) in joints.iter().zip(v) {
                    q[k] = *x;
                }
                // (a free object makes one group: its frame is that placement's)
                t_placed = *t;
            }
        }
        contacts = assess(&prob, &q, &t_placed);
        q0 = q;
        termination = format!(
            "{termination} from the given start without a placement; per group of contacts, the placement closest to it from {} deterministic starts",
            EXTRA_STARTS + 1
        );
    }
    let max_surface_distance = contacts
        .iter()
        .map(|c| c.surface_distance.abs())
        .fold(0.0, f64::max);
    let max_normal_error = contacts
        .iter()
        .filter_map(|c| c.normal_error)
        .fold(0.0, f64::max);
    let tol_d = 0.1 * SURFACE_TOLERANCE * scale;
    let stop = prob.stopped.get().unwrap_or(PlaceStop::Finished);
    if let Some(bad) = contacts.iter().find(|c| !accepted(scale, c)) {
        let hint = match stop {
            PlaceStop::Finished => {
                "try another `center`, start posture (`from_zero`) or object size"
            }
            _ => {
                "try another `center`, start posture (`from_zero`) or object size, or a larger budget"
            }
        };
        return Err(Error::Placement {
            contact: bad.name.clone(),
            stop_reason: stop.as_str(),
            message: format!(
                "no placement found: contact `{}` ends {:.4} mm from the {}'s surface (tolerance {:.1e} mm), normal error {} rad, link penetration {:.4} mm, joint clearance short by {:.4} mm, after {} evaluations ({}); {}; {hint}",
                bad.name,
                bad.surface_distance,
                shape.kind_name(),
                tol_d,
                bad.normal_error.map_or("-".into(), |e| format!("{e:.3e}")),
                bad.penetration,
                bad.clearance_violation,
                evaluations,
                termination,
                stop.describe(&budget)
            ),
        });
    }
    // the object's centre where the placement put it (moved only with a free object)
    let nd = planar_dims(kind);
    u0[..nd].copy_from_slice(&t_placed.p[..nd]);
    Ok(Placement {
        q0,
        u0,
        contacts,
        max_surface_distance,
        max_normal_error,
        evaluations,
        termination,
        stop,
        max_evaluations: budget.evaluations,
        time_limit: budget.time_limit.map(|t| t.as_secs_f64()),
        out_dir: None,
        solves: None,
    })
}

/// Starts tried after the given one when it leads to no placement (see [`place`]).
pub const EXTRA_STARTS: usize = 31;

struct Solved {
    q: Vec<f64>,
    /// The object frame reached.
    t_ab: Pose,
    /// The solver's stop in the last stage it ran.
    termination: LeastSquaresStop,
}

/// The two-stage solve from the absolute joint values `start`.
fn solve_from<'a>(mut prob: Problem<'a>, start: &[f64]) -> (Problem<'a>, Solved) {
    prob.base = start.to_vec();
    let mut z = prob.z_of(start);
    // continuation: put the fingertips on the surface with their normals first, then
    // push the links out of the object (the second stage starts where the first ended)
    let lm = LevenbergMarquardt::new(LeastSquaresOptions {
        ftol: 1e-15,
        xtol: 1e-15,
        gtol: 0.0,
        max_evaluations: prob.patience * (z.len() + 1),
        step_bound: 100.0,
    });
    // (a search already stopped by its budget runs no stage)
    let mut termination = LeastSquaresStop::Declined;
    for stage in 1..=2 {
        if prob.stopped.get().is_some() {
            break;
        }
        prob.stage = stage;
        // stopped by the budget, the solver returns its last accepted iterate
        let r = lm.minimize(&mut prob, z);
        z = r.x;
        termination = r.stop;
    }
    let q = prob.q_of(&z);
    let t_ab = prob.t_of(&z);
    (
        prob,
        Solved {
            q,
            t_ab,
            termination,
        },
    )
}

/// Per contact: surface distance, normal error and link penetration at absolute q and
/// the object frame t_ab.
fn assess(prob: &Problem<'_>, q0: &[f64], t_ab: &Pose) -> Vec<PlacedContact> {
    let kind = prob.model.kind;
    let shape = prob.shape;
    let inv = t_ab.inverse();
    let mut contacts = Vec::new();
    for (i, c) in prob.model.contacts.iter().enumerate() {
        let (h, pts) = prob.contact_geometry(i, q0);
        let p_b = inv.compose(&h).p;
        let (d, n_out) = shape.distance_and_normal(kind, p_b);
        let normal_error = prob.targets[i].normal_h.map(|n_h| {
            let want = t_ab.r.apply(n_out.map(|x| -x));
            let have = h.r.apply(n_h);
            let dot: f64 = (0..3).map(|k| want[k] * have[k]).sum();
            dot.clamp(-1.0, 1.0).acos()
        });
        let penetration = pts
            .iter()
            .map(|(p, _)| -shape.distance_and_normal(kind, point_in(&inv, *p)).0)
            .fold(0.0, f64::max);
        let clearance_violation = pts
            .iter()
            .filter(|(_, c)| *c > 0.0)
            .map(|(p, c)| c - shape.distance_and_normal(kind, point_in(&inv, *p)).0)
            .fold(0.0, f64::max);
        contacts.push(PlacedContact {
            name: c.name.clone(),
            surface_distance: d,
            normal_error,
            penetration,
            clearance_violation,
        });
    }
    contacts
}

/// Whether a contact is placed: within a tenth of the load check's tolerances (so the
/// written model loads), no link segment inside the object and every joint at its
/// clearance (to the same tolerance).
fn accepted(scale: f64, c: &PlacedContact) -> bool {
    accepted_within(scale, 0.1 * SURFACE_TOLERANCE, c)
}

/// [`accepted`] with the normal's tolerance `tol_n`, rad.
fn accepted_within(scale: f64, tol_n: f64, c: &PlacedContact) -> bool {
    let tol_d = 0.1 * SURFACE_TOLERANCE * scale;
    c.surface_distance.abs() <= tol_d
        && c.normal_error.is_none_or(|e| e <= tol_n)
        && c.penetration <= tol_d
        && c.clearance_violation <= tol_d
}

/// Contacts that share an actuated joint (directly or as a mimic joint's leader), grouped
/// with the union of their joints: each group's residuals depend on its joints alone.
fn contact_groups(model: &Model) -> Vec<(Vec<usize>, Vec<usize>)> {
    use graspc_codegen::model::JointValue;
    let joints_of = |i: usize| -> Vec<usize> {
        let mut v: Vec<usize> = model.contacts[i]
            .chain
            .iter()
            .filter_map(|j| match j.value {
                JointValue::Actuated(k) => Some(k),
                JointValue::Mimic { leader, .. } => Some(leader),
                JointValue::None => None,
            })
            .collect();
        v.sort_unstable();
        v.dedup();
        v
    };
    let mut groups: Vec<(Vec<usize>, Vec<usize>)> = Vec::new();
    for i in 0..model.contacts.len() {
        let js = joints_of(i);
        // merge every group that shares a joint with this contact
        let (mut hit, rest): (Vec<_>, Vec<_>) = groups
            .into_iter()
            .partition(|(_, gj)| gj.iter().any(|k| js.contains(k)));
        let mut cs = vec![i];
        let mut all = js;
        for (c, j) in hit.drain(..) {
            cs.extend(c);
            all.extend(j);
        }
        cs.sort_unstable();
        all.sort_unstable();
        all.dedup();
        groups = rest;
        groups.push((cs, all));
    }
    groups
}

/// `n` further starts, deterministic: the middle of the joint limits (less the margin),
/// then the points of a Halton sequence (bases the first primes) spread over the limits
/// (a continuous joint over (−π, π] about its given start value).
fn further_starts(prob: &Problem<'_>, start: &[f64], n: usize) -> Vec<Vec<f64>> {
    const PRIMES: [u32; 24] = [
        2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53, 59, 61, 67, 71, 73, 79, 83, 89,
    ];
    let radical_inverse = |mut i: u32, b: u32| {
        let (mut f, mut r) = (1.0, 0.0);
        while i > 0 {
            f /= f64::from(b);
            r += f * f64::from(i % b);
            i /= b;
        }
        r
    };
    let nq = start.len();
    let at = |k: usize, t: f64| {
        if prob.half[k].is_finite() {
            prob.mid[k] + prob.half[k] * (2.0 * t - 1.0)
        } else {
            start[k] + std::f64::consts::PI * (2.0 * t - 1.0)
        }
    };
    let mut out = vec![(0..nq).map(|k| at(k, 0.5)).collect::<Vec<f64>>()];
    for i in 1..n as u32 {
        out.push(
            (0..nq)
                .map(|k| at(k, radical_inverse(i, PRIMES[k % PRIMES.len()])))
                .collect(),
        );
    }
    out
}

/// The files of a placed model directory ([`placed_model`]).
#[derive(Debug, Clone)]
pub struct PlacedModel {
    /// `model.toml`: the source's, with the placed q0, u0 and shape, its first line
    /// [`PLACED_HEADER`].
    pub model_toml: String,
    /// The URDF copy's file name ([`urdf_copy_name`]).
    pub urdf_name: String,
    /// The URDF, copied, its mesh file names rewritten to the copies in [`Self::meshes`].
    pub urdf: String,
    /// The files to copy beside them, as (name in the placed directory, source): the
    /// mesh files the URDF names that resolve ([`crate::geometry::PackageRoots`]), as
    /// `meshes/K_NAME`, so the placed model loads with its meshes wherever it is written
    /// (a name that does not resolve is left as it is: the placed model warns about it as
    /// the source does), and the model's SRDF, as `srdf` names it there.
    pub copies: Vec<(String, PathBuf)>,
}

/// The first line of a placed `model.toml`; a tool that replaces a directory may trust
/// one that begins with it to be an earlier placement.
pub const PLACED_HEADER: &str = "# Placed by `graspc place`";

/// The first line of a model directory another command wrote from a model
/// (`design-synergy -o`, `preload -o`): a tool may replace a directory that begins with
/// it or with [`PLACED_HEADER`].
pub const WRITTEN_HEADER: &str = "# Written by `graspc";

/// The placed model: `model.toml` with the new q0, u0 and shape (contacts' {O} defaults
/// to {H} at the new start), and the URDF to copy beside it. Reads the model's files
/// (the URDF bounded by [`graspc_codegen::limits::MAX_FILE_BYTES`]); writes nothing.
pub fn placed_model(
    model: &Model,
    shape: Shape,
    p: &Placement,
    roots: &crate::geometry::PackageRoots,
) -> Result<PlacedModel, Error> {
    let header = format!(
        "{PLACED_HEADER} from {}: fingertips on a {} (largest surface distance {:.2e} mm, normal error {:.2e} rad).\n",
        model.name,
        shape.kind_name(),
        p.max_surface_distance,
        p.max_normal_error
    );
    model_copy(model, roots, PLACED_HEADER, &header, &mut |doc| {
        let arr = |v: &[f64]| toml_edit::Value::Array(v.iter().copied().collect());
        if let Some(h) = doc.get_mut("hand").and_then(|h| h.as_table_like_mut()) {
            set_like(h, "q0", arr(&p.q0));
        }
        if let Some(o) = doc.get_mut("object").and_then(|o| o.as_table_like_mut()) {
            set_like(o, "u0", arr(&p.u0));
            let planar = model.kind == Kind::Planar;
            let (radius, size, length) = match shape {
                Shape::Sphere { radius } => (Some(radius), None, None),
                Shape::Cylinder { radius, length } => {
                    (Some(radius), None, length.is_finite().then_some(length))
                }
                Shape::Box { size } => (
                    None,
                    Some(size[..if planar { 2 } else { 3 }].to_vec()),
                    None,
                ),
            };
            set_like(o, "shape", toml_edit::Value::from(shape.kind_name()));
            for (key, v) in [
                ("radius", radius.map(toml_edit::Value::from)),
                ("size", size.map(|s| arr(&s))),
                ("length", length.map(toml_edit::Value::from)),
            ] {
                match v {
                    Some(v) => set_like(o, key, v),
                    None => {
                        o.remove(key);
                    }
                }
            }
        }
        if let Some(cs) = doc
            .get_mut("contact")
            .and_then(|c| c.as_array_of_tables_mut())
        {
            for c in cs.iter_mut() {
                // {O} = {H} at the placed start; a prescribed object point was matched
                for k in ["object_xyz", "object_rpy", "gap"] {
                    c.remove(k);
                }
            }
        }
        Ok(())
    })
}

/// A copy of `model`'s directory with `model.toml` edited by `edit` (toml_edit, in
/// place: comments, key order and every value it does not touch stay byte for byte),
/// `header` as its first line (an earlier first line beginning with `replaces` is
/// replaced, not stacked), the URDF copied beside it (its meshes relocated, see
/// [`PlacedModel::copies`]) and the SRDF. Reads the model's files; writes nothing.
pub fn model_copy(
    model: &Model,
    roots: &crate::geometry::PackageRoots,
    replaces: &str,
    header: &str,
    edit: &mut dyn FnMut(&mut toml_edit::DocumentMut) -> Result<(), Error>,
) -> Result<PlacedModel, Error> {
    let src_file = model.dir.join("model.toml");
    let text = std::fs::read_to_string(&src_file).map_err(|e| Error::InputFile {
        file: src_file.clone(),
        message: format!("cannot read: {e}"),
    })?;
    let mut doc: toml_edit::DocumentMut =
        text.parse()
            .map_err(|e: toml_edit::TomlError| Error::InputFile {
                file: src_file.clone(),
                message: e.to_string(),
            })?;
    let urdf_name = urdf_copy_name(&model.urdf_file);
    set(
        doc.as_table_mut(),
        "urdf",
        toml_edit::Value::from(urdf_name.as_str()),
    );
    // the SRDF goes beside the URDF copy, under a name neither it nor model.toml has
    let srdf_copy_name = model.srdf_file.as_ref().map(|_| {
        let stem = urdf_name.trim_end_matches(".urdf");
        format!("{stem}.srdf")
    });
    if let Some(n) = &srdf_copy_name {
        set(
            doc.as_table_mut(),
            "srdf",
            toml_edit::Value::from(n.as_str()),
        );
    }
    edit(&mut doc)?;
    let mut body = doc.to_string();
    if body.starts_with(replaces) {
        body = body
            .split_once('\n')
            .map_or(String::new(), |(_, rest)| rest.to_string());
    }
    let urdf = graspc_codegen::limits::read_bounded(
        &model.urdf_file,
        graspc_codegen::limits::MAX_FILE_BYTES,
    )?;
    let (urdf, mut copies) = relocate_meshes(&urdf, roots);
    if let Some(srdf) = &model.srdf_file {
        copies.push((srdf_copy_name.clone().unwrap_or_default(), srdf.clone()));
    }
    Ok(PlacedModel {
        model_toml: header.to_string() + &body,
        urdf_name,
        urdf,
        copies,
    })
}

/// The URDF text with every `filename="…"` that resolves inside `roots` to an existing
/// file rewritten to `meshes/K_NAME` (K its order of first appearance, NAME the file's
/// own name), and the copies to make. Names with XML entities are left alone.
fn relocate_meshes(
    urdf: &str,
    roots: &crate::geometry::PackageRoots,
) -> (String, Vec<(String, PathBuf)>) {
    let mut out = String::with_capacity(urdf.len());
    let mut meshes: Vec<(String, PathBuf)> = Vec::new();
    let mut names: Vec<(String, String)> = Vec::new();
    let mut rest = urdf;
    while let Some(at) = rest.find("filename=") {
        let (head, tail) = rest.split_at(at + "filename=".len());
        out.push_str(head);
        let Some(quote) = tail.chars().next().filter(|c| *c == '"' || *c == '\'') else {
            rest = tail;
            continue;
        };
        let Some(end) = tail[1..].find(quote) else {
            rest = tail;
            continue;
        };
        let uri = &tail[1..1 + end];
        let new = match names.iter().find(|(u, _)| u == uri) {
            Some((_, n)) => Some(n.clone()),
            None => (!uri.contains('&'))
                .then(|| roots.resolve(uri).ok())
                .flatten()
                .and_then(|r| match r {
                    crate::geometry::Resolved::Found(p) if p.is_file() => Some(p),
                    _ => None,
                })
                .map(|path| {
                    let own = path
                        .file_name()
                        .and_then(|n| n.to_str())
                        .unwrap_or("mesh")
                        .to_string();
                    let n = format!("meshes/{}_{own}", meshes.len() + 1);
                    meshes.push((n.clone(), path.clone()));
                    names.push((uri.to_string(), n.clone()));
                    n
                }),
        };
        out.push(quote);
        out.push_str(new.as_deref().unwrap_or(uri));
        out.push(quote);
        rest = &tail[2 + end..];
    }
    out.push_str(rest);
    (out, meshes)
}

/// Set `key` of `t` to `v`, keeping the old value's place and its surrounding whitespace
/// and comment; a new key goes at the end.
fn set(t: &mut toml_edit::Table, key: &str, v: toml_edit::Value) {
    set_like(t, key, v);
}

/// Set `key` of the table-like `t` (a table or an inline table) to `v`, keeping the old
/// value's place and its surrounding whitespace and comment; a new key goes at the end.
pub fn set_like(t: &mut dyn toml_edit::TableLike, key: &str, mut v: toml_edit::Value) {
    match t.get_mut(key).and_then(|i| i.as_value_mut()) {
        Some(old) => {
            *v.decor_mut() = old.decor().clone();
            *old = v;
        }
        None => {
            t.insert(key, toml_edit::Item::Value(v));
        }
    }
}

/// The file name of the URDF copy in a placed model's directory: the source URDF's
/// file name with its extension replaced by `.urdf` (`hand.urdf` stays, `sub/model.toml`
/// becomes `model.urdf`, a name without a usable stem `hand.urdf`), so it never equals
/// the placed `model.toml`.
pub fn urdf_copy_name(urdf: &Path) -> String {
    match urdf.file_stem().and_then(|s| s.to_str()) {
        Some(stem) if !stem.is_empty() && !stem.starts_with('.') => format!("{stem}.urdf"),
        _ => "hand.urdf".into(),
    }
}
