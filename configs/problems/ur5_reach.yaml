# Pose-reaching inverse kinematics for the UR5 as MotionBenchMaker mounts it (VAMP's resources:
# six arm joints, a wrist with offsets): bring `tool0` to a goal pose within the joint limits.
# The goal is tool0's pose at q = [0.4, -1.2, 1.3, -1.6, -1.4, 0.3]. Every joint of this
# model turns within [-pi, pi], which cuts many of a 6-DoF arm's IK branches in two: LM from the
# start stops against a limit for more than half of random targets. It then restarts with the
# angle carried round to the other limit (the same pose), or at random after that; up to 50
# restarts (30 left 1 of 200 targets unsolved in one draw of six, 10 left 3.5-4 %).
# `oxotica bench ik --config configs/problems/ur5_reach.yaml` replaces it with random reachable
# ones.
robot:
  urdf: ../../benchmarks/motionbenchmaker/ur5/ur5.urdf
  joints: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
  start: [0.0, -1.57, 1.57, -1.57, -1.57, 0.0]
problem:
  type: BoundedEndPose
  cost:
    - map: EffFrame
      name: reach
      rho: 1.0
      goal: {position: [-0.359481, 0.535337, 1.272921], quaternion: [0.994657, 0.046355, -0.068007, 0.062326]}
      params: {frame: tool0}
solver:
  type: LevenbergMarquardt
  params:
    max_iterations: 100
    # 0.3 of J^T J's largest diagonal entry at first, not the default 1e-3: measured faster
    # (median -10 %, p90 halved) at 100 % on three draws of 200 targets (docs/benchmarks.md).
    initial_damping: 0.3
    restarts: 50
    time_budget: 0.01
