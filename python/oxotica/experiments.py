"""The paper's shared-autonomy experiments, run from their scenario files.

Both run in Rust with the GIL released and return their metrics as plain dicts (the same
fields as ``metrics.json`` of ``oxotica spray`` / ``oxotica grasp``).
"""

from __future__ import annotations

import json
import os
from typing import Any, Dict, List

from ._oxotica import grasp_json, spray_json


def spray(config: "str | os.PathLike[str]") -> List[Dict[str, Any]]:
    """Runs every mode of a spraying scenario (e.g. ``configs/scenarios/spray.yaml``) on its
    human input; one dict of metrics per mode (coverage, overlap, thickness_cv,
    mean_tracking_distance, path_roughness, timings, iterations, failed_solves)."""
    return json.loads(spray_json(os.fspath(config)))


def grasp(config: "str | os.PathLike[str]", trials: int = 5, seed: int = 1) -> List[Dict[str, Any]]:
    """Runs every mode of a grasping scenario (e.g. ``configs/scenarios/grasp.yaml``) over
    ``trials`` seeded trials; one summary dict per mode (completion times, collisions, ...)."""
    if trials < 1:
        raise ValueError("trials must be at least 1")
    return json.loads(grasp_json(os.fspath(config), trials, seed))


__all__ = ["grasp", "spray"]
