#!/usr/bin/python3
"""Writes the PLY and PCD test files of tests/format/test_point_cloud.cpp with Open3D (Debian python3-open3d
0.16.1) and CloudCompare (Debian cloudcompare 2.11.3). Run from this folder:

    /usr/bin/python3 make_files.py

The points are exact in float32: point i is (i / 2, (i % 7) / 4 - 1, (i * i % 11) / 8 + 100), i = 0 .. 99, with
normals and colours that the readers must skip. The tests recompute them; they never need these tools.
"""
import os
import subprocess

import numpy as np
import open3d as o3d

N = 100
i = np.arange(N, dtype=np.float64)
points = np.stack([i / 2, (i % 7) / 4 - 1, (i * i % 11) / 8 + 100], axis=1)

cloud = o3d.geometry.PointCloud()
cloud.points = o3d.utility.Vector3dVector(points)
cloud.normals = o3d.utility.Vector3dVector(np.tile([0.0, 0.0, 1.0], (N, 1)))
cloud.colors = o3d.utility.Vector3dVector(np.stack([i / N, 1 - i / N, np.full(N, 0.5)], axis=1))

o3d.io.write_point_cloud("open3d_ascii.ply", cloud, write_ascii=True)
o3d.io.write_point_cloud("open3d_binary.ply", cloud, write_ascii=False)
o3d.io.write_point_cloud("open3d_ascii.pcd", cloud, write_ascii=True)
o3d.io.write_point_cloud("open3d_binary.pcd", cloud, write_ascii=False, compressed=False)
o3d.io.write_point_cloud("open3d_compressed.pcd", cloud, write_ascii=False, compressed=True)

# The ascii PCD with a sensor pose: 90 degrees about z (qw = qz = sqrt(1/2)), then (10, 20, 30).
with open("open3d_ascii.pcd") as f:
    text = f.read()
lines = [("VIEWPOINT 10 20 30 0.7071067811865476 0 0 0.7071067811865476" if l.startswith("VIEWPOINT") else l)
         for l in text.split("\n")]
with open("viewpoint_ascii.pcd", "w") as f:
    f.write("\n".join(lines))

# CloudCompare: the binary PLY re-exported big-endian, and as comma-separated text with a header line.
env = dict(os.environ, QT_QPA_PLATFORM="offscreen")
subprocess.run(["CloudCompare", "-SILENT", "-AUTO_SAVE", "OFF", "-O", "open3d_binary.ply", "-C_EXPORT_FMT", "PLY",
                "-PLY_EXPORT_FMT", "BINARY_BE", "-SAVE_CLOUDS", "FILE", "cloudcompare_be.ply"], env=env, check=True)
subprocess.run(["CloudCompare", "-SILENT", "-AUTO_SAVE", "OFF", "-O", "open3d_binary.ply", "-C_EXPORT_FMT", "ASC",
                "-SEP", "COMMA", "-ADD_HEADER", "-SAVE_CLOUDS", "FILE", "cloudcompare.csv"], env=env, check=True)
