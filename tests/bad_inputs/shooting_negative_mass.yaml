robot:
  urdf: urdf_negative_mass.urdf
problem:
  type: DynamicTimeIndexedShooting
  steps: 10
  cost:
    - {map: JointPose, params: {nominal: [3.14]}}
solver: {type: FDDP}
