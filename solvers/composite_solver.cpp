#include "solvers/composite_solver.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>

#include "solvers/bezier_chain.hpp"
#include "solvers/chain_composite.hpp"
#include "solvers/composite_conditioning.hpp"
#include "solvers/composite_energy.hpp"
#include "solvers/energy_matrices.hpp"
#include "solvers/obstacle_splitting.hpp"

namespace smoothbench {
namespace {

constexpr std::string_view kWeightNames[kMaxEnergyOrder] = {"w1", "w2", "w3", "w4"};

constexpr const char* kJoiningJoint = "joint";
constexpr const char* kJoiningSequential = "sequential";
constexpr const char* kAvoidSplit = "split";
constexpr const char* kAvoidOff = "off";

// The declared parameters; w1..w4 are the first four (weightsOf reads them by index).
[[gnu::noinline]] std::vector<ParamSpec> makeCompositeParameters() {
  return {
      ParamSpec::real("w1", 0.0, ParamRange::closed(0.0, 1e6),
                      "weight of the stretching energy E1 = int |P'|^2 dt (controls length)"),
      ParamSpec::real("w2", 0.0, ParamRange::closed(0.0, 1e6),
                      "weight of the bending energy E2 = int |P''|^2 dt (controls smoothness)"),
      ParamSpec::real("w3", 0.0, ParamRange::closed(0.0, 1e6),
                      "weight of the jerk energy E3 = int |P'''|^2 dt (curvature variation)"),
      ParamSpec::real("w4", 0.0, ParamRange::closed(0.0, 1e6),
                      "weight of the snap energy E4 = int |P''''|^2 dt"),
      ParamSpec::choice("joining", {kJoiningJoint, kJoiningSequential}, kJoiningJoint,
                        "segments at waypoints: joint (one minimizer of the total energy over "
                        "every free point, C2 joins) or sequential (the paper's Fig. 9: "
                        "bisector headings, zero curvature at joins); ignored without waypoints"),
      ParamSpec::choice("avoid", {kAvoidSplit, kAvoidOff}, kAvoidSplit,
                        "obstacles: split (insert C2 junctions beside the obstacles the path "
                        "meets and solve again, section 6.2; ok only if the path keeps "
                        "clearance_margin/2) or off (ignore them); no effect without obstacles"),
      ParamSpec::real("clearance_margin", 0.1, ParamRange::openClosed(0.0, 1e6),
                      "metres: a split junction lies this far outside the obstacle, and the "
                      "path must keep half of it from every obstacle"),
      ParamSpec::integer("max_splits", 8, 0, 1000,
                         "at most this many junctions are inserted to avoid obstacles (0: "
                         "check only)"),
  };
}

// Small enough to inline: read inside every timed solve.
const std::vector<ParamSpec>& compositeParameters() {
  static const std::vector<ParamSpec> specs = makeCompositeParameters();
  return specs;
}

// The resolved weights. Values resolved from `specs` (compositeParameters()) itself (the runner's
// case) are read by index: a name lookup per weight would cost a tenth of a degree-6 solve. Others
// (a copy of the specs) by one search in the name-sorted map, in which w1..w4 are the last four
// entries ("avoid", "clearance_margin", "joining", "max_splits" sort before them).
CompositeWeights weightsOf(const ParamValues& params, const std::vector<ParamSpec>& specs) {
  CompositeWeights weights;
  if (params.resolvedFrom(specs)) {
    for (std::size_t k = 0; k < weights.w.size(); ++k) weights.w[k] = params.realAt(k);
    return weights;
  }
  std::size_t k = 0;
  for (auto it = params.all().lower_bound(kWeightNames[0]);
       it != params.all().end() && k < weights.w.size() && it->first == kWeightNames[k]; ++it) {
    weights.w[k++] = std::get<double>(it->second);
  }
  if (k != weights.w.size()) {
    throw std::logic_error("composite: parameters not resolved with its parameters() (w1..w4)");
  }
  return weights;
}

SolveStatus chainStatus(ChainSolveInfo::Failure failure) {
  switch (failure) {
    case ChainSolveInfo::Failure::kSingular:
      return SolveStatus::kSingular;
    case ChainSolveInfo::Failure::kNumericalFailure:
      return SolveStatus::kNumericalFailure;
    default:
      return SolveStatus::kInvalidInput;
  }
}

class CompositeSolver final : public Solver {
 public:
  std::string_view name() const override { return "composite"; }

  std::string_view description() const override {
    return "composite-energy-minimizing Bezier curve (Cao et al. 2025): movable control points "
           "minimize w1*E1 + w2*E2 + w3*E3 + w4*E4, one linear solve";
  }

  const std::vector<ParamSpec>& parameters() const override { return compositeParameters(); }

  SolverCapabilities capabilities() const override {
    SolverCapabilities can;
    can.minimizes =
        "the composite energy w1·E1 + w2·E2 + w3·E3 + w4·E4 (E_k = ∫0^1 |P^(k)|² dt) over the "
        "movable control points of one Bézier curve (a C2 chain of them through waypoints), by "
        "one linear solve";
    can.method = SolverCapabilities::Method::kDirect;
    can.thread_safe = true;  // the energy-matrix cache is built once per degree (call_once)
    can.planar = true;
    can.spatial = true;
    can.explicit_control_points = true;
    can.zero_curvature_ends = true;
    can.waypoints = true;  // a C2 chain, one segment per leg
    can.obstacles = true;  // avoid=split (section 6.2)
    return can;
  }

  // One setting per entry of the scenario's `weights`, holding exactly the weights it gives
  // (w1 and w2 always, w3 and w4 only when present).
  std::vector<ParamSettings> scenarioSettings(const Problem& problem) const override {
    if (problem.weights.empty())
      return {ParamSettings{{"w1", 0.0}, {"w2", 1.0}}};  // format default
    std::vector<ParamSettings> settings;
    for (const auto& entry : problem.weights) {
      ParamSettings setting;
      const size_t count = std::min<size_t>(std::max<size_t>(entry.size(), 2), 4);
      for (size_t k = 0; k < count; ++k) {
        setting[std::string(kWeightNames[k])] = k < entry.size() ? entry[k] : 0.0;
      }
      settings.push_back(std::move(setting));
    }
    return settings;
  }

 protected:
  Result solveImpl(const Problem& problem, const ParamValues& params) const override {
    if (problem.obstacles.empty() || params.choice("avoid") == kAvoidOff) {
      return solvePlain(problem, params);
    }
    SplitSettings settings;
    settings.clearance_margin = params.real("clearance_margin");
    settings.max_splits = static_cast<int>(params.integer("max_splits"));
    return solveAvoidingObstacles(
        problem, settings, [&params](const Problem& split) { return solvePlain(split, params); });
  }

 private:
  // The method without obstacle avoidance: one curve, or a chain through the waypoints.
  static Result solvePlain(const Problem& problem, const ParamValues& params) {
    if (!problem.waypoints.empty()) return solveChain(problem, params);
    return solveCurve(problem, params);
  }

  // One curve. Every path returns the one named result, so that it is built in the caller's
  // place (a Result moved costs a tenth of a degree-6 solve).
  static Result solveCurve(const Problem& problem, const ParamValues& params) {
    Result result;
    BezierTemplate curve;
    if (auto filled = fillBezierTemplate(problem, curve); !filled) {
      result = Result::failure(SolveStatus::kInvalidInput, filled.error());
      return result;
    }

    const CompositeWeights weights = weightsOf(params, compositeParameters());
    CompositeSolveInfo info;
    // Checks the weights first (a failure names the weight, the value and the rule).
    if (auto status = solveCompositeInPlace(curve.points, curve.movable, weights, &info); !status) {
      const bool singular = info.failure == CompositeSolveInfo::Failure::kSingular;
      result = Result::failure(singular ? SolveStatus::kSingular : SolveStatus::kInvalidInput,
                               status.error());
      return result;
    }

    result.status = SolveStatus::kOk;
    result.message.clear();
    result.summary.path_kind = PathKind::kAnswer;  // a direct method: no iterations to count
    result.path.dim = curve.dim();
    // Four new keys into an empty list: added without looking each up (Diagnostics::add).
    result.diagnostics.add("degree", static_cast<std::int64_t>(curve.degree()));
    result.diagnostics.add("movable_points", static_cast<std::int64_t>(info.movable_count));
    result.diagnostics.add("min_pivot_ratio", info.min_pivot_ratio);
    result.diagnostics.add("rcond",
                           compositeReciprocalCondition(curve.degree(), curve.movable, weights));
    // The segment's curve is built in place from the solved points: one copy of them.
    result.path.segments.emplace_back(std::in_place_type<BezierSegment>, std::move(curve.points));
    return result;
  }

 private:
  // A chain through the waypoints, one segment per leg (chain_composite.hpp).
  static Result solveChain(const Problem& problem, const ParamValues& params) {
    if (!problem.control_points.empty()) {  // also refused by validateProblem
      return Result::failure(SolveStatus::kInvalidInput,
                             "composite: explicit control_points cannot be combined with "
                             "waypoints (they describe one curve)");
    }
    const CompositeWeights weights = weightsOf(params, compositeParameters());
    if (auto status = validateWeights(weights); !status) {
      return Result::failure(SolveStatus::kInvalidInput, status.error());
    }
    ChainSolveInfo info;
    std::vector<ControlPoints> segments;
    if (params.choice("joining") == kJoiningSequential) {
      auto solved = solveChainSequential(problem, weights, &info);
      if (!solved) return Result::failure(chainStatus(info.failure), solved.error());
      segments = std::move(*solved);
    } else {
      auto chain = ChainParametrization::build(problem);
      if (!chain) return Result::failure(SolveStatus::kInvalidInput, chain.error());
      auto z = solveChainJoint(*chain, weights, &info);
      if (!z) return Result::failure(chainStatus(info.failure), z.error());
      chain->apply(*z, segments);
    }

    Result result;
    result.status = SolveStatus::kOk;
    result.message.clear();
    result.diagnostics.set("degree", static_cast<std::int64_t>(problem.degree));
    result.diagnostics.set("segments", static_cast<std::int64_t>(segments.size()));
    result.diagnostics.set("movable_points", static_cast<std::int64_t>(info.free_points));
    result.diagnostics.set("movable_unknowns",
                           static_cast<std::int64_t>(info.free_points) * problem.dim);
    result.diagnostics.set("min_pivot_ratio", info.min_pivot_ratio);
    result.path = chainPath(segments);
    return result;
  }
};

}  // namespace

std::unique_ptr<Solver> makeCompositeSolver() {
  return std::make_unique<CompositeSolver>();
}

}  // namespace smoothbench
