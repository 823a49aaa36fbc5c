#include "bench/run/measure_result.hpp"

#include <fmt/format.h>

#include <cmath>
#include <exception>
#include <variant>
#include <vector>

#include "bench/measure/constraint_check.hpp"
#include "bench/measure/metrics.hpp"
#include "bench/results/result_schema.hpp"
#include "solvers/parameters.hpp"

namespace smoothbench {

ResultRow identityRow(const Solver& solver, const Problem& problem, std::string params,
                      std::string setting_label) {
  return identityRow(solver.name(), problem, std::move(params), std::move(setting_label));
}

ResultRow identityRow(std::string_view solver_name, const Problem& problem, std::string params,
                      std::string setting_label) {
  ResultRow row;
  row.scenario = problem.name;
  row.solver = std::string(solver_name);
  row.params = std::move(params);
  row.setting = std::move(setting_label);
  row.dim = problem.dim;
  row.degree = problem.degree;
  row.tags = fmt::format("{}", fmt::join(problem.tags, " "));
  if (problem.plan) row.trial = problem.plan->trial;
  row.obstacles = problem.obstacles;
  return row;
}

std::string pathDefect(const Path& path, const Problem& problem) {
  if (path.empty()) return "the path has no segment";
  if (path.dim != problem.dim) {
    return fmt::format("the path has dim {}, the scenario {}", path.dim, problem.dim);
  }
  for (std::size_t i = 0; i < path.segments.size(); ++i) {
    const Segment& segment = path.segments[i];
    const std::string where = fmt::format("segment {} ({})", i, segmentTypeName(segment));
    if (segmentDim(segment) != problem.dim) {
      return fmt::format("{} has dim {}", where, segmentDim(segment));
    }
    if (const auto* bezier = std::get_if<BezierSegment>(&segment)) {
      const auto& points = bezier->curve.controlPoints();
      if (points.rows() < 2) return where + " has fewer than 2 control points";
      if (points.rows() > kMaxDegree + 1) {
        return fmt::format("{} has {} control points, more than degree {} allows", where,
                           points.rows(), kMaxDegree);
      }
      if (!points.allFinite()) return where + " has a non-finite control point";
    } else if (const auto* arc = std::get_if<ArcSegment>(&segment)) {
      if (!arc->center.allFinite() || !std::isfinite(arc->radius) ||
          !std::isfinite(arc->start_angle) || !std::isfinite(arc->sweep) ||
          !std::isfinite(arc->climb)) {
        return where + " has a non-finite value";
      }
      if (!(arc->radius > 0.0)) return where + " has radius " + formatNumber(arc->radius);
    } else if (const auto* line = std::get_if<LineSegment>(&segment)) {
      if (!line->start.allFinite() || !line->end.allFinite()) {
        return where + " has a non-finite end";
      }
    }
  }
  return "";
}

namespace {

// What the answer declares free, as a clause for the message ("" when nothing).
std::string uncheckedClause(const SolveSummary& summary, const Problem& problem) {
  std::vector<std::string> free;
  if (summary.free_end_pitch && problem.dim == 3) free.emplace_back("end pitch");
  if (summary.free_end_speed) free.emplace_back("end speeds");
  if (free.empty()) return "";
  return fmt::format("{}{}", kLeftFreeClause, fmt::join(free, ", "));
}

}  // namespace

ResultRow measureResult(const Problem& problem, Result result, ResultRow row) {
  return measureResult(problem, SolverCapabilities{}, std::move(result), std::move(row));
}

ResultRow measureResult(const Problem& problem, const SolverCapabilities& capabilities,
                        Result result, ResultRow row) {
  try {
    row.status = std::string(statusName(result.status));
    row.message = result.message;
    row.summary = result.summary;
    row.diagnostics = std::move(result.diagnostics);
    row.path = std::move(result.path);
  } catch (const std::exception& e) {
    row.status = "error";
    row.message = std::string("recording the result failed: ") + e.what();
    return row;
  }
  if (row.status != statusName(SolveStatus::kOk)) return row;
  const std::string defect = pathDefect(row.path, problem);
  if (!defect.empty()) {
    // Not kept: a malformed path may not even be writable (results.json reads back what it can
    // hold: points of the row's dimension, at most kMaxDegree + 1 per curve).
    row.path = Path{};
    row.summary.path_kind = PathKind::kNone;
    row.status = "error";
    row.message = row.solver + " reported ok but " + defect +
                  (row.message.empty() ? "" : " (solver message: " + row.message + ")");
    return row;
  }
  try {
    PathMetrics metrics = computeMetrics(row.path, problem);
    if (const std::string_view bad = failedMetric(metrics); !bad.empty()) {
      row.status = "error";
      row.message = fmt::format("metric '{}' of the {} path is NaN", bad, row.solver);
      return row;
    }
    const ConstraintChecks checks{capabilities.explicit_control_points, row.summary.free_end_pitch,
                                  row.summary.free_end_speed};
    const std::vector<std::string> violations = constraintViolations(row.path, problem, checks);
    const std::string unchecked = uncheckedClause(row.summary, problem);
    if (!violations.empty()) {  // values kept: they show how far off the answer is
      std::string message = fmt::format("{} reported ok but the path misses: {}", row.solver,
                                        fmt::join(violations, "; "));
      if (!metrics.inaccuracy.empty()) message += "; metric not accurate: " + metrics.inaccuracy;
      if (!row.message.empty()) message += " (solver message: " + row.message + ")";
      row.status = "constraint_violation";
      row.message = std::move(message);
    } else if (!metrics.inaccuracy.empty()) {  // values kept, but not vouched for
      row.status = "inaccurate_metric";
      row.message = "metric not accurate: " + metrics.inaccuracy;
    }
    if (!unchecked.empty()) row.message += (row.message.empty() ? "" : "; ") + unchecked;
    row.metrics = std::move(metrics);
  } catch (const std::exception& e) {
    row.status = "error";
    row.message = std::string("computing the metrics failed: ") + e.what();
  } catch (...) {
    row.status = "error";
    row.message = "computing the metrics failed with an unknown exception";
  }
  return row;
}

}  // namespace smoothbench
