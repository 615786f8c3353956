// The vote and its coefficients, worked by hand from eqs. voting_equation and coefficient_adjustment_functions.
#include <gtest/gtest.h>

#include <random>

#include "arena/core/error.hpp"
#include "arena/select/vote.hpp"

namespace arena {
namespace {

TEST(Coefficients, NoRiskKeepsTheNormalisedBase) {
  const auto k = coefficientsFromRisks({}, {0.2, 0.3, 0.5});
  EXPECT_NEAR(k.time, 0.2, 1e-15);
  EXPECT_NEAR(k.safety, 0.3, 1e-15);
  EXPECT_NEAR(k.energy, 0.5, 1e-15);
  const auto unnormalised = coefficientsFromRisks({}, {1, 1, 2});
  EXPECT_NEAR(unnormalised.energy, 0.5, 1e-15);
}

TEST(Coefficients, HandWorkedWindAndBattery) {
  // WR = 0.8, BR = 0.3, base 1/3 each: s = 0.4 - 0.3 = 0.1.
  // k_S ∝ 1.1, k_T ∝ 0.9, k_E ∝ 1 + 0.4 + 0.15 = 1.55; sum 3.55.
  MissionRisks r;
  r.wind = 0.8;
  r.battery = 0.3;
  const auto k = coefficientsFromRisks(r, {1.0 / 3, 1.0 / 3, 1.0 / 3});
  EXPECT_NEAR(k.safety, 1.1 / 3.55, 1e-14);
  EXPECT_NEAR(k.time, 0.9 / 3.55, 1e-14);
  EXPECT_NEAR(k.energy, 1.55 / 3.55, 1e-14);
  EXPECT_NEAR(k.time + k.safety + k.energy, 1.0, 1e-15);
}

TEST(Coefficients, ExtremeRisks) {
  MissionRisks battery;
  battery.battery = 1.0;  // s = -1: safety vanishes, time doubles, energy 1.5
  auto k = coefficientsFromRisks(battery, {1, 1, 1});
  EXPECT_NEAR(k.safety, 0.0, 1e-15);
  EXPECT_NEAR(k.time, 2.0 / 3.5, 1e-14);
  EXPECT_NEAR(k.energy, 1.5 / 3.5, 1e-14);
  MissionRisks all{1, 1, 1, 0};  // s = 1: time vanishes
  k = coefficientsFromRisks(all, {1, 1, 1});
  EXPECT_NEAR(k.time, 0.0, 1e-15);
  EXPECT_NEAR(k.safety, 2.0 / 3.5, 1e-14);
}

TEST(Coefficients, RejectsBadInput) {
  EXPECT_THROW(coefficientsFromRisks({1.5, 0, 0, 0}, {}), InvalidInput);
  EXPECT_THROW(coefficientsFromRisks({}, {-1, 1, 1}), InvalidInput);
  MissionRisks all{1, 1, 1, 0};
  EXPECT_THROW(coefficientsFromRisks(all, {1, 0, 0}), InvalidInput);  // only time, which vanishes
}

TEST(Ranks, TiesShareTheSmallerRank) {
  EXPECT_EQ(objectiveRanks({3.0, 1.0, 2.0, 1.0}), (std::vector<int>{4, 1, 3, 1}));
}

TEST(Vote, HandWorkedFront) {
  // time, safety, energy
  const std::vector<std::array<double, 3>> front = {{10, 0.9, 500}, {14, 0.2, 700}, {12, 0.5, 450}};
  // ranks: time 1,3,2  safety 3,1,2  energy 2,3,1
  std::vector<double> scores;
  EXPECT_EQ(vote(front, {1, 0, 0}, &scores), 0u);  // fastest
  EXPECT_EQ(vote(front, {0, 1, 0}), 1u);           // safest
  EXPECT_EQ(vote(front, {0, 0, 1}), 2u);           // most efficient
  EXPECT_EQ(vote(front, {0.2, 0.5, 0.3}, &scores), 2u);  // scores 2.3, 2.0, 1.7
  EXPECT_NEAR(scores[0], 0.2 * 1 + 0.5 * 3 + 0.3 * 2, 1e-15);
  EXPECT_NEAR(scores[1], 0.2 * 3 + 0.5 * 1 + 0.3 * 3, 1e-15);
  EXPECT_NEAR(scores[2], 0.2 * 2 + 0.5 * 2 + 0.3 * 1, 1e-15);
  EXPECT_THROW(vote({}, {}), InvalidInput);
}

TEST(Vote, WindMovesTowardSafetyAndBatteryTowardTime) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> uni(0, 1);
  std::vector<std::array<double, 3>> front;
  for (int i = 0; i < 30; ++i) {
    const double t = uni(rng);
    front.push_back({t, 1 - t + 0.1 * uni(rng), uni(rng)});  // time and safety conflict
  }
  const VotingCoefficients base;
  const auto pick = [&](MissionRisks r) { return front[vote(front, coefficientsFromRisks(r, base))]; };
  EXPECT_LE(pick({1, 0, 0, 0})[1], pick({0, 0, 0, 0})[1]);  // safer with wind
  EXPECT_LE(pick({0, 0, 0, 1})[0], pick({0, 0, 0, 0})[0]);  // faster with battery risk
}

TEST(ParseRisks, NamesAndErrors) {
  const auto r = parseRisks("wind=0.8,battery=0.3");
  EXPECT_DOUBLE_EQ(r.wind, 0.8);
  EXPECT_DOUBLE_EQ(r.battery, 0.3);
  EXPECT_DOUBLE_EQ(r.communication, 0.0);
  try {
    parseRisks("wind=0.8,gps=1");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("gps"), std::string::npos);
  }
  EXPECT_THROW(parseRisks("wind=abc"), InvalidInput);
  EXPECT_THROW(parseRisks("wind=1.2"), InvalidInput);
  EXPECT_THROW(parseRisks("wind"), InvalidInput);
}

TEST(ParseCoefficients, NamesKeepsTheOthersAndErrors) {
  const auto c = parseCoefficients("safety=0.5,energy=0.2", VotingCoefficients{0.1, 0.1, 0.1});
  EXPECT_DOUBLE_EQ(c.time, 0.1);  // not named: kept
  EXPECT_DOUBLE_EQ(c.safety, 0.5);
  EXPECT_DOUBLE_EQ(c.energy, 0.2);
  try {
    parseCoefficients("time=abc", {});
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("time=abc"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parseCoefficients("speed=1", {}), InvalidInput);
  EXPECT_THROW(parseCoefficients("time", {}), InvalidInput);
  EXPECT_THROW(parseCoefficients("time=-1", {}), InvalidInput);                // negative
  EXPECT_THROW(parseCoefficients("time=0,safety=0,energy=0", {}), InvalidInput);  // zero sum
}

}  // namespace
}  // namespace arena
