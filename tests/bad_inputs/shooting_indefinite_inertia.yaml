robot:
  urdf: urdf_indefinite_inertia.urdf
problem:
  type: DynamicTimeIndexedShooting
  steps: 10
  cost:
    - {map: JointPose, params: {nominal: [3.14]}}
solver: {type: FDDP}
