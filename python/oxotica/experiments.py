"""The paper's shared-autonomy experiments, run from their scenario files.

Both run in Rust with the GIL released and return their metrics as plain dicts (the same
fields as ``metrics.json`` of ``oxotica spray`` / ``oxotica grasp``).
"""

from __future__ import annotations

import json
import os
from typing import Any, Callable, Dict, List, Optional, Sequence

import numpy as np

from ._oxotica import grasp_json, spray_json, spray_loop_json


def _path(view: "Optional[str | os.PathLike[str]]") -> Optional[str]:
    return None if view is None else os.fspath(view)


def spray(config: "str | os.PathLike[str]", view: "Optional[str | os.PathLike[str]]" = None) -> List[Dict[str, Any]]:
    """Runs every mode of a spraying scenario (e.g. ``configs/scenarios/spray.yaml``) on its
    human input; one dict of metrics per mode (coverage, overlap, thickness_cv,
    mean_tracking_distance, path_roughness, timings, iterations, failed_solves). With
    ``view="out/run.json"`` it also writes the run file and its 3-D replay page beside it
    (``out/run.html``, opens from disk)."""
    return json.loads(spray_json(os.fspath(config), _path(view)))


def grasp(config: "str | os.PathLike[str]", trials: int = 5, seed: int = 1) -> List[Dict[str, Any]]:
    """Runs every mode of a grasping scenario (e.g. ``configs/scenarios/grasp.yaml``) over
    ``trials`` seeded trials; one summary dict per mode (completion times, collisions, ...)."""
    if trials < 1:
        raise ValueError("trials must be at least 1")
    return json.loads(grasp_json(os.fspath(config), trials, seed))


def spray_loop(
    config: "str | os.PathLike[str]",
    mode: str,
    input: Callable[[int, np.ndarray], Optional[Sequence[float]]],
    cycles: int = 100_000,
    view: "Optional[str | os.PathLike[str]]" = None,
) -> Dict[str, Any]:
    """Runs one mode of a spraying scenario with ``input`` as the human: each cycle
    ``input(t, phi)`` gets the cycle and where the nozzle points now (wall coordinates
    ``[a, b]``, m) and returns the human's point ``[a, b]``, or ``None`` to stop. The shaper
    modulates it, the solver tracks it; returns ``{"metrics": {...}, "cycles": [...]}``, each
    cycle with ``h``, ``phi``, ``u``, ``goal``, ``reached``, ``x``, timings and flags. A NaN from
    ``input`` is rejected by the loop (the last good goal kept); an exception stops it and is
    raised here. ``view="out/run.json"`` also writes the run's file and replay page."""
    if cycles < 1:
        raise ValueError("cycles must be at least 1")
    return json.loads(spray_loop_json(os.fspath(config), mode, input, cycles, _path(view)))


__all__ = ["grasp", "spray", "spray_loop"]
