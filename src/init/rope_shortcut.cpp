#include "arena/init/rope_shortcut.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "arena/core/error.hpp"

namespace arena {
namespace {

using SegmentFree = std::function<bool(const Vec3&, const Vec3&)>;

/// Rope passes stop when one pass shortens the path by less than this fraction of the subdivision step
/// (OMPL 1.7's ropeShortcutPath calls the same idea its "equivalence tolerance", relative to delta).
constexpr double kRopeTolerance = 1e-3;
/// Safety cap on rope passes per level; in practice the rope converges in a handful.
constexpr int kMaxRopePasses = 200;
/// The most nodes a rope's path is subdivided into at node_spacing.
constexpr double kMaxRopeNodes = 1e5;
/// Refinement levels halve the subdivision step down to node_spacing / kRefinement.
constexpr double kRefinement = 8.0;
/// On refinement levels a node looks for shortcuts at most this many (current) steps ahead.
constexpr double kWindowSteps = 8.0;
/// A resampled node closer than this fraction of the spacing to a kept rope corner is dropped if the edge
/// that replaces it is free (avoids two control points almost on top of each other).
constexpr double kMinGapFraction = 0.25;
/// Pushing samples off the rope: first push spacing / 1024, growing by sqrt(2) per round (at most up to
/// the spacing, about 30 rounds).
constexpr double kFirstPushFraction = 1.0 / 1024.0;
constexpr double kPushGrowth = 1.4142135623730951;
constexpr int kMaxPushIterations = 64;

/// Drops consecutive duplicates (zero-length edges).
std::vector<Vec3> withoutDuplicates(const std::vector<Vec3>& path) {
  std::vector<Vec3> out;
  out.reserve(path.size());
  for (const Vec3& p : path)
    if (out.empty() || (p - out.back()).norm() > 1e-12) out.push_back(p);
  if (out.size() == 1) out.push_back(path.back());  // start == goal: keep two nodes
  return out;
}

/// A polyline with intermediate nodes; `vertex[i]` marks the nodes that were vertices before subdivision.
struct Subdivided {
  std::vector<Vec3> points;
  std::vector<char> vertex;
};

/// Intermediate nodes: every edge of length l is split into ceil(l / step) equal parts (vertices kept), so
/// each new edge is a sub-segment of a free edge and stays free.
Subdivided subdivide(const std::vector<Vec3>& path, double step) {
  Subdivided out{{path.front()}, {1}};
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vec3 a = path[i - 1];
    const Vec3 b = path[i];
    const int parts = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step - 1e-9)));
    for (int k = 1; k < parts; ++k) {
      out.points.push_back(a + (b - a) * (static_cast<double>(k) / parts));
      out.vertex.push_back(0);
    }
    out.points.push_back(b);
    out.vertex.push_back(1);
  }
  return out;
}

/// One rope pass over a subdivided path. Each edge of the result is either a checked shortcut or a piece
/// of one edge of the path before subdivision (hence free), so a pass never fails and never lengthens it.
/// - window == 0, RRT-Rope as published (Petit & Lussier Desbiens 2021): from the current node, connect
///   to the farthest node ahead whose straight segment is free (farthest first), continue from that node.
/// - window > 0, local refinement: candidates are the nodes at most `window` metres ahead along the path;
///   the node jumps to the farthest free one only if that cuts a corner, otherwise it moves on by one
///   node, so that the nodes just before a corner get to cut it (a jump from far away would land on it).
/// Intermediate nodes that end up on a straight stretch are not kept.
std::vector<Vec3> pullForward(const Subdivided& path, double window, const SegmentFree& segment_free) {
  const std::vector<Vec3>& p = path.points;
  const std::size_t n = p.size();
  std::vector<double> arc(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) arc[i] = arc[i - 1] + (p[i] - p[i - 1]).norm();
  std::vector<std::size_t> next_vertex(n, n - 1);  // first vertex after node i
  for (std::size_t i = n - 1; i-- > 0;) next_vertex[i] = path.vertex[i + 1] ? i + 1 : next_vertex[i + 1];
  std::vector<Vec3> out{p.front()};
  std::size_t last_kept = 0;
  std::size_t i = 0;
  std::size_t far = 0;
  while (i + 1 < n) {
    if (window > 0.0) {
      // Nothing to cut while the window does not reach past the next vertex: move on along the edge to the
      // first node whose window does (or to the vertex itself).
      const std::size_t v = next_vertex[i];
      if (v + 1 == n) break;  // one straight edge left to the goal
      if (arc[v + 1] - arc[i] > window) {
        std::size_t k = i + 1;
        while (k < v && arc[v + 1] - arc[k] > window) ++k;
        i = k;
        if (k == v) {
          out.push_back(p[v]);
          last_kept = v;
        }
        continue;
      }
      far = std::max(far, i + 1);
      while (far + 1 < n && arc[far + 1] - arc[i] <= window) ++far;
    } else {
      far = n - 1;
    }
    std::size_t j = far;
    while (j > i + 1 && !segment_free(p[i], p[j])) --j;
    bool shortcut = j > i + 1;
    if (shortcut && window > 0.0 && arc[j] - arc[i] - (p[j] - p[i]).norm() <= 1e-12 * (arc[j] - arc[i])) {
      shortcut = false;  // straight on: step instead
      j = i + 1;
    }
    if (shortcut && last_kept != i) {
      out.push_back(p[i]);
      last_kept = i;
    }
    i = j;
    if (shortcut || path.vertex[j] || j + 1 == n) {
      out.push_back(p[j]);
      last_kept = j;
    }
  }
  if (last_kept + 1 != n) out.push_back(p.back());
  return out;
}

std::vector<Vec3> pullBackward(Subdivided path, double window, const SegmentFree& segment_free) {
  std::reverse(path.points.begin(), path.points.end());
  std::reverse(path.vertex.begin(), path.vertex.end());
  std::vector<Vec3> out = pullForward(path, window, segment_free);
  std::reverse(out.begin(), out.end());
  return out;
}

/// Arc-length parametrisation of a polyline.
class ArcLength {
 public:
  explicit ArcLength(const std::vector<Vec3>& path) : path_(path), arc_(path.size(), 0.0) {
    for (std::size_t i = 1; i < path.size(); ++i) arc_[i] = arc_[i - 1] + (path[i] - path[i - 1]).norm();
  }
  double length() const { return arc_.back(); }
  double at(std::size_t vertex) const { return arc_[vertex]; }
  Vec3 point(double s) const {
    if (s <= 0.0) return path_.front();
    if (s >= length()) return path_.back();
    const auto e = static_cast<std::size_t>(std::upper_bound(arc_.begin(), arc_.end(), s) - arc_.begin());
    const double t = (s - arc_[e - 1]) / (arc_[e] - arc_[e - 1]);
    return path_[e - 1] + t * (path_[e] - path_[e - 1]);
  }

 private:
  const std::vector<Vec3>& path_;
  std::vector<double> arc_;
};

/// Where the chord between two consecutive samples is not free, pushes the interior samples at its ends
/// away from the inside of the bend (along q_k - (q_{k-1} + q_{k+1}) / 2; a taut rope only bends around
/// obstacles, which lie on the inside), by a distance that grows geometrically, until every edge is free.
/// This keeps one node per sample around curved obstacles, where any chord between two points of the
/// hugging rope enters the obstacle. Returns false if some push would exceed the spacing.
bool pushOffCorners(std::vector<Vec3>& q, double spacing, const SegmentFree& segment_free) {
  const std::size_t n = q.size();
  std::vector<Vec3> out(n, Vec3::Zero());
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const Vec3 d = q[k] - 0.5 * (q[k - 1] + q[k + 1]);
    if (d.norm() > 1e-12 * spacing) out[k] = d.normalized();
  }
  std::vector<double> push(n, 0.0);
  const auto node = [&](std::size_t k) { return Vec3(q[k] + push[k] * out[k]); };
  std::vector<char> blocked(n, 0);
  for (int iteration = 0; iteration < kMaxPushIterations; ++iteration) {
    std::fill(blocked.begin(), blocked.end(), 0);
    bool any = false;
    for (std::size_t k = 0; k + 1 < n; ++k) {
      if (!segment_free(node(k), node(k + 1))) {
        blocked[k] = blocked[k + 1] = 1;
        any = true;
      }
    }
    if (!any) {
      for (std::size_t k = 0; k < n; ++k) q[k] = node(k);
      return true;
    }
    bool moved = false;
    for (std::size_t k = 1; k + 1 < n; ++k) {
      if (!blocked[k] || out[k].isZero()) continue;
      push[k] = push[k] == 0.0 ? kFirstPushFraction * spacing : kPushGrowth * push[k];
      if (push[k] > spacing) return false;
      moved = true;
    }
    if (!moved) return false;
  }
  return false;
}

/// Fallback that always succeeds: where the chord between two samples is not free, keeps rope vertices
/// between them (from the last node, the farthest one it sees; consecutive rope vertices are on one rope
/// edge, so this terminates). Every edge is then a sub-segment of a rope edge. Samples left very close to
/// a kept corner are dropped when the edge replacing them is free and no longer than `max_edge`.
std::vector<Vec3> keepCorners(const std::vector<Vec3>& rope, const ArcLength& arc, const std::vector<Vec3>& samples,
                              double spacing, double max_edge, const SegmentFree& segment_free) {
  struct Node {
    Vec3 p;
    bool corner;
  };
  const int segments = static_cast<int>(samples.size()) - 1;
  std::vector<Node> nodes{{samples.front(), false}};
  std::size_t next_vertex = 1;  // first rope vertex with arc > current sample
  for (int k = 1; k <= segments; ++k) {
    const double s0 = spacing * (k - 1);
    const double s1 = k == segments ? arc.length() : spacing * k;
    const Vec3& b = samples[static_cast<std::size_t>(k)];
    while (next_vertex < rope.size() && arc.at(next_vertex) <= s0) ++next_vertex;
    if (!segment_free(nodes.back().p, b)) {
      std::vector<Vec3> candidates;
      for (std::size_t v = next_vertex; v + 1 < rope.size() && arc.at(v) < s1; ++v) candidates.push_back(rope[v]);
      candidates.push_back(b);
      std::size_t from = 0;
      while (true) {
        const Vec3 last = nodes.back().p;
        std::size_t j = candidates.size() - 1;
        while (j > from && !segment_free(last, candidates[j])) --j;
        if (j + 1 == candidates.size()) break;  // b is visible
        nodes.push_back({candidates[j], true});
        from = j + 1;
      }
    }
    nodes.push_back({b, false});
  }

  const double min_gap = kMinGapFraction * spacing;
  for (std::size_t i = 1; i + 1 < nodes.size();) {
    const bool crowded = !nodes[i].corner && ((nodes[i - 1].corner && (nodes[i].p - nodes[i - 1].p).norm() < min_gap) ||
                                              (nodes[i + 1].corner && (nodes[i].p - nodes[i + 1].p).norm() < min_gap));
    if (crowded && (nodes[i + 1].p - nodes[i - 1].p).norm() <= max_edge &&
        segment_free(nodes[i - 1].p, nodes[i + 1].p)) {
      nodes.erase(nodes.begin() + static_cast<std::ptrdiff_t>(i));
    } else {
      ++i;
    }
  }
  std::vector<Vec3> out;
  out.reserve(nodes.size());
  for (const Node& n : nodes) out.push_back(n.p);
  return out;
}

/// `segments` + 1 nodes at equal arc length along `rope`, its ends included (the paper's equidistant nodes).
std::vector<Vec3> equidistantNodes(const std::vector<Vec3>& rope, int segments) {
  const ArcLength arc(rope);
  const double spacing = arc.length() / segments;
  std::vector<Vec3> samples{rope.front()};
  for (int k = 1; k < segments; ++k) samples.push_back(arc.point(spacing * k));
  samples.push_back(rope.back());
  return samples;
}

/// Equal-arc-length resampling of the taut rope with `segments` edges (samples include start and goal).
/// Resampled chords that cut into an obstacle are fixed by pushOffCorners, or else by keepCorners.
std::vector<Vec3> resample(const std::vector<Vec3>& rope, int segments, double max_edge,
                           const SegmentFree& segment_free) {
  const ArcLength arc(rope);
  const double spacing = arc.length() / segments;
  const std::vector<Vec3> samples = equidistantNodes(rope, segments);

  std::vector<Vec3> pushed = samples;
  if (pushOffCorners(pushed, spacing, segment_free)) return pushed;
  return keepCorners(rope, arc, samples, spacing, max_edge, segment_free);
}

/// ropeShortcut's preconditions: at least 2 finite points, a positive finite spacing, free edges.
void requireRopeInput(const std::vector<Vec3>& path, double node_spacing, const SegmentFree& segment_free) {
  require(path.size() >= 2, "path", path.size(), "needs at least 2 points (start and goal)");
  require(std::isfinite(node_spacing) && node_spacing > 0.0, "node_spacing", node_spacing, "must be positive and finite");
  for (std::size_t i = 0; i < path.size(); ++i)
    require(path[i].allFinite(), "path[" + std::to_string(i) + "]", toString(path[i]), "must be finite");
  // The subdivisions are counted in int and held in memory: 10^5 nodes bound both.
  const double length = polylineLength(path);
  require(length / node_spacing <= kMaxRopeNodes, "node_spacing", node_spacing,
          "must be at least " + describe(length / kMaxRopeNodes) + " m, a " + describe(kMaxRopeNodes) +
              "th of the path's " + describe(length) + " m");
  for (std::size_t i = 1; i < path.size(); ++i)
    require(segment_free(path[i - 1], path[i]), "path edge " + std::to_string(i - 1) + "-" + std::to_string(i),
            toString(path[i - 1]) + " -> " + toString(path[i]), "is not free");
}

}  // namespace

const char* toString(RopeVariant variant) { return variant == RopeVariant::published ? "published" : "arena"; }

double quickRopeLength(const std::vector<Vec3>& path, double node_spacing, const SegmentFree& segment_free) {
  requireRopeInput(path, node_spacing, segment_free);
  const std::vector<Vec3> rope = withoutDuplicates(path);
  const double length = polylineLength(rope);
  if (length <= 1e-12) return 0.0;
  const double step = std::min(node_spacing, length / 3.0);
  const std::vector<Vec3> forward = pullForward(subdivide(rope, step), 0.0, segment_free);
  return std::min(length, polylineLength(pullBackward(subdivide(forward, step), 0.0, segment_free)));
}

std::vector<Vec3> ropeShortcut(const std::vector<Vec3>& path, double node_spacing, const SegmentFree& segment_free,
                               RopeVariant variant) {
  requireRopeInput(path, node_spacing, segment_free);

  std::vector<Vec3> rope = withoutDuplicates(path);
  double length = polylineLength(rope);
  if (length <= 1e-12) return std::vector<Vec3>(4, path.front());

  // Level 0 is RRT-Rope as published: intermediate nodes every δ = node_spacing (less for short paths, so
  // that the rope has nodes to move), forward and backward passes until the length stops improving. A node
  // can only move to another node of the subdivided path, so the rope stalls about δ away from the true
  // taut path at each corner; refinement levels halve δ (down to node_spacing / kRefinement) with passes
  // limited to local shortcuts, which brings the length within a fraction of a percent of the shortest.
  double step = std::min(node_spacing, length / 3.0);
  const double finest = variant == RopeVariant::published ? step : step / kRefinement;
  for (int level = 0;; ++level) {
    const double window = level == 0 ? 0.0 : kWindowSteps * step;
    for (int pass = 0; pass < kMaxRopePasses; ++pass) {
      std::vector<Vec3> next = pullForward(subdivide(rope, step), window, segment_free);
      next = pullBackward(subdivide(next, step), window, segment_free);
      const double next_length = polylineLength(next);
      const double gain = length - next_length;
      if (gain >= 0.0) {
        rope = std::move(next);
        length = next_length;
      }
      if (gain < kRopeTolerance * step) break;
    }
    if (step <= finest * (1.0 + 1e-9)) break;
    step *= 0.5;
  }
  if (length <= 1e-12) return std::vector<Vec3>(4, path.front());

  // Final nodes: equal spacing <= node_spacing, at least 3 edges (4 nodes) for a degree-3 curve.
  const int segments = std::max(3, static_cast<int>(std::ceil(length / node_spacing - 1e-9)));
  if (variant == RopeVariant::published) return equidistantNodes(rope, segments);
  return resample(rope, segments, node_spacing, segment_free);
}

}  // namespace arena
