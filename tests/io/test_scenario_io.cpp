// The scenario file's distance-field resolution: the default taken from the map, and the error for one the
// map cannot have.
#include <gtest/gtest.h>

#include <string>

#include "arena/core/error.hpp"
#include "arena/io/scenario_io.hpp"

namespace arena {
namespace {

std::string scenarioText(const std::string& distance_field) {
  return "map: {file: " + std::string(ARENA_TEST_DATA_DIR) + "/map_test_3.bt}\n"
         "bounds: {min: [-35, -33, 1], max: [129, 72, 55]}\n"
         "start: {position: [95.367, 15.637, 6.376], speed: 0}\n"
         "goal: {position: [59.367, -26.573, 44.997], speed: 0}\n" +
         distance_field;
}

TEST(ScenarioIo, DefaultFieldResolutionIsTheLargestVoxelFractionUpToHalfAMetre) {
  EXPECT_DOUBLE_EQ(defaultFieldResolution(0.5), 0.5);
  EXPECT_DOUBLE_EQ(defaultFieldResolution(1.0), 0.5);
  EXPECT_DOUBLE_EQ(defaultFieldResolution(0.2), 0.2);
  EXPECT_DOUBLE_EQ(defaultFieldResolution(0.3), 0.3);
  EXPECT_DOUBLE_EQ(defaultFieldResolution(1.2), 0.4);  // 1.2 / 3
  EXPECT_DOUBLE_EQ(defaultFieldResolution(2.0), 0.5);
  EXPECT_DOUBLE_EQ(defaultFieldResolution(0.75), 0.375);
  EXPECT_THROW(defaultFieldResolution(0.0), InvalidInput);
}

TEST(ScenarioIo, FieldResolutionComesFromTheMapWhenLeftOut) {
  const Scenario s = parseScenario(scenarioText(""), "/tmp/default-field.yaml");
  EXPECT_LE(s.field_resolution, 0.0);  // not known before the map is loaded
  const LoadedEnvironment loaded = buildEnvironment(s, 2);
  EXPECT_DOUBLE_EQ(loaded.environment->settings().field_resolution, defaultFieldResolution(loaded.map.resolution));
  EXPECT_DOUBLE_EQ(loaded.environment->field().resolution(), loaded.environment->settings().field_resolution);
}

TEST(ScenarioIo, AFieldResolutionTheMapCannotHaveNamesTheFieldAndTheChoices) {
  const Scenario s = parseScenario(scenarioText("distance_field: {resolution: 0.3}\n"), "/tmp/bad-field.yaml");
  try {
    buildEnvironment(s, 1);
    FAIL() << "no error";
  } catch (const InvalidInput& e) {
    const std::string what = e.what();
    // map_test_3 has 1 m voxels.
    EXPECT_NE(what.find("/tmp/bad-field.yaml: distance_field.resolution = 0.3: must be the map's voxel size 1 m divided "
                        "by an integer from 1 to 1024 (1, 0.5, 0.333333, ...)"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("leave it out for 0.5"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace arena
