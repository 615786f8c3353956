// The shared vote vectors (tests/data/vote_vectors.json, checked by web/test/vote.test.js too): the C++
// vote must give exactly the stored coefficients, ranks, scores and selection, so that the report's page
// and `arena vote` agree.
#include <fstream>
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
}

}  // namespace
