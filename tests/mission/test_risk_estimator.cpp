// Risk estimator (include/arena/mission/risk_estimator.hpp): each mapping 0/1 at its thresholds, linear
// between (hand-computed values), monotone; the risks as the largest of their factors.
#include <gtest/gtest.h>

#include <cmath>

#include "arena/core/error.hpp"
#include "arena/mission/risk_estimator.hpp"

using namespace arena;

namespace {

/// A benign sample: every risk 0 under the defaults.
TelemetrySample calm() {
  TelemetrySample s;
  s.wind_speed_mps = 1.0;
  s.wind_gust_mps = 2.0;
  s.motor_saturation = 0.3;
  s.link_rate_kbps = 5000;
  s.packet_loss = 0.0;
  s.gps_satellites = 18;
  s.hdop = 0.7;
  s.battery_soc = 0.9;
  s.battery_energy_J = 1e7;
  return s;
}

}  // namespace

TEST(RiskMapping, RampIsZeroAndOneAtItsThresholdsAndLinearBetween) {
  const RiskMapping wind = RiskMapping::ramp("wind_speed", 3.0, 10.0);
  EXPECT_EQ(wind(3.0), 0.0);
  EXPECT_EQ(wind(10.0), 1.0);
  EXPECT_EQ(wind(0.0), 0.0);
  EXPECT_EQ(wind(25.0), 1.0);
  EXPECT_NEAR(wind(6.5), 0.5, 1e-15);   // (6.5 - 3) / 7
  EXPECT_NEAR(wind(4.4), 0.2, 1e-15);   // (4.4 - 3) / 7
  // A decreasing input: satellites, 0 at 12 and above, 1 at 6 and below.
  const RiskMapping sats = RiskMapping::ramp("gps_satellites", 12.0, 6.0);
  EXPECT_EQ(sats(12.0), 0.0);
  EXPECT_EQ(sats(6.0), 1.0);
  EXPECT_EQ(sats(20.0), 0.0);
  EXPECT_EQ(sats(3.0), 1.0);
  EXPECT_NEAR(sats(9.0), 0.5, 1e-15);
  EXPECT_NEAR(sats(10.5), 0.25, 1e-15);  // (12 - 10.5) / 6
}

TEST(RiskMapping, SeveralBreakpoints) {
  const RiskMapping m("custom", {{0.0, 0.0}, {1.0, 0.2}, {2.0, 1.0}});
  EXPECT_NEAR(m(0.5), 0.1, 1e-15);
  EXPECT_NEAR(m(1.5), 0.6, 1e-15);
  EXPECT_EQ(m(1.0), 0.2);
  EXPECT_EQ(m(-1.0), 0.0);
  EXPECT_EQ(m(3.0), 1.0);
}

TEST(RiskMapping, EveryDefaultMappingIsMonotoneAndReachesZeroAndOneAtItsThresholds) {
  const RiskEstimatorSettings d;
  for (const RiskMapping* m : {&d.wind_speed, &d.wind_gust, &d.motor_saturation, &d.link_rate, &d.packet_loss,
                               &d.gps_satellites, &d.hdop, &d.battery_soc, &d.energy_margin}) {
    SCOPED_TRACE(m->name());
    const auto& p = m->breakpoints();
    const bool rising = p.front().second < p.back().second;
    EXPECT_EQ(m->operator()(p.front().first), rising ? 0.0 : 1.0);
    EXPECT_EQ(m->operator()(p.back().first), rising ? 1.0 : 0.0);
    const double lo = p.front().first - 1.0, hi = p.back().first + 1.0;
    double previous = (*m)(lo);
    for (int k = 1; k <= 1000; ++k) {
      const double r = (*m)(lo + (hi - lo) * k / 1000.0);
      ASSERT_GE(r, 0.0);
      ASSERT_LE(r, 1.0);
      if (rising) ASSERT_GE(r, previous);
      else ASSERT_LE(r, previous);
      previous = r;
    }
  }
}

TEST(RiskMapping, RejectsBadBreakpoints) {
  EXPECT_THROW(RiskMapping("a", {{0.0, 0.0}}), InvalidInput);                          // one point
  EXPECT_THROW(RiskMapping("a", {{0.0, 0.0}, {0.0, 1.0}}), InvalidInput);              // x not increasing
  EXPECT_THROW(RiskMapping("a", {{0.0, 0.0}, {1.0, 0.7}, {2.0, 0.5}, {3, 1}}), InvalidInput);  // not monotone
  EXPECT_THROW(RiskMapping("a", {{0.0, 0.1}, {1.0, 1.0}}), InvalidInput);              // does not start at 0
  EXPECT_THROW(RiskMapping("a", {{0.0, 0.0}, {1.0, 1.5}}), InvalidInput);              // risk above 1
  EXPECT_THROW(RiskMapping::ramp("a", 2.0, 2.0), InvalidInput);
  RiskEstimatorSettings s;
  EXPECT_THROW(setRiskRamp(s, "windspeed", 1, 2), InvalidInput);
  setRiskRamp(s, "wind_speed", 5, 15);
  EXPECT_NEAR(s.wind_speed(10), 0.5, 1e-15);
  try {
    RiskMapping("hdop", {{0.0, 0.0}, {-1.0, 1.0}});
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("hdop"), std::string::npos) << e.what();
  }
}

TEST(RiskEstimator, CalmSampleHasNoRisk) {
  const MissionRisks r = estimateRisks(calm(), {}, 1e5);
  EXPECT_EQ(r.wind, 0.0);
  EXPECT_EQ(r.communication, 0.0);
  EXPECT_EQ(r.localization, 0.0);
  EXPECT_EQ(r.battery, 0.0);
}

TEST(RiskEstimator, EachRiskIsTheLargestOfItsFactors) {
  const RiskEstimatorSettings d;
  TelemetrySample s = calm();
  s.wind_speed_mps = 6.5;  // 0.5
  EXPECT_NEAR(estimateRisks(s, d).wind, 0.5, 1e-15);
  s.wind_gust_mps = 11.75;  // (11.75 - 5) / 9 = 0.75
  EXPECT_NEAR(estimateRisks(s, d).wind, 0.75, 1e-15);
  s.motor_saturation = 0.9;  // 1 at its threshold
  EXPECT_EQ(estimateRisks(s, d).wind, 1.0);

  s = calm();
  s.link_rate_kbps = 1125;  // (2000 - 1125) / 1750 = 0.5
  EXPECT_NEAR(estimateRisks(s, d).communication, 0.5, 1e-15);
  s.packet_loss = 0.25;
  EXPECT_EQ(estimateRisks(s, d).communication, 1.0);
  EXPECT_EQ(estimateRisks(s, d).wind, 0.0);

  s = calm();
  s.hdop = 2.5;  // (2.5 - 1) / 3 = 0.5
  EXPECT_NEAR(estimateRisks(s, d).localization, 0.5, 1e-15);
  s.gps_satellites = 7.5;  // (12 - 7.5) / 6 = 0.75
  EXPECT_NEAR(estimateRisks(s, d).localization, 0.75, 1e-15);
  s.gps_satellites = 6;
  EXPECT_EQ(estimateRisks(s, d).localization, 1.0);
}

TEST(RiskEstimator, BatteryRiskComparesTheEnergyStillNeededWithTheEnergyLeft) {
  const RiskEstimatorSettings d;
  TelemetrySample s = calm();
  s.battery_energy_J = 1000.0;
  EXPECT_EQ(estimateRisks(s, d, 500.0).battery, 0.0);            // ratio 0.5: the zero threshold
  EXPECT_NEAR(estimateRisks(s, d, 700.0).battery, 0.5, 1e-15);   // (0.7 - 0.5) / 0.4
  EXPECT_EQ(estimateRisks(s, d, 900.0).battery, 1.0);            // ratio 0.9: the one threshold
  EXPECT_EQ(estimateRisks(s, d, 5000.0).battery, 1.0);
  EXPECT_EQ(estimateRisks(s, d).battery, 0.0);                   // unknown need: state of charge only
  s.battery_soc = 0.275;                                          // (0.4 - 0.275) / 0.25 = 0.5
  EXPECT_NEAR(estimateRisks(s, d).battery, 0.5, 1e-15);
  EXPECT_NEAR(estimateRisks(s, d, 600.0).battery, 0.5, 1e-15);   // max(0.5, 0.25)
  EXPECT_NEAR(estimateRisks(s, d, 800.0).battery, 0.75, 1e-15);  // max(0.5, 0.75)
  s.battery_energy_J = 0.0;
  EXPECT_EQ(estimateRisks(s, d, 1.0).battery, 1.0);  // nothing left, something needed
}

TEST(RiskEstimator, MonotoneInEveryInput) {
  const RiskEstimatorSettings d;
  // Raise one input at a time from a mid-range sample; its risk never falls (rising inputs) or never rises
  // (satellites, data rate, state of charge rising).
  TelemetrySample base = calm();
  base.wind_speed_mps = 5;
  base.wind_gust_mps = 8;
  base.link_rate_kbps = 1000;
  base.gps_satellites = 9;
  base.hdop = 2;
  base.battery_soc = 0.3;
  base.battery_energy_J = 1000;
  struct Input {
    double TelemetrySample::*field;
    double MissionRisks::*risk;
    double lo, hi;
    int sign;
  };
  const Input inputs[] = {{&TelemetrySample::wind_speed_mps, &MissionRisks::wind, 0, 20, +1},
                          {&TelemetrySample::wind_gust_mps, &MissionRisks::wind, 0, 20, +1},
                          {&TelemetrySample::motor_saturation, &MissionRisks::wind, 0, 1, +1},
                          {&TelemetrySample::link_rate_kbps, &MissionRisks::communication, 0, 4000, -1},
                          {&TelemetrySample::packet_loss, &MissionRisks::communication, 0, 1, +1},
                          {&TelemetrySample::gps_satellites, &MissionRisks::localization, 0, 20, -1},
                          {&TelemetrySample::hdop, &MissionRisks::localization, 0, 8, +1},
                          {&TelemetrySample::battery_soc, &MissionRisks::battery, 0, 1, -1},
                          {&TelemetrySample::battery_energy_J, &MissionRisks::battery, 1, 5000, -1}};
  for (const auto& in : inputs) {
    TelemetrySample s = base;
    double previous = std::nan("");
    for (int k = 0; k <= 400; ++k) {
      s.*in.field = in.lo + (in.hi - in.lo) * k / 400.0;
      const double r = estimateRisks(s, d, 600.0).*in.risk;
      if (k > 0) {
        if (in.sign > 0) ASSERT_GE(r, previous) << k;
        else ASSERT_LE(r, previous) << k;
      }
      previous = r;
    }
  }
  // And in the energy still needed.
  double previous = 0;
  for (int k = 0; k <= 400; ++k) {
    const double r = estimateRisks(base, d, 5.0 * k).battery;
    ASSERT_GE(r, previous);
    previous = r;
  }
}

TEST(RiskEstimator, RejectsNonFiniteValues) {
  TelemetrySample s = calm();
  s.hdop = std::nan("");
  try {
    estimateRisks(s, {});
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("hdop"), std::string::npos) << e.what();
  }
}
