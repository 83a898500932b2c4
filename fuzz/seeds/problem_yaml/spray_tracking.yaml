# The spraying problem the policy loop solves every cycle (configs/scenarios/spray.yaml): point
# the nozzle at the shaped target on the wall (x = 1 m, facing +x) from 0.3 m, square to it,
# near an elbow-up posture, smoothly, with the target inside the spray cone. The goal tasks
# (look, standoff, cone) get the target point each cycle.
robot:
  urdf: ../robots/kuka_lwr.urdf
  # Pointing at the human path's first point, (a, b) = (0.12, 0.13) on the wall.
  start: [-0.26293, -0.63735, -0.12745, 0.95409, -0.00297, -0.38861, 0.0]
scene:
  - name: wall
    shape: {plane: {normal: [-1, 0, 0]}}
    pose: {position: [1.0, 0.0, 0.7]}
    collides: false
problem:
  type: EndPose
  dt: 0.02
  cost:
    - {map: LookAt, name: look, rho: 10.0, goal: [1.0, -0.38, 0.43], params: {frame: lwr_spray_nozzle}}
    - {map: EffAxisAlign, name: square, rho: 1.0, params: {frame: lwr_spray_nozzle, direction: [1, 0, 0]}}
    - {map: StandoffDist, name: standoff, rho: 10.0, goal: [1.0, -0.38, 0.43], params: {frame: lwr_spray_nozzle, distance: 0.3}}
    - {map: JointPose, name: nominal, rho: 0.001, params: {nominal: [0.0, -0.4, 0.0, 0.8, 0.0, -0.4, 0.0]}}
    - {map: MotionSmooth, name: smooth, rho: 1.0, params: {weights: [1.0e-4, 1.0e-8, 1.0e-13]}}
  inequality:
    - {map: GazeAt, name: cone, goal: [1.0, -0.38, 0.43], params: {frame: lwr_spray_nozzle, half_angle: 0.35}}
solver:
  type: Sqp
  params: {max_iterations: 30}
