// Box3's containment and intersection: closed boxes, hand-picked points and boxes on every face and axis.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "arena/core/error.hpp"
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
TEST(HausdorffDistance, ParallelSegmentsAndAPointAreExact) {
  const std::vector<Vec3> a = {Vec3(0, 0, 0), Vec3(10, 0, 0)};
  EXPECT_NEAR(hausdorffDistance(a, {Vec3(0, 3, 0), Vec3(10, 3, 0)}, 0.5), 3.0, 1e-12);
  EXPECT_NEAR(hausdorffDistance(a, {Vec3(5, 0, 4)}, 0.5), std::hypot(5.0, 4.0), 1e-12);
  // A U around the segment: its far corners are 3 from it, the segment's middle is 3 from the U's top.
  EXPECT_NEAR(hausdorffDistance(a, {Vec3(0, 0, 0), Vec3(0, 3, 0), Vec3(10, 3, 0), Vec3(10, 0, 0)}, 0.5), 3.0, 1e-12);
  EXPECT_EQ(hausdorffDistance(a, a, 0.5), 0.0);
}

TEST(HausdorffDistance, StaysWithinHalfAStepBelowADenseBruteForce) {
  // Brute force: both polylines sampled every 2 cm, each sample's distance to the other's samples; it is within
  // 1 cm of the exact value either way.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coordinate(-10.0, 10.0);
  const auto dense = [](const std::vector<Vec3>& p) {
    std::vector<Vec3> out{p.front()};
    for (std::size_t i = 1; i < p.size(); ++i) {
      const int parts = static_cast<int>(std::ceil((p[i] - p[i - 1]).norm() / 0.02));
      for (int k = 1; k <= parts; ++k) out.push_back(p[i - 1] + (p[i] - p[i - 1]) * (static_cast<double>(k) / parts));
    }
    return out;
  };
  for (int trial = 0; trial < 4; ++trial) {
    std::vector<Vec3> a, b;
    for (int k = 0; k < 4; ++k) a.emplace_back(coordinate(rng), coordinate(rng), coordinate(rng));
    for (int k = 0; k < 3; ++k) b.emplace_back(coordinate(rng), coordinate(rng), coordinate(rng));
    const std::vector<Vec3> da = dense(a), db = dense(b);
    double brute = 0.0;
    for (int pass = 0; pass < 2; ++pass) {
      const auto& from = pass == 0 ? da : db;
      const auto& to = pass == 0 ? db : da;
      for (std::size_t i = 0; i < from.size(); ++i) {
        double nearest = 1e300;
        for (const Vec3& q : to) nearest = std::min(nearest, (from[i] - q).norm());
        brute = std::max(brute, nearest);
      }
    }
    const double h = hausdorffDistance(a, b, 0.5);
    EXPECT_LE(h, brute + 0.01 + 1e-9) << trial;  // never above the exact value
    EXPECT_GE(h, brute - 0.25 - 0.01) << trial;  // at most half a step below it
    EXPECT_NEAR(hausdorffDistance(a, b, 0.02), brute, 0.02 + 1e-9) << trial;
  }
}

TEST(HausdorffDistance, RejectsAnEmptyPolylineOrABadStep) {
  EXPECT_THROW(hausdorffDistance({}, {Vec3(0, 0, 0)}, 0.5), InvalidInput);
  EXPECT_THROW(hausdorffDistance({Vec3(0, 0, 0)}, {Vec3(1, 0, 0)}, 0.0), InvalidInput);
}

}  // namespace arena
