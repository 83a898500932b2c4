robot:
  urdf: ../../configs/robots/kuka_lwr.urdf
problem:
  type: ConstrainedTimeIndexed
  steps: 10
  velocity_limits: 1.0
  cost:
    - {map: JointPose, name: posture, params: {nominal: [0, 0, 0, 0, 0, 0, 0]}}
solver: {type: Sqp, params: {qp_solver: dense}}
