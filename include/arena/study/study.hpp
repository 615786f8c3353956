#pragma once
/// @file The paper's experiments (Sec. V) as lists of independent runs: single-objective benchmarks, the
/// sensitivity study of the voting coefficients (Fig. 4) and the risk sweeps (Fig. 5). Each run has a key
/// that names it, and a seed derived from the study seed and that key alone, so the same run gets the same
/// seed whatever the number of runs, the shard or the thread that executes it. Results are StudyRecords, one
/// per run (JSON lines in include/arena/io/study_io.hpp), merged and analysed afterwards
/// (include/arena/study/analysis.hpp).

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "arena/planner/planner.hpp"
#include "arena/study/benchmark.hpp"

namespace arena::study {

enum class StudyKind { benchmark, sensitivity, risks };
const char* toString(StudyKind kind);
StudyKind parseStudyKind(const std::string& text, const std::string& field = "study");

/// One run of a study.
struct StudyTask {
  StudyKind kind = StudyKind::benchmark;
  std::string key;  ///< unique in the study, e.g. "time/run=3", "kT=0.1,kS=0.2,kE=0.7/run=1", "wind=0.3/run=0"
  int run = 0;      ///< repetition index at this point
  std::uint64_t seed = 1;
  Objective objective = Objective::time;  ///< benchmark
  VotingCoefficients coefficients;        ///< sensitivity: the (normalised) k_T, k_S, k_E voted with
  std::string risk;                       ///< risks: "wind", "communication", "localization" or "battery"
  double level = 0;                       ///< risks: its value, the others 0
};

/// A front member as written: the optimiser's objectives and the dense check's metrics.
struct FrontMember {
  double time = 0, safety = 0, energy = 0;                      ///< F_Time (s), F_Safety, F_Energy (J)
  double duration_s = 0, energy_J = 0, length_m = 0;            ///< dense check
  double mean_clearance_m = 0, min_clearance_m = 0;             ///< dense check
};
FrontMember frontMember(const PlannedTrajectory& trajectory);
/// What the selections read of a member (select/vote.hpp): its objectives and dense-check metrics.
VoteCandidate voteCandidate(const FrontMember& member);
std::vector<VoteCandidate> voteCandidates(const std::vector<FrontMember>& front);

/// The outcome of one run.
struct StudyRecord {
  StudyTask task;
  std::string scenario;                  ///< the scenario's name
  std::string status = "no_path";        ///< PlanStatus name
  std::string reason;
  std::vector<FrontMember> front;        ///< benchmark: the one best member (or none); else the Pareto front
  int selected = -1;                     ///< index into `front` of the voted trajectory (sensitivity, risks)
  SelectionMethod selection = SelectionMethod::paper;  ///< the rule of the vote (records without one: paper)
  PlannerMethod method = PlannerMethod::arena;         ///< the planner of the run (records without one: arena)
  VotingCoefficients coefficients;       ///< the coefficients of the vote (`clearance` 0 under paper)
  double node_spacing = 0;               ///< δ_rope of the run (m)
  int generations = 0, population = 0;   ///< N_gen, N_pop of the run
  int generations_run = 0;
  std::size_t evaluations = 0;
  int rejected_by_dense_check = 0;
  double total_ms = 0;                   ///< wall time of the plan (without map and field)
  std::string source;                    ///< "FILE:LINE" it was read from (readRecords), for messages
};

/// splitmix64 of the study seed and the FNV-1a hash of the key.
std::uint64_t runSeed(std::uint64_t study_seed, const std::string& key);

/// `runs` single-objective runs per objective (R of the paper), for the named objectives (default all three).
/// Keys are "<objective>/run=<r>", or "<objective>/<budget_tag>/run=<r>" with a non-empty `budget_tag` (used for
/// budgets other than the paper's, so that runs of several budgets merge into one benchmark set).
std::vector<StudyTask> benchmarkTasks(int runs, std::uint64_t study_seed,
                                      const std::vector<Objective>& objectives = {Objective::time, Objective::safety,
                                                                                  Objective::energy},
                                      const std::string& budget_tag = "");
/// "" for the paper's benchmark budget (δ_rope 2 m, 2500 × 200), else "ds=<δ>,gen=<N_gen>,pop=<N_pop>"; under
/// planner.method paper ",method=paper" follows (or "method=paper" alone), so that both methods' runs merge into
/// one benchmark set.
std::string budgetTag(const PlannerSettings& settings);
/// The simplex k_T + k_S + k_E = 1 with `step` (1/step must be an integer up to 100), `runs` plans per point.
std::vector<StudyTask> sensitivityTasks(int runs, double step, std::uint64_t study_seed);
/// Each named risk from 0 to 1 with `step`, the others 0, `runs` plans per level: keys "<risk>=<level>/run=<r>",
/// each with its own seed. With `shared_fronts`, `runs` plans in all, each voted at every level of every risk
/// (the vote's effect alone, as a drone re-votes on its front when the risks change): keys
/// "<risk>=<level>/front=<r>", whose seed derives from "front=<r>" alone, so the tasks of one front share it.
std::vector<StudyTask> riskTasks(int runs, double step, const std::vector<std::string>& risks,
                                 std::uint64_t study_seed, bool shared_fronts = false);
/// The tasks grouped by seed, in the order of each group's first task: tasks with one seed plan one front.
std::vector<std::vector<StudyTask>> groupBySeed(const std::vector<StudyTask>& tasks);

/// The tasks of shard `index` of `count` (every count-th task from `index`; with `whole_groups`, every
/// count-th group of groupBySeed, so that a shared front is planned in one shard); throws unless
/// 0 <= index < count.
std::vector<StudyTask> shardTasks(const std::vector<StudyTask>& tasks, int index, int count, bool whole_groups = false);
/// Parses "i/n" (0-based i < n). Throws InvalidInput naming --shard.
std::pair<int, int> parseShard(const std::string& text);

/// The selection of one sensitivity or risk task on a front (non-empty), with `selection`'s rule: its index,
/// and the coefficients used in `coefficients`. A sensitivity point's (k_T, k_S, k_E) are voted directly:
/// `vote` on the objectives' ranks under paper, `arenaVote` with clearance 0 under arena. A risk level goes
/// through selectMember (coefficientsFromRisks or arenaCoefficients of `base`).
int selectForTask(const StudyTask& task, SelectionMethod selection, const std::vector<FrontMember>& front,
                  const VotingCoefficients& base, VotingCoefficients& coefficients);

/// Runs one task: runSingleObjective with `benchmark_settings` for benchmarks, plan() + selectForTask with
/// `plan_settings` otherwise (base coefficients for the risk sweeps: `base`). The task's seed replaces the
/// settings' seed. Expected failures are records with a status; bad input throws.
StudyRecord runTask(const StudyTask& task, const PlanningProblem& problem, const PlannerSettings& plan_settings,
                    const PlannerSettings& benchmark_settings, const VotingCoefficients& base,
                    SelectionMethod selection, const std::string& scenario_name);
/// Runs sensitivity or risk tasks that share one seed (groupBySeed) with a single plan: one record per task,
/// each the same front voted with the task's coefficients by `selection`'s rule. Throws InvalidInput for an
/// empty group, mixed seeds or benchmark tasks.
std::vector<StudyRecord> runSharedFront(const std::vector<StudyTask>& tasks, const PlanningProblem& problem,
                                        const PlannerSettings& plan_settings, const VotingCoefficients& base,
                                        SelectionMethod selection, const std::string& scenario_name);

/// Runs the groups of tasks (each group run together, as runSharedFront does) on `threads` worker threads,
/// each plan single-threaded; `done` is called under a lock, in completion order, for each record of a group.
/// An exception in a group stops the others from starting and is rethrown.
void runTaskGroups(const std::vector<std::vector<StudyTask>>& groups, int threads,
                   const std::function<std::vector<StudyRecord>(const std::vector<StudyTask>&)>& run,
                   const std::function<void(const StudyRecord&)>& done);

}  // namespace arena::study
