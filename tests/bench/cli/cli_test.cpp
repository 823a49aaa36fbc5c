// The `smoothbench` binary, run as a user would: exit codes, one-line error messages on stderr,
// the JSON output contract of `solve`, --set overrides, and `list`.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>

#include "baselines/builtin_solvers.hpp"
#include "bench/measure/metrics.hpp"
#include "bench/scenario/scenario_loader.hpp"
#include "solvers/solver_registry.hpp"
#include "support/temp_dir.hpp"

namespace smoothbench {
namespace {

using Json = nlohmann::json;

const std::filesystem::path kSourceDir = SMOOTHBENCH_SOURCE_DIR;
const std::filesystem::path kScenarios = kSourceDir / "data" / "scenarios";

struct RunResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string readFile(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

using TempDir = testing::ScopedTempDir;

// Runs `smoothbench <args>` (args already shell-quoted where needed), capturing stdout and stderr.
RunResult run(const std::string& args) {
  const TempDir scratch("stderr");
  const auto err_file = scratch.path() / "stderr.txt";
  const std::string command =
      quoted(SMOOTHBENCH_CLI) + " " + args + " 2>" + quoted(err_file.string());
  RunResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return result;
  char buffer[4096];
  size_t n = 0;
  while ((n = fread(buffer, 1, sizeof(buffer), pipe)) > 0) result.out.append(buffer, n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.err = readFile(err_file);
  return result;
}

// One non-empty line, ending in a newline.
void expectOneLine(const std::string& err) {
  EXPECT_FALSE(err.empty());
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_EQ(err.back(), '\n') << err;
}

std::string scenario(const std::string& name) {
  return quoted((kScenarios / (name + ".json")).string());
}

Json parseOut(const RunResult& r) {
  Json j = Json::parse(r.out, nullptr, /*allow_exceptions=*/false);
  EXPECT_FALSE(j.is_discarded()) << "stdout is not JSON: " << r.out;
  return j;
}

// ---------------------------------------------------------------------------------------------

TEST(Cli, VersionMatchesTheProjectVersion) {
  const std::string cmake = readFile(kSourceDir / "CMakeLists.txt");
  std::smatch match;
  ASSERT_TRUE(
      std::regex_search(cmake, match, std::regex(R"(project\(smoothbench VERSION ([0-9.]+))")));
  const RunResult r = run("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, "smoothbench " + match[1].str() + "\n");
  EXPECT_EQ(r.err, "");
}

TEST(Cli, NoSubcommandIsAnError) {
  const RunResult r = run("");
  EXPECT_EQ(r.exit_code, 1);
  expectOneLine(r.err);
  EXPECT_EQ(r.err.rfind("smoothbench: ", 0), 0u) << r.err;
}

TEST(Cli, MistypedCommandIsNamedWithTheClosestCommand) {
  const RunResult r = run("solvee --scenario " + scenario("ex-basic-2d-deg6"));
  EXPECT_EQ(r.exit_code, 1);
  expectOneLine(r.err);
  EXPECT_NE(r.err.find("unknown command 'solvee'; did you mean 'solve'?"), std::string::npos)
      << r.err;
  const RunResult far = run("frobnicate");
  EXPECT_EQ(far.exit_code, 1);
  EXPECT_NE(far.err.find("unknown command 'frobnicate' (commands: solve, list, measure, run"),
            std::string::npos)
      << far.err;
  EXPECT_EQ(far.err.find("did you mean"), std::string::npos) << far.err;
}

TEST(Cli, RunJobsZeroIsAShortError) {
  const RunResult r = run("run --jobs 0 --no-report --out /nonexistent-never-written");
  EXPECT_EQ(r.exit_code, 1);
  expectOneLine(r.err);
  EXPECT_NE(r.err.find("0 is not a whole number of jobs from 1 to 4096"), std::string::npos)
      << r.err;
  EXPECT_LT(r.err.size(), 200u) << r.err;
}

// A bad --figure-details value is refused before anything runs, naming flag, value and rule.
TEST(Cli, FigureDetailsBadValueIsAShortError) {
  for (const char* command : {"run --no-report --out /nonexistent-never-written",
                              "report --in /nonexistent-never-read/results.json"}) {
    const RunResult r = run(std::string(command) + " --figure-details polygons,spines");
    EXPECT_EQ(r.exit_code, 1) << command;
    expectOneLine(r.err);
    EXPECT_NE(r.err.find("--figure-details 'polygons,spines': 'spines' is not a detail; must be "
                         "a comma list of polygons, combs (or none)"),
              std::string::npos)
        << r.err;
  }
}

// Not a terminal (stderr is a file here): `auto` still prints whole progress lines, counting the
// rows of the final summary; `never` prints none.
TEST(Cli, RunProgressLinesInALogCountResultRows) {
  const TempDir out("progress");
  const std::string common = "run --corpus " + scenario("ex-basic-2d-deg6") +
                             " --solvers composite,dubins --no-tables --repetitions 1 "
                             "--min-time-ms 0 --no-report --out " +
                             quoted(out.path().string());
  const RunResult r = run(common);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::smatch summary;
  ASSERT_TRUE(std::regex_search(r.out, summary, std::regex(R"(([0-9]+) rows \(([0-9]+) ok)")))
      << r.out;
  EXPECT_NE(r.err.find("smoothbench run: quality " + summary[1].str() + "/" + summary[1].str() +
                       " rows, done in "),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("smoothbench run: timing " + summary[2].str() + "/" + summary[2].str() +
                       " rows timed, done in "),
            std::string::npos)
      << r.err;
  EXPECT_NE(
      r.err.find("smoothbench run: quality 0/" + summary[1].str() + " rows, 0 s, ETA unknown"),
      std::string::npos)
      << "each pass's start: " << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << "no in-place rewriting in a log";
  const RunResult quiet = run(common + " --progress never");
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err.find("smoothbench run: quality"), std::string::npos) << quiet.err;
  const RunResult bad = run(common + " --progress sometimes");
  EXPECT_EQ(bad.exit_code, 1);
}

TEST(Cli, UnknownOptionIsOneLineError) {
  const RunResult r =
      run("solve --scenario " + scenario("ex-basic-2d-deg6") + " --solver composite --bogus 1");
  EXPECT_EQ(r.exit_code, 1);
  expectOneLine(r.err);
  EXPECT_NE(r.err.find("--bogus"), std::string::npos) << r.err;
}

TEST(Cli, SolveHelpDocumentsExitCodes) {
  const RunResult r = run("solve --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--scenario"), std::string::npos);
  EXPECT_NE(r.out.find("--set"), std::string::npos);
  EXPECT_NE(r.out.find("Exit codes"), std::string::npos);
  EXPECT_NE(r.out.find("still printed"), std::string::npos);
}

TEST(Cli, CompareHelpDocumentsItsExitCodes) {
  const RunResult r = run("compare --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("Exit codes: 0 no regression; 1 bad input"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("4 a regression"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--all-columns"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--report"), std::string::npos) << r.out;
}

TEST(Cli, ListNamesEverySolverAndParameterAndTheExamples) {
  const RunResult r = run("list");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const Solver* solver : builtinSolvers().all()) {
    EXPECT_NE(r.out.find(std::string(solver->name()) + ": "), std::string::npos) << solver->name();
    for (const auto& spec : solver->parameters()) {
      EXPECT_NE(r.out.find(" " + spec.name + " "), std::string::npos)
          << solver->name() << " parameter " << spec.name;
      // The range as declared, each end open or closed (e.g. "(0, 1e+09]").
      if (spec.type != ParamType::kChoice) {
        std::string range = " ";  // appended: " " + std::string trips GCC 12's -Wrestrict
        range += spec.range.text();
        range += ' ';
        EXPECT_NE(r.out.find(range), std::string::npos)
            << solver->name() << " parameter " << spec.name << range;
      }
    }
  }
  for (const char* name : {"ex-basic-2d-deg6", "ex-basic-3d-deg7", "ex-zero-curvature-2d-deg8",
                           "ex-control-points-2d-deg5"}) {
    EXPECT_NE(r.out.find(name), std::string::npos) << name;
  }
  EXPECT_NE(r.out.find("3D  degree 7"), std::string::npos) << r.out;
}

TEST(Cli, ListJsonHasSolversParametersAndScenarios) {
  const RunResult r = run("list --format json --corpus " + quoted(kScenarios.string()));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const Json j = parseOut(r);
  ASSERT_TRUE(j["solvers"].is_array());
  EXPECT_EQ(j["solvers"].size(), builtinSolvers().all().size());
  EXPECT_EQ(j["solvers"][0]["name"], "composite");
  const auto& composite = *builtinSolvers().find("composite");
  EXPECT_EQ(j["solvers"][0]["parameters"].size(), composite.parameters().size());
  // Every numeric parameter's bounds and their kinds, as the solver declares them.
  for (const auto& solver_json : j["solvers"]) {
    const Solver& solver = *builtinSolvers().find(solver_json["name"].get<std::string>());
    ASSERT_EQ(solver_json["parameters"].size(), solver.parameters().size());
    for (std::size_t i = 0; i < solver.parameters().size(); ++i) {
      const ParamSpec& spec = solver.parameters()[i];
      const Json& p = solver_json["parameters"][i];
      EXPECT_EQ(p["name"], spec.name);
      if (spec.type == ParamType::kChoice) continue;
      EXPECT_EQ(p["min"].get<double>(), spec.range.lower) << spec.name;
      EXPECT_EQ(p["max"].get<double>(), spec.range.upper) << spec.name;
      EXPECT_EQ(p["min_bound"], std::string(endName(spec.range.lower_end))) << spec.name;
      EXPECT_EQ(p["max_bound"], std::string(endName(spec.range.upper_end))) << spec.name;
    }
  }
  bool found = false;
  for (const auto& s : j["scenarios"]) {
    if (s["name"] == "ex-basic-3d-deg7") {
      found = true;
      EXPECT_EQ(s["dim"], 3);
      EXPECT_EQ(s["degree"], 7);
      EXPECT_TRUE(s["valid"].get<bool>());
    }
  }
  EXPECT_TRUE(found);
}

TEST(Cli, ListReportsBadCorpusFilesAndMissingDirectory) {
  TempDir dir;
  dir.write("good.json", readFile(kScenarios / "ex-basic-2d-deg6.json"));
  const auto bad = dir.write("broken.json", "{\"name\": ");
  RunResult r = run("list --corpus " + quoted(dir.path().string()));
  EXPECT_EQ(r.exit_code, 1);
  expectOneLine(r.err);
  EXPECT_NE(r.err.find(bad.string() + ": malformed JSON"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("ex-basic-2d-deg6"), std::string::npos);  // the good one is still listed

  r = run("list --corpus " + quoted((dir.path() / "absent").string()));
  EXPECT_EQ(r.exit_code, 1);
  expectOneLine(r.err);
  EXPECT_NE(r.err.find("not an existing directory"), std::string::npos) << r.err;
}

TEST(Cli, SolveUnknownSolver) {
  const RunResult r = run("solve --scenario " + scenario("ex-basic-2d-deg6") + " --solver nope");
  EXPECT_EQ(r.exit_code, 1);
  expectOneLine(r.err);
  EXPECT_NE(r.err.find("'nope': unknown solver"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("composite"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
}

TEST(Cli, SolveMissingAndMalformedScenarioFiles) {
  TempDir dir;
  RunResult r =
      run("solve --solver composite --scenario " + quoted((dir.path() / "absent.json").string()));
  EXPECT_EQ(r.exit_code, 1);
  expectOneLine(r.err);
  EXPECT_NE(r.err.find("absent.json: cannot read"), std::string::npos) << r.err;

  const auto malformed = dir.write("malformed.json", "{\"name\": \"a\", \"degree\": }");
  r = run("solve --solver composite --scenario " + quoted(malformed.string()));
  EXPECT_EQ(r.exit_code, 1);
  expectOneLine(r.err);
  EXPECT_NE(r.err.find(malformed.string() + ": malformed JSON"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");

  const auto invalid = dir.write("invalid.json", R"({"name": "a", "degree": 2,
      "start": {"position": [0, 0]}, "goal": {"position": [1, 0]}})");
  r = run("solve --solver composite --scenario " + quoted(invalid.string()));
  EXPECT_EQ(r.exit_code, 1);
  expectOneLine(r.err);
  EXPECT_NE(r.err.find(invalid.string() + ": field 'degree' = 2: must be an integer in [3, 20]"),
            std::string::npos)
      << r.err;
}

TEST(Cli, SolveBadSetValues) {
  const std::string base =
      "solve --scenario " + scenario("ex-basic-2d-deg6") + " --solver composite";
  RunResult r = run(base + " --set w1=abc");
  EXPECT_EQ(r.exit_code, 1);
  expectOneLine(r.err);
  EXPECT_NE(r.err.find("parameter 'w1' = 'abc': must be a number"), std::string::npos) << r.err;

  r = run(base + " --set nope=1");
  EXPECT_EQ(r.exit_code, 1);
  expectOneLine(r.err);
  EXPECT_NE(r.err.find("parameter 'nope': unknown"), std::string::npos) << r.err;

  r = run(base + " --set w1");
  EXPECT_EQ(r.exit_code, 1);
  expectOneLine(r.err);
  EXPECT_NE(r.err.find("name=value"), std::string::npos) << r.err;

  r = run(base + " --set w1=-1");
  EXPECT_EQ(r.exit_code, 1);
  expectOneLine(r.err);
  EXPECT_NE(r.err.find("parameter 'w1' = -1"), std::string::npos) << r.err;

  r = run(base + " --format yaml");
  EXPECT_EQ(r.exit_code, 1);
  expectOneLine(r.err);
}

// The JSON contract, checked against the same solve done in-process: the numbers must come back
// bit for bit (round-trip precision).
TEST(Cli, SolveJsonFollowsTheContract) {
  const RunResult r =
      run("solve --scenario " + scenario("ex-basic-2d-deg6") + " --solver composite");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_EQ(r.err, "");
  const Json j = parseOut(r);
  for (const char* key : {"scenario", "solver", "params", "status", "message", "control_points",
                          "segments", "metrics", "diagnostics", "time_us", "summary"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  for (const char* key : {"iterations", "evaluations", "objective", "path_kind"}) {
    EXPECT_TRUE(j["summary"].contains(key)) << key;
  }
  EXPECT_TRUE(j["summary"]["iterations"].is_null());  // a direct method
  EXPECT_EQ(j["scenario"], "ex-basic-2d-deg6");
  EXPECT_EQ(j["solver"], "composite");
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["message"], "");
  EXPECT_EQ(j["params"], Json::parse(R"({"w1": 1.0, "w2": 0.0})"));  // first weights entry
  EXPECT_TRUE(j["diagnostics"].is_object());
  EXPECT_GT(j["time_us"].get<double>(), 0.0);
  for (const char* key : {"length", "max_curvature", "max_curvature_t", "bending_energy", "e1",
                          "e2", "e3", "min_speed"}) {
    EXPECT_TRUE(j["metrics"][key].is_number()) << key;
  }
  ASSERT_EQ(j["segments"].size(), 1u);
  EXPECT_EQ(j["segments"][0]["type"], "bezier");
  EXPECT_EQ(j["segments"][0]["control_points"], j["control_points"]);

  // Fixed points from the poses: speed 12, n = 6 → p1 = (2, 0), p5 = (10, 6) − (0, 2).
  const Json& cp = j["control_points"];
  ASSERT_EQ(cp.size(), 7u);
  EXPECT_EQ(cp[0], Json::parse("[0.0, 0.0]"));
  EXPECT_EQ(cp[1], Json::parse("[2.0, 0.0]"));
  EXPECT_EQ(cp[5], Json::parse("[10.0, 4.0]"));
  EXPECT_EQ(cp[6], Json::parse("[10.0, 6.0]"));

  auto problem = loadScenarioFile(kScenarios / "ex-basic-2d-deg6.json");
  ASSERT_TRUE(problem.ok()) << problem.error();
  const Solver& solver = *builtinSolvers().find("composite");
  auto params = resolveParams(solver.parameters(), solver.scenarioSettings(*problem).front());
  ASSERT_TRUE(params.ok()) << params.error();
  const Result result = solver.solve(*problem, *params);
  ASSERT_TRUE(result.ok()) << result.message;
  const auto& curve = std::get<BezierSegment>(result.path.segments.front()).curve;
  for (int i = 0; i <= 6; ++i) {
    for (int c = 0; c < 2; ++c) {
      EXPECT_EQ(cp[static_cast<size_t>(i)][static_cast<size_t>(c)].get<double>(),
                curve.controlPoints()(i, c))
          << "p" << i;
    }
  }
  const PathMetrics metrics = computeMetrics(result.path, *problem);
  EXPECT_EQ(j["metrics"]["length"].get<double>(), metrics.length);
  EXPECT_EQ(j["metrics"]["max_curvature"].get<double>(), metrics.max_curvature);
  EXPECT_EQ(j["metrics"]["length_error_estimate"].get<double>(), metrics.length_error_estimate);
}

TEST(Cli, SetOverridesTheScenarioSettingKeyByKey) {
  const RunResult r = run("solve --scenario " + scenario("ex-basic-2d-deg6") +
                          " --solver composite --set w2=0.25 --set w3=0.5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json j = parseOut(r);
  EXPECT_EQ(j["params"], Json::parse(R"({"w1": 1.0, "w2": 0.25, "w3": 0.5})"));

  // Overriding with the values of the second weights entry gives that entry's curve.
  const RunResult a = run("solve --scenario " + scenario("ex-basic-2d-deg6") +
                          " --solver composite --set w1=0 --set w2=1");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const RunResult b = run("solve --scenario " + scenario("ex-basic-2d-deg6") +
                          " --solver composite --set w1=1 --set w2=0");
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_NE(parseOut(a)["control_points"], parseOut(b)["control_points"]);
  EXPECT_EQ(parseOut(b)["control_points"],
            parseOut(run("solve --scenario " + scenario("ex-basic-2d-deg6") +
                         " --solver composite"))["control_points"]);
}

TEST(Cli, SolveEveryExampleIn3DAndWithExplicitPoints) {
  for (const char* name :
       {"ex-basic-3d-deg7", "ex-zero-curvature-2d-deg8", "ex-control-points-2d-deg5"}) {
    const RunResult r = run("solve --scenario " + scenario(name) + " --solver composite");
    EXPECT_EQ(r.exit_code, 0) << name << ": " << r.err;
    const Json j = parseOut(r);
    EXPECT_EQ(j["status"], "ok") << name;
    EXPECT_EQ(j["control_points"][0].size(),
              std::string(name).find("3d") != std::string::npos ? 3u : 2u);
  }
}

TEST(Cli, ExplicitControlPointsGiveTheElevatedHermiteCubic) {
  // w = (0, 1): the E2 minimizer with both end points and end derivatives fixed is the cubic
  // Hermite interpolant (its third derivative is constant), written at degree 5. Here
  // P'(0) = 5·((2, 0) − (0, 0)) = (10, 0), P'(1) = 5·((8, 8) − (8, 6)) = (0, 10). The cubic's
  // points (0, 0), (10/3, 0), (8, 14/3), (8, 8) elevated twice give p2 = (4.4, 1.4), p3 =
  // (6.6, 3.6).
  const RunResult r = run("solve --scenario " + scenario("ex-control-points-2d-deg5") +
                          " --solver composite --set w1=0 --set w2=1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json cp = parseOut(r)["control_points"];
  ASSERT_EQ(cp.size(), 6u);
  EXPECT_NEAR(cp[2][0].get<double>(), 4.4, 1e-12);
  EXPECT_NEAR(cp[2][1].get<double>(), 1.4, 1e-12);
  EXPECT_NEAR(cp[3][0].get<double>(), 6.6, 1e-12);
  EXPECT_NEAR(cp[3][1].get<double>(), 3.6, 1e-12);
  EXPECT_EQ(cp[4], Json::parse("[8.0, 6.0]"));  // fixed points are passed through untouched
}

TEST(Cli, SolveTextFormat) {
  const RunResult r =
      run("solve --scenario " + scenario("ex-basic-3d-deg7") + " --solver composite --format text");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("ex-basic-3d-deg7 (3D, degree 7)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("status          ok"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("length"), std::string::npos);
  EXPECT_NE(r.out.find("p7"), std::string::npos);
  // The pose errors, as `run` checks them: p0 and p7 are the poses exactly, the headings to a few
  // ulps.
  for (const std::string label : {"start error     ", "goal error      "}) {
    const auto at = r.out.find(label);
    ASSERT_NE(at, std::string::npos) << r.out;
    double position = -1, heading = -1;
    ASSERT_EQ(std::sscanf(r.out.c_str() + at + label.size(), "%lf m, %lf deg", &position, &heading),
              2)
        << r.out;
    EXPECT_EQ(position, 0.0);
    EXPECT_LT(heading, 1e-12);
  }
}

TEST(Cli, SolveFlagsAMetricItCannotResolveAndExitsWith2) {
  // All control points fixed, so solve measures exactly this cubic: its speed dips to
  // 1.8e−13 (δ = 1e−12) or 1.8e−10 (δ = 1e−9) of the hodograph scale at t = ½. The second
  // near-cusp is resolved: κmax = 1.06666649015e19 at t = ½ (the 34-digit reference of
  // tests/solvers/metrics_precision_test.cpp), the first is not.
  TempDir dir;
  const auto scenarioWith = [&](const std::string& delta) {
    return dir.write("near-cusp-" + delta + ".json",
                     R"({"name": "near-cusp", "degree": 3, "start": {"position": [0, 0]},
                         "goal": {"position": [1, 0]},
                         "control_points": [[0, 0], [1, 1], [0, 1], [)" +
                         delta + R"(, 0]]})");
  };
  const RunResult flagged =
      run("solve --solver composite --scenario " + quoted(scenarioWith("1.000000000001").string()));
  EXPECT_EQ(flagged.exit_code, 2);
  expectOneLine(flagged.err);
  EXPECT_NE(flagged.err.find("inaccurate_metric: metric not accurate: max_curvature = "),
            std::string::npos)
      << flagged.err;
  const Json j = parseOut(flagged);
  EXPECT_EQ(j["status"], "inaccurate_metric");  // as `run` records the same answer
  const std::string accuracy = j["metrics"]["inaccuracy"];
  EXPECT_NE(accuracy.find("max_curvature = "), std::string::npos) << accuracy;
  EXPECT_NE(accuracy.find("bending_energy = "), std::string::npos) << accuracy;
  EXPECT_NE(accuracy.find("below 1e-10"), std::string::npos) << accuracy;
  EXPECT_GT(j["metrics"]["max_curvature"].get<double>(), 1e24);  // kept

  const RunResult resolved =
      run("solve --solver composite --scenario " + quoted(scenarioWith("1.000000001").string()));
  EXPECT_EQ(resolved.exit_code, 0) << resolved.err;
  const Json k = parseOut(resolved);
  EXPECT_EQ(k["metrics"]["inaccuracy"], "");
  EXPECT_NEAR(k["metrics"]["max_curvature"].get<double>(), 1.06666649015e19, 1e-6 * 1.07e19);
  EXPECT_NEAR(k["metrics"]["max_curvature_t"].get<double>(), 0.5, 1e-12);
}

TEST(Cli, SolverFailureStillPrintsTheResult) {
  // Every control point movable: the composite minimizer is not unique.
  TempDir dir;
  const auto file = dir.write("singular.json", R"({
    "name": "singular", "degree": 5,
    "start": {"position": [0, 0]}, "goal": {"position": [4, 0]},
    "control_points": [null, null, null, null, null, null]})");
  const RunResult r = run("solve --solver composite --scenario " + quoted(file.string()));
  EXPECT_EQ(r.exit_code, 2);
  expectOneLine(r.err);
  EXPECT_NE(r.err.find("returned status singular"), std::string::npos) << r.err;
  const Json j = parseOut(r);
  EXPECT_EQ(j["status"], "singular");
  EXPECT_NE(j["message"], "");
  EXPECT_TRUE(j["metrics"].is_null());
  EXPECT_TRUE(j["segments"].is_array());
}

}  // namespace
}  // namespace smoothbench
