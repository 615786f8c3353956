// plan()'s stop request (PlanStop): asked after every generation of arena's engine, it ends the plan as the time
// limit does, and a request that never stops leaves the plan as it is without one.
#include <gtest/gtest.h>

#include "support/example.hpp"

namespace arena {
namespace {

TEST(PlanStop, StopsAfterTheGenerationItSaysSoWithTheFrontSoFar) {
  const auto x = test::loadExample("examples/powerline.yaml", 60);
  int asked = 0;
  const PlanResult r = plan(x->problem, x->scenario.planner, {}, [&] { return ++asked == 7; });
  EXPECT_EQ(asked, 7);
  EXPECT_EQ(r.generations_run, 7);
  EXPECT_EQ(r.status, PlanStatus::time_limit);
  EXPECT_EQ(r.reason, "stopped on request after 7 of 60 generations");
  ASSERT_FALSE(r.pareto.empty());
  // What the time limit returns: evaluations of the first population and of 7 generations' offspring.
  EXPECT_EQ(r.evaluations, 8u * static_cast<std::size_t>(x->scenario.planner.population));
}

TEST(PlanStop, ARequestThatNeverStopsChangesNothing) {
  const auto x = test::loadExample("examples/powerline.yaml", 60);
  int progress_calls = 0, asked = 0;
  const PlanResult plain = plan(x->problem, x->scenario.planner);
  const PlanResult asking = plan(x->problem, x->scenario.planner, [&](const PlanProgress&) { ++progress_calls; },
                                 [&] { return ++asked < 0; });
  // Asked after generations 1 .. 59, not after the last; the progress every N_gen / 20 = 3 generations.
  EXPECT_EQ(asked, 59);
  EXPECT_EQ(progress_calls, 20);
  EXPECT_EQ(asking.status, PlanStatus::ok);
  EXPECT_EQ(asking.generations_run, 60);
  ASSERT_EQ(asking.pareto.size(), plain.pareto.size());
  for (std::size_t i = 0; i < plain.pareto.size(); ++i) EXPECT_EQ(asking.pareto[i].design, plain.pareto[i].design);
}

}  // namespace
}  // namespace arena
