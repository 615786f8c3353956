// Values in error messages: the shortest decimal that reads back as the same number.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>

#include "arena/core/error.hpp"
#include "arena/core/geometry.hpp"

namespace arena {
namespace {

TEST(ShortestDecimal, PrintsWhatTheUserWroteAndReadsBackExactly) {
  EXPECT_EQ(shortestDecimal(0.3), "0.3");
  EXPECT_EQ(shortestDecimal(0.4), "0.4");
  EXPECT_EQ(shortestDecimal(2.0), "2");
  EXPECT_EQ(shortestDecimal(-17.25), "-17.25");
  EXPECT_EQ(shortestDecimal(1e300), "1e+300");
  EXPECT_EQ(shortestDecimal(0.1 + 0.2), "0.30000000000000004");  // not 0.3: that is another double
  EXPECT_EQ(shortestDecimal(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(shortestDecimal(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(shortestDecimal(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(shortestDecimal(std::nan("")).find("nan"), 0u);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> exponent(-300.0, 300.0), mantissa(-10.0, 10.0);
  for (int i = 0; i < 10000; ++i) {
    const double x = mantissa(rng) * std::pow(10.0, exponent(rng));
    const std::string text = shortestDecimal(x);
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), x) << text;
  }
}

TEST(Describe, NumbersVectorsAndTheRest) {
  EXPECT_EQ(describe(0.3), "0.3");
  EXPECT_EQ(describe(0.3f), "0.3");  // as a float
  EXPECT_EQ(shortestDecimal(40.0), "40");
  EXPECT_EQ(shortestDecimal(1e7), "10000000");
  EXPECT_EQ(shortestDecimal(1.5e17), "1.5e+17");
  EXPECT_EQ(describe(42), "42");
  EXPECT_EQ(describe(std::string("abc")), "abc");
  EXPECT_EQ(describe(Vec3(30.9, 17.3, -0.5).transpose()), "30.9 17.3 -0.5");
  EXPECT_EQ(toString(Vec3(0.1, 2, 1e-7)), "(0.1, 2, 1e-07)");
  EXPECT_EQ(toString(Box3{Vec3(0, 0, 0), Vec3(40, 20.5, 0.3)}), "[(0, 0, 0), (40, 20.5, 0.3)]");
  try {
    require(false, "robot_radius", 0.4, "too large");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "robot_radius = 0.4: too large");
  }
}

}  // namespace
}  // namespace arena
