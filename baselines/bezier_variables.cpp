#include "baselines/bezier_variables.hpp"

#include <algorithm>
#include <string>
#include <utility>

#include "baselines/initial_guess.hpp"
#include "solvers/chain_composite.hpp"

namespace smoothbench {
namespace {

// The largest distance between two fixed control points (rows no free point reads) of one
// segment, over the segments: fixedPointScale of each segment's own fixed points. Not the extent
// of the whole chain: a control point moves within its segment, and a chain of many legs would
// otherwise make every gradient look large and every step small.
double chainFixedPointScale(const ChainParametrization& chain) {
  std::vector<bool> read(static_cast<size_t>(chain.degree() + 1));
  double scale = 0.0;
  for (int s = 0; s < chain.segmentCount(); ++s) {
    std::fill(read.begin(), read.end(), false);
    for (const ChainTerm& term : chain.terms(s)) read[static_cast<size_t>(term.row)] = true;
    const ControlPoints& points = chain.constantPoints(s);
    for (int i = 0; i <= chain.degree(); ++i) {
      if (read[static_cast<size_t>(i)]) continue;
      for (int j = i + 1; j <= chain.degree(); ++j) {
        if (!read[static_cast<size_t>(j)])
          scale = std::max(scale, (points.row(i) - points.row(j)).norm());
      }
    }
  }
  return scale > 0.0 ? scale : 1.0;
}

}  // namespace

BezierVariables BezierVariables::curve(BezierTemplate bezier) {
  BezierVariables variables;
  variables.degree_ = bezier.degree();
  variables.dim_ = bezier.dim();
  variables.scale_ = fixedPointScale(bezier);
  variables.movable_.emplace(bezier.degree(), bezier.dim(), bezier.movable);
  variables.start_ = variables.movable_->gather(bezier.points);
  variables.template_points_ = std::move(bezier.points);
  return variables;
}

BezierVariables BezierVariables::chain(ChainParametrization chain, const FreePoints& start) {
  BezierVariables variables;
  variables.degree_ = chain.degree();
  variables.dim_ = chain.dim();
  variables.scale_ = chainFixedPointScale(chain);
  variables.start_.assign(start.data(), start.data() + start.size());  // row-major: point by point
  variables.chain_.emplace(std::move(chain));
  return variables;
}

int BezierVariables::size() const {
  return chain_ ? chain_->freePointCount() * dim_ : movable_->size();
}

std::vector<ControlPoints> BezierVariables::segmentsAt(const double* x) const {
  std::vector<ControlPoints> segments;
  scatter(x, segments);
  return segments;
}

void BezierVariables::scatter(const double* x, std::vector<ControlPoints>& segments) const {
  if (chain_) {
    const FreePoints z = Eigen::Map<const FreePoints>(x, chain_->freePointCount(), dim_);
    chain_->apply(z, segments);
    return;
  }
  if (segments.size() != 1) segments.assign(1, template_points_);
  movable_->scatter(x, segments.front());
}

void BezierVariables::gatherGradient(const std::vector<ControlPoints>& gradients,
                                     double* out) const {
  if (!chain_) {
    movable_->gatherGradient(gradients.front(), out);
    return;
  }
  const FreePoints g = chain_->applyTranspose(gradients);
  std::copy(g.data(), g.data() + g.size(), out);
}

Expected<BezierVariables> startingVariables(const Problem& problem, std::string_view init,
                                            const CompositeWeights& composite_weights) {
  if (problem.waypoints.empty()) {
    auto bezier = startingTemplate(problem, init, composite_weights);
    if (!bezier) return Error{bezier.error()};
    return BezierVariables::curve(std::move(bezier).value());
  }
  auto chain = ChainParametrization::build(problem);
  if (!chain) return Error{chain.error()};
  if (init != kInitComposite) {
    const FreePoints start = chain->startingPoint();
    return BezierVariables::chain(std::move(chain).value(), start);
  }
  auto start = solveChainJoint(*chain, composite_weights, nullptr);
  if (!start) return Error{"init = composite: " + start.error()};
  return BezierVariables::chain(std::move(chain).value(), *start);
}

}  // namespace smoothbench
