"""The paper's dynamic check in MuJoCo (docs/mujoco.md): run the grasp that
``graspc export mjcf`` writes and compare it with graspc's quasi-static answers.

>>> import graspc, graspc.mujoco as gm
>>> m = graspc.load("rrr2d")
>>> ans = m.compliance(kq=350, sigma=[-0.76, 0.21, 0.54])
>>> sim = gm.settle(m, ans)              # MuJoCo from the start to rest, at ans's k_q, σ, w
>>> round(float(sim["u"][1]), 3)         # graspc: 99.792 mm
99.792

* :func:`settle` runs the exported model to rest and returns the object pose, the joint
  displacements and the contact forces in graspc's units and conventions;
* :func:`compliance` measures C_g by small wrenches on the object (``xfrc_applied``);
* :func:`transition` ramps k_q (the actuators' gains) and σ (their controls) from one
  state to another and records the path;
* ``python -m graspc.mujoco transition MODEL --start A.json --end B.json`` runs it from the
  command line and plots the path.

MuJoCo is an optional dependency: ``pip install "graspc[mujoco]"``.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from typing import Any, Mapping, Optional, Sequence, Union

import numpy as np

try:
    import mujoco
except ImportError as e:  # pragma: no cover - the extra is not installed
    raise ImportError(
        "graspc.mujoco needs MuJoCo: pip install 'graspc[mujoco]' (docs/mujoco.md)"
    ) from e

import graspc

__all__ = [
    "CONTACT_SETTLE_VELOCITY",
    "SETTLE_VELOCITY",
    "Simulation",
    "compliance",
    "contacts_tolerances",
    "export",
    "hold",
    "load",
    "settle",
    "transition",
]

#: The settling criterion: the simulation is at rest when every joint velocity is below
#: this (m/s for slides, rad/s for hinges and the object's rotation).
SETTLE_VELOCITY = 1e-10

#: Most simulated seconds a settle may take before it gives up (a grasp that does not
#: come to rest: an unstable equilibrium, a dropped object).
SETTLE_MAX_TIME = 20.0

#: The slack of the contact checks along a path, N: graspc's FORCE_TOLERANCE.
FORCE_SLACK = 1e-9

#: The rest criterion of `contacts` mode (m/s, rad/s). MuJoCo's friction is soft: a
#: tangential force f_t needs a creep velocity v_t = R_t f_t / B_f (the export's
#: solreffriction damping B_f = 1/(2 Δt); R_t the friction rows' regulariser), so a
#: loaded grasp creeps steadily and never comes to rest at 1e-10 (on the DLR/HIT VI-D
#: answer the ring finger's abduction turns at 1.1e-4 rad/s for seconds). Rest is
#: declared when every joint velocity is below this, 9 times that creep; the creep
#: itself is measured as the contacts' slip distance (:func:`transition`).
CONTACT_SETTLE_VELOCITY = 1e-3

#: How long `contacts` mode runs at most after a ramp before it reports (s).
CONTACT_SETTLE_MAX_TIME = 2.0

#: A contact slides at its friction cone when its usage |f_t|/(μ f_n) is within this of
#: 1 (MuJoCo's elliptic cone holds |f_t| ≤ μ f_n to its solver's tolerance).
CONE_SLACK = 1e-3

Model = Union["graspc.Model", str]


def _model(model: Model) -> "graspc.Model":
    return graspc.load(model) if isinstance(model, str) else model


def _state(state: Optional[Mapping[str, Any]]) -> Optional[dict]:
    if state is None:
        return None
    st = state.get("state", state)
    return {k: graspc._plain(v) for k, v in st.items()}


def export(
    model: Model,
    state: Optional[Mapping[str, Any]] = None,
    contacts: str = "springs",
    gravity: Optional[Sequence[float]] = None,
) -> str:
    """The MJCF text of ``graspc export mjcf`` (the native writer of the library)."""
    m = _model(model)
    g = None if gravity is None else [float(x) for x in gravity]
    return m.export_mjcf(_state(state), contacts, g)


def _rotvec(r: np.ndarray) -> np.ndarray:
    """The rotation vector of a rotation matrix."""
    c = max(-1.0, min(1.0, (np.trace(r) - 1.0) / 2.0))
    a = math.acos(c)
    v = np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]])
    if a < 1e-8:
        return v / 2.0
    if math.pi - a < 1e-6:
        # near π: from the symmetric part
        w, vecs = np.linalg.eigh((r + r.T) / 2.0)
        axis = vecs[:, np.argmax(w)]
        return axis * a * (1.0 if axis @ v >= 0 else -1.0)
    return v * a / (2.0 * math.sin(a))


class Simulation:
    """A MuJoCo model of a grasp with its graspc meta data: joint addresses in q order,
    the contacts' springs, the object body. Made by :func:`load`."""

    def __init__(self, model: Model, state: Optional[Mapping[str, Any]], contacts: str, gravity):
        self.graspc = _model(model)
        self.state = _state(state)
        self.contacts_mode = contacts
        self.xml = export(self.graspc, self.state, contacts, gravity)
        self.model = mujoco.MjModel.from_xml_string(self.xml)
        self.data = mujoco.MjData(self.model)
        mj = self.model
        self.planar = self.graspc.dims["n_u"] == 3
        self.object = mj.body("object").id
        # actuators are in q order; each drives one joint
        self.q_adr = np.array([mj.jnt_qposadr[mj.actuator_trnid[a, 0]] for a in range(mj.nu)])
        self.v_adr = np.array([mj.jnt_dofadr[mj.actuator_trnid[a, 0]] for a in range(mj.nu)])
        self.kq_si_per = np.array(
            [1e3 if mj.jnt_type[mj.actuator_trnid[a, 0]] == mujoco.mjtJoint.mjJNT_SLIDE else 1e-3
             for a in range(mj.nu)]
        )
        self.prismatic = self.kq_si_per > 1.0
        nq = mj.nu
        self.q_model0 = np.asarray(mj.numeric("graspc_q0").data, float)
        try:
            self._s = np.asarray(mj.numeric("graspc_synergy").data, float).reshape(nq, -1)
        except KeyError:
            self._s = np.zeros((nq, 0))
        fk = self.graspc.fk(self.state) if self.state is not None else self.graspc.fk()
        info = self.graspc.compliance()  # the contacts' names, kinds, μ
        self.contact_info = info["contacts"]
        self.contacts = []
        r_ab = np.asarray(fk["object"]["rotation"], float)
        for c, cf in zip(info["contacts"], fk["contacts"]):
            name = c["name"]
            r_ao = np.asarray(cf["object_rotation"], float)
            n_o = r_ao.T @ np.asarray(cf["normal"], float)
            entry = {"name": name, "type": c["type"], "mu": c["friction_coefficient"], "normal": n_o,
                     "slides": [], "hinges": []}
            for ax in "xyz":
                jn = f"contact_{name}_{ax}"
                try:
                    j = mj.joint(jn)
                except KeyError:
                    continue
                entry["slides"].append((ax, j.qposadr[0], float(j.stiffness[0]), float(mj.qpos_spring[j.qposadr[0]])))
            for ax in "xyz":
                try:
                    t = mj.tendon(f"contact_{name}_r{ax}")
                except KeyError:
                    continue
                entry["hinges"].append((ax, t.id, float(mj.tendon_stiffness[t.id])))
            try:
                entry["body"] = mj.body(f"contact_{name}").id
            except KeyError:
                entry["body"] = None
            # `contacts` mode: the explicit pair of the fingertip sphere and the object
            entry["tip"] = mj.geom(f"contact_{name}_tip").id if _has_geom(mj, f"contact_{name}_tip") else None
            try:
                entry["pair"] = mj.pair(f"contact_{name}").id
            except KeyError:
                entry["pair"] = None
            # {O} in {B} (constant): R_bo = R_abᵀ R_ao at the exported state
            entry["r_bo"] = r_ab.T @ r_ao
            self.contacts.append(entry)
        self.object_geom = mj.geom("object").id
        self.r_ab_state = r_ab
        self.reset()

    def reset(self) -> None:
        """Back to the exported state (the keyframe `state`), its w applied."""
        mujoco.mj_resetDataKeyframe(self.model, self.data, self.model.key("state").id)
        self.data.xfrc_applied[self.object] = self.model.numeric("graspc_xfrc_applied").data
        mujoco.mj_forward(self.model, self.data)

    def set_wrench(self, w: Sequence[float]) -> None:
        """Apply graspc's w (N, N·mm; planar (F_x, F_y, M_z)) to the object."""
        w = np.asarray(w, float)
        x = np.zeros(6)
        if self.planar:
            x[0], x[1], x[5] = w[0], w[1], w[2] * 1e-3
        else:
            x[:3], x[3:] = w[:3], w[3:] * 1e-3
        self.data.xfrc_applied[self.object] = x

    def set_inputs(self, kq: Sequence[float], sigma_ref: Sequence[float]) -> None:
        """Set the actuators: kp = k_q (graspc units), ctrl = the absolute reference
        q_r (graspc units: rad, mm); the joint damping follows k_q (c = β k_q)."""
        mj = self.model
        kp = np.asarray(kq, float) * self.kq_si_per
        old = mj.actuator_gainprm[:, 0].copy()
        mj.actuator_gainprm[:, 0] = kp
        mj.actuator_biasprm[:, 1] = -kp
        mj.dof_damping[self.v_adr] *= kp / old
        qr = np.asarray(sigma_ref, float)
        self.data.ctrl[:] = np.where(self.prismatic, qr * 1e-3, qr)

    def reference(self, sigma: Sequence[float]) -> np.ndarray:
        """q_r = q0 + S σ (graspc units) from the model's synergy matrix."""
        s = self.synergy_matrix()
        return self.q_model0 + s @ np.asarray(sigma, float)

    def synergy_matrix(self) -> np.ndarray:
        """S (#q × #σ), the model file's, as the export wrote it."""
        return self._s

    # --- reading the state in graspc's units -------------------------------------
    def pose(self) -> tuple:
        """(u, R): u in graspc's units (spatial: rotation coordinates 0, R the
        orientation of {B} in {A})."""
        d = self.data
        p = d.xpos[self.object] * 1e3
        r = d.xmat[self.object].reshape(3, 3).copy()
        if self.planar:
            return np.array([p[0], p[1], math.atan2(r[1, 0], r[0, 0])]), r
        return np.array([p[0], p[1], p[2], 0.0, 0.0, 0.0]), r

    def q(self) -> np.ndarray:
        """Joint displacements relative to graspc's q0 (rad, mm)."""
        v = self.data.qpos[self.q_adr]
        return np.where(self.prismatic, v * 1e3, v) - self.q_model0

    def mujoco_contacts(self) -> list:
        """`contacts` mode, per graspc contact: MuJoCo's contact of its pair now, or
        None when it does not touch: ``(index in data.contact, force in the contact
        frame (mj_contactForce: normal, two tangents, torsion), penetration m)``."""
        d = self.data
        found = {}
        for i in range(d.ncon):
            con = d.contact[i]
            found[(con.geom1, con.geom2)] = i
        out = []
        for c in self.contacts:
            i = found.get((c["tip"], self.object_geom))
            if i is None:
                out.append(None)
                continue
            f = np.zeros(6)
            mujoco.mj_contactForce(self.model, d, i, f)
            out.append((i, f, -float(d.contact[i].dist)))
        return out

    def forces(self) -> list:
        """Per contact: its forces in {O} (N; rotational N·mm) as graspc's f
        (translational then rotational components), the normal force f_n (pushing > 0),
        |f_t| and the friction usage |f_t|/(μ f_n). `springs`: the springs' own;
        `contacts`: MuJoCo's contact forces (mj_contactForce; a contact that does not
        touch carries 0), ``touching`` and ``penetration`` (mm)."""
        if self.contacts_mode == "contacts":
            return self._contact_forces()
        out = []
        qp = self.data.qpos
        for c in self.contacts:
            lin = np.zeros(3)
            comps = []
            for ax, adr, k, ref in c["slides"]:
                v = k * (qp[adr] - ref)  # N
                lin["xyz".index(ax)] = v
                comps.append(v)
            order = {"soft": ["z"], "complete": ["x", "y", "z"]}.get(c["type"], [])
            tendon = {ax: (tid, k) for ax, tid, k in c["hinges"]}
            for ax in order:
                if ax in tendon:
                    tid, k = tendon[ax]
                    # the tendon's length is graspc's rotational strain ρ (rad)
                    comps.append(k * self.data.ten_length[tid] * 1e3)  # N·m -> N·mm
            n = c["normal"]
            fn = float(lin @ n)
            ft = float(np.linalg.norm(lin - fn * n))
            mu = c["mu"]
            usage = ft / (mu * fn) if (mu and fn > 0) else None
            out.append({"name": c["name"], "f": np.array(comps), "normal_force": fn,
                        "tangential_force": ft, "friction_usage": usage})
        return out

    def _contact_forces(self) -> list:
        d = self.data
        r_ab = d.xmat[self.object].reshape(3, 3)
        out = []
        for c, mc in zip(self.contacts, self.mujoco_contacts()):
            mu = c["mu"]
            n_comp = 2 if self.planar else 3
            extra = 1 if c["type"] == "soft" else 0
            if mc is None:
                out.append({"name": c["name"], "f": np.zeros(n_comp + extra), "normal_force": 0.0,
                            "tangential_force": 0.0, "friction_usage": None, "touching": False,
                            "penetration": 0.0})
                continue
            i, f, pen = mc
            frame = d.contact[i].frame.reshape(3, 3)  # rows: normal (tip -> object), tangents
            # the force on the object in {A}, then in {O} (graspc's f: on the object)
            f_a = frame.T @ f[:3]
            f_o = (r_ab @ c["r_bo"]).T @ f_a
            comps = list(f_o[:n_comp])
            if extra:
                comps.append(float(f[3]) * 1e3)  # torsion about the normal, N·m -> N·mm
            fn, ft = float(f[0]), float(np.linalg.norm(f[1:3]))
            usage = ft / (mu * fn) if (mu and fn > 0) else None
            out.append({"name": c["name"], "f": np.array(comps), "normal_force": fn,
                        "tangential_force": ft, "friction_usage": usage,
                        "touching": fn > FORCE_SLACK, "penetration": pen * 1e3})
        return out

    def slip_velocities(self) -> np.ndarray:
        """`contacts` mode, per contact: the speed (m/s) at which the object's point at
        the contact slides relative to the fingertip's — the tangential rows of the
        constraint velocity J v (MuJoCo's efc_vel) — and 0 where it does not touch."""
        d = self.data
        v = np.zeros(len(self.contacts))
        if not hasattr(self, "_tip_index"):
            self._tip_index = {c["tip"]: k for k, c in enumerate(self.contacts)}
        for i in range(d.ncon):
            con = d.contact[i]
            k = self._tip_index.get(con.geom1)
            if k is None or con.geom2 != self.object_geom or con.dim < 3 or con.efc_address < 0:
                continue
            a = con.efc_address
            v[k] = math.hypot(d.efc_vel[a + 1], d.efc_vel[a + 2])
        return v

    def equality_violation(self) -> float:
        """The largest violation of an equality constraint (m or rad): the softness of
        MuJoCo's constraints at the current state."""
        d = self.data
        rows = [i for i in range(d.nefc) if d.efc_type[i] == mujoco.mjtConstraint.mjCNSTR_EQUALITY]
        return float(np.max(np.abs(d.efc_pos[rows]))) if rows else 0.0

    def stiffness_ratio(self) -> float:
        """ε = the largest k_c · (violation / force) over the loaded contacts: the
        relative amount by which the constraints' softness, in series with each contact
        spring, lowers its stiffness (docs/mujoco.md, "Tolerances")."""
        d, mj = self.data, self.model
        eps = 0.0
        for c in self.contacts:
            try:
                eq = mj.equality(f"contact_{c['name']}").id
            except KeyError:
                continue
            rows = [i for i in range(d.nefc)
                    if d.efc_type[i] == mujoco.mjtConstraint.mjCNSTR_EQUALITY and d.efc_id[i] == eq][:3]
            if not rows or not c["slides"]:
                continue
            viol = np.linalg.norm(d.efc_pos[rows])
            force = np.linalg.norm(d.efc_force[rows])
            k = max(s[2] for s in c["slides"])
            if force > 1e-9:
                eps = max(eps, k * viol / force)
        return eps

    def run_to_rest(self, max_time: float = SETTLE_MAX_TIME, velocity: float = SETTLE_VELOCITY) -> dict:
        """Step until every joint velocity is below ``velocity`` (at least 0.05 s); the
        slowest decay rate λ seen on the way (1/s) bounds the remaining distance from
        rest by ``velocity / λ``."""
        mj, d = self.model, self.data
        chunk = max(1, int(round(0.01 / mj.opt.timestep)))
        t0 = d.time
        history = []
        while True:
            mujoco.mj_step(mj, d, nstep=chunk)
            v = float(np.max(np.abs(d.qvel))) if mj.nv else 0.0
            if not np.isfinite(v):
                return {"settled": False, "time": d.time - t0, "velocity": v, "decay_rate": 0.0}
            history.append((d.time, v))
            if d.time - t0 >= 0.05 and v < velocity:
                break
            if d.time - t0 > max_time:
                return {"settled": False, "time": d.time - t0, "velocity": v,
                        "decay_rate": _decay(history)}
        return {"settled": True, "time": d.time - t0, "velocity": v, "decay_rate": _decay(history)}

    def snapshot(self) -> dict:
        u, r = self.pose()
        forces = self.forces()
        return {
            "u": u,
            "rotation": r,
            "q": self.q(),
            "f": np.concatenate([c["f"] for c in forces]) if forces else np.zeros(0),
            "contacts": forces,
        }


def _decay(history: list) -> float:
    """The slowest decay rate of the velocity over the last half of the run, 1/s."""
    if len(history) < 4:
        return float("inf")
    h = history[len(history) // 2:]
    (t1, v1), (t2, v2) = h[0], h[-1]
    if v2 <= 0 or v1 <= v2 or t2 <= t1:
        return float("inf")
    return math.log(v1 / v2) / (t2 - t1)


def load(
    model: Model,
    state: Optional[Mapping[str, Any]] = None,
    contacts: str = "springs",
    gravity: Optional[Sequence[float]] = None,
) -> Simulation:
    """The exported grasp in MuJoCo, at ``state`` (default: the model's start), its w
    applied."""
    return Simulation(model, state, contacts, gravity)


def _start_with_inputs(m: "graspc.Model", state: Mapping[str, Any]) -> dict:
    """The model's start configuration (u0, q = 0) with ``state``'s inputs (k_q, σ, w)
    and active set."""
    st = _state(state)
    s0 = _state(m.compliance()["state"])
    out = dict(st)
    out["u"], out["q"] = s0["u"], s0["q"]
    for k in ("f", "tau", "eta"):
        out[k] = [0.0] * len(st[k])
    if "rotation" in s0:
        out["rotation"] = s0["rotation"]
    return out


def settle(
    model: Model,
    state: Mapping[str, Any],
    from_start: bool = True,
    contacts: str = "springs",
    gravity: Optional[Sequence[float]] = None,
    max_time: float = SETTLE_MAX_TIME,
) -> dict:
    """Run the exported grasp to rest at ``state``'s inputs (k_q, σ, w) and return the
    object pose ``u`` (mm, rad; spatial: ``rotation``, the orientation in {A}, and
    ``u[3:]`` = the rotation vector from ``state``'s orientation to MuJoCo's, about {A}'s
    axes), the joint displacements ``q`` (relative to q0), the contact forces ``f`` (in
    graspc's order) and per contact f_n, |f_t| and the friction usage; ``settled``,
    ``time`` (simulated s), ``velocity`` at rest, ``decay_rate`` (1/s), ``settle_error``
    (velocity / decay rate: the distance from rest left, m or rad), the equality
    constraints' ``violation`` and ``stiffness_ratio`` ε.

    ``from_start`` (default): MuJoCo starts from the model's start configuration (u0,
    q = 0) and must find the equilibrium itself; otherwise it starts at ``state``."""
    m = _model(model)
    st = _state(state)
    init = _start_with_inputs(m, st) if from_start else st
    sim = load(m, init, contacts, gravity)
    if contacts == "contacts":
        rest = sim.run_to_rest(min(max_time, CONTACT_SETTLE_MAX_TIME), CONTACT_SETTLE_VELOCITY)
    else:
        rest = sim.run_to_rest(max_time)
    out = sim.snapshot()
    if not sim.planar:
        r_ref = np.asarray(st.get("rotation", sim.r_ab_state), float)
        out["u"][3:] = _rotvec(out["rotation"] @ r_ref.T)
    out.update(rest)
    out["settle_error"] = rest["velocity"] / rest["decay_rate"] if rest["decay_rate"] > 0 else float("inf")
    out["violation"] = sim.equality_violation()
    out["stiffness_ratio"] = sim.stiffness_ratio()
    out["simulation"] = sim
    return out


def compliance(
    model: Model,
    state: Mapping[str, Any],
    steps: Optional[Sequence[float]] = None,
    contacts: str = "springs",
    max_time: float = SETTLE_MAX_TIME,
) -> dict:
    """C_g measured in MuJoCo at ``state``: settle there, then for each wrench
    component j settle under w ± h_j e_j and take the central difference of the settled
    poses (rotations as rotation vectors about {A}'s axes). ``steps`` are the h_j
    (default: 0.01 N for forces, 0.01 N × the model's length for moments, N·mm).
    Returns ``compliance`` (graspc's units), ``steps``, the largest ``settle_error``
    and ``stiffness_ratio`` of the settles, and ``truncation``: the entrywise
    difference between steps h and 2h divided by 3 (Richardson), the central
    difference's own error estimate."""
    m = _model(model)
    st = _state(state)
    n_u = m.dims["n_u"]
    if steps is None:
        fk = m.fk(st)
        length = max(1.0, float(np.mean([np.linalg.norm(np.asarray(c["object_position"]) - np.asarray(fk["object"]["position"])) for c in fk["contacts"]])))
        ang = [2] if n_u == 3 else [3, 4, 5]
        steps = [0.01 * (length if j in ang else 1.0) for j in range(n_u)]
    steps = np.asarray(steps, float)
    sim = load(m, st, contacts)
    w0 = np.asarray(st["w"], float)
    planar = sim.planar
    errs, eps = [], []

    def settled_pose(w):
        sim.reset()
        sim.set_wrench(w)
        rest = sim.run_to_rest(max_time)
        if not rest["settled"]:
            raise RuntimeError(f"MuJoCo did not come to rest under w = {list(w)}")
        errs.append(rest["velocity"] / rest["decay_rate"] if rest["decay_rate"] > 0 else float("inf"))
        eps.append(sim.stiffness_ratio())
        u, r = sim.pose()
        return u, r

    def column(j, h):
        e = np.zeros(n_u)
        e[j] = h
        up, rp = settled_pose(w0 + e)
        um, rm = settled_pose(w0 - e)
        if planar:
            return (up - um) / (2 * h)
        d = np.zeros(6)
        d[:3] = (up[:3] - um[:3]) / (2 * h)
        d[3:] = _rotvec(rp @ rm.T) / (2 * h)
        return d

    c1 = np.column_stack([column(j, steps[j]) for j in range(n_u)])
    c2 = np.column_stack([column(j, 2 * steps[j]) for j in range(n_u)])
    return {
        "compliance": c1,
        "compliance_2h": c2,
        "truncation": np.abs(c2 - c1) / 3.0,
        "steps": steps,
        "settle_error": max(errs),
        "stiffness_ratio": max(eps),
    }


def hold(
    model: Model,
    state: Mapping[str, Any],
    seconds: float = 1.0,
    gravity: Sequence[float] = (0.0, 0.0, -9.81),
    contacts: str = "contacts",
) -> dict:
    """Start at ``state`` with its k_q and σ held, under ``gravity`` (m/s² in {A}),
    with MuJoCo's own contacts by default, and simulate ``seconds``: does the hand hold
    the object? Returns ``u_start``, ``u_end`` (graspc units), ``drift`` (how far {B}
    moved, mm), ``touching`` (the fingertips touching the object at the end, of
    ``contacts``), ``min_touching`` (the fewest at any sample on the way) and the
    object's ``mass`` (kg) — its weight is the load graspc should be asked about."""
    sim = load(model, state, contacts, gravity)
    mj, d = sim.model, sim.data
    obj_geom = mj.geom("object").id
    tips = {mj.geom(f"contact_{c['name']}_tip").id for c in sim.contacts
            if _has_geom(mj, f"contact_{c['name']}_tip")}

    def touching() -> int:
        seen = set()
        for i in range(d.ncon):
            g1, g2 = d.contact[i].geom1, d.contact[i].geom2
            if obj_geom in (g1, g2):
                other = g2 if g1 == obj_geom else g1
                if other in tips:
                    seen.add(other)
        return len(seen)

    u0, _ = sim.pose()
    steps = max(1, int(round(seconds / mj.opt.timestep)))
    chunk = max(1, steps // 100)
    fewest = len(tips)
    done = 0
    while done < steps:
        n = min(chunk, steps - done)
        mujoco.mj_step(mj, d, nstep=n)
        done += n
        fewest = min(fewest, touching())
    u1, _ = sim.pose()
    return {
        "u_start": u0,
        "u_end": u1,
        "drift": float(np.linalg.norm(u1[:3 if not sim.planar else 2] - u0[:3 if not sim.planar else 2])),
        "touching": touching(),
        "min_touching": fewest,
        "contacts": len(tips),
        "mass": float(mj.body_subtreemass[sim.object]),
    }


def _has_geom(mj, name: str) -> bool:
    try:
        mj.geom(name)
        return True
    except KeyError:
        return False


def _contact_path_entry(forces: list) -> tuple:
    fn = [c["normal_force"] for c in forces]
    usage = [c["friction_usage"] for c in forces]
    return fn, usage


def transition(
    model: Model,
    start: Mapping[str, Any],
    end: Mapping[str, Any],
    seconds: float = 1.0,
    contacts: str = "springs",
    gravity: Optional[Sequence[float]] = None,
    samples: int = 200,
    max_time: Optional[float] = None,
) -> dict:
    """Ramp k_q (the actuators' gains), σ (their controls) and w from ``start``'s to
    ``end``'s over ``seconds`` of simulated time (a smooth ramp, 3s² − 2s³ of the time
    fraction s), starting at rest at ``start``, then settle; record the path.

    Returns ``time``, ``u`` (object pose along the path, graspc units), per contact
    (``contacts``, their names) ``normal_force``, ``tangential_force`` (N) and
    ``friction_usage`` |f_t|/(μ f_n) at each sample, ``final`` (the settled state, as
    :func:`settle`), ``end`` (graspc's, for comparison), and the verdicts:

    * ``springs``: ``lost_touch`` — a contact spring pulled (f_n < −1e-9 N: a real
      contact would have let go); ``slipped`` — |f_t| > μ f_n + 1e-9 N somewhere.
    * ``contacts`` (MuJoCo's own contacts, mj_contactForce): ``touching`` per sample;
      ``lost_touch`` — a contact that touched (f_n > 1e-9 N) stopped touching later;
      ``slip_distance`` (mm) — per contact, the path length ∫ |v_t| dt of the object's
      point at the contact sliding relative to the fingertip's (the tangential rows of
      J v, every step, through the ramp and the settling); ``slipped`` — a contact
      reached its friction cone (usage ≥ 1 − CONE_SLACK)."""
    m = _model(model)
    st0, st1 = _state(start), _state(end)
    real = contacts == "contacts"
    if max_time is None:
        max_time = CONTACT_SETTLE_MAX_TIME if real else SETTLE_MAX_TIME
    velocity = CONTACT_SETTLE_VELOCITY if real else SETTLE_VELOCITY
    sim = load(m, st0, contacts, gravity)
    rest0 = sim.run_to_rest(max_time, velocity)
    kq0, kq1 = np.asarray(st0["kq"], float), np.asarray(st1["kq"], float)
    s0, s1 = np.asarray(st0["sigma"], float), np.asarray(st1["sigma"], float)
    w0, w1 = np.asarray(st0["w"], float), np.asarray(st1["w"], float)
    dt = sim.model.opt.timestep
    total = max(1, int(round(seconds / dt)))
    every = max(1, total // samples)
    times, us, fns, fts, usages, touch, slips = [], [], [], [], [], [], []
    names = [c["name"] for c in sim.contacts]
    slip = np.zeros(len(names))

    def sample():
        u, _ = sim.pose()
        forces = sim.forces()
        times.append(sim.data.time)
        us.append(u)
        fns.append([c["normal_force"] for c in forces])
        fts.append([c["tangential_force"] for c in forces])
        usages.append([c["friction_usage"] for c in forces])
        touch.append([c.get("touching", True) for c in forces])
        slips.append(slip * 1e3)

    for i in range(total + 1):
        # a smooth ramp (zero rate at both ends: no jerk at the start or the end)
        x = i / total
        a = x * x * (3.0 - 2.0 * x)
        sim.set_inputs((1 - a) * kq0 + a * kq1, sim.reference((1 - a) * s0 + a * s1))
        sim.set_wrench((1 - a) * w0 + a * w1)
        if i % every == 0 or i == total:
            sample()
        mujoco.mj_step(sim.model, sim.data)
        if real:
            slip += sim.slip_velocities() * dt
    if real:
        # settle step by step (the slip integral goes on), sampled as the ramp was
        t0, k = sim.data.time, 0
        chunk = max(1, int(round(0.01 / dt)))
        history = []
        while True:
            mujoco.mj_step(sim.model, sim.data)
            slip += sim.slip_velocities() * dt
            k += 1
            if k % every == 0:
                sample()
            if k % chunk == 0:
                v = float(np.max(np.abs(sim.data.qvel)))
                history.append((sim.data.time, v))
                if sim.data.time - t0 >= 0.05 and v < velocity:
                    rest = {"settled": True}
                    break
                if sim.data.time - t0 > max_time or not np.isfinite(v):
                    rest = {"settled": False}
                    break
        rest.update(time=sim.data.time - t0, velocity=v, decay_rate=_decay(history))
    else:
        rest = sim.run_to_rest(max_time)
    final = sim.snapshot()
    final.update(rest)
    final["simulation"] = sim
    if not sim.planar:
        r_ref = np.asarray(st1.get("rotation", sim.r_ab_state), float)
        final["u"][3:] = _rotvec(final["rotation"] @ r_ref.T)
    fns_a = np.array(fns, float)
    fts_a = np.array(fts, float)
    use_a = np.array([[np.nan if x is None else x for x in row] for row in usages], float)
    mus = np.array([np.nan if c["mu"] is None else c["mu"] for c in sim.contacts], float)
    out = {
        "time": np.array(times),
        "u": np.array(us),
        "contacts": names,
        "normal_force": fns_a,
        "tangential_force": fts_a,
        "friction_usage": use_a,
        "start_rest": rest0,
        "final": final,
        "end": st1,
        "mode": contacts,
    }
    if real:
        t_a = np.array(touch, bool)
        # lost: touching at some sample, not touching at a later one
        ever = np.maximum.accumulate(t_a, axis=0)
        out["touching"] = t_a
        out["lost_touch"] = bool(np.any(ever & ~t_a))
        out["slip_distance"] = slip * 1e3
        out["slip_path"] = np.array(slips)
        out["slipped"] = bool(np.any(np.nan_to_num(use_a) >= 1.0 - CONE_SLACK))
    else:
        # graspc's slack (FORCE_TOLERANCE, 1e-9 N): pulling below −slack, or a tangential
        # force above μ f_n + slack
        slip_f = np.nan_to_num(fts_a - mus * fns_a) > FORCE_SLACK
        out["lost_touch"] = bool(np.any(fns_a < -FORCE_SLACK))
        out["slipped"] = bool(np.any(slip_f))
    return out


def contacts_tolerances(
    model: Model, start: Mapping[str, Any], end: Mapping[str, Any], path: dict
) -> dict:
    """How far a `contacts`-mode :func:`transition`'s rest may lie from graspc's answer
    ``end`` (reached from ``start``), from the two differences of the contact models
    and the creep (docs/mujoco.md, "`contacts`"):

    * rolling: graspc's contact point is fixed on the link ({H}) and on the object
      ({O}), its normal fixed in {O}; MuJoCo's fingertip is a sphere of radius r rolling
      on the ball (radius R), its normal the line of centres. When the hand's contact
      frame turns by α_i relative to the object's (graspc, start → end), the two normals
      part by φ_i = α_i r / (R + r), tilting each normal force by f_n,i φ_i: a wrench of
      at most T = Σ f_n,i φ_i on the ball, which moves it by ‖C_ff‖₂ T (C_ff the force
      block of graspc's C_g) and turns it by ‖C_rf‖₂ T, and redistributes the contact
      forces by at most T; the ball also turns by up to max α_i r / R more than graspc's
      (it rolls on the fingertip);
    * tangential compliance: graspc's contact has tangential springs, MuJoCo's friction
      sticks: the contacts sit up to graspc's largest tangential strain apart;
    * MuJoCo's friction creep: the path's measured slip distances, once.

    The model terms are first order: each taken S = 2 times. Returns ``position`` (mm),
    ``rotation`` (rad), ``force`` (N, per component of f) and ``tilt`` T (N)."""
    m = _model(model)
    S = 2.0
    sim = path["final"]["simulation"]
    big_r = 1e3 * float(sim.model.geom_size[sim.object_geom][0])
    r = 1e3 * float(sim.model.geom_size[sim.contacts[0]["tip"]][0])
    f0, f1 = m.fk(_state(start)), m.fk(_state(end))
    st1 = _state(end)
    ans = m.compliance(kq=st1["kq"], sigma=st1["sigma"], w=st1["w"])
    tilt, alpha, strain_t = 0.0, 0.0, 0.0
    for c0, c1, info in zip(f0["contacts"], f1["contacts"], ans["contacts"]):
        rel0 = np.asarray(c0["object_rotation"]).T @ np.asarray(c0["hand_rotation"])
        rel1 = np.asarray(c1["object_rotation"]).T @ np.asarray(c1["hand_rotation"])
        a = float(np.linalg.norm(_rotvec(rel1 @ rel0.T)))
        alpha = max(alpha, a)
        tilt += float(info["normal_force"]) * a * r / (big_r + r)
        r_ao = np.asarray(c1["object_rotation"], float)
        p = r_ao.T @ (np.asarray(c1["hand_position"]) - np.asarray(c1["object_position"]))
        n = r_ao.T @ np.asarray(c1["normal"], float)
        strain_t = max(strain_t, float(np.linalg.norm(p - (p @ n) * n)))
    c = np.asarray(ans["compliance"], float)
    slip = float(np.max(path["slip_distance"])) if "slip_distance" in path else 0.0
    return {
        "position": S * (np.linalg.norm(c[:3, :3], 2) * tilt + strain_t) + slip,
        "rotation": S * (np.linalg.norm(c[3:, :3], 2) * tilt + alpha * r / big_r),
        "force": S * tilt,
        "tilt": tilt,
    }


def plot(path: dict, file: str, title: str = "") -> None:
    """The path of :func:`transition` as a figure: object pose, normal forces,
    friction usage and (``contacts`` mode) each contact's slip distance so far against
    time (matplotlib, any format it writes)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = path["time"] - path["time"][0]
    u = path["u"]
    n_u = u.shape[1]
    real = "slip_path" in path
    fig, ax = plt.subplots(4 if real else 3, 1, figsize=(7, 10.5 if real else 8), sharex=True)
    labels = ["x", "y", "θ"] if n_u == 3 else ["x", "y", "z"]
    for j, lab in enumerate(labels):
        ax[0].plot(t, u[:, j] - u[0, j], label=f"{lab} − start ({'rad' if lab == 'θ' else 'mm'})")
    ax[0].set_ylabel("object pose")
    ax[0].legend(fontsize=8)
    for k, name in enumerate(path["contacts"]):
        ax[1].plot(t, path["normal_force"][:, k], label=name)
        ax[2].plot(t, path["friction_usage"][:, k], label=name)
    ax[1].axhline(0, color="k", lw=0.5)
    ax[1].set_ylabel("normal force f_n (N)")
    ax[1].legend(fontsize=8)
    ax[2].axhline(1, color="r", lw=0.5, ls="--")
    ax[2].set_ylabel("friction usage |f_t|/(μ f_n)")
    if real:
        for k, name in enumerate(path["contacts"]):
            ax[3].plot(t, path["slip_path"][:, k], label=name)
        ax[3].set_ylabel("slip distance (mm)")
        ax[3].legend(fontsize=8)
    ax[-1].set_xlabel("simulated time since the ramp began (s)")
    fig.suptitle(title or "graspc.mujoco transition")
    fig.tight_layout()
    fig.savefig(file)
    plt.close(fig)


def _read(file: str) -> dict:
    with open(file) as f:
        return json.load(f)


def main(argv: Optional[Sequence[str]] = None) -> int:
    """``python -m graspc.mujoco transition MODEL --start A.json --end B.json``."""
    p = argparse.ArgumentParser(prog="python -m graspc.mujoco", description=__doc__.split("\n\n")[0])
    sub = p.add_subparsers(dest="command", required=True)
    t = sub.add_parser("transition", help="ramp k_q and σ from one state to another in MuJoCo")
    t.add_argument("model")
    t.add_argument("--start", help="start state (JSON; default: the model's start)")
    t.add_argument("--end", required=True, help="end state (JSON: a compliance/regulate answer)")
    t.add_argument("--seconds", type=float, default=1.0)
    t.add_argument("--contacts", default="springs", choices=["springs", "contacts"])
    t.add_argument("--gravity", help="X,Y,Z in m/s² in {A}")
    t.add_argument("--plot", help="write the path's figure here (PNG, SVG, PDF)")
    t.add_argument("--json", action="store_true", help="print the summary as JSON")
    a = p.parse_args(argv)
    m = graspc.load(a.model)
    start = _read(a.start) if a.start else m.compliance()
    end = _read(a.end)
    g = None if a.gravity is None else [float(x) for x in a.gravity.split(",")]
    path = transition(m, start, end, a.seconds, a.contacts, g)
    if a.plot:
        plot(path, a.plot, f"{m.name}: transition over {a.seconds} s ({a.contacts})")
    end_u = np.asarray(_state(end)["u"], float)
    summary = {
        "model": m.name,
        "seconds": a.seconds,
        "lost_touch": path["lost_touch"],
        "slipped": path["slipped"],
        "final_u": path["final"]["u"].tolist(),
        "graspc_u": end_u.tolist(),
        "max_u_error": float(np.max(np.abs(path["final"]["u"] - end_u))),
        "settled": path["final"]["settled"],
    }
    if "slip_distance" in path:
        summary["slip_distance_mm"] = dict(zip(path["contacts"], path["slip_distance"].tolist()))
    if a.json:
        print(json.dumps(summary, indent=2))
    else:
        for k, v in summary.items():
            print(f"{k}: {v}")
    return 0 if path["final"]["settled"] else 1


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
