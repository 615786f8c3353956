// libFuzzer harness: an Octomap file (.bt or .ot, include/arena/environment/octomap_io.hpp) as a scenario's map is
// read (its leaves expanded to at most 2^18 voxels), then the environment over its occupied extent (occupancy grid,
// distance field) when that grid is small.

#include <algorithm>
#include <cmath>

#include "arena/environment/environment.hpp"
#include "arena/environment/octomap_io.hpp"
#include "arena/io/scenario_io.hpp"
#include "fuzz_support.hpp"

namespace {
constexpr double kMaxNodes = 5e4;  // tens of milliseconds of grid and field under the sanitizers
// The library's bound is 2^25 voxels (kMaxOctomapVoxels): a 60-byte tree with one coarse leaf expands to 2^24,
// seconds under the sanitizers. The examples' maps have at most 142032 voxels.
constexpr double kMaxVoxels = 262144.0;  // 2^18
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes;
  if (!arena::fuzz::input(data, size, 1 << 18, bytes)) return -1;
  arena::fuzz::expectInvalidInputOnly([&] {
    const arena::VoxelMap map = arena::parseOctomap(bytes, "map.bt", kMaxVoxels);
    arena::EnvironmentSettings settings;
    settings.bounds = map.occupiedExtent();
    settings.field_resolution = arena::defaultFieldResolution(map.resolution);
    settings.field_max_distance = 2.0;
    const arena::Box3 region = settings.bounds.expanded(settings.field_max_distance);
    double count = 1.0;
    for (int a = 0; a < 3; ++a) count *= region.size()[a] / std::min(settings.field_resolution, map.resolution) + 1.0;
    if (!(count <= kMaxNodes)) return;
    const arena::Environment environment(map, settings);
    environment.pointFree(settings.bounds.min);
  });
  return 0;
}
