#include "python_solver.hpp"

#include <atomic>
#include <string>
#include <utility>

#include "bench/external/external_protocol.hpp"
#include "python_json.hpp"

namespace py = pybind11;

namespace smoothbench::python {
namespace {

class PythonSolver : public Solver {
 public:
  explicit PythonSolver(std::shared_ptr<const PythonSolverDefinition> definition)
      : definition_(std::move(definition)) {}
  // The last owner of the callable drops its reference under the GIL.
  ~PythonSolver() override {
    py::gil_scoped_acquire gil;
    definition_.reset();
  }
  PythonSolver(const PythonSolver&) = delete;
  PythonSolver& operator=(const PythonSolver&) = delete;

  std::string_view name() const override { return definition_->manifest.name; }
  std::string_view description() const override { return definition_->manifest.description; }
  const std::vector<ParamSpec>& parameters() const override {
    return definition_->manifest.parameters;
  }

  SolverCapabilities capabilities() const override {
    const ExternalManifest& manifest = definition_->manifest;
    SolverCapabilities can;
    can.minimizes = manifest.minimizes;
    can.method = manifest.method;
    can.thread_safe = false;  // the GIL serializes the calls anyway
    can.planar = manifest.planar;
    can.spatial = manifest.spatial;
    can.explicit_control_points = manifest.explicit_control_points;
    can.zero_curvature_ends = manifest.zero_curvature_ends;
    can.waypoints = manifest.waypoints;
    can.obstacles = manifest.obstacles;
    return can;
  }

 protected:
  Result solveImpl(const Problem& problem, const ParamValues& params) const override {
    const long id = next_id_.fetch_add(1);
    const OutputJson request = externalRequest(id, problem, params.all());
    const std::string who = "python solver '" + definition_->manifest.name + "'";
    const std::string source = who + " answer to request " + std::to_string(id);
    py::gil_scoped_acquire gil;
    InputJson answer;
    try {
      py::object response = definition_->function(toPython(request));
      if (!py::isinstance<py::dict>(response)) {
        return Result::failure(
            SolveStatus::kInternalError,
            who + " returned " +
                std::string(py::str(py::type::handle_of(response).attr("__name__"))) +
                ", not a dict (the external protocol's response: status, message, segments, ...)");
      }
      answer = fromPython(response, source);
    } catch (py::error_already_set& e) {
      const std::string type = py::str(e.type().attr("__name__"));
      const std::string text = py::str(e.value());
      return Result::failure(SolveStatus::kInternalError,
                             who + " raised " + type + (text.empty() ? "" : ": " + text));
    } catch (const py::value_error& e) {  // fromPython: a value without a JSON form
      return Result::failure(SolveStatus::kInternalError, "garbage from " + std::string(e.what()));
    }
    auto result = readExternalResponse(JsonCursor(answer, source), id, ResponseId::kOptional);
    if (!result) {
      return Result::failure(SolveStatus::kInternalError, "garbage from " + result.error());
    }
    return std::move(*result);
  }

 private:
  std::shared_ptr<const PythonSolverDefinition> definition_;
  mutable std::atomic<long> next_id_{1};
};

}  // namespace

std::unique_ptr<Solver> makePythonSolver(std::shared_ptr<const PythonSolverDefinition> definition) {
  return std::make_unique<PythonSolver>(std::move(definition));
}

}  // namespace smoothbench::python
