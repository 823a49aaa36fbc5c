// Parsing a table definition in a test: the definition when it parses (a failed expectation, and
// an empty definition, when not), or the error message when it must not parse.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "bench/tables/table_definition.hpp"

namespace smoothbench::testing {

inline TableDefinition parseOk(const std::string& text) {
  auto table = parseTableDefinition(text, "t.json");
  EXPECT_TRUE(table.ok()) << (table.ok() ? "" : table.error());
  return table.ok() ? *table : TableDefinition{};
}

inline std::string parseError(const std::string& text) {
  auto table = parseTableDefinition(text, "t.json");
  EXPECT_FALSE(table.ok());
  return table.ok() ? "" : table.error();
}

}  // namespace smoothbench::testing
