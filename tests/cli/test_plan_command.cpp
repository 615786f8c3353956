// `arena plan` and `arena vote` as a user runs them: bad input gives one line naming the file, the field and
// the value, a non-zero exit and no result file; a good scenario gives a result that `arena vote` re-reads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "arena/planner/planner.hpp"

#include "support/command.hpp"

namespace {

namespace fs = std::filesystem;

using arena::test::CommandRun;

CommandRun run(const std::string& args) { return arena::test::runArena(args); }

fs::path workDir(const std::string& name) {
  const fs::path dir = fs::path(ARENA_BINARY_DIR) / "tests" / "cli_work" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A small valid scenario on the real map, with a short budget.
std::string scenario(const std::string& extra_planner = "", const std::string& start = "[95.367, 15.637, 6.376]") {
  return "map: {file: " + std::string(ARENA_TEST_DATA_DIR) + "/map_test_3.bt}\n"
         "bounds: {min: [-35, -33, 1], max: [129, 72, 55]}\n"
         "start: {position: " + start + ", speed: 0}\n"
         "goal: {position: [59.367, -26.573, 44.997], speed: 0}\n"
         "distance_field: {resolution: 1.0}\n"
         "planner: {generations: 60" + extra_planner + "}\n";
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

void expectOneLineError(const CommandRun& r, const std::string& needle, const fs::path& out) {
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find(needle), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("arena: error: "), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out / "result.json")) << "a failed run left a result";
}

TEST(PlanCommand, BadInputIsOneLineNamingTheField) {
  const fs::path dir = workDir("bad");
  const fs::path out = dir / "out";
  expectOneLineError(run("plan " + (dir / "missing.yaml").string() + " --out " + out.string()), "missing.yaml", out);

  write(dir / "malformed.yaml", "map: {file: x.bt\nstart: [1, 2\n");
  expectOneLineError(run("plan " + (dir / "malformed.yaml").string() + " --out " + out.string()), "malformed YAML at line", out);

  write(dir / "unknown.yaml", scenario() + "colour: blue\n");
  expectOneLineError(run("plan " + (dir / "unknown.yaml").string() + " --out " + out.string()), "colour", out);

  write(dir / "population.yaml", scenario(", population: 41"));
  expectOneLineError(run("plan " + (dir / "population.yaml").string() + " --out " + out.string()), "planner.population = 41", out);

  write(dir / "collision.yaml", scenario("", "[105.5, -1.5, 10.5]"));  // at a leg of the pylon
  expectOneLineError(run("plan " + (dir / "collision.yaml").string() + " --out " + out.string()), "in collision", out);

  write(dir / "outside.yaml", scenario("", "[500, 0, 10]"));
  expectOneLineError(run("plan " + (dir / "outside.yaml").string() + " --out " + out.string()), "outside the planning bounds", out);

  // Free of voxels but inside a non-insertion zone (a box written by hand around that point).
  write(dir / "zone.yaml", scenario() + "zones:\n  - {label: \"cable-box\", center: [95.367, 15.637, 6.376], half_extents: [2, 2, 2]}\n");
  expectOneLineError(run("plan " + (dir / "zone.yaml").string() + " --out " + out.string()), "inside zone 'cable-box'", out);

  // Planner keys beyond the paper: each bad value refused on one line naming the key and the value.
  const struct {
    const char* file;
    const char* planner_extra;
    const char* expected;
  } bad_keys[] = {
      {"ladder.yaml", ", seed_speed_generation: -1", "planner.seed_speed_generation = -1"},
      {"clearing.yaml", ", seed_clearing_step: 0", "planner.seed_clearing_step = 0"},
      {"refinement.yaml", ", refinement_offspring: 41", "planner.refinement_offspring = 41"},
      {"refinement_start.yaml", ", refinement_start: 1.5", "planner.refinement_start = 1.5"},
      {"lattice.yaml", ", lattice_spacing: -2", "planner.lattice_spacing = -2"},
      {"other_ropes.yaml", ", seed_other_ropes: -1", "planner.seed_other_ropes = -1"},
      {"other_rope_levels.yaml", ", seed_other_rope_levels: -2", "planner.seed_other_rope_levels = -2"},
      {"other_rope_step.yaml", ", seed_other_rope_step: 0", "planner.seed_other_rope_step = 0"},
  };
  for (const auto& bad : bad_keys) {
    write(dir / bad.file, scenario(bad.planner_extra));
    expectOneLineError(run("plan " + (dir / bad.file).string() + " --out " + out.string()), bad.expected, out);
  }

  std::string no_map = scenario();
  no_map.replace(no_map.find("map_test_3.bt"), 13, "no_such_map.bt");
  write(dir / "nomap.yaml", no_map);
  expectOneLineError(run("plan " + (dir / "nomap.yaml").string() + " --out " + out.string()), "no_such_map.bt", out);
}

TEST(PlanCommand, BadOptionsAreOneLineNamingTheOption) {
  // CLI11's own checks printed their range digit by digit up to 1.8e308 and exited 105; NaN passed them.
  const fs::path dir = workDir("bad_options");
  const fs::path out = dir / "out";
  write(dir / "ok.yaml", scenario());
  const std::string plan = "plan " + (dir / "ok.yaml").string() + " --out " + out.string() + " ";
  const struct {
    const char* options;
    const char* expected;
  } bad_options[] = {
      {"--seed -1", "--seed: -1: must be in [0, 9000000000000000]"},
      {"--seed 9000000000000001", "--seed: 9000000000000001: must be in [0, 9000000000000000]"},
      {"--time-limit -1", "--time-limit: -1: must be >= 0"},
      {"--time-limit nan", "--time-limit: nan: expected a finite number"},
      {"--threads 0", "--threads: 0: must be in [1, 256]"},
      {"--generations abc", "--generations: abc: expected a whole number"},
      {"--generations 1e30", "--generations: 1e30: expected a whole number"},
      {"--colour blue", "blue"},
  };
  for (const auto& bad : bad_options) {
    const CommandRun r = run(plan + bad.options);
    expectOneLineError(r, bad.expected, out);
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  }
  // check's and report's counts, in the same words (they said "Value 1.5 not in range 1000 to 10000000").
  const std::string result = (dir / "absent.json").string() + " ";
  const struct {
    std::string arguments;
    const char* expected;
  } bad_counts[] = {
      {"check " + result + "--samples 1.5", "arena: error: --samples: 1.5: expected a whole number"},
      {"check " + result + "--samples 5", "arena: error: --samples: 5: must be in [1000, 10000000]"},
      {"report " + result + "--profile-samples 1", "arena: error: --profile-samples: 1: must be in [2, 100000]"},
  };
  for (const auto& bad : bad_counts) {
    const CommandRun r = run(bad.arguments);
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_EQ(r.out.rfind(bad.expected, 0), 0u) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  }
}

nlohmann::json readJson(const fs::path& path) { return nlohmann::json::parse(std::ifstream(path)); }

TEST(PlanCommand, PlansAndVotes) {
  const fs::path dir = workDir("good");
  write(dir / "scenario.yaml", scenario());
  const CommandRun planned = run("plan " + (dir / "scenario.yaml").string() + " --out " + (dir / "out").string() +
                          " --quiet --no-report --seed 5");
  ASSERT_EQ(planned.code, 0) << planned.out;
  ASSERT_TRUE(fs::exists(dir / "out" / "result.json"));
  ASSERT_TRUE(fs::exists(dir / "out" / "trajectory.csv"));
  std::ifstream csv(dir / "out" / "trajectory.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "t,x,y,z,vx,vy,vz,ax,ay,az,speed");
  const nlohmann::json result = readJson(dir / "out" / "result.json");
  EXPECT_EQ(result.at("status"), "ok");
  EXPECT_EQ(result.at("seed"), 5);  // --seed
  // Every hyperparameter is in the result with the value the plan ran with: the scenario's generations, the
  // library's defaults for the rest (the ladder's, the clearing's, the refinement's, the other ropes' included).
  const nlohmann::json& planner = result.at("parameters").at("planner");
  const arena::PlannerSettings defaults;
  EXPECT_EQ(planner.at("generations"), 60);
  EXPECT_EQ(planner.at("population"), defaults.population);
  EXPECT_EQ(planner.at("seed_speed_levels"), defaults.seed_speed_levels);
  EXPECT_EQ(planner.at("seed_speed_generation"), defaults.seed_speed_generation);
  EXPECT_EQ(planner.at("seed_clearing_rounds"), defaults.seed_clearing_rounds);
  EXPECT_EQ(planner.at("seed_clearing_step"), defaults.seed_clearing_step);
  EXPECT_EQ(planner.at("refinement_offspring"), defaults.refinement_offspring);
  EXPECT_EQ(planner.at("refinement_start"), defaults.refinement_start);
  EXPECT_EQ(planner.at("lattice_spacing"), defaults.lattice_spacing);
  EXPECT_EQ(planner.at("seed_other_ropes"), defaults.seed_other_ropes);
  EXPECT_EQ(planner.at("seed_other_rope_levels"), defaults.seed_other_rope_levels);
  EXPECT_EQ(planner.at("seed_other_rope_step"), defaults.seed_other_rope_step);
  // What the seeding and the clearing did, and the front's dense-check bookkeeping.
  const nlohmann::json& clearing = result.at("seed_clearing");
  EXPECT_GE(clearing.at("rounds").get<int>(), 0);
  EXPECT_LE(clearing.at("rounds").get<int>(), defaults.seed_clearing_rounds);
  EXPECT_TRUE(clearing.at("collision_free").is_boolean());
  EXPECT_GE(result.at("slowed_to_acceleration_limit").get<int>(), 0);
  // Where the seed came from: the authors' query needs a search, so the rope is RRT-Connect's or the lattice's.
  const std::string source = result.at("seeding").at("source");
  EXPECT_TRUE(source == "lattice" || source == "rrt_connect") << source;
  const std::size_t members = result.at("pareto").size();
  ASSERT_GE(members, 2u);
  const int selected = result.at("selected");
  ASSERT_GE(selected, 0);
  ASSERT_LT(selected, static_cast<int>(members));

  const CommandRun voted = run("vote " + (dir / "out" / "result.json").string() + " --risks battery=1 -o " +
                               (dir / "voted.json").string());
  EXPECT_EQ(voted.code, 0) << voted.out;
  EXPECT_EQ(voted.out.rfind("selected ", 0), 0u) << voted.out;
  EXPECT_NE(voted.out.find("battery 1.000"), std::string::npos) << voted.out;
  const nlohmann::json revoted = readJson(dir / "voted.json");
  EXPECT_EQ(revoted.at("risks").at("battery"), 1.0);
  EXPECT_EQ(revoted.at("risks").at("wind"), result.at("risks").at("wind"));
  ASSERT_EQ(revoted.at("pareto").size(), members);  // the same front, voted again
  for (std::size_t k = 0; k < members; ++k) {
    EXPECT_EQ(revoted["pareto"][k].at("objectives"), result["pareto"][k].at("objectives")) << k;
    EXPECT_EQ(revoted["pareto"][k].at("nurbs"), result["pareto"][k].at("nurbs")) << k;
  }
  const CommandRun bad_risk = run("vote " + (dir / "out" / "result.json").string() + " --risks gps=1");
  EXPECT_EQ(bad_risk.code, 2);
  EXPECT_NE(bad_risk.out.find("gps"), std::string::npos);
  // The independent check passes the result and the re-voted one (exit 0, the vote recomputed agrees) and
  // refuses one whose selection was edited to another member (exit 1).
  for (const char* file : {"out/result.json", "voted.json"}) {
    const CommandRun checked = run("check " + (dir / file).string() + " --samples 2000");
    EXPECT_EQ(checked.code, 0) << file << "\n" << checked.out;
    EXPECT_NE(checked.out.find("all checks passed"), std::string::npos) << checked.out;
  }
  nlohmann::json edited = result;
  edited["selected"] = (selected + 1) % static_cast<int>(members);
  write(dir / "edited.json", edited.dump(2));
  const CommandRun refused = run("check " + (dir / "edited.json").string() + " --samples 2000");
  EXPECT_EQ(refused.code, 1) << refused.out;
  EXPECT_NE(refused.out.find("FAILED selected"), std::string::npos) << refused.out;
}

TEST(PlanCommand, BothSelectionRulesGoThroughPlanVoteAndCheck) {
  const fs::path dir = workDir("selection");
  write(dir / "scenario.yaml", scenario());
  const std::string out = (dir / "out").string();
  ASSERT_EQ(run("plan " + (dir / "scenario.yaml").string() + " --out " + out + " -q --no-report --seed 5 --selection paper").code, 0);
  const nlohmann::json paper = readJson(dir / "out" / "result.json");
  EXPECT_EQ(paper["selection"], "paper");
  EXPECT_EQ(paper["parameters"]["selection"]["method"], "paper");
  EXPECT_FALSE(paper["coefficients"].contains("clearance"));
  // Re-selected with the arena rule at full wind: the result says so, carries the clearance weight and the
  // independent check agrees with its selection.
  const std::string revoted = (dir / "arena.json").string();
  const CommandRun voted = run("vote " + out + "/result.json --risks wind=1 --selection arena -o " + revoted);
  ASSERT_EQ(voted.code, 0) << voted.out;
  EXPECT_NE(voted.out.find("selection arena"), std::string::npos) << voted.out;
  const nlohmann::json arena = readJson(revoted);
  EXPECT_EQ(arena["selection"], "arena");
  EXPECT_GT(arena["coefficients"]["clearance"].get<double>(), 0.5);
  const CommandRun checked = run("check " + revoted + " --samples 2000");
  EXPECT_EQ(checked.code, 0) << checked.out;
  // The windy selection has at least the calm paper choice's minimum clearance.
  const auto clearance = [](const nlohmann::json& r) {
    return r["pareto"][r["selected"].get<std::size_t>()]["metrics"]["min_clearance_m"].get<double>();
  };
  EXPECT_GE(clearance(arena), clearance(paper));
  // An arena result without its clearance weight is bad input naming the field; an unknown rule too.
  nlohmann::json broken = arena;
  broken["coefficients"].erase("clearance");
  write(dir / "broken.json", broken.dump());
  const CommandRun refused = run("check " + (dir / "broken.json").string());
  EXPECT_EQ(refused.code, 2);
  EXPECT_NE(refused.out.find("coefficients.clearance"), std::string::npos) << refused.out;
  broken = arena;
  broken["selection"] = "best";
  write(dir / "unknown.json", broken.dump());
  const CommandRun unknown = run("vote " + (dir / "unknown.json").string());
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.out.find("selection = \"best\""), std::string::npos) << unknown.out;
  EXPECT_EQ(run("plan " + (dir / "scenario.yaml").string() + " --out " + out + " -q --selection best").code, 2);
}

}  // namespace
