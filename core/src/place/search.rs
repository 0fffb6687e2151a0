//! `graspc place --top K`: the placement as a grasp search. Every start of
//! [`super::place`]'s sequence — the given start, the middle of the joint limits, then the
//! points of a Halton sequence over them ([`super::EXTRA_STARTS`] in all after the given
//! one) — solves the whole problem (every contact, every joint, the object's centre with
//! `--free-object`). The solutions are de-duplicated, checked and ranked.
//!
//! - **Same solution**: every joint within [`SAME_JOINT`] (rad, or that fraction of the
//!   object's extent L for a prismatic joint) and the centres within [`SAME_JOINT`] L;
//!   of two, the better is kept.
//! - **Hard requirements** (a solution failing one is kept, ranked after every accepted
//!   one, with its reasons): every contact on the surface and its normal along the
//!   inward surface normal (the tolerances of `place`, so the written model loads); no
//!   link segment inside the object and every joint at its clearance (as `place`); and,
//!   where the URDF has collision geometry ([`crate::geometry`]): no link penetrating
//!   the object — the links rigidly joined to a contact's link may reach [`PATCH_DEPTH`]
//!   L into it (its pad, pressed), and are left out of `min_clearance` — and no
//!   link–link penetration beyond [`LINK_TOLERANCE`] L.
//! - **Score** = ε + [`POSTURE_WEIGHT`] × (−posture) + [`MARGIN_WEIGHT`] × margin, terms
//!   reported apart: ε the L1 wrench-space quality (Ferrari–Canny) of the contacts with
//!   unit normal force, their friction cones linearised by 8 edges, torques over L
//!   (dimensionless; 0 without force closure); posture the RMS over the joints of
//!   (q − mid-range)/half-range; margin the smallest distance of a joint to its nearest
//!   limit over its half-range (1 at mid-range, 0 on a limit).

use graspc_codegen::Model;
use graspc_codegen::kinematics::Pose;
use graspc_codegen::shape::Shape;
use nalgebra::DVector;
use serde::Serialize;

use super::{
    Budget, EXTRA_STARTS, PlaceStop, Placement, accepted_within, assess, further_starts,
    planar_dims, problem, solve_from,
};
use crate::errors::Error;
use crate::geometry::HandGeometry;
use crate::geometry::collide;

/// Two solutions are one when every joint differs by less than this (rad, about 3°; for
/// a prismatic joint, this fraction of L) and the centres by less than this fraction of
/// L: a grasp that is a continuum of solutions (a free object, more joints than
/// contact conditions) is listed as distinct postures, not as the starts' neighbours.
pub const SAME_JOINT: f64 = 0.05;

/// How deep a link that carries a contact may reach into the object (its pad, pressed),
/// as a fraction of the object's extent L; every other link keeps out of it.
pub const PATCH_DEPTH: f64 = 0.02;

/// Link–link penetration tolerated, as a fraction of L (the collision queries' rounding
/// on meshes of f32 vertices, far below it).
pub const LINK_TOLERANCE: f64 = 1e-6;

/// Weight of the posture term in the score.
pub const POSTURE_WEIGHT: f64 = 0.1;

/// Weight of the joint-limit margin in the score.
pub const MARGIN_WEIGHT: f64 = 0.1;

/// Friction-cone edges of the score's ε.
pub const CONE_EDGES: usize = 8;

/// What the search checks and returns.
#[derive(Debug, Clone, Default)]
pub struct SearchOptions {
    /// Solutions returned (at least 1).
    pub top: usize,
    /// The hand's collision geometry, when its URDF has any.
    pub geometry: Option<HandGeometry>,
    /// The largest angle, rad, between a contact's `pad_axis` and the inward surface
    /// normal in an accepted solution ([`DEFAULT_NORMAL_TOLERANCE`] by default). A given
    /// normal (and a soft contact's z) always keeps the tolerance of `place`, which the
    /// written model's load check needs.
    pub normal_tolerance: f64,
}

/// The default of [`SearchOptions::normal_tolerance`]: `place`'s tolerance on a given
/// normal, a tenth of the load check's 1e-3 rad.
pub const DEFAULT_NORMAL_TOLERANCE: f64 = 0.1 * graspc_codegen::model::SURFACE_TOLERANCE;

/// One penetration of a solution.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Collision {
    /// A link.
    pub a: String,
    /// Another link, or `object`.
    pub b: String,
    /// Penetration depth, mm (beyond what is tolerated: a contact link's patch).
    pub depth: f64,
}

/// The score's terms.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ScoreTerms {
    /// ε_L1 of the contacts' linearised friction cones (dimensionless).
    pub epsilon: f64,
    /// RMS of (q − mid-range)/half-range over the joints.
    pub posture: f64,
    /// Smallest (distance to the nearest limit)/half-range over the joints with limits.
    pub limit_margin: f64,
}

/// One solution of the search.
#[derive(Debug, Clone, Serialize)]
pub struct Solution {
    /// 1 for the best.
    pub rank: usize,
    /// Whether it meets every hard requirement.
    pub accepted: bool,
    /// The requirements it fails (empty when accepted).
    pub rejected_because: Vec<String>,
    /// Absolute joint values, the model's `joints` order.
    pub q: Vec<f64>,
    /// The object's centre in {A}, mm.
    pub object_center: Vec<f64>,
    /// The score (higher is better).
    pub score: f64,
    /// Its terms.
    pub score_terms: ScoreTerms,
    /// Largest |surface distance| of a contact, mm.
    pub max_surface_distance: f64,
    /// Largest angle between a contact normal and the inward surface normal, rad.
    pub max_normal_error: f64,
    /// Smallest link–object (contact links excepted) or link–link distance, mm, negative
    /// when penetrating; null without collision geometry.
    pub min_clearance: Option<f64>,
    /// Its penetrations.
    pub collisions: Vec<Collision>,
    /// The start (0: the given one) it was first reached from.
    pub start: usize,
    /// The placement, for writing the model.
    #[serde(skip)]
    pub placement: Placement,
}

/// The result of a search.
#[derive(Debug, Clone, Serialize)]
pub struct Search {
    /// The best solutions first, at most `top` (accepted ones before the others).
    pub solutions: Vec<Solution>,
    /// Distinct solutions found.
    pub distinct: usize,
    /// Starts solved from.
    pub starts: usize,
    /// Residual evaluations.
    pub evaluations: usize,
    /// Why it ended.
    pub stop: PlaceStop,
    /// Link pairs checked against each other (0 without collision geometry).
    pub checked_link_pairs: usize,
    /// What the geometry could not provide.
    pub warnings: Vec<String>,
}

/// Search `model`'s placements on `shape` at `center` (see the module's documentation).
pub fn search(
    model: &Model,
    shape: Shape,
    center: &[f64],
    start: &[f64],
    free_object: bool,
    budget: Budget,
    opts: &SearchOptions,
) -> Result<Search, Error> {
    crate::analysis::require_hull("the placement search (it ranks grasps by ε)")?;
    let kind = model.kind;
    let (mut prob, u0) = problem(model, shape, center, start, free_object, budget);
    // a pad may stay turned within the tolerance asked (a hundredth inside it, so that
    // the solution the solver stops at passes the check); at the default it must face
    // along the normal exactly, as a given normal does
    if opts.normal_tolerance > DEFAULT_NORMAL_TOLERANCE {
        prob.pad_dead_zone = 0.99 * opts.normal_tolerance;
    }
    let scale = prob.scale;
    let colliders = match &opts.geometry {
        Some(g) => Some((g, collide::colliders(model, g)?)),
        None => None,
    };
    let mut warnings: Vec<String> = opts
        .geometry
        .iter()
        .flat_map(|g| g.warnings.iter().cloned())
        .collect();
    if let Some((_, c)) = &colliders {
        warnings.extend(c.warnings().iter().cloned());
    }
    let mut starts = vec![start.to_vec()];
    starts.extend(further_starts(&prob, start, EXTRA_STARTS));
    let mut found: Vec<Solution> = Vec::new();
    let mut tried = 0;
    for (si, s) in starts.iter().enumerate() {
        if prob.stopped.get().is_some() {
            break;
        }
        tried += 1;
        let (p, r) = solve_from(prob, s);
        prob = p;
        let nd = planar_dims(kind);
        let centre: Vec<f64> = r.t_ab.p[..nd].to_vec();
        let same = |x: &Solution| {
            x.q.iter().zip(&r.q).enumerate().all(|(k, (a, b))| {
                let unit = if model.prismatic[k] { scale } else { 1.0 };
                (a - b).abs() < SAME_JOINT * unit
            }) && x
                .object_center
                .iter()
                .zip(&centre)
                .all(|(a, b)| (a - b).abs() < SAME_JOINT * scale)
        };
        let contacts = assess(&prob, &r.q, &r.t_ab);
        let mut reasons = Vec::new();
        for (i, c) in contacts.iter().enumerate() {
            let mc = &model.contacts[i];
            let pad = mc.normal.is_none() && mc.pad_axis.is_some();
            let tol_n = if pad {
                opts.normal_tolerance
            } else {
                DEFAULT_NORMAL_TOLERANCE
            };
            if !accepted_within(scale, tol_n, c) {
                reasons.push(format!(
                    "contact `{}` is not placed (surface distance {:.3e} mm, normal error {}, link-segment penetration {:.3e} mm, joint clearance short by {:.3e} mm)",
                    c.name,
                    c.surface_distance,
                    c.normal_error.map_or("-".into(), |e| format!("{e:.3e} rad")),
                    c.penetration,
                    c.clearance_violation
                ));
            }
        }
        let mut collisions = Vec::new();
        let mut min_clearance = None;
        if let Some((g, col)) = &colliders {
            let q_rel: Vec<f64> = r.q.iter().zip(&model.q0).map(|(a, b)| a - b).collect();
            let contact_links: Vec<&str> = model.contacts.iter().map(|c| c.link.as_str()).collect();
            let mut lo = f64::INFINITY;
            for c in col.object(g, model, &q_rel, &shape, &r.t_ab) {
                let on_contact = contact_links.iter().any(|l| col.rigidly_joined(l, &c.a));
                let allowed = if on_contact {
                    PATCH_DEPTH * scale
                } else {
                    lo = lo.min(c.distance);
                    0.0
                };
                if -c.distance > allowed + LINK_TOLERANCE * scale {
                    collisions.push(Collision {
                        a: c.a,
                        b: c.b,
                        depth: -c.distance,
                    });
                }
            }
            for c in col.links(g, model, &q_rel) {
                lo = lo.min(c.distance);
                if -c.distance > LINK_TOLERANCE * scale {
                    collisions.push(Collision {
                        a: c.a,
                        b: c.b,
                        depth: -c.distance,
                    });
                }
            }
            min_clearance = lo.is_finite().then_some(lo);
        }
        for c in &collisions {
            reasons.push(format!(
                "`{}` penetrates `{}` by {:.3} mm",
                c.a, c.b, c.depth
            ));
        }
        let terms = ScoreTerms {
            epsilon: epsilon(&prob, &r.q, &r.t_ab),
            posture: posture(&prob, &r.q),
            limit_margin: margin(&prob, &r.q),
        };
        let score =
            terms.epsilon - POSTURE_WEIGHT * terms.posture + MARGIN_WEIGHT * terms.limit_margin;
        let max_surface_distance = contacts
            .iter()
            .map(|c| c.surface_distance.abs())
            .fold(0.0, f64::max);
        let max_normal_error = contacts
            .iter()
            .filter_map(|c| c.normal_error)
            .fold(0.0, f64::max);
        let mut u = u0.clone();
        u[..nd].copy_from_slice(&centre);
        let accepted_now = reasons.is_empty();
        // of two solutions that are one, the better (accepted first, then by score)
        if let Some(k) = found.iter().position(same) {
            let old = &found[k];
            if (old.accepted, old.score) >= (accepted_now, score) {
                continue;
            }
            found.remove(k);
        }
        found.push(Solution {
            rank: 0,
            accepted: accepted_now,
            rejected_because: reasons,
            q: r.q.clone(),
            object_center: centre,
            score,
            score_terms: terms,
            max_surface_distance,
            max_normal_error,
            min_clearance,
            collisions,
            start: si,
            placement: Placement {
                q0: r.q.clone(),
                u0: u,
                contacts: contacts.clone(),
                max_surface_distance,
                max_normal_error,
                evaluations: prob.evals.get(),
                termination: r.termination.as_str().to_string(),
                stop: PlaceStop::Finished,
                max_evaluations: budget.evaluations,
                time_limit: budget.time_limit.map(|t| t.as_secs_f64()),
                out_dir: None,
                solves: None,
            },
        });
    }
    let distinct = found.len();
    found.sort_by(|a, b| {
        b.accepted
            .cmp(&a.accepted)
            .then(b.score.total_cmp(&a.score))
            .then(a.start.cmp(&b.start))
    });
    found.truncate(opts.top.max(1));
    let stop = prob.stopped.get().unwrap_or(PlaceStop::Finished);
    for (i, s) in found.iter_mut().enumerate() {
        s.rank = i + 1;
        s.placement.evaluations = prob.evals.get();
        s.placement.stop = stop;
    }
    Ok(Search {
        solutions: found,
        distinct,
        starts: tried,
        evaluations: prob.evals.get(),
        stop,
        checked_link_pairs: colliders
            .as_ref()
            .map_or(0, |(_, c)| c.checked_pairs().len()),
        warnings,
    })
}

/// ε_L1 of the contacts at absolute q and object frame `t_ab`: primitive wrenches of unit
/// normal force along the inward surface normal at each fingertip point, the cone of
/// its μ (0 without one) by [`CONE_EDGES`] edges, torques about the object's centre
/// over L.
fn epsilon(prob: &super::Problem<'_>, q: &[f64], t_ab: &Pose) -> f64 {
    let model = prob.model;
    let planar = model.kind == graspc_codegen::model::Kind::Planar;
    let inv = t_ab.inverse();
    let l = prob.scale;
    let mut wrenches: Vec<DVector<f64>> = Vec::new();
    for (i, c) in model.contacts.iter().enumerate() {
        let (h, _) = prob.contact_geometry(i, q);
        let p_b = inv.compose(&h).p;
        let (_, n_out) = prob.shape.distance_and_normal(model.kind, p_b);
        let n = t_ab.r.apply(n_out.map(|x| -x));
        let r = [0, 1, 2].map(|k| h.p[k] - t_ab.p[k]);
        let mu = c.friction.unwrap_or(0.0);
        let dirs = crate::analysis::cone_edges(n, mu, planar, CONE_EDGES);
        for f in dirs {
            let m = [
                r[1] * f[2] - r[2] * f[1],
                r[2] * f[0] - r[0] * f[2],
                r[0] * f[1] - r[1] * f[0],
            ];
            wrenches.push(if planar {
                DVector::from_vec(vec![f[0], f[1], m[2] / l])
            } else {
                DVector::from_vec(vec![f[0], f[1], f[2], m[0] / l, m[1] / l, m[2] / l])
            });
        }
    }
    let n = if planar { 3 } else { 6 };
    crate::analysis::hull_radius(&wrenches, n).map_or(0.0, |(r, _)| r)
}

/// RMS of (q − mid)/half over the joints with limits (0 without any).
fn posture(prob: &super::Problem<'_>, q: &[f64]) -> f64 {
    let v: Vec<f64> = (0..q.len())
        .filter(|&k| prob.half[k].is_finite())
        .map(|k| full_half(prob, k).map_or(0.0, |h| (q[k] - prob.mid[k]) / h))
        .collect();
    if v.is_empty() {
        return 0.0;
    }
    (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt()
}

/// Smallest (distance to the nearest limit)/half-range (1 without limits).
fn margin(prob: &super::Problem<'_>, q: &[f64]) -> f64 {
    (0..q.len())
        .filter_map(|k| full_half(prob, k).map(|h| 1.0 - (q[k] - prob.mid[k]).abs() / h))
        .fold(1.0, f64::min)
}

/// The joint's full half-range (the limits', not less the search's margin).
fn full_half(prob: &super::Problem<'_>, k: usize) -> Option<f64> {
    prob.model.joint_limits[k]
        .map(|(lo, hi)| 0.5 * (hi - lo))
        .filter(|h| *h > 0.0)
}
