#pragma once
/// @file Reading and writing Octomap files. The only place in arena that sees Octomap types.

#include <string>

#include "arena/environment/voxel_map.hpp"

namespace arena {

/// Loads an Octomap binary (.bt) or full (.ot) OcTree file. Occupied leaves (by the tree's occupancy
/// threshold) become `occupied`, free leaves `known_free`. Throws InvalidInput naming the file when it is
/// missing, truncated, not an Octomap, not an OcTree, or holds no occupied voxel.
VoxelMap loadOctomap(const std::string& path);

/// The most finest-resolution voxels a map may expand to, occupied and known free counted apart: 2^25, 400 MB of
/// indices (a coarse leaf of a few bytes stands for span^3 voxels).
inline constexpr double kMaxOctomapVoxels = 33554432.0;

/// The same from the bytes of such a file; `source_name` names it in the errors and in the map's `source`. A map
/// whose occupied or free leaves expand to more than `max_voxels` voxels is refused.
VoxelMap parseOctomap(const std::string& bytes, const std::string& source_name,
                      double max_voxels = kMaxOctomapVoxels);

/// Writes `map` as a binary Octomap (.bt) at its resolution. Throws InvalidInput if the file cannot be written.
void saveOctomap(const VoxelMap& map, const std::string& path);

}  // namespace arena
