// Point literals for tests: point(x, y), point(x, y, z), point({...}).
#pragma once

#include <initializer_list>

#include "solvers/types.hpp"

namespace smoothbench::testing {

inline Point point(std::initializer_list<double> values) {
  Point p(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double v : values) p(i++) = v;
  return p;
}
inline Point point(double x, double y) {
  return point({x, y});
}
inline Point point(double x, double y, double z) {
  return point({x, y, z});
}

}  // namespace smoothbench::testing
