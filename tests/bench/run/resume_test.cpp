// Resume: a run killed with SIGKILL midway (in a forked child) keeps its finished rows in the
// journal, and resuming it ends with the results of an uninterrupted run (timings aside), each row
// journaled once; a journal of another corpus or other options is refused; a partial last line is
// ignored; `smoothbench run` stopped by SIGINT exits 130 (SIGTERM 143) with its journal intact and
// `--resume` completes it.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "baselines/builtin_solvers.hpp"
#include "bench/results/results_io.hpp"
#include "bench/run/run_journal.hpp"
#include "bench/run/runner.hpp"
#include "bench/scenario/scenario_generator.hpp"
#include "bench/scenario/scenario_loader.hpp"
#include "support/temp_dir.hpp"

namespace smoothbench {
namespace {

// A measurable answer that takes a while (so a run can be killed midway).
class SlowLineSolver : public Solver {
 public:
  std::string_view name() const override { return "test-slow-line"; }
  std::string_view description() const override { return "test-only: a line, slowly"; }
  const std::vector<ParamSpec>& parameters() const override { return specs_; }
  SolverCapabilities capabilities() const override {
    SolverCapabilities can;
    can.minimizes = "nothing: a test-only solver that sleeps, then joins start and goal";
    return can;
  }

 protected:
  Result solveImpl(const Problem& problem, const ParamValues&) const override {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    Result result;
    result.status = SolveStatus::kOk;
    result.path = Path{problem.dim, {LineSegment{problem.start.position, problem.goal.position}}};
    return result;
  }

 private:
  std::vector<ParamSpec> specs_;
};

std::vector<Problem> corpus(int count) {
  std::vector<Problem> problems;
  for (int i = 0; i < count; ++i) {
    const auto scenario = generateScenario("random-2d", 11, i);
    auto problem = parseScenario(scenario->json_text, scenario->name);
    EXPECT_TRUE(problem.ok()) << problem.error();
    problems.push_back(std::move(*problem));
  }
  return problems;
}

std::size_t lineCount(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::size_t lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  return lines;
}

std::vector<std::string> withoutTimings(const std::vector<ResultRow>& rows) {
  std::vector<std::string> lines;
  for (ResultRow row : rows) {
    row.clearTiming();
    lines.push_back(formatResultRowJson(row));
  }
  return lines;
}

// Polls until `file` has at least `lines` lines; false after `seconds`.
bool waitForLines(const std::filesystem::path& file, std::size_t lines, double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    if (lineCount(file) >= lines) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

const JournalIdentity kIdentity{"sha256:test-corpus", "solvers=test; repetitions=2"};

class ResumeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    registerBuiltinSolvers(registry_);
    ASSERT_TRUE(registry_.add(std::make_unique<SlowLineSolver>()).ok());
    options_.solvers = {"composite", "dubins", "test-slow-line"};
    options_.repetitions = 2;
    options_.min_time_ms = 0.05;
    options_.isolate = true;
    options_.jobs = 2;
  }
  SolverRegistry registry_;
  RunOptions options_;
};

TEST_F(ResumeTest, ARunKilledMidwayResumesToTheResultsOfAnUninterruptedRun) {
  const auto problems = corpus(6);
  const auto reference = runBench(registry_, problems, options_);
  ASSERT_TRUE(reference.ok()) << reference.error();
  const std::size_t total = reference->rows.size();  // 6 × (4 composite + dubins + slow line)
  ASSERT_EQ(total, 36u);

  testing::ScopedTempDir dir;
  const auto file = dir / std::string(kJournalFileName);
  std::fflush(nullptr);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    auto journal = RunJournal::create(file, kIdentity);
    if (!journal) ::_exit(2);
    const auto output = runBench(
        registry_, problems, options_, {},
        [&](std::string_view phase, const ResultRow& row) { journal->append(phase, row); });
    ::_exit(output.ok() ? 0 : 1);
  }
  // Header + 10 rows, then SIGKILL: nothing of the run gets to clean up.
  const bool midway = waitForLines(file, 11, 60.0);
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(midway) << "the run never journaled 10 rows";
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);

  ResumedRows resumed;
  auto journal = RunJournal::resume(file, kIdentity, resumed);
  ASSERT_TRUE(journal.ok()) << journal.error();
  EXPECT_GE(resumed.quality.size(), 10u);
  EXPECT_LT(resumed.quality.size(), total) << "the kill came after the quality pass";
  const std::size_t journaled = resumed.quality.size();

  RunOptions again = options_;
  again.resumed = &resumed;
  const auto output =
      runBench(registry_, problems, again, {},
               [&](std::string_view phase, const ResultRow& row) { journal->append(phase, row); });
  ASSERT_TRUE(output.ok()) << output.error();
  EXPECT_FALSE(output->interrupted);
  EXPECT_EQ(withoutTimings(output->rows), withoutTimings(reference->rows));
  for (const auto& row : output->rows) {
    if (row.status == "ok") {
      EXPECT_GE(row.repetitions, 2) << row.scenario << " " << row.solver;
    }
  }
  // Each row once in the journal: the journaled rows were taken, not solved again.
  ResumedRows all;
  ASSERT_TRUE(RunJournal::resume(file, kIdentity, all).ok());
  EXPECT_EQ(all.quality.size(), total);
  EXPECT_EQ(withoutTimings({all.quality.begin(), all.quality.begin() + journaled}),
            withoutTimings(resumed.quality));
  std::size_t ok_rows = 0;
  for (const auto& row : reference->rows) ok_rows += row.status == "ok" ? 1 : 0;
  EXPECT_EQ(all.timed.size(), ok_rows);
}

TEST(RunJournal, ADifferentCorpusOrOptionsOrNoJournalIsRefused) {
  testing::ScopedTempDir dir;
  const auto file = dir / std::string(kJournalFileName);
  ResumedRows rows;
  auto missing = RunJournal::resume(file, kIdentity, rows);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().find("nothing to resume"), std::string::npos) << missing.error();

  ASSERT_TRUE(RunJournal::create(file, kIdentity).ok());
  auto other_corpus = RunJournal::resume(file, {"sha256:other", kIdentity.options}, rows);
  ASSERT_FALSE(other_corpus.ok());
  EXPECT_NE(other_corpus.error().find("sha256:test-corpus"), std::string::npos);
  EXPECT_NE(other_corpus.error().find("sha256:other"), std::string::npos);
  auto other_options =
      RunJournal::resume(file, {kIdentity.corpus_version, "solvers=test; repetitions=3"}, rows);
  ASSERT_FALSE(other_options.ok());
  EXPECT_NE(other_options.error().find("repetitions=2"), std::string::npos);
  EXPECT_NE(other_options.error().find("repetitions=3"), std::string::npos);
}

TEST(RunJournal, APartialLastLineIsIgnoredAndAppendsStartOnANewLine) {
  testing::ScopedTempDir dir;
  const auto file = dir / std::string(kJournalFileName);
  ResultRow row;
  row.scenario = "s";
  row.solver = "composite";
  row.setting = "scenario[0]";
  row.status = "not_converged";
  row.message = "stopped";
  {
    auto journal = RunJournal::create(file, kIdentity);
    ASSERT_TRUE(journal.ok());
    ASSERT_TRUE(journal->append("quality", row));
  }
  std::ofstream(file, std::ios::app) << "{\"phase\":\"quality\",\"row\":{\"scen";  // cut short
  ResumedRows rows;
  {
    auto journal = RunJournal::resume(file, kIdentity, rows);
    ASSERT_TRUE(journal.ok()) << journal.error();
    ASSERT_EQ(rows.quality.size(), 1u);
    EXPECT_EQ(formatResultRowJson(rows.quality[0]), formatResultRowJson(row));
    row.setting = "scenario[1]";
    ASSERT_TRUE(journal->append("timing", row));
  }
  ResumedRows again;
  ASSERT_TRUE(RunJournal::resume(file, kIdentity, again).ok());
  EXPECT_EQ(again.quality.size(), 1u);
  ASSERT_EQ(again.timed.size(), 1u);
  EXPECT_EQ(again.timed[0].setting, "scenario[1]");
  EXPECT_EQ(lineCount(file), 3u);
}

// Runs the smoothbench CLI with `arguments` (stdout and stderr to `log`), without waiting.
pid_t startCli(const std::vector<std::string>& arguments, const std::filesystem::path& log) {
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  std::vector<char*> argv;
  std::string program = SMOOTHBENCH_CLI;
  argv.push_back(program.data());
  std::vector<std::string> copies = arguments;
  for (auto& argument : copies) argv.push_back(argument.data());
  argv.push_back(nullptr);
  std::FILE* out = std::freopen(log.c_str(), "w", stdout);
  if (out == nullptr || ::dup2(STDOUT_FILENO, STDERR_FILENO) < 0) ::_exit(127);
  ::execv(program.c_str(), argv.data());
  ::_exit(127);
}

int waitExitCode(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(RunCliResume, SigintStopsTheRunWithItsJournalAndResumeCompletesIt) {
  testing::ScopedTempDir dir;
  for (int i = 0; i < 10; ++i) {
    const auto scenario = generateScenario("random-2d", 13, i);
    dir.write("corpus/" + scenario->name + ".json", scenario->json_text);
  }
  const std::vector<std::string> common = {"run",
                                           "--corpus",
                                           (dir / "corpus").string(),
                                           "--solvers",
                                           "composite",
                                           "--no-tables",
                                           "--no-report",
                                           "--repetitions",
                                           "50",
                                           "--min-time-ms",
                                           "0",
                                           "--solve-timeout",
                                           "60"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> arguments = common;
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    return arguments;
  };
  const auto out = dir / "out";
  const auto journal = out / std::string(kJournalFileName);
  // 40 quality rows, then SIGINT during the timing pass.
  const pid_t run = startCli(with({"--out", out.string()}), dir / "run.log");
  const bool quality_done = waitForLines(journal, 41, 60.0);
  ::kill(run, SIGINT);
  const int code = waitExitCode(run);
  ASSERT_TRUE(quality_done) << readText(dir / "run.log");
  EXPECT_EQ(code, 130) << readText(dir / "run.log");
  EXPECT_NE(readText(dir / "run.log").find("stopped by SIGINT"), std::string::npos)
      << readText(dir / "run.log");
  EXPECT_FALSE(std::filesystem::exists(out / "results.json"));
  const std::size_t journal_lines = lineCount(journal);
  EXPECT_GE(journal_lines, 41u);

  // Other options: refused, the journal untouched.
  std::vector<std::string> other = with({"--out", out.string(), "--resume"});
  *std::find(other.begin(), other.end(), "50") = "49";  // --repetitions 49
  const pid_t refused = startCli(other, dir / "refused.log");
  EXPECT_EQ(waitExitCode(refused), 1);
  EXPECT_NE(readText(dir / "refused.log").find("cannot resume"), std::string::npos)
      << readText(dir / "refused.log");
  EXPECT_EQ(lineCount(journal), journal_lines);

  const pid_t resumed = startCli(with({"--out", out.string(), "--resume"}), dir / "resume.log");
  ASSERT_EQ(waitExitCode(resumed), 0) << readText(dir / "resume.log");
  EXPECT_FALSE(std::filesystem::exists(journal));  // the results are written: journal removed

  const pid_t whole = startCli(with({"--out", (dir / "whole").string()}), dir / "whole.log");
  ASSERT_EQ(waitExitCode(whole), 0) << readText(dir / "whole.log");
  const auto resumed_set = readResultSet(out);
  const auto whole_set = readResultSet(dir / "whole");
  ASSERT_TRUE(resumed_set.ok() && whole_set.ok());
  EXPECT_EQ(withoutTimings(resumed_set->rows), withoutTimings(whole_set->rows));
  ASSERT_EQ(resumed_set->rows.size(), 40u);
  for (const auto& row : resumed_set->rows) EXPECT_GE(row.repetitions, 50);

  // SIGTERM stops it the same way, with 128 + 15.
  const auto term_out = dir / "term";
  const pid_t terminated = startCli(with({"--out", term_out.string()}), dir / "term.log");
  const bool started = waitForLines(term_out / std::string(kJournalFileName), 2, 60.0);
  ::kill(terminated, SIGTERM);
  EXPECT_EQ(waitExitCode(terminated), 143) << readText(dir / "term.log");
  ASSERT_TRUE(started);
  EXPECT_NE(readText(dir / "term.log").find("stopped by SIGTERM"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(term_out / std::string(kJournalFileName)));
}

}  // namespace
}  // namespace smoothbench
