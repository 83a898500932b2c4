# Used by examples/custom_task_map.rs: a reach whose elbow must stay at least 0.7 m high
# (A4 can rise to 0.7105 m at most),
# written with the example's own ElbowHeight map by its registered name.
robot:
  urdf: ../configs/robots/kuka_lwr.urdf
  start: [0.0, 0.3, 0.0, -1.2, 0.0, 0.6, 0.0]
problem:
  type: EndPose
  cost:
    - {map: EffPos, name: reach, goal: [-0.5, 0.0, 0.3], params: {frame: lwr_grasp_frame}}
  inequality:
    - {map: ElbowHeight, name: elbow_up, params: {frame: lwr_link_4, min_height: 0.7}}
solver:
  type: Sqp
