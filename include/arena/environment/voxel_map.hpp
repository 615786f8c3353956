#pragma once
/// @file The occupied (and known-free) voxels of a map, without any Octomap type.

#include <string>
#include <vector>

#include "arena/core/geometry.hpp"

namespace arena {

/// Voxels on a regular lattice of edge `resolution` metres. Voxel index (i, j, k) is the closed cube
/// [i r, (i+1) r] x [j r, (j+1) r] x [k r, (k+1) r], the convention of Octomap keys (key - 32768).
/// Coarser Octomap leaves are expanded into voxels of the finest resolution.
struct VoxelMap {
  double resolution = 1.0;
  std::vector<Index3> occupied;
  std::vector<Index3> known_free;  ///< empty for maps that store no free space (LiDAR scans like map_test_3)
  std::string source;              ///< file the map was read from, for messages and results

  /// Axis-aligned extent of the occupied voxels (cube boundaries). Throws InvalidInput when empty.
  Box3 occupiedExtent() const;
  Vec3 voxelCenter(const Index3& index) const { return (index.cast<double>().array() + 0.5) * resolution; }
};

}  // namespace arena
