#include "arena/io/study_plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace arena::study {
namespace {

std::string fmt(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

/// Grid steps of the simplex from the points' coefficients (n = 1/step), at least 1.
int simplexSteps(const SensitivitySummary& s) {
  double smallest = 1.0;
  for (const auto& p : s.points)
    for (double k : {p.coefficients.time, p.coefficients.safety, p.coefficients.energy})
      if (k > 1e-9) smallest = std::min(smallest, k);
  return std::max(1, static_cast<int>(std::lround(1.0 / smallest)));
}

}  // namespace

std::array<plot::Plot, 3> sensitivityPlots(const SensitivitySummary& s) {
  const char* titles[3] = {"Selected: time cost (s)", "Selected: safety cost", "Selected: energy cost (J)"};
  const int digits[3] = {2, 4, 0};
  const int n = simplexSteps(s);
  const double h = 0.5 / n;
  std::array<plot::Plot, 3> plots;
  for (int j = 0; j < 3; ++j) {
    plot::Plot& p = plots[j];
    p.title = std::string(titles[j]) + " — " + s.scenario;
    p.x_label = "k_T";
    p.y_label = "k_S";
    p.width = 720;
    p.height = 500;
    p.color_scale_label = j == 0 ? "time (s)" : (j == 1 ? "safety" : "energy (J)");
    plot::HeatMap hm;
    for (int i = 0; i <= n + 1; ++i) {
      hm.x_edges.push_back(-h + static_cast<double>(i) / n);
      hm.y_edges.push_back(-h + static_cast<double>(i) / n);
    }
    hm.values.assign(static_cast<std::size_t>((n + 1) * (n + 1)), std::numeric_limits<double>::quiet_NaN());
    for (const auto& point : s.points) {
      const int i = static_cast<int>(std::lround(point.coefficients.time * n));
      const int k = static_cast<int>(std::lround(point.coefficients.safety * n));
      if (i < 0 || k < 0 || i > n || k > n) continue;
      hm.values[static_cast<std::size_t>(k * (n + 1) + i)] = point.mean[j];
    }
    p.heat_map = hm;
    p.x_range = std::make_pair(-h, 1 + h);
    p.y_range = std::make_pair(-h, 1 + h);
    // The k_E axis at 45°: k_E = 0 on the hypotenuse (0.5, 0.5), 1 at the origin, ticks every 0.2.
    p.series.push_back(plot::Series::polyline("k_E axis (45°)", {0.5, 0.0},
                                              {0.5, 0.0}, "#444444"));
    p.series.back().dashed = true;
    std::vector<double> tx, ty;
    for (int t = 0; t <= 5; ++t) {
      const double ke = 0.2 * t;
      tx.push_back(0.5 * (1 - ke));
      ty.push_back(0.5 * (1 - ke));
    }
    auto ticks = plot::Series::markers("k_E = 0 … 1 by 0.2", tx, ty, "#444444");
    ticks.marker = plot::Marker::cross;
    ticks.marker_size = 4;
    p.series.push_back(ticks);
    if (!s.outliers[j].empty()) {
      std::vector<double> ox, oy;
      double largest = -std::numeric_limits<double>::infinity();
      for (const auto& [point, value] : s.outliers[j]) {
        ox.push_back(s.points[point].coefficients.time);
        oy.push_back(s.points[point].coefficients.safety);
        largest = std::max(largest, value);
      }
      auto marks = plot::Series::markers("> 3σ: " + std::to_string(s.outliers[j].size()) + " runs, max " +
                                             fmt(largest, digits[j]),
                                         ox, oy, "#d62728");
      marks.marker = plot::Marker::square;
      marks.marker_size = 6;
      p.series.push_back(marks);
    }
    if (std::isfinite(s.all[j].max)) {
      // The largest selected value of the study, wherever it is.
      bool found = false;
      for (const auto& point : s.points)
        for (double v : point.selected[j])
          if (!found && v == s.all[j].max) {
            found = true;
            auto mx = plot::Series::markers("max " + fmt(v, digits[j]), {point.coefficients.time},
                                            {point.coefficients.safety}, "#000000");
            mx.marker = plot::Marker::diamond;
            mx.marker_size = 5;
            p.series.push_back(mx);
          }
    }
  }
  return plots;
}

namespace {
const char* kRiskColors[4] = {"#1f77b4", "#2ca02c", "#d62728", "#9467bd"};
const char* kBenchmarkNames[3] = {"fastest benchmark", "safest benchmark", "most efficient benchmark"};
const char* kBenchmarkColors[3] = {"#ff7f0e", "#17becf", "#8c564b"};
}  // namespace

plot::Plot riskMinClearancePlot(const RiskSummary& s) {
  plot::Plot p;
  p.title = "Selected: minimum obstacle distance — " + s.scenario;
  p.x_label = "risk level";
  p.y_label = "minimum distance to obstacles (m)";
  p.x_range = std::make_pair(0.0, 1.0);
  for (std::size_t c = 0; c < s.curves.size(); ++c) {
    auto series = plot::Series::markers(s.curves[c].risk, s.curves[c].levels, s.curves[c].mean_min_clearance,
                                        kRiskColors[c % 4]);
    series.line = true;
    p.series.push_back(series);
  }
  if (s.benchmarks)
    for (int j = 0; j < 3; ++j)
      if (s.benchmarks->best[j])
        p.lines.push_back(
            plot::ReferenceLine::atY(s.benchmarks->best[j]->min_clearance_m, kBenchmarkNames[j], kBenchmarkColors[j]));
  return p;
}

std::array<plot::Plot, 3> riskPlots(const RiskSummary& s) {
  const char* titles[3] = {"Selected: mean obstacle distance", "Selected: duration", "Selected: energy"};
  const char* ylabels[3] = {"mean distance to obstacles (m)", "duration (s)", "energy (J)"};
  const char* const* colors = kRiskColors;
  const char* const* bench_names = kBenchmarkNames;
  const char* const* bench_colors = kBenchmarkColors;
  std::array<plot::Plot, 3> plots;
  for (int k = 0; k < 3; ++k) {
    plot::Plot& p = plots[k];
    p.title = std::string(titles[k]) + " — " + s.scenario;
    p.x_label = "risk level";
    p.y_label = ylabels[k];
    p.x_range = std::make_pair(0.0, 1.0);
    for (std::size_t c = 0; c < s.curves.size(); ++c) {
      auto series = plot::Series::markers(s.curves[c].risk, s.curves[c].levels, s.curves[c].mean[k], colors[c % 4]);
      series.line = true;
      p.series.push_back(series);
    }
    if (s.benchmarks) {
      const Interval b = s.benchmarks->range(static_cast<Metric>(k));
      p.bands.push_back(plot::Band::overY(b.lo, b.hi, "benchmark range"));
      for (int j = 0; j < 3; ++j)
        if (s.benchmarks->best[j])
          p.lines.push_back(plot::ReferenceLine::atY(metricValue(*s.benchmarks->best[j], static_cast<Metric>(k)),
                                                     bench_names[j], bench_colors[j]));
    }
  }
  return plots;
}

}  // namespace arena::study
