// The runner: failure rows from deliberately broken test-only solvers, a complete run, work-list
// order and deduplication, derived table parameters, --jobs and --shard invariance, timing (rows
// interleaved, even-count medians), progress counted in rows, and the one measuring function.
// Expected row counts and derived values are computed here from the registry and geometry (an
// arc of radius r has curvature 1/r), not read from the runner.
#include "bench/run/runner.hpp"
#include "baselines/builtin_solvers.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "bench/results/result_merge.hpp"
#include "bench/results/results_io.hpp"
#include "bench/run/measure_result.hpp"
#include "bench/scenario/scenario_generator.hpp"
#include "bench/scenario/scenario_loader.hpp"

namespace smoothbench {
namespace {

// A solver of the tests: name, one optional "radius" parameter, and a body.
class TestSolver : public Solver {
 public:
  using Body = std::function<Result(const Problem&, const ParamValues&)>;
  TestSolver(std::string name, Body body) : name_(std::move(name)), body_(std::move(body)) {
    specs_.push_back(
        ParamSpec::real("radius", 1.0, ParamRange::openClosed(0.0, 100.0), "arc radius, m"));
  }
  std::string_view name() const override { return name_; }
  std::string_view description() const override { return "test-only solver"; }
  const std::vector<ParamSpec>& parameters() const override { return specs_; }
  SolverCapabilities capabilities() const override {
    SolverCapabilities can;
    can.minimizes = "nothing: a test-only solver that returns what its body makes";
    can.thread_safe = thread_safe_;
    return can;
  }

 protected:
  Result solveImpl(const Problem& problem, const ParamValues& params) const override {
    return body_(problem, params);
  }

 private:
  std::string name_;
  Body body_;
  std::vector<ParamSpec> specs_;

 protected:
  bool thread_safe_ = true;  // ExclusiveSolver sets false
};

// A full circle of the given radius, starting at the problem's start tangent to its heading (the
// yaw, in the xy plane): it meets the poses exactly when the goal is the start pose at pitch 0
// (circleScenarios), and misses the goal elsewhere.
Path arcPath(const Problem& problem, double radius) {
  const double yaw = problem.start.yaw_deg * M_PI / 180.0;
  ArcSegment arc;
  arc.center = problem.start.position;
  arc.center[0] -= radius * std::sin(yaw);
  arc.center[1] += radius * std::cos(yaw);
  arc.radius = radius;
  arc.start_angle = yaw - M_PI / 2;
  arc.sweep = 2 * M_PI;
  return Path{problem.dim, {arc}};
}

Result okResult(Path path) {
  Result result;
  result.status = SolveStatus::kOk;
  result.message = "";
  result.path = std::move(path);
  result.summary.iterations = 3;
  result.diagnostics.set("word", std::string("arc"));
  return result;
}

void addTestSolvers(SolverRegistry& registry) {
  ASSERT_TRUE(
      registry
          .add(std::make_unique<TestSolver>("test-throws",
                                            [](const Problem&, const ParamValues&) -> Result {
                                              throw std::runtime_error("deliberate failure");
                                            }))
          .ok());
  ASSERT_TRUE(registry
                  .add(std::make_unique<TestSolver>(
                      "test-nan",
                      [](const Problem& problem, const ParamValues&) {
                        ControlPoints points(4, problem.dim);
                        points.setConstant(std::numeric_limits<double>::quiet_NaN());
                        return okResult(Path{problem.dim, {BezierSegment{BezierCurve(points)}}});
                      }))
                  .ok());
  ASSERT_TRUE(registry
                  .add(std::make_unique<TestSolver>(
                      "test-wrong-dim",
                      [](const Problem& problem, const ParamValues&) {
                        ControlPoints points(2, problem.dim == 2 ? 3 : 2);
                        points.setZero();
                        points(1, 0) = 1.0;
                        return okResult(Path{problem.dim, {BezierSegment{BezierCurve(points)}}});
                      }))
                  .ok());
  ASSERT_TRUE(registry
                  .add(std::make_unique<TestSolver>(
                      "test-arc",
                      [](const Problem& problem, const ParamValues& params) {
                        return okResult(arcPath(problem, params.real("radius")));
                      }))
                  .ok());
}

std::vector<Problem> generatedScenarios(int count_2d, int count_3d, int first_index = 0) {
  std::vector<Problem> problems;
  for (int i = 0; i < count_2d + count_3d; ++i) {
    const bool planar = i < count_2d;
    const auto scenario = generateScenario(planar ? "random-2d" : "random-3d", 5,
                                           first_index + (planar ? i : i - count_2d));
    auto problem = parseScenario(scenario->json_text, scenario->name);
    EXPECT_TRUE(problem.ok()) << problem.error();
    problems.push_back(std::move(*problem));
  }
  return problems;
}

// 2D scenarios whose goal is the start pose (speeds given, as the rule for coincident ends
// asks), so that the circles of arcPath meet them: what the tests of the runner's mechanics use.
std::vector<Problem> circleScenarios(int count) {
  std::vector<Problem> problems;
  for (int i = 0; i < count; ++i) {
    const std::string pose = fmt::format(
        "{{\"position\": [{}, {}], \"yaw_deg\": {}, \"speed\": 1}}", i, 0.5 * i, 17 * i);
    const std::string json =
        fmt::format("{{\"name\": \"circle-{:02}\", \"degree\": 6, \"start\": {}, \"goal\": {}}}", i,
                    pose, pose);
    auto problem = parseScenario(json, "circle");
    EXPECT_TRUE(problem.ok()) << problem.error();
    problems.push_back(std::move(*problem));
  }
  return problems;
}

// The built-in solvers that answer in milliseconds on every generated scenario, plus the test
// solvers. (exact-length may run into its 3000-iteration limit, ~10 s, on random scenarios; it is
// in the full-registry test only, on scenarios where it converges quickly.)
const std::vector<std::string> kFastSolvers = {"composite",      "exact-bending", "dubins",
                                               "ph-quintic",     "test-throws",   "test-nan",
                                               "test-wrong-dim", "test-arc"};

std::string qualityCsv(std::vector<ResultRow> rows) {
  for (auto& row : rows) {
    row.clearTiming();
  }
  ResultSet set;
  set.rows = rows;
  return formatResultsCsv(rows) + formatResultsJson(set);
}

class RunnerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    registerBuiltinSolvers(registry_);
    addTestSolvers(registry_);
  }
  SolverRegistry registry_;
};

TEST_F(RunnerTest, BrokenSolversGiveFailureRowsAndTheRunIsComplete) {
  // Every registered solver; scenarios 4 and 5 of seed 5, where every built-in one is quick.
  const auto scenarios = generatedScenarios(2, 2, 4);
  RunOptions options;
  options.repetitions = 0;
  const auto output = runBench(registry_, scenarios, options);
  ASSERT_TRUE(output.ok()) << output.error();
  std::size_t expected_rows = 0;
  for (const auto& problem : scenarios) {
    for (const Solver* solver : registry_.all()) {
      // Settings are distinct per solver here (generated weights), so no row is deduplicated.
      expected_rows += solver->scenarioSettings(problem).size();
    }
  }
  ASSERT_EQ(output->rows.size(), expected_rows);
  int throws = 0, nans = 0, wrong_dims = 0, arcs = 0;
  for (const auto& row : output->rows) {
    EXPECT_FALSE(row.status.empty());
    if (row.solver == "test-throws") {
      ++throws;
      EXPECT_EQ(row.status, "internal_error");
      EXPECT_NE(row.message.find("deliberate failure"), std::string::npos) << row.message;
      EXPECT_FALSE(row.metrics.has_value());
    } else if (row.solver == "test-nan") {
      ++nans;
      EXPECT_EQ(row.status, "error");
      EXPECT_NE(row.message.find("non-finite"), std::string::npos) << row.message;
      EXPECT_FALSE(row.metrics.has_value());
      EXPECT_EQ(row.summary.iterations, 3);  // the solver's facts are kept on a failure row
    } else if (row.solver == "test-wrong-dim") {
      ++wrong_dims;
      EXPECT_EQ(row.status, "error");
      EXPECT_NE(row.message.find("dim"), std::string::npos) << row.message;
    } else if (row.solver == "test-arc") {
      ++arcs;
      // A full circle back to the start, on scenarios whose goal is elsewhere: said ok, misses
      // the goal, so not ok; the metrics are kept to show how far off it is.
      ASSERT_EQ(row.status, "constraint_violation") << row.message;
      EXPECT_EQ(
          row.message.find("test-arc reported ok but the path misses: goal position misses by "),
          0u)
          << row.message;
      // Circle of radius 1: length 2π, curvature 1, bending energy κ²·L = 2π.
      ASSERT_TRUE(row.metrics.has_value());
      EXPECT_NEAR(row.metrics->length, 2 * M_PI, 1e-12);
      EXPECT_NEAR(row.metrics->max_curvature, 1.0, 1e-12);
      EXPECT_NEAR(row.metrics->bending_energy, 2 * M_PI, 1e-9);
      // The goal error is the distance from the start to the goal (the circle ends at the start).
      const Problem& problem = row.scenario == scenarios[0].name   ? scenarios[0]
                               : row.scenario == scenarios[1].name ? scenarios[1]
                               : row.scenario == scenarios[2].name ? scenarios[2]
                                                                   : scenarios[3];
      EXPECT_NEAR(row.metrics->goal_position_error,
                  (problem.goal.position - problem.start.position).norm(), 1e-12);
      EXPECT_FALSE(row.metrics->e1.has_value());  // not defined for arcs
      EXPECT_EQ(row.summary.iterations, 3);
      ASSERT_EQ(row.diagnostics.entries().size(), 1u);
      EXPECT_EQ(std::get<std::string>(*row.diagnostics.find("word")), "arc");
      EXPECT_EQ(row.path.segments.size(), 1u);
    }
  }
  EXPECT_EQ(throws, 4);
  EXPECT_EQ(nans, 4);
  EXPECT_EQ(wrong_dims, 4);
  EXPECT_EQ(arcs, 4);
}

TEST_F(RunnerTest, AMetricThatCannotBeResolvedGivesInaccurateMetricWithTheValuesKept) {
  // A cubic whose speed dips to 1.8e−13 of its hodograph scale at t = ½ (a near-cusp too narrow
  // for the metrics, see bench/metrics.hpp) and the exact cusp δ = 0 (κ = ∫κ² ds = +inf, exact).
  const auto cubic = [](double delta) {
    ControlPoints p(4, 2);
    p << 0, 0, 1, 1, 0, 1, 1 + delta, 0;
    return p;
  };
  for (const auto& [name, delta] : {std::pair{"test-near-cusp", 1e-12}, {"test-cusp", 0.0}}) {
    ASSERT_TRUE(registry_
                    .add(std::make_unique<TestSolver>(
                        name,
                        [cubic, delta = delta](const Problem&, const ParamValues&) {
                          return okResult(Path{2, {BezierSegment{BezierCurve(cubic(delta))}}});
                        }))
                    .ok());
  }
  RunOptions options;
  options.repetitions = 0;
  options.solvers = {"test-near-cusp", "test-cusp"};
  // The poses of the cubic (δ = 0): p0 = (0, 0) towards p1 = (1, 1), p3 = (1, 0) from
  // p2 = (0, 1), speeds 3·√2; δ = 1e−12 moves the goal by far less than the tolerance.
  const std::string cubic_poses =
      "{\"name\": \"cubic\", \"degree\": 3, \"start\": {\"position\": [0, 0], \"yaw_deg\": 45, "
      "\"speed\": " +
      formatNumber(3 * std::sqrt(2.0)) +
      "}, \"goal\": {\"position\": [1, 0], \"yaw_deg\": -45, \"speed\": " +
      formatNumber(3 * std::sqrt(2.0)) + "}}";
  const auto problem = parseScenario(cubic_poses, "cubic");
  ASSERT_TRUE(problem.ok()) << problem.error();
  const auto output = runBench(registry_, {*problem}, options);
  ASSERT_TRUE(output.ok()) << output.error();
  ASSERT_EQ(output->rows.size(), 2u);
  const ResultRow& near_cusp = output->rows[0];
  EXPECT_EQ(near_cusp.status, "inaccurate_metric");
  EXPECT_NE(near_cusp.message.find("max_curvature = "), std::string::npos) << near_cusp.message;
  EXPECT_NE(near_cusp.message.find("near-cusp at t = 0.5"), std::string::npos) << near_cusp.message;
  ASSERT_TRUE(near_cusp.metrics.has_value());
  EXPECT_GT(near_cusp.metrics->max_curvature, 1e24);  // ~|P''|/|P'|² = 6/(7.5e−13)²
  // The length is accurate and kept: 2√2 − 1 for the δ → 0 limit, to within ~1e−12.
  EXPECT_NEAR(near_cusp.metrics->length, 2 * std::sqrt(2.0) - 1, 1e-9);
  const ResultRow& cusp = output->rows[1];
  EXPECT_EQ(cusp.status, "ok") << cusp.message;
  ASSERT_TRUE(cusp.metrics.has_value());
  EXPECT_TRUE(std::isinf(cusp.metrics->max_curvature));
  EXPECT_TRUE(std::isinf(cusp.metrics->bending_energy));
}

TEST_F(RunnerTest, OrderIsScenarioNameThenSolverRegistrationThenSetting) {
  auto scenarios = generatedScenarios(3, 0);
  std::swap(scenarios[0], scenarios[2]);  // input order must not matter
  RunOptions options;
  options.repetitions = 0;
  options.solvers = {"test-arc", "composite"};  // given order must not matter either
  const auto output = runBench(registry_, scenarios, options);
  ASSERT_TRUE(output.ok()) << output.error();
  // composite is registered first: per scenario its 4 weight settings, then test-arc's one.
  ASSERT_EQ(output->rows.size(), 3u * 5u);
  for (std::size_t i = 0; i < output->rows.size(); ++i) {
    const auto& row = output->rows[i];
    EXPECT_EQ(row.scenario, "random-2d-s5-000" + std::to_string(i / 5));
    EXPECT_EQ(row.solver, i % 5 < 4 ? "composite" : "test-arc");
    EXPECT_EQ(row.setting, "scenario[" + std::to_string(i % 5 < 4 ? i % 5 : 0) + "]");
  }
  EXPECT_EQ(output->rows[0].params, "w1=1;w2=0");
  EXPECT_EQ(output->rows[3].params, "w1=0;w2=1");
}

TEST_F(RunnerTest, UnknownSolverAndBadOptionsAreErrors) {
  RunOptions options;
  options.solvers = {"no-such-solver"};
  const auto unknown = runBench(registry_, generatedScenarios(1, 0), options);
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().find("'no-such-solver'"), std::string::npos);
  EXPECT_NE(unknown.error().find("test-arc"), std::string::npos);
  int k = 0, n = 0;
  EXPECT_TRUE(parseShard("2/3", k, n).ok());
  EXPECT_EQ(k, 2);
  EXPECT_EQ(n, 3);
  for (const char* bad : {"0/2", "3/2", "1", "a/b", "1/0", "1/2x", "/2"}) {
    EXPECT_FALSE(parseShard(bad, k, n).ok()) << bad;
  }
}

TEST_F(RunnerTest, DerivedTableRowsRunAfterTheirSourceAndDuplicatesRunOnce) {
  const auto scenarios = circleScenarios(2);
  TableDefinition table;
  table.id = "t";
  table.title = "test table";
  table.scenarios = {scenarios[1].name, "not-in-corpus"};
  table.columns = {"length"};
  const auto row = [](std::string label, std::string solver, ParamSettings params,
                      std::map<std::string, DerivedParam> derived = {}) {
    TableRowDefinition definition;
    definition.label = std::move(label);
    definition.solver = std::move(solver);
    definition.params = std::move(params);
    definition.derived = std::move(derived);
    return definition;
  };
  // Listed before its source on purpose: the runner orders by dependency, not by listing.
  table.rows.push_back(row("B", "test-arc", {}, {{"radius", {"A", "max_curvature", "identity"}}}));
  table.rows.push_back(row("A", "test-arc", {{"radius", 2.0}}));
  table.rows.push_back(
      row("C", "test-arc", {}, {{"radius", {"A", "max_curvature", "reciprocal"}}}));
  table.rows.push_back(row("E", "test-throws", {}));
  table.rows.push_back(row("D", "test-arc", {}, {{"radius", {"E", "length", "identity"}}}));
  RunOptions options;
  options.repetitions = 0;
  options.solvers = {"test-arc", "test-throws"};
  options.tables = {table};
  const auto output = runBench(registry_, scenarios, options);
  ASSERT_TRUE(output.ok()) << output.error();
  std::vector<const ResultRow*> rows;
  for (const auto& r : output->rows) {
    if (r.scenario == scenarios[1].name) rows.push_back(&r);
  }
  // test-throws: scenario[0] (E is its duplicate); test-arc: scenario[0], A, then B and D.
  // C derives radius 1/κ(A) = 2, the same setting as A, so it is not run again.
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0]->solver, "test-throws");
  EXPECT_EQ(rows[0]->setting, "scenario[0]");
  EXPECT_EQ(rows[1]->setting, "scenario[0]");
  EXPECT_EQ(rows[2]->setting, "t:A");
  EXPECT_EQ(rows[2]->params, "radius=2");
  EXPECT_NEAR(rows[2]->metrics->max_curvature, 0.5, 1e-15);
  EXPECT_EQ(rows[3]->setting, "t:B");
  EXPECT_EQ(rows[3]->params, "radius=" + formatNumber(rows[2]->metrics->max_curvature));
  EXPECT_NEAR(rows[3]->metrics->max_curvature, 2.0, 1e-12);
  EXPECT_EQ(rows[4]->setting, "t:D");
  EXPECT_EQ(rows[4]->status, "error");
  EXPECT_EQ(rows[4]->params, "radius=unresolved");
  EXPECT_FALSE(rows[4]->message.empty());
  // The other scenario is not in the table: only the scenario settings.
  EXPECT_EQ(output->rows.size() - rows.size(), 2u);
  ASSERT_EQ(output->notes.size(), 1u);
  EXPECT_NE(output->notes[0].find("not-in-corpus"), std::string::npos);

  // Without test-throws selected, D (which depends on E) is not run, and a note says so.
  options.solvers = {"test-arc"};
  const auto partial = runBench(registry_, scenarios, options);
  ASSERT_TRUE(partial.ok()) << partial.error();
  for (const auto& r : partial->rows) EXPECT_NE(r.setting, "t:D");
  EXPECT_EQ(partial->notes.size(), 3u);  // the missing scenario, rows E and D
}

TEST_F(RunnerTest, JobsDoNotChangeTheResultsAndRunsAreDeterministic) {
  const auto scenarios = generatedScenarios(6, 3);
  RunOptions options;
  options.repetitions = 0;
  options.solvers = kFastSolvers;
  const auto serial = runBench(registry_, scenarios, options);
  const auto again = runBench(registry_, scenarios, options);
  options.jobs = 2;
  const auto parallel = runBench(registry_, scenarios, options);
  options.jobs = 5;
  const auto many = runBench(registry_, scenarios, options);
  ASSERT_TRUE(serial.ok() && again.ok() && parallel.ok() && many.ok());
  EXPECT_EQ(qualityCsv(serial->rows), qualityCsv(again->rows));
  EXPECT_EQ(qualityCsv(serial->rows), qualityCsv(parallel->rows));
  EXPECT_EQ(qualityCsv(serial->rows), qualityCsv(many->rows));
}

// A solver that refuses concurrent solves, and notices if it gets them anyway.
class ExclusiveSolver : public TestSolver {
 public:
  explicit ExclusiveSolver(std::atomic<int>& overlaps)
      : TestSolver("test-exclusive",
                   [this](const Problem& problem, const ParamValues&) {
                     if (active_.fetch_add(1) != 0) overlaps_.fetch_add(1);
                     const auto until =
                         std::chrono::steady_clock::now() + std::chrono::milliseconds(2);
                     while (std::chrono::steady_clock::now() < until) {
                     }
                     active_.fetch_sub(1);
                     return okResult(arcPath(problem, 1.0));
                   }),
        overlaps_(overlaps) {
    thread_safe_ = false;
  }

 private:
  std::atomic<int> active_{0};
  std::atomic<int>& overlaps_;
};

TEST_F(RunnerTest, SolverThatForbidsConcurrencyNeverRunsTwiceAtOnce) {
  std::atomic<int> overlaps{0};
  SolverRegistry registry;
  addTestSolvers(registry);
  ASSERT_TRUE(registry.add(std::make_unique<ExclusiveSolver>(overlaps)).ok());
  RunOptions options;
  options.repetitions = 0;
  options.jobs = 4;
  options.solvers = {"test-exclusive", "test-arc"};
  const auto scenarios = circleScenarios(12);
  const auto output = runBench(registry, scenarios, options);
  ASSERT_TRUE(output.ok());
  EXPECT_EQ(overlaps.load(), 0);
  ASSERT_EQ(output->rows.size(), 24u);
  for (const auto& row : output->rows) EXPECT_EQ(row.status, "ok") << row.message;
  options.jobs = 1;
  EXPECT_EQ(qualityCsv(runBench(registry, scenarios, options)->rows), qualityCsv(output->rows));
}

TEST_F(RunnerTest, ShardsMergedEqualTheUnshardedRun) {
  const auto scenarios = generatedScenarios(5, 2);
  RunOptions options;
  options.repetitions = 0;
  options.solvers = kFastSolvers;
  const auto whole = runBench(registry_, scenarios, options);
  ASSERT_TRUE(whole.ok());
  std::vector<ResultSet> shards;
  for (int k = 1; k <= 2; ++k) {
    options.shard_index = k;
    options.shard_count = 2;
    const auto shard = runBench(registry_, scenarios, options);
    ASSERT_TRUE(shard.ok());
    ASSERT_FALSE(shard->rows.empty());
    ResultSet set;
    set.header.corpus_version = "sha256:test";
    set.header.shard = std::to_string(k) + "/2";
    set.rows = shard->rows;
    shards.push_back(std::move(set));
  }
  EXPECT_EQ(shards[0].rows.size() + shards[1].rows.size(), whole->rows.size());
  // Shard 2 first: merge order must not matter.
  const auto merged = mergeShards({shards[1], shards[0]}, "merge");
  ASSERT_TRUE(merged.ok()) << merged.error();
  EXPECT_EQ(merged->header.shard, "");
  EXPECT_EQ(qualityCsv(merged->rows), qualityCsv(whole->rows));

  // Shards that do not belong together are refused.
  EXPECT_FALSE(mergeShards({shards[0]}, "merge").ok());  // 2/2 missing
  EXPECT_FALSE(mergeShards({shards[0], shards[0]}, "merge").ok());
  ResultSet other = shards[1];
  other.header.corpus_version = "sha256:other";
  const auto mismatch = mergeShards({shards[0], other}, "merge");
  ASSERT_FALSE(mismatch.ok());
  EXPECT_NE(mismatch.error().find("corpus_version"), std::string::npos);
}

TEST_F(RunnerTest, TimingMeasuresOkRowsOnly) {
  SolverRegistry registry;
  addTestSolvers(registry);
  // Busy for 200 µs per solve: the median can only be above that.
  ASSERT_TRUE(
      registry
          .add(std::make_unique<TestSolver>("test-busy",
                                            [](const Problem& problem, const ParamValues&) {
                                              const auto until = std::chrono::steady_clock::now() +
                                                                 std::chrono::microseconds(200);
                                              while (std::chrono::steady_clock::now() < until) {
                                              }
                                              return okResult(arcPath(problem, 1.0));
                                            }))
          .ok());
  RunOptions options;
  options.repetitions = 3;
  options.min_time_ms = 2.0;
  options.solvers = {"test-busy", "test-throws", "test-arc"};
  const auto output = runBench(registry, circleScenarios(1), options);
  ASSERT_TRUE(output.ok());
  ASSERT_EQ(output->rows.size(), 3u);
  for (const auto& row : output->rows) {
    if (row.status != "ok") {
      EXPECT_FALSE(row.time_median_us.has_value());
      EXPECT_EQ(row.repetitions, 0);
      continue;
    }
    ASSERT_TRUE(row.time_median_us && row.time_min_us && row.time_max_us);
    EXPECT_LE(*row.time_min_us, *row.time_median_us);
    EXPECT_LE(*row.time_median_us, *row.time_max_us);
    EXPECT_GE(row.repetitions, 3);
    if (row.solver == "test-busy") {
      EXPECT_GE(*row.time_min_us, 200.0);
      // 2 ms of samples of ≥ 200 µs: at least 3 samples (the repetitions), at most ~10.
      EXPECT_LE(row.repetitions, 11);
    }
  }
  // A solve far below a microsecond is batched, so its samples reach the 2 ms minimum in many
  // calls and its per-solve median stays far below 20 µs — in an optimized build. Under the
  // sanitizers the trivial solve with its Result costs ~80 µs (measured, at any load), so there
  // it is compared with the busy solver's 200 µs instead.
  const auto timed = [&](const std::string& solver) {
    for (const auto& row : output->rows) {
      if (row.solver == solver) return row.time_median_us.value_or(-1.0);
    }
    return -1.0;
  };
  EXPECT_GT(timed("test-arc"), 0.0);
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  constexpr bool kSanitized = true;
#elif defined(__has_feature)
  constexpr bool kSanitized = __has_feature(address_sanitizer) || __has_feature(thread_sanitizer);
#else
  constexpr bool kSanitized = false;
#endif
  EXPECT_LT(timed("test-arc"), kSanitized ? timed("test-busy") : 20.0);
  options.repetitions = 0;
  const auto quality = runBench(registry, circleScenarios(1), options);
  ASSERT_TRUE(quality.ok());
  for (const auto& row : quality->rows) {
    EXPECT_FALSE(row.time_median_us.has_value());
    EXPECT_EQ(row.repetitions, 0);
  }
}

// A solver that records, in a shared log, every solve it is asked for.
class LoggingSolver : public TestSolver {
 public:
  LoggingSolver(std::string name, std::vector<std::string>& log)
      : TestSolver(std::move(name),
                   [this](const Problem& problem, const ParamValues&) {
                     log_.push_back(std::string(this->name()));
                     const auto until =
                         std::chrono::steady_clock::now() + std::chrono::microseconds(100);
                     while (std::chrono::steady_clock::now() < until) {
                     }
                     return okResult(arcPath(problem, 1.0));
                   }),
        log_(log) {}

 private:
  std::vector<std::string>& log_;
};

TEST_F(RunnerTest, TimingInterleavesTheRows) {
  std::vector<std::string> log;
  SolverRegistry registry;
  ASSERT_TRUE(registry.add(std::make_unique<LoggingSolver>("test-a", log)).ok());
  ASSERT_TRUE(registry.add(std::make_unique<LoggingSolver>("test-b", log)).ok());
  RunOptions options;
  options.repetitions = 6;
  options.min_time_ms = 0.0;
  const auto output = runBench(registry, circleScenarios(1), options);
  ASSERT_TRUE(output.ok()) << output.error();
  ASSERT_EQ(output->rows.size(), 2u);
  for (const auto& row : output->rows) EXPECT_EQ(row.repetitions, 6) << row.solver;
  // Each solve takes >= 100 µs, so batches are single solves: 1 quality solve, 1 calibration
  // solve and 6 samples per row. Row after row would switch solvers 3 times (a, b | a..., b...);
  // one sample of each row per round switches at every solve of the rounds.
  ASSERT_EQ(log.size(), 2u * (1 + 1 + 6));
  int switches = 0;
  for (std::size_t i = 1; i < log.size(); ++i) switches += log[i] != log[i - 1] ? 1 : 0;
  EXPECT_GE(switches, 2 * 6) << ::testing::PrintToString(log);
}

TEST(TimingSamples, MedianOfAnEvenCountIsTheMeanOfTheMiddleTwo) {
  const SolveTiming even = summarizeSamples({4.0, 1.0, 3.0, 2.0});
  EXPECT_EQ(even.median_us, 2.5);
  EXPECT_EQ(even.min_us, 1.0);
  EXPECT_EQ(even.max_us, 4.0);
  EXPECT_EQ(even.samples, 4);
  const SolveTiming odd = summarizeSamples({5.0, 1.0, 3.0});
  EXPECT_EQ(odd.median_us, 3.0);
  EXPECT_EQ(summarizeSamples({7.0, 9.0}).median_us, 8.0);
}

TEST_F(RunnerTest, ProgressCountsResultRowsLikeTheFinalSummary) {
  // A table row that repeats a scenario setting (a duplicate known from the start) and a derived
  // row that turns out to equal another table row (dropped only once its level runs).
  const auto scenarios = circleScenarios(2);
  TableDefinition table;
  table.id = "t";
  table.title = "t";
  table.scenarios = {scenarios[0].name};
  table.columns = {"length"};
  TableRowDefinition same;
  same.label = "same";
  same.solver = "test-arc";
  TableRowDefinition radius_one;
  radius_one.label = "radius one";
  radius_one.solver = "test-arc";
  radius_one.params = {{"radius", 1.0}};
  TableRowDefinition derived;
  derived.label = "derived";
  derived.solver = "test-arc";
  derived.derived["radius"] = {"same", "max_curvature", "reciprocal"};  // 1/1: "radius one"
  table.rows = {same, radius_one, derived};
  RunOptions options;
  options.solvers = {"test-arc", "test-throws"};
  options.tables = {table};
  options.repetitions = 1;
  options.min_time_ms = 0.0;
  struct Call {
    std::string phase;
    std::size_t done, total;
  };
  std::vector<Call> calls;
  const auto output = runBench(registry_, scenarios, options,
                               [&](std::string_view phase, std::size_t done, std::size_t total) {
                                 calls.push_back({std::string(phase), done, total});
                               });
  ASSERT_TRUE(output.ok()) << output.error();
  // test-arc and test-throws on each scenario, and "radius one" on the first.
  ASSERT_EQ(output->rows.size(), 5u);
  std::size_t ok_rows = 0;
  for (const auto& row : output->rows) ok_rows += row.status == "ok" ? 1 : 0;
  std::vector<Call> quality, timing;
  for (const auto& call : calls) (call.phase == "quality" ? quality : timing).push_back(call);
  ASSERT_FALSE(quality.empty());
  for (std::size_t i = 0; i < quality.size(); ++i) {
    EXPECT_LE(quality[i].done, quality[i].total);
    if (i > 0) {
      EXPECT_GE(quality[i].done, quality[i - 1].done);
    }
  }
  EXPECT_EQ(quality.front().total, 6u);  // before the derived row turned out a duplicate
  EXPECT_EQ(quality.back().done, output->rows.size());
  EXPECT_EQ(quality.back().total, output->rows.size());
  ASSERT_EQ(timing.size(), ok_rows + 1);  // the pass's start (0 done), then each row
  EXPECT_EQ(timing.front().done, 0u);
  EXPECT_EQ(quality.front().done, 0u);
  EXPECT_EQ(timing.back().done, ok_rows);
  EXPECT_EQ(timing.back().total, ok_rows);
}

// Timing on with several quality threads: under ThreadSanitizer (the tsan preset) this must run
// without a report; anywhere, the rows equal the serial run's.
TEST_F(RunnerTest, ParallelQualityPassWithTimingMatchesTheSerialRun) {
  const auto scenarios = generatedScenarios(3, 1);
  RunOptions options;
  options.solvers = {"composite", "dubins", "test-arc", "test-throws", "test-nan"};
  options.repetitions = 2;
  options.min_time_ms = 0.0;
  options.jobs = 2;
  const auto parallel = runBench(registry_, scenarios, options);
  options.jobs = 1;
  const auto serial = runBench(registry_, scenarios, options);
  ASSERT_TRUE(parallel.ok() && serial.ok());
  EXPECT_EQ(qualityCsv(parallel->rows), qualityCsv(serial->rows));
  for (const auto& row : parallel->rows) {
    EXPECT_EQ(row.time_median_us.has_value(), row.status == "ok") << row.solver;
    if (row.status == "ok") {
      EXPECT_GE(row.repetitions, 2);
    }
  }
}

Problem arcProblem() {
  return circleScenarios(2).back();
}

TEST_F(RunnerTest, MeasuringASolveJudgesThePathAndFillsTheSummary) {
  const Problem problem = arcProblem();
  const Solver& arc = *registry_.find("test-arc");
  const auto identity = [&] { return identityRow(arc, problem, "radius=1", "label"); };

  // An ok answer: measured; the summary is the solver's, the diagnostics kept beside it.
  Result good = okResult(arcPath(problem, 1.0));
  good.summary.evaluations = 9;
  good.summary.objective = 0.75;
  good.diagnostics.set("evaluations", std::int64_t{1});  // a diagnostics key is not the summary
  ResultRow row = measureResult(problem, good, identity());
  ASSERT_EQ(row.status, "ok") << row.message;
  ASSERT_TRUE(row.metrics.has_value());
  EXPECT_EQ(row.metrics->length, computeMetrics(good.path, problem).length);
  EXPECT_EQ(row.summary.iterations, 3);
  EXPECT_EQ(row.summary.evaluations, 9);
  EXPECT_EQ(row.summary.objective, 0.75);
  EXPECT_EQ(row.setting, "label");
  EXPECT_EQ(row.dim, problem.dim);

  // The summary as the solver filled it.
  good.summary.iterations = 2;
  good.summary.path_kind = PathKind::kAnswer;
  row = measureResult(problem, good, identity());
  EXPECT_EQ(row.summary.iterations, 2);
  EXPECT_EQ(row.summary.path_kind, PathKind::kAnswer);

  // "ok" with a path that cannot be an answer: an error row without metrics, path kept.
  Result empty = okResult(Path{problem.dim, {}});
  row = measureResult(problem, empty, identity());
  EXPECT_EQ(row.status, "error");
  EXPECT_NE(row.message.find("test-arc reported ok but the path has no segment"), std::string::npos)
      << row.message;
  EXPECT_FALSE(row.metrics.has_value());
  Path zero_radius = arcPath(problem, 1.0);
  std::get<ArcSegment>(zero_radius.segments[0]).radius = 0.0;
  row = measureResult(problem, okResult(zero_radius), identity());
  EXPECT_EQ(row.status, "error");
  EXPECT_NE(row.message.find("has radius 0"), std::string::npos) << row.message;

  // An ok answer that misses a pose: not ok, the errors in the message, the metrics kept. The
  // circle scenario's scale is its end speed, 1 m: a start 1e−3 m off is a violation, 3e−10 m
  // (within the 1e−9 tolerance) is not.
  for (const double shift : {1e-3, 3e-10}) {
    Path off = arcPath(problem, 1.0);
    std::get<ArcSegment>(off.segments[0]).center[0] += shift;
    row = measureResult(problem, okResult(off), identity());
    ASSERT_TRUE(row.metrics.has_value());
    EXPECT_NEAR(row.metrics->start_position_error, shift, 1e-15);
    if (shift > 1e-9) {
      EXPECT_EQ(row.status, "constraint_violation");
      EXPECT_EQ(row.message,
                "test-arc reported ok but the path misses: start position misses by 0.001 m "
                "(tolerance 1e-09 m); goal position misses by 0.001 m (tolerance 1e-09 m)");
    } else {
      EXPECT_EQ(row.status, "ok") << row.message;
    }
  }
  // The same path from `solve`'s side: a heading 1e−5 rad off is a violation, the solver's own
  // message kept after the errors.
  Path turned = arcPath(problem, 1.0);
  std::get<ArcSegment>(turned.segments[0]).start_angle += 1e-5;
  Result turned_result = okResult(turned);
  turned_result.message = "mine";
  row = measureResult(problem, turned_result, identity());
  EXPECT_EQ(row.status, "constraint_violation");
  EXPECT_NE(row.message.find("start heading misses by 0.000572958 deg (tolerance 1e-06 rad)"),
            std::string::npos)
      << row.message;
  EXPECT_NE(row.message.find("(solver message: mine)"), std::string::npos) << row.message;

  // A failure is recorded as returned, path (a last iterate) included, and not measured.
  Result failed = Result::failure(SolveStatus::kNotConverged, "stopped");
  failed.path = arcPath(problem, 1.0);
  failed.summary.path_kind = PathKind::kLastIterate;
  row = measureResult(problem, failed, identity());
  EXPECT_EQ(row.status, "not_converged");
  EXPECT_EQ(row.message, "stopped");
  EXPECT_FALSE(row.metrics.has_value());
  EXPECT_EQ(row.path.segments.size(), 1u);
  EXPECT_EQ(row.summary.path_kind, PathKind::kLastIterate);
}

TEST(ResultMerge, RefusesTwoShardsHoldingTheSameScenario) {
  ResultSet first, second;
  first.header.corpus_version = second.header.corpus_version = "sha256:x";
  first.header.shard = "1/2";
  second.header.shard = "2/2";
  ResultRow row;
  row.scenario = "shared";
  row.solver = "composite";
  row.status = "ok";
  first.rows = {row};
  second.rows = {row};
  second.rows[0].solver = "dubins";  // even with other solvers: a scenario belongs to one shard
  const auto merged = mergeShards({first, second}, "merge");
  ASSERT_FALSE(merged.ok());
  EXPECT_NE(merged.error().find("scenario 'shared' is in shard 1/2 and in shard 2/2"),
            std::string::npos)
      << merged.error();
  second.rows[0].scenario = "other";
  EXPECT_TRUE(mergeShards({first, second}, "merge").ok());
}

}  // namespace
}  // namespace smoothbench
