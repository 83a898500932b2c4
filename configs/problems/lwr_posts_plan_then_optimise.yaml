# Plan, then optimise: lwr_posts_plan.yaml's motion (from the gripper between post_a and
# post_b to a posture past the other side) as a constrained trajectory of T = 60 steps of
# 50 ms: the goal posture at the last step, the transition and acceleration costs keeping the
# motion short and smooth, the links 1 cm clear of the table and the posts at every step, the
# URDF's velocity limits (the default). The solve starts along the planner's path
# (`initial: {plan: ...}`: RRT-Connect, seeded, resampled to the 60 steps by arc length).
# In this open scene the start held at every step reaches the same optimum too (cost 0.1305;
# 12 SQP iterations against 10); the planner's path is what carries a solve through clutter.
robot:
  urdf: ../robots/kuka_lwr.urdf
  start: [-1.46981, 0.96160, 1.16906, 1.87818, 0.82207, -1.63398, 2.69890]
scene:
  - {name: table, shape: {box: {size: [0.6, 1.2, 0.05]}}, pose: {position: [0.5, 0.0, 0.175]}}
  - {name: post_a, shape: {capsule: {radius: 0.02, length: 0.2}}, pose: {position: [0.4, 0.08, 0.325]}}
  - {name: post_b, shape: {capsule: {radius: 0.02, length: 0.2}}, pose: {position: [0.24, 0.22, 0.325]}}
  - {name: post_c, shape: {capsule: {radius: 0.02, length: 0.2}}, pose: {position: [0.38, -0.35, 0.325]}}
problem:
  type: ConstrainedTimeIndexed
  steps: 60
  tau: 0.05
  transition_weight: 1.0e-3
  acceleration_weight: 1.0e-6
  initial: {plan: lwr_posts_plan.yaml}
  cost:
    - map: JointPose
      name: goal
      rho: 0.0
      params: {nominal: [1.2, 0.9, -1.1, 1.8, 0.8, -1.6, 0.0]}
      schedule:
        - {final: true, rho: 100.0}
  inequality:
    - map: CollisionDistance
      name: clearance
      params:
        links: [lwr_link_3, lwr_link_4, lwr_link_5, lwr_link_6, lwr_link_7, lwr_gripper]
        objects: [table, post_a, post_b, post_c]
        margin: 0.01
        cutoff: 0.1
solver:
  type: Sqp
  params: {max_iterations: 100}
