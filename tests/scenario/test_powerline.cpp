// The power-line corridor: the same bytes from the CLI in another process, zones that enclose their objects,
// gap-free conductors, start and goal with clearance on opposite sides of the bundle, impossible parameters.
#include "arena/scenario/powerline.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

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
#include "arena/scenario/catenary.hpp"

#include "support/scratch.hpp"

namespace {

using arena::Index3;
using arena::OrientedBox;
using arena::Vec3;
using namespace arena::scenario;

constexpr double kPi = 3.14159265358979323846;

PowerlineOptions small(std::uint64_t seed = 1) {
  PowerlineOptions o;
  o.common.seed = seed;
  o.common.resolution = 1.0;
  o.span_length = 40.0;
  o.pylon_height = 24.0;
  o.corridor_width = 50.0;
  return o;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string tempPath(const std::string& name) {
  return arena::test::scratchPath("powerline_" + name);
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

bool connected26(const VoxelSet& set) {
  const std::vector<Index3> all = set.sorted();
  if (all.empty()) return false;
  std::set<std::tuple<int, int, int>> seen = {{all[0].x(), all[0].y(), all[0].z()}};
  std::queue<Index3> queue;
  queue.push(all[0]);
  while (!queue.empty()) {
    const Index3 v = queue.front();
    queue.pop();
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const Index3 n = v + Index3(dx, dy, dz);
          if (set.contains(n) && seen.insert({n.x(), n.y(), n.z()}).second) queue.push(n);
        }
  }
  return seen.size() == all.size();
}

/// Largest signed distance of the 8 corners of every voxel cube of `set` to `box` (<= 0: all inside).
double worstCorner(const VoxelSet& set, const OrientedBox& box) {
  double worst = -INFINITY;
  const double r = set.resolution();
  for (const Index3& v : set.sorted()) {
    for (int c = 0; c < 8; ++c) {
      const Vec3 corner = (v.cast<double>() + Vec3(c & 1, (c >> 1) & 1, (c >> 2) & 1)) * r;
      worst = std::max(worst, box.signedDistance(corner));
    }
  }
  return worst;
}

std::string errorOf(const PowerlineOptions& o) {
  try {
    generatePowerline(o);
  } catch (const arena::InvalidInput& e) {
    return e.what();
  }
  return "";
}

TEST(Powerline, SameSeedGivesTheCliTheSameBytesAndOtherSeedsDiffer) {
  const std::string cli = ARENA_CLI;
  if (cli.empty()) GTEST_SKIP() << "built without the arena CLI";
  PowerlineOptions o = small(5);
  o.trees = 6;
  o.terrain = 2.0;
  const Scene a = generatePowerline(o);
  arena::saveOctomap(a.map(), tempPath("a.bt"));
  const std::string bytes_a = slurp(tempPath("a.bt"));
  EXPECT_GT(bytes_a.size(), 1000u);
  // The same options given to `arena scenario` in a fresh process: the same map and scenario, byte for byte
  // (the file's header comments, which hold the command, aside).
  const std::string out = tempPath("cli");
  const std::string command = "'" + cli + "' scenario powerline --seed 5 --resolution 1 --span-length 40 " +
                              "--pylon-height 24 --corridor-width 50 --trees 6 --terrain 2 --out '" + out +
                              "' 2>/dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  EXPECT_EQ(slurp(out + "/map.bt"), bytes_a);
  EXPECT_EQ(withoutHeaderComments(slurp(out + "/scenario.yaml")),
            arena::scenarioToYaml(toScenarioDocument(a, "map.bt", {})));
  o.common.seed = 6;
  arena::saveOctomap(generatePowerline(o).map(), tempPath("c.bt"));
  EXPECT_NE(bytes_a, slurp(tempPath("c.bt")));
  // The written map reads back as the same voxels.
  const arena::VoxelMap back = arena::loadOctomap(tempPath("a.bt"));
  std::vector<Index3> read = back.occupied;
  std::sort(read.begin(), read.end(), [](const Index3& p, const Index3& q) {
    return std::make_tuple(p.z(), p.y(), p.x()) < std::make_tuple(q.z(), q.y(), q.x());
  });
  EXPECT_EQ(read, a.map().occupied);
  for (const char* f : {"a.bt", "c.bt", "cli"}) std::filesystem::remove_all(tempPath(f));
}

TEST(Powerline, ObjectsZonesAndDefaultsOfTheDefaultCorridor) {
  PowerlineOptions o;  // 2 spans, 1 circuit, ground wire, 0.5 m
  const Scene s = generatePowerline(o);
  int pylons = 0, conductors = 0, ground_wires = 0;
  for (const SceneObject& obj : s.objects) {
    pylons += obj.kind == ObjectKind::pylon;
    conductors += obj.kind == ObjectKind::conductor;
    ground_wires += obj.kind == ObjectKind::ground_wire;
  }
  EXPECT_EQ(pylons, 3);
  EXPECT_EQ(conductors, 2 * 3);
  EXPECT_EQ(ground_wires, 2);
  EXPECT_EQ(s.zones.size(), 3u + 8u);  // one per pylon, one per conductor span
  EXPECT_EQ(s.resolution, 0.5);
  // The pylons stand about 60 m apart along x and are about 30 m tall (10 % jitter).
  const SceneObject& p2 = s.objects[static_cast<std::size_t>(s.find("pylon-2"))];
  const OrientedBox& z2 = s.zones[static_cast<std::size_t>(p2.zone)];
  EXPECT_NEAR(z2.center.x(), 60.0, 6.5);
  EXPECT_NEAR(2.0 * z2.half_extents.z() - 2.0 * o.common.zone_margin, 30.0, 3.5);
}

TEST(Powerline, EveryZoneEnclosesItsObjectWithTheMargin) {
  for (const std::string grouping : {"conductor", "span"}) {
    PowerlineOptions o = small(2);
    o.circuits = 2;
    o.spans = 3;
    o.turn_deg = 20.0;
    o.terrain = 3.0;
    o.zone_grouping = grouping;
    const Scene s = generatePowerline(o);
    std::size_t zoned = 0;
    for (const SceneObject& obj : s.objects) {
      if (obj.kind == ObjectKind::pylon || obj.kind == ObjectKind::conductor || obj.kind == ObjectKind::ground_wire) {
        ASSERT_GE(obj.zone, 0) << obj.label;
      }
      if (obj.zone < 0) continue;
      ++zoned;
      const OrientedBox& zone = s.zones[static_cast<std::size_t>(obj.zone)];
      // Every corner of every voxel cube lies at least the margin inside the zone...
      EXPECT_LE(worstCorner(obj.voxels, zone), -o.common.zone_margin + 1e-9) << grouping << " " << obj.label;
      // ...and so does the analytic conductor.
      for (const Vec3& q : obj.curve) EXPECT_LT(zone.signedDistance(q), -o.common.zone_margin) << obj.label;
    }
    EXPECT_EQ(zoned, 4u + 3u * 7u);
    EXPECT_EQ(s.zones.size(), grouping == "conductor" ? 4u + 21u : 4u + 3u);
  }
}

TEST(Powerline, ZonesReadBackFromTheWrittenYamlStillEncloseTheirObjects) {
  PowerlineOptions o = small(3);
  o.turn_deg = -15.0;
  const Scene s = generatePowerline(o);
  const YAML::Node doc = YAML::Load(arena::scenarioToYaml(toScenarioDocument(s, "map.bt", {"test"})));
  ASSERT_EQ(doc["zones"].size(), s.zones.size());
  for (std::size_t i = 0; i < s.zones.size(); ++i) {
    const YAML::Node z = doc["zones"][i];
    const auto v = [&](const char* key) {
      return Vec3(z[key][0].as<double>(), z[key][1].as<double>(), z[key][2].as<double>());
    };
    const Vec3 ypr = v("yaw_pitch_roll_deg") * (kPi / 180.0);
    const OrientedBox box = OrientedBox::fromYawPitchRoll(z["label"].as<std::string>(), v("center"),
                                                          v("half_extents"), ypr.x(), ypr.y(), ypr.z());
    EXPECT_EQ(box.label, s.zones[i].label);
    for (const SceneObject& obj : s.objects) {
      if (obj.zone == static_cast<int>(i)) {
        EXPECT_LE(worstCorner(obj.voxels, box), 0.0) << box.label;
      }
    }
  }
}

TEST(Powerline, ConductorsAreGapFreeChainsAtEveryResolution) {
  for (const double r : {0.25, 0.5, 1.0}) {
    PowerlineOptions o = small(4);
    o.common.resolution = r;
    o.spans = 1;
    o.circuits = 2;
    o.sag = 5.0;
    o.terrain = r == 0.5 ? 3.0 : 0.0;
    o.corridor_width = 45.0;
    const Scene s = generatePowerline(o);
    int wires = 0;
    for (const SceneObject& obj : s.objects) {
      if (obj.kind != ObjectKind::conductor && obj.kind != ObjectKind::ground_wire) continue;
      ++wires;
      EXPECT_TRUE(connected26(obj.voxels)) << obj.label << " at " << r << " m";
      // The chain runs from one attachment voxel to the other, and it is a chain (a few voxels per length).
      EXPECT_TRUE(obj.voxels.contains(obj.voxels.voxelOf(obj.curve.front())));
      EXPECT_TRUE(obj.voxels.contains(obj.voxels.voxelOf(obj.curve.back())));
      const double length = (obj.curve.back() - obj.curve.front()).norm();
      EXPECT_LE(static_cast<double>(obj.voxels.size()), 3.0 * length / r + 8.0) << obj.label;
      EXPECT_GE(static_cast<double>(obj.voxels.size()), length / r - 1.0) << obj.label;
      // Every voxel touches the analytic curve's polyline: none lies farther than a cube diagonal from it.
      for (const Index3& v : obj.voxels.sorted()) {
        double nearest = INFINITY;
        for (const Vec3& q : obj.curve) nearest = std::min(nearest, (obj.voxels.center(v) - q).norm());
        EXPECT_LE(nearest, std::sqrt(3.0) * 0.5 * r + 0.25 * r) << obj.label;
      }
    }
    EXPECT_EQ(wires, 7);
  }
}

TEST(Powerline, ConductorsHangWithTheRequestedSag) {
  PowerlineOptions o = small(8);
  o.jitter = 0.0;
  o.sag = 4.0;
  o.spans = 1;
  const Scene s = generatePowerline(o);
  for (const SceneObject& obj : s.objects) {
    if (obj.kind != ObjectKind::conductor && obj.kind != ObjectKind::ground_wire) continue;
    const Vec3 a = obj.curve.front(), b = obj.curve.back();
    const Vec3 mid = obj.curve[obj.curve.size() / 2];  // t = 1/2 (an even number of steps)
    const double expected = obj.kind == ObjectKind::conductor ? 4.0 : 3.2;
    EXPECT_NEAR(0.5 * (a.z() + b.z()) - mid.z(), expected, 1e-9) << obj.label;
  }
}

TEST(Powerline, StartAndGoalHaveClearanceAndFaceEachOtherAcrossTheBundle) {
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    for (const int spans : {1, 2, 3}) {
      PowerlineOptions o = small(seed);
      o.spans = spans;
      o.trees = 5;
      const Scene s = generatePowerline(o);
      const arena::OccupancyGrid grid(s.map(), s.bounds.expanded(5.0));
      for (const Vec3& p : {s.start.position, s.goal.position}) {
        EXPECT_GE(grid.distanceToOccupied(p, 10.0), o.common.clearance);
        EXPECT_GE(grid.distanceToOccupied(p, 10.0), 2.0 * o.common.robot_radius);
        EXPECT_TRUE(s.bounds.contains(p));
        for (const OrientedBox& z : s.zones) EXPECT_GT(z.signedDistance(p), 0.0) << z.label;
      }
      // Opposite sides of the line (it runs along +x from the origin), and the straight segment between them
      // enters a zone: the planner must trade crossing the bundle against going around it.
      EXPECT_GT(s.start.position.y(), 0.0);
      EXPECT_LT(s.goal.position.y(), 0.0);
      double deepest = INFINITY;
      for (int i = 0; i <= 1000; ++i) {
        const Vec3 p = s.start.position + (s.goal.position - s.start.position) * (i / 1000.0);
        for (const OrientedBox& z : s.zones) deepest = std::min(deepest, z.signedDistance(p));
      }
      EXPECT_LT(deepest, 0.0) << "seed " << seed << " spans " << spans;
      EXPECT_EQ(s.start.speed, 0.0);
    }
  }
}

TEST(Powerline, UserStartAndGoalAreChecked) {
  PowerlineOptions o = small(1);
  o.common.start = Vec3(10.0, 15.0, 6.0);
  o.common.goal = Vec3(30.0, -15.0, 12.0);
  const Scene s = generatePowerline(o);
  EXPECT_EQ(s.start.position, Vec3(10.0, 15.0, 6.0));
  EXPECT_EQ(s.goal.position, Vec3(30.0, -15.0, 12.0));

  PowerlineOptions inside = small(1);
  inside.common.start = Vec3(0.0, 0.0, 10.0);  // inside pylon 1
  std::string error = errorOf(inside);
  EXPECT_NE(error.find("--start = (0, 0, 10)"), std::string::npos) << error;
  EXPECT_NE(error.find("pylon-1"), std::string::npos) << error;

  PowerlineOptions low = small(1);
  low.common.goal = Vec3(10.0, 15.0, 0.2);  // at the ground, out of the bounds
  error = errorOf(low);
  EXPECT_NE(error.find("--goal"), std::string::npos) << error;

  PowerlineOptions tree = small(9);
  tree.trees = 10;
  const Scene with_trees = generatePowerline(tree);
  const SceneObject& t1 = with_trees.objects[static_cast<std::size_t>(with_trees.find("tree-1"))];
  tree.common.start = t1.solids.front().center;  // in the crown, hollow in the map
  error = errorOf(tree);
  EXPECT_NE(error.find("--start"), std::string::npos) << error;
  EXPECT_NE(error.find("tree 'tree-1'"), std::string::npos) << error;
}

TEST(Powerline, ImpossibleParametersNameTheOption) {
  const auto expectError = [](PowerlineOptions o, const std::string& needle) {
    const std::string error = errorOf(o);
    EXPECT_NE(error.find(needle), std::string::npos) << "expected '" << needle << "' in: " << error;
  };
  PowerlineOptions o = small();
  o.spans = 0;
  expectError(o, "--spans = 0");
  o = small();
  o.sag = -1.5;
  expectError(o, "--sag = -1.5");
  o = small();
  o.sag = 14.0;  // lowest arm about 14.8 m on 24 m pylons: the conductor would touch the ground
  expectError(o, "--sag = 14");
  o = small();
  o.circuits = 3;
  expectError(o, "--circuits = 3");
  o = small();
  o.common.resolution = 2.0;
  expectError(o, "--resolution = 2");
  o = small();
  o.common.clearance = 0.5;
  expectError(o, "--clearance = 0.5");
  o = small();
  o.zone_grouping = "bundle";
  expectError(o, "--zone-grouping = bundle");
  o = small();
  o.corridor_width = 20.0;
  expectError(o, "--corridor-width = 20");
  o = small();
  o.span_length = NAN;
  expectError(o, "--span-length");
  o = small();
  o.trees = 200;
  o.corridor_width = 46.0;
  expectError(o, "--trees = 200");
}

}  // namespace
