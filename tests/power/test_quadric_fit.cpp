// Fitting the paper's quadric (eqs. quadric_surface ... energy_cost): closed form on the six axis flights,
// least squares on more, and the inputs that cannot define a valid surface.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "arena/core/error.hpp"
#include "arena/power/power_model_fit.hpp"
#include "arena/power/synthetic_flights.hpp"

namespace arena {
namespace {

SteadyFlight flight(const Vec3& direction, double power, double speed = 2.0, const std::string& label = "") {
  SteadyFlight f;
  f.velocity = speed * direction.normalized();
  f.power = power;
  f.label = label;
  return f;
}

std::vector<SteadyFlight> axisFlights(const AxisPowers& p) {
  // Deliberately not in +x, -x, +y, ... order.
  return {flight({0, 0, -1}, p.descent), flight({1, 0, 0}, p.positive_x), flight({0, -1, 0}, p.negative_y),
          flight({0, 0, 1}, p.ascent),   flight({-1, 0, 0}, p.negative_x), flight({0, 1, 0}, p.positive_y)};
}

std::string errorOf(const std::vector<SteadyFlight>& flights) {
  try {
    fitQuadric(flights);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

void expectRelativeNear(double actual, double expected, double tolerance) {
  EXPECT_LE(std::fabs(actual - expected), tolerance * std::fabs(expected)) << actual << " vs " << expected;
}

TEST(QuadricFit, ClosedFormReturnsTheSixAxisPowersOfEachVehicle) {
  const std::vector<AxisPowers> vehicles = {
      {3102, 3102, 3102, 3102, 3475, 3080},  // LineDrone (authors' code)
      {482, 482, 482, 482, 578, 288},        // the authors' 2.65 kg drone
      {100, 250, 310, 97, 800, 20},          // asymmetric on every axis
  };
  for (const auto& p : vehicles) {
    const QuadricFit fit = fitQuadric(axisFlights(p));
    EXPECT_EQ(fit.method, "closed form (six axis flights)");
    const auto& m = fit.model;
    expectRelativeNear(m.power({1, 0, 0}), p.positive_x, 1e-9);
    expectRelativeNear(m.power({-1, 0, 0}), p.negative_x, 1e-9);
    expectRelativeNear(m.power({0, 1, 0}), p.positive_y, 1e-9);
    expectRelativeNear(m.power({0, -1, 0}), p.negative_y, 1e-9);
    expectRelativeNear(m.power({0, 0, 1}), p.ascent, 1e-9);
    expectRelativeNear(m.power({0, 0, -1}), p.descent, 1e-9);
    EXPECT_LT(fit.rms_residual, 1e-9 * p.ascent);
  }
}

TEST(QuadricFit, ClosedFormCoefficientsByHandForTheLineDrone) {
  // a = -1/(P+ P-), g = (P+ - P-)/(P+ P-) per axis: x and y symmetric, z 3475/3080 W.
  const auto c = fitQuadric(axisFlights({3102, 3102, 3102, 3102, 3475, 3080})).model.coefficients();
  expectRelativeNear(c[0], -1.0 / (3102.0 * 3102.0), 1e-15);
  expectRelativeNear(c[1], -1.0 / (3102.0 * 3102.0), 1e-15);
  expectRelativeNear(c[2], -1.0 / 10703000.0, 1e-15);  // 3475 × 3080
  EXPECT_EQ(c[3], 0.0);
  EXPECT_EQ(c[4], 0.0);
  expectRelativeNear(c[5], 395.0 / 10703000.0, 1e-15);
  // Along the 45° climb: A = (a + c)/2, B = k/√2, P = positive root of A t² + B t + 1, worked by hand.
  const double A = (c[0] + c[2]) / 2.0, B = c[5] / std::sqrt(2.0);
  const double expected = (-B - std::sqrt(B * B - 4 * A)) / (2 * A);
  const QuadricPowerModel model(c);
  expectRelativeNear(model.power({1, 0, 1}), expected, 1e-12);
  // The evaluator's form for a chord of known length (no normalisation) is the same power.
  expectRelativeNear(model.power(Vec3(3, 0, 3), std::sqrt(18.0)), expected, 1e-12);
  for (const Vec3& d : {Vec3(1, 2, -3), Vec3(-0.2, 0.1, 0.05), Vec3(0, 0, -7), Vec3(4, -1, 0.5)})
    expectRelativeNear(model.power(d, d.norm()), model.power(d), 1e-12);
  EXPECT_GT(expected, 3102.0);
  EXPECT_LT(expected, 3475.0);
}

TEST(QuadricFit, LeastSquaresRecoversTheCoefficientsOfNoiseFreeQuadricData) {
  const QuadricPowerModel truth = QuadricPowerModel::fromAxisPowers({3000, 2800, 3100, 3050, 3500, 2900});
  std::vector<SteadyFlight> flights;
  for (const Vec3& d : paperDirections()) flights.push_back(flight(d, truth.power(d)));
  ASSERT_EQ(flights.size(), 42u);
  for (FitResidual residual : {FitResidual::power, FitResidual::algebraic}) {
    QuadricFitOptions options;
    options.residual = residual;
    const QuadricFit fit = fitQuadric(flights, options);
    EXPECT_NE(fit.method.find("least squares"), std::string::npos);
    for (int i = 0; i < 6; ++i) expectRelativeNear(fit.model.coefficients()[i], truth.coefficients()[i], 1e-9);
    EXPECT_LT(fit.rms_residual, 1e-8);
  }
}

TEST(QuadricFit, PowerResidualFitBeatsTheAlgebraicOneInWattsOnNoisyData) {
  // Noisy flights of the synthetic physics model: the power-residual fit minimises the RMS in watts, so
  // its RMS cannot exceed the algebraic fit's (which minimises a P²-weighted residual instead).
  SyntheticProtocol protocol;
  protocol.noise = 3.0;
  protocol.seed = 7;
  const std::vector<SteadyFlight> flights = synthesizeSteadyFlights(RotaryWingModel{}, protocol);
  QuadricFitOptions algebraic;
  algebraic.residual = FitResidual::algebraic;
  const QuadricFit a = fitQuadric(flights, algebraic);
  const QuadricFit p = fitQuadric(flights);
  EXPECT_LE(p.rms_residual, a.rms_residual + 1e-12);
  EXPECT_GT(p.iterations, 0);
  EXPECT_LT(p.rms_residual, 5.0);  // noise 3 W plus the quadric's shape error, on ~165 W
}

TEST(QuadricFit, DurationsWeightTheFit) {
  // Two contradicting +x flights: the heavier one pulls the fitted +x power towards itself.
  std::vector<SteadyFlight> flights = axisFlights({100, 100, 100, 100, 120, 90});
  flights.push_back(flight({1, 0, 0}, 140));
  for (auto& f : flights) f.duration = 10;
  flights[1].duration = 1000;  // the 100 W +x flight
  const double heavy = fitQuadric(flights).model.power({1, 0, 0});
  flights[1].duration = 1;
  const double light = fitQuadric(flights).model.power({1, 0, 0});
  EXPECT_LT(std::fabs(heavy - 100.0), 1.0);
  EXPECT_GT(light, 135.0);
}

TEST(QuadricFit, MissingAxisIsRejectedWithItsName) {
  std::vector<SteadyFlight> flights;
  for (const Vec3& d : paperDirections())
    if (d.z() > -0.3) flights.push_back(flight(d, 3000));  // nothing flown downwards
  EXPECT_NE(errorOf(flights).find("no flight along -z (descent)"), std::string::npos) << errorOf(flights);
  // With exactly six flights, one of them doubled: the closed form names the missing half-axis.
  std::vector<SteadyFlight> six = axisFlights({1, 1, 1, 1, 1, 1});
  six[2] = flight({1, 0, 0}, 1);  // -y replaced by a second +x
  EXPECT_NE(errorOf(six).find("no flight along -y"), std::string::npos) << errorOf(six);
}

TEST(QuadricFit, NonPositivePowerHoverAndTooFewFlightsAreRejected) {
  std::vector<SteadyFlight> flights = axisFlights({3102, 3102, 3102, 3102, 3475, 3080});
  flights[3].power = 0.0;
  flights[3].label = "+z";
  EXPECT_EQ(errorOf(flights), "flight 4 (\"+z\"): power = 0 W: a steady electrical power must be positive");
  flights[3].power = -5.0;
  EXPECT_NE(errorOf(flights).find("power = -5 W"), std::string::npos);
  flights[3].power = std::nan("");
  EXPECT_NE(errorOf(flights).find("power = nan"), std::string::npos);
  flights[3] = flight({0, 0, 1}, 3475, 0.1);
  EXPECT_NE(errorOf(flights).find("is a hover"), std::string::npos);
  flights.pop_back();
  flights[3] = flight({0, 0, 1}, 3475);
  EXPECT_NE(errorOf(flights).find("at least six"), std::string::npos);
}

TEST(QuadricFit, SurfaceOpenAlongAnAxisIsRejected) {
  // z flights at 100 W and the xz diagonals (0.6, 0, ±0.8) at 130 W: along the diagonal 0.36 a P² + 0.64 c P²
  // + 1 = 0 with c = -1e-4 needs a = 0.0816 / 6084 > 0: a surface open along x.
  std::vector<SteadyFlight> flights = {flight({0, 1, 0}, 100), flight({0, -1, 0}, 100), flight({0, 0, 1}, 100),
                                       flight({0, 0, -1}, 100)};
  for (double sx : {0.6, -0.6})
    for (double sz : {0.8, -0.8}) flights.push_back(flight({sx, 0, sz}, 130));
  const std::string e = errorOf(flights);
  EXPECT_NE(e.find("the least-squares quadric has a = 1.34"), std::string::npos) << e;
  EXPECT_NE(e.find("A >= 0 along x"), std::string::npos) << e;
}

TEST(QuadricFit, RankDeficientDirectionsAreRejected) {
  // The eight octant diagonals cover every half-axis (components 0.577) but give a, b, c the same column.
  std::vector<SteadyFlight> flights;
  for (double x : {-1, 1})
    for (double y : {-1, 1})
      for (double z : {-1, 1}) flights.push_back(flight({x, y, z}, 3000 + 100 * z));
  EXPECT_NE(errorOf(flights).find("rank-deficient"), std::string::npos) << errorOf(flights);
}

TEST(QuadricFit, SelectAxisFlightsFindsThemInOrderAndRejectsDuplicates) {
  std::vector<SteadyFlight> flights;
  for (const Vec3& d : paperDirections()) flights.push_back(flight(d, 100 + 10 * d.x() + 20 * d.y() + 30 * d.z()));
  const auto axes = selectAxisFlights(flights);
  ASSERT_EQ(axes.size(), 6u);
  const double expected[6] = {110, 90, 120, 80, 130, 70};
  for (int i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(axes[i].power, expected[i]);
  flights.push_back(flight({0, 0, 1}, 131, 2.0, "again"));
  try {
    selectAxisFlights(flights);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("are both along +z (ascent)"), std::string::npos) << e.what();
  }
}

TEST(QuadricFit, AxesOnlyUsesTheSixAxisFlightsEvenWhenMeasuredSlightlyOffAxis) {
  const AxisPowers p{3102, 3102, 3102, 3102, 3475, 3080};
  std::vector<SteadyFlight> flights = axisFlights(p);
  for (const Vec3& d : paperDirections())
    if (!isAxisDirection(d)) flights.push_back(flight(d, 5000));  // far off the quadric: must be ignored
  QuadricFitOptions axes;
  axes.axes_only = true;
  const QuadricFit exact = fitQuadric(flights, axes);
  EXPECT_EQ(exact.method, "closed form (six axis flights)");
  EXPECT_NEAR(exact.model.power({0, 0, -1}), 3080.0, 3080e-9);
  // The same six flights flown 2° off their axes: solved exactly along the flown directions.
  const double e = std::tan(2.0 * 3.14159265358979 / 180.0);
  flights[0].velocity = Vec3(e, 0, -1).normalized() * 2.0;  // the descent
  const QuadricFit off = fitQuadric(flights, axes);
  EXPECT_EQ(off.flight_count, 6u);
  EXPECT_NEAR(off.model.power(flights[0].velocity), 3080.0, 3080e-9);
  EXPECT_LT(off.rms_residual, 1e-6);
}

TEST(QuadricFit, AxisDirectionsAreRecognised) {
  EXPECT_EQ(halfAxisIndex({0, 0, -3}), 5);
  EXPECT_EQ(halfAxisIndex({-2, 0, 0}), 1);
  EXPECT_EQ(halfAxisIndex({1, 1e-3, 0}), 0);          // within 5.7° (a measured direction)
  EXPECT_EQ(halfAxisIndex({1, 1e-3, 0}, 1e-6), -1);
  EXPECT_EQ(halfAxisIndex({1, 0.2, 0}), -1);
  EXPECT_EQ(halfAxisIndex({0, 0, 0}), -1);
  EXPECT_TRUE(isAxisDirection({0, 5, 1e-8}));
}

}  // namespace
}  // namespace arena
