# A whole spraying stroke as one trajectory: after 10 steps to get there, the nozzle sweeps a
# horizontal line across the wall (x = 1 m) from (y, z) = (-0.38, 0.43) to (0.38, 0.43) over
# steps 11 to 40 (50 ms each), pointed at each step's point of the line (LookAt, the goal
# moving along it: `goal_to`), 0.3 m from it (StandoffDist), square to the wall, with the point
# inside the spray cone at every step of the stroke (GazeAt inequality); the transition cost
# keeps the arm's motion even.
robot:
  urdf: ../robots/kuka_lwr.urdf
  start: [-0.26293, -0.63735, -0.12745, 0.95409, -0.00297, -0.38861, 0.0]
scene:
  - name: wall
    shape: {plane: {normal: [-1, 0, 0]}}
    pose: {position: [1.0, 0.0, 0.7]}
    collides: false
problem:
  type: ConstrainedTimeIndexed
  steps: 40
  tau: 0.05
  transition_weight: 1.0e-3
  cost:
    - map: LookAt
      name: look
      rho: 10.0
      goal: [1.0, -0.38, 0.43]
      params: {frame: lwr_spray_nozzle}
      schedule:
        - {from: 1, to: 10, rho: 0.0}
        - {from: 11, to: 40, goal: [1.0, -0.38, 0.43], goal_to: [1.0, 0.38, 0.43]}
    - {map: EffAxisAlign, name: square, rho: 1.0, params: {frame: lwr_spray_nozzle, direction: [1, 0, 0]}}
    - map: StandoffDist
      name: standoff
      rho: 10.0
      goal: [1.0, -0.38, 0.43]
      params: {frame: lwr_spray_nozzle, distance: 0.3}
      schedule:
        - {from: 1, to: 10, rho: 0.0}
        - {from: 11, to: 40, goal: [1.0, -0.38, 0.43], goal_to: [1.0, 0.38, 0.43]}
    - {map: JointPose, name: nominal, rho: 0.001, params: {nominal: [0.0, -0.4, 0.0, 0.8, 0.0, -0.4, 0.0]}}
  inequality:
    - map: GazeAt
      name: cone
      goal: [1.0, -0.38, 0.43]
      params: {frame: lwr_spray_nozzle, half_angle: 0.35}
      schedule:
        - {from: 1, to: 10, active: false}
        - {from: 11, to: 40, goal: [1.0, -0.38, 0.43], goal_to: [1.0, 0.38, 0.43]}
solver:
  type: Sqp
  params: {max_iterations: 50}
