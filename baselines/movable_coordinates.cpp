#include "baselines/movable_coordinates.hpp"

#include <algorithm>

namespace smoothbench {

MovableCoordinates::MovableCoordinates(int degree, int dim, MovableMask movable) : dim_(dim) {
  for (int i = 0; i <= degree; ++i) {
    if ((movable >> i) & 1u) indices_.push_back(i);
  }
}

std::vector<double> MovableCoordinates::gather(const ControlPoints& points) const {
  std::vector<double> x;
  x.reserve(static_cast<size_t>(size()));
  for (int i : indices_) {
    for (int c = 0; c < dim_; ++c) x.push_back(points(i, c));
  }
  return x;
}

void MovableCoordinates::scatter(const double* x, ControlPoints& points) const {
  for (size_t k = 0; k < indices_.size(); ++k) {
    for (int c = 0; c < dim_; ++c) points(indices_[k], c) = x[k * static_cast<size_t>(dim_) + c];
  }
}

void MovableCoordinates::gatherGradient(const ControlPoints& gradient, double* out) const {
  for (size_t k = 0; k < indices_.size(); ++k) {
    for (int c = 0; c < dim_; ++c)
      out[k * static_cast<size_t>(dim_) + c] = gradient(indices_[k], c);
  }
}

double fixedPointScale(const BezierTemplate& bezier) {
  double scale = 0.0;
  for (int i = 0; i <= bezier.degree(); ++i) {
    if (bezier.isMovable(i)) continue;
    for (int j = i + 1; j <= bezier.degree(); ++j) {
      if (bezier.isMovable(j)) continue;
      scale = std::max(scale, (bezier.points.row(i) - bezier.points.row(j)).norm());
    }
  }
  return scale > 0.0 ? scale : 1.0;
}

}  // namespace smoothbench
