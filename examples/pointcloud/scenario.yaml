# From a scan to a plan (docs/maps.md): scan.las is a LiDAR-like scan of the generated corridor of
#   arena scenario powerline --seed 5 --spans 2 --span-length 50 --trees 6 --out DIR --cloud examples/pointcloud/scan.las
# (3 cm noise, 20 % of each wire without returns, at projected coordinates near (612000, 5012000, 100)). Then:
#   arena map import examples/pointcloud/scan.las --resolution 0.5 -o out/pointcloud/map.bt   # + map.yaml: offset [612047, 5012000, 99]
#   arena map zones out/pointcloud/map.bt -o out/pointcloud/zones.yaml                          # the zones below
#   arena plan examples/pointcloud/scenario.yaml --out out/pointcloud/plan
# Coordinates are the map's local frame (cloud point - offset); the generated scene's start, goal and bounds
# moved by (-47, 0, 1).
schema_version: 1
name: "pointcloud-powerline-seed-5"
description: "A scanned two-span power line, imported from LAS, with automatically found zones."

map:
  file: ../../out/pointcloud/map.bt
  unknown_space: free

bounds:
  min: [-62, -30, 2]
  max: [62, 30, 42]
robot_radius: 0.5

distance_field:
  resolution: 0.5
  max_distance: 6

vehicle: "linedrone"

start: {position: [-22, 17, 16], speed: 0}
goal:  {position: [20, -17, 28], speed: 0}

# Written by `arena map zones out/pointcloud/map.bt` (each comment: the fitted catenary or the structure).
zones:
  - label: "conductor-1"          # straight z = 18.639 + -0.01187 s, s m along (1.0000, 0.0007) from (-45.25, -6.82); 90.5 m long, rms 0.935 m, 227 voxels
    center: [0.006, -6.985, 18.587]
    half_extents: [47.754, 1.516, 2.925]
    yaw_pitch_roll_deg: [0.0382, 0.6801, 0]
  - label: "conductor-2"          # straight z = 21.235 + -0.04378 s, s m along (1.0000, 0.0072) from (-45.75, 6.21); 90.5 m long, rms 2.112 m, 302 voxels
    center: [-0.452, 6.659, 20.330]
    half_extents: [47.794, 2.138, 5.532]
    yaw_pitch_roll_deg: [0.4133, 2.5070, 0]
  - label: "conductor-3"          # catenary z = -65.819 + 87.05 cosh((s - 24.20) / 87.05), s m along (1.0000, -0.0048) from (0.75, 5.80); 43.5 m long, rms 0.165 m, 111 voxels
    center: [22.449, 5.564, 22.638]
    half_extents: [24.260, 1.542, 2.765]
    yaw_pitch_roll_deg: [-0.2749, 1.6337, 0]
  - label: "conductor-4"          # catenary z = -78.397 + 106.74 cosh((s - 24.88) / 106.74), s m along (1.0000, -0.0001) from (1.25, 0.02); 42.5 m long, rms 0.175 m, 175 voxels
    center: [22.450, 0.000, 29.377]
    half_extents: [23.764, 1.503, 2.461]
    yaw_pitch_roll_deg: [-0.0071, 1.9634, 0]
  - label: "conductor-5"          # catenary z = -74.169 + 103.46 cosh((s - 19.83) / 103.46), s m along (1.0000, -0.0002) from (-44.75, -0.00); 40.5 m long, rms 0.161 m, 168 voxels
    center: [-24.495, -0.000, 30.280]
    half_extents: [22.751, 1.504, 2.305]
    yaw_pitch_roll_deg: [-0.0110, -0.2359, 0]
  - label: "pylon-1"          # pylon: 34.0 m tall, footprint 15.0 x 10.1 m, 2370 voxels
    center: [-46.993, 0.998, 16.000]
    half_extents: [7.506, 5.026, 17.000]
    yaw_pitch_roll_deg: [89.5726, 0.0000, 0]
  - label: "pylon-2"          # pylon: 34.5 m tall, footprint 13.5 x 10.0 m, 2215 voxels
    center: [-1.498, 0.252, 16.250]
    half_extents: [6.758, 5.023, 17.250]
    yaw_pitch_roll_deg: [89.6306, 0.0000, 0]
  - label: "pylon-3"          # pylon: 32.5 m tall, footprint 16.0 x 9.6 m, 2069 voxels
    center: [46.250, 0.000, 15.250]
    half_extents: [8.003, 4.787, 16.250]
    yaw_pitch_roll_deg: [-89.3986, 0.0000, 0]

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

seed: 5
risks: {wind: 0, communication: 0, localization: 0, battery: 0}
