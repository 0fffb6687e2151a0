//! Hostile inputs for the regulation's constrained step and its stops: grasps with many
//! nearly coincident contacts (many nearly parallel constraint rows, an unloaded grasp at
//! the friction cone's apex) must reach a target that `--vary kq` alone reaches, and a
//! stop at the iteration limit is never `converged`.

mod common;

use std::path::Path;
use std::process::Command;
use std::time::Duration;

use common::limits::{Measured, run_measured};
use serde_json::Value;

/// A regulation of these small models takes well under a second in release; the limit
/// only keeps a regression from hanging the suite.
const TIMEOUT: Duration = Duration::from_secs(60);

fn graspc(args: &[&str]) -> Measured {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_graspc"));
    cmd.args(args);
    let m = run_measured(&mut cmd, TIMEOUT);
    assert!(!m.timed_out, "graspc {args:?} timed out");
    m
}

fn json(m: &Measured) -> Value {
    serde_json::from_slice(&m.stdout)
        .unwrap_or_else(|e| panic!("JSON on stdout ({e}): {}", m.stderr_text()))
}

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .expect("an array")
        .iter()
        .map(|x| x.as_f64().expect("a number"))
        .collect()
}

fn matrix(v: &Value) -> Vec<Vec<f64>> {
    v.as_array().expect("rows").iter().map(numbers).collect()
}

fn list(v: &[f64]) -> String {
    v.iter().map(f64::to_string).collect::<Vec<_>>().join(",")
}

/// ‖A − B‖_F / ‖B‖_F.
fn rel_diff(a: &[Vec<f64>], b: &[Vec<f64>]) -> f64 {
    let (mut num, mut den) = (0.0, 0.0);
    for (ra, rb) in a.iter().zip(b) {
        for (x, y) in ra.iter().zip(rb) {
            num += (x - y) * (x - y);
            den += y * y;
        }
    }
    (num / den).sqrt()
}

/// rrr2d with `n` hard fingertip contacts (half per finger, μ 0.5), spread over ±0.05 rad
/// of the ball around each fingertip (graspc refuses two contacts in one frame), each
/// with the finger's stiffness shared (10 N/mm / (n / 2)), written beside a copy of
/// rrr2d's URDF. Unloaded at the start (σ = 0): every contact force is 0, the apex of
/// every friction cone.
fn many_contact_model(dir: &Path, n: usize) {
    let src = std::fs::read_to_string(common::model_dir("rrr2d").join("model.toml")).unwrap();
    let head = &src[..src.find("[[contact]]").expect("rrr2d has contacts")];
    let mut toml = head.to_string();
    let per = n / 2;
    let k = 10.0 / per as f64;
    for (finger, link, rpy) in [("a", "f1_l3", 0.0), ("b", "f2_l3", std::f64::consts::PI)] {
        for i in 0..per {
            // a point of the 25 mm ball around the fingertip, whose centre lies 25 mm
            // ahead of it along the last link (both fingers' x axes point at the ball)
            let a = (i as f64 - (per as f64 - 1.0) / 2.0) * (0.1 / per as f64);
            let (x, y) = (75.0 - 25.0 * a.cos(), 25.0 * a.sin());
            toml.push_str(&format!(
                "[[contact]]\nname = \"{finger}{i}\"\nlink = \"{link}\"\ntype = \"hard\"\n\
                 friction = 0.5\nstiffness = {k:?}\nxyz = [{x:?}, {y:?}, 0.0]\n\
                 rpy = [0.0, 0.0, {rpy:?}]\n\n"
            ));
        }
    }
    std::fs::write(dir.join("model.toml"), toml).unwrap();
    std::fs::copy(
        common::model_dir("rrr2d").join("rrr2d.urdf"),
        dir.join("rrr2d.urdf"),
    )
    .unwrap();
}

/// The many-contact model's own C_g at k_q = 350 as the target: `regulate` with the
/// default options (`--vary kq,sigma`, contact constraints on, since the model declares
/// friction) converges, its C_g is within the reported tolerance of the target, and
/// the answer re-solved by `compliance` at its k_q and σ is the same valid grasp.
fn reaches_its_own_compliance(n: usize) {
    let tmp = tempfile::tempdir().unwrap();
    // the directory's name is the model's: a valid identifier, unlike tempfile's
    let dir = tmp.path().join(format!("many{n}"));
    std::fs::create_dir(&dir).unwrap();
    many_contact_model(&dir, n);
    let model = dir.to_str().unwrap();
    let c = graspc(&["compliance", model, "--kq", "350", "--json"]);
    assert_eq!(c.code, Some(0), "{}", c.stderr_text());
    let c = json(&c);
    assert_eq!(c["valid"], true);
    let target = tmp.path().join("target.json");
    std::fs::write(&target, serde_json::to_string(&c["compliance"]).unwrap()).unwrap();
    let target_m = matrix(&c["compliance"]);

    let r = graspc(&[
        "regulate",
        model,
        "--target",
        target.to_str().unwrap(),
        "--json",
    ]);
    let out = json(&r);
    assert_eq!(
        (r.code, out["stop_reason"].as_str()),
        (Some(0), Some("converged")),
        "{n} contacts: {}",
        r.stderr_text()
    );
    assert_eq!(out["contact_constraints"], true);
    assert_eq!(out["valid"], true, "{n} contacts: {:?}", out["warnings"]);
    // a full-precision target: the exact-match tolerance (1e-10)
    let tol = out["tol"].as_f64().unwrap();
    assert!(tol <= 1e-10, "{tol}");
    let residual = out["compliance_residual"].as_f64().unwrap();
    assert!(residual <= tol, "{n} contacts: residual {residual} > {tol}");
    // the unweighted relative error of the returned C_g: the weighted metric scales
    // C_θθ by L², so the raw one may differ by that factor, far below 1e-6
    let answer = matrix(&out["compliance"]);
    let raw = rel_diff(&answer, &target_m);
    assert!(raw <= 1e-6, "{n} contacts: ‖C_g − C_des‖/‖C_des‖ = {raw}");
    // a reachable target is reached in a handful of iterations (`--vary kq` takes 4);
    // 50 leaves room for a different path, far below the 200 of the stall this guards
    let iters = out["outer_iterations"].as_u64().unwrap();
    assert!(iters <= 50, "{n} contacts: {iters} iterations");

    // the answer re-solved from its parameters: the same C_g, a valid grasp
    let kq = numbers(&out["state"]["kq"]);
    let sigma = numbers(&out["state"]["sigma"]);
    let again = graspc(&[
        "compliance",
        model,
        "--kq",
        &list(&kq),
        &format!("--sigma={}", list(&sigma)),
        "--json",
    ]);
    assert_eq!(again.code, Some(0), "{}", again.stderr_text());
    let again = json(&again);
    assert_eq!(again["valid"], true, "{:?}", again["warnings"]);
    // the same equilibrium solved twice from different starts: agreement to the inner
    // solver's accuracy (its relative tolerance is ≈1e-12; 1e-8 leaves a margin for
    // the conditioning of C_g = Φ_d*⁻¹ blocks)
    let d = rel_diff(&matrix(&again["compliance"]), &answer);
    assert!(d <= 1e-8, "{n} contacts: re-solved C_g differs by {d}");
    assert!(rel_diff(&matrix(&again["compliance"]), &target_m) <= 1e-6);
}

#[test]
fn fifty_fingertip_contacts_reach_their_own_compliance() {
    reaches_its_own_compliance(50);
}

#[test]
fn one_hundred_sixty_four_fingertip_contacts_reach_their_own_compliance() {
    // 164 contacts: 2·3 + 6·164 + 5·6 = 1 020 variables, at the 1 024 limit
    reaches_its_own_compliance(164);
}

/// A stop at the iteration limit is never `converged`, even when the state it stops at
/// lies within the tolerance that a target typed with few digits sets: the loop was
/// still moving, so its last state is not the closest one that tolerance describes.
#[test]
fn the_iteration_limit_is_not_convergence() {
    let target = "7.19,5.42,0.01,0,0.14,0";
    let limit = graspc(&[
        "regulate",
        "rrr2d",
        "--target",
        target,
        "--max-iter",
        "2",
        "--json",
    ]);
    let out = json(&limit);
    assert_eq!(
        out["stop_reason"],
        "iteration_limit",
        "{}",
        limit.stderr_text()
    );
    assert_eq!(out["outer_iterations"], 2);
    assert_eq!(out["error"]["kind"], "not_converged");
    assert_eq!(limit.code, Some(3), "exit status 3: did not converge");
    // the state it stopped at is within the printed-digits tolerance all the same
    let tol = out["tol"].as_f64().unwrap();
    assert!(tol > 0.2, "the printed digits' tolerance: {tol}");
    assert!(out["compliance_residual"].as_f64().unwrap() <= tol);

    // with the default limit the regulation ends by itself: the unloaded start sits at
    // both friction cones' apex, and the step no longer crawls along their curved bound
    // (200 iterations, then 745 with --max-iter 1000, before the constraint correction;
    // 8 since). 50 leaves room for a different path, far below the crawl's 200
    let full = graspc(&["regulate", "rrr2d", "--target", target, "--json"]);
    let out = json(&full);
    let iters = out["outer_iterations"].as_u64().unwrap();
    assert!(iters <= 50, "{iters} iterations: {}", full.stderr_text());
    assert_eq!(out["stop_reason"], "converged", "{}", full.stderr_text());
    assert_eq!(full.code, Some(0));
    assert!(out["compliance_residual"].as_f64().unwrap() <= out["tol"].as_f64().unwrap());
}
