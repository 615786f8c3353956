// Validation as the paper does: hand-worked statistics, the synthetic 42-direction protocol (fit on the six
// axes, validate on the 36 others) against a brute-force oracle, the Bland–Altman plot and the trajectory
// comparison.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "arena/core/error.hpp"
#include "arena/power/power_model_fit.hpp"
#include "arena/power/power_validation.hpp"
#include "arena/power/synthetic_flights.hpp"

namespace arena {
namespace {

SteadyFlight flight(const Vec3& v, double power) {
  SteadyFlight f;
  f.velocity = v;
  f.power = power;
  return f;
}

std::size_t count(const std::string& haystack, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t pos = haystack.find(needle); pos != std::string::npos; pos = haystack.find(needle, pos + 1)) ++n;
  return n;
}

TEST(PowerValidation, HandWorkedStatistics) {
  // Model: 100 W everywhere. Measured 101, 102, 103 (validation) and 150 (fit, excluded from the statistics
  // but part of the full power range 101 … 150).
  const std::vector<SteadyFlight> flights = {flight({1, 0, 0}, 101), flight({0, 1, 0}, 102),
                                             flight({0, 0, 1}, 103), flight({1, 1, 0}, 150)};
  const PowerValidation v =
      validatePowerModel([](const Vec3&, double) { return 100.0; }, flights, {false, false, false, true});
  EXPECT_EQ(v.count, 3u);
  EXPECT_DOUBLE_EQ(v.mean_difference, 2.0);
  EXPECT_DOUBLE_EQ(v.sd_difference, 1.0);  // sample SD of 1, 2, 3
  EXPECT_DOUBLE_EQ(v.lower_limit, 2.0 - 1.96);
  EXPECT_DOUBLE_EQ(v.upper_limit, 2.0 + 1.96);
  EXPECT_DOUBLE_EQ(v.mean_absolute_error, 2.0);
  EXPECT_DOUBLE_EQ(v.rms_error, std::sqrt(14.0 / 3.0));
  EXPECT_DOUBLE_EQ(v.max_absolute_error, 3.0);
  EXPECT_DOUBLE_EQ(v.power_range, 49.0);
  EXPECT_DOUBLE_EQ(v.bias_percent_of_range, 200.0 / 49.0);
  EXPECT_TRUE(v.points[3].used_for_fit);
  EXPECT_DOUBLE_EQ(v.points[3].difference, 50.0);
  EXPECT_THROW(validatePowerModel([](const Vec3&, double) { return 1.0; }, flights, {true, true, true, false}),
               InvalidInput);
  EXPECT_THROW(validatePowerModel([](const Vec3&, double) { return 1.0; }, {}, {}), InvalidInput);
}

TEST(PowerValidation, PaperProtocolOnNoiseFreeSyntheticFlightsMatchesABruteForceOracle) {
  // The paper's protocol on the synthetic vehicle: 42 directions at 2 m/s, the closed form on the six axis
  // flights, validated on the 36 others.
  const RotaryWingModel physics;
  SyntheticProtocol protocol;
  protocol.noise = 0.0;
  const std::vector<SteadyFlight> flights = synthesizeSteadyFlights(physics, protocol);
  VehicleProfile profile;
  profile.power_model = fitQuadric(selectAxisFlights(flights)).model;
  const PowerValidation v = validateVehicleProfile(profile, flights);
  ASSERT_EQ(v.count, 36u);

  // Oracle: the quadric built by hand from the six physics axis powers, evaluated along each direction.
  const double h = physics.horizontalPower(2.0);
  const double up = physics.steadyPower({0, 0, 2}), down = physics.steadyPower({0, 0, -2});
  const double a = -1.0 / (h * h), c = -1.0 / (up * down), k = (up - down) / (up * down);
  double sum = 0, sum_abs = 0, lo = 1e9, hi = -1e9;
  std::vector<double> d;
  for (const Vec3& u : paperDirections()) {
    const double measured = physics.steadyPower(2.0 * u);
    lo = std::min(lo, measured), hi = std::max(hi, measured);
    if (isAxisDirection(u)) continue;
    const double A = a * (u.x() * u.x() + u.y() * u.y()) + c * u.z() * u.z(), B = k * u.z();
    const double model = (-B - std::sqrt(B * B - 4 * A)) / (2 * A);
    d.push_back(measured - model);
    sum += d.back();
    sum_abs += std::fabs(d.back());
  }
  const double mean = sum / 36;
  double var = 0;
  for (double x : d) var += (x - mean) * (x - mean);
  EXPECT_NEAR(v.mean_difference, mean, 1e-9);
  EXPECT_NEAR(v.sd_difference, std::sqrt(var / 35), 1e-9);
  EXPECT_NEAR(v.mean_absolute_error, sum_abs / 36, 1e-9);
  EXPECT_NEAR(v.power_range, hi - lo, 1e-9);

  // Plausibility against the physics: the quadric is exact on the axes and underestimates between them
  // (the physics model is "fuller" than the quadric), by about a watt at 2 m/s on a ~35 W range.
  EXPECT_NEAR(v.mean_difference, 0.95, 0.01);
  EXPECT_NEAR(v.sd_difference, 0.78, 0.01);
  EXPECT_NEAR(v.power_range, 34.47, 0.01);
  EXPECT_NEAR(v.mae_percent_of_range, 2.76, 0.01);
  EXPECT_GT(v.max_absolute_error, 2.0);
  EXPECT_LT(v.max_absolute_error, 2.2);
}

TEST(PowerValidation, PaperProtocolWithNoiseIsPlausible) {
  // With 2 W of noise per flight (seed 1), as `arena power synth --preset paper42 --seed 1 --noise 2`.
  SyntheticProtocol protocol;
  protocol.noise = 2.0;
  protocol.seed = 1;
  const std::vector<SteadyFlight> flights = synthesizeSteadyFlights(RotaryWingModel{}, protocol);
  VehicleProfile profile;
  profile.power_model = fitQuadric(selectAxisFlights(flights)).model;
  const PowerValidation v = validateVehicleProfile(profile, flights);
  EXPECT_EQ(v.count, 36u);
  // Noise on the 36 measurements (2 W) and on the six axis flights the model is built from, plus the
  // shape error (0.8 W SD): an SD of a few watts, a bias within a few watts of the noise-free +0.95 W.
  EXPECT_GT(v.sd_difference, 1.5);
  EXPECT_LT(v.sd_difference, 4.5);
  EXPECT_LT(std::fabs(v.mean_difference - 0.95), 3.0);
  EXPECT_GT(v.power_range, 30.0);
  EXPECT_LT(v.power_range, 45.0);
  EXPECT_LT(v.mae_percent_of_range, 10.0);
  EXPECT_NEAR(v.lower_limit, v.mean_difference - 1.96 * v.sd_difference, 1e-12);
  const std::string summary = validationSummary(v);
  EXPECT_NE(summary.find("validation flights:            36 (6 fit flight(s) excluded, 42 in the table)"),
            std::string::npos)
      << summary;
  EXPECT_NE(summary.find("11 W ± 118 W"), std::string::npos);
}

TEST(PowerValidation, BlandAltmanPlotShowsEveryValidationFlightAndTheFitFlights) {
  SyntheticProtocol protocol;
  const std::vector<SteadyFlight> flights = synthesizeSteadyFlights(RotaryWingModel{}, protocol);
  VehicleProfile profile;
  profile.power_model = fitQuadric(selectAxisFlights(flights)).model;
  const PowerValidation v = validateVehicleProfile(profile, flights);
  const plot::Plot p = blandAltmanPlot(v, "BA");
  std::size_t points = 0;
  for (const auto& s : p.series) points += s.x.size();
  EXPECT_EQ(points, 36u);
  std::size_t vertical = 0;
  for (const auto& l : p.lines) vertical += l.orientation == plot::ReferenceLine::vertical ? 1 : 0;
  EXPECT_EQ(vertical, 6u);
  const std::string svg = p.svg();
  EXPECT_NE(svg.find("mean difference"), std::string::npos);
  EXPECT_NE(svg.find("±1.96 SD limits"), std::string::npos);
  // 36 markers: diamonds (ascending), circles (horizontal), squares (descending), plus legend markers.
  EXPECT_GE(count(svg, "<polygon") + count(svg, "<circle") + count(svg, "<rect x"), 36u);
}

TEST(PowerValidation, TrajectoryComparisonIntegratesEnergy) {
  FlightLog log;
  log.source = "flat";
  for (int i = 0; i <= 100; ++i) log.samples.push_back({0.1 * i, Vec3(2, 0, 0), 150.0});
  VehicleProfile profile;
  profile.power_model = QuadricPowerModel::fromAxisPowers({140, 140, 140, 140, 160, 120});
  const TrajectoryComparison c = compareAlongLog(profile, log);
  EXPECT_NEAR(c.mean_difference, 10.0, 1e-9);
  EXPECT_NEAR(c.mean_absolute_error, 10.0, 1e-9);
  EXPECT_NEAR(c.measured_energy, 1500.0, 1e-9);  // 150 W for 10 s
  EXPECT_NEAR(c.model_energy, 1400.0, 1e-9);
  EXPECT_NEAR(c.smoothed_mean_absolute_error, 10.0, 1e-9);
  const auto plots = trajectoryPowerPlots(c, "t");
  ASSERT_EQ(plots.size(), 2u);
  EXPECT_EQ(plots[0].series.size(), 3u);
}

TEST(PowerValidation, MovingMeanIsCentredOnTheWindow) {
  FlightLog log;
  log.source = "steps";
  for (int i = 0; i < 10; ++i) log.samples.push_back({1.0 * i, Vec3(2, 0, 0), i < 5 ? 100.0 : 200.0});
  VehicleProfile profile;
  profile.power_model = QuadricPowerModel::fromAxisPowers({150, 150, 150, 150, 150, 150});
  const TrajectoryComparison c = compareAlongLog(profile, log, 2.0);  // samples t-1, t, t+1
  EXPECT_DOUBLE_EQ(c.measured_smoothed[0], 100.0);  // t = 0, 1
  EXPECT_DOUBLE_EQ(c.measured_smoothed[4], (100.0 + 100.0 + 200.0) / 3.0);
  EXPECT_DOUBLE_EQ(c.measured_smoothed[5], (100.0 + 200.0 + 200.0) / 3.0);
  EXPECT_DOUBLE_EQ(c.measured_smoothed[9], 200.0);
}

}  // namespace
}  // namespace arena
