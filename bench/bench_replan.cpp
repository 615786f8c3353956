// Replanning latency on the real-map example (examples/powerline.yaml, map_test_3) at the paper's defaults,
// one thread: a replan from a mid-flight state (position, speed, velocity direction) cold (RRT-Rope + the
// Gaussian filter, 1000 generations) and warm-started (the previous front shifted to the state, plus RRT-Rope,
// with the early stop of docs/mission.md). Map load and distance field excluded.
//   build-mission/bench/bench_replan [--runs R] [--at T] [--replan-generations G] [--stall S] [--refinement-start F]
// Prints the flown trajectory's continuation as a fitted and a resampled warm-start guide, one line per run and
// the medians (wall: PlanTiming::total_ms; CPU: the process's clock()).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <limits>
#include <vector>

#include "arena/io/scenario_io.hpp"
#include "arena/mission/mission.hpp"
#include "arena/objectives/trajectory_evaluator.hpp"

using namespace arena;

static double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : (v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]));
}

struct Variant {
  Variant(const char* n, bool w, int g, int s) : name(n), warm(w), generations(g), stall(s) {}
  const char* name;
  bool warm;
  int generations, stall;
  std::vector<double> wall, cpu, gens, best_time, best_safety, best_energy, front;
};

int main(int argc, char** argv) {
  int runs = 7, replan_generations = MissionSettings{}.replan_generations, stall = MissionSettings{}.stall_generations;
  double at = 10.0, refinement_start = -1.0;  // < 0: the scenario's
  for (int i = 1; i + 1 < argc; ++i) {
    if (!std::strcmp(argv[i], "--runs")) runs = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--at")) at = std::atof(argv[i + 1]);
    if (!std::strcmp(argv[i], "--replan-generations")) replan_generations = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--stall")) stall = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--refinement-start")) refinement_start = std::atof(argv[i + 1]);
  }
  const Scenario scenario = loadScenario(std::string(ARENA_SOURCE_DIR) + "/examples/powerline.yaml");
  const LoadedEnvironment loaded = buildEnvironment(scenario);
  const PlanningProblem problem = planningProblem(scenario, loaded.environment);
  const PlanResult first = plan(problem, scenario.planner);
  if (first.pareto.empty()) {
    std::printf("the first plan found no trajectory: %s\n", first.reason.c_str());
    return 1;
  }
  const std::size_t chosen = selectTrajectory(first.pareto, {}, scenario.base_coefficients, scenario.selection).index;
  const Trajectory& flying = first.pareto[chosen].trajectory;
  const SampledTrajectory timed = flying.sample(2000, scenario.limits.min_speed);
  std::size_t j = 0;
  while (j + 1 < timed.samples.size() && timed.samples[j].t < at) ++j;
  const TrajectorySample state = flying.state(timed.samples[j].u);
  PlanningProblem replan = problem;
  replan.start = {state.position, std::min(state.speed, scenario.limits.max_speed)};
  replan.start_direction = state.velocity;
  std::printf("first plan: front %zu, flying %zu (%.1f s); replan at t = %.2f s from (%.2f, %.2f, %.2f) at %.2f m/s\n",
              first.pareto.size(), chosen, timed.duration(), timed.samples[j].t, state.position.x(),
              state.position.y(), state.position.z(), state.speed);
  const auto warm_paths = warmStartPaths(first.pareto, chosen, replan.start, scenario.limits.min_speed,
                                         static_cast<std::size_t>(scenario.planner.population - 1));

  // How faithfully the warm start carries the trajectory being flown into the replan: its guide (warm_paths[0])
  // fitted by least squares, as the planner does, and resampled at equal arc length, evaluated on the replan's
  // problem (the rope of a one-generation replan sets the control-point count), beside the time left by flying on.
  {
    PlannerSettings s = scenario.planner;
    s.generations = 1;
    const PlanResult layout_run = plan(replan, s);
    const TrajectoryEvaluator evaluator(trajectoryProblemDefinition(replan, s, layout_run.seed_path.nodes));
    const DesignVectorLayout& layout = evaluator.layout();
    const Vec3 p1 = replan.start.position + 0.5 * s.node_spacing * replan.start_direction.normalized();
    const auto evaluate = [&](std::vector<ControlPoint> points) {
      for (auto& p : points) p.speed = std::clamp(p.speed, scenario.limits.min_speed, scenario.limits.max_speed);
      points[1].position = p1;  // the pinned start tangent, as the planner's bounds hold it
      return evaluator.evaluate(layout.encode(points));
    };
    const int count = layout.controlPointCount();
    const TrajectoryEvaluation fitted = evaluate(fitControlPoints(warm_paths[0], s.degree, count, p1));
    const TrajectoryEvaluation resampled = evaluate(resamplePath(warm_paths[0], count));
    std::printf("the flown trajectory's continuation: %.3f s left by flying on; as a warm-start guide fitted %.3f s "
                "(acceleration %.2f m/s^2), resampled %.3f s (%.2f m/s^2)\n",
                timed.duration() - timed.samples[j].t, fitted.time, fitted.max_acceleration, resampled.time,
                resampled.max_acceleration);
  }

  std::vector<Variant> variants = {{"cold (RRT-Rope + Gaussian, paper defaults)", false, scenario.planner.generations, 0},
                                   {"warm (shifted front + RRT-Rope, early stop)", true, replan_generations, stall},
                                   {"warm, no early stop", true, scenario.planner.generations, 0}};
  for (int r = 0; r < runs; ++r) {
    for (auto& v : variants) {
      PlannerSettings s = scenario.planner;
      s.threads = 1;
      s.seed = 100 + r;
      s.generations = v.generations;
      s.stall_generations = v.stall;
      if (v.warm) s.warm_start = warm_paths;
      if (refinement_start >= 0) s.refinement_start = refinement_start;
      const std::clock_t cpu0 = std::clock();
      const PlanResult result = plan(replan, s);
      const double cpu = 1000.0 * (std::clock() - cpu0) / CLOCKS_PER_SEC;
      double bt = std::numeric_limits<double>::infinity(), bs = bt, be = bt;
      for (const auto& t : result.pareto) {
        bt = std::min(bt, t.evaluation.time);
        bs = std::min(bs, t.evaluation.safety);
        be = std::min(be, t.evaluation.energy);
      }
      v.wall.push_back(result.timing.total_ms);
      v.cpu.push_back(cpu);
      v.gens.push_back(result.generations_run);
      v.best_time.push_back(bt);
      v.best_safety.push_back(bs);
      v.best_energy.push_back(be);
      v.front.push_back(static_cast<double>(result.pareto.size()));
      std::printf("run %d %-44s %s: %4d generations, front %2zu, wall %.1f ms (seeding %.1f, optimisation %.1f, "
                  "verification %.1f), CPU %.1f ms; best time %.3f s, safety %.5f, energy %.0f J\n",
                  r, v.name, toString(result.status), result.generations_run, result.pareto.size(),
                  result.timing.total_ms, result.timing.seeding_ms, result.timing.optimisation_ms,
                  result.timing.verification_ms, cpu, bt, bs, be);
    }
  }
  std::printf("\nmedians over %d runs (one thread):\n", runs);
  for (const auto& v : variants)
    std::printf("  %-44s wall %.1f ms, CPU %.1f ms, %.0f generations, front %.0f; best time %.3f s, safety %.5f, "
                "energy %.0f J\n",
                v.name, median(v.wall), median(v.cpu), median(v.gens), median(v.front), median(v.best_time),
                median(v.best_safety), median(v.best_energy));
  return 0;
}
