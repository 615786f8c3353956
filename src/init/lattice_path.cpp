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

}  // namespace

LatticePath latticePath(const Environment& env, const Vec3& start, const Vec3& goal, double spacing,
                        int max_expansions) {
  require(std::isfinite(spacing) && spacing > 0.0, "lattice_spacing", spacing, "must be positive and finite");
  require(max_expansions >= 1, "lattice_max_expansions", max_expansions, "must be at least 1");
  const DistanceField& field = env.field();
  const double h = field.resolution();
  const int stride = std::max(1, static_cast<int>(std::lround(spacing / h)));
  LatticePath result;
  result.spacing = stride * h;
  const double step = result.spacing;

  // Sub-lattice node u is field node first + stride u; the nodes inside the bounds.
  const Vec3 origin = field.region().min;
  const Box3& bounds = env.bounds();
  Index3 first, count;
  for (int k = 0; k < 3; ++k) {
    // The first and last field nodes inside the bounds, with the same arithmetic as `position` below (a node a
    // rounding error outside would fail the final segmentFree and lose the candidate).
    int lo = std::max(0, static_cast<int>(std::ceil((bounds.min[k] - origin[k]) / h - 1e-9)));
    while (lo < field.dims()[k] && origin[k] + h * lo < bounds.min[k]) ++lo;
    int last = std::min(field.dims()[k] - 1, static_cast<int>(std::floor((bounds.max[k] - origin[k]) / h + 1e-9)));
    while (last >= lo && origin[k] + h * last > bounds.max[k]) --last;
    if (last < lo) return result;
    first[k] = lo;
    count[k] = (last - lo) / stride + 1;
  }
  const auto position = [&](const Index3& u) -> Vec3 {
    return origin + h * (first + stride * u).cast<double>();
  };
  const auto clearance = [&](const Index3& u) {
    const Index3 n = first + stride * u;
    return field.node(n.x(), n.y(), n.z());
  };
  const auto key = [&](const Index3& u) {
    return (static_cast<std::uint64_t>(u.z()) * static_cast<std::uint64_t>(count.y()) + static_cast<std::uint64_t>(u.y())) *
               static_cast<std::uint64_t>(count.x()) +
           static_cast<std::uint64_t>(u.x());
  };
  const auto inside = [&](const Index3& u) { return (u.array() >= 0).all() && (u.array() < count.array()).all(); };
  const double radius = env.robotRadius();
  const double node_need = radius + kCertificateMargin;
  const double edge_need = 2.0 * (radius + kCertificateMargin);

  NodeTable table;
  std::vector<NodeRecord> records;
  std::priority_queue<OpenEntry> open;
  const auto recordOf = [&](const Index3& u) -> std::int32_t {  // -1 for an unusable node
    const std::uint64_t k = key(u);
    std::int32_t r = table.find(k);
    if (r >= 0) return r;
    const float c = clearance(u);
    if (!(c >= node_need)) return -1;
    r = static_cast<std::int32_t>(records.size());
    records.push_back({u, c});
    table.insert(k, r);
    return r;
  };
  const auto nearestNode = [&](const Vec3& p) {
    Index3 u;
    for (int k = 0; k < 3; ++k)
      u[k] = std::clamp(static_cast<int>(std::lround((p[k] - origin[k] - h * first[k]) / step)), 0, count[k] - 1);
    return u;
  };
  // The usable nodes within two steps of p that p sees, in a fixed order.
  const auto joinable = [&](const Vec3& p, bool from_p) {
    std::vector<std::int32_t> nodes;
    const Index3 c = nearestNode(p);
    for (int z = -2; z <= 2; ++z)
      for (int y = -2; y <= 2; ++y)
        for (int x = -2; x <= 2; ++x) {
          const Index3 u = c + Index3(x, y, z);
          if (!inside(u)) continue;
          const std::int32_t r = recordOf(u);
          if (r < 0) continue;
          const Vec3 q = position(u);
          if (from_p ? env.segmentFree(p, q) : env.segmentFree(q, p)) nodes.push_back(r);
        }
    return nodes;
  };

  const std::vector<std::int32_t> goal_nodes = joinable(goal, false);
  std::vector<double> goal_edge(records.size(), -1.0);  // |node - goal| for the goal's nodes, by record
  // The heuristic octile(goal - n) - slack is a lower bound of what is left (A* is then exact on this graph): a
  // path from n ends with a lattice path to a goal node m, at least octile(m - n) >= octile(goal - n) -
  // octile(goal - m), and the straight join |goal - m|; slack is the largest octile(goal - m) - |goal - m|.
  double slack = 0.0;
  for (const std::int32_t r : goal_nodes) {
    const Vec3 join = goal - position(records[static_cast<std::size_t>(r)].lattice);
    goal_edge[static_cast<std::size_t>(r)] = join.norm();
    slack = std::max(slack, octile(join) - join.norm());
  }
  const auto heuristic = [&](const Vec3& p) { return octile(goal - p) - slack; };
  for (const std::int32_t r : joinable(start, true)) {
    NodeRecord& node = records[static_cast<std::size_t>(r)];
    const Vec3 q = position(node.lattice);
    node.g = (q - start).norm();
    open.push({node.g + heuristic(q), node.g, r});
  }
  if (goal_nodes.empty()) return result;

  std::array<Index3, 26> offsets;
  std::array<double, 26> lengths;
  for (int i = 0, z = -1; z <= 1; ++z)
    for (int y = -1; y <= 1; ++y)
      for (int x = -1; x <= 1; ++x) {
        if (x == 0 && y == 0 && z == 0) continue;
        offsets[static_cast<std::size_t>(i)] = Index3(x, y, z);
        lengths[static_cast<std::size_t>(i++)] = step * std::sqrt(static_cast<double>(x * x + y * y + z * z));
      }

  double best_total = std::numeric_limits<double>::infinity();
  std::int32_t best_last = -1;
  while (!open.empty()) {
    const OpenEntry top = open.top();
    if (top.f >= best_total) break;  // no open node can lead to a shorter path
    open.pop();
    NodeRecord& node = records[static_cast<std::size_t>(top.record)];
    if (node.closed || top.g > node.g) continue;
    if (result.expansions == max_expansions) {
      result.expansion_limit_reached = true;
      break;
    }
    node.closed = true;
    ++result.expansions;
    const std::size_t index = static_cast<std::size_t>(top.record);
    if (index < goal_edge.size() && goal_edge[index] >= 0.0 && node.g + goal_edge[index] < best_total) {
      best_total = node.g + goal_edge[index];
      best_last = top.record;
    }
    const Index3 u = node.lattice;
    const double g = node.g;
    const float c = node.clearance;
    for (std::size_t i = 0; i < offsets.size(); ++i) {
      const Index3 v = u + offsets[i];
      if (!inside(v)) continue;
      const std::int32_t r = recordOf(v);  // may grow `records`: `node` is not used below
      if (r < 0) continue;
      NodeRecord& next = records[static_cast<std::size_t>(r)];
      if (next.closed || static_cast<double>(c) + next.clearance - lengths[i] < edge_need) continue;
      const double g_next = g + lengths[i];
      if (g_next >= next.g) continue;
      next.g = g_next;
      next.parent = top.record;
      open.push({g_next + heuristic(position(v)), g_next, r});
    }
  }
  if (best_last < 0) return result;

  // Nodes between two steps in the same direction are left out: the two free edges make one free segment, and
  // fewer vertices make the rope cheaper (its first pass tests every pair of nodes ahead).
  std::vector<Vec3> points{goal};
  Index3 previous_step = Index3::Zero();
  for (std::int32_t r = best_last; r >= 0;) {
    const NodeRecord& node = records[static_cast<std::size_t>(r)];
    const Index3 step_ahead = node.parent >= 0 ? Index3(records[static_cast<std::size_t>(node.parent)].lattice - node.lattice) : Index3::Zero();
    if (r == best_last || node.parent < 0 || step_ahead != previous_step) points.push_back(position(node.lattice));
    previous_step = step_ahead;
    r = node.parent;
  }
  points.push_back(start);
  std::reverse(points.begin(), points.end());
  // The certificate makes every edge free; segmentFree confirms it, so that a caller may rely on it alone.
  for (std::size_t i = 1; i < points.size(); ++i)
    if (!env.segmentFree(points[i - 1], points[i])) return result;
  result.points = std::move(points);
  return result;
}

}  // namespace arena
