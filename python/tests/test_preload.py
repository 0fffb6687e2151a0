"""`Model.preload`: the CLI's `graspc preload` from Python, checked against single solves
(`Model.compliance`) at the answer, independent of the optimiser."""

import graspc


def test_preload_answer_reproduces_with_single_solves():
    m = graspc.load("dlr_hit_ii")
    w = [0.0, 0.0, -0.1, 0.0, 0.0, 0.0]
    out = m.preload(w=w, sigma=[0.1], grip=2.0)
    assert out["stop_reason"] == "converged"
    assert out["valid"]
    assert abs(out["grip"] - 2.0) <= 1e-6 * 2.0
    sigma = list(out["state"]["sigma"])
    worst = 1.0
    for load in (w, [0.0] * 6):
        c = m.compliance(sigma=sigma, w=load)
        assert c["valid"]
        for contact in c["contacts"]:
            u = contact["friction_usage"]
            if contact.get("closed", True) and u is not None and u == u:
                worst = min(worst, 1.0 - u)
    # the reported margin is the smallest over the loaded and unloaded states
    assert abs(worst - out["min_friction_margin"]) < 1e-9


def test_preload_refuses_both_w_and_wrenches():
    m = graspc.load("dlr_hit_ii")
    try:
        m.preload(w=[0.0] * 6, wrenches=[[0.0] * 6])
    except graspc.GraspcError as e:
        assert e.kind == "usage"
    else:
        raise AssertionError("preload took both w and wrenches")
