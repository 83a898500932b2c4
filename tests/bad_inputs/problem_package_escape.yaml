robot:
  urdf: package://lwr_meshes_description/../../kuka_lwr.urdf
  package_paths: [../../configs/robots]
problem:
  type: BoundedEndPose
  cost:
    - {map: EffPos, name: reach, goal: [0.4, 0.1, 0.6], params: {frame: lwr_grasp_frame}}
solver: {type: LevenbergMarquardt}
