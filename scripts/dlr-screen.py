#!/usr/bin/env python3
"""Held-ball screening of DLR/HIT Hand II grasps of a sphere (models/dlr_hit_ii/NOTES.md,
"Physical validity").

A necessary condition for a physical loaded grasp under the equal-flexion synergy, in the
approximation where the ball and the joints are held (the contact springs are much stiffer
than the fingers, so a loaded finger barely moves): the synergy's joint torques
tau = (0, t2, t3) per finger (abduction unloaded) give the fingertip force f = J^-T tau,
J the 3x3 fingertip Jacobian with j4 folded into the j3 column. A fingertip contact then
pushes inside mu = 0.5 only if f lies within atan(mu) of the inward surface normal.

For every finger, postures on a grid over the joint limits are kept when the DH tip lies on
the sphere (within --tol mm), the distal phalanx points into the ball, and the proximal and
middle phalanges (zero-thickness segments, as the model's links) stay outside it. Two
questions are asked:

  tips   For ball centres on a grid: which fingers have a posture inside the cone (usage
         |f_t| / (mu f_n) below --umax), and, for centres where four or five fingers do,
         the smallest net force |sum f| / sum |f| over combinations of those postures
         (a fingertip-only grasp with the ball free needs it near 0).
  palm   The ball resting on the palm plane x = 0 of {A} (centre x = R): the same, plus a
         palm contact taking -sum f; reported is its friction usage (below 1 needed) and
         the moment left unbalanced, |M| / (R sum |f|).

Kinematics are read from the model's URDF (independently of graspc). Run with the CasADi
venv's python (it has numpy), e.g.

  "$(scripts/casadi-env | tail -n 1)" scripts/dlr-screen.py palm --radius 35
  "$(scripts/casadi-env | tail -n 1)" scripts/dlr-screen.py tips --torque-ratio 0.5
"""

import argparse
import os
import xml.etree.ElementTree as ET

import numpy as np

FINGERS = ["thumb", "index", "middle", "ring", "little"]
MU = 0.5
HERE = os.path.dirname(os.path.abspath(__file__))
URDF = os.path.join(HERE, "..", "models", "dlr_hit_ii", "dlr_hit_ii.urdf")


def rpy_matrix(r, p, y):
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return rz @ ry @ rx


def load_joints(path):
    joints = {}
    for j in ET.parse(path).getroot().findall("joint"):
        o = j.find("origin")
        xyz = np.array([float(v) for v in o.get("xyz").split()]) * 1000.0  # m -> mm
        joints[j.get("name")] = (xyz, rpy_matrix(*[float(v) for v in o.get("rpy").split()]))
    return joints


def rot_z(t):
    c, s = np.cos(t), np.sin(t)
    r = np.zeros(t.shape + (3, 3))
    r[..., 0, 0], r[..., 0, 1], r[..., 1, 0], r[..., 1, 1], r[..., 2, 2] = c, -s, s, c, 1.0
    return r


def finger_points(joints, f, q1, q2, q3):
    """Origins of j2 (= j1), j3, j4 and the tip in {A}, vectorised over the postures."""
    xyz, rot = joints[f + "_j1"]
    frame = np.einsum("ij,...jk->...ik", rot, rot_z(q1))
    pos = np.broadcast_to(xyz, q1.shape + (3,)).copy()
    points = []
    for name, q in ((f + "_j2", q2), (f + "_j3", q3), (f + "_j4", q3), (f + "_tip_joint", None)):
        xyz, rot = joints[name]
        pos = pos + np.einsum("...ij,j->...i", frame, xyz)
        frame = np.einsum("...ij,jk->...ik", frame, rot)
        if q is not None:
            frame = np.einsum("...ij,...jk->...ik", frame, rot_z(q))
        points.append(pos.copy())
    return points


def postures(joints, torque):
    deg = np.radians
    g = np.meshgrid(deg(np.linspace(-15, 15, 7)), deg(np.linspace(0, 85, 35)),
                    deg(np.linspace(0, 65, 27)), indexing="ij")
    q = [x.ravel() for x in g]
    out = {}
    for f in FINGERS:
        base, p3, p4, tip = finger_points(joints, f, *q)
        cols = []
        for k in range(3):
            qk = [x.copy() for x in q]
            qk[k] = qk[k] + 1e-6
            cols.append((finger_points(joints, f, *qk)[3] - tip) / 1e-6)
        jt = np.transpose(np.stack(cols, axis=-1), (0, 2, 1))  # J^T
        singular = np.abs(np.linalg.det(jt)) < 1e-3
        jt[singular] = np.eye(3)
        force = np.linalg.solve(jt, np.broadcast_to(torque, (len(q[0]), 3))[..., None])[..., 0]
        force[singular] = np.nan
        out[f] = (base, p3, p4, tip, force)
    return out


def segment_distance(a, b, c):
    ab = b - a
    t = np.clip(np.einsum("...i,...i", c - a, ab) / np.einsum("...i,...i", ab, ab), 0.0, 1.0)
    return np.linalg.norm(a + t[..., None] * ab - c, axis=-1)


def in_cone(data, f, c, radius, umax, tol, clearance):
    base, p3, p4, tip, force = data[f]
    r = np.linalg.norm(tip - c, axis=-1)
    ok = np.abs(r - radius) < tol
    ok &= segment_distance(base, p3, c) > radius + clearance
    ok &= segment_distance(p3, p4, c) > radius + clearance
    n_out = (tip - c) / r[:, None]
    ok &= np.einsum("ij,ij->i", tip - p4, n_out) <= 0.0
    fn = -np.einsum("ij,ij->i", force, n_out)
    ft = np.linalg.norm(force + fn[:, None] * n_out, axis=-1)
    with np.errstate(invalid="ignore", divide="ignore"):
        ok &= (fn > 0) & (ft < umax * MU * fn)
    return np.nonzero(ok)[0]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("mode", choices=["tips", "palm"])
    ap.add_argument("--radius", type=float, default=35.0, help="ball radius, mm")
    ap.add_argument("--torque-ratio", type=float, default=1.0,
                    help="t3 / t2 of the held-joint synergy torques (1: equal k_q and S)")
    ap.add_argument("--umax", type=float, default=0.9, help="largest friction usage kept")
    ap.add_argument("--tol", type=float, default=1.5, help="tip-to-sphere tolerance, mm")
    ap.add_argument("--clearance", type=float, default=1.0, help="inner phalanges, mm")
    ap.add_argument("--step", type=float, default=5.0, help="centre grid step, mm")
    ap.add_argument("--samples", type=int, default=1500, help="combinations per centre")
    ap.add_argument("--show", type=int, default=8)
    a = ap.parse_args()
    # 75 N.mm: k_q = 250 N.mm/rad times the loaded reference change 0.3 rad (S = 1/2, dsigma 0.6)
    torque = np.array([0.0, 75.0, 75.0 * a.torque_ratio])
    data = postures(load_joints(URDF), torque)
    rng = np.random.default_rng(0)
    s = a.step
    if a.mode == "palm":
        centres = [np.array([a.radius, y, z]) for y in np.arange(-60, 60 + s / 2, s)
                   for z in np.arange(-230, -20 + s / 2, s)]
    else:
        centres = [np.array([x, y, z]) for x in np.arange(-10, 120 + s / 2, s)
                   for y in np.arange(-60, 60 + s / 2, s) for z in np.arange(-230, -20 + s / 2, s)]
    counts = {4: 0, 5: 0}
    found = []
    for c in centres:
        sets = {f: in_cone(data, f, c, a.radius, a.umax, a.tol, a.clearance) for f in FINGERS}
        fingers = [f for f in FINGERS if len(sets[f]) > 0]
        if len(fingers) < 4:
            continue
        counts[len(fingers)] += 1
        best = None
        for _ in range(a.samples):
            pick = {f: sets[f][rng.integers(len(sets[f]))] for f in fingers}
            forces = [data[f][4][pick[f]] for f in fingers]
            net = np.sum(forces, axis=0)
            total = sum(np.linalg.norm(x) for x in forces)
            moment = sum(np.cross(data[f][3][pick[f]] - c, data[f][4][pick[f]]) for f in fingers)
            if a.mode == "palm":
                palm = -net  # the palm's force on the ball, along +x when it pushes
                if palm[0] <= 0:
                    continue
                usage = np.hypot(palm[1], palm[2]) / (MU * palm[0])
                left = np.linalg.norm(moment + np.cross([-a.radius, 0.0, 0.0], palm)) / (a.radius * total)
                score = (usage, left)
            else:
                score = (np.linalg.norm(net) / total, np.linalg.norm(moment) / (a.radius * total))
            if best is None or score[0] < best[0][0]:
                best = (score, net)
        if best is not None:
            found.append((best[0], c, fingers, best[1]))
    print(f"{a.mode}: radius {a.radius} mm, torque ratio {a.torque_ratio}, usage < {a.umax}: "
          f"{counts[5]} centres with five fingers in the cone, {counts[4]} with four")
    found.sort(key=lambda t: t[0][0])
    label = "palm friction usage" if a.mode == "palm" else "|net force| / sum |f|"
    for (first, second), c, fingers, net in found[: a.show]:
        print(f"  centre {np.round(c, 1)}  {'+'.join(fingers)}  {label} {first:.2f}  "
              f"moment left {second:.2f}  net fingertip force {np.round(net, 2)} N")


if __name__ == "__main__":
    main()
