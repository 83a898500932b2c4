"""Pinocchio's dynamics on the vendor arms, as the reference core/tests/dynamics.rs compares to.

Not run by the tests (they read the committed output); re-run it when the states or arms change:

    python3 -m venv /tmp/pin && /tmp/pin/bin/pip install pin==4.1.0 numpy
    /tmp/pin/bin/python tests/data/dynamics/pinocchio_reference.py

For each arm (URDFs from example-robot-data, tests/data/vendor/example-robot-data and configs/robots) it locks the
joints oxotica holds (grippers) at 0, draws STATES random states (q uniform within the limits,
continuous joints in [-pi, pi]; v, a uniform in [-2, 2] and [-5, 5]; tau = rnea(q, v, a') for
another random a') and writes rnea, crba (symmetrised), aba, computeRNEADerivatives and
computeABADerivatives, rows and columns in the order of `joints` (oxotica's state order).
Matrices are row-major, numbers to 13 significant digits (5e-14 relative: far below the
tests' 1e-9). Pinocchio's continuous joints are (cos, sin) pairs; their tangent is
the angle, as ours.
"""

import bz2
import json
import pathlib

import numpy as np
import pinocchio as pin

HERE = pathlib.Path(__file__).resolve().parent
VENDOR = HERE.parent / "vendor" / "example-robot-data"
BUNDLED = HERE.parent.parent.parent / "configs" / "robots"  # panda.urdf is a bundled robot
STATES = 200
SEED = 20261221

# Four arms keep the file small (1.4 MB); xarm7 and z1 are in the finite-difference checks only.
# (file, joints oxotica controls, in its state order: the URDF's order of the arm's joints)
ARMS = [
    ("panda.urdf", [f"panda_joint{i}" for i in range(1, 8)]),
    ("ur5.urdf", ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"]),
    ("talos_left_arm.urdf", [f"arm_left_{i}_joint" for i in range(2, 8)]),
    ("kinova.urdf", [f"j2s6s200_joint_{i}" for i in range(1, 7)]),
]


def short(x):
    return float("%.13g" % x)


def reduced(urdf, joints):
    model = pin.buildModelFromUrdf(str(urdf))
    names = list(model.names)
    missing = [j for j in joints if j not in names]
    if missing:
        raise SystemExit(f"{urdf.name}: no joints {missing} in {names}")
    locked = [model.getJointId(n) for n in names[1:] if n not in joints]
    return pin.buildReducedModel(model, locked, pin.neutral(model)) if locked else model


def main():
    rng = np.random.default_rng(SEED)
    out = {}
    for file, joints in ARMS:
        model = reduced(BUNDLED / file if (BUNDLED / file).exists() else VENDOR / file, joints)
        data = model.createData()
        ids = [model.getJointId(j) for j in joints]
        iq = [model.joints[i].idx_q for i in ids]
        iv = [model.joints[i].idx_v for i in ids]
        nq = [model.joints[i].nq for i in ids]
        assert sorted(iv) == list(range(model.nv)), "every joint of the reduced model is in `joints`"
        lower, upper = model.lowerPositionLimit, model.upperPositionLimit

        def to_pin(theta):
            q = pin.neutral(model)
            for k, t in enumerate(theta):
                if nq[k] == 2:
                    q[iq[k]], q[iq[k] + 1] = np.cos(t), np.sin(t)
                else:
                    q[iq[k]] = t
            return q

        def to_v(x):
            v = np.zeros(model.nv)
            v[iv] = x
            return v

        def ours(vector):
            return [short(vector[i]) for i in iv]

        def ours_matrix(matrix):
            return [short(matrix[r, c]) for r in iv for c in iv]

        states = []
        for _ in range(STATES):
            theta = []
            for k in range(len(joints)):
                if nq[k] == 2:
                    theta.append(rng.uniform(-np.pi, np.pi))
                else:
                    theta.append(rng.uniform(lower[iq[k]], upper[iq[k]]))
            # The inputs as written, so that Pinocchio sees exactly what the test will.
            theta = [short(t) for t in theta]
            q = to_pin(theta)
            v_ours = [short(x) for x in rng.uniform(-2, 2, len(joints))]
            a_ours = [short(x) for x in rng.uniform(-5, 5, len(joints))]
            v, a = to_v(v_ours), to_v(a_ours)
            tau = pin.rnea(model, data, q, v, to_v(rng.uniform(-5, 5, len(joints))))
            tau = to_v([short(tau[i]) for i in iv])
            rnea = pin.rnea(model, data, q, v, a).copy()
            mass = pin.crba(model, data, q).copy()
            mass = np.triu(mass) + np.triu(mass, 1).T
            pin.computeRNEADerivatives(model, data, q, v, a)
            dtau_dq, dtau_dv = data.dtau_dq.copy(), data.dtau_dv.copy()
            aba = pin.aba(model, data, q, v, tau).copy()
            pin.computeABADerivatives(model, data, q, v, tau)
            minv = data.Minv.copy()
            minv = np.triu(minv) + np.triu(minv, 1).T
            states.append(
                {
                    "q": [short(t) for t in theta],
                    "v": [short(x) for x in v_ours],
                    "a": [short(x) for x in a_ours],
                    "tau": ours(tau),
                    "rnea": ours(rnea),
                    "mass": ours_matrix(mass),
                    "dtau_dq": ours_matrix(dtau_dq),
                    "dtau_dv": ours_matrix(dtau_dv),
                    "aba": ours(aba),
                    "ddq_dq": ours_matrix(data.ddq_dq),
                    "ddq_dv": ours_matrix(data.ddq_dv),
                    "minv": ours_matrix(minv),
                }
            )
        out[file] = {"joints": joints, "states": states}
    text = json.dumps({"pinocchio": pin.__version__, "seed": SEED, "arms": out}, separators=(",", ":"))
    path = HERE / "pinocchio_reference.json.bz2"
    path.write_bytes(bz2.compress(text.encode(), 9))
    print(f"{path}: {path.stat().st_size} bytes, {len(ARMS)} arms x {STATES} states, pin {pin.__version__}")


if __name__ == "__main__":
    main()
