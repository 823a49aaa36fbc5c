#include "bench/run/param_overrides.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

namespace smoothbench {
namespace {

// 1 − value, rounded to 12 significant digits (1 − 0.7 is 0.3, not 0.30000000000000004).
double complementOf(double value) {
  return std::strtod(fmt::format("{:.12g}", 1.0 - value).c_str(), nullptr);
}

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

// A number of a range, whole: "0.1" → 0.1.
std::optional<double> wholeNumber(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

// START:STOP:STEP as the texts of its values: START + i·STEP for i = 0, 1, ... while not past
// STOP (with a margin of 1e-9 steps, so 0:1:0.1 ends at 1), each rounded to 12 significant digits
// (0.30000000000000004 is 0.3).
Expected<std::vector<std::string>> rangeValues(const std::string& text) {
  constexpr std::string_view kRule =
      "a range must be START:STOP:STEP, numbers with STEP > 0 and STOP >= START (e.g. 0:1:0.1), "
      "at most 10000 values";
  const auto first = text.find(':');
  const auto second = text.find(':', first + 1);
  if (second == std::string::npos || text.find(':', second + 1) != std::string::npos) {
    return Error{std::string(kRule)};
  }
  const auto start = wholeNumber(text.substr(0, first));
  const auto stop = wholeNumber(text.substr(first + 1, second - first - 1));
  const auto step = wholeNumber(text.substr(second + 1));
  if (!start || !stop || !step || !(*step > 0.0) || *stop < *start)
    return Error{std::string(kRule)};
  const double steps = std::floor((*stop - *start) / *step + 1e-9);
  if (steps >= 10000.0) return Error{std::string(kRule)};
  std::vector<std::string> values;
  for (long i = 0; i <= static_cast<long>(steps); ++i) {
    const double value = *start + static_cast<double>(i) * *step;
    values.push_back(fmt::format("{:.12g}", value));
  }
  return values;
}

// "w1 = 0.3, w2 = 0.7".
std::string pointLabel(const ParamSweep& sweep, const ParamValue& value) {
  const ParamSettings point = {{sweep.param, value}};
  std::string text =
      fmt::format("{} = {}", sweep.param, formatParams(point).substr(sweep.param.size() + 1));
  if (const auto* number = std::get_if<double>(&value)) {
    text += fmt::format(", {} = {}", sweep.complement, formatNumber(complementOf(*number)));
  }
  return text;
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
  sweep.text = std::string(text);
  if (assignment->value_text.find(':') != std::string::npos) {
    auto range = rangeValues(assignment->value_text);
    if (!range) return optionError("--sweep", text, range.error());
    for (const auto& item : *range) {
      auto value = checkedValue(*assignment->solver, sweep.param, item);
      if (!value) return optionError("--sweep", text, value.error());
      sweep.values.push_back(std::move(*value));
    }
    options.sweeps.push_back(std::move(sweep));
    return okStatus();
  }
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

Status addSweepComplement(const SolverRegistry& registry, std::string_view text,
                          RunOptions& options) {
  constexpr std::string_view kRule =
      "PARAM2 = 1 − PARAM at each point of the --sweep SOLVER.PARAM=... of the same solver";
  const auto dot = text.find('.');
  if (dot == std::string_view::npos || dot == 0 || dot + 1 == text.size() ||
      text.find('=') != std::string_view::npos) {
    return optionError(
        "--complement", text,
        fmt::format("must have the form SOLVER.PARAM2 (e.g. composite.w2): {}", kRule));
  }
  const std::string solver_name(text.substr(0, dot));
  const std::string param(text.substr(dot + 1));
  const Solver* solver = registry.find(solver_name);
  if (!solver) {
    return optionError("--complement", text,
                       fmt::format("solver '{}': unknown, the solvers are: {}", solver_name,
                                   fmt::join(registry.names(), ", ")));
  }
  std::vector<ParamSweep*> sweeps;
  for (auto& sweep : options.sweeps) {
    if (sweep.solver == solver->name()) sweeps.push_back(&sweep);
  }
  if (sweeps.size() != 1) {
    return optionError(
        "--complement", text,
        fmt::format("needs exactly one --sweep of solver '{}' (there {} {}): {}", solver_name,
                    sweeps.size() == 1 ? "is" : "are", sweeps.size(), kRule));
  }
  ParamSweep& sweep = *sweeps.front();
  if (param == sweep.param) {
    return optionError("--complement", text,
                       fmt::format("'{}' is the swept parameter itself: {}", param, kRule));
  }
  const auto spec = std::find_if(solver->parameters().begin(), solver->parameters().end(),
                                 [&](const ParamSpec& s) { return s.name == param; });
  if (spec == solver->parameters().end()) {
    std::vector<std::string> names;
    for (const auto& s : solver->parameters()) names.push_back(s.name);
    return optionError("--complement", text,
                       fmt::format("solver '{}' has no parameter '{}' (its parameters: {})",
                                   solver_name, param, fmt::join(names, ", ")));
  }
  for (const auto& value : sweep.values) {
    const auto* number = std::get_if<double>(&value);
    if (!number || spec->type == ParamType::kChoice) {
      return optionError("--complement", text,
                         fmt::format("'{}' and '{}' must both be number parameters: {}",
                                     sweep.param, param, kRule));
    }
    auto complement = checkedValue(*solver, param, formatNumber(complementOf(*number)));
    if (!complement) {
      return optionError(
          "--complement", text,
          fmt::format("at {} = {}, {} = 1 − {} = {} is out of range: {} ({})", sweep.param,
                      formatNumber(*number), param, formatNumber(*number),
                      formatNumber(complementOf(*number)), complement.error(), kRule));
    }
  }
  sweep.complement = param;
  return okStatus();
}

std::vector<TableDefinition> complementedSweepTables(const RunOptions& options,
                                                     const std::vector<std::string>& scenarios,
                                                     bool with_frontier) {
  std::vector<TableDefinition> tables;
  int count = 0;
  for (const auto& sweep : options.sweeps) {
    if (sweep.complement.empty()) continue;
    const std::string suffix = ++count == 1 ? "" : fmt::format("-{}", count);
    TableDefinition table;
    table.id = "cli-sweep" + suffix;
    table.kind = "sweep";
    table.title =
        fmt::format("Sweep from the command line: --sweep {} --complement {}.{} ({} = 1 − {})",
                    sweep.text, sweep.solver, sweep.complement, sweep.complement, sweep.param);
    table.notes = fmt::format(
        "Each point: {} with {} and {} = 1 − {}{}, its other parameters the solver's defaults (a "
        "table row's: not the scenario's setting).{}",
        sweep.solver, sweep.param, sweep.complement, sweep.param,
        options.overrides.count(sweep.solver) ? ", the --set values" : "",
        with_frontier ? " The frontier (dashed line) is bounded-curvature with kappa_max = the "
                        "point's max curvature: the shortest curve of the family whose curvature "
                        "never exceeds the point's peak; its rows are not timed. The length "
                        "excess of each point over its frontier row is in the table '" +
                            std::string("cli-frontier") + suffix + "'."
                      : " No frontier: bounded-curvature is not among the run's solvers.");
    table.scenarios = scenarios;
    table.columns = {"length", "max_curvature", "bending_energy", "time_median_us"};
    TableDefinition distance;
    distance.id = "cli-frontier" + suffix;
    distance.kind = "distance";
    distance.title =
        fmt::format("Distance to the frontier of the command-line sweep {}", sweep.text);
    distance.notes = "For each point of the table '" + table.id +
                     "', the frontier row is bounded-curvature with kappa_max = that point's max "
                     "curvature on the same scenario; the excess length is what the point gives "
                     "away for its peak curvature. The frontier rows are not timed.";
    distance.scenarios = scenarios;
    distance.columns = {"length", "max_curvature"};
    std::vector<TableRowDefinition> frontier;
    for (const auto& value : sweep.values) {
      TableRowDefinition point;
      point.label = fmt::format("{}, {}", sweep.solver, pointLabel(sweep, value));
      point.solver = sweep.solver;
      point.params = withOverrides(options.overrides, sweep.solver, {});
      point.params[sweep.param] = value;
      point.params[sweep.complement] = complementOf(std::get<double>(value));
      table.rows.push_back(point);
      TableRowDefinition bound;
      bound.label = "Frontier at κmax of " + pointLabel(sweep, value);
      bound.solver = "bounded-curvature";
      bound.derived["kappa_max"] = {point.label, "max_curvature", "identity"};
      bound.timed = false;
      point.excess_over = {bound.label};
      distance.rows.push_back(point);
      distance.rows.push_back(bound);
      bound.series = "frontier (bounded-curvature at each point's κmax)";
      frontier.push_back(std::move(bound));
    }
    if (with_frontier) table.rows.insert(table.rows.end(), frontier.begin(), frontier.end());
    tables.push_back(std::move(table));
    if (with_frontier) tables.push_back(std::move(distance));
  }
  return tables;
}

ParamSettings withOverrides(const ParamOverrides& overrides, std::string_view solver,
                            ParamSettings base) {
  if (const auto it = overrides.find(solver); it != overrides.end()) {
    for (const auto& [name, value] : it->second) base[name] = value;
  }
  return base;
}

}  // namespace smoothbench
