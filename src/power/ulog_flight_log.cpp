// The power model's samples from a PX4 ULog: battery_status and vehicle_local_position on one clock
// (include/arena/power/flight_log.hpp, docs/flight-logs.md).
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "arena/core/error.hpp"
#include "arena/format/ulog.hpp"
#include "arena/power/flight_log.hpp"

namespace arena {
namespace {

// One series of (t, value...) samples, t in s, increasing.
struct Series {
  std::vector<double> t;
  std::vector<Vec3> value;
  void add(double time, const Vec3& v) {
    if (!t.empty() && !(time > t.back())) return;  // a repeated or earlier timestamp: the first one is kept
    t.push_back(time);
    value.push_back(v);
  }
  // Linear interpolation at `time`; false outside the series or across a gap longer than kMaxULogGap.
  bool at(double time, Vec3& out) const {
    if (t.empty() || time < t.front() || time > t.back()) return false;
    const auto hi = std::lower_bound(t.begin(), t.end(), time);
    const std::size_t j = static_cast<std::size_t>(hi - t.begin());
    if (t[j] == time) {
      out = value[j];
      return true;
    }
    const std::size_t i = j - 1;
    if (t[j] - t[i] > kMaxULogGap) return false;
    const double f = (time - t[i]) / (t[j] - t[i]);
    out = value[i] + f * (value[j] - value[i]);
    return true;
  }
};

}  // namespace

FlightLog readULogFlightLog(const std::string& path) {
  std::map<int, Series> battery;  // multi_id -> (power, 0, 0)
  Series velocity;                // ENU
  std::size_t invalid_velocity = 0, velocity_count = 0, invalid_battery = 0;
  const ulog::Column *voltage = nullptr, *current = nullptr, *power = nullptr, *connected = nullptr;
  const ulog::Column *vx = nullptr, *vy = nullptr, *vz = nullptr, *xy_valid = nullptr, *z_valid = nullptr;
  // The columns of the format last seen (a layout is shared by every instance of a topic).
  const std::vector<ulog::Column>* battery_layout = nullptr;
  const std::vector<ulog::Column>* position_layout = nullptr;
  const auto visitor = [&](const ulog::DataMessage& m) {
    const ulog::Topic& topic = *m.topic;
    const double t = static_cast<double>(m.timestamp) * 1e-6;
    if (topic.name == "battery_status") {
      if (battery_layout != topic.layout.get()) {
        battery_layout = topic.layout.get();
        voltage = topic.column("voltage_v");
        current = topic.column("current_a");
        power = topic.column("power");
        connected = topic.column("connected");
      }
      double p = -1.0;
      if (power != nullptr) p = m.number(*power);
      else if (voltage != nullptr && current != nullptr) {
        // PX4 writes current_a = -1 when the current is not measured.
        const double v = m.number(*voltage), i = m.number(*current);
        if (v > 0.0 && i >= 0.0) p = v * i;
      }
      if ((connected != nullptr && m.number(*connected) == 0.0) || !(p >= 0.0) || !(p <= kMaxFlightPower)) {
        ++invalid_battery;
        return;
      }
      battery[topic.multi_id].add(t, Vec3(p, 0.0, 0.0));
    } else if (topic.name == "vehicle_local_position") {
      if (position_layout != topic.layout.get()) {
        position_layout = topic.layout.get();
        vx = topic.column("vx");
        vy = topic.column("vy");
        vz = topic.column("vz");
        xy_valid = topic.column("v_xy_valid");
        z_valid = topic.column("v_z_valid");
      }
      if (vx == nullptr || vy == nullptr || vz == nullptr || topic.multi_id != 0) return;
      ++velocity_count;
      if ((xy_valid != nullptr && m.number(*xy_valid) == 0.0) || (z_valid != nullptr && m.number(*z_valid) == 0.0))
        ++invalid_velocity;
      // NED -> x east, y north, z up.
      const Vec3 v(m.number(*vy), m.number(*vx), -m.number(*vz));
      if (v.allFinite() && v.cwiseAbs().maxCoeff() <= kMaxFlightSpeed) velocity.add(t, v);
    }
  };
  const ulog::ULog log = ulog::readULog(path, visitor);

  std::vector<std::string> missing;
  if (log.instances("battery_status").empty()) missing.push_back("no topic battery_status (electrical power)");
  else if (battery.empty())
    missing.push_back("no battery_status sample with a measured power (voltage_v > 0 and current_a >= 0, or power; "
                      "connected)");
  if (log.instances("vehicle_local_position").empty()) missing.push_back("no topic vehicle_local_position (velocity)");
  else if (velocity.t.empty()) missing.push_back("no vehicle_local_position sample with finite vx, vy, vz");
  if (!missing.empty()) {
    std::string text;
    for (const auto& m : missing) text += (text.empty() ? "" : "; ") + m;
    throw InvalidInput(path + ": " + text + ": the power model's samples need both");
  }

  FlightLog out;
  out.source = path;
  if (log.damage) out.warnings.push_back(log.damageWarning());
  // The clock: the battery instance with the most samples (power is the slower, filtered reading; velocity,
  // at ~100 Hz, is interpolated onto it with little error).
  int reference = battery.begin()->first;
  for (const auto& [id, s] : battery)
    if (s.t.size() > battery.at(reference).t.size()) reference = id;
  std::size_t dropped = 0;
  for (double t : battery.at(reference).t) {
    FlightLogSample s;
    s.t = t;
    Vec3 v = Vec3::Zero();
    bool ok = velocity.at(t, v);
    s.velocity = v;
    for (const auto& [id, series] : battery) {
      Vec3 p = Vec3::Zero();
      if (!series.at(t, p)) ok = false;
      s.power += p.x();
    }
    if (!ok) {
      ++dropped;
      continue;
    }
    out.samples.push_back(s);
  }
  if (battery.size() > 1)
    out.warnings.push_back(path + ": battery_status: " + std::to_string(battery.size()) +
                           " instances, their powers summed on the clock of instance " + std::to_string(reference));
  if (invalid_battery > 0)
    out.warnings.push_back(path + ": battery_status: " + std::to_string(invalid_battery) +
                           " samples without a measured power (disconnected, current_a < 0 or voltage_v <= 0) left out");
  if (invalid_velocity > 0)
    out.warnings.push_back(path + ": vehicle_local_position: " + std::to_string(invalid_velocity) + " of " +
                           std::to_string(velocity_count) +
                           " samples flagged v_xy_valid or v_z_valid = 0 (the estimator's velocity not valid), used as logged");
  if (dropped > 0)
    out.warnings.push_back(path + ": " + std::to_string(dropped) +
                           " battery samples outside the other series' span or across a gap over " +
                           describe(kMaxULogGap) + " s left out");
  if (out.samples.empty())
    throw InvalidInput(path + ": battery_status and vehicle_local_position do not overlap in time: no sample");
  return out;
}

}  // namespace arena
