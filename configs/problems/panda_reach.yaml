# Pose-reaching inverse kinematics for the Franka Panda (example-robot-data's model): bring the
# hand's tool-centre frame to a goal pose within the joint limits. The goal is that frame's pose
# at q = [0.3, -0.4, 0.2, -2.0, 0.1, 1.8, 0.5]; the fingers are not in the planning group.
# Joints 4 and 6 turn within narrow ranges, where LM from the start can end against a limit:
# up to 30 restarts (10 left 1 % of 200 random targets unsolved at one seed of three).
# `oxotica bench ik --config configs/problems/panda_reach.yaml` replaces the goal with random
# reachable ones.
robot:
  urdf: ../robots/panda.urdf
  meshes: ignore
  joints: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
  start: [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
problem:
  type: BoundedEndPose
  cost:
    - map: EffFrame
      name: reach
      rho: 1.0
      goal: {position: [0.398856, 0.248549, 0.534241], quaternion: [-0.923517, -0.371101, -0.094756, 0.020541]}
      params: {frame: panda_hand_tcp}
solver:
  type: LevenbergMarquardt
  params:
    max_iterations: 100
    restarts: 30
    time_budget: 0.01
