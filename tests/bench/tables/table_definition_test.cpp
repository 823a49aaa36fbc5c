// Table definitions: parsing, validation (every error names the field and value), derived
// parameters, and the committed data/tables/*.json against the built-in solvers and the corpus.
#include "bench/tables/table_definition.hpp"
#include "baselines/builtin_solvers.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "bench/scenario/corpus.hpp"
#include "solvers/solver_registry.hpp"
#include "support/result_rows.hpp"
#include "support/table_parsing.hpp"

namespace smoothbench {
namespace {

const char* kGood = R"({
  "id": "t1", "title": "T", "notes": "n", "scenarios": ["s1", "s2"],
  "columns": ["max_curvature", "length", "time_median_us"],
  "rows": [
    {"label": "A", "solver": "composite", "params": {"w1": 1, "w2": 0},
     "paper": {"length": 6.11, "time_s": 0.31}},
    {"label": "B", "solver": "dubins",
     "params": {"radius": {"from_row": "A", "metric": "max_curvature", "transform": "reciprocal"}}},
    {"label": "C", "solver": "composite", "params": {"w1": 0, "w2": 1}, "x-comment": "ok"}
  ]})";

using testing::parseError;
using testing::parseOk;

// kGood with one substring replaced.
std::string variant(const std::string& from, const std::string& to) {
  std::string text = kGood;
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return text.replace(pos, from.size(), to);
}

TEST(TableDefinition, ParsesEveryField) {
  const TableDefinition table = parseOk(kGood);
  EXPECT_EQ(table.id, "t1");
  EXPECT_EQ(table.kind, "table");
  EXPECT_EQ(table.source, "t.json");
  ASSERT_EQ(table.rows.size(), 3u);
  EXPECT_EQ(std::get<double>(table.rows[0].params.at("w1")), 1.0);
  EXPECT_EQ(table.rows[0].paper.at("time_s"), 0.31);
  ASSERT_EQ(table.rows[1].derived.count("radius"), 1u);
  EXPECT_EQ(table.rows[1].derived.at("radius").from_row, "A");
  EXPECT_EQ(table.rows[1].derived.at("radius").transform, "reciprocal");
  EXPECT_TRUE(table.rows[1].params.empty());
}

TEST(TableDefinition, ParseErrorsNameFileFieldAndValue) {
  struct Case {
    std::string text, expected;
  };
  const Case cases[] = {
      {"{", "t.json: malformed JSON"},
      {"[]", "t.json: top level = []: must be a JSON object"},
      {variant("\"id\": \"t1\"", "\"id\": \"T 1\""), "field 'id' = \"T 1\""},
      {variant("\"title\": \"T\"", "\"kind\": \"bar\""), "field 'kind' = \"bar\""},
      {variant("\"notes\"", "\"nodes\""), "field 'nodes' = \"n\": unknown key"},
      {variant("[\"s1\", \"s2\"]", "[]"), "field 'scenarios' = []"},
      {variant("[\"s1\", \"s2\"]", "[\"s1\", \"s1\"]"), "field 'scenarios[1]' = \"s1\""},
      {variant("\"length\", \"time", "\"lenght\", \"time"), "field 'columns[1]' = \"lenght\""},
      {variant("\"solver\": \"dubins\"", "\"solver\": 3"), "field 'rows[1].solver' = 3"},
      {variant("\"label\": \"C\"", "\"label\": \"A\""), "field 'rows[2].label' = \"A\""},
      {variant("\"w1\": 1,", "\"w1\": [1],"), "field 'rows[0].params.w1' = [1]"},
      {variant("\"w1\": 1,", "\"w1\": 1e999,"),
       "t.json: field 'rows[0].params.w1' = 1e999: must be a finite number"},
      {variant("\"rows\": [", "\"rowz\": ["), "field 'rowz' = [{\"label\""},
      {variant("\"transform\": \"reciprocal\"", "\"transform\": \"square\""),
       "field 'rows[1].params.radius.transform' = \"square\""},
      {variant("\"metric\": \"max_curvature\"", "\"metric\": \"colour\""),
       "field 'rows[1].params.radius.metric' = \"colour\""},
      {variant("\"time_s\": 0.31", "\"bending_energy\": 1"),
       "field 'rows[0].paper.bending_energy' = 1"},
      {variant("\"time_s\": 0.31", "\"time_s\": \"fast\""), "field 'rows[0].paper.time_s'"},
      {variant("\"x-comment\"", "\"comment\""), "field 'rows[2].comment' = \"ok\": unknown key"},
  };
  for (const auto& c : cases) {
    const std::string message = parseError(c.text);
    EXPECT_NE(message.find(c.expected), std::string::npos)
        << "expected '" << c.expected << "' in: " << message;
  }
}

const std::vector<std::string> kScenarios = {"s1", "s2"};

std::string validationError(const std::string& text) {
  const TableDefinition table = parseOk(text);
  auto status = validateTableDefinition(table, builtinSolvers(), kScenarios);
  EXPECT_FALSE(status.ok()) << text;
  return status.ok() ? "" : status.error();
}

TEST(TableDefinition, ValidationRejectsUnknownSolversScenariosRowsAndCycles) {
  struct Case {
    std::string text, expected;
  };
  const Case cases[] = {
      {variant("\"solver\": \"dubins\"", "\"solver\": \"dubbins\""),
       "field 'rows[1].solver' = \"dubbins\": unknown solver"},
      {variant("[\"s1\", \"s2\"]", "[\"s1\", \"s3\"]"), "field 'scenarios[1]' = \"s3\""},
      {variant("\"from_row\": \"A\"", "\"from_row\": \"Z\""),
       "field 'rows[1].params.radius.from_row' = \"Z\": no row"},
      {variant("\"from_row\": \"A\"", "\"from_row\": \"B\""), "from itself"},
      {variant("\"w1\": 1, \"w2\": 0", "\"w1\": {\"from_row\": \"B\", \"metric\": \"length\"}"),
       "cycle"},
      {variant("\"w1\": 1, \"w2\": 0", "\"w1\": -1, \"w2\": 0"), "parameter 'w1' = -1"},
      {variant("\"radius\": {", "\"radios\": {"), "has no parameter 'radios'"},
  };
  for (const auto& c : cases) {
    const std::string message = validationError(c.text);
    EXPECT_NE(message.find(c.expected), std::string::npos)
        << "expected '" << c.expected << "' in: " << message;
    EXPECT_NE(message.find("t.json"), std::string::npos) << message;
  }
  EXPECT_TRUE(validateTableDefinition(parseOk(kGood), builtinSolvers(), kScenarios).ok());
}

ResultRow okRow(const std::string& scenario, const std::string& solver, const std::string& params,
                double max_curvature) {
  return testing::okRow(scenario, solver, params, 6.0, max_curvature);
}

TEST(TableDefinition, DerivedParametersComeFromTheNamedRowOfTheSameScenario) {
  const TableDefinition table = parseOk(kGood);
  std::vector<ResultRow> results = {
      okRow("s1", "composite", "w1=1;w2=0", 0.5),
      okRow("s2", "composite", "w1=1;w2=0", 0.25),
      okRow("s1", "dubins", "radius=2", 0.5),
      okRow("s2", "dubins", "radius=4", 0.25),
  };
  auto s1 = resolveRowSettings(table, table.rows[1], "s1", results);
  ASSERT_TRUE(s1.ok()) << s1.error();
  EXPECT_EQ(std::get<double>(s1->at("radius")), 2.0);  // 1 / 0.5
  auto s2 = resolveRowSettings(table, table.rows[1], "s2", results);
  ASSERT_TRUE(s2.ok()) << s2.error();
  EXPECT_EQ(std::get<double>(s2->at("radius")), 4.0);

  EXPECT_EQ(findRowResult(table, table.rows[1], "s2", results), &results[3]);
  EXPECT_EQ(findRowResult(table, table.rows[0], "s1", results), &results[0]);
  EXPECT_EQ(findRowResult(table, table.rows[2], "s1", results), nullptr);  // w1=0;w2=1 not run

  // The dependency failed: the error says so, and the dependent row has no result by params.
  results[1].status = "not_converged";
  results[1].message = "stopped";
  results[1].metrics.reset();
  auto failed = resolveRowSettings(table, table.rows[1], "s2", results);
  ASSERT_FALSE(failed.ok());
  EXPECT_NE(failed.error().find("row 'A' failed (not_converged: stopped)"), std::string::npos)
      << failed.error();
  EXPECT_EQ(findRowResult(table, table.rows[1], "s2", results), nullptr);
  // ... unless the runner recorded the failure under the row's label.
  ResultRow labelled;
  labelled.scenario = "s2";
  labelled.solver = "dubins";
  labelled.setting = "B";
  labelled.status = "error";
  results.push_back(labelled);
  EXPECT_EQ(findRowResult(table, table.rows[1], "s2", results), &results.back());

  auto missing = resolveRowSettings(table, table.rows[1], "s3", results);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().find("row 'A' has no result"), std::string::npos) << missing.error();
}

TEST(TableDefinition, CommittedTablesValidateAgainstBuiltinSolversAndCorpus) {
  const std::filesystem::path root = SMOOTHBENCH_SOURCE_DIR;
  std::vector<std::string> names;
  const Corpus corpus = loadCorpus({root / "data" / "scenarios"});
  ASSERT_TRUE(corpus.bad_files.empty());
  for (const auto& problem : corpus.scenarios) names.push_back(problem.name);
  auto tables = loadTableDefinitions(root / "data" / "tables");
  ASSERT_TRUE(tables.ok()) << tables.error();
  std::vector<std::string> ids;
  for (const auto& table : *tables) {
    ids.push_back(table.id);
    auto status = validateTableDefinition(table, builtinSolvers(), names);
    EXPECT_TRUE(status.ok()) << status.error();
  }
  EXPECT_EQ(ids, (std::vector<std::string>{"fig14", "frontier-table3", "frontier", "sweep",
                                           "table1", "table2", "table3", "table4"}));
}

}  // namespace
}  // namespace smoothbench
