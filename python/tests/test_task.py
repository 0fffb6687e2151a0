"""``Model.regulate(task=...)`` takes the terms ``graspc regulate --task`` reads: the
pinch3d case of tests/task.rs (0.25 mm/N along z, at most 3.5 mm/N along x, at most
4.2 mm/N across z), checked on C_g re-solved by ``compliance`` at the answer's k_q and σ
with numpy's own eigenvalues, and a target of ``None`` (the task alone)."""

import numpy as np
import pytest

import graspc


def test_task_alone_meets_its_equality_and_bounds():
    m = graspc.load("pinch3d")
    task = [
        {"direction": "z", "compliance": 0.25},
        {"direction": [1, 0, 0], "max": 3.5},
        {"plane_normal": "z", "max": 4.2},
    ]
    out = m.regulate(None, "kq,sigma", task=task)
    assert out["converged"], out["stop_reason"]
    c = np.asarray(
        m.compliance(kq=out["state"]["kq"], sigma=out["state"]["sigma"])["compliance"]
    )[:3, :3]
    c = 0.5 * (c + c.T)
    # the equality to the loop's tolerance (1e-10 relative, the default without printed
    # digits) and the bounds to its feasibility tolerance (1e-9 relative)
    assert abs(c[2, 2] - 0.25) <= 1e-10 * 0.25 + 1e-12
    assert c[0, 0] <= 3.5 * (1 + 1e-9)
    across = np.linalg.eigvalsh(c[:2, :2]).max()
    assert across <= 4.2 * (1 + 1e-9)
    terms = out["task"]
    assert [t["kind"] for t in terms] == ["compliance", "max", "max"]
    # the x bound is the one the answer sits on (within the 1e-6 relative slack at which
    # the loop counts a bound active)
    assert terms[1]["active"] is True and 3.5 - c[0, 0] <= 1e-6 * 3.5
    assert terms[2]["active"] is False
    assert terms[2]["achieved"] == pytest.approx(across, rel=1e-12)


def test_a_bad_task_is_a_named_error():
    m = graspc.load("pinch3d")
    with pytest.raises(graspc.GraspcError) as e:
        m.regulate(None, "kq,sigma", task=[{"direction": "x", "max": -1}])
    assert "must be a number > 0" in str(e.value)
