// Issue 23 item 4, "frictions mended", through the smoothbench executable: the periodic progress
// line of every pass (with an injected interval), a rerun into an unfinished run, an --out that is
// a file, a misspelled flag of every subcommand, duplicate scenario names, measure --free, the
// sweep along w1 + w2 = 1 (--complement), and the one summary note of absent tables.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "support/cli_fixture.hpp"

namespace smoothbench {
namespace {

namespace fs = std::filesystem;

const std::string kScenarios = std::string(SMOOTHBENCH_SOURCE_DIR) + "/data/scenarios/";

std::string quoted(const fs::path& path) {
  return fmt::format("'{}'", path.string());  // (GCC 12: a false -Wstringop-overflow on +)
}

void writeText(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::size_t countOf(const std::string& text, const std::string& part) {
  std::size_t count = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++count;
  return count;
}

class FrictionsCli : public testing::CliFixture {
 protected:
  FrictionsCli() : CliFixture("frictions") {}
  fs::path dir() const { return temp_.path(); }
};

// Item 1: with a short --progress-interval, lines while the quality pass and while the timing
// pass run (not only at their starts and ends), each with done/total, the pass's time, ETA and
// the scenario and solver at work; with the default interval (10 s) a run of a second or two
// prints none of them. (bounded-curvature on corpus-deg12 solves for about a second; the timing
// pass lasts 4 × 0.4 s at least.)
TEST_F(FrictionsCli, ProgressLinesComeEveryIntervalInEveryPass) {
  const std::regex running(
      R"(^smoothbench run: (quality|timing) [0-9]+/[0-9]+ rows( timed)?, [0-9]+ s, ETA ([0-9]+ s|[0-9]+ min [0-9]+ s|unknown), now ([a-z0-9-]+) / ([a-z-]+)$)");
  const auto runningLines = [&](const std::string& phase) {
    std::vector<std::string> kept;
    for (const auto& line : linesOf(err())) {
      std::smatch match;
      if (std::regex_match(line, match, running) && match[1] == phase) {
        kept.push_back(match[4].str() + " / " + match[5].str());
      }
    }
    return kept;
  };
  const std::string out =
      " --no-tables --no-report --progress always --out " + quoted(dir() / "out");
  ASSERT_EQ(
      smoothbench("run --corpus " + kScenarios + "corpus-deg12.json" +
                  " --solvers bounded-curvature --repetitions 0 --progress-interval 0.05" + out),
      0)
      << err();
  const auto quality = runningLines("quality");
  ASSERT_GE(quality.size(), 2u) << err();
  EXPECT_EQ(quality.front(), "corpus-deg12 / bounded-curvature") << err();

  const std::string timed = "run --corpus " + kScenarios + "ex-basic-2d-deg6.json" +
                            " --solvers composite,dubins --repetitions 1 --min-time-ms 400" + out;
  ASSERT_EQ(smoothbench(timed + " --progress-interval 0.05"), 0) << err();
  const auto timing = runningLines("timing");
  ASSERT_GE(timing.size(), 3u) << err();
  for (const auto& now : timing) {
    EXPECT_TRUE(now == "ex-basic-2d-deg6 / composite" || now == "ex-basic-2d-deg6 / dubins") << now;
  }
  // The timing pass's rows all finish in its last rounds: it estimates its time left itself.
  EXPECT_TRUE(std::regex_search(
      err(), std::regex(R"(timing 0/4 rows timed, [0-9]+ s, ETA [0-9]+ s, now )")))
      << err();
  EXPECT_NE(err().find("smoothbench run: timing 4/4 rows timed, done in "), std::string::npos)
      << err();
  ASSERT_EQ(smoothbench(timed), 0) << err();
  EXPECT_EQ(err().find(", now "), std::string::npos) << "10 s did not pass: " << err();
  EXPECT_NE(smoothbench(timed + " --progress-interval 0"), 0);
  EXPECT_NE(err().find("--progress-interval"), std::string::npos) << err();
}

// Item 2: a run into a directory that holds an unfinished run (its journal) refuses, naming
// --resume and --fresh, and keeps the journal; --fresh starts over; both at once is an error.
TEST_F(FrictionsCli, RerunIntoAnUnfinishedRunRefusesNamingResumeAndFresh) {
  const fs::path out = dir() / "out";
  const fs::path journal = out / "run-journal.jsonl";
  writeText(journal,
            "{\"smoothbench_journal\": 1, \"corpus_version\": \"x\", \"options\": \"y\"}\n");
  const std::string common = "run --corpus " + kScenarios + "ex-basic-2d-deg6.json" +
                             " --solvers dubins --no-tables --no-report --repetitions 0 "
                             "--progress never --out " +
                             quoted(out);
  EXPECT_EQ(smoothbench(common), 1);
  EXPECT_NE(err().find("unfinished run"), std::string::npos) << err();
  EXPECT_NE(err().find("--resume"), std::string::npos) << err();
  EXPECT_NE(err().find("--fresh"), std::string::npos) << err();
  EXPECT_NE(err().find(out.string()), std::string::npos) << err();
  EXPECT_TRUE(fs::exists(journal)) << "the journal must not be thrown away";
  EXPECT_FALSE(fs::exists(out / "results.csv"));
  EXPECT_EQ(smoothbench(common + " --fresh --resume"), 1);
  EXPECT_NE(err().find("--fresh"), std::string::npos) << err();
  EXPECT_TRUE(fs::exists(journal));
  ASSERT_EQ(smoothbench(common + " --fresh"), 0) << err();
  EXPECT_TRUE(fs::exists(out / "results.csv"));
  EXPECT_FALSE(fs::exists(journal)) << "finished: the journal has served";
  ASSERT_EQ(smoothbench(common), 0) << "no journal left: a plain rerun is fine; " << err();
}

// Item 3: an --out that names a file (or lies under one) is an error naming --out, in every
// command that has --out; nothing about a journal.
TEST_F(FrictionsCli, OutThatIsNotADirectoryIsAnErrorNamingOut) {
  const fs::path file = dir() / "a-file.txt";
  writeText(file, "not a directory\n");
  // A run directory for merge and report.
  const fs::path done = dir() / "done";
  ASSERT_EQ(smoothbench("run --corpus " + kScenarios + "ex-basic-2d-deg6.json" +
                        " --solvers dubins --no-tables --no-report --repetitions 0 --progress "
                        "never --out " +
                        quoted(done)),
            0)
      << err();
  const std::vector<std::string> commands = {
      "run --corpus " + kScenarios +
          "ex-basic-2d-deg6.json --solvers dubins --no-tables "
          "--repetitions 0 --progress never --out ",
      "merge " + quoted(done) + " --out ",
      "generate --family random-2d --count 1 --seed 1 --out ",
      "report --in " + quoted(done) + " --out ",
  };
  for (const auto& command : commands) {
    for (const fs::path& out : {file, file / "sub"}) {
      EXPECT_EQ(smoothbench(command + quoted(out)), 1) << command;
      EXPECT_NE(err().find("--out"), std::string::npos) << command << ": " << err();
      EXPECT_NE(err().find("is not a directory"), std::string::npos) << command << ": " << err();
      EXPECT_NE(err().find(out.string()), std::string::npos) << command << ": " << err();
      EXPECT_EQ(err().find("journal"), std::string::npos) << command << ": " << err();
      EXPECT_EQ(countOf(err(), "\n"), 1u) << "one line: " << err();
    }
  }
  EXPECT_EQ(readWholeFile(file).value(), "not a directory\n");
}

// Item 4: a misspelled flag of each subcommand: the nearest flag suggested and the command's own
// help named (not the top-level help).
TEST_F(FrictionsCli, MisspelledFlagSuggestsTheNearestAndTheCommandsHelp) {
  struct Case {
    std::string command, given, suggested;
  };
  const std::vector<Case> cases = {
      {"run", "--corpis x", "--corpus"},
      {"solve", "--scenaro x --solver composite", "--scenario"},
      {"list", "--formt json", "--format"},
      {"measure", "--scenario x --pth y", "--path"},
      {"merge", "--outt x y", "--out"},
      {"compare", "a b --tolerence 1", "--tolerance"},
      {"generate", "--famly random-2d --count 1 --seed 1 --out x", "--family"},
      {"report", "--in x --figurs none", "--figures"},
  };
  for (const auto& c : cases) {
    EXPECT_EQ(smoothbench(c.command + " " + c.given), 1) << c.command;
    EXPECT_NE(err().find("did you mean '" + c.suggested + "'?"), std::string::npos)
        << c.command << ": " << err();
    EXPECT_NE(err().find("see smoothbench " + c.command + " --help"), std::string::npos)
        << c.command << ": " << err();
    EXPECT_EQ(countOf(err(), "\n"), 1u) << err();
  }
  // Far from every flag: no suggestion, the command's help still named.
  EXPECT_EQ(smoothbench("run --zzzzzzzz"), 1);
  EXPECT_NE(err().find("unknown flag '--zzzzzzzz' for run"), std::string::npos) << err();
  EXPECT_EQ(err().find("did you mean"), std::string::npos) << err();
  EXPECT_NE(err().find("see smoothbench run --help"), std::string::npos) << err();
  // Another parse error of a command points to that command's help too.
  EXPECT_EQ(smoothbench("run --jobs many"), 1);
  EXPECT_NE(err().find("see smoothbench run --help"), std::string::npos) << err();
}

// Item 5 (and 6: list's --help states the exit code): two files with one scenario name — list
// and run both refuse, naming both files.
TEST_F(FrictionsCli, DuplicateScenarioNamesAreRefusedByListAndRunNamingBothFiles) {
  const fs::path corpus = dir() / "corpus";
  const std::string text = readWholeFile(kScenarios + "ex-basic-2d-deg6.json").value();
  writeText(corpus / "first.json", text);
  writeText(corpus / "sub" / "second.json", text);
  for (const std::string& command : std::vector<std::string>{
           "list --corpus " + quoted(corpus), "run --corpus " + quoted(corpus) +
                                                  " --solvers dubins --no-tables --repetitions 0 "
                                                  "--progress never --out " +
                                                  quoted(dir() / "out")}) {
    EXPECT_EQ(smoothbench(command), 1) << command;
    EXPECT_NE(err().find("'ex-basic-2d-deg6'"), std::string::npos) << err();
    EXPECT_NE(err().find((corpus / "first.json").string()), std::string::npos) << err();
    EXPECT_NE(err().find((corpus / "sub" / "second.json").string()), std::string::npos) << err();
    EXPECT_EQ(out().find("ex-basic-2d-deg6"), std::string::npos) << "refused: " << out();
  }
  EXPECT_FALSE(fs::exists(dir() / "out" / "results.csv"));
  ASSERT_EQ(smoothbench("list --help"), 0);
  EXPECT_NE(out().find("1 the corpus directory is missing"), std::string::npos) << out();
  EXPECT_NE(out().find("same scenario name"), std::string::npos) << out();
  fs::remove(corpus / "sub" / "second.json");
  EXPECT_EQ(smoothbench("list --corpus " + quoted(corpus)), 0) << err();
}

// Item 7: a Bézier path exact in shape (a straight cubic along the x axis) whose |P'| at the ends
// is 3 where the poses ask 4: a constraint_violation; with --free end-speed it is ok, and the
// message says the end speeds were not checked. A path that misses the goal is not rescued.
TEST_F(FrictionsCli, MeasureFreeEndSpeedLeavesOnlyTheSpeedsUnchecked) {
  const fs::path scenario = dir() / "line.json";
  writeText(scenario, R"({"name": "line", "degree": 3,
    "start": {"position": [0, 0], "yaw_deg": 0, "speed": 4},
    "goal": {"position": [4, 0], "yaw_deg": 0, "speed": 4}})");
  const fs::path path = dir() / "path.json";
  writeText(path, R"({"segments": [{"type": "bezier",
    "control_points": [[0, 0], [1, 0], [3, 0], [4, 0]]}]})");
  const fs::path wrong = dir() / "wrong.json";
  writeText(wrong, R"({"segments": [{"type": "bezier",
    "control_points": [[0, 0], [1, 0], [3, 0], [4.5, 0]]}]})");
  const std::string measure = "measure --scenario " + quoted(scenario) + " --path ";
  EXPECT_EQ(smoothbench(measure + quoted(path)), 2) << err();
  EXPECT_NE(out().find("constraint_violation"), std::string::npos) << out();
  ASSERT_EQ(smoothbench(measure + quoted(path) + " --free end-speed"), 0) << err();
  EXPECT_NE(out().find("\"status\": \"ok\""), std::string::npos) << out();
  EXPECT_NE(out().find("not checked, left free by the solver: end speeds"), std::string::npos)
      << out();
  ASSERT_EQ(smoothbench(measure + quoted(path) + " --free end-speed,end-pitch"), 0) << err();
  EXPECT_EQ(smoothbench(measure + quoted(wrong) + " --free end-speed"), 2) << err();
  EXPECT_NE(out().find("constraint_violation"), std::string::npos) << out();
  EXPECT_EQ(smoothbench(measure + quoted(path) + " --free end-yaw"), 1);
  EXPECT_NE(err().find("--free 'end-yaw': must be end-speed or end-pitch"), std::string::npos)
      << err();
}

// Item 8: --sweep composite.w1=0:1:0.5 --complement composite.w2 on a generated corpus: rows with
// w2 = 1 − w1, the report's sweep section with its trade-off figure and frontier; and the
// validation of --complement.
TEST_F(FrictionsCli, SweepAlongW1PlusW2EqualsOneFromTheCommandLine) {
  const fs::path corpus = dir() / "corpus";
  ASSERT_EQ(smoothbench("generate --family random-2d --count 1 --seed 5 --out " + quoted(corpus)),
            0)
      << err();
  const fs::path run_dir = dir() / "out";
  const std::string run = "run --corpus " + quoted(corpus) +
                          " --solvers composite,bounded-curvature --no-tables --repetitions 0 "
                          "--progress never --figures all --out " +
                          quoted(run_dir);
  ASSERT_EQ(smoothbench(run + " --sweep composite.w1=0:1:0.5 --complement composite.w2"), 0)
      << err();
  const std::string csv = readWholeFile(run_dir / "results.csv").value();
  for (const std::string& params :
       std::vector<std::string>{"w1=0;w2=1", "w1=0.5;w2=0.5", "w1=1;w2=0"}) {
    EXPECT_NE(csv.find(params), std::string::npos) << params << "\n" << csv;
  }
  EXPECT_NE(csv.find("cli-sweep:Frontier at κmax of w1 = 0.5, w2 = 0.5"), std::string::npos) << csv;
  const std::string report = readWholeFile(run_dir / "report.md").value();
  EXPECT_NE(report.find("--sweep composite.w1=0:1:0.5 --complement composite.w2"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("-tradeoff.svg"), std::string::npos) << report;
  bool figure = false;
  for (const auto& entry : fs::directory_iterator(run_dir / "figures")) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with("cli-sweep-") && name.ends_with("-tradeoff.svg")) {
      figure = true;
      EXPECT_NE(readWholeFile(entry.path()).value().find("frontier"), std::string::npos) << name;
    }
  }
  EXPECT_TRUE(figure);
  EXPECT_NE(report.find("Distance to the frontier of the command-line sweep"), std::string::npos)
      << report;

  // Validation: each error names the flag, the value and the rule.
  EXPECT_EQ(smoothbench(run + " --complement composite.w2"), 1);
  EXPECT_NE(err().find("--complement 'composite.w2': needs exactly one --sweep of solver "
                       "'composite'"),
            std::string::npos)
      << err();
  EXPECT_EQ(smoothbench(run + " --sweep composite.w1=0:1:0.5 --complement composite.w9"), 1);
  EXPECT_NE(err().find("--complement 'composite.w9': solver 'composite' has no parameter 'w9'"),
            std::string::npos)
      << err();
  EXPECT_EQ(smoothbench(run + " --sweep composite.w1=0:2:1 --complement composite.w2"), 1);
  EXPECT_NE(err().find("--complement 'composite.w2': at w1 = 2, w2 = 1 − 2 = -1 is out of range"),
            std::string::npos)
      << err();
  EXPECT_EQ(smoothbench(run + " --sweep composite.w1=0:1:0.5 --complement composite.w1"), 1);
  EXPECT_NE(err().find("the swept parameter itself"), std::string::npos) << err();
  EXPECT_EQ(smoothbench(run + " --sweep composite.w1=1:0:0.5"), 1);
  EXPECT_NE(err().find("--sweep 'composite.w1=1:0:0.5': a range must be START:STOP:STEP"),
            std::string::npos)
      << err();
  ASSERT_EQ(smoothbench("run --help"), 0);
  EXPECT_NE(out().find("the other parameters (e.g. w2 when w1 is swept) are those of the"),
            std::string::npos)
      << out();
}

// Item 9: on a corpus without the paper's scenarios, one note for all the tables whose scenarios
// are absent, not one per table and scenario.
TEST_F(FrictionsCli, AbsentTablesAreOneSummaryNote) {
  const fs::path corpus = dir() / "corpus";
  ASSERT_EQ(smoothbench("generate --family random-2d --count 1 --seed 5 --out " + quoted(corpus)),
            0)
      << err();
  ASSERT_EQ(smoothbench("run --corpus " + quoted(corpus) +
                        " --solvers dubins --no-report --repetitions 0 --progress never --out " +
                        quoted(dir() / "out")),
            0)
      << err();
  EXPECT_EQ(err().find("is not in this corpus;"), std::string::npos) << err();
  EXPECT_EQ(countOf(err(), "tables skipped: their scenarios are not in this corpus ("), 1u)
      << err();
  EXPECT_NE(err().find("sweep: paper-ex1, paper-ex2"), std::string::npos) << err();
  EXPECT_NE(err().find("table1: paper-ex4"), std::string::npos) << err();
  // Nor a note for each row of a table that is skipped whole (dubins alone: most of their rows'
  // solvers are not selected).
  EXPECT_EQ(err().find("is not run (its solver"), std::string::npos) << err();
  EXPECT_EQ(countOf(err(), "\n"), 1u) << err();
}

}  // namespace
}  // namespace smoothbench
