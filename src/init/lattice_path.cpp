#include "arena/init/lattice_path.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <vector>

#include "arena/core/error.hpp"
#include "arena/environment/environment.hpp"

namespace arena {
namespace {

/// Kept above Environment::segmentFree's contact tolerance (1e-4 m) and the field's float rounding, so that a
/// certified edge is also free for segmentFree.
constexpr double kCertificateMargin = 3e-4;

/// The 3-D octile distance d_max + (√2 - 1) d_mid + (√3 - √2) d_min of Δ (|Δ| sorted): the length of the
/// shortest 26-connected lattice path between two nodes Δ apart in free space, so a lower bound of it anywhere.
double octile(const Vec3& delta) {
  std::array<double, 3> d{std::abs(delta.x()), std::abs(delta.y()), std::abs(delta.z())};
  std::sort(d.begin(), d.end());
  return d[2] + (std::sqrt(2.0) - 1.0) * d[1] + (std::sqrt(3.0) - std::sqrt(2.0)) * d[0];
}

/// The nodes reached so far, by sub-lattice index: open addressing with linear probing, so that memory grows
/// with the search and not with the map.
class NodeTable {
 public:
  NodeTable() : slots_(1024, -1) {}
  /// The record of `key`, or -1.
  std::int32_t find(std::uint64_t key) const {
    for (std::size_t i = hash(key);; i = (i + 1) & (slots_.size() - 1)) {
      const std::int32_t r = slots_[i];
      if (r < 0 || keys_[static_cast<std::size_t>(r)] == key) return r;
    }
  }
  /// Adds `key` (not present) as record `record`.
  void insert(std::uint64_t key, std::int32_t record) {
    if (2 * (keys_.size() + 1) > slots_.size()) grow();
    keys_.push_back(key);
    place(key, record);
  }

 private:
  std::size_t hash(std::uint64_t key) const {
    key *= 0x9E3779B97F4A7C15ULL;
    return static_cast<std::size_t>(key >> 20) & (slots_.size() - 1);
  }
  void place(std::uint64_t key, std::int32_t record) {
    std::size_t i = hash(key);
    while (slots_[i] >= 0) i = (i + 1) & (slots_.size() - 1);
    slots_[i] = record;
  }
  void grow() {
    slots_.assign(2 * slots_.size(), -1);
    for (std::size_t r = 0; r < keys_.size(); ++r) place(keys_[r], static_cast<std::int32_t>(r));
  }
  std::vector<std::int32_t> slots_;
  std::vector<std::uint64_t> keys_;  ///< keys_[record]
};

struct NodeRecord {
  Index3 lattice;       ///< sub-lattice coordinates
  float clearance;      ///< the field's exact node value
  double g = std::numeric_limits<double>::infinity();  ///< path length from the start
  std::int32_t parent = -1;  ///< -1: joined to the start directly
  bool closed = false;
};

struct OpenEntry {
  double f, g;
  std::int32_t record;
  /// std::priority_queue keeps the largest first: the smallest f, then the largest g (deepest first, fewer
  /// expansions among the many equal-length lattice paths), then the smallest record (deterministic).
  bool operator<(const OpenEntry& o) const {
    if (f != o.f) return f > o.f;
    if (g != o.g) return g < o.g;
    return record > o.record;
  }
};

/// The sub-lattice of the field's nodes every `stride`-th node inside the bounds: node u is field node
/// first + stride u, for 0 <= u < count.
struct SubLattice {
  Vec3 origin;  ///< the field's node 0
  double h;     ///< field resolution
  int stride;
  double step;  ///< stride * h: the node spacing
  Index3 first, count;

  Vec3 position(const Index3& u) const { return origin + h * (first + stride * u).cast<double>(); }
  std::uint64_t key(const Index3& u) const {
    return (static_cast<std::uint64_t>(u.z()) * static_cast<std::uint64_t>(count.y()) +
            static_cast<std::uint64_t>(u.y())) *
               static_cast<std::uint64_t>(count.x()) +
           static_cast<std::uint64_t>(u.x());
  }
  bool inside(const Index3& u) const { return (u.array() >= 0).all() && (u.array() < count.array()).all(); }
  Index3 nearestNode(const Vec3& p) const {
    Index3 u;
    for (int k = 0; k < 3; ++k)
      u[k] = std::clamp(static_cast<int>(std::lround((p[k] - origin[k] - h * first[k]) / step)), 0, count[k] - 1);
    return u;
  }
};

/// The sub-lattice inside env.bounds(); false when no node lies inside them along some axis.
bool boundedSubLattice(const Environment& env, int stride, double step, SubLattice& lattice) {
  const DistanceField& field = env.field();
  const double h = field.resolution();
  const Vec3 origin = field.region().min;
  const Box3& bounds = env.bounds();
  lattice.origin = origin;
  lattice.h = h;
  lattice.stride = stride;
  lattice.step = step;
  for (int k = 0; k < 3; ++k) {
    // The first and last field nodes inside the bounds, with the same arithmetic as `position` (a node a rounding
    // error outside would fail the final segmentFree and lose the candidate).
    int lo = std::max(0, static_cast<int>(std::ceil((bounds.min[k] - origin[k]) / h - 1e-9)));
    while (lo < field.dims()[k] && origin[k] + h * lo < bounds.min[k]) ++lo;
    int last = std::min(field.dims()[k] - 1, static_cast<int>(std::floor((bounds.max[k] - origin[k]) / h + 1e-9)));
    while (last >= lo && origin[k] + h * last > bounds.max[k]) --last;
    if (last < lo) return false;
    lattice.first[k] = lo;
    lattice.count[k] = (last - lo) / stride + 1;
  }
  return true;
}

/// The 26 neighbour offsets of a node and their lengths.
struct Neighbours {
  std::array<Index3, 26> offsets;
  std::array<double, 26> lengths;

  explicit Neighbours(double step) {
    for (int i = 0, z = -1; z <= 1; ++z)
      for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x) {
          if (x == 0 && y == 0 && z == 0) continue;
          offsets[static_cast<std::size_t>(i)] = Index3(x, y, z);
          lengths[static_cast<std::size_t>(i++)] = step * std::sqrt(static_cast<double>(x * x + y * y + z * z));
        }
  }
};

/// A* on the certified sub-lattice: the nodes reached, the open list, and the best path to the goal so far.
class LatticeSearch {
 public:
  LatticeSearch(const Environment& env, const SubLattice& lattice)
      : env_(env),
        lattice_(lattice),
        node_need_(env.robotRadius() + kCertificateMargin),
        edge_need_(2.0 * (env.robotRadius() + kCertificateMargin)) {}

  /// Joins the goal to the usable nodes that see it, and sets the heuristic octile(goal - n) - slack, a lower
  /// bound of what is left (A* is then exact on this graph): a path from n ends with a lattice path to a goal
  /// node m, at least octile(m - n) >= octile(goal - n) - octile(goal - m), and the straight join |goal - m|;
  /// slack is the largest octile(goal - m) - |goal - m|. False when no node joins the goal.
  bool joinGoal(const Vec3& goal) {
    goal_ = goal;
    const std::vector<std::int32_t> goal_nodes = joinable(goal, false);
    goal_edge_.assign(records_.size(), -1.0);
    for (const std::int32_t r : goal_nodes) {
      const Vec3 join = goal - lattice_.position(records_[static_cast<std::size_t>(r)].lattice);
      goal_edge_[static_cast<std::size_t>(r)] = join.norm();
      slack_ = std::max(slack_, octile(join) - join.norm());
    }
    return !goal_nodes.empty();
  }

  /// Opens the usable nodes that the start sees, at their straight distance from it.
  void joinStart(const Vec3& start) {
    for (const std::int32_t r : joinable(start, true)) {
      NodeRecord& node = records_[static_cast<std::size_t>(r)];
      const Vec3 q = lattice_.position(node.lattice);
      node.g = (q - start).norm();
      open_.push({node.g + heuristic(q), node.g, r});
    }
  }

  /// Expands nodes until no open node can lead to a shorter path than the best found, or max_expansions.
  void run(int max_expansions, LatticePath& result) {
    const Neighbours neighbours(lattice_.step);
    while (!open_.empty()) {
      const OpenEntry top = open_.top();
      if (top.f >= best_total_) break;  // no open node can lead to a shorter path
      open_.pop();
      NodeRecord& node = records_[static_cast<std::size_t>(top.record)];
      if (node.closed || top.g > node.g) continue;
      if (result.expansions == max_expansions) {
        result.expansion_limit_reached = true;
        break;
      }
      node.closed = true;
      ++result.expansions;
      const std::size_t index = static_cast<std::size_t>(top.record);
      if (index < goal_edge_.size() && goal_edge_[index] >= 0.0 && node.g + goal_edge_[index] < best_total_) {
        best_total_ = node.g + goal_edge_[index];
        best_last_ = top.record;
      }
      expand(top.record, neighbours);
    }
  }

  /// The path found, start to goal: nodes between two steps in the same direction are left out (the two free
  /// edges make one free segment, and fewer vertices make the rope cheaper: its first pass tests every pair of
  /// nodes ahead). Empty when the goal was not reached.
  std::vector<Vec3> path(const Vec3& start) const {
    if (best_last_ < 0) return {};
    std::vector<Vec3> points{goal_};
    Index3 previous_step = Index3::Zero();
    for (std::int32_t r = best_last_; r >= 0;) {
      const NodeRecord& node = records_[static_cast<std::size_t>(r)];
      const Index3 step_ahead =
          node.parent >= 0 ? Index3(records_[static_cast<std::size_t>(node.parent)].lattice - node.lattice)
                           : Index3::Zero();
      if (r == best_last_ || node.parent < 0 || step_ahead != previous_step)
        points.push_back(lattice_.position(node.lattice));
      previous_step = step_ahead;
      r = node.parent;
    }
    points.push_back(start);
    std::reverse(points.begin(), points.end());
    return points;
  }

 private:
  double heuristic(const Vec3& p) const { return octile(goal_ - p) - slack_; }

  /// The record of node u, added when first reached; -1 for an unusable node.
  std::int32_t recordOf(const Index3& u) {
    const std::uint64_t k = lattice_.key(u);
    std::int32_t r = table_.find(k);
    if (r >= 0) return r;
    const Index3 n = lattice_.first + lattice_.stride * u;
    const float c = env_.field().node(n.x(), n.y(), n.z());
    if (!(c >= node_need_)) return -1;
    r = static_cast<std::int32_t>(records_.size());
    records_.push_back({u, c});
    table_.insert(k, r);
    return r;
  }

  /// The usable nodes within two steps of p that p sees, in a fixed order.
  std::vector<std::int32_t> joinable(const Vec3& p, bool from_p) {
    std::vector<std::int32_t> nodes;
    const Index3 c = lattice_.nearestNode(p);
    for (int z = -2; z <= 2; ++z)
      for (int y = -2; y <= 2; ++y)
        for (int x = -2; x <= 2; ++x) {
          const Index3 u = c + Index3(x, y, z);
          if (!lattice_.inside(u)) continue;
          const std::int32_t r = recordOf(u);
          if (r < 0) continue;
          const Vec3 q = lattice_.position(u);
          if (from_p ? env_.segmentFree(p, q) : env_.segmentFree(q, p)) nodes.push_back(r);
        }
    return nodes;
  }

  /// Relaxes the certified edges from the closed node `record`: d(a) + d(b) - L >= 2 (r + margin).
  void expand(std::int32_t record, const Neighbours& neighbours) {
    const NodeRecord& node = records_[static_cast<std::size_t>(record)];
    const Index3 u = node.lattice;
    const double g = node.g;
    const float c = node.clearance;
    for (std::size_t i = 0; i < neighbours.offsets.size(); ++i) {
      const Index3 v = u + neighbours.offsets[i];
      if (!lattice_.inside(v)) continue;
      const std::int32_t r = recordOf(v);  // may grow `records_`: `node` is not used below
      if (r < 0) continue;
      NodeRecord& next = records_[static_cast<std::size_t>(r)];
      if (next.closed || static_cast<double>(c) + next.clearance - neighbours.lengths[i] < edge_need_) continue;
      const double g_next = g + neighbours.lengths[i];
      if (g_next >= next.g) continue;
      next.g = g_next;
      next.parent = record;
      open_.push({g_next + heuristic(lattice_.position(v)), g_next, r});
    }
  }

  const Environment& env_;
  const SubLattice& lattice_;
  const double node_need_;
  const double edge_need_;
  NodeTable table_;
  std::vector<NodeRecord> records_;
  std::priority_queue<OpenEntry> open_;
  Vec3 goal_ = Vec3::Zero();
  std::vector<double> goal_edge_;  ///< |node - goal| for the goal's nodes, by record; -1 for the others
  double slack_ = 0.0;
  double best_total_ = std::numeric_limits<double>::infinity();
  std::int32_t best_last_ = -1;
};

}  // namespace

LatticePath latticePath(const Environment& env, const Vec3& start, const Vec3& goal, double spacing,
                        int max_expansions) {
  require(std::isfinite(spacing) && spacing > 0.0, "lattice_spacing", spacing, "must be positive and finite");
  require(max_expansions >= 1, "lattice_max_expansions", max_expansions, "must be at least 1");
  const double h = env.field().resolution();
  const int stride = std::max(1, static_cast<int>(std::lround(spacing / h)));
  LatticePath result;
  result.spacing = stride * h;
  SubLattice lattice;
  if (!boundedSubLattice(env, stride, result.spacing, lattice)) return result;

  LatticeSearch search(env, lattice);
  const bool goal_joined = search.joinGoal(goal);
  search.joinStart(start);
  if (!goal_joined) return result;
  search.run(max_expansions, result);
  std::vector<Vec3> points = search.path(start);
  if (points.empty()) return result;
  // The certificate makes every edge free; segmentFree confirms it, so that a caller may rely on it alone.
  for (std::size_t i = 1; i < points.size(); ++i)
    if (!env.segmentFree(points[i - 1], points[i])) return result;
  result.points = std::move(points);
  return result;
}

}  // namespace arena
