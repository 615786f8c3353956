// Single-objective benchmark runs on the real map (examples/powerline.yaml) with tiny budgets, and one study
// task of each kind end to end.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "arena/core/error.hpp"
#include "arena/io/scenario_io.hpp"
#include "arena/objectives/dense_check.hpp"
#include "arena/objectives/trajectory_evaluator.hpp"
#include "arena/study/analysis.hpp"
#include "arena/study/benchmark.hpp"
#include "arena/study/study.hpp"

namespace {

using namespace arena;
using namespace arena::study;

struct Fixture {
  Scenario scenario;
  LoadedEnvironment loaded;
  PlanningProblem problem;
};

const Fixture& fixture() {
  static const std::unique_ptr<Fixture> f = [] {
    auto out = std::make_unique<Fixture>();
    out->scenario = loadScenario(std::string(ARENA_SOURCE_DIR) + "/examples/powerline.yaml");
    out->loaded = buildEnvironment(out->scenario);
    out->problem = planningProblem(out->scenario, out->loaded.environment);
    return out;
  }();
  return *f;
}

PlannerSettings tiny(int generations) {
  PlannerSettings s = fixture().scenario.planner;
  s.node_spacing = 5.0;
  s.generations = generations;
  s.population = 16;
  s.seed = 11;
  return s;
}

TEST(Benchmark, PaperBudget) {
  const PlannerSettings s = paperBenchmarkSettings(PlannerSettings{});
  EXPECT_DOUBLE_EQ(s.node_spacing, 2.0);
  EXPECT_EQ(s.generations, 2500);
  EXPECT_EQ(s.population, 200);
  EXPECT_EQ(s.samples, 50);
}

TEST(Benchmark, ObjectiveNames) {
  EXPECT_EQ(parseObjective("safety"), Objective::safety);
  EXPECT_STREQ(toString(Objective::energy), "energy");
  try {
    parseObjective("speed", "--objectives");
    ADD_FAILURE();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("--objectives = 'speed'"), std::string::npos);
  }
}

// The wrapper minimises the named objective: with the same seed, more generations never give a worse best
// (the engine is elitist and the first generations are the same), and the result is the evaluator's value of a
// trajectory that passed the dense check: both re-run here on the recorded design.
TEST(Benchmark, EachObjectiveIsMinimisedAndDenselyChecked) {
  const auto& f = fixture();
  for (Objective o : {Objective::time, Objective::safety, Objective::energy}) {
    SCOPED_TRACE(toString(o));
    const PlannerSettings settings = tiny(24);
    const BenchmarkResult a = runSingleObjective(f.problem, tiny(4), o);
    const BenchmarkResult b = runSingleObjective(f.problem, settings, o);
    ASSERT_TRUE(a.best && b.best) << a.reason << " / " << b.reason;
    EXPECT_EQ(a.generations_run, 4);
    EXPECT_EQ(b.evaluations, 16u * 25u);
    EXPECT_LE(objectiveValue(b.best->evaluation, o), objectiveValue(a.best->evaluation, o));
    const PlannedTrajectory& best = *b.best;

    // The recorded design re-evaluated by an evaluator built here from the problem and the settings: the
    // recorded objectives exactly (tolerance 0: the same design through the same deterministic evaluation; any
    // difference means the result's objectives are not its design's).
    TrajectoryProblemDefinition def;
    def.environment = f.problem.environment;
    def.start = f.problem.start;
    def.goal = f.problem.goal;
    def.degree = settings.degree;
    def.interior_points = b.control_points - 2;
    def.samples = settings.samples;
    def.limits = f.problem.limits;
    def.objectives = f.problem.objectives;
    def.energy = f.problem.energy;
    def.min_weight = settings.min_weight;
    def.max_weight = settings.max_weight;
    const TrajectoryEvaluator evaluator(def);
    ASSERT_EQ(best.design.size(), evaluator.layout().dimension());
    const TrajectoryEvaluation again = evaluator.evaluate(best.design);
    EXPECT_TRUE(again.feasible());
    EXPECT_EQ(again.time, best.evaluation.time);
    EXPECT_EQ(again.safety, best.evaluation.safety);
    EXPECT_EQ(again.energy, best.evaluation.energy);
    EXPECT_EQ(again.max_acceleration, best.evaluation.max_acceleration);
    // The recorded trajectory is the design's curve.
    const std::vector<ControlPoint> recorded = best.trajectory.controlPoints();
    const std::vector<ControlPoint> rebuilt = evaluator.trajectory(best.design.data()).controlPoints();
    ASSERT_EQ(rebuilt.size(), recorded.size());
    for (std::size_t k = 0; k < recorded.size(); ++k) {
      EXPECT_EQ(rebuilt[k].position, recorded[k].position) << k;
      EXPECT_EQ(rebuilt[k].speed, recorded[k].speed) << k;
      EXPECT_EQ(rebuilt[k].weight, recorded[k].weight) << k;
    }

    // The dense check run here on that curve: the recorded metrics exactly (the same deterministic check),
    // within the hard limits.
    const TrajectoryMetrics dense = denseCheck(evaluator.trajectory(best.design.data()), *f.problem.environment,
                                               f.problem.energy, f.problem.limits, settings.dense_samples);
    EXPECT_TRUE(meetsLimits(dense, f.problem.limits));
    EXPECT_TRUE(dense.collision_free);
    EXPECT_GE(dense.min_clearance_m, f.scenario.robot_radius);
    EXPECT_EQ(dense.min_clearance_m, best.metrics.min_clearance_m);
    EXPECT_EQ(dense.duration_s, best.metrics.duration_s);
    EXPECT_EQ(dense.energy_J, best.metrics.energy_J);
    EXPECT_EQ(dense.max_accel_mps2, best.metrics.max_accel_mps2);
  }
}

TEST(Benchmark, TimeBenchmarkIsFasterThanTheEnergyAndSafetyBenchmarks) {
  // The time run minimises time, so after the same budget its trajectory is faster than the other two runs'
  // (the safety run without its time tie-break).
  const auto& f = fixture();
  const BenchmarkResult t = runSingleObjective(f.problem, tiny(40), Objective::time);
  const BenchmarkResult s = runSingleObjective(f.problem, tiny(100), Objective::safety, 10, false);
  const BenchmarkResult e = runSingleObjective(f.problem, tiny(40), Objective::energy);
  ASSERT_TRUE(t.best && s.best && e.best);
  EXPECT_LT(t.best->evaluation.time, s.best->evaluation.time);
  EXPECT_LT(e.best->evaluation.energy, s.best->evaluation.energy);
  EXPECT_LE(s.best->evaluation.safety, t.best->evaluation.safety);
}

TEST(Benchmark, SafetyTiesAreBrokenByTime) {
  // On the real map many paths cost 0 safety; alone, the safety run returns a slow one; with the tie-break
  // (the default) the fastest of them it met. 100 generations: from the cleared rope (clearSeedPath) the
  // population starts on the short path next to the voxels, and 60 left the alone run at 0.012.
  const auto& f = fixture();
  const BenchmarkResult alone = runSingleObjective(f.problem, tiny(100), Objective::safety, 10, false);
  const BenchmarkResult tied = runSingleObjective(f.problem, tiny(100), Objective::safety, 10, true);
  ASSERT_TRUE(alone.best && tied.best);
  EXPECT_DOUBLE_EQ(alone.best->evaluation.safety, 0.0);
  EXPECT_DOUBLE_EQ(tied.best->evaluation.safety, 0.0);
  EXPECT_LT(tied.best->evaluation.time, alone.best->evaluation.time);
}

TEST(Benchmark, TwoThreadsGiveTheRunOfOne) {
  // Evaluation is the engine's only parallel part: the same seed gives the same run on one thread and on two.
  const auto& f = fixture();
  PlannerSettings s = tiny(6);
  s.threads = 1;
  const BenchmarkResult one = runSingleObjective(f.problem, s, Objective::energy);
  s.threads = 2;
  const BenchmarkResult two = runSingleObjective(f.problem, s, Objective::energy);
  ASSERT_TRUE(one.best && two.best) << one.reason << " / " << two.reason;
  EXPECT_EQ(two.best->design, one.best->design);
  EXPECT_EQ(two.best->evaluation.energy, one.best->evaluation.energy);
  EXPECT_EQ(two.best_generation, one.best_generation);
  EXPECT_EQ(two.evaluations, one.evaluations);
  EXPECT_EQ(two.rejected_by_dense_check, one.rejected_by_dense_check);
}

TEST(StudyTask, OneRunOfEachKind) {
  const auto& f = fixture();
  const PlannerSettings s = tiny(8);
  const StudyRecord bench = runTask(benchmarkTasks(1, 3)[0], f.problem, s, s, {}, SelectionMethod::paper, "map");
  EXPECT_EQ(bench.status, "ok");
  ASSERT_EQ(bench.front.size(), 1u);
  EXPECT_EQ(bench.population, 16);
  EXPECT_EQ(bench.task.key, "time/run=0");

  StudyTask point = sensitivityTasks(1, 0.5, 3)[0];  // k = (0, 0, 1): the most energy-efficient member
  const StudyRecord sens = runTask(point, f.problem, s, s, {}, SelectionMethod::paper, "map");
  ASSERT_FALSE(sens.front.empty());
  ASSERT_GE(sens.selected, 0);
  for (const auto& m : sens.front) EXPECT_LE(sens.front[sens.selected].energy, m.energy);

  StudyTask risk = riskTasks(1, 1.0, {"battery"}, 3)[1];  // battery = 1
  const StudyRecord r = runTask(risk, f.problem, s, s, VotingCoefficients{}, SelectionMethod::paper, "map");
  EXPECT_EQ(r.selection, SelectionMethod::paper);
  EXPECT_EQ(r.coefficients.clearance, 0.0);
  ASSERT_GE(r.selected, 0);
  // battery 1: s = -1, k_S = 0, k_T = γ 2/3, k_E = γ 1.5/3 (eq. coefficient_adjustment_functions).
  EXPECT_NEAR(r.coefficients.safety, 0.0, 1e-12);
  EXPECT_NEAR(r.coefficients.time, 2.0 / 3.5, 1e-12);
  EXPECT_NEAR(r.coefficients.energy, 1.5 / 3.5, 1e-12);

  // The same front voted at three levels: one plan, the front of runTask with that seed, each level's vote.
  std::vector<StudyTask> levels = riskTasks(1, 0.5, {"battery", "wind"}, 3, true);
  ASSERT_EQ(levels.size(), 6u);
  const std::vector<StudyRecord> shared = runSharedFront(levels, f.problem, s, VotingCoefficients{}, SelectionMethod::paper, "map");
  ASSERT_EQ(shared.size(), levels.size());
  StudyTask alone = risk;
  alone.seed = levels[0].seed;
  const StudyRecord reference = runTask(alone, f.problem, s, s, VotingCoefficients{}, SelectionMethod::paper, "map");
  ASSERT_GT(reference.front.size(), 2u);
  for (std::size_t i = 0; i < shared.size(); ++i) {
    const StudyRecord& v = shared[i];
    EXPECT_EQ(v.task.key, levels[i].key);
    ASSERT_EQ(v.front.size(), reference.front.size());
    for (std::size_t m = 0; m < v.front.size(); ++m) EXPECT_EQ(v.front[m].time, reference.front[m].time);
    const VotingCoefficients k =
        coefficientsFromRisks(parseRisks(levels[i].risk + "=" + describe(levels[i].level)), VotingCoefficients{});
    EXPECT_DOUBLE_EQ(v.coefficients.safety, k.safety);
    std::vector<std::array<double, 3>> objectives;
    for (const auto& m : v.front) objectives.push_back({m.time, m.safety, m.energy});
    EXPECT_EQ(v.selected, static_cast<int>(vote(objectives, k))) << v.task.key;
  }
  // battery = 1 (index 2) picks from time and energy only; wind = 1 (index 5) weighs safety most.
  EXPECT_LE(shared[5].front[shared[5].selected].safety, shared[2].front[shared[2].selected].safety);
  levels[1].seed += 1;
  EXPECT_THROW(runSharedFront(levels, f.problem, s, VotingCoefficients{}, SelectionMethod::paper, "map"), InvalidInput);
  EXPECT_THROW(runSharedFront({}, f.problem, s, VotingCoefficients{}, SelectionMethod::paper, "map"), InvalidInput);
}

// The arena selection on one real front voted at every level of the four risks: each vote is arenaVote with
// arenaCoefficients, and the response is monotone for every risk (min clearance non-decreasing in wind,
// communication and localization, duration non-increasing in battery), as select/vote.hpp promises.
TEST(StudyTask, ArenaSelectionOnASharedFrontIsMonotone) {
  const auto& f = fixture();
  const PlannerSettings s = tiny(8);
  const VotingCoefficients base{0.25, 0.5, 0.25};
  const std::vector<StudyTask> levels =
      riskTasks(1, 0.1, {"wind", "communication", "localization", "battery"}, 3, true);
  const std::vector<StudyRecord> records = runSharedFront(levels, f.problem, s, base, SelectionMethod::arena, "map");
  ASSERT_EQ(records.size(), 44u);
  ASSERT_GT(records.front().front.size(), 2u);
  const std::vector<VoteCandidate> candidates = voteCandidates(records.front().front);
  for (const auto& r : records) {
    EXPECT_EQ(r.selection, SelectionMethod::arena);
    const VotingCoefficients k = arenaCoefficients(parseRisks(r.task.risk + "=" + describe(r.task.level)), base);
    EXPECT_DOUBLE_EQ(r.coefficients.clearance, k.clearance) << r.task.key;
    EXPECT_DOUBLE_EQ(r.coefficients.time, k.time) << r.task.key;
    EXPECT_EQ(r.selected, static_cast<int>(arenaVote(candidates, k))) << r.task.key;
  }
  EXPECT_GT(records[10].coefficients.clearance, 0.0);  // wind = 1
  const RiskSummary summary = summariseRisks(records, std::nullopt);
  EXPECT_EQ(summary.selection, SelectionMethod::arena);
  EXPECT_EQ(summary.fronts, 1);
  ASSERT_EQ(summary.responses.size(), 4u);
  for (const auto& response : summary.responses) {
    SCOPED_TRACE(response.risk);
    EXPECT_TRUE(response.shared_fronts);
    EXPECT_EQ(response.sweeps, 1);
    EXPECT_EQ(response.monotone, 1);
    EXPECT_DOUBLE_EQ(response.monotone_percent, 100.0);
    if (response.non_decreasing)
      EXPECT_GE(response.last, response.first);
    else
      EXPECT_LE(response.last, response.first);
  }

  // A sensitivity point under arena: arenaVote with the point's weights and no clearance weight; k = (0, 0, 1)
  // picks the member of least energy as flown (energy_J).
  const StudyTask point = sensitivityTasks(1, 0.5, 3)[0];
  const StudyRecord sens = runTask(point, f.problem, s, s, {}, SelectionMethod::arena, "map");
  ASSERT_GE(sens.selected, 0);
  EXPECT_EQ(sens.coefficients.clearance, 0.0);
  EXPECT_DOUBLE_EQ(sens.coefficients.energy, 1.0);
  for (const auto& m : sens.front) EXPECT_LE(sens.front[sens.selected].energy_J, m.energy_J);
}

}  // namespace
