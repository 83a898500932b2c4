"""MotionBenchMaker problems planned by oxotica, OMPL and VAMP in one run, on the same problems.

    oxotica bench motionbenchmaker benchmarks/motionbenchmaker/ur5/plan.yaml --export /tmp/mbm_ur5
    python python/bench/motionbenchmaker_peers.py /tmp/mbm_ur5 --robot ur5

Each exported config (one problem: the scene, start and goal) is loaded with
`oxotica.Planner.from_yaml`; a problem counts when its start and goal are valid by oxotica's
exact collision shapes. Then, per problem:

- **oxotica**: its RRTConnect (the config's settings), planning + simplification as it times them;
- **OMPL** (PyPI `ompl`): RRTConnect (range 0.5, as oxotica's) on a real vector space within the
  same bounds, oxotica's validity check behind OMPL's callback, OMPL's discrete motion validator
  at a step no longer than oxotica's resolution, then `simplifySolution()`: the planner compared,
  not the checker (each check crosses the Python boundary, about a microsecond);
- **VAMP** (PyPI `vamp-planner`, when it imports): its RRTConnect and simplification with its own
  SIMD sphere checker and default settings, on the scene's primitives as VAMP's own MotionBenchMaker
  loader builds them.

Every path is then re-checked by oxotica's exact shapes at a tenth of the resolution
(`Planner.path_valid`). Per scene family and overall:
valid problems; per planner, solved by its own check and of those the paths passing oxotica's
exact re-check, median and p95 planning + simplification time; each peer's median time over
oxotica's on the problems both solved.
"""

import argparse
import json
import math
import os
import statistics
import sys
import time
from collections import defaultdict

import oxotica

TIME_BUDGET = 10.0


def quantile(values, q):
    if not values:
        return float("nan")
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, max(0, math.ceil(q * len(ordered)) - 1))]


def plan_oxotica(planner, start, goal):
    plan = planner.plan(start, goal)
    if not plan.success:
        return None, None
    return plan.path.tolist(), plan.planning_time + plan.simplification_time


def plan_ompl(planner, start, goal):
    from ompl import base as ob, geometric as og

    lower, upper = planner.bounds
    n = len(lower)
    space = ob.RealVectorStateSpace(n)
    bounds = ob.RealVectorBounds(n)
    for j in range(n):
        bounds.setLow(j, lower[j])
        bounds.setHigh(j, upper[j])
    space.setBounds(bounds)
    si = ob.SpaceInformation(space)
    si.setStateValidityChecker(lambda s: planner.is_valid([s[j] for j in range(n)]))
    # OMPL steps by a fraction of the space's extent (Euclidean): a step of the resolution
    # moves no joint farther than oxotica's own largest joint step.
    si.setStateValidityCheckingResolution(planner.resolution / si.getMaximumExtent())
    si.setup()
    ss = og.SimpleSetup(si)
    a, b = space.allocState(), space.allocState()
    for j in range(n):
        a[j], b[j] = start[j], goal[j]
    ss.setStartAndGoalStates(a, b)
    rrtc = og.RRTConnect(si)
    rrtc.setRange(0.5)
    ss.setPlanner(rrtc)
    tick = time.perf_counter()
    solved = ss.solve(TIME_BUDGET)
    if not solved or not ss.haveExactSolutionPath():
        return None, None
    ss.simplifySolution()
    elapsed = time.perf_counter() - tick
    path = ss.getSolutionPath()
    return [[path.getState(i)[j] for j in range(n)] for i in range(path.getStateCount())], elapsed


def vamp_environment(vamp, config, family):
    """The scene's primitives as VAMP's MotionBenchMaker loader builds them."""
    from vamp.transformations import euler_from_matrix, quaternion_matrix

    problem = {"sphere": [], "cylinder": [], "box": [], "problem": family.rsplit("_", 1)[0]}
    for obj in config["scene"]:
        pose = obj["pose"]
        matrix = quaternion_matrix(pose["quaternion"])
        entry = {"name": obj["name"], "position": pose["position"], "orientation_euler_xyz": euler_from_matrix(matrix)}
        (kind, shape), = obj["shape"].items()
        if kind == "box":
            entry["half_extents"] = [s / 2 for s in shape["size"]]
        elif kind == "cylinder":
            entry.update(radius=shape["radius"], length=shape["length"])
        else:
            entry["radius"] = shape["radius"]
        problem[kind].append(entry)
    return vamp.problem_dict_to_vamp(problem)


def plan_vamp(vamp, robot, config, family, start, goal):
    module, planner_func, plan_settings, simp_settings = vamp.configure_robot_and_planner_with_kwargs(robot, "rrtc")
    sampler = module.halton()
    env = vamp_environment(vamp, config, family)
    result = planner_func(start, [goal], env, plan_settings, sampler)
    if not result.solved:
        return None, None
    simple = module.simplify(result.path, env, simp_settings, sampler)
    elapsed = (result.nanoseconds + simple.nanoseconds) * 1e-9
    return [list(map(float, state)) for state in simple.path.numpy()] if hasattr(simple.path, "numpy") else [list(map(float, s)) for s in simple.path], elapsed


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("export", help="the folder `oxotica bench motionbenchmaker --export` wrote")
    parser.add_argument("--robot", default="ur5", help="VAMP's robot module (ur5, fetch, panda)")
    parser.add_argument("--planners", default="oxotica,ompl,vamp")
    parser.add_argument("--json", help="also write every problem's outcome to this file")
    args = parser.parse_args()
    import yaml

    planners = args.planners.split(",")
    vamp = None
    if "vamp" in planners:
        try:
            import vamp
        except ImportError as e:
            print(f"VAMP does not import ({e}); left out", file=sys.stderr)
            planners.remove("vamp")
    index = json.load(open(os.path.join(args.export, "index.json")))
    results = defaultdict(lambda: defaultdict(dict))
    valid = defaultdict(int)
    for k, entry in enumerate(index):
        family, config_file = entry["family"], entry["config"]
        planner = oxotica.Planner.from_yaml(config_file)
        start, goal = planner.start, planner.goals[0]
        if not (planner.is_valid(start) and planner.is_valid(goal)):
            continue
        valid[family] += 1
        config = yaml.safe_load(open(config_file))
        for name in planners:
            if name == "oxotica":
                path, elapsed = plan_oxotica(planner, start, goal)
            elif name == "ompl":
                path, elapsed = plan_ompl(planner, start, goal)
            else:
                path, elapsed = plan_vamp(vamp, args.robot, config, family, start, goal)
            rechecked = path is not None and planner.path_valid(path)
            results[family][entry["index"]][name] = {"solved": path is not None, "rechecked": rechecked, "seconds": elapsed}
        print(f"\r{k + 1}/{len(index)} problems", end="", file=sys.stderr, flush=True)
    print(file=sys.stderr)

    def row(label, problems, count):
        cells = [f"{label:<24} {count:>5}"]
        for name in planners:
            solved = [p[name]["seconds"] * 1e3 for p in problems if p[name]["solved"]]
            rechecked = sum(p[name]["rechecked"] for p in problems)
            median = statistics.median(solved) if solved else float("nan")
            cells.append(f"{len(solved):>6} {rechecked:>6} {median:>9.3f} {quantile(solved, 0.95):>9.2f}")
        for name in planners[1:]:
            both = [p for p in problems if p[name]["solved"] and p[planners[0]]["solved"]]
            ratio = float("nan")
            if both:
                ratio = statistics.median(p[name]["seconds"] for p in both) / statistics.median(
                    p[planners[0]]["seconds"] for p in both)
            cells.append(f"{ratio:>9.3g}x")
        return " ".join(cells)

    # Per planner: solved by its own check, of those passing oxotica's exact re-check, and the
    # median and p95 time of the solved; then each peer's median over oxotica's, on problems
    # both solved.
    header = f"{'family':<24} {'valid':>5} " + " ".join(
        f"{n[:6]:>6} {'exact':>6} {'median ms':>9} {'p95 ms':>9}" for n in planners)
    header += " " + " ".join(f"{n + '/' + planners[0][:3]:>10}" for n in planners[1:])
    print(header)
    everything = []
    for family in sorted(results):
        problems = list(results[family].values())
        everything += problems
        print(row(family, problems, valid[family]))
    print(row("all", everything, sum(valid.values())))
    if args.json:
        with open(args.json, "w") as f:
            json.dump(results, f, indent=1)
    sys.stdout.flush()
    # OMPL's nanobind bindings report leaks at interpreter exit; nothing is left to write.
    os._exit(0)


if __name__ == "__main__":
    main()
