"""Sweeps from Python: serial (threads) and on a Dask LocalCluster of two workers."""

import numpy as np
import pytest
from dask.distributed import Client, LocalCluster

import graspc


def cases():
    # the common study: C_g over σ1 at three stiffness levels
    return [
        {"kq": kq, "sigma": [s, 0.0, 0.0]}
        for kq in (250.0, 300.0, 350.0)
        for s in np.linspace(-0.3, 0.3, 20)
    ]


def test_serial_sweep_equals_single_calls():
    m = graspc.load("rrr2d")
    out = m.sweep(cases(), continuation=False)
    assert [r["case"] for r in out] == list(range(60))
    for c, r in zip(cases(), out):
        single = m.compliance(kq=c["kq"], sigma=c["sigma"])
        # no continuation: the same computation as the single call, bit for bit
        np.testing.assert_array_equal(r["compliance"], single["compliance"])
        assert r["valid"] == single["valid"]
        assert r["input"]["kq"] == c["kq"]


def test_a_bad_case_is_an_error_line_not_an_exception():
    out = graspc.load("rrr2d").sweep([{"kq": 300}, {"kq": [1, 2]}, {"kq": 350}])
    assert "error" not in out[0] and "error" not in out[2]
    assert out[1]["error"]["kind"] == "usage"
    with pytest.raises(graspc.GraspcError) as e:
        graspc.load("rrr2d").sweep([{"stiffness": 3}])
    assert e.value.kind == "input_file" and "stiffness" in e.value.message


def test_dask_local_cluster_of_two_workers_equals_serial():
    serial = graspc.sweep("rrr2d", cases(), continuation=False)
    serial_cont = graspc.sweep("rrr2d", cases())
    with LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster, Client(cluster) as client:
        assert len(client.scheduler_info()["workers"]) == 2
        dist = graspc.sweep("rrr2d", cases(), client=client, chunk=7, continuation=False)
        dist_cont = graspc.sweep("rrr2d", cases(), client=client, chunk=7)
    assert [r["case"] for r in dist] == list(range(60))
    for a, b in zip(dist, serial):
        # the same computation on another process: identical
        np.testing.assert_array_equal(a["compliance"], b["compliance"])
        assert a["input"]["kq"] == b["input"]["kq"]
        np.testing.assert_array_equal(a["input"]["sigma"], b["input"]["sigma"])
    for a, b in zip(dist_cont, serial_cont):
        # with continuation the chunks start at other cases than the serial run's; both
        # solves stop at ‖W_e E‖∞ ≤ 1e-12, which leaves C_g within 1e-12 relative (the
        # CLI's 1000-case test measures 1e-13 on dlr_hit_ii)
        scale = np.abs(b["compliance"]).max()
        assert np.abs(a["compliance"] - b["compliance"]).max() <= 1e-12 * scale
