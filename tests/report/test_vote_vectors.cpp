// The shared vote vectors (tests/data/vote_vectors.json, checked by web/test/vote.test.js too): the C++
// paper vote ("cases") and arena selection ("arena_cases") must give exactly the stored coefficients, ranks or
// costs, scores and selection, so that the report's page and `arena vote` agree.
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "arena/select/vote.hpp"

namespace {

using nlohmann::json;
using namespace arena;

json loadVectors() {
  std::ifstream in(std::string(ARENA_TEST_DATA_DIR) + "/vote_vectors.json");
  EXPECT_TRUE(in.good());
  return json::parse(in);
}

TEST(VoteVectors, AtLeastHundredCasesWithTiesAndSharedRanks) {
  const json v = loadVectors();
  ASSERT_GE(v["cases"].size(), 100u);
  int ties = 0, shared_ranks = 0, single = 0;
  for (const json& c : v["cases"]) {
    const auto scores = c["scores"].get<std::vector<double>>();
    const double best = scores[c["selected"].get<std::size_t>()];
    int equal = 0;
    for (double s : scores) equal += s == best;
    ties += equal > 1;
    const auto ranks = c["ranks"]["time"].get<std::vector<int>>();
    shared_ranks += std::set<int>(ranks.begin(), ranks.end()).size() < ranks.size();
    single += scores.size() == 1;
  }
  EXPECT_GE(ties, 10);
  EXPECT_GE(shared_ranks, 10);
  EXPECT_GE(single, 1);
}

TEST(VoteVectors, CppVoteGivesTheStoredAnswersExactly) {
  const json v = loadVectors();
  int n = 0;
  for (const json& c : v["cases"]) {
    SCOPED_TRACE("case " + std::to_string(n++));
    const json& r = c["risks"];
    const MissionRisks risks{r["wind"].get<double>(), r["communication"].get<double>(), r["localization"].get<double>(),
                             r["battery"].get<double>()};
    const json& b = c["base_coefficients"];
    const VotingCoefficients base{b["time"].get<double>(), b["safety"].get<double>(), b["energy"].get<double>()};
    const VotingCoefficients k = coefficientsFromRisks(risks, base);
    EXPECT_EQ(k.time, c["coefficients"]["time"].get<double>());
    EXPECT_EQ(k.safety, c["coefficients"]["safety"].get<double>());
    EXPECT_EQ(k.energy, c["coefficients"]["energy"].get<double>());
    const auto front = c["front"].get<std::vector<std::array<double, 3>>>();
    const char* names[3] = {"time", "safety", "energy"};
    for (int o = 0; o < 3; ++o) {
      std::vector<double> column;
      for (const auto& row : front) column.push_back(row[o]);
      EXPECT_EQ(objectiveRanks(column), c["ranks"][names[o]].get<std::vector<int>>()) << names[o];
    }
    std::vector<double> scores;
    EXPECT_EQ(vote(front, k, &scores), c["selected"].get<std::size_t>());
    EXPECT_EQ(scores, c["scores"].get<std::vector<double>>());
  }
  EXPECT_GE(n, 100);  // the loop ran over the stored cases
}

MissionRisks risksOf(const json& r) {
  return {r["wind"].get<double>(), r["communication"].get<double>(), r["localization"].get<double>(),
          r["battery"].get<double>()};
}

VotingCoefficients baseOf(const json& b) {
  return {b["time"].get<double>(), b["safety"].get<double>(), b["energy"].get<double>()};
}

std::vector<VoteCandidate> membersOf(const json& c) {
  std::vector<VoteCandidate> members;
  for (const json& m : c["members"]) {
    const json& o = m["objectives"];
    const json& x = m["metrics"];
    members.push_back({{o["time"].get<double>(), o["safety"].get<double>(), o["energy"].get<double>()},
                       x["duration_s"].get<double>(), x["energy_J"].get<double>(), x["min_clearance_m"].get<double>(),
                       x["mean_clearance_m"].get<double>()});
  }
  return members;
}

// The winner when `clearance` replaces the clearance costs (to see whether a tie-break decided).
std::size_t winnerWith(const json& c, const std::vector<double>& clearance) {
  const json& k = c["coefficients"];
  const json& costs = c["costs"];
  std::size_t best = 0;
  double best_score = 0;
  for (std::size_t i = 0; i < clearance.size(); ++i) {
    const double score = k["time"].get<double>() * costs["time"][i].get<double>() +
                         k["safety"].get<double>() * costs["safety"][i].get<double>() +
                         k["energy"].get<double>() * costs["energy"][i].get<double>() +
                         k["clearance"].get<double>() * clearance[i];
    if (i == 0 || score < best_score) {
      best = i;
      best_score = score;
    }
  }
  return best;
}

TEST(VoteVectors, ArenaCasesCoverTiesEqualFrontsSingleMembersAndRiskExtremes) {
  const json v = loadVectors();
  const json& cases = v["arena_cases"];
  ASSERT_GE(cases.size(), 100u);
  std::map<std::string, int> kinds;
  int single = 0, all_equal = 0, score_ties = 0, mean_decides = 0, together = 0, risks_0 = 0, risks_1 = 0;
  for (const json& c : cases) {
    ++kinds[c["kind"].get<std::string>()];
    const std::vector<VoteCandidate> members = membersOf(c);
    const auto scores = c["scores"].get<std::vector<double>>();
    ASSERT_EQ(scores.size(), members.size());
    single += members.size() == 1;
    bool equal = members.size() > 1;
    bool same_order = members.size() > 1;
    for (std::size_t i = 0; i < members.size(); ++i) {
      const VoteCandidate &a = members[i], &b = members[0];
      equal = equal && a.objectives == b.objectives && a.duration_s == b.duration_s && a.energy_J == b.energy_J &&
              a.min_clearance_m == b.min_clearance_m && a.mean_clearance_m == b.mean_clearance_m;
      for (std::size_t j = 0; j < members.size(); ++j)
        same_order = same_order && (members[i].duration_s < members[j].duration_s) ==
                                       (members[i].energy_J < members[j].energy_J);
    }
    all_equal += equal;
    together += same_order && !equal;
    const double best = scores[c["selected"].get<std::size_t>()];
    int at_best = 0;
    for (double s : scores) at_best += s == best;
    score_ties += at_best > 1;
    // Members share the minimum clearance, and the mean clearance changes the winner.
    std::vector<double> min_clearance;
    for (const VoteCandidate& m : members) min_clearance.push_back(m.min_clearance_m);
    const std::vector<double> primary = normalisedCosts(min_clearance, true);
    mean_decides += std::set<double>(min_clearance.begin(), min_clearance.end()).size() < members.size() &&
                    winnerWith(c, primary) != c["selected"].get<std::size_t>();
    const MissionRisks r = risksOf(c["risks"]);
    risks_0 += r.wind == 0 && r.communication == 0 && r.localization == 0 && r.battery == 0;
    risks_1 += r.wind == 1 && r.communication == 1 && r.localization == 1 && r.battery == 1;
  }
  for (const char* kind : {"random", "quantised", "min_clearance_ties", "duration_ties", "time_energy_together",
                           "all_equal", "single", "risk_extremes"})
    EXPECT_GE(kinds[kind], 1) << kind;
  EXPECT_GE(single, 5);
  EXPECT_GE(all_equal, 5);
  EXPECT_GE(score_ties, 10);
  EXPECT_GE(mean_decides, 5);
  EXPECT_GE(together, 10);
  EXPECT_GE(risks_0, 1);
  EXPECT_GE(risks_1, 1);
}

TEST(VoteVectors, CppArenaSelectionGivesTheStoredAnswersExactly) {
  const json v = loadVectors();
  // Written with this build's gain (else regenerate the file: docs/report.md, "Tests").
  EXPECT_EQ(v["arena_risk_gain"].get<double>(), kArenaRiskGain);
  int n = 0;
  for (const json& c : v["arena_cases"]) {
    SCOPED_TRACE("arena case " + std::to_string(n++) + " (" + c["kind"].get<std::string>() + ")");
    const MissionRisks risks = risksOf(c["risks"]);
    const VotingCoefficients base = baseOf(c["base_coefficients"]);
    const VotingCoefficients k = arenaCoefficients(risks, base);
    const json& expected = c["coefficients"];
    EXPECT_EQ(k.time, expected["time"].get<double>());
    EXPECT_EQ(k.safety, expected["safety"].get<double>());
    EXPECT_EQ(k.energy, expected["energy"].get<double>());
    EXPECT_EQ(k.clearance, expected["clearance"].get<double>());
    const std::vector<VoteCandidate> members = membersOf(c);
    const ArenaCosts computed = arenaCosts(members);
    const json& costs = c["costs"];
    EXPECT_EQ(computed.energy, costs["energy"].get<std::vector<double>>());
    EXPECT_EQ(computed.time, costs["time"].get<std::vector<double>>());
    EXPECT_EQ(computed.safety, costs["safety"].get<std::vector<double>>());
    EXPECT_EQ(computed.clearance, costs["clearance"].get<std::vector<double>>());
    std::vector<double> scores;
    EXPECT_EQ(arenaVote(members, k, &scores), c["selected"].get<std::size_t>());
    EXPECT_EQ(scores, c["scores"].get<std::vector<double>>());
    // And through the dispatch arena vote and the planner use.
    VotingCoefficients dispatched;
    std::vector<double> dispatched_scores;
    EXPECT_EQ(selectMember(SelectionMethod::arena, members, risks, base, &dispatched, &dispatched_scores),
              c["selected"].get<std::size_t>());
    EXPECT_EQ(dispatched.clearance, k.clearance);
    EXPECT_EQ(dispatched_scores, scores);
  }
  EXPECT_GE(n, 100);  // the loop ran over the stored cases
}

TEST(VoteVectors, PaperCasesThroughTheDispatchGiveTheStoredAnswers) {
  const json v = loadVectors();
  int n = 0;
  for (const json& c : v["cases"]) {
    SCOPED_TRACE("case " + std::to_string(n++));
    std::vector<VoteCandidate> members;
    for (const auto& row : c["front"].get<std::vector<std::array<double, 3>>>()) members.push_back({row, 0, 0, 0, 0});
    VotingCoefficients k;
    std::vector<double> scores;
    EXPECT_EQ(selectMember(SelectionMethod::paper, members, risksOf(c["risks"]), baseOf(c["base_coefficients"]), &k, &scores),
              c["selected"].get<std::size_t>());
    EXPECT_EQ(k.time, c["coefficients"]["time"].get<double>());
    EXPECT_EQ(k.clearance, 0.0);
    EXPECT_EQ(scores, c["scores"].get<std::vector<double>>());
  }
  EXPECT_GE(n, 100);  // the loop ran over the stored cases
}

}  // namespace
