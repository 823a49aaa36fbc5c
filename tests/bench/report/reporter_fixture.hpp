// The fixture behind the golden files: the test's tables and result set (also used by
// update_reporter_golden, which rewrites the golden files on purpose).
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/results/results.hpp"
#include "bench/tables/table_definition.hpp"
#include "support/result_rows.hpp"

namespace smoothbench::testing {

inline const std::filesystem::path kGoldenDir =
    std::filesystem::path(SMOOTHBENCH_SOURCE_DIR) / "tests/bench/report/golden/report";

inline const std::vector<std::string> kGoldenFiles = {
    "report.md", "table3.csv",     "sweep.csv",    "paired.csv",       "failures.csv",
    "ranks.csv", "win_matrix.csv", "profiles.csv", "paired_tests.csv", "trials.csv"};

inline TableDefinition parseOrDie(const std::string& text) {
  auto table = parseTableDefinition(text, "test");
  if (!table) throw std::runtime_error(table.error());
  return *table;
}

inline std::vector<TableDefinition> testTables() {
  return {parseOrDie(R"({
    "id": "table3", "title": "Table 3. Test | with a pipe", "paper_reference": "test ref",
    "notes": "Dubins at rho = 1/kappa_max of the composite row.",
    "scenarios": ["s-curve"], "columns": ["length", "max_curvature", "time_median_us"],
    "rows": [
      {"label": "Dubins, rho = 1/kappa_max", "solver": "dubins",
       "params": {"radius": {"from_row": "Proposed w1 = 1", "metric": "max_curvature",
                             "transform": "reciprocal"}},
       "paper": {"length": 6.09, "time_s": 0.33}},
      {"label": "Exact bending", "solver": "exact-bending", "params": {}},
      {"label": "Proposed w1 = 1", "solver": "composite", "params": {"w1": 1, "w2": 0},
       "paper": {"length": 6.11, "time_s": 0.31}}
    ]})"),
          parseOrDie(R"({
    "id": "sweep", "kind": "sweep", "title": "Sweep", "scenarios": ["s-curve"],
    "columns": ["length", "max_curvature"],
    "rows": [
      {"label": "w1 = 1", "solver": "composite", "params": {"w1": 1, "w2": 0}},
      {"label": "w1 = 0.5", "solver": "composite", "params": {"w1": 0.5, "w2": 0.5}},
      {"label": "w1 = 0", "solver": "composite", "params": {"w1": 0, "w2": 1}},
      {"label": "Exact bending", "solver": "exact-bending", "params": {}}
    ]})")};
}

inline ResultRow row(const std::string& scenario, const std::string& solver,
                     const std::string& params, double length, double max_curvature, double time_us,
                     const std::string& path) {
  ResultRow r = okRow(scenario, solver, params, length, max_curvature);
  r.metrics->bending_energy = 0.25;
  r.time_median_us = time_us;
  r.time_min_us = time_us * 0.9;
  r.time_max_us = time_us * 1.2;
  r.repetitions = 100;
  r.time_ci_low_us = time_us * 0.95;  // ±5 %: a precise time
  r.time_ci_high_us = time_us * 1.05;
  r.dim = 2;
  r.degree = 6;
  if (!path.empty()) r.path = pathOf(path);
  return r;
}

inline const char* kBezier1 =
    R"([{"type":"bezier","control_points":[[0,0],[1,0.5],[2,1],[3,1],[4,1],[5,0.5],[6,0]]}])";
inline const char* kBezier2 =
    R"([{"type":"bezier","control_points":[[0,0],[1,0.5],[2,1.4],[3,1.6],[4,1.4],[5,0.5],[6,0]]}])";
inline const char* kBezier3 =
    R"([{"type":"bezier","control_points":[[0,0],[1,0.5],[2,1.2],[3,1.3],[4,1.2],[5,0.5],[6,0]]}])";
// Dubins-like: right arc, line, left arc (radius 2), curvature jumps at both joins.
inline const char* kDubins =
    R"([{"type":"arc","center":[0,-2],"radius":2,"start_angle":1.5707963267948966,)"
    R"("sweep":-0.4636476090008061,"climb":0},)"
    R"({"type":"line","start":[0.8944271909999159,-0.2111456180001683],)"
    R"("end":[2.6832815729997477,-1.1055728090000843]},)"
    R"({"type":"arc","center":[3.5777087639996634,0.6832815729997475],"radius":2,)"
    R"("start_angle":-2.0344439357957027,"sweep":0.4636476090008061,"climb":0}])";

inline ResultSet testResults() {
  ResultSet set;
  set.header.tool_version = "0.1.0";
  set.header.git_revision = "0123456789abcdef";
  set.header.build_type = "Release";
  set.header.compiler = "GNU 12.2.0";
  set.header.cpu = "Test CPU @ 2.0GHz";
  set.header.date_utc = "2025-01-02T03:04:05Z";
  set.header.corpus_version = "sha256:00112233aabbccdd";
  set.header.command_line = "smoothbench run --out x";
  set.header.timing_method = "test loop";
  set.header.skipped_files = {"corpus/typo.json: line 3: expected ':'"};
  set.header.solvers = {{"composite", "w1·E1 + w2·E2 | test"},
                        {"exact-bending", "the exact bending energy"},
                        {"dubins", "the length at a bounded turning radius"}};
  // Composite w1=1: kappa_max 0.5 -> the Dubins row runs with radius 2.
  set.rows.push_back(row("s-curve", "composite", "w1=1;w2=0", 6.11, 0.5, 0.25, kBezier1));
  set.rows.push_back(row("s-curve", "composite", "w1=0.5;w2=0.5", 6.2, 0.3, 0.25, kBezier3));
  set.rows.push_back(row("s-curve", "composite", "w1=0;w2=1", 6.3, 0.2, 0.5, kBezier2));
  set.rows.push_back(row("s-curve", "exact-bending", "", 6.25, 0.25, 1000.0, kBezier2));
  set.rows.push_back(row("s-curve", "dubins", "radius=2", 6.09, 0.5, 0.1, kDubins));
  set.rows.back().time_ci_high_us = 0.13;  // +30 %: an imprecise time, marked (±30%)
  // A second scenario where exact-bending failed and composite has no sweep.
  set.rows.push_back(row("u-turn", "composite", "w1=0;w2=1", 9.0, 1.0, 0.4, ""));
  ResultRow failed;
  failed.scenario = "u-turn";
  failed.solver = "exact-bending";
  failed.status = "not_converged";
  failed.message = "NLopt stopped: maxeval=200, reached";
  failed.dim = 2;
  failed.degree = 6;
  set.rows.push_back(failed);
  return set;
}

}  // namespace smoothbench::testing
