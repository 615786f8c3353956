// NURBS curves: the rational quarter circle (The NURBS Book, Ex. 7.1), end-point interpolation,
// derivatives against finite differences, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "arena/core/error.hpp"
#include "arena/trajectory/nurbs_curve.hpp"

namespace arena {
namespace {

NurbsCurve quarterCircle() {
  Eigen::MatrixXd P(3, 2);
  P << 1, 0, 1, 1, 0, 1;
  Eigen::VectorXd w(3);
  w << 1, std::sqrt(0.5), 1;
  return NurbsCurve(2, {0, 0, 0, 1, 1, 1}, P, w);
}

TEST(Nurbs, QuarterCircleIsExact) {
  const auto c = quarterCircle();
  for (int i = 0; i <= 1000; ++i) {
    const double u = i / 1000.0;
    const Eigen::VectorXd p = c.point(u);
    EXPECT_NEAR(p.norm(), 1.0, 1e-12) << "u = " << u;
  }
  const Eigen::VectorXd mid = c.point(0.5);
  EXPECT_NEAR(mid[0], std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(mid[1], std::sqrt(0.5), 1e-12);
}

TEST(Nurbs, QuarterCircleDerivatives) {
  const auto c = quarterCircle();
  // C'(0) = (p / u_{p+1}) (w_1 / w_0) (P_1 - P_0) = 2 / sqrt(2) (0, 1).
  const Eigen::MatrixXd d0 = c.derivatives(0.0, 2);
  EXPECT_NEAR(d0(1, 0), 0.0, 1e-12);
  EXPECT_NEAR(d0(1, 1), std::sqrt(2.0), 1e-12);
  // On a circle the velocity is tangent and the normal acceleration is |C'|^2 / R towards the centre.
  for (double u : {0.1, 0.4, 0.77}) {
    const Eigen::MatrixXd d = c.derivatives(u, 2);
    const Eigen::Vector2d p = d.row(0), v = d.row(1), a = d.row(2);
    EXPECT_NEAR(p.dot(v), 0.0, 1e-12);
    const Eigen::Vector2d t = v.normalized();
    const Eigen::Vector2d a_normal = a - a.dot(t) * t;
    EXPECT_NEAR(a_normal.norm(), v.squaredNorm(), 1e-10);
    EXPECT_LT(a_normal.dot(p), 0.0);
  }
}

TEST(Nurbs, InterpolatesEndPointsAndMatchesFiniteDifferences) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> coord(-10, 10), weight(0.3, 3.0);
  for (int degree = 2; degree <= 5; ++degree) {
    const int count = degree + 5;
    Eigen::MatrixXd P(count, 4);
    Eigen::VectorXd w(count);
    for (int i = 0; i < count; ++i) {
      for (int d = 0; d < 4; ++d) P(i, d) = coord(rng);
      w[i] = weight(rng);
    }
    const auto c = NurbsCurve::clampedUniform(degree, P, w);
    EXPECT_NEAR((c.point(0.0) - P.row(0).transpose()).norm(), 0.0, 1e-12);
    EXPECT_NEAR((c.point(1.0) - P.row(count - 1).transpose()).norm(), 0.0, 1e-12);
    const double h = 1e-6;
    for (double u : {0.013, 0.25, 0.5, 0.71, 0.987}) {
      const Eigen::MatrixXd d = c.derivatives(u, 2);
      const Eigen::MatrixXd lo = c.derivatives(u - h, 1), hi = c.derivatives(u + h, 1);
      const Eigen::VectorXd fd1 = (hi.row(0) - lo.row(0)).transpose() / (2 * h);
      const Eigen::VectorXd fd2 = (hi.row(1) - lo.row(1)).transpose() / (2 * h);
      EXPECT_LT((d.row(1).transpose() - fd1).norm(), 1e-5 * (1 + fd1.norm())) << "degree " << degree << " u " << u;
      EXPECT_LT((d.row(2).transpose() - fd2).norm(), 1e-4 * (1 + fd2.norm())) << "degree " << degree << " u " << u;
    }
  }
}

TEST(Nurbs, UnitWeightsGiveTheBSplineWithinTheConvexHull) {
  Eigen::MatrixXd P(5, 1);
  P << 0, 1, 2, 3, 4;  // increasing control points: the curve stays in [0, 4] and increases (variation diminishing)
  const auto c = NurbsCurve::clampedUniform(3, P, Eigen::VectorXd::Ones(5));
  double previous = -1.0;
  for (int i = 0; i <= 100; ++i) {
    const double x = c.point(i / 100.0)[0];
    EXPECT_GE(x, 0.0);
    EXPECT_LE(x, 4.0);
    EXPECT_GT(x, previous);
    previous = x;
  }
}

TEST(Nurbs, RejectsBadInput) {
  Eigen::MatrixXd P(3, 2);
  P << 0, 0, 1, 1, 2, 0;
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(3);
  EXPECT_THROW(NurbsCurve::clampedUniform(3, P, ones), InvalidInput);  // degree >= number of points
  Eigen::VectorXd bad = ones;
  bad[1] = 0.0;
  try {
    NurbsCurve::clampedUniform(2, P, bad);
    FAIL() << "a zero weight was accepted";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("weights[1]"), std::string::npos) << e.what();
  }
  bad[1] = -1.0;
  EXPECT_THROW(NurbsCurve::clampedUniform(2, P, bad), InvalidInput);
  Eigen::MatrixXd nan = P;
  nan(2, 1) = std::nan("");
  try {
    NurbsCurve::clampedUniform(2, nan, ones);
    FAIL() << "NaN was accepted";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("control_points[2][1]"), std::string::npos) << e.what();
  }
  nan(2, 1) = INFINITY;
  EXPECT_THROW(NurbsCurve::clampedUniform(2, nan, ones), InvalidInput);
  EXPECT_THROW(NurbsCurve(2, {0, 0, 0, 1, 1}, P, ones), InvalidInput);  // too few knots
}

}  // namespace
}  // namespace arena
