# Plan, then optimise, for the UR5 of plan.yaml: the template `oxotica bench motionbenchmaker
# --optimise` gives every solved plan (the robot, scene, start and goal are the problem's). The
# trajectory, T = 60 steps, starts from the plan sampled from rest to rest along the
# minimum-jerk time law; `tau` is lengthened until that seed keeps 80 % of the velocity limits
# (0.5 rad/s in this model). The bench gives two tasks their goals:
#  - `goal`, the problem's goal, weighed at the final step;
#  - `seed`, the seed's state at every step, weighed at the two steps after the start and the
#    two before the goal: MotionBenchMaker's starts and goals sit millimetres from shelves and
#    cans, and a free step beside them cuts the corner the plan went round.
# Both are costs heavy enough (1e6) to hold within 1e-6 rad, which keeps every row of the QP
# an inequality, for the sparse interior point. Every link 2 cm clear of every scene object at
# the free steps (2 mm at the two next to the held ones) and 2 mm clear of the robot itself:
# a state's clearance is what keeps the straight motion to the next step clear (the bench
# re-checks those motions). The URDF's velocity limits hold at every step; the transition and
# acceleration costs make the motion short and smooth. The SQP's elastic mode carries it past a
# linearisation that cannot meet the margins at once (the seed inside them, in a passage the
# plan went through); it stops at a relative merit decrease of 1e-4, a few iterations that
# polish the seed (1e-5 goes on to shorter, smoother motions at ~15x the time:
# docs/benchmarks.md). (Alone, `oxotica solve` would hold the `seed` steps at its nominal:
# this file is the bench's template.)
robot:
  urdf: ur5.urdf
  srdf: ur5.srdf
  joints: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
  start: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14]
problem:
  type: ConstrainedTimeIndexed
  steps: 60
  tau: 0.05
  transition_weight: 1.0e-3
  acceleration_weight: 1.0e-4
  cost:
    - map: JointPose
      name: goal
      params: {nominal: [0.9336416146846011, -0.5824480244040625, 1.388226503542144, -2.373286155290119, -1.565913804796145, -0.270010021897558]}
      rho: 0.0
      schedule: [{final: true, rho: 1.0e6}]
    - map: JointPose
      name: seed
      params: {nominal: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14]}
      rho: 0.0
      schedule: [{steps: [1, 2, 58, 59], rho: 1.0e6}]
  inequality:
    - map: CollisionDistance
      name: clearance
      params: {margin: 0.02, cutoff: 0.06}
      schedule: [{from: 1, active: false}, {from: 4, to: 56, active: true}]
    - map: CollisionDistance
      name: clearance_beside_the_held_steps
      params: {margin: 0.002, cutoff: 0.05}
      schedule: [{from: 1, active: false}, {steps: [3, 57], active: true}]
    - map: SelfCollision
      name: self
      params: {margin: 0.002}
      schedule: [{final: true, active: false}]
solver:
  type: Sqp
  params: {max_iterations: 100, relative_decrease_tolerance: 1.0e-4, elastic: true}
