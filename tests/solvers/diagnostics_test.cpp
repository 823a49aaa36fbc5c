// Diagnostics: insertion order, add() of new keys, replacement in place, the move from inline
// storage to the heap past kInlineCapacity entries, and copies and moves of both forms.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <utility>

#include "solvers/solver.hpp"

namespace smoothbench {
namespace {

// "k<i>" (appended: "k" + std::string trips GCC 12's -Wrestrict).
std::string key(int i) {
  std::string text = "k";
  text += std::to_string(i);
  return text;
}

// "text <i>".
std::string text(int i) {
  std::string out = "text ";
  out += std::to_string(i);
  return out;
}

// Entries "k0" .. "k<count-1>" with values 0, 1.5, "text 2", 3, 4.5, ... (the three kinds in turn).
Diagnostics numbered(int count) {
  Diagnostics d;
  for (int i = 0; i < count; ++i) {
    if (i % 3 == 0) d.set(key(i), static_cast<std::int64_t>(i));
    if (i % 3 == 1) d.set(key(i), i + 0.5);
    if (i % 3 == 2) d.set(key(i), text(i));
  }
  return d;
}

void expectNumbered(const Diagnostics& d, int count) {
  ASSERT_EQ(d.entries().size(), static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    const auto& [name, value] = d.entries()[static_cast<std::size_t>(i)];
    EXPECT_EQ(name, key(i));
    if (i % 3 == 0) {
      EXPECT_EQ(std::get<std::int64_t>(value), i);
    } else if (i % 3 == 1) {
      EXPECT_EQ(std::get<double>(value), i + 0.5);
    } else {
      EXPECT_EQ(std::get<std::string>(value), text(i));
    }
    EXPECT_EQ(d.find(name), &value);
  }
  EXPECT_EQ(d.find("absent"), nullptr);
}

TEST(Diagnostics, KeepsInsertionOrderInlineAndOnTheHeap) {
  for (int count : {0, 1, 3, 4, 5, 9, 20}) {
    SCOPED_TRACE(count);
    expectNumbered(numbered(count), count);
  }
  static_assert(Diagnostics::kInlineCapacity == 4, "the cases above straddle it");
}

// add() (no lookup) builds the same list as set() of new keys, inline and past the capacity.
TEST(Diagnostics, AddingNewKeysGivesTheListSetGives) {
  for (int count : {0, 1, 4, 5, 9}) {
    SCOPED_TRACE(count);
    Diagnostics d;
    for (int i = 0; i < count; ++i) {
      if (i % 3 == 0) d.add(key(i), static_cast<std::int64_t>(i));
      if (i % 3 == 1) d.add(key(i), i + 0.5);
      if (i % 3 == 2) d.add(key(i), text(i));
    }
    expectNumbered(d, count);
    EXPECT_TRUE(d == numbered(count));
  }
}

TEST(Diagnostics, SettingAKeyAgainReplacesItsValueInPlace) {
  for (int count : {3, 4, 7}) {
    Diagnostics d = numbered(count);
    d.set("k1", std::string("replaced"));
    ASSERT_EQ(d.entries().size(), static_cast<std::size_t>(count)) << count;
    EXPECT_EQ(d.entries()[1].first, "k1");
    EXPECT_EQ(std::get<std::string>(d.entries()[1].second), "replaced");
    EXPECT_EQ(d.entries()[0].first, "k0");
    EXPECT_EQ(d.entries()[2].first, "k2");
  }
  // Filling the inline storage with a repeated key does not move it to the heap.
  Diagnostics d;
  for (int i = 0; i < 10; ++i) d.set("same", static_cast<std::int64_t>(i));
  ASSERT_EQ(d.entries().size(), 1u);
  EXPECT_EQ(std::get<std::int64_t>(d.entries()[0].second), 9);
}

TEST(Diagnostics, CopiesAndMovesKeepTheEntries) {
  for (int count : {2, 4, 6}) {
    SCOPED_TRACE(count);
    const Diagnostics original = numbered(count);
    Diagnostics copy(original);
    expectNumbered(copy, count);
    EXPECT_TRUE(copy == original);
    Diagnostics moved(std::move(copy));
    expectNumbered(moved, count);
    EXPECT_TRUE(copy.entries().empty());  // NOLINT(bugprone-use-after-move): specified empty
    Diagnostics assigned = numbered(5);
    assigned = original;
    expectNumbered(assigned, count);
    Diagnostics move_assigned = numbered(1);
    move_assigned = std::move(assigned);
    expectNumbered(move_assigned, count);
    move_assigned.set("extra", 1.0);  // still usable after all that
    EXPECT_EQ(move_assigned.entries().size(), static_cast<std::size_t>(count) + 1);
    EXPECT_FALSE(move_assigned == original);
  }
}

}  // namespace
}  // namespace smoothbench
