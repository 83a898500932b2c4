# Pose-reaching inverse kinematics for the KUKA LWR: bring the grasp frame to a goal pose
# (position and orientation) within the joint limits. The goal is the grasp frame's pose at
# q = [0.4, 0.7, -0.3, -1.1, 0.2, 0.8, 0.5]; LM restarts from random states (at most 10,
# within 10 ms) if it ends in a local minimum.
robot:
  urdf: ../robots/kuka_lwr.urdf
  start: [0.0, 0.3, 0.0, -1.2, 0.0, 0.6, 0.0]
problem:
  type: BoundedEndPose
  cost:
    - map: EffFrame
      name: reach
      rho: 1.0
      goal: {position: [-0.73776, -0.165355, 0.345612], quaternion: [-0.178646, -0.943193, 0.088332, 0.265839]}
      params: {frame: lwr_grasp_frame}
solver:
  type: LevenbergMarquardt
  params:
    max_iterations: 100
    # 0.3 of J^T J's largest diagonal entry at first, not the default 1e-3: measured faster
    # (median -10 %, p90 halved) at 100 % on three draws of 200 targets (docs/benchmarks.md).
    initial_damping: 0.3
    restarts: 10
    time_budget: 0.01
