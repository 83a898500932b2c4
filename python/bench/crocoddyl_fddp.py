"""Crocoddyl's FDDP on the problem of `configs/problems/panda_reach_dynamics.yaml`, built term by
term to match it, for `oxotica bench dynamics` to be read beside (run both in one session,
alternating, on a quiet machine):

    python3 -m venv /tmp/croc && /tmp/croc/bin/pip install "crocoddyl==3.1.0" "pin==3.8.0" \
        "cmeel-urdfdom>=4,<5" "cmeel-tinyxml2>=10,<11"      # not dependencies of oxotica
    /tmp/croc/bin/python python/bench/crocoddyl_fddp.py [--horizons 100,30] [--solves 10]

crocoddyl 3.2.1 (its wheel installs beside pin 4.1.0) segfaults in `SolverFDDP.solve`; 3.1.0 was
built against pin 3.8.0, whose wheel needs urdfdom 4 and tinyxml2 10.

The problem: the bundled Panda with its fingers locked at 0, x0 = (q_start, 0), `T` Euler nodes
of 10 ms (`IntegratedActionModelEuler`, semi-implicit like ours); running costs `dt (1/2 |p_tcp -
p*|^2 + 1/2 |x - x0|^2_diag(1e-2) + 1/2 |u|^2_diag(1e-4))`, terminal `1e4/2 |p_tcp - p*|^2 + 1/2
|v|^2`; FDDP from x0 held and gravity compensation (`quasiStatic`), th_stop 1e-9. Iterations
are reported as oxotica counts them (Crocoddyl's `iter` + 1: it counts from 0).
"""

import argparse
import statistics
import time
from pathlib import Path

import numpy as np
import pinocchio as pin
import crocoddyl

ROOT = Path(__file__).resolve().parents[2]
START = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785])
GOAL = np.array([0.4, 0.3, 0.4])


def problem(horizon, dt=0.01, box=False):
    full = pin.buildModelFromUrdf(str(ROOT / "configs/robots/panda.urdf"))
    locked = [full.getJointId(n) for n in full.names[1:] if "finger" in n]
    model = pin.buildReducedModel(full, locked, pin.neutral(full))
    x0 = np.concatenate([START, np.zeros(model.nv)])
    state = crocoddyl.StateMultibody(model)
    actuation = crocoddyl.ActuationModelFull(state)
    tcp = model.getFrameId("panda_hand_tcp")

    def costs(goal_weight, position_weight, velocity_weight, control_weight):
        c = crocoddyl.CostModelSum(state, actuation.nu)
        reach = crocoddyl.ResidualModelFrameTranslation(state, tcp, GOAL, actuation.nu)
        c.addCost("reach", crocoddyl.CostModelResidual(state, reach), goal_weight)
        weights = np.array([position_weight] * model.nv + [velocity_weight] * model.nv)
        regulate = crocoddyl.ResidualModelState(state, x0, actuation.nu)
        c.addCost("x", crocoddyl.CostModelResidual(state, crocoddyl.ActivationModelWeightedQuad(weights), regulate), 1.0)
        if control_weight > 0:
            effort = crocoddyl.ActivationModelWeightedQuad(np.array([control_weight] * model.nv))
            c.addCost("u", crocoddyl.CostModelResidual(state, effort, crocoddyl.ResidualModelControl(state, actuation.nu)), 1.0)
        return c

    def node(c, step):
        return crocoddyl.IntegratedActionModelEuler(crocoddyl.DifferentialActionModelFreeFwdDynamics(state, actuation, c), step)

    running = node(costs(1.0, 1e-2, 1e-2, 1e-4), dt)
    if box:
        running.u_lb, running.u_ub = -model.effortLimit, model.effortLimit
    terminal = node(costs(1e4, 0.0, 1.0, 0.0), 0.0)
    return crocoddyl.ShootingProblem(x0, [running] * horizon, terminal), x0


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--horizons", default="100,30")
    parser.add_argument("--solves", type=int, default=10)
    parser.add_argument("--box", action="store_true", help="Box-FDDP under the URDF's effort limits")
    args = parser.parse_args()
    for horizon in [int(t) for t in args.horizons.split(",")]:
        shooting, x0 = problem(horizon, box=args.box)
        times = []
        for _ in range(args.solves):
            solver = crocoddyl.SolverBoxFDDP(shooting) if args.box else crocoddyl.SolverFDDP(shooting)
            solver.th_stop = 1e-9
            xs, us = [x0] * (horizon + 1), shooting.quasiStatic([x0] * horizon)
            start = time.perf_counter()
            solver.solve(xs, us, 200, False)
            times.append(time.perf_counter() - start)
        iterations = solver.iter + 1
        median = statistics.median(times)
        print(
            f"Crocoddyl {crocoddyl.__version__} {'Box-FDDP' if args.box else 'FDDP'}, T = {horizon}: {iterations} iterations, cost {solver.cost:.9e}: "
            f"median solve {1e3 * median:.2f} ms, {1e6 * median / iterations:.1f} us per iteration"
        )


if __name__ == "__main__":
    main()
