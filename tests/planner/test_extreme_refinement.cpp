// The planner's extreme refinement (beyond the paper, PlannerSettings::refinement_offspring): the variable
// groups it gives the engine, the generation it starts at, and its settings refused with the field named.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "arena/core/error.hpp"
#include "arena/planner/planner.hpp"

#include "support/planner_refusal.hpp"

namespace arena {
namespace {

TEST(ExtremeRefinement, GroupsAreTheControlPointsAndTheEndWeightsCoveringEveryVariableOnce) {
  const DesignVectorLayout layout(7);
  PlannerSettings settings;
  Nsga2Settings ns;
  setExtremeRefinement(ns, layout, settings, {0, 2});
  EXPECT_EQ(ns.refinement_offspring, 4);
  EXPECT_EQ(ns.refinement_objectives, (std::vector<int>{0, 2}));
  ASSERT_EQ(ns.refinement_groups.size(), 9u);
  EXPECT_EQ(ns.refinement_groups.front(), (std::vector<std::size_t>{0}));  // w_0
  EXPECT_EQ(ns.refinement_groups.back(), (std::vector<std::size_t>{36}));  // w_n
  for (int i = 1; i <= 7; ++i) {
    const std::size_t x = layout.interiorIndex(i);
    const std::vector<std::size_t> point{x, x + 1, x + 2, x + 3, x + 4};  // x, y, z, |v|, w of control point i
    EXPECT_EQ(ns.refinement_groups[static_cast<std::size_t>(i)], point);
  }
  std::vector<int> seen(layout.dimension(), 0);
  for (const auto& group : ns.refinement_groups)
    for (const std::size_t v : group) ++seen[v];
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int n) { return n == 1; }));
}

TEST(ExtremeRefinement, StartsAtTheGivenFractionOfTheGenerations) {
  const DesignVectorLayout layout(3);
  PlannerSettings settings;
  Nsga2Settings ns;
  setExtremeRefinement(ns, layout, settings, {0});
  EXPECT_EQ(ns.refinement_generation, 250);  // 0.25 of N_gen = 1000
  settings.generations = 60;
  setExtremeRefinement(ns, layout, settings, {0});
  EXPECT_EQ(ns.refinement_generation, 15);
  settings.generations = 7;
  setExtremeRefinement(ns, layout, settings, {0});
  EXPECT_EQ(ns.refinement_generation, 2);  // ceil(1.75)
  settings.refinement_start = 0.0;
  setExtremeRefinement(ns, layout, settings, {0});
  EXPECT_EQ(ns.refinement_generation, 1);
  // A warm start (replanning) refines from generation 1 whatever the fraction.
  settings.refinement_start = 0.25;
  settings.warm_start = {{ControlPoint{}, ControlPoint{}}};
  setExtremeRefinement(ns, layout, settings, {0});
  EXPECT_EQ(ns.refinement_generation, 1);
  settings.warm_start.clear();
  settings.refinement_offspring = 0;
  setExtremeRefinement(ns, layout, settings, {0});
  EXPECT_EQ(ns.refinement_offspring, 0);
}

using test::expectRefused;

TEST(ExtremeRefinement, BadSettingsAreRefusedByThePlanner) {
  PlannerSettings settings;
  settings.refinement_offspring = -1;
  expectRefused(settings, "planner.refinement_offspring");
  settings.refinement_offspring = 41;  // more than N_pop = 40
  expectRefused(settings, "planner.refinement_offspring");
  settings = PlannerSettings{};
  settings.refinement_start = 1.5;
  expectRefused(settings, "planner.refinement_start");
  settings.refinement_start = -0.1;
  expectRefused(settings, "planner.refinement_start");
}

}  // namespace
}  // namespace arena
