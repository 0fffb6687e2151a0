#!/usr/bin/env python3
"""Independent CasADi cross-check of graspc's grasp equilibrium E(phi) and Phi*.

Shares no code with the Rust generator: it reads model.toml with tomllib and the
URDF with xml.etree.ElementTree, builds E(phi) in CasADi SX from the definitions of
docs/model-format.md / docs/design.md, and takes Phi* = dE/dphi from casadi.jacobian.

Usage:
  graspc_casadi.py info  --model DIR
  graspc_casadi.py eval  --model DIR --points IN.json --out OUT.json
  graspc_casadi.py gen-c --model DIR --out-dir DIR

Only stdlib + casadi + numpy.
"""

import argparse
import json
import math
import os
import sys
import tomllib
import xml.etree.ElementTree as ET

import casadi as ca
import numpy as np


class ModelError(Exception):
    """Invalid or unreadable model input."""


# --------------------------------------------------------------------------------------
# small helpers (work for SX and DM alike)


def _floats(value, n, what):
    if not isinstance(value, list) or len(value) != n:
        raise ModelError(f"{what}: expected a list of {n} numbers, got {value!r}")
    out = []
    for v in value:
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise ModelError(f"{what}: expected numbers, got {v!r}")
        out.append(float(v))
    return out


def _number(value, what):
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ModelError(f"{what}: expected a number, got {value!r}")
    return float(value)


def _num_or_list(value, n, what):
    if isinstance(value, list):
        return _floats(value, n, what)
    return [_number(value, what)] * n


def rot_x(a):
    c, s = ca.cos(a), ca.sin(a)
    return ca.vertcat(ca.horzcat(1, 0, 0), ca.horzcat(0, c, -s), ca.horzcat(0, s, c))


def rot_y(a):
    c, s = ca.cos(a), ca.sin(a)
    return ca.vertcat(ca.horzcat(c, 0, s), ca.horzcat(0, 1, 0), ca.horzcat(-s, 0, c))


def rot_z(a):
    c, s = ca.cos(a), ca.sin(a)
    return ca.vertcat(ca.horzcat(c, -s, 0), ca.horzcat(s, c, 0), ca.horzcat(0, 0, 1))


def rot_rpy(r, p, y):
    return ca.mtimes([rot_z(y), rot_y(p), rot_x(r)])


def rot_axis(axis, th):
    """Rotation about the unit vector `axis` (numbers) by th (Rodrigues)."""
    ax, ay, az = axis
    K = ca.DM([[0.0, -az, ay], [az, 0.0, -ax], [-ay, ax, 0.0]])
    K2 = ca.mtimes(K, K)
    return ca.DM.eye(3) + ca.sin(th) * K + (1 - ca.cos(th)) * K2


def hom(R, p):
    return ca.vertcat(ca.horzcat(R, ca.reshape(p, 3, 1)), ca.horzcat(0, 0, 0, 1))


def trans(x, y, z):
    return hom(ca.DM.eye(3), ca.vertcat(x, y, z))


def hom_inv(T):
    R = T[0:3, 0:3]
    p = T[0:3, 3]
    return hom(R.T, -ca.mtimes(R.T, p))


def xyz_rpy(xyz, rpy):
    return hom(rot_rpy(*rpy), ca.DM(xyz))


# --------------------------------------------------------------------------------------
# URDF


class Joint:
    def __init__(self, name, jtype, parent, child, xyz, rpy, axis, mimic):
        self.name = name
        self.type = jtype
        self.parent = parent
        self.child = child
        self.xyz = xyz
        self.rpy = rpy
        self.axis = axis
        self.mimic = mimic  # (leader, multiplier, offset) or None


def _attr_floats(el, attr, n, default, what):
    if el is None or el.get(attr) is None:
        return list(default)
    parts = el.get(attr).split()
    try:
        vals = [float(x) for x in parts]
    except ValueError:
        raise ModelError(f"{what}: {attr}=\"{el.get(attr)}\" is not {n} numbers")
    if len(vals) != n or not all(math.isfinite(v) for v in vals):
        raise ModelError(f"{what}: {attr}=\"{el.get(attr)}\" is not {n} finite numbers")
    return vals


def parse_urdf(path, scale):
    try:
        root = ET.parse(path).getroot()
    except FileNotFoundError:
        raise ModelError(f"URDF file not found: {path}")
    except (ET.ParseError, OSError) as e:
        raise ModelError(f"cannot read URDF {path}: {e}")
    if root.tag != "robot":
        raise ModelError(f"URDF {path}: root element is <{root.tag}>, expected <robot>")
    links = []
    for l in root.findall("link"):
        n = l.get("name")
        if not n:
            raise ModelError(f"URDF {path}: <link> without a name")
        if n in links:
            raise ModelError(f"URDF {path}: duplicate link '{n}'")
        links.append(n)
    joints = {}
    by_child = {}
    for j in root.findall("joint"):
        name = j.get("name")
        jtype = j.get("type")
        what = f"URDF joint '{name}'"
        if not name:
            raise ModelError(f"URDF {path}: <joint> without a name")
        if name in joints:
            raise ModelError(f"URDF {path}: duplicate joint '{name}'")
        if jtype not in ("revolute", "continuous", "prismatic", "fixed"):
            raise ModelError(f"{what}: unsupported type '{jtype}'")
        pe, ce = j.find("parent"), j.find("child")
        if pe is None or ce is None or not pe.get("link") or not ce.get("link"):
            raise ModelError(f"{what}: needs <parent link> and <child link>")
        parent, child = pe.get("link"), ce.get("link")
        for l in (parent, child):
            if l not in links:
                raise ModelError(f"{what}: unknown link '{l}'")
        if child in by_child:
            raise ModelError(f"URDF {path}: link '{child}' has two parent joints")
        o = j.find("origin")
        xyz = [v * scale for v in _attr_floats(o, "xyz", 3, (0, 0, 0), what)]
        rpy = _attr_floats(o, "rpy", 3, (0, 0, 0), what)
        axis = _attr_floats(j.find("axis"), "xyz", 3, (1, 0, 0), what)
        nrm = math.sqrt(sum(a * a for a in axis))
        if jtype != "fixed":
            if nrm < 1e-12:
                raise ModelError(f"{what}: zero axis")
            axis = [a / nrm for a in axis]
        mimic = None
        m = j.find("mimic")
        if m is not None and jtype != "fixed":
            leader = m.get("joint")
            if not leader:
                raise ModelError(f"{what}: <mimic> without joint attribute")
            try:
                mult = float(m.get("multiplier", "1"))
                off = float(m.get("offset", "0"))
            except ValueError:
                raise ModelError(f"{what}: <mimic> multiplier/offset not numbers")
            mimic = (leader, mult, off)
        joints[name] = Joint(name, jtype, parent, child, xyz, rpy, axis, mimic)
        by_child[child] = name
    roots = [l for l in links if l not in by_child]
    if len(roots) != 1:
        raise ModelError(f"URDF {path}: expected exactly one root link, found {roots}")
    # cycle check
    for l in links:
        seen = set()
        cur = l
        while cur in by_child:
            if cur in seen:
                raise ModelError(f"URDF {path}: kinematic loop at link '{cur}'")
            seen.add(cur)
            cur = joints[by_child[cur]].parent
    return links, joints, by_child, roots[0]


# --------------------------------------------------------------------------------------
# model


class Model:
    pass


def load_model(model_dir):
    model_dir = os.path.abspath(model_dir)
    if not os.path.isdir(model_dir):
        raise ModelError(f"model directory not found: {model_dir}")
    tpath = os.path.join(model_dir, "model.toml")
    try:
        with open(tpath, "rb") as fh:
            t = tomllib.load(fh)
    except FileNotFoundError:
        raise ModelError(f"model.toml not found in {model_dir}")
    except (tomllib.TOMLDecodeError, OSError, UnicodeDecodeError) as e:
        raise ModelError(f"cannot parse {tpath}: {e}")

    M = Model()
    M.name = os.path.basename(model_dir.rstrip("/"))
    M.kind = t.get("kind")
    if M.kind not in ("planar", "spatial"):
        raise ModelError(f"{tpath}: kind must be \"planar\" or \"spatial\", got {M.kind!r}")
    planar = M.kind == "planar"
    M.n_u = 3 if planar else 6
    if not isinstance(t.get("urdf"), str):
        raise ModelError(f"{tpath}: `urdf` (a path) is required")
    unit = t.get("urdf_length_unit", "m")
    if unit not in ("m", "mm"):
        raise ModelError(f"{tpath}: urdf_length_unit must be \"m\" or \"mm\", got {unit!r}")
    scale = 1000.0 if unit == "m" else 1.0
    links, joints, by_child, urdf_root = parse_urdf(os.path.join(model_dir, t["urdf"]), scale)
    root_link = t.get("root_link", urdf_root)
    if root_link not in links:
        raise ModelError(f"{tpath}: root_link '{root_link}' is not a URDF link")

    hand = t.get("hand")
    if not isinstance(hand, dict):
        raise ModelError(f"{tpath}: [hand] table is required")
    qn = hand.get("joints")
    if not isinstance(qn, list) or not qn or not all(isinstance(x, str) for x in qn):
        raise ModelError(f"{tpath}: [hand].joints must be a non-empty list of joint names")
    if len(set(qn)) != len(qn):
        raise ModelError(f"{tpath}: [hand].joints has duplicates")
    for jn in qn:
        if jn not in joints:
            raise ModelError(f"{tpath}: [hand].joints: '{jn}' is not a URDF joint")
        if joints[jn].type == "fixed":
            raise ModelError(f"{tpath}: [hand].joints: '{jn}' is a fixed joint")
        if joints[jn].mimic is not None:
            raise ModelError(f"{tpath}: [hand].joints: '{jn}' is a mimic joint")
    n_q = len(qn)
    q0 = _floats(hand.get("q0"), n_q, f"{tpath}: [hand].q0")
    for j in joints.values():
        if j.type != "fixed" and j.mimic is None and j.name not in qn:
            # neither actuated nor mimic: held at theta = 0
            print(f"graspc_casadi: warning: URDF joint '{j.name}' is movable but neither in "
                  f"[hand].joints nor a mimic joint; holding it at 0", file=sys.stderr)
        if j.mimic is not None and j.mimic[0] not in joints:
            raise ModelError(f"URDF joint '{j.name}': mimic leader '{j.mimic[0]}' unknown")

    obj = t.get("object")
    if not isinstance(obj, dict):
        raise ModelError(f"{tpath}: [object] table is required")
    u0 = _floats(obj.get("u0"), M.n_u, f"{tpath}: [object].u0")

    st = t.get("stiffness")
    if not isinstance(st, dict) or "kq" not in st:
        raise ModelError(f"{tpath}: [stiffness].kq is required")
    kq0 = _num_or_list(st["kq"], n_q, f"{tpath}: [stiffness].kq")

    syn = t.get("synergy")
    if not isinstance(syn, dict) or "matrix" not in syn:
        raise ModelError(f"{tpath}: [synergy].matrix is required")
    Sm = syn["matrix"]
    if not isinstance(Sm, list) or len(Sm) != n_q:
        raise ModelError(f"{tpath}: [synergy].matrix must have {n_q} rows (one per joint)")
    if not Sm or not isinstance(Sm[0], list) or not Sm[0]:
        raise ModelError(f"{tpath}: [synergy].matrix rows must be non-empty lists")
    n_s = len(Sm[0])
    S = np.array([_floats(r, n_s, f"{tpath}: [synergy].matrix row") for r in Sm])
    if np.linalg.matrix_rank(S) != n_s:
        raise ModelError(f"{tpath}: [synergy].matrix is not of full column rank")
    # soft synergies (Gabiccini et al. 2011): the synergy z is compliant about the
    # commanded sigma, K_sigma (sigma - z) = eta; absent = rigid (z = sigma)
    ksig = None
    if "stiffness" in syn:
        ksig = _num_or_list(syn["stiffness"], n_s, f"{tpath}: [synergy].stiffness")
        if not all(math.isfinite(k) and k > 0 for k in ksig):
            raise ModelError(f"{tpath}: [synergy].stiffness must be positive and finite")
    # locked joints: infinite joint stiffness, q_k = (S z)_k
    locked = hand.get("locked", [])
    if not isinstance(locked, list) or not all(isinstance(x, str) and x in qn for x in locked):
        raise ModelError(f"{tpath}: [hand].locked must list joints of [hand].joints")
    M.ksig = ksig
    M.locked = [jn in locked for jn in qn]

    contacts = t.get("contact")
    if not isinstance(contacts, list) or not contacts:
        raise ModelError(f"{tpath}: at least one [[contact]] is required")

    M.links, M.joints, M.by_child, M.urdf_root = links, joints, by_child, urdf_root
    M.root_link = root_link
    M.qnames, M.q0, M.n_q, M.u0, M.kq0, M.S, M.n_s = qn, q0, n_q, u0, kq0, S, n_s
    M.unit_scale = scale

    sel_table = {
        ("planar", "hard"): [0, 1],
        ("planar", "complete"): [0, 1, 5],
        ("spatial", "hard"): [0, 1, 2],
        ("spatial", "soft"): [0, 1, 2, 5],
        ("spatial", "complete"): [0, 1, 2, 3, 4, 5],
    }
    M.contacts = []
    names = set()
    for i, c in enumerate(contacts):
        w = f"{tpath}: contact #{i + 1}"
        if not isinstance(c, dict):
            raise ModelError(f"{w}: not a table")
        nm = c.get("name")
        if not isinstance(nm, str) or not nm:
            raise ModelError(f"{w}: `name` required")
        if nm in names:
            raise ModelError(f"{w}: duplicate contact name '{nm}'")
        names.add(nm)
        w = f"{tpath}: contact '{nm}'"
        if c.get("link") not in links:
            raise ModelError(f"{w}: link {c.get('link')!r} is not a URDF link")
        ctype = c.get("type")
        if (M.kind, ctype) not in sel_table:
            raise ModelError(f"{w}: type {ctype!r} not allowed for a {M.kind} model")
        sel = sel_table[(M.kind, ctype)]
        if "stiffness" not in c:
            raise ModelError(f"{w}: `stiffness` required")
        if isinstance(c["stiffness"], list):
            k = _floats(c["stiffness"], len(sel), f"{w}: stiffness list")
        else:
            kt = _number(c["stiffness"], f"{w}: stiffness")
            k = []
            for s in sel:
                if s < 3:
                    k.append(kt)
                else:
                    if "rotational_stiffness" not in c:
                        raise ModelError(f"{w}: rotational_stiffness required for type {ctype}")
                    k.append(_number(c["rotational_stiffness"], f"{w}: rotational_stiffness"))
        xyz = _floats(c.get("xyz", [0.0, 0.0, 0.0]), 3, f"{w}: xyz")
        rpy = _floats(c.get("rpy", [0.0, 0.0, 0.0]), 3, f"{w}: rpy")
        oxyz = c.get("object_xyz")
        orpy = c.get("object_rpy")
        if oxyz is not None or orpy is not None:
            oxyz = _floats(oxyz if oxyz is not None else [0.0, 0.0, 0.0], 3, f"{w}: object_xyz")
            orpy = _floats(orpy if orpy is not None else [0.0, 0.0, 0.0], 3, f"{w}: object_rpy")
        normal = c.get("normal")
        if normal is not None:
            normal = _floats(normal, 2 if M.kind == "planar" else 3, f"{w}: normal")
        # unilateral contacts (docs/model-format.md): f = a K_c (p - g n_sel), a in {0, 1}
        # a chart parameter after R_ref; g >= 0 the initial gap along the normal
        unilateral = c.get("unilateral", False)
        if not isinstance(unilateral, bool):
            raise ModelError(f"{w}: `unilateral` must be true or false")
        gap = _number(c.get("gap", 0.0), f"{w}: gap")
        if unilateral:
            if not (gap >= 0.0 and math.isfinite(gap)):
                raise ModelError(f"{w}: a unilateral contact's gap must be finite and >= 0")
            if normal is None and ctype != "soft":
                raise ModelError(f"{w}: a unilateral contact needs its `normal`")
            if ctype == "complete":
                raise ModelError(f"{w}: a complete contact cannot be unilateral")
        M.contacts.append(dict(name=nm, link=c["link"], type=ctype, sel=sel, k=k,
                               xyz=xyz, rpy=rpy, oxyz=oxyz, orpy=orpy, normal=normal,
                               unilateral=unilateral, gap=gap))
    M.n_c = sum(len(c["sel"]) for c in M.contacts)
    M.n_uni = sum(1 for c in M.contacts if c["unilateral"])
    M.kc = [k for c in M.contacts for k in c["k"]]
    return M


# --------------------------------------------------------------------------------------
# kinematics


def joint_value(M, jname, qabs, depth=0):
    """theta of joint jname given qabs = q0 + q (list of per-joint expressions)."""
    j = M.joints[jname]
    if j.type == "fixed":
        return 0
    if j.mimic is None:
        if jname in M.qnames:
            return qabs[M.qnames.index(jname)]
        return 0  # movable joint neither actuated nor mimic: held at zero
    if depth > len(M.joints):
        raise ModelError(f"URDF joint '{jname}': mimic loop")
    leader, mult, off = j.mimic
    lv = joint_value(M, leader, qabs, depth + 1)
    # Unit conversion of a metric URDF: theta_f[mm] = sf*(m*theta_l/sl + o), with s = 1000
    # for prismatic joints (lengths) and 1 for angles. For mm URDFs or revolute joints
    # this is exactly theta = m*theta_l + o.
    sf = M.unit_scale if j.type == "prismatic" else 1.0
    lj = M.joints[leader]
    sl = M.unit_scale if lj.type == "prismatic" else 1.0
    return sf * (mult * lv / sl + off)


def joint_transform(j, th):
    T = hom(rot_rpy(*j.rpy), ca.DM(j.xyz))
    if j.type in ("revolute", "continuous"):
        Mo = hom(rot_axis(j.axis, th), ca.DM.zeros(3, 1))
    elif j.type == "prismatic":
        Mo = hom(ca.DM.eye(3), ca.DM(j.axis) * th)
    else:
        return T
    return ca.mtimes(T, Mo)


def fk_urdf_root(M, link, qabs):
    """T_root_link, root = URDF root."""
    chain = []
    cur = link
    while cur in M.by_child:
        jn = M.by_child[cur]
        chain.append(jn)
        cur = M.joints[jn].parent
    T = ca.DM.eye(4)
    for jn in reversed(chain):
        T = ca.mtimes(T, joint_transform(M.joints[jn], joint_value(M, jn, qabs)))
    return T


def fk(M, link, qabs):
    """T_A_link with {A} the frame of root_link."""
    T = fk_urdf_root(M, link, qabs)
    if M.root_link != M.urdf_root:
        T = ca.mtimes(hom_inv(fk_urdf_root(M, M.root_link, qabs)), T)
    return T


def chart_rotation(w):
    """The local rotation chart of docs/model-format.md:
    R(w) = Rz(wz/2) Ry(wy/2) Rx(wx) Ry(wy/2) Rz(wz/2)."""
    return ca.mtimes([rot_z(w[2] / 2), rot_y(w[1] / 2), rot_x(w[0]), rot_y(w[1] / 2),
                      rot_z(w[2] / 2)])


def start_chart(M):
    """R_ref at the start: u0's angles as Rx(alpha) Ry(beta) Rz(gamma), row-major (9);
    empty for planar models."""
    if M.kind == "planar":
        return []
    a, b, g = M.u0[3:6]
    R = np.array(ca.mtimes([rot_x(a), rot_y(b), rot_z(g)]))
    return [float(x) for x in R.ravel()]


def start_params(M):
    """All chart parameters at the start: R_ref (start_chart), then each unilateral
    contact's state, closed (1) where its gap is 0, open (0) across a gap (the cross-check
    passes graspc's chart with every point, so this default is for `info` only)."""
    return start_chart(M) + [0.0 if c["gap"] > 0.0 else 1.0
                             for c in M.contacts if c["unilateral"]]


def start_u(M):
    """phi's u at the start: u0 with the rotation coordinates 0 (spatial)."""
    return list(M.u0) if M.kind == "planar" else list(M.u0[0:3]) + [0.0, 0.0, 0.0]


def T_AB(M, u, chart):
    """T_AB(u) for the chart parameters `chart` (R_ref row-major; unused for planar)."""
    if M.kind == "planar":
        return ca.mtimes(trans(u[0], u[1], 0), hom(rot_z(u[2]), ca.DM.zeros(3, 1)))
    R_ref = ca.reshape(chart, 3, 3).T  # row-major -> matrix
    return ca.mtimes(trans(u[0], u[1], u[2]),
                     hom(ca.mtimes(chart_rotation(u[3:6]), R_ref), ca.DM.zeros(3, 1)))


def vee_rho(R):
    D = 0.5 * (R - R.T)
    return ca.vertcat(D[2, 1], D[0, 2], D[1, 0])


def check_planar(M):
    if M.kind != "planar":
        return
    qabs = [ca.DM(v) for v in M.q0]
    for jn, j in M.joints.items():
        if j.type == "fixed":
            continue
        actuated = jn in M.qnames or j.mimic is not None
        if not actuated:
            continue
        Tp = fk(M, j.parent, qabs)
        Tj = ca.mtimes(Tp, hom(rot_rpy(*j.rpy), ca.DM(j.xyz)))
        a = np.array(ca.mtimes(Tj[0:3, 0:3], ca.DM(j.axis))).ravel()
        if j.type in ("revolute", "continuous"):
            if abs(a[0]) > 1e-9 or abs(a[1]) > 1e-9:
                raise ModelError(f"planar model: joint '{jn}' axis {a} is not parallel to z of {{A}}")
        elif abs(a[2]) > 1e-9:
            raise ModelError(f"planar model: prismatic joint '{jn}' axis {a} not in the x-y plane")


def strain(M, q, u, chart):
    """p(q, u; R_ref): stacked selected contact strains."""
    return strain_and_translations(M, q, u, chart)[0]


def strain_and_translations(M, q, u, chart):
    """p(q, u; R_ref) and, per contact, the full translational strain R_o^T (p_h - p_o)."""
    qabs = [M.q0[i] + q[i] for i in range(M.n_q)]
    q00 = [ca.DM(v) for v in M.q0]
    TAB = T_AB(M, u, chart)
    TAB0_inv = hom_inv(T_AB(M, ca.DM(start_u(M)), ca.DM(start_chart(M))))
    parts = []
    lins = []
    for c in M.contacts:
        THl = xyz_rpy(c["xyz"], c["rpy"])
        TH = ca.mtimes(fk(M, c["link"], qabs), THl)
        if c["oxyz"] is not None:
            TBO = xyz_rpy(c["oxyz"], c["orpy"])
        else:
            TBO = ca.evalf(ca.mtimes([TAB0_inv, fk(M, c["link"], q00), THl]))
        TO = ca.mtimes(TAB, TBO)
        Ro, po = TO[0:3, 0:3], TO[0:3, 3]
        Rh, ph = TH[0:3, 0:3], TH[0:3, 3]
        full = ca.vertcat(ca.mtimes(Ro.T, ph - po), vee_rho(ca.mtimes(Ro.T, Rh)))
        parts.append(full[c["sel"]])
        lins.append(full[0:3])
    return ca.vertcat(*parts), lins


def contact_normals(M):
    """Each contact's inward unit normal in its {O} (docs/design.md, "Physical validity"):
    the model's `normal`; soft contacts +z of {O}; otherwise the unit vector from the
    contact point towards the object origin {B}."""
    q00 = [ca.DM(v) for v in M.q0]
    TAB0_inv = hom_inv(T_AB(M, ca.DM(start_u(M)), ca.DM(start_chart(M))))
    out = []
    for c in M.contacts:
        if c["normal"] is not None:
            n = np.zeros(3)
            n[: len(c["normal"])] = c["normal"]
        elif c["type"] == "soft":
            n = np.array([0.0, 0.0, 1.0])
        else:
            if c["oxyz"] is not None:
                TBO = xyz_rpy(c["oxyz"], c["orpy"])
            else:
                TBO = ca.mtimes([TAB0_inv, fk(M, c["link"], q00), xyz_rpy(c["xyz"], c["rpy"])])
            T = np.array(ca.evalf(TBO))
            n = T[0:3, 0:3].T @ (-T[0:3, 3])
            if M.kind == "planar":
                n[2] = 0.0
        out.append(n / np.linalg.norm(n))
    return out


def normal_forces(M, normals, f):
    """Per contact: (f_n, |f_t|) of the force components `f` (in {O})."""
    res = []
    off = 0
    for c, n in zip(M.contacts, normals):
        lin = np.zeros(3)
        for k, d in enumerate(c["sel"]):
            if d < 3:
                lin[d] = f[off + k]
        off += len(c["sel"])
        fn = float(n @ lin)
        res.append([fn, float(np.linalg.norm(lin - fn * n))])
    return res


# --------------------------------------------------------------------------------------
# E(phi) and its Jacobians


class Equations:
    def __init__(self, M):
        self.M = M
        n_u, n_c, n_q, n_s = M.n_u, M.n_c, M.n_q, M.n_s
        self.n_d = n_u + n_c + 2 * n_q + n_s
        self.n_i = n_u + n_q + n_s
        phi_d = ca.SX.sym("phi_d", self.n_d)
        phi_i = ca.SX.sym("phi_i", self.n_i)
        self.n_rot = 0 if M.kind == "planar" else 9
        self.n_chart = self.n_rot + M.n_uni
        chart = ca.SX.sym("chart", self.n_chart)
        rot, act = chart[0:self.n_rot], chart[self.n_rot:]
        o = 0
        u = phi_d[o:o + n_u]; o += n_u
        f = phi_d[o:o + n_c]; o += n_c
        tau = phi_d[o:o + n_q]; o += n_q
        q = phi_d[o:o + n_q]; o += n_q
        eta = phi_d[o:o + n_s]; o += n_s
        w = phi_i[0:n_u]
        kq = phi_i[n_u:n_u + n_q]
        sigma = phi_i[n_u + n_q:]
        S = ca.DM(M.S)
        Kc = ca.diag(ca.DM(M.kc))
        p, lins = strain_and_translations(M, q, u, rot)
        Gv = -ca.jacobian(p, u).T
        J = ca.jacobian(p, q)
        Gf = ca.mtimes(Gv, f)
        Jf = ca.mtimes(J.T, f)
        # the actual synergies: z = sigma - K_sigma^-1 eta (soft), sigma (rigid)
        z = sigma if M.ksig is None else sigma - eta / ca.DM(M.ksig)
        ref = ca.mtimes(S, z) - q
        # joint rows: tau_k - kq_k (S z - q)_k, or for a locked joint (S z - q)_k itself
        joint_rows = [ref[k] if M.locked[k] else tau[k] - kq[k] * ref[k] for k in range(n_q)]
        dkq = [0 if M.locked[k] else ref[k] for k in range(n_q)]
        # the contact springs: bilateral K_c p; unilateral a K_c (p - g n_sel), with the
        # penetration delta = n^T p_lin - g
        normals = contact_normals(M)
        spring, pen = [], []
        off, j = 0, 0
        for c, n, lin in zip(M.contacts, normals, lins):
            for kk, d in enumerate(c["sel"]):
                kp = M.kc[off + kk] * p[off + kk]
                if c["unilateral"]:
                    shift = c["gap"] * n[d] if d < 3 else 0.0
                    kp = act[j] * M.kc[off + kk] * (p[off + kk] - shift)
                spring.append(kp)
            if c["unilateral"]:
                pen.append(ca.dot(ca.DM(n), lin) - c["gap"])
                j += 1
            off += len(c["sel"])
        E = ca.vertcat(w + Gf, tau - Jf, f - ca.vertcat(*spring), ca.vertcat(*joint_rows),
                       eta - ca.mtimes(S.T, tau))
        self.pen = ca.vertcat(*pen) if pen else ca.SX.zeros(0, 1)
        Pd = ca.jacobian(E, phi_d)
        Pi = ca.jacobian(E, phi_i)
        self.phi_d, self.phi_i, self.chart = phi_d, phi_i, chart
        self.E, self.Pd, self.Pi = E, Pd, Pi
        self.blocks = dict(G=Gv, J=J, U_g=ca.jacobian(Gf, u), Q_g=ca.jacobian(Gf, q),
                           U_j=ca.jacobian(Jf, u), Q_j=ca.jacobian(Jf, q),
                           D_kq=ca.diag(ca.vertcat(*dkq)))
        self.bnames = list(self.blocks)
        # the directional derivative of Phi* along v = (v_d, v_i), by CasADi's forward
        # mode (jtimes): what the outer loop differentiates C_g with
        v_d = ca.SX.sym("v_d", self.n_d)
        v_i = ca.SX.sym("v_i", self.n_i)
        x = ca.vertcat(phi_d, phi_i)
        v = ca.vertcat(v_d, v_i)
        self.Fdir = ca.Function("dir", [phi_d, phi_i, chart, v_d, v_i],
                                [ca.jtimes(Pd, x, v), ca.jtimes(Pi, x, v)])
        self.F = ca.Function("all", [phi_d, phi_i, chart],
                             [E, Pd, Pi] + [self.blocks[b] for b in self.bnames] + [self.pen])

    def directional(self, phi_d, phi_i, chart, v_d, v_i):
        """d/dt Phi_d*(phi + t v) and d/dt Phi_i*(phi + t v) at t = 0, dense."""
        out = self.Fdir(ca.DM(phi_d), ca.DM(phi_i), ca.DM(chart), ca.DM(v_d), ca.DM(v_i))
        return [np.array(ca.densify(x)) for x in out]

    def initial(self):
        M = self.M
        phi_d = start_u(M) + [0.0] * (M.n_c + 2 * M.n_q + M.n_s)
        phi_i = [0.0] * M.n_u + list(M.kq0) + [0.0] * M.n_s
        return phi_d, phi_i

    def evaluate(self, phi_d, phi_i, chart=None):
        """E, Phi_d*, Phi_i*, blocks, C_g at phi and the chart R_ref (row-major; default:
        the start orientation)."""
        if chart is None:
            chart = start_params(self.M)
        out = self.F(ca.DM(phi_d), ca.DM(phi_i), ca.DM(chart))
        dense = [np.array(ca.densify(x)) for x in out]
        E, Pd, Pi = dense[0].ravel(), dense[1], dense[2]
        blocks = {b: dense[3 + k] for k, b in enumerate(self.bnames)}
        self.last_penetration = [float(x) for x in dense[3 + len(self.bnames)].ravel()]
        compliance = None
        if np.all(np.isfinite(Pd)) and np.linalg.cond(Pd) < 1e14:
            try:
                Phi_i = np.linalg.solve(Pd, Pi)
                n_u = self.M.n_u
                compliance = -Phi_i[0:n_u, 0:n_u]
            except np.linalg.LinAlgError:
                compliance = None
        return E, Pd, Pi, blocks, compliance


def _rows(a):
    a = np.atleast_2d(a)
    return [[float(x) for x in r] for r in a]


# --------------------------------------------------------------------------------------
# CLI


def cmd_info(args):
    M = load_model(args.model)
    check_planar(M)
    eq = Equations(M)
    pd, pi = eq.initial()
    print(json.dumps(dict(model=M.name, kind=M.kind, n_u=M.n_u, n_c=M.n_c, n_q=M.n_q,
                          n_s=M.n_s, n_phi_d=eq.n_d, n_phi_i=eq.n_i, joints=M.qnames,
                          contacts=[c["name"] for c in M.contacts], phi_d=pd, phi_i=pi,
                          chart=start_params(M)),
                     indent=1))


def cmd_eval(args):
    M = load_model(args.model)
    check_planar(M)
    eq = Equations(M)
    try:
        with open(args.points) as fh:
            data = json.load(fh)
    except (OSError, json.JSONDecodeError) as e:
        raise ModelError(f"cannot read points file {args.points}: {e}")
    pts = data.get("points") if isinstance(data, dict) else None
    if not isinstance(pts, list):
        raise ModelError(f"{args.points}: expected {{\"points\": [...]}}")
    results = []
    normals = contact_normals(M)
    for k, pt in enumerate(pts):
        if not isinstance(pt, dict):
            raise ModelError(f"{args.points}: point #{k} is not an object")
        pd = _floats(pt.get("phi_d"), eq.n_d, f"{args.points}: point #{k} phi_d")
        pi = _floats(pt.get("phi_i"), eq.n_i, f"{args.points}: point #{k} phi_i")
        ch = _floats(pt.get("chart", []), eq.n_chart, f"{args.points}: point #{k} chart")
        E, Pd, Pi, blocks, C = eq.evaluate(pd, pi, ch)
        res = dict(residual=[float(x) for x in E], phi_d_star=_rows(Pd),
                   phi_i_star=_rows(Pi),
                   blocks={b: _rows(v) for b, v in blocks.items()},
                   compliance=None if C is None else _rows(C),
                   penetration=eq.last_penetration,
                   contact_forces=normal_forces(M, normals, pd[M.n_u:M.n_u + M.n_c]))
        if "v_d" in pt or "v_i" in pt:
            vd = _floats(pt.get("v_d"), eq.n_d, f"{args.points}: point #{k} v_d")
            vi = _floats(pt.get("v_i"), eq.n_i, f"{args.points}: point #{k} v_i")
            dPd, dPi = eq.directional(pd, pi, ch, vd, vi)
            res["phi_d_star_dir"] = _rows(dPd)
            res["phi_i_star_dir"] = _rows(dPi)
        results.append(res)
    out = dict(model=M.name, n_u=M.n_u, n_c=M.n_c, n_q=M.n_q, n_s=M.n_s, results=results,
               normals=[[float(x) for x in n] for n in normals])
    with open(args.out, "w") as fh:
        json.dump(out, fh)
        fh.write("\n")


def cmd_gen_c(args):
    M = load_model(args.model)
    check_planar(M)
    eq = Equations(M)
    fopts = {"cse": True}
    n = M.name
    funcs = [
        ca.Function(f"{n}_E", [eq.phi_d, eq.phi_i, eq.chart], [eq.E], ["phi_d", "phi_i", "chart"],
                    ["E"], fopts),
        ca.Function(f"{n}_phi_d_star", [eq.phi_d, eq.phi_i, eq.chart], [eq.Pd],
                    ["phi_d", "phi_i", "chart"],
                    ["phi_d_star"], fopts),
        ca.Function(f"{n}_phi_i_star", [eq.phi_d, eq.phi_i, eq.chart], [eq.Pi],
                    ["phi_d", "phi_i", "chart"],
                    ["phi_i_star"], fopts),
        # the three outputs from one function: CasADi's own common-subexpression sharing
        ca.Function(f"{n}_fused", [eq.phi_d, eq.phi_i, eq.chart], [eq.E, eq.Pd, eq.Pi],
                    ["phi_d", "phi_i", "chart"],
                    ["E", "phi_d_star", "phi_i_star"], fopts),
    ]
    # the same three outputs at the chart origin of a spatial model (the rotation
    # coordinates phi_d[3:6] replaced by 0 after the differentiation), the point where
    # graspc's solvers evaluate Jacobians and where its kernel is specialised: the
    # benchmark's baseline for that specialisation (planar models: the fused function)
    at = [eq.E, eq.Pd, eq.Pi]
    if M.kind == "spatial":
        at = ca.substitute(at, [eq.phi_d[3:6]], [ca.SX.zeros(3)])
    funcs.append(ca.Function(f"{n}_fused_origin", [eq.phi_d, eq.phi_i, eq.chart], at,
                             ["phi_d", "phi_i", "chart"],
                             ["E", "phi_d_star", "phi_i_star"], fopts))
    os.makedirs(args.out_dir, exist_ok=True)
    try:
        cg = ca.CodeGenerator(f"{n}.c", {"with_header": True, "cse": True})
    except RuntimeError:  # CasADi versions whose CodeGenerator has no "cse" option
        cg = ca.CodeGenerator(f"{n}.c", {"with_header": True})
    for f in funcs:
        cg.add(f)
    cg.generate(os.path.join(os.path.abspath(args.out_dir), ""))
    print(os.path.join(os.path.abspath(args.out_dir), f"{n}.c"))


def main(argv=None):
    ap = argparse.ArgumentParser(prog="graspc_casadi",
                                 description="Independent CasADi cross-check of graspc models")
    sub = ap.add_subparsers(dest="cmd", required=True)
    p = sub.add_parser("info", help="print dims and initial phi_d, phi_i as JSON")
    p.add_argument("--model", required=True)
    p = sub.add_parser("eval", help="evaluate E, Phi*, blocks, C_g at points")
    p.add_argument("--model", required=True)
    p.add_argument("--points", required=True)
    p.add_argument("--out", required=True)
    p = sub.add_parser("gen-c", help="generate C code (CasADi codegen) for E, Phi_d*, Phi_i* (three functions and one fused)")
    p.add_argument("--model", required=True)
    p.add_argument("--out-dir", required=True)
    args = ap.parse_args(argv)
    try:
        {"info": cmd_info, "eval": cmd_eval, "gen-c": cmd_gen_c}[args.cmd](args)
    except ModelError as e:
        print(f"graspc_casadi: error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
