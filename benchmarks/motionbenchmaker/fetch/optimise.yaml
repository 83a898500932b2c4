# Plan, then optimise, for the Fetch of plan.yaml: the same template as the UR5's
# (../ur5/optimise.yaml says what each part is for), for the torso and the seven arm joints.
robot:
  urdf: fetch.urdf
  srdf: fetch.srdf
  joints: [torso_lift_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint]
  held: {bellows_joint: 0.05, l_gripper_finger_joint: 0.05, r_gripper_finger_joint: 0.05}
  start: [0.1, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0]
problem:
  type: ConstrainedTimeIndexed
  steps: 60
  tau: 0.05
  transition_weight: 1.0e-3
  acceleration_weight: 1.0e-4
  cost:
    - map: JointPose
      name: goal
      params: {nominal: [0.05580749394926036, 0.2319594187719277, -0.7632272745271215, 0.7273950815863892, 1.421938462868271, 2.57193125373631, 0.4549567580598895, -3.14159]}
      rho: 0.0
      schedule: [{final: true, rho: 1.0e6}]
    - map: JointPose
      name: seed
      params: {nominal: [0.1, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0]}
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
