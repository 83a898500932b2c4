"""The plugin registry, the finite-difference suite and the experiments from Python."""

import oxotica
import pytest


def test_plugins_list_every_kind():
    names = {(p["kind"], p["name"]) for p in oxotica.plugins()}
    assert ("task_map", "EffPos") in names and ("solver", "ClarabelSqp") in names and ("input_shaper", "Modulation") in names
    maps = oxotica.plugins("task_map")
    assert len(maps) == 15 and all(p["doc"] for p in maps)
    assert "frame: lwr_grasp_frame" in next(p for p in maps if p["name"] == "EffPos")["example_params"]
    with pytest.raises(ValueError, match="not one of"):
        oxotica.plugins("planner")


def test_every_registered_map_passes_the_finite_difference_suite():
    checks = oxotica.check_jacobians(samples=30)
    assert len(checks) == 15
    for c in checks:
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
