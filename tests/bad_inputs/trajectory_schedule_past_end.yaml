robot:
  urdf: ../../configs/robots/kuka_lwr.urdf
problem:
  type: BoundedTimeIndexed
  steps: 10
  cost:
    - map: JointPose
      name: posture
      params: {nominal: [0, 0, 0, 0, 0, 0, 0]}
      schedule:
        - {from: 5, to: 12, rho: 2.0}
solver: {type: LevenbergMarquardt}
