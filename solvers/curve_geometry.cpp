// PLACEHOLDER: being written this session.
#include "solvers/curve_geometry.hpp"

#include <stdexcept>

namespace smoothbench {
double curvatureAt(const BezierCurve&, double) { throw std::logic_error("PLACEHOLDER"); }
double speedAt(const BezierCurve&, double) { throw std::logic_error("PLACEHOLDER"); }
CurveExtremum maxCurvature(const BezierCurve&) { throw std::logic_error("PLACEHOLDER"); }
CurveExtremum minSpeed(const BezierCurve&) { throw std::logic_error("PLACEHOLDER"); }
}  // namespace smoothbench
