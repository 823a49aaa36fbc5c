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
#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>

#include "baselines/bezier_variables.hpp"
#include "baselines/graded_rule.hpp"
#include "baselines/initial_guess.hpp"
#include "baselines/nlopt_result_name.hpp"
#include "solvers/curve_geometry.hpp"
#include "solvers/exact_functionals.hpp"
#include "solvers/solver.hpp"

namespace smoothbench {
namespace {

// Restarts of NLopt after a stop away from a stationary point (see solveImpl).
constexpr int kMaxRestarts = 20;
// A stop is checked against the adaptive bendingEnergy; if the fixed rule disagrees by more than
// this (relative), the run continues on a fine uniform rule (16 × 128 = 2048 nodes).
constexpr double kRuleAgreement = 1e-9;
constexpr int kFineRulePoints = 16;
constexpr int kFineRuleIntervals = 128;
// After this many non-finite objective values the run is stopped (numerical failure).
constexpr long kMaxNonFiniteEvaluations = 20;
// Value reported to NLopt in place of a non-finite objective, so that line searches back off.
constexpr double kNonFiniteSubstitute = 1e300;
// A candidate whose exact minimum speed is below this fraction of its mean speed (= L) is a
// near-cusp: its curvature spike can fall between the fixed rule's nodes (the rule then sees a
// tiny ∫κ²ds where the true value is huge), so its value is the adaptive bendingEnergy.
constexpr double kNearCuspSpeedRelative = 0.1;
// ∫κ²ds scales like 1/size: on some problems (e.g. a U-turn) it decreases towards 0 as the curve
// grows without bound, and has no minimizer. A candidate whose control points reach farther than
// this many fixed-point scales from the first point stops the run (status not_converged).
constexpr double kRunawayExtent = 1e3;
// A chain's start can have near-cusps (uneven RRT* legs), whose huge gradients send the first
// line-search trials far out although the descent itself does not run away. So in a chain a
// candidate beyond kRunawayExtent is valued kNonFiniteSubstitute (the line search backs off), and
// the run stops as a runaway only when a point that lowered the best value lies beyond
// kRunawayBestExtent fixed-point scales. (One curve keeps the rule above.)
constexpr double kRunawayBestExtent = 1e2;
// In a chain a candidate farther than this many fixed-point scales from the best point so far
// (Euclidean norm over z) is rejected the same way: a trust radius, so that the huge first steps
// out of a near-cusp start are cut back by the line search instead of leaping to a far region.
constexpr double kChainTrialRadius = 1.0;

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

// The objective NLopt calls, in dimensionless units: NLopt sees x̃ = x / x_scale and
// f̃ = f · value_scale (value_scale ≈ 1 / f at the start of a run), so that its internal absolute
// tolerances (e.g. LBFGS's gradient test) act like relative ones whatever the problem's size.
// Remembers the best finite point (true units) so that any stop, including an exception out of
// optimize(), can report it.
struct BendingObjective {
  const BezierVariables* variables = nullptr;
  const QuadratureRule* rule = nullptr;
  const QuadratureRule* fine_rule = nullptr;  // gradient of a near-cusp candidate
  double x_scale = 1.0;
  double value_scale = 1.0;
  std::vector<ControlPoints> segments;  // overwritten per evaluation
  std::vector<ControlPoints> gradients;
  std::vector<double> x;  // true units
  long evaluations = 0;
  long non_finite = 0;
  long near_cusp = 0;    // segment evaluations valued by the adaptive bendingEnergy
  bool runaway = false;  // a candidate reached kRunawayExtent (chain: kRunawayBestExtent)
  // A chain: far trials are rejected (kRunawayBestExtent, kChainTrialRadius) and slow segments
  // are valued on the fine rule (chainSegmentValue).
  bool chain = false;
  long far_trials = 0;  // chain: candidates rejected (kRunawayExtent, kChainTrialRadius)
  std::vector<double> best_x;
  double best_value = std::numeric_limits<double>::infinity();

  double evaluate(const double* scaled_x, double* scaled_grad) {
    ++evaluations;
    const int size = variables->size();
    x.resize(static_cast<size_t>(size));
    for (int k = 0; k < size; ++k) x[static_cast<size_t>(k)] = scaled_x[k] * x_scale;
    variables->scatter(x.data(), segments);
    gradients.resize(segments.size());
    double extent = 0.0;
    const auto origin = segments.front().row(0);
    for (size_t s = 0; s < segments.size(); ++s) {
      for (Eigen::Index i = s == 0 ? 1 : 0; i < segments[s].rows(); ++i) {
        extent = std::max(extent, (segments[s].row(i) - origin).norm());
      }
    }
    bool beyond_radius = false;
    if (chain && !best_x.empty()) {
      double distance_squared = 0.0;
      for (size_t k = 0; k < x.size(); ++k) {
        const double d = x[k] - best_x[k];
        distance_squared += d * d;
      }
      beyond_radius = distance_squared > kChainTrialRadius * kChainTrialRadius * x_scale * x_scale;
    }
    if (extent > kRunawayExtent * x_scale || beyond_radius) {
      if (!chain) {
        runaway = true;
        throw nlopt::forced_stop();
      }
      ++far_trials;
      if (scaled_grad) std::fill(scaled_grad, scaled_grad + size, 0.0);
      return kNonFiniteSubstitute;
    }
    double value = 0.0;
    for (size_t s = 0; s < segments.size(); ++s) {
      ControlPoints* gradient = scaled_grad ? &gradients[s] : nullptr;
      value +=
          chain ? chainSegmentValue(segments[s], gradient) : segmentValue(segments[s], gradient);
    }
    bool finite = std::isfinite(value);
    if (scaled_grad && finite) {
      variables->gatherGradient(gradients, scaled_grad);
      for (int k = 0; k < size; ++k) {
        scaled_grad[k] *= x_scale * value_scale;
        finite = finite && std::isfinite(scaled_grad[k]);
      }
    }
    if (!finite) {
      if (++non_finite > kMaxNonFiniteEvaluations) throw nlopt::forced_stop();
      if (scaled_grad) std::fill(scaled_grad, scaled_grad + size, 0.0);
      return kNonFiniteSubstitute;
    }
    if (value < best_value) {
      best_value = value;
      best_x = x;
      if (chain && extent > kRunawayBestExtent * x_scale) {
        runaway = true;
        throw nlopt::forced_stop();
      }
    }
    return value * value_scale;
  }

  // One segment's ∫κ²ds on the rule, or on the adaptive quadrature for a near-cusp.
  double segmentValue(const ControlPoints& points, ControlPoints* gradient) {
    double value = bendingEnergyFixed(points, *rule, gradient);
    const BezierCurve curve(points);
    if (std::isfinite(value) &&
        minSpeed(curve).value < kNearCuspSpeedRelative * arcLengthFixed(points, *rule, nullptr)) {
      // The true value (huge near a cusp), so that line searches back off; the gradient from a
      // finer rule (only its direction matters there).
      ++near_cusp;
      value = bendingEnergy(curve).value;
      if (gradient) bendingEnergyFixed(points, *fine_rule, gradient);
    }
    return value;
  }

  // A segment of a chain: on the rule, or if it is slow (the near-cusp test above) on the fine
  // rule, value and gradient alike. Why not the adaptive value as for one curve: the minimizer of
  // a chain can have a genuinely slow segment (a near-stop on a nearly straight stretch, where
  // ∫κ²ds stays small; C2 in the segments' own parameters ties their speeds), and there a value
  // from one rule and a gradient from another keep the optimizer from converging. The adaptive
  // value (so that line searches back off) only where even the fine rule misses the spike.
  double chainSegmentValue(const ControlPoints& points, ControlPoints* gradient) {
    const BezierCurve curve(points);
    const bool slow =
        minSpeed(curve).value < kNearCuspSpeedRelative * arcLengthFixed(points, *rule, nullptr);
    double value = bendingEnergyFixed(points, slow ? *fine_rule : *rule, gradient);
    if (slow && std::isfinite(value)) {
      ++near_cusp;
      const double adaptive = bendingEnergy(curve).value;
      if (!(std::abs(value - adaptive) <= kRuleAgreement * std::max(adaptive, 1.0 / x_scale)))
        value = adaptive;
    }
    return value;
  }

  static double call(unsigned, const double* x, double* grad, void* data) {
    return static_cast<BendingObjective*>(data)->evaluate(x, grad);
  }
};

// A stop that the gradient test decides (restart or converged). In a chain also LBFGS's generic
// FAILURE: it is how its line search ends when no step makes progress any more, which at the
// minimizer of a chain (tens to hundreds of unknowns) is rounding.
bool isStall(nlopt::result code, bool chain) {
  return code == nlopt::SUCCESS || code == nlopt::STOPVAL_REACHED || code == nlopt::FTOL_REACHED ||
         code == nlopt::XTOL_REACHED || code == nlopt::ROUNDOFF_LIMITED ||
         (chain && code == nlopt::FAILURE);
}

struct Stationarity {
  double value = 0.0;
  double gradient_norm = 0.0;      // Euclidean, over the movable coordinates
  double relative_gradient = 0.0;  // gradient_norm · scale / max(value, 1/scale)
};

// At x on the objective's rule; for a chain on the objective itself (slow segments on the fine
// rule), so that the stationarity test judges the function that was minimized.
Stationarity measure(const BezierVariables& variables, BendingObjective& objective,
                     const std::vector<double>& x, double scale) {
  const std::vector<ControlPoints> segments = variables.segmentsAt(x.data());
  std::vector<ControlPoints> gradients(segments.size());
  Stationarity state;
  const long near_cusp = objective.near_cusp;
  for (size_t s = 0; s < segments.size(); ++s) {
    state.value += objective.chain
                       ? objective.chainSegmentValue(segments[s], &gradients[s])
                       : bendingEnergyFixed(segments[s], *objective.rule, &gradients[s]);
  }
  objective.near_cusp = near_cusp;  // counts the optimizer's evaluations only
  std::vector<double> movable_gradient(static_cast<size_t>(variables.size()));
  variables.gatherGradient(gradients, movable_gradient.data());
  double sum = 0.0;
  for (double g : movable_gradient) sum += g * g;
  state.gradient_norm = std::sqrt(sum);
  state.relative_gradient =
      state.gradient_norm * scale / std::max(std::abs(state.value), 1.0 / scale);
  return state;
}

// Σ_s ∫κ²ds by the adaptive quadrature (the harness's value), and on a fixed rule.
double adaptiveBending(const std::vector<ControlPoints>& segments) {
  double value = 0.0;
  for (const ControlPoints& points : segments) value += bendingEnergy(BezierCurve(points)).value;
  return value;
}
double fixedRuleBending(const std::vector<ControlPoints>& segments, const QuadratureRule& rule) {
  double value = 0.0;
  for (const ControlPoints& points : segments) value += bendingEnergyFixed(points, rule, nullptr);
  return value;
}
// The objective's value at `segments` without a gradient (a chain: chainSegmentValue).
double objectiveBending(const std::vector<ControlPoints>& segments, BendingObjective& objective) {
  if (!objective.chain) return fixedRuleBending(segments, *objective.rule);
  const long near_cusp = objective.near_cusp;
  double value = 0.0;
  for (const ControlPoints& points : segments)
    value += objective.chainSegmentValue(points, nullptr);
  objective.near_cusp = near_cusp;
  return value;
}

// Runs NLopt once from `x` (true units); turns its exceptions into result codes. The caller
// reads the result from objective.best_x.
nlopt::result runNlopt(const ParamValues& params, long max_evaluations, double max_time,
                       BendingObjective& objective, const std::vector<double>& x,
                       std::string& library_error) {
  try {
    nlopt::opt opt(algorithmFromName(params.choice("algorithm")), static_cast<unsigned>(x.size()));
    opt.set_min_objective(&BendingObjective::call, &objective);
    const double tolerance = params.real("rel_tolerance");
    opt.set_ftol_rel(1e-15);
    opt.set_xtol_rel(tolerance);
    opt.set_maxeval(static_cast<int>(std::min<long>(max_evaluations, 2000000000L)));
    opt.set_maxtime(max_time);
    // Derivative-free methods need a first step: a tenth of the fixed-point scale.
    opt.set_initial_step(0.1);
    std::vector<double> scaled_x(x.size());
    for (size_t k = 0; k < x.size(); ++k) scaled_x[k] = x[k] / objective.x_scale;
    double value = 0.0;
    return opt.optimize(scaled_x, value);
  } catch (const nlopt::roundoff_limited&) {
    return nlopt::ROUNDOFF_LIMITED;
  } catch (const nlopt::forced_stop&) {
    return nlopt::FORCED_STOP;
  } catch (const std::bad_alloc&) {
    library_error = "out of memory";
    return nlopt::OUT_OF_MEMORY;
  } catch (const std::invalid_argument& e) {
    library_error = e.what();
    return nlopt::INVALID_ARGS;
  } catch (const std::exception& e) {
    library_error = e.what();
    return nlopt::FAILURE;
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
        ParamSpec::real("max_time_s", 60.0, ParamRange::openClosed(0.0, 86400.0),
                        "time limit in seconds, wall clock, over all restarts"),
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
    const std::string& init = params.choice("init");
    CompositeWeights bending_weights;
    bending_weights.w = {0.0, 1.0, 0.0, 0.0};
    auto variables_or = startingVariables(problem, init, bending_weights);
    if (!variables_or) return Result::failure(SolveStatus::kInvalidInput, variables_or.error());
    const BezierVariables variables = std::move(variables_or).value();

    const QuadratureRule& rule = endGradedGaussLegendreRule();
    BendingObjective objective;
    objective.variables = &variables;
    objective.rule = &rule;
    const double scale = variables.scale();
    objective.x_scale = scale;
    objective.chain = variables.isChain();
    const QuadratureRule& fine_rule = gaussLegendreRule(kFineRulePoints, kFineRuleIntervals);
    objective.fine_rule = &fine_rule;
    // Does the fixed rule integrate the path at x as the adaptive metric does?
    // (For a chain: does the objective, whose slow segments are on the fine rule?)
    auto ruleResolves = [&](const std::vector<double>& at) {
      const std::vector<ControlPoints> segments = variables.segmentsAt(at.data());
      const double adaptive = adaptiveBending(segments);
      return std::abs(objectiveBending(segments, objective) - adaptive) <=
             kRuleAgreement * std::max(adaptive, 1.0 / scale);
    };

    // NLopt's f- and x-based stops fire early in the flat valleys of ∫κ²ds (an energy change
    // of 1e−9 can move the points by 1e−2 of the scale), so a stop counts as converged only when
    // the gradient is small too; otherwise NLopt restarts from the best point (fresh
    // quasi-Newton memory) within what is left of the evaluation and time budgets.
    const auto started = std::chrono::steady_clock::now();
    const double gradient_tolerance = params.real("gradient_tolerance");
    const long max_evaluations = params.integer("max_evaluations");
    const double max_time = params.real("max_time_s");
    std::vector<double> x = variables.start();
    nlopt::result code = nlopt::SUCCESS;
    std::string library_error;
    Stationarity state = measure(variables, objective, x, scale);
    int restarts = 0;
    while (variables.size() > 0) {
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      const long evaluations_left = max_evaluations - objective.evaluations;
      if (evaluations_left <= 0) {
        code = nlopt::MAXEVAL_REACHED;
        break;
      }
      if (elapsed >= max_time) {
        code = nlopt::MAXTIME_REACHED;
        break;
      }
      objective.value_scale = 1.0 / std::max(std::abs(state.value), 1.0 / scale);
      code = runNlopt(params, evaluations_left, max_time - elapsed, objective, x, library_error);
      // The best finite point seen (NLopt's own x may be a rejected trial after a throw).
      if (!objective.best_x.empty()) x = objective.best_x;
      state = measure(variables, objective, x, scale);
      if (isStall(code, objective.chain) && objective.rule != &fine_rule && !ruleResolves(x)) {
        // The optimizer found a curve whose curvature spikes between the nodes (a near-cusp
        // the graded rule cannot see): continue on the fine rule, where the spike is visible.
        objective.rule = &fine_rule;
        objective.best_x.clear();
        objective.best_value = std::numeric_limits<double>::infinity();
        state = measure(variables, objective, x, scale);
        ++restarts;
        continue;
      }
      if (!isStall(code, objective.chain) || state.relative_gradient <= gradient_tolerance) break;
      if (restarts == kMaxRestarts) break;
      ++restarts;
    }
    const std::vector<ControlPoints> final_segments = variables.segmentsAt(x.data());
    const double adaptive_value = adaptiveBending(final_segments);

    Result result;
    result.path = chainPath(final_segments);
    result.summary.evaluations = objective.evaluations;
    result.summary.objective = state.value;
    // Every return below keeps this path: the best iterate, or the answer when ok.
    result.summary.path_kind = PathKind::kLastIterate;
    result.diagnostics.set("nlopt_result", nloptResultName(code));
    result.diagnostics.set("restarts", static_cast<std::int64_t>(restarts));
    result.diagnostics.set("near_cusp_evaluations", static_cast<std::int64_t>(objective.near_cusp));
    result.diagnostics.set("runaway", std::string(objective.runaway ? "yes" : "no"));
    result.diagnostics.set("gradient_norm", state.gradient_norm);
    result.diagnostics.set("relative_gradient_norm", state.relative_gradient);
    result.diagnostics.set("init", init);
    if (variables.isChain()) {
      result.diagnostics.set("segments", static_cast<std::int64_t>(variables.segmentCount()));
      result.diagnostics.set("movable_unknowns", static_cast<std::int64_t>(variables.size()));
      result.diagnostics.set("far_trials", static_cast<std::int64_t>(objective.far_trials));
    }

    const std::string facts =
        " (" + nloptResultName(code) + ", " + std::to_string(objective.evaluations) +
        " evaluations, " + std::to_string(restarts) +
        " restarts, ∫κ²ds = " + formatNumber(state.value) + ", relative gradient norm " +
        formatNumber(state.relative_gradient) + ")";
    const std::string holds_iterate = "; the path holds the best iterate found";
    if (!std::isfinite(state.value)) {
      result.status = SolveStatus::kNumericalFailure;
      result.message = "the bending energy is not finite at the best iterate" + facts;
      return result;
    }
    result.diagnostics.set("adaptive_objective", adaptive_value);
    result.diagnostics.set("fine_rule", std::string(objective.rule == &fine_rule ? "yes" : "no"));
    if (objective.runaway) {
      result.status = SolveStatus::kNotConverged;
      result.message =
          "no minimizer: ∫κ²ds keeps decreasing as the curve grows (" +
          (objective.chain ? "a descent step reached " + formatNumber(kRunawayBestExtent)
                           : "a candidate reached " + formatNumber(kRunawayExtent)) +
          " fixed-point scales; ∫κ²ds scales like 1/size, its infimum here is not attained)" +
          facts + holds_iterate;
      return result;
    }
    if (std::abs(adaptive_value - state.value) >
        kRuleAgreement * std::max(adaptive_value, 1.0 / scale)) {
      result.status = SolveStatus::kNumericalFailure;
      result.message =
          "the fixed quadrature rule does not resolve the final curve (fixed-rule "
          "∫κ²ds = " +
          formatNumber(state.value) + ", adaptive " + formatNumber(adaptive_value) +
          "): the curvature spikes between nodes" + facts + holds_iterate;
      return result;
    }
    if (variables.size() == 0) {
      result.status = SolveStatus::kOk;
      result.summary.path_kind = PathKind::kAnswer;
      result.message = "no movable control point: the curve is fixed";
      return result;
    }
    if (isStall(code, objective.chain)) {
      // Includes ROUNDOFF_LIMITED (rounding prevents progress, typically at the optimum to
      // machine precision): for every stop of this kind the gradient decides.
      if (state.relative_gradient <= gradient_tolerance) {
        result.status = SolveStatus::kOk;
        result.summary.path_kind = PathKind::kAnswer;
        result.message = "converged: relative gradient norm below gradient_tolerance" + facts;
      } else {
        result.status = SolveStatus::kNotConverged;
        result.message = "NLopt stopped " + std::to_string(restarts + 1) +
                         " times with the relative gradient norm above gradient_tolerance = " +
                         formatNumber(gradient_tolerance) + facts + holds_iterate;
      }
      return result;
    }
    switch (code) {
      case nlopt::MAXEVAL_REACHED:
        result.status = SolveStatus::kIterationLimit;
        result.message = "max_evaluations reached" + facts + holds_iterate;
        break;
      case nlopt::MAXTIME_REACHED:
        result.status = SolveStatus::kTimeLimit;
        result.message = "max_time_s reached" + facts + holds_iterate;
        break;
      case nlopt::FORCED_STOP:
        result.status = SolveStatus::kNumericalFailure;
        result.message =
            "stopped after repeated non-finite bending energies" + facts + holds_iterate;
        break;
      case nlopt::FAILURE:
        result.status = SolveStatus::kNumericalFailure;
        result.message = "NLopt failed: " + library_error + facts + holds_iterate;
        break;
      default:
        result.status = SolveStatus::kInternalError;
        result.message = "NLopt error: " + library_error + facts + holds_iterate;
        break;
    }
    return result;
  }
};

}  // namespace

std::unique_ptr<Solver> makeExactBendingSolver() {
  return std::make_unique<ExactBendingSolver>();
}

}  // namespace smoothbench
