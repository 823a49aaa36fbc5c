// exact-bending: minimizes the exact bending energy ∫κ² ds = ∫0^1 |P'×P''|² / |P'|⁵ dt over the
// same movable control points as the composite solver, with NLopt. Through waypoints it minimizes
// the sum of the segments' ∫κ² ds over the free points z of the same C2 chain parametrization as
// the composite joint solve (baselines/bezier_variables.hpp), gradients by the chain rule.
//
// The objective is bendingEnergyFixed on the fixed, end-graded Gauss–Legendre rule of
// baselines/graded_rule.hpp (smooth and differentiable, so gradient-based methods see one
// consistent function); its quadrature error is far below the optimizer tolerance for degrees up to
// 20 (checked against the adaptive bendingEnergy in tests/baselines/exact_bending_test.cpp). The
// fixed points are never touched.
//
// Near-cusps: a candidate whose exact minimum speed (minSpeed, root-found) is below a tenth of its
// mean speed can hide a curvature spike between the nodes; such a candidate is valued by the
// adaptive bendingEnergy (the true, large value, so line searches back off). Runaway: ∫κ²ds
// scales like 1/size, and on some problems (the U-turn corpus-3d-descent-deg8) it decreases
// towards 0 as the interior points run off: a candidate reaching 1e3 fixed-point scales (from the
// path's first point) stops the run with status not_converged ("no minimizer"). Diagnostics add
// near_cusp_evaluations, runaway (yes/no), adaptive_objective and fine_rule.
//
// A chain differs in three rules (one curve keeps the ones above, so its results are unchanged):
// the near-cusp test is made segment by segment and a slow segment is valued on the fine rule,
// value and gradient (chainSegmentValue; the adaptive value only where that rule misses the
// spike); a candidate beyond 1e3 scales or farther than one scale from the best point is rejected
// (valued like a non-finite one) and the run is a runaway only when an improving point reaches
// 1e2 scales (kRunawayBestExtent, kChainTrialRadius); LBFGS's FAILURE stop is decided by the
// gradient test like the other stalls (isStall).
//
// Parameters: algorithm, rel_tolerance, gradient_tolerance, max_evaluations, max_time_s (wall
// clock: our steady_clock budget over all restarts, each run given what is left as NLopt's
// maxtime, which NLopt also measures in wall time), init (see specs below). NLopt is restarted
// from the best point while it stops with the relative gradient norm above gradient_tolerance (at
// most 20 restarts, within the budgets).
// Summary: evaluations (objective evaluations over all restarts), objective (final fixed-rule
// ∫κ²ds); iterations empty: NLopt counts evaluations only, not iterations of its algorithms.
// Diagnostics: nlopt_result, restarts, gradient_norm (Euclidean norm over the movable
// coordinates, or over z for a chain), relative_gradient_norm (gradient_norm · scale /
// max(objective, 1/scale), scale = BezierVariables::scale), init; for a chain also segments,
// movable_unknowns (the size of z) and far_trials (candidates rejected beyond 1e3 scales). On a
// status other than ok the path holds the best iterate found (the message says so;
// summary.path_kind = kLastIterate).
//
// Code: BendingRestarts holds the state of one solve and names its steps (budgetSpent, runOnce,
// switchToFineRule, result); the objective NLopt calls is BendingObjective
// (baselines/bending_objective.hpp), and NLopt runs through runNlopt, whose solveStatusOf says what
// a stop means (baselines/nlopt_glue.hpp).
#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "baselines/bending_objective.hpp"
#include "baselines/bezier_variables.hpp"
#include "baselines/graded_rule.hpp"
#include "baselines/initial_guess.hpp"
#include "baselines/nlopt_glue.hpp"
#include "baselines/time_limit.hpp"
#include "solvers/exact_functionals.hpp"
#include "solvers/solver.hpp"

namespace smoothbench {
namespace {

// Restarts of NLopt after a stop away from a stationary point (BendingRestarts).
constexpr int kMaxRestarts = 20;
// The fine uniform rule a run moves to when the graded one misses a near-cusp's spike
// (16 × 128 = 2048 nodes).
constexpr int kFineRulePoints = 16;
constexpr int kFineRuleIntervals = 128;

const std::vector<std::string>& algorithmNames() {
  static const std::vector<std::string> names{"LD_LBFGS", "LD_SLSQP", "LN_BOBYQA", "LN_SBPLX"};
  return names;
}

nlopt::algorithm algorithmFromName(const std::string& name) {
  if (name == "LD_SLSQP") return nlopt::LD_SLSQP;
  if (name == "LN_BOBYQA") return nlopt::LN_BOBYQA;
  if (name == "LN_SBPLX") return nlopt::LN_SBPLX;
  return nlopt::LD_LBFGS;
}

// A stop that the gradient test decides (restart or converged). In a chain also LBFGS's generic
// FAILURE: it is how its line search ends when no step makes progress any more, which at the
// minimizer of a chain (tens to hundreds of unknowns) is rounding.
bool isStall(nlopt::result code, bool chain) {
  return code == nlopt::SUCCESS || code == nlopt::STOPVAL_REACHED || code == nlopt::FTOL_REACHED ||
         code == nlopt::XTOL_REACHED || code == nlopt::ROUNDOFF_LIMITED ||
         (chain && code == nlopt::FAILURE);
}

// The restarts of one solve: their state, and their steps by name. NLopt's f- and x-based stops
// fire early in the flat valleys of ∫κ²ds (an energy change of 1e−9 can move the points by 1e−2
// of the scale), so a stop counts as converged only when the gradient is small too; otherwise
// run() restarts NLopt from the best point (fresh quasi-Newton memory) within what is left of the
// evaluation and time budgets, and moves to the fine rule when the graded one misses a
// near-cusp's spike (switchToFineRule). result() turns how it ended into the outcome.
class BendingRestarts {
 public:
  BendingRestarts(const ParamValues& params, const Deadline& deadline,
                  const BezierVariables& variables)
      : params_(params),
        deadline_(deadline),
        variables_(variables),
        scale_(variables.scale()),
        gradient_tolerance_(params.real("gradient_tolerance")),
        max_evaluations_(params.integer("max_evaluations")),
        fine_rule_(gaussLegendreRule(kFineRulePoints, kFineRuleIntervals)),
        x_(variables.start()) {
    objective_.variables = &variables_;
    objective_.rule = &endGradedGaussLegendreRule();
    objective_.x_scale = scale_;
    objective_.chain = variables_.isChain();
    objective_.fine_rule = &fine_rule_;
    state_ = measure(variables_, objective_, x_, scale_);
  }

  void run();
  Result result() const;

 private:
  std::optional<nlopt::result> budgetSpent(double seconds_left) const;
  void runOnce(double seconds_left);
  bool ruleResolves();
  void switchToFineRule();
  bool onFineRule() const { return objective_.rule == &fine_rule_; }
  void describe(double adaptive_value, Result& result) const;

  const ParamValues& params_;
  const Deadline& deadline_;
  const BezierVariables& variables_;
  const double scale_;
  const double gradient_tolerance_;
  const long max_evaluations_;  // over all restarts
  const QuadratureRule& fine_rule_;

  BendingObjective objective_;
  std::vector<double> x_;  // the best point found
  Stationarity state_;     // at x_
  nlopt::result code_ = nlopt::SUCCESS;
  std::string library_message_;  // of the last NLopt run
  int restarts_ = 0;
};

void BendingRestarts::run() {
  while (variables_.size() > 0) {
    // Read once: NLopt takes a maxtime ≤ 0 as no limit at all.
    const double seconds_left = deadline_.secondsLeft();
    if (const std::optional<nlopt::result> spent = budgetSpent(seconds_left)) {
      code_ = *spent;
      return;
    }
    runOnce(seconds_left);
    const bool stall = isStall(code_, objective_.chain);
    if (stall && !onFineRule() && !ruleResolves()) {
      // The optimizer found a curve whose curvature spikes between the nodes (a near-cusp the
      // graded rule cannot see): continue on the fine rule, where the spike is visible.
      switchToFineRule();
      continue;
    }
    if (!stall || state_.relative_gradient <= gradient_tolerance_) return;
    if (restarts_ == kMaxRestarts) return;
    ++restarts_;
  }
}

// MAXEVAL_REACHED or MAXTIME_REACHED when nothing is left of a budget for another run.
std::optional<nlopt::result> BendingRestarts::budgetSpent(double seconds_left) const {
  if (max_evaluations_ - objective_.evaluations <= 0) return nlopt::MAXEVAL_REACHED;
  if (seconds_left <= 0.0) return nlopt::MAXTIME_REACHED;
  return std::nullopt;
}

// One NLopt run from x_ with what is left of the budgets; x_ becomes the best point seen (NLopt's
// own x may be a rejected trial after a throw).
void BendingRestarts::runOnce(double seconds_left) {
  objective_.value_scale = 1.0 / std::max(std::abs(state_.value), 1.0 / scale_);
  const long evaluations_left = max_evaluations_ - objective_.evaluations;
  const NloptStop stop = runNlopt([&] {
    nlopt::opt opt(algorithmFromName(params_.choice("algorithm")),
                   static_cast<unsigned>(x_.size()));
    opt.set_min_objective(&BendingObjective::call, &objective_);
    opt.set_ftol_rel(1e-15);
    opt.set_xtol_rel(params_.real("rel_tolerance"));
    opt.set_maxeval(static_cast<int>(std::min<long>(evaluations_left, 2000000000L)));
    opt.set_maxtime(seconds_left);
    // Derivative-free methods need a first step: a tenth of the fixed-point scale.
    opt.set_initial_step(0.1);
    std::vector<double> scaled_x(x_.size());
    for (size_t k = 0; k < x_.size(); ++k) scaled_x[k] = x_[k] / objective_.x_scale;
    double value = 0.0;
    return opt.optimize(scaled_x, value);
  });
  code_ = stop.code;
  library_message_ = stop.library_message;
  if (!objective_.best_x.empty()) x_ = objective_.best_x;
  state_ = measure(variables_, objective_, x_, scale_);
}

// Does the objective's rule integrate the path at x_ as the adaptive metric does? (For a chain:
// does the objective, whose slow segments are on the fine rule?)
bool BendingRestarts::ruleResolves() {
  const std::vector<ControlPoints> segments = variables_.segmentsAt(x_.data());
  const double adaptive = adaptiveBending(segments);
  return std::abs(objectiveBending(segments, objective_) - adaptive) <=
         BendingObjective::kRuleAgreement * std::max(adaptive, 1.0 / scale_);
}

// The run goes on from x_ on the fine rule, as a restart with a fresh best point.
void BendingRestarts::switchToFineRule() {
  objective_.rule = &fine_rule_;
  objective_.best_x.clear();
  objective_.best_value = std::numeric_limits<double>::infinity();
  state_ = measure(variables_, objective_, x_, scale_);
  ++restarts_;
}

Result BendingRestarts::result() const {
  const std::vector<ControlPoints> final_segments = variables_.segmentsAt(x_.data());
  const double adaptive_value = adaptiveBending(final_segments);
  Result result;
  result.path = chainPath(final_segments);
  result.summary.evaluations = objective_.evaluations;
  result.summary.objective = state_.value;
  // Every outcome keeps this path: the best iterate, or the answer when ok.
  result.summary.path_kind = PathKind::kLastIterate;
  result.diagnostics.set("nlopt_result", nloptResultName(code_));
  result.diagnostics.set("restarts", static_cast<std::int64_t>(restarts_));
  result.diagnostics.set("near_cusp_evaluations", static_cast<std::int64_t>(objective_.near_cusp));
  result.diagnostics.set("runaway", std::string(objective_.runaway ? "yes" : "no"));
  result.diagnostics.set("gradient_norm", state_.gradient_norm);
  result.diagnostics.set("relative_gradient_norm", state_.relative_gradient);
  result.diagnostics.set("init", params_.choice("init"));
  if (variables_.isChain()) {
    result.diagnostics.set("segments", static_cast<std::int64_t>(variables_.segmentCount()));
    result.diagnostics.set("movable_unknowns", static_cast<std::int64_t>(variables_.size()));
    result.diagnostics.set("far_trials", static_cast<std::int64_t>(objective_.far_trials));
  }
  if (std::isfinite(state_.value)) {
    result.diagnostics.set("adaptive_objective", adaptive_value);
    result.diagnostics.set("fine_rule", std::string(onFineRule() ? "yes" : "no"));
  }
  describe(adaptive_value, result);
  return result;
}

// The status and the message.
void BendingRestarts::describe(double adaptive_value, Result& result) const {
  const std::string facts =
      " (" + nloptResultName(code_) + ", " + std::to_string(objective_.evaluations) +
      " evaluations, " + std::to_string(restarts_) +
      " restarts, ∫κ²ds = " + formatNumber(state_.value) + ", relative gradient norm " +
      formatNumber(state_.relative_gradient) + ")";
  const std::string holds_iterate = "; the path holds the best iterate found";
  if (!std::isfinite(state_.value)) {
    result.status = SolveStatus::kNumericalFailure;
    result.message = "the bending energy is not finite at the best iterate" + facts;
    return;
  }
  if (objective_.runaway) {
    result.status = SolveStatus::kNotConverged;
    result.message =
        "no minimizer: ∫κ²ds keeps decreasing as the curve grows (" +
        (objective_.chain
             ? "a descent step reached " + formatNumber(BendingObjective::kRunawayBestExtent)
             : "a candidate reached " + formatNumber(BendingObjective::kRunawayExtent)) +
        " fixed-point scales; ∫κ²ds scales like 1/size, its infimum here is not attained)" + facts +
        holds_iterate;
    return;
  }
  if (std::abs(adaptive_value - state_.value) >
      BendingObjective::kRuleAgreement * std::max(adaptive_value, 1.0 / scale_)) {
    result.status = SolveStatus::kNumericalFailure;
    result.message =
        "the fixed quadrature rule does not resolve the final curve (fixed-rule "
        "∫κ²ds = " +
        formatNumber(state_.value) + ", adaptive " + formatNumber(adaptive_value) +
        "): the curvature spikes between nodes" + facts + holds_iterate;
    return;
  }
  if (variables_.size() == 0) {
    result.status = SolveStatus::kOk;
    result.summary.path_kind = PathKind::kAnswer;
    result.message = "no movable control point: the curve is fixed";
    return;
  }
  if (isStall(code_, objective_.chain)) {
    // Includes ROUNDOFF_LIMITED (rounding prevents progress, typically at the optimum to
    // machine precision): for every stop of this kind the gradient decides.
    if (state_.relative_gradient <= gradient_tolerance_) {
      result.status = SolveStatus::kOk;
      result.summary.path_kind = PathKind::kAnswer;
      result.message = "converged: relative gradient norm below gradient_tolerance" + facts;
    } else {
      result.status = SolveStatus::kNotConverged;
      result.message = "NLopt stopped " + std::to_string(restarts_ + 1) +
                       " times with the relative gradient norm above gradient_tolerance = " +
                       formatNumber(gradient_tolerance_) + facts + holds_iterate;
    }
    return;
  }
  result.status = solveStatusOf(code_);
  switch (code_) {
    case nlopt::MAXEVAL_REACHED:
      result.message = "max_evaluations reached" + facts + holds_iterate;
      break;
    case nlopt::MAXTIME_REACHED:
      result.message = "max_time_s reached" + facts + holds_iterate;
      break;
    case nlopt::FORCED_STOP:
      result.message = "stopped after repeated non-finite bending energies" + facts + holds_iterate;
      break;
    case nlopt::FAILURE:
      result.message = "NLopt failed: " + library_message_ + facts + holds_iterate;
      break;
    default:
      result.message = "NLopt error: " + library_message_ + facts + holds_iterate;
      break;
  }
}

class ExactBendingSolver final : public Solver {
 public:
  std::string_view name() const override { return "exact-bending"; }
  std::string_view description() const override {
    return "minimizes the exact bending energy ∫κ² ds over the movable control points (NLopt)";
  }
  const std::vector<ParamSpec>& parameters() const override {
    static const std::vector<ParamSpec> specs{
        ParamSpec::choice("algorithm", algorithmNames(), "LD_LBFGS",
                          "NLopt algorithm: gradient-based LD_* (exact gradients) or "
                          "derivative-free LN_*"),
        ParamSpec::real("rel_tolerance", 1e-10, ParamRange::openClosed(0.0, 1e-1),
                        "NLopt's relative stopping tolerance on the objective and on x"),
        ParamSpec::real("gradient_tolerance", 1e-6, ParamRange::openClosed(0.0, 1e-1),
                        "a stop counts as converged only if |∇∫κ²ds|·scale/∫κ²ds is below "
                        "this (dimensionless; scale = largest distance between fixed points)"),
        ParamSpec::integer("max_evaluations", 20000, 1, 1000000000,
                           "maximum number of objective evaluations (over all restarts)"),
        maxTimeParam("over all restarts"),
        initParamSpec("w1=0,w2=1"),
    };
    return specs;
  }
  SolverCapabilities capabilities() const override {
    SolverCapabilities can;
    can.minimizes =
        "the exact bending energy ∫κ² ds over the same movable control points as the composite "
        "solver (through waypoints: Σ over the segments, over the free points of its joint C2 "
        "chain) (NLopt, gradient-based by default)";
    can.method = SolverCapabilities::Method::kIterative;
    can.thread_safe = true;  // NLopt keeps no global state for these algorithms
    can.planar = true;
    can.spatial = true;
    can.explicit_control_points = true;
    can.zero_curvature_ends = true;
    can.waypoints = true;  // the composite joint solve's C2 chain (bezier_variables.hpp)
    return can;
  }

 protected:
  Result solveImpl(const Problem& problem, const ParamValues& params) const override {
    const Deadline deadline(params.real("max_time_s"));
    CompositeWeights bending_weights;
    bending_weights.w = {0.0, 1.0, 0.0, 0.0};
    auto variables_or = startingVariables(problem, params.choice("init"), bending_weights);
    if (!variables_or) return Result::failure(SolveStatus::kInvalidInput, variables_or.error());
    const BezierVariables variables = std::move(variables_or).value();
    BendingRestarts restarts(params, deadline, variables);
    restarts.run();
    return restarts.result();
  }
};

}  // namespace

std::unique_ptr<Solver> makeExactBendingSolver() {
  return std::make_unique<ExactBendingSolver>();
}

}  // namespace smoothbench
