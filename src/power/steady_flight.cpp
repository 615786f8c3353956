#include "arena/power/steady_flight.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "arena/core/error.hpp"
#include "arena/format/csv.hpp"

namespace arena {
namespace {

std::vector<SteadyFlight> fromTable(const CsvTable& table) {
  table.requireColumns({"vx", "vy", "vz", "power"});
  if (table.rowCount() == 0) throw InvalidInput(table.source() + ": no flights (the file has only a header)");
  const bool has_speed = table.hasColumn("speed");
  const bool has_duration = table.hasColumn("duration");
  const bool has_label = table.hasColumn("label");
  std::vector<SteadyFlight> flights;
  flights.reserve(table.rowCount());
  for (std::size_t r = 0; r < table.rowCount(); ++r) {
    SteadyFlight f;
    f.velocity = Vec3(table.number(r, "vx"), table.number(r, "vy"), table.number(r, "vz"));
    for (const char* axis : {"vx", "vy", "vz"})
      if (std::fabs(table.number(r, axis)) > kMaxFlightSpeed)
        throw InvalidInput(table.where(r, axis) + ": " + table.text(r, axis) + " m/s: beyond " +
                           describe(kMaxFlightSpeed) + " m/s, no flight");
    if (has_speed) {
      const double speed = table.number(r, "speed");
      if (speed < 0.0)
        throw InvalidInput(table.where(r, "speed") + ": " + table.text(r, "speed") + " m/s: a speed cannot be negative");
      const double norm = f.velocity.norm();
      if (speed > 0.0 && norm == 0.0)
        throw InvalidInput(table.where(r) + ": speed " + table.text(r, "speed") +
                           " m/s with a zero direction (vx, vy, vz)");
      // Rescale only a real difference, so that a table written by flightTableCsv reads back bit-exactly.
      if (norm > 0.0 && std::fabs(speed - norm) > 1e-12 * std::max(1.0, norm)) f.velocity *= speed / norm;
    }
    f.power = table.number(r, "power");
    if (!(f.power > 0.0 && f.power <= kMaxFlightPower))
      throw InvalidInput(table.where(r, "power") + ": " + table.text(r, "power") +
                         " W: a steady electrical power must be positive and at most " + describe(kMaxFlightPower) + " W");
    if (has_duration) {
      f.duration = table.number(r, "duration");
      if (f.duration < 0.0)
        throw InvalidInput(table.where(r, "duration") + ": " + table.text(r, "duration") +
                           " s: a duration cannot be negative (0 means unknown)");
    }
    if (has_label) f.label = table.text(r, "label");
    flights.push_back(std::move(f));
  }
  return flights;
}

std::string csvCell(const std::string& text) {
  const auto blank = [](char c) { return c == ' ' || c == '\t'; };
  // Quote a label that holds a separator, a quote or '#', or has blanks at its ends (the reader trims them).
  const bool plain = text.find_first_of(",\"\r\n#") == std::string::npos &&
                     (text.empty() || (!blank(text.front()) && !blank(text.back())));
  if (plain) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, (c == '\n' || c == '\r') ? ' ' : c);
  return quoted + "\"";
}

}  // namespace

std::vector<SteadyFlight> readFlightTable(const std::string& path) { return fromTable(CsvTable::read(path)); }

std::vector<SteadyFlight> parseFlightTable(const std::string& csv_text, const std::string& source_name) {
  return fromTable(CsvTable::parse(csv_text, source_name));
}

std::string flightTableCsv(const std::vector<SteadyFlight>& flights, const std::string& comment) {
  std::ostringstream out;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out << "# " << line << '\n';
  out << "label,vx,vy,vz,speed,power,duration\n";
  for (const auto& f : flights) {
    out << csvCell(f.label) << ',' << formatNumber(f.velocity.x()) << ',' << formatNumber(f.velocity.y()) << ','
        << formatNumber(f.velocity.z()) << ',' << formatNumber(f.speed()) << ',' << formatNumber(f.power) << ','
        << formatNumber(f.duration) << '\n';
  }
  return out.str();
}

}  // namespace arena
