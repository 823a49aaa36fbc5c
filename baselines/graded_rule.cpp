#include "baselines/graded_rule.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace smoothbench {
namespace {

constexpr int kPointsPerPiece = 16;
constexpr int kGradedLevels = 6;          // geometric pieces [2^-(k+1), 2^-k]·½ per end, k = 1..6
constexpr int kMiddlePieces = 2;          // equal pieces on [¼, ½] (and on [½, ¾])
constexpr double kShortestPiece = 1e-14;  // shorter pieces (rounding) are merged

std::vector<double> endGradedBreakpoints() {
  std::vector<double> half{0.0};
  for (int k = kGradedLevels; k >= 1; --k) half.push_back(0.5 * std::ldexp(1.0, -k));
  for (int m = 1; m <= kMiddlePieces; ++m) half.push_back(0.25 + 0.25 * m / kMiddlePieces);
  std::vector<double> breakpoints = half;  // ends at ½
  for (int i = static_cast<int>(half.size()) - 2; i >= 0; --i) {
    breakpoints.push_back(1.0 - half[static_cast<size_t>(i)]);
  }
  return breakpoints;
}

QuadratureRule ruleOnBreakpoints(const std::vector<double>& breakpoints) {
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
  static const QuadratureRule rule = ruleOnBreakpoints(endGradedBreakpoints());
  return rule;
}

QuadratureRule curveAdaptedGaussLegendreRule(const std::function<double(double)>& f,
                                             double tolerance, int max_pieces) {
  const QuadratureRule& piece = gaussLegendreRule(kPointsPerPiece, 1);
  auto integrate = [&](double a, double b) {
    double sum = 0.0;
    for (size_t q = 0; q < piece.nodes.size(); ++q) {
      sum += piece.weights[q] * f(a + (b - a) * piece.nodes[q]);
    }
    return sum * (b - a);
  };
  struct Piece {
    double a;
    double b;
    double whole;
  };
  const std::vector<double> start = endGradedBreakpoints();
  std::vector<Piece> pending;
  for (size_t p = start.size() - 1; p-- > 0;) {  // reversed: the stack pops from the left
    pending.push_back({start[p], start[p + 1], integrate(start[p], start[p + 1])});
  }
  std::vector<double> breakpoints{0.0};
  int pieces = static_cast<int>(pending.size());
  while (!pending.empty()) {
    const Piece current = pending.back();
    pending.pop_back();
    const double mid = 0.5 * (current.a + current.b);
    const double left = integrate(current.a, mid);
    const double right = integrate(mid, current.b);
    const bool resolved = std::abs(left + right - current.whole) <= tolerance;
    if (resolved || pieces >= max_pieces || current.b - current.a < kShortestPiece ||
        !(mid > current.a && mid < current.b)) {
      breakpoints.push_back(current.b);
      continue;
    }
    ++pieces;
    pending.push_back({mid, current.b, right});
    pending.push_back({current.a, mid, left});
  }
  return ruleOnBreakpoints(breakpoints);
}

}  // namespace smoothbench
