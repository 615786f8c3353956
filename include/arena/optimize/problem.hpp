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
};

}  // namespace arena
