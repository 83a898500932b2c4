# The classic DDP check: swing a pendulum from hanging (q = 0) to upright (q = pi) in 3 s with a
# motor too weak to lift it directly (2 N m against m g l = 4.9 N m): Box-FDDP finds the pumping
# motion and keeps the torque within the limit at every node.
robot:
  urdf: ../robots/pendulum.urdf
  start: [0.0]
problem:
  type: DynamicTimeIndexedShooting
  steps: 5
  tau: 0.01
  velocity_weight: 0.0
  control_weight: 1.0e-2
  terminal_velocity_weight: 10.0
  cost:
    - map: JointPose
      name: upright
      rho: 1.0e-2
      params: {nominal: [3.141592653589793]}
      schedule:
        - {final: true, rho: 100.0}
solver:
  type: BoxFDDP
  params: {max_iterations: 3}
