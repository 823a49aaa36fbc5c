// PLACEHOLDER: being written this session.
#include "solvers/quadrature.hpp"

#include <stdexcept>

namespace smoothbench {
const QuadratureRule& gaussLegendreRule(int, int) { throw std::logic_error("PLACEHOLDER"); }
QuadratureEstimate integrateAdaptive(const std::function<double(double)>&, double, double, double, double, int) { throw std::logic_error("PLACEHOLDER"); }
}  // namespace smoothbench
