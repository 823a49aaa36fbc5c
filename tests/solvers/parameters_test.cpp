// The parameter layer: ranges with an open or closed bound at each end, checked at and beside
// each end (std::nextafter gives the neighbouring doubles); their printed form; resolveParams'
// messages (parameter, value, rule) and defaults; ParamValues made only by resolveParams.
#include "solvers/parameters.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

namespace smoothbench {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double below(double x) {
  return std::nextafter(x, -kInf);
}
double above(double x) {
  return std::nextafter(x, kInf);
}

struct EndCase {
  const char* name;
  ParamRange range;
  bool lower_included;
  bool upper_included;
  const char* text;
};

// Each kind on (2, 10): whether each end is in the range, from the definition of the interval.
const std::vector<EndCase>& endCases() {
  static const std::vector<EndCase> cases{
      {"closed", ParamRange::closed(2.0, 10.0), true, true, "[2, 10]"},
      {"open", ParamRange::open(2.0, 10.0), false, false, "(2, 10)"},
      {"openClosed", ParamRange::openClosed(2.0, 10.0), false, true, "(2, 10]"},
      {"closedOpen", ParamRange::closedOpen(2.0, 10.0), true, false, "[2, 10)"},
  };
  return cases;
}

TEST(ParamRange, EachKindAtAndBesideEachEnd) {
  for (const EndCase& c : endCases()) {
    SCOPED_TRACE(c.name);
    EXPECT_FALSE(c.range.contains(below(2.0)));
    EXPECT_EQ(c.range.contains(2.0), c.lower_included);
    EXPECT_TRUE(c.range.contains(above(2.0)));
    EXPECT_TRUE(c.range.contains(6.0));
    EXPECT_TRUE(c.range.contains(below(10.0)));
    EXPECT_EQ(c.range.contains(10.0), c.upper_included);
    EXPECT_FALSE(c.range.contains(above(10.0)));
    EXPECT_FALSE(c.range.contains(std::numeric_limits<double>::quiet_NaN()));
  }
}

TEST(ParamRange, OpenAtZeroRefusesZeroButNotTheSmallestPositiveDouble) {
  const ParamRange radius = ParamRange::openClosed(0.0, 1e9);
  EXPECT_FALSE(radius.contains(0.0));
  EXPECT_FALSE(radius.contains(-0.0));
  EXPECT_TRUE(radius.contains(std::numeric_limits<double>::denorm_min()));
  EXPECT_TRUE(radius.contains(1e9));
  EXPECT_FALSE(radius.contains(kInf));
}

TEST(ParamRange, PrintedFormShowsEachEndAsDeclared) {
  for (const EndCase& c : endCases()) EXPECT_EQ(c.range.text(), c.text) << c.name;
  EXPECT_EQ(ParamRange::openClosed(0.0, 1e9).text(), "(0, 1e+09]");
  EXPECT_EQ(ParamRange::closed(-360.0, 0.5).text(), "[-360, 0.5]");
  EXPECT_EQ(endName(ParamRange::End::kOpen), "open");
  EXPECT_EQ(endName(ParamRange::End::kClosed), "closed");
}

std::vector<ParamSpec> radiusSpecs() {
  return {ParamSpec::real("radius", 1.0, ParamRange::openClosed(0.0, 1e9), "radius, metres"),
          ParamSpec::integer("count", 3, 1, 10, "how many"),
          ParamSpec::choice("mode", {"fast", "exact"}, "exact", "how")};
}

std::string errorFor(const ParamSettings& given) {
  const auto values = resolveParams(radiusSpecs(), given);
  return values.ok() ? std::string("(accepted)") : values.error();
}

TEST(ResolveParams, RangeErrorsNameParameterValueAndPrintedRange) {
  EXPECT_EQ(errorFor({{"radius", 0.0}}), "parameter 'radius' = 0: must be in (0, 1e+09]");
  EXPECT_EQ(errorFor({{"radius", -2.5}}), "parameter 'radius' = -2.5: must be in (0, 1e+09]");
  EXPECT_EQ(errorFor({{"radius", above(1e9)}}),
            "parameter 'radius' = 1000000000.0000001: must be in (0, 1e+09]");
  EXPECT_EQ(errorFor({{"radius", 1e9}}), "(accepted)");
  EXPECT_EQ(errorFor({{"radius", 1e-300}}), "(accepted)");
  EXPECT_EQ(errorFor({{"radius", kInf}}), "parameter 'radius' = inf: must be finite");
  EXPECT_EQ(errorFor({{"radius", std::numeric_limits<double>::quiet_NaN()}}),
            "parameter 'radius' = nan: must be finite");
}

TEST(ResolveParams, IntegersAreClosedAtBothEnds) {
  EXPECT_EQ(errorFor({{"count", 1.0}}), "(accepted)");
  EXPECT_EQ(errorFor({{"count", 10.0}}), "(accepted)");
  EXPECT_EQ(errorFor({{"count", 0.0}}), "parameter 'count' = 0: must be in [1, 10]");
  EXPECT_EQ(errorFor({{"count", 11.0}}), "parameter 'count' = 11: must be in [1, 10]");
  EXPECT_EQ(errorFor({{"count", 2.5}}), "parameter 'count' = 2.5: must be an integer");
}

TEST(ResolveParams, TypesChoicesAndUnknownNames) {
  EXPECT_EQ(errorFor({{"radius", std::string("big")}}),
            "parameter 'radius' = 'big': must be a number");
  EXPECT_EQ(errorFor({{"mode", std::string("slow")}}),
            "parameter 'mode' = 'slow': must be one of fast, exact");
  EXPECT_EQ(errorFor({{"mode", 1.0}}), "parameter 'mode' = 1: must be one of fast, exact");
  EXPECT_EQ(errorFor({{"size", 1.0}}),
            "parameter 'size': unknown; known parameters: radius, count, mode");
}

TEST(ResolveParams, FillsDefaultsAndKeepsGivenValues) {
  const auto values = resolveParams(radiusSpecs(), {{"radius", 2.0}});
  ASSERT_TRUE(values.ok()) << values.error();
  EXPECT_EQ(values->real("radius"), 2.0);
  EXPECT_EQ(values->integer("count"), 3);
  EXPECT_EQ(values->choice("mode"), "exact");
  EXPECT_EQ(values->all().size(), 3u);
  EXPECT_THROW(values->real("size"), std::logic_error);
}

// A solver reads only checked values: a ParamValues cannot be made from unchecked settings.
static_assert(!std::is_constructible_v<ParamValues, ParamSettings>);
static_assert(std::is_default_constructible_v<ParamValues>);

TEST(ResolveParams, AnEmptyParamValuesHoldsNothing) {
  const ParamValues empty;
  EXPECT_FALSE(empty.has("radius"));
  EXPECT_THROW(empty.real("radius"), std::logic_error);
}

TEST(ResolveParams, ValuesReadByIndexFromTheSpecsTheyWereResolvedFrom) {
  const std::vector<ParamSpec>& specs = radiusSpecs();
  const auto values = resolveParams(specs, {{"radius", 2.5}});
  ASSERT_TRUE(values.ok()) << values.error();
  EXPECT_TRUE(values->resolvedFrom(specs));
  const std::vector<ParamSpec> copy = specs;  // equal, but another object: read by name only
  EXPECT_FALSE(values->resolvedFrom(copy));
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (specs[i].type == ParamType::kChoice) {
      EXPECT_THROW(values->realAt(i), std::logic_error) << specs[i].name;
    } else {
      EXPECT_EQ(values->realAt(i), values->real(specs[i].name)) << specs[i].name;
    }
  }
  EXPECT_THROW(values->realAt(specs.size()), std::logic_error);
  const ParamValues copied = *values;  // a copy keeps both forms
  EXPECT_TRUE(copied.resolvedFrom(specs));
  EXPECT_EQ(copied.realAt(0), values->realAt(0));
  EXPECT_FALSE(ParamValues().resolvedFrom(specs));
}

}  // namespace
}  // namespace smoothbench
