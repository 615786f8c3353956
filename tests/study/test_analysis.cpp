// Quality indicators and study summaries on hand-worked numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "arena/core/error.hpp"
#include "arena/study/analysis.hpp"

namespace {

using namespace arena::study;

FrontMember member(double time, double safety, double energy, double duration = 0, double energy_J = 0,
                   double clearance = 0) {
  FrontMember m;
  m.time = time;
  m.safety = safety;
  m.energy = energy;
  m.duration_s = duration;
  m.energy_J = energy_J;
  m.mean_clearance_m = clearance;
  return m;
}

StudyRecord benchmarkRecord(Objective o, int run, const FrontMember& best, const std::string& status = "ok") {
  StudyRecord r;
  r.scenario = "s";
  r.task.kind = StudyKind::benchmark;
  r.task.objective = o;
  r.task.run = run;
  r.task.key = std::string(toString(o)) + "/run=" + std::to_string(run);
  r.status = status;
  if (status == "ok") r.front.push_back(best);
  r.total_ms = 1000.0 * (run + 1);
  return r;
}

// Benchmarks: time 100 s (slow energy 5000 J, safety 0.5), safety 0.1 (time 200 s, 8000 J), energy 4000 J
// (time 150 s, safety 0.3).
Benchmarks threeBenchmarks() {
  std::vector<StudyRecord> records{
      benchmarkRecord(Objective::time, 0, member(110, 0.6, 5200, 111, 5300, 2.0)),
      benchmarkRecord(Objective::time, 1, member(100, 0.5, 5000, 101, 5100, 2.5)),
      benchmarkRecord(Objective::time, 2, {}, "no_feasible_trajectory"),
      benchmarkRecord(Objective::safety, 0, member(200, 0.1, 8000, 202, 8100, 5.5)),
      benchmarkRecord(Objective::energy, 0, member(150, 0.3, 4000, 152, 4050, 3.0)),
  };
  return summariseBenchmarks(records);
}

TEST(Coverage, IntersectionOverBenchmarkRange) {
  EXPECT_DOUBLE_EQ(coverage({2, 5, 3}, {0, 10}), 30.0);
  EXPECT_DOUBLE_EQ(coverage({-5, 20}, {0, 10}), 100.0);
  EXPECT_DOUBLE_EQ(coverage({8, 12}, {0, 10}), 20.0);
  EXPECT_DOUBLE_EQ(coverage({11, 12}, {0, 10}), 0.0);
  EXPECT_DOUBLE_EQ(coverage({}, {0, 10}), 0.0);
  EXPECT_DOUBLE_EQ(coverage({NAN, 4, 6}, {0, 10}), 20.0);  // non-finite values ignored
  EXPECT_DOUBLE_EQ(coverage({1, 3}, {2, 2}), 100.0);       // degenerate range inside the span
  EXPECT_DOUBLE_EQ(coverage({3, 4}, {2, 2}), 0.0);
}

TEST(Coverage, SpanRatioIgnoresWhereTheValuesAre) {
  EXPECT_DOUBLE_EQ(spanRatio({11, 14}, {0, 10}), 30.0);
  EXPECT_DOUBLE_EQ(spanRatio({-5, 20}, {0, 10}), 100.0);
}

TEST(Gap, PercentAboveBenchmark) {
  EXPECT_NEAR(gapPercent(107.8, 100), 7.8, 1e-12);
  EXPECT_NEAR(gapPercent(95, 100), -5.0, 1e-12);
  EXPECT_TRUE(std::isnan(gapPercent(1, 0)));
}

TEST(Stats, MeanSdMedianAndOutliers) {
  const Stats s = stats({1, 2, 3, 4});
  EXPECT_EQ(s.n, 4);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.sd, std::sqrt(1.25));
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  // 20 zeros and one 100: mean 4.76, sd 21.3, z = 4.47 > 3; the zeros have z = 0.22.
  std::vector<double> v(20, 0.0);
  v.push_back(100.0);
  const auto flags = outliers(v);
  for (std::size_t i = 0; i < 20; ++i) EXPECT_FALSE(flags[i]);
  EXPECT_TRUE(flags[20]);
  // Three values can never be 3σ away (the largest |z| of n values is (n-1)/√n = 1.15).
  const auto three = outliers({0, 0, 1000});
  EXPECT_FALSE(three[2]);
}

TEST(Benchmarks, BestOfRunsNadirAndRanges) {
  const Benchmarks b = threeBenchmarks();
  ASSERT_TRUE(b.complete());
  EXPECT_DOUBLE_EQ(b.value(0), 100);
  EXPECT_DOUBLE_EQ(b.value(1), 0.1);
  EXPECT_DOUBLE_EQ(b.value(2), 4000);
  EXPECT_EQ(b.runs[0], 3);
  EXPECT_EQ(b.feasible_runs[0], 2);
  EXPECT_DOUBLE_EQ(b.values[0].max, 110);
  const auto nadir = b.nadir();
  EXPECT_DOUBLE_EQ(nadir[0], 200);
  EXPECT_DOUBLE_EQ(nadir[1], 0.5);
  EXPECT_DOUBLE_EQ(nadir[2], 8000);
  const Interval duration = b.range(Metric::duration);
  EXPECT_DOUBLE_EQ(duration.lo, 101);
  EXPECT_DOUBLE_EQ(duration.hi, 202);
  const Interval clearance = b.range(Metric::mean_clearance);
  EXPECT_DOUBLE_EQ(clearance.lo, 2.5);
  EXPECT_DOUBLE_EQ(clearance.hi, 5.5);
}

TEST(Hypervolume, NormalisedByTheBenchmarks) {
  const std::array<double, 3> ideal{100, 0.1, 4000}, nadir{200, 0.5, 8000};
  // The ideal point alone: the whole reference box 1.1^3.
  EXPECT_NEAR(normalisedHypervolume({member(100, 0.1, 4000)}, ideal, nadir), 1.331, 1e-12);
  // (0.1, 0.1, 0.1) normalised: a unit cube.
  EXPECT_NEAR(normalisedHypervolume({member(110, 0.14, 4400)}, ideal, nadir), 1.0, 1e-12);
  // (0, 0.1, 0.1) and (0.1, 0, 0.1): 1.1 + 1.1 - 1.0 = 1.2.
  EXPECT_NEAR(normalisedHypervolume({member(100, 0.14, 4400), member(110, 0.1, 4400)}, ideal, nadir), 1.2, 1e-12);
  // Beyond the reference in one objective: nothing.
  EXPECT_DOUBLE_EQ(normalisedHypervolume({member(100, 0.1, 9000)}, ideal, nadir), 0.0);
}

TEST(FrontQuality, GapsCoverageAndHypervolume) {
  const Benchmarks b = threeBenchmarks();
  const std::vector<FrontMember> front{member(107.8, 0.3, 5000, 108, 5000, 2.0),
                                       member(180, 0.1, 4600, 190, 4800, 5.0)};
  const FrontQuality q = frontQuality(front, b);
  EXPECT_EQ(q.size, 2u);
  EXPECT_NEAR(q.gap_percent[0], 7.8, 1e-9);
  EXPECT_NEAR(q.gap_percent[1], 0.0, 1e-12);
  EXPECT_NEAR(q.gap_percent[2], 15.0, 1e-9);
  EXPECT_NEAR(q.excess[0], 7.8, 1e-9);
  EXPECT_NEAR(q.excess[1], 0.0, 1e-12);
  EXPECT_NEAR(q.excess[2], 600.0, 1e-9);
  // Duration range 101..202 covered by 108..190: 82 / 101.
  EXPECT_NEAR(q.coverage_percent[static_cast<int>(Metric::duration)], 100.0 * 82 / 101, 1e-9);
  // Clearance range 2.5..5.5 covered by 2..5: 2.5 / 3.
  EXPECT_NEAR(q.coverage_percent[static_cast<int>(Metric::mean_clearance)], 100.0 * 2.5 / 3, 1e-9);
  // Energy range 4050..8100 covered by 4800..5000.
  EXPECT_NEAR(q.coverage_percent[static_cast<int>(Metric::energy)], 100.0 * 200 / 4050, 1e-9);
  EXPECT_GT(q.hypervolume, 0.0);
  EXPECT_LT(q.hypervolume, 1.331);
  EXPECT_THROW(frontQuality({}, b), arena::InvalidInput);
}

StudyRecord sensitivityRecord(double kt, double ks, int run, double time, double safety, double energy) {
  StudyRecord r;
  r.scenario = "s";
  r.task.kind = StudyKind::sensitivity;
  r.task.coefficients = {kt, ks, 1 - kt - ks};
  r.task.run = run;
  r.task.key = "kT=" + std::to_string(kt) + ",kS=" + std::to_string(ks) + "/run=" + std::to_string(run);
  r.status = "ok";
  r.front = {member(time + 50, safety, energy), member(time, safety + 0.1, energy + 1)};
  r.selected = 1;
  return r;
}

TEST(Sensitivity, MeansPerPointAndOutliers) {
  std::vector<StudyRecord> records;
  // 21 points, 1 run each, selected time 100 except one at 1000.
  for (int i = 0; i <= 5; ++i)
    for (int j = 0; i + j <= 5; ++j) records.push_back(sensitivityRecord(i / 5.0, j / 5.0, 0, i == 2 && j == 1 ? 1000 : 100, 0.2, 5000));
  records.push_back(sensitivityRecord(0, 0, 1, 120, 0.4, 5000));  // a second run at (0, 0)
  StudyRecord failed = sensitivityRecord(1, 0, 1, 0, 0, 0);
  failed.status = "no_path";
  failed.front.clear();
  failed.selected = -1;
  records.push_back(failed);
  const SensitivitySummary s = summariseSensitivity(records, threeBenchmarks());
  EXPECT_EQ(s.points.size(), 21u);
  EXPECT_EQ(s.runs, 23);
  EXPECT_EQ(s.runs_without_front, 1);
  EXPECT_DOUBLE_EQ(s.points[0].mean[0], 110.0);       // (0, 0): runs 100 and 120
  EXPECT_NEAR(s.points[0].mean[1], 0.4, 1e-12);       // selected safety 0.3 and 0.5
  ASSERT_EQ(s.outliers[0].size(), 1u);
  EXPECT_DOUBLE_EQ(s.outliers[0][0].second, 1000.0);
  EXPECT_DOUBLE_EQ(s.points[s.outliers[0][0].first].coefficients.time, 0.4);
  EXPECT_DOUBLE_EQ(s.best_selected[0], 100.0);
  EXPECT_NEAR(s.best_selected_gap_percent[0], 0.0, 1e-12);
  EXPECT_EQ(s.qualities.size(), 22u);
}

/// A risk-sweep record of scenario "s" (status ok) for `risk` at `level`, planned with `seed`.
StudyRecord riskRecord(const std::string& risk, double level, const std::string& key, std::uint64_t seed) {
  StudyRecord r;
  r.scenario = "s";
  r.task.kind = StudyKind::risks;
  r.task.risk = risk;
  r.task.level = level;
  r.task.key = key;
  r.task.seed = seed;
  r.status = "ok";
  return r;
}

TEST(Risks, CurvesAndCoverage) {
  std::vector<StudyRecord> records;
  for (int i = 0; i <= 10; ++i) {
    StudyRecord r = riskRecord("battery", i / 10.0, "battery=" + std::to_string(i) + "/run=0", 100 + i);
    // duration from 180 (level 0) down to 130 (level 1); clearance 4 .. 3; energy constant.
    r.front = {member(1, 1, 1, 180 - 5.0 * i, 6000, 4 - 0.1 * i)};
    r.selected = 0;
    records.push_back(r);
  }
  const RiskSummary s = summariseRisks(records, threeBenchmarks());
  ASSERT_EQ(s.curves.size(), 1u);
  EXPECT_EQ(s.fronts, 11);  // a plan per level
  EXPECT_EQ(s.curves[0].levels.size(), 11u);
  EXPECT_DOUBLE_EQ(s.curves[0].mean[static_cast<int>(Metric::duration)][10], 130);
  // Duration benchmark range 101..202, selections 130..180: 50 / 101.
  EXPECT_NEAR(s.coverage_percent[static_cast<int>(Metric::duration)], 100.0 * 50 / 101, 1e-9);
  // Clearance range 2.5..5.5, selections 3..4: 1 / 3.
  EXPECT_NEAR(s.coverage_percent[static_cast<int>(Metric::mean_clearance)], 100.0 / 3, 1e-9);
  EXPECT_DOUBLE_EQ(s.coverage_percent[static_cast<int>(Metric::energy)], 0.0);  // one value, inside: no length
  EXPECT_NEAR(s.span_ratio_percent[static_cast<int>(Metric::duration)], 100.0 * 50 / 101, 1e-9);
}

TEST(Risks, SharedFrontsCountEachPlanOnce) {
  // Two fronts (seeds 7 and 8), each voted at wind = 0, 0.5, 1: six votes on two plans. The selections span
  // both fronts; the plan times and the front indicators count once per plan.
  std::vector<StudyRecord> records;
  for (int front = 0; front < 2; ++front)
    for (int i = 0; i <= 2; ++i) {
      StudyRecord r = riskRecord("wind", i / 2.0, "wind=" + std::to_string(i) + "/front=" + std::to_string(front),
                                 7 + static_cast<std::uint64_t>(front));
      r.task.run = front;
      r.total_ms = 100.0 + 100.0 * front;
      r.front = {member(1, 1, 1, 150, 6000, 3), member(2, 0.5, 2, 160 + 10.0 * front, 7000, 4)};
      r.selected = i == 0 ? 0 : 1;
      records.push_back(r);
    }
  const RiskSummary s = summariseRisks(records, threeBenchmarks());
  EXPECT_EQ(s.runs, 6);
  EXPECT_EQ(s.fronts, 2);
  EXPECT_EQ(s.qualities.size(), 2u);
  EXPECT_DOUBLE_EQ(s.run_ms.median, 150.0);  // (100 + 200) / 2, not weighted by the three votes
  // Durations selected: 150 (level 0, both fronts), 160 and 170: the span 150..170.
  EXPECT_DOUBLE_EQ(s.selected_span[static_cast<int>(Metric::duration)].lo, 150.0);
  EXPECT_DOUBLE_EQ(s.selected_span[static_cast<int>(Metric::duration)].hi, 170.0);
  EXPECT_DOUBLE_EQ(s.curves[0].mean[static_cast<int>(Metric::duration)][2], 165.0);
}

TEST(Response, MonotoneSequences) {
  EXPECT_TRUE(monotone({1, 1, 2, 3}, true));
  EXPECT_FALSE(monotone({1, 2, 1.999}, true));
  EXPECT_TRUE(monotone({3, 3, 1}, false));
  EXPECT_FALSE(monotone({3, 1, 2}, false));
  EXPECT_TRUE(monotone({}, true));
  EXPECT_TRUE(monotone({5}, false));
}

/// A front of three members: min clearance 1, 2, 3 m and duration 150, 140, 130 s.
std::vector<FrontMember> responseFront() {
  std::vector<FrontMember> front;
  for (int i = 0; i < 3; ++i) {
    FrontMember m = member(10 + i, 1, 1, 150 - 10.0 * i, 6000, 4);
    m.min_clearance_m = 1.0 + i;
    front.push_back(m);
  }
  return front;
}

TEST(Response, PerSharedFront) {
  // Wind at 0, 0.5, 1 on four fronts: seed 1 selects 0, 1, 1 (clearance 1, 2, 2: monotone, 2 distinct);
  // seed 2 selects 1, 0, 2 (2, 1, 3: not monotone, 3 distinct); seed 3 selects 0, 0, 0 (monotone, 1 distinct);
  // seed 4 has no front at 0.5 and is left out. Battery on seeds 1 and 2: selects 0, 1, 1 (duration 150, 140,
  // 140: monotone) and 1, 0, 2 (140, 150, 130: not).
  const std::vector<std::vector<int>> wind{{0, 1, 1}, {1, 0, 2}, {0, 0, 0}, {0, -1, 2}};
  std::vector<StudyRecord> records;
  for (std::size_t f = 0; f < wind.size(); ++f)
    for (int i = 0; i <= 2; ++i) {
      StudyRecord r = riskRecord("wind", i / 2.0, "wind=" + std::to_string(i) + "/front=" + std::to_string(f), 1 + f);
      r.selection = arena::SelectionMethod::arena;
      r.selected = wind[f][static_cast<std::size_t>(i)];
      if (r.selected >= 0) r.front = responseFront();
      else r.status = "no_feasible_trajectory";
      records.push_back(r);
    }
  for (std::size_t f = 0; f < 2; ++f)
    for (int i = 0; i <= 2; ++i) {
      StudyRecord r = riskRecord("battery", i / 2.0, "battery=" + std::to_string(i) + "/front=" + std::to_string(f), 1 + f);
      r.selection = arena::SelectionMethod::arena;
      r.selected = wind[f][static_cast<std::size_t>(i)];
      r.front = responseFront();
      records.push_back(r);
    }
  const RiskSummary s = summariseRisks(records, std::nullopt);
  EXPECT_EQ(s.selection, arena::SelectionMethod::arena);
  EXPECT_EQ(s.fronts, 4);
  ASSERT_EQ(s.responses.size(), 2u);
  const RiskResponse& w = s.responses[0];
  EXPECT_EQ(w.risk, "wind");
  EXPECT_EQ(w.quantity, "min_clearance_m");
  EXPECT_TRUE(w.non_decreasing);
  EXPECT_TRUE(w.shared_fronts);
  EXPECT_EQ(w.sweeps, 3);
  EXPECT_EQ(w.monotone, 2);
  EXPECT_NEAR(w.monotone_percent, 200.0 / 3, 1e-12);
  EXPECT_EQ(w.distinct.n, 3);
  EXPECT_DOUBLE_EQ(w.distinct.mean, 2.0);
  EXPECT_DOUBLE_EQ(w.distinct.min, 1.0);
  EXPECT_DOUBLE_EQ(w.distinct.max, 3.0);
  EXPECT_DOUBLE_EQ(w.first_level, 0.0);
  EXPECT_DOUBLE_EQ(w.last_level, 1.0);
  EXPECT_DOUBLE_EQ(w.first, 4.0 / 3);  // (1 + 2 + 1) / 3
  EXPECT_DOUBLE_EQ(w.last, 2.0);       // (2 + 3 + 1) / 3
  // The mean min-clearance curve counts every selection (seed 4's too): level 0 (1 + 2 + 1 + 1) / 4.
  EXPECT_DOUBLE_EQ(s.curves[0].mean_min_clearance[0], 1.25);
  EXPECT_DOUBLE_EQ(s.curves[0].mean_min_clearance[1], 4.0 / 3);  // (2 + 1 + 1) / 3
  const RiskResponse& b = s.responses[1];
  EXPECT_EQ(b.quantity, "duration_s");
  EXPECT_FALSE(b.non_decreasing);
  EXPECT_EQ(b.sweeps, 2);
  EXPECT_EQ(b.monotone, 1);
  EXPECT_DOUBLE_EQ(b.monotone_percent, 50.0);
  EXPECT_DOUBLE_EQ(b.distinct.mean, 2.5);
  EXPECT_DOUBLE_EQ(b.first, 145.0);
  EXPECT_DOUBLE_EQ(b.last, 135.0);
}

TEST(Response, OnTheMeanCurvesWithoutSharedFronts) {
  // Independent plans, two per level: wind's selected min clearances (1, 2), (2, 1), (2, 3): the mean curve
  // 1.5, 1.5, 2.5 is monotone; battery's durations (150, 150), (150, 140), (150, 150): the mean 150, 145, 150 is not.
  const std::vector<std::vector<int>> wind{{0, 1}, {1, 0}, {1, 2}}, battery{{0, 0}, {0, 1}, {0, 0}};
  std::vector<StudyRecord> records;
  std::uint64_t seed = 100;
  for (const auto& [risk, picks] : {std::make_pair(std::string("wind"), wind), std::make_pair(std::string("battery"), battery)})
    for (int i = 0; i <= 2; ++i)
      for (int run = 0; run < 2; ++run) {
        StudyRecord r = riskRecord(risk, i / 2.0, risk + "=" + std::to_string(i) + "/run=" + std::to_string(run), seed++);
        r.front = responseFront();
        r.selected = picks[static_cast<std::size_t>(i)][static_cast<std::size_t>(run)];
        records.push_back(r);
      }
  const RiskSummary s = summariseRisks(records, std::nullopt);
  EXPECT_EQ(s.selection, arena::SelectionMethod::paper);  // the records' default
  ASSERT_EQ(s.responses.size(), 2u);
  const RiskResponse& w = s.responses[0];
  EXPECT_FALSE(w.shared_fronts);
  EXPECT_EQ(w.sweeps, 1);
  EXPECT_EQ(w.monotone, 1);
  EXPECT_EQ(w.distinct.n, 0);
  EXPECT_DOUBLE_EQ(w.first, 1.5);
  EXPECT_DOUBLE_EQ(w.last, 2.5);
  const RiskResponse& b = s.responses[1];
  EXPECT_EQ(b.sweeps, 1);
  EXPECT_EQ(b.monotone, 0);
  EXPECT_DOUBLE_EQ(b.monotone_percent, 0.0);
  EXPECT_DOUBLE_EQ(b.first, 150.0);
  EXPECT_DOUBLE_EQ(b.last, 150.0);
}

TEST(Summaries, RefuseMixedScenarios) {
  auto a = benchmarkRecord(Objective::time, 0, member(1, 1, 1));
  auto b = benchmarkRecord(Objective::time, 1, member(1, 1, 1));
  b.scenario = "other";
  EXPECT_THROW(summariseBenchmarks({a, b}), arena::InvalidInput);
}

}  // namespace
