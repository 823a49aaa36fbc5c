// `smoothbench solve`: one scenario, one solver, one parameter setting; prints the result.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "bench/cli/commands.hpp"
#include "bench/cli/solve_output.hpp"
#include "bench/cli/solve_scenario.hpp"
#include "bench/cli/solver_options.hpp"
#include "bench/io/json_output.hpp"
#include "bench/io/path_json.hpp"
#include "bench/io/solver_json.hpp"
#include "bench/results/result_schema.hpp"
#include "bench/scenario/scenario_loader.hpp"
#include "solvers/solver_registry.hpp"

namespace smoothbench {
namespace {

constexpr std::string_view kCommand = "solve";

struct SolveOptions {
  std::string scenario_file;
  std::string solver_name;
  std::vector<std::string> assignments;
  std::string format = "json";
  std::vector<std::string> external;  // --external manifests
};

std::string diagnosticText(const DiagnosticValue& value) {
  if (const auto* i = std::get_if<std::int64_t>(&value)) return std::to_string(*i);
  if (const auto* d = std::get_if<double>(&value)) return formatNumber(*d);
  return std::get<std::string>(value);
}

std::string pointText(const Point& p) {
  std::vector<std::string> coordinates;
  for (Eigen::Index i = 0; i < p.size(); ++i) coordinates.push_back(formatNumber(p[i]));
  return fmt::format("({})", fmt::join(coordinates, ", "));
}

std::string optionalText(const std::optional<double>& value) {
  return value ? formatNumber(*value) : std::string("n/a");
}

// The summary columns of the results schema (iterations, evaluations, objective), then path_kind.
OutputJson summaryToJson(const ResultRow& row) {
  OutputJson out = OutputJson::object();
  for (const auto& column : resultColumns()) {
    if (column.source == ColumnSource::kSolver && column.type != ColumnType::kText) {
      out[std::string(column.name)] = cellJson(column.get(row));
    }
  }
  out["path_kind"] = pathKindName(row.summary.path_kind);
  return out;
}

}  // namespace

namespace {

// The message shown: an ok row's is empty, but for what was not checked (a quantity the answer
// left free, e.g. measure --free end-speed): an ok that checked less says so.
std::string shownMessage(const ResultRow& row) {
  if (row.status != "ok") return row.message;
  const auto unchecked = row.message.find(kLeftFreeClause);
  return unchecked == std::string::npos ? std::string() : row.message.substr(unchecked);
}

}  // namespace

OutputJson solveResultJson(const ResultRow& row, const ParamSettings& setting,
                           std::optional<double> time_us) {
  OutputJson out;
  out["scenario"] = row.scenario;
  out["solver"] = row.solver;
  out["params"] = paramsToJson(setting);
  out["status"] = row.status;
  out["message"] = shownMessage(row);
  if (OutputJson points = singleCurveControlPointsToJson(row.path); !points.is_null()) {
    out["control_points"] = std::move(points);
  }
  out["segments"] = pathToJson(row.path);
  out["metrics"] = row.metrics ? metricsToJson(*row.metrics) : OutputJson(nullptr);
  out["diagnostics"] = diagnosticsToJson(row.diagnostics);
  out["time_us"] = numberToJson(time_us);
  out["summary"] = summaryToJson(row);
  if (row.planning_time_us) {
    out["planning_time_us"] = numberToJson(*row.planning_time_us);
    out["planned_path"] = pathToJson(row.planned_path);
  }
  return out;
}

void printSolveJson(const ResultRow& row, const ParamSettings& setting,
                    std::optional<double> time_us) {
  std::printf("%s\n", dumpOneMemberPerLine(solveResultJson(row, setting, time_us)).c_str());
}

void printSolveText(const ResultRow& row, const ParamSettings& setting,
                    const ParamSettings& resolved, std::optional<double> time_us) {
  const std::optional<PathMetrics>& metrics = row.metrics;
  std::string text;
  text += fmt::format("scenario        {} ({}D, degree {})\n", row.scenario, row.dim, row.degree);
  text += fmt::format("solver          {}\n", row.solver);
  if (!resolved.empty()) {  // empty for `measure`: no solver, no parameters
    text += fmt::format("params          {}   (resolved: {})\n",
                        setting.empty() ? std::string("(defaults)") : formatParams(setting),
                        formatParams(resolved));
  }
  const std::string message = shownMessage(row);
  text += fmt::format("status          {}{}\n", row.status,
                      message.empty() ? std::string() : ": " + message);
  if (time_us) text += fmt::format("time            {} us\n", formatNumber(*time_us));
  if (row.planning_time_us) {
    text += fmt::format(
        "planning time   {} us (RRT*, {} waypoints)\n", formatNumber(*row.planning_time_us),
        row.planned_path.segments.empty() ? 0 : row.planned_path.segments.size() - 1);
  }
  if (metrics) {
    text += fmt::format("length          {} m\n", formatNumber(metrics->length));
    text += fmt::format("max curvature   {} 1/m at t = {}\n", formatNumber(metrics->max_curvature),
                        formatNumber(metrics->max_curvature_t));
    text += fmt::format("bending energy  {} 1/m\n", formatNumber(metrics->bending_energy));
    text += fmt::format("E1, E2, E3      {}, {}, {}\n", optionalText(metrics->e1),
                        optionalText(metrics->e2), optionalText(metrics->e3));
    text += fmt::format("min speed       {} m\n", optionalText(metrics->min_speed));
    if (metrics->discrete_max_curvature) {
      text += fmt::format("discrete κmax   {} 1/m (polyline: three-point circle at the vertices)\n",
                          formatNumber(*metrics->discrete_max_curvature));
    }
    text +=
        fmt::format("start error     {} m, {} deg\n", formatNumber(metrics->start_position_error),
                    formatNumber(metrics->start_heading_error_deg));
    text +=
        fmt::format("goal error      {} m, {} deg\n", formatNumber(metrics->goal_position_error),
                    formatNumber(metrics->goal_heading_error_deg));
    if (!metrics->inaccuracy.empty()) {
      text += fmt::format("inaccuracy      {}\n", metrics->inaccuracy);
    }
  }
  for (std::size_t s = 0; s < row.path.segments.size(); ++s) {
    const Segment& segment = row.path.segments[s];
    text += fmt::format("segment {}       {}\n", s, segmentTypeName(segment));
    if (const auto* bezier = std::get_if<BezierSegment>(&segment)) {
      for (int i = 0; i <= bezier->curve.degree(); ++i) {
        text += fmt::format("  p{:<3} {}\n", i, pointText(bezier->curve.controlPoint(i)));
      }
    } else if (const auto* arc = std::get_if<ArcSegment>(&segment)) {
      text += fmt::format("  center {} radius {} start_angle {} sweep {} climb {}\n",
                          pointText(arc->center), formatNumber(arc->radius),
                          formatNumber(arc->start_angle), formatNumber(arc->sweep),
                          formatNumber(arc->climb));
    } else if (const auto* line = std::get_if<LineSegment>(&segment)) {
      text += fmt::format("  from {} to {}\n", pointText(line->start), pointText(line->end));
    }
  }
  for (const auto& [key, value] : row.diagnostics.entries()) {
    text += fmt::format("diagnostic      {} = {}\n", key, diagnosticText(value));
  }
  std::fputs(text.c_str(), stdout);
}

namespace {

int runSolve(const SolveOptions& options) {
  auto problem = loadScenarioFile(options.scenario_file);
  if (!problem) {
    reportError(kCommand, problem.error());
    return kExitInputError;
  }
  auto registry = makeSolverRegistry(options.external);
  if (!registry) {
    reportError(kCommand, registry.error());
    return kExitInputError;
  }
  auto solved =
      solveScenario(std::move(*problem), **registry, options.solver_name, options.assignments);
  if (!solved) {
    reportError(kCommand, solved.error());
    return kExitInputError;
  }
  if (!solved->plan_error.empty()) {
    reportError(kCommand, solved->plan_error);
    return kExitSolveFailed;
  }
  const ResultRow& row = solved->row;
  const ParamSettings& setting = solved->setting;
  const double time_us = solved->time_us;

  if (options.format == "json") {
    printSolveJson(row, setting, time_us);
  } else {
    printSolveText(row, setting, solved->resolved, time_us);
  }
  std::fflush(stdout);
  if (row.status == "error") {
    reportError(kCommand, "internal error: the harness could not measure the result of solver '" +
                              options.solver_name + "' on scenario '" + row.scenario +
                              "': " + row.message);
    return kExitInternalError;
  }
  if (row.status != "ok") {
    reportError(kCommand, "solver '" + options.solver_name + "' on scenario '" + row.scenario +
                              "' returned status " + row.status + ": " + row.message);
    return kExitSolveFailed;
  }
  return kExitOk;
}

}  // namespace

void addSolveCommand(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<SolveOptions>();
  CLI::App* command = app.add_subcommand(
      "solve",
      "Solve one scenario with one solver and print the result (JSON object or text summary).");
  command->footer(
      "Without --set the solver runs with the scenario's first setting (composite: the first "
      "'weights' entry); each --set overrides one parameter of it.\n"
      "Exit codes: 0 ok; 1 bad command line, scenario, solver name or parameter; 2 the solver's "
      "status is not ok, its path misses a constraint of the scenario (status "
      "constraint_violation, the message lists the errors), or a metric could not be computed to "
      "its stated accuracy (status inaccurate_metric, metrics.inaccuracy says which; the result, "
      "with status and message, is still printed on stdout); "
      "3 internal error, e.g. the solver said ok but its path cannot be measured (status "
      "\"error\", also printed). Errors are one line on stderr.\n"
      "The result is measured exactly as `run` measures a row (path checks, NaN checks, "
      "metrics).\n"
      "time_us is the wall time of this single solve() call (steady clock), cold: it includes "
      "first-use caches such as the energy matrices; `smoothbench run` times with warm-up and "
      "repetitions.");
  command
      ->add_option("--scenario", options->scenario_file, "Scenario file (JSON, see data/README.md)")
      ->required();
  command->add_option("--solver", options->solver_name, "Solver name (see `smoothbench list`)")
      ->required();
  command
      ->add_option("--set", options->assignments,
                   "Parameter override name=value, repeatable (e.g. --set w1=0.2 --set w2=0.8)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  command->add_option("--format", options->format, "Output format")
      ->check(CLI::IsMember({"json", "text"}))
      ->capture_default_str();
  addExternalOption(command, options->external);
  command->callback([options, &exit_code] { exit_code = runSolve(*options); });
}

}  // namespace smoothbench
