// CSV quoting of every special character alone (issue 25): a comma, a double quote, a bare
// carriage return and a bare line feed each make a field quoted (RFC 4180; inner quotes doubled),
// and each is read back as one field of one record, written alone in a field, at its start, in
// its middle and at its end, through quoteCsvField/splitCsv and through results.csv (the message
// column). A test with "\r\n" or with a comma beside the quote cannot tell whether each character
// alone is handled; these can.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bench/io/csv.hpp"
#include "bench/results/results_io.hpp"

namespace smoothbench {
namespace {

struct Special {
  const char* name;
  std::string character;
};

const std::vector<Special>& specials() {
  static const std::vector<Special> all = {
      {"comma", ","}, {"double quote", "\""}, {"bare CR", "\r"}, {"bare LF", "\n"}};
  return all;
}

// The field with `c` alone, at the start, in the middle and at the end.
std::vector<std::string> placements(const std::string& c) {
  return {c, c + "abc", "ab" + c + "cd", "abc" + c, c + c};
}

// RFC 4180 by hand: quotes around, each quote doubled.
std::string quotedByHand(const std::string& field) {
  std::string out = "\"";
  for (char ch : field) {
    out += ch;
    if (ch == '"') out += '"';
  }
  return out + "\"";
}

TEST(CsvQuoting, EachSpecialCharacterAloneMakesTheFieldQuoted) {
  for (const Special& special : specials()) {
    for (const std::string& field : placements(special.character)) {
      SCOPED_TRACE(std::string(special.name) + " in [" + field + "]");
      EXPECT_EQ(quoteCsvField(field), quotedByHand(field));
    }
  }
  // Nothing else is quoted: tabs, spaces, semicolons, non-ASCII.
  for (const std::string field : {"a b", "a\tb", "a;b", "κ ≤ 1", "", "'single'"}) {
    EXPECT_EQ(quoteCsvField(field), field);
  }
}

TEST(CsvQuoting, EachSpecialCharacterAloneReadsBackAsOneField) {
  for (const Special& special : specials()) {
    for (const std::string& field : placements(special.character)) {
      SCOPED_TRACE(std::string(special.name) + " in [" + field + "]");
      const std::string text = csvLine({"before", field, "after"}) + csvLine({"x", "y", "z"});
      const auto records = splitCsv(text, "t.csv");
      ASSERT_TRUE(records.ok()) << records.error();
      ASSERT_EQ(records->size(), 2u);
      EXPECT_EQ((*records)[0], (std::vector<std::string>{"before", field, "after"}));
      EXPECT_EQ((*records)[1], (std::vector<std::string>{"x", "y", "z"}));
    }
  }
}

TEST(CsvQuoting, EachSpecialCharacterAloneSurvivesResultsCsv) {
  std::vector<ResultRow> rows;
  for (const Special& special : specials()) {
    for (const std::string& field : placements(special.character)) {
      ResultRow row;
      row.scenario = "s";  // appended: GCC 12 warns falsely on "s" + std::string
      row.scenario += std::to_string(rows.size());
      row.solver = "dubins";
      row.params = "radius=1";
      row.status = "internal_error";
      row.message = field;
      row.setting = field;
      rows.push_back(row);
    }
  }
  const std::string csv = formatResultsCsv(rows);
  const auto back = parseResultsCsv(csv, "results.csv");
  ASSERT_TRUE(back.ok()) << back.error();
  ASSERT_EQ(back->rows.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(back->rows[i].message, rows[i].message) << "row " << i;
    EXPECT_EQ(back->rows[i].setting, rows[i].setting) << "row " << i;
    EXPECT_EQ(back->rows[i].scenario, rows[i].scenario) << "row " << i;
  }
}

// A reader's view of an unquoted special character: a bare CR or LF ends the record there, a
// quote inside an unquoted field is an error (so an unquoted writer could never pass the tests
// above by luck).
TEST(CsvQuoting, UnquotedSpecialCharactersAreNotOneField) {
  for (const char* text : {"a,b\rc\n", "a,b\nc\n"}) {
    const auto records = splitCsv(text, "t.csv");
    ASSERT_TRUE(records.ok()) << records.error();
    EXPECT_EQ(records->size(), 2u) << text;
  }
  const auto quote = splitCsv("a,b\"c\n", "t.csv");
  EXPECT_FALSE(quote.ok());
}

}  // namespace
}  // namespace smoothbench
