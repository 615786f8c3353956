#pragma once
/// @file The paper's single-objective benchmarks (Sec. V-B): the multi-objective problem turned into one
/// problem per criterion (time, safety, energy), same seeding, same hard constraints, same dense check.
///
/// How one objective is optimised: arena's NSGA-II engine (include/arena/optimize/nsga2.hpp) on a wrapper
/// problem with that one objective and the same total constraint violation. With one objective, NSGA-II's
/// non-dominated sorting under constrained domination is a total order (feasible first, then by the
/// objective; infeasible ones by violation) and crowding only breaks ties between equal ranks, so the engine
/// is an elitist (μ + μ) genetic algorithm with binary tournaments, SBX and polynomial mutation: the same
/// operators and parameters as the multi-objective planner, so that a gap to the benchmark measures the cost
/// of the trade-off, not of a different search.
///
/// Safety ties: a path at least r_sdf,max from every voxel and r_ch from every zone costs 0, and there are many;
/// minimising safety alone returns any of them, typically a slow detour (1219 s instead of about 40 s on the
/// real map), which makes the benchmark ranges of duration and energy meaningless. With
/// `safety_time_tie_break` (the default) the minimised value is F_Safety + 1e-9 F_Time (F_Time in s): the
/// engine selects by comparison only, so among equal safety costs the faster wins with full pressure, while a
/// safety cost is traded for time only where 1e-9 per second outweighs it (at most 1e-6 for a 1000 s path).
/// A two-objective (safety, time) wrapper was tried first: its search spreads along the time axis and, at small
/// budgets, ends with a worse safety than the safety run alone.
///
/// The benchmark value of a run is the best trajectory that passes the planner's dense check among the final
/// population and the incumbents met during the run: every `incumbent_every` generations the best feasible
/// member, if it improved on the last one tried, is densely checked and kept when it passes. Without this a
/// single-objective population converges to one point, and when the optimiser's constraint rows miss an
/// acceleration peak of that point (the dense check's 40 times more rows find it), the whole final
/// population fails the check and the run returns nothing.

#include <optional>
#include <string>

#include "arena/planner/planner.hpp"

namespace arena::study {

/// The three criteria of the paper, in the order of TrajectoryEvaluation (time, safety, energy).
enum class Objective { time = 0, safety = 1, energy = 2 };
const char* toString(Objective objective);
/// "time", "safety" or "energy"; throws InvalidInput naming `field` otherwise.
Objective parseObjective(const std::string& text, const std::string& field = "objective");
/// The objective's value in an evaluation.
double objectiveValue(const TrajectoryEvaluation& evaluation, Objective objective);

/// The paper's benchmark budget on top of `base`: δ_rope 2 m, N_gen 2500, N_pop 200 (N_nurbs unchanged).
PlannerSettings paperBenchmarkSettings(PlannerSettings base);

struct BenchmarkResult {
  PlanStatus status = PlanStatus::no_path;  ///< ok / time_limit with `best`, otherwise no trajectory
  std::string reason;
  Objective objective = Objective::time;
  std::optional<PlannedTrajectory> best;    ///< the best feasible member passing the dense check
  int control_points = 0;                   ///< of the design (rope nodes)
  SeedClearing seed_clearing;               ///< what clearSeedPath did to the rope
  int generations_run = 0;
  std::size_t evaluations = 0;
  int rejected_by_dense_check = 0;          ///< candidates (incumbents and final members) that failed the check
  PlanResult::Rejections rejections;        ///< why (one candidate may count under several)
  int best_generation = -1;                 ///< the generation `best` was found in
  PlanTiming timing;
};

/// One single-objective run (deterministic for settings.seed; settings.threads evaluation threads).
/// Throws InvalidInput on bad settings or problem, like plan().
BenchmarkResult runSingleObjective(const PlanningProblem& problem, const PlannerSettings& settings,
                                   Objective objective, int incumbent_every = 10, bool safety_time_tie_break = true);

}  // namespace arena::study
