// JSON writers: the documented shapes, the strings "nan", "inf", "-inf" for non-finite numbers
// (null only for an absent value), and doubles that read back bit for bit.
#include "bench/io/json_output.hpp"

#include "bench/io/path_json.hpp"
#include "bench/io/solver_json.hpp"
#include "bench/results/result_schema.hpp"
#include "support/points.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

namespace smoothbench {
namespace {

using testing::point;

TEST(JsonWriter, DoublesReadBackBitForBit) {
  std::mt19937_64 rng(12345);
  int checked = 0;
  while (checked < 20000) {
    const std::uint64_t bits = rng();
    double x = 0.0;
    std::memcpy(&x, &bits, sizeof x);
    if (!std::isfinite(x)) continue;
    const double y = nlohmann::json::parse(numberToJson(x).dump()).get<double>();
    ASSERT_EQ(std::memcmp(&x, &y, sizeof x), 0) << numberToJson(x).dump();
    ++checked;
  }
  for (double x : {0.1, 1.0 / 3.0, 5e-324, std::numeric_limits<double>::max(), -0.0, 1e-300}) {
    const double y = nlohmann::json::parse(numberToJson(x).dump()).get<double>();
    EXPECT_EQ(std::memcmp(&x, &y, sizeof x), 0) << numberToJson(x).dump();
  }
  EXPECT_EQ(numberToJson(0.1).dump(), "0.1");  // shortest form, not 17 digits
}

TEST(JsonWriter, NonFiniteBecomesAStringAndAbsentNull) {
  EXPECT_EQ(numberToJson(std::nan("")), "nan");
  EXPECT_EQ(numberToJson(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(numberToJson(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_TRUE(numberToJson(std::optional<double>{}).is_null());
  EXPECT_EQ(pointToJson(point(1, std::nan(""))).dump(), "[1.0,\"nan\"]");
  // The reader takes back exactly these three strings, and nothing else, as numbers.
  for (const char* text : {"nan", "inf", "-inf"}) {
    const double value = *nonFiniteFromText(text);
    EXPECT_EQ(numberToJson(value), text);
  }
  EXPECT_FALSE(nonFiniteFromText("NaN").has_value());
  EXPECT_FALSE(nonFiniteFromText("infinity").has_value());
}

TEST(JsonWriter, SegmentShapes) {
  ControlPoints points(3, 2);
  points << 0, 0, 1, 2, 3, 0;
  const Segment bezier = BezierSegment{BezierCurve(points)};
  const Segment arc = ArcSegment{point(1, 2, 3), 2.0, 0.5, -1.5, 0.25};
  const Segment line = LineSegment{point(0, 0), point(4, 1)};
  Path path;
  path.segments = {bezier, arc, line};
  const OutputJson j = pathToJson(path);
  EXPECT_EQ(j.dump(),
            R"([{"type":"bezier","control_points":[[0.0,0.0],[1.0,2.0],[3.0,0.0]]},)"
            R"({"type":"arc","center":[1.0,2.0,3.0],"radius":2.0,"start_angle":0.5,"sweep":-1.5,)"
            R"("climb":0.25},{"type":"line","start":[0.0,0.0],"end":[4.0,1.0]}])");
  EXPECT_TRUE(singleCurveControlPointsToJson(path).is_null());
  Path one_curve;
  one_curve.segments = {bezier};
  EXPECT_EQ(singleCurveControlPointsToJson(one_curve), j[0]["control_points"]);
  EXPECT_TRUE(pathToJson(Path{}).is_array());
  EXPECT_TRUE(pathToJson(Path{}).empty());
}

TEST(JsonWriter, MetricsDiagnosticsAndParams) {
  PathMetrics m;
  m.length = 2.5;
  m.e1 = 4.0;
  m.curvature_jumps = 2;
  m.start_heading_error_deg = std::nan("");  // a tangent that vanishes
  const OutputJson metrics = metricsToJson(m);
  EXPECT_EQ(metrics["length"], 2.5);
  EXPECT_EQ(metrics["e1"], 4.0);
  EXPECT_TRUE(metrics["e2"].is_null());
  EXPECT_TRUE(metrics["min_speed"].is_null());
  EXPECT_EQ(metrics["curvature_jumps"], 2);
  EXPECT_EQ(metrics["start_heading_error_deg"], "nan");
  EXPECT_EQ(metrics.begin().key(), "length");  // column order

  Diagnostics d;
  d.set("zeta", std::int64_t{3});
  d.set("alpha", 0.5);
  d.set("code", std::string("SUCCESS"));
  d.set("residual", std::nan(""));
  EXPECT_EQ(diagnosticsToJson(d).dump(),
            R"({"zeta":3,"alpha":0.5,"code":"SUCCESS","residual":"nan"})");
  EXPECT_EQ(diagnosticsToJson(Diagnostics{}).dump(), "{}");
  // Read back in the same order, integers as integers; null (how NaN was written before) is NaN.
  const InputJson document =
      InputJson::parse(R"({"zeta":3,"alpha":0.5,"code":"SUCCESS","residual":"nan","old":null})");
  const auto back = readDiagnostics(JsonCursor(document, "d"));
  ASSERT_TRUE(back.ok()) << back.error();
  ASSERT_EQ(back->entries().size(), 5u);
  EXPECT_EQ(back->entries()[0].first, "zeta");
  EXPECT_EQ(std::get<std::int64_t>(back->entries()[0].second), 3);
  EXPECT_EQ(std::get<std::string>(back->entries()[2].second), "SUCCESS");
  EXPECT_TRUE(std::isnan(std::get<double>(back->entries()[3].second)));
  EXPECT_TRUE(std::isnan(std::get<double>(back->entries()[4].second)));

  const ParamSettings settings{{"w2", 0.8}, {"w1", 0.2}, {"mode", std::string("hermite")}};
  EXPECT_EQ(paramsToJson(settings).dump(), R"({"mode":"hermite","w1":0.2,"w2":0.8})");
  EXPECT_EQ(paramsToJson({}).dump(), "{}");

  // A plain (sorted) nlohmann::json can take the ordered output.
  const nlohmann::json plain = diagnosticsToJson(d);
  EXPECT_EQ(plain.dump(), R"({"alpha":0.5,"code":"SUCCESS","residual":"nan","zeta":3})");
}

TEST(JsonWriter, OneMemberPerLine) {
  OutputJson j;
  j["name"] = "a";
  j["points"] = OutputJson::parse("[[0.5, 1], [2, 3]]");
  j["empty"] = OutputJson::object();
  const std::string text = dumpOneMemberPerLine(j);
  EXPECT_EQ(text, "{\n  \"name\": \"a\",\n  \"points\": [[0.5,1],[2,3]],\n  \"empty\": {}\n}");
  EXPECT_EQ(OutputJson::parse(text), j);
  EXPECT_EQ(dumpOneMemberPerLine(OutputJson::object()), "{}");
  EXPECT_EQ(dumpOneMemberPerLine(OutputJson::array({1, 2})), "[1,2]");
}

}  // namespace
}  // namespace smoothbench
