// PLACEHOLDER: being written this session.
#include "solvers/exact_functionals.hpp"

#include <stdexcept>

namespace smoothbench {
QuadratureEstimate arcLength(const BezierCurve&) { throw std::logic_error("PLACEHOLDER"); }
QuadratureEstimate bendingEnergy(const BezierCurve&) { throw std::logic_error("PLACEHOLDER"); }
QuadratureEstimate totalCurvature(const BezierCurve&) { throw std::logic_error("PLACEHOLDER"); }
double arcLengthFixed(const ControlPoints&, const QuadratureRule&, ControlPoints*) { throw std::logic_error("PLACEHOLDER"); }
double bendingEnergyFixed(const ControlPoints&, const QuadratureRule&, ControlPoints*) { throw std::logic_error("PLACEHOLDER"); }
}  // namespace smoothbench
