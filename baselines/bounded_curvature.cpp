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
// disagreement that re-adapting did not remove. On a status other than ok the path holds the
// last iterate (the message says so).
//
// Diagnostics: init, kappa_bound (K, 1/m), ipopt_status (of the last Ipopt run), iterations
// (Ipopt iterations over all rounds), exchange_rounds (Ipopt solves, both phases),
// feasibility_rounds (of them in the feasibility phase), constraint_count (parameters enforced in
// the last round), starts_tried (see infeasible), bound_margin (see kRoundsBeforeMargin), objective
// (fixed-rule L of the final curve, metres), adaptive_objective (the harness's arcLength of it),
// final_kappa_max (maxCurvature of the final curve, 1/m) and final_kappa_max_t (where),
// smallest_kappa_max (least true κmax among the start and the rounds' curves, 1/m), rule_nodes,
// round_summary ("phase:status:iterations:κmax" per round, phase L or F).
#include <coin/IpIpoptApplication.hpp>
#include <coin/IpTNLP.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "baselines/arc_length_hessian.hpp"
#include "baselines/curvature_bound_constraint.hpp"
#include "baselines/graded_rule.hpp"
#include "baselines/initial_guess.hpp"
#include "baselines/ipopt_mutex.hpp"
#include "baselines/ipopt_status_name.hpp"
#include "baselines/movable_coordinates.hpp"
#include "solvers/bezier.hpp"
#include "solvers/curve_geometry.hpp"
#include "solvers/exact_functionals.hpp"
#include "solvers/solver.hpp"

namespace smoothbench {
namespace {

using Clock = std::chrono::steady_clock;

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

enum class Phase { kFeasibility, kLength };

// One enforced parameter: the constraint and its multipliers from the last solve of each phase.
struct SampledBound {
  CurvatureBoundConstraint constraint;
  double length_multiplier = 0.0;
  double feasibility_multiplier = 0.0;
};

// One round's problem as Ipopt sees it. Length phase: variables = movable coordinates,
// objective L_ε, one inequality h_j ≤ 0 per enforced parameter. Feasibility phase: variables =
// movable coordinates and σ (last), objective σ, inequalities log(2 + h_j) − σ ≤ 0, σ ≥ σ_target.
class BoundedCurvatureNlp final : public Ipopt::TNLP {
 public:
  BoundedCurvatureNlp(Phase phase, const ControlPoints& points, const MovableCoordinates& layout,
                      const ArcLengthHessian& length, double epsilon, double kappa_squared,
                      double sigma_target, std::vector<SampledBound>& bounds,
                      std::vector<double> start, bool warm_start, Clock::time_point deadline,
                      double radius)
      : radius_(radius),
        phase_(phase),
        layout_(layout),
        length_(length),
        bounds_(bounds),
        epsilon_(epsilon),
        kappa_squared_(kappa_squared),
        sigma_target_(sigma_target),
        warm_start_(warm_start),
        deadline_(deadline),
        points_(points),
        start_(std::move(start)),
        final_x_(start_),
        gradient_(static_cast<size_t>(layout.size())) {}

  long iterations() const { return iterations_; }
  bool finalized() const { return finalized_; }
  bool deadlinePassed() const { return deadline_passed_; }
  /// Movable coordinates of the last iterate (the start until Ipopt finalizes).
  std::vector<double> finalX() const {
    return {final_x_.begin(), final_x_.begin() + layout_.size()};
  }
  /// Feasibility phase: σ of the last iterate.
  double finalSigma() const { return final_sigma_; }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = variables();
    m = static_cast<Ipopt::Index>(bounds_.size());
    nnz_jac_g = n * m;
    nnz_h_lag = layout_.size() * (layout_.size() + 1) / 2;  // σ enters linearly
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override {
    for (Ipopt::Index k = 0; k < n; ++k) {
      x_l[k] = -2e19;  // beyond nlp_lower_bound_inf (−1e19): no bound
      x_u[k] = 2e19;
    }
    if (std::isfinite(radius_)) {
      for (Ipopt::Index k = 0; k < layout_.size(); ++k) {
        x_l[k] = start_[static_cast<size_t>(k)] - radius_;
        x_u[k] = start_[static_cast<size_t>(k)] + radius_;
      }
    }
    if (phase_ == Phase::kFeasibility) x_l[n - 1] = sigma_target_;
    for (Ipopt::Index j = 0; j < m; ++j) {
      g_l[j] = -2e19;
      g_u[j] = 0.0;
    }
    return true;
  }

  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_l, Ipopt::Number* z_u, Ipopt::Index m, bool init_lambda,
                          Ipopt::Number* lambda) override {
    if (!init_x) return false;
    for (Ipopt::Index k = 0; k < layout_.size(); ++k) x[k] = start_[static_cast<size_t>(k)];
    if (phase_ == Phase::kFeasibility) {
      // σ starts above every sampled value: the start is feasible.
      layout_.scatter(x, points_);
      double sigma = sigma_target_;
      for (const SampledBound& bound : bounds_) {
        const double h =
            bound.constraint.evaluate(points_, layout_, kappa_squared_, nullptr, nullptr);
        sigma = std::max(sigma, std::log(2.0 + h));
      }
      x[n - 1] = sigma + 0.1;
    }
    if (init_z) {  // only σ has a bound; its multiplier starts at zero
      for (Ipopt::Index k = 0; k < n; ++k) z_l[k] = z_u[k] = 0.0;
    }
    if (init_lambda) {
      if (!warm_start_) return false;
      for (Ipopt::Index j = 0; j < m; ++j) {
        const SampledBound& bound = bounds_[static_cast<size_t>(j)];
        lambda[j] =
            phase_ == Phase::kLength ? bound.length_multiplier : bound.feasibility_multiplier;
      }
    }
    return std::isfinite(x[n - 1]);
  }

  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) override {
    if (phase_ == Phase::kFeasibility) {
      obj_value = x[n - 1];
      return true;
    }
    layout_.scatter(x, points_);
    obj_value = length_.smoothedLength(points_, layout_, epsilon_, nullptr, nullptr);
    return std::isfinite(obj_value);  // false makes Ipopt back off the step
  }

  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad_f) override {
    if (phase_ == Phase::kFeasibility) {
      std::fill(grad_f, grad_f + n, 0.0);
      grad_f[n - 1] = 1.0;
      return true;
    }
    layout_.scatter(x, points_);
    const double value = length_.smoothedLength(points_, layout_, epsilon_, grad_f, nullptr);
    return std::isfinite(value) && allFinite(grad_f, n);
  }

  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m,
              Ipopt::Number* g) override {
    layout_.scatter(x, points_);
    for (Ipopt::Index j = 0; j < m; ++j) {
      const double h = bounds_[static_cast<size_t>(j)].constraint.evaluate(
          points_, layout_, kappa_squared_, nullptr, nullptr);
      g[j] = phase_ == Phase::kLength ? h : std::log(2.0 + h) - x[n - 1];
    }
    return allFinite(g, m);
  }

  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Index,
                  Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override {
    if (values == nullptr) {  // structure: dense, row by row
      Ipopt::Index entry = 0;
      for (Ipopt::Index j = 0; j < m; ++j) {
        for (Ipopt::Index k = 0; k < n; ++k) {
          iRow[entry] = j;
          jCol[entry] = k;
          ++entry;
        }
      }
      return true;
    }
    layout_.scatter(x, points_);
    const Ipopt::Index movable = layout_.size();
    for (Ipopt::Index j = 0; j < m; ++j) {
      Ipopt::Number* row = values + static_cast<size_t>(j) * static_cast<size_t>(n);
      const double h = bounds_[static_cast<size_t>(j)].constraint.evaluate(
          points_, layout_, kappa_squared_, row, nullptr);
      if (!std::isfinite(h)) return false;
      if (phase_ == Phase::kFeasibility) {  // ∇ log(2 + h) = ∇h / (2 + h); ∂/∂σ = −1
        for (Ipopt::Index k = 0; k < movable; ++k) row[k] /= 2.0 + h;
        row[n - 1] = -1.0;
      }
    }
    return allFinite(values, n * m);
  }

  bool eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number obj_factor, Ipopt::Index m,
              const Ipopt::Number* lambda, bool, Ipopt::Index, Ipopt::Index* iRow,
              Ipopt::Index* jCol, Ipopt::Number* values) override {
    const Ipopt::Index movable = layout_.size();
    if (values == nullptr) {  // structure: dense lower triangle of the movable block, row by row
      Ipopt::Index entry = 0;
      for (Ipopt::Index r = 0; r < movable; ++r) {
        for (Ipopt::Index c = 0; c <= r; ++c) {
          iRow[entry] = r;
          jCol[entry] = c;
          ++entry;
        }
      }
      return true;
    }
    layout_.scatter(x, points_);
    if (phase_ == Phase::kLength) {
      length_.smoothedLength(points_, layout_, epsilon_, nullptr, &hessian_);
      hessian_ *= obj_factor;
    } else {
      hessian_.setZero(movable, movable);  // σ is linear
    }
    for (Ipopt::Index j = 0; j < m; ++j) {
      if (lambda[j] == 0.0) continue;
      const double h = bounds_[static_cast<size_t>(j)].constraint.evaluate(
          points_, layout_, kappa_squared_, gradient_.data(), &constraint_hessian_);
      if (!std::isfinite(h)) return false;
      if (phase_ == Phase::kLength) {
        hessian_ += lambda[j] * constraint_hessian_;
      } else {
        // ∇² log(2 + h) = ∇²h / (2 + h) − ∇h ∇hᵀ / (2 + h)².
        const Eigen::Map<const Eigen::VectorXd> grad(gradient_.data(), movable);
        const double shifted = 2.0 + h;
        hessian_ += (lambda[j] / shifted) * constraint_hessian_ -
                    (lambda[j] / (shifted * shifted)) * (grad * grad.transpose());
      }
    }
    Ipopt::Index entry = 0;
    for (Ipopt::Index r = 0; r < movable; ++r) {
      for (Ipopt::Index c = 0; c <= r; ++c) values[entry++] = hessian_(r, c);
    }
    return allFinite(values, movable * (movable + 1) / 2);
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    iterations_ = iter;
    if (Clock::now() > deadline_) {
      deadline_passed_ = true;
      return false;  // Ipopt stops with User_Requested_Stop
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index m,
                         const Ipopt::Number*, const Ipopt::Number* lambda, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    if (x == nullptr) return;
    final_x_.assign(x, x + n);
    if (phase_ == Phase::kFeasibility) final_sigma_ = x[n - 1];
    if (lambda != nullptr) {
      for (Ipopt::Index j = 0; j < m; ++j) {
        SampledBound& bound = bounds_[static_cast<size_t>(j)];
        (phase_ == Phase::kLength ? bound.length_multiplier : bound.feasibility_multiplier) =
            lambda[j];
      }
    }
    finalized_ = true;
  }

 private:
  Ipopt::Index variables() const {
    return layout_.size() + (phase_ == Phase::kFeasibility ? 1 : 0);
  }

  static bool allFinite(const Ipopt::Number* values, Ipopt::Index count) {
    for (Ipopt::Index k = 0; k < count; ++k) {
      if (!std::isfinite(values[k])) return false;
    }
    return true;
  }

  double radius_;
  Phase phase_;
  const MovableCoordinates& layout_;
  const ArcLengthHessian& length_;
  std::vector<SampledBound>& bounds_;
  double epsilon_;
  double kappa_squared_;
  double sigma_target_;
  bool warm_start_;
  Clock::time_point deadline_;
  ControlPoints points_;
  Eigen::MatrixXd hessian_;
  Eigen::MatrixXd constraint_hessian_;
  std::vector<double> start_;
  std::vector<double> final_x_;
  std::vector<double> gradient_;
  double final_sigma_ = std::numeric_limits<double>::infinity();
  long iterations_ = 0;
  bool finalized_ = false;
  bool deadline_passed_ = false;
};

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
  kIterationLimit,     // max_iterations in one solve
  kRoundLimit,         // max_exchange_rounds
  kTimeLimit,          // max_time_s
  kStalled,            // no new parameter to add
  kRuleDisagrees,      // fixed-rule L and adaptive L disagree after re-adapting
  kIpoptNotConverged,  // other Ipopt stops
  kIpoptNumerical,     // Ipopt numerical failures, or a non-finite length
};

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
    // runner serializes this solver (ipoptMutex() also keeps it apart from exact-length).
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
        ParamSpec::real("max_time_s", 60.0, ParamRange::openClosed(0.0, 86400.0),
                        "wall-clock limit in seconds, over all rounds"),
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
    const auto deadline =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(
                           std::chrono::duration<double>(params.real("max_time_s")));
    const double kappa = params.real("kappa_max");  // in (0, 1e9]: resolveParams checked it
    const std::string& init = params.choice("init");
    auto bezier_or = startCurve(problem, init);
    if (!bezier_or) return Result::failure(SolveStatus::kInvalidInput, bezier_or.error());
    const BezierTemplate bezier = std::move(bezier_or).value();
    // Before an infeasibility claim the feasibility phase also runs from the other starts.
    std::vector<std::string> other_starts;
    for (std::string_view name : {kInitBending, kInitLinear, kInitStretch}) {
      if (name != init) other_starts.emplace_back(name);
    }
    int starts_tried = 1;
    double least_sampled_kappa = std::numeric_limits<double>::infinity();
    const int degree = bezier.degree();
    const MovableCoordinates layout(degree, bezier.dim(), bezier.movable);
    const double scale = fixedPointScale(bezier);
    const double kappa_squared = kappa * kappa;
    const double accepted = kappa * (1.0 + kBoundSlack);
    // log(2 + h) at κ = (1 − margin) K, h = κ²/K² − 1.
    const double sigma_target =
        std::log(1.0 + (1.0 - kFeasibilityMargin) * (1.0 - kFeasibilityMargin));
    auto curveAt = [&](const std::vector<double>& at) {
      ControlPoints p = bezier.points;
      layout.scatter(at.data(), p);
      return p;
    };

    std::vector<double> x = layout.gather(bezier.points);
    CurveExtremum peak = maxCurvature(BezierCurve(bezier.points));
    double smallest_peak = peak.value;
    std::vector<SampledBound> bounds;
    Outcome outcome = Outcome::kRoundLimit;
    double deciding_t = 0.0;     // kFixedPointsExceed: the parameter in question
    double sampled_kappa = 0.0;  // kSampledInfeasible: the least sampled max κ reached
    // Adds the bound at t; false when the fixed points alone violate it.
    auto addBound = [&](double t) {
      CurvatureBoundConstraint constraint(degree, t);
      if (constraint.isConstant(layout)) {
        // κ(t) does not depend on the movable points: a fixed fact of the family.
        if (curvatureAt(BezierCurve(curveAt(x)), t) > accepted) {
          deciding_t = t;
          return false;
        }
        return true;
      }
      bounds.push_back({std::move(constraint), 0.0, 0.0});
      return true;
    };
    const long samples = params.integer("constraint_samples");
    bool feasible_so_far = true;
    for (long j = 0; j <= samples + 1 && feasible_so_far; ++j) {
      feasible_so_far = addBound(static_cast<double>(j) / static_cast<double>(samples + 1));
    }
    if (!feasible_so_far) outcome = Outcome::kFixedPointsExceed;

    RoundRule round_rule = ruleFor(curveAt(x));
    const double epsilon = kSpeedFloorRelative * scale;
    Ipopt::ApplicationReturnStatus status = Ipopt::Solve_Succeeded;
    std::string status_text = "not run";
    long iterations = 0;
    int rounds = 0;
    int feasibility_rounds = 0;
    bool finalized = true;
    std::string round_summary;
    const long max_rounds = params.integer("max_exchange_rounds");
    const long max_iterations = params.integer("max_iterations");
    const double tolerance = params.real("tolerance");

    if (feasible_so_far && layout.size() == 0) {
      outcome = peak.value <= accepted ? Outcome::kMet : Outcome::kFixedPointsExceed;
      deciding_t = peak.t;
    }
    Phase phase = peak.value > kFarAbove * kappa ? Phase::kFeasibility : Phase::kLength;
    bool warm = false;  // warm start from the last solve of the same phase
    double radius = kInitialRadiusRelative * scale;
    double margin = 0.0;    // the length phase enforces κ ≤ K / (1 + margin) at the samples
    int length_rounds = 0;  // converged length rounds that ended above the bound
    while (feasible_so_far && layout.size() > 0) {
      if (rounds >= max_rounds) {
        outcome = Outcome::kRoundLimit;
        break;
      }
      if (Clock::now() > deadline) {
        outcome = Outcome::kTimeLimit;
        break;
      }
      const std::vector<double> round_start = x;
      const double round_start_peak = peak.value;
      Ipopt::SmartPtr<BoundedCurvatureNlp> nlp = new BoundedCurvatureNlp(
          phase, bezier.points, layout, *round_rule.length, epsilon,
          phase == Phase::kLength ? kappa_squared / ((1 + margin) * (1 + margin)) : kappa_squared,
          sigma_target, bounds, x, warm, deadline, radius);
      status = runIpopt(nlp, tolerance, max_iterations, warm);
      status_text = ipoptStatusName(status);
      ++rounds;
      if (phase == Phase::kFeasibility) ++feasibility_rounds;
      iterations += nlp->iterations();
      finalized = finalized && nlp->finalized();
      if (nlp->finalized()) x = nlp->finalX();
      ControlPoints current = curveAt(x);
      peak = maxCurvature(BezierCurve(current));
      smallest_peak = std::min(smallest_peak, peak.value);
      round_summary += std::string(round_summary.empty() ? "" : ", ") +
                       (phase == Phase::kLength ? "L:" : "F:") + status_text + ":" +
                       std::to_string(nlp->iterations()) + ":" + formatNumber(peak.value);

      if (nlp->deadlinePassed() || status == Ipopt::Maximum_CpuTime_Exceeded) {
        outcome = Outcome::kTimeLimit;
        break;
      }
      // Adds the parameters of the current curve's violations; false (outcome set) when the
      // exchange cannot go on.
      auto exchange = [&]() {
        std::vector<double> enforced;
        for (const SampledBound& bound : bounds) enforced.push_back(bound.constraint.t());
        const std::vector<double> added =
            parametersToAdd(BezierCurve(current), peak, accepted, enforced);
        if (added.empty()) {
          outcome = Outcome::kStalled;
          return false;
        }
        for (double t : added) {
          if (!addBound(t)) {
            outcome = Outcome::kFixedPointsExceed;
            return false;
          }
        }
        return true;
      };
      const bool converged =
          status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
      const bool far_above = peak.value > kFarAbove * kappa;
      const bool lost_feasibility =
          status == Ipopt::Infeasible_Problem_Detected || status == Ipopt::Restoration_Failed;
      if (phase == Phase::kLength && lost_feasibility && round_start_peak > accepted) {
        // Ipopt could not reach the sampled bounds from a curve above them: the feasibility
        // phase decides.
        phase = Phase::kFeasibility;
        warm = false;
        round_rule = ruleFor(current);
        continue;
      }
      if (phase == Phase::kLength && (!converged || far_above) &&
          round_start_peak <= kFarAbove * kappa) {
        // The length round failed or hid a sharp turn (near cusp) between the enforced
        // parameters: enforce them there and retry from the round's start in a smaller box.
        if (peak.value > accepted && !exchange() && outcome == Outcome::kFixedPointsExceed) break;
        x = round_start;
        current = curveAt(x);
        peak = maxCurvature(BezierCurve(current));
        radius *= kRadiusShrink;
        warm = false;
        round_rule = ruleFor(current);
        continue;
      }
      if (phase == Phase::kFeasibility && !converged &&
          status != Ipopt::Infeasible_Problem_Detected && std::isfinite(round_start_peak)) {
        // The feasibility round failed (iteration limit, numerical trouble): retry from its
        // start in a smaller box.
        x = round_start;
        current = curveAt(x);
        peak = maxCurvature(BezierCurve(current));
        radius *= kRadiusShrink;
        warm = false;
        round_rule = ruleFor(current);
        continue;
      }
      if (status == Ipopt::Maximum_Iterations_Exceeded) {
        outcome = Outcome::kIterationLimit;
        break;
      }
      if (status == Ipopt::Diverging_Iterates || status == Ipopt::Restoration_Failed ||
          status == Ipopt::Error_In_Step_Computation || status == Ipopt::Invalid_Number_Detected) {
        outcome = Outcome::kIpoptNumerical;
        break;
      }
      if (!converged) {
        outcome = Outcome::kIpoptNotConverged;
        break;
      }
      if (boxActive(x, round_start, radius)) {  // not a local solution yet: go on from here
        if (peak.value > accepted && !exchange()) break;
        radius *= kRadiusGrowth;
        if (phase == Phase::kFeasibility && peak.value <= accepted) {
          phase = Phase::kLength;
          warm = false;
        } else {
          warm = true;
        }
        round_rule = ruleFor(current);
        continue;
      }
      if (phase == Phase::kFeasibility) {
        const double sigma = nlp->finalSigma();
        sampled_kappa = kappa * std::sqrt(std::max(std::exp(sigma) - 1.0, 0.0));
        if (peak.value <= accepted) {  // the bound is met: shorten the curve from here
          phase = Phase::kLength;
          warm = false;
          round_rule = ruleFor(current);
          continue;
        }
        if (sampled_kappa > accepted && peak.value <= sampled_kappa * (1.0 + kTightRelaxation)) {
          // The least sampled max κ exceeds K and the true κmax is just above it: locally, no
          // curve of the family meets the bound. Try the other starts before saying so; a curve
          // seen earlier that met the bound contradicts the claim.
          least_sampled_kappa = std::min(least_sampled_kappa, sampled_kappa);
          if (smallest_peak <= accepted) {
            outcome = Outcome::kFeasibilityLost;
            break;
          }
          std::optional<std::vector<double>> next_start;
          while (!next_start && !other_starts.empty()) {
            if (auto other = startCurve(problem, other_starts.front())) {
              next_start = layout.gather(other->points);
            }
            other_starts.erase(other_starts.begin());
          }
          if (!next_start) {
            outcome = Outcome::kSampledInfeasible;
            break;
          }
          ++starts_tried;
          x = *next_start;
          current = curveAt(x);
          peak = maxCurvature(BezierCurve(current));
          smallest_peak = std::min(smallest_peak, peak.value);
          phase = peak.value > kFarAbove * kappa ? Phase::kFeasibility : Phase::kLength;
          radius = kInitialRadiusRelative * scale;
          warm = false;
          round_rule = ruleFor(current);
          continue;
        }
        // The sampled maximum misses the true one (a sharp turn between the enforced
        // parameters): enforce it, and retry from the round's start if that was better.
        if (!exchange()) break;
        if (peak.value > kFarAbove * std::max(kappa, sampled_kappa) &&
            round_start_peak < peak.value) {
          x = round_start;
          current = curveAt(x);
          peak = maxCurvature(BezierCurve(current));
          radius *= kRadiusShrink;
          warm = false;
        } else {
          warm = true;
        }
        round_rule = ruleFor(current);
        continue;
      }
      if (peak.value > accepted) {
        if (!exchange()) break;
        const double excess = peak.value / kappa - 1.0;
        if (phase == Phase::kLength && ++length_rounds >= kRoundsBeforeMargin &&
            excess <= kLargestMargin) {
          margin += excess;  // the exchange creeps: end it with a sampled bound below K
        }
        const Phase next = far_above ? Phase::kFeasibility : phase;
        warm = next == phase;
        phase = next;
        round_rule = ruleFor(current);
        continue;
      }
      // The bound is met: the length must be resolved by the rule Ipopt minimized on.
      RoundRule next = ruleFor(current);
      const double old_value =
          round_rule.length->smoothedLength(current, layout, 0.0, nullptr, nullptr);
      const double new_value = next.length->smoothedLength(current, layout, 0.0, nullptr, nullptr);
      const bool resolved = std::abs(old_value - new_value) <= kRuleAgreement * new_value;
      round_rule = std::move(next);
      warm = true;
      if (resolved) {
        outcome = Outcome::kMet;
        break;
      }
    }

    const ControlPoints final_points = curveAt(x);
    const double value =
        round_rule.length->smoothedLength(final_points, layout, 0.0, nullptr, nullptr);
    const double adaptive_value = arcLength(BezierCurve(final_points)).value;
    if (outcome == Outcome::kMet && !std::isfinite(value)) outcome = Outcome::kIpoptNumerical;
    if (outcome == Outcome::kMet &&
        std::abs(value - adaptive_value) > kRuleAgreement * adaptive_value) {
      outcome = Outcome::kRuleDisagrees;
    }

    Result result;
    result.diagnostics.set("init", init);
    result.diagnostics.set("kappa_bound", kappa);
    result.diagnostics.set("ipopt_status", status_text);
    result.summary.iterations = iterations;  // Ipopt iterations over all rounds
    result.diagnostics.set("exchange_rounds", static_cast<std::int64_t>(rounds));
    result.diagnostics.set("feasibility_rounds", static_cast<std::int64_t>(feasibility_rounds));
    result.diagnostics.set("constraint_count", static_cast<std::int64_t>(bounds.size()));
    result.summary.objective = value;  // the final length, fixed rule
    result.diagnostics.set("adaptive_objective", adaptive_value);
    result.diagnostics.set("final_kappa_max", peak.value);
    result.diagnostics.set("final_kappa_max_t", peak.t);
    result.diagnostics.set("smallest_kappa_max", smallest_peak);
    result.diagnostics.set("starts_tried", static_cast<std::int64_t>(starts_tried));
    result.diagnostics.set("bound_margin", margin);
    result.diagnostics.set("rule_nodes", static_cast<std::int64_t>(round_rule.rule->nodes.size()));
    result.diagnostics.set("round_summary", round_summary);
    result.path.dim = bezier.dim();
    result.path.segments.push_back(BezierSegment{BezierCurve(final_points)});
    // The answer when ok (below); otherwise the last iterate or the initial guess, kept.
    result.summary.path_kind = PathKind::kLastIterate;

    const std::string facts = " (K = " + perMetre(kappa) + ", κmax = " + perMetre(peak.value) +
                              ", L = " + formatNumber(value) + ", " + std::to_string(rounds) +
                              " rounds, " + std::to_string(bounds.size()) + " bounds, " +
                              std::to_string(iterations) + " iterations, last " + status_text + ")";
    const std::string holds_iterate =
        finalized ? "; the path holds the last iterate" : "; the path holds the initial guess";
    const std::string reached =
        "smallest κmax reached " + perMetre(smallest_peak) + ", K = " + perMetre(kappa);
    switch (outcome) {
      case Outcome::kMet:
        result.status = SolveStatus::kOk;
        result.summary.path_kind = PathKind::kAnswer;
        result.message =
            layout.size() == 0
                ? "no movable control point: the fixed curve meets the bound" + facts
                : std::string(status == Ipopt::Solved_To_Acceptable_Level
                                  ? "converged to Ipopt's acceptable level, not to 'tolerance'"
                                  : "converged") +
                      "; κmax ≤ K(1 + 1e-6) by the root-found maximum" +
                      (margin > 0.0 ? " (sampled bound tightened by " + formatNumber(margin) +
                                          " relative to end the exchange)"
                                    : std::string()) +
                      facts;
        break;
      case Outcome::kFixedPointsExceed:
        result.status = SolveStatus::kInfeasible;
        result.message =
            "no curve of the family meets the bound: the fixed control points alone "
            "give κ(" +
            formatNumber(deciding_t) +
            ") = " + perMetre(curvatureAt(BezierCurve(final_points), deciding_t)) + " > K; " +
            reached + holds_iterate;
        break;
      case Outcome::kSampledInfeasible:
        result.status = SolveStatus::kInfeasible;
        result.message = "no curve of the family found with κmax ≤ K: from each of " +
                         std::to_string(starts_tried) +
                         " starts the least largest κ at the enforced parameters is above K (at "
                         "least " +
                         perMetre(least_sampled_kappa) +
                         "; local minima: no nearby curve does better there); " + reached + facts +
                         holds_iterate;
        break;
      case Outcome::kFeasibilityLost:
        result.status = SolveStatus::kNotConverged;
        result.message = "the feasibility phase ended above K (sampled max κ " +
                         perMetre(sampled_kappa) + ") although a curve met the bound earlier; " +
                         reached + facts + holds_iterate;
        break;
      case Outcome::kIterationLimit:
        result.status = SolveStatus::kIterationLimit;
        result.message =
            "max_iterations reached in one Ipopt solve; " + reached + facts + holds_iterate;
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
      case Outcome::kIpoptNotConverged:
        result.status = SolveStatus::kNotConverged;
        result.message = "Ipopt stopped without convergence" + facts + holds_iterate;
        break;
      case Outcome::kIpoptNumerical:
        result.status = SolveStatus::kNumericalFailure;
        result.message = "Ipopt failed numerically" + facts + holds_iterate;
        break;
    }
    return result;
  }

 private:
  static Ipopt::ApplicationReturnStatus runIpopt(const Ipopt::SmartPtr<BoundedCurvatureNlp>& nlp,
                                                 double tolerance, long max_iterations,
                                                 bool warm_start) {
    const std::lock_guard<std::mutex> lock(ipoptMutex());  // MUMPS: one Ipopt solve at a time
    try {
      // Console output off (print_level 0, no banner): the CLI's stdout must stay pure JSON.
      Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(false);
      app->Options()->SetIntegerValue("print_level", 0);
      app->Options()->SetStringValue("sb", "yes");
      app->Options()->SetNumericValue("tol", tolerance);
      app->Options()->SetNumericValue("constr_viol_tol", kConstraintViolationTolerance);
      app->Options()->SetNumericValue("acceptable_constr_viol_tol", kConstraintViolationTolerance);
      app->Options()->SetIntegerValue("max_iter", static_cast<int>(max_iterations));
      app->Options()->SetStringValue("hessian_approximation", "exact");
      if (warm_start) {
        app->Options()->SetStringValue("warm_start_init_point", "yes");
        app->Options()->SetNumericValue("warm_start_bound_push", kWarmStartPush);
        app->Options()->SetNumericValue("warm_start_slack_bound_push", kWarmStartPush);
        app->Options()->SetNumericValue("warm_start_mult_bound_push", kWarmStartPush);
        app->Options()->SetNumericValue("mu_init", kWarmStartMu);
      }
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

std::unique_ptr<Solver> makeBoundedCurvatureSolver() {
  return std::make_unique<BoundedCurvatureSolver>();
}

}  // namespace smoothbench
