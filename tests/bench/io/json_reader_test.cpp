// The JSON reading layer: a cursor knows where it is ("rows[1].path[0].end[1]") and every typed
// read that fails names the document, that path, the value and the rule; overflowing literals
// are located; non-finite numbers are read in this project's convention.
#include "bench/io/json_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace smoothbench {
namespace {

InputJson parse(const std::string& text) {
  auto document = parseJsonDocument(text, "doc.json");
  if (!document) throw std::runtime_error(document.error());
  return std::move(*document);
}

TEST(JsonCursor, PathsOfMembersAndElements) {
  const InputJson document = parse(R"({"rows": [{}, {"path": [{"end": [1, "x"]}]}]})");
  const JsonCursor root(document, "doc.json");
  const JsonCursor coordinate =
      root.member("rows").element(1).member("path").element(0).member("end").element(1);
  EXPECT_EQ(coordinate.path(), "rows[1].path[0].end[1]");
  const auto number = coordinate.number();
  ASSERT_FALSE(number.ok());
  EXPECT_EQ(number.error(), "doc.json: field 'rows[1].path[0].end[1]' = \"x\": must be a number");
  EXPECT_EQ(root.error("must be an array").message,
            "doc.json: top level = {\"rows\":[{},{\"path\":[{\"end\":[1,\"x\"]}]}]}: must be an "
            "array");
}

TEST(JsonCursor, MissingMembersAndOutOfRangeElements) {
  const InputJson document = parse(R"({"a": [1], "n": null})");
  const JsonCursor root(document, "doc.json");
  EXPECT_TRUE(root.member("b").missing());
  EXPECT_TRUE(root.member("b").absent());
  EXPECT_FALSE(root.member("n").missing());
  EXPECT_TRUE(root.member("n").absent());
  EXPECT_TRUE(root.member("a").element(1).missing());
  EXPECT_TRUE(root.member("a").member("x").missing());  // a member of an array
  EXPECT_EQ(root.member("b").missingError("a number").message,
            "doc.json: field 'b' = (missing): required, a number");
  EXPECT_EQ(root.member("a").size(), 1u);
  EXPECT_EQ(root.member("n").size(), 0u);
}

TEST(JsonCursor, TypedReads) {
  const InputJson document =
      parse(R"({"i": 3, "f": 2.5, "s": "t", "b": true, "nan": "nan", "inf": "-inf",
                "p2": [1, 2], "p3": [1, 2, 3], "p1": [1], "pn": [1, null]})");
  const JsonCursor root(document, "d");
  EXPECT_EQ(*root.member("i").integer(), 3);
  EXPECT_FALSE(root.member("f").integer().ok());  // 2.5 is not an integer
  EXPECT_EQ(*root.member("f").number(), 2.5);
  EXPECT_EQ(*root.member("i").number(), 3.0);
  EXPECT_EQ(*root.member("s").string(), "t");
  EXPECT_TRUE(*root.member("b").boolean());
  EXPECT_FALSE(root.member("s").boolean().ok());
  EXPECT_TRUE(std::isnan(*root.member("nan").numberOrNonFinite()));
  EXPECT_EQ(*root.member("inf").numberOrNonFinite(), -HUGE_VAL);
  EXPECT_FALSE(root.member("nan").number().ok());  // only where the convention applies
  EXPECT_FALSE(root.member("s").numberOrNonFinite().ok());
  EXPECT_EQ(root.member("p2").point()->size(), 2);
  EXPECT_EQ(root.member("p3").point(3)->size(), 3);
  EXPECT_EQ(root.member("p3").point(2).error(), "d: field 'p3' = [1,2,3]: must have 2 coordinates");
  EXPECT_FALSE(root.member("p1").point().ok());
  EXPECT_EQ(root.member("pn").point().error(), "d: field 'pn[1]' = null: must be a number");
  EXPECT_TRUE(std::isnan((*root.member("pn").point(0, true))[1]));
}

TEST(JsonCursor, UnknownKeysAndExtensionKeys) {
  const InputJson document = parse(R"({"a": 1, "x-note": "free", "zz": [1, 2]})");
  const JsonCursor root(document, "d");
  EXPECT_TRUE(root.checkKeys({"a", "zz"}).ok());
  const auto status = root.checkKeys({"a", "b"});
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error(),
            "d: field 'zz' = [1,2]: unknown key (known keys: a, b; prefix custom keys with 'x-')");
}

TEST(JsonDocument, ParseErrorsSayWhere) {
  EXPECT_EQ(parseJsonDocument(" \n", "e.json").error(),
            "e.json: empty file: expected one JSON object");
  const auto malformed = parseJsonDocument(R"({"a": [1, 2,})", "m.json");
  ASSERT_FALSE(malformed.ok());
  EXPECT_EQ(malformed.error().rfind("m.json: malformed JSON: ", 0), 0u) << malformed.error();
  EXPECT_NE(malformed.error().find("line 1"), std::string::npos) << malformed.error();
  const auto overflow = parseJsonDocument(R"({"a": {"b": [0, -1e999]}})", "o.json");
  ASSERT_FALSE(overflow.ok());
  EXPECT_EQ(overflow.error(),
            "o.json: field 'a.b[1]' = -1e999: must be a finite number (overflows a double)");
  // Members keep the file's order.
  const InputJson ordered = parse(R"({"z": 1, "a": 2})");
  EXPECT_EQ(ordered.begin().key(), "z");
}

TEST(JsonDocument, LongValuesAreShortenedInMessages) {
  InputJson document = InputJson::array();
  for (int i = 0; i < 100; ++i) document.push_back(i);
  const std::string shown = shortJsonText(document);
  EXPECT_EQ(shown.size(), 83u);
  EXPECT_EQ(shown.substr(shown.size() - 3), "...");
}

}  // namespace
}  // namespace smoothbench
