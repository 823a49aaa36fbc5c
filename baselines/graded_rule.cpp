#include "baselines/graded_rule.hpp"

#include <cmath>
#include <vector>

namespace smoothbench {
namespace {

constexpr int kPointsPerPiece = 16;
constexpr int kGradedLevels = 6;  // geometric pieces [2^-(k+1), 2^-k]·½ per end, k = 1..6
constexpr int kMiddlePieces = 2;  // equal pieces on [¼, ½] (and on [½, ¾])

QuadratureRule buildRule() {
  std::vector<double> half{0.0};
  for (int k = kGradedLevels; k >= 1; --k) half.push_back(0.5 * std::ldexp(1.0, -k));
  for (int m = 1; m <= kMiddlePieces; ++m) half.push_back(0.25 + 0.25 * m / kMiddlePieces);
  std::vector<double> breakpoints = half;  // ends at ½
  for (int i = static_cast<int>(half.size()) - 2; i >= 0; --i) {
    breakpoints.push_back(1.0 - half[static_cast<size_t>(i)]);
  }
  const QuadratureRule& piece = gaussLegendreRule(kPointsPerPiece, 1);
  QuadratureRule rule;
  for (size_t p = 0; p + 1 < breakpoints.size(); ++p) {
    const double a = breakpoints[p];
    const double b = breakpoints[p + 1];
    for (size_t q = 0; q < piece.nodes.size(); ++q) {
      rule.nodes.push_back(a + (b - a) * piece.nodes[q]);
      rule.weights.push_back((b - a) * piece.weights[q]);
    }
  }
  return rule;
}

}  // namespace

const QuadratureRule& endGradedGaussLegendreRule() {
  static const QuadratureRule rule = buildRule();
  return rule;
}

}  // namespace smoothbench
