"""Sweeps from Python: serial (threads) and on a Dask LocalCluster of two workers."""

import itertools
import signal
import threading
import time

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


def test_sweep_iter_yields_the_list_answers_in_order_and_lazily():
    m = graspc.load("rrr2d")
    listed = m.sweep(cases(), continuation=False)
    # batches of 7: each batch is one native sweep; without continuation the answers
    # do not depend on the batches, bit for bit
    it = m.sweep_iter(iter(cases()), continuation=False, batch=7)
    assert not isinstance(it, list)
    streamed = list(it)
    assert [r["case"] for r in streamed] == list(range(60))
    for a, b in zip(streamed, listed):
        np.testing.assert_array_equal(a["compliance"], b["compliance"])
        assert a["input"]["kq"] == b["input"]["kq"]
        np.testing.assert_array_equal(a["input"]["sigma"], b["input"]["sigma"])

    # an endless generator of cases: the iterator reads one batch at a time
    def endless():
        k = 0
        while True:
            yield {"kq": 250.0 + (k % 100)}
            k += 1

    first = list(itertools.islice(m.sweep_iter(endless(), batch=16), 40))
    assert [r["case"] for r in first] == list(range(40))
    assert first[39]["state"]["kq"][0] == 289.0


def test_sweep_iter_names_a_bad_line_counted_from_the_first_case():
    m = graspc.load("rrr2d")
    got = []
    with pytest.raises(graspc.GraspcError) as e:
        for r in m.sweep_iter([{"kq": 300}] * 5 + [{"stiffness": 3}], batch=4):
            got.append(r)
    assert e.value.kind == "input_file" and "line 6" in e.value.message
    assert [r["case"] for r in got] == [0, 1, 2, 3]
    with pytest.raises(graspc.GraspcError) as e:
        m.sweep_iter([], batch=0)
    assert e.value.kind == "usage"


def _interrupt_after(seconds):
    """SIGINT to this process from a timer thread, as Ctrl-C would send it. Python's own
    SIGINT handler is installed first: a process started in the background by a
    non-interactive shell (a CI script's `cmd &`) inherits SIGINT ignored, and Python then
    leaves it ignored, so no KeyboardInterrupt could arise whatever graspc does."""
    signal.signal(signal.SIGINT, signal.default_int_handler)
    t = threading.Timer(seconds, lambda: signal.raise_signal(signal.SIGINT))
    t.start()
    return t


def test_a_sweep_stops_on_ctrl_c():
    m = graspc.load("rrr2d")
    # 400 000 cases: tens of seconds of solves (the run went on 196 s after
    # SIGINT); the lines are built before the timer starts, so the signal lands in the
    # native sweep
    cases = [{"sigma": [0.6 * k / 400_000, 0, 0]} for k in range(400_000)]
    timer = _interrupt_after(0.5)
    t0 = time.monotonic()
    try:
        with pytest.raises(KeyboardInterrupt):
            m._m.sweep(cases, 1, True)
    finally:
        timer.cancel()
    # the check runs every 50 ms and after every chunk (≤ 64 cases of ≈ 50 µs): 2 s
    # after the signal leaves room for a busy machine
    elapsed = time.monotonic() - t0
    assert elapsed < 0.5 + 2.0, elapsed


def test_the_list_and_the_iterator_forms_stop_on_ctrl_c():
    m = graspc.load("rrr2d")
    many = [{"sigma": [0.6 * k / 200_000, 0, 0]} for k in range(200_000)]
    for run in (lambda: m.sweep(many, jobs=1), lambda: sum(1 for _ in m.sweep_iter(many, jobs=1))):
        timer = _interrupt_after(0.5)
        t0 = time.monotonic()
        try:
            with pytest.raises(KeyboardInterrupt):
                run()
        finally:
            timer.cancel()
        assert time.monotonic() - t0 < 0.5 + 2.0
