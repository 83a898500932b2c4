robot:
  urdf: ../../configs/robots/pendulum.urdf
problem:
  type: DynamicTimeIndexedShooting
  steps: 10
  integrator: semi_implicit_eulr
  cost:
    - {map: JointPose, params: {nominal: [3.14]}}
solver: {type: BoxFDDP}
