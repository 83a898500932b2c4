"""oxotica: optimisation-based robot motion and shared autonomy, from Python.

URDF robots with exact forward kinematics and Jacobians (``Robot``), problems composed from
YAML with task maps that have analytic Jacobians (``Problem``), trajectories over T steps
(``Trajectory``), sampling-based planning among a scene's objects (``Planner``: RRT-Connect), Levenberg-Marquardt, an SQP and an augmented Lagrangian (``Problem.solve``,
``Problem.solve_many`` in parallel with the GIL released),
the plugin registry (``plugins``), the finite-difference Jacobian suite (``check_jacobians``)
and the paper's shared-autonomy experiments (``oxotica.experiments``).

Arrays are numpy, row-major: a pose is a 4x4 homogeneous matrix, a Jacobian 6 x n (rows 0-2
linear velocity of the frame's origin, rows 3-5 angular velocity, world coordinates).
"""

from typing import Any, Dict, Optional, Sequence, Tuple, Type, TypeVar

import os

import numpy as np

from ._oxotica import (
    ConfigError,
    MapContext,
    ExperimentError,
    InputShaper,
    KinematicsError,
    OxoticaError,
    Plan,
    Planner,
    Problem,
    ProblemError,
    Robot,
    Shooting,
    ShootingResult,
    SolveResult,
    Trajectory,
    TrajectoryResult,
    UrdfError,
    __version__,
    check_jacobians,
    plugins,
)
from ._oxotica import check_task_map as _check_task_map
from ._oxotica import register_task_map as _register_task_map
from ._oxotica import view_page as _view_page
from . import experiments


class TaskMap:
    """Base class of task maps written in Python.

    A subclass takes its YAML ``params`` as keyword arguments, lists the links it reads in
    ``frames``, and gives ``dim`` (an int, or a method of the context) and ``update(ctx)``
    returning ``(phi, J)``: ``phi`` of length ``dim``, ``J`` of shape ``dim x n`` (its analytic
    Jacobian: ``check_task_map`` compares it with finite differences). ``ctx`` is a
    ``MapContext``: ``ctx.x``, ``ctx.pose(frame)`` (4x4), ``ctx.jacobian(frame)`` (6 x n:
    linear; angular, world frame), ``ctx.history`` (k x 3 points), ``ctx.dt``. A map with a goal
    defines ``set_goal(goal)`` (numbers, or a 4x4 pose). Registered by name with
    ``register_task_map``, it is used from YAML like any built-in map (``map: ClassName``).

    Python maps run with the GIL held and allocate: they are for trying ideas; a map that
    needs speed is written in Rust (see the README's "Write your own task map").
    """

    frames: Sequence[str] = ()
    dim: Any = 0

    def update(self, ctx: MapContext) -> Tuple[np.ndarray, np.ndarray]:
        raise NotImplementedError("a TaskMap subclass defines update(ctx) -> (phi, J)")


_T = TypeVar("_T", bound=Type[TaskMap])


def register_task_map(
    cls: Optional[_T] = None, *, name: Optional[str] = None, example: Optional[Dict[str, Any]] = None
) -> Any:
    """Registers a ``TaskMap`` subclass for YAML ``map:`` keys under ``name`` (default: the
    class name), in the same registry as the built-in maps: ``plugins()`` lists it and
    ``check_jacobians()`` checks it, built from ``example`` (its keyword arguments; default
    none). Usable as ``@register_task_map`` or ``register_task_map(Cls, name="...")``.
    A process that unpickles a problem using the map must register it too (import the module)."""

    def register(c: _T) -> _T:
        if not (isinstance(c, type) and issubclass(c, TaskMap)):
            raise TypeError("register_task_map takes a subclass of oxotica.TaskMap")
        _register_task_map(c, name, example)
        return c

    return register(cls) if cls is not None else register


def check_task_map(map: TaskMap, samples: int = 200, seed: int = 2024, urdf: Optional[str] = None) -> Dict[str, Any]:
    """The finite-difference suite on one Python map instance, at ``samples`` seeded random
    states of the bundled KUKA LWR (or of ``urdf``): ``passed``, ``max_rel_error``, the worst
    entry ``(row, column, analytic, numeric)``, ``failure`` (why it failed: a set-up error such
    as an unknown frame, the worst entry) and the Python ``error`` if ``update`` raised."""
    if not isinstance(map, TaskMap):
        raise TypeError("check_task_map takes a TaskMap instance")
    return _check_task_map(map, samples, seed, urdf)


def view(run_file: "str | os.PathLike[str]", out: "Optional[str | os.PathLike[str]]" = None) -> str:
    """Writes the 3-D replay page of a run file (what ``experiments.spray(view=...)``,
    ``oxotica spray --view`` or ``oxotica serve`` write): one HTML file that opens from disk
    with no network. ``out`` defaults to the run file's name with ``.html``; returns the page's
    path. A file that is not a run file raises ``ExperimentError`` naming the key at fault."""
    run_file = os.fspath(run_file)
    page = os.fspath(out) if out is not None else os.path.splitext(run_file)[0] + ".html"
    # The same file by identity (a hard or symbolic link too), not only by name.
    same = os.path.abspath(page) == os.path.abspath(run_file) or (
        os.path.exists(page) and os.path.exists(run_file) and os.path.samefile(page, run_file)
    )
    if same:
        raise ValueError(f"out: '{page}' is the run file itself")
    _view_page(run_file, page)
    return page


__all__ = [
    "ConfigError",
    "ExperimentError",
    "InputShaper",
    "KinematicsError",
    "MapContext",
    "TaskMap",
    "check_task_map",
    "register_task_map",
    "OxoticaError",
    "Plan",
    "Planner",
    "Problem",
    "ProblemError",
    "Robot",
    "Shooting",
    "ShootingResult",
    "SolveResult",
    "Trajectory",
    "TrajectoryResult",
    "UrdfError",
    "__version__",
    "check_jacobians",
    "experiments",
    "plugins",
    "view",
]
