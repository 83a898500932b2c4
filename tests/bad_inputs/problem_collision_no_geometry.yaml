robot:
  urdf: ../../configs/robots/kuka_lwr.urdf
scene:
  - name: post
    pose: {position: [0.5, 0.0, 0.5]}
    shape: {cylinder: {radius: 0.05, length: 1.0}}
problem:
  type: BoundedEndPose
  cost:
    - map: CollisionDistance
      name: clearance
      params: {links: [lwr_grasp_frame], objects: [post], margin: 0.02}
solver:
  type: LevenbergMarquardt
