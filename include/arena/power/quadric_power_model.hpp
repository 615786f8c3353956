#pragma once
/// @file The paper's steady-state power model (Sec. IV-A-3, eqs. quadric_surface ... energy_cost).

#include <array>
#include <cmath>

#include "arena/core/geometry.hpp"

namespace arena {

/// Steady electrical power (W) of the six axis flights at cruise speed: +x/-x (pitch), +y/-y (roll),
/// +z (ascent), -z (descent). The paper's power figures per vehicle fill these.
struct AxisPowers {
  double positive_x = 0, negative_x = 0;
  double positive_y = 0, negative_y = 0;
  double ascent = 0, descent = 0;
};

/// The quadric a x² + b y² + c z² + g x + h y + k z + 1 = 0 (cross terms dropped, L = 1). Along a unit
/// direction v̂ the power is the positive root t of A t² + B t + 1 = 0, A = a v_x² + b v_y² + c v_z²,
/// B = g v_x + h v_y + k v_z. A valid model has a, b, c < 0, so that A < 0 for every direction and the
/// positive root is unique.
class QuadricPowerModel {
 public:
  QuadricPowerModel() = default;
  /// Coefficients {a, b, c, g, h, k}. Throws InvalidInput unless finite with a, b, c < 0.
  explicit QuadricPowerModel(const std::array<double, 6>& coefficients);

  /// Closed form for the six axis flights: per axis a = -1/(P+ P-), g = (P+ - P-)/(P+ P-).
  /// Throws InvalidInput naming the axis if a power is not finite and positive.
  static QuadricPowerModel fromAxisPowers(const AxisPowers& powers);

  /// P(v̂) in W for a unit direction (eq. simplified_quadric_equation). `direction` need not be normalised;
  /// a zero vector returns the mean of the six axis powers (hover is not part of the paper's model).
  double power(const Vec3& direction) const;
  /// The same for a direction whose norm is known (> 0): without normalising, P = 2 |d| / (-B + sqrt(B² - 4 A))
  /// with A = a dx² + b dy² + c dz² and B = g dx + h dy + k dz (the root of power() scaled by |d|).
  double power(const Vec3& direction, double norm) const {
    if (!(norm > 0.0)) return hover_like_;
    const auto& c = coefficients_;
    const double A = c[0] * direction.x() * direction.x() + c[1] * direction.y() * direction.y() +
                     c[2] * direction.z() * direction.z();
    const double B = c[3] * direction.x() + c[4] * direction.y() + c[5] * direction.z();
    return 2.0 * norm / (-B + std::sqrt(B * B - 4.0 * A));
  }

  const std::array<double, 6>& coefficients() const { return coefficients_; }
  /// The six axis powers this model returns (exact for a model built by fromAxisPowers).
  AxisPowers axisPowers() const;

 private:
  std::array<double, 6> coefficients_{-1.0, -1.0, -1.0, 0.0, 0.0, 0.0};
  double hover_like_ = 1.0;
};

}  // namespace arena
