# Underactuated swing-up: the acrobot hangs at rest (q = 0) and has 4 s to stand on its passive
# shoulder (q = [pi, 0]) with the elbow's motor alone (`actuated: [elbow]`, at most 20 N m).
robot:
  urdf: ../robots/acrobot.urdf
  start: [0.0, 0.0]
problem:
  type: DynamicTimeIndexedShooting
  steps: 400
  tau: 0.01
  actuated: [elbow]
  velocity_weight: 0.0
  control_weight: 1.0e-2
  terminal_velocity_weight: 10.0
  cost:
    - map: JointPose
      name: upright
      rho: 1.0e-2
      goal: [3.141592653589793, 0.0]
      schedule:
        - {final: true, rho: 1000.0}
solver:
  type: BoxFDDP
  params: {max_iterations: 500}
