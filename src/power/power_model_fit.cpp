#include "arena/power/power_model_fit.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <sstream>

#include <Eigen/Dense>

#include "arena/core/error.hpp"

namespace arena {
namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

const char* const kAxisNames[6] = {"+x", "-x", "+y", "-y", "+z (ascent)", "-z (descent)"};

std::string flightName(const std::vector<SteadyFlight>& flights, std::size_t i) {
  std::string name = "flight " + std::to_string(i + 1);
  if (!flights[i].label.empty()) name += " (\"" + flights[i].label + "\")";
  return name;
}

// Terms of the quadric equation at the point t v̂: [v_x² t², v_y² t², v_z² t², v_x t, v_y t, v_z t].
Vec6 terms(const Vec3& v, double t) {
  Vec6 phi;
  phi << v.x() * v.x() * t * t, v.y() * v.y() * t * t, v.z() * v.z() * t * t, v.x() * t, v.y() * t, v.z() * t;
  return phi;
}

// Positive root of A t² + B t + 1 = 0 (eq. simplified_quadric_equation) for A < 0, without cancellation;
// also returns sqrt(B² - 4A) = -(2 A t + B), the derivative of the quadric along the ray.
double modelPower(const Vec6& theta, const Vec3& v, double* sqrt_disc = nullptr) {
  const double A = theta[0] * v.x() * v.x() + theta[1] * v.y() * v.y() + theta[2] * v.z() * v.z();
  const double B = theta[3] * v.x() + theta[4] * v.y() + theta[5] * v.z();
  const double s = std::sqrt(B * B - 4.0 * A);
  if (sqrt_disc) *sqrt_disc = s;
  return 2.0 / (-B + s);
}

bool closedSurface(const Vec6& theta) { return theta[0] < 0.0 && theta[1] < 0.0 && theta[2] < 0.0; }

void checkFlights(const std::vector<SteadyFlight>& flights) {
  for (std::size_t i = 0; i < flights.size(); ++i) {
    const auto& f = flights[i];
    if (!f.velocity.allFinite())
      throw InvalidInput(flightName(flights, i) + ": velocity is not finite");
    if (!(std::isfinite(f.power) && f.power > 0.0))
      throw InvalidInput(flightName(flights, i) + ": power = " + describe(f.power) +
                         " W: a steady electrical power must be positive");
    if (f.isHover())
      throw InvalidInput(flightName(flights, i) + ": speed " + describe(f.speed()) + " m/s is a hover (below " +
                         describe(kHoverSpeed) + " m/s): it has no direction to fit the quadric with");
  }
}

}  // namespace


int halfAxisIndex(const Vec3& direction, double tolerance) {
  const double norm = direction.norm();
  if (!(norm > 0.0) || !std::isfinite(norm)) return -1;
  const Vec3 v = direction / norm;
  for (int axis = 0; axis < 3; ++axis) {
    const double others = std::sqrt(std::max(0.0, 1.0 - v[axis] * v[axis]));
    if (others <= tolerance) return 2 * axis + (v[axis] > 0.0 ? 0 : 1);
  }
  return -1;
}

bool isAxisDirection(const Vec3& direction, double tolerance) { return halfAxisIndex(direction, tolerance) >= 0; }

std::vector<SteadyFlight> selectAxisFlights(const std::vector<SteadyFlight>& flights, double tolerance) {
  std::array<int, 6> found;
  found.fill(-1);
  for (std::size_t i = 0; i < flights.size(); ++i) {
    if (flights[i].isHover()) continue;
    const int h = halfAxisIndex(flights[i].velocity, tolerance);
    if (h < 0) continue;
    if (found[h] >= 0)
      throw InvalidInput(flightName(flights, i) + " and " + flightName(flights, std::size_t(found[h])) +
                         " are both along " + kAxisNames[h] + ": the closed form takes one flight per half-axis");
    found[h] = static_cast<int>(i);
  }
  std::vector<SteadyFlight> axes;
  for (int h = 0; h < 6; ++h) {
    if (found[h] < 0)
      throw InvalidInput(std::string("no flight along ") + kAxisNames[h] +
                         ": the closed form needs the six axis flights +x, -x, +y, -y, +z, -z");
    axes.push_back(flights[std::size_t(found[h])]);
  }
  return axes;
}

namespace {

/// The indices of the flights along +x, -x, +y, -y, +z, -z when `flights` are exactly the six axis flights.
std::optional<std::array<int, 6>> exactAxisFlights(const std::vector<SteadyFlight>& flights) {
  if (flights.size() != 6) return std::nullopt;
  std::array<int, 6> axis_of{};
  std::array<bool, 6> seen{};
  for (std::size_t i = 0; i < 6; ++i) {
    const int h = halfAxisIndex(flights[i].velocity, 1e-12);  // exactly along the axis
    if (h < 0 || seen[h]) return std::nullopt;
    seen[h] = true, axis_of[h] = static_cast<int>(i);
  }
  return axis_of;
}

/// The closed form from the six axis flights: per axis a = -1/(P+ P-), g = (P+ - P-)/(P+ P-).
QuadricPowerModel closedFormModel(const std::vector<SteadyFlight>& flights, const std::array<int, 6>& axis_of) {
  AxisPowers p;
  p.positive_x = flights[axis_of[0]].power;
  p.negative_x = flights[axis_of[1]].power;
  p.positive_y = flights[axis_of[2]].power;
  p.negative_y = flights[axis_of[3]].power;
  p.ascent = flights[axis_of[4]].power;
  p.descent = flights[axis_of[5]].power;
  return QuadricPowerModel::fromAxisPowers(p);
}

/// Every half-axis must have a flight near it, or its coefficients are not determined.
void requireAxisCoverage(const std::vector<SteadyFlight>& flights, double axis_coverage) {
  for (int h = 0; h < 6; ++h) {
    const int axis = h / 2;
    const double sign = h % 2 == 0 ? 1.0 : -1.0;
    bool covered = false;
    for (const auto& f : flights) covered = covered || sign * f.direction()[axis] >= axis_coverage;
    if (!covered) {
      std::ostringstream reason;
      reason << "no flight along " << kAxisNames[h] << " (no direction with a component >= " << axis_coverage
             << " along it): the quadric needs flights on both sides of each axis";
      throw InvalidInput(reason.str());
    }
  }
}

/// The weighted flights in units of a reference power p_ref (so that the design matrix is O(1)): directions,
/// powers P_i / p_ref and weights w_i (the durations when every flight has one and the options ask for it,
/// normalised to mean 1).
struct ScaledFlights {
  std::size_t n;
  Eigen::VectorXd w, p;
  std::vector<Vec3> dirs;
  double p_ref = 0.0;
  bool by_duration;

  ScaledFlights(const std::vector<SteadyFlight>& flights, bool weight_by_duration) : n(flights.size()) {
    const Eigen::Index rows = static_cast<Eigen::Index>(n);
    w = Eigen::VectorXd::Ones(rows);
    by_duration = weight_by_duration;
    for (const auto& f : flights) by_duration = by_duration && f.duration > 0.0 && std::isfinite(f.duration);
    if (by_duration)
      for (std::size_t i = 0; i < n; ++i) w[Eigen::Index(i)] = flights[i].duration;
    w /= w.mean();
    for (std::size_t i = 0; i < n; ++i) p_ref += w[Eigen::Index(i)] * flights[i].power;
    p_ref /= static_cast<double>(n);
    dirs.resize(n);
    p.resize(rows);
    for (std::size_t i = 0; i < n; ++i) {
      dirs[i] = flights[i].direction();
      p[Eigen::Index(i)] = flights[i].power / p_ref;
    }
  }

  QuadricPowerModel model(const Vec6& theta) const {
    return QuadricPowerModel({theta[0] / (p_ref * p_ref), theta[1] / (p_ref * p_ref), theta[2] / (p_ref * p_ref),
                              theta[3] / p_ref, theta[4] / p_ref, theta[5] / p_ref});
  }
};

/// Linear least squares on the algebraic residual sqrt(w_i) (terms(v̂_i, P_i) θ + 1) (SVD); refuses a rank-
/// deficient design and a surface that is not closed.
Vec6 algebraicFit(const ScaledFlights& f) {
  const Eigen::Index rows = static_cast<Eigen::Index>(f.n);
  Eigen::MatrixXd M(rows, 6);
  Eigen::VectorXd rhs(rows);
  for (std::size_t i = 0; i < f.n; ++i) {
    const Eigen::Index r = Eigen::Index(i);
    M.row(r) = std::sqrt(f.w[r]) * terms(f.dirs[i], f.p[r]).transpose();
    rhs[r] = -std::sqrt(f.w[r]);
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const auto& sv = svd.singularValues();
  if (!(sv[5] > 1e-9 * sv[0]))
    throw InvalidInput("the " + std::to_string(f.n) +
                       " flight directions do not determine the six quadric coefficients (rank-deficient "
                       "design, singular value ratio " + describe(sv[5] / sv[0]) + "); fly more directions");
  Vec6 theta = svd.solve(rhs);
  if (!closedSurface(theta)) {
    static const char* names[3] = {"a", "b", "c"};
    static const char* axes[3] = {"x", "y", "z"};
    int bad = theta[0] >= 0.0 ? 0 : theta[1] >= 0.0 ? 1 : 2;
    throw InvalidInput("the least-squares quadric has " + std::string(names[bad]) + " = " +
                       describe(theta[bad] / (f.p_ref * f.p_ref)) + " >= 0, so A >= 0 along " + axes[bad] +
                       " and that direction has no unique positive power: the " + std::to_string(f.n) +
                       " flights are not consistent with a closed quadric (check the powers along ±" + axes[bad] +
                       ")");
  }
  return theta;
}

/// Levenberg–Marquardt on r_i = sqrt(w_i) (P(v̂_i; θ) - P_i) from `theta`; dP/dθ = terms(v̂, P) / sqrt(B² - 4A).
/// Every step keeps the surface closed. Returns the iterations run.
int powerResidualFit(const ScaledFlights& f, Vec6& theta) {
  const Eigen::Index rows = static_cast<Eigen::Index>(f.n);
  const auto evaluate = [&](const Vec6& th, Eigen::VectorXd& r, Eigen::MatrixXd* J) {
    for (std::size_t i = 0; i < f.n; ++i) {
      const Eigen::Index k = Eigen::Index(i);
      double s = 0.0;
      const double t = modelPower(th, f.dirs[i], &s);
      r[k] = std::sqrt(f.w[k]) * (t - f.p[k]);
      if (J) J->row(k) = std::sqrt(f.w[k]) / s * terms(f.dirs[i], t).transpose();
    }
    return r.squaredNorm();
  };
  Eigen::VectorXd r(rows), r_new(rows);
  Eigen::MatrixXd J(rows, 6);
  double cost = evaluate(theta, r, &J);
  double lambda = 1e-3;
  int iter = 0;
  bool converged = false;
  while (!converged && iter < 200 && cost > 1e-30) {
    ++iter;
    const Mat6 JtJ = J.transpose() * J;
    const Vec6 g = J.transpose() * r;
    bool accepted = false;
    for (; lambda < 1e12; lambda *= 10.0) {
      Mat6 H = JtJ;
      H.diagonal() += lambda * JtJ.diagonal().cwiseMax(1e-12);
      const Vec6 candidate = theta - H.ldlt().solve(g);
      // A step must keep the surface closed (a, b, c < 0) and lower the cost.
      if (!candidate.allFinite() || !closedSurface(candidate)) continue;
      const double cost_new = evaluate(candidate, r_new, nullptr);
      if (!(cost_new < cost)) continue;
      converged = cost - cost_new <= 1e-15 * cost;
      theta = candidate;
      cost = evaluate(theta, r, &J);
      lambda = std::max(lambda / 10.0, 1e-12);
      accepted = true;
      break;
    }
    if (!accepted) break;  // no step lowers the cost: at the minimum, to rounding
  }
  return iter;
}

}  // namespace

QuadricFit fitQuadric(const std::vector<SteadyFlight>& all_flights, const QuadricFitOptions& options) {
  checkFlights(all_flights);
  const std::vector<SteadyFlight> flights = options.axes_only ? selectAxisFlights(all_flights) : all_flights;
  require(flights.size() >= 6, "flights", flights.size(),
          "the quadric has six coefficients and needs at least six moving flights");
  QuadricFit fit;
  fit.flight_count = flights.size();

  if (const auto axis_of = exactAxisFlights(flights)) {
    fit.model = closedFormModel(flights, *axis_of);
    fit.method = "closed form (six axis flights)";
  } else {
    requireAxisCoverage(flights, options.axis_coverage);
    const ScaledFlights scaled(flights, options.weight_by_duration);
    Vec6 theta = algebraicFit(scaled);
    const std::string flights_text =
        std::to_string(scaled.n) + " flights" + (scaled.by_duration ? ", duration-weighted" : "");
    fit.method = "least squares, algebraic residual (" + flights_text + ")";
    if (options.residual == FitResidual::power) {
      fit.iterations = powerResidualFit(scaled, theta);
      fit.method = "least squares, power residual (" + flights_text + ", Levenberg-Marquardt from the algebraic fit)";
    }
    fit.model = scaled.model(theta);
  }
  double sum2 = 0.0;
  for (const auto& f : flights) {
    const double e = fit.model.power(f.velocity) - f.power;
    sum2 += e * e;
    fit.max_residual = std::max(fit.max_residual, std::fabs(e));
  }
  fit.rms_residual = std::sqrt(sum2 / static_cast<double>(flights.size()));
  return fit;
}

std::vector<SpeedGroup> groupBySpeed(const std::vector<SteadyFlight>& flights, double relative_tolerance) {
  std::vector<SteadyFlight> moving;
  for (const auto& f : flights)
    if (!f.isHover() && f.velocity.allFinite()) moving.push_back(f);
  std::stable_sort(moving.begin(), moving.end(),
                   [](const SteadyFlight& l, const SteadyFlight& r) { return l.speed() < r.speed(); });
  std::vector<SpeedGroup> groups;
  double previous = 0.0;
  for (const auto& f : moving) {
    if (groups.empty() || f.speed() - previous > relative_tolerance * previous) groups.push_back({});
    groups.back().flights.push_back(f);
    previous = f.speed();
  }
  for (auto& g : groups) {
    double sum = 0.0;
    for (const auto& f : g.flights) sum += f.speed();
    // Rounded to the µm/s, so that flights commanded at 6 m/s give a group at 6, not 5.999999999999999.
    g.speed = std::round(sum / static_cast<double>(g.flights.size()) * 1e6) / 1e6;
  }
  return groups;
}

std::optional<double> meanHoverPower(const std::vector<SteadyFlight>& flights) {
  double sum = 0.0, weight = 0.0, plain = 0.0;
  std::size_t count = 0;
  bool all_durations = true;
  for (const auto& f : flights) {
    if (!f.isHover()) continue;
    ++count;
    plain += f.power;
    sum += f.duration * f.power;
    weight += f.duration;
    all_durations = all_durations && f.duration > 0.0;
  }
  if (count == 0) return std::nullopt;
  return all_durations && weight > 0.0 ? sum / weight : plain / static_cast<double>(count);
}

SpeedDependentPowerModel fitSpeedDependentPowerModel(const std::vector<SteadyFlight>& flights,
                                                     std::optional<double> hover_power,
                                                     const QuadricFitOptions& options,
                                                     double relative_speed_tolerance) {
  const std::vector<SpeedGroup> groups = groupBySpeed(flights, relative_speed_tolerance);
  if (groups.empty()) throw InvalidInput("no moving flight (all below the hover speed): nothing to fit");
  if (!hover_power) hover_power = meanHoverPower(flights);
  if (!hover_power)
    throw InvalidInput("no hover flight (speed below " + describe(kHoverSpeed) +
                       " m/s) and no hover power given: the speed-dependent model needs the hover power");
  std::vector<CruiseQuadric> cruise;
  for (const auto& g : groups) {
    try {
      cruise.push_back({g.speed, fitQuadric(g.flights, options).model});
    } catch (const InvalidInput& e) {
      throw InvalidInput("speed group " + describe(g.speed) + " m/s (" + std::to_string(g.flights.size()) +
                         " flights): " + e.what());
    }
  }
  return SpeedDependentPowerModel(*hover_power, std::move(cruise));
}

}  // namespace arena
