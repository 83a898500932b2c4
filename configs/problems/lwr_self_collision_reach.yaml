# A reach that folds the arm back over itself: bring the grasp frame down to a point close in
# front of the base, the gripper pointing down, while every pair of the LWR's links keeps 1 cm
# apart (SelfCollision as an inequality: margin - signed distance <= 0 per pair). The SRDF
# leaves out the wrist pair whose capsules overlap by construction.
robot:
  urdf: ../robots/kuka_lwr.urdf
  srdf: ../robots/kuka_lwr.srdf
  start: [0.0, 0.5, 0.0, -1.5, 0.0, 1.0, 0.0]
problem:
  type: EndPose
  cost:
    - {map: EffPos, name: reach, rho: 1.0, goal: [0.25, 0.0, 0.2], params: {frame: lwr_grasp_frame}}
    - {map: EffAxisAlign, name: down, rho: 0.1, params: {frame: lwr_grasp_frame, direction: [0, 0, -1]}}
  inequality:
    - {map: SelfCollision, name: self, params: {margin: 0.01}}
solver:
  type: Sqp
  params: {max_iterations: 200, relative_decrease_tolerance: 1.0e-8}
