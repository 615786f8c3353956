#include "arena/power/power_validation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "arena/core/error.hpp"
#include "arena/power/power_model_fit.hpp"

namespace arena {
namespace {

std::string fixed(double v, int decimals = 2) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, v);
  return buffer;
}

}  // namespace

PowerValidation validatePowerModel(const PowerFunction& model, const std::vector<SteadyFlight>& flights,
                                   const std::vector<bool>& used_for_fit) {
  if (flights.empty()) throw InvalidInput("validation: no flights");
  require(used_for_fit.empty() || used_for_fit.size() == flights.size(), "used_for_fit", used_for_fit.size(),
          "needs one flag per flight");
  PowerValidation v;
  v.power_min = v.power_max = flights.front().power;
  for (std::size_t i = 0; i < flights.size(); ++i) {
    ValidationPoint p;
    p.flight = flights[i];
    p.model_power = model(flights[i].velocity, flights[i].speed());
    p.difference = flights[i].power - p.model_power;
    p.used_for_fit = !used_for_fit.empty() && used_for_fit[i];
    v.points.push_back(p);
    v.power_min = std::min(v.power_min, flights[i].power);
    v.power_max = std::max(v.power_max, flights[i].power);
  }
  v.power_range = v.power_max - v.power_min;
  double sum = 0.0, abs_sum = 0.0, sq_sum = 0.0;
  for (const auto& p : v.points) {
    if (p.used_for_fit) continue;
    ++v.count;
    sum += p.difference;
    abs_sum += std::fabs(p.difference);
    sq_sum += p.difference * p.difference;
    v.max_absolute_error = std::max(v.max_absolute_error, std::fabs(p.difference));
  }
  if (v.count < 2)
    throw InvalidInput("validation: " + std::to_string(v.count) +
                       " flight(s) left after excluding the fit flights; need at least two");
  const double n = static_cast<double>(v.count);
  v.mean_difference = sum / n;
  double var = 0.0;
  for (const auto& p : v.points)
    if (!p.used_for_fit) var += (p.difference - v.mean_difference) * (p.difference - v.mean_difference);
  v.sd_difference = std::sqrt(var / (n - 1.0));
  v.lower_limit = v.mean_difference - 1.96 * v.sd_difference;
  v.upper_limit = v.mean_difference + 1.96 * v.sd_difference;
  v.mean_absolute_error = abs_sum / n;
  v.rms_error = std::sqrt(sq_sum / n);
  if (v.power_range > 0.0) {
    v.bias_percent_of_range = 100.0 * std::fabs(v.mean_difference) / v.power_range;
    v.mae_percent_of_range = 100.0 * v.mean_absolute_error / v.power_range;
  }
  return v;
}

PowerValidation validateVehicleProfile(const VehicleProfile& profile, const std::vector<SteadyFlight>& flights,
                                       bool exclude_axis_flights) {
  std::vector<bool> fit(flights.size(), false);
  if (exclude_axis_flights)
    for (std::size_t i = 0; i < flights.size(); ++i) fit[i] = !flights[i].isHover() && isAxisDirection(flights[i].velocity);
  return validatePowerModel([&profile](const Vec3& d, double s) { return profile.power(d, s); }, flights, fit);
}

std::string validationSummary(const PowerValidation& v) {
  std::ostringstream out;
  const std::size_t excluded = v.points.size() - v.count;
  out << "validation flights:            " << v.count << " (" << excluded << " fit flight(s) excluded, "
      << v.points.size() << " in the table)\n";
  out << "mean difference (meas-model):  " << fixed(v.mean_difference) << " W\n";
  out << "standard deviation:            " << fixed(v.sd_difference) << " W\n";
  out << "limits of agreement (±1.96SD): [" << fixed(v.lower_limit) << ", " << fixed(v.upper_limit) << "] W\n";
  out << "mean absolute error:           " << fixed(v.mean_absolute_error) << " W (RMS " << fixed(v.rms_error)
      << " W, max " << fixed(v.max_absolute_error) << " W)\n";
  out << "full power range:              " << fixed(v.power_range) << " W (" << fixed(v.power_min) << " to "
      << fixed(v.power_max) << " W, all flights)\n";
  out << "|mean difference| / range:     " << fixed(v.bias_percent_of_range) << " %\n";
  out << "MAE / range:                   " << fixed(v.mae_percent_of_range) << " %\n";
  out << "paper (LineDrone, 36 flights): 11 W ± 118 W, 0.97 % of a 1137.6 W range\n";
  return out.str();
}

plot::Plot blandAltmanPlot(const PowerValidation& v, const std::string& title) {
  plot::Plot p;
  p.title = title;
  p.x_label = "mean of measured and model power (W)";
  p.y_label = "measured - model (W)";
  plot::Series up = plot::Series::markers("ascending (vz > 0)", {}, {}, "#2ca02c");
  plot::Series level = plot::Series::markers("horizontal", {}, {}, "#1f77b4");
  plot::Series down = plot::Series::markers("descending (vz < 0)", {}, {}, "#9467bd");
  down.marker = plot::Marker::square;
  up.marker = plot::Marker::diamond;
  bool fit_labelled = false;
  for (const auto& pt : v.points) {
    const double mean = 0.5 * (pt.flight.power + pt.model_power);
    if (pt.used_for_fit) {
      plot::ReferenceLine line =
          plot::ReferenceLine::atX(mean, fit_labelled ? "" : "fit flights (excluded)", "#bbbbbb", false);
      line.width = 1.0;
      fit_labelled = true;
      p.lines.push_back(line);
      continue;
    }
    const double vz = pt.flight.direction().z();
    plot::Series& s = vz > 1e-9 ? up : vz < -1e-9 ? down : level;
    s.x.push_back(mean);
    s.y.push_back(pt.difference);
  }
  for (auto* s : {&up, &level, &down})
    if (!s->x.empty()) p.series.push_back(*s);
  p.lines.push_back(plot::ReferenceLine::atY(v.mean_difference, "mean difference " + fixed(v.mean_difference) + " W",
                                             "#d62728"));
  p.lines.back().width = 2.0;
  p.lines.push_back(plot::ReferenceLine::atY(
      v.upper_limit, "±1.96 SD limits (SD " + fixed(v.sd_difference) + " W)", "#555555"));
  p.lines.push_back(plot::ReferenceLine::atY(v.lower_limit, "", "#555555"));
  p.lines.push_back(plot::ReferenceLine::atY(0.0, "", "#999999", false));
  p.lines.back().width = 0.8;
  return p;
}

TrajectoryComparison compareAlongLog(const VehicleProfile& profile, const FlightLog& log, double window) {
  if (log.samples.empty()) throw InvalidInput(log.source + ": no samples");
  require(std::isfinite(window) && window >= 0.0, "window", window, "must be >= 0 s");
  TrajectoryComparison c;
  c.window = window;
  double abs_sum = 0.0, sum = 0.0;
  for (const auto& s : log.samples) {
    const double speed = s.velocity.norm();
    const double model = profile.power(s.velocity, speed);
    c.t.push_back(s.t);
    c.speed.push_back(speed);
    c.measured.push_back(s.power);
    c.model.push_back(model);
    sum += s.power - model;
    abs_sum += std::fabs(s.power - model);
  }
  const double n = static_cast<double>(c.t.size());
  c.mean_difference = sum / n;
  c.mean_absolute_error = abs_sum / n;
  // Centred moving mean over [t - w/2, t + w/2] with a sliding window (times increase).
  std::size_t lo = 0, hi = 0;
  double window_sum = 0.0, smooth_abs = 0.0;
  for (std::size_t i = 0; i < c.t.size(); ++i) {
    while (hi < c.t.size() && c.t[hi] <= c.t[i] + 0.5 * window) window_sum += c.measured[hi++];
    while (c.t[lo] < c.t[i] - 0.5 * window) window_sum -= c.measured[lo++];
    c.measured_smoothed.push_back(window_sum / static_cast<double>(hi - lo));
    smooth_abs += std::fabs(c.measured_smoothed.back() - c.model[i]);
  }
  c.smoothed_mean_absolute_error = smooth_abs / n;
  for (std::size_t i = 1; i < c.t.size(); ++i) {
    const double dt = c.t[i] - c.t[i - 1];
    c.measured_energy += 0.5 * dt * (c.measured[i] + c.measured[i - 1]);
    c.model_energy += 0.5 * dt * (c.model[i] + c.model[i - 1]);
  }
  return c;
}

std::vector<plot::Plot> trajectoryPowerPlots(const TrajectoryComparison& c, const std::string& title) {
  plot::Plot power;
  power.title = title;
  power.x_label = "time (s)";
  power.y_label = "power (W)";
  plot::Series measured = plot::Series::polyline("measured", c.t, c.measured, "#b0b0b0");
  measured.line_width = 0.8;
  plot::Series smoothed = plot::Series::polyline("measured, " + fixed(c.window, 1) + " s moving mean", c.t,
                                                 c.measured_smoothed, "#222222");
  smoothed.line_width = 1.5;
  plot::Series model = plot::Series::polyline("model", c.t, c.model, "#1f77b4");
  model.line_width = 2.0;
  power.series = {measured, smoothed, model};
  plot::Plot speed;
  speed.title = "speed along the flight";
  speed.x_label = "time (s)";
  speed.y_label = "speed (m/s)";
  speed.height = 260;
  speed.series = {plot::Series::polyline("|v|", c.t, c.speed, "#ff7f0e")};
  return {power, speed};
}

}  // namespace arena
