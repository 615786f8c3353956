// Certifying that an arc keeps the robot radius from every voxel (arc_certification.hpp), on a model of the
// bounds it is given and on a real front member that the certification once failed.
#include <gtest/gtest.h>

#include <vector>

#include "arena/io/scenario_io.hpp"
#include "arena/objectives/dense_check.hpp"
#include "arena/trajectory/trajectory.hpp"
#include "../../src/objectives/arc_certification.hpp"

namespace arena {
namespace {

// A straight arc of 42 mm whose points all have an exact margin (clearance - radius) of 15 mm, while the
// cheap bound reads 1 um: the shape of a free arc 13 mm from a voxel, where the field's lower bound sits
// under the exact clearance. `exact` says whether the margin function honours the margin it is asked for.
struct ModelArc {
  double exact_margin = 0.015;
  double cheap_margin = 1e-6;
  bool exact = true;
  mutable std::vector<double> needs;
  Vec3 point(double u) const { return Vec3(0.042 * u, 0, 0); }
  double margin(const Vec3&, double need) const {
    needs.push_back(need);
    return exact && cheap_margin < need ? exact_margin : cheap_margin;
  }
  double certify(double ca, double cb) const {
    const auto at = [&](double u) { return point(u); };
    const auto margin_of = [&](const Vec3& x, double need) { return margin(x, need); };
    return detail::certifyArc(at, margin_of, 0.0, point(0.0), ca, 1.0, point(1.0), cb);
  }
};

TEST(ArcCertification, MidpointsAreExactWhereTheCheapBoundCannotCoverTheirHalf) {
  ModelArc arc;
  // Ends 21 and 16 mm: 37 mm < 1.05 x 42 mm, so the arc is bisected. The first kExactFromDepth midpoints are
  // asked for nothing and give the cheap 1 um; from there on a midpoint is asked for half of 1.05 x its arc
  // and, exact (15 mm), covers its halves with its neighbours.
  EXPECT_EQ(arc.certify(0.021, 0.016), 0.0);
  ASSERT_GT(arc.needs.size(), static_cast<std::size_t>(detail::kExactFromDepth));
  EXPECT_LT(arc.needs.size(), 12u);
  EXPECT_EQ(arc.needs[0], 0.0);
  // the third midpoint, at depth 2: a quarter of the arc, [0.25, 0.5] (the left quarter [0, 0.25] is covered
  // by the 21 mm end)
  EXPECT_DOUBLE_EQ(arc.needs[detail::kExactFromDepth], 0.5 * detail::kArcToChord * 0.042 / 4);
}

TEST(ArcCertification, CheapBoundsAloneLeaveTheSameArcUncertified) {
  ModelArc arc;
  arc.exact = false;  // what the margin functions did before: the cheap bound whenever it is positive
  EXPECT_EQ(arc.certify(0.021, 0.016), detail::kUncertifiedViolation);
  EXPECT_EQ(static_cast<int>(arc.needs.size()), detail::kMaxBisections);
}

TEST(ArcCertification, ACollidingMidpointIsReportedWithItsDepth) {
  ModelArc arc;
  arc.exact_margin = -0.004;  // the exact clearance 4 mm inside the radius
  EXPECT_DOUBLE_EQ(arc.certify(0.021, 0.016), 0.004);
}

TEST(ArcCertification, ARealFrontMemberThirteenMillimetresFromAVoxelPassesTheDenseCheck) {
  // A member of an env2 front (sensitivity kT=0.4,kS=0.6,kE=0.0/run=2 of the f76abde study, seed
  // 2738135327429724518) that the dense check rejected as "collision" at 2000 rows although its exact margin
  // is 12.9 mm at its closest (200,000 parameters), from an uncertified arc near u = 0.6436.
  const Scenario scenario = loadScenario(std::string(ARENA_SOURCE_DIR) + "/examples/env2/scenario.yaml");
  const LoadedEnvironment loaded = buildEnvironment(scenario);
  const std::vector<ControlPoint> points = {
      {{36.100000000000001, 18.699999999999999, 18}, 0, 0.99723820247726003},
      {{32.891278977443058, 18.451296611088878, 20.450276540564364}, 1.1437973467625704, 0.58591190837012452},
      {{45.052600857561671, 18.987827234418539, 14.452564428197649}, 1.9994211274953713, 1.6433851305387412},
      {{50.762620736381706, 18.47865651133414, 16.888635416733521}, 0.4272714379636175, 0.50503225030445609},
      {{50.544080871950001, 18.209757451194744, 15.638462792989754}, 1.996790466397262, 1.2206407557009289},
      {{59.020203354767681, 17.49367438564969, 16.30260474752059}, 1.3267227122680301, 0.96314017978619793},
      {{58.75675900209751, 17.199287365303157, 16.369989718647734}, 1.5562023593730527, 1.1025102442931574},
      {{61.150044535724, 16.617896362417017, 15.949631663409816}, 1.988586300846829, 1.2218516155065751},
      {{62.438866780520307, 15.816265729738854, 16.568536546051106}, 1.7734391045801561, 0.7365782175261496},
      {{76.036807582546174, 6.510890926748913, 7.1122418972432522}, 1.998727747479728, 0.72262456739590353},
      {{82.544456102503091, -21.442950634299102, 24.060546331221211}, 1.9990235297337873, 1.1300673814166886},
      {{82.431557932132051, -17.700311042088249, 27.213003997377172}, 1.9921151102117711, 0.99113444654487626},
      {{86.446491317856967, -19.642452613977269, 29.677103428242578}, 1.5807573812345472, 0.93740850953573529},
      {{86.726739637311937, -17.554944011072024, 30.490721292411113}, 1.9479821001894035, 1.0356238868270182},
      {{91.16353965958713, -18.457086823668789, 32.776857065511273}, 0.7959691404208058, 1.0209170069705202},
      {{90.599999999999994, -18.699999999999999, 32.399999999999999}, 0, 0.85245247704161964}};
  const Trajectory trajectory = Trajectory::fromControlPoints(3, points);
  const PlanningProblem problem = planningProblem(scenario, loaded.environment);
  for (int rows : {1000, 2000, 4000}) {
    const TrajectoryMetrics m = denseCheck(trajectory, *loaded.environment, problem.energy, problem.limits, rows);
    EXPECT_TRUE(m.collision_free) << rows << " rows";
    EXPECT_GT(m.min_clearance_m, loaded.environment->robotRadius() + 0.012) << rows << " rows";
    EXPECT_LT(m.min_clearance_m, loaded.environment->robotRadius() + 0.03) << rows << " rows";
  }
}

}  // namespace
}  // namespace arena
