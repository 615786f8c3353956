// The speed-dependent power model (beyond the paper): interpolation, fitting from flights at several speeds,
// and its effect on the energy-optimal speed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "arena/core/error.hpp"
#include "arena/power/power_model_fit.hpp"
#include "arena/power/speed_dependent_power_model.hpp"
#include "arena/power/synthetic_flights.hpp"
#include "arena/power/vehicle_profile.hpp"

namespace arena {
namespace {

QuadricPowerModel isotropic(double watts) { return QuadricPowerModel::fromAxisPowers({watts, watts, watts, watts, watts, watts}); }

// Speed in (0, v_max] minimising the energy per metre P(v̂, v) / v (energy = Σ P Δt with Δt = d / v), by
// brute force on a 1 mm/s grid.
double energyOptimalSpeed(const VehicleProfile& profile, const Vec3& direction) {
  double best_speed = 0.0, best = INFINITY;
  for (int i = 1; i <= static_cast<int>(std::lround(profile.max_speed * 1000)); ++i) {
    const double v = i / 1000.0;
    const double per_metre = profile.power(direction, v) / v;
    if (per_metre < best) best = per_metre, best_speed = v;
  }
  return best_speed;
}

TEST(SpeedDependent, InterpolatesLinearlyFromHoverThroughTheCruiseSpeedsAndHoldsAbove) {
  const SpeedDependentPowerModel m(100.0, {{3.0, isotropic(150)}, {1.0, isotropic(110)}});  // unsorted on purpose
  const Vec3 d(1, 0, 0);
  EXPECT_DOUBLE_EQ(m.power(d, 0.0), 100.0);
  EXPECT_DOUBLE_EQ(m.power(d, -1.0), 100.0);
  EXPECT_DOUBLE_EQ(m.power(d, 0.5), 105.0);   // halfway from hover to the 1 m/s quadric
  EXPECT_DOUBLE_EQ(m.power(d, 1.0), 110.0);
  EXPECT_DOUBLE_EQ(m.power(d, 2.0), 130.0);   // halfway between 110 and 150
  EXPECT_DOUBLE_EQ(m.power(d, 3.0), 150.0);
  EXPECT_DOUBLE_EQ(m.power(d, 7.0), 150.0);   // held above the highest cruise speed
  EXPECT_DOUBLE_EQ(m.power(Vec3::Zero(), 2.0), 100.0);
  EXPECT_TRUE(std::isnan(m.power(d, std::nan(""))));
  EXPECT_EQ(m.cruise().front().speed, 1.0);
  EXPECT_EQ(m.cruise().back().speed, 3.0);
}

TEST(SpeedDependent, InterpolatesEachDirectionOwnQuadric) {
  const auto slow = QuadricPowerModel::fromAxisPowers({100, 100, 100, 100, 140, 80});
  const auto fast = QuadricPowerModel::fromAxisPowers({200, 200, 200, 200, 300, 120});
  const SpeedDependentPowerModel m(90.0, {{2.0, slow}, {4.0, fast}});
  EXPECT_DOUBLE_EQ(m.power({0, 0, 1}, 3.0), 220.0);
  EXPECT_DOUBLE_EQ(m.power({0, 0, -1}, 3.0), 100.0);
  EXPECT_DOUBLE_EQ(m.power({0, 0, -1}, 1.0), 85.0);
}

TEST(SpeedDependent, RejectsBadConstruction) {
  EXPECT_THROW(SpeedDependentPowerModel(0.0, {{1.0, isotropic(1)}}), InvalidInput);
  EXPECT_THROW(SpeedDependentPowerModel(std::nan(""), {{1.0, isotropic(1)}}), InvalidInput);
  EXPECT_THROW(SpeedDependentPowerModel(10.0, {}), InvalidInput);
  EXPECT_THROW(SpeedDependentPowerModel(10.0, {{0.0, isotropic(1)}}), InvalidInput);
  try {
    SpeedDependentPowerModel(10.0, {{2.0, isotropic(1)}, {2.0, isotropic(2)}});
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("appears twice"), std::string::npos);
  }
}

TEST(SpeedDependent, EnergyOptimalSpeedMovesBelowVmaxOnAnAnalyticCase) {
  // Hover 100 W; isotropic 105, 120, 160, 230 W at 1, 2, 3, 4 m/s. P/v = 40 + 40/v falls on [2, 3] and
  // P/v = 70 - 50/v rises on [3, 4]: the energy per metre is smallest at 3 m/s (53.3 J/m).
  VehicleProfile profile;
  profile.max_speed = 4.0;
  profile.cruise_speed = 2.0;
  profile.power_model = isotropic(120);
  const Vec3 d(0.3, -0.5, 0.2);
  // The paper's model ignores speed: P/v = 120/v is smallest at v_max.
  EXPECT_DOUBLE_EQ(energyOptimalSpeed(profile, d), 4.0);
  profile.speed_dependent.emplace(
      100.0, std::vector<CruiseQuadric>{{1, isotropic(105)}, {2, isotropic(120)}, {3, isotropic(160)}, {4, isotropic(230)}});
  EXPECT_DOUBLE_EQ(energyOptimalSpeed(profile, d), 3.0);
  EXPECT_NEAR(profile.power(d, 3.0) / 3.0, 160.0 / 3.0, 1e-12);
}

TEST(SpeedDependent, FittedFromTheRotaryWingModelItPicksThatModelsMaximumRangeSpeed) {
  // Noise-free synthetic flights at 1 … 24 m/s (the 42 paper directions each) and one hover flight.
  const RotaryWingModel physics;
  SyntheticProtocol protocol = syntheticPreset("speeds");
  protocol.speeds = {1, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24};
  protocol.noise = 0.0;
  const std::vector<SteadyFlight> flights = synthesizeSteadyFlights(physics, protocol);
  // The paper's protocol at each speed: closed form on the six axis flights, exact on the axes.
  QuadricFitOptions axes;
  axes.axes_only = true;
  const SpeedDependentPowerModel model = fitSpeedDependentPowerModel(flights, std::nullopt, axes);
  ASSERT_EQ(model.cruise().size(), 13u);
  EXPECT_NEAR(model.hoverPower(), physics.steadyPower(Vec3::Zero()), 1e-9);
  EXPECT_NEAR(model.hoverPower(), 79.86 + 88.63, 1e-9);  // P0 + Pi at V = 0
  for (const auto& c : model.cruise())
    EXPECT_NEAR(c.model.power({1, 0, 0}), physics.horizontalPower(c.speed), 1e-9 * physics.horizontalPower(c.speed));

  // Oracle: the physics model's own maximum-range speed (smallest P(V)/V), by brute force.
  double physics_best = 0.0, best = INFINITY;
  for (int i = 1; i <= 24000; ++i) {
    const double v = i / 1000.0;
    if (physics.horizontalPower(v) / v < best) best = physics.horizontalPower(v) / v, physics_best = v;
  }
  EXPECT_NEAR(physics_best, 18.3, 0.05);

  VehicleProfile profile;
  profile.max_speed = 24.0;
  profile.cruise_speed = 2.0;
  profile.power_model = model.cruise()[1].model;  // the paper's quadric at 2 m/s
  const Vec3 forward(1, 0, 0);
  EXPECT_DOUBLE_EQ(energyOptimalSpeed(profile, forward), 24.0);  // speed-independent: always v_max
  profile.speed_dependent = model;
  const double optimal = energyOptimalSpeed(profile, forward);
  EXPECT_LT(optimal, 24.0);                          // the expected direction: slower than v_max
  // P is linear between the grid speeds, so P/v is smallest at a grid speed: 18 m/s, next to the physics' 18.3.
  EXPECT_DOUBLE_EQ(optimal, 18.0);
}

TEST(SpeedDependent, FitNamesTheSpeedGroupThatFailsAndNeedsAHoverPower) {
  SyntheticProtocol protocol = syntheticPreset("speeds");
  protocol.speeds = {2, 4};
  protocol.hover_flights = 0;
  std::vector<SteadyFlight> flights = synthesizeSteadyFlights(RotaryWingModel{}, protocol);
  try {
    fitSpeedDependentPowerModel(flights);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("no hover flight"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(fitSpeedDependentPowerModel(flights, 168.0));
  // Drop the 4 m/s descent: that group cannot be fitted, and the message says which group.
  flights.erase(std::remove_if(flights.begin(), flights.end(),
                               [](const SteadyFlight& f) { return f.speed() > 3 && f.direction().z() < -0.3; }),
                flights.end());
  try {
    fitSpeedDependentPowerModel(flights, 168.0);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()).rfind("speed group 4 m/s (", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("-z (descent)"), std::string::npos) << e.what();
  }
}

TEST(SpeedDependent, GroupsBySpeedAndAveragesHover) {
  std::vector<SteadyFlight> flights(5);
  flights[0].velocity = {2.0, 0, 0};
  flights[1].velocity = {0, 2.05, 0};
  flights[2].velocity = {0, 0, 4.0};
  flights[3].velocity = {0.01, 0, 0};  // hover
  flights[4].velocity = {0, 0, 0};     // hover
  for (auto& f : flights) f.power = 100;
  flights[3].power = 160, flights[3].duration = 1;
  flights[4].power = 170, flights[4].duration = 3;
  const auto groups = groupBySpeed(flights);
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_DOUBLE_EQ(groups[0].speed, 2.025);
  EXPECT_EQ(groups[1].flights.size(), 1u);
  EXPECT_DOUBLE_EQ(*meanHoverPower(flights), (160.0 + 3 * 170.0) / 4.0);
  flights[4].duration = 0;  // unknown: plain mean
  EXPECT_DOUBLE_EQ(*meanHoverPower(flights), 165.0);
  EXPECT_FALSE(meanHoverPower({flights[0]}).has_value());
}

}  // namespace
}  // namespace arena
