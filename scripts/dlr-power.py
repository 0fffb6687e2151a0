#!/usr/bin/env python3
"""Place the DLR/HIT Hand II power grasp of models/dlr_hit_ii (NOTES.md, "Grasp"): a ball
resting on the palm plane x = 0 of {A}, the distal pads of the chosen fingers touching its
far side, and check it to first order.

The placement is a damped Gauss-Newton least squares (Levenberg-Marquardt, numerical
Jacobian) over the ball centre and every joint: each chosen finger's distal phalanx (a
zero-thickness segment, as the model's links) tangent to the sphere at an interior point,
the other phalanges and the fingers without contact at least 0.5 mm outside it, every joint
--margin inside its URDF limits, the centre on the palm (x = radius), weak preferences for
the centre's y, z and the middle flexion, and a soft condition that each pad's inward
normal lies within --align of the force the equal-flexion synergy gives a single contact
with the ball held (the line through the contact and X = 2M - B: B the proximal joint, M
the midpoint of the middle and distal joints, from tau_2 = tau_3 with j4 a mimic of j3).
The first-order check solves the linearised equilibrium (contacts 30 N/mm, k_q = 250
N*mm/rad on every joint, the ball free) for a small synergy step and reports each
contact's normal force and friction usage |f_t| / (mu f_n), opening any contact that pulls.
graspc's own solver is the check that counts: run `graspc compliance DIR/dlr_hit_ii` at the
start and with `--kq 250 --sigma 0.6`.

Kinematics come from the model's URDF (read by scripts/dlr-screen.py's functions,
independently of graspc). Run from anywhere with the CasADi venv's python (numpy):

  "$(scripts/casadi-env | tail -n 1)" scripts/dlr-power.py -o /tmp/placed

(the defaults are the shipped placement: radius 44, index/middle/ring).
"""

import argparse
import importlib.util
import os
import re
import shutil

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
_spec = importlib.util.spec_from_file_location("dlr_screen", os.path.join(HERE, "dlr-screen.py"))
scr = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(scr)
J = scr.load_joints(scr.URDF)
FING = scr.FINGERS
def frames(f, q1, q2, q3):
    """link frames (pos, R) for l2, l3, l4 and tip pos in {A}"""
    xyz, rot = J[f+"_j1"]
    R = rot @ scr.rot_z(np.array(q1)); p = xyz.copy()
    out = {}
    for name, q, lk in ((f+"_j2", q2, "l2"), (f+"_j3", q3, "l3"), (f+"_j4", q3, "l4"), (f+"_tip_joint", None, "tip")):
        xyz, rot = J[name]
        p = p + R @ xyz; R = R @ rot
        if q is not None: R = R @ scr.rot_z(np.array(q))
        out[lk] = (p.copy(), R.copy())
    return out

LIM = {1: (-np.radians(15), np.radians(15)), 2: (0.0, np.radians(85)), 3: (0.0, np.radians(65))}
LEN = {"l2": 55.0, "l3": 25.0, "l4": 25.0}
def segs(f, q):
    fr = frames(f, *q)
    p2, R2 = fr["l2"]; p3, R3 = fr["l3"]; p4, R4 = fr["l4"]; pt, _ = fr["tip"]
    return {"l2": (p2, p3, R2), "l3": (p3, p4, R3), "l4": (p4, pt, R4)}
def closest(a, b, c):
    ab = b - a; t = np.dot(c - a, ab) / np.dot(ab, ab)
    return t, a + t * ab
LAB = []
def residuals(x, spec):
    LAB.clear()
    # x = [cx, cy, cz, 15 q]
    c = x[:3]; R = spec["R"]; r = []
    for i, f in enumerate(FING):
        q = x[3 + 3 * i: 6 + 3 * i]
        S = segs(f, q)
        for lk in ("l2", "l3", "l4"):
            a, b, _ = S[lk]
            t, p = closest(a, b, c)
            tc = np.clip(t, 0, 1); d = np.linalg.norm(a + tc * (b - a) - c)
            want = spec["touch"][f]
            if lk in want:
                lo, hi = want[lk]
                r.append(10 * (np.linalg.norm(p - c) - R)); LAB.append(f+lk+'tan')
                r.append(10 * max(0, lo - t) + 10 * max(0, t - hi)); LAB.append(f+lk+'t')
            else:
                r.append(3 * max(0, R + spec["clear"] - d)); LAB.append(f+lk+'clear')
        if f in spec.get("align", {}):
            a2, _, R2 = S["l2"]; a3 = S["l3"][0]; a4 = S["l4"][0]
            X = 2 * 0.5 * (a3 + a4) - a2
            a, b, _ = S["l4"]; t, p = closest(a, b, c)
            u = (p - X) / np.linalg.norm(p - X)
            if np.dot(np.cross(p - a2, u), R2[:, 2]) < 0: u = -u
            n = (c - p) / np.linalg.norm(c - p)
            r.append(spec["walign"] * max(0.0, np.cos(np.radians(spec["align"][f])) - n @ u)); LAB.append(f + "align")
        for k in range(3):
            lo, hi = LIM[k + 1]; mg = float(os.environ.get("MARGIN", "0.07")); lo += mg; hi -= mg
            r.append(30 * (max(0, lo - q[k]) + max(0, q[k] - hi))); LAB.append(f+'lim'+str(k))
        # weak posture preference
        for k, v in enumerate(spec["pref"][f]):
            if v is not None: r.append(spec["wpref"] * (q[k] - v)); LAB.append(f+'pref'+str(k))
    r.append(10 * (c[0] - spec["cx"]) if spec.get("cx") is not None else 0.0); LAB.append('cx')
    for k, v in enumerate(spec.get("cpref", [None]*3)):
        if v is not None: r.append(spec.get("wc", 0.05) * (c[k] - v)); LAB.append('cpref'+str(k))
    # thumb base/joints outside ball
    return np.array(r)
def lm(x, spec, iters=300):
    lam = 1e-2
    r = residuals(x, spec); cost = r @ r
    for it in range(iters):
        Jm = np.empty((len(r), len(x)))
        for k in range(len(x)):
            dx = np.zeros_like(x); dx[k] = 1e-6
            Jm[:, k] = (residuals(x + dx, spec) - r) / 1e-6
        A = Jm.T @ Jm; g = Jm.T @ r
        while True:
            step = np.linalg.solve(A + lam * np.diag(np.diag(A) + 1e-9), -g)
            xn = x + step; rn = residuals(xn, spec); cn = rn @ rn
            if cn < cost:
                x, r, cost = xn, rn, cn; lam = max(lam / 3, 1e-9); break
            lam *= 4
            if lam > 1e8: return x, cost
        if cost < 1e-22 or np.linalg.norm(step) < 1e-13: break
    return x, cost
def report(x, spec):
    c = x[:3]; R = spec["R"]
    for i, f in enumerate(FING):
        q = x[3 + 3 * i: 6 + 3 * i]; S = segs(f, q); s = []
        for lk in ("l2", "l3", "l4"):
            a, b, _ = S[lk]; t, p = closest(a, b, c); tc = np.clip(t, 0, 1)
            s.append(f"{lk}: t={t:.2f} line-gap={np.linalg.norm(p-c)-R:.1f} seg-gap={np.linalg.norm(a+tc*(b-a)-c)-R:.1f}")
        print(f, np.degrees(q).round(1), " | ".join(s))

def contacts_of(x, spec, palm=True):
    c = x[:3]; R = spec["R"]; out = []
    for i, f in enumerate(FING):
        q = x[3 + 3 * i: 6 + 3 * i]; S = segs(f, q)
        for lk in ("l2", "l3", "l4"):
            a, b, Rl = S[lk]
            t, p = closest(a, b, c)
            d = np.linalg.norm(p - c)
            gap = d - R
            if lk in spec["touch"][f] or (0 < t < 1 and gap < spec.get("opengap", 0)):
                n = Rl.T @ ((c - p) / d)
                out.append(dict(name=f"{f}_{ {'l2':'prox','l3':'mid','l4':'dist'}[lk]}", link=f"{f}_{lk}",
                                s=t * np.linalg.norm(b - a), n=n, gap=(gap if gap > 1e-3 else 0.0), p=p, nA=(c-p)/d))
    if palm:
        gap = c[0] - R
        out.append(dict(name="palm", link="palm", s=None, xyz=[0.0, c[1], c[2]], n=np.array([1.0, 0, 0]), gap=max(gap, 0), p=np.array([0, c[1], c[2]]), nA=np.array([1.0,0,0])))
    return out
def write(x, spec, d, palm=True, kq=150.0, kc=30.0, mu=0.5, S=0.5, uni=True):
    os.makedirs(d, exist_ok=True)
    shutil.copy(scr.URDF, d)
    q = x[3:]
    cs = contacts_of(x, spec, palm)
    used = [f for f in FING if any(ct["link"].startswith(f + "_") for ct in cs)]
    qi = [3 * FING.index(f) + k for f in used for k in range(3)]
    L = ['kind = "spatial"', 'urdf = "dlr_hit_ii.urdf"', 'urdf_length_unit = "m"', 'root_link = "palm"', "", "[hand]",
         "joints = [" + ", ".join(f'"{f}_j{k}"' for f in used for k in (1, 2, 3)) + "]",
         "q0 = [" + ", ".join(f"{q[i]:.12f}" for i in qi) + "]", "", "[object]",
         f"u0 = [{x[0]:.12f}, {x[1]:.12f}, {x[2]:.12f}, 0.0, 0.0, 0.0]", 'shape = "sphere"', f"radius = {spec['R']}", "",
         "[stiffness]", f"kq = {kq}", "kq_min = 100.0", "kq_max = 400.0", "", "[synergy]", 'names = ["close"]',
         "matrix = [" + ", ".join(f"[{0.0 if k == 1 else S}]" for f in used for k in (1, 2, 3)) + "]",
         "sigma_min = [-0.12]", "sigma_max = [1.6]", ""]
    for ct in cs:
        xyz = ct.get("xyz") or [ct["s"], 0.0, 0.0]
        L += ["[[contact]]", f'name = "{ct["name"]}"', f'link = "{ct["link"]}"', 'type = "hard"', f"friction = {mu}",
              f"stiffness = {kc}", "xyz = [" + ", ".join(f"{v:.12f}" for v in xyz) + "]",
              "normal = [" + ", ".join(f"{v:.12f}" for v in ct["n"]) + "]"]
        if uni: L += ["unilateral = true", f"gap = {ct['gap']:.12f}"]
        L.append("")
    open(f"{d}/model.toml", "w").write("\n".join(L))
    return cs

LINKIDX = {"l2": 0, "l3": 1, "l4": 2}
def cpoint(q, f, link, s):
    fr = frames(f, *q); p, R = fr[link]; return p + R[:, 0] * s
def skew(r): return np.array([[0, -r[2], r[1]], [r[2], 0, -r[0]], [-r[1], r[0], 0]])
def linear(x, spec, cs, kq=250.0, kc=30.0, dsig=0.6, S=0.5, mu=0.5, verbose=False):
    c = x[:3]; q = x[3:]; n = len(cs)
    Jc = []; Wt = []; N = []
    for ct in cs:
        Jm = np.zeros((3, 15))
        if ct["link"] != "palm":
            f, lk = ct["link"].split("_"); i = FING.index(f)
            for k in range(3):
                qq = q[3*i:3*i+3].copy(); qq[k] += 1e-6
                Jm[:, 3*i+k] = (cpoint(qq, f, lk, ct["s"]) - cpoint(q[3*i:3*i+3], f, lk, ct["s"])) / 1e-6
        Jc.append(Jm); r = ct["p"] - c; Wt.append(np.hstack([np.eye(3), -skew(r)])); N.append(ct["nA"])
    Sv = np.array([0.0 if k == 0 else S for f in FING for k in range(3)])
    closed = np.array([ct["gap"] == 0.0 for ct in cs])
    hist = []
    for it in range(30):
        A = np.zeros((21, 21)); b = np.zeros(21)
        A[:15, :15] = kq * np.eye(15); b[:15] = kq * Sv * dsig
        for i in range(n):
            if not closed[i]: continue
            B = np.hstack([Jc[i], -Wt[i]])  # p = B [dq; du] - g n
            Gi = np.vstack([Jc[i].T, -Wt[i].T])  # contributions: J^T f to joint rows, -(W f) to object rows
            A += Gi @ (kc * B) ; b += Gi @ (kc * cs[i]["gap"] * N[i])
        # rows: joints: J^T f + kq dq = kq S dsig ; object: -W f = 0 (sign irrelevant)
        sol = np.linalg.solve(A, b); dq, du = sol[:15], sol[15:]
        F = []; pen = []
        for i in range(n):
            p = np.hstack([Jc[i], -Wt[i]]) @ sol
            pen.append(N[i] @ p - cs[i]["gap"])
            F.append(kc * (p - cs[i]["gap"] * N[i]) if closed[i] else np.zeros(3))
        fn = np.array([N[i] @ F[i] for i in range(n)])
        new = closed.copy()
        for i in range(n):
            if closed[i] and fn[i] < -1e-9: new[i] = False
            if not closed[i] and pen[i] > 1e-9: new[i] = True
        if (new == closed).all(): break
        key = tuple(new)
        if key in hist:  # switch worst only
            break
        hist.append(key); closed = new
    res = []
    for i in range(n):
        ft = np.linalg.norm(F[i] - fn[i] * N[i])
        res.append((cs[i]["name"], closed[i], fn[i], ft / (mu * fn[i]) if closed[i] and fn[i] > 0 else None, pen[i]))
    return res, du, dq


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--radius", type=float, default=44.0, help="ball radius, mm")
    ap.add_argument("--centre", default="3,-75", help="preferred ball centre y,z in {A}, mm (x = radius: on the palm)")
    ap.add_argument("--fingers", default="index,middle,ring", help="fingers whose distal pad touches the ball")
    ap.add_argument("--j3", type=float, default=0.8, help="preferred middle flexion, rad")
    ap.add_argument("--margin", type=float, default=0.075, help="joint-limit margin at the start, rad")
    ap.add_argument("--align", type=float, default=20.0, help="largest angle between a pad's normal and its held-ball force, deg (soft)")
    ap.add_argument("--walign", type=float, default=5.0, help="weight of that soft condition")
    ap.add_argument("-o", "--out", help="write the placed model here (DIR/dlr_hit_ii)")
    a = ap.parse_args()
    os.environ["MARGIN"] = str(a.margin)
    R = a.radius; yc, zc = (float(v) for v in a.centre.split(","))
    fingers = a.fingers.split(",")
    TS = {"l2": (0.15, 0.9), "l3": (0.05, 0.95), "l4": (0.1, 0.97)}
    touch = {f: ({"l4": TS["l4"]} if f in fingers else {}) for f in FING}
    pref = {f: [0.0, None, a.j3] for f in FING}; pref["thumb"] = [0.0, 0.2, 0.2]
    spec = dict(R=R, clear=0.5, cx=R, cpref=[R, yc, zc], wpref=0.3, touch=touch, pref=pref,
                opengap=1.0, align={f: a.align for f in fingers}, walign=a.walign)
    q0 = [0.0, 0.2, 0.2] + [0.0, 1.2, a.j3] * 4
    x, _ = lm(np.array([R, yc, zc] + q0, float), spec, 250)
    sp2 = dict(spec, wc=1e-5, wpref=1e-5); x, _ = lm(x, sp2, 100)
    x[0] = R  # on the palm plane exactly (the placement holds it to its tolerance)
    r = residuals(x, sp2)
    eq = max(abs(r[i]) * (1 if "tan" in LAB[i] else 1e-3) for i in range(len(r))
             if "pref" not in LAB[i] and "align" not in LAB[i])
    print(f"placement: largest tangency/limit residual {eq:.2e}, centre {np.round(x[:3], 3)}")
    report(x, spec)
    cs = contacts_of(x, spec, palm=True)
    for ct in cs:
        if ct["name"] == "palm": ct["gap"] = 0.0
    res, du, dq = linear(x, spec, cs, dsig=0.02)
    print("first order (held k_q = 250, dsigma = 0.02), ball moves", np.round(du[:3], 4), "mm")
    for t in res:
        print(f"  {t[0]:12s} closed {t[1]} f_n {t[2]:8.4f} N usage {None if t[3] is None else round(t[3], 3)}")
    if a.out:
        d = os.path.join(a.out, "dlr_hit_ii")
        write(x, spec, d)
        txt = open(d + "/model.toml").read()
        txt = re.sub(r'(name = "palm"[\s\S]*?gap = )\S+', r"\g<1>0.0", txt)
        open(d + "/model.toml", "w").write(txt)
        print("wrote", d)


if __name__ == "__main__":
    main()
