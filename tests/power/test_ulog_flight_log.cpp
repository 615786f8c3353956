// Power-model samples from PX4 ULog: the real log's battery_status and vehicle_local_position combined as
// docs/flight-logs.md says (checked against the readings decoded here and interpolated by hand), the frame
// conversion on a log built byte by byte, and the one-line errors for missing topics.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "arena/core/error.hpp"
#include "arena/format/csv.hpp"
#include "arena/format/ulog.hpp"
#include "arena/io/vehicle_profile_io.hpp"
#include "arena/power/flight_log.hpp"
#include "support/command.hpp"
#include "support/scratch.hpp"
#include "support/ulog_builder.hpp"

namespace {

using namespace arena;
using test::Builder;
using test::cat;
using test::le;

const std::string kSmall = std::string(ARENA_TEST_DATA_DIR) + "/ulog/sample_log_small.ulg";

struct Reading {
  double t;
  double a, b, c;
};

TEST(ULogFlightLog, PowerSummedOverInstancesOnTheClockOfInstanceZeroAndVelocityInterpolated) {
  // The raw readings, each instance on its own clock.
  std::map<int, std::vector<Reading>> battery;
  std::vector<Reading> velocity;
  ulog::readULog(kSmall, [&](const ulog::DataMessage& m) {
    const double t = static_cast<double>(m.timestamp) * 1e-6;
    if (m.topic->name == "battery_status")
      battery[m.topic->multi_id].push_back({t, m.number(*m.topic->column("voltage_v")),
                                            m.number(*m.topic->column("current_a")), 0});
    if (m.topic->name == "vehicle_local_position")
      velocity.push_back({t, m.number(*m.topic->column("vx")), m.number(*m.topic->column("vy")),
                          m.number(*m.topic->column("vz"))});
  });
  ASSERT_EQ(battery.size(), 2u);
  const auto lerp = [](const std::vector<Reading>& r, double t, int which) {
    for (std::size_t i = 0; i + 1 < r.size(); ++i)
      if (r[i].t <= t && t <= r[i + 1].t) {
        const double f = (t - r[i].t) / (r[i + 1].t - r[i].t);
        const double lo = which == 0 ? r[i].a * r[i].b : which == 1 ? r[i].a : which == 2 ? r[i].b : r[i].c;
        const double hi = which == 0 ? r[i + 1].a * r[i + 1].b
                                     : which == 1 ? r[i + 1].a : which == 2 ? r[i + 1].b : r[i + 1].c;
        return lo + f * (hi - lo);
      }
    return std::nan("");
  };
  const FlightLog log = readFlightLog(kSmall);  // the magic bytes, not the name, choose the reader
  // Instance 0 has 21 readings; its first (20.630667 s) comes before instance 1's first (20.630671 s): dropped.
  ASSERT_EQ(log.samples.size(), 20u);
  for (std::size_t k = 0; k < log.samples.size(); ++k) {
    const Reading& r0 = battery[0][k + 1];
    const FlightLogSample& s = log.samples[k];
    EXPECT_EQ(s.t, r0.t);
    const double expected_power = r0.a * r0.b + lerp(battery[1], r0.t, 0);
    EXPECT_NEAR(s.power, expected_power, 1e-9 * expected_power);
    // NED (vx north, vy east, vz down) -> x east, y north, z up.
    EXPECT_NEAR(s.velocity.x(), lerp(velocity, r0.t, 2), 1e-12);
    EXPECT_NEAR(s.velocity.y(), lerp(velocity, r0.t, 1), 1e-12);
    EXPECT_NEAR(s.velocity.z(), -lerp(velocity, r0.t, 3), 1e-12);
  }
  // The vehicle stands on the ground: ~88 W (23.3 V x 0.04-0.2 A + 49.7 V x 1.2-2.1 A), speed near 0.
  EXPECT_GT(log.samples.front().power, 50.0);
  EXPECT_LT(log.samples.front().power, 120.0);
  bool flagged = false;
  for (const auto& w : log.warnings) flagged = flagged || w.find("636 of 636 samples flagged") != std::string::npos;
  EXPECT_TRUE(flagged);
}

// A log with one battery and one local position topic, built by hand.
test::Bytes flightLog(bool with_battery, bool with_position) {
  Builder b;
  b.format("battery_status:uint64_t timestamp;float voltage_v;float current_a;bool connected;")
      .format("vehicle_local_position:uint64_t timestamp;float vx;float vy;float vz;");
  if (with_battery) b.subscribe(0, 1, "battery_status");
  if (with_position) b.subscribe(0, 2, "vehicle_local_position");
  for (int k = 0; k <= 40; ++k) {
    const std::uint64_t t = 1000000 + 250000 * static_cast<std::uint64_t>(k);  // 4 Hz
    if (with_position)
      for (int j = 0; j < 10; ++j)
        b.data(2, cat({le<std::uint64_t>(t + 25000 * static_cast<std::uint64_t>(j)), le(1.0f), le(2.0f), le(-3.0f)}));
    if (with_battery) b.data(1, cat({le<std::uint64_t>(t + 10000), le(25.0f), le(k == 5 ? -1.0f : 40.0f), test::Bytes{1}}));
  }
  return b.bytes();
}

TEST(ULogFlightLog, FrameUnitsAndUnmeasuredCurrent) {
  const std::string path = test::scratchPath("flight.ulg");
  test::writeBytes(path, flightLog(true, true));
  const FlightLog log = readULogFlightLog(path);
  // 41 readings; one with current_a = -1 (not measured) left out; the last after the last velocity: all within.
  ASSERT_EQ(log.samples.size(), 40u);
  EXPECT_EQ(log.samples.front().velocity.x(), 2.0);   // east = vy
  EXPECT_EQ(log.samples.front().velocity.y(), 1.0);   // north = vx
  EXPECT_EQ(log.samples.front().velocity.z(), 3.0);   // up = -vz
  EXPECT_EQ(log.samples.front().power, 1000.0);       // 25 V x 40 A
  EXPECT_DOUBLE_EQ(log.samples.front().t, 1.01);
  // Steady segments as for CSV logs: one 10 s run at sqrt(14) m/s.
  const std::vector<SteadyFlight> flights = extractSteadyFlights(log);
  ASSERT_EQ(flights.size(), 1u);
  EXPECT_NEAR(flights[0].speed(), std::sqrt(14.0), 1e-6);
  EXPECT_EQ(flights[0].power, 1000.0);
}

TEST(ULogFlightLog, MissingTopicsAreOneLineNamingThem) {
  const std::string path = test::scratchPath("no_position.ulg");
  for (int which = 0; which < 3; ++which) {
    test::writeBytes(path, flightLog(which == 1, which == 0));  // 0: no battery, 1: no position, 2: neither
    try {
      readULogFlightLog(path);
      ADD_FAILURE() << which;
    } catch (const InvalidInput& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.find('\n'), std::string::npos);
      EXPECT_EQ(what.find("no topic battery_status") != std::string::npos, which != 1) << what;
      EXPECT_EQ(what.find("no topic vehicle_local_position") != std::string::npos, which != 0) << what;
    }
  }
  // From the command line: exit 2, one line.
  const auto run = test::runArena("power extract " + std::string(ARENA_TEST_DATA_DIR) + "/ulog/sample_px4_events.ulg");
  EXPECT_EQ(run.code, 2);
  EXPECT_NE(run.out.find("no battery_status sample with a measured power"), std::string::npos) << run.out;
}

TEST(ULogFlightLog, ExtractOnTheRealLogFindsItsGroundSegmentAndWritesThePage) {
  const std::string page = test::scratchPath("extract.html");
  const auto run = test::runArena("power extract " + kSmall + " --min-duration 3 --trim 0.5 --html " + page);
  ASSERT_EQ(run.code, 0) << run.out;
  EXPECT_NE(run.out.find("20 samples, 1 steady segments (1 hover)"), std::string::npos) << run.out;
  std::ifstream in(page);
  const std::string html((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_NE(html.find("steady segment"), std::string::npos);
}

}  // namespace

// `arena power fit LOG.ulg --log` end to end: the synthetic flight protocol (42 directions, `arena power synth
// --log`) written once as the CSV log and once as a ULog (battery_status at 50 V, vehicle_local_position in NED,
// float32 as PX4 logs them); the two fits give the same vehicle to the float rounding of the log.
TEST(ULogFlightLog, FitFromALogGivesTheModelOfTheSameFlightsAsCsv) {
  const std::string csv = test::scratchPath("synth_log.csv");
  const std::string flights = test::scratchPath("synth_flights.csv");
  const auto synth = test::runArena("power synth --seed 3 -o " + flights + " --log " + csv);
  ASSERT_EQ(synth.code, 0) << synth.out;
  const CsvTable table = CsvTable::read(csv);
  ASSERT_GT(table.rowCount(), 1000u);
  Builder b;
  b.format("battery_status:uint64_t timestamp;float voltage_v;float current_a;")
      .format("vehicle_local_position:uint64_t timestamp;float vx;float vy;float vz;")
      .subscribe(0, 1, "battery_status")
      .subscribe(0, 2, "vehicle_local_position");
  for (std::size_t r = 0; r < table.rowCount(); ++r) {
    const auto t = static_cast<std::uint64_t>(std::llround(1e6 * table.number(r, "t"))) + 1000000;
    b.data(2, cat({le<std::uint64_t>(t), le(static_cast<float>(table.number(r, "vy"))),  // north
                   le(static_cast<float>(table.number(r, "vx"))),                         // east
                   le(static_cast<float>(-table.number(r, "vz")))}));                     // down
    b.data(1, cat({le<std::uint64_t>(t), le(static_cast<float>(table.number(r, "voltage"))),
                   le(static_cast<float>(table.number(r, "current")))}));
  }
  const std::string ulg = test::scratchPath("synth_log.ulg");
  test::writeBytes(ulg, b.bytes());
  const std::string from_csv = test::scratchPath("from_csv.yaml"), from_ulog = test::scratchPath("from_ulog.yaml");
  const auto a = test::runArena("power fit " + csv + " --log --mass 2.65 -o " + from_csv);
  ASSERT_EQ(a.code, 0) << a.out;
  const auto u = test::runArena("power fit " + ulg + " --log --mass 2.65 -o " + from_ulog);
  ASSERT_EQ(u.code, 0) << u.out;
  const VehicleProfile p = loadVehicleProfile(from_csv), q = loadVehicleProfile(from_ulog);
  const Vec3 directions[] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {1, 1, 1}};
  for (const Vec3& d : directions) {
    const double expected = p.power_model.power(d);
    EXPECT_GT(expected, 50.0);
    // float32 velocities and currents: about 1e-7 relative per reading, averaged over each segment.
    EXPECT_NEAR(q.power_model.power(d), expected, 1e-4 * expected) << d.transpose();
  }
}
