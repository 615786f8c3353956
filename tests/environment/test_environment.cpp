// The planning environment: settings validation, exact point and segment checks, zones, and map_test_3.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "arena/core/error.hpp"
#include "arena/environment/environment.hpp"
#include "arena/environment/octomap_io.hpp"
#include "brute_force.hpp"

namespace arena {
namespace {

EnvironmentSettings smallSettings() {
  EnvironmentSettings s;
  s.bounds = Box3{Vec3(-4, -4, -4), Vec3(4, 4, 4)};
  s.robot_radius = 0.6;
  s.field_resolution = 0.5;
  s.field_max_distance = 2.0;
  return s;
}

std::string constructionError(const VoxelMap& map, const EnvironmentSettings& s, std::vector<OrientedBox> zones = {}) {
  try {
    Environment env(map, s, std::move(zones));
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "no exception";
}

TEST(Environment, SettingsValidationNamesTheField) {
  const VoxelMap map = testing::randomMap(1, 0.5, -8, 8, 10);
  EnvironmentSettings s = smallSettings();
  EXPECT_EQ(constructionError(map, s), "no exception");
  s.robot_radius = -1;
  EXPECT_EQ(constructionError(map, s), "robot_radius = -1: must be positive");
  s = smallSettings();
  s.field_resolution = 0;
  EXPECT_EQ(constructionError(map, s), "field_resolution = 0: must be positive");
  s.field_resolution = 0.3;
  EXPECT_EQ(constructionError(map, s),
            "field_resolution = 0.29999999999999999: must be the map resolution 0.5 divided by an integer from 1 to "
            "1024");
  s = smallSettings();
  s.field_max_distance = -2;
  EXPECT_EQ(constructionError(map, s), "field_max_distance = -2: must be positive");
  s = smallSettings();
  s.bounds.max.z() = -4;
  EXPECT_EQ(constructionError(map, s), "bounds = [(-4, -4, -4), (4, 4, -4)]: must be finite with min < max on every axis");
  s = smallSettings();
  s.bounds.min.x() = -INFINITY;
  EXPECT_NE(constructionError(map, s).find("bounds = [(-inf"), std::string::npos);
  s = smallSettings();
  OrientedBox bad;
  bad.label = "wire";
  bad.half_extents = Vec3(1, -1, 1);
  EXPECT_EQ(constructionError(map, s, {OrientedBox{}, bad}),
            "zones[1] ('wire').half_extents = (1, -1, 1): must be finite and positive");
  VoxelMap zero = map;
  zero.resolution = 0.0;
  EXPECT_EQ(constructionError(zero, s), "map 'random' resolution = 0: must be positive");
}

TEST(Environment, PointFreeIsExact) {
  VoxelMap map;
  map.resolution = 1.0;
  map.occupied.emplace_back(0, 0, 0);  // the cube [0, 1]^3
  EnvironmentSettings s = smallSettings();
  s.field_resolution = 1.0;
  const Environment env(map, s);
  EXPECT_TRUE(env.pointFree(Vec3(1.6, 0.5, 0.5)));           // 0.6 from the face: touching is free
  EXPECT_FALSE(env.pointFree(Vec3(1.59, 0.5, 0.5)));
  EXPECT_FALSE(env.pointFree(Vec3(0.5, 0.5, 0.5)));
  EXPECT_TRUE(env.pointFree(Vec3(1.5, 1.5, 1.5)));           // sqrt(0.75) = 0.866 from the corner
  EXPECT_FALSE(env.pointFree(Vec3(1.3, 1.3, 1.3)));          // sqrt(0.27) = 0.52
  EXPECT_FALSE(env.pointFree(Vec3(4.1, 3.0, 3.0)));          // outside the bounds
  EXPECT_TRUE(env.pointFree(Vec3(4.0, 4.0, 4.0)));           // on them
  EXPECT_DOUBLE_EQ(env.exactClearance(Vec3(3, 0.5, 0.5), 5.0), 2.0);
}

TEST(Environment, SegmentFreeAgreesWithADenseCheck) {
  const VoxelMap map = testing::randomMap(77, 0.5, -8, 8, 30);
  const EnvironmentSettings s = smallSettings();
  const Environment env(map, s);
  const double radius = s.robot_radius;
  const double spacing = 2e-3;
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> coord(-4.0, 4.0);
  std::uniform_real_distribution<double> length(0.0, 3.0);
  int free_segments = 0;
  int blocked_segments = 0;
  for (int n = 0; n < 300; ++n) {
    const Vec3 a(coord(rng), coord(rng), coord(rng));
    Vec3 b = a + length(rng) * Vec3(coord(rng), coord(rng), coord(rng)).normalized();
    b = b.cwiseMax(s.bounds.min).cwiseMin(s.bounds.max);
    // Dense check: exact clearance every 2 mm. Between samples the clearance drops by at most spacing / 2.
    const int samples = static_cast<int>(std::ceil((b - a).norm() / spacing)) + 1;
    double min_clearance = INFINITY;
    for (int i = 0; i < samples; ++i) {
      const Vec3 p = a + (b - a) * (samples > 1 ? static_cast<double>(i) / (samples - 1) : 0.0);
      min_clearance = std::min(min_clearance, env.exactClearance(p, radius + 1.0));
    }
    const bool result = env.segmentFree(a, b);
    if (min_clearance < radius) {
      EXPECT_FALSE(result) << "segment " << a.transpose() << " -> " << b.transpose() << " min clearance "
                           << min_clearance;
      ++blocked_segments;
    } else if (min_clearance >= radius + 1e-4 + spacing / 2 + 1e-9) {
      EXPECT_TRUE(result) << "segment " << a.transpose() << " -> " << b.transpose() << " min clearance "
                          << min_clearance;
      ++free_segments;
    }
  }
  EXPECT_GT(free_segments, 30);
  EXPECT_GT(blocked_segments, 30);
  // Grazing by less than the tolerance: a wall 0.6 m + 5e-5 away counts as a collision, 0.6 m + 1e-3 does not.
  VoxelMap wall;
  wall.resolution = 0.5;
  for (int j = -8; j < 8; ++j)
    for (int k = -8; k < 8; ++k) wall.occupied.emplace_back(0, j, k);  // the slab x in [0, 0.5]
  const Environment walled(wall, s);
  EXPECT_FALSE(walled.segmentFree(Vec3(1.1 + 5e-5, -3, -3), Vec3(1.1 + 5e-5, 3, 3)));
  EXPECT_TRUE(walled.segmentFree(Vec3(1.1 + 1e-3, -3, -3), Vec3(1.1 + 1e-3, 3, 3)));
  EXPECT_FALSE(walled.segmentFree(Vec3(2, 0, 0), Vec3(-2, 0, 0)));  // through it
  EXPECT_FALSE(walled.segmentFree(Vec3(2, 0, 0), Vec3(5, 0, 0)));   // leaves the bounds
  EXPECT_TRUE(walled.segmentFree(Vec3(2, 1, 1), Vec3(2, 1, 1)));    // a point
  // Grazing for long: 2e-4 above the tolerance for 8.5 m (sphere tracing alone would take 40,000 steps; the
  // exact checks of the next lookahead take a few), and a shallow approach that dips 1 mm into the radius only
  // at its far end, past several of those checks.
  EXPECT_TRUE(walled.segmentFree(Vec3(1.1 + 3e-4, -3, -3), Vec3(1.1 + 3e-4, 3, 3)));
  EXPECT_FALSE(walled.segmentFree(Vec3(1.1 + 1e-3, -3, -3), Vec3(1.1 - 1e-3, 3, 3)));
  EXPECT_TRUE(walled.segmentFree(Vec3(1.1 + 1e-3, -3, -3), Vec3(1.1 + 2e-4, 3, 3)));
}

TEST(Environment, FieldLowerBoundNeverExceedsTheExactClearance) {
  const VoxelMap map = testing::randomMap(5150, 0.5, -8, 8, 30);
  EnvironmentSettings s = smallSettings();
  s.field_resolution = 0.25;
  const Environment env(map, s);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> coord(-6.0, 6.0);  // beyond the bounds, inside the grown region
  for (int n = 0; n < 5000; ++n) {
    const Vec3 p(coord(rng), coord(rng), coord(rng));
    ASSERT_LE(env.field().lowerBound(p), env.exactClearance(p, 10.0) + 1e-9) << p.transpose();
  }
}

TEST(Environment, NearestZone) {
  VoxelMap map;
  map.resolution = 1.0;
  map.occupied.emplace_back(3, 3, 3);
  const EnvironmentSettings s = smallSettings();
  const Environment none(map, s);
  int index = 7;
  EXPECT_EQ(none.nearestZoneDistance(Vec3::Zero(), &index), INFINITY);
  EXPECT_EQ(index, -1);
  OrientedBox a;
  a.label = "a";
  a.center = Vec3(-2, 0, 0);
  a.half_extents = Vec3(0.5, 0.5, 0.5);
  OrientedBox b = a;
  b.label = "b";
  b.center = Vec3(2, 0, 0);
  const Environment env(map, s, {a, b});
  EXPECT_DOUBLE_EQ(env.nearestZoneDistance(Vec3(1, 0, 0), &index), 0.5);
  EXPECT_EQ(index, 1);
  EXPECT_DOUBLE_EQ(env.nearestZoneDistance(Vec3(-2, 0.2, 0), &index), -0.3);
  EXPECT_EQ(index, 0);
  EXPECT_DOUBLE_EQ(env.nearestZoneDistance(Vec3(0, 0, 0)), 1.5);
}

TEST(Environment, MapTest3) {
  const VoxelMap map = loadOctomap(std::string(ARENA_TEST_DATA_DIR) + "/map_test_3.bt");
  EnvironmentSettings s;
  s.bounds = map.occupiedExtent();
  s.field_resolution = 1.0;
  s.robot_radius = 0.5;
  const Environment env(map, s);
  EXPECT_EQ(env.occupancy().occupiedCount(), 21344u);
  // The authors' query (tests/data/README.md) is collision-free.
  const Vec3 start(95.367, 15.637, 6.376);
  const Vec3 goal(59.367, -26.573, 44.997);
  EXPECT_TRUE(env.pointFree(start));
  EXPECT_TRUE(env.pointFree(goal));
  EXPECT_GT(env.field().distance(start), 0.5);
  // Every voxel centre is in collision, and the field is negative or zero there.
  for (std::size_t i = 0; i < map.occupied.size(); i += 97) {
    const Vec3 c = map.voxelCenter(map.occupied[i]);
    EXPECT_FALSE(env.pointFree(c));
    EXPECT_LE(env.field().distance(c), 0.0);
  }
  // Straight down from the start hits the ground.
  EXPECT_FALSE(env.segmentFree(start, Vec3(start.x(), start.y(), -1.5)));
}

}  // namespace
}  // namespace arena
