#pragma once
/// @file Mission risks from telemetry (beyond the paper, which names the factors of each risk but gives no
/// formula; docs/mission.md): wind risk WR, communication risk CR, localization risk LR, battery risk BR,
/// each in [0, 1], for the vote of eq. coefficient_adjustment_functions.
///
/// Every factor goes through a piecewise-linear monotone mapping between thresholds (RiskMapping); a risk is
/// the largest of its factors' values, so it is monotone in every input and each factor alone can raise it
/// to 1:
///   WR = max(m_wind(wind speed), m_gust(gust speed), m_saturation(motor saturation))
///   CR = max(m_rate(link data rate), m_loss(packet loss))
///   LR = max(m_satellites(GPS satellite count), m_hdop(HDOP))
///   BR = max(m_soc(state of charge), m_margin(energy still needed / energy left))
/// where the energy still needed is the rest of the selected trajectory plus the return home, from the
/// project's power model (energyStillNeeded, mission.hpp).

#include <string>
#include <utility>
#include <vector>

#include "arena/core/geometry.hpp"
#include "arena/select/vote.hpp"

namespace arena {

/// One telemetry sample (SI units; docs/mission.md lists the CSV columns).
struct TelemetrySample {
  double time_s = 0.0;             ///< mission time, s
  double wind_speed_mps = 0.0;     ///< mean wind speed, m/s (>= 0)
  double wind_gust_mps = 0.0;      ///< gust speed, m/s (>= 0)
  double motor_saturation = 0.0;   ///< largest motor command as a fraction of its maximum, [0, 1]
  double link_rate_kbps = 0.0;     ///< data rate of the link to the ground station, kbit/s (>= 0)
  double packet_loss = 0.0;        ///< fraction of packets lost, [0, 1]
  double gps_satellites = 0.0;     ///< satellites used in the fix (>= 0)
  double hdop = 0.0;               ///< horizontal dilution of precision (>= 0)
  double battery_soc = 1.0;        ///< state of charge, [0, 1]
  double battery_energy_J = 0.0;   ///< energy left in the battery, J (>= 0)
  bool has_position = false;
  Vec3 position = Vec3::Zero();    ///< m, map frame (optional in the file)
  /// Which risks the source measured (a CSV file measures all four; a flight log may lack a topic): a risk that
  /// was not measured is held at RiskEstimatorSettings::unmeasured.
  bool has_wind = true, has_communication = true, has_localization = true, has_battery = true;
  /// False when the energy left is unknown (a log without the pack's capacity): BR from the state of charge alone.
  bool has_battery_energy = true;
};

/// A piecewise-linear monotone mapping x -> risk in [0, 1]: breakpoints (x_k, r_k) with x strictly
/// increasing and r monotone (non-decreasing or non-increasing) from 0 to 1 or from 1 to 0; constant beyond
/// the end breakpoints. The usual case is a ramp of two breakpoints: 0 at one threshold, 1 at the other.
class RiskMapping {
 public:
  RiskMapping() = default;
  /// Throws InvalidInput naming `name` unless the breakpoints are as described above (at least two).
  RiskMapping(std::string name, std::vector<std::pair<double, double>> breakpoints);
  /// 0 at `zero_at`, 1 at `one_at`, linear between (zero_at > one_at: a decreasing input, e.g. satellites).
  static RiskMapping ramp(std::string name, double zero_at, double one_at);

  double operator()(double x) const;
  const std::string& name() const { return name_; }
  const std::vector<std::pair<double, double>>& breakpoints() const { return points_; }

 private:
  std::string name_;
  std::vector<std::pair<double, double>> points_;
};

/// The mappings, with the defaults of docs/mission.md (each justified there).
struct RiskEstimatorSettings {
  RiskMapping wind_speed = RiskMapping::ramp("wind_speed", 3.0, 10.0);        ///< m/s
  RiskMapping wind_gust = RiskMapping::ramp("wind_gust", 5.0, 14.0);          ///< m/s
  RiskMapping motor_saturation = RiskMapping::ramp("motor_saturation", 0.6, 0.9);
  RiskMapping link_rate = RiskMapping::ramp("link_rate", 2000.0, 250.0);      ///< kbit/s, decreasing
  RiskMapping packet_loss = RiskMapping::ramp("packet_loss", 0.02, 0.25);
  RiskMapping gps_satellites = RiskMapping::ramp("gps_satellites", 12.0, 6.0);  ///< decreasing
  RiskMapping hdop = RiskMapping::ramp("hdop", 1.0, 4.0);
  RiskMapping battery_soc = RiskMapping::ramp("battery_soc", 0.4, 0.15);      ///< decreasing
  RiskMapping energy_margin = RiskMapping::ramp("energy_ratio", 0.5, 0.9);    ///< needed / left
  /// The value of a risk its source did not measure (TelemetrySample::has_*): halfway, neither calm nor alarm.
  MissionRisks unmeasured{0.5, 0.5, 0.5, 0.5};
};

/// Sets the unmeasured value of the risk `name` (wind, communication, localization, battery) from
/// "name=value", value in [0, 1] (the CLI option `--unmeasured-risk`); throws InvalidInput naming the bad text.
void setUnmeasuredRisk(RiskEstimatorSettings& settings, const std::string& spec);

/// Replaces the mapping called `name` (wind_speed, wind_gust, motor_saturation, link_rate, packet_loss,
/// gps_satellites, hdop, battery_soc, energy_ratio) by a ramp from `zero_at` to `one_at`; throws
/// InvalidInput on an unknown name. Used by the CLI option `--mapping name=zero_at:one_at`.
void setRiskRamp(RiskEstimatorSettings& settings, const std::string& name, double zero_at, double one_at);
/// The same from "name=zero_at:one_at" (e.g. "wind_speed=4:12"); throws InvalidInput naming the bad text.
void setRiskRamp(RiskEstimatorSettings& settings, const std::string& spec);

/// The four risks of one sample. `energy_needed_J` < 0 means unknown: BR then comes from the state of charge
/// alone. A risk the sample did not measure is settings.unmeasured's. Throws InvalidInput naming the field if a
/// sample value is not finite.
MissionRisks estimateRisks(const TelemetrySample& sample, const RiskEstimatorSettings& settings,
                           double energy_needed_J = -1.0);

}  // namespace arena
