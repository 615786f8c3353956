// Non-insertion zones: exact signed distances to oriented boxes in closed-form cases, and validation.
#include <gtest/gtest.h>

#include <cmath>

#include "arena/core/error.hpp"
#include "arena/environment/oriented_box.hpp"

namespace arena {
namespace {

constexpr double kPi = 3.14159265358979323846;

OrientedBox axisAligned() {
  OrientedBox box;
  box.label = "pylon";
  box.center = Vec3(1, 2, 3);
  box.half_extents = Vec3(1, 2, 3);
  return box;
}

TEST(OrientedBox, AxisAlignedClosedForms) {
  const OrientedBox box = axisAligned();
  const Vec3 c = box.center;
  EXPECT_DOUBLE_EQ(box.signedDistance(c + Vec3(2, 0, 0)), 1.0);               // beyond the +x face
  EXPECT_DOUBLE_EQ(box.signedDistance(c + Vec3(0, -2.5, 1)), 0.5);            // beyond the -y face
  EXPECT_DOUBLE_EQ(box.signedDistance(c + Vec3(2, 3, 0)), std::sqrt(2.0));    // off the edge (x, y)
  EXPECT_DOUBLE_EQ(box.signedDistance(c + Vec3(-2, 3, -4)), std::sqrt(3.0));  // off a corner
  EXPECT_DOUBLE_EQ(box.signedDistance(c + Vec3(1, 0.5, -1)), 0.0);            // on the surface
  EXPECT_DOUBLE_EQ(box.signedDistance(c), -1.0);                              // centre: depth = smallest extent
  EXPECT_NEAR(box.signedDistance(c + Vec3(0.8, 0, 0)), -0.2, 1e-12);          // near the +x face, inside
  EXPECT_NEAR(box.signedDistance(c + Vec3(0, 0, -2.9)), -0.1, 1e-12);         // near the -z face, inside
}

TEST(OrientedBox, RotatedBoxes) {
  // Yaw 90 degrees: the long local x axis (half extent 3) points along world y.
  const OrientedBox yawed = OrientedBox::fromYawPitchRoll("cable", Vec3(0, 0, 0), Vec3(3, 1, 1), kPi / 2, 0, 0);
  EXPECT_NEAR(yawed.signedDistance(Vec3(0, 4, 0)), 1.0, 1e-12);
  EXPECT_NEAR(yawed.signedDistance(Vec3(2, 0, 0)), 1.0, 1e-12);
  EXPECT_NEAR(yawed.signedDistance(Vec3(4, 0, 0)), 3.0, 1e-12);
  EXPECT_NEAR(yawed.signedDistance(Vec3(0, 2.5, 0)), -0.5, 1e-12);
  // Unit cube turned 45 degrees about z: the point (2, 0, 0) is (sqrt2, -sqrt2, 0) in the box frame, so
  // q = (sqrt2 - 1, sqrt2 - 1, -1) and the distance is sqrt2 (sqrt2 - 1) = 2 - sqrt2.
  const OrientedBox diamond = OrientedBox::fromYawPitchRoll("d", Vec3(0, 0, 0), Vec3(1, 1, 1), kPi / 4, 0, 0);
  EXPECT_NEAR(diamond.signedDistance(Vec3(2, 0, 0)), 2.0 - std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(diamond.signedDistance(Vec3(std::sqrt(2.0), 0, 0)), 0.0, 1e-12);  // the vertical edge
  // R = Rz(yaw) Ry(pitch) Rx(roll): yaw 90 then pitch 90 sends the local x axis to world -z.
  const OrientedBox tilted = OrientedBox::fromYawPitchRoll("t", Vec3(0, 0, 0), Vec3(2, 1, 1), kPi / 2, kPi / 2, 0);
  EXPECT_TRUE(tilted.rotation.col(0).isApprox(Vec3(0, 0, -1), 1e-12));
  EXPECT_NEAR(tilted.signedDistance(Vec3(0, 0, -5)), 3.0, 1e-12);
  EXPECT_NEAR(tilted.signedDistance(Vec3(0, 0, 5)), 3.0, 1e-12);
  EXPECT_NEAR(tilted.signedDistance(Vec3(3, 0, 0)), 2.0, 1e-12);
  // Roll 90 degrees about x: the local y axis (extent 1) goes to world z, z (extent 4) to world -y.
  const OrientedBox rolled = OrientedBox::fromYawPitchRoll("r", Vec3(1, 1, 1), Vec3(1, 1, 4), 0, 0, kPi / 2);
  EXPECT_NEAR(rolled.signedDistance(Vec3(1, 1, 3)), 1.0, 1e-12);
  EXPECT_NEAR(rolled.signedDistance(Vec3(1, 6, 1)), 1.0, 1e-12);
}

TEST(OrientedBox, BoundsHoldTheCornersAndTouchThem) {
  // Unit cube turned 45 degrees about z: its world box is sqrt2 wide in x and y, 1 in z.
  const OrientedBox diamond = OrientedBox::fromYawPitchRoll("d", Vec3(1, 2, 3), Vec3(1, 1, 1), kPi / 4, 0, 0);
  const Box3 b = diamond.bounds();
  EXPECT_TRUE(b.min.isApprox(Vec3(1 - std::sqrt(2.0), 2 - std::sqrt(2.0), 2), 1e-12));
  EXPECT_TRUE(b.max.isApprox(Vec3(1 + std::sqrt(2.0), 2 + std::sqrt(2.0), 4), 1e-12));
  // Any rotation: every corner lies inside, and each face of the bounds is touched by a corner.
  const OrientedBox box = OrientedBox::fromYawPitchRoll("t", Vec3(-1, 0.5, 2), Vec3(3, 1, 0.5), 0.7, -0.4, 1.1);
  const Box3 c = box.bounds();
  Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
  for (int k = 0; k < 8; ++k) {
    const Vec3 local((k & 1 ? 1 : -1) * 3.0, (k & 2 ? 1 : -1) * 1.0, (k & 4 ? 1 : -1) * 0.5);
    const Vec3 corner = box.center + box.rotation * local;
    EXPECT_TRUE(c.expanded(1e-12).contains(corner)) << k;
    lo = lo.cwiseMin(corner);
    hi = hi.cwiseMax(corner);
  }
  EXPECT_TRUE(lo.isApprox(c.min, 1e-12));
  EXPECT_TRUE(hi.isApprox(c.max, 1e-12));
}

TEST(OrientedBox, DistanceIsInvariantUnderAJointRigidMotion) {
  // Rotating and translating box and point together keeps the distance (the world-frame cases of the
  // axis-aligned box, moved by an arbitrary rotation).
  const OrientedBox box = axisAligned();
  const Eigen::Matrix3d R = OrientedBox::fromYawPitchRoll("", Vec3::Zero(), Vec3::Ones(), 0.3, -1.1, 2.0).rotation;
  const Vec3 t(-4, 7, 0.5);
  OrientedBox moved = box;
  moved.center = R * box.center + t;
  moved.rotation = R;
  for (const Vec3& offset : {Vec3(2, 0, 0), Vec3(2, 3, 0), Vec3(-2, 3, -4), Vec3(0.8, 0, 0), Vec3(0, 0, 0)}) {
    const Vec3 p = box.center + offset;
    EXPECT_NEAR(moved.signedDistance(R * p + t), box.signedDistance(p), 1e-12);
  }
}

TEST(OrientedBox, ValidationNamesTheField) {
  const auto message = [](const OrientedBox& box) {
    try {
      box.validate("zones[3]");
    } catch (const InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_EQ(message(axisAligned()), "no exception");
  OrientedBox b = axisAligned();
  b.half_extents.y() = 0.0;
  EXPECT_EQ(message(b), "zones[3] ('pylon').half_extents = (1, 0, 3): must be finite and positive");
  b = axisAligned();
  b.center.x() = NAN;
  EXPECT_NE(message(b).find("zones[3] ('pylon').center = (nan, 2, 3)"), std::string::npos);
  b = axisAligned();
  b.rotation(0, 1) = 0.01;
  EXPECT_NE(message(b).find("not orthonormal"), std::string::npos);
  b = axisAligned();
  b.rotation(2, 2) = -1.0;  // a reflection
  EXPECT_NE(message(b).find("determinant = -1"), std::string::npos);
  b = axisAligned();
  b.rotation(1, 1) = INFINITY;
  EXPECT_NE(message(b).find("rotation: must be finite"), std::string::npos);
  // A rotation accurate to 1e-7 is accepted.
  b = OrientedBox::fromYawPitchRoll("ok", Vec3::Zero(), Vec3::Ones(), 0.7, 0.2, -0.4);
  b.rotation(0, 0) += 1e-7;
  EXPECT_EQ(message(b), "no exception");
}

}  // namespace
}  // namespace arena
