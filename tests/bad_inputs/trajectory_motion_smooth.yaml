robot:
  urdf: ../../configs/robots/kuka_lwr.urdf
problem:
  type: TimeIndexed
  steps: 10
  cost:
    - {map: EffPos, name: reach, goal: [0.4, 0.1, 0.6], params: {frame: lwr_grasp_frame}, schedule: [{final: true}]}
    - {map: MotionSmooth, name: smooth, params: {weights: [1, 0, 0]}}
solver: {type: LevenbergMarquardt}
