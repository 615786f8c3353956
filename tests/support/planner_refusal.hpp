// plan() refusing bad PlannerSettings: InvalidInput whose message names the field.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "arena/core/error.hpp"
#include "arena/planner/planner.hpp"

namespace arena::test {

/// Expects plan() on an empty problem to throw InvalidInput naming `field` (settings are validated first).
inline void expectRefused(const PlannerSettings& settings, const std::string& field) {
  try {
    plan(PlanningProblem{}, settings);
    ADD_FAILURE() << "expected InvalidInput for " << field;
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

}  // namespace arena::test
