# The grasping problem the policy loop solves every cycle (configs/scenarios/grasp.yaml): the
# grasp frame goes to the shaped target point (reach) with the goal orientation (orient, set
# by the operator or by intent prediction), near an elbow-up posture, smoothly. The assisted
# mode adds a CollisionDistance cost (see the scenario). The scene: a table, five objects,
# three posts between them, a bin.
robot:
  urdf: ../robots/kuka_lwr.urdf
  start: [0.0, -0.3, 0.0, 1.2, 0.0, -1.6, 0.0]
scene:
  - {name: table, shape: {box: {size: [0.6, 1.2, 0.05]}}, pose: {position: [0.5, 0.0, 0.175]}}
  - {name: red_box, shape: {box: {size: [0.05, 0.05, 0.08]}}, pose: {position: [0.42, 0.28, 0.24], rpy: [0, 0, 0.5]}}
  - {name: green_box, shape: {box: {size: [0.05, 0.05, 0.08]}}, pose: {position: [0.58, 0.1, 0.24], rpy: [0, 0, -0.4]}}
  - {name: blue_cylinder, shape: {cylinder: {radius: 0.025, length: 0.08}}, pose: {position: [0.42, -0.12, 0.24]}}
  - {name: yellow_box, shape: {box: {size: [0.05, 0.05, 0.08]}}, pose: {position: [0.3, 0.42, 0.24], rpy: [0, 0, 0.2]}}
  - {name: purple_cylinder, shape: {cylinder: {radius: 0.025, length: 0.08}}, pose: {position: [0.56, -0.24, 0.24]}}
  - {name: post_a, shape: {capsule: {radius: 0.02, length: 0.2}}, pose: {position: [0.4, 0.08, 0.325]}}
  - {name: post_b, shape: {capsule: {radius: 0.02, length: 0.2}}, pose: {position: [0.24, 0.22, 0.325]}}
  - {name: post_c, shape: {capsule: {radius: 0.02, length: 0.2}}, pose: {position: [0.38, -0.35, 0.325]}}
  - {name: bin, shape: {box: {size: [0.2, 0.2, 0.1]}}, pose: {position: [0.25, -0.5, 0.05]}}
problem:
  type: BoundedEndPose
  dt: 0.02
  cost:
    - {map: EffPos, name: reach, rho: 1.0, params: {frame: lwr_grasp_frame}}
    - {map: EffOri, name: orient, rho: 0.05, params: {frame: lwr_grasp_frame, target_rpy: [3.14159, 0.0, 0.0]}}
    - {map: JointPose, name: nominal, rho: 0.000001, params: {nominal: [0.0, -0.3, 0.0, 1.2, 0.0, -1.6, 0.0]}}
    - {map: MotionSmooth, name: smooth, rho: 1.0, params: {weights: [1.0e-5, 1.0e-9, 1.0e-14]}}
solver:
  type: LevenbergMarquardt
  params: {max_iterations: 30}
