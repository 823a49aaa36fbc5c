#include "solvers/bezier_chain.hpp"

#include <algorithm>
#include <array>
#include <string>
#include <utility>

namespace smoothbench {
namespace {

/// Lowest degree of a chain with waypoints (see the header).
constexpr int kMinChainDegree = 5;

// One control point as an affine expression: constant + Σ coefficient · z.row(free_point). A
// derived point (q1, q2) combines at most the previous segment's p_{n−1} and p_{n−2}.
// Plain arrays, not Eigen vectors: building a chain of 1000 segments makes ~10⁴ of these, and a
// copy of a dynamic-size Eigen vector is a memmove call.
struct RowExpression {
  std::array<double, kMaxDim> constant{};
  int count = 0;
  std::array<int, 3> free_point{};
  std::array<double, 3> coefficient{};

  static RowExpression fixed(const Point& p) {
    RowExpression e;
    for (Eigen::Index c = 0; c < p.size(); ++c) e.constant[static_cast<size_t>(c)] = p[c];
    return e;
  }
  static RowExpression free(int index) {
    RowExpression e;
    e.count = 1;
    e.free_point[0] = index;
    e.coefficient[0] = 1.0;
    return e;
  }
  void add(double scale, const RowExpression& other) {
    for (size_t c = 0; c < kMaxDim; ++c) constant[c] += scale * other.constant[c];
    for (int t = 0; t < other.count; ++t) {
      int slot = 0;
      while (slot < count && free_point[slot] != other.free_point[t]) ++slot;
      if (slot == count) {
        free_point[count] = other.free_point[t];
        coefficient[count] = 0.0;
        ++count;
      }
      coefficient[slot] += scale * other.coefficient[t];
    }
  }
};

std::string where(const Problem& problem) {
  return problem.source.empty() ? std::string("problem '" + problem.name + "'") : problem.source;
}

}  // namespace

Expected<ChainParametrization> ChainParametrization::build(const Problem& problem) {
  if (auto valid = validateProblem(problem); !valid) return Error{valid.error()};
  const int n = problem.degree;
  const int dim = problem.dim;
  const int segments = smoothbench::segmentCount(problem);

  ChainParametrization chain;
  chain.degree_ = n;
  chain.dim_ = dim;
  chain.constants_.reserve(static_cast<size_t>(segments));
  chain.term_begin_.reserve(static_cast<size_t>(segments) + 1);
  chain.first_read_.reserve(static_cast<size_t>(segments));
  chain.read_count_.reserve(static_cast<size_t>(segments));
  chain.terms_.reserve(static_cast<size_t>(segments) * static_cast<size_t>(n + 3));
  chain.locations_.reserve(static_cast<size_t>(segments) * static_cast<size_t>(n));
  chain.segment_start_.reserve(static_cast<size_t>(segments));
  chain.segment_end_.reserve(static_cast<size_t>(segments));
  for (int s = 0; s < segments; ++s) {
    chain.segment_start_.push_back(junctionPosition(problem, s));
    chain.segment_end_.push_back(junctionPosition(problem, s + 1));
  }

  std::vector<RowExpression> rows(static_cast<size_t>(n + 1));
  std::vector<RowExpression> previous(static_cast<size_t>(n + 1));
  const auto add_segment = [&]() {
    chain.term_begin_.push_back(static_cast<int>(chain.terms_.size()));
    ControlPoints& constant = chain.constants_.emplace_back(n + 1, dim);
    int first = 0;
    int last = -1;
    for (int i = 0; i <= n; ++i) {
      const RowExpression& e = rows[static_cast<size_t>(i)];
      for (int c = 0; c < dim; ++c) constant(i, c) = e.constant[static_cast<size_t>(c)];
      for (int t = 0; t < e.count; ++t) {
        chain.terms_.push_back(ChainTerm{i, e.free_point[t], e.coefficient[t]});
        if (last < first) first = last = e.free_point[t];
        first = std::min(first, e.free_point[t]);
        last = std::max(last, e.free_point[t]);
      }
    }
    chain.first_read_.push_back(last >= first ? first : 0);
    chain.read_count_.push_back(last >= first ? last - first + 1 : 0);
    chain.bandwidth_ = std::max(chain.bandwidth_, chain.read_count_.back() - 1);
  };
  const auto new_free = [&](int s, int i) {
    const int index = static_cast<int>(chain.locations_.size());
    chain.locations_.push_back(ChainLocation{s, i});
    return RowExpression::free(index);
  };

  if (segments == 1) {
    auto bezier = bezierTemplate(problem);
    if (!bezier) return Error{bezier.error()};
    for (int i = 0; i <= n; ++i) {
      const Point p = bezier->points.row(i).transpose();
      rows[static_cast<size_t>(i)] =
          bezier->isMovable(i) ? new_free(0, i) : RowExpression::fixed(p);
    }
    add_segment();
    chain.term_begin_.push_back(static_cast<int>(chain.terms_.size()));
    return chain;
  }

  if (n < kMinChainDegree) {
    return Error{where(problem) + ": field 'degree' = " + std::to_string(n) + " with " +
                 std::to_string(problem.waypoints.size()) +
                 " waypoint(s): must be >= 5 (at each join q0, q1, q2 of the next segment follow "
                 "from p_{n-2}, p_{n-1}, p_n of the previous one, six distinct control points)"};
  }
  enum class Kind { kFree, kFixed, kDerived };
  std::vector<Kind> kind(static_cast<size_t>(n + 1));
  for (int s = 0; s < segments; ++s) {
    std::fill(kind.begin(), kind.end(), Kind::kFree);
    const auto fix = [&](int i, const Point& p) {
      kind[static_cast<size_t>(i)] = Kind::kFixed;
      rows[static_cast<size_t>(i)] = RowExpression::fixed(p);
    };
    if (s == 0) {
      const EndControlPoints start = startControlPoints(problem);
      fix(0, start.p0);
      fix(1, start.p1);
      if (problem.end_curvature_zero) fix(2, start.p2);
    } else {  // eq. 11 from the previous segment's last three points
      const RowExpression& pn = previous[static_cast<size_t>(n)];
      const RowExpression& pn1 = previous[static_cast<size_t>(n - 1)];
      const RowExpression& pn2 = previous[static_cast<size_t>(n - 2)];
      RowExpression q0;
      q0.add(1.0, pn);
      RowExpression q1;
      q1.add(2.0, pn);
      q1.add(-1.0, pn1);
      RowExpression q2;
      q2.add(4.0, pn);
      q2.add(-4.0, pn1);
      q2.add(1.0, pn2);
      rows[0] = q0;
      rows[1] = q1;
      rows[2] = q2;
      kind[0] = kind[1] = kind[2] = Kind::kDerived;
    }
    if (s == segments - 1) {
      const EndControlPoints goal = goalControlPoints(problem);
      fix(n, goal.p0);
      fix(n - 1, goal.p1);
      if (problem.end_curvature_zero) fix(n - 2, goal.p2);
    } else {
      const Waypoint& waypoint = problem.waypoints[static_cast<size_t>(s)];
      fix(n, waypoint.position);
      if (waypoint.heading) {
        const Point u = headingVector(waypoint.heading->yaw_deg, waypoint.heading->pitch_deg, dim);
        const Point before = waypoint.position - (waypointSpeed(problem, s) / n) * u;
        fix(n - 1, before);
        if (waypoint.zero_curvature) fix(n - 2, 2.0 * before - waypoint.position);
      }
    }
    for (int i = 0; i <= n; ++i) {
      if (kind[static_cast<size_t>(i)] == Kind::kFree)
        rows[static_cast<size_t>(i)] = new_free(s, i);
    }
    add_segment();
    previous.swap(rows);
  }
  chain.term_begin_.push_back(static_cast<int>(chain.terms_.size()));
  return chain;
}

std::span<const ChainTerm> ChainParametrization::terms(int segment) const {
  const auto begin = static_cast<size_t>(term_begin_[static_cast<size_t>(segment)]);
  const auto end = static_cast<size_t>(term_begin_[static_cast<size_t>(segment) + 1]);
  return std::span<const ChainTerm>(terms_.data() + begin, end - begin);
}

std::vector<ControlPoints> ChainParametrization::apply(const FreePoints& z) const {
  std::vector<ControlPoints> segments;
  apply(z, segments);
  return segments;
}

void ChainParametrization::apply(const FreePoints& z, std::vector<ControlPoints>& segments) const {
  segments.resize(constants_.size());
  for (int s = 0; s < segmentCount(); ++s) {
    ControlPoints& points = segments[static_cast<size_t>(s)];
    points = constants_[static_cast<size_t>(s)];
    for (const ChainTerm& term : terms(s)) {
      for (int c = 0; c < dim_; ++c)
        points(term.row, c) += term.coefficient * z(term.free_point, c);
    }
  }
}

FreePoints ChainParametrization::applyTranspose(const std::vector<ControlPoints>& gradients) const {
  FreePoints result = FreePoints::Zero(freePointCount(), dim_);
  for (int s = 0; s < segmentCount(); ++s) {
    const ControlPoints& g = gradients[static_cast<size_t>(s)];
    for (const ChainTerm& term : terms(s)) {
      for (int c = 0; c < dim_; ++c)
        result(term.free_point, c) += term.coefficient * g(term.row, c);
    }
  }
  return result;
}

FreePoints ChainParametrization::startingPoint() const {
  FreePoints z(freePointCount(), dim_);
  for (int k = 0; k < freePointCount(); ++k) {
    const ChainLocation& at = locations_[static_cast<size_t>(k)];
    const double s = static_cast<double>(at.row) / degree_;
    const Point p = (1.0 - s) * segment_start_[static_cast<size_t>(at.segment)] +
                    s * segment_end_[static_cast<size_t>(at.segment)];
    z.row(k) = p.transpose();
  }
  return z;
}

Path chainPath(const std::vector<ControlPoints>& segments) {
  Path path;
  path.dim = segments.empty() ? 2 : static_cast<int>(segments.front().cols());
  path.segments.reserve(segments.size());
  for (const ControlPoints& points : segments)
    path.segments.push_back(BezierSegment{BezierCurve(points)});
  return path;
}

}  // namespace smoothbench
