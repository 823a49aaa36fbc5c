// Shared helpers for the tests of the optimizing baselines (exact-bending, exact-length):
// problems built in code, the composite reference curve, a central finite-difference gradient of
// an adaptive functional over the movable coordinates, and path accessors.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "baselines/builtin_solvers.hpp"
#include "bench/scenario/corpus.hpp"
#include "bench/scenario/scenario_loader.hpp"
#include "solvers/composite_energy.hpp"
#include "solvers/exact_functionals.hpp"
#include "solvers/problem.hpp"
#include "solvers/solver.hpp"
#include "solvers/solver_registry.hpp"
#include "support/points.hpp"

namespace smoothbench::testing {

/// Distance between the problem's start and goal positions (the natural length scale).
inline double chord(const Problem& problem) {
  return (problem.goal.position - problem.start.position).norm();
}

inline Problem poseProblem(std::string name, int degree, Point start, double start_yaw,
                           double start_pitch, Point goal, double goal_yaw, double goal_pitch) {
  Problem problem;
  problem.name = std::move(name);
  problem.dim = static_cast<int>(start.size());
  problem.degree = degree;
  problem.start.position = std::move(start);
  problem.start.yaw_deg = start_yaw;
  problem.start.pitch_deg = start_pitch;
  problem.goal.position = std::move(goal);
  problem.goal.yaw_deg = goal_yaw;
  problem.goal.pitch_deg = goal_pitch;
  return problem;
}

/// The typical pose pairs used across tests (2D and 3D, degrees 5..10).
inline std::vector<Problem> testProblems() {
  std::vector<Problem> problems;
  problems.push_back(poseProblem("2d_deg6", 6, point(0, 0), 0, 0, point(10, 5), 30, 0));
  problems.push_back(poseProblem("3d_deg7", 7, point(0, 0, 0), 0, 0, point(10, 5, 3), 30, 10));
  problems.push_back(poseProblem("2d_deg10_turn", 10, point(0, 0), 90, 0, point(8, -2), -45, 0));
  Problem zero_curvature =
      poseProblem("3d_deg8_zero_curvature", 8, point(1, 2, 0), 45, 5, point(-6, 9, 4), 150, -10);
  zero_curvature.end_curvature_zero = true;
  problems.push_back(zero_curvature);
  problems.push_back(poseProblem("2d_deg5", 5, point(0, 0), -20, 0, point(6, 3), 60, 0));
  return problems;
}

/// The single-Bézier scenarios of the corpus (data/scenarios). Fails loudly (throws, so the test
/// using it fails with the reason) when the corpus is missing, a file does not load, or no
/// single-Bézier scenario is left: a test over the corpus must never pass by testing nothing.
inline std::vector<Problem> corpusProblems() {
  std::vector<Problem> problems;
  const std::filesystem::path directory =
      std::filesystem::path(SMOOTHBENCH_SOURCE_DIR) / "data" / "scenarios";
  if (!std::filesystem::is_directory(directory)) {
    throw std::runtime_error("corpusProblems: no corpus directory " + directory.string());
  }
  std::vector<std::string> unreadable;
  const auto files = collectCorpusFiles({directory}, unreadable);
  if (!unreadable.empty()) throw std::runtime_error("corpusProblems: " + unreadable.front());
  for (const auto& file : files) {
    auto problem = loadScenarioFile(file.file);
    if (!problem) throw std::runtime_error("corpusProblems: " + problem.error());
    if (!bezierTemplate(*problem)) continue;  // not a single-Bézier problem for these solvers
    problems.push_back(std::move(problem).value());
  }
  if (problems.empty()) {
    throw std::runtime_error("corpusProblems: no single-Bézier scenario in " + directory.string());
  }
  return problems;
}

inline const Solver& builtinSolver(std::string_view name) {
  const Solver* solver = builtinSolvers().find(name);
  if (!solver) throw std::runtime_error("solver not registered: " + std::string(name));
  return *solver;
}

/// `settings` with the solver's wall-clock limit (`max_time_s`) lifted to its largest allowed
/// value unless `settings` sets it: a test's verdict must not depend on the machine's speed or
/// load (sanitizers, ctest -j), so tests bound work by iteration and evaluation limits.
inline ParamSettings withoutTimeLimit(const Solver& solver, ParamSettings settings) {
  for (const ParamSpec& spec : solver.parameters()) {
    if (spec.name == "max_time_s" && !settings.contains("max_time_s") &&
        spec.range.upper_end == ParamRange::End::kClosed) {
      settings["max_time_s"] = spec.range.upper;
    }
  }
  return settings;
}

/// Solves with `settings` over the declared defaults, without a time limit (withoutTimeLimit).
inline Result solveWith(const Solver& solver, const Problem& problem,
                        const ParamSettings& settings = {}) {
  const ParamSettings effective = withoutTimeLimit(solver, settings);
  auto params = resolveParams(solver.parameters(), effective);
  if (!params) throw std::runtime_error(params.error());
  return solver.solve(problem, *params);
}

/// Control points of a single-Bézier result path.
inline ControlPoints resultPoints(const Result& result) {
  if (result.path.segments.size() != 1) throw std::runtime_error("not a single segment");
  return std::get<BezierSegment>(result.path.segments.front()).curve.controlPoints();
}

/// The composite minimizer for `weights` on the problem's template.
inline ControlPoints compositeCurve(const Problem& problem, std::array<double, 4> weights) {
  auto bezier = bezierTemplate(problem);
  if (!bezier) throw std::runtime_error(bezier.error());
  ControlPoints points = bezier->points;
  CompositeWeights w;
  w.w = weights;
  if (auto status = solveCompositeInPlace(points, bezier->movable, w); !status) {
    throw std::runtime_error(status.error());
  }
  return points;
}

inline double diagnosticNumber(const Result& result, std::string_view key) {
  const DiagnosticValue* value = result.diagnostics.find(key);
  if (!value) throw std::runtime_error("diagnostic missing: " + std::string(key));
  if (const auto* d = std::get_if<double>(value)) return *d;
  if (const auto* i = std::get_if<std::int64_t>(value)) return static_cast<double>(*i);
  throw std::runtime_error("diagnostic not a number: " + std::string(key));
}

inline std::string diagnosticText(const Result& result, std::string_view key) {
  const DiagnosticValue* value = result.diagnostics.find(key);
  if (!value || !std::holds_alternative<std::string>(*value)) return "";
  return std::get<std::string>(*value);
}

/// Central finite-difference gradient of `functional` over the movable coordinates of `points`,
/// step h (absolute, metres).
inline std::vector<double> movableGradientFd(
    const ControlPoints& points, MovableMask movable,
    const std::function<double(const ControlPoints&)>& functional, double h) {
  std::vector<double> gradient;
  for (int i = 0; i < points.rows(); ++i) {
    if (!((movable >> i) & 1u)) continue;
    for (int c = 0; c < points.cols(); ++c) {
      ControlPoints plus = points;
      ControlPoints minus = points;
      plus(i, c) += h;
      minus(i, c) -= h;
      gradient.push_back((functional(plus) - functional(minus)) / (2.0 * h));
    }
  }
  return gradient;
}

inline double norm(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x * x;
  return std::sqrt(sum);
}

inline double adaptiveBending(const ControlPoints& points) {
  return bendingEnergy(BezierCurve(points)).value;
}

inline double adaptiveLength(const ControlPoints& points) {
  return arcLength(BezierCurve(points)).value;
}

/// Fixed rows of the result equal the template's, bit for bit.
inline void expectFixedPointsExact(const Problem& problem, const ControlPoints& points) {
  auto bezier = bezierTemplate(problem);
  ASSERT_TRUE(bezier) << bezier.error();
  ASSERT_EQ(points.rows(), bezier->points.rows());
  ASSERT_EQ(points.cols(), bezier->points.cols());
  for (int i = 0; i <= bezier->degree(); ++i) {
    if (bezier->isMovable(i)) continue;
    for (int c = 0; c < bezier->dim(); ++c) {
      EXPECT_EQ(points(i, c), bezier->points(i, c)) << problem.name << " row " << i;
    }
  }
}

/// Same bits: control points and every diagnostic.
inline void expectIdenticalResults(const Result& a, const Result& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.message, b.message);
  const ControlPoints pa = resultPoints(a);
  const ControlPoints pb = resultPoints(b);
  ASSERT_EQ(pa.rows(), pb.rows());
  for (int i = 0; i < pa.rows(); ++i) {
    for (int c = 0; c < pa.cols(); ++c) EXPECT_EQ(pa(i, c), pb(i, c));
  }
  EXPECT_TRUE(a.diagnostics == b.diagnostics);
}

}  // namespace smoothbench::testing
