#include "bench/verdicts/signed_rank.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace smoothbench {
namespace {

// Number of subsets of {1..n} with each sum s: the null distribution of W+ times 2^n. Counts stay
// below 2^50, exact in 64-bit integers.
std::vector<std::uint64_t> rankSumCounts(std::size_t n) {
  const std::size_t total = n * (n + 1) / 2;
  std::vector<std::uint64_t> counts(total + 1, 0);
  counts[0] = 1;
  for (std::size_t rank = 1; rank <= n; ++rank) {
    for (std::size_t s = total; s >= rank; --s) counts[s] += counts[s - rank];
  }
  return counts;
}

}  // namespace

double signedRankLowerTail(std::size_t n, double w) {
  const auto counts = rankSumCounts(n);
  const double patterns = std::ldexp(1.0, static_cast<int>(n));
  std::uint64_t below = 0;
  for (std::size_t s = 0; s < counts.size() && static_cast<double>(s) <= w + 1e-9; ++s) {
    below += counts[s];
  }
  return static_cast<double>(below) / patterns;
}

SignedRankResult wilcoxonSignedRank(const std::vector<double>& differences) {
  std::vector<double> d;
  for (const double x : differences) {
    if (x != 0.0) d.push_back(x);
  }
  SignedRankResult result;
  result.n = d.size();
  if (d.empty()) return result;
  std::vector<std::size_t> order(d.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return std::abs(d[a]) < std::abs(d[b]); });
  double tie_term = 0.0;  // Σ (t³ − t)
  bool ties = false;
  for (std::size_t first = 0; first < order.size();) {
    std::size_t last = first + 1;
    while (last < order.size() && std::abs(d[order[last]]) == std::abs(d[order[first]])) ++last;
    const double t = static_cast<double>(last - first);
    if (t > 1) ties = true;
    tie_term += t * t * t - t;
    const double rank = 0.5 * static_cast<double>(first + 1 + last);
    for (std::size_t i = first; i < last; ++i) {
      if (d[order[i]] > 0) result.w_plus += rank;
    }
    first = last;
  }
  const double n = static_cast<double>(result.n);
  if (result.n <= kExactSignedRankLimit && !ties) {
    result.exact = true;
    const double lower = signedRankLowerTail(result.n, result.w_plus);
    // P(W+ ≥ w) = P(W+ ≤ n(n+1)/2 − w) by the symmetry of the null distribution.
    const double upper = signedRankLowerTail(result.n, n * (n + 1) / 2 - result.w_plus);
    result.p = std::min(1.0, 2.0 * std::min(lower, upper));
    return result;
  }
  const double mean = n * (n + 1) / 4;
  const double variance = n * (n + 1) * (2 * n + 1) / 24 - tie_term / 48;
  if (!(variance > 0)) {
    result.p = 1.0;
    return result;
  }
  const double z = (result.w_plus - mean) / std::sqrt(variance);
  result.p = std::min(1.0, std::erfc(std::abs(z) / std::sqrt(2.0)));
  return result;
}

}  // namespace smoothbench
