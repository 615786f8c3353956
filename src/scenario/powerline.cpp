#include "arena/scenario/powerline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "arena/core/error.hpp"
#include "arena/format/csv.hpp"
#include "arena/scenario/catenary.hpp"

namespace arena::scenario {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kLegRadius = 0.15;
constexpr double kBraceRadius = 0.05;
constexpr double kArmRadius = 0.08;
constexpr double kInsulatorRadius = 0.12;
constexpr double kTrunkRadius = 0.2;
constexpr double kMinConductorClearance = 6.0;  ///< m between a conductor and the ground below it


/// Rolling ground: two products of sines with random wavelengths (60-140 m) and phases; flat for amplitude 0.
struct Terrain {
  double amplitude = 0.0;
  double kx1 = 0, ky1 = 0, kx2 = 0, ky2 = 0, phase1 = 0, phase2 = 0, phase3 = 0;

  double height(double x, double y) const {
    if (amplitude == 0.0) return 0.0;
    return amplitude * (0.6 * std::sin(kx1 * x + phase1) * std::sin(ky1 * y + phase2) +
                        0.4 * std::sin(kx2 * x + ky2 * y + phase3));
  }
};

struct Member {
  Vec3 a, b;
  double radius;
};

/// A pylon in its own frame: x along the line, y across it (the cross-arms), z up from the ground at its centre.
struct PylonDesign {
  std::vector<Member> members;
  std::vector<Vec3> phase_attachments;  ///< bottoms of the insulator strings, phase order
  Vec3 peak = Vec3::Zero();             ///< ground wire attachment
  double reach = 0.0;                   ///< largest |y| of an arm tip
};

PylonDesign designPylon(double height, int circuits, double insulator) {
  PylonDesign d;
  const double base_half = 0.08 * height + 1.0;
  const double top_half = 0.02 * height + 0.9;
  struct Arm {
    double level;  // fraction of H
    double length; // fraction of H, beyond the body
    int sides;     // +1: +y only, 0: both
  };
  const std::vector<Arm> arms = circuits == 1
                                    ? std::vector<Arm>{{0.70, 0.16, 0}, {0.85, 0.12, 1}}
                                    : std::vector<Arm>{{0.62, 0.14, 0}, {0.76, 0.18, 0}, {0.90, 0.14, 0}};
  const double waist = arms.front().level * height;
  const double top_arm = arms.back().level * height;
  const double arm_depth = std::min(1.5, 0.5 * (height - top_arm));
  const double cage_top = top_arm + arm_depth;
  const auto halfWidth = [&](double z) {
    return z < waist ? base_half + (top_half - base_half) * std::max(z, 0.0) / waist : top_half;
  };
  // Corners in cyclic order, so that face f joins corners f and f + 1.
  const double sx[4] = {1, 1, -1, -1};
  const double sy[4] = {1, -1, -1, 1};
  const auto corner = [&](int c, double z) {
    const double w = halfWidth(z);
    return Vec3(sx[c] * w, sy[c] * w, z);
  };
  d.peak = Vec3(0, 0, height);
  for (int c = 0; c < 4; ++c) {
    d.members.push_back({corner(c, 0.0), corner(c, waist), kLegRadius});
    d.members.push_back({corner(c, waist), corner(c, cage_top), kLegRadius});
    d.members.push_back({corner(c, cage_top), d.peak, kLegRadius});
  }
  // X bracing and horizontal struts, panels about 3.5 m high below the waist and 2.5 m above.
  std::vector<double> levels;
  const int low_panels = std::max(2, static_cast<int>(std::round(waist / 3.5)));
  for (int i = 0; i <= low_panels; ++i) levels.push_back(waist * i / low_panels);
  const int high_panels = std::max(1, static_cast<int>(std::round((cage_top - waist) / 2.5)));
  for (int i = 1; i <= high_panels; ++i) levels.push_back(waist + (cage_top - waist) * i / high_panels);
  for (std::size_t i = 0; i + 1 < levels.size(); ++i) {
    for (int f = 0; f < 4; ++f) {
      const int g = (f + 1) % 4;
      d.members.push_back({corner(f, levels[i]), corner(g, levels[i + 1]), kBraceRadius});
      d.members.push_back({corner(g, levels[i]), corner(f, levels[i + 1]), kBraceRadius});
      d.members.push_back({corner(f, levels[i + 1]), corner(g, levels[i + 1]), kBraceRadius});
    }
  }
  // Cross-arms: two lower chords and two upper ties from the body to the tip; the insulator string below it.
  for (const Arm& arm : arms) {
    const double z = arm.level * height;
    const double length = top_half + arm.length * height + 0.5;
    for (const double side : {1.0, -1.0}) {
      if (arm.sides == 1 && side < 0) continue;
      const Vec3 tip(0, side * length, z);
      for (const double x : {top_half, -top_half}) {
        d.members.push_back({Vec3(x, side * top_half, z), tip, kArmRadius});
        d.members.push_back({Vec3(x, side * top_half, z + arm_depth), tip, kArmRadius});
      }
      const Vec3 bottom = tip - Vec3(0, 0, insulator);
      d.members.push_back({tip, bottom, kInsulatorRadius});
      d.phase_attachments.push_back(bottom);
      d.reach = std::max(d.reach, length);
    }
  }
  return d;
}

struct PylonPlacement {
  Vec3 origin;  ///< centre of the base, on the ground
  double yaw;   ///< rad, direction of the line at the pylon (bisector at an angle pylon)
  double height;
  PylonDesign design;

  Vec3 toWorld(const Vec3& local) const {
    const double c = std::cos(yaw);
    const double s = std::sin(yaw);
    return origin + Vec3(c * local.x() - s * local.y(), s * local.x() + c * local.y(), local.z());
  }
};

/// Horizontal distance from p to the polyline through the pylon origins.
double distanceToLine(const std::vector<PylonPlacement>& pylons, double x, double y) {
  const Eigen::Vector2d p(x, y);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < pylons.size(); ++i) {
    const Eigen::Vector2d a = pylons[i].origin.head<2>();
    const Eigen::Vector2d b = pylons[i + 1].origin.head<2>();
    const Eigen::Vector2d ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (p - (a + t * ab)).norm());
  }
  if (pylons.size() == 1) best = (p - pylons[0].origin.head<2>()).norm();
  return best;
}

std::string text(double v) { return formatNumber(v); }
std::string pointText(const Vec3& p) { return text(p.x()) + "," + text(p.y()) + "," + text(p.z()); }

}  // namespace

void PowerlineOptions::validate() const {
  common.validate();
  require(spans >= 1 && spans <= 8, "--spans", spans, "must be between 1 and 8 (a line needs at least one span)");
  require(std::isfinite(span_length) && span_length >= 20.0 && span_length <= 400.0, "--span-length", span_length,
          "must lie in [20, 400] m");
  require(std::isfinite(pylon_height) && pylon_height >= 12.0 && pylon_height <= 80.0, "--pylon-height",
          pylon_height, "must lie in [12, 80] m");
  require(circuits == 1 || circuits == 2, "--circuits", circuits, "must be 1 (three phases) or 2 (six phases)");
  require(std::isfinite(sag) && sag >= 0.0, "--sag", sag, "must be a number of metres >= 0 (a conductor hangs down)");
  require(trees >= 0 && trees <= 200, "--trees", trees, "must lie in [0, 200]");
  require(std::isfinite(terrain) && terrain >= 0.0 && terrain <= 10.0, "--terrain", terrain, "must lie in [0, 10] m");
  require(std::isfinite(turn_deg) && std::abs(turn_deg) <= 45.0, "--turn", turn_deg, "must lie in [-45, 45] degrees");
  require(std::isfinite(insulator_length) && insulator_length >= 0.5 && insulator_length <= 5.0,
          "--insulator-length", insulator_length, "must lie in [0.5, 5] m");
  require(std::isfinite(jitter) && jitter >= 0.0 && jitter <= 0.3, "--jitter", jitter, "must lie in [0, 0.3]");
  require(zone_grouping == "conductor" || zone_grouping == "span", "--zone-grouping", zone_grouping,
          "must be \"conductor\" or \"span\"");
  // The arms reach at most 0.02 H + 0.9 + 0.18 H + 0.5 from the axis; the corridor must hold them with room
  // for a start and a goal beside the line.
  const double reach = (0.2 * pylon_height + 1.4) * (1.0 + 0.5 * jitter);
  require(std::isfinite(corridor_width) && corridor_width >= 2.0 * (reach + 15.0) && corridor_width <= 400.0,
          "--corridor-width", corridor_width,
          "must lie in [" + describe(std::ceil(2.0 * (reach + 15.0))) + ", 400] m for pylons of this height");
}

namespace {

Terrain drawTerrain(double amplitude, Random& random) {
  Terrain terrain;
  terrain.amplitude = amplitude;
  terrain.kx1 = 2.0 * kPi / random.uniform(60.0, 140.0);
  terrain.ky1 = 2.0 * kPi / random.uniform(60.0, 140.0);
  terrain.kx2 = 2.0 * kPi / random.uniform(60.0, 140.0);
  terrain.ky2 = 2.0 * kPi / random.uniform(60.0, 140.0);
  terrain.phase1 = random.uniform(0.0, 2.0 * kPi);
  terrain.phase2 = random.uniform(0.0, 2.0 * kPi);
  terrain.phase3 = random.uniform(0.0, 2.0 * kPi);
  return terrain;
}

/// The line's jittered dimensions: a height per pylon, a length and a sag per span.
struct LineDimensions {
  std::vector<double> heights;
  std::vector<double> lengths;
  std::vector<double> sags;
};

LineDimensions drawLineDimensions(const PowerlineOptions& o, Random& random) {
  LineDimensions d;
  d.heights.resize(static_cast<std::size_t>(o.spans + 1));
  for (double& h : d.heights) h = roundTo(o.pylon_height * (1.0 + 0.5 * o.jitter * random.uniform(-1.0, 1.0)), 0.1);
  d.lengths.resize(static_cast<std::size_t>(o.spans));
  d.sags.resize(static_cast<std::size_t>(o.spans));
  for (int i = 0; i < o.spans; ++i) {
    d.lengths[static_cast<std::size_t>(i)] = roundTo(o.span_length * (1.0 + o.jitter * random.uniform(-1.0, 1.0)), 0.1);
    d.sags[static_cast<std::size_t>(i)] = o.sag * (1.0 + o.jitter * random.uniform(-1.0, 1.0));
  }
  return d;
}

/// Pylon positions and orientations: span i leaves pylon i in direction i * turn; a pylon faces the bisector of
/// its two spans.
std::vector<PylonPlacement> placePylons(const PowerlineOptions& o, const LineDimensions& d, const Terrain& terrain) {
  const int pylon_count = o.spans + 1;
  const double turn = o.turn_deg * kPi / 180.0;
  std::vector<PylonPlacement> pylons(static_cast<std::size_t>(pylon_count));
  Vec3 position = Vec3::Zero();
  for (int i = 0; i < pylon_count; ++i) {
    PylonPlacement& p = pylons[static_cast<std::size_t>(i)];
    p.origin = Vec3(roundTo(position.x(), 1e-3), roundTo(position.y(), 1e-3), 0.0);
    p.origin.z() = terrain.height(p.origin.x(), p.origin.y());
    const double in = (i == 0 ? 0 : i - 1) * turn;
    const double out = (i == pylon_count - 1 ? i - 1 : i) * turn;
    p.yaw = 0.5 * (in + out);
    p.height = d.heights[static_cast<std::size_t>(i)];
    p.design = designPylon(p.height, o.circuits, o.insulator_length);
    if (i < o.spans) {
      const double heading = i * turn;
      position += d.lengths[static_cast<std::size_t>(i)] * Vec3(std::cos(heading), std::sin(heading), 0.0);
    }
  }
  return pylons;
}

/// The pylons' extent, 15 m beyond the end pylons along x, half the corridor across, 10 m above the tallest.
Box3 corridorBounds(const PowerlineOptions& o, const std::vector<PylonPlacement>& pylons) {
  Box3 footprint{pylons.front().origin, pylons.front().origin};
  double top = 0.0;
  for (const PylonPlacement& p : pylons) {
    footprint.min = footprint.min.cwiseMin(p.origin);
    footprint.max = footprint.max.cwiseMax(p.origin);
    top = std::max(top, p.origin.z() + p.height);
  }
  const double half_corridor = 0.5 * o.corridor_width;
  Box3 bounds;
  bounds.min = Vec3(std::floor(footprint.min.x() - 15.0), std::floor(footprint.min.y() - half_corridor),
                    1.0 - std::ceil(o.terrain));
  bounds.max = Vec3(std::ceil(footprint.max.x() + 15.0), std::ceil(footprint.max.y() + half_corridor),
                    std::ceil(top + 10.0));
  return bounds;
}

/// Ground, 4 m beyond the bounds so that the distance field sees it all along their edges.
SceneObject groundObject(const Box3& bounds, const Terrain& terrain, double r) {
  SceneObject ground;
  ground.label = "ground";
  ground.kind = ObjectKind::ground;
  ground.voxels = VoxelSet(r);
  addGround(ground.voxels, bounds.min.x() - 4.0, bounds.max.x() + 4.0, bounds.min.y() - 4.0, bounds.max.y() + 4.0,
            [&](double x, double y) { return terrain.height(x, y); });
  return ground;
}

/// A pylon's members in the world; each leg reaches down into the ground under it.
SceneObject pylonObject(const PylonPlacement& p, int index, const Terrain& terrain, double r) {
  SceneObject pylon;
  pylon.label = "pylon-" + std::to_string(index + 1);
  pylon.kind = ObjectKind::pylon;
  pylon.voxels = VoxelSet(r);
  for (Member m : p.design.members) {
    for (Vec3* end : {&m.a, &m.b}) {
      if (end->z() == 0.0) {
        const Vec3 w = p.toWorld(*end);
        end->z() = terrain.height(w.x(), w.y()) - p.origin.z() - r;
      }
    }
    addCapsule(pylon.voxels, p.toWorld(m.a), p.toWorld(m.b), m.radius);
  }
  return pylon;
}

/// A conductor (or ground wire) hanging between a and b, kMinConductorClearance above the ground at least.
SceneObject wireObject(const std::string& label, ObjectKind kind, const Vec3& a, const Vec3& b, double wire_sag,
                       const PowerlineOptions& o, const Terrain& terrain) {
  const double r = o.common.resolution;
  const Catenary curve = Catenary::throughPoints(a, b, wire_sag, "--sag");
  SceneObject wire;
  wire.label = label;
  wire.kind = kind;
  wire.voxels = VoxelSet(r);
  wire.curve = curve.sample(0.25 * r);
  double lowest = std::numeric_limits<double>::infinity();
  for (const Vec3& q : wire.curve) lowest = std::min(lowest, q.z() - terrain.height(q.x(), q.y()));
  require(lowest >= kMinConductorClearance, "--sag", o.sag,
          label + " hangs " + text(roundTo(lowest, 0.01)) + " m above the ground (at least " +
              describe(kMinConductorClearance) + " m needed): lower --sag or raise --pylon-height");
  addPolyline(wire.voxels, wire.curve, 0.0);
  return wire;
}

/// Conductors (and the ground wire) span by span; per span, the indices of its wires in scene.objects.
std::vector<std::vector<std::size_t>> addWires(const PowerlineOptions& o, const std::vector<PylonPlacement>& pylons,
                                               const LineDimensions& d, const Terrain& terrain, Scene& scene) {
  const std::size_t phases = pylons.front().design.phase_attachments.size();
  std::vector<std::vector<std::size_t>> span_objects(static_cast<std::size_t>(o.spans));
  for (int s = 0; s < o.spans; ++s) {
    const PylonPlacement& from = pylons[static_cast<std::size_t>(s)];
    const PylonPlacement& to = pylons[static_cast<std::size_t>(s) + 1];
    const double sag = d.sags[static_cast<std::size_t>(s)];
    const auto add = [&](SceneObject wire) {
      span_objects[static_cast<std::size_t>(s)].push_back(scene.objects.size());
      scene.objects.push_back(std::move(wire));
    };
    for (std::size_t k = 0; k < phases; ++k) {
      add(wireObject("conductor-" + std::to_string(s + 1) + "-" + std::to_string(k + 1), ObjectKind::conductor,
                     from.toWorld(from.design.phase_attachments[k]), to.toWorld(to.design.phase_attachments[k]), sag, o,
                     terrain));
    }
    if (o.ground_wire) {
      add(wireObject("ground-wire-" + std::to_string(s + 1), ObjectKind::ground_wire, from.toWorld(from.design.peak),
                     to.toWorld(to.design.peak), 0.8 * sag, o, terrain));
    }
  }
  return span_objects;
}

/// Trees beside the cleared right-of-way: at least 6 m (plus the crown) beyond the arm tips (`reach`), apart from
/// each other, inside the bounds.
void addTrees(const PowerlineOptions& o, const std::vector<PylonPlacement>& pylons, double reach,
              const Terrain& terrain, Random& random, Scene& scene) {
  const double r = o.common.resolution;
  std::vector<Vec3> crowns;
  std::vector<double> crown_radii;
  for (int t = 0; t < o.trees; ++t) {
    bool placed = false;
    for (int attempt = 0; attempt < 500 && !placed; ++attempt) {
      const double x = random.uniform(scene.bounds.min.x() + 3.0, scene.bounds.max.x() - 3.0);
      const double y = random.uniform(scene.bounds.min.y() + 3.0, scene.bounds.max.y() - 3.0);
      const double height = random.uniform(6.0, 14.0);
      const double crown = std::min(random.uniform(1.5, 3.5), height / 3.0);
      if (distanceToLine(pylons, x, y) < reach + 6.0 + crown) continue;
      const double ground_z = terrain.height(x, y);
      const Vec3 centre(x, y, ground_z + height - crown);
      bool apart = true;
      for (std::size_t c = 0; c < crowns.size() && apart; ++c) {
        apart = (crowns[c] - centre).head<2>().norm() >= crown + crown_radii[c] + 2.0;
      }
      if (!apart) continue;
      SceneObject tree;
      tree.label = "tree-" + std::to_string(t + 1);
      tree.kind = ObjectKind::tree;
      tree.voxels = VoxelSet(r);
      addCapsule(tree.voxels, Vec3(x, y, ground_z - r), centre - Vec3(0, 0, 0.5 * crown), kTrunkRadius);
      addSphereSurface(tree.voxels, centre, crown);
      tree.solids.push_back(OrientedBox::fromYawPitchRoll(tree.label, centre, Vec3::Constant(crown), 0, 0, 0));
      crowns.push_back(centre);
      crown_radii.push_back(crown);
      scene.objects.push_back(std::move(tree));
      placed = true;
    }
    require(placed, "--trees", o.trees,
            "only " + std::to_string(t) + " trees fit beside the right-of-way of this corridor");
  }
}

/// Yaw and pitch (degrees, rounded to 1e-3) of the chord from a to b.
std::pair<double, double> chordAngles(const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double yaw = roundTo(std::atan2(d.y(), d.x()) * 180.0 / kPi, 1e-3);
  const double pitch = roundTo(-std::atan2(d.z(), d.head<2>().norm()) * 180.0 / kPi, 1e-3);
  return std::make_pair(yaw, pitch);
}

/// Non-insertion zones: one box per pylon in its frame; a box per conductor span (or per span) along its chord.
void addZones(const PowerlineOptions& o, const std::vector<PylonPlacement>& pylons,
              const std::vector<std::vector<std::size_t>>& span_objects, Scene& scene) {
  const double margin = o.common.zone_margin;
  for (std::size_t i = 0; i < pylons.size(); ++i) {
    SceneObject& pylon = scene.objects[static_cast<std::size_t>(scene.find("pylon-" + std::to_string(i + 1)))];
    const double yaw_deg = roundTo(pylons[i].yaw * 180.0 / kPi, 1e-3);
    scene.zones.push_back(enclosingZone(pylon.label, {&pylon}, yaw_deg, 0.0, margin, static_cast<int>(scene.zones.size())));
  }
  for (int s = 0; s < o.spans; ++s) {
    const std::vector<std::size_t>& members = span_objects[static_cast<std::size_t>(s)];
    if (o.zone_grouping == "conductor") {
      for (const std::size_t m : members) {
        SceneObject& wire = scene.objects[m];
        const auto [yaw, pitch] = chordAngles(wire.curve.front(), wire.curve.back());
        scene.zones.push_back(enclosingZone(wire.label, {&wire}, yaw, pitch, margin, static_cast<int>(scene.zones.size())));
      }
    } else {
      std::vector<SceneObject*> wires;
      Vec3 a = Vec3::Zero();
      Vec3 b = Vec3::Zero();
      for (const std::size_t m : members) {
        wires.push_back(&scene.objects[m]);
        a += scene.objects[m].curve.front();
        b += scene.objects[m].curve.back();
      }
      const auto [yaw, pitch] = chordAngles(a, b);
      scene.zones.push_back(enclosingZone("span-" + std::to_string(s + 1), wires, yaw, pitch, margin,
                                          static_cast<int>(scene.zones.size())));
    }
  }
}

/// Start at half the pylon height on one side, goal at nine tenths on the other, around pylon 2 (mid-span for a
/// single span): the straight line between them crosses the line at about 0.7 H, inside the conductor bundle
/// (its arms hang between 0.62 H and 0.90 H), next to the pylon.
std::pair<Vec3, Vec3> preferredStartAndGoal(const PowerlineOptions& o, const std::vector<PylonPlacement>& pylons,
                                            double reach, const Terrain& terrain) {
  const auto alongLine = [&](int span, double t, double side, double height_above_ground) {
    const Vec3 a = pylons[static_cast<std::size_t>(span)].origin;
    const Vec3 b = pylons[static_cast<std::size_t>(span) + 1].origin;
    const Vec3 dir = (b - a).normalized();
    const Vec3 normal(-dir.y(), dir.x(), 0.0);
    Vec3 p = a + t * (b - a) + side * (reach + 10.0) * normal;
    p.z() = terrain.height(p.x(), p.y()) + height_above_ground;
    return p;
  };
  const double low = 0.5 * o.pylon_height;
  const double high = 0.9 * o.pylon_height;
  if (o.spans >= 2) return {alongLine(0, 0.55, 1.0, low), alongLine(1, 0.45, -1.0, high)};
  return {alongLine(0, 0.25, 1.0, low), alongLine(0, 0.75, -1.0, high)};
}

std::string corridorDescription(const PowerlineOptions& o) {
  return "Procedural power-line corridor: " + std::to_string(o.spans) + " span(s), " + std::to_string(o.spans + 1) +
         " lattice pylons of about " + text(o.pylon_height) + " m, " + std::to_string(o.circuits * 3) +
         " conductors with " + text(o.sag) + " m of sag" + (o.ground_wire ? " and a ground wire" : "") +
         (o.trees > 0 ? ", " + std::to_string(o.trees) + " trees" : "") + (o.terrain > 0 ? ", rolling ground" : "") +
         (o.turn_deg != 0 ? ", a " + text(o.turn_deg) + " degree line angle" : "") +
         "; start and goal on opposite sides of the conductor bundle.";
}

/// The options that rebuild the scene, as `arena scenario powerline` takes them.
std::vector<std::string> corridorParameters(const PowerlineOptions& o) {
  std::vector<std::string> parameters = {"--seed " + std::to_string(o.common.seed),
                                         "--resolution " + text(o.common.resolution),
                                         "--spans " + std::to_string(o.spans),
                                         "--span-length " + text(o.span_length),
                                         "--pylon-height " + text(o.pylon_height),
                                         "--circuits " + std::to_string(o.circuits),
                                         "--sag " + text(o.sag),
                                         o.ground_wire ? "--ground-wire" : "--no-ground-wire",
                                         "--trees " + std::to_string(o.trees),
                                         "--terrain " + text(o.terrain),
                                         "--turn " + text(o.turn_deg),
                                         "--corridor-width " + text(o.corridor_width),
                                         "--insulator-length " + text(o.insulator_length),
                                         "--jitter " + text(o.jitter),
                                         "--zone-grouping " + o.zone_grouping,
                                         "--robot-radius " + text(o.common.robot_radius),
                                         "--clearance " + text(o.common.clearance),
                                         "--zone-margin " + text(o.common.zone_margin)};
  if (!o.common.name.empty()) parameters.push_back("--name " + shellWord(o.common.name));
  if (o.common.start) parameters.push_back("--start " + pointText(*o.common.start));
  if (o.common.goal) parameters.push_back("--goal " + pointText(*o.common.goal));
  return parameters;
}

}  // namespace

// Random draws in a fixed order: terrain, then per pylon, then per span, then trees.
Scene generatePowerline(const PowerlineOptions& o) {
  o.validate();
  const double r = o.common.resolution;
  Random random(o.common.seed);
  Scene scene;
  scene.resolution = r;
  scene.robot_radius = o.common.robot_radius;
  scene.seed = o.common.seed;
  scene.name = o.common.name.empty() ? "powerline-seed-" + std::to_string(o.common.seed) : o.common.name;

  const Terrain terrain = drawTerrain(o.terrain, random);
  const LineDimensions dimensions = drawLineDimensions(o, random);
  const std::vector<PylonPlacement> pylons = placePylons(o, dimensions, terrain);
  double reach = 0.0;
  for (const PylonPlacement& p : pylons) reach = std::max(reach, p.design.reach);
  scene.bounds = corridorBounds(o, pylons);

  scene.objects.push_back(groundObject(scene.bounds, terrain, r));
  for (std::size_t i = 0; i < pylons.size(); ++i)
    scene.objects.push_back(pylonObject(pylons[i], static_cast<int>(i), terrain, r));
  const std::vector<std::vector<std::size_t>> span_objects = addWires(o, pylons, dimensions, terrain, scene);
  addTrees(o, pylons, reach, terrain, random, scene);
  addZones(o, pylons, span_objects, scene);

  const auto [preferred_start, preferred_goal] = preferredStartAndGoal(o, pylons, reach, terrain);
  placeStartAndGoal(scene, o.common, preferred_start, preferred_goal);
  scene.description = corridorDescription(o);
  scene.parameters = corridorParameters(o);
  return scene;
}

}  // namespace arena::scenario
