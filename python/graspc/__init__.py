"""graspc from Python: grasp compliance and its regulation for synergistic,
variable-stiffness robotic hands.

>>> import graspc
>>> m = graspc.load("rrr2d")            # a compiled-in model, or a models/<name> directory
>>> c = m.compliance()                  # the paper's (43)
>>> c["compliance"].round(2)[0]
array([8.38, 0.  , 0.17])

Every answer is a dict with the same keys as the CLI's ``--json`` output, vectors and
matrices as numpy arrays. Errors raise :class:`GraspcError` carrying the CLI's ``kind``,
``message`` and ``exit_status`` (the CLI's exit status, as in its JSON error object;
``exit_code`` is the same number under its former name).
"""

from __future__ import annotations

import itertools
import math
from typing import Any, Iterable, Iterator, Mapping, Optional, Sequence, Union

import numpy as np

from . import _graspc
from ._graspc import GraspcError

__all__ = ["GraspcError", "Model", "STATE_KEYS", "View", "load", "sweep"]

#: The keys of a state's parts in φ's order (u, f, tau, q, eta, w, kq, sigma), from the
#: runtime's one definition of the layout (``graspc_runtime::layout::Part``).
STATE_KEYS: tuple = tuple(_graspc.state_keys())

ArrayLike = Union[float, Sequence[float], np.ndarray]


def _error(kind: str, message: str) -> GraspcError:
    """A GraspcError raised by the Python layer (bad arguments): kind ``usage``, exit
    code 2, as the CLI reports bad usage."""
    e = GraspcError(message)
    e.kind, e.message, e.exit_status, e.best_state = kind, message, 2, None
    e.exit_code = e.exit_status
    return e


def _is_number(x: Any) -> bool:
    return x is None or (isinstance(x, (int, float)) and not isinstance(x, bool))


def _convert(v: Any) -> Any:
    """An answer's Python objects -> numpy: lists of numbers (and rectangular nested
    lists of numbers) become float numpy arrays (a None inside them becomes nan); dicts
    are converted recursively; everything else is kept."""
    if isinstance(v, dict):
        return {k: _convert(x) for k, x in v.items()}
    if isinstance(v, list) and v:
        if all(_is_number(x) for x in v):
            return np.array([math.nan if x is None else x for x in v], dtype=float)
        if all(isinstance(r, list) and r and all(_is_number(x) for x in r) for r in v):
            if len({len(r) for r in v}) == 1:
                return np.array(
                    [[math.nan if x is None else x for x in r] for r in v], dtype=float
                )
        return [_convert(x) for x in v]
    return v


def _plain(v: Any) -> Any:
    """numpy arrays and scalars -> plain Python values (lists, floats, ints)."""
    if isinstance(v, np.ndarray):
        return v.tolist()
    if isinstance(v, np.generic):
        return v.item()
    if isinstance(v, Mapping):
        return {k: _plain(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_plain(x) for x in v]
    return v


def _vector(name: str, v: Optional[ArrayLike]) -> Optional[list]:
    if v is None:
        return None
    a = np.atleast_1d(np.asarray(v, dtype=float))
    if a.ndim != 1:
        raise _error("usage", f"{name}: expected a number or a vector, got shape {a.shape}")
    return [float(x) for x in a]


def _wrap_errors(f):
    def call(*args, **kwargs):
        try:
            return f(*args, **kwargs)
        except GraspcError as e:
            e.best_state = _convert(getattr(e, "best_state", None))
            raise

    call.__name__ = f.__name__
    call.__doc__ = f.__doc__
    return call


def _none_as_nan(x: Any) -> Any:
    """A nested list with ``None`` (a free target entry) as nan, for numpy."""
    if isinstance(x, (list, tuple)):
        return [_none_as_nan(v) for v in x]
    return np.nan if x is None else x


class Model:
    """A grasp model: the compiled-in code when it is current, the interpreter otherwise
    (``evaluation`` says which). Create it with :func:`load`."""

    def __init__(self, native: "_graspc.Model", source: str):
        self._m = native
        self.source = source

    @property
    def name(self) -> str:
        """The model's name."""
        return self._m.name

    @property
    def evaluation(self) -> str:
        """``"compiled"``, ``"jit"`` (the model's files compiled to machine code at load time) or ``"interpreted"``."""
        return self._m.evaluation

    @property
    def dims(self) -> dict:
        """Sizes: ``n_u`` (object coordinates), ``n_c`` (contact force components),
        ``n_q`` (joints), ``n_s`` (synergies)."""
        n_u, n_c, n_q, n_s = self._m.dims()
        return {"n_u": n_u, "n_c": n_c, "n_q": n_q, "n_s": n_s}

    @property
    def layout(self) -> list:
        """φ's parts in order (paper eq. 17), each a dict with ``key`` (the state's field:
        u, f, tau, q, eta, w, kq, sigma), ``side`` (``"dependent"``, in φ_d, or
        ``"independent"``, in φ_i), ``offset`` (in φ_d or φ_i), ``length`` and ``unit``:
        the runtime's one definition of the layout."""
        return [
            {"key": k, "side": side, "offset": o, "length": n, "unit": unit}
            for (k, side, o, n, unit) in self._m.layout()
        ]

    def __repr__(self) -> str:
        return f"graspc.Model({self.name!r}, {self.evaluation})"

    @_wrap_errors
    def compliance(
        self,
        kq: Optional[ArrayLike] = None,
        sigma: Optional[ArrayLike] = None,
        w: Optional[ArrayLike] = None,
    ) -> dict:
        """Solve the equilibrium from the model's initial state and return the state
        and the grasp compliance C_g (paper eq. 36), as ``graspc compliance --json``.

        kq: joint stiffness, N·mm/rad, one value for every joint or one per joint
        (default: the model's); sigma: synergy references relative to q0, rad; w: the
        external generalized force on the object (N, N·mm). Raises GraspcError (kind
        ``no_equilibrium``, with ``best_state``) when the solve does not converge.
        """
        return _convert(
            self._m.compliance(_vector("kq", kq), _vector("sigma", sigma), _vector("w", w))
        )

    @_wrap_errors
    def preload(
        self,
        vary: str = "sigma",
        grip: Optional[float] = None,
        w: Optional[ArrayLike] = None,
        wrenches: Optional[Sequence[ArrayLike]] = None,
        kq: Optional[ArrayLike] = None,
        sigma: Optional[ArrayLike] = None,
        max_iter: int = 100,
    ) -> dict:
        """The synergy references (and with ``vary="kq,sigma"`` the joint stiffness)
        inside their bounds that hold the object best, as ``graspc preload --json``: the
        smallest friction margin 1 − usage over the closed frictional contacts, under
        ``w`` (or the worst of ``wrenches``, each n_u numbers) and unloaded, maximised at
        a total grip force Σ f_n (unloaded) of ``grip`` N (default 2 |F| / μ_min), with
        the URDF's joint and effort limits and stability as constraints. ``kq`` and
        ``sigma`` give the start. The answer's ``stop_reason`` is ``converged``,
        ``small_radius``, ``iteration_limit`` or ``no_valid_grasp`` (then with the best
        state); ``margins`` lists each wrench's per-contact margins."""
        ws = None if wrenches is None else [_vector("wrenches", x) for x in wrenches]
        return _convert(
            self._m.preload(
                str(vary),
                None if grip is None else float(grip),
                _vector("w", w),
                ws,
                _vector("kq", kq),
                _vector("sigma", sigma),
                int(max_iter),
            )
        )

    @_wrap_errors
    def regulate(
        self,
        target: Optional[ArrayLike],
        vary: str = "kq,sigma",
        tol: Optional[float] = None,
        max_iter: Optional[int] = None,
        kq_start: Optional[ArrayLike] = None,
        sigma_start: Optional[ArrayLike] = None,
        weights: Union[str, ArrayLike] = "scaled",
        contact_constraints: Optional[bool] = None,
        config_target: Optional[Mapping[str, Any]] = None,
        force: bool = False,
        target_block: str = "full",
        target_stiffness: bool = False,
        metric: str = "frobenius",
        task: Optional[Sequence[Mapping[str, Any]]] = None,
    ) -> dict:
        """Algorithm 1: change k_q and/or σ from the initial state until C_g matches
        ``target`` (eq. 42; eq. 52 with ``config_target``), as ``graspc regulate
        --json``.

        target: the n_u × n_u matrix, or its flattening (diagonal, then the upper
        triangle by rows); ``None`` (or nan) marks a free entry, which the regulation
        leaves alone. target_block: ``"full"``, ``"translational"`` or ``"rotational"``:
        the block of C_g the target states (the target may then be the block's own
        matrix or flattening). target_stiffness: the target is K_g = C_g⁻¹ and the
        residual is on K_g. vary: ``"kq"``, ``"sigma"`` or ``"kq,sigma"``. tol:
        relative compliance residual over the stated entries accepted as reached
        (default 1e-10: a numpy target carries no printed digits to derive a looser one
        from). weights: W_c, ``"scaled"``, ``"identity"`` (the paper's), an n_u × n_u
        matrix of per-entry weights (≥ 0, symmetric), or a full W_c over the unique
        entries (as ``--weights-file`` takes them). contact_constraints: regulate among valid grasps
        (default: when the model declares friction). config_target: e.g.
        ``{"q": [...], "weight": 1.0}``. metric: the distance minimised,
        ``"frobenius"`` (eq. 42, weighted by ``weights``), ``"log-euclidean"`` or
        ``"affine-invariant"`` (on SPD compliances; a full target, no weights; the
        affine-invariant one does not depend on units). task: directional terms as
        ``--task`` reads them (a list of dicts such as ``{"direction": "z",
        "compliance": 0.25}`` or ``{"plane_normal": "z", "max": 4.2}``); with a task,
        ``target`` may be ``None``. An unreachable target is not an error: the
        answer has ``converged = False`` and the closest state (the CLI exits 4).
        """
        entries = None if target is None else self._target_entries(target)
        if not isinstance(weights, str):
            weights = np.asarray(weights, dtype=float).tolist()
        r = self._m.regulate(
            entries,
            vary,
            tol,
            max_iter,
            _vector("kq_start", kq_start),
            _vector("sigma_start", sigma_start),
            weights,
            contact_constraints,
            None if config_target is None else _plain(config_target),
            force,
            target_block,
            target_stiffness,
            metric,
            None if task is None else _plain(task),
        )
        return _convert(r)

    def _target_entries(self, target: ArrayLike) -> list:
        """The target as rows of floats and ``None`` (free), from a matrix or a
        flattening."""
        t = np.asarray(_none_as_nan(target), dtype=float)
        n = self.dims["n_u"]
        if t.ndim == 1:
            # the flattening of the whole matrix, or of the block's
            k = n if t.size == n * (n + 1) // 2 else round((math.sqrt(8 * t.size + 1) - 1) / 2)
            if k * (k + 1) // 2 != t.size:
                raise _error(
                    "usage",
                    f"target: expected an {n}×{n} matrix or its {n * (n + 1) // 2} values",
                )
            full = np.zeros((k, k))
            full[np.diag_indices(k)] = t[:k]
            iu = np.triu_indices(k, 1)
            full[iu] = t[k:]
            full[(iu[1], iu[0])] = t[k:]
            t = full
        if t.ndim != 2:
            raise _error(
                "usage",
                f"target: expected an {n}×{n} matrix or its {n * (n + 1) // 2} values",
            )
        return [[None if math.isnan(x) else float(x) for x in row] for row in t]

    @_wrap_errors
    def eval(self, state: Mapping[str, Any]) -> dict:
        """E, Φ_d*, Φ_i*, the named blocks and C_g at a given state, no solve, as
        ``graspc eval --json``. ``state`` has the fields u, f, tau, q, eta, w, kq, sigma
        and, where the model has them, ``rotation`` (spatial) and ``closed`` (unilateral
        contacts); a ``compliance()`` or ``regulate()`` result, or its ``"state"``,
        works. The state is read by the same parser as ``graspc eval --state`` (unknown
        fields named). ``equilibrium`` in the answer says whether it is one."""
        if not isinstance(state, Mapping):
            raise _error("input_file", "state: expected a mapping of the state's fields")
        # only the state travels (the rest of an answer is not read)
        st = state.get("state", state)
        return _convert(self._m.eval(_plain(st)))


    @_wrap_errors
    def analyze(
        self,
        state: Optional[Mapping[str, Any]] = None,
        kq: Optional[ArrayLike] = None,
        sigma: Optional[ArrayLike] = None,
        w: Optional[ArrayLike] = None,
        vary: str = "kq,sigma",
        cone_edges: int = 8,
        rank_tol: float = 1e-9,
        linf_max_points: int = 1000,
    ) -> dict:
        """Grasp analysis at the equilibrium solved for ``kq``, ``sigma``, ``w`` (as
        :meth:`compliance`) or at a given ``state`` (as :meth:`eval`), as ``graspc
        analyze --json`` (docs/analysis.md): ``grasp_matrix``, ``grasp_matrix_scaled``,
        ``hand_jacobian``, their ranks and singular values, ``rigid_body_motions``,
        ``internal_forces`` (with the controllable ones and their commands),
        ``quality`` (σ_min(G̃), isotropy, wrench-ellipsoid volume, ε_L1, ε_L∞, force
        closure, manipulability ellipsoids, …), ``compliance_axes``, the state and the
        physical verdict. ``vary``: the inputs spanning the controllable internal
        forces; ``cone_edges``: edges of each spatial friction cone for ε (3 to 64);
        ``rank_tol``: relative rank tolerance; ``linf_max_points``: ε_L∞ is refused
        (None) above this many points of the Minkowski sum."""
        st = None
        if state is not None:
            if not isinstance(state, Mapping):
                raise _error("input_file", "state: expected a mapping of the state's fields")
            st = _plain(state.get("state", state))
        return _convert(
            self._m.analyze(
                st,
                _vector("kq", kq),
                _vector("sigma", sigma),
                _vector("w", w),
                vary,
                cone_edges,
                rank_tol,
                linf_max_points,
            )
        )

    @_wrap_errors
    def fk(self, state: Optional[Mapping[str, Any]] = None) -> dict:
        """Every link frame and every contact (hand and object points, normal, distance
        to the object's surface) in {A}, mm, at the start or at ``state`` (a
        ``compliance()`` result, or its ``"state"``, works), as ``graspc fk --json``."""
        if state is None:
            return _convert(self._m.fk(None))
        st = state.get("state", state) if isinstance(state, Mapping) else state
        plain = {k: _plain(st[k]) for k in [*STATE_KEYS, "rotation"] if k in st}
        return _convert(self._m.fk(plain))

    @_wrap_errors
    def export_mjcf(
        self,
        state: Optional[Mapping[str, Any]] = None,
        contacts: str = "springs",
        gravity: Optional[Sequence[float]] = None,
    ) -> str:
        """The MJCF text (MuJoCo) of ``graspc export mjcf`` at the start or at ``state``
        (a ``compliance()`` result, or its ``"state"``, works): ``contacts`` ``springs``
        (graspc's contact springs) or ``contacts`` (MuJoCo contacts), ``gravity`` in {A},
        m/s² (docs/mujoco.md; ``graspc.mujoco`` runs it)."""
        st = None
        if state is not None:
            st = state.get("state", state) if isinstance(state, Mapping) else state
            st = _plain(dict(st))
        g = None if gravity is None else [float(x) for x in gravity]
        return self._m.export_mjcf(st, contacts, g)

    @_wrap_errors
    def view(
        self,
        state: Optional[Mapping[str, Any]] = None,
        history: Optional[Any] = None,
        kq: Optional[ArrayLike] = None,
        sigma: Optional[ArrayLike] = None,
        w: Optional[ArrayLike] = None,
        package_path: Optional[Sequence[str]] = None,
    ) -> "View":
        """The interactive 3D view of ``graspc view``: one self-contained HTML page
        (three.js inlined, no network) of the equilibrium solved at ``kq``, ``sigma``,
        ``w`` (default: the model's start), of ``state`` (a ``compliance()`` result or
        its ``"state"``, evaluated, not solved), or of ``history`` (a list of states or
        answers, e.g. ``sweep()``'s, or a ``regulate()`` result: its iterations) with a
        slider. Meshes resolve in ``package_path`` too. Returns a :class:`View`:
        ``str()`` is the HTML, Jupyter displays it (``_repr_html_``), ``save(path)``
        writes it, ``warnings`` names the visuals not drawn (missing meshes)."""
        st = None
        if state is not None:
            st = state.get("state", state) if isinstance(state, Mapping) else state
            st = _plain(dict(st))
        hist = None if history is None else _plain(history)
        html, warnings = self._m.view(
            st,
            hist,
            _vector("kq", kq),
            _vector("sigma", sigma),
            _vector("w", w),
            None if package_path is None else [str(p) for p in package_path],
        )
        return View(html, list(warnings))

    @_wrap_errors
    def sweep(
        self,
        cases: Iterable[Mapping[str, Any]],
        jobs: Optional[int] = None,
        continuation: bool = True,
    ) -> list:
        """``graspc sweep`` on this model: one answer per case, in order, with the keys
        of ``compliance`` (or ``regulate`` for a case with a ``target``) plus ``case``
        and ``input``; a case without an answer has ``error`` (kind, message,
        exit_status) instead of raising. A case has any of ``kq``, ``sigma``, ``w`` (and
        ``target``, ``vary``, ``tol``). ``jobs``: threads (default: one per core, at
        most 4 per core). ``continuation``: start each solve from the previous case's
        equilibrium. Ctrl-C stops the sweep within about 50 ms plus the cases being
        solved (KeyboardInterrupt). For answers one at a time, in bounded memory, see
        :meth:`sweep_iter`."""
        out = self._m.sweep([_plain(c) for c in cases], jobs, continuation)
        return [_convert(r) for r in out]

    def sweep_iter(
        self,
        cases: Iterable[Mapping[str, Any]],
        jobs: Optional[int] = None,
        continuation: bool = True,
        batch: int = 1024,
    ) -> Iterator[dict]:
        """:meth:`sweep` as an iterator: yields each case's answer, in input order, as
        soon as its batch is solved. ``cases`` may be any iterable, a generator
        included; it is read ``batch`` cases at a time, so memory holds one batch of
        cases and answers whatever their number. Each batch is one native sweep on
        ``jobs`` threads (continuation runs inside a batch; a batch's first case starts
        from the model's initial state). Ctrl-C raises KeyboardInterrupt within about
        50 ms plus the cases being solved. A bad case line raises GraspcError (kind
        ``input_file``, the line counted from the first case) after the answers before
        its batch."""
        if not isinstance(batch, int) or isinstance(batch, bool) or batch < 1:
            raise _error("usage", f"batch: needs a whole number of at least 1, got {batch!r}")
        return self._sweep_iter(iter(cases), jobs, continuation, batch)

    def _sweep_iter(self, it, jobs, continuation, batch):
        first = 0
        while True:
            block = [_plain(c) for c in itertools.islice(it, batch)]
            if not block:
                return
            try:
                out = self._m.sweep(block, jobs, continuation, first + 1)
            except GraspcError as e:
                e.best_state = _convert(getattr(e, "best_state", None))
                raise
            for a in out:
                r = _convert(a)
                r["case"] += first
                yield r
            first += len(block)


class View:
    """A page of :meth:`Model.view`: ``str(view)`` and ``view.html`` are the HTML text;
    in Jupyter it displays itself in an iframe (``srcdoc``); ``warnings`` names the
    visuals not drawn (missing meshes, ...)."""

    def __init__(self, html: str, warnings: list):
        self.html = html
        self.warnings = warnings

    def __str__(self) -> str:
        return self.html

    def __repr__(self) -> str:
        return f"graspc.View({len(self.html)} bytes, {len(self.warnings)} warnings)"

    def _repr_html_(self) -> str:
        import html as _html

        return (
            '<iframe style="width: 100%; height: 600px; border: 1px solid #ccc" '
            'sandbox="allow-scripts allow-downloads" srcdoc="'
            + _html.escape(self.html, quote=True)
            + '"></iframe>'
        )

    def save(self, path: str) -> None:
        """Write the page to ``path``."""
        with open(path, "w", encoding="utf-8") as f:
            f.write(self.html)


def _sweep_chunk(source: str, first: int, cases: list, continuation: bool) -> list:
    """A Dask task: load the model on the worker and sweep one chunk serially."""
    out = load(source).sweep(cases, jobs=1, continuation=continuation)
    for r in out:
        r["case"] += first
    return out


def sweep(
    model: Union[str, Model],
    cases: Iterable[Mapping[str, Any]],
    client: Any = None,
    jobs: Optional[int] = None,
    chunk: int = 64,
    continuation: bool = True,
) -> list:
    """Sweep ``cases`` on ``model`` (a :class:`Model`, a name or a directory).

    Without ``client`` the sweep runs here on ``jobs`` threads (:meth:`Model.sweep`).
    With a ``dask.distributed.Client`` the cases are split into contiguous chunks of
    ``chunk`` cases, each run on a worker (which loads the model itself, so the
    workers need graspc installed and, for a directory, the same path), and gathered
    in input order. Continuation runs inside a chunk; every chunk's first case starts
    from the model's initial state, as a single ``compliance`` call does.
    """
    cases = [_plain(c) for c in cases]
    if client is None:
        m = model if isinstance(model, Model) else load(model)
        return m.sweep(cases, jobs=jobs, continuation=continuation)
    if chunk < 1:
        raise _error("usage", "chunk: needs at least 1")
    source = model.source if isinstance(model, Model) else str(model)
    starts = list(range(0, len(cases), chunk))
    futures = client.map(
        _sweep_chunk,
        [source] * len(starts),
        starts,
        [cases[s : s + chunk] for s in starts],
        [continuation] * len(starts),
        pure=False,
    )
    out: list = []
    for part in client.gather(futures):
        out.extend(part)
    return out


@_wrap_errors
def load(
    path_or_name: str,
    lock: Optional[Sequence[str]] = None,
    allow_units: bool = False,
    from_unloaded: bool = False,
) -> Model:
    """Load a ``models/<name>`` directory or a compiled-in model (``rrr2d``,
    ``pinch3d``, ``dlr_hit_ii``); ``lock`` names joints to lock (infinite stiffness,
    q equal to its reference), as the CLI's ``--lock``; ``allow_units`` accepts a hand,
    contact offsets and object that differ in size by more than a factor of 100 (the
    CLI's ``--allow-units``; refused by default as the signature of a unit mistake);
    ``from_unloaded`` starts at σ = 0 even where the model declares ``[operating]
    sigma``, which every question otherwise starts from (the CLI's ``--from-unloaded``)."""
    lock = None if lock is None else [str(j) for j in lock]
    native = _graspc.Model.load(
        str(path_or_name), lock, bool(allow_units), bool(from_unloaded)
    )
    return Model(native, str(path_or_name))
