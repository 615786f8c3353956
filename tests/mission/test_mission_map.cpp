// The simulated mission on the real-map example (examples/powerline.yaml, map_test_3) with the example
// telemetry (examples/telemetry): the flown path is continuous in position, speed and direction, every
// flown trajectory passes the dense check, and the vote follows the risks (rising wind: more clearance than
// the calm vote on the same front; draining battery: shorter and cheaper). Reduced budgets (first plan 300
// generations, replans <= 150 with the early stop) keep it fast.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "arena/io/scenario_io.hpp"
#include "arena/io/telemetry_io.hpp"
#include "arena/mission/mission.hpp"
#include "arena/trajectory/nurbs_curve.hpp"

#include "support/example.hpp"

using namespace arena;

namespace {

using Example = arena::test::LoadedExample;

const Example& example() {
  static const std::unique_ptr<Example> e = arena::test::loadExample("examples/powerline.yaml", 300);
  return *e;
}

MissionResult fly(const std::string& telemetry, const VotingCoefficients& base,
                  SelectionMethod selection = SelectionMethod::arena) {
  const Example& e = example();
  MissionSettings s;
  s.replan_generations = 150;
  s.base_coefficients = base;
  s.selection = selection;
  return flyMission(e.problem, e.scenario.planner,
                    readTelemetry(std::string(ARENA_SOURCE_DIR) + "/examples/telemetry/" + telemetry), s);
}

/// How far a flown state can lie from the chord between the two rows of its trajectory's time table that
/// enclose it: the state at time t is the curve at the parameter interpolated linearly between the 2000 rows
/// (docs/mission.md), each row's chord flown at most at v_max by the time rule, and a curve leaves its chord over
/// a parameter interval of length Δu by at most Δu² max|P''| / 8 (P'' sampled 20 times per row).
double offChord(const Trajectory& trajectory) {
  constexpr int kRows = 2000;
  const NurbsCurve& curve = trajectory.curve();
  const double u0 = curve.firstParameter(), span = curve.lastParameter() - u0;
  double most = 0;
  for (int k = 0; k <= 20 * kRows; ++k)
    most = std::max(most, curve.derivatives(u0 + span * k / (20.0 * kRows), 2).row(2).head<3>().norm());
  const double du = span / (kRows - 1);
  return du * du * most / 8;
}

/// atan2(|a × b|, a · b): accurate for small angles, where acos of the normalised dot product cannot resolve
/// less than about 1e-6 degrees (one ulp below 1 is 1.5e-8 rad).
double angleDeg(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / 3.14159265358979323846;
}

}  // namespace

TEST(MissionOnMap, CalmFlightIsContinuousAndEveryFlownTrajectoryPassesTheDenseCheck) {
  const Example& e = example();
  const MissionResult m = fly("calm.csv", e.scenario.base_coefficients);
  ASSERT_TRUE(m.summary.arrived);
  ASSERT_GE(m.replans.size(), 3u);  // the 10 s period over a ~37 s flight
  EXPECT_LT((m.flown.front().position - e.problem.start.position).norm(), 1e-9);
  EXPECT_LT((m.flown.back().position - e.problem.goal.position).norm(), 1e-6);
  const double v_max = e.problem.limits.max_speed;
  std::vector<double> off_chord;  // per plan
  for (const MissionReplan& r : m.replans) off_chord.push_back(r.chosen ? offChord(r.chosen->trajectory) : 0.0);
  // No jump: consecutive states at most the distance flown in one control step at v_max apart, plus the flown
  // states' departure from their time table's chords at both ends of the step (offChord: 5e-5 to 2e-4 m on
  // these plans, against 0.2 m steps). Seeds 1-20 exceed v_max dt by at most 1.9e-5 m (step ratio 1 + 9.6e-5),
  // 37 % of this allowance.
  double worst_ratio = 0;
  for (std::size_t k = 1; k < m.flown.size(); ++k) {
    const double step = (m.flown[k].position - m.flown[k - 1].position).norm();
    const double step_dt = m.flown[k].t - m.flown[k - 1].t;
    const double allowed = v_max * step_dt * (1 + kLimitRounding) + 2 * off_chord.at(m.flown[k].plan);
    ASSERT_LE(step, allowed) << "t " << m.flown[k].t;
    ASSERT_TRUE(e.loaded.environment->pointFree(m.flown[k].position)) << "t " << m.flown[k].t;
    if (step_dt > 0) worst_ratio = std::max(worst_ratio, step / (v_max * step_dt));
  }
  int adopted = 0;
  for (std::size_t i = 0; i < m.replans.size(); ++i) {
    const MissionReplan& r = m.replans[i];
    SCOPED_TRACE("replan at t = " + std::to_string(r.t));
    ASSERT_TRUE(r.adopted) << r.reason;
    ++adopted;
    // Every flown trajectory passes the dense collision check (re-run here, independently of the planner).
    const TrajectoryMetrics check = denseCheck(r.chosen->trajectory, *e.loaded.environment, e.problem.energy,
                                               e.problem.limits, 2000);
    EXPECT_TRUE(check.collision_free);
    EXPECT_TRUE(check.within_bounds);
    EXPECT_LE(check.max_speed_mps, e.problem.limits.max_speed * (1 + 1e-9));
    if (i == 0) continue;
    EXPECT_GT(r.warm_designs, 0);
    // The new plan starts where the vehicle is, with its speed and its direction.
    const TrajectorySample s0 = r.chosen->trajectory.state(0.0);
    const auto before = std::find_if(m.flown.begin(), m.flown.end(), [&](const FlownState& f) { return f.t >= r.t - 1e-9; });
    ASSERT_NE(before, m.flown.end());
    EXPECT_LT((s0.position - before->position).norm(), 1e-9);
    EXPECT_NEAR(s0.speed, before->speed, 1e-9);
    ASSERT_GT(before->speed, 0.5);
    EXPECT_LT(angleDeg(s0.velocity, before->velocity), 1e-6);
    // And the step across the switch is an ordinary step.
    const auto after = before + 1;
    ASSERT_NE(after, m.flown.end());
    EXPECT_EQ(after->plan, static_cast<int>(i));
    // (before is the new plan's start, a row of its time table: one end off the chord, 1e-9 for its position.)
    EXPECT_LE((after->position - before->position).norm(),
              v_max * (after->t - before->t) * (1 + kLimitRounding) + off_chord[i] + 1e-9);
    EXPECT_LT(angleDeg(after->velocity, before->velocity), 10.0);
  }
  EXPECT_EQ(adopted, static_cast<int>(m.replans.size()));
  EXPECT_NEAR(m.summary.max_step_ratio, worst_ratio, 1e-12);  // the summary is the flown path's
}

// The paper's vote (selection: paper). On these fronts time and energy ranks coincide and the safety ranks are their reverse (docs/mission.md), so
// the vote picks an end of the front; base coefficients near the tipping point show both directions.
TEST(MissionOnMap, RisingWindChoosesMoreClearanceThanTheCalmVote) {
  const MissionResult m = fly("wind_rising.csv", {0.30, 0.45, 0.25}, SelectionMethod::paper);
  ASSERT_TRUE(m.summary.arrived);
  int windy = 0;
  double chosen_sum = 0, calm_sum = 0;
  for (const MissionReplan& r : m.replans) {
    if (!r.adopted) continue;
    SCOPED_TRACE("replan at t = " + std::to_string(r.t));
    // With k_S0 = 0.45, k_T0 = 0.30, k_E0 = 0.25 the safest end wins once WR > 0.4 (k_S > k_T + k_E).
    if (r.risks.wind > 0.45) {
      ++windy;
      EXPECT_GT(r.chosen->metrics.mean_clearance_m, r.calm_choice.mean_clearance_m);
      EXPECT_GT(r.coefficients.safety, r.coefficients.time + r.coefficients.energy);
      chosen_sum += r.chosen->metrics.mean_clearance_m;
      calm_sum += r.calm_choice.mean_clearance_m;
    }
  }
  EXPECT_GE(windy, 3);
  EXPECT_GT(chosen_sum / windy, calm_sum / windy);
}

TEST(MissionOnMap, DrainingBatteryChoosesShorterAndCheaperTrajectories) {
  const MissionResult m = fly("battery_draining.csv", {0.25, 0.55, 0.20}, SelectionMethod::paper);
  ASSERT_TRUE(m.summary.arrived);
  int drained = 0;
  for (const MissionReplan& r : m.replans) {
    if (!r.adopted) continue;
    SCOPED_TRACE("replan at t = " + std::to_string(r.t));
    // With k_S0 = 0.55, k_T0 = 0.25, k_E0 = 0.20 the calm vote picks the safest end; the fastest end wins once
    // BR > 0.1 / 0.8875 = 0.113.
    if (r.risks.battery > 0.15) {
      ++drained;
      EXPECT_LT(r.chosen->metrics.duration_s, r.calm_choice.duration_s);
      EXPECT_LT(r.chosen->metrics.energy_J, r.calm_choice.energy_J);
    }
  }
  EXPECT_GE(drained, 3);
  // The battery risk rises along the flight (the telemetry drains at 12 kW against ~3.3 kW planned).
  EXPECT_GT(m.flown.back().risks.battery, 0.9);
  EXPECT_LT(m.flown.front().risks.battery, 0.05);
}

TEST(MissionOnMap, GpsDegradationRaisesTheLocalizationRiskAndTheSafetyCoefficient) {
  const MissionResult m = fly("gps_degradation.csv", {1.0 / 3, 1.0 / 3, 1.0 / 3}, SelectionMethod::paper);
  ASSERT_TRUE(m.summary.arrived);
  ASSERT_GE(m.replans.size(), 4u);
  double previous = -1;
  for (const MissionReplan& r : m.replans) {
    EXPECT_GE(r.risks.localization, previous);  // the telemetry only degrades
    previous = r.risks.localization;
  }
  EXPECT_GT(m.replans.back().risks.localization, 0.8);
  EXPECT_GT(m.replans.back().coefficients.safety, m.replans.front().coefficients.safety);
}

// The arena selection (the default) in `arena mission` as a user runs it: the example at its own budgets
// (1000 generations, replans of 400 with the early stop), the four example telemetry files. Rising wind and
// degrading GPS fly at least the calm flight's minimum clearance, a draining battery no longer than it.
TEST(MissionOnMap, ArenaSelectionFliesSaferInWindAndGpsLossAndNoLongerOnALowBattery) {
  static const std::unique_ptr<Example> full = arena::test::loadExample("examples/powerline.yaml", 1000);
  const auto flyFull = [&](const std::string& telemetry) {
    MissionSettings s;  // the CLI's defaults: arena selection, replans of 400 generations
    return flyMission(full->problem, full->scenario.planner,
                      readTelemetry(std::string(ARENA_SOURCE_DIR) + "/examples/telemetry/" + telemetry), s);
  };
  const MissionResult calm = flyFull("calm.csv"), wind = flyFull("wind_rising.csv"),
                      gps = flyFull("gps_degradation.csv"), battery = flyFull("battery_draining.csv");
  for (const MissionResult* m : {&calm, &wind, &gps, &battery}) ASSERT_TRUE(m->summary.arrived);
  EXPECT_GE(wind.summary.min_clearance_m, calm.summary.min_clearance_m);
  EXPECT_GE(gps.summary.min_clearance_m, calm.summary.min_clearance_m);
  EXPECT_LE(battery.summary.duration_s, calm.summary.duration_s);
  // Each replan under a risk selects, on its own front, at least its calm choice's clearance (wind, GPS) or
  // at most its duration (battery): the selection's guarantee, seen in flight, on at least the first plan and
  // two replans of each flight (the 10 s period over a flight of more than 30 s).
  for (const MissionResult* m : {&wind, &gps, &battery}) {
    int adopted = 0;
    for (const MissionReplan& r : m->replans) adopted += r.adopted;
    EXPECT_GE(adopted, 3);
  }
  for (const MissionReplan& r : wind.replans)
    if (r.adopted) {
      EXPECT_GE(r.chosen->metrics.min_clearance_m, r.calm_choice.min_clearance_m) << "t " << r.t;
    }
  for (const MissionReplan& r : gps.replans)
    if (r.adopted) {
      EXPECT_GE(r.chosen->metrics.min_clearance_m, r.calm_choice.min_clearance_m) << "t " << r.t;
    }
  for (const MissionReplan& r : battery.replans)
    if (r.adopted) {
      EXPECT_LE(r.chosen->metrics.duration_s, r.calm_choice.duration_s) << "t " << r.t;
    }
  // The flown clearance is the path's own: no flown state is closer to an occupied voxel than the minimum.
  for (const FlownState& f : wind.flown)
    EXPECT_GE(full->loaded.environment->exactClearance(f.position, 10.0), wind.summary.min_clearance_m - 1e-9);
  // The replans keep alternatives: under rising wind most fronts span at least a metre of clearance.
  int spread = 0;
  for (const MissionReplan& r : wind.replans) spread += r.front_min_clearance_m[1] - r.front_min_clearance_m[0] >= 1.0;
  EXPECT_GE(spread, static_cast<int>(wind.replans.size()) / 2);
}
