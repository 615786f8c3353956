#include "arena/power/speed_dependent_power_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "arena/core/error.hpp"

namespace arena {

SpeedDependentPowerModel::SpeedDependentPowerModel(double hover_power, std::vector<CruiseQuadric> cruise)
    : hover_power_(hover_power), cruise_(std::move(cruise)) {
  require(std::isfinite(hover_power_) && hover_power_ > 0.0, "speed_dependent.hover_power", hover_power_,
          "must be a positive finite number of watts");
  require(!cruise_.empty(), "speed_dependent.cruise", "[]", "needs at least one cruise speed");
  for (const auto& c : cruise_)
    require(std::isfinite(c.speed) && c.speed > 0.0, "speed_dependent.cruise.speed", c.speed,
            "must be a positive finite speed in m/s");
  std::sort(cruise_.begin(), cruise_.end(),
            [](const CruiseQuadric& l, const CruiseQuadric& r) { return l.speed < r.speed; });
  for (std::size_t i = 1; i < cruise_.size(); ++i)
    require(cruise_[i].speed > cruise_[i - 1].speed, "speed_dependent.cruise.speed", cruise_[i].speed,
            "appears twice; each cruise speed needs exactly one quadric");
}

double SpeedDependentPowerModel::power(const Vec3& direction, double speed) const {
  if (std::isnan(speed)) return std::numeric_limits<double>::quiet_NaN();
  if (speed <= 0.0 || !(direction.squaredNorm() > 0.0)) return hover_power_;
  const CruiseQuadric& first = cruise_.front();
  if (speed < first.speed) return hover_power_ + speed / first.speed * (first.model.power(direction) - hover_power_);
  if (speed >= cruise_.back().speed) return cruise_.back().model.power(direction);
  // cruise_[i].speed <= speed < cruise_[i + 1].speed
  const auto upper = std::upper_bound(cruise_.begin(), cruise_.end(), speed,
                                      [](double s, const CruiseQuadric& c) { return s < c.speed; });
  const CruiseQuadric& hi = *upper;
  const CruiseQuadric& lo = *(upper - 1);
  const double f = (speed - lo.speed) / (hi.speed - lo.speed);
  const double p_lo = lo.model.power(direction);
  return p_lo + f * (hi.model.power(direction) - p_lo);
}

}  // namespace arena
