# The Fetch as MotionBenchMaker plans for it (VAMP's resources/fetch, from robowflex_resources):
# the planning group `arm_with_torso` (the torso's lift and the seven arm joints; the head,
# the gripper's fingers at 5 cm and the wheels are held). `oxotica bench motionbenchmaker`
# replaces the scene, start and goal with each problem's of problems.tar.bz2; as it stands this
# plans an empty world's motion between two of the problems' states.
robot:
  urdf: fetch.urdf
  srdf: fetch.srdf
  joints: [torso_lift_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint]
  held: {bellows_joint: 0.05, l_gripper_finger_joint: 0.05, r_gripper_finger_joint: 0.05}
  start: [0.1, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0]
problem:
  type: Sampling
  goal: [0.05580749394926036, 0.2319594187719277, -0.7632272745271215, 0.7273950815863892, 1.421938462868271, 2.57193125373631, 0.4549567580598895, -3.14159]
  margin: 0.0
  resolution: 0.002
solver:
  type: RRTConnect
  params: {seed: 0, range: 0.5, time_budget: 10}
