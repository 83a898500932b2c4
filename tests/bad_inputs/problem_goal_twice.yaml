robot:
  urdf: ../../configs/robots/kuka_lwr.urdf
problem:
  type: BoundedEndPose
  cost:
    - {map: EffPos, name: reach, goal: [0.4, 0.1, 0.6], params: {frame: lwr_grasp_frame, target: [0.5, 0.0, 0.5]}}
solver: {type: LevenbergMarquardt}
