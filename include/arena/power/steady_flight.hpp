#pragma once
/// @file Steady flights: the data the power model is fitted from and validated on (paper Sec. V, 42 steady
/// flights at 2 m/s), and their CSV table.
///
/// Flight table CSV (one row per steady flight; column order free; unknown columns ignored):
///   vx, vy, vz  [m/s]  mean velocity of the steady segment (its direction is the flight direction v̂, its norm
///                      the speed). A unit vector is accepted too, with an optional `speed` column [m/s]
///                      that then sets the speed (the vector is rescaled to that norm).
///   power       [W]    mean electrical power over the segment, finite and positive.
///   duration    [s]    optional, >= 0 (0 = unknown): length of the steady segment; weights the fit.
///   label              optional free text (e.g. "+x", "dir07"), kept for plots.
/// A flight whose speed is below `kHoverSpeed` is a hover flight (used only as hover power).

#include <string>
#include <vector>

#include "arena/core/geometry.hpp"

namespace arena {

/// Below this speed (m/s) a steady flight counts as hovering.
inline constexpr double kHoverSpeed = 0.3;

struct SteadyFlight {
  Vec3 velocity = Vec3::Zero();  ///< Mean velocity, m/s (world frame, z up).
  double power = 0.0;            ///< Mean electrical power, W.
  double duration = 0.0;         ///< Length of the steady segment, s; 0 = unknown.
  std::string label;

  double speed() const { return velocity.norm(); }
  Vec3 direction() const { return speed() > 0.0 ? Vec3(velocity / speed()) : Vec3(Vec3::Zero()); }
  bool isHover() const { return speed() < kHoverSpeed; }
};

/// Reads a flight table. Throws InvalidInput naming file, line and column for an empty or malformed file,
/// a missing column, a non-numeric/NaN cell, a non-positive power, a negative duration, or no row at all.
std::vector<SteadyFlight> readFlightTable(const std::string& path);

/// Beyond any multirotor's flights: flight tables and logs refuse speeds (each axis) and powers above these,
/// which overflow the fits' and the validation's sums into inf and NaN.
inline constexpr double kMaxFlightSpeed = 1e3;  // m/s
inline constexpr double kMaxFlightPower = 1e8;  // W
/// Same, from text; `source_name` prefixes the errors.
std::vector<SteadyFlight> parseFlightTable(const std::string& csv_text, const std::string& source_name);

/// The table as CSV text (columns label, vx, vy, vz, speed, power, duration), numbers exact (round-trip).
std::string flightTableCsv(const std::vector<SteadyFlight>& flights, const std::string& comment = "");

}  // namespace arena
