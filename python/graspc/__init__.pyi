"""Type stubs of the graspc Python package (see the module docstring)."""

from typing import Any, Iterable, Iterator, Mapping, Optional, Sequence, Union

import numpy as np

ArrayLike = Union[float, Sequence[float], np.ndarray]

STATE_KEYS: tuple[str, ...]
"""The keys of a state's parts in φ's order: u, f, tau, q, eta, w, kq, sigma."""

class GraspcError(Exception):
    """An error of graspc, as the CLI reports it."""

    kind: str
    """The CLI's error kind: usage, input_file, model, codegen, unknown_model,
    numerical, singular, non_finite, no_equilibrium."""
    message: str
    """The CLI's one-sentence message."""
    exit_status: int
    """The CLI's exit status for this error (2 input, 3 numerical), the
    ``exit_status`` of its JSON error object."""
    exit_code: int
    """``exit_status`` under its former name."""
    best_state: Optional[dict[str, np.ndarray]]
    """For ``no_equilibrium``: the best state of the failed solve."""

class Model:
    """A grasp model (compiled code when current, the interpreter otherwise)."""

    source: str
    @property
    def name(self) -> str: ...
    @property
    def evaluation(self) -> str:
        """``"compiled"``, ``"jit"`` (the model's files compiled to machine code at load time) or ``"interpreted"``."""
    @property
    def dims(self) -> dict[str, int]:
        """``n_u``, ``n_c``, ``n_q``, ``n_s``."""
    @property
    def layout(self) -> list[dict[str, Any]]:
        """φ's parts in order: ``key``, ``side``, ``offset``, ``length``, ``unit``."""
    def compliance(
        self,
        kq: Optional[ArrayLike] = None,
        sigma: Optional[ArrayLike] = None,
        w: Optional[ArrayLike] = None,
    ) -> dict[str, Any]:
        """Equilibrium and C_g (eq. 36), the keys of ``graspc compliance --json``."""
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
    ) -> dict[str, Any]:
        """Algorithm 1 (eqs. 42, 52), the keys of ``graspc regulate --json``; ``None``
        entries of ``target`` are free; ``metric`` is ``"frobenius"``,
        ``"log-euclidean"`` or ``"affine-invariant"``; ``task`` the terms of
        ``--task`` (then ``target`` may be ``None``)."""
    def eval(self, state: Mapping[str, Any]) -> dict[str, Any]:
        """E, Φ*, the named blocks and C_g at a state, the keys of ``graspc eval --json``."""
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
    ) -> dict[str, Any]:
        """Grasp analysis (G, J, rigid-body motions, internal forces, quality measures,
        compliance axes) at the solved or given state, the keys of ``graspc analyze
        --json``."""
    def fk(self, state: Optional[Mapping[str, Any]] = None) -> dict[str, Any]:
        """Link and contact frames in {A}, mm, the keys of ``graspc fk --json``."""
    def export_mjcf(
        self,
        state: Optional[Mapping[str, Any]] = None,
        contacts: str = "springs",
        gravity: Optional[Sequence[float]] = None,
    ) -> str:
        """The MJCF text of ``graspc export mjcf`` (docs/mujoco.md)."""
    def view(
        self,
        state: Optional[Mapping[str, Any]] = None,
        history: Optional[Any] = None,
        kq: Optional[ArrayLike] = None,
        sigma: Optional[ArrayLike] = None,
        w: Optional[ArrayLike] = None,
        package_path: Optional[Sequence[str]] = None,
    ) -> View:
        """The self-contained interactive 3D page of ``graspc view``."""
    def sweep(
        self,
        cases: Iterable[Mapping[str, Any]],
        jobs: Optional[int] = None,
        continuation: bool = True,
    ) -> list[dict[str, Any]]:
        """One answer per case, in order, the keys of ``graspc sweep`` lines; Ctrl-C
        raises KeyboardInterrupt."""
    def sweep_iter(
        self,
        cases: Iterable[Mapping[str, Any]],
        jobs: Optional[int] = None,
        continuation: bool = True,
        batch: int = 1024,
    ) -> Iterator[dict[str, Any]]:
        """The answers one at a time, in order, reading ``cases`` ``batch`` at a time
        (bounded memory); Ctrl-C raises KeyboardInterrupt."""

class View:
    html: str
    warnings: list[str]
    def __init__(self, html: str, warnings: list[str]) -> None: ...
    def _repr_html_(self) -> str: ...
    def save(self, path: str) -> None: ...

def load(
    path_or_name: str,
    lock: Optional[Sequence[str]] = None,
    allow_units: bool = False,
) -> Model:
    """Load a ``models/<name>`` directory or a compiled-in model; ``lock`` names joints
    to lock (infinite stiffness, q equal to its reference; the CLI's ``--lock``): a
    compiled-in model then runs in the interpreter on its files unless it already
    locks them. ``allow_units`` accepts a hand, contact offsets and object that differ
    in size by more than a factor of 100 (the CLI's ``--allow-units``)."""

def sweep(
    model: Union[str, Model],
    cases: Iterable[Mapping[str, Any]],
    client: Any = None,
    jobs: Optional[int] = None,
    chunk: int = 64,
) -> list[dict[str, Any]]:
    """Run the cases serially (threads) or on a Dask cluster (``client``); one answer
    per case in input order."""
