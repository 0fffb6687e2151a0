#!/usr/bin/env python3
"""The paper's dynamic check (Sec. VI-D, "the grasping problem was implemented in the
multi-body dynamics simulator ADAMS"), redone in MuJoCo (docs/mujoco.md).

On the DLR/HIT Hand II: graspc's VI-D round trip (the loaded state k_q + 100, σ + 0.6,
its C_g as the target, Algorithm 1 from the start over k_q and σ) gives the regulated
answer; MuJoCo then ramps the hand's k_q (actuator gains) and σ (controls) from the
start to that answer over one second, lets it settle, and measures C_g there. Printed:
every compared quantity with graspc's value, MuJoCo's, the mismatch, its tolerance and
the tolerance's source; and whether the path kept every contact pushing inside its cone.
Then the same ramp with MuJoCo's own contacts (`contacts` mode, calibrated to k_n; no
gravity, as the paper's problem has no load): whether a contact lost touch, each
contact's slip distance (bound 1e-3 of the ball's radius), and the final pose and
forces against graspc's within the contact models' tolerances
(graspc.mujoco.contacts_tolerances: rolling, tangential compliance, creep).
Exit status 1 if a mismatch exceeds its tolerance or MuJoCo did not come to rest.

Run by scripts/test in the Python package's test venv: python scripts/paper-dynamic.py
"""

import sys

import numpy as np

import graspc
import graspc.mujoco as gm

SAFETY = 10.0  # as python/tests/test_mujoco.py


def main() -> int:
    m = graspc.load("dlr_hit_ii")
    start = m.compliance()
    kq0 = np.asarray(start["state"]["kq"], float)
    loaded = m.compliance(kq=list(kq0 + 100.0), sigma=[0.6])
    answer = m.regulate(loaded["compliance"], vary="kq,sigma")
    print(f"graspc: VI-D round trip {answer['stop_reason']} after "
          f"{len(answer['history'])} iterations; k_q {np.round(answer['state']['kq'], 6)}, "
          f"σ {np.round(answer['state']['sigma'], 6)}")
    path = gm.transition(m, start, answer, seconds=1.0)
    fin = path["final"]
    sim = gm.compliance(m, answer)
    st = answer["state"]
    eps = max(gm.settle(m, answer, from_start=False)["stiffness_ratio"], sim["stiffness_ratio"])
    es = max(fin["velocity"] / fin["decay_rate"] if fin["decay_rate"] > 0 else np.inf,
             sim["settle_error"])
    src = f"S (ε |Δx| + e_s), S = {SAFETY:g}, ε = {eps:.1e} (constraint softness), e_s = {es:.1e} (settling)"
    u_gr = np.asarray(st["u"], float)
    du = np.abs(u_gr - np.asarray(start["state"]["u"], float)).max()
    rows = [
        ("object position (mm)", u_gr[:3], fin["u"][:3], SAFETY * (eps * du + 1e3 * es), src),
        ("object rotation (rad)", np.zeros(3), fin["u"][3:], SAFETY * (eps * du + es), src),
        ("q (rad)", np.asarray(st["q"]), fin["q"],
         SAFETY * (eps * np.abs(st["q"]).max() + es), src),
        ("f (N)", np.asarray(st["f"]), fin["f"],
         SAFETY * (eps * np.abs(st["f"]).max() + 3e4 * es), "S (ε |f| + k_max e_s)"),
    ]
    C = np.asarray(answer["compliance"], float)
    h = sim["steps"]
    row_scale = np.array([1e3] * 3 + [1.0] * 3)
    tol_c = 2 * sim["truncation"] + SAFETY * (eps * np.abs(C).max() + 2 * np.outer(row_scale, 1 / h) * es)
    ok = fin["settled"]
    print(f"MuJoCo: settled {fin['settled']} after the 1 s ramp (+{fin['time']:.2f} s); "
          f"lost touch {path['lost_touch']}, slipped {path['slipped']} "
          f"(min f_n {np.min(path['normal_force']):.3g} N, max usage where f_n > 1 mN "
          f"{np.nanmax(np.where(path['normal_force'] > 1e-3, path['friction_usage'], np.nan)):.3g})")
    print(f"{'quantity':24} {'max mismatch':>13} {'tolerance':>10}  source")
    for name, gr, mj, tol, why in rows:
        err = float(np.abs(np.asarray(mj) - gr).max())
        ok &= err <= tol
        print(f"{name:24} {err:13.2e} {tol:10.2e}  {why}{'' if err <= tol else '  FAIL'}")
    err_c = np.abs(sim["compliance"] - C)
    worst = tuple(int(i) for i in np.unravel_index(np.argmax(err_c / tol_c), C.shape))
    ok &= bool(np.all(err_c <= tol_c))
    print(f"{'C_g (measured)':24} {err_c[worst]:13.2e} {tol_c[worst]:10.2e}  "
          f"2 |C(2h) − C(h)|/3 + S (ε |C| + 2 e_s/h), entry {worst}")
    # MuJoCo's own contacts
    real = gm.transition(m, start, answer, seconds=1.0, contacts="contacts")
    fin = real["final"]
    tol = gm.contacts_tolerances(m, start, answer, real)
    slip_bound = 1e-3 * 44.0
    ok_real = fin["settled"] and not real["lost_touch"] and bool(np.all(real["slip_distance"] < slip_bound))
    print(f"MuJoCo contacts: settled {fin['settled']} (+{fin['time']:.2f} s); lost touch {real['lost_touch']}; "
          f"slip distance (mm) {np.array2string(real['slip_distance'], precision=4)} (bound {slip_bound:.3f}: 1e-3 R)")
    src = (f"S (‖C‖ T + strain_t) + slip, S = 2, T = Σ f_n φ = {tol['tilt']:.3g} N "
           "(rolling on the fingertip spheres)")
    rows = [
        ("object position (mm)", u_gr[:3], fin["u"][:3], tol["position"], src),
        ("object rotation (rad)", np.zeros(3), fin["u"][3:], tol["rotation"], "S (‖C_rf‖ T + max α r/R)"),
        ("f (N)", np.asarray(st["f"]), fin["f"], tol["force"], "S T"),
    ]
    for name, gr, mj, t, why in rows:
        err = float(np.abs(np.asarray(mj) - gr).max())
        ok_real &= err <= t
        print(f"{name:24} {err:13.2e} {t:10.2e}  {why}{'' if err <= t else '  FAIL'}")
    ok &= ok_real
    print("dynamic check:", "pass" if ok else "FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
