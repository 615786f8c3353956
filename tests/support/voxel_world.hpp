// Small synthetic worlds for tests: 1 m voxels, the project's default robot radius and field reach.
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include "arena/environment/environment.hpp"

namespace arena::test {

/// The 1 m voxels `occupied` inside `bounds`, robot radius 0.5 m, the distance field at `field_resolution` up to
/// 6 m.
inline std::shared_ptr<const Environment> voxelWorld(const Box3& bounds, std::vector<Index3> occupied,
                                                     double field_resolution) {
  VoxelMap map;
  map.resolution = 1.0;
  map.occupied = std::move(occupied);
  EnvironmentSettings s;
  s.bounds = bounds;
  s.robot_radius = 0.5;
  s.field_resolution = field_resolution;
  s.field_max_distance = 6.0;
  return std::make_shared<const Environment>(map, s);
}

}  // namespace arena::test
