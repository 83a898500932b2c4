# The spraying experiment (paper Sec. VI-B, Fig. 5-6): the LWR sprays a wall 1 m in front of
# it along a coarse human path (469 points at 50 Hz), three ways: direct tracking, the paper's
# modulation with a constant beta, and our modulation with a distance kernel.
# Run it with `cargo run --release -- spray`.
problem: ../problems/spray_tracking.yaml
nozzle_frame: lwr_spray_nozzle
# Wall coordinates (a, b): a along world +y from y = -0.5, b up from z = 0.3; the wall plane is
# x = 1 m, the nozzle faces +x.
wall: {origin: [1.0, -0.5, 0.3], u_axis: [0, 1, 0], v_axis: [0, 0, 1], size: [1.0, 0.8]}
# `cargo run --release -- spray-input` writes it (deterministic).
input: ../inputs/spray_path.csv
rate: 50
# Sprayed points enter the history 15 cycles (0.3 s) later, so the point just sprayed does not
# push the nozzle away (the paper delays logging for the same reason).
history_delay: 15
goal_tasks: [look, standoff, cone]
target_area: {min: [0.12, 0.1], max: [0.88, 0.66]}
deposition: {cell: 0.01, standoff: 0.3, cone_half_angle: 0.2}
modes:
  - name: direct
    shaper: {type: Direct}
  - name: modulation_constant
    shaper: {type: Modulation, params: {alpha_h: 1.0, alpha_a: 0.0003, beta: {constant: -1.0}}}
  - name: modulation_kernel
    shaper: {type: Modulation, params: {alpha_h: 1.0, alpha_a: 0.15, beta: {kernel: {gain: -1.0, radius: 0.12}}}}
# `oxotica spray --timing` (paper Fig. 7): the inequality formulation, with an AvoidLookAtSphere
# row for every logged point and the human input direct, against the modulation formulation.
timing:
  inequality: {map: AvoidLookAtSphere, name: sprayed, params: {frame: lwr_spray_nozzle, radius: 0.03}}
  modulation_mode: modulation_kernel
