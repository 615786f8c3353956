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

// ---- The arena selection (arenaCoefficients, arenaVote) ----

TEST(ArenaCoefficients, HandWorked) {
  // Base 0.2/0.3/0.5 (sum 1); WR = 0.5, LR = 0.2, BR = 0.25: d = 0.25 + 0.05 = 0.3; G = 8.
  // time 0.2 + 8 * 0.25 = 2.2, safety 0.3, energy 0.5, clearance 8 * 0.3 = 2.4; total 5.4.
  ASSERT_EQ(kArenaRiskGain, 8.0);
  const VotingCoefficients k = arenaCoefficients({0.5, 0, 0.2, 0.25}, {0.2, 0.3, 0.5});
  EXPECT_NEAR(k.time, 2.2 / 5.4, 1e-15);
  EXPECT_NEAR(k.safety, 0.3 / 5.4, 1e-15);
  EXPECT_NEAR(k.energy, 0.5 / 5.4, 1e-15);
  EXPECT_NEAR(k.clearance, 2.4 / 5.4, 1e-15);
  // No risk: the normalised base, no clearance weight; an unnormalised base gives the same.
  const VotingCoefficients calm = arenaCoefficients({}, {2, 3, 5});
  EXPECT_NEAR(calm.time, 0.2, 1e-15);
  EXPECT_NEAR(calm.energy, 0.5, 1e-15);
  EXPECT_EQ(calm.clearance, 0.0);
  EXPECT_THROW(arenaCoefficients({1.5, 0, 0, 0}, {}), InvalidInput);
  EXPECT_THROW(arenaCoefficients({}, {-1, 1, 1}), InvalidInput);
  EXPECT_THROW(arenaCoefficients({}, {0, 0, 0}), InvalidInput);
  // Where the paper's coefficients vanish (only time in the base, s = 1) the arena weights do not.
  EXPECT_NO_THROW(arenaCoefficients({1, 1, 1, 0}, {1, 0, 0}));
}

TEST(ArenaCosts, NormalisedAndLexicographic) {
  EXPECT_EQ(normalisedCosts({3, 1, 2}, false), (std::vector<double>{1, 0, 0.5}));
  EXPECT_EQ(normalisedCosts({3, 1, 2}, true), (std::vector<double>{0, 1, 0.5}));
  EXPECT_EQ(normalisedCosts({4, 4}, false), (std::vector<double>{0, 0}));
  // Primary gaps 0.5: epsilon 0.25, so the secondary reorders only the two equal primaries.
  const std::vector<double> lex = lexicographicCosts({0, 0.5, 0.5, 1}, {1, 0, 1, 0});
  EXPECT_EQ(lex, (std::vector<double>{0.25, 0.5, 0.75, 1.0}));
  // All primaries equal: the secondary decides alone.
  EXPECT_EQ(lexicographicCosts({0, 0, 0}, {0.5, 1, 0}), (std::vector<double>{0.5, 1, 0}));
}

VoteCandidate member(double duration, double safety, double energy, double min_clearance, double mean_clearance) {
  VoteCandidate m;
  m.objectives = {duration, safety, energy};
  m.duration_s = duration;
  m.energy_J = energy;
  m.min_clearance_m = min_clearance;
  m.mean_clearance_m = mean_clearance;
  return m;
}

TEST(ArenaVote, HandWorkedFront) {
  // duration, safety, energy, min clearance, mean clearance
  const std::vector<VoteCandidate> front = {member(10, 0.9, 500, 1, 3), member(14, 0.2, 700, 4, 5),
                                            member(12, 0.5, 450, 2, 4)};
  // c_E = 0.2, 1, 0 (range 250); c_T = 0 + 0.25 * 0.2, 1 + 0.25, 0.5 (duration gaps 0.5: epsilon 0.25);
  // c_S = 1, 0, 3/7; c_C = 1 + epsilon 1/6 * 1, 0, 2/3 + 1/6 * 0.5 (min-clearance gaps 1/3: epsilon 1/6).
  std::vector<double> scores;
  EXPECT_EQ(arenaVote(front, {1, 0, 0, 0}, &scores), 0u);
  EXPECT_NEAR(scores[0], 0.05, 1e-15);
  EXPECT_NEAR(scores[1], 1.25, 1e-15);
  EXPECT_EQ(arenaVote(front, {0, 0, 0, 1}, &scores), 1u);
  EXPECT_NEAR(scores[0], 1 + 1.0 / 6, 1e-15);
  EXPECT_NEAR(scores[2], 2.0 / 3 + 0.5 / 6, 1e-15);
  EXPECT_EQ(arenaVote(front, {0, 0, 1, 0}), 2u);
  EXPECT_EQ(arenaVote(front, {0, 1, 0, 0}), 1u);
  // 0.25 each: 0.25 (0.05 + 1 + 0.2 + 7/6), 0.25 (1.25 + 0 + 1 + 0), 0.25 (0.5 + 3/7 + 0 + 0.75).
  EXPECT_EQ(arenaVote(front, {0.25, 0.25, 0.25, 0.25}, &scores), 2u);
  EXPECT_NEAR(scores[2], 0.25 * (0.5 + 3.0 / 7 + 0.75), 1e-15);
  EXPECT_THROW(arenaVote({}, {}), InvalidInput);
}

// Fronts of every kind the planner returns, and some it does not: conflicting time and clearance, time and
// energy ranking alike (the LineDrone) or opposite, all three objectives ranking identically (where the
// paper's vote cannot move), ties in minimum clearance (the start beside a wall), single members.
std::vector<std::vector<VoteCandidate>> testFronts() {
  std::mt19937_64 rng(34);
  std::uniform_real_distribution<double> uni(0, 1);
  std::vector<std::vector<VoteCandidate>> fronts;
  for (int f = 0; f < 300; ++f) {
    const int kind = f % 6;
    const int n = 1 + static_cast<int>(uni(rng) * 40);
    std::vector<VoteCandidate> front;
    for (int i = 0; i < n; ++i) {
      const double a = uni(rng);
      const double duration = 30 + 10 * a;
      double energy = 1e5 * (1 + 0.3 * a + 0.01 * uni(rng));  // ranks almost like the duration
      double safety = 1 - a + 0.2 * uni(rng), min_clear = 0.5 + 4 * a * uni(rng), mean_clear = 2 + 3 * uni(rng);
      if (kind == 1) energy = 1e5 * (2 - a);                    // energy against time
      if (kind == 2) safety = a, min_clear = 5 - 4 * a;         // every objective ranks alike
      if (kind == 3) min_clear = 0.8;                           // pinned by the start: the mean decides
      if (kind == 4) min_clear = std::round(min_clear * 2) / 2;  // a few levels
      if (kind == 5) energy = 1e5, safety = 0.5;                // equal values
      front.push_back(member(duration, safety, energy, min_clear, mean_clear));
    }
    fronts.push_back(front);
  }
  return fronts;
}

TEST(ArenaVote, EachRiskMovesTheSelectionMonotonically) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uni(0, 1);
  int moved_by_wind = 0, moved_by_battery = 0, fronts = 0;
  for (const auto& front : testFronts()) {
    ++fronts;
    const VotingCoefficients base{uni(rng), uni(rng), uni(rng)};
    // The other risks at zero, then at random levels: the guarantee holds with them fixed.
    for (const bool others : {false, true}) {
      const MissionRisks fixed = others ? MissionRisks{uni(rng), uni(rng), uni(rng), uni(rng)} : MissionRisks{};
      for (int risk = 0; risk < 4; ++risk) {
        const VoteCandidate* previous = nullptr;
        for (int step = 0; step <= 50; ++step) {
          MissionRisks q = fixed;
          (risk == 0 ? q.wind : risk == 1 ? q.communication : risk == 2 ? q.localization : q.battery) = step / 50.0;
          const VoteCandidate& chosen = front[arenaVote(front, arenaCoefficients(q, base))];
          if (previous && risk < 3) {
            ASSERT_GE(chosen.min_clearance_m, previous->min_clearance_m) << "risk " << risk << " step " << step;
            if (chosen.min_clearance_m == previous->min_clearance_m) {
              ASSERT_GE(chosen.mean_clearance_m, previous->mean_clearance_m) << "risk " << risk << " step " << step;
            }
          }
          if (previous && risk == 3) {
            ASSERT_LE(chosen.duration_s, previous->duration_s) << "step " << step;
            if (chosen.duration_s == previous->duration_s) {
              ASSERT_LE(chosen.energy_J, previous->energy_J);
            }
          }
          if (step == 50 && !others) {
            const VoteCandidate& calm = front[arenaVote(front, arenaCoefficients({}, base))];
            moved_by_wind += risk == 0 && chosen.min_clearance_m > calm.min_clearance_m;
            moved_by_battery += risk == 3 && chosen.duration_s < calm.duration_s;
          }
          previous = &chosen;
        }
      }
    }
  }
  // And the risks do move it: not a property satisfied by standing still.
  EXPECT_GT(moved_by_wind, fronts / 3);
  EXPECT_GT(moved_by_battery, fronts / 4);
}

TEST(ArenaVote, MovesWhereThePapersVoteCannot) {
  // Time, energy and the safety objective rank identically (member 0 is best in all three) while the minimum
  // clearance grows along the front: the paper's vote picks member 0 at every risk, the arena selection trades
  // duration for clearance as the wind rises.
  std::vector<VoteCandidate> front;
  for (int i = 0; i < 10; ++i) front.push_back(member(35 + 0.1 * i, 0.1 * i, 1e5 + 300 * i, 0.8 + 0.45 * i, 5));
  const VotingCoefficients base;
  std::vector<std::array<double, 3>> objectives;
  for (const auto& m : front) objectives.push_back(m.objectives);
  for (double w : {0.0, 0.5, 1.0}) EXPECT_EQ(vote(objectives, coefficientsFromRisks({w, 0, 0, 0}, base)), 0u);
  EXPECT_EQ(arenaVote(front, arenaCoefficients({0, 0, 0, 0}, base)), 0u);
  EXPECT_EQ(arenaVote(front, arenaCoefficients({1, 0, 0, 0}, base)), 9u);
}

TEST(SelectMember, PaperIsTheVoteBitForBitAndArenaTheArenaVote) {
  for (const auto& front : testFronts()) {
    std::vector<std::array<double, 3>> objectives;
    for (const auto& m : front) objectives.push_back(m.objectives);
    const MissionRisks q{0.3, 0.1, 0.7, 0.2};
    const VotingCoefficients base{0.2, 0.5, 0.3};
    std::vector<double> paper_scores, vote_scores, arena_scores, direct_scores;
    VotingCoefficients k;
    EXPECT_EQ(selectMember(SelectionMethod::paper, front, q, base, &k, &paper_scores),
              vote(objectives, coefficientsFromRisks(q, base), &vote_scores));
    EXPECT_EQ(paper_scores, vote_scores);
    EXPECT_EQ(k.clearance, 0.0);
    EXPECT_EQ(selectMember(SelectionMethod::arena, front, q, base, &k, &arena_scores),
              arenaVote(front, arenaCoefficients(q, base), &direct_scores));
    EXPECT_EQ(arena_scores, direct_scores);
  }
  EXPECT_EQ(parseSelectionMethod("paper"), SelectionMethod::paper);
  EXPECT_EQ(parseSelectionMethod("arena"), SelectionMethod::arena);
  EXPECT_FALSE(parseSelectionMethod("Arena").has_value());
  EXPECT_STREQ(toString(SelectionMethod::paper), "paper");
}

}  // namespace
}  // namespace arena
