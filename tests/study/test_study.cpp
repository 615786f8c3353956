// Study tasks, seeds, shards, the thread pool and the JSON-lines records.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <set>
#include <stdexcept>
#include <thread>

#include "arena/core/error.hpp"
#include "arena/io/study_io.hpp"
#include "support/scratch.hpp"

namespace {

using namespace arena::study;
using arena::PlannerSettings;

TEST(Tasks, SimplexHas66PointsSummingToOne) {
  const auto tasks = sensitivityTasks(3, 0.1, 7);
  ASSERT_EQ(tasks.size(), 66u * 3u);
  std::set<std::string> keys;
  std::set<std::uint64_t> seeds;
  for (const auto& t : tasks) {
    EXPECT_NEAR(t.coefficients.time + t.coefficients.safety + t.coefficients.energy, 1.0, 1e-12);
    EXPECT_GE(t.coefficients.energy, 0.0);
    keys.insert(t.key);
    seeds.insert(t.seed);
  }
  EXPECT_EQ(keys.size(), tasks.size());
  EXPECT_EQ(seeds.size(), tasks.size());
  EXPECT_EQ(tasks.front().key, "kT=0.0,kS=0.0,kE=1.0/run=0");
  EXPECT_EQ(tasks.back().key, "kT=1.0,kS=0.0,kE=0.0/run=2");
}

TEST(Tasks, SeedsDependOnTheKeyAndStudySeedOnly) {
  const auto one = sensitivityTasks(1, 0.1, 7);
  const auto three = sensitivityTasks(3, 0.1, 7);
  EXPECT_EQ(one[0].key, three[0].key);
  EXPECT_EQ(one[0].seed, three[0].seed);
  EXPECT_EQ(one[1].key, three[3].key);
  EXPECT_EQ(one[1].seed, three[3].seed);
  EXPECT_NE(sensitivityTasks(1, 0.1, 8)[0].seed, one[0].seed);
  EXPECT_EQ(runSeed(7, "time/run=0"), benchmarkTasks(2, 7)[0].seed);
  EXPECT_LT(runSeed(7, "x"), 1ull << 63);
}

TEST(Tasks, BenchmarksAndRisks) {
  const auto b = benchmarkTasks(4, 1);
  ASSERT_EQ(b.size(), 12u);
  EXPECT_EQ(b[4].objective, Objective::safety);
  EXPECT_EQ(b[4].key, "safety/run=0");
  PlannerSettings other = paperBenchmarkSettings(PlannerSettings{});
  EXPECT_EQ(budgetTag(other), "");
  other.node_spacing = 5;
  EXPECT_EQ(budgetTag(other), "ds=5,gen=2500,pop=200");
  const auto tagged = benchmarkTasks(1, 1, {Objective::time}, budgetTag(other));
  ASSERT_EQ(tagged.size(), 1u);
  EXPECT_EQ(tagged[0].key, "time/ds=5,gen=2500,pop=200/run=0");
  EXPECT_NE(tagged[0].seed, b[0].seed);
  const auto r = riskTasks(2, 0.1, {"wind", "battery"}, 1);
  ASSERT_EQ(r.size(), 2u * 11u * 2u);
  EXPECT_EQ(r[0].key, "wind=0.0/run=0");
  EXPECT_DOUBLE_EQ(r[21].level, 1.0);
  EXPECT_EQ(r[22].risk, "battery");
  // Shared fronts: the same tasks, keyed by front; the levels of one front share its seed.
  const auto shared = riskTasks(2, 0.1, {"wind", "battery"}, 1, true);
  ASSERT_EQ(shared.size(), r.size());
  EXPECT_EQ(shared[1].key, "wind=0.0/front=1");
  EXPECT_EQ(shared[1].run, 1);
  for (const auto& t : shared) EXPECT_EQ(t.seed, shared[static_cast<std::size_t>(t.run)].seed) << t.key;
  EXPECT_NE(shared[0].seed, shared[1].seed);
  EXPECT_EQ(shared[0].seed, runSeed(1, "front=0"));
  EXPECT_NE(r[0].seed, r[2].seed);  // without: a seed per run
  const auto groups = groupBySeed(shared);
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].size(), 22u);
  EXPECT_EQ(groups[1].front().key, "wind=0.0/front=1");
  EXPECT_EQ(groupBySeed(r).size(), r.size());
  EXPECT_THROW(riskTasks(1, 0.1, {"rain"}, 1), arena::InvalidInput);
  EXPECT_THROW(riskTasks(1, 0.1, {"wind", "wind"}, 1), arena::InvalidInput);
  EXPECT_THROW(sensitivityTasks(1, 0.3, 1), arena::InvalidInput);  // 1/0.3 is not an integer
  EXPECT_THROW(sensitivityTasks(0, 0.1, 1), arena::InvalidInput);
  EXPECT_EQ(sensitivityTasks(1, 0.05, 1).size(), 231u);  // (21 · 22) / 2
}

TEST(Shards, PartitionTheTasks) {
  const auto tasks = sensitivityTasks(3, 0.1, 1);
  std::multiset<std::string> seen;
  for (int i = 0; i < 7; ++i)
    for (const auto& t : shardTasks(tasks, i, 7)) seen.insert(t.key);
  EXPECT_EQ(seen.size(), tasks.size());
  for (const auto& t : tasks) EXPECT_EQ(seen.count(t.key), 1u);
  EXPECT_EQ(shardTasks(tasks, 0, 1).size(), tasks.size());
  EXPECT_THROW(shardTasks(tasks, 7, 7), arena::InvalidInput);
  // Shared fronts are sharded whole: five fronts over two shards, each front's 22 tasks in one shard.
  const auto shared = riskTasks(5, 0.1, {"wind", "battery"}, 1, true);
  const auto first = shardTasks(shared, 0, 2, true), second = shardTasks(shared, 1, 2, true);
  EXPECT_EQ(first.size(), 3u * 22u);
  EXPECT_EQ(second.size(), 2u * 22u);
  for (const auto& t : first) EXPECT_EQ(t.run % 2, 0) << t.key;
  for (const auto& t : second) EXPECT_EQ(t.run % 2, 1) << t.key;
}

TEST(Shards, ParseIOfN) {
  EXPECT_EQ(parseShard("3/8"), std::make_pair(3, 8));
  EXPECT_EQ(parseShard("0/1"), std::make_pair(0, 1));
  for (const char* bad : {"8/8", "-1/4", "1/0", "1", "a/4", "1/4x", "/4", "1/"}) {
    try {
      parseShard(bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const arena::InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find("--shard"), std::string::npos) << e.what();
    }
  }
}

TEST(RunTasks, EveryTaskOnceOnTwoThreads) {
  const auto tasks = riskTasks(3, 0.1, {"wind", "battery"}, 1);
  std::multiset<std::string> done;
  runTasks(
      tasks, 2,
      [](const StudyTask& t) {
        StudyRecord r;
        r.task = t;
        return r;
      },
      [&](const StudyRecord& r) { done.insert(r.task.key); });
  EXPECT_EQ(done.size(), tasks.size());
  for (const auto& t : tasks) EXPECT_EQ(done.count(t.key), 1u);
}

TEST(RunTasks, AnExceptionStopsAndIsRethrown) {
  const auto tasks = benchmarkTasks(50, 1);  // 150 tasks; "time/run=3" is the fourth
  for (int threads : {1, 2}) {
    std::atomic<int> started{0};
    EXPECT_THROW(runTasks(
                     tasks, threads,
                     [&](const StudyTask& t) -> StudyRecord {
                       ++started;
                       if (t.key == "time/run=3") throw arena::InvalidInput("bad run");
                       // Tasks that take a while, as real plans do: the other worker must stop at its next
                       // task, not run through the whole list while the exception travels.
                       std::this_thread::sleep_for(std::chrono::milliseconds(2));
                       StudyRecord r;
                       r.task = t;
                       return r;
                     },
                     [](const StudyRecord&) {}),
                 arena::InvalidInput);
    if (threads == 1)
      EXPECT_EQ(started.load(), 4);
    else
      EXPECT_LT(started.load(), 50) << threads << " threads";
  }
}

StudyRecord sampleRecord() {
  StudyRecord r;
  r.task = sensitivityTasks(2, 0.1, 5)[7];
  r.scenario = "env1-powerline";
  r.status = "ok";
  r.reason = "";
  r.front = {{12.5, 0.25, 4321.125, 12.6, 4330.5, 25.25, 3.5, 1.25}, {14.0, 0.125, 5000, 14.1, 5010, 26, 4.5, 2}};
  r.selected = 1;
  r.coefficients = r.task.coefficients;
  r.node_spacing = 5;
  r.generations = 1000;
  r.population = 40;
  r.generations_run = 1000;
  r.evaluations = 40000;
  r.total_ms = 1234.5;
  return r;
}

TEST(Records, RoundTripThroughJsonLines) {
  const StudyRecord r = sampleRecord();
  const std::string line = recordJson(r);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  const StudyRecord back = parseRecord(line, "here");
  EXPECT_EQ(back.task.key, r.task.key);
  EXPECT_EQ(back.task.seed, r.task.seed);
  EXPECT_EQ(back.task.kind, StudyKind::sensitivity);
  EXPECT_DOUBLE_EQ(back.task.coefficients.safety, r.task.coefficients.safety);
  EXPECT_EQ(back.selected, 1);
  ASSERT_EQ(back.front.size(), 2u);
  EXPECT_DOUBLE_EQ(back.front[0].energy, 4321.125);
  EXPECT_DOUBLE_EQ(back.front[1].min_clearance_m, 2);
  EXPECT_EQ(back.evaluations, 40000u);
  EXPECT_EQ(recordJson(back), line);
}

TEST(Records, BadLinesNameTheField) {
  const std::string line = recordJson(sampleRecord());
  auto message = [](const std::string& text) {
    try {
      parseRecord(text, "f.jsonl:3");
    } catch (const arena::InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  // The column within the line, without nlohmann's "[json.exception.parse_error.101]" tag or its "line 1".
  EXPECT_EQ(message("{"), "f.jsonl:3: not valid JSON at column 2: syntax error while parsing object key - unexpected "
                          "end of input; expected string literal");
  std::string no_seed = line;
  no_seed.replace(no_seed.find("\"seed\""), 6, "\"sead\"");
  EXPECT_NE(message(no_seed).find("f.jsonl:3: seed: missing"), std::string::npos) << message(no_seed);
  std::string bad_selected = line;
  bad_selected.replace(bad_selected.find("\"selected\":1"), 12, "\"selected\":9");
  EXPECT_NE(message(bad_selected).find("selected = 9"), std::string::npos) << message(bad_selected);
  std::string bad_study = line;
  bad_study.replace(bad_study.find("\"sensitivity\""), 13, "\"sensitivty\"");
  EXPECT_NE(message(bad_study).find("sensitivty"), std::string::npos);
  // Nonsense that used to be analysed (exit 0), or blamed on a command-line option.
  const auto edited = [&](const std::string& from, const std::string& to) {
    std::string text = line;
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
  };
  EXPECT_EQ(message(edited("\"status\":\"ok\"", "\"status\":\"nonsense\"")),
            "f.jsonl:3: status = \"nonsense\": expected ok, time_limit, no_path or no_feasible_trajectory");
  EXPECT_EQ(message(edited("\"status\":\"ok\"", "\"status\":\"no_path\"")),
            "f.jsonl:3: status = \"no_path\": a run with a front is ok or time_limit");
  EXPECT_EQ(message(edited("\"selected\":1", "\"selected\":-1")), "f.jsonl:3: selected = -1: not an index into the front of 2");
  EXPECT_EQ(message(edited("[12.5,", "[-12.5,")), "f.jsonl:3: front[0][0] = -12.5: the time cost is finite and >= 0");
  EXPECT_EQ(message(edited("\"total_ms\":1234.5", "\"total_ms\":1e400")),
            "f.jsonl:3: a number out of range: number overflow parsing '1e400'");
  EXPECT_EQ(message(edited("\"population\":40", "\"population\":-1")).rfind("f.jsonl:3: budget = ", 0), 0u);
  EXPECT_EQ(message(edited("\"scenario\":\"env1-powerline\"", "\"scenario\":\"\"")),
            "f.jsonl:3: scenario = \"\": expected the scenario's name");
  StudyRecord negative = sampleRecord();
  negative.task.coefficients.time = -4;
  const std::string point = recordJson(negative);
  EXPECT_NE(message(point).find("f.jsonl:3: point = "), std::string::npos) << message(point);
  EXPECT_NE(message(point).find(": coefficients are finite and >= 0"), std::string::npos) << message(point);
  StudyRecord risk = sampleRecord();
  risk.task = riskTasks(1, 0.5, {"wind"}, 5)[1];
  const std::string risk_line = recordJson(risk);
  std::string bad_risk = risk_line;
  bad_risk.replace(bad_risk.find("\"risk\":\"wind\""), 13, "\"risk\":\"rain\"");
  EXPECT_EQ(message(bad_risk), "f.jsonl:3: risk = \"rain\": expected wind, communication, localization or battery");
  std::string bad_level = risk_line;
  bad_level.replace(bad_level.find("\"level\":"), 8, "\"level\":-7,\"x\":");
  EXPECT_NE(message(bad_level).find("f.jsonl:3: level = -7: a risk level is in [0, 1]"), std::string::npos)
      << message(bad_level);
}

TEST(Merge, ShardsInAnyOrderGiveTheSameFile) {
  std::vector<StudyRecord> records;
  for (const auto& t : sensitivityTasks(2, 0.25, 3)) {
    StudyRecord r = sampleRecord();
    r.task = t;
    r.coefficients = t.coefficients;
    records.push_back(r);
  }
  std::vector<StudyRecord> shuffled(records.rbegin(), records.rend());
  shuffled.push_back(records[4]);  // a duplicate (the same run in two shards)
  auto text = [](const std::vector<StudyRecord>& rs) {
    std::string out;
    for (const auto& r : mergeRecords(rs)) out += recordJson(r) + "\n";
    return out;
  };
  EXPECT_EQ(text(records), text(shuffled));
  EXPECT_EQ(mergeRecords(shuffled).size(), records.size());
  StudyRecord conflict = records[2];
  conflict.task.seed += 1;
  shuffled.push_back(conflict);
  EXPECT_THROW(mergeRecords(shuffled), arena::InvalidInput);
}

TEST(Merge, ReadsFilesWithTheirLineNumbers) {
  const std::string path = arena::test::scratchPath("records.jsonl");
  {
    std::ofstream out(path);
    out << recordJson(sampleRecord()) << "\n\n" << "{\"schema_version\": 2}\n";
  }
  try {
    readRecords(path);
    ADD_FAILURE() << "accepted";
  } catch (const arena::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":3: schema_version = 2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(readRecords(path + ".missing"), arena::InvalidInput);
}

}  // namespace
