// bounded-curvature: the shortest curve of the family whose curvature never exceeds a bound,
//   minimize L = ∫0^1 |P'| dt  subject to  κ(t) ≤ K = kappa_max for all t ∈ [0, 1],
// over the same movable control points as the composite solver (bezierTemplate), with Ipopt 3.11
// through its C++ TNLP interface. Tracing K gives the length–curvature frontier of the family.
// The problem is not convex: the answer is a local minimizer (from the start chosen by init).
//
// Semi-infinite constraint, by exchange: Ipopt solves the problem with the constraints
//   h(t_j) = (|P'×P''|² − K²|P'|⁶) / (K²|P'|⁶) = κ(t_j)²/K² − 1 ≤ 0
// (baselines/curvature_bound_constraint.hpp) at a finite set of parameters t_j, initially the
// ends and `constraint_samples` equally spaced interior points (default 48: on 60 random-2d
// scenarios 56 ok with 16, 57 with 48 and with 100, and fewer rounds than with 16). After each
// solve the true maximum of κ is measured with maxCurvature (solvers/curve_geometry.hpp, the
// harness's root-found κmax); while it exceeds K(1 + kBoundSlack), its parameter joins the set,
// with every local maximum of κ above the bound on a grid of 16(n + 1) parameters and the midpoints
// between each of these and its enforced neighbours (a bulge between two enforced parameters
// shrinks ~16-fold per round instead of ~4-fold), and Ipopt re-solves, warm-started from the
// previous curve and multipliers. The final curve meets the bound to K(1 + kBoundSlack) by the
// root-found maximum.
//
// Scaling: the polynomial form |P'×P''|² − K²|P'|⁶ ≤ 0 is divided by K²|P'(t_j)|⁶, so Ipopt sees
// κ²/K² − 1, O(1) near the bound whatever the chord and the local speed. Dividing by a constant
// (a power of the chord) is not enough: the polynomial form holds trivially where the speed
// vanishes, and the length minimizer then runs into cusps at and between the sampled parameters
// (on the default corpus: κmax up to 1e5 1/m, iteration limits and a false "infeasible"); the
// divided form excludes zero speed.
//
// Two phases. Length: minimize the smoothed length L_ε = ∫ √(|P'|² + ε²) dt (L ≤ L_ε ≤ L + ε)
// with ε the speed floor of the fixed-rule functionals (kSpeedFloorRelative · scale; a curve that
// meets the bound has no point of zero speed, so L is smooth there and no continuation in ε is
// needed, unlike exact-length), subject to h(t_j) ≤ 0. Feasibility, used when the start is far
// above the bound (true κmax > kFarAbove · K), or a length round cannot reach the sampled bounds
// from a curve above them: minimize σ over (x, σ) subject to log(2 + h(t_j)) ≤ σ, σ ≥ σ_target,
// i.e. the largest sampled κ²/K² + 1 in log scale (smooth also where κ = 0, and O(1) for κ from
// 0 to 1e4 K), down to a margin below the bound (κ ≤ (1 − kFeasibilityMargin) K at the
// samples); always feasible, so Ipopt needs no restoration phase. When it converges above the
// bound with the true κmax within kTightRelaxation of the sampled one, the sampled relaxation's
// least max κ (a local minimum) exceeds K, so no nearby curve of the family meets the bound: the
// status is infeasible. When the true κmax is further above, the exchange goes on in this phase.
// When its curve meets the bound by the true κmax, the length phase resumes from it.
//
// Trust box: every round moves each coordinate at most `radius` from the round's start. L is
// nearly flat along reparametrizations of the curve, and without the box the length rounds of
// higher degrees reparametrize wildly and hide sharp turns (near cusps) between the enforced
// parameters. A round that ends on the box is not a solution yet: the next one continues from
// its result in a box twice as large. A length round that fails (iteration limit, numerical
// trouble) or ends far above the bound is retried from its start (if that was within
// kFarAbove · K) in a box four times smaller, with the parameters of its violations enforced.
// ok needs a last round that ends inside its box.
//
// Derivatives: exact first and second derivatives of the objectives and the constraints (Ipopt
// hessian_approximation = exact; the length's from baselines/arc_length_hessian.hpp). The length
// is integrated on a fixed rule adapted to the speed of each round's start curve
// (baselines/graded_rule.hpp); ok requires that this fixed-rule L agrees with the harness's
// adaptive arcLength to kRuleAgreement (relative), otherwise the round is repeated on a rule
// adapted to its result.
//
// Start (parameter init): composite-bending (default) is the composite minimizer with w1 = 0,
// w2 = 1: its curvature is low and evenly spread, so for a bound near or above its κmax the
// length phase starts feasible and shortens the curve until the bound binds. composite-stretch
// (w1 = 1, w2 = 0) is shorter but has its curvature peaks near the ends, far above most bounds;
// linear spaces the movable points evenly between their fixed neighbours. Measured (default
// corpus, 16 scenarios / random-2d seed 1, 60 scenarios; ok and total Ipopt iterations):
// composite-bending 16, 2200 / 58, 11097; linear 16, 3147 / 58, 12292; composite-stretch
// 15, 3302 / 54, 27283 (4 time limits). The other 2 of the 60 are infeasible from every start.
//
// Statuses: ok when the true κmax ≤ K(1 + kBoundSlack), Ipopt converged on the last (length)
// round, and the fixed-rule and adaptive lengths agree. infeasible when the family cannot meet
// the bound: the fixed points alone decide κ at a parameter and it exceeds K (e.g. κ(0) when p0,
// p1, p2 are fixed: a proof), or the feasibility phase converged with its sampled max κ above
// K(1 + kBoundSlack) (a local statement); the message gives the smallest true κmax reached and K.
// iteration_limit: max_iterations in a round that cannot be retried, or max_exchange_rounds
// solves without meeting the bound; time_limit: max_time_s (wall clock, over all rounds);
// not_converged: Ipopt stopped otherwise, no new parameter could be added (the measured maximum is
// already enforced), or the feasibility phase ended above K after some curve had met it (no false
// infeasible); numerical_failure: Ipopt's numerical failures, a non-finite length, or a rule
// disagreement that re-adapting did not remove; internal_error: an Ipopt error code (an option it
// rejects, an exception; baselines/ipopt_glue.hpp). On a status other than ok the path holds the
// last iterate (the message says so).
//
// Code: BoundedCurvatureExchange holds the state of one solve and names its steps (solveRound,
// afterRound, retryFromRoundStart, exchange, switchPhase, claimInfeasibleOrRestart, result); the
// round's problem is BoundedCurvatureNlp (baselines/bounded_curvature_nlp.hpp), and every Ipopt
// solve goes through runIpopt (baselines/ipopt_glue.hpp).
//
// Diagnostics: init, kappa_bound (K, 1/m), ipopt_status (of the last Ipopt run), iterations
// (Ipopt iterations over all rounds), exchange_rounds (Ipopt solves, both phases),
// feasibility_rounds (of them in the feasibility phase), constraint_count (parameters enforced in
// the last round), starts_tried (see infeasible), bound_margin (see kRoundsBeforeMargin), objective
// (fixed-rule L of the final curve, metres), adaptive_objective (the harness's arcLength of it),
// final_kappa_max (maxCurvature of the final curve, 1/m) and final_kappa_max_t (where),
// smallest_kappa_max (least true κmax among the start and the rounds' curves, 1/m), rule_nodes,
// round_summary ("phase:status:iterations:κmax" per round, phase L or F).
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "baselines/arc_length_hessian.hpp"
#include "baselines/bounded_curvature_nlp.hpp"
#include "baselines/curvature_bound_constraint.hpp"
#include "baselines/graded_rule.hpp"
#include "baselines/initial_guess.hpp"
#include "baselines/ipopt_glue.hpp"
#include "baselines/movable_coordinates.hpp"
#include "baselines/time_limit.hpp"
#include "solvers/bezier.hpp"
#include "solvers/curve_geometry.hpp"
#include "solvers/exact_functionals.hpp"
#include "solvers/solver.hpp"

namespace smoothbench {
namespace {

// ok when the true κmax ≤ K(1 + kBoundSlack).
constexpr double kBoundSlack = 1e-6;
// Ipopt's constraint violation tolerance (on κ²/K² − 1 and on the log form): far below
// kBoundSlack, so a converged round meets its sampled bounds.
constexpr double kConstraintViolationTolerance = 1e-10;
// A start whose true κmax exceeds kFarAbove · K goes to the feasibility phase; a length round
// from a start within kFarAbove · K that ends above it is retried in a smaller box.
constexpr double kFarAbove = 2.0;
// The feasibility phase aims at κ ≤ (1 − kFeasibilityMargin) K at the sampled parameters. It
// reports infeasible only where its sampled maximum is within kTightRelaxation of the true κmax
// (else the maximum hides between the enforced parameters, and the exchange goes on).
constexpr double kFeasibilityMargin = 1e-2;
constexpr double kTightRelaxation = 1e-2;
// Warm start of rounds after the first: the previous curve and multipliers, pushed this far
// off the bounds, and this barrier parameter (measured on the default corpus and random-2d:
// fewer iterations than a cold start or than pushes of 1e-9 or 1e-4).
constexpr double kWarmStartPush = 1e-6;
constexpr double kWarmStartMu = 1e-6;
// Trust box (see the top of the file): initially kInitialRadiusRelative · scale, ×kRadiusGrowth
// after a round that ends on it, ×kRadiusShrink for a retried round. On 60 random-2d scenarios
// (seed 1): 38 ok without the box, 57 with it (the other 3 infeasible).
constexpr double kInitialRadiusRelative = 0.5;
constexpr double kRadiusGrowth = 2.0;
constexpr double kRadiusShrink = 0.25;
// A coordinate this close (relative to the radius) to the box counts as on it.
constexpr double kBoxActiveRelative = 1e-3;
// After kRoundsBeforeMargin length rounds that ended above the bound, one that ends at most
// kLargestMargin (relative) above it tightens the sampled bound by its excess: on an arc where
// κ ≈ K the bulges between enforced parameters otherwise shrink slowly and unevenly (seen: 43
// rounds between 1e-5 and 1e-6 above K on random-2d-s1-0131). The answer then meets K, and its
// length exceeds the frontier's by about the margin times K·|dL/dK| (diagnostic bound_margin).
constexpr int kRoundsBeforeMargin = 10;
constexpr double kLargestMargin = 1e-4;
// Local maxima of κ are looked for on a grid of kGridPerControlPoint · (n + 1) parameters.
constexpr int kGridPerControlPoint = 16;
// A new parameter this close to an enforced one counts as that one.
constexpr double kSameParameter = 1e-12;
// The fixed rule: pieces bisected until each integrates the speed to kRuleTolerance · L, at
// most kMaxRulePieces pieces; the fixed-rule L must match the adaptive arcLength to
// kRuleAgreement (relative), else the round is repeated on a rule adapted to its result.
constexpr double kRuleTolerance = 1e-15;
constexpr int kMaxRulePieces = 4000;
constexpr double kRuleAgreement = 1e-10;

// Start curves (parameter init).
constexpr std::string_view kInitBending = "composite-bending";
constexpr std::string_view kInitStretch = "composite-stretch";

// The fixed quadrature rule with its cached basis derivatives, adapted to a curve's speed.
struct RoundRule {
  std::unique_ptr<QuadratureRule> rule;
  std::unique_ptr<ArcLengthHessian> length;

  RoundRule(int degree, QuadratureRule adapted)
      : rule(std::make_unique<QuadratureRule>(std::move(adapted))),
        length(std::make_unique<ArcLengthHessian>(degree, *rule)) {}
};

RoundRule ruleFor(const ControlPoints& points) {
  const BezierCurve velocity = BezierCurve(points).hodograph(1);
  auto speed = [&](double t) { return velocity.evaluate(t).norm(); };
  const double length = arcLengthFixed(points, endGradedGaussLegendreRule(), nullptr);
  return RoundRule(static_cast<int>(points.rows()) - 1,
                   curveAdaptedGaussLegendreRule(speed, kRuleTolerance * length, kMaxRulePieces));
}

// The parameters an exchange round adds, none of them already enforced: the root-found
// maximum `peak`, the local maxima of κ above `accepted` on the grid, and for each of these the
// midpoints to its enforced neighbours.
std::vector<double> parametersToAdd(const BezierCurve& curve, const CurveExtremum& peak,
                                    double accepted, std::vector<double> enforced) {
  std::vector<double> peaks{peak.t};
  const int grid = kGridPerControlPoint * (curve.degree() + 1);
  std::vector<double> kappa(static_cast<size_t>(grid + 1));
  for (int i = 0; i <= grid; ++i) {
    kappa[static_cast<size_t>(i)] = curvatureAt(curve, static_cast<double>(i) / grid);
  }
  for (int i = 0; i <= grid; ++i) {
    const double k = kappa[static_cast<size_t>(i)];
    const bool left = i == 0 || k >= kappa[static_cast<size_t>(i - 1)];
    const bool right = i == grid || k >= kappa[static_cast<size_t>(i + 1)];
    if (left && right && k > accepted) peaks.push_back(static_cast<double>(i) / grid);
  }
  std::sort(enforced.begin(), enforced.end());
  const std::vector<double> neighbours = enforced;
  std::vector<double> added;
  auto add = [&](double t) {
    for (double e : enforced) {
      if (std::abs(e - t) <= kSameParameter) return;
    }
    added.push_back(t);
    enforced.push_back(t);
  };
  for (double t : peaks) {
    add(t);
    const auto above = std::upper_bound(neighbours.begin(), neighbours.end(), t);
    if (above != neighbours.end()) add(0.5 * (t + *above));
    if (above != neighbours.begin()) add(0.5 * (t + *(above - 1)));
  }
  return added;
}

// Whether a round's result `x` reached the trust box of half-width `radius` around its start
// (Ipopt's interior point stops a little inside an active bound).
bool boxActive(const std::vector<double>& x, const std::vector<double>& start, double radius) {
  for (size_t k = 0; k < x.size(); ++k) {
    if (std::abs(x[k] - start[k]) >= radius * (1.0 - kBoxActiveRelative)) return true;
  }
  return false;
}

std::string perMetre(double kappa) {
  return formatNumber(kappa) + " 1/m";
}

// The template with its movable points at the start named by `init` (parameter init).
Expected<BezierTemplate> startCurve(const Problem& problem, std::string_view init) {
  CompositeWeights weights;
  weights.w = init == kInitStretch ? std::array<double, 4>{1.0, 0.0, 0.0, 0.0}
                                   : std::array<double, 4>{0.0, 1.0, 0.0, 0.0};
  return startingTemplate(problem, init == kInitLinear ? kInitLinear : kInitComposite, weights);
}

// What ended the exchange.
enum class Outcome {
  kMet,                // bound met, rule agrees
  kFixedPointsExceed,  // κ at a parameter decided by the fixed points alone exceeds K
  kSampledInfeasible,  // the feasibility phase's least sampled max κ exceeds K
  kFeasibilityLost,    // the feasibility phase ended above K after a curve had met it
  kIpoptStopped,       // an Ipopt stop that is not retried (its meaning: solveStatusOf)
  kRoundLimit,         // max_exchange_rounds
  kTimeLimit,          // max_time_s
  kStalled,            // no new parameter to add
  kRuleDisagrees,      // fixed-rule L and adaptive L disagree after re-adapting
  kNonFiniteLength,    // the final curve's fixed-rule L is not finite
};

// The exchange of one solve (see the top of the file): its state, and its steps by name. run()
// goes round by round: a round is one Ipopt solve (solveRound); its result calls for a retry from
// the round's start in a smaller box, an exchange (the violations' parameters join the enforced
// ones), a phase switch, a restart from another start, or an outcome (afterRound).
class BoundedCurvatureExchange {
 public:
  BoundedCurvatureExchange(const Problem& problem, const ParamValues& params,
                           const Deadline& deadline, BezierTemplate bezier);

  Outcome run();
  /// The solve's result for the outcome of run(): status, message, path and diagnostics.
  Result result(Outcome outcome) const;

 private:
  // Where a round started and how Ipopt left it.
  struct Round {
    std::vector<double> start;
    double start_peak = 0.0;  // true κmax at the start
    double final_sigma = 0.0;
    bool deadline_passed = false;
  };

  bool enforceInitialSamples();
  bool addBound(double t);
  Round solveRound();
  IpoptSettings ipoptSettings() const;
  std::optional<Outcome> afterRound(const Round& round);
  std::optional<Outcome> exchange();
  std::optional<Outcome> continueBeyondBox();
  std::optional<Outcome> afterFeasibilityRound(const Round& round);
  std::optional<Outcome> claimInfeasibleOrRestart();
  std::optional<Outcome> afterLengthRoundAbove(bool far_above);
  std::optional<Outcome> afterBoundMet();
  void retryFromRoundStart(const Round& round);
  void restartFrom(const std::vector<double>& start);
  void switchPhase(Phase next);
  void continueWarm();
  void moveTo(const std::vector<double>& at);
  std::optional<std::vector<double>> nextStart();
  ControlPoints curveAt(const std::vector<double>& at) const;
  void describe(Outcome outcome, double value, double adaptive_value,
                const ControlPoints& final_points, Result& result) const;

  // The problem, the parameters and the constants derived from them.
  const Problem& problem_;
  const Deadline& deadline_;
  const std::string init_;
  const BezierTemplate bezier_;
  const MovableCoordinates layout_;
  const double kappa_;
  const double kappa_squared_;
  const double accepted_;  // K(1 + kBoundSlack)
  const double scale_;
  const double epsilon_;       // the length's smoothing
  const double sigma_target_;  // log(2 + h) at κ = (1 − kFeasibilityMargin) K, h = κ²/K² − 1
  const double tolerance_;
  const long max_iterations_;
  const long max_rounds_;
  const long samples_;

  // The current curve: movable coordinates, points, true κmax.
  std::vector<double> x_;
  ControlPoints current_;
  CurveExtremum peak_;
  double smallest_peak_;
  // The exchange: enforced parameters, phase, trust box, warm start, rule.
  std::vector<SampledBound> bounds_;
  Phase phase_ = Phase::kLength;
  double radius_;
  bool warm_ = false;      // warm start from the last solve of the same phase
  double margin_ = 0.0;    // the length phase enforces κ ≤ K / (1 + margin) at the samples
  int length_rounds_ = 0;  // converged length rounds that ended above the bound
  RoundRule round_rule_;
  // Before an infeasibility claim the feasibility phase also runs from the other starts.
  std::vector<std::string> other_starts_;
  int starts_tried_ = 1;
  // What the outcome's message reports.
  double deciding_t_ = 0.0;     // kFixedPointsExceed: the parameter in question
  double sampled_kappa_ = 0.0;  // the feasibility phase's sampled max κ of its last round
  double least_sampled_kappa_ = std::numeric_limits<double>::infinity();
  SolveStatus ipopt_stop_ = SolveStatus::kOk;  // kIpoptStopped: solveStatusOf(status_)
  Ipopt::ApplicationReturnStatus status_ = Ipopt::Solve_Succeeded;  // of the last Ipopt run
  std::string status_text_ = "not run";
  long iterations_ = 0;
  int rounds_ = 0;
  int feasibility_rounds_ = 0;
  bool finalized_ = true;
  std::string round_summary_;
};

BoundedCurvatureExchange::BoundedCurvatureExchange(const Problem& problem,
                                                   const ParamValues& params,
                                                   const Deadline& deadline, BezierTemplate bezier)
    : problem_(problem),
      deadline_(deadline),
      init_(params.choice("init")),
      bezier_(std::move(bezier)),
      layout_(bezier_.degree(), bezier_.dim(), bezier_.movable),
      kappa_(params.real("kappa_max")),  // in (0, 1e9]: resolveParams checked it
      kappa_squared_(kappa_ * kappa_),
      accepted_(kappa_ * (1.0 + kBoundSlack)),
      scale_(fixedPointScale(bezier_)),
      epsilon_(kSpeedFloorRelative * scale_),
      sigma_target_(std::log(1.0 + (1.0 - kFeasibilityMargin) * (1.0 - kFeasibilityMargin))),
      tolerance_(params.real("tolerance")),
      max_iterations_(params.integer("max_iterations")),
      max_rounds_(params.integer("max_exchange_rounds")),
      samples_(params.integer("constraint_samples")),
      x_(layout_.gather(bezier_.points)),
      current_(bezier_.points),
      peak_(maxCurvature(BezierCurve(bezier_.points))),
      smallest_peak_(peak_.value),
      radius_(kInitialRadiusRelative * scale_),
      round_rule_(ruleFor(curveAt(x_))) {
  for (std::string_view name : {kInitBending, kInitLinear, kInitStretch}) {
    if (name != init_) other_starts_.emplace_back(name);
  }
}

Outcome BoundedCurvatureExchange::run() {
  if (!enforceInitialSamples()) return Outcome::kFixedPointsExceed;
  if (layout_.size() == 0) {
    deciding_t_ = peak_.t;
    return peak_.value <= accepted_ ? Outcome::kMet : Outcome::kFixedPointsExceed;
  }
  phase_ = peak_.value > kFarAbove * kappa_ ? Phase::kFeasibility : Phase::kLength;
  while (true) {
    if (rounds_ >= max_rounds_) return Outcome::kRoundLimit;
    if (deadline_.passed()) return Outcome::kTimeLimit;
    const Round round = solveRound();
    if (const std::optional<Outcome> outcome = afterRound(round)) return *outcome;
  }
}

// The ends and `constraint_samples` equally spaced interior parameters; false when the fixed
// points alone violate the bound at one of them.
bool BoundedCurvatureExchange::enforceInitialSamples() {
  for (long j = 0; j <= samples_ + 1; ++j) {
    if (!addBound(static_cast<double>(j) / static_cast<double>(samples_ + 1))) return false;
  }
  return true;
}

// Enforces the bound at t; false (deciding_t_ = t) when the fixed points alone violate it.
bool BoundedCurvatureExchange::addBound(double t) {
  CurvatureBoundConstraint constraint(bezier_.degree(), t);
  if (constraint.isConstant(layout_)) {
    // κ(t) does not depend on the movable points: a fixed fact of the family.
    if (curvatureAt(BezierCurve(curveAt(x_)), t) > accepted_) {
      deciding_t_ = t;
      return false;
    }
    return true;
  }
  bounds_.push_back({std::move(constraint), 0.0, 0.0});
  return true;
}

// One Ipopt solve from the current curve, in the current phase, box and rule; the current curve
// becomes its result.
BoundedCurvatureExchange::Round BoundedCurvatureExchange::solveRound() {
  Round round;
  round.start = x_;
  round.start_peak = peak_.value;
  const double bound_kappa_squared =
      phase_ == Phase::kLength ? kappa_squared_ / ((1 + margin_) * (1 + margin_)) : kappa_squared_;
  Ipopt::SmartPtr<BoundedCurvatureNlp> nlp = new BoundedCurvatureNlp(
      phase_, bezier_.points, layout_, *round_rule_.length, epsilon_, bound_kappa_squared,
      sigma_target_, bounds_, x_, warm_, deadline_, radius_);
  status_ = runIpopt(Ipopt::GetRawPtr(nlp), ipoptSettings());
  status_text_ = ipoptStatusName(status_);
  ++rounds_;
  if (phase_ == Phase::kFeasibility) ++feasibility_rounds_;
  iterations_ += nlp->iterations();
  finalized_ = finalized_ && nlp->finalized();
  if (nlp->finalized()) x_ = nlp->finalX();
  current_ = curveAt(x_);
  peak_ = maxCurvature(BezierCurve(current_));
  smallest_peak_ = std::min(smallest_peak_, peak_.value);
  round_summary_ += std::string(round_summary_.empty() ? "" : ", ") +
                    (phase_ == Phase::kLength ? "L:" : "F:") + status_text_ + ":" +
                    std::to_string(nlp->iterations()) + ":" + formatNumber(peak_.value);
  round.final_sigma = nlp->finalSigma();
  round.deadline_passed = nlp->deadlinePassed();
  return round;
}

IpoptSettings BoundedCurvatureExchange::ipoptSettings() const {
  IpoptSettings settings;
  settings.tolerance = tolerance_;
  settings.max_iterations = max_iterations_;
  settings.hessian_approximation = "exact";
  settings.numeric_options = {{"constr_viol_tol", kConstraintViolationTolerance},
                              {"acceptable_constr_viol_tol", kConstraintViolationTolerance}};
  if (warm_) {
    settings.string_options.emplace_back("warm_start_init_point", "yes");
    for (const char* push :
         {"warm_start_bound_push", "warm_start_slack_bound_push", "warm_start_mult_bound_push"}) {
      settings.numeric_options.emplace_back(push, kWarmStartPush);
    }
    settings.numeric_options.emplace_back("mu_init", kWarmStartMu);
  }
  return settings;
}

// What the round's result calls for; an outcome ends the exchange.
std::optional<Outcome> BoundedCurvatureExchange::afterRound(const Round& round) {
  if (round.deadline_passed || status_ == Ipopt::Maximum_CpuTime_Exceeded) {
    return Outcome::kTimeLimit;
  }
  const bool converged = ipoptConverged(status_);
  const bool lost_feasibility =
      status_ == Ipopt::Infeasible_Problem_Detected || status_ == Ipopt::Restoration_Failed;
  if (phase_ == Phase::kLength && lost_feasibility && round.start_peak > accepted_) {
    // Ipopt could not reach the sampled bounds from a curve above them: the feasibility phase
    // decides.
    switchPhase(Phase::kFeasibility);
    return std::nullopt;
  }
  const bool far_above = peak_.value > kFarAbove * kappa_;
  if (phase_ == Phase::kLength && (!converged || far_above) &&
      round.start_peak <= kFarAbove * kappa_) {
    // The length round failed or hid a sharp turn (near cusp) between the enforced parameters:
    // enforce them there and retry from the round's start in a smaller box.
    if (peak_.value > accepted_ && exchange() == Outcome::kFixedPointsExceed) {
      return Outcome::kFixedPointsExceed;
    }
    retryFromRoundStart(round);
    return std::nullopt;
  }
  if (phase_ == Phase::kFeasibility && !converged &&
      status_ != Ipopt::Infeasible_Problem_Detected && std::isfinite(round.start_peak)) {
    // The feasibility round failed (iteration limit, numerical trouble): retry from its start in
    // a smaller box.
    retryFromRoundStart(round);
    return std::nullopt;
  }
  if (!converged) {
    ipopt_stop_ = solveStatusOf(status_);
    return Outcome::kIpoptStopped;
  }
  if (boxActive(x_, round.start, radius_)) return continueBeyondBox();
  if (phase_ == Phase::kFeasibility) return afterFeasibilityRound(round);
  if (peak_.value > accepted_) return afterLengthRoundAbove(far_above);
  return afterBoundMet();
}

// Enforces the parameters of the current curve's violations (parametersToAdd); an outcome when
// the exchange cannot go on.
std::optional<Outcome> BoundedCurvatureExchange::exchange() {
  std::vector<double> enforced;
  for (const SampledBound& bound : bounds_) enforced.push_back(bound.constraint.t());
  const std::vector<double> added =
      parametersToAdd(BezierCurve(current_), peak_, accepted_, enforced);
  if (added.empty()) return Outcome::kStalled;
  for (double t : added) {
    if (!addBound(t)) return Outcome::kFixedPointsExceed;
  }
  return std::nullopt;
}

// The round ended on its trust box: not a local solution yet, go on from here in a larger box.
std::optional<Outcome> BoundedCurvatureExchange::continueBeyondBox() {
  if (peak_.value > accepted_) {
    if (const std::optional<Outcome> stop = exchange()) return stop;
  }
  radius_ *= kRadiusGrowth;
  if (phase_ == Phase::kFeasibility && peak_.value <= accepted_) {
    switchPhase(Phase::kLength);
  } else {
    continueWarm();
  }
  return std::nullopt;
}

// A converged feasibility round inside its box: the length phase when the bound is met, an
// infeasibility claim when the sampled relaxation is tight above K, else an exchange.
std::optional<Outcome> BoundedCurvatureExchange::afterFeasibilityRound(const Round& round) {
  sampled_kappa_ = kappa_ * std::sqrt(std::max(std::exp(round.final_sigma) - 1.0, 0.0));
  if (peak_.value <= accepted_) {  // the bound is met: shorten the curve from here
    switchPhase(Phase::kLength);
    return std::nullopt;
  }
  if (sampled_kappa_ > accepted_ && peak_.value <= sampled_kappa_ * (1.0 + kTightRelaxation)) {
    return claimInfeasibleOrRestart();
  }
  // The sampled maximum misses the true one (a sharp turn between the enforced parameters):
  // enforce it, and retry from the round's start if that was better.
  if (const std::optional<Outcome> stop = exchange()) return stop;
  if (peak_.value > kFarAbove * std::max(kappa_, sampled_kappa_) &&
      round.start_peak < peak_.value) {
    retryFromRoundStart(round);
  } else {
    continueWarm();
  }
  return std::nullopt;
}

// The least sampled max κ exceeds K and the true κmax is just above it: locally, no curve of the
// family meets the bound. The other starts are tried before saying so; a curve seen earlier that
// met the bound contradicts the claim.
std::optional<Outcome> BoundedCurvatureExchange::claimInfeasibleOrRestart() {
  least_sampled_kappa_ = std::min(least_sampled_kappa_, sampled_kappa_);
  if (smallest_peak_ <= accepted_) return Outcome::kFeasibilityLost;
  const std::optional<std::vector<double>> start = nextStart();
  if (!start) return Outcome::kSampledInfeasible;
  restartFrom(*start);
  return std::nullopt;
}

// A converged length round inside its box, above the bound: exchange, and after
// kRoundsBeforeMargin such rounds tighten the sampled bound by a small excess.
std::optional<Outcome> BoundedCurvatureExchange::afterLengthRoundAbove(bool far_above) {
  if (const std::optional<Outcome> stop = exchange()) return stop;
  const double excess = peak_.value / kappa_ - 1.0;
  if (++length_rounds_ >= kRoundsBeforeMargin && excess <= kLargestMargin) {
    margin_ += excess;  // the exchange creeps: end it with a sampled bound below K
  }
  if (far_above) {
    switchPhase(Phase::kFeasibility);
  } else {
    continueWarm();
  }
  return std::nullopt;
}

// The bound is met: the length must be resolved by the rule Ipopt minimized on, else the round
// is repeated on a rule adapted to its result.
std::optional<Outcome> BoundedCurvatureExchange::afterBoundMet() {
  RoundRule next = ruleFor(current_);
  const double old_value =
      round_rule_.length->smoothedLength(current_, layout_, 0.0, nullptr, nullptr);
  const double new_value = next.length->smoothedLength(current_, layout_, 0.0, nullptr, nullptr);
  const bool resolved = std::abs(old_value - new_value) <= kRuleAgreement * new_value;
  round_rule_ = std::move(next);
  warm_ = true;
  if (resolved) return Outcome::kMet;
  return std::nullopt;
}

// Back to the round's start, in a box kRadiusShrink times the size, cold.
void BoundedCurvatureExchange::retryFromRoundStart(const Round& round) {
  moveTo(round.start);
  radius_ *= kRadiusShrink;
  warm_ = false;
  round_rule_ = ruleFor(current_);
}

// A fresh start curve: its phase by its κmax, the initial box, cold.
void BoundedCurvatureExchange::restartFrom(const std::vector<double>& start) {
  ++starts_tried_;
  moveTo(start);
  smallest_peak_ = std::min(smallest_peak_, peak_.value);
  phase_ = peak_.value > kFarAbove * kappa_ ? Phase::kFeasibility : Phase::kLength;
  radius_ = kInitialRadiusRelative * scale_;
  warm_ = false;
  round_rule_ = ruleFor(current_);
}

// The next round from the current curve in the other phase, cold.
void BoundedCurvatureExchange::switchPhase(Phase next) {
  phase_ = next;
  warm_ = false;
  round_rule_ = ruleFor(current_);
}

// The next round from the current curve in the same phase, warm.
void BoundedCurvatureExchange::continueWarm() {
  warm_ = true;
  round_rule_ = ruleFor(current_);
}

void BoundedCurvatureExchange::moveTo(const std::vector<double>& at) {
  x_ = at;
  current_ = curveAt(x_);
  peak_ = maxCurvature(BezierCurve(current_));
}

// The movable coordinates of the next start in other_starts_ that can be built; none left: empty.
std::optional<std::vector<double>> BoundedCurvatureExchange::nextStart() {
  std::optional<std::vector<double>> start;
  while (!start && !other_starts_.empty()) {
    if (auto other = startCurve(problem_, other_starts_.front())) {
      start = layout_.gather(other->points);
    }
    other_starts_.erase(other_starts_.begin());
  }
  return start;
}

ControlPoints BoundedCurvatureExchange::curveAt(const std::vector<double>& at) const {
  ControlPoints p = bezier_.points;
  layout_.scatter(at.data(), p);
  return p;
}

Result BoundedCurvatureExchange::result(Outcome outcome) const {
  const ControlPoints final_points = curveAt(x_);
  const double value =
      round_rule_.length->smoothedLength(final_points, layout_, 0.0, nullptr, nullptr);
  const double adaptive_value = arcLength(BezierCurve(final_points)).value;
  if (outcome == Outcome::kMet && !std::isfinite(value)) outcome = Outcome::kNonFiniteLength;
  if (outcome == Outcome::kMet &&
      std::abs(value - adaptive_value) > kRuleAgreement * adaptive_value) {
    outcome = Outcome::kRuleDisagrees;
  }

  Result result;
  result.diagnostics.set("init", init_);
  result.diagnostics.set("kappa_bound", kappa_);
  result.diagnostics.set("ipopt_status", status_text_);
  result.summary.iterations = iterations_;  // Ipopt iterations over all rounds
  result.diagnostics.set("exchange_rounds", static_cast<std::int64_t>(rounds_));
  result.diagnostics.set("feasibility_rounds", static_cast<std::int64_t>(feasibility_rounds_));
  result.diagnostics.set("constraint_count", static_cast<std::int64_t>(bounds_.size()));
  result.summary.objective = value;  // the final length, fixed rule
  result.diagnostics.set("adaptive_objective", adaptive_value);
  result.diagnostics.set("final_kappa_max", peak_.value);
  result.diagnostics.set("final_kappa_max_t", peak_.t);
  result.diagnostics.set("smallest_kappa_max", smallest_peak_);
  result.diagnostics.set("starts_tried", static_cast<std::int64_t>(starts_tried_));
  result.diagnostics.set("bound_margin", margin_);
  result.diagnostics.set("rule_nodes", static_cast<std::int64_t>(round_rule_.rule->nodes.size()));
  result.diagnostics.set("round_summary", round_summary_);
  result.path.dim = bezier_.dim();
  result.path.segments.push_back(BezierSegment{BezierCurve(final_points)});
  // The answer when ok (describe); otherwise the last iterate or the initial guess, kept.
  result.summary.path_kind = PathKind::kLastIterate;
  describe(outcome, value, adaptive_value, final_points, result);
  return result;
}

// The status and the message of `outcome`.
void BoundedCurvatureExchange::describe(Outcome outcome, double value, double adaptive_value,
                                        const ControlPoints& final_points, Result& result) const {
  const std::string facts = " (K = " + perMetre(kappa_) + ", κmax = " + perMetre(peak_.value) +
                            ", L = " + formatNumber(value) + ", " + std::to_string(rounds_) +
                            " rounds, " + std::to_string(bounds_.size()) + " bounds, " +
                            std::to_string(iterations_) + " iterations, last " + status_text_ + ")";
  const std::string holds_iterate =
      finalized_ ? "; the path holds the last iterate" : "; the path holds the initial guess";
  const std::string reached =
      "smallest κmax reached " + perMetre(smallest_peak_) + ", K = " + perMetre(kappa_);
  switch (outcome) {
    case Outcome::kMet:
      result.status = SolveStatus::kOk;
      result.summary.path_kind = PathKind::kAnswer;
      result.message =
          layout_.size() == 0
              ? "no movable control point: the fixed curve meets the bound" + facts
              : std::string(status_ == Ipopt::Solved_To_Acceptable_Level
                                ? "converged to Ipopt's acceptable level, not to 'tolerance'"
                                : "converged") +
                    "; κmax ≤ K(1 + 1e-6) by the root-found maximum" +
                    (margin_ > 0.0 ? " (sampled bound tightened by " + formatNumber(margin_) +
                                         " relative to end the exchange)"
                                   : std::string()) +
                    facts;
      break;
    case Outcome::kFixedPointsExceed:
      result.status = SolveStatus::kInfeasible;
      result.message =
          "no curve of the family meets the bound: the fixed control points alone "
          "give κ(" +
          formatNumber(deciding_t_) +
          ") = " + perMetre(curvatureAt(BezierCurve(final_points), deciding_t_)) + " > K; " +
          reached + holds_iterate;
      break;
    case Outcome::kSampledInfeasible:
      result.status = SolveStatus::kInfeasible;
      result.message = "no curve of the family found with κmax ≤ K: from each of " +
                       std::to_string(starts_tried_) +
                       " starts the least largest κ at the enforced parameters is above K (at "
                       "least " +
                       perMetre(least_sampled_kappa_) +
                       "; local minima: no nearby curve does better there); " + reached + facts +
                       holds_iterate;
      break;
    case Outcome::kFeasibilityLost:
      result.status = SolveStatus::kNotConverged;
      result.message = "the feasibility phase ended above K (sampled max κ " +
                       perMetre(sampled_kappa_) + ") although a curve met the bound earlier; " +
                       reached + facts + holds_iterate;
      break;
    case Outcome::kIpoptStopped:
      result.status = ipopt_stop_;
      switch (ipopt_stop_) {
        case SolveStatus::kIterationLimit:
          result.message =
              "max_iterations reached in one Ipopt solve; " + reached + facts + holds_iterate;
          break;
        case SolveStatus::kNumericalFailure:
          result.message = "Ipopt failed numerically" + facts + holds_iterate;
          break;
        case SolveStatus::kNotConverged:
          result.message = "Ipopt stopped without convergence" + facts + holds_iterate;
          break;
        case SolveStatus::kTimeLimit:  // afterRound reports Maximum_CpuTime_Exceeded first
          result.message = "Ipopt's max_cpu_time reached" + facts + holds_iterate;
          break;
        default:
          result.message = "Ipopt error" + facts + holds_iterate;
          break;
      }
      break;
    case Outcome::kRoundLimit:
      result.status = SolveStatus::kIterationLimit;
      result.message =
          "max_exchange_rounds reached with κmax above K; " + reached + facts + holds_iterate;
      break;
    case Outcome::kTimeLimit:
      result.status = SolveStatus::kTimeLimit;
      result.message = "max_time_s (wall clock) reached; " + reached + facts + holds_iterate;
      break;
    case Outcome::kStalled:
      result.status = SolveStatus::kNotConverged;
      result.message =
          "κmax above K at parameters already enforced (Ipopt's tolerance too "
          "loose for the bound)" +
          facts + holds_iterate;
      break;
    case Outcome::kRuleDisagrees:
      result.status = SolveStatus::kNumericalFailure;
      result.message =
          "the fixed quadrature rule does not resolve the final curve (fixed-rule "
          "L = " +
          formatNumber(value) + ", adaptive " + formatNumber(adaptive_value) + ")" + facts +
          holds_iterate;
      break;
    case Outcome::kNonFiniteLength:
      result.status = SolveStatus::kNumericalFailure;
      result.message =
          "the fixed-rule length of the final curve is not finite" + facts + holds_iterate;
      break;
  }
}

class BoundedCurvatureSolver final : public Solver {
 public:
  std::string_view name() const override { return "bounded-curvature"; }
  std::string_view description() const override {
    return "shortest curve (exact arc length) over the movable control points with curvature "
           "≤ kappa_max everywhere (Ipopt, sampled bounds + exchange at the root-found maximum)";
  }
  SolverCapabilities capabilities() const override {
    SolverCapabilities can;
    can.minimizes =
        "the exact arc length over the composite's movable control points of one Bézier curve, "
        "subject to curvature ≤ kappa_max everywhere (the length-curvature frontier)";
    can.method = SolverCapabilities::Method::kIterative;
    // Ipopt 3.11's MUMPS linear solver keeps global state: two solves at once crash, so the
    // runner serializes this solver (runIpopt's lock also keeps it apart from exact-length).
    can.thread_safe = false;
    can.explicit_control_points = true;
    can.zero_curvature_ends = true;
    return can;
  }
  const std::vector<ParamSpec>& parameters() const override {
    static const std::vector<ParamSpec> specs{
        ParamSpec::real("kappa_max", 1.0, ParamRange::openClosed(0.0, 1e9),
                        "curvature bound K, 1/m (default: 1 / scenario turning_radius)"),
        ParamSpec::real("tolerance", 1e-8, ParamRange::closed(1e-14, 1e-1),
                        "Ipopt 'tol' of every round: convergence tolerance on the (scaled) KKT "
                        "error"),
        ParamSpec::integer("max_iterations", 500, 0, 1000000,
                           "Ipopt 'max_iter' of each round's solve"),
        ParamSpec::integer("max_exchange_rounds", 50, 1, 10000,
                           "most Ipopt solves (both phases) before giving up"),
        ParamSpec::integer("constraint_samples", 48, 0, 10000,
                           "equally spaced interior parameters bounded from the start (the two "
                           "ends are always bounded)"),
        maxTimeParam("over all rounds"),
        ParamSpec::choice(
            "init",
            {std::string(kInitBending), std::string(kInitStretch), std::string(kInitLinear)},
            std::string(kInitBending),
            "start: composite-bending (composite w1=0, w2=1), composite-stretch "
            "(composite w1=1, w2=0) or linear (movable points evenly spaced "
            "between fixed neighbours)"),
    };
    return specs;
  }
  std::vector<ParamSettings> scenarioSettings(const Problem& problem) const override {
    return {{{"kappa_max", 1.0 / problem.turning_radius}}};
  }

 protected:
  Result solveImpl(const Problem& problem, const ParamValues& params) const override {
    const Deadline deadline(params.real("max_time_s"));
    auto bezier_or = startCurve(problem, params.choice("init"));
    if (!bezier_or) return Result::failure(SolveStatus::kInvalidInput, bezier_or.error());
    BoundedCurvatureExchange exchange(problem, params, deadline, std::move(bezier_or).value());
    const Outcome outcome = exchange.run();
    return exchange.result(outcome);
  }
};

}  // namespace

std::unique_ptr<Solver> makeBoundedCurvatureSolver() {
  return std::make_unique<BoundedCurvatureSolver>();
}

}  // namespace smoothbench
