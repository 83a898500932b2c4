world:
  collision_objects:
    - id: Can1
      primitives:
        - {type: cone, dimensions: [0.14, 0.03]}
      primitive_poses:
        - {position: [0.5, 0.2, 1.2], orientation: [0, 0, 0, 1]}
