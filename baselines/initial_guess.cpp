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

}  // namespace smoothbench
