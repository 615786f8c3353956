#pragma once
/// @file NSGA-II (Deb, Pratap, Agarwal & Meyarivan, IEEE TEC 2002) with Deb's constrained domination,
/// SBX crossover and polynomial mutation with pagmo's default parameters.

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "arena/optimize/problem.hpp"

namespace arena {

/// How infeasible individuals are compared.
enum class ConstraintHandling {
  constrained_domination,  ///< Deb 2002: feasible beats infeasible; between infeasible, less violation wins
  death_penalty,           ///< the authors' code: every objective of an infeasible individual = largest double
};

struct Individual {
  std::vector<double> x;
  std::vector<double> objectives;
  double violation = 0.0;
  bool feasible() const { return violation <= 0.0; }
};

struct Nsga2Settings {
  int generations = 1000;               ///< N_gen
  int population = 40;                  ///< N_pop: a multiple of 4 and >= 5 (so >= 8), as pagmo's nsga2
  double crossover_probability = 0.95;  ///< cr
  double crossover_distribution = 10.0; ///< eta_c
  double mutation_probability = 0.01;   ///< m, per variable
  double mutation_distribution = 50.0;  ///< eta_m
  std::uint64_t seed = 1;
  int threads = 1;                      ///< > 1: batch evaluation of each generation's offspring in parallel
  ConstraintHandling constraint_handling = ConstraintHandling::constrained_domination;
  double time_limit_s = 0.0;            ///< > 0: anytime deadline, checked between generations
  /// Once the whole population is feasible, children are evaluated with
  /// MultiObjectiveProblem::evaluateUntilInfeasible: no infeasible child can then survive selection, so the
  /// run is the same bit for bit, only faster where the problem stops early. false: always evaluate().
  bool screen_offspring = true;
  /// The observer is called after every `observer_every`-th generation and after the last one (each call copies
  /// the population for it).
  int observer_every = 1;
  /// Immigration (beyond Deb et al. 2002): with immigration_generation = g >= 1 and an `immigration` function,
  /// the function is called once, before generation g's offspring are evaluated, with the population; the
  /// design vectors it returns (clipped to the bounds, at most N_pop) replace the first of those offspring and
  /// then compete in the usual selection. 0 (the default) or no function: none.
  int immigration_generation = 0;
  std::function<std::vector<std::vector<double>>(const std::vector<Individual>& population)> immigration;
  /// Extreme refinement (beyond Deb et al. 2002): the last `refinement_offspring` of each generation's N_pop
  /// offspring are made not by SBX and polynomial mutation but by a (1+1)-ES step from the population's best
  /// feasible member in one objective (slot j refines refinement_objectives[j mod size]): one variable group,
  /// drawn uniformly, moves by a Gaussian of σ (upper - lower) per variable. Each refined objective keeps its
  /// own σ, adapted by Rechenberg's 1/5 success rule (a success: a feasible child better in that objective than
  /// its parent). The children then compete in the usual selection, so the evaluation count is unchanged. They
  /// draw from a random stream of their own: with 0 (the default) a run is the same bit for bit as without.
  /// No feasible member: the slot keeps its SBX child.
  int refinement_offspring = 0;
  int refinement_generation = 1;  ///< the first generation whose offspring include refinement children
  std::vector<int> refinement_objectives{0};
  /// The variable groups (indices); empty: every variable its own group.
  std::vector<std::vector<std::size_t>> refinement_groups;
  double refinement_initial_step = 0.002;  ///< σ at the start, a fraction of each variable's range
};

/// Called after each generation (see Nsga2Settings::observer_every) with (generation, population); return false
/// to stop early.
using Nsga2Observer = std::function<bool(int generation, const std::vector<Individual>& population)>;

struct Nsga2Result {
  std::vector<Individual> population;  ///< the final population
  int generations_run = 0;
  std::size_t evaluations = 0;  ///< fitness values assigned: N_pop per generation and for the first population
  std::size_t reused = 0;       ///< of these, offspring identical to a parent, which took its values unevaluated
  bool deadline_reached = false;
  bool stopped_by_observer = false;
};

/// Runs NSGA-II. `initial` seeds the first individuals (clipped to the bounds); the rest of the population is
/// drawn uniformly in the bounds. Throws InvalidInput on bad settings (naming the field) or mis-sized
/// individuals. Deterministic for a given seed when threads == 1, and also for threads > 1 (evaluation is
/// the only parallel part).
Nsga2Result runNsga2(const MultiObjectiveProblem& problem, const std::vector<std::vector<double>>& initial,
                     const Nsga2Settings& settings, const Nsga2Observer& observer = {});

/// Indices of the feasible, mutually non-dominated individuals of `population`, without duplicates
/// (identical objective vectors keep the first).
std::vector<std::size_t> paretoFront(const std::vector<Individual>& population);

/// Fast non-dominated sorting (Deb 2002) under constrained domination: the front index of each individual.
std::vector<int> nonDominatedRanks(const std::vector<Individual>& population);

}  // namespace arena
