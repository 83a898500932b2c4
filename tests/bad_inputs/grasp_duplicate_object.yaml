problem: ../../configs/problems/grasp.yaml
grasp_frame: lwr_grasp_frame
rate: 50
time_limit: 90
reach_task: reach
orient_task: orient
objects:
  - {name: red_box, colour: [220, 40, 40], grasp_yaw: 0.5}
  - {name: red_box, colour: [40, 170, 60], grasp_yaw: -0.4}
  - {name: blue_cylinder, colour: [40, 80, 220], symmetric: true}
  - {name: yellow_box, colour: [230, 200, 30], grasp_yaw: 0.2}
  - {name: purple_cylinder, colour: [150, 60, 190], symmetric: true}
order: [green_box, red_box, purple_cylinder, yellow_box, blue_cylinder]
posts: [post_a, post_b, post_c]
bin: {centre: [0.25, -0.5], half_size: [0.08, 0.08], release_height: 0.4}
tolerance: {position: 0.02, yaw: 0.2}
operator:
  speed: 0.3
  gain: 3.0
  noise: 0.02
  reaction_delay: 0.2
  transit_height: 0.5
  careful_clearance: 0.15
  yaw_rate: 1.0
modes:
  - name: direct
    assisted: false
    shaper: {type: Direct}
  - name: modulation
    assisted: true
    shaper: {type: Modulation, params: {alpha_a: 0.5, beta: {kernel: {gain: -1.0, radius: 0.1}}}}
    repulsion_radius: 0.1
    extra_costs:
      - map: CollisionDistance
        name: clearance
        rho: 10.0
        params: {links: [lwr_link_4, lwr_link_5, lwr_link_6, lwr_link_7], objects: [post_a, post_b, post_c], margin: 0.02, hinge: true}
