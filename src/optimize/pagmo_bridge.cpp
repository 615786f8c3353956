// pagmo2 at the edge: a user-defined problem over arena::MultiObjectiveProblem, runs of pagmo's
// multi-objective algorithms, and pagmo's exact hypervolume. No other file of arena sees pagmo types.

#include "arena/optimize/pagmo_bridge.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/maco.hpp>
#include <pagmo/algorithms/moead.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/algorithms/nspso.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/types.hpp>
#include <pagmo/utils/hypervolume.hpp>

#include "arena/core/error.hpp"

namespace arena {
namespace {

/// pagmo user-defined problem. pagmo copies problems freely; every copy made here lives inside one call of
/// runPagmo, so a non-owning pointer to the caller's (immutable, thread-safe) problem is enough.
struct PagmoProblem {
  const MultiObjectiveProblem* problem = nullptr;  // default-constructible, as pagmo requires
  double penalty = std::numeric_limits<double>::max();

  /// The objectives; an infeasible (or NaN) evaluation gets every objective = `penalty` (death penalty),
  /// since pagmo's multi-objective algorithms reject declared constraints.
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    pagmo::vector_double f(problem->objectiveCount());
    const double violation = problem->evaluate(x.data(), f.data());
    const bool infeasible = !(violation <= 0.0) || std::any_of(f.begin(), f.end(), [](double v) {
      return std::isnan(v);
    });
    if (infeasible) std::fill(f.begin(), f.end(), penalty);
    return f;
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {problem->lowerBounds(), problem->upperBounds()};
  }
  pagmo::vector_double::size_type get_nobj() const { return problem->objectiveCount(); }
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::basic; }
  std::string get_name() const { return "arena::MultiObjectiveProblem (death penalty)"; }
};

/// maco ranks its archive by hypervolume with a reference point 0.1 (or 0.01) above the worst point, which
/// the largest double swallows (pagmo then throws); 1e14 leaves room for the offset.
constexpr double kMacoPenalty = 1e14;

/// pagmo's exception messages read "\nfunction: ...\nwhere: ...\nwhat: <reason>\n": keep the reason.
std::string pagmoReason(const std::string& message) {
  const auto at = message.find("what: ");
  std::string reason = at == std::string::npos ? message : message.substr(at + 6);
  while (!reason.empty() && (reason.back() == '\n' || reason.back() == ' ')) reason.pop_back();
  return reason;
}

/// pagmo seeds are 32-bit: fold the 64-bit seed.
unsigned pagmoSeed(std::uint64_t seed) { return static_cast<unsigned>(seed ^ (seed >> 32)); }

pagmo::algorithm makeAlgorithm(const PagmoSettings& s) {
  const auto generations = static_cast<unsigned>(s.generations);
  const unsigned seed = pagmoSeed(s.seed);
  const auto population = static_cast<unsigned>(s.population);
  if (s.algorithm == "nsga2")
    return pagmo::algorithm(pagmo::nsga2(generations, s.crossover_probability, s.crossover_distribution,
                                         s.mutation_probability, s.mutation_distribution, seed));
  if (s.algorithm == "moead") {
    // "low discrepancy" weights accept any population >= the objective count ("grid" needs a binomial
    // number); the neighbourhood must be in [2, population - 1]; other parameters are pagmo's defaults.
    const unsigned neighbours = std::max(2u, std::min(20u, population - 1u));
    return pagmo::algorithm(pagmo::moead(generations, "low discrepancy", "tchebycheff", neighbours, 1.0, 0.5,
                                         20.0, 0.9, 2u, true, seed));
  }
  if (s.algorithm == "nspso")
    return pagmo::algorithm(pagmo::nspso(generations, 0.6, 2.0, 2.0, 1.0, 0.5, 60u, "crowding distance",
                                         false, seed));
  if (s.algorithm == "maco") {
    // The solution archive (ker, default 63) must not exceed the population.
    const unsigned ker = std::min(63u, population);
    return pagmo::algorithm(pagmo::maco(generations, ker, 1.0, 1u, 7u, 100000u, 0.0, false, seed));
  }
  throw InvalidInput("algorithm = \"" + s.algorithm + "\": must be one of nsga2, moead, nspso, maco");
}

}  // namespace

Nsga2Result runPagmo(const MultiObjectiveProblem& problem, const std::vector<std::vector<double>>& initial,
                     const PagmoSettings& settings) {
  require(settings.generations >= 0, "generations", settings.generations, "must be >= 0");
  require(settings.population >= 1, "population", settings.population, "must be >= 1");
  const std::size_t n = problem.dimension();
  const std::size_t M = problem.objectiveCount();
  const auto& lower = problem.lowerBounds();
  const auto& upper = problem.upperBounds();
  require(lower.size() == n && upper.size() == n, "problem bounds size", lower.size(),
          "lower and upper bounds must both have the dimension " + std::to_string(n));
  for (std::size_t i = 0; i < n; ++i)
    require(std::isfinite(lower[i]) && std::isfinite(upper[i]) && lower[i] <= upper[i],
            "problem bounds[" + std::to_string(i) + "] lower", lower[i],
            "must be finite and <= upper " + describe(upper[i]));
  require(initial.size() <= static_cast<std::size_t>(settings.population), "initial size", initial.size(),
          "must be <= population " + std::to_string(settings.population));
  for (std::size_t k = 0; k < initial.size(); ++k) {
    require(initial[k].size() == n, "initial[" + std::to_string(k) + "] size", initial[k].size(),
            "must equal the problem dimension " + std::to_string(n));
    for (std::size_t i = 0; i < n; ++i)
      require(std::isfinite(initial[k][i]), "initial[" + std::to_string(k) + "][" + std::to_string(i) + "]",
              initial[k][i], "must be finite");
  }

  Nsga2Result result;
  try {
    pagmo::algorithm algorithm = makeAlgorithm(settings);
    const double penalty = settings.algorithm == "maco" ? kMacoPenalty : std::numeric_limits<double>::max();
    pagmo::population population(pagmo::problem(PagmoProblem{&problem, penalty}), 0u, pagmoSeed(settings.seed));
    std::mt19937_64 random(settings.seed);
    pagmo::vector_double x(n);
    for (std::size_t k = 0; k < static_cast<std::size_t>(settings.population); ++k) {
      for (std::size_t i = 0; i < n; ++i) {
        const double u = static_cast<double>(random() >> 11) * 0x1.0p-53;
        x[i] = k < initial.size() ? std::min(std::max(initial[k][i], lower[i]), upper[i])
                                  : std::min(lower[i] + u * (upper[i] - lower[i]), upper[i]);
      }
      population.push_back(x);
    }
    population = algorithm.evolve(population);
    result.evaluations = static_cast<std::size_t>(population.get_problem().get_fevals());
    result.generations_run = settings.generations;
    for (const auto& final_x : population.get_x()) {
      Individual individual{final_x, std::vector<double>(M), 0.0};
      individual.violation = problem.evaluate(individual.x.data(), individual.objectives.data());
      result.population.push_back(std::move(individual));
    }
  } catch (const InvalidInput&) {
    throw;
  } catch (const std::logic_error& e) {
    throw InvalidInput("pagmo " + settings.algorithm + " (population = " + std::to_string(settings.population) +
                       ", generations = " + std::to_string(settings.generations) + "): " + pagmoReason(e.what()));
  }
  return result;
}

double hypervolume(const std::vector<std::vector<double>>& points, const std::vector<double>& reference) {
  require(!reference.empty(), "reference size", reference.size(), "must be >= 1");
  for (std::size_t m = 0; m < reference.size(); ++m)
    requireFinite(reference[m], "reference[" + std::to_string(m) + "]");
  std::vector<pagmo::vector_double> dominating;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const auto& p = points[k];
    require(p.size() == reference.size(), "points[" + std::to_string(k) + "] size", p.size(),
            "must equal the reference size " + std::to_string(reference.size()));
    bool strictly = true;
    for (std::size_t m = 0; m < p.size(); ++m) strictly = strictly && std::isfinite(p[m]) && p[m] < reference[m];
    if (strictly) dominating.push_back(p);
  }
  if (dominating.empty()) return 0.0;
  if (reference.size() == 1) {
    double best = reference[0];
    for (const auto& p : dominating) best = std::min(best, p[0]);
    return reference[0] - best;
  }
  try {
    pagmo::hypervolume hv(dominating, true);
    return hv.compute(reference);
  } catch (const std::logic_error& e) {
    throw InvalidInput("pagmo hypervolume: " + pagmoReason(e.what()));
  }
}

}  // namespace arena
