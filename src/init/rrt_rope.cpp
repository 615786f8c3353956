#include "arena/init/rrt_rope.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include "arena/core/error.hpp"
#include "arena/environment/environment.hpp"
#include "arena/init/lattice_path.hpp"

namespace arena {
namespace {

// ---- OMPL glue (OMPL types stay in this file) ----

namespace ob = ompl::base;
namespace og = ompl::geometric;

Vec3 toVec(const ob::State* state) {
  const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  return {s->values[0], s->values[1], s->values[2]};
}

/// OMPL's RealVectorStateSampler with its RNG set to a local seed. OMPL's RNG::setSeed is process-global
/// and ignored (with a warning) once any RNG exists, so per-call determinism comes from the sampler's own
/// RNG member, which RNG::setLocalSeed resets (see docs/seeding.md).
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint_fast32_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

/// OMPL's 3-D real vector space without the default random linear projection, which RRT-Connect never
/// uses. Building it (ProjectionMatrix::ComputeRandom) allocates Eigen matrices inside libompl; under
/// AddressSanitizer arena's own Eigen code is compiled with Eigen's hand-made aligned allocator (Eigen turns
/// off its glibc-malloc shortcut when __SANITIZE_ADDRESS__ is defined), and libompl's calls to Eigen's inline
/// allocation functions bind to arena's copies, so libompl would free() a pointer it did not malloc().
class PositionSpace : public ob::RealVectorStateSpace {
 public:
  PositionSpace() : ob::RealVectorStateSpace(3) {}
  void registerProjections() override {}
};

/// Exact motion validation by Environment::segmentFree (no discretisation, no unchecked gap).
class ExactMotionValidator : public ob::MotionValidator {
 public:
  ExactMotionValidator(const ob::SpaceInformationPtr& si, const Environment& env) : ob::MotionValidator(si), env_(env) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = env_.segmentFree(toVec(s1), toVec(s2));
    ok ? ++valid_ : ++invalid_;
    return ok;
  }

  /// The free prefix of a segment is an interval [0, t*]; bisection on segmentFree(a, a + t (b - a)).
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    const Vec3 a = toVec(s1);
    const Vec3 b = toVec(s2);
    if (env_.segmentFree(a, b)) {
      ++valid_;
      return true;
    }
    ++invalid_;
    double lo = 0.0;
    double hi = 1.0;
    for (int it = 0; it < 40; ++it) {
      const double mid = 0.5 * (lo + hi);
      if (env_.segmentFree(a, a + mid * (b - a))) lo = mid;
      else hi = mid;
    }
    last_valid.second = lo;
    if (last_valid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, lo, last_valid.first);
    return false;
  }

 private:
  const Environment& env_;
};

/// splitmix64 (Steele, Lea & Flood 2014) finaliser, folded to 32 bits: OMPL's RNG seeds a std::mt19937
/// (32-bit words), so the 64-bit arena seed and the attempt index are mixed rather than truncated.
std::uint_fast32_t omplSeed(std::uint64_t seed, int attempt) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (static_cast<std::uint64_t>(attempt) + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return static_cast<std::uint_fast32_t>((z ^ (z >> 32)) & 0xFFFFFFFFULL);
}

void silenceOmpl() {
  static std::once_flag once;
  std::call_once(once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); });
}

/// RRT-Connect (Kuffner & LaValle 2000) from OMPL. Returns the path, or an empty vector with `status` set
/// to OMPL's status name.
std::vector<Vec3> runRrtConnect(const Environment& env, const Vec3& start, const Vec3& goal, double range,
                                std::uint_fast32_t seed, double time_limit_s, std::string* status_name) {
  silenceOmpl();
  auto space = std::make_shared<PositionSpace>();
  ob::RealVectorBounds bounds(3);
  for (int i = 0; i < 3; ++i) {
    bounds.setLow(static_cast<unsigned int>(i), env.bounds().min[i]);
    bounds.setHigh(static_cast<unsigned int>(i), env.bounds().max[i]);
  }
  space->setBounds(bounds);
  space->setStateSamplerAllocator(
      [seed](const ob::StateSpace* s) -> ob::StateSamplerPtr { return std::make_shared<SeededSampler>(s, seed); });

  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&env](const ob::State* s) { return env.pointFree(toVec(s)); });
  si->setMotionValidator(std::make_shared<ExactMotionValidator>(si, env));
  si->setup();

  ob::ScopedState<ob::RealVectorStateSpace> from(space);
  ob::ScopedState<ob::RealVectorStateSpace> to(space);
  for (int i = 0; i < 3; ++i) {
    from[static_cast<unsigned int>(i)] = start[i];
    to[static_cast<unsigned int>(i)] = goal[i];
  }
  auto problem = std::make_shared<ob::ProblemDefinition>(si);
  problem->setStartAndGoalStates(from, to);

  auto planner = std::make_shared<og::RRTConnect>(si);
  if (range > 0.0) planner->setRange(range);
  planner->setProblemDefinition(problem);
  planner->setup();
  const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(time_limit_s));
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {  // TIMEOUT, or APPROXIMATE_SOLUTION: not a path
    *status_name = status.asString();
    return {};
  }
  const auto* path = problem->getSolutionPath()->as<og::PathGeometric>();
  std::vector<Vec3> points;
  points.reserve(path->getStateCount());
  for (std::size_t i = 0; i < path->getStateCount(); ++i) points.push_back(toVec(path->getState(i)));
  return points;
}

void requireFreeEnd(const Environment& env, const Vec3& p, const std::string& field) {
  require(p.allFinite(), field, toString(p), "must be finite");
  require(env.bounds().contains(p), field, toString(p),
          "outside the planning bounds [" + toString(env.bounds().min) + ", " + toString(env.bounds().max) + "]");
  // segmentFree(p, p) as well: it counts clearances within its contact tolerance of the radius as contact,
  // and a start that no segment can leave would only show up as a timeout.
  require(env.pointFree(p) && env.segmentFree(p, p), field, toString(p),
          "in collision (an occupied voxel is closer than the robot radius " + describe(env.robotRadius()) + " m)");
}

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

const char* toString(SeedSource source) {
  switch (source) {
    case SeedSource::straight_segment: return "straight_segment";
    case SeedSource::rrt_connect: return "rrt_connect";
    case SeedSource::lattice: return "lattice";
  }
  return "?";
}

RopePath planRopePath(const Environment& env, const Vec3& start, const Vec3& goal, const RopeSettings& settings) {
  const auto t0 = std::chrono::steady_clock::now();
  require(std::isfinite(settings.node_spacing) && settings.node_spacing > 0.0, "rope.node_spacing",
          settings.node_spacing, "must be positive and finite");
  require(std::isfinite(settings.time_limit_s) && settings.time_limit_s > 0.0, "rope.time_limit_s",
          settings.time_limit_s, "must be positive and finite");
  require(std::isfinite(settings.rrt_range) && settings.rrt_range >= 0.0, "rope.rrt_range", settings.rrt_range,
          "must be >= 0 (0: OMPL's default) and finite");
  require(settings.rrt_attempts >= 1 && settings.rrt_attempts <= 1000, "rope.rrt_attempts", settings.rrt_attempts,
          "must be from 1 to 1000");
  require(settings.rope_candidates >= 1, "rope.rope_candidates", settings.rope_candidates, "must be at least 1");
  require(std::isfinite(settings.lattice_spacing) && settings.lattice_spacing >= 0.0, "rope.lattice_spacing",
          settings.lattice_spacing, "must be >= 0 (0: no lattice candidate) and finite");
  require(settings.lattice_max_expansions >= 1, "rope.lattice_max_expansions", settings.lattice_max_expansions,
          "must be at least 1");
  requireFreeEnd(env, start, "start");
  requireFreeEnd(env, goal, "goal");
  require((goal - start).norm() > 1e-9, "goal", toString(goal), "coincides with the start");

  RopePath result;
  const auto segment_free = [&env](const Vec3& a, const Vec3& b) { return env.segmentFree(a, b); };
  if (env.segmentFree(start, goal)) {
    result.source = SeedSource::straight_segment;
    result.roped_path = {start, goal};
    const auto t_rope = std::chrono::steady_clock::now();
    result.nodes = ropeShortcut(result.roped_path, settings.node_spacing, segment_free, settings.rope);
    result.rope_time_s = secondsSince(t_rope);
  } else {
    double best = std::numeric_limits<double>::infinity();
    if (settings.lattice_spacing > 0.0) {
      // Always roped: its lattice corners make its quick rope a poor guess of its rope, and it is one path.
      const auto t_lattice = std::chrono::steady_clock::now();
      LatticePath lattice = latticePath(env, start, goal, settings.lattice_spacing, settings.lattice_max_expansions);
      result.lattice_time_s = secondsSince(t_lattice);
      result.lattice_expansions = lattice.expansions;
      if (!lattice.points.empty()) {
        const auto t_rope = std::chrono::steady_clock::now();
        result.nodes = ropeShortcut(lattice.points, settings.node_spacing, segment_free, settings.rope);
        result.rope_time_s += secondsSince(t_rope);
        ++result.ropes;
        best = result.lattice_length = polylineLength(result.nodes);
        result.source = SeedSource::lattice;
        result.roped_path = std::move(lattice.points);
      }
    }
    // Each run gets what is left of the budget; the first one failing means no path (the others would
    // search the same space with the same budget at most).
    struct Candidate {
      int attempt;
      double quick_length;
      std::vector<Vec3> rrt;
    };
    std::vector<Candidate> candidates;
    std::string status_name;
    for (int attempt = 0; attempt < settings.rrt_attempts; ++attempt) {
      const double remaining = settings.time_limit_s - result.rrt_time_s - result.lattice_time_s;
      if (remaining <= 0.0) break;
      const auto t_rrt = std::chrono::steady_clock::now();
      std::vector<Vec3> rrt = runRrtConnect(env, start, goal, settings.rrt_range, omplSeed(settings.seed, attempt),
                                            remaining, &status_name);
      ++result.attempts;
      if (rrt.empty()) {
        result.rrt_time_s += secondsSince(t_rrt);
        result.quick_lengths.push_back(std::numeric_limits<double>::infinity());
        if (attempt == 0) break;
        continue;
      }
      const double quick_length = quickRopeLength(rrt, settings.node_spacing, segment_free);
      result.rrt_time_s += secondsSince(t_rrt);
      result.quick_lengths.push_back(quick_length);
      candidates.push_back({attempt, quick_length, std::move(rrt)});
    }
    // The shortest quick ropes first (ties: the earlier run), then the full rope on the first few.
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const Candidate& a, const Candidate& b) { return a.quick_length < b.quick_length; });
    const std::size_t roped = std::min(candidates.size(), static_cast<std::size_t>(settings.rope_candidates));
    for (std::size_t k = 0; k < roped; ++k) {
      const auto t_rope = std::chrono::steady_clock::now();
      std::vector<Vec3> nodes = ropeShortcut(candidates[k].rrt, settings.node_spacing, segment_free, settings.rope);
      result.rope_time_s += secondsSince(t_rope);
      ++result.ropes;
      const double length = polylineLength(nodes);
      if (length < best) {
        best = length;
        if (!result.nodes.empty()) result.other_ropes.push_back(std::move(result.nodes));
        result.best_attempt = candidates[k].attempt;
        result.source = SeedSource::rrt_connect;
        result.roped_path = std::move(candidates[k].rrt);
        result.nodes = std::move(nodes);
      } else {
        result.other_ropes.push_back(std::move(nodes));
      }
    }
    std::stable_sort(result.other_ropes.begin(), result.other_ropes.end(),
                     [](const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
                       return polylineLength(a) < polylineLength(b);
                     });
    if (result.nodes.empty()) {
      std::ostringstream out;
      out << "RRT-Connect found no path within " << settings.time_limit_s << " s (OMPL status: " << status_name << ")";
      if (settings.lattice_spacing > 0.0)
        out << ", nor did the lattice search (" << result.lattice_expansions << " nodes expanded)";
      // Tell an unreachable goal from a search that ran out of time.
      if (!env.mayConnect(start, goal))
        out << "; none exists: every path from the start to the goal comes closer than the robot radius "
            << describe(env.robotRadius()) << " m to an occupied voxel or leaves the bounds";
      result.reason = out.str();
      result.status = SeedStatus::no_path;
      result.planning_time_s = secondsSince(t0);
      return result;
    }
  }
  result.length = polylineLength(result.nodes);
  result.status = SeedStatus::ok;
  result.planning_time_s = secondsSince(t0);
  return result;
}

}  // namespace arena
