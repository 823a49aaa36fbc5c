// The solvers a command can use: the built-in ones plus external solvers registered by
// `--external FILE` manifests (bench/external/), shared by run, solve and list.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "solvers/expected.hpp"
#include "solvers/solver_registry.hpp"

namespace CLI {
class App;
}

namespace smoothbench {

/// Adds the repeatable option `--external FILE` to `command`, collecting into `files`.
void addExternalOption(CLI::App* command, std::vector<std::string>& files);

/// Adds the solvers of the program that embeds the commands (the Python module's
/// register_solver) to a registry; an error names the solver that could not be added.
using EmbeddedSolvers = std::function<Status(SolverRegistry& registry)>;
/// Makes every later makeSolverRegistry add `add`'s solvers after the built-in ones (empty: none,
/// as in the smoothbench executable).
void setEmbeddedSolvers(EmbeddedSolvers add);

/// The built-in solvers, the embedded ones (setEmbeddedSolvers), then one per manifest in `files`
/// (in the given order). Error: the first manifest that cannot be read or whose name is taken,
/// naming the file and field.
Expected<std::unique_ptr<SolverRegistry>> makeSolverRegistry(const std::vector<std::string>& files);

}  // namespace smoothbench
