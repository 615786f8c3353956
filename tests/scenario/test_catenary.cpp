// The conductor's catenary: hand-worked sag, end points, the catenary equation, bad input.
#include "arena/scenario/catenary.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "arena/core/error.hpp"

namespace {

using arena::Vec3;
using arena::scenario::Catenary;

TEST(Catenary, LevelSpanHasTheHandWorkedSag) {
  // L = 100 m, a = 500 m: sag = a (cosh(L / 2a) - 1) = 500 (cosh(0.1) - 1) = 2.50208403...
  const double sag = 500.0 * (std::cosh(0.1) - 1.0);
  EXPECT_NEAR(sag, 2.5020840, 1e-7);
  const Catenary c = Catenary::throughPoints(Vec3(0, 0, 20), Vec3(100, 0, 20), sag);
  EXPECT_NEAR(c.parameter(), 500.0, 1e-6);
  EXPECT_EQ(c.point(0.0), Vec3(0, 0, 20));
  EXPECT_EQ(c.point(1.0), Vec3(100, 0, 20));
  EXPECT_NEAR(c.point(0.5).z(), 20.0 - sag, 1e-9);
  // Symmetric, and z(s) = 20 - sag + a (cosh((s - 50) / a) - 1).
  for (double t = 0.05; t < 1.0; t += 0.1) {
    EXPECT_NEAR(c.point(t).z(), c.point(1.0 - t).z(), 1e-9);
    const double s = 100.0 * t;
    EXPECT_NEAR(c.point(t).z(), 20.0 - sag + 500.0 * (std::cosh((s - 50.0) / 500.0) - 1.0), 1e-9);
  }
}

TEST(Catenary, InclinedSpanMeetsBothEndsTheSagAndTheCatenaryEquation) {
  const Vec3 a(10, -5, 12), b(10 + 60 * std::cos(0.3), -5 + 60 * std::sin(0.3), 31);
  const Catenary c = Catenary::throughPoints(a, b, 4.0);
  EXPECT_NEAR((c.point(0.0) - a).norm(), 0.0, 1e-12);
  EXPECT_NEAR((c.point(1.0) - b).norm(), 0.0, 1e-12);
  EXPECT_NEAR(0.5 * (a.z() + b.z()) - c.point(0.5).z(), 4.0, 1e-9);
  EXPECT_NEAR(c.span(), 60.0, 1e-12);
  // The horizontal path is the straight line between the ends.
  const Vec3 mid = c.point(0.37);
  EXPECT_NEAR(mid.x(), a.x() + 0.37 * (b.x() - a.x()), 1e-12);
  EXPECT_NEAR(mid.y(), a.y() + 0.37 * (b.y() - a.y()), 1e-12);
  // z'' = sqrt(1 + z'^2) / a along the span (central differences, h = 0.5 m).
  const double h = 0.5 / 60.0;
  for (double t = 0.1; t < 0.95; t += 0.1) {
    const double z0 = c.point(t - h).z(), z1 = c.point(t).z(), z2 = c.point(t + h).z();
    const double d1 = (z2 - z0) / (2 * 0.5), d2 = (z2 - 2 * z1 + z0) / (0.5 * 0.5);
    EXPECT_NEAR(d2, std::sqrt(1 + d1 * d1) / c.parameter(), 1e-5) << "t " << t;
  }
}

TEST(Catenary, SagZeroIsTheChordAndSagGrowsWithDecreasingParameter) {
  const Catenary straight = Catenary::throughPoints(Vec3(0, 0, 10), Vec3(50, 0, 20), 0.0);
  EXPECT_TRUE(std::isinf(straight.parameter()));
  EXPECT_NEAR(straight.point(0.3).z(), 13.0, 1e-12);
  double previous = INFINITY;
  for (const double sag : {0.5, 1.0, 3.0, 8.0, 20.0}) {
    const double a = Catenary::throughPoints(Vec3(0, 0, 40), Vec3(80, 0, 40), sag).parameter();
    EXPECT_LT(a, previous);
    previous = a;
  }
}

TEST(Catenary, SamplesKeepTheEndsAndAShortSpacing) {
  const Catenary c = Catenary::throughPoints(Vec3(0, 0, 30), Vec3(70, 10, 25), 5.0);
  const std::vector<Vec3> points = c.sample(0.125);
  EXPECT_EQ(points.front(), Vec3(0, 0, 30));
  EXPECT_EQ(points.back(), Vec3(70, 10, 25));
  for (std::size_t i = 1; i < points.size(); ++i) EXPECT_LE((points[i] - points[i - 1]).norm(), 0.125);
}

TEST(Catenary, BadInputNamesTheField) {
  try {
    Catenary::throughPoints(Vec3(0, 0, 10), Vec3(50, 0, 10), -1.0, "--sag");
    FAIL() << "a negative sag was accepted";
  } catch (const arena::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("--sag = -1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Catenary::throughPoints(Vec3(0, 0, 10), Vec3(50, 0, 10), NAN), arena::InvalidInput);
  EXPECT_THROW(Catenary::throughPoints(Vec3(3, 4, 10), Vec3(3, 4, 30), 1.0), arena::InvalidInput);  // vertical
  EXPECT_THROW(Catenary::throughPoints(Vec3(0, 0, 10), Vec3(50, 0, 10), 1e50), arena::InvalidInput);  // too deep
  EXPECT_THROW(Catenary::throughPoints(Vec3(0, 0, NAN), Vec3(50, 0, 10), 1.0), arena::InvalidInput);
}

}  // namespace
