// Telemetry CSV (include/arena/io/telemetry_io.hpp): columns, units, and one-line errors naming file,
// line and column.
#include <gtest/gtest.h>

#include <string>

#include "arena/core/error.hpp"
#include "arena/io/telemetry_io.hpp"

using namespace arena;

namespace {

const std::string kHeader =
    "time_s,wind_speed_mps,wind_gust_mps,motor_saturation,link_rate_kbps,packet_loss,gps_satellites,hdop,"
    "battery_soc,battery_energy_J\n";

std::string errorOf(const std::string& text) {
  try {
    parseTelemetry(text, "t.csv");
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(TelemetryIo, ReadsEveryColumn) {
  const auto samples = parseTelemetry("# a comment\n" + kHeader +
                                          "0, 1.5, 3, 0.4, 2500, 0.01, 14, 0.8, 0.95, 3.2e6\n"
                                          "0.5, 2, 4, 0.5, 2400, 0.02, 13, 0.9, 0.94, 3.1e6\n",
                                      "t.csv");
  ASSERT_EQ(samples.size(), 2u);
  EXPECT_EQ(samples[1].time_s, 0.5);
  EXPECT_EQ(samples[0].wind_speed_mps, 1.5);
  EXPECT_EQ(samples[0].wind_gust_mps, 3.0);
  EXPECT_EQ(samples[0].motor_saturation, 0.4);
  EXPECT_EQ(samples[0].link_rate_kbps, 2500);
  EXPECT_EQ(samples[0].packet_loss, 0.01);
  EXPECT_EQ(samples[0].gps_satellites, 14);
  EXPECT_EQ(samples[0].hdop, 0.8);
  EXPECT_EQ(samples[0].battery_soc, 0.95);
  EXPECT_EQ(samples[0].battery_energy_J, 3.2e6);
  EXPECT_FALSE(samples[0].has_position);
}

TEST(TelemetryIo, OptionalPositionColumns) {
  const std::string header = kHeader.substr(0, kHeader.size() - 1) + ",x_m,y_m,z_m\n";
  const auto samples = parseTelemetry(header + "0,1,2,0.4,2500,0.01,14,0.8,0.95,3e6,1,2,3\n", "t.csv");
  ASSERT_TRUE(samples[0].has_position);
  EXPECT_EQ(samples[0].position.z(), 3.0);
  const std::string partial = kHeader.substr(0, kHeader.size() - 1) + ",x_m\n";
  const std::string e = errorOf(partial + "0,1,2,0.4,2500,0.01,14,0.8,0.95,3e6,1\n");
  EXPECT_NE(e.find("y_m"), std::string::npos) << e;
}

TEST(TelemetryIo, MissingColumnIsNamed) {
  const std::string e = errorOf("time_s,wind_speed_mps,wind_gust_mps,motor_saturation,link_rate_kbps,packet_loss,"
                                "gps_satellites,battery_soc,battery_energy_J\n0,1,2,0.4,2500,0.01,14,0.95,3e6\n");
  EXPECT_NE(e.find("t.csv:1"), std::string::npos) << e;
  EXPECT_NE(e.find("hdop"), std::string::npos) << e;
}

TEST(TelemetryIo, BadValuesNameLineAndColumn) {
  const std::string good = "0,1,2,0.4,2500,0.01,14,0.8,0.95,3e6\n";
  struct Case {
    std::string row, expect;
  };
  const Case cases[] = {
      {"1,nan,2,0.4,2500,0.01,14,0.8,0.95,3e6\n", "t.csv:3:2 (column \"wind_speed_mps\")"},
      {"1,-0.5,2,0.4,2500,0.01,14,0.8,0.95,3e6\n", "t.csv:3:2 (column \"wind_speed_mps\"): -0.5 is out of range"},
      {"1,1,2,0.4,2500,0.01,14,0.8,1.2,3e6\n", "t.csv:3:9 (column \"battery_soc\"): 1.2 is out of range"},
      {"1,1,2,1.01,2500,0.01,14,0.8,0.9,3e6\n", "t.csv:3:4 (column \"motor_saturation\")"},
      {"1,1,2,0.4,2500,0.01,14,inf,0.9,3e6\n", "t.csv:3:8 (column \"hdop\")"},
      {"0,1,2,0.4,2500,0.01,14,0.8,0.9,3e6\n", "t.csv:3:1 (column \"time_s\"): 0 is not after the previous timestamp 0"},
      {"-1,1,2,0.4,2500,0.01,14,0.8,0.9,3e6\n", "t.csv:3:1 (column \"time_s\")"},
      {"1,1,2,0.4,2500,0.01,14,0.8,0.9,-3\n", "t.csv:3:10 (column \"battery_energy_J\")"},
  };
  for (const auto& c : cases) {
    const std::string e = errorOf(kHeader + good + c.row);
    EXPECT_EQ(e.find(c.expect), 0u) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
  EXPECT_NE(errorOf(kHeader).find("no telemetry rows"), std::string::npos);
}
