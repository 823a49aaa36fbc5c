// `smoothbench measure` and `run --set/--sweep` end to end through the binary: measuring the path
// that `solve` printed gives solve's metrics exactly (every metric key), for Bézier, a C2 chain
// and a Dubins path; a bad path file is a one-line error naming the field; `run --set` and
// `--sweep` give the rows (params, labels, numbers equal to `solve` with those parameters), and a
// bad --set or --sweep is refused before anything is written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "bench/io/atomic_write.hpp"
#include "bench/results/results_io.hpp"
#include "support/cli_fixture.hpp"
#include "support/temp_dir.hpp"

namespace smoothbench {
namespace {

namespace fs = std::filesystem;

class MeasureCliTest : public testing::CliFixture {
 protected:
  MeasureCliTest() : CliFixture("measure-cli") {}
  nlohmann::json outJson() { return nlohmann::json::parse(out()); }
};

std::string scenarioFile(const std::string& name) {
  return std::string(SMOOTHBENCH_SOURCE_DIR) + "/data/scenarios/" + name + ".json";
}

TEST_F(MeasureCliTest, MeasuringThePathSolvePrintedGivesSolvesMetrics) {
  struct Case {
    const char* scenario;
    const char* solver;
    const char* sets;
    const char* status;  // measure's: it knows nothing of what the solver's answer left free
  };
  for (const Case& c :
       {Case{"ex-basic-2d-deg6", "composite", "", "ok"},
        // Dubins declares the end pitch free (end_pitch=path); a path of unknown origin is held
        // to the scenario's pitch, so measure finds the headings missed (exit 2).
        Case{"ex-basic-3d-deg7", "dubins", " --set end_pitch=path", "constraint_violation"},
        // The optimized PH quintic declares its end speeds free: the same.
        Case{"ex-basic-2d-deg6", "ph-quintic", "", "constraint_violation"},
        Case{"ex-control-points-2d-deg5", "composite", "", "ok"}}) {
    SCOPED_TRACE(std::string(c.scenario) + " " + c.solver);
    const std::string scenario = scenarioFile(c.scenario);
    ASSERT_EQ(smoothbench("solve --scenario " + scenario + " --solver " + c.solver + c.sets), 0)
        << err();
    const nlohmann::json solved = outJson();
    ASSERT_TRUE(writeFileAtomically(temp_ / "path.json", out()).ok());
    ASSERT_EQ(
        smoothbench("measure --scenario " + scenario + " --path " + (temp_ / "path.json").string()),
        std::string(c.status) == "ok" ? 0 : 2)
        << err();
    const nlohmann::json measured = outJson();
    ASSERT_FALSE(solved["metrics"].is_null());
    EXPECT_EQ(measured["metrics"], solved["metrics"]);  // every key, bit for bit
    EXPECT_EQ(measured["segments"], solved["segments"]);
    EXPECT_EQ(measured["solver"], c.solver);  // the file's "solver" names the path
    EXPECT_EQ(measured["status"], c.status);
    EXPECT_TRUE(measured["time_us"].is_null());
    EXPECT_EQ(measured["summary"]["path_kind"], "answer");
    // Same shape as solve's output: the same keys in the same order.
    std::vector<std::string> solved_keys, measured_keys;
    for (const auto& [key, value] : solved.items()) solved_keys.push_back(key);
    for (const auto& [key, value] : measured.items()) measured_keys.push_back(key);
    EXPECT_EQ(measured_keys, solved_keys);
  }
}

TEST_F(MeasureCliTest, APathFileAloneWithSegmentsIsMeasuredAndBadOnesAreOneLineErrors) {
  // A straight line meeting both poses (heading +x), measured on its own: length 10, κ = 0.
  const std::string scenario =
      temp_
          .write("straight.json",
                 R"({"name": "straight", "degree": 5, "start": {"position": [1, 2]}, )"
                 R"("goal": {"position": [11, 2]}})")
          .string();
  ASSERT_TRUE(writeFileAtomically(temp_ / "line.json",
                                  R"({"segments": [{"type": "line", "start": [1, 2], )"
                                  R"("end": [11, 2]}]})")
                  .ok());
  ASSERT_EQ(
      smoothbench("measure --scenario " + scenario + " --path " + (temp_ / "line.json").string()),
      0)
      << err();
  const auto measured = outJson();
  EXPECT_EQ(measured["solver"], "measured");
  EXPECT_EQ(measured["scenario"], "straight");
  EXPECT_NEAR(measured["metrics"]["length"].get<double>(), 10.0, 1e-12);
  EXPECT_EQ(measured["metrics"]["max_curvature"].get<double>(), 0.0);

  struct Case {
    const char* text;
    int exit_code;
    const char* expected;
  };
  for (const Case& c :
       {Case{"[1, 2]", 1, "top level = [1,2]: must be an object with a \"segments\" array"},
        Case{"{\"segs\": []}", 1, "field 'segments' = (missing)"},
        Case{"{\"segments\": 3}", 1, "field 'segments' = 3: must be an array of segments"},
        Case{"{\"segments\": [{\"type\": \"spline\"}]}", 1, "segments[0].type"},
        Case{"{\"segments\": []}", 1, "the path has no segment"},
        Case{"{\"segments\": [{\"type\": \"line\", \"start\": [0, 0, 0], \"end\": [1, 1, 1]}]}", 1,
             "the path has dim 3, the scenario 2"},
        Case{"{\"segments\": [{\"type\": \"line\", \"start\": [0, 0], \"end\": [1]}]}", 1,
             "segments[0].end"},
        Case{"{\"segments\": [], ", 1, "malformed JSON"}}) {
    SCOPED_TRACE(c.text);
    ASSERT_TRUE(writeFileAtomically(temp_ / "bad.json", c.text).ok());
    EXPECT_EQ(
        smoothbench("measure --scenario " + scenario + " --path " + (temp_ / "bad.json").string()),
        c.exit_code);
    const std::string message = err();
    EXPECT_NE(message.find(c.expected), std::string::npos) << message;
    EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << message;
  }
  EXPECT_EQ(smoothbench("measure --scenario " + scenario + " --path " +
                        (temp_ / "missing.json").string()),
            1);
  EXPECT_NE(err().find("missing.json"), std::string::npos) << err();
}

TEST_F(MeasureCliTest, RunSetAndSweepGiveTheirRowsWithSolvesNumbers) {
  const std::string scenario = scenarioFile("ex-basic-2d-deg6");  // weights [1,0] [0,1] [0.9,0.1]
  const fs::path out_dir = temp_ / "run";
  ASSERT_EQ(
      smoothbench("run --corpus " + scenario +
                  " --solvers composite,dubins --no-tables --no-report --repetitions 0"
                  " --set composite.w3=0.05 --sweep composite.w2=2,3 --sweep dubins.radius=2,3"
                  " --out " +
                  out_dir.string()),
      0)
      << err();
  const auto results = readResultSet(out_dir);
  ASSERT_TRUE(results.ok()) << results.error();
  std::vector<std::string> rows;
  for (const auto& row : results->rows)
    rows.push_back(row.solver + " " + row.setting + " " + row.params);
  const std::vector<std::string> expected = {
      "composite scenario[0] w1=1;w2=0;w3=0.05", "composite scenario[1] w1=0;w2=1;w3=0.05",
      "composite scenario[2] w1=0.9;w2=0.1;w3=0.05", "composite sweep:w2=2 w1=1;w2=2;w3=0.05",
      "composite sweep:w2=3 w1=1;w2=3;w3=0.05",
      // dubins takes radius 2 from the scenario's turning_radius: the sweep's 2 is that row.
      "dubins scenario[0] max_climb_deg=15;radius=2",
      "dubins sweep:radius=3 max_climb_deg=15;radius=3"};
  EXPECT_EQ(rows, expected);
  // Each row's numbers are what `solve` gives with the same parameters.
  for (const auto& row : results->rows) {
    std::string sets;
    for (std::size_t begin = 0; begin < row.params.size();) {
      const std::size_t end = std::min(row.params.find(';', begin), row.params.size());
      sets += " --set " + row.params.substr(begin, end - begin);
      begin = end + 1;
    }
    ASSERT_EQ(smoothbench("solve --scenario " + scenario + " --solver " + row.solver + sets), 0)
        << err();
    ASSERT_TRUE(row.metrics.has_value());
    EXPECT_EQ(outJson()["metrics"]["length"].get<double>(), row.metrics->length) << row.params;
  }

  // Bad texts: exit 1, one line naming the option and the rule, nothing written.
  for (const auto& [option, expected_text] : std::vector<std::pair<std::string, std::string>>{
           {"--set composite.w1=-1",
            "--set 'composite.w1=-1': solver 'composite': parameter "
            "'w1' = -1: must be in [0, "},
           {"--set nosuch.x=1", "solver 'nosuch': unknown"},
           {"--sweep composite.w9=1,2", "parameter 'w9': unknown"},
           {"--sweep dubins.radius=1,0", "parameter 'radius' = 0: must be in (0, "},
           {"--set w1=0.2", "must have the form SOLVER.PARAM=VALUE"},
           {"--solvers dubins --set composite.w1=1",
            "solver 'composite': that solver is not "
            "selected"}}) {
    const fs::path bad_dir = temp_ / "bad";
    EXPECT_EQ(smoothbench("run --corpus " + scenario + " --no-tables --repetitions 0 " + option +
                          " --out " + bad_dir.string()),
              1)
        << option;
    EXPECT_NE(err().find(expected_text), std::string::npos) << err();
    EXPECT_FALSE(fs::exists(bad_dir / "results.csv")) << option;
  }
}

}  // namespace
}  // namespace smoothbench
