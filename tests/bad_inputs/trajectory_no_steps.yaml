robot:
  urdf: ../../configs/robots/kuka_lwr.urdf
problem:
  type: BoundedTimeIndexed
  cost:
    - {map: JointPose, name: posture, params: {nominal: [0, 0, 0, 0, 0, 0, 0]}}
solver: {type: LevenbergMarquardt}
