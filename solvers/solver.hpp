// The solver interface: a Problem goes in, a Result comes out.
//
// Every solver (the composite-energy method in solvers/, the compared methods in baselines/)
// implements Solver. The harness, not the solver, measures time and metrics. Nothing throws
// across Solver::solve(): an exception escaping solveImpl() becomes status kInternalError.
//
// Conventions every solver follows:
//  - Parameters are declared with their ranges (ParamSpec) and checked once, by resolveParams;
//    a solver reads them without re-checking.
//  - The problem is checked once, by validateProblem (solvers/problem.hpp), inside solve(); a
//    solver relies on its rules without re-checking them.
//  - Every time limit (a `max_time_s` parameter) is elapsed wall-clock time, never CPU time,
//    whatever the library's own limit measures, over the whole solve (all restarts and stages).
//  - Result::summary carries the counts in one meaning across solvers (see SolveSummary).
#pragma once

#include <array>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <new>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <tuple>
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
  kCollision,         // the path meets an obstacle (or keeps less than the clearance the solver was
                      // asked for) and the solver's avoidance could not fix it (message says which)
};

/// Every SolveStatus, in declaration order: the one list the results schema's status table and
/// its tests are checked against (a status added to the enum is added here).
inline constexpr SolveStatus kAllSolveStatuses[] = {
    SolveStatus::kOk,           SolveStatus::kInvalidInput,     SolveStatus::kSingular,
    SolveStatus::kNotConverged, SolveStatus::kIterationLimit,   SolveStatus::kTimeLimit,
    SolveStatus::kUnsupported,  SolveStatus::kNumericalFailure, SolveStatus::kInternalError,
    SolveStatus::kInfeasible,   SolveStatus::kCollision,
};
static_assert(static_cast<int>(SolveStatus::kCollision) + 1 == std::size(kAllSolveStatuses),
              "kAllSolveStatuses must list every SolveStatus");

/// Stable snake_case name used in CSV/JSON ("ok", "invalid_input", "singular", ...).
std::string_view statusName(SolveStatus status);

using DiagnosticValue = std::variant<std::int64_t, double, std::string>;

/// Solver-specific facts in insertion order beyond Result::summary: library return codes,
/// tolerances, words, gradient norms. Iterations, evaluations and the final objective are
/// SolveSummary fields, never diagnostics keys.
class Diagnostics {
 public:
  using Entry = std::pair<std::string, DiagnosticValue>;
  /// Entries held inside the object, without a heap allocation; past this many the list moves
  /// to the heap. A one-curve composite solve sets three: its Result then allocates no list.
  static constexpr std::size_t kInlineCapacity = 4;

  Diagnostics() = default;
  Diagnostics(const Diagnostics& other);
  Diagnostics(Diagnostics&& other) noexcept;  // leaves `other` empty
  Diagnostics& operator=(const Diagnostics& other);
  Diagnostics& operator=(Diagnostics&& other) noexcept;
  ~Diagnostics() { clearInline(); }

  /// Sets `key` (replacing its value when already set, keeping its place). Defined here so that
  /// a new key given as a literal is copied without a call (it runs inside every timed solve).
  template <class Value>
  void set(std::string_view key, Value&& value) {
    put</*look_up=*/true>(key, std::forward<Value>(value));
  }
  /// Appends `key`, which must not be set yet (asserted): set() without the lookup, for a hot
  /// path that sets a few distinct literal keys once each.
  template <class Value>
  void add(std::string_view key, Value&& value) {
    assert(!find(key) && "Diagnostics::add: key already set (use set)");
    put</*look_up=*/false>(key, std::forward<Value>(value));
  }
  const DiagnosticValue* find(std::string_view key) const;
  std::span<const Entry> entries() const {
    return spilled_.empty() ? std::span<const Entry>(inlineEntries(), inline_count_)
                            : std::span<const Entry>(spilled_);
  }
  /// The same entries in the same order.
  bool operator==(const Diagnostics& other) const;

 private:
  Entry* inlineEntries() { return std::launder(reinterpret_cast<Entry*>(inline_)); }
  const Entry* inlineEntries() const {
    return std::launder(reinterpret_cast<const Entry*>(inline_));
  }
  // set() and add(): a new key goes into the inline storage while it has room (looked up first
  // unless the caller knows it is new); anything else to setOther().
  template <bool look_up, class Value>
  void put(std::string_view key, Value&& value) {
    if (spilled_.empty() && inline_count_ < kInlineCapacity && (!look_up || !findInline(key))) {
      new (inlineEntries() + inline_count_)
          Entry(std::piecewise_construct, std::forward_as_tuple(key),
                std::forward_as_tuple(std::forward<Value>(value)));
      ++inline_count_;
      return;
    }
    setOther(key, DiagnosticValue(std::forward<Value>(value)));
  }
  bool findInline(std::string_view key) const {
    for (std::size_t i = 0; i < inline_count_; ++i) {
      if (inlineEntries()[i].first == key) return true;
    }
    return false;
  }
  // set() for a key already present, or past the inline capacity.
  void setOther(std::string_view key, DiagnosticValue value);
  void clearInline() noexcept;
  void append(const Entry* first, const Entry* last);

  // Entries [0, inline_count_) are constructed here while the list is not spilled; the storage
  // is raw so that an empty or short list costs nothing to make and destroy.
  alignas(Entry) unsigned char inline_[kInlineCapacity * sizeof(Entry)];
  std::size_t inline_count_ = 0;
  std::vector<Entry> spilled_;  // every entry, once more than kInlineCapacity were set
};

/// What `Result::path` holds.
enum class PathKind {
  kNone,         // no path (typical for a failure)
  kAnswer,       // the solver's answer (always, when the status is kOk)
  kLastIterate,  // a failed iterative run's last iterate, kept for inspection; never measured
};

/// Typed facts every solver may report, one meaning across solvers (results columns
/// `iterations`, `evaluations`, `objective`). Empty means "not applicable or not counted".
struct SolveSummary {
  /// Iterations of the method itself (optimizer iterations, exchange rounds, search steps), not
  /// function evaluations. Empty for a direct method (closed form, one linear solve), and when
  /// the library does not count them (NLopt counts evaluations only): never a copy of evaluations.
  std::optional<long> iterations;
  /// Evaluations of the objective (with or without its gradient).
  std::optional<long> evaluations;
  /// Final value of the objective the solver minimized, in the solver's own terms (the harness's
  /// metrics, not this, are what the report compares).
  std::optional<double> objective;
  PathKind path_kind = PathKind::kNone;
  /// End conditions of the poses this answer leaves free by design, which the harness then does
  /// not check (bench/measure/constraint_check.hpp; the row's message says so): the end pitch
  /// (the Dubins airplane flies at one climb angle, end_pitch=path) and the end speeds |P'| (a
  /// method that optimizes them, the optimized PH quintic).
  bool free_end_pitch = false;
  bool free_end_speed = false;
};

/// What a solver is and what it can take, as data: the runner and the reporter read this and never
/// name a solver.
struct SolverCapabilities {
  enum class Method {
    kDirect,     // closed form or one linear solve: cost known in advance
    kIterative,  // an optimizer or search whose cost depends on convergence
  };
  /// One sentence for the report: what the method minimizes or computes, over which family.
  std::string_view minimizes;
  Method method = Method::kDirect;
  /// Whether several solves may run at the same time on different threads (the runner's --jobs).
  /// False for a solver built on a library with global state (Ipopt with MUMPS is one); the
  /// runner then never runs two of its solves at once.
  bool thread_safe = true;
  bool planar = true;   // accepts 2D problems (else Solver::solve answers kUnsupported)
  bool spatial = true;  // accepts 3D problems (else Solver::solve answers kUnsupported)
  /// Honours Problem::control_points (fixed explicit control points) rather than only the poses.
  bool explicit_control_points = false;
  /// Honours Problem::end_curvature_zero (zero curvature at both ends).
  bool zero_curvature_ends = false;
  /// Passes through Problem::waypoints. A solver without it is never given a problem with
  /// waypoints: Solver::solve answers kUnsupported.
  bool waypoints = false;
  /// Avoids Problem::obstacles. A solver without it still solves; the harness's clearance metric
  /// shows whether its path collides.
  bool obstacles = false;
};

struct Result {
  /// Defaults make an unfilled result obvious: not ok, with a message saying so.
  SolveStatus status = SolveStatus::kInternalError;
  std::string message = "no result set";  // short: fits the small-string buffer, no allocation
  /// The path. On success it is non-empty and starts and ends at the problem's poses. On failure
  /// it may be empty or hold the last iterate (summary.path_kind says which); the harness
  /// measures it only when status is kOk.
  Path path;
  SolveSummary summary;
  /// Solver-specific facts beyond the summary (library return codes, tolerances, words, ...).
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

  /// What the solver is and what it can take (see SolverCapabilities).
  virtual SolverCapabilities capabilities() const = 0;

  /// Solves `problem` with resolved `params` (see resolveParams). Never throws. Before solveImpl
  /// runs: validateProblem (a broken rule gives kInvalidInput), then the capabilities (a
  /// dimension the solver does not take gives kUnsupported). After it: an ok result without a
  /// path becomes kInternalError; summary.path_kind is kAnswer when ok and kNone without a path.
  /// On the success path this allocates nothing beyond what solveImpl allocates.
  Result solve(const Problem& problem, const ParamValues& params) const noexcept;

 protected:
  /// The solver's work. May throw; solve() turns an exception into a kInternalError result.
  virtual Result solveImpl(const Problem& problem, const ParamValues& params) const = 0;

 private:
  /// solveImpl, then the checks on its result (see solve()).
  Result checkedSolveImpl(const Problem& problem, const ParamValues& params) const;
};

}  // namespace smoothbench
