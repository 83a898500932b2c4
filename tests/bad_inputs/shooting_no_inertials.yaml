robot:
  urdf: ../../configs/robots/kuka_lwr.urdf
problem:
  type: DynamicTimeIndexedShooting
  steps: 10
  cost:
    - {map: JointPose, params: {nominal: [0, 0, 0, 0, 0, 0, 0]}}
solver: {type: FDDP}
