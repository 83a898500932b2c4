robot:
  urdf: ../../configs/robots/kuka_lwr.urdf
scene:
  - {name: part, shape: {mesh: {file: ../data/meshes/dae_bad_count.dae}}, pose: {position: [0.6, 0, 0.4]}}
problem:
  type: BoundedEndPose
  cost:
    - {map: EffPos, name: reach, goal: [0.4, 0.1, 0.6], params: {frame: lwr_grasp_frame}}
solver: {type: LevenbergMarquardt}
