#include "arena/power/quadric_power_model.hpp"

#include <cmath>
#include <string>

#include "arena/core/error.hpp"

namespace arena {
namespace {

// Positive root of A t² + B t + 1 = 0 for A < 0, written to avoid cancellation: t = 2 / (-B + sqrt(B² - 4A)).
double positiveRoot(double A, double B) {
  const double disc = B * B - 4.0 * A;
  return 2.0 / (-B + std::sqrt(disc));
}

}  // namespace

QuadricPowerModel::QuadricPowerModel(const std::array<double, 6>& coefficients) : coefficients_(coefficients) {
  static const char* names[6] = {"a", "b", "c", "g", "h", "k"};
  for (int i = 0; i < 6; ++i) requireFinite(coefficients_[i], std::string("power_model.") + names[i]);
  for (int i = 0; i < 3; ++i)
    require(coefficients_[i] < 0.0, std::string("power_model.") + names[i], coefficients_[i],
            "must be negative, or some direction has no positive power");
  const AxisPowers p = axisPowers();
  hover_like_ = (p.positive_x + p.negative_x + p.positive_y + p.negative_y + p.ascent + p.descent) / 6.0;
}

QuadricPowerModel QuadricPowerModel::fromAxisPowers(const AxisPowers& p) {
  const auto check = [](double value, const char* name) {
    require(std::isfinite(value) && value > 0.0, std::string("axis_powers.") + name, value,
            "a steady power must be a positive finite number of watts");
  };
  check(p.positive_x, "positive_x");
  check(p.negative_x, "negative_x");
  check(p.positive_y, "positive_y");
  check(p.negative_y, "negative_y");
  check(p.ascent, "ascent");
  check(p.descent, "descent");
  const auto quadratic = [](double plus, double minus) { return -1.0 / (plus * minus); };
  const auto linear = [](double plus, double minus) { return (plus - minus) / (plus * minus); };
  return QuadricPowerModel({quadratic(p.positive_x, p.negative_x), quadratic(p.positive_y, p.negative_y),
                            quadratic(p.ascent, p.descent), linear(p.positive_x, p.negative_x),
                            linear(p.positive_y, p.negative_y), linear(p.ascent, p.descent)});
}

double QuadricPowerModel::power(const Vec3& direction) const {
  const double norm2 = direction.squaredNorm();
  if (!(norm2 > 0.0)) return hover_like_;
  const Vec3 v = direction / std::sqrt(norm2);
  const auto& c = coefficients_;
  const double A = c[0] * v.x() * v.x() + c[1] * v.y() * v.y() + c[2] * v.z() * v.z();
  const double B = c[3] * v.x() + c[4] * v.y() + c[5] * v.z();
  return positiveRoot(A, B);
}

AxisPowers QuadricPowerModel::axisPowers() const {
  const auto& c = coefficients_;
  AxisPowers p;
  p.positive_x = positiveRoot(c[0], c[3]);
  p.negative_x = positiveRoot(c[0], -c[3]);
  p.positive_y = positiveRoot(c[1], c[4]);
  p.negative_y = positiveRoot(c[1], -c[4]);
  p.ascent = positiveRoot(c[2], c[5]);
  p.descent = positiveRoot(c[2], -c[5]);
  return p;
}

}  // namespace arena
