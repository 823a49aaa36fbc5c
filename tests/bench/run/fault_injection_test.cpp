// Fault injection: test-only solvers (registered here, never in the built-in list) that segfault,
// abort, exit, hang, allocate without bound, throw, return NaN or a path of the wrong dimension.
// An isolated run over a small corpus survives each with the expected status row, and every other
// row is the row an in-process run gives; a crash while a row is timed changes only that row.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mman.h>
#include <cmath>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <thread>

#include "baselines/builtin_solvers.hpp"
#include "bench/results/result_schema.hpp"
#include "bench/results/results_io.hpp"
#include "bench/run/runner.hpp"
#include "bench/run/worker_pool.hpp"
#include "bench/scenario/scenario_generator.hpp"
#include "bench/scenario/scenario_loader.hpp"
#include "support/temp_dir.hpp"

// Under AddressSanitizer a segfault is reported by the sanitizer, which then exits (status
// crashed, message "exited with code 1"), and memory is limited by resident size only.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

namespace smoothbench {
namespace {

class FaultSolver : public Solver {
 public:
  using Body = std::function<Result(const Problem&)>;
  FaultSolver(std::string name, Body body) : name_(std::move(name)), body_(std::move(body)) {}
  std::string_view name() const override { return name_; }
  std::string_view description() const override { return "test-only faulty solver"; }
  const std::vector<ParamSpec>& parameters() const override { return specs_; }
  SolverCapabilities capabilities() const override {
    SolverCapabilities can;
    can.minimizes = "nothing: a test-only solver that fails on purpose";
    return can;
  }

 protected:
  Result solveImpl(const Problem& problem, const ParamValues&) const override {
    return body_(problem);
  }

 private:
  std::string name_;
  Body body_;
  std::vector<ParamSpec> specs_;
};

// A straight segment from start to goal: a measurable ok answer.
Result lineResult(const Problem& problem) {
  Result result;
  result.status = SolveStatus::kOk;
  result.path = Path{problem.dim, {LineSegment{problem.start.position, problem.goal.position}}};
  return result;
}

Result bezierResult(ControlPoints points, int dim) {
  Result result;
  result.status = SolveStatus::kOk;
  result.path = Path{dim, {BezierSegment{BezierCurve(std::move(points))}}};
  return result;
}

// A real invalid access (a write to a page mapped without access), not a raised signal.
[[noreturn]] void segfault() {
  void* page = ::mmap(nullptr, 4096, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  *static_cast<volatile int*>(page) = 1;
  std::abort();  // not reached
}

// Keeps allocating and touching 8 MiB blocks (up to 128 GiB, then gives up with an error).
Result allocateWithoutBound() {
  constexpr std::size_t kBlock = std::size_t{8} << 20;
  std::vector<std::unique_ptr<char[]>> blocks;
  volatile char sink = 0;
  for (int i = 0; i < 16384; ++i) {
    blocks.emplace_back(new char[kBlock]);  // uninitialized: touched once, by memset
    std::memset(blocks.back().get(), i & 0x7f, kBlock);
    sink = static_cast<char>(sink + blocks.back()[kBlock / 2]);
  }
  Result result;
  result.status = SolveStatus::kInternalError;
  result.message = "allocated 128 GiB without running out";
  return result;
}

void add(SolverRegistry& registry, const std::string& name, FaultSolver::Body body) {
  ASSERT_TRUE(registry.add(std::make_unique<FaultSolver>(name, std::move(body))).ok());
}

void addFaultySolvers(SolverRegistry& registry) {
  add(registry, "fault-line", [](const Problem& p) { return lineResult(p); });
  add(registry, "fault-segfault", [](const Problem&) -> Result { segfault(); });
  add(registry, "fault-abort", [](const Problem&) -> Result { std::abort(); });
  add(registry, "fault-exit", [](const Problem&) -> Result { std::exit(3); });
  add(registry, "fault-hang", [](const Problem&) -> Result {
    for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
  });
  add(registry, "fault-allocate", [](const Problem&) { return allocateWithoutBound(); });
  add(registry, "fault-throw",
      [](const Problem&) -> Result { throw std::runtime_error("deliberate failure"); });
  add(registry, "fault-nan", [](const Problem& p) {
    ControlPoints points(4, p.dim);
    points.setConstant(std::numeric_limits<double>::quiet_NaN());
    return bezierResult(points, p.dim);
  });
  add(registry, "fault-wrong-dim", [](const Problem& p) {
    // The other dimension (ControlPoints holds at most kMaxDim = 3 columns: p.dim + 1 would
    // overflow its storage in 3D, which Eigen asserts only in builds without NDEBUG).
    ControlPoints points(3, p.dim == 2 ? 3 : 2);
    points.setZero();
    points(2, 0) = 1.0;
    return bezierResult(points, p.dim);
  });
}

std::vector<Problem> smallCorpus() {
  std::vector<Problem> problems;
  for (const auto& [family, index] :
       {std::pair{"random-2d", 0}, std::pair{"random-2d", 1}, std::pair{"random-3d", 0}}) {
    const auto scenario = generateScenario(family, 7, index);
    auto problem = parseScenario(scenario->json_text, scenario->name);
    EXPECT_TRUE(problem.ok()) << problem.error();
    // Headings along the chord, so that the straight line of lineResult meets the poses (the
    // harness checks them: bench/measure/constraint_check.hpp).
    const Point chord = problem->goal.position - problem->start.position;
    const double yaw = std::atan2(chord(1), chord(0)) * 180.0 / M_PI;
    const double pitch = problem->dim == 3
                             ? std::atan2(chord(2), std::hypot(chord(0), chord(1))) * 180.0 / M_PI
                             : 0.0;
    for (Pose* pose : {&problem->start, &problem->goal}) {
      pose->yaw_deg = yaw;
      pose->pitch_deg = pitch;
    }
    problems.push_back(std::move(*problem));
  }
  return problems;
}

// The rows of `solvers`, each as its results.json line without the timing columns.
std::vector<std::string> rowsOf(const std::vector<ResultRow>& rows,
                                const std::vector<std::string>& solvers) {
  std::vector<std::string> lines;
  for (ResultRow row : rows) {
    if (std::find(solvers.begin(), solvers.end(), row.solver) == solvers.end()) continue;
    row.clearTiming();
    lines.push_back(formatResultRowJson(row));
  }
  return lines;
}

// Solvers that do not take their process down: they run in process too.
const std::vector<std::string> kSurvivable = {"composite",   "dubins",    "fault-line",
                                              "fault-throw", "fault-nan", "fault-wrong-dim"};

// Compares two row lists line by line, reporting the first few differing lines only.
void expectSameRows(const std::vector<std::string>& actual,
                    const std::vector<std::string>& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  int reported = 0;
  for (std::size_t i = 0; i < actual.size() && reported < 3; ++i) {
    if (actual[i] == expected[i]) continue;
    ++reported;
    ADD_FAILURE() << "row " << i << " differs:\n  " << actual[i] << "\nexpected\n  " << expected[i];
  }
}

struct ExpectedFault {
  std::string solver;
  std::string status;
  std::string message_part;
};

class FaultInjectionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    registerBuiltinSolvers(registry_);
    addFaultySolvers(registry_);
  }
  SolverRegistry registry_;
};

TEST_F(FaultInjectionTest, AnIsolatedRunSurvivesEveryFaultAndTheOtherRowsAreUnchanged) {
  const auto corpus = smallCorpus();
  RunOptions in_process;
  in_process.repetitions = 0;
  in_process.solvers = kSurvivable;
  const auto reference = runBench(registry_, corpus, in_process);
  ASSERT_TRUE(reference.ok()) << reference.error();

  RunOptions isolated;
  isolated.repetitions = 0;
  isolated.isolate = true;
  isolated.jobs = 2;
  isolated.solve_timeout_s = 60.0;  // the hang has its own test, with a short limit
  // The test program itself takes ~25 MiB of address space (a sanitizer's shadow memory more).
  isolated.solve_memory_mb = kSanitized ? 512 : 128;
  const std::vector<ExpectedFault> faults = {
      {"fault-segfault", "crashed", "killed by SIGSEGV (Segmentation fault)"},
      {"fault-abort", "crashed", "killed by SIGABRT (Aborted)"},
      {"fault-exit", "crashed", "exited with code 3"},
      {"fault-allocate", "memory_limit", kSanitized ? "512 MiB" : "128 MiB"},
  };
  isolated.solvers = kSurvivable;
  for (const auto& fault : faults) isolated.solvers.push_back(fault.solver);
  const auto start = std::chrono::steady_clock::now();
  const auto output = runBench(registry_, corpus, isolated);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(output.ok()) << output.error();  // the run completes: `run` exits 0 with these rows

  // Every survivable row is the in-process row, byte for byte in results.json form.
  expectSameRows(rowsOf(output->rows, kSurvivable), rowsOf(reference->rows, kSurvivable));
  std::size_t fault_rows = 0;
  for (const auto& fault : faults) {
    for (const auto& row : output->rows) {
      if (row.solver != fault.solver) continue;
      ++fault_rows;
      EXPECT_EQ(row.status, fault.status) << row.solver << ": " << row.message;
      if (!(kSanitized && row.solver == "fault-segfault")) {
        EXPECT_NE(row.message.find(fault.message_part), std::string::npos)
            << row.solver << ": " << row.message;
      }
      EXPECT_FALSE(row.metrics.has_value());
      EXPECT_TRUE(row.path.empty());
      EXPECT_FALSE(row.params.empty() && row.setting.empty());
      EXPECT_EQ(row.dim, row.scenario.rfind("random-3d", 0) == 0 ? 3 : 2);
    }
  }
  EXPECT_EQ(fault_rows, faults.size() * corpus.size());
  EXPECT_EQ(output->rows.size(), reference->rows.size() + fault_rows);
  EXPECT_LT(seconds, 30.0);  // no fault waited for the time limit
  // The known statuses include the new ones.
  for (const auto& fault : faults) {
    bool documented = false;
    for (const auto& status : resultStatuses()) documented |= status.name == fault.status;
    EXPECT_TRUE(documented) << fault.status;
  }
}

TEST_F(FaultInjectionTest, AHangingSolveIsKilledAtTheTimeLimit) {
  const auto corpus = smallCorpus();
  RunOptions options;
  options.repetitions = 0;
  options.isolate = true;
  options.jobs = 2;
  options.solve_timeout_s = 0.5;
  options.solvers = {"fault-line", "fault-hang"};
  const auto start = std::chrono::steady_clock::now();
  const auto output = runBench(registry_, corpus, options);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(output.ok()) << output.error();
  ASSERT_EQ(output->rows.size(), 2 * corpus.size());
  for (const auto& row : output->rows) {
    if (row.solver == "fault-line") {
      EXPECT_EQ(row.status, "ok");
    } else {
      EXPECT_EQ(row.status, "time_limit");
      EXPECT_NE(row.message.find("killed after the time limit of 0.5 s (--solve-timeout)"),
                std::string::npos)
          << row.message;
    }
  }
  // Three hangs of 0.5 s on two workers: at least 1 s, and not much more.
  EXPECT_GE(seconds, 1.0);
  EXPECT_LT(seconds, 10.0);
}

TEST_F(FaultInjectionTest, ACrashOrHangWhileTimedChangesOnlyThatRow) {
  // Ok in the quality pass (the first solve of each scenario, in any process), then crashes: a
  // marker file per scenario remembers the first solve across worker processes.
  testing::ScopedTempDir markers;
  const std::filesystem::path dir = markers.path();
  add(registry_, "fault-crash-when-timed", [dir](const Problem& p) {
    const auto marker = dir / p.name;
    if (std::filesystem::exists(marker)) segfault();
    std::ofstream(marker) << "solved once";
    return lineResult(p);
  });
  add(registry_, "fault-hang-when-timed", [dir](const Problem& p) {
    const auto marker = dir / ("hang-" + p.name);
    if (std::filesystem::exists(marker)) {
      for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
    }
    std::ofstream(marker) << "solved once";
    return lineResult(p);
  });
  const auto corpus = smallCorpus();
  RunOptions options;
  options.isolate = true;
  options.repetitions = 3;
  options.min_time_ms = 0.1;
  options.solve_timeout_s = 0.5;
  options.solvers = {"fault-line", "fault-crash-when-timed", "fault-hang-when-timed"};
  const auto output = runBench(registry_, corpus, options);
  ASSERT_TRUE(output.ok()) << output.error();
  ASSERT_EQ(output->rows.size(), 3 * corpus.size());
  for (const auto& row : output->rows) {
    if (row.solver == "fault-line") {
      EXPECT_EQ(row.status, "ok");
      EXPECT_GE(row.repetitions, 3);
      ASSERT_TRUE(row.time_median_us.has_value());
      EXPECT_GT(*row.time_median_us, 0.0);
      EXPECT_LE(*row.time_min_us, *row.time_median_us);
      ASSERT_TRUE(row.metrics.has_value());
    } else if (row.solver == "fault-hang-when-timed") {
      EXPECT_EQ(row.status, "time_limit");
      EXPECT_NE(row.message.find("time limit of 0.5 s (--solve-timeout) for one batch"),
                std::string::npos)
          << row.message;
      EXPECT_FALSE(row.metrics.has_value());
      EXPECT_EQ(row.repetitions, 0);
    } else {
      EXPECT_EQ(row.status, "crashed");
      if (!kSanitized) {
        EXPECT_NE(row.message.find("SIGSEGV"), std::string::npos) << row.message;
      }
      EXPECT_NE(row.message.find("while being timed"), std::string::npos) << row.message;
      EXPECT_FALSE(row.metrics.has_value());
      EXPECT_FALSE(row.time_median_us.has_value());
      EXPECT_EQ(row.repetitions, 0);
    }
  }
  for (const auto& problem : corpus) {
    const double distance = (problem.goal.position - problem.start.position).norm();
    for (const auto& row : output->rows) {
      if (row.scenario == problem.name && row.solver == "fault-line") {
        EXPECT_NEAR(row.metrics->length, distance, 1e-12 * distance);
      }
    }
  }
}

TEST_F(FaultInjectionTest, IsolatedRunsOfOrdinarySolversMatchInProcessRunsForAnyJobs) {
  const auto corpus = smallCorpus();
  RunOptions options;
  options.repetitions = 0;
  options.solvers = kSurvivable;
  const auto in_process = runBench(registry_, corpus, options);
  options.isolate = true;
  const auto one = runBench(registry_, corpus, options);
  options.jobs = 3;
  const auto three = runBench(registry_, corpus, options);
  ASSERT_TRUE(in_process.ok() && one.ok() && three.ok());
  expectSameRows(rowsOf(one->rows, kSurvivable), rowsOf(in_process->rows, kSurvivable));
  expectSameRows(rowsOf(three->rows, kSurvivable), rowsOf(in_process->rows, kSurvivable));
}

TEST(WorkerPool, SignalsAreNamed) {
  EXPECT_EQ(describeSignal(SIGSEGV).rfind("SIGSEGV (", 0), 0u) << describeSignal(SIGSEGV);
  EXPECT_EQ(describeSignal(SIGABRT).rfind("SIGABRT (", 0), 0u);
  EXPECT_EQ(describeSignal(77), "signal 77");
}

}  // namespace
}  // namespace smoothbench
