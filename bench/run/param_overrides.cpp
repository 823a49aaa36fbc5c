#include "bench/run/param_overrides.hpp"

#include <fmt/format.h>

#include <string>

namespace smoothbench {
namespace {

struct SolverAssignment {
  const Solver* solver = nullptr;
  std::string param;
  std::string value_text;
};

// "SOLVER.PARAM=VALUE" split at the first '.' (solver names have none) and the first '='.
Expected<SolverAssignment> splitAssignment(const SolverRegistry& registry, std::string_view text,
                                           std::string_view example) {
  const auto eq = text.find('=');
  const auto dot = text.substr(0, eq).find('.');
  if (eq == std::string_view::npos || dot == std::string_view::npos || dot == 0 || dot + 1 == eq) {
    return Error{fmt::format("must have the form SOLVER.PARAM={} (e.g. {})",
                             example == "composite.w1=0.2" ? "VALUE" : "a,b,c", example)};
  }
  SolverAssignment assignment;
  const std::string solver_name(text.substr(0, dot));
  assignment.solver = registry.find(solver_name);
  if (!assignment.solver) {
    return Error{fmt::format("solver '{}': unknown, the solvers are: {}", solver_name,
                             fmt::join(registry.names(), ", "))};
  }
  assignment.param = std::string(text.substr(dot + 1, eq - dot - 1));
  assignment.value_text = std::string(text.substr(eq + 1));
  return assignment;
}

// One value of the parameter, typed by its spec and checked against its range or choices.
Expected<ParamValue> checkedValue(const Solver& solver, const std::string& param,
                                  const std::string& value_text) {
  ParamSettings setting;
  if (auto status = parseParamAssignment(solver.parameters(), param + "=" + value_text, setting);
      !status) {
    return Error{fmt::format("solver '{}': {}", solver.name(), status.error())};
  }
  if (auto resolved = resolveParams(solver.parameters(), setting); !resolved) {
    return Error{fmt::format("solver '{}': {}", solver.name(), resolved.error())};
  }
  return setting.begin()->second;
}

Error optionError(std::string_view option, std::string_view text, const std::string& why) {
  return Error{fmt::format("{} '{}': {}", option, text, why)};
}

}  // namespace

Status addParamOverride(const SolverRegistry& registry, std::string_view text,
                        RunOptions& options) {
  auto assignment = splitAssignment(registry, text, "composite.w1=0.2");
  if (!assignment) return optionError("--set", text, assignment.error());
  auto value = checkedValue(*assignment->solver, assignment->param, assignment->value_text);
  if (!value) return optionError("--set", text, value.error());
  options.overrides[std::string(assignment->solver->name())][assignment->param] = std::move(*value);
  return okStatus();
}

Status addParamSweep(const SolverRegistry& registry, std::string_view text, RunOptions& options) {
  auto assignment = splitAssignment(registry, text, "composite.w1=0,0.5,1");
  if (!assignment) return optionError("--sweep", text, assignment.error());
  ParamSweep sweep;
  sweep.solver = std::string(assignment->solver->name());
  sweep.param = assignment->param;
  std::string_view rest = assignment->value_text;
  while (true) {
    const auto comma = rest.find(',');
    const std::string item(rest.substr(0, comma));
    if (item.empty()) {
      return optionError("--sweep", text, "an empty value: the values are separated by commas");
    }
    auto value = checkedValue(*assignment->solver, sweep.param, item);
    if (!value) return optionError("--sweep", text, value.error());
    sweep.values.push_back(std::move(*value));
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  options.sweeps.push_back(std::move(sweep));
  return okStatus();
}

ParamSettings withOverrides(const ParamOverrides& overrides, std::string_view solver,
                            ParamSettings base) {
  if (const auto it = overrides.find(solver); it != overrides.end()) {
    for (const auto& [name, value] : it->second) base[name] = value;
  }
  return base;
}

}  // namespace smoothbench
