#include "arena/trajectory/nurbs_curve.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "arena/core/error.hpp"
#include "arena/trajectory/basis.hpp"

namespace arena {

NurbsCurve::NurbsCurve(int degree, std::vector<double> knots, Eigen::MatrixXd control_points,
                       Eigen::VectorXd weights)
    : degree_(degree), knots_(std::move(knots)), points_(std::move(control_points)), weights_(std::move(weights)) {
  require(degree_ >= 1 && degree_ <= 7, "degree", degree_, "must be between 1 and 7");
  const int count = static_cast<int>(points_.rows());
  require(count > degree_, "control point count", count,
          "must exceed the degree (" + std::to_string(degree_) + ")");
  require(points_.cols() >= 1, "control point dimension", points_.cols(), "must be at least 1");
  require(weights_.size() == count, "weights.size", weights_.size(),
          "must equal the number of control points (" + std::to_string(count) + ")");
  validateClampedKnots(knots_, count, degree_, "knots");
  for (int i = 0; i < count; ++i) {
    for (int d = 0; d < points_.cols(); ++d)
      requireFinite(points_(i, d), "control_points[" + std::to_string(i) + "][" + std::to_string(d) + "]");
    require(std::isfinite(weights_[i]) && weights_[i] > 0.0, "weights[" + std::to_string(i) + "]", weights_[i],
            "weights must be finite and positive");
  }
}

NurbsCurve NurbsCurve::clampedUniform(int degree, Eigen::MatrixXd control_points, Eigen::VectorXd weights) {
  auto knots = clampedUniformKnots(static_cast<int>(control_points.rows()), degree);
  return NurbsCurve(degree, std::move(knots), std::move(control_points), std::move(weights));
}

Eigen::VectorXd NurbsCurve::point(double u) const { return derivatives(u, 0).row(0).transpose(); }

Eigen::MatrixXd NurbsCurve::derivatives(double u, int order) const {
  require(order >= 0, "derivative order", order, "must be non-negative");
  u = std::clamp(u, firstParameter(), lastParameter());
  const int p = degree_;
  const int last = controlPointCount() - 1;
  const int dim = dimension();
  const int basis_order = std::min(order, p);
  const int span = findSpan(last, p, u, knots_.data());
  std::vector<double> ders(static_cast<std::size_t>(basis_order + 1) * (p + 1));
  basisFunctionDerivatives(span, u, p, basis_order, knots_.data(), ders.data());

  // Homogeneous derivatives: A^(k) = sum N^(k) w P, w^(k) = sum N^(k) w (zero above the degree).
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(order + 1, dim);
  Eigen::VectorXd W = Eigen::VectorXd::Zero(order + 1);
  for (int k = 0; k <= basis_order; ++k) {
    for (int j = 0; j <= p; ++j) {
      const int i = span - p + j;
      const double nw = ders[k * (p + 1) + j] * weights_[i];
      A.row(k) += nw * points_.row(i);
      W[k] += nw;
    }
  }
  // A4.2: C^(k) = (A^(k) - sum_{i=1..k} binom(k, i) w^(i) C^(k-i)) / w.
  Eigen::MatrixXd C(order + 1, dim);
  for (int k = 0; k <= order; ++k) {
    Eigen::RowVectorXd v = A.row(k);
    double binom = 1.0;
    for (int i = 1; i <= k; ++i) {
      binom = binom * (k - i + 1) / i;
      v -= binom * W[i] * C.row(k - i);
    }
    C.row(k) = v / W[0];
  }
  return C;
}

}  // namespace arena
