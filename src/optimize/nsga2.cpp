// NSGA-II (Deb, Pratap, Agarwal & Meyarivan, "A fast and elitist multiobjective genetic algorithm: NSGA-II",
// IEEE TEC 6(2), 2002) with Deb's constrained domination, and the variation operators of pagmo2's nsga2
// (binary tournament on rank then crowding, SBX crossover, polynomial mutation).
//
// Layout: the population and its offspring live in 2N fixed "slots" (flat arrays of x, objectives, violation);
// each generation writes the N offspring into the N slots the previous selection left free, sorts the 2N
// slots and keeps N of them. Every buffer is allocated once per run.

#include "arena/optimize/nsga2.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "arena/core/error.hpp"
#include "core/parallel.hpp"
#include "optimize/variation.hpp"

namespace arena {
namespace {

using optimize_detail::Random;
using optimize_detail::Variation;
using optimize_detail::VariationSettings;

constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// 1.5^(-1/4): the 1/5 success rule's shrink factor (Nsga2Settings::refinement_offspring).
constexpr double kRefinementShrink = 0.9036020036098449;
constexpr double kLargest = std::numeric_limits<double>::max();

// ---------------------------------------------------------------------------------------------------------
// Non-dominated sorting and crowding distance over "items" 0..count-1 with flat keys (count x M) and
// violations. Constrained domination (Deb 2002, Sec. VI): a feasible item dominates an infeasible one; of
// two infeasible items the one with the smaller violation dominates; two feasible items compare by Pareto
// dominance of their keys (minimised).

class Sorter {
  struct Entry {
    double key = 0.0;
    std::uint32_t item = 0;
  };

 public:
  void reserve(std::size_t capacity, std::size_t objectives) {
    objectives_ = objectives;
    capacity_ = capacity;
    order_.assign(capacity, 0);
    sorted_keys_.assign(capacity_ * objectives, kInfinity);
    sorted_rank_.assign(capacity, 0);
    rank_plus_one_.assign(capacity_, 0.0);
    front_start_.assign(capacity + 2, 0);
    front_members_.assign(capacity, 0);
    entries_.assign(capacity + 1, Entry{});
    merge_buffer_.assign(capacity + 1, Entry{});
    sorted_lists_.assign(capacity_ * objectives, 0);
  }

  /// Ranks the items (0 = non-dominated). `violation` may be null (all feasible). The fronts are then
  /// available through frontCount() / front(k): members of feasible fronts in ascending lexicographic key
  /// order, members of infeasible fronts in index order.
  void rank(std::size_t count, const double* keys, const double* violation, int* rank_out) {
    const std::size_t M = objectives_;
    std::size_t feasible = 0;
    for (std::size_t i = 0; i < count; ++i)
      if (violation == nullptr || violation[i] <= 0.0) order_[feasible++] = static_cast<std::uint32_t>(i);
    std::size_t end = feasible;
    for (std::size_t i = 0; i < count; ++i)
      if (violation != nullptr && !(violation[i] <= 0.0)) order_[end++] = static_cast<std::uint32_t>(i);

    // Feasible items, sorted lexicographically (ties by index): a stable sort on the first key (order_ is in
    // index order), then the rare runs of equal first keys by the remaining keys. Keys copied per objective.
    for (std::size_t p = 0; p < feasible; ++p) entries_[p] = Entry{keys[order_[p] * M], order_[p]};
    stableSort(feasible, false);
    for (std::size_t p = 0; p < feasible; ++p) order_[p] = entries_[p].item;
    for (std::size_t p = 0; p < feasible;) {
      std::size_t q = p + 1;
      while (q < feasible && entries_[q].key == entries_[p].key) ++q;
      if (q - p > 1)
        std::sort(order_.begin() + static_cast<std::ptrdiff_t>(p), order_.begin() + static_cast<std::ptrdiff_t>(q),
                  [keys, M](std::uint32_t a, std::uint32_t b) {
                    for (std::size_t m = 1; m < M; ++m) {
                      if (keys[a * M + m] < keys[b * M + m]) return true;
                      if (keys[b * M + m] < keys[a * M + m]) return false;
                    }
                    return a < b;
                  });
      p = q;
    }
    for (std::size_t p = 0; p < feasible; ++p)
      for (std::size_t m = 0; m < M; ++m) sorted_keys_[m * capacity_ + p] = keys[order_[p] * M + m];

    // In lexicographic order an item can only be dominated by earlier items, and an earlier item i that is
    // not identical to item j dominates it iff key_m(i) <= key_m(j) for every m >= 1 (m = 0 holds by the
    // order). Identical items are adjacent and share a rank. One forward pass gives each item one more than
    // the largest rank among its dominators: rank(j) = max over dominators i of (rank(i) + 1), a branch-free
    // masked maximum over the items before j.
    int fronts = 0;
    for (std::size_t j = 0; j < feasible; ++j) {
      int r = 0;
      if (j > 0 && identicalToPrevious(j)) {
        r = sorted_rank_[j - 1];
      } else if (M == 2 || M == 3) {
        r = static_cast<int>(maskedMaximum(j, M));
      } else {
        for (std::size_t i = 0; i < j; ++i) {
          bool dominates = true;
          for (std::size_t m = 1; m < M; ++m)
            dominates &= sorted_keys_[m * capacity_ + i] <= sorted_keys_[m * capacity_ + j];
          r = std::max(r, dominates ? sorted_rank_[i] + 1 : 0);
        }
      }
      sorted_rank_[j] = r;
      rank_plus_one_[j] = r + 1.0;
      fronts = std::max(fronts, r + 1);
    }
    for (std::size_t p = 0; p < feasible; ++p) rank_out[order_[p]] = sorted_rank_[p];
    feasible_fronts_ = static_cast<std::size_t>(fronts);

    // Infeasible items: one front per distinct violation, after all feasible fronts.
    std::sort(order_.begin() + static_cast<std::ptrdiff_t>(feasible), order_.begin() + static_cast<std::ptrdiff_t>(end),
              [violation](std::uint32_t a, std::uint32_t b) {
                return violation[a] < violation[b] || (violation[a] == violation[b] && a < b);
              });
    for (std::size_t p = feasible; p < end; ++p) {
      if (p == feasible || violation[order_[p]] != violation[order_[p - 1]]) ++fronts;
      rank_out[order_[p]] = fronts - 1;
    }
    front_count_ = static_cast<std::size_t>(fronts);

    // Fronts as a compressed list, by a stable counting sort of order_ on rank.
    std::fill(front_start_.begin(), front_start_.begin() + static_cast<std::ptrdiff_t>(front_count_ + 1), 0);
    for (std::size_t p = 0; p < count; ++p) ++front_start_[static_cast<std::size_t>(rank_out[order_[p]]) + 1];
    for (std::size_t k = 0; k < front_count_; ++k) front_start_[k + 1] += front_start_[k];
    for (std::size_t p = 0; p < count; ++p) {
      const auto k = static_cast<std::size_t>(rank_out[order_[p]]);
      front_members_[front_start_[k]++] = order_[p];
    }
    for (std::size_t k = front_count_; k > 0; --k) front_start_[k] = front_start_[k - 1];
    front_start_[0] = 0;
  }

  std::size_t frontCount() const { return front_count_; }
  const std::uint32_t* front(std::size_t k) const { return &front_members_[front_start_[k]]; }
  std::size_t frontSize(std::size_t k) const { return front_start_[k + 1] - front_start_[k]; }
  /// Whether front k's members are in lexicographic key order (true for feasible fronts).
  bool lexicographic(std::size_t k) const { return k < feasible_fronts_; }

  /// Crowding distance (Deb 2002, Sec. III-B) of `members` (item indices) over their keys, written to
  /// crowding[item]: per objective, the extreme members get infinity and each interior member adds the
  /// normalised distance between its two neighbours. An objective whose range on the front is zero or not
  /// finite adds nothing to the interior members. `lexicographic`: members already sorted on objective 0.
  void crowding(const std::uint32_t* members, std::size_t size, const double* keys, bool lexicographic,
                double* crowding_out) {
    const std::size_t M = objectives_;
    for (std::size_t t = 0; t < size; ++t) crowding_out[members[t]] = 0.0;
    if (size == 0) return;
    for (std::size_t m = 0; m < M; ++m) {
      for (std::size_t t = 0; t < size; ++t)
        entries_[t] = Entry{keys[members[t] * M + m], members[t]};
      if (m > 0 || !lexicographic) stableSort(size, false);
      for (std::size_t t = 0; t < size; ++t) sorted_lists_[m * capacity_ + t] = entries_[t].item;
      accumulateCrowding(size, crowding_out);
    }
    sorted_list_size_ = size;
  }

  /// Crowding distance of the subset of the last front given to crowding() whose members are marked in
  /// `member` (indexed by item): the per-objective orders are that front's, filtered, so nothing is sorted.
  void crowdingOfSubset(const unsigned char* member, std::size_t size, const double* keys, double* crowding_out) {
    const std::size_t M = objectives_;
    for (std::size_t m = 0; m < M; ++m) {
      std::size_t t = 0;
      for (std::size_t p = 0; p < sorted_list_size_; ++p) {
        const std::uint32_t item = sorted_lists_[m * capacity_ + p];
        entries_[t] = Entry{keys[item * M + m], item};  // written always, kept if a member (no branch)
        t += member[item];
      }
      if (m == 0)
        for (std::size_t q = 0; q < t; ++q) crowding_out[entries_[q].item] = 0.0;
      accumulateCrowding(std::min(t, size), crowding_out);
    }
  }
  /// Reorders `members` by decreasing crowding (ties keep their order).
  void sortByCrowding(std::uint32_t* members, std::size_t size, const double* crowding) {
    for (std::size_t t = 0; t < size; ++t)
      entries_[t] = Entry{crowding[members[t]], members[t]};
    stableSort(size, true);
    for (std::size_t t = 0; t < size; ++t) members[t] = entries_[t].item;
  }

 private:
  /// max(rank(i) + 1) over the items i before j whose keys 1 and 2 (key 1 only when M == 2) are <= those of j.
  double maskedMaximum(std::size_t j, std::size_t M) const {
    const double* k1 = &sorted_keys_[capacity_];
    const double* k2 = M == 3 ? &sorted_keys_[2 * capacity_] : k1;
    const double* r1 = rank_plus_one_.data();
    double best = 0.0;
    for (std::size_t i = 0; i < j; ++i)
      best = std::max(best, (k1[i] <= k1[j]) & (k2[i] <= k2[j]) ? r1[i] : 0.0);
    return best;
  }

  /// Adds one objective's share to the crowding of entries_[0, size), sorted by that objective's key.
  void accumulateCrowding(std::size_t size, double* crowding_out) const {
    if (size == 0) return;
    crowding_out[entries_[0].item] = kInfinity;
    crowding_out[entries_[size - 1].item] = kInfinity;
    const double range = entries_[size - 1].key - entries_[0].key;
    if (!(range > 0.0) || !std::isfinite(range)) return;
    const double scale = 1.0 / range;
    for (std::size_t t = 1; t + 1 < size; ++t)
      crowding_out[entries_[t].item] += (entries_[t + 1].key - entries_[t - 1].key) * scale;
  }

  /// Sorts entries_[0, size) by key (ascending, or descending), equal keys in their current order: insertion
  /// sort of runs of 7, then merges of runs into merge_buffer_ and back (what std::stable_sort does, without
  /// its per-call allocation). Not a branch-free merge: on the few dozen entries sorted here, its loop-carried
  /// dependency through the loads costs more than the mispredictions it avoids.
  void stableSort(std::size_t size, bool descending) {
    if (descending)
      stableSortBy<true>(size);
    else
      stableSortBy<false>(size);
  }

  template <bool Descending>
  static bool before(const Entry& a, const Entry& b) {
    return Descending ? a.key > b.key : a.key < b.key;
  }

  template <bool Descending>
  void stableSortBy(std::size_t size) {
    constexpr std::size_t kRun = 7;
    Entry* data = entries_.data();
    for (std::size_t lo = 0; lo < size; lo += kRun) {
      const std::size_t hi = std::min(lo + kRun, size);
      for (std::size_t k = lo + 1; k < hi; ++k) {
        const Entry value = data[k];
        std::size_t p = k;
        for (; p > lo && before<Descending>(value, data[p - 1]); --p) data[p] = data[p - 1];
        data[p] = value;
      }
    }
    Entry* from = data;
    Entry* to = merge_buffer_.data();
    for (std::size_t width = kRun; width < size; width *= 2) {
      for (std::size_t lo = 0; lo < size; lo += 2 * width) {
        const std::size_t mid = std::min(lo + width, size), hi = std::min(lo + 2 * width, size);
        std::size_t i = lo, j = mid, k = lo;
        while (i < mid && j < hi) {
          if (before<Descending>(from[j], from[i]))
            to[k++] = from[j++];
          else
            to[k++] = from[i++];
        }
        while (i < mid) to[k++] = from[i++];
        while (j < hi) to[k++] = from[j++];
      }
      std::swap(from, to);
    }
    if (from != data) std::copy(from, from + size, data);
  }

  bool identicalToPrevious(std::size_t j) const {
    for (std::size_t m = 0; m < objectives_; ++m)
      if (sorted_keys_[m * capacity_ + j] != sorted_keys_[m * capacity_ + j - 1]) return false;
    return true;
  }

  std::size_t objectives_ = 0, capacity_ = 0;
  std::size_t front_count_ = 0, feasible_fronts_ = 0;
  std::vector<std::uint32_t> order_;
  std::vector<double> sorted_keys_;  ///< column m at [m * capacity_, (m + 1) * capacity_)
  std::vector<int> sorted_rank_;
  std::vector<double> rank_plus_one_;  ///< rank + 1 of the sorted items ranked so far
  std::vector<std::size_t> front_start_;
  std::vector<std::uint32_t> front_members_;
  std::vector<Entry> entries_, merge_buffer_;
  std::vector<std::uint32_t> sorted_lists_;  ///< per objective, the last crowding() front in key order
  std::size_t sorted_list_size_ = 0;
};

/// Sorting keys of one individual: the objectives with NaN read as +infinity (so that sorting stays a strict
/// weak order); under the death penalty an infeasible individual's keys are all the largest double.
inline void makeKeys(const double* objectives, double violation, std::size_t M, ConstraintHandling handling,
                     double* keys) {
  const bool penalised = handling == ConstraintHandling::death_penalty && !(violation <= 0.0);
  for (std::size_t m = 0; m < M; ++m)
    keys[m] = penalised ? kLargest : (std::isnan(objectives[m]) ? kInfinity : objectives[m]);
}

/// NaN anywhere in an evaluation counts as infinitely infeasible; a negative violation is a broken problem.
inline double checkedViolation(double violation, const double* objectives, std::size_t M) {
  if (std::isnan(violation)) return kInfinity;
  for (std::size_t m = 0; m < M; ++m)
    if (std::isnan(objectives[m])) return kInfinity;
  if (!(violation >= 0.0))  // (the message is only built on failure)
    require(false, "MultiObjectiveProblem::evaluate violation", violation, "must be >= 0");
  return violation;
}

// ---------------------------------------------------------------------------------------------------------
// The evaluation of a batch of slots on the run's thread pool, each evaluation writing only its own slot, so that
// results do not depend on the scheduling.

class EvaluationPool {
 public:
  EvaluationPool(const MultiObjectiveProblem& problem, int threads, double* x, double* objectives,
                 double* violation)
      : problem_(problem),
        pool_(threads),
        dimension_(problem.dimension()),
        objectives_count_(problem.objectiveCount()),
        x_(x),
        objectives_(objectives),
        violation_(violation),
        body_([this](std::size_t k) { evaluateOne(k); }) {}

  /// Evaluates slots[0..count) and rethrows the first exception a problem evaluation threw.
  /// `until_infeasible`: through MultiObjectiveProblem::evaluateUntilInfeasible.
  void evaluate(const std::uint32_t* slots, std::size_t count, bool until_infeasible = false) {
    slots_ = slots;
    until_infeasible_ = until_infeasible;
    pool_.run(count, body_);
  }

 private:
  void evaluateOne(std::size_t k) const {
    const std::size_t slot = slots_[k];
    double* x = x_ + slot * dimension_;
    double* f = objectives_ + slot * objectives_count_;
    violation_[slot] = until_infeasible_ ? problem_.evaluateUntilInfeasible(x, f) : problem_.evaluate(x, f);
  }

  const MultiObjectiveProblem& problem_;
  detail::ThreadPool pool_;
  std::size_t dimension_, objectives_count_;
  double* x_;
  double* objectives_;
  double* violation_;
  const std::uint32_t* slots_ = nullptr;
  bool until_infeasible_ = false;
  const std::function<void(std::size_t)> body_;  ///< made once: a generation allocates nothing
};

// ---------------------------------------------------------------------------------------------------------

void validate(const MultiObjectiveProblem& problem, const std::vector<std::vector<double>>& initial,
              const Nsga2Settings& s) {
  require(s.generations >= 0, "generations", s.generations, "must be >= 0");
  require(s.population >= 5 && s.population % 4 == 0, "population", s.population,
          "must be a multiple of 4 and at least 8 (pagmo's nsga2 rule: >= 5 and a multiple of 4)");
  require(s.crossover_probability >= 0.0 && s.crossover_probability < 1.0, "crossover_probability",
          s.crossover_probability, "must be in [0, 1)");
  require(s.crossover_distribution >= 1.0 && s.crossover_distribution <= 100.0, "crossover_distribution",
          s.crossover_distribution, "must be in [1, 100]");
  require(s.mutation_probability >= 0.0 && s.mutation_probability <= 1.0, "mutation_probability",
          s.mutation_probability, "must be in [0, 1]");
  require(s.mutation_distribution >= 1.0 && s.mutation_distribution <= 100.0, "mutation_distribution",
          s.mutation_distribution, "must be in [1, 100]");
  require(s.threads >= 1 && s.threads <= 256, "threads", s.threads, "must be in [1, 256]");
  require(s.observer_every >= 1, "observer_every", s.observer_every, "must be >= 1");
  require(s.immigration_generation >= 0, "immigration_generation", s.immigration_generation, "must be >= 0");
  require(s.time_limit_s >= 0.0, "time_limit_s", s.time_limit_s, "must be >= 0 (0: no limit)");
  require(s.refinement_offspring >= 0 && s.refinement_offspring <= s.population, "refinement_offspring",
          s.refinement_offspring, "must be in [0, population " + std::to_string(s.population) + "]");
  require(s.refinement_initial_step > 0.0 && s.refinement_initial_step <= 1.0, "refinement_initial_step",
          s.refinement_initial_step, "must be in (0, 1]");
  require(s.constraint_handling == ConstraintHandling::constrained_domination ||
              s.constraint_handling == ConstraintHandling::death_penalty,
          "constraint_handling", static_cast<int>(s.constraint_handling), "unknown value");

  const std::size_t n = problem.dimension();
  require(n >= 1, "problem dimension", n, "must be >= 1");
  require(problem.objectiveCount() >= 1, "problem objectiveCount", problem.objectiveCount(), "must be >= 1");
  if (s.refinement_offspring > 0) {
    require(!s.refinement_objectives.empty(), "refinement_objectives", "empty",
            "must name at least one objective when refinement_offspring > 0");
    for (const int m : s.refinement_objectives)
      require(m >= 0 && static_cast<std::size_t>(m) < problem.objectiveCount(), "refinement_objectives", m,
              "must be an objective index below " + std::to_string(problem.objectiveCount()));
  }
  for (std::size_t g = 0; g < s.refinement_groups.size(); ++g) {
    const std::string field = "refinement_groups[" + std::to_string(g) + "]";
    require(!s.refinement_groups[g].empty(), field, "empty", "must hold at least one variable index");
    for (const std::size_t i : s.refinement_groups[g])
      require(i < n, field, i, "must hold variable indices below the dimension " + std::to_string(n));
  }
  const auto& lower = problem.lowerBounds();
  const auto& upper = problem.upperBounds();
  require(lower.size() == n, "problem lowerBounds size", lower.size(), "must equal the dimension");
  require(upper.size() == n, "problem upperBounds size", upper.size(), "must equal the dimension");
  for (std::size_t i = 0; i < n; ++i) {
    const std::string field = "problem bounds[" + std::to_string(i) + "]";
    require(std::isfinite(lower[i]), field + " lower", lower[i], "must be finite");
    require(std::isfinite(upper[i]), field + " upper", upper[i], "must be finite");
    require(lower[i] <= upper[i], field + " lower", lower[i], "must be <= upper " + describe(upper[i]));
  }
  require(initial.size() <= static_cast<std::size_t>(s.population), "initial size", initial.size(),
          "must be <= population " + std::to_string(s.population));
  for (std::size_t k = 0; k < initial.size(); ++k) {
    const std::string field = "initial[" + std::to_string(k) + "]";
    require(initial[k].size() == n, field + " size", initial[k].size(),
            "must equal the problem dimension " + std::to_string(n));
    for (std::size_t i = 0; i < n; ++i)
      require(std::isfinite(initial[k][i]), field + "[" + std::to_string(i) + "]", initial[k][i],
              "must be finite");
  }
}

/// One NSGA-II run; owns every buffer.
class Nsga2Run {
 public:
  Nsga2Run(const MultiObjectiveProblem& problem, const Nsga2Settings& settings)
      : problem_(problem),
        settings_(settings),
        N_(static_cast<std::size_t>(settings.population)),
        n_(problem.dimension()),
        M_(problem.objectiveCount()),
        lower_(problem.lowerBounds()),
        upper_(problem.upperBounds()),
        operators_(VariationSettings{settings.crossover_probability, settings.crossover_distribution,
                                     settings.mutation_probability, settings.mutation_distribution},
                   lower_.data(), upper_.data(), n_),
        random_(settings.seed),
        refinement_random_(settings.seed ^ 0x9e3779b97f4a7c15ull) {
    const std::size_t slots = 2 * N_;
    x_.assign(slots * n_, 0.0);
    objectives_.assign(slots * M_, 0.0);
    violation_.assign(slots, 0.0);
    keys_.assign(slots * M_, 0.0);
    rank_.assign(slots, 0);
    crowding_.assign(slots, 0.0);
    population_.assign(N_, 0);
    offspring_.assign(N_ + 1, 0);
    copy_of_.assign(N_, -1);
    to_evaluate_.assign(N_, 0);
    for (auto& shuffle : shuffle_) {
      shuffle.resize(N_);
      for (std::size_t k = 0; k < N_; ++k) shuffle[k] = static_cast<std::uint32_t>(k);
    }
    in_population_.assign(slots, 0);
    selected_.assign(slots, 0);
    sorter_.reserve(slots, M_);
    refinement_groups_ = settings.refinement_groups;
    if (refinement_groups_.empty())
      for (std::size_t i = 0; i < n_; ++i) refinement_groups_.push_back({i});
    refinement_step_.assign(M_, settings.refinement_initial_step);
    refinement_parent_value_.assign(static_cast<std::size_t>(settings.refinement_offspring), 0.0);
    refinement_made_.assign(static_cast<std::size_t>(settings.refinement_offspring), 0);
  }

  Nsga2Result run(const std::vector<std::vector<double>>& initial, const Nsga2Observer& observer) {
    using Clock = std::chrono::steady_clock;
    const auto started = Clock::now();
    EvaluationPool pool(problem_, settings_.threads, x_.data(), objectives_.data(), violation_.data());
    Nsga2Result result;

    // Generation 0: `initial` clipped to the bounds, the rest uniform in the bounds, in slots 0..N-1.
    for (std::size_t k = 0; k < N_; ++k) {
      double* x = &x_[k * n_];
      if (k < initial.size()) {
        copyClipped(initial[k], x);
      } else {
        for (std::size_t i = 0; i < n_; ++i)
          x[i] = std::min(lower_[i] + random_.uniform() * (upper_[i] - lower_[i]), upper_[i]);
      }
      population_[k] = static_cast<std::uint32_t>(k);
      offspring_[k] = static_cast<std::uint32_t>(N_ + k);
    }
    evaluateBatch(pool, population_.data());
    result.evaluations = N_;
    sorter_.rank(N_, keys_.data(), rankingViolation(), rank_.data());
    for (std::size_t k = 0; k < sorter_.frontCount(); ++k)
      sorter_.crowding(sorter_.front(k), sorter_.frontSize(k), keys_.data(), sorter_.lexicographic(k),
                       crowding_.data());

    if (observer) observed_.assign(N_, Individual{std::vector<double>(n_), std::vector<double>(M_), 0.0});

    for (int generation = 1; generation <= settings_.generations; ++generation) {
      if (settings_.time_limit_s > 0.0 &&
          std::chrono::duration<double>(Clock::now() - started).count() >= settings_.time_limit_s) {
        result.deadline_reached = true;
        break;
      }
      makeOffspring();
      if (generation >= settings_.refinement_generation) refine();
      if (generation == settings_.immigration_generation && settings_.immigration) immigrate();
      evaluateBatch(pool, offspring_.data(), copy_of_.data(), settings_.screen_offspring && populationFeasible());
      if (generation >= settings_.refinement_generation) adaptRefinementSteps();
      result.evaluations += N_;
      select();
      result.generations_run = generation;
      if (observer && (generation % settings_.observer_every == 0 || generation == settings_.generations)) {
        fill(observed_);
        if (!observer(generation, observed_)) {
          result.stopped_by_observer = true;
          break;
        }
      }
    }
    result.population.assign(N_, Individual{std::vector<double>(n_), std::vector<double>(M_), 0.0});
    fill(result.population);
    result.reused = reused_;
    return result;
  }

 private:
  /// Violations as the sort sees them: none under the death penalty (the penalty is in the keys).
  const double* rankingViolation() const {
    return settings_.constraint_handling == ConstraintHandling::death_penalty ? nullptr : violation_.data();
  }

  /// Whether every member of the population is feasible. Then the N of them dominate every infeasible child
  /// (constrained domination; under the death penalty, its keys), so selection never reaches an infeasible
  /// child and its values need not be complete (Nsga2Settings::screen_offspring).
  bool populationFeasible() const {
    for (std::size_t k = 0; k < N_; ++k)
      if (!(violation_[population_[k]] <= 0.0)) return false;
    return true;
  }

  /// Evaluates the N slots, except those `copy_of` marks (>= 0) as bitwise copies of an evaluated slot, which
  /// take its values: the problem is a function of x, so this changes nothing but the time.
  void evaluateBatch(EvaluationPool& pool, const std::uint32_t* slots, const std::int64_t* copy_of = nullptr,
                     bool until_infeasible = false) {
    if (copy_of == nullptr) {
      pool.evaluate(slots, N_);
    } else {
      std::size_t count = 0;
      for (std::size_t k = 0; k < N_; ++k)
        if (copy_of[k] < 0) to_evaluate_[count++] = slots[k];
      pool.evaluate(to_evaluate_.data(), count, until_infeasible);
      for (std::size_t k = 0; k < N_; ++k) {
        if (copy_of[k] < 0) continue;
        const std::size_t from = static_cast<std::size_t>(copy_of[k]);
        std::copy_n(&objectives_[from * M_], M_, &objectives_[slots[k] * M_]);
        violation_[slots[k]] = violation_[from];
      }
      reused_ += N_ - count;
    }
    for (std::size_t k = 0; k < N_; ++k) {
      const std::size_t slot = slots[k];
      const double* f = &objectives_[slot * M_];
      violation_[slot] = checkedViolation(violation_[slot], f, M_);
      makeKeys(f, violation_[slot], M_, settings_.constraint_handling, &keys_[slot * M_]);
    }
  }

  /// Binary tournament on (rank, crowding), ties by a coin (pagmo's mo_tournament_selection).
  /// Branch-free: the comparison outcomes are data-dependent coin flips for the branch predictor. The coin is
  /// drawn every time (it decides only ties).
  std::uint32_t tournament(std::uint32_t a, std::uint32_t b) {
    const bool coin = random_.coin();
    const bool same_rank = rank_[a] == rank_[b], same_crowding = crowding_[a] == crowding_[b];
    const bool a_wins = (rank_[a] < rank_[b]) | (same_rank & (crowding_[a] > crowding_[b])) |
                        (same_rank & same_crowding & coin);
    const std::uint32_t pair[2] = {b, a};
    return pair[a_wins];
  }

  /// N offspring into the free slots: two shuffles of the population; every four shuffled individuals give
  /// two tournaments, one SBX pair and two mutations (the order of pagmo's nsga2).
  void makeOffspring() {
    random_.shuffle(shuffle_[0].data(), N_);
    random_.shuffle(shuffle_[1].data(), N_);
    std::size_t child = 0;
    for (const auto& shuffle : shuffle_) {
      for (std::size_t i = 0; i < N_; i += 4) {
        const std::uint32_t p1 = tournament(population_[shuffle[i]], population_[shuffle[i + 1]]);
        const std::uint32_t p2 = tournament(population_[shuffle[i + 2]], population_[shuffle[i + 3]]);
        double* c1 = &x_[offspring_[child] * n_];
        double* c2 = &x_[offspring_[child + 1] * n_];
        operators_.crossover(&x_[p1 * n_], &x_[p2 * n_], c1, c2, random_);
        operators_.mutate(c1, random_);
        operators_.mutate(c2, random_);
        // A child that is a parent unchanged (no crossover, no mutation) is not evaluated again.
        copy_of_[child] = copyOf(c1, p1, p2);
        copy_of_[child + 1] = copyOf(c2, p1, p2);
        child += 2;
      }
    }
  }

  /// Nsga2Settings::refinement_offspring: (1+1)-ES children from each refined objective's best feasible member
  /// overwrite the last offspring. Offspring position N - 1 - j refines refinement_objectives[j mod size].
  void refine() {
    const auto& objectives = settings_.refinement_objectives;
    for (std::size_t j = 0; j < refinement_made_.size(); ++j) {
      const std::size_t m = static_cast<std::size_t>(objectives[j % objectives.size()]);
      refinement_made_[j] = 0;
      std::size_t parent = 0;
      double best = kInfinity;
      for (std::size_t k = 0; k < N_; ++k) {
        const std::size_t slot = population_[k];
        const double value = objectives_[slot * M_ + m];
        if (violation_[slot] <= 0.0 && value < best) {
          best = value;
          parent = slot;
        }
      }
      if (!(best < kInfinity)) continue;  // no feasible member yet: the SBX child stays
      const std::size_t position = N_ - 1 - j;
      double* child = &x_[offspring_[position] * n_];
      std::copy_n(&x_[parent * n_], n_, child);
      const auto groups = static_cast<std::uint32_t>(refinement_groups_.size());
      const auto& group = refinement_groups_[refinement_random_.below(groups)];
      for (const std::size_t i : group) {
        const double moved = child[i] + refinement_step_[m] * (upper_[i] - lower_[i]) * gaussian();
        child[i] = std::min(std::max(moved, lower_[i]), upper_[i]);
      }
      copy_of_[position] = -1;
      refinement_parent_value_[j] = best;
      refinement_made_[j] = 1;
    }
  }

  /// The 1/5 success rule per refined objective: σ × 1.5 after a success, × 1.5^(-1/4) after a failure, so σ
  /// stays put when one child in five succeeds.
  void adaptRefinementSteps() {
    const auto& objectives = settings_.refinement_objectives;
    for (std::size_t j = 0; j < refinement_made_.size(); ++j) {
      if (!refinement_made_[j]) continue;
      const std::size_t m = static_cast<std::size_t>(objectives[j % objectives.size()]);
      const std::size_t slot = offspring_[N_ - 1 - j];
      const bool success = violation_[slot] <= 0.0 && objectives_[slot * M_ + m] < refinement_parent_value_[j];
      double& step = refinement_step_[m];
      step = std::min(std::max(step * (success ? 1.5 : kRefinementShrink), 1e-6), 0.2);
    }
  }

  /// A standard normal draw (Box-Muller) from the refinement's own stream.
  double gaussian() {
    const double u1 = 1.0 - refinement_random_.uniform(), u2 = refinement_random_.uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

  /// Nsga2Settings::immigration: its design vectors overwrite the first offspring (evaluated like them).
  void immigrate() {
    std::vector<Individual> population(N_, Individual{std::vector<double>(n_), std::vector<double>(M_), 0.0});
    fill(population);
    const std::vector<std::vector<double>> immigrants = settings_.immigration(population);
    for (std::size_t k = 0; k < immigrants.size() && k < N_; ++k) {
      require(immigrants[k].size() == n_, "immigrant[" + std::to_string(k) + "] size", immigrants[k].size(),
              "must equal the problem dimension " + std::to_string(n_));
      copyClipped(immigrants[k], &x_[offspring_[k] * n_]);
      copy_of_[k] = -1;
    }
  }

  /// `from` clipped to the bounds, into x.
  void copyClipped(const std::vector<double>& from, double* x) const {
    for (std::size_t i = 0; i < n_; ++i) x[i] = std::min(std::max(from[i], lower_[i]), upper_[i]);
  }

  /// The parent slot whose x equals `child` bit for bit, or -1.
  std::int64_t copyOf(const double* child, std::uint32_t p1, std::uint32_t p2) const {
    const std::size_t bytes = n_ * sizeof(double);
    if (std::memcmp(child, &x_[p1 * n_], bytes) == 0) return p1;
    if (std::memcmp(child, &x_[p2 * n_], bytes) == 0) return p2;
    return -1;
  }

  /// Environmental selection (Deb 2002, Sec. III-C): whole fronts of the 2N slots while they fit, then the
  /// most crowded-apart members of the next front. Ranks stay valid for the survivors (all better fronts
  /// survive whole); crowding is recomputed on the survivors of the split front, as pagmo does.
  void select() {
    sorter_.rank(2 * N_, keys_.data(), rankingViolation(), rank_.data());
    std::size_t taken = 0;
    for (std::size_t k = 0; k < sorter_.frontCount() && taken < N_; ++k) {
      const std::uint32_t* front = sorter_.front(k);
      const std::size_t size = sorter_.frontSize(k);
      sorter_.crowding(front, size, keys_.data(), sorter_.lexicographic(k), crowding_.data());
      if (taken + size <= N_) {
        std::copy(front, front + size, selected_.begin() + static_cast<std::ptrdiff_t>(taken));
        taken += size;
      } else {
        std::uint32_t* split = &selected_[taken];
        std::copy(front, front + size, split);
        sorter_.sortByCrowding(split, size, crowding_.data());
        const std::size_t keep = N_ - taken;
        std::fill(in_population_.begin(), in_population_.end(), 0);
        for (std::size_t t = 0; t < keep; ++t) in_population_[split[t]] = 1;
        sorter_.crowdingOfSubset(in_population_.data(), keep, keys_.data(), crowding_.data());
        taken = N_;
      }
    }
    // Survivors become the population; the other slots take the next offspring.
    std::fill(in_population_.begin(), in_population_.end(), 0);
    for (std::size_t k = 0; k < N_; ++k) {
      population_[k] = selected_[k];
      in_population_[selected_[k]] = 1;
    }
    std::size_t free = 0;
    for (std::size_t slot = 0; slot < 2 * N_; ++slot) {
      offspring_[free] = static_cast<std::uint32_t>(slot);  // kept if free (no branch; one spare entry)
      free += !in_population_[slot];
    }
  }

  void fill(std::vector<Individual>& out) const {
    for (std::size_t k = 0; k < N_; ++k) {
      const std::size_t slot = population_[k];
      std::copy(&x_[slot * n_], &x_[slot * n_] + n_, out[k].x.begin());
      std::copy(&objectives_[slot * M_], &objectives_[slot * M_] + M_, out[k].objectives.begin());
      out[k].violation = violation_[slot];
    }
  }

  const MultiObjectiveProblem& problem_;
  const Nsga2Settings settings_;
  const std::size_t N_, n_, M_;
  const std::vector<double> lower_, upper_;
  Variation operators_;
  Random random_;
  Random refinement_random_;  ///< Nsga2Settings::refinement_offspring's own stream
  Sorter sorter_;
  std::vector<std::vector<std::size_t>> refinement_groups_;
  std::vector<double> refinement_step_;          ///< σ per objective (fraction of each variable's range)
  std::vector<double> refinement_parent_value_;  ///< per refinement position: the parent's objective value
  std::vector<unsigned char> refinement_made_;   ///< per refinement position: an ES child was made this generation

  std::vector<double> x_, objectives_, violation_, keys_, crowding_;
  std::vector<int> rank_;
  std::vector<std::uint32_t> population_, offspring_, selected_;
  std::vector<std::int64_t> copy_of_;         ///< per offspring position: the parent slot it copies, or -1
  std::vector<std::uint32_t> to_evaluate_;    ///< the offspring slots evaluated this generation
  std::size_t reused_ = 0;                    ///< offspring that took an identical parent's values
  std::vector<std::uint32_t> shuffle_[2];  ///< two persistent permutations of population positions (pagmo)
  std::vector<unsigned char> in_population_;
  std::vector<Individual> observed_;
};

}  // namespace

Nsga2Result runNsga2(const MultiObjectiveProblem& problem, const std::vector<std::vector<double>>& initial,
                     const Nsga2Settings& settings, const Nsga2Observer& observer) {
  validate(problem, initial, settings);
  Nsga2Run run(problem, settings);
  return run.run(initial, observer);
}

std::vector<std::size_t> paretoFront(const std::vector<Individual>& population) {
  const std::size_t count = population.size();
  std::vector<std::size_t> candidates;
  for (std::size_t i = 0; i < count; ++i) {
    const auto& f = population[i].objectives;
    if (!population[i].feasible()) continue;
    require(f.size() == population.front().objectives.size(),
            "population[" + std::to_string(i) + "] objectives size", f.size(),
            "must equal population[0]'s " + std::to_string(population.front().objectives.size()));
    if (std::any_of(f.begin(), f.end(), [](double v) { return std::isnan(v); })) continue;
    candidates.push_back(i);
  }
  auto dominates = [&](const std::vector<double>& a, const std::vector<double>& b) {
    bool strictly = false;
    for (std::size_t m = 0; m < a.size(); ++m) {
      if (a[m] > b[m]) return false;
      strictly |= a[m] < b[m];
    }
    return strictly;
  };
  std::vector<std::size_t> front;
  for (const std::size_t i : candidates) {
    const auto& fi = population[i].objectives;
    const bool dominated = std::any_of(candidates.begin(), candidates.end(), [&](std::size_t j) {
      return dominates(population[j].objectives, fi);
    });
    if (dominated) continue;
    const bool duplicate = std::any_of(front.begin(), front.end(), [&](std::size_t k) {
      return population[k].objectives == fi || population[k].x == population[i].x;
    });
    if (!duplicate) front.push_back(i);
  }
  return front;
}

std::vector<int> nonDominatedRanks(const std::vector<Individual>& population) {
  const std::size_t count = population.size();
  if (count == 0) return {};
  const std::size_t M = population.front().objectives.size();
  std::vector<double> keys(count * M), violation(count);
  for (std::size_t i = 0; i < count; ++i) {
    const auto& f = population[i].objectives;
    require(f.size() == M, "population[" + std::to_string(i) + "] objectives size", f.size(),
            "must equal population[0]'s " + std::to_string(M));
    violation[i] = population[i].violation;
    if (std::isnan(violation[i]) || std::any_of(f.begin(), f.end(), [](double v) { return std::isnan(v); }))
      violation[i] = kInfinity;
    makeKeys(f.data(), violation[i], M, ConstraintHandling::constrained_domination, &keys[i * M]);
  }
  Sorter sorter;
  sorter.reserve(count, M);
  std::vector<int> ranks(count);
  sorter.rank(count, keys.data(), violation.data(), ranks.data());
  return ranks;
}

}  // namespace arena
