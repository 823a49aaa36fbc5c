#include "baselines/initial_guess.hpp"

#include <string>

namespace smoothbench {
namespace {

Status applyLinearGuess(BezierTemplate& bezier) {
  const int n = bezier.degree();
  if (bezier.movable == 0) return okStatus();
  if ((bezier.movable & lowBits(n + 1)) == lowBits(n + 1)) {
    return Error{"init = linear: every control point is movable; at least one must be fixed"};
  }
  ControlPoints guess = bezier.points;
  for (int i = 0; i <= n; ++i) {
    if (!bezier.isMovable(i)) continue;
    int before = i - 1;
    while (before >= 0 && bezier.isMovable(before)) --before;
    int after = i + 1;
    while (after <= n && bezier.isMovable(after)) ++after;
    if (before < 0) {
      guess.row(i) = bezier.points.row(after);
    } else if (after > n) {
      guess.row(i) = bezier.points.row(before);
    } else {
      const double s = static_cast<double>(i - before) / static_cast<double>(after - before);
      guess.row(i) = (1.0 - s) * bezier.points.row(before) + s * bezier.points.row(after);
    }
  }
  bezier.points = guess;
  return okStatus();
}

}  // namespace

Status applyInitialGuess(BezierTemplate& bezier, InitialGuess policy,
                         const CompositeWeights& composite_weights) {
  if (policy == InitialGuess::kLinear) return applyLinearGuess(bezier);
  if (bezier.movable == 0) return okStatus();
  ControlPoints points = bezier.points;
  if (auto status = solveCompositeInPlace(points, bezier.movable, composite_weights); !status) {
    return Error{"init = composite: " + status.error()};
  }
  bezier.points = points;
  return okStatus();
}

ParamSpec initParamSpec(std::string_view composite_meaning) {
  return ParamSpec::choice(
      "init", {std::string(kInitLinear), std::string(kInitComposite)}, std::string(kInitLinear),
      "start: linear (movable points evenly spaced between fixed neighbours) or composite (the " +
          std::string(composite_meaning) + " composite minimizer)");
}

Expected<BezierTemplate> startingTemplate(const Problem& problem, std::string_view init,
                                          const CompositeWeights& composite_weights) {
  auto bezier = bezierTemplate(problem);
  if (!bezier) return bezier;
  const InitialGuess policy =
      init == kInitComposite ? InitialGuess::kComposite : InitialGuess::kLinear;
  if (auto status = applyInitialGuess(*bezier, policy, composite_weights); !status) {
    return Error{status.error()};
  }
  return bezier;
}

}  // namespace smoothbench
