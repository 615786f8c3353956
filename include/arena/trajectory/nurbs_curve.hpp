#pragma once
/// @file A NURBS curve of any dimension (paper eq. nurbs_equation; The NURBS Book, Ch. 4).

#include <vector>

#include <Eigen/Core>

namespace arena {

/// C(u) = sum_i N_{i,p}(u) w_i P_i / sum_i N_{i,p}(u) w_i over a clamped knot vector. The user passes plain
/// (not weight-multiplied) control points and their weights; homogeneous coordinates stay inside.
class NurbsCurve {
 public:
  /// `control_points`: one row per point. Throws InvalidInput naming the bad value unless
  /// 1 <= degree <= 7, degree < number of points, the knots are a valid clamped vector, every coordinate
  /// is finite and every weight finite and > 0.
  NurbsCurve(int degree, std::vector<double> knots, Eigen::MatrixXd control_points, Eigen::VectorXd weights);

  /// A clamped uniform knot vector on [0, 1].
  static NurbsCurve clampedUniform(int degree, Eigen::MatrixXd control_points, Eigen::VectorXd weights);

  int degree() const { return degree_; }
  int dimension() const { return static_cast<int>(points_.cols()); }
  int controlPointCount() const { return static_cast<int>(points_.rows()); }
  const std::vector<double>& knots() const { return knots_; }
  const Eigen::MatrixXd& controlPoints() const { return points_; }
  const Eigen::VectorXd& weights() const { return weights_; }
  double firstParameter() const { return knots_.front(); }
  double lastParameter() const { return knots_.back(); }

  /// C(u); u is clamped to the knot range.
  Eigen::VectorXd point(double u) const;

  /// Rows 0..order: C(u), C'(u), ..., C^(order)(u) (A4.2, rational derivatives from the homogeneous ones).
  Eigen::MatrixXd derivatives(double u, int order) const;

 private:
  int degree_;
  std::vector<double> knots_;
  Eigen::MatrixXd points_;
  Eigen::VectorXd weights_;
};

}  // namespace arena
