// Conformance tests run over every registered solver (builtinSolvers(), plus the example external
// solver baselines/external/hermite-cubic.json through its process), so a new baseline is
// picked up with no test edits: declared defaults inside their ranges and a capabilities
// description, poses met to 1e-9, status ok ⇔ a path, a summary that agrees with status and path,
// finite metrics, determinism, and a bad problem gives an error status instead of a crash.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "baselines/builtin_solvers.hpp"
#include "bench/measure/metrics.hpp"
#include "solvers/solver_registry.hpp"
#include "support/conformance_checks.hpp"
#include "support/conformance_registry.hpp"
#include "support/optimizing_baselines.hpp"
#include "support/points.hpp"

namespace smoothbench {
namespace {

using testing::point;

using testing::conformanceRegistry;

Problem planarProblem(std::string name, Point goal, double goal_yaw_deg, int degree) {
  Problem problem;
  problem.name = std::move(name);
  problem.dim = 2;
  problem.degree = degree;
  problem.start.position = point({0.0, 0.0});
  problem.start.yaw_deg = 0.0;
  problem.goal.position = std::move(goal);
  problem.goal.yaw_deg = goal_yaw_deg;
  problem.turning_radius = 1.0;
  return problem;
}

std::vector<Problem> conformanceProblems() {
  std::vector<Problem> problems;
  problems.push_back(planarProblem("planar-turn", point({5.0, 3.0}), 60.0, 6));
  problems.push_back(planarProblem("planar-s-curve", point({6.0, 2.0}), 0.0, 7));
  problems.push_back(planarProblem("planar-u-turn", point({0.0, 4.0}), 180.0, 8));
  Problem level = planarProblem("spatial-level", point({5.0, 2.0, 0.0}), 45.0, 7);
  level.dim = 3;
  level.start.position = point({0.0, 0.0, 0.0});
  problems.push_back(level);
  Problem climb = level;
  climb.name = "spatial-climb";
  climb.goal.position = point({6.0, 3.0, 1.0});
  climb.start.pitch_deg = 5.0;
  climb.goal.pitch_deg = 5.0;
  problems.push_back(climb);
  return problems;
}

class SolverConformance : public ::testing::TestWithParam<std::string> {
 protected:
  const Solver& solver() const { return *conformanceRegistry().find(GetParam()); }

  Result solveDefault(const Problem& problem) const {
    return testing::solveWithScenarioSetting(solver(), problem);
  }
};

TEST_P(SolverConformance, DeclaresValidDefaults) {
  EXPECT_FALSE(solver().description().empty());
  const auto params = resolveParams(solver().parameters(), {});
  EXPECT_TRUE(params.ok()) << params.error();
  for (const auto& spec : solver().parameters()) {
    EXPECT_FALSE(spec.name.empty());
    EXPECT_FALSE(spec.description.empty()) << spec.name;
    // resolveParams checks given values only: a default must lie in its own range.
    if (spec.type == smoothbench::ParamType::kChoice) {
      EXPECT_NE(std::find(spec.choices.begin(), spec.choices.end(), spec.default_choice),
                spec.choices.end())
          << spec.name;
    } else {
      EXPECT_TRUE(spec.range.contains(spec.default_number))
          << spec.name << " default " << spec.default_number << " outside " << spec.range.text();
    }
  }
  const SolverCapabilities can = solver().capabilities();
  EXPECT_GT(can.minimizes.size(), 20u) << "one sentence for the report";
  EXPECT_TRUE(can.planar || can.spatial);
}

TEST_P(SolverConformance, SummaryAgreesWithStatusAndPath) {
  const SolverCapabilities can = solver().capabilities();
  for (const Problem& problem : conformanceProblems()) {
    SCOPED_TRACE(problem.name);
    const Result result = solveDefault(problem);
    if (!(problem.dim == 2 ? can.planar : can.spatial)) {
      EXPECT_EQ(result.status, SolveStatus::kUnsupported);
      continue;
    }
    const SolveSummary& summary = result.summary;
    if (result.ok()) {
      EXPECT_EQ(summary.path_kind, PathKind::kAnswer);
    } else if (result.path.empty()) {
      EXPECT_EQ(summary.path_kind, PathKind::kNone);
    } else {
      EXPECT_EQ(summary.path_kind, PathKind::kLastIterate);
    }
    if (can.method == SolverCapabilities::Method::kDirect) {
      EXPECT_FALSE(summary.iterations.has_value()) << "a direct method has no iterations";
    }
    EXPECT_GE(summary.iterations.value_or(0), 0);
    EXPECT_GE(summary.evaluations.value_or(0), 0);
    EXPECT_TRUE(!result.ok() || std::isfinite(summary.objective.value_or(0.0)));
    for (const char* key : {"iterations", "evaluations", "objective"}) {
      EXPECT_EQ(result.diagnostics.find(key), nullptr) << key << " is a summary field";
    }
  }
}

// Which conformance problems a built-in solver may leave unsolved, and with which status. Every
// other problem of a dimension the solver declares (capabilities planar/spatial) must be ok: a
// new baseline that fails one must say so here, with the reason.
struct ExpectedFailure {
  std::string_view solver;
  std::string_view problem;
  SolveStatus status;
  std::string_view reason;
};
const std::vector<ExpectedFailure> kExpectedFailures = {
    {"exact-bending", "planar-u-turn", SolveStatus::kNotConverged,
     "∫κ² ds has no minimizer here: it keeps decreasing as the loop grows "
     "(reports/README.md, findings)"},
};

const ExpectedFailure* expectedFailure(std::string_view solver, std::string_view problem) {
  for (const auto& failure : kExpectedFailures) {
    if (failure.solver == solver && failure.problem == problem) return &failure;
  }
  return nullptr;
}

TEST_P(SolverConformance, MeetsPosesAndGivesFiniteMetrics) {
  const SolverCapabilities can = solver().capabilities();
  for (const Problem& problem : conformanceProblems()) {
    SCOPED_TRACE(GetParam() + " on " + problem.name);
    const Result result = solveDefault(problem);
    if (!(problem.dim == 2 ? can.planar : can.spatial)) {
      EXPECT_EQ(result.status, SolveStatus::kUnsupported);
      continue;
    }
    if (const ExpectedFailure* failure = expectedFailure(GetParam(), problem.name)) {
      EXPECT_EQ(result.status, failure->status) << failure->reason << "; got: " << result.message;
      EXPECT_FALSE(result.message.empty()) << "a failure must say why";
      continue;
    }
    ASSERT_EQ(result.status, SolveStatus::kOk) << result.message;
    testing::expectPosesMetAndFiniteMetrics(problem, result);
  }
}

TEST_P(SolverConformance, SameInputGivesSameOutput) {
  for (const Problem& problem : conformanceProblems()) {
    SCOPED_TRACE(problem.name);
    const Result first = solveDefault(problem);
    const Result second = solveDefault(problem);
    EXPECT_EQ(first.status, second.status);
    EXPECT_EQ(first.message, second.message);
    EXPECT_TRUE(testing::sameSegments(first.path, second.path));
  }
}

TEST_P(SolverConformance, BadProblemGivesErrorNotCrash) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<Problem> bad;
  Problem p = planarProblem("nan-goal", point({nan, 1.0}), 0.0, 6);
  bad.push_back(p);
  p = planarProblem("inf-start", point({5.0, 1.0}), 0.0, 6);
  p.start.position(0) = std::numeric_limits<double>::infinity();
  bad.push_back(p);
  p = planarProblem("mixed-dimensions", point({5.0, 1.0, 2.0}), 0.0, 6);
  bad.push_back(p);
  p = planarProblem("negative-speed", point({5.0, 1.0}), 0.0, 6);
  p.start.speed = -2.0;
  bad.push_back(p);
  for (const Problem& problem : bad) {
    SCOPED_TRACE(problem.name);
    const Result result = solveDefault(problem);
    EXPECT_FALSE(result.ok()) << GetParam() << " accepted a bad problem";
    EXPECT_FALSE(result.message.empty());
    EXPECT_NE(result.status, SolveStatus::kInternalError) << result.message;
  }
}

INSTANTIATE_TEST_SUITE_P(AllSolvers, SolverConformance,
                         ::testing::ValuesIn(testing::conformanceSolverNames()),
                         testing::solverTestName);

}  // namespace
}  // namespace smoothbench
