"""Type stubs of the compiled extension ``oxotica._oxotica``."""

from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

ArrayLike = npt.ArrayLike
FloatArray = npt.NDArray[np.float64]
Goal = Union[ArrayLike, Mapping[str, Sequence[float]]]

class OxoticaError(Exception): ...
class ConfigError(OxoticaError): ...
class UrdfError(OxoticaError): ...
class KinematicsError(OxoticaError): ...
class ProblemError(OxoticaError): ...
class ExperimentError(OxoticaError): ...

class Robot:
    """A URDF robot with the joints that make up its state."""

    @staticmethod
    def from_urdf(
        path: str, joints: Optional[Sequence[str]] = None, held: Optional[Mapping[str, float]] = None
    ) -> "Robot": ...
    @staticmethod
    def from_urdf_string(
        text: str, joints: Optional[Sequence[str]] = None, held: Optional[Mapping[str, float]] = None
    ) -> "Robot": ...
    @property
    def dof(self) -> int: ...
    @property
    def joints(self) -> List[str]: ...
    @property
    def links(self) -> List[str]: ...
    @property
    def limits(self) -> Tuple[FloatArray, FloatArray]: ...
    def rnea(self, q: ArrayLike, v: ArrayLike, a: ArrayLike) -> FloatArray:
        """Inverse dynamics: the torques ``M(q) a + C(q, v) v + g(q)`` (needs the URDF's inertials)."""
    def gravity(self, q: ArrayLike) -> FloatArray:
        """The gravity torques ``g(q)``."""
    def crba(self, q: ArrayLike) -> FloatArray:
        """The n x n joint-space mass matrix ``M(q)``."""
    def aba(self, q: ArrayLike, v: ArrayLike, tau: ArrayLike) -> FloatArray:
        """Forward dynamics: the accelerations ``M^-1 (tau - C v - g)``."""
    def rnea_derivatives(self, q: ArrayLike, v: ArrayLike, a: ArrayLike) -> Tuple[FloatArray, FloatArray]:
        """``(dtau/dq, dtau/dv)`` of RNEA, analytic."""
    def aba_derivatives(
        self, q: ArrayLike, v: ArrayLike, tau: ArrayLike
    ) -> Tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
        """``(ddq, dddq/dq, dddq/dv, M^-1)`` of ABA, analytic."""
    def pose(self, frame: str, q: ArrayLike) -> FloatArray:
        """4x4 pose of link ``frame`` in the world at ``q``."""
    def jacobian(self, frame: str, q: ArrayLike) -> FloatArray:
        """6 x n geometric Jacobian of ``frame`` at ``q``: [linear; angular], world frame."""
    def pose_and_jacobian(self, frame: str, q: ArrayLike) -> Tuple[FloatArray, FloatArray]: ...
    def pose_and_jacobian_into(self, frame: str, q: ArrayLike, pose: FloatArray, jacobian: FloatArray) -> None:
        """Writes into the caller's float64 C-contiguous 4x4 and 6 x n arrays: no array is created."""
    def poses(self, frame: str, qs: ArrayLike) -> FloatArray:
        """k x 4 x 4 poses at the k rows of ``qs``."""
    def jacobians(self, frame: str, qs: ArrayLike) -> FloatArray:
        """k x 6 x n Jacobians at the k rows of ``qs``."""
    def random_states(self, count: int, seed: int = 0) -> FloatArray: ...

class SolveResult:
    status: str
    iterations: int
    qp_iterations: int
    cost: float
    max_violation: float
    setup_time: float
    solve_time: float
    reason: str
    @property
    def x(self) -> FloatArray: ...
    @property
    def success(self) -> bool: ...

class Problem:
    """An optimisation problem composed from YAML (robot, scene, tasks, solver)."""

    @staticmethod
    def from_yaml(
        path: str, solver: Optional[str] = None, package_paths: Optional[Sequence[str]] = None
    ) -> "Problem": ...
    @staticmethod
    def from_yaml_string(
        text: str, base_dir: str = ".", solver: Optional[str] = None, package_paths: Optional[Sequence[str]] = None
    ) -> "Problem": ...
    @property
    def dof(self) -> int: ...
    @property
    def start(self) -> FloatArray: ...
    @property
    def bounds(self) -> Tuple[FloatArray, FloatArray]: ...
    @property
    def task_names(self) -> List[str]: ...
    @property
    def joints(self) -> List[str]: ...
    @property
    def solver_name(self) -> str: ...
    def set_goal(self, name: str, goal: Goal) -> None: ...
    def set_rho(self, name: str, rho: float) -> None: ...
    def evaluate(self, x: ArrayLike) -> Tuple[FloatArray, FloatArray]:
        """Weighted cost residual sqrt(rho_i) phi_i stacked, and its Jacobian, at ``x``."""
    def evaluate_all(self, x: ArrayLike) -> Dict[str, FloatArray]: ...
    def solve(self, x0: Optional[ArrayLike] = None, solver: Optional[str] = None) -> SolveResult: ...
    def solve_many(
        self, goals: Sequence[Mapping[str, Goal]], x0: Optional[ArrayLike] = None, threads: Optional[int] = None
    ) -> List[SolveResult]: ...

def plugins(kind: Optional[str] = None) -> List[Dict[str, str]]: ...
def check_jacobians(map: Optional[str] = None, samples: int = 200, seed: int = 2024) -> List[Dict[str, Any]]: ...
def spray_json(config: str, view: Optional[str] = None) -> str: ...
def grasp_json(config: str, trials: int = 5, seed: int = 1) -> str: ...
def spray_loop_json(config: str, mode: str, input: Any, cycles: int, view: Optional[str] = None) -> str: ...
def view_page(run_file: str, out: str) -> None: ...
def restore_robot(urdf: str, joints: Optional[List[str]], held: Dict[str, float]) -> Robot: ...
def restore_problem(
    text: str,
    file: str,
    solver: Optional[str],
    package_paths: List[str],
    goals: List[Tuple[str, List[float], bool]],
    rhos: List[Tuple[str, float]],
) -> Problem: ...

class TrajectoryResult:
    status: str
    iterations: int
    qp_iterations: int
    cost: float
    max_violation: float
    setup_time: float
    solve_time: float
    reason: str
    peak_speed: float
    steps: int
    @property
    def trajectory(self) -> FloatArray: ...
    @property
    def success(self) -> bool: ...

class Plan:
    """What ``Planner.plan`` found: a status, the simplified path and its costs."""

    status: str
    reason: str
    iterations: int
    nodes: int
    checks: int
    planning_time: float
    simplification_time: float
    length: float
    raw_length: float
    @property
    def path(self) -> FloatArray: ...
    @property
    def success(self) -> bool: ...

class Planner:
    """A Sampling problem composed from YAML with its planner (RRTConnect)."""

    @staticmethod
    def from_yaml(
        path: str, seed: Optional[int] = None, package_paths: Optional[Sequence[str]] = None
    ) -> "Planner": ...
    @property
    def joints(self) -> List[str]: ...
    @property
    def planner_name(self) -> str: ...
    @property
    def bounds(self) -> Tuple[List[float], List[float]]: ...
    @property
    def resolution(self) -> float: ...
    @property
    def start(self) -> List[float]: ...
    @property
    def goals(self) -> List[List[float]]: ...
    def plan(self, start: Optional[ArrayLike] = None, goal: Optional[ArrayLike] = None) -> Plan: ...
    def is_valid(self, state: ArrayLike) -> bool: ...
    def why_invalid(self, state: ArrayLike) -> Optional[str]: ...
    def path_valid(self, path: ArrayLike, resolution: Optional[float] = None) -> bool: ...
    def timed(self, path: ArrayLike, dt: float = 0.02) -> Tuple[List[float], FloatArray]: ...

class ShootingResult:
    """A shooting solve: ``xs`` (T + 1 x 2n: q then v), ``us`` (T x the actuated joints' torques)."""

    xs: FloatArray
    us: FloatArray
    status: str
    iterations: int
    cost: float
    max_gap: float
    solve_time: float

class Shooting:
    """A DynamicTimeIndexedShooting problem composed from YAML with its solver (FDDP, BoxFDDP)."""

    @staticmethod
    def from_yaml(
        path: str, solver: Optional[str] = None, package_paths: Optional[Sequence[str]] = None
    ) -> "Shooting": ...
    @property
    def steps(self) -> int: ...
    def solve(self, us: Optional[ArrayLike] = None) -> ShootingResult:
        """Solves from the start held under ``us`` (default: gravity compensation)."""
    def set_initial_state(self, x: ArrayLike) -> None:
        """The state the first node starts from (2n values, q then v): a measured state."""
    def set_goal(self, name: str, goal: Any, node: Optional[int] = None) -> None:
        """A cost task's goal at every node, or at one (0 to T; then numbers: a point, a posture)."""
    def solve_shifted(self, iterations: int = 1) -> ShootingResult:
        """A receding horizon's next cycle: the last solution shifted one node, then at most
        ``iterations`` iterations from it and the current initial state."""

class Trajectory:
    """A time-indexed (trajectory) problem composed from YAML: T states tau seconds apart."""

    @staticmethod
    def from_yaml(
        path: str, solver: Optional[str] = None, package_paths: Optional[Sequence[str]] = None
    ) -> "Trajectory": ...
    @property
    def steps(self) -> int: ...
    @property
    def tau(self) -> float: ...
    @property
    def joints(self) -> List[str]: ...
    @property
    def kind(self) -> str: ...
    @property
    def solver_name(self) -> str: ...
    @property
    def task_names(self) -> List[str]: ...
    def set_goal(self, name: str, goal: Any, step: Optional[int] = None) -> None: ...
    def set_rho(self, name: str, rho: float, step: Optional[int] = None) -> None: ...
    def set_active(self, name: str, step: int, active: bool) -> None: ...
    def set_start(self, start: Sequence[float]) -> None: ...
    def solve(self, x0: Optional[Any] = None) -> TrajectoryResult: ...
    def worst_between_steps(self, trajectory: Any, per_step: int = 10) -> float: ...

class MapContext:
    """What a Python task map's ``dim`` and ``update`` see."""

    @property
    def x(self) -> FloatArray: ...
    @property
    def dof(self) -> int: ...
    def pose(self, frame: str) -> FloatArray: ...
    def jacobian(self, frame: str) -> FloatArray: ...
    @property
    def history(self) -> FloatArray: ...
    @property
    def dt(self) -> float: ...

def register_task_map(cls: type, name: Optional[str] = None, example: Optional[Dict[str, Any]] = None) -> str: ...
def check_task_map(map: Any, samples: int = 200, seed: int = 2024, urdf: Optional[str] = None) -> Dict[str, Any]: ...

class InputShaper:
    """A registered input shaper (Direct, Modulation, ...) in a task space of dimension ``dim``."""

    def __init__(self, kind: str, dim: int, params: Optional[Mapping[str, Any]] = None) -> None: ...
    def reset(self) -> None: ...
    def observe(self, point: ArrayLike) -> None: ...
    def set_current(self, points: ArrayLike) -> None: ...
    def shape(self, h: ArrayLike, phi: ArrayLike) -> FloatArray:
        """The control u for input h at task value phi; the goal is phi + u."""
