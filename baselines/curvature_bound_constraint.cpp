#include "baselines/curvature_bound_constraint.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>

#include "baselines/arc_length_hessian.hpp"

namespace smoothbench {
namespace {

// B_{j,m}(t), j = 0..m, by the de Casteljau-style recurrence (no powers, exact zeros at the ends).
std::vector<double> bernsteinBasis(int m, double t) {
  std::vector<double> basis(static_cast<size_t>(m + 1), 0.0);
  basis[0] = 1.0;
  for (int k = 1; k <= m; ++k) {
    for (int j = k; j >= 0; --j) {
      const double from_left = j >= 1 ? t * basis[static_cast<size_t>(j - 1)] : 0.0;
      const double from_same = j <= k - 1 ? (1.0 - t) * basis[static_cast<size_t>(j)] : 0.0;
      basis[static_cast<size_t>(j)] = from_left + from_same;
    }
  }
  return basis;
}

}  // namespace

std::vector<double> bernsteinBasisSecondDerivatives(int degree, double t) {
  const int n = degree;
  std::vector<double> second(static_cast<size_t>(std::max(n, 0) + 1), 0.0);
  if (n < 2) return second;
  const std::vector<double> lower = bernsteinBasis(n - 2, t);
  auto at = [&](int j) { return j >= 0 && j <= n - 2 ? lower[static_cast<size_t>(j)] : 0.0; };
  const double factor = static_cast<double>(n) * static_cast<double>(n - 1);
  for (int i = 0; i <= n; ++i) {
    second[static_cast<size_t>(i)] = factor * (at(i - 2) - 2.0 * at(i - 1) + at(i));
  }
  return second;
}

CurvatureBoundConstraint::CurvatureBoundConstraint(int degree, double t)
    : t_(t),
      first_(bernsteinBasisDerivatives(degree, t)),
      second_(bernsteinBasisSecondDerivatives(degree, t)) {}

bool CurvatureBoundConstraint::isConstant(const MovableCoordinates& layout) const {
  for (int i : layout.indices()) {
    if (first_[static_cast<size_t>(i)] != 0.0 || second_[static_cast<size_t>(i)] != 0.0) {
      return false;
    }
  }
  return true;
}

Point CurvatureBoundConstraint::velocity(const ControlPoints& points) const {
  Point a = Point::Zero(points.cols());
  for (size_t i = 0; i < first_.size(); ++i) {
    a += first_[i] * points.row(static_cast<Eigen::Index>(i)).transpose();
  }
  return a;
}

double CurvatureBoundConstraint::evaluate(const ControlPoints& points,
                                          const MovableCoordinates& layout, double kappa_squared,
                                          double* gradient, Eigen::MatrixXd* hessian) const {
  const int dim = layout.dim();
  const Point a = velocity(points);
  Point c = Point::Zero(dim);
  for (size_t i = 0; i < second_.size(); ++i) {
    c += second_[i] * points.row(static_cast<Eigen::Index>(i)).transpose();
  }
  const double aa = a.squaredNorm();
  if (!(aa > 0.0)) return std::numeric_limits<double>::infinity();
  const double cc = c.squaredNorm();
  const double ac = a.dot(c);
  double cross_squared;
  if (dim == 2) {
    const double cross = a(0) * c(1) - a(1) * c(0);
    cross_squared = cross * cross;
  } else {
    cross_squared = Eigen::Vector3d(a).cross(Eigen::Vector3d(c)).squaredNorm();
  }
  const double w = 1.0 / (aa * aa * aa);
  const double value = cross_squared * w / kappa_squared - 1.0;
  if (!gradient && !hessian) return value;

  const Point n_a = 2.0 * cc * a - 2.0 * ac * c;
  const Point n_c = 2.0 * aa * c - 2.0 * ac * a;
  const Point w_a = (-6.0 * w / aa) * a;
  const std::vector<int>& movable = layout.indices();
  const int count = static_cast<int>(movable.size());
  if (gradient) {
    const Point h_a = (w * n_a + cross_squared * w_a) / kappa_squared;
    const Point h_c = (w * n_c) / kappa_squared;
    for (int k = 0; k < count; ++k) {
      const double b1 = first_[static_cast<size_t>(movable[static_cast<size_t>(k)])];
      const double b2 = second_[static_cast<size_t>(movable[static_cast<size_t>(k)])];
      for (int d = 0; d < dim; ++d) gradient[k * dim + d] = b1 * h_a(d) + b2 * h_c(d);
    }
  }
  if (hessian) {
    // dim × dim blocks on the stack (no allocation per block).
    using Block = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxDim, kMaxDim>;
    const Block identity = Block::Identity(dim, dim);
    const Block n_aa = 2.0 * cc * identity - 2.0 * c * c.transpose();
    const Block n_ac = 4.0 * a * c.transpose() - 2.0 * c * a.transpose() - 2.0 * ac * identity;
    const Block n_cc = 2.0 * aa * identity - 2.0 * a * a.transpose();
    const Block w_aa = (-6.0 * w / aa) * identity + (48.0 * w / (aa * aa)) * (a * a.transpose());
    const Block h_aa =
        (w * n_aa + n_a * w_a.transpose() + w_a * n_a.transpose() + cross_squared * w_aa) /
        kappa_squared;
    const Block h_ac = (w * n_ac + w_a * n_c.transpose()) / kappa_squared;
    const Block h_cc = (w * n_cc) / kappa_squared;
    hessian->setZero(layout.size(), layout.size());
    for (int k = 0; k < count; ++k) {
      const double b1k = first_[static_cast<size_t>(movable[static_cast<size_t>(k)])];
      const double b2k = second_[static_cast<size_t>(movable[static_cast<size_t>(k)])];
      for (int l = 0; l < count; ++l) {
        const double b1l = first_[static_cast<size_t>(movable[static_cast<size_t>(l)])];
        const double b2l = second_[static_cast<size_t>(movable[static_cast<size_t>(l)])];
        hessian->block(k * dim, l * dim, dim, dim) = (b1k * b1l) * h_aa + (b1k * b2l) * h_ac +
                                                     (b2k * b1l) * h_ac.transpose() +
                                                     (b2k * b2l) * h_cc;
      }
    }
  }
  return value;
}

}  // namespace smoothbench
