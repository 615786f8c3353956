#pragma once
/// @file Running pagmo2's multi-objective algorithms on a MultiObjectiveProblem, and pagmo's hypervolume.
/// The only place in arena that sees pagmo types.

#include <string>
#include <vector>

#include "arena/optimize/nsga2.hpp"

namespace arena {

/// One of pagmo's multi-objective algorithms: "nsga2" (with the operator parameters below), "moead" ("low
/// discrepancy" weights, Tchebycheff decomposition, neighbourhood min(20, population - 1)), "nspso" and "maco"
/// (archive size min(63, population)); the other parameters are pagmo's defaults (docs/optimizer.md).
struct PagmoSettings {
  std::string algorithm = "nsga2";
  int generations = 1000;
  int population = 40;
  std::uint64_t seed = 1;
  /// pagmo's nsga2 rejects declared constraints, so the problem is given to pagmo as unconstrained with a
  /// death penalty: an infeasible individual gets every objective = the largest double (the authors' choice;
  /// 1e14 for maco, whose hypervolume reference point must lie above every point).
  double crossover_probability = 0.95, crossover_distribution = 10.0;
  double mutation_probability = 0.01, mutation_distribution = 50.0;
};

/// Runs the pagmo algorithm from `initial` (+ uniform random individuals) and returns its final population
/// with the true objectives and violations re-evaluated. Throws InvalidInput when pagmo refuses a setting
/// (the message carries pagmo's reason).
Nsga2Result runPagmo(const MultiObjectiveProblem& problem, const std::vector<std::vector<double>>& initial,
                     const PagmoSettings& settings);

/// Hypervolume (pagmo's exact algorithms) of the points dominating `reference`; points not strictly better
/// than the reference in every objective are ignored.
double hypervolume(const std::vector<std::vector<double>>& points, const std::vector<double>& reference);

}  // namespace arena
