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

// Each task a group of its own.
std::vector<std::vector<StudyTask>> oneTaskGroups(const std::vector<StudyTask>& tasks) {
  std::vector<std::vector<StudyTask>> groups;
  for (const auto& t : tasks) groups.push_back({t});
  return groups;
}

TEST(RunTaskGroups, EveryTaskOnceOnTwoThreads) {
  const auto tasks = riskTasks(3, 0.1, {"wind", "battery"}, 1);
  std::multiset<std::string> done;
  runTaskGroups(
      oneTaskGroups(tasks), 2,
      [](const std::vector<StudyTask>& group) {
        StudyRecord r;
        r.task = group.front();
        return std::vector<StudyRecord>{r};
      },
      [&](const StudyRecord& r) { done.insert(r.task.key); });
  EXPECT_EQ(done.size(), tasks.size());
  for (const auto& t : tasks) EXPECT_EQ(done.count(t.key), 1u);
}

TEST(RunTaskGroups, AnExceptionStopsAndIsRethrown) {
  const auto tasks = benchmarkTasks(50, 1);  // 150 tasks; "time/run=3" is the fourth
  for (int threads : {1, 2}) {
    std::atomic<int> started{0};
    EXPECT_THROW(runTaskGroups(
                     oneTaskGroups(tasks), threads,
                     [&](const std::vector<StudyTask>& group) -> std::vector<StudyRecord> {
                       const StudyTask& t = group.front();
                       ++started;
                       if (t.key == "time/run=3") throw arena::InvalidInput("bad run");
                       // Tasks that take a while, as real plans do: the other worker must stop at its next
                       // task, not run through the whole list while the exception travels.
                       std::this_thread::sleep_for(std::chrono::milliseconds(2));
                       StudyRecord r;
                       r.task = t;
                       return std::vector<StudyRecord>{r};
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

TEST(Records, SelectionAndClearanceRoundTrip) {
  StudyRecord r = sampleRecord();
  r.task = riskTasks(1, 0.5, {"wind"}, 5, true)[1];  // wind = 0.5
  r.selection = arena::SelectionMethod::arena;
  r.coefficients = arena::arenaCoefficients({0.5, 0, 0, 0}, {0.25, 0.5, 0.25});
  ASSERT_GT(r.coefficients.clearance, 0.0);
  const std::string line = recordJson(r);
  EXPECT_NE(line.find("\"selection\":\"arena\""), std::string::npos) << line;
  EXPECT_NE(line.find("\"clearance\":"), std::string::npos) << line;
  const StudyRecord back = parseRecord(line, "here");
  EXPECT_EQ(back.selection, arena::SelectionMethod::arena);
  EXPECT_DOUBLE_EQ(back.coefficients.clearance, r.coefficients.clearance);
  EXPECT_DOUBLE_EQ(back.coefficients.time, r.coefficients.time);
  EXPECT_EQ(recordJson(back), line);
  // Under the paper's vote: "selection": "paper" and no clearance weight.
  StudyRecord paper = sampleRecord();
  paper.selection = arena::SelectionMethod::paper;
  const std::string paper_line = recordJson(paper);
  EXPECT_NE(paper_line.find("\"selection\":\"paper\""), std::string::npos) << paper_line;
  EXPECT_EQ(paper_line.find("clearance\":"), std::string::npos) << paper_line;
  EXPECT_EQ(parseRecord(paper_line, "here").selection, arena::SelectionMethod::paper);
  // Benchmarks are not voted: no selection.
  StudyRecord bench = sampleRecord();
  bench.task = benchmarkTasks(1, 5)[0];
  bench.front.resize(1);
  bench.selected = -1;
  EXPECT_EQ(recordJson(bench).find("selection"), std::string::npos);
}

TEST(Records, WithoutSelectionReadAsPaper) {
  // A record as arena wrote them before the arena selection: no "selection" key, three coefficients.
  StudyRecord r = sampleRecord();
  std::string line = recordJson(r);
  const std::string key = "\"selection\":\"paper\",";
  ASSERT_NE(line.find(key), std::string::npos) << line;
  line.erase(line.find(key), key.size());
  const StudyRecord old = parseRecord(line, "old.jsonl:1");
  EXPECT_EQ(old.selection, arena::SelectionMethod::paper);
  EXPECT_EQ(old.coefficients.clearance, 0.0);
  EXPECT_EQ(old.selected, 1);
  // A bad name, and a clearance weight under the paper's vote, are refused.
  std::string bad = recordJson(r);
  bad.replace(bad.find("\"selection\":\"paper\""), 19, "\"selection\":\"vote\"");
  try {
    parseRecord(bad, "f.jsonl:2");
    ADD_FAILURE() << "accepted";
  } catch (const arena::InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()), "f.jsonl:2: selection = \"vote\": expected arena or paper");
  }
  StudyRecord weighted = sampleRecord();
  weighted.selection = arena::SelectionMethod::arena;
  weighted.coefficients.clearance = 0.2;
  std::string as_paper = recordJson(weighted);
  as_paper.replace(as_paper.find("\"selection\":\"arena\""), 19, "\"selection\":\"paper\"");
  EXPECT_THROW(parseRecord(as_paper, "f.jsonl:3"), arena::InvalidInput);
}

TEST(Merge, RefusesToMixSelections) {
  std::vector<StudyRecord> records;
  for (const auto& t : riskTasks(2, 0.5, {"wind"}, 3, true)) {
    StudyRecord r = sampleRecord();
    r.task = t;
    r.selection = arena::SelectionMethod::arena;
    records.push_back(r);
  }
  EXPECT_EQ(mergeRecords(records).size(), records.size());
  // The same key voted with the other rule (the same plan, another selection).
  StudyRecord other = records[0];
  other.selection = arena::SelectionMethod::paper;
  other.source = "paper.jsonl:1";
  std::vector<StudyRecord> same_key = records;
  same_key.push_back(other);
  try {
    mergeRecords(same_key);
    ADD_FAILURE() << "accepted";
  } catch (const arena::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("paper.jsonl:1: run 'wind=0.0/front=0' of the risks study of "
                                         "'env1-powerline': selection = paper"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("merge each selection's runs apart"), std::string::npos) << e.what();
  }
  // Another key of the same study and scenario: one analysis would mix them, refused as well.
  std::vector<StudyRecord> one_analysis{records[0]};
  StudyRecord paper_run = records[3];
  paper_run.selection = arena::SelectionMethod::paper;
  one_analysis.push_back(paper_run);
  EXPECT_THROW(mergeRecords(one_analysis), arena::InvalidInput);
  EXPECT_THROW(summariseRisks(one_analysis, std::nullopt), arena::InvalidInput);
  // Another scenario or study may use another rule.
  paper_run.scenario = "other";
  one_analysis.back() = paper_run;
  EXPECT_EQ(mergeRecords(one_analysis).size(), 2u);
}

TEST(RiskFiles, ResponseTableAndObject) {
  // One front voted at wind = 0, 0.5, 1, selecting members 0, 1, 1 (min clearance 1.25, 2, 2: monotone).
  std::vector<StudyRecord> records;
  const auto tasks = riskTasks(1, 0.5, {"wind"}, 3, true);
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    StudyRecord r = sampleRecord();
    r.task = tasks[i];
    r.selection = arena::SelectionMethod::arena;
    r.selected = i == 0 ? 0 : 1;
    records.push_back(r);
  }
  const RiskSummary s = summariseRisks(records, std::nullopt);
  const std::string md = risksMarkdown(s);
  EXPECT_NE(md.find("selection arena"), std::string::npos) << md;
  EXPECT_NE(md.find("Response to each risk (per shared front)"), std::string::npos) << md;
  EXPECT_NE(md.find("| wind | min clearance non-decreasing | 1 | 1 (100.0 %) | 2.00 (2 – 2) | 1.25 m (0.0) | 2.00 m (1.0) |"),
            std::string::npos)
      << md;
  const std::string json = risksJson(s);
  EXPECT_NE(json.find("\"selection\": \"arena\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"response\": {"), std::string::npos) << json;
  EXPECT_NE(json.find("\"basis\": \"fronts\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"monotone_percent\": 100.0"), std::string::npos) << json;
  EXPECT_NE(json.find("\"change\": 0.75"), std::string::npos) << json;
  EXPECT_NE(json.find("\"min_clearance_m\": ["), std::string::npos) << json;  // the curve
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
  // Nonsense a lenient reader would analyse (exit 0), or blame on a command-line option.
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
