#include "baselines/bending_objective.hpp"

#include <algorithm>
#include <cmath>
#include <nlopt.hpp>

#include "solvers/curve_geometry.hpp"
#include "solvers/exact_functionals.hpp"

namespace smoothbench {

double BendingObjective::evaluate(const double* scaled_x, double* scaled_grad) {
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
    value += chain ? chainSegmentValue(segments[s], gradient) : segmentValue(segments[s], gradient);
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

double BendingObjective::segmentValue(const ControlPoints& points, ControlPoints* gradient) {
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

double BendingObjective::chainSegmentValue(const ControlPoints& points, ControlPoints* gradient) {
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

}  // namespace smoothbench
