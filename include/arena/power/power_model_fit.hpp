#pragma once
/// @file Fitting the paper's quadric power model (eqs. quadric_surface ... energy_cost, NOTES.md) from steady
/// flights, and the speed-dependent extension from flights at several speeds.
///
/// A steady flight along unit direction v̂ with mean power P is the point P v̂ of the quadric
///   a x² + b y² + c z² + g x + h y + k z + 1 = 0          (cross terms dropped, L = 1),
/// i.e. one equation linear in θ = (a, b, c, g, h, k):
///   [P² v_x², P² v_y², P² v_z², P v_x, P v_y, P v_z] · θ = -1.
/// - Exactly the six axis flights (±x, ±y, ±z, each exactly along its axis): the closed form per axis
///   a = -1/(P+ P-), g = (P+ - P-)/(P+ P-) (QuadricPowerModel::fromAxisPowers); the model returns the six
///   powers exactly. Six flights only near the axes (e.g. from a log) are solved exactly along their own
///   directions by the least-squares path instead.
/// - More flights: least squares. The linear (algebraic) solution above is the start; by default it is then
///   refined by Levenberg–Marquardt on the power residuals P(v̂_i; θ) - P_i in watts, which is what the
///   validation statistics and the energy objective see (the algebraic residual weights flights by P², not
///   by watts). Both give the exact coefficients on noise-free data from a quadric.
/// Inputs that cannot define a valid surface are rejected with the reason: fewer than six moving flights,
/// a half-axis with no flight near it (a "missing axis"), a rank-deficient set of directions, a non-positive
/// power, or a fitted surface with a, b or c >= 0 (then A = a v_x² + b v_y² + c v_z² >= 0 along some
/// direction, which has no unique positive power).

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "arena/power/quadric_power_model.hpp"
#include "arena/power/speed_dependent_power_model.hpp"
#include "arena/power/steady_flight.hpp"

namespace arena {

/// Residual minimised by the least-squares fit (more than the six axis flights).
enum class FitResidual {
  algebraic,  ///< Linear least squares on the quadric equation (the authors' script's choice).
  power,      ///< Power residuals in W, Levenberg–Marquardt from the algebraic solution (default).
};

struct QuadricFitOptions {
  /// Use only the six axis flights among the given ones (closed form), as the paper's protocol does.
  bool axes_only = false;
  FitResidual residual = FitResidual::power;
  /// Weight each flight by its duration when every flight has one (a longer steady segment gives a
  /// better mean); otherwise all weights are equal.
  bool weight_by_duration = true;
  /// A half-axis (+x, -x, +y, -y, +z, -z) counts as covered by a flight whose unit direction has a
  /// component >= this along it (0.5: within 60°). Every half-axis must be covered.
  double axis_coverage = 0.5;
};

struct QuadricFit {
  QuadricPowerModel model;
  std::string method;         ///< "closed form (six axis flights)" or "least squares (...)".
  std::size_t flight_count = 0;
  double rms_residual = 0.0;  ///< Root mean square of P(v̂_i) - P_i over the fitted flights, W.
  double max_residual = 0.0;  ///< Largest |P(v̂_i) - P_i|, W.
  int iterations = 0;         ///< Levenberg–Marquardt iterations (0 for the closed form / algebraic fit).
};

/// Default tolerance of the axis tests below: the sine of the angle between a flight's direction and the
/// axis (0.1: within 5.7°), loose enough for directions measured in flight logs, tight enough not to take
/// the paper's 22.5° directions for axes.
inline constexpr double kAxisTolerance = 0.1;

/// True if `direction` (need not be normalised) lies along one of the six half-axes within `tolerance`
/// (on the unit vector's other components, i.e. the sine of the angle to the axis).
bool isAxisDirection(const Vec3& direction, double tolerance = kAxisTolerance);
/// Index 0..5 (+x, -x, +y, -y, +z, -z) of an axis direction, or -1.
int halfAxisIndex(const Vec3& direction, double tolerance = kAxisTolerance);

/// The six axis flights among `flights` (within `tolerance` of an axis), in the order +x, -x, +y, -y, +z,
/// -z. Throws InvalidInput naming a missing half-axis, or one flown more than once.
std::vector<SteadyFlight> selectAxisFlights(const std::vector<SteadyFlight>& flights,
                                            double tolerance = kAxisTolerance);

/// Fits the quadric to moving flights (see the file comment). Throws InvalidInput saying why the flights
/// cannot define a valid surface; a hover flight (speed < kHoverSpeed) is rejected too (it has no direction).
QuadricFit fitQuadric(const std::vector<SteadyFlight>& flights, const QuadricFitOptions& options = {});

/// Steady flights at one cruise speed.
struct SpeedGroup {
  double speed = 0.0;  ///< Mean speed of the group, m/s, rounded to 1e-6.
  std::vector<SteadyFlight> flights;
};

/// Groups the moving flights by speed: sorted by speed, a new group starts where the gap to the previous
/// speed exceeds `relative_tolerance` of it (so 1.9 … 2.1 m/s in small steps stay one group, 22 and 24 m/s
/// do not). Hover flights are left out.
std::vector<SpeedGroup> groupBySpeed(const std::vector<SteadyFlight>& flights, double relative_tolerance = 0.05);

/// Mean power of the hover flights (duration-weighted when all have durations), or nullopt if none.
std::optional<double> meanHoverPower(const std::vector<SteadyFlight>& flights);

/// Fits one quadric per speed group and takes the hover power from the hover flights, or from
/// `hover_power` if given (it wins). Throws InvalidInput naming the speed group whose quadric cannot be
/// fitted, or when no hover power is available.
SpeedDependentPowerModel fitSpeedDependentPowerModel(const std::vector<SteadyFlight>& flights,
                                                     std::optional<double> hover_power = std::nullopt,
                                                     const QuadricFitOptions& options = {},
                                                     double relative_speed_tolerance = 0.05);

}  // namespace arena
