// The 4D trajectory: the time rule, kinematics against finite differences, the design vector.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "arena/core/error.hpp"
#include "arena/trajectory/design_vector.hpp"
#include "arena/trajectory/time_parametrisation.hpp"
#include "arena/trajectory/trajectory.hpp"
#include "trajectory/acceleration_slope.hpp"

namespace arena {
namespace {

std::vector<ControlPoint> wavyPoints(std::uint64_t seed, int count) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-3, 3), speed(0.3, 2.0), weight(0.5, 2.0);
  std::vector<ControlPoint> pts(count);
  for (int i = 0; i < count; ++i) {
    pts[i].position = Vec3(5.0 * i, jitter(rng), 10 + jitter(rng));
    pts[i].speed = (i == 0 || i == count - 1) ? 0.0 : speed(rng);
    pts[i].weight = weight(rng);
  }
  return pts;
}

TEST(TimeRule, HandWorkedSegments) {
  EXPECT_DOUBLE_EQ(segmentDuration(3.0, 1.0, 2.0, 0.1), 2.0);   // 3 m at a mean of 1.5 m/s
  EXPECT_DOUBLE_EQ(segmentDuration(1.0, 0.0, 0.0, 0.1), 10.0);  // both ends at rest: the floor speed
  EXPECT_DOUBLE_EQ(segmentDuration(1.0, 0.0, 0.1, 0.1), 10.0);  // mean 0.05 < floor 0.1
  EXPECT_DOUBLE_EQ(segmentDuration(0.0, 0.0, 0.0, 0.1), 0.0);
}

TEST(TimeRule, StraightLineAtConstantSpeed) {
  // Collinear points, constant speed 2: duration = length / 2, acceleration 0.
  std::vector<ControlPoint> pts;
  for (int i = 0; i < 6; ++i) pts.push_back({Vec3(2.0 * i, 0, 0), 2.0, 1.0});
  const auto traj = Trajectory::fromControlPoints(3, pts);
  const auto s = traj.sample(200, 0.1);
  EXPECT_NEAR(s.length(), 10.0, 1e-9);
  EXPECT_NEAR(s.duration(), 5.0, 1e-9);
  for (const auto& x : s.samples) {
    EXPECT_NEAR(x.acceleration.norm(), 0.0, 1e-9);
    EXPECT_NEAR(x.velocity.x(), 2.0, 1e-9);
  }
}

TEST(TimeRule, FiniteForZeroEndSpeedsAndConvergent) {
  const auto traj = Trajectory::fromControlPoints(3, wavyPoints(11, 10));
  const double t50 = traj.sample(50, 0.1).duration();
  const double t2000 = traj.sample(2000, 0.1).duration();
  const double t8000 = traj.sample(8000, 0.1).duration();
  EXPECT_TRUE(std::isfinite(t50));
  // Converges as the samples get denser (the floored integral exists).
  EXPECT_LT(std::abs(t8000 - t2000), 0.01 * t2000);
}

TEST(Kinematics, AccelerationMatchesFiniteDifferencesOfVelocityInTime) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    for (int degree : {2, 3, 5}) {
      const auto traj = Trajectory::fromControlPoints(degree, wavyPoints(seed, 12));
      const auto dense = traj.sample(20001, 1e-9);
      double worst = 0.0, scale = 0.0;
      for (std::size_t j = 200; j + 200 < dense.samples.size(); j += 97) {
        const auto& a = dense.samples[j - 1];
        const auto& b = dense.samples[j + 1];
        const Vec3 fd = (b.velocity - a.velocity) / (b.t - a.t);
        worst = std::max(worst, (fd - dense.samples[j].acceleration).norm());
        scale = std::max(scale, dense.samples[j].acceleration.norm());
      }
      EXPECT_LT(worst, 0.01 * scale) << "seed " << seed << " degree " << degree;
    }
  }
}

TEST(Kinematics, AccelerationSlopeMatchesFiniteDifferences) {
  // P(u) and v(u) polynomials, whose derivatives are exact: d|a|²/du against central differences of
  // |pathAcceleration|², with no speed floor, and with a floor above the speed (the normal part at v_floor).
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> c(-3.0, 3.0);
  for (int trial = 0; trial < 400; ++trial) {
    const Vec3 p1(c(rng), c(rng), c(rng)), p2(c(rng), c(rng), c(rng)), p3(c(rng), c(rng), c(rng));
    const double v0 = 1.0 + std::abs(c(rng)), v1 = c(rng), v2 = c(rng);
    const double u = 0.1 + 0.8 * ((trial % 200) / 200.0), h = 1e-6;
    const double v = v0 + v1 * u + v2 * u * u;
    const double floor = trial < 200 ? 0.0 : std::abs(v) + 2.0;  // far enough above v(u ± h)
    // P = p1 u + p2 u² + p3 u³, v = v0 + v1 u + v2 u².
    const auto acc2 = [&](double w) {
      const Vec3 dP = p1 + 2 * w * p2 + 3 * w * w * p3, ddP = 2 * p2 + 6 * w * p3;
      return pathAcceleration(dP, ddP, v0 + v1 * w + v2 * w * w, v1 + 2 * v2 * w, floor).squaredNorm();
    };
    const Vec3 dP = p1 + 2 * u * p2 + 3 * u * u * p3, ddP = 2 * p2 + 6 * u * p3, dddP = 6 * p3;
    const double slope = detail::pathAccelerationSlope(dP, ddP, dddP, v, v1 + 2 * v2 * u, 2 * v2, floor);
    const double fd = (acc2(u + h) - acc2(u - h)) / (2 * h);
    EXPECT_NEAR(slope, fd, 1e-5 * (1.0 + std::abs(fd))) << "trial " << trial;
    EXPECT_NEAR(pathAccelerationSquaredNorm(dP.squaredNorm(), dP.cross(ddP).squaredNorm(), v, v1 + 2 * v2 * u, floor),
                acc2(u), 1e-9 * (1.0 + acc2(u)))
        << "trial " << trial;
  }
}

TEST(Kinematics, BelowTheSpeedFloorTheNormalPartIsTheFloors) {
  // P' = (1, 0, 0), P'' = (0, 2, 0): unit parametric speed, curvature 2. At v = 0.05, v' = 1 (dv/ds = 1) and a
  // floor of 0.1: tangential v dv/ds = 0.05, normal v_floor² κ = 0.02 (the curve's own reading: v² κ = 0.005).
  const Vec3 dP(1, 0, 0), ddP(0, 2, 0);
  const Vec3 floored = pathAcceleration(dP, ddP, 0.05, 1.0, 0.1);
  EXPECT_NEAR(floored.x(), 0.05, 1e-15);
  EXPECT_NEAR(floored.y(), 0.02, 1e-15);
  EXPECT_NEAR(pathAcceleration(dP, ddP, 0.05, 1.0, 0.0).y(), 0.005, 1e-15);
  EXPECT_NEAR(pathAccelerationSquaredNorm(1.0, 4.0, 0.05, 1.0, 0.1), 0.05 * 0.05 + 0.02 * 0.02, 1e-15);
  // Above the floor the floor does nothing.
  EXPECT_EQ(pathAcceleration(dP, ddP, 0.5, 1.0, 0.1), pathAcceleration(dP, ddP, 0.5, 1.0, 0.0));
}

TEST(Kinematics, VelocityIsSpeedAlongTheTangent) {
  const auto traj = Trajectory::fromControlPoints(3, wavyPoints(5, 8));
  for (double u : {0.1, 0.5, 0.9}) {
    const auto s = traj.state(u);
    EXPECT_NEAR(s.velocity.norm(), s.speed, 1e-12);
    const Eigen::MatrixXd d = traj.curve().derivatives(u, 1);
    EXPECT_NEAR(s.velocity.normalized().dot(Vec3(d.row(1).head<3>().transpose()).normalized()), 1.0, 1e-12);
  }
}

TEST(DesignVector, LayoutOfThePaper) {
  const DesignVectorLayout layout(12);
  EXPECT_EQ(layout.dimension(), 62u);  // 12 interior points x 5 + two end weights
  EXPECT_EQ(layout.interiorIndex(1), 1u);
  EXPECT_EQ(layout.interiorIndex(12), 56u);
  EXPECT_EQ(layout.goalWeightIndex(), 61u);
  const auto pts = wavyPoints(9, 14);
  const auto z = layout.encode(pts);
  EXPECT_DOUBLE_EQ(z[0], pts[0].weight);
  EXPECT_DOUBLE_EQ(z[1], pts[1].position.x());
  EXPECT_DOUBLE_EQ(z[4], pts[1].speed);
  EXPECT_DOUBLE_EQ(z[5], pts[1].weight);
  EXPECT_DOUBLE_EQ(z[61], pts[13].weight);
  const Waypoint start{pts.front().position, pts.front().speed}, goal{pts.back().position, pts.back().speed};
  const auto back = layout.decode(z.data(), start, goal);
  ASSERT_EQ(back.size(), pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_EQ(back[i].position, pts[i].position);
    EXPECT_EQ(back[i].speed, pts[i].speed);
    EXPECT_EQ(back[i].weight, pts[i].weight);
  }
}

TEST(DesignVector, Bounds) {
  const DesignVectorLayout layout(2);
  DesignBounds b;
  b.position = {Vec3(-1, -2, -3), Vec3(1, 2, 3)};
  std::vector<double> lo, hi;
  layout.bounds(b, lo, hi);
  const std::vector<double> elo = {0.5, -1, -2, -3, 0.1, 0.5, -1, -2, -3, 0.1, 0.5, 0.5};
  const std::vector<double> ehi = {2, 1, 2, 3, 2, 2, 1, 2, 3, 2, 2, 2};
  EXPECT_EQ(lo, elo);
  EXPECT_EQ(hi, ehi);
  b.min_speed = 0.0;
  EXPECT_THROW(layout.bounds(b, lo, hi), InvalidInput);
  EXPECT_THROW(DesignVectorLayout(0), InvalidInput);
}

TEST(TrajectoryInput, RejectsNegativeSpeedsAndWrongDimension) {
  auto pts = wavyPoints(1, 6);
  pts[2].speed = -1.0;
  EXPECT_THROW(Trajectory::fromControlPoints(3, pts), InvalidInput);
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(4, 3);
  EXPECT_THROW(Trajectory(NurbsCurve::clampedUniform(2, P, Eigen::VectorXd::Ones(4))), InvalidInput);
}

}  // namespace
}  // namespace arena

namespace arena {
namespace {

// fitControlPoints: samples of a curve with weights 1 and the fit's own knot vector are reproduced exactly
// (least squares recovers a curve of its own space), with or without the pinned second point; a weighted
// curve's samples are approximated closely; bad input is refused.
TEST(FitControlPoints, RecoversACurveOfItsOwnSpace) {
  std::vector<ControlPoint> truth = wavyPoints(9, 12);
  for (auto& p : truth) p.weight = 1.0;
  const Trajectory curve = Trajectory::fromControlPoints(3, truth);
  std::vector<ControlPoint> samples;
  for (const auto& s : curve.sample(200, 0.1).samples) samples.push_back({s.position, s.speed, 1.0});
  for (const bool pinned : {false, true}) {
    const std::vector<ControlPoint> fit =
        fitControlPoints(samples, 3, 12, pinned ? std::optional<Vec3>(truth[1].position) : std::nullopt);
    ASSERT_EQ(fit.size(), truth.size());
    for (std::size_t i = 0; i < fit.size(); ++i) {
      EXPECT_LT((fit[i].position - truth[i].position).norm(), 1e-9) << i;
      EXPECT_NEAR(fit[i].speed, truth[i].speed, 1e-9) << i;
      EXPECT_EQ(fit[i].weight, 1.0);
    }
  }
}

TEST(FitControlPoints, ApproximatesAWeightedCurveAndRefusesTooFewPoints) {
  const Trajectory curve = Trajectory::fromControlPoints(3, wavyPoints(4, 15));
  std::vector<ControlPoint> samples;
  for (const auto& s : curve.sample(400, 0.1).samples) samples.push_back({s.position, s.speed, 1.0});
  const Trajectory fitted = Trajectory::fromControlPoints(3, fitControlPoints(samples, 3, 15));
  double worst = 0;
  for (int k = 0; k <= 100; ++k) worst = std::max(worst, (fitted.state(k / 100.0).position - curve.state(k / 100.0).position).norm());
  EXPECT_LT(worst, 1.0);  // weights in [0.5, 2] on a 70 m curve: close (0.52 m), not exact
  EXPECT_LT((fitted.state(0).position - curve.state(0).position).norm(), 1e-12);  // the ends are kept
  EXPECT_LT((fitted.state(1).position - curve.state(1).position).norm(), 1e-12);
  EXPECT_THROW(fitControlPoints(std::vector<ControlPoint>(20), 3, 12), InvalidInput);  // 20 < 2 x 12
  EXPECT_THROW(fitControlPoints(std::vector<ControlPoint>(40), 12, 12), InvalidInput);
}

}  // namespace
}  // namespace arena
