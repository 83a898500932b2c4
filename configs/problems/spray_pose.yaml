# The spraying pose problem (paper Sec. V-B): point the LWR's spray nozzle at a target on a
# wall 1 m in front of the robot, square to the wall, 0.3 m away, near an elbow-up posture,
# with the target inside the spray cone.
robot:
  urdf: ../robots/kuka_lwr.urdf
  start: [0.0, -0.4, 0.0, 0.8, 0.0, -0.4, 0.0]
scene:
  - name: wall
    shape: {plane: {normal: [-1, 0, 0]}}
    pose: {position: [1.0, 0.0, 0.8]}
    collides: false
problem:
  type: EndPose
  cost:
    - {map: LookAt, name: look, rho: 10.0, goal: [1.0, 0.1, 0.8], params: {frame: lwr_spray_nozzle}}
    - {map: EffAxisAlign, name: square, rho: 1.0, params: {frame: lwr_spray_nozzle, direction: [1, 0, 0]}}
    - {map: StandoffDist, name: standoff, rho: 10.0, goal: [1.0, 0.1, 0.8], params: {frame: lwr_spray_nozzle, distance: 0.3}}
    - {map: JointPose, name: nominal, rho: 0.01, params: {nominal: [0.0, -0.4, 0.0, 0.8, 0.0, -0.4, 0.0]}}
  inequality:
    - {map: GazeAt, name: cone, goal: [1.0, 0.1, 0.8], params: {frame: lwr_spray_nozzle, half_angle: 0.35}}
solver:
  type: Sqp
