#include "arena/scenario/scene_cloud.hpp"

#include <cmath>
#include <random>

namespace arena::scenario {

std::uint8_t lasClass(ObjectKind kind) {
  switch (kind) {
    case ObjectKind::ground: return 2;
    case ObjectKind::tree: return 5;
    case ObjectKind::building: return 6;
    case ObjectKind::conductor:
    case ObjectKind::ground_wire: return 14;
    case ObjectKind::pylon: return 15;
    default: return 1;
  }
}

void sampleScene(const Scene& scene, const ScanNoise& noise, const Vec3& offset,
                 const std::function<void(const pointcloud::Point&)>& visit) {
  std::mt19937_64 engine(noise.seed);
  // Box-Muller from the engine's raw bits: the same points on every platform.
  const auto uniform = [&] { return (static_cast<double>(engine() >> 11) + 0.5) * (1.0 / 9007199254740992.0); };
  const auto gauss = [&] { return std::sqrt(-2.0 * std::log(uniform())) * std::cos(2.0 * M_PI * uniform()); };
  const auto emit = [&](const Vec3& p, std::uint8_t cls) {
    pointcloud::Point q;
    q.x = p.x() + noise.sigma * gauss() + offset.x();
    q.y = p.y() + noise.sigma * gauss() + offset.y();
    q.z = p.z() + noise.sigma * gauss() + offset.z();
    q.classification = cls;
    q.return_number = 1;
    q.number_of_returns = 1;
    visit(q);
  };
  for (const SceneObject& object : scene.objects) {
    const std::uint8_t cls = lasClass(object.kind);
    if (!object.curve.empty()) {
      // Along the curve: kept runs and runs without returns, alternating, the runs without covering the
      // dropout fraction of the length on average.
      const double mean_drop = 0.5 * (noise.dropout_min + noise.dropout_max);
      const double mean_keep = noise.wire_dropout > 0 ? mean_drop * (1.0 - noise.wire_dropout) / noise.wire_dropout : 1e300;
      bool dropping = false;
      double run_left = mean_keep * (0.5 + uniform());
      double to_next = 0.0;
      for (std::size_t i = 0; i + 1 < object.curve.size(); ++i) {
        const Vec3 a = object.curve[i], b = object.curve[i + 1];
        const double length = (b - a).norm();
        double s = to_next;
        while (s < length) {
          const double advance = std::min(noise.wire_spacing, run_left);
          if (!dropping) emit(a + (b - a) * (s / length), cls);
          s += advance;
          run_left -= advance;
          if (run_left <= 1e-12) {
            dropping = !dropping && noise.wire_dropout > 0;
            run_left = dropping ? noise.dropout_min + (noise.dropout_max - noise.dropout_min) * uniform()
                                : mean_keep * (0.5 + uniform());
          }
        }
        to_next = s - length;
      }
      continue;
    }
    for (const Index3& v : object.voxels.sorted()) {
      const Vec3 c = object.voxels.center(v);
      for (int k = 0; k < noise.points_per_voxel; ++k) emit(c, cls);
    }
  }
}

}  // namespace arena::scenario
