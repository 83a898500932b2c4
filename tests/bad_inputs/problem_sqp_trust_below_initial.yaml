robot:
  urdf: ../../configs/robots/kuka_lwr.urdf
problem:
  type: BoundedEndPose
  cost:
    - {map: EffPos, name: reach, goal: [0.4, 0.1, 0.6], params: {frame: lwr_grasp_frame}}
solver:
  type: Sqp
  params: {initial_trust_radius: 1.0, max_trust_radius: 0.1}
