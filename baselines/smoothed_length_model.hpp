// What exact-length's Ipopt stages minimize: the smoothed arc length L_ε = Σ_s ∫0^1 √(|X_s'|² + ε²)
// dt of the path's Bézier segments as a function of the variables x (bezier_variables.hpp), with
// its exact gradient and Hessian (arc_length_hessian.hpp), each segment on its own fixed rule
// adapted to its speed (curveAdaptedGaussLegendreRule: pieces bisected until each is integrated
// to kRuleTolerance · L_s).
//
// Hessian layout (the lower triangle, as Ipopt takes it):
//  - one curve: dense, row by row (ArcLengthHessian over the movable coordinates);
//  - a chain: banded, H = Σ_s C_sᵀ H_s C_s with H_s the Hessian over all control points of
//    segment s; row r (free point k = r / dim) holds the columns from the first free point of any
//    segment that reads k, up to r. Its size is linear in the number of segments.
#pragma once

#include <memory>
#include <vector>

#include "baselines/arc_length_hessian.hpp"
#include "baselines/bezier_variables.hpp"
#include "solvers/quadrature.hpp"
#include "solvers/types.hpp"

namespace smoothbench {

class SmoothedLengthModel {
 public:
  /// Rules adapted to the segments at variables.start(). `variables` must outlive the model.
  explicit SmoothedLengthModel(const BezierVariables& variables);

  int size() const { return variables_->size(); }
  /// Nonzeros of the Hessian's lower triangle, and their rows and columns in the order
  /// smoothedLength writes the values.
  int hessianNonzeros() const { return static_cast<int>(hessian_rows_.size()); }
  const std::vector<int>& hessianRows() const { return hessian_rows_; }
  const std::vector<int>& hessianColumns() const { return hessian_columns_; }

  /// Rebuilds every segment's rule for the path at x.
  void adaptRules(const double* x);
  /// Nodes of all the segments' rules.
  int ruleNodes() const;

  /// L_ε at x (metres; ε = 0 gives L on the rules); when non-null, `gradient` receives ∂L_ε/∂x
  /// (size() values) and `hessian` the lower-triangle values (hessianNonzeros()).
  double smoothedLength(const double* x, double epsilon, double* gradient, double* hessian);

 private:
  // A rule with its cached basis derivatives (ArcLengthHessian keeps a pointer to the rule).
  struct SegmentRule {
    std::unique_ptr<QuadratureRule> rule;
    std::unique_ptr<ArcLengthHessian> length;
  };
  static SegmentRule ruleFor(const ControlPoints& points);

  const BezierVariables* variables_;
  std::vector<SegmentRule> rules_;  // one per segment
  std::vector<int> hessian_rows_;
  std::vector<int> hessian_columns_;
  // A chain: all control points of a segment as "movable" coordinates, and per scalar row the
  // index of its first entry and its first column.
  std::unique_ptr<MovableCoordinates> all_points_;
  std::vector<int> row_offset_;
  std::vector<int> row_first_column_;
  // Working storage.
  std::vector<ControlPoints> segments_;
  std::vector<double> segment_gradient_;
  Eigen::MatrixXd segment_hessian_;
};

}  // namespace smoothbench
