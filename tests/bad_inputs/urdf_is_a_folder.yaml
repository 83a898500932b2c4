robot:
  urdf: .
problem:
  type: EndPose
  cost:
    - {map: JointPose, params: {nominal: [0]}}
solver: {type: LevenbergMarquardt}
