robot:
  urdf: ../../configs/robots/kuka_lwr.urdf
problem:
  type: TimeIndexed
  steps: 10
  dt: 0.01
  cost:
    - {map: EffPos, name: reach, goal: [0.4, 0.1, 0.6], params: {frame: lwr_grasp_frame}}
solver: {type: LevenbergMarquardt}
