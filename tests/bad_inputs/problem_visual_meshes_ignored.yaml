robot:
  urdf: ../data/vendor/toy_arm_description/urdf/toy_arm.urdf
  package_paths: [../data/vendor]
  meshes: ignore
  visual_meshes: true
problem:
  type: EndPose
  cost:
    - {map: EffPos, goal: [0.3, 0.0, 0.5], params: {frame: tool}}
solver: {type: LevenbergMarquardt}
