#pragma once
/// @file Telemetry files (CSV, columns and units in docs/mission.md) for the risk estimator and the simulated
/// mission.
///
/// Required columns: time_s, wind_speed_mps, wind_gust_mps, motor_saturation, link_rate_kbps, packet_loss,
/// gps_satellites, hdop, battery_soc, battery_energy_J; optional: x_m, y_m, z_m (all three or none).
/// Other columns are ignored. Errors are one line "<file>:<line>:<column> (column "<name>"): <reason>":
/// a missing column (named), a cell that is not a finite number (NaN, inf, text), a timestamp not strictly
/// above the previous one, a value outside its physical range (negative wind, a fraction outside [0, 1], ...).

#include <string>
#include <vector>

#include "arena/mission/risk_estimator.hpp"

namespace arena {

/// The required column names, in the documented order.
const std::vector<std::string>& telemetryColumns();

/// Reads a telemetry file; at least one row. Throws InvalidInput as described above.
std::vector<TelemetrySample> readTelemetry(const std::string& path);
/// The same from CSV text; `source_name` prefixes every error.
std::vector<TelemetrySample> parseTelemetry(const std::string& text, const std::string& source_name);

}  // namespace arena
