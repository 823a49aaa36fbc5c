#include "solvers/bezier.hpp"

#include <cassert>

namespace smoothbench {

BezierCurve::BezierCurve(const ControlPoints& points) : points_(points) {
  assert(points_.rows() >= 1 && points_.rows() <= kMaxDegree + 1);
  assert(points_.cols() == 2 || points_.cols() == 3);
}

BezierCurve::BezierCurve(ControlPoints&& points) : points_(std::move(points)) {
  assert(points_.rows() >= 1 && points_.rows() <= kMaxDegree + 1);
  assert(points_.cols() == 2 || points_.cols() == 3);
}

Point BezierCurve::evaluate(double t) const {
  const int n = degree();
  // de Casteljau on a local copy: n(n+1)/2 convex combinations, stable on [0, 1].
  ControlPoints work = points_;
  const double s = 1.0 - t;
  for (int level = 1; level <= n; ++level) {
    for (int i = 0; i <= n - level; ++i) work.row(i) = s * work.row(i) + t * work.row(i + 1);
  }
  return work.row(0).transpose();
}

BezierCurve BezierCurve::hodograph(int order) const {
  const int n = degree();
  if (order <= 0) return *this;
  if (order > n) return BezierCurve(ControlPoints::Zero(1, dim()));
  ControlPoints diff = points_;
  for (int level = 1; level <= order; ++level) {
    for (int i = 0; i <= n - level; ++i) diff.row(i) = diff.row(i + 1) - diff.row(i);
  }
  ControlPoints out = fallingFactorial(n, order) * diff.topRows(n - order + 1);
  return BezierCurve(std::move(out));
}

Point BezierCurve::derivative(double t, int order) const {
  if (order == 0) return evaluate(t);
  return hodograph(order).evaluate(t);
}

std::pair<BezierCurve, BezierCurve> BezierCurve::split(double t) const {
  const int n = degree();
  ControlPoints left(n + 1, dim());
  ControlPoints right(n + 1, dim());
  ControlPoints work = points_;
  const double s = 1.0 - t;
  left.row(0) = work.row(0);
  right.row(n) = work.row(n);
  for (int level = 1; level <= n; ++level) {
    for (int i = 0; i <= n - level; ++i) work.row(i) = s * work.row(i) + t * work.row(i + 1);
    left.row(level) = work.row(0);
    right.row(n - level) = work.row(n - level);
  }
  return {BezierCurve(std::move(left)), BezierCurve(std::move(right))};
}

BezierCurve BezierCurve::elevated() const {
  const int n = degree();
  assert(n < kMaxDegree);
  ControlPoints out(n + 2, dim());
  out.row(0) = points_.row(0);
  out.row(n + 1) = points_.row(n);
  for (int i = 1; i <= n; ++i) {
    const double a = static_cast<double>(i) / (n + 1);
    out.row(i) = a * points_.row(i - 1) + (1.0 - a) * points_.row(i);
  }
  return BezierCurve(std::move(out));
}

Point BezierCurve::startDerivative(int order) const {
  const int n = degree();
  if (order == 0) return startPoint();
  if (order > n) return Point::Zero(dim());
  // Δ^k p_0 = Σ_j (−1)^(k−j) C(k, j) p_j
  Point sum = Point::Zero(dim());
  for (int j = 0; j <= order; ++j) {
    const double sign = ((order - j) % 2 == 0) ? 1.0 : -1.0;
    sum += sign * binomial(order, j) * controlPoint(j);
  }
  return fallingFactorial(n, order) * sum;
}

Point BezierCurve::endDerivative(int order) const {
  const int n = degree();
  if (order == 0) return endPoint();
  if (order > n) return Point::Zero(dim());
  // Δ^k p_{n−k} = Σ_j (−1)^(k−j) C(k, j) p_{n−k+j}
  Point sum = Point::Zero(dim());
  for (int j = 0; j <= order; ++j) {
    const double sign = ((order - j) % 2 == 0) ? 1.0 : -1.0;
    sum += sign * binomial(order, j) * controlPoint(n - order + j);
  }
  return fallingFactorial(n, order) * sum;
}

double fallingFactorial(int n, int k) {
  double product = 1.0;
  for (int i = 0; i < k; ++i) product *= static_cast<double>(n - i);
  return product;
}

double binomial(int n, int k) {
  if (k < 0 || k > n) return 0.0;
  if (k > n - k) k = n - k;
  double result = 1.0;
  for (int i = 1; i <= k; ++i) result = result * static_cast<double>(n - k + i) / i;
  return result;
}

}  // namespace smoothbench
