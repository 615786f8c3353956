// --method on the commands that plan, as a user runs them: `arena plan examples/powerline.yaml --method paper`
// gives a feasible front that `arena check` passes, result.json names the method and holds the settings the plan
// ran with, a revote keeps them, the scenario's planner.method is the default, and a bad name is one line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/command.hpp"

namespace {

namespace fs = std::filesystem;
using arena::test::CommandRun;
using nlohmann::json;

CommandRun run(const std::string& args) { return arena::test::runArena(args); }

fs::path workDir(const std::string& name) {
  const fs::path dir = fs::path(ARENA_BINARY_DIR) / "tests" / "cli_work" / ("method-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

json readJson(const fs::path& path) {
  std::ifstream in(path);
  return json::parse(in);
}

const std::string kPowerline = std::string(ARENA_SOURCE_DIR) + "/examples/powerline.yaml";

TEST(MethodOption, PaperOnThePowerlineExampleGivesAFrontTheCheckPasses) {
  const fs::path dir = workDir("paper");
  const CommandRun planned = run("plan " + kPowerline + " --method paper --no-report -q --out " + dir.string());
  ASSERT_EQ(planned.code, 0) << planned.out;
  const json result = readJson(dir / "result.json");
  EXPECT_EQ(result["status"], "ok");
  EXPECT_GE(result["pareto"].size(), 2u);
  // The settings the plan ran with: the paper's, whatever the scenario's planner block leaves at its defaults.
  const json& planner = result["parameters"]["planner"];
  EXPECT_EQ(planner["method"], "paper");
  EXPECT_EQ(planner["rrt_attempts"], 1);
  EXPECT_EQ(planner["rope_candidates"], 1);
  EXPECT_EQ(planner["lattice_spacing"], 0.0);
  EXPECT_EQ(planner["rope"], "published");
  EXPECT_EQ(planner["seed_clearing_rounds"], 0);
  EXPECT_EQ(planner["seed_speed_levels"], 0);
  EXPECT_EQ(planner["seed_other_ropes"], 0);
  EXPECT_EQ(planner["refinement_offspring"], 0);
  EXPECT_EQ(planner["constraint_handling"], "death_penalty");
  EXPECT_EQ(planner["generations"], 1000);
  EXPECT_EQ(planner["population"], 40);
  EXPECT_EQ(planner["position_sigma"], 15.0);
  EXPECT_EQ(result["seeding"]["rrt_attempts_made"], 1);
  const CommandRun checked = run("check " + (dir / "result.json").string());
  EXPECT_EQ(checked.code, 0) << checked.out;
  EXPECT_NE(checked.out.find("all checks passed"), std::string::npos) << checked.out;
  // A revote rewrites the selection and keeps the parameters.
  const CommandRun voted =
      run("vote " + (dir / "result.json").string() + " --risks wind=1 -o " + (dir / "revoted.json").string());
  ASSERT_EQ(voted.code, 0) << voted.out;
  EXPECT_EQ(readJson(dir / "revoted.json")["parameters"]["planner"], planner);
}

TEST(MethodOption, TheScenarioKeyIsTheDefaultAndTheOptionOverridesIt) {
  const fs::path dir = workDir("key");
  std::ifstream in(kPowerline);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string anchor = "planner:\n";
  text.replace(text.find(anchor), anchor.size(), "planner:\n  method: paper\n");
  const std::string map = "file: ../tests/data/map_test_3.bt";
  text.replace(text.find(map), map.size(), "file: " + std::string(ARENA_TEST_DATA_DIR) + "/map_test_3.bt");
  std::ofstream(dir / "paper.yaml") << text;
  const std::string scenario = (dir / "paper.yaml").string();
  ASSERT_EQ(run("plan " + scenario + " --generations 20 --no-report -q --out " + (dir / "a").string()).code, 0);
  EXPECT_EQ(readJson(dir / "a" / "result.json")["parameters"]["planner"]["method"], "paper");
  ASSERT_EQ(run("plan " + scenario + " --method arena --generations 20 --no-report -q --out " + (dir / "b").string())
                .code,
            0);
  const json arena = readJson(dir / "b" / "result.json")["parameters"]["planner"];
  EXPECT_EQ(arena["method"], "arena");
  EXPECT_EQ(arena["rrt_attempts"], 16);
  EXPECT_EQ(arena["rope"], "arena");
  EXPECT_EQ(arena["constraint_handling"], "constrained_domination");
}

TEST(MethodOption, StudiesRecordTheMethodOfTheirRuns) {
  const fs::path dir = workDir("study");
  const CommandRun r = run("study benchmark " + kPowerline +
                           " --method paper --runs 1 --objectives time --generations 20 --population 8 --threads 1 -q"
                           " --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const json parameters = readJson(dir / "parameters.json");
  EXPECT_EQ(parameters["benchmarks"]["planner"]["method"], "paper");
  EXPECT_EQ(parameters["benchmarks"]["planner"]["rrt_attempts"], 1);
  EXPECT_EQ(parameters["plans"]["planner"]["method"], "paper");
}

TEST(MethodOption, ABadMethodIsOneLineNamingTheOption) {
  const fs::path dir = workDir("bad");
  for (const std::string& command : {"plan " + kPowerline, "study risks " + kPowerline,
                                    "mission " + kPowerline + " --telemetry x.csv"}) {
    const CommandRun r = run(command + " --method pagmo --out " + (dir / "out").string());
    EXPECT_EQ(r.code, 2) << command << ": " << r.out;
    EXPECT_NE(r.out.find("--method: pagmo: expected arena or paper"), std::string::npos) << command << ": " << r.out;
    EXPECT_FALSE(fs::exists(dir / "out" / "result.json"));
  }
}

}  // namespace
