// A C2 chain of Bézier curves through waypoints, as one affine map of unconstrained unknowns.
//
// A problem with W waypoints is a path of S = W + 1 segments, each a Bézier curve of the problem's
// degree n with its own parameter t ∈ [0, 1]. At every waypoint the incoming segment P and the
// outgoing segment Q are C2 in their own parameters, P^(k)(1) = Q^(k)(0) for k = 0, 1, 2, which
// for equal degrees is eq. 11 of Cao et al. 2025:
//   q0 = p_n,  q1 = 2 p_n − p_{n−1},  q2 = 4 p_n − 4 p_{n−1} + p_{n−2}.
// Substituting these, every control point of every segment is an affine function of the free
// points z (rows of an m × dim matrix, one free control point per row):
//   X_s = C_s z + B_s   (segment s: (n+1) × dim control points, C_s sparse, B_s constant),
// and any z gives a chain that is C2 at every join and meets every fixed condition:
//  - start: p0 = start.position, p1 = p0 + (v_s/n) u_s, with end_curvature_zero p2 = 2p1 − p0
//    (as for one curve, problem.hpp's bezierTemplate); mirrored at the goal;
//  - waypoint w ending segment s: p_n = w; with a heading u (and speed v, default waypointSpeed)
//    p_{n−1} = w − (v/n) u is fixed; without one p_{n−1} is free. p_{n−2} is free unless the
//    waypoint asks for zero curvature (Waypoint::zero_curvature): then p_{n−2} = 2 p_{n−1} − w;
//  - the next segment's q0, q1, q2 follow by eq. 11 and are not unknowns.
// The free points, in order: segment 0's, then segment 1's, ..., each segment's by index. C_s reads
// only its own free points and the last one or two of segment s−1 (p_{n−2}, p_{n−1}), so every
// segment reads one contiguous range of z and the normal equations are banded: applying the map
// and assembling a quadratic energy cost O(S).
//
// Requirements: degree ≥ 5 with waypoints (so that q0, q1, q2 of a segment and its last three
// points p_{n−2}, p_{n−1}, p_n are six different control points; at degree 4 q2 = p_{n−2} would
// chain every segment to all earlier ones). Without waypoints the chain is the one curve of
// bezierTemplate (poses or explicit control_points), one segment whose free points are the
// template's movable ones.
//
// Reuse: the composite joint solve (chain_composite.hpp) minimizes Σ_s E(X_s) over z; an exact
// functional can be minimized over the same z with apply() and, for gradients, applyTranspose()
// (dF/dz = Σ_s C_sᵀ dF/dX_s); terms() gives the sparse structure of C_s for Hessians.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "solvers/expected.hpp"
#include "solvers/path.hpp"
#include "solvers/problem.hpp"
#include "solvers/types.hpp"

namespace smoothbench {

/// The free points z: row k is free point k, columns are x, y(, z) in metres.
using FreePoints = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// One nonzero of C_s: control point `row` of the segment gets coefficient · z.row(free_point).
struct ChainTerm {
  int row = 0;
  int free_point = 0;
  double coefficient = 0.0;
};

/// Where a free point sits: control point `row` of segment `segment`.
struct ChainLocation {
  int segment = 0;
  int row = 0;
};

class ChainParametrization {
 public:
  /// Builds the map of `problem` (validated first with validateProblem). Fails with the field and
  /// rule for an invalid problem, a degree below 5 with waypoints, or a one-curve template error.
  static Expected<ChainParametrization> build(const Problem& problem);

  int segmentCount() const { return static_cast<int>(constants_.size()); }
  int degree() const { return degree_; }
  int dim() const { return dim_; }
  /// Number of free points m (rows of z); the unknowns are m · dim scalars.
  int freePointCount() const { return static_cast<int>(locations_.size()); }
  /// Where free point k sits (its own segment and row; segment + 1 also reads the last two).
  const ChainLocation& location(int free_point) const {
    return locations_[static_cast<size_t>(free_point)];
  }

  /// The nonzeros of C_s, and B_s (the control points with every free point at zero).
  std::span<const ChainTerm> terms(int segment) const;
  const ControlPoints& constantPoints(int segment) const {
    return constants_[static_cast<size_t>(segment)];
  }
  /// Segment s reads the free points [firstFreePoint(s), firstFreePoint(s) + freePointSpan(s)).
  int firstFreePoint(int segment) const { return first_read_[static_cast<size_t>(segment)]; }
  int freePointSpan(int segment) const { return read_count_[static_cast<size_t>(segment)]; }
  /// Half-bandwidth of Σ_s C_sᵀ Q C_s: max over segments of freePointSpan − 1 (0 if none).
  int bandwidth() const { return bandwidth_; }

  /// X_s = C_s z + B_s for every segment; z must be freePointCount() × dim().
  std::vector<ControlPoints> apply(const FreePoints& z) const;
  /// The same, into `segments` (resized to segmentCount()).
  void apply(const FreePoints& z, std::vector<ControlPoints>& segments) const;
  /// Σ_s C_sᵀ G_s for per-segment gradients G_s ((n+1) × dim each): the gradient with respect
  /// to z of a function of the control points.
  FreePoints applyTranspose(const std::vector<ControlPoints>& gradients) const;

  /// A start for iterative solvers that does not favour any energy: each free point p_i of
  /// segment s on the chord between the segment's end positions, at i/n.
  FreePoints startingPoint() const;

 private:
  int degree_ = 0;
  int dim_ = 2;
  int bandwidth_ = 0;
  std::vector<ChainTerm> terms_;
  std::vector<int> term_begin_;  // segment s: terms_[term_begin_[s], term_begin_[s+1])
  std::vector<ControlPoints> constants_;
  std::vector<int> first_read_;
  std::vector<int> read_count_;
  std::vector<ChainLocation> locations_;
  std::vector<Point> segment_start_;  // junction positions, for startingPoint()
  std::vector<Point> segment_end_;
};

/// One BezierSegment per entry.
Path chainPath(const std::vector<ControlPoints>& segments);

}  // namespace smoothbench
