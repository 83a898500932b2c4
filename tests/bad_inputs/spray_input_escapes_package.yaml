problem: ../../configs/problems/spray_tracking.yaml
nozzle_frame: lwr_spray_nozzle
wall: {origin: [1.0, -0.5, 0.3], u_axis: [0, 1, 0], v_axis: [0, 0, 1], size: [1.0, 0.8]}
input: package://../data/spray_short.csv
rate: 50
history_delay: 15
goal_tasks: [look, standoff, cone]
target_area: {min: [0.12, 0.1], max: [0.88, 0.66]}
deposition: {cell: 0.01, standoff: 0.3, cone_half_angle: 0.2}
modes: [{name: direct, shaper: {type: Direct}}]
timing:
  inequality: {map: AvoidLookAtSphere, name: sprayed, params: {frame: lwr_spray_nozzle, radius: 0.03}}
  modulation_mode: modulation_kernel
