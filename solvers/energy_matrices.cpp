// PLACEHOLDER: being written this session.
#include "solvers/energy_matrices.hpp"

#include <stdexcept>

namespace smoothbench {
const EnergyMatrix& energyMatrix(int, int) { throw std::logic_error("PLACEHOLDER energyMatrix"); }
double internalEnergy(const ControlPoints&, int) { throw std::logic_error("PLACEHOLDER internalEnergy"); }
}  // namespace smoothbench
