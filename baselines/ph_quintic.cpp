// PLACEHOLDER (being written this session): ph-quintic is not implemented yet.
#include <memory>

#include "solvers/solver.hpp"

namespace smoothbench {
namespace {

class PhQuinticSolver final : public Solver {
 public:
  std::string_view name() const override { return "ph-quintic"; }
  std::string_view description() const override { return "not implemented yet"; }
  const std::vector<ParamSpec>& parameters() const override {
    static const std::vector<ParamSpec> specs;
    return specs;
  }

 protected:
  Result solveImpl(const Problem&, const ParamValues&) const override {
    return Result::failure(SolveStatus::kUnsupported, "ph-quintic is not implemented yet");
  }
};

}  // namespace

std::unique_ptr<Solver> makePhQuinticSolver() { return std::make_unique<PhQuinticSolver>(); }

}  // namespace smoothbench
