// A scenario of the repository loaded as `arena plan` loads it (scenario, environment with its distance field,
// planning problem), for tests that plan on it.
#pragma once

#include <memory>
#include <string>

#include "arena/io/scenario_io.hpp"

namespace arena::test {

struct LoadedExample {
  Scenario scenario;
  LoadedEnvironment loaded;
  PlanningProblem problem;
};

/// `relative_path` from the source tree (e.g. "examples/powerline.yaml"), with its planner's generations
/// replaced by `generations` to keep tests fast.
inline std::unique_ptr<LoadedExample> loadExample(const std::string& relative_path, int generations) {
  auto x = std::make_unique<LoadedExample>();
  x->scenario = loadScenario(std::string(ARENA_SOURCE_DIR) + "/" + relative_path);
  x->scenario.planner.generations = generations;
  x->loaded = buildEnvironment(x->scenario);
  x->problem = planningProblem(x->scenario, x->loaded.environment);
  return x;
}

}  // namespace arena::test
