"""The spraying loop driven from Python: a scripted "person" draws a wobbly stroke across the
wall, direct and modulated, and the metrics of both are printed.

    python python/examples/spray_from_python.py
"""

import math
from pathlib import Path

import oxotica

ROOT = Path(__file__).resolve().parents[2]
SCENARIO = ROOT / "configs/scenarios/spray.yaml"


def person(t, phi):
    """Three passes across the target area, 0.12 m apart, with a hand's wobble."""
    if t >= 450:
        return None
    stroke, s = divmod(t, 150)
    a = 0.15 + 0.7 * (s / 149 if stroke % 2 == 0 else 1 - s / 149)
    return [a, 0.2 + 0.12 * stroke + 0.01 * math.sin(0.3 * t)]


for mode in ["direct", "modulation_kernel"]:
    m = oxotica.experiments.spray_loop(SCENARIO, mode, person)["metrics"]
    print(f"{mode:<18} coverage {100 * m['coverage']:5.1f}%  overlap {100 * m['overlap']:5.1f}%  "
          f"tracking {1000 * m['mean_tracking_distance']:.1f} mm  median solve {m['median_solve_time_us']:.0f} us")
