// libFuzzer harness: a scenario (YAML, include/arena/io/scenario_io.hpp) as `arena plan` reads one, then its
// environment (the map, the occupancy grid, the distance field, the zones) and its planning problem. The map is
// a small Octomap of this harness (map.bt beside the scenario; fuzz_octomap covers map files), and a scenario
// whose grid would exceed kMaxNodes nodes is read and checked but not built: the optimisation is not run.

#include <algorithm>
#include <cmath>

#include "arena/environment/octomap_io.hpp"
#include "arena/io/scenario_io.hpp"
#include "fuzz_support.hpp"

namespace {

constexpr double kMaxNodes = 5e4;  // tens of milliseconds of grid and field under the sanitizers

/// A 1 x 1 x 3 m pillar of 0.5 m voxels on [0, 1] x [0, 1] x [0, 3].
std::string writeMap() {
  arena::VoxelMap map;
  map.resolution = 0.5;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 6; ++k) map.occupied.emplace_back(i, j, k);
  const std::string path = (arena::fuzz::scratch() / "map.bt").string();
  arena::saveOctomap(map, path);
  return path;
}

/// Nodes of a grid of `cell` metres over `region`, or -1 when the region or the cell is not a valid one (the
/// library refuses those itself, before building anything).
double nodes(const arena::Box3& region, double cell) {
  if (!region.valid() || !region.size().allFinite() || !(cell > 0.0) || !std::isfinite(cell)) return -1.0;
  double count = 1.0;
  for (int a = 0; a < 3; ++a) count *= region.size()[a] / cell + 1.0;
  return count;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string map_file = writeMap();
  static const std::string scenario_file = (arena::fuzz::scratch() / "scenario.yaml").string();
  std::string text;
  if (!arena::fuzz::input(data, size, 1 << 16, text)) return -1;
  arena::fuzz::expectInvalidInputOnly([&] {
    const arena::Scenario scenario = arena::parseScenario(text, scenario_file);
    if (scenario.map_file != map_file) return;
    constexpr double kVoxel = 0.5;
    const double resolution =
        scenario.field_resolution > 0 ? scenario.field_resolution : arena::defaultFieldResolution(kVoxel);
    const double reach = scenario.field_max_distance < 0 ? scenario.objectives.sdf_radius_max + 1.0
                                                         : scenario.field_max_distance;
    const arena::Box3 bounds = scenario.bounds ? *scenario.bounds : arena::Box3{{0, 0, 0}, {1, 1, 3}};
    const arena::Box3 region = bounds.expanded(std::max(reach, scenario.robot_radius));
    if (nodes(region, resolution) > kMaxNodes || nodes(region, kVoxel) > kMaxNodes) return;
    const arena::LoadedEnvironment loaded = arena::buildEnvironment(scenario, 1);
    arena::planningProblem(scenario, loaded.environment);
  });
  return 0;
}
