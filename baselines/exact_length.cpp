// exact-length: minimizes the arc length L = ∫0^1 |P'| dt over the same movable control points
// as the composite solver, with Ipopt 3.11 through its C++ TNLP interface (no constraints).
//
// Objective and gradient: arcLengthFixed on the fixed, end-graded Gauss–Legendre rule of
// baselines/graded_rule.hpp, so Ipopt
// minimizes one smooth function that agrees with the harness's adaptive arcLength far below the
// tolerance. Hessian (hessian=exact): with v_q = P'(t_q) = Σ_i b_i'(t_q) p_i and u_q = v_q/|v_q|,
//   ∇²L = Σ_q w_q (b'(t_q) b'(t_q)ᵀ) ⊗ (I − u_q u_qᵀ) / |v_q|,
// restricted to the movable points (dense lower triangle); |v_q| is floored at
// kSpeedFloorRelative · scale as in exact_functionals. L is convex in the control points, so a
// stationary point is a global minimizer (possibly not unique, e.g. collinear control points).
//
// Parameters: tolerance (Ipopt tol), max_iterations (max_iter), max_time_s (max_cpu_time, CPU
// seconds), hessian (exact | limited-memory), init (linear | composite with w1=1, w2=0).
// Diagnostics: ipopt_status, iterations, evaluations, objective (final fixed-rule L),
// gradient_norm, relative_gradient_norm (= gradient_norm: ∂L/∂p is dimensionless), init.
// On a status other than ok the path holds Ipopt's last iterate (the message says so).
#include <coin/IpIpoptApplication.hpp>
#include <coin/IpTNLP.hpp>

#include <cmath>
#include <exception>
#include <memory>
#include <string>

#include "baselines/arc_length_hessian.hpp"
#include "baselines/graded_rule.hpp"
#include "baselines/initial_guess.hpp"
#include "baselines/movable_coordinates.hpp"
#include "solvers/bezier.hpp"
#include "solvers/exact_functionals.hpp"
#include "solvers/solver.hpp"

namespace smoothbench {
namespace {

// A "search direction too small" stop counts as converged when the gradient norm is below this.
constexpr double kStationaryRelativeGradient = 1e-6;

std::string statusName(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option:
      return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception:
      return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown:
      return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory:
      return "Insufficient_Memory";
    case Ipopt::Internal_Error:
      return "Internal_Error";
  }
  return "Unknown(" + std::to_string(static_cast<int>(status)) + ")";
}

// The arc-length problem as Ipopt sees it: variables = movable coordinates, no constraints.
class ArcLengthNlp final : public Ipopt::TNLP {
 public:
  ArcLengthNlp(const BezierTemplate& bezier, const MovableCoordinates& layout,
               const QuadratureRule& rule, double scale)
      : layout_(layout),
        rule_(rule),
        points_(bezier.points),
        gradient_(ControlPoints::Zero(bezier.points.rows(), bezier.points.cols())),
        start_(layout.gather(bezier.points)),
        final_x_(start_),
        speed_floor_(kSpeedFloorRelative * scale),
        hessian_(bezier.degree(), rule) {}

  long iterations() const { return iterations_; }
  long evaluations() const { return evaluations_; }
  bool finalized() const { return finalized_; }
  const std::vector<double>& finalX() const { return final_x_; }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = layout_.size();
    m = 0;
    nnz_jac_g = 0;
    nnz_h_lag = n * (n + 1) / 2;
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
    layout_.scatter(x, points_);
    obj_value = arcLengthFixed(points_, rule_, nullptr);
    return std::isfinite(obj_value);  // false makes Ipopt back off the step
  }

  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad_f) override {
    layout_.scatter(x, points_);
    const double value = arcLengthFixed(points_, rule_, &gradient_);
    layout_.gatherGradient(gradient_, grad_f);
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

  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number obj_factor, Ipopt::Index,
              const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index* iRow, Ipopt::Index* jCol,
              Ipopt::Number* values) override {
    if (values == nullptr) {  // structure: dense lower triangle, row by row
      Ipopt::Index entry = 0;
      for (Ipopt::Index r = 0; r < n; ++r) {
        for (Ipopt::Index c = 0; c <= r; ++c) {
          iRow[entry] = r;
          jCol[entry] = c;
          ++entry;
        }
      }
      return true;
    }
    layout_.scatter(x, points_);
    const Eigen::MatrixXd hessian = hessian_.movableHessian(points_, layout_, speed_floor_);
    Ipopt::Index entry = 0;
    for (Ipopt::Index r = 0; r < n; ++r) {
      for (Ipopt::Index c = 0; c <= r; ++c) values[entry++] = obj_factor * hessian(r, c);
    }
    for (Ipopt::Index k = 0; k < n * (n + 1) / 2; ++k) {
      if (!std::isfinite(values[k])) return false;
    }
    return true;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    iterations_ = iter;
    return true;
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
  const MovableCoordinates& layout_;
  const QuadratureRule& rule_;
  ControlPoints points_;
  ControlPoints gradient_;
  std::vector<double> start_;
  std::vector<double> final_x_;
  double speed_floor_;
  ArcLengthHessian hessian_;
  long iterations_ = 0;
  long evaluations_ = 0;
  bool finalized_ = false;
};

class ExactLengthSolver final : public Solver {
 public:
  std::string_view name() const override { return "exact-length"; }
  std::string_view description() const override {
    return "minimizes the exact arc length ∫|P'| dt over the movable control points (Ipopt)";
  }
  const std::vector<ParamSpec>& parameters() const override {
    static const std::vector<ParamSpec> specs{
        ParamSpec::real("tolerance", 1e-10, 1e-14, 1e-1,
                        "Ipopt 'tol': convergence tolerance on the (scaled) gradient norm"),
        ParamSpec::integer("max_iterations", 500, 0, 1000000, "Ipopt 'max_iter'"),
        ParamSpec::real("max_time_s", 10.0, 1e-9, 86400.0,
                        "Ipopt 'max_cpu_time': maximum CPU time in seconds"),
        ParamSpec::choice("hessian", {"exact", "limited-memory"}, "exact",
                          "exact Hessian or Ipopt's limited-memory quasi-Newton approximation"),
        ParamSpec::choice("init", {std::string(kInitLinear), std::string(kInitComposite)},
                          std::string(kInitLinear),
                          "start: linear (movable points evenly spaced between fixed "
                          "neighbours) or composite (the w1=1,w2=0 composite minimizer)"),
    };
    return specs;
  }

 protected:
  Result solveImpl(const Problem& problem, const ParamValues& params) const override {
    auto bezier_or = bezierTemplate(problem);
    if (!bezier_or) return Result::failure(SolveStatus::kInvalidInput, bezier_or.error());
    BezierTemplate bezier = std::move(bezier_or).value();

    const std::string& init = params.choice("init");
    CompositeWeights stretch_weights;
    stretch_weights.w = {1.0, 0.0, 0.0, 0.0};
    const InitialGuess policy =
        init == kInitComposite ? InitialGuess::kComposite : InitialGuess::kLinear;
    if (auto status = applyInitialGuess(bezier, policy, stretch_weights); !status) {
      return Result::failure(SolveStatus::kInvalidInput, status.error());
    }

    const MovableCoordinates layout(bezier.degree(), bezier.dim(), bezier.movable);
    const QuadratureRule& rule = endGradedGaussLegendreRule();
    const double scale = fixedPointScale(bezier);

    Result result;
    result.diagnostics.set("init", init);
    std::vector<double> final_x = layout.gather(bezier.points);
    std::string status_text = "no movable control point";
    Ipopt::ApplicationReturnStatus status = Ipopt::Solve_Succeeded;
    long iterations = 0;
    long evaluations = 0;
    bool finalized = true;
    if (layout.size() > 0) {
      Ipopt::SmartPtr<ArcLengthNlp> nlp = new ArcLengthNlp(bezier, layout, rule, scale);
      status = runIpopt(params, nlp);
      status_text = statusName(status);
      iterations = nlp->iterations();
      evaluations = nlp->evaluations();
      finalized = nlp->finalized();
      final_x = nlp->finalX();
    }

    ControlPoints final_points = bezier.points;
    layout.scatter(final_x.data(), final_points);
    ControlPoints gradient = ControlPoints::Zero(final_points.rows(), final_points.cols());
    const double value = arcLengthFixed(final_points, rule, &gradient);
    std::vector<double> movable_gradient(static_cast<size_t>(layout.size()));
    layout.gatherGradient(gradient, movable_gradient.data());
    double gradient_norm = 0.0;
    for (double g : movable_gradient) gradient_norm += g * g;
    gradient_norm = std::sqrt(gradient_norm);

    result.diagnostics.set("ipopt_status", status_text);
    result.diagnostics.set("iterations", static_cast<std::int64_t>(iterations));
    result.diagnostics.set("evaluations", static_cast<std::int64_t>(evaluations));
    result.diagnostics.set("objective", value);
    result.diagnostics.set("gradient_norm", gradient_norm);
    result.diagnostics.set("relative_gradient_norm", gradient_norm);
    result.path.dim = bezier.dim();
    result.path.segments.push_back(BezierSegment{BezierCurve(final_points)});

    const std::string facts = " (" + status_text + ", " + std::to_string(iterations) +
                              " iterations, L = " + formatNumber(value) + ", gradient norm " +
                              formatNumber(gradient_norm) + ")";
    const std::string holds_iterate =
        finalized ? "; the path holds Ipopt's last iterate" : "; the path holds the initial guess";
    if (!std::isfinite(value)) {
      result.status = SolveStatus::kNumericalFailure;
      result.message = "the arc length is not finite at the final iterate" + facts;
      return result;
    }
    switch (status) {
      case Ipopt::Solve_Succeeded:
        result.status = SolveStatus::kOk;
        result.message = layout.size() == 0 ? "no movable control point: the curve is fixed"
                                            : "converged" + facts;
        break;
      case Ipopt::Solved_To_Acceptable_Level:
        result.status = SolveStatus::kOk;
        result.message = "converged to Ipopt's acceptable level, not to 'tolerance'" + facts;
        break;
      case Ipopt::Search_Direction_Becomes_Too_Small:
        // Ipopt stops here when the Newton step is below rounding; the gradient decides.
        if (gradient_norm <= kStationaryRelativeGradient) {
          result.status = SolveStatus::kOk;
          result.message = "converged to rounding precision, gradient small" + facts;
        } else {
          result.status = SolveStatus::kNotConverged;
          result.message =
              "search direction too small away from a stationary point" + facts + holds_iterate;
        }
        break;
      case Ipopt::Maximum_Iterations_Exceeded:
        result.status = SolveStatus::kIterationLimit;
        result.message = "max_iterations reached" + facts + holds_iterate;
        break;
      case Ipopt::Maximum_CpuTime_Exceeded:
        result.status = SolveStatus::kTimeLimit;
        result.message = "max_time_s (CPU time) reached" + facts + holds_iterate;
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
                                                 const Ipopt::SmartPtr<ArcLengthNlp>& nlp) {
    try {
      // Console output off (print_level 0, no banner): the CLI's stdout must stay pure JSON.
      Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(false);
      app->Options()->SetIntegerValue("print_level", 0);
      app->Options()->SetStringValue("sb", "yes");
      app->Options()->SetNumericValue("tol", params.real("tolerance"));
      app->Options()->SetIntegerValue("max_iter",
                                      static_cast<int>(params.integer("max_iterations")));
      app->Options()->SetNumericValue("max_cpu_time", params.real("max_time_s"));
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
