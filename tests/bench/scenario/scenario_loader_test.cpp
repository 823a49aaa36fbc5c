// Scenario loading: the format's semantics (poses → fixed control points, defaults) checked against
// hand-computed control points, and every bad input of the format's list rejected with a message
// that names the file, the field, the value and the rule.
#include "bench/scenario/scenario_loader.hpp"
#include "bench/scenario/corpus.hpp"
#include "support/points.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <tuple>

namespace smoothbench {
namespace {

using testing::point;

using Json = nlohmann::json;

const std::string kSource = "test/scenario.json";

Json minimal2d() {
  return Json::parse(R"({
    "name": "t-2d",
    "degree": 5,
    "start": {"position": [0, 0], "yaw_deg": 0},
    "goal": {"position": [3, 4], "yaw_deg": 90}
  })");
}

Json minimal3d() {
  return Json::parse(R"({
    "name": "t-3d",
    "degree": 7,
    "start": {"position": [1, 2, 3], "yaw_deg": 90, "pitch_deg": 30, "speed": 7},
    "goal": {"position": [4, 6, 3]}
  })");
}

Problem load(const Json& json) {
  auto problem = parseScenario(json.dump(), kSource);
  EXPECT_TRUE(problem.ok()) << problem.error();
  return problem.ok() ? problem.value() : Problem{};
}

// Asserts that loading fails and the message names the source, the field, the value and the rule.
void expectError(const std::string& text, const std::string& field, const std::string& value,
                 const std::string& rule_words) {
  auto problem = parseScenario(text, kSource);
  ASSERT_FALSE(problem.ok()) << "accepted: " << text;
  const std::string& message = problem.error();
  EXPECT_EQ(message.rfind(kSource + ": ", 0), 0u) << message;
  EXPECT_NE(message.find("field '" + field + "'"), std::string::npos) << message;
  EXPECT_NE(message.find("= " + value), std::string::npos) << message;
  EXPECT_NE(message.find(rule_words), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

void expectError(const Json& json, const std::string& field, const std::string& value,
                 const std::string& rule_words) {
  expectError(json.dump(), field, value, rule_words);
}

void expectRowNear(const ControlPoints& points, int row, const Point& expected) {
  ASSERT_EQ(points.cols(), expected.size());
  for (Eigen::Index c = 0; c < expected.size(); ++c) {
    EXPECT_NEAR(points(row, c), expected[c], 1e-14) << "p" << row << " coordinate " << c;
  }
}

// ---------------------------------------------------------------------------------------------
// Semantics

TEST(ScenarioLoader, MinimalScenarioGetsTheDocumentedDefaults) {
  const Problem p = load(minimal2d());
  EXPECT_EQ(p.name, "t-2d");
  EXPECT_EQ(p.source, kSource);
  EXPECT_EQ(p.dim, 2);
  EXPECT_EQ(p.degree, 5);
  EXPECT_FALSE(p.start.speed.has_value());
  EXPECT_FALSE(p.goal.speed.has_value());
  EXPECT_EQ(p.start.pitch_deg, 0.0);
  EXPECT_FALSE(p.end_curvature_zero);
  EXPECT_TRUE(p.control_points.empty());
  ASSERT_EQ(p.weights.size(), 1u);
  EXPECT_EQ(p.weights[0], (std::vector<double>{0.0, 1.0}));
  EXPECT_EQ(p.turning_radius, 1.0);
  EXPECT_EQ(p.max_climb_deg, 15.0);
  EXPECT_TRUE(p.obstacles.empty());
  EXPECT_TRUE(p.tags.empty());
}

TEST(ScenarioLoader, DefaultSpeedIsTheChordLength) {
  // Chord |(3,4) − (0,0)| = 5, n = 5: p1 = p0 + (5/5)·(1, 0), p4 = p5 − (5/5)·(0, 1).
  auto tmpl = bezierTemplate(load(minimal2d()));
  ASSERT_TRUE(tmpl.ok()) << tmpl.error();
  expectRowNear(tmpl->points, 0, point(0, 0));
  expectRowNear(tmpl->points, 1, point(1, 0));
  expectRowNear(tmpl->points, 4, point(3, 3));
  expectRowNear(tmpl->points, 5, point(3, 4));
  EXPECT_EQ(tmpl->movable, (1u << 2) | (1u << 3));
}

TEST(ScenarioLoader, GivenSpeedsSetTheInnerControlPoints) {
  Json j = minimal2d();
  j["start"]["speed"] = 10.0;  // p1 = p0 + (10/5)·(cos 90°, sin 90°) = (0, 2)
  j["start"]["yaw_deg"] = 90;
  j["goal"]["speed"] = 2.5;  // p4 = p5 − (2.5/5)·(cos 180°, sin 180°) = (3.5, 4)
  j["goal"]["yaw_deg"] = 180;
  const Problem p = load(j);
  EXPECT_EQ(p.start.speed, 10.0);
  auto tmpl = bezierTemplate(p);
  ASSERT_TRUE(tmpl.ok()) << tmpl.error();
  expectRowNear(tmpl->points, 1, point(0, 2));
  expectRowNear(tmpl->points, 4, point(3.5, 4));
}

TEST(ScenarioLoader, ZeroCurvatureEndsFixP2AndPnMinus2OnTheTangents) {
  Json j = minimal2d();
  j["degree"] = 6;
  j["start"]["speed"] = 12;  // p1 = (2, 0), p2 = 2p1 − p0 = (4, 0)
  j["goal"]["speed"] = 6;    // p5 = (3, 4) − (0, 1) = (3, 3), p4 = 2p5 − p6 = (3, 2)
  j["end_curvature_zero"] = true;
  const Problem p = load(j);
  EXPECT_TRUE(p.end_curvature_zero);
  auto tmpl = bezierTemplate(p);
  ASSERT_TRUE(tmpl.ok()) << tmpl.error();
  expectRowNear(tmpl->points, 1, point(2, 0));
  expectRowNear(tmpl->points, 2, point(4, 0));
  expectRowNear(tmpl->points, 4, point(3, 2));
  expectRowNear(tmpl->points, 5, point(3, 3));
  EXPECT_EQ(tmpl->movable, 1u << 3);
}

TEST(ScenarioLoader, ThreeDimensionalPosesUseYawAndPitch) {
  const Problem p = load(minimal3d());
  EXPECT_EQ(p.dim, 3);
  EXPECT_EQ(p.start.pitch_deg, 30.0);
  EXPECT_EQ(p.goal.pitch_deg, 0.0);  // default
  auto tmpl = bezierTemplate(p);
  ASSERT_TRUE(tmpl.ok()) << tmpl.error();
  // u_s = (cos30 cos90, cos30 sin90, sin30) = (0, √3/2, 1/2); v_s/n = 7/7 = 1.
  expectRowNear(tmpl->points, 1, point(1, 2 + std::sqrt(3.0) / 2, 3.5));
  // Goal: yaw 0, pitch 0 (default), speed = chord |(3, 4, 0)| = 5: p6 = p7 − (5/7)·(1, 0, 0).
  expectRowNear(tmpl->points, 6, point(4 - 5.0 / 7.0, 6, 3));
}

TEST(ScenarioLoader, OptionalFieldsAreRead) {
  Json j = minimal2d();
  j["description"] = "free text";
  j["weights"] = Json::parse("[[1, 0], [0.2, 0.8, 0.1], [0, 0, 0, 1]]");
  j["turning_radius"] = 2.5;
  j["max_climb_deg"] = 20;
  j["obstacles"] = Json::parse(R"([{"center": [1, 1], "radius": 0.25}])");
  j["tags"] = Json::parse(R"(["table1", "2d"])");
  const Problem p = load(j);
  EXPECT_EQ(p.description, "free text");
  ASSERT_EQ(p.weights.size(), 3u);
  EXPECT_EQ(p.weights[1], (std::vector<double>{0.2, 0.8, 0.1}));
  EXPECT_EQ(p.weights[2].size(), 4u);
  EXPECT_EQ(p.turning_radius, 2.5);
  EXPECT_EQ(p.max_climb_deg, 20.0);
  ASSERT_EQ(p.obstacles.size(), 1u);
  EXPECT_EQ(p.obstacles[0].center, point(1, 1));
  EXPECT_EQ(p.obstacles[0].radius, 0.25);
  EXPECT_EQ(p.tags, (std::vector<std::string>{"table1", "2d"}));
}

TEST(ScenarioLoader, ExplicitControlPointsWithNullsAreMovable) {
  Json j = minimal2d();
  j["control_points"] = Json::parse("[[0, 0], [1, 0], null, [2, 2], null, [3, 4]]");
  const Problem p = load(j);
  ASSERT_EQ(p.control_points.size(), 6u);
  EXPECT_FALSE(p.control_points[2].has_value());
  ASSERT_TRUE(p.control_points[3].has_value());
  EXPECT_EQ(*p.control_points[3], point(2, 2));
  auto tmpl = bezierTemplate(p);
  ASSERT_TRUE(tmpl.ok()) << tmpl.error();
  EXPECT_EQ(tmpl->movable, (1u << 2) | (1u << 4));
  expectRowNear(tmpl->points, 3, point(2, 2));
}

// A pure Bézier problem may omit start and goal: the poses are those that fix exactly the given
// end points and their neighbours (position, heading along the first leg, speed n·|p1 − p0|), so
// the template is the same as with the control points alone.
TEST(ScenarioLoader, PosesAreDerivedFromControlPointsWhenOmitted) {
  Json j = Json::parse(R"({
    "name": "t-points", "degree": 5,
    "control_points": [[1, 1], [2, 2], null, null, [6, 1], [6, -1]]
  })");
  const Problem p = load(j);
  EXPECT_EQ(p.dim, 2);
  EXPECT_EQ(p.start.position, point(1, 1));
  EXPECT_NEAR(p.start.yaw_deg, 45.0, 1e-12);
  EXPECT_NEAR(*p.start.speed, 5 * std::sqrt(2.0), 1e-12);
  EXPECT_EQ(p.goal.position, point(6, -1));
  EXPECT_NEAR(p.goal.yaw_deg, -90.0, 1e-12);
  EXPECT_NEAR(*p.goal.speed, 10.0, 1e-12);
  // The derived poses alone (no control points) fix the same four points.
  Problem from_poses = p;
  from_poses.control_points.clear();
  const auto a = bezierTemplate(p).value();
  const auto b = bezierTemplate(from_poses).value();
  for (int row : {0, 1, 4, 5}) {
    EXPECT_LT((a.points.row(row) - b.points.row(row)).norm(), 1e-12) << row;
  }

  Json spatial = Json::parse(R"({
    "name": "t-points-3d", "degree": 4,
    "start": {"position": [0, 0, 0], "yaw_deg": 0},
    "control_points": [[0, 0, 0], [1, 0, 0], null, [3, 3, 3], [3, 3, 4]]
  })");
  const Problem q = load(spatial);
  EXPECT_EQ(q.dim, 3);
  EXPECT_NEAR(q.goal.pitch_deg, 90.0, 1e-12);
  EXPECT_NEAR(*q.goal.speed, 4.0, 1e-12);
  EXPECT_FALSE(q.start.speed.has_value()) << "a given pose is kept as given";
}

TEST(ScenarioLoaderErrors, DerivedPosesNeedTheEndPointsAndTheirNeighbours) {
  Json j = Json::parse(R"({"name": "t", "degree": 3,
    "control_points": [[0, 0], null, [2, 2], [3, 3]]})");
  expectError(j, "control_points[1]", "null", "'start' is omitted");
  j["control_points"] = Json::parse("[[0, 0], [1, 1], [3, 3], [3, 3]]");
  expectError(j, "control_points[2]", "[3,3]", "must differ from control point 3");
  Json no_points = Json::parse(R"({"name": "t", "degree": 3,
    "goal": {"position": [1, 1]}})");
  expectError(no_points, "start", "", "an object with 'position'");
}

TEST(ScenarioLoader, ExtensionKeysAreAcceptedEverywhere) {
  Json j = minimal2d();
  j["x-generator"] = {{"seed", 3}};
  j["start"]["x-note"] = "tool data";
  j["obstacles"] = Json::parse(R"([{"center": [1, 1], "radius": 1, "x-id": 7}])");
  const Problem p = load(j);
  EXPECT_EQ(p.name, "t-2d");
  EXPECT_EQ(p.obstacles.size(), 1u);
}

TEST(ScenarioLoader, DegreeBoundsAreInclusive) {
  Json j = minimal2d();
  j["degree"] = 3;
  EXPECT_EQ(load(j).degree, 3);
  j["degree"] = kMaxDegree;
  EXPECT_EQ(load(j).degree, kMaxDegree);
}

TEST(ScenarioLoader, ZeroCurvatureEndsAcceptedFromDegreeFive) {
  Json j = minimal2d();
  j["end_curvature_zero"] = true;  // degree 5: p2 and p3 are distinct
  EXPECT_TRUE(load(j).end_curvature_zero);
}

// ---------------------------------------------------------------------------------------------
// Bad input: every item of the format's list, plus the rules of each field.

TEST(ScenarioLoaderErrors, MalformedJson) {
  auto problem = parseScenario(R"({"name": "a", "degree": [1, 2,})", kSource);
  ASSERT_FALSE(problem.ok());
  EXPECT_EQ(problem.error().rfind(kSource + ": malformed JSON: ", 0), 0u) << problem.error();
  EXPECT_NE(problem.error().find("line 1"), std::string::npos) << problem.error();
}

TEST(ScenarioLoaderErrors, EmptyAndBlankFiles) {
  for (const char* text : {"", "  \n\t "}) {
    auto problem = parseScenario(text, kSource);
    ASSERT_FALSE(problem.ok());
    EXPECT_EQ(problem.error(), kSource + ": empty file: expected one JSON object");
  }
}

TEST(ScenarioLoaderErrors, TopLevelMustBeAnObject) {
  for (const char* text : {"[1, 2]", "42", "\"scenario\"", "null"}) {
    auto problem = parseScenario(text, kSource);
    ASSERT_FALSE(problem.ok()) << text;
    EXPECT_NE(problem.error().find("top level = " + Json::parse(text).dump()), std::string::npos)
        << problem.error();
    EXPECT_NE(problem.error().find("must be a JSON object"), std::string::npos);
  }
}

TEST(ScenarioLoaderErrors, MissingRequiredFields) {
  for (const char* field : {"name", "degree", "start", "goal"}) {
    Json j = minimal2d();
    j.erase(field);
    expectError(j, field, "(missing)", "required");
  }
  Json j = minimal2d();
  j["goal"].erase("position");
  expectError(j, "goal.position", "(missing)", "required");
}

TEST(ScenarioLoaderErrors, IllTypedFields) {
  Json j = minimal2d();
  j["degree"] = "six";
  expectError(j, "degree", "\"six\"", "must be an integer in [3, 20]");
  j = minimal2d();
  j["name"] = 12;
  expectError(j, "name", "12", "[a-z0-9-]");
  j = minimal2d();
  j["description"] = false;
  expectError(j, "description", "false", "must be a string");
  j = minimal2d();
  j["start"] = "origin";
  expectError(j, "start", "\"origin\"", "must be an object");
  j = minimal2d();
  j["start"]["position"] = "here";
  expectError(j, "start.position", "\"here\"", "must be an array");
  j = minimal2d();
  j["goal"]["position"][1] = "4";
  expectError(j, "goal.position[1]", "\"4\"", "must be a number");
  j = minimal2d();
  j["start"]["yaw_deg"] = "east";
  expectError(j, "start.yaw_deg", "\"east\"", "must be a number");
  j = minimal2d();
  j["goal"]["pitch_deg"] = nullptr;
  expectError(j, "goal.pitch_deg", "null", "must be a number");
  j = minimal2d();
  j["end_curvature_zero"] = 1;
  expectError(j, "end_curvature_zero", "1", "must be true or false");
  j = minimal2d();
  j["weights"] = 1;
  expectError(j, "weights", "1", "must be a list");
  j = minimal2d();
  j["tags"] = Json::parse(R"(["ok", 3])");
  expectError(j, "tags[1]", "3", "must be a string");
  j = minimal2d();
  j["obstacles"] = Json::parse(R"([[1, 1]])");
  expectError(j, "obstacles[0]", "[1,1]", "must be an object");
  j = minimal2d();
  j["control_points"] = Json::parse(R"([[0, 0], [1, 0], 5, null, [3, 3], [3, 4]])");
  expectError(j, "control_points[2]", "5", "must be an array");
}

TEST(ScenarioLoaderErrors, NameCharacters) {
  for (const char* name : {"Bad-Name", "with space", "under_score", ""}) {
    Json j = minimal2d();
    j["name"] = name;
    expectError(j, "name", Json(name).dump(), "must be a non-empty string of [a-z0-9-]");
  }
}

TEST(ScenarioLoaderErrors, DegreeOutOfRangeOrNotInteger) {
  for (const char* degree : {"2", "21", "-1", "6.5", "6.0", "true"}) {
    Json j = minimal2d();
    j["degree"] = Json::parse(degree);
    expectError(j, "degree", Json::parse(degree).dump(), "must be an integer in [3, 20]");
  }
}

TEST(ScenarioLoaderErrors, NonFiniteNumbersNameTheirField) {
  // nlohmann refuses 1e999 as a number overflow; the loader names the field it is in.
  std::string text = minimal2d().dump();
  text.replace(text.find("[0,0]"), 5, "[1e999,0]");
  expectError(text, "start.position[0]", "1e999", "must be a finite number");

  Json j = minimal2d();
  j["weights"] = Json::parse("[[0, 1], [0.5, 0.5]]");
  text = j.dump();
  text.replace(text.find("[0.5,0.5]"), 9, "[-1e999,0.5]");
  expectError(text, "weights[1][0]", "-1e999", "must be a finite number");

  text = minimal2d().dump();
  text.replace(text.find("\"yaw_deg\":90"), 12, "\"yaw_deg\":2e400");
  expectError(text, "goal.yaw_deg", "2e400", "must be a finite number");
}

TEST(ScenarioLoaderErrors, PositionsMustHaveTwoOrThreeCoordinates) {
  for (const char* position : {"[1]", "[1, 2, 3, 4]", "[]"}) {
    Json j = minimal2d();
    j["start"]["position"] = Json::parse(position);
    expectError(j, "start.position", Json::parse(position).dump(), "2 (2D) or 3 (3D)");
  }
}

TEST(ScenarioLoaderErrors, MixedDimensions) {
  Json j = minimal2d();
  j["goal"]["position"] = Json::parse("[3, 4, 0]");
  expectError(j, "goal.position", "[3,4,0]", "mixed 2D/3D");

  j = minimal3d();
  j["obstacles"] = Json::parse(R"([{"center": [1, 1], "radius": 1}])");
  expectError(j, "obstacles[0].center", "[1,1]", "mixed 2D/3D");

  j = minimal2d();
  j["control_points"] = Json::parse("[[0, 0], [1, 0], [1, 1, 1], null, [3, 3], [3, 4]]");
  expectError(j, "control_points[2]", "[1,1,1]", "mixed 2D/3D");
}

TEST(ScenarioLoaderErrors, WrongNumberOfControlPoints) {
  Json j = minimal2d();  // degree 5 needs 6
  j["control_points"] = Json::parse("[[0, 0], [1, 0], null, [3, 3], [3, 4]]");
  expectError(j, "control_points", "5 entries", "must have degree + 1 = 6");
  j["control_points"] = "none";
  expectError(j, "control_points", "\"none\"", "must be an array");
}

TEST(ScenarioLoaderErrors, AllWeightsZero) {
  Json j = minimal2d();
  j["weights"] = Json::parse("[[1, 0], [0, 0, 0]]");
  expectError(j, "weights[1]", "[0,0,0]", "at least one weight must be > 0");
}

TEST(ScenarioLoaderErrors, NegativeWeight) {
  Json j = minimal2d();
  j["weights"] = Json::parse("[[1, 0], [-0.5, 1]]");
  expectError(j, "weights[1][0]", "-0.5", "must be >= 0");
}

TEST(ScenarioLoaderErrors, WeightSettingShape) {
  for (const char* weights : {"[[1]]", "[[1, 0, 0, 0, 0]]", "[5]", "[[]]"}) {
    Json j = minimal2d();
    j["weights"] = Json::parse(weights);
    expectError(j, "weights[0]", Json::parse(weights)[0].dump(), "2 to 4 weights");
  }
  Json j = minimal2d();
  j["weights"] = Json::array();
  expectError(j, "weights", "[]", "at least one setting");
  j["weights"] = Json::parse(R"([[0, "1"]])");
  expectError(j, "weights[0][1]", "\"1\"", "must be a number");
}

TEST(ScenarioLoaderErrors, SpeedMustBePositive) {
  // The value as validateProblem prints the number read (0.0 reads as 0).
  for (const auto& [speed, shown] : {std::pair{"0", "0"}, {"-2", "-2"}, {"0.0", "0"}}) {
    Json j = minimal2d();
    j["goal"]["speed"] = Json::parse(speed);
    expectError(j, "goal.speed", shown, "must be > 0");
  }
}

TEST(ScenarioLoaderErrors, CoincidentEndsNeedExplicitSpeeds) {
  Json j = minimal2d();
  j["goal"]["position"] = Json::parse("[0, 0]");
  expectError(j, "start.speed", "(missing)", "positions coincide");
  j["start"]["speed"] = 1.0;
  expectError(j, "goal.speed", "(missing)", "positions coincide");
  j["goal"]["speed"] = 1.0;
  EXPECT_TRUE(parseScenario(j.dump(), kSource).ok());
}

TEST(ScenarioLoaderErrors, TurningRadiusAndClimbBounds) {
  for (const char* radius : {"0", "-1"}) {
    Json j = minimal2d();
    j["turning_radius"] = Json::parse(radius);
    expectError(j, "turning_radius", Json::parse(radius).dump(), "must be > 0");
  }
  for (const char* climb : {"0", "90", "-5", "120"}) {
    Json j = minimal3d();
    j["max_climb_deg"] = Json::parse(climb);
    expectError(j, "max_climb_deg", Json::parse(climb).dump(), "must be in (0, 90)");
  }
}

TEST(ScenarioLoaderErrors, ObstacleRadiusMustBePositive) {
  for (const char* radius : {"0", "-0.5"}) {
    Json j = minimal2d();
    j["obstacles"] = Json::array({Json{{"center", {1, 1}}, {"radius", Json::parse(radius)}}});
    expectError(j, "obstacles[0].radius", Json::parse(radius).dump(), "must be > 0");
  }
  Json j = minimal2d();
  j["obstacles"] = Json::parse(R"([{"center": [1, 1], "radius": 1}, {"center": [2, 2]}])");
  expectError(j, "obstacles[1].radius", "(missing)", "required");
}

TEST(ScenarioLoaderErrors, ZeroCurvatureEndsNeedDegreeFive) {
  Json j = minimal2d();
  j["degree"] = 4;
  j["end_curvature_zero"] = true;
  expectError(j, "end_curvature_zero", "true", "needs degree >= 5");
}

TEST(ScenarioLoaderErrors, UnknownKeysAreErrors) {
  Json j = minimal2d();
  j["degre"] = 6;
  expectError(j, "degre", "6", "unknown key");
  j = minimal2d();
  j["start"]["yaw"] = 10;
  expectError(j, "start.yaw", "10", "unknown key");
  j = minimal2d();
  j["obstacles"] = Json::parse(R"([{"center": [1, 1], "radius": 1, "r": 2}])");
  expectError(j, "obstacles[0].r", "2", "unknown key");
  j = minimal2d();
  j["X-upper"] = 1;  // the prefix is lower-case "x-"
  expectError(j, "X-upper", "1", "unknown key");
}

TEST(ScenarioLoaderErrors, SingularSystemIsLeftToTheSolver) {
  // Every control point movable loads (the template is well defined); the composite solver, not
  // the loader, reports that its minimizer is not unique (see cli_test).
  Json j = minimal2d();
  j["control_points"] = Json::parse("[null, null, null, null, null, null]");
  auto problem = parseScenario(j.dump(), kSource);
  ASSERT_TRUE(problem.ok()) << problem.error();
  auto tmpl = bezierTemplate(*problem);
  ASSERT_TRUE(tmpl.ok());
  EXPECT_EQ(tmpl->movable, lowBits(6));
}

// ---------------------------------------------------------------------------------------------
// Waypoints

Json withWaypoints2d() {
  Json j = minimal2d();
  j["degree"] = 6;
  j["goal"]["position"] = Json::parse("[12, 0]");
  j["waypoints"] = Json::parse(R"([
    {"position": [4, 2]},
    {"position": [8, -1], "yaw_deg": 30, "speed": 5}
  ])");
  return j;
}

Json withWaypoints3d() {
  Json j = minimal3d();
  j["goal"]["position"] = Json::parse("[9, 9, 3]");
  j["waypoints"] = Json::parse(R"([
    {"position": [3, 5, 4], "yaw_deg": 10, "pitch_deg": -5},
    {"position": [6, 7, 5]}
  ])");
  return j;
}

TEST(ScenarioLoaderWaypoints, AreReadInOrderWithTheirOptionalFields) {
  const Problem p = load(withWaypoints2d());
  ASSERT_EQ(p.waypoints.size(), 2u);
  EXPECT_EQ(p.waypoints[0].position, point(4, 2));
  EXPECT_FALSE(p.waypoints[0].heading.has_value());
  EXPECT_FALSE(p.waypoints[0].speed.has_value());
  EXPECT_EQ(p.waypoints[1].position, point(8, -1));
  ASSERT_TRUE(p.waypoints[1].heading.has_value());
  EXPECT_EQ(p.waypoints[1].heading->yaw_deg, 30.0);
  EXPECT_EQ(p.waypoints[1].heading->pitch_deg, 0.0);
  EXPECT_EQ(p.waypoints[1].speed, 5.0);

  const Problem q = load(withWaypoints3d());
  ASSERT_EQ(q.waypoints.size(), 2u);
  ASSERT_TRUE(q.waypoints[0].heading.has_value());
  EXPECT_EQ(q.waypoints[0].heading->yaw_deg, 10.0);
  EXPECT_EQ(q.waypoints[0].heading->pitch_deg, -5.0);
  EXPECT_FALSE(q.waypoints[1].heading.has_value());

  Json none = minimal2d();
  none["waypoints"] = Json::array();
  EXPECT_TRUE(load(none).waypoints.empty());
}

TEST(ScenarioLoaderWaypoints, DefaultSpeedsComeFromTheAdjacentLegs) {
  // Legs: |(4,2) − (0,0)| = √20, |(8,−1) − (4,2)| = 5, |(12,0) − (8,−1)| = √17.
  const Problem p = load(withWaypoints2d());
  EXPECT_DOUBLE_EQ(startSpeed(p), std::sqrt(20.0));
  EXPECT_DOUBLE_EQ(goalSpeed(p), std::sqrt(17.0));
  EXPECT_DOUBLE_EQ(waypointSpeed(p, 0), 0.5 * (std::sqrt(20.0) + 5.0));
  EXPECT_DOUBLE_EQ(waypointSpeed(p, 1), 5.0);  // given
}

TEST(ScenarioLoaderWaypoints, CoincidentStartAndGoalNeedNoSpeedsWithWaypoints) {
  Json j = withWaypoints2d();
  j["goal"]["position"] = Json::parse("[0, 0]");  // a loop: every leg still has a length
  EXPECT_TRUE(parseScenario(j.dump(), kSource).ok());
}

TEST(ScenarioLoaderWaypointErrors, NotAnArrayOrNotAnObject) {
  Json j = withWaypoints2d();
  j["waypoints"] = Json::parse(R"({"position": [1, 1]})");
  expectError(j, "waypoints", R"({"position":[1,1]})", "must be an array of poses");
  j["waypoints"] = Json::parse("[[1, 1]]");
  expectError(j, "waypoints[0]", "[1,1]", "must be an object");
}

TEST(ScenarioLoaderWaypointErrors, MissingPositionAndUnknownKeys) {
  Json j = withWaypoints2d();
  j["waypoints"][1].erase("position");
  expectError(j, "waypoints[1].position", "(missing)", "required");
  j = withWaypoints2d();
  j["waypoints"][0]["heading"] = 3;
  expectError(j, "waypoints[0].heading", "3", "unknown key");
  j = withWaypoints2d();
  j["waypoints"][0]["x-note"] = "free for tools";
  EXPECT_TRUE(parseScenario(j.dump(), kSource).ok());
}

TEST(ScenarioLoaderWaypointErrors, NonFiniteAndNonNumericValues) {
  std::string text = withWaypoints2d().dump();
  text.replace(text.find("[8,-1]"), 6, "[8,1e999]");
  expectError(text, "waypoints[1].position[1]", "1e999", "must be a finite number");

  text = withWaypoints2d().dump();
  text.replace(text.find("\"yaw_deg\":30"), 12, "\"yaw_deg\":-1e400");
  expectError(text, "waypoints[1].yaw_deg", "-1e400", "must be a finite number");

  Json j = withWaypoints2d();
  j["waypoints"][0]["position"] = Json::parse(R"(["NaN", 2])");
  expectError(j, "waypoints[0].position[0]", "\"NaN\"", "must be a number");
  j = withWaypoints2d();
  j["waypoints"][1]["speed"] = "fast";
  expectError(j, "waypoints[1].speed", "\"fast\"", "must be a number");
}

TEST(ScenarioLoaderWaypointErrors, WrongDimension) {
  Json j = withWaypoints2d();
  j["waypoints"][1]["position"] = Json::parse("[8, -1, 0]");
  expectError(j, "waypoints[1].position", "[8,-1,0]", "mixed 2D/3D");
  j = withWaypoints3d();
  j["waypoints"][0]["position"] = Json::parse("[3, 5]");
  expectError(j, "waypoints[0].position", "[3,5]", "mixed 2D/3D");
}

TEST(ScenarioLoaderWaypointErrors, CoincidentConsecutivePoints) {
  Json j = withWaypoints2d();
  j["waypoints"][0]["position"] = Json::parse("[0, 0]");
  expectError(j, "waypoints[0].position", "[0,0]", "coincides with start.position");
  j = withWaypoints2d();
  j["waypoints"][1]["position"] = Json::parse("[4, 2]");
  expectError(j, "waypoints[1].position", "[4,2]", "coincides with waypoints[0].position");
  j = withWaypoints2d();
  j["waypoints"][1]["position"] = Json::parse("[12, 0]");
  expectError(j, "waypoints[1].position", "[12,0]", "coincides with goal.position");
  // Equal points that are not consecutive are fine (the path may cross itself).
  j = withWaypoints2d();
  j["waypoints"].push_back(Json::parse(R"({"position": [4, 2]})"));
  EXPECT_TRUE(parseScenario(j.dump(), kSource).ok());
}

TEST(ScenarioLoaderWaypointErrors, HeadingGivenHalf) {
  Json j = withWaypoints2d();
  j["waypoints"][0]["pitch_deg"] = 5;
  expectError(j, "waypoints[0].pitch_deg", "5", "given without yaw_deg");
  j = withWaypoints3d();
  j["waypoints"][1]["yaw_deg"] = 20;
  expectError(j, "waypoints[1].yaw_deg", "20", "needs both yaw_deg and pitch_deg");
  j = withWaypoints3d();
  j["waypoints"][0].erase("yaw_deg");
  expectError(j, "waypoints[0].pitch_deg", "-5", "given without yaw_deg");
  // 2D: yaw alone fixes the heading; a pitch beside it is ignored as at the ends.
  j = withWaypoints2d();
  j["waypoints"][1]["pitch_deg"] = 7;
  const Problem p = load(j);
  ASSERT_TRUE(p.waypoints[1].heading.has_value());
  EXPECT_EQ(p.waypoints[1].heading->yaw_deg, 30.0);
}

TEST(ScenarioLoaderWaypointErrors, SpeedMustBePositiveAndNeedsAHeading) {
  for (const char* speed : {"0", "-3"}) {
    Json j = withWaypoints2d();
    j["waypoints"][1]["speed"] = Json::parse(speed);
    expectError(j, "waypoints[1].speed", speed, "must be > 0");
  }
  Json j = withWaypoints2d();
  j["waypoints"][0]["speed"] = 4;
  expectError(j, "waypoints[0].speed", "4", "needs a heading");
}

TEST(ScenarioLoaderWaypointErrors, DegreeBelowFiveAndControlPoints) {
  Json j = withWaypoints2d();
  j["degree"] = 4;
  expectError(j, "degree", "4 with 2 waypoint(s)", "must be >= 5");
  j = withWaypoints2d();
  j["control_points"] = Json::parse("[[0, 0], null, null, null, null, null, [12, 0]]");
  expectError(j, "control_points", "7 entries", "cannot be combined with waypoints");
}

TEST(ScenarioLoaderWaypointErrors, TheSameRulesHoldInValidateProblem) {
  // Problems built in code meet the same rules, with the field named (Solver::solve checks them).
  Problem p = load(withWaypoints2d());
  const auto expect_invalid = [](const Problem& problem, const std::string& field,
                                 const std::string& words) {
    auto valid = validateProblem(problem);
    ASSERT_FALSE(valid.ok()) << field;
    EXPECT_NE(valid.error().find("field '" + field + "'"), std::string::npos) << valid.error();
    EXPECT_NE(valid.error().find(words), std::string::npos) << valid.error();
  };
  Problem bad = p;
  bad.waypoints[0].position = point(4, std::nan(""));
  expect_invalid(bad, "waypoints[0].position", "must be finite");
  bad = p;
  bad.waypoints[1].position = point(8, -1, 0);
  expect_invalid(bad, "waypoints[1].position", "must have 2 coordinates");
  bad = p;
  bad.waypoints[1].position = bad.waypoints[0].position;
  expect_invalid(bad, "waypoints[1].position", "coincides with waypoints[0].position");
  bad = p;
  bad.waypoints[1].position = bad.goal.position;
  expect_invalid(bad, "waypoints[1].position", "coincides with goal.position");
  bad = p;
  bad.waypoints[0].position = bad.start.position;
  expect_invalid(bad, "waypoints[0].position", "coincides with start.position");
  bad = p;
  bad.waypoints[1].speed = 0.0;
  expect_invalid(bad, "waypoints[1].speed", "must be > 0");
  bad = p;
  bad.waypoints[1].heading.reset();
  expect_invalid(bad, "waypoints[1].speed", "needs a heading");
  bad = p;
  bad.waypoints[1].heading->yaw_deg = std::numeric_limits<double>::infinity();
  expect_invalid(bad, "waypoints[1].yaw_deg", "must be a finite number");
  bad = p;
  bad.control_points.assign(7, std::nullopt);
  expect_invalid(bad, "control_points", "cannot be combined with waypoints");
}

// ---------------------------------------------------------------------------------------------
// Points inside obstacles (validateProblem's rule, reported with the file name)

TEST(ScenarioLoaderObstacleErrors, StartInsideAnObstacleNamesThePointTheObstacleAndTheDistances) {
  Json j = minimal2d();
  j["obstacles"] = Json::parse(R"([{"center": [5, 5], "radius": 1},
                                   {"center": [0.3, 0.4], "radius": 1}])");
  expectError(j, "start.position", "[0,0]", "inside obstacles[1]");
  expectError(j, "start.position", "[0,0]", "distance to its centre 0.5 <= radius 1");
  expectError(j, "start.position", "[0,0]", "strictly outside every obstacle");
}

TEST(ScenarioLoaderObstacleErrors, GoalOnAnObstaclesBoundaryCountsAsInside) {
  Json j = minimal2d();  // goal (3, 4)
  j["obstacles"] = Json::parse(R"([{"center": [3, 6], "radius": 2}])");
  expectError(j, "goal.position", "[3,4]", "lies on obstacles[0]");
  expectError(j, "goal.position", "[3,4]", "distance to its centre 2 <= radius 2");
}

TEST(ScenarioLoaderObstacleErrors, AWaypointInsideAnObstacleIsNamed) {
  Json j = withWaypoints2d();  // waypoints (4, 2) and (8, −1)
  j["obstacles"] = Json::parse(R"([{"center": [8, -1.5], "radius": 0.75}])");
  expectError(j, "waypoints[1].position", "[8,-1]", "inside obstacles[0]");
  expectError(j, "waypoints[1].position", "[8,-1]", "distance to its centre 0.5 <= radius 0.75");
  // 3D: a sphere about the first waypoint (3, 5, 4).
  Json spatial = withWaypoints3d();
  spatial["obstacles"] = Json::parse(R"([{"center": [3, 5, 4.5], "radius": 1}])");
  expectError(spatial, "waypoints[0].position", "[3,5,4]", "inside obstacles[0]");
  // Just outside is fine.
  j["obstacles"] = Json::parse(R"([{"center": [8, -1.5], "radius": 0.4999}])");
  EXPECT_TRUE(parseScenario(j.dump(), kSource).ok());
}

// ---------------------------------------------------------------------------------------------
// Files

using TempDir = testing::ScopedTempDir;

TEST(ScenarioFiles, LoadNamesTheFileInErrors) {
  TempDir dir;
  const auto good = dir.write("good.json", minimal2d().dump());
  auto problem = loadScenarioFile(good);
  ASSERT_TRUE(problem.ok()) << problem.error();
  EXPECT_EQ(problem->source, good.string());

  Json j = minimal2d();
  j["degree"] = 2;
  const auto bad = dir.write("bad.json", j.dump());
  auto failed = loadScenarioFile(bad);
  ASSERT_FALSE(failed.ok());
  EXPECT_EQ(failed.error().rfind(bad.string() + ": field 'degree' = 2: ", 0), 0u) << failed.error();

  const auto empty = dir.write("empty.json", "");
  auto empty_result = loadScenarioFile(empty);
  ASSERT_FALSE(empty_result.ok());
  EXPECT_EQ(empty_result.error(), empty.string() + ": empty file: expected one JSON object");

  auto missing = loadScenarioFile(dir.path() / "absent.json");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().find("absent.json: cannot read"), std::string::npos);
}

TEST(ScenarioFiles, PointsInsideObstaclesAreReportedWithTheFileName) {
  TempDir dir;
  Json start = minimal2d();
  start["obstacles"] = Json::parse(R"([{"center": [0, 0.5], "radius": 1}])");
  Json goal = minimal2d();
  goal["obstacles"] = Json::parse(R"([{"center": [3, 4], "radius": 0.1}])");
  Json waypoint = withWaypoints2d();
  waypoint["obstacles"] = Json::parse(R"([{"center": [4, 2.5], "radius": 1}])");
  for (const auto& [name, json, field] :
       {std::tuple{"start-inside.json", start, "start.position"},
        std::tuple{"goal-inside.json", goal, "goal.position"},
        std::tuple{"waypoint-inside.json", waypoint, "waypoints[0].position"}}) {
    const auto file = dir.write(name, json.dump());
    auto failed = loadScenarioFile(file);
    ASSERT_FALSE(failed.ok()) << name;
    EXPECT_EQ(failed.error().rfind(file.string() + ": field '" + field + "' = ", 0), 0u)
        << failed.error();
    EXPECT_NE(failed.error().find("obstacles[0]"), std::string::npos) << failed.error();
  }
}

TEST(ScenarioFiles, EveryCorpusScenarioLoads) {
  std::vector<std::string> unlisted;
  const auto files = collectCorpusFiles(
      {std::filesystem::path(SMOOTHBENCH_SOURCE_DIR) / "data" / "scenarios"}, unlisted);
  ASSERT_TRUE(unlisted.empty());
  ASSERT_FALSE(files.empty());
  int examples = 0;
  for (const auto& corpus_file : files) {
    const auto& file = corpus_file.file;
    auto problem = loadScenarioFile(file);
    ASSERT_TRUE(problem.ok()) << problem.error();
    if (file.stem().string().rfind("ex-", 0) == 0) {
      EXPECT_EQ(problem->name, file.stem().string());
      ++examples;
    }
  }
  EXPECT_GE(examples, 4);
}

TEST(ScenarioFiles, ExampleScenariosHaveTheirDocumentedShape) {
  const auto dir = std::filesystem::path(SMOOTHBENCH_SOURCE_DIR) / "data" / "scenarios";
  auto basic = loadScenarioFile(dir / "ex-basic-2d-deg6.json");
  ASSERT_TRUE(basic.ok()) << basic.error();
  EXPECT_EQ(basic->dim, 2);
  EXPECT_EQ(basic->degree, 6);
  EXPECT_EQ(basic->weights, (std::vector<std::vector<double>>{{1, 0}, {0, 1}, {0.9, 0.1}}));

  auto spatial = loadScenarioFile(dir / "ex-basic-3d-deg7.json");
  ASSERT_TRUE(spatial.ok()) << spatial.error();
  EXPECT_EQ(spatial->dim, 3);
  EXPECT_EQ(spatial->degree, 7);
  EXPECT_NE(spatial->start.pitch_deg, 0.0);

  auto zero = loadScenarioFile(dir / "ex-zero-curvature-2d-deg8.json");
  ASSERT_TRUE(zero.ok()) << zero.error();
  EXPECT_TRUE(zero->end_curvature_zero);
  EXPECT_EQ(zero->degree, 8);

  auto explicit_points = loadScenarioFile(dir / "ex-control-points-2d-deg5.json");
  ASSERT_TRUE(explicit_points.ok()) << explicit_points.error();
  ASSERT_EQ(explicit_points->control_points.size(), 6u);
  // Its fixed points agree with its poses (p1 = p0 + (v/n)·u).
  auto from_points = bezierTemplate(*explicit_points);
  Problem from_poses_problem = *explicit_points;
  from_poses_problem.control_points.clear();
  auto from_poses = bezierTemplate(from_poses_problem);
  ASSERT_TRUE(from_points.ok() && from_poses.ok());
  for (int i : {0, 1, 4, 5}) {
    expectRowNear(from_points->points, i, from_poses->points.row(i).transpose());
  }
  EXPECT_EQ(from_points->movable, (1u << 2) | (1u << 3));
}

}  // namespace
}  // namespace smoothbench
