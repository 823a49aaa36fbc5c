// The "cubic-spline" solver: what many users would pick instead of an optimized Bézier chain, the
// textbook C2 interpolating cubic spline through start, waypoints and goal
// (baselines/cubic_spline.hpp), chord-length parametrized, clamped to the poses' end tangents:
// S'(u_0) = (v_s / h_0) u_s and S'(u_m) = (v_f / h_{m−1}) u_f, so that the first segment has
// P'(0) = v_s u_s in its own parameter, as every pose's speed means (data/README.md). Waypoint
// headings are not part of the textbook spline: a waypoint with a fixed heading is unsupported.
// The scenario's degree does not apply (the segments are cubic); obstacles are ignored (the
// harness's clearance shows a collision).
//
// Summary: direct (one tridiagonal solve); objective empty (nothing is minimized explicitly; the
// spline is the minimizer of ∫|S''|² du among C2 interpolants, but that is not reported).
#include "baselines/cubic_spline.hpp"

#include <memory>
#include <string>
#include <string_view>
#include <utility>

#include "baselines/builtin_solvers.hpp"
#include "solvers/solver.hpp"

namespace smoothbench {

Path clampedCubicSpline(const std::vector<Point>& points, const Point& start_derivative,
                        const Point& end_derivative) {
  const int m = static_cast<int>(points.size()) - 1;
  const int dim = static_cast<int>(points.front().size());
  std::vector<double> h(static_cast<std::size_t>(m));
  for (int i = 0; i < m; ++i) h[i] = (points[i + 1] - points[i]).norm();
  std::vector<Point> slope(static_cast<std::size_t>(m + 1), Point::Zero(dim));  // m_i
  slope[0] = start_derivative;
  slope[m] = end_derivative;
  if (m >= 2) {
    // Unknowns m_1 … m_{m−1}: row r = i − 1 has sub-diagonal h_i, diagonal 2(h_{i−1} + h_i),
    // super-diagonal h_{i−1}; the known end slopes move to the right-hand side.
    const int n = m - 1;
    std::vector<double> sub(n), diag(n), super(n);
    std::vector<Point> rhs(n);
    for (int r = 0; r < n; ++r) {
      const int i = r + 1;
      sub[r] = h[i];
      diag[r] = 2.0 * (h[i - 1] + h[i]);
      super[r] = h[i - 1];
      const Point delta_before = (points[i] - points[i - 1]) / h[i - 1];
      const Point delta_after = (points[i + 1] - points[i]) / h[i];
      rhs[r] = 3.0 * (h[i] * delta_before + h[i - 1] * delta_after);
    }
    rhs[0] -= sub[0] * slope[0];
    rhs[n - 1] -= super[n - 1] * slope[m];
    // Thomas algorithm: forward elimination, back substitution.
    for (int r = 1; r < n; ++r) {
      const double factor = sub[r] / diag[r - 1];
      diag[r] -= factor * super[r - 1];
      rhs[r] -= factor * rhs[r - 1];
    }
    slope[n] = rhs[n - 1] / diag[n - 1];
    for (int r = n - 2; r >= 0; --r) slope[r + 1] = (rhs[r] - super[r] * slope[r + 2]) / diag[r];
  }
  Path path;
  path.dim = dim;
  for (int i = 0; i < m; ++i) {
    ControlPoints control(4, dim);
    control.row(0) = points[i].transpose();
    control.row(1) = (points[i] + h[i] * slope[i] / 3.0).transpose();
    control.row(2) = (points[i + 1] - h[i] * slope[i + 1] / 3.0).transpose();
    control.row(3) = points[i + 1].transpose();
    path.segments.push_back(BezierSegment{BezierCurve(std::move(control))});
  }
  return path;
}

namespace {

class CubicSplineSolver final : public Solver {
 public:
  std::string_view name() const override { return "cubic-spline"; }
  std::string_view description() const override {
    return "textbook C2 interpolating cubic spline through start, waypoints and goal, "
           "chord-length parametrized, end tangents clamped to the poses";
  }
  const std::vector<ParamSpec>& parameters() const override {
    static const std::vector<ParamSpec> specs{};
    return specs;
  }
  SolverCapabilities capabilities() const override {
    SolverCapabilities can;
    can.minimizes =
        "nothing explicitly: the C2 cubic spline through the points, chord-length parametrized, "
        "clamped to the end tangents (the minimizer of ∫|S''|² du among such interpolants)";
    can.method = SolverCapabilities::Method::kDirect;
    can.thread_safe = true;
    can.planar = true;
    can.spatial = true;
    can.waypoints = true;
    can.obstacles = false;
    return can;
  }

 protected:
  Result solveImpl(const Problem& problem, const ParamValues& /*params*/) const override {
    if (!problem.control_points.empty()) {
      return Result::failure(SolveStatus::kUnsupported,
                             "explicit control_points: the spline interpolates points only");
    }
    if (problem.end_curvature_zero) {
      return Result::failure(SolveStatus::kUnsupported,
                             "end_curvature_zero: the clamped spline fixes end tangents only");
    }
    std::vector<Point> points{problem.start.position};
    for (std::size_t i = 0; i < problem.waypoints.size(); ++i) {
      if (problem.waypoints[i].heading) {
        return Result::failure(SolveStatus::kUnsupported,
                               "waypoints[" + std::to_string(i) +
                                   "] has a fixed heading: the textbook spline interpolates "
                                   "points only");
      }
      points.push_back(problem.waypoints[i].position);
    }
    points.push_back(problem.goal.position);
    const double first_chord = (points[1] - points[0]).norm();
    const double last_chord = (points.back() - points[points.size() - 2]).norm();
    if (!(first_chord > 0.0) || !(last_chord > 0.0)) {
      return Result::failure(SolveStatus::kInvalidInput,
                             "start and goal coincide without waypoints: the spline has no chord");
    }
    const Point start_derivative =
        (startSpeed(problem) / first_chord) *
        headingVector(problem.start.yaw_deg, problem.start.pitch_deg, problem.dim);
    const Point end_derivative =
        (goalSpeed(problem) / last_chord) *
        headingVector(problem.goal.yaw_deg, problem.goal.pitch_deg, problem.dim);
    Result result;
    result.status = SolveStatus::kOk;
    result.message.clear();
    result.path = clampedCubicSpline(points, start_derivative, end_derivative);
    result.diagnostics.set("segments", static_cast<std::int64_t>(result.path.segments.size()));
    return result;
  }
};

}  // namespace

std::unique_ptr<Solver> makeCubicSplineSolver() {
  return std::make_unique<CubicSplineSolver>();
}

}  // namespace smoothbench
