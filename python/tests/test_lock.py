"""`graspc.load(..., lock=[...])`: the CLI's `--lock` as a load-time option."""

import json
import subprocess
from pathlib import Path

import numpy as np
import pytest

import graspc

ROOT = Path(__file__).resolve().parents[2]


def test_lock_runs_the_files_in_the_interpreter_and_holds_the_joint():
    m = graspc.load(str(ROOT / "models" / "rrr2d"), lock=["f1_j1"])
    assert m.evaluation == "jit"
    out = m.compliance(sigma=[0.05, 0.02, 0.01])
    assert out["converged"] is True
    q = np.asarray(out["state"]["q"])
    # S's row of f1_j1 is e_1: the locked joint sits at σ_1 to the solver's 1e-11 (rad)
    assert abs(q[0] - 0.05) <= 1e-10
    # the answer is the CLI's, key for key and number for number (the same interpreter)
    cli = subprocess.run(
        [str(ROOT / "target" / "release" / "graspc"), "compliance", "models/rrr2d",
         "--lock", "f1_j1", "--sigma", "0.05,0.02,0.01", "--json"],
        cwd=ROOT, capture_output=True, text=True, check=True)
    c = json.loads(cli.stdout)
    assert np.allclose(out["compliance"], np.asarray(c["compliance"]), rtol=1e-12, atol=0)


def test_an_unknown_joint_to_lock_lists_the_joints():
    with pytest.raises(graspc.GraspcError) as e:
        graspc.load(str(ROOT / "models" / "rrr2d"), lock=["thumb"])
    assert "thumb" in str(e.value) and "f1_j1, f1_j2" in str(e.value)
