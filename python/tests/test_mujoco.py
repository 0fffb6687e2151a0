"""The paper's dynamic check in MuJoCo (graspc.mujoco, docs/mujoco.md): MuJoCo runs
for real here (the test venv installs the pinned ``mujoco``), nothing is skipped.

Tolerances (docs/mujoco.md, "Tolerances"), from the two ways MuJoCo's rest can differ
from graspc's equilibrium:

* **settling**: a run stops when every joint velocity is below v = SETTLE_VELOCITY; the
  velocity decays at the measured slowest rate λ, so the state is within
  e_s = v / λ (m, rad) of rest — reported as ``settle_error``;
* **constraint softness**: the `connect` equalities that join each contact spring to the
  hand are soft (solref = 2 Δt, solimp d = 0.9999); at rest each is stretched in series
  with its contact spring, which lowers that spring's stiffness by the relative amount
  ε = k_c · violation / force (``stiffness_ratio``, measured at rest). A relative change
  ε of the contact stiffnesses moves the equilibrium by at most ε times its distance
  from the unloaded start (the contacts' share of the compliance is at most all of it).

So |x_MuJoCo − x_graspc| ≤ S (ε |Δx| + e_s) per quantity, with S = 10 a safety factor
for the linearisation; forces: S (ε |f| + k_max e_s). For C_g, measured by central
differences of settled poses under w ± h e_j: the difference's own truncation error
c h², estimated by Richardson from the steps h and 2h as |C(2h) − C(h)| / 3 (taken
twice, for the next order and the estimate's noise), plus S (ε |C| + 2 e_s / h) per
entry (the settling error of two settles divided by the step).
"""

import json
import math
import subprocess
import sys

import numpy as np
import pytest

import graspc
import graspc.mujoco as gm

SAFETY = 10.0

# one loaded state per model, each a stable equilibrium that graspc solves from the start
CASES = {
    # the paper's Fig. 3 state (Sec. VI, (44))
    "rrr2d": dict(kq=350, sigma=[-0.76, 0.21, 0.54]),
    # the spatial test pinch, closed a little (hard + soft contact)
    "pinch3d": dict(sigma=[0.05, 0.02]),
    # the DLR/HIT Hand II ball grasp at the VI-D loaded inputs' scale
    "dlr_hit_ii": dict(sigma=[0.6], kq=400),
}


@pytest.fixture(scope="module", params=sorted(CASES))
def case(request):
    m = graspc.load(request.param)
    ans = m.compliance(**CASES[request.param])
    # `springs` contacts are bilateral: the state must be a stable equilibrium (MuJoCo
    # comes to rest only there), not a valid grasp (pinch3d's slips: usage 1.5)
    assert ans["stable"], f"{request.param}: the test state must be stable"
    return request.param, m, ans


def _rotvec(r):
    return gm._rotvec(np.asarray(r, float))


def test_export_mjcf_loads_in_mujoco():
    import mujoco

    m = graspc.load("pinch3d")
    xml = m.export_mjcf()
    assert xml.lstrip().startswith("<!--") and "Units: MuJoCo's SI" in xml
    mj = mujoco.MjModel.from_xml_string(xml)
    assert mj.body("object").id > 0
    # the exported state is qpos0 and the keyframe `state`
    key = mj.key("state")
    np.testing.assert_allclose(mj.key_qpos[key.id], mj.qpos0, atol=1e-12)
    # ctrl = q_r = q0 + S σ at the start: q0
    np.testing.assert_allclose(mj.key_ctrl[key.id], mj.numeric("graspc_q0").data, atol=1e-12)
    # kp = k_q in SI
    kq = np.asarray(m.compliance()["state"]["kq"]) * 1e-3
    np.testing.assert_allclose(mj.actuator_gainprm[:, 0], kq)
    # the object's centre of mass is {B}
    np.testing.assert_allclose(mj.body_ipos[mj.body("object").id], 0.0, atol=0)
    # bad arguments are named errors
    with pytest.raises(graspc.GraspcError) as e:
        m.export_mjcf(contacts="bogus")
    assert e.value.kind == "usage" and "bogus" in e.value.message
    with pytest.raises(graspc.GraspcError) as e:
        m.export_mjcf(gravity=[0.0, 1.0])
    assert e.value.kind == "usage"


def test_settle_equals_graspc(case):
    """MuJoCo, started at the model's start (u0, q = 0) with the state's k_q, σ and w,
    comes to rest at graspc's equilibrium: object pose, q, contact forces."""
    name, m, ans = case
    st = ans["state"]
    sim = gm.settle(m, ans)
    assert sim["settled"], f"{name}: MuJoCo did not come to rest"
    eps, es = sim["stiffness_ratio"], sim["settle_error"]
    assert eps < 1e-3 and es < 1e-9, (eps, es)
    start = m.compliance()["state"]
    u_gr, u0 = np.asarray(st["u"], float), np.asarray(start["u"], float)
    du = np.abs(u_gr - u0)
    if len(u_gr) == 6:
        du[3:] = np.linalg.norm(_rotvec(np.asarray(st["rotation"]) @ np.asarray(start["rotation"]).T))
    # u: lengths in mm (e_s in m: × 1e3), angles in rad
    tol_u = SAFETY * (eps * du.max() + 1e3 * es)
    err_u = np.abs(sim["u"] - u_gr).max()
    q_gr = np.asarray(st["q"], float)
    tol_q = SAFETY * (eps * np.abs(q_gr).max() + es)
    err_q = np.abs(sim["q"] - q_gr).max()
    f_gr = np.asarray(st["f"], float)
    kmax = max(max(s[2] for s in c["slides"]) for c in sim["simulation"].contacts)
    tol_f = SAFETY * (eps * np.abs(f_gr).max() + kmax * es)
    err_f = np.abs(sim["f"] - f_gr).max()
    print(f"{name}: |Δu| {err_u:.2e} (tol {tol_u:.2e}), |Δq| {err_q:.2e} (tol {tol_q:.2e}), "
          f"|Δf| {err_f:.2e} N (tol {tol_f:.2e}); ε {eps:.2e}, e_s {es:.2e}")
    assert err_u <= tol_u
    assert err_q <= tol_q
    assert err_f <= tol_f


def test_compliance_equals_graspc(case):
    """C_g measured in MuJoCo by small wrenches (xfrc_applied) equals graspc's."""
    name, m, ans = case
    C = np.asarray(ans["compliance"], float)
    meas = gm.compliance(m, ans)
    h = meas["steps"]
    eps, es = meas["stiffness_ratio"], meas["settle_error"]
    n_u = len(h)
    angle = [False, False, True] if n_u == 3 else [False] * 3 + [True] * 3
    # e_s in the row's unit: mm (× 1e3) or rad
    row_scale = np.array([1.0 if a else 1e3 for a in angle])
    tol = (2.0 * meas["truncation"]
           + SAFETY * (eps * np.abs(C).max() + 2.0 * np.outer(row_scale, 1.0 / h) * es))
    err = np.abs(meas["compliance"] - C)
    print(f"{name}: max |ΔC| {err.max():.2e} (max |C| {np.abs(C).max():.2e}), "
          f"max err/tol {np.max(err / tol):.2f}; ε {eps:.2e}, e_s {es:.2e}")
    assert np.all(err <= tol), (err, tol)


def _preloaded(m):
    """rrr2d 30 % of the way to Fig. 3 (σ), squeezing the ball with 0.41 N: the
    unloaded start has no squeeze, so any acceleration of the ball there needs friction
    beyond the cone (a transition from it slips at once, and `transition` says so)."""
    return m.compliance(sigma=list(0.3 * np.asarray(CASES["rrr2d"]["sigma"])))


def test_transition_rrr2d_to_fig3(tmp_path):
    """The Fig. 3 state reached dynamically from a preloaded grasp: σ and k_q ramped
    over 0.5 s; the path keeps both contacts pushing inside their cones, and the final
    rest is graspc's answer."""
    m = graspc.load("rrr2d")
    start = _preloaded(m)
    end = m.compliance(**CASES["rrr2d"])
    path = gm.transition(m, start, end, seconds=0.5)
    assert path["final"]["settled"]
    assert not path["lost_touch"] and not path["slipped"]
    assert path["u"].shape[1] == 3 and len(path["time"]) > 10
    err = np.abs(path["final"]["u"] - np.asarray(end["state"]["u"])).max()
    assert err < 1e-4, err
    gm.plot(path, str(tmp_path / "path.png"), "rrr2d")
    assert (tmp_path / "path.png").stat().st_size > 1000
    # from the unloaded start the same command slips at once (no squeeze to hold it)
    assert gm.transition(m, m.compliance(), end, seconds=0.5)["slipped"]


def test_command_line_transition(tmp_path):
    m = graspc.load("rrr2d")
    end = tmp_path / "end.json"
    end.write_text(json.dumps(graspc._plain(m.compliance(**CASES["rrr2d"]))))
    start = tmp_path / "start.json"
    start.write_text(json.dumps(graspc._plain(_preloaded(m))))
    out = subprocess.run(
        [sys.executable, "-m", "graspc.mujoco", "transition", "rrr2d", "--start", str(start),
         "--end", str(end),
         "--seconds", "0.3", "--plot", str(tmp_path / "p.svg"), "--json"],
        capture_output=True, text=True, check=True,
    )
    summary = json.loads(out.stdout)
    assert summary["settled"] and not summary["lost_touch"] and not summary["slipped"]
    assert summary["max_u_error"] < 1e-4
    assert (tmp_path / "p.svg").exists()


def test_contacts_mode_holds_the_ball_and_an_opening_command_drops_it():
    """`contacts` mode on rrr2d under gravity (−y of {A}, 9.81 m/s²): at the Fig. 3
    command the fingertips squeeze the 33 g ball with 1.05 N each (graspc, asked about
    the ball's weight as w: a valid grasp) and MuJoCo holds it: both fingertips touch it
    for the whole second, and it sinks by less than 5 mm. The stated distance: graspc's
    own answer under the weight is 1.19 mm lower (C_yy m g); MuJoCo's contacts add their
    own tangential compliance (soft constraints, not k_c) and a friction creep of
    ≈ 0.04 mm/s (measured: 2.5 mm in all). A command that opens the hand (σ_1 = +0.3)
    is not a valid grasp for graspc (its contacts pull) and MuJoCo drops the ball."""
    m = graspc.load("rrr2d")
    g = [0.0, -9.81, 0.0]
    good = m.compliance(**CASES["rrr2d"])
    held = gm.hold(m, good, 1.0, gravity=g)
    weight = [0.0, -held["mass"] * 9.81, 0.0]
    assert m.compliance(w=weight, **CASES["rrr2d"])["valid"]
    assert held["min_touching"] == held["contacts"] == 2
    assert held["drift"] < 5.0, held
    opened = dict(sigma=[0.3, 0.0, 0.0])
    bad = m.compliance(**opened)
    verdict = m.compliance(w=weight, **opened)
    assert not verdict["valid"]
    assert all(c["normal_force"] < 0 for c in verdict["contacts"])
    dropped = gm.hold(m, bad, 1.0, gravity=g)
    assert dropped["touching"] == 0
    assert dropped["u_start"][1] - dropped["u_end"][1] > 50.0, dropped


# --- `contacts` mode: MuJoCo's own contacts ------------------------------------------

ROOT = __import__("pathlib").Path(__file__).resolve().parents[2]


def _geometric_penetration(sim, c):
    """r_tip + R − |c_tip − c_ball| (m), from the geoms' positions and sizes only."""
    mj, d = sim.model, sim.data
    g, o = c["tip"], sim.object_geom
    gap = np.linalg.norm(d.geom_xpos[g] - d.geom_xpos[o])
    return float(mj.geom_size[g][0] + mj.geom_size[o][0] - gap)


def test_contacts_normal_stiffness_is_k_n(tmp_path):
    """The export sets solref so that MuJoCo's normal contact stiffness is n̂ᵀ K_c n̂.
    The hand is rrr2d rewritten with anisotropic contact stiffnesses the export has
    never seen: tip1 (4, 25) N/mm along {O}'s x, y, tip2 (7, 2); their inward normals
    are ±x of {O}, so k_n = 4 and 7 N/mm. At the Fig. 3 command (no gravity) the ball
    is squeezed; at rest each contact's force (mj_contactForce) over its penetration
    (from the geoms' positions, not from MuJoCo's contact) must be k_n.

    Tolerance: MuJoCo's normal force is (K d p − B v_n − (J a)_n) / R; the export makes
    K d p / R = k_n p exactly, so the relative error is the damping's and the
    acceleration's share: β |v_n| / p for the damper c = β k_n (β = 10 ms), v_n the
    contact's normal velocity at the measurement (its constraint row's J v), and the
    acceleration term of the same order at a decaying rest (|a| ≤ |v| / β); taken 10
    times, plus 1e-6 for the solver's convergence (opt.tolerance 1e-8 on the cost)."""
    d = tmp_path / "rrr2d_aniso"
    d.mkdir()
    src = ROOT / "models" / "rrr2d"
    (d / "rrr2d.urdf").write_bytes((src / "rrr2d.urdf").read_bytes())
    text = (src / "model.toml").read_text()
    assert text.count("stiffness = 10.0") == 2
    text = text.replace("stiffness = 10.0", "stiffness = [4.0, 25.0]", 1)
    text = text.replace("stiffness = 10.0", "stiffness = [7.0, 2.0]", 1)
    (d / "model.toml").write_text(text)
    m = graspc.load(str(d))
    ans = m.compliance(**CASES["rrr2d"])
    sim = gm.settle(m, ans, from_start=False, contacts="contacts")
    assert sim["settled"], sim["velocity"]
    s = sim["simulation"]
    beta = 0.01
    for c, mc, expect in zip(s.contacts, s.mujoco_contacts(), [4.0, 7.0]):
        i, f, pen_mj = mc
        pen = _geometric_penetration(s, c)
        k = f[0] / pen * 1e-3  # N/mm
        v_n = abs(float(s.data.efc_vel[s.data.contact[i].efc_address]))
        tol = 10 * beta * v_n / pen + 1e-6
        print(f"{c['name']}: f_n {f[0]:.4f} N, penetration {pen * 1e3:.4f} mm, k {k:.6f} N/mm "
              f"(k_n {expect}, rel. error {abs(k / expect - 1):.1e}, tol {tol:.1e})")
        assert f[0] > 0.1, "the Fig. 3 command squeezes the ball"
        assert abs(pen - pen_mj) < 1e-12
        assert abs(k / expect - 1) <= tol


def test_contacts_solref_uses_mujocos_inverse_weights():
    """The writer computes each pair's A (the two bodies' body_invweight0) itself, from
    the synthesised links; MuJoCo computes it at load. solref[0] = −k_n (1 − d) A with
    d = 0.99 must give back the model files' k_n (rrr2d 10, dlr_hit_ii 30 N/mm: their
    contact stiffnesses are isotropic, so k_n is that value) from MuJoCo's own A, to rounding
    (1e-12 relative: a sum of a few dozen products of order-one numbers)."""
    import mujoco

    for name, k_n in [("rrr2d", 10.0), ("dlr_hit_ii", 30.0)]:
        m = graspc.load(name)
        mj = mujoco.MjModel.from_xml_string(m.export_mjcf(contacts="contacts"))
        assert mj.npair == len(m.compliance()["contacts"])
        for p in range(mj.npair):
            b1 = mj.geom_bodyid[mj.pair_geom1[p]]
            b2 = mj.geom_bodyid[mj.pair_geom2[p]]
            a = mj.body_invweight0[b1][0] + mj.body_invweight0[b2][0]
            k = -mj.pair_solref[p][0] / ((1 - 0.99) * a) * 1e-3
            assert abs(k / k_n - 1) < 1e-12, (name, mj.pair(p).name, k)
            # and the damper c = β k_n (β = 10 ms)
            assert abs(mj.pair_solref[p][1] / mj.pair_solref[p][0] - 0.01) < 1e-12


def _vid(m):
    """graspc's VI-D round trip on the DLR/HIT Hand II: the loaded state (k_q + 100,
    σ + 0.6), its C_g the target, Algorithm 1 from the start over k_q and σ."""
    start = m.compliance()
    kq0 = np.asarray(start["state"]["kq"], float)
    loaded = m.compliance(kq=list(kq0 + 100.0), sigma=[0.6])
    return start, m.regulate(loaded["compliance"], vary="kq,sigma")


def test_vid_transition_in_contacts_mode_keeps_the_ball():
    """The paper's VI-D check with MuJoCo's own contacts: from the start (every contact
    touching at zero force) to graspc's regulated answer (k_q 250, σ 0.6) over 1 s, no
    gravity (the paper's problem has no load: graspc's answer is for w = 0, and so is
    this run). No contact loses touch once it has touched; each contact slides by less
    than 1e-3 of the ball's radius (0.044 mm) over the path — the stated distance: a
    grasp that holds by static friction, with only MuJoCo's friction creep, where one
    that slid at its cone travels millimetres (the rrr2d ball from its unloaded start);
    the final pose and contact forces are graspc's within
    graspc.mujoco.contacts_tolerances (rolling, tangential compliance, creep; stated
    there and in docs/mujoco.md)."""
    import time

    m = graspc.load("dlr_hit_ii")
    start, answer = _vid(m)
    assert answer["stop_reason"] == "converged"
    t = time.time()
    path = gm.transition(m, start, answer, seconds=1.0, contacts="contacts")
    wall = time.time() - t
    fin, st = path["final"], answer["state"]
    tol = gm.contacts_tolerances(m, start, answer, path)
    err_p = float(np.abs(fin["u"][:3] - np.asarray(st["u"][:3])).max())
    err_r = float(np.linalg.norm(fin["u"][3:]))
    err_f = float(np.abs(fin["f"] - np.asarray(st["f"])).max())
    print(f"VI-D contacts: wall {wall:.1f} s; settled {fin['settled']} (+{fin['time']:.2f} s); "
          f"lost {path['lost_touch']}; slip {np.round(path['slip_distance'], 4)} mm; "
          f"position {err_p:.3e} mm (tol {tol['position']:.3e}), rotation {err_r:.2e} rad "
          f"(tol {tol['rotation']:.2e}), f {err_f:.3e} N (tol {tol['force']:.3e})")
    assert fin["settled"]
    assert not path["lost_touch"]
    assert path["touching"][-1].all(), "every contact touches at the end"
    assert np.all(path["slip_distance"] < 1e-3 * 44.0), path["slip_distance"]
    # after the first 0.1 s (the start has no squeeze: the first motion is at the cone
    # with f_n < 1 mN) every contact stays strictly inside its cone
    late = path["time"] - path["time"][0] > 0.1
    assert np.nanmax(path["friction_usage"][late]) < 1.0 - gm.CONE_SLACK
    assert err_p <= tol["position"]
    assert err_r <= tol["rotation"]
    assert err_f <= tol["force"]
    # the contact stiffness at the answer is k_n = 30 N/mm (test_contacts_normal_stiffness_is_k_n)
    for c in fin["contacts"]:
        assert abs(c["normal_force"] / c["penetration"] / 30.0 - 1.0) < 1e-2


def test_vid_opening_command_drops_the_ball_in_contacts_mode():
    """Gravity 9.81 m/s² along +x of {A} (the palm faces down: its normal +x points at
    the ball, which the fingertips press into it against its weight). graspc's VI-D
    answer holds the ball under that weight (valid); MuJoCo, started there, keeps all
    four contacts for 1 s. An opening command (σ = −0.12, the synergy's lower bound) is
    not a grasp for graspc (object_released: every contact would open) and in MuJoCo
    the ball falls away from the palm: no fingertip touches it after 1 s and it has
    fallen by more than its radius (44 mm) along +x."""
    m = graspc.load("dlr_hit_ii")
    _, answer = _vid(m)
    g = [9.81, 0.0, 0.0]
    held = gm.hold(m, answer, 1.0, gravity=g)
    weight = [held["mass"] * 9.81, 0.0, 0.0, 0.0, 0.0, 0.0]
    st = answer["state"]
    assert m.compliance(kq=st["kq"], sigma=st["sigma"], w=weight)["valid"]
    assert held["min_touching"] == held["contacts"] == 4, held
    opening = dict(kq=st["kq"], sigma=[-0.12])
    with pytest.raises(graspc.GraspcError) as e:
        m.compliance(w=weight, **opening)
    assert "object_released" in e.value.message
    bad = dict(answer["state"])
    bad["sigma"] = [-0.12]
    dropped = gm.hold(m, bad, 1.0, gravity=g)
    print(f"held: drift {held['drift']:.3f} mm; opened: fell {dropped['u_end'][0] - dropped['u_start'][0]:.1f} mm, "
          f"touching {dropped['touching']}")
    assert dropped["touching"] == 0
    assert dropped["u_end"][0] - dropped["u_start"][0] > 44.0
