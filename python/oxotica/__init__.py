"""oxotica: optimisation-based robot motion and shared autonomy, from Python.

URDF robots with exact forward kinematics and Jacobians (``Robot``), problems composed from
YAML with task maps that have analytic Jacobians (``Problem``), Levenberg-Marquardt and a
Clarabel SQP (``Problem.solve``, ``Problem.solve_many`` in parallel with the GIL released),
the plugin registry (``plugins``), the finite-difference Jacobian suite (``check_jacobians``)
and the paper's shared-autonomy experiments (``oxotica.experiments``).

Arrays are numpy, row-major: a pose is a 4x4 homogeneous matrix, a Jacobian 6 x n (rows 0-2
linear velocity of the frame's origin, rows 3-5 angular velocity, world coordinates).
"""

from ._oxotica import (
    ConfigError,
    ExperimentError,
    KinematicsError,
    OxoticaError,
    Problem,
    ProblemError,
    Robot,
    SolveResult,
    UrdfError,
    __version__,
    check_jacobians,
    plugins,
)
from . import experiments

__all__ = [
    "ConfigError",
    "ExperimentError",
    "KinematicsError",
    "OxoticaError",
    "Problem",
    "ProblemError",
    "Robot",
    "SolveResult",
    "UrdfError",
    "__version__",
    "check_jacobians",
    "experiments",
    "plugins",
]
