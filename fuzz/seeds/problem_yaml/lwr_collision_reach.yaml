# A collision-avoiding reach: bring the LWR's grasp frame to a point beside a post and under a
# ball while every arm link and the gripper keep 3 cm from both (CollisionDistance as an
# inequality: margin - signed distance <= 0). Capsule links against a capsule post and a ball
# have smooth distances, which SQP's linearisation likes.
robot:
  urdf: ../robots/kuka_lwr.urdf
  start: [0.0, -0.5, 0.0, 1.2, 0.0, -0.8, 0.0]
scene:
  - {name: post, shape: {capsule: {radius: 0.05, length: 0.8}}, pose: {position: [0.45, 0.12, 0.4]}}
  - {name: ball, shape: {sphere: {radius: 0.1}}, pose: {position: [0.55, -0.05, 0.75]}}
  - {name: target, pose: {position: [0.6, 0.0, 0.45]}}
problem:
  type: EndPose
  cost:
    - {map: EffPos, name: reach, rho: 1.0, goal: [0.6, 0.0, 0.45], params: {frame: lwr_grasp_frame}}
    - {map: EffAxisAlign, name: forward, rho: 0.1, params: {frame: lwr_grasp_frame, direction: [1, 0, 0]}}
  inequality:
    - map: CollisionDistance
      name: clearance
      params:
        links: [lwr_link_3, lwr_link_4, lwr_link_5, lwr_link_6, lwr_link_7, lwr_gripper]
        objects: [post, ball]
        margin: 0.03
solver:
  type: Sqp
  params: {max_iterations: 200, relative_decrease_tolerance: 1.0e-8}
