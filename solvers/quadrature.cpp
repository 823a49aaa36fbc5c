#include "solvers/quadrature.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <numbers>
#include <queue>
#include <utility>

namespace smoothbench {
namespace {

// P_n(x) and P_n'(x) by the three-term recurrence (n ≥ 1, |x| < 1).
struct LegendreValue {
  double p;
  double derivative;
};
LegendreValue legendre(int n, double x) {
  double p_previous = 1.0;
  double p = x;
  for (int k = 2; k <= n; ++k) {
    const double p_next = ((2.0 * k - 1.0) * x * p - (k - 1.0) * p_previous) / k;
    p_previous = p;
    p = p_next;
  }
  return {p, n * (x * p - p_previous) / (x * x - 1.0)};
}

// Gauss–Legendre nodes and weights on [−1, 1]: Newton on P_points from the Chebyshev-like guess
// cos(π(i + 3/4)/(points + 1/2)).
void gaussLegendreOnSymmetricInterval(int points, std::vector<double>& nodes,
                                      std::vector<double>& weights) {
  nodes.assign(static_cast<size_t>(points), 0.0);
  weights.assign(static_cast<size_t>(points), 0.0);
  for (int i = 0; i < points; ++i) {
    double x = std::cos(std::numbers::pi * (i + 0.75) / (points + 0.5));
    for (int iteration = 0; iteration < 100; ++iteration) {
      const LegendreValue value = legendre(points, x);
      const double step = value.p / value.derivative;
      x -= step;
      if (std::abs(step) <= 1e-16) break;
    }
    const double derivative = legendre(points, x).derivative;  // at the converged node
    nodes[static_cast<size_t>(i)] = x;
    weights[static_cast<size_t>(i)] = 2.0 / ((1.0 - x * x) * derivative * derivative);
  }
}

QuadratureRule makeCompositeRule(int points, int intervals) {
  std::vector<double> x;
  std::vector<double> w;
  gaussLegendreOnSymmetricInterval(points, x, w);
  QuadratureRule rule;
  rule.nodes.reserve(static_cast<size_t>(points * intervals));
  rule.weights.reserve(static_cast<size_t>(points * intervals));
  const double h = 1.0 / intervals;
  for (int j = 0; j < intervals; ++j) {
    const double left = j * h;
    // Ascending order in t: the Newton guesses run from +1 down to −1.
    for (int i = points - 1; i >= 0; --i) {
      rule.nodes.push_back(left + 0.5 * h * (x[static_cast<size_t>(i)] + 1.0));
      rule.weights.push_back(0.5 * h * w[static_cast<size_t>(i)]);
    }
  }
  return rule;
}

// Kronrod 15-point extension of the 7-point Gauss rule on [−1, 1] (abscissae ≥ 0, descending;
// the odd entries are the Gauss nodes). Standard published constants.
constexpr double kKronrodNodes[8] = {
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.000000000000000000000000000000000};
constexpr double kKronrodWeights[8] = {
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr double kGaussWeights[4] = {
    0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
    0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

struct Piece {
  double a = 0.0;
  double b = 0.0;
  double value = 0.0;
  double error = 0.0;
  bool operator<(const Piece& other) const { return error < other.error; }
};

Piece kronrod15(const std::function<double(double)>& f, double a, double b) {
  const double center = 0.5 * (a + b);
  const double half = 0.5 * (b - a);
  const double f_center = f(center);
  double kronrod = kKronrodWeights[7] * f_center;
  double gauss = kGaussWeights[3] * f_center;
  for (int i = 0; i < 7; ++i) {
    const double dx = half * kKronrodNodes[i];
    const double sum = f(center - dx) + f(center + dx);
    kronrod += kKronrodWeights[i] * sum;
    if (i % 2 == 1) gauss += kGaussWeights[i / 2] * sum;
  }
  return Piece{a, b, half * kronrod, std::abs(half * (kronrod - gauss))};
}

}  // namespace

const GaussKronrod15& gaussKronrod15() {
  static const GaussKronrod15 rule = [] {
    GaussKronrod15 r{};
    for (int i = 0; i < 7; ++i) {  // kKronrodNodes descend from the largest abscissa
      r.nodes[i] = -kKronrodNodes[i];
      r.nodes[14 - i] = kKronrodNodes[i];
      r.kronrod[i] = r.kronrod[14 - i] = kKronrodWeights[i];
      const double gauss = i % 2 == 1 ? kGaussWeights[i / 2] : 0.0;
      r.gauss[i] = r.gauss[14 - i] = gauss;
    }
    r.nodes[7] = 0.0;
    r.kronrod[7] = kKronrodWeights[7];
    r.gauss[7] = kGaussWeights[3];
    return r;
  }();
  return rule;
}

const QuadratureRule& gaussLegendreRule(int points, int intervals) {
  // Rules live for the whole program, so the returned references stay valid.
  static std::mutex mutex;
  static std::map<std::pair<int, int>, std::unique_ptr<QuadratureRule>> cache;
  if (points < 1) points = 1;
  if (intervals < 1) intervals = 1;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[{points, intervals}];
  if (!slot) slot = std::make_unique<QuadratureRule>(makeCompositeRule(points, intervals));
  return *slot;
}

QuadratureEstimate integrateAdaptive(const std::function<double(double)>& f, double a, double b,
                                     double relative_tolerance, double absolute_tolerance,
                                     int max_subintervals) {
  QuadratureEstimate estimate;
  if (a == b) return estimate;
  std::priority_queue<Piece> pieces;  // worst error on top
  Piece first = kronrod15(f, a, b);
  estimate.evaluations = 15;
  double value = first.value;
  double error = first.error;
  pieces.push(first);
  int count = 1;
  while (count < max_subintervals) {
    const double tolerance = std::max(absolute_tolerance, relative_tolerance * std::abs(value));
    if (error <= tolerance || !std::isfinite(value)) break;
    const Piece worst = pieces.top();
    const double middle = 0.5 * (worst.a + worst.b);
    // Stop when the interval cannot be halved in floating point any more.
    if (!(middle > worst.a && middle < worst.b)) break;
    pieces.pop();
    const Piece left = kronrod15(f, worst.a, middle);
    const Piece right = kronrod15(f, middle, worst.b);
    estimate.evaluations += 30;
    value += left.value + right.value - worst.value;
    error += left.error + right.error - worst.error;
    pieces.push(left);
    pieces.push(right);
    ++count;
  }
  // Re-sum from the pieces so the running updates leave no cancellation error behind.
  value = 0.0;
  error = 0.0;
  while (!pieces.empty()) {
    value += pieces.top().value;
    error += pieces.top().error;
    pieces.pop();
  }
  estimate.value = value;
  estimate.error_estimate = error;
  return estimate;
}

}  // namespace smoothbench
