// A solver written in Python: smoothbench.register_solver(name, solve, ...) makes one of these,
// which the harness runs like a built-in solver (validation, constraint check, metrics, timing,
// isolation). It speaks the external protocol (bench/external/external_protocol.hpp) without a
// process: solve(request: dict) -> response: dict, the same keys and rules as the JSON lines of
// an external solver ("id" in the answer optional). Name, description, parameters and
// capabilities are an external solver's manifest, checked by the same parser and messages.
//
// What a Python failure becomes (never an exception across Solver::solve): an exception raised
// by the callable gives status internal_error with the message "python solver '<name>' raised
// <Type>: <text>"; an answer that is not a dict, or breaks the protocol, internal_error with the
// field, value and rule ("garbage from ..."); an answer that is ok but misses the scenario's
// constraints is judged by the harness (constraint_violation). In an isolated run (the default)
// each solve runs in a forked worker process holding its own copy of the interpreter, so a solver
// that crashes or hangs costs its row (crashed, time_limit), as for a C++ solver.
//
// Every call takes the GIL; the solver declares itself not thread-safe, so an in-process run
// never runs two of its solves at once.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>

#include "bench/external/external_manifest.hpp"
#include "solvers/solver.hpp"

namespace smoothbench::python {

/// What register_solver was given: the callable and its manifest (command unused).
struct PythonSolverDefinition {
  ExternalManifest manifest;
  pybind11::object function;
};

/// A Solver for `definition` (shared: every registry made for a command holds one).
std::unique_ptr<Solver> makePythonSolver(std::shared_ptr<const PythonSolverDefinition> definition);

}  // namespace smoothbench::python
