// The solver interface: a Problem goes in, a Result comes out.
//
// Every solver (the composite-energy method in solvers/, the compared methods in baselines/)
// implements Solver. The harness, not the solver, measures time and metrics. Nothing throws
// across Solver::solve(): an exception escaping solveImpl() becomes status kInternalError.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "solvers/parameters.hpp"
#include "solvers/path.hpp"
#include "solvers/problem.hpp"

namespace smoothbench {

enum class SolveStatus {
  kOk,                // path is the solver's answer
  kInvalidInput,      // the problem or parameters break a rule of this solver (message says which)
  kSingular,          // the minimizer is not unique (singular system)
  kNotConverged,      // an iterative method stopped without meeting its tolerance
  kIterationLimit,    // max iterations / evaluations reached
  kTimeLimit,         // max time reached
  kUnsupported,       // the solver cannot handle this kind of problem (e.g. 3D, helix climbs)
  kNumericalFailure,  // NaN / Inf met, or an internal numerical breakdown
  kInternalError,     // a library threw, or the solver returned nothing
  kInfeasible,        // no answer meets the problem's constraints (message: the closest reached)
};

/// Stable snake_case name used in CSV/JSON ("ok", "invalid_input", "singular", ...).
std::string_view statusName(SolveStatus status);

using DiagnosticValue = std::variant<std::int64_t, double, std::string>;

/// Solver-specific facts in insertion order: iterations, evaluations, library return codes,
/// final objective, tolerances. Iterative solvers report "iterations" (the runner's column).
class Diagnostics {
 public:
  void set(std::string key, DiagnosticValue value);
  const DiagnosticValue* find(std::string_view key) const;
  const std::vector<std::pair<std::string, DiagnosticValue>>& entries() const { return entries_; }

 private:
  std::vector<std::pair<std::string, DiagnosticValue>> entries_;
};

struct Result {
  /// Defaults make an unfilled result obvious: not ok, with a message saying so.
  SolveStatus status = SolveStatus::kInternalError;
  std::string message = "no result set";  // short: fits the small-string buffer, no allocation
  /// The path. On success it is non-empty and starts and ends at the problem's poses. On failure
  /// it may be empty or hold the last iterate (then message says so); the harness measures it
  /// only when status is kOk.
  Path path;
  Diagnostics diagnostics;

  bool ok() const { return status == SolveStatus::kOk; }
  static Result failure(SolveStatus status, std::string message);
};

class Solver {
 public:
  virtual ~Solver() = default;

  /// Registry name, e.g. "composite", "exact-bending", "dubins".
  virtual std::string_view name() const = 0;
  /// One line for `smoothbench list`.
  virtual std::string_view description() const = 0;
  /// Declared parameters (name, type, default, range).
  virtual const std::vector<ParamSpec>& parameters() const = 0;
  /// Settings a scenario asks this solver to run with. Default: one setting, all defaults. The
  /// composite solver returns one setting per entry of the scenario's `weights`.
  virtual std::vector<ParamSettings> scenarioSettings(const Problem& problem) const;

  /// Whether several solves of this solver may run at the same time on different threads (the
  /// runner's --jobs). False for a solver built on a library with global state (Ipopt with MUMPS
  /// is one); the runner then never runs two of its solves at once. Default: true.
  virtual bool allowsConcurrentSolves() const { return true; }

  /// Solves `problem` with resolved `params` (see resolveParams). Never throws.
  Result solve(const Problem& problem, const ParamValues& params) const noexcept;

 protected:
  /// The solver's work. May throw; solve() turns an exception into a kInternalError result.
  virtual Result solveImpl(const Problem& problem, const ParamValues& params) const = 0;
};

}  // namespace smoothbench
