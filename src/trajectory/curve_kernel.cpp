#include "curve_kernel.hpp"

namespace arena::detail {

// Compiled twice, for x86-64-v3 (AVX2: the loop vectorises four intervals at a time) and for the baseline
// (where GCC 12 leaves it scalar), and chosen at load time by the CPU.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#endif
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
