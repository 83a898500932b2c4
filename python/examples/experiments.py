"""The paper's two experiments from Python: metrics as dicts.

    python python/examples/experiments.py
"""

from pathlib import Path

import oxotica

ROOT = Path(__file__).resolve().parents[2]

for m in oxotica.experiments.spray(ROOT / "configs/scenarios/spray.yaml"):
    print(f"spray {m['mode']:<20} coverage {100 * m['coverage']:5.1f}%  overlap {100 * m['overlap']:5.1f}%  CV {m['thickness_cv']:.3f}")
for s in oxotica.experiments.grasp(ROOT / "configs/scenarios/grasp.yaml", trials=2):
    print(f"grasp {s['mode']:<12} {s}")
