#include "solvers/solver.hpp"

#include <algorithm>
#include <exception>
#include <string>

namespace smoothbench {

std::string_view statusName(SolveStatus status) {
  switch (status) {
    case SolveStatus::kOk:
      return "ok";
    case SolveStatus::kInvalidInput:
      return "invalid_input";
    case SolveStatus::kSingular:
      return "singular";
    case SolveStatus::kNotConverged:
      return "not_converged";
    case SolveStatus::kIterationLimit:
      return "iteration_limit";
    case SolveStatus::kTimeLimit:
      return "time_limit";
    case SolveStatus::kUnsupported:
      return "unsupported";
    case SolveStatus::kNumericalFailure:
      return "numerical_failure";
    case SolveStatus::kInternalError:
      return "internal_error";
    case SolveStatus::kInfeasible:
      return "infeasible";
    case SolveStatus::kCollision:
      return "collision";
  }
  return "internal_error";
}

Diagnostics::Diagnostics(const Diagnostics& other) {
  const auto entries = other.entries();
  append(entries.data(), entries.data() + entries.size());
}

Diagnostics::Diagnostics(Diagnostics&& other) noexcept : spilled_(std::move(other.spilled_)) {
  Entry* from = other.inlineEntries();
  for (std::size_t i = 0; i < other.inline_count_; ++i) {
    new (inlineEntries() + i) Entry(std::move(from[i]));
  }
  inline_count_ = other.inline_count_;
  other.clearInline();
  other.spilled_.clear();
}

Diagnostics& Diagnostics::operator=(const Diagnostics& other) {
  if (this != &other) {
    Diagnostics copy(other);
    *this = std::move(copy);
  }
  return *this;
}

Diagnostics& Diagnostics::operator=(Diagnostics&& other) noexcept {
  if (this != &other) {
    // The move constructor is the one place that moves the inline entries.
    this->~Diagnostics();
    new (this) Diagnostics(std::move(other));
  }
  return *this;
}

void Diagnostics::clearInline() noexcept {
  Entry* entries = inlineEntries();
  for (std::size_t i = 0; i < inline_count_; ++i) entries[i].~Entry();
  inline_count_ = 0;
}

void Diagnostics::append(const Entry* first, const Entry* last) {
  for (; first != last; ++first) setOther(first->first, first->second);
}

void Diagnostics::setOther(std::string_view key, DiagnosticValue value) {
  if (spilled_.empty()) {
    Entry* entries = inlineEntries();
    for (std::size_t i = 0; i < inline_count_; ++i) {
      if (entries[i].first == key) {
        entries[i].second = std::move(value);
        return;
      }
    }
    if (inline_count_ < kInlineCapacity) {
      new (entries + inline_count_) Entry(std::piecewise_construct, std::forward_as_tuple(key),
                                          std::forward_as_tuple(std::move(value)));
      ++inline_count_;
      return;
    }
    // One allocation for a typical iterative solver's entries.
    spilled_.reserve(2 * kInlineCapacity + 1);
    for (std::size_t i = 0; i < inline_count_; ++i) spilled_.push_back(std::move(entries[i]));
    clearInline();
  } else {
    for (auto& entry : spilled_) {
      if (entry.first == key) {
        entry.second = std::move(value);
        return;
      }
    }
  }
  spilled_.emplace_back(std::piecewise_construct, std::forward_as_tuple(key),
                        std::forward_as_tuple(std::move(value)));
}

const DiagnosticValue* Diagnostics::find(std::string_view key) const {
  for (const auto& entry : entries()) {
    if (entry.first == key) return &entry.second;
  }
  return nullptr;
}

bool Diagnostics::operator==(const Diagnostics& other) const {
  const auto mine = entries();
  const auto theirs = other.entries();
  return std::equal(mine.begin(), mine.end(), theirs.begin(), theirs.end());
}

Result Result::failure(SolveStatus status, std::string message) {
  Result result;
  result.status = status;
  result.message = std::move(message);
  return result;
}

std::vector<ParamSettings> Solver::scenarioSettings(const Problem&) const {
  return {{}};
}

namespace {

// Built only on failure, so that a solve that goes ahead allocates nothing here.
Result unsupportedDimension(std::string_view solver, int dim) {
  return Result::failure(SolveStatus::kUnsupported,
                         std::string(solver) + " does not take " + std::to_string(dim) +
                             "D problems (its capabilities: " + (dim == 2 ? "3D" : "2D") +
                             " only)");
}

}  // namespace

// Inlined into solve(), its one caller.
[[gnu::always_inline]] inline Result Solver::checkedSolveImpl(const Problem& problem, const ParamValues& params) const {
  // One named result and one return, so that it is built in the caller's place.
  Result result = solveImpl(problem, params);
  if (result.ok() && result.path.empty()) {
    result.status = SolveStatus::kInternalError;
    result.message = std::string(name()) + " reported ok but returned no path";
    result.summary = SolveSummary{};
  }
  if (result.ok()) {
    result.summary.path_kind = PathKind::kAnswer;
  } else if (result.path.empty()) {
    result.summary.path_kind = PathKind::kNone;
  }
  return result;
}

Result Solver::solve(const Problem& problem, const ParamValues& params) const noexcept {
  try {
    if (auto valid = validateProblem(problem); !valid) {
      return Result::failure(SolveStatus::kInvalidInput, valid.error());
    }
    const SolverCapabilities can = capabilities();
    if (!(problem.dim == 2 ? can.planar : can.spatial)) {
      return unsupportedDimension(name(), problem.dim);
    }
    if (!problem.waypoints.empty() && !can.waypoints) {
      return Result::failure(SolveStatus::kUnsupported,
                             std::string(name()) + " does not take waypoints (the problem has " +
                                 std::to_string(problem.waypoints.size()) + ")");
    }
    return checkedSolveImpl(problem, params);  // constructed in place: no Result is moved
  } catch (const std::exception& e) {
    try {
      return Result::failure(SolveStatus::kInternalError,
                             std::string(name()) + " threw: " + e.what());
    } catch (...) {
      return Result{};
    }
  } catch (...) {
    return Result::failure(SolveStatus::kInternalError,
                           std::string(name()) + " threw an unknown exception");
  }
}


}  // namespace smoothbench
