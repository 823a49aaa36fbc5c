// exact-length: minimizes the arc length L = ∫0^1 |P'| dt over the same movable control points
// as the composite solver, with Ipopt 3.11 through its C++ TNLP interface (no constraints).
// Through waypoints it minimizes the sum of the segments' lengths over the free points z of the
// same C2 chain parametrization as the composite joint solve (baselines/bezier_variables.hpp;
// gradient and banded Hessian by the chain rule, baselines/smoothed_length_model.hpp).
//
// Why a continuation: L is convex in the control points (the integral of a norm of a linear
// map), so every stationary point is a global minimizer; but its minimizers typically make the
// speed |P'| reach zero at some t (a cusp), where |P'| has a kink and L is not twice
// differentiable, and Newton's method on L itself stalls there (and the fixed rule's sum of
// norms is non-smooth at every node). So Ipopt minimizes the smoothed length
//   L_ε = ∫0^1 √(|P'|² + ε²) dt,  L ≤ L_ε ≤ L + ε,
// smooth and convex (exact Hessian in baselines/arc_length_hessian.hpp), for
// ε = 10⁻² · scale, 10⁻³ · scale, ..., kFinalSmoothingRelative · scale (scale =
// BezierVariables::scale, fixedPointScale for one curve), each stage warm-started from the previous
// one. If the last stage is solved, its point x_ε satisfies L(x_ε) ≤ L_ε(x_ε) ≤ L_ε(x*) ≤ L* + ε:
// within ε of the minimum length (a chain of S segments: L_ε ≤ L + S·ε, within S·ε).
//
// Quadrature: a fixed rule per stage and segment, adapted to the speed of the stage's start curve
// (smoothed_length_model.hpp: pieces bisected until each is integrated to 1e−15 · L; a kink of
// |P'| and the fast, wild parts of high-degree minimizers need it); the last stage is repeated
// while the rule adapted to its result measures a different L. The reported objective is the
// unsmoothed L on the final rule, checked against the harness's adaptive arcLength: if they
// disagree by more than kRuleAgreement (relative) the status is numerical_failure.
//
// Parameters: tolerance (Ipopt tol of the last stage), max_iterations (max_iter, over all
// stages), max_time_s (wall clock, over all stages: Ipopt 3.11's own max_cpu_time measures CPU
// time, so it is left at its default and our intermediate callback stops Ipopt at a steady_clock
// deadline instead), hessian (exact | limited-memory), init (linear | composite with w1=1, w2=0).
// Summary: iterations and evaluations (Ipopt iterations and objective evaluations, over all
// stages), objective (final fixed-rule L).
// Diagnostics: ipopt_status (of the last stage run), stages, stage_summary
// ("ε:status:iterations" per stage), final_smoothing (ε of the last stage, metres), rule_nodes
// (nodes of the final rules, over the segments), adaptive_objective (the harness's L),
// gradient_norm and relative_gradient_norm (of L_ε at the last stage; ∂L/∂p is dimensionless),
// init; for a chain also segments and movable_unknowns (the size of z). On a status other than ok
// the path holds Ipopt's last iterate (the message says so; summary.path_kind = kLastIterate).
//
// Code: LengthContinuation holds the state of one solve and names its steps (runStages,
// repeatOnAdaptedRules, runStage, result); a stage's problem is SmoothedLengthNlp
// (baselines/smoothed_length_nlp.hpp), and every Ipopt solve goes through runIpopt, whose
// solveStatusOf says what a stop means (baselines/ipopt_glue.hpp).
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "baselines/bezier_variables.hpp"
#include "baselines/initial_guess.hpp"
#include "baselines/ipopt_glue.hpp"
#include "baselines/smoothed_length_model.hpp"
#include "baselines/smoothed_length_nlp.hpp"
#include "baselines/time_limit.hpp"
#include "solvers/bezier.hpp"
#include "solvers/exact_functionals.hpp"
#include "solvers/solver.hpp"

namespace smoothbench {
namespace {

// A "search direction too small" stop counts as converged when the gradient norm is below this.
constexpr double kStationaryRelativeGradient = 1e-6;

// Smoothing of the first and the last stage, relative to the fixed-point scale (one decade per
// stage). The last one is the speed floor of the fixed-rule functionals.
constexpr double kFirstSmoothingRelative = 1e-2;
constexpr double kFinalSmoothingRelative = kSpeedFloorRelative;
// Ipopt's tol on the stages before the last (their minimizers are only way points).
constexpr double kStageTolerance = 1e-8;
// After each stage the rules are rebuilt for the current curve (SmoothedLengthModel::adaptRules).
// The last stage is repeated (at most kMaxRuleUpdates times) while its result changes the rules'
// value of L by more than kRuleAgreement (the kink, or a fast part of the curve, moved).
constexpr int kMaxRuleUpdates = 4;
// The fixed-rule L must agree with the adaptive arcLength to this (relative).
constexpr double kRuleAgreement = 1e-11;

// Ends a run early: limits and failures. (Search_Direction_Becomes_Too_Small is decided by the
// gradient.)
bool stopsTheContinuation(Ipopt::ApplicationReturnStatus status) {
  return !ipoptConverged(status) && status != Ipopt::Search_Direction_Becomes_Too_Small;
}

double norm(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x * x;
  return std::sqrt(sum);
}

// The continuation of one solve (see the top of the file): its state, and its steps by name.
// run() goes through the stages in ε (runStages), then repeats the last one while the rules
// adapted to its result measure a different length (repeatOnAdaptedRules); result() turns how it
// ended into the outcome.
class LengthContinuation {
 public:
  LengthContinuation(const ParamValues& params, const Deadline& deadline,
                     const BezierVariables& variables)
      : params_(params),
        deadline_(deadline),
        variables_(variables),
        scale_(variables.scale()),
        tolerance_(params.real("tolerance")),
        max_iterations_(params.integer("max_iterations")),
        x_(variables.start()),
        model_(variables),
        epsilon_(kFinalSmoothingRelative * scale_) {}

  void run() {
    if (variables_.size() == 0) return;
    if (runStages()) repeatOnAdaptedRules();
  }
  Result result();

 private:
  bool runStages();
  void repeatOnAdaptedRules();
  bool runStage(double stage_epsilon, double tolerance);
  void describe(double value, double adaptive_value, double gradient_norm, Result& result) const;

  const ParamValues& params_;
  const Deadline& deadline_;
  const BezierVariables& variables_;
  const double scale_;
  const double tolerance_;
  const long max_iterations_;  // over all stages

  std::vector<double> x_;
  SmoothedLengthModel model_;
  double epsilon_;  // of the last stage run
  std::string status_text_ = "no movable control point";
  Ipopt::ApplicationReturnStatus status_ = Ipopt::Solve_Succeeded;  // of the last stage run
  long iterations_ = 0;
  long evaluations_ = 0;
  bool finalized_ = true;
  bool timed_out_ = false;
  int stages_ = 0;
  std::string stage_summary_;
};

// ε = kFirstSmoothingRelative · scale, a tenth of it, ..., kFinalSmoothingRelative · scale, each
// stage from the previous one's result on rules adapted to it; false when a stage stopped the
// continuation.
bool LengthContinuation::runStages() {
  for (double relative = kFirstSmoothingRelative; relative >= kFinalSmoothingRelative * 0.5;
       relative *= 0.1) {
    const bool last = relative * 0.1 < kFinalSmoothingRelative * 0.5;
    if (!runStage(relative * scale_, last ? tolerance_ : std::max(tolerance_, kStageTolerance))) {
      return false;
    }
    model_.adaptRules(x_.data());
  }
  return true;
}

// The last stage ran on rules adapted to its start; repeat it while the rules adapted to its
// result measure a different length.
void LengthContinuation::repeatOnAdaptedRules() {
  for (int update = 0; update < kMaxRuleUpdates; ++update) {
    const double old_value = model_.smoothedLength(x_.data(), 0.0, nullptr, nullptr);
    model_.adaptRules(x_.data());
    const double new_value = model_.smoothedLength(x_.data(), 0.0, nullptr, nullptr);
    if (std::abs(old_value - new_value) <= kRuleAgreement * new_value) return;
    if (!runStage(epsilon_, tolerance_)) return;
  }
}

// One Ipopt run on L_ε from x; false when the continuation must stop.
bool LengthContinuation::runStage(double stage_epsilon, double tolerance) {
  Ipopt::SmartPtr<SmoothedLengthNlp> nlp =
      new SmoothedLengthNlp(model_, stage_epsilon, x_, deadline_);
  IpoptSettings settings;
  settings.tolerance = tolerance;
  settings.max_iterations = std::max(max_iterations_ - iterations_, 0L);
  settings.hessian_approximation = params_.choice("hessian");
  status_ = runIpopt(Ipopt::GetRawPtr(nlp), settings);
  status_text_ = ipoptStatusName(status_);
  timed_out_ = nlp->timedOut();
  iterations_ += nlp->iterations();
  evaluations_ += nlp->evaluations();
  finalized_ = finalized_ && nlp->finalized();
  if (nlp->finalized()) x_ = nlp->finalX();
  epsilon_ = stage_epsilon;
  ++stages_;
  stage_summary_ += (stage_summary_.empty() ? "" : ", ") + formatNumber(stage_epsilon) + ":" +
                    status_text_ + ":" + std::to_string(nlp->iterations());
  return !stopsTheContinuation(status_);
}

Result LengthContinuation::result() {
  const std::vector<ControlPoints> final_segments = variables_.segmentsAt(x_.data());
  // L on the final rules, evaluated with the basis derivatives (stable, unlike a power-form
  // evaluation, when a high-degree minimizer has huge alternating control points).
  const double value = model_.smoothedLength(x_.data(), 0.0, nullptr, nullptr);
  double adaptive_value = 0.0;
  for (const ControlPoints& points : final_segments)
    adaptive_value += arcLength(BezierCurve(points)).value;
  std::vector<double> gradient(static_cast<size_t>(variables_.size()));
  model_.smoothedLength(x_.data(), epsilon_, gradient.data(), nullptr);
  const double gradient_norm = norm(gradient);

  Result result;
  result.summary.iterations = iterations_;
  result.summary.evaluations = evaluations_;
  result.summary.objective = value;
  result.summary.path_kind = PathKind::kLastIterate;  // kAnswer below when ok
  result.diagnostics.set("init", params_.choice("init"));
  result.diagnostics.set("ipopt_status", status_text_);
  result.diagnostics.set("stages", static_cast<std::int64_t>(stages_));
  result.diagnostics.set("stage_summary", stage_summary_);
  result.diagnostics.set("final_smoothing", epsilon_);
  result.diagnostics.set("rule_nodes", static_cast<std::int64_t>(model_.ruleNodes()));
  result.diagnostics.set("adaptive_objective", adaptive_value);
  result.diagnostics.set("gradient_norm", gradient_norm);
  result.diagnostics.set("relative_gradient_norm", gradient_norm);
  if (variables_.isChain()) {
    result.diagnostics.set("segments", static_cast<std::int64_t>(variables_.segmentCount()));
    result.diagnostics.set("movable_unknowns", static_cast<std::int64_t>(variables_.size()));
  }
  result.path = chainPath(final_segments);
  describe(value, adaptive_value, gradient_norm, result);
  return result;
}

// The status and the message.
void LengthContinuation::describe(double value, double adaptive_value, double gradient_norm,
                                  Result& result) const {
  const std::string facts = " (" + status_text_ + ", " + std::to_string(stages_) + " stages, " +
                            std::to_string(iterations_) +
                            " iterations, L = " + formatNumber(value) + ", gradient norm of L_ε " +
                            formatNumber(gradient_norm) + " at ε = " + formatNumber(epsilon_) + ")";
  const std::string holds_iterate =
      finalized_ ? "; the path holds Ipopt's last iterate" : "; the path holds the initial guess";
  if (!std::isfinite(value)) {
    result.status = SolveStatus::kNumericalFailure;
    result.message = "the arc length is not finite at the final iterate" + facts;
    return;
  }
  if (variables_.size() == 0) {
    result.status = SolveStatus::kOk;
    result.summary.path_kind = PathKind::kAnswer;
    result.message = "no movable control point: the curve is fixed";
    return;
  }
  if (timed_out_) {
    result.status = SolveStatus::kTimeLimit;
    result.message = "max_time_s (wall clock) reached" + facts + holds_iterate;
    return;
  }
  if (stopsTheContinuation(status_)) {
    result.status = solveStatusOf(status_);
    switch (result.status) {
      case SolveStatus::kIterationLimit:
        result.message = "max_iterations reached" + facts + holds_iterate;
        break;
      case SolveStatus::kTimeLimit:  // Ipopt's own CPU-time limit (1e6 s by default)
        result.message = "Ipopt's max_cpu_time reached" + facts + holds_iterate;
        break;
      case SolveStatus::kNumericalFailure:
        result.message = "Ipopt failed numerically" + facts + holds_iterate;
        break;
      case SolveStatus::kNotConverged:
        result.message = "Ipopt stopped without convergence" + facts + holds_iterate;
        break;
      default:
        result.message = "Ipopt error" + facts + holds_iterate;
        break;
    }
    return;
  }
  const bool last_stage_reached = epsilon_ <= kFinalSmoothingRelative * scale_ * (1 + 1e-12);
  if (!last_stage_reached) {
    result.status = SolveStatus::kNotConverged;
    result.message = "the continuation stopped before its last stage" + facts + holds_iterate;
  } else if (status_ == Ipopt::Search_Direction_Becomes_Too_Small &&
             gradient_norm > kStationaryRelativeGradient) {
    // Ipopt stops here when the Newton step is below rounding; the gradient decides.
    result.status = SolveStatus::kNotConverged;
    result.message =
        "search direction too small away from a stationary point" + facts + holds_iterate;
  } else if (std::abs(value - adaptive_value) > kRuleAgreement * adaptive_value) {
    result.status = SolveStatus::kNumericalFailure;
    result.message = "the fixed quadrature rule does not resolve the final curve (fixed-rule L = " +
                     formatNumber(value) + ", adaptive " + formatNumber(adaptive_value) + ")" +
                     facts + holds_iterate;
  } else {
    result.status = SolveStatus::kOk;
    result.summary.path_kind = PathKind::kAnswer;
    result.message =
        std::string(status_ == Ipopt::Solved_To_Acceptable_Level
                        ? "converged to Ipopt's acceptable level, not to 'tolerance'"
                        : "converged") +
        (variables_.isChain() ? "; within " + std::to_string(variables_.segmentCount()) +
                                    "·ε of the minimum length (ε per segment)"
                              : std::string("; within ε of the minimum length")) +
        facts;
  }
}

class ExactLengthSolver final : public Solver {
 public:
  std::string_view name() const override { return "exact-length"; }
  std::string_view description() const override {
    return "minimizes the exact arc length ∫|P'| dt over the movable control points (Ipopt)";
  }
  SolverCapabilities capabilities() const override {
    SolverCapabilities can;
    can.minimizes =
        "the exact arc length ∫|P'| dt over the same movable control points as the composite "
        "solver (through waypoints: Σ over the segments, over the free points of its joint C2 "
        "chain) (Ipopt, Newton's method on a smoothed length, within ε of the minimum)";
    can.method = SolverCapabilities::Method::kIterative;
    // Ipopt 3.11's MUMPS linear solver keeps global state: two solves at once crash (seen with
    // the runner's --jobs 2), so the runner must serialize this solver (runIpopt's lock also
    // keeps it apart from bounded-curvature).
    can.thread_safe = false;
    can.planar = true;
    can.spatial = true;
    can.explicit_control_points = true;
    can.zero_curvature_ends = true;
    can.waypoints = true;  // the composite joint solve's C2 chain (bezier_variables.hpp)
    return can;
  }
  const std::vector<ParamSpec>& parameters() const override {
    static const std::vector<ParamSpec> specs{
        ParamSpec::real("tolerance", 1e-10, ParamRange::openClosed(0.0, 1e-1),
                        "Ipopt 'tol' of the last continuation stage: convergence tolerance on "
                        "the (scaled) gradient norm"),
        ParamSpec::integer("max_iterations", 1000, 0, 1000000,
                           "Ipopt 'max_iter', over all continuation stages"),
        maxTimeParam("over all continuation stages"),
        ParamSpec::choice("hessian", {"exact", "limited-memory"}, "exact",
                          "exact Hessian or Ipopt's limited-memory quasi-Newton approximation"),
        initParamSpec("w1=1,w2=0"),
    };
    return specs;
  }

 protected:
  Result solveImpl(const Problem& problem, const ParamValues& params) const override {
    const Deadline deadline(params.real("max_time_s"));
    CompositeWeights stretch_weights;
    stretch_weights.w = {1.0, 0.0, 0.0, 0.0};
    auto variables_or = startingVariables(problem, params.choice("init"), stretch_weights);
    if (!variables_or) return Result::failure(SolveStatus::kInvalidInput, variables_or.error());
    const BezierVariables variables = std::move(variables_or).value();
    LengthContinuation continuation(params, deadline, variables);
    continuation.run();
    return continuation.result();
  }
};

}  // namespace

std::unique_ptr<Solver> makeExactLengthSolver() {
  return std::make_unique<ExactLengthSolver>();
}

}  // namespace smoothbench
