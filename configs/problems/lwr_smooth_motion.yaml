# A bounded smooth joint-space motion: the LWR moves from its start posture to a goal posture
# over T = 50 steps of 40 ms (2 s), within its joint limits at every step. The goal holds at
# the last step only (a schedule); the transition cost (W) keeps the steps short and even, the
# acceleration cost keeps the speed changing gently.
robot:
  urdf: ../robots/kuka_lwr.urdf
  start: [0.0, -0.3, 0.0, 1.2, 0.0, -1.6, 0.0]
problem:
  type: BoundedTimeIndexed
  steps: 50
  tau: 0.04
  transition_weight: 1.0e-3
  acceleration_weight: 1.0e-5
  cost:
    - map: JointPose
      name: goal_posture
      rho: 0.0
      params: {nominal: [1.2, 0.4, -0.3, -1.1, 0.5, 1.2, 0.3]}
      schedule:
        - {final: true, rho: 100.0}
solver:
  type: LevenbergMarquardt
  params: {max_iterations: 50}
