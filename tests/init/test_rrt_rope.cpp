// RRT-Rope seeding (RRT-Connect from OMPL + the rope shortcut) on map_test_3 and on small synthetic maps.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "arena/core/error.hpp"
#include "arena/environment/environment.hpp"
#include "arena/environment/octomap_io.hpp"
#include "arena/init/rrt_rope.hpp"

#include "support/other_process.hpp"

namespace arena {
namespace {

const Vec3 kStart(95.367, 15.637, 6.376);  // the authors' query on map_test_3
const Vec3 kGoal(59.367, -26.573, 44.997);

double lengthOf(const std::vector<Vec3>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

std::string errorOf(const Environment& env, const Vec3& start, const Vec3& goal, const RopeSettings& settings) {
  try {
    planRopePath(env, start, goal, settings);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "no exception";
}

/// map_test_3 with bounds = occupied extent grown by 5 m, z from 0.5 m (above the ground scan).
class MapTest3 : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const VoxelMap map = loadOctomap(std::string(ARENA_TEST_DATA_DIR) + "/map_test_3.bt");
    EnvironmentSettings settings;
    settings.bounds = map.occupiedExtent().expanded(5.0);
    settings.bounds.min.z() = 0.5;
    settings.robot_radius = 0.5;
    settings.field_resolution = 1.0;
    env_ = std::make_unique<Environment>(map, settings);
    // An occupied voxel centre inside the bounds (the first one of the scan, in file order)
    for (const Index3& v : map.occupied) {
      if (settings.bounds.contains(map.voxelCenter(v))) {
        occupied_ = map.voxelCenter(v);
        break;
      }
    }
  }
  static void TearDownTestSuite() { env_.reset(); }
  static std::unique_ptr<Environment> env_;
  static Vec3 occupied_;
};
std::unique_ptr<Environment> MapTest3::env_;
Vec3 MapTest3::occupied_ = Vec3::Constant(std::nan(""));

TEST_F(MapTest3, AuthorsQueryGivesAFreeRopeWithNodesEveryFiveMetres) {
  const Environment& env = *env_;
  RopeSettings settings;  // δ_rope = 5 m, seed 1
  settings.time_limit_s = 10.0;  // generous: the query is solved in milliseconds, but CI runs under ASan
  ASSERT_FALSE(env.segmentFree(kStart, kGoal)) << "the straight line is blocked by the conductors";

  const RopePath path = planRopePath(env, kStart, kGoal, settings);
  ASSERT_EQ(path.status, SeedStatus::ok) << path.reason;
  EXPECT_TRUE(path.reason.empty());
  ASSERT_GE(path.nodes.size(), 4u);
  EXPECT_EQ(path.nodes.front(), kStart);
  EXPECT_EQ(path.nodes.back(), kGoal);
  for (std::size_t i = 1; i < path.nodes.size(); ++i)
    EXPECT_TRUE(env.segmentFree(path.nodes[i - 1], path.nodes[i])) << "edge " << i - 1 << "-" << i;
  for (std::size_t i = 1; i < path.roped_path.size(); ++i)
    EXPECT_TRUE(env.segmentFree(path.roped_path[i - 1], path.roped_path[i])) << "RRT edge " << i - 1 << "-" << i;

  const double straight = (kGoal - kStart).norm();  // 68.2 m
  EXPECT_NEAR(path.length, lengthOf(path.nodes), 1e-9);
  EXPECT_GT(path.length, straight);
  EXPECT_LT(path.length, 1.03 * straight);
  EXPECT_LE(path.length, lengthOf(path.roped_path) + 1e-9);
  // Nodes every δ: about straight / δ edges, each at most a little over δ
  EXPECT_GE(path.nodes.size(), static_cast<std::size_t>(std::ceil(straight / 5.0)) + 1);
  EXPECT_LE(path.nodes.size(), static_cast<std::size_t>(std::ceil(1.10 * straight / 5.0)) + 3);
  for (std::size_t i = 1; i < path.nodes.size(); ++i) EXPECT_LE((path.nodes[i] - path.nodes[i - 1]).norm(), 5.25);
  EXPECT_GE(path.planning_time_s, path.rrt_time_s + path.rope_time_s - 1e-9);
}

TEST_F(MapTest3, SameSeedGivesIdenticalNodesInAnotherProcessAndAnotherSeedAnotherTree) {
  RopeSettings settings;
  settings.time_limit_s = 10.0;
  settings.lattice_spacing = 0.0;  // RRT-Connect's runs alone (the lattice candidate is the same for any seed)
  const RopePath first = planRopePath(*env_, kStart, kGoal, settings);
  ASSERT_EQ(first.status, SeedStatus::ok) << first.reason;
  EXPECT_EQ(first.attempts, 16);
  // The runs' quick ropes, the kept run, the path it roped and the nodes, exactly: the same in a fresh process.
  const std::string here = "best attempt " + std::to_string(first.best_attempt) + "\nquick lengths\n" +
                           test::exactly(first.quick_lengths) + "roped path\n" + test::exactly(first.roped_path) +
                           "nodes\n" + test::exactly(first.nodes);
  if (test::reportToParent(here)) return;
  EXPECT_EQ(test::sameTestInAnotherProcess(), here);

  settings.seed = 2;
  const RopePath other = planRopePath(*env_, kStart, kGoal, settings);
  ASSERT_EQ(other.status, SeedStatus::ok) << other.reason;
  EXPECT_NE(other.roped_path, first.roped_path);  // the seed reaches OMPL's sampler
}

TEST_F(MapTest3, MoreAttemptsNeverGiveALongerRopeWhenEveryRunIsRoped) {
  // Attempt 0 is the same run whatever the number of attempts, and the shortest rope is kept
  RopeSettings settings;
  settings.time_limit_s = 10.0;
  settings.rope_candidates = 1000;
  settings.lattice_spacing = 0.0;
  for (std::uint64_t seed : {1u, 8u, 12u}) {
    settings.seed = seed;
    settings.rrt_attempts = 1;
    const RopePath single = planRopePath(*env_, kStart, kGoal, settings);
    settings.rrt_attempts = 4;
    const RopePath several = planRopePath(*env_, kStart, kGoal, settings);
    ASSERT_EQ(single.status, SeedStatus::ok) << single.reason;
    ASSERT_EQ(several.status, SeedStatus::ok) << several.reason;
    EXPECT_EQ(single.attempts, 1);
    EXPECT_EQ(several.ropes, 4);
    EXPECT_LE(several.length, single.length + 1e-12) << "seed " << seed;
    if (several.best_attempt == 0) {
      EXPECT_EQ(several.nodes, single.nodes);
    }
  }
}

TEST_F(MapTest3, ScreeningRopesTheRunsWithTheShortestQuickRopes) {
  // 16 runs, 2 roped: the kept run is one of the two with the shortest quick rope; with 1 roped it is the
  // shortest (the earlier on a tie). Every run roped finds a rope at most as long, from the same runs.
  RopeSettings settings;
  settings.time_limit_s = 10.0;
  settings.rrt_attempts = 16;
  settings.lattice_spacing = 0.0;  // the runs' screening alone (test_lattice_path.cpp: with the lattice's rope)
  for (std::uint64_t seed : {1u, 5u}) {
    settings.seed = seed;
    settings.rope_candidates = 2;
    const RopePath two = planRopePath(*env_, kStart, kGoal, settings);
    ASSERT_EQ(two.status, SeedStatus::ok) << two.reason;
    EXPECT_EQ(two.attempts, 16);
    EXPECT_EQ(two.ropes, 2);
    ASSERT_EQ(two.quick_lengths.size(), 16u);
    std::vector<int> order(16);
    for (int k = 0; k < 16; ++k) order[static_cast<std::size_t>(k)] = k;
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return two.quick_lengths[static_cast<std::size_t>(a)] < two.quick_lengths[static_cast<std::size_t>(b)];
    });
    EXPECT_TRUE(two.best_attempt == order[0] || two.best_attempt == order[1]) << two.best_attempt;
    settings.rope_candidates = 1;
    const RopePath one = planRopePath(*env_, kStart, kGoal, settings);
    EXPECT_EQ(one.ropes, 1);
    EXPECT_EQ(one.best_attempt, order[0]);
    EXPECT_EQ(one.quick_lengths, two.quick_lengths);
    settings.rope_candidates = 16;
    const RopePath all = planRopePath(*env_, kStart, kGoal, settings);
    EXPECT_EQ(all.ropes, 16);
    EXPECT_LE(all.length, two.length + 1e-12);
    EXPECT_LE(two.length, one.length + 1e-12);
    // A quick rope is one pass of the full rope's first level: never shorter than the full rope's taut
    // path, within the final resampling (which may push nodes off the corners by up to a few cm).
    EXPECT_GE(two.quick_lengths[static_cast<std::size_t>(two.best_attempt)], two.length - 0.05);
  }
  settings.rope_candidates = 0;
  EXPECT_NE(errorOf(*env_, kStart, kGoal, settings).find("rope.rope_candidates"), std::string::npos);
}

TEST_F(MapTest3, StartOrGoalNotFreeIsInvalidInputNamingIt) {
  RopeSettings settings;
  ASSERT_TRUE(occupied_.allFinite());
  ASSERT_FALSE(env_->pointFree(occupied_));
  const std::string start_message = errorOf(*env_, occupied_, kGoal, settings);
  EXPECT_EQ(start_message.rfind("start = ", 0), 0u) << start_message;
  EXPECT_NE(start_message.find("in collision"), std::string::npos) << start_message;
  EXPECT_EQ(errorOf(*env_, kStart, occupied_, settings).rfind("goal = ", 0), 0u);
  const Vec3 outside(500, 0, 10);
  const std::string message = errorOf(*env_, outside, kGoal, settings);
  EXPECT_NE(message.find("start"), std::string::npos);
  EXPECT_NE(message.find("outside the planning bounds"), std::string::npos);
}

/// A 40 x 40 x 20 m world with a closed shell of voxels (7 m cube, 1 m thick) around (20.5, 20.5, 10.5).
Environment shellWorld() {
  VoxelMap map;
  map.resolution = 1.0;
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j)
      for (int k = -3; k <= 3; ++k)
        if (std::max({std::abs(i), std::abs(j), std::abs(k)}) == 3) map.occupied.emplace_back(20 + i, 20 + j, 10 + k);
  EnvironmentSettings settings;
  settings.bounds = Box3{Vec3(0, 0, 0), Vec3(40, 40, 20)};
  settings.robot_radius = 0.5;
  settings.field_resolution = 1.0;
  return Environment(map, settings);
}

TEST(RrtRope, GoalEnclosedByAShellIsNoPathWithAReason) {
  const Environment env = shellWorld();
  const Vec3 start(5, 5, 5);
  const Vec3 inside(20.5, 20.5, 10.5);
  ASSERT_TRUE(env.pointFree(inside));
  ASSERT_TRUE(env.pointFree(start));
  RopeSettings settings;
  settings.time_limit_s = 0.3;
  const RopePath path = planRopePath(env, start, inside, settings);
  EXPECT_EQ(path.status, SeedStatus::no_path);
  EXPECT_TRUE(path.nodes.empty());
  EXPECT_EQ(path.attempts, 1);  // the first run failing ends the search
  EXPECT_NE(path.reason.find("RRT-Connect found no path within 0.3 s"), std::string::npos) << path.reason;
}

TEST(RrtRope, FreeStraightSegmentSkipsRrtConnect) {
  const Environment env = shellWorld();
  const Vec3 start(2, 2, 2);
  const Vec3 goal(38, 2, 2);  // 36 m along y = 2, far from the shell
  const RopePath path = planRopePath(env, start, goal, RopeSettings{});
  ASSERT_EQ(path.status, SeedStatus::ok) << path.reason;
  EXPECT_EQ(path.roped_path, (std::vector<Vec3>{start, goal}));
  EXPECT_EQ(path.attempts, 0);
  ASSERT_EQ(path.nodes.size(), 9u);  // 36 / 5 = 7.2 -> 8 edges of 4.5 m
  for (std::size_t k = 0; k < path.nodes.size(); ++k)
    EXPECT_LT((path.nodes[k] - Vec3(2.0 + 4.5 * static_cast<double>(k), 2, 2)).norm(), 1e-9);
  EXPECT_NEAR(path.length, 36.0, 1e-9);
}

TEST(RrtRope, AroundTheShellTheRopeIsCloseToTheShortestPath) {
  // Start and goal on either side of the shell (its inflated faces are at 16.5 and 24.5 m); the shortest
  // path around a box-like obstacle in the plane z = 10.5 is at least the path over its edge.
  const Environment env = shellWorld();
  const Vec3 start(10.5, 20.5, 10.5);
  const Vec3 goal(30.5, 20.5, 10.5);
  ASSERT_FALSE(env.segmentFree(start, goal));
  RopeSettings settings;
  settings.time_limit_s = 10.0;
  const RopePath path = planRopePath(env, start, goal, settings);
  ASSERT_EQ(path.status, SeedStatus::ok) << path.reason;
  for (std::size_t i = 1; i < path.nodes.size(); ++i) EXPECT_TRUE(env.segmentFree(path.nodes[i - 1], path.nodes[i]));
  // The shell occupies x, y ∈ [17, 24], z ∈ [7, 14]; the robot (radius 0.5) sees it grown by a 0.5 m ball.
  // The shortest path goes over one edge in a symmetry plane, e.g. z = 10.5: tangent from the start to the
  // circle of radius 0.5 around the edge (17, 24), arc, the face (7 m), arc, tangent to the goal.
  const double r = 0.5;
  const double d = std::hypot(6.5, 3.5);
  const double tangent = std::sqrt(d * d - r * r);
  const double turn = std::atan2(3.5, 6.5) + std::asin(r / d);  // direction of the tangent line
  const double shortest = 2.0 * tangent + 7.0 + 2.0 * r * turn;
  EXPECT_NEAR(shortest, 22.29, 0.01);
  EXPECT_GE(path.length, shortest - 1e-6);
  EXPECT_LE(path.length, 1.03 * shortest);
}

TEST(RrtRope, RejectsBadSettingsNamingThem) {
  const Environment env = shellWorld();
  const Vec3 start(2, 2, 2);
  const Vec3 goal(38, 2, 2);
  RopeSettings settings;
  settings.node_spacing = 0.0;
  EXPECT_NE(errorOf(env, start, goal, settings).find("rope.node_spacing"), std::string::npos);
  settings = RopeSettings{};
  settings.time_limit_s = -1.0;
  EXPECT_NE(errorOf(env, start, goal, settings).find("rope.time_limit_s"), std::string::npos);
  settings = RopeSettings{};
  settings.rrt_range = std::nan("");
  EXPECT_NE(errorOf(env, start, goal, settings).find("rope.rrt_range"), std::string::npos);
  settings = RopeSettings{};
  settings.rrt_attempts = 0;
  EXPECT_NE(errorOf(env, start, goal, settings).find("rope.rrt_attempts"), std::string::npos);
  EXPECT_NE(errorOf(env, start, start, RopeSettings{}).find("goal"), std::string::npos);
  EXPECT_NE(errorOf(env, Vec3(std::nan(""), 0, 0), goal, RopeSettings{}).find("start"), std::string::npos);
}

}  // namespace
}  // namespace arena
