// Flight tables and flight logs: reading, the bad inputs a user hands it (each named by file, line and
// column), and the extraction of steady segments from a log.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "arena/core/error.hpp"
#include "arena/power/flight_log.hpp"
#include "arena/power/steady_flight.hpp"
#include "arena/power/synthetic_flights.hpp"

namespace arena {
namespace {

template <typename F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

std::string tableError(const std::string& csv) {
  return errorOf([&] { parseFlightTable(csv, "flights.csv"); });
}
std::string logError(const std::string& csv) {
  return errorOf([&] { parseFlightLog(csv, "log.csv"); });
}

TEST(FlightTable, ReadsVelocityOrDirectionWithSpeedAndIgnoresUnknownColumns) {
  const auto flights = parseFlightTable(
      "power,vz,vy,vx,pilot,duration,label\n"
      "3102,0,0,2,anna,14,+x\n"
      "3475,2,0,0,anna,0,climb\n",
      "flights.csv");
  ASSERT_EQ(flights.size(), 2u);
  EXPECT_EQ(flights[0].velocity, Vec3(2, 0, 0));
  EXPECT_EQ(flights[0].power, 3102.0);
  EXPECT_EQ(flights[0].duration, 14.0);
  EXPECT_EQ(flights[1].label, "climb");
  const auto scaled = parseFlightTable("vx,vy,vz,speed,power\n0,0.6,0.8,2,100\n", "f.csv");
  EXPECT_NEAR(scaled[0].velocity.y(), 1.2, 1e-15);
  EXPECT_NEAR(scaled[0].speed(), 2.0, 1e-15);
}

TEST(FlightTable, WrittenTableReadsBackBitExactly) {
  SyntheticProtocol p;
  p.seed = 3;
  auto flights = synthesizeSteadyFlights(RotaryWingModel{}, p);
  flights[0].label = "has, comma and \"quotes\"";
  flights[1].label = "#looks like a comment";
  const auto back = parseFlightTable(flightTableCsv(flights, "two\nline comment"), "f.csv");
  ASSERT_EQ(back.size(), flights.size());
  for (std::size_t i = 0; i < flights.size(); ++i) {
    EXPECT_EQ(back[i].velocity, flights[i].velocity);
    EXPECT_EQ(back[i].power, flights[i].power);
    EXPECT_EQ(back[i].duration, flights[i].duration);
    EXPECT_EQ(back[i].label, flights[i].label);
  }
}

TEST(FlightTable, BadInputNamesFileLineAndColumn) {
  EXPECT_EQ(tableError(""), "flights.csv: empty file, expected a CSV header row");
  EXPECT_EQ(tableError("vx,vy,vz,power\n"), "flights.csv: no flights (the file has only a header)");
  EXPECT_EQ(tableError("vx,vy,power\n1,2,3\n"), "flights.csv:1: missing column(s) \"vz\" (the header has: vx, vy, power)");
  EXPECT_EQ(tableError("vx,vy,vz,power\n2,0,0,100\n2,0,0\n"),
            "flights.csv:3: 3 cells, but the header (line 1) has 4 columns");
  EXPECT_EQ(tableError("vx,vy,vz,power\n2,0,0,100\n0,2,0,lots\n"),
            "flights.csv:3:4 (column \"power\"): \"lots\" is not a number");
  EXPECT_EQ(tableError("vx,vy,vz,power\n2,0,0,100\n0,NaN,0,100\n"),
            "flights.csv:3:2 (column \"vy\"): \"NaN\" is not a finite number");
  EXPECT_EQ(tableError("vx,vy,vz,power\n2,0,0,-100\n"),
            "flights.csv:2:4 (column \"power\"): -100 W: a steady electrical power must be positive and at most 100000000 W");
  EXPECT_EQ(tableError("vx,vy,vz,power\n2,0,0,0\n"),
            "flights.csv:2:4 (column \"power\"): 0 W: a steady electrical power must be positive and at most 100000000 W");
  // Finite but beyond any flight: the validation's statistics came out inf and NaN, exit 0.
  EXPECT_EQ(tableError("vx,vy,vz,power\n2,0,0,1e308\n"),
            "flights.csv:2:4 (column \"power\"): 1e308 W: a steady electrical power must be positive and at most 100000000 W");
  EXPECT_EQ(tableError("vx,vy,vz,power\n2,0,1e308,100\n"),
            "flights.csv:2:3 (column \"vz\"): 1e308 m/s: beyond 1000 m/s, no flight");
  EXPECT_EQ(tableError("vx,vy,vz,power,duration\n2,0,0,1,-3\n"),
            "flights.csv:2:5 (column \"duration\"): -3 s: a duration cannot be negative (0 means unknown)");
  EXPECT_EQ(tableError("vx,vy,vz,speed,power\n0,0,0,2,1\n"),
            "flights.csv:2: speed 2 m/s with a zero direction (vx, vy, vz)");
  EXPECT_NE(errorOf([] { readFlightTable("/nonexistent/flights.csv"); }).find("/nonexistent/flights.csv: cannot open"),
            std::string::npos);
}

TEST(FlightLog, ReadsPowerOrVoltageTimesCurrent) {
  const FlightLog a = parseFlightLog("t,vx,vy,vz,power,gps_sats\n0,0,0,0,150,12\n0.1,0.2,0,0,155.5,12\n", "a.csv");
  ASSERT_EQ(a.samples.size(), 2u);
  EXPECT_EQ(a.samples[1].power, 155.5);
  EXPECT_EQ(a.lines[1], 3u);
  const FlightLog b = parseFlightLog("current,voltage,t,vx,vy,vz\n6.5,24,0,0,0,0\n", "b.csv");
  EXPECT_EQ(b.samples[0].power, 6.5 * 24);
  // With both, power wins.
  const FlightLog c = parseFlightLog("t,vx,vy,vz,power,voltage,current\n0,0,0,0,7,1,1\n", "c.csv");
  EXPECT_EQ(c.samples[0].power, 7.0);
}

TEST(FlightLog, BadInputNamesFileLineAndColumn) {
  EXPECT_EQ(logError(""), "log.csv: empty file, expected a CSV header row");
  EXPECT_EQ(logError("t,vx,vy,vz,power\n"), "log.csv: no samples (the file has only a header)");
  EXPECT_EQ(logError("t,vx,vz,power\n0,0,0,1\n"), "log.csv:1: missing column(s) \"vy\" (the header has: t, vx, vz, power)");
  EXPECT_EQ(logError("t,vx,vy,vz\n0,0,0,0\n"),
            "log.csv:1: missing column \"power\" (or the two columns \"voltage\" and \"current\")");
  EXPECT_EQ(logError("t,vx,vy,vz,voltage\n0,0,0,0,24\n"),
            "log.csv:1: missing column(s) \"current\" (the header has: t, vx, vy, vz, voltage)");
  EXPECT_EQ(logError("t,vx,vy,vz,power\n0,0,0,0,100\n0.1,0,0,0,-2\n"),
            "log.csv:3:5 (column \"power\"): -2 W: an electrical power cannot be negative");
  EXPECT_EQ(logError("t,vx,vy,vz,voltage,current\n0,0,0,0,24,-1\n"),
            "log.csv:2:6 (column \"current\"): -1 A: a negative current (charging) gives a negative power, which "
            "the model does not have");
  EXPECT_EQ(logError("t,vx,vy,vz,voltage,current\n0,0,0,0,0,1\n"),
            "log.csv:2:5 (column \"voltage\"): 0 V: the battery voltage must be positive");
  EXPECT_EQ(logError("t,vx,vy,vz,power\n0,0,0,0,1\n0,0,0,0,1\n"),
            "log.csv:3:1 (column \"t\"): t = 0 s does not increase (previous sample at 0 s)");
  EXPECT_EQ(logError("t,vx,vy,vz,power\n0,0,0,0,1\n0.1,0,inf,0,1\n"),
            "log.csv:3:3 (column \"vy\"): \"inf\" is not a finite number");
  EXPECT_EQ(logError("t,vx,vy,vz,power\n0,0,0,0,1\n0.1,0,x1,0,1\n"),
            "log.csv:3:3 (column \"vy\"): \"x1\" is not a number");
  // Finite cells whose product overflows, or speeds beyond any flight: inf and NaN statistics, exit 0.
  EXPECT_EQ(logError("t,vx,vy,vz,voltage,current\n0,0,0,0,1e308,10\n"),
            "log.csv:2:6 (column \"current\"): inf W: beyond 1e8 W, no multirotor's electrical power");
  EXPECT_EQ(logError("t,vx,vy,vz,power\n0,-2000,0,0,1\n"), "log.csv:2:2 (column \"vx\"): -2000 m/s: beyond 1000 m/s, no flight");
}

TEST(FlightLog, LogWrittenWithVoltageAndCurrentReadsBack) {
  const SyntheticLog s = synthesizeFlightLog(RotaryWingModel{}, protocolKeyframes(SyntheticProtocol{}), 10.0, 5.0,
                                             0.02, 9);
  const FlightLog back = parseFlightLog(flightLogCsv(s.log, s.voltages, "synthetic"), "s.csv");
  ASSERT_EQ(back.samples.size(), s.log.samples.size());
  for (std::size_t i = 0; i < back.samples.size(); i += 97) {
    EXPECT_EQ(back.samples[i].t, s.log.samples[i].t);
    EXPECT_NEAR(back.samples[i].power, s.log.samples[i].power, 1e-12 * s.log.samples[i].power);
  }
}

TEST(SteadySegments, ExtractsTheFortyTwoProtocolFlightsFromANoisyLog) {
  const RotaryWingModel m;
  const SyntheticProtocol protocol;  // the paper's 42 directions at 2 m/s for 14 s
  const SyntheticLog s = synthesizeFlightLog(m, protocolKeyframes(protocol), 10.0, 10.0, 0.02, 5);
  const auto flights = extractSteadyFlights(s.log);
  ASSERT_EQ(flights.size(), 42u);
  const auto& dirs = protocol.directions;
  for (std::size_t i = 0; i < flights.size(); ++i) {
    const Vec3 commanded = 2.0 * dirs[i];
    EXPECT_LT((flights[i].velocity - commanded).norm(), 0.02) << i;
    // 10 W noise per sample over ~120 samples: σ of the mean 0.9 W (the largest of the 42 deviations is
    // 2.2 W for this seed); the ramps and their m a·v power are not in the segments.
    EXPECT_NEAR(flights[i].power, m.steadyPower(commanded), 3.0) << i;
    EXPECT_GT(flights[i].duration, 11.5);
    EXPECT_LT(flights[i].duration, 13.0);
  }
}

TEST(SteadySegments, HoverSegmentsAndOptions) {
  SyntheticProtocol protocol;
  protocol.directions = {Vec3(1, 0, 0)};
  protocol.hover_flights = 1;  // the keyframes then start with a long hover
  const SyntheticLog s = synthesizeFlightLog(RotaryWingModel{}, protocolKeyframes(protocol), 20.0, 0.0, 0.0, 1);
  const auto segments = extractSteadySegments(s.log);
  ASSERT_EQ(segments.size(), 2u);
  EXPECT_TRUE(segments[0].flight.isHover());
  EXPECT_NEAR(segments[0].flight.power, RotaryWingModel{}.steadyPower(Vec3::Zero()), 1e-9);
  EXPECT_FALSE(segments[1].flight.isHover());
  SteadySegmentOptions no_hover;
  no_hover.include_hover = false;
  EXPECT_EQ(extractSteadySegments(s.log, no_hover).size(), 1u);
  SteadySegmentOptions too_long;
  too_long.min_duration = 20.0;
  EXPECT_EQ(extractSteadySegments(s.log, too_long).size(), 0u);
  SteadySegmentOptions bad;
  bad.angle_tolerance_deg = 120;
  EXPECT_THROW(extractSteadySegments(s.log, bad), InvalidInput);
}

TEST(SteadySegments, LogWithoutSteadySegmentIsNamed) {
  // A flight that keeps accelerating: never steady.
  std::string csv = "t,vx,vy,vz,power\n";
  for (int i = 0; i < 200; ++i) csv += std::to_string(i * 0.1) + "," + std::to_string(0.5 + 0.05 * i) + ",0,0,150\n";
  const FlightLog log = parseFlightLog(csv, "ramp.csv");
  EXPECT_EQ(errorOf([&] { extractSteadyFlights(log); }),
            "ramp.csv:2-201 (columns t, vx, vy, vz): no steady segment: nowhere do speed (within ±0.15 m/s) and "
            "direction (within 8°) stay steady for 5 s plus 1 s trimmed at each end");
}

}  // namespace
}  // namespace arena
