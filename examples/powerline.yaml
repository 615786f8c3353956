# The authors' query in the real LiDAR map of a power-line scene (map_test_3, BSD-3-Clause,
# © 2025 David-Alexandre Poissant, Université de Sherbrooke; see tests/data/README.md), with the paper's
# default hyperparameters (Sec. V): v_max 2 m/s, a_max 2.2 m/s², p = 3, r_sdf = [1, 5] m, r_ch = 2 m,
# δ_rope = 5 m, N_gen = 1000, N_pop = 40, N_nurbs = 50.
schema_version: 1
name: powerline-map-test-3
description: From the ground beside the pylon's scaffold up across the conductors (the authors' example query).

map:
  file: ../tests/data/map_test_3.bt
  unknown_space: free

bounds:
  min: [-35, -33, 1]
  max: [129, 72, 55]
robot_radius: 0.5

distance_field:
  resolution: 0.5
  max_distance: 6.0

vehicle: linedrone

start: {position: [95.367, 15.637, 6.376], speed: 0.0}
goal:  {position: [59.367, -26.573, 44.997], speed: 0.0}

objectives:
  sdf_radius_min: 1.0
  sdf_radius_max: 5.0
  zone_radius: 2.0
  sdf_weight: 0.5
  zone_weight: 0.5

planner:
  degree: 3
  node_spacing: 5.0
  generations: 1000
  population: 40
  samples: 50

seed: 1
risks: {wind: 0, communication: 0, localization: 0, battery: 0}
base_coefficients: {time: 0.3333333333333333, safety: 0.3333333333333333, energy: 0.3333333333333333}
