// End to end: `arena plan` on each of the seven example environments returns a non-empty front that the
// independent check (include/arena/check/result_check.hpp, what `arena check` runs) passes, held to the limits
// of the example's own scenario file. The budget is cut to 60 generations to keep the test short;
// docs/scenarios.md lists the full-budget runs (1000 generations).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <nlohmann/json.hpp>

#include "arena/check/result_check.hpp"
#include "arena/environment/octomap_io.hpp"
#include "arena/io/result_io.hpp"
#include "arena/io/scenario_io.hpp"

#include "support/scratch.hpp"

namespace {

namespace fs = std::filesystem;

class ExamplePlan : public ::testing::TestWithParam<int> {};

TEST_P(ExamplePlan, NonEmptyFrontPassesTheIndependentCheck) {
  const std::string cli = ARENA_CLI;
  if (cli.empty()) GTEST_SKIP() << "built without the arena CLI";
  const int env = GetParam();
  const std::string scenario_path =
      std::string(ARENA_SOURCE_DIR) + "/examples/env" + std::to_string(env) + "/scenario.yaml";
  const std::string out = arena::test::scratchPath("examples_plan_env" + std::to_string(env));
  fs::remove_all(out);
  const std::string command = "'" + cli + "' plan '" + scenario_path + "' --generations 60 --no-report --quiet --out '" +
                              out + "' > '" + out + ".log' 2>&1";
  const int code = std::system(command.c_str());
  std::ifstream log(out + ".log");
  const std::string output((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  ASSERT_EQ(code, 0) << command << "\n" << output;

  // The limits come from the scenario file, not from the result: the result must carry them as given.
  const arena::Scenario scenario = arena::loadScenario(scenario_path);
  const arena::SavedResult result = arena::readSavedResult(out + "/result.json");
  EXPECT_EQ(result.robot_radius, scenario.robot_radius);
  EXPECT_EQ(result.max_speed, scenario.limits.max_speed);
  EXPECT_EQ(result.max_acceleration, scenario.limits.max_acceleration);
  EXPECT_EQ(result.min_speed, scenario.limits.min_speed);
  EXPECT_EQ(result.start.position, scenario.start.position);
  EXPECT_EQ(result.goal.position, scenario.goal.position);
  EXPECT_EQ(fs::weakly_canonical(result.map_file), fs::weakly_canonical(scenario.map_file));
  // No deadline was given: the plan ran its generations.
  EXPECT_EQ(nlohmann::json::parse(std::ifstream(out + "/result.json")).at("status"), "ok");
  ASSERT_FALSE(result.nurbs.empty()) << output;

  // Every trajectory re-evaluated from its NURBS block alone against the scenario's raw voxels.
  const arena::ResultCheck check = arena::checkResult(result, arena::loadOctomap(scenario.map_file));
  for (const std::string& failure : check.failures) ADD_FAILURE() << failure;
  ASSERT_EQ(check.trajectories.size(), result.nurbs.size());
  const double straight = (scenario.goal.position - scenario.start.position).norm();
  for (std::size_t i = 0; i < check.trajectories.size(); ++i) {
    SCOPED_TRACE("pareto[" + std::to_string(i) + "]");
    const arena::TrajectoryCheck& t = check.trajectories[i];
    EXPECT_TRUE(t.well_formed);
    EXPECT_TRUE(t.within_bounds);
    EXPECT_GE(t.min_clearance_m, scenario.robot_radius);
    EXPECT_LE(t.max_speed_mps, scenario.limits.max_speed * (1 + 1e-9));
    EXPECT_LE(t.max_path_accel_mps2, scenario.limits.max_acceleration * (1 + arena::kCheckPathAccelerationTolerance));
    EXPECT_LE(t.max_accel_mps2, scenario.limits.max_acceleration * (1 + arena::kCheckAccelerationTolerance));
    EXPECT_LE(t.end_position_gap_m, arena::kCheckEndTolerance);
    EXPECT_LE(t.end_speed_gap_mps, arena::kCheckEndTolerance);
    // Chords from the start to the goal (to the end gaps) are at least as long as the straight segment.
    EXPECT_GE(t.length_m, straight - 2 * arena::kCheckEndTolerance);
  }
  EXPECT_GE(result.front.selected, 0);
  EXPECT_EQ(result.front.selected, check.expected_selection);
  fs::remove_all(out);
  fs::remove(out + ".log");
}

INSTANTIATE_TEST_SUITE_P(Env, ExamplePlan, ::testing::Range(1, 8),
                         [](const ::testing::TestParamInfo<int>& info) { return "env" + std::to_string(info.param); });

}  // namespace
