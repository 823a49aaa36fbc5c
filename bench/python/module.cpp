// smoothbench._core: the C++ half of the Python package smoothbench (bench/python/smoothbench/),
// which wraps it in the public API. Everything here goes through the same code as the
// `smoothbench` command: the scenario loader, solve's and measure's result (the JSON object of
// `solve --format json`, as Python values), the run command itself, the results reader and the
// results schema. Bad input raises ValueError with the message the command would print.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "baselines/builtin_solvers.hpp"
#include "bench/build_info.hpp"
#include "bench/cli/bench_commands.hpp"
#include "bench/cli/commands.hpp"
#include "bench/cli/report_command.hpp"
#include "bench/cli/solve_output.hpp"
#include "bench/cli/solve_scenario.hpp"
#include "bench/cli/solver_options.hpp"
#include "bench/external/external_manifest.hpp"
#include "bench/io/atomic_write.hpp"
#include "bench/io/path_json.hpp"
#include "bench/results/result_schema.hpp"
#include "bench/results/results_io.hpp"
#include "bench/run/measure_result.hpp"
#include "bench/run/worker_pool.hpp"
#include "bench/scenario/scenario_loader.hpp"
#include "bench/scenario/scenario_writer.hpp"
#include "python_json.hpp"
#include "python_solver.hpp"
#include "solvers/overloaded.hpp"

namespace py = pybind11;

namespace smoothbench::python {
namespace {

// The solvers registered from Python, by name, in registration order of first registration.
struct RegisteredSolvers {
  std::vector<std::shared_ptr<const PythonSolverDefinition>> definitions;
  std::shared_ptr<SolverRegistry> registry;  // built-ins + these, made on first use
};

RegisteredSolvers& registered() {
  static RegisteredSolvers* solvers = new RegisteredSolvers;  // emptied at exit (atexit below)
  return *solvers;
}

Status addRegisteredSolvers(SolverRegistry& registry) {
  for (const auto& definition : registered().definitions) {
    if (auto added = registry.add(makePythonSolver(definition)); !added) return added;
  }
  return okStatus();
}

// The registry solve() and solvers() use: the one every command makes (makeSolverRegistry),
// kept while no solver is registered.
const SolverRegistry& currentRegistry() {
  RegisteredSolvers& solvers = registered();
  if (!solvers.registry) {
    auto made = makeSolverRegistry({});
    if (!made) throw py::value_error(made.error());
    solvers.registry = std::move(*made);
  }
  return *solvers.registry;
}

void registerSolver(const py::dict& manifest_dict, py::function function) {
  const std::string name =
      manifest_dict.contains("name") ? std::string(py::str(manifest_dict["name"])) : "";
  const std::string source = "register_solver('" + name + "')";
  const std::string text = fromPython(manifest_dict, source).dump();
  auto manifest = parseExternalManifest(text, source);
  if (!manifest) throw py::value_error(manifest.error());
  if (builtinSolvers().find(manifest->name)) {
    throw py::value_error(source + ": field 'name' = \"" + manifest->name +
                          "\": is taken by a built-in solver");
  }
  auto definition = std::make_shared<PythonSolverDefinition>();
  definition->manifest = std::move(*manifest);
  definition->function = std::move(function);
  RegisteredSolvers& solvers = registered();
  bool replaced = false;  // registering a name again replaces it (a notebook cell run twice)
  for (auto& earlier : solvers.definitions) {
    if (earlier->manifest.name == definition->manifest.name) {
      earlier = definition;
      replaced = true;
    }
  }
  if (!replaced) solvers.definitions.push_back(std::move(definition));
  solvers.registry.reset();
}

py::dict capabilitiesToPython(const SolverCapabilities& can) {
  py::dict out;
  out["minimizes"] = std::string(can.minimizes);
  out["method"] = can.method == SolverCapabilities::Method::kDirect ? "direct" : "iterative";
  out["thread_safe"] = can.thread_safe;
  out["planar"] = can.planar;
  out["spatial"] = can.spatial;
  out["explicit_control_points"] = can.explicit_control_points;
  out["zero_curvature_ends"] = can.zero_curvature_ends;
  out["waypoints"] = can.waypoints;
  out["obstacles"] = can.obstacles;
  return out;
}

py::object parameterDefault(const ParamSpec& spec) {
  if (spec.type == ParamType::kChoice) return py::str(spec.default_choice);
  if (spec.type == ParamType::kInteger) return py::int_(static_cast<long>(spec.default_number));
  return py::float_(spec.default_number);
}

py::list solversToPython() {
  py::list out;
  for (const Solver* solver : currentRegistry().all()) {
    py::dict entry;
    entry["name"] = std::string(solver->name());
    entry["description"] = std::string(solver->description());
    py::list parameters;
    for (const ParamSpec& spec : solver->parameters()) {
      py::dict p;
      p["name"] = spec.name;
      p["type"] = spec.type == ParamType::kReal      ? "real"
                  : spec.type == ParamType::kInteger ? "integer"
                                                     : "choice";
      p["default"] = parameterDefault(spec);
      if (spec.type == ParamType::kChoice) {
        p["range"] = py::none();
        p["choices"] = spec.choices;
      } else {
        p["range"] = spec.range.text();  // "[0, 1e+06]", "(0, 1e+09]"
        p["min"] = spec.range.lower;
        p["max"] = spec.range.upper;
        p["min_bound"] = std::string(endName(spec.range.lower_end));
        p["max_bound"] = std::string(endName(spec.range.upper_end));
      }
      p["description"] = spec.description;
      parameters.append(std::move(p));
    }
    entry["parameters"] = std::move(parameters);
    entry["capabilities"] = capabilitiesToPython(solver->capabilities());
    out.append(std::move(entry));
  }
  return out;
}

Problem loadScenario(const std::filesystem::path& file) {
  auto problem = loadScenarioFile(file);
  if (!problem) throw py::value_error(problem.error());
  return std::move(*problem);
}

Problem scenarioFromDict(const py::dict& scenario, const std::string& source) {
  const std::string text = fromPython(scenario, source).dump();
  auto problem = parseScenario(text, source);
  if (!problem) throw py::value_error(problem.error());
  return std::move(*problem);
}

py::object solve(const Problem& problem, const std::string& solver,
                 const std::vector<std::string>& assignments) {
  const SolverRegistry& registry = currentRegistry();
  std::optional<Expected<SolvedScenario>> solved;
  {
    py::gil_scoped_release release;  // a Python solver takes it back
    solved.emplace(solveScenario(problem, registry, solver, assignments));
  }
  if (!*solved) throw py::value_error((*solved).error());
  const SolvedScenario& done = **solved;
  if (!done.plan_error.empty()) throw std::runtime_error(done.plan_error);
  return toPython(solveResultJson(done.row, done.setting, done.time_us));
}

py::object measure(const Problem& problem, const py::handle& segments, const std::string& origin) {
  const std::string source = "measure()";
  InputJson document = InputJson::object();
  document["segments"] = fromPython(segments, source);
  auto path = readPath(JsonCursor(document, source).member("segments"));
  if (!path) throw py::value_error(path.error());
  // The path as a solver's ok answer, so it meets the same checks and metrics as every answer.
  Result result;
  result.status = SolveStatus::kOk;
  result.message = "";
  result.path = std::move(*path);
  result.summary.path_kind = PathKind::kAnswer;
  const ResultRow row =
      measureResult(problem, std::move(result), identityRow(origin, problem, "", ""));
  if (row.status == "error") {
    throw py::value_error("the path cannot be measured on scenario '" + problem.name +
                          "': " + row.message);
  }
  return toPython(solveResultJson(row, {}, std::nullopt));
}

// One `smoothbench` command line (without the program name) in this process; returns the exit
// code and the error lines it printed. `release_gil` for a run whose solves happen on this
// process's threads (--isolate off); an isolated run keeps the GIL, so that each forked worker
// holds it on its only thread.
py::tuple runCommand(const std::vector<std::string>& words, bool release_gil) {
  std::vector<std::string> errors;
  int exit_code = kExitOk;
  const auto run = [&] {
    ErrorCapture capture(errors);
    CLI::App app{"smoothbench"};
    app.require_subcommand(1);
    addSolveCommand(app, exit_code);
    addListCommand(app, exit_code);
    addMeasureCommand(app, exit_code);
    addRunCommand(app, exit_code);
    addMergeCommand(app, exit_code);
    addCompareCommand(app, exit_code);
    addGenerateCommand(app, exit_code);
    addExportCommand(app, exit_code);
    addReportCommand(app, exit_code);
    std::vector<std::string> reversed(words.rbegin(), words.rend());  // CLI11's order
    try {
      app.parse(reversed);
    } catch (const CLI::ParseError& e) {
      reportError("", parseErrorMessage(app, words, e));
      exit_code = kExitInputError;
    } catch (const std::exception& e) {
      reportError("", std::string("internal error: ") + e.what());
      exit_code = kExitInternalError;
    }
  };
  if (release_gil) {
    py::gil_scoped_release release;
    run();
  } else {
    run();
  }
  return py::make_tuple(exit_code, errors);
}

// Every alternative of CellValue by name: a new one does not compile until it is handled here.
py::object cellToPython(const CellValue& cell) {
  return std::visit(Overloaded{[](std::monostate) -> py::object { return py::none(); },
                               [](const std::string& text) -> py::object { return py::str(text); },
                               [](double real) -> py::object { return py::float_(real); },
                               [](long integer) -> py::object { return py::int_(integer); }},
                    cell);
}

py::list schemaToPython() {
  py::list out;
  for (const ResultColumn& column : resultColumns()) {
    py::dict entry;
    entry["name"] = std::string(column.name);
    entry["type"] = std::string(columnTypeName(column.type));
    entry["unit"] = std::string(column.unit);
    entry["source"] = std::string(columnSourceName(column.source));
    entry["description"] = std::string(column.description);
    out.append(std::move(entry));
  }
  return out;
}

// results.csv of `location` (a run's directory or the file) by column: the schema's entry of
// each column the file has, and its values (None when absent).
py::tuple readResultColumns(const std::filesystem::path& location) {
  std::error_code ec;
  const std::filesystem::path file =
      std::filesystem::is_directory(location, ec) ? location / "results.csv" : location;
  auto text = readWholeFile(file);
  if (!text) throw py::value_error(text.error());
  auto results = parseResultsCsv(*text, file.string());
  if (!results) throw py::value_error(results.error());
  py::list schema;
  py::list values;
  const py::list all_columns = schemaToPython();
  std::size_t index = 0;
  for (const ResultColumn& column : resultColumns()) {
    const py::object entry = all_columns[index++];
    const auto& missing = results->missing_columns;
    if (std::find(missing.begin(), missing.end(), column.name) != missing.end()) continue;
    py::list cells(results->rows.size());
    for (std::size_t r = 0; r < results->rows.size(); ++r) {
      cells[r] = cellToPython(column.get(results->rows[r]));
    }
    schema.append(entry);
    values.append(std::move(cells));
  }
  return py::make_tuple(schema, values);
}

// An isolated run forks its workers on the thread that holds the GIL (run_command keeps it): the
// interpreter's own fork protocol then makes the worker's copy of it consistent (its locks, the
// threading module, os.register_at_fork callbacks), as os.fork() does. A fork without the GIL
// (none happens: an in-process run forks nothing) skips it.
bool fork_holds_gil = false;

void beforeFork() {
  fork_holds_gil = PyGILState_Check() != 0;
  if (fork_holds_gil) PyOS_BeforeFork();
}

void afterForkInParent() {
  if (fork_holds_gil) PyOS_AfterFork_Parent();
}

void afterForkInChild() {
  if (fork_holds_gil) PyOS_AfterFork_Child();
}

}  // namespace
}  // namespace smoothbench::python

PYBIND11_MODULE(_core, m) {
  using namespace smoothbench;
  using namespace smoothbench::python;
  m.doc() = "The C++ half of smoothbench; use the package smoothbench, not this.";
  m.attr("version") = std::string(kToolVersion);
  m.attr("source_directory") = std::string(kSourceDirectory);

  py::class_<Problem>(m, "Scenario", "A validated scenario (data/README.md)")
      .def_property_readonly("name", [](const Problem& p) { return p.name; })
      .def_property_readonly("dim", [](const Problem& p) { return p.dim; })
      .def_property_readonly("degree", [](const Problem& p) { return p.degree; })
      .def_property_readonly("tags", [](const Problem& p) { return p.tags; })
      .def(
          "to_dict", [](const Problem& p) { return toPython(scenarioToJson(p)); },
          "Every field in the scenario file format, defaults written out")
      .def("__repr__", [](const Problem& p) {
        return "Scenario('" + p.name + "', " + std::to_string(p.dim) + "D, degree " +
               std::to_string(p.degree) + ")";
      });

  m.def("load_scenario", &loadScenario, py::arg("path"));
  m.def("scenario_from_dict", &scenarioFromDict, py::arg("scenario"), py::arg("source"));
  m.def("solvers", &solversToPython);
  m.def("solve", &solve, py::arg("scenario"), py::arg("solver"), py::arg("assignments"));
  m.def("measure", &measure, py::arg("scenario"), py::arg("segments"), py::arg("origin"));
  m.def("register_solver", &registerSolver, py::arg("manifest"), py::arg("function"));
  m.def("run_command", &runCommand, py::arg("words"), py::arg("release_gil"));
  m.def("result_columns", &schemaToPython);
  m.def("read_result_columns", &readResultColumns, py::arg("location"));

  setEmbeddedSolvers(addRegisteredSolvers);
  setForkHooks({beforeFork, afterForkInParent, afterForkInChild});
  // The Python solvers drop their callables while the interpreter still runs.
  py::module_::import("atexit").attr("register")(py::cpp_function([] {
    setEmbeddedSolvers({});
    setForkHooks({});
    registered().registry.reset();
    registered().definitions.clear();
  }));
}
