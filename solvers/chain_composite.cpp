#include "solvers/chain_composite.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "solvers/energy_matrices.hpp"
#include "solvers/parameters.hpp"

namespace smoothbench {
namespace {

/// Lowest degree of the sequential construction with waypoints: a middle segment fixes p0, p1, p2
/// and p_{n−2}, p_{n−1}, p_n, six distinct points.
constexpr int kMinSequentialDegree = 5;

// Q = Σ_k w_k Q_k over the orders that contribute (k ≤ n, w_k > 0), lowest k first: the same sums
// in the same order as the one-curve solve, so a one-segment chain reproduces it bit for bit.
EnergyMatrix weightedEnergyMatrix(int degree, const CompositeWeights& weights) {
  EnergyMatrix q = EnergyMatrix::Zero(degree + 1, degree + 1);
  std::array<const EnergyMatrix*, kMaxEnergyOrder> matrix{};
  std::array<double, kMaxEnergyOrder> weight{};
  int count = 0;
  for (int k = 1; k <= kMaxEnergyOrder && k <= degree; ++k) {
    const double w = weights.w[static_cast<size_t>(k - 1)];
    if (w > 0.0) {
      matrix[static_cast<size_t>(count)] = &energyMatrix(degree, k);
      weight[static_cast<size_t>(count)] = w;
      ++count;
    }
  }
  for (int j = 0; j <= degree; ++j) {
    for (int i = 0; i <= degree; ++i) {
      double sum = 0.0;
      for (int t = 0; t < count; ++t) {
        sum += weight[static_cast<size_t>(t)] * (*matrix[static_cast<size_t>(t)])(i, j);
      }
      q(i, j) = sum;
    }
  }
  return q;
}

template <class T>
Expected<T> chainFailure(ChainSolveInfo* info, ChainSolveInfo::Failure failure,
                         std::string message) {
  if (info) info->failure = failure;
  return Error{std::move(message)};
}

}  // namespace

ChainNormalEquations assembleChainNormalEquations(const ChainParametrization& chain,
                                                  const CompositeWeights& weights) {
  const int n = chain.degree();
  const int dim = chain.dim();
  const int m = chain.freePointCount();
  const EnergyMatrix q = weightedEnergyMatrix(n, weights);
  ChainNormalEquations equations{BandedMatrix(m, chain.bandwidth()), FreePoints::Zero(m, dim)};
  for (int s = 0; s < chain.segmentCount(); ++s) {
    const auto terms = chain.terms(s);
    const ControlPoints& constant = chain.constantPoints(s);
    for (const ChainTerm& a : terms) {
      for (const ChainTerm& b : terms) {
        if (a.free_point >= b.free_point) {
          equations.hessian.lower(a.free_point, b.free_point) +=
              (a.coefficient * b.coefficient) * q(a.row, b.row);
        }
      }
      for (int c = 0; c < dim; ++c) {
        double sum = 0.0;
        for (int k = 0; k <= n; ++k) sum += q(a.row, k) * constant(k, c);
        equations.rhs(a.free_point, c) -= a.coefficient * sum;
      }
    }
  }
  return equations;
}

Expected<FreePoints> solveChainJoint(const ChainParametrization& chain,
                                     const CompositeWeights& weights, ChainSolveInfo* info) {
  using Failure = ChainSolveInfo::Failure;
  if (info) *info = ChainSolveInfo{};
  if (auto valid = validateWeights(weights); !valid) {
    return chainFailure<FreePoints>(info, Failure::kInvalidInput, valid.error());
  }
  const int m = chain.freePointCount();
  if (info) info->free_points = m;
  if (m == 0) return FreePoints(0, chain.dim());

  ChainNormalEquations equations = assembleChainNormalEquations(chain, weights);
  const BandedCholesky cholesky =
      factorBandedCholesky(std::move(equations.hessian), kMinCholeskyPivotRatio);
  if (info) info->min_pivot_ratio = cholesky.min_pivot_ratio;
  if (!cholesky.ok) {
    const ChainLocation& at = chain.location(cholesky.failed_row);
    return chainFailure<FreePoints>(
        info, Failure::kSingular,
        "composite chain: singular system: the normal equations are numerically singular at "
        "free point " +
            std::to_string(cholesky.failed_row) + " (segment " + std::to_string(at.segment) +
            ", p" + std::to_string(at.row) + "; Cholesky pivot ratio " +
            formatNumber(cholesky.min_pivot_ratio) +
            ", must be >= " + formatNumber(kMinCholeskyPivotRatio) +
            "): the minimizer is not unique for these weights and fixed points");
  }
  solveBandedCholesky(cholesky, equations.rhs.data(), chain.dim());
  if (!equations.rhs.allFinite()) {  // only from coordinates near the overflow limit
    return chainFailure<FreePoints>(info, Failure::kNumericalFailure,
                                    "composite chain: the solution overflowed (non-finite free "
                                    "points); the problem's coordinates are too large");
  }
  return std::move(equations.rhs);
}

Expected<std::vector<ControlPoints>> solveChainSequential(const Problem& problem,
                                                          const CompositeWeights& weights,
                                                          ChainSolveInfo* info) {
  using Failure = ChainSolveInfo::Failure;
  using Segments = std::vector<ControlPoints>;
  if (info) *info = ChainSolveInfo{};
  if (auto valid = validateProblem(problem); !valid) {
    return chainFailure<Segments>(info, Failure::kInvalidInput, valid.error());
  }
  if (auto valid = validateWeights(weights); !valid) {
    return chainFailure<Segments>(info, Failure::kInvalidInput, valid.error());
  }
  const int n = problem.degree;
  const int segments = segmentCount(problem);

  if (segments == 1) {  // no waypoints: the one-curve solve
    auto bezier = bezierTemplate(problem);
    if (!bezier) return chainFailure<Segments>(info, Failure::kInvalidInput, bezier.error());
    CompositeSolveInfo one;
    if (auto solved = solveCompositeInPlace(bezier->points, bezier->movable, weights, &one);
        !solved) {
      const bool singular = one.failure == CompositeSolveInfo::Failure::kSingular;
      return chainFailure<Segments>(info, singular ? Failure::kSingular : Failure::kInvalidInput,
                                    solved.error());
    }
    if (info) {
      info->free_points = one.movable_count;
      info->min_pivot_ratio = one.min_pivot_ratio;
    }
    return Segments{std::move(bezier->points)};
  }

  if (n < kMinSequentialDegree || n > kMaxDegree) {
    return chainFailure<Segments>(
        info, Failure::kInvalidInput,
        (problem.source.empty() ? "problem '" + problem.name + "'" : problem.source) +
            ": field 'degree' = " + std::to_string(n) +
            ": joining = sequential with waypoints needs a degree in [5, " +
            std::to_string(kMaxDegree) +
            "] (a middle segment fixes p0, p1, p2 and p_{n-2}, p_{n-1}, p_n, six distinct points)");
  }

  const auto bit = [](int i) { return MovableMask{1} << i; };
  // Every middle segment (and with end_curvature_zero the first and last too) has the movable set
  // p3..p_{n−3}: when it repeats, one prepared operator serves them all; a set used once gets the
  // cold solve, which is cheaper than preparing.
  const MovableMask middle_movable =
      lowBits(n + 1) & ~(bit(0) | bit(1) | bit(2) | bit(n - 2) | bit(n - 1) | bit(n));
  const bool prepare_middle = segments - 2 + (problem.end_curvature_zero ? 2 : 0) >= 2;
  std::optional<PreparedComposite> middle;

  // Leg lengths and directions, each computed once: the tangents and speeds below are
  // waypointTangent and waypointSpeed (problem.hpp), which would compute every leg twice.
  const int dim = problem.dim;
  struct Leg {
    double length = 0.0;
    std::array<double, kMaxDim> unit{};
  };
  std::vector<Leg> legs(static_cast<size_t>(segments));
  for (int j = 0; j < segments; ++j) {
    const Point& a = junctionPosition(problem, j);
    const Point& b = junctionPosition(problem, j + 1);
    Leg& leg = legs[static_cast<size_t>(j)];
    for (int c = 0; c < dim; ++c) leg.unit[static_cast<size_t>(c)] = b[c] - a[c];
    double squared = 0.0;
    for (double v : leg.unit) squared += v * v;
    leg.length = std::sqrt(squared);
    for (double& v : leg.unit) v /= leg.length;
  }

  const EndControlPoints start = startControlPoints(problem);
  const EndControlPoints goal = goalControlPoints(problem);
  Segments result(static_cast<size_t>(segments));
  int movable_total = 0;
  double min_pivot_ratio = 1.0;
  for (int s = 0; s < segments; ++s) {
    ControlPoints& points = result[static_cast<size_t>(s)];
    points.setZero(n + 1, dim);
    MovableMask fixed = bit(0) | bit(1) | bit(n - 1) | bit(n);
    if (s == 0) {
      points.row(0) = start.p0.transpose();
      points.row(1) = start.p1.transpose();
      if (problem.end_curvature_zero) {
        points.row(2) = start.p2.transpose();
        fixed |= bit(2);
      }
    } else {  // eq. 11
      const ControlPoints& p = result[static_cast<size_t>(s - 1)];
      points.row(0) = p.row(n);
      points.row(1) = 2.0 * p.row(n) - p.row(n - 1);
      points.row(2) = 4.0 * p.row(n) - 4.0 * p.row(n - 1) + p.row(n - 2);
      fixed |= bit(2);
    }
    if (s == segments - 1) {
      points.row(n) = goal.p0.transpose();
      points.row(n - 1) = goal.p1.transpose();
      if (problem.end_curvature_zero) {
        points.row(n - 2) = goal.p2.transpose();
        fixed |= bit(n - 2);
      }
    } else {
      const Waypoint& waypoint = problem.waypoints[static_cast<size_t>(s)];
      const Leg& in = legs[static_cast<size_t>(s)];
      const Leg& out = legs[static_cast<size_t>(s) + 1];
      std::array<double, kMaxDim> u{};
      if (waypoint.heading) {
        const Point given =
            headingVector(waypoint.heading->yaw_deg, waypoint.heading->pitch_deg, dim);
        for (int c = 0; c < dim; ++c) u[static_cast<size_t>(c)] = given[c];
      } else {
        double squared = 0.0;
        for (size_t c = 0; c < kMaxDim; ++c) {
          u[c] = in.unit[c] + out.unit[c];
          squared += u[c] * u[c];
        }
        const double norm = std::sqrt(squared);
        if (!(norm >= kMinBisectorNorm)) {
          return chainFailure<Segments>(info, Failure::kInvalidInput,
                                        waypointTangent(problem, s).error());
        }
        for (double& v : u) v /= norm;
      }
      const double step = waypoint.speed.value_or(0.5 * (in.length + out.length)) / n;
      for (int c = 0; c < dim; ++c) {
        const double w = waypoint.position[c];
        const double before = w - step * u[static_cast<size_t>(c)];
        points(n, c) = w;
        points(n - 1, c) = before;
        points(n - 2, c) = 2.0 * before - w;
      }
      fixed |= bit(n - 2);
    }
    const MovableMask movable = lowBits(n + 1) & ~fixed;
    const auto segment_failure = [&](const std::string& message) {
      return chainFailure<Segments>(
          info, Failure::kSingular,
          "composite chain (sequential), segment " + std::to_string(s) + ": " + message);
    };
    if (movable == middle_movable && prepare_middle) {
      if (!middle) {
        auto made = PreparedComposite::prepare(n, movable, weights);
        if (!made) return segment_failure(made.error());
        middle = std::move(*made);
        min_pivot_ratio = std::min(min_pivot_ratio, middle->minPivotRatio());
      }
      middle->apply(points);
    } else {
      CompositeSolveInfo one;
      if (auto solved = solveCompositeInPlace(points, movable, weights, &one); !solved) {
        return segment_failure(solved.error());
      }
      min_pivot_ratio = std::min(min_pivot_ratio, one.min_pivot_ratio);
    }
    movable_total += std::popcount(movable);
  }
  if (info) {
    info->free_points = movable_total;
    info->min_pivot_ratio = min_pivot_ratio;
  }
  return result;
}

}  // namespace smoothbench
