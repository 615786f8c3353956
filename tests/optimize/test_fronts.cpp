// ZDT1, ZDT2, ZDT3 (30 variables): arena's NSGA-II against pagmo2's nsga2 at equal evaluations (100 individuals
// x 250 generations, seeds 1-5, pagmo's operator parameters), hypervolume against (1.1, 1.1), and both against
// the analytic fronts. The printed lines are the table of docs/optimizer.md.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <numeric>

#include "arena/optimize/nsga2.hpp"
#include "arena/optimize/pagmo_bridge.hpp"
#include "support/test_problems.hpp"

namespace {

namespace t = arena::testing;

// Under AddressSanitizer (CI's sanitizer build) three seeds instead of five keep the run short.
#if defined(__SANITIZE_ADDRESS__)
constexpr std::uint64_t kSeeds = 3;
#else
constexpr std::uint64_t kSeeds = 5;
#endif

double frontHypervolume(const std::vector<arena::Individual>& population) {
  std::vector<std::vector<double>> points;
  for (const std::size_t i : arena::paretoFront(population)) points.push_back(population[i].objectives);
  return arena::hypervolume(points, {1.1, 1.1});
}

struct Statistics {
  double mean, median;
};

Statistics statistics(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return {std::accumulate(values.begin(), values.end(), 0.0) / values.size(), values[values.size() / 2]};
}

TEST(AnalyticFronts, HypervolumesOfTheSampledFrontsMatchTheClosedForms) {
  // ZDT1: 1.21 - int_0^1 (1 - sqrt f) df = 1.21 - 1/3; ZDT2: 1.21 - int_0^1 (1 - f^2) df = 1.21 - 2/3.
  EXPECT_NEAR(t::hypervolume2d(t::zdtFront(1, 200001), {1.1, 1.1}), 1.21 - 1.0 / 3.0, 1e-5);
  EXPECT_NEAR(t::hypervolume2d(t::zdtFront(2, 200001), {1.1, 1.1}), 1.21 - 2.0 / 3.0, 1e-5);
  // ZDT3's disconnected front (no closed form): the sweep keeps its five non-dominated pieces.
  EXPECT_NEAR(t::hypervolume2d(t::zdtFront(3, 200001), {1.1, 1.1}), 1.33176, 1e-4);
}

class ZdtComparison : public ::testing::TestWithParam<int> {};

TEST_P(ZdtComparison, OursMatchesPagmoAndApproachesTheFront) {
  const int which = GetParam();
  const t::Zdt zdt(which);
  const double truth = t::hypervolume2d(t::zdtFront(which, 200001), {1.1, 1.1});
  std::vector<double> ours, theirs;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    arena::Nsga2Settings settings;
    settings.population = 100;
    settings.generations = 250;
    settings.seed = seed;
    ours.push_back(frontHypervolume(arena::runNsga2(zdt, {}, settings).population));
    arena::PagmoSettings pagmo;
    pagmo.population = 100;
    pagmo.generations = 250;
    pagmo.seed = seed;
    theirs.push_back(frontHypervolume(arena::runPagmo(zdt, {}, pagmo).population));
  }
  const Statistics a = statistics(ours), b = statistics(theirs);
  std::printf("ZDT%d front %.4f | arena mean %.4f median %.4f | pagmo mean %.4f median %.4f\n", which, truth, a.mean,
              a.median, b.mean, b.median);
  // ZDT2's concave front makes NSGA-II (both implementations) collapse towards the f1 = 0 end in about one
  // run in ten (measured over 200 seeds: 17 arena, 24 pagmo), hence its median.
  const double ours_value = which == 2 ? a.median : a.mean;
  const double their_value = which == 2 ? b.median : b.mean;
  EXPECT_GE(ours_value, their_value - 0.005);
  EXPECT_GE(ours_value, 0.97 * truth);
  EXPECT_GE(their_value, 0.97 * truth);
}

INSTANTIATE_TEST_SUITE_P(Zdt, ZdtComparison, ::testing::Values(1, 2, 3),
                         [](const auto& info) { return "Zdt" + std::to_string(info.param); });

}  // namespace
