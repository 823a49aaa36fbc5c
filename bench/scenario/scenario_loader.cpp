#include "bench/scenario/scenario_loader.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <exception>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "solvers/parameters.hpp"

namespace smoothbench {
namespace {

using Json = nlohmann::json;

constexpr int kMinPointDim = 2;
constexpr int kMaxPointDim = 3;

std::string describe(const Json& value) {
  // Keep messages one short line even for a huge array.
  constexpr std::size_t kMaxShown = 80;
  std::string text = value.dump();
  if (text.size() > kMaxShown) text = text.substr(0, kMaxShown) + "...";
  return text;
}

std::string index(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

std::string member(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

// nlohmann reports an overflowing literal such as 1e999 as a parse error without saying where it
// is in the document. This SAX pass replays the document and records the field path at the error.
class PathAtParseError {
 public:
  bool null() { return value(); }
  bool boolean(bool) { return value(); }
  bool number_integer(Json::number_integer_t) { return value(); }
  bool number_unsigned(Json::number_unsigned_t) { return value(); }
  bool number_float(Json::number_float_t, const std::string&) { return value(); }
  bool string(std::string&) { return value(); }
  bool binary(Json::binary_t&) { return value(); }
  bool start_object(std::size_t) {
    frames_.push_back(Frame{false, 0, ""});
    return true;
  }
  bool key(std::string& name) {
    frames_.back().key = name;
    return true;
  }
  bool end_object() { return close(); }
  bool start_array(std::size_t) {
    frames_.push_back(Frame{true, 0, ""});
    return true;
  }
  bool end_array() { return close(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) {
    path_ = currentPath();
    return false;
  }

  const std::string& path() const { return path_; }

 private:
  struct Frame {
    bool is_array;
    std::size_t count;
    std::string key;
  };

  bool value() {
    if (!frames_.empty() && frames_.back().is_array) ++frames_.back().count;
    return true;
  }
  bool close() {
    frames_.pop_back();
    return value();
  }
  std::string currentPath() const {
    std::string out;
    for (const auto& frame : frames_) {
      out = frame.is_array ? index(out, frame.count) : member(out, frame.key);
    }
    return out;
  }

  std::vector<Frame> frames_;
  std::string path_;
};

std::string withoutExceptionPrefix(const std::string& what) {
  // "[json.exception.parse_error.101] parse error at ..." -> "parse error at ..."
  if (!what.empty() && what.front() == '[') {
    const auto end = what.find("] ");
    if (end != std::string::npos) return what.substr(end + 2);
  }
  return what;
}

bool isBlank(std::string_view text) {
  return std::all_of(text.begin(), text.end(),
                     [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; });
}

bool isValidName(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-';
  });
}

// Reads one scenario object field by field, checking what belongs to the file format (JSON types,
// unknown keys, names, the dimension set by start.position); the problem's own rules are
// validateProblem's, whose messages name the same fields. The first broken rule stops reading;
// its message is "<source>: field '<path>' = <value>: <rule>".
class ScenarioReader {
 public:
  explicit ScenarioReader(std::string source) : source_(std::move(source)) {}

  Expected<Problem> read(const Json& root) {
    if (!root.is_object()) {
      return Error{source_ + ": top level = " + describe(root) +
                   ": must be a JSON object (one scenario per file)"};
    }
    Problem problem;
    problem.source = source_;
    if (!readAll(root, problem)) return Error{*error_};
    // The rules every solver relies on (source = this file, fields named as in the file).
    if (auto valid = validateProblem(problem); !valid) return Error{valid.error()};
    return problem;
  }

 private:
  bool fail(const std::string& path, const std::string& value, const std::string& rule) {
    error_ = source_ + ": field '" + path + "' = " + value + ": " + rule;
    return false;
  }
  bool fail(const std::string& path, const Json& value, const std::string& rule) {
    return fail(path, describe(value), rule);
  }
  bool missing(const std::string& path, const std::string& rule) {
    return fail(path, std::string("(missing)"), "required, " + rule);
  }

  bool checkKeys(const Json& object, const std::string& path,
                 std::initializer_list<const char*> known) {
    for (const auto& [key, value] : object.items()) {
      if (key.rfind("x-", 0) == 0) continue;  // extension keys are free for users and tools
      if (std::find_if(known.begin(), known.end(), [&](const char* k) { return key == k; }) !=
          known.end()) {
        continue;
      }
      std::string names;
      for (const char* k : known) names += (names.empty() ? "" : ", ") + std::string(k);
      return fail(member(path, key), value,
                  "unknown key (known keys: " + names + "; prefix custom keys with 'x-')");
    }
    return true;
  }

  bool readNumber(const Json& value, const std::string& path, double& out) {
    if (!value.is_number()) return fail(path, value, "must be a number");
    out = value.get<double>();
    if (!std::isfinite(out)) return fail(path, formatNumber(out), "must be a finite number");
    return true;
  }

  bool readPoint(const Json& value, const std::string& path, int expected_dim,
                 const std::string& dim_origin, Point& out) {
    if (!value.is_array()) {
      return fail(path, value, "must be an array of 2 or 3 numbers (x, y[, z]) in metres");
    }
    const int size = static_cast<int>(value.size());
    if (expected_dim == 0 && (size < kMinPointDim || size > kMaxPointDim)) {
      return fail(path, value, "must have 2 (2D) or 3 (3D) coordinates");
    }
    if (expected_dim != 0 && size != expected_dim) {
      return fail(path, value,
                  "must have " + std::to_string(expected_dim) + " coordinates like " + dim_origin +
                      " (mixed 2D/3D)");
    }
    out = Point(size);
    for (int i = 0; i < size; ++i) {
      if (!readNumber(value[static_cast<std::size_t>(i)], index(path, static_cast<std::size_t>(i)),
                      out[i])) {
        return false;
      }
    }
    return true;
  }

  bool readPose(const Json& root, const std::string& path, int& dim, Pose& pose) {
    if (!root.contains(path)) return missing(path, "an object with 'position'");
    const Json& object = root[path];
    if (!object.is_object()) {
      return fail(path, object,
                  "must be an object {\"position\": [...], \"yaw_deg\", \"pitch_deg\", \"speed\"}");
    }
    if (!checkKeys(object, path, {"position", "yaw_deg", "pitch_deg", "speed"})) return false;
    const std::string position_path = member(path, "position");
    if (!object.contains("position")) {
      return missing(position_path, "an array of 2 or 3 numbers (x, y[, z]) in metres");
    }
    if (!readPoint(object["position"], position_path, dim, "start.position", pose.position)) {
      return false;
    }
    dim = static_cast<int>(pose.position.size());
    if (object.contains("yaw_deg") &&
        !readNumber(object["yaw_deg"], member(path, "yaw_deg"), pose.yaw_deg)) {
      return false;
    }
    if (object.contains("pitch_deg") &&
        !readNumber(object["pitch_deg"], member(path, "pitch_deg"), pose.pitch_deg)) {
      return false;
    }
    if (object.contains("speed")) {
      double speed = 0.0;
      if (!readNumber(object["speed"], member(path, "speed"), speed)) return false;
      pose.speed = speed;
    }
    return true;
  }

  bool readDegree(const Json& root, Problem& problem) {
    // The range is validateProblem's rule; the same words here for a value that is no integer.
    const std::string rule = "must be an integer in [" + std::to_string(kMinProblemDegree) + ", " +
                             std::to_string(kMaxDegree) + "]";
    if (!root.contains("degree")) return missing("degree", rule);
    const Json& value = root["degree"];
    if (!value.is_number_integer()) return fail("degree", value, rule);
    const auto degree = value.get<long long>();
    // Beyond int the value cannot reach validateProblem intact (which checks the range).
    if (degree < std::numeric_limits<int>::min() || degree > std::numeric_limits<int>::max()) {
      return fail("degree", value, rule);
    }
    problem.degree = static_cast<int>(degree);
    return true;
  }

  bool readControlPoints(const Json& value, Problem& problem) {
    const std::string path = "control_points";
    if (!value.is_array()) {
      return fail(path, value, "must be an array of degree + 1 entries, each a point or null");
    }
    problem.control_points.assign(value.size(), std::nullopt);
    for (std::size_t i = 0; i < value.size(); ++i) {
      if (value[i].is_null()) continue;  // movable
      Point p;
      if (!readPoint(value[i], index(path, i), problem.dim, "start.position", p)) return false;
      problem.control_points[i] = p;
    }
    return true;
  }

  bool readWeights(const Json& value, Problem& problem) {
    const std::string path = "weights";
    const std::string shape = "must be a list of settings, each [w1, w2[, w3[, w4]]]";
    if (!value.is_array()) return fail(path, value, shape);
    if (value.empty()) return fail(path, value, "must hold at least one setting");
    problem.weights.clear();
    for (std::size_t i = 0; i < value.size(); ++i) {
      const Json& setting = value[i];
      const std::string setting_path = index(path, i);
      if (!setting.is_array()) {
        return fail(setting_path, setting,
                    "must be an array of 2 to 4 weights [w1, w2[, w3[, w4]]]");
      }
      std::vector<double> weights;
      for (std::size_t k = 0; k < setting.size(); ++k) {
        double w = 0.0;
        if (!readNumber(setting[k], index(setting_path, k), w)) return false;
        weights.push_back(w);
      }
      problem.weights.push_back(std::move(weights));
    }
    return true;
  }

  bool readObstacles(const Json& value, Problem& problem) {
    const std::string path = "obstacles";
    if (!value.is_array()) {
      return fail(path, value, "must be an array of {\"center\": [...], \"radius\": r}");
    }
    for (std::size_t i = 0; i < value.size(); ++i) {
      const Json& item = value[i];
      const std::string item_path = index(path, i);
      if (!item.is_object()) {
        return fail(item_path, item, "must be an object {\"center\": [...], \"radius\": r}");
      }
      if (!checkKeys(item, item_path, {"center", "radius"})) return false;
      Obstacle obstacle;
      const std::string center_path = member(item_path, "center");
      const std::string radius_path = member(item_path, "radius");
      if (!item.contains("center")) return missing(center_path, "the centre point in metres");
      if (!readPoint(item["center"], center_path, problem.dim, "start.position", obstacle.center)) {
        return false;
      }
      if (!item.contains("radius")) return missing(radius_path, "a radius > 0 in metres");
      if (!readNumber(item["radius"], radius_path, obstacle.radius)) return false;
      problem.obstacles.push_back(std::move(obstacle));
    }
    return true;
  }

  bool readTags(const Json& value, Problem& problem) {
    if (!value.is_array()) return fail("tags", value, "must be an array of strings");
    for (std::size_t i = 0; i < value.size(); ++i) {
      if (!value[i].is_string()) return fail(index("tags", i), value[i], "must be a string");
      problem.tags.push_back(value[i].get<std::string>());
    }
    return true;
  }

  bool readAll(const Json& root, Problem& problem) {
    if (!checkKeys(root, "",
                   {"name", "description", "degree", "start", "goal", "end_curvature_zero",
                    "control_points", "weights", "turning_radius", "max_climb_deg", "obstacles",
                    "tags"})) {
      return false;
    }

    if (!root.contains("name")) return missing("name", "a string of [a-z0-9-]");
    if (!root["name"].is_string() || !isValidName(root["name"].get<std::string>())) {
      return fail("name", root["name"], "must be a non-empty string of [a-z0-9-]");
    }
    problem.name = root["name"].get<std::string>();

    if (root.contains("description")) {
      if (!root["description"].is_string()) {
        return fail("description", root["description"], "must be a string");
      }
      problem.description = root["description"].get<std::string>();
    }

    if (!readDegree(root, problem)) return false;

    int dim = 0;  // set by start.position; every other point must agree
    if (!readPose(root, "start", dim, problem.start)) return false;
    if (!readPose(root, "goal", dim, problem.goal)) return false;
    problem.dim = dim;

    if (root.contains("end_curvature_zero")) {
      const Json& value = root["end_curvature_zero"];
      if (!value.is_boolean()) return fail("end_curvature_zero", value, "must be true or false");
      problem.end_curvature_zero = value.get<bool>();
    }

    if (root.contains("control_points") && !readControlPoints(root["control_points"], problem)) {
      return false;
    }
    if (root.contains("weights") && !readWeights(root["weights"], problem)) return false;

    if (root.contains("turning_radius") &&
        !readNumber(root["turning_radius"], "turning_radius", problem.turning_radius)) {
      return false;
    }
    if (root.contains("max_climb_deg") &&
        !readNumber(root["max_climb_deg"], "max_climb_deg", problem.max_climb_deg)) {
      return false;
    }
    if (root.contains("obstacles") && !readObstacles(root["obstacles"], problem)) return false;
    if (root.contains("tags") && !readTags(root["tags"], problem)) return false;
    return true;
  }

  std::string source_;
  std::optional<std::string> error_;
};

}  // namespace

Expected<Problem> parseScenario(std::string_view json_text, const std::string& source) {
  try {
    if (isBlank(json_text)) return Error{source + ": empty file: expected one JSON object"};
    Json root;
    try {
      root = Json::parse(json_text);
    } catch (const Json::out_of_range& e) {
      // A number literal beyond double range (e.g. 1e999): name the field it sits in.
      PathAtParseError locator;
      Json::sax_parse(json_text, &locator);
      std::string message = withoutExceptionPrefix(e.what());
      const auto quote = message.find('\'');
      const std::string literal = quote == std::string::npos
                                      ? message
                                      : message.substr(quote + 1, message.rfind('\'') - quote - 1);
      return Error{source + ": field '" +
                   (locator.path().empty() ? "(top level)" : locator.path()) + "' = " + literal +
                   ": must be a finite number (overflows a double)"};
    } catch (const Json::exception& e) {
      return Error{source + ": malformed JSON: " + withoutExceptionPrefix(e.what())};
    }
    return ScenarioReader(source).read(root);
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

std::vector<std::filesystem::path> listScenarioFiles(const std::filesystem::path& directory) {
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  for (auto it = std::filesystem::directory_iterator(directory, ec);
       !ec && it != std::filesystem::directory_iterator(); it.increment(ec)) {
    std::error_code type_ec;
    if (it->path().extension() == ".json" && it->is_regular_file(type_ec)) {
      files.push_back(it->path());
    }
  }
  std::sort(files.begin(), files.end(),
            [](const auto& a, const auto& b) { return a.filename() < b.filename(); });
  return files;
}

}  // namespace smoothbench
