// Vehicle profiles: the shipped YAML files, the schema's checks, and the exact round trip of the writer.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "io/vehicle_profile_yaml.hpp"
#include "arena/core/error.hpp"
#include "arena/io/vehicle_profile_io.hpp"

namespace arena {
namespace {

std::string errorOf(const std::string& yaml) {
  try {
    parseVehicleProfile(yaml, "v.yaml");
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

const std::string kMinimal =
    "name: test\n"
    "mass_kg: 3\n"
    "max_speed: 2\n"
    "max_acceleration: 2.2\n"
    "cruise_speed: 2\n"
    "axis_powers: {positive_x: 100, negative_x: 110, positive_y: 120, negative_y: 130, ascent: 150, descent: 90}\n";

TEST(VehicleProfile, LineDroneByNameHasThePapersFigures) {
  const VehicleProfile p = loadVehicleProfile("linedrone");
  EXPECT_EQ(p.name, "linedrone");
  EXPECT_EQ(p.mass_kg, 20.0);
  EXPECT_EQ(p.max_speed, 2.0);
  EXPECT_EQ(p.max_acceleration, 2.2);
  EXPECT_EQ(p.cruise_speed, 2.0);
  EXPECT_FALSE(p.speed_dependent.has_value());
  EXPECT_NEAR(p.power({1, 0, 0}, 2.0), 3102.0, 3102e-9);
  EXPECT_NEAR(p.power({0, -1, 0}, 0.7), 3102.0, 3102e-9);  // the paper's model ignores speed
  EXPECT_NEAR(p.power({0, 0, 1}, 2.0), 3475.0, 3475e-9);
  EXPECT_NEAR(p.power({0, 0, -1}, 2.0), 3080.0, 3080e-9);
  EXPECT_NE(p.description.find("SAFiRLab/ARENA"), std::string::npos);
}

TEST(VehicleProfile, TheAuthorsSmallDroneAndThePathForm) {
  const VehicleProfile p = loadVehicleProfile(std::string(ARENA_SOURCE_DIR) + "/share/vehicles/quad2650g.yaml");
  EXPECT_EQ(p.mass_kg, 2.65);
  EXPECT_NEAR(p.power({0, 0, 1}, 2.0), 578.0, 578e-9);
  EXPECT_NEAR(p.power({0, 0, -1}, 2.0), 288.0, 288e-9);
  EXPECT_NEAR(p.power({-1, 0, 0}, 2.0), 482.0, 482e-9);
}

TEST(VehicleProfile, EveryShippedProfileLoadsUnderItsOwnName) {
  const auto names = availableVehicleProfiles();
  for (const char* expected : {"linedrone", "quad2650g", "zeng2019_synthetic"})
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  for (const auto& name : names) EXPECT_EQ(loadVehicleProfile(name).name, name);
}

TEST(VehicleProfile, SyntheticProfileHasASpeedDependentModel) {
  const VehicleProfile p = loadVehicleProfile("zeng2019_synthetic");
  ASSERT_TRUE(p.speed_dependent.has_value());
  EXPECT_GE(p.speed_dependent->cruise().size(), 5u);
  // Hover is the Zeng et al. (2019) model's P0 + Pi = 168.49 W, up to the synthetic measurement noise.
  EXPECT_NEAR(p.speed_dependent->hoverPower(), 168.49, 5.0);
  // profile.power uses the speed-dependent model: slower and faster than the minimum-power speed cost more.
  EXPECT_GT(p.power({1, 0, 0}, 1.0), p.power({1, 0, 0}, 10.0));
  EXPECT_GT(p.power({1, 0, 0}, 20.0), p.power({1, 0, 0}, 10.0));
}

TEST(VehicleProfile, WriterRoundTripsExactly) {
  VehicleProfile p = parseVehicleProfile(kMinimal, "v.yaml");
  p.description = "quotes \" and \\ and\nnewline";
  p.power_model = QuadricPowerModel({-1.0 / 3.0e4, -1.1e-4, -0.7e-4, 1e-5, -2e-6, 3e-5});
  p.speed_dependent.emplace(95.5, std::vector<CruiseQuadric>{{1.0, QuadricPowerModel::fromAxisPowers({1, 2, 3, 4, 5, 6})},
                                                             {2.5, p.power_model}});
  const VehicleProfile q = parseVehicleProfile(vehicleProfileYaml(p), "written.yaml");
  EXPECT_EQ(q.name, p.name);
  EXPECT_EQ(q.description, p.description);
  EXPECT_EQ(q.mass_kg, p.mass_kg);
  // The six axis powers are written in shortest round-trip form; the model rebuilt from them returns them,
  // and has the same coefficients, to rounding.
  const AxisPowers pa = p.power_model.axisPowers(), qa = q.power_model.axisPowers();
  EXPECT_NEAR(qa.positive_x, pa.positive_x, 1e-14 * pa.positive_x);
  EXPECT_NEAR(qa.negative_y, pa.negative_y, 1e-14 * pa.negative_y);
  EXPECT_NEAR(qa.descent, pa.descent, 1e-14 * pa.descent);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(q.power_model.coefficients()[i], p.power_model.coefficients()[i],
                1e-14 * std::fabs(p.power_model.coefficients()[i]));
  ASSERT_TRUE(q.speed_dependent.has_value());
  EXPECT_EQ(q.speed_dependent->hoverPower(), 95.5);
  ASSERT_EQ(q.speed_dependent->cruise().size(), 2u);
  EXPECT_EQ(q.speed_dependent->cruise()[1].speed, 2.5);
  for (const Vec3& d : {Vec3(1, 0, 0), Vec3(-1, 2, -3), Vec3(0, 0, -1)})
    for (double s : {0.0, 0.5, 1.7, 3.0}) EXPECT_NEAR(q.power(d, s), p.power(d, s), 1e-12 * p.power(d, s));
}

TEST(VehicleProfile, PowerModelCoefficientsAreAcceptedInsteadOfAxisPowers) {
  const std::string yaml = "name: c\nmass_kg: 1\nmax_speed: 1\nmax_acceleration: 1\ncruise_speed: 1\n"
                           "power_model: {a: -1e-4, b: -1e-4, c: -2e-4, g: 0, h: 0, k: 1e-5}\n";
  const VehicleProfile p = parseVehicleProfile(yaml, "v.yaml");
  EXPECT_DOUBLE_EQ(p.power_model.coefficients()[2], -2e-4);
  EXPECT_NEAR(p.power({1, 0, 0}, 1), 100.0, 1e-9);
}

TEST(VehicleProfile, UnknownMissingAndBadKeysAreNamedWithFileAndLine) {
  EXPECT_EQ(errorOf(kMinimal + "colour: red\n"),
            "v.yaml:7: unknown key \"colour\" (allowed: name, description, mass_kg, max_speed, max_acceleration, "
            "cruise_speed, axis_powers, power_model, speed_dependent)");
  std::string bad = kMinimal;
  bad.replace(bad.find("ascent"), 6, "ascend");
  EXPECT_NE(errorOf(bad).find("v.yaml:6: unknown key \"axis_powers.ascend\""), std::string::npos) << errorOf(bad);
  bad = kMinimal;
  bad.replace(bad.find("mass_kg: 3\n"), 11, "");
  EXPECT_EQ(errorOf(bad), "v.yaml:1: missing key \"mass_kg\"");
  bad = kMinimal;
  bad.replace(bad.find("mass_kg: 3"), 10, "mass_kg: -3");
  EXPECT_EQ(errorOf(bad), "v.yaml:2: mass_kg: -3 kg: must be positive");
  bad = kMinimal;
  bad.replace(bad.find("max_speed: 2"), 12, "max_speed: fast");
  EXPECT_EQ(errorOf(bad), "v.yaml:3: max_speed: \"fast\" is not a finite number");
  bad = kMinimal;
  bad.replace(bad.find("ascent: 150"), 11, "ascent: .nan");
  EXPECT_EQ(errorOf(bad), "v.yaml:6: axis_powers.ascent: \".nan\" is not a finite number");
  bad = kMinimal;
  bad.replace(bad.find("descent: 90"), 11, "descent: 0");
  EXPECT_EQ(errorOf(bad), "v.yaml:6: axis_powers.descent: 0 W: must be positive");
  EXPECT_NE(errorOf(kMinimal + "power_model: {a: -1, b: -1, c: -1, g: 0, h: 0, k: 0}\n").find("not both"),
            std::string::npos);
  const std::string open_surface = "name: c\nmass_kg: 1\nmax_speed: 1\nmax_acceleration: 1\ncruise_speed: 1\n"
                                   "power_model: {a: 1e-4, b: -1e-4, c: -2e-4, g: 0, h: 0, k: 0}\n";
  EXPECT_NE(errorOf(open_surface).find("power_model.a = 0.0001: must be negative"), std::string::npos)
      << errorOf(open_surface);
  EXPECT_NE(errorOf("name: [unclosed\n").find("v.yaml:"), std::string::npos);
  EXPECT_NE(errorOf("name: [unclosed\n").find("YAML syntax error"), std::string::npos);
  EXPECT_EQ(errorOf(""), "v.yaml: empty vehicle profile");
  EXPECT_NE(errorOf("name: \"a b\"\n").find("a name is letters"), std::string::npos);
}

TEST(VehicleProfile, SpeedDependentBlockIsChecked) {
  const std::string base = kMinimal + "speed_dependent:\n  hover_power: 168\n  cruise:\n";
  const std::string entry = "    - {speed: 2, axis_powers: {positive_x: 1, negative_x: 1, positive_y: 1, "
                            "negative_y: 1, ascent: 1, descent: 1}}\n";
  EXPECT_TRUE(parseVehicleProfile(base + entry, "v.yaml").speed_dependent.has_value());
  EXPECT_NE(errorOf(base + entry + entry).find("v.yaml:11: speed_dependent.cruise[1].speed: 2 m/s appears twice"),
            std::string::npos)
      << errorOf(base + entry + entry);
  EXPECT_NE(errorOf(kMinimal + "speed_dependent:\n  hover_power: 168\n  cruise: []\n").find("non-empty list"),
            std::string::npos);
  EXPECT_NE(errorOf(kMinimal + "speed_dependent:\n  hover: 168\n").find("unknown key \"speed_dependent.hover\""),
            std::string::npos);
}

TEST(VehicleProfile, UnknownNameListsTheAvailableProfiles) {
  try {
    loadVehicleProfile("no_such_drone");
    FAIL();
  } catch (const InvalidInput& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("vehicle = \"no_such_drone\": no profile of that name in ", 0), 0u) << m;
    EXPECT_NE(m.find("linedrone"), std::string::npos) << m;
  }
  EXPECT_THROW(loadVehicleProfile("bad name"), InvalidInput);
  EXPECT_THROW(loadVehicleProfile("/nonexistent/x.yaml"), InvalidInput);
}

TEST(VehicleProfile, InlineYamlNodeForTheScenarioLoader) {
  const YAML::Node node = YAML::Load("vehicle:\n  name: inline\n  mass_kg: 0\n")["vehicle"];
  try {
    vehicleProfileFromYaml(node, "scenario.yaml");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()), "scenario.yaml:3: mass_kg: 0 kg: must be positive");
  }
}

}  // namespace
}  // namespace arena
