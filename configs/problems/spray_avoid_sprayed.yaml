# The spraying pose problem with the paper's inequality formulation (eq. 14): as
# spray_pose.yaml, plus an AvoidLookAtSphere row for every point already sprayed, keeping the
# nozzle's axis 5 cm from each. The 17 sprayed points run along z = 0.77 m; the one at
# y = 0.1 m is 3 cm below the target, so the axis must pass 5 cm clear of it (the others are
# inactive) and the nozzle looks at the target a little off its axis.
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
    - {map: AvoidLookAtSphere, name: sprayed, params: {frame: lwr_spray_nozzle, radius: 0.05}}
  history: [[1.0, -0.40, 0.77], [1.0, -0.35, 0.77], [1.0, -0.30, 0.77], [1.0, -0.25, 0.77], [1.0, -0.20, 0.77], [1.0, -0.15, 0.77], [1.0, -0.10, 0.77], [1.0, -0.05, 0.77], [1.0, 0.00, 0.77], [1.0, 0.05, 0.77], [1.0, 0.10, 0.77], [1.0, 0.15, 0.77], [1.0, 0.20, 0.77], [1.0, 0.25, 0.77], [1.0, 0.30, 0.77], [1.0, 0.35, 0.77], [1.0, 0.40, 0.77]]
solver:
  type: Sqp
