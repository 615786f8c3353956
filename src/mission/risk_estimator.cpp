#include "arena/mission/risk_estimator.hpp"

#include <algorithm>
#include <cmath>

#include "arena/core/error.hpp"

namespace arena {

RiskMapping::RiskMapping(std::string name, std::vector<std::pair<double, double>> breakpoints)
    : name_(std::move(name)), points_(std::move(breakpoints)) {
  const std::string field = "risk mapping " + name_;
  require(points_.size() >= 2, field, points_.size(), "needs at least two breakpoints");
  for (std::size_t k = 0; k < points_.size(); ++k) {
    requireFinite(points_[k].first, field + " threshold");
    require(points_[k].second >= 0.0 && points_[k].second <= 1.0, field + " risk", points_[k].second,
            "must be in [0, 1]");
    if (k > 0)
      require(points_[k].first > points_[k - 1].first, field + " threshold", points_[k].first,
              "thresholds must increase strictly");
  }
  const bool rising = points_.front().second < points_.back().second;
  require((points_.front().second == 0.0 && points_.back().second == 1.0) ||
              (points_.front().second == 1.0 && points_.back().second == 0.0),
          field + " end risks", describe(points_.front().second) + " .. " + describe(points_.back().second),
          "must go from 0 to 1 or from 1 to 0");
  for (std::size_t k = 1; k < points_.size(); ++k)
    require(rising ? points_[k].second >= points_[k - 1].second : points_[k].second <= points_[k - 1].second,
            field + " risk", points_[k].second, "must be monotone");
}

RiskMapping RiskMapping::ramp(std::string name, double zero_at, double one_at) {
  require(zero_at != one_at, "risk mapping " + name + " thresholds", zero_at, "the two thresholds must differ");
  if (zero_at < one_at) return RiskMapping(std::move(name), {{zero_at, 0.0}, {one_at, 1.0}});
  return RiskMapping(std::move(name), {{one_at, 1.0}, {zero_at, 0.0}});
}

double RiskMapping::operator()(double x) const {
  if (points_.empty()) return 0.0;
  if (x <= points_.front().first) return points_.front().second;
  if (x >= points_.back().first) return points_.back().second;
  const auto hi = std::upper_bound(points_.begin(), points_.end(), x,
                                   [](double v, const std::pair<double, double>& p) { return v < p.first; });
  const auto lo = hi - 1;
  const double f = (x - lo->first) / (hi->first - lo->first);
  return std::clamp(lo->second + f * (hi->second - lo->second), 0.0, 1.0);
}

void setRiskRamp(RiskEstimatorSettings& s, const std::string& name, double zero_at, double one_at) {
  RiskMapping* target = nullptr;
  if (name == "wind_speed") target = &s.wind_speed;
  else if (name == "wind_gust") target = &s.wind_gust;
  else if (name == "motor_saturation") target = &s.motor_saturation;
  else if (name == "link_rate") target = &s.link_rate;
  else if (name == "packet_loss") target = &s.packet_loss;
  else if (name == "gps_satellites") target = &s.gps_satellites;
  else if (name == "hdop") target = &s.hdop;
  else if (name == "battery_soc") target = &s.battery_soc;
  else if (name == "energy_ratio") target = &s.energy_margin;
  else
    throw InvalidInput("risk mapping '" + name +
                       "': unknown (expected wind_speed, wind_gust, motor_saturation, link_rate, packet_loss, "
                       "gps_satellites, hdop, battery_soc or energy_ratio)");
  requireFinite(zero_at, "risk mapping " + name + " zero threshold");
  requireFinite(one_at, "risk mapping " + name + " one threshold");
  *target = RiskMapping::ramp(name, zero_at, one_at);
}

void setRiskRamp(RiskEstimatorSettings& s, const std::string& spec) {
  const auto eq = spec.find('=');
  const auto colon = spec.find(':', eq == std::string::npos ? 0 : eq);
  if (eq == std::string::npos || colon == std::string::npos)
    throw InvalidInput("risk mapping '" + spec + "': expected name=zero_at:one_at, e.g. wind_speed=4:12");
  auto number = [&](const std::string& text) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(text, &used);
    } catch (const std::exception&) {
      used = std::string::npos;
    }
    if (used != text.size() || text.empty())
      throw InvalidInput("risk mapping '" + spec + "': '" + text + "' is not a number");
    return v;
  };
  setRiskRamp(s, spec.substr(0, eq), number(spec.substr(eq + 1, colon - eq - 1)), number(spec.substr(colon + 1)));
}

MissionRisks estimateRisks(const TelemetrySample& x, const RiskEstimatorSettings& s, double energy_needed_J) {
  for (const auto& [value, field] :
       {std::pair<double, const char*>{x.wind_speed_mps, "wind_speed_mps"}, {x.wind_gust_mps, "wind_gust_mps"},
        {x.motor_saturation, "motor_saturation"}, {x.link_rate_kbps, "link_rate_kbps"},
        {x.packet_loss, "packet_loss"}, {x.gps_satellites, "gps_satellites"}, {x.hdop, "hdop"},
        {x.battery_soc, "battery_soc"}, {x.battery_energy_J, "battery_energy_J"}, {energy_needed_J, "energy_needed_J"}})
    requireFinite(value, field);
  MissionRisks r;
  r.wind = std::max({s.wind_speed(x.wind_speed_mps), s.wind_gust(x.wind_gust_mps), s.motor_saturation(x.motor_saturation)});
  r.communication = std::max(s.link_rate(x.link_rate_kbps), s.packet_loss(x.packet_loss));
  r.localization = std::max(s.gps_satellites(x.gps_satellites), s.hdop(x.hdop));
  r.battery = s.battery_soc(x.battery_soc);
  if (energy_needed_J >= 0.0 && x.has_battery_energy) {
    // The ratio of the energy still needed to the energy left; no energy left with some still needed is 1.
    double margin_risk = 0.0;
    if (x.battery_energy_J > 0.0) margin_risk = s.energy_margin(energy_needed_J / x.battery_energy_J);
    else if (energy_needed_J > 0.0) margin_risk = 1.0;
    r.battery = std::max(r.battery, margin_risk);
  }
  if (!x.has_wind) r.wind = s.unmeasured.wind;
  if (!x.has_communication) r.communication = s.unmeasured.communication;
  if (!x.has_localization) r.localization = s.unmeasured.localization;
  if (!x.has_battery) r.battery = s.unmeasured.battery;
  return r;
}

void setUnmeasuredRisk(RiskEstimatorSettings& s, const std::string& spec) {
  const auto eq = spec.find('=');
  const std::string name = spec.substr(0, eq);
  double* target = name == "wind"            ? &s.unmeasured.wind
                   : name == "communication" ? &s.unmeasured.communication
                   : name == "localization"  ? &s.unmeasured.localization
                   : name == "battery"       ? &s.unmeasured.battery
                                             : nullptr;
  if (eq == std::string::npos || target == nullptr)
    throw InvalidInput("unmeasured risk '" + spec +
                       "': expected wind|communication|localization|battery=value, e.g. wind=0.5");
  std::size_t used = 0;
  double v = 0;
  const std::string text = spec.substr(eq + 1);
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = std::string::npos;
  }
  if (text.empty() || used != text.size() || !(v >= 0.0 && v <= 1.0))
    throw InvalidInput("unmeasured risk '" + spec + "': '" + text + "' is not a risk in [0, 1]");
  *target = v;
}

}  // namespace arena
