#include "arena/study/benchmark.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "arena/core/error.hpp"

namespace arena::study {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

/// Selection in the engine is by comparison only, so any positive weight gives full pressure towards speed among
/// equal safety costs; this one changes a safety cost by 1e-6 for a 1000 s trajectory.
constexpr double kTieBreakPerSecond = 1e-9;

/// The trajectory problem reduced to one objective; the constraint violation is the planner's.
class SingleObjectiveProblem final : public MultiObjectiveProblem {
 public:
  SingleObjectiveProblem(const TrajectoryEvaluator& evaluator, Objective objective, bool time_tie_break)
      : evaluator_(evaluator), objective_(objective), tie_break_(time_tie_break) {}
  std::size_t dimension() const override { return evaluator_.layout().dimension(); }
  std::size_t objectiveCount() const override { return 1; }
  const std::vector<double>& lowerBounds() const override { return evaluator_.lowerBounds(); }
  const std::vector<double>& upperBounds() const override { return evaluator_.upperBounds(); }
  double evaluate(const double* x, double* objectives) const override {
    return write(evaluator_.evaluate(x), objectives);
  }
  double evaluateUntilInfeasible(const double* x, double* objectives) const override {
    return write(evaluator_.evaluate(x, EvaluationDepth::until_infeasible), objectives);
  }

 private:
  double write(const TrajectoryEvaluation& e, double* objectives) const {
    objectives[0] = objectiveValue(e, objective_) + (tie_break_ ? kTieBreakPerSecond * e.time : 0.0);
    return e.violation();
  }

  const TrajectoryEvaluator& evaluator_;
  Objective objective_;
  bool tie_break_;
};

/// Order of the wrapper's objective vectors.
bool better(const std::vector<double>& a, const std::vector<double>& b) {
  return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end());
}

}  // namespace

const char* toString(Objective objective) {
  switch (objective) {
    case Objective::time: return "time";
    case Objective::safety: return "safety";
    case Objective::energy: return "energy";
  }
  return "unknown";
}

Objective parseObjective(const std::string& text, const std::string& field) {
  if (text == "time") return Objective::time;
  if (text == "safety") return Objective::safety;
  if (text == "energy") return Objective::energy;
  throw InvalidInput(field + " = '" + text + "': expected time, safety or energy");
}

double objectiveValue(const TrajectoryEvaluation& e, Objective objective) {
  switch (objective) {
    case Objective::time: return e.time;
    case Objective::safety: return e.safety;
    case Objective::energy: return e.energy;
  }
  return e.time;
}

PlannerSettings paperBenchmarkSettings(PlannerSettings base) {
  base.node_spacing = 2.0;
  base.generations = 2500;
  base.population = 200;
  return base;
}

BenchmarkResult runSingleObjective(const PlanningProblem& problem, const PlannerSettings& given,
                                   Objective objective, int incumbent_every, bool settings_tie_break) {
  const auto t_start = Clock::now();
  const PlannerSettings settings = resolvedSettings(given);  // the plan's method (planner.method)
  require(problem.environment != nullptr, "environment", "null", "a benchmark needs an environment");
  require(settings.node_spacing > 0 && std::isfinite(settings.node_spacing), "planner.node_spacing",
          settings.node_spacing, "must be positive");
  require(settings.generations >= 1, "planner.generations", settings.generations, "must be at least 1");
  require(settings.threads >= 1, "planner.threads", settings.threads, "must be at least 1");
  require(settings.time_limit >= 0 && std::isfinite(settings.time_limit), "planner.time_limit", settings.time_limit,
          "must be >= 0");
  requireRopeSpacingFits(problem.start.position, problem.goal.position, settings.node_spacing);
  const Environment& env = *problem.environment;
  BenchmarkResult result;
  result.objective = objective;

  // Seeding exactly as plan(): RRT-Connect + rope with nodes every δ_rope.
  const RopeSettings rope = ropeSettings(settings);
  const RopePath seed_path = planRopePath(env, problem.start.position, problem.goal.position, rope);
  result.timing.seeding_ms = msSince(t_start);
  if (seed_path.status != SeedStatus::ok) {
    result.status = PlanStatus::no_path;
    result.reason = seed_path.reason;
    result.timing.total_ms = msSince(t_start);
    return result;
  }
  std::vector<Vec3> nodes = seed_path.nodes;
  result.control_points = static_cast<int>(nodes.size());

  const TrajectoryProblemDefinition def = trajectoryProblemDefinition(problem, settings, nodes);
  const TrajectoryEvaluator evaluator(def);
  result.seed_clearing = clearSeedPath(evaluator, nodes, settings, evaluator.lowerBounds(), evaluator.upperBounds());
  const bool tie_break = objective == Objective::safety && settings_tie_break;
  const SingleObjectiveProblem sop(evaluator, objective, tie_break);
  std::vector<std::vector<double>> initial;
  for (double fraction : {0.5, 0.25, 0.1}) {
    const double speed = std::max(problem.limits.min_speed, fraction * problem.limits.max_speed);
    initial = initialPopulation(evaluator, nodes, settings, speed);
    if (evaluator.evaluate(initial.front()).feasible()) break;
  }

  const auto t_opt = Clock::now();
  Nsga2Settings ns = nsga2Settings(settings);
  setSpeedLadderImmigration(ns, evaluator, initial.front(), settings);
  setExtremeRefinement(ns, evaluator.layout(), settings, {0});  // the one objective, as the planner does
  ns.time_limit_s =
      settings.time_limit > 0 ? std::max(1e-3, settings.time_limit - msSince(t_start) / 1000.0) : 0.0;
  // Dense check of candidates; the best passing one is kept.
  double verify_ms = 0;
  std::vector<double> last_tried, best_key;
  auto tryCandidate = [&](const Individual& ind, int generation) {
    if (ind.objectives == last_tried) return false;  // the same point (or a duplicate) was checked already
    if (result.best && !better(ind.objectives, best_key)) return false;
    last_tried = ind.objectives;
    const auto t0 = Clock::now();
    DenselyChecked checked = checkDensely(evaluator, ind.x, env, problem.energy, problem.limits,
                                          settings.dense_samples);
    const bool ok = checked.passes;
    if (!ok) {
      result.rejections.count(checked.metrics, problem.limits);
      ++result.rejected_by_dense_check;
    } else {
      Trajectory trajectory = evaluator.trajectory(checked.design.data());
      TrajectoryEvaluation evaluation = evaluator.evaluate(checked.design);
      result.best = PlannedTrajectory{std::move(checked.design), std::move(trajectory), evaluation, checked.metrics};
      result.best_generation = generation;
      best_key = ind.objectives;
    }
    verify_ms += msSince(t0);
    return ok;
  };
  auto bestFeasible = [](const std::vector<Individual>& population) -> const Individual* {
    const Individual* best = nullptr;
    for (const auto& ind : population)
      if (ind.feasible() && (!best || better(ind.objectives, best->objectives))) best = &ind;
    return best;
  };
  Nsga2Observer incumbents;
  if (incumbent_every > 0) {
    ns.observer_every = incumbent_every;
    incumbents = [&](int generation, const std::vector<Individual>& population) {
      if (const Individual* best = bestFeasible(population)) tryCandidate(*best, generation);
      return true;
    };
  }
  const Nsga2Result run = runNsga2(sop, initial, ns, incumbents);
  result.generations_run = run.generations_run;
  result.evaluations = run.evaluations;
  result.timing.optimisation_ms = msSince(t_opt) - verify_ms;

  // The final population, best first, until one passes (or none can beat the incumbent).
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < run.population.size(); ++i)
    if (run.population[i].feasible()) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return better(run.population[a].objectives, run.population[b].objectives);
  });
  for (std::size_t i : order) {
    if (result.best && !better(run.population[i].objectives, best_key)) break;
    if (tryCandidate(run.population[i], run.generations_run)) break;
  }
  result.timing.verification_ms = verify_ms;
  if (!result.best) {
    result.status = PlanStatus::no_feasible_trajectory;
    result.reason = "no feasible " + std::string(toString(objective)) + " benchmark after " +
                    std::to_string(result.generations_run) + " generations (" +
                    std::to_string(result.rejected_by_dense_check) + " candidates rejected by the dense check: " +
                    std::to_string(result.rejections.collision) + " collision, " +
                    std::to_string(result.rejections.acceleration) + " acceleration up to " +
                    describe(result.rejections.worst_acceleration) + " m/s², " +
                    std::to_string(result.rejections.speed) + " speed, " + std::to_string(result.rejections.bounds) +
                    " bounds)";
  } else if (run.deadline_reached) {
    result.status = PlanStatus::time_limit;
    result.reason = "time limit of " + describe(settings.time_limit) + " s reached after " +
                    std::to_string(result.generations_run) + " generations";
  } else {
    result.status = PlanStatus::ok;
  }
  result.timing.total_ms = msSince(t_start);
  return result;
}

}  // namespace arena::study
