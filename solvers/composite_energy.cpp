// PLACEHOLDER: being written this session.
#include "solvers/composite_energy.hpp"

#include <stdexcept>

namespace smoothbench {
Status validateWeights(const CompositeWeights&) { return Error{"PLACEHOLDER"}; }
Status solveCompositeInPlace(ControlPoints&, MovableMask, const CompositeWeights&) { return Error{"PLACEHOLDER"}; }
Expected<PreparedComposite> PreparedComposite::prepare(int, MovableMask, const CompositeWeights&) { return Error{"PLACEHOLDER"}; }
void PreparedComposite::apply(ControlPoints&) const {}
}  // namespace smoothbench
