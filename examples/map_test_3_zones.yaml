# Non-insertion zones (paper Sec. IV-A) for the real LiDAR map tests/data/map_test_3.bt (1 m voxels), in the
# `zones:` format of docs/scenario-schema.md, to be merged into examples/powerline.yaml.
#
# Placed by inspecting the voxels (arena's loadOctomap), not generated: the map has no labels. What it holds:
#  - one H-frame pylon: two legs at x 103..108, y -3..1 and y -18..-14, cross-arms up to y -27..12, top z = 49;
#  - five conductors west of the pylon, sloping up towards it (dz/dx ~ 0.11-0.13, dy/dx ~ -0.04): three low
#    ones (z 18 at x = -35 to z 33 at the pylon) at y ~ 13, -5 and -23, two high ones (z 35 at x = -8 to 48) at
#    y ~ 7 and -18; and four short pieces east of the pylon (x 109..125).
# Each box: the voxels of its object (every voxel above z = 13 m, where nothing but wires and the pylon is,
# grouped by the wire they belong to), enclosed in a box along the wire (yaw and pitch of a least-squares line
# fit, to 0.1 degree) with 1 m of margin, centre rounded to 0.1 m and half extents rounded up to 0.1 m plus
# 0.1 m. tests/scenario/test_real_map_zones.cpp checks that every pylon and conductor voxel lies inside a box,
# that no scaffold voxel does, and that the authors' start and goal lie outside all of them.
zones:
  - label: "pylon"
    center: [106, -7.5, 25]
    half_extents: [4.2, 20.7, 26.2]
    yaw_pitch_roll_deg: [0, 0, 0]
  - label: "conductor-low-north"          # y ~ 16 at x = -30 .. y ~ 11 at the pylon
    center: [36.1, 12.7, 24.9]
    half_extents: [68.7, 3.7, 4.1]
    yaw_pitch_roll_deg: [-1.9, -6.6, 0]
  - label: "conductor-low-middle"         # y ~ -1 .. -8
    center: [33.7, -5, 24.4]
    half_extents: [71.3, 3.8, 4.1]
    yaw_pitch_roll_deg: [-2.3, -6.4, 0]
  - label: "conductor-low-south"          # y ~ -20 .. -27
    center: [36.8, -23.1, 24.6]
    half_extents: [68.3, 3.7, 4.2]
    yaw_pitch_roll_deg: [-2.4, -6.6, 0]
  - label: "conductor-high-north"         # y ~ 9 .. 4, z 35 .. 48
    center: [47.7, 6.7, 41.2]
    half_extents: [57.2, 3.5, 3.1]
    yaw_pitch_roll_deg: [-1.9, -7.3, 0]
  - label: "conductor-high-south"         # y ~ -15 .. -21, z 35 .. 48
    center: [48.6, -18.3, 41.5]
    half_extents: [56.2, 3.0, 2.9]
    yaw_pitch_roll_deg: [-2.6, -7.2, 0]
  - label: "conductor-east-south"         # east of the pylon, x 109 .. 111
    center: [110.5, -25.5, 33]
    half_extents: [2.7, 1.7, 2.2]
    yaw_pitch_roll_deg: [0, 0, 0]
  - label: "conductor-east-middle"        # x 114 .. 124, sloping down eastwards
    center: [117, -8.5, 32]
    half_extents: [9.4, 3.7, 2.8]
    yaw_pitch_roll_deg: [0.1, 9.1, 0]
  - label: "conductor-east-high"          # x 114 .. 119, z 47 .. 49
    center: [114.5, 3, 48.3]
    half_extents: [6.9, 2.4, 2.2]
    yaw_pitch_roll_deg: [-9.1, 8.2, 0]
  - label: "conductor-east-north"         # x 114 .. 125
    center: [117.5, 9.6, 31.9]
    half_extents: [10.0, 3.9, 3.0]
    yaw_pitch_roll_deg: [-3.5, 9.5, 0]
