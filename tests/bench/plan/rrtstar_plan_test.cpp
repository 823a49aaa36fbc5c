// The RRT* front end (bench/plan): the same seed gives the same polyline whatever ran before in
// the process; the polyline is collision-free with the plan's margin; bad plan blocks give errors
// naming the field, the value and the rule; an unplannable scenario fails with a message.
#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "baselines/builtin_solvers.hpp"
#include "bench/plan/plan_scenario.hpp"
#include "bench/plan/rrtstar_planner.hpp"
#include "bench/run/runner.hpp"
#include "bench/scenario/scenario_loader.hpp"
#include "solvers/clearance.hpp"

namespace smoothbench {
namespace {

Point testing_point(double x, double y) {
  Point p(2);
  p << x, y;
  return p;
}

std::string scenarioText(const std::string& plan, const std::string& extra = "") {
  return R"({"name": "rrt", "degree": 8,
    "start": {"position": [0.5, 0.5], "yaw_deg": 0},
    "goal": {"position": [9.5, 9.5], "yaw_deg": 90},
    "obstacles": [{"center": [3, 3], "radius": 1.2}, {"center": [6, 6.5], "radius": 1.5},
                  {"center": [7.5, 2.5], "radius": 1}],
    "plan": )" +
         plan + extra + "}";
}

const std::string kPlan =
    R"({"planner": "rrtstar", "bounds": {"min": [0, 0], "max": [10, 10]}, "seed": 7,
        "iterations": 1500, "range": 1.5, "margin": 0.3})";

Problem load(const std::string& text) {
  auto problem = parseScenario(text, "test.json");
  EXPECT_TRUE(problem.ok()) << (problem.ok() ? "" : problem.error());
  return problem.ok() ? *problem : Problem{};
}

std::string loadError(const std::string& text) {
  auto problem = parseScenario(text, "test.json");
  return problem.ok() ? std::string("(loaded)") : problem.error();
}

std::vector<Point> vertices(const Problem& problem) {
  auto planned = planRrtStar(problem);
  EXPECT_TRUE(planned.ok()) << (planned.ok() ? "" : planned.error());
  return planned.ok() ? planned->vertices : std::vector<Point>{};
}

TEST(RrtStarPlan, SameSeedSameWaypointsWhateverRanBefore) {
  const Problem problem = load(scenarioText(kPlan));
  const std::vector<Point> first = vertices(problem);
  ASSERT_GE(first.size(), 3u);
  // Other OMPL users in between: another seed, and the ompl-smoothing solver (its own RNG).
  Problem other = problem;
  other.plan->seed = 8;
  const std::vector<Point> different = vertices(other);
  const Solver* smoothing = builtinSolvers().find("ompl-smoothing");
  ASSERT_NE(smoothing, nullptr);
  Problem with_waypoints = problem;
  planScenario(with_waypoints);
  (void)smoothing->solve(with_waypoints, *resolveParams(smoothing->parameters(), {}));
  const std::vector<Point> again = vertices(problem);
  ASSERT_EQ(first.size(), again.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i], again[i]) << "vertex " << i;  // bit for bit
  }
  EXPECT_NE(first, different) << "seeds 7 and 8 gave the same polyline";
}

TEST(RrtStarPlan, PolylineIsCollisionFreeWithTheMarginAndEndsAtThePoses) {
  Problem problem = load(scenarioText(kPlan));
  const auto outcome = planScenario(problem);
  ASSERT_TRUE(outcome && outcome->ok()) << (outcome ? outcome->error : "no plan");
  EXPECT_GT(outcome->planning_time_us, 0.0);
  const Path& polyline = outcome->polyline;
  ASSERT_EQ(polyline.segments.size(), problem.waypoints.size() + 1);
  EXPECT_EQ(pathStartPoint(polyline), problem.start.position);
  EXPECT_EQ(pathEndPoint(polyline), problem.goal.position);
  for (std::size_t i = 0; i < problem.waypoints.size(); ++i) {
    EXPECT_EQ(std::get<LineSegment>(polyline.segments[i]).end, problem.waypoints[i].position);
    EXPECT_FALSE(problem.waypoints[i].heading);
  }
  // Clearance of the true polyline (closed form for lines) is at least the margin.
  EXPECT_GE(pathClearance(polyline, problem.obstacles).clearance, 0.3 - 1e-12);
  // Every edge at most `range` long, inside the box.
  for (const Segment& segment : polyline.segments) {
    const auto& line = std::get<LineSegment>(segment);
    EXPECT_LE((line.end - line.start).norm(), 1.5 + 1e-9);
    for (int c = 0; c < 2; ++c) {
      EXPECT_GE(line.end[c], 0.0);
      EXPECT_LE(line.end[c], 10.0);
    }
  }
  // The planned problem is a valid waypoint problem.
  EXPECT_TRUE(validateProblem(problem).ok());
}

TEST(RrtStarPlan, ThreeDimensionsPlanInsideTheBox) {
  const std::string text = R"({"name": "rrt3", "degree": 8,
    "start": {"position": [0, 0, 0]}, "goal": {"position": [6, 6, 3]},
    "obstacles": [{"center": [3, 3, 1.5], "radius": 1.5}],
    "plan": {"planner": "rrtstar", "bounds": {"min": [-1, -1, -1], "max": [7, 7, 4]},
             "seed": 3, "iterations": 800, "range": 1.0}})";
  Problem problem = load(text);
  const auto outcome = planScenario(problem);
  ASSERT_TRUE(outcome && outcome->ok()) << (outcome ? outcome->error : "");
  EXPECT_GT(pathClearance(outcome->polyline, problem.obstacles).clearance, 0.0);
  EXPECT_EQ(outcome->polyline.dim, 3);
}

TEST(RrtStarPlan, UnreachableGoalFailsWithAMessage) {
  // The goal is walled in by four circles that overlap.
  const std::string text = R"({"name": "walled", "degree": 8,
    "start": {"position": [1, 1]}, "goal": {"position": [8, 8]},
    "obstacles": [{"center": [8, 6.5], "radius": 1.2}, {"center": [8, 9.5], "radius": 1.2},
                  {"center": [6.5, 8], "radius": 1.2}, {"center": [9.5, 8], "radius": 1.2}],
    "plan": {"planner": "rrtstar", "bounds": {"min": [0, 0], "max": [10, 10]}, "seed": 1,
             "iterations": 300, "range": 1}})";
  Problem problem = load(text);
  const auto outcome = planScenario(problem);
  ASSERT_TRUE(outcome);
  EXPECT_FALSE(outcome->ok());
  EXPECT_NE(outcome->error.find("found no collision-free path"), std::string::npos)
      << outcome->error;
  EXPECT_NE(outcome->error.find("300 iterations"), std::string::npos) << outcome->error;
  EXPECT_TRUE(problem.waypoints.empty());
}

TEST(RrtStarPlan, BadPlanBlocksNameFieldValueAndRule) {
  const auto plan = [](const std::string& bounds, const std::string& rest) {
    return R"({"planner": "rrtstar", "bounds": )" + bounds + rest + "}";
  };
  const std::string box = R"({"min": [0, 0], "max": [10, 10]})";
  const std::string ok_rest = R"(, "seed": 1, "iterations": 100, "range": 1)";
  struct Case {
    std::string plan;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {plan(R"({"min": [0, 0], "max": [10, 0]})", ok_rest),
       "field 'plan.bounds' = {min [0,0], max [10,0]}: is empty: coordinate 1"},
      {plan(R"({"min": [1, 1], "max": [10, 10]})", ok_rest),
       "field 'start.position' = [0.5,0.5]: lies outside plan.bounds"},
      {plan(R"({"min": [0, 0], "max": [9, 10]})", ok_rest),
       "field 'goal.position' = [9.5,9.5]: lies outside plan.bounds"},
      {plan(R"({"min": [0, 0, 0], "max": [10, 10, 1]})", ok_rest),
       "field 'plan.bounds.min' = [0,0,0]: must have 2 coordinates"},
      {R"({"planner": "prm", "bounds": )" + box + ok_rest + "}",
       "field 'plan.planner' = \"prm\": unknown planner (known planners: rrtstar)"},
      {plan(box, R"(, "seed": -1, "iterations": 100, "range": 1)"),
       "field 'plan.seed' = -1: must be an integer in [0, 4294967295]"},
      {plan(box, R"(, "seed": 1.5, "iterations": 100, "range": 1)"),
       "field 'plan.seed' = 1.5: must be an integer in [0, 4294967295]"},
      {plan(box, R"(, "seed": 4294967296, "iterations": 100, "range": 1)"),
       "field 'plan.seed' = 4294967296: must be an integer in [0, 4294967295]"},
      {plan(box, R"(, "iterations": 100, "range": 1)"), "field 'plan.seed' = (missing)"},
      {plan(box, R"(, "seed": 1, "iterations": 0, "range": 1)"),
       "field 'plan.iterations' = 0: must be an integer in [1, 10000000]"},
      {plan(box, R"(, "seed": 1, "iterations": 10, "range": 0)"),
       "field 'plan.range' = 0: must be > 0"},
      {plan(box, R"(, "seed": 1, "iterations": 10, "range": 1, "margin": -1)"),
       "field 'plan.margin' = -1: must be a finite number >= 0"},
      {plan(box, R"(, "seed": 1, "iterations": 10, "range": 1, "margin": 2.6)"),
       "field 'start.position' = [0.5,0.5]: lies within plan.margin 2.6 of obstacles[0]"},
      {plan(box, R"(, "seed": 1, "iterations": 10, "range": 1, "time": 1)"),
       "field 'plan.time' = 1: unknown key"},
  };
  for (const Case& c : cases) {
    const std::string error = loadError(scenarioText(c.plan));
    EXPECT_NE(error.find(c.expected), std::string::npos) << "got: " << error;
    EXPECT_EQ(error.rfind("test.json: ", 0), 0u) << error;
  }
  // Start inside an obstacle: the obstacles' own rule.
  const std::string inside = R"({"name": "in", "degree": 8, "start": {"position": [3, 3]},
    "goal": {"position": [9, 9]}, "obstacles": [{"center": [3, 3], "radius": 1}],
    "plan": )" + plan(box, ok_rest) +
                             "}";
  EXPECT_NE(loadError(inside).find("field 'start.position' = [3,3]: lies inside obstacles[0]"),
            std::string::npos)
      << loadError(inside);
  // Waypoints and a plan together.
  const std::string both =
      scenarioText(plan(box, ok_rest), R"(, "waypoints": [{"position": [5, 1]}])");
  EXPECT_NE(loadError(both).find("cannot be combined with waypoints"), std::string::npos)
      << loadError(both);
}

// Two processes plan the committed Fig. 13 scene: the same polyline, bit for bit (shortest
// round-trip numbers in the JSON).
std::string plannedPathFromCli() {
  const std::string command = std::string("'") + SMOOTHBENCH_CLI + "' solve --scenario '" +
                              SMOOTHBENCH_SOURCE_DIR +
                              "/data/scenarios/paper-fig13.json' --solver cubic-spline 2>/dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return "";
  std::string out;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  pclose(pipe);
  const auto document = nlohmann::json::parse(out, nullptr, false);
  if (document.is_discarded() || !document.contains("planned_path")) return "";
  return document["planned_path"].dump();
}

TEST(RrtStarPlan, SameWaypointsAcrossProcesses) {
  const std::string first = plannedPathFromCli();
  ASSERT_FALSE(first.empty());
  EXPECT_GT(first.size(), 100u);
  EXPECT_EQ(plannedPathFromCli(), first);
}

// The runner plans once per scenario before any solver runs: every row of the scenario has the
// same waypoints (the polyline's interior vertices), the planning time and the polyline; a
// scenario that cannot be planned gives planning_failed rows and the run goes on.
TEST(RrtStarPlan, RunnerPlansOncePerScenarioForEverySolver) {
  std::vector<Problem> scenarios = {load(scenarioText(kPlan))};
  Problem walled = scenarios.front();
  walled.name = "walled";
  walled.obstacles = {
      Obstacle{testing_point(8.5, 9.5), 0.8}, Obstacle{testing_point(9.5, 8.5), 0.8},
      Obstacle{testing_point(9.5, 10.5), 0.8}, Obstacle{testing_point(10.5, 9.5), 0.8}};
  walled.plan->iterations = 200;
  walled.plan->margin = 0.0;  // the goal is 1 m from each centre, the circles overlap
  scenarios.push_back(walled);
  RunOptions options;
  options.solvers = {"composite", "cubic-spline", "ompl-smoothing"};
  options.repetitions = 0;
  auto output = runBench(builtinSolvers(), scenarios, options);
  ASSERT_TRUE(output.ok()) << output.error();
  Problem planned = scenarios.front();
  const auto outcome = planScenario(planned);
  ASSERT_TRUE(outcome && outcome->ok());
  int rrt_rows = 0, failed_rows = 0;
  for (const ResultRow& row : output->rows) {
    SCOPED_TRACE(row.scenario + " " + row.solver);
    if (row.scenario == "rrt") {
      ++rrt_rows;
      EXPECT_EQ(row.status, "ok") << row.message;
      ASSERT_TRUE(row.planning_time_us.has_value());
      EXPECT_GT(*row.planning_time_us, 0.0);
      ASSERT_EQ(row.planned_path.segments.size(), outcome->polyline.segments.size());
      for (std::size_t i = 0; i < planned.waypoints.size(); ++i) {
        EXPECT_EQ(std::get<LineSegment>(row.planned_path.segments[i]).end,
                  planned.waypoints[i].position);
      }
      EXPECT_EQ(row.obstacles.size(), 3u);
      // The smoothers pass through the planned waypoints (ompl-smoothing shortcuts them).
      if (row.solver != "ompl-smoothing") {
        EXPECT_GE(row.path.segments.size(), planned.waypoints.size() + 1);
        EXPECT_LE((segmentPoint(row.path.segments[0], 1.0) - planned.waypoints[0].position).norm(),
                  1e-9);
      }
    } else {
      ++failed_rows;
      EXPECT_EQ(row.status, "planning_failed");
      EXPECT_NE(row.message.find("walled: plan: RRT* found no collision-free path"),
                std::string::npos)
          << row.message;
      EXPECT_FALSE(row.metrics.has_value());
    }
  }
  EXPECT_EQ(rrt_rows, 3);
  EXPECT_EQ(failed_rows, 3);
}

}  // namespace
}  // namespace smoothbench
