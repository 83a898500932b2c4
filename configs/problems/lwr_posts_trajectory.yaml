# The LWR reaching between the grasping scene's posts as one trajectory: T = 50 steps of 40 ms
# from the grasping start posture to a point between post_a and post_b, the gripper pointing
# down at the end. Every step keeps the forearm, wrist and gripper shapes 2 cm from the posts
# and the table (CollisionDistance inequalities: 24 rows a step) and every joint under
# 1.5 rad/s (velocity limits: linear rows); the transition cost keeps the motion short.
# Without the inequalities the same motion passes 3 mm from post_a (`oxotica bench trajectory`).
robot:
  urdf: ../robots/kuka_lwr.urdf
  start: [0.0, -0.3, 0.0, 1.2, 0.0, -1.6, 0.0]
scene:
  - {name: table, shape: {box: {size: [0.6, 1.2, 0.05]}}, pose: {position: [0.5, 0.0, 0.175]}}
  - {name: post_a, shape: {capsule: {radius: 0.02, length: 0.2}}, pose: {position: [0.4, 0.08, 0.325]}}
  - {name: post_b, shape: {capsule: {radius: 0.02, length: 0.2}}, pose: {position: [0.24, 0.22, 0.325]}}
  - {name: post_c, shape: {capsule: {radius: 0.02, length: 0.2}}, pose: {position: [0.38, -0.35, 0.325]}}
problem:
  type: ConstrainedTimeIndexed
  steps: 50
  tau: 0.04
  transition_weight: 1.0e-3
  velocity_limits: 1.5
  cost:
    - map: EffPos
      name: reach
      rho: 0.0
      goal: [0.34, 0.16, 0.36]
      params: {frame: lwr_grasp_frame}
      schedule:
        - {final: true, rho: 100.0}
    - map: EffOri
      name: down
      rho: 0.0
      params: {frame: lwr_grasp_frame, target_rpy: [3.14159, 0.0, 0.0]}
      schedule:
        - {final: true, rho: 1.0}
  inequality:
    - map: CollisionDistance
      name: clearance
      params:
        links: [lwr_link_5, lwr_link_6, lwr_link_7, lwr_gripper]
        objects: [table, post_a, post_b, post_c]
        margin: 0.02
        # Pairs farther than 10 cm saturate: the same constraint, and a cheap bound spares
        # most pairs the exact distance query (an evaluation at T = 100: 1.2 -> 0.4 ms).
        cutoff: 0.1
solver:
  type: Sqp
  # relaxed_start: the costs alone first (LM on the banded normal equations, ~30 cheap
  # iterations), then the SQP from there: ~6x less work than the SQP from the held start. The
  # start needs no precise optimum (relaxed_tolerance), and the SQP stops once the merit
  # moves by less than 1e-6 of itself: the same cost to four digits in 40 iterations, not 50.
  params:
    max_iterations: 100
    relaxed_start: true
    relaxed_tolerance: 1.0e-4
    relative_decrease_tolerance: 1.0e-6
# AugmentedLagrangian (LM on the banded normal equations) reaches the same optimum here too.
