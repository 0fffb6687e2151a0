"""Model.view: the self-contained 3D page of ``graspc view`` (the CLI's browser test,
tests/view.rs, renders it in Chromium; here the page's contract from Python)."""

import json
import re

import pytest

import graspc


def _scene(html: str) -> dict:
    m = re.search(
        r'<script type="application/json" id="graspc-scene">(.*?)</script>', html, re.S
    )
    assert m, "the page carries its scene"
    return json.loads(m.group(1))


def test_view_of_the_start_is_one_self_contained_page():
    m = graspc.load("dlr_hit_ii")
    v = m.view()
    assert isinstance(v, graspc.View)
    html = str(v)
    assert html == v.html and html.startswith("<!DOCTYPE html>")
    # no network: the CSP allows none and nothing external is named
    assert "default-src 'none'" in html
    assert 'src="http' not in html and "<link " not in html
    scene = _scene(html)
    assert scene["model"] == "dlr_hit_ii"
    assert len(scene["frames"]) == 1
    # the shipped model has no visuals: its links are drawn as primitives (segments)
    assert scene["visuals"] == [] and len(scene["frames"][0]["segments"]) > 0
    cam = scene["camera"]
    assert set(cam) >= {"position", "target", "up", "fov_deg", "near", "far"}
    # Jupyter shows it in an iframe whose srcdoc is the escaped page
    r = v._repr_html_()
    assert r.startswith("<iframe") and "srcdoc=" in r and "&lt;!DOCTYPE html&gt;" in r


def test_view_of_a_state_and_of_a_history():
    m = graspc.load("rrr2d")
    a = m.compliance()
    one = _scene(str(m.view(state=a)))
    assert one["kind"] == "planar" and one["frames"][0]["equilibrium"] is True
    # kq = 500 is above the model's kq_max: that case fails, is left out and named
    answers = m.sweep([{"kq": 300}, {"kq": 350}, {"kq": 400}, {"kq": 500}])
    v = m.view(history=answers)
    many = _scene(v.html)
    assert [f["label"] for f in many["frames"]] == ["case 0", "case 1", "case 2"]
    assert any("case 3 failed" in w for w in v.warnings), v.warnings
    # the inputs of a solve move the equilibrium: σ moves the object from the start
    loaded = _scene(m.view(sigma=[0.05, 0.02, 0.01]).html)
    assert loaded["frames"][0]["object"] != one["frames"][0]["object"]


def test_view_errors_are_graspc_errors():
    m = graspc.load("rrr2d")
    with pytest.raises(graspc.GraspcError) as e:
        m.view(history=[])
    assert e.value.kind == "input_file"
