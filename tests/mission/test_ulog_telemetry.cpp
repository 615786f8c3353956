// Mission risks from PX4 ULog: the real log's topics mapped as docs/flight-logs.md says (checked against the
// readings decoded here and held by hand), unmeasured risks held at their configured value and named, packet
// loss and ground-station heartbeats on a log built byte by byte, and arena risks / arena mission on a .ulg.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "arena/core/error.hpp"
#include "arena/format/ulog.hpp"
#include "arena/io/telemetry_io.hpp"
#include "arena/mission/risk_estimator.hpp"
#include "support/command.hpp"
#include "support/scratch.hpp"
#include "support/ulog_builder.hpp"

namespace {

using namespace arena;
using test::Builder;
using test::cat;
using test::le;

const std::string kLogs = std::string(ARENA_TEST_DATA_DIR) + "/ulog/";
const std::string kSmall = kLogs + "sample_log_small.ulg";
const std::string kEvents = kLogs + "sample_px4_events.ulg";

struct Series {
  std::vector<std::uint64_t> t;
  std::vector<std::vector<double>> v;
  // The reading in force at t: the last at or before, the first before the first.
  const std::vector<double>& at(std::uint64_t time) const {
    std::size_t i = 0;
    while (i + 1 < t.size() && t[i + 1] <= time) ++i;
    return v[i];
  }
};

TEST(ULogTelemetry, RealLogFactorsAreTheReadingsInForce) {
  std::map<std::string, Series> s;
  const std::map<std::string, std::vector<std::string>> fields = {
      {"vehicle_gps_position/0", {"satellites_used", "eph", "fix_type"}},
      {"estimator_status/0", {"pos_horiz_accuracy"}},
      {"battery_status/0", {"remaining"}},
      {"battery_status/1", {"remaining"}},
      {"wind_estimate/0", {"windspeed_north", "windspeed_east"}}};
  std::uint64_t first = UINT64_MAX;
  ulog::readULog(kSmall, [&](const ulog::DataMessage& m) {
    const std::string key = m.topic->name + "/" + std::to_string(m.topic->multi_id);
    const auto f = fields.find(key);
    const bool used = f != fields.end() || m.topic->name == "telemetry_status" || m.topic->name == "wind_estimate";
    if (used) first = std::min(first, m.timestamp);
    if (f == fields.end()) return;
    std::vector<double> row;
    for (const auto& name : f->second) row.push_back(m.number(*m.topic->column(name)));
    s[key].t.push_back(m.timestamp);
    s[key].v.push_back(row);
  });
  std::vector<std::string> notes;
  const std::vector<TelemetrySample> samples = readTelemetry(kSmall, &notes);
  ASSERT_GT(samples.size(), 10u);
  EXPECT_EQ(samples[1].time_s, 0.5);
  for (const auto& x : samples) {
    EXPECT_TRUE(x.has_wind && x.has_communication && x.has_localization && x.has_battery);
    const std::uint64_t t = first + static_cast<std::uint64_t>(std::llround(x.time_s * 1e6));
    const auto& gps = s["vehicle_gps_position/0"].at(t);
    EXPECT_EQ(x.gps_satellites, gps[2] >= 3 ? gps[0] : 0.0) << x.time_s;
    EXPECT_EQ(x.hdop, std::max(gps[1], s["estimator_status/0"].at(t)[0])) << x.time_s;
    EXPECT_EQ(x.battery_soc, std::min(s["battery_status/0"].at(t)[0], s["battery_status/1"].at(t)[0]));
    const auto& wind = s["wind_estimate/0"].at(t);
    EXPECT_EQ(x.wind_speed_mps, std::hypot(wind[0], wind[1]));
    // Instance 1 of telemetry_status hears QGroundControl (system 255, MAV_TYPE_GCS) every second.
    EXPECT_EQ(x.packet_loss, 0.0) << x.time_s;
  }
  // 74 % left on the first pack (its capacity 30000 mAh at 23.3 V), 100 % on the second.
  EXPECT_NEAR(samples.front().battery_soc, 0.74, 0.01);
  EXPECT_GT(samples.front().battery_energy_J, 0.74 * 30000 * 3.6 * 23.3 * 0.99);
  EXPECT_NE(std::find_if(notes.begin(), notes.end(),
                         [](const std::string& n) { return n.find("wind_estimate: 2 instances") != std::string::npos; }),
            notes.end());
}

TEST(ULogTelemetry, AnAbsentTopicHoldsItsRiskAtTheUnmeasuredValueAndIsNamed) {
  std::vector<std::string> notes;
  const std::vector<TelemetrySample> samples = readTelemetry(kEvents, &notes);
  ASSERT_FALSE(samples.empty());
  EXPECT_FALSE(samples.front().has_wind);
  EXPECT_TRUE(samples.front().has_localization);
  EXPECT_FALSE(samples.front().has_battery_energy);  // SITL: no capacity
  bool named = false;
  for (const auto& n : notes) named = named || n.find("no wind or wind_estimate data: the wind risk is not measured") != std::string::npos;
  EXPECT_TRUE(named);
  RiskEstimatorSettings settings;
  EXPECT_EQ(estimateRisks(samples.front(), settings).wind, 0.5);
  setUnmeasuredRisk(settings, "wind=0.8");
  EXPECT_EQ(estimateRisks(samples.front(), settings).wind, 0.8);
  EXPECT_THROW(setUnmeasuredRisk(settings, "wind=1.5"), InvalidInput);
  EXPECT_THROW(setUnmeasuredRisk(settings, "gusts=0.5"), InvalidInput);
  // With an energy still needed but no energy left known, BR is the state of charge's alone.
  TelemetrySample x = samples.front();
  EXPECT_EQ(estimateRisks(x, settings, 1e9).battery, estimateRisks(x, settings).battery);

  const auto run = test::runArena("risks " + kEvents + " --unmeasured-risk wind=0.8");
  ASSERT_EQ(run.code, 0) << run.out;
  EXPECT_NE(run.out.find("\n0,0.8000,"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("the wind risk is not measured"), std::string::npos);
}

TEST(ULogTelemetry, PacketLossAndHeartbeatsOnABuiltLog) {
  Builder b;
  b.format("telemetry_status:uint64_t timestamp;float rx_message_lost_rate;bool heartbeat_type_gcs;")
      .subscribe(0, 1, "telemetry_status")
      .subscribe(1, 2, "telemetry_status");
  for (int k = 0; k < 10; ++k) {
    const std::uint64_t t = 5000000 + 1000000 * static_cast<std::uint64_t>(k);
    // Instance 0: 10 % lost, then its ground station gone; instance 1: 30 % lost throughout.
    b.data(1, cat({le(t), le(0.1f), test::Bytes{static_cast<unsigned char>(k < 5 ? 1 : 0)}}));
    b.data(2, cat({le(t + 1), le(0.3f), test::Bytes{1}}));
  }
  const std::string path = test::scratchPath("link.ulg");
  test::writeBytes(path, b.bytes());
  std::vector<std::string> notes;
  const std::vector<TelemetrySample> samples = readULogTelemetry(path, notes, 1.0);
  ASSERT_EQ(samples.size(), 10u);
  EXPECT_FALSE(samples.front().has_wind || samples.front().has_battery || samples.front().has_localization);
  EXPECT_TRUE(samples.front().has_communication);
  EXPECT_NEAR(samples[2].packet_loss, 0.1, 1e-7);  // the better link
  EXPECT_NEAR(samples[7].packet_loss, 0.3, 1e-7);  // instance 0 lost its ground station
  EXPECT_EQ(notes.size(), 4u);  // wind, localization, battery unmeasured; motor saturation and link rate
  // A log with none of the topics: one line.
  Builder none;
  none.format("cpuload:uint64_t timestamp;float load;").subscribe(0, 1, "cpuload").data(1, cat({le<std::uint64_t>(1), le(0.5f)}));
  test::writeBytes(path, none.bytes());
  const auto run = test::runArena("risks " + path);
  EXPECT_EQ(run.code, 2);
  EXPECT_NE(run.out.find("no risk can be measured from this log"), std::string::npos) << run.out;
}

TEST(ULogTelemetry, RisksPageAndMissionFromTheRealLog) {
  const std::string page = test::scratchPath("risks.html");
  const auto risks = test::runArena("risks " + kSmall + " --html " + page);
  ASSERT_EQ(risks.code, 0) << risks.out;
  std::ifstream in(page);
  const std::string html((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_NE(html.find("localization"), std::string::npos);

  const std::string out = test::scratchPath("mission_ulog");
  const auto run = test::runArena("mission " + std::string(ARENA_SOURCE_DIR) + "/examples/powerline.yaml --telemetry " +
                                  kSmall + " --generations 200 --replan-generations 100 --replan-period 0 "
                                  "--no-report -q --out " + out);
  ASSERT_EQ(run.code, 0) << run.out;
  std::ifstream m(out + "/mission.json");
  const nlohmann::json mission = nlohmann::json::parse(m);
  // The first plan's risks are those of the log's first sample (LR from eph 3.26 m, CR 0, BR from 74 %).
  const auto& r = mission["replans"][0]["risks"];
  EXPECT_EQ(r["wind"].get<double>(), 0.0);
  EXPECT_EQ(r["communication"].get<double>(), 0.0);
  EXPECT_GT(r["localization"].get<double>(), 0.5);
}

}  // namespace
