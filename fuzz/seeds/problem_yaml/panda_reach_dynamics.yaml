# Reaching with the dynamics: the Franka Panda (example-robot-data, fingers held) brings its
# hand to a point in 1 s (100 nodes of 10 ms), state (q, v), torques as controls within the
# URDF's effort limits. Crocoddyl's arm-reaching set-up: the goal tracked lightly on the way and
# hard at the end, a small pull towards the start posture, torques and velocities regularised,
# at rest at the end. Solved by Box-FDDP from the start held under gravity compensation.
robot:
  urdf: ../robots/panda.urdf
  meshes: ignore
  joints: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
  start: [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
problem:
  type: DynamicTimeIndexedShooting
  steps: 5
  tau: 0.01
  position_weight: 1.0e-2
  velocity_weight: 1.0e-2
  control_weight: 1.0e-4
  terminal_velocity_weight: 1.0
  cost:
    - map: EffPos
      name: reach
      rho: 1.0
      goal: [0.4, 0.3, 0.4]
      params: {frame: panda_hand_tcp}
      schedule:
        - {final: true, rho: 1.0e4}
solver:
  type: BoxFDDP
  params: {max_iterations: 200}
