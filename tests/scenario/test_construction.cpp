// The construction site: the same bytes from the CLI in another process, the crane's zones, closed hollow buildings,
// start and goal, bad input.
#include "arena/scenario/construction.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <queue>
#include <set>

#include "arena/core/error.hpp"
#include "arena/environment/octomap_io.hpp"
#include "arena/io/scenario_writer.hpp"

#include "support/scratch.hpp"

namespace {

using arena::Index3;
using arena::OrientedBox;
using arena::Vec3;
using namespace arena::scenario;

std::string tempPath(const std::string& name) {
  return arena::test::scratchPath("construction_" + name);
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// A scenario file without the "# ..." lines it starts with.
std::string withoutHeaderComments(const std::string& text) {
  std::size_t at = 0;
  while (at < text.size() && text[at] == '#') {
    const std::size_t end = text.find('\n', at);
    if (end == std::string::npos) return "";
    at = end + 1;
  }
  return text.substr(at);
}

std::string errorOf(const ConstructionOptions& o) {
  try {
    generateConstruction(o);
  } catch (const arena::InvalidInput& e) {
    return e.what();
  }
  return "";
}

ConstructionOptions coarse(std::uint64_t seed = 1) {
  ConstructionOptions o;
  o.common.seed = seed;
  o.common.resolution = 1.0;
  return o;
}

TEST(Construction, SameSeedGivesTheCliTheSameBytesAndOtherSeedsDiffer) {
  const std::string cli = ARENA_CLI;
  if (cli.empty()) GTEST_SKIP() << "built without the arena CLI";
  const Scene scene = generateConstruction(coarse(4));
  arena::saveOctomap(scene.map(), tempPath("a.bt"));
  const std::string a = slurp(tempPath("a.bt"));
  EXPECT_GT(a.size(), 1000u);
  // The same options given to `arena scenario` in a fresh process: the same map and scenario, byte for byte
  // (the file's header comments, which hold the command, aside).
  const std::string out = tempPath("cli");
  const std::string command =
      "'" + cli + "' scenario construction --seed 4 --resolution 1 --out '" + out + "' 2>/dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  EXPECT_EQ(slurp(out + "/map.bt"), a);
  EXPECT_EQ(withoutHeaderComments(slurp(out + "/scenario.yaml")),
            arena::scenarioToYaml(toScenarioDocument(scene, "map.bt", {})));
  arena::saveOctomap(generateConstruction(coarse(5)).map(), tempPath("c.bt"));
  EXPECT_NE(a, slurp(tempPath("c.bt")));
  for (const char* f : {"a.bt", "c.bt", "cli"}) std::filesystem::remove_all(tempPath(f));
}

TEST(Construction, SiteHoldsTheRequestedObjects) {
  ConstructionOptions o;
  o.common.seed = 2;
  o.buildings = 4;
  o.stacks = 5;
  o.scaffolds = 2;
  const Scene s = generateConstruction(o);
  int buildings = 0, stacks = 0, scaffolds = 0, frames = 0, crane = 0, fences = 0;
  for (const SceneObject& obj : s.objects) {
    buildings += obj.kind == ObjectKind::building;
    stacks += obj.kind == ObjectKind::material;
    scaffolds += obj.kind == ObjectKind::scaffold;
    frames += obj.kind == ObjectKind::frame;
    crane += obj.kind == ObjectKind::crane || obj.kind == ObjectKind::hoist_line;
    fences += obj.kind == ObjectKind::fence;
    EXPECT_FALSE(obj.voxels.empty()) << obj.label;
  }
  EXPECT_EQ(buildings, 4);
  EXPECT_EQ(stacks, 5);
  EXPECT_EQ(scaffolds, 2);
  EXPECT_EQ(frames, 1);
  EXPECT_EQ(crane, 3);
  EXPECT_EQ(fences, 1);
  ASSERT_EQ(s.zones.size(), 3u);
  EXPECT_EQ(s.zones[0].label, "crane-mast");
  EXPECT_EQ(s.zones[1].label, "crane-jib");
  EXPECT_EQ(s.zones[2].label, "crane-hoist");
  // The jib zone sits at the jib's height (35 m) and is about jib + counter-jib long (35 + 13.5 m + margins).
  EXPECT_NEAR(s.zones[1].center.z(), 35.0 + 2.5, 1.5);
  EXPECT_NEAR(2.0 * s.zones[1].half_extents.x(), 35.0 + 13.5 + 2.0 + 2.0, 2.0);
  // Footprints stay inside the fence: every voxel but the ground's and the crane's (whose jib may swing over
  // the fence) lies within [0, 80] x [0, 60] (+ a voxel).
  for (const SceneObject& obj : s.objects) {
    if (obj.kind == ObjectKind::ground || obj.kind == ObjectKind::crane || obj.kind == ObjectKind::hoist_line) continue;
    for (const Index3& v : obj.voxels.sorted()) {
      const Vec3 c = obj.voxels.center(v);
      EXPECT_TRUE(c.x() > -0.5 && c.x() < 80.5 && c.y() > -0.5 && c.y() < 60.5) << obj.label;
    }
  }
}

TEST(Construction, EveryZoneEnclosesItsCraneObject) {
  for (const std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    ConstructionOptions o = coarse(seed);
    o.common.resolution = 0.5;
    const Scene s = generateConstruction(o);
    for (const SceneObject& obj : s.objects) {
      if (obj.kind == ObjectKind::crane || obj.kind == ObjectKind::hoist_line) {
        ASSERT_GE(obj.zone, 0) << obj.label;
      }
      if (obj.zone < 0) continue;
      const OrientedBox& zone = s.zones[static_cast<std::size_t>(obj.zone)];
      const double r = obj.voxels.resolution();
      for (const Index3& v : obj.voxels.sorted()) {
        for (int c = 0; c < 8; ++c) {
          const Vec3 corner = (v.cast<double>() + Vec3(c & 1, (c >> 1) & 1, (c >> 2) & 1)) * r;
          ASSERT_LE(zone.signedDistance(corner), -o.common.zone_margin + 1e-9) << obj.label << " seed " << seed;
        }
      }
    }
  }
}

TEST(Construction, HoistLineIsAGapFreeChainFromTrolleyToHook) {
  ConstructionOptions o = coarse(3);
  o.common.resolution = 0.25;
  o.site_length = 50;
  o.site_width = 40;
  o.buildings = 0;
  o.stacks = 0;
  o.storeys = 3;
  o.crane_height = 20;
  o.jib_length = 20;
  const Scene s = generateConstruction(o);
  const SceneObject& hoist = s.objects[static_cast<std::size_t>(s.find("crane-hoist"))];
  ASSERT_EQ(hoist.curve.size(), 2u);
  // Walk down the line: every voxel on the vertical between trolley and hook is occupied.
  const Vec3 top = hoist.curve[0], hook = hoist.curve[1];
  EXPECT_NEAR(top.x(), hook.x(), 1e-12);
  EXPECT_NEAR(top.y(), hook.y(), 1e-12);
  for (double z = hook.z(); z <= top.z(); z += 0.05) {
    EXPECT_TRUE(hoist.voxels.contains(hoist.voxels.voxelOf(Vec3(top.x(), top.y(), z)))) << z;
  }
  // Whatever stands under the hook is at least 6 m below it.
  for (const SceneObject& obj : s.objects) {
    if (obj.kind == ObjectKind::building || obj.kind == ObjectKind::frame || obj.kind == ObjectKind::material) {
      for (const OrientedBox& solid : obj.solids) {
        const Vec3 below(hook.x(), hook.y(), solid.center.z() + solid.half_extents.z());
        if (solid.signedDistance(Vec3(hook.x(), hook.y(), solid.center.z())) <= 0.0) {
          EXPECT_GE(hook.z() - below.z(), 6.0 - 1e-9) << obj.label;
        }
      }
    }
  }
}

TEST(Construction, BuildingsAreClosedHollowShells) {
  const Scene s = generateConstruction(coarse(6));
  for (const SceneObject& obj : s.objects) {
    if (obj.kind != ObjectKind::building) continue;
    const OrientedBox& body = obj.solids.front();
    // Inside: free (a LiDAR sees the walls only); a 6-connected walk from the centre never leaves the body.
    const Index3 c = obj.voxels.voxelOf(body.center);
    EXPECT_FALSE(obj.voxels.contains(c)) << obj.label;
    std::set<std::tuple<int, int, int>> seen = {{c.x(), c.y(), c.z()}};
    std::queue<Index3> queue;
    queue.push(c);
    bool escaped = false;
    while (!queue.empty() && !escaped) {
      const Index3 v = queue.front();
      queue.pop();
      if (body.signedDistance(obj.voxels.center(v)) > 1.0) escaped = true;
      for (int a = 0; a < 3; ++a)
        for (const int step : {-1, 1}) {
          Index3 n = v;
          n[a] += step;
          if (!obj.voxels.contains(n) && seen.insert({n.x(), n.y(), n.z()}).second) queue.push(n);
        }
    }
    EXPECT_FALSE(escaped) << obj.label;
  }
}

TEST(Construction, StartAndGoalHaveClearanceAtBothEndsOfTheSite) {
  for (const std::uint64_t seed : {1u, 2u, 3u, 7u}) {
    const ConstructionOptions o = coarse(seed);
    const Scene s = generateConstruction(o);
    const arena::OccupancyGrid grid(s.map(), s.bounds.expanded(5.0));
    for (const Vec3& p : {s.start.position, s.goal.position}) {
      EXPECT_GE(grid.distanceToOccupied(p, 10.0), o.common.clearance) << "seed " << seed;
      EXPECT_TRUE(s.bounds.contains(p));
      for (const OrientedBox& z : s.zones) EXPECT_GT(z.signedDistance(p), 0.0);
      for (const SceneObject& obj : s.objects)
        for (const OrientedBox& solid : obj.solids) EXPECT_GT(solid.signedDistance(p), 0.0) << obj.label;
    }
    EXPECT_LT(s.start.position.x(), 0.25 * o.site_length);
    EXPECT_GT(s.goal.position.x(), 0.75 * o.site_length);
    // The straight segment is blocked (by the building under construction, mostly): a detour is needed.
    bool blocked = false;
    for (int i = 0; i <= 2000 && !blocked; ++i) {
      const Vec3 p = s.start.position + (s.goal.position - s.start.position) * (i / 2000.0);
      blocked = !grid.sphereFree(p, o.common.robot_radius);
      for (const OrientedBox& z : s.zones) blocked = blocked || z.signedDistance(p) < 0.0;
    }
    EXPECT_TRUE(blocked) << "seed " << seed;
  }
}

TEST(Construction, BadInputNamesTheOption) {
  const auto expectError = [](const ConstructionOptions& o, const std::string& needle) {
    const std::string error = errorOf(o);
    EXPECT_NE(error.find(needle), std::string::npos) << "expected '" << needle << "' in: " << error;
  };
  // A start inside a building: its inside is free in the map, but it is a building.
  const Scene s = generateConstruction(coarse(1));
  const SceneObject& b1 = s.objects[static_cast<std::size_t>(s.find("building-1"))];
  ConstructionOptions o = coarse(1);
  o.common.start = b1.solids.front().center;
  expectError(o, "--start = (");
  expectError(o, "inside building 'building-1'");
  o = coarse(1);
  o.common.goal = Vec3(40, 30, 200);
  expectError(o, "--goal");
  o = coarse();
  o.storeys = 12;  // 43 m with its scaffolding, under a 35 m jib
  expectError(o, "--storeys = 12");
  o = coarse();
  o.buildings = 20;
  expectError(o, "--buildings = 20");
  o = coarse();
  o.storeys = 0;
  o.scaffolds = 1;
  expectError(o, "--scaffolds = 1");
  o = coarse();
  o.site_length = 10;
  expectError(o, "--site-length = 10");
  o = coarse();
  o.jib_length = -5;
  expectError(o, "--jib-length = -5");
  o = coarse();
  o.common.resolution = 0.1;
  expectError(o, "--resolution = 0.1");
}

TEST(Construction, OptionalPartsCanBeLeftOut) {
  ConstructionOptions o = coarse(2);
  o.crane = false;
  o.fence = false;
  o.storeys = 0;
  o.scaffolds = 0;
  o.stacks = 0;
  o.buildings = 2;
  const Scene s = generateConstruction(o);
  EXPECT_TRUE(s.zones.empty());
  EXPECT_EQ(s.objects.size(), 3u);  // ground and two buildings
  o.jib_yaw_deg = 90.0;
  o.crane = true;
  const Scene with_crane = generateConstruction(o);
  ASSERT_EQ(with_crane.zones.size(), 3u);
  EXPECT_NEAR(with_crane.zones[1].rotation(1, 0), 1.0, 1e-12);  // the jib's axis is +y
}

}  // namespace
