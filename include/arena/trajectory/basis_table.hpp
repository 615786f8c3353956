#pragma once
/// @file Basis functions at fixed parameters, computed once per (control-point count, degree, parameters),
/// so that evaluating a curve at its samples is a small sparse product.

#include <cstddef>
#include <memory>
#include <vector>

#include "arena/trajectory/basis.hpp"

namespace arena {

class BasisTable {
 public:
  /// N_{i,p}, N'_{i,p}, N''_{i,p}, N'''_{i,p} at each parameter, on the clamped uniform knot vector on [0, 1].
  BasisTable(int control_points, int degree, std::vector<double> parameters);
  /// The same on any valid clamped knot vector (control points = knots.size() - degree - 1).
  BasisTable(std::vector<double> knots, int degree, std::vector<double> parameters);

  /// `samples` parameters u_j = j / (samples - 1), plus (if `with_knots`) every distinct interior knot, and for
  /// degrees 1 and 2 a parameter just below each knot too (there P'' jumps, and with it the acceleration: the
  /// rows on both sides hold both one-sided values; from degree 3 only P''' jumps, which the acceleration
  /// search takes from the left span itself), and 3 more rows evenly inside the first and the last sample
  /// intervals (standing starts and stops), all in increasing order;
  /// sampleRow(j) is the row of u_j. Shared and cached (thread-safe).
  static std::shared_ptr<const BasisTable> uniform(int control_points, int degree, int samples, bool with_knots = false);

  int controlPointCount() const { return control_points_; }
  int degree() const { return degree_; }
  int size() const { return static_cast<int>(parameters_.size()); }
  double parameter(int j) const { return parameters_[j]; }
  const std::vector<double>& parameters() const { return parameters_; }
  /// The row of uniform sample j (rows are sorted by parameter).
  int sampleRow(int j) const { return sample_rows_[j]; }
  const std::vector<double>& knots() const { return knots_; }
  /// findSpan(controlPointCount() - 1, degree(), u, knots()): in constant time on a clamped uniform knot vector
  /// (the planner's), by bisection on others.
  int span(double u) const {
    if (uniform_spans_ > 0 && u > 0.0 && u < 1.0) {
      int s = degree_ + static_cast<int>(u * uniform_spans_);
      s = s < degree_ ? degree_ : (s > control_points_ - 1 ? control_points_ - 1 : s);
      // The product can round across a knot: step to the span with U[s] <= u < U[s + 1].
      while (s > degree_ && u < knots_[s]) --s;
      while (s < control_points_ - 1 && u >= knots_[s + 1]) ++s;
      return s;
    }
    return findSpan(control_points_ - 1, degree_, u, knots_.data());
  }
  /// Whether parameter j is one of the distinct interior knots (where derivatives of order >= degree jump).
  bool atInteriorKnot(int j) const { return at_knot_[j] != 0; }
  /// Index of the first of the degree + 1 control points that influence parameter j.
  int firstIndex(int j) const { return first_[j]; }
  /// 4 (degree + 1) values at parameter j: N, then N', N'', N''' for control points firstIndex(j) ... + degree.
  const double* values(int j) const { return &values_[static_cast<std::size_t>(j) * kOrders * (degree_ + 1)]; }
  static constexpr int kOrders = 4;

  /// The rows in blocks of kBlockRows consecutive rows, for products that evaluate a block's rows at once, one
  /// per vector lane (the last block repeats the last row). Block b covers rows kBlockRows b ... and the window
  /// of control points blockFirst(b) ... + blockWidth(b) - 1 that influence any of them. blockValues(b) holds,
  /// for each control point k of the window and each order d = 0, 1, 2, the kBlockRows rows' values of
  /// N^(d) at [(3 k + d) kBlockRows + lane]: 0 where the control point does not influence the row.
  static constexpr int kBlockRows = 4;
  int blockCount() const { return static_cast<int>(block_first_.size()); }
  int blockFirst(int b) const { return block_first_[b]; }
  int blockWidth(int b) const { return block_width_[b]; }
  const double* blockValues(int b) const { return &block_values_[block_offset_[b]]; }

  /// The basis on knot span s (degree <= s < controlPointCount(), U_s < U_{s+1}) in power form:
  /// N_{s-p+k, p}(u) = sum_e M[k (p + 1) + e] t^e with t = (u - U_s) / (U_{s+1} - U_s); zeros for an empty span.
  /// (The Taylor coefficients at U_s from A2.3, so exact up to rounding.)
  const double* powerBasis(int span) const {
    return &power_basis_[static_cast<std::size_t>(span - degree_) * (degree_ + 1) * (degree_ + 1)];
  }

 private:
  int control_points_;
  int degree_;
  int uniform_spans_ = 0;  ///< control_points_ - degree_ when the knots are clampedUniformKnots', else 0
  std::vector<double> knots_;
  std::vector<double> parameters_;
  std::vector<int> first_;
  std::vector<int> sample_rows_;
  std::vector<double> values_;
  std::vector<double> power_basis_;
  std::vector<unsigned char> at_knot_;
  std::vector<int> block_first_, block_width_;
  std::vector<std::size_t> block_offset_;
  std::vector<double> block_values_;
};

}  // namespace arena
