#include "arena/study/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "arena/core/error.hpp"
#include "arena/optimize/pagmo_bridge.hpp"

namespace arena::study {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool hasFront(const StudyRecord& r) { return (r.status == "ok" || r.status == "time_limit") && !r.front.empty(); }

void requireOneScenario(std::string& scenario, const StudyRecord& r) {
  if (scenario.empty()) scenario = r.scenario;
  require(r.scenario == scenario, "scenario of run '" + r.task.key + "'", "'" + r.scenario + "'",
          "the records mix scenarios ('" + scenario + "' first)");
}

/// The records of one analysis are voted with one rule: `first` holds the first record's.
void requireOneSelection(std::optional<SelectionMethod>& first, const StudyRecord& r) {
  if (!first) first = r.selection;
  require(r.selection == *first, "selection of run '" + r.task.key + "'", toString(r.selection),
          std::string("the records mix selections ('") + toString(*first) +
              "' first): analyse each selection's runs apart");
}

bool isSafetyRisk(const std::string& risk) { return risk != "battery"; }

}  // namespace

bool monotone(const std::vector<double>& values, bool non_decreasing) {
  for (std::size_t i = 1; i < values.size(); ++i)
    if (non_decreasing ? values[i] < values[i - 1] : values[i] > values[i - 1]) return false;
  return true;
}

Interval span(const std::vector<double>& values) {
  Interval s{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (double v : values)
    if (std::isfinite(v)) {
      s.lo = std::min(s.lo, v);
      s.hi = std::max(s.hi, v);
    }
  if (s.lo > s.hi) return Interval{};
  return s;
}

double coverage(const std::vector<double>& values, Interval b) {
  const Interval s = span(values);
  if (s.empty() || b.empty()) return 0.0;
  if (b.length() == 0.0) return (s.lo <= b.lo && b.hi <= s.hi) ? 100.0 : 0.0;
  const double overlap = std::max(0.0, std::min(s.hi, b.hi) - std::max(s.lo, b.lo));
  return 100.0 * overlap / b.length();
}

double spanRatio(const std::vector<double>& values, Interval b) {
  const Interval s = span(values);
  if (s.empty() || b.empty()) return 0.0;
  if (b.length() == 0.0) return 100.0;
  return 100.0 * std::min(1.0, s.length() / b.length());
}

double gapPercent(double value, double benchmark) {
  if (!std::isfinite(value) || !std::isfinite(benchmark) || benchmark == 0.0) return kNaN;
  return 100.0 * (value - benchmark) / std::abs(benchmark);
}

Stats stats(const std::vector<double>& values) {
  std::vector<double> v;
  for (double x : values)
    if (std::isfinite(x)) v.push_back(x);
  Stats s;
  s.n = static_cast<int>(v.size());
  if (v.empty()) {
    s.mean = s.sd = s.min = s.max = s.median = kNaN;
    return s;
  }
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / s.n;
  double sq = 0;
  for (double x : v) sq += (x - s.mean) * (x - s.mean);
  s.sd = std::sqrt(sq / s.n);
  std::sort(v.begin(), v.end());
  s.min = v.front();
  s.max = v.back();
  s.median = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  return s;
}

std::vector<bool> outliers(const std::vector<double>& values, double sigmas) {
  const Stats s = stats(values);
  std::vector<bool> flags(values.size(), false);
  if (s.n < 2 || !(s.sd > 0)) return flags;
  for (std::size_t i = 0; i < values.size(); ++i)
    flags[i] = std::isfinite(values[i]) && std::abs(values[i] - s.mean) > sigmas * s.sd;
  return flags;
}

const char* toString(Metric metric) {
  switch (metric) {
    case Metric::mean_clearance: return "mean_clearance_m";
    case Metric::duration: return "duration_s";
    case Metric::energy: return "energy_J";
  }
  return "unknown";
}

double metricValue(const FrontMember& m, Metric metric) {
  switch (metric) {
    case Metric::mean_clearance: return m.mean_clearance_m;
    case Metric::duration: return m.duration_s;
    case Metric::energy: return m.energy_J;
  }
  return kNaN;
}

double objectiveValue(const FrontMember& m, int j) { return j == 0 ? m.time : (j == 1 ? m.safety : m.energy); }

double Benchmarks::value(int j) const { return best[j] ? objectiveValue(*best[j], j) : kNaN; }

std::array<double, 3> Benchmarks::nadir() const {
  std::array<double, 3> n{kNaN, kNaN, kNaN};
  if (!complete()) return n;
  for (int j = 0; j < 3; ++j) {
    n[j] = -std::numeric_limits<double>::infinity();
    for (int b = 0; b < 3; ++b) n[j] = std::max(n[j], objectiveValue(*best[b], j));
  }
  return n;
}

Interval Benchmarks::range(Metric metric) const {
  std::vector<double> v;
  for (const auto& b : best)
    if (b) v.push_back(metricValue(*b, metric));
  return span(v);
}

Benchmarks summariseBenchmarks(const std::vector<StudyRecord>& records) {
  Benchmarks out;
  std::array<std::vector<double>, 3> values, ms;
  for (const auto& r : records) {
    if (r.task.kind != StudyKind::benchmark) continue;
    requireOneScenario(out.scenario, r);
    const int j = static_cast<int>(r.task.objective);
    ++out.runs[j];
    ms[j].push_back(r.total_ms);
    if (!hasFront(r)) continue;
    ++out.feasible_runs[j];
    const FrontMember& m = r.front.front();
    values[j].push_back(objectiveValue(m, j));
    // Ties (several safety benchmarks at 0) go to the faster trajectory, as in the safety run's tie-break.
    if (!out.best[j] || objectiveValue(m, j) < objectiveValue(*out.best[j], j) ||
        (objectiveValue(m, j) == objectiveValue(*out.best[j], j) && m.time < out.best[j]->time))
      out.best[j] = m;
  }
  for (int j = 0; j < 3; ++j) {
    out.values[j] = stats(values[j]);
    out.run_ms[j] = stats(ms[j]);
  }
  return out;
}

double normalisedHypervolume(const std::vector<FrontMember>& front, const std::array<double, 3>& ideal,
                             const std::array<double, 3>& nadir, double reference) {
  require(std::isfinite(reference) && reference > 0, "hypervolume reference", reference, "must be positive");
  std::vector<std::vector<double>> points;
  for (const auto& m : front) {
    std::vector<double> p(3);
    bool inside = true;
    for (int j = 0; j < 3; ++j) {
      const double scale = nadir[j] - ideal[j];
      // A criterion on which the three benchmarks agree: any excess counts as a full unit.
      p[j] = scale > 0 ? (objectiveValue(m, j) - ideal[j]) / scale : (objectiveValue(m, j) > ideal[j] ? 1.0 : 0.0);
      p[j] = std::max(p[j], 0.0);  // better than the benchmark: counted as the benchmark
      inside = inside && std::isfinite(p[j]) && p[j] < reference;
    }
    if (inside) points.push_back(std::move(p));
  }
  if (points.empty()) return 0.0;
  return hypervolume(points, {reference, reference, reference});
}

FrontQuality frontQuality(const std::vector<FrontMember>& front, const Benchmarks& benchmarks) {
  require(!front.empty(), "front", "empty", "no quality without trajectories");
  require(benchmarks.complete(), "benchmarks", "incomplete", "need a feasible benchmark for time, safety and energy");
  FrontQuality q;
  q.size = front.size();
  const std::array<double, 3> ideal{benchmarks.value(0), benchmarks.value(1), benchmarks.value(2)};
  q.hypervolume = normalisedHypervolume(front, ideal, benchmarks.nadir());
  for (int j = 0; j < 3; ++j) {
    q.extreme[j] = std::numeric_limits<double>::infinity();
    for (const auto& m : front) q.extreme[j] = std::min(q.extreme[j], objectiveValue(m, j));
    q.gap_percent[j] = gapPercent(q.extreme[j], ideal[j]);
    q.excess[j] = q.extreme[j] - ideal[j];
  }
  for (int k = 0; k < 3; ++k) {
    std::vector<double> v;
    for (const auto& m : front) v.push_back(metricValue(m, static_cast<Metric>(k)));
    q.coverage_percent[k] = coverage(v, benchmarks.range(static_cast<Metric>(k)));
  }
  return q;
}

QualitySummary summariseQuality(const std::vector<FrontQuality>& qualities) {
  QualitySummary s;
  s.fronts = static_cast<int>(qualities.size());
  std::vector<double> hv;
  std::array<std::vector<double>, 3> gap, excess, cov;
  for (const auto& q : qualities) {
    hv.push_back(q.hypervolume);
    for (int j = 0; j < 3; ++j) {
      gap[j].push_back(q.gap_percent[j]);
      excess[j].push_back(q.excess[j]);
      cov[j].push_back(q.coverage_percent[j]);
    }
  }
  s.hypervolume = stats(hv);
  for (int j = 0; j < 3; ++j) {
    s.gap_percent[j] = stats(gap[j]);
    s.excess[j] = stats(excess[j]);
    s.coverage_percent[j] = stats(cov[j]);
  }
  return s;
}

SensitivitySummary summariseSensitivity(const std::vector<StudyRecord>& records,
                                        const std::optional<Benchmarks>& benchmarks) {
  SensitivitySummary out;
  if (benchmarks && benchmarks->complete()) out.benchmarks = benchmarks;
  std::map<std::string, std::size_t> index;  // point key (without the run) -> point
  std::array<std::vector<double>, 3> all;
  std::array<std::vector<std::size_t>, 3> all_point;
  std::vector<double> ms;
  std::optional<SelectionMethod> selection;
  for (const auto& r : records) {
    if (r.task.kind != StudyKind::sensitivity) continue;
    requireOneScenario(out.scenario, r);
    requireOneSelection(selection, r);
    ++out.runs;
    ms.push_back(r.total_ms);
    const std::string point = r.task.key.substr(0, r.task.key.find("/run="));
    auto it = index.find(point);
    if (it == index.end()) {
      it = index.emplace(point, out.points.size()).first;
      SensitivityPoint p;
      p.coefficients = r.task.coefficients;
      out.points.push_back(p);
    }
    if (!hasFront(r) || r.selected < 0 || r.selected >= static_cast<int>(r.front.size())) {
      ++out.runs_without_front;
      continue;
    }
    const FrontMember& chosen = r.front[static_cast<std::size_t>(r.selected)];
    for (int j = 0; j < 3; ++j) {
      out.points[it->second].selected[j].push_back(objectiveValue(chosen, j));
      all[j].push_back(objectiveValue(chosen, j));
      all_point[j].push_back(it->second);
    }
    if (out.benchmarks) out.qualities.push_back(frontQuality(r.front, *out.benchmarks));
  }
  for (auto& p : out.points)
    for (int j = 0; j < 3; ++j) p.mean[j] = stats(p.selected[j]).mean;
  for (int j = 0; j < 3; ++j) {
    out.all[j] = stats(all[j]);
    out.best_selected[j] = out.all[j].min;
    const auto flags = outliers(all[j]);
    for (std::size_t k = 0; k < flags.size(); ++k)
      if (flags[k]) out.outliers[j].push_back({all_point[j][k], all[j][k]});
    out.best_selected_gap_percent[j] = out.benchmarks ? gapPercent(out.best_selected[j], out.benchmarks->value(j)) : kNaN;
  }
  if (selection) out.selection = *selection;
  out.quality = summariseQuality(out.qualities);
  out.run_ms = stats(ms);
  return out;
}

RiskSummary summariseRisks(const std::vector<StudyRecord>& records, const std::optional<Benchmarks>& benchmarks) {
  RiskSummary out;
  if (benchmarks && benchmarks->complete()) out.benchmarks = benchmarks;
  // risk -> level -> per metric values (and the selected min clearance)
  std::map<std::string, std::map<double, std::array<std::vector<double>, 4>>> sweep;
  // risk -> seed (front) -> level -> (selected index, the response's quantity)
  std::map<std::string, std::map<std::uint64_t, std::map<double, std::pair<int, double>>>> by_front;
  std::vector<std::string> order;
  std::array<std::vector<double>, 3> all;
  std::vector<double> ms;
  std::set<std::uint64_t> planned;  // seeds: with shared fronts one plan has a record per level
  std::optional<SelectionMethod> selection;
  for (const auto& r : records) {
    if (r.task.kind != StudyKind::risks) continue;
    requireOneScenario(out.scenario, r);
    requireOneSelection(selection, r);
    ++out.runs;
    const bool new_plan = planned.insert(r.task.seed).second;
    if (new_plan) ms.push_back(r.total_ms);
    if (!sweep.count(r.task.risk)) order.push_back(r.task.risk);
    auto& at = sweep[r.task.risk][r.task.level];
    if (!hasFront(r) || r.selected < 0 || r.selected >= static_cast<int>(r.front.size())) {
      ++out.runs_without_front;
      continue;
    }
    const FrontMember& chosen = r.front[static_cast<std::size_t>(r.selected)];
    for (int k = 0; k < 3; ++k) {
      at[k].push_back(metricValue(chosen, static_cast<Metric>(k)));
      all[k].push_back(metricValue(chosen, static_cast<Metric>(k)));
    }
    at[3].push_back(chosen.min_clearance_m);
    by_front[r.task.risk][r.task.seed].emplace(
        r.task.level, std::make_pair(r.selected, isSafetyRisk(r.task.risk) ? chosen.min_clearance_m : chosen.duration_s));
    if (out.benchmarks && new_plan) out.qualities.push_back(frontQuality(r.front, *out.benchmarks));
  }
  if (selection) out.selection = *selection;
  out.fronts = static_cast<int>(planned.size());
  const bool shared = out.fronts < out.runs;
  for (const auto& risk : order) {
    RiskCurve c;
    c.risk = risk;
    for (const auto& [level, values] : sweep[risk]) {
      c.levels.push_back(level);
      for (int k = 0; k < 3; ++k) c.mean[k].push_back(stats(values[k]).mean);
      c.mean_min_clearance.push_back(stats(values[3]).mean);
    }
    RiskResponse response;
    response.risk = risk;
    response.non_decreasing = isSafetyRisk(risk);
    response.quantity = response.non_decreasing ? "min_clearance_m" : "duration_s";
    response.shared_fronts = shared;
    response.first = response.last = kNaN;
    if (!c.levels.empty()) {
      response.first_level = c.levels.front();
      response.last_level = c.levels.back();
    }
    std::vector<double> distinct, first, last;
    if (shared) {
      for (const auto& [seed, levels] : by_front[risk]) {
        if (levels.size() != c.levels.size()) continue;  // a level without a selection
        std::vector<double> values;
        std::set<int> members;
        for (const auto& [level, chosen] : levels) {
          values.push_back(chosen.second);
          members.insert(chosen.first);
        }
        if (!std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); })) continue;
        ++response.sweeps;
        if (monotone(values, response.non_decreasing)) ++response.monotone;
        distinct.push_back(static_cast<double>(members.size()));
        first.push_back(values.front());
        last.push_back(values.back());
      }
    } else {
      const std::vector<double>& curve =
          response.non_decreasing ? c.mean_min_clearance : c.mean[static_cast<int>(Metric::duration)];
      if (!curve.empty() && std::all_of(curve.begin(), curve.end(), [](double v) { return std::isfinite(v); })) {
        response.sweeps = 1;
        response.monotone = monotone(curve, response.non_decreasing) ? 1 : 0;
        first.push_back(curve.front());
        last.push_back(curve.back());
      }
    }
    response.monotone_percent = response.sweeps > 0 ? 100.0 * response.monotone / response.sweeps : kNaN;
    response.distinct = stats(distinct);
    response.first = stats(first).mean;
    response.last = stats(last).mean;
    out.curves.push_back(std::move(c));
    out.responses.push_back(std::move(response));
  }
  for (int k = 0; k < 3; ++k) {
    out.selected_span[k] = span(all[k]);
    if (out.benchmarks) {
      const Interval b = out.benchmarks->range(static_cast<Metric>(k));
      out.coverage_percent[k] = coverage(all[k], b);
      out.span_ratio_percent[k] = spanRatio(all[k], b);
    } else {
      out.coverage_percent[k] = out.span_ratio_percent[k] = kNaN;
    }
  }
  out.quality = summariseQuality(out.qualities);
  out.run_ms = stats(ms);
  return out;
}

}  // namespace arena::study
