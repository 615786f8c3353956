#include "arena/trajectory/basis.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "arena/core/error.hpp"

namespace arena {

std::vector<double> clampedUniformKnots(int control_points, int degree) {
  require(degree >= 1, "degree", degree, "must be at least 1");
  require(control_points > degree, "control point count", control_points,
          "must exceed the degree (" + std::to_string(degree) + ")");
  const int m = control_points + degree;  // last knot index
  std::vector<double> knots(static_cast<std::size_t>(m) + 1);
  const int interior = control_points - degree - 1;  // number of distinct interior knots
  for (int i = 0; i <= m; ++i) {
    if (i <= degree) {
      knots[i] = 0.0;
    } else if (i >= m - degree) {
      knots[i] = 1.0;
    } else {
      knots[i] = static_cast<double>(i - degree) / static_cast<double>(interior + 1);
    }
  }
  return knots;
}

void validateClampedKnots(const std::vector<double>& knots, int control_points, int degree, const char* field) {
  const std::size_t expected = static_cast<std::size_t>(control_points) + degree + 1;
  require(knots.size() == expected, std::string(field) + ".size", knots.size(),
          "a curve of " + std::to_string(control_points) + " control points and degree " + std::to_string(degree) +
              " needs " + std::to_string(expected) + " knots");
  for (std::size_t i = 0; i < knots.size(); ++i) {
    requireFinite(knots[i], std::string(field) + "[" + std::to_string(i) + "]");
    if (i > 0)
      require(knots[i] >= knots[i - 1], std::string(field) + "[" + std::to_string(i) + "]", knots[i],
              "knots must be non-decreasing");
  }
  for (int i = 1; i <= degree; ++i) {
    require(knots[i] == knots[0], std::string(field) + "[" + std::to_string(i) + "]", knots[i],
            "a clamped knot vector starts with degree + 1 equal knots");
    require(knots[knots.size() - 1 - i] == knots.back(), std::string(field) + "[" + std::to_string(knots.size() - 1 - i) + "]",
            knots[knots.size() - 1 - i], "a clamped knot vector ends with degree + 1 equal knots");
  }
  require(knots.back() > knots.front(), std::string(field), knots.back(), "the knot range must not be empty");
}

int findSpan(int last, int degree, double u, const double* U) {
  if (u >= U[last + 1]) return last;  // u at (or past) the end: last non-empty span
  if (u <= U[degree]) {
    int span = degree;
    while (U[span + 1] <= u) ++span;  // skip empty spans at the start
    return span;
  }
  int low = degree, high = last + 1;
  int mid = (low + high) / 2;
  while (u < U[mid] || u >= U[mid + 1]) {
    if (u < U[mid])
      high = mid;
    else
      low = mid;
    mid = (low + high) / 2;
  }
  return mid;
}

void basisFunctions(int span, double u, int degree, const double* U, double* N) {
  double left[16], right[16];
  N[0] = 1.0;
  for (int j = 1; j <= degree; ++j) {
    left[j] = u - U[span + 1 - j];
    right[j] = U[span + j] - u;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      const double temp = N[r] / (right[r + 1] + left[j - r]);
      N[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    N[j] = saved;
  }
}

void basisFunctionDerivatives(int span, double u, int p, int n, const double* U, double* out) {
  // Follows A2.3 with fixed-size scratch (degree <= 7 is enough for arena, which allows 2..5).
  double ndu[8][8], a[2][8], left[8], right[8];
  ndu[0][0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = u - U[span + 1 - j];
    right[j] = U[span + j] - u;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];  // lower triangle: knot differences
      const double temp = ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * temp;  // upper triangle: basis functions
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }
  const int stride = p + 1;
  for (int j = 0; j <= p; ++j) out[j] = ndu[j][p];
  for (int r = 0; r <= p; ++r) {
    int s1 = 0, s2 = 1;
    a[0][0] = 1.0;
    for (int k = 1; k <= n; ++k) {
      double d = 0.0;
      const int rk = r - k, pk = p - k;
      if (r >= k) {
        a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
        d = a[s2][0] * ndu[rk][pk];
      }
      const int j1 = (rk >= -1) ? 1 : -rk;
      const int j2 = (r - 1 <= pk) ? k - 1 : p - r;
      for (int j = j1; j <= j2; ++j) {
        a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
        d += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk) {
        a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
        d += a[s2][k] * ndu[r][pk];
      }
      out[k * stride + r] = d;
      std::swap(s1, s2);
    }
  }
  double factor = p;
  for (int k = 1; k <= n; ++k) {
    for (int j = 0; j <= p; ++j) out[k * stride + j] *= factor;
    factor *= (p - k);
  }
}

}  // namespace arena
