#pragma once
/// @file B-spline basis functions (Piegl & Tiller, The NURBS Book, 2nd ed., Sec. 2.5, algorithms A2.1-A2.3).

#include <vector>

namespace arena {

/// The clamped knot vector of `control_points` points and degree p on [0, 1]: p + 1 zeros, uniformly spaced
/// interior knots, p + 1 ones (m + 1 = control_points + p + 1 knots). Throws InvalidInput unless
/// 1 <= degree < control_points.
std::vector<double> clampedUniformKnots(int control_points, int degree);

/// Throws InvalidInput (naming `field`) unless `knots` is non-decreasing, finite, has control_points + degree + 1
/// entries, and is clamped (first and last knot of multiplicity degree + 1).
void validateClampedKnots(const std::vector<double>& knots, int control_points, int degree, const char* field);

/// A2.1: the knot span index i with U[i] <= u < U[i+1] (the last non-empty span for u = U[m - p]).
/// `last` = n, the index of the last control point.
int findSpan(int last, int degree, double u, const double* knots);

/// A2.2: the degree + 1 non-zero basis functions N_{span-p..span, p}(u) into `values`.
void basisFunctions(int span, double u, int degree, const double* knots, double* values);

/// A2.3: basis functions and derivatives up to order `order` (<= degree): `out[k * (degree + 1) + j]` is the
/// k-th derivative of N_{span-p+j, p} at u.
void basisFunctionDerivatives(int span, double u, int degree, int order, const double* knots, double* out);

}  // namespace arena
