#include "arena/io/telemetry_io.hpp"

#include <cmath>

#include "arena/core/error.hpp"
#include "arena/format/csv.hpp"
#include "arena/format/ulog.hpp"

namespace arena {
namespace {

std::vector<TelemetrySample> fromTable(const CsvTable& table) {
  table.requireColumns(telemetryColumns());
  const int position_columns = table.hasColumn("x_m") + table.hasColumn("y_m") + table.hasColumn("z_m");
  if (position_columns != 0 && position_columns != 3) table.requireColumns({"x_m", "y_m", "z_m"});
  if (table.rowCount() == 0)
    throw InvalidInput(table.source() + ":" + std::to_string(table.headerLine()) + ": no telemetry rows after the header");
  std::vector<TelemetrySample> samples;
  samples.reserve(table.rowCount());
  for (std::size_t r = 0; r < table.rowCount(); ++r) {
    // A cell in [lo, hi] (hi < 0: no upper bound).
    auto value = [&](const char* column, double lo, double hi, const char* range) {
      const double v = table.number(r, column);
      if (v < lo || (hi >= lo && v > hi))
        throw InvalidInput(table.where(r, column) + ": " + describe(v) + " is out of range (" + range + ")");
      return v;
    };
    TelemetrySample s;
    s.time_s = table.number(r, "time_s");
    if (r > 0 && !(s.time_s > samples.back().time_s))
      throw InvalidInput(table.where(r, "time_s") + ": " + describe(s.time_s) +
                         " is not after the previous timestamp " + describe(samples.back().time_s) +
                         " (timestamps must increase strictly)");
    s.wind_speed_mps = value("wind_speed_mps", 0, -1, "m/s, must be >= 0");
    s.wind_gust_mps = value("wind_gust_mps", 0, -1, "m/s, must be >= 0");
    s.motor_saturation = value("motor_saturation", 0, 1, "a fraction in [0, 1]");
    s.link_rate_kbps = value("link_rate_kbps", 0, -1, "kbit/s, must be >= 0");
    s.packet_loss = value("packet_loss", 0, 1, "a fraction in [0, 1]");
    s.gps_satellites = value("gps_satellites", 0, -1, "a count, must be >= 0");
    s.hdop = value("hdop", 0, -1, "must be >= 0");
    s.battery_soc = value("battery_soc", 0, 1, "a fraction in [0, 1]");
    s.battery_energy_J = value("battery_energy_J", 0, -1, "J, must be >= 0");
    if (position_columns == 3) {
      s.has_position = true;
      s.position = Vec3(table.number(r, "x_m"), table.number(r, "y_m"), table.number(r, "z_m"));
    }
    samples.push_back(s);
  }
  return samples;
}

}  // namespace

const std::vector<std::string>& telemetryColumns() {
  static const std::vector<std::string> columns = {
      "time_s", "wind_speed_mps", "wind_gust_mps", "motor_saturation", "link_rate_kbps",
      "packet_loss", "gps_satellites", "hdop", "battery_soc", "battery_energy_J"};
  return columns;
}

std::vector<TelemetrySample> readTelemetry(const std::string& path, std::vector<std::string>* notes) {
  if (ulog::isULogFile(path)) {
    std::vector<std::string> ignored;
    return readULogTelemetry(path, notes ? *notes : ignored);
  }
  return fromTable(CsvTable::read(path));
}

std::vector<TelemetrySample> parseTelemetry(const std::string& text, const std::string& source_name) {
  return fromTable(CsvTable::parse(text, source_name));
}

}  // namespace arena
