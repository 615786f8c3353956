// Box3's containment and intersection: closed boxes, hand-picked points and boxes on every face and axis.
#include <gtest/gtest.h>

#include <cmath>

#include "arena/core/geometry.hpp"

namespace arena {
namespace {

const Box3 kBox{Vec3(0, -1, 2), Vec3(4, 1, 3)};

TEST(Box3, ContainsTheClosedBoxOnly) {
  EXPECT_TRUE(kBox.contains(Vec3(2, 0, 2.5)));
  EXPECT_TRUE(kBox.contains(Vec3(0, -1, 2)));  // corners belong to it
  EXPECT_TRUE(kBox.contains(Vec3(4, 1, 3)));
  for (int a = 0; a < 3; ++a) {
    Vec3 below(2, 0, 2.5), above(2, 0, 2.5);
    below[a] = kBox.min[a] - 1e-12;
    above[a] = kBox.max[a] + 1e-12;
    EXPECT_FALSE(kBox.contains(below)) << "axis " << a;
    EXPECT_FALSE(kBox.contains(above)) << "axis " << a;
    Vec3 nan(2, 0, 2.5);
    nan[a] = std::nan("");
    EXPECT_FALSE(kBox.contains(nan)) << "axis " << a;
  }
}

TEST(Box3, IntersectsWhenTheBoxesShareAPoint) {
  EXPECT_TRUE(kBox.intersects(kBox));
  EXPECT_TRUE(kBox.intersects(Box3{Vec3(1, -0.5, 2.2), Vec3(2, 0.5, 2.8)}));  // inside
  EXPECT_TRUE(Box3({Vec3(1, -0.5, 2.2), Vec3(2, 0.5, 2.8)}).intersects(kBox));
  EXPECT_TRUE(kBox.intersects(Box3{Vec3(4, 1, 3), Vec3(5, 2, 4)}));  // touching at a corner
  for (int a = 0; a < 3; ++a) {
    Box3 beyond = kBox, before = kBox;
    beyond.min[a] = kBox.max[a] + 1e-9;
    beyond.max[a] = kBox.max[a] + 1.0;
    before.max[a] = kBox.min[a] - 1e-9;
    before.min[a] = kBox.min[a] - 1.0;
    EXPECT_FALSE(kBox.intersects(beyond)) << "axis " << a;
    EXPECT_FALSE(kBox.intersects(before)) << "axis " << a;
    EXPECT_FALSE(beyond.intersects(kBox)) << "axis " << a;
    Box3 overlapping = beyond;
    overlapping.min[a] = kBox.max[a] - 0.1;
    EXPECT_TRUE(kBox.intersects(overlapping)) << "axis " << a;
  }
}

}  // namespace
}  // namespace arena
