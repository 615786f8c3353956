// The planning environment: settings validation, exact point and segment checks, zones, and map_test_3.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "arena/core/error.hpp"
#include "arena/environment/environment.hpp"
#include "arena/environment/octomap_io.hpp"
#include "support/brute_force.hpp"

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
            "field_resolution = 0.3: must be the map resolution 0.5 divided by an integer from 1 to "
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

TEST(Environment, MayConnectProvesASealedGoalUnreachable) {
  // A hollow cube of 1 m voxels, [8, 13]^3 with walls one voxel thick, in a 20 m world (radius 0.3, field
  // 0.5 m): its inside [9, 12]^3 is free, sealed from the outside.
  EnvironmentSettings s;
  s.bounds = {Vec3(0, 0, 0), Vec3(20, 20, 20)};
  s.robot_radius = 0.3;
  s.field_resolution = 0.5;
  s.field_max_distance = 2.0;
  const auto shell = [](bool with_hole, int hole_width) {
    VoxelMap map;
    for (int x = 8; x <= 12; ++x)
      for (int y = 8; y <= 12; ++y)
        for (int z = 8; z <= 12; ++z) {
          const bool wall = x == 8 || x == 12 || y == 8 || y == 12 || z == 8 || z == 12;
          // A square hole in the wall x = 12, hole_width voxels wide, centred on y = z = 10.5.
          const bool hole = with_hole && x == 12 && std::abs(y - 10) <= (hole_width - 1) / 2 &&
                            std::abs(z - 10) <= (hole_width - 1) / 2;
          if (wall && !hole) map.occupied.push_back(Index3(x, y, z));
        }
    return map;
  };
  const Vec3 outside(2, 2, 2), inside(10.5, 10.5, 10.5), inside_too(9.5, 11.5, 9.5);
  const Environment sealed(shell(false, 0), s);
  EXPECT_FALSE(sealed.mayConnect(outside, inside));
  EXPECT_FALSE(sealed.mayConnect(inside, outside));
  EXPECT_TRUE(sealed.mayConnect(inside, inside_too));
  EXPECT_TRUE(sealed.mayConnect(outside, Vec3(18, 18, 2)));
  // A hole of 3 voxels (3 m): a path of radius 0.3 passes, and the flood finds it.
  const Environment open(shell(true, 3), s);
  ASSERT_TRUE(open.segmentFree(Vec3(10.5, 10.5, 10.5), Vec3(16, 10.5, 10.5)));
  EXPECT_TRUE(open.mayConnect(outside, inside));
  // The bounds count: a goal in a pocket that only a path leaving the bounds could reach.
  EnvironmentSettings low = s;
  low.bounds = {Vec3(0, 0, 0), Vec3(20, 20, 10)};  // the box's inside [9, 12] is cut at z = 10
  const Environment capped(shell(false, 0), low);
  EXPECT_FALSE(capped.mayConnect(outside, Vec3(10.5, 10.5, 9.5)));
}

TEST(Environment, MayConnectNeverDeniesAFreeSegment) {
  // Soundness on random maps: two points joined by a free straight segment are never called disconnected.
  const VoxelMap map = testing::randomMap(31, 0.5, -8, 8, 60);
  const EnvironmentSettings s = smallSettings();
  const Environment env(map, s);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coord(-4.0, 4.0), length(0.0, 4.0);
  int checked = 0;
  for (int n = 0; n < 2000 && checked < 100; ++n) {
    const Vec3 a(coord(rng), coord(rng), coord(rng));
    const Vec3 b = (a + length(rng) * Vec3(coord(rng), coord(rng), coord(rng)).normalized())
                       .cwiseMax(s.bounds.min)
                       .cwiseMin(s.bounds.max);
    if (!env.segmentFree(a, b)) continue;
    ++checked;
    EXPECT_TRUE(env.mayConnect(a, b)) << a.transpose() << " -> " << b.transpose();
  }
  EXPECT_GT(checked, 50);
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
