// The seven example environments (examples/env1..env7): well-formed scenarios on small maps, start and goal with
// at least twice the robot radius of clearance outside every zone, and reproducible byte for byte from the
// command written in their header.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "arena/environment/occupancy_grid.hpp"
#include "arena/environment/octomap_io.hpp"
#include "arena/environment/oriented_box.hpp"

#include "support/scratch.hpp"

namespace {

namespace fs = std::filesystem;
using arena::OrientedBox;
using arena::Vec3;

constexpr double kPi = 3.14159265358979323846;

std::string exampleDir(int i) { return std::string(ARENA_SOURCE_DIR) + "/examples/env" + std::to_string(i); }

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

Vec3 vec(const YAML::Node& n) { return Vec3(n[0].as<double>(), n[1].as<double>(), n[2].as<double>()); }

std::vector<OrientedBox> zonesOf(const YAML::Node& doc) {
  std::vector<OrientedBox> zones;
  for (const YAML::Node& z : doc["zones"]) {
    const Vec3 ypr = vec(z["yaw_pitch_roll_deg"]) * (kPi / 180.0);
    zones.push_back(OrientedBox::fromYawPitchRoll(z["label"].as<std::string>(), vec(z["center"]),
                                                  vec(z["half_extents"]), ypr.x(), ypr.y(), ypr.z()));
  }
  return zones;
}

/// The generating command from the header ("#   arena scenario ... --out DIR").
std::string headerCommand(const std::string& yaml_path) {
  std::istringstream in(slurp(yaml_path));
  std::string line;
  while (std::getline(in, line)) {
    const std::string marker = "#   arena scenario ";
    if (line.rfind(marker, 0) == 0) return line.substr(4);
  }
  return "";
}

TEST(Examples, SevenScenariosOnSmallMapsWithClearStartAndGoal) {
  int powerlines = 0, sites = 0;
  for (int i = 1; i <= 7; ++i) {
    SCOPED_TRACE("env" + std::to_string(i));
    const std::string yaml_path = exampleDir(i) + "/scenario.yaml";
    ASSERT_TRUE(fs::exists(yaml_path));
    const YAML::Node doc = YAML::LoadFile(yaml_path);
    const std::string name = doc["name"].as<std::string>();
    powerlines += name.find("powerline") != std::string::npos;
    sites += name.find("construction") != std::string::npos;
    const std::string map_path = exampleDir(i) + "/" + doc["map"]["file"].as<std::string>();
    // Small maps: 0.5 or 1 m voxels, a few hundred kB at most.
    EXPECT_LT(fs::file_size(map_path), 300u * 1024u);
    const arena::VoxelMap map = arena::loadOctomap(map_path);
    EXPECT_TRUE(map.resolution == 0.5 || map.resolution == 1.0) << map.resolution;
    const arena::Box3 bounds{vec(doc["bounds"]["min"]), vec(doc["bounds"]["max"])};
    ASSERT_TRUE(bounds.valid());
    const double robot_radius = doc["robot_radius"].as<double>();
    const std::vector<OrientedBox> zones = zonesOf(doc);
    EXPECT_FALSE(zones.empty());
    const arena::OccupancyGrid grid(map, bounds.expanded(6.0));
    for (const char* end : {"start", "goal"}) {
      const Vec3 p = vec(doc[end]["position"]);
      const double clearance = grid.distanceToOccupied(p, 20.0);
      EXPECT_GE(clearance, 2.0 * robot_radius) << end;
      EXPECT_GE(clearance, 3.0) << end;  // the generators' --clearance
      EXPECT_TRUE(bounds.expanded(-robot_radius).contains(p)) << end;
      for (const OrientedBox& z : zones) EXPECT_GT(z.signedDistance(p), 0.0) << end << " in " << z.label;
    }
    EXPECT_GT((vec(doc["goal"]["position"]) - vec(doc["start"]["position"])).norm(), 30.0);
  }
  EXPECT_EQ(powerlines, 5);
  EXPECT_EQ(sites, 2);
}

TEST(Examples, RegeneratedByteForByteFromTheirHeaderCommand) {
  // Two of the seven (a power line with terrain, trees and a line angle; a construction site): the CLI run in
  // a fresh process writes the same map and scenario bytes. The other five are built the same way.
  const std::string cli = ARENA_CLI;
  if (cli.empty()) GTEST_SKIP() << "built without the arena CLI";
  for (const int i : {3, 6}) {
    SCOPED_TRACE("env" + std::to_string(i));
    const std::string yaml_path = exampleDir(i) + "/scenario.yaml";
    std::string command = headerCommand(yaml_path);
    ASSERT_FALSE(command.empty());
    const std::string out = arena::test::scratchPath("examples_env" + std::to_string(i));
    fs::remove_all(out);
    const std::string suffix = "--out DIR";
    ASSERT_EQ(command.compare(command.size() - suffix.size(), suffix.size(), suffix), 0) << command;
    command = "'" + cli + "'" + command.substr(5, command.size() - 5 - 3) + "'" + out + "' 2>/dev/null";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    EXPECT_EQ(slurp(out + "/map.bt"), slurp(exampleDir(i) + "/map.bt"));
    EXPECT_EQ(slurp(out + "/scenario.yaml"), slurp(yaml_path));
    fs::remove_all(out);
  }
}

}  // namespace
