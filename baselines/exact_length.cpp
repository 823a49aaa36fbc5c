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
#include <coin/IpIpoptApplication.hpp>
#include <coin/IpTNLP.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "baselines/bezier_variables.hpp"
#include "baselines/initial_guess.hpp"
#include "baselines/ipopt_mutex.hpp"
#include "baselines/ipopt_status_name.hpp"
#include "baselines/smoothed_length_model.hpp"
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

using Clock = std::chrono::steady_clock;

// The smoothed arc-length problem of one stage as Ipopt sees it: variables = the model's x, no
// constraints. Stops Ipopt (User_Requested_Stop) once `deadline` has passed.
class SmoothedLengthNlp final : public Ipopt::TNLP {
 public:
  SmoothedLengthNlp(SmoothedLengthModel& model, double epsilon, std::vector<double> start,
                    Clock::time_point deadline)
      : model_(model),
        epsilon_(epsilon),
        start_(std::move(start)),
        final_x_(start_),
        deadline_(deadline) {}

  long iterations() const { return iterations_; }
  long evaluations() const { return evaluations_; }
  bool finalized() const { return finalized_; }
  bool timedOut() const { return timed_out_; }
  const std::vector<double>& finalX() const { return final_x_; }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = model_.size();
    m = 0;
    nnz_jac_g = 0;
    nnz_h_lag = model_.hessianNonzeros();
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index,
                       Ipopt::Number*, Ipopt::Number*) override {
    for (Ipopt::Index k = 0; k < n; ++k) {
      x_l[k] = -2e19;  // beyond nlp_lower_bound_inf (−1e19): no bound
      x_u[k] = 2e19;
    }
    return true;
  }

  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number*, Ipopt::Number*, Ipopt::Index, bool init_lambda,
                          Ipopt::Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    for (Ipopt::Index k = 0; k < n; ++k) x[k] = start_[static_cast<size_t>(k)];
    return true;
  }

  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) override {
    ++evaluations_;
    obj_value = model_.smoothedLength(x, epsilon_, nullptr, nullptr);
    return std::isfinite(obj_value);  // false makes Ipopt back off the step
  }

  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad_f) override {
    const double value = model_.smoothedLength(x, epsilon_, grad_f, nullptr);
    bool finite = std::isfinite(value);
    for (Ipopt::Index k = 0; k < n; ++k) finite = finite && std::isfinite(grad_f[k]);
    return finite;
  }

  bool eval_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Number*) override {
    return true;
  }

  bool eval_jac_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index,
                  Ipopt::Index*, Ipopt::Index*, Ipopt::Number*) override {
    return true;  // no constraints: an empty Jacobian
  }

  bool eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number obj_factor, Ipopt::Index,
              const Ipopt::Number*, bool, Ipopt::Index nele_hess, Ipopt::Index* iRow,
              Ipopt::Index* jCol, Ipopt::Number* values) override {
    if (values == nullptr) {  // structure: the model's lower triangle
      for (Ipopt::Index k = 0; k < nele_hess; ++k) {
        iRow[k] = model_.hessianRows()[static_cast<size_t>(k)];
        jCol[k] = model_.hessianColumns()[static_cast<size_t>(k)];
      }
      return true;
    }
    model_.smoothedLength(x, epsilon_, nullptr, values);
    for (Ipopt::Index k = 0; k < nele_hess; ++k) {
      values[k] = obj_factor * values[k];
      if (!std::isfinite(values[k])) return false;
    }
    return true;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    iterations_ = iter;
    // Called once per iteration, iteration 0 included: the wall-clock limit (max_time_s).
    timed_out_ = Clock::now() >= deadline_;
    return !timed_out_;
  }

  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    if (x == nullptr) return;
    final_x_.assign(x, x + n);
    finalized_ = true;
  }

 private:
  SmoothedLengthModel& model_;
  double epsilon_;
  std::vector<double> start_;
  std::vector<double> final_x_;
  Clock::time_point deadline_;
  long iterations_ = 0;
  long evaluations_ = 0;
  bool finalized_ = false;
  bool timed_out_ = false;
};

bool isConvergedStatus(Ipopt::ApplicationReturnStatus status) {
  return status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
}

// Ends a run early: limits and failures. (Search_Direction_Becomes_Too_Small is decided by the
// gradient.)
bool stopsTheContinuation(Ipopt::ApplicationReturnStatus status) {
  return !isConvergedStatus(status) && status != Ipopt::Search_Direction_Becomes_Too_Small;
}

double norm(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x * x;
  return std::sqrt(sum);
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
    // the runner's --jobs 2), so the runner must serialize this solver.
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
        ParamSpec::real("max_time_s", 60.0, ParamRange::openClosed(0.0, 86400.0),
                        "time limit in seconds, wall clock, over all continuation stages"),
        ParamSpec::choice("hessian", {"exact", "limited-memory"}, "exact",
                          "exact Hessian or Ipopt's limited-memory quasi-Newton approximation"),
        initParamSpec("w1=1,w2=0"),
    };
    return specs;
  }

 protected:
  Result solveImpl(const Problem& problem, const ParamValues& params) const override {
    const std::string& init = params.choice("init");
    CompositeWeights stretch_weights;
    stretch_weights.w = {1.0, 0.0, 0.0, 0.0};
    auto variables_or = startingVariables(problem, init, stretch_weights);
    if (!variables_or) return Result::failure(SolveStatus::kInvalidInput, variables_or.error());
    const BezierVariables variables = std::move(variables_or).value();
    const double scale = variables.scale();

    std::vector<double> x = variables.start();
    SmoothedLengthModel model(variables);
    std::string status_text = "no movable control point";
    Ipopt::ApplicationReturnStatus status = Ipopt::Solve_Succeeded;
    long iterations = 0;
    long evaluations = 0;
    bool finalized = true;
    bool timed_out = false;
    int stages = 0;
    double epsilon = kFinalSmoothingRelative * scale;
    std::string stage_summary;
    const long max_iterations = params.integer("max_iterations");
    const auto deadline =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(
                           std::chrono::duration<double>(params.real("max_time_s")));

    // One Ipopt run on L_ε from x; false when the continuation must stop.
    auto runStage = [&](double stage_epsilon, double tolerance) {
      Ipopt::SmartPtr<SmoothedLengthNlp> nlp =
          new SmoothedLengthNlp(model, stage_epsilon, x, deadline);
      status = runIpopt(params, nlp, tolerance, std::max(max_iterations - iterations, 0L));
      status_text = ipoptStatusName(status);
      timed_out = nlp->timedOut();
      iterations += nlp->iterations();
      evaluations += nlp->evaluations();
      finalized = finalized && nlp->finalized();
      if (nlp->finalized()) x = nlp->finalX();
      epsilon = stage_epsilon;
      ++stages;
      stage_summary += (stage_summary.empty() ? "" : ", ") + formatNumber(stage_epsilon) + ":" +
                       status_text + ":" + std::to_string(nlp->iterations());
      return !stopsTheContinuation(status);
    };
    if (variables.size() > 0) {
      bool running = true;
      const double tolerance = params.real("tolerance");
      for (double relative = kFirstSmoothingRelative;
           running && relative >= kFinalSmoothingRelative * 0.5; relative *= 0.1) {
        const bool last = relative * 0.1 < kFinalSmoothingRelative * 0.5;
        running =
            runStage(relative * scale, last ? tolerance : std::max(tolerance, kStageTolerance));
        if (!running) break;
        model.adaptRules(x.data());
      }
      // The last stage ran on rules adapted to its start; repeat it while the rules adapted to
      // its result measure a different length.
      for (int update = 0; running && update < kMaxRuleUpdates; ++update) {
        const double old_value = model.smoothedLength(x.data(), 0.0, nullptr, nullptr);
        model.adaptRules(x.data());
        const double new_value = model.smoothedLength(x.data(), 0.0, nullptr, nullptr);
        if (std::abs(old_value - new_value) <= kRuleAgreement * new_value) break;
        running = runStage(epsilon, tolerance);
      }
    }

    const std::vector<ControlPoints> final_segments = variables.segmentsAt(x.data());
    // L on the final rules, evaluated with the basis derivatives (stable, unlike a power-form
    // evaluation, when a high-degree minimizer has huge alternating control points).
    const double value = model.smoothedLength(x.data(), 0.0, nullptr, nullptr);
    double adaptive_value = 0.0;
    for (const ControlPoints& points : final_segments)
      adaptive_value += arcLength(BezierCurve(points)).value;
    std::vector<double> gradient(static_cast<size_t>(variables.size()));
    model.smoothedLength(x.data(), epsilon, gradient.data(), nullptr);
    const double gradient_norm = norm(gradient);

    Result result;
    result.summary.iterations = iterations;
    result.summary.evaluations = evaluations;
    result.summary.objective = value;
    result.summary.path_kind = PathKind::kLastIterate;  // kAnswer below when ok
    result.diagnostics.set("init", init);
    result.diagnostics.set("ipopt_status", status_text);
    result.diagnostics.set("stages", static_cast<std::int64_t>(stages));
    result.diagnostics.set("stage_summary", stage_summary);
    result.diagnostics.set("final_smoothing", epsilon);
    result.diagnostics.set("rule_nodes", static_cast<std::int64_t>(model.ruleNodes()));
    result.diagnostics.set("adaptive_objective", adaptive_value);
    result.diagnostics.set("gradient_norm", gradient_norm);
    result.diagnostics.set("relative_gradient_norm", gradient_norm);
    if (variables.isChain()) {
      result.diagnostics.set("segments", static_cast<std::int64_t>(variables.segmentCount()));
      result.diagnostics.set("movable_unknowns", static_cast<std::int64_t>(variables.size()));
    }
    result.path = chainPath(final_segments);

    const std::string facts = " (" + status_text + ", " + std::to_string(stages) + " stages, " +
                              std::to_string(iterations) +
                              " iterations, L = " + formatNumber(value) +
                              ", gradient norm of L_ε " + formatNumber(gradient_norm) +
                              " at ε = " + formatNumber(epsilon) + ")";
    const std::string holds_iterate =
        finalized ? "; the path holds Ipopt's last iterate" : "; the path holds the initial guess";
    if (!std::isfinite(value)) {
      result.status = SolveStatus::kNumericalFailure;
      result.message = "the arc length is not finite at the final iterate" + facts;
      return result;
    }
    if (variables.size() == 0) {
      result.status = SolveStatus::kOk;
      result.summary.path_kind = PathKind::kAnswer;
      result.message = "no movable control point: the curve is fixed";
      return result;
    }
    if (timed_out) {
      result.status = SolveStatus::kTimeLimit;
      result.message = "max_time_s (wall clock) reached" + facts + holds_iterate;
      return result;
    }
    const bool last_stage_reached = epsilon <= kFinalSmoothingRelative * scale * (1 + 1e-12);
    switch (status) {
      case Ipopt::Solve_Succeeded:
      case Ipopt::Solved_To_Acceptable_Level:
      case Ipopt::Search_Direction_Becomes_Too_Small:
        if (!last_stage_reached) {
          result.status = SolveStatus::kNotConverged;
          result.message = "the continuation stopped before its last stage" + facts + holds_iterate;
        } else if (status == Ipopt::Search_Direction_Becomes_Too_Small &&
                   gradient_norm > kStationaryRelativeGradient) {
          // Ipopt stops here when the Newton step is below rounding; the gradient decides.
          result.status = SolveStatus::kNotConverged;
          result.message =
              "search direction too small away from a stationary point" + facts + holds_iterate;
        } else if (std::abs(value - adaptive_value) > kRuleAgreement * adaptive_value) {
          result.status = SolveStatus::kNumericalFailure;
          result.message =
              "the fixed quadrature rule does not resolve the final curve (fixed-rule L = " +
              formatNumber(value) + ", adaptive " + formatNumber(adaptive_value) + ")" + facts +
              holds_iterate;
        } else {
          result.status = SolveStatus::kOk;
          result.summary.path_kind = PathKind::kAnswer;
          result.message =
              std::string(status == Ipopt::Solved_To_Acceptable_Level
                              ? "converged to Ipopt's acceptable level, not to "
                                "'tolerance'"
                              : "converged") +
              (variables.isChain() ? "; within " + std::to_string(variables.segmentCount()) +
                                         "·ε of the minimum length (ε per segment)"
                                   : std::string("; within ε of the minimum length")) +
              facts;
        }
        break;
      case Ipopt::Maximum_Iterations_Exceeded:
        result.status = SolveStatus::kIterationLimit;
        result.message = "max_iterations reached" + facts + holds_iterate;
        break;
      case Ipopt::Maximum_CpuTime_Exceeded:  // Ipopt's own CPU-time limit (1e6 s by default)
        result.status = SolveStatus::kTimeLimit;
        result.message = "Ipopt's max_cpu_time reached" + facts + holds_iterate;
        break;
      case Ipopt::Diverging_Iterates:
      case Ipopt::Restoration_Failed:
      case Ipopt::Error_In_Step_Computation:
      case Ipopt::Invalid_Number_Detected:
        result.status = SolveStatus::kNumericalFailure;
        result.message = "Ipopt failed numerically" + facts + holds_iterate;
        break;
      case Ipopt::Infeasible_Problem_Detected:
      case Ipopt::User_Requested_Stop:
      case Ipopt::Feasible_Point_Found:
        result.status = SolveStatus::kNotConverged;
        result.message = "Ipopt stopped without convergence" + facts + holds_iterate;
        break;
      default:
        result.status = SolveStatus::kInternalError;
        result.message = "Ipopt error" + facts + holds_iterate;
        break;
    }
    return result;
  }

 private:
  static Ipopt::ApplicationReturnStatus runIpopt(const ParamValues& params,
                                                 const Ipopt::SmartPtr<SmoothedLengthNlp>& nlp,
                                                 double tolerance, long max_iterations) {
    const std::lock_guard<std::mutex> lock(ipoptMutex());  // MUMPS: one Ipopt solve at a time
    try {
      // Console output off (print_level 0, no banner): the CLI's stdout must stay pure JSON.
      Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(false);
      app->Options()->SetIntegerValue("print_level", 0);
      app->Options()->SetStringValue("sb", "yes");
      app->Options()->SetNumericValue("tol", tolerance);
      app->Options()->SetIntegerValue("max_iter", static_cast<int>(max_iterations));
      app->Options()->SetStringValue("hessian_approximation", params.choice("hessian"));
      // An empty file name: do not read an "ipopt.opt" from the working directory.
      if (const auto status = app->Initialize(""); status != Ipopt::Solve_Succeeded) {
        return status;
      }
      return app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(Ipopt::GetRawPtr(nlp)));
    } catch (const std::bad_alloc&) {
      return Ipopt::Insufficient_Memory;
    } catch (...) {
      return Ipopt::NonIpopt_Exception_Thrown;
    }
  }
};

}  // namespace

std::unique_ptr<Solver> makeExactLengthSolver() {
  return std::make_unique<ExactLengthSolver>();
}

}  // namespace smoothbench
