# Tracking with the dynamics, for model-predictive control (`oxotica mpc`): the Panda's hand
# follows a point that moves, over a short horizon (30 nodes of 10 ms). Unlike the reach, the
# point is tracked at every node as hard as at the end, and the end of the horizon need not be
# at rest: the horizon is a window onto a motion that goes on. The goal is where the hand starts
# (the reference circle of `oxotica mpc` goes round from there).
robot:
  urdf: ../robots/panda.urdf
  meshes: ignore
  joints: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
  start: [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
problem:
  type: DynamicTimeIndexedShooting
  steps: 30
  tau: 0.01
  position_weight: 1.0e-2
  velocity_weight: 1.0e-2
  control_weight: 1.0e-4
  terminal_velocity_weight: 0.0
  cost:
    - map: EffPos
      name: reach
      rho: 1.0e3
      goal: [0.307, 0.0, 0.487]
      params: {frame: panda_hand_tcp}
solver:
  type: BoxFDDP
  params: {max_iterations: 200}
