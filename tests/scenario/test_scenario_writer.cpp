// The scenario writer: the YAML parses, holds exactly the schema's keys with the written values, and rejects
// what it cannot write.
#include "arena/io/scenario_writer.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "arena/core/error.hpp"

#include "support/scratch.hpp"

namespace {

using arena::OrientedBox;
using arena::ScenarioDocument;
using arena::Vec3;

constexpr double kPi = 3.14159265358979323846;

ScenarioDocument example() {
  ScenarioDocument d;
  d.header_comments = {"line one", "", "line three\nwith a break"};
  d.name = "test \"scene\": one";
  d.description = "a description with a colon: and a # hash";
  d.map_file = "maps/my map.bt";
  d.bounds = arena::Box3{Vec3(-15, -30, 1), Vec3(134.5, 30, 41)};
  d.robot_radius = 0.5;
  d.field_resolution = 0.25;
  d.field_max_distance = 6.0;
  d.start = {Vec3(30.3, 16.9, 5), 0.0};
  d.goal = {Vec3(83.7, -16.9, 18.1), 0.5};
  d.zones.push_back(OrientedBox::fromYawPitchRoll("pylon-1", Vec3(0, 0, 14), Vec3(4.501, 8.001, 16.001), 0, 0, 0));
  d.zones.push_back(OrientedBox::fromYawPitchRoll("conductor-1-1", Vec3(27.53, 6.75, 17.186), Vec3(29.012, 1.389, 2.849),
                                                  0.281 * kPi / 180, -1.092 * kPi / 180, 0));
  d.seed = 42;
  return d;
}

Vec3 vec(const YAML::Node& n) { return Vec3(n[0].as<double>(), n[1].as<double>(), n[2].as<double>()); }

TEST(ScenarioWriter, ParsesBackToTheWrittenValues) {
  const ScenarioDocument d = example();
  const std::string text = arena::scenarioToYaml(d);
  EXPECT_EQ(text.rfind("# line one\n#\n# line three\n# with a break\n", 0), 0u) << text.substr(0, 80);
  const YAML::Node y = YAML::Load(text);
  EXPECT_EQ(y["schema_version"].as<int>(), 1);
  EXPECT_EQ(y["name"].as<std::string>(), d.name);
  EXPECT_EQ(y["description"].as<std::string>(), d.description);
  EXPECT_EQ(y["map"]["file"].as<std::string>(), "maps/my map.bt");
  EXPECT_EQ(y["map"]["unknown_space"].as<std::string>(), "free");
  EXPECT_EQ(vec(y["bounds"]["min"]), d.bounds.min);
  EXPECT_EQ(vec(y["bounds"]["max"]), d.bounds.max);
  EXPECT_EQ(y["robot_radius"].as<double>(), 0.5);
  EXPECT_EQ(y["distance_field"]["resolution"].as<double>(), 0.25);
  EXPECT_EQ(y["distance_field"]["max_distance"].as<double>(), 6.0);
  EXPECT_EQ(y["vehicle"].as<std::string>(), "linedrone");
  EXPECT_EQ(vec(y["start"]["position"]), d.start.position);
  EXPECT_EQ(y["start"]["speed"].as<double>(), 0.0);
  EXPECT_EQ(vec(y["goal"]["position"]), d.goal.position);
  EXPECT_EQ(y["goal"]["speed"].as<double>(), 0.5);
  EXPECT_EQ(y["seed"].as<std::uint64_t>(), 42u);
  ASSERT_EQ(y["zones"].size(), 2u);
  EXPECT_EQ(y["zones"][0]["label"].as<std::string>(), "pylon-1");
  EXPECT_EQ(vec(y["zones"][0]["half_extents"]), Vec3(4.501, 8.001, 16.001));
  EXPECT_EQ(vec(y["zones"][1]["center"]), Vec3(27.53, 6.75, 17.186));
  // Angles come back as the round numbers they were made from.
  EXPECT_EQ(vec(y["zones"][1]["yaw_pitch_roll_deg"]), Vec3(0.281, -1.092, 0));
  EXPECT_NE(text.find("yaw_pitch_roll_deg: [0.281, -1.092, 0]"), std::string::npos);
  EXPECT_NE(text.find("center: [27.53, 6.75, 17.186]"), std::string::npos);
  // The paper's hyperparameters, which equal the schema's defaults.
  EXPECT_EQ(y["planner"]["generations"].as<int>(), 1000);
  EXPECT_EQ(y["planner"]["population"].as<int>(), 40);
  EXPECT_EQ(y["planner"]["node_spacing"].as<double>(), 5.0);
  EXPECT_EQ(y["objectives"]["zone_radius"].as<double>(), 2.0);
  EXPECT_EQ(y["risks"]["wind"].as<double>(), 0.0);
}

TEST(ScenarioWriter, WritesOnlyKeysOfTheSchema) {
  // docs/scenario-schema.md: the top-level keys and those of each block.
  const std::set<std::string> top = {"schema_version", "name", "description", "map", "bounds", "robot_radius",
                                     "distance_field", "vehicle", "limits", "start", "goal", "zones", "objectives",
                                     "planner", "seed", "risks", "base_coefficients"};
  const std::map<std::string, std::set<std::string>> blocks = {
      {"map", {"file", "unknown_space"}},
      {"bounds", {"min", "max"}},
      {"distance_field", {"resolution", "max_distance"}},
      {"start", {"position", "speed"}},
      {"goal", {"position", "speed"}},
      {"objectives", {"sdf_radius_min", "sdf_radius_max", "zone_radius", "sdf_weight", "zone_weight", "zone_aggregation"}},
      {"planner", {"degree", "node_spacing", "generations", "population", "samples", "position_sigma", "speed_sigma",
                   "weight_bounds", "crossover_probability", "crossover_distribution", "mutation_probability",
                   "mutation_distribution", "optimizer", "constraint_handling", "seeding_time_limit", "time_limit",
                   "threads", "dense_samples"}},
      {"risks", {"wind", "communication", "localization", "battery"}}};
  const YAML::Node y = YAML::Load(arena::scenarioToYaml(example()));
  for (const auto& entry : y) {
    const std::string key = entry.first.as<std::string>();
    EXPECT_TRUE(top.count(key)) << key;
    const auto block = blocks.find(key);
    if (block == blocks.end()) continue;
    for (const auto& inner : entry.second) EXPECT_TRUE(block->second.count(inner.first.as<std::string>())) << key << "." << inner.first.as<std::string>();
  }
  for (const auto& zone : y["zones"]) {
    for (const auto& inner : zone) {
      const std::string key = inner.first.as<std::string>();
      EXPECT_TRUE(key == "label" || key == "center" || key == "half_extents" || key == "yaw_pitch_roll_deg" || key == "rotation") << key;
    }
  }
}

TEST(ScenarioWriter, UnrepresentableAnglesFallBackToTheRotationMatrix) {
  ScenarioDocument d = example();
  d.zones = {OrientedBox::fromYawPitchRoll("steep", Vec3(1, 2, 3), Vec3(1, 2, 3), 0.3, kPi / 2, 0.1)};
  const YAML::Node y = YAML::Load(arena::scenarioToYaml(d));
  ASSERT_TRUE(y["zones"][0]["rotation"]);
  EXPECT_FALSE(y["zones"][0]["yaw_pitch_roll_deg"]);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(y["zones"][0]["rotation"][r][c].as<double>(), d.zones[0].rotation(r, c));
  // A general rotation written as angles reads back to the same matrix (within the 1e-9 degree rounding).
  d.zones = {OrientedBox::fromYawPitchRoll("any", Vec3(1, 2, 3), Vec3(1, 2, 3), 2.5, -0.7, 1.9)};
  const YAML::Node z = YAML::Load(arena::scenarioToYaml(d))["zones"][0];
  const Vec3 ypr = vec(z["yaw_pitch_roll_deg"]) * (kPi / 180.0);
  const OrientedBox back = OrientedBox::fromYawPitchRoll("", Vec3::Zero(), Vec3::Ones(), ypr.x(), ypr.y(), ypr.z());
  EXPECT_LT((back.rotation - d.zones[0].rotation).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(ScenarioWriter, BadDocumentsNameTheField) {
  const auto errorOf = [](const ScenarioDocument& d) {
    try {
      arena::scenarioToYaml(d);
    } catch (const arena::InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  ScenarioDocument d = example();
  d.start.position.x() = NAN;
  EXPECT_NE(errorOf(d).find("start.position"), std::string::npos) << errorOf(d);
  d = example();
  d.map_file.clear();
  EXPECT_NE(errorOf(d).find("map.file"), std::string::npos);
  d = example();
  d.unknown_space = "unknown";
  EXPECT_NE(errorOf(d).find("map.unknown_space"), std::string::npos);
  d = example();
  d.zones[1].half_extents.y() = -1.0;
  EXPECT_NE(errorOf(d).find("zones[1]"), std::string::npos) << errorOf(d);
  d = example();
  d.robot_radius = INFINITY;
  EXPECT_NE(errorOf(d).find("robot_radius"), std::string::npos);
  // The atomic writer leaves no file behind a failure.
  const std::string path = arena::test::scratchPath("writer_bad.yaml");
  std::filesystem::remove(path);
  EXPECT_THROW(arena::writeScenarioFile(d, path), arena::InvalidInput);
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
