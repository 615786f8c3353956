#pragma once
/// @file Flight logs (time series) and the extraction of steady segments from them: log → flight table.
///
/// Flight-log CSV (column order free, unknown columns ignored):
///   t            [s]    sample time, strictly increasing
///   vx, vy, vz   [m/s]  velocity (world frame, z up)
///   power        [W]    electrical power, >= 0
///   or voltage [V] (> 0) and current [A] (>= 0): power = voltage × current. If a `power` column is present
///   it is used and voltage/current are ignored.
/// Errors name the file, the line and the column (e.g. "log.csv:17:6 (column \"current\"): ...").
///
/// A PX4 ULog file (found by its magic bytes, whatever its name) is read instead by readULogFlightLog
/// (docs/flight-logs.md): power from battery_status, velocity from vehicle_local_position.
///
/// Steady segments: a run of consecutive samples whose speed stays within `speed_tolerance` of the run's
/// mean speed and whose direction stays within `angle_tolerance_deg` of the run's mean direction (or whose
/// speed stays below `hover_speed`: a hover segment), lasting at least `min_duration` + 2 `trim` seconds.
/// `trim` seconds are then dropped at both ends (power lags the velocity in transients); the remaining
/// samples give one steady flight: mean velocity, mean power, duration.

#include <cstddef>
#include <string>
#include <vector>

#include "arena/core/geometry.hpp"
#include "arena/power/steady_flight.hpp"

namespace arena {

struct FlightLogSample {
  double t = 0.0;                ///< s
  Vec3 velocity = Vec3::Zero();  ///< m/s
  double power = 0.0;            ///< W
};

struct FlightLog {
  std::string source;                  ///< File name, for messages.
  std::vector<FlightLogSample> samples;
  std::vector<std::size_t> lines;      ///< File line of each sample (empty for a synthetic log).
  std::vector<std::string> warnings;   ///< What the reader noticed (a damaged ULog, invalid flags), one line each.
};

/// Reads a flight log (format above). Throws InvalidInput naming file, line and column on an empty or
/// malformed file, missing columns, non-numeric/NaN cells, negative power or current, non-positive
/// voltage, or a time that does not increase.
/// A PX4 ULog file is read by readULogFlightLog.
FlightLog readFlightLog(const std::string& path);

/// The power model's samples from a PX4 ULog (docs/flight-logs.md): electrical power from battery_status
/// (`power` when the format has it, else voltage_v × current_a; the instances summed), velocity from
/// vehicle_local_position (vx, vy, vz in NED turned into x east, y north, z up), on the clock of the battery
/// instance with the most samples, the other series interpolated linearly onto it; samples where a series has a
/// gap over kMaxULogGap s or no reading yet are left out. Throws InvalidInput naming the file and every missing
/// topic (or one without a usable sample).
FlightLog readULogFlightLog(const std::string& path);
/// The longest gap (s) between two samples of a series across which readULogFlightLog interpolates.
inline constexpr double kMaxULogGap = 2.0;
FlightLog parseFlightLog(const std::string& csv_text, const std::string& source_name);

/// The log as CSV: t, vx, vy, vz and either power, or voltage and current (`voltages` gives the battery
/// voltage of each sample; current = power / voltage).
std::string flightLogCsv(const FlightLog& log, const std::vector<double>& voltages = {},
                         const std::string& comment = "");

struct SteadySegmentOptions {
  double min_duration = 5.0;        ///< s, after trimming.
  double trim = 1.0;                ///< s dropped at each end of a steady run.
  double speed_tolerance = 0.15;    ///< m/s, |speed - run mean speed|.
  double angle_tolerance_deg = 8.0; ///< degrees between a sample's velocity and the run's mean velocity.
  double hover_speed = kHoverSpeed; ///< m/s, below this a sample counts as hovering.
  bool include_hover = true;        ///< Also return hover segments (their velocity is ~0).
};

struct SteadySegment {
  std::size_t first = 0, last = 0;  ///< Sample indices kept after trimming (inclusive).
  SteadyFlight flight;              ///< Mean velocity, mean power, duration; label "t=<start>-<end>s".
};

/// All steady segments of the log, in time order (see the file comment). Throws InvalidInput on invalid
/// options.
std::vector<SteadySegment> extractSteadySegments(const FlightLog& log, const SteadySegmentOptions& options = {});

/// The steady flights of the log. Throws InvalidInput naming the file, the lines and the columns searched
/// when the log has no steady segment.
std::vector<SteadyFlight> extractSteadyFlights(const FlightLog& log, const SteadySegmentOptions& options = {});

}  // namespace arena
