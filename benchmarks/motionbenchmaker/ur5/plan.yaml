# The UR5 with its Robotiq 85 gripper and force-torque sensor, as MotionBenchMaker plans for it
# (VAMP's resources/ur5, from robowflex_resources): the planning group `manipulator` (the six
# arm joints; the gripper is held open at 0). `oxotica bench motionbenchmaker` replaces the
# scene, start and goal with each problem's of problems.tar.bz2; as it stands this plans an
# empty world's motion between two of the problems' states.
robot:
  urdf: ur5.urdf
  srdf: ur5.srdf
  joints: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
  start: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14]
problem:
  type: Sampling
  goal: [0.9336416146846011, -0.5824480244040625, 1.388226503542144, -2.373286155290119, -1.565913804796145, -0.270010021897558]
  margin: 0.0
  resolution: 0.002
solver:
  type: RRTConnect
  params: {seed: 0, range: 0.5, time_budget: 10}
