// pushNodesToClearance: the rope's nodes pushed off the obstacles along the distance field's gradient, checked
// against the exact distance to the voxels.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "arena/environment/environment.hpp"
#include "arena/init/seed_clearing.hpp"
#include "support/voxel_world.hpp"

namespace arena {
namespace {

// A 40 x 20 x 20 m world of 1 m voxels with one cube, by default [19, 20] x [9, 10] x [9, 10].
std::shared_ptr<const Environment> oneCube(const Index3& cube = Index3(19, 9, 9)) {
  return test::voxelWorld({Vec3(0, 0, 0), Vec3(40, 20, 20)}, {cube}, 0.5);
}

TEST(PushNodesToClearance, MovesANodeStraightAwayFromTheObstacleToTheClearance) {
  const auto env = oneCube();
  // 1.25 m above the cube's top face, over its centre: the nearest point is straight below.
  std::vector<Vec3> nodes = {Vec3(2, 10, 10), Vec3(19.5, 9.5, 11.25), Vec3(38, 10, 10)};
  ASSERT_NEAR(env->exactClearance(nodes[1], 10.0), 1.25, 1e-12);
  const double moved = pushNodesToClearance(*env, nodes, 3.0);
  // Straight up (the field's gradient there is +z by symmetry), to a field value of 3 m; the field is exact on
  // its lattice and the node lands on it (z = 13).
  EXPECT_DOUBLE_EQ(nodes[1].x(), 19.5);
  EXPECT_DOUBLE_EQ(nodes[1].y(), 9.5);
  EXPECT_NEAR(nodes[1].z(), 13.0, 1e-6);
  EXPECT_NEAR(env->exactClearance(nodes[1], 10.0), 3.0, 1e-6);
  EXPECT_NEAR(moved, 1.75, 1e-6);
  // The start and the goal never move.
  EXPECT_EQ(nodes[0], Vec3(2, 10, 10));
  EXPECT_EQ(nodes[2], Vec3(38, 10, 10));
}

TEST(PushNodesToClearance, AwayFromAnEdgeTheMoveFollowsTheDiagonal) {
  const auto env = oneCube();
  // Beside the cube's edge x = 20, z = 10, at 45 degrees: pushed out along the diagonal, and the exact
  // clearance there is within the field's interpolation error (h √3 / 2) of the target.
  const double a = 1.0 / std::sqrt(2.0);
  std::vector<Vec3> nodes = {Vec3(2, 10, 10), Vec3(20 + a, 9.5, 10 + a), Vec3(38, 10, 10)};
  ASSERT_NEAR(env->exactClearance(nodes[1], 10.0), 1.0, 1e-12);
  pushNodesToClearance(*env, nodes, 2.5);
  EXPECT_NEAR(nodes[1].y(), 9.5, 1e-9);
  const Vec3 off = nodes[1] - Vec3(20, 9.5, 10);
  EXPECT_NEAR(off.x(), off.z(), 0.05 * off.norm()) << "the move leaves the diagonal";
  EXPECT_NEAR(env->exactClearance(nodes[1], 10.0), 2.5, 0.5 * std::sqrt(3.0) / 2.0);
}

TEST(PushNodesToClearance, LeavesClearNodesAndTheEndsAndReturnsTheLargestMove) {
  const auto env = oneCube();
  // The ends sit 1 m above the cube, as does node 2; node 1 is 14 m away; node 3 is 2 m above it.
  std::vector<Vec3> nodes = {Vec3(19.5, 9.5, 11.0), Vec3(5, 10, 10), Vec3(19.5, 9.5, 11.0), Vec3(19.5, 9.5, 12.0),
                             Vec3(19.5, 9.5, 11.0)};
  const std::vector<Vec3> before = nodes;
  EXPECT_NEAR(pushNodesToClearance(*env, nodes, 3.0), 2.0, 1e-6);  // node 2's move; node 3 moves 1 m
  EXPECT_EQ(nodes[0], before[0]) << "the start moved";
  EXPECT_EQ(nodes[4], before[4]) << "the goal moved";
  EXPECT_EQ(nodes[1], before[1]) << "a node 14 m clear moved";
  EXPECT_NEAR(nodes[2].z(), 13.0, 1e-6);
  EXPECT_NEAR(nodes[3].z(), 13.0, 1e-6);
}

TEST(PushNodesToClearance, NodesStayWhereTheMoveWouldLeaveTheBoundsOrTheFieldHasNoGradient) {
  // The cube [19, 20] x [9, 10] x [17, 18] under the bound z = 20: a node 1 m above it would go to z = 20.5.
  const auto env = oneCube(Index3(19, 9, 17));
  std::vector<Vec3> nodes = {Vec3(2, 10, 10), Vec3(19.5, 9.5, 19.0), Vec3(38, 10, 10)};
  EXPECT_EQ(pushNodesToClearance(*env, nodes, 2.5), 0.0);
  EXPECT_EQ(nodes[1], Vec3(19.5, 9.5, 19.0));
  // Inside the cube the field is negative and points out: the node leaves it.
  std::vector<Vec3> inside = {Vec3(2, 10, 10), Vec3(19.5, 9.5, 17.25), Vec3(38, 10, 10)};
  pushNodesToClearance(*env, inside, 1.0);
  EXPECT_GE(env->exactClearance(inside[1], 10.0), 0.5);
  // Beyond the field's range (6 m) its value is clamped and has no gradient: nothing tells which way is away.
  std::vector<Vec3> far = {Vec3(2, 10, 10), Vec3(5, 10, 10), Vec3(38, 10, 10)};
  EXPECT_EQ(pushNodesToClearance(*env, far, 12.0), 0.0);
  EXPECT_EQ(far[1], Vec3(5, 10, 10));
}

}  // namespace
}  // namespace arena
