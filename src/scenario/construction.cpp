#include "arena/scenario/construction.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "arena/core/error.hpp"
#include "arena/format/csv.hpp"

namespace arena::scenario {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kStorey = 3.5;           ///< m per storey
constexpr double kSlab = 0.3;             ///< m, floor slab thickness
constexpr double kColumnRadius = 0.25;
constexpr double kTubeRadius = 0.025;     ///< scaffold tubes
constexpr double kMastHalf = 1.0;         ///< crane mast: legs at +-1 m
constexpr double kChordRadius = 0.08;
constexpr double kLatticeRadius = 0.04;
constexpr double kBuildingGap = 7.0;      ///< m of corridor between building footprints
constexpr double kStackGap = 4.0;
constexpr double kFenceInset = 4.0;       ///< m between the fence and any footprint

std::string text(double v) { return formatNumber(v); }
std::string pointText(const Vec3& p) { return text(p.x()) + "," + text(p.y()) + "," + text(p.z()); }

/// An axis-aligned footprint [x0, x1] x [y0, y1] with the height of what stands on it.
struct Footprint {
  double x0, x1, y0, y1;
  double top;

  bool clearOf(const Footprint& o, double gap) const {
    return x1 + gap <= o.x0 || o.x1 + gap <= x0 || y1 + gap <= o.y0 || o.y1 + gap <= y0;
  }
};

OrientedBox axisBox(const std::string& label, const Vec3& lo, const Vec3& hi) {
  return OrientedBox::fromYawPitchRoll(label, 0.5 * (lo + hi), 0.5 * (hi - lo), 0, 0, 0);
}

SceneObject makeObject(const std::string& label, ObjectKind kind, double resolution) {
  SceneObject o;
  o.label = label;
  o.kind = kind;
  o.voxels = VoxelSet(resolution);
  return o;
}

/// A four-legged square lattice column (the crane's mast): legs at +-half around (cx, cy) from z0 to z1,
/// a horizontal frame and one diagonal per face every `panel` metres.
void addSquareLattice(VoxelSet& set, double cx, double cy, double half, double z0, double z1, double panel) {
  const double sx[4] = {1, 1, -1, -1};
  const double sy[4] = {1, -1, -1, 1};
  const auto corner = [&](int c, double z) { return Vec3(cx + sx[c] * half, cy + sy[c] * half, z); };
  for (int c = 0; c < 4; ++c) addCapsule(set, corner(c, z0), corner(c, z1), kChordRadius);
  const int panels = std::max(1, static_cast<int>(std::round((z1 - z0) / panel)));
  for (int p = 0; p < panels; ++p) {
    const double za = z0 + (z1 - z0) * p / panels;
    const double zb = z0 + (z1 - z0) * (p + 1) / panels;
    for (int f = 0; f < 4; ++f) {
      const int g = (f + 1) % 4;
      addCapsule(set, corner(f, zb), corner(g, zb), kLatticeRadius);
      // Alternating diagonals (a zig-zag up each face).
      if (p % 2 == 0) {
        addCapsule(set, corner(f, za), corner(g, zb), kLatticeRadius);
      } else {
        addCapsule(set, corner(g, za), corner(f, zb), kLatticeRadius);
      }
    }
  }
}

}  // namespace

void ConstructionOptions::validate() const {
  common.validate();
  require(std::isfinite(site_length) && site_length >= 40.0 && site_length <= 300.0, "--site-length", site_length,
          "must lie in [40, 300] m");
  require(std::isfinite(site_width) && site_width >= 30.0 && site_width <= 300.0, "--site-width", site_width,
          "must lie in [30, 300] m");
  require(buildings >= 0 && buildings <= 20, "--buildings", buildings, "must lie in [0, 20]");
  require(storeys >= 0 && storeys <= 12, "--storeys", storeys, "must lie in [0, 12] (0: no building under construction)");
  require(scaffolds >= 0 && scaffolds <= 4, "--scaffolds", scaffolds, "must lie in [0, 4] faces");
  require(scaffolds == 0 || storeys > 0, "--scaffolds", scaffolds,
          "needs a building under construction to stand against (--storeys > 0)");
  require(stacks >= 0 && stacks <= 30, "--stacks", stacks, "must lie in [0, 30]");
  if (crane) {
    require(std::isfinite(crane_height) && crane_height >= 15.0 && crane_height <= 80.0, "--crane-height",
            crane_height, "must lie in [15, 80] m");
    require(std::isfinite(jib_length) && jib_length >= 10.0 && jib_length <= 80.0, "--jib-length", jib_length,
            "must lie in [10, 80] m");
    require(std::isnan(jib_yaw_deg) || std::isfinite(jib_yaw_deg), "--jib-yaw", jib_yaw_deg, "must be finite");
    const double frame_top = storeys * kStorey + 1.0;
    require(frame_top <= crane_height - 4.0, "--storeys", storeys,
            "the building under construction (" + text(frame_top) + " m with its scaffolding) must stay 4 m under "
            "the crane's jib (--crane-height " + text(crane_height) + ")");
  }
}

namespace {

/// Where things may still stand: the interior kFenceInset inside the fence, the footprints placed so far (frame,
/// crane base, buildings, stacks) and the spots kept free for the start and the goal.
struct SiteLayout {
  double x0, x1, y0, y1;
  std::vector<Footprint> taken;
  std::vector<Footprint> kept;

  bool fits(const Footprint& f, double gap) const {
    if (f.x0 < x0 || f.x1 > x1 || f.y0 < y0 || f.y1 > y1) return false;
    for (const Footprint& t : taken) {
      if (!f.clearOf(t, gap)) return false;
    }
    for (const Footprint& k : kept) {
      if (!f.clearOf(k, 0.0)) return false;
    }
    return true;
  }
};

/// The building under construction: its centre (the site's centre without one) and the top of its frame.
struct FrameSite {
  double centre_x, centre_y;
  double top;
};

Scene emptySite(const ConstructionOptions& o) {
  Scene scene;
  scene.resolution = o.common.resolution;
  scene.robot_radius = o.common.robot_radius;
  scene.seed = o.common.seed;
  scene.name = o.common.name.empty() ? "construction-seed-" + std::to_string(o.common.seed) : o.common.name;
  SceneObject ground = makeObject("ground", ObjectKind::ground, scene.resolution);
  addGround(ground.voxels, -10.0, o.site_length + 10.0, -10.0, o.site_width + 10.0, [](double, double) { return 0.0; });
  scene.objects.push_back(std::move(ground));
  return scene;
}

/// The frame on [x0, x1] x [y0, y1] (fw x fd): columns on a grid of about 6 m from below the ground to `height`;
/// slabs on every storey but the open top one.
SceneObject frameObject(int storeys, double x0, double x1, double y0, double y1, double fw, double fd, double height,
                        double r) {
  SceneObject frame = makeObject("frame", ObjectKind::frame, r);
  const int cols_x = std::max(2, static_cast<int>(std::round(fw / 6.0)) + 1);
  const int cols_y = std::max(2, static_cast<int>(std::round(fd / 6.0)) + 1);
  for (int i = 0; i < cols_x; ++i)
    for (int j = 0; j < cols_y; ++j) {
      const double x = x0 + 0.4 + (fw - 0.8) * i / (cols_x - 1);
      const double y = y0 + 0.4 + (fd - 0.8) * j / (cols_y - 1);
      addCapsule(frame.voxels, Vec3(x, y, -r), Vec3(x, y, height), kColumnRadius);
    }
  for (int s = 1; s < storeys; ++s) {
    const double z = s * kStorey;
    addBoxSurface(frame.voxels, axisBox("slab", Vec3(x0, y0, z - kSlab), Vec3(x1, y1, z)));
  }
  frame.solids.push_back(axisBox(frame.label, Vec3(x0, y0, 0.0), Vec3(x1, y1, height)));
  return frame;
}

/// One face of scaffolding along [a0, a1] against the facade at `facade` (x or y = facade, outward `sign`), up to
/// `top`: two rows of standards 1.2 m apart, 0.3 m from the facade, every 2.4 m; ledgers and transoms every 2 m
/// of height; planks every other lift; a diagonal brace up the outer row every third bay.
void addScaffold(VoxelSet& voxels, bool along_x, double sign, double facade, double a0, double a1, double top,
                 double r) {
  const auto point = [&](double along, double out, double z) {
    const double across = facade + sign * out;
    return along_x ? Vec3(along, across, z) : Vec3(across, along, z);
  };
  const int bays = std::max(1, static_cast<int>(std::round((a1 - a0) / 2.4)));
  const int lifts = std::max(1, static_cast<int>(std::round(top / 2.0)));
  for (const double out : {0.3, 1.5}) {
    for (int b = 0; b <= bays; ++b) {
      const double a = a0 + (a1 - a0) * b / bays;
      addCapsule(voxels, point(a, out, -r), point(a, out, top), kTubeRadius);
    }
    for (int l = 1; l <= lifts; ++l) {
      const double z = top * l / lifts;
      addCapsule(voxels, point(a0, out, z), point(a1, out, z), kTubeRadius);
    }
  }
  for (int l = 1; l <= lifts; ++l) {
    const double z = top * l / lifts;
    for (int b = 0; b <= bays; ++b) {
      const double a = a0 + (a1 - a0) * b / bays;
      addCapsule(voxels, point(a, 0.3, z), point(a, 1.5, z), kTubeRadius);
    }
    if (l % 2 == 0) {
      const Vec3 p0 = point(a0, 0.3, z), p1 = point(a1, 1.5, z + 0.05);
      addBoxSurface(voxels, axisBox("plank", p0.cwiseMin(p1), p0.cwiseMax(p1)));
    }
  }
  for (int b = 0; b + 1 <= bays; b += 3) {
    const double a = a0 + (a1 - a0) * b / bays;
    const double an = a0 + (a1 - a0) * (b + 1) / bays;
    for (int l = 0; l < lifts; ++l) {
      const double za = top * l / lifts, zb = top * (l + 1) / lifts;
      addCapsule(voxels, point(l % 2 ? an : a, 1.5, za), point(l % 2 ? a : an, 1.5, zb), kTubeRadius);
    }
  }
}

/// The building under construction near the centre, with scaffolding on the first `scaffolds` faces of a seeded
/// order; its footprint, widened by the scaffolding, is the first one taken.
FrameSite addBuildingUnderConstruction(const ConstructionOptions& o, Random& random, Scene& scene, SiteLayout& layout) {
  const double r = o.common.resolution;
  const double L = o.site_length;
  const double W = o.site_width;
  if (o.storeys == 0) return {0.5 * L, 0.5 * W, 0.0};
  const double fw = roundTo(std::min(random.uniform(18.0, 26.0), 0.4 * L), 0.1);
  const double fd = roundTo(std::min(random.uniform(12.0, 16.0), 0.35 * W), 0.1);
  const double centre_x = roundTo(0.5 * L + random.uniform(-0.08, 0.08) * L, 0.1);
  const double centre_y = roundTo(0.5 * W + random.uniform(-0.08, 0.08) * W, 0.1);
  const double x0 = centre_x - 0.5 * fw, x1 = centre_x + 0.5 * fw;
  const double y0 = centre_y - 0.5 * fd, y1 = centre_y + 0.5 * fd;
  const double height = o.storeys * kStorey;
  const double frame_top = height + 1.0;
  scene.objects.push_back(frameObject(o.storeys, x0, x1, y0, y1, fw, fd, height, r));

  std::array<int, 4> faces = {0, 1, 2, 3};  // -y, +y, -x, +x
  for (int i = 3; i > 0; --i) std::swap(faces[static_cast<std::size_t>(i)], faces[static_cast<std::size_t>(random.integer(0, i))]);
  double sx0 = x0, sx1 = x1, sy0 = y0, sy1 = y1;
  for (int f = 0; f < o.scaffolds; ++f) {
    const int face = faces[static_cast<std::size_t>(f)];
    SceneObject scaffold = makeObject("scaffold-" + std::to_string(f + 1), ObjectKind::scaffold, r);
    const bool along_x = face < 2;
    const double sign = (face % 2 == 0) ? -1.0 : 1.0;
    const double facade = along_x ? (sign < 0 ? y0 : y1) : (sign < 0 ? x0 : x1);
    const double a0 = (along_x ? x0 : y0) - 1.0;
    const double a1 = (along_x ? x1 : y1) + 1.0;
    addScaffold(scaffold.voxels, along_x, sign, facade, a0, a1, height + 1.0, r);
    // The scaffold widens the taken footprint of the building.
    if (along_x) {
      (sign < 0 ? sy0 : sy1) = facade + sign * 1.6;
      sx0 = std::min(sx0, a0);
      sx1 = std::max(sx1, a1);
    } else {
      (sign < 0 ? sx0 : sx1) = facade + sign * 1.6;
      sy0 = std::min(sy0, a0);
      sy1 = std::max(sy1, a1);
    }
    scene.objects.push_back(std::move(scaffold));
  }
  layout.taken.push_back({sx0, sx1, sy0, sy1, frame_top});
  return {centre_x, centre_y, frame_top};
}

/// Spots kept free for the start and the goal: on a line through the site's centre structure, at its two ends.
std::pair<Vec3, Vec3> preferredStartAndGoal(const ConstructionOptions& o, Random& random, const FrameSite& frame) {
  const double L = o.site_length;
  const double W = o.site_width;
  const double start_y = roundTo(std::clamp(frame.centre_y + random.uniform(-0.15, 0.15) * W, 6.0, W - 6.0), 0.1);
  const double goal_y = roundTo(std::clamp(2.0 * frame.centre_y - start_y, 6.0, W - 6.0), 0.1);
  return {Vec3(roundTo(0.08 * L, 0.1), start_y, 3.0),
          Vec3(roundTo(0.92 * L, 0.1), goal_y, roundTo(std::clamp(0.6 * std::max(frame.top, 10.0), 6.0, 14.0), 0.1))};
}

Footprint keptSpot(const Vec3& p) { return {p.x() - 5, p.x() + 5, p.y() - 5, p.y() + 5, 0}; }

/// Where the crane stands and where its jib points.
struct CraneBase {
  double mast_x, mast_y;
  double jib_yaw;  ///< rad
};

/// The mast's base beside the building under construction (200 attempts), else anywhere on the site.
CraneBase placeCraneBase(const ConstructionOptions& o, Random& random, SiteLayout& layout) {
  double mast_x = 0.0, mast_y = 0.0;
  bool placed = false;
  for (int attempt = 0; attempt < 400 && !placed; ++attempt) {
    if (o.storeys > 0 && attempt < 200) {
      const Footprint& f = layout.taken.front();
      const double side = random.uniform(0.0, 1.0) < 0.5 ? -1.0 : 1.0;
      mast_x = roundTo(random.uniform(f.x0 + 2.0, f.x1 - 2.0), 0.1);
      mast_y = roundTo(side < 0 ? f.y0 - 5.5 : f.y1 + 5.5, 0.1);
    } else {
      mast_x = roundTo(random.uniform(layout.x0 + 3.0, layout.x1 - 3.0), 0.1);
      mast_y = roundTo(random.uniform(layout.y0 + 3.0, layout.y1 - 3.0), 0.1);
    }
    const Footprint base{mast_x - 2.5, mast_x + 2.5, mast_y - 2.5, mast_y + 2.5, o.crane_height};
    if (layout.fits(base, 2.0)) {
      layout.taken.push_back(base);
      placed = true;
    }
  }
  require(placed, "--crane", "true", "no room for the crane's base on this site (enlarge --site-length/--site-width)");
  const double yaw_deg = std::isnan(o.jib_yaw_deg) ? roundTo(random.uniform(0.0, 360.0), 1.0) : o.jib_yaw_deg;
  return {mast_x, mast_y, yaw_deg * kPi / 180.0};
}

/// Closed buildings by rejection sampling, kBuildingGap apart; some with a rooftop unit.
void addClosedBuildings(const ConstructionOptions& o, Random& random, Scene& scene, SiteLayout& layout) {
  const double max_building = o.crane ? o.crane_height - 6.0 : 30.0;
  for (int b = 0; b < o.buildings; ++b) {
    bool placed = false;
    for (int attempt = 0; attempt < 1000 && !placed; ++attempt) {
      // Footprints shrink as attempts fail, so that a crowded site still takes small buildings.
      const double shrink = 1.0 - 0.6 * attempt / 1000.0;
      const double w = roundTo(random.uniform(8.0, 8.0 + 12.0 * shrink), 0.1);
      const double d = roundTo(random.uniform(6.0, 6.0 + 10.0 * shrink), 0.1);
      const double h = roundTo(random.uniform(6.0, std::min(22.0, max_building)), 0.1);
      const double x = roundTo(random.uniform(layout.x0 + 0.5 * w, layout.x1 - 0.5 * w), 0.1);
      const double y = roundTo(random.uniform(layout.y0 + 0.5 * d, layout.y1 - 0.5 * d), 0.1);
      const bool rooftop = random.uniform(0.0, 1.0) < 0.5;
      const Footprint f{x - 0.5 * w, x + 0.5 * w, y - 0.5 * d, y + 0.5 * d, h + (rooftop ? 1.5 : 0.0)};
      if (!layout.fits(f, kBuildingGap)) continue;
      SceneObject building = makeObject("building-" + std::to_string(b + 1), ObjectKind::building, o.common.resolution);
      const OrientedBox body = axisBox(building.label, Vec3(f.x0, f.y0, 0.0), Vec3(f.x1, f.y1, h));
      addBoxSurface(building.voxels, body);
      building.solids.push_back(body);
      if (rooftop) {  // a rooftop unit
        const OrientedBox unit = axisBox(building.label + "-rooftop", Vec3(x - 1.0, y - 1.0, h), Vec3(x + 1.0, y + 1.5, h + 1.5));
        addBoxSurface(building.voxels, unit);
        building.solids.push_back(unit);
      }
      layout.taken.push_back(f);
      scene.objects.push_back(std::move(building));
      placed = true;
    }
    require(placed, "--buildings", o.buildings,
            "only " + std::to_string(b) + " buildings fit on a " + text(o.site_length) + " x " + text(o.site_width) +
                " m site with 7 m corridors between them");
  }
}

/// Stacks of materials by rejection sampling, kStackGap apart: containers (1-3 high) or pallet blocks.
void addMaterialStacks(const ConstructionOptions& o, Random& random, Scene& scene, SiteLayout& layout) {
  for (int s = 0; s < o.stacks; ++s) {
    bool placed = false;
    for (int attempt = 0; attempt < 1000 && !placed; ++attempt) {
      const bool containers = random.uniform(0.0, 1.0) < 0.5;
      const bool rotated = random.uniform(0.0, 1.0) < 0.5;
      const int a = containers ? random.integer(1, 2) : random.integer(2, 4);  // side by side
      const int c = containers ? 1 : random.integer(2, 3);                     // rows
      const int layers = containers ? random.integer(1, 3) : random.integer(1, 2);
      const double ux = containers ? 6.06 : 1.2, uy = containers ? 2.44 : 1.0, uz = containers ? 2.59 : 1.2;
      const double gap = containers ? 0.1 : 0.15;
      const double ex = c * ux + (c - 1) * gap;  // c units along x, a along y (swapped when rotated)
      const double ey = a * uy + (a - 1) * gap;
      const double sx = rotated ? ey : ex;
      const double sy = rotated ? ex : ey;
      const double x = roundTo(random.uniform(layout.x0 + 0.5 * sx, layout.x1 - 0.5 * sx), 0.1);
      const double y = roundTo(random.uniform(layout.y0 + 0.5 * sy, layout.y1 - 0.5 * sy), 0.1);
      const Footprint f{x - 0.5 * sx, x + 0.5 * sx, y - 0.5 * sy, y + 0.5 * sy, layers * uz};
      if (!layout.fits(f, kStackGap)) continue;
      SceneObject stack = makeObject("stack-" + std::to_string(s + 1), ObjectKind::material, o.common.resolution);
      for (int i = 0; i < c; ++i)
        for (int j = 0; j < a; ++j)
          for (int k = 0; k < layers; ++k) {
            double bx = f.x0 + i * (ux + gap), by = f.y0 + j * (uy + gap);
            double wx = ux, wy = uy;
            if (rotated) {
              bx = f.x0 + j * (uy + gap);
              by = f.y0 + i * (ux + gap);
              std::swap(wx, wy);
            }
            addBoxSurface(stack.voxels, axisBox("unit", Vec3(bx, by, k * uz), Vec3(bx + wx, by + wy, (k + 1) * uz)));
          }
      stack.solids.push_back(axisBox(stack.label, Vec3(f.x0, f.y0, 0.0), Vec3(f.x1, f.y1, f.top)));
      layout.taken.push_back(f);
      scene.objects.push_back(std::move(stack));
      placed = true;
    }
    require(placed, "--stacks", o.stacks, "only " + std::to_string(s) + " stacks of materials fit on the site");
  }
}

/// The crane's own frame: along the jib (u), across it (v), up from the ground at the mast's axis.
struct CraneFrame {
  CraneBase base;
  double H;   ///< height of the jib
  double Lj;  ///< jib length
  double Lc;  ///< counter-jib length
  Vec3 u, v, axis;

  CraneFrame(const CraneBase& b, double height, double jib_length)
      : base(b),
        H(height),
        Lj(jib_length),
        Lc(roundTo(0.3 * jib_length + 3.0, 0.1)),
        u(std::cos(b.jib_yaw), std::sin(b.jib_yaw), 0.0),
        v(-std::sin(b.jib_yaw), std::cos(b.jib_yaw), 0.0),
        axis(b.mast_x, b.mast_y, 0.0) {}

  Vec3 at(double along, double across, double z) const { return Vec3(axis + along * u + across * v + Vec3(0, 0, z)); }
};

/// Concrete base and lattice mast up to the jib.
SceneObject craneMast(const CraneFrame& c, double r) {
  SceneObject mast = makeObject("crane-mast", ObjectKind::crane, r);
  const double mast_x = c.base.mast_x, mast_y = c.base.mast_y;
  const OrientedBox base = axisBox("crane-base", Vec3(mast_x - 2.0, mast_y - 2.0, 0.0), Vec3(mast_x + 2.0, mast_y + 2.0, 1.5));
  addBoxSurface(mast.voxels, base);
  mast.solids.push_back(base);
  addSquareLattice(mast.voxels, mast_x, mast_y, kMastHalf, 1.5, c.H, 2.5);
  return mast;
}

/// Jib, counter-jib with its counterweight, tower head, pendants and cab. The tower head's apex is the crane's
/// highest point (`top`).
SceneObject craneJib(const CraneFrame& c, double r, double& top) {
  const double H = c.H, Lj = c.Lj, Lc = c.Lc;
  SceneObject jib = makeObject("crane-jib", ObjectKind::crane, r);
  // Jib: two bottom chords 1.6 m apart and a top chord 1.6 m above, webs every 2 m.
  const double jib_panel = 2.0;
  const int jib_panels = std::max(2, static_cast<int>(std::round((Lj + 1.0) / jib_panel)));
  for (const double side : {-0.8, 0.8}) addCapsule(jib.voxels, c.at(-1.0, side, H), c.at(Lj, side, H), kChordRadius);
  addCapsule(jib.voxels, c.at(0.0, 0.0, H + 1.6), c.at(Lj - 1.0, 0.0, H + 1.6), kChordRadius);
  for (int p = 0; p <= jib_panels; ++p) {
    const double s = -1.0 + (Lj + 1.0) * p / jib_panels;
    addCapsule(jib.voxels, c.at(s, -0.8, H), c.at(s, 0.8, H), kLatticeRadius);
    const double top_s = std::clamp(s + 0.5 * jib_panel, 0.0, Lj - 1.0);
    if (p < jib_panels) {
      addCapsule(jib.voxels, c.at(s, -0.8, H), c.at(top_s, 0.0, H + 1.6), kLatticeRadius);
      addCapsule(jib.voxels, c.at(s, 0.8, H), c.at(top_s, 0.0, H + 1.6), kLatticeRadius);
    }
  }
  for (const double side : {-1.0, 1.0}) addCapsule(jib.voxels, c.at(0.0, side, H), c.at(-Lc, side, H), kChordRadius);
  for (double s = 0.0; s <= Lc + 1e-9; s += 2.0) addCapsule(jib.voxels, c.at(-s, -1.0, H), c.at(-s, 1.0, H), kLatticeRadius);
  const Vec3 weight_centre = c.at(-Lc + 1.5, 0.0, H - 0.5);
  const OrientedBox weight = OrientedBox::fromYawPitchRoll("counterweight", weight_centre, Vec3(1.25, 1.2, 1.5), c.base.jib_yaw, 0, 0);
  addBoxSurface(jib.voxels, weight);
  const double mast_x = c.base.mast_x, mast_y = c.base.mast_y;
  const Vec3 apex(mast_x, mast_y, H + 7.0);
  for (const double a : {-kMastHalf, kMastHalf})
    for (const double b : {-kMastHalf, kMastHalf}) addCapsule(jib.voxels, Vec3(mast_x + a, mast_y + b, H), apex, kChordRadius);
  addCapsule(jib.voxels, apex, c.at(0.65 * Lj, 0.0, H + 1.6), 0.0);
  addCapsule(jib.voxels, apex, c.at(-Lc, 0.0, H), 0.0);
  const OrientedBox cab = OrientedBox::fromYawPitchRoll("cab", c.at(0.5, 2.1, H - 1.3), Vec3(1.0, 1.0, 1.1), c.base.jib_yaw, 0, 0);
  addBoxSurface(jib.voxels, cab);
  top = apex.z();
  return jib;
}

/// Hoist line from the trolley to the hook, two slings, the load; the hook 4 m above whatever stands below.
SceneObject craneHoist(const CraneFrame& c, Random& random, const std::vector<Footprint>& taken, double r) {
  const double H = c.H;
  SceneObject hoist = makeObject("crane-hoist", ObjectKind::hoist_line, r);
  const double trolley = roundTo(random.uniform(0.35, 0.8) * c.Lj, 0.1);
  const Vec3 trolley_point = c.at(trolley, 0.0, H - 0.3);
  double below = 0.0;
  for (const Footprint& f : taken) {
    if (f.x0 - 3.0 <= trolley_point.x() && trolley_point.x() <= f.x1 + 3.0 && f.y0 - 3.0 <= trolley_point.y() &&
        trolley_point.y() <= f.y1 + 3.0) {
      below = std::max(below, f.top);
    }
  }
  const double hook_z = roundTo(std::max(random.uniform(8.0, std::max(9.0, 0.45 * H)), below + 6.0), 0.1);
  require(hook_z < H - 3.0, "--crane-height", H, "leaves no room for the hoist line above what stands under the jib");
  const Vec3 hook = Vec3(trolley_point.x(), trolley_point.y(), hook_z);
  addCapsule(hoist.voxels, trolley_point, hook, 0.0);
  const Vec3 load_centre = hook - Vec3(0, 0, 2.0);
  const OrientedBox load = OrientedBox::fromYawPitchRoll("load", load_centre, Vec3(1.5, 0.6, 0.5), c.base.jib_yaw, 0, 0);
  for (const double s : {-1.2, 1.2}) addCapsule(hoist.voxels, hook, load_centre + s * c.u + Vec3(0, 0, 0.5), 0.0);
  addBoxSurface(hoist.voxels, load);
  hoist.curve = {trolley_point, hook};
  return hoist;
}

/// The crane's structure, once what stands under its hook is known, and its three non-insertion zones (mast, jib,
/// hoist). Returns the crane's highest point.
double addCrane(const ConstructionOptions& o, const CraneBase& base, Random& random, const SiteLayout& layout,
                Scene& scene) {
  const double r = o.common.resolution;
  const CraneFrame frame(base, o.crane_height, o.jib_length);
  SceneObject mast = craneMast(frame, r);
  double top = 0.0;
  SceneObject jib = craneJib(frame, r, top);
  SceneObject hoist = craneHoist(frame, random, layout.taken, r);

  const std::size_t first = scene.objects.size();
  scene.objects.push_back(std::move(mast));
  scene.objects.push_back(std::move(jib));
  scene.objects.push_back(std::move(hoist));
  const double yaw_deg = roundTo(base.jib_yaw * 180.0 / kPi, 1e-3);
  const double margin = o.common.zone_margin;
  scene.zones.push_back(enclosingZone("crane-mast", {&scene.objects[first]}, 0.0, 0.0, margin, 0));
  scene.zones.push_back(enclosingZone("crane-jib", {&scene.objects[first + 1]}, yaw_deg, 0.0, margin, 1));
  scene.zones.push_back(enclosingZone("crane-hoist", {&scene.objects[first + 2]}, yaw_deg, 0.0, margin, 2));
  return top;
}

/// Perimeter fence, 2 m high, posts every 3 m, with an 8 m gate in the middle of the y = 0 side.
SceneObject perimeterFence(double L, double W, double r) {
  SceneObject fence = makeObject("fence", ObjectKind::fence, r);
  const std::array<Vec3, 5> corners = {Vec3(0, 0, 0), Vec3(L, 0, 0), Vec3(L, W, 0), Vec3(0, W, 0), Vec3(0, 0, 0)};
  for (std::size_t side = 0; side < 4; ++side) {
    const Vec3 a = corners[side];
    const Vec3 b = corners[side + 1];
    const double length = (b - a).norm();
    const Vec3 dir = (b - a) / length;
    const int posts = std::max(1, static_cast<int>(std::ceil(length / 3.0)));
    for (int p = 0; p < posts; ++p) {
      const double s0 = length * p / posts;
      const double s1 = length * (p + 1) / posts;
      const double mid = 0.5 * (s0 + s1);
      if (side == 0 && std::abs(mid - 0.5 * L) < 4.0) continue;  // the gate
      addCapsule(fence.voxels, a + s0 * dir - Vec3(0, 0, r), a + s0 * dir + Vec3(0, 0, 2.0), 0.04);
      addCapsule(fence.voxels, a + s1 * dir - Vec3(0, 0, r), a + s1 * dir + Vec3(0, 0, 2.0), 0.04);
      const Vec3 p0 = a + s0 * dir + Vec3(0, 0, 0.1);
      const Vec3 p1 = a + s1 * dir + Vec3(0, 0, 1.95);
      addBoxSurface(fence.voxels, OrientedBox::fromYawPitchRoll("panel", 0.5 * (p0 + p1),
                                                                Vec3(0.5 * (s1 - s0), 0.025, 0.5 * (p1.z() - p0.z())),
                                                                std::atan2(dir.y(), dir.x()), 0, 0));
    }
  }
  return fence;
}

std::string siteDescription(const ConstructionOptions& o) {
  return "Procedural construction site of " + text(o.site_length) + " x " + text(o.site_width) + " m: " +
         (o.storeys > 0 ? "a " + std::to_string(o.storeys) + "-storey building under construction" +
                              (o.scaffolds > 0 ? " with scaffolding" : "") + ", "
                        : "") +
         (o.crane ? "a " + text(o.crane_height) + " m tower crane, " : "") + std::to_string(o.buildings) +
         " buildings, " + std::to_string(o.stacks) + " stacks of materials" + (o.fence ? ", a fence" : "") +
         "; start and goal at the two ends of the site.";
}

/// The options that rebuild the scene, as `arena scenario construction` takes them.
std::vector<std::string> siteParameters(const ConstructionOptions& o) {
  std::vector<std::string> parameters = {"--seed " + std::to_string(o.common.seed),
                                         "--resolution " + text(o.common.resolution),
                                         "--site-length " + text(o.site_length),
                                         "--site-width " + text(o.site_width),
                                         "--buildings " + std::to_string(o.buildings),
                                         "--storeys " + std::to_string(o.storeys),
                                         "--scaffolds " + std::to_string(o.scaffolds),
                                         o.crane ? "--crane" : "--no-crane",
                                         "--crane-height " + text(o.crane_height),
                                         "--jib-length " + text(o.jib_length),
                                         o.fence ? "--fence" : "--no-fence",
                                         "--stacks " + std::to_string(o.stacks),
                                         "--robot-radius " + text(o.common.robot_radius),
                                         "--clearance " + text(o.common.clearance),
                                         "--zone-margin " + text(o.common.zone_margin)};
  if (!std::isnan(o.jib_yaw_deg)) parameters.push_back("--jib-yaw " + text(o.jib_yaw_deg));
  if (!o.common.name.empty()) parameters.push_back("--name " + shellWord(o.common.name));
  if (o.common.start) parameters.push_back("--start " + pointText(*o.common.start));
  if (o.common.goal) parameters.push_back("--goal " + pointText(*o.common.goal));
  return parameters;
}

}  // namespace

// The random draws come in a fixed order (the frame, the start's side, the crane's base, the buildings, the
// stacks, the hook): every step below draws in turn from the one generator.
Scene generateConstruction(const ConstructionOptions& o) {
  o.validate();
  Random random(o.common.seed);
  Scene scene = emptySite(o);
  SiteLayout layout{kFenceInset, o.site_length - kFenceInset, kFenceInset, o.site_width - kFenceInset, {}, {}};

  const FrameSite frame = addBuildingUnderConstruction(o, random, scene, layout);
  const auto [preferred_start, preferred_goal] = preferredStartAndGoal(o, random, frame);
  layout.kept = {keptSpot(preferred_start), keptSpot(preferred_goal)};

  const CraneBase crane_base = o.crane ? placeCraneBase(o, random, layout) : CraneBase{0.0, 0.0, 0.0};
  addClosedBuildings(o, random, scene, layout);
  addMaterialStacks(o, random, scene, layout);
  const double crane_top = o.crane ? addCrane(o, crane_base, random, layout, scene) : 0.0;
  if (o.fence) scene.objects.push_back(perimeterFence(o.site_length, o.site_width, o.common.resolution));

  double top = std::max({crane_top, frame.top, 10.0});
  for (const Footprint& f : layout.taken) top = std::max(top, f.top);
  scene.bounds.min = Vec3(-5.0, -5.0, 1.0);
  scene.bounds.max = Vec3(o.site_length + 5.0, o.site_width + 5.0, std::ceil(top + 10.0));
  placeStartAndGoal(scene, o.common, preferred_start, preferred_goal);
  scene.description = siteDescription(o);
  scene.parameters = siteParameters(o);
  return scene;
}

}  // namespace arena::scenario
