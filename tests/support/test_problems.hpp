#pragma once
// Multi-objective test problems with known Pareto fronts, shared by the optimiser tests:
// ZDT1-3 (Zitzler, Deb & Thiele, Evolutionary Computation 8(2), 2000), TNK (Tanaka et al. 1995),
// and ZDT1 inside a narrow feasibility band (infeasible almost everywhere).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

#include "arena/optimize/problem.hpp"

namespace arena::testing {

constexpr double kPi = 3.14159265358979323846;

/// ZDT1/2/3 with n variables in [0, 1]; g = 1 + 9/(n-1) sum_{i>=2} x_i, f1 = x1, f2 = g h(f1/g).
class Zdt : public MultiObjectiveProblem {
 public:
  Zdt(int which, std::size_t n = 30) : which_(which), lower_(n, 0.0), upper_(n, 1.0) {}
  std::size_t dimension() const override { return lower_.size(); }
  std::size_t objectiveCount() const override { return 2; }
  const std::vector<double>& lowerBounds() const override { return lower_; }
  const std::vector<double>& upperBounds() const override { return upper_; }
  double evaluate(const double* x, double* f) const override {
    const std::size_t n = lower_.size();
    double sum = 0.0;
    for (std::size_t i = 1; i < n; ++i) sum += x[i];
    const double g = 1.0 + 9.0 * sum / static_cast<double>(n - 1);
    f[0] = x[0];
    f[1] = g * h(x[0] / g, x[0]);
    return 0.0;
  }
  /// h of the front: f2 = h(f1) at g = 1.
  double h(double ratio, double f1) const {
    if (which_ == 1) return 1.0 - std::sqrt(ratio);
    if (which_ == 2) return 1.0 - ratio * ratio;
    return 1.0 - std::sqrt(ratio) - ratio * std::sin(10.0 * kPi * f1);
  }

 protected:
  int which_;
  std::vector<double> lower_, upper_;
};

/// ZDT1 with the constraint g(x) <= 1 + band: the violation is max(0, g - 1 - band). A uniform random
/// point has g ~ 5.5, so a random population is entirely infeasible; the Pareto front is ZDT1's (g = 1).
class BandedZdt1 : public Zdt {
 public:
  explicit BandedZdt1(double band = 0.05, std::size_t n = 30) : Zdt(1, n), band_(band) {}
  double evaluate(const double* x, double* f) const override {
    Zdt::evaluate(x, f);
    double sum = 0.0;
    for (std::size_t i = 1; i < lower_.size(); ++i) sum += x[i];
    const double gx = 1.0 + 9.0 * sum / static_cast<double>(lower_.size() - 1);
    return std::max(0.0, gx - 1.0 - band_);
  }

 private:
  double band_;
};

/// TNK: minimise (x1, x2) over [0, pi]^2 subject to
/// c1 = x1^2 + x2^2 - 1 - 0.1 cos(16 atan(x1 / x2)) >= 0 and c2 = (x1 - 0.5)^2 + (x2 - 0.5)^2 <= 0.5.
class Tnk : public MultiObjectiveProblem {
 public:
  Tnk() : lower_(2, 0.0), upper_(2, kPi) {}
  std::size_t dimension() const override { return 2; }
  std::size_t objectiveCount() const override { return 2; }
  const std::vector<double>& lowerBounds() const override { return lower_; }
  const std::vector<double>& upperBounds() const override { return upper_; }
  double evaluate(const double* x, double* f) const override {
    f[0] = x[0];
    f[1] = x[1];
    const double angle = x[1] > 0.0 ? std::atan(x[0] / x[1]) : kPi / 2.0;
    const double c1 = x[0] * x[0] + x[1] * x[1] - 1.0 - 0.1 * std::cos(16.0 * angle);
    const double c2 = (x[0] - 0.5) * (x[0] - 0.5) + (x[1] - 0.5) * (x[1] - 0.5);
    return std::max(0.0, -c1) + std::max(0.0, c2 - 0.5);
  }

 private:
  std::vector<double> lower_, upper_;
};

/// Exact 2-D hypervolume of `points` against `reference` (minimisation), by a sweep over the non-dominated
/// points sorted on f1. Independent of pagmo: the oracle for pagmo's hypervolume and for analytic fronts.
inline double hypervolume2d(std::vector<std::pair<double, double>> points, std::pair<double, double> reference) {
  points.erase(std::remove_if(points.begin(), points.end(),
                              [&](const auto& p) { return !(p.first < reference.first && p.second < reference.second); }),
               points.end());
  std::sort(points.begin(), points.end());
  double volume = 0.0, best_f2 = reference.second;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (points[i].second >= best_f2) continue;
    // The strip from this point's f1 to the next point (of lower f2) is bounded above by this f2.
    volume += (reference.first - points[i].first) * (best_f2 - points[i].second);
    best_f2 = points[i].second;
  }
  return volume;
}

/// The analytic ZDT front (g = 1) sampled at `samples` values of f1 in [0, 1].
inline std::vector<std::pair<double, double>> zdtFront(int which, std::size_t samples) {
  Zdt zdt(which);
  std::vector<std::pair<double, double>> front;
  for (std::size_t k = 0; k < samples; ++k) {
    const double f1 = static_cast<double>(k) / static_cast<double>(samples - 1);
    front.emplace_back(f1, zdt.h(f1, f1));
  }
  return front;
}

/// The TNK front: the c1 = 0 boundary, r(phi) = sqrt(1 + 0.1 cos(16 phi)) with phi = atan(x1 / x2), inside c2.
inline std::vector<std::pair<double, double>> tnkFront(std::size_t samples) {
  std::vector<std::pair<double, double>> front;
  for (std::size_t k = 0; k < samples; ++k) {
    const double phi = (kPi / 2.0) * static_cast<double>(k) / static_cast<double>(samples - 1);
    const double r = std::sqrt(1.0 + 0.1 * std::cos(16.0 * phi));
    const double x1 = r * std::sin(phi), x2 = r * std::cos(phi);
    if ((x1 - 0.5) * (x1 - 0.5) + (x2 - 0.5) * (x2 - 0.5) <= 0.5) front.emplace_back(x1, x2);
  }
  return front;
}

}  // namespace arena::testing
