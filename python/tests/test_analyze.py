"""``Model.analyze`` (issue 27) against independent computations: numpy and scipy on the
G and J that ``analyze`` prints (checked equal to ``eval``'s) and the synergy matrix of
the model file, with the scalings of docs/analysis.md written out here; ε by brute force
(the primitive wrenches built here from the model file's normals and μ, their hull by
scipy's ConvexHull); the controllable internal forces by re-solving the equilibrium.
Nothing here calls graspc's implementation of a measure."""

import math
import tomllib
from pathlib import Path

import numpy as np
import pytest
from scipy.linalg import null_space, subspace_angles
from scipy.spatial import ConvexHull

import graspc

ROOT = Path(__file__).resolve().parents[2]

# Rounding-level agreement: every check below compares two computations of the same
# quantity from the same printed matrices (entries O(1) after scaling, a few dozen
# flops each), whose rounding is ~1e-15 relative; 1e-10 leaves room for the SVDs' and
# the hulls' own rounding without letting a wrong formula through (a wrong scaling or
# a wrong matrix changes these numbers at O(1)).
REL = 1e-10
# Null spaces: the largest principal angle between the printed subspace and scipy's,
# in rad; the SVD's null vectors are accurate to ~ε/gap (gap: the smallest nonzero
# singular value, ≳ 1e-2 here), so ~1e-13; 1e-8 is the margin.
ANGLE = 1e-8

# (model, analyze arguments): the DLR/HIT hand under a preload σ = 0.3 (its start has
# zero contact force, every unilateral contact at its switch, so re-solving along −δσ
# would open them), with 4-edge cones so that ε_L∞ (5⁴ = 625 points) is computed
# the spatial pinch is no force closure as shipped (a_tip's normal is 38° off the line to
# b_tip, outside its μ = 0.5 cone: ε = 0 both ways); "pinch3d_mu" is a copy with μ = 1.5
# (cones of 56°), run through the interpreter, where it is
CASES = [
    ("rrr2d", {}),
    ("rrr2d", {"sigma": [-0.76, 0.21, 0.54], "kq": [350.0]}),
    ("pinch3d", {}),
    ("pinch3d_mu", {}),
    ("dlr_hit_ii", {"sigma": [0.3], "cone_edges": 4}),
]


def model_file(d):
    with open(Path(d) / "model.toml", "rb") as f:
        return tomllib.load(f)


def components(kind, planar):
    """The contact-force components of a contact kind (docs/model-format.md): indices of
    (fx, fy, fz, mx, my, mz)."""
    if planar:
        return {"hard": [0, 1], "complete": [0, 1, 5]}[kind]
    return {"hard": [0, 1, 2], "soft": [0, 1, 2, 5], "complete": [0, 1, 2, 3, 4, 5]}[kind]


class Setup:
    """The printed matrices and the scalings written out from the definitions."""

    def __init__(self, name, kwargs, d):
        self.name = name
        self.m = graspc.load(str(d))
        self.kwargs = kwargs
        self.a = self.m.analyze(**kwargs)
        self.toml = model_file(d)
        a = self.a
        self.G = a["grasp_matrix"]
        self.J = a["hand_jacobian"]
        self.L = a["length_scale"]
        self.S = np.array(self.toml["synergy"]["matrix"], dtype=float)
        n_u, n_c = self.G.shape
        self.n_u, self.n_c = n_u, n_c
        self.planar = n_u == 3
        # wrench rows: moments (planar row 2, spatial rows 3..5) divided by L
        self.dw = np.ones(n_u)
        self.dw[2 if self.planar else 3:] = self.L
        # contact-force components: moments (N·mm) counted in N·mm / L
        self.df = np.ones(n_c)
        self.comps = []
        col = 0
        for c in self.toml["contact"]:
            comp = components(c.get("type", "hard"), self.planar)
            self.comps.append((c, col, comp))
            for k, d in enumerate(comp):
                if d >= 3:
                    self.df[col + k] = self.L
            col += len(comp)
        assert col == n_c
        self.Gs = (self.G / self.dw[:, None]) * self.df[None, :]
        # J: contact rows as the forces' (rotations × L), joint (angle) columns / L
        self.Js = (self.J * self.df[:, None]) / self.L
        self.JSs = self.Js @ self.S  # σ̃ = L σ: (J S)~ = D_f J S / L


@pytest.fixture(scope="module", params=CASES, ids=["rrr2d", "rrr2d-fig3", "pinch3d", "pinch3d_mu", "dlr_hit_ii"])
def setup(request, tmp_path_factory):
    name, kwargs = request.param
    d = ROOT / "models" / name
    if name == "pinch3d_mu":
        d = tmp_path_factory.mktemp("models") / name
        d.mkdir()
        src = ROOT / "models" / "pinch3d"
        (d / "pinch3d.urdf").write_bytes((src / "pinch3d.urdf").read_bytes())
        text = (src / "model.toml").read_text()
        assert text.count("friction = 0.5") == 2
        (d / "model.toml").write_text(text.replace("friction = 0.5", "friction = 1.5"))
    s = Setup(name, kwargs, d)
    if name == "pinch3d_mu":
        assert s.m.evaluation == "jit"
        assert s.a["quality"]["force_closure"] is True
    return s


def close(a, b, rel=REL, what=""):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    scale = max(float(np.max(np.abs(b))) if b.size else 0.0, 1e-300)
    assert a.shape == b.shape, what
    assert float(np.max(np.abs(a - b))) <= rel * scale, f"{what}: {a} vs {b}"


def test_the_matrices_are_evals(setup):
    e = setup.m.eval(setup.a["state"])
    np.testing.assert_array_equal(setup.G, e["blocks"]["grasp_matrix"])
    np.testing.assert_array_equal(setup.J, e["blocks"]["hand_jacobian"])
    np.testing.assert_array_equal(setup.a["compliance"], e["compliance"])
    close(setup.a["grasp_matrix_scaled"], setup.Gs, 1e-14, "G̃")
    close(setup.a["synergy_matrix"], setup.S, 0.0, "S")


def test_singular_value_measures(setup):
    a, q = setup.a, setup.a["quality"]
    sg = np.linalg.svd(setup.Gs, compute_uv=False)
    close(a["grasp_matrix_singular_values"], sg, what="σ(G̃)")
    assert a["grasp_matrix_rank"] == np.sum(sg > a["rank_tolerance"] * sg[0])
    close(q["min_singular_value_g"], sg[-1], what="σ_min(G̃)")
    close(q["isotropy_index"], sg[-1] / sg[0], what="isotropy")
    n = setup.n_u
    ball = math.pi ** (n / 2) / math.gamma(n / 2 + 1)
    close(q["wrench_ellipsoid_volume"], ball * np.prod(sg), what="volume")
    sj = np.linalg.svd(setup.Js, compute_uv=False)
    close(a["hand_jacobian_singular_values"], sj, what="σ(J̃)")
    sjs = np.linalg.svd(setup.JSs, compute_uv=False)
    assert abs(q["hand_min_singular_value"] - sjs[-1]) <= REL * sjs[0]
    # H̃ = G̃⁺ᵀ J̃S̃: distance to singularity, uniformity, the ellipsoids
    H = np.linalg.pinv(setup.Gs).T @ setup.JSs
    sh = np.linalg.svd(H, compute_uv=False)
    assert abs(q["singularity_distance"] - sh[-1]) <= REL * sh[0]
    tol = a["rank_tolerance"]
    if sh[-1] > tol * sh[0]:
        close(q["uniformity"], sh[0] / sh[-1], what="uniformity")
    else:
        assert q["uniformity"] is None
    # the velocity ellipsoid is {H̃ζ : |ζ| ≤ 1}: Σ l² a aᵀ = H̃ H̃ᵀ; the force ellipsoid has
    # the same axes and lengths 1/l (infinite where l = 0)
    ve, fe = q["velocity_ellipsoid"], q["force_ellipsoid"]
    axes = np.atleast_2d(ve["axes"])
    lengths = np.asarray(ve["lengths"], dtype=float)
    close(sum(l * l * np.outer(x, x) for l, x in zip(lengths, axes)), H @ H.T, what="H̃H̃ᵀ")
    close(np.atleast_2d(fe["axes"]), axes, 0.0, "force axes")
    for lv, lf in zip(lengths, fe["lengths"]):
        if lv > tol * sh[0]:
            assert lf == pytest.approx(1.0 / lv, rel=REL)
        else:
            assert lf is None or math.isnan(lf)


def angle(printed, expected):
    """The largest principal angle between two subspaces given by column bases."""
    if printed.shape[1] == 0 or expected.shape[1] == 0:
        assert printed.shape[1] == expected.shape[1]
        return 0.0
    return float(np.max(subspace_angles(printed, expected)))


def test_null_spaces(setup):
    a = setup.a
    tol = a["rank_tolerance"]
    # internal forces: null(G̃) in scaled forces, back to f = D_f f̃
    expected = setup.df[:, None] * null_space(setup.Gs, rcond=tol)
    printed = np.atleast_2d(np.asarray(a["internal_forces"]["basis"], dtype=float).reshape(-1, setup.n_c)).T
    assert a["internal_forces"]["dimension"] == expected.shape[1]
    assert angle(printed, expected) <= ANGLE
    # rigid-body motions: null([−G̃ᵀ  J̃S̃]) over (ũ, σ̃), ũ = D_w u (angles × L), σ̃ = L σ
    A = np.hstack([-setup.Gs.T, setup.JSs])
    expected = null_space(A, rcond=tol)
    n = setup.n_u + setup.S.shape[1]
    rb = np.asarray(a["rigid_body_motions"]["basis"], dtype=float).reshape(-1, n).T
    scale = np.concatenate([setup.dw, np.full(setup.S.shape[1], setup.L)])
    assert a["rigid_body_motions"]["dimension"] == expected.shape[1]
    assert angle(scale[:, None] * rb, expected) <= ANGLE


def test_compliance_axes(setup):
    C = setup.a["compliance"]
    ang = [2] if setup.planar else [3, 4, 5]
    lin = [0, 1] if setup.planar else [0, 1, 2]
    for idx, key in [(lin, "translational"), (ang, "rotational")]:
        B = C[np.ix_(idx, idx)]
        B = 0.5 * (B + B.T)
        w, V = np.linalg.eigh(B)
        got = np.asarray(setup.a["compliance_axes"][key], dtype=float)
        close(got, w, what=key)
        axes = np.atleast_2d(setup.a["compliance_axes"][key + "_axes"])
        # each axis is an eigenvector: B a = λ a
        for lam, x in zip(got, axes):
            close(B @ x, lam * x, rel=1e-9, what=f"{key} axis")


def primitive_wrenches(s, edges):
    """Per included contact, the scaled primitive wrenches with unit normal force: the
    cone's edges n + μ (cos θ t1 + sin θ t2) (planar: n ± μ t), a soft contact's with
    its torsional moment ±μ_t (divided by L), through G̃."""
    sets, names = [], []
    closed = list(s.a["state"].get("closed") or [])
    uni = 0
    for c, col, comp in s.comps:
        open_ = False
        if c.get("unilateral"):
            open_ = not closed[uni]
            uni += 1
        kind, mu = c.get("type", "hard"), c.get("friction")
        if kind == "complete" or mu is None or open_:
            continue
        names.append(c["name"])
        n = np.array(c["normal"], dtype=float)
        if s.planar:
            t = np.array([-n[1], n[0]])
            lin = [n + sg * mu * t for sg in (1, -1)]
        else:
            n = n / np.linalg.norm(n)
            h = np.array([1.0, 0, 0]) if abs(n[0]) < 0.9 else np.array([0, 1.0, 0])
            t1 = np.cross(n, h)
            t1 /= np.linalg.norm(t1)
            t2 = np.cross(n, t1)
            lin = [n + mu * (math.cos(2 * math.pi * k / edges) * t1
                             + math.sin(2 * math.pi * k / edges) * t2) for k in range(edges)]
        if kind == "soft" and c.get("torsional_friction") is not None:
            mt = c["torsional_friction"] / s.L
            prims = [np.append(f, sg * mt) for f in lin for sg in (1, -1)]
        elif kind == "soft":
            prims = [np.append(f, 0.0) for f in lin]
        else:
            prims = lin
        Gi = s.Gs[:, col:col + len(comp)]
        sets.append([Gi @ p for p in prims])
    return sets, names


def hull_epsilon(points, n):
    P = np.array(points)
    if np.linalg.matrix_rank(P - P.mean(axis=0), tol=1e-10 * np.abs(P).max()) < n:
        return 0.0
    h = ConvexHull(P)
    # facets a·x + b ≤ 0 inside, |a| = 1: the origin's distance to a facet is −b
    return max(0.0, float(np.min(-h.equations[:, -1])))


def test_epsilon_by_brute_force(setup):
    q = setup.a["quality"]
    edges = setup.kwargs.get("cone_edges", 8)
    assert q["cone_edges"] == edges
    sets, names = primitive_wrenches(setup, edges)
    assert q["epsilon_contacts"] == names
    eps1 = hull_epsilon([p for s in sets for p in s], setup.n_u)
    assert q["epsilon_l1"] == pytest.approx(eps1, rel=REL, abs=1e-12)
    assert q["force_closure"] == (eps1 > 1e-12)
    # L∞: every normal force ≤ 1 N, the Minkowski sum of conv({0} ∪ W_i), by enumeration
    sums = [np.zeros(setup.n_u)]
    for s in sets:
        sums = [x + y for x in sums for y in [np.zeros(setup.n_u)] + s]
    assert q["epsilon_linf"] is not None, q["notes"]
    assert q["epsilon_linf"] == pytest.approx(hull_epsilon(sums, setup.n_u), rel=REL, abs=1e-12)
    if setup.name == "rrr2d" and not setup.kwargs:
        # closed forms at the unloaded start (L = 25 mm = the ball's radius, μ = 1/2):
        # the primitives (±1, ±½, ∓½)… form a tetrahedron with faces at 1/3, and the L∞
        # set's nearest facet is x + y + z = 1 scaled: 1/√3 (tests/analyze.rs has the
        # derivation)
        assert q["epsilon_l1"] == pytest.approx(1 / 3, rel=1e-12)
        assert q["epsilon_linf"] == pytest.approx(1 / math.sqrt(3), rel=1e-12)


def test_controllable_internal_forces_by_re_solving(setup):
    """Moving the inputs along each reported command changes the re-solved contact
    forces by the reported internal force to first order. Central differences with a
    step that moves the inputs by Δ = 1e-4 in the outer loop's scaled parameters (σ in
    rad, k_q over its range): their truncation error is C Δ² relative, C the third
    derivative of f along the command over its first (measured on these grasps: C ≤ 11,
    the error falling 100× per 10× smaller step, as a second-order error does), and the
    equilibria, solved to ~1e-12 N, add ~1e-12 / (2Δ) ≈ 1e-8 relative. Tolerance
    100 Δ² = 1e-6 relative to the force's size."""
    a = setup.a
    st = a["state"]
    kq_min = setup.toml["stiffness"]["kq_min"]  # (one value for every joint here)
    kq_max = setup.toml["stiffness"]["kq_max"]
    rng = kq_max - kq_min
    ifs = a["internal_forces"]
    assert ifs["controllable_dimension"] == len(ifs["controllable_commands"]) >= 1
    for b, cmd in zip(np.atleast_2d(ifs["controllable_basis"]), ifs["controllable_commands"]):
        dk, ds = np.asarray(cmd["kq"], dtype=float), np.asarray(cmd["sigma"], dtype=float)
        size = max(np.max(np.abs(ds), initial=0.0), np.max(np.abs(dk), initial=0.0) / rng)
        step = 1e-4
        h = step / size
        f = []
        for sgn in (1, -1):
            r = setup.m.compliance(kq=st["kq"] + sgn * h * dk, sigma=st["sigma"] + sgn * h * ds, w=st["w"])
            assert r["converged"]
            f.append(r["state"]["f"])
        fd = (f[0] - f[1]) / (2 * h)
        assert np.max(np.abs(fd - b)) <= 100 * step**2 * np.max(np.abs(b)), (fd, b)
    # without preload the controllable forces lie in null(G) (they balance no load)
    f0 = np.max(np.abs(st["f"]))
    if f0 == 0.0:
        assert ifs["max_angle_to_null_space"] <= ANGLE
