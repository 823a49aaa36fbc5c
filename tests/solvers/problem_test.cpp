// validateProblem on problems built in code (no loader in front): every rule refuses the value
// just past its bound and accepts the one at or just inside it, and the message names the
// problem, the field, the value and the rule. Solver::solve refuses the same problems before a
// solver runs.
#include "solvers/problem.hpp"
#include "support/points.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "solvers/composite_solver.hpp"

namespace smoothbench {
namespace {

using testing::point;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A valid problem using every field: 2D, degree 6, one obstacle, one explicit-point-free template.
Problem validPlanar() {
  Problem problem;
  problem.name = "code-built";
  problem.dim = 2;
  problem.degree = 6;
  problem.start.position = point(0, 0);
  problem.goal.position = point(10, 5);
  problem.goal.yaw_deg = 30.0;
  problem.weights = {{0.2, 0.8}, {0.0, 1.0, 0.5, 0.25}};
  problem.turning_radius = 2.0;
  problem.obstacles = {{point(5, 1), 0.5}, {point(2, 4), 1.0}};
  return problem;
}

Problem validSpatial() {
  Problem problem = validPlanar();
  problem.dim = 3;
  problem.start.position = point(0, 0, 0);
  problem.goal.position = point(10, 5, 2);
  problem.start.pitch_deg = 10.0;
  problem.obstacles = {{point(5, 1, 1), 0.5}};
  return problem;
}

using Edit = std::function<void(Problem&)>;

// The message of the first broken rule after `edit`, or "(valid)".
std::string messageAfter(const Edit& edit, Problem problem = validPlanar()) {
  edit(problem);
  const Status status = validateProblem(problem);
  return status.ok() ? std::string("(valid)") : status.error();
}

void expectRefused(const Edit& edit, const std::string& field, const std::string& value,
                   const std::string& rule, Problem problem = validPlanar()) {
  const std::string message = messageAfter(edit, std::move(problem));
  EXPECT_EQ(message.rfind("problem 'code-built': field '" + field + "' = " + value + ": ", 0), 0u)
      << message;
  EXPECT_NE(message.find(rule), std::string::npos) << message;
}

void expectValid(const Edit& edit, Problem problem = validPlanar()) {
  EXPECT_EQ(messageAfter(edit, std::move(problem)), "(valid)");
}

TEST(ValidateProblem, ValidProblemsPass) {
  expectValid([](Problem&) {});
  expectValid([](Problem&) {}, validSpatial());
  expectValid([](Problem& p) { p.weights.clear(); });  // the format's default
}

TEST(ValidateProblem, TurningRadiusMustBeFiniteAndPositive) {
  expectRefused([](Problem& p) { p.turning_radius = 0.0; }, "turning_radius", "0", "must be > 0");
  expectRefused([](Problem& p) { p.turning_radius = -1.0; }, "turning_radius", "-1", "must be > 0");
  expectRefused([](Problem& p) { p.turning_radius = -0.0; }, "turning_radius", "-0", "must be > 0");
  expectRefused([](Problem& p) { p.turning_radius = kNan; }, "turning_radius", "nan",
                "must be a finite number");
  expectRefused([](Problem& p) { p.turning_radius = kInf; }, "turning_radius", "inf",
                "must be a finite number");
  expectValid([](Problem& p) { p.turning_radius = std::numeric_limits<double>::denorm_min(); });
}

TEST(ValidateProblem, ObstacleRadiusMustBeFiniteAndPositive) {
  expectRefused([](Problem& p) { p.obstacles[1].radius = 0.0; }, "obstacles[1].radius", "0",
                "must be > 0");
  expectRefused([](Problem& p) { p.obstacles[1].radius = -0.5; }, "obstacles[1].radius", "-0.5",
                "must be > 0");
  expectRefused([](Problem& p) { p.obstacles[0].radius = kNan; }, "obstacles[0].radius", "nan",
                "must be a finite number");
  expectRefused([](Problem& p) { p.obstacles[0].center = point(1, kInf); }, "obstacles[0].center",
                "[1,inf]", "must be finite");
  expectRefused([](Problem& p) { p.obstacles[0].center = point(1, 2, 3); }, "obstacles[0].center",
                "[1,2,3]", "must have 2 coordinates");
  expectValid([](Problem& p) { p.obstacles[1].radius = 1e-12; });
}

TEST(ValidateProblem, DimensionAndDegree) {
  expectRefused([](Problem& p) { p.dim = 1; }, "dim", "1", "must be 2 or 3");
  expectRefused([](Problem& p) { p.dim = 4; }, "dim", "4", "must be 2 or 3");
  expectRefused([](Problem& p) { p.degree = kMinProblemDegree - 1; }, "degree", "2",
                "must be an integer in [3, 20]");
  expectRefused([](Problem& p) { p.degree = kMaxDegree + 1; }, "degree", "21",
                "must be an integer in [3, 20]");
  expectValid([](Problem& p) { p.degree = kMinProblemDegree; });
  expectValid([](Problem& p) { p.degree = kMaxDegree; });
}

TEST(ValidateProblem, PosesAreFiniteWithTheProblemsDimension) {
  expectRefused([](Problem& p) { p.goal.position = point(10, 5, 0); }, "goal.position", "[10,5,0]",
                "must have 2 coordinates");
  expectRefused([](Problem& p) { p.start.position = point(kNan, 0); }, "start.position", "[nan,0]",
                "must be finite");
  expectRefused([](Problem& p) { p.start.yaw_deg = kInf; }, "start.yaw_deg", "inf",
                "must be a finite number");
  expectRefused([](Problem& p) { p.goal.pitch_deg = kNan; }, "goal.pitch_deg", "nan",
                "must be a finite number");
  expectRefused([](Problem& p) { p.goal.position = point(10, 5); }, "goal.position", "[10,5]",
                "must have 3 coordinates", validSpatial());
}

TEST(ValidateProblem, SpeedsArePositiveAndNeededWhenTheEndsCoincide) {
  expectRefused([](Problem& p) { p.start.speed = 0.0; }, "start.speed", "0", "must be > 0");
  expectRefused([](Problem& p) { p.goal.speed = -3.0; }, "goal.speed", "-3", "must be > 0");
  expectRefused([](Problem& p) { p.goal.speed = kNan; }, "goal.speed", "nan",
                "must be a finite number");
  expectValid([](Problem& p) { p.start.speed = 1e-9; });
  const Edit coincide = [](Problem& p) { p.goal.position = p.start.position; };
  expectRefused(coincide, "start.speed", "(missing)", "positions coincide");
  expectRefused(
      [&](Problem& p) {
        coincide(p);
        p.start.speed = 2.0;
      },
      "goal.speed", "(missing)", "positions coincide");
  expectValid([&](Problem& p) {
    coincide(p);
    p.start.speed = p.goal.speed = 2.0;
  });
}

TEST(ValidateProblem, TemplateShapeRules) {
  expectRefused(
      [](Problem& p) {
        p.degree = 4;
        p.end_curvature_zero = true;
      },
      "end_curvature_zero", "true", "needs degree >= 5");
  expectValid([](Problem& p) {
    p.degree = 5;
    p.end_curvature_zero = true;
  });
  expectRefused([](Problem& p) { p.control_points.assign(6, std::nullopt); }, "control_points",
                "6 entries", "must have degree + 1 = 7");
  expectRefused(
      [](Problem& p) {
        p.control_points.assign(7, std::nullopt);
        p.control_points[3] = point(1, kNan);
      },
      "control_points[3]", "[1,nan]", "must be finite");
  expectRefused(
      [](Problem& p) {
        p.control_points.assign(7, std::nullopt);
        p.control_points[2] = point(1, 1, 1);
      },
      "control_points[2]", "[1,1,1]", "must have 2 coordinates");
  expectValid([](Problem& p) {
    p.control_points.assign(7, std::nullopt);
    p.control_points[0] = point(0, 0);
  });
}

TEST(ValidateProblem, WeightSettings) {
  expectRefused([](Problem& p) { p.weights[1] = {1.0}; }, "weights[1]", "[1]",
                "must have 2 to 4 weights");
  expectRefused(
      [](Problem& p) {
        p.weights[0] = {1, 0, 0, 0, 0};
      },
      "weights[0]", "[1,0,0,0,0]", "must have 2 to 4 weights");
  expectRefused(
      [](Problem& p) {
        p.weights[1] = {-0.5, 1.0};
      },
      "weights[1][0]", "-0.5", "must be >= 0");
  expectRefused(
      [](Problem& p) {
        p.weights[0] = {0.5, kNan};
      },
      "weights[0][1]", "nan", "must be a finite number");
  expectRefused(
      [](Problem& p) {
        p.weights[1] = {0.0, 0.0, 0.0};
      },
      "weights[1]", "[0,0,0]", "at least one weight must be > 0");
  expectValid([](Problem& p) { p.weights[1] = {0.0, 0.0, 0.0, 1e-300}; });
}

TEST(ValidateProblem, ClimbAngleIsOpenAtBothEnds) {
  for (double climb : {0.0, 90.0, -5.0, kNan}) {
    SCOPED_TRACE(climb);
    Problem problem = validSpatial();
    problem.max_climb_deg = climb;
    const Status status = validateProblem(problem);
    ASSERT_FALSE(status.ok());
    EXPECT_NE(status.error().find("field 'max_climb_deg'"), std::string::npos);
    EXPECT_NE(status.error().find("must be in (0, 90)"), std::string::npos) << status.error();
  }
  expectValid([](Problem& p) { p.max_climb_deg = 89.999; }, validSpatial());
}

TEST(ValidateProblem, MessagesStartWithTheSourceWhenThereIsOne) {
  Problem problem = validPlanar();
  problem.source = "corpus/file.json";
  problem.turning_radius = -2.0;
  const Status status = validateProblem(problem);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error(), "corpus/file.json: field 'turning_radius' = -2: must be > 0 (metres)");
}

TEST(ValidateProblem, SolverSolveRefusesBeforeTheSolverRuns) {
  // The composite solver does not use turning_radius or obstacles; the rules hold for it too.
  const auto solver = makeCompositeSolver();
  const auto params = resolveParams(solver->parameters(), {{"w2", 1.0}});
  ASSERT_TRUE(params.ok());
  ASSERT_TRUE(solver->solve(validPlanar(), *params).ok());
  for (const Edit& edit : {Edit([](Problem& p) { p.turning_radius = -1.0; }),
                           Edit([](Problem& p) { p.obstacles[0].radius = 0.0; })}) {
    Problem problem = validPlanar();
    edit(problem);
    const Result result = solver->solve(problem, *params);
    EXPECT_EQ(result.status, SolveStatus::kInvalidInput);
    EXPECT_EQ(result.message, validateProblem(problem).error());
    EXPECT_TRUE(result.path.empty());
  }
}

}  // namespace
}  // namespace smoothbench
