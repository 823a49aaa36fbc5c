#include "baselines/smoothed_length_model.hpp"

#include <algorithm>
#include <utility>

#include "baselines/graded_rule.hpp"
#include "solvers/bezier.hpp"
#include "solvers/exact_functionals.hpp"

namespace smoothbench {
namespace {

// Each segment's rule: pieces bisected until each is integrated to kRuleTolerance · L_s
// (absolute), at most kMaxRulePieces pieces (a kink of |P'| where the speed reaches zero, and the
// fast, wild parts of high-degree minimizers need it).
constexpr double kRuleTolerance = 1e-15;
constexpr int kMaxRulePieces = 4000;

}  // namespace

SmoothedLengthModel::SegmentRule SmoothedLengthModel::ruleFor(const ControlPoints& points) {
  const BezierCurve velocity = BezierCurve(points).hodograph(1);
  auto speed = [&](double t) { return velocity.evaluate(t).norm(); };
  const double length = arcLengthFixed(points, endGradedGaussLegendreRule(), nullptr);
  SegmentRule segment_rule;
  segment_rule.rule = std::make_unique<QuadratureRule>(
      curveAdaptedGaussLegendreRule(speed, kRuleTolerance * length, kMaxRulePieces));
  segment_rule.length =
      std::make_unique<ArcLengthHessian>(static_cast<int>(points.rows()) - 1, *segment_rule.rule);
  return segment_rule;
}

SmoothedLengthModel::SmoothedLengthModel(const BezierVariables& variables)
    : variables_(&variables) {
  const int n = variables.size();
  const ChainParametrization* chain = variables.chainMap();
  if (chain == nullptr) {  // dense lower triangle, row by row
    for (int r = 0; r < n; ++r) {
      for (int c = 0; c <= r; ++c) {
        hessian_rows_.push_back(r);
        hessian_columns_.push_back(c);
      }
    }
  } else {
    const int dim = variables.dim();
    std::vector<int> lowest(static_cast<size_t>(chain->freePointCount()));
    for (int k = 0; k < chain->freePointCount(); ++k) lowest[static_cast<size_t>(k)] = k;
    for (int s = 0; s < chain->segmentCount(); ++s) {
      const int first = chain->firstFreePoint(s);
      for (int k = first; k < first + chain->freePointSpan(s); ++k)
        lowest[static_cast<size_t>(k)] = std::min(lowest[static_cast<size_t>(k)], first);
    }
    for (int r = 0; r < n; ++r) {
      const int first_column = lowest[static_cast<size_t>(r / dim)] * dim;
      row_offset_.push_back(static_cast<int>(hessian_rows_.size()));
      row_first_column_.push_back(first_column);
      for (int c = first_column; c <= r; ++c) {
        hessian_rows_.push_back(r);
        hessian_columns_.push_back(c);
      }
    }
    const int degree = variables.degree();
    all_points_ = std::make_unique<MovableCoordinates>(degree, dim, lowBits(degree + 1));
  }
  adaptRules(variables.start().data());
}

void SmoothedLengthModel::adaptRules(const double* x) {
  variables_->scatter(x, segments_);
  std::vector<SegmentRule> rules;
  rules.reserve(segments_.size());
  for (const ControlPoints& points : segments_) rules.push_back(ruleFor(points));
  rules_ = std::move(rules);
}

int SmoothedLengthModel::ruleNodes() const {
  int nodes = 0;
  for (const SegmentRule& segment_rule : rules_)
    nodes += static_cast<int>(segment_rule.rule->nodes.size());
  return nodes;
}

double SmoothedLengthModel::smoothedLength(const double* x, double epsilon, double* gradient,
                                           double* hessian) {
  variables_->scatter(x, segments_);
  const ChainParametrization* chain = variables_->chainMap();
  if (chain == nullptr) {
    const MovableCoordinates& layout = *variables_->movable();
    const double value = rules_.front().length->smoothedLength(
        segments_.front(), layout, epsilon, gradient, hessian ? &segment_hessian_ : nullptr);
    if (hessian) {
      const int n = layout.size();
      int entry = 0;
      for (int r = 0; r < n; ++r) {
        for (int c = 0; c <= r; ++c) hessian[entry++] = segment_hessian_(r, c);
      }
    }
    return value;
  }

  // A chain: every segment over all its control points, then the chain rule through C_s.
  const int dim = variables_->dim();
  if (gradient) std::fill(gradient, gradient + size(), 0.0);
  if (hessian) std::fill(hessian, hessian + hessianNonzeros(), 0.0);
  segment_gradient_.resize(static_cast<size_t>(all_points_->size()));
  double value = 0.0;
  for (int s = 0; s < chain->segmentCount(); ++s) {
    value += rules_[static_cast<size_t>(s)].length->smoothedLength(
        segments_[static_cast<size_t>(s)], *all_points_, epsilon,
        gradient ? segment_gradient_.data() : nullptr, hessian ? &segment_hessian_ : nullptr);
    const auto terms = chain->terms(s);
    if (gradient) {
      for (const ChainTerm& term : terms) {
        for (int c = 0; c < dim; ++c) {
          gradient[term.free_point * dim + c] +=
              term.coefficient * segment_gradient_[static_cast<size_t>(term.row * dim + c)];
        }
      }
    }
    if (!hessian) continue;
    for (const ChainTerm& a : terms) {
      for (const ChainTerm& b : terms) {
        if (b.free_point > a.free_point) continue;
        const double coefficient = a.coefficient * b.coefficient;
        for (int ca = 0; ca < dim; ++ca) {
          const int r = a.free_point * dim + ca;
          for (int cb = 0; cb < dim; ++cb) {
            const int column = b.free_point * dim + cb;
            if (column > r) continue;
            hessian[row_offset_[static_cast<size_t>(r)] + column -
                    row_first_column_[static_cast<size_t>(r)]] +=
                coefficient * segment_hessian_(a.row * dim + ca, b.row * dim + cb);
          }
        }
      }
    }
  }
  return value;
}

}  // namespace smoothbench
