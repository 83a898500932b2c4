robot:
  urdf: ../../configs/robots/kuka_lwr.urdf
scene:
  - {name: post, shape: {capsule: {radius: 0.02, length: 0.2}}, pose: {position: [0.4, 0.08, 0.325]}}
problem:
  type: ConstrainedTimeIndexed
  steps: 10
  cost:
    - {map: JointPose, name: posture, params: {nominal: [0, 0, 0, 0, 0, 0, 0]}}
  inequality:
    - {map: CollisionDistance, name: clearance, params: {links: [lwr_gripper], margin: 0.05, cutoff: 0.03}}
solver: {type: Sqp, params: {relaxed_start: true, relaxed_tolerance: 1e-4}}
