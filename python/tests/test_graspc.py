"""The graspc Python package against the paper's planar example (Sec. VI) and the CLI's
contract (same keys, same errors)."""

import itertools
import json
import math
import subprocess
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

import graspc

ROOT = Path(__file__).resolve().parents[2]


def test_paper_43_initial_compliance_exactly():
    m = graspc.load("rrr2d")
    assert m.evaluation == "compiled"
    c = m.compliance()
    assert c["converged"] is True
    C = c["compliance"]
    assert isinstance(C, np.ndarray) and C.shape == (3, 3)
    # (43) at the unloaded start is rational (links 50 mm, k_c = 10 N/mm, k_q = 300):
    # the equilibrium is solved to ‖E‖ ≈ 1e-13 and C_g comes from Φ_d* with
    # rcond ≈ 3e-5, so floating point leaves ≲ 1e-16 / 3e-5 ≈ 4e-12 relative: 1e-9
    exact = {
        (0, 0): Fraction(503, 60),
        (1, 1): Fraction(63503, 10060),
        (2, 2): Fraction(503, 37500),
        (0, 2): Fraction(1, 6),
        (2, 0): Fraction(1, 6),
    }
    for (i, j), v in exact.items():
        assert C[i, j] == pytest.approx(float(v), rel=1e-9), (i, j)
    for i, j in [(0, 1), (1, 0), (1, 2), (2, 1)]:
        assert abs(C[i, j]) < 1e-12 * C[0, 0]
    # the paper prints them truncated to two decimals: 8.38, 6.31, 0.01, 0.16
    printed = [math.floor(C[i, j] * 100) / 100 for i, j in [(0, 0), (1, 1), (2, 2), (0, 2)]]
    assert printed == [8.38, 6.31, 0.01, 0.16]


def test_layout_is_the_runtimes_and_keys_the_states():
    m = graspc.load("rrr2d")
    lay = m.layout
    assert [p["key"] for p in lay] == list(graspc.STATE_KEYS)
    assert graspc.STATE_KEYS == ("u", "f", "tau", "q", "eta", "w", "kq", "sigma")
    d = m.dims
    n = {"u": d["n_u"], "f": d["n_c"], "tau": d["n_q"], "q": d["n_q"], "eta": d["n_s"],
         "w": d["n_u"], "kq": d["n_q"], "sigma": d["n_s"]}
    for side in ["dependent", "independent"]:
        parts = [p for p in lay if p["side"] == side]
        assert [p["offset"] for p in parts] == list(
            itertools.accumulate([0] + [p["length"] for p in parts[:-1]]))
    for p in lay:
        assert p["length"] == n[p["key"]]
    # the parts are a state's fields, with the lengths of an answer's state
    st = m.compliance()["state"]
    for p in lay:
        assert len(st[p["key"]]) == p["length"]


def test_vi_a_regulation_recovers_kq_350():
    m = graspc.load("rrr2d")
    target = m.compliance(kq=350)["compliance"]
    r = m.regulate(target, vary="kq")
    assert r["converged"] is True and r["stop_reason"] == "converged"
    # an exact target (full precision): the regulation meets it to 1e-10 relative
    # residual, i.e. k_q to ≈ 1e-10 relative; 1e-6 as the CLI's test of VI-A
    np.testing.assert_allclose(r["state"]["kq"], 350.0, rtol=1e-6)
    assert r["compliance_residual"] <= 1e-10
    h = r["history"]
    assert [e["iteration"] for e in h] == list(range(len(h)))
    assert all(e["trust_radius"] > 0 for e in h)


def test_vi_a_from_a_4_digit_target_within_tol():
    m = graspc.load("rrr2d")
    r = m.regulate([7.1929, 5.4196, 0.0115, 0, 0.1429, 0], vary="kq", tol=1e-3)
    assert r["converged"] is True
    assert r["compliance_residual"] <= 1e-3
    # the acceptance: k_q within 0.5 of 350 (the CLI test derives why)
    assert np.all(np.abs(r["state"]["kq"] - 350.0) < 0.5)
    # without a tolerance a numpy target counts as exact: not reachable exactly
    r = m.regulate([7.1929, 5.4196, 0.0115, 0, 0.1429, 0], vary="kq")
    assert r["converged"] is False and r["stop_reason"] == "stationary"
    r = m.regulate([7.1929, 5.4196, 0.0115, 0, 0.1429, 0], vary="kq", max_iter=1)
    assert r["stop_reason"] == "iteration_limit" and r["outer_iterations"] == 1


def test_free_entries_and_blocks_as_the_cli_takes_them(tmp_path):
    # the same partial target through Python (None entries) and the CLI (null in JSON):
    # the same regulation, so the same k_q and σ to rounding (1e-9 relative)
    m = graspc.load("rrr2d")
    c = m.compliance(kq=[250, 320, 380, 260, 300, 350], sigma=[0.01, -0.02, 0.015])["compliance"]
    t = [[float(x) for x in row] for row in c]
    for r, k in [(0, 2), (2, 0), (1, 2), (2, 1)]:
        t[r][k] = None
    r = m.regulate(t, vary="kq,sigma", weights="identity")
    f = tmp_path / "t.json"
    f.write_text(json.dumps(t))
    cli = cli_json("regulate", "rrr2d", "--target", str(f), "--vary", "kq,sigma", "--weights", "identity")
    assert r["converged"] is True and cli["converged"] is True
    np.testing.assert_allclose(r["state"]["kq"], cli["state"]["kq"], rtol=1e-9)
    np.testing.assert_allclose(r["state"]["sigma"], cli["state"]["sigma"], rtol=1e-9, atol=1e-12)
    # the answer's target is a numpy array: a free entry is nan there (null in the JSON)
    assert np.isnan(r["target"][0][2]) and r["target"][1][1] == t[1][1]
    # per-entry weights with zeros at the free entries: the same answer again
    w = [[1.0, 1.0, 0.0], [1.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    full = [[float(x) for x in row] for row in c]
    rw = m.regulate(full, vary="kq,sigma", weights=w)
    np.testing.assert_allclose(rw["state"]["kq"], r["state"]["kq"], rtol=1e-9)
    # a block's own flattening (x, y of the planar grasp: 3 values)
    b = m.regulate([c[0][0], c[1][1], c[0][1]], vary="kq", target_block="translational")
    assert b["converged"] is True and np.isnan(b["target"][2][2])
    # the stiffness form: K_des = inv(C) (numpy's), met on K and reported beside C_g
    k = m.regulate(np.linalg.inv(np.asarray(full)), vary="kq,sigma", target_stiffness=True)
    assert k["converged"] is True and k["target_form"] == "stiffness"
    np.testing.assert_allclose(np.linalg.inv(k["compliance"]), k["stiffness"], rtol=1e-9)
    np.testing.assert_allclose(k["compliance"], np.asarray(full), rtol=1e-8, atol=1e-12)
    with pytest.raises(graspc.GraspcError) as e:
        m.regulate(full, vary="kq", target_block="diagonal")
    assert e.value.kind == "usage" and "target_block" in str(e.value)


def cli_json(*args):
    out = subprocess.run(
        [str(ROOT / "target" / "release" / "graspc"), *args, "--json"],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    return json.loads(out.stdout)


def keys(v, prefix=""):
    if isinstance(v, dict):
        out = set()
        for k, x in v.items():
            out |= {prefix + k} | keys(x, prefix + k + ".")
        return out
    if isinstance(v, list) and v and isinstance(v[0], dict):
        return keys(v[0], prefix + "[].")
    return set()


def test_same_keys_and_values_as_the_cli():
    m = graspc.load("rrr2d")
    py = m.compliance(kq=350, sigma=[-0.76, 0.21, 0.54])
    cli = cli_json("compliance", "rrr2d", "--kq", "350", "--sigma=-0.76,0.21,0.54")
    assert keys(py) == keys(cli)
    # the same library call: bit-identical numbers
    np.testing.assert_array_equal(py["compliance"], np.array(cli["compliance"]))
    ev = m.eval(py)
    ev_cli_keys = keys(
        cli_json("eval", "rrr2d", "--state", "docs/examples/rrr2d-state-kq350.json")
    )
    assert keys(ev) == ev_cli_keys
    np.testing.assert_allclose(ev["compliance"], py["compliance"], rtol=0, atol=1e-12)
    r = m.regulate([7.1929, 5.4196, 0.0115, 0, 0.1429, 0], vary="kq", tol=1e-3)
    r_cli = cli_json(
        "regulate", "rrr2d", "--target", "7.1929,5.4196,0.0115,0,0.1429,0", "--vary", "kq",
        "--tol", "1e-3",
    )
    assert keys(r) == keys(r_cli)
    np.testing.assert_allclose(r["state"]["kq"], r_cli["state"]["kq"], rtol=1e-12)


def test_the_native_layer_hands_over_objects_not_json_text():
    # the binding converts the library's results by their serde form: dicts of floats,
    # lists and strings, never a JSON string to parse
    m = graspc.load("rrr2d")
    raw = m._m.compliance(None, None, None)
    assert isinstance(raw, dict) and isinstance(raw["compliance"], list)
    assert isinstance(raw["compliance"][0][0], float)
    assert isinstance(raw["converged"], bool) and isinstance(raw["stop_reason"], str)
    assert isinstance(m._m.fk(None), dict)
    out = m._m.sweep([{"kq": 350}, {"kq": -1}], 1, True)
    assert [type(r) for r in out] == [dict, dict]
    assert out[1]["error"]["kind"] == "usage" and out[1]["error"]["exit_status"] == 2


def test_fk_has_the_cli_keys_and_values():
    m = graspc.load("rrr2d")
    py = m.fk()
    cli = cli_json("fk", "rrr2d")
    assert keys(py) == keys(cli)
    for a, b in zip(py["contacts"], cli["contacts"]):
        assert a["name"] == b["name"]
        np.testing.assert_array_equal(a["hand_position"], np.array(b["hand_position"]))
    # at the start the fingertips touch the ball (radius 25 mm, declared shape): the
    # paper's geometry, (∓25, 50) mm
    np.testing.assert_allclose(py["contacts"][0]["hand_position"][:2], [-25.0, 50.0], atol=1e-9)
    # at a solved state, the state's u and q are used
    s = m.compliance(kq=350, sigma=[-0.76, 0.21, 0.54])
    at = m.fk(s)
    np.testing.assert_allclose(at["u"], s["state"]["u"], rtol=0, atol=0)


def test_a_model_directory_runs_the_compiled_code_when_current():
    m = graspc.load(str(ROOT / "models" / "rrr2d"))
    assert m.evaluation == "compiled"
    c = m.compliance()
    assert c["compliance"][0, 0] == pytest.approx(503 / 60, rel=1e-9)


def test_interpreter_for_a_changed_model(tmp_path):
    src = ROOT / "models" / "rrr2d"
    dst = tmp_path / "rrr2d_soft"
    dst.mkdir()
    for f in src.iterdir():
        text = f.read_text()
        dst.joinpath(f.name).write_text(text)
    m = graspc.load(str(dst))
    # a model directory that was not compiled in runs in the interpreter: same answer
    assert m.evaluation == "jit"
    assert m.compliance()["compliance"][0, 0] == pytest.approx(503 / 60, rel=1e-9)


def test_errors_carry_the_cli_kind_and_message():
    with pytest.raises(graspc.GraspcError) as e:
        graspc.load("no_such_model")
    assert e.value.kind == "unknown_model" and e.value.exit_code == 2
    assert "unknown model `no_such_model`" in e.value.message
    m = graspc.load("rrr2d")
    with pytest.raises(graspc.GraspcError) as e:
        m.compliance(kq=[1.0, 2.0])
    assert e.value.kind == "usage"
    # the argument is named as the Python call names it, not by a CLI flag
    assert e.value.message == "kq: expected 6 values (or one for all), found 2"
    with pytest.raises(graspc.GraspcError) as e:
        m.compliance(kq=-5)
    assert e.value.kind == "usage" and e.value.exit_code == 2
    with pytest.raises(graspc.GraspcError) as e:
        m.regulate(np.eye(2), vary="kq")
    assert e.value.kind == "usage"
    with pytest.raises(graspc.GraspcError) as e:
        m.regulate(np.eye(3), vary="stiffness")
    assert e.value.kind == "usage" and e.value.message.startswith("vary: ")
    with pytest.raises(graspc.GraspcError) as e:
        m.eval({"u": [0, 0]})
    assert e.value.kind == "input_file"


def test_eval_takes_a_compliance_result():
    # a spatial model's answer carries `rotation`, a unilateral one's `closed`: eval takes
    # the whole result (or its "state") and finds the solved state an equilibrium with
    # the same C_g (the state round-trips exactly through JSON; the tangent is recomputed
    # from it, so only rounding separates them: 1e-9 relative)
    for name, kw in [("pinch3d", {}), ("rrr2d_palm", {"w": [0, -0.2, 0]}), ("rrr2d", {})]:
        m = graspc.load(name)
        c = m.compliance(**kw)
        for given in (c, c["state"]):
            e = m.eval(given)
            assert e["equilibrium"] is True, name
            assert e["valid"] == c["valid"], name
            assert np.allclose(e["compliance"], c["compliance"], rtol=1e-9, atol=0), name
    # a state moved 20 mm off its equilibrium is reported as none (and not valid)
    m = graspc.load("rrr2d")
    st = dict(m.compliance()["state"])
    st["u"] = st["u"] + np.array([20.0, 0.0, 0.0])
    e = m.eval(st)
    assert e["equilibrium"] is False and e["valid"] is False
    assert any("not an equilibrium" in w for w in e["warnings"])
    # an unknown field is named by the same parser as the CLI's
    with pytest.raises(graspc.GraspcError) as err:
        m.eval({**m.compliance()["state"], "bogus": 1})
    assert err.value.kind == "input_file" and "bogus" in err.value.message
    assert err.value.exit_status == 2 and err.value.exit_code == 2


def test_out_of_bounds_inputs_are_usage_errors():
    m = graspc.load("rrr2d")
    with pytest.raises(graspc.GraspcError) as e:
        m.compliance(kq=1000)
    assert e.value.kind == "usage" and e.value.exit_status == 2
    assert "kq[f1_j1] = 1000 is above kq_max = 400" in e.value.message
    with pytest.raises(graspc.GraspcError) as e:
        m.regulate(m.compliance()["compliance"], vary="kq", max_iter=10**9)
    assert e.value.kind == "usage" and e.value.message.startswith("max_iter: ")
