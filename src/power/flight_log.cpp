#include "arena/power/flight_log.hpp"

#include <cmath>
#include <sstream>

#include "arena/core/error.hpp"
#include "arena/format/csv.hpp"
#include "arena/format/ulog.hpp"
#include "arena/power/steady_flight.hpp"

namespace arena {
namespace {

constexpr double kPi = 3.14159265358979323846;

FlightLog fromTable(const CsvTable& table) {
  table.requireColumns({"t", "vx", "vy", "vz"});
  const bool has_power = table.hasColumn("power");
  if (!has_power) {
    if (!table.hasColumn("voltage") && !table.hasColumn("current"))
      throw InvalidInput(table.source() + ":" + std::to_string(table.headerLine()) +
                         ": missing column \"power\" (or the "
                         "two columns \"voltage\" and \"current\")");
    table.requireColumns({"voltage", "current"});
  }
  if (table.rowCount() == 0) throw InvalidInput(table.source() + ": no samples (the file has only a header)");
  FlightLog log;
  log.source = table.source();
  log.samples.reserve(table.rowCount());
  for (std::size_t r = 0; r < table.rowCount(); ++r) {
    FlightLogSample s;
    s.t = table.number(r, "t");
    if (!log.samples.empty() && !(s.t > log.samples.back().t))
      throw InvalidInput(table.where(r, "t") + ": t = " + table.text(r, "t") +
                         " s does not increase (previous sample at " + describe(log.samples.back().t) + " s)");
    s.velocity = Vec3(table.number(r, "vx"), table.number(r, "vy"), table.number(r, "vz"));
    for (const char* axis : {"vx", "vy", "vz"})
      if (std::fabs(table.number(r, axis)) > kMaxFlightSpeed)
        throw InvalidInput(table.where(r, axis) + ": " + table.text(r, axis) + " m/s: beyond " +
                           describe(kMaxFlightSpeed) + " m/s, no flight");
    if (has_power) {
      s.power = table.number(r, "power");
      if (s.power < 0.0)
        throw InvalidInput(table.where(r, "power") + ": " + table.text(r, "power") +
                           " W: an electrical power cannot be negative");
    } else {
      const double voltage = table.number(r, "voltage");
      const double current = table.number(r, "current");
      if (!(voltage > 0.0))
        throw InvalidInput(table.where(r, "voltage") + ": " + table.text(r, "voltage") +
                           " V: the battery voltage must be positive");
      if (current < 0.0)
        throw InvalidInput(table.where(r, "current") + ": " + table.text(r, "current") +
                           " A: a negative current (charging) gives a negative power, which the model does not have");
      s.power = voltage * current;
    }
    if (!(s.power <= kMaxFlightPower))  // the message writes kMaxFlightPower as 1e8
      throw InvalidInput(table.where(r, has_power ? "power" : "current") + ": " + describe(s.power) +
                         " W: beyond 1e8 W, no multirotor's electrical power");
    log.samples.push_back(s);
    log.lines.push_back(table.lineOf(r));
  }
  return log;
}

double angleDeg(const Vec3& a, const Vec3& b) {
  const double na = a.norm(), nb = b.norm();
  if (!(na > 0.0) || !(nb > 0.0)) return 180.0;
  const double c = std::max(-1.0, std::min(1.0, a.dot(b) / (na * nb)));
  return std::acos(c) * 180.0 / kPi;
}

std::string seconds(double t) {
  std::ostringstream out;
  out.precision(6);
  out << t;
  return out.str();
}

}  // namespace

FlightLog readFlightLog(const std::string& path) {
  if (ulog::isULogFile(path)) return readULogFlightLog(path);
  return fromTable(CsvTable::read(path));
}

FlightLog parseFlightLog(const std::string& csv_text, const std::string& source_name) {
  return fromTable(CsvTable::parse(csv_text, source_name));
}

std::string flightLogCsv(const FlightLog& log, const std::vector<double>& voltages, const std::string& comment) {
  const bool vi = !voltages.empty();
  require(!vi || voltages.size() == log.samples.size(), "voltages", voltages.size(),
          "needs one battery voltage per log sample");
  std::ostringstream out;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out << "# " << line << '\n';
  out << (vi ? "t,vx,vy,vz,voltage,current\n" : "t,vx,vy,vz,power\n");
  for (std::size_t i = 0; i < log.samples.size(); ++i) {
    const auto& s = log.samples[i];
    out << formatNumber(s.t) << ',' << formatNumber(s.velocity.x()) << ',' << formatNumber(s.velocity.y()) << ','
        << formatNumber(s.velocity.z()) << ',';
    if (vi)
      out << formatNumber(voltages[i]) << ',' << formatNumber(s.power / voltages[i]) << '\n';
    else
      out << formatNumber(s.power) << '\n';
  }
  return out.str();
}

std::vector<SteadySegment> extractSteadySegments(const FlightLog& log, const SteadySegmentOptions& o) {
  require(std::isfinite(o.min_duration) && o.min_duration > 0.0, "min_duration", o.min_duration, "must be positive");
  require(std::isfinite(o.trim) && o.trim >= 0.0, "trim", o.trim, "must be >= 0");
  require(std::isfinite(o.speed_tolerance) && o.speed_tolerance > 0.0, "speed_tolerance", o.speed_tolerance,
          "must be positive");
  require(std::isfinite(o.angle_tolerance_deg) && o.angle_tolerance_deg > 0.0 && o.angle_tolerance_deg < 90.0,
          "angle_tolerance_deg", o.angle_tolerance_deg, "must be in (0, 90)");
  require(std::isfinite(o.hover_speed) && o.hover_speed >= 0.0, "hover_speed", o.hover_speed, "must be >= 0");
  const auto& s = log.samples;
  const std::size_t n = s.size();
  std::vector<SteadySegment> segments;
  std::size_t i = 0;
  while (i < n) {
    const bool hover = s[i].velocity.norm() < o.hover_speed;
    Vec3 sum = s[i].velocity;
    double speed_sum = s[i].velocity.norm();
    std::size_t j = i;
    for (std::size_t k = i + 1; k < n; ++k) {
      const double speed = s[k].velocity.norm();
      bool accept;
      if (hover) {
        accept = speed < o.hover_speed;
      } else {
        const double count = static_cast<double>(k - i);
        const Vec3 mean = sum / count;
        accept = speed >= o.hover_speed && std::fabs(speed - speed_sum / count) <= o.speed_tolerance &&
                 angleDeg(s[k].velocity, mean) <= o.angle_tolerance_deg;
      }
      if (!accept) break;
      sum += s[k].velocity;
      speed_sum += speed;
      j = k;
    }
    const double span = s[j].t - s[i].t;
    if (span >= o.min_duration + 2.0 * o.trim && (!hover || o.include_hover)) {
      const double t0 = s[i].t + o.trim, t1 = s[j].t - o.trim;
      std::size_t a = i, b = j;
      while (a < j && s[a].t < t0) ++a;
      while (b > a && s[b].t > t1) --b;
      SteadySegment seg;
      seg.first = a;
      seg.last = b;
      Vec3 v = Vec3::Zero();
      double p = 0.0;
      for (std::size_t k = a; k <= b; ++k) {
        v += s[k].velocity;
        p += s[k].power;
      }
      const double count = static_cast<double>(b - a + 1);
      seg.flight.velocity = v / count;
      seg.flight.power = p / count;
      seg.flight.duration = s[b].t - s[a].t;
      seg.flight.label = "t=" + seconds(s[a].t) + "-" + seconds(s[b].t) + "s";
      segments.push_back(seg);
      i = j + 1;
    } else if (span >= o.min_duration + 2.0 * o.trim) {
      i = j + 1;  // a hover run we were asked to skip
    } else {
      ++i;
    }
  }
  return segments;
}

std::vector<SteadyFlight> extractSteadyFlights(const FlightLog& log, const SteadySegmentOptions& options) {
  const std::vector<SteadySegment> segments = extractSteadySegments(log, options);
  std::vector<SteadyFlight> flights;
  for (const auto& seg : segments)
    if (seg.flight.power > 0.0) flights.push_back(seg.flight);
  if (flights.empty()) {
    std::ostringstream out;
    out << log.source;
    if (!log.lines.empty()) out << ":" << log.lines.front() << "-" << log.lines.back();
    out << " (columns t, vx, vy, vz): no steady segment: nowhere do speed (within ±" << options.speed_tolerance
        << " m/s) and direction (within " << options.angle_tolerance_deg << "°) stay steady for "
        << options.min_duration << " s plus " << options.trim << " s trimmed at each end";
    throw InvalidInput(out.str());
  }
  return flights;
}

}  // namespace arena
