# lwr_posts_plan.yaml in clutter: the same table, posts, start and goal, with eight pillars
# (capsules of 4 cm radius, 1.2 m tall) around the arm, a shelf behind it and a beam above the
# table: the family `oxotica bench planning configs/problems/lwr_clutter_plan.yaml` draws its
# goals in (about one random valid goal in nine is reachable by a straight motion).
robot:
  urdf: ../robots/kuka_lwr.urdf
  srdf: ../robots/kuka_lwr.srdf
  start: [-1.46981, 0.96160, 1.16906, 1.87818, 0.82207, -1.63398, 2.69890]
scene:
  - {name: table, shape: {box: {size: [0.6, 1.2, 0.05]}}, pose: {position: [0.5, 0.0, 0.175]}}
  - {name: post_a, shape: {capsule: {radius: 0.02, length: 0.2}}, pose: {position: [0.4, 0.08, 0.325]}}
  - {name: post_b, shape: {capsule: {radius: 0.02, length: 0.2}}, pose: {position: [0.24, 0.22, 0.325]}}
  - {name: post_c, shape: {capsule: {radius: 0.02, length: 0.2}}, pose: {position: [0.38, -0.35, 0.325]}}
  - {name: pillar_0, shape: {capsule: {radius: 0.04, length: 1.2}}, pose: {position: [0.0, 0.55, 0.6]}}
  - {name: pillar_1, shape: {capsule: {radius: 0.04, length: 1.2}}, pose: {position: [0.0, -0.55, 0.6]}}
  - {name: pillar_2, shape: {capsule: {radius: 0.04, length: 1.2}}, pose: {position: [-0.5, 0.3, 0.6]}}
  - {name: pillar_3, shape: {capsule: {radius: 0.04, length: 1.2}}, pose: {position: [-0.5, -0.3, 0.6]}}
  - {name: pillar_4, shape: {capsule: {radius: 0.04, length: 1.2}}, pose: {position: [0.55, 0.45, 0.6]}}
  - {name: pillar_5, shape: {capsule: {radius: 0.04, length: 1.2}}, pose: {position: [0.55, -0.45, 0.6]}}
  - {name: pillar_6, shape: {capsule: {radius: 0.04, length: 1.2}}, pose: {position: [-0.3, 0.6, 0.6]}}
  - {name: pillar_7, shape: {capsule: {radius: 0.04, length: 1.2}}, pose: {position: [0.3, 0.6, 0.6]}}
  - {name: shelf, shape: {box: {size: [0.3, 1.0, 0.03]}}, pose: {position: [-0.45, 0.0, 0.75]}}
  - {name: beam, shape: {box: {size: [0.05, 1.2, 0.05]}}, pose: {position: [0.45, 0.0, 0.9]}}
problem:
  type: Sampling
  goal: [1.2, 0.9, -1.1, 1.8, 0.8, -1.6, 0.0]
  margin: 0.01
  resolution: 0.002
solver:
  type: RRTConnect
  params: {seed: 0, range: 0.5}
