// tabulateRows (src/trajectory/curve_kernel.cpp: four rows at a time in vector lanes, cloned per instruction set)
// against its plain version row by row: the sums over the row's control points (BasisTable::values), A4.2
// (rationalDerivatives) and pathAccelerationSquaredNorm, for degrees 1 to 5, with and without the knot rows.
// Equal to rounding: the lanes associate A4.2's terms differently, and the AVX2 and AVX-512 clones may fuse
// multiply-adds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "trajectory/curve_kernel.hpp"
#include "arena/trajectory/basis_table.hpp"
#include "arena/trajectory/time_parametrisation.hpp"

namespace arena {
namespace {

struct PlainRow {
  double acc2, sigma2, g, second2, curve[4];
};

PlainRow plainRow(const BasisTable& table, int j, const std::vector<double>& H, double speed_floor) {
  const int p = table.degree();
  const double* N = table.values(j);
  double A[3][5] = {};
  for (int d = 0; d < 3; ++d)
    for (int k = 0; k <= p; ++k)
      for (int c = 0; c < 5; ++c) A[d][c] += N[d * (p + 1) + k] * H[5 * (table.firstIndex(j) + k) + c];
  double C[4], D1[4], D2[4];
  detail::rationalDerivatives(A[0], A[1], A[2], C, D1, D2);
  const Vec3 dP(D1[0], D1[1], D1[2]), ddP(D2[0], D2[1], D2[2]);
  PlainRow row;
  row.sigma2 = dP.squaredNorm();
  row.g = dP.dot(ddP);
  row.second2 = ddP.squaredNorm();
  row.acc2 = pathAccelerationSquaredNorm(row.sigma2, dP.cross(ddP).squaredNorm(), C[3], D1[3], speed_floor);
  for (int c = 0; c < 4; ++c) row.curve[c] = C[c];
  return row;
}

void expectClose(double tabulated, double plain, const char* what, int degree, int row) {
  EXPECT_NEAR(tabulated, plain, 1e-11 * std::max(1.0, std::abs(plain)))
      << what << ", degree " << degree << ", row " << row;
}

TEST(TabulateRows, EqualsThePlainRowByRowComputation) {
  std::mt19937_64 random(17);
  std::uniform_real_distribution<double> position(-40.0, 40.0), speed(0.05, 2.5), weight(0.5, 2.0);
  const double speed_floor = 0.1;
  for (int p = 1; p <= 5; ++p) {
    for (const bool with_knots : {false, true}) {
      const int n = 14;
      const auto table = BasisTable::uniform(n, p, 50, with_knots);
      std::vector<double> H(5 * n);
      for (int k = 0; k < n; ++k) {
        const double w = weight(random);
        H[5 * k + 0] = w * position(random);
        H[5 * k + 1] = w * position(random);
        H[5 * k + 2] = w * position(random);
        H[5 * k + 3] = w * speed(random);
        H[5 * k + 4] = w;
      }
      const int padded = (table->size() + BasisTable::kBlockRows - 1) / BasisTable::kBlockRows * BasisTable::kBlockRows;
      std::vector<double> acc2(padded), sigma2(padded), g(padded), second2(padded), curve[4];
      for (auto& axis : curve) axis.assign(padded, 0.0);
      const detail::TabulatedRows rows{acc2.data(), sigma2.data(), g.data(), second2.data(),
                                       {curve[0].data(), curve[1].data(), curve[2].data(), curve[3].data()}};
      const double largest =
          detail::tabulateRows(*table, H.data(), speed_floor, std::numeric_limits<double>::infinity(), rows);
      double plain_largest = 0.0;
      for (int j = 0; j < table->size(); ++j) {
        const PlainRow plain = plainRow(*table, j, H, speed_floor);
        expectClose(acc2[j], plain.acc2, "|a|²", p, j);
        expectClose(sigma2[j], plain.sigma2, "|P'|²", p, j);
        expectClose(g[j], plain.g, "P'·P''", p, j);
        expectClose(second2[j], plain.second2, "|P''|²", p, j);
        for (int c = 0; c < 4; ++c) expectClose(curve[c][j], plain.curve[c], "curve", p, j);
        plain_largest = std::max(plain_largest, plain.acc2);
      }
      expectClose(largest, plain_largest, "largest |a|²", p, -1);

      // With a threshold: the largest |a|² up to the first row above it.
      const double stop = 0.5 * plain_largest;
      double up_to_first = 0.0;
      for (int j = 0; j < table->size(); ++j) {
        up_to_first = std::max(up_to_first, acc2[j]);
        if (acc2[j] > stop) break;
      }
      EXPECT_EQ(detail::tabulateRows(*table, H.data(), speed_floor, stop, rows), up_to_first) << "degree " << p;
    }
  }
}

}  // namespace
}  // namespace arena
