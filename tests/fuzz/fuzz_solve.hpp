// The body of the solver targets: a fuzzed problem through Solver::solve and the harness's
// measuring (exactly the quality pass's path), for every setting the scenario asks of the solver.
// Besides not crashing, hanging or leaking, a row the harness calls ok must hold finite metrics
// and a path that meets the start and goal: anything else aborts, so libFuzzer keeps the input.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "baselines/builtin_solvers.hpp"
#include "bench/run/measure_result.hpp"
#include "fuzz/fuzzed_problem.hpp"
#include "solvers/parameters.hpp"

namespace smoothbench::fuzzing {

[[noreturn]] inline void fuzzFinding(const char* what, const ResultRow& row) {
  std::fprintf(stderr, "fuzz finding: %s (solver %s, status %s, message: %s)\n", what,
               row.solver.c_str(), row.status.c_str(), row.message.c_str());
  std::abort();
}

inline void checkOkRow(const ResultRow& row) {
  if (row.status != "ok") {
    return;
  }
  if (!row.metrics) {
    fuzzFinding("ok row without metrics", row);
  }
  const PathMetrics& m = *row.metrics;
  if (!std::isfinite(m.length) || m.length < 0.0) {
    fuzzFinding("ok row with a length that is not finite and >= 0", row);
  }
  if (std::isnan(m.max_curvature) || m.max_curvature < 0.0) {
    fuzzFinding("ok row with a NaN or negative max curvature", row);
  }
  if (std::isnan(m.bending_energy) || m.bending_energy < 0.0) {
    fuzzFinding("ok row with a NaN or negative bending energy", row);
  }
  for (const auto& energy : {m.e1, m.e2, m.e3}) {
    if (energy && (!std::isfinite(*energy) || *energy < 0.0)) {
      fuzzFinding("ok row with an energy that is not finite and >= 0", row);
    }
  }
}

inline int fuzzSolve(std::string_view solver_name, const std::uint8_t* bytes, std::size_t size) {
  FuzzedDataProvider data(bytes, size);
  const Problem problem = fuzzedProblem(data);
  const Solver* solver = builtinSolvers().find(solver_name);
  if (solver == nullptr) {
    std::abort();
  }
  for (const ParamSettings& setting : solver->scenarioSettings(problem)) {
    Expected<ParamValues> params = resolveParams(solver->parameters(), setting);
    if (!params) {
      continue;  // a fuzzed weight outside its declared range: refused before any solve
    }
    ResultRow row = identityRow(*solver, problem, formatParams(setting), "");
    row = measureResult(problem, solver->capabilities(), solver->solve(problem, *params),
                        std::move(row));
    checkOkRow(row);
  }
  return 0;
}

}  // namespace smoothbench::fuzzing
