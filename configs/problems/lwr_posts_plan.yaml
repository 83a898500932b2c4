# The grasping scene's posts and table as a planning problem: from a posture with the gripper
# down between post_a and post_b (the end of lwr_posts_trajectory.yaml's optimised reach) to one
# reaching past the other side of the arm, every state 1 cm clear of the table and the posts
# and free of self-collision, motions checked every 0.01 rad of the largest joint step.
# `oxotica plan configs/problems/lwr_posts_plan.yaml --run-file plan.json` plans it.
robot:
  urdf: ../robots/kuka_lwr.urdf
  srdf: ../robots/kuka_lwr.srdf
  start: [-1.46981, 0.96160, 1.16906, 1.87818, 0.82207, -1.63398, 2.69890]
scene:
  - {name: table, shape: {box: {size: [0.6, 1.2, 0.05]}}, pose: {position: [0.5, 0.0, 0.175]}}
  - {name: post_a, shape: {capsule: {radius: 0.02, length: 0.2}}, pose: {position: [0.4, 0.08, 0.325]}}
  - {name: post_b, shape: {capsule: {radius: 0.02, length: 0.2}}, pose: {position: [0.24, 0.22, 0.325]}}
  - {name: post_c, shape: {capsule: {radius: 0.02, length: 0.2}}, pose: {position: [0.38, -0.35, 0.325]}}
problem:
  type: Sampling
  goal: [1.2, 0.9, -1.1, 1.8, 0.8, -1.6, 0.0]
  margin: 0.01
  resolution: 0.002
solver:
  type: RRTConnect
  params: {seed: 0, range: 0.5}
