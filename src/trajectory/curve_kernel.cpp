#include "trajectory/curve_kernel.hpp"
#include "core/target_clones.hpp"

namespace arena::detail {

// Four rows at once, one per vector lane (BasisTable's blocks): the products over a block's window of control
// points, then A4.2 and the acceleration per lane. Cloned per instruction set (ARENA_TARGET_CLONES). The vector
// types here and in rowSlopeOfDegree stay because the plan is slower by more than 2 % with plain loops over the
// lanes in their place (bench/bench_plan under taskset -c 1, the two builds in turn);
// tests/trajectory/test_curve_kernel.cpp holds the rows to the plain computation, row by row.
ARENA_TARGET_CLONES
double tabulateRows(const BasisTable& table, const double* H, double speed_floor, double stop_above2,
                    const TabulatedRows& s) {
  constexpr int L = BasisTable::kBlockRows;
  static_assert(L == 4, "the lanes are 4 doubles");
  typedef double v4 __attribute__((vector_size(32)));
  // (Loads and stores by memcpy: no function returns a vector, whose ABI differs between the clones.)
  const auto store = [](double* p, const v4& v) { std::memcpy(p, &v, sizeof v); };
  const int M = table.size();
  const v4 zero = {0.0, 0.0, 0.0, 0.0}, floor = zero + speed_floor, stop = zero + stop_above2;
  v4 max_acc2 = zero;
  for (int b = 0, j = 0; j < M; ++b, j += L) {
    const double* B = table.blockValues(b);
    const double* h = H + 5 * table.blockFirst(b);
    // A[d] = Σ_k N^(d)_k (w x, w y, w z, w v, w)_k, one row per lane: (w x, w y, w z), then (w v, w), so
    // that the accumulators, the basis values and a broadcast fit in the 16 vector registers.
    v4 A[3][5];
    const int width = table.blockWidth(b);
    const auto accumulate = [&](int c_begin, int c_end) {
      for (int d = 0; d < 3; ++d)
        for (int c = c_begin; c < c_end; ++c) A[d][c] = zero;
      const double* hk = h;
      const double* Bk = B;
      for (int k = 0; k < width; ++k, hk += 5, Bk += 3 * L) {
        v4 b0, b1, b2;
        std::memcpy(&b0, Bk, sizeof b0);
        std::memcpy(&b1, Bk + L, sizeof b1);
        std::memcpy(&b2, Bk + 2 * L, sizeof b2);
        for (int c = c_begin; c < c_end; ++c) {
          const v4 hc = {hk[c], hk[c], hk[c], hk[c]};
          A[0][c] += b0 * hc;
          A[1][c] += b1 * hc;
          A[2][c] += b2 * hc;
        }
      }
    };
    accumulate(0, 3);
    accumulate(3, 5);
    // A4.2: C = A0 / w, C' = (A1 - w' C) / w, C'' = (A2 - 2 w' C' - w'' C) / w.
    const v4 inv_w = 1.0 / A[0][4], dw = A[1][4] * inv_w, ddw = A[2][4] * inv_w;
    v4 C[4], D1[4], D2[4];
    for (int c = 0; c < 4; ++c) {
      C[c] = A[0][c] * inv_w;
      D1[c] = A[1][c] * inv_w - dw * C[c];
      D2[c] = A[2][c] * inv_w - (2.0 * dw) * D1[c] - ddw * C[c];
    }
    const v4 sigma2 = D1[0] * D1[0] + D1[1] * D1[1] + D1[2] * D1[2];
    const v4 cx = D1[1] * D2[2] - D1[2] * D2[1], cy = D1[2] * D2[0] - D1[0] * D2[2],
             cz = D1[0] * D2[1] - D1[1] * D2[0];
    // pathAccelerationSquaredNorm per lane (0 where |P'| = 0).
    const v4 inv_sigma2 = 1.0 / sigma2, V = C[3] > floor ? C[3] : floor;
    const v4 beta = V * V * inv_sigma2;
    v4 acc2 = (C[3] * C[3] * D1[3] * D1[3] + beta * beta * (cx * cx + cy * cy + cz * cz)) * inv_sigma2;
    acc2 = sigma2 > zero ? acc2 : zero;
    store(s.sigma2 + j, sigma2);
    store(s.g + j, D1[0] * D2[0] + D1[1] * D2[1] + D1[2] * D2[2]);
    store(s.second2 + j, D2[0] * D2[0] + D2[1] * D2[1] + D2[2] * D2[2]);
    store(s.acc2 + j, acc2);
    for (int c = 0; c < 4; ++c) store(s.curve[c] + j, C[c]);
    max_acc2 = max_acc2 < acc2 ? acc2 : max_acc2;
    const auto above = acc2 > stop;
    if (__builtin_expect((above[0] | above[1] | above[2] | above[3]) != 0, 0)) {
      // The rows' largest |a|² up to the first one above the threshold.
      double largest = 0.0;
      for (int r = 0; r < j; ++r) largest = std::max(largest, s.acc2[r]);
      for (int r = j; r < j + L; ++r) {
        largest = std::max(largest, s.acc2[r]);
        if (s.acc2[r] > stop_above2) break;
      }
      return largest;
    }
  }
  double largest = 0.0;
  for (int lane = 0; lane < L; ++lane) largest = std::max(largest, max_acc2[lane]);
  return largest;
}

// Cloned per instruction set (ARENA_TARGET_CLONES: the vector builds take four intervals at a time; GCC 12
// leaves the baseline scalar).
ARENA_TARGET_CLONES
void markQuietIntervals(const AccelerationRows& rows, double slope_above2) {
  const int M = rows.count;
  const double* u = rows.u;
  const double* acc2 = rows.acc2;
  const double* sigma2 = rows.sigma2;
  const double* g = rows.g;
  const double* second2 = rows.second2;
  unsigned char* quiet = rows.quiet;
  for (int j = 0; j + 1 < M; ++j) {
    const double h = u[j + 1] - u[j];
    const double h2 = h * h;
    const bool unresolved = unresolvedAt(h2, sigma2[j], second2[j]) | unresolvedAt(h2, sigma2[j + 1], second2[j + 1]);
    const bool high = std::max(acc2[j], acc2[j + 1]) >= slope_above2;
    const bool dip = dipPossible(sigma2[j], sigma2[j + 1], 2.0 * g[j], 2.0 * g[j + 1], h);
    quiet[j] = !(h > 0.0) | !(unresolved | high | dip);
  }
}

}  // namespace arena::detail
