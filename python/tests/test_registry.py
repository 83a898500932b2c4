"""The plugin registry, the finite-difference suite and the experiments from Python."""

import numpy as np

import oxotica
import pytest


def test_plugins_list_every_kind():
    names = {(p["kind"], p["name"]) for p in oxotica.plugins()}
    assert ("task_map", "EffPos") in names and ("solver", "Sqp") in names and ("input_shaper", "Modulation") in names
    maps = oxotica.plugins("task_map")
    built_in = [p for p in maps if not p["run_time"]]
    assert len(built_in) == 15 and all(p["doc"] for p in maps)
    assert "frame: lwr_grasp_frame" in next(p for p in maps if p["name"] == "EffPos")["example_params"]
    assert [p["name"] for p in oxotica.plugins("planner")] == ["RRTConnect"]
    with pytest.raises(ValueError, match="not one of"):
        oxotica.plugins("integrator")


def test_every_registered_map_passes_the_finite_difference_suite():
    # Python maps registered by other test modules are in the registry too (test_task_maps.py).
    built_in = {p["name"] for p in oxotica.plugins("task_map") if not p["run_time"]}
    checks = oxotica.check_jacobians(samples=30)
    assert len(checks) == len(oxotica.plugins("task_map")) and built_in <= {c["map"] for c in checks}
    for c in (c for c in checks if c["map"] in built_in):
        assert c["passed"], c
        assert c["max_rel_error"] <= 1e-6
    one = oxotica.check_jacobians("LookAt", samples=10, seed=3)
    assert [c["map"] for c in one] == ["LookAt"] and one[0]["samples"] == 10
    with pytest.raises(ValueError, match="unknown task map 'Nope'"):
        oxotica.check_jacobians("Nope")


def test_the_spraying_experiment_returns_each_modes_metrics(root):
    metrics = oxotica.experiments.spray(root / "tests/data/spray_short.yaml")
    assert [m["mode"] for m in metrics] == ["direct", "modulation_constant", "modulation_kernel"]
    direct = metrics[0]
    assert direct["cycles"] == 80 and direct["failed_solves"] == 0
    assert direct["mean_tracking_distance"] < 0.002
    with pytest.raises(oxotica.ExperimentError, match="modes: give at least one mode"):
        oxotica.experiments.spray(root / "tests/bad_inputs/spray_no_modes.yaml")


def test_the_grasping_experiment_returns_each_modes_summary(root):
    summaries = oxotica.experiments.grasp(root / "configs/scenarios/grasp.yaml", trials=1)
    assert [s["mode"] for s in summaries] == ["direct", "modulation"]
    assert all(s["trials"] == 1 for s in summaries)
    with pytest.raises(ValueError, match="trials must be at least 1"):
        oxotica.experiments.grasp(root / "configs/scenarios/grasp.yaml", trials=0)


def test_the_spraying_loop_driven_from_python(root):
    seen = []

    def stroke(t, phi):
        seen.append(phi.copy())
        return None if t == 40 else [0.2 + 0.01 * t, 0.4]

    run = oxotica.experiments.spray_loop(root / "tests/data/spray_short.yaml", "direct", stroke)
    cycles = run["cycles"]
    assert len(cycles) == 40 and len(seen) == 41
    assert all(c["accepted"] for c in cycles)
    # Direct control tracks the person's point; phi is where the nozzle pointed before the cycle.
    assert max(abs(c["reached"][0] - c["h"][0]) + abs(c["reached"][1] - c["h"][1]) for c in cycles[5:]) < 0.004
    assert abs(seen[10][0] - cycles[9]["reached"][0]) < 1e-9
    assert run["metrics"]["mode"] == "direct" and run["metrics"]["cycles"] == 40
    shaped = oxotica.experiments.spray_loop(root / "tests/data/spray_short.yaml", "modulation_kernel", stroke, cycles=10)
    assert len(shaped["cycles"]) == 10

    def broken(t, phi):
        raise KeyError("the person left")

    with pytest.raises(KeyError, match="the person left"):
        oxotica.experiments.spray_loop(root / "tests/data/spray_short.yaml", "direct", broken)
    with pytest.raises(ValueError, match="gave 3 values"):
        oxotica.experiments.spray_loop(root / "tests/data/spray_short.yaml", "direct", lambda t, phi: [0.1, 0.2, 0.3])
    with pytest.raises(oxotica.ExperimentError, match="no mode named 'manual'; modes: direct"):
        oxotica.experiments.spray_loop(root / "tests/data/spray_short.yaml", "manual", stroke)
    nan = oxotica.experiments.spray_loop(root / "tests/data/spray_short.yaml", "direct", lambda t, phi: [float("nan"), 0.4], cycles=3)
    assert [c["input_rejected"] for c in nan["cycles"]] == [True, True, True]


def test_input_shapers_from_python():
    direct = oxotica.InputShaper("Direct", 2)
    np.testing.assert_allclose(direct.shape([0.5, 0.4], [0.3, 0.1]), [0.2, 0.3])
    params = {"alpha_h": 1.0, "alpha_a": 0.15, "beta": {"kernel": {"gain": -1.0, "radius": 0.1}}}
    shaper = oxotica.InputShaper("Modulation", 2, params)
    free = shaper.shape([0.5, 0.4], [0.45, 0.4])
    for a in np.linspace(0.45, 0.55, 11):
        shaper.observe([a, 0.42])  # sprayed just above the path
    pushed = shaper.shape([0.5, 0.4], [0.45, 0.4])
    assert pushed[1] < free[1] - 1e-3, (free, pushed)  # pushed away from the sprayed points
    shaper.reset()
    np.testing.assert_allclose(shaper.shape([0.5, 0.4], [0.45, 0.4]), free)
    shaper.set_current(np.zeros((0, 2)))
    with pytest.raises(oxotica.ConfigError, match="unknown input shaper 'Magic'"):
        oxotica.InputShaper("Magic", 2)
    with pytest.raises(oxotica.ConfigError, match="params.alpha_a: must be positive"):
        oxotica.InputShaper("Modulation", 2, dict(params, alpha_a=-1.0))
    with pytest.raises(oxotica.ConfigError, match="missing field `beta`"):
        oxotica.InputShaper("Modulation", 2, {"alpha_a": 0.1})
    with pytest.raises(ValueError, match="h has 3 values, expected 2"):
        direct.shape([0, 0, 0], [0, 0])
