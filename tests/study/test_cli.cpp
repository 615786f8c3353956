// `arena study` end to end with tiny budgets: two shards merged equal one unsharded study, --resume does
// nothing more, and bad options are one-line errors naming the option.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "arena/io/study_io.hpp"
#include "support/scratch.hpp"

namespace {

namespace fs = std::filesystem;
using namespace arena::study;

std::string readAll(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

int run(const std::string& args, const std::string& log) {
  const std::string command = "'" + std::string(ARENA_CLI) + "' study " + args + " > '" + log + "' 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

const std::string kScenario = std::string(ARENA_SOURCE_DIR) + "/examples/powerline.yaml";
const std::string kTiny = " --generations 4 --population 8 --node-spacing 5 -q ";

TEST(StudyCli, ShardsMergeToTheUnshardedStudy) {
  if (std::string(ARENA_CLI).empty()) GTEST_SKIP() << "built without the arena CLI";
  const std::string dir = arena::test::scratchPath("study_cli");
  fs::remove_all(dir);
  const std::string log = dir + ".log";
  ASSERT_EQ(run("benchmark '" + kScenario + "' --runs 1 --threads 2" + kTiny + "--out '" + dir + "/b'", log), 0)
      << readAll(log);
  const std::string bench = dir + "/b/runs.jsonl";
  ASSERT_EQ(readRecords(bench).size(), 3u);
  EXPECT_TRUE(fs::exists(dir + "/b/benchmark.md"));
  // Every setting of the runs beside their records: the plans' budget as given on the command line, the
  // benchmarks' (the same here: --generations and friends override both), the rest from the scenario.
  const std::string parameters = readAll(dir + "/b/parameters.json");
  EXPECT_NE(parameters.find("\"study\": \"benchmark\""), std::string::npos) << parameters;
  EXPECT_NE(parameters.find("\"generations\": 4"), std::string::npos) << parameters;
  EXPECT_NE(parameters.find("\"population\": 8"), std::string::npos) << parameters;
  EXPECT_NE(parameters.find("\"refinement_offspring\": 4"), std::string::npos) << parameters;
  EXPECT_NE(parameters.find("\"rope_candidates\": 2"), std::string::npos) << parameters;
  EXPECT_NE(parameters.find("\"benchmarks\": {"), std::string::npos) << parameters;
  const std::string sens = "sensitivity '" + kScenario + "' --runs 1 --step 0.5 --threads 2" + kTiny;
  ASSERT_EQ(run(sens + "--out '" + dir + "/all' --benchmarks '" + bench + "'", log), 0) << readAll(log);
  for (int i = 0; i < 2; ++i)
    ASSERT_EQ(run(sens + "--shard " + std::to_string(i) + "/2 --out '" + dir + "/shards'", log), 0) << readAll(log);
  EXPECT_FALSE(fs::exists(dir + "/shards/sensitivity.json"));  // shards are not analysed
  ASSERT_EQ(run("merge '" + dir + "/shards/runs-shard-1-of-2.jsonl' '" + dir + "/shards/runs-shard-0-of-2.jsonl' --out '" +
                    dir + "/merged' --benchmarks '" + bench + "'",
                log),
            0)
      << readAll(log);
  const auto all = mergeRecords(readRecords(dir + "/all/runs.jsonl"));
  const auto merged = readRecords(dir + "/merged/runs.jsonl");
  ASSERT_EQ(all.size(), 6u);  // (0,0,1) (0,.5,.5) (0,1,0) (.5,0,.5) (.5,.5,0) (1,0,0)
  ASSERT_EQ(merged.size(), all.size());
  for (std::size_t i = 0; i < all.size(); ++i) {
    EXPECT_EQ(merged[i].task.key, all[i].task.key);
    EXPECT_EQ(merged[i].task.seed, all[i].task.seed);
    EXPECT_EQ(merged[i].selected, all[i].selected);
    ASSERT_EQ(merged[i].front.size(), all[i].front.size()) << all[i].task.key;
    for (std::size_t k = 0; k < all[i].front.size(); ++k) EXPECT_EQ(merged[i].front[k].time, all[i].front[k].time);
  }
  for (const char* f : {"sensitivity.json", "sensitivity.md", "sensitivity-time.svg", "sensitivity-safety.svg",
                        "sensitivity-energy.svg"})
    EXPECT_TRUE(fs::exists(dir + "/merged/" + f)) << f;
  EXPECT_NE(readAll(dir + "/merged/sensitivity.md").find("hypervolume"), std::string::npos);
  EXPECT_NE(readAll(dir + "/merged/sensitivity-time.svg").find("<svg"), std::string::npos);

  // --resume with everything done runs nothing and keeps the file.
  const std::string before = readAll(dir + "/all/runs.jsonl");
  ASSERT_EQ(run(sens + "--resume --out '" + dir + "/all'", log), 0) << readAll(log);
  EXPECT_NE(readAll(log).find("6 runs (0 new)"), std::string::npos) << readAll(log);
  EXPECT_EQ(readAll(dir + "/all/runs.jsonl"), before);
  // --resume with another study seed refuses the file.
  EXPECT_EQ(run(sens + "--resume --seed 99 --out '" + dir + "/all'", log), 2);
  EXPECT_NE(readAll(log).find("another --seed"), std::string::npos) << readAll(log);
  fs::remove_all(dir);
  fs::remove(log);
}

TEST(StudyCli, SharedFrontsPlanEachFrontOnceAndShardWhole) {
  if (std::string(ARENA_CLI).empty()) GTEST_SKIP() << "built without the arena CLI";
  const std::string dir = arena::test::scratchPath("study_cli_shared");
  fs::remove_all(dir);
  const std::string log = dir + ".log";
  const std::string risks = "risks '" + kScenario + "' --runs 2 --step 0.5 --risks wind,battery --shared-fronts --threads 2" + kTiny;
  ASSERT_EQ(run(risks + "--out '" + dir + "/all'", log), 0) << readAll(log);
  const auto all = readRecords(dir + "/all/runs.jsonl");
  ASSERT_EQ(all.size(), 12u);  // 2 fronts x 2 risks x 3 levels
  std::set<std::uint64_t> seeds;
  for (const auto& r : all) {
    seeds.insert(r.task.seed);
    EXPECT_NE(r.task.key.find("/front="), std::string::npos) << r.task.key;
    // Every vote of a front carries the same front.
    for (const auto& other : all)
      if (other.task.seed == r.task.seed) {
        ASSERT_EQ(other.front.size(), r.front.size());
        for (std::size_t k = 0; k < r.front.size(); ++k) EXPECT_EQ(other.front[k].time, r.front[k].time);
      }
  }
  EXPECT_EQ(seeds.size(), 2u);
  // At level 0 the vote uses the base coefficients: the scenario's 1/3 each, or --base.
  for (const auto& r : all) {
    if (r.task.level == 0.0) {
      EXPECT_NEAR(r.coefficients.safety, 1.0 / 3.0, 1e-12) << r.task.key;
    }
  }
  ASSERT_EQ(run(risks + "--base time=0.25,safety=0.5,energy=0.25 --out '" + dir + "/base'", log), 0) << readAll(log);
  const auto based = readRecords(dir + "/base/runs.jsonl");
  ASSERT_EQ(based.size(), all.size());
  for (const auto& r : based)
    if (r.task.level == 0.0) {
      EXPECT_NEAR(r.coefficients.time, 0.25, 1e-12) << r.task.key;
      EXPECT_NEAR(r.coefficients.safety, 0.5, 1e-12) << r.task.key;
    }
  EXPECT_NE(readAll(dir + "/all/risks.md").find("12 votes on 2 shared fronts"), std::string::npos)
      << readAll(dir + "/all/risks.md");
  // The scenario's selection (arena: the example names none) in every record, the analysis and parameters.json.
  for (const auto& r : all) EXPECT_EQ(r.selection, arena::SelectionMethod::arena) << r.task.key;
  EXPECT_NE(readAll(dir + "/all/risks.md").find("Response to each risk (per shared front)"), std::string::npos);
  EXPECT_NE(readAll(dir + "/all/risks.json").find("\"response\": {"), std::string::npos);
  EXPECT_NE(readAll(dir + "/all/parameters.json").find("\"method\": \"arena\""), std::string::npos);
  EXPECT_TRUE(fs::exists(dir + "/all/risks-min_clearance.svg"));
  // --selection paper: the paper's vote on the same fronts; never merged or resumed with the arena's.
  ASSERT_EQ(run(risks + "--selection paper --out '" + dir + "/paper'", log), 0) << readAll(log);
  const auto paper = readRecords(dir + "/paper/runs.jsonl");
  ASSERT_EQ(paper.size(), all.size());
  for (const auto& r : paper) {
    EXPECT_EQ(r.selection, arena::SelectionMethod::paper) << r.task.key;
    EXPECT_EQ(r.coefficients.clearance, 0.0) << r.task.key;
  }
  EXPECT_NE(readAll(dir + "/paper/parameters.json").find("\"method\": \"paper\""), std::string::npos);
  EXPECT_NE(readAll(dir + "/paper/risks.md").find("selection paper"), std::string::npos);
  EXPECT_EQ(run("merge '" + dir + "/all/runs.jsonl' '" + dir + "/paper/runs.jsonl' --out '" + dir + "/mixed'", log), 2);
  EXPECT_NE(readAll(log).find("merge each selection's runs apart"), std::string::npos) << readAll(log);
  EXPECT_EQ(run(risks + "--selection paper --resume --out '" + dir + "/all'", log), 2);
  EXPECT_NE(readAll(log).find("another --selection?"), std::string::npos) << readAll(log);
  EXPECT_EQ(run(risks + "--selection votes --out '" + dir + "/bad'", log), 2);
  // Two shards hold one front each, and merge to the same records.
  for (int i = 0; i < 2; ++i) {
    ASSERT_EQ(run(risks + "--shard " + std::to_string(i) + "/2 --out '" + dir + "/shards'", log), 0) << readAll(log);
    const auto shard = readRecords(dir + "/shards/runs-shard-" + std::to_string(i) + "-of-2.jsonl");
    ASSERT_EQ(shard.size(), 6u);
    for (const auto& r : shard) EXPECT_EQ(r.task.run, i) << r.task.key;
  }
  ASSERT_EQ(run("merge '" + dir + "/shards/runs-shard-0-of-2.jsonl' '" + dir + "/shards/runs-shard-1-of-2.jsonl' --out '" +
                    dir + "/merged'",
                log),
            0)
      << readAll(log);
  const auto merged = readRecords(dir + "/merged/runs.jsonl");
  const auto sorted = mergeRecords(all);
  ASSERT_EQ(merged.size(), sorted.size());
  for (std::size_t i = 0; i < merged.size(); ++i) {
    EXPECT_EQ(merged[i].task.key, sorted[i].task.key);
    EXPECT_EQ(merged[i].selected, sorted[i].selected);
  }
  fs::remove_all(dir);
  fs::remove(log);
}

TEST(StudyCli, BadOptionsAreOneLineErrors) {
  if (std::string(ARENA_CLI).empty()) GTEST_SKIP() << "built without the arena CLI";
  const std::string dir = arena::test::scratchPath("study_cli_errors");
  const std::string log = dir + ".log";
  struct Case {
    std::string args, expected;
  };
  for (const Case& c : {Case{"sensitivity '" + kScenario + "' --shard 2/2 --out '" + dir + "'", "--shard = '2/2'"},
                        Case{"sensitivity '" + kScenario + "' --step 0.3 --out '" + dir + "'", "step = 0.3: "},
                        Case{"risks '" + kScenario + "' --risks wind,rain --out '" + dir + "'", "rain"},
                        Case{"risks '" + kScenario + "' --base safety=lots --out '" + dir + "'", "--base entry = 'safety=lots'"},
                        Case{"benchmark '" + kScenario + "' --objectives speed --out '" + dir + "'", "--objectives = 'speed'"},
                        Case{"benchmark '" + kScenario + "' --budget huge --out '" + dir + "'", "--budget = 'huge'"},
                        // Ran time twice and then found no safety or energy benchmark.
                        Case{"benchmark '" + kScenario + "' --objectives time,time --out '" + dir + "'",
                             "--objectives = 'time,time': time is given twice"},
                        // Named the scenario's planner.population; 10^6 ran out of memory.
                        Case{"benchmark '" + kScenario + "' --population 10 --out '" + dir + "'",
                             "--population = 10: NSGA-II needs a multiple of 4"},
                        Case{"benchmark '" + kScenario + "' --population 1000000 --out '" + dir + "'",
                             "--population: 1000000: must be in [8, 100000]"},
                        // "At Most 1 required but received 2".
                        Case{"benchmark '" + kScenario + "' --generations 1e30 --out '" + dir + "'",
                             "--generations: 1e30: expected a whole number"},
                        // Failed in the rope's own check, after the seeding, with the path's length to 16 digits.
                        Case{"benchmark '" + kScenario + "' --node-spacing 1e-9 --runs 1 --out '" + dir + "'",
                             "--node-spacing: planner.node_spacing = 1e-09: must be at least 0.533 m"}}) {
    EXPECT_EQ(run(c.args, log), 2) << c.args << "\n" << readAll(log);
    const std::string out = readAll(log);
    EXPECT_NE(out.find("arena: error: "), std::string::npos) << out;
    EXPECT_NE(out.find(c.expected), std::string::npos) << out;
    EXPECT_EQ(out.find('\n'), out.size() - 1) << out;
  }
  fs::remove_all(dir);
  fs::remove(log);
}

}  // namespace
