// Every declared parameter of every registered solver, pinned and shown to act (issue 25):
//  - its default is the documented one (a table here, so that changing a default is a deliberate
//    edit of this test, not something only the whole-corpus reference run notices);
//  - every table entry names a declared parameter and every declared parameter has an entry (a
//    new parameter must be added here);
//  - each parameter changes the answer: the default and each listed alternative give different
//    answers (status, control points / segments, or the summary's iterations, evaluations,
//    objective; diagnostics are not compared, since a solver may echo a parameter there without
//    using it), and for a choice every two of its values differ from each other (so a choice that
//    silently runs another one's algorithm is caught);
//  - the scenario fields that supply a default (composite's weights, dubins' turning_radius and
//    max_climb_deg, bounded-curvature's kappa_max = 1 / turning_radius) do.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <variant>
#include <vector>

#include "support/conformance_checks.hpp"
#include "support/conformance_registry.hpp"
#include "support/optimizing_baselines.hpp"
#include "support/points.hpp"

namespace smoothbench {
namespace {

using testing::conformanceRegistry;
using testing::point;
using testing::withoutTimeLimit;

enum class Scene { kPlanar, kSpatial, kWaypoints, kZigzag, kObstacle };

Problem makeScene(Scene scene) {
  Problem problem;
  problem.dim = 2;
  problem.degree = 6;
  problem.start.position = point(0.0, 0.0);
  problem.start.yaw_deg = 0.0;
  problem.goal.position = point(5.0, 3.0);
  problem.goal.yaw_deg = 60.0;
  problem.turning_radius = 0.5;
  switch (scene) {
    case Scene::kPlanar:
      problem.name = "planar";
      break;
    case Scene::kSpatial:
      problem.name = "spatial";
      problem.dim = 3;
      problem.degree = 7;
      problem.start.position = point(0.0, 0.0, 0.0);
      problem.goal.position = point(5.0, 3.0, 2.5);
      problem.start.pitch_deg = 3.0;
      problem.goal.pitch_deg = 12.0;
      break;
    case Scene::kWaypoints: {
      problem.name = "waypoints";
      problem.degree = 7;
      Waypoint a, b;
      a.position = point(1.5, 0.8);
      b.position = point(6.0, 1.0);
      problem.waypoints = {a, b};
      problem.goal.position = point(7.5, 3.5);
      break;
    }
    case Scene::kZigzag: {
      problem.name = "zigzag";
      for (int i = 1; i <= 6; ++i) {
        Waypoint w;
        w.position = point(1.2 * i, i % 2 == 0 ? 0.0 : 1.5);
        problem.waypoints.push_back(w);
      }
      problem.goal.position = point(8.5, 0.5);
      problem.goal.yaw_deg = 0.0;
      break;
    }
    case Scene::kObstacle:
      problem.name = "obstacle";
      problem.goal.position = point(10.0, 0.0);
      problem.goal.yaw_deg = 0.0;
      problem.obstacles = {Obstacle{point(5.0, 0.3), 1.0}};
      break;
  }
  return problem;
}

// One declared parameter: its documented default, values that must each change the answer on
// `scene` (solved with `base` plus the value), and whether the values must differ pairwise.
struct ParamCase {
  const char* solver;
  const char* param;
  ParamValue default_value;
  std::vector<ParamValue> alternatives;
  Scene scene = Scene::kPlanar;
  ParamSettings base = {};
  bool pairwise = false;
};

ParamValue text(const char* value) {
  return std::string(value);
}

const std::vector<ParamCase>& paramCases() {
  static const std::vector<ParamCase> cases = {
      // composite
      {"composite", "w1", 0.0, {0.5}, Scene::kPlanar, {{"w2", 1.0}}},
      {"composite", "w2", 0.0, {0.5}, Scene::kPlanar, {{"w1", 1.0}}},
      {"composite", "w3", 0.0, {0.5}, Scene::kPlanar, {{"w2", 1.0}}},
      {"composite", "w4", 0.0, {0.5}, Scene::kPlanar, {{"w2", 1.0}}},
      {"composite",
       "joining",
       text("joint"),
       {text("sequential")},
       Scene::kWaypoints,
       {{"w1", 0.1}, {"w2", 0.9}}},
      {"composite",
       "avoid",
       text("split"),
       {text("off")},
       Scene::kObstacle,
       {{"w1", 0.1}, {"w2", 0.9}}},
      {"composite", "clearance_margin", 0.1, {0.4}, Scene::kObstacle, {{"w1", 0.1}, {"w2", 0.9}}},
      {"composite", "max_splits", 8.0, {0.0}, Scene::kObstacle, {{"w1", 0.1}, {"w2", 0.9}}},
      // exact-bending
      {"exact-bending",
       "algorithm",
       text("LD_LBFGS"),
       {text("LD_SLSQP"), text("LN_BOBYQA"), text("LN_SBPLX")},
       Scene::kPlanar,
       {},
       true},
      {"exact-bending",
       "rel_tolerance",
       1e-10,
       {1e-2},
       Scene::kPlanar,
       {{"gradient_tolerance", 1e-1}}},
      {"exact-bending",
       "gradient_tolerance",
       1e-6,
       {1e-1},
       Scene::kPlanar,
       {{"rel_tolerance", 1e-3}}},
      {"exact-bending", "max_evaluations", 20000.0, {3.0}},
      {"exact-bending", "max_time_s", 60.0, {1e-9}},
      {"exact-bending", "init", text("linear"), {text("composite")}},
      // exact-length
      {"exact-length", "tolerance", 1e-10, {1e-2}},
      {"exact-length", "max_iterations", 1000.0, {2.0}},
      {"exact-length", "max_time_s", 60.0, {1e-9}},
      {"exact-length", "hessian", text("exact"), {text("limited-memory")}},
      {"exact-length", "init", text("linear"), {text("composite")}},
      // dubins
      {"dubins", "radius", 1.0, {2.0}},
      {"dubins", "max_climb_deg", 15.0, {40.0}, Scene::kSpatial, {{"end_pitch", text("path")}}},
      {"dubins", "end_pitch", text("match"), {text("path")}, Scene::kSpatial},
      // ph-quintic
      {"ph-quintic", "mode", text("optimized"), {text("hermite")}},
      {"ph-quintic",
       "algorithm",
       text("bobyqa"),
       {text("sbplx"), text("neldermead"), text("cobyla")},
       Scene::kPlanar,
       {},
       true},
      {"ph-quintic", "rel_tolerance", 1e-8, {1e-2}},
      {"ph-quintic", "max_evaluations", 2000.0, {3.0}},
      {"ph-quintic", "max_time_s", 60.0, {1e-9}},
      // (phi2_deg 90: the least-energy phi1 moves off 0, the one angle every scan has)
      {"ph-quintic", "phi1_samples", 8.0, {3.0}, Scene::kSpatial,
       {{"mode", text("hermite")}, {"phi2_deg", 90.0}}},
      {"ph-quintic", "phi2_deg", 0.0, {40.0}, Scene::kSpatial, {{"mode", text("hermite")}}},
      // bounded-curvature (kappa_max 1.2: active on the planar scene, whose composite curve
      // bends to ~1.9 1/m)
      {"bounded-curvature", "kappa_max", 1.0, {1.2}},
      {"bounded-curvature", "tolerance", 1e-8, {1e-2}},
      {"bounded-curvature", "max_iterations", 500.0, {1.0}},
      {"bounded-curvature", "max_exchange_rounds", 50.0, {1.0}},
      {"bounded-curvature", "constraint_samples", 48.0, {0.0}},
      {"bounded-curvature", "max_time_s", 60.0, {1e-9}},
      {"bounded-curvature",
       "init",
       text("composite-bending"),
       {text("composite-stretch"), text("linear")},
       Scene::kPlanar,
       {},
       true},
      // ompl-smoothing (randomized shortcutting over a zigzag of six waypoints)
      {"ompl-smoothing", "seed", 1.0, {2.0, 3.0}, Scene::kZigzag, {}, true},
      {"ompl-smoothing", "shortcut_steps", 0.0, {1.0}, Scene::kZigzag},
      {"ompl-smoothing", "bspline_steps", 5.0, {1.0}, Scene::kZigzag},
      {"ompl-smoothing", "end_stub", 0.1, {0.3}, Scene::kZigzag},
      // the shipped external example (baselines/external/hermite-cubic.json)
      {"hermite-cubic", "elevate", text("no"), {text("yes")}},
      {"hermite-cubic", "timeout_s", 60.0, {1e-9}},
  };
  return cases;
}

std::string valueText(const ParamValue& value) {
  return std::holds_alternative<std::string>(value) ? std::get<std::string>(value)
                                                    : formatNumber(std::get<double>(value));
}

// Two answers are the same when status, segments (Bézier control points exactly; arcs and lines
// at five parameters) and the summary's counts and objective are.
bool sameSegment(const Segment& a, const Segment& b) {
  const auto* ba = std::get_if<BezierSegment>(&a);
  const auto* bb = std::get_if<BezierSegment>(&b);
  if (ba || bb) {
    return ba && bb && ba->curve.controlPoints().rows() == bb->curve.controlPoints().rows() &&
           ba->curve.controlPoints() == bb->curve.controlPoints();
  }
  if (a.index() != b.index()) return false;
  for (double s : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    if (segmentPoint(a, s) != segmentPoint(b, s)) return false;
  }
  return true;
}

bool sameAnswer(const Result& a, const Result& b) {
  if (a.status != b.status || a.path.segments.size() != b.path.segments.size()) return false;
  for (std::size_t i = 0; i < a.path.segments.size(); ++i) {
    if (!sameSegment(a.path.segments[i], b.path.segments[i])) return false;
  }
  return a.summary.iterations == b.summary.iterations &&
         a.summary.evaluations == b.summary.evaluations &&
         a.summary.objective == b.summary.objective;
}

std::string describe(const Result& r) {
  return std::string(statusName(r.status)) + " (" + std::to_string(r.path.segments.size()) +
         " segments, iterations " + std::to_string(r.summary.iterations.value_or(-1)) +
         ", evaluations " + std::to_string(r.summary.evaluations.value_or(-1)) + ", objective " +
         formatNumber(r.summary.objective.value_or(-1.0)) + "): " + r.message;
}

Result solveWith(const Solver& solver, const Problem& problem, ParamSettings setting) {
  // max_time_s stays as given when the case sets it; otherwise no time limit (withoutTimeLimit).
  auto params = resolveParams(solver.parameters(), withoutTimeLimit(solver, std::move(setting)));
  EXPECT_TRUE(params.ok()) << params.error();
  if (!params.ok()) return Result::failure(SolveStatus::kInvalidInput, params.error());
  return solver.solve(problem, *params);
}

const ParamSpec* findSpec(const Solver& solver, std::string_view name) {
  for (const ParamSpec& spec : solver.parameters()) {
    if (spec.name == name) return &spec;
  }
  return nullptr;
}

class ParameterEffects : public ::testing::TestWithParam<std::string> {
 protected:
  const Solver& solver() const { return *conformanceRegistry().find(GetParam()); }
  std::vector<const ParamCase*> cases() const {
    std::vector<const ParamCase*> out;
    for (const ParamCase& c : paramCases()) {
      if (c.solver == GetParam()) out.push_back(&c);
    }
    return out;
  }
};

TEST_P(ParameterEffects, EveryParameterHasItsDocumentedDefault) {
  const auto cases = this->cases();
  for (const ParamSpec& spec : solver().parameters()) {
    const auto it = std::find_if(cases.begin(), cases.end(),
                                 [&](const ParamCase* c) { return spec.name == c->param; });
    if (it == cases.end()) {
      ADD_FAILURE() << "parameter '" << spec.name << "' has no entry in paramCases(): pin its "
                    << "default and show what it changes";
      continue;
    }
    const ParamValue& pinned = (*it)->default_value;
    if (spec.type == smoothbench::ParamType::kChoice) {
      ASSERT_TRUE(std::holds_alternative<std::string>(pinned)) << spec.name;
      EXPECT_EQ(spec.default_choice, std::get<std::string>(pinned)) << spec.name;
    } else {
      ASSERT_TRUE(std::holds_alternative<double>(pinned)) << spec.name;
      EXPECT_EQ(spec.default_number, std::get<double>(pinned)) << spec.name;
    }
  }
  for (const ParamCase* c : cases) {
    EXPECT_NE(findSpec(solver(), c->param), nullptr) << c->param << " is not declared";
  }
}

TEST_P(ParameterEffects, EveryParameterChangesTheAnswer) {
  const auto cases = this->cases();
  if (cases.empty()) {
    EXPECT_TRUE(solver().parameters().empty());
    GTEST_SKIP() << "no parameters";
  }
  for (const ParamCase* c : cases) {
    const Problem problem = makeScene(c->scene);
    std::vector<ParamValue> values{c->default_value};
    values.insert(values.end(), c->alternatives.begin(), c->alternatives.end());
    std::vector<Result> answers;
    for (const ParamValue& value : values) {
      ParamSettings setting = c->base;
      setting[c->param] = value;
      answers.push_back(solveWith(solver(), problem, setting));
    }
    for (std::size_t i = 0; i < values.size(); ++i) {
      for (std::size_t j = i + 1; j < values.size(); ++j) {
        if (i > 0 && !c->pairwise) continue;  // the default against each alternative
        EXPECT_FALSE(sameAnswer(answers[i], answers[j]))
            << c->param << " = " << valueText(values[i]) << " and " << valueText(values[j])
            << " give the same answer on " << problem.name << ": " << describe(answers[i]);
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(EverySolver, ParameterEffects,
                         ::testing::ValuesIn(testing::conformanceSolverNames()),
                         testing::solverTestName);

const ParamSettings& settingOf(const std::vector<ParamSettings>& settings, std::size_t i = 0) {
  static const ParamSettings none;
  return i < settings.size() ? settings[i] : none;
}

// The scenario fields that supply a parameter's default, per solver.
TEST(ScenarioSettings, ScenarioFieldsSupplyTheDocumentedDefaults) {
  Problem problem = makeScene(Scene::kPlanar);
  problem.turning_radius = 2.5;
  problem.max_climb_deg = 22.0;
  const auto find = [](const char* name) { return conformanceRegistry().find(name); };

  // composite: one setting per weights entry; no entry: the format's default (w1, w2) = (0, 1).
  problem.weights = {};
  EXPECT_EQ(settingOf(find("composite")->scenarioSettings(problem)),
            (ParamSettings{{"w1", 0.0}, {"w2", 1.0}}));
  problem.weights = {{0.2, 0.8}, {0.1, 0.5, 0.3}};
  const auto weighted = find("composite")->scenarioSettings(problem);
  ASSERT_EQ(weighted.size(), 2u);
  EXPECT_EQ(weighted[0], (ParamSettings{{"w1", 0.2}, {"w2", 0.8}}));
  EXPECT_EQ(weighted[1], (ParamSettings{{"w1", 0.1}, {"w2", 0.5}, {"w3", 0.3}}));

  // dubins: radius = turning_radius, max_climb_deg = the scenario's; 3D also end_pitch=path.
  EXPECT_EQ(settingOf(find("dubins")->scenarioSettings(problem)),
            (ParamSettings{{"radius", 2.5}, {"max_climb_deg", 22.0}}));
  Problem spatial = makeScene(Scene::kSpatial);
  spatial.turning_radius = 2.5;
  spatial.max_climb_deg = 22.0;
  EXPECT_EQ(settingOf(find("dubins")->scenarioSettings(spatial)),
            (ParamSettings{
                {"radius", 2.5}, {"max_climb_deg", 22.0}, {"end_pitch", std::string("path")}}));

  // bounded-curvature: kappa_max = 1 / turning_radius.
  EXPECT_EQ(settingOf(find("bounded-curvature")->scenarioSettings(problem)),
            (ParamSettings{{"kappa_max", 0.4}}));

  // Every other solver: one setting, the declared defaults.
  for (const char* name : {"exact-bending", "exact-length", "ph-quintic", "cubic-spline",
                           "ompl-smoothing", "hermite-cubic"}) {
    const auto settings = find(name)->scenarioSettings(problem);
    ASSERT_EQ(settings.size(), 1u) << name;
    EXPECT_TRUE(settings.front().empty()) << name;
  }
}

// The scenario-supplied defaults act: a scenario's max_climb_deg decides whether a steep climb
// fits at low altitude (dubins), and its turning_radius the curvature bound (bounded-curvature).
TEST(ScenarioSettings, ScenarioSuppliedDefaultsChangeTheAnswer) {
  const auto solveScenario = [](const char* name, const Problem& problem) {
    const Solver& solver = *conformanceRegistry().find(name);
    return testing::solveWithScenarioSetting(solver, problem);
  };
  Problem gentle = makeScene(Scene::kSpatial);
  Problem steep = gentle;
  steep.max_climb_deg = 40.0;
  const Result a = solveScenario("dubins", gentle);
  const Result b = solveScenario("dubins", steep);
  ASSERT_TRUE(a.ok() && b.ok()) << a.message << " / " << b.message;
  EXPECT_FALSE(sameAnswer(a, b)) << describe(a);

  Problem tight = makeScene(Scene::kPlanar);
  Problem loose = tight;
  loose.turning_radius = 1.0 / 1.2;
  const Result c = solveScenario("bounded-curvature", tight);
  const Result d = solveScenario("bounded-curvature", loose);
  ASSERT_TRUE(c.ok() && d.ok()) << c.message << " / " << d.message;
  EXPECT_FALSE(sameAnswer(c, d)) << describe(c);
}

}  // namespace
}  // namespace smoothbench
