#pragma once
/// @file Quality indicators of fronts and the summaries of the three studies (docs/studies.md defines every
/// figure). Pure computation over StudyRecords; reading and writing them is in include/arena/io/study_io.hpp.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "arena/study/study.hpp"

namespace arena::study {

/// A closed interval [lo, hi] (empty when lo > hi).
struct Interval {
  double lo = 0, hi = -1;
  bool empty() const { return !(lo <= hi); }
  double length() const { return empty() ? 0.0 : hi - lo; }
};
/// The smallest interval holding the finite values (empty if there are none).
Interval span(const std::vector<double>& values);

/// Coverage of a benchmark range B by values with span S, in percent: 100 |S ∩ B| / |B|. A degenerate B
/// (|B| = 0) is covered 100 % when S contains it, else 0 %. An empty B or S gives 0.
double coverage(const std::vector<double>& values, Interval benchmark);
/// The looser reading: 100 min(1, |S| / |B|) (how wide the values spread, wherever they are).
double spanRatio(const std::vector<double>& values, Interval benchmark);

/// 100 (value - benchmark) / |benchmark| (positive: worse than the benchmark for a minimised criterion);
/// NaN when the benchmark is 0 or either value is not finite.
double gapPercent(double value, double benchmark);

struct Stats {
  int n = 0;
  double mean = 0, sd = 0, min = 0, max = 0, median = 0;
};
/// Over the finite values (sd: the population standard deviation).
Stats stats(const std::vector<double>& values);
/// The values more than `sigmas` standard deviations from the mean (|v - mean| > sigmas · sd), as flags.
std::vector<bool> outliers(const std::vector<double>& values, double sigmas = 3.0);

/// The dense-check metrics of the risk study (paper Fig. 5).
enum class Metric { mean_clearance = 0, duration = 1, energy = 2 };
const char* toString(Metric metric);
double metricValue(const FrontMember& member, Metric metric);
/// Objective j (0 time, 1 safety, 2 energy) of a member.
double objectiveValue(const FrontMember& member, int j);

/// Best of R per criterion (the paper's benchmarks).
struct Benchmarks {
  std::string scenario;
  /// Per objective (time, safety, energy): the best feasible member over the runs, the number of runs and of
  /// runs with a feasible result, statistics of the runs' best values and of their wall times.
  std::array<std::optional<FrontMember>, 3> best;
  std::array<int, 3> runs{}, feasible_runs{};
  std::array<Stats, 3> values, run_ms;
  bool complete() const { return best[0] && best[1] && best[2]; }
  /// The benchmark value of objective j.
  double value(int j) const;
  /// Per objective, the largest value among the three benchmark members (the "nadir" of the benchmarks).
  std::array<double, 3> nadir() const;
  /// The benchmark range of a metric: from the smallest to the largest value among the three members.
  Interval range(Metric metric) const;
};
/// From benchmark records of one scenario (other kinds are ignored). Throws InvalidInput if they mix scenarios.
Benchmarks summariseBenchmarks(const std::vector<StudyRecord>& records);

/// Hypervolume (pagmo's exact algorithm) of the front normalised by the benchmarks: objective j is mapped to
/// (f_j - ideal_j) / (nadir_j - ideal_j), ideal = the benchmark values, nadir = Benchmarks::nadir(), and the
/// reference point is (1.1, 1.1, 1.1). Members not better than the reference in every objective add nothing.
/// A perfect front (one point at the ideal) scores 1.1³ = 1.331.
double normalisedHypervolume(const std::vector<FrontMember>& front, const std::array<double, 3>& ideal,
                             const std::array<double, 3>& nadir, double reference = 1.1);

struct FrontQuality {
  std::size_t size = 0;
  double hypervolume = 0;                 ///< normalisedHypervolume
  std::array<double, 3> extreme{};        ///< the front's best value per objective
  std::array<double, 3> gap_percent{};    ///< gapPercent(extreme_j, benchmark_j)
  std::array<double, 3> excess{};         ///< extreme_j - benchmark_j (for a benchmark of 0, e.g. safety)
  std::array<double, 3> coverage_percent{};  ///< per Metric: coverage of the benchmark range by the front
};
/// Throws InvalidInput for an empty front or incomplete benchmarks.
FrontQuality frontQuality(const std::vector<FrontMember>& front, const Benchmarks& benchmarks);

/// Statistics of the quality of many fronts.
struct QualitySummary {
  int fronts = 0;
  Stats hypervolume;
  std::array<Stats, 3> gap_percent, excess, coverage_percent;
};
QualitySummary summariseQuality(const std::vector<FrontQuality>& qualities);

/// The sensitivity study (paper Fig. 4).
struct SensitivityPoint {
  VotingCoefficients coefficients;
  std::array<std::vector<double>, 3> selected;  ///< per objective, the selected trajectory's value per run
  std::array<double, 3> mean{};                 ///< NaN when no run had a front
};
struct SensitivitySummary {
  std::string scenario;
  SelectionMethod selection = SelectionMethod::paper;  ///< the rule of every vote (the records must agree)
  std::vector<SensitivityPoint> points;  ///< in the order of the keys
  int runs = 0, runs_without_front = 0;
  std::array<Stats, 3> all;              ///< per objective, over every run of every point
  /// Per objective, the runs more than 3σ from the mean of `all`: (point index, value).
  std::array<std::vector<std::pair<std::size_t, double>>, 3> outliers;
  std::array<double, 3> best_selected{}; ///< per objective, the best selected value over the study
  std::optional<Benchmarks> benchmarks;  ///< when given
  std::array<double, 3> best_selected_gap_percent{};  ///< vs the benchmarks (NaN without)
  std::vector<FrontQuality> qualities;   ///< per run with a front (with benchmarks)
  QualitySummary quality;
  Stats run_ms;
};
/// Throws InvalidInput if the records mix scenarios or selections.
SensitivitySummary summariseSensitivity(const std::vector<StudyRecord>& records,
                                        const std::optional<Benchmarks>& benchmarks);

/// The risk sweeps (paper Fig. 5).
struct RiskCurve {
  std::string risk;
  std::vector<double> levels;
  std::array<std::vector<double>, 3> mean;  ///< per Metric, the selected trajectory's mean over the runs
  std::vector<double> mean_min_clearance;   ///< the selected trajectory's min_clearance_m, mean over the runs
};

/// How the selection responds to one risk (docs/studies.md, "Response to each risk"): along a sweep of the
/// levels, the selected member's minimum clearance for wind, communication and localization (promised
/// non-decreasing), its duration for battery (promised non-increasing). With shared fronts, over each front's
/// sweep (a front counts when it has a selection with a finite value at every level of the risk); otherwise
/// over the mean curve alone (one sweep, no distinct count).
struct RiskResponse {
  std::string risk;
  std::string quantity;        ///< "min_clearance_m" or "duration_s"
  bool non_decreasing = true;  ///< the promised direction: true for clearance, false (non-increasing) for duration
  bool shared_fronts = true;   ///< per front; false: on the mean curve
  int sweeps = 0;              ///< complete sweeps: fronts, or 1 for a mean curve with a value at every level
  int monotone = 0;            ///< of them, those monotone in the promised direction (exact comparisons)
  double monotone_percent = 0; ///< 100 monotone / sweeps (NaN without sweeps)
  Stats distinct;              ///< distinct selected members per sweep (shared fronts only, else n = 0)
  double first_level = 0, last_level = 0;  ///< the sweep's first and last level (0 and 1)
  double first = 0, last = 0;  ///< the quantity's mean over the complete sweeps at those levels (NaN without)
};
/// Whether `values` never decrease (non_decreasing) or never increase (otherwise); exact comparisons.
bool monotone(const std::vector<double>& values, bool non_decreasing);

struct RiskSummary {
  std::string scenario;
  SelectionMethod selection = SelectionMethod::paper;  ///< the rule of every vote (the records must agree)
  std::vector<RiskCurve> curves;
  std::vector<RiskResponse> responses;      ///< per risk, in the order of `curves`
  int runs = 0, runs_without_front = 0;     ///< records (votes), and those without a front
  int fronts = 0;                           ///< distinct plans (seeds): `runs` unless the fronts are shared
  std::array<Interval, 3> selected_span;    ///< per Metric, over every selected trajectory of every run
  std::optional<Benchmarks> benchmarks;
  std::array<double, 3> coverage_percent{}, span_ratio_percent{};  ///< per Metric (NaN without benchmarks)
  std::vector<FrontQuality> qualities;      ///< per distinct plan with a front
  QualitySummary quality;
  Stats run_ms;                             ///< per distinct plan
};
/// Throws InvalidInput if the records mix scenarios or selections.
RiskSummary summariseRisks(const std::vector<StudyRecord>& records, const std::optional<Benchmarks>& benchmarks);

}  // namespace arena::study
