// B-spline basis functions against The NURBS Book (Piegl & Tiller, 2nd ed.), examples 2.3 and 2.4.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <random>
#include <string>

#include "arena/core/error.hpp"
#include "arena/trajectory/basis.hpp"
#include "arena/trajectory/basis_table.hpp"

namespace arena {
namespace {

// Given U = {0,0,0,1,2,3,4,4,5,5,5} and p = 2 (Ex. 2.3), at u = 5/2.
const std::vector<double> kBookKnots = {0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5};

TEST(Basis, FindSpanMatchesTheBook) {
  const int last = 7;  // n = m - p - 1 = 10 - 2 - 1
  EXPECT_EQ(findSpan(last, 2, 2.5, kBookKnots.data()), 4);
  EXPECT_EQ(findSpan(last, 2, 0.0, kBookKnots.data()), 2);
  EXPECT_EQ(findSpan(last, 2, 4.0, kBookKnots.data()), 7);  // double knot at 4: span [4, 5)
  EXPECT_EQ(findSpan(last, 2, 5.0, kBookKnots.data()), 7);  // the end belongs to the last non-empty span
  EXPECT_EQ(findSpan(last, 2, 3.999, kBookKnots.data()), 5);
}

TEST(Basis, BasisFunctionsOfExample23) {
  double N[3];
  basisFunctions(4, 2.5, 2, kBookKnots.data(), N);
  EXPECT_NEAR(N[0], 1.0 / 8.0, 1e-15);  // N_{2,2}(5/2) = (1/2)(3 - u)^2
  EXPECT_NEAR(N[1], 6.0 / 8.0, 1e-15);  // N_{3,2}
  EXPECT_NEAR(N[2], 1.0 / 8.0, 1e-15);  // N_{4,2} = (1/2)(u - 2)^2
}

TEST(Basis, DerivativesOfExample24) {
  double d[3 * 3];
  basisFunctionDerivatives(4, 2.5, 2, 2, kBookKnots.data(), d);
  EXPECT_NEAR(d[0], 1.0 / 8.0, 1e-15);
  EXPECT_NEAR(d[1], 6.0 / 8.0, 1e-15);
  EXPECT_NEAR(d[2], 1.0 / 8.0, 1e-15);
  EXPECT_NEAR(d[3], -0.5, 1e-14);  // N'_{2,2} = -(3 - u)
  EXPECT_NEAR(d[4], 0.0, 1e-14);
  EXPECT_NEAR(d[5], 0.5, 1e-14);   // N'_{4,2} = u - 2
  EXPECT_NEAR(d[6], 1.0, 1e-13);   // second derivatives 1, -2, 1
  EXPECT_NEAR(d[7], -2.0, 1e-13);
  EXPECT_NEAR(d[8], 1.0, 1e-13);
}

TEST(Basis, PartitionOfUnityAndNonNegativityOnRandomParameters) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  for (int p = 2; p <= 5; ++p) {
    const auto knots = clampedUniformKnots(12, p);
    for (int trial = 0; trial < 200; ++trial) {
      const double u = uni(rng);
      const int span = findSpan(11, p, u, knots.data());
      double d[3 * 6];
      basisFunctionDerivatives(span, u, p, 2, knots.data(), d);
      double sum = 0, dsum = 0, ddsum = 0;
      for (int j = 0; j <= p; ++j) {
        EXPECT_GE(d[j], -1e-15);
        sum += d[j];
        dsum += d[p + 1 + j];
        ddsum += d[2 * (p + 1) + j];
      }
      EXPECT_NEAR(sum, 1.0, 1e-14);
      EXPECT_NEAR(dsum, 0.0, 1e-10);   // derivative of a constant
      EXPECT_NEAR(ddsum, 0.0, 1e-8);
    }
  }
}

TEST(Basis, DerivativesAgreeWithFiniteDifferences) {
  const int p = 3;
  const auto knots = clampedUniformKnots(9, p);
  const double h = 1e-6;
  for (double u : {0.05, 0.2, 0.33, 0.61, 0.9}) {
    const int span = findSpan(8, p, u, knots.data());
    double d[3 * 4], lo[3 * 4], hi[3 * 4];
    basisFunctionDerivatives(span, u, p, 2, knots.data(), d);
    basisFunctionDerivatives(span, u - h, p, 2, knots.data(), lo);
    basisFunctionDerivatives(span, u + h, p, 2, knots.data(), hi);
    for (int j = 0; j <= p; ++j) {
      EXPECT_NEAR(d[4 + j], (hi[j] - lo[j]) / (2 * h), 1e-6);
      EXPECT_NEAR(d[8 + j], (hi[4 + j] - lo[4 + j]) / (2 * h), 1e-4);
    }
  }
}

TEST(Basis, ClampedUniformKnots) {
  const auto knots = clampedUniformKnots(6, 3);
  const std::vector<double> expected = {0, 0, 0, 0, 1.0 / 3, 2.0 / 3, 1, 1, 1, 1};
  ASSERT_EQ(knots.size(), expected.size());
  for (std::size_t i = 0; i < knots.size(); ++i) EXPECT_DOUBLE_EQ(knots[i], expected[i]);
  EXPECT_THROW(clampedUniformKnots(3, 3), InvalidInput);  // degree >= control points
  EXPECT_THROW(validateClampedKnots({0, 0, 1, 0.5, 1, 1}, 3, 2, "knots"), InvalidInput);
}

TEST(Basis, TableMatchesDirectEvaluation) {
  const auto table = BasisTable::uniform(14, 3, 50, true);
  EXPECT_GT(table->size(), 50);  // samples + distinct interior knots
  const auto& knots = table->knots();
  for (int j = 0; j < table->size(); ++j) {
    const double u = table->parameter(j);
    const int span = findSpan(13, 3, u, knots.data());
    double d[16];
    basisFunctionDerivatives(span, u, 3, 3, knots.data(), d);
    EXPECT_EQ(table->firstIndex(j), span - 3);
    for (int k = 0; k < 16; ++k) EXPECT_DOUBLE_EQ(table->values(j)[k], d[k]);
  }
  EXPECT_EQ(BasisTable::uniform(14, 3, 50, true).get(), table.get());  // cached
}

// BasisTable::span's constant-time path on uniform knots against the bisection (findSpan), at random
// parameters, at every knot and one ulp either side, and at the ends; and on a non-uniform knot vector.
TEST(Basis, TableSpanEqualsFindSpan) {
  std::mt19937 random(5);
  std::uniform_real_distribution<double> parameter(0.0, 1.0);
  for (int p = 1; p <= 5; ++p)
    for (int n : {p + 1, p + 2, 14, 61}) {
      const BasisTable table(n, p, {0.0, 1.0});
      const auto& U = table.knots();
      std::vector<double> u = {0.0, 1.0, 1e-300, std::nextafter(1.0, 0.0)};
      for (int k = 0; k < 2000; ++k) u.push_back(parameter(random));
      for (double knot : U) {
        u.push_back(knot);
        u.push_back(std::nextafter(knot, 0.0));
        u.push_back(std::nextafter(knot, 1.0));
      }
      for (double x : u) {
        if (x < 0.0 || x > 1.0) continue;
        ASSERT_EQ(table.span(x), findSpan(n - 1, p, x, U.data())) << "n " << n << ", p " << p << ", u " << x;
      }
    }
  const BasisTable book(kBookKnots, 2, {0.0, 5.0});
  for (double x : {0.0, 0.5, 1.0, 2.5, 3.999, 4.0, 4.5, 5.0})
    EXPECT_EQ(book.span(x), findSpan(7, 2, x, kBookKnots.data())) << "u " << x;
}

// The blocks of rows hold, lane by lane, each row's values at its own control points and zeros at the other
// control points of the window; a product over the window is the row's product. Degrees 2 to 5 (the
// evaluator's), row counts that do and do not fill the last block, and a knot vector with a double knot.
TEST(Basis, BlocksOfRowsHoldEachRowsValuesAndZerosElsewhere) {
  std::vector<std::shared_ptr<const BasisTable>> tables;
  for (int p = 2; p <= 5; ++p)
    for (int samples : {7, 50, 53}) tables.push_back(BasisTable::uniform(14, p, samples, true));
  tables.push_back(std::make_shared<BasisTable>(kBookKnots, 2, std::vector<double>{0, 0.5, 1, 2.5, 4, 4.5, 5}));
  std::mt19937 random(3);
  std::uniform_real_distribution<double> coordinate(-10.0, 10.0);
  for (const auto& table : tables) {
    const int p = table->degree(), L = BasisTable::kBlockRows;
    SCOPED_TRACE("degree " + std::to_string(p) + ", " + std::to_string(table->size()) + " rows");
    ASSERT_EQ(table->blockCount(), (table->size() + L - 1) / L);
    std::vector<double> h(table->controlPointCount());
    for (double& x : h) x = coordinate(random);
    for (int b = 0; b < table->blockCount(); ++b) {
      const int first = table->blockFirst(b), width = table->blockWidth(b);
      ASSERT_GE(first, 0);
      ASSERT_LE(first + width, table->controlPointCount());
      ASSERT_LE(width, 2 * (p + 1));
      for (int lane = 0; lane < L; ++lane) {
        const int j = std::min(b * L + lane, table->size() - 1);  // the last block repeats the last row
        for (int d = 0; d < 3; ++d) {
          double product = 0.0, expected = 0.0;
          for (int k = 0; k < width; ++k) {
            const double value = table->blockValues(b)[(3 * k + d) * L + lane];
            const int i = first + k - table->firstIndex(j);  // the row's own index of this control point
            EXPECT_EQ(value, i >= 0 && i <= p ? table->values(j)[d * (p + 1) + i] : 0.0) << "block " << b;
            product += value * h[first + k];
          }
          for (int i = 0; i <= p; ++i) expected += table->values(j)[d * (p + 1) + i] * h[table->firstIndex(j) + i];
          EXPECT_NEAR(product, expected, 1e-12 * (1.0 + std::abs(expected)));
        }
      }
    }
  }
}

}  // namespace
}  // namespace arena
