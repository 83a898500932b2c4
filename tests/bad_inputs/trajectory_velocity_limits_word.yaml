robot:
  urdf: ../../configs/robots/kuka_lwr.urdf
problem:
  type: ConstrainedTimeIndexed
  steps: 10
  velocity_limits: fast
  cost:
    - {map: JointPose, name: posture, params: {nominal: [0, 0, 0, 0, 0, 0, 0]}}
solver: {type: Sqp}
