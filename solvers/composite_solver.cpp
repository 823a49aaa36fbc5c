// PLACEHOLDER: being written this session.
#include "solvers/composite_solver.hpp"

#include <stdexcept>

namespace smoothbench {
std::unique_ptr<Solver> makeCompositeSolver();
namespace {
class CompositeSolver final : public Solver {
 public:
  std::string_view name() const override { return "composite"; }
  std::string_view description() const override { return "PLACEHOLDER"; }
  const std::vector<ParamSpec>& parameters() const override { static const std::vector<ParamSpec> s; return s; }
 protected:
  Result solveImpl(const Problem&, const ParamValues&) const override { return Result::failure(SolveStatus::kUnsupported, "PLACEHOLDER"); }
};
}  // namespace
std::unique_ptr<Solver> makeCompositeSolver() { return std::make_unique<CompositeSolver>(); }
}  // namespace smoothbench
