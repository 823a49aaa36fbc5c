#include "bench/cli/solver_options.hpp"

#include <CLI/CLI.hpp>
#include <utility>

#include "baselines/builtin_solvers.hpp"
#include "bench/external/external_solver.hpp"

namespace smoothbench {
namespace {

EmbeddedSolvers& embeddedSolvers() {
  static EmbeddedSolvers add;
  return add;
}

}  // namespace

void setEmbeddedSolvers(EmbeddedSolvers add) {
  embeddedSolvers() = std::move(add);
}

void addExternalOption(CLI::App* command, std::vector<std::string>& files) {
  command
      ->add_option("--external", files,
                   "Manifest of an external solver (JSON: name, description, command, "
                   "parameters), repeatable; see baselines/README.md, \"Adding a baseline in "
                   "any language\"")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

Expected<std::unique_ptr<SolverRegistry>> makeSolverRegistry(
    const std::vector<std::string>& files) {
  auto registry = std::make_unique<SolverRegistry>();
  registerBuiltinSolvers(*registry);
  if (embeddedSolvers()) {
    if (auto status = embeddedSolvers()(*registry); !status) return Error{status.error()};
  }
  if (auto status = registerExternalSolvers(files, *registry); !status) {
    return Error{"--external " + status.error()};
  }
  return registry;
}

}  // namespace smoothbench
