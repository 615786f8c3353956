// The synthetic flight generator: the published rotary-wing model, the climb/descent term, the noise, and
// the paper's 42 directions.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "arena/core/error.hpp"
#include "arena/power/synthetic_flights.hpp"

#include "support/other_process.hpp"

namespace arena {
namespace {

TEST(Synthetic, ZengModelAtHandWorkedSpeeds) {
  const RotaryWingModel m;
  EXPECT_NEAR(m.horizontalPower(0.0), 79.86 + 88.63, 1e-12);
  // V = 10 m/s by hand: P0 (1 + 300/14400) = 81.5238; induced sqrt(sqrt(1 + 10^4/(4·4.03^4)) - 100/(2·4.03²))
  // = sqrt(3.23699 - 3.07864) = 0.39793 → 35.268; parasite 0.5·0.6·1.225·0.05·0.503·1000 = 9.2424.
  EXPECT_NEAR(m.horizontalPower(10.0), 81.5238 + 35.268 + 9.2424, 0.01);
  // Its minimum-power speed is near 10.2 m/s (brute force on 1 cm/s).
  double best_v = 0, best = 1e9;
  for (int i = 0; i <= 3000; ++i)
    if (m.horizontalPower(i / 100.0) < best) best = m.horizontalPower(i / 100.0), best_v = i / 100.0;
  EXPECT_NEAR(best_v, 10.2, 0.05);
  EXPECT_NEAR(best, 126.0, 0.05);
}

TEST(Synthetic, ClimbAndDescentFollowMomentumTheory) {
  const RotaryWingModel m;
  const double x = 2.0 / (2 * 4.03);
  const double ideal = 88.63 * (x + std::sqrt(x * x + 1) - 1);  // 24.68 W at 2 m/s
  EXPECT_NEAR(ideal, 24.68, 0.01);
  EXPECT_NEAR(m.verticalPowerChange(2.0), ideal, 1e-12);
  // For small climb rates ΔP ≈ Pi v_z / (2 v0) (= 1.1 W v_z / 2 with Zeng's induced-power factor).
  EXPECT_NEAR(m.verticalPowerChange(0.01), 88.63 * 0.01 / (2 * 4.03), 1e-4);
  // Descent: half of the ideal (continued) reduction by default; none with descent_recovery = 0.
  const double y = -2.0 / (2 * 4.03);
  EXPECT_NEAR(m.verticalPowerChange(-2.0), 0.5 * 88.63 * (y + std::sqrt(y * y + 1) - 1), 1e-12);
  RotaryWingModel none = m;
  none.descent_recovery = 0.0;
  EXPECT_EQ(none.verticalPowerChange(-2.0), 0.0);
  // Climbing costs more than descending saves, and the total is additive.
  EXPECT_GT(m.verticalPowerChange(2.0), -m.verticalPowerChange(-2.0));
  EXPECT_NEAR(m.steadyPower({1.2, -1.6, 1.0}), m.horizontalPower(2.0) + m.verticalPowerChange(1.0), 1e-12);
  // Accelerating adds the kinetic-energy rate m a·v.
  EXPECT_NEAR(m.power({2, 0, 0}, {1, 0, 0}) - m.steadyPower({2, 0, 0}), m.mass_kg * 2.0, 1e-12);
}

TEST(Synthetic, PaperDirectionsAreTheAuthorsFortyTwo) {
  const auto dirs = paperDirections();
  ASSERT_EQ(dirs.size(), 42u);
  int axes = 0;
  std::set<std::vector<long>> unique;
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    EXPECT_NEAR(dirs[i].norm(), 1.0, 1e-15);
    if (i % 2 == 1) {
      EXPECT_EQ(dirs[i], -dirs[i - 1]);  // each followed by its opposite
    }
    const int zeros = (dirs[i].array() == 0.0).count();
    axes += zeros == 2 ? 1 : 0;
    unique.insert({std::lround(dirs[i].x() * 1e6), std::lround(dirs[i].y() * 1e6), std::lround(dirs[i].z() * 1e6)});
  }
  EXPECT_EQ(axes, 6);
  EXPECT_EQ(unique.size(), 42u);
  // Three vectors of the authors' testbench list (SAFiRLab/ARENA test_infos.yaml, speed 2 m/s), halved.
  for (const Vec3& authors : {Vec3(0.292893, 0.707107, 1.847759), Vec3(-1.306563, -0.541196, -1.414214),
                              Vec3(1.707107, 0.707107, 0.765367)}) {
    bool found = false;
    for (const Vec3& d : dirs) found = found || (2.0 * d - authors).norm() < 1e-5;
    EXPECT_TRUE(found) << authors.transpose();
  }
}

TEST(Synthetic, SphereDirectionsAreSymmetric) {
  const auto dirs = sphereDirections();
  ASSERT_EQ(dirs.size(), 114u);
  for (const Vec3& d : dirs) {
    for (const Vec3& mirror : {Vec3(-d.x(), d.y(), d.z()), Vec3(d.x(), -d.y(), d.z()), Vec3(d.x(), d.y(), -d.z())}) {
      bool found = false;
      for (const Vec3& e : dirs) found = found || (e - mirror).norm() < 1e-12;
      EXPECT_TRUE(found) << d.transpose();
    }
  }
}

TEST(Synthetic, NoiseIsSeededAndGaussian) {
  GaussianNoise a(42), b(42), c(43);
  double sum = 0, sum2 = 0;
  bool differs = false;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double x = a(2.0);
    EXPECT_EQ(x, b(2.0));
    differs = differs || x != c(2.0);
    sum += x;
    sum2 += x * x;
  }
  EXPECT_TRUE(differs);
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.05);  // 3.5 standard errors (2/√20000 = 0.014)
  EXPECT_NEAR(sd, 2.0, 0.04);
}

TEST(Synthetic, SteadyFlightsFollowTheModelUpToTheirNoise) {
  SyntheticProtocol p;
  p.noise = 0.0;
  const RotaryWingModel m;
  const auto exact = synthesizeSteadyFlights(m, p);
  ASSERT_EQ(exact.size(), 42u);
  for (const auto& f : exact) {
    EXPECT_DOUBLE_EQ(f.power, m.steadyPower(f.velocity));
    EXPECT_NEAR(f.speed(), 2.0, 1e-12);
    EXPECT_EQ(f.duration, 14.0);
  }
  EXPECT_EQ(exact[0].label, "+z");
  p.noise = 2.0;
  const auto noisy = synthesizeSteadyFlights(m, p);
  ASSERT_EQ(noisy.size(), exact.size());
  double sum2 = 0;
  std::string powers;
  for (std::size_t i = 0; i < noisy.size(); ++i) {
    sum2 += std::pow(noisy[i].power - exact[i].power, 2);
    powers += test::exactly(noisy[i].power) + "\n";
  }
  EXPECT_NEAR(std::sqrt(sum2 / 42), 2.0, 0.7);
  const SyntheticProtocol speeds = syntheticPreset("speeds");
  EXPECT_EQ(synthesizeSteadyFlights(m, speeds).size(), 114u * 11u + 1u);
  EXPECT_THROW(syntheticPreset("nope"), InvalidInput);
  // The noise is the seed's: the same powers in a fresh process.
  if (test::reportToParent(powers)) return;
  EXPECT_EQ(test::sameTestInAnotherProcess(), powers);
}

TEST(Synthetic, LogFollowsTheKeyframes) {
  const RotaryWingModel m;
  const std::vector<VelocityKeyframe> k = {{0, {0, 0, 0}}, {1, {2, 0, 0}}, {11, {2, 0, 0}}};
  const SyntheticLog s = synthesizeFlightLog(m, k, 10.0, 0.0, 0.0, 1);
  ASSERT_EQ(s.log.samples.size(), 111u);
  EXPECT_DOUBLE_EQ(s.log.samples[5].velocity.x(), 1.0);       // halfway up the ramp
  EXPECT_DOUBLE_EQ(s.log.samples[5].power, m.steadyPower({1, 0, 0}) + m.mass_kg * 2.0 * 1.0);
  EXPECT_DOUBLE_EQ(s.log.samples[50].power, m.steadyPower({2, 0, 0}));
  EXPECT_EQ(s.voltages.front(), 25.2);
  EXPECT_LT(s.voltages.back(), 25.2);
  EXPECT_NEAR(s.log.samples.back().t, 11.0, 1e-9);
}

}  // namespace
}  // namespace arena
