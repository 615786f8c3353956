// Telemetry for the mission risks from a PX4 ULog (include/arena/io/telemetry_io.hpp, docs/flight-logs.md).
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "arena/core/error.hpp"
#include "arena/format/ulog.hpp"
#include "arena/io/telemetry_io.hpp"

namespace arena {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kHeartbeats = 8;            // heartbeats[i] of telemetry_status (PX4 1.11: 4)
constexpr std::uint64_t kHeartbeatTimeout = 3000000;  // µs without a ground station's heartbeat: link lost
constexpr double kMaxSamples = 2e5;  // 28 h at 0.5 s: a corrupt timestamp is refused, not a gigabyte of samples

// The readings of one topic instance: its timestamps and the wanted fields of each message (NaN: no such field).
struct Readings {
  std::vector<std::uint64_t> t;
  std::vector<std::vector<double>> rows;
};

struct Wanted {
  std::vector<std::string> fields;
  std::map<int, Readings> instances;  // multi_id -> readings
  const std::vector<ulog::Column>* layout = nullptr;
  std::vector<const ulog::Column*> columns;
};

// The last reading at or before t (the first before the first), walked forward with the clock.
class Held {
 public:
  explicit Held(const Readings* r) : r_(r) {}
  const std::vector<double>& at(std::uint64_t t) {
    while (i_ + 1 < r_->t.size() && r_->t[i_ + 1] <= t) ++i_;
    return r_->rows[i_];
  }
  std::size_t index() const { return i_; }

 private:
  const Readings* r_;
  std::size_t i_ = 0;
};

std::vector<std::string> heartbeatFields() {
  std::vector<std::string> f;
  for (int i = 0; i < kHeartbeats; ++i) {
    f.push_back("heartbeats[" + std::to_string(i) + "].type");
    f.push_back("heartbeats[" + std::to_string(i) + "].timestamp");
  }
  return f;
}

/// The topics read and their fields, in the column order the steps below index.
std::map<std::string, Wanted> wantedTopics() {
  std::map<std::string, Wanted> wanted;
  for (const char* wind : {"wind", "wind_estimate"})
    wanted[wind].fields = {"windspeed_north", "windspeed_east", "variance_north", "variance_east"};
  for (const char* gps : {"vehicle_gps_position", "sensor_gps"})
    wanted[gps].fields = {"satellites_used", "fix_type", "eph", "epv"};
  wanted["estimator_status"].fields = {"pos_horiz_accuracy"};
  wanted["battery_status"].fields = {"remaining", "voltage_v", "capacity", "connected"};
  std::vector<std::string> link = {"rx_message_lost_rate", "rx_message_count", "rx_message_lost_count",
                                   "heartbeat_type_gcs"};
  for (const auto& f : heartbeatFields()) link.push_back(f);
  wanted["telemetry_status"].fields = link;
  return wanted;
}

/// Reads the log's messages of the wanted topics into their readings, per instance, in time order (a message
/// older than the last one of its instance is dropped: the later reading holds).
ulog::ULog readWantedTopics(const std::string& path, std::map<std::string, Wanted>& wanted) {
  return ulog::readULog(path, [&](const ulog::DataMessage& m) {
    const auto it = wanted.find(m.topic->name);
    if (it == wanted.end()) return;
    Wanted& w = it->second;
    if (w.layout != m.topic->layout.get()) {
      w.layout = m.topic->layout.get();
      w.columns.clear();
      for (const auto& f : w.fields) w.columns.push_back(m.topic->column(f));
    }
    Readings& r = w.instances[m.topic->multi_id];
    if (!r.t.empty() && m.timestamp < r.t.back()) return;  // out of order: the later reading holds
    std::vector<double> row(w.columns.size(), kNaN);
    for (std::size_t k = 0; k < w.columns.size(); ++k)
      if (w.columns[k] != nullptr) row[k] = m.number(*w.columns[k]);
    r.t.push_back(m.timestamp);
    r.rows.push_back(std::move(row));
  });
}

/// The topic of a risk: the first of `names` with data; a duplicated topic (several instances) is named, and a
/// risk without data is noted (null).
const Wanted* riskTopic(const std::map<std::string, Wanted>& wanted, std::initializer_list<const char*> names,
                        const char* risk, const std::string& path, std::vector<std::string>& notes) {
  for (const char* name : names) {
    const Wanted& w = wanted.at(name);
    if (w.instances.empty()) continue;
    if (w.instances.size() > 1 && std::string(name) != "battery_status" && std::string(name) != "telemetry_status")
      notes.push_back(path + ": " + name + ": " + std::to_string(w.instances.size()) + " instances, instance " +
                      std::to_string(w.instances.begin()->first) + " used for the " + risk + " risk");
    return &w;
  }
  std::string list;
  for (const char* name : names) list += (list.empty() ? "" : " or ") + std::string(name);
  notes.push_back(path + ": no " + list + " data: the " + risk + " risk is not measured (held at its unmeasured value)");
  return nullptr;
}

/// The topics each risk is measured from (null: not measured).
struct RiskTopics {
  const Wanted* wind;
  const Wanted* gps;
  const Wanted* estimator;
  const Wanted* telemetry;
  const Wanted* battery;
};

RiskTopics riskTopics(const std::map<std::string, Wanted>& wanted, const std::string& path,
                      std::vector<std::string>& notes) {
  RiskTopics t;
  t.wind = riskTopic(wanted, {"wind", "wind_estimate"}, "wind", path, notes);
  t.gps = riskTopic(wanted, {"vehicle_gps_position", "sensor_gps"}, "localization", path, notes);
  t.estimator = wanted.at("estimator_status").instances.empty() ? nullptr : &wanted.at("estimator_status");
  t.telemetry = riskTopic(wanted, {"telemetry_status"}, "communication", path, notes);
  t.battery = riskTopic(wanted, {"battery_status"}, "battery", path, notes);
  if (!t.wind && !t.gps && !t.telemetry && !t.battery)
    throw InvalidInput(path + ": none of wind/wind_estimate, vehicle_gps_position/sensor_gps, telemetry_status, "
                              "battery_status holds data: no risk can be measured from this log");
  notes.push_back(path + ": motor saturation and link rate are not in the log's topics: held at 0 and unlimited "
                         "(the wind risk from the wind alone, the communication risk from packet loss and heartbeats)");
  return t;
}

/// Whether every battery instance knows its capacity (the energy left), noting when not and when there are several.
bool batteryEnergyKnown(const Wanted* battery, const std::string& path, std::vector<std::string>& notes) {
  if (battery && battery->instances.size() > 1)
    notes.push_back(path + ": battery_status: " + std::to_string(battery->instances.size()) +
                    " instances: the lowest remaining and the summed energy left");
  bool energy_known = battery != nullptr;
  if (battery)
    for (const auto& [id, r] : battery->instances)
      energy_known = energy_known && r.rows.back()[2] > 0.0 && std::isfinite(r.rows.back()[2]);
  if (battery && !energy_known)
    notes.push_back(path + ": battery_status: no capacity: the energy left is unknown, the battery risk comes from "
                           "the state of charge alone");
  return energy_known;
}

using HeldReadings = std::vector<std::pair<Held, const Readings*>>;

HeldReadings held(const Wanted* w) {
  HeldReadings out;
  if (w)
    for (const auto& [id, r] : w->instances) out.emplace_back(Held(&r), &r);
  return out;
}

/// Wind speed from the north and east components; the gust two standard deviations above it.
void sampleWind(const std::vector<double>& r, TelemetrySample& s) {
  const double speed = std::hypot(r[0], r[1]);
  const double sigma = std::sqrt(std::max(0.0, r[2]) + std::max(0.0, r[3]));
  s.wind_speed_mps = std::isfinite(speed) ? speed : 0.0;
  s.wind_gust_mps = s.wind_speed_mps + (std::isfinite(sigma) ? 2.0 * sigma : 0.0);
}

/// Satellites of a 3D fix; the horizontal position error in m, the scale of the hdop mapping (HDOP x 1 m): the
/// receiver's eph and, where present, the estimator's pos_horiz_accuracy, whichever is worse.
void sampleLocalization(const std::vector<double>& r, HeldReadings& estimator, std::uint64_t t, TelemetrySample& s) {
  const bool fix3d = !(r[1] < 3.0);
  s.gps_satellites = fix3d && std::isfinite(r[0]) && r[0] >= 0 ? r[0] : 0.0;
  double error = std::isfinite(r[2]) && r[2] >= 0.0 ? r[2] : 0.0;
  if (!estimator.empty()) {
    const double e = estimator[0].first.at(t)[0];
    if (std::isfinite(e)) error = std::max(error, e);
  }
  s.hdop = error;
}

/// The best link's packet loss: the lost rate, else the lost share of the messages since the last reading; a
/// link without a ground station's heartbeat loses everything.
double packetLoss(HeldReadings& links, std::uint64_t t) {
  double best = 1.0;
  for (auto& [held, readings] : links) {
    const auto& r = held.at(t);
    double loss = 0.0;
    if (std::isfinite(r[0])) {
      loss = r[0];
    } else if (std::isfinite(r[1]) && std::isfinite(r[2]) && held.index() > 0) {
      const auto& before = readings->rows[held.index() - 1];
      const double received = r[1] - before[1], lost = r[2] - before[2];
      if (received >= 0 && lost >= 0 && received + lost > 0) loss = lost / (received + lost);
    }
    // A ground station's heartbeat: heartbeat_type_gcs, or a GCS (MAV_TYPE 6) among heartbeats[] heard lately.
    bool gcs = true;
    if (std::isfinite(r[3])) {
      gcs = r[3] != 0.0;
    } else if (std::isfinite(r[4])) {
      gcs = false;
      for (int i = 0; i < kHeartbeats; ++i) {
        const double type = r[4 + 2 * i], heard = r[5 + 2 * i];
        if (type == 6.0 && heard > 0.0 && static_cast<double>(t) - heard < static_cast<double>(kHeartbeatTimeout))
          gcs = true;
      }
    }
    if (!gcs) loss = 1.0;
    best = std::min(best, std::clamp(std::isfinite(loss) ? loss : 1.0, 0.0, 1.0));
  }
  return best;
}

/// The lowest state of charge over the batteries and, when known, the summed energy left (remaining x capacity
/// (mAh) x voltage).
void sampleBattery(HeldReadings& batteries, std::uint64_t t, bool energy_known, TelemetrySample& s) {
  double soc = 1.0, energy = 0.0;
  for (auto& [held, readings] : batteries) {
    const auto& r = held.at(t);
    const double remaining = std::isfinite(r[0]) ? std::clamp(r[0], 0.0, 1.0) : 1.0;
    soc = std::min(soc, remaining);
    if (energy_known && std::isfinite(r[1]) && r[1] > 0.0) energy += remaining * r[2] * 3.6 * r[1];
  }
  s.battery_soc = soc;
  s.battery_energy_J = energy;
}

}  // namespace

std::vector<TelemetrySample> readULogTelemetry(const std::string& path, std::vector<std::string>& notes,
                                               double period_s) {
  require(std::isfinite(period_s) && period_s > 0.0, "telemetry period", period_s, "must be positive (s)");
  std::map<std::string, Wanted> wanted = wantedTopics();
  const ulog::ULog log = readWantedTopics(path, wanted);
  if (log.damage) notes.push_back(log.damageWarning());
  const RiskTopics topics = riskTopics(wanted, path, notes);

  // The clock: from the first to the last reading of the topics used.
  std::uint64_t t0 = std::numeric_limits<std::uint64_t>::max(), t1 = 0;
  for (const Wanted* w : {topics.wind, topics.gps, topics.estimator, topics.telemetry, topics.battery})
    if (w)
      for (const auto& [id, r] : w->instances) {
        t0 = std::min(t0, r.t.front());
        t1 = std::max(t1, r.t.back());
      }
  const double span = static_cast<double>(t1 - t0) * 1e-6;
  if (span / period_s > kMaxSamples)
    throw InvalidInput(path + ": the telemetry topics span " + describe(span) + " s, beyond " +
                       describe(kMaxSamples) + " samples of " + describe(period_s) + " s");
  const bool energy_known = batteryEnergyKnown(topics.battery, path, notes);

  HeldReadings wind_held = held(topics.wind), gps_held = held(topics.gps), est_held = held(topics.estimator),
               link_held = held(topics.telemetry), battery_held = held(topics.battery);
  for (auto* h : {&wind_held, &gps_held, &est_held})
    if (h->size() > 1) h->erase(h->begin() + 1, h->end());

  std::vector<TelemetrySample> samples;
  const std::size_t count = static_cast<std::size_t>(std::floor(span / period_s)) + 1;
  samples.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    const std::uint64_t t = t0 + static_cast<std::uint64_t>(std::llround(static_cast<double>(k) * period_s * 1e6));
    TelemetrySample s;
    s.time_s = static_cast<double>(t - t0) * 1e-6;
    s.link_rate_kbps = 1e12;  // not measured: the factor stays at 0 risk
    s.motor_saturation = 0.0;
    s.has_wind = topics.wind != nullptr;
    if (topics.wind) sampleWind(wind_held[0].first.at(t), s);
    s.has_localization = topics.gps != nullptr;
    if (topics.gps) sampleLocalization(gps_held[0].first.at(t), est_held, t, s);
    s.has_communication = topics.telemetry != nullptr;
    if (topics.telemetry) s.packet_loss = packetLoss(link_held, t);
    s.has_battery = topics.battery != nullptr;
    s.has_battery_energy = energy_known;
    if (topics.battery) sampleBattery(battery_held, t, energy_known, s);
    samples.push_back(s);
  }
  return samples;
}

}  // namespace arena
