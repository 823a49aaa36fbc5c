// `run --set SOLVER.PARAM=VALUE` and `--sweep SOLVER.PARAM=a,b,c` (bench/run/param_overrides.hpp):
// a --set value in every row of its solver (scenario settings and table rows, derived ones too),
// one sweep row per value with the expected params and label, the numbers of those rows equal to
// a direct solve with the same parameters, and every bad text refused with a message naming it.
// The test-only arc solver's curvature is 1/radius (geometry), so its rows show which radius ran.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "baselines/builtin_solvers.hpp"
#include "bench/measure/metrics.hpp"
#include "bench/run/param_overrides.hpp"
#include "bench/run/runner.hpp"
#include "bench/scenario/scenario_generator.hpp"
#include "bench/scenario/scenario_loader.hpp"

namespace smoothbench {
namespace {

// A quarter circle of the parameter `radius` from the start: κ = 1/radius exactly.
class ArcSolver : public Solver {
 public:
  ArcSolver() {
    specs_.push_back(
        ParamSpec::real("radius", 1.0, ParamRange::openClosed(0.0, 100.0), "arc radius, m"));
    specs_.push_back(ParamSpec::choice("turn", {"left", "right"}, "left", "turn direction"));
  }
  std::string_view name() const override { return "test-arc"; }
  std::string_view description() const override { return "test-only arc"; }
  const std::vector<ParamSpec>& parameters() const override { return specs_; }
  SolverCapabilities capabilities() const override {
    SolverCapabilities can;
    can.minimizes = "nothing: a quarter circle of the given radius, for the tests";
    return can;
  }

 protected:
  Result solveImpl(const Problem& problem, const ParamValues& params) const override {
    const double r = params.real("radius");
    ArcSegment arc;
    arc.center = problem.start.position;
    arc.center[1] += r;
    arc.radius = r;
    arc.start_angle = -M_PI / 2;
    arc.sweep = M_PI / 2;
    Result result;
    result.status = SolveStatus::kOk;
    result.message = "";
    result.path = Path{problem.dim, {arc}};
    return result;
  }

 private:
  std::vector<ParamSpec> specs_;
};

std::vector<Problem> scenarios(int count) {
  std::vector<Problem> problems;
  for (int i = 0; i < count; ++i) {
    const auto scenario = generateScenario("random-2d", 11, i);
    problems.push_back(*parseScenario(scenario->json_text, scenario->name));
  }
  return problems;
}

class ParamOverridesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    registerBuiltinSolvers(registry_);
    ASSERT_TRUE(registry_.add(std::make_unique<ArcSolver>()).ok());
    options_.repetitions = 0;
  }
  SolverRegistry registry_;
  RunOptions options_;
};

TEST_F(ParamOverridesTest, SetReplacesTheParameterInTheScenarioRowsOfItsSolverNotInTables) {
  TableDefinition table;
  table.id = "t";
  table.title = "test table";
  auto problems = scenarios(2);
  // Scenario 0 made to be met by the radius-2 arc of row A (the harness checks the poses, and
  // row B derives from A only when A is ok); the other rows keep their metrics whatever the poses.
  problems[0].start.yaw_deg = 0.0;
  problems[0].goal.position = problems[0].start.position;
  problems[0].goal.position[0] += 2.0;
  problems[0].goal.position[1] += 2.0;
  problems[0].goal.yaw_deg = 90.0;
  problems[0].goal.speed.reset();
  problems[0].waypoints.clear();
  table.scenarios = {problems[0].name};
  table.columns = {"max_curvature"};
  TableRowDefinition a;
  a.label = "A";
  a.solver = "test-arc";
  a.params = {{"radius", 2.0}};
  TableRowDefinition b;  // derives radius = κ(A) = 0.5
  b.label = "B";
  b.solver = "test-arc";
  b.derived = {{"radius", {"A", "max_curvature", "identity"}}};
  table.rows = {a, b};
  options_.tables = {table};
  options_.solvers = {"test-arc"};
  ASSERT_TRUE(addParamOverride(registry_, "test-arc.radius=4", options_).ok());
  ASSERT_TRUE(addParamOverride(registry_, "test-arc.turn=right", options_).ok());
  ASSERT_TRUE(addParamOverride(registry_, "test-arc.radius=5", options_).ok());  // the last wins
  const auto output = runBench(registry_, problems, options_);
  ASSERT_TRUE(output.ok()) << output.error();
  // Scenario 0: scenario[0] with the --set values, then the table's A and B as defined.
  ASSERT_EQ(output->rows.size(), 3u + 1u);
  const std::vector<std::string> params = {"radius=5;turn=right", "radius=2", "radius=0.5",
                                           "radius=5;turn=right"};
  const std::vector<double> radius = {5.0, 2.0, 0.5, 5.0};
  for (std::size_t i = 0; i < output->rows.size(); ++i) {
    const auto& row = output->rows[i];
    EXPECT_EQ(row.params, params[i]);
    ASSERT_TRUE(row.metrics.has_value()) << row.message;
    EXPECT_NEAR(row.metrics->max_curvature, 1.0 / radius[i], 1e-15);
  }
  EXPECT_EQ(output->rows[0].setting, "scenario[0]");
  EXPECT_EQ(output->rows[2].setting, "t:B");
}

TEST_F(ParamOverridesTest, SweepAddsOneRowPerValueAfterTheScenarioSettings) {
  options_.solvers = {"test-arc"};
  ASSERT_TRUE(addParamSweep(registry_, "test-arc.radius=0.5,2,1,8", options_).ok());
  const auto output = runBench(registry_, scenarios(2), options_);
  ASSERT_TRUE(output.ok()) << output.error();
  // Per scenario: scenario[0] (no parameter given: radius 1), then 0.5, 2, 1, 8. The value 1 is
  // a row of its own: its params text "radius=1" differs from the scenario setting's "".
  ASSERT_EQ(output->rows.size(), 2u * 5u);
  const std::vector<double> radii = {1.0, 0.5, 2.0, 1.0, 8.0};
  for (std::size_t i = 0; i < output->rows.size(); ++i) {
    const auto& row = output->rows[i];
    const double r = radii[i % 5];
    EXPECT_EQ(row.params, i % 5 == 0 ? "" : "radius=" + formatNumber(r)) << i;
    EXPECT_EQ(row.setting, i % 5 == 0 ? "scenario[0]" : "sweep:radius=" + formatNumber(r));
    ASSERT_TRUE(row.metrics.has_value());
    EXPECT_NEAR(row.metrics->max_curvature, 1.0 / r, 1e-15);
  }
}

TEST_F(ParamOverridesTest, CompositeSweepRowsEqualADirectSolveWithTheSameParameters) {
  options_.solvers = {"composite"};
  ASSERT_TRUE(addParamOverride(registry_, "composite.w3=0.01", options_).ok());
  ASSERT_TRUE(addParamSweep(registry_, "composite.w1=0.25,3", options_).ok());
  const auto problems = scenarios(1);
  const auto output = runBench(registry_, problems, options_);
  ASSERT_TRUE(output.ok()) << output.error();
  // The 4 weight settings of a generated scenario, each with w3 = 0.01, then the sweep on the
  // first one (w1 = 1, w2 = 0).
  ASSERT_EQ(output->rows.size(), 4u + 2u);
  EXPECT_EQ(output->rows[0].params, "w1=1;w2=0;w3=0.01");
  EXPECT_EQ(output->rows[3].params, "w1=0;w2=1;w3=0.01");
  EXPECT_EQ(output->rows[4].params, "w1=0.25;w2=0;w3=0.01");
  EXPECT_EQ(output->rows[5].params, "w1=3;w2=0;w3=0.01");
  const Solver& composite = *registry_.find("composite");
  for (std::size_t i = 0; i < output->rows.size(); ++i) {
    const auto& row = output->rows[i];
    ASSERT_EQ(row.status, "ok") << row.message;
    auto setting = parseParams(row.params);
    auto values = resolveParams(composite.parameters(), *setting);
    ASSERT_TRUE(values.ok());
    const Result direct = composite.solve(problems[0], *values);
    ASSERT_TRUE(direct.ok()) << direct.message;
    const PathMetrics metrics = computeMetrics(direct.path, problems[0]);
    EXPECT_EQ(row.metrics->length, metrics.length) << row.params;
    EXPECT_EQ(row.metrics->max_curvature, metrics.max_curvature) << row.params;
  }
  // w1 = 0.25 and w1 = 3 with the same w2, w3 give different curves (the sweep did something).
  EXPECT_NE(output->rows[4].metrics->length, output->rows[5].metrics->length);
}

TEST_F(ParamOverridesTest, BadTextsAreRefusedWithAMessageNamingTheProblem) {
  struct Case {
    const char* text;
    const char* expected;
  };
  for (const Case& c :
       {Case{"w1=0.2", "must have the form SOLVER.PARAM=VALUE"},
        Case{"composite.=0.2", "must have the form"}, Case{".w1=0.2", "must have the form"},
        Case{"composite.w1", "must have the form"},
        Case{"nosuch.w1=0.2", "solver 'nosuch': unknown, the solvers are: composite"},
        Case{"composite.w9=1", "parameter 'w9': unknown; known parameters:"},
        Case{"composite.w1=-1", "parameter 'w1' = -1: must be in [0, "},
        Case{"composite.w1=abc", "parameter 'w1' = 'abc': must be a number"},
        Case{"test-arc.turn=up", "parameter 'turn'"}}) {
    RunOptions options;
    const Status status = addParamOverride(registry_, c.text, options);
    ASSERT_FALSE(status.ok()) << c.text;
    EXPECT_NE(status.error().find(std::string("--set '") + c.text + "'"), std::string::npos)
        << status.error();
    EXPECT_NE(status.error().find(c.expected), std::string::npos) << status.error();
    EXPECT_TRUE(options.overrides.empty());
  }
  for (const Case& c :
       {Case{"composite.w1=0.1,,0.3", "an empty value"}, Case{"composite.w1=", "an empty value"},
        Case{"composite.w1=0.1,-2", "parameter 'w1' = -2: must be in [0, "},
        Case{"test-arc.radius=1,0", "parameter 'radius' = 0: must be in (0, 100]"},
        Case{"composite=1", "must have the form SOLVER.PARAM=a,b,c"}}) {
    RunOptions options;
    const Status status = addParamSweep(registry_, c.text, options);
    ASSERT_FALSE(status.ok()) << c.text;
    EXPECT_NE(status.error().find(std::string("--sweep '") + c.text + "'"), std::string::npos)
        << status.error();
    EXPECT_NE(status.error().find(c.expected), std::string::npos) << status.error();
    EXPECT_TRUE(options.sweeps.empty());
  }
  // A solver that is not selected cannot be set or swept.
  options_.solvers = {"test-arc"};
  ASSERT_TRUE(addParamSweep(registry_, "composite.w1=0.5", options_).ok());
  const auto output = runBench(registry_, scenarios(1), options_);
  ASSERT_FALSE(output.ok());
  EXPECT_NE(output.error().find("--sweep for solver 'composite': that solver is not selected"),
            std::string::npos)
      << output.error();
}

// withOverrides on a setting that already has the parameter (a scenario's composite weights): the
// --set value replaces it; a parameter the setting lacks is added; other solvers keep theirs.
TEST(WithOverrides, ReplacesAParameterTheSettingHasAndAddsOneItLacks) {
  ParamOverrides overrides;
  overrides["composite"]["w1"] = 0.7;
  overrides["composite"]["w3"] = 0.2;
  const ParamSettings scenario{{"w1", 0.0}, {"w2", 1.0}};
  EXPECT_EQ(withOverrides(overrides, "composite", scenario),
            (ParamSettings{{"w1", 0.7}, {"w2", 1.0}, {"w3", 0.2}}));
  EXPECT_EQ(withOverrides(overrides, "dubins", {{"radius", 2.0}}),
            (ParamSettings{{"radius", 2.0}}));
}

// Issue 23 item 4.8: START:STOP:STEP values (0.1 steps land on 0.3, not 0.30000000000000004),
// --complement's w2 = 1 − w1 at each point, the tables the sweep is run as (no "sweep:" rows),
// and a run of them: each point's row has w1 + w2 = 1 and a frontier row at its κmax.
TEST_F(ParamOverridesTest, ARangeSweepWithAComplementRunsAsTables) {
  ASSERT_TRUE(addParamSweep(registry_, "composite.w1=0:1:0.1", options_).ok());
  ASSERT_EQ(options_.sweeps.size(), 1u);
  ASSERT_EQ(options_.sweeps[0].values.size(), 11u);
  EXPECT_EQ(std::get<double>(options_.sweeps[0].values[3]), 0.3);
  EXPECT_EQ(std::get<double>(options_.sweeps[0].values[10]), 1.0);
  ASSERT_TRUE(addSweepComplement(registry_, "composite.w2", options_).ok());
  EXPECT_EQ(options_.sweeps[0].complement, "w2");
  const auto problems = scenarios(1);
  const auto tables = complementedSweepTables(options_, {problems[0].name}, true);
  ASSERT_EQ(tables.size(), 2u);
  EXPECT_EQ(tables[0].id, "cli-sweep");
  EXPECT_EQ(tables[0].kind, "sweep");
  EXPECT_EQ(tables[1].id, "cli-frontier");
  EXPECT_EQ(tables[1].kind, "distance");
  ASSERT_EQ(tables[0].rows.size(), 22u);  // 11 points, 11 frontier rows
  EXPECT_EQ(tables[0].rows[3].params, (ParamSettings{{"w1", 0.3}, {"w2", 0.7}}));
  EXPECT_EQ(tables[0].rows[14].solver, "bounded-curvature");
  EXPECT_FALSE(tables[0].rows[14].series.empty());
  EXPECT_EQ(tables[0].rows[14].derived.at("kappa_max").from_row, tables[0].rows[3].label);
  EXPECT_EQ(complementedSweepTables(options_, {problems[0].name}, false).size(), 1u);

  // A run of two points.
  RunOptions options;
  options.repetitions = 0;
  options.solvers = {"composite", "bounded-curvature"};
  ASSERT_TRUE(addParamSweep(registry_, "composite.w1=0.25:0.75:0.5", options).ok());
  ASSERT_TRUE(addSweepComplement(registry_, "composite.w2", options).ok());
  options.tables = complementedSweepTables(options, {problems[0].name}, true);
  const auto output = runBench(registry_, problems, options);
  ASSERT_TRUE(output.ok()) << output.error();
  std::size_t points = 0, frontier = 0;
  for (const auto& row : output->rows) {
    EXPECT_FALSE(row.setting.starts_with("sweep:")) << row.setting;
    if (row.setting.starts_with("cli-sweep:composite")) {
      ++points;
      auto params = parseParams(row.params);
      ASSERT_TRUE(params.ok());
      EXPECT_DOUBLE_EQ(std::get<double>(params->at("w1")) + std::get<double>(params->at("w2")),
                       1.0);
    }
    if (row.setting.starts_with("cli-sweep:Frontier")) ++frontier;
  }
  EXPECT_EQ(points, 2u);
  EXPECT_EQ(frontier, 2u);
}

TEST_F(ParamOverridesTest, BadRangesAndComplementsAreRefusedNamingTheFlagValueAndRule) {
  for (const std::string& text :
       std::vector<std::string>{"composite.w1=1:0:0.1", "composite.w1=0:1:0", "composite.w1=0:1",
                                "composite.w1=a:1:0.1", "composite.w1=0:1e9:1e-9"}) {
    RunOptions options;
    const auto status = addParamSweep(registry_, text, options);
    ASSERT_FALSE(status.ok()) << text;
    EXPECT_NE(status.error().find("--sweep '" + text + "': a range must be START:STOP:STEP"),
              std::string::npos)
        << status.error();
  }
  RunOptions options;
  auto status = addSweepComplement(registry_, "composite.w2", options);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().find("--complement 'composite.w2': needs exactly one --sweep"),
            std::string::npos)
      << status.error();
  ASSERT_TRUE(addParamSweep(registry_, "composite.w1=0,1.5", options).ok());
  status = addSweepComplement(registry_, "composite.w2", options);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().find("at w1 = 1.5, w2 = 1 − 1.5 = -0.5 is out of range"),
            std::string::npos)
      << status.error();
  status = addSweepComplement(registry_, "nosuch.w2", options);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().find("solver 'nosuch': unknown"), std::string::npos) << status.error();
  status = addSweepComplement(registry_, "composite.w2=1", options);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().find("must have the form SOLVER.PARAM2"), std::string::npos)
      << status.error();
  EXPECT_TRUE(options.sweeps[0].complement.empty());
}

}  // namespace
}  // namespace smoothbench
