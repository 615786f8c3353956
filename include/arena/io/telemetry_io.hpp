#pragma once
/// @file Telemetry files (CSV, columns and units in docs/mission.md) for the risk estimator and the simulated
/// mission.
///
/// Required columns: time_s, wind_speed_mps, wind_gust_mps, motor_saturation, link_rate_kbps, packet_loss,
/// gps_satellites, hdop, battery_soc, battery_energy_J; optional: x_m, y_m, z_m (all three or none).
/// Other columns are ignored. Errors are one line "<file>:<line>:<column> (column "<name>"): <reason>":
/// a missing column (named), a cell that is not a finite number (NaN, inf, text), a timestamp not strictly
/// above the previous one, a value outside its physical range (negative wind, a fraction outside [0, 1], ...).
///
/// A PX4 ULog flight log (found by its magic bytes) is read by readULogTelemetry instead (docs/flight-logs.md).

#include <string>
#include <vector>

#include "arena/mission/risk_estimator.hpp"

namespace arena {

/// The required column names, in the documented order.
const std::vector<std::string>& telemetryColumns();

/// Reads a telemetry file (CSV, or a PX4 ULog: then `notes`, when given, receives readULogTelemetry's notes); at
/// least one row. Throws InvalidInput as described above.
std::vector<TelemetrySample> readTelemetry(const std::string& path, std::vector<std::string>* notes = nullptr);

/// The telemetry of a PX4 ULog (docs/flight-logs.md), one sample every `period_s` from the first to the last
/// reading of the topics used, each factor the last reading at or before the sample (the first before it), time_s
/// from the first reading:
///   wind from `wind` or `wind_estimate` (speed |(windspeed_north, windspeed_east)|, gust the speed plus twice the
///   standard deviation sqrt(variance_north + variance_east));
///   localization from vehicle_gps_position or sensor_gps (satellites_used, 0 without a 3D fix (fix_type < 3);
///   hdop the horizontal position error in m: eph, or estimator_status' pos_horiz_accuracy where larger);
///   communication from telemetry_status (packet loss: rx_message_lost_rate, or the lost share of
///   rx_message_count + rx_message_lost_count; 1 without a ground station's heartbeat; the best instance);
///   battery from battery_status (state of charge the lowest `remaining` of the instances; energy left
///   Σ remaining × capacity [mAh] × 3.6 × voltage_v when every instance has a capacity).
/// A risk whose topics are absent (or hold no data) is marked unmeasured in every sample (TelemetrySample::has_*)
/// and named in `notes`, as are a damaged file, duplicated topics and the factors no topic gives (motor
/// saturation, link rate: neutral values). Throws InvalidInput when the log has none of the topics.
std::vector<TelemetrySample> readULogTelemetry(const std::string& path, std::vector<std::string>& notes,
                                               double period_s = 0.5);
/// The same from CSV text; `source_name` prefixes every error.
std::vector<TelemetrySample> parseTelemetry(const std::string& text, const std::string& source_name);

}  // namespace arena
