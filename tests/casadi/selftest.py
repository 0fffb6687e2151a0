#!/usr/bin/env python3
"""Self-test of graspc_casadi.py (not of graspc): for each model directory given (default
models/rrr2d): residual at the initial state, Phi* against central finite differences of
the residual, symmetry of C_g at a loaded equilibrium and C_g against re-solving the
equilibrium for a perturbed w. For rrr2d also C_g at the initial state against the
paper's eq. (43). Exit status 1 on any failure."""

import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import graspc_casadi as g  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
RRR2D_CG = np.array([[8.38, 0, 0.16], [0, 6.31, 0], [0.16, 0, 0.01]])  # paper eq. (43), truncated
# exact value: the closed form of tests/compliance.rs at k_q = 300, k_c = 10 (C11 = 503/60,
# C22 = 63503/10060, C33 = 503/37500, C13 = 1/6)
RRR2D_CG_EXACT = np.array([[503 / 60, 0, 1 / 6], [0, 63503 / 10060, 0], [1 / 6, 0, 503 / 37500]])

failures = []


def check(ok, msg):
    print(("ok   " if ok else "FAIL ") + msg)
    if not ok:
        failures.append(msg)


def newton(eq, pd, pi):
    for _ in range(60):
        E, Pd = eq.evaluate(pd, pi)[0:2]
        if np.abs(E).max() < 1e-11:
            break
        pd = pd - np.linalg.solve(Pd, E)
    return pd, np.abs(eq.evaluate(pd, pi)[0]).max()


def run(model):
    M = g.load_model(model)
    g.check_planar(M)
    eq = g.Equations(M)
    pd0, pi0 = map(np.array, eq.initial())
    E, Pd, Pi, B, C0 = eq.evaluate(pd0, pi0)
    if all(c["oxyz"] is None for c in M.contacts):  # else the start is strained
        check(np.abs(E).max() < 1e-9, f"{M.name}: |E(initial)| = {np.abs(E).max():.3g}")
    rng = np.random.default_rng(0)
    pd = pd0 + 0.3 * rng.standard_normal(pd0.size)
    pi = pi0 + 0.3 * rng.standard_normal(pi0.size)
    E, Pd, Pi = eq.evaluate(pd, pi)[0:3]
    h = 1e-6
    fd = np.column_stack([(eq.evaluate(pd + h * e, pi)[0] - eq.evaluate(pd - h * e, pi)[0]) / (2 * h)
                          for e in np.eye(pd.size)])
    fi = np.column_stack([(eq.evaluate(pd, pi + h * e)[0] - eq.evaluate(pd, pi - h * e)[0]) / (2 * h)
                          for e in np.eye(pi.size)])
    sc = max(1.0, np.abs(Pd).max())
    check(np.abs(Pd - fd).max() < 1e-6 * sc, f"{M.name}: Phi_d* vs FD {np.abs(Pd - fd).max():.3g}")
    check(np.abs(Pi - fi).max() < 1e-6 * sc, f"{M.name}: Phi_i* vs FD {np.abs(Pi - fi).max():.3g}")
    check(C0 is not None, f"{M.name}: C_g at initial state exists")
    np.set_printoptions(precision=5, suppress=True, linewidth=150)
    print(f"C_g(initial) =\n{C0}")
    if M.name == "rrr2d":
        check(np.abs(C0 - RRR2D_CG).max() < 0.01, "rrr2d: C_g(initial) matches paper eq. (43)")
        # rounding only: 1e-12 relative to the largest entry
        err = np.abs(C0 - RRR2D_CG_EXACT).max()
        check(err < 1e-12 * 503 / 60, f"rrr2d: C_g(initial) equals the closed form ({err:.2g})")
    # loaded equilibrium
    pi = pi0.copy()
    pi[:M.n_u] = np.r_[[1.0] * (M.n_u // 2), [10.0] * (M.n_u - M.n_u // 2)] * rng.standard_normal(M.n_u)
    pi[M.n_u + M.n_q:] = 0.05 * rng.standard_normal(M.n_s)
    pd, r = newton(eq, pd0.copy(), pi)
    check(r < 1e-9, f"{M.name}: loaded equilibrium residual {r:.3g}")
    C = eq.evaluate(pd, pi)[4]
    check(np.abs(C - C.T).max() < 1e-9 * np.abs(C).max(), f"{M.name}: C_g symmetric at loaded equilibrium")
    h = 1e-5
    Cfd = np.zeros((M.n_u, M.n_u))
    for k in range(M.n_u):
        e = np.zeros(pi.size)
        e[k] = h
        a = newton(eq, pd.copy(), pi + e)[0]
        b = newton(eq, pd.copy(), pi - e)[0]
        Cfd[:, k] = (a[:M.n_u] - b[:M.n_u]) / (2 * h)
    check(np.abs(C - Cfd).max() < 1e-6 * max(1, np.abs(C).max()),
          f"{M.name}: C_g vs re-solved du/dw {np.abs(C - Cfd).max():.3g}")


if __name__ == "__main__":
    for m in sys.argv[1:] or [os.path.join(ROOT, "models", "rrr2d")]:
        run(m)
    sys.exit(1 if failures else 0)
