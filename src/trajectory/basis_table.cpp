#include "arena/trajectory/basis_table.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <map>
#include <mutex>
#include <tuple>

#include "arena/core/error.hpp"
#include "arena/trajectory/basis.hpp"

namespace arena {

namespace {
constexpr int kEndSubdivision = 4;  // rows per end sample interval of BasisTable::uniform(with_knots)
}  // namespace

BasisTable::BasisTable(int control_points, int degree, std::vector<double> parameters)
    : BasisTable(clampedUniformKnots(control_points, degree), degree, std::move(parameters)) {}

BasisTable::BasisTable(std::vector<double> knots, int degree, std::vector<double> parameters)
    : control_points_(static_cast<int>(knots.size()) - degree - 1),
      degree_(degree),
      knots_(std::move(knots)),
      parameters_(std::move(parameters)) {
  require(degree >= 1 && degree <= 7, "degree", degree, "must be between 1 and 7");
  validateClampedKnots(knots_, control_points_, degree_, "knots");
  if (knots_ == clampedUniformKnots(control_points_, degree_)) uniform_spans_ = control_points_ - degree_;
  sample_rows_.resize(parameters_.size());
  for (std::size_t j = 0; j < parameters_.size(); ++j) sample_rows_[j] = static_cast<int>(j);
  const int p = degree_;
  first_.resize(parameters_.size());
  values_.resize(parameters_.size() * kOrders * (p + 1));
  double ders[kOrders * 8];
  for (std::size_t j = 0; j < parameters_.size(); ++j) {
    const double u = std::clamp(parameters_[j], knots_.front(), knots_.back());
    require(parameters_[j] == u, "basis parameter", parameters_[j], "must lie in the knot range");
    const int span = findSpan(control_points_ - 1, p, u, knots_.data());
    const int order = std::min(kOrders - 1, p);
    basisFunctionDerivatives(span, u, p, order, knots_.data(), ders);
    first_[j] = span - p;
    double* out = &values_[j * kOrders * (p + 1)];
    for (int k = 0; k < kOrders; ++k)
      for (int i = 0; i <= p; ++i) out[k * (p + 1) + i] = (k <= order) ? ders[k * (p + 1) + i] : 0.0;
  }
  // Blocks of kBlockRows rows, each over the window of control points its rows reach (rows are not required
  // to be sorted, but sorted rows give narrow windows: p + 1 or p + 2 control points where a span holds several
  // rows).
  const int rows = static_cast<int>(parameters_.size());
  for (int first_row = 0; first_row < rows; first_row += kBlockRows) {
    int lo = first_[first_row], hi = first_[first_row];
    for (int lane = 0; lane < kBlockRows; ++lane) {
      const int j = std::min(first_row + lane, rows - 1);
      lo = std::min(lo, first_[j]);
      hi = std::max(hi, first_[j]);
    }
    const int width = hi - lo + p + 1;
    block_first_.push_back(lo);
    block_width_.push_back(width);
    block_offset_.push_back(block_values_.size());
    block_values_.resize(block_values_.size() + static_cast<std::size_t>(width) * 3 * kBlockRows, 0.0);
    double* out = &block_values_[block_offset_.back()];
    for (int lane = 0; lane < kBlockRows; ++lane) {
      const int j = std::min(first_row + lane, rows - 1);
      const double* v = values(j);
      for (int i = 0; i <= p; ++i)
        for (int d = 0; d < 3; ++d) out[(3 * (first_[j] - lo + i) + d) * kBlockRows + lane] = v[d * (p + 1) + i];
    }
  }
  at_knot_.assign(parameters_.size(), 0);
  for (std::size_t j = 0; j < parameters_.size(); ++j)
    for (int i = p + 1; i < control_points_; ++i)
      if (parameters_[j] == knots_[i] && knots_[i] != knots_[i - 1]) at_knot_[j] = 1;
  // Power form per span: the k-th function's e-th Taylor coefficient at U_s is N^(e)(U_s) Δ^e / e!.
  power_basis_.assign(static_cast<std::size_t>(control_points_ - p) * (p + 1) * (p + 1), 0.0);
  std::vector<double> all_orders(static_cast<std::size_t>(p + 1) * (p + 1));
  for (int span = p; span < control_points_; ++span) {
    const double length = knots_[span + 1] - knots_[span];
    if (!(length > 0.0)) continue;
    basisFunctionDerivatives(span, knots_[span], p, p, knots_.data(), all_orders.data());
    double* M = &power_basis_[static_cast<std::size_t>(span - p) * (p + 1) * (p + 1)];
    double scale = 1.0;  // Δ^e / e!
    for (int e = 0; e <= p; ++e) {
      for (int k = 0; k <= p; ++k) M[k * (p + 1) + e] = all_orders[e * (p + 1) + k] * scale;
      scale *= length / (e + 1);
    }
  }
}

std::shared_ptr<const BasisTable> BasisTable::uniform(int control_points, int degree, int samples, bool with_knots) {
  require(samples >= 2, "samples", samples, "need at least 2 samples");
  static std::mutex mutex;
  static std::map<std::tuple<int, int, int, bool>, std::shared_ptr<const BasisTable>> cache;
  const auto key = std::make_tuple(control_points, degree, samples, with_knots);
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  std::vector<double> parameters(samples);
  for (int j = 0; j < samples; ++j) parameters[j] = static_cast<double>(j) / (samples - 1);
  parameters.back() = 1.0;
  std::vector<double> extra;
  if (with_knots) {
    // (No midpoints: the acceleration search models |a|² between rows from its exact slopes and splits the
    // intervals its rows do not resolve, so the midpoint rows it once needed only cost time.) The first and
    // last sample intervals are tabulated 4 times finer: from a standing start |a| rises from 0 and can peak
    // within a few thousandths of u (2.5 m/s² at u = 0.006 between rows at 0 and 0.02 on an env6 plan),
    // faster than a cubic between those two rows follows; and optimised curves often turn sharply there.
    for (int k = 1; k < kEndSubdivision; ++k) {
      const double step = static_cast<double>(k) / (kEndSubdivision * (samples - 1));
      extra.push_back(step);
      extra.push_back(1.0 - step);
    }
    const auto knots = clampedUniformKnots(control_points, degree);
    for (std::size_t i = degree + 1; i + degree + 1 < knots.size(); ++i) {
      if (knots[i] == knots[i - 1]) continue;
      extra.push_back(knots[i]);
      if (degree <= 2) extra.push_back(std::nextafter(knots[i], 0.0) - 1e-12);
    }
  }
  // Merge, keeping the rows of the uniform samples.
  std::vector<std::pair<double, int>> all;
  for (int j = 0; j < samples; ++j) all.emplace_back(parameters[j], j);
  for (double u : extra) all.emplace_back(u, -1);
  std::stable_sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<double> sorted;
  std::vector<int> rows(samples);
  for (const auto& [u, j] : all) {
    if (j >= 0) rows[j] = static_cast<int>(sorted.size());
    sorted.push_back(u);
  }
  parameters = std::move(sorted);
  auto table = std::make_shared<BasisTable>(control_points, degree, std::move(parameters));
  table->sample_rows_ = std::move(rows);
  cache.emplace(key, table);
  return table;
}

}  // namespace arena
