#include "solvers/composite_conditioning.hpp"

namespace smoothbench {
namespace {

// Trivially destructible, so the per-thread copy costs no allocation and no exit-time work.
struct RememberedCondition {
  bool valid = false;
  int degree = 0;
  MovableMask movable = 0;
  CompositeWeights weights;
  double rcond = 0.0;
};

}  // namespace

double compositeReciprocalCondition(int degree, MovableMask movable,
                                    const CompositeWeights& weights) {
  thread_local RememberedCondition last;
  if (last.valid && last.degree == degree && last.movable == movable &&
      last.weights.w == weights.w) {
    return last.rcond;
  }
  const auto prepared = PreparedComposite::prepare(degree, movable, weights);
  last.valid = true;
  last.degree = degree;
  last.movable = movable;
  last.weights = weights;
  last.rcond = prepared ? prepared->rcond() : 0.0;
  return last.rcond;
}

}  // namespace smoothbench
