// End to end: `arena plan` on each of the seven example environments returns a non-empty front of feasible
// trajectories. The budget is cut to 60 generations to keep the test short; docs/scenarios.md lists the
// full-budget runs (1000 generations).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/scratch.hpp"

namespace {

namespace fs = std::filesystem;

class ExamplePlan : public ::testing::TestWithParam<int> {};

TEST_P(ExamplePlan, NonEmptyFeasibleFront) {
  const std::string cli = ARENA_CLI;
  if (cli.empty()) GTEST_SKIP() << "built without the arena CLI";
  const int env = GetParam();
  const std::string scenario = std::string(ARENA_SOURCE_DIR) + "/examples/env" + std::to_string(env) + "/scenario.yaml";
  const std::string out = arena::test::scratchPath("examples_plan_env" + std::to_string(env));
  fs::remove_all(out);
  const std::string command = "'" + cli + "' plan '" + scenario + "' --generations 60 --no-report --quiet --out '" +
                              out + "' > '" + out + ".log' 2>&1";
  const int code = std::system(command.c_str());
  std::ifstream log(out + ".log");
  const std::string output((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  ASSERT_EQ(code, 0) << command << "\n" << output;

  std::ifstream in(out + "/result.json");
  ASSERT_TRUE(in) << "no result.json";
  const nlohmann::json result = nlohmann::json::parse(in);
  const std::string status = result.at("status");
  EXPECT_TRUE(status == "ok" || status == "time_limit") << status;
  const auto& pareto = result.at("pareto");
  ASSERT_FALSE(pareto.empty()) << output;
  const double robot_radius = result.at("robot_radius");
  for (const auto& t : pareto) {
    // Feasible by the dense check: clear of the map by the robot radius, within the vehicle's limits.
    const auto& m = t.at("metrics");
    EXPECT_GE(m.at("min_clearance_m").get<double>(), robot_radius);
    EXPECT_LE(m.at("max_speed_mps").get<double>(), 2.0 * (1 + 1e-9));
    EXPECT_LE(m.at("max_accel_mps2").get<double>(), 2.2 * (1 + 1e-9));
    EXPECT_GT(m.at("length_m").get<double>(), 30.0);
  }
  EXPECT_GE(result.at("selected").get<int>(), 0);
  fs::remove_all(out);
  fs::remove(out + ".log");
}

INSTANTIATE_TEST_SUITE_P(Env, ExamplePlan, ::testing::Range(1, 8),
                         [](const ::testing::TestParamInfo<int>& info) { return "env" + std::to_string(info.param); });

}  // namespace
