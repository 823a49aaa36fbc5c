#include "bench/scenario/scenario_loader.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "bench/io/json_reader.hpp"
#include "solvers/bezier_chain.hpp"
#include "solvers/parameters.hpp"

namespace smoothbench {
namespace {

constexpr int kMinPointDim = 2;
constexpr int kMaxPointDim = 3;

bool isValidName(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-';
  });
}

// Reads one scenario object field by field, checking what belongs to the file format (JSON types,
// unknown keys, names, the dimension set by start.position); the problem's own rules are
// validateProblem's, whose messages name the same fields. The first broken rule stops reading;
// its message is "<source>: field '<path>' = <value>: <rule>" (JsonCursor).
class ScenarioReader {
 public:
  Expected<Problem> read(const JsonCursor& root) {
    if (!root.isObject()) return root.error("must be a JSON object (one scenario per file)");
    Problem problem;
    problem.source = root.source();
    if (auto status = readAll(root, problem); !status) return Error{status.error()};
    // The rules every solver relies on (source = this file, fields named as in the file).
    if (auto valid = validateProblem(problem); !valid) return Error{valid.error()};
    // Then the curve family's own construction, so that a problem no Bézier solver can use (e.g. a
    // free waypoint heading where the path reverses) is refused when the file is loaded.
    if (problem.waypoints.empty()) {
      if (auto tmpl = bezierTemplate(problem); !tmpl) return Error{tmpl.error()};
    } else if (auto chain = ChainParametrization::build(problem); !chain) {
      return Error{chain.error()};
    }
    return problem;
  }

 private:
  static Status readNumber(const JsonCursor& value, double& out) {
    auto number = value.finiteNumber();
    if (!number) return Error{number.error()};
    out = *number;
    return okStatus();
  }

  static Status readPoint(const JsonCursor& value, int expected_dim, Point& out) {
    if (!value.isArray()) {
      return value.error("must be an array of 2 or 3 numbers (x, y[, z]) in metres");
    }
    const int size = static_cast<int>(value.size());
    if (expected_dim == 0 && (size < kMinPointDim || size > kMaxPointDim)) {
      return value.error("must have 2 (2D) or 3 (3D) coordinates");
    }
    if (expected_dim != 0 && size != expected_dim) {
      return value.error("must have " + std::to_string(expected_dim) +
                         " coordinates like start.position (mixed 2D/3D)");
    }
    out = Point(size);
    for (int i = 0; i < size; ++i) {
      if (auto status = readNumber(value.element(static_cast<std::size_t>(i)), out[i]); !status) {
        return status;
      }
    }
    return okStatus();
  }

  static Status readPose(const JsonCursor& object, int& dim, Pose& pose) {
    if (object.missing()) return object.missingError("an object with 'position'");
    if (!object.isObject()) {
      return object.error(
          "must be an object {\"position\": [...], \"yaw_deg\", \"pitch_deg\", \"speed\"}");
    }
    if (auto status = object.checkKeys({"position", "yaw_deg", "pitch_deg", "speed"}); !status) {
      return status;
    }
    const JsonCursor position = object.member("position");
    if (position.missing()) {
      return position.missingError("an array of 2 or 3 numbers (x, y[, z]) in metres");
    }
    if (auto status = readPoint(position, dim, pose.position); !status) return status;
    dim = static_cast<int>(pose.position.size());
    if (const JsonCursor yaw = object.member("yaw_deg"); !yaw.missing()) {
      if (auto status = readNumber(yaw, pose.yaw_deg); !status) return status;
    }
    if (const JsonCursor pitch = object.member("pitch_deg"); !pitch.missing()) {
      if (auto status = readNumber(pitch, pose.pitch_deg); !status) return status;
    }
    if (const JsonCursor speed_value = object.member("speed"); !speed_value.missing()) {
      double speed = 0.0;
      if (auto status = readNumber(speed_value, speed); !status) return status;
      pose.speed = speed;
    }
    return okStatus();
  }

  // One waypoint: a pose whose heading is given whole (yaw_deg, and pitch_deg in 3D) or not at
  // all (free heading). Its rules (distinct consecutive points, a speed only with a heading) are
  // validateProblem's; the chain's (degree >= 5) ChainParametrization's.
  static Status readWaypoint(const JsonCursor& item, Problem& problem) {
    if (!item.isObject()) {
      return item.error(
          "must be an object {\"position\": [...], \"yaw_deg\", \"pitch_deg\", \"speed\"}");
    }
    if (auto status = item.checkKeys({"position", "yaw_deg", "pitch_deg", "speed"}); !status) {
      return status;
    }
    Waypoint waypoint;
    const JsonCursor position = item.member("position");
    if (position.missing()) {
      return position.missingError("an array of 2 or 3 numbers (x, y[, z]) in metres");
    }
    if (auto status = readPoint(position, problem.dim, waypoint.position); !status) return status;
    const JsonCursor yaw = item.member("yaw_deg");
    const JsonCursor pitch = item.member("pitch_deg");
    Heading heading;
    if (!yaw.missing()) {
      if (auto status = readNumber(yaw, heading.yaw_deg); !status) return status;
    }
    if (!pitch.missing()) {
      if (auto status = readNumber(pitch, heading.pitch_deg); !status) return status;
    }
    if (!pitch.missing() && yaw.missing()) {
      return pitch.error(
          "given without yaw_deg: a waypoint's heading is given whole (yaw_deg, and pitch_deg in "
          "3D) or not at all (free heading)");
    }
    if (!yaw.missing() && pitch.missing() && problem.dim == 3) {
      return yaw.error(
          "given without pitch_deg: in 3D a waypoint's heading needs both yaw_deg and pitch_deg, "
          "or neither (free heading)");
    }
    if (!yaw.missing()) waypoint.heading = heading;
    if (const JsonCursor speed_value = item.member("speed"); !speed_value.missing()) {
      double speed = 0.0;
      if (auto status = readNumber(speed_value, speed); !status) return status;
      waypoint.speed = speed;
    }
    problem.waypoints.push_back(std::move(waypoint));
    return okStatus();
  }

  static Status readWaypoints(const JsonCursor& value, Problem& problem) {
    if (!value.isArray()) {
      return value.error(
          "must be an array of poses {\"position\": [...], \"yaw_deg\", \"pitch_deg\", "
          "\"speed\"} between start and goal");
    }
    for (std::size_t i = 0; i < value.size(); ++i) {
      if (auto status = readWaypoint(value.element(i), problem); !status) return status;
    }
    return okStatus();
  }

  static Status readDegree(const JsonCursor& value, Problem& problem) {
    const std::string rule = "must be an integer in [" + std::to_string(kMinProblemDegree) + ", " +
                             std::to_string(kMaxDegree) + "]";
    if (value.missing()) return value.missingError(rule);
    auto degree = value.integer(rule);
    if (!degree) return Error{degree.error()};
    problem.degree = static_cast<int>(*degree);
    return okStatus();
  }

  static Status readControlPoints(const JsonCursor& value, Problem& problem) {
    if (!value.isArray()) {
      return value.error("must be an array of degree + 1 entries, each a point or null");
    }
    const std::size_t expected = value.size();  // degree + 1: validateProblem's rule
    problem.control_points.assign(expected, std::nullopt);
    for (std::size_t i = 0; i < expected; ++i) {
      const JsonCursor entry = value.element(i);
      if (entry.value().is_null()) continue;  // movable
      Point p;
      if (auto status = readPoint(entry, problem.dim, p); !status) return status;
      if (problem.dim == 0) problem.dim = static_cast<int>(p.size());  // no poses: first point
      problem.control_points[i] = p;
    }
    return okStatus();
  }

  // The start (or goal) pose of a file that omits it, from the control points: position p0
  // (p_n), heading along p1 − p0 (p_n − p_{n−1}), speed n·|p1 − p0| — the pose that fixes exactly
  // these two control points. Both must be given and distinct.
  static Status derivePose(const JsonCursor& points, Problem& problem, bool at_goal) {
    const char* pose_name = at_goal ? "goal" : "start";
    const std::size_t count = problem.control_points.size();
    if (count < 2) return points.error("must have degree + 1 >= 2 entries to derive the poses");
    const std::size_t end = at_goal ? count - 1 : 0;
    const std::size_t neighbour = at_goal ? count - 2 : 1;
    for (const std::size_t index : {end, neighbour}) {
      if (!problem.control_points[index]) {
        return points.element(index).error(
            std::string("must be a point (not null): '") + pose_name +
            "' is omitted, so its pose is derived from this control point and its neighbour");
      }
    }
    const Point& a = *problem.control_points[at_goal ? neighbour : end];
    const Point& b = *problem.control_points[at_goal ? end : neighbour];
    const Point d = b - a;
    const double norm = d.norm();
    if (!(norm > 0.0) || !std::isfinite(norm)) {
      return points.element(neighbour).error(
          std::string("must differ from control point ") + std::to_string(end) + ": '" + pose_name +
          "' is omitted and its heading is derived from these two points");
    }
    Pose pose;
    pose.position = *problem.control_points[end];
    pose.yaw_deg = std::atan2(d(1), d(0)) * 180.0 / std::numbers::pi;
    if (problem.dim == 3) {
      pose.pitch_deg = std::atan2(d(2), std::hypot(d(0), d(1))) * 180.0 / std::numbers::pi;
    }
    pose.speed = static_cast<double>(count - 1) * norm;
    (at_goal ? problem.goal : problem.start) = std::move(pose);
    return okStatus();
  }

  static Status readWeights(const JsonCursor& value, Problem& problem) {
    if (!value.isArray())
      return value.error("must be a list of settings, each [w1, w2[, w3[, w4]]]");
    if (value.size() == 0) return value.error("must hold at least one setting");
    problem.weights.clear();
    for (std::size_t i = 0; i < value.size(); ++i) {
      const JsonCursor setting = value.element(i);
      if (!setting.isArray()) {
        return setting.error("must be an array of 2 to 4 weights [w1, w2[, w3[, w4]]]");
      }
      std::vector<double> weights;  // count, signs: validateProblem's rules
      for (std::size_t k = 0; k < setting.size(); ++k) {
        double w = 0.0;
        if (auto status = readNumber(setting.element(k), w); !status) return status;
        weights.push_back(w);
      }
      problem.weights.push_back(std::move(weights));
    }
    return okStatus();
  }

  static Status readObstacles(const JsonCursor& value, Problem& problem) {
    if (!value.isArray()) {
      return value.error("must be an array of {\"center\": [...], \"radius\": r}");
    }
    for (std::size_t i = 0; i < value.size(); ++i) {
      const JsonCursor item = value.element(i);
      if (!item.isObject()) {
        return item.error("must be an object {\"center\": [...], \"radius\": r}");
      }
      if (auto status = item.checkKeys({"center", "radius"}); !status) return status;
      Obstacle obstacle;
      const JsonCursor center = item.member("center");
      const JsonCursor radius = item.member("radius");
      if (center.missing()) return center.missingError("the centre point in metres");
      if (auto status = readPoint(center, problem.dim, obstacle.center); !status) return status;
      if (radius.missing()) return radius.missingError("a radius > 0 in metres");
      if (auto status = readNumber(radius, obstacle.radius); !status) return status;
      problem.obstacles.push_back(std::move(obstacle));
    }
    return okStatus();
  }

  // The plan block (data/README.md, "Planned waypoints"); its value rules (known planner, a
  // non-empty box holding start and goal, budget, step) are validateProblem's.
  static Status readPlan(const JsonCursor& value, Problem& problem) {
    if (!value.isObject()) {
      return value.error(
          "must be an object {\"planner\": \"rrtstar\", \"bounds\": {\"min\": [...], \"max\": "
          "[...]}, \"seed\", \"iterations\", \"range\"}");
    }
    if (auto status = value.checkKeys(
            {"planner", "bounds", "seed", "iterations", "range", "margin", "trials"});
        !status) {
      return status;
    }
    PlanRequest plan;
    const JsonCursor planner = value.member("planner");
    if (planner.missing()) return planner.missingError("the planner's name: \"rrtstar\"");
    auto name = planner.string("must be a string: the planner's name, \"rrtstar\"");
    if (!name) return Error{name.error()};
    plan.planner = *name;

    const JsonCursor bounds = value.member("bounds");
    if (bounds.missing()) {
      return bounds.missingError(
          "the box the planner samples in: {\"min\": [...], \"max\": [...]}");
    }
    if (!bounds.isObject()) {
      return bounds.error("must be an object {\"min\": [...], \"max\": [...]} (metres)");
    }
    if (auto status = bounds.checkKeys({"min", "max"}); !status) return status;
    for (const auto& [key, point] :
         {std::pair{"min", &plan.bounds_min}, std::pair{"max", &plan.bounds_max}}) {
      const JsonCursor corner = bounds.member(key);
      if (corner.missing()) return corner.missingError("a corner point of the box in metres");
      if (auto status = readPoint(corner, problem.dim, *point); !status) return status;
    }

    constexpr const char* kSeedRule = "must be an integer in [0, 4294967295] (the planner's seed)";
    const JsonCursor seed = value.member("seed");
    if (seed.missing()) return seed.missingError(kSeedRule);
    auto seed_value = seed.integer(kSeedRule);
    if (!seed_value) return Error{seed_value.error()};
    if (*seed_value < 0 || *seed_value > 4294967295LL) return seed.error(kSeedRule);
    plan.seed = static_cast<std::uint32_t>(*seed_value);

    constexpr const char* kIterationsRule =
        "must be an integer in [1, 10000000] (the planner's iteration budget)";
    const JsonCursor iterations = value.member("iterations");
    if (iterations.missing()) return iterations.missingError(kIterationsRule);
    auto count = iterations.integer(kIterationsRule);
    if (!count) return Error{count.error()};
    if (*count < 1 || *count > 10000000) return iterations.error(kIterationsRule);
    plan.iterations = static_cast<int>(*count);

    const JsonCursor range = value.member("range");
    if (range.missing())
      return range.missingError("the longest edge added in one step, metres, > 0");
    if (auto status = readNumber(range, plan.range); !status) return status;
    if (const JsonCursor margin = value.member("margin"); !margin.missing()) {
      if (auto status = readNumber(margin, plan.margin); !status) return status;
    }
    if (const JsonCursor trials = value.member("trials"); !trials.missing()) {
      constexpr const char* kTrialsRule =
          "must be an integer in [1, 10000] with seed + trials - 1 <= 4294967295 (the number of "
          "plannings, trial t with seed + t)";
      auto count = trials.integer(kTrialsRule);
      if (!count) return Error{count.error()};
      if (*count < 1 || *count > 10000 || *seed_value + *count - 1 > 4294967295LL) {
        return trials.error(kTrialsRule);
      }
      plan.trials = static_cast<int>(*count);
    }
    if (!problem.waypoints.empty()) {
      return value.error("cannot be combined with waypoints (the plan's polyline gives them)");
    }
    if (!problem.control_points.empty()) {
      return value.error(
          "cannot be combined with control_points (the plan gives waypoints, control points "
          "describe one curve)");
    }
    problem.plan = std::move(plan);
    return okStatus();
  }

  static Status readTags(const JsonCursor& value, Problem& problem) {
    if (!value.isArray()) return value.error("must be an array of strings");
    for (std::size_t i = 0; i < value.size(); ++i) {
      auto tag = value.element(i).string();
      if (!tag) return Error{tag.error()};
      problem.tags.push_back(std::move(*tag));
    }
    return okStatus();
  }

  static Status readAll(const JsonCursor& root, Problem& problem) {
    if (auto status =
            root.checkKeys({"name", "description", "degree", "start", "waypoints", "goal",
                            "end_curvature_zero", "control_points", "weights", "turning_radius",
                            "max_climb_deg", "obstacles", "tags", "plan"});
        !status) {
      return status;
    }

    const JsonCursor name = root.member("name");
    if (name.missing()) return name.missingError("a string of [a-z0-9-]");
    auto name_text = name.string();
    if (!name_text || !isValidName(*name_text)) {
      return name.error("must be a non-empty string of [a-z0-9-]");
    }
    problem.name = *name_text;

    if (const JsonCursor description = root.member("description"); !description.missing()) {
      auto text = description.string();
      if (!text) return Error{text.error()};
      problem.description = *text;
    }

    if (auto status = readDegree(root.member("degree"), problem); !status) return status;

    int dim = 0;  // set by start.position; every other point must agree
    const JsonCursor start = root.member("start");
    const JsonCursor goal = root.member("goal");
    const JsonCursor points = root.member("control_points");
    // A pure Bézier problem may omit the poses: they are derived from the control points.
    const bool derive_start = start.missing() && !points.missing();
    const bool derive_goal = goal.missing() && !points.missing();
    if (!derive_start) {
      if (auto status = readPose(start, dim, problem.start); !status) return status;
    }
    if (!derive_goal) {
      if (auto status = readPose(goal, dim, problem.goal); !status) return status;
    }
    problem.dim = dim;
    if (!points.missing()) {
      if (auto status = readControlPoints(points, problem); !status) return status;
    }
    if (derive_start) {
      if (auto status = derivePose(points, problem, /*at_goal=*/false); !status) return status;
    }
    if (derive_goal) {
      if (auto status = derivePose(points, problem, /*at_goal=*/true); !status) return status;
    }
    if (const JsonCursor waypoints = root.member("waypoints"); !waypoints.missing()) {
      if (auto status = readWaypoints(waypoints, problem); !status) {
        return status;
      }
    }
    if (problem.waypoints.empty() && problem.goal.position == problem.start.position &&
        (!problem.start.speed || !problem.goal.speed)) {
      const char* which = problem.start.speed ? "goal" : "start";
      return root.member(which).member("speed").error(
          "required when start and goal positions coincide (the default, the chord length, would "
          "be 0)");
    }

    if (const JsonCursor ends = root.member("end_curvature_zero"); !ends.missing()) {
      auto value = ends.boolean();
      if (!value) return Error{value.error()};
      problem.end_curvature_zero = *value;
      if (problem.end_curvature_zero && problem.degree < 5) {
        return ends.error("needs degree >= 5 so that p2 and p_{n-2} are distinct (degree is " +
                          std::to_string(problem.degree) + ")");
      }
    }

    if (const JsonCursor weights = root.member("weights"); !weights.missing()) {
      if (auto status = readWeights(weights, problem); !status) return status;
    }

    if (const JsonCursor radius = root.member("turning_radius"); !radius.missing()) {
      if (auto status = readNumber(radius, problem.turning_radius); !status) return status;
    }
    if (const JsonCursor climb = root.member("max_climb_deg"); !climb.missing()) {
      if (auto status = readNumber(climb, problem.max_climb_deg); !status) return status;
    }
    if (const JsonCursor obstacles = root.member("obstacles"); !obstacles.missing()) {
      if (auto status = readObstacles(obstacles, problem); !status) return status;
    }
    if (const JsonCursor plan = root.member("plan"); !plan.missing()) {
      if (auto status = readPlan(plan, problem); !status) return status;
    }
    if (const JsonCursor tags = root.member("tags"); !tags.missing()) {
      if (auto status = readTags(tags, problem); !status) return status;
    }
    return okStatus();
  }
};

}  // namespace

Expected<Problem> parseScenario(std::string_view json_text, const std::string& source) {
  try {
    auto document = parseJsonDocument(json_text, source);
    if (!document) return Error{document.error()};
    return ScenarioReader().read(JsonCursor(*document, source));
  } catch (const std::exception& e) {
    return Error{source + ": cannot load scenario: " + e.what()};
  }
}

Expected<Problem> loadScenarioFile(const std::filesystem::path& file) {
  const std::string source = file.string();
  try {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) {
      return Error{source + ": cannot read: not an existing regular file"};
    }
    std::ifstream in(file, std::ios::binary);
    if (!in) return Error{source + ": cannot read: failed to open"};
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) return Error{source + ": cannot read: I/O error"};
    return parseScenario(text.str(), source);
  } catch (const std::exception& e) {
    return Error{source + ": cannot read: " + e.what()};
  }
}

}  // namespace smoothbench
