// Certifying that an arc keeps the robot radius from every voxel (arc_certification.hpp), on a model of the
// bounds it is given, on a real front member that the certification once failed, and by the capsule around
// an arc's chord (its deviation bound against dense samples; grazing arcs; random curves in random maps
// against brute force).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <vector>

#include "arena/environment/environment.hpp"
#include "arena/io/scenario_io.hpp"
#include "arena/objectives/dense_check.hpp"
#include "arena/trajectory/trajectory.hpp"
#include "objectives/arc_certification.hpp"
#include "trajectory/curve_kernel.hpp"
#include "support/brute_force.hpp"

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
  // The arcs as the optimiser's evaluations see them (the estimated deviation), without a capsule.
  double ballDeviation(double, const Vec3&, double, const Vec3&, double chord) const {
    return 0.5 * (detail::kArcToChord - 1.0) * chord;
  }
  bool capsuleFree(double, const Vec3&, double, const Vec3&) const { return false; }
  double certify(double ca, double cb) const {
    const auto margin_of = [&](const Vec3& x, double need) { return margin(x, need); };
    return detail::certifyArc(*this, margin_of, 0.0, point(0.0), ca, 1.0, point(1.0), cb);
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

// A curve's span polynomials, with their storage, and the same curve as a NurbsCurve (A4.1, independent of
// the span polynomials) for the dense samples, where its weights are positive (NurbsCurve requires it).
struct Curve {
  std::shared_ptr<const BasisTable> table;
  std::vector<double> H, coefficients;
  std::vector<unsigned char> ready;
  std::unique_ptr<detail::SpanPolynomials> polynomials;
  std::optional<Trajectory> reference;
  Curve(int degree, const std::vector<ControlPoint>& points)
      : table(BasisTable::uniform(static_cast<int>(points.size()), degree, 2)),
        H(5 * points.size()) {
    if (std::all_of(points.begin(), points.end(), [](const ControlPoint& c) { return c.weight > 0.0; }))
      reference = Trajectory::fromControlPoints(degree, points);
    for (std::size_t i = 0; i < points.size(); ++i) detail::toHomogeneous(points[i], &H[5 * i]);
    coefficients.resize(detail::SpanPolynomials::coefficientCount(*table));
    ready.resize(detail::SpanPolynomials::spanCount(*table));
    polynomials = std::make_unique<detail::SpanPolynomials>(*table, H.data(), coefficients.data(), ready.data());
  }
  Vec3 at(double u) const { return detail::evaluatePosition(*polynomials, u); }
  Vec3 exact(double u) const { return reference.value().curve().point(u).head<3>(); }
  double deviationBound(double ua, double ub) const {
    return polynomials->chordDeviationBound(ua, ub, at(ua), at(ub));
  }
};

double distanceToSegment(const Vec3& x, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double t = d.squaredNorm() > 0 ? std::clamp((x - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  return (x - a - t * d).norm();
}

std::vector<ControlPoint> randomPoints(std::mt19937_64& rng, int count, double spread) {
  std::uniform_real_distribution<double> coord(-spread, spread), weight(0.5, 2.0);
  std::vector<ControlPoint> points(count);
  for (auto& c : points) c = {Vec3(coord(rng), coord(rng), coord(rng)), 1.0, weight(rng)};
  return points;
}

TEST(ChordDeviationBound, HoldsEveryDenseSampleOfRandomRationalArcsAndShrinksAsTheSquare) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 60; ++trial) {
    const int degree = 2 + trial % 4;
    const Curve curve(degree, randomPoints(rng, degree + 1 + trial % 7, 10.0));
    double ua = unit(rng), ub = unit(rng);
    if (ua > ub) std::swap(ua, ub);
    if (trial % 5 == 0) ub = std::min(1.0, ua + 1e-3);  // short arcs, inside one span
    const Vec3 pa = curve.at(ua), pb = curve.at(ub);
    const double bound = curve.deviationBound(ua, ub);
    ASSERT_TRUE(std::isfinite(bound));
    double deviation = 0.0;
    for (int k = 0; k <= 2000; ++k) {
      const double u = ua + (ub - ua) * k / 2000.0;
      deviation = std::max(deviation, distanceToSegment(curve.exact(u), pa, pb));
    }
    EXPECT_LE(deviation, bound + 1e-9) << "trial " << trial << " degree " << degree << " [" << ua << ", " << ub << "]";
    // Not vacuous: within a span the hull of a short arc hugs it (the bound of halves a quarter of the whole).
    if (trial % 5 == 0 && deviation > 1e-12) {
      EXPECT_LT(bound, 3.0 * deviation) << "trial " << trial;
      const double half = curve.deviationBound(ua, 0.5 * (ua + ub));
      EXPECT_LT(half, 0.3 * bound) << "trial " << trial;
    }
  }
}

TEST(ChordDeviationBound, IsZeroOnAStraightCurveAndInfiniteWithoutPositiveWeights) {
  // Collinear control points with unequal weights: the curve runs along the line, not at uniform speed.
  std::vector<ControlPoint> points;
  for (int i = 0; i < 6; ++i) points.push_back({Vec3(i, 2.0 * i, -i), 1.0, 0.5 + 0.3 * i});
  const Curve line(3, points);
  EXPECT_LT(line.deviationBound(0.0, 1.0), 1e-12);
  EXPECT_LT(line.deviationBound(0.13, 0.61), 1e-12);
  points[2].weight = -5.0;  // the design bounds keep weights positive; the bound must not trust a hull then
  const Curve negative(3, points);
  EXPECT_TRUE(std::isinf(negative.deviationBound(0.0, 1.0)));
}

// A wall of voxels x in [2, 2.5] (at 0.5 m) and a robot of radius 0.5: a straight arc along x = 3 + gap.
struct Wall {
  std::unique_ptr<Environment> env;
  Wall() {
    VoxelMap map;
    map.resolution = 0.5;
    for (int j = -12; j < 12; ++j)
      for (int k = -4; k < 4; ++k) map.occupied.emplace_back(4, j, k);
    EnvironmentSettings settings;
    settings.bounds = Box3{Vec3(-5, -8, -3), Vec3(8, 8, 3)};
    settings.robot_radius = 0.5;
    env = std::make_unique<Environment>(map, settings);
  }
  // Returns the certification of the arc (bounded deviations) and counts the margin queries.
  double certify(const Curve& curve, bool with_capsule, int& queries) const {
    queries = 0;
    const auto margin = [&](const Vec3& x, double need) {
      ++queries;
      return detail::clearanceMargin(*env, x, need);
    };
    const detail::CurveArcs<true> arcs(*env, *curve.polynomials);
    const Vec3 a = curve.at(0.0), b = curve.at(1.0);
    const double ca = margin(a, 0.0), cb = margin(b, 0.0);
    if (with_capsule) return detail::certifyArc(arcs, margin, 0.0, a, ca, 1.0, b, cb);
    return detail::certifyArc(WithoutCapsule{arcs}, margin, 0.0, a, ca, 1.0, b, cb);
  }
  struct WithoutCapsule {
    const detail::CurveArcs<true>& arcs;
    Vec3 point(double u) const { return arcs.point(u); }
    double ballDeviation(double ua, const Vec3& pa, double ub, const Vec3& pb, double chord) const {
      return arcs.ballDeviation(ua, pa, ub, pb, chord);
    }
    bool capsuleFree(double, const Vec3&, double, const Vec3&) const { return false; }
  };
};

Curve alongTheWall(double x) {
  std::vector<ControlPoint> points;
  for (int i = 0; i < 5; ++i) points.push_back({Vec3(x, -3.0 + 1.5 * i, 0.2), 1.0, 1.0});
  return Curve(3, points);
}

TEST(ArcCertification, TheCapsuleCertifiesAnArcGrazingAWallWithAFewQueries) {
  const Wall wall;
  // 6 m along the wall, 1 mm outside the radius: balls of 1 mm need about 3000 exact clearances.
  const Curve grazing = alongTheWall(3.001);
  int with = 0, without = 0;
  EXPECT_EQ(wall.certify(grazing, true, with), 0.0);
  EXPECT_EQ(wall.certify(grazing, false, without), 0.0);
  EXPECT_LT(with, 10);
  EXPECT_GT(without, 1000);
  // 0.1 mm: the balls give up at the finest bisection; the capsule still proves the arc free.
  const Curve closer = alongTheWall(3.0001);
  EXPECT_EQ(wall.certify(closer, true, with), 0.0);
  EXPECT_EQ(wall.certify(closer, false, without), detail::kUncertifiedViolation);
  // 1 mm inside the radius: a collision, with its depth, whatever the capsule.
  const Curve inside = alongTheWall(2.999);
  EXPECT_NEAR(wall.certify(inside, true, with), 1e-3, 1e-9);
}

TEST(ArcCertification, NeverCertifiesAnArcThatDenseSamplesFindInCollision) {
  // Random cubic arcs through random maps, each a whole curve (long and curved, where the estimate
  // kArcToChord fails): a certified arc keeps the radius at each of 4000 exact samples, and where a sample is
  // within the radius the certification reports a violation.
  std::mt19937_64 rng(11);
  int certified = 0, colliding = 0;
  for (int trial = 0; trial < 12; ++trial) {
    VoxelMap map = testing::randomMap(500 + trial, 0.5, -8, 8, 40);
    EnvironmentSettings settings;
    settings.bounds = Box3{Vec3::Constant(-4.0), Vec3::Constant(4.0)};
    settings.robot_radius = 0.3;
    const Environment env(map, settings);
    for (int n = 0; n < 40; ++n) {
      const Curve curve(3, randomPoints(rng, 4, 3.5));
      const auto margin = [&](const Vec3& x, double need) { return detail::clearanceMargin(env, x, need); };
      const detail::CurveArcs<true> arcs(env, *curve.polynomials);
      const Vec3 a = curve.at(0.0), b = curve.at(1.0);
      const double ca = margin(a, 0.0), cb = margin(b, 0.0);
      if (ca < 0.0 || cb < 0.0) continue;
      const double violation = detail::certifyArc(arcs, margin, 0.0, a, ca, 1.0, b, cb);
      double closest = std::numeric_limits<double>::infinity();
      for (int k = 0; k <= 4000; ++k) closest = std::min(closest, env.exactClearance(curve.exact(k / 4000.0), 10.0));
      if (violation == 0.0) {
        ++certified;
        EXPECT_GE(closest, settings.robot_radius - 1e-12) << "trial " << trial << " curve " << n;
      }
      if (closest < settings.robot_radius) {
        ++colliding;
        EXPECT_GT(violation, 0.0) << "trial " << trial << " curve " << n;
      }
    }
  }
  EXPECT_GT(certified, 20);  // both kinds occur
  EXPECT_GT(colliding, 20);
}

}  // namespace
}  // namespace arena
