// `smoothbench measure`: the harness's metrics of a path someone else computed, measured exactly
// as `run` and `solve` measure a solver's answer (bench/run/measure_result.hpp), printed in the
// shape of `solve`'s output.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "bench/cli/commands.hpp"
#include "bench/cli/solve_output.hpp"
#include "bench/io/atomic_write.hpp"
#include "bench/io/json_reader.hpp"
#include "bench/io/path_json.hpp"
#include "bench/run/measure_result.hpp"
#include "bench/scenario/scenario_loader.hpp"

namespace smoothbench {
namespace {

constexpr std::string_view kCommand = "measure";

struct MeasureOptions {
  std::string scenario_file;
  std::string path_file;
  std::string format = "json";
  std::vector<std::string> free;  // --free end-speed,end-pitch
};

struct GivenPath {
  Path path;
  std::string origin;  // the file's "solver" member, else "measured"
};

// P.json: an object with "segments" (the shapes of bench/io/path_json.hpp), optionally "solver"
// naming where the path comes from (so `solve`'s own output can be measured again).
Expected<GivenPath> readGivenPath(const std::string& file) {
  auto text = readWholeFile(file);
  if (!text) return Error{text.error()};
  auto root = parseJsonDocument(*text, file);
  if (!root) return Error{root.error()};
  const JsonCursor top(*root, file);
  if (!top.isObject()) return top.error("must be an object with a \"segments\" array");
  const JsonCursor segments = top.member("segments");
  if (!segments.isArray()) {
    return segments.missing() ? segments.missingError("an array of segments")
                              : segments.error("must be an array of segments");
  }
  GivenPath given;
  auto path = readPath(segments);
  if (!path) return Error{path.error()};
  given.path = std::move(*path);
  given.origin = "measured";
  if (const JsonCursor solver = top.member("solver"); !solver.absent()) {
    auto name = solver.string();
    if (!name) return Error{name.error()};
    given.origin = std::move(*name);
  }
  return given;
}

int runMeasure(const MeasureOptions& options) {
  auto problem = loadScenarioFile(options.scenario_file);
  if (!problem) {
    reportError(kCommand, problem.error());
    return kExitInputError;
  }
  auto given = readGivenPath(options.path_file);
  if (!given) {
    reportError(kCommand, given.error());
    return kExitInputError;
  }
  // The path as a solver's ok answer, so it meets the same checks and metrics as every answer.
  Result result;
  result.status = SolveStatus::kOk;
  result.message = "";
  result.path = std::move(given->path);
  result.summary.path_kind = PathKind::kAnswer;
  for (const auto& quantity : options.free) {
    if (quantity == "end-speed") {
      result.summary.free_end_speed = true;
    } else if (quantity == "end-pitch") {
      result.summary.free_end_pitch = true;
    } else {
      reportError(kCommand, fmt::format("--free '{}': must be end-speed or end-pitch "
                                        "(comma-separated)",
                                        quantity));
      return kExitInputError;
    }
  }
  const ResultRow row =
      measureResult(*problem, std::move(result), identityRow(given->origin, *problem, "", ""));
  if (options.format == "json") {
    printSolveJson(row, {}, std::nullopt);
  } else {
    printSolveText(row, {}, {}, std::nullopt);
  }
  std::fflush(stdout);
  if (row.status == "error") {
    reportError(kCommand, "the path of " + options.path_file + " cannot be measured on scenario '" +
                              problem->name + "': " + row.message);
    return kExitInputError;
  }
  if (row.status != "ok") {
    reportError(kCommand, "status " + row.status + ": " + row.message);
    return kExitSolveFailed;
  }
  return kExitOk;
}

}  // namespace

void addMeasureCommand(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<MeasureOptions>();
  CLI::App* command = app.add_subcommand(
      "measure",
      "Measure a path computed elsewhere on a scenario and print the harness's metrics (the JSON "
      "shape of `solve`)");
  command->footer(
      "The path file is a JSON object with \"segments\" in the format of solve's output (solve's "
      "output itself works; its \"solver\" member, if any, names the path in the output). The "
      "path is checked and measured exactly as run and solve measure an answer. time_us is null.\n"
      "Exit codes: 0 ok; 1 bad command line, scenario or path file, or a path that cannot be "
      "measured (status \"error\", still printed); 2 a metric could not be computed to its stated "
      "accuracy (status inaccurate_metric, printed), or the path misses an end pose or a waypoint "
      "of the scenario (status constraint_violation, printed; explicit control points are not "
      "checked, as for a solver that does not honour them, nor what --free names).");
  command
      ->add_option("--scenario", options->scenario_file, "Scenario file (JSON, see data/README.md)")
      ->required();
  command->add_option("--path", options->path_file, "Path file: {\"segments\": [...]}")->required();
  command->add_option("--format", options->format, "Output format")
      ->check(CLI::IsMember({"json", "text"}))
      ->capture_default_str();
  command
      ->add_option("--free", options->free,
                   "end-speed,end-pitch (either or both): quantities the path leaves free, not "
                   "checked (the end speeds |P'|; the end pitch of a 3D scenario, only the yaw is "
                   "checked); the message names them, and the status stays ok only when "
                   "everything else is checked and met")
      ->delimiter(',');
  command->callback([options, &exit_code] { exit_code = runMeasure(*options); });
}

}  // namespace smoothbench
