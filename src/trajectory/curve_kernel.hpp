#pragma once
// Internal: the hot evaluation of a 4D NURBS (x, y, z, v) from homogeneous control points (w x, w y, w z,
// w v, w), at tabulated parameters (BasisTable) or at any parameter. Shared by the evaluator and the dense
// check so that both compute exactly the same curve.

#include <vector>

#include "arena/core/geometry.hpp"
#include "arena/trajectory/basis.hpp"
#include "arena/trajectory/basis_table.hpp"
#include "arena/trajectory/time_parametrisation.hpp"
#include "arena/trajectory/trajectory.hpp"

namespace arena::detail {

/// Position, speed and path acceleration at tabulated parameter j (A4.2 for the rational derivatives).
inline void evaluateTabulated(const BasisTable& table, int j, const double* H, Vec3& position, double& speed,
                              Vec3& acceleration, Vec3* tangent = nullptr) {
  const int stride = table.degree() + 1;
  const double* N0 = table.values(j);
  const double* N1 = N0 + stride;
  const double* N2 = N1 + stride;
  const double* h = H + 5 * table.firstIndex(j);
  double A0[5] = {0, 0, 0, 0, 0}, A1[5] = {0, 0, 0, 0, 0}, A2[5] = {0, 0, 0, 0, 0};
  for (int k = 0; k < stride; ++k, h += 5) {
    for (int c = 0; c < 5; ++c) {
      A0[c] += N0[k] * h[c];
      A1[c] += N1[k] * h[c];
      A2[c] += N2[k] * h[c];
    }
  }
  const double inv_w = 1.0 / A0[4];
  double C[4], D1[4], D2[4];
  for (int c = 0; c < 4; ++c) {
    C[c] = A0[c] * inv_w;
    D1[c] = (A1[c] - A1[4] * C[c]) * inv_w;
    D2[c] = (A2[c] - 2.0 * A1[4] * D1[c] - A2[4] * C[c]) * inv_w;
  }
  position = Vec3(C[0], C[1], C[2]);
  speed = C[3];
  const Vec3 dP(D1[0], D1[1], D1[2]), ddP(D2[0], D2[1], D2[2]);
  acceleration = pathAcceleration(dP, ddP, C[3], D1[3]);
  if (tangent) *tangent = dP;
}

/// Path acceleration at any u on the clamped knot vector `knots` (degree p <= 5, n control points).
inline Vec3 evaluateAcceleration(const std::vector<double>& knots, int n, int p, const double* H, double u) {
  const int span = findSpan(n - 1, p, u, knots.data());
  double d[3 * 8];
  basisFunctionDerivatives(span, u, p, 2, knots.data(), d);
  const int stride = p + 1;
  double A0[5] = {0, 0, 0, 0, 0}, A1[5] = {0, 0, 0, 0, 0}, A2[5] = {0, 0, 0, 0, 0};
  const double* h = H + 5 * (span - p);
  for (int k = 0; k < stride; ++k, h += 5) {
    for (int c = 0; c < 5; ++c) {
      A0[c] += d[k] * h[c];
      A1[c] += d[stride + k] * h[c];
      A2[c] += d[2 * stride + k] * h[c];
    }
  }
  const double inv_w = 1.0 / A0[4];
  double C[4], D1[4], D2[4];
  for (int c = 0; c < 4; ++c) {
    C[c] = A0[c] * inv_w;
    D1[c] = (A1[c] - A1[4] * C[c]) * inv_w;
    D2[c] = (A2[c] - 2.0 * A1[4] * D1[c] - A2[4] * C[c]) * inv_w;
  }
  return pathAcceleration(Vec3(D1[0], D1[1], D1[2]), Vec3(D2[0], D2[1], D2[2]), C[3], D1[3]);
}

/// Position at any u in [0, 1] on the clamped knot vector `knots` (degree p, n control points).
inline Vec3 evaluatePosition(const std::vector<double>& knots, int n, int p, const double* H, double u) {
  const int span = findSpan(n - 1, p, u, knots.data());
  double Nb[8];
  basisFunctions(span, u, p, knots.data(), Nb);
  double A[4] = {0, 0, 0, 0};
  const double* h = H + 5 * (span - p);
  for (int k = 0; k <= p; ++k, h += 5) {
    A[0] += Nb[k] * h[0];
    A[1] += Nb[k] * h[1];
    A[2] += Nb[k] * h[2];
    A[3] += Nb[k] * h[4];
  }
  return Vec3(A[0] / A[3], A[1] / A[3], A[2] / A[3]);
}

inline void toHomogeneous(const ControlPoint& c, double* h) {
  h[0] = c.weight * c.position.x();
  h[1] = c.weight * c.position.y();
  h[2] = c.weight * c.position.z();
  h[3] = c.weight * c.speed;
  h[4] = c.weight;
}

}  // namespace arena::detail
