#pragma once
/// @file The project's own multi-objective problem interface (no pagmo types): box-bounded decision
/// variables, minimised objectives, and one non-negative total constraint violation (0 = feasible).

#include <cstddef>
#include <vector>

namespace arena {

class MultiObjectiveProblem {
 public:
  virtual ~MultiObjectiveProblem() = default;
  virtual std::size_t dimension() const = 0;
  virtual std::size_t objectiveCount() const = 0;
  virtual const std::vector<double>& lowerBounds() const = 0;
  virtual const std::vector<double>& upperBounds() const = 0;
  /// Writes objectiveCount() values to `objectives` and returns the total constraint violation (>= 0,
  /// 0 iff feasible). Must be thread-safe and should not allocate.
  virtual double evaluate(const double* x, double* objectives) const = 0;
  /// For a caller that only needs to tell feasible points from infeasible ones (NSGA-II once every parent is
  /// feasible: an infeasible child then never survives selection, whatever its values). A feasible point gets
  /// exactly evaluate()'s values; an infeasible one may stop at the first violation found, returning a positive
  /// violation and objectives that are not NaN but otherwise unspecified. The default calls evaluate().
  virtual double evaluateUntilInfeasible(const double* x, double* objectives) const { return evaluate(x, objectives); }
};

}  // namespace arena
