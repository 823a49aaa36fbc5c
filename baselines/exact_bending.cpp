// PLACEHOLDER (being written this session): exact-bending is not implemented yet.
#include <memory>

#include "solvers/solver.hpp"

namespace smoothbench {
namespace {

class ExactBendingSolver final : public Solver {
 public:
  std::string_view name() const override { return "exact-bending"; }
  std::string_view description() const override { return "not implemented yet"; }
  const std::vector<ParamSpec>& parameters() const override {
    static const std::vector<ParamSpec> specs;
    return specs;
  }

 protected:
  Result solveImpl(const Problem&, const ParamValues&) const override {
    return Result::failure(SolveStatus::kUnsupported, "exact-bending is not implemented yet");
  }
};

}  // namespace

std::unique_ptr<Solver> makeExactBendingSolver() { return std::make_unique<ExactBendingSolver>(); }

}  // namespace smoothbench
