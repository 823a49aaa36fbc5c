// PLACEHOLDER (being written this session): dubins is not implemented yet.
#include <memory>

#include "solvers/solver.hpp"

namespace smoothbench {
namespace {

class DubinsSolver final : public Solver {
 public:
  std::string_view name() const override { return "dubins"; }
  std::string_view description() const override { return "not implemented yet"; }
  const std::vector<ParamSpec>& parameters() const override {
    static const std::vector<ParamSpec> specs;
    return specs;
  }

 protected:
  Result solveImpl(const Problem&, const ParamValues&) const override {
    return Result::failure(SolveStatus::kUnsupported, "dubins is not implemented yet");
  }
};

}  // namespace

std::unique_ptr<Solver> makeDubinsSolver() { return std::make_unique<DubinsSolver>(); }

}  // namespace smoothbench
