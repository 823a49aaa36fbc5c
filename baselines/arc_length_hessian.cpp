#include "baselines/arc_length_hessian.hpp"

#include <algorithm>
#include <cmath>

namespace smoothbench {

std::vector<double> bernsteinBasisDerivatives(int degree, double t) {
  const int n = degree;
  std::vector<double> lower(static_cast<size_t>(std::max(n, 1)), 0.0);  // B_{j,n−1}(t)
  lower[0] = 1.0;
  for (int m = 1; m <= n - 1; ++m) {  // raise B_{·,m−1} to B_{·,m} in place
    for (int j = m; j >= 0; --j) {
      const double from_left = j >= 1 ? t * lower[static_cast<size_t>(j - 1)] : 0.0;
      const double from_same = j <= m - 1 ? (1.0 - t) * lower[static_cast<size_t>(j)] : 0.0;
      lower[static_cast<size_t>(j)] = from_left + from_same;
    }
  }
  std::vector<double> derivative(static_cast<size_t>(n + 1), 0.0);
  if (n == 0) return derivative;
  for (int i = 0; i <= n; ++i) {
    const double left = i >= 1 ? lower[static_cast<size_t>(i - 1)] : 0.0;
    const double right = i <= n - 1 ? lower[static_cast<size_t>(i)] : 0.0;
    derivative[static_cast<size_t>(i)] = n * (left - right);
  }
  return derivative;
}

ArcLengthHessian::ArcLengthHessian(int degree, const QuadratureRule& rule) : rule_(&rule) {
  basis_derivative_.reserve(rule.nodes.size());
  for (double t : rule.nodes) basis_derivative_.push_back(bernsteinBasisDerivatives(degree, t));
}

Eigen::MatrixXd ArcLengthHessian::movableHessian(const ControlPoints& points,
                                                 const MovableCoordinates& layout,
                                                 double speed_floor) const {
  const int dim = layout.dim();
  const std::vector<int>& movable = layout.indices();
  const int count = static_cast<int>(movable.size());
  Eigen::MatrixXd hessian = Eigen::MatrixXd::Zero(layout.size(), layout.size());
  for (size_t q = 0; q < basis_derivative_.size(); ++q) {
    const std::vector<double>& b = basis_derivative_[q];
    Point velocity = Point::Zero(dim);
    for (size_t i = 0; i < b.size(); ++i) {
      velocity += b[i] * points.row(static_cast<Eigen::Index>(i)).transpose();
    }
    const double speed = velocity.norm();
    const Point u = speed > 0.0 ? Point(velocity / speed) : Point(Point::Zero(dim));
    const Eigen::MatrixXd projector = (Eigen::MatrixXd::Identity(dim, dim) - u * u.transpose()) *
                                      (rule_->weights[q] / std::max(speed, speed_floor));
    for (int k = 0; k < count; ++k) {
      const double bk = b[static_cast<size_t>(movable[static_cast<size_t>(k)])];
      for (int l = 0; l < count; ++l) {
        const double bl = b[static_cast<size_t>(movable[static_cast<size_t>(l)])];
        hessian.block(k * dim, l * dim, dim, dim) += (bk * bl) * projector;
      }
    }
  }
  return hessian;
}

double ArcLengthHessian::smoothedLength(const ControlPoints& points,
                                        const MovableCoordinates& layout, double epsilon,
                                        double* gradient, Eigen::MatrixXd* hessian) const {
  const int dim = layout.dim();
  const std::vector<int>& movable = layout.indices();
  const int count = static_cast<int>(movable.size());
  if (gradient) std::fill(gradient, gradient + layout.size(), 0.0);
  if (hessian) hessian->setZero(layout.size(), layout.size());
  const double epsilon_squared = epsilon * epsilon;
  double value = 0.0;
  for (size_t q = 0; q < basis_derivative_.size(); ++q) {
    const std::vector<double>& b = basis_derivative_[q];
    Point velocity = Point::Zero(dim);
    for (size_t i = 0; i < b.size(); ++i) {
      velocity += b[i] * points.row(static_cast<Eigen::Index>(i)).transpose();
    }
    const double s = std::sqrt(velocity.squaredNorm() + epsilon_squared);
    const double w = rule_->weights[q];
    value += w * s;
    if (gradient) {
      for (int k = 0; k < count; ++k) {
        const double bk = b[static_cast<size_t>(movable[static_cast<size_t>(k)])];
        for (int c = 0; c < dim; ++c) gradient[k * dim + c] += w * bk * velocity(c) / s;
      }
    }
    if (hessian) {
      const Eigen::MatrixXd block = (Eigen::MatrixXd::Identity(dim, dim) / s -
                                     velocity * velocity.transpose() / (s * s * s)) *
                                    w;
      for (int k = 0; k < count; ++k) {
        const double bk = b[static_cast<size_t>(movable[static_cast<size_t>(k)])];
        for (int l = 0; l <= k; ++l) {
          const double bl = b[static_cast<size_t>(movable[static_cast<size_t>(l)])];
          hessian->block(k * dim, l * dim, dim, dim) += (bk * bl) * block;
        }
      }
    }
  }
  if (hessian) {  // mirror the lower block triangle
    for (int k = 0; k < count; ++k) {
      for (int l = 0; l < k; ++l) {
        hessian->block(l * dim, k * dim, dim, dim) =
            hessian->block(k * dim, l * dim, dim, dim).transpose();
      }
    }
  }
  return value;
}

}  // namespace smoothbench
