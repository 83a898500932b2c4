robot:
  urdf: ../../configs/robots/kuka_lwr.urdf
scene:
  - name: slab
    pose: {position: [0.5, 0.0, 0.5]}
    shape: {box: {size: [1.0e308, 1.0e308, 1.0e308]}}
problem:
  type: BoundedEndPose
  cost:
    - map: CollisionDistance
      name: clearance
      params: {links: [lwr_link_4], objects: [slab], margin: 0.02, hinge: true}
solver:
  type: LevenbergMarquardt
