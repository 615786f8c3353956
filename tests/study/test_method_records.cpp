// The planning method in the studies: each record names the method of its run (absent: arena), merges refuse the
// votes of two methods in one analysis, and the paper's method gets benchmark keys of its own, so that both
// methods' benchmark runs merge into one set.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "arena/core/error.hpp"
#include "arena/io/study_io.hpp"
#include "support/error_of.hpp"

namespace {

using namespace arena::study;
using arena::PlannerMethod;
using arena::PlannerSettings;

StudyRecord riskRecord(const StudyTask& task, PlannerMethod method) {
  StudyRecord r;
  r.task = task;
  r.scenario = "env1";
  r.status = "ok";
  r.front = {{12.5, 0.25, 4321.125, 12.6, 4330.5, 25.25, 3.5, 1.25}};
  r.selected = 0;
  r.selection = arena::SelectionMethod::paper;
  r.coefficients = {1.0 / 3, 1.0 / 3, 1.0 / 3};
  r.method = method;
  r.node_spacing = 5;
  r.generations = 1000;
  r.population = 40;
  return r;
}

TEST(MethodRecords, TheMethodRoundTripsAndOlderRecordsReadAsArena) {
  const std::vector<StudyTask> tasks = riskTasks(1, 0.5, {"wind"}, 3, false);
  const std::string paper = recordJson(riskRecord(tasks[0], PlannerMethod::paper));
  EXPECT_NE(paper.find("\"method\":\"paper\""), std::string::npos) << paper;
  EXPECT_EQ(parseRecord(paper, "p.jsonl:1").method, PlannerMethod::paper);
  EXPECT_EQ(recordJson(parseRecord(paper, "p.jsonl:1")), paper);
  std::string old = recordJson(riskRecord(tasks[0], PlannerMethod::arena));
  const std::string key = "\"method\":\"arena\",";
  ASSERT_NE(old.find(key), std::string::npos) << old;
  old.erase(old.find(key), key.size());
  EXPECT_EQ(parseRecord(old, "old.jsonl:1").method, PlannerMethod::arena);
  std::string bad = paper;
  bad.replace(bad.find("\"method\":\"paper\""), 16, "\"method\":\"fast\"");
  EXPECT_EQ(arena::test::errorOf([&] { parseRecord(bad, "f.jsonl:2"); }),
            "f.jsonl:2: method = \"fast\": expected arena or paper");
}

TEST(MethodRecords, MergesRefuseTwoMethodsInOneAnalysis) {
  const std::vector<StudyTask> tasks = riskTasks(1, 0.5, {"wind"}, 3, false);
  std::vector<StudyRecord> records{riskRecord(tasks[0], PlannerMethod::paper),
                                   riskRecord(tasks[1], PlannerMethod::paper)};
  EXPECT_EQ(mergeRecords(records).size(), 2u);
  records.push_back(riskRecord(tasks[2], PlannerMethod::arena));
  records.back().source = "arena.jsonl:3";
  const std::string message = arena::test::errorOf([&] { mergeRecords(records); });
  EXPECT_NE(message.find("arena.jsonl:3: run 'wind=1.0/run=0' of the risks study of 'env1': method = arena"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("merge each method's runs apart"), std::string::npos) << message;
}

TEST(MethodRecords, ThePapersBenchmarkRunsHaveKeysOfTheirOwn) {
  PlannerSettings arena_budget = paperBenchmarkSettings(PlannerSettings{});
  PlannerSettings paper_budget = arena_budget;
  paper_budget.method = PlannerMethod::paper;
  EXPECT_EQ(budgetTag(arena_budget), "");
  EXPECT_EQ(budgetTag(paper_budget), "method=paper");
  paper_budget.node_spacing = 5;
  EXPECT_EQ(budgetTag(paper_budget), "ds=5,gen=2500,pop=200,method=paper");
  const std::vector<StudyTask> arena_runs = benchmarkTasks(1, 9, {Objective::time}, budgetTag(arena_budget));
  const std::vector<StudyTask> paper_runs = benchmarkTasks(1, 9, {Objective::time}, "method=paper");
  EXPECT_EQ(arena_runs[0].key, "time/run=0");
  EXPECT_EQ(paper_runs[0].key, "time/method=paper/run=0");
  EXPECT_NE(arena_runs[0].seed, paper_runs[0].seed);
  // One benchmark set: both runs kept.
  std::vector<StudyRecord> both;
  for (const auto& [task, method] : {std::pair{arena_runs[0], PlannerMethod::arena},
                                     std::pair{paper_runs[0], PlannerMethod::paper}}) {
    StudyRecord r = riskRecord(task, method);
    r.selected = -1;
    both.push_back(r);
  }
  EXPECT_EQ(mergeRecords(both).size(), 2u);
}

}  // namespace
