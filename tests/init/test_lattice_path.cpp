// The lattice candidate (latticePath): A* against a brute-force Dijkstra on the same certified lattice, the
// certificate against exact clearances, its limits (a narrow passage, an enclosed goal, the expansion cap), bad
// settings, and its place in planRopePath on synthetic worlds and on map_test_3.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <queue>
#include <string>
#include <vector>

#include "arena/core/error.hpp"
#include "arena/environment/environment.hpp"
#include "arena/environment/octomap_io.hpp"
#include "arena/init/lattice_path.hpp"
#include "arena/init/rrt_rope.hpp"
#include "support/other_process.hpp"
#include "support/voxel_world.hpp"

namespace arena {
namespace {

/// 40 x 40 x 20 m, 1 m voxels, field every 1 m: a wall x in [20, 21] over the whole width, z from 0 to `height`,
/// with a square hole of `hole` voxels (centred on y = 20, z = 5) when hole > 0.
std::shared_ptr<const Environment> wallWorld(int height, int hole = 0) {
  std::vector<Index3> occupied;
  for (int y = 0; y < 40; ++y)
    for (int z = 0; z < height; ++z) {
      const bool in_hole = hole > 0 && y >= 20 - hole / 2 && y < 20 - hole / 2 + hole && z >= 5 - hole / 2 &&
                           z < 5 - hole / 2 + hole;
      if (!in_hole) occupied.emplace_back(20, y, z);
    }
  return test::voxelWorld({Vec3(0, 0, 0), Vec3(40, 40, 20)}, std::move(occupied), 1.0);
}

double lengthOf(const std::vector<Vec3>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

/// Dijkstra over every node of the stride-1 lattice of `env` (field resolution h, nodes at the bounds' integer
/// multiples of h), with latticePath's rules written out again: usable nodes d >= r + margin, edges
/// d(a) + d(b) - L >= 2 (r + margin), the ends joined to the usable nodes within two steps of their nearest node
/// that they see. The length of the shortest such path, or infinity.
double dijkstraLength(const Environment& env, const Vec3& start, const Vec3& goal) {
  const DistanceField& field = env.field();
  const double h = field.resolution();
  const Vec3 origin = field.region().min;
  Index3 first, count;
  for (int k = 0; k < 3; ++k) {
    first[k] = static_cast<int>(std::ceil((env.bounds().min[k] - origin[k]) / h - 1e-9));
    count[k] = static_cast<int>(std::floor((env.bounds().max[k] - origin[k]) / h + 1e-9)) - first[k] + 1;
  }
  const double margin = 3e-4, r = env.robotRadius();
  const auto d = [&](const Index3& u) { return static_cast<double>(field.node(first.x() + u.x(), first.y() + u.y(), first.z() + u.z())); };
  const auto position = [&](const Index3& u) -> Vec3 { return origin + h * (first + u).cast<double>(); };
  const auto inside = [&](const Index3& u) { return (u.array() >= 0).all() && (u.array() < count.array()).all(); };
  const auto index = [&](const Index3& u) { return (static_cast<std::size_t>(u.z()) * count.y() + u.y()) * count.x() + u.x(); };
  const std::size_t n = static_cast<std::size_t>(count.prod());
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<double> to_goal(n, -1.0);
  const auto near = [&](const Vec3& p) {
    Index3 c;
    for (int k = 0; k < 3; ++k) c[k] = std::clamp(static_cast<int>(std::lround((p[k] - origin[k]) / h)) - first[k], 0, count[k] - 1);
    return c;
  };
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  for (int pass = 0; pass < 2; ++pass) {
    const Vec3& p = pass == 0 ? goal : start;
    const Index3 c = near(p);
    for (int z = -2; z <= 2; ++z)
      for (int y = -2; y <= 2; ++y)
        for (int x = -2; x <= 2; ++x) {
          const Index3 u = c + Index3(x, y, z);
          if (!inside(u) || d(u) < r + margin) continue;
          const Vec3 q = position(u);
          if (pass == 0 && env.segmentFree(q, p)) to_goal[index(u)] = (q - p).norm();
          if (pass == 1 && env.segmentFree(p, q) && (q - p).norm() < dist[index(u)]) {
            dist[index(u)] = (q - p).norm();
            open.push({dist[index(u)], index(u)});
          }
        }
  }
  double best = std::numeric_limits<double>::infinity();
  while (!open.empty()) {
    const auto [g, i] = open.top();
    open.pop();
    if (g > dist[i]) continue;
    if (to_goal[i] >= 0) best = std::min(best, g + to_goal[i]);
    const Index3 u(static_cast<int>(i % count.x()), static_cast<int>((i / count.x()) % count.y()),
                   static_cast<int>(i / (static_cast<std::size_t>(count.x()) * count.y())));
    for (int z = -1; z <= 1; ++z)
      for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x) {
          const Index3 v = u + Index3(x, y, z);
          if ((x == 0 && y == 0 && z == 0) || !inside(v) || d(v) < r + margin) continue;
          const double length = h * std::sqrt(static_cast<double>(x * x + y * y + z * z));
          if (d(u) + d(v) - length < 2.0 * (r + margin)) continue;
          if (g + length < dist[index(v)]) {
            dist[index(v)] = g + length;
            open.push({g + length, index(v)});
          }
        }
  }
  return best;
}

TEST(LatticePath, AStarMatchesDijkstraOnTheSameLattice) {
  // On and off the lattice's nodes: the heuristic is a lower bound, so A* is exact on the graph.
  const auto env = wallWorld(14);
  for (const auto& [start, goal] : {std::pair<Vec3, Vec3>{Vec3(10, 20, 5), Vec3(30, 20, 5)},
                                    std::pair<Vec3, Vec3>{Vec3(5, 3, 2), Vec3(36, 31, 9)},
                                    std::pair<Vec3, Vec3>{Vec3(19, 10, 3), Vec3(22, 30, 12)},
                                    std::pair<Vec3, Vec3>{Vec3(10.3, 20.6, 5.2), Vec3(29.4, 19.1, 4.7)},
                                    std::pair<Vec3, Vec3>{Vec3(30.5, 2.5, 1.5), Vec3(4.4, 38.2, 17.6)}}) {
    ASSERT_FALSE(env->segmentFree(start, goal));
    const LatticePath path = latticePath(*env, start, goal, 1.0);
    ASSERT_FALSE(path.points.empty()) << toString(start);
    EXPECT_EQ(path.spacing, 1.0);
    EXPECT_EQ(path.points.front(), start);
    EXPECT_EQ(path.points.back(), goal);
    EXPECT_NEAR(lengthOf(path.points), dijkstraLength(*env, start, goal), 1e-9) << toString(start);
    EXPECT_GT(path.expansions, 0);
    EXPECT_FALSE(path.expansion_limit_reached);
  }
}

TEST(LatticePath, EveryEdgeKeepsTheRobotRadiusByExactClearance) {
  // Over the wall (its top at z = 14, robot radius 0.5): the path climbs to z >= 14.5 and every point of every
  // edge keeps r from the voxels, measured by the exact segment distance, at spacings 1, 2 and 3 m.
  const auto env = wallWorld(14);
  const Vec3 start(10.2, 19.7, 5.1), goal(29.6, 20.4, 4.8);  // off the lattice
  for (double spacing : {1.0, 2.0, 3.0}) {
    const LatticePath path = latticePath(*env, start, goal, spacing);
    ASSERT_GE(path.points.size(), 3u) << spacing;
    EXPECT_EQ(path.spacing, spacing);
    double top = 0.0;
    for (std::size_t i = 1; i < path.points.size(); ++i) {
      EXPECT_GE(env->exactSegmentClearance(path.points[i - 1], path.points[i], 10.0), env->robotRadius())
          << "edge " << i << " at spacing " << spacing;
      EXPECT_TRUE(env->segmentFree(path.points[i - 1], path.points[i]));
      top = std::max(top, path.points[i].z());
    }
    EXPECT_GE(top, 14.5) << spacing;
    // Longer than the straight line, within 30 % of the way over the wall's top (27.3 m): a coarse lattice path
    // with its clearance margins, not a taut rope (and far shorter than around the wall's ends).
    const Vec3 top_point(20.5, 20, 14.5);
    EXPECT_GT(lengthOf(path.points), (goal - start).norm());
    EXPECT_LT(lengthOf(path.points), 1.3 * ((top_point - start).norm() + (goal - top_point).norm())) << spacing;
    // Steps in one direction are merged: no vertex lies on the segment joining its neighbours.
    for (std::size_t i = 2; i + 1 < path.points.size(); ++i) {
      const Vec3 a = path.points[i] - path.points[i - 1], b = path.points[i + 1] - path.points[i];
      EXPECT_GT(a.cross(b).norm(), 1e-9 * a.norm() * b.norm()) << "vertex " << i << " at spacing " << spacing;
    }
  }
}

TEST(LatticePath, SpacingIsRoundedToAMultipleOfTheFieldResolution) {
  const auto env = wallWorld(14);
  EXPECT_EQ(latticePath(*env, Vec3(10, 20, 5), Vec3(30, 20, 5), 1.4).spacing, 1.0);
  EXPECT_EQ(latticePath(*env, Vec3(10, 20, 5), Vec3(30, 20, 5), 2.6).spacing, 3.0);
  EXPECT_EQ(latticePath(*env, Vec3(10, 20, 5), Vec3(30, 20, 5), 0.2).spacing, 1.0);  // at least one node step
}

TEST(LatticePath, GivesTheSamePathInAnotherProcess) {
  // Many shortest paths of equal length cross the wall: which one A* returns depends on its tie-breaking only.
  const auto env = wallWorld(14);
  const LatticePath a = latticePath(*env, Vec3(10.2, 19.7, 5.1), Vec3(29.6, 20.4, 4.8), 2.0);
  ASSERT_GT(a.points.size(), 2u);
  const std::string here = test::exactly(a.points) + "expansions " + std::to_string(a.expansions) + "\n";
  if (test::reportToParent(here)) return;
  EXPECT_EQ(test::sameTestInAnotherProcess(), here);
}

TEST(LatticePath, ANarrowHoleIsLeftToRrtConnect) {
  // A wall up to the bounds' top with a 4 m hole (y in [18, 22], z in [3, 7]): the 1 m lattice certifies a way
  // through its centre, the 3 m one has none (its only nodes in the wall, at x = 21, keep at most 1 m from it,
  // too little for a 3 m edge). planRopePath then keeps RRT-Connect's rope.
  const auto env = wallWorld(20, 4);
  const Vec3 start(10, 20, 12), goal(30, 20, 12);  // above the hole: the straight segment hits the wall
  ASSERT_FALSE(env->segmentFree(start, goal));
  const LatticePath fine = latticePath(*env, start, goal, 1.0);
  ASSERT_FALSE(fine.points.empty());
  for (std::size_t i = 1; i < fine.points.size(); ++i) EXPECT_TRUE(env->segmentFree(fine.points[i - 1], fine.points[i]));
  const LatticePath coarse = latticePath(*env, start, goal, 3.0);
  EXPECT_TRUE(coarse.points.empty());
  EXPECT_FALSE(coarse.expansion_limit_reached);
  EXPECT_GT(coarse.expansions, 100);  // it flooded its side of the wall

  RopeSettings settings;
  settings.lattice_spacing = 3.0;
  settings.time_limit_s = 10.0;
  const RopePath rope = planRopePath(*env, start, goal, settings);
  ASSERT_EQ(rope.status, SeedStatus::ok) << rope.reason;
  EXPECT_EQ(rope.source, SeedSource::rrt_connect);
  EXPECT_EQ(rope.lattice_length, 0.0);
  EXPECT_EQ(rope.lattice_expansions, coarse.expansions);
  EXPECT_EQ(rope.ropes, 2);  // the RRT-Connect candidates only
  settings.lattice_spacing = 1.0;
  const RopePath with_lattice = planRopePath(*env, start, goal, settings);
  ASSERT_EQ(with_lattice.status, SeedStatus::ok) << with_lattice.reason;
  EXPECT_GT(with_lattice.lattice_length, 0.0);
  EXPECT_EQ(with_lattice.ropes, 3);
  EXPECT_LE(with_lattice.length, with_lattice.lattice_length);
}

TEST(LatticePath, AnEnclosedGoalOrTheExpansionCapGiveNoPath) {
  // The goal inside a closed shell (a 7 m cube of 1 m thick walls).
  std::vector<Index3> shell;
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j)
      for (int k = -3; k <= 3; ++k)
        if (std::max({std::abs(i), std::abs(j), std::abs(k)}) == 3) shell.emplace_back(20 + i, 20 + j, 10 + k);
  const auto env = test::voxelWorld({Vec3(0, 0, 0), Vec3(40, 40, 20)}, std::move(shell), 1.0);
  const LatticePath enclosed = latticePath(*env, Vec3(5, 5, 5), Vec3(20.5, 20.5, 10.5), 2.0);
  EXPECT_TRUE(enclosed.points.empty());
  EXPECT_FALSE(enclosed.expansion_limit_reached);
  const LatticePath capped = latticePath(*env, Vec3(5, 5, 5), Vec3(35, 35, 15), 2.0, 3);
  EXPECT_TRUE(capped.points.empty());
  EXPECT_TRUE(capped.expansion_limit_reached);
  EXPECT_EQ(capped.expansions, 3);
  EXPECT_FALSE(latticePath(*env, Vec3(5, 5, 5), Vec3(35, 35, 15), 2.0).points.empty());

  RopeSettings settings;
  settings.time_limit_s = 0.3;
  const RopePath rope = planRopePath(*env, Vec3(5, 5, 5), Vec3(20.5, 20.5, 10.5), settings);
  EXPECT_EQ(rope.status, SeedStatus::no_path);
  EXPECT_GT(rope.lattice_expansions, 0);
  EXPECT_NE(rope.reason.find("nor did the lattice search"), std::string::npos) << rope.reason;
}

TEST(LatticePath, RejectsBadSettingsNamingThem) {
  const auto env = wallWorld(14);
  const auto message = [&](double spacing, int expansions) {
    try {
      latticePath(*env, Vec3(10, 20, 5), Vec3(30, 20, 5), spacing, expansions);
    } catch (const InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_NE(message(0.0, 10).find("lattice_spacing"), std::string::npos);
  EXPECT_NE(message(-1.0, 10).find("lattice_spacing"), std::string::npos);
  EXPECT_NE(message(std::nan(""), 10).find("lattice_spacing"), std::string::npos);
  EXPECT_NE(message(1.0, 0).find("lattice_max_expansions"), std::string::npos);
  RopeSettings settings;
  settings.lattice_spacing = -0.5;
  try {
    planRopePath(*env, Vec3(10, 20, 5), Vec3(30, 20, 5), settings);
    ADD_FAILURE() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("rope.lattice_spacing"), std::string::npos) << e.what();
  }
}

TEST(LatticePath, OnTheRealMapTheKeptRopeIsTheShortestOfAllRopedAndTheOthersFollow) {
  const VoxelMap map = loadOctomap(std::string(ARENA_TEST_DATA_DIR) + "/map_test_3.bt");
  EnvironmentSettings es;
  es.bounds = map.occupiedExtent().expanded(5.0);
  es.bounds.min.z() = 0.5;
  es.field_resolution = 1.0;
  const Environment env(map, es);
  const Vec3 start(95.367, 15.637, 6.376), goal(59.367, -26.573, 44.997);  // the authors' query
  RopeSettings settings;
  settings.time_limit_s = 10.0;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    settings.seed = seed;
    const RopePath path = planRopePath(env, start, goal, settings);
    ASSERT_EQ(path.status, SeedStatus::ok) << path.reason;
    EXPECT_GT(path.lattice_length, 0.0);
    EXPECT_GT(path.lattice_expansions, 0);
    EXPECT_EQ(path.ropes, 3);  // the lattice's and two RRT-Connect runs'
    ASSERT_EQ(path.other_ropes.size(), 2u);
    EXPECT_LE(path.length, path.lattice_length);
    if (path.source == SeedSource::lattice) {
      EXPECT_EQ(path.length, path.lattice_length);
      EXPECT_EQ(path.best_attempt, -1);
    } else {
      EXPECT_EQ(path.source, SeedSource::rrt_connect);
      EXPECT_GE(path.best_attempt, 0);
    }
    double previous = path.length;
    for (const auto& other : path.other_ropes) {
      EXPECT_GE(lengthOf(other), previous);
      previous = lengthOf(other);
      EXPECT_EQ(other.front(), start);
      EXPECT_EQ(other.back(), goal);
      for (std::size_t i = 1; i < other.size(); ++i) EXPECT_TRUE(env.segmentFree(other[i - 1], other[i]));
    }
    for (std::size_t i = 1; i < path.roped_path.size(); ++i)
      EXPECT_TRUE(env.segmentFree(path.roped_path[i - 1], path.roped_path[i]));
  }
}

}  // namespace
}  // namespace arena
