// `arena map import | info | zones` as a user runs them: the files they write, and bad input as one line, exit 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <utility>
#include <vector>
#include <sstream>
#include <string>

#include "arena/core/error.hpp"
#include "arena/environment/octomap_io.hpp"
#include "arena/environment/point_cloud_import.hpp"
#include "arena/environment/zone_detection.hpp"
#include "arena/io/scenario_io.hpp"
#include "support/command.hpp"
#include "support/scratch.hpp"

namespace arena {
namespace {

const std::string kData = std::string(ARENA_TEST_DATA_DIR) + "/pointclouds/";

TEST(MapCommand, ImportInfoAndZones) {
  const std::string map = test::scratchPath("autzen.bt");
  const test::CommandRun import = test::runArena("map import " + kData + "autzen.las --resolution 2 -o " + map);
  ASSERT_EQ(import.code, 0) << import.out;
  const MapSidecar sidecar = readMapSidecar(test::scratchPath("autzen.yaml"));
  EXPECT_EQ(sidecar.epsg, 2994);
  EXPECT_EQ(sidecar.points, 106u);
  EXPECT_EQ(loadOctomap(map).resolution, 2.0);
  const test::CommandRun info = test::runArena("map info " + map);
  ASSERT_EQ(info.code, 0) << info.out;
  EXPECT_NE(info.out.find("resolution 2 m"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("EPSG 2994"), std::string::npos) << info.out;
  const std::string zones = test::scratchPath("zones.yaml");
  const test::CommandRun detect = test::runArena("map zones " + std::string(ARENA_TEST_DATA_DIR) + "/map_test_3.bt -o " + zones);
  ASSERT_EQ(detect.code, 0) << detect.out;
  std::ifstream in(zones);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("zones:\n  - label: \"conductor-1\""), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("catenary z = "), std::string::npos);
}

TEST(MapCommand, BadInputIsOneLineAndExitTwo) {
  const std::string out = test::scratchPath("bad.bt");
  const std::string cut = test::scratchPath("cut.las");
  {
    std::ifstream in(kData + "simple.las", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, 5000);
  }
  for (const auto& [args, part] : std::vector<std::pair<std::string, std::string>>{
           {"map import " + cut + " --resolution 1 -o " + out, "byte 107: the header counts 1065 points"},
           {"map import " + kData + "simple.las --resolution 0 -o " + out, "--resolution"},
           {"map import " + kData + "simple.las --resolution 1 --crop 1,2,3 -o " + out, "--crop = '1,2,3'"},
           {"map import " + kData + "simple.las --resolution 1 --classes 2,x -o " + out, "'x' is not a LAS class"},
           {"map import " + kData + "autzen.las " + kData + "simple1_4.las --resolution 1 -o " + out, "differs from"},
           {"map zones " + kData + "simple.las -o " + out, "is not an Octomap file"},
           {"map zones " + std::string(ARENA_TEST_DATA_DIR) + "/map_test_3.bt --kinds wire -o " + out, "'wire' is not"},
       }) {
    const test::CommandRun run = test::runArena(args);
    EXPECT_EQ(run.code, 2) << args << "\n" << run.out;
    EXPECT_NE(run.out.find(part), std::string::npos) << args << "\n" << run.out;
    EXPECT_EQ(std::count(run.out.begin(), run.out.end(), '\n'), 1) << run.out;
  }
}

TEST(MapCommand, ZonesAutoInAScenario) {
  const std::string path = test::scratchPath("auto.yaml");
  std::ofstream(path) << "map: {file: " << ARENA_TEST_DATA_DIR << "/map_test_3.bt}\n"
                      << "start: {position: [95.367, 15.637, 6.376], speed: 0.0}\n"
                      << "goal:  {position: [59.367, -26.573, 44.997], speed: 0.0}\nzones: auto\n";
  const Scenario s = loadScenario(path);
  EXPECT_TRUE(s.zones_auto);
  const std::vector<DetectedZone> found = detectZones(loadOctomap(std::string(ARENA_TEST_DATA_DIR) + "/map_test_3.bt"));
  ASSERT_EQ(s.zones.size(), found.size());
  ASSERT_FALSE(found.empty());
  for (std::size_t i = 0; i < found.size(); ++i) {
    EXPECT_EQ(s.zones[i].label, found[i].box.label);
    EXPECT_EQ(s.zones[i].center, found[i].box.center);
  }
  std::ofstream(path) << "map: {file: missing.bt}\nstart: {position: [0, 0, 1]}\ngoal: {position: [5, 0, 1]}\nzones: auto\n";
  try {
    loadScenario(path);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("zones: auto: octomap file"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace arena
