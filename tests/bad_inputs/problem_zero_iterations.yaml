robot:
  urdf: ../../configs/robots/kuka_lwr.urdf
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
    max_iterations: 0
    restarts: 10
    time_budget: 0.01
